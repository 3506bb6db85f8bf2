#pragma once
// Result files appear complete or not at all. A file is written under a temporary name in the
// directory it belongs in (NAME.partial-PID) and renamed over NAME when complete; rename() is
// atomic within one file system, so a reader, or the morning after a crashed overnight run,
// sees either the old file, or the whole new one, never half of it.

#include <functional>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

namespace pugi {
class xml_document;
}

namespace trestle {

// A stream buffer over a file descriptor that keeps the errno of the first write that failed,
// so that a full disk is reported as such, not as a bare failure.
class FileBuffer final : public std::streambuf {
 public:
  FileBuffer() : buffer_(1 << 16) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  ~FileBuffer() override;
  bool open(const std::string& path);  // false with error() set
  bool close();                         // writes what is buffered; false with error() set
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  int sync() override { return drain() ? 0 : -1; }
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  bool drain();
  bool write_all(const char* s, std::size_t n);
  std::vector<char> buffer_;
  int fd_ = -1;
  int error_ = 0;
};

class AtomicFile {
 public:
  // Creates the directory of `path` and opens the temporary file; throws std::runtime_error
  // naming `path` and the system's reason when it cannot.
  explicit AtomicFile(std::string path);
  // Without commit() (a writer that threw midway), removes the temporary file.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // ": No space left on device" (the system's reason for the first failed write), or "".
  std::string failure() const;
  // Flushes, closes and renames the file to its final name; throws std::runtime_error naming
  // the file and the system's reason ("No space left on device") when anything was not written.
  void commit();

 private:
  std::string path_, temporary_;
  FileBuffer buffer_;
  std::ostream out_{&buffer_};
  bool committed_ = false;
  int slot_ = -1;  // in the table of temporaries in progress
};

// For writers that take a file name (pugixml, VTK): the temporary name to write to, and the
// rename that publishes it (removing the temporary and throwing when `ok` is false; `error`
// is the errno of the failure, 0 when unknown).
std::string temporary_name_for(const std::string& path);
void publish_file(const std::string& temporary, const std::string& path, bool ok = true, int error = 0);
// Saves an XML document atomically (through its temporary name), with the reason on failure.
void save_xml_file(const pugi::xml_document& doc, const std::string& path);

// Called with the final path of every file published from now on, until replaced or reset
// with {} (the run marker lists its run's files this way, io/run_folder.hpp).
void set_publish_listener(std::function<void(const std::string&)> listener);

// Removes the temporary files being written at this moment. Async-signal-safe: for a
// handler that ends the process (core/interrupt.hpp) and must leave no NAME.partial-PID.
void remove_temporaries_in_progress();

}  // namespace trestle
