//! Shared set-up of the liquid tests: box tanks, settling, finite differences.
#![allow(dead_code)]

use dynamics::{Point, System};
use fluid::liquid::TankMotion;
use fluid::liquid::{
    settle, BoxMesh, Contact, ContactParams, Dofs, LiquidBody, LiquidParams, SettleParams,
    SettleReport, TankMesh, WallConditions,
};
use nalgebra::{DMatrix, UnitQuaternion, Vector3};

/// Box tank length and width \[m\] (the sloshing box of DESIGN.md: L = 1 m).
pub const LENGTH: f64 = 1.0;
/// Tank height \[m\]: room above the deepest fill tested.
pub const HEIGHT: f64 = 1.0;

/// The liquid block of a 1 m × 1 m × 1 m box tank filled to `depth`.
pub fn box_block(depth: f64, counts: [usize; 3]) -> BoxMesh {
    BoxMesh::in_box_tank(LENGTH, LENGTH, HEIGHT, depth, counts)
}

pub fn box_body(depth: f64, counts: [usize; 3], params: LiquidParams) -> LiquidBody {
    LiquidBody::box_tank(&box_block(depth, counts), params).expect("valid box mesh")
}

/// The thesis truck tank half full, meshed `counts` to conform to it and held by
/// contact (as fluid.fmu builds it), settled hydrostatically: the body and its q.
pub fn truck_body(counts: [usize; 3]) -> (LiquidBody, Vec<f64>) {
    let mesh = TankMesh::new(TankMesh::truck().shape, 0.5, counts).unwrap();
    let built = mesh.build().unwrap();
    let params = ContactParams { reference_gaps: true, ..ContactParams::default() };
    let contact = Contact::new(&built, mesh.shape, params).unwrap();
    let dofs = Dofs::from_mask(&vec![false; built.coordinate_count()]);
    let mut body = LiquidBody::with_contact(built, dofs, LiquidParams::default(), contact).unwrap();
    let mut q = body.reference_coordinates();
    let p = SettleParams { initial_shift: 1e4, ..SettleParams::default() };
    settle(&mut body, &mut q, &p).expect("settles");
    (body, q)
}

/// The same block in ANCF/FFR coordinates, the walls as reference conditions.
pub fn box_body_ffr(
    depth: f64,
    counts: [usize; 3],
    params: LiquidParams,
    conditions: WallConditions,
) -> LiquidBody {
    LiquidBody::box_tank_ffr(&box_block(depth, counts), params, conditions).expect("valid box")
}

/// The hydrostatic state from the stress-free block.
pub fn hydrostatic(body: &mut LiquidBody) -> (Vec<f64>, SettleReport) {
    let mut q = body.reference_coordinates();
    let report = settle(body, &mut q, &SettleParams::default()).expect("hydrostatic settle");
    (q, report)
}

/// A point at rest.
pub fn at_rest<'a>(q: &'a [f64], zero: &'a [f64]) -> Point<'a> {
    Point { q, v: zero, vdot: zero, lambda: &[] }
}

/// A spinning, tumbling tank: every inertial term nonzero.
pub fn tumbling() -> TankMotion {
    TankMotion {
        orientation: UnitQuaternion::from_euler_angles(0.2, -0.1, 0.7),
        acceleration: Vector3::new(1.0, -2.0, 0.5),
        angular_velocity: Vector3::new(0.3, -0.5, 0.8),
        angular_acceleration: Vector3::new(-1.0, 0.4, 0.6),
        ..TankMotion::default()
    }
}

/// Deterministic pseudo-random numbers in [-1, 1).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    pub fn vector(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| scale * self.next()).collect()
    }
}

/// Which variable a finite-difference Jacobian is taken by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrt {
    Q,
    V,
    Vdot,
}

/// ∂r/∂(wrt) at (q, v, vdot) by central differences with step `h`.
pub fn fd_jacobian(
    body: &mut LiquidBody,
    q: &[f64],
    v: &[f64],
    a: &[f64],
    wrt: Wrt,
    h: f64,
) -> DMatrix<f64> {
    let n = q.len();
    let mut jac = DMatrix::zeros(n, n);
    let (mut rp, mut rm) = (vec![0.0; n], vec![0.0; n]);
    let mut x = [q.to_vec(), v.to_vec(), a.to_vec()];
    let k = match wrt {
        Wrt::Q => 0,
        Wrt::V => 1,
        Wrt::Vdot => 2,
    };
    for j in 0..n {
        let x0 = x[k][j];
        for (sign, out) in [(1.0, &mut rp), (-1.0, &mut rm)] {
            x[k][j] = x0 + sign * h;
            let p = Point { q: &x[0], v: &x[1], vdot: &x[2], lambda: &[] };
            body.residual(0.0, &p, out).expect("residual");
        }
        x[k][j] = x0;
        for i in 0..n {
            jac[(i, j)] = (rp[i] - rm[i]) / (2.0 * h);
        }
    }
    jac
}

/// max |A − B| / max |B|.
pub fn relative_error(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax().max(f64::MIN_POSITIVE)
}
