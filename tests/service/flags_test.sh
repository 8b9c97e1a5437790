#!/usr/bin/env bash
# Flags and files that every service, and flight.sh before it starts anyone, refuse with a
# message naming what is wrong. No DDS: a refused service never creates its participant (and
# should one not refuse, --dds inproc --match-timeout 1 keeps it off the network and short).
#   flags_test.sh CASE
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:?FLIGHT_BUILD_DIR: the build folder}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

declare -A binary=(
  [dynamics]=services/dynamics/service/dynamics
  [autopilot]=services/autopilot/service/autopilot
  [fluid]=services/fluid/service/fluid
  [monitor]=services/recorder/flight_monitor
  [recorder]=services/recorder/recorder
)
lockstep_roles=(dynamics autopilot fluid)  # service_main: a refusal is exit status 2
# The autopilot designs its gains on a rotor-plant file: the bemt model's, made as flight.sh does.
plant="$work/rotor_plant_bemt.json"
"$build/services/fluid/bemt/bemt_plant" --vehicle "$here/vehicles/sd03.json" --scenario "$here/scenarios/turn.json" \
  --out "$plant" > /dev/null || fail "bemt_plant could not make $plant"

# refused ROLE WHAT ARGS...: the service exits non-zero (2 for the lock-step roles) and its
# message contains WHAT.
refused() {
  local role="$1" what="$2" rc=0 out=(); shift 2
  [[ $role == monitor || $role == recorder ]] && out=(--out "$work/out_$role")
  "$build/${binary[$role]}" --dds inproc --match-timeout 1 "${out[@]}" "$@" > "$work/said" 2>&1 || rc=$?
  ((rc != 0)) || fail "$role accepted $*"
  if [[ " ${lockstep_roles[*]} " == *" $role "* ]]; then ((rc == 2)) || fail "$role refused $* with status $rc, not 2"; fi
  grep -qF -- "$what" "$work/said" || fail "$role refused $* without naming '$what': $(cat "$work/said")"
}
refused_by_every_service() {  # what args...
  local what="$1" role; shift
  for role in "${!binary[@]}"; do refused "$role" "$what" "$@"; done
}

bad_scenario() {  # file: the turn with an end time beyond the 3600 s a scenario may fly
  /usr/bin/python3 - "$here/scenarios/turn.json" "$1" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s["end_time_s"] = 5000
json.dump(s, open(sys.argv[2], "w"))
PY
}
autopilot_file_with() {  # file loop gain value: deploy/autopilot.json with one override
  /usr/bin/python3 - "$here/deploy/autopilot.json" "$@" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))
a["overrides"] = {sys.argv[3]: {sys.argv[4]: float(sys.argv[5])}}
json.dump(a, open(sys.argv[2], "w"))
PY
}

