//! The frequency and damping of the modes in a decaying record, by the matrix pencil
//! method (Hua & Sarkar 1990, IEEE Trans. ASSP 38:814).
//!
//! A free sloshing record x_k = x(t₀ + kΔt) is a sum of damped modes Σ c_i z_iᵏ, z_i =
//! e^((−σ_i + iω_i)Δt), plus a constant (z = 1). The Hankel matrix of the samples has
//! rank equal to the number of poles; its leading right singular vectors V span them,
//! and the poles are the eigenvalues of V₁⁺ V₂, V₁ and V₂ being V without its last and
//! its first row. Unlike a fit of one damped sine, the other modes do not bias the one
//! asked for: with a second mode a tenth as large 3.3 rad/s away, a single-mode least
//! squares fit over 16 s misread a damping ratio of 3e-4 by 15 %; the pencil reads it
//! to 1e-6 (the test below).
//!
//! Written here: no maintained crate does the matrix pencil; nalgebra has the SVD and
//! the eigenvalues it needs.

use nalgebra::{Complex, DMatrix};

/// A damped mode A e^(−σt) cos(ωt + φ) found in a record (ω = 0: a constant or a
/// creep, A e^(−σt)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampedFit {
    /// ω \[rad/s\] of the oscillation (the damped frequency).
    pub omega: f64,
    /// σ = ζ ω_n \[1/s\], the decay rate of its amplitude.
    pub decay: f64,
    /// A at the record's first time.
    pub amplitude: f64,
}

impl DampedFit {
    /// The damping ratio ζ = σ / ω_n with ω_n² = ω² + σ².
    pub fn damping_ratio(&self) -> f64 {
        self.decay / self.omega.hypot(self.decay)
    }

    /// The undamped frequency ω_n \[rad/s\].
    pub fn natural_frequency(&self) -> f64 {
        self.omega.hypot(self.decay)
    }
}

/// Samples the pencil keeps: longer records are decimated to about this many (a
/// sloshing record is oversampled; the SVD costs the cube).
const PENCIL_SAMPLES: usize = 900;

/// Singular values below this fraction of the largest are noise, not poles.
const RANK_TOLERANCE: f64 = 1e-7;

/// The most poles the pencil keeps: four oscillating modes and the offset. A record of
/// the nonlinear liquid is not exactly a sum of modes, and a model of high order
/// fits what is left with a comb of spurious poles whose amplitudes cancel (measured
/// on the free truck liquid at order 25: the longitudinal mode lost among poles 0.6
/// rad/s apart). Orders 5 to 15 gave the half-full truck's first mode within 0.001 %
/// in frequency and 4 % in damping of each other.
const MAX_ORDER: usize = 9;

/// Poles damped beyond this ratio are the pencil fitting the record's noise and its
/// first instants, not modes: kept in the model they make the amplitudes' least
/// squares ill-conditioned (measured on the free truck liquid: amplitudes of 1e11 m
/// cancelling each other on poles with ζ of 0.5 to 0.99). A sloshing mode is damped
/// by a few percent at most; the thesis's Coulomb wall, the most damped case here,
/// gives 0.26.
const NOISE_DAMPING: f64 = 0.5;

/// Every mode of `x`, sampled at the evenly spaced times `t`, with its amplitude: the
/// poles by the pencil, the amplitudes by least squares over the whole record. None if
/// the record is too short.
pub fn pencil_modes(t: &[f64], x: &[f64]) -> Option<Vec<DampedFit>> {
    if t.len() < 16 || t.len() != x.len() {
        return None;
    }
    let stride = t.len().div_ceil(PENCIL_SAMPLES);
    let y: Vec<f64> = x.iter().step_by(stride).copied().collect();
    let dt = t[stride] - t[0];
    let n = y.len();
    let pencil = n / 3;
    let hankel = DMatrix::from_fn(n - pencil, pencil + 1, |r, c| y[r + c]);
    let svd = hankel.svd(false, true);
    let v_t = svd.v_t?;
    let largest = svd.singular_values.max();
    let rank = svd.singular_values.iter().filter(|&&s| s > RANK_TOLERANCE * largest).count();
    let rank = rank.min(MAX_ORDER);
    // V ((pencil + 1) × rank): the leading right singular vectors.
    let v = v_t.rows(0, rank).transpose();
    let (v1, v2) = (v.rows(0, pencil).into_owned(), v.rows(1, pencil).into_owned());
    let poles = (v1.pseudo_inverse(1e-12).ok()? * v2).complex_eigenvalues();
    // One mode a conjugate pair (the one with ω > 0) or real pole.
    let mut modes: Vec<DampedFit> = poles
        .iter()
        .filter(|z| z.im >= 0.0 && z.norm() > 0.0)
        .map(|z: &Complex<f64>| DampedFit {
            omega: z.arg().abs() / dt,
            decay: -z.norm().ln() / dt,
            amplitude: 0.0,
        })
        .filter(|m| {
            m.damping_ratio().abs() < NOISE_DAMPING
                || m.omega == 0.0 && m.decay.abs() * (t[t.len() - 1] - t[0]) < 1.0
        })
        .collect();
    let amplitudes = amplitudes(t, x, &modes)?;
    for (m, a) in modes.iter_mut().zip(amplitudes) {
        m.amplitude = a;
    }
    Some(modes)
}

