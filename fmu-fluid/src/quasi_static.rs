//! The quasi-static liquid: at every instant the free surface is the plane normal to
//! the effective gravity in the tank frame that holds the liquid's volume, as in the
//! quasi-static tank models of the tank-truck rollover literature. The liquid is then a
//! rigid body whose mass properties follow the surface (`TankShape::liquid_below`), and
//! its wrench on the tank is the rigid one (`rigid::wrench`) with those properties.
//! Steady states (a steady turn, a steady braking, a tilted tank at rest) are exact;
//! there is no sloshing, so transients are not.
//!
//! The effective gravity is taken at the liquid's centre of mass,
//!   g_eff = g − a − dw × c − w × (w × c),
//! which is exact for translation; under rotation the true surface of a liquid at rest
//! in the tank is curved (a paraboloid for a steady spin), and the plane through the
//! com's effective gravity is its first-order approximation. c depends on the surface,
//! so the two are found by a fixed-point iteration started from the last com.

use nalgebra::{RealField, Vector3};
use num_dual::DualNum;

use dynamics::port::{TankMotion, Wrench};

use crate::rigid::{lift, rotation, wrench, wrench_of_body};
use crate::tank::{GeometryError, LiquidBelow, MassProperties, Plane, TankShape};

/// Fixed-point passes between the com and the surface: the com's error shrinks by a
/// factor ~|w|²·c/g per pass (2.5 % for the truck at 0.5 rad/s yaw), so the passes
/// stop when the com moves less than `COM_TOLERANCE`, at most this many; a pure
/// translation needs one.
const COM_PASSES: usize = 12;

/// \[m\]: the com's fixed point is converged when a pass moves it less than this.
const COM_TOLERANCE: f64 = 1e-13;

/// The liquid of a tank whose free surface stays normal to the effective gravity.
#[derive(Clone, Debug)]
pub struct QuasiStaticLiquid {
    shape: TankShape,
    volume: f64,
    density: f64,
    /// The last surface found: a warm start for the next.
    surface: Plane,
    /// The liquid under that surface (tank frame) and the surface's moments.
    liquid: LiquidBelow,
}

impl QuasiStaticLiquid {
    /// The liquid of `shape` filled to `fill` (of the height, at rest level), density ρ,
    /// level under `gravity_tank` (the effective gravity in tank axes at the start).
    pub fn new(
        shape: TankShape,
        fill: f64,
        density: f64,
        gravity_tank: &Vector3<f64>,
    ) -> Result<Self, GeometryError> {
        let volume = shape.liquid(fill, density)?.volume;
        let (surface, liquid) = shape.level_liquid(&-gravity_tank, volume, None, density)?;
        Ok(Self { shape, volume, density, surface, liquid })
    }

    /// The mass properties (tank frame) at the last surface.
    pub fn properties(&self) -> &MassProperties {
        &self.liquid.properties
    }

    /// The free surface found last (tank frame).
    pub fn surface(&self) -> &Plane {
        &self.surface
    }

    /// Levels the liquid for the tank moving with `motion` under gravity `g` (world)
    /// and returns its wrench on the tank (world frame, about the tank origin).
    pub fn wrench(
        &mut self,
        g: &Vector3<f64>,
        motion: &TankMotion<f64>,
    ) -> Result<Wrench<f64>, GeometryError> {
        let rot = rotation(&motion.q);
        let (w, dw) = (motion.w, motion.dw);
        // Without rotation the effective gravity is the same at every point: one pass.
        let passes = if w == Vector3::zeros() && dw == Vector3::zeros() { 1 } else { COM_PASSES };
        for _ in 0..passes {
            let before = self.liquid.properties.com;
            let c = rot * before;
            let effective = g - motion.a - dw.cross(&c) - w.cross(&w.cross(&c));
            self.level(&(rot.transpose() * effective))?;
            if (self.liquid.properties.com - before).amax() < COM_TOLERANCE {
                break;
            }
        }
        Ok(wrench(&self.liquid.properties, g, motion))
    }

