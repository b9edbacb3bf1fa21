#!/usr/bin/env bash
# FV reference for the fluid (docs/fv-crosscheck.md): OpenFOAM v1912 (Debian's `openfoam`),
# simpleFoam laminar with the powerLaw viscosity and the case's clamp, on meshes that
# `proppant export-foam` writes from the case files' boxes and patches.
#   (a) the developed power-law slot (bench/openfoam/slot_power_law.toml, 2-D), exact solution known;
#   (b) the thesis T of cases/case2_t.toml at 0.33 and 0.44 m/s, on the quarter that its two
#       symmetry planes (z = H/2, the primary's mid-aperture plane y = e/2) cut out (--symmetry y,z;
#       `proppant compare` mirrors it back), with cells of --in-plane-cell (default 2 mm) along the
#       long directions and N across the aperture. The split is then 50/50 by construction; --full
#       runs the whole T instead (4x the cells);
#   (c) the thesis planar slot of cases/case1_planar.toml at 0.33 m/s (plug inlet, outlet face), on
#       the quarter cut by the same two symmetry planes, at the cells of --cells.
# Usage: bench/openfoam/run.sh [--proppant BIN] [--out DIR] [--cells "8 12 16"] [--slot-cells "8 12 16 24"]
#                              [--velocities "0.33 0.44"] [--in-plane-cell M] [--only slot|t|planar] [--iterations N] [--full]
#                              [--inlet-profile plug|power_law]
# --in-plane-cell other than 2 mm and --inlet-profile power_law (the developed slot profile instead of
# the case files' plug, for the planar slot and the T) add _h<M> and _dev to the run names.
# Coarse meshes run first, each under `nice -n 10` on one core. Every run leaves DIR/NAME/ (the
# OpenFOAM case, logs, VTK/) and appends a row to DIR/fv_runs.csv; lines.csv of each run (the
# centreline and the aperture profiles, sampled by `proppant compare CASE VTK`) is in DIR/NAME/compare/.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
proppant=$top/build/proppant
out=$here/work
cells="8 12 16"
slot_cells="8 12 16 24"
velocities="0.33 0.44"
in_plane=0.002
symmetry=(--symmetry y,z)
only=""
iterations=4000
profile=plug
while (($#)); do
  case "$1" in
    --proppant) proppant=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --cells) cells=$2; shift 2 ;;
    --slot-cells) slot_cells=$2; shift 2 ;;
    --full) symmetry=(); shift ;;
    --velocities) velocities=$2; shift 2 ;;
    --in-plane-cell) in_plane=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --iterations) iterations=$2; shift 2 ;;
    --inlet-profile) profile=$2; shift 2 ;;
    *) echo "run.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done

if ! command -v simpleFoam >/dev/null 2>&1; then
  apt-cache show openfoam >/dev/null 2>&1 || { echo "run.sh: no 'openfoam' package known to apt (Debian 12 ships OpenFOAM v1912 as 'openfoam')" >&2; exit 1; }
  [ "$(id -u)" -eq 0 ] || { echo "run.sh: need root to install Debian's openfoam (or install it yourself)" >&2; exit 1; }
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q openfoam
fi
# Debian's OpenFOAM needs only its project directory in the environment.
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
[ -x "$proppant" ] || { echo "run.sh: no proppant binary at $proppant (build with ./run build, or give --proppant)" >&2; exit 1; }
mkdir -p "$out"
csv=$out/fv_runs.csv
[ -f "$csv" ] || echo "name,case,velocity_m_s,cells_across,in_plane_cell_m,cells,iterations,converged,res_Ux,res_Uy,res_Uz,res_p,wall_blockMesh_s,wall_simpleFoam_s,wall_foamToVTK_s,load_before" > "$csv"

timed() {  # log file, command...: runs niced, prints wall seconds
  local log=$1; shift
  local t0; t0=$(date +%s.%N)
  nice -n 10 "$@" > "$log" 2>&1 || { echo "run.sh: $* failed, see $log" >&2; tail -20 "$log" >&2; return 1; }
  awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN { printf "%.1f", a - b }'
}

