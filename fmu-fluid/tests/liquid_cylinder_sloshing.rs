//! The first transverse sloshing mode of the half-full truck tank (a horizontal circular
//! cylinder with flat ends, held by penalty contact) against linear potential theory,
//! from the tangent K (with the hydrostatic prestress) and M at the settled state.
//!
//! The mode is two-dimensional (uniform along the axis, which the flat ends allow), so
//! its theory is that of the half-full circular canal: ω² = λ₁ g / R with λ₁ the least
//! eigenvalue of ∫ ∇φ·∇ψ dA = λ ∫_F φ ψ dy over the half disk (φ odd in y, the
//! free surface F the diameter). [`half_disk_first_mode`] computes it by Rayleigh–Ritz
//! on polynomials: λ₁ = 1.355727, converged to 6 digits (the literature's 1.3557,
//! McIver 1989), and the mode's effective lateral mass, 0.56916 of the liquid's.

mod liquid_common;

use fluid::ancf_fidelity::FFR_PENALTIES;
use fluid::ancf_fidelity::{Coordinates, FfrPenalties};
use fluid::liquid::{LiquidParams, TankMesh, STANDARD_GRAVITY};
use fluid::tank::TankShape;
use liquid_common::{modes_at_rest, tank_body};
use nalgebra::{DMatrix, DVector};

/// λ₁ = ω² R / g of the half-full circular canal and the first mode's effective mass
/// over the liquid's, by Rayleigh–Ritz on the harmonic-free basis y^a z^b (a odd,
/// a + b ≤ 13: 49 functions) with Gauss quadrature in polar coordinates over the half
/// disk R = 1, z < 0. The surface integrals see only the b = 0 functions.
fn half_disk_first_mode() -> (f64, f64) {
    let basis: Vec<(i32, i32)> =
        (1..=13).step_by(2).flat_map(|a| (0..=13 - a).map(move |b| (a, b))).collect();
    let n = basis.len();
    let gauss = |m: usize| {
        // Gauss–Legendre on (0, 1) by the Golub–Welsch eigenvalues.
        let jacobi = DMatrix::from_fn(m, m, |i, j| {
            let k = i.max(j) as f64;
            if i.abs_diff(j) == 1 {
                k / (4.0 * k * k - 1.0).sqrt()
            } else {
                0.0
            }
        });
        let eig = jacobi.symmetric_eigen();
        (0..m)
            .map(|i| (0.5 * (eig.eigenvalues[i] + 1.0), eig.eigenvectors[(0, i)].powi(2)))
            .collect::<Vec<_>>()
    };
    let (mut k, mut s, mut g) =
        (DMatrix::<f64>::zeros(n, n), DMatrix::<f64>::zeros(n, n), DVector::<f64>::zeros(n));
    let pi = std::f64::consts::PI;
    let grad = |(a, b): (i32, i32), y: f64, z: f64| {
        let dy = a as f64 * y.powi(a - 1) * z.powi(b);
        let dz = if b == 0 { 0.0 } else { b as f64 * y.powi(a) * z.powi(b - 1) };
        (dy, dz)
    };
    for &(r, wr) in &gauss(24) {
        for &(u, wt) in &gauss(48) {
            let t = pi + pi * u;
            let (y, z, w) = (r * t.cos(), r * t.sin(), wr * wt * pi * r);
            let grads: Vec<(f64, f64)> = basis.iter().map(|&f| grad(f, y, z)).collect();
            for i in 0..n {
                for j in 0..n {
                    k[(i, j)] += w * (grads[i].0 * grads[j].0 + grads[i].1 * grads[j].1);
                }
            }
        }
    }
    for &(u, w) in &gauss(24) {
        let (y, w) = (2.0 * u - 1.0, 2.0 * w);
        let on_surface: Vec<f64> =
            basis.iter().map(|&(a, b)| if b == 0 { y.powi(a) } else { 0.0 }).collect();
        for i in 0..n {
            g[i] += w * y * on_surface[i];
            for j in 0..n {
                s[(i, j)] += w * on_surface[i] * on_surface[j];
            }
        }
    }
    // S c = μ K c with K definite (S is singular): λ₁ = 1 / μ_max.
    let l_inv = k.cholesky().expect("K definite").l().try_inverse().unwrap();
    let eig = (&l_inv * &s * l_inv.transpose()).symmetric_eigen();
    let top = eig.eigenvalues.imax();
    let c = l_inv.transpose() * eig.eigenvectors.column(top);
    let lambda = 1.0 / eig.eigenvalues[top];
    let area = 0.5 * pi;
    let fraction = lambda * g.dot(&c).powi(2) / ((c.transpose() * &s * &c)[0] * area);
    (lambda, fraction)
}

