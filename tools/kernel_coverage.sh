#!/usr/bin/env bash
# Lists the LBM kernel instances the test suite selects and writes them to lbm/kernels_sanitizer.txt,
# the instances the sanitizer tree compiles (PROPPANT_KERNEL_SUBSET, lbm/kernel_select.hpp):
#   tools/kernel_coverage.sh [BUILD_DIR]   # a built tree with all instances (default build/)
# Runs the whole ctest suite of BUILD_DIR with PROPPANT_KERNEL_TRACE set, so every kernel selection
# (by the tests and by the proppant runs they start) is recorded. Run it after adding a test that
# reaches a new instance (the sanitizer tree then stops with that instance's name).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$top/build}" && pwd)
trace=$(mktemp)
trap 'rm -f "$trace"' EXIT
(cd "$build" && OMP_WAIT_POLICY=passive PROPPANT_KERNEL_TRACE="$trace" ctest -j "${JOBS:-$(nproc)}" >/dev/null) ||
  { echo "kernel_coverage.sh: the suite failed in $build (ctest there for details)" >&2; exit 1; }
out=$top/lbm/kernels_sanitizer.txt
{
  echo "# LBM kernel instances the test suite selects: the only ones the sanitizer tree compiles"
  echo "# (PROPPANT_KERNEL_SUBSET, lbm/kernel_select.hpp). Made by tools/kernel_coverage.sh; one"
  echo "# instance per line, its template arguments <Real, Op, Viscosity, ForceMode, epsilon>, both parities."
  sort -u "$trace"
} >"$out"
echo "kernel_coverage.sh: $(grep -vc '^#' "$out") instances -> $out"
