//! fluid.fmu's impulsive-mass port (`impulse.*`, docs/coupling.md): the instantaneous
//! mass M against central differences of the wrench in the tank's accelerations (in
//! initialization mode, where setting an input and reading an output is allowed and the
//! liquid is evaluated at once), against the rigid fidelity's directional derivatives,
//! and W₀ against the wrench at zero acceleration.

use fluid::variables::{info, FIDELITY_ANCF, FIDELITY_QUASI_STATIC, FIDELITY_RIGID, SHAPE_BOX};
use fluid::FluidModel;
use fmi2::slave::{Derivative, Instance, Logger};
use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector3, Vector6};

fn real(name: &str) -> u32 {
    info().variables.real_vr(name)
}

fn reals(prefix: &str, n: usize) -> Vec<u32> {
    (1..=n).map(|k| real(&format!("{prefix}[{k}]"))).collect()
}

/// A moving, turned tank: every term of the wrench is present.
const Q: [f64; 4] = [0.96, 0.12, -0.2, 0.15];
const W: [f64; 3] = [0.2, -0.35, 0.4];
const A: [f64; 3] = [-1.5, 2.4, 0.6];
const DW: [f64; 3] = [0.3, -0.8, 0.5];

fn instance(fidelity: i32, fill: f64) -> Instance<FluidModel> {
    let mut i =
        Instance::<FluidModel>::new(Logger::new(None, std::ptr::null_mut(), "impulse", false));
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set_integer(&[info().variables.integer_vr("fidelity")], &[fidelity]).unwrap();
    i.set_real(&[real("fill")], &[fill]).unwrap();
    let n = Quaternion::new(Q[0], Q[1], Q[2], Q[3]).norm();
    i.set_real(&reals("tank.q", 4), &Q.map(|x| x / n)).unwrap();
    i.set_real(&reals("tank.w", 3), &W).unwrap();
    set_accelerations(&mut i, &Vector6::from_iterator(A.iter().chain(&DW).copied()));
    i
}

fn set_accelerations(i: &mut Instance<FluidModel>, acc: &Vector6<f64>) {
    i.set_real(&reals("tank.a", 3), &acc.as_slice()[..3]).unwrap();
    i.set_real(&reals("tank.dw", 3), &acc.as_slice()[3..]).unwrap();
}

fn get(i: &mut Instance<FluidModel>, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![0.0; vrs.len()];
    i.get_real(vrs, &mut out).unwrap();
    out
}

fn wrench(i: &mut Instance<FluidModel>) -> Vector6<f64> {
    let vrs = [reals("wrench.f", 3), reals("wrench.t", 3)].concat();
    Vector6::from_column_slice(&get(i, &vrs))
}

fn mass(i: &mut Instance<FluidModel>) -> Matrix6<f64> {
    Matrix6::from_row_slice(&get(i, &reals("impulse.mass", 36)))
}

/// B = diag(A, A) of the inputs' orientation.
fn rotation6() -> Matrix6<f64> {
    let a: Matrix3<f64> = UnitQuaternion::from_quaternion(Quaternion::new(Q[0], Q[1], Q[2], Q[3]))
        .to_rotation_matrix()
        .into_inner();
    let mut b = Matrix6::zeros();
    b.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
    b.fixed_view_mut::<3, 3>(3, 3).copy_from(&a);
    b
}

/// −∂W/∂(a, α) in tank axes by central differences of the wrench outputs, step `h`
/// along each tank axis.
fn differenced(i: &mut Instance<FluidModel>, h: f64) -> Matrix6<f64> {
    let b = rotation6();
    let base = Vector6::from_iterator(A.iter().chain(&DW).copied());
    let mut m = Matrix6::zeros();
    for k in 0..6 {
        let step = b * Vector6::ith(k, h);
        set_accelerations(i, &(base + step));
        let plus = wrench(i);
        set_accelerations(i, &(base - step));
        let minus = wrench(i);
        m.set_column(k, &(-(b.transpose() * (plus - minus)) / (2.0 * h)));
    }
    set_accelerations(i, &base);
    m
}

