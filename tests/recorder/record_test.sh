#!/usr/bin/env bash
# Recorder flight tests: a bemt flight recorded by deploy/flight.sh, read with Foxglove's
# JavaScript MCAP and OMG IDL readers (js/check_mcap.js), replayed into a second recorder,
# and a recorder killed with SIGKILL then recovered. DDS domains 150-159.
#   record_test.sh CASE [VENDOR]  (exit 77 = skipped: node or the npm packages are missing)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:-$here/build}"
js="$here/tests/recorder/js"
work="$(mktemp -d)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
command -v node >/dev/null || { echo "SKIPPED: node is not installed"; exit 77; }
[[ -d "$js/node_modules/@mcap/core" && -d "$js/node_modules/@foxglove/omgidl-serialization" ]] \
  || { echo "SKIPPED: run 'npm ci --prefix tests/recorder/js' first"; exit 77; }
fly() { "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt "$@"; }  # bemt unless a test says resolved
check() { node "$js/check_mcap.js" "$@"; }

case "$1" in
  resolved_fidelity_flies_in_lockstep_on_a_tiny_mesh)
    # Issue 4: the fluid service on the Euler CFD (moving domain, eight sliding rotor zones) in
    # lock-step with dynamics and autopilot, on a deliberately tiny mesh (about 94,000 cells):
    # every step flown, residuals and inner iterations reported, loads that carry the vehicle
    # and whose parts add up, snapshots written.
    "$build/services/fluid/mesh_tool/flight_mesh" --vehicle "$here/vehicles/sd03.json" --no-mass-properties \
      --preset coarse --blade-size 0.07 --hub-size 0.07 --interface-size 0.3 --fuselage-size 0.5 \
      --farfield-size 20 --output "$work/mesh" > "$work/mesh.log" 2>&1 || fail "flight_mesh: $(tail -5 "$work/mesh.log")"
    # (the bemt flight of the comparison takes the first free domain of FLIGHT_DDS_DOMAINS: 155, which no
    # other case uses; 158 was the Fast DDS observer case's, and the two cases side by side held each other off)
    FLIGHT_DDS_DOMAINS=155-155 fly --domain 157 --fidelity resolved --mesh-dir "$work/mesh" --end-time 0.004 --spin-up 0.002 \
        --inner-iterations 2 --snapshot-every 2 --out "$work/r" || fail "the resolved flight failed"
    check "$work/r/flight.mcap" --series > "$work/r.json" || fail "the JS reader refused the recording"
    /usr/bin/python3 - "$work/r.json" "$work/r/history.csv" "$work/r/snapshots/flow.pvd" <<'PY'
import csv, json, sys
js = json.load(open(sys.argv[1])); rows = list(csv.DictReader(open(sys.argv[2])))
pvd = open(sys.argv[3]).read()
def check(ok, what):
    if not ok: sys.exit("FAILED: " + what)
t = js["topics"]
check(len(rows) == 5 and t["BodyLoads"]["count"] == 5, "every step of the 4 ms flight, in lock-step")
fluid = t["FluidStatus"]["last"]
check(fluid["fidelity"] == "resolved", "the fluid says resolved")
check(1 <= fluid["inner_iterations"] <= 2 and fluid["residual_initial"] > 0, "inner iterations and residuals reported")
loads = t["BodyLoads"]["last"]
thrust = loads["rotor_thrust"]
check(all(x > 0 for x in thrust), "every rotor pushes along its axis: %s" % thrust)
# The parts add up: fuselage plus the eight rotors is the total, in force and torque.
for k in range(3):
    parts = loads["fuselage_force"][k] + sum(f[k] for f in loads["rotor_force"])
    check(abs(parts - loads["force"][k]) <= 1e-9 * max(1.0, abs(loads["force"][k])), "force parts add up (%d)" % k)
    parts = loads["fuselage_torque"][k] + sum(f[k] for f in loads["rotor_torque"])
    check(abs(parts - loads["torque"][k]) <= 1e-9 * max(1.0, abs(loads["torque"][k])), "torque parts add up (%d)" % k)
