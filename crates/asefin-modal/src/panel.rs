//! Panels: a flat rectangular plate mesh whose four edges are each free, simply supported or
//! clamped, and its lowest natural modes. This is the structure of panel flutter (a skin panel
//! with supersonic flow on one side), and of the published piston-theory panel results that
//! asefin's plate elements and piston theory are checked against (docs/validation/10-supersonic.md §10).
//!
//! The plate is assembled with no constraint ([`crate::assemble_unconstrained`], the MITC4
//! elements of [`crate::plate`]), and the supports then remove degrees of freedom. On the
//! Reissner–Mindlin grid DOFs (w, θx = ∂w/∂y, θy = −∂w/∂x):
//!
//! - **simply supported** (the "hard" support, which converges to Kirchhoff's simple support
//!   for thin plates): w = 0 and the rotation that tilts the edge line is zero (θx = 0 on the
//!   leading and trailing edges x = const, θy = 0 on the root and tip edges y = const); the
//!   rotation about the edge stays free;
//! - **clamped**: w = θx = θy = 0;
//! - **free**: nothing removed.
//!
//! A grid on two edges takes both edges' constraints. The modes solve K φ = ω² M φ on the
//! remaining DOFs (dense, or subspace iteration for large meshes, as the fin's elastic modes),
//! mass-normalized (φᵀ M φ = 1) and signed so that the largest |w| at a grid is positive.
//! Between the grids the shapes are evaluated by the elements' own bilinear interpolation, the
//! same implementation as [`crate::ModalModel::shapes_at`] ([`crate::interpolate`]).

use crate::error::{ModalError, Result};
use crate::interpolate::{PointShapes, interpolate_shapes};
use crate::laminate::PlateLaw;
use crate::material::Thickness;
use crate::mesh::Mesh;
use crate::structure::{EigenSolver, assemble_unconstrained, lowest_modes};
use asefin_core::Mat;

/// Support of one panel edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeSupport {
    /// No constraint.
    Free,
    /// Simply supported: w = 0 and no rotation tilting the edge line (module docs).
    SimplySupported,
    /// Clamped: w = 0 and both rotations zero.
    Clamped,
}

/// The supports of the four edges of a rectangular panel, named as the fin's edges: the flow
/// (+x) goes from the leading edge to the trailing edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PanelEdges {
    /// Edge x = x_min.
    pub leading: EdgeSupport,
    /// Edge x = x_max.
    pub trailing: EdgeSupport,
    /// Edge y = y_min.
    pub root: EdgeSupport,
    /// Edge y = y_max.
    pub tip: EdgeSupport,
}

impl PanelEdges {
    /// The same support on all four edges.
    pub fn all(support: EdgeSupport) -> Self {
        Self {
            leading: support,
            trailing: support,
            root: support,
            tip: support,
        }
    }
}

/// The lowest modes of a supported rectangular panel (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct PanelModes {
    xy: Vec<[f64; 2]>,
    elements: Vec<[usize; 4]>,
    eigenvalues: Vec<f64>,
    w: Mat<f64>,
    dw_dx: Mat<f64>,
}

/// Relative tolerance (of the panel's size) within which a grid lies on an edge.
const EDGE_TOLERANCE: f64 = 1e-9;

