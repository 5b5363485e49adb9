//! ANCF/FFR coordinates (thesis Sec. 4.2.2, Eq. 4.2–4.3): six a node, the
//! displacement u of its position and an infinitesimal rotation θ of its gradients,
//! in the tank frame (the floating frame of reference, whose motion the inputs give).
//!
//! With A = I + θ̃ the node's gradients are J = (I + θ̃) J_o, so its 12 ANCF
//! coordinates are e_k = e_o,k + B_k q_k with the constant
//!
//! ```text
//!   B_k = [ I    0      ]      q_k = (u, θ),  −J̃_oi θ = θ × J_oi
//!         [ 0   −J̃_o1  ]
//!         [ 0   −J̃_o2  ]
//!         [ 0   −J̃_o3  ]
//! ```
//!
//! The element's position field is then r = S (e_o + B q): the displacement shape
//! functions S_d = S B (Eq. 4.3), with the reference geometry (curved or not) in B.
//! Since B is constant the liquid body keeps its ANCF residual and tangent and sees
//! them through B: r_q = Bᵀ r_e, M_q = Bᵀ M B, K_q = Bᵀ K B, D_q = Bᵀ D B. The FFR
//! inertia of Eq. 4.5–4.6 with the reference frame moving as the tank is exactly
//! Bᵀ of the ANCF frame loads (m_Rf, m_θf against the tank's a, α; the elastic
//! Coriolis and centrifugal terms), so nothing else changes. B has the rigid-body
//! modes at the velocity level: u = δ + θ × r_o with one θ at every node is the
//! rigid motion of the reference configuration.
//!
//! Flat walls (the box, thesis Table 4.2) are reference conditions on these
//! coordinates ([`WallConditions`]): a node on a wall normal to axis a loses u_a, so a
//! face node keeps two translations, an edge node the one along its edge and a corner
//! node none (Table 4.2). [`WallConditions::Exact`] also holds the two rotations that
//! would tilt its in-plane gradients off the wall, keeping the rotation about a: the
//! field on a wall face depends only on its nodes' positions and in-plane gradients,
//! so the face then stays on the wall between the nodes too. The wall's force on the
//! liquid is the reaction of the held coordinates, (Bᵀ r_e) on them: a force at the
//! node for a held u, a couple for a held θ.
//!
//! Measured (`liquid_sloshing_frequency`, docs/validation.md): with either condition
//! and the pointwise penalty the box's first sloshing mode does not converge to
//! ω² = g k tanh(k h); the element's gradients cannot stretch, so the isochoric
//! sloshing shape is out of reach of its coordinates. With one pressure an element and
//! the penalties of [`super::stabilization`] (fluid.fmu's ancf-ffr) it does, walls
//! held exactly.

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};

use super::error::LiquidError;
use super::mass::ScalarSparse;
use super::mesh::{Mesh, NODE_DOFS};
use super::walls::{Wall, FIXED};
use super::wrench::Wrench;

/// ANCF/FFR coordinates per node: u and θ.
pub const FFR_NODE_DOFS: usize = 6;

/// Entries one column of B_k can have: 1 for a translation, 2 per gradient for a
/// rotation (component b of e_b × J is zero).
const MAX_ENTRIES: usize = 6;

/// One coordinate of a node: its column of B_k over the node's 12 ANCF coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Column {
    entries: [(usize, f64); MAX_ENTRIES],
    len: usize,
    /// Index among the free FFR coordinates, or [`FIXED`] when a wall holds it.
    index: usize,
}

impl Column {
    fn entries(&self) -> &[(usize, f64)] {
        &self.entries[..self.len]
    }

    /// Column·x over the node's 12 values `x`.
    fn dot(&self, x: &[f64]) -> f64 {
        self.entries().iter().map(|&(p, v)| v * x[p]).sum()
    }
}

