#include "io/files.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "config/project_path.h"
#include "core/error.h"
#include "support/test_dir.h"

namespace evoball::io {
namespace {

namespace fs = std::filesystem;

int CountEntries(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(FilesTest, WriteThenReadRoundTripsBytes) {
  TestDir dir;
  std::string content("line one\nline two\n");
  content.push_back('\0');
  content += "after nul";
  WriteFileAtomic(dir / "a.txt", content);
  EXPECT_EQ(ReadFile(dir / "a.txt"), content);
  WriteFileAtomic(dir / "a.txt", "replaced");
  EXPECT_EQ(ReadFile(dir / "a.txt"), "replaced");
  WriteFileAtomic(dir / "empty", "");
  EXPECT_EQ(ReadFile(dir / "empty"), "");
  EXPECT_EQ(CountEntries(dir.path()), 2) << "no temporary file may be left behind";
}

TEST(FilesTest, ReadMissingFileIsAnInputErrorNamingIt) {
  TestDir dir;
  try {
    ReadFile(dir / "missing.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir / "missing.yaml");
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadFile(dir.path()), InputError);
}

TEST(FilesTest, WriteIntoMissingDirectoryFailsCleanly) {
  TestDir dir;
  EXPECT_THROW(WriteFileAtomic(dir / "no/such/dir/file.txt", "x"), InputError);
  EXPECT_EQ(CountEntries(dir.path()), 0);
}

// a write that fails half-way (file size limit, so it fails even as root) keeps the old content
// and removes its temporary file.
TEST(FilesTest, FailedWriteLeavesOldContentAndNoTemporary) {
  TestDir dir;
  const std::string path = dir / "stats.csv";
  WriteFileAtomic(path, "old content\n");
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 64;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    WriteFileAtomic(path, std::string(4096, 'n'));
  } catch (const InputError& e) {
    threw = true;
    EXPECT_EQ(e.file(), path);
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(ReadFile(path), "old content\n");
  EXPECT_EQ(CountEntries(dir.path()), 1);
}

TEST(FilesTest, RenameOverADirectoryFailsAndKeepsIt) {
  TestDir dir;
  fs::create_directory(dir / "occupied");
  std::ofstream(dir / "occupied/keep") << "keep";
  EXPECT_THROW(WriteFileAtomic(dir / "occupied", "x"), InputError);
  EXPECT_EQ(ReadFile(dir / "occupied/keep"), "keep");
  EXPECT_EQ(CountEntries(dir.path()), 1);
}

TEST(FilesTest, EnsureDirectoryCreatesParentsAndRejectsFiles) {
  TestDir dir;
  EnsureDirectory(dir / "a/b/c");
  EXPECT_TRUE(fs::is_directory(dir / "a/b/c"));
  EnsureDirectory(dir / "a/b/c");  // idempotent
  WriteFileAtomic(dir / "file", "x");
  EXPECT_THROW(EnsureDirectory(dir / "file"), InputError);
}

TEST(FilesTest, InspectPathTellsTheStates) {
  TestDir dir;
  EXPECT_EQ(InspectPath(dir / "nothing"), PathState::kAbsent);
  EXPECT_EQ(InspectPath(dir.path()), PathState::kEmptyDirectory);
  WriteFileAtomic(dir / "f", "x");
  EXPECT_EQ(InspectPath(dir.path()), PathState::kNonEmptyDirectory);
  EXPECT_EQ(InspectPath(dir / "f"), PathState::kNotADirectory);
  EXPECT_TRUE(FileExists(dir / "f"));
  EXPECT_FALSE(FileExists(dir.path()));
  RemoveFileIfExists(dir / "f");
  RemoveFileIfExists(dir / "f");
  EXPECT_FALSE(FileExists(dir / "f"));
}

}  // namespace
}  // namespace evoball::io

TEST(FilesTest, ProjectPathsResolveFromAnyWorkingDirectory) {
  const evoball::io::TestDir dir;
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  const std::string table = evoball::config::ResolveProjectPath("data/ir_wall.txt");
  const std::string missing = evoball::config::ResolveProjectPath("data/no_such_table.txt");
  std::filesystem::current_path(before);
  EXPECT_TRUE(evoball::io::FileExists(table)) << table;
  EXPECT_NE(table, "data/ir_wall.txt");
  EXPECT_EQ(missing, "data/no_such_table.txt");
  EXPECT_EQ(evoball::config::ResolveProjectPath("/no/such/file"), "/no/such/file");
}
