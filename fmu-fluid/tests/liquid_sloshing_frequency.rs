//! The first lateral sloshing mode of the box (L = 1 m, walls imposed exactly) against
//! the linear theory ω² = g k tanh(k h), k = π/L, from the tangent K (with the
//! hydrostatic prestress) and M at the settled state, by a dense generalized
//! eigen-solve on the free coordinates.
//!
//! The sloshing mode is the lowest one with an effective mass in x above 5 % of the
//! liquid's (the first mode has 47 % at depth 0.5 m, 26 % at 1 m), Γ² with
//! Γ = ∫ ρ u_x dV = Σ_J m̂_J φ_J,x (the mode's x momentum; φ M-normalized, fixed
//! coordinates zero): the isochoric spurious modes keep the free surface flat and so
//! move no mass sideways (∫ u_x dV = ∫_top x u_z dA); the acoustic modes that carry the
//! impulsive mass lie three orders of magnitude higher.
//!
//! Measured (4×4×4 penalty points, k = 1e8): depth 0.5 m −0.24 % (2×1×1), −0.25 %
//! (4×1×2), −0.26 % (6×1×2), −0.44 % (8×1×4, release table); depth 0.2 m +0.001 %
//! (2×1×1), −0.010 % (4×1×1, 6×1×1). The error does not go to zero under refinement:
//! it plateaus near −0.25 % and grows slowly with the number of spurious modes (9 near
//! zero on 2×1×1, 18 on 4×1×2, 36 on 8×1×4, about half with ω² < 0), which mix into
//! the sloshing mode (its effective mass falls below theory on the fine meshes). The
//! penalty is not locking: k = 1e8, 1e9, 1e10 give −0.254, −0.251, −0.251 %.

mod liquid_common;

use fluid::ancf_fidelity::{FfrPenalties, FFR_PENALTIES};
use fluid::liquid::{LiquidParams, PressureSpace, WallConditions, STANDARD_GRAVITY};
use liquid_common::{box_body, box_body_ffr, hydrostatic, modes_at_rest, Modes, LENGTH};

/// What the eigen-analysis of one mesh found.
#[derive(Debug)]
struct Spectrum {
    /// ω of the sloshing mode \[rad/s\].
    omega: f64,
    /// Its effective x-mass over the liquid mass.
    mass_fraction: f64,
    /// Modes with |ω²| < 1e-2 ω_theory² (zero or near-zero: no restoring force).
    near_zero: usize,
    /// Of those, with ω² < 0.
    negative: usize,
    /// Modes strictly between the near-zero ones and the sloshing mode.
    between: usize,
    /// The smallest ω² over the theory's ω² (negative: a statically unstable mode).
    lowest: f64,
}

/// Effective mass of the first mode over the liquid mass, 8 tanh(kh) / (π³ h/L).
fn theory_mass_fraction(depth: f64) -> f64 {
    let pi = std::f64::consts::PI;
    8.0 * (pi * depth / LENGTH).tanh() / (pi.powi(3) * depth / LENGTH)
}

fn theory(depth: f64) -> f64 {
    let k = std::f64::consts::PI / LENGTH;
    (STANDARD_GRAVITY * k * (k * depth).tanh()).sqrt()
}

/// The box's liquid in ANCF coordinates (walls as fixed coordinates) or ANCF/FFR ones.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Coordinates {
    Ancf,
    Ffr(WallConditions),
}

fn spectrum(depth: f64, counts: [usize; 3], params: LiquidParams) -> Spectrum {
    spectrum_of(depth, counts, params, Coordinates::Ancf)
}

fn spectrum_of(
    depth: f64,
    counts: [usize; 3],
    params: LiquidParams,
    coordinates: Coordinates,
) -> Spectrum {
    let mut body = match coordinates {
        Coordinates::Ancf => box_body(depth, counts, params),
        Coordinates::Ffr(walls) => box_body_ffr(depth, counts, params, walls),
    };
    let (q, _) = hydrostatic(&mut body);
    let modes = modes_at_rest(&mut body, &q, 0);
    assert!(modes.asymmetry < 1e-12, "K not symmetric at rest: {:e}", modes.asymmetry);
    classify(&modes, theory(depth))
}

