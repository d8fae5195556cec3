#!/usr/bin/env bash
# furrow.sh: set-up, build and run furrow with one command (see README.md).
#   ./furrow.sh demo   install what is missing, build Release, run `furrow demo`: simulate the
#                      default field (cached in build/sim-cache), reconstruct it with and without
#                      loops, write furrow-demo/ (report.html, metrics.json, ...)
#   ./furrow.sh test   install what is missing (also chromium, for the report's browser test),
#                      build, run the whole test suite: the e2e tests in Release (the unit tests
#                      not built there), then the unit tests under ASan + UBSan (Debug, benchmarks
#                      not built)
#   ./furrow.sh build  install what is missing and build Release only
#   ./furrow.sh fuzz [SECONDS [TARGET...]]
#                      install clang-14 and libFuzzer, build the fuzz targets of fuzz/ (build-fuzz:
#                      clang, libFuzzer + ASan + UBSan, release with debug info) and run each
#                      (or the TARGETs named) SECONDS (default 60) over a copy of its seeds, plus
#                      ../shared/data files as extra seeds when present; prints per target the
#                      executions and findings (inputs in build-fuzz/fuzz-run/TARGET/findings/),
#                      exit 1 on any finding; FURROW_FUZZ_RUNS=N stops each after N executions
# Every build here is a unity build (-DFURROW_UNITY=ON: libraries and tests, 8 sources a batch),
# about a fifth less time from scratch (267 s instead of about 330 s for Release on 2 cores).
# Installing is idempotent: packages already present are not touched, and nothing is printed.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake pkg-config libopencv-dev libeigen3-dev libceres-dev
          libsuitesparse-dev libyaml-cpp-dev libgtest-dev libcli11-dev zlib1g-dev
          librosbag-storage-dev libroslz4-dev libsensor-msgs-dev libgeometry-msgs-dev
          libnav-msgs-dev libbz2-dev python3-ament-package)
TEST_PACKAGES=(chromium)
JOBS=$(nproc 2>/dev/null || echo 2)
BUILD_DIR=${FURROW_BUILD_DIR:-build}
ASAN_DIR=${FURROW_ASAN_DIR:-build-asan}
FUZZ_DIR=${FURROW_FUZZ_DIR:-build-fuzz}
FUZZ_PACKAGES=(clang-14 libfuzzer-14-dev)
SHARED=../shared/data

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

build_release() {  # build_release [cmake --build args]: everything (tests and benchmarks too)
  configure "$BUILD_DIR" Release -DFURROW_UNITY=ON -DFURROW_E2E_ONLY=OFF
  cmake --build "$BUILD_DIR" -j "$JOBS" "$@"
}

run_tests() {
  # The Release build compiles only what the e2e tests need (and the benchmarks, so that they are
  # compiled too): the unit tests are compiled once, under the sanitizers.
  configure "$BUILD_DIR" Release -DFURROW_UNITY=ON -DFURROW_E2E_ONLY=ON
  cmake --build "$BUILD_DIR" -j "$JOBS"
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

fuzz_max_len() {  # the largest input libFuzzer makes for a target, bytes
  case $1 in
    rosbag | bag_check | vocab_gzip) echo 65536 ;;
    image | vocab_*) echo 16384 ;;
    g2o | trajectory_* | times) echo 8192 ;;
    *) echo 4096 ;;
  esac
}

fuzz_shared_seeds() {  # files of ../shared/data that are extra seeds of a target (never copied
  local d=$SHARED        # into the repository; absent on a fresh clone)
  case $1 in
    g2o) echo "$d/pose_graphs/tinyGrid3D.g2o $d/pose_graphs/smallGrid3D.g2o $d/pose_graphs/intel.g2o" ;;
    trajectory_tum) echo "$d/stereo/kitti_raw_2011_09_26/groundtruth_cam0_rect.tum" ;;
    trajectory_kitti) echo "$d/trajectories/kitti00/KITTI_00_gt.txt" ;;
    trajectory_euroc) echo "$d/stereo/euroc_micro_V101/V101_leftcam_groundtruth.txt" ;;
    times) echo "$d/trajectories/kitti00/KITTI_00_gt_times.txt" ;;
    calib_euroc) echo "$d/stereo/euroc_micro_V101/mav0/cam0/sensor.yaml" ;;
    calib_kitti_raw) echo "$d/stereo/kitti_raw_2011_09_26/calib_cam_to_cam.txt" ;;
    oxts) echo "$d/stereo/kitti_raw_2011_09_26/oxts/data/0000000003.txt" ;;
    image) echo "$d/stereo/kitti_pair/disparity.png" ;;
    vocab_gzip) echo "$d/vocab/dbow2_small_voc.yml.gz" ;;
    rosbag | bag_check) echo "$d/rosbag/evo_ROS_example.bag" ;;
  esac
}

