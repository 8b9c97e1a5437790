#!/usr/bin/env bash
# Flight tests through deploy/flight.sh (separate processes, real DDS on loopback).
#   flight_test.sh CASE
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fly() { "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt "$@"; }  # bemt unless a test says resolved
json() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
fail() { echo "FAILED: $*" >&2; exit 1; }

case "$1" in
  turn_bemt_radius_matches_theory)
    fly --domain 120 --out "$work/turn"
    s="$work/turn/summary.json"
    cat "$s"
    /usr/bin/python3 - "$s" "$here/scenarios/turn.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
scenario = json.load(open(sys.argv[2]))
steps = round(scenario["end_time_s"] / scenario["time_step_s"])
def check(ok, what):
    if not ok:
        sys.exit("FAILED: " + what)
check(s["steps"] == steps, "the flight flies every step of the scenario")
check(0 < s["time_to_target_speed_s"] < 20, "reaches 60 km/h")
check(abs(s["peak_roll_deg"] - 30) < 3, "banks to 30 degrees")
# For this model the turn is coordinated at the flown speed and roll: r = v^2/(g tan(roll)).
check(abs(s["turning_radius_m"] / s["theory_radius_flown_m"] - 1) < 0.03,
      "fitted radius within 3% of v^2/(g tan roll) at the flown speed and roll")
check(abs(s["turning_radius_m"] / s["theory_radius_m"] - 1) < 0.10,
      "fitted radius within 10% of the 49.0 m of the target speed and bank")
check(s["altitude_max_m"] - s["altitude_min_m"] < 5, "holds altitude within a few metres")
print("radius %.2f m, theory %.2f m (flown) / %.2f m (target), wall %.2f s"
      % (s["turning_radius_m"], s["theory_radius_flown_m"], s["theory_radius_m"], s["wall_time_s"]))
PY
    ;;
  same_flight_twice_gives_identical_history)
    fly --domain 121 --end-time 4 --out "$work/a"
    fly --domain 121 --end-time 4 --out "$work/b"
    cmp "$work/a/history.csv" "$work/b/history.csv" || fail "two runs of one flight differ"
    [[ $(wc -l < "$work/a/history.csv") -eq 4002 ]] || fail "history.csv has a row per step"
    ;;
  mixed_vendors_match_fastdds_bit_for_bit)
    fly --domain 122 --end-time 4 --out "$work/fast"
    fly --domain 123 --end-time 4 --dds-autopilot cyclone --out "$work/mixed"
    cmp "$work/fast/history.csv" "$work/mixed/history.csv" || fail "autopilot on Cyclone changed the flight"
    ;;
  cyclone_only_flight_completes)
    fly --domain 124 --end-time 2 --dds cyclone --out "$work/cyclone"
    fly --domain 125 --end-time 2 --out "$work/fast"
    cmp "$work/fast/history.csv" "$work/cyclone/history.csv" || fail "Cyclone flight differs from Fast DDS"
    ;;
  killed_fluid_stops_the_flight_naming_it)
    fly --domain 126 --end-time 600 --step-timeout 5 --out "$work/kill" &
    launcher=$!
    fluid=""
    for _ in $(seq 100); do
      fluid=$(pgrep -f "$work/kill/fluid_stats.json" || true)
      [[ -n "$fluid" && -s "$work/kill/history.csv.partial" ]] && break
      sleep 0.1
    done
    [[ -n "$fluid" ]] || { kill "$launcher"; fail "the fluid service never started"; }
    sleep 1
    kill -9 "$fluid"
    killed_at=$(date +%s.%N)
    if wait "$launcher"; then fail "the flight ended cleanly although fluid was killed"; fi
    took=$(/usr/bin/python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$killed_at" "$(date +%s.%N)")
    echo "the flight stopped ${took} s after fluid was killed"
    grep -q "fluid role" "$work/kill/dynamics.log" || fail "dynamics did not name the fluid role: $(cat "$work/kill/dynamics.log")"
    /usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 5 + 3 + 2 else 1)" "$took" \
      || fail "stopping took ${took} s, more than the step timeout plus the lease"
    ;;
  external_c_autopilot_flies_the_turn)
    fly --domain 127 --external-autopilot --match-timeout 60 --out "$work/external" &
    launcher=$!
    CYCLONEDDS_URI="file://$here/deploy/dds/cyclonedds.xml" \
      "$FLIGHT_BUILD_DIR/services/autopilot/external_c/external_autopilot" --domain 127 &
    autopilot=$!
    # Whichever fails first stops the other, so the test never hangs on a lone autopilot.
    if ! wait "$launcher"; then
      kill "$autopilot" 2>/dev/null || true
      fail "the flight with the external autopilot failed: $(tail -n 3 "$work/external"/*.log)"
    fi
    wait "$autopilot" || fail "the external autopilot failed"
    /usr/bin/python3 - "$work/external/summary.json" "$here/scenarios/turn.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
