"""railcar.fmu from the outside, through fmpy: the validator, the committed description,
the static wheel loads against the weight, car 2's inert ports with one car, a bad
track or profile file refused naming its line, bit-identical FMU states, the balance
speed in the track frame, and the directional derivative of the accelerations. Runs are
a few tenths of a second of simulated time (each costs about half a second of wall time
per simulated second), but the balance speed's 9.2 s (3.5 s of CPU)."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from harness import RAILCAR_DESCRIPTION, ROOT, Slave, expect_error

G = 9.81  # the rail model's gravity (fmu-vehicle STANDARD_GRAVITY), as fluid.fmu's default
# Per car [kg] (fmu-vehicle/src/rail/params.rs, railcar.md 1.2): the empty car body,
# two truck frames, four wheelsets each with its share of the equalizer bars.
EMPTY_CAR = 15_000.0 + 2 * 1200.0 + 4 * (1270.0 + 475.0)
WATER = 28_390.6  # the half-full tank's water
TANK = [f"{p}[{i}]" for p, n in [("r", 3), ("q", 4), ("v", 3), ("w", 3), ("a", 3), ("dw", 3)]
        for i in range(1, n + 1)]


def car(k, name):
    return f"car[{k}].{name}"


def wheels(k):
    return [f"car[{k}].wheelset[{j}].wheel[{i}]" for j in range(1, 5) for i in (1, 2)]


def set_string(s: Slave, name: str, value: str):
    s.fmu.setString([s.variables[name].valueReference], [value])


# ---- the archive and its description ----

def test_fmpy_validator_finds_no_problem(railcar_path):
    assert validate_fmu(railcar_path) == []


def test_archive_holds_the_committed_description(railcar_path):
    with zipfile.ZipFile(railcar_path) as z:
        assert "binaries/linux64/railcar.so" in z.namelist()
        packaged = z.read("modelDescription.xml")
    assert RAILCAR_DESCRIPTION.read_bytes() == packaged, (
        "modelDescription/railcar.xml differs from the packaged one: regenerate it with "
        "`cargo run -q -p fmu-railcar --bin railcar-fmu -- description > modelDescription/railcar.xml`"
    )


# ---- statics ----

def test_static_wheel_loads_add_up_to_the_weight(new_railcar):
    """At rest on level tangent track the eight wheels carry the car and the liquid:
    with the rigid water welded in, and with the liquid's weight coming in at the
    wrench port (payload = liquid). Two cars: each carries its own."""
    rigid = new_railcar("rigid").initialize({"payload": 2, "maneuver.speed": 0.0})
    loads = rigid.get([f"{w}.vertical" for w in wheels(1)])
    weight = (EMPTY_CAR + WATER) * G
    # Measured: 4.7e-13 relative; the pose is the hand-calculated equilibrium.
    assert abs(loads.sum() - weight) < 1e-12 * weight
    assert np.all(np.abs(rigid.get([f"{w}.unloading" for w in wheels(1)])) < 1e-12)

    liquid = new_railcar("liquid").initialize(
        {"cars": 2, "maneuver": 3, "maneuver.speed": 0.0, "track": 2, "start": 30.0},
        {car(1, "wrench.f[3]"): -WATER * G, car(2, "wrench.f[3]"): -0.5 * WATER * G},
    )
    for k, m in [(1, WATER), (2, 0.5 * WATER)]:
        total = liquid.get([f"{w}.vertical" for w in wheels(k)]).sum()
        assert abs(total - (EMPTY_CAR + m) * G) < 1e-12 * total, k  # measured 4.9e-13


# ---- one car: car 2 present and inert ----

def test_with_one_car_the_second_port_is_inert(new_railcar):
    a = new_railcar("a").initialize()
    b = new_railcar("b").initialize(inputs={car(2, "wrench.f[2]"): 1e5, car(2, "wrench.t[1]"): 1e4})
    names = [car(1, f"tank.{n}") for n in TANK] + [f"{w}.vertical" for w in wheels(1)]
    t = 0.0
    for _ in range(5):
        a.fmu.doStep(t, 0.02)
        b.fmu.doStep(t, 0.02)
        t += 0.02
    assert np.array_equal(a.get(names), b.get(names))
    rest = b.get([car(2, f"tank.{n}") for n in TANK])
    assert list(rest) == [0.0] * 3 + [1.0, 0.0, 0.0, 0.0] + [0.0] * 12
    assert np.all(b.get([f"{w}.vertical" for w in wheels(2)]) == 0.0)
    assert b.get(["coupler.force"])[0] == 0.0
    # The car runs at the default 60 km/h along Table 3.1.
    assert abs(a.get([car(1, "speed")])[0] - 60 / 3.6) < 1e-3


# ---- bad input ----

def test_a_bad_track_file_is_refused_naming_its_line(new_railcar, tmp_path):
    good = (ROOT / "scenes" / "tracks" / "thesis_table_3_1.txt").read_text().splitlines()
    # Line 10 (point C) loses its last column.
    bad = [line.rsplit(None, 1)[0] if line.startswith("C ") else line for line in good]
    line = next(i for i, text in enumerate(bad, 1) if text.startswith("C "))
    path = tmp_path / "track.txt"
    path.write_text("\n".join(bad) + "\n")
    s = new_railcar()
    s.fmu.setupExperiment(startTime=0.0)
    s.set({"track": 3})
    set_string(s, "track.file", str(path))
    s.fmu.enterInitializationMode()
    expect_error(s, "fmi2ExitInitializationMode", f"{path}:{line}:", s.fmu.exitInitializationMode)


def test_a_profile_that_is_not_a_wheel_is_refused_naming_its_line(new_railcar, tmp_path):
    path = tmp_path / "wheel.txt"
    path.write_text("# y z [mm]\n0 0\n10 0.5\n5 0.2\n")  # y goes back on line 4
    s = new_railcar()
    s.fmu.setupExperiment(startTime=0.0)
    set_string(s, "wheel.profile", str(path))
    s.fmu.enterInitializationMode()
    expect_error(s, "fmi2ExitInitializationMode", f"{path}:4:", s.fmu.exitInitializationMode)


def test_string_parameters_read_back(new_railcar):
    s = new_railcar()
    s.fmu.setupExperiment(startTime=0.0)
    set_string(s, "rail.profile", "/nowhere/uic60.txt")
    s.fmu.enterInitializationMode()  # reading is allowed from here on (FMI 2.0)
    with pytest.raises(Exception):  # and the missing file is refused at once
        s.fmu.getString([s.variables["rail.profile"].valueReference])
    assert "rail.profile: /nowhere/uic60.txt:0: cannot read it" in str(s.log)
    s = new_railcar("other")
    s.fmu.setupExperiment(startTime=0.0)
    set_string(s, "track.file", "unused.txt")
    s.fmu.enterInitializationMode()
    assert s.fmu.getString([s.variables["track.file"].valueReference]) == [b"unused.txt"]


# ---- FMU states ----

def test_a_restored_state_replays_bit_for_bit(new_railcar):
    """60 km/h on Table 3.1 with a lateral wrench on the tank; the state saved at 0.1 s
    (and serialized into a second instance) continues exactly as the original."""
    names = [car(1, f"tank.{n}") for n in TANK] + [f"{w}.{q}" for w in wheels(1)
                                                    for q in ("vertical", "lateral")]
    inputs = {car(1, "wrench.f[2]"): 2e4}
    s = new_railcar("original").initialize(inputs=inputs)
    t = 0.0
    for _ in range(5):
        s.fmu.doStep(t, 0.02)
        t += 0.02
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)

    def run(slave, t):
        out = []
        for _ in range(5):
            slave.fmu.doStep(t, 0.02)
            t += 0.02
            out.append(slave.get(names))
        return np.array(out)

    first = run(s, t)
    s.fmu.setFMUstate(state)
    again = run(s, t)
    assert np.array_equal(first, again)

    other = new_railcar("restored").initialize(inputs=inputs)
    other.fmu.setFMUstate(other.fmu.deSerializeFMUstate(blob))
    assert np.array_equal(run(other, t), first)
    s.fmu.freeFMUstate(state)


# ---- the track frame: the balance speed ----

def turned(q, v):
    """v turned by the unit quaternion q (scalar first)."""
    w, u = q[0], np.asarray(q[1:])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


def test_balance_speed_in_the_track_frame(new_railcar):
    """Thesis Sec. 3.6.1, issue 22: in Table 3.1's 3 degree curve (R = 582.13 m, h = 3 in,
    G = 1.435 m) at V = sqrt(g R h / G) = 62.69 km/h the payload's outward inertia
    equals the lateral component of its gravity within 1 %, both along the banked
    track plane's lateral axis (car[1].track.q), with the rigid water welded in; means
    over the curve's body (stations 100 to 175 m). The bank there is -asin(h/G)."""
    r, h, gauge = 5729.58 * 0.3048 / 3.0, 3.0 * 0.0254, 1.435
    s = new_railcar("balance").initialize({"payload": 2, "maneuver.speed": np.sqrt(G * r * h / gauge)})
    names = ([car(1, "station"), car(1, "track.bank")] + [car(1, f"track.q[{i}]") for i in range(1, 5)]
             + [car(1, f"tank.a[{i}]") for i in range(1, 4)])
    x = s.get(names)
    assert x[1] == 0.0 and np.array_equal(x[2:6], [1.0, 0.0, 0.0, 0.0])  # tangent track, heading +x
    t, inertia, gravity, banks = 0.0, [], [], []
    while x[0] <= 175.0:
        s.fmu.doStep(t, 0.01)
        t += 0.01
        x = s.get(names)
        if x[0] > 100.0:
            lateral = turned(x[2:6], np.array([0.0, 1.0, 0.0]))
            inertia.append(x[6:9] @ lateral)
            gravity.append(np.array([0.0, 0.0, -G]) @ lateral)
            banks.append(x[1])
    assert np.max(np.abs(np.array(banks) + np.arcsin(h / gauge))) < 1e-12  # measured 0
    # Measured 0.99530 (the issue asks 1 %): cos(bank) = 0.9986 of it is the thesis's
    # sin(bank) = h/G standing in for tan; the rest the body's sway after the spiral.
    ratio = np.mean(inertia) / np.mean(gravity)
    assert abs(ratio - 1.0) < 5e-3, ratio


