#!/usr/bin/env bash
# Flies a scenario with the services as separate processes over DDS (DESIGN.md section 2):
# dynamics, autopilot, fluid, the flight monitor and the MCAP recorder. Sets the project up first.
#
#   deploy/flight.sh [--scenario FILE] [--fidelity resolved|bemt] [--end-time S] [--out DIR]
#                    [--dds fastdds|cyclone] [--dds-fluid V] [--dds-dynamics V]
#                    [--dds-autopilot V] [--dds-monitor V] [--domain ID|auto] [--no-setup] [--quiet]
#                    [--autopilot-config FILE] [--external-autopilot [CMD]] [--match-timeout S]
#                    [--secure] [--checkpoint-every STEPS] [--resume] [--supervise]
#                    [--max-restarts N] [--mesh-preset coarse|medium|paper] [--mesh-dir DIR]
#                    [--spin-up S] [--inner-iterations N] [--max-rotor-angle DEG] [--pseudo-time rk|lusgs] [--snapshot-every STEPS]
#                    [--rotor-plant FILE|bemt] [--no-compare] [--ranks N [--hostfile FILE]]
#                    [--extra-observers N]
#
# --external-autopilot CMD flies with CMD (a shell command line) as the autopilot instead of
# the built-in one: flight.sh starts it itself, with FLIGHT_DDS_DOMAIN, CYCLONEDDS_URI,
# FASTRTPS_DEFAULT_PROFILES_FILE, FLIGHT_SCENARIO and FLIGHT_OUT set, logs it to
# OUT/autopilot.log and counts it as the autopilot role. Without CMD it starts everything but
# the built-in autopilot, prints the domain and waits (up to --match-timeout, default 300 s
# then) for any DDS participant that publishes RotorCommand. The contract:
# docs/external_autopilot.md.
#
# --domain auto (the default unless FLIGHT_DDS_DOMAIN is set) takes the first DDS domain id in
# FLIGHT_DDS_DOMAINS (default 10-99) that no other flight.sh on this machine holds (a lock file
# per domain, held until every process of the flight has exited), so that concurrent flights
# never see each other's messages. The domain used is written to OUT/dds_domain.
#
# --secure runs the flight with DDS Security (the built-in plugins: PKI-DH authentication,
# permissions, AES-GCM-GMAC encryption), each service as its own identity from
# FLIGHT_DDS_SECURITY_DIR, or from OUT/security, prepared there by
# deploy/make_security.sh --ca CA_DIR DIR (the CA's key stays in CA_DIR, off the flight host),
# on a DDS domain below 200 (200-230 are the replays'). Every role must then use the same
# vendor (Fast DDS or Cyclone).
#
# Checkpoints: every service saves its state every --checkpoint-every steps (default 1000; 0
# = never) into OUT/checkpoints/<role>/. --resume continues the flight in OUT from the newest
# step that every role saved; the result is identical, bit for bit, to a flight that was never
# interrupted (the fluid's checkpoint of a resolved flight holds its flow field, BDF2 history and
# zone angles in a binary file beside it). --supervise (the default for --fidelity resolved)
# does that by itself: when a
# service dies, the others are stopped and all are started again from the newest checkpoint,
# up to --max-restarts times (default 3). The logs of a failed attempt are kept as
# <role>.attemptN.log.
#
# --fidelity resolved (the default: the paper's Euler CFD) flies on the meshes in --mesh-dir
# (default meshes/<vehicle>-<preset>, made with flight_mesh from --mesh-preset, default coarse,
# if absent) with --inner-iterations pseudo-time iterations per step (default 1) of the
# --pseudo-time solver (default rk, the two-stage march; lusgs, the fluid's own default) and at
# most --max-rotor-angle degrees of rotor turn per fluid step (default 0: one fluid step per bus
# step, 12.7 degrees at hover). These defaults are the affordable flight of a 2-core machine, not
# converged steps: the README's rig studies ("Resolved CFD") give what they cost in accuracy and
# what the converged settings (--pseudo-time lusgs --inner-iterations 20 --max-rotor-angle 3)
# cost in time. The
# vehicle is held for --spin-up seconds (default 1.0) while the rotors spin up to the hover speed;
# --snapshot-every writes field snapshots (VTU/PVD) into OUT/snapshots. The autopilot designs
# its gains on --rotor-plant (default vehicles/sd03_propeller_rig_coarse.json: K_T, K_A and the
# hover speed that fluid_rig measured on the coarse mesh; "bemt": the bemt model's, which
# bemt_plant writes to OUT/rotor_plant_bemt.json before the flight), and the
# fluid spins up to that hover speed. Its default scenario is scenarios/turn_pitch25.json (the
# paper's turn with the pitch limited to 25 deg instead of 15: on the coarse mesh the airframe's
# drag keeps the vehicle too slow at 15 deg to begin the turn in time). After the flight the
# bemt fidelity flies the same scenario
# into OUT/bemt and the two summaries are compared (--no-compare: not).
# --fidelity bemt is the reduced-order model (blade elements, momentum inflow): seconds.
#
# --ranks N (resolved) runs the fluid on N MPI ranks (the fluid runs itself under mpirun; with
# --hostfile FILE on the hosts it names): rank 0 is the fluid's DDS participant, the others only
# compute, and the flight's numbers are those of one rank, bit for bit (OMP_NUM_THREADS sets the
# threads of each rank: 1 with N = the cores on a small machine). A rank that dies ends the fluid
# like any dead role (--supervise restarts it, on N ranks again, from the newest checkpoint, which
# resumes on any number of ranks).
#
# --extra-observers N: N more subscribers of your own (a live plot, a logger) of VehicleState,
# RotorCommand and BodyLoads that join the domain before the flight and must see it from step 0.
# The writers of those three topics then wait, before the first step, until the monitor, the
# recorder and these N readers have matched them (up to --match-timeout). An observer that flight.sh does not count is not waited for: it receives
# what the writers still hold when its discovery completes (their last 1000 steps), so on a
# fast flight it can miss the first steps of a topic.
#
# Everything the flight writes goes to --out (default flights/<scenario>-<fidelity>):
# history.csv, summary.json, flight.mcap (every message), report/ (figures and numbers from
# flight.mcap), and each service's log and statistics. The last lines of each service's log are
# also kept off --out (in FLIGHT_LOG_TAIL_DIR, default /dev/shm), so that its last error reaches
# the terminal even when --out is full; a file that cannot be written stops the flight, naming it.
#
# Before it starts anyone, flight.sh has the services read every file and flag (--check): a bad
# scenario, vehicle, autopilot file or flag is refused at once, naming the file and key.
#
# Progress (stderr; flight/progress.hpp in services/common): a line for each phase (set-up,
# meshing, the services' start, the report, the comparison), then the progress of the long
# ones with the time left: flight_mesh per zone, the fluid's spin-up per step with its lift,
# the monitor per flight step. On a terminal each is one line rewritten in place; when stderr
# is not a terminal (a log file), plain lines, one per 10 % of the work or 30 s. --quiet shows
# none of it. At the end (stdout): the summary table of summary.json (both fidelities after a
# resolved flight), the wall time from launch, and the paths of the report, its figures and
# the recording.
#
# Stopping: Ctrl-C (SIGINT to the terminal's process group) or SIGTERM to flight.sh ends the
# flight at its next step: every service flies that step to its end, so history.csv,
# summary.json and flight.mcap are complete up to it, and flight.sh exits with 130 (SIGINT) or
# 143 (SIGTERM), saying at which step; --supervise does not restart after a stop so asked for.
# A second Ctrl-C kills every service at once.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/deploy/mesh_cache.sh"
build="${FLIGHT_BUILD_DIR:-$here/build}"

