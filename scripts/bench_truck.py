#!/usr/bin/env python3
"""The rigid-payload lane change (issue 4's benchmark, the "Rigid = 1" of the thesis's
Table 4.3): vehicle.fmu alone through `master run`, scenes/truck_lane_change_rigid.toml
at several internal steps (solver.step), measured in one run.

For each step: the wall time of the run as the master reports it (the run alone,
without process start and loading) and of the whole process, the real-time factor, and
the error of the tire normal forces against the finest step (max |dF_z| over the ten
tires and the run, relative to the largest F_z).

With --fidelities: the thesis's Table 4.3 analogue instead, measured in one run: the
lane change with the rigid payload (vehicle.fmu alone), with the rigid liquid FMU and
with the ANCF liquid FMU (48 elements), each strongly coupled as its scene says; wall
time, ratio to the first, iterations per macro step.

Run after scripts/build-fmus and `cargo build --release -p master`:
    .venv/bin/python scripts/bench_truck.py [--repeat 3] [--steps 1e-3 2e-3 5e-3 1e-2]
    .venv/bin/python scripts/bench_truck.py --fidelities [--repeat 1]
Each time is the best of --repeat runs (these machines are noisy)."""

import argparse
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTER = ROOT / "target" / "release" / "master"
SCENE = ROOT / "scenes" / "truck_lane_change_rigid.toml"
TIRES = [f"vehicle.tire.normal[{k}]" for k in range(1, 11)]
SIMULATED = 7.0  # s, the scene's stop time


def scene_with(directory, step):
    """The benchmark scene with solver.step = `step` and the ten normal forces to CSV."""
    text = SCENE.read_text()
    text = re.sub(r'"solver.step" = [0-9.e-]+', f'"solver.step" = {step!r}', text)
    text = text.replace('path = "../target/fmu/vehicle.fmu"',
                        f'path = "{ROOT / "target" / "fmu" / "vehicle.fmu"}"')
    csv = pathlib.Path(directory) / f"truck_{step}.csv"
    text = re.sub(r'csv = ".*"', f'csv = "{csv}"', text)
    # The output list is the scene's last entry: replace it.
    text = text[: text.index("variables =")] + "variables = [" + ", ".join(f'"{n}"' for n in TIRES) + "]\n"
    path = pathlib.Path(directory) / f"truck_{step}.toml"
    path.write_text(text)
    return path, csv


def run(scene):
    start = time.perf_counter()
    out = subprocess.run([str(MASTER), "run", str(scene), "-q"], capture_output=True, text=True)
    total = time.perf_counter() - start
    if out.returncode != 0:
        sys.exit(f"master failed on {scene}:\n{out.stdout}\n{out.stderr}")
    wall = float(re.search(r"wall time\s+([0-9.]+) s", out.stdout + out.stderr).group(1))
    return wall, total


FIDELITY_SCENES = [
    ("rigid payload (vehicle.fmu alone)", "truck_lane_change_rigid.toml"),
    ("rigid liquid FMU, coupled", "truck_lane_change_rigid_fluid.toml"),
    ("ANCF liquid FMU (48 elements), coupled", "truck_lane_change_ancf.toml"),
]


def fidelities(repeat):
    """Table 4.3's analogue: each scene as committed, the best of `repeat` runs."""
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for label, name in FIDELITY_SCENES:
            best = None
            for _ in range(repeat):
                csv = pathlib.Path(d) / "out.csv"
                out = subprocess.run([str(MASTER), "run", str(ROOT / "scenes" / name), "-q", "--csv", str(csv)],
                                     capture_output=True, text=True)
                if out.returncode != 0:
                    sys.exit(f"master failed on {name}:\n{out.stdout}\n{out.stderr}")
                wall = float(re.search(r"wall time\s+([0-9.]+) s", out.stdout).group(1))
                its = re.search(r"iterations/step\s+mean ([0-9.]+), max ([0-9]+)", out.stdout).groups()
                if best is None or wall < best[0]:
                    best = (wall, its)
            rows.append((label, *best))
    print(f"lane change, {SIMULATED} s simulated, 10 ms macro steps; best of {repeat}")
    print("| model | run wall time | ratio to the rigid payload | real-time factor | iterations per step (mean, max) |")
    print("|---|---|---|---|---|")
    for label, wall, (mean, most) in rows:
        print(f"| {label} | {wall:.2f} s | {wall / rows[0][1]:.1f} | {SIMULATED / wall:.3f} | {mean}, {most} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--steps", type=float, nargs="+", default=[1e-3, 2e-3, 5e-3, 1e-2])
    ap.add_argument("--fidelities", action="store_true", help="Table 4.3's analogue instead")
    args = ap.parse_args()
    if args.fidelities:
        return fidelities(args.repeat)
    with tempfile.TemporaryDirectory() as d:
        rows = []
        for step in sorted(args.steps):
            scene, csv = scene_with(d, step)
            times = [run(scene) for _ in range(args.repeat)]
            wall, total = min(t[0] for t in times), min(t[1] for t in times)
            # Columns: time, then the ten forces in the scene's order.
            forces = np.loadtxt(csv, delimiter=",", skiprows=1)[:, 1:]
            rows.append((step, wall, total, forces))
        finest = rows[0][3]
        print(f"lane change, rigid payload, {SIMULATED} s simulated, 10 ms macro steps; "
              f"best of {args.repeat}")
        print("| solver.step | run wall time | process wall time | real-time factor | "
              "max |dF_z| / max F_z vs finest |")
        print("|---|---|---|---|---|")
        for step, wall, total, forces in rows:
            err = np.max(np.abs(forces - finest)) / np.max(np.abs(finest))
            print(f"| {step * 1e3:g} ms | {wall:.3f} s | {total:.3f} s | {SIMULATED / wall:.1f} | "
                  f"{err:.1e} |")


if __name__ == "__main__":
    main()