fuzz_one() {  # fuzz_one TARGET SECONDS: prints one line; returns 1 on a finding
  local target=$1 seconds=$2 run="$FUZZ_DIR/fuzz-run/$1" f seeds=$1
  [ "$target" = bag_check ] && seeds=rosbag  # the bag checker alone, on the bag reader's seeds
  rm -rf "$run"
  mkdir -p "$run/corpus" "$run/findings"
  cp fuzz/corpus/"$seeds"/* "$run/corpus/"
  for f in fuzz/regressions/"$seeds"/* $(fuzz_shared_seeds "$target"); do
    [ -f "$f" ] && [ "${f%.pending}" = "$f" ] && cp "$f" "$run/corpus/"  # not known findings
  done
  local rc=0 start=$SECONDS options=()
  # FURROW_FUZZ_KEEP_GOING=1: run the whole time past findings (libFuzzer's fork mode), e.g. for
  # a target with known findings whose fix is pending.
  [ "${FURROW_FUZZ_KEEP_GOING:-0}" = 1 ] &&
    options=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  # FURROW_FUZZ_RUNS=N: stop after N executions (or SECONDS, whichever comes first), e.g. 1000000
  # for the documented long run.
  [ -n "${FURROW_FUZZ_RUNS:-}" ] && options+=(-runs="$FURROW_FUZZ_RUNS")
  # -close_fd_mask=2: the libraries' own stderr lines (libpng, OpenCV) are dropped; libFuzzer's
  # and the sanitizers' reports still reach the log.
  "$FUZZ_DIR/fuzz/furrow_fuzz_$target" -max_total_time="$seconds" -max_len="$(fuzz_max_len "$target")" \
    -timeout=10 -rss_limit_mb=2048 -close_fd_mask=2 -print_final_stats=1 \
    -artifact_prefix="$run/findings/" "${options[@]}" "$run/corpus" >"$run/log" 2>&1 || rc=$?
  local execs seconds_run=$((SECONDS - start)) findings
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/log" | tail -1)
  [ -z "$execs" ] && execs=$(sed -n 's/^#\([0-9]*\).*/\1/p' "$run/log" | tail -1)
  findings=$(find "$run/findings" -type f ! -name 'slow-unit-*' | wc -l)
  [ "$rc" -ne 0 ] && [ "$findings" -eq 0 ] && findings=1  # died without an artifact
  printf '%-18s %10s executions in %4s s, %s finding(s)%s\n' "$target" "${execs:-?}" \
    "$seconds_run" "$findings" \
    "$([ "$findings" -gt 0 ] && echo ": see $run/log and $run/findings/")"
  [ "$findings" -eq 0 ]
}

run_fuzz() {  # run_fuzz [SECONDS [TARGET...]]
  local seconds=${1:-60}
  [ $# -gt 0 ] && shift
  CC=clang-14 CXX=clang++-14 configure "$FUZZ_DIR" RelWithDebInfo -DFURROW_FUZZ=ON \
    -DFURROW_BUILD_TESTS=OFF -DFURROW_BUILD_BENCH=OFF -DFURROW_UNITY=ON
  cmake --build "$FUZZ_DIR" -j "$JOBS" --target furrow_fuzz_targets
  local targets=("$@") t failed=0
  if [ ${#targets[@]} -eq 0 ]; then
    for t in "$FUZZ_DIR"/fuzz/furrow_fuzz_*; do
      [ -x "$t" ] && targets+=("${t##*/furrow_fuzz_}")
    done
  fi
  echo "== libFuzzer, $seconds s per target"
  for t in "${targets[@]}"; do
    fuzz_one "$t" "$seconds" || failed=1
  done
  return $failed
}

case "${1:-}" in
  demo) install_deps && run_demo ;;
  test) install_deps "${TEST_PACKAGES[@]}" && run_tests ;;
  build) install_deps && build_release ;;
  fuzz) shift && install_deps "${FUZZ_PACKAGES[@]}" && run_fuzz "$@" ;;
  *)
    echo "usage: ./furrow.sh demo|test|build|fuzz [SECONDS [TARGET...]]" >&2
    exit 2
    ;;
esac
