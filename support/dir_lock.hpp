// One writer per output directory: a command that writes into DIR (compare, reproduce)
// holds an exclusive flock(2) on DIR/.lock for as long as it runs, so a second one into
// the same DIR is refused at once (exit 2) instead of running everything again beside it
// and read-modify-writing the same files (wall/sessions.csv). The kernel drops the lock
// when the process ends, however it ends; the file itself stays (removing it would race
// with a process that just opened it) and does not count as content of DIR.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace auvtune {

class DirectoryLock {
 public:
  // Takes DIR/.lock (DIR must exist). Throws std::invalid_argument naming DIR and the
  // holder's process id if another process holds it, std::runtime_error if it cannot be
  // opened or locked.
  DirectoryLock(const std::filesystem::path& dir, const std::string& command) {
    path_ = dir / ".lock";
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path_.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      char holder[32] = {0};
      const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK)
        throw std::runtime_error("cannot lock " + path_.string() + ": " + std::strerror(error));
      std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string();
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw std::invalid_argument("--out '" + dir.string() + "' is in use by another " + command +
                                  (pid.empty() ? std::string() : " (process " + pid + ")") +
                                  ", which holds " + path_.string() +
                                  ": wait for it to finish, or give another --out");
    }
    const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
      // the pid is only for the message of a refused second process
    }
  }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace auvtune
