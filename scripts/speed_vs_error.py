#!/usr/bin/env python3
"""Speed against error of fluid.fmu's fidelities (issue 6) with prescribed tank motion,
through fmpy: the thesis's lane change (3.7 m in 4 s at 55 mph, Sec. 2.9.2; 7 s) or its
braking (55 to 20 mph in 5 s, Sec. 2.9.1; scripts/braking.py's profile, 10 s).

Every variant runs the same motion (scripts/lane_change.py's `signal`), at 10 ms
communication steps unless its label gives a macro step H (fmpy holds the inputs over a
step, so a longer H also samples the motion more coarsely). The reference is the ANCF
liquid on the thesis's 48-element mesh with a Newton tolerance of 1e-8 (fluid.fmu's
default is 1e-6) and 5 ms internal steps (lane change) or 10 ms (braking: 10 and 20 ms
gave identical lane changes, and the braking's Newton halvings set the sub-step). For
each variant it prints the wall time (and its ratio to the rigid liquid's, measured in
the same run) and the largest and the RMS error, over the run, of the liquid's centre of
mass along the maneuver's axis and of the forces and the torque on the tank that the
maneuver loads, each relative to the reference's largest excursion from its start value,
compared at the variant's communication points. (The largest error of a force includes
the penalty's pressure ripple, which differs between two ANCF runs by 8 %; the RMS error
is the steadier measure.) Writes the table as markdown to --table and a plot of wall
time against the first force's RMS error to --plot.

    python3 scripts/speed_vs_error.py [--maneuver lane_change|braking] [--quick]

--quick leaves out the slow reference and compares with the 10 ms ANCF run instead.
"""

import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from braking import braking  # noqa: E402
from lane_change import MPH, WRENCH, lane_change, signal, simulate  # noqa: E402

COM = ["liquid.com[1]", "liquid.com[2]", "liquid.com[3]"]
STEP = 0.01  # s, the communication step unless a variant sets one
# The reference's Newton tolerance: a hundredth of fluid.fmu's default (1e-6).
REFERENCE_TOLERANCE = 1e-8


def lane_change_motion(t):
    return lane_change(t, 55.0 * MPH, 3.7, 4.0, start=1.0)


def braking_motion(t):
    return braking(t, 55.0 * MPH, 20.0 * MPH, start=1.0, duration=5.0)


# name: (stop [s], motion, measures (label, output), reference's solver step [s])
MANEUVERS = {
    "lane_change": (7.0, lane_change_motion,
                    [("centre of mass y", "liquid.com[2]"), ("force y", "wrench.f[2]"),
                     ("force z", "wrench.f[3]"), ("roll torque", "wrench.t[1]")], 0.005),
    "braking": (10.0, braking_motion,
                [("centre of mass x", "liquid.com[1]"), ("force x", "wrench.f[1]"),
                 ("force z", "wrench.f[3]"), ("pitch torque", "wrench.t[2]")], 0.01),
}

# The thesis's ANCF/FFR truck mesh (Sec. 4.6.2): 112 elements, 1,350 coordinates.
FFR_MESH = {"mesh.n[1]": 14, "mesh.n[2]": 4, "mesh.n[3]": 2}
# The thesis's Coulomb wall (Sec. 3.3.1), fluid.fmu's default before issue 19: the rows
# with it show what the sliding wall changed.
THESIS_WALL = {"contact.friction": 0.5}

# (label, fidelity, start values over the thesis mesh's defaults, communication step [s])
VARIANTS = [
    ("ancf 6x4x2, h 10 ms", "ancf", {}, STEP),
    ("ancf 6x4x2, h 10 ms, kept matrix", "ancf", {"solver.reuse_jacobian": True}, STEP),
    ("ancf 6x4x2, h 10 ms, kept matrix, friction 0.5", "ancf",
     {"solver.reuse_jacobian": True, **THESIS_WALL}, STEP),
    ("ancf 6x4x2, h 10 ms, kept matrix, tolerance 1e-8", "ancf",
     {"solver.reuse_jacobian": True, "solver.tolerance": REFERENCE_TOLERANCE}, STEP),
    ("ancf 6x4x2, h 20 ms", "ancf", {"solver.step": 0.02}, STEP),
    ("ancf 6x4x2, h 10 ms, H 50 ms", "ancf", {}, 0.05),
    ("ancf 4x2x2, h 10 ms", "ancf", {"mesh.n[1]": 4, "mesh.n[2]": 2, "mesh.n[3]": 2}, STEP),
    ("modal, 80 modes", "ancf", {"liquid.modes": 80}, STEP),
    ("modal, 80 modes, H 50 ms", "ancf", {"liquid.modes": 80}, 0.05),
    ("modal, 80 modes, friction 0.5", "ancf", {"liquid.modes": 80, **THESIS_WALL}, STEP),
    ("modal, 40 modes", "ancf", {"liquid.modes": 40}, STEP),
    ("modal, 20 modes", "ancf", {"liquid.modes": 20}, STEP),
    ("modal, 10 modes", "ancf", {"liquid.modes": 10}, STEP),
    ("ancf-ffr 14x4x2", "ancf-ffr", FFR_MESH, STEP),
    ("ancf-ffr 14x4x2, kept matrix", "ancf-ffr", {**FFR_MESH, "solver.reuse_jacobian": True},
     STEP),
    ("ancf-ffr 14x4x2, kept matrix, friction 0.5", "ancf-ffr",
     {**FFR_MESH, "solver.reuse_jacobian": True, **THESIS_WALL}, STEP),
    ("ancf-ffr 14x4x2, 80 modes", "ancf-ffr", {**FFR_MESH, "liquid.modes": 80}, STEP),
    ("rigid", "rigid", {}, STEP),
]


