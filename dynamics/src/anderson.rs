//! Anderson acceleration of the modified Newton iteration (Walker & Ni 2011, type II).
//!
//! With a kept matrix A_old the iteration x ← x + f(x), f = −A_old⁻¹ r(x), is a
//! fixed-point iteration that contracts only linearly, at the rate of A_old's error.
//! Anderson mixing takes the last m differences ΔX of the iterates and ΔF of their
//! increments, finds γ = argmin ‖f − ΔF γ‖ and steps by f − (ΔX + ΔF) γ instead: a
//! secant update of A_old⁻¹ on the span of the recent increments, for the price of m
//! dot products. It is the idea of the master's IQN-ILS (master/src/coupling/
//! acceleration) applied inside one Newton solve; written apart because here the
//! vectors are a whole mesh's coordinates and nothing may allocate in a step
//! (tests/no_alloc.rs), where the master's works on a small interface with dense
//! QR and filters.
//!
//! The history is cleared whenever the matrix changes (the map is another one).

/// Depth cap: the normal equations are solved on the stack.
pub const MAX_DEPTH: usize = 8;

/// Columns whose normal-equation pivot falls below this fraction of their squared
/// length are dropped (oldest first): near-dependent increments make γ huge.
const DEPENDENCE: f64 = 1e-10;

pub(crate) struct Anderson {
    depth: usize,
    /// Ring of ΔX and ΔF columns, `len` of them valid, the newest at `head − 1`.
    dx: Vec<Vec<f64>>,
    df: Vec<Vec<f64>>,
    head: usize,
    len: usize,
    /// The last iterate and its increment, once there is one.
    x_last: Vec<f64>,
    f_last: Vec<f64>,
    has_last: bool,
}

impl Anderson {
    pub(crate) fn new(n: usize, depth: usize) -> Anderson {
        let depth = depth.min(MAX_DEPTH);
        Anderson {
            depth,
            dx: vec![vec![0.0; n]; depth],
            df: vec![vec![0.0; n]; depth],
            head: 0,
            len: 0,
            x_last: vec![0.0; if depth > 0 { n } else { 0 }],
            f_last: vec![0.0; if depth > 0 { n } else { 0 }],
            has_last: false,
        }
    }

    /// Forgets the history (a new matrix, or a restart).
    pub(crate) fn clear(&mut self) {
        (self.len, self.head, self.has_last) = (0, 0, false);
    }

    /// Turns the plain increment `f` at iterate `x` into the accelerated step, in place.
    pub(crate) fn accelerate(&mut self, x: &[f64], f: &mut [f64]) {
        if self.depth == 0 {
            return;
        }
        if self.has_last {
            let slot = self.head;
            for i in 0..x.len() {
                self.dx[slot][i] = x[i] - self.x_last[i];
                self.df[slot][i] = f[i] - self.f_last[i];
            }
            self.head = (self.head + 1) % self.depth;
            self.len = (self.len + 1).min(self.depth);
        }
        self.x_last.copy_from_slice(x);
        self.f_last.copy_from_slice(f);
        self.has_last = true;
        let Some((gamma, used)) = self.coefficients(f) else { return };
        for (k, g) in gamma.iter().take(used).enumerate() {
            let c = self.column(k);
            for ((fi, dx), df) in f.iter_mut().zip(&self.dx[c]).zip(&self.df[c]) {
                *fi -= g * (dx + df);
            }
        }
    }

    /// Ring index of the k-th newest column.
    fn column(&self, k: usize) -> usize {
        (self.head + self.depth - 1 - k) % self.depth
    }

