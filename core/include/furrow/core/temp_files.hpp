// Temporary files that an interrupted command removes. A command that writes its outputs through
// temporaries registers each one while it exists (TempFileGuard, or WriteFileAtomicGuarded, the
// registered twin of WriteFileAtomic); after InstallTempFileCleanup, SIGINT and SIGTERM remove the
// registered files, say so on stderr and end the process by the same signal, so the shell sees
// an interruption and no half-written file is left. The registry is the one process-wide mutable
// state of furrow: a signal handler can reach nothing else. The handler does async-signal-safe
// work only (atomic loads, unlink, write, raise).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace furrow {

/// Temporary files registered at once, at most (more is a bug: FURROW_CHECK).
inline constexpr std::size_t kMaxTempFiles = 16;

/// Installs the SIGINT/SIGTERM handlers (again is harmless) and ignores SIGXFSZ, so that a file
/// size limit is a write error the writers report and clean up instead of a kill.
void InstallTempFileCleanup();

/// Registers `path` for removal on SIGINT/SIGTERM while this object lives; register before the
/// file is created, so that no signal falls between creating and registering.
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::string& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t slot_ = 0;
};

/// WriteFileAtomic (atomic_file.hpp) whose hidden temporary beside `path` is registered while it
/// exists: a write error (disk full) removes it and throws EnvironmentError naming `path`; a
/// signal removes it; `path` itself is only ever the old file or the whole new one.
void WriteFileAtomicGuarded(const std::string& path, const std::string& contents);

/// Several files, all or none: every temporary is written first, and the files are put in place
/// only when all of them are complete; a write error removes the temporaries and throws
/// EnvironmentError naming the file, with no file of the set changed. At most kMaxTempFiles files
/// (the renames, after every write succeeded, can only fail with the file system itself).
void WriteFilesAtomicGuarded(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace furrow
