"""fluid.fmu with fidelity = ancf through fmpy: a half-full 1 m box of water meshed by
2 x 1 x 1 ANCF elements, at rest. The FMU validates clean, simulates, and its settled
wrench is the weight of the liquid (what the rigid fidelity returns) to 1e-6. The truck
tank under a lateral load, and through the prescribed lane change read from a CSV against
the same liquid driven through the crate's Rust API."""

import subprocess
import sys
import time

import fmpy
import numpy as np
from fmpy.util import read_csv, write_csv
from fmpy.validation import validate_fmu

from harness import COM, ROOT, WRENCH

sys.path.insert(0, str(ROOT / "scripts"))
from lane_change import MPH, lane_change, signal  # noqa: E402

G = 9.81
SIDE, FILL = 1.0, 0.5
MASS = 1000.0 * SIDE * SIDE * SIDE * FILL
ANCF_BOX = {
    "fidelity": 2,
    "tank.shape": 3,
    "tank.length": SIDE,
    "tank.width": SIDE,
    "tank.height": SIDE,
    "fill": FILL,
    "mesh.n[1]": 2,
    "mesh.n[2]": 1,
    "mesh.n[3]": 1,
}
OBSERVABLES = ["liquid.volume_error", "liquid.min_det_j", "liquid.kinetic_energy"]


def test_ancf_box_at_rest_weighs_the_liquid(fmu_path):
    assert validate_fmu(fmu_path) == []
    result = fmpy.simulate_fmu(
        fmu_path,
        validate=True,
        stop_time=0.2,
        output_interval=0.02,
        start_values=ANCF_BOX,
        output=WRENCH + COM + OBSERVABLES,
    )
    force = np.stack([result[n] for n in WRENCH[:3]], axis=1)
    torque = np.stack([result[n] for n in WRENCH[3:]], axis=1)
    weight = MASS * G
    assert np.abs(force - [0.0, 0.0, -weight]).max() < 1e-6 * weight
    # The weight acts through the centre of mass on the tank's vertical axis.
    assert np.abs(torque).max() < 1e-6 * weight * SIDE
    assert np.abs(result["liquid.com[3]"] - (-0.5 * SIDE + 0.5 * FILL * SIDE)).max() < 1e-4
    # Hydrostatic compression -p/k with the mean pressure p = rho g h / 2: -2.5e-5.
    assert np.all((result["liquid.volume_error"] < 0) & (result["liquid.volume_error"] > -1e-4))
    assert np.all(result["liquid.min_det_j"] > 0.999)
    assert np.all(result["liquid.kinetic_energy"] < 1e-9 * weight * SIDE)


def test_ancf_ffr_box_at_rest_weighs_the_liquid(fmu_path):
    """fidelity = ancf-ffr (3) on the same box, through fmpy: the momentum-balance wrench
    at rest is the weight through the centre of mass (reached: 4.3e-11 and 2.2e-12 of
    the weight, no kinetic energy)."""
    result = fmpy.simulate_fmu(
        fmu_path,
        validate=True,
        stop_time=0.2,
        output_interval=0.02,
        start_values=ANCF_BOX | {"fidelity": 3, "mesh.n[1]": 2, "mesh.n[3]": 2},
        output=WRENCH + OBSERVABLES,
    )
    force = np.stack([result[n] for n in WRENCH[:3]], axis=1)
    torque = np.stack([result[n] for n in WRENCH[3:]], axis=1)
    weight = MASS * G
    assert np.abs(force - [0.0, 0.0, -weight]).max() < 1e-10 * weight
    assert np.abs(torque).max() < 1e-11 * weight * SIDE
    assert np.all(result["liquid.kinetic_energy"] < 1e-20 * weight * SIDE)


