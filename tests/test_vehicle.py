"""vehicle.fmu (the spring tank) from the outside, through fmpy: the validator, the port
contract, a run against the closed form, bit-identical FMU states, the directional
derivative, misuse, and ONE coupled check with fluid.fmu.

The coupled check is a small strongly coupled master written here (the real one is
master/): per macro step it saves both FMU states and iterates
    set wrench -> step vehicle -> set tank motion -> step fluid
with Aitken relaxation on the horizontal wrench and state rollback between iterations,
until the wrench is a fixed point. With the rigid liquid (fluid.fmu's `rigid` fidelity)
the pair is one oscillator of mass m_s + m_liquid, which has a closed form."""

from __future__ import annotations

import html
import math
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2OK
from fmpy.validation import validate_fmu

from harness import (
    A,
    DW,
    IMPULSE,
    INPUTS,
    Q,
    R,
    V,
    VEHICLE_DESCRIPTION,
    VEHICLE_FMU_PATH,
    W,
    WRENCH,
    Slave,
    expect_error,
)
from reference import forced_from_rest

MOTION_OUT = R + Q + V + W + A + DW  # the vehicle's outputs = the fluid's inputs
FORCE = WRENCH[:3]
OUTPUTS = MOTION_OUT + ["spring.force[1]", "spring.force[2]", "vehicle.energy"]
H = 0.01




# ---- closed forms ----

def alpha(rho):
    """alpha_m, alpha_f, gamma, beta of generalized-alpha (Chung & Hulbert 1993)."""
    am, af = (2 * rho - 1) / (rho + 1), rho / (rho + 1)
    g = 0.5 - am + af
    return am, af, g, 0.25 * (g + 0.5) ** 2


def monolithic(m, k, c, f0, freq, h, n, rho):
    """y_1..y_n of generalized-alpha (Arnold-Bruels form, as crate dynamics) on the single
    oscillator from rest, one step per macro step: the monolithic reference scheme."""
    am, af, g, b = alpha(rho)
    s = (1 - af) / (1 - am)
    y = v = vd = acc = 0.0
    out = []
    for i in range(1, n + 1):
        force = f0 * math.sin(2 * math.pi * freq * i * h)
        rest = (af * vd - am * acc) / (1 - am)  # a_n+1 = s vd_n+1 + rest
        y_known = y + h * v + h * h * ((0.5 - b) * acc + b * rest)
        v_known = v + h * ((1 - g) * acc + g * rest)
        vd1 = (force - c * v_known - k * y_known) / (m + c * h * g * s + k * h * h * b * s)
        a1 = s * vd1 + rest
        y, v = y_known + h * h * b * s * vd1, v_known + h * g * s * vd1
        vd, acc = vd1, a1
        out.append(y)
    return np.array(out)


# ---- the archive and its description ----

def test_fmpy_validator_finds_no_problem(vehicle_path):
    assert validate_fmu(vehicle_path) == []


def test_archive_documentation_and_committed_description(vehicle_path, vehicle_md):
    with zipfile.ZipFile(vehicle_path) as z:
        names = set(z.namelist())
        assert z.testzip() is None
        page = z.read("documentation/index.html").decode("utf-8")
        packaged = z.read("modelDescription.xml")
    assert {"modelDescription.xml", "binaries/linux64/vehicle.so", "documentation/index.html"} <= names
    missing = [v.name for v in vehicle_md.modelVariables if f"<code>{html.escape(v.name)}</code>" not in page]
    assert missing == [] and vehicle_md.guid in page
    assert VEHICLE_DESCRIPTION.read_bytes() == packaged, (
        "modelDescription/vehicle.xml differs from the packaged one: regenerate it with "
        "`cargo run -q -p fmu-vehicle --bin vehicle-fmu -- description > modelDescription/vehicle.xml`"
    )


def test_ports_are_the_contract_of_design_md_mirrored(vehicle_md, md):
    """Every fluid.fmu port exists in vehicle.fmu with the same unit and the opposite
    causality, so a scene connects them by name."""
    vehicle = {v.name: v for v in vehicle_md.modelVariables}
    fluid = {v.name: v for v in md.modelVariables}
    for name in INPUTS + WRENCH:
        f, v = fluid[name], vehicle[name]
        assert (v.type, v.unit) == (f.type, f.unit), name
        assert {f.causality, v.causality} == {"input", "output"}, name
    assert all(vehicle[n].start == "0.0" for n in WRENCH)  # inputs start at 0
    cs = vehicle_md.coSimulation
    assert cs.modelIdentifier == "vehicle"
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate and cs.providesDirectionalDerivative
    assert cs.canHandleVariableCommunicationStepSize and cs.canInterpolateInputs
    assert cs.maxOutputDerivativeOrder == 2
    items = [i.name for i in vehicle_md.typeDefinitions[0].items]
    assert items == ["spring_tank", "truck"]


