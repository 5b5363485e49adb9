#!/usr/bin/env python3
"""The sloshing box study of the thesis's Sec. 4.6.1 (Table 4.1, Figs. 4.6-4.7), issue 6.

A 1 m cube of water in a box shaken sideways as X = A sin(8 t), through
fmu-fluid/examples/sloshing_box.rs, in two parts:

1. The thesis's forcing, A = 0.1 m (peak 0.65 g): the ANCF meshes of Table 4.1 (1, 8,
   27, 64 elements, walls as fixed coordinates) and a 125-element one, and the
   ANCF/FFR meshes (27, 64, 125, 216, 512, 1000 elements, in fluid.fmu's ancf-ffr
   element with the walls held exactly; Table 4.2's reference conditions leave that
   element statically unstable). The vertical position of a top corner node over time (Fig. 4.6), each
   mesh's difference from the finest of its kind, and the CPU times normalized by the
   27-element ANCF/FFR mesh's (Fig. 4.7).
2. A gentle forcing, A = 1 cm, where linear potential theory holds: the ANCF cubes,
   x-z refined planar meshes and a few ANCF/FFR meshes against the theory's wall
   elevation and centre of mass.

    python3 scripts/sloshing_box.py [--quick] [--out out/sloshing_box]

Prints markdown tables (docs/validation.md quotes them) and writes the figures
docs/img/sloshing_box_corner.png, docs/img/sloshing_box_cpu.png and
docs/img/sloshing_box_linear.png. --quick runs the small meshes only (a few minutes).
"""

import argparse
import csv
import pathlib
import subprocess
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "target" / "release" / "examples" / "sloshing_box"

# (name, amplitude [m], ANCF meshes, ANCF/FFR meshes); the quick variant in brackets.
PARTS = {
    "thesis": (0.1, "1,2,3,4,5", "3,4,5,6,8,10", "1,2,3", "3,4"),
    "linear": (0.01, "1,2,3,4,4x1x4,8x1x8,12x1x12", "3,4,6", "1,2,4x1x4", "3"),
}


