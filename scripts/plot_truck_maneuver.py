#!/usr/bin/env python3
"""A truck maneuver with the rigid and the ANCF liquid side by side, from the CSVs of

    master run scenes/truck_<maneuver>_rigid_fluid.toml
    master run scenes/truck_<maneuver>_ancf.toml

- lane_change (thesis Figs. 2.20-2.22): rear outer tire normal forces, a lateral tire
  force, the liquid's lateral centre of mass;
- braking (thesis Figs. 2.15-2.16): front and rear tire normal forces, the speed, the
  liquid's longitudinal centre of mass (the ANCF braking scene is not committed yet:
  the longitudinal slosh against the flat ends made it too slow, 2.7 s in 8 min).

    .venv/bin/python scripts/plot_truck_maneuver.py lane_change [--out docs/img/truck_lane_change.png]
    .venv/bin/python scripts/plot_truck_maneuver.py braking [--out docs/img/truck_braking.png]
"""

import argparse
import pathlib

import matplotlib
from fmpy.util import read_csv

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]

# Per maneuver: three (variable, label) panels drawn for both runs, then the liquid's
# centre-of-mass component of the ANCF run, and the title.
MANEUVERS = {
    "lane_change": (
        [("vehicle.tire.normal[3]", "F_z, rear left outer tire [kN]", 1e-3),
         ("vehicle.tire.normal[6]", "F_z, rear right outer tire [kN]", 1e-3),
         ("vehicle.tire.lateral[3]", "F_y, rear left outer tire [kN]", 1e-3)],
        ("fluid.liquid.com[2]", "ANCF liquid: lateral centre of mass [cm]"),
        "Truck lane change, 3.7 m in 4 s at 55 mph",
    ),
    "braking": (
        [("vehicle.tire.normal[1]", "F_z, front left tire [kN]", 1e-3),
         ("vehicle.tire.normal[7]", "F_z, second drive axle, left outer tire [kN]", 1e-3),
         ("vehicle.vehicle.speed", "speed [m/s]", 1.0)],
        ("fluid.liquid.com[1]", "ANCF liquid: longitudinal centre of mass [cm]"),
        "Truck braking from 55 to 20 mph",
    ),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("maneuver", choices=sorted(MANEUVERS))
    ap.add_argument("--out")
    args = ap.parse_args()
    panels, (com_name, com_label), title = MANEUVERS[args.maneuver]
    rigid = read_csv(str(ROOT / "out" / f"truck_{args.maneuver}_rigid_fluid.csv"))
    ancf = read_csv(str(ROOT / "out" / f"truck_{args.maneuver}_ancf.csv"))
    out = args.out or str(ROOT / "docs" / "img" / f"truck_{args.maneuver}.png")
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for a, (name, label, scale) in zip([ax[0, 0], ax[0, 1], ax[1, 0]], panels):
        a.plot(rigid["time"], rigid[name] * scale, "k--", label="rigid liquid")
        a.plot(ancf["time"], ancf[name] * scale, "b", label="ANCF liquid (48 elements)")
        a.set_ylabel(label)
        a.grid(True)
        print(f"{name}: rigid {rigid[name].min():.5g}..{rigid[name].max():.5g}, "
              f"ANCF {ancf[name].min():.5g}..{ancf[name].max():.5g}")
    ax[0, 0].legend()
    com = ancf[com_name]
    ax[1, 1].plot(ancf["time"], (com - com[0]) * 100, "b")
    ax[1, 1].set_ylabel(com_label)
    ax[1, 1].grid(True)
    for a in ax[1]:
        a.set_xlabel("time [s]")
    fig.suptitle(f"{title}, strongly coupled vehicle.fmu + fluid.fmu")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(f"ANCF {com_name} from rest: {(com - com[0]).min() * 100:.2f}..{(com - com[0]).max() * 100:.2f} cm")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
