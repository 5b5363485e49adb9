//! The four-bar Ackermann steering of thesis Sec. 2.6.2 (Figs. 2.9-2.10): the front
//! axle is the ground link, the two steering knuckles with their tie-rod arms turn on
//! vertical kingpins at the axle ends, and the tie rod joins the arm ends behind the
//! axle. Plan view, x forward, y left, angles positive counter-clockwise from above
//! (a left turn steers both wheels by δ > 0).
//!
//! Geometry (Fig. 2.10): kingpins t apart; arms of length r at the angle β to the
//! normal of the axle, pointing back and inward, so h = r cos β behind the axle and
//! s = t − 2 r sin β apart (the tie rod). With tan β = (t/2)/L the arm lines meet at
//! the rear axle centre, the classical Ackermann approximation.

use nalgebra::Vector2;

/// The linkage dimensions \[m, rad\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteeringGeometry {
    /// Kingpin spacing t \[m\] (thesis: the axle length, 1.939 m).
    pub kingpin_track: f64,
    /// Tie-rod arm length r \[m\] (thesis: 0.3878 m).
    pub arm: f64,
    /// Arm angle β to the axle normal \[rad\] (thesis: 13.42°).
    pub arm_angle: f64,
}

impl Default for SteeringGeometry {
    fn default() -> SteeringGeometry {
        SteeringGeometry { kingpin_track: 1.939, arm: 0.3878, arm_angle: 13.42_f64.to_radians() }
    }
}

/// Bisection steps of [`SteeringGeometry::right_angle`]: 60 halvings of a 1.6 rad
/// bracket leave 1.4e-18 rad, below rounding.
const BISECTION_STEPS: usize = 60;

impl SteeringGeometry {
    /// Distance h = r cos β \[m\] of the tie rod behind the axle (thesis: 0.3772 m).
    pub fn tie_rod_offset(&self) -> f64 {
        self.arm * self.arm_angle.cos()
    }

    /// Tie-rod length s = t − 2 r sin β \[m\] (thesis: 1.7590 m).
    pub fn tie_rod_length(&self) -> f64 {
        self.kingpin_track - 2.0 * self.arm * self.arm_angle.sin()
    }

    /// Kingpin (x, y) of the left (`side` = 1) or right (−1) knuckle.
    fn kingpin(&self, side: f64) -> Vector2<f64> {
        Vector2::new(0.0, side * 0.5 * self.kingpin_track)
    }

    /// Arm end (x, y) of the `side` knuckle steered by δ \[rad\].
    pub fn arm_end(&self, side: f64, delta: f64) -> Vector2<f64> {
        // At δ = 0 the arm points back and inward: (−cos β, −side sin β).
        let a = std::f64::consts::PI + side * self.arm_angle + delta;
        self.kingpin(side) + Vector2::new(a.cos(), a.sin()) * self.arm
    }

    /// Right-wheel angle δ_R \[rad\] that the linkage gives for the left-wheel angle
    /// δ_L, |δ_L| < 0.8 rad: the root of |A_L(δ_L) − A_R(δ_R)| = s in (−0.8, 0.8).
    ///
    /// Written out by bisection: the tie-rod length is monotone in δ_R on that bracket
    /// (the right arm swings across the tie-rod line), and a one-dimensional root needs
    /// no crate.
    pub fn right_angle(&self, left: f64) -> f64 {
        let s = self.tie_rod_length();
        let a_l = self.arm_end(1.0, left);
        let gap = |right: f64| (a_l - self.arm_end(-1.0, right)).norm() - s;
        let (mut lo, mut hi) = (-0.8, 0.8);
        let rising = gap(hi) > gap(lo);
        for _ in 0..BISECTION_STEPS {
            let mid = 0.5 * (lo + hi);
            if (gap(mid) > 0.0) == rising {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// Ideal Ackermann right-wheel angle for the left-wheel angle δ_L and wheelbase L
    /// \[m\]: both wheel axes through one centre on the rear axle line,
    /// cot δ_R − cot δ_L = t/L (written with tangents so that δ = 0 is regular).
    pub fn ackermann_right(&self, left: f64, wheelbase: f64) -> f64 {
        let tan_l = left.tan();
        (wheelbase * tan_l / (wheelbase + self.kingpin_track * tan_l)).atan()
    }

    /// Left-wheel angle δ_L \[rad\] of ideal Ackermann steering for a path of signed
    /// curvature κ \[1/m\] (left turns positive) at the front axle centre, the turn
    /// centre on the rear axle line: the rear axle centre runs on the radius
    /// R_r = √(1/κ² − L²), so κ_r = κ / √(1 − κ² L²) and
    /// tan δ_L = L κ_r / (1 − κ_r t/2).
    pub fn ackermann_left(&self, curvature: f64, wheelbase: f64) -> f64 {
        let k_r = curvature / (1.0 - (curvature * wheelbase).powi(2)).sqrt();
        (wheelbase * k_r / (1.0 - 0.5 * k_r * self.kingpin_track)).atan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_dimensions_follow_from_r_and_beta() {
        let g = SteeringGeometry::default();
        // Thesis Sec. 2.6.2: h = 0.3772 m, s = 1.7590 m (given to 4 digits).
        assert!((g.tie_rod_offset() - 0.3772).abs() < 5e-5, "{}", g.tie_rod_offset());
        assert!((g.tie_rod_length() - 1.7590).abs() < 5e-5, "{}", g.tie_rod_length());
        // β = atan(t / 2L) = 13.418° with L = 4.064 m (the arm lines meet at the rear
        // axle); the thesis rounds it to 13.42°, i.e. to within 0.005° = 8.7e-5 rad.
        assert!((g.arm_angle - (0.5 * 1.939_f64 / 4.064).atan()).abs() < 8.7e-5);
    }

    #[test]
    fn linkage_closes_and_is_symmetric() {
        let g = SteeringGeometry::default();
        assert!(g.right_angle(0.0).abs() < 1e-15);
        for left in [-0.5, -0.2, 0.1, 0.4] {
            let right = g.right_angle(left);
            let gap = (g.arm_end(1.0, left) - g.arm_end(-1.0, right)).norm();
            assert!((gap - g.tie_rod_length()).abs() < 1e-14);
            // Mirror image: a right turn of the right wheel by −δ_R turns the left by −δ_L.
            assert!((g.right_angle(-right) + left).abs() < 1e-12);
        }
    }

    #[test]
    fn ackermann_left_angle_inverts_the_turn_radius() {
        let (g, l) = (SteeringGeometry::default(), 4.064);
        for k in [-0.02, -1e-3, 0.0, 1e-3, 0.02] {
            let left = g.ackermann_left(k, l);
            let right = g.ackermann_right(left, l);
            // Front axle centre on the circle of radius 1/κ about the turn centre
            // (−L, 1/κ_r): its radius from both wheel angles.
            let k_r =
                if left == 0.0 { 0.0 } else { 1.0 / (l / left.tan() + 0.5 * g.kingpin_track) };
            let k_r2 =
                if right == 0.0 { 0.0 } else { 1.0 / (l / right.tan() - 0.5 * g.kingpin_track) };
            assert!((k_r - k_r2).abs() < 1e-15, "{k_r} {k_r2}");
            let k_front = k_r / (1.0 + (k_r * l).powi(2)).sqrt();
            assert!((k_front - k).abs() < 1e-15, "{k_front} vs {k}");
        }
    }
}
