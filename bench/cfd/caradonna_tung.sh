#!/usr/bin/env bash
# The Caradonna-Tung rotor in hover through fluid_rig (issue 10 item 6; README "Resolved CFD"):
# vehicles/caradonna_tung.json meshed with flight_mesh, held at 1250 rpm (130.9 rad/s), and its
# C_T = T / (rho pi R^2 (Omega R)^2), C_Q = Q / (rho pi R^3 (Omega R)^2) and figure of merit
# FM = C_T^1.5 / (sqrt(2) C_Q) against NASA TM-81232's C_T = 0.00459, for the blades alone (what
# the experiment's blade pressures integrate) and with the hub column (its flat end caps carry
# the pressure jump across the disc). A study, not CI: it takes tens of minutes on 2 cores.
#   bench/cfd/caradonna_tung.sh [--build DIR] [--out DIR] [--preset P] [fluid_rig options...]
# Default rig options: --ramp 0.1 --max-revolutions 40 --max-time 2, at the rig's converged
# defaults (LU-SGS CFL 100, 20 iterations, 3 degrees): run until settled (11 revolutions, about
# 70 minutes at one thread on the shared 2-core machine, 2026-12-21).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$here/build" out="" preset=coarse
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --preset) preset="$2"; shift 2 ;;
    *) break ;;
  esac
done
rig_args=("$@")
[[ ${#rig_args[@]} -gt 0 ]] || rig_args=(--ramp 0.1 --max-revolutions 40 --max-time 2)
out="${out:-$(mktemp -d)}"
mkdir -p "$out"
vehicle="$here/vehicles/caradonna_tung.json"
scenario="$here/scenarios/hover.json"
if [[ ! -f "$out/mesh_$preset/zones.json" ]]; then
  nice -n 10 "$build/services/fluid/mesh_tool/flight_mesh" --vehicle "$vehicle" --preset "$preset" \
    --output "$out/mesh_$preset" --jobs 1 --no-mass-properties > "$out/mesh_$preset.log" 2>&1 \
    || { echo "flight_mesh failed: $(tail -5 "$out/mesh_$preset.log")" >&2; exit 1; }
fi
command=(fluid_rig --vehicle vehicles/caradonna_tung.json --scenario scenarios/hover.json
         --mesh-dir "mesh_$preset" --speed 130.9 "${rig_args[@]}" --out rig.json)
echo "caradonna_tung: ${command[*]} (in $out, $(date -u +%F))"
start=$(date +%s)
nice -n 10 "$build/services/fluid/rig/fluid_rig" --vehicle "$vehicle" --scenario "$scenario" \
  --mesh-dir "$out/mesh_$preset" --speed 130.9 "${rig_args[@]}" --out "$out/rig.json" \
  > "$out/rig.out" 2> "$out/rig.err" || { echo "fluid_rig failed: $(tail -5 "$out/rig.err")" >&2; exit 1; }
wall=$(( $(date +%s) - start ))
/usr/bin/python3 - "$out/rig.json" "$vehicle" "$scenario" "$out/mesh_$preset/mesh_report.txt" "$wall" <<'PY'
import json, math, sys
rig, vehicle, scenario = (json.load(open(p)) for p in sys.argv[1:4])
cells = sum(int(line.split()[1]) for line in open(sys.argv[4]) if line.startswith(("fuselage_zone", "rotor_")))
R = vehicle["propellers"]["caradonna_tung_blade"]["radius_m"]
rho = scenario["air_density_kg_m3"]
run = rig["runs"][0]
omega = run["speed_rad_s"]
scale = rho * math.pi * R**2 * (omega * R)**2  # [N]
rotor = run["rotors"][0]
print(f"caradonna_tung: {cells} cells, {run['revolutions']} revolutions after {run['ramp_s']:.3f} s of ramp, "
      f"dt {run['time_step_s']} s, {sys.argv[5]} s wall; stop: {run['stop']}")
def row(what, thrust, torque):
    for name, key in (("limit", "value"), ("last revolution", "last_revolution")):
        T, Q = thrust[key], torque[key]
        ct, cq = T / scale, Q / (scale * R)
        fm = ct**1.5 / (math.sqrt(2.0) * cq) if cq > 0 and ct > 0 else float("nan")
        def pm(load, unit):
            if key != "value": return unit
            return f"+- {load['uncertainty']:.1f} {unit}" if load["uncertainty"] is not None else f"{unit} (no fit)"
        print(f"  {what:16s} {name:15s}: T {T:8.1f} {pm(thrust, 'N')}, Q {Q:8.2f} {pm(torque, 'N m')}, "
              f"C_T {ct:.5f} ({100 * (ct / 0.00459 - 1):+.1f} % against 0.00459), C_Q {cq:.6f}, FM {fm:.3f}")
row("blades", rotor["blade_thrust"], rotor["blade_torque"])
row("blades and hub", rotor["thrust"], rotor["torque"])
PY
