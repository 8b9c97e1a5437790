#!/usr/bin/env bash
# The propeller's figure of merit against blade resolution (issue 10, study "mesh" of item 6):
# the isolated SD-03 propeller (vehicles/isolated_rotor.json, coarse preset with its blade
# element size overridden) held at 209.7 rad/s through fluid_rig until settled (the rig's own
# criterion: every limit known to 1 %), one run per blade size. Prints a table: blade size,
# cells, surface elements per chord at root and tip (chord / blade size), the settled thrust and
# torque with their uncertainty, FM = T^1.5 / (sqrt(2 rho A) Q Omega), each against the finest
# size, revolutions, why it stopped, the inner iterations' median residual drop per fluid step
# (since the last resume) and wall time; writes the rig's JSON per run.
# --edges "0 0.006" also refines each size's blades at their leading and trailing edges
# (flight_mesh --blade-edge-size E: E at the edges, growing to the blade size away from them; 0:
# none, the presets' default), one run per size and edge size; the table gives the edge size.
# A study for the README, not a CI test: a settled run takes 30-70 minutes at one thread.
#   blade_resolution_study.sh [--sizes "0.0105 0.0075"] [--edges "0 0.006"] [--limiter barth_jespersen|default|NAME]
#                             [--out DIR] [--rig "more fluid_rig options"] [--parallel N]
#                             [--nice N] [--build DIR] [--table-only]
# Default rig options: --max-revolutions 14 --max-time 1.5 (the rig's defaults otherwise: LU-SGS
# CFL 100, 20 inner iterations, 3 degrees per fluid step, impulsive start).
# Runs are named <limiter>_<size> (no edge refinement) or <limiter>_<size>_edge<E>, meshes
# mesh_<size> or mesh_<size>_edge<E>.
# Checkpoints: each run is fluid_rig --checkpoint OUT/<run>.checkpoint, which saves
# the flow and the revolution means after every revolution; run the study again and an
# interrupted run goes on from its last revolution (as the uninterrupted run would), and a
# finished one (OUT/<run>.json exists) is not run again. Each run's final flow is
# kept (--save-flow OUT/<run>.flow) for studies from the developed wake.
# --parallel runs that many sizes side by side (each at OMP_NUM_THREADS, 1 unless set).
# Wall: the sum over a run's attempts of the rig's wall time to its last revolution (the work
# that counted; the set-up of each attempt and an interrupted attempt's unfinished revolution
# are not in it).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:-$here/build}"
sizes="0.0105 0.0075" edges=0 limiter=barth_jespersen out="$here/build/blade_resolution_study"
rig_options="--max-revolutions 14 --max-time 1.5" parallel=1 niceness=5 execute=1
while (($#)); do
  case "$1" in
    --sizes) sizes="$2"; shift 2 ;;
    --edges) edges="$2"; shift 2 ;;
    --limiter) limiter="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --rig) rig_options="$2"; shift 2 ;;
    --parallel) parallel="$2"; shift 2 ;;
    --nice) niceness="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --table-only) execute=0; shift ;;
    *) echo "blade_resolution_study.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
vehicle="$here/vehicles/isolated_rotor.json"
speed=209.7
mkdir -p "$out"

# The name of a case: its size, and its edge size unless that is 0.
case_name() { if [[ "$2" == 0 ]]; then echo "$1"; else echo "$1_edge$2"; fi; }

# One size and edge size: its mesh (once), then the rig until settled, from its checkpoint if
# there is one.
run_size() {
  local size="$1" edge="$2" name
  name="$(case_name "$1" "$2")"
  local mesh="$out/mesh_$name" run="$out/${limiter}_$name"
  if [[ ! -f "$mesh/zones.json" ]]; then
    nice -n "$niceness" "$build/services/fluid/mesh_tool/flight_mesh" --vehicle "$vehicle" --no-mass-properties \
      --preset coarse --blade-size "$size" --blade-edge-size "$edge" --jobs 1 --output "$mesh" > "$mesh.log" 2>&1 \
      || { echo "flight_mesh --blade-size $size --blade-edge-size $edge failed: $(tail -5 "$mesh.log")" >&2; return 1; }
  fi
  local limiter_flag=()
  [[ "$limiter" == default ]] || limiter_flag=(--limiter "$limiter")
  echo "== $(date -u '+%F %T') UTC: fluid_rig --mesh-dir $mesh --speed $speed ${limiter_flag[*]} $rig_options" \
       "--checkpoint $run.checkpoint (OMP_NUM_THREADS=$OMP_NUM_THREADS)" >> "$run.err"
  # shellcheck disable=SC2086  # $rig_options: several options on purpose
  nice -n "$niceness" "$build/services/fluid/rig/fluid_rig" --vehicle "$vehicle" --mesh-dir "$mesh" --speed "$speed" \
    "${limiter_flag[@]}" $rig_options --checkpoint "$run.checkpoint" --save-flow "$run.flow" \
    --out "$run.json.partial" >> "$run.out" 2>> "$run.err" \
    || { echo "fluid_rig on $mesh failed: $(tail -5 "$run.err")" >&2; return 1; }
  mv "$run.json.partial" "$run.json"
}

