//! Static equilibrium of the thesis truck (issue 4 validation): lifted 5 mm above its
//! hand-calculated equilibrium (the sprung mass 10 mm), the truck settles on its tires;
//! then the tire normal forces add up to the total weight, the axle loads match the
//! moment balance about the rear tandem centre, and the joints have not drifted.
//!
//! Regression: the first version of this test never came to rest — the front axle
//! spun about its lateral axis, because the six spring-dampers of an axle had only
//! five independent lines of action (see `TruckParams::windup_arm`).

use vehicle::truck::{Truck, TruckParams, STANDARD_GRAVITY};

/// Hand calculation, independent of the model code: sprung weight by moment balance
/// about the tandem centre x_t = −L, the rear share split equally by the drive axles,
/// plus each axle's unsprung weight (Table 2.1 masses).
fn hand_axle_loads(p: &TruckParams) -> [f64; 3] {
    let g = STANDARD_GRAVITY;
    let l = p.wheelbase;
    let parts = [p.cab, p.tank, p.frame, p.fluid];
    let m_s: f64 = parts.iter().map(|c| c.mass).sum();
    let moment: f64 = parts.iter().map(|c| c.mass * (c.pos.x + l)).sum();
    let front_sprung = g * moment / l;
    let rear_sprung = 0.5 * (g * m_s - front_sprung);
    let front_unsprung = 313.0 + 2.0 * 86.8 + 25.0 + 2.0 * 56.7;
    let rear_unsprung = 410.0 + 4.0 * 56.7;
    [
        front_sprung + g * front_unsprung,
        rear_sprung + g * rear_unsprung,
        rear_sprung + g * rear_unsprung,
    ]
}

/// The thesis truck with ten times the tire damping (3e4 N·s/m, ζ ≈ 0.35 for the
/// heave on the tires instead of 0.035): damping changes no static load (δ̇ = 0 at
/// rest) and settles the truck in 4 s instead of 12.
fn settling_params() -> TruckParams {
    let mut p = TruckParams::default();
    p.tire.radial_damping *= 10.0;
    p
}

/// The truck with payload, settled from the lifted pose.
fn settled_truck() -> (Truck, vehicle::truck::Settled) {
    let mut truck = Truck::new(settling_params(), None);
    let mut q = truck.mb.reference_q();
    // Lift everything 5 mm (the joints stay satisfied) and the sprung mass 5 mm more.
    for b in 0..truck.mb.n_bodies() {
        q[7 * b + 2] += 0.005;
    }
    q[7 * truck.sprung.0 + 2] += 0.005;
    let settled = truck.settle(&q, 4.0, 5e-3).unwrap();
    (truck, settled)
}

#[test]
fn truck_settles_on_its_tires_with_the_hand_calculated_axle_loads() {
    let (truck, st) = settled_truck();
    let hand = hand_axle_loads(&truck.params);
    let s = &st.state;
    let weight = truck.params.total_mass() * STANDARD_GRAVITY;
    let fz = truck.normal_forces(&s.q, &s.v);
    let sum: f64 = fz.iter().sum();
    let loads = truck.axle_loads(&s.q, &s.v);
    let err_w = (sum / weight - 1.0).abs();
    let err_axle = [0, 1, 2].map(|i| (loads[i] / hand[i] - 1.0).abs());
    println!(
        "truck static, 4 s at h = 5 ms, tire damping × 10: mass {:.1} kg, weight {weight:.1} N, Σ F_z {sum:.1} N \
         (rel. error {err_w:.2e}); axle loads {:.1} / {:.1} / {:.1} N vs hand {:.1} / {:.1} / \
         {:.1} N (rel. errors {:.2e}, {:.2e}, {:.2e}); max |v| {:.1e}; max |C| {:.1e}, \
         velocity drift {:.1e}; F_z per tire {fz:.0?}",
        truck.params.total_mass(),
        loads[0],
        loads[1],
        loads[2],
        hand[0],
        hand[1],
        hand[2],
        err_axle[0],
        err_axle[1],
        err_axle[2],
        st.max_velocity,
        st.drift,
        st.velocity_drift,
    );
    // Issue 4 asks 0.1 %; reached 9e-10. The bound guards the margin.
    assert!(err_w < 1e-6, "Σ F_z off the weight by {err_w:.2e}");
    // Reached 1.3e-4: the front axle's centre of mass sits 7 mm behind its spring
    // line (tie rod), and the pitch of the sprung mass on the tandem shares a few N
    // unequally between the drive axles.
    assert!(err_axle.iter().all(|e| *e < 5e-4), "axle loads off the hand calculation");
    assert!(st.drift < 1e-8, "constraint drift {:.1e}", st.drift);
    assert!(st.max_velocity < 1e-5, "not at rest: max |v| = {:.1e}", st.max_velocity);
}
