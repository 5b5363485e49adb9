//! The sloshing box of the thesis's Sec. 4.6.1, shaken gently: a 1 m cube of water
//! in a box moved sideways as X = A sin(8 t), A = 1 cm, through fluid.fmu's ANCF
//! fidelity ([`AncfLiquid`], walls exact). At this amplitude the surface rises about
//! 5 % of the depth, so linear potential theory ([`ForcedBox`]) is the reference; the
//! forcing sits between the first and third modes (5.5 and 9.6 rad/s), so both count.
//!
//! The centre of mass converges to the theory under refinement of the x–z mesh (one
//! element across y: the motion is planar). The corner node the thesis plots is a
//! pointwise quantity at the contact line and converges slower (docs/validation.md,
//! `scripts/sloshing_box.py`).

use fluid::ancf_fidelity::{AncfLiquid, AncfSetup, Coordinates, NEWTON_TOLERANCE};
use fluid::liquid::potential::ForcedBox;
use fluid::liquid::{ContactParams, LiquidParams};
use fluid::tank::TankShape;

const DURATION: f64 = 4.0;
const STEP: f64 = 0.01;

fn forcing() -> ForcedBox {
    ForcedBox::new(1.0, 1.0, 0.01, 8.0)
}

/// Largest and RMS error of the centre of mass's x shift against the theory, over
/// the theory's largest shift.
fn centre_of_mass_error(nx: usize, nz: usize) -> (f64, f64) {
    centre_of_mass_error_with(nx, nz, LiquidParams::default())
}

fn centre_of_mass_error_with(nx: usize, nz: usize, params: LiquidParams) -> (f64, f64) {
    let theory = forcing();
    let setup = AncfSetup {
        coordinates: Coordinates::Ancf,
        shape: TankShape::Box { length: 1.0, width: 1.0, height: 2.0 },
        fill: 0.5,
        counts: [nx, 1, nz],
        params,
        contact: ContactParams::default(),
        step: STEP,
        tolerance: NEWTON_TOLERANCE,
        reuse_jacobian: false,
        modes: 0,
        gravity: fluid::liquid::standard_gravity(),
    };
    let mut liquid = AncfLiquid::settled(setup, theory.tank_motion(0.0), 0.0).expect("settled box");
    let x0 = liquid.outputs().unwrap().observation.centre_of_mass.x;
    let (mut largest, mut squares, mut peak) = (0.0f64, 0.0, 0.0f64);
    let steps = (DURATION / STEP).round() as usize;
    for k in 1..=steps {
        let (t0, t1) = ((k - 1) as f64 * STEP, k as f64 * STEP);
        liquid.advance(|tau| theory.tank_motion(t0 + tau), t0, t1).expect("a converged step");
        let o = liquid.outputs().unwrap().observation;
        let expected = theory.centre_of_mass_shift(t1);
        let error = o.centre_of_mass.x - x0 - expected;
        largest = largest.max(error.abs());
        squares += error * error;
        peak = peak.max(expected.abs());
        assert!(o.min_det > 0.99, "{nx}×1×{nz} at t = {t1}: det J {}", o.min_det);
    }
    let rms = (squares / steps as f64).sqrt();
    eprintln!(
        "{nx}×1×{nz}: centre of mass error {:.2} % largest, {:.2} % RMS of {:.2} mm",
        100.0 * largest / peak,
        100.0 * rms / peak,
        1e3 * peak
    );
    (largest / peak, rms / peak)
}

/// Measured: 4×1×4 28 % largest, 11 % RMS; 8×1×8 5.2 % and 2.2 %.
#[test]
fn centre_of_mass_of_the_shaken_box_converges_to_linear_theory() {
    let coarse = centre_of_mass_error(4, 4);
    let fine = centre_of_mass_error(8, 8);
    assert!(fine.0 < 0.053 && fine.1 < 0.022, "8×1×8: {fine:?}");
    // Halving the element size cuts the RMS error fivefold (measured 5.1); finer than
    // this it stalls near 2 % (docs/validation.md: the split first mode).
    assert!(coarse.1 > 4.0 * fine.1, "coarse {coarse:?}, fine {fine:?}");
}

/// The irrotationality penalty (a study, `liquid::rotation`) at 1e3 Pa lifts the deep
/// box's circulation modes out of the first mode's way. Measured: 4×1×4 then 8.2 %
/// largest and 3.1 % RMS, against 28 % and 11 % without.
#[test]
fn an_irrotationality_penalty_cuts_the_coarse_mesh_error() {
    let params = LiquidParams { rotation_penalty: 1e3, ..LiquidParams::default() };
    let (largest, rms) = centre_of_mass_error_with(4, 4, params);
    assert!(largest < 0.083 && rms < 0.031, "{largest} / {rms}");
}
