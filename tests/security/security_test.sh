#!/usr/bin/env bash
# DDS Security tests: the material of deploy/make_security.sh, and secured flights through
# deploy/flight.sh --secure with intruders on the flight's domain. DDS domains 170-174.
#   security_test.sh CASE
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
declare -a started=()
cleanup() {
  for p in "${started[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fly() { "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt "$@"; }  # bemt unless a test says resolved
fail() { echo "FAILED: $*" >&2; exit 1; }
intruder="${FLIGHT_INTRUDER:?FLIGHT_INTRUDER: the intruder program}"
end_time=3  # [s] of simulation: 3000 steps

# An identity signed by the flight's CA, with the permissions given by FLIGHT_SECURITY_PUBLISH
# and FLIGHT_SECURITY_SUBSCRIBE, in its own folder beside the flight's.
make_identity_with_ca_of() {  # flight_security_dir out_dir role
  mkdir -p "$2"
  cp "$1"/{ca_key.pem,identity_ca.pem,permissions_ca.pem} "$2"/
  "$here/deploy/make_security.sh" "$2" "$3" 2>/dev/null
}

# Starts an intruder in the background: name, domain, vendor, then its environment (VAR=value ...).
start_intruder() {
  local name="$1" domain="$2" vendor="$3"; shift 3
  env -u FLIGHT_DDS_SECURITY_DIR -u FLIGHT_DDS_SECURITY_IDENTITY "$@" \
    "$intruder" --dds "$vendor" --domain "$domain" --duration 120 > "$work/$name.out" 2>&1 &
  started+=($!)
  eval "${name}_pid=$!"
}
stop_intruder() {  # name
  local pid_var="${1}_pid"
  kill -TERM "${!pid_var}" 2>/dev/null || true
  wait "${!pid_var}" || true
  echo "[$1] $(cat "$work/$1.out")"
}
written_by() { sed -n 's/^intruder: wrote \([0-9]*\) RotorCommand.*/\1/p' "$work/$1.out"; }
matched_by() { sed -n 's/.*at most \([0-9]*\) readers matched.*/\1/p' "$work/$1.out"; }

# A secured flight on VENDOR while three intruders publish RotorCommand on its domain: (a)
# unauthenticated, (b) a valid identity whose permissions do not allow it, (c) a valid identity
# with forged permissions. Its history must equal the same flight unsecured and undisturbed.
secured_flight_ignores_intruders() {  # vendor domain plain_domain
  local vendor="$1" domain="$2" plain_domain="$3"
  "$here/deploy/make_security.sh" "$work/sec" 2>/dev/null
  # (b) a valid identity of the flight's CA that may subscribe but not publish RotorCommand.
  FLIGHT_SECURITY_PUBLISH="" FLIGHT_SECURITY_SUBSCRIBE="VehicleState" \
    make_identity_with_ca_of "$work/sec" "$work/intruder_sec" intruder
  # (c) the same CA's identity with forged permissions: "publish anything", signed (with the
  # governance) by a CA of its own that it names as its permissions CA. Locally its writer is
  # allowed; the flight's participants check its permissions against the project's CA.
  make_identity_with_ca_of "$work/sec" "$work/intruder_sec" forger
  FLIGHT_SECURITY_PUBLISH="RotorCommand" FLIGHT_SECURITY_SUBSCRIBE="VehicleState" \
    "$here/deploy/make_security.sh" "$work/fake" forger 2>/dev/null
  mkdir -p "$work/forged/forger"
  cp "$work/sec/identity_ca.pem" "$work/forged/"
  cp "$work/fake/permissions_ca.pem" "$work/fake/governance.p7s" "$work/forged/"
  cp "$work/intruder_sec/forger/cert.pem" "$work/intruder_sec/forger/key.pem" "$work/forged/forger/"
  cp "$work/fake/forger/permissions.p7s" "$work/forged/forger/"

  start_intruder open "$domain" "$vendor"
  start_intruder narrow "$domain" "$vendor" FLIGHT_DDS_SECURITY_DIR="$work/intruder_sec" FLIGHT_DDS_SECURITY_IDENTITY=intruder
  start_intruder forged "$domain" "$vendor" FLIGHT_DDS_SECURITY_DIR="$work/forged" FLIGHT_DDS_SECURITY_IDENTITY=forger
  sleep 0.5  # the intruders are on the domain before the flight starts and during all of it
  FLIGHT_DDS_SECURITY_DIR="$work/sec" fly --secure --dds "$vendor" --domain "$domain" --end-time "$end_time" --out "$work/secured" \
    || fail "the secured flight failed: $(cat "$work/secured"/*.log)"
  for name in open narrow forged; do stop_intruder "$name"; done

  fly --dds "$vendor" --domain "$plain_domain" --end-time "$end_time" --out "$work/plain" || fail "the unsecured flight failed"
  cmp "$work/secured/history.csv" "$work/plain/history.csv" \
    || fail "the secured flight with intruders differs from the undisturbed unsecured flight"
  [[ $(wc -l < "$work/secured/history.csv") -eq $((end_time * 1000 + 2)) ]] || fail "history.csv has a row per step"

  # The intruders really tried: the unauthenticated and the forged one wrote throughout the
  # flight and no reader ever matched; the narrow one was refused its writer.
  for name in open forged; do
    n="$(written_by "$name")"
    [[ -n "$n" ]] && ((n > 1000)) || fail "the $name intruder did not write during the flight"
    [[ "$(matched_by "$name")" == 0 ]] || fail "a flight reader matched the $name intruder's writer"
  done
  grep -q "create_writer refused" "$work/narrow.out" || fail "the narrow intruder's writer was not refused"
  python3 - "$work/secured/summary.json" "$work/plain/summary.json" <<'PY'
import json, sys
secured, plain = (json.load(open(p)) for p in sys.argv[1:3])
steps = secured["steps"]
print("wall time: secured %.2f s, unsecured %.2f s, %d steps: security costs %.0f us per step"
      % (secured["wall_time_s"], plain["wall_time_s"], steps,
         1e6 * (secured["wall_time_s"] - plain["wall_time_s"]) / steps))
PY
}

