//! Fluid–tank penalty contact (thesis Sec. 2.5, 3.3, 4.4): geometry of the three tank
//! shapes, the analytic (dual-number) tangent against central differences, the wall's
//! viscous layer and the thesis's friction opposing slip, no force away from the wall,
//! and a liquid block held by contact alone settling to the hydrostatic wrench.

mod liquid_common;

use dynamics::port::scalar_first;
use dynamics::{Block, Point};
use fluid::liquid::contact::geometry::max_penetration;
use fluid::liquid::contact::surface::boundary_faces;
use fluid::liquid::{
    settle, BoxMesh, Contact, ContactLaw, ContactParams, Dofs, LiquidBody, LiquidParams,
    SettleParams, TankMotion, NODE_DOFS, STANDARD_GRAVITY,
};
use fluid::tank::TankShape;
use liquid_common::{at_rest, fd_jacobian, relative_error, Lcg, Wrt};
use nalgebra::{UnitQuaternion, Vector3};

/// Central-difference step \[m, m/s\]: the law is smooth (δ^1.5, square roots) away
/// from δ = 0, so truncation ~h² and rounding ~ε/h balance near 1e-6.
const FD_STEP: f64 = 1e-6;
/// Tolerance on max |analytic − fd| / max |fd| per block.
const TOL: f64 = 1e-6;

/// The box tank of the sloshing box: 1 m × 1 m × 1 m.
const BOX: TankShape = TankShape::Box { length: 1.0, width: 1.0, height: 1.0 };

/// Every term of the law: the thesis's friction, and a viscous layer exaggerated (a
/// hundred thousand times water's) with a band wide enough that the perturbed points
/// sit in it, so that its tangent terms show against the normal pressure's.
fn every_term() -> ContactParams {
    ContactParams {
        friction: THESIS_FRICTION,
        wall_shear: 1e5,
        wall_band: 5e-3,
        ..Default::default()
    }
}

/// The thesis's Coulomb coefficient (Sec. 3.3.1).
const THESIS_FRICTION: f64 = 0.5;

/// A body of `block` with nothing fixed, held by contact with `tank` only.
fn contact_body(block: &BoxMesh, tank: TankShape, liquid: LiquidParams) -> LiquidBody {
    contact_body_with(block, tank, liquid, ContactParams::default())
}

fn contact_body_with(
    block: &BoxMesh,
    tank: TankShape,
    liquid: LiquidParams,
    params: ContactParams,
) -> LiquidBody {
    let mesh = block.build().unwrap();
    let contact = Contact::new(&mesh, tank, params).unwrap();
    let dofs = Dofs::from_mask(&vec![false; mesh.coordinate_count()]);
    LiquidBody::with_contact(mesh, dofs, liquid, contact).unwrap()
}

/// Only the contact: no internal forces, no gravity (the residual is −Q_c).
fn contact_only() -> LiquidParams {
    LiquidParams { bulk_penalty: 0.0, volume_damping: 0.0, viscosity: 0.0, ..Default::default() }
}

fn weightless(body: &mut LiquidBody) {
    body.set_gravity(Vector3::zeros());
}

/// K and D errors of the contact tangent of `block` in `tank`, at the reference
/// coordinates perturbed by `scale` \[m\] and random velocities up to 0.2 m/s.
fn tangent_errors(block: BoxMesh, tank: TankShape, scale: f64) -> (f64, f64, usize) {
    let mut body = contact_body_with(&block, tank, contact_only(), every_term());
    weightless(&mut body);
    let mut rng = Lcg(11);
    let n = body.dofs().free_count();
    let q: Vec<f64> =
        body.reference_coordinates().iter().zip(rng.vector(n, scale)).map(|(x, d)| x + d).collect();
    let v = rng.vector(n, 0.2);
    let a = vec![0.0; n];
    let active = body.contact_summary(&q).unwrap().active_points;
    let x = Point { q: &q, v: &v, vdot: &a, lambda: &[] };
    let t = body.matrices(&x).unwrap();
    let k = relative_error(
        &t.dense(Block::Stiffness),
        &fd_jacobian(&mut body, &q, &v, &a, Wrt::Q, FD_STEP),
    );
    let d = relative_error(
        &t.dense(Block::Damping),
        &fd_jacobian(&mut body, &q, &v, &a, Wrt::V, FD_STEP),
    );
    (k, d, active)
}