    /// γ of the least-squares problem over the newest columns that are independent
    /// enough, by Cholesky of the normal equations; None without any.
    fn coefficients(&mut self, f: &[f64]) -> Option<([f64; MAX_DEPTH], usize)> {
        let mut used = self.len;
        while used > 0 {
            let mut g = [[0.0; MAX_DEPTH]; MAX_DEPTH];
            let mut b = [0.0; MAX_DEPTH];
            for a in 0..used {
                let ca = self.column(a);
                b[a] = dot(&self.df[ca], f);
                for (c, entry) in g[a].iter_mut().enumerate().take(a + 1) {
                    *entry = dot(&self.df[ca], &self.df[self.column(c)]);
                }
            }
            if let Some(gamma) = cholesky_solve(&mut g, &mut b, used) {
                return Some((gamma, used));
            }
            // Drop the oldest column and try again.
            used -= 1;
            self.len = used;
        }
        None
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Solves the m × m normal equations (lower triangle of `g`) in place; None if a pivot
/// is below [`DEPENDENCE`] of its diagonal.
fn cholesky_solve(
    g: &mut [[f64; MAX_DEPTH]; MAX_DEPTH],
    b: &mut [f64; MAX_DEPTH],
    m: usize,
) -> Option<[f64; MAX_DEPTH]> {
    for j in 0..m {
        let diag = g[j][j];
        let d = diag - dot(&g[j][..j], &g[j][..j]);
        // Also refuses a NaN pivot.
        if d.is_nan() || d <= DEPENDENCE * diag {
            return None;
        }
        g[j][j] = d.sqrt();
        for i in j + 1..m {
            g[i][j] = (g[i][j] - dot(&g[i][..j], &g[j][..j])) / g[j][j];
        }
    }
    let mut y = [0.0; MAX_DEPTH];
    for i in 0..m {
        let s = (0..i).fold(b[i], |s, k| s - g[i][k] * y[k]);
        y[i] = s / g[i][i];
    }
    for i in (0..m).rev() {
        let s = (i + 1..m).fold(y[i], |s, k| s - g[k][i] * y[k]);
        y[i] = s / g[i][i];
    }
    Some(y)
}

#[cfg(test)]
mod tests {
    use nalgebra::{Matrix3, Vector3};

    use super::Anderson;

    /// A x = b solved with a wrong matrix A_old: plain x ← x − A_old⁻¹(A x − b)
    /// contracts at the spectral radius of I − A_old⁻¹A (0.6 here); with Anderson
    /// over 3 increments the iteration is GMRES on the 3-dimensional problem, exact
    /// after at most 4 increments.
    fn iterate(depth: usize, iterations: usize) -> f64 {
        let a = Matrix3::new(4.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 2.0);
        let a_old = Matrix3::from_diagonal(&Vector3::new(2.5, 2.0, 1.2));
        let b = Vector3::new(1.0, -2.0, 0.5);
        let exact = a.lu().solve(&b).unwrap();
        let inverse_old = a_old.try_inverse().unwrap();
        let mut anderson = Anderson::new(3, depth);
        let mut x = Vector3::zeros();
        for _ in 0..iterations {
            let mut f: Vec<f64> = (-(inverse_old * (a * x - b))).iter().copied().collect();
            anderson.accelerate(x.as_slice(), &mut f);
            x += Vector3::from_column_slice(&f);
        }
        (x - exact).norm() / exact.norm()
    }

    #[test]
    fn anderson_solves_a_linear_problem_in_dimension_plus_one_increments() {
        let (plain, accelerated) = (iterate(0, 5), iterate(3, 5));
        // Measured: 0.44 plain, 7.6e-17 accelerated.
        assert!(plain > 0.4, "plain iteration after 5: {plain:e}");
        assert!(accelerated < 1e-15, "accelerated after 5: {accelerated:e}");
    }

    #[test]
    fn cleared_history_gives_the_plain_increment() {
        let mut anderson = Anderson::new(2, 2);
        let mut f = vec![1.0, 2.0];
        anderson.accelerate(&[0.0, 0.0], &mut f);
        let mut g = vec![0.5, 0.5];
        anderson.accelerate(&[1.0, 2.0], &mut g);
        assert_ne!(g, vec![0.5, 0.5], "a history changes the step");
        anderson.clear();
        let mut h = vec![0.5, 0.5];
        anderson.accelerate(&[1.0, 2.0], &mut h);
        assert_eq!(h, vec![0.5, 0.5]);
    }
}
