#!/bin/sh
# The whole coarse sd03 mesh, outside CI (about a minute on 2 idle cores, more when shared):
# meshes every zone with flight_mesh, reads each back into a cfd::Mesh (--check), prints the
# cells per zone, the wall times and the geometry mass properties against the simple solids.
#   tests/vehicle_mesh/mesh_sd03_coarse.sh [build folder] [output folder] [preset]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
out=${2:-/tmp/sd03_${3:-coarse}_mesh}
preset=${3:-coarse}
tool=$build/services/fluid/mesh_tool/flight_mesh
[ -x "$tool" ] || { echo "no $tool: cmake --build $build --target flight_mesh" >&2; exit 1; }
start=$(date +%s)
"$tool" --vehicle "$root/vehicles/sd03.json" --preset "$preset" --output "$out" --jobs 2 --check
echo "wall time $(( $(date +%s) - start )) s; meshes in $out"