fn classify(modes: &Modes, omega_th: f64) -> Spectrum {
    let (values, fraction) = (&modes.omega_squared, |i: usize| modes.mass_fraction[i]);
    let threshold = 1e-2 * omega_th * omega_th;
    // Eigenvalues come unsorted from nalgebra.
    let slosh = (0..values.len())
        .filter(|&i| values[i] > threshold && fraction(i) > 0.05)
        .min_by(|&a, &b| values[a].total_cmp(&values[b]))
        .expect("a sloshing mode");
    let lambda = values[slosh];
    let near_zero = values.iter().filter(|v| v.abs() < threshold).count();
    let negative = values.iter().filter(|v| **v <= -threshold).count()
        + values.iter().filter(|v| **v < 0.0 && v.abs() < threshold).count();
    let between = values.iter().filter(|v| **v >= threshold && **v < lambda).count();
    let lowest = values.iter().copied().fold(f64::INFINITY, f64::min) / (omega_th * omega_th);
    Spectrum {
        omega: lambda.sqrt(),
        mass_fraction: fraction(slosh),
        near_zero,
        negative,
        between,
        lowest,
    }
}

fn study(depth: f64, meshes: &[[usize; 3]], tolerance: &[f64]) {
    study_with(depth, meshes, tolerance, Coordinates::Ancf, LiquidParams::default());
}

fn study_with(
    depth: f64,
    meshes: &[[usize; 3]],
    tolerance: &[f64],
    coordinates: Coordinates,
    p: LiquidParams,
) {
    let omega_th = theory(depth);
    for (counts, tol) in meshes.iter().zip(tolerance) {
        let s = spectrum_of(depth, *counts, p, coordinates);
        let error = s.omega / omega_th - 1.0;
        eprintln!(
            "{coordinates:?}, pressure {:?} (+ {:.0e} Pa pointwise), depth {depth} m, mesh {counts:?}: ω = {:.5} rad/s vs theory \
             {omega_th:.5} (error {:+.3} %), effective mass {:.3} m (theory {:.3}); {} \
             near-zero modes ({} with ω² < 0), {} modes between, lowest ω²/ω_th² {:.2e}",
            p.pressure,
            p.stabilization_penalty,
            s.omega,
            100.0 * error,
            s.mass_fraction,
            theory_mass_fraction(depth),
            s.near_zero,
            s.negative,
            s.between,
            s.lowest
        );
        assert!(error.abs() < *tol, "mesh {counts:?}: error {error:e} above {tol}");
        let mass_error = s.mass_fraction / theory_mass_fraction(depth) - 1.0;
        assert!(mass_error.abs() < 10.0 * tol, "mesh {counts:?}: effective mass {s:?}");
    }
}

/// DESIGN.md: 0.3 % for 2×1×1 and 4×1×2 at depth 0.5 m with 4×4×4 penalty points.
#[test]
fn first_mode_at_depth_half_metre_converges_under_refinement() {
    study(0.5, &[[1, 1, 1], [2, 1, 1], [4, 1, 2], [6, 1, 2]], &[0.10, 0.005, 0.005, 0.005]);
}

/// DESIGN.md: 0.01 % at depth 0.2 m.
#[test]
fn first_mode_at_depth_fifth_metre_converges_under_refinement() {
    study(0.2, &[[1, 1, 1], [2, 1, 1], [4, 1, 1], [6, 1, 1]], &[0.10, 0.002, 0.002, 0.002]);
}

/// The wider table behind the figures of the report (release build: dense eigen of up
/// to ~1,500 coordinates): `cargo test --release -p fmu-fluid --test
/// liquid_sloshing_frequency -- --ignored --nocapture`.
#[test]
#[ignore = "minutes in a debug build; run with --release for the refinement table"]
fn refinement_table() {
    for (depth, meshes) in [
        (0.5, vec![[2, 1, 2], [2, 1, 3], [4, 1, 3], [4, 1, 4], [8, 1, 4], [2, 2, 2], [3, 3, 3]]),
        (0.2, vec![[8, 1, 1], [4, 1, 2], [2, 2, 2]]),
        (1.0, vec![[2, 1, 2], [4, 1, 4]]),
    ] {
        study(depth, &meshes, &vec![0.05; meshes.len()]);
    }
    for k in [1e8, 1e9, 1e10] {
        let s =
            spectrum(0.5, [4, 1, 2], LiquidParams { bulk_penalty: k, ..LiquidParams::default() });
        eprintln!(
            "k = {k:e}: ω error {:+.3} %, {} near-zero",
            100.0 * (s.omega / theory(0.5) - 1.0),
            s.near_zero
        );
    }
    for order in [2, 3, 5] {
        let p =
            LiquidParams { penalty_order: order, viscous_order: order, ..LiquidParams::default() };
        let s = spectrum(0.5, [4, 1, 2], p);
        eprintln!(
            "penalty {order}^3 points: ω error {:+.3} %, {s:?}",
            100.0 * (s.omega / theory(0.5) - 1.0)
        );
    }
}

