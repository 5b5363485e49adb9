"""fmi2GetDirectionalDerivative and fmi2GetRealOutputDerivatives against finite
differences of the Co-Simulation FMU itself: save the FMU state, set perturbed inputs (or
step to a shifted time), fmi2DoStep, read the outputs, restore the state.

Central differences are Richardson-extrapolated, D = (4 D(d/2) - D(d)) / 3, so their
truncation error is O(d^4) and rounding (eps |y| / d, with |y| ~ 5e4 N) dominates."""

import numpy as np
import pytest

from harness import BODY, BODY_WRENCH, COM, IMPULSE, INPUTS, MOTION, Q, R, V, WRENCH

H = 0.01
FILL = 0.62  # not the default, so that nothing sits on a symmetry by accident
# A generic operating point: tilted, spinning, accelerating.
OP = dict(zip(MOTION, [0.9, 0.1, -0.25, 0.3, 0.4, -0.7, 1.1, -3.5, 2.0, 1.2, 0.9, 1.6, -1.3]))
_norm = np.linalg.norm([OP[n] for n in Q])
OP.update({n: OP[n] / _norm for n in Q})
DELTA = 1e-3  # input perturbation [input units]
TAU = 2e-3  # time shift [s]


class Probe:
    """A slave at the operating point (t = H, after one step), and finite differences of
    its outputs taken by stepping from a saved FMU state."""

    def __init__(self, slave):
        self.s = slave
        slave.set(OP)
        slave.fmu.doStep(0.0, H)
        self.state = slave.fmu.getFMUstate()

    def outputs_after_step(self, names, delta=None, h=H, derivatives=()):
        s = self.s
        s.fmu.setFMUstate(self.state)
        s.set({n: OP.get(n, 0.0) + d for n, d in (delta or {}).items()})
        for order, values in derivatives:
            s.fmu.setRealInputDerivatives(s.vr(MOTION), [order] * len(MOTION), values)
        s.fmu.doStep(H, h)
        y = s.get(names)
        s.fmu.setFMUstate(self.state)
        return y

    def fd_column(self, names, known):
        def central(d):
            return (self.outputs_after_step(names, {known: d}) - self.outputs_after_step(names, {known: -d})) / (2 * d)

        return (4 * central(DELTA / 2) - central(DELTA)) / 3

    def fd_jacobian(self, names, knowns):
        return np.column_stack([self.fd_column(names, k) for k in knowns])

    def jacobian(self, names, knowns):
        """Column by column from fmi2GetDirectionalDerivative with unit seeds."""
        s = self.s
        return np.column_stack([s.fmu.getDirectionalDerivative(s.vr(names), s.vr([k]), [1.0]) for k in knowns])


@pytest.fixture
def probe(new_slave):
    return Probe(new_slave().initialize(parameters={"fill": FILL}))


def relative(got, expected):
    return float(np.max(np.abs(np.asarray(got) - expected)) / np.max(np.abs(expected)))


def test_full_jacobian_matches_finite_differences(probe):
    J = probe.jacobian(WRENCH, MOTION)
    assert J.shape == (6, 13)
    fd = probe.fd_jacobian(WRENCH, MOTION)
    # Measured: 1.3e-12 of max |J| (7.5e4); worst column 4.6e-12 of its own largest entry.
    assert relative(J, fd) < 2e-12
    assert np.max(np.abs(J - fd) / np.max(np.abs(fd), axis=0)) < 5e-12
    # Forces: dF/da = -m I exactly.
    mass = probe.s.get(["liquid.mass"])[0]
    np.testing.assert_array_equal(J[:3, 7:10], -mass * np.eye(3))


