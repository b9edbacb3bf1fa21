#!/usr/bin/env bash
# Runs the quickstart scene (called by `./run demo`): check, run, plot; says where things are.
set -euo pipefail
proppant=$1; shift
top=$(cd "$(dirname "$0")/.." && pwd)
out=${DEMO_OUT:-$top/runs/quickstart}
echo "== proppant check cases/quickstart.toml"
"$proppant" check "$top/cases/quickstart.toml" "$@"
echo
echo "== proppant run cases/quickstart.toml --out $out"
"$proppant" run "$top/cases/quickstart.toml" --out "$out" "$@"
plot=""
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  plot=$(/usr/bin/python3 "$top/tools/plot_monitors.py" "$out")
fi
echo
echo "== results"
echo "  voxel geometry : $out/geometry.vti"
echo "  fluid fields   : $out/fluid.pvd   (open in ParaView: File > Open, then Apply)"
echo "  monitors       : $out/monitors.csv"
[ -n "$plot" ] && echo "  plot           : $plot"
exit 0
