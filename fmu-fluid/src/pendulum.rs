//! The pendulum liquid: an equivalent mechanical model whose free surface reaches the
//! quasi-static one ([`crate::quasi_static`]) through the first lateral and the first
//! longitudinal sloshing modes, each a damped nonlinear (pendulum) oscillator.
//!
//! The state is the free surface's orientation in the tank frame, two angles: φ, its
//! lean across the tank (about x), and θ, its lean along it (about y), with the normal
//! n = (cos φ sin θ, sin φ, cos φ cos θ). The effective gravity at the liquid's centre
//! of mass, g_eff, has the angles (φ_e, θ_e) of its own level surface, and each angle
//! swings towards them as a pendulum:
//!   φ̈ = −2 ζ ω φ̇ − ω² (|g_eff|/g) sin(φ − φ_e),
//! with ω the first sloshing mode of linear potential theory for the tank's shape and
//! fill ([`TankShape::sloshing_mode`]) under g, so that its frequency follows
//! √|g_eff| as a sloshing liquid's does. The liquid's mass properties are those under the
//! plane of normal n that holds its volume. So:
//! - in a steady state (φ = φ_e, no rates) it is the quasi-static liquid, exactly;
//! - for small motions its first modes have potential theory's frequencies, and its
//!   sloshing force the quasi-static com shift's amplitude: in a box the first mode
//!   carries 8/π⁴·12 = 98.6 % of that shift, the higher modes the rest.
//!
//! The force follows from the centre of mass's motion: with c(φ, θ) the com in the tank
//! frame, its acceleration relative to the tank is C·s̈ + the quadratic terms of ṡ, and
//! the liquid's wrench is the rigid one plus that relative acceleration and its Coriolis
//! term; the com's gradient in the angles is exact (from the free surface's second
//! moment), its
//! curvature terms a difference of that gradient along the swing. The rotation of the liquid within the tank (the slosh masses' own inertia) is
//! left out: the torque is the com's moment plus the frozen inertia's, as for the rigid
//! liquid. The geometry (c and its derivatives) depends only on the state, so the
//! wrench is generic over the scalar in the inputs: dual numbers give its exact
//! directional derivatives with the state held.

use nalgebra::{Matrix3, RealField, Vector2, Vector3};

use dynamics::port::{TankMotion, Wrench};

use crate::rigid::rotation;
use crate::tank::{GeometryError, LiquidBelow, MassProperties, Plane, SloshAxis, TankShape};

/// Angle step \[rad\] of the one-sided difference of the com's gradient along the
/// swing, which gives the com acceleration's quadratic rate terms: their error is
/// ~h times the com's third derivative (1e-4 of a term itself second order in the
/// swing); rounding ~ε/h ≈ 1e-12.
const SWING_STEP: f64 = 1e-4;

/// Integration steps per period of the faster mode: RK4's phase error per period is
/// ~(2π/N)⁴/120, 1e-7 at 40 steps.
const STEPS_PER_PERIOD: f64 = 40.0;

/// The oscillators' damping ratios and frequencies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PendulumModes {
    /// ω of the lateral (φ) and the longitudinal (θ) mode under g \[rad/s\].
    pub omega: Vector2<f64>,
    /// ζ of each.
    pub damping: Vector2<f64>,
}

impl PendulumModes {
    /// The potential-flow modes of `shape` at `fill` under `gravity` \[m/s²\], with the
    /// damping of the wall's Stokes layer for kinematic viscosity ν (each mode at its
    /// own frequency; ancf's default wall law gives the same to within the factors in
    /// docs/validation.md, "The wall law").
    pub fn potential_flow(
        shape: &TankShape,
        fill: f64,
        gravity: f64,
        nu: f64,
    ) -> Result<Self, GeometryError> {
        let lateral = shape.sloshing_mode(fill, gravity, SloshAxis::Lateral)?;
        let longitudinal = shape.sloshing_mode(fill, gravity, SloshAxis::Longitudinal)?;
        Ok(Self {
            omega: Vector2::new(lateral.omega, longitudinal.omega),
            damping: Vector2::new(
                lateral.boundary_layer_damping(nu),
                longitudinal.boundary_layer_damping(nu),
            ),
        })
    }
}

