#!/usr/bin/env python3
"""The half-full truck tank braking from 55 to 20 mph on a straight road (thesis Sec. 2.9.1)
with prescribed motion, simulated by fluid.fmu in fmpy, rigid and (with --fidelity ancf)
as the ANCF liquid on the thesis's 48-element mesh. Writes the wrench and the liquid's
centre of mass as CSV, prints the surge and the rebound, and with --plot draws the ANCF
centre of mass and wrench beside the rigid liquid (the features of the thesis's Fig. 2.16).

The speed profile is vehicle.fmu's `Speed::Braking` (fmu-vehicle/src/truck/maneuver.rs):
V0 until `start`, then V(tau) = V1 + (V0 - V1)(1 + cos(pi tau / T)) / 2 over tau in [0, T],
then V1. The deceleration (V0 - V1)(pi / 2T) sin(pi tau / T) starts and ends at zero and
peaks at (V0 - V1) pi / 2T (4.92 m/s2, 0.5 g, for the thesis's 55 -> 20 mph in 5 s). The
tank's x axis lies along the road and the tank does not turn. A run that fails
(fmi2Discard) still writes and summarizes what it reached, and exits 1.

    .venv/bin/python scripts/braking.py [--fidelity ancf] [--solver-step H] [--plot PNG]
"""

import argparse
import math
import pathlib
import sys

import numpy as np

from lane_change import (FRICTION_HELP, MPH, OBSERVABLES, WRENCH, health, liquid_start, plot_beside,
                         report_run, save, signal, simulate)

G = 9.81  # m/s2, fluid.fmu's default gravity
RADIUS, LENGTH = 0.83, 5.05  # m, fluid.fmu's default (truck) tank


def braking(t, v0, v1, start, duration):
    """Tank kinematics (world frame) at times t: straight along x at v0 [m/s] until `start`
    [s], braking to v1 over `duration` [s] (the cosine speed profile), then v1."""
    tau = np.clip(t - start, 0.0, duration)
    inside = ((t > start) & (t < start + duration)).astype(float)
    w = math.pi / duration
    half = 0.5 * (v0 - v1)
    x = v0 * np.minimum(t, start) + v1 * tau + half * (tau + np.sin(w * tau) / w) \
        + v1 * np.maximum(t - start - duration, 0.0)
    v = v1 + half * (1.0 + np.cos(w * tau))
    a = -inside * half * w * np.sin(w * tau)
    zeros = np.zeros_like(t)
    return {
        "tank.r[1]": x, "tank.r[2]": zeros, "tank.r[3]": zeros,
        "tank.q[1]": zeros + 1.0, "tank.q[2]": zeros, "tank.q[3]": zeros, "tank.q[4]": zeros,
        "tank.v[1]": v, "tank.v[2]": zeros, "tank.v[3]": zeros,
        "tank.w[1]": zeros, "tank.w[2]": zeros, "tank.w[3]": zeros,
        "tank.a[1]": a, "tank.a[2]": zeros, "tank.a[3]": zeros,
        "tank.dw[1]": zeros, "tank.dw[2]": zeros, "tank.dw[3]": zeros,
    }


def quasi_static_com(decel, radius=RADIUS, length=LENGTH, fill=0.5, n=4001):
    """Centre of mass (x, z) [m, tank frame: origin at the centre of the cylinder] of the
    liquid at rest in the tank under a steady deceleration `decel` [m/s2]: its free surface
    a plane tilted by atan(decel / g), rising forward, z_s(x) = z0 + x decel / g, clipped to
    the shell (it may wet the roof at the front and bare the floor at the back), and z0 such
    that the volume is that at rest. A slice at x holds the circular segment below h:
    area A(h) = R^2 acos(-h/R) + h sqrt(R^2 - h^2) and vertical moment -2/3 (R^2 - h^2)^1.5."""
    x = np.linspace(-length / 2, length / 2, n)
    r2 = radius * radius

    def slices(z0):
        h = np.clip(z0 + x * decel / G, -radius, radius)
        return r2 * np.arccos(-h / radius) + h * np.sqrt(r2 - h * h), -2.0 / 3.0 * (r2 - h * h) ** 1.5

    h_rest = radius * (2.0 * fill - 1.0)
    volume = slices(h_rest)[0].mean()  # per unit length; the mean over a uniform grid
    lo, hi = -radius - length * abs(decel) / G, radius + length * abs(decel) / G
    for _ in range(80):  # bisection on z0: the volume grows with it
        z0 = 0.5 * (lo + hi)
        lo, hi = (z0, hi) if slices(z0)[0].mean() < volume else (lo, z0)
    area, moment = slices(0.5 * (lo + hi))
    return (area * x).sum() / area.sum(), moment.sum() / area.sum()