fn relative(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

#[test]
fn the_rigid_impulsive_mass_is_the_wrenchs_tangent_and_the_rigid_body_mass_matrix() {
    let mut i = instance(FIDELITY_RIGID, 0.5);
    let m = mass(&mut i);
    // Affine in the accelerations: the difference is exact up to rounding (measured 1.9e-14).
    let fd = differenced(&mut i, 1e-2);
    assert!(relative(&m, &fd) < 1e-13, "{m} vs {fd}");
    // The rigid body's mass matrix about the tank origin: m, −m[c]×, J_O; symmetric.
    let liquid = get(&mut i, &[real("liquid.mass")])[0];
    let com = Vector3::from_column_slice(&get(&mut i, &reals("liquid.com", 3)));
    assert!(
        (m[(0, 0)] - liquid).abs() < 1e-9 * liquid && (m[(1, 1)] - liquid).abs() < 1e-9 * liquid
    );
    let cx = com.cross_matrix() * liquid;
    assert!((m.fixed_view::<3, 3>(0, 3) + cx).amax() < 1e-9 * liquid, "{m}");
    assert!((m - m.transpose()).amax() < 1e-9 * m.amax(), "{m}");
    // The directional derivatives of wrench.* along tank.a, tank.dw: −B M Bᵀ.
    let b = rotation6();
    let unknowns = [reals("wrench.f", 3), reals("wrench.t", 3)].concat();
    let knowns = [reals("tank.a", 3), reals("tank.dw", 3)].concat();
    let mut dd = Matrix6::zeros();
    for k in 0..6 {
        let mut col = [0.0; 6];
        let seed = Vector6::<f64>::ith(k, 1.0);
        i.directional_derivative(
            &Derivative { unknowns: &unknowns, knowns: &knowns, seed: seed.as_slice() },
            &mut col,
        )
        .unwrap();
        dd.set_column(k, &Vector6::from_column_slice(&col));
    }
    let world = -(b * m * b.transpose());
    // Measured 3.0e-16.
    assert!(relative(&dd, &world) < 1e-15, "{dd} vs {world}");
}

#[test]
fn the_rigid_rest_wrench_is_the_wrench_at_zero_acceleration() {
    let mut i = instance(FIDELITY_RIGID, 0.5);
    let rest_vrs = [reals("impulse.f", 3), reals("impulse.t", 3)].concat();
    let rest = Vector6::from_column_slice(&get(&mut i, &rest_vrs));
    let w = wrench(&mut i);
    set_accelerations(&mut i, &Vector6::zeros());
    let at_zero = wrench(&mut i);
    // Measured 1.3e-16 of the wrench.
    assert!((rest - at_zero).amax() < 1e-15 * w.amax(), "{rest} vs {at_zero}");
    assert!((rest - w).amax() > 1e-3 * w.amax(), "the accelerations move the wrench");
}

#[test]
fn the_quasi_static_impulsive_mass_is_the_wrenchs_tangent() {
    let mut i = instance(FIDELITY_QUASI_STATIC, 0.5);
    let m = mass(&mut i);
    let fd = differenced(&mut i, 1e-4);
    // The surface follows the accelerations: M is the tangent at them, and it differs
    // from the rigid liquid's (the shift of the centre of mass): measured 5.0e-10 against
    // the differences (their O(h²) error), 0.50 from the rigid liquid's.
    assert!(relative(&m, &fd) < 1e-9, "{m} vs {fd}");
    let rigid = mass(&mut instance(FIDELITY_RIGID, 0.5));
    assert!(relative(&m, &rigid) > 0.1, "{m} vs the rigid {rigid}");
}

#[test]
fn the_ancf_liquid_declares_no_impulsive_mass() {
    let mut i = instance(FIDELITY_ANCF, 0.5);
    i.set_integer(&[info().variables.integer_vr("tank.shape")], &[SHAPE_BOX]).unwrap();
    i.set_real(&[real("tank.length"), real("tank.width"), real("tank.height")], &[1.0, 1.0, 1.0])
        .unwrap();
    i.set_real(&reals("tank.q", 4), &[1.0, 0.0, 0.0, 0.0]).unwrap();
    i.set_real(&reals("tank.w", 3), &[0.0; 3]).unwrap();
    set_accelerations(&mut i, &Vector6::zeros());
    i.set_integer(
        &(1..=3).map(|k| info().variables.integer_vr(&format!("mesh.n[{k}]"))).collect::<Vec<_>>(),
        &[1, 1, 1],
    )
    .unwrap();
    i.exit_initialization_mode().expect("initializes");
    assert_eq!(mass(&mut i), Matrix6::zeros());
    let rest = get(&mut i, &[reals("impulse.f", 3), reals("impulse.t", 3)].concat());
    assert_eq!(Vector6::from_column_slice(&rest), wrench(&mut i));
}
