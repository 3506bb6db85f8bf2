#pragma once
// Result files appear complete or not at all. A file is written under a temporary name in the
// directory it belongs in (NAME.partial-PID) and renamed over NAME when complete; rename() is
// atomic within one file system, so a reader, or the morning after a crashed overnight run,
// sees either the old file, or the whole new one, never half of it.

#include <fstream>
#include <string>

namespace trestle {

class AtomicFile {
 public:
  // Creates the directory of `path` and opens the temporary file; throws std::runtime_error
  // naming `path` when it cannot.
  explicit AtomicFile(std::string path, std::ios::openmode mode = std::ios::out);
  // Without commit() (a writer that threw midway), removes the temporary file.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames the file to its final name; throws std::runtime_error naming
  // the file when anything was not written.
  void commit();

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

// For writers that take a file name (pugixml, VTK): the temporary name to write to, and the
// rename that publishes it (removing the temporary and throwing when `ok` is false).
std::string temporary_name_for(const std::string& path);
void publish_file(const std::string& temporary, const std::string& path, bool ok = true);

}  // namespace trestle
