//! The global constant mass matrix M = M_s ⊗ I3 and the mass vector m̂, assembled from
//! the elements' M̄ and m̂ over the scalar indices I = 4n + slot (see [`super::mesh`]).

use nalgebra::Vector3;

use super::mesh::Mesh;
use crate::ancf::{ElementQuadrature, ScalarMassMatrix, ShapeValues, NODE_COUNT, SHAPE_COUNT};

/// Global scalar index of element scalar index `i` (0..32) of `nodes`.
fn scalar_index(nodes: &[usize; NODE_COUNT], i: usize) -> usize {
    4 * nodes[i / 4] + i % 4
}

/// A symmetric sparse matrix over the scalar indices, in compressed rows.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarSparse {
    n: usize,
    row_ptr: Vec<usize>,
    cols: Vec<usize>,
    values: Vec<f64>,
}

impl ScalarSparse {
    /// From (row, col, value) triplets, duplicates summed.
    fn from_triplets(n: usize, mut t: Vec<(usize, usize, f64)>) -> ScalarSparse {
        t.sort_unstable_by_key(|&(i, j, _)| (i, j));
        let mut row_ptr = vec![0; n + 1];
        let (mut cols, mut values) = (Vec::new(), Vec::<f64>::new());
        let mut last = None;
        for (i, j, v) in t {
            if last == Some((i, j)) {
                *values.last_mut().expect("a previous entry") += v;
            } else {
                cols.push(j);
                values.push(v);
                row_ptr[i + 1] += 1;
                last = Some((i, j));
            }
        }
        for i in 0..n {
            row_ptr[i + 1] += row_ptr[i];
        }
        ScalarSparse { n, row_ptr, cols, values }
    }

    /// Dimension (scalar indices).
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Stored entries.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    /// (col, value) of row `i`.
    pub fn row(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let r = self.row_ptr[i]..self.row_ptr[i + 1];
        self.cols[r.clone()].iter().copied().zip(self.values[r].iter().copied())
    }

    /// out_I = Σ_J M_s\[I, J\] x_J for 3-vectors x_J = x\[3J..3J+3\]: (M_s ⊗ I3) x.
    /// `out` is overwritten.
    pub fn apply_kron_identity(&self, x: &[f64], out: &mut [f64]) {
        for i in 0..self.n {
            let mut acc = Vector3::zeros();
            for (j, m) in self.row(i) {
                acc += Vector3::from_column_slice(&x[3 * j..3 * j + 3]) * m;
            }
            out[3 * i..3 * i + 3].copy_from_slice(acc.as_slice());
        }
    }
}

/// M_s and m̂ of a mesh for density ρ.
#[derive(Clone, Debug, PartialEq)]
pub struct GlobalMass {
    scalar: ScalarSparse,
    vector: Vec<f64>,
    total: f64,
    /// M̄ of each element class.
    elements: Vec<ScalarMassMatrix>,
}

impl GlobalMass {
    /// Assembles from one mass quadrature per element class (`quadratures[class]`).
    pub fn assemble(mesh: &Mesh, quadratures: &[ElementQuadrature], density: f64) -> GlobalMass {
        let bars: Vec<(ScalarMassMatrix, ShapeValues)> =
            quadratures.iter().map(|q| (q.mass_matrix(density), q.mass_vector(density))).collect();
        let n = 4 * mesh.node_count();
        let mut triplets = Vec::with_capacity(mesh.element_count() * SHAPE_COUNT * SHAPE_COUNT);
        let mut vector = vec![0.0; n];
        for el in 0..mesh.element_count() {
            let nodes = mesh.element_nodes(el);
            let (m_bar, m_hat) = &bars[mesh.class_of(el)];
            for i in 0..SHAPE_COUNT {
                let gi = scalar_index(nodes, i);
                vector[gi] += m_hat[i];
                for j in 0..SHAPE_COUNT {
                    triplets.push((gi, scalar_index(nodes, j), m_bar[(i, j)]));
                }
            }
        }
        // Position slots of m̂ sum to the element masses (Σ_k s_k1 = 1).
        let total = vector.iter().step_by(4).sum();
        let elements = bars.into_iter().map(|(m_bar, _)| m_bar).collect();
        GlobalMass { scalar: ScalarSparse::from_triplets(n, triplets), vector, total, elements }
    }

    /// M̄ of element class `class` (its share of M_s, [`Mesh::class_of`]).
    pub fn element(&self, class: usize) -> &ScalarMassMatrix {
        &self.elements[class]
    }

    /// The scalar mass matrix M_s \[kg, kg·m, kg·m²\]; M = M_s ⊗ I3.
    pub fn scalar(&self) -> &ScalarSparse {
        &self.scalar
    }

    /// m̂ over the scalar indices \[kg, kg·m\]; the load of a uniform specific force b
    /// \[m/s²\] is m̂ ⊗ b.
    pub fn vector(&self) -> &[f64] {
        &self.vector
    }

    /// The liquid mass m = Σ over position slots of m̂ \[kg\].
    pub fn total(&self) -> f64 {
        self.total
    }
}