/// ANCF/FFR coordinates (thesis Ch. 4) with the walls held exactly: their coordinates
/// are a subspace of the ANCF walls-only ones (the in-plane gradients only turn about
/// the wall normal), so by Rayleigh–Ritz the sloshing mode cannot fall below ANCF's on
/// the same mesh. It does not come near the theory: the gradients cannot stretch, and
/// the pointwise penalty then locks the isochoric sloshing shape. Measured ω/ω_th at
/// depth 0.5 m: 31.8 (2×1×1), 44.9 (4×1×2), 68.9 (8×1×4), rising under refinement.
#[test]
fn ffr_exact_walls_bound_the_ancf_mode_from_above_and_lock() {
    let depth = 0.5;
    for (counts, ratio) in [([2, 1, 1], 31.8), ([4, 1, 2], 44.9)] {
        let p = LiquidParams::default();
        let ffr = spectrum_of(depth, counts, p, Coordinates::Ffr(WallConditions::Exact));
        let ancf = spectrum_of(depth, counts, p, Coordinates::Ancf);
        eprintln!("{counts:?}: ANCF/FFR ω = {:.3} rad/s, ANCF {:.4}", ffr.omega, ancf.omega);
        assert!(ffr.omega > ancf.omega, "{counts:?}: {ffr:?} below {ancf:?}");
        let measured = ffr.omega / theory(depth);
        assert!((measured / ratio - 1.0).abs() < 2e-3, "{counts:?}: ω/ω_th {measured}");
        assert!(ffr.lowest > 0.0, "{counts:?}: an unstable mode {ffr:?}");
    }
}

/// The ANCF/FFR study behind docs/validation.md: the wall conditions and the pressure
/// spaces of the penalty, under refinement. Table 4.2's conditions with the mean
/// dilatation do not even settle (2.9e3 N left after 200 iterations on 2×1×1), so
/// that pair is left out. `cargo test --release -p fmu-fluid --test
/// liquid_sloshing_frequency ffr_refinement_table -- --ignored --nocapture`.
#[test]
#[ignore = "two minutes in release: dense eigen-solves of up to 1,800 coordinates"]
fn ffr_refinement_table() {
    let meshes = [[2, 1, 1], [4, 1, 2], [8, 1, 4], [12, 1, 6], [16, 1, 8], [24, 1, 8]];
    let loose = [f64::INFINITY; 6];
    let variants = [
        (WallConditions::Exact, PressureSpace::Pointwise, 0.0),
        (WallConditions::Exact, PressureSpace::Constant, 0.0),
        (WallConditions::Exact, PressureSpace::Linear, 0.0),
        (WallConditions::Exact, PressureSpace::Linear, 1e5),
        (WallConditions::Translations, PressureSpace::Pointwise, 0.0),
    ];
    for (walls, pressure, stabilization_penalty) in variants {
        let p = LiquidParams { pressure, stabilization_penalty, ..LiquidParams::default() };
        for depth in [0.5, 0.2] {
            study_with(depth, &meshes, &loose, Coordinates::Ffr(walls), p);
        }
    }
}

/// The irrotationality penalty (`liquid::rotation`, a study) in the deep box (depth
/// 1 m, 4×1×4), where the circulation modes split the first mode without it
/// (docs/validation.md). Measured at 1e3 Pa: no near-zero mode left (the lowest ω² is
/// +0.34 ω_th²), the first mode +0.61 % with 0.249 of the mass (theory 0.257).
#[test]
fn an_irrotationality_penalty_lifts_the_circulation_modes_of_the_deep_box() {
    let (depth, counts) = (1.0, [4, 1, 4]);
    let plain = spectrum(depth, counts, LiquidParams::default());
    let p = LiquidParams { rotation_penalty: 1e3, ..LiquidParams::default() };
    let lifted = spectrum(depth, counts, p);
    eprintln!("without: {plain:?}\nwith 1e3 Pa: {lifted:?}");
    assert!(plain.near_zero > 0 && lifted.near_zero == 0, "{plain:?} {lifted:?}");
    assert!(lifted.lowest > 0.3, "{lifted:?}");
    let error = lifted.omega / theory(depth) - 1.0;
    assert!(error.abs() < 0.007, "first mode {error:e}");
    let mass = lifted.mass_fraction / theory_mass_fraction(depth) - 1.0;
    assert!(mass.abs() < 0.04, "effective mass {mass:e}");
}

