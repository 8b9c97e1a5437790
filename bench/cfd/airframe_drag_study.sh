#!/usr/bin/env bash
# The airframe's drag per component (issue 10 item 6, the airframe; README "Resolved CFD"): the
# held sd03 vehicle (vehicles/sd03.json, coarse preset) in a 16.7 m/s and a 7.7 m/s free stream
# from ahead (body x forward: --free-stream -U 0 0), the rotors stopped, the steady flow through
# bench/cfd/airframe_drag (LU-SGS, CFL 100, local pseudo-time steps) until the drag over the last
# 6 chunks of 50 iterations spans at most 1 % of its mean (or --max-chunks, 100): per speed first order
# (from rest at the first speed, from the previous speed's flow rescaled at the next), then
# second order from that first-order flow; optionally (--trim) the rotors at the hover speed of
# the rig plant (vehicles/sd03_propeller_rig_coarse.json, 214.5 rad/s) at 7.7 m/s for
# --revolutions from an impulsive start.
# Prints a table: component, drag [N] and drag area D/q [m^2] per run, beside the bemt model's
# quasi-steady 0.55 m^2 (vehicles/sd03.json fuselage_drag: 1.10 m^2 x C_D 0.5).
# A study for the README, not a CI test: a run takes 1-10 minutes at one thread.
#   airframe_drag_study.sh [--mesh DIR] [--out DIR] [--speeds "16.7 7.7"] [--trim]
#                          [--revolutions N] [--max-chunks N] [--nice N] [--build DIR] [--table-only]
#                          [--drag "more airframe_drag options"]
# The mesh: DIR if it holds zones.json (it must be flight_mesh --vehicle vehicles/sd03.json
# --preset coarse), else made there. Checkpoints: each stopped run is airframe_drag
# --checkpoint OUT/<order>_order_<U>.checkpoint; run the study again and an interrupted run goes
# on from its last checkpoint, and a finished one (its JSON exists) is not run again.
# One run at a time, at OMP_NUM_THREADS (1 unless set).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:-$here/build}"
mesh="" out="$here/build/airframe_drag_study" speeds="16.7 7.7" trim=0 revolutions=3 niceness=5 execute=1
max_chunks=100
drag_options=""
while (($#)); do
  case "$1" in
    --mesh) mesh="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --speeds) speeds="$2"; shift 2 ;;
    --trim) trim=1; shift ;;
    --revolutions) revolutions="$2"; shift 2 ;;
    --max-chunks) max_chunks="$2"; shift 2 ;;
    --nice) niceness="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --drag) drag_options="$2"; shift 2 ;;
    --table-only) execute=0; shift ;;
    *) echo "airframe_drag_study.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
vehicle="$here/vehicles/sd03.json"
hover=214.5  # rad/s, the hover speed of vehicles/sd03_propeller_rig_coarse.json
mesh="${mesh:-$out/mesh}"
mkdir -p "$out"

if ((execute)); then
  if [[ ! -f "$mesh/zones.json" ]]; then
    echo "== $(date -u '+%F %T') UTC: flight_mesh --vehicle $vehicle --preset coarse --output $mesh" >&2
    nice -n "$niceness" "$build/services/fluid/mesh_tool/flight_mesh" --vehicle "$vehicle" --preset coarse --jobs 1 \
      --output "$mesh" > "$out/mesh.log" 2>&1 || { echo "flight_mesh failed: $(tail -5 "$out/mesh.log")" >&2; exit 1; }
  fi
  # Per speed, first order to convergence (from rest at the first speed, else from the previous
  # speed's first-order flow rescaled), then second order from that speed's first-order flow.
  # From rest the second-order iteration does not settle (README): the impulsive start's
  # pressure slosh is damped only by the first-order scheme.
  previous=""
  for u in $speeds; do
    for order in first second; do
      run="$out/${order}_order_$u"
      if [[ ! -f "$run.json" ]]; then
        start=()
        if [[ $order == first && -n "$previous" ]]; then
          start=(--start-flow "$out/first_order_$previous.flow" --start-flow-speed "$previous")
        elif [[ $order == second ]]; then
          start=(--start-flow "$out/first_order_$u.flow")
        fi
        flags=()
        [[ $order == first ]] && flags=(--first-order)
        echo "== $(date -u '+%F %T') UTC: airframe_drag --free-stream -$u 0 0 --speed 0 ${flags[*]} ${start[*]}" \
             "$drag_options (OMP_NUM_THREADS=$OMP_NUM_THREADS)" | tee -a "$run.err" >&2
        # shellcheck disable=SC2086  # $drag_options: several options on purpose
        nice -n "$niceness" "$build/bench/cfd/airframe_drag" --vehicle "$vehicle" --mesh-dir "$mesh" \
          --free-stream "-$u" 0 0 --speed 0 --chunk 50 --max-chunks "$max_chunks" --window 6 --tolerance 0.01 \
          "${flags[@]}" "${start[@]}" --checkpoint "$run.checkpoint" --save-flow "$run.flow" $drag_options \
          --out "$run.json.partial" > "$run.out" 2>> "$run.err" \
          || { echo "airframe_drag at $u m/s ($order order) failed: $(tail -3 "$run.err")" >&2; exit 1; }
        mv "$run.json.partial" "$run.json"
      fi
    done
    previous="$u"
  done
  if ((trim)); then
    run="$out/trim_7.7"
    if [[ ! -f "$run.json" ]]; then
      echo "== $(date -u '+%F %T') UTC: airframe_drag --free-stream -7.7 0 0 --speed $hover --revolutions $revolutions" \
           "$drag_options (OMP_NUM_THREADS=$OMP_NUM_THREADS)" | tee -a "$run.err" >&2
      # shellcheck disable=SC2086
      nice -n "$niceness" "$build/bench/cfd/airframe_drag" --vehicle "$vehicle" --mesh-dir "$mesh" \
        --free-stream -7.7 0 0 --speed "$hover" --dt 0.001 --revolutions "$revolutions" $drag_options \
        --out "$run.json.partial" > "$run.out" 2>> "$run.err" \
        || { echo "airframe_drag with the rotors at $hover rad/s failed: $(tail -3 "$run.err")" >&2; exit 1; }
      mv "$run.json.partial" "$run.json"
    fi
  fi