def test_model_structure_declares_the_feedthrough_from_the_wrench(vehicle_md):
    """The accelerations depend directly on the liquid's load: the wrench (the truck's on
    all six inputs, the spring tank's on two of them: the declaration is their union)
    and the optional impulsive-mass port's 42 inputs; nothing else does."""
    deps = {u.variable.name: sorted(d.name for d in u.dependencies) for u in vehicle_md.outputs}
    for name in A + DW:
        assert deps.pop(name) == sorted(WRENCH + IMPULSE), name
    assert set(OUTPUTS) - set(A + DW) <= set(deps)
    assert all(d == [] for d in deps.values())


# ---- alone ----

def test_runs_alone_against_the_closed_form(vehicle_path):
    """fmpy.simulate_fmu, forced above resonance from rest: tank.r[2] against the closed
    form of the damped oscillator (transient included), energy against r and v."""
    p = {"vehicle": 1, "spring.damping[2]": 3000.0, "forcing.frequency": 1.2, "tank.mass": 1301.0}
    res = fmpy.simulate_fmu(vehicle_path, stop_time=10.0, output_interval=H, start_values=p,
                            output=["tank.r[2]", "tank.v[2]", "tank.r[1]", "vehicle.energy", "tank.a[2]"])
    exact = forced_from_rest(1301.0, 5e4, 3000.0, 1000.0, 1.2, res["time"])
    err = np.max(np.abs(res["tank.r[2]"] - exact)) / np.max(np.abs(exact))
    print(f"alone, 10 s: max |y - y_exact| / max |y| = {err:.2e}")
    assert err < 3e-5  # measured 2.3e-5 (generalized-alpha, 1 ms internal steps)
    assert np.all(res["tank.r[1]"] == 0.0)
    energy = 0.5 * 1301.0 * res["tank.v[2]"] ** 2 + 0.5 * 5e4 * res["tank.r[2]"] ** 2
    assert np.allclose(res["vehicle.energy"], energy, rtol=1e-13, atol=0)


# ---- FMU states ----

def drive(s, k):
    """Step k with varying wrench inputs and input derivatives, varying step sizes;
    returns the outputs and their first and second derivatives afterwards."""
    t = s.t
    f = [300 * math.sin(2 * t), -900 * math.cos(t), -5e4, 10.0, 0.0, 0.0]
    s.set(dict(zip(WRENCH, f)))
    s.fmu.setRealInputDerivatives(s.vr(FORCE[:2]), [1, 1], [600 * math.cos(2 * t), 900 * math.sin(t)])
    s.fmu.setRealInputDerivatives(s.vr(FORCE[:2]), [2, 2], [-1200 * math.sin(2 * t), 0.0])
    h = 0.0125 if k % 3 == 0 else H
    s.fmu.doStep(t, h)
    s.t = t + h
    return observe(s)


def observe(s):
    vrs = s.vr(OUTPUTS)
    n = len(vrs)
    return np.concatenate([s.get(OUTPUTS), s.fmu.getRealOutputDerivatives(vrs, [1] * n),
                           s.fmu.getRealOutputDerivatives(vrs, [2] * n)])


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def test_state_round_trip_is_bit_identical(new_vehicle):
    s = new_vehicle().initialize(parameters={"tank.y0": 0.02, "tank.vx0": 0.1})
    s.t = 0.0
    for k in range(40):
        drive(s, k)
    state, t_half, at_half = s.fmu.getFMUstate(), s.t, observe(s)
    reference = np.array([drive(s, k) for k in range(40, 80)])
    assert not np.all(reference == reference[0])

    s.fmu.setFMUstate(state)
    s.t = t_half
    assert same_bits(observe(s), at_half)
    assert same_bits([drive(s, k) for k in range(40, 80)], reference)

    blob = s.fmu.serializeFMUstate(state)
    other = new_vehicle(name="other").initialize()
    other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(blob))
    other.t = t_half
    assert other.fmu.getRealStatus(fmi2LastSuccessfulTime) == t_half
    assert same_bits(observe(other), at_half)
    assert same_bits([drive(other, k) for k in range(40, 80)], reference)