    /// The wrench for `motion` in a dual-number scalar, the surface levelled at its
    /// real part: the com and the inertia follow the motion's derivatives through the
    /// surface's turn n − n₀ ([`LiquidBelow::com_turn`], [`LiquidBelow::inertia_turn`]),
    /// exact to first order: the directional derivatives. (Second-order output
    /// derivatives miss the surface's curvature in n.)
    pub fn wrench_along<T: DualNum<Primitive = f64> + RealField + Copy>(
        &self,
        g: &Vector3<f64>,
        motion: &TankMotion<T>,
    ) -> Result<Wrench<T>, GeometryError> {
        let real = TankMotion {
            r: motion.r.map(|x| x.re()),
            v: motion.v.map(|x| x.re()),
            q: motion.q.map(|x| x.re()),
            w: motion.w.map(|x| x.re()),
            a: motion.a.map(|x| x.re()),
            dw: motion.dw.map(|x| x.re()),
        };
        let mut levelled = self.clone();
        levelled.wrench(g, &real)?;
        let below = &levelled.liquid;
        let (c0, n0) = (lift::<T>(&below.properties.com), lift::<T>(&levelled.surface.normal));
        let rot = rotation(&motion.q);
        let (w, dw) = (motion.w, motion.dw);
        let (mut com, mut turn) = (c0, Vector3::zeros());
        for _ in 0..COM_PASSES {
            let c = rot * com;
            let effective =
                rot.transpose() * (lift::<T>(g) - motion.a - dw.cross(&c) - w.cross(&w.cross(&c)));
            turn = -effective / effective.norm() - n0;
            com = c0 + below.com_turn(&turn);
        }
        let inertia = below.properties.inertia.map(|x| T::from_f64(x).expect("f64 converts"))
            + below.inertia_turn(&turn);
        Ok(wrench_of_body(below.properties.mass, &com, &inertia, g, motion))
    }

    /// Puts the liquid under `plane` (a surface it had: [`QuasiStaticLiquid::surface`]),
    /// as it was there.
    pub fn restore_surface(&mut self, plane: Plane) -> Result<(), GeometryError> {
        self.liquid = self.shape.liquid_and_surface_below(&plane, self.density)?;
        self.surface = plane;
        Ok(())
    }

