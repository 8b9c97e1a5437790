#!/usr/bin/env python3
"""bench/lockstep/trace_report.py against traces made by hand, whose segments are known: every
step is built from chosen durations, including a reader that wakes before its writer's write
returns and one that finds the message there when it asks (no wake).
  trace_report_test.py PATH/TO/trace_report.py"""
import json
import os
import subprocess
import sys
import tempfile

# Durations [us] of one step, in order along the chain.
WRITE_VS, DELIVER_VS, TAKE_VS, COMPUTE_A = 10, 30, 2, 5      # autopilot wakes after the write returns
WRITE_RC, DELIVER_RC, TAKE_RC, COMPUTE_F = 40, 15, 3, 80     # fluid wakes 15 us after write_begin, inside the 40 us write
WRITE_BL, BUSY_D, TAKE_BL, COMPUTE_D = 12, 20, 4, 1          # dynamics asks 20 us after the write began: no wake
STEP = (WRITE_VS + DELIVER_VS + TAKE_VS + COMPUTE_A + DELIVER_RC + TAKE_RC + COMPUTE_F
        + BUSY_D + TAKE_BL + COMPUTE_D)
STEPS = 50


def make_traces(folder):
    rows = {"dynamics": [], "autopilot": [], "fluid": []}
    us = 1000  # [ns]

    def add(role, t, event, topic, step):
        rows[role].append((t, event, topic, step))

    t = 1_000_000_000
    for k in range(STEPS):
        add("dynamics", t, "write_begin", "VehicleState", k)
        add("dynamics", t + WRITE_VS * us, "write_end", "VehicleState", k)
        add("autopilot", t - 50 * us, "wait_begin", "VehicleState", k)
        woke = t + (WRITE_VS + DELIVER_VS) * us
        add("autopilot", woke, "wake", "VehicleState", k)
        add("autopilot", woke + TAKE_VS * us, "taken", "VehicleState", k)
        # the fluid takes the state at once when it has the command (no wake)
        rc = woke + (TAKE_VS + COMPUTE_A) * us
        add("autopilot", rc, "write_begin", "RotorCommand", k)
        add("autopilot", rc + WRITE_RC * us, "write_end", "RotorCommand", k)
        add("fluid", rc - 10 * us, "wait_begin", "RotorCommand", k)
        add("fluid", rc + DELIVER_RC * us, "wake", "RotorCommand", k)
        taken = rc + (DELIVER_RC + TAKE_RC) * us
        add("fluid", taken, "taken", "RotorCommand", k)
        add("fluid", taken + 1 * us, "wait_begin", "VehicleState", k)
        add("fluid", taken + 2 * us, "taken", "VehicleState", k)
        bl = taken + COMPUTE_F * us
        add("fluid", bl, "write_begin", "BodyLoads", k)
        add("fluid", bl + WRITE_BL * us, "write_end", "BodyLoads", k)
        asked = bl + BUSY_D * us
        add("dynamics", asked, "wait_begin", "BodyLoads", k)
        add("dynamics", asked + TAKE_BL * us, "taken", "BodyLoads", k)
        t = asked + (TAKE_BL + COMPUTE_D) * us
    for role, events in rows.items():
        with open(os.path.join(folder, f"{role}-{100 + len(role)}.csv"), "w") as f:
            f.write("time_ns,event,topic,step\n")
            for time_ns, event, topic, step in sorted(events):
                f.write(f"{time_ns},{event},{topic},{step}\n")


def main():
    report = sys.argv[1]
    with tempfile.TemporaryDirectory() as folder:
        make_traces(folder)
        run = subprocess.run([sys.executable, report, folder, "--skip", "0"], capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"FAILED: trace_report.py exited {run.returncode}: {run.stderr}")
        result = json.loads(run.stdout.strip().splitlines()[-1])
    expected = {
        "dynamics write + deliver VehicleState": WRITE_VS + DELIVER_VS,
        "autopilot take VehicleState": TAKE_VS,
        "autopilot compute": COMPUTE_A,
        "autopilot write + deliver RotorCommand": DELIVER_RC,  # woke inside the write
        "fluid take RotorCommand": TAKE_RC,
        "fluid compute": COMPUTE_F,
        "fluid write + deliver BodyLoads": BUSY_D,  # no wake: until the reader asked
        "dynamics take BodyLoads": TAKE_BL,
        "dynamics compute": COMPUTE_D,
    }
    failures = []
    for name, value in expected.items():
        got = result["segments_mean_us"].get(name)
        if got is None or abs(got - value) > 0.05:
            failures.append(f"{name}: expected {value} us, got {got}")
    if abs(result["step_mean_us"] - STEP) > 0.05:
        failures.append(f"step: expected {STEP} us, got {result['step_mean_us']}")
    if result["steps"] != STEPS - 2:  # the last step has no next state, the one before no full chain
        failures.append(f"steps: expected {STEPS - 2}, got {result['steps']}")
    if abs(result["wakes_per_step"] - 2.0) > 1e-9:  # autopilot and fluid wake; dynamics found its loads
        failures.append(f"wakes per step: expected 2, got {result['wakes_per_step']}")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("trace_report.py: every segment as built")


if __name__ == "__main__":
    main()
