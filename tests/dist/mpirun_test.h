#pragma once
// The fixture of the tests that run the evoball binary under mpirun.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>

#include "dist/mpi_session.h"

namespace evoball::dist::testing {

/// Skips a test when evoball is built without MPI or mpirun is missing; otherwise gives it an
/// empty scratch folder dir_ (under the system temp folder, named prefix, pid and test name),
/// removed after the test.
class MpirunTest : public ::testing::Test {
 protected:
  explicit MpirunTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    if (!BuiltWithMpi()) GTEST_SKIP() << "built without MPI (EVOBALL_WITH_MPI=OFF)";
    if (std::system("command -v mpirun >/dev/null 2>&1") != 0)
      GTEST_SKIP() << "mpirun not found (apt-get install openmpi-bin)";
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;  ///< the test's scratch folder

 private:
  std::string prefix_;
};

}  // namespace evoball::dist::testing
