//! The sparsity pattern a model declares and the sink its Jacobian blocks go into.
//!
//! The integrator's matrix, for n = n_q + n_c unknowns (Δq, Δλ̂), is
//!
//! ```text
//!     [ w_M M + w_D D + w_K K    w_T C_qᵀ ]
//!     [ w_C C_q                  0        ]
//! ```
//!
//! with block weights chosen by the caller (the Newton iteration uses
//! w_M = 1, w_D = γ', w_K = β', w_C = w_T = 1; see [`crate::AlphaCoefficients`]).
//! The model adds each block entry once through [`Tangent::add`]; the sink scales it
//! and accumulates it into the compressed-column values in place, so assembly
//! allocates nothing. Coordinates and constraints a model writes are local: a
//! composite system shifts them with [`Pattern::with_offset`] / [`Tangent::with_offset`].
//!
//! Finding an entry's slot is a binary search in its column. A model whose assembly
//! adds the same entries in the same order every time (a finite-element mesh) runs
//! it inside [`Tangent::with_sequence`]: the slots are then recorded on the first
//! assembly and read back in order afterwards, each checked against its (row, col),
//! so a changed sequence only costs the searches again, never a wrong entry.

use crate::system::Block;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use std::collections::HashMap;
use std::ops::Range;

/// Builder of the Jacobian sparsity pattern: every (row, column) any block may hold.
#[derive(Clone, Debug)]
pub struct Pattern {
    n_q: usize,
    n_c: usize,
    q_off: usize,
    c_off: usize,
    entries: Vec<(usize, usize)>,
}

impl Pattern {
    /// An empty pattern for a system of `n_q` coordinates and `n_c` constraints.
    pub fn new(n_q: usize, n_c: usize) -> Pattern {
        Pattern { n_q, n_c, q_off: 0, c_off: 0, entries: Vec::new() }
    }

    /// Declares entry (i, j) of the coordinate blocks M, D, K (local indices).
    pub fn qq(&mut self, i: usize, j: usize) {
        let (i, j) = (self.q_off + i, self.q_off + j);
        assert!(
            i < self.n_q && j < self.n_q,
            "pattern entry ({i}, {j}) outside the {} coordinates",
            self.n_q
        );
        self.entries.push((i, j));
    }

    /// Declares entry (k, j) of C_q: constraint k, coordinate j (local indices); its
    /// transpose in the multiplier columns comes with it.
    pub fn cq(&mut self, k: usize, j: usize) {
        let (k, j) = (self.c_off + k, self.q_off + j);
        assert!(
            k < self.n_c && j < self.n_q,
            "constraint entry ({k}, {j}) outside {} x {}",
            self.n_c,
            self.n_q
        );
        self.entries.push((self.n_q + k, j));
        self.entries.push((j, self.n_q + k));
    }

    /// Declares every (i, j) with i in `rows`, j in `cols` (local coordinate
    /// indices): the coupling of an element's degrees of freedom, say.
    pub fn block(&mut self, rows: &[usize], cols: &[usize]) {
        for &j in cols {
            for &i in rows {
                self.qq(i, j);
            }
        }
    }

    /// Declares the dense coordinate sub-block rows × cols.
    pub fn dense_qq(&mut self, rows: Range<usize>, cols: Range<usize>) {
        for j in cols {
            for i in rows.clone() {
                self.qq(i, j);
            }
        }
    }

    /// Declares the dense constraint sub-block constraints × cols.
    pub fn dense_cq(&mut self, constraints: Range<usize>, cols: Range<usize>) {
        for j in cols {
            for k in constraints.clone() {
                self.cq(k, j);
            }
        }
    }

    /// Runs `f` with local indices shifted by `q_off` coordinates and `c_off`
    /// constraints (offsets nest), so a sub-system declares its own block.
    pub fn with_offset<R>(
        &mut self,
        q_off: usize,
        c_off: usize,
        f: impl FnOnce(&mut Pattern) -> R,
    ) -> R {
        let saved = (self.q_off, self.c_off);
        self.q_off += q_off;
        self.c_off += c_off;
        let out = f(self);
        (self.q_off, self.c_off) = saved;
        out
    }