fi

# The table from the runs' JSON.
python3 - "$out" $speeds <<'EOF'
import json, os, sys
out, speeds = sys.argv[1], sys.argv[2:]
runs = {}
for order in ("second", "first"):
    for u in sorted(speeds, key=float):
        path = os.path.join(out, f"{order}_order_{u}.json")
        if os.path.exists(path):
            runs[f"{u} m/s, {order} order"] = json.load(open(path))
trim = os.path.join(out, "trim_7.7.json")
if os.path.exists(trim):
    runs["rotors 214.5 rad/s, 7.7 m/s"] = json.load(open(trim))
if not runs:
    sys.exit("airframe_drag_study.sh: no finished run in " + out)
names = []
for r in runs.values():
    for c in r["components"]:
        if c["name"] not in names:
            names.append(c["name"])
head = "| component | " + " | ".join(f"{k}: drag [N] | D/q [m^2]" for k in runs) + " |"
print(head)
print("|" + " --- |" * (1 + 2 * len(runs)))
for n in names:
    cells = []
    for r in runs.values():
        c = next((c for c in r["components"] if c["name"] == n), None)
        cells += ["-", "-"] if c is None else [f"{c['drag_N']:.2f}", f"{c['drag_area_m2']:.4f}"]
    print(f"| {n} | " + " | ".join(cells) + " |")
for label, key in (("airframe", "airframe_drag_N"), ("rotors", "rotor_drag_N"), ("total", "total_drag_N")):
    cells = []
    for r in runs.values():
        cells += [f"{r[key]:.2f}", f"{r[key] / r['dynamic_pressure_Pa']:.4f}"]
    print(f"| **{label}** | " + " | ".join(cells) + " |")
print()
print("bemt model (vehicles/sd03.json fuselage_drag along x): 1.10 m^2 x C_D 0.5 = 0.55 m^2")
for k, r in runs.items():
    it = r["inner_iterations"]
    if r["speed_rad_s"] == 0:
        last = r["drag_N_history"][-r["window_steps"]:]
        conv = f"{r['steady_iterations']} steady iterations, residual drop {r['steady_residual_drop']:.2e} from the " \
               f"run's first, total drag over the last {len(last)} chunks {min(last):.2f} .. {max(last):.2f} N " \
               f"(the table: their mean), stop: {r['stop']}"
    else:
        conv = f"{r['steps_or_chunks']} steps, {it['mean_per_step']:.1f} inner iterations per step, median residual " \
               f"drop {it['median_residual_drop']:.2e}, {it['steps_at_cap']} at the cap"
    loss = r["entropy_loss"]
    wake = ", ".join(f"{p['downstream_of_tail_m']} m: {p['loss_area_m2']:.3f}" for p in loss["wake_planes"])
    print(f"{k}: q {r['dynamic_pressure_Pa']:.2f} Pa; {conv}; lift {r['total_force_N'][1]:.1f} N; entropy loss: worst "
          f"{loss['worst_loss_over_q']:.2f} q at {[round(x, 2) for x in loss['worst_at_m']]} m, wake-slab integral of "
          f"Delta p0_s / q [m^2] behind the tail at {wake}")
EOF
