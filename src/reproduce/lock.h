// One `motiongen reproduce` run per output folder: an flock(2) on DIR/.lock,
// which the kernel releases when the last process holding it ends.
#pragma once

#include <string>

namespace motiongen::reproduce {

class FolderLock {
 public:
  // Takes the lock of folder `dir` (created if missing) without waiting;
  // throws Error("DIR: another motiongen reproduce run holds this folder
  // (pid N)") when another run holds it. The lock's descriptor is inherited
  // by the jobs the run starts, so the folder stays locked while any of them
  // is still running, even after the run itself was killed.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  static std::string file_of(const std::string& dir) { return dir + "/.lock"; }

 private:
  int fd_ = -1;
};

}  // namespace motiongen::reproduce