def test_ancf_box_settled_under_a_steady_acceleration(fmu_path):
    """Initialized under a = 0.3 g along x (the 2 x 1 x 1 mesh slopes along x): the
    liquid is settled by load steps to the tilted surface, and the wrench stays m (g - a)."""
    a = 0.3 * G
    result = fmpy.simulate_fmu(
        fmu_path,
        stop_time=0.2,
        output_interval=0.02,
        start_values=ANCF_BOX | {"tank.a[1]": a},
        output=WRENCH + COM,
    )
    force = np.stack([result[n] for n in WRENCH[:3]], axis=1)
    weight = MASS * G
    assert np.abs(force - [-MASS * a, 0.0, -weight]).max() < 1e-5 * weight
    # The centre of mass has moved back, against the acceleration.
    assert np.all(result["liquid.com[1]"] < -0.01)


def truck_tank_under_lateral_load(fmu_path, modes):
    """The truck's cylinder tank (defaults: R 0.83 m, L 5.05 m, half full) as the ANCF
    liquid on the thesis's 48-element mesh (reduced to `modes` modes, 0: full), under 0.05 g
    lateral ramped over 1 s and held for two periods of the first sloshing mode (1.6 s
    each), beside the rigid liquid. Returns (result, weight error, mean lateral force over
    the hold, the rigid liquid's -m a, the hold's mask)."""
    start = {"fidelity": 2, "mesh.n[1]": 6, "mesh.n[2]": 4, "mesh.n[3]": 2, "solver.step": 0.01,
             "liquid.modes": modes}
    t = np.array([0.0, 0.2, 1.2, 4.4])
    a = np.array([0.0, 0.0, 0.05 * G, 0.05 * G])
    signal = np.array(list(zip(t, a)), dtype=[("time", float), ("tank.a[2]", float)])

    def run(start_values, output):
        return fmpy.simulate_fmu(fmu_path, stop_time=4.4, output_interval=0.02, input=signal,
                                 start_values=start_values, output=output)

    result, rigid = run(start, WRENCH + COM + OBSERVABLES), run({}, WRENCH)
    weight = -rigid["wrench.f[3]"][0]
    hold = result["time"] > 1.2 + 1e-9
    return (result, result["wrench.f[3]"][0] / -weight - 1, result["wrench.f[2]"][hold].mean(),
            rigid["wrench.f[2]"][-1], hold)


def test_ancf_truck_tank_carries_its_weight_and_a_lateral_load(fmu_path):
    """Held by penalty contact, the tank's liquid at rest carries the rigid liquid's
    weight (to the mesh volume's 6.6e-5); under the lateral load it sloshes about the rigid
    liquid's -m a: the mean lateral force over the hold is within 0.3 % (two periods of a
    lightly damped slosh: measured 0.20 %), and the liquid leans against the acceleration
    (measured: its centre of mass 1.76 cm off centre on average over the hold)."""
    ancf, weight_error, mean, load, hold = truck_tank_under_lateral_load(fmu_path, 0)
    print(f"ancf truck tank: weight error {weight_error:.1e}; lateral force over the hold "
          f"{ancf['wrench.f[2]'][hold].min():.0f}..{ancf['wrench.f[2]'][hold].max():.0f} N, mean "
          f"{mean:.1f} N vs -m a = {load:.1f} N; centre of mass y "
          f"{ancf['liquid.com[2]'][hold].mean() * 100:.2f} cm; min det J {ancf['liquid.min_det_j'].min():.4f}")
    assert abs(weight_error) < 7e-5
    assert abs(mean / load - 1) < 0.003  # measured 0.20 % (0.85 % with the thesis's sticky wall)
    assert ancf["liquid.com[2]"][hold].mean() < -0.01
    assert ancf["liquid.min_det_j"].min() > 0.99


def test_modal_truck_tank_carries_its_weight_and_a_lateral_load(fmu_path):
    """The same with the liquid reduced to its 20 lowest modes (liquid.modes). Measured:
    weight 6.6e-5 (the mesh volume), mean force within 0.19 % of -m a (the continuum's
    0.20 %: the same slosh over the same two periods, -2685.5 N against its -2685.8 N),
    and the liquid leans as the continuum does, 1.76 cm. (With the thesis's Coulomb wall
    its linearization held the liquid at zero slip: 0.47 cm against 1.24 cm.)"""
    result, weight_error, mean, load, hold = truck_tank_under_lateral_load(fmu_path, 20)
    print(f"modal truck tank: weight error {weight_error:.1e}; mean lateral force {mean:.1f} N "
          f"vs -m a = {load:.1f} N; centre of mass y {result['liquid.com[2]'][hold].mean() * 100:.2f} cm")
    assert abs(weight_error) < 7e-5
    assert abs(mean / load - 1) < 2e-3
    assert result["liquid.com[2]"][hold].mean() < -0.017