# ---- directional derivative ----

def test_directional_derivative_is_exact(vehicle):
    """The 22 x 6 block: 1/m_s at (tank.a[i], wrench.f[i]), i = 1, 2, zero elsewhere;
    and what one step makes of a change of the force, da/df = 1/(m + g'c + b'k) (the
    step's Newton matrix), tends to it as h -> 0."""
    s, m, k, c = vehicle, 1301.0, 5e4, 500.0
    s.fmu.doStep(0.0, H)
    jac = np.column_stack([s.fmu.getDirectionalDerivative(s.vr(OUTPUTS), s.vr([n]), [1.0]) for n in WRENCH])
    expected = np.zeros((len(OUTPUTS), 6))
    expected[OUTPUTS.index("tank.a[1]"), 0] = expected[OUTPUTS.index("tank.a[2]"), 1] = 1 / m
    assert np.array_equal(jac, expected)
    assert s.fmu.getDirectionalDerivative(s.vr(["tank.a[2]"]), s.vr(FORCE[1:2] * 2), [1.0, 2.0]) == [3 * (1 / m)]

    am, af, g, b = alpha(0.8)
    sc = (1 - af) / (1 - am)
    state = s.fmu.getFMUstate()
    for h in [1e-3, 1e-4, 1e-5]:  # one internal step each (solver.step = 1 ms)
        def a_after(df):
            s.fmu.setFMUstate(state)
            s.set({"wrench.f[2]": df})
            s.fmu.doStep(H, h)
            return s.get(["tank.a[2]"])[0]

        ratio = (a_after(100.0) - a_after(-100.0)) / 200.0
        theory = 1 / (m + c * h * g * sc + k * h * h * b * sc)
        print(f"h = {h:.0e}: da/df over a step {ratio:.10e}, theory {theory:.10e}, 1/m {1 / m:.10e}")
        assert abs(ratio / theory - 1) < 1e-9
        assert abs(ratio * m - 1) < 0.5 * h  # -> 1/m at first order in h


# ---- misuse ----

@pytest.mark.parametrize("name, value", [("tank.mass", 0.0), ("solver.step", 0.0)])
def test_invalid_parameter_is_an_error_naming_it(new_vehicle, name, value):
    s = new_vehicle()
    s.fmu.setupExperiment(startTime=0.0)
    s.set({name: value})
    s.fmu.enterInitializationMode()
    expect_error(s, "fmi2ExitInitializationMode", name, s.fmu.exitInitializationMode)


def test_out_of_range_values_are_refused_when_set(new_vehicle):
    s = new_vehicle()
    expect_error(s, "fmi2SetReal", "outside its range", s.set, {"spring.stiffness[2]": -1.0})
    s = new_vehicle()
    expect_error(s, "fmi2SetReal", "outside its range", s.set, {"solver.rho_inf": 1.5})
    s = new_vehicle()
    expect_error(s, "fmi2SetInteger", "not one of its allowed values", s.fmu.setInteger, s.vr(["vehicle"]), [3])


def test_misuse_of_a_running_vehicle(new_vehicle):
    cases = [
        ("fmi2SetReal", "cannot be set", lambda s: s.set({"tank.r[1]": 1.0})),
        ("fmi2SetReal", "cannot be set", lambda s: s.set({"tank.mass": 2000.0})),
        ("fmi2DoStep", "but the FMU is at t = 0", lambda s: s.fmu.doStep(0.5, H)),
        ("fmi2GetDirectionalDerivative", "is not an input",
         lambda s: s.fmu.getDirectionalDerivative(s.vr(["tank.a[1]"]), s.vr(["tank.r[1]"]), [1.0])),
        ("fmi2GetRealOutputDerivatives", "not in 1..=2",
         lambda s: s.fmu.getRealOutputDerivatives(s.vr(["tank.r[1]"]), [3])),
    ]
    for function, reason, call in cases:
        s = new_vehicle().initialize()
        expect_error(s, function, reason, call, s)


