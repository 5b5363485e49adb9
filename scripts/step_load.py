#!/usr/bin/env python3
"""A hard case for the continuum liquid: the half-full truck tank (fluid.fmu alone, the
thesis's 48-element ANCF mesh, or its 112-element ANCF/FFR mesh) hit by a sudden
acceleration of G g at t = 0.5 s, lateral (axis y) or longitudinal (axis x, a braking
tank decelerates: G < 0), and held there, in fmpy. Prints the range and the end value
of the wrench, the centre of mass, the smallest det J, the volume error and the kinetic
energy.

    .venv/bin/python scripts/step_load.py [G] [STOP] [AXIS] [FIDELITY] [FRICTION]
        (defaults 1.0, 3.0 s, y, ancf, the FMU's contact.friction (0); FIDELITY ancf or
        ancf-ffr; FRICTION 0.5 is the thesis's Coulomb wall)
"""
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from lane_change import simulate  # noqa: E402

g = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
stop = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
axis = sys.argv[3] if len(sys.argv) > 3 else "y"
fidelity = sys.argv[4] if len(sys.argv) > 4 else "ancf"
friction = {"contact.friction": float(sys.argv[5])} if len(sys.argv) > 5 else {}
# Each fidelity's thesis mesh (Sec. 2.9, 4.6.2).
MESHES = {"ancf": (6, 4, 2), "ancf-ffr": (14, 4, 2)}
if fidelity not in MESHES:
    sys.exit(f"FIDELITY must be one of {sorted(MESHES)}, not {fidelity!r}")
mesh = MESHES[fidelity]
k = {"x": 1, "y": 2}[axis]
t = np.array([0.0, 0.5 - 1e-9, 0.5, stop])
a = np.array([0.0, 0.0, g * 9.81, g * 9.81])
sig = np.array(list(zip(t, a)), dtype=[("time", float), (f"tank.a[{k}]", float)])
outputs = [f"wrench.f[{k}]", "wrench.f[3]", f"liquid.com[{k}]", "liquid.com[3]", "liquid.min_det_j",
           "liquid.volume_error", "liquid.kinetic_energy"]
r, failure, wall, _ = simulate("target/fmu/fluid.fmu", fidelity, sig, outputs, stop, 0.01,
                               start_values={"mesh.n[1]": mesh[0], "mesh.n[2]": mesh[1],
                                             "mesh.n[3]": mesh[2], **friction})
print(f"{fidelity}: {g} g step along {axis} at 0.5 s, {r['time'][-1]:g} of {stop} s in {wall:.0f} s "
      f"of wall time")
if failure is not None:
    print(f"  FAILED after t = {r['time'][-1]:g} s: {failure}")
for n in outputs:
    print(f"  {n}: {r[n].min():.6g} .. {r[n].max():.6g}, at the end {r[n][-1]:.6g}")
sys.exit(0 if failure is None else 1)