def test_ancf_lane_change_from_a_csv_agrees_with_the_rust_run(fmu_path, tmp_path):
    """The thesis's lane change (3.7 m in 4 s at 55 mph from t = 1 s, scripts/lane_change.py)
    written to a CSV on a 3 ms grid, which is off the 10 ms communication points so that the
    inputs are interpolated. fmpy simulates fluid.fmu (ancf, the half-full truck tank, the
    thesis's 48-element mesh, 10 ms internal steps) with the CSV read by fmpy.util.read_csv;
    fmu-fluid/examples/prescribed_motion.rs drives AncfLiquid directly from the same CSV,
    sampled as fmpy samples it (linear interpolation at each communication point, held over
    the step). From 0.9 s, just before the lateral motion, to 2.4 s, past the first peak
    of the lateral force (10.5 kN at 2.11 s). Same inputs to the bit and the same code: every
    output agrees exactly (measured: a difference of 0 in all twelve); the bound is
    rounding on the scale of each output. Sampling the CSV without fmpy's interpolation
    (the row before each point held) fails it at 2.9e-3. The two runs go at once: 22 s of
    CPU for both, 30 s of wall time on the 2 shared cores at a load of 4.6."""
    motion_csv, rust_csv = tmp_path / "lane_change.csv", tmp_path / "rust.csv"
    t = np.arange(0.0, 3.0, 0.003)
    write_csv(str(motion_csv), signal(t, lane_change(t, 55.0 * MPH, 3.7, 4.0, start=1.0)))
    start, stop, interval = 0.9, 2.4, 0.01
    outputs = WRENCH + COM + OBSERVABLES
    clock = time.perf_counter()
    rust = subprocess.Popen(
        ["cargo", "run", "--release", "--locked", "-q", "-p", "fmu-fluid", "--features", "export",
         "--example", "prescribed_motion", "--", str(motion_csv), str(rust_csv),
         "--start", str(start), "--stop", str(stop), "--interval", str(interval),
         "--mesh", "6,4,2", "--solver-step", "0.01"],
        cwd=ROOT, stderr=subprocess.PIPE, text=True)
    try:
        ancf = fmpy.simulate_fmu(
            fmu_path, start_time=start, stop_time=stop, output_interval=interval,
            input=read_csv(str(motion_csv)), output=outputs,
            start_values={"fidelity": 2, "mesh.n[1]": 6, "mesh.n[2]": 4, "mesh.n[3]": 2,
                          "solver.step": 0.01})
    finally:
        _, log = rust.communicate()
    wall = time.perf_counter() - clock
    assert rust.returncode == 0, log
    ours = read_csv(str(rust_csv))
    assert len(ancf) == len(ours) == 151
    np.testing.assert_array_equal(ours["time"], ancf["time"])
    weight = -ancf["wrench.f[3]"][0]
    radius = 0.83
    scale = {n: weight for n in WRENCH[:3]} | {n: weight * radius for n in WRENCH[3:]}
    scale |= {n: radius for n in COM} | {n: 1.0 for n in OBSERVABLES[:2]}
    scale["liquid.kinetic_energy"] = weight * radius
    worst = {n: np.abs(ancf[n] - ours[n]).max() / scale[n] for n in outputs}
    print(f"ancf lane change, fmpy against the Rust run: largest difference over scale "
          f"{max(worst.values()):.1e} ({max(worst, key=worst.get)}); {wall:.0f} s of wall time; "
          f"{log.strip()}")
    assert max(worst.values()) < 1e-12
    # The window holds the first peak of the lateral force, above the rigid m a_max = 7.9 kN.
    assert np.abs(ancf["wrench.f[2]"]).max() > 7e3
    assert ancf["liquid.min_det_j"].min() > 0.99
