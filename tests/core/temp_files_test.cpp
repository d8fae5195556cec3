// Registered temporaries: a guarded atomic write leaves the whole file and no temporary; a
// failed one leaves nothing; SIGINT/SIGTERM remove the registered temporaries and end the process
// by the signal (death tests: the signal is raised in a forked child).
#include "furrow/core/temp_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "furrow/core/errors.hpp"

namespace furrow {
namespace {

namespace fs = std::filesystem;

class TempFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device entropy;
    do {
      dir_ = fs::temp_directory_path() / ("furrow_temp_files_test_" + std::to_string(::getpid()) +
                                          "_" + std::to_string(entropy()));
    } while (!fs::create_directory(dir_));
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::size_t Entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  fs::path dir_;
};

std::string Contents(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(TempFilesTest, GuardedWriteLeavesTheWholeFileOnly) {
  WriteFileAtomicGuarded((dir_ / "out.g2o").string(), "VERTEX_SE2 0 0 0 0\n");
  EXPECT_EQ(Contents(dir_ / "out.g2o"), "VERTEX_SE2 0 0 0 0\n");
  EXPECT_EQ(Entries(), 1u);
}

TEST_F(TempFilesTest, FailedWriteThrowsAndLeavesNothing) {
  fs::create_directory(dir_ / "taken");  // a directory where the file should go: rename fails
  EXPECT_THROW(WriteFileAtomicGuarded((dir_ / "taken").string(), "x\n"), EnvironmentError);
  EXPECT_THROW(WriteFileAtomicGuarded((dir_ / "missing" / "out").string(), "x\n"),
               EnvironmentError);
  EXPECT_EQ(Entries(), 1u);
  EXPECT_TRUE(fs::is_directory(dir_ / "taken"));
}

TEST_F(TempFilesTest, AFileSetIsWrittenWholeOrNotAtAll) {
  const std::string a = (dir_ / "a.json").string(), b = (dir_ / "b.svg").string();
  WriteFilesAtomicGuarded({{a, "old a\n"}});
  // The second file cannot be written: the first keeps its old contents, no temporary is left.
  EXPECT_THROW(WriteFilesAtomicGuarded({{a, "new a\n"}, {(dir_ / "missing" / "b").string(), "b"}}),
               EnvironmentError);
  EXPECT_EQ(Contents(a), "old a\n");
  EXPECT_EQ(Entries(), 1u);
  WriteFilesAtomicGuarded({{a, "new a\n"}, {b, "b\n"}});
  EXPECT_EQ(Contents(a), "new a\n");
  EXPECT_EQ(Contents(b), "b\n");
  EXPECT_EQ(Entries(), 2u);
  WriteFilesAtomicGuarded({});
  EXPECT_EQ(Entries(), 2u);
}

TEST_F(TempFilesTest, GuardsCanBeNestedAndReleased) {
  for (int round = 0; round < 3; ++round) {
    std::vector<std::unique_ptr<TempFileGuard>> guards;
    for (std::size_t i = 0; i < kMaxTempFiles; ++i)
      guards.push_back(std::make_unique<TempFileGuard>((dir_ / std::to_string(i)).string()));
  }
  SUCCEED();
}

// The child registers and creates a temporary, then is signalled while it exists.
void InterruptWhileWriting(const fs::path& temp, int signal_number) {
  InstallTempFileCleanup();
  const TempFileGuard guard(temp.string());
  std::ofstream(temp) << "half a file";
  std::raise(signal_number);
}

TEST_F(TempFilesTest, SigintRemovesTheRegisteredTemporary) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path temp = dir_ / ".out.g2o.tmp.1";
  EXPECT_EXIT(InterruptWhileWriting(temp, SIGINT), ::testing::KilledBySignal(SIGINT),
              "furrow: interrupted \\(SIGINT\\); partial output removed");
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(Entries(), 0u);
}

TEST_F(TempFilesTest, SigtermRemovesTheRegisteredTemporary) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path temp = dir_ / ".metrics.json.tmp.2";
  EXPECT_EXIT(InterruptWhileWriting(temp, SIGTERM), ::testing::KilledBySignal(SIGTERM),
              "terminated \\(SIGTERM\\)");
  EXPECT_FALSE(fs::exists(temp));
}

}  // namespace
}  // namespace furrow
