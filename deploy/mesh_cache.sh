# shellcheck shell=bash
# Sourced by flight.sh and bench.sh: the project's cache of sd03 meshes, one folder per preset
# under meshes/, made once by flight_mesh.
#   stale_mesh_cache DIR: true when DIR holds the meshes of a flight_mesh before 2026-12-21
#   (polygon blades with sliver cells: no "blade_sections" in the zone manifest, which the
#   fluid refuses), so that the caller makes them again.
stale_mesh_cache() {
  [[ -f "$1/zones.json" ]] && ! grep -q '"blade_sections": "splines"' "$1/zones.json"
}
