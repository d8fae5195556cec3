// furrow_fuzz_replay TARGET PATH... [--mutate-s SECONDS] [--seed N]: the fuzz targets without
// libFuzzer (any compiler; the ASan + UBSan unit tests run it). Runs every file given (folders:
// every file in them, recursively; names ending in .pending are skipped: reproducers of known
// findings not fixed yet), then, for SECONDS, deterministic random mutations of those inputs (bit
// flips, byte insert/delete/overwrite with boundary values, numbers of extreme size put in
// text, chunks duplicated, truncation). Prints one line: inputs and mutations run. A finding
// (crash, sanitizer report, escaping exception) ends the process with the input that caused it
// saved to <temp>/furrow-fuzz-finding-TARGET-PID, whose path is printed. The libraries' own
// stderr lines (libpng, OpenCV) are discarded; sanitizer reports and ours still reach stderr.
// Each target source is compiled with LLVMFuzzerTestOneInput renamed to FurrowFuzz_<target>
// (fuzz/CMakeLists.txt), so that one executable holds them all.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#define FURROW_FUZZ_TARGET(name) \
  extern "C" int FurrowFuzz_##name(const std::uint8_t* data, std::size_t size);
#include "fuzz_targets.inc"
#undef FURROW_FUZZ_TARGET

extern "C" void __sanitizer_set_report_fd(void* fd) __attribute__((weak));
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace {

namespace fs = std::filesystem;
using Entry = int (*)(const std::uint8_t*, std::size_t);

struct Target {
  const char* name;
  Entry entry;
};
constexpr Target kTargets[] = {
#define FURROW_FUZZ_TARGET(name) {#name, FurrowFuzz_##name},
#include "fuzz_targets.inc"
#undef FURROW_FUZZ_TARGET
};

// What a crash handler needs; set once before the first input (the one state of this program).
struct Finding {
  int report_fd = 2;
  char path[512] = {};
  const std::string* input = nullptr;
};
Finding finding;

void Say(const char* text) {
  const ssize_t written = write(finding.report_fd, text, std::strlen(text));
  (void)written;
}

/// Saves the input being run (async-signal-safe: open, write, close).
void SaveInput() {
  if (!finding.input) return;
  const int fd = open(finding.path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  const ssize_t written = write(fd, finding.input->data(), finding.input->size());
  (void)written;
  close(fd);
  Say("fuzz: finding; its input is saved as ");
  Say(finding.path);
  Say("\n");
  finding.input = nullptr;
}

void OnSignal(int signal) {
  SaveInput();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void OnTerminate() {
  try {
    if (std::current_exception()) std::rethrow_exception(std::current_exception());
  } catch (const std::exception& e) {
    Say("fuzz: uncaught exception: ");
    Say(e.what());
    Say("\n");
  } catch (...) {
    Say("fuzz: uncaught exception of a type not derived from std::exception\n");
  }
  SaveInput();
  std::abort();
}

/// Keeps stderr for findings only: our lines (and sanitizer reports, when built with them) go
/// to a copy of it; what the libraries write there (libpng, libjpeg, OpenCV) is discarded.
void QuietStderr() {
  finding.report_fd = dup(2);
  if (finding.report_fd < 0) {
    finding.report_fd = 2;
    return;
  }
  if (__sanitizer_set_report_fd) {
    __sanitizer_set_report_fd(
        reinterpret_cast<void*>(static_cast<std::intptr_t>(finding.report_fd)));
  }
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) {
    dup2(null, 2);
    close(null);
  }
}

void InstallHandlers(const std::string& target) {
  const std::string path = (fs::temp_directory_path() /
                            ("furrow-fuzz-finding-" + target + "-" + std::to_string(getpid())))
                               .string();
  std::snprintf(finding.path, sizeof(finding.path), "%s", path.c_str());
  std::set_terminate(OnTerminate);
  for (const int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
    std::signal(s, OnSignal);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(SaveInput);
}

std::vector<std::string> InputFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    if (fs::is_directory(p)) {
      for (const auto& entry : fs::recursive_directory_iterator(p)) {
        if (entry.is_regular_file()) files.push_back(entry.path().string());
      }
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "furrow_fuzz_replay: %s: no such file or folder\n", p.c_str());
      std::exit(2);
    }
  }
  files.erase(
      std::remove_if(files.begin(), files.end(),
                     [](const std::string& f) { return fs::path(f).extension() == ".pending"; }),
      files.end());
  std::sort(files.begin(), files.end());
  return files;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

/// Deterministic mutations (the same seed and inputs give the same sequence).
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string Mutate(std::string s) {
    const int count = 1 + static_cast<int>(Below(4));
    for (int i = 0; i < count; ++i)
      MutateOnce(&s);
    if (s.size() > kMaxBytes) s.resize(kMaxBytes);
    return s;
  }

 private:
  static constexpr std::size_t kMaxBytes = 1 << 20;

  std::size_t Below(std::size_t n) { return n == 0 ? 0 : rng_() % n; }

  void MutateOnce(std::string* s) {
    static const char kBytes[] = {'\0', '\xff', '\x7f', '\x80', '0', '1', '9', '-',
                                  '.',  'e',    ' ',    '\n',   ',', ':', '#', '['};
    static const char* const kNumbers[] = {"0",
                                           "-1",
                                           "1e308",
                                           "-1e308",
                                           "1e-320",
                                           "nan",
                                           "inf",
                                           "-inf",
                                           "2147483647",
                                           "2147483648",
                                           "-2147483649",
                                           "4294967296",
                                           "1e18",
                                           "9223372036854775808",
                                           "99999999999999999999999",
                                           "0x7fffffff",
                                           "1.5",
                                           "1e9"};
    static const std::uint32_t kWords[] = {
        0, 1, 0x7f, 0x80, 0xff, 0xffff, 0x7fffffff, 0x80000000, 0xffffffff, 0x10000, 0x1000000};
    const std::size_t n = s->size();
    switch (Below(8)) {
      case 0:  // flip a bit
        if (n > 0) (*s)[Below(n)] ^= static_cast<char>(1 << Below(8));
        break;
      case 1:  // insert a byte
        s->insert(s->begin() + static_cast<std::ptrdiff_t>(Below(n + 1)),
                  Below(2) ? kBytes[Below(sizeof(kBytes))] : static_cast<char>(Below(256)));
        break;
      case 2:  // delete a few bytes
        if (n > 0) s->erase(Below(n), 1 + Below(8));
        break;
      case 3:  // overwrite a byte with a boundary value
        if (n > 0) (*s)[Below(n)] = kBytes[Below(sizeof(kBytes))];
        break;
      case 4: {  // a number of extreme size, in place of the digits at a random place or inserted
        const std::string number = kNumbers[Below(std::size(kNumbers))];
        std::size_t at = Below(n + 1), end = at;
        while (end < n && std::strchr("0123456789.eE+-", (*s)[end]) && (*s)[end] != '\0')
          ++end;
        s->replace(at, end - at, number);
        break;
      }
      case 5:  // a 32-bit boundary value, little endian
        if (n >= 4) {
          const std::uint32_t w = kWords[Below(std::size(kWords))];
          std::memcpy(&(*s)[Below(n - 3)], &w, 4);
        }
        break;
      case 6:  // duplicate a chunk somewhere
        if (n > 0) {
          const std::size_t from = Below(n), len = 1 + Below(std::min<std::size_t>(n - from, 256));
          s->insert(Below(n + 1), s->substr(from, len));
        }
        break;
      default:  // truncate
        s->resize(Below(n + 1));
        break;
    }
  }

  std::mt19937_64 rng_;
};

