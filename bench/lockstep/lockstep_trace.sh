#!/usr/bin/env bash
# Where a lock-step step's time goes, hop by hop, for each vendor (issue 14): dynamics,
# autopilot and fluid (bemt) hover for N steps with the bus trace on (FLIGHT_BUS_TRACE,
# services/common/bus/include/bus/trace.hpp), and trace_report.py prints the breakdown of a
# step (write + deliver, take, compute per hop; median, mean, p90) on stderr and one JSON line
# per vendor on stdout:
#   {"bench":"lockstep_trace","vendor":...,"steps":...,"step_median_us":...,"step_mean_us":...,
#    "wakes_per_step":...,"segments_mean_us":{...}}
#   bench/lockstep/lockstep_trace.sh [steps (default 5000)]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:-$here/build}"
steps="${1:-5000}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
end_time=$(/usr/bin/python3 -c "print($steps * 0.001)")
domain=150
for vendor in fastdds cyclone; do
  domain=$((domain + 1))
  out="$work/$vendor"; mkdir -p "$out"
  pids=()
  for role in dynamics autopilot fluid; do
    FLIGHT_BUS_TRACE="$out/trace" "$build/services/$role/service/$role" --dds "$vendor" --domain "$domain" \
        --scenario "$here/scenarios/hover.json" --end-time "$end_time" --observers 0 --fidelity bemt \
        2>"$out/$role.log" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
  /usr/bin/python3 "$here/bench/lockstep/trace_report.py" "$out/trace" --vendor "$vendor"
done