# Variants a maneuver leaves out: the braking's 20 ms run costs 9 min, and 10 and 20 ms
# gave identical lane changes; the stiffened ANCF/FFR liquid is measured on the lane change.
SKIP = {"braking": {"ancf 6x4x2, h 20 ms", "ancf-ffr 14x4x2", "ancf-ffr 14x4x2, kept matrix",
                    "ancf-ffr 14x4x2, kept matrix, friction 0.5", "ancf-ffr 14x4x2, 80 modes"}}


def errors(result, reference, measures):
    """(largest, RMS) |result − reference| of each measure over its reference excursion,
    at the result's communication points (the reference's grid holds them)."""
    out = []
    for _, name in measures:
        ref = np.interp(result["time"], reference["time"], reference[name])
        peak = np.max(np.abs(reference[name] - reference[name][0]))
        diff = result[name] - ref
        out.append((np.max(np.abs(diff)) / peak, np.sqrt(np.mean(diff ** 2)) / peak))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default="target/fmu/fluid.fmu")
    parser.add_argument("--maneuver", choices=sorted(MANEUVERS), default="lane_change")
    parser.add_argument("--table", help="default out/speed_vs_error_MANEUVER.md")
    parser.add_argument("--plot", help="default docs/img/speed_vs_error[_braking].png")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    suffix = "" if args.maneuver == "lane_change" else f"_{args.maneuver}"
    table_path = args.table or f"out/speed_vs_error_{args.maneuver}.md"
    plot_path = args.plot or f"docs/img/speed_vs_error{suffix}.png"
    stop, kinematics, measures, reference_step = MANEUVERS[args.maneuver]
    t = np.arange(0.0, stop + STEP / 2, STEP)
    motion = signal(t, kinematics(t))
    variants = [v for v in VARIANTS if v[0] not in SKIP.get(args.maneuver, set())]
    if not args.quick:
        variants.insert(0, (f"ancf 6x4x2, h {1e3 * reference_step:.0f} ms, tolerance 1e-8",
                            "ancf", {"solver.step": reference_step,
                                     "solver.tolerance": REFERENCE_TOLERANCE}, STEP))
    runs = []
    for label, fidelity, start, step in variants:
        result, failure, wall, _ = simulate(args.fmu, fidelity, motion, WRENCH + COM, stop, step,
                                            start_values=start)
        if failure is not None:
            sys.exit(f"{label}: failed at t = {result['time'][-1]:.2f} s: {failure}")
        print(f"{label}: {wall:.1f} s", flush=True)
        runs.append((label, result, wall))
    reference = runs[0][1]
    rigid_wall = runs[-1][2]
    header = ("| variant | wall time [s] | / rigid | real-time factor | "
              + " | ".join(f"{m} error, max / RMS" for m, _ in measures) + " |")
    lines = [header, "|" + "---|" * (4 + len(measures))]
    points = []
    for label, result, wall in runs:
        e = errors(result, reference, measures)
        points.append((label, wall, e[1][1]))
        cells = [label, f"{wall:.1f}", f"{wall / rigid_wall:.0f}", f"{stop / wall:.2f}"]
        cells += ["reference" if result is reference
                  else f"{peak * 100:.2g} / {rms * 100:.2g} %" for peak, rms in e]
        lines.append("| " + " | ".join(cells) + " |")
    table = "\n".join(lines)
    print(table)
    path = pathlib.Path(table_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(table + "\n")
    front = pareto(points[1:])
    print(f"on the Pareto front of wall time and RMS {measures[1][0]} error: {'; '.join(front)}")
    title = f"{args.maneuver.replace('_', ' ').capitalize()}, prescribed motion; reference: {runs[0][0]}"
    plot(points[1:], pathlib.Path(plot_path), title, stop, measures[1][0])


def pareto(points):
    """The labels of the (label, wall time, error) points that no other point beats in both
    wall time and error, fastest first."""
    return [label for label, wall, error in sorted(points, key=lambda p: p[1])
            if not any(w <= wall and e <= error and (w, e) != (wall, error)
                       for _, w, e in points)]


def plot(points, path, title, stop, force):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for label, wall, error in points:
        ax.loglog(wall, error * 100, "o")
        ax.annotate(label, (wall, error * 100), textcoords="offset points", xytext=(5, 3),
                    fontsize=8)
    ax.set_xlabel(f"wall time for {stop:g} s simulated [s]")
    ax.set_ylabel(f"RMS {force} error [% of peak]")
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
