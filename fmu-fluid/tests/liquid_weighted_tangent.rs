//! The Newton matrix as the integrator assembles it: each element forms its
//! w_D D + w_K K before the scatter (`TangentForm::Weighted`, half the products of K
//! and D apart). It must equal the separately assembled blocks, weighted, for every
//! force the element carries: the pointwise and the mean-dilatation penalty, the
//! viscous stress, the irrotationality penalty, and contact with friction, in ANCF
//! and ANCF/FFR coordinates.

mod liquid_common;

use dynamics::{AlphaCoefficients, Block, Point};
use fluid::ancf_fidelity::FFR_PENALTIES;
use fluid::ancf_fidelity::{Coordinates, RHO_INF};
use fluid::liquid::{BlockSink, LiquidBody, LiquidParams, TankMesh, WallConditions};
use fluid::tank::TankShape;
use liquid_common::{box_body, box_body_ffr, contact_body, tumbling, Lcg};
use nalgebra::DMatrix;

/// The Newton weights (M, D, K) of fluid.fmu's 10 ms generalized-alpha step: 1, γ', β'.
fn weights() -> [f64; 3] {
    let (bp, gp) = AlphaCoefficients::from_rho_inf(RHO_INF).newton_weights(0.01);
    [1.0, gp, bp]
}

/// Largest difference measured: 4.0e-16 of the largest entry (the ANCF box), the
/// rounding of the two summation orders; faer's products fuse multiply-adds on some
/// CPUs and not on others, so the bound leaves a factor 2.5.
const TOL: f64 = 1e-15;

/// A dense sink that sums the weighted blocks, as `dynamics::Tangent` does.
struct WeightedDense {
    weights: [f64; 3],
    matrix: DMatrix<f64>,
}

impl BlockSink for WeightedDense {
    fn add(&mut self, block: Block, i: usize, j: usize, value: f64) {
        self.matrix[(i, j)] += self.weights[block as usize] * value;
    }

    fn weights(&self) -> Option<[f64; 3]> {
        Some(self.weights)
    }

    fn add_weighted(&mut self, i: usize, j: usize, value: f64) {
        self.matrix[(i, j)] += value;
    }
}

/// max |weighted − Σ w_b (block b)| / max |Σ w_b (block b)| at a perturbed moving
/// state, with every `z_stride`-th coordinate from the third (the nodes' heights)
/// pushed `into_wall` metres down so that contact is active in curved tanks; and the
/// largest penetration there.
fn weighted_error(body: &mut LiquidBody, z_stride: usize, into_wall: f64) -> (f64, f64) {
    body.set_motion(tumbling());
    let n = body.free_count();
    let mut rng = Lcg(11);
    let q: Vec<f64> = body
        .reference_coordinates()
        .iter()
        .zip(rng.vector(n, 1e-3))
        .enumerate()
        .map(|(i, (x, d))| x + d - if i % z_stride == 2 { into_wall } else { 0.0 })
        .collect();
    let (v, a) = (rng.vector(n, 0.2), rng.vector(n, 1.0));
    let x = Point { q: &q, v: &v, vdot: &a, lambda: &[] };
    let blocks = body.matrices(&x).unwrap();
    let expected = [Block::Mass, Block::Damping, Block::Stiffness]
        .iter()
        .zip(weights())
        .fold(DMatrix::zeros(n, n), |sum, (&b, w)| sum + blocks.dense(b) * w);
    let mut sink = WeightedDense { weights: weights(), matrix: DMatrix::zeros(n, n) };
    body.assemble(&x, &mut sink).unwrap();
    let penetration = body.contact_summary(&q).map_or(0.0, |s| s.max_penetration);
    ((sink.matrix - &expected).amax() / expected.amax(), penetration)
}

/// The truck tank half full, meshed `counts`, held by contact, in `coordinates`.
fn truck(counts: [usize; 3], coordinates: Coordinates) -> LiquidBody {
    let mesh = TankMesh::new(TankShape::truck(), 0.5, counts).unwrap();
    let liquid = coordinates.liquid_params(LiquidParams::default(), FFR_PENALTIES);
    contact_body(mesh, liquid, coordinates)
}

#[test]
fn ancf_box_weighted_matrix_is_the_weighted_blocks() {
    let (error, _) = weighted_error(&mut box_body(0.5, [2, 1, 2], LiquidParams::default()), 1, 0.0);
    eprintln!("ANCF box: {error:.1e}");
    assert!(error < TOL, "{error:e}");
}

#[test]
fn ffr_box_weighted_matrix_is_the_weighted_blocks() {
    let params = Coordinates::AncfFfr.liquid_params(LiquidParams::default(), FFR_PENALTIES);
    let mut body = box_body_ffr(0.5, [2, 1, 2], params, WallConditions::Exact);
    let (error, _) = weighted_error(&mut body, 1, 0.0);
    eprintln!("ANCF/FFR box: {error:.1e}");
    assert!(error < TOL, "{error:e}");
}

#[test]
fn truck_tank_weighted_matrix_with_friction_is_the_weighted_blocks() {
    for (coordinates, node_stride) in [(Coordinates::Ancf, 12), (Coordinates::AncfFfr, 6)] {
        let mut body = truck([2, 2, 1], coordinates);
        let (error, penetration) = weighted_error(&mut body, node_stride, 5e-3);
        eprintln!("truck, {coordinates:?}: {error:.1e}, penetration {penetration:.1e} m");
        assert!(penetration > 1e-3, "no contact: {penetration:e}");
        assert!(error < TOL, "{coordinates:?}: {error:e}");
    }
}
