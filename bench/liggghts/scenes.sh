#!/usr/bin/env bash
# The verification scenes of `proppant verify` run in LIGGGHTS from the same initial states,
# measured by the same code (`proppant bench dem --scene S --measure DUMP`):
#   bed                    settled bed (settle.in)
#   heap heap-mur0 heap-rough   column released above the floor (settle.in)
#   pour pour-mur0 pour-mu05 pour-rough pour-rough-mur0 pour-rough-mu05
#                          slow pour from a patch kept above the heap (pour.in + the stages
#                          proppant writes; mu05 = mu_s 0.5, mu_r 0.1, not the thesis sand)
#   bench/liggghts/scenes.sh [--out FILE] [scene...]     (default: all of them)
# Prints "scene metric value" lines and merges them into FILE (default
# bench/liggghts/results_liggghts.txt, which `proppant verify` compares against): lines of the
# scenes run are replaced, the others kept.
# Environment: PROPPANT (binary, default build/proppant), NP (MPI ranks, default 1),
# POUR_PARTICLES (default 6000, as `proppant verify slot_poured_heap`), MATCH_ROLLING=1 (pours:
# particle-particle rolling coefficient 2 mu_r in LIGGGHTS, whose cdt torque uses
# R_i R_j/(R_i+R_j) where proppant's EDEM type A uses R_i; results as "<scene>:rolling-matched").
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out="$here/results_liggghts.txt"
if [ "${1:-}" = "--out" ]; then out=$2; shift 2; fi
scenes=("$@")
((${#scenes[@]})) || scenes=(bed heap heap-mur0 heap-rough pour pour-mur0 pour-mu05 pour-rough pour-rough-mur0 pour-rough-mu05)
proppant=${PROPPANT:-$top/build/proppant}
# --no-install-recommends: the recommended paraview would remove libvtk9-dev.
command -v liggghts >/dev/null 2>&1 || { export DEBIAN_FRONTEND=noninteractive; apt-get update -q && apt-get install -y -q --no-install-recommends liggghts; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
tmp_out="$work/results.txt"
for scene in "${scenes[@]}"; do
  case "$scene" in bed) n=50000 ;; pour*) n=${POUR_PARTICLES:-6000} ;; *) n=6000 ;; esac
  line=$("$proppant" bench dem --scene "$scene" --particles "$n" --write-liggghts "$work")
  eval "$line"  # data= dt= skin= steps= mu= mur=
  t0=$(date +%s)
  name=$scene
  murp=$mur
  if [[ $scene == pour* && ${MATCH_ROLLING:-0} == 1 ]]; then
    murp=$(awk -v m="$mur" 'BEGIN{print 2*m}'); name="$scene:rolling-matched"
  fi
  if [[ $scene == pour* ]]; then
    rough=0; [[ $scene == pour-rough* ]] && rough=1
    (cd "$work" && "${mpi[@]}" -np "${NP:-1}" liggghts -in "$here/pour.in" -log none -screen "lig_$scene.log" \
       -var data "$data" -var rough "$rough" -var dt "$dt" -var skin "$skin" -var mu "$mu" -var mur "$mur" -var murp "$murp" \
       -var dumpfile "$work/$scene.dump" > /dev/null)
  else
    (cd "$work" && "${mpi[@]}" -np "${NP:-1}" liggghts -in "$here/settle.in" -log none -screen "lig_$scene.log" \
       -var data "$data" -var dt "$dt" -var skin "$skin" -var warmup 0 -var steps "$steps" \
       -var mu "$mu" -var mur "$mur" -var dumpfile "$work/$scene.dump" > /dev/null)
  fi
  t1=$(date +%s)
  "$proppant" bench dem --scene "$scene" --particles "$n" --measure "$work/$scene.dump" |
    while read -r metric value; do echo "$name $metric $value"; done | tee -a "$tmp_out"
  # free particles in the last snapshot (LIGGGHTS drops particles it cannot place; pour.in
  # makes up for them in later stages)
  np_free=$(awk '/^ITEM: ATOMS/{n=0; a=1; next} /^ITEM:/{a=0} a && $2==1 {n++} END{print n}' "$work/$scene.dump")
  echo "$name particles $np_free" | tee -a "$tmp_out"
  echo "$name liggghts_wall_s $((t1 - t0))" | tee -a "$tmp_out"
done
# Merge: keep the lines of scenes not run now.
suffix=""; [[ ${MATCH_ROLLING:-0} == 1 ]] && suffix=":rolling-matched"
pattern=$(printf "%s$suffix|" "${scenes[@]}")
{ [ -f "$out" ] && grep -Ev "^(${pattern%|}) " "$out" || true; cat "$tmp_out"; } > "$work/merged.txt"
cp "$work/merged.txt" "$out"