# ---- directional derivatives ----

def test_vertical_acceleration_per_vertical_force_is_one_over_the_body_mass(new_railcar):
    """A vertical force at the tank origin, straight above the car body's centre of mass,
    accelerates the body at once by f/m (every other force depends on positions and
    velocities only): d a_z / d f_z = 1/(15 t + the rigid water)."""
    s = new_railcar().initialize({"payload": 2, "maneuver.speed": 0.0})
    a = [s.variables[car(1, f"tank.a[{i}]")].valueReference for i in (1, 2, 3)]
    f = [s.variables[car(1, "wrench.f[3]")].valueReference]
    d = s.fmu.getDirectionalDerivative(a, f, [1.0])
    # Measured: 0 (exact to rounding); a lateral or longitudinal pull none.
    assert abs(d[2] * (15_000.0 + WATER) - 1.0) < 1e-12
    assert d[0] == d[1] == 0.0
    twice = s.fmu.getDirectionalDerivative(a, f, [2.0])
    assert np.allclose(twice, 2 * np.array(d), rtol=1e-9, atol=1e-15)
    # Car 2 does not exist: its wrench moves nothing.
    f2 = [s.variables[car(2, "wrench.f[3]")].valueReference]
    assert s.fmu.getDirectionalDerivative(a, f2, [1.0]) == [0.0, 0.0, 0.0]


