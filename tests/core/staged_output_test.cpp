// StagedOutput and InterruptGuard (issue 19): outputs appear all at once or not at all, an
// earlier run's files do not stay beside a new run's, and SIGINT/SIGTERM become a clean stop.
#include "furrow/core/staged_output.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include "furrow/core/errors.hpp"
#include "support/temp_dir.hpp"

namespace furrow {
namespace {
namespace fs = std::filesystem;

void Write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Entries of `dir` whose name starts with `prefix`.
int CountStartingWith(const fs::path& dir, const std::string& prefix) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}

TEST(StagedOutput, MovesEveryFileIntoANewFolderAtTheEnd) {
  const testing::TempDir tmp;
  const fs::path out = tmp.path() / "run";
  StagedOutput staged(out.string(), {"a.txt", "b.txt"});
  Write(staged.Path() / "a.txt", "A");
  Write(staged.Path() / "b.txt", "B");
  EXPECT_FALSE(fs::exists(out));  // nothing visible before Commit
  staged.Commit();
  EXPECT_EQ(Read(out / "a.txt"), "A");
  EXPECT_EQ(Read(out / "b.txt"), "B");
  EXPECT_EQ(CountStartingWith(tmp.path(), ".run.staging"), 0);
}

TEST(StagedOutput, ErrorsNameTheOutputFolderNotTheStagingFolder) {
  const testing::TempDir tmp;
  const fs::path out = tmp.path() / "run";
  StagedOutput staged(out.string(), {"a.txt"});
  EXPECT_EQ(staged.InOutputTerms("x: write failed"), "x: write failed");  // nothing staged yet
  const std::string in_staging = (staged.Path() / "a.txt").string() + ": write failed (disk full?)";
  EXPECT_EQ(staged.InOutputTerms(in_staging),
            (out / "a.txt").string() + ": write failed (disk full?)");
}

TEST(StagedOutput, ReplacesAnEarlierRunAndRemovesItsFilesThisRunDoesNotWrite) {
  const testing::TempDir tmp;
  const fs::path out = tmp.path() / "run";
  fs::create_directory(out);
  Write(out / "a.txt", "old A");
  Write(out / "ground_truth.txt", "an earlier bag run's");
  Write(out / "notes.md", "the user's own file");
  StagedOutput staged(out.string(), {"a.txt", "ground_truth.txt"});
  Write(staged.Path() / "a.txt", "new A");
  staged.Commit();
  EXPECT_EQ(Read(out / "a.txt"), "new A");
  EXPECT_FALSE(fs::exists(out / "ground_truth.txt"));
  EXPECT_EQ(Read(out / "notes.md"), "the user's own file");  // not ours: kept
}

TEST(StagedOutput, WithoutCommitLeavesTheFolderAsItWas) {
  const testing::TempDir tmp;
  const fs::path out = tmp.path() / "run";
  fs::create_directory(out);
  Write(out / "a.txt", "old A");
  {
    StagedOutput staged(out.string(), {"a.txt", "b.txt"});
    Write(staged.Path() / "a.txt", "half");
    Write(staged.Path() / "b.txt", "half");
  }  // an exception unwinding, say
  EXPECT_EQ(Read(out / "a.txt"), "old A");
  EXPECT_FALSE(fs::exists(out / "b.txt"));
  EXPECT_EQ(CountStartingWith(tmp.path(), ".run.staging"), 0);
}

TEST(StagedOutput, RefusesAFolderInTheWayOfAnOutputBeforeAnyWork) {
  const testing::TempDir tmp;
  const fs::path out = tmp.path() / "run";
  fs::create_directories(out / "metrics.json");
  try {
    StagedOutput staged(out.string(), {"metrics.json"});
    FAIL() << "a folder named metrics.json was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  Write(tmp.path() / "file", "x");
  EXPECT_THROW(StagedOutput((tmp.path() / "file").string(), {"a.txt"}), InputError);
}

TEST(InterruptGuard, TurnsSigintAndSigtermIntoAFlagAndRestoresTheHandlers) {
  for (const int signal : {SIGINT, SIGTERM}) {
    {
      const InterruptGuard guard;
      EXPECT_EQ(InterruptGuard::Received(), 0);
      EXPECT_NO_THROW(InterruptGuard::ThrowIfInterrupted());
      std::raise(signal);
      EXPECT_EQ(InterruptGuard::Received(), signal);
      try {
        InterruptGuard::ThrowIfInterrupted();
        FAIL() << "no Interrupted";
      } catch (const Interrupted& e) {
        EXPECT_EQ(e.signal(), signal);
        EXPECT_NE(std::string(e.what()).find("no outputs written"), std::string::npos);
      }
    }
    struct sigaction now {};
    sigaction(signal, nullptr, &now);
    EXPECT_EQ(now.sa_handler, SIG_DFL);  // gtest's own: the default
  }
}

TEST(InterruptGuard, AnInterruptedCommitWritesNothing) {
  const testing::TempDir tmp;
  const fs::path out = tmp.path() / "run";
  const InterruptGuard guard;
  StagedOutput staged(out.string(), {"a.txt"});
  Write(staged.Path() / "a.txt", "A");
  std::raise(SIGTERM);
  EXPECT_THROW(staged.Commit(), Interrupted);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace furrow
