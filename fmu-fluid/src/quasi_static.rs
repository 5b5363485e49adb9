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

use nalgebra::Vector3;

use crate::rigid::{rotation, wrench, TankMotion, Wrench};
use crate::tank::{GeometryError, MassProperties, Plane, TankShape};

/// Fixed-point passes between the com and the surface. The com moves by a fraction
/// |w|²·c/g of itself per pass (for the truck at 0.5 rad/s yaw, 2.5 % per pass), so
/// three passes leave ~1e-5 of the rotational part; a pure translation needs one.
const COM_PASSES: usize = 3;

/// The liquid of a tank whose free surface stays normal to the effective gravity.
#[derive(Clone, Debug)]
pub struct QuasiStaticLiquid {
    shape: TankShape,
    volume: f64,
    density: f64,
    /// The last surface found: a warm start for the next.
    surface: Plane,
    /// Mass properties under that surface (tank frame).
    properties: MassProperties,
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
        let surface = shape.level_plane(&-gravity_tank, volume, None)?;
        let properties = shape.liquid_below(&surface, density)?;
        Ok(Self { shape, volume, density, surface, properties })
    }

    /// The mass properties (tank frame) at the last surface.
    pub fn properties(&self) -> &MassProperties {
        &self.properties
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
            let c = rot * self.properties.com;
            let effective = g - motion.a - dw.cross(&c) - w.cross(&w.cross(&c));
            self.level(&(rot.transpose() * effective))?;
        }
        Ok(wrench(&self.properties, g, motion))
    }

    /// Moves the surface normal to `gravity_tank` (tank axes), holding the volume.
    pub fn level(&mut self, gravity_tank: &Vector3<f64>) -> Result<(), GeometryError> {
        let up = -gravity_tank;
        let guess = Some(self.surface.offset);
        let (plane, liquid) = self.shape.level_liquid(&up, self.volume, guess, self.density)?;
        (self.surface, self.properties) = (plane, liquid.properties);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rigid::TankMotion;

    const G: f64 = 9.81;

    fn level_motion(a: Vector3<f64>) -> TankMotion<f64> {
        TankMotion { q: [1.0, 0.0, 0.0, 0.0], w: Vector3::zeros(), a, dw: Vector3::zeros() }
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
}