    /// The compressed-column structure, with the whole coordinate diagonal present
    /// (the Newton matrix always has M on it, and the residual scaling reads it).
    fn into_symbolic(mut self) -> SymbolicSparseColMat<usize> {
        let n = self.n_q + self.n_c;
        self.entries.extend((0..self.n_q).map(|i| (i, i)));
        self.entries.sort_unstable_by_key(|&(i, j)| (j, i));
        self.entries.dedup();
        let mut col_ptr = vec![0usize; n + 1];
        for &(_, j) in &self.entries {
            col_ptr[j + 1] += 1;
        }
        for j in 0..n {
            col_ptr[j + 1] += col_ptr[j];
        }
        let row_idx = self.entries.iter().map(|&(i, _)| i).collect();
        SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx)
    }
}

/// Index into the values of entry (row, col) of `symbolic`, if it is in the pattern.
pub(crate) fn slot_in(
    symbolic: SymbolicSparseColMatRef<'_, usize>,
    row: usize,
    col: usize,
) -> Option<usize> {
    let ptr = symbolic.col_ptr();
    let (start, end) = (*ptr.get(col)?, *ptr.get(col + 1)?);
    let rows = &symbolic.row_idx()[start..end];
    rows.binary_search(&row).ok().map(|k| start + k)
}

/// Where a [`Tangent::add`] outside the declared [`Pattern`] went.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PatternMiss {
    /// Block written.
    pub block: Block,
    /// Global row of the matrix.
    pub row: usize,
    /// Global column of the matrix.
    pub col: usize,
}

/// Sink for the Jacobian blocks: a fixed compressed-column pattern and its values.
#[derive(Clone, Debug)]
pub struct Tangent {
    n_q: usize,
    n_c: usize,
    q_off: usize,
    c_off: usize,
    symbolic: SymbolicSparseColMat<usize>,
    values: Vec<f64>,
    /// Weights of M, D, K, C_q (in [`Block::ALL`] order) and of the transpose C_qᵀ.
    weights: [f64; 4],
    weight_t: f64,
    diag_slots: Vec<usize>,
    miss: Option<PatternMiss>,
    /// Recorded sequences by (coordinate offset, key), and the one being written.
    sequences: HashMap<(usize, usize), Sequence>,
    recording: Option<Recording>,
    /// Slots of the dense blocks of [`Tangent::add_weighted_block`] by (coordinate
    /// offset, key).
    block_slots: HashMap<(usize, usize), BlockSlots>,
}

/// The slot of each entry of a square dense block at `index`, column by column
/// ([`NO_SLOT`]: outside the pattern; [`SKIPPED`]: a row or column not written).
#[derive(Clone, Debug, Default)]
struct BlockSlots {
    index: Vec<usize>,
    slots: Vec<u32>,
}

/// Slot of an entry of a skipped row or column in [`BlockSlots`].
const SKIPPED: u32 = u32::MAX - 1;

/// The (row, col, slot) of each entry an assembly added, in order.
#[derive(Clone, Debug, Default)]
struct Sequence {
    entries: Vec<(u32, u32, u32)>,
}

/// Slot marking an entry outside the pattern in a [`Sequence`].
const NO_SLOT: u32 = u32::MAX;

/// A sequence being replayed (and extended or corrected) at `position`.
#[derive(Clone, Debug)]
struct Recording {
    key: (usize, usize),
    sequence: Sequence,
    position: usize,
}