/// A block centred in the tank, `size` \[m\], meshed 2×1×1.
fn centred_block(size: Vector3<f64>) -> BoxMesh {
    BoxMesh { corner: -0.5 * size, size, counts: [2, 1, 1] }
}

#[test]
fn box_walls_roof_and_corners_tangent_matches_differences() {
    // 1 % larger than the tank in every direction: all six faces, edges and corners.
    let (k, d, active) = tangent_errors(centred_block(Vector3::new(1.01, 1.01, 1.01)), BOX, 2e-3);
    eprintln!("box: {active} active points; K error {k:.1e}, D error {d:.1e}");
    assert!(active > 0 && k < TOL && d < TOL, "{k:e} {d:e}");
}

#[test]
fn cylinder_radial_and_flat_ends_tangent_matches_differences() {
    // A square block whose edges poke through the shell and whose ends touch the flat ends.
    let tank = TankShape::Cylinder { radius: 0.35, length: 1.0 };
    let (k, d, active) = tangent_errors(centred_block(Vector3::new(1.01, 0.5, 0.5)), tank, 2e-3);
    eprintln!("cylinder: {active} active points; K error {k:.1e}, D error {d:.1e}");
    assert!(active > 0 && k < TOL && d < TOL, "{k:e} {d:e}");
}

#[test]
fn ellipsoidal_heads_tangent_matches_differences() {
    // The block's ends reach into both heads (shell 0.8 m, heads 0.2 m deep).
    let tank = TankShape::EllipsoidalEnds { radius: 0.35, length: 0.8, head_length: 0.2 };
    let (k, d, active) = tangent_errors(centred_block(Vector3::new(1.1, 0.5, 0.5)), tank, 2e-3);
    eprintln!("ellipsoidal ends: {active} active points; K error {k:.1e}, D error {d:.1e}");
    assert!(active > 0 && k < TOL && d < TOL, "{k:e} {d:e}");
}

/// Exact distances where the geometry promises them, and the head's approximation
/// against the true distance to the ellipse (by dense sampling) elsewhere.
#[test]
fn penetration_of_each_wall_is_the_distance() {
    let cyl = TankShape::Cylinder { radius: 1.0, length: 4.0 };
    assert!((max_penetration(&cyl, &[0.0, 0.6 * 1.0008, 0.8 * 1.0008]) - 8e-4).abs() < 1e-12);
    assert!((max_penetration(&cyl, &[2.003, 0.0, 0.0]) - 3e-3).abs() < 1e-12);
    assert!(max_penetration(&cyl, &[1.9, 0.5, 0.5]) < 0.0);
    let ell = TankShape::EllipsoidalEnds { radius: 1.0, length: 4.0, head_length: 0.5 };
    assert!((max_penetration(&ell, &[-2.502, 0.0, 0.0]) - 2e-3).abs() < 1e-12, "pole");
    assert!((max_penetration(&ell, &[2.0, 0.0, -1.004]) - 4e-3).abs() < 1e-12, "seam");
    // A point 2 mm outside the head at 45° of the ellipse's parameter.
    let (a, r, d) = (0.5, 1.0, 2e-3);
    let (c, s) = (std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2);
    let normal = Vector3::new(c / a, s / r, 0.0).normalize();
    let p = Vector3::new(2.0 + a * c, r * s, 0.0) + d * normal;
    let approx = max_penetration(&ell, &[p.x, p.y, p.z]);
    eprintln!("head at 45°: δ ≈ {approx:.6e} for a true distance {d:e}");
    assert!((approx - d).abs() < 0.02 * d, "{approx}");
    let roof = max_penetration(&BOX, &[0.1, -0.2, 0.5 + 1e-3]);
    assert!((roof - 1e-3).abs() < 1e-12, "the roof is a wall too");
}