/// The oscillators' state: the surface angles (φ, θ) and their rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PendulumState {
    pub angle: Vector2<f64>,
    pub rate: Vector2<f64>,
}

/// The com's gradient in the surface angles and the quadratic rate terms of its
/// acceleration, at one state.
#[derive(Clone, Copy, Debug)]
struct ComGeometry {
    properties: MassProperties,
    /// ∂c/∂φ, ∂c/∂θ.
    gradient: [Vector3<f64>; 2],
    /// Σᵢⱼ ∂²c/∂sᵢ∂sⱼ ṡᵢ ṡⱼ at the state's rates.
    quadratic: Vector3<f64>,
}

/// The pendulum liquid of one tank.
#[derive(Clone, Debug)]
pub struct PendulumLiquid {
    shape: TankShape,
    volume: f64,
    density: f64,
    /// |g| \[m/s²\] at which `modes.omega` hold.
    gravity: f64,
    modes: PendulumModes,
    state: PendulumState,
    /// The surface of the current state, a warm start for the next.
    surface: Plane,
    /// The warm start the current state's geometry was found from: with the state, it
    /// reproduces that geometry to the bit ([`PendulumLiquid::saved_state`]).
    guess: f64,
    geometry: ComGeometry,
}

impl PendulumLiquid {
    /// The liquid at `fill`, at rest and level under `gravity_tank` (the effective
    /// gravity in tank axes at the start), swinging with `modes`.
    pub fn new(
        shape: TankShape,
        fill: f64,
        density: f64,
        gravity_tank: &Vector3<f64>,
        modes: PendulumModes,
    ) -> Result<Self, GeometryError> {
        let volume = shape.liquid(fill, density)?.volume;
        let gravity = gravity_tank.norm();
        let angle = surface_angles(&-gravity_tank);
        let state = PendulumState { angle, rate: Vector2::zeros() };
        let surface = shape.level_plane(&surface_normal(&angle), volume, None)?;
        let mut liquid = Self {
            shape,
            volume,
            density,
            gravity,
            modes,
            state,
            surface,
            guess: surface.offset,
            geometry: ComGeometry {
                properties: shape.liquid_below(&surface, density)?,
                gradient: [Vector3::zeros(); 2],
                quadratic: Vector3::zeros(),
            },
        };
        liquid.geometry = liquid.com_geometry(&state)?;
        Ok(liquid)
    }

    pub fn state(&self) -> &PendulumState {
        &self.state
    }

    pub fn modes(&self) -> &PendulumModes {
        &self.modes
    }

    /// Mass properties at the current surface (tank frame).
    pub fn properties(&self) -> &MassProperties {
        &self.geometry.properties
    }

    /// The state as numbers: the warm start of its geometry, the angles, the rates.
    pub fn saved_state(&self) -> [f64; 5] {
        let s = &self.state;
        [self.guess, s.angle.x, s.angle.y, s.rate.x, s.rate.y]
    }

    /// Restores [`PendulumLiquid::saved_state`]'s numbers, the geometry found again
    /// from the same warm start, so that the run goes on to the bit as it went.
    pub fn restore(&mut self, saved: &[f64; 5]) -> Result<(), GeometryError> {
        self.surface.offset = saved[0];
        let angle = Vector2::new(saved[1], saved[2]);
        self.set_state(PendulumState { angle, rate: Vector2::new(saved[3], saved[4]) })
    }

    /// Restores a state saved by [`PendulumLiquid::state`] (FMU state rollback).
    pub fn set_state(&mut self, state: PendulumState) -> Result<(), GeometryError> {
        self.geometry = self.com_geometry(&state)?;
        self.state = state;
        Ok(())
    }

    /// Advances the oscillators by `dt` \[s\] with the tank's motion held at `motion`
    /// under gravity `g` (world).
    pub fn step(
        &mut self,
        g: &Vector3<f64>,
        motion: &TankMotion<f64>,
        dt: f64,
    ) -> Result<(), GeometryError> {
        self.advance(g, |_| *motion, dt)
    }

