//! Estimated memory and work of the finite-element modal solution of a mesh (checked against
//! the model's `[limits]` before the dense matrices are allocated).

use crate::{Mesh, MeshSpec};
use asefin_core::cost::Cost;

/// Degrees of freedom per grid of the plate model (w, θx, θy).
const DOFS_PER_GRID: f64 = 3.0;

impl MeshSpec {
    /// Number of plate degrees of freedom of the mesh, 3 per grid, (n_c + 1)(n_s + 1) grids
    /// (before the shaft's and the constraints').
    pub fn plate_dof_count(&self) -> f64 {
        DOFS_PER_GRID * (self.chordwise as f64 + 1.0) * (self.spanwise as f64 + 1.0)
    }

    /// Memory and work of assembling and solving the structure for `elastic_modes` modes: the
    /// dense stiffness and mass matrices and one factor (3 n² doubles), a factorization
    /// (n³/3 flop) and a subspace iteration (≈ 40 iterations of 4 n² p flop, p = 2·modes + 8),
    /// or the dense eigensolver (≈ 10 n³ flop) for small meshes.
    ///
    /// ```
    /// let mesh = asefin_modal::MeshSpec { chordwise: 1000, spanwise: 7 };
    /// // 24 024 plate DOFs: the dense K and M alone need about 14 GB.
    /// assert!(mesh.solution_cost(5).bytes > 1.0e10);
    /// ```
    pub fn solution_cost(&self, elastic_modes: usize) -> Cost {
        plate_solution_cost(self.plate_dof_count(), elastic_modes)
    }
}

impl Mesh {
    /// Number of plate degrees of freedom of the mesh, 3 per grid (before the shaft's and the
    /// constraints'): a structured mesh's as [`MeshSpec::plate_dof_count`], a deck's of its own
    /// grids.
    pub fn plate_dof_count(&self) -> f64 {
        DOFS_PER_GRID * self.grid_count() as f64
    }

    /// Memory and work of assembling and solving the structure on this mesh for
    /// `elastic_modes` modes, as [`MeshSpec::solution_cost`] estimates them.
    ///
    /// ```
    /// use asefin_modal::{Mesh, MeshSpec, Planform};
    /// let planform = Planform { root_chord: 0.2, tip_chord: 0.1, span: 0.15, le_sweep: 0.5 };
    /// let spec = MeshSpec { chordwise: 6, spanwise: 7 };
    /// let mesh = Mesh::trapezoid(&planform, spec).unwrap();
    /// assert_eq!(mesh.solution_cost(5), spec.solution_cost(5));
    /// ```
    pub fn solution_cost(&self, elastic_modes: usize) -> Cost {
        plate_solution_cost(self.plate_dof_count(), elastic_modes)
    }
}

/// The cost of [`MeshSpec::solution_cost`] for `plate_dofs` plate degrees of freedom.
fn plate_solution_cost(plate_dofs: f64, elastic_modes: usize) -> Cost {
    let n = plate_dofs + 3.0;
    let p = 2.0 * elastic_modes as f64 + 8.0;
    let solve = if n > 600.0 {
        n * n * n / 3.0 + 40.0 * 4.0 * n * n * p
    } else {
        10.0 * n * n * n
    };
    Cost {
        bytes: 3.0 * n * n * 8.0,
        flops: solve,
    }
}
