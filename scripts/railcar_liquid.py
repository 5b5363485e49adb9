#!/usr/bin/env python3
"""The liquid checks of issue 22 on the rail tank car (docs/railcar.md, "The liquid against
its closed forms"): the CSVs of `master run` on the railcar scenes against closed forms
of the tank's geometry, printed, and with --plot drawn.

    .venv/bin/python scripts/railcar_liquid.py lateral CSV [CSV ...] [--speed V] [--plot PNG]
    .venv/bin/python scripts/railcar_liquid.py traction CSV [CSV ...] [--plot PNG]
    .venv/bin/python scripts/railcar_liquid.py braking CSV [CSV ...] [--plot PNG]
    .venv/bin/python scripts/railcar_liquid.py overturning RESULTS.csv [RESULTS.csv ...]

The tank is fluid.fmu's `ellipsoidal` shape with TankShape::rail_car's dimensions (the
scenes'): a cylinder of radius R and length L with 2:1 ellipsoidal heads of length R/2,
a body of revolution about its x axis.

- lateral (a constant-speed curve, scenes/railcar_long_curve_liquid.toml): in a tank of
  revolution a free surface normal to the effective gravity is the rest surface turned
  about the axis, so the liquid's centre of mass turns on a circle of radius d (its
  depth below the axis at rest): y = d sin(phi) with tan(phi) the effective gravity's
  lateral over its normal component. Two closed forms: phi from the unbalanced
  acceleration of the track (V^2/R cos(theta) - g sin(theta) over g cos(theta) +
  V^2/R sin(theta), theta = asin(h/G) the bank), and phi from the tank's own motion
  (car[1].tank.q, .a: the track's plus the car body's roll on its suspension).
- traction (scenes/railcar_traction_liquid.toml): the free surface tilted by
  atan(a/g) about the tank's y axis, the liquid's volume kept: the centre of mass's
  longitudinal shift by quadrature of circular segments along the tank (exact for a
  plane surface), and the cylinder's small-tilt formula alpha L^2 w / (12 A) beside it.
- braking (scenes/railcar_braking_*.toml): the coupler force of each run, its peak and
  its mean over the braking, side by side.
- overturning (the results.csv of sweeps/railcar_curving_speed.toml and
  railcar_fill_unloading.toml): the inner wheel's steady unloading against tan(phi) of
  the track's unbalanced acceleration, its slope fitted per fidelity and fill, and the
  speed at which it would reach 1 (lift-off, the onset of overturning) by that slope,
  beside the rigid car's closed form h/b tan(phi) (the liquid frozen at its centre of
  mass, or, quasi-static, at the tank's axis: in a tank of circular section the liquid's
  lateral load acts as if its mass sat on the axis).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys

import numpy as np

G = 9.81  # m/s2: railcar.fmu's and the scenes' fluid.fmu gravity
RADIUS = 1.2546499808182096  # m, TankShape::rail_car (the scenes' tank.radius)
LENGTH = 10.64535001918179  # m, the cylinder between the heads (tank.length)
HEAD = RADIUS / 2  # m, 2:1 heads (tank.head_length)
CURVE_RADIUS = 5729.58 * 0.3048 / 3  # m, the 3 degree curve (arc definition)
SUPERELEVATION = 3 * 0.0254  # m, Table 3.1's 3 in
GAUGE = 1.435  # m, railcar.fmu's (docs/railcar.md: G1)
TRUCKS = {"lead": (1, 2), "rear": (3, 4)}
# The car without its liquid (docs/railcar.md, parameters): mass [kg] and centre-of-mass
# height above the rails [m] of the body, the two trucks and the four wheelsets.
CAR_PARTS = [(15000.0, 2.10), (2 * 1200.0, 0.55), (4 * 1745.0, 0.457)]
TANK_AXIS = 2.20  # m above the rails
HALF_CONTACT = 0.74556  # m, b0: half the distance between the two wheels' contact points
WATER = 1000.0  # kg/m3


def read(path: str) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


def column(run: dict, suffix: str) -> np.ndarray:
    """The column whose name ends with `suffix` (scenes name the instances differently)."""
    hits = [k for k in run if k.endswith(suffix)]
    if len(hits) != 1:
        raise KeyError(f"{suffix!r}: {len(hits)} columns match")
    return run[hits[0]]


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path: str):
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


# --- the tank's geometry -----------------------------------------------------------------


def section_radius(x: np.ndarray) -> np.ndarray:
    """The tank's radius at x (0 at the middle)."""
    beyond = np.clip((np.abs(x) - LENGTH / 2) / HEAD, 0.0, 1.0)
    return RADIUS * np.sqrt(1.0 - beyond**2)


