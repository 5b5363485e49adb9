//! Tread brakes: a braking torque on every wheelset of a braked car, reacted by its
//! truck frame, set by a speed- and load-dependent law (thesis Sec. 3.6.2.2: "the
//! nonlinear braking torque associated with the vehicle loads and forward velocities";
//! the law itself is not given).
//!
//! Per car (railcar.md B1): F_b = A_b · m g · k(V) · r(t − τ) · ρ(V), shared by its four
//! wheelsets as torques T = r₀ F_b / 4, where
//! - m g is the car's gross weight (load weighing: the brake force grows with the load),
//! - k(V) = (V + 100)/(5V + 100), V in km/h, the speed factor of cast-iron shoes
//!   (Karwatzki's friction formula, railcar.md B1 [M]): 0.47 at 40 km/h, 0.84 at 5,
//! - r is the brake cylinder's build-up, linear from 0 to 1 over `build_up`, starting at
//!   the application time plus the car's signal delay τ,
//! - ρ releases the brake below `release_speed` (smoothly over 1 km/h), so that the train
//!   is braked to that speed, not to a stop.
//!
//! A_b is calibrated ([`BrakeParams::calibrate`]) so that the conventional run goes from
//! 40 to 5 km/h in 40 s, as the thesis's does (railcar.md B2).
//!
//! Systems (railcar.md B3): *conventional* as the thesis models it brakes the lead car
//! only; with `lead_only` off every car brakes, car i after τ_i = i L / c_p (the brake
//! pipe's propagation speed c_p). *ECP* brakes every car at once (or car i after
//! i × `ecp_skew`, an asymmetry for studies). Both with the same build-up.

use dynamics::multibody::{rotation, BodyId, BodyMotion, ForceElement};
use dynamics::port::Wrench;
use nalgebra::Vector3;

/// km/h in m/s.
pub const KMH: f64 = 1.0 / 3.6;

/// Spin rate [rad/s] below which the braking torque fades with the relative spin of
/// wheelset and frame (T ∝ Ω/√(Ω² + Ω_ε²)): a smooth stand-in for the shoe's friction
/// sign, 0.1 rad/s (a wheel rolling at 5 cm/s).
const SPIN_EPSILON: f64 = 0.1;

/// The brake system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BrakeSystem {
    Conventional,
    Ecp,
}

/// The brakes of a train.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrakeParams {
    pub system: BrakeSystem,
    /// Conventional braking of the lead car only (the thesis's proxy).
    pub lead_only: bool,
    /// Conventional: brake signal propagation speed c_p [m/s] (∞: no delay; railcar.md
    /// B3 quotes ALTRIOS's ~800 ft/s = 244 m/s).
    pub propagation_speed: f64,
    /// Brake cylinder build-up [s] (2 s, railcar.md B3, in both systems).
    pub build_up: f64,
    /// ECP: car i applies i times this later [s] (0: all at once; railcar.md B4 proposes
    /// 0.2 s as the asymmetry that lets identical cars' coupler see the liquid).
    pub ecp_skew: f64,
    /// A_b [1]: the brake force per unit of gross weight and speed factor.
    pub ratio: f64,
    /// Speed below which the brakes release [m/s] (5 km/h).
    pub release_speed: f64,
    /// Application time [s].
    pub start: f64,
}

impl Default for BrakeParams {
    /// The thesis's case: conventional on the lead car, applied at t = 1 s, A_b
    /// calibrated for two default cars (`default_ratio_is_calibrated` checks it).
    fn default() -> BrakeParams {
        BrakeParams {
            system: BrakeSystem::Conventional,
            lead_only: true,
            propagation_speed: f64::INFINITY,
            build_up: 2.0,
            ecp_skew: 0.0,
            ratio: DEFAULT_RATIO,
            release_speed: 5.0 * KMH,
            start: 1.0,
        }
    }
}

/// A_b of [`BrakeParams::default`]: [`BrakeParams::calibrate`] for two default cars
/// (52 771 kg each with their rotating wheelsets' 4 × 100 kg·m² / r²), conventional on
/// the lead car, 40 → 5 km/h in 40.0 s from the application.
pub const DEFAULT_RATIO: f64 = 0.090_178;

