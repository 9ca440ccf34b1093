#!/usr/bin/env bash
# Hardening: (1) the test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (gcc)
# and run with ctest; (2) the libFuzzer target test/fuzz/fuzz_load_and_segment.cpp built with
# clang and run for MSSEG_FUZZ_SECONDS (default 60) on a copy of test/fuzz/corpus.
# Fails on any test failure, sanitizer report or fuzzer finding (crash-* files in build-fuzz).
#
# Environment: MSSEG_JOBS (default 2), MSSEG_FUZZ_SECONDS (default 60),
#              MSSEG_ASAN_CTEST_ARGS (default '-LE slow|shared-data': slow tests and the real-mesh sweeps are skipped).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
jobs=${MSSEG_JOBS:-2}
fuzz_seconds=${MSSEG_FUZZ_SECONDS:-60}
ctest_args=${MSSEG_ASAN_CTEST_ARGS:--LE slow|shared-data}

# clang and its libFuzzer/sanitizer runtimes, on top of what setup.sh installs.
packages=(build-essential cmake libcgal-dev libcgal-demo libeigen3-dev libtbb-dev
          libboost-graph-dev libboost-test-dev libboost-program-options-dev libpng-dev
          libosmesa6-dev nlohmann-json3-dev clang libclang-rt-14-dev)
./scripts/install_packages.sh "${packages[@]}"

echo "== 1/2: test suite under ASan + UBSan (build-asan)"
sanitize="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# -O1 keeps the instrumented suite fast enough; NDEBUG as in the Release build. -g1 (line
# tables only) still puts file and line in every report, and compiles a fifth faster than -g.
# The Python module stays out: an ASan-built extension cannot load into Debian's
# uninstrumented python3.
# The shared-data tests are compiled only when the suite runs them (not excluded by -LE).
shared_data_tests=ON
[[ "$ctest_args" == *-LE*shared-data* ]] && shared_data_tests=OFF
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DMSSEG_BUILD_EXAMPLES=OFF -DMSSEG_BUILD_BENCH=OFF -DMSSEG_BUILD_PYTHON=OFF \
  -DMSSEG_BUILD_SHARED_DATA_TESTS="$shared_data_tests"
cmake --build build-asan -j"$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Mesa's OSMesa (msseg render) keeps allocations past OSMesaDestroyContext: see the file.
export LSAN_OPTIONS=suppressions=$PWD/test/sanitizer/lsan.supp:print_suppressions=0
# shellcheck disable=SC2086  # ctest_args is a list of arguments
ctest --test-dir build-asan --output-on-failure -j"$jobs" $ctest_args
echo "== ASan + UBSan suite done after $(( $(date +%s) - start )) s"

echo "== 2/2: libFuzzer target, ${fuzz_seconds} s (build-fuzz)"
mkdir -p build-fuzz
clang++ -std=c++17 -g -O1 -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -DCGAL_EIGEN3_ENABLED -Iinclude -I/usr/include/eigen3 \
  test/fuzz/fuzz_load_and_segment.cpp -o build-fuzz/fuzz_load_and_segment -ltbb -lgmp -lmpfr
# libFuzzer writes new inputs to the first folder: keep the committed seeds untouched.
rm -rf build-fuzz/corpus build-fuzz/crash-* build-fuzz/timeout-* build-fuzz/oom-*
mkdir -p build-fuzz/corpus
cp test/fuzz/corpus/* build-fuzz/corpus/
# Inputs that once crashed must stay fixed: replay each of them first.
if ls test/fuzz/regressions/* >/dev/null 2>&1; then
  ./build-fuzz/fuzz_load_and_segment -timeout=10 -rss_limit_mb=2048 test/fuzz/regressions/*
fi
set +e
(cd build-fuzz && ./fuzz_load_and_segment -max_total_time="$fuzz_seconds" -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 corpus > fuzz.log 2>&1)
status=$?
set -e
grep -v "^#[0-9]" build-fuzz/fuzz.log | tail -n 40
if [ "$status" -ne 0 ] || ls build-fuzz/crash-* build-fuzz/timeout-* build-fuzz/oom-* >/dev/null 2>&1; then
  echo "fuzzer found a problem: see build-fuzz/fuzz.log and the crash-*/timeout-*/oom-* inputs" >&2
  exit 1
fi
grep -E "stat::number_of_executed_units|Done [0-9]+ runs" build-fuzz/fuzz.log || true
echo "hardening: OK in $(( $(date +%s) - start )) s"
