//! Where the Jacobian blocks of the liquid go: the integrator's [`dynamics::Tangent`]
//! or plain triplets (static solves, eigen-analyses, tests).

use super::walls::FIXED;
use dynamics::{Block, Tangent};
use nalgebra::DMatrix;

/// A sink of Jacobian block entries at free indices (duplicates add up).
pub trait BlockSink {
    /// Adds `value` to entry (i, j) of `block`.
    fn add(&mut self, block: Block, i: usize, j: usize, value: f64);

    /// The weights (M, D, K) the sink scales its blocks by, if it sums them into one
    /// matrix: then an element may add its w_D D + w_K K at once
    /// ([`BlockSink::add_weighted`]). None (the default): the blocks are kept apart.
    fn weights(&self) -> Option<[f64; 3]> {
        None
    }

    /// Adds `value`, already weighted by [`BlockSink::weights`], to entry (i, j). Only
    /// a sink with weights receives it; one without takes it as stiffness.
    fn add_weighted(&mut self, i: usize, j: usize, value: f64) {
        debug_assert!(self.weights().is_some(), "add_weighted on a sink without weights");
        self.add(Block::Stiffness, i, j, value);
    }

    /// Adds the square block `values`, weighted as for [`BlockSink::add_weighted`], at
    /// the indices `index` ([`FIXED`] ones left out); `key` names the block (an
    /// element) for a sink that keeps its slots.
    fn add_weighted_block(&mut self, _key: usize, index: &[usize], values: faer::MatRef<'_, f64>) {
        for (b, &j) in index.iter().enumerate().filter(|(_, &j)| j != FIXED) {
            for (a, &i) in index.iter().enumerate().filter(|(_, &i)| i != FIXED) {
                self.add_weighted(i, j, values[(a, b)]);
            }
        }
    }

    /// Adds `values` of M, D and K (in that order) to entry (i, j).
    #[inline]
    fn add_mass_damping_stiffness(&mut self, i: usize, j: usize, values: [f64; 3]) {
        let blocks = [Block::Mass, Block::Damping, Block::Stiffness];
        for (block, value) in blocks.into_iter().zip(values) {
            self.add(block, i, j, value);
        }
    }
}

impl BlockSink for Tangent {
    #[inline]
    fn add(&mut self, block: Block, i: usize, j: usize, value: f64) {
        Tangent::add(self, block, i, j, value);
    }

    #[inline]
    fn add_mass_damping_stiffness(&mut self, i: usize, j: usize, values: [f64; 3]) {
        Tangent::add_mass_damping_stiffness(self, i, j, values);
    }

    fn weights(&self) -> Option<[f64; 3]> {
        let [m, d, k, _] = self.block_weights();
        Some([m, d, k])
    }

    #[inline]
    fn add_weighted(&mut self, i: usize, j: usize, value: f64) {
        Tangent::add_weighted(self, Block::Stiffness, i, j, value);
    }

    fn add_weighted_block(&mut self, key: usize, index: &[usize], values: faer::MatRef<'_, f64>) {
        // The liquid's FIXED is the sink's SKIP.
        const _: () = assert!(FIXED == Tangent::SKIP);
        Tangent::add_weighted_block(self, Block::Stiffness, key, index, values);
    }
}

/// The mass, damping and stiffness blocks as (row, col, value) triplets over the free
/// coordinates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Triplets {
    /// n_q.
    pub n: usize,
    /// M = ∂r/∂v̇.
    pub mass: Vec<(usize, usize, f64)>,
    /// D = ∂r/∂v.
    pub damping: Vec<(usize, usize, f64)>,
    /// K = ∂r/∂q.
    pub stiffness: Vec<(usize, usize, f64)>,
}

impl Triplets {
    /// Empty blocks of dimension `n`.
    pub fn new(n: usize) -> Triplets {
        Triplets { n, ..Default::default() }
    }

    /// The entries of `block`.
    pub fn block(&self, block: Block) -> &[(usize, usize, f64)] {
        match block {
            Block::Mass => &self.mass,
            Block::Damping => &self.damping,
            Block::Stiffness => &self.stiffness,
            Block::Constraint => &[],
        }
    }

    /// A block as a dense matrix (small meshes: eigen-analyses, tests).
    pub fn dense(&self, block: Block) -> DMatrix<f64> {
        let mut m = DMatrix::zeros(self.n, self.n);
        for &(i, j, v) in self.block(block) {
            m[(i, j)] += v;
        }
        m
    }
}

impl BlockSink for Triplets {
    fn add(&mut self, block: Block, i: usize, j: usize, value: f64) {
        if value == 0.0 {
            return;
        }
        match block {
            Block::Mass => self.mass.push((i, j, value)),
            Block::Damping => self.damping.push((i, j, value)),
            Block::Stiffness => self.stiffness.push((i, j, value)),
            Block::Constraint => {}
        }
    }
}
