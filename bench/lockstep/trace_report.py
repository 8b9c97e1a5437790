#!/usr/bin/env python3
"""Where a lock-step step's time goes, hop by hop, from the bus trace (bus/trace.hpp).

A step k, from the dynamics' write of VehicleState k to its write of VehicleState k+1, is
one chain of three hops (DESIGN.md section 3): dynamics -> autopilot (VehicleState),
autopilot -> fluid (RotorCommand), fluid -> dynamics (BodyLoads). Each hop is split into
  write + deliver  from the writer's StepWriter::write (encode, the vendor's write, which
           may block) to the reader's wake (the wire, the vendor's threads, the scheduler), or
           to the reader asking when the message was there before it asked;
  take     from the wake to the decoded, checked message,
  compute  from the message taken to the next write (the role's own work and its other
           reads; the fluid's VehicleState comes earlier, off this chain),
and the segments add up to the step (the write call's own duration is shown beside them in
parentheses: a reader may wake before its writer's write returns). Prints one row per segment (median, mean, p90 [us])
on stderr, and one JSON line with the totals on stdout.
  trace_report.py FOLDER [--vendor NAME] [--skip N]
FOLDER holds the services' <program>-<pid>.csv files (FLIGHT_BUS_TRACE=FOLDER)."""
import argparse
import csv
import glob
import json
import os
import statistics
import sys

CHAIN = [  # (topic, writer, reader, the reader's next write)
    ("VehicleState", "dynamics", "autopilot", "RotorCommand"),
    ("RotorCommand", "autopilot", "fluid", "BodyLoads"),
    ("BodyLoads", "fluid", "dynamics", "VehicleState"),
]


def load(folder):
    """{role: {(event, topic, step): [time_ns, ...]}} for the three services."""
    roles = {}
    for path in glob.glob(os.path.join(folder, "*.csv")):
        role = os.path.basename(path).rsplit("-", 1)[0]
        if role not in ("dynamics", "autopilot", "fluid"):
            continue
        if role in roles:
            sys.exit(f"trace_report.py: two traces of the {role} role in {folder}: one flight per folder")
        events = {}
        with open(path) as f:
            for row in csv.DictReader(f):
                events.setdefault((row["event"], row["topic"], int(row["step"])), []).append(int(row["time_ns"]))
        roles[role] = events
    missing = {"dynamics", "autopilot", "fluid"} - roles.keys()
    if missing:
        sys.exit(f"trace_report.py: no trace of {', '.join(sorted(missing))} in {folder}")
    return roles


def first(events, key):
    times = events.get(key)
    return times[0] if times else None


def step_segments(roles, k, calls):
    """The segments of step k in order [(name, ns)], or None if an event is missing."""
    segments = []
    for topic, writer, reader, next_topic in CHAIN:
        w, r = roles[writer], roles[reader]
        next_step = k + 1 if next_topic == "VehicleState" else k
        begin = first(w, ("write_begin", topic, k))
        end = first(w, ("write_end", topic, k))
        asked = first(r, ("wait_begin", topic, k))
        taken = first(r, ("taken", topic, k))
        wakes = r.get(("wake", topic, k), [])
        after = first(r, ("write_begin", next_topic, next_step))
        if None in (begin, end, asked, taken, after):
            return None
        # The wake that gave step k (none: the message was there when the reader asked).
        woke = wakes[-1] if wakes else asked
        segments += [(f"{writer} write + deliver {topic}", max(woke, begin) - begin),
                     (f"{reader} take {topic}", taken - max(woke, begin)),
                     (f"{reader} compute", after - taken)]
        calls.setdefault(f"({writer} write call {topic})", []).append((end - begin) / 1000.0)
    return segments


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--vendor", default="")
    parser.add_argument("--skip", type=int, default=100, help="steps left out at the start (discovery, first acks)")
    args = parser.parse_args()
    roles = load(args.folder)
    last = max(k for (e, t, k) in roles["dynamics"] if e == "write_begin" and t == "VehicleState")
    rows, totals, wakes, calls = {}, [], [], {}
    for k in range(args.skip, last - 1):
        segments = step_segments(roles, k, calls)
        if segments is None:
            continue
        for name, ns in segments:
            rows.setdefault(name, []).append(ns / 1000.0)
        totals.append(sum(ns for _, ns in segments) / 1000.0)
        wakes.append(sum(len(times) for events in roles.values()
                         for (event, _, step), times in events.items() if event == "wake" and step == k))
    if not totals:
        sys.exit(f"trace_report.py: no complete step after the first {args.skip} in {args.folder}")

    def p90(values):
        return sorted(values)[int(0.9 * (len(values) - 1))]

    table = sys.stderr  # benchmarks print JSON lines on stdout, the rest on stderr
    print(f"{args.vendor or 'trace'}: {len(totals)} steps", file=table)
    print(f"{'segment':40s} {'median':>9s} {'mean':>9s} {'p90':>9s}  [us]", file=table)
    for name, values in rows.items():
        print(f"{name:40s} {statistics.median(values):9.1f} {statistics.fmean(values):9.1f} {p90(values):9.1f}", file=table)
    for name, values in calls.items():
        print(f"{name:40s} {statistics.median(values):9.1f} {statistics.fmean(values):9.1f} {p90(values):9.1f}", file=table)
    print(f"{'step (sum)':40s} {statistics.median(totals):9.1f} {statistics.fmean(totals):9.1f} {p90(totals):9.1f}", file=table)
    print(f"wakes per step (the three services' waits that returned with data): mean "
          f"{statistics.fmean(wakes):.2f} (3 = one per hop)", file=table)
    print(json.dumps({"bench": "lockstep_trace", "vendor": args.vendor, "steps": len(totals),
                      "step_median_us": round(statistics.median(totals), 1),
                      "step_mean_us": round(statistics.fmean(totals), 1),
                      "wakes_per_step": round(statistics.fmean(wakes), 2),
                      "segments_mean_us": {n: round(statistics.fmean(v), 1) for n, v in rows.items()}}))


if __name__ == "__main__":
    main()