if ((execute)); then
  pids=()
  for size in $sizes; do
    for edge in $edges; do
      [[ -f "$out/${limiter}_$(case_name "$size" "$edge").json" ]] && continue  # finished before (remove it to run again)
      run_size "$size" "$edge" &
      pids+=($!)
      while (($(jobs -rp | wc -l) >= parallel)); do wait -n || true; done
    done
  done
  status=0
  for pid in "${pids[@]}"; do wait "$pid" || status=1; done
  ((status == 0)) || echo "blade_resolution_study.sh: a run failed (its .err in $out); the table has the others" >&2
fi

cases=()
for size in $sizes; do for edge in $edges; do cases+=("$size:$edge"); done; done
/usr/bin/python3 - "$out" "$vehicle" "$here/scenarios/hover.json" "$limiter" "${cases[@]}" <<'PY'
import json, math, os, re, sys
out, vehicle, scenario, limiter = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3])), sys.argv[4]
cases = [c.split(":") for c in sys.argv[5:]]
prop = next(iter(vehicle["propellers"].values()))
rho, area = scenario["air_density_kg_m3"], math.pi * prop["radius_m"] ** 2
rows = []
for size, edge in cases:
    name = size if edge == "0" else f"{size}_edge{edge}"
    path = os.path.join(out, f"{limiter}_{name}.json")
    if not os.path.exists(path):
        log = path[:-5] + ".err"
        lines = [l for l in open(log)] if os.path.exists(log) else []
        last = next((l.strip() for l in reversed(lines) if " revolution " in l), "no revolution yet")
        error = next((l.strip() for l in reversed(lines) if "error:" in l), None)
        print(f"({name}: " + (f"failed: {error}; its last revolution" if error else "no result yet") + f"; {log}: {last})")
        continue
    r = json.load(open(path))
    run, cells = r["runs"][0], "?"
    report = os.path.join(r["mesh_dir"], "mesh_report.txt")
    if os.path.exists(report):
        cells = sum(int(line.split()[1]) for line in open(report) if line.startswith(("fuselage_zone", "rotor_")))
    m = run["rotors"][0]
    t, q, omega = m["thrust_N"], m["shaft_torque_Nm"], run["speed_rad_s"]
    fm = t ** 1.5 / (math.sqrt(2 * rho * area) * q * omega)
    wall = 0.0
    log = path[:-5] + ".err"
    if os.path.exists(log):  # the last revolution's wall of each attempt
        for attempt in re.split(r"^== .*$", open(log).read(), flags=re.M):
            walls = re.findall(r"([0-9.]+) s wall", attempt)
            wall += float(walls[-1]) if walls else 0.0
    rows.append(dict(size=size, edge=edge, cells=cells, t=t, dt=m["thrust"]["uncertainty"], q=q,
                     dq=m["torque"]["uncertainty"], fm=fm, revs=run["revolutions"], stop=run["stop"], wall=wall,
                     drop=run["inner_iterations"]["median_residual_drop"]))
if rows:
    # The reference: the case with the most cells (the finest blades when the edges are not refined).
    ref = max(rows, key=lambda r: (r["cells"] if r["cells"] != "?" else 0, -float(r["size"])))
    print(f"limiter {limiter}; settled limits (blades and hub) +- their uncertainty;"
          f" against blades {ref['size']} m, edges {ref['edge']} m")
    print("| blade size [m] | edge size [m] | cells | per chord root / tip | at the edges | thrust [N] | torque [N m] | FM |"
          " thrust, torque vs most cells | revolutions | stop | residual drop per fluid step (median) | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    fmt = lambda u: "%.2f" % u if u is not None else "?"
    per_chord = lambda h: f"{prop['root_chord_m'] / float(h):.1f} / {prop['tip_chord_m'] / float(h):.1f}"
    for r in sorted(rows, key=lambda r: (-float(r["size"]), float(r["edge"]) == 0, -float(r["edge"]))):
        print(f"| {r['size']} | {r['edge'] if r['edge'] != '0' else '-'} | {r['cells']} | {per_chord(r['size'])} |"
              f" {per_chord(r['edge']) if r['edge'] != '0' else '-'} |"
              f" {r['t']:.1f} +- {fmt(r['dt'])} | {r['q']:.2f} +- {fmt(r['dq'])} | {r['fm']:.3f} |"
              f" {100 * (r['t'] / ref['t'] - 1):+.1f} %, {100 * (r['q'] / ref['q'] - 1):+.1f} % | {r['revs']} |"
              f" {r['stop']} | {r['drop']:.2f} | {r['wall']:.0f} |")
PY
