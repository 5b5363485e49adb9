"""End-to-end checks of the co-simulation master (`master`, crate master/) against fmpy:
its CSV reads with fmpy.util.read_csv; on a single FMU it gives fmpy's own results; on
the spring tank with the rigid liquid (scenes/spring_tank_rigid.toml) it gives the
exact oscillator of mass m_s + m_l, computed here independently.

Needs target/fmu/{fluid,vehicle}.fmu (scripts/build-fmus); builds the master binary.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import fmpy
import numpy as np
from fmpy.util import read_csv

from reference import spring_tank_oscillator

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "target" / "fmu"
SCENE = ROOT / "scenes" / "spring_tank_rigid.toml"


def run(master, scene: Path, csv: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(master), "run", "-q", str(scene), "--csv", str(csv)], capture_output=True, text=True
    )


def test_a_single_fmu_gives_fmpys_results(master, tmp_path):
    """The vehicle alone (no liquid force), 2 s in 0.01 s steps: every output the master
    writes equals fmpy.simulate_fmu's, to the last bit (same calls, same times)."""
    scene = tmp_path / "vehicle.toml"
    scene.write_text(
        f'[[fmu]]\nname = "vehicle"\npath = "{FMUS / "vehicle.fmu"}"\n'
        "[simulation]\nstop = 2.0\nstep = 0.01\n"
        '[coupling]\nscheme = "gauss-seidel"\n'
    )
    done = run(master, scene, tmp_path / "master.csv")
    assert done.returncode == 0, done.stderr
    ours = read_csv(str(tmp_path / "master.csv"))
    names = [n for n in ours.dtype.names if n != "time"]
    assert all(n.startswith("vehicle.") for n in names) and len(names) > 10
    theirs = fmpy.simulate_fmu(
        str(FMUS / "vehicle.fmu"), stop_time=2.0, output_interval=0.01, output=[n[8:] for n in names]
    )
    assert len(ours) == len(theirs) == 201
    np.testing.assert_array_equal(ours["time"], theirs["time"])
    for n in names:
        np.testing.assert_array_equal(ours[n], theirs[n[8:]], err_msg=n)


def test_spring_tank_scene_matches_the_exact_oscillator(master, tmp_path):
    """Mass ratio 4, strong coupling with IQN-ILS at h = 0.01 s: tank.r[2] within 0.3 % of
    the peak of the exact answer (measured 0.21 %), the liquid force -m_l a."""
    csv = tmp_path / "spring_tank.csv"
    done = run(master, SCENE, csv)
    assert done.returncode == 0, done.stderr
    assert "iterations/step   mean 2.00, max 3" in done.stdout, done.stdout
    r = read_csv(str(csv))
    assert r.dtype.names[:2] == ("time", "vehicle.tank.r[2]")
    assert len(r) == 1001 and r["time"][-1] == 10.0
    liquid = 5464.714027121471  # fluid.fmu's liquid.mass at its defaults
    exact = spring_tank_oscillator(r["time"], 1366.18 + liquid)
    err = np.abs(r["vehicle.tank.r[2]"] - exact).max() / np.abs(exact).max()
    assert err < 3e-3, err
    # The converged interface: the liquid pushes back with -m_l a (to the 1e-6 tolerance).
    np.testing.assert_allclose(
        r["fluid.wrench.f[2]"], -liquid * r["vehicle.tank.a[2]"], rtol=0, atol=1e-6 * 5.4e4
    )


def test_a_diverging_scene_stops_cleanly(master, tmp_path):
    """Plain iteration at mass ratio 4: stopped at the first step with the variables
    named, exit code 1, the CSV kept with its header and initial row."""
    scene = tmp_path / "plain.toml"
    text = SCENE.read_text().replace('acceleration = "iqn-ils"', 'acceleration = "none"\nmax_halvings = 0')
    scene.write_text(text.replace("../target/fmu/", f"{FMUS}/"))
    csv = tmp_path / "plain.csv"
    done = run(master, scene, csv)
    assert done.returncode == 1
    assert "macro step 0 (t = 0 s, h = 0.01 s): not converged after 50 iterations" in done.stderr
    assert "fluid.wrench.f[2]" in done.stderr
    assert "run STOPPED at t = 0 s" in done.stdout
    r = read_csv(str(csv))
    assert len(np.atleast_1d(r)) == 1


