#include "reproduce/lock.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "motiongen/mocap/error.h"

namespace motiongen::reproduce {

namespace {

// The pid the holder wrote into the lock file, or 0.
long holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(buf, &end, 10);
  return pid > 0 && end != buf ? pid : 0;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string file = file_of(dir);
  // No O_CLOEXEC: the jobs inherit the descriptor, and with it the lock.
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT, 0644);  // NOLINT(android-cloexec-open)
  if (fd_ < 0) throw Error(std::string("cannot open the folder's lock file: ") + std::strerror(errno), file);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    const long pid = holder_pid(fd_);
    ::close(fd_);
    fd_ = -1;
    if (why != EWOULDBLOCK) throw Error(std::string("cannot lock the folder: ") + std::strerror(why), dir);
    std::string who;
    if (pid > 0)
      who = ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH
                ? " (pid " + std::to_string(pid) + ")"
                : " (jobs started by pid " + std::to_string(pid) + ", which has ended, are still running)";
    throw Error("another motiongen reproduce run holds this folder" + who, dir);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool written =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
  (void)written;  // the pid is only for the message of a refused run; the lock is held either way
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace motiongen::reproduce
