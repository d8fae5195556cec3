#include "furrow/core/staged_output.hpp"

#include <unistd.h>

#include <system_error>

#include "furrow/core/errors.hpp"

namespace furrow {
namespace fs = std::filesystem;
namespace {

// The one piece of process state here: a signal handler can only talk through a static
// sig_atomic_t. It is written by the handler and read by InterruptGuard::Received().
volatile std::sig_atomic_t g_received_signal = 0;

extern "C" void OnInterrupt(int signal) {
  g_received_signal = signal;
  std::signal(signal, SIG_DFL);  // a second Ctrl-C ends the process at once
}

void Install(int signal, struct sigaction* old) {
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(signal, &action, old);
}

/// Blocks SIGINT and SIGTERM while alive: the move into place is not cut in half.
class SignalsBlocked {
 public:
  SignalsBlocked() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsBlocked() { sigprocmask(SIG_SETMASK, &old_, nullptr); }
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;

 private:
  sigset_t old_;
};

std::string SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace

Interrupted::Interrupted(int signal, const std::string& consequence)
    : std::runtime_error("interrupted by " + SignalName(signal) + "; " + consequence),
      signal_(signal) {}

InterruptGuard::InterruptGuard() {
  g_received_signal = 0;
  Install(SIGINT, &old_int_);
  Install(SIGTERM, &old_term_);
  // A file size limit (ulimit -f) is then a write error that the writers report and clean up,
  // not a kill that leaves the staging folder behind.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, &old_xfsz_);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  sigaction(SIGXFSZ, &old_xfsz_, nullptr);
}

int InterruptGuard::Received() {
  return g_received_signal;
}

void InterruptGuard::ThrowIfInterrupted() {
  if (const int s = Received()) throw Interrupted(s);
}

StagedOutput::StagedOutput(std::string dir, std::vector<std::string> names)
    : dir_(fs::absolute(fs::path(std::move(dir))).lexically_normal()), names_(std::move(names)) {
  if (dir_.filename().empty()) dir_ = dir_.parent_path();
  Check();
}

StagedOutput::~StagedOutput() {
  if (staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedOutput::Check() const {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
    throw InputError(dir_.string(), "", "the output folder exists and is not a folder");
  }
  for (const std::string& name : names_) {
    const fs::path p = dir_ / name;
    if (fs::exists(fs::symlink_status(p, ec)) && !fs::is_regular_file(fs::symlink_status(p, ec))) {
      throw InputError(p.string(), "",
                       "is in the way of an output: not a regular file (remove it or choose "
                       "another output folder)");
    }
  }
}

const fs::path& StagedOutput::Path() {
  if (!staging_.empty()) return staging_;
  std::error_code ec;
  fs::create_directories(dir_.parent_path(), ec);
  if (ec) {
    throw EnvironmentError("cannot create " + dir_.parent_path().string() + ": " + ec.message());
  }
  const fs::path staging = dir_.parent_path() / ("." + dir_.filename().string() + ".staging." +
                                                 std::to_string(getpid()));
  fs::remove_all(staging, ec);
  fs::create_directory(staging, ec);
  if (ec) throw EnvironmentError("cannot create " + staging.string() + ": " + ec.message());
  staging_ = staging;
  return staging_;
}

std::string StagedOutput::InOutputTerms(const std::string& message) const {
  if (staging_.empty()) return message;
  const std::string from = staging_.string(), to = dir_.string();
  std::string out = message;
  for (std::size_t at = out.find(from); at != std::string::npos;
       at = out.find(from, at + to.size()))
    out.replace(at, from.size(), to);
  return out;
}

void StagedOutput::Commit() {
  InterruptGuard::ThrowIfInterrupted();
  Path();
  Check();  // again: the folder may have changed while the command worked
  const SignalsBlocked blocked;
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    fs::rename(staging_, dir_, ec);
    if (ec)
      throw EnvironmentError("cannot move the outputs into " + dir_.string() + ": " + ec.message());
    staging_.clear();
    return;
  }
  for (const std::string& name : names_) {
    const fs::path from = staging_ / name, to = dir_ / name;
    if (fs::exists(from, ec)) {
      fs::rename(from, to, ec);
      if (ec)
        throw EnvironmentError("cannot move " + from.string() + " to " + to.string() + ": " +
                               ec.message());
    } else if (fs::exists(fs::symlink_status(to, ec))) {
      fs::remove(to, ec);  // an earlier run's file this run does not write
      if (ec)
        throw EnvironmentError("cannot remove the earlier " + to.string() + ": " + ec.message());
    }
  }
  fs::remove_all(staging_, ec);
  staging_.clear();
}

}  // namespace furrow