/// The six columns of B_k for a node with reference gradients `j_o` (u_x, u_y, u_z,
/// θ_x, θ_y, θ_z), all free.
fn node_columns(j_o: [Vector3<f64>; 3]) -> [Column; FFR_NODE_DOFS] {
    let empty = Column { entries: [(0, 0.0); MAX_ENTRIES], len: 0, index: 0 };
    std::array::from_fn(|c| {
        let mut col = empty;
        let mut push = |p: usize, v: f64| {
            if v != 0.0 {
                col.entries[col.len] = (p, v);
                col.len += 1;
            }
        };
        if c < 3 {
            push(c, 1.0);
        } else {
            let axis = Vector3::ith(c - 3, 1.0);
            for (i, j) in j_o.iter().enumerate() {
                let v = axis.cross(j);
                for k in (0..3).filter(|&k| k != c - 3) {
                    push(3 * (i + 1) + k, v[k]);
                }
            }
        }
        col
    })
}

/// Which coordinates a wall holds at its nodes (module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallConditions {
    /// The normal translation and the two tilting rotations: faces stay on the wall.
    Exact,
    /// The normal translation only (thesis Table 4.2): faces meet the wall at nodes.
    Translations,
}

/// The FFR map e = e_o + B q of a mesh, with the walls' reference conditions.
#[derive(Clone, Debug, PartialEq)]
pub struct FfrBasis {
    reference: Vec<f64>,
    nodes: Vec<[Column; FFR_NODE_DOFS]>,
    count: usize,
    /// Node pairs (i, j) coupled by the mass, with their 4 × 4 block of M_s.
    mass_pairs: Vec<(usize, usize, [[f64; 4]; 4])>,
}

impl FfrBasis {
    /// The basis of `mesh` (reference gradients from its e_o) with every node free but
    /// for the coordinates `walls` hold (by `conditions`) at nodes within `tolerance`
    /// \[m\] of them.
    pub fn new(
        mesh: &Mesh,
        walls: &[Wall],
        conditions: WallConditions,
        tolerance: f64,
    ) -> Result<FfrBasis, LiquidError> {
        let e_o = mesh.reference();
        let mut nodes: Vec<[Column; FFR_NODE_DOFS]> = (0..mesh.node_count())
            .map(|n| {
                let at =
                    |slot: usize| Vector3::from_column_slice(&e_o[NODE_DOFS * n + 3 * slot..][..3]);
                node_columns([at(1), at(2), at(3)])
            })
            .collect();
        for w in walls {
            for n in w.nodes(mesh, tolerance)? {
                let cols = &mut nodes[n];
                cols[w.axis].index = FIXED;
                if conditions == WallConditions::Exact {
                    for b in (0..3).filter(|&b| b != w.axis) {
                        cols[3 + b].index = FIXED;
                    }
                }
            }
        }
        let mut count = 0;
        for col in nodes.iter_mut().flatten().filter(|c| c.index != FIXED) {
            col.index = count;
            count += 1;
        }
        let reference = e_o.to_vec();
        Ok(FfrBasis { reference, nodes, count, mass_pairs: Vec::new() })
    }

    /// Records the node blocks of the scalar mass M_s (called once by the body).
    pub(super) fn set_mass(&mut self, scalar: &ScalarSparse) {
        let mut pairs: BTreeMap<(usize, usize), [[f64; 4]; 4]> = BTreeMap::new();
        for i in 0..scalar.dim() {
            for (j, m) in scalar.row(i) {
                pairs.entry((i / 4, j / 4)).or_default()[i % 4][j % 4] += m;
            }
        }
        self.mass_pairs = pairs.into_iter().map(|((i, j), b)| (i, j, b)).collect();
    }

    /// Number of free FFR coordinates n_q.
    pub fn count(&self) -> usize {
        self.count
    }

    /// Number of ANCF coordinates (12 a node).
    pub fn global_count(&self) -> usize {
        self.reference.len()
    }

    fn free_columns(&self, node: usize) -> impl Iterator<Item = &Column> {
        self.nodes[node].iter().filter(|c| c.index != FIXED)
    }

