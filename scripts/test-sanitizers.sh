#!/usr/bin/env bash
# Builds everything with AddressSanitizer (+ LeakSanitizer) and UndefinedBehaviorSanitizer in a
# separate build directory and runs the whole ctest suite there; exits non-zero on any failure or
# sanitizer report (UBSan halts on the first error instead of printing and going on). The Python
# tests run with the sanitizer runtimes preloaded into python3, without leak checking.
#
#   bash scripts/test-sanitizers.sh [extra cmake arguments...]
#   CAPKIT_SANITIZE_DIR=dir   build directory (default build-sanitize/ beside build/)
#   CAPKIT_JOBS=n             parallel compile and test jobs (default: all cores)
#
# The flags are passed through CXXFLAGS/LDFLAGS, so every CMake project configured during the tests
# (the find_package consumer of tests/install) is instrumented the same way. -O1 keeps the suite's
# run time reasonable (it is 2-4 times slower than Release); NDEBUG as in Release.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CAPKIT_SANITIZE_DIR:-$root/build-sanitize}"
jobs="${CAPKIT_JOBS:-$(nproc)}"

export CXXFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
export LDFLAGS="-fsanitize=address,undefined"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" "$@"
cmake --build "$build" -j"$jobs"
cd "$build"
ctest --output-on-failure -j"$jobs" --timeout 1800 -LE python
# The Python suite loads the instrumented module into Debian's (uninstrumented) python3: the
# sanitizer runtimes must come first, so they are preloaded. Leaks are not checked there (the
# interpreter keeps its objects until exit, by design); the C++ suites above check ours.
if [ -n "$(ctest -N -L python | grep 'Test #')" ]; then
  LD_PRELOAD="$(${CXX:-c++} -print-file-name=libasan.so) $(${CXX:-c++} -print-file-name=libubsan.so)" \
    ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
    ctest --output-on-failure -j"$jobs" --timeout 1800 -L python
fi