/// The settled truck liquid's lateral modes against the theory's first: each as
/// [ω / ω_th − 1, its lateral effective mass over the theory's − 1].
struct TransverseModes {
    /// The lowest mode with more than 5 % of the liquid's lateral effective mass.
    first: [f64; 2],
    /// The mode with the most of it (the sloshing mode, where the first is spurious).
    heaviest: [f64; 2],
    /// The lowest ω² over ω_th² (negative: statically unstable).
    lowest: f64,
}

fn transverse_modes(
    counts: [usize; 3],
    params: LiquidParams,
    coordinates: Coordinates,
) -> TransverseModes {
    let shape = TankShape::truck();
    let TankShape::Cylinder { radius, .. } = shape else { unreachable!() };
    let (lambda, theory_fraction) = half_disk_first_mode();
    let omega_th = (lambda * STANDARD_GRAVITY / radius).sqrt();
    let (mut body, q, _) =
        tank_body(TankMesh::new(shape, 0.5, counts).unwrap(), params, coordinates);
    let modes = modes_at_rest(&mut body, &q, 1);
    let w2 = &modes.omega_squared;
    let massive = || {
        (0..w2.len())
            .filter(|&i| w2[i] > 1e-2 * omega_th * omega_th && modes.mass_fraction[i] > 0.05)
    };
    let first = massive().min_by(|&a, &b| w2[a].total_cmp(&w2[b])).expect("a sloshing mode");
    let heaviest = massive()
        .max_by(|&a, &b| modes.mass_fraction[a].total_cmp(&modes.mass_fraction[b]))
        .expect("a sloshing mode");
    let lowest = w2.iter().copied().fold(f64::INFINITY, f64::min) / (omega_th * omega_th);
    // Where else the lateral mass sits below 2 ω_th (a split sloshing mode shows here).
    let mut band: Vec<(f64, f64)> = (0..w2.len())
        .filter(|&i| w2[i] > 0.0 && w2[i] < 4.0 * omega_th * omega_th)
        .filter(|&i| modes.mass_fraction[i] > 0.01)
        .map(|i| (w2[i].sqrt(), modes.mass_fraction[i]))
        .collect();
    band.sort_by(|a, b| a.0.total_cmp(&b.0));
    eprintln!("modes below 2 ω_th with over 1 % of the lateral mass (ω, mass): {band:.3?}");
    let error =
        |i: usize| [w2[i].sqrt() / omega_th - 1.0, modes.mass_fraction[i] / theory_fraction - 1.0];
    eprintln!(
        "{coordinates:?} {counts:?}, k_r {:.0e} Pa, k_n {:.0e} Pa, k_h {:.0e} Pa: ω = {:.4} rad/s against {omega_th:.4} \
         ({:+.2} %), effective mass {:.4} against {theory_fraction:.4}, lowest ω²/ω_th² \
         {lowest:.2e}; K asymmetry {:.1e}",
        params.rotation_penalty,
        params.node_rotation_penalty,
        params.hourglass_penalty,
        w2[first].sqrt(),
        100.0 * error(first)[0],
        modes.mass_fraction[first],
        modes.asymmetry
    );
    TransverseModes { first: error(first), heaviest: error(heaviest), lowest }
}

#[test]
fn the_rayleigh_ritz_theory_is_the_literature_value() {
    let (lambda, fraction) = half_disk_first_mode();
    assert!((lambda - 1.355727).abs() < 1e-6, "{lambda}");
    assert!((fraction - 0.56916).abs() < 1e-5, "{fraction}");
}

/// The thesis's 48-element mesh: −0.36 % in frequency, −0.2 % in effective mass.
#[test]
fn ancf_truck_tank_sloshes_at_the_half_full_canal_frequency() {
    let modes = transverse_modes([6, 4, 2], LiquidParams::default(), Coordinates::Ancf);
    let [omega, mass] = modes.first;
    // Bounds the errors may not grow past (measured −0.36 %, −0.2 %), one-sided.
    assert!(omega.abs() < 0.0037, "{omega:e}");
    assert!(mass.abs() < 3e-3, "{mass:e}");
    assert_eq!(modes.first, modes.heaviest);
    // The isochoric near-zero modes of the ANCF liquid (docs/validation.md), no worse.
    assert!(modes.lowest > -4e-4, "{:e}", modes.lowest);
}