# Stop signals (see above). Until the services run there is nothing to end: flight.sh exits.
declare -A pid=()        # role -> process id of the running attempt
declare -A done_role=()  # role -> 1 once it has exited
stop_signal=""           # INT or TERM once a stop was asked for
on_stop_signal() {  # INT|TERM
  local r
  [[ ! -t 2 || ${quiet:-0} == 1 ]] || echo >&2  # below the progress line a terminal may show
  if [[ -n "$stop_signal" ]]; then
    echo "flight.sh: SIG$1 again: killing every service now" >&2
    for r in "${!pid[@]}"; do [[ -n "${done_role[$r]:-}" ]] || kill -9 "${pid[$r]}" 2>/dev/null || true; done
    return
  fi
  stop_signal="$1"
  if ((${#pid[@]} == 0)); then
    echo "flight.sh: stopped by SIG$1 before the flight started" >&2
    exit $((128 + $(kill -l "$1")))
  fi
  echo "flight.sh: SIG$1: ending the flight at its next step (again to kill every service at once)" >&2
  # Ctrl-C reached the services already; SIGTERM to flight.sh did not: pass it on. Not to a fluid
  # on ranks: its pid is mpirun's, which would kill the ranks; it ends with the flight, which the
  # dynamics ends.
  for r in "${!pid[@]}"; do
    [[ -n "${done_role[$r]:-}" || ( $r == fluid && "${ranks:-1}" != 1 ) ]] || kill -"$1" "${pid[$r]}" 2>/dev/null || true
  done
}
trap 'on_stop_signal INT' INT
trap 'on_stop_signal TERM' TERM

scenario=""  # default: scenarios/turn_pitch25.json for resolved, scenarios/turn.json for bemt
fidelity=resolved
end_time=""
out=""
vendor_all="${FLIGHT_DDS_VENDOR:-fastdds}"
declare -A vendor=()
domain="${FLIGHT_DDS_DOMAIN:-auto}"
setup=1
quiet=0
step_timeout=""
match_timeout=""
autopilot_config=""
external=0
external_cmd=""  # --external-autopilot CMD
secure=0
checkpoint_every=1000
resume=0
supervise=""
max_restarts=3
mesh_preset=coarse
mesh_dir=""
fluid_flags=()
snapshot_every=0
extra_observers=0
spin_up=""
inner_iterations=""
max_rotor_angle=""
pseudo_time=""
rotor_plant=""
compare=1
ranks=""
hostfile=""
while (($#)); do
  case "$1" in
    --scenario) scenario="$2"; shift 2 ;;
    --fidelity) fidelity="$2"; shift 2 ;;
    --end-time) end_time="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --dds) vendor_all="$2"; shift 2 ;;
    --dds-fluid) vendor[fluid]="$2"; shift 2 ;;
    --dds-dynamics) vendor[dynamics]="$2"; shift 2 ;;
    --dds-autopilot) vendor[autopilot]="$2"; shift 2 ;;
    --dds-monitor) vendor[monitor]="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --step-timeout) step_timeout="$2"; shift 2 ;;
    --match-timeout) match_timeout="$2"; shift 2 ;;
    --autopilot-config) autopilot_config="$2"; shift 2 ;;
    --external-autopilot)  # an optional CMD follows (anything that is not an option)
      external=1; shift
      if [[ $# -gt 0 && "$1" != -* ]]; then external_cmd="$1"; shift; fi ;;
    --no-setup) setup=0; shift ;;
    --quiet) quiet=1; shift ;;
    --secure) secure=1; shift ;;
    --checkpoint-every) checkpoint_every="$2"; shift 2 ;;
    --resume) resume=1; shift ;;
    --supervise) supervise=1; shift ;;
    --max-restarts) max_restarts="$2"; shift 2 ;;
    --mesh-preset) mesh_preset="$2"; shift 2 ;;
    --mesh-dir) mesh_dir="$2"; shift 2 ;;
    --spin-up) spin_up="$2"; shift 2 ;;
    --inner-iterations) inner_iterations="$2"; shift 2 ;;
    --max-rotor-angle) max_rotor_angle="$2"; shift 2 ;;
    --pseudo-time) pseudo_time="$2"; shift 2 ;;
    --rotor-plant) rotor_plant="$2"; shift 2 ;;
    --no-compare) compare=0; shift ;;
    --ranks) ranks="$2"; shift 2 ;;
    --hostfile) hostfile="$2"; shift 2 ;;
    --snapshot-every) snapshot_every="$2"; shift 2 ;;
    --extra-observers) extra_observers="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *) echo "flight.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$fidelity" == resolved ]] && scenario="${scenario:-$here/scenarios/turn_pitch25.json}"
