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
# Until the flight in OUT is under way (its history growing), or fails if the launcher ended.
wait_for_flight() {  # out launcher_pid
  for _ in $(seq 300); do
    [[ -s "$1/history.csv.partial" && $(wc -l < "$1/history.csv.partial") -gt 1000 ]] && return 0
    kill -0 "$2" 2>/dev/null || fail "the flight ended before it was stopped: $(cat "$1"/*.log)"
    sleep 0.1
  done
  kill -9 "$2"; fail "the flight in $1 never got under way"
}
# A stopped flight is complete up to its last step: history.csv has a row per step, the
# summary counts them, and the recording holds every state and every step's answers.
flown_up_to_the_last_step() {  # out
  [[ -f "$1/history.csv" ]] || fail "no history.csv after the stop (only $(ls "$1"))"
  local steps rows
  steps=$(json "$1/summary.json" steps)
  rows=$(( $(wc -l < "$1/history.csv") - 1 ))
  (( steps > 0 && steps < 600000 )) || fail "the flight flew $steps steps"
  (( rows == steps + 1 )) || fail "history.csv has $rows rows for steps 0 to $steps"
  /usr/bin/python3 - "$1/recorder.txt" "$steps" <<'PY' || fail "the recording is not complete: $(cat "$1/recorder.txt")"
import re, sys
said = open(sys.argv[1]).read(); steps = int(sys.argv[2])
counts = {t: int(n) for t, n in re.findall(r"(\w+) (\d+)", said.split("): ", 1)[-1])}
for topic in ("VehicleState", "RotorCommand", "AutopilotStatus", "BodyLoads", "FluidStatus"):
    if counts.get(topic) != steps + 1:
        sys.exit(f"{topic}: {counts.get(topic)} messages for steps 0 to {steps}")
print(f"recorded steps 0 to {steps} on every step topic")
PY
}
no_process_left_of() {  # out
  ! pgrep -f -- "$1" > /dev/null || fail "processes of the flight still run: $(pgrep -af -- "$1")"
}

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
  ctrl_c_stops_every_role_with_130_and_keeps_the_flight)
    # Ctrl-C in a terminal: SIGINT to every process of the foreground process group, flight.sh
    # and every service at once. flight.sh runs as the leader of a process group of its own
    # (setsid), which then gets the signal as a terminal sends it; SIGINT as a terminal leaves it
    # (a script's background job starts with SIGINT ignored: env --default-signal undoes that).
    setsid env --default-signal=INT "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt --domain 128 --end-time 600 \
      --out "$work/int" > "$work/int.out" 2> "$work/int.err" &
    launcher=$!
    wait_for_flight "$work/int" "$launcher"
    kill -INT -- "-$launcher"
    rc=0; wait "$launcher" || rc=$?
    ((rc == 130)) || fail "flight.sh ended with $rc after Ctrl-C, not 130: $(cat "$work/int.err")"
    grep -q "stopped by SIGINT: the flight ended cleanly at step" "$work/int.err" \
      || fail "no message that says where the flight ended: $(cat "$work/int.err")"
    flown_up_to_the_last_step "$work/int"
    for role in dynamics autopilot fluid recorder; do
      grep -q "stopped by SIGINT" "$work/int/$role.log" || fail "$role did not stop on SIGINT: $(cat "$work/int/$role.log")"
    done
    no_process_left_of "$work/int"
    ;;
  sigterm_to_supervised_flight_sh_stops_it_with_143_and_no_restart)
    # flight.sh itself, not a subshell around it, gets the signal.
    "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt --domain 129 --supervise --end-time 600 \
      --out "$work/term" > "$work/term.out" 2> "$work/term.err" &
    launcher=$!
    wait_for_flight "$work/term" "$launcher"
    kill -TERM "$launcher"
    rc=0; wait "$launcher" || rc=$?
    ((rc == 143)) || fail "flight.sh ended with $rc after SIGTERM, not 143: $(cat "$work/term.err")"
    ! grep -q "restart" "$work/term.err" || fail "--supervise restarted after SIGTERM: $(cat "$work/term.err")"
    ! compgen -G "$work/term/*.attempt*.log" > /dev/null || fail "--supervise restarted after SIGTERM (attempt logs)"
    grep -q "stopped by SIGTERM: the flight ended cleanly at step" "$work/term.err" || fail "no message: $(cat "$work/term.err")"
    flown_up_to_the_last_step "$work/term"
    no_process_left_of "$work/term"
    ;;
  sigint_to_dynamics_alone_ends_the_flight_cleanly_with_130)
    # A stop asked of the dynamics role only (the others see the state marked last): the flight
    # ends at the next step and flight.sh says who was stopped.
    fly --domain 133 --end-time 600 --out "$work/stop" 2> "$work/stop.err" &
    launcher=$!
    wait_for_flight "$work/stop" "$launcher"
    kill -INT "$(pgrep -f "$work/stop/dynamics_stats.json")"
    rc=0; wait "$launcher" || rc=$?
    ((rc == 130)) || fail "flight.sh ended with $rc, not 130: $(cat "$work/stop.err")"
    grep -q "SIGINT stopped dynamics: the flight ended cleanly at step" "$work/stop.err" || fail "the stop is not named: $(cat "$work/stop.err")"
    flown_up_to_the_last_step "$work/stop"
    ;;
  full_disk_stops_the_flight_naming_the_file)
    # --out on a 2 MiB tmpfs (a mount namespace of the test's own, so the mount goes with it):
    # the disk fills within seconds of a bemt flight. The flight must stop with a non-zero
    # status, name the file that could not be written, print the services' last errors on the
    # terminal although their logs are on the full disk, and keep good checkpoints only.
    mkdir -p "$work/disk"
    rc=0
    unshare -m --propagation private bash -s "$work" "$here" > "$work/disk.out" 2> "$work/disk.err" <<'SH' || rc=$?
