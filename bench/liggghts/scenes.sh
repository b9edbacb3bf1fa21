#!/usr/bin/env bash
# The verification scenes of `proppant verify` (settled bed; poured heap with thesis sand,
# with mu_r = 0, and on a floor roughened by fixed particles) run in LIGGGHTS from the same
# initial states, measured by the same code (`proppant bench dem --scene S --measure DUMP`):
#   bench/liggghts/scenes.sh [--out FILE] [scene...]     (default: bed heap heap-mur0 heap-rough)
# Prints "scene metric value" lines and writes them to FILE (default
# bench/liggghts/results_liggghts.txt, which `proppant verify` compares against).
# Environment: PROPPANT (binary, default build/proppant), NP (MPI ranks, default 1).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out="$here/results_liggghts.txt"
if [ "${1:-}" = "--out" ]; then out=$2; shift 2; fi
scenes=("$@")
((${#scenes[@]})) || scenes=(bed heap heap-mur0 heap-rough)
proppant=${PROPPANT:-$top/build/proppant}
command -v liggghts >/dev/null 2>&1 || { export DEBIAN_FRONTEND=noninteractive; apt-get update -q && apt-get install -y -q liggghts; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
tmp_out="$work/results.txt"
for scene in "${scenes[@]}"; do
  case "$scene" in bed) n=50000 ;; *) n=6000 ;; esac
  line=$("$proppant" bench dem --scene "$scene" --particles "$n" --write-liggghts "$work")
  eval "$line"  # data= dt= skin= steps= mu= mur=
  t0=$(date +%s)
  (cd "$work" && "${mpi[@]}" -np "${NP:-1}" liggghts -in "$here/settle.in" -log none -screen "lig_$scene.log" \
     -var data "$data" -var dt "$dt" -var skin "$skin" -var warmup 0 -var steps "$steps" \
     -var mu "$mu" -var mur "$mur" -var dumpfile "$work/$scene.dump" > /dev/null)
  t1=$(date +%s)
  "$proppant" bench dem --scene "$scene" --particles "$n" --measure "$work/$scene.dump" |
    while read -r metric value; do echo "$scene $metric $value"; done | tee -a "$tmp_out"
  echo "$scene liggghts_wall_s $((t1 - t0))" | tee -a "$tmp_out"
done
cp "$tmp_out" "$out"