fn ffr(penalties: FfrPenalties) -> LiquidParams {
    Coordinates::AncfFfr.liquid_params(LiquidParams::default(), penalties)
}

/// The thesis's 112-element ANCF/FFR mesh (14 × 4 × 2, 1,350 coordinates) with
/// fluid.fmu's default penalties: statically stable, but four elements across a half
/// disk split the lateral mass. A spurious mode at 2.42 rad/s (−40 %) takes 18 % of
/// the theory's, the wall layer turning about the axis against the core (the wall
/// nodes' gradients follow the wall, so nothing holds that turn but gravity), and the
/// sloshing mode is 14.5 % stiff with 72 % of it. Refined they merge
/// (`ancf_ffr_truck_tank_sloshes_within_3_percent_refined`). Tying the wall nodes to
/// their element's turn too kept one mode (+9.7 %) but held the steady tilt
/// (`liquid_cylinder`); the irrotationality penalty at 1e4 Pa in place of both
/// penalties was 22.7 % stiff.
#[test]
fn ancf_ffr_truck_tank_is_stable_and_splits_its_sloshing_mode() {
    let modes = transverse_modes([14, 4, 2], ffr(FFR_PENALTIES), Coordinates::AncfFfr);
    let ([omega, mass], [slosh, slosh_mass]) = (modes.first, modes.heaviest);
    // One-sided: neither mode may move further from the theory than measured (the
    // spurious one −39.6 % with −82.3 % of the mass, the sloshing one +14.5 % with −27.8 %).
    assert!(omega > -0.397, "{omega:e}");
    assert!(mass > -0.824, "{mass:e}");
    assert!(slosh < 0.146, "{slosh:e}");
    assert!(slosh_mass > -0.279, "{slosh_mass:e}");
    assert!(modes.lowest > 0.033, "{:e}", modes.lowest);
    let earlier = FfrPenalties { rotation: 1e4, node_rotation: 0.0, hourglass: 0.0, barrier: 0.0 };
    let [omega, _] = transverse_modes([14, 4, 2], ffr(earlier), Coordinates::AncfFfr).first;
    assert!(omega < 0.228, "{omega:e}");
}

/// Issue 6's sloshing check on 14 × 8 × 4 (4,050 coordinates): one transverse mode,
/// 2.6 % stiff with its effective mass 4.6 % short; no other mode below 2 ω_th has
/// 1 % of the lateral mass.
#[test]
#[ignore = "two minutes: a dense eigen-solve of 4,050 coordinates"]
fn ancf_ffr_truck_tank_sloshes_within_3_percent_refined() {
    let modes = transverse_modes([14, 8, 4], ffr(FFR_PENALTIES), Coordinates::AncfFfr);
    let [omega, mass] = modes.first;
    // Measured +2.5 to 2.6 % and −4.6 %: bounds the errors may not grow past.
    assert!(omega.abs() < 0.026, "{omega:e}");
    assert!(mass.abs() < 0.047, "{mass:e}");
    assert_eq!(modes.first, modes.heaviest);
    assert!(modes.lowest > 0.019, "{:e}", modes.lowest);
}

/// The ANCF/FFR cross-section refined: `cargo test --release -p fmu-fluid --test
/// liquid_cylinder_sloshing ffr_refinement_table -- --ignored --nocapture`.
#[test]
#[ignore = "five minutes: dense eigen-solves of up to 4,050 coordinates"]
fn ffr_refinement_table() {
    for counts in [[14, 4, 2], [14, 6, 3], [14, 8, 4]] {
        transverse_modes(counts, ffr(FFR_PENALTIES), Coordinates::AncfFfr);
    }
}

/// The ANCF cross-section refined (docs/validation.md): `cargo test --release -p
/// fmu-fluid --test liquid_cylinder_sloshing -- --ignored --nocapture` (dense
/// eigen-solves of 2,352 and 3,780 coordinates, minutes).
#[test]
#[ignore = "minutes: dense eigen-solves of up to 3,780 coordinates"]
fn ancf_refinement_table() {
    for counts in [[6, 8, 4], [6, 6, 3]] {
        transverse_modes(counts, LiquidParams::default(), Coordinates::Ancf);
    }
}
