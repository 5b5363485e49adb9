#!/usr/bin/env python3
"""Speed against error of fluid.fmu's fidelities (issue 6) in the thesis's lane change
(3.7 m in 4 s at 55 mph, Sec. 2.9.2) with prescribed tank motion, through fmpy.

Every variant runs the same motion (scripts/lane_change.py's `signal`, 10 ms
communication steps, 7 s). The reference is the ANCF liquid on the thesis's 48-element
mesh with 5 ms internal steps. For each variant it prints the wall time (and its ratio to
the rigid liquid's, measured in the same run) and the largest and the RMS error, over the
run, of the liquid's lateral centre of mass and of the lateral force, vertical force and
roll torque on the tank, each relative to the reference's largest excursion from its
start value. (The largest error of a force includes the penalty's pressure ripple, which
differs between two ANCF runs by 8 %; the RMS error is the steadier measure.)
Writes the table as markdown to --table and a plot of wall time against the lateral
force's error to --plot.

    python3 scripts/speed_vs_error.py [--quick]

--quick leaves out the slow reference and compares with the 10 ms ANCF run instead.
"""

import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from lane_change import MPH, WRENCH, lane_change, signal, simulate  # noqa: E402

COM = ["liquid.com[1]", "liquid.com[2]", "liquid.com[3]"]
MEASURES = [("centre of mass y", "liquid.com[2]"), ("force y", "wrench.f[2]"),
            ("force z", "wrench.f[3]"), ("roll torque", "wrench.t[1]")]

# (label, fidelity, start values over the thesis mesh's defaults)
VARIANTS = [
    ("ancf 6x4x2, h 5 ms", "ancf", {"solver.step": 0.005}),
    ("ancf 6x4x2, h 10 ms", "ancf", {}),
    ("ancf 6x4x2, h 20 ms", "ancf", {"solver.step": 0.02}),
    ("ancf 4x2x2, h 10 ms", "ancf", {"mesh.n[1]": 4, "mesh.n[2]": 2, "mesh.n[3]": 2}),
    ("modal, 80 modes", "ancf", {"liquid.modes": 80}),
    ("modal, 40 modes", "ancf", {"liquid.modes": 40}),
    ("modal, 20 modes", "ancf", {"liquid.modes": 20}),
    ("modal, 10 modes", "ancf", {"liquid.modes": 10}),
    ("rigid", "rigid", {}),
]


def errors(result, reference):
    """(largest, RMS) |result − reference| of each measure over its reference excursion."""
    out = []
    for _, name in MEASURES:
        ref = reference[name]
        peak = np.max(np.abs(ref - ref[0]))
        diff = result[name] - ref
        out.append((np.max(np.abs(diff)) / peak, np.sqrt(np.mean(diff ** 2)) / peak))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default="target/fmu/fluid.fmu")
    parser.add_argument("--table", default="out/speed_vs_error.md")
    parser.add_argument("--plot", default="docs/img/speed_vs_error.png")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    stop, step = 7.0, 0.01
    t = np.arange(0.0, stop + step / 2, step)
    motion = signal(t, lane_change(t, 55.0 * MPH, 3.7, 4.0, start=1.0))
    variants = VARIANTS[1:] if args.quick else VARIANTS
    runs = []
    for label, fidelity, start in variants:
        result, failure, wall, _ = simulate(args.fmu, fidelity, motion, WRENCH + COM, stop, step,
                                            start_values=start)
        if failure is not None:
            sys.exit(f"{label}: failed at t = {result['time'][-1]:.2f} s: {failure}")
        print(f"{label}: {wall:.1f} s", flush=True)
        runs.append((label, result, wall))
    reference = runs[0][1]
    rigid_wall = runs[-1][2]
    header = ("| variant | wall time [s] | / rigid | real-time factor | "
              + " | ".join(f"{m} error, max / RMS" for m, _ in MEASURES) + " |")
    lines = [header, "|" + "---|" * (4 + len(MEASURES))]
    points = []
    for label, result, wall in runs:
        e = errors(result, reference)
        points.append((label, wall, e[1][1]))
        cells = [label, f"{wall:.1f}", f"{wall / rigid_wall:.0f}", f"{stop / wall:.2f}"]
        cells += ["reference" if result is reference
                  else f"{peak * 100:.2g} / {rms * 100:.2g} %" for peak, rms in e]
        lines.append("| " + " | ".join(cells) + " |")
    table = "\n".join(lines)
    print(table)
    path = pathlib.Path(args.table)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(table + "\n")
    plot(points[1:], pathlib.Path(args.plot), runs[0][0])


def plot(points, path, reference):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for label, wall, error in points:
        ax.loglog(wall, error * 100, "o")
        ax.annotate(label, (wall, error * 100), textcoords="offset points", xytext=(5, 3),
                    fontsize=8)
    ax.set_xlabel("wall time for 7 s simulated [s]")
    ax.set_ylabel("RMS lateral force error [% of peak]")
    ax.set_title(f"Lane change, prescribed motion; reference: {reference}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