run_one() {  # name, case file, velocity, cells across, extra export args...
  local name=$1 case_file=$2 u=$3 n=$4; shift 4
  local d=$out/$name
  rm -rf "$d"
  local args=(--cells-across "$n" --iterations "$iterations" --write-interval 500 --set "boundaries.inlet.0.velocity=$u" "${PROFILE_SET[@]}")
  "$proppant" export-foam "$case_file" "$d" "${args[@]}" "$@" > "$d.export.log" 2>&1 ||
    { cat "$d.export.log" >&2; return 1; }
  mv "$d.export.log" "$d/log.export"
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  echo "run.sh: $name ($(grep -o '[0-9]* cells' "$d/log.export" | head -1), load $load)"
  local tb ts tv
  tb=$(timed "$d/log.blockMesh" blockMesh -case "$d")
  nice -n 10 checkMesh -case "$d" > "$d/log.checkMesh" 2>&1 || true
  ts=$(timed "$d/log.simpleFoam" simpleFoam -case "$d")
  tv=$(timed "$d/log.foamToVTK" foamToVTK -case "$d" -latestTime)
  local last conv rx ry rz rp
  last=$(grep -E '^Time = ' "$d/log.simpleFoam" | tail -1 | awk '{print $3}')
  conv=$(grep -q 'SIMPLE solution converged' "$d/log.simpleFoam" && echo yes || echo no)
  rx=$(grep 'Solving for Ux' "$d/log.simpleFoam" | tail -1 | sed -E 's/.*Initial residual = ([^,]*),.*/\1/' || true)
  ry=$(grep 'Solving for Uy' "$d/log.simpleFoam" | tail -1 | sed -E 's/.*Initial residual = ([^,]*),.*/\1/' || true)
  rz=$(grep 'Solving for Uz' "$d/log.simpleFoam" | tail -1 | sed -E 's/.*Initial residual = ([^,]*),.*/\1/' || true)
  rp=$(grep 'Solving for p' "$d/log.simpleFoam" | tail -1 | sed -E 's/.*Initial residual = ([^,]*),.*/\1/' || true)
  echo "$name,$case_file,$u,$n,$(grep -o 'in-plane-cell [0-9.e-]*' "$d/log.export" | cut -d' ' -f2 || true),$(grep -o '[0-9]* cells' "$d/log.export" | head -1 | cut -d' ' -f1),$last,$conv,$rx,${ry:-0},${rz:-0},$rp,$tb,$ts,$tv,$load" >> "$csv"
  echo "run.sh: $name: $last iterations, converged $conv, residuals U ($rx ${ry:-0} ${rz:-0}) p $rp; wall blockMesh $tb s, simpleFoam $ts s"
  local mirrors; read -r -a mirrors <<< "$(grep -o -- '--mirror [xyz]=[-0-9.e]*' "$d/log.export" | tr '\n' ' ')"
  "$proppant" compare "$case_file" "$d/VTK" --set "boundaries.inlet.0.velocity=$u" "${PROFILE_SET[@]}" --out "$d/compare" "${mirrors[@]}" "${COMPARE_ARGS[@]}" > "$d/log.compare" 2>&1 ||
    { cat "$d/log.compare" >&2; return 1; }
}

COMPARE_ARGS=()
PROFILE_SET=()
suffix=""
[ "$in_plane" = 0.002 ] || suffix="_h$in_plane"
if [ "$profile" != plug ]; then PROFILE_SET=(--set "boundaries.inlet.0.profile=$profile"); suffix="${suffix}_dev"; fi
if [ -z "$only" ] || [ "$only" = slot ]; then
  for n in $slot_cells; do
    COMPARE_ARGS=(--no-plot)
    run_one "slot_n$n" "$here/slot_power_law.toml" 0.33 "$n" --empty-axis z
    python3 "$here/slot_exact.py" "$out/slot_n$n/compare/lines.csv" 0.33 0.727 0.008 | tee "$out/slot_n$n/exact.txt"
  done
fi
if [ -z "$only" ] || [ "$only" = planar ]; then
  for n in $cells; do
    COMPARE_ARGS=(--stations 0.05,0.1,0.15)
    run_one "planar_u0.33_n$n$suffix" "$top/cases/case1_planar.toml" 0.33 "$n" --in-plane-cell "$in_plane" "${symmetry[@]}"
  done
fi
if [ -z "$only" ] || [ "$only" = t ]; then
  for n in $cells; do
    for u in $velocities; do
      COMPARE_ARGS=(--stations 0.05,0.1,0.15)
      run_one "t_u${u}_n$n$suffix" "$top/cases/case2_t.toml" "$u" "$n" --in-plane-cell "$in_plane" "${symmetry[@]}"
    done
  done
fi
