#include "lf/log/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace lf {
namespace {

constexpr std::string_view kTempSuffix = ".tmp";

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(error));
}

// write(2) may write less than asked (a signal, a nearly full disk): go on until all is written or
// it fails.
int write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

std::filesystem::path atomic_temp_path(const std::filesystem::path& path) {
  // The pid keeps two programs writing the same name out of each other's temporary file.
  std::string name(1, '.');  // appended piece by piece: GCC 12 warns falsely on "." + string
  name += path.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += kTempSuffix;
  return path.parent_path() / name;
}

bool is_atomic_temp_name(const std::string& name) {
  if (name.size() < 2 + kTempSuffix.size() || name.front() != '.') return false;
  if (name.compare(name.size() - kTempSuffix.size(), kTempSuffix.size(), kTempSuffix) != 0) {
    return false;
  }
  const std::string stem = name.substr(0, name.size() - kTempSuffix.size());
  const std::size_t dot = stem.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == stem.size()) return false;
  return stem.find_first_not_of("0123456789", dot + 1) == std::string::npos;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           const std::function<void(const std::filesystem::path&)>& check) {
  if (path.filename().empty()) {
    throw std::runtime_error(path.string() + ": names a folder, not a file");
  }
  const std::filesystem::path tmp = atomic_temp_path(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create " + tmp.filename().string(), errno);
  int error = write_all(fd, text);
  // fsync before the rename: after a power cut the final name holds the old file or the new one,
  // never an empty one.
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  auto discard = [&] {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
  };
  if (error != 0) {
    discard();
    fail(path, "write failed", error);
  }
  if (check) {
    try {
      check(tmp);
    } catch (...) {
      discard();
      throw;
    }
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    error = errno;
    discard();
    fail(path, "cannot rename the finished file into place", error);
  }
}

}  // namespace lf
