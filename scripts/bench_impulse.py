#!/usr/bin/env python3
"""The impulsive-mass port against the plain wrench port (issue 25, docs/performance.md,
"The rigid liquid through the impulsive-mass port"), measured in one run:

- welded: vehicle.fmu alone with fluid.fmu's rigid liquid welded to the tank (its mass,
  centre of mass and inertia as payload.*; scenes/truck_lane_change_rigid.toml), the
  monolithic answer for a rigid liquid;
- coupled: scenes/truck_lane_change_rigid_fluid.toml (wrench.*, interface Newton);
- impulse: scenes/truck_lane_change_rigid_fluid_impulse.toml (impulse.*).

The three runs take turns, `--repeat` rounds, so that the machine's load falls on all of
them alike. Per scene: the master's run wall time and the process's CPU time (user +
system, from the OS), best and median over the rounds, each as a ratio to the welded
run's; iterations per macro step; and the RMS difference of the tire normal forces and
the tank's lateral acceleration to the welded run, relative to each signal's RMS.

Run after scripts/build-fmus and `cargo build --release -p master`:
    .venv/bin/python scripts/bench_impulse.py [--repeat 5]
"""

import argparse
import os
import pathlib
import re
import resource
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTER = ROOT / "target" / "release" / "master"
SIGNALS = ["vehicle.tire.normal[1]", "vehicle.tire.normal[2]", "vehicle.tire.normal[3]",
           "vehicle.tire.normal[6]", "vehicle.tank.a[2]"]
# fluid.fmu's liquid.* at fill 0.5 (the half-full truck tank of water), as the payload.
WELDED_LIQUID = {"payload.mass": 5464.714027121471, "payload.offset[3]": -0.3522629407100615,
                 "payload.inertia[1]": 1204.2088673733847, "payload.inertia[2]": 11876.704283774503,
                 "payload.inertia[3]": 12554.816163043108}
SCENES = [
    ("welded payload (vehicle.fmu alone)", "truck_lane_change_rigid.toml",
     [f"vehicle.{k}={v!r}" for k, v in WELDED_LIQUID.items()]),
    ("rigid liquid FMU, wrench.* (interface Newton)", "truck_lane_change_rigid_fluid.toml", []),
    ("rigid liquid FMU, impulse.*", "truck_lane_change_rigid_fluid_impulse.toml", []),
]


def run(scene, sets, csv):
    """(run wall time [s], process CPU time [s], iterations mean, max) of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    args = [str(MASTER), "run", str(ROOT / "scenes" / scene), "-q", "--csv", str(csv)]
    for s in sets:
        args += ["--set", s]
    out = subprocess.run(args, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if out.returncode != 0:
        sys.exit(f"master failed on {scene}:\n{out.stdout}\n{out.stderr}")
    wall = float(re.search(r"wall time\s+([0-9.]+) s", out.stdout).group(1))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    its = re.search(r"iterations/step\s+mean ([0-9.]+), max ([0-9]+)", out.stdout).groups()
    return wall, cpu, its


def columns(csv):
    names = csv.read_text().splitlines()[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    return {n.strip('"'): data[:, i] for i, n in enumerate(names)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    load = os.getloadavg()
    times = {s[1]: [] for s in SCENES}
    iterations, outputs = {}, {}
    with tempfile.TemporaryDirectory() as d:
        for _ in range(args.repeat):
            for _, scene, sets in SCENES:
                csv = pathlib.Path(d) / scene.replace(".toml", ".csv")
                wall, cpu, its = run(scene, sets, csv)
                times[scene].append((wall, cpu))
                iterations[scene] = its
                outputs[scene] = columns(csv)
    welded = outputs[SCENES[0][1]]
    base = {k: np.array([t[k] for t in times[SCENES[0][1]]]) for k in (0, 1)}
    print(f"lane change, 7 s simulated, 10 ms macro steps; {args.repeat} rounds; load average "
          f"before {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}, after "
          + " ".join(f"{x:.2f}" for x in os.getloadavg()))
    print("| run | wall time (best, median) | ratio to welded (best, median) | CPU time (best, median) "
          "| CPU ratio (best, median) | iterations per step (mean, max) | RMS difference to welded (worst signal) |")
    print("|---|---|---|---|---|---|---|")
    for label, scene, _ in SCENES:
        t = {k: np.array([x[k] for x in times[scene]]) for k in (0, 1)}
        ratio = lambda k, f: f(t[k]) / f(base[k])  # noqa: E731
        rms = max(np.sqrt(np.mean((outputs[scene][s] - welded[s]) ** 2)) / np.sqrt(np.mean(welded[s] ** 2))
                  for s in SIGNALS)
        worst = max(SIGNALS, key=lambda s: np.sqrt(np.mean((outputs[scene][s] - welded[s]) ** 2))
                    / np.sqrt(np.mean(welded[s] ** 2)))
        print(f"| {label} | {t[0].min():.2f} s, {np.median(t[0]):.2f} s | {ratio(0, np.min):.2f}, "
              f"{ratio(0, np.median):.2f} | {t[1].min():.2f} s, {np.median(t[1]):.2f} s | "
              f"{ratio(1, np.min):.2f}, {ratio(1, np.median):.2f} | {iterations[scene][0]}, "
              f"{iterations[scene][1]} | {rms:.1e} ({worst}) |")


if __name__ == "__main__":
    main()