    /// Advances the oscillators by `dt` \[s\] with the tank moving as `motion_at(τ)`,
    /// τ ∈ [0, dt], under gravity `g` (world), by classical Runge–Kutta; the effective
    /// gravity at each stage is taken at the com of the step's start.
    pub fn advance(
        &mut self,
        g: &Vector3<f64>,
        motion_at: impl Fn(f64) -> TankMotion<f64>,
        dt: f64,
    ) -> Result<(), GeometryError> {
        let pull = |tau: f64| {
            let effective = self.effective_gravity_tank(g, &motion_at(tau));
            (surface_angles(&-effective), effective.norm() / self.gravity)
        };
        let strongest = pull(0.0).1.max(pull(dt).1);
        let fastest = self.modes.omega.amax() * strongest.sqrt();
        let substeps =
            (dt * fastest * STEPS_PER_PERIOD / std::f64::consts::TAU).ceil().max(1.0) as usize;
        let h = dt / substeps as f64;
        let derivative = |s: &PendulumState, tau: f64| {
            let (target, strength) = pull(tau);
            PendulumState { angle: s.rate, rate: self.swing(s, &target, strength) }
        };
        let mut s = self.state;
        for i in 0..substeps {
            let tau = i as f64 * h;
            let k1 = derivative(&s, tau);
            let k2 = derivative(&s.plus(&k1, 0.5 * h), tau + 0.5 * h);
            let k3 = derivative(&s.plus(&k2, 0.5 * h), tau + 0.5 * h);
            let k4 = derivative(&s.plus(&k3, h), tau + h);
            s.angle += (k1.angle + 2.0 * (k2.angle + k3.angle) + k4.angle) * (h / 6.0);
            s.rate += (k1.rate + 2.0 * (k2.rate + k3.rate) + k4.rate) * (h / 6.0);
        }
        self.set_state(s)
    }

    /// The angular accelerations of the surface towards `target` (φ_e, θ_e) under an
    /// effective gravity of `strength` times g.
    fn swing<T: RealField + Copy>(
        &self,
        s: &PendulumState,
        target: &Vector2<T>,
        strength: T,
    ) -> Vector2<T> {
        let t = |x: f64| T::from_f64(x).expect("f64 converts");
        Vector2::from_fn(|i, _| {
            let (omega, zeta) = (t(self.modes.omega[i]), t(self.modes.damping[i]));
            -t(2.0) * zeta * omega * t(s.rate[i])
                - omega * omega * strength * (t(s.angle[i]) - target[i]).sin()
        })
    }

    /// g_eff = g − a − dw × c − w × (w × c) at the com, in tank axes.
    fn effective_gravity_tank(&self, g: &Vector3<f64>, motion: &TankMotion<f64>) -> Vector3<f64> {
        let rot = rotation(&motion.q);
        let c = rot * self.geometry.properties.com;
        let (w, dw) = (motion.w, motion.dw);
        rot.transpose() * (g - motion.a - dw.cross(&c) - w.cross(&w.cross(&c)))
    }

    /// The liquid's wrench on the tank (world frame, about the tank origin) at the
    /// current state for the tank moving with `motion` under `g`, generic over the
    /// scalar of the motion.
    pub fn wrench<T: RealField + Copy>(
        &self,
        g: &Vector3<f64>,
        motion: &TankMotion<T>,
    ) -> Wrench<T> {
        let t = |x: f64| T::from_f64(x).expect("f64 converts");
        let lift = |v: &Vector3<f64>| v.map(t);
        let geometry = &self.geometry;
        let m = t(geometry.properties.mass);
        let rot = rotation(&motion.q);
        let (w, dw) = (motion.w, motion.dw);
        let c = rot * lift(&geometry.properties.com);
        // The effective gravity and its surface angles, in the scalar of the motion.
        let effective =
            rot.transpose() * (lift(g) - motion.a - dw.cross(&c) - w.cross(&w.cross(&c)));
        let target = surface_angles(&-effective);
        let strength = effective.norm() / t(self.gravity);
        let accel = self.swing(&self.state, &target, strength);
        let rate = self.state.rate;
        let [dc_phi, dc_theta] = geometry.gradient;
        let velocity_rel = lift(&(dc_phi * rate.x + dc_theta * rate.y));
        let accel_rel =
            lift(&dc_phi) * accel.x + lift(&dc_theta) * accel.y + lift(&geometry.quadratic);
        let a_c = motion.a
            + dw.cross(&c)
            + w.cross(&w.cross(&c))
            + w.cross(&(rot * velocity_rel)) * t(2.0)
            + rot * accel_rel;
        let force = (lift(g) - a_c) * m;
        let j: Matrix3<T> = rot * geometry.properties.inertia.map(t) * rot.transpose();
        let torque = c.cross(&force) - j * dw - w.cross(&(j * w));
        Wrench { force, torque }
    }