impl Recording {
    /// The slot of the next entry, (row, col): the recorded one if it is the same
    /// entry, else searched and recorded in its place.
    #[inline]
    fn slot(
        &mut self,
        symbolic: SymbolicSparseColMatRef<'_, usize>,
        row: usize,
        col: usize,
    ) -> Option<usize> {
        let at = self.position;
        self.position += 1;
        // Rows, columns and slots fit u32: with_sequence checks the sizes.
        let (r, c) = (row as u32, col as u32);
        if let Some(&(er, ec, slot)) = self.sequence.entries.get(at) {
            if (er, ec) == (r, c) {
                return (slot != NO_SLOT).then_some(slot as usize);
            }
        }
        let slot = slot_in(symbolic, row, col);
        let recorded = (r, c, slot.map_or(NO_SLOT, |s| s as u32));
        match self.sequence.entries.get_mut(at) {
            Some(e) => *e = recorded,
            None => self.sequence.entries.push(recorded),
        }
        slot
    }
}

impl Tangent {
    /// Builds the sink for `pattern` (the integrator calls this once).
    pub fn new(pattern: Pattern) -> Tangent {
        let (n_q, n_c) = (pattern.n_q, pattern.n_c);
        let symbolic = pattern.into_symbolic();
        let nnz = symbolic.row_idx().len();
        let mut t = Tangent {
            n_q,
            n_c,
            q_off: 0,
            c_off: 0,
            symbolic,
            values: vec![0.0; nnz],
            weights: [1.0; 4],
            weight_t: 1.0,
            diag_slots: Vec::with_capacity(n_q),
            miss: None,
            sequences: HashMap::new(),
            block_slots: HashMap::new(),
            recording: None,
        };
        t.diag_slots =
            (0..n_q).map(|i| t.slot(i, i).expect("diagonal is in the pattern")).collect();
        t
    }

    /// Number of coordinates n_q of the whole system.
    pub fn n_q(&self) -> usize {
        self.n_q
    }

    /// Number of constraints n_c of the whole system.
    pub fn n_c(&self) -> usize {
        self.n_c
    }

    /// Adds `value` of `block` at local (i, j), scaled by the block's weight. For
    /// [`Block::Constraint`] `i` is the constraint and `j` the coordinate, and the
    /// transpose is added as well. An entry outside the pattern is recorded and
    /// reported by the integrator as [`crate::Error::PatternMiss`].
    #[inline]
    pub fn add(&mut self, block: Block, i: usize, j: usize, value: f64) {
        let w = self.weights[block as usize];
        if block == Block::Constraint {
            let (row, col) = (self.n_q + self.c_off + i, self.q_off + j);
            self.accumulate(block, row, col, w * value);
            self.accumulate(block, col, row, self.weight_t * value);
        } else {
            self.accumulate(block, self.q_off + i, self.q_off + j, w * value);
        }
    }

    /// Adds the entries `values` of M, D and K (in that order) at local (i, j), each
    /// scaled by its block's weight, with one pattern lookup: the cost of an assembly
    /// is mostly lookups, and a body that writes all three blocks at the same entries
    /// (a finite element's mass, damping and stiffness) needs a third of them.
    #[inline]
    pub fn add_mass_damping_stiffness(&mut self, i: usize, j: usize, values: [f64; 3]) {
        let w = &self.weights;
        let value = w[0] * values[0] + w[1] * values[1] + w[2] * values[2];
        // A miss is reported against the first block that wrote something there.
        let first = || {
            let blocks = [Block::Mass, Block::Damping, Block::Stiffness];
            blocks.into_iter().zip(values).find(|&(_, v)| v != 0.0).map_or(Block::Mass, |b| b.0)
        };
        self.accumulate_with(first, self.q_off + i, self.q_off + j, value);
    }

    /// The weights of M, D and K (and C_q) the entries are scaled by.
    pub fn block_weights(&self) -> [f64; 4] {
        self.weights
    }

    /// Adds `value` at local (i, j) as it is: an entry already weighted by the caller
    /// ([`Tangent::block_weights`]), such as an element's w_D D + w_K K formed before
    /// the scatter. A miss is reported against `block`.
    #[inline]
    pub fn add_weighted(&mut self, block: Block, i: usize, j: usize, value: f64) {
        self.accumulate(block, self.q_off + i, self.q_off + j, value);
    }

