#include "solver/io/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "solver/error.h"

namespace dirtrel {
namespace {

// Closes the descriptor when the read ends, however it ends.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  const int fd_;
};

const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string ReadBoundedFile(const std::string& path, std::uintmax_t max_bytes,
                            const std::string& what) {
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) {
    const int error = errno;
    if (error == ENOENT) {
      throw InputError(path + ": " + what + " not found; check the path (relative paths start "
                       "at the current directory)");
    }
    throw InputError(path + ": cannot open the " + what + " (" + std::strerror(error) +
                     "); check its permissions");
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) {
    throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
  }
  if (!S_ISREG(info.st_mode)) {
    throw InputError(path + ": is " + KindOf(info.st_mode) + ", not a " + what +
                     "; give a regular file");
  }
  const std::string limit =
      "larger than the " + std::to_string(max_bytes) + " bytes a " + what +
      " may have (docs/problem_files.md, \"Input limits\"); check that this is the right file";
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    throw InputError(path + ": is " + std::to_string(info.st_size) + " bytes, " + limit);
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
    }
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > max_bytes) throw InputError(path + ": grew while it was read, " + limit);
  }
  return text;
}

}  // namespace dirtrel