case "$1" in
  end_time_nan_inf_negative_zero_and_beyond_3600_s_refused_by_every_service)
    for t in nan inf -5 0 1e7 3600.5 ten; do
      refused_by_every_service "--end-time" --end-time "$t"
    done
    # A flight of the longest a scenario may fly is accepted (checked without flying).
    "$build/${binary[dynamics]}" --check --end-time 3600 || fail "--end-time 3600 refused"
    ;;
  timeouts_that_are_not_finite_positive_seconds_refused)
    for flag in --step-timeout --match-timeout; do
      for t in nan inf -1 0; do
        "$build/${binary[dynamics]}" --dds inproc "$flag" "$t" > "$work/said" 2>&1 && fail "dynamics accepted $flag $t"
        grep -qF -- "$flag" "$work/said" || fail "$flag $t refused without naming it: $(cat "$work/said")"
      done
    done
    ;;
  bad_scenario_refused_by_every_service_naming_file_and_key)
    bad_scenario "$work/long.json"
    refused_by_every_service "$work/long.json: end_time_s" --scenario "$work/long.json"
    ;;
  override_gain_outside_its_range_refused_naming_file_and_key)
    # The issue's roll-rate kp of -1e300, and a pitch-rate kp far beyond the design's reach.
    autopilot_file_with "$work/rolled_over.json" roll_rate kp -1e300
    refused autopilot "$work/rolled_over.json: overrides.roll_rate.kp" --check --autopilot-config "$work/rolled_over.json"
    autopilot_file_with "$work/huge.json" pitch_rate ki 1e9
    refused autopilot "$work/huge.json: overrides.pitch_rate.ki" --check --autopilot-config "$work/huge.json"
    autopilot_file_with "$work/altitude.json" altitude kp 1e4
    refused autopilot "$work/altitude.json: overrides.altitude.kp" --check --autopilot-config "$work/altitude.json"
    ;;
  override_gain_of_the_wrong_sign_refused_and_one_in_range_accepted)
    # The forward-speed loop's plant is -g: its gains are negative, a positive one is refused.
    autopilot_file_with "$work/wrong_sign.json" forward_speed kp 0.2
    refused autopilot "$work/wrong_sign.json: overrides.forward_speed.kp" --check --autopilot-config "$work/wrong_sign.json"
    autopilot_file_with "$work/tuned.json" forward_speed kp -0.3
    "$build/${binary[autopilot]}" --check --autopilot-config "$work/tuned.json" --rotor-plant "$plant" \
      || fail "a gain in its range was refused"
    autopilot_file_with "$work/tuned.json" roll_rate kp 40
    "$build/${binary[autopilot]}" --check --autopilot-config "$work/tuned.json" --rotor-plant "$plant" \
      || fail "a gain in its range was refused"
    ;;
  autopilot_without_a_rotor_plant_file_refused_saying_how_to_make_one)
    # It links no rotor model, so without the file it has no plant to design on.
    refused autopilot "make one with bemt_plant --out FILE" --check
    "$build/${binary[autopilot]}" --check --rotor-plant "$plant" || fail "the autopilot refused the bemt plant file"
    ;;
  flight_sh_refuses_bad_flags_and_files_before_starting_anyone)
    fly() { "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt --domain 119 "$@"; }
    bad_scenario "$work/long.json"
    autopilot_file_with "$work/rolled_over.json" roll_rate kp -1e300
    n=0
    for args in "--end-time nan" "--end-time -5" "--end-time 1e7" "--step-timeout inf" \
                "--extra-observers two" \
                "--scenario $work/long.json" "--autopilot-config $work/rolled_over.json"; do
      n=$((n + 1))
      rc=0
      # shellcheck disable=SC2086  # the arguments split on spaces by design
      fly $args --out "$work/flight$n" > "$work/said" 2>&1 || rc=$?
      ((rc == 2)) || fail "flight.sh $args: status $rc, not 2: $(cat "$work/said")"
      what="${args%% *}"
      [[ $what == --scenario ]] && what="$work/long.json: end_time_s"
      [[ $what == --autopilot-config ]] && what="$work/rolled_over.json: overrides.roll_rate.kp"
      grep -qF -- "$what" "$work/said" || fail "flight.sh $args refused without naming '$what': $(cat "$work/said")"
      # Refused before anyone started: no domain taken, no service's log.
      [[ ! -e "$work/flight$n/dds_domain" ]] && ! compgen -G "$work/flight$n/*.log" > /dev/null \
        || fail "flight.sh $args started the flight before refusing it"
    done
    # A --secure flight refused for want of identities leaves the previous flight in OUT as it was.
    mkdir -p "$work/previous"
    echo '{"steps": 20001}' > "$work/previous/summary.json"
    echo "t_s,x_m" > "$work/previous/history.csv"
    rc=0
    fly --secure --out "$work/previous" > "$work/said" 2>&1 || rc=$?
    ((rc == 2)) || fail "flight.sh --secure without identities: status $rc, not 2: $(cat "$work/said")"
    grep -qF -- "prepare the identities first" "$work/said" || fail "flight.sh --secure refused without saying why: $(cat "$work/said")"
    [[ -f "$work/previous/summary.json" && -f "$work/previous/history.csv" ]] \
      || fail "a refused --secure flight deleted the previous flight's files in its OUT"
    ;;
  stop_signal_before_the_flight_began_ends_each_service_with_128_plus_the_signal)
    # A service waiting for roles that never come (alone on an in-process bus) ends on SIGINT
    # or SIGTERM by itself once the stop grace (two step timeouts and 5 s) has passed, with
    # 128 + the signal and a message, instead of waiting out its match timeout. The eight cases
    # run side by side (each waits out its grace of 6 s; one after another they took over 100 s
    # on a loaded machine, near the test's timeout).
    declare -A service
    for role in dynamics autopilot fluid monitor; do
      for signal in INT TERM; do
        out=(); [[ $role == monitor ]] && out=(--out "$work/out_monitor_$signal")
        [[ $role == autopilot ]] && out=(--rotor-plant "$plant")
        "$build/${binary[$role]}" --dds inproc --match-timeout 600 --step-timeout 0.5 "${out[@]}" \
          > "$work/said_${role}_$signal" 2>&1 &
        service[$role.$signal]=$!
      done
    done
    # Signal each once it has its handler (the caught-signals mask in /proc): a background
    # process of this shell starts with SIGINT ignored, so a SIGINT sent before the service
    # installed its handler was lost, and the fluid, which takes about 0.5 s to get there on a
    # loaded machine, then waited out its match timeout (a fixed 0.5 s sleep here did that).
    for case in "${!service[@]}"; do
      pid=${service[$case]} number=$(kill -l "${case#*.}")
      for _ in $(seq 3000); do
        mask=$(awk '/^SigCgt:/ {print $2}' "/proc/$pid/status" 2>/dev/null)
        [[ -n "$mask" ]] && (( (16#$mask >> (number - 1)) & 1 )) && break
        sleep 0.01
      done
      kill -"${case#*.}" "$pid"
    done
    for case in "${!service[@]}"; do
      role=${case%.*} signal=${case#*.} said="$work/said_${case%.*}_${case#*.}"
      rc=0; wait "${service[$case]}" || rc=$?
      expected=$((128 + $(kill -l "$signal")))
      ((rc == expected)) || fail "$role ended with $rc after SIG$signal, not $expected: $(cat "$said")"
      grep -q "stopped by SIG$signal: the flight did not end within" "$said" || fail "$role said: $(cat "$said")"
    done
    ;;
  *) fail "unknown case $1" ;;
esac
echo "PASSED: $1"
