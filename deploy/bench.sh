#!/usr/bin/env bash
# Builds the project (deploy/setup.sh) and runs every benchmark in bench/, each printing one
# JSON line per figure on stdout (progress and notes go to stderr). Benchmarks measure; they
# never fail on speed.
#   deploy/bench.sh [--only NAME]   NAME: dynamics, bemt, pingpong, lockstep, trace, mesh, solver, resolved,
#                                   scaling
# lockstep measures each vendor's round trip again itself, so that its ratios come from one run;
# trace is the hop-by-hop breakdown of a step (bench/lockstep/lockstep_trace.sh).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/deploy/mesh_cache.sh"
only=""
[[ "${1:-}" == "--only" ]] && only="$2"
"$here/deploy/setup.sh" --quiet
build="${FLIGHT_BUILD_DIR:-$here/build}"
export FLIGHT_BUILD_DIR="$build"
run() {  # name command...
  local name="$1"; shift
  [[ -z "$only" || "$only" == "$name" ]] || return 0
  echo "bench.sh: $name" >&2
  "$@"
}
run dynamics "$build/bench/dynamics/dynamics_bench"
run bemt "$build/bench/bemt/bemt_bench"
run pingpong "$build/bench/bus/bus_pingpong" fastdds 5000 161
run pingpong "$build/bench/bus/bus_pingpong" cyclone 5000 162
run lockstep "$here/bench/lockstep/lockstep_bench.sh"
run trace "$here/bench/lockstep/lockstep_trace.sh"
run mesh "$build/bench/cfd_mesh/cfd_mesh_bench"
run solver "$build/bench/cfd/bench_solver"
coarse_mesh() {  # the coarse sd03 mesh, made once into meshes/ as flight.sh does; prints its folder
  local mesh="$here/meshes/sd03-coarse"
  ! stale_mesh_cache "$mesh" || rm -rf "$mesh"
  [[ -f "$mesh/zones.json" ]] || "$build/services/fluid/mesh_tool/flight_mesh" --vehicle "$here/vehicles/sd03.json" \
    --preset coarse --output "$mesh" >&2
  echo "$mesh"
}
# The resolved fidelity on the coarse sd03 mesh:
# wall time per physical step (and its interface update) at the flight's 1 inner iteration, at 3,
# and at the fluid's converged defaults, and the turning flight's estimated time at each
# (flight.sh's 1 s spin-up included).
if [[ -z "$only" || "$only" == resolved ]]; then
  mesh="$(coarse_mesh)"
  run resolved "$build/bench/resolved/bench_resolved" "$mesh" 20 1 1.0
  run resolved "$build/bench/resolved/bench_resolved" "$mesh" 10 3 1.0
  # At the fluid's converged defaults (LU-SGS CFL 100, 20 iterations per fluid step, 3 degrees):
  # what the turn would cost here at the settings of the rig's plant.
  run resolved "$build/bench/resolved/bench_resolved" "$mesh" 2 20 100 - - 3 lusgs
fi
# The fluid's step on 1 rank x 1 thread, 1 x 2 and 2 x 1 (issue 11 item 6), LU-SGS at 20
# iterations a step; the speed-ups are only meaningful on an otherwise idle machine.
if [[ -z "$only" || "$only" == scaling ]]; then
  run scaling "$here/bench/decomposition/scaling_study.sh" --mesh-dir "$(coarse_mesh)"
fi
