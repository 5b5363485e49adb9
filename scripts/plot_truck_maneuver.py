#!/usr/bin/env python3
"""The truck's lane change with the rigid and the ANCF liquid side by side (thesis
Figs. 2.20-2.21): tire normal and lateral forces and the liquid's lateral centre of
mass, from the CSVs of

    master run scenes/truck_lane_change_rigid_fluid.toml
    master run scenes/truck_lane_change_ancf.toml

    .venv/bin/python scripts/plot_truck_lane_change.py [--out docs/img/truck_lane_change.png]
"""

import argparse
import pathlib

import matplotlib
import numpy as np
from fmpy.util import read_csv

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rigid", default=str(ROOT / "out" / "truck_lane_change_rigid_fluid.csv"))
    ap.add_argument("--ancf", default=str(ROOT / "out" / "truck_lane_change_ancf.csv"))
    ap.add_argument("--out", default=str(ROOT / "docs" / "img" / "truck_lane_change.png"))
    args = ap.parse_args()
    rigid, ancf = read_csv(args.rigid), read_csv(args.ancf)
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    panels = [
        (ax[0, 0], "vehicle.tire.normal[3]", "F_z, rear left outer tire [kN]"),
        (ax[0, 1], "vehicle.tire.normal[6]", "F_z, rear right outer tire [kN]"),
        (ax[1, 0], "vehicle.tire.lateral[3]", "F_y, rear left outer tire [kN]"),
    ]
    for a, name, label in panels:
        a.plot(rigid["time"], rigid[name] * 1e-3, "k--", label="rigid liquid")
        a.plot(ancf["time"], ancf[name] * 1e-3, "b", label="ANCF liquid (48 elements)")
        a.set_ylabel(label)
        a.grid(True)
    ax[0, 0].legend()
    com = ancf["fluid.liquid.com[2]"]
    ax[1, 1].plot(ancf["time"], (com - com[0]) * 100, "b")
    ax[1, 1].set_ylabel("ANCF liquid: lateral centre of mass [cm]")
    ax[1, 1].grid(True)
    for a in ax[1]:
        a.set_xlabel("time [s]")
    fig.suptitle("Truck lane change, 3.7 m in 4 s at 55 mph, strongly coupled vehicle.fmu + fluid.fmu")
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)
    for name in ("vehicle.tire.normal[3]", "vehicle.tire.normal[6]"):
        print(f"{name}: rigid {rigid[name].min():.0f}..{rigid[name].max():.0f} N, "
              f"ANCF {ancf[name].min():.0f}..{ancf[name].max():.0f} N")
    print(f"ANCF lateral centre of mass {(com - com[0]).min() * 100:.2f}..{(com - com[0]).max() * 100:.2f} cm")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
