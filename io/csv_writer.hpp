#pragma once
// CSV output: a header row naming each quantity with its unit ("uz_m"), then rows of numbers
// written with enough digits to round-trip a double.

#include <fstream>
#include <string>
#include <vector>

namespace trestle {

class CsvWriter {
 public:
  // Creates the file (and its directory); throws std::runtime_error naming it on failure.
  CsvWriter(const std::string& path, const std::vector<std::string>& header);
  CsvWriter& cell(const std::string& text);
  CsvWriter& cell(double value);
  void end_row();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  bool row_started_ = false;
};

}  // namespace trestle