def segment_area(r: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Area of a circle of radius r (centre 0) below the height z."""
    c = np.clip(z / np.maximum(r, 1e-300), -1.0, 1.0)
    theta = 2.0 * np.arccos(-c)
    return 0.5 * r**2 * (theta - np.sin(theta))


def gauss_x(n: int = 200) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre points and weights over the tank's length, head, cylinder, head."""
    u, w = np.polynomial.legendre.leggauss(n)
    ends = [-LENGTH / 2 - HEAD, -LENGTH / 2, LENGTH / 2, LENGTH / 2 + HEAD]
    xs, ws = [], []
    for a, b in zip(ends, ends[1:]):
        xs.append(0.5 * (b - a) * u + 0.5 * (a + b))
        ws.append(0.5 * (b - a) * w)
    return np.concatenate(xs), np.concatenate(ws)


def liquid_below(level: float, slope: float) -> tuple[float, float]:
    """Volume and centre of mass x of the liquid below the plane z = level + slope x."""
    x, w = gauss_x()
    area = segment_area(section_radius(x), level + slope * x)
    volume = float(np.sum(w * area))
    return volume, float(np.sum(w * area * x)) / volume


def rest_volume(fill: float) -> float:
    return liquid_below(RADIUS * (2 * fill - 1), 0.0)[0]


def longitudinal_shift(fill: float, acceleration: float) -> float:
    """The centre of mass's x of the liquid (volume at `fill` at rest) whose surface is
    normal to the effective gravity under a forward acceleration (surface rising aft)."""
    volume, slope = rest_volume(fill), -acceleration / G
    lo, hi = -2 * RADIUS, 2 * RADIUS
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if liquid_below(mid, slope)[0] < volume else (lo, mid)
    return liquid_below(0.5 * (lo + hi), slope)[1]


def cylinder_shift(fill: float, acceleration: float) -> float:
    """The long cylinder's small-tilt shift: -alpha L^2 w / (12 A) (wedge moment)."""
    z = RADIUS * (2 * fill - 1)
    width = 2 * math.sqrt(RADIUS**2 - z**2)
    area = float(segment_area(np.array(RADIUS), np.array(z)))
    return -math.atan(acceleration / G) * LENGTH**2 * width / (12 * area)


# --- runs --------------------------------------------------------------------------------


def rotate_to_body(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v (rows, world) in the frame of the unit quaternions q (rows, w x y z): R(q)^T v."""
    w, u = q[:, :1], q[:, 1:]
    t = 2.0 * np.cross(u, v)
    return v - w * t + np.cross(u, t)  # the inverse rotation (conjugate quaternion)


def effective_gravity_body(run: dict) -> np.ndarray:
    q = np.stack([column(run, f"car[1].tank.q[{i}]") for i in range(1, 5)], axis=1)
    a = np.stack([column(run, f"car[1].tank.a[{i}]") for i in range(1, 4)], axis=1)
    return rotate_to_body(q, np.array([0.0, 0.0, -G]) - a)


def track_angle(speed: float) -> float:
    """The effective gravity's angle from the banked track's normal on the curve's body."""
    bank = math.asin(SUPERELEVATION / GAUGE)
    centripetal = speed**2 / CURVE_RADIUS
    lateral = centripetal * math.cos(bank) - G * math.sin(bank)
    normal = G * math.cos(bank) + centripetal * math.sin(bank)
    return math.atan2(lateral, normal)


def settle_time(t: np.ndarray, y: np.ndarray, target: float, band: float) -> float:
    """The first time after which y stays within band |target| of target (nan: never)."""
    outside = np.nonzero(np.abs(y - target) > band * abs(target))[0]
    if len(outside) == 0:
        return float(t[0])
    return float(t[outside[-1] + 1]) if outside[-1] + 1 < len(t) else math.nan


def lateral(paths: list[str], speed: float | None, steady: float, plot: str | None):
    rows = []
    for path in paths:
        run = read(path)
        t, y = run["time"], column(run, "liquid.com[2]")
        z = column(run, "liquid.com[3]")
        d = math.hypot(y[0], z[0])  # the depth of the centre below the axis, at rest on the tangent
        g_body = effective_gravity_body(run)
        phi_body = np.arctan2(g_body[:, 1], -g_body[:, 2])
        v = speed if speed is not None else float(np.median(column(run, "car[1].speed")))
        # On a left curve the outward side is -y: the liquid moves to -y above balance.
        y_track = -d * math.sin(track_angle(v))
        y_body = d * np.sin(phi_body)
        tail = t >= t[-1] - steady
        mean, body_mean = float(np.mean(y[tail])), float(np.mean(y_body[tail]))
        roll = float(np.mean(phi_body[tail])) + track_angle(v)
        print(f"{path}: V = {v * 3.6:.1f} km/h, d = {d:.5f} m, last {steady:g} s:")
        print(f"  liquid.com[2] {mean * 1e3:+.3f} mm (min {y[tail].min() * 1e3:+.3f}, "
              f"max {y[tail].max() * 1e3:+.3f})")
        print(f"  closed form, track's unbalanced acceleration (phi = {math.degrees(track_angle(v)):.3f} deg): "
              f"{y_track * 1e3:+.3f} mm, ratio {mean / y_track:.4f}")
        print(f"  closed form, the tank's own motion: {body_mean * 1e3:+.3f} mm, ratio {mean / body_mean:.4f}"
              f" (the body's roll adds {math.degrees(-roll):+.3f} deg)")
        for band in (0.1, 0.05):
            print(f"  within {band:.0%} from t = {settle_time(t, y, y_track, band):.2f} s of the track's closed form,"
                  f" from t = {settle_time(t, y, body_mean, band):.2f} s of the tank's motion's (its mean above)")
        rows.append((path, t, y, y_body, y_track))
    if plot:
        plt = pyplot()
        fig, ax = plt.subplots(figsize=(7, 4))
        for path, t, y, y_body, y_track in rows:
            label = path.rsplit("/", 1)[-1].removesuffix(".csv")
            ax.plot(t, y * 1e3, label=f"{label}: liquid.com[2]")
        path, t, y, y_body, y_track = rows[0]
        ax.plot(t, y_body * 1e3, "k:", label="closed form, the tank's motion")
        ax.axhline(y_track * 1e3, color="k", ls="--", lw=0.8, label="closed form, the track's unbalanced acceleration")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("lateral centre of mass in the tank [mm]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        save(fig, plot)


def truck_loads(run: dict) -> dict[str, np.ndarray]:
    return {name: sum(column(run, f"car[1].wheelset[{k}].wheel[{j}].vertical") for k in sets for j in (1, 2))
            for name, sets in TRUCKS.items()}


def traction(paths: list[str], acceleration: float, plot: str | None):
    closed = longitudinal_shift(0.5, acceleration)
    print(f"closed form, fill 0.5, {acceleration} m/s2: centre of mass x {closed * 1e3:+.2f} mm "
          f"(the cylinder's small-tilt formula without the heads: {cylinder_shift(0.5, acceleration) * 1e3:+.2f} mm)")
    rows = []
    for path in paths:
        run = read(path)
        t, x = run["time"], column(run, "liquid.com[1]")  # the tank's middle is the rest position
        speed = column(run, "car[1].speed")
        t_end = float(t[np.argmax(speed >= 0.999 * speed.max())])  # the end of the acceleration
        accelerating = (t > 2.0) & (t < t_end - 0.5)
        # The car body pitches nose up on its suspension under traction (the rear truck
        # loaded): the tank's pitch, from its quaternion's y part (roll and yaw are nil on
        # tangent track), adds to the surface's tilt against the tank.
        pitch = float(np.mean(-2.0 * np.arcsin(column(run, "car[1].tank.q[3]")[accelerating])))
        own = longitudinal_shift(0.5, G * math.tan(math.atan(acceleration / G) + pitch))
        i_peak = int(np.argmax(np.abs(x)))
        mean = float(np.mean(x[accelerating]))
        print(f"{path}: while accelerating (2 s to {t_end - 0.5:.2f} s) {mean * 1e3:+.2f} mm: "
              f"{mean / closed:.4f} of the closed form, {mean / own:.4f} of it with the tank's pitch "
              f"({pitch * 1e3:+.3f} mrad nose up: {own * 1e3:+.2f} mm)")
        print(f"  peak {x[i_peak] * 1e3:+.1f} mm at t = {t[i_peak]:.2f} s; peak while accelerating "
              f"{x[t < t_end].min() * 1e3:+.1f} mm at t = {t[np.argmin(np.where(t < t_end, x, np.inf))]:.2f} s; "
              f"last {x[-1] * 1e3:+.1f} mm")
        loads = truck_loads(run)
        lead, rear = loads["lead"], loads["rear"]
        split = (lead - rear) / (lead + rear)
        print(f"  lead truck {np.mean(lead[accelerating]) / 1e3:.3f} kN, rear {np.mean(rear[accelerating]) / 1e3:.3f} kN "
              f"while accelerating ((lead - rear) / sum {np.mean(split[accelerating]):+.5f}); "
              f"after ({t_end + 5:.1f} s on) {np.mean(lead[t > t_end + 5]) / 1e3:.3f} / {np.mean(rear[t > t_end + 5]) / 1e3:.3f} kN")
        rows.append((path, t, x, split))
    if plot:
        plt = pyplot()
        fig, (ax, bx) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        for path, t, x, split in rows:
            label = path.rsplit("/", 1)[-1].removesuffix(".csv")
            ax.plot(t, x * 1e3, label=label)
            bx.plot(t, split * 100, label=label)
        ax.axhline(closed * 1e3, color="k", ls="--", lw=0.8, label="closed form (quasi-static, the tank's geometry)")
        ax.set_ylabel("liquid.com[1] [mm]")
        bx.set_ylabel("(lead - rear) truck load [% of total]")
        bx.set_xlabel("time [s]")
        for a in (ax, bx):
            a.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        save(fig, plot)


def braking(paths: list[str], plot: str | None):
    rows = []
    for path in paths:
        run = read(path)
        t, f = run["time"], column(run, "coupler.force")
        braking_ = column(run, "car[1].speed") > 5.0 / 3.6 + 0.05
        print(f"{path}: coupler force peak {f[np.argmax(np.abs(f))] / 1e3:+.3f} kN at t = {t[np.argmax(np.abs(f))]:.2f} s,"
              f" mean {np.mean(f[braking_]) / 1e3:+.3f} kN, rms {math.sqrt(np.mean(f[braking_] ** 2)) / 1e3:.3f} kN"
              f" while braking; 5 km/h at t = {t[np.argmax(~braking_ & (t > 2))]:.2f} s")
        rows.append((path, t, f))
    if plot:
        plt = pyplot()
        fig, ax = plt.subplots(figsize=(7, 4))
        for path, t, f in rows:
            ax.plot(t, f / 1e3, label=path.rsplit("/", 1)[-1].removesuffix(".csv"))
        ax.set_xlabel("time [s]")
        ax.set_ylabel("coupler force, tension + [kN]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        save(fig, plot)


def rest_depth(fill: float) -> float:
    """The liquid's centre of mass below the tank's axis at rest: per section the moment
    of a circle's part below z about its centre, -(2/3)(r^2 - z^2)^(3/2)."""
    x, w = gauss_x()
    r, z = section_radius(x), RADIUS * (2 * fill - 1)
    moment = -(2.0 / 3.0) * np.clip(r**2 - z**2, 0.0, None) ** 1.5
    return float(-np.sum(w * moment) / np.sum(w * segment_area(r, z)))


def closed_overturning(fill: float) -> dict:
    """The rigid car's unloading slope h/b and overturning speed, liquid frozen or at the axis."""
    mass = WATER * rest_volume(fill)
    depth = rest_depth(fill)
    parts_m = sum(m for m, _ in CAR_PARTS)
    parts_mh = sum(m * h for m, h in CAR_PARTS)
    bank = math.asin(SUPERELEVATION / GAUGE)
    out = {"mass": mass, "depth": depth}
    for name, height in (("rigid", TANK_AXIS - depth), ("quasi-static", TANK_AXIS)):
        h = (parts_mh + mass * height) / (parts_m + mass)
        phi = math.atan(HALF_CONTACT / h)
        out[name] = (h / HALF_CONTACT, math.sqrt(G * CURVE_RADIUS * math.tan(phi + bank)))
    return out


def overturning(paths: list[str]):
    inner = "train.car[1].wheelset[1].wheel[1].unloading"
    groups: dict[tuple, list] = {}
    for path in paths:
        with open(path, newline="") as f:
            rows = {r["key"]: r for r in csv.DictReader(f)}  # a rerun's row replaces the earlier one
        for r in rows.values():
            if r["status"] != "ok":
                continue
            speed = float(r.get("train.maneuver.speed") or 38.888888888888886)
            fill = float(r.get("fluid.fill") or 0.5)
            groups.setdefault((r["fluid.fidelity"], fill), []).append((math.tan(track_angle(speed)), float(r[inner]), speed))
    for (fidelity, fill), points in sorted(groups.items()):
        points.sort()
        closed = closed_overturning(fill)
        k_closed, v_closed = closed[fidelity if fidelity in closed else "rigid"]
        line = f"{fidelity:>12} fill {fill:.2f} (liquid {closed['mass']:.0f} kg, d {closed['depth']:.4f} m):"
        line += " ".join(f" {v * 3.6:.0f} km/h {u:+.4f}" for _, u, v in points)
        fit = [(t, u) for t, u, _ in points if t > 0.02]  # above the balance speed
        if len(fit) >= 2:
            t, u = np.array(fit).T
            slope, offset = np.polyfit(t, u, 1)
            tan_phi = (1 - offset) / slope
            v = math.sqrt(G * CURVE_RADIUS * math.tan(math.atan(tan_phi) + math.asin(SUPERELEVATION / GAUGE)))
            line += f"\n{'':>14}slope {slope:.3f} (closed form h/b {k_closed:.3f}), lift-off at tan(phi) {tan_phi:.3f}: {v * 3.6:.0f} km/h"
        elif len(fit) == 1:
            t, u = fit[0]
            slope = u / t
            tan_phi = 1 / slope
            v = math.sqrt(G * CURVE_RADIUS * math.tan(math.atan(tan_phi) + math.asin(SUPERELEVATION / GAUGE)))
            line += f"\n{'':>14}u/tan(phi) {slope:.3f} (closed form h/b {k_closed:.3f}), lift-off by it at {v * 3.6:.0f} km/h"
        line += f"; closed form lift-off {v_closed * 3.6:.0f} km/h"
        print(line)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("check", choices=["lateral", "traction", "braking", "overturning"])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--speed", type=float, help="lateral: the speed [m/s] (default: the run's median)")
    ap.add_argument("--steady", type=float, default=3.0, help="lateral: the steady window at the end [s]")
    ap.add_argument("--acceleration", type=float, default=0.3, help="traction: [m/s2]")
    ap.add_argument("--plot", help="a PNG")
    args = ap.parse_args()
    if args.check == "lateral":
        lateral(args.csv, args.speed, args.steady, args.plot)
    elif args.check == "traction":
        traction(args.csv, args.acceleration, args.plot)
    elif args.check == "braking":
        braking(args.csv, args.plot)
    else:
        overturning(args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