    /// Moves the surface normal to `gravity_tank` (tank axes), holding the volume.
    pub fn level(&mut self, gravity_tank: &Vector3<f64>) -> Result<(), GeometryError> {
        let up = -gravity_tank;
        let guess = Some(self.surface.offset);
        let (plane, liquid) = self.shape.level_liquid(&up, self.volume, guess, self.density)?;
        (self.surface, self.liquid) = (plane, liquid);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.81;

    fn level_motion(a: Vector3<f64>) -> TankMotion<f64> {
        TankMotion { a, ..TankMotion::at_rest() }
    }

    #[test]
    fn at_rest_it_is_the_rigid_liquid() {
        let shape = TankShape::truck();
        let gravity = Vector3::new(0.0, 0.0, -G);
        let mut liquid = QuasiStaticLiquid::new(shape, 0.5, 1000.0, &gravity).unwrap();
        let rigid = shape.liquid(0.5, 1000.0).unwrap();
        let got = liquid.wrench(&gravity, &level_motion(Vector3::zeros())).unwrap();
        let expected = wrench(&rigid, &gravity, &level_motion(Vector3::zeros()));
        // Reached: 1.5e-11 N and 3.2e-12 N·m on a 53.6 kN weight.
        assert!((got.force - expected.force).amax() < 5e-11);
        assert!((got.torque - expected.torque).amax() < 1e-11);
    }

    #[test]
    fn a_steady_lateral_acceleration_tilts_the_surface_and_shifts_the_load() {
        // 0.3 g to the left: the surface normal leans by atan(0.3) and the liquid moves
        // right (−y), out of the turn.
        let shape = TankShape::truck();
        let gravity = Vector3::new(0.0, 0.0, -G);
        let a = Vector3::new(0.0, 0.3 * G, 0.0);
        let mut liquid = QuasiStaticLiquid::new(shape, 0.5, 1000.0, &gravity).unwrap();
        let got = liquid.wrench(&gravity, &level_motion(a)).unwrap();
        let n = liquid.surface().normal;
        assert!((n.y / n.z - 0.3).abs() < 1e-15, "{n:?}");
        let c = liquid.properties().com;
        assert!(c.y < 0.0);
        let m = liquid.properties().mass;
        // Force: m (g − a), exactly the rigid liquid's.
        assert!((got.force - (gravity - a) * m).amax() < 1e-9);
        // Torque about the origin: c × F; a half-full round tank's com under a tilted
        // surface is the level com rotated with the surface, so c ∥ (g − a) and the
        // torque vanishes: the resultant passes through the axis. Reached: 3.5e-12 N·m.
        assert!(got.torque.norm() < 1e-11, "{:?}", got.torque);
        let rigid = wrench(&shape.liquid(0.5, 1000.0).unwrap(), &gravity, &level_motion(a));
        // The rigid liquid's resultant passes below the axis, by |c_z| of it.
        assert!(rigid.torque.x.abs() > 1e3);
    }

    /// The wrench's derivative along `seed` (a, w, dw components) by dual numbers and
    /// by central differences of the levelled wrench (step 1e-5).
    fn derivatives(motion: TankMotion<f64>, seed: [Vector3<f64>; 3]) -> (Wrench<f64>, Wrench<f64>) {
        use num_dual::Dual64;
        let shape = TankShape::rail_car();
        let gravity = Vector3::new(0.0, 0.0, -G);
        let liquid = QuasiStaticLiquid::new(shape, 0.6, 1000.0, &gravity).unwrap();
        let dual = |v: Vector3<f64>, s: Vector3<f64>| v.zip_map(&s, Dual64::new);
        let seeded = TankMotion {
            r: motion.r.map(Dual64::from),
            v: motion.v.map(Dual64::from),
            q: motion.q.map(Dual64::from),
            a: dual(motion.a, seed[0]),
            w: dual(motion.w, seed[1]),
            dw: dual(motion.dw, seed[2]),
        };
        let exact = liquid.wrench_along(&gravity, &seeded).unwrap();
        let h = 1e-5;
        let at = |t: f64| {
            let moved = TankMotion {
                a: motion.a + seed[0] * t,
                w: motion.w + seed[1] * t,
                dw: motion.dw + seed[2] * t,
                ..motion
            };
            liquid.clone().wrench(&gravity, &moved).unwrap()
        };
        let (plus, minus) = (at(h), at(-h));
        let difference = Wrench {
            force: (plus.force - minus.force) / (2.0 * h),
            torque: (plus.torque - minus.torque) / (2.0 * h),
        };
        let derivative =
            Wrench { force: exact.force.map(|x| x.eps), torque: exact.torque.map(|x| x.eps) };
        (derivative, difference)
    }

    #[test]
    fn directional_derivatives_follow_the_surface() {
        // Seeds on a, w and dw of a tilted, accelerating and spinning rail car tank,
        // 60 % full: the dual-number derivative (the com's and the inertia's turn with
        // the surface) against central differences of the levelled wrench, whose own
        // error is ~1e-10. Reached: 3.8e-10 of the largest entry.
        let q = nalgebra::Vector4::new(0.99, 0.05, 0.1, 0.0);
        let a = Vector3::new(-2.0, 1.5, 0.3);
        let direction = Vector3::new(0.3, -0.7, 0.2);
        let still = TankMotion { q, a, ..TankMotion::at_rest() };
        let spun = TankMotion {
            q,
            a,
            w: Vector3::new(0.1, 0.05, 0.4),
            dw: Vector3::new(0.2, -0.1, 0.3),
            ..TankMotion::at_rest()
        };
        let cases = [
            (still, [direction, Vector3::zeros(), Vector3::zeros()]),
            (spun, [direction, Vector3::zeros(), Vector3::zeros()]),
            (spun, [Vector3::zeros(), direction, Vector3::zeros()]),
            (spun, [Vector3::zeros(), Vector3::zeros(), direction]),
        ];
        for (motion, seed) in cases {
            let (exact, difference) = derivatives(motion, seed);
            let scale = difference.force.amax().max(difference.torque.amax());
            let error = (exact.force - difference.force)
                .amax()
                .max((exact.torque - difference.torque).amax());
            assert!(error < 5e-10 * scale, "{seed:?}: {exact:?} against {difference:?}");
        }
    }
}
