// Complete files only: results are written to a temporary name beside the target and
// renamed into place, so an interrupted or failed write never leaves a half-written result
// (nor the temporary). What is renamed over is only ever a regular file: a symlink is
// followed (the file it points to is replaced, the link stays), and a target that is not
// a regular file (a device such as /dev/full, a FIFO, a socket) is written through, never
// replaced. Errors name the file and the system's reason (strerror: "File too large",
// "No space left on device"); the CLI ignores SIGXFSZ so a file size limit is such an
// error, not a kill.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace auvtune {

namespace atomic_file_detail {

[[noreturn]] inline void fail(const std::string& what, const std::filesystem::path& path, int error) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(error));
}

// 0 or the errno of the failed write.
inline int write_all(int fd, const std::string& contents) {
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

// `path` with every symlink of its last component followed (a dangling link gives the
// path it points to).
inline std::filesystem::path follow_links(std::filesystem::path path) {
  std::error_code ec;
  for (int hops = 0; hops < 40 && std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)); ++hops) {
    const std::filesystem::path link = std::filesystem::read_symlink(path, ec);
    if (ec) break;
    path = link.is_absolute() ? link : path.parent_path() / link;
  }
  return path;
}

}  // namespace atomic_file_detail

// A file written piece by piece (a streamed trace) with the same guarantee: the target
// appears complete at commit(), or not at all. Pieces are buffered (64 KiB) and written
// with write(2), so memory does not grow with the file. A target that is not a regular
// file is written through as it comes. Destroyed before commit() (an exception), the
// temporary is removed. Errors throw std::runtime_error naming the file and the reason.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::filesystem::path& path) : path_(path) {
    namespace d = atomic_file_detail;
    const std::filesystem::path target = d::follow_links(path);
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      if (S_ISDIR(st.st_mode)) throw std::runtime_error("cannot write " + path.string() + ": it is a directory");
      fd_ = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);  // a device, FIFO or socket: written through
      if (fd_ < 0) d::fail("cannot open", path, errno);
      return;
    }
    if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
    target_ = target;
    tmp_ = target.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) atomic_file_detail::fail("cannot create", tmp_, errno);
  }
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
  }

  void write(const std::string& piece) {
    buffer_ += piece;
    if (buffer_.size() >= kBufferBytes) flush();
  }

  void commit() {
    flush();
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno);
    if (!tmp_.empty() && ::rename(tmp_.c_str(), target_.c_str()) != 0) fail(errno);
    committed_ = true;
  }

 private:
  static constexpr std::size_t kBufferBytes = 1 << 16;

  void flush() {
    if (buffer_.empty()) return;
    const int error = atomic_file_detail::write_all(fd_, buffer_);
    buffer_.clear();
    if (error) fail(error);
  }
  [[noreturn]] void fail(int error) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!tmp_.empty()) ::unlink(tmp_.c_str());
    tmp_.clear();
    atomic_file_detail::fail("cannot write", path_, error);
  }

  std::filesystem::path path_, target_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
  std::string buffer_;
};

inline void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  AtomicFileWriter writer(path);
  writer.write(contents);
  writer.commit();
}

// A directory written under a temporary name beside `target` (.<name>.tmp.<pid>) and
// renamed into place by commit(), so that a run directory is either the complete new one
// or what was there before — never a new trace.csv beside an old summary.json. An
// existing target is moved aside, replaced, then removed. Destroyed before commit() (an
// exception), the temporary directory is removed.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target) : target_(std::move(target)) {
    const std::filesystem::path parent = target_.has_parent_path() ? target_.parent_path() : ".";
    std::filesystem::create_directories(parent);
    const std::string name = target_.filename().string();
    const std::string pid = std::to_string(static_cast<long>(::getpid()));
    staging_ = parent / ("." + name + ".tmp." + pid);
    aside_ = parent / ("." + name + ".old." + pid);
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
    std::filesystem::create_directory(staging_);
  }
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  ~StagedDirectory() {
    if (committed_) return;
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
  }

  // Where to write the directory's files.
  const std::filesystem::path& path() const { return staging_; }

  // Removes what a process killed while staging `target` left beside it
  // (.<name>.tmp.<pid>, .<name>.old.<pid>). Only for a target no live process stages.
  static void remove_leftovers(const std::filesystem::path& target) {
    const std::filesystem::path parent = target.has_parent_path() ? target.parent_path() : ".";
    const std::string tmp = "." + target.filename().string() + ".tmp.";
    const std::string old = "." + target.filename().string() + ".old.";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(parent, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(tmp, 0) == 0 || n.rfind(old, 0) == 0) std::filesystem::remove_all(e.path(), ec);
    }
  }

  void commit() {
    std::error_code ec;
    const bool replace = std::filesystem::exists(std::filesystem::symlink_status(target_, ec));
    if (replace) {
      std::filesystem::remove_all(aside_, ec);
      std::filesystem::rename(target_, aside_);
    }
    std::filesystem::rename(staging_, target_);
    committed_ = true;
    if (replace) std::filesystem::remove_all(aside_, ec);
  }

 private:
  std::filesystem::path target_, staging_, aside_;
  bool committed_ = false;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read file '" + path.string() + "'");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace auvtune
