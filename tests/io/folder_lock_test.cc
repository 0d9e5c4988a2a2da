#include "io/folder_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "core/error.h"
#include "io/files.h"
#include "io/run_folder.h"
#include "support/test_dir.h"

namespace evoball::io {
namespace {

TEST(FolderLockTest, SecondHolderIsRefusedWithThePid) {
  TestDir dir;
  {
    FolderLock first = FolderLock::Acquire(dir.path(), "--out");
    EXPECT_TRUE(FolderLock::IsHeld(dir.path()));
    try {
      FolderLock::Acquire(dir.path(), "--out");
      FAIL() << "locked twice";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), dir.path());
      EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())), std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(FolderLock::IsHeld(dir.path()));
  FolderLock again = FolderLock::Acquire(dir.path(), "--out");  // released with its holder
  EXPECT_TRUE(FolderLock::IsHeld(dir.path()));
}

TEST(FolderLockTest, RunFolderHoldsItsLockForItsLifetime) {
  TestDir dir;
  const std::string path = dir / "run";
  {
    RunFolder folder = RunFolder::Create(path, false);
    folder.Write(kConfigFile, "a: 1\n");
    folder.Write(kCheckpointFile, "state");
    EXPECT_THROW(RunFolder::Create(path, true), InputError);
    EXPECT_THROW(RunFolder::Open(path), InputError);
    EXPECT_EQ(ReadFile(dir / "run/config.yaml"), "a: 1\n") << "the refused writer removed files";
    const RunFolder copy = folder;  // copies share the lock
  }
  EXPECT_NO_THROW(RunFolder::Open(path));
}

TEST(FolderLockTest, FolderWithoutCheckpointIsNotOfferedForResume) {
  TestDir dir;
  const std::string path = dir / "run";
  { RunFolder::Create(path, false).Write(kConfigFile, "a: 1\n"); }  // killed before a checkpoint
  try {
    RunFolder::Create(path, false);
    FAIL() << "an existing folder was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("--resume to continue"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RunFolder::Open(path), InputError);
  { RunFolder::Create(path, true).Write(kCheckpointFile, "state"); }
  { RunFolder::Create(path, true); }
  RunFolder::Create(path, true).Write(kConfigFile, "a: 1\n");
}

}  // namespace
}  // namespace evoball::io