    /// Adds a square dense block as it is (weighted, as [`Tangent::add_weighted`]):
    /// entry (a, b) of `values` at local (index\[a\], index\[b\]), where an index of
    /// [`Tangent::SKIP`] drops its row and column. The slots are looked up once per
    /// `key` and index set and kept, so a finite-element scatter costs one indexed add
    /// an entry (an element's 9,216 entries through [`Tangent::add_weighted`] cost a
    /// recorded-sequence check each, 40 % of the ANCF liquid's assembly).
    pub fn add_weighted_block(
        &mut self,
        block: Block,
        key: usize,
        index: &[usize],
        values: faer::MatRef<'_, f64>,
    ) {
        let n = index.len();
        assert!(values.nrows() == n && values.ncols() == n, "dense block of the wrong size");
        if self.values.len() >= SKIPPED as usize {
            // Slots beyond u32: entry by entry.
            for (b, &j) in index.iter().enumerate().filter(|(_, &j)| j != Self::SKIP) {
                for (a, &i) in index.iter().enumerate().filter(|(_, &i)| i != Self::SKIP) {
                    self.add_weighted(block, i, j, values[(a, b)]);
                }
            }
            return;
        }
        let cache_key = (self.q_off, key);
        let cached = self.block_slots.get(&cache_key).is_some_and(|b| b.index == index);
        if !cached {
            let slots = self.block_slots_at(index);
            self.block_slots.insert(cache_key, BlockSlots { index: index.to_vec(), slots });
        }
        let table = &self.block_slots[&cache_key];
        for (b, column_slots) in table.slots.chunks_exact(n.max(1)).enumerate() {
            let column = values.col(b);
            for (a, &slot) in column_slots.iter().enumerate() {
                let v = column[a];
                match slot {
                    SKIPPED => {}
                    NO_SLOT if v != 0.0 => {
                        let (row, col) = (self.q_off + index[a], self.q_off + index[b]);
                        self.miss.get_or_insert(PatternMiss { block, row, col });
                    }
                    NO_SLOT => {}
                    s => self.values[s as usize] += v,
                }
            }
        }
    }

    /// Index a dense block's row or column gets to be left out.
    pub const SKIP: usize = usize::MAX;

    /// The [`BlockSlots::slots`] of a dense block at local `index`.
    fn block_slots_at(&self, index: &[usize]) -> Vec<u32> {
        let mut slots = Vec::with_capacity(index.len() * index.len());
        for &j in index {
            for &i in index {
                let slot = if i == Self::SKIP || j == Self::SKIP {
                    SKIPPED
                } else {
                    let at = self.slot(self.q_off + i, self.q_off + j);
                    // The caller checked that the slots fit below SKIPPED.
                    at.map_or(NO_SLOT, |s| s as u32)
                };
                slots.push(slot);
            }
        }
        slots
    }

    /// Adds a dense element matrix of `block`: `values` column-major,
    /// rows.len() × cols.len(), at local (rows\[a\], cols\[b\]).
    pub fn add_dense(&mut self, block: Block, rows: &[usize], cols: &[usize], values: &[f64]) {
        assert_eq!(values.len(), rows.len() * cols.len(), "element matrix of the wrong size");
        for (col, &j) in values.chunks_exact(rows.len().max(1)).zip(cols) {
            for (&v, &i) in col.iter().zip(rows) {
                self.add(block, i, j, v);
            }
        }
    }

    /// Runs `f` with local indices shifted by `q_off` coordinates and `c_off`
    /// constraints (offsets nest), like [`Pattern::with_offset`].
    pub fn with_offset<R>(
        &mut self,
        q_off: usize,
        c_off: usize,
        f: impl FnOnce(&mut Tangent) -> R,
    ) -> R {
        let saved = (self.q_off, self.c_off);
        self.q_off += q_off;
        self.c_off += c_off;
        let out = f(self);
        (self.q_off, self.c_off) = saved;
        out
    }