def run_part(name, out, quick):
    amplitude, ancf, ffr, quick_ancf, quick_ffr = PARTS[name]
    directory = out / name
    if quick:
        ancf, ffr = quick_ancf, quick_ffr
    cmd = [str(EXAMPLE), str(directory), "--amplitude", str(amplitude), "--ancf", ancf,
           "--ffr", ffr, "--duration", "4", "--step", "0.01"]
    print("$", " ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, check=True)
    return read_part(directory)


def read_part(directory):
    """{(kind, mesh): {column: array}} and the summary rows, in run order."""
    with open(directory / "summary.csv") as f:
        summary = list(csv.DictReader(f))
    runs = {}
    for row in summary:
        with open(directory / f"{row['kind']}_{row['mesh']}.csv") as f:
            rows = list(csv.DictReader(f))
        runs[(row["kind"], row["mesh"])] = {
            k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    return runs, summary


def relative(a, b, scale):
    d = a - b
    return np.max(np.abs(d)) / scale, np.sqrt(np.mean(d ** 2)) / scale


def is_cube(mesh):
    n = mesh.split("x")
    return len(set(n)) == 1


def thesis_table(runs, summary):
    """Each mesh against the finest cube of its kind, and the normalized CPU time."""
    finest = {}
    for row in summary:
        if is_cube(row["mesh"]):
            finest[row["kind"]] = row["mesh"]
    base = next((float(r["cpu_s"]) for r in summary if r["kind"] == "ffr" and r["elements"] == "27"), None)
    print("\n| kind | elements | coordinates (free) | peak corner rise | vs finest: largest / RMS (0-4 s) "
          "| vs finest, 0-1 s | CPU [s] | CPU / FFR 27 | Newton iterations |")
    print("|---|---|---|---|---|---|---|---|---|")
    for row in summary:
        kind, mesh = row["kind"], row["mesh"]
        r, ref = runs[(kind, mesh)], runs[(kind, finest[kind])]
        scale = np.max(np.abs(ref["corner_rise"]))
        full = relative(r["corner_rise"], ref["corner_rise"], scale)
        early = r["time"] <= 1.0
        first = relative(r["corner_rise"][early], ref["corner_rise"][early], scale)
        same = mesh == finest[kind]
        cmp = "reference" if same else f"{100 * full[0]:.0f} / {100 * full[1]:.0f} %"
        cmp1 = "reference" if same else f"{100 * first[0]:.0f} / {100 * first[1]:.0f} %"
        norm = f"{float(row['cpu_s']) / base:.2f}" if base else "-"
        print(f"| {kind} | {row['elements']} | {row['coordinates']} ({row['free']}) "
              f"| {1e3 * float(row['peak_corner_rise_m']):.1f} mm | {cmp} | {cmp1} "
              f"| {float(row['cpu_s']):.1f} | {norm} | {row['newton']} |")


def linear_table(runs, summary):
    """Each mesh against linear potential theory: corner rise and centre of mass."""
    print("\n| kind | mesh | corner rise: largest / RMS error | centre of mass x: largest / RMS error "
          "| CPU [s] |")
    print("|---|---|---|---|---|")
    for row in summary:
        r = runs[(row["kind"], row["mesh"])]
        corner = relative(r["corner_rise"], r["theory_rise"], np.max(np.abs(r["theory_rise"])))
        com = relative(r["com_x_shift"], r["theory_com_x_shift"],
                       np.max(np.abs(r["theory_com_x_shift"])))
        print(f"| {row['kind']} | {row['mesh']} | {100 * corner[0]:.1f} / {100 * corner[1]:.1f} % "
              f"| {100 * com[0]:.1f} / {100 * com[1]:.1f} % | {float(row['cpu_s']):.1f} |")


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def finish(fig, axes, title, path):
    """Grid and legend on each of `axes`, the title, and the figure to `path`."""
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def plot_corner(path, runs):
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=False)
    for ax, kind, title in zip(axes, ["ancf", "ffr"], ["(a) ANCF", "(b) ANCF/FFR"]):
        for (k, mesh), r in runs.items():
            if k == kind:
                n = int(np.prod([int(c) for c in mesh.split("x")]) if "x" in mesh else int(mesh) ** 3)
                ax.plot(r["time"], r["corner_z"], label=f"{n} elements")
        ax.set_title(title)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("corner node z [m] (tank frame; rest level 0)")
    finish(fig, axes, "Sloshing box, X = 0.1 sin(8t) m: vertical position of a top corner node", path)


def plot_cpu(path, summary):
    plt = pyplot()
    base = next(float(r["cpu_s"]) for r in summary if r["kind"] == "ffr" and r["elements"] == "27")
    fig, ax = plt.subplots(figsize=(6, 4))
    for kind, marker, label in [("ancf", "o", "ANCF"), ("ffr", "s", "ANCF/FFR")]:
        rows = [r for r in summary if r["kind"] == kind]
        ax.loglog([int(r["elements"]) for r in rows], [float(r["cpu_s"]) / base for r in rows],
                  marker=marker, label=label)
    ax.set_xlabel("elements N")
    ax.set_ylabel("CPU time / CPU time of 27 ANCF/FFR elements")
    finish(fig, [ax], "Sloshing box, 4 s at 10 ms steps", path)


def plot_linear(path, runs):
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    theory_drawn = False
    for (kind, mesh), r in runs.items():
        if kind != "ancf" or is_cube(mesh):
            continue
        if not theory_drawn:
            axes[0].plot(r["time"], 1e3 * r["theory_rise"], "k", lw=2, label="linear theory")
            axes[1].plot(r["time"], 1e3 * r["theory_com_x_shift"], "k", lw=2, label="linear theory")
            theory_drawn = True
        axes[0].plot(r["time"], 1e3 * r["corner_rise"], label=f"ANCF {mesh}")
        axes[1].plot(r["time"], 1e3 * r["com_x_shift"], label=f"ANCF {mesh}")
    axes[0].set_ylabel("corner node rise [mm]")
    axes[1].set_ylabel("centre of mass x shift [mm]")
    for ax in axes:
        ax.set_xlabel("time [s]")
    finish(fig, axes, "Sloshing box, X = 0.01 sin(8t) m, against linear potential theory", path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="small meshes only")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "sloshing_box")
    parser.add_argument("--img", type=pathlib.Path, default=ROOT / "docs" / "img")
    args = parser.parse_args()
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "fmu-fluid", "--example", "sloshing_box"],
                   cwd=ROOT, check=True)
    runs, summary = run_part("thesis", args.out, args.quick)
    print("## Thesis forcing, X = 0.1 sin(8t) m")
    thesis_table(runs, summary)
    plot_corner(args.img / "sloshing_box_corner.png", runs)
    plot_cpu(args.img / "sloshing_box_cpu.png", summary)
    runs, summary = run_part("linear", args.out, args.quick)
    print("\n## Gentle forcing, X = 0.01 sin(8t) m, against linear potential theory")
    linear_table(runs, summary)
    plot_linear(args.img / "sloshing_box_linear.png", runs)


if __name__ == "__main__":
    main()
