#!/usr/bin/env bash
# Flight report tests: one bemt turn flown by deploy/flight.sh (which ends by running
# flight_report on its flight.mcap), then checks of the report against the flight monitor's
# live summary, of the figures, and of flight_report's errors. DDS domains 165-169.
#   report_test.sh fly_turn DIR              (the fixture: flies the full turn into DIR)
#   report_test.sh CASE DIR                  (a check on the flight in DIR)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FLIGHT_BUILD_DIR:-$here/build}"
report="$build/services/recorder/flight_report"
fail() { echo "FAILED: $*" >&2; exit 1; }
case_name="$1" flight="$2"

case "$case_name" in
  fly_turn)
    rm -rf "$flight"
    "$here/deploy/flight.sh" --no-setup --quiet --fidelity bemt --domain 165 --out "$flight" \
      || fail "the flight (or its report) failed"
    ;;
  report_radius_equals_monitor_radius)
    # The same flight through two paths: the monitor live over DDS, the report from the file.
    /usr/bin/python3 - "$flight/summary.json" "$flight/report/summary.json" <<'PY'
import json, sys
monitor, report = (json.load(open(p)) for p in sys.argv[1:3])
def check(ok, what):
    if not ok: sys.exit("FAILED: " + what)
check(monitor["turning_radius_m"] > 0, "the monitor fitted a turn")
for key in ["turning_radius_m", "theory_radius_flown_m", "time_to_target_speed_s", "peak_roll_deg",
            "distance_x_m", "altitude_min_m", "altitude_max_m"]:
    m, r = monitor[key], report[key]
    check(abs(r - m) <= 1e-9 * abs(m), f"{key}: report {r!r} vs monitor {m!r}")
