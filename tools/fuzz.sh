#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/, clang + ASan + UBSan) into build-fuzz/ and runs
# them one at a time, niced, on the corpus in tests/data/fuzz/<target>/ (docs/robustness.md).
#   tools/fuzz.sh [TARGET...]           default: case_loader vti raw checkpoint dem_state
# Environment: RUNS (executions per target, default 1000000), TIME (seconds per target, 0 = no
# limit, default 0), MERGE=1 to minimize each corpus into tests/data/fuzz/<target>/ afterwards,
# FUZZ_DIR (build dir, default build-fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
top=$(pwd)
dir=${FUZZ_DIR:-build-fuzz}
runs=${RUNS:-1000000}
time=${TIME:-0}
targets=("$@")
((${#targets[@]})) || targets=(case_loader vti raw checkpoint dem_state)

CXX=clang++ cmake -S "$top" -B "$dir" -DPROPPANT_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
nice cmake --build "$dir" -j "${JOBS:-2}" --target $(printf 'fuzz_%s ' "${targets[@]}")

for t in "${targets[@]}"; do
  seed="$top/tests/data/fuzz/$t"
  work="$dir/corpus/$t"
  mkdir -p "$work" "$seed"
  dict=()
  [ -f "$top/tests/fuzz/$t.dict" ] && dict=(-dict="$top/tests/fuzz/$t.dict")
  echo "fuzz: $t ($runs runs, time limit ${time}s) corpus $work + $seed"
  # -rss_limit_mb / -malloc_limit_mb: an input that makes a reader allocate more than 2 GiB is a
  # finding (the loaders must refuse it with a message first).
  nice -n 10 "$dir/fuzz_$t" "${dict[@]}" -runs="$runs" -max_total_time="$time" -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$dir/crash_${t}_" "$work" "$seed" 2>&1 | tee "$dir/fuzz_$t.log" | grep -E "^#[0-9]+ +(INITED|DONE|REDUCE|NEW)|stat::|ERROR|SUMMARY" | tail -n 15
  if [ "${MERGE:-0}" = 1 ]; then
    tmp="$dir/merged/$t"
    rm -rf "$tmp" && mkdir -p "$tmp"
    nice -n 10 "$dir/fuzz_$t" -merge=1 -rss_limit_mb=2048 -max_len=4096 "$tmp" "$seed" "$work" >/dev/null 2>&1
    rm -f "$seed"/* && cp "$tmp"/* "$seed"/
    echo "fuzz: $t corpus minimized to $(ls "$seed" | wc -l) files ($(du -sh "$seed" | cut -f1))"
  fi
done
