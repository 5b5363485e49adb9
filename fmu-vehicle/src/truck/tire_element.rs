//! A brush tire ([`crate::tire::evaluate`]) on one wheel body as a
//! [`ForceElement`]: the wheel's centre of mass is its centre, its body y axis the
//! spin axis ê. The tire force acts at the contact point; `TireOutput::torque` is
//! already the moment about the wheel centre, so the wrench is (F, M) directly.

use crate::tire::{evaluate, GroundPlane, TireOutput, TireParams, WheelState};
use dynamics::multibody::{rotation, BodyId, BodyMotion, ForceElement, GROUND};
use dynamics::port::Wrench;
use nalgebra::Vector3;

/// One tire between a wheel body and the ground plane.
#[derive(Clone, Debug)]
pub struct TireElement {
    /// The wheel body (spin axis = body y axis).
    pub wheel: BodyId,
    /// Tire parameters.
    pub params: TireParams,
    /// The road.
    pub ground: GroundPlane,
}

impl TireElement {
    /// The wheel state of a body motion. p is not renormalized by the multibody code
    /// (smooth difference quotients), so the axis A(p) e_y is normalized here.
    pub fn wheel_state(m: &BodyMotion) -> WheelState {
        let axis = (rotation(&m.p) * Vector3::y()).normalize();
        WheelState { centre: m.r, velocity: m.v, axis, angular_velocity: m.w }
    }

    /// The full tire output for a body motion (None out of contact).
    pub fn output(&self, m: &BodyMotion) -> Option<TireOutput> {
        evaluate(&self.params, &Self::wheel_state(m), &self.ground)
    }
}

impl ForceElement for TireElement {
    fn bodies(&self) -> [BodyId; 2] {
        [self.wheel, GROUND]
    }

    fn wrench(&mut self, _t: f64, motion: &[BodyMotion; 2]) -> [Wrench; 2] {
        match self.output(&motion[0]) {
            Some(o) => [Wrench { force: o.force, torque: o.torque }, Wrench::default()],
            None => [Wrench::default(); 2],
        }
    }
}