def test_a_state_of_fluid_fmu_is_refused(new_vehicle, new_slave):
    fluid = new_slave().initialize()
    blob = fluid.fmu.serializeFMUstate(fluid.fmu.getFMUstate())
    s = new_vehicle().initialize()
    expect_error(s, "fmi2DeSerializeFMUstate", "belongs to FMU", s.fmu.deSerializeFMUstate, blob)


def test_an_integrator_failure_is_a_discard_and_a_rollback_recovers(new_vehicle):
    """A 1 g tank under 1e308 N overflows in every Newton iterate of every halved step."""
    s = new_vehicle(logging_on=True).initialize(parameters={"tank.mass": 1e-3})
    s.fmu.doStep(0.0, H)
    state, before = s.fmu.getFMUstate(), s.get(OUTPUTS)
    s.set({"wrench.f[2]": 1e308})
    mark = len(s.log)
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(H, H)
    assert e.value.status == fmi2Discard
    assert any(l.status == fmi2Discard and l.message.startswith("fmi2DoStep") and "integrator failed" in l.message
               for l in s.log[mark:]), s.log
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == H
    assert s.fmu.getStatus(fmi2DoStepStatus) == fmi2Discard
    assert np.array_equal(s.get(OUTPUTS), before)
    s.fmu.setFMUstate(state)
    s.fmu.doStep(H, H)
    assert s.fmu.getStatus(fmi2DoStepStatus) == fmi2OK


# ---- coupled with fluid.fmu ----

class Coupled:
    """vehicle.fmu and fluid.fmu (rigid, default half-full truck cylinder) strongly
    coupled: per macro step H, states saved, then
        vehicle: wrench linear from w_n to w_n+1^k over the step (input derivatives)
        fluid:   tank motion of the vehicle at t + H (held)
    until the horizontal wrench w_n+1 is a fixed point, Aitken-relaxed, both FMUs
    rolled back to t before every iteration."""

    def __init__(self, new_vehicle, new_slave, H, vehicle_parameters):
        self.H = H
        self.fluid = new_slave(name="fluid").initialize()
        self.m_liquid = self.fluid.get(["liquid.mass"])[0]
        self.w = self.fluid.get(WRENCH)  # the liquid at rest: its weight
        self.vehicle = new_vehicle(name="vehicle").initialize(parameters=vehicle_parameters,
                                                              inputs=dict(zip(WRENCH, self.w)))
        self.omega = 0.5  # Aitken's first relaxation; later steps start from the last one
        self.iterations = []

    def step(self, n, tol, relax=True, max_iterations=50):
        """Macro step n (from t = n H); returns the residual norms |w~(w) - w| of its
        iterations, the last one below `tol` unless `max_iterations` ran out."""
        veh, flu, H = self.vehicle, self.fluid, self.H
        t = n * H
        sv, sf = veh.fmu.getFMUstate(), flu.fmu.getFMUstate()
        guess = self.w.copy()
        residuals, r_prev, omega = [], None, self.omega
        for _ in range(max_iterations):
            veh.fmu.setFMUstate(sv)
            flu.fmu.setFMUstate(sf)
            veh.set(dict(zip(WRENCH, self.w)))
            veh.fmu.setRealInputDerivatives(veh.vr(WRENCH), [1] * 6, list((guess - self.w) / H))
            veh.fmu.doStep(t, H)
            flu.set(dict(zip(INPUTS, veh.get(MOTION_OUT))))
            flu.fmu.doStep(t, H)
            out = flu.get(WRENCH)
            r = out[:2] - guess[:2]
            residuals.append(np.linalg.norm(r))
            if residuals[-1] <= tol:
                break
            if relax:
                if r_prev is not None:
                    dr = r - r_prev
                    omega = -omega * (r_prev @ dr) / (dr @ dr)
                r_prev = r
            else:
                omega = 1.0
            guess = np.concatenate([guess[:2] + omega * r, out[2:]])
        veh.fmu.freeFMUstate(sv)
        flu.fmu.freeFMUstate(sf)
        self.w, self.omega = guess, omega
        self.iterations.append(len(residuals))
        return residuals

    def run(self, T):
        tol = 1e-10 * self.m_liquid * 9.81
        n = round(T / self.H)
        y = []
        for i in range(n):
            residuals = self.step(i, tol)
            assert residuals[-1] <= tol, f"macro step {i} did not converge: {residuals}"
            y.append(self.vehicle.get(["tank.r[2]"])[0])
        return np.arange(1, n + 1) * self.H, np.array(y)