/// A point pressed 1 mm into the floor and sliding along +x at 0.5 m/s: the thesis's
/// friction traction points along −x, and is μ p_n to within the smoothing.
#[test]
fn friction_opposes_slip() {
    let p = ContactParams { friction: THESIS_FRICTION, ..ContactParams::default() };
    let law = ContactLaw { tank: BOX, params: p };
    let r = Vector3::new(0.1, 0.2, -0.501);
    let v = Vector3::new(0.5, 0.0, 0.0);
    let t = law.traction(&r, &v);
    let pn = p.stiffness * 1e-3_f64.powf(1.5);
    let coulomb = p.friction * pn;
    eprintln!("sliding point: traction {:?} Pa, μ p_n = {coulomb:.1} Pa", t.as_slice());
    assert!(t.x < 0.0 && (t.x + coulomb).abs() < 1e-3 * coulomb, "{t:?}");
    assert!((t.z - pn).abs() < 1e-9 * pn && t.y.abs() < 1e-9 * pn, "{t:?}");
    // Reversed slip, reversed friction.
    assert!(law.traction(&r, &-v).x > 0.0);
}

/// The same at body level: a block pressed 1 mm into the floor of the box and moving
/// along +x drags the tank along +x (the wrench on the tank).
#[test]
fn sliding_block_drags_the_tank_along() {
    let block = BoxMesh {
        corner: Vector3::new(-0.3, -0.3, -0.501),
        size: Vector3::new(0.6, 0.6, 0.3),
        counts: [2, 1, 1],
    };
    let params = ContactParams { friction: THESIS_FRICTION, ..ContactParams::default() };
    let mut body = contact_body_with(&block, BOX, contact_only(), params);
    weightless(&mut body);
    let q = body.reference_coordinates();
    let mut v = vec![0.0; q.len()];
    for (f, &g) in body.dofs().free().iter().enumerate() {
        v[f] = if g % NODE_DOFS == 0 { 0.5 } else { 0.0 };
    }
    let a = vec![0.0; q.len()];
    let w = body.wrench(&Point { q: &q, v: &v, vdot: &a, lambda: &[] }).unwrap();
    let pressure = params.stiffness * 1e-3_f64.powf(1.5);
    let expected = THESIS_FRICTION * pressure * 0.36;
    eprintln!(
        "sliding block: force on tank {:?} N, μ p_n A = {expected:.1} N",
        w.tank.force.as_slice()
    );
    assert!(w.tank.force.x > 0.0, "{:?}", w.tank.force);
    assert!((w.tank.force.x - expected).abs() < 1e-3 * expected, "{:?}", w.tank.force);
    assert!((w.tank.force.z + pressure * 0.36).abs() < 1e-9 * expected, "{:?}", w.tank.force);
}

/// Water's wall: no friction, the viscous layer's shear −c v_t on the wall whether
/// the liquid presses on it or not, fading over the band inside it, and nothing
/// normal to the wall from the layer.
#[test]
fn the_viscous_layer_opposes_slip_on_the_wall_and_fades_inside() {
    let c = fluid::liquid::stokes_layer_shear(1000.0, 1e-3, 4.0);
    assert!((c - 2f64.sqrt()).abs() < 1e-15, "{c}: √(ρ μ ω / 2) = √2 Pa·s/m");
    let p = ContactParams { wall_shear: c, ..ContactParams::default() };
    assert_eq!(p.friction, 0.0, "water slides: no Coulomb friction by default");
    let law = ContactLaw { tank: BOX, params: p };
    let v = Vector3::new(0.5, -0.2, 0.0);
    let at = |depth: f64| law.traction(&Vector3::new(0.1, 0.2, -0.5 - depth), &v);
    // Pressed 1 mm into the floor: the pressure and the whole shear.
    let pressed = at(1e-3);
    let pn = p.stiffness * 1e-3_f64.powf(1.5);
    assert!((pressed - Vector3::new(-c * v.x, -c * v.y, pn)).norm() < 1e-12 * pn, "{pressed:?}");
    // On the wall and half the band inside it: the shear, then half of it (σ = ½:
    // σ²(3 − 2σ) = ½), no normal force.
    assert_eq!(at(0.0), -c * v);
    let half = at(-0.5 * p.wall_band);
    assert!((half + 0.5 * c * v).norm() < 1e-15, "{half:?}");
    assert_eq!(at(-1.01 * p.wall_band), Vector3::zeros());
    // The normal velocity is not the layer's: moving straight off the wall, no shear.
    let off = law.traction(&Vector3::new(0.1, 0.2, -0.5), &Vector3::new(0.0, 0.0, 0.3));
    assert_eq!(off, Vector3::zeros());
}