scenario="${scenario:-$here/scenarios/turn.json}"
[[ -f "$scenario" ]] || { echo "flight.sh: scenario file not found: $scenario" >&2; exit 2; }
[[ "$fidelity" == resolved || "$fidelity" == bemt ]] || { echo "flight.sh: --fidelity must be resolved or bemt, got '$fidelity'" >&2; exit 2; }
if [[ "$fidelity" == resolved ]]; then
  rotor_plant="${rotor_plant:-$here/vehicles/sd03_propeller_rig_coarse.json}"
  fluid_flags+=(--spin-up "${spin_up:-1.0}" --inner-iterations "${inner_iterations:-1}"
               --max-rotor-angle "${max_rotor_angle:-0}" --pseudo-time "${pseudo_time:-rk}")
else
  [[ -z "$spin_up$inner_iterations$max_rotor_angle$pseudo_time" ]] \
    || { echo "flight.sh: --spin-up, --inner-iterations, --max-rotor-angle and --pseudo-time are options of --fidelity resolved" >&2; exit 2; }
  [[ -z "$ranks$hostfile" ]] || { echo "flight.sh: --ranks and --hostfile are options of --fidelity resolved" >&2; exit 2; }
  compare=0
fi
# The fluid checks them (its --check, below: mpirun, the hostfile, the mesh's cells).
[[ -n "$ranks" ]] && fluid_flags+=(--ranks "$ranks")
[[ -n "$hostfile" ]] && fluid_flags+=(--hostfile "$hostfile")
[[ "$rotor_plant" == bemt ]] && rotor_plant=""
[[ -z "$rotor_plant" || -f "$rotor_plant" ]] || { echo "flight.sh: --rotor-plant: file not found: $rotor_plant" >&2; exit 2; }
seconds_ok() {  # text max -> 0 if a finite number of seconds in (0, max]
  [[ "$1" =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]] && awk -v s="$1" -v m="$2" 'BEGIN { exit !(s > 0 && s <= m) }'
}
[[ -z "$end_time" ]] || seconds_ok "$end_time" 3600 \
  || { echo "flight.sh: --end-time must be a finite number of seconds above 0 and at most 3600 (the longest a scenario flies), got '$end_time'" >&2; exit 2; }
