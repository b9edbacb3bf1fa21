#!/usr/bin/env bash
# DEM throughput against LIGGGHTS on the same scene, from one run:
#   bench/liggghts/run.sh [--particles N] [--steps S] [--warmup W]
# 1. installs the Debian `liggghts` package if it is missing (needs root, as on CI machines);
# 2. `proppant bench dem` settles N thesis-sand particles in the slot at 1 and 2 threads and
#    writes the identical initial state for LIGGGHTS (--write-liggghts);
# 3. LIGGGHTS runs settle.in (same contact law: Hertz + history tangential + cdt rolling; same
#    dt = 0.2 Rayleigh time; same skin; same warm-up and timed steps) on 1 and 2 MPI ranks;
# 4. prints both throughputs (particle-steps/s) and the ratio ours(2 threads) / best LIGGGHTS.
# Environment: PROPPANT (path of the binary, default build/proppant).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
particles=20000 steps=3000 warmup=200
while (($#)); do
  case "$1" in
    --particles) particles=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    *) echo "usage: $0 [--particles N] [--steps S] [--warmup W]" >&2; exit 2 ;;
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
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} "$proppant" bench dem --particles "$particles" --threads 1 2 --steps "$steps" --warmup "$warmup" \
  --json --write-liggghts "$work" > "$work/ours.json" 2> "$work/ours.log"
data="$work/data_${particles}.settle"
dt=$(sed -n 's/.*dt = \([^ ]*\) s, skin = \([^ ]*\) m.*/\1/p' "$work/ours.log")
skin=$(sed -n 's/.*dt = \([^ ]*\) s, skin = \([^ ]*\) m.*/\2/p' "$work/ours.log")

mpi=(mpirun --oversubscribe --mca mpi_yield_when_idle 1)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
for np in 1 2; do
  (cd "$work" && "${mpi[@]}" -np "$np" liggghts -in "$here/settle.in" -log none -screen "lig_$np.log" \
     -var data "$data" -var dt "$dt" -var skin "$skin" -var warmup "$warmup" -var steps "$steps" \
     -var mu 0.1 -var mur 0.01 -var dumpfile "$work/bench_$np.dump" > /dev/null)
done

python3 - "$work" "$particles" "$steps" "$load0" "$(cut -d' ' -f1-3 /proc/loadavg)" <<'PY'
import json, re, sys
work, n, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
print(f"load average (1, 5, 15 min): {sys.argv[4]} before, {sys.argv[5]} after (2 cores)")
ours = {r["threads"]: r["value"] for r in json.load(open(f"{work}/ours.json"))
        if r["unit"] == "particle-steps/s"}
mem = [r["value"] for r in json.load(open(f"{work}/ours.json")) if r["unit"] == "bytes/particle"]
lig = {}
for np_ in (1, 2):
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                       open(f"{work}/lig_{np_}.log").read())
    t, p, s, a = loops[-1]          # the timed run (the first is the warm-up)
    lig[np_] = int(a) * int(s) / float(t)
best = max(lig, key=lig.get)
print(f"scene: {n} particles settling in the slot, {steps} timed steps after the warm-up")
for t, v in sorted(ours.items()):
    print(f"proppant  {t} thread(s): {v/1e6:8.2f} M particle-steps/s")
for p, v in sorted(lig.items()):
    print(f"LIGGGHTS  {p} rank(s):   {v/1e6:8.2f} M particle-steps/s")
if mem:
    print(f"proppant memory: {mem[0]:.0f} bytes/particle")
print(f"ratio proppant(2 threads) / LIGGGHTS(best, {best} rank(s)) = {ours[2]/lig[best]:.2f}")
PY
