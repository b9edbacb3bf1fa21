#!/usr/bin/env bash
# ThreadSanitizer run of the DEM tests with an OpenMP runtime TSan understands:
#   tools/tsan.sh [ctest regex, default 'dem:']
# GCC's libgomp is not instrumented, so TSan cannot see its fork/join and barriers and reports
# false races around every parallel region. LLVM's libomp implements the GOMP_* entry points
# that g++ -fopenmp emits, and its OMPT tool Archer (libarcher.so) tells TSan about OpenMP's
# synchronisation. So: compile with g++ -fsanitize=thread -fopenmp as usual, link libomp instead
# of libgomp (CMake option PROPPANT_TSAN_LIBOMP), load Archer through OMP_TOOL_LIBRARIES, and
# let TSan ignore the uninstrumented runtime (ignore_noninstrumented_modules=1, Archer's README).
# Needs clang's OpenMP runtime: Debian/Ubuntu package libomp-14-dev (/usr/lib/llvm-14/lib).
# Environment: BUILD (build directory, default build-tsan), LLVM_LIB (default /usr/lib/llvm-14/lib).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$top/build-tsan}
llvm=${LLVM_LIB:-/usr/lib/llvm-14/lib}
regex=${1:-dem:}
for f in "$llvm/libomp.so" "$llvm/libarcher.so"; do
  [ -e "$f" ] || { echo "tsan.sh: $f missing (install libomp-14-dev)" >&2; exit 1; }
done
mkdir -p "$build"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPROPPANT_TSAN=ON \
  -DPROPPANT_TSAN_LIBOMP=ON -DPROPPANT_LIBOMP="$llvm/libomp.so" > "$build/tsan_cmake.log"
module=${regex%%:*}
cmake --build "$build" -j2 --target "test_${module:-dem}"
if ldd "$build/tests/test_${module:-dem}" | grep -q libgomp; then
  echo "tsan.sh: the test binary still links libgomp" >&2; exit 1
fi
cd "$build"
# 2 threads in every OpenMP region; Archer's verbose line confirms it is active.
export OMP_NUM_THREADS=2 OMP_TOOL_LIBRARIES="$llvm/libarcher.so" ARCHER_OPTIONS="verbose=1"
export TSAN_OPTIONS="ignore_noninstrumented_modules=1 halt_on_error=0 exitcode=66"
ctest -R "$regex" -V --timeout 1200 > "$build/tsan_ctest.log" 2>&1 || true
grep -E '^[0-9]+/[0-9]+ Test|tests passed|tests failed' "$build/tsan_ctest.log" || true
races=$(grep -c 'WARNING: ThreadSanitizer' "$build/tsan_ctest.log" || true)
archer=$(grep -c 'Archer detected OpenMP application with TSan' "$build/tsan_ctest.log" || true)
echo "tsan.sh: $races ThreadSanitizer reports; Archer active in $archer test processes"
grep -q '100% tests passed' "$build/tsan_ctest.log" && [ "$races" -eq 0 ]