work="$1" here="$2"
mount -t tmpfs -o size=2m tmpfs "$work/disk" || { echo "cannot mount a tmpfs on $work/disk" >&2; exit 99; }
"$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt --domain 134 --end-time 600 --checkpoint-every 500 \
  --out "$work/disk/flight" < /dev/null
rc=$?
cp -r "$work/disk/flight/checkpoints" "$work/kept"  # off the tmpfs, which goes with this namespace
exit $rc
SH
    cat "$work/disk.err"
    ((rc != 99)) || fail "no tmpfs for the test"
    ((rc != 0)) || fail "the flight on a full disk ended with status 0"
    grep -q "No space left on device" "$work/disk.err" || fail "no service said the disk is full"
    grep -qE "cannot [a-z]+ $work/disk/flight/[^ ]+" "$work/disk.err" || fail "the file that could not be written is not named"
    # The last errors reached the terminal from the tails kept off the disk.
    grep -qE "^\[(dynamics|autopilot|fluid|recorder)\] .*error" "$work/disk.err" || fail "no service's last error on the terminal"
    # Every checkpoint left is whole (none renamed into place empty), and a step that every
    # role saved is left to resume from.
    /usr/bin/python3 - "$work/kept" <<'PY' || fail "the checkpoints left on the full disk are not good"
import json, os, sys
kept = sys.argv[1]
steps = {}
for role in sorted(os.listdir(kept)):
    for name in os.listdir(os.path.join(kept, role)):
        if not name.endswith(".json"):
            continue
        path = os.path.join(kept, role, name)
        try:
            document = json.load(open(path))
        except ValueError as e:
            sys.exit(f"{path}: not a whole checkpoint ({os.path.getsize(path)} bytes): {e}")
        steps.setdefault(role, set()).add(document["step"])
common = set.intersection(*steps.values()) if len(steps) == 5 else set()
if not common:
    sys.exit(f"no step that every role saved: {steps}")