    /// e = e_o + B q into `e` (12 a node).
    pub fn expand(&self, q: &[f64], e: &mut [f64]) {
        e.copy_from_slice(&self.reference);
        self.add_image(q, e);
    }

    /// ė = B v into `e_dot` (the same for accelerations).
    pub fn expand_rate(&self, v: &[f64], e_dot: &mut [f64]) {
        e_dot.fill(0.0);
        self.add_image(v, e_dot);
    }

    fn add_image(&self, q: &[f64], e: &mut [f64]) {
        for n in 0..self.nodes.len() {
            let node = &mut e[NODE_DOFS * n..NODE_DOFS * (n + 1)];
            for col in self.free_columns(n) {
                for &(p, v) in col.entries() {
                    node[p] += v * q[col.index];
                }
            }
        }
    }

    /// r_q = Bᵀ r_e into `r_q`.
    pub fn restrict(&self, r_e: &[f64], r_q: &mut [f64]) {
        for n in 0..self.nodes.len() {
            let node = &r_e[NODE_DOFS * n..NODE_DOFS * (n + 1)];
            for col in self.free_columns(n) {
                r_q[col.index] = col.dot(node);
            }
        }
    }

    /// The walls' force and moment about the origin on the liquid from the residual
    /// `r_e` at coordinates `e`: each held coordinate's reaction (Bᵀ r_e on it), a
    /// force at the node's current position for a held u, a couple for a held θ.
    pub fn wall_wrench(&self, e: &[f64], r_e: &[f64]) -> Wrench {
        let mut w = Wrench::default();
        for (n, cols) in self.nodes.iter().enumerate() {
            let node = &r_e[NODE_DOFS * n..NODE_DOFS * (n + 1)];
            let position = Vector3::from_column_slice(&e[NODE_DOFS * n..NODE_DOFS * n + 3]);
            for (c, col) in cols.iter().enumerate().filter(|(_, c)| c.index == FIXED) {
                let value = Vector3::ith(c % 3, col.dot(node));
                if c < 3 {
                    w.force += value;
                    w.torque += position.cross(&value);
                } else {
                    w.torque += value;
                }
            }
        }
        w
    }

    /// Bᵢᵀ X Bⱼ of the 12 × 12 block `block(p, s)` between nodes `i` and `j`: each
    /// entry to `emit(free row, free column, value)`.
    pub fn project_pair(
        &self,
        i: usize,
        j: usize,
        block: impl Fn(usize, usize) -> f64,
        mut emit: impl FnMut(usize, usize, f64),
    ) {
        for ci in self.free_columns(i) {
            for cj in self.free_columns(j) {
                let mut v = 0.0;
                for &(p, a) in ci.entries() {
                    for &(s, b) in cj.entries() {
                        v += a * block(p, s) * b;
                    }
                }
                emit(ci.index, cj.index, v);
            }
        }
    }

    /// The free index pairs a node pair couples, for the sparsity pattern.
    pub fn pair_indices(&self, i: usize, j: usize, mut emit: impl FnMut(usize, usize)) {
        for ci in self.free_columns(i) {
            for cj in self.free_columns(j) {
                emit(ci.index, cj.index);
            }
        }
    }

    /// Bᵀ (M_s ⊗ X) B for the three 3 × 3 matrices `xs`, each entry to
    /// `emit(which, row, column, value)`.
    pub fn project_mass(
        &self,
        xs: &[Matrix3<f64>; 3],
        mut emit: impl FnMut(usize, usize, usize, f64),
    ) {
        for (i, j, m) in &self.mass_pairs {
            for (which, x) in xs.iter().enumerate() {
                let block = |p: usize, s: usize| m[p / 3][s / 3] * x[(p % 3, s % 3)];
                self.project_pair(*i, *j, block, |a, b, v| emit(which, a, b, v));
            }
        }
    }
}