    /// Mass properties and com derivatives at `state`. The quadratic terms are
    /// (∂G/∂s · ṡ) ṡ, G the gradient, with ∂G/∂s · ṡ from G one small step ahead along
    /// the swing (taken first, so that the state's own surface is the last one found).
    fn com_geometry(&mut self, state: &PendulumState) -> Result<ComGeometry, GeometryError> {
        self.guess = self.surface.offset;
        let speed = state.rate.norm();
        let ahead = if speed > 0.0 {
            let step = SWING_STEP / speed;
            Some((step, self.level_at(&(state.angle + state.rate * step))?.1))
        } else {
            None
        };
        let (properties, gradient) = self.level_at(&state.angle)?;
        let quadratic = ahead.map_or(Vector3::zeros(), |(step, [phi, theta])| {
            ((phi - gradient[0]) * state.rate.x + (theta - gradient[1]) * state.rate.y) / step
        });
        Ok(ComGeometry { properties, gradient, quadratic })
    }

    /// The liquid under the level surface of normal n(angle), warm-started from the
    /// last surface, which it then becomes, and its com's gradient in the angles: a
    /// volume-preserving turn δn of the surface moves the com by −J δn / V, J the
    /// surface's second area moment about its centroid.
    fn level_at(
        &mut self,
        angle: &Vector2<f64>,
    ) -> Result<(MassProperties, [Vector3<f64>; 2]), GeometryError> {
        let normal = surface_normal(angle);
        let guess = Some(self.surface.offset);
        let (plane, LiquidBelow { properties, surface, .. }) =
            self.shape.level_liquid(&normal, self.volume, guess, self.density)?;
        self.surface = plane;
        let (phi, theta) = (angle.x, angle.y);
        let dn_dphi = Vector3::new(-phi.sin() * theta.sin(), phi.cos(), -phi.sin() * theta.cos());
        let dn_dtheta = Vector3::new(phi.cos() * theta.cos(), 0.0, -phi.cos() * theta.sin());
        let shift = |dn: Vector3<f64>| -(surface.second_moment * dn) / properties.volume;
        Ok((properties, [shift(dn_dphi), shift(dn_dtheta)]))
    }
}

impl PendulumState {
    fn plus(&self, rate: &PendulumState, h: f64) -> PendulumState {
        PendulumState { angle: self.angle + rate.angle * h, rate: self.rate + rate.rate * h }
    }
}

/// n(φ, θ) = (cos φ sin θ, sin φ, cos φ cos θ).
pub fn surface_normal(angle: &Vector2<f64>) -> Vector3<f64> {
    let (phi, theta) = (angle.x, angle.y);
    Vector3::new(phi.cos() * theta.sin(), phi.sin(), phi.cos() * theta.cos())
}

/// (φ, θ) of the unit vector along `up`: φ = asin(n_y), θ = atan2(n_x, n_z).
pub fn surface_angles<T: RealField + Copy>(up: &Vector3<T>) -> Vector2<T> {
    let n = up / up.norm();
    Vector2::new(n.y.asin(), n.x.atan2(n.z))
}

#[cfg(test)]
#[path = "pendulum_tests.rs"]
mod tests;
