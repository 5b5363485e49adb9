#!/usr/bin/env python3
"""A hard case for the ANCF liquid: the half-full truck tank (fluid.fmu alone, the
thesis's 48-element mesh) hit by a sudden acceleration of G g at t = 0.5 s, lateral
(axis y) or longitudinal (axis x, a braking tank decelerates: G < 0), and held there,
in fmpy. Prints the range and the end value of the wrench, the centre of mass, the
smallest det J, the volume error and the kinetic energy.

    .venv/bin/python scripts/step_load.py [G] [STOP] [AXIS]   (defaults 1.0, 3.0 s, y)
"""
import sys
import time

import numpy as np
from fmpy import simulate_fmu

g = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
stop = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
axis = sys.argv[3] if len(sys.argv) > 3 else "y"
k = {"x": 1, "y": 2}[axis]
t = np.array([0.0, 0.5 - 1e-9, 0.5, stop])
a = np.array([0.0, 0.0, g * 9.81, g * 9.81])
sig = np.array(list(zip(t, a)), dtype=[("time", float), (f"tank.a[{k}]", float)])
outputs = [f"wrench.f[{k}]", "wrench.f[3]", f"liquid.com[{k}]", "liquid.com[3]", "liquid.min_det_j",
           "liquid.volume_error", "liquid.kinetic_energy"]
t0 = time.time()
r = simulate_fmu("target/fmu/fluid.fmu", stop_time=stop, output_interval=0.01, input=sig,
                 output=outputs, start_values={"fidelity": 2, "mesh.n[1]": 6, "mesh.n[2]": 4,
                                               "mesh.n[3]": 2, "solver.step": 0.01})
print(f"{g} g step along {axis} at 0.5 s, {stop} s in {time.time() - t0:.0f} s of wall time")
for n in outputs:
    print(f"  {n}: {r[n].min():.6g} .. {r[n].max():.6g}, at the end {r[n][-1]:.6g}")
