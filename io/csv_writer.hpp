#pragma once
// CSV output: a header row naming each quantity with its unit ("uz_m"), then rows of numbers
// written with enough digits to round-trip a double. The file gets its name only when
// close() is called (io/atomic_file.hpp): a writer abandoned midway leaves no file.

#include <string>
#include <vector>

#include "io/atomic_file.hpp"

namespace trestle {

class CsvWriter {
 public:
  // Creates the file (and its directory) under a temporary name; throws std::runtime_error
  // naming it on failure.
  CsvWriter(const std::string& path, const std::vector<std::string>& header);
  CsvWriter& cell(const std::string& text);
  CsvWriter& cell(double value);
  void end_row();
  // Completes the file under its final name and returns that path.
  std::string close();
  const std::string& path() const { return file_.path(); }

 private:
  AtomicFile file_;
  std::ostream& out_;
  bool row_started_ = false;
};

}  // namespace trestle