    /// Runs `f`, whose additions are recorded under `key` (with the current
    /// coordinate offset) and replayed on the next call with the same key; see the
    /// module documentation. Nested calls record into the outermost sequence.
    pub fn with_sequence<R>(&mut self, key: usize, f: impl FnOnce(&mut Tangent) -> R) -> R {
        let fits = [self.n_q + self.n_c, self.values.len()].iter().all(|&n| n < NO_SLOT as usize);
        if self.recording.is_some() || !fits {
            return f(self);
        }
        let key = (self.q_off, key);
        let sequence = self.sequences.remove(&key).unwrap_or_default();
        self.recording = Some(Recording { key, sequence, position: 0 });
        let out = f(self);
        if let Some(mut r) = self.recording.take() {
            r.sequence.entries.truncate(r.position);
            self.sequences.insert(r.key, r.sequence);
        }
        out
    }

    #[inline]
    fn accumulate(&mut self, block: Block, row: usize, col: usize, value: f64) {
        self.accumulate_with(|| block, row, col, value);
    }

    /// [`Tangent::accumulate`], the block of a miss computed only on a miss.
    #[inline]
    fn accumulate_with(
        &mut self,
        block: impl FnOnce() -> Block,
        row: usize,
        col: usize,
        value: f64,
    ) {
        let slot = match &mut self.recording {
            Some(r) => r.slot(self.symbolic.as_ref(), row, col),
            None if value == 0.0 => return,
            None => slot_in(self.symbolic.as_ref(), row, col),
        };
        match slot {
            Some(s) => self.values[s] += value,
            None if value == 0.0 => {}
            None => {
                self.miss.get_or_insert_with(|| PatternMiss { block: block(), row, col });
            }
        }
    }

    /// Index into the values of global entry (row, col), if it is in the pattern.
    fn slot(&self, row: usize, col: usize) -> Option<usize> {
        slot_in(self.symbolic.as_ref(), row, col)
    }

    /// Zeroes the values and sets the block weights (M, D, K, C_q) and that of C_qᵀ.
    pub(crate) fn reset(&mut self, weights: [f64; 4], weight_t: f64) {
        self.values.fill(0.0);
        self.weights = weights;
        self.weight_t = weight_t;
        self.miss = None;
        (self.q_off, self.c_off) = (0, 0);
    }

    /// The first entry written outside the pattern since the last reset.
    pub(crate) fn miss(&self) -> Option<PatternMiss> {
        self.miss
    }

    pub(crate) fn symbolic(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.symbolic.as_ref()
    }