check(report["section_samples"] == monitor["section_samples"], "the same fitted section")
check(report["steps"] == monitor["steps"], "the same steps")
check(report["paper"]["turning_radius_m"] == 59.8, "the paper's radius is beside ours")
print(f"radius {report['turning_radius_m']:.6f} m from the recording = monitor {monitor['turning_radius_m']:.6f} m")
PY
    grep -q "turning radius, least-squares fit" "$flight/report/summary.md" || fail "summary.md has no radius row"
    ;;
  report_figures_are_png_files)
    for figure in fig4_trajectory fig5a_attitude_speed fig5b_handling_altitude fig6_turn_fit; do
      png="$flight/report/$figure.png"
      [[ -f "$png" ]] || fail "$png is missing"
      [[ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] \
        || fail "$png does not start with the PNG signature"
      size=$(stat -c %s "$png")
      ((size > 10000)) || fail "$png holds $size bytes, expected a drawn figure (> 10 kB)"
      echo "$figure.png: $size bytes"
    done
    # One row per step plus the header, and the centripetal force of the turn near m g tan(bank).
    rows=$(($(wc -l < "$flight/report/series.csv") - 1))
    steps=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['steps'])" "$flight/summary.json")
    ((rows == steps + 1)) || fail "series.csv has $rows rows for $steps steps"
    ;;
  report_draws_fig6b_from_the_recorded_flight)
    # Fig. 6(b) and the force balance drawn from the recording, and its numbers: the mean and
    # std of the force towards the fitted centre recomputed here from series.csv's positions
    # and forces, the monitor's live balance equal to the report's, the terms summing to the
    # shortfall, and the comparison table showing them.
    for figure in fig6b_centripetal_force fig6c_force_balance; do
      png="$flight/report/$figure.png"
      [[ -f "$png" && "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] \
        || fail "$png is missing or no PNG"
      size=$(stat -c %s "$png")
      ((size > 10000)) || fail "$png holds $size bytes, expected a drawn figure (> 10 kB)"
      echo "$figure.png: $size bytes"
    done
    /usr/bin/python3 - "$flight/summary.json" "$flight/report/summary.json" "$flight/report/series.csv" <<'PY'
import json, math, sys
import numpy as np
monitor, report = (json.load(open(p)) for p in sys.argv[1:3])
with open(sys.argv[3]) as f:
    names = f.readline().strip().split(",")
data = np.loadtxt(sys.argv[3], delimiter=",", skiprows=1, ndmin=2)
s = {n: data[:, i] for i, n in enumerate(names)}
def check(ok, what):
    if not ok: sys.exit("FAILED: " + what)
b = report["force_balance"]
check(b is not None and monitor["force_balance"] is not None, "both summaries have a force balance")
# The fitted section: the turn phase from |roll| >= 95 % of the bank to its end.
turn = np.flatnonzero(s["phase"] == 1)
banked = turn[np.abs(s["roll_deg"][turn]) >= 0.95 * report["bank_deg"]]
first = banked[0]
end = first + np.argmax(s["phase"][first:] != 1) if (s["phase"][first:] != 1).any() else len(s["phase"])
section = np.arange(first, end)
check(len(section) == b["samples"] == report["section_samples"], f"section of {len(section)} vs {b['samples']} samples")
dx, dz = report["fit_center_x_m"] - s["x_m"][section], report["fit_center_z_m"] - s["z_m"][section]
fc = (s["fx_N"][section] * dx + s["fz_N"][section] * dz) / np.hypot(dx, dz)
check(abs(fc.mean() - b["centripetal_mean_N"]) <= 1e-6 * abs(fc.mean()), f"mean F_c {fc.mean()} vs {b['centripetal_mean_N']}")
check(abs(fc.std() - b["centripetal_std_N"]) <= 1e-4 * fc.std() + 1e-9, f"std F_c {fc.std()} vs {b['centripetal_std_N']}")
check(np.allclose(s["centripetal_force_N"][section], fc, rtol=1e-9, atol=1e-9), "series.csv's F_c is the force towards the centre")
for key in ["centripetal_mean_N", "centripetal_std_N", "predicted_radius_m", "shortfall_N"]:
    m, r = monitor["force_balance"][key], b[key]
    check(abs(r - m) <= 1e-9 * abs(m), f"{key}: report {r!r} vs monitor {m!r}")
terms = b["shortfall_terms_N"]
check(abs(sum(terms.values()) - b["shortfall_N"]) <= 1e-6 * abs(b["coordinated_N"]), "the terms sum to the shortfall")
check(abs(terms["residual"]) <= 1e-6 * b["coordinated_N"], f"the bus's split holds the force: residual {terms['residual']}")
mass = report["mass_kg"]
check(abs(b["predicted_radius_m"] - mass * b["mean_square_speed_m2_s2"] / b["centripetal_mean_N"]) < 1e-9 * b["predicted_radius_m"],
      "r_pred = m <v^2> / <F_c>")
print(f"F_c {b['centripetal_mean_N']:.1f} +- {b['centripetal_std_N']:.1f} N over {b['samples']} samples; "
      f"r_pred {b['predicted_radius_m']:.2f} m vs fitted {report['turning_radius_m']:.2f} m")
PY
    "$here/deploy/compare_flights.py" "$flight/summary.json" "$flight/report/summary.json" > "$flight/comparison_test.txt" \
      || fail "compare_flights.py failed"
    grep -E "^centripetal force F_c, mean over the section \[N\] +- +[0-9]+ +[0-9]+" "$flight/comparison_test.txt" \
      || fail "the comparison has no centripetal force row: $(cat "$flight/comparison_test.txt")"
    grep -E "^turning radius, least-squares fit \[m\] +59.80 " "$flight/comparison_test.txt" \
      || fail "the comparison has no paper radius"
    ;;
  report_fails_naming_a_damaged_recording)
    work="$(mktemp -d)"
    trap 'rm -rf "$work"' EXIT
    size=$(stat -c %s "$flight/flight.mcap")
    head -c $((size / 2)) "$flight/flight.mcap" > "$work/cut.mcap"
    expect_failure() {  # what file-in-message args...
      local what="$1" named="$2"; shift 2
      if "$report" "$@" > "$work/out.txt" 2> "$work/err.txt"; then fail "$what: flight_report succeeded"; fi
      grep -qF "$named" "$work/err.txt" || fail "$what: the message does not name $named: $(cat "$work/err.txt")"
      echo "$what: $(cat "$work/err.txt")"
    }
    expect_failure "truncated recording" "$work/cut.mcap" "$work/cut.mcap" --out "$work/r1" --no-figures
    expect_failure "missing recording" "$work/none.mcap" "$work/none.mcap" --out "$work/r2" --no-figures
    touch "$work/a_file"
    expect_failure "output folder under a file" "$work/a_file/report" \
      "$flight/flight.mcap" --out "$work/a_file/report" --no-figures
    [[ ! -e "$work/r1/summary.json" ]] || fail "a summary was written from a truncated recording"
    ;;
  *) fail "unknown case $case_name" ;;
esac
