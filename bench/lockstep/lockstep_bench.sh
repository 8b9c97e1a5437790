#!/usr/bin/env bash
# Lock-step overhead per step, for each vendor: the wall time of a step minus the time the
# three services spend computing in it, over a bemt hover flight of N steps. Prints one JSON
# line per vendor:
#   {"bench":"lockstep","vendor":...,"steps":...,"wall_us_per_step":...,"compute_us_per_step":...,
#    "overhead_us_per_step":...}
#   bench/lockstep/lockstep_bench.sh [steps (default 10000)]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
steps="${1:-10000}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
end_time=$(/usr/bin/python3 -c "print($steps * 0.001)")
domain=140
for vendor in fastdds cyclone; do
  domain=$((domain + 1))
  "$here/deploy/flight.sh" --no-setup --quiet --scenario "$here/scenarios/hover.json" \
      --end-time "$end_time" --dds "$vendor" --domain "$domain" --out "$work/$vendor" >/dev/null
  /usr/bin/python3 - "$work/$vendor" "$vendor" <<'PY'
import json, sys
out, vendor = sys.argv[1], sys.argv[2]
summary = json.load(open(out + "/summary.json"))
compute = sum(json.load(open(f"{out}/{r}_stats.json"))["compute_s"] for r in ("dynamics", "autopilot", "fluid"))
steps = summary["steps"]
# The monitor's wall time runs from the first step to the last, so start-up is excluded.
wall = summary["wall_time_s"]
print(json.dumps({"bench": "lockstep", "vendor": vendor, "steps": steps,
                  "wall_us_per_step": round(1e6 * wall / steps, 2),
                  "compute_us_per_step": round(1e6 * compute / steps, 2),
                  "overhead_us_per_step": round(1e6 * (wall - compute) / steps, 2)}))
PY
done