/// Speed factor k(V) = (V + 100)/(5V + 100), V in km/h, of `speed` [m/s].
pub fn speed_factor(speed: f64) -> f64 {
    let v = speed.abs() / KMH;
    (v + 100.0) / (5.0 * v + 100.0)
}

impl BrakeParams {
    /// Whether car `i` (0: the lead car) brakes, and its signal delay [s] for cars of
    /// length `car_length` [m].
    pub fn delay(&self, i: usize, car_length: f64) -> Option<f64> {
        match self.system {
            BrakeSystem::Ecp => Some(i as f64 * self.ecp_skew),
            BrakeSystem::Conventional if self.lead_only => (i == 0).then_some(0.0),
            BrakeSystem::Conventional => Some(i as f64 * car_length / self.propagation_speed),
        }
    }

    /// The fraction r(t − τ) ρ(V) of the full brake force at time `t` [s] for delay τ and
    /// speed [m/s].
    pub fn application(&self, t: f64, delay: f64, speed: f64) -> f64 {
        let ramp = ((t - self.start - delay) / self.build_up).clamp(0.0, 1.0);
        let u = ((speed.abs() - self.release_speed) / (1.0 * KMH) + 1.0).clamp(0.0, 1.0);
        ramp * u * u * (3.0 - 2.0 * u)
    }

    /// The braking force [N] of a car of gross mass `mass` [kg] at `t`, `speed`.
    pub fn force(&self, mass: f64, g: f64, t: f64, delay: f64, speed: f64) -> f64 {
        self.ratio * mass * g * speed_factor(speed) * self.application(t, delay, speed)
    }

    /// Time [s] from the application until the train `stop` describes slows from
    /// `stop.from` to `stop.to`, by the point-mass equation
    /// (Σ m_i + Σ m_rot,i) dV/dt = −Σ F_b,i, RK4 at 1 ms. None if it never gets there
    /// within 600 s.
    pub fn stopping_time(&self, stop: &Stop) -> Option<f64> {
        let total: f64 = stop.cars.iter().map(|(m, r)| m + r).sum();
        let decel = |t: f64, v: f64| {
            let f: f64 = (stop.cars.iter().enumerate())
                .filter_map(|(i, (m, _))| {
                    let d = self.delay(i, stop.car_length)?;
                    Some(self.force(*m, stop.gravity, t, d, v))
                })
                .sum();
            -f / total
        };
        let dt = 1e-3;
        let (mut t, mut v) = (self.start, stop.from);
        for n in 1..=600_000 {
            let k1 = decel(t, v);
            let k2 = decel(t + 0.5 * dt, v + 0.5 * dt * k1);
            let k3 = decel(t + 0.5 * dt, v + 0.5 * dt * k2);
            let k4 = decel(t + dt, v + dt * k3);
            let v1 = v + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            let t1 = self.start + n as f64 * dt;
            if v1 <= stop.to {
                return Some(t1 - dt * (v1 - stop.to) / (v1 - v) - self.start);
            }
            (t, v) = (t1, v1);
        }
        None
    }

    /// A_b for which [`BrakeParams::stopping_time`] is `target` [s], by bisection.
    pub fn calibrate(&self, stop: &Stop, target: f64) -> f64 {
        let (mut lo, mut hi): (f64, f64) = (1e-4, 1.0);
        for _ in 0..60 {
            let mid = (lo * hi).sqrt();
            let t = BrakeParams { ratio: mid, ..*self }.stopping_time(stop);
            if t.is_none_or(|t| t > target) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        (lo * hi).sqrt()
    }
}

/// A train braking as a point mass: per car (its gross mass, its rotating wheelsets'
/// equivalent mass Σ J/r²) [kg], gravity [m/s²], the speeds [m/s] and the car length [m]
/// (for the signal delays).
#[derive(Clone, Copy, Debug)]
pub struct Stop<'a> {
    pub cars: &'a [(f64, f64)],
    pub gravity: f64,
    pub from: f64,
    pub to: f64,
    pub car_length: f64,
}