# Counter-rotating pairs: the shaft torques nearly cancel in yaw (body y), unlike their sum.
q = loads["rotor_shaft_torque"]
check(all(x > 0 for x in q), "every rotor's shaft torque resists its spin: %s" % q)
check(abs(loads["torque"][1]) < 0.1 * sum(q), "yaw torque %.1f N m against %.1f N m of shaft torque" % (loads["torque"][1], sum(q)))
check(pvd.count("<DataSet") == 2, "snapshots at steps 2 and 4 (after the spin-up)")
print("resolved: lift %.0f N, thrust per rotor %.0f..%.0f N, yaw %.1f N m, residual %.2e -> %.2e" %
      (loads["force"][1], min(thrust), max(thrust), loads["torque"][1], fluid["residual_initial"], fluid["residual_final"]))
PY
    ls "$work/r/snapshots" | grep -q "flow_wall_000001.vtu" || fail "no wall snapshot"
    # The rig's plant (the default for resolved): the autopilot designs on it and the fluid
    # spins up to its hover speed, 214.5 rad/s for sd03's 3,923 N on eight rotors (the line of
    # slope K_T = 4.664 N s/rad through the rig's mean point, 469.5 N at 210 rad/s).
    grep -q "autopilot: plant from .*sd03_propeller_rig_coarse.json: K_T 4.664 N s/rad, K_A 0.524 N m s/rad, hover 214.5 rad/s" \
      "$work/r/autopilot.log" || fail "the autopilot did not take the rig's plant: $(cat "$work/r/autopilot.log")"
    grep -q "spin-up 0.002 s to 214.5 rad/s" "$work/r/fluid.log" || fail "the fluid did not spin up to the rig's hover speed"
    # And the bemt flight of the same scenario beside it.
    grep -E -q "^ +paper +resolved +bemt$" "$work/r/comparison.txt" && grep -E -q "^flight time \[s\] +- +0.00 +0.00$" "$work/r/comparison.txt" \
      || fail "no comparison with the bemt flight: $(cat "$work/r/comparison.txt" "$work/r/bemt.log" 2>&1 | tail -20)"
    # Issue 6: a resolved flight resumed from a checkpoint equals the uninterrupted one, bit for
    # bit. The flight of 6 steps saves every 2; the same flight stopped at step 4 is resumed
    # from its step-2 checkpoint (flow field, BDF2 history, zone angles) and flown to step 6.
    resolved=(--domain 157 --fidelity resolved --mesh-dir "$work/mesh" --spin-up 0.002 --inner-iterations 2
              --checkpoint-every 2 --no-compare)
    fly "${resolved[@]}" --end-time 0.006 --out "$work/whole" || fail "the 6-step resolved flight failed"
    fly "${resolved[@]}" --end-time 0.004 --out "$work/parts" || fail "the 4-step resolved flight failed"
    for role in dynamics autopilot fluid monitor recorder; do rm -f "$work/parts/checkpoints/$role/4.json"*; done
    [[ -f "$work/parts/checkpoints/fluid/2.json.flow" ]] || fail "no flow file beside the fluid's checkpoint"
    mv "$work/parts/history.csv" "$work/parts/history.csv.partial"  # as a broken flight leaves it
    fly "${resolved[@]}" --end-time 0.006 --resume --out "$work/parts" 2> "$work/resume.err" \
      || fail "the resumed resolved flight failed: $(cat "$work/resume.err")"
    grep -q "resuming the flight in .* from step 2" "$work/resume.err" || fail "did not resume from step 2"
    cmp "$work/whole/history.csv" "$work/parts/history.csv" || fail "the resumed resolved flight differs"
    echo "resolved flight resumed at step 2: history identical to the uninterrupted flight"
    ;;
  supervised_flight_survives_kill_9_of_each_role)
    # Issue 6: kill -9 each role in turn during a supervised flight; the launcher restarts the
    # services from the newest complete checkpoint, and the flight's history and recording
    # equal those of the flight that was never interrupted, every step exactly once.
    fly --domain 156 --end-time 15 --checkpoint-every 500 --out "$work/ref"
    fly --domain 156 --end-time 15 --checkpoint-every 500 --supervise --max-restarts 5 --out "$work/sup" \
        > "$work/sup.out" 2> "$work/sup.err" &
    launcher=$!
    pids+=("$launcher")
    newest() { ls "$work/sup/checkpoints/recorder" 2>/dev/null | sed -n 's/\.json$//p' | sort -n | tail -1 || true; }
    pattern() {
      case "$1" in
        monitor) echo "flight_monitor .*--out $work/sup( |$)" ;;
        recorder) echo "recorder .*--out $work/sup/flight.mcap" ;;
        *) echo "$work/sup/$1_stats.json" ;;
      esac
    }
    killed=()
    for role in fluid dynamics autopilot monitor recorder; do
      # Wait until the flight has saved a checkpoint beyond the previous restart, then kill.
      before="$(newest)"; before="${before:-0}"
      for _ in $(seq 300); do
        now="$(newest)"
        [[ -n "$now" ]] && (( now > before )) && break
        sleep 0.05
      done
      victim=$(pgrep -f -- "$(pattern "$role")" | head -1 || true)
      [[ -n "$victim" ]] || break  # the flight may have ended: checked below
      kill -9 "$victim"
      killed+=("$role@$now")
      # Wait for the launcher to restart the flight (the restarted role has a new pid).
      for _ in $(seq 200); do
        again=$(pgrep -f -- "$(pattern "$role")" | head -1 || true)
        [[ -n "$again" && "$again" != "$victim" ]] && break
        sleep 0.05
      done
    done
    wait "$launcher" || fail "the supervised flight failed: $(cat "$work/sup.err")"
    echo "killed (role@newest checkpoint): ${killed[*]}"
    (( ${#killed[@]} == 5 )) || fail "the flight ended before every role was killed: ${killed[*]}: $(cat "$work/sup.err")"
    (( $(grep -c "restart .* from step" "$work/sup.err") == 5 )) || fail "expected 5 restarts: $(cat "$work/sup.err")"
    cmp "$work/ref/history.csv" "$work/sup/history.csv" || fail "the supervised flight's history differs"
    # The monitor resumed from its checkpoint (the summary's state and the turn's section with
    # its forces) gives the uninterrupted flight's summary: radius and force balance alike.
    /usr/bin/python3 - "$work/ref/summary.json" "$work/sup/summary.json" <<'PY' || fail "the supervised flight's summary differs"
import json, sys
ref, sup = (json.load(open(p)) for p in sys.argv[1:3])
for key in ["turning_radius_m", "section_samples", "altitude_loss_time_s", "roll_overshoot_after_turn_deg"]:
    if ref[key] != sup[key]: sys.exit(f"FAILED: {key}: {sup[key]!r} resumed, {ref[key]!r} uninterrupted")
if ref["force_balance"] != sup["force_balance"]:
    sys.exit(f"FAILED: force_balance: {sup['force_balance']!r} resumed, {ref['force_balance']!r} uninterrupted")
PY
    check "$work/sup/flight.mcap" --series > "$work/sup.json" || fail "the JS reader refused the recording"
    check "$work/ref/flight.mcap" --series > "$work/ref.json" || fail "the JS reader refused the reference"
    /usr/bin/python3 - "$work/ref.json" "$work/sup.json" <<'PY'
import json, sys
ref, sup = (json.load(open(p)) for p in sys.argv[1:3])
def check(ok, what):
    if not ok: sys.exit("FAILED: " + what)
for topic in ["VehicleState", "RotorCommand", "BodyLoads", "AutopilotStatus", "FluidStatus", "RunInfo"]:
    a, b = ref["topics"][topic], sup["topics"][topic]
    check(a["count"] == b["count"], f"{topic}: {b['count']} messages recorded, {a['count']} uninterrupted")
    check(b["sequences_in_order"], f"{topic}: sequences count up from 0")
check(ref["vehicle_state_series"] == sup["vehicle_state_series"], "every recorded state equals the uninterrupted flight's, in order")
print("recording: %d states, each step once, equal to the uninterrupted flight" % sup["topics"]["VehicleState"]["count"])
PY
    grep "restart" "$work/sup.err"
    ;;
  observer_stopped_or_slowed_loses_no_step)
    # Issue 16 item 1: observers never lose a step. On vendor $2, a 6 s bemt flight three times:
    # undisturbed; with the recorder stopped (SIGSTOP) for 2 s once it has saved step 2000; and
    # with a third observer, joined before the flight, that takes 3 ms per step from step 1000
    # to 3500, which brings it more than the 1000-sample history behind. The disturbed flights must end cleanly with
    # every step recorded exactly once and the undisturbed flight's history, byte for byte.
    vendor="$2" domain=$([[ "$2" == cyclone ]] && echo 159 || echo 158)
    flags=(--domain "$domain" --dds "$vendor" --end-time 6 --no-compare)
    wait_for_checkpoint() { for _ in $(seq 600); do [[ -f "$1" ]] && return 0; sleep 0.02; done; fail "no $1"; }
    steps_once() {  # DIR: each step topic holds steps 0..6000 exactly once, and the history is the reference's
      check "$1/flight.mcap" --series > "$1/js.json" || fail "the JS reader refused $1/flight.mcap"
      /usr/bin/python3 - "$1/js.json" <<'PY' || fail "$1: steps lost or repeated"
import json, sys
js = json.load(open(sys.argv[1])); t = js["topics"]
for topic in ["VehicleState", "RotorCommand", "BodyLoads", "AutopilotStatus", "FluidStatus"]:
    if t[topic]["count"] != 6001: sys.exit(f"FAILED: {topic}: {t[topic]['count']} messages for steps 0..6000")
if [row[0] for row in js["vehicle_state_series"]] != list(range(6001)): sys.exit("FAILED: VehicleState steps not 0..6000 once each")
PY
      cmp "$work/ref/history.csv" "$1/history.csv" || fail "$1: the history differs from the undisturbed flight's"
    }
    wall() { /usr/bin/python3 -c "import json,sys; print('%.1f' % json.load(open(sys.argv[1]))['wall_time_s'])" "$1/summary.json"; }
    fly "${flags[@]}" --out "$work/ref" || fail "the undisturbed flight failed"
    fly "${flags[@]}" --out "$work/stopped" > "$work/stopped.out" 2> "$work/stopped.err" &
    launcher=$!
    pids+=("$launcher")
    wait_for_checkpoint "$work/stopped/checkpoints/recorder/2000.json"
    victim=$(pgrep -f -- "recorder .*--out $work/stopped/flight.mcap" | head -1)
    kill -STOP "$victim"; sleep 2; kill -CONT "$victim"
    wait "$launcher" || fail "the flight with the recorder stopped for 2 s failed: $(cat "$work/stopped.err")"
    steps_once "$work/stopped"
    "$SLOW_OBSERVER" "$vendor" "$domain" 1000 1000 3500 > "$work/observer.txt" 2> "$work/observer.err" &
    observer=$!
    pids+=("$observer")
    for _ in $(seq 100); do grep -q ready "$work/observer.txt" 2>/dev/null && break; sleep 0.05; done
    # The observer is the flight's own third one: counted (--extra-observers 1), so the writers
    # wait for it to match before step 0. An uncounted one receives only what the writers still
    # hold when its discovery completes: on Fast DDS, where a participant is sometimes found a
    # second late, it missed the first 275-575 BodyLoads of this fast flight (two runs in five),
    # which an earlier version of this test, not checking the first step, took for a lost tail.
    fly "${flags[@]}" --extra-observers 1 --out "$work/slow" > "$work/slow.out" 2> "$work/slow.err" &
    launcher=$!
    pids+=("$launcher")
    wait "$observer" || fail "the slow observer lost or repeated steps: $(cat "$work/observer.txt" "$work/observer.err")"
    wait "$launcher" || fail "the flight with a slow observer failed: $(cat "$work/slow.err")"
    steps_once "$work/slow"
    grep -q "^first [0-9]* last 6000 steps [0-9]* gaps 0$" "$work/observer.txt" || fail "slow observer: $(cat "$work/observer.txt")"
    echo "slow observer: $(tail -1 "$work/observer.txt")"
    echo "bench: $vendor 6 s bemt flight wall time (monitor): undisturbed $(wall "$work/ref") s," \
         "recorder stopped 2 s $(wall "$work/stopped") s, an observer at 3 ms per step for 2500 steps $(wall "$work/slow") s"
    ;;
  recorded_flight_counts_and_values_match_history)
    fly --domain 150 --end-time 2 --out "$work/f"
    check "$work/f/flight.mcap" --series > "$work/js.json" || fail "the JS reader refused the recording"
    /usr/bin/python3 - "$work/js.json" "$work/f/history.csv" "$work/f/summary.json" <<'PY'
import csv, json, sys
js = json.load(open(sys.argv[1])); rows = list(csv.DictReader(open(sys.argv[2])))
steps = json.load(open(sys.argv[3]))["steps"]
def check(ok, what):
    if not ok: sys.exit("FAILED: " + what)
t = js["topics"]
for topic in ["VehicleState", "RotorCommand", "BodyLoads", "AutopilotStatus", "FluidStatus"]:
    check(t[topic]["count"] == steps + 1, f"{topic}: {t[topic]['count']} messages for {steps} steps (+1 for step 0)")
    check(t[topic]["statistics_count"] == t[topic]["count"], f"{topic}: statistics agree")
    check(t[topic]["sequences_in_order"], f"{topic}: sequences count up from 0")
    check(t[topic]["schema"] == "flight::" + topic and t[topic]["qos_profile"] == "step_stream", f"{topic}: schema, QoS")
check(t["RunInfo"]["count"] == 1 and t["RunInfo"]["qos_profile"] == "latched", "one latched RunInfo")
check(t["RunInfo"]["first"]["step_count"] == steps, "RunInfo decodes: step_count")
check(t["FlightControl"]["count"] == 0, "no stop request")
check(t["VehicleState"]["last"]["last"] is True, "the last VehicleState says last")
check(t["FluidStatus"]["first"]["fidelity"] == "bemt", "strings decode")
series = js["vehicle_state_series"]
check(len(series) == len(rows), "a VehicleState per history row")
for (step, time, x, y, z), row in zip(series, rows):
    # history.csv prints with %.17g, so the doubles compare exactly.
    check(step == int(row["step"]) and time == float(row["time_s"]), f"step/time at step {step}")
    check((x, y, z) == (float(row["x_m"]), float(row["y_m"]), float(row["z_m"])), f"position at step {step}")
last = rows[-1]
check(abs(t["BodyLoads"]["last"]["force"][1] - float(last["fy_N"])) == 0, "BodyLoads force of the last step")
check(t["RotorCommand"]["last"]["rotor_speed"][0] == float(last["rotor0_rad_s"]), "RotorCommand of the last step")
print(f"{js['messages']} messages in {js['chunks']} chunks; every VehicleState equals history.csv")
PY
    ;;
  replay_into_second_recorder_holds_same_messages)
    fly --domain 151 --end-time 1 --out "$work/f"
    "$build/services/recorder/recorder" --domain 152 --out "$work/replayed.mcap" > "$work/recorder2.txt" &
    pids+=($!)
    "$build/services/recorder/replay" --domain 152 --as-fast-as-possible --no-progress "$work/f/flight.mcap"
    wait "${pids[0]}" || fail "the second recorder failed"
    cat "$work/recorder2.txt"
    check "$work/f/flight.mcap" > "$work/a.json" || fail "JS reader refused the original"
    check "$work/replayed.mcap" > "$work/b.json" || fail "JS reader refused the replayed recording"
    /usr/bin/python3 - "$work/a.json" "$work/b.json" <<'PY'
