#!/usr/bin/env bash
# Runs the quickstart scene (called by `./run demo`): check, run, plot the dunes and monitors,
# render the final bed; says where things are and how long each part took.
set -euo pipefail
proppant=$1; shift
top=$(cd "$(dirname "$0")/.." && pwd)
out=${DEMO_OUT:-$top/runs/quickstart}
t0=$(date +%s)
echo "== proppant check cases/quickstart.toml"
"$proppant" check "$top/cases/quickstart.toml" "$@"
echo
echo "== proppant run cases/quickstart.toml --out $out"
"$proppant" run "$top/cases/quickstart.toml" --out "$out" "$@"
t1=$(date +%s)
plots=()
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  plots+=("$(/usr/bin/python3 "$top/tools/plot_monitors.py" "$out")")
  plots+=("$(/usr/bin/python3 "$top/tools/plot_dunes.py" "$out")")
fi
render=""
if /usr/bin/python3 -c "import vtk" 2>/dev/null; then
  # Debian's VTK renders through X: a virtual display when there is none.
  if [ -n "${DISPLAY:-}" ]; then
    render=$(/usr/bin/python3 "$top/tools/render_bed.py" "$out")
  elif command -v xvfb-run >/dev/null; then
    render=$(xvfb-run -a -s "-screen 0 1600x1000x24" /usr/bin/python3 "$top/tools/render_bed.py" "$out")
  fi
fi
t2=$(date +%s)
echo
echo "== results (run $((t1 - t0)) s, plots and picture $((t2 - t1)) s)"
echo "  voxel geometry : $out/geometry.vti"
echo "  fields + grains: $out/run.pvd   (ParaView: File > Open, Apply; part 0 fluid, part 1 particles)"
echo "  monitors       : $out/monitors.csv, $out/dune_profiles.csv"
for p in "${plots[@]}"; do echo "  plot           : $p"; done
[ -n "$render" ] && echo "  final bed      : $render"
exit 0