/// Inside the tank (a 5 mm gap on every side, perturbed by up to 1 mm) the body with
/// contact is the body without it: same residual, same tangent.
#[test]
fn no_force_and_no_tangent_without_penetration() {
    let block = centred_block(Vector3::new(0.99, 0.99, 0.99));
    let mut with = contact_body(&block, BOX, LiquidParams::default());
    let mesh = block.build().unwrap();
    let dofs = Dofs::from_mask(&vec![false; mesh.coordinate_count()]);
    let mut without = LiquidBody::new(mesh, dofs, LiquidParams::default()).unwrap();
    let mut rng = Lcg(3);
    let n = with.dofs().free_count();
    let q: Vec<f64> =
        with.reference_coordinates().iter().zip(rng.vector(n, 1e-3)).map(|(x, d)| x + d).collect();
    let v = rng.vector(n, 0.2);
    let a = rng.vector(n, 1.0);
    let x = Point { q: &q, v: &v, vdot: &a, lambda: &[] };
    let summary = with.contact_summary(&q).unwrap();
    assert_eq!(summary.active_points, 0, "{summary:?}");
    assert_eq!(with.global_residual(&x).unwrap(), without.global_residual(&x).unwrap());
    assert_eq!(with.matrices(&x).unwrap(), without.matrices(&x).unwrap());
    assert_eq!(with.wrench(&x).unwrap().tank.force, Vector3::zeros());
    // Touching without penetrating (the reference block exactly fills the box).
    let mut touching =
        contact_body(&centred_block(Vector3::new(1.0, 1.0, 1.0)), BOX, LiquidParams::default());
    let q0 = touching.reference_coordinates();
    let zero = vec![0.0; q0.len()];
    let w = touching.wrench(&at_rest(&q0, &zero)).unwrap();
    assert_eq!(w.tank.force, Vector3::zeros());
}

/// The mesh's boundary faces: a 2×1×1 block has 10 (two ends, four sides split in
/// two, no interior face).
#[test]
fn boundary_faces_come_from_connectivity() {
    let mesh = centred_block(Vector3::new(1.0, 1.0, 1.0)).build().unwrap();
    assert_eq!(boundary_faces(&mesh).len(), 10);
    let mesh = BoxMesh { counts: [2, 2, 3], ..centred_block(Vector3::new(1.0, 1.0, 1.0)) }
        .build()
        .unwrap();
    assert_eq!(boundary_faces(&mesh).len(), 2 * (4 + 6 + 6));
    let contact = Contact::new(&mesh, BOX, ContactParams::default()).unwrap();
    let area: f64 = contact.points().iter().map(|p| p.weight).sum();
    assert!((area - 6.0).abs() < 1e-12, "wetted + free area {area}");
}

/// Moves the stress-free block of `body` (filling the box to `depth`) into the walls by
/// the hydrostatic penetrations (p/K)^(2/3): down by that of the floor pressure ρ g h,
/// and stretched sideways by that of the mean side pressure ρ g h / 2. Returns the
/// floor's \[m\].
///
/// Why: the δ^1.5 law has no stiffness at δ = 0. From the stress-free block, which
/// only touches the walls, the first Newton step sees no lateral support, and the
/// liquid, compressed by gravity, runs sideways by centimetres (measured: 4 cm after
/// two steps, then divergence). Touching every wetted wall from the start, it settles
/// in nine steps.
fn press_in(body: &LiquidBody, q: &mut [f64], depth: f64) -> f64 {
    let (rho, k) = (body.params().density, ContactParams::default().stiffness);
    let penetration = |p: f64| (p / k).powf(2.0 / 3.0);
    let floor = penetration(rho * STANDARD_GRAVITY * depth);
    let side = penetration(0.5 * rho * STANDARD_GRAVITY * depth);
    for (f, &g) in body.dofs().free().iter().enumerate() {
        let (slot, comp) = ((g % NODE_DOFS) / 3, g % 3);
        if slot == 0 && comp == 2 {
            q[f] -= floor;
        }
        // x, y positions and their own slopes: a uniform stretch by 2·side over the
        // unit width, so each side wall is entered by `side`.
        if comp < 2 && (slot == 0 || slot == 1 + comp) {
            q[f] *= 1.0 + 2.0 * side;
        }
    }
    floor
}