def test_non_square_requests(probe):
    s = probe.s
    J = probe.jacobian(WRENCH, MOTION)
    seed = np.linspace(-1.0, 1.5, 13)

    # One unknown, all 13 knowns with a seed vector: one row of J times the seed.
    row = s.fmu.getDirectionalDerivative(s.vr(["wrench.t[2]"]), s.vr(MOTION), list(seed))
    fd_row = probe.fd_jacobian(["wrench.t[2]"], MOTION) @ seed
    # Measured: 6.1e-13 against the FD row.
    assert relative(row, fd_row) < 1e-12
    assert abs(row[0] - J[4] @ seed) <= 1e-15 * np.abs(J[4]) @ np.abs(seed)

    # All six unknowns, one known: a column.
    col = s.fmu.getDirectionalDerivative(s.vr(WRENCH), s.vr(["tank.dw[2]"]), [2.5])
    assert relative(col, 2.5 * probe.fd_column(WRENCH, "tank.dw[2]")) < 1e-12  # measured 6.5e-13

    # A known listed twice: its seeds add up (both columns are the same partial), so it
    # equals the known listed once with the summed seed, to the bit.
    twice = s.fmu.getDirectionalDerivative(s.vr(WRENCH), s.vr(["tank.q[3]", "tank.q[3]"]), [1.0, 2.0])
    once = s.fmu.getDirectionalDerivative(s.vr(WRENCH), s.vr(["tank.q[3]"]), [3.0])
    assert twice == once
    # Measured: 2.8e-16 against 3 x the unit-seed column (dual-number rounding).
    assert relative(twice, 3.0 * J[:, MOTION.index("tank.q[3]")]) < 5e-16

    # Unknowns in any order and repeated.
    picked = s.fmu.getDirectionalDerivative(s.vr(["wrench.f[3]", "wrench.t[1]", "wrench.f[3]"]), s.vr(["tank.w[1]"]), [1.0])
    assert picked == [J[2, 4], J[3, 4], J[2, 4]]


def test_position_and_velocity_do_not_move_the_wrench(probe):
    """tank.r and tank.v: far-off values give bit-identical outputs after a step, and a
    zero directional derivative."""
    names = WRENCH + COM
    base = probe.outputs_after_step(names)
    far = {n: 1e3 * (i + 1) for i, n in enumerate(R)} | {n: -40.0 * (i + 1) for i, n in enumerate(V)}
    assert probe.outputs_after_step(names, far).tobytes() == base.tobytes()
    assert np.all(probe.jacobian(names, R + V) == 0)


def test_model_structure_agrees_with_the_jacobian(probe, md):
    """ModelStructure/Outputs as fmpy parses it against where the exact Jacobian of all
    outputs with respect to all 34 inputs is non-zero, at a generic operating point
    (input.axes = world: the body-axes inputs are not read).

    The declaration may be coarser than the rigid liquid's pattern, never finer: each
    wrench component is declared on all 13 motion inputs and the 12 body-axes ones
    (the structure is static, the convention a parameter), which the sloshing
    fidelities (whose liquid state every input drives) need, while the rigid one has 15
    exact zeros (F_i does not see a_j for j != i nor dw_i, T_i does not see a_i)."""
    reals = [u for u in md.outputs if u.variable.type == "Real"]
    outputs = [u.variable.name for u in reals]
    observables = ["liquid.volume_error", "liquid.min_det_j", "liquid.kinetic_energy"]
    assert outputs == WRENCH + COM + observables + BODY_WRENCH + IMPULSE
    counts = [u for u in md.outputs if u.variable.type == "Integer"]
    assert [u.variable.name for u in counts] == [
        "solver.steps", "solver.rejections", "solver.newton_iterations", "solver.factorizations"]
    assert all(u.dependencies == [] for u in counts)  # the solver's effort, no feedthrough
    inputs = INPUTS + BODY
    J = probe.jacobian(outputs, inputs)
    nonzero = J != 0
    for i, u in enumerate(reals):
        declared = {d.name for d in u.dependencies}
        used = {inputs[j] for j in np.flatnonzero(nonzero[i])}
        assert used <= declared, f"{u.variable.name} depends on undeclared {used - declared}"
    wrenches = reals[:6] + reals[12:18]
    for rows in (slice(0, 6), slice(12, 18)):
        assert {inputs[j] for j in np.flatnonzero(nonzero[rows].any(axis=0))} == set(MOTION)
    assert {d.name for u in wrenches for d in u.dependencies} == set(MOTION) | set(BODY)
    assert all(u.dependencies == [] for u in reals[6:12])  # the frozen com, observables
    assert np.count_nonzero(~nonzero[:6, [inputs.index(n) for n in MOTION]]) == 12