def worst_against_welded(coupled):
    """max |dF_z| / peak of the tire normal forces [1, 2, 3, 6] of a coupled lane change
    against vehicle.fmu alone with fluid.fmu's half-full rigid liquid welded to the tank."""
    liquid = {"payload.mass": 5464.714027121471, "payload.offset[3]": -0.3522629407100615,
              "payload.inertia[1]": 1204.2088673733847, "payload.inertia[2]": 11876.704283774503,
              "payload.inertia[3]": 12554.816163043108}  # fluid.fmu's liquid.* at fill 0.5
    tires = [f"tire.normal[{k}]" for k in (1, 2, 3, 6)]
    welded = fmpy.simulate_fmu(
        str(FMUS / "vehicle.fmu"), stop_time=7.0, output_interval=0.01, output=tires,
        start_values=dict(liquid, vehicle=2, maneuver=3, **{"solver.step": 5e-3}),
    )
    assert len(coupled) == len(welded) == 701
    return max(np.abs(coupled[f"vehicle.{n}"] - welded[n]).max() / np.abs(welded[n]).max()
               for n in tires)


def test_the_impulsive_mass_port_couples_the_rigid_liquid_in_one_evaluation(master, tmp_path):
    """scenes/truck_lane_change_rigid_fluid_impulse.toml: the same pair through
    impulse.* (the truck carries the liquid's impulsive mass, docs/coupling.md): every
    window converged at its first evaluation, and the tire normal forces agree with the
    welded payload to 4e-7 of their peak (measured 3.1e-7; through wrench.* 1.1e-4)."""
    csv = tmp_path / "impulse.csv"
    done = run(master, ROOT / "scenes" / "truck_lane_change_rigid_fluid_impulse.toml", csv)
    assert done.returncode == 0, done.stderr
    assert "iterations/step   mean 1.00, max 1" in done.stdout, done.stdout
    assert "non-convergence   0" in done.stdout, done.stdout
    worst = worst_against_welded(read_csv(str(csv)))
    print(f"truck + rigid liquid through impulse.* vs welded payload: max |dF_z| / peak = {worst:.1e}")
    assert worst < 4e-7, worst


def test_truck_with_the_rigid_liquid_fmu_is_the_truck_with_the_welded_payload(master, tmp_path):
    """scenes/truck_lane_change_rigid_fluid.toml: the truck (vehicle.fmu, no payload) and
    the half-full tank as a rigid liquid (fluid.fmu), strongly coupled (interface Newton
    on finite-difference re-steps), against vehicle.fmu alone with the same liquid
    welded to the tank (fluid.fmu's mass, inertia and centre of mass as the payload):
    one multibody model of the same system, i.e. the monolithic answer. The tire normal
    forces agree to 2e-4 of their peak (the 10 ms macro step's input ramp)."""
    csv = tmp_path / "coupled.csv"
    done = run(master, ROOT / "scenes" / "truck_lane_change_rigid_fluid.toml", csv)
    assert done.returncode == 0, done.stderr
    iterations = float(done.stdout.split("iterations/step   mean ")[1].split(",")[0])
    assert "non-convergence   0" in done.stdout and iterations <= 2.6, done.stdout
    worst = worst_against_welded(read_csv(str(csv)))
    print(f"truck + rigid liquid FMU vs welded payload: max |dF_z| / peak = {worst:.1e}, "
          f"{iterations} iterations per macro step")
    assert worst < 2e-4, worst
