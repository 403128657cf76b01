// One reproduce run per folder: the second is refused while the first, or a
// job it started, is alive; a killed holder leaves no stale lock.
#include "reproduce/lock.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "motiongen/mocap/error.h"

extern char** environ;

namespace motiongen::reproduce {
namespace {

namespace fs = std::filesystem;

std::string temp_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("motiongen-lock-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

// The message of the refused lock, or "" when it was taken.
std::string refusal(const std::string& dir) {
  try {
    const FolderLock lock(dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FolderLock, ASecondHolderIsRefusedWithTheFolderAndThePid) {
  const std::string dir = temp_folder("second");
  {
    const FolderLock first(dir);
    EXPECT_TRUE(fs::is_directory(dir));
    EXPECT_EQ(refusal(dir),
              dir + ": another motiongen reproduce run holds this folder (pid " + std::to_string(::getpid()) + ")");
  }
  EXPECT_EQ(refusal(dir), "") << "released with its holder";
  fs::remove_all(dir);
}

TEST(FolderLock, AKilledHolderLeavesNoStaleLock) {
  const std::string dir = temp_folder("killed");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const FolderLock lock(dir);
    const char c = 1;
    if (::write(ready[1], &c, 1) != 1) ::_exit(1);
    ::pause();
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_NE(refusal(dir).find("(pid " + std::to_string(child) + ")"), std::string::npos) << refusal(dir);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(refusal(dir), "");
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(dir);
}

TEST(FolderLock, AJobStartedUnderTheLockKeepsItAfterTheRunEnds) {
  const std::string dir = temp_folder("job");
  pid_t job = 0;
  {
    const FolderLock lock(dir);
    char sleep[] = "sleep", seconds[] = "30";
    char* argv[] = {sleep, seconds, nullptr};
    ASSERT_EQ(::posix_spawnp(&job, "sleep", nullptr, nullptr, argv, environ), 0);
  }  // the run's own descriptor is closed here
  EXPECT_NE(refusal(dir).find("another motiongen reproduce run holds this folder"), std::string::npos);
  ::kill(job, SIGKILL);
  ::waitpid(job, nullptr, 0);
  EXPECT_EQ(refusal(dir), "");
  fs::remove_all(dir);
}

TEST(FolderLock, AnUnwritablePlaceIsAnError) { EXPECT_THROW(FolderLock("/proc/motiongen-no-such-folder"), Error); }

}  // namespace
}  // namespace motiongen::reproduce