SPRING = {"tank.mass": 1301.0}  # the default spring tank: k = 5e4 N/m, c = 500 N.s/m, 1 kN at 0.5 Hz


def test_plain_gauss_seidel_diverges_by_the_mass_ratio(new_vehicle, new_slave):
    """Without relaxation the iteration factor is -m_l / (m_s + g'c + b'k) ~ -4.2:
    the added-mass instability."""
    cp = Coupled(new_vehicle, new_slave, 0.01, SPRING | {"solver.step": 0.01})
    cp.step(0, 1e-6 * cp.m_liquid)  # first step: the forcing starts, from rest
    res = np.array(cp.step(1, 0.0, relax=False, max_iterations=6))
    factors = res[2:] / res[1:-1]
    am, af, g, b = alpha(0.8)
    sc, h = (1 - af) / (1 - am), 0.01
    theory = cp.m_liquid / (1301.0 + 500.0 * h * g * sc + 5e4 * h * h * b * sc)
    print(f"m_l / m_s = {cp.m_liquid / 1301.0:.4f}; Gauss-Seidel residual growth per iteration "
          f"{factors}, theory m_l / (m_s + g'c + b'k) = {theory:.7f}")
    assert np.allclose(factors, theory, rtol=1e-9, atol=0)


@pytest.mark.parametrize("tank_mass", [1301.0, 546.5], ids=["m_l=4.2m_s", "m_l=10m_s"])
def test_coupled_with_the_rigid_liquid_is_the_single_oscillator(new_vehicle, new_slave, tank_mass):
    """The strongly coupled pair against the closed form of m_s + m_l on the springs:
    second-order convergence under macro-step refinement (internal step 0.1 ms, so the
    error measured is the coupling's: the wrench interpolated linearly over the step).
    With one internal step per macro step the converged co-simulation IS monolithic
    generalized-alpha on the oscillator of mass m_s + m_l, to the fixed-point tolerance."""
    T, k, c, f0, freq = 10.0, 5e4, 500.0, 1000.0, 0.5
    errors, mean_iterations = [], []
    for H in [0.04, 0.02, 0.01, 0.005]:
        cp = Coupled(new_vehicle, new_slave, H, {"tank.mass": tank_mass, "solver.step": 1e-4})
        t, y = cp.run(T)
        exact = forced_from_rest(tank_mass + cp.m_liquid, k, c, f0, freq, t)
        errors.append(np.max(np.abs(y - exact)) / np.max(np.abs(exact)))
        mean_iterations.append(np.mean(cp.iterations))
        for s in (cp.vehicle, cp.fluid):
            s.free()
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    print(f"m_s = {tank_mass} kg, m_l = {cp.m_liquid:.1f} kg: relative max errors {np.array(errors)} "
          f"for H = 40, 20, 10, 5 ms; orders {orders}; mean iterations per step {mean_iterations}")
    assert np.all(np.abs(orders - 2) < 0.05)  # measured 2.001 .. 2.037
    assert errors[-1] < ERROR_AT_5MS[tank_mass]
    # Aitken's secant solves the affine fixed point in one update; from the second step
    # on it starts from the last step's (exact) relaxation: 2 iterations per step.
    assert max(mean_iterations) < 2.01

    H = 0.02
    cp = Coupled(new_vehicle, new_slave, H, {"tank.mass": tank_mass, "solver.step": H})
    t, y = cp.run(T)
    reference = monolithic(tank_mass + cp.m_liquid, k, c, f0, freq, H, len(t), 0.8)
    deviation = np.max(np.abs(y - reference)) / np.max(np.abs(reference))
    exact = forced_from_rest(tank_mass + cp.m_liquid, k, c, f0, freq, t)
    scheme = np.max(np.abs(reference - exact)) / np.max(np.abs(exact))
    print(f"one internal step per macro step, H = 20 ms: max |y - y_monolithic| / max |y| = {deviation:.1e} "
          f"(the monolithic scheme itself is {scheme:.2e} off the closed form)")
    assert deviation < 1e-12  # measured 3.4e-15


# Relative max error of tank.r[2] over 10 s at H = 5 ms, measured 5.64e-4 and 1.46e-3.
ERROR_AT_5MS = {1301.0: 6e-4, 546.5: 1.5e-3}
