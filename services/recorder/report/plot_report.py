#!/usr/bin/python3
"""Draws the paper's figures (Takii et al. 2023, figs. 4-6) from a flight report folder.

    plot_report.py DIR     reads DIR/series.csv and DIR/summary.json (written by flight_report)
                           and writes DIR/fig4_trajectory.png, fig5a_attitude_speed.png,
                           fig5b_handling_altitude.png, fig6_turn_fit.png ((a) the fitted circle,
                           (b) the centripetal force and m v^2 / r, as the paper's fig. 6; (b)
                           alone in fig6b_centripetal_force.png) and
                           fig6c_force_balance.png (the shortfall of the centripetal force from
                           m g tan(bank) by cause, analysis/turn_forces.hpp).

Needs matplotlib (Debian: python3-matplotlib). Exits non-zero with a message naming the file.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MultipleLocator  # noqa: E402

TURN_PHASE = 1
DPI = 150


def load_series(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] == 0:
        raise ValueError("no rows")
    return {name: data[:, i] for i, name in enumerate(names)}


def save(fig, out_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=DPI)
    plt.close(fig)


def shade_turn(ax, s):
    """Shades the turn phase (phase 1) on a time axis."""
    turn = s["phase"] == TURN_PHASE
    if turn.any():
        t = s["time_s"][turn]
        ax.axvspan(t[0], t[-1], color="0.9", zorder=0, label="turn phase")


def trajectory_axes(ax, s):
    ax.plot(s["x_m"], s["z_m"], color="C0", lw=1.5, label="trajectory")
    ax.plot(s["x_m"][0], s["z_m"][0], "o", color="C0", label="start")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_aspect("equal", adjustable="box")
    # The paper's 10 m grid; labels every 50 m so that they stay readable.
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(MultipleLocator(50))
        axis.set_minor_locator(MultipleLocator(10))
    ax.grid(True, which="both", lw=0.5)


def fig4_trajectory(s, summary, out_dir):
    fig, ax = plt.subplots(figsize=(9, 7))
    trajectory_axes(ax, s)
    turn = s["phase"] == TURN_PHASE
    if turn.any():
        ax.plot(s["x_m"][turn], s["z_m"][turn], color="C3", lw=2.5, label="turn phase")
    ax.set_title("Fig. 4: x-z trajectory (10 m grid); distance in x %.1f m (paper ~140 m)"
                 % summary["distance_x_m"])
    ax.legend(loc="upper left")
    save(fig, out_dir, "fig4_trajectory.png")


def fig5a_attitude_speed(s, summary, out_dir):
    fig, ax = plt.subplots(figsize=(10, 5.5))
    shade_turn(ax, s)
    for name, label in [("roll_deg", "roll"), ("pitch_deg", "pitch"), ("yaw_deg", "yaw")]:
        ax.plot(s["time_s"], s[name], lw=1.3, label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("angle [deg]")
    ax.grid(True, lw=0.5)
    speed_ax = ax.twinx()
    speed_ax.plot(s["time_s"], s["forward_speed_kmh"], color="k", lw=1.5, label="forward speed")
    speed_ax.axhline(summary["target_speed_kmh"], color="k", ls="--", lw=1.0,
                     label="target %.0f km/h" % summary["target_speed_kmh"])
    speed_ax.set_ylabel("forward speed [km/h]")
    lines = ax.get_legend_handles_labels()
    speed_lines = speed_ax.get_legend_handles_labels()
    ax.legend(lines[0] + speed_lines[0], lines[1] + speed_lines[1], loc="upper left")
    if summary.get("roll_overshoot_time_s", -1) > 0:
        ax.annotate("roll past level after the turn: %.1f deg" % summary["roll_overshoot_after_turn_deg"],
                    (summary["roll_overshoot_time_s"], -summary["roll_overshoot_after_turn_deg"]
                     * np.sign(summary["bank_deg"])),
                    xytext=(0, -28), textcoords="offset points", ha="center", fontsize=8,
                    arrowprops={"arrowstyle": "->", "lw": 0.8})
    ax.set_title("Fig. 5(a): attitude and forward speed; target speed at %.2f s (paper ~9 s)"
                 % summary["time_to_target_speed_s"])
    save(fig, out_dir, "fig5a_attitude_speed.png")


def fig5b_handling_altitude(s, summary, out_dir):
    fig, ax = plt.subplots(figsize=(10, 5.5))
    shade_turn(ax, s)
    for name in ["throttle", "aileron", "elevator", "rudder"]:
        ax.plot(s["time_s"], s[name + "_rad_s"], lw=1.2, label=name)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("handling value [rad/s of rotor speed]")
    ax.grid(True, lw=0.5)
    altitude_ax = ax.twinx()
    altitude_ax.plot(s["time_s"], s["y_m"], color="k", lw=1.5, label="altitude y")
    altitude_ax.set_ylabel("altitude y [m]")
    lines = ax.get_legend_handles_labels()
    altitude_lines = altitude_ax.get_legend_handles_labels()
    ax.legend(lines[0] + altitude_lines[0], lines[1] + altitude_lines[1], loc="upper left")
    if summary.get("altitude_loss_time_s", -1) > 0:
        altitude_ax.axvline(summary["altitude_loss_time_s"], color="k", ls=":", lw=0.8)
        altitude_ax.annotate("lowest: -%.2f m at %.2f s (paper: ~14 s)"
                             % (summary["altitude_loss_m"], summary["altitude_loss_time_s"]),
                             (summary["altitude_loss_time_s"], summary["altitude_min_m"]),
                             xytext=(-6, 6), textcoords="offset points", ha="right", fontsize=8)
    ax.set_title("Fig. 5(b): handling values and altitude (%.2f .. %.2f m)"
                 % (summary["altitude_min_m"], summary["altitude_max_m"]))
    save(fig, out_dir, "fig5b_handling_altitude.png")


def fig6_turn_fit(s, summary, out_dir):
    fig, (ax, force_ax) = plt.subplots(1, 2, figsize=(14, 6), gridspec_kw={"width_ratios": [1, 1.2]})
    trajectory_axes(ax, s)
    radius = summary["turning_radius_m"]
    if radius > 0:
        angle = np.linspace(0.0, 2.0 * np.pi, 400)
        cx, cz = summary["fit_center_x_m"], summary["fit_center_z_m"]
        ax.plot(cx + radius * np.cos(angle), cz + radius * np.sin(angle), "--", color="C3",
                lw=1.2, label="fitted circle r = %.2f m" % radius)
        ax.plot(cx, cz, "+", color="C3", ms=10)
        ax.set_title("(a) trajectory and fitted circle: r = %.2f m, theory %.1f m (%+.1f %%)\n"
                     "paper: 59.8 m vs 49.0 m (+22 %%)"
                     % (radius, summary["theory_radius_m"], summary["radius_vs_theory_percent"]))
    else:
        ax.set_title("(a) trajectory: no banked section to fit")
    ax.legend(loc="upper left")

    fig6b_centripetal_force(force_ax, s, summary)
    fig.suptitle("Fig. 6: turning radius by least squares against r = v^2 / (g tan %.0f deg)"
                 % summary["bank_deg"])
    save(fig, out_dir, "fig6_turn_fit.png")
    # (b) alone too, larger, for reading the fluctuation.
    fig, force_ax = plt.subplots(figsize=(10, 5.5))
    fig6b_centripetal_force(force_ax, s, summary)
    save(fig, out_dir, "fig6b_centripetal_force.png")


def fig6b_centripetal_force(ax, s, summary):
    """The paper's fig. 6(b): the aerodynamic force towards the fitted centre over the turn, and
    m v^2 / r; the fitted section's mean and standard deviation (summary.json force_balance)."""
    turn = s["phase"] == TURN_PHASE
    window = turn if turn.any() else np.ones_like(turn, dtype=bool)
    t = s["time_s"][window]
    ax.plot(t, s["centripetal_force_N"][window], color="C0", lw=1.3,
            label="centripetal force F_c (aerodynamic, towards the fitted centre)")
    ax.plot(t, s["mv2_over_r_N"][window], color="C2", lw=1.1, label="m v^2 / r (r fitted)")
    ax.plot(t, s["mg_tan_roll_N"][window], color="C1", ls="--", lw=1.0,
            label="m g tan(roll) (coordinated turn at the flown roll)")
    balance = summary.get("force_balance")
    if balance:
        mean, std = balance["centripetal_mean_N"], balance["centripetal_std_N"]
        banked = np.abs(s["roll_deg"][window]) >= 0.95 * abs(summary["bank_deg"])
        start = t[np.argmax(banked)] if banked.any() else t[0]
        ax.axhspan(mean - std, mean + std, xmin=0, xmax=1, color="C0", alpha=0.12, lw=0)
        ax.axhline(mean, color="C0", ls=":", lw=1.0,
                   label="fitted section (from %.2f s): mean %.0f N, std %.0f N (%.1f %%; paper ~10 %%)"
                   % (start, mean, std, balance["centripetal_fluctuation_percent"]))
        ax.axhline(balance["coordinated_N"], color="k", ls="-.", lw=0.8,
                   label="m g tan(%.0f deg) = %.0f N" % (summary["bank_deg"], balance["coordinated_N"]))
        ax.set_title("(b) centripetal force over the turn: r = m <v^2> / <F_c> = %.2f m (fitted %.2f m)"
                     % (balance["predicted_radius_m"], summary["turning_radius_m"]))
    else:
        ax.set_title("(b) centripetal force over the turn (no force balance: no fitted section)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("force [N]")
    ax.grid(True, lw=0.5)
    ax.legend(loc="lower center", fontsize=8)


TERMS = [("roll", "roll (flown vs planned bank)"), ("pitch", "pitch"), ("sideslip", "sideslip"),
         ("path_off_circle", "path off the fitted circle"), ("rotor_in_plane", "rotor in-plane forces"),
         ("airframe", "airframe force"), ("altitude_change", "altitude change (vertical imbalance)"),
         ("residual", "residual")]


def fig6c_force_balance(summary, out_dir):
    """The shortfall m g tan(bank) - <F_c> by cause (analysis/turn_forces.hpp), as bars."""
    balance = summary.get("force_balance")
    fig, ax = plt.subplots(figsize=(10, 5.5))
    if not balance:
        ax.text(0.5, 0.5, "no force balance: no fitted section of the turn", ha="center", va="center")
        ax.set_axis_off()
        save(fig, out_dir, "fig6c_force_balance.png")
        return
    terms = balance["shortfall_terms_N"]
    labels = [label for _, label in TERMS] + ["shortfall (the sum)"]
    values = [terms[key] for key, _ in TERMS] + [balance["shortfall_N"]]
    colors = ["C3" if v > 0 else "C0" for v in values[:-1]] + ["k"]
    y = np.arange(len(values))[::-1]
    ax.barh(y, values, color=colors)
    for yi, v in zip(y, values):
        ax.annotate("%+.1f N" % v, (v, yi), xytext=(4 if v >= 0 else -4, 0), textcoords="offset points",
                    ha="left" if v >= 0 else "right", va="center", fontsize=8)
    ax.set_yticks(y)
    ax.set_yticklabels(labels)
    ax.margins(x=0.18)  # room for the values beside the bars
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("[N] > 0: takes centripetal force away from m g tan(bank)")
    ax.grid(True, axis="x", lw=0.5)
    ax.set_title("Force balance over the fitted section: m g tan(%.0f deg) = %.0f N, <F_c> = %.0f N;\n"
                 "r_pred = m <v^2> / <F_c> = %.2f m, fitted %.2f m, theory %.2f m"
                 % (summary["bank_deg"], balance["coordinated_N"], balance["centripetal_mean_N"],
                    balance["predicted_radius_m"], summary["turning_radius_m"], summary["theory_radius_m"]))
    save(fig, out_dir, "fig6c_force_balance.png")


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: plot_report.py DIR (with series.csv and summary.json from flight_report)")
    out_dir = argv[1]
    series_path = os.path.join(out_dir, "series.csv")
    summary_path = os.path.join(out_dir, "summary.json")
    try:
        s = load_series(series_path)
    except (OSError, ValueError) as e:
        sys.exit("plot_report.py: %s: cannot read the series: %s" % (series_path, e))
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit("plot_report.py: %s: cannot read the summary: %s" % (summary_path, e))
    fig4_trajectory(s, summary, out_dir)
    fig5a_attitude_speed(s, summary, out_dir)
    fig5b_handling_altitude(s, summary, out_dir)
    fig6_turn_fit(s, summary, out_dir)
    fig6c_force_balance(summary, out_dir)


if __name__ == "__main__":
    main(sys.argv)