    pub(crate) fn matrix(&self) -> SparseColMatRef<'_, usize, f64> {
        SparseColMatRef::new(self.symbolic.as_ref(), &self.values)
    }

    /// Value of global entry (row, col) (zero outside the pattern).
    pub(crate) fn get(&self, row: usize, col: usize) -> f64 {
        self.slot(row, col).map_or(0.0, |s| self.values[s])
    }

    /// Diagonal of the coordinate block into `out` (n_q).
    pub(crate) fn diagonal(&self, out: &mut [f64]) {
        for (o, &s) in out.iter_mut().zip(&self.diag_slots) {
            *o = self.values[s];
        }
    }

    /// Global entries (row, value) of column `col`, in row order.
    pub(crate) fn column(&self, col: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let ptr = self.symbolic.col_ptr();
        let range = ptr[col]..ptr[col + 1];
        self.symbolic.row_idx()[range.clone()]
            .iter()
            .copied()
            .zip(self.values[range].iter().copied())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3-coordinate pattern: the diagonal and (0, 2), (2, 0).
    fn tangent() -> Tangent {
        let mut p = Pattern::new(3, 0);
        p.qq(0, 2);
        p.qq(2, 0);
        Tangent::new(p)
    }

    fn entries(t: &Tangent) -> Vec<f64> {
        (0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| t.get(i, j)).collect()
    }

    fn assemble(t: &mut Tangent, order: &[(usize, usize, f64)]) {
        t.reset([1.0, 2.0, 3.0, 1.0], 1.0);
        for &(i, j, v) in order {
            t.add(Block::Stiffness, i, j, v);
            t.add(Block::Damping, i, j, v);
        }
    }

    /// Replayed, reordered or shortened, a sequence adds what the searches add.
    #[test]
    fn a_recorded_sequence_adds_what_searching_adds() {
        let order = [(0, 0, 1.0), (0, 2, 2.0), (2, 0, 0.0), (1, 1, 3.0), (2, 2, 4.0)];
        let mut plain = tangent();
        assemble(&mut plain, &order);
        let expected = entries(&plain);
        assert_eq!(expected, [5.0, 0.0, 10.0, 0.0, 15.0, 0.0, 0.0, 0.0, 20.0]);
        let mut recorded = tangent();
        for _ in 0..3 {
            recorded.with_sequence(7, |t| assemble(t, &order));
            assert_eq!(entries(&recorded), expected);
        }
        let reversed: Vec<_> = order.iter().rev().copied().collect();
        recorded.with_sequence(7, |t| assemble(t, &reversed));
        assert_eq!(entries(&recorded), expected);
        recorded.with_sequence(7, |t| assemble(t, &order[..2]));
        assert_eq!(entries(&recorded), [5.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        recorded.with_sequence(7, |t| assemble(t, &order));
        assert_eq!(entries(&recorded), expected);
    }

    /// An entry outside the pattern is a miss on every replay, unless it is zero.
    #[test]
    fn a_recorded_sequence_reports_entries_outside_the_pattern() {
        let mut t = tangent();
        for _ in 0..2 {
            t.with_sequence(0, |t| assemble(t, &[(1, 2, 0.0)]));
            assert_eq!(t.miss(), None);
            t.with_sequence(0, |t| assemble(t, &[(1, 2, 1.0)]));
            assert_eq!(t.miss(), Some(PatternMiss { block: Block::Stiffness, row: 1, col: 2 }));
        }
    }

    /// A dense block adds what its entries add one by one, skipped rows and columns
    /// left out, on the first call, on a replay, and after its index set changed.
    #[test]
    fn a_dense_block_adds_what_its_entries_add() {
        let values = faer::Mat::from_fn(3, 3, |i, j| (1 + 3 * j + i) as f64);
        let plain_add = |index: [usize; 3]| {
            let mut t = tangent();
            t.reset([1.0; 4], 1.0);
            for (b, &j) in index.iter().enumerate().filter(|(_, &j)| j != Tangent::SKIP) {
                for (a, &i) in index.iter().enumerate().filter(|(_, &i)| i != Tangent::SKIP) {
                    t.add_weighted(Block::Stiffness, i, j, values[(a, b)]);
                }
            }
            entries(&t)
        };
        let mut t = tangent();
        // The pattern holds (0, 2) and (2, 0): index [2, SKIP, 0] writes only those
        // and the diagonal.
        for index in [[2, Tangent::SKIP, 0], [2, Tangent::SKIP, 0], [0, Tangent::SKIP, 2]] {
            t.reset([1.0; 4], 1.0);
            t.add_weighted_block(Block::Stiffness, 5, &index, values.as_ref());
            assert_eq!(entries(&t), plain_add(index), "{index:?}");
            assert_eq!(t.miss(), None);
        }
        assert_eq!(entries(&t), [1.0, 0.0, 7.0, 0.0, 0.0, 0.0, 3.0, 0.0, 9.0]);
    }

    /// A nonzero entry of a dense block outside the pattern is a miss; a zero is not.
    #[test]
    fn a_dense_block_reports_entries_outside_the_pattern() {
        let mut t = tangent();
        let mut values = faer::Mat::<f64>::zeros(2, 2);
        t.add_weighted_block(Block::Stiffness, 0, &[0, 1], values.as_ref());
        assert_eq!(t.miss(), None);
        values[(1, 0)] = 1.0;
        t.add_weighted_block(Block::Stiffness, 0, &[0, 1], values.as_ref());
        assert_eq!(t.miss(), Some(PatternMiss { block: Block::Stiffness, row: 1, col: 0 }));
    }
}
