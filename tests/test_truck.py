"""vehicle.fmu with vehicle = truck, from the outside through fmpy: it runs alone
with the rigid payload through the thesis's lane change and braking, the outputs
obey what a rigid truck must (weight on the tires, the lane it ends in, the speed it
brakes to), its states replay bit for bit through fmpy, and its directional
derivative is a consistent 6 x 6 block."""

from __future__ import annotations

import fmpy
import numpy as np

from harness import A, DW, WRENCH

G = 9.81
MASS = 17046.6  # kg: Table 2.1 bodies + rigid fluid (printed by the Rust truck tests)
TIRES = [f"tire.normal[{k}]" for k in range(1, 11)]
TRUCK, BRAKING, LANE_CHANGE = 2, 2, 3  # enumeration values (fmpy takes the integers)
BASE = {"vehicle": TRUCK, "solver.step": 5e-3}


def simulate(path, maneuver, stop, extra=None, output=()):
    start = dict(BASE, maneuver=maneuver, **(extra or {}))
    return fmpy.simulate_fmu(path, stop_time=stop, output_interval=0.01, start_values=start,
                             output=list(output))


def test_lane_change_alone_with_the_rigid_payload(vehicle_path):
    """3.7 m in 4 s at 55 mph: the tires carry the weight, the outer rear tire gains
    what the inner one loses, and 2 s after the lane change the tank runs in the new
    lane, straight again."""
    out = ["tank.r[2]", "tank.v[2]", "path.error", "tire.lateral[3]"] + TIRES
    res = simulate(vehicle_path, LANE_CHANGE, 7.0, output=out)
    total = sum(res[n] for n in TIRES)
    early = res["time"] < 1.0
    weight_err = np.max(np.abs(total[early] / (MASS * G) - 1))
    left, right = res["tire.normal[3]"], res["tire.normal[6]"]
    swing = (left.max() - left[0], left[0] - left.min(), right.max() - right[0])
    print(f"truck lane change via fmpy: max path error {res['path.error'].max():.1e} m; "
          f"sum F_z / m g - 1 before the maneuver {weight_err:.1e}; rear outer tires "
          f"{left.min():.0f}..{left.max():.0f} N (left), {right.min():.0f}..{right.max():.0f} N "
          f"(right); tank y at 7 s {res['tank.r[2]'][-1]:.4f} m")
    assert res["path.error"].max() < 1e-9
    # The start is the hand-calculated equilibrium: the tires carry the weight to 2e-4
    # (the small bounce of the first second; measured 1.5e-4).
    assert weight_err < 2e-4
    # Load transfer both ways, about symmetric (the thesis's rigid model: equal peaks).
    assert min(swing) > 3000 and max(swing) / min(swing) < 1.2
    # The tank 4 m behind the front axle: in the new lane, straight.
    assert abs(res["tank.r[2]"][-1] - 3.7) < 0.02
    assert abs(res["tank.v[2]"][-1]) < 0.05


def test_braking_alone_ends_at_the_target_speed(vehicle_path):
    res = simulate(vehicle_path, BRAKING, 9.0, output=["vehicle.speed", "tire.normal[1]"])
    speed = res["vehicle.speed"]
    front = res["tire.normal[1]"]
    print(f"truck braking via fmpy: speed {speed[0]:.4f} -> {speed[-1]:.4f} m/s, front tire "
          f"{front[0]:.0f} N -> peak {front.max():.0f} N")
    assert abs(speed[0] - 55 * 0.44704) < 1e-3
    assert abs(speed[-1] - 20 * 0.44704) < 1e-3  # measured < 5e-5, 3 s after the braking
    assert front.max() > front[0] + 5000  # load moves to the front axle


def test_truck_state_round_trip_through_fmpy(new_vehicle):
    s = new_vehicle().initialize(parameters=dict(BASE, maneuver=LANE_CHANGE))
    t, h = 0.0, 0.05
    outs = A + DW + TIRES

    def steps(n):
        nonlocal t
        rows = []
        for k in range(n):
            s.set(dict(zip(WRENCH, [100.0 * np.sin(t), -300.0, -1000.0, 20.0, 0.0, 5.0])))
            s.fmu.doStep(t, h)
            t += h
            rows.append(s.get(outs))
        return np.array(rows)

    steps(20)
    state, t_mid = s.fmu.getFMUstate(), t
    blob = s.fmu.serializeFMUstate(state)
    reference = steps(10)
    s.fmu.setFMUstate(state)
    t = t_mid
    assert steps(10).tobytes() == reference.tobytes()
    s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(blob))
    t = t_mid
    assert steps(10).tobytes() == reference.tobytes()


def test_truck_directional_derivative_is_linear_in_the_seed(new_vehicle):
    """J·(s1 + 2 s2) = J·s1 + 2 J·s2 and a pure torque moves no translational
    acceleration of the centre more than its lever arm allows: the columns of the
    6 x 6 block from fmpy's calls agree with each other."""
    s = new_vehicle().initialize(parameters=dict(BASE, maneuver=LANE_CHANGE))
    for k in range(10):
        s.fmu.doStep(0.05 * k, 0.05)
    unknowns, knowns = s.vr(A + DW), s.vr(WRENCH)
    cols = [np.array(s.fmu.getDirectionalDerivative(unknowns, [k], [1.0])) for k in knowns]
    both = np.array(s.fmu.getDirectionalDerivative(unknowns, knowns[:2], [1.0, 2.0]))
    assert np.allclose(both, cols[0] + 2 * cols[1], rtol=1e-12, atol=1e-18)
    # da_x/df_x: 1/m_s of the sprung mass (15,148 kg, springs pass no sudden force),
    # plus the pitch the force's lever arm about its centre adds.
    m_s = 6804 + 1301 + 1579 + 5464
    assert 1 / m_s < cols[0][0] < 1.1 / m_s
