#!/usr/bin/env bash
# ThreadSanitizer run of the DEM tests with an OpenMP runtime TSan understands:
#   tools/tsan.sh            # dem/, the DEM scenes of verify/dem/ and tests/dem only (minutes)
#   FULL=1 tools/tsan.sh     # the CMake test_dem target and `ctest -R 'dem:'` (also builds lbm/
#                            # and coupling/ with TSan: over half an hour on 2 busy cores)
# GCC's libgomp is not instrumented, so TSan cannot see its fork/join and barriers and reports
# false races around every parallel region. LLVM's libomp implements the GOMP_* entry points
# that g++ -fopenmp emits, and its OMPT tool Archer (libarcher.so) tells TSan about OpenMP's
# synchronisation. So: compile with g++ -fsanitize=thread -fopenmp as usual, link libomp instead
# of libgomp (CMake option PROPPANT_TSAN_LIBOMP), load Archer through OMP_TOOL_LIBRARIES, and
# let TSan ignore the uninstrumented runtime (ignore_noninstrumented_modules=1, Archer's README).
# Needs clang's OpenMP runtime: Debian/Ubuntu package libomp-14-dev (/usr/lib/llvm-14/lib).
# Environment: BUILD (build directory, default build-tsan), LLVM_LIB (default /usr/lib/llvm-14/lib),
# SKIP (extended regex of test-case names not to run in the dem-only mode, default none).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$top/build-tsan}
llvm=${LLVM_LIB:-/usr/lib/llvm-14/lib}
for f in "$llvm/libomp.so" "$llvm/libarcher.so"; do
  [ -e "$f" ] || { echo "tsan.sh: $f missing (install libomp-14-dev)" >&2; exit 1; }
done
mkdir -p "$build"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPROPPANT_TSAN=ON \
  -DPROPPANT_TSAN_LIBOMP=ON -DPROPPANT_LIBOMP="$llvm/libomp.so" > "$build/tsan_cmake.log"
# 2 threads in every OpenMP region; Archer's verbose line shows that it is active.
export OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive
export OMP_TOOL_LIBRARIES="$llvm/libarcher.so" ARCHER_OPTIONS="verbose=1"
export TSAN_OPTIONS="ignore_noninstrumented_modules=1 exitcode=66"
log="$build/tsan_dem.log"
if [ "${FULL:-0}" = 1 ]; then
  cmake --build "$build" -j2 --target test_dem
  bin="$build/tests/test_dem"
  ldd "$bin" | grep -q libgomp && { echo "tsan.sh: $bin links libgomp" >&2; exit 1; }
  (cd "$build" && ctest -R 'dem:' -V --timeout 3600 > "$log" 2>&1) || true
else
  # The same tests and flags as the CMake target, without lbm/ and coupling/ (tests/dem links
  # dem/ and the DEM scenes only).
  cmake --build "$build" -j2 --target proppant_verify_dem
  bin="$build/tests/test_dem_only"
  mkdir -p "$build/tests/dem_only"
  objs=()
  for src in "$top/tests/main.cpp" "$top"/tests/dem/*.cpp; do
    obj="$build/tests/dem_only/$(basename "$src" .cpp).o"
    if [ ! -e "$obj" ] || [ "$src" -nt "$obj" ] || [ "$build/dem/libproppant_dem.a" -nt "$obj" ]; then
      echo "c++ $src"
      c++ -I"$top" -isystem /usr/include/eigen3 -O2 -g -fsanitize=thread -fno-omit-frame-pointer \
        -fopenmp -std=c++20 -c "$src" -o "$obj" &
      [ "$(jobs -r | wc -l)" -ge 2 ] && wait -n
    fi
    objs+=("$obj")
  done
  wait
  c++ -fsanitize=thread "${objs[@]}" "$build/verify/libproppant_verify_dem.a" "$build/dem/libproppant_dem.a" "$llvm/libomp.so" \
    -Wl,-rpath,"$llvm" -o "$bin"
  ldd "$bin" | grep -q libgomp && { echo "tsan.sh: $bin links libgomp" >&2; exit 1; }
  # One process per test case, as ctest runs them.
  : > "$log"
  fails=0
  while IFS= read -r tc; do
    if [ -n "${SKIP:-}" ] && [[ "$tc" =~ $SKIP ]]; then echo "skipped $tc"; echo "skipped $tc" >> "$log"; continue; fi
    # doctest splits filters at commas: escape them as ctest does.
    if "$bin" "--test-case=${tc//,/\\,}" >> "$log" 2>&1; then echo "passed  $tc"; else echo "FAILED  $tc"; fails=$((fails + 1)); fi
  done < <("$bin" --list-test-cases --no-version | sed -n 's/^\(.*[^ ]\) *$/\1/p' | grep -v '^\[doctest\]' | grep -v '^=*$')
  echo "tsan.sh: $fails test cases failed" >> "$log"
fi
races=$(grep -c 'WARNING: ThreadSanitizer' "$log" || true)
archer=$(grep -c 'Archer detected OpenMP application with TSan' "$log" || true)
echo "tsan.sh: $races ThreadSanitizer reports; Archer active in $archer test processes; log $log"
[ "$races" -eq 0 ] && ! grep -qE '\*\*\*Failed|\*\*\*Timeout|[1-9][0-9]* test cases failed' "$log"