def test_output_derivatives_match_finite_differences_in_time(probe):
    """With first and second input derivatives set, fmi2GetRealOutputDerivatives after a
    step of h gives d/dt and d2/dt2 of the outputs along the input polynomial at t + h:
    compared with steps of h - tau, h - tau/2, h, h + tau/2 and h + tau from the same
    state (central differences, Richardson-extrapolated; plain ones at tau = 1e-3 are
    off by 8e-6, and their error falls as tau^2: it is theirs, not the FMU's)."""
    s = probe.s
    rng = np.random.default_rng(11)
    d1, d2 = rng.uniform(-1, 1, 13), rng.uniform(-2, 2, 13)
    q = np.array([OP[n] for n in Q])
    d1[:4] -= (d1[:4] @ q) * q  # a quaternion rate tangent to the unit sphere
    derivatives = [(1, list(d1)), (2, list(d2))]
    names = WRENCH + COM

    y = {k: probe.outputs_after_step(names, h=H + k * TAU / 2, derivatives=derivatives) for k in (-2, -1, 0, 1, 2)}

    def rates(k):  # central differences with step k tau / 2
        dt = k * TAU / 2
        return (y[k] - y[-k]) / (2 * dt), (y[k] - 2 * y[0] + y[-k]) / dt**2

    (d1_coarse, d2_coarse), (d1_fine, d2_fine) = rates(2), rates(1)
    fd1, fd2 = (4 * d1_fine - d1_coarse) / 3, (4 * d2_fine - d2_coarse) / 3

    s.fmu.setFMUstate(probe.state)
    for order, values in derivatives:
        s.fmu.setRealInputDerivatives(s.vr(MOTION), [order] * 13, values)
    s.fmu.doStep(H, H)
    vrs = s.vr(names)
    got1 = np.array(s.fmu.getRealOutputDerivatives(vrs, [1] * 9))
    got2 = np.array(s.fmu.getRealOutputDerivatives(vrs, [2] * 9))
    # Measured: order 1 to 2.7e-11, order 2 to 1.2e-10 of their largest component.
    assert relative(got1[:6], fd1[:6]) < 5e-11
    assert relative(got2[:6], fd2[:6]) < 2e-10
    # The frozen centre of mass does not move.
    assert np.all(got1[6:] == 0) and np.all(got2[6:] == 0) and np.all(fd1[6:] == 0)
    # The derivatives are those of the step's end, not of its start: at t = H (before the
    # step) the rates were d1, so a step of 2h instead of h moves them by 11 %.
    s.fmu.setFMUstate(probe.state)
    for order, values in derivatives:
        s.fmu.setRealInputDerivatives(s.vr(MOTION), [order] * 13, values)
    s.fmu.doStep(H, 2 * H)
    assert relative(s.fmu.getRealOutputDerivatives(vrs[:6], [1] * 6), fd1[:6]) > 0.05


def test_output_derivatives_without_input_derivatives_are_zero(probe):
    """After a step with held inputs (no input derivatives), the wrench is constant in time."""
    s = probe.s
    s.fmu.doStep(H, H)
    vrs = s.vr(WRENCH)
    assert s.fmu.getRealOutputDerivatives(vrs, [1] * 6) == [0.0] * 6
    assert s.fmu.getRealOutputDerivatives(vrs, [2] * 6) == [0.0] * 6
