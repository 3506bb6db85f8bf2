#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <pugixml.hpp>
#include <stdexcept>

#include "core/errors.hpp"

namespace trestle {

namespace {

// Temporaries in progress, readable from a signal handler: a slot's path is complete before
// its flag is set, and the flag is cleared before the slot is reused.
constexpr std::size_t max_temporaries = 32, max_path = 4096;
struct TemporarySlot {
  std::atomic<bool> taken{false}, ready{false};
  char path[max_path];
};
std::array<TemporarySlot, max_temporaries> temporaries;
static_assert(std::atomic<bool>::is_always_lock_free);

int register_temporary(const std::string& path) {
  if (path.size() >= max_path) return -1;
  for (std::size_t i = 0; i < max_temporaries; ++i) {
    bool expected = false;
    if (!temporaries[i].taken.compare_exchange_strong(expected, true)) continue;
    std::memcpy(temporaries[i].path, path.c_str(), path.size() + 1);
    temporaries[i].ready.store(true);
    return static_cast<int>(i);
  }
  return -1;  // more at once than the table holds: only a signal's clean-up misses it
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  temporaries[static_cast<std::size_t>(slot)].ready.store(false);
  temporaries[static_cast<std::size_t>(slot)].taken.store(false);
}

std::mutex listener_mutex;
std::function<void(const std::string&)> listener;

std::string reason(int error) { return error != 0 ? std::string(": ") + std::strerror(error) : std::string(); }

}  // namespace

std::string temporary_name_for(const std::string& path) {
  // The process id keeps two runs writing into one directory from sharing a temporary file.
  return path + ".partial-" + std::to_string(static_cast<long>(getpid()));
}

void publish_file(const std::string& temporary, const std::string& path, bool ok, int error) {
  if (!ok) {
    std::remove(temporary.c_str());
    throw OutputError("cannot write '" + path + "'" + reason(error));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    throw OutputError("cannot rename '" + temporary + "' to '" + path + "': " + why);
  }
  const std::lock_guard<std::mutex> lock(listener_mutex);
  if (listener) listener(path);
}

void save_xml_file(const pugi::xml_document& doc, const std::string& path) {
  const std::string temporary = temporary_name_for(path);
  const int slot = register_temporary(temporary);
  errno = 0;
  const bool ok = doc.save_file(temporary.c_str(), "  ");
  const int error = errno;
  unregister_temporary(slot);
  publish_file(temporary, path, ok, error);
}

void set_publish_listener(std::function<void(const std::string&)> l) {
  const std::lock_guard<std::mutex> lock(listener_mutex);
  listener = std::move(l);
}

void remove_temporaries_in_progress() {
  for (TemporarySlot& s : temporaries)
    if (s.ready.load()) ::unlink(s.path);
}

FileBuffer::~FileBuffer() {
  if (fd_ >= 0) ::close(fd_);
}

bool FileBuffer::open(const std::string& path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) error_ = errno;
  return fd_ >= 0;
}

bool FileBuffer::write_all(const char* s, std::size_t n) {
  while (n > 0 && error_ == 0) {
    const ssize_t w = ::write(fd_, s, n);
    if (w < 0 && errno == EINTR) continue;  // a signal the handler only recorded
    if (w <= 0) {
      error_ = w < 0 ? errno : EIO;
      break;
    }
    s += w;
    n -= static_cast<std::size_t>(w);
  }
  return error_ == 0;
}

bool FileBuffer::drain() {
  const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return ok;
}

FileBuffer::int_type FileBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize FileBuffer::xsputn(const char* s, std::streamsize n) {
  if (n <= epptr() - pptr()) {
    std::memcpy(pptr(), s, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }
  // Larger than the room left (a VTK frame): straight to the file.
  if (!drain() || !write_all(s, static_cast<std::size_t>(n))) return 0;
  return n;
}

bool FileBuffer::close() {
  const bool ok = drain();
  if (fd_ >= 0 && ::close(fd_) != 0 && error_ == 0) error_ = errno;
  fd_ = -1;
  return ok && error_ == 0;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temporary_(temporary_name_for(path_)) {
  const auto dir = std::filesystem::path(path_).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  slot_ = register_temporary(temporary_);
  if (!buffer_.open(temporary_)) {
    unregister_temporary(slot_);
    throw OutputError("cannot write '" + path_ + "'" + reason(buffer_.error()));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  buffer_.close();
  std::remove(temporary_.c_str());
  unregister_temporary(slot_);
}

std::string AtomicFile::failure() const { return reason(buffer_.error()); }

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_) && buffer_.close();
  committed_ = true;  // from here on the temporary is publish_file's to keep or remove
  unregister_temporary(slot_);
  publish_file(temporary_, path_, ok, buffer_.error());
}

}  // namespace trestle