def zero_crossings(t, y):
    """Times where y changes sign, by linear interpolation."""
    k = np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]
    return t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])


def first_mode_period(depth, length=LENGTH):
    """Period [s] of the first longitudinal sloshing mode of a rectangular basin of length L
    and depth h: w^2 = g k tanh(k h), k = pi / L."""
    k = math.pi / length
    return 2.0 * math.pi / math.sqrt(G * k * math.tanh(k * depth))


def summary(result, args, a_peak):
    """The surge while braking and the rebound after it, against their estimates."""
    t = result["time"]
    com = result["liquid.com[1]"]
    com_z = result["liquid.com[3]"]
    rest, rest_z = com[0], com_z[0]
    k = com.argmax()
    x_qs, z_qs = quasi_static_com(a_peak)
    x0, z0 = quasi_static_com(0.0)
    print(f"  surge: the centre of mass moves forward by up to {(com[k] - rest) * 1e3:.1f} mm "
          f"(t = {t[k]:.2f} s) and rises by up to {(com_z.max() - rest_z) * 1e3:.1f} mm; the free surface "
          f"tilted to atan(a_peak/g) = {math.degrees(math.atan(a_peak / G)):.1f} deg would move it "
          f"{(x_qs - x0) * 1e3:.1f} mm forward and {(z_qs - z0) * 1e3:.1f} mm up")
    end = args.start + args.duration
    after = t >= end
    if after.sum() < 3:
        return
    # The slosh after the braking ends, about the level liquid's centre of mass (at rest):
    # its extreme between successive zero crossings (a half wave each), and the period.
    swing = com[after] - rest
    crossings = zero_crossings(t[after], swing)
    print(f"  rebound after t = {end:g} s: zero crossings of the centre of mass (from rest) at "
          f"{', '.join(f'{c:.2f}' for c in crossings)} s")
    edges = np.concatenate([[end], crossings, [t[-1]]])
    for a, b in zip(edges, edges[1:]):
        w = (t[after] >= a) & (t[after] <= b)
        i = np.abs(swing[w]).argmax()
        print(f"    {a:.2f} .. {b:.2f} s: extreme {swing[w][i] * 1e3:+.1f} mm at t = {t[after][w][i]:.2f} s")
    if len(crossings) >= 3:
        periods = 2.0 * np.diff(crossings)
        print(f"    period from successive crossings (2 x half periods) {', '.join(f'{p:.2f}' for p in periods)} s")
    elif len(crossings) == 2:
        print(f"    period from one half period {2.0 * (crossings[1] - crossings[0]):.2f} s")
    force = result["wrench.f[1]"][after]
    print(f"    longitudinal force after the braking {force.min() / 1e3:+.2f} .. {force.max() / 1e3:+.2f} kN")
    mean_depth = math.pi * RADIUS / 4.0  # the half circle's area over its width 2R
    print(f"    rectangular-basin first mode (L = {LENGTH} m): period {first_mode_period(RADIUS):.2f} s "
          f"at depth h = R = {RADIUS} m, {first_mode_period(mean_depth):.2f} s at the mean depth "
          f"pi R / 4 = {mean_depth:.3f} m")


def slow_seconds(walls):
    """Prints the wall time [s] each simulated second took (where the run is slow)."""
    if len(walls) < 2:
        return
    t, wall = np.array(walls).T
    edges = np.arange(0.0, t[-1] + 1.0 - 1e-9, 1.0)
    at = np.interp(edges, np.concatenate([[0.0], t]), np.concatenate([[0.0], wall]))
    print("  wall time per simulated second: " + ", ".join(
        f"{a:g}-{b:g} s {w:.0f}" for a, b, w in zip(edges, edges[1:], np.diff(at))))