int Usage() {
  std::fprintf(stderr,
               "usage: furrow_fuzz_replay TARGET PATH... [--mutate-s SECONDS] [--seed N]\n"
               "targets:");
  for (const Target& t : kTargets)
    std::fprintf(stderr, " %s", t.name);
  std::fprintf(stderr, "\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage();
  const Target* target = nullptr;
  for (const Target& t : kTargets) {
    if (std::strcmp(t.name, argv[1]) == 0) target = &t;
  }
  if (!target) return Usage();
  double mutate_s = 0.0;
  std::uint64_t seed = 1;
  std::vector<std::string> paths;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--mutate-s" || arg == "--seed") && i + 1 < argc) {
      const char* value = argv[++i];
      if (arg == "--mutate-s") mutate_s = std::atof(value);
      if (arg == "--seed") seed = std::strtoull(value, nullptr, 10);
    } else if (arg.rfind("--", 0) == 0) {
      return Usage();
    } else {
      paths.push_back(arg);
    }
  }
  std::vector<std::string> inputs;
  for (const std::string& file : InputFiles(paths))
    inputs.push_back(ReadFile(file));
  if (inputs.empty()) inputs.emplace_back();

  InstallHandlers(target->name);
  QuietStderr();
  const auto run = [&](const std::string& input) {
    finding.input = &input;
    target->entry(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    finding.input = nullptr;
  };
  for (const std::string& input : inputs)
    run(input);
  Mutator mutator(seed);
  std::size_t mutations = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (elapsed() < mutate_s) {
    const std::string mutant = mutator.Mutate(inputs[mutations % inputs.size()]);
    run(mutant);
    ++mutations;
  }
  std::printf("%s: %zu inputs, %zu mutations in %.1f s (seed %llu)\n", target->name, inputs.size(),
              mutations, elapsed(), static_cast<unsigned long long>(seed));
  return 0;
}
