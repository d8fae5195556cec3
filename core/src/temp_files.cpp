#include "furrow/core/temp_files.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"

namespace furrow {
namespace {

constexpr std::size_t kPathBytes = 4096;

// A slot is free (0), being filled or emptied by its guard (1), or holds a path the handler may
// remove (2). Only state 2 is read by the handler, after an acquire load.
struct Slot {
  std::atomic<int> state{0};
  char path[kPathBytes] = {};
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

Slot g_slots[kMaxTempFiles];
std::atomic<unsigned> g_next_temp{0};  // numbers the temporaries of WriteFileAtomicGuarded

void Say(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  static_cast<void>(ignored);
}

extern "C" void RemoveTempFilesAndDie(int signal_number) {
  bool removed = false;
  for (Slot& slot : g_slots) {
    if (slot.state.load(std::memory_order_acquire) == 2 && ::unlink(slot.path) == 0) removed = true;
  }
  Say(signal_number == SIGINT ? "furrow: interrupted (SIGINT)" : "furrow: terminated (SIGTERM)");
  Say(removed ? "; partial output removed\n" : "\n");
  // SA_RESETHAND restored the default action; the signal is blocked until this handler returns,
  // then ends the process with the status the shell expects.
  std::raise(signal_number);
}

// Hidden, beside the target (rename must not cross file systems), unique in this process.
std::string TempNameFor(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp." + std::to_string(::getpid()) +
                           ".g" + std::to_string(g_next_temp.fetch_add(1));
  return (p.parent_path() / name).string();
}

}  // namespace

void InstallTempFileCleanup() {
  struct sigaction action = {};
  action.sa_handler = RemoveTempFilesAndDie;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

TempFileGuard::TempFileGuard(const std::string& path) : path_(path) {
  FURROW_CHECK(path.size() < kPathBytes, "temporary path too long: " + path);
  for (slot_ = 0; slot_ < kMaxTempFiles; ++slot_) {
    int expected = 0;
    if (g_slots[slot_].state.compare_exchange_strong(expected, 1)) break;
  }
  FURROW_CHECK(slot_ < kMaxTempFiles, "more than kMaxTempFiles temporary files at once");
  Slot& slot = g_slots[slot_];
  std::memcpy(slot.path, path.c_str(), path.size() + 1);
  slot.state.store(2, std::memory_order_release);
}

TempFileGuard::~TempFileGuard() {
  g_slots[slot_].state.store(0, std::memory_order_release);
}

namespace {

/// Writes `contents` to the registered temporary of `path`; on failure removes it and throws.
void WriteTemp(const TempFileGuard& guard, const std::string& path, const std::string& contents) {
  std::ofstream out(guard.path(), std::ios::binary | std::ios::trunc);
  if (!out) throw EnvironmentError(path + ": cannot write: " + std::strerror(errno));
  out << contents;
  out.close();  // flushes; a failed write, flush or close sets failbit
  if (!out) {
    std::remove(guard.path().c_str());
    throw EnvironmentError(path + ": write failed (disk full?)");
  }
}

}  // namespace

void WriteFileAtomicGuarded(const std::string& path, const std::string& contents) {
  const TempFileGuard guard(TempNameFor(path));
  WriteTemp(guard, path, contents);
  CommitTempFile(guard.path(), path);
}

void WriteFilesAtomicGuarded(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::unique_ptr<TempFileGuard>> guards;
  try {
    for (const auto& [path, contents] : files) {
      guards.push_back(std::make_unique<TempFileGuard>(TempNameFor(path)));
      WriteTemp(*guards.back(), path, contents);
    }
  } catch (...) {
    for (const auto& guard : guards)
      std::remove(guard->path().c_str());
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i)
    CommitTempFile(guards[i]->path(), files[i].first);
}

}  // namespace furrow
