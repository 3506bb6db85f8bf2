#include "io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace trestle {

std::string temporary_name_for(const std::string& path) {
  // The process id keeps two runs writing into one directory from sharing a temporary file.
  return path + ".partial-" + std::to_string(static_cast<long>(getpid()));
}

void publish_file(const std::string& temporary, const std::string& path, bool ok) {
  if (!ok) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write '" + path + "'");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename '" + temporary + "' to '" + path + "': " + why);
  }
}

AtomicFile::AtomicFile(std::string path, std::ios::openmode mode)
    : path_(std::move(path)), temporary_(temporary_name_for(path_)) {
  const auto dir = std::filesystem::path(path_).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  out_.open(temporary_, mode | std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::remove(temporary_.c_str());
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  committed_ = true;  // from here on the temporary is publish_file's to keep or remove
  publish_file(temporary_, path_, ok && !out_.fail());
}

}  // namespace trestle
