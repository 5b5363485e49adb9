//! Frictionless flat walls imposed exactly, as fixed coordinates eliminated from the
//! system the integrator sees.
//!
//! A node on the wall X_a = w (a = 0, 1, 2 for x, y, z) keeps component a of its
//! position at w and component a of its two tangential slopes (slots 1 + b, b ≠ a) at
//! zero. Those are all the coordinates the field on an element face X_a = w depends on
//! in direction a (the normal slope's shape function vanishes on the face, thesis
//! Appendix C), so the face stays exactly on the wall and slides freely along it. The
//! normal stretch (slot 1 + a, component a) stays free: the liquid may compress
//! against the wall.
//!
//! Curved tanks will use penalty contact at boundary points instead (thesis Sec. 2.5,
//! 3.3): a generalized force Q_c = Σ_p S_pᵀ F_p added to Q with nothing fixed, whose
//! reaction −Σ F_p, −Σ r_p × F_p on the tank gives the wrench through the same
//! [`super::wrench::generalized_wrench`].

use super::error::LiquidError;
use super::mesh::{BoxMesh, Mesh, NODE_DOFS};

/// Reference positions within this of a box's wall plane are on the wall \[m\].
pub const WALL_TOLERANCE: f64 = 1e-9;

/// A flat wall normal to axis `axis` (0 x, 1 y, 2 z) at `position` \[m\], tank frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wall {
    pub axis: usize,
    pub position: f64,
}

impl BoxMesh {
    /// The five walls of a box tank holding this block: both ends in x and y and the
    /// floor (the top is the free surface).
    pub fn walls(&self) -> [Wall; 5] {
        let (c, s) = (self.corner, self.size);
        [
            Wall { axis: 0, position: c[0] },
            Wall { axis: 0, position: c[0] + s[0] },
            Wall { axis: 1, position: c[1] },
            Wall { axis: 1, position: c[1] + s[1] },
            Wall { axis: 2, position: c[2] },
        ]
    }
}

impl Wall {
    /// The nodes of `mesh` whose reference position lies on the wall (within
    /// `tolerance` \[m\]).
    pub fn nodes(&self, mesh: &Mesh, tolerance: f64) -> Result<Vec<usize>, LiquidError> {
        if self.axis > 2 {
            return Err(LiquidError::InvalidMesh(format!(
                "wall axis {} is not 0, 1 or 2",
                self.axis
            )));
        }
        let on = |n: &usize| (mesh.node_position(*n)[self.axis] - self.position).abs() <= tolerance;
        Ok((0..mesh.node_count()).filter(on).collect())
    }
}

/// Which global coordinates are free, and the map between global and free indices.
#[derive(Clone, Debug, PartialEq)]
pub struct Dofs {
    free: Vec<usize>,
    free_of: Vec<usize>,
}

/// Marks a fixed coordinate in [`Dofs::free_index`] maps.
pub const FIXED: usize = usize::MAX;

impl Dofs {
    /// From a mask over the global coordinates (true = fixed).
    pub fn from_mask(fixed: &[bool]) -> Dofs {
        let free: Vec<usize> = (0..fixed.len()).filter(|&g| !fixed[g]).collect();
        let mut free_of = vec![FIXED; fixed.len()];
        for (f, &g) in free.iter().enumerate() {
            free_of[g] = f;
        }
        Dofs { free, free_of }
    }

    /// The wall mask of `walls` on `mesh`: nodes whose reference position lies on a
    /// wall (within `tolerance` \[m\]) get the coordinates of the module doc fixed.
    pub fn walls(mesh: &Mesh, walls: &[Wall], tolerance: f64) -> Result<Dofs, LiquidError> {
        let mut fixed = vec![false; mesh.coordinate_count()];
        for w in walls {
            for n in w.nodes(mesh, tolerance)? {
                let base = NODE_DOFS * n + w.axis;
                fixed[base] = true;
                for slot in (1..4).filter(|&s| s != 1 + w.axis) {
                    fixed[base + 3 * slot] = true;
                }
            }
        }
        Ok(Dofs::from_mask(&fixed))
    }

    /// Number of free coordinates n_q.
    pub fn free_count(&self) -> usize {
        self.free.len()
    }

    /// Number of global coordinates.
    pub fn global_count(&self) -> usize {
        self.free_of.len()
    }

    /// Global index of each free coordinate.
    pub fn free(&self) -> &[usize] {
        &self.free
    }

    /// Free index of global coordinate `g`, or [`FIXED`].
    pub fn free_index(&self, g: usize) -> usize {
        self.free_of[g]
    }

    /// Whether global coordinate `g` is fixed.
    pub fn is_fixed(&self, g: usize) -> bool {
        self.free_of[g] == FIXED
    }

    /// Writes the free values `q` into the global vector `global` (fixed entries kept).
    pub fn expand(&self, q: &[f64], global: &mut [f64]) {
        for (&g, &x) in self.free.iter().zip(q) {
            global[g] = x;
        }
    }

    /// The free entries of `global` into `q`.
    pub fn restrict(&self, global: &[f64], q: &mut [f64]) {
        for (x, &g) in q.iter_mut().zip(&self.free) {
            *x = global[g];
        }
    }
}