case "$1" in
  security_material_verifies_against_the_ca)
    "$here/deploy/make_security.sh" "$work/sec" 2>/dev/null
    for role in dynamics autopilot fluid monitor recorder replay operator; do
      openssl verify -CAfile "$work/sec/identity_ca.pem" "$work/sec/$role/cert.pem" >/dev/null \
        || fail "$role's certificate does not verify against the CA"
      openssl smime -verify -text -in "$work/sec/$role/permissions.p7s" -CAfile "$work/sec/permissions_ca.pem" \
        -out "$work/signed.xml" 2>/dev/null || fail "$role's permissions signature does not verify"
      # The signed document is the permissions file, and it names the certificate's subject.
      cmp -s <(tr -d '\r' < "$work/signed.xml") "$work/sec/$role/permissions.xml" \
        || fail "$role's signed permissions differ from permissions.xml"
      subject="$(openssl x509 -in "$work/sec/$role/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
      grep -qF "<subject_name>$subject</subject_name>" "$work/sec/$role/permissions.xml" \
        || fail "$role's permissions do not name its certificate's subject $subject"
      openssl x509 -in "$work/sec/$role/cert.pem" -noout -checkend $((9 * 365 * 86400)) >/dev/null \
        || fail "$role's certificate expires within 9 years"
    done
    openssl smime -verify -in "$work/sec/governance.p7s" -CAfile "$work/sec/permissions_ca.pem" \
      -out /dev/null 2>/dev/null || fail "the governance signature does not verify"
    openssl x509 -in "$work/sec/identity_ca.pem" -noout -text | grep -q "ASN1 OID: prime256v1" \
      || fail "the CA key is not ECDSA P-256"
    # Who may publish what (the issue's rules), read back from the permissions documents.
    publishers_of() {  # topic -> the roles whose permissions let them publish it
      for role in dynamics autopilot fluid monitor recorder operator; do
        grep -o '<publish>.*</publish>' "$work/sec/$role/permissions.xml" | grep -q "<topic>$1</topic>" && echo "$role"
      done | tr '\n' ' '
    }
    [[ "$(publishers_of RotorCommand)" == "autopilot " ]] || fail "RotorCommand publishers: $(publishers_of RotorCommand)"
    [[ "$(publishers_of VehicleState)" == "dynamics " ]] || fail "VehicleState publishers: $(publishers_of VehicleState)"
    [[ "$(publishers_of BodyLoads)" == "fluid " ]] || fail "BodyLoads publishers: $(publishers_of BodyLoads)"
    # A certificate from another CA does not verify: the check above can fail.
    "$here/deploy/make_security.sh" "$work/other" fluid 2>/dev/null
    if openssl verify -CAfile "$work/sec/identity_ca.pem" "$work/other/fluid/cert.pem" >/dev/null 2>&1; then
      fail "a certificate of another CA verifies against the project CA"
    fi
    ;;

  each_identity_may_publish_and_subscribe_only_as_the_issue_says)
    # The issue's rules, written here independently of make_security.sh: who may publish each
    # topic (replay republishes recordings), and who may read it.
    declare -A publishers=(
      [VehicleState]="dynamics replay" [RunInfo]="dynamics replay"
      [RotorCommand]="autopilot replay" [AutopilotStatus]="autopilot replay"
      [BodyLoads]="fluid replay" [FluidStatus]="fluid replay" [FlightControl]="operator replay")
    declare -A subscribers=(
      [VehicleState]="fluid autopilot monitor recorder" [RunInfo]="monitor recorder"
      [RotorCommand]="fluid monitor recorder" [AutopilotStatus]="monitor recorder"
      [BodyLoads]="dynamics monitor recorder" [FluidStatus]="monitor recorder"
      [FlightControl]="dynamics monitor recorder")
    "$here/deploy/make_security.sh" "$work/sec" 2>/dev/null
    for vendor in fastdds cyclone; do
      for role in dynamics autopilot fluid monitor recorder replay operator; do
        FLIGHT_DDS_SECURITY_DIR="$work/sec" FLIGHT_DDS_SECURITY_IDENTITY="$role" \
          "$intruder" --dds "$vendor" --domain 170 --probe 2>"$work/probe.err" \
          | grep -o 'intruder: probe [A-Za-z]* [a-z]* [a-z]*' > "$work/probe.txt" || true
        # (-o, not ^: Fast DDS's log thread writes to stdout too, and a log line may run into ours)
        for topic in "${!publishers[@]}"; do
          for mode in publish subscribe; do
            [[ $mode == publish ]] && allowed="${publishers[$topic]}" || allowed="${subscribers[$topic]}"
            [[ " $allowed " == *" $role "* ]] && expected=allowed || expected=refused
            grep -qx "intruder: probe $topic $mode $expected" "$work/probe.txt" \
              || fail "$vendor: $role should be $expected to $mode $topic; probe said: $(grep " $topic $mode " "$work/probe.txt"); its stderr: $(tail -n 5 "$work/probe.err")"
          done
        done
      done
      echo "$vendor: every identity publishes and subscribes exactly as allowed (7 roles x 7 topics)"
    done
    ;;

  missing_security_file_is_named)
    "$here/deploy/make_security.sh" "$work/sec" autopilot 2>/dev/null
    rm "$work/sec/autopilot/permissions.p7s"
    status=0
    FLIGHT_DDS_SECURITY_DIR="$work/sec" FLIGHT_DDS_SECURITY_IDENTITY=autopilot \
      "$intruder" --domain 170 --duration 0 > "$work/out.txt" 2>&1 || status=$?
    cat "$work/out.txt"
    ((status != 0)) || fail "a participant without its permissions file was created"
    grep -qF "$work/sec/autopilot/permissions.p7s" "$work/out.txt" || fail "the error does not name the missing file"
    # A security folder without an identity is refused too, naming what is missing.
    status=0
    FLIGHT_DDS_SECURITY_DIR="$work/sec" "$intruder" --domain 170 --duration 0 > "$work/out.txt" 2>&1 || status=$?
    cat "$work/out.txt"
    ((status != 0)) && grep -q "FLIGHT_DDS_SECURITY_IDENTITY" "$work/out.txt" || fail "no identity was not refused clearly"
    ;;

  intruders_leave_the_secured_flight_identical_to_an_undisturbed_one)
    secured_flight_ignores_intruders fastdds 170 171
    ;;
  cyclone_secured_flight_ignores_intruders_too)
    secured_flight_ignores_intruders cyclone 174 174
    ;;
  the_same_intruder_disturbs_an_unsecured_flight)
    # The control of the case above: without security the unauthenticated intruder's commands
    # reach the fluid, which refuses them (rotor speed beyond the vehicle's limits) or flies on
    # them, so the flight fails or its history differs from the undisturbed one.
    domain=172
    start_intruder open "$domain" fastdds
    sleep 0.5
    status=0
    fly --domain "$domain" --end-time "$end_time" --step-timeout 5 --out "$work/disturbed" > "$work/flight.out" 2>&1 || status=$?
    stop_intruder open
    fly --domain 173 --end-time "$end_time" --out "$work/plain" || fail "the undisturbed flight failed"
    if ((status == 0)) && cmp -s "$work/disturbed/history.csv" "$work/plain/history.csv"; then
      fail "the intruder did not disturb the unsecured flight"
    fi
    if ((status != 0)); then
      grep -h "error" "$work/disturbed"/*.log "$work/flight.out" | grep -q "RotorCommand" \
        || fail "the unsecured flight failed, but not on the intruder's RotorCommand: $(cat "$work/disturbed"/*.log)"
      echo "the unsecured flight failed, as expected: $(grep -h "RotorCommand" "$work/disturbed"/*.log | head -1)"
    fi
    [[ "$(matched_by open)" -gt 0 ]] || fail "no flight reader matched the intruder's writer"
    ;;
  *) fail "unknown case $1" ;;
esac
echo "PASSED: $1"
