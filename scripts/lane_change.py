#!/usr/bin/env python3
"""The half-full truck tank driven through the thesis's lane change (3.7 m in 4 s at
55 mph, Sec. 2.9.2) with prescribed motion, simulated by fluid.fmu in fmpy, rigid and
(with --fidelity ancf) as the ANCF liquid on the thesis's 48-element mesh. Writes the
wrench (and the liquid's centre of mass) as CSV, prints a summary, and with --plot draws
the ANCF wrench beside the rigid one and the centre of mass (issue 3's figure).

The path is a cycloidal lane change, y(t) = Y (s - sin(2 pi s) / (2 pi)), s = t / T, whose
lateral velocity and acceleration are zero at both ends; the tank heading follows the path
tangent, so the tank yaws with the truck. With --repeat N the tank makes N lane changes one
after the other, alternately out and back (a hard case for the ANCF liquid: it prints the
smallest det J, the largest volume error and kinetic energy, and --plot-observables draws
them). A run that fails (fmi2Discard) still writes and summarizes what it reached, and
exits 1.

scripts/braking.py drives the same tank through the thesis's braking (Sec. 2.9.1) with the
pieces shared here: `signal`, `simulate`, `Progress`, `health`, `plot_beside`.
"""

import argparse
import math
import pathlib
import sys
import time

import numpy as np
from fmpy import simulate_fmu
from fmpy.util import write_csv

MPH = 0.44704  # m/s
FIDELITY = {"rigid": 1, "ancf": 2, "ancf-ffr": 3, "quasi-static": 4, "pendulum": 5}  # fluid.fmu's Fidelity enumeration
WRENCH = ["wrench.f[1]", "wrench.f[2]", "wrench.f[3]", "wrench.t[1]", "wrench.t[2]", "wrench.t[3]"]
OBSERVABLES = ["liquid.min_det_j", "liquid.volume_error", "liquid.kinetic_energy"]
FRICTION_HELP = ("ancf: the wall's Coulomb friction, contact.friction (default: the FMU's, 0, "
                 "water sliding; 0.5 is the thesis's wall)")


def lateral(t, offset, duration, start):
    """The lateral position y(t) of one cycloidal lane change by `offset` in `duration`
    from `start`, and its first three time derivatives."""
    s = np.clip((t - start) / duration, 0.0, 1.0)
    inside = ((t >= start) & (t <= start + duration)).astype(float)
    k = 2.0 * math.pi / duration
    y = offset * (s - np.sin(2.0 * math.pi * s) / (2.0 * math.pi))
    dy = inside * offset / duration * (1.0 - np.cos(2.0 * math.pi * s))
    ddy = inside * offset / duration * k * np.sin(2.0 * math.pi * s)
    dddy = inside * offset / duration * k * k * np.cos(2.0 * math.pi * s)
    return y, dy, ddy, dddy


def lane_change(t, speed, offset, duration, start, repeat=1):
    """Tank-frame kinematics (world frame) at times t on `repeat` lane changes one after
    the other from `start`, alternately by +offset and back by -offset (repeat = 1: the
    thesis's single lane change)."""
    path = np.zeros((4,) + np.shape(t))
    for k in range(repeat):
        path += (-1) ** k * np.array(lateral(t, offset, duration, start + k * duration))
    y, dy, ddy, dddy = path
    # Heading psi = atan(dy / V) and its rates.
    r, dr, ddr = dy / speed, ddy / speed, dddy / speed
    psi = np.arctan(r)
    dpsi = dr / (1.0 + r * r)
    ddpsi = (ddr * (1.0 + r * r) - 2.0 * r * dr * dr) / (1.0 + r * r) ** 2
    zeros = np.zeros_like(t)
    return {
        "tank.r[1]": speed * t, "tank.r[2]": y, "tank.r[3]": zeros,
        "tank.q[1]": np.cos(psi / 2), "tank.q[2]": zeros, "tank.q[3]": zeros, "tank.q[4]": np.sin(psi / 2),
        "tank.v[1]": speed + zeros, "tank.v[2]": dy, "tank.v[3]": zeros,
        "tank.w[1]": zeros, "tank.w[2]": zeros, "tank.w[3]": dpsi,
        "tank.a[1]": zeros, "tank.a[2]": ddy, "tank.a[3]": zeros,
        "tank.dw[1]": zeros, "tank.dw[2]": zeros, "tank.dw[3]": ddpsi,
    }