for flag in step_timeout match_timeout; do
  value="${!flag}"
  [[ -z "$value" ]] || seconds_ok "$value" 1000000 \
    || { echo "flight.sh: --${flag//_/-} must be a finite number of seconds above 0, got '$value'" >&2; exit 2; }
done
[[ "$checkpoint_every" =~ ^[0-9]+$ ]] || { echo "flight.sh: --checkpoint-every must be a number of steps, got '$checkpoint_every'" >&2; exit 2; }
[[ "$extra_observers" =~ ^[0-9]+$ ]] || { echo "flight.sh: --extra-observers must be a number of subscribers, got '$extra_observers'" >&2; exit 2; }
flight_observers=2  # the monitor and the recorder, which read every topic
observers=$((flight_observers + extra_observers))  # of the step topics: theirs and the user's own
[[ "$max_restarts" =~ ^[0-9]+$ ]] || { echo "flight.sh: --max-restarts must be a number, got '$max_restarts'" >&2; exit 2; }
[[ -n "$supervise" ]] || { [[ "$fidelity" == resolved ]] && supervise=1 || supervise=0; }
if [[ $external == 1 && ( $resume == 1 || $supervise == 1 ) ]]; then
  echo "flight.sh: --resume and --supervise need the built-in autopilot (an external one keeps no checkpoints)" >&2
  exit 2
fi
say() { [[ $quiet == 1 ]] || echo "flight.sh: $*" >&2; }  # a phase of the launch, on stderr
if [[ $setup == 1 ]]; then
  say "setting up: the missing Debian packages and the build (deploy/setup.sh)"
  "$here/deploy/setup.sh" --quiet
fi

# The bemt model's rotor plant, when no rig file is given: written here as a file (bemt_plant),
# so that the autopilot's gain design reads a file either way and links no fidelity.
if [[ -z "$rotor_plant" ]]; then
  plant_out="${out:-$here/flights/$(basename "$scenario" .json)-$fidelity}"
  mkdir -p "$plant_out"
  rotor_plant="$(cd "$plant_out" && pwd)/rotor_plant_bemt.json"
  "$build/services/fluid/bemt/bemt_plant" --vehicle "$here/vehicles/sd03.json" --scenario "$scenario" \
      --out "$rotor_plant" > /dev/null \
    || { echo "flight.sh: bemt_plant could not make the bemt rotor plant (see above); nothing was started" >&2; exit 2; }
fi

# What every service is given (the domain comes later).
config_flags=(--scenario "$scenario" --fidelity "$fidelity")
[[ -n "$end_time" ]] && config_flags+=(--end-time "$end_time")
[[ -n "$step_timeout" ]] && config_flags+=(--step-timeout "$step_timeout")
[[ -z "$match_timeout" && $external == 1 ]] && match_timeout=300
# The fluid reads its meshes and spins the rotors up before it joins.
[[ -z "$match_timeout" && "$fidelity" == resolved ]] && match_timeout=3600
[[ -n "$match_timeout" ]] && config_flags+=(--match-timeout "$match_timeout")
[[ -n "$autopilot_config" ]] && config_flags+=(--autopilot-config "$autopilot_config")
[[ -n "$rotor_plant" ]] && config_flags+=(--rotor-plant "$rotor_plant")

# Every file and flag is read before anyone starts (the services' --check), so a bad flight is
# refused at once, naming file and key, rather than by one role while the others wait for it.
check_role() {  # role binary [flags...]
  local role="$1" binary="$2"; shift 2
  "$build/$binary" --check "${config_flags[@]}" "$@" \
    || { echo "flight.sh: the $role service refuses this flight (see above); nothing was started" >&2; exit 2; }
}
check_role dynamics services/dynamics/service/dynamics
[[ $external == 1 ]] || check_role autopilot services/autopilot/service/autopilot
check_role fluid services/fluid/service/fluid "${fluid_flags[@]}"

name="$(basename "$scenario" .json)"
out="${out:-$here/flights/$name-$fidelity}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

# One domain per flight on this machine: an exclusive lock per domain id, inherited by the
# services (the lock is released when the last of them exits).
lock_dir="${XDG_RUNTIME_DIR:-/tmp}/flight-dds-domains"
mkdir -p "$lock_dir"
take_domain() {  # id -> 0 if taken for this flight
  exec {domain_lock}>"$lock_dir/$1.lock"
  flock -n "$domain_lock" && return 0
  exec {domain_lock}>&-
  return 1
}
if [[ "$domain" == auto ]]; then
  range="${FLIGHT_DDS_DOMAINS:-10-99}"
  [[ "$range" =~ ^([0-9]+)-([0-9]+)$ ]] \
    || { echo "flight.sh: FLIGHT_DDS_DOMAINS must be FIRST-LAST (e.g. 10-99), got '$range'" >&2; exit 2; }
  domain=""
  for ((d = BASH_REMATCH[1]; d <= BASH_REMATCH[2]; ++d)); do
    if take_domain "$d"; then domain=$d; break; fi
  done
  [[ -n "$domain" ]] || { echo "flight.sh: every DDS domain in $range is held by another flight" >&2; exit 2; }