/// A settled contact body: the settle's report, the wrench's errors against the weight
/// through the centre of mass (torque relative to W · 0.5 m), contact and observation.
struct Settled {
    report: fluid::liquid::SettleReport,
    force: Vector3<f64>,
    force_error: f64,
    torque_error: f64,
    summary: fluid::liquid::ContactSummary,
    obs: fluid::liquid::Observation,
}

fn settle_and_measure(body: &mut LiquidBody, q: &mut [f64]) -> Settled {
    let report = settle(body, q, &SettleParams::default()).expect("settles");
    let zero = vec![0.0; q.len()];
    let wrench = body.wrench(&at_rest(q, &zero)).unwrap();
    let obs = body.observe(q, &zero).unwrap();
    let summary = body.contact_summary(q).unwrap();
    let weight = Vector3::new(0.0, 0.0, -body.mass().total() * STANDARD_GRAVITY);
    let force_error = (wrench.world.force - weight).norm() / weight.norm();
    let torque_error =
        (wrench.world.torque - obs.centre_of_mass.cross(&weight)).norm() / (weight.norm() * 0.5);
    Settled { report, force: wrench.world.force, force_error, torque_error, summary, obs }
}

/// Water 0.5 m deep in the 1 m box tank, 2×1×1 elements, nothing fixed: held by
/// contact with the floor and the four side walls alone, it settles to the weight
/// through the centre of mass, with a penetration of a fraction of a millimetre.
#[test]
fn block_held_by_contact_alone_settles_to_the_weight() {
    let depth = 0.5;
    let block = BoxMesh::in_box_tank(1.0, 1.0, 1.0, depth, [2, 1, 1]);
    let params = LiquidParams::default();
    let mut body = contact_body(&block, BOX, params);
    let mut q = body.reference_coordinates();
    let floor = press_in(&body, &mut q, depth);
    let Settled { report, force, force_error, torque_error, summary, obs } =
        settle_and_measure(&mut body, &mut q);
    eprintln!(
        "held by contact: {} iterations, residual {:.1e} N; force {:?} N (error {force_error:.1e}); \
         torque error {torque_error:.1e}; max penetration {:.3e} m (expected floor {floor:.3e} m); \
         {} of {} points active; volume error {:.2e}; min det J {:.6}",
        report.iterations,
        report.residual,
        force.as_slice(),
        summary.max_penetration,
        summary.active_points,
        summary.points,
        obs.volume_error,
        obs.min_det
    );
    // Issue 3 asks 0.5 %; reached 1.5e-13 and 1.1e-13 (the settle tolerance).
    assert!(force_error < 1e-11, "force error {force_error:e}");
    assert!(torque_error < 1e-11, "torque error {torque_error:e}");
    assert!(summary.max_penetration > 0.0 && summary.max_penetration < 1e-3, "{summary:?}");
    assert!(obs.min_det > 0.999, "min det J {}", obs.min_det);
}