/// The brake of one wheelset: a torque about its axle, reacted by its truck frame.
#[derive(Clone, Debug)]
pub struct BrakeElement {
    pub wheelset: BodyId,
    pub frame: BodyId,
    pub law: BrakeParams,
    /// Gross mass of the car [kg] and gravity [m/s²].
    pub car_mass: f64,
    pub gravity: f64,
    /// The car's signal delay [s].
    pub delay: f64,
    /// Wheel radius r₀ [m] and the number of braked wheelsets of the car.
    pub radius: f64,
    pub wheelsets: f64,
}

impl BrakeElement {
    /// The braking torque's magnitude [N·m] at time t for the wheelset's motion.
    pub fn torque(&self, t: f64, wheelset: &BodyMotion) -> f64 {
        let f = self.law.force(self.car_mass, self.gravity, t, self.delay, wheelset.v.norm());
        self.radius * f / self.wheelsets
    }
}

impl ForceElement for BrakeElement {
    fn bodies(&self) -> [BodyId; 2] {
        [self.wheelset, self.frame]
    }

    fn wrench(&mut self, t: f64, motion: &[BodyMotion; 2]) -> [Wrench; 2] {
        let axle = (rotation(&motion[0].p) * Vector3::y()).normalize();
        let spin = (motion[0].w - motion[1].w).dot(&axle);
        let sign = spin / (spin * spin + SPIN_EPSILON * SPIN_EPSILON).sqrt();
        let torque = axle * (self.torque(t, &motion[0]) * sign);
        let force = Vector3::zeros();
        [Wrench { force, torque: -torque }, Wrench { force, torque }]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_cars() -> Vec<(f64, f64)> {
        let c = crate::rail::params::CarParams::default();
        let rot = 4.0 * c.wheelset.inertia.y / 0.457_f64.powi(2);
        vec![(c.gross_mass(), rot); 2]
    }

    #[test]
    fn default_ratio_is_calibrated() {
        let b = BrakeParams::default();
        let cars = default_cars();
        let gravity = crate::rail::params::STANDARD_GRAVITY;
        let stop = Stop { cars: &cars, gravity, from: 40.0 * KMH, to: 5.0 * KMH, car_length: 13.7 };
        let t = b.stopping_time(&stop).unwrap();
        let calibrated = b.calibrate(&stop, 40.0);
        println!(
            "A_b calibrated {calibrated:.6}, default {DEFAULT_RATIO}: 40 -> 5 km/h in {t:.3} s"
        );
        assert!((t - 40.0).abs() < 0.01, "{t}");
        // ECP brakes both cars: twice the deceleration, about half the time.
        let ecp = BrakeParams { system: BrakeSystem::Ecp, ..b }.stopping_time(&stop).unwrap();
        println!("ECP: {ecp:.3} s");
        assert!(ecp < 0.55 * t && ecp > 0.45 * t, "{ecp}");
    }

    #[test]
    fn speed_factor_and_release() {
        assert!((speed_factor(40.0 * KMH) - 140.0 / 300.0).abs() < 1e-12);
        assert!((speed_factor(5.0 * KMH) - 0.84).abs() < 1e-12);
        let b = BrakeParams::default();
        assert_eq!(b.application(0.5, 0.0, 10.0), 0.0);
        assert!((b.application(2.0, 0.0, 10.0) - 0.5).abs() < 1e-12);
        assert_eq!(b.application(9.0, 0.0, 5.0 * KMH), 1.0);
        assert!(b.application(9.0, 0.0, 4.0 * KMH) < 1e-12);
        assert_eq!(b.delay(1, 13.7), None);
        let real = BrakeParams { lead_only: false, propagation_speed: 244.0, ..b };
        assert!((real.delay(1, 13.7).unwrap() - 13.7 / 244.0).abs() < 1e-15);
        let skewed = BrakeParams { system: BrakeSystem::Ecp, ecp_skew: 0.2, ..b };
        assert_eq!((skewed.delay(0, 13.7), skewed.delay(1, 13.7)), (Some(0.0), Some(0.2)));
    }
}