else
  [[ "$domain" =~ ^[0-9]+$ ]] || { echo "flight.sh: --domain must be a number or auto, got '$domain'" >&2; exit 2; }
  take_domain "$domain" || { echo "flight.sh: DDS domain $domain is held by another flight on this machine" >&2; exit 2; }
fi
echo "$domain" 2>/dev/null > "$out/dds_domain" || { echo "flight.sh: cannot write $out/dds_domain (is the disk full?)" >&2; exit 1; }

common=("${config_flags[@]}" --domain "$domain")

# DDS Security: one identity per role (README "DDS Security"); an unsecured flight never
# inherits a security folder from the environment.
security_dir=""
if [[ $secure == 1 ]]; then
  # Secured handshakes between Fast DDS 2.9 and Cyclone 0.10 fail (README "DDS Security").
  for v in "${vendor[@]}"; do
    [[ "$v" == "$vendor_all" ]] || { echo "flight.sh: --secure needs one DDS vendor for every role (secured handshakes between Fast DDS and Cyclone fail: README \"DDS Security\")" >&2; exit 2; }
  done
  # Prepared identities only: the CA's key that would make them stays off the flight host.
  security_dir="${FLIGHT_DDS_SECURITY_DIR:-$out/security}"
  for f in identity_ca.pem permissions_ca.pem governance.p7s; do
    [[ -f "$security_dir/$f" ]] || { echo "flight.sh: --secure: no $security_dir/$f: prepare the identities first" \
      "(deploy/make_security.sh --ca CA_DIR $security_dir, with CA_DIR off this host; README \"DDS Security\")" >&2; exit 2; }
  done
  [[ ! -f "$security_dir/ca_key.pem" ]] || echo "flight.sh: warning: $security_dir/ca_key.pem: the CA's private key does not belong on a flight host" >&2
  security_dir="$(cd "$security_dir" && pwd)"
  # Domains 200-230 are the replays' (deploy/make_security.sh): the flight's identities may not join them.
  (( domain < 200 )) || { echo "flight.sh: --secure: DDS domain $domain is a replay domain (200-230); fly on 0-199" >&2; exit 2; }
fi
unset FLIGHT_DDS_SECURITY_DIR FLIGHT_DDS_SECURITY_IDENTITY