print(f"checkpoints left whole; every role saved step {max(common)}")
PY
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
  plain_output_shows_the_phases_and_ends_with_the_summary_and_its_paths)
    # flight.sh with its output in files, as in a log (issue 14 items 5 and 6): the phases and
    # the flight's progress as plain lines (no carriage return, no terminal control), at most
    # one per 10 % of the steps or 30 s, ending with the whole; then the summary table of
    # summary.json and the paths of the report, the figures and the recording, which exist.
    "$here/deploy/flight.sh" --no-setup --fidelity bemt --domain 135 --end-time 3 --out "$work/said" \
      > "$work/said.out" 2> "$work/said.err" || fail "the flight failed: $(cat "$work/said.err")"
    cat "$work/said.err" "$work/said.out"
    ! grep -q $'[\r\033]' "$work/said.err" "$work/said.out" || fail "terminal control characters in a log"
    grep -q "^flight.sh: starting the services on DDS domain 135" "$work/said.err" || fail "no line for the services' start"
    grep -q "^flight.sh: making the flight report" "$work/said.err" || fail "no line for the report"
    flight_lines=$(grep -c '^\[flight\] step [0-9]* of 3000 ' "$work/said.err" || true)
    ((flight_lines >= 2 && flight_lines <= 12 + 2)) || fail "$flight_lines progress lines of the flight, expected one per 10 % (and the first)"
    duration='[0-9]+ (s|min [0-9]{2} s|h [0-9]{2} min)'
    grep -qE "^\[flight\] step [0-9]+ of 3000 +[0-9]+ %  elapsed $duration  left ~$duration  \|  t = " "$work/said.err" \
      || fail "no progress line with the time left"
    [[ "$(grep '^\[flight\]' "$work/said.err" | tail -n 1)" =~ ^"[flight] step 3000 of 3000  100 %  took " ]] \
      || fail "the flight's progress does not end with the whole flight"
    grep -qE '^ +paper +bemt$' "$work/said.out" || fail "no summary table headed by the paper and the fidelity"
    steps=$(json "$work/said/summary.json" steps)
    grep -qE "^time to 60 km/h \[s\] +[0-9.]+ +(-|[0-9.]+)$" "$work/said.out" || fail "no time to 60 km/h in the table"
    grep -qE "^altitude loss below the start \[m\] +- +(-|[0-9.]+)$" "$work/said.out" || fail "no altitude in the table"
    grep -qE "^wall time from launch: [0-9]+ min [0-9]+ s" "$work/said.out" || fail "no wall time from launch"
    for what in report figure recording history summary; do
      grep -q "^$what " "$work/said.out" || fail "no $what path at the end"
    done
    while read -r what path; do
      [[ -s "$path" ]] || fail "the $what at the end, $path, is not there"
    done < <(grep -E '^(report|figure|recording|history|summary) ' "$work/said.out")
    grep -q "^recording   $work/said/flight.mcap$" "$work/said.out" || fail "the recording's path is not the flight's"
    echo "$flight_lines progress lines for $steps steps; every path at the end exists"
    # --quiet: no progress, no phases, no table: only the one line that says what was written.
    "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt --domain 135 --end-time 0.5 --out "$work/quiet" \
      > "$work/quiet.out" 2> "$work/quiet.err" || fail "the quiet flight failed: $(cat "$work/quiet.err")"
    [[ ! -s "$work/quiet.err" ]] || fail "--quiet wrote on stderr: $(cat "$work/quiet.err")"
    [[ "$(cat "$work/quiet.out")" == "flight.sh: wrote $work/quiet/history.csv, $work/quiet/summary.json and $work/quiet/flight.mcap" ]] \
      || fail "--quiet wrote more than where the flight is: $(cat "$work/quiet.out")"
    ;;
  resolved_plain_output_shows_the_mesh_and_spin_up_progress_before_the_flight)
    # The resolved fidelity's long waits, as plain lines: flight_mesh's zones (a deliberately
    # tiny sd03 mesh, about 94,000 cells), then through flight.sh the fluid's spin-up, which the
    # fluid writes on flight.sh's stderr (fd 3) as well as in its log, then the flight's steps.
    "$FLIGHT_BUILD_DIR/services/fluid/mesh_tool/flight_mesh" --vehicle "$here/vehicles/sd03.json" --no-mass-properties \
      --preset coarse --blade-size 0.07 --hub-size 0.07 --interface-size 0.3 --fuselage-size 0.5 \
      --farfield-size 20 --output "$work/mesh" > "$work/mesh.out" 2> "$work/mesh.err" || fail "flight_mesh: $(cat "$work/mesh.err")"
    cat "$work/mesh.err"
    for k in 1 9; do
      grep -qE "^\[mesh\] zone $k of 9 " "$work/mesh.err" || fail "no progress line for zone $k of 9"
    done
    grep -qE '^\[mesh\] zone 9 of 9  100 %  took .*  \|  9 zones, [0-9]+ cells$' "$work/mesh.err" || fail "no last line with the cells"
    "$here/deploy/flight.sh" --no-setup --fidelity resolved --mesh-dir "$work/mesh" --spin-up 0.01 --end-time 0.002 \
      --no-compare --domain 136 --out "$work/r" > "$work/r.out" 2> "$work/r.err" || fail "the flight failed: $(cat "$work/r.err")"
    cat "$work/r.err"
    ! grep -q $'[\r\033]' "$work/r.err" || fail "terminal control characters in a log"
    grep -q "^flight.sh: starting the services .* the rotors spin up" "$work/r.err" || fail "no line that says the spin-up comes"
    grep -qE '^\[spin-up\] step 1 of 10 .* left ~.*  \|  [0-9]+ rad/s, lift [-0-9]+ N' "$work/r.err" \
      || fail "no spin-up line with its speed, lift and time left"
    grep -qE '^\[spin-up\] step 10 of 10  100 %  took ' "$work/r.err" || fail "the spin-up's progress does not end"
    grep -qE '^\[spin-up\] step 10 of 10 ' "$work/r/fluid.log" || fail "the fluid's log lost the spin-up"
    [[ $(grep -n '^\[spin-up\] step 10 of 10' "$work/r.err" | cut -d: -f1) -lt $(grep -n '^\[flight\] step' "$work/r.err" | head -n 1 | cut -d: -f1) ]] \
      || fail "the flight's progress began before the spin-up ended"
    grep -qE '^\[flight\] step 2 of 2  100 %  took ' "$work/r.err" || fail "the flight's progress does not end"
    grep -qE '^ +paper +resolved$' "$work/r.out" || fail "no summary table"
    ;;
  *) fail "unknown case $1" ;;
esac
echo "PASSED: $1"
