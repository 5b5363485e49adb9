//! The columns of the quasi-Newton methods: differences of residuals `ΔR` and of map
//! values `ΔX̃` between iterations of a window, kept for a few windows (reuse), newest
//! first. Shared by composition: IQN-ILS holds one; an IQN-IMVJ could hold the same.

use std::collections::VecDeque;

use super::sub;

/// One column pair: `v = r_k - r_{k-1}`, `w = H(x_k) - H(x_{k-1})`.
#[derive(Clone, Debug)]
pub struct Column {
    pub v: Vec<f64>,
    pub w: Vec<f64>,
}

#[derive(Clone, Debug)]
pub struct QnHistory {
    reused_windows: usize,
    /// Columns of this window, oldest first.
    current: Vec<Column>,
    /// Columns of past windows, the newest window first (each oldest first).
    past: VecDeque<Vec<Column>>,
    /// Residual and map value of the last iteration of this window.
    last: Option<(Vec<f64>, Vec<f64>)>,
}

impl QnHistory {
    /// Keeps the columns of up to `reused_windows` past windows.
    pub fn new(reused_windows: usize) -> QnHistory {
        QnHistory { reused_windows, current: Vec::new(), past: VecDeque::new(), last: None }
    }

    /// Records an iteration: a new column from the difference to the last one, if any.
    pub fn push(&mut self, residual: &[f64], value: &[f64]) {
        if let Some((r, h)) = &self.last {
            self.current.push(Column { v: sub(residual, r), w: sub(value, h) });
        }
        self.last = Some((residual.to_vec(), value.to_vec()));
    }

    pub fn len(&self) -> usize {
        self.current.len() + self.past.iter().map(Vec::len).sum::<usize>()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// All columns, newest first.
    pub fn columns(&self) -> impl Iterator<Item = &Column> {
        let past = self.past.iter().flat_map(|w| w.iter().rev());
        self.current.iter().rev().chain(past)
    }

    /// Removes the column at `index` of [`columns`](QnHistory::columns).
    pub fn remove(&mut self, index: usize) {
        let mut i = index;
        if i < self.current.len() {
            let n = self.current.len();
            self.current.remove(n - 1 - i);
            return;
        }
        i -= self.current.len();
        for (k, window) in self.past.iter_mut().enumerate() {
            if i < window.len() {
                let n = window.len();
                window.remove(n - 1 - i);
                if window.is_empty() {
                    // An empty past window would break `truncate`'s oldest-first drop.
                    self.past.remove(k);
                }
                return;
            }
            i -= window.len();
        }
        debug_assert!(false, "column {index} out of range");
    }

    /// Drops the oldest past columns until at most `max` are left, and the oldest of this
    /// window beyond `max_current` (this window's own columns go last: dropping them
    /// turns the method into a truncated Anderson mixing, which can diverge).
    pub fn truncate(&mut self, max: usize, max_current: usize) {
        while self.len() > max {
            let Some(window) = self.past.back_mut() else { break };
            if !window.is_empty() {
                window.remove(0);
            }
            if window.is_empty() {
                self.past.pop_back();
            }
        }
        let excess = self.current.len().saturating_sub(max_current);
        self.current.drain(..excess);
    }

    /// Ends the window: its columns become the newest past window.
    pub fn end_window(&mut self) {
        let current = std::mem::take(&mut self.current);
        if self.reused_windows > 0 && !current.is_empty() {
            self.past.push_front(current);
        }
        self.past.truncate(self.reused_windows);
        self.last = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_newest_first_across_windows_and_removable() {
        let mut h = QnHistory::new(1);
        for k in 0..3 {
            h.push(&[k as f64], &[10.0 * k as f64]);
        }
        h.end_window();
        h.push(&[0.0], &[0.0]);
        h.push(&[5.0], &[7.0]);
        let v: Vec<f64> = h.columns().map(|c| c.v[0]).collect();
        assert_eq!(v, [5.0, 1.0, 1.0]);
        h.remove(1);
        assert_eq!(h.len(), 2);
        h.truncate(1, 1);
        assert_eq!(h.columns().map(|c| c.w[0]).collect::<Vec<_>>(), [7.0]);
        h.end_window();
        h.end_window(); // only one past window is kept
        assert_eq!(h.len(), 1);
    }

    /// Regression: the truck lane change with the rigid liquid (IQN-ILS, 8 reused
    /// windows) panicked in `truncate` after the filter had removed every column of a
    /// past window, leaving it empty at the back.
    #[test]
    fn truncate_after_a_past_window_was_filtered_empty() {
        let mut h = QnHistory::new(3);
        for window in 0..3 {
            for k in 0..2 {
                h.push(&[(window + k) as f64], &[k as f64]);
            }
            h.end_window();
        }
        assert_eq!(h.len(), 3);
        // The oldest window's only column (the last of `columns`) is filtered out.
        h.remove(2);
        h.push(&[0.0], &[0.0]);
        h.push(&[1.0], &[2.0]);
        h.truncate(1, 1);
        assert_eq!(h.len(), 1);
        assert_eq!(h.columns().map(|c| c.w[0]).collect::<Vec<_>>(), [2.0]);
    }
}