import json, sys
a, b = (json.load(open(p))["topics"] for p in sys.argv[1:])
for topic in a:
    if (a[topic]["count"], a[topic]["digest"]) != (b[topic]["count"], b[topic]["digest"]):
        sys.exit(f"FAILED: {topic}: {a[topic]['count']} recorded, {b[topic]['count']} replayed, or other bytes")
print("every topic holds the same messages, byte for byte, in the same order")
PY
    # A paced, filtered replay: only VehicleState between 0.2 s and 0.4 s of simulation time.
    # It has no last step: the recorder ends when the replay (its VehicleState writer) leaves.
    "$build/services/recorder/recorder" --domain 153 --window --out "$work/window.mcap" > "$work/window.txt" &
    pids+=($!)
    "$build/services/recorder/replay" --domain 153 --rate 4 --start 0.2 --end 0.4 --topics VehicleState \
        --no-progress "$work/f/flight.mcap"
    wait "${pids[1]}" || fail "the window recorder failed"
    grep -q "dynamics role leaving" "$work/window.txt" || fail "the window recorder ended otherwise: $(cat "$work/window.txt")"
    check "$work/window.mcap" --series > "$work/w.json" || fail "JS reader refused the window recording"
    /usr/bin/python3 - "$work/w.json" <<'PY'