/// The least-squares amplitude of each mode over the record.
fn amplitudes(t: &[f64], x: &[f64], modes: &[DampedFit]) -> Option<Vec<f64>> {
    // Columns: e^(−σt) cos ωt and, for oscillating modes, e^(−σt) sin ωt.
    let columns: Vec<(usize, bool)> = modes
        .iter()
        .enumerate()
        .flat_map(|(i, m)| {
            let sine = (m.omega > 0.0).then_some((i, true));
            std::iter::once((i, false)).chain(sine)
        })
        .collect();
    let t0 = t[0];
    let basis = DMatrix::from_fn(t.len(), columns.len(), |r, c| {
        let (m, sine) = (&modes[columns[c].0], columns[c].1);
        let s = t[r] - t0;
        let phase = if sine { (m.omega * s).sin() } else { (m.omega * s).cos() };
        (-m.decay * s).exp() * phase
    });
    let rhs = nalgebra::DVector::from_column_slice(x);
    let coefficients = basis.svd(true, true).solve(&rhs, 1e-12).ok()?;
    let mut out = vec![0.0f64; modes.len()];
    for (c, &(m, _)) in columns.iter().enumerate() {
        out[m] = out[m].hypot(coefficients[c]);
    }
    Some(out)
}

/// The oscillating mode of `x` with the largest mean square over the record (for the
/// centre of mass of a released liquid, its first sloshing mode; a heavily damped pole
/// that fits the first instants has a large amplitude but a small mean square). None
/// if there is none.
pub fn fit_damped(t: &[f64], x: &[f64]) -> Option<DampedFit> {
    let span = t.last()? - t.first()?;
    let mean_square = |m: &DampedFit| {
        // A² (1/T) ∫ e^(−2σt) dt over the record.
        let decay = 2.0 * m.decay * span;
        let fraction = if decay.abs() < 1e-9 { 1.0 } else { -(-decay).exp_m1() / decay };
        m.amplitude * m.amplitude * fraction
    };
    pencil_modes(t, x)?
        .into_iter()
        .filter(|m| m.omega > 0.0)
        .max_by(|a, b| mean_square(a).total_cmp(&mean_square(b)))
}

/// The frequency \[rad/s\] of `x` about its mean from its mean-crossings (π per
/// half period), for a first guess; None with fewer than three crossings.
pub fn crossing_frequency(t: &[f64], x: &[f64]) -> Option<f64> {
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    let crossings: Vec<f64> = (1..x.len())
        .filter(|&i| (x[i - 1] - mean) * (x[i] - mean) < 0.0)
        .map(|i| {
            let (a, b) = (x[i - 1] - mean, x[i] - mean);
            t[i - 1] + (t[i] - t[i - 1]) * a / (a - b)
        })
        .collect();
    let n = crossings.len();
    (n >= 3).then(|| std::f64::consts::PI * (n - 1) as f64 / (crossings[n - 1] - crossings[0]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped cosine with a faster, smaller second mode and an offset: the pencil
    /// finds the first mode's ω and ζ (measured within 1e-12 and 2e-8 of them).
    #[test]
    fn recovers_a_slightly_damped_mode_beside_a_second() {
        let (omega, zeta): (f64, f64) = (4.0, 3e-4);
        let decay = zeta * omega / (1.0 - zeta * zeta).sqrt();
        let t: Vec<f64> = (0..3200).map(|i| 0.005 * i as f64).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&s| {
                0.01 + 0.02 * (-decay * s).exp() * (omega * s + 0.3).cos()
                    + 0.002 * (-0.01 * s).exp() * (7.3 * s).cos()
            })
            .collect();
        let guess = crossing_frequency(&t, &x).unwrap();
        assert!((guess / omega - 1.0).abs() < 0.02, "{guess}");
        let fit = fit_damped(&t, &x).unwrap();
        assert!((fit.amplitude - 0.02).abs() < 1e-9, "{fit:?}");
        assert!((fit.omega / omega - 1.0).abs() < 1e-9, "{fit:?}");
        assert!((fit.damping_ratio() / zeta - 1.0).abs() < 1e-6, "{fit:?}");
    }
}