# Only now, with every check passed, the previous flight in OUT goes (a refused flight leaves it).
if [[ $resume == 0 ]]; then
  rm -f "$out"/history.csv "$out"/history.csv.partial "$out"/summary.json "$out"/flight.mcap "$out"/*.log \
        "$out"/*_stats.json
  rm -rf "$out/checkpoints"
fi

# The resolved fidelity's meshes, made once per vehicle and preset.
if [[ "$fidelity" == resolved ]]; then
  if [[ -z "$mesh_dir" ]]; then
    mesh_dir="$here/meshes/sd03-$mesh_preset"
    # Cached meshes of an older blade geometry are made again (the fluid refuses them).
    if stale_mesh_cache "$mesh_dir"; then
      say "the meshes in $mesh_dir are of an older blade geometry: making them again"
      rm -rf "$mesh_dir"
    fi
  fi
  if [[ ! -f "$mesh_dir/zones.json" ]]; then  # the zone manifest, written last by flight_mesh
    say "making the $mesh_preset meshes in $mesh_dir (flight_mesh, once)"
    # Its table goes to mesh.log; its progress per zone and its errors to the terminal (stderr),
    # or with --quiet no progress and its errors in mesh.log too (stderr to fd 1, the log).
    mesh_flags=(--vehicle "$here/vehicles/sd03.json" --preset "$mesh_preset" --output "$mesh_dir")
    mesh_errors=2 mesh_failed="flight_mesh failed (above; its table in $out/mesh.log)"
    [[ $quiet == 0 ]] || { mesh_flags+=(--no-progress); mesh_errors=1; mesh_failed="flight_mesh failed, see $out/mesh.log"; }
    "$build/services/fluid/mesh_tool/flight_mesh" "${mesh_flags[@]}" > "$out/mesh.log" 2>&"$mesh_errors" \
      || { echo "flight.sh: $mesh_failed" >&2; exit 2; }
  fi
  fluid_flags+=(--mesh-dir "$mesh_dir")
  # The ranks against the mesh's cells, now that it exists (nothing has started yet).
  [[ -z "$ranks" ]] || check_role fluid services/fluid/service/fluid "${fluid_flags[@]}"
  if (( snapshot_every > 0 )); then fluid_flags+=(--snapshot-dir "$out/snapshots" --snapshot-every "$snapshot_every"); fi
fi

run_as() {  # role command... : runs the command as the role's DDS Security identity (--secure)
  local role="$1"; shift
  if [[ -n "$security_dir" ]]; then
    FLIGHT_DDS_SECURITY_DIR="$security_dir" FLIGHT_DDS_SECURITY_IDENTITY="$role" exec "$@"
  fi
  exec "$@"
}

roles=(dynamics autopilot fluid monitor recorder)
checkpoint_flags=(--checkpoint-dir "$out/checkpoints" --checkpoint-every "$checkpoint_every")
attempt_flags=()  # --resume-step K when continuing from a checkpoint
# The newest step that every role has saved ("" if none).
newest_checkpoint() {
  local r
  for r in "${roles[@]}"; do
    ls "$out/checkpoints/$r" 2>/dev/null || true
  done | sed -n 's/^\([0-9][0-9]*\)\.json$/\1/p' | sort -n | uniq -c | awk -v n=${#roles[@]} '$1 == n { s = $2 } END { print s }' || true
}

# Each service's stderr goes to OUT/<role>.log, and its last lines to $tails/<role>, off --out:
# a full disk must not swallow the error that explains why the flight stopped.
tails="$(mktemp -d "${FLIGHT_LOG_TAIL_DIR:-/dev/shm}/flight-logs.XXXXXX" 2>/dev/null || mktemp -d)"
trap 'rm -rf "$tails"' EXIT
log_to() {  # role: stdin to OUT/<role>.log, its last 40 lines to $tails/<role> at the end
  trap '' INT TERM  # the log of a service that is still ending must not end with Ctrl-C
  set +e +o pipefail  # tee fails when the log's disk is full, and goes on: so must this
  tee "$out/$1.log" 2>/dev/null | tail -n 40 > "$tails/$1.partial"
  mv "$tails/$1.partial" "$tails/$1"
}
# fd 3 of a service is flight.sh's own stderr (the terminal): where the fluid shows its spin-up
# (--progress-fd 3), since its stderr is its log.
# A fluid on ranks runs in a session of its own (setsid): Ctrl-C must not reach its mpirun, which
# would kill the ranks rather than let the fluid fly the flight's last step (see on_stop_signal).
start() {  # role binary [args...]
  local role="$1" binary="$2"; shift 2
  local v="${vendor[$role]:-$vendor_all}" own_session=()
  [[ $role != fluid || "${ranks:-1}" == 1 ]] || own_session=(setsid)
  run_as "$role" "${own_session[@]}" "$build/$binary" --dds "$v" "${common[@]}" "${checkpoint_flags[@]}" "${attempt_flags[@]}" "$@" \
    3>&2 2> >(log_to "$role") &
  pid[$role]=$!
}
[[ $quiet == 1 ]] && progress=(--no-progress) || progress=()
# The spin-up runs before the fluid joins the flight, so no topic carries it: the fluid shows
# it on flight.sh's terminal itself (fd 3, above); the monitor's line follows once the flight flies.
# mpirun hands its ranks no descriptor but 0-2: on ranks, the spin-up's progress is in fluid.log only.
[[ $quiet == 1 || "$fidelity" != resolved || "${ranks:-1}" != 1 ]] || fluid_flags+=(--progress-fd 3)
# [s] for a service to end after a stop or a failure: the services' own limit (two steps and
# 5 s, service/service.hpp stop_grace) and 10 s more; then flight.sh kills it.
grace=$(awk -v s="${step_timeout:-10}" 'BEGIN { printf "%d", 2 * s + 15 }')

# --- External autopilot (docs/external_autopilot.md) ------------------------------------------
# With CMD: started here, as the autopilot role, with the flight's domain and the DDS
# configuration files of the other roles in its environment. Without: the domain is printed
# and the flight waits for a participant that publishes RotorCommand.
start_external_autopilot() {
  local cyclone="${FLIGHT_CYCLONE_CONFIG:-$here/deploy/dds/cyclonedds.xml}"
  local fastdds="${FLIGHT_FASTDDS_PROFILES:-$here/deploy/dds/fastdds_profiles.xml}"
  if [[ -z "$external_cmd" ]]; then
    echo "flight.sh: waiting for an external autopilot: a participant on DDS domain $domain" \
         "(FLIGHT_DDS_DOMAIN=$domain) that publishes RotorCommand (docs/external_autopilot.md)" >&2
    return
  fi
  echo "flight.sh: DDS domain $domain; starting the external autopilot: $external_cmd" >&2
  FLIGHT_DDS_DOMAIN="$domain" CYCLONEDDS_URI="file://$cyclone" FASTRTPS_DEFAULT_PROFILES_FILE="$fastdds" \
    FLIGHT_SCENARIO="$scenario" FLIGHT_OUT="$out" \
    run_as autopilot bash -c "exec $external_cmd" > "$out/autopilot.log" 2>&1 &
  pid[autopilot]=$!
}
# --- end of the external autopilot ------------------------------------------------------------

# One attempt at the flight: starts every service and waits for all of them; sets status
# (0: every service ended cleanly or was stopped by a signal), failed (the roles that did
# not), stopped (the roles that ended on a stop signal) and stop_status (130 or 143).
fly_once() {
  pid=()
  done_role=()
  start dynamics services/dynamics/service/dynamics --observers "$observers" --status-observers "$flight_observers" --stats "$out/dynamics_stats.json"
  if [[ $external == 0 ]]; then
    start autopilot services/autopilot/service/autopilot --observers "$observers" --status-observers "$flight_observers" --stats "$out/autopilot_stats.json"
    monitor_flags=()
  else
    start_external_autopilot
    monitor_flags=(--no-autopilot-status)
  fi
  start fluid services/fluid/service/fluid --observers "$observers" --status-observers "$flight_observers" --stats "$out/fluid_stats.json" "${fluid_flags[@]}"
  # The monitor's progress line goes to the terminal (stderr); its summary to stdout.
  run_as monitor "$build/services/recorder/flight_monitor" --dds "${vendor[monitor]:-$vendor_all}" "${common[@]}" \
      "${checkpoint_flags[@]}" "${attempt_flags[@]}" --out "$out" "${progress[@]}" "${monitor_flags[@]}" \
      > "$out/summary.txt" &
  pid[monitor]=$!
  # The recorder (observer 2) writes every topic to flight.mcap; its one-line summary to
  # recorder.txt. After a stop it waits as long as the others may take for the last step.
  run_as recorder "$build/services/recorder/recorder" --dds "$vendor_all" "${common[@]}" "${checkpoint_flags[@]}" \
      "${attempt_flags[@]}" --out "$out/flight.mcap" --grace "$((grace - 10))" > "$out/recorder.txt" \
      2> >(log_to recorder) &
  pid[recorder]=$!

  # Wait for every process. Once one has failed, the others are asked to end at the next step
  # (SIGTERM: the flight's files stay complete up to it), or, should a role they wait for be
  # gone, stop by themselves within their step timeout; whatever still runs after the grace is
  # killed, so a flight never hangs. Supervised, the others are killed at once: the flight
  # goes on from a checkpoint anyway.
  status=0
  failed=()
  stopped=()
  stop_status=""
  local ended_at="" role rc
  while ((${#done_role[@]} < ${#pid[@]})); do
    for role in "${!pid[@]}"; do
      [[ -n "${done_role[$role]:-}" ]] && continue
      kill -0 "${pid[$role]}" 2>/dev/null && continue
      done_role[$role]=1
      rc=0
      wait "${pid[$role]}" || rc=$?
      case $rc in
        0) ;;
        130|143) stopped+=("$role"); stop_status="${stop_status:-$rc}" ;;
        *)
          status=1; failed+=("$role")
          if [[ -z "$ended_at" && -z "$stop_signal" ]] && (( ! supervise )); then
            local r
            for r in "${!pid[@]}"; do [[ -n "${done_role[$r]:-}" ]] || kill -TERM "${pid[$r]}" 2>/dev/null || true; done
          fi ;;
      esac
      [[ $rc == 0 ]] || ended_at="${ended_at:-$SECONDS}"
    done
    [[ -n "$stop_signal" ]] && ended_at="${ended_at:-$SECONDS}"
    if [[ -n "$ended_at" ]] && { (( SECONDS - ended_at >= grace )) || (( supervise && status )); }; then
      for role in "${!pid[@]}"; do
        [[ -n "${done_role[$role]:-}" ]] && continue
        (( supervise && status )) || echo "flight.sh: $role did not end within ${grace} s: killing it" >&2
        kill -9 "${pid[$role]}" 2>/dev/null || true
        wait "${pid[$role]}" 2>/dev/null || true
        done_role[$role]=1; failed+=("$role"); status=1
      done
    fi
    sleep 0.2 || true  # Ctrl-C ends the sleep too
  done
  # The last lines of every log (written when its service has gone).
  for role in "${!pid[@]}"; do
    for _ in $(seq 50); do [[ -f "$tails/$role" || $role == monitor ]] && break; sleep 0.1 || true; done
  done
}

if [[ $resume == 1 ]]; then
  k="$(newest_checkpoint)"
  [[ -n "$k" ]] || { echo "flight.sh: --resume: no step that every role saved in $out/checkpoints" >&2; exit 2; }
  echo "flight.sh: resuming the flight in $out from step $k" >&2
  attempt_flags=(--resume-step "$k")
fi
if [[ "$fidelity" == resolved && $resume == 0 ]]; then
  say "starting the services on DDS domain $domain; the fluid reads the meshes of $mesh_dir, then holds the" \
      "vehicle while the rotors spin up (${spin_up:-1.0} s of flight time), then the flight begins"
else
  say "starting the services on DDS domain $domain ($fidelity fluid)"
fi
restarts=0
for ((;;)); do
  fly_once
  ((status == 0)) && break
  [[ -z "$stop_signal" ]] || break  # the user asked for the stop: never restart
  if (( supervise && restarts < max_restarts )); then
    restarts=$((restarts + 1))
    for role in "${roles[@]}"; do
      [[ -f "$out/$role.log" ]] && mv "$out/$role.log" "$out/$role.attempt$restarts.log"
    done
    k="$(newest_checkpoint)"
    if [[ -n "$k" ]]; then attempt_flags=(--resume-step "$k"); else attempt_flags=(); fi
    [[ ! -t 2 || $quiet == 1 ]] || echo >&2  # below the killed monitor's progress line
    echo "flight.sh: ${failed[0]} failed (logs $out/*.attempt$restarts.log): restart $restarts of" \
         "$max_restarts from step ${k:-0}" >&2
    continue
  fi
  break
done
if ((status)); then
  # The services' last words, which say why (a clean flight's are in its logs and stay there).
  for role in dynamics autopilot fluid recorder; do
    [[ -s "$tails/$role" ]] && sed "s/^/[$role] /" "$tails/$role" >&2
  done
  echo "flight.sh: the flight failed (exit status non-zero from: ${failed[*]}); the last lines of each log are above," \
       "the logs in $out" >&2
  exit 1
fi
# A stop that was asked for: flight.sh's signal, or one sent to a service.
if [[ -n "$stop_signal" || ${#stopped[@]} -gt 0 ]]; then
  if [[ -n "$stop_signal" ]]; then
    code=$((128 + $(kill -l "$stop_signal"))); who="stopped by SIG$stop_signal"
  else
    code=$stop_status; who="SIG$(kill -l $((stop_status - 128))) stopped ${stopped[*]}"
  fi
  [[ $quiet == 1 ]] || cat "$out/summary.txt" 2>/dev/null || true
  steps="$(sed -n 's/^ *"steps": *\([0-9]*\).*/\1/p' "$out/summary.json" 2>/dev/null || true)"
  t="$(sed -n 's/^ *"flight_time_s": *\([-0-9.eE+]*\).*/\1/p' "$out/summary.json" 2>/dev/null || true)"
  if [[ -n "$steps" ]]; then
    echo "flight.sh: $who: the flight ended cleanly at step $steps (t = $t s); history.csv, summary.json and" \
         "flight.mcap in $out hold it up to there (flight_report makes its report)" >&2
  else
    echo "flight.sh: $who before the flight began: nothing was flown" >&2
  fi
  exit "$code"
