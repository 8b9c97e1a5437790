#!/usr/bin/env python3
"""The summary table of one or more flights' summary.json, side by side (flight.sh prints it at
its end: the flight alone, or a resolved flight beside the same scenario flown with bemt).

    deploy/compare_flights.py SUMMARY.json [MORE/summary.json ...]
"""
import json
import sys

ROWS = [  # key, label, format
    ("time_to_target_speed_s", "time to the target speed [s]", "{:.2f}"),
    ("peak_roll_deg", "peak roll [deg]", "{:.2f}"),
    ("section_mean_speed_kmh", "mean speed in the turn [km/h]", "{:.2f}"),
    ("section_mean_roll_deg", "mean roll in the turn [deg]", "{:.2f}"),
    ("turning_radius_m", "turning radius, least squares [m]", "{:.2f}"),
    ("theory_radius_m", "theory v^2/(g tan roll), target [m]", "{:.2f}"),
    ("radius_vs_theory_percent", "radius - theory [%]", "{:+.1f}"),
    ("theory_radius_flown_m", "theory at the flown speed and roll [m]", "{:.2f}"),
    ("altitude_min_m", "lowest altitude [m]", "{:.2f}"),
    ("altitude_max_m", "highest altitude [m]", "{:.2f}"),
    ("distance_x_m", "distance in x [m]", "{:.1f}"),
    ("flight_time_s", "flight time [s]", "{:.2f}"),
    ("wall_time_s", "wall time [s]", "{:.0f}"),
]


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    flights = []
    for path in argv[1:]:
        try:
            with open(path) as f:
                flights.append(json.load(f))
        except (OSError, ValueError) as e:
            print(f"compare_flights: {path}: {e}", file=sys.stderr)
            return 2
    names = [f.get("fidelity", "?") for f in flights]
    print(f"{'':40s}" + "".join(f" {name:>12s}" for name in names))
    for key, label, form in ROWS:
        cells = []
        for f in flights:
            value = f.get(key)
            cells.append("-" if not isinstance(value, (int, float)) or value == -1 else form.format(value))
        print(f"{label:40s}" + "".join(f" {cell:>12s}" for cell in cells))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