import json, sys
w = json.load(open(sys.argv[1]))
times = [row[1] for row in w["vehicle_state_series"]]
if not (len(times) == 201 and abs(times[0] - 0.2) < 1e-9 and abs(times[-1] - 0.4) < 1e-9):
    sys.exit(f"FAILED: window replay gave {len(times)} states from {times[:1]} to {times[-1:]}")
if any(t["count"] for name, t in w["topics"].items() if name != "VehicleState"):
    sys.exit("FAILED: --topics let other topics through")
print("the window replay published VehicleState 0.2 s .. 0.4 s only")
PY
    ;;
  killed_recorder_is_recovered_and_accepted_by_js_reader)
    fly --domain 154 --end-time 600 --step-timeout 5 --out "$work/k" > /dev/null 2>&1 &
    launcher=$!
    pids+=($launcher)
    recorder=""
    for _ in $(seq 600); do  # until two or more chunks (1 MiB each uncompressed, ~0.7 MB on disk) are there
      recorder=$(pgrep -f -- "--out $work/k/flight.mcap" || true)
      [[ -n "$recorder" && -f "$work/k/flight.mcap" && $(stat -c %s "$work/k/flight.mcap") -gt 1500000 ]] && break
      sleep 0.1
    done
    [[ -n "$recorder" ]] || fail "the recorder never started"
    kill -9 "$recorder"
    dyn=$(pgrep -f -- "$work/k/dynamics_stats.json" || true)
    [[ -n "$dyn" ]] && kill -INT "$dyn"
    wait "$launcher" 2>/dev/null || true
    cp "$work/k/flight.mcap" "$work/killed.mcap"
    if check "$work/killed.mcap" > /dev/null 2>&1; then fail "the JS reader accepted a truncated file"; fi
    "$build/services/recorder/recorder" recover "$work/killed.mcap" "$work/recovered.mcap" | tee "$work/recover.txt"
    check "$work/recovered.mcap" --series > "$work/r.json" || fail "the JS reader refused the recovered file"
    /usr/bin/python3 - "$work/r.json" "$work/recover.txt" <<'PY'
import json, re, sys
r = json.load(open(sys.argv[1])); said = open(sys.argv[2]).read()
n = int(re.search(r"recovered (\d+) messages", said).group(1))
if r["messages"] != n or r["chunks"] < 2: sys.exit(f"FAILED: JS reader sees {r['messages']} messages, recover wrote {n}")
steps = [row[0] for row in r["vehicle_state_series"]]
if steps != list(range(len(steps))): sys.exit("FAILED: the recovered VehicleStates are not steps 0, 1, 2, ...")
print(f"recovered {n} messages: VehicleState steps 0..{steps[-1]}; JS reader accepts the file")
PY
    ;;
  *) fail "unknown case $1" ;;
esac
echo "PASSED: $*"
