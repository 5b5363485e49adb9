//! The ANCF liquid's state serialized into an FMU state and read back: the
//! integrator's counters, its state, the two past sub-step ends and, with modes, the
//! modal basis.

use std::sync::Arc;

use dynamics::{State, Stats, System};
use nalgebra::DMatrix;

use super::derivatives::{past_len, Past};
use super::{AncfLiquid, AncfLiquidError, AncfSetup};
use crate::liquid::{LiquidSystem, ModalBasis};

impl AncfLiquid {
    /// The liquid for `setup` with its state read from `saved` (what
    /// [`AncfLiquid::saved_state`] wrote), the integrator rebuilt on first use.
    pub fn restored(setup: AncfSetup, saved: &[f64]) -> Result<AncfLiquid, AncfLiquidError> {
        let params = setup.integrator_params()?;
        let full = setup.body()?;
        let n = full.n_q();
        let len = saved_len_of(&setup, n);
        if saved.len() != len {
            let what = format!("{} values, expected {len}", saved.len());
            return Err(AncfLiquidError::State(what));
        }
        let m = setup.integrated_count(n);
        let mut state = State::new(0.0, &vec![0.0; m], &vec![0.0; m], 0);
        let (counts, saved) = saved.split_at(STATS_LEN);
        let (state_part, saved) = saved.split_at(state.serialized_len());
        state.read_from(state_part).map_err(|e| AncfLiquidError::State(e.to_string()))?;
        let (past_part, basis_part) = saved.split_at(2 * past_len(m));
        let past = [0, 1].map(|k| Past::read(&past_part[k * past_len(m)..], m));
        let basis = (setup.modes > 0).then(|| Arc::new(read_basis(basis_part, n, m)));
        let body = LiquidSystem::new(full, basis).map_err(AncfLiquidError::Modes)?;
        let earlier = read_stats(counts);
        Ok(AncfLiquid::of_parts(setup, params, body, state, None, earlier, past))
    }

    /// Length of [`AncfLiquid::saved_state`] for `setup`: the integrator state, the two
    /// sub-step ends before it, and with modes the basis (q_s, Φ, ω²: a fresh instance
    /// cannot rebuild it without settling again).
    pub fn saved_len(setup: &AncfSetup) -> Result<usize, AncfLiquidError> {
        Ok(saved_len_of(setup, setup.body()?.n_q()))
    }

    /// The integrator's counts, its state and the modal basis, serialized.
    pub fn saved_state(&self) -> Vec<f64> {
        let mut saved = write_stats(&self.integrator_stats());
        saved.extend(self.state.to_vec());
        self.past.iter().for_each(|p| p.write(&mut saved));
        if let Some(b) = self.body.basis() {
            saved.extend_from_slice(&b.rest);
            saved.extend_from_slice(b.shapes.as_slice());
            saved.extend_from_slice(&b.eigenvalues);
        }
        saved
    }
}

/// [`AncfLiquid::saved_len`] for a liquid of `n` coordinates.
fn saved_len_of(setup: &AncfSetup, n: usize) -> usize {
    let m = setup.integrated_count(n);
    let state = State::new(0.0, &vec![0.0; m], &vec![0.0; m], 0).serialized_len();
    let basis = if setup.modes == 0 { 0 } else { n + n * m + m };
    STATS_LEN + state + 2 * past_len(m) + basis
}

/// Counters of [`Stats`] in a saved state.
const STATS_LEN: usize = 5;

/// The counters as f64 (exact below 2^53).
fn write_stats(s: &Stats) -> Vec<f64> {
    [s.steps, s.rejections, s.newton_iterations, s.factorizations, s.residual_evaluations]
        .map(|c| c as f64)
        .to_vec()
}

fn read_stats(values: &[f64]) -> Stats {
    let c = |i: usize| values[i] as u64;
    Stats {
        steps: c(0),
        rejections: c(1),
        newton_iterations: c(2),
        factorizations: c(3),
        residual_evaluations: c(4),
    }
}

/// The modal basis of `n` coordinates and `m` modes from its serialized values.
fn read_basis(values: &[f64], n: usize, m: usize) -> ModalBasis {
    let (rest, tail) = values.split_at(n);
    let (shapes, eigenvalues) = tail.split_at(n * m);
    ModalBasis {
        rest: rest.to_vec(),
        shapes: DMatrix::from_column_slice(n, m, shapes),
        eigenvalues: eigenvalues.to_vec(),
    }
}