/// All forces at once (inertial loads of a tumbling tank, bulk penalty, viscosity and
/// contact with friction) at the pressed-in block perturbed by 20 µm (as
/// `liquid_tangents` does: the rounding of the penalty force k (J − 1) dV0 limits
/// differences of v̇) with velocities to 0.2 m/s, all three blocks.
///
/// Not through `dynamics::check_tangent`: its step (∛ε relative, ≈ 3e-6 m here) is
/// too coarse for δ^1.5 at the 0.2–0.3 mm penetrations of the state; the truncation
/// error of central differences of 1.5 K δ^0.5 is h²/(24 δ²) ≈ 1e-5 of the contact
/// stiffness. Measured on entry (0, 0) of K (analytic 18142026.717): differences with
/// h = 1e-5, 1e-6, 1e-7, 1e-8 m give 18141929.9, 18142025.7, 18142026.70, 18142026.8,
/// i.e. they converge to the analytic value as h² until rounding takes over; the
/// checker (h ≈ 3e-6) reports 1.96e-6 against its 1e-6 tolerance.
#[test]
fn whole_contact_body_tangent_matches_differences() {
    let block = BoxMesh::in_box_tank(1.0, 1.0, 1.0, 0.5, [2, 1, 1]);
    let mut body = contact_body(&block, BOX, LiquidParams::default());
    body.set_motion(TankMotion {
        q: scalar_first(&UnitQuaternion::from_euler_angles(0.2, -0.1, 0.7)),
        a: Vector3::new(1.0, -2.0, 0.5),
        w: Vector3::new(0.3, -0.5, 0.8),
        dw: Vector3::new(-1.0, 0.4, 0.6),
        ..TankMotion::at_rest()
    });
    let mut q = body.reference_coordinates();
    press_in(&body, &mut q, 0.5);
    let mut rng = Lcg(5);
    let n = q.len();
    q.iter_mut().zip(rng.vector(n, 2e-5)).for_each(|(x, d)| *x += d);
    let (v, a) = (rng.vector(n, 0.2), rng.vector(n, 1.0));
    let active = body.contact_summary(&q).unwrap().active_points;
    let x = Point { q: &q, v: &v, vdot: &a, lambda: &[] };
    let t = body.matrices(&x).unwrap();
    // K: h = 1e-7, below the δ^1.5 truncation and above the rounding (see the doc);
    // D: the friction's smooth v-dependence takes the usual 1e-6; M: r is linear in v̇,
    // so a large step only cuts the rounding of the ~1e4 N forces.
    let blocks = [
        (Block::Mass, Wrt::Vdot, 1e-3),
        (Block::Damping, Wrt::V, 1e-6),
        (Block::Stiffness, Wrt::Q, 1e-7),
    ];
    let errors = blocks.map(|(b, wrt, h)| {
        relative_error(&t.dense(b), &fd_jacobian(&mut body, &q, &v, &a, wrt, h))
    });
    eprintln!("whole contact body ({active} active points): M, D, K errors {errors:?}");
    assert!(active > 100 && errors.iter().all(|e| *e < TOL), "{errors:?}");
}

/// Walls and contact together: the four side walls imposed exactly (fixed
/// coordinates), the floor by contact. The wrench adds the fixed rows' reaction and
/// the contact's point forces; it must again be the weight through the centre of mass.
#[test]
fn side_walls_fixed_and_floor_by_contact_settle_to_the_weight() {
    let depth = 0.5;
    let block = BoxMesh::in_box_tank(1.0, 1.0, 1.0, depth, [2, 1, 1]);
    let mesh = block.build().unwrap();
    let contact = Contact::new(&mesh, BOX, ContactParams::default()).unwrap();
    let dofs = Dofs::walls(&mesh, &block.walls()[..4], 1e-9).unwrap();
    let params = LiquidParams::default();
    let mut body = LiquidBody::with_contact(mesh, dofs, params, contact).unwrap();
    let mut q = body.reference_coordinates();
    let floor = (params.density * STANDARD_GRAVITY * depth / ContactParams::default().stiffness)
        .powf(2.0 / 3.0);
    for (f, &g) in body.dofs().free().iter().enumerate() {
        if g % NODE_DOFS == 2 {
            q[f] -= floor;
        }
    }
    let Settled { report, force_error, torque_error, summary, .. } =
        settle_and_measure(&mut body, &mut q);
    eprintln!(
        "walls + floor contact: {} iterations; force error {force_error:.1e}, torque error \
         {torque_error:.1e}; max penetration {:.3e} m; {} points active",
        report.iterations, summary.max_penetration, summary.active_points
    );
    // Reached 3.7e-12 (force).
    assert!(force_error < 1e-10 && torque_error < 1e-10, "{force_error:e} {torque_error:e}");
    assert!(summary.max_penetration > 0.0 && summary.max_penetration < 1e-3, "{summary:?}");
}
