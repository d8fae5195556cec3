#!/usr/bin/env bash
# furrow.sh: set-up, build and run furrow with one command (see README.md).
#   ./furrow.sh demo   install what is missing, build Release, run `furrow demo`: simulate the
#                      default field (cached in build/sim-cache), reconstruct it with and without
#                      loops, write furrow-demo/ (report.html, metrics.json, ...)
#   ./furrow.sh test   install what is missing (also chromium, for the report's browser test),
#                      build, run the whole test suite: the e2e tests in Release, then the unit
#                      tests under ASan + UBSan (Debug, benchmarks not built)
#   ./furrow.sh build  install what is missing and build Release only
# Every build here is a unity build (-DFURROW_UNITY=ON: libraries and tests, 8 sources a batch),
# about a fifth less time from scratch (267 s instead of about 330 s for Release on 2 cores).
# Installing is idempotent: packages already present are not touched, and nothing is printed.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake pkg-config libopencv-dev libeigen3-dev libceres-dev
          libsuitesparse-dev libyaml-cpp-dev libgtest-dev libcli11-dev
          librosbag-storage-dev libroslz4-dev libsensor-msgs-dev libgeometry-msgs-dev
          libnav-msgs-dev libbz2-dev python3-ament-package)
TEST_PACKAGES=(chromium)
JOBS=$(nproc 2>/dev/null || echo 2)
BUILD_DIR=${FURROW_BUILD_DIR:-build}
ASAN_DIR=${FURROW_ASAN_DIR:-build-asan}

install_deps() {  # install_deps [extra packages]
  local missing=() p
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  echo "furrow.sh: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

configure() {  # configure DIR BUILD_TYPE [extra cmake args]
  local dir=$1 type=$2
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE="$type" "$@" >/dev/null
}

build_release() {
  configure "$BUILD_DIR" Release -DFURROW_UNITY=ON
  cmake --build "$BUILD_DIR" -j "$JOBS" "$@"
}

run_tests() {
  build_release
  # Every test once: the long end-to-end runs optimised, the unit tests under the sanitizers.
  echo "== End-to-end tests (Release)"
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" -L e2e
  echo "== Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (Debug)"
  configure "$ASAN_DIR" Debug -DFURROW_SANITIZE=ON -DFURROW_BUILD_BENCH=OFF -DFURROW_UNITY=ON
  cmake --build "$ASAN_DIR" -j "$JOBS"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$ASAN_DIR" --output-on-failure -j "$JOBS" -L unit
}

run_demo() {
  build_release --target furrow
  "$BUILD_DIR/apps/furrow" demo
}

case "${1:-}" in
  demo) install_deps && run_demo ;;
  test) install_deps "${TEST_PACKAGES[@]}" && run_tests ;;
  build) install_deps && build_release ;;
  *)
    echo "usage: ./furrow.sh demo|test|build" >&2
    exit 2
    ;;
esac
