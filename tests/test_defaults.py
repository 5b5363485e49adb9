"""Loading an FMU and changing one switch gives the product's real model: each fidelity
of fluid.fmu and each vehicle of vehicle.fmu runs with only that parameter set.

Before, `fidelity = ancf` (and ancf-ffr) failed at initialization on the defaults
("tank mesh: counts [4, 1, 2] below (1, 2, 1)": the default tank was the truck's
cylinder, the default mesh a box's), and vehicle.fmu's default vehicle was the
spring-tank test rig. Now mesh.n = 0 (the default) is the thesis's mesh of the tank
(fmu-fluid/src/mesh_defaults.rs) and vehicle.fmu's default is the truck."""


import fmpy
import numpy as np
import pytest

from harness import FMU_PATH, VEHICLE_FMU_PATH

FIDELITY = {"rigid": 1, "ancf": 2, "ancf-ffr": 3, "quasi-static": 4, "pendulum": 5}
VEHICLE = {"spring_tank": 1, "truck": 2}


@pytest.mark.parametrize("fidelity", FIDELITY)
def test_each_fidelity_runs_on_the_defaults(fidelity):
    """At rest, 50 ms: the liquid carries its weight (the continuum ones to 1e-4, their
    contact penetration: measured 6.6e-5 for both on the truck's half-full tank) and
    keeps its elements whole."""
    res = fmpy.simulate_fmu(str(FMU_PATH), start_values={"fidelity": FIDELITY[fidelity]},
                            stop_time=0.05, output_interval=0.01,
                            output=["wrench.f[3]", "liquid.mass", "liquid.min_det_j"])
    weight = res["liquid.mass"][-1] * 9.81
    assert abs(weight - 53608.84) < 0.01  # the half-full truck tank of water
    err = np.abs(res["wrench.f[3]"] / weight + 1.0).max()
    assert err < (1e-15 if fidelity == "rigid" else 1e-4), err
    assert res["liquid.min_det_j"].min() > 0.9


@pytest.mark.parametrize("fidelity", ["ancf", "ancf-ffr"])
@pytest.mark.parametrize("shape", ["ellipsoidal", "box"])
def test_each_tank_shape_runs_on_its_default_mesh(fidelity, shape):
    """The other tanks with only the shape changed (the truck's radius and length, 0.6 m
    heads; a 1 m cube): the weight over 50 ms (measured: ellipsoidal 7.5e-4 for both,
    the heads' contact; the box 2.9e-12 and 1.7e-11, walls exact)."""
    start = {"fidelity": FIDELITY[fidelity], "tank.shape": {"ellipsoidal": 2, "box": 3}[shape]}
    res = fmpy.simulate_fmu(str(FMU_PATH), start_values=start, stop_time=0.05, output_interval=0.01,
                            output=["wrench.f[3]", "liquid.mass", "liquid.min_det_j"])
    err = np.abs(res["wrench.f[3]"] / (res["liquid.mass"] * 9.81) + 1.0).max()
    print(f"{shape} {fidelity}: weight error {err:.1e}")
    assert err < (1e-3 if shape == "ellipsoidal" else 5e-11), err
    assert res["liquid.min_det_j"].min() > 0.8


def test_the_mesh_default_is_the_thesis_mesh_of_the_tank():
    """mesh.n = 0 on each axis is the default's count there; a count given is kept (here
    2 across: the cylinder needs 2, the error names the counts)."""
    md = fmpy.read_model_description(str(FMU_PATH))
    starts = {v.name: v.start for v in md.modelVariables if v.name.startswith("mesh.n")}
    assert starts == {"mesh.n[1]": "0", "mesh.n[2]": "0", "mesh.n[3]": "0"}
    with pytest.raises(Exception):
        fmpy.simulate_fmu(str(FMU_PATH), start_values={"fidelity": 2, "mesh.n[2]": 1}, stop_time=0.01)


@pytest.mark.parametrize("vehicle", [None, *VEHICLE])
def test_each_vehicle_runs_on_the_defaults(vehicle):
    """None: nothing set, the truck (at 55 mph: 24.6 m/s after 0.5 s of its lane change);
    the spring tank only when asked for (forced sideways, 25 mm at 0.5 s, never along x)."""
    start = {} if vehicle is None else {"vehicle": VEHICLE[vehicle]}
    res = fmpy.simulate_fmu(str(VEHICLE_FMU_PATH), start_values=start, stop_time=0.5,
                            output_interval=0.01, output=["tank.v[1]", "tank.r[2]"])
    if vehicle == "spring_tank":
        assert np.all(res["tank.v[1]"] == 0.0) and 0.02 < abs(res["tank.r[2]"][-1]) < 0.03
    else:
        assert 24.0 < res["tank.v[1]"][-1] < 25.0, res["tank.v[1]"][-1]