# ---- through the master, with the liquid FMUs ----

def braking_coupler(master, tmp_path, system: str, stop: float = 8.0) -> dict:
    """The two-car braking scene with two rigid-liquid fluid.fmu instances, cut at
    `stop` (the brakes apply at 1 s and build up over 2 s): its CSV columns."""
    import csv
    import subprocess

    text = (ROOT / "scenes" / f"railcar_braking_{system}_rigid_fluid.toml").read_text()
    text = text.replace('"../target/fmu/', f'"{ROOT}/target/fmu/')
    text = text.replace("stop = 42.0", f"stop = {stop}")
    scene = tmp_path / "braking.toml"
    scene.write_text(text)
    out = tmp_path / "braking.csv"
    done = subprocess.run([str(master), "run", "-q", str(scene), "--csv", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    rows = list(csv.reader(out.open()))
    data = np.array([[float(x) for x in row] for row in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(rows[0])}


# The trailing car's inertia against the coupler: its mass and the rotating wheelsets'
# 4 J / r0^2 (J = 100 kg.m2 of spin, r0 = 0.457 m): the rolling wheels resist too.
TRAILING = EMPTY_CAR + WATER + 4 * 100.0 / 0.457**2


def test_braking_coupler_force_is_the_trailing_cars_inertia(master, railcar_path, tmp_path):
    """Conventional brakes on the lead car only, rigid liquids through the master: once
    the brake has built up, the coupler pushes the trailing car with its inertia times
    the train's deceleration (quasi-static; the whole 42 s run: within 0.035 %, 3.6 %
    off the plain mass m2 a); with ECP on identical cars it carries nothing."""
    c = braking_coupler(master, tmp_path, "conventional", stop=6.0)
    t = c["time"]
    decel = -np.gradient(c["train.car[2].speed"], t)
    late = t > 4.5
    ratio = -c["train.coupler.force"][late] / (TRAILING * decel[late])
    # Measured: 0.99964 to 0.99970 from 4.5 s on (the deceleration by differences of the
    # 10 ms samples).
    assert np.all(np.abs(ratio - 1.0) < 5e-4)
    e = braking_coupler(master, tmp_path, "ecp", stop=4.0)
    # Measured: 0.47 N at most over the whole run (against 19.6 kN conventional).
    assert np.abs(e["train.coupler.force"]).max() < 1.0
