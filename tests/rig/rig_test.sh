#!/usr/bin/env bash
# Rig mode (issue 4 item 7) on a tiny isolated-rotor mesh: the held rotor pushes along its axis,
# its shaft torque resists the spin, K_T and K_A come out positive, and the coefficients obey
# the similarity law: at the same number of revolutions from rest, C_T and C_Q hardly depend
# on the speed (only through the tip Mach number, 0.39 against 0.47 here); the blades' loads
# come apart from the hub column's (issue 10 item 6); and a run continued from a saved flow
# (--save-flow, --start-flow) goes on exactly as the uninterrupted run.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:-$here/build}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
"$build/services/fluid/mesh_tool/flight_mesh" --vehicle "$here/vehicles/isolated_rotor.json" --no-mass-properties \
  --preset coarse --blade-size 0.06 --hub-size 0.06 --interface-size 0.15 --farfield-size 10 \
  --output "$work/mesh" > "$work/mesh.log" 2>&1 || fail "flight_mesh: $(tail -5 "$work/mesh.log")"
"$build/services/fluid/rig/fluid_rig" --vehicle "$here/vehicles/isolated_rotor.json" --mesh-dir "$work/mesh" \
  --speed 190 230 --revolutions 3 --inner-iterations 2 --out "$work/rig.json" 2> "$work/rig.log" \
  || fail "fluid_rig: $(tail -5 "$work/rig.log")"
rig_190() {  # fluid_rig at 190 rad/s with the first run's settings and more options
  "$build/services/fluid/rig/fluid_rig" --vehicle "$here/vehicles/isolated_rotor.json" --mesh-dir "$work/mesh" \
    --speed 190 --inner-iterations 2 "$@" 2>> "$work/rig.log" || fail "fluid_rig $*: $(tail -5 "$work/rig.log")"
}
rig_190 --revolutions 2 --save-flow "$work/two.flow" --out "$work/two.json"
rig_190 --revolutions 1 --start-flow "$work/two.flow" --out "$work/third.json"
# Checkpoints: a run of two revolutions leaves one, a run of three continues from it, and the
# second asking for three again only reads it.
rig_190 --revolutions 2 --checkpoint "$work/check.json" --out "$work/check2.json"
rig_190 --revolutions 3 --checkpoint "$work/check.json" --out "$work/check3.json"
rig_190 --revolutions 3 --checkpoint "$work/check.json" --out "$work/check3again.json"
grep -q "continued from $work/check.json after 2 revolutions" "$work/rig.log" || fail "no resume logged"
status=0
"$build/services/fluid/rig/fluid_rig" --vehicle "$here/vehicles/isolated_rotor.json" --mesh-dir "$work/mesh" \
  --speed 230 --inner-iterations 2 --revolutions 3 --checkpoint "$work/check.json" 2> "$work/other.log" || status=$?
[[ $status == 2 ]] && grep -q "check.json: a run at 190" "$work/other.log" || fail "another speed's checkpoint not refused"
/usr/bin/python3 - "$work/rig.json" "$work/third.json" "$work/check3.json" "$work/check3again.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
third = json.load(open(sys.argv[2]))
resumed = [json.load(open(f))["runs"][0] for f in sys.argv[3:5]]
def check(ok, what):
    if not ok: sys.exit("FAILED: " + what + ": " + json.dumps(r))
a, b = (run["rotors"][0] for run in r["runs"])
check(all(run["revolutions"] == 3 and run["stop"] == "revolutions" for run in r["runs"]), "three revolutions at each speed")
# Three revolution means are too few for the limit's fit (resolved/settling.hpp): no uncertainty,
# the settled thrust is the last revolution's, and the run is not called settled.
check(all(not run["settled"] and run["rotors"][0]["thrust"]["uncertainty"] is None for run in r["runs"]), "no fit yet")
check(a["thrust_N"] == a["thrust"]["last_revolution"] == r["runs"][0]["revolution_mean_thrust_N"][-1], "last revolution")
# Blades and hub apart: the hub is the difference, and an axisymmetric column under pressure
# alone has next to no torque about its axis.
for m in (a, b):
    check(0 < m["blade_thrust"]["value"] and abs(m["hub_thrust_N"] - (m["thrust_N"] - m["blade_thrust"]["value"])) < 1e-9,
          "blade thrust and the hub's difference")
    check(abs(m["hub_shaft_torque_Nm"]) < 0.01 * m["shaft_torque_Nm"], "the hub column carries no shaft torque")
check(a["thrust_N"] > 0 and b["thrust_N"] > a["thrust_N"], "thrust along the axis, growing with speed")
check(a["shaft_torque_Nm"] > 0 and b["shaft_torque_Nm"] > a["shaft_torque_Nm"], "shaft torque resists the spin")
check(r["K_T_N_s_per_rad"] > 0 and r["K_A_N_m_s_per_rad"] > 0, "K_T and K_A positive")
check(abs(b["thrust_coefficient"] / a["thrust_coefficient"] - 1) < 0.15, "C_T nearly independent of the speed")
check(abs(b["torque_coefficient"] / a["torque_coefficient"] - 1) < 0.15, "C_Q nearly independent of the speed")
# The third revolution from the second one's saved flow is the uninterrupted run's third, to
# the bit (the flow file holds the state, the BDF2 history and the rotor angles).
for key in ("revolution_mean_thrust_N", "revolution_mean_torque_Nm"):
    check(third["runs"][0][key][0] == r["runs"][0][key][2], "continued from the saved flow: " + key)
# Continued from a checkpoint: all three revolution means and the result are the uninterrupted
# run's, to the bit; a run that finds its checkpoint finished steps no more.
for run in resumed:
    check(run["revolutions"] == 3 and run["stop"] == "revolutions", "checkpoint: three revolutions")
    for key in ("revolution_mean_thrust_N", "revolution_mean_torque_Nm"):
        check(run[key] == r["runs"][0][key], "continued from the checkpoint: " + key)
    check(run["rotors"][0]["blade_torque"] == r["runs"][0]["rotors"][0]["blade_torque"], "checkpoint: blade torque")
check(resumed[0]["inner_iterations"]["steps"] == third["runs"][0]["inner_iterations"]["steps"] > 0 and resumed[1]["inner_iterations"]["steps"] == 0,
      "checkpoint: the resumed run steps one revolution, the finished one none")
print("rig: C_T %.4f / %.4f, C_Q %.5f / %.5f, K_T %.2f N s/rad, K_A %.3f N m s/rad" % (
    a["thrust_coefficient"], b["thrust_coefficient"], a["torque_coefficient"], b["torque_coefficient"],
    r["K_T_N_s_per_rad"], r["K_A_N_m_s_per_rad"]))
PY
