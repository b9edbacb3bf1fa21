#!/usr/bin/env bash
# DEM throughput against LIGGGHTS on the same scene:
#   bench/liggghts/run.sh [--particles N] [--steps S] [--warmup W] [--rounds R]
# 1. installs the Debian `liggghts` package if it is missing (needs root, as on CI machines);
# 2. `proppant bench dem` settles N thesis-sand particles in the slot at 1 and 2 threads and
#    writes the identical initial state for LIGGGHTS (--write-liggghts);
# 3. LIGGGHTS runs settle.in (same contact law: Hertz + history tangential + cdt rolling; same
#    dt = 0.2 Rayleigh time; same skin; same warm-up and timed steps) on 1 and 2 MPI ranks;
# 4. prints both throughputs (particle-steps/s) and the ratio ours(2 threads) / best LIGGGHTS.
# --rounds R repeats 2-3 alternately R times (default 1) and also prints the best of each code
# over the rounds: on a shared machine the two codes run one after the other and another
# session's load can change between them, so one round's ratio says little. Every run also
# prints how many CPUs other processes used meanwhile (/proc/stat minus the run's own CPU
# time): a 2-thread or 2-rank figure taken while that was near 1 had one CPU, not two.
# Environment: PROPPANT (path of the binary, default build/proppant).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
particles=20000 steps=3000 warmup=200 rounds=1
while (($#)); do
  case "$1" in
    --particles) particles=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    *) echo "usage: $0 [--particles N] [--steps S] [--warmup W] [--rounds R]" >&2; exit 2 ;;
  esac
done
proppant=${PROPPANT:-$top/build/proppant}
[ -x "$proppant" ] || { echo "run.sh: no proppant binary at $proppant (build first or set PROPPANT)" >&2; exit 1; }
if ! command -v liggghts >/dev/null 2>&1; then
  echo "run.sh: installing the Debian liggghts package"
  export DEBIAN_FRONTEND=noninteractive
  # --no-install-recommends: the recommended paraview conflicts with python3-vtk9 and would
  # remove libvtk9-dev.
  apt-get update -q && apt-get install -y -q --no-install-recommends liggghts
fi
work=$(mktemp -d)
load0=$(cut -d' ' -f1-3 /proc/loadavg)
trap 'rm -rf "$work"' EXIT

# On a shared machine spinning waits are ruinous (a spinning thread burns the slice its
# descheduled partner needs): both codes yield while idle, OpenMP by its wait policy, Open MPI
# by mpi_yield_when_idle. Override with OMP_WAIT_POLICY=active to see the difference.
busy() {  # CPU seconds used by the whole machine so far (/proc/stat, all CPUs)
  awk -v hz="$(getconf CLK_TCK)" '/^cpu /{print ($2+$3+$4+$7+$8+$9)/hz; exit}' /proc/stat
}
mpi=(mpirun --oversubscribe --mca mpi_yield_when_idle 1)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
data="$work/data_${particles}.settle"
for r in $(seq 1 "$rounds"); do
  extra=()
  [ "$r" -eq 1 ] && extra=(--write-liggghts "$work")
  OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} "$proppant" bench dem --particles "$particles" --threads 1 2 --steps "$steps" --warmup "$warmup" \
    --json "${extra[@]}" > "$work/ours_$r.json" 2> "$work/ours_$r.log"
  [ "$r" -eq 1 ] && cp "$work/ours_1.log" "$work/ours.log"
  dt=$(sed -n 's/.*dt = \([^ ]*\) s, skin = \([^ ]*\) m.*/\1/p' "$work/ours.log")
  skin=$(sed -n 's/.*dt = \([^ ]*\) s, skin = \([^ ]*\) m.*/\2/p' "$work/ours.log")
  for np in 1 2; do
    b0=$(busy) t0=$(date +%s.%N)
    timer=()  # own CPU time of the run (without /usr/bin/time: unknown, printed as nan)
    if [ -x /usr/bin/time ]; then timer=(/usr/bin/time -f "%U %S" -o "$work/time_${r}_$np"); else echo "nan nan" > "$work/time_${r}_$np"; fi
    (cd "$work" && "${timer[@]}" "${mpi[@]}" -np "$np" liggghts -in "$here/settle.in" -log none -screen "lig_${r}_$np.log" \
       -var data "$data" -var dt "$dt" -var skin "$skin" -var warmup "$warmup" -var steps "$steps" \
       -var mu 0.1 -var mur 0.01 -var dumpfile "$work/bench_$np.dump" > /dev/null)
    echo "$b0 $(busy) $t0 $(date +%s.%N) $(cat "$work/time_${r}_$np")" > "$work/cpu_${r}_$np"
  done
done

python3 - "$work" "$particles" "$steps" "$load0" "$(cut -d' ' -f1-3 /proc/loadavg)" "$rounds" <<'PY'
import json, re, sys
work, n, steps, rounds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[6])
print(f"load average (1, 5, 15 min): {sys.argv[4]} before, {sys.argv[5]} after (2 cores)")
print(f"scene: {n} particles settling in the slot, {steps} timed steps after the warm-up")
best = {}
def keep(key, v):
    best[key] = max(best.get(key, 0), v)
for r in range(1, rounds + 1):
    recs = json.load(open(f"{work}/ours_{r}.json"))
    ours = {x["threads"]: x["value"] for x in recs if x["unit"] == "particle-steps/s"}
    other = {x["threads"]: x["value"] for x in recs if x["unit"].startswith("CPUs used by other")}
    mem = [x["value"] for x in recs if x["unit"] == "bytes/particle"]
    lig, lother = {}, {}
    for np_ in (1, 2):
        loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                           open(f"{work}/lig_{r}_{np_}.log").read())
        t, p, s, a = loops[-1]          # the timed run (the first is the warm-up)
        lig[np_] = int(a) * int(s) / float(t)
        b0, b1, t0, t1, u, sy = map(float, open(f"{work}/cpu_{r}_{np_}").read().split())
        lother[np_] = max(0.0, (b1 - b0) - (u + sy)) / (t1 - t0)
    if rounds > 1:
        print(f"round {r}:")
    for t, v in sorted(ours.items()):
        print(f"proppant  {t} thread(s): {v/1e6:8.2f} M particle-steps/s   (other processes: {other.get(t, float('nan')):.2f} CPUs)")
        keep(("ours", t), v)
    for p, v in sorted(lig.items()):
        print(f"LIGGGHTS  {p} rank(s):   {v/1e6:8.2f} M particle-steps/s   (other processes: {lother[p]:.2f} CPUs)")
        keep(("lig", p), v)
    if mem and r == 1:
        print(f"proppant memory: {mem[0]:.0f} bytes/particle")
    lb = max(lig, key=lig.get)
    print(f"ratio proppant(2 threads) / LIGGGHTS(best, {lb} rank(s)) = {ours[2]/lig[lb]:.2f}")
if rounds > 1:
    lb = max((1, 2), key=lambda p: best[("lig", p)])
    print(f"best of {rounds} rounds: proppant 1 / 2 threads {best[('ours', 1)]/1e6:.2f} / {best[('ours', 2)]/1e6:.2f} M/s, "
          f"LIGGGHTS 1 / 2 ranks {best[('lig', 1)]/1e6:.2f} / {best[('lig', 2)]/1e6:.2f} M/s")
    print(f"ratio of the bests: proppant(2 threads) / LIGGGHTS({lb} rank(s)) = {best[('ours', 2)]/best[('lig', lb)]:.2f}")
PY