/// The irrotationality penalty (`liquid::rotation`) on the ANCF/FFR coordinates with
/// one volume constraint an element (mean dilatation), whose hydrostatic state is
/// statically unstable without it (`ffr_refinement_table`): exact walls, depths 0.5 and
/// 0.2 m. The record of the earlier element, for docs/validation.md: `cargo test
/// --release -p fmu-fluid --test liquid_sloshing_frequency ffr_rotation_penalty_table
/// -- --ignored --nocapture`.
#[test]
#[ignore = "a study: dense eigen-solves of up to 1,800 coordinates"]
fn ffr_rotation_penalty_table() {
    for rotation_penalty in [0.0, 3e3, 1e4, 3e4] {
        let penalties = FfrPenalties {
            rotation: rotation_penalty,
            node_rotation: 0.0,
            hourglass: 0.0,
            barrier: 0.0,
        };
        ffr_study(penalties, &[0.5, 0.2]);
    }
}

/// The box in fluid.fmu's ANCF/FFR element, exact walls, over three meshes at `depths`.
fn ffr_study(penalties: FfrPenalties, depths: &[f64]) {
    ffr_study_with(penalties, depths, FFR_EXACT);
}

fn ffr_study_with(penalties: FfrPenalties, depths: &[f64], walls: Coordinates) {
    let meshes = [[4, 1, 2], [8, 1, 4], [16, 1, 8]];
    let p = ffr_params(penalties);
    eprintln!("{penalties:?}");
    for &depth in depths {
        study_with(depth, &meshes, &[f64::INFINITY; 3], walls, p);
    }
}

const FFR_EXACT: Coordinates = Coordinates::Ffr(WallConditions::Exact);

/// fluid.fmu's ANCF/FFR liquid parameters with `penalties`.
fn ffr_params(penalties: FfrPenalties) -> LiquidParams {
    fluid::ancf_fidelity::Coordinates::AncfFfr.liquid_params(LiquidParams::default(), penalties)
}

/// fluid.fmu's ANCF/FFR element (one pressure an element, the node-rotation and
/// hourglass penalties of `liquid::stabilization`), exact walls: statically stable at
/// every depth, and the first mode converges under refinement, about fourfold a
/// halving. Measured (error at 4 × 1 × 2 and 8 × 1 × 4; lowest ω²/ω_th²): depth 0.5 m
/// +5.65 %, +1.28 % (1.12, 1.03); 0.2 m +2.68 %, +0.58 % (1.05, 1.01); 16 × 1 × 8
/// (`ffr_stabilization_table`): +0.29 %, +0.13 %.
#[test]
fn stabilized_ffr_box_is_stable_and_converges() {
    let meshes = [[4, 1, 2], [8, 1, 4]];
    let p = ffr_params(FFR_PENALTIES);
    for (depth, errors) in [(0.5, [0.0565, 0.0128]), (0.2, [0.0268, 0.0058])] {
        let spectra: Vec<Spectrum> =
            meshes.iter().map(|&counts| spectrum_of(depth, counts, p, FFR_EXACT)).collect();
        for (s, expected) in spectra.iter().zip(errors) {
            let error = s.omega / theory(depth) - 1.0;
            eprintln!("depth {depth} m: {s:?}, error {error:+.4e}");
            assert!((error / expected - 1.0).abs() < 0.01, "{error:e} against {expected:e}");
            assert!(s.lowest > 1.0, "an unstable or soft mode: {s:?}");
            assert!(s.near_zero == 0 && s.between == 0, "{s:?}");
        }
        let mass = spectra[1].mass_fraction / theory_mass_fraction(depth) - 1.0;
        assert!(mass.abs() < 0.031, "effective mass {mass:e}");
    }
}

/// The penalties swept, for docs/validation.md: `cargo test --release -p fmu-fluid
/// --test liquid_sloshing_frequency ffr_stabilization_table -- --ignored --nocapture`.
#[test]
#[ignore = "a study: dense eigen-solves of up to 1,800 coordinates"]
fn ffr_stabilization_table() {
    let default = FFR_PENALTIES;
    ffr_study(default, &[0.2, 0.5, 0.8, 1.0]);
    for hourglass in [0.0, 1e1, 3e1, 1e3] {
        ffr_study(FfrPenalties { hourglass, ..default }, &[0.5]);
    }
    for node_rotation in [0.0, 1e4, 1e6, 1e7] {
        ffr_study(FfrPenalties { node_rotation, ..default }, &[0.5]);
    }
    // Table 4.2's walls (normal translations held only).
    ffr_study_with(default, &[0.5, 0.2], Coordinates::Ffr(WallConditions::Translations));
}