fi
[[ $quiet == 0 ]] || echo "flight.sh: wrote $out/history.csv, $out/summary.json and $out/flight.mcap"
# The flight report (the paper's figures and numbers) from the recording, into report/.
if [[ -f "$out/flight.mcap" ]]; then
  rm -rf "$out/report"
  say "making the flight report from the recording (flight_report) into $out/report"
  # Its one line of numbers (stdout) is in report/summary.md too; --quiet leaves it out.
  report_out=1
  [[ $quiet == 0 ]] || exec {report_out}>/dev/null
  "$build/services/recorder/flight_report" "$out/flight.mcap" --out "$out/report" --scenario "$scenario" >&"$report_out" \
    || { echo "flight.sh: the flight report failed (see above); the flight itself is in $out" >&2; exit 1; }
fi
# The same scenario with the bemt fidelity, and the two side by side (README "Resolved CFD").
summaries=("$out/summary.json")
if (( compare )); then
  say "flying the same scenario with the bemt fluid for the comparison, into $out/bemt (seconds)"
  bemt_flags=(--no-setup --quiet --fidelity bemt --scenario "$scenario" --out "$out/bemt" --dds "$vendor_all"
              --checkpoint-every 0)
  [[ -n "$end_time" ]] && bemt_flags+=(--end-time "$end_time")
  if "$0" "${bemt_flags[@]}" > "$out/bemt.log" 2>&1; then
    "$here/deploy/compare_flights.py" "$out/summary.json" "$out/bemt/summary.json" > "$out/comparison.txt"
    summaries+=("$out/bemt/summary.json")
  else
    echo "flight.sh: the bemt flight for the comparison failed, see $out/bemt.log" >&2
  fi
fi
# The end (stdout): the summary table, the wall time from launch, and where everything is.
if [[ $quiet == 0 ]]; then
  echo
  "$here/deploy/compare_flights.py" "${summaries[@]}" || true
  phases="set-up, flight, report"
  [[ "$fidelity" == bemt ]] || phases="set-up, meshes, spin-up, flight, report"
  (( ${#summaries[@]} == 1 )) || phases+=", the bemt flight"
  echo "wall time from launch: $((SECONDS / 60)) min $((SECONDS % 60)) s ($phases)"
  echo
  [[ -f "$out/report/summary.md" ]] && echo "report      $out/report/summary.md"
  for figure in "$out"/report/*.png; do [[ -f "$figure" ]] && echo "figure      $figure"; done
  echo "recording   $out/flight.mcap"
  echo "history     $out/history.csv"
  echo "summary     $out/summary.json"
  (( ${#summaries[@]} == 1 )) || echo "comparison  $out/comparison.txt"
  echo "logs        $out/*.log"
fi
