#!/usr/bin/env python3
"""The tire normal forces' oscillation after the truck's lane change (issue 19; thesis
Figs. 2.20 and 4.11): the truck (vehicle.fmu) through the thesis's lane change, run past
its end, with the payload as the rigid liquid, as the ANCF liquid with fluid.fmu's
default wall (water sliding, the Stokes layer's shear) strongly coupled and monolithic,
and as the ANCF liquid with the thesis's Coulomb wall (contact.friction = 0.5) coupled.
The scenes are copies of scenes/truck_lane_change_{rigid_fluid,ancf}.toml written to
out/ with the end time --stop.

For each run and tire it prints, over the window from --after to the end, the
oscillation about the window's mean: its dominant frequency (the peak of the
zero-padded spectrum), its amplitude (√2 times the RMS over the first period of the
window) and its decay (a line fitted to the log of the RMS over each period: the
amplitude ratio from one period to the next, and the damping ratio it means), and
draws the rear outer tires' normal forces of the four runs to --plot.

    scripts/build-fmus && cargo build --release -p master
    .venv/bin/python scripts/truck_oscillation.py [--stop 14] [--after 6] [--reuse]

--reuse analyses the CSVs of an earlier run instead of running the master. Each run's
report (iterations per step) goes beside its CSV as .report.txt.
"""

import argparse
import pathlib
import subprocess
import sys
import time

import numpy as np
from fmpy.util import read_csv

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from vehicle_fidelities import ROOT, THESIS_WALL, scene_copy  # noqa: E402

# (label, scene copied, its copy under out/, fluid parameters added, extra master arguments)
RUNS = [
    ("rigid liquid", "scenes/truck_lane_change_rigid_fluid.toml", "rigid", "", []),
    ("ANCF, sliding wall, coupled", "scenes/truck_lane_change_ancf.toml", "ancf", "", []),
    ("ANCF, sliding wall, monolithic", "scenes/truck_lane_change_ancf.toml", "ancf", "",
     ["--monolithic"]),
    ("ANCF, friction 0.5, coupled", "scenes/truck_lane_change_ancf.toml", "ancf_friction",
     THESIS_WALL, []),
]
TIRES = {"vehicle.tire.normal[1]": "front left", "vehicle.tire.normal[3]": "rear left outer",
         "vehicle.tire.normal[6]": "rear right outer"}


def csv_of(label, name):
    return ROOT / "out" / f"truck_oscillation_{name}{'_monolithic' if 'monolithic' in label else ''}.csv"


def run_all(master, stop):
    walls = {}
    for label, scene, name, parameters, extra in RUNS:
        copy = f"out/truck_oscillation_{name}.toml"
        scene_copy(scene, copy, parameters, stop)
        csv = csv_of(label, name)
        clock = time.perf_counter()
        with open(csv.with_suffix(".report.txt"), "w") as report:  # iterations per step
            subprocess.run([master, "run", "-q", *extra, "--csv", str(csv), copy],
                           check=True, cwd=ROOT, stdout=report)
        walls[label] = time.perf_counter() - clock
        print(f"{label}: {stop:g} s in {walls[label]:.1f} s wall", flush=True)
    return walls


def oscillation(t, x, after):
    """(frequency [Hz], amplitude, ratio of successive periods' amplitudes, damping
    ratio, mean) of x(t) about its mean over t >= after."""
    window = t >= after
    t, x = t[window], x[window]
    mean = x.mean()
    y = (x - mean) * np.hanning(len(x))
    dt = t[1] - t[0]
    spectrum = np.abs(np.fft.rfft(y, 16 * len(y)))
    freqs = np.fft.rfftfreq(16 * len(y), dt)
    band = freqs > 0.2  # above the window's own length
    f = freqs[band][spectrum[band].argmax()]
    period = 1.0 / f
    starts = np.arange(t[0], t[-1] - period + 1e-9, period)
    if len(starts) == 0:
        return f, np.sqrt(2) * np.sqrt(np.mean((x - mean) ** 2)), np.nan, np.nan, mean
    rms = np.array([np.sqrt(np.mean((x[(t >= s) & (t < s + period)] - mean) ** 2)) for s in starts])
    if len(rms) >= 2:
        slope = np.polyfit(starts, np.log(rms), 1)[0]  # per second
    else:
        slope = np.nan
    ratio = np.exp(slope * period)
    zeta = -slope / (2 * np.pi * f)
    return f, np.sqrt(2) * rms[0], ratio, zeta, mean


def plot(path, results, after):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    styles = ["k--", "b", "c:", "r"]
    fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for a, tire in zip(ax, ["vehicle.tire.normal[3]", "vehicle.tire.normal[6]"]):
        for (label, r), style in zip(results.items(), styles):
            a.plot(r["time"], r[tire] * 1e-3, style, label=label, lw=1.2)
        a.axvline(after, color="grey", lw=0.8)
        a.set_ylabel(f"F_z, {TIRES[tire]} tire [kN]")
        a.grid(True)
    ax[0].legend(fontsize="small")
    ax[1].set_xlabel("time [s]")
    fig.suptitle("Truck lane change (3.7 m in 4 s at 55 mph) and after: the wall law's effect "
                 "on the tire normal forces")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--master", default=str(ROOT / "target/release/master"))
    parser.add_argument("--stop", type=float, default=14.0, help="end of the runs [s]")
    parser.add_argument("--after", type=float, default=6.0,
                        help="the oscillation is measured from here to the end [s]")
    parser.add_argument("--reuse", action="store_true")
    parser.add_argument("--plot", default="docs/img/truck_lane_change_wall.png")
    args = parser.parse_args()
    if not args.reuse:
        run_all(args.master, args.stop)
    results = {label: read_csv(str(csv_of(label, name))) for label, _, name, _, _ in RUNS}
    print("| run | tire | mean [kN] | frequency [Hz] | amplitude [kN] | ratio per period | "
          "damping ratio |")
    print("|---|---|---|---|---|---|---|")
    for label, r in results.items():
        for tire, where in TIRES.items():
            f, amplitude, ratio, zeta, mean = oscillation(r["time"], r[tire], args.after)
            print(f"| {label} | {where} | {mean * 1e-3:.2f} | {f:.3f} | {amplitude * 1e-3:.3f} | "
                  f"{ratio:.3f} | {zeta:.3g} |")
    plot(ROOT / args.plot, results, args.after)


if __name__ == "__main__":
    main()
