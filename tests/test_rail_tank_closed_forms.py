"""fluid.fmu's quasi-static liquid in the rail tank car's tank (the railcar scenes'
ellipsoidal tank, half full) against the closed forms of scripts/railcar_liquid.py, an
independent computation of the same geometry (Gauss quadrature of circular segments
along the tank): the rest depth of the liquid's centre below the axis, the lateral shift
d sin(phi) of a tank of revolution, and the longitudinal shift of the plane surface under
a forward acceleration (docs/railcar.md, "The liquid against its closed forms")."""

import math
import sys

import pytest

from harness import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import railcar_liquid as closed  # noqa: E402

RAIL_TANK = {
    "fidelity": 4,  # quasi-static
    "tank.shape": 2,  # ellipsoidal
    "tank.radius": closed.RADIUS,
    "tank.length": closed.LENGTH,
    "tank.head_length": closed.HEAD,
    "fill": 0.5,
}
COM = ["liquid.com[1]", "liquid.com[2]", "liquid.com[3]"]


def com_under(new_slave, acceleration):
    """The quasi-static liquid's centre of mass (tank frame) in the level tank whose
    origin accelerates by `acceleration` (world = tank axes)."""
    inputs = {f"tank.a[{i + 1}]": a for i, a in enumerate(acceleration)}
    return new_slave().initialize(parameters=RAIL_TANK, inputs=inputs).get(COM)


def test_rest_depth(new_slave):
    x, y, z = com_under(new_slave, (0.0, 0.0, 0.0))
    # measured: 4.2e-14 m apart; x 3.1e-17 m, y 0
    assert -z == pytest.approx(closed.rest_depth(0.5), abs=1e-13)
    assert abs(x) < 1e-15 and abs(y) < 1e-15


@pytest.mark.parametrize("lateral", [0.55, 2.05])  # the unbalanced accelerations at 90 and 140 km/h
def test_lateral_shift_on_the_circle(new_slave, lateral):
    x, y, z = com_under(new_slave, (0.0, lateral, 0.0))
    phi = math.atan2(lateral, closed.G)
    d = closed.rest_depth(0.5)
    # the liquid moves against the acceleration, on a circle of radius d about the axis
    assert y == pytest.approx(-d * math.sin(phi), rel=TOL_LATERAL)
    assert z == pytest.approx(-d * math.cos(phi), rel=TOL_LATERAL)


def test_longitudinal_shift_under_traction(new_slave):
    """The costly one: fluid.fmu's quasi-static solve of the surface tilted along the
    tank with ellipsoidal heads, at initialization: 4.6 s of CPU for the whole pytest run
    of this test (76 s of wall time at a load average of 28 on this 2-core machine)."""
    x, y, z = com_under(new_slave, (0.3, 0.0, 0.0))
    assert x == pytest.approx(closed.longitudinal_shift(0.5, 0.3), rel=TOL_LONGITUDINAL)


TOL_LATERAL = 1e-13  # measured: 7.9e-14 at both accelerations
TOL_LONGITUDINAL = 1e-7  # measured: 3.6e-8 (the FMU's plane-cut solve and this quadrature)
