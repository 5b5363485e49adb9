//! The window-matrix cache: each communication window's first Newton matrix, a
//! function of its start state and tank motion alone, shared between the clones the
//! FMI layer restores for a window's re-evaluations.

use std::sync::{Arc, Mutex};

use dynamics::{Error, GeneralizedAlpha, State, StepMatrix};

use crate::liquid::{LiquidSystem, TankMotion};

pub(super) type WindowMatrix = Arc<Mutex<Option<(WindowKey, StepMatrix)>>>;

/// What a window's first Newton matrix depends on: the state it starts from, the tank
/// motion at its start and the sub-step size, compared bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct WindowKey {
    state: Vec<u64>,
    motion: Vec<u64>,
    h: u64,
}

impl WindowKey {
    fn new(state: &State, motion: &TankMotion, h: f64) -> WindowKey {
        let m = motion;
        let values = m.q.iter().chain(&m.a).chain(&m.w).chain(&m.dw);
        let motion = values.map(|x| x.to_bits()).collect();
        let state = state.to_vec().iter().map(|x| x.to_bits()).collect();
        WindowKey { state, motion, h: h.to_bits() }
    }
}

/// Gives the window's first sub-step its Newton matrix: the one evaluated at the
/// predictor under the tank motion at the window's start (`start`), which is a
/// function of the state and the start motion alone. A strongly coupled master
/// re-steps a window from the same state with inputs that differ only in their slope,
/// so every re-evaluation reuses the factorization of the first (`cache`), and a
/// restored state replays bit for bit whether the cache is there or not.
pub(super) fn start_matrix(
    integrator: &mut GeneralizedAlpha,
    body: &mut LiquidSystem,
    state: &State,
    cache: &mut Option<(WindowKey, StepMatrix)>,
    start: TankMotion,
    target: f64,
) -> Result<(), Error> {
    let h = integrator.next_step_size(state, target);
    let key = WindowKey::new(state, &start, h);
    if let Some((k, m)) = cache {
        if *k == key {
            integrator.set_step_matrix(m.clone());
            return Ok(());
        }
    }
    body.set_motion(start);
    integrator.prepare_step_matrix(body, state, h)?;
    *cache = integrator.step_matrix().map(|m| (key, m));
    Ok(())
}