def signal(t, motion):
    """The kinematics `motion` at times t as fmpy's input: a structured array."""
    return np.array(list(zip(t, *motion.values())), dtype=[("time", float)] + [(n, float) for n in motion])


def report_run(what, out, result, wall, args, failure):
    """Writes the result as fmpy's CSV and prints how far the run got, at what speed."""
    out.parent.mkdir(parents=True, exist_ok=True)
    write_csv(str(out), result)
    reached = result["time"][-1]
    print(f"{what}, {args.fidelity} liquid: {reached:g} of {args.stop:g} s in {wall:.1f} s wall "
          f"(real-time factor {reached / wall:.3f})")
    if failure is not None:
        print(f"  FAILED after t = {reached:g} s: {failure}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default="target/fmu/fluid.fmu")
    parser.add_argument("--out", default="out/lane_change_rigid.csv")
    parser.add_argument("--speed-mph", type=float, default=55.0)
    parser.add_argument("--offset", type=float, default=3.7, help="lateral offset [m]")
    parser.add_argument("--duration", type=float, default=4.0, help="lane-change time [s]")
    parser.add_argument("--repeat", type=int, default=1,
                        help="lane changes one after the other, alternately out and back")
    parser.add_argument("--stop", type=float, default=8.0, help="end of the run [s]")
    parser.add_argument("--step", type=float, default=0.005, help="communication step [s]")
    parser.add_argument("--fidelity", choices=["rigid", "ancf", "quasi-static", "pendulum"], default="rigid")
    parser.add_argument("--solver-step", type=float, default=0.01, help="ancf internal step [s]")
    parser.add_argument("--fill", type=float, default=0.5, help="liquid depth over tank height")
    parser.add_argument("--friction", type=float, help=FRICTION_HELP)
    parser.add_argument("--plot", help="with --fidelity ancf: write a PNG of ancf beside rigid")
    parser.add_argument("--plot-observables",
                        help="with --fidelity ancf: write a PNG of the force, energy, det J and volume")
    args = parser.parse_args()
    if args.fidelity == "ancf" and args.out == parser.get_default("out"):
        args.out = "out/lane_change_ancf.csv"

    speed = args.speed_mph * MPH
    t = np.arange(0.0, args.stop + args.step / 2, args.step / 10)
    motion = signal(t, lane_change(t, speed, args.offset, args.duration, start=1.0, repeat=args.repeat))
    outputs = WRENCH + ["liquid.com[1]", "liquid.com[2]", "liquid.com[3]"]
    if args.fidelity == "ancf":
        outputs += OBSERVABLES

    result, failure, wall, _ = simulate(args.fmu, args.fidelity, motion, outputs, args.stop, args.step,
                                     args.solver_step, start_values=liquid_start(args))
    out = pathlib.Path(args.out)
    mass = -result["wrench.f[3]"][0] / 9.81
    peak_lateral = np.abs(result["wrench.f[2]"]).max()
    peak_accel = 2.0 * math.pi * args.offset / args.duration ** 2
    report_run(f"{args.repeat} lane change(s) {args.offset} m in {args.duration} s at "
               f"{args.speed_mph} mph", out, result, wall, args, failure)
    print(f"  liquid mass {mass:.1f} kg; peak lateral force on the tank {peak_lateral / 1e3:.2f} kN "
          f"(m a_max = {mass * peak_accel / 1e3:.2f} kN at a_max = {peak_accel:.3f} m/s2)")
    print(f"  peak roll torque {np.abs(result['wrench.t[1]']).max() / 1e3:.2f} kN.m")
    if args.fidelity == "ancf":
        com = result["liquid.com[2]"]
        print(f"  lateral centre of mass {com.min() * 100:.2f} .. {com.max() * 100:.2f} cm (tank frame)")
        observables(result, args)
    print(f"  wrote {out} ({len(result)} rows)")
    if args.plot:
        rigid, *_ = simulate(args.fmu, "rigid", motion, outputs, args.stop, args.step,
                             start_values={"fill": args.fill})
        plot(args.plot, rigid, result, args)
    if args.plot_observables:
        plot_observables(args.plot_observables, result, args)
    return 0 if failure is None else 1


def liquid_start(args):
    """The start values the command line sets: the fill, and the wall friction if given."""
    start = {"fill": args.fill}
    if args.friction is not None:
        start["contact.friction"] = args.friction
    return start


def simulate(fmu, fidelity, motion, outputs, stop, step, solver_step=0.01, start_values=None):
    """fluid.fmu (the half-full truck tank; ancf and ancf-ffr: the thesis's 6 x 4 x 2 mesh
    unless `start_values` sets one, with internal step `solver_step` [s]) driven by the tank kinematics `motion` (a `signal`) to `stop`
    with communication step `step` [s], recording `outputs`; `start_values` adds to or
    overrides the FMU's parameters. Returns (result, failure, wall time [s], progress): a
    run that fails (fmi2Discard or fmi2Error) returns what it reached and the exception;
    `progress.walls` holds the wall time of each communication point."""
    start = {"fidelity": FIDELITY[fidelity]}
    if fidelity != "rigid":
        start.update({"mesh.n[1]": 6, "mesh.n[2]": 4, "mesh.n[3]": 2, "solver.step": solver_step})
    start.update(start_values or {})
    progress = Progress()
    clock = time.perf_counter()
    try:
        # Inputs are held over each step (fmpy 0.3 can pass input derivatives for at most
        # nine inputs, and this scene has nineteen), so keep the step small.
        result, failure = simulate_fmu(fmu, stop_time=stop, output_interval=step, input=motion,
                                       output=outputs, start_values=start,
                                       step_finished=progress), None
    except Exception as e:  # what was reached is still a result
        if progress.recorder is None:
            raise
        result, failure = progress.recorder.result(), e
    return result, failure, time.perf_counter() - clock, progress


class Progress:
    """fmpy's step_finished callback: keeps the recorder (so that a failed run still has
    its results), the wall time [s] at each communication point (`walls`, where a run is
    slow) and prints the simulated time every 5 s of it."""

    def __init__(self):
        self.recorder, self.clock, self.shown, self.walls = None, time.perf_counter(), 0, []

    def __call__(self, t, recorder):
        self.recorder = recorder
        self.walls.append((t, time.perf_counter() - self.clock))
        if t >= self.shown + 5.0 - 1e-9:
            self.shown = round(t)
            print(f"  t = {t:.2f} s after {time.perf_counter() - self.clock:.0f} s wall", flush=True)
        return True


def health(result):
    """Prints the ANCF liquid's health: the smallest det J (inverted elements), the largest
    volume error and the largest kinetic energy relative to the tank, with their times."""
    t = result["time"]
    det = result["liquid.min_det_j"]
    energy = result["liquid.kinetic_energy"]
    volume = result["liquid.volume_error"]
    k = np.abs(volume).argmax()
    print(f"  smallest det J {det.min():.4f} (t = {t[det.argmin()]:.2f} s); "
          f"largest |volume error| {abs(volume[k]):.2e} ({volume[k]:+.2e}, t = {t[k]:.2f} s)")
    print(f"  largest kinetic energy relative to the tank {energy.max():.1f} J (t = {t[energy.argmax()]:.2f} s)")


def observables(result, args):
    """The liquid's health, the kinetic energy of each lane change and the wrench's peaks."""
    health(result)
    t = result["time"]
    det = result["liquid.min_det_j"]
    energy = result["liquid.kinetic_energy"]
    for k in range(args.repeat):
        start = 1.0 + k * args.duration
        window = (t >= start) & (t < start + args.duration)
        if args.repeat > 1 and window.any():
            print(f"    lane change {k + 1} from {start:g} s: kinetic energy up to {energy[window].max():.1f} J, "
                  f"det J down to {det[window].min():.4f}")
    peaks = ", ".join(f"{n} {np.abs(result[n]).max() / 1e3:.2f}" for n in WRENCH)
    print(f"  wrench peaks |.| (kN, kN.m): {peaks}")


def plot_beside(rigid, ancf, panels, com, title):
    """A 2 x 2 figure: three `panels` (variable, scale, label) of the ANCF run beside the
    rigid one, then the ANCF centre of mass from rest [cm] for the components `com`
    (1, 2, 3: x, y, z in the tank frame). Returns (figure, axes) for the caller to add to
    and `save`."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    t = ancf["time"]
    for a, (name, scale, label) in zip(ax.flat, panels):
        a.plot(rigid["time"], rigid[name] * scale, "k--", label="rigid liquid")
        a.plot(t, ancf[name] * scale, "b", label="ANCF liquid (48 elements)")
        a.set_ylabel(label)
        a.grid(True)
    ax[0, 0].legend()
    for k in com:
        rest = ancf[f"liquid.com[{k}]"][0]
        ax[1, 1].plot(t, (ancf[f"liquid.com[{k}]"] - rest) * 100, "rgb"[k - 1], label="xyz"[k - 1])
    ax[1, 1].set_ylabel("ANCF centre of mass from rest [cm], tank frame")
    ax[1, 1].legend()
    ax[1, 1].grid(True)
    for a in ax[1]:
        a.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig, ax


def save(fig, path):
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    print(f"  wrote {path}")


def plot(path, rigid, ancf, args):
    """The ANCF wrench beside the rigid one, and the ANCF centre of mass."""
    panels = [("wrench.f[2]", 1e-3, "lateral force on the tank [kN]"),
              ("wrench.t[1]", 1e-3, "roll torque on the tank [kN m]"),
              ("wrench.f[3]", 1e-3, "vertical force on the tank [kN]")]
    fig, _ = plot_beside(rigid, ancf, panels, (1, 2, 3),
                         f"Truck tank, half full, lane change {args.offset} m in {args.duration} s at "
                         f"{args.speed_mph:g} mph (prescribed motion)")
    save(fig, path)


def plot_observables(path, ancf, args):
    """What says whether a long ANCF run stayed healthy: the lateral force, the kinetic
    energy relative to the tank, the smallest det J and the volume error over time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(4, 1, figsize=(11, 9), sharex=True)
    t = ancf["time"]
    for a, name, scale, label in [(ax[0], "wrench.f[2]", 1e-3, "lateral force [kN]"),
                                  (ax[1], "liquid.kinetic_energy", 1.0, "kinetic energy [J]"),
                                  (ax[2], "liquid.min_det_j", 1.0, "smallest det J"),
                                  (ax[3], "liquid.volume_error", 1.0, "volume error")]:
        a.plot(t, ancf[name] * scale, "b", lw=0.8)
        a.set_ylabel(label)
        a.grid(True)
    ax[-1].set_xlabel("time [s]")
    fig.suptitle(f"Truck tank, half full, ANCF liquid (48 elements): {args.repeat} lane changes of "
                 f"{args.offset} m in {args.duration} s back and forth at {args.speed_mph:g} mph")
    fig.tight_layout()
    save(fig, path)


if __name__ == "__main__":
    sys.exit(main())