def plot(path, rigid, ancf, args, a):
    """The longitudinal centre of mass and the longitudinal, vertical and pitch wrench of
    the ANCF liquid beside the rigid one, with the quasi-static surge."""
    panels = [("wrench.f[1]", 1e-3, "longitudinal force on the tank [kN]"),
              ("wrench.t[2]", 1e-3, "pitch torque on the tank [kN m]"),
              ("wrench.f[3]", 1e-3, "vertical force on the tank [kN]")]
    fig, ax = plot_beside(rigid, ancf, panels, (1, 3),
                          f"Truck tank, half full, braking {args.from_mph:g} to {args.to_mph:g} mph in "
                          f"{args.duration:g} s from t = {args.start:g} s (prescribed motion)")
    x0, z0 = quasi_static_com(0.0)
    shift = np.array([quasi_static_com(d) for d in -a]) - [x0, z0]
    t = rigid["time"]
    ax[1, 1].plot(t, shift[:, 0] * 100, "r:", label="x, free surface at atan(a/g)")
    ax[1, 1].plot(t, shift[:, 1] * 100, "b:", label="z, free surface at atan(a/g)")
    ax[1, 1].legend(fontsize="small")
    save(fig, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default="target/fmu/fluid.fmu")
    parser.add_argument("--out", default="out/braking_rigid.csv")
    parser.add_argument("--from-mph", type=float, default=55.0)
    parser.add_argument("--to-mph", type=float, default=20.0)
    parser.add_argument("--start", type=float, default=1.0, help="braking starts [s]")
    parser.add_argument("--duration", type=float, default=5.0, help="braking time [s]")
    parser.add_argument("--stop", type=float, default=12.0, help="end of the run [s]")
    parser.add_argument("--step", type=float, default=0.01, help="communication step [s]")
    parser.add_argument("--fidelity", choices=["rigid", "ancf"], default="rigid")
    parser.add_argument("--solver-step", type=float, default=0.01, help="ancf internal step [s]")
    parser.add_argument("--contact-stiffness", type=float,
                        help="ancf: the wall's penalty stiffness K [Pa/m^1.5] (default: the FMU's)")
    parser.add_argument("--fill", type=float, default=0.5, help="liquid depth over tank height")
    parser.add_argument("--friction", type=float, help=FRICTION_HELP)
    parser.add_argument("--plot", help="with --fidelity ancf: write a PNG of ancf beside rigid")
    args = parser.parse_args()
    if args.fidelity == "ancf" and args.out == parser.get_default("out"):
        args.out = "out/braking_ancf.csv"

    v0, v1 = args.from_mph * MPH, args.to_mph * MPH
    t = np.arange(0.0, args.stop + args.step / 2, args.step / 10)
    motion = signal(t, braking(t, v0, v1, args.start, args.duration))
    outputs = WRENCH + ["liquid.com[1]", "liquid.com[2]", "liquid.com[3]"]
    extra = liquid_start(args)
    if args.fidelity == "ancf":
        outputs += OBSERVABLES
        if args.contact_stiffness is not None:
            extra["contact.stiffness"] = args.contact_stiffness
    result, failure, wall, progress = simulate(args.fmu, args.fidelity, motion, outputs, args.stop,
                                               args.step, args.solver_step, extra)
    out = pathlib.Path(args.out)
    mass = -result["wrench.f[3]"][0] / G
    a_peak = (v0 - v1) * math.pi / (2.0 * args.duration)
    report_run(f"braking {args.from_mph:g} -> {args.to_mph:g} mph in {args.duration:g} s from "
               f"t = {args.start:g} s", out, result, wall, args, failure)
    slow_seconds(progress.walls)
    force = result["wrench.f[1]"]
    k = force.argmax()
    print(f"  liquid mass {mass:.1f} kg; peak longitudinal force on the tank {force[k] / 1e3:.2f} kN "
          f"(t = {result['time'][k]:.2f} s; m a_peak = {mass * a_peak / 1e3:.2f} kN at "
          f"a_peak = {a_peak:.3f} m/s2, t = {args.start + args.duration / 2:g} s)")
    # The contact impacts put spikes of a step or two on the force (on top of the impact
    # pulse of the liquid reaching the front end): its mean over 0.1 s.
    n = max(1, round(0.1 / args.step))
    mean = np.convolve(force, np.ones(n) / n, mode="same")
    k = mean.argmax()
    print(f"  its mean over 0.1 s peaks at {mean[k] / 1e3:.2f} kN (t = {result['time'][k]:.2f} s)")
    fz, ty = result["wrench.f[3]"], result["wrench.t[2]"]
    print(f"  vertical force {fz.min() / 1e3:.2f} .. {fz.max() / 1e3:.2f} kN (weight {mass * G / 1e3:.2f} kN); "
          f"pitch torque {ty.min() / 1e3:.2f} .. {ty.max() / 1e3:.2f} kN.m")
    if args.fidelity == "ancf":
        summary(result, args, a_peak)
        health(result)
    print(f"  wrote {out} ({len(result)} rows)")
    if args.plot:
        rigid, *_ = simulate(args.fmu, "rigid", motion, outputs, args.stop, args.step,
                             start_values={"fill": args.fill})
        a = braking(rigid["time"], v0, v1, args.start, args.duration)["tank.a[1]"]
        plot(args.plot, rigid, result, args, a)
    return 0 if failure is None else 1


if __name__ == "__main__":
    sys.exit(main())
