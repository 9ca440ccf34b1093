#!/usr/bin/env bash
# Hardening and portability, after the main build (build/: GCC 12, C++17, TBB), each axis of
# CI's matrix in one build:
# (1) the test suite built with Clang 14 at C++20, without TBB, warnings as errors, under
#     AddressSanitizer + UndefinedBehaviorSanitizer (build-asan), and run with ctest;
# (2) that build's tool against build/'s on a few of CGAL's meshes: the .seg files of the
#     sequential build and of the parallel one must be byte-identical;
# (3) every public header, and test/test_genericity.cpp (every FaceGraph model, three kernels,
#     both concurrency tags), with the other two pairs, GCC 12 at C++20 and Clang 14 at C++17,
#     with TBB and warnings as errors, syntax only (no code is generated);
# (4) the libFuzzer target test/fuzz/fuzz_load_and_segment.cpp built with Clang (in the
#     background during (2) and (3)) and run for MSSEG_FUZZ_SECONDS (default 60) on a copy of
#     test/fuzz/corpus, after replaying test/fuzz/regressions.
# Fails on any test failure, sanitizer report, label difference, warning, or fuzzer finding.
#
# Environment: MSSEG_JOBS (default 2), MSSEG_FUZZ_SECONDS (default 60),
#              MSSEG_ASAN_CTEST_ARGS (default '-LE slow|shared-data': slow tests and the real-mesh sweeps are skipped).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
jobs=${MSSEG_JOBS:-2}
fuzz_seconds=${MSSEG_FUZZ_SECONDS:-60}
ctest_args=${MSSEG_ASAN_CTEST_ARGS:--LE slow|shared-data}
since() { echo "$(( $(date +%s) - start )) s"; }

# clang and its libFuzzer/sanitizer runtimes, on top of what setup.sh installs.
packages=(build-essential cmake libcgal-dev libcgal-demo libeigen3-dev libtbb-dev
          libboost-graph-dev libboost-test-dev libboost-program-options-dev libpng-dev
          libosmesa6-dev nlohmann-json3-dev libopenmesh-dev clang libclang-rt-14-dev)
./scripts/install_packages.sh "${packages[@]}"

echo "== 1/4: test suite, Clang 14, C++20, no TBB, -Werror, under ASan + UBSan (build-asan)"
sanitize="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# -O1 keeps the instrumented suite fast enough; NDEBUG as in the Release build. -g1 (line
# tables only) still puts file and line in every report, and compiles a fifth faster than -g.
# The Python module stays out: an ASan-built extension cannot load into Debian's
# uninstrumented python3.
# The shared-data tests are compiled only when the suite runs them (not excluded by -LE).
shared_data_tests=ON
[[ "$ctest_args" == *-LE*shared-data* ]] && shared_data_tests=OFF
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_STANDARD=20 -DMSSEG_USE_TBB=OFF -DMSSEG_WARNINGS_AS_ERRORS=ON \
  -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DMSSEG_BUILD_EXAMPLES=OFF -DMSSEG_BUILD_BENCH=OFF -DMSSEG_BUILD_PYTHON=OFF \
  -DMSSEG_BUILD_SHARED_DATA_TESTS="$shared_data_tests"
cmake --build build-asan -j"$jobs"
if grep -rq CGAL_LINKED_WITH_TBB build-asan/test/CMakeFiles/*/flags.make; then
  echo "build-asan was meant to build without TBB" >&2
  exit 1
fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Mesa's OSMesa (msseg render) keeps allocations past OSMesaDestroyContext: see the file.
export LSAN_OPTIONS=suppressions=$PWD/test/sanitizer/lsan.supp:print_suppressions=0
# shellcheck disable=SC2086  # ctest_args is a list of arguments
ctest --test-dir build-asan --output-on-failure -j"$jobs" $ctest_args
echo "== ASan + UBSan suite done after $(since)"

# The fuzz target (one translation unit, one core) builds in the background while steps 2 and 3,
# which leave a core idle much of the time, run; step 4 waits for it.
mkdir -p build-fuzz
clang++ -std=c++20 -g -O1 -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -DCGAL_EIGEN3_ENABLED -Iinclude -I/usr/include/eigen3 \
  test/fuzz/fuzz_load_and_segment.cpp -o build-fuzz/fuzz_load_and_segment -lgmp -lmpfr \
  > build-fuzz/build.log 2>&1 &
fuzz_build=$!

echo "== 2/4: labels without TBB (build-asan/msseg) against those with TBB (build/msseg)"
meshes=build/cgal-data/data/meshes
out=build-asan/labels
rm -rf "$out" && mkdir -p "$out"
compared=0
for mesh in fandisk camel mannequin-devil elephant; do
  for charts in 20 auto; do
    for tool in build build-asan; do
      "$tool/msseg" segment "$meshes/$mesh.off" -o "$out/$mesh-$charts-$tool.ply" \
        --labels "$out/$mesh-$charts-$tool.seg" --charts "$charts" --quiet
    done
    if ! cmp "$out/$mesh-$charts-build.seg" "$out/$mesh-$charts-build-asan.seg"; then
      echo "labels differ without TBB: $mesh, --charts $charts" >&2
      exit 1
    fi
    compared=$((compared + 1))
  done
done
echo "== $compared label files identical with and without TBB, after $(since)"

echo "== 3/4: public headers and test_genericity.cpp, GCC 12 at C++20 and Clang 14 at C++17"
# One translation unit includes every public header (each is included alone by its own test
# module in the builds above); test_genericity.cpp instantiates the functions on every
# FaceGraph model, three kernels and both concurrency tags. -fsyntax-only: templates are
# instantiated and checked, no code is generated.
checks=build-asan/header-checks
rm -rf "$checks" && mkdir -p "$checks"
git ls-files 'include/msseg/*.h' | grep -v '/internal/' | sed 's|^include/\(.*\)$|#include <\1>|' \
  > "$checks/all_public_headers.cpp"
: > "$checks/list"
for pair in "g++-12 c++20" "clang++-14 c++17"; do
  for tu in "$checks/all_public_headers.cpp" test/test_genericity.cpp; do
    echo "$pair $tu" >> "$checks/list"
  done
done
syntax_check() { # compiler standard file
  "$1" -std="$2" -fsyntax-only -Wall -Wextra -Wpedantic -Werror -DCGAL_EIGEN3_ENABLED \
    -DCGAL_LINKED_WITH_TBB -DBOOST_TEST_DYN_LINK -DMSSEG_TEST_WITH_OPENMESH -Iinclude -Itest \
    -isystem /usr/include/eigen3 "$3" || { echo "syntax check failed: $*" >&2; return 1; }
  echo "checked: $*"
}
export -f syntax_check
xargs -P "$jobs" -L 1 bash -c 'syntax_check "$@"' _ < "$checks/list"
echo "== $(wc -l < "$checks/all_public_headers.cpp") public headers and test_genericity.cpp checked with both pairs after $(since)"

echo "== 4/4: libFuzzer target, ${fuzz_seconds} s (build-fuzz)"
if ! wait "$fuzz_build"; then
  cat build-fuzz/build.log
  echo "the fuzz target did not build" >&2
  exit 1
fi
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
echo "hardening: OK in $(since)"