scenario = json.load(open(sys.argv[2]))
steps = round(scenario["end_time_s"] / scenario["time_step_s"])
def check(ok, what):
    if not ok:
        sys.exit("FAILED: " + what + ": " + json.dumps(s))
check(s["steps"] == steps, "every step flown")
check(0 < s["time_to_target_speed_s"] < 20, "reaches 60 km/h")
check(abs(s["peak_roll_deg"] - 30) < 3, "banks to 30 degrees")
check(abs(s["turning_radius_m"] / s["theory_radius_m"] - 1) < 0.05, "radius within 5% of 49.0 m")
check(s["altitude_max_m"] - s["altitude_min_m"] < 5, "holds altitude within a few metres")
print("external autopilot: radius %.2f m against %.2f m" % (s["turning_radius_m"], s["theory_radius_m"]))
PY
    ;;
  stop_signal_ends_the_flight_cleanly)
    # What Ctrl-C in flight.sh does: SIGINT to dynamics, which ends the flight at its next
    # step (state marked last); every role finishes that step and exits 0, and the recording
    # and the report are complete.
    fly --domain 128 --end-time 600 --out "$work/stop" &
    launcher=$!
    dynamics=""
    for _ in $(seq 100); do
      dynamics=$(pgrep -f "$work/stop/dynamics_stats.json" || true)
      [[ -n "$dynamics" && -s "$work/stop/history.csv.partial" ]] && break
      sleep 0.1
    done
    [[ -n "$dynamics" ]] || { kill "$launcher"; fail "dynamics never started"; }
    sleep 1
    kill -INT "$dynamics"
    wait "$launcher" || fail "the flight did not end cleanly on SIGINT: $(cat "$work/stop"/*.log)"
    steps=$(json "$work/stop/summary.json" steps)
    rows=$(( $(wc -l < "$work/stop/history.csv") - 1 ))
    (( steps > 0 && steps < 600000 )) || fail "the flight flew $steps steps"
    (( rows == steps + 1 )) || fail "history.csv has $rows rows for $steps steps"
    [[ -f "$work/stop/report/fig4_trajectory.png" ]] || fail "no report after a stopped flight"
    echo "stopped after $steps steps"
    ;;
  concurrent_flights_never_cross)
    # Two different flights at once, each on the domain the launcher picks from 130-131: each
    # gives the history it gives alone, so neither saw a message of the other.
    export FLIGHT_DDS_DOMAINS=130-131
    fly --end-time 3 --out "$work/turn_alone"
    fly --end-time 3 --scenario "$here/scenarios/hover.json" --out "$work/hover_alone"
    fly --end-time 3 --out "$work/turn_together" & turn=$!
    fly --end-time 3 --scenario "$here/scenarios/hover.json" --out "$work/hover_together" & hover=$!
    wait "$turn" || fail "the turn flown together with the hover failed"
    wait "$hover" || fail "the hover flown together with the turn failed"
    a=$(cat "$work/turn_together/dds_domain") b=$(cat "$work/hover_together/dds_domain")
    [[ $a != "$b" ]] || fail "both flights were given DDS domain $a"
    cmp "$work/turn_alone/history.csv" "$work/turn_together/history.csv" || fail "the turn changed next to the hover"
    cmp "$work/hover_alone/history.csv" "$work/hover_together/history.csv" || fail "the hover changed next to the turn"
    # With both domains held, a third flight is refused before anything starts.
    exec 8>"${XDG_RUNTIME_DIR:-/tmp}/flight-dds-domains/130.lock" 9>"${XDG_RUNTIME_DIR:-/tmp}/flight-dds-domains/131.lock"
    flock -n 8 && flock -n 9 || fail "cannot hold the test's domains"
    if fly --end-time 1 --out "$work/third" 2>"$work/third.err"; then fail "a flight started without a free domain"; fi
    grep -q "every DDS domain in 130-131 is held" "$work/third.err" || fail "no clear refusal: $(cat "$work/third.err")"
    echo "flights on domains $a and $b, each identical to its solo run"
    ;;
  *) fail "unknown case $1" ;;
esac
echo "PASSED: $1"