impl PanelModes {
    /// The `count` lowest modes of the plate `mesh` (a rectangle, axis-aligned) of `material`
    /// and `thickness` with the edge supports `edges`.
    ///
    /// # Errors
    /// Material and thickness errors as [`crate::FinStructure::new`];
    /// [`ModalError::InvalidParameter`] naming `mesh` for a mesh that does not fill its
    /// bounding rectangle; [`ModalError::InvalidCount`] naming `modes.count` for zero modes
    /// or more than the free DOFs; [`ModalError::Mechanism`] for supports that leave a rigid
    /// motion (e.g. all edges free).
    ///
    /// ```
    /// use asefin_modal::{Material, Mesh, MeshSpec, Planform, Thickness};
    /// use asefin_modal::panel::{EdgeSupport, PanelEdges, PanelModes};
    /// // A 0.4 m × 0.4 m aluminium panel, 2 mm thick, simply supported on all edges.
    /// let planform = Planform { root_chord: 0.4, tip_chord: 0.4, span: 0.4, le_sweep: 0.0 };
    /// let mesh = Mesh::trapezoid(&planform, MeshSpec { chordwise: 8, spanwise: 8 })?;
    /// let material = Material::aluminium();
    /// let t = 0.002;
    /// let modes = PanelModes::new(&mesh, material, &Thickness::Uniform(t),
    ///     PanelEdges::all(EdgeSupport::SimplySupported), 2)?;
    /// // Kirchhoff: ω₁₁ = 2π²/a² · √(D/(ρt)).
    /// let d = material.bending_rigidity(t);
    /// let exact = 2.0 * std::f64::consts::PI.powi(2) / 0.16 * (d / (material.density * t)).sqrt();
    /// let omega1 = modes.frequencies_hz()[0] * 2.0 * std::f64::consts::PI;
    /// assert!(omega1 > exact && omega1 < 1.03 * exact); // MITC4 converges from above
    /// // The fundamental mode peaks at the centre.
    /// let s = modes.shapes_at(&[[0.2, 0.2], [0.1, 0.2]])?;
    /// assert!(s.w[(0, 0)] > s.w[(1, 0)] && s.w[(1, 0)] > 0.0);
    /// # Ok::<(), asefin_modal::ModalError>(())
    /// ```
    pub fn new(
        mesh: &Mesh,
        material: impl Into<PlateLaw>,
        thickness: &Thickness,
        edges: PanelEdges,
        count: usize,
    ) -> Result<Self> {
        let (k, m) = assemble_unconstrained(mesh, material, thickness)?;
        let xy: Vec<[f64; 2]> = mesh.grids().iter().map(|g| [g[0], g[1]]).collect();
        let (lo, hi) = xy.iter().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), p| {
                (
                    [lo[0].min(p[0]), lo[1].min(p[1])],
                    [hi[0].max(p[0]), hi[1].max(p[1])],
                )
            },
        );
        let box_area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
        let area: f64 = (0..mesh.element_count())
            .map(|e| mesh.element_area(e))
            .sum();
        if (area - box_area).abs() > 1e-9 * box_area {
            return Err(ModalError::InvalidParameter {
                field: "mesh".into(),
                value: area,
                expected: format!(
                    "a rectangular panel filling its bounding box of {box_area:.6e} m² (edges \
                     parallel to x and y)"
                ),
            });
        }
        let tol = EDGE_TOLERANCE * (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let on = |v: f64, edge: f64| (v - edge).abs() <= tol;
        let mut fixed = vec![false; k.nrows()];
        for (g, p) in xy.iter().enumerate() {
            // (support, index of the rotation that tilts this edge's line)
            let mut supports = Vec::with_capacity(2);
            if on(p[0], lo[0]) {
                supports.push((edges.leading, 1));
            }
            if on(p[0], hi[0]) {
                supports.push((edges.trailing, 1));
            }
            if on(p[1], lo[1]) {
                supports.push((edges.root, 2));
            }
            if on(p[1], hi[1]) {
                supports.push((edges.tip, 2));
            }
            for (support, tilt) in supports {
                match support {
                    EdgeSupport::Free => {}
                    EdgeSupport::SimplySupported => {
                        fixed[3 * g] = true;
                        fixed[3 * g + tilt] = true;
                    }
                    EdgeSupport::Clamped => {
                        for d in 0..3 {
                            fixed[3 * g + d] = true;
                        }
                    }
                }
            }
        }
        let free: Vec<usize> = (0..fixed.len()).filter(|&i| !fixed[i]).collect();
        let nf = free.len();
        if count == 0 || count > nf {
            return Err(ModalError::InvalidCount {
                field: "modes.count".into(),
                value: count,
                expected: format!("1..={nf} (the free degrees of freedom of this panel)"),
            });
        }
        let kf = Mat::from_fn(nf, nf, |i, j| k[(free[i], free[j])]);
        let mf = Mat::from_fn(nf, nf, |i, j| m[(free[i], free[j])]);
        let (eigenvalues, vectors) =
            lowest_modes(kf.as_ref(), mf.as_ref(), count, EigenSolver::Auto)?;
        let ngrid = xy.len();
        let mut full = Mat::<f64>::zeros(3 * ngrid, count);
        for (i, &dof) in free.iter().enumerate() {
            for c in 0..count {
                full[(dof, c)] = vectors[(i, c)];
            }
        }
        for c in 0..count {
            let peak = (0..ngrid)
                .map(|g| full[(3 * g, c)])
                .fold(0.0_f64, |a, b| if b.abs() > a.abs() { b } else { a });
            if peak < 0.0 {
                for r in 0..3 * ngrid {
                    full[(r, c)] = -full[(r, c)];
                }
            }
        }
        Ok(Self {
            w: Mat::from_fn(ngrid, count, |g, c| full[(3 * g, c)]),
            dw_dx: Mat::from_fn(ngrid, count, |g, c| -full[(3 * g + 2, c)]),
            xy,
            elements: mesh.elements().to_vec(),
            eigenvalues,
        })
    }

    /// Eigenvalues ω² of the modes, ascending \[rad²/s²\] (the modal stiffness of the
    /// mass-normalized modes).
    pub fn eigenvalues(&self) -> &[f64] {
        &self.eigenvalues
    }

    /// Natural frequencies ω/2π \[Hz\].
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.eigenvalues
            .iter()
            .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// Displacement w at every grid (grids × modes, in the mesh's grid order) [m per modal
    /// unit; the modes have unit generalized mass φᵀ M φ = 1 kg].
    pub fn grid_w(&self) -> &Mat<f64> {
        &self.w
    }

    /// Mode shapes w and ∂w/∂x at the planform points `points` ([x, y] \[m\]) by the elements'
    /// bilinear interpolation (as [`crate::ModalModel::shapes_at`]).
    ///
    /// # Errors
    /// [`ModalError::InvalidModalData`] naming the first point outside every element.
    pub fn shapes_at(&self, points: &[[f64; 2]]) -> Result<PointShapes> {
        interpolate_shapes(
            &self.xy,
            &self.elements,
            &self.w,
            &self.dw_dx,
            points,
            "element of the panel",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::Material;
    use crate::mesh::{MeshSpec, Planform};
    use std::f64::consts::PI;

    fn mesh(a: f64, b: f64, nc: usize, ns: usize) -> Mesh {
        let planform = Planform {
            root_chord: a,
            tip_chord: a,
            span: b,
            le_sweep: 0.0,
        };
        Mesh::trapezoid(
            &planform,
            MeshSpec {
                chordwise: nc,
                spanwise: ns,
            },
        )
        .unwrap()
    }

    /// Simply supported rectangle a × b: ω_mn = π²[(m/a)² + (n/b)²]·√(D/ρt) (Kirchhoff;
    /// Leissa 1969). MITC4 with consistent mass converges from above at O(h²): halving the
    /// elements cuts the error about four times, and 24 × 16 elements are within 1 % for the
    /// (1,1) and (2,1) modes and 2 % for (3,1) (8 elements per half-wave).
    #[test]
    fn simply_supported_frequencies_converge_to_navier() {
        let (a, b, t) = (0.5, 0.3, 0.001);
        let material = Material::aluminium();
        let c = (material.bending_rigidity(t) / (material.density * t)).sqrt();
        let exact = |m: f64, n: f64| PI * PI * ((m / a).powi(2) + (n / b).powi(2)) * c;
        // Ascending for a/b = 5/3: (1,1), (2,1), (3,1), then (1,2).
        let expected = [exact(1.0, 1.0), exact(2.0, 1.0), exact(3.0, 1.0)];
        let errors = |nc, ns| -> Vec<f64> {
            let modes = PanelModes::new(
                &mesh(a, b, nc, ns),
                material,
                &Thickness::Uniform(t),
                PanelEdges::all(EdgeSupport::SimplySupported),
                3,
            )
            .unwrap();
            modes
                .eigenvalues()
                .iter()
                .zip(expected)
                .map(|(got, want)| got.sqrt() / want - 1.0)
                .collect()
        };
        let (coarse, fine) = (errors(12, 8), errors(24, 16));
        for ((c, f), tol) in coarse.iter().zip(&fine).zip([0.01, 0.01, 0.02]) {
            assert!(*f > 0.0 && *f < tol, "fine-mesh error {f}");
            assert!(*c > 3.0 * f, "coarse {c} vs fine {f}: not O(h²)");
        }
    }

    /// A clamped edge removes more than a simple support: every frequency rises.
    #[test]
    fn clamping_stiffens_and_free_edges_are_refused_without_support() {
        let m = mesh(0.4, 0.4, 6, 6);
        let t = Thickness::Uniform(0.002);
        let at = |s| PanelModes::new(&m, Material::aluminium(), &t, PanelEdges::all(s), 2);
        let ss = at(EdgeSupport::SimplySupported).unwrap();
        let cc = at(EdgeSupport::Clamped).unwrap();
        assert!(cc.eigenvalues()[0] > 3.0 * ss.eigenvalues()[0]);
        assert!(matches!(
            at(EdgeSupport::Free),
            Err(ModalError::Mechanism { .. } | ModalError::Core(_))
        ));
        let bad = PanelModes::new(
            &m,
            Material::aluminium(),
            &t,
            PanelEdges::all(EdgeSupport::Clamped),
            0,
        );
        assert!(matches!(bad, Err(ModalError::InvalidCount { .. })));
    }

    #[test]
    fn a_swept_mesh_is_not_a_panel() {
        let planform = Planform {
            root_chord: 0.4,
            tip_chord: 0.2,
            span: 0.3,
            le_sweep: 0.3,
        };
        let m = Mesh::trapezoid(
            &planform,
            MeshSpec {
                chordwise: 4,
                spanwise: 4,
            },
        )
        .unwrap();
        let e = PanelModes::new(
            &m,
            Material::aluminium(),
            &Thickness::Uniform(0.002),
            PanelEdges::all(EdgeSupport::SimplySupported),
            1,
        )
        .unwrap_err();
        assert!(e.to_string().contains("mesh"), "{e}");
    }
}
