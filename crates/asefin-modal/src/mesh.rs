//! Trapezoidal fin planform and its structured quadrilateral mesh.
//!
//! Axes (docs/theory.md §1): x aft, y spanwise root → tip, z up; the root leading edge is the origin
//! and the leading edge runs along x = y·tan Λ (Λ = `le_sweep`).
//!
//! # Numbering (1-based, as users name grids and elements)
//!
//! With `nc` chordwise and `ns` spanwise elements, chordwise station `i = 0..=nc` (leading →
//! trailing edge) and spanwise station `j = 0..=ns` (root → tip):
//!
//! - grid id = 1 + i + (nc + 1)·j — grid 1 is the root leading edge, grid nc+1 the root
//!   trailing edge, the last grid the tip trailing edge;
//! - element id = 1 + i + nc·j for the element between stations i, i+1 and j, j+1 — element 1
//!   sits at the root leading edge and element nc·ns at the tip trailing edge. In the paper's
//!   6 × 7 = 42 QUAD4 model, the "outer corner of element 1" is grid 1 (root leading edge) and
//!   the "outer corner of element 42" is grid 56 (tip trailing edge): the lower-left and
//!   upper-right corners of a plan view with x to the right and y up
//!   ([`Mesh::element_outer_corner`]).
//! - element corners are listed counter-clockwise seen from +z: (i, j), (i+1, j), (i+1, j+1),
//!   (i, j+1).

use crate::error::{ModalError, Result, positive};
use serde::{Deserialize, Serialize};

/// Trapezoidal fin planform [m, rad].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Planform {
    /// Root chord c_r \[m\].
    pub root_chord: f64,
    /// Tip chord c_t \[m\].
    pub tip_chord: f64,
    /// Span b (root to tip, along y) \[m\].
    pub span: f64,
    /// Leading-edge sweep Λ \[rad\] (positive sweeps the tip aft).
    pub le_sweep: f64,
}

impl Planform {
    /// Checks that chords and span are finite and > 0 and |Λ| < 80°.
    ///
    /// # Errors
    /// [`ModalError::InvalidParameter`] naming `fin.root_chord`, `fin.tip_chord`, `fin.span`
    /// or `fin.le_sweep`.
    pub fn validate(&self) -> Result<()> {
        positive("fin.root_chord", self.root_chord, "m")?;
        positive("fin.tip_chord", self.tip_chord, "m")?;
        positive("fin.span", self.span, "m")?;
        if !(self.le_sweep.is_finite() && self.le_sweep.abs() < 80f64.to_radians()) {
            return Err(ModalError::InvalidParameter {
                field: "fin.le_sweep".into(),
                value: self.le_sweep,
                expected: "a finite sweep with |le_sweep| < 80° [rad]".into(),
            });
        }
        Ok(())
    }

    /// Leading-edge x at span station y: x_le = y·tan Λ \[m\].
    pub fn leading_edge_x(&self, y: f64) -> f64 {
        y * self.le_sweep.tan()
    }

    /// Local chord c(y) = c_r + (c_t − c_r)·y/b \[m\].
    pub fn chord(&self, y: f64) -> f64 {
        self.root_chord + (self.tip_chord - self.root_chord) * y / self.span
    }

    /// Planform area S = (c_r + c_t)·b/2 \[m²\].
    pub fn area(&self) -> f64 {
        0.5 * (self.root_chord + self.tip_chord) * self.span
    }
}

/// Number of quadrilateral elements chordwise × spanwise (the model file's `[mesh]` section;
/// an absent key takes the paper's value of [`MeshSpec::default`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeshSpec {
    /// Elements along the chord (leading → trailing edge).
    pub chordwise: usize,
    /// Elements along the span (root → tip).
    pub spanwise: usize,
}

impl Default for MeshSpec {
    /// The paper's model: 6 × 7 = 42 QUAD4 elements.
    fn default() -> Self {
        Self {
            chordwise: 6,
            spanwise: 7,
        }
    }
}

impl MeshSpec {
    /// Checks both counts are ≥ 1.
    ///
    /// # Errors
    /// [`ModalError::InvalidCount`] naming `mesh.chordwise` or `mesh.spanwise`.
    pub fn validate(&self) -> Result<()> {
        for (field, value) in [
            ("mesh.chordwise", self.chordwise),
            ("mesh.spanwise", self.spanwise),
        ] {
            if value == 0 {
                return Err(ModalError::InvalidCount {
                    field: field.into(),
                    value,
                    expected: "at least 1 element".into(),
                });
            }
        }
        Ok(())
    }
}

/// A quadrilateral plate mesh: grid coordinates, element connectivity and the root edge.
///
/// Grid and element ids are 1-based (`index + 1`); see the module docs for the numbering.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    grids: Vec<[f64; 3]>,
    elements: Vec<[usize; 4]>,
    root_grids: Vec<usize>,
    chordwise: usize,
    spanwise: usize,
}

impl Mesh {
    /// Structured mesh of a trapezoidal planform (module docs: numbering), z = 0.
    ///
    /// # Errors
    /// [`ModalError::InvalidParameter`] / [`ModalError::InvalidCount`] for a bad planform or
    /// mesh size.
    pub fn trapezoid(planform: &Planform, spec: MeshSpec) -> Result<Self> {
        planform.validate()?;
        spec.validate()?;
        let (nc, ns) = (spec.chordwise, spec.spanwise);
        let mut grids = Vec::with_capacity((nc + 1) * (ns + 1));
        for j in 0..=ns {
            let y = planform.span * j as f64 / ns as f64;
            let x_le = planform.leading_edge_x(y);
            let c = planform.chord(y);
            for i in 0..=nc {
                grids.push([x_le + c * i as f64 / nc as f64, y, 0.0]);
            }
        }
        let g = |i: usize, j: usize| i + (nc + 1) * j;
        let mut elements = Vec::with_capacity(nc * ns);
        for j in 0..ns {
            for i in 0..nc {
                elements.push([g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)]);
            }
        }
        let root_grids = (0..=nc).collect();
        Ok(Self {
            grids,
            elements,
            root_grids,
            chordwise: nc,
            spanwise: ns,
        })
    }

    /// A general quadrilateral mesh (a fin read from a Nastran deck): grid coordinates \[m\]
    /// (index = grid id − 1), element corners (0-based grid indices, counter-clockwise seen
    /// from +z) and the root grids (0-based, the ones the root attachment ties). The plate is
    /// flat in z = const (asefin's plate carries w, θx, θy only); `size()` of a general mesh
    /// is (0, 0).
    ///
    /// A triangle (Nastran's CTRIA3) is given as `[a, b, c, c]`: the MITC4 element with its
    /// last edge collapsed (a degenerated quadrilateral; its tying point
    /// on the collapsed edge carries no shear, and the assembly adds the two coincident
    /// corners' rows to the same grid). [`Mesh::is_triangle`] tells them apart.
    ///
    /// # Errors
    /// [`ModalError::InvalidParameter`] naming `mesh element N` for a corner index out of
    /// range or repeated (other than a triangle's last corner), `mesh grid N` for a non-finite
    /// coordinate or one off the plate's plane; [`ModalError::InvalidCount`] naming `mesh`
    /// when there is no element.
    pub fn general(
        grids: Vec<[f64; 3]>,
        elements: Vec<[usize; 4]>,
        root_grids: Vec<usize>,
    ) -> Result<Self> {
        if elements.is_empty() {
            return Err(ModalError::InvalidCount {
                field: "mesh".into(),
                value: 0,
                expected: "at least one quadrilateral element".into(),
            });
        }
        let z0 = grids.first().map_or(0.0, |p| p[2]);
        let scale = grids
            .iter()
            .flat_map(|p| [p[0].abs(), p[1].abs()])
            .fold(0.0, f64::max);
        for (g, p) in grids.iter().enumerate() {
            let off_plane = (p[2] - z0).abs() > 1e-9 * (1.0 + scale);
            if p.iter().any(|v| !v.is_finite()) || off_plane {
                return Err(ModalError::InvalidParameter {
                    field: format!("mesh grid {}", g + 1),
                    value: p[2],
                    expected: format!("finite coordinates with z = {z0} (a flat plate)"),
                });
            }
        }
        for (e, nodes) in elements.iter().enumerate() {
            let distinct = if nodes[2] == nodes[3] { 3 } else { 4 };
            let repeated = (0..distinct).any(|a| (a + 1..distinct).any(|b| nodes[a] == nodes[b]));
            if let Some(&bad) = nodes.iter().find(|&&n| n >= grids.len()) {
                return Err(ModalError::InvalidParameter {
                    field: format!("mesh element {}", e + 1),
                    value: bad as f64,
                    expected: format!("corner grid indices below {}", grids.len()),
                });
            }
            if repeated {
                return Err(ModalError::InvalidParameter {
                    field: format!("mesh element {}", e + 1),
                    value: 0.0,
                    expected: "four distinct corner grids (or a triangle [a, b, c, c])".into(),
                });
            }
        }
        if let Some(&bad) = root_grids.iter().find(|&&n| n >= grids.len()) {
            return Err(ModalError::InvalidParameter {
                field: "mesh root grid".into(),
                value: bad as f64,
                expected: format!("grid indices below {}", grids.len()),
            });
        }
        Ok(Self {
            grids,
            elements,
            root_grids,
            chordwise: 0,
            spanwise: 0,
        })
    }

    /// The same mesh moved rigidly by `offset` \[m\] (for invariance checks and for fins that
    /// do not start at the origin).
    pub fn translated(&self, offset: [f64; 3]) -> Self {
        let mut out = self.clone();
        for p in &mut out.grids {
            for k in 0..3 {
                p[k] += offset[k];
            }
        }
        out
    }

    /// Grid coordinates \[m\], index = grid id − 1.
    pub fn grids(&self) -> &[[f64; 3]] {
        &self.grids
    }

    /// Element corner grid indices (0-based, counter-clockwise seen from +z), index = element
    /// id − 1.
    pub fn elements(&self) -> &[[usize; 4]] {
        &self.elements
    }

    /// 0-based indices of the root-edge grids (y = root), leading → trailing edge.
    pub fn root_grids(&self) -> &[usize] {
        &self.root_grids
    }

    /// Number of grids.
    pub fn grid_count(&self) -> usize {
        self.grids.len()
    }

    /// Number of elements.
    pub fn element_count(&self) -> usize {
        self.elements.len()
    }

    /// (chordwise, spanwise) element counts.
    pub fn size(&self) -> (usize, usize) {
        (self.chordwise, self.spanwise)
    }

    /// Whether element `index` (0-based) is a triangle (corners `[a, b, c, c]`).
    pub fn is_triangle(&self, index: usize) -> bool {
        let n = self.elements[index];
        n[2] == n[3]
    }

    /// The distinct corners of element `index` (0-based): three for a triangle, four for a
    /// quadrilateral.
    pub fn corners(&self, index: usize) -> &[usize] {
        let n = &self.elements[index];
        if n[2] == n[3] { &n[..3] } else { &n[..] }
    }

    /// Area of element `index` (0-based) \[m²\] (exact for a planar quadrilateral and a
    /// triangle).
    pub fn element_area(&self, index: usize) -> f64 {
        let [a, b, c, d] = self.elements[index].map(|n| self.grids[n]);
        0.5 * ((c[0] - a[0]) * (d[1] - b[1]) - (c[1] - a[1]) * (d[0] - b[0]))
    }

    /// Area-weighted centroid of the mesh \[m\].
    pub fn centroid(&self) -> [f64; 3] {
        let mut sum = [0.0; 3];
        let mut area = 0.0;
        for e in 0..self.elements.len() {
            let a = self.element_area(e);
            for k in 0..3 {
                let corners = self.corners(e);
                sum[k] += a * corners.iter().map(|&n| self.grids[n][k]).sum::<f64>()
                    / corners.len() as f64;
            }
            area += a;
        }
        sum.map(|s| s / area)
    }

    /// Grid id (1-based) of the "outer corner" of element `element_id` (1-based): the
    /// element's corner farthest from the planform centroid (lowest id on a tie). For the
    /// corner elements this is the planform corner; in the 6 × 7 default, element 1 → grid 1
    /// (root leading edge) and element 42 → grid 56 (tip trailing edge).
    ///
    /// # Errors
    /// [`ModalError::InvalidCount`] naming `element` when the id does not exist.
    pub fn element_outer_corner(&self, element_id: usize) -> Result<usize> {
        if element_id == 0 || element_id > self.elements.len() {
            return Err(ModalError::InvalidCount {
                field: "element".into(),
                value: element_id,
                expected: format!("an element id in 1..={}", self.elements.len()),
            });
        }
        let c = self.centroid();
        let dist = |n: usize| {
            let p = self.grids[n];
            (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2)
        };
        let mut best = self.elements[element_id - 1][0];
        for &n in &self.elements[element_id - 1] {
            if dist(n) > dist(best) + 1e-14 || (dist(n) > dist(best) - 1e-14 && n < best) {
                best = n;
            }
        }
        Ok(best + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> Planform {
        Planform {
            root_chord: 0.2,
            tip_chord: 0.1,
            span: 0.15,
            le_sweep: 30f64.to_radians(),
        }
    }

    /// Numbering documented in the module docs: grid 1 root LE, grid 56 tip TE, element 1 and
    /// element 42 at those corners (paper Fig. 8/9).
    #[test]
    fn default_mesh_numbering_puts_elements_1_and_42_at_opposite_corners() {
        let p = reference();
        let mesh = Mesh::trapezoid(&p, MeshSpec::default()).unwrap();
        assert_eq!(mesh.grid_count(), 56);
        assert_eq!(mesh.element_count(), 42);
        assert_eq!(mesh.grids()[0], [0.0, 0.0, 0.0]);
        let tip_te = mesh.grids()[55];
        assert!((tip_te[0] - (0.15 * p.le_sweep.tan() + 0.1)).abs() < 1e-15);
        assert!((tip_te[1] - 0.15).abs() < 1e-15);
        assert_eq!(mesh.element_outer_corner(1).unwrap(), 1);
        assert_eq!(mesh.element_outer_corner(42).unwrap(), 56);
        assert_eq!(mesh.element_outer_corner(6).unwrap(), 7); // root trailing edge
        assert_eq!(mesh.element_outer_corner(37).unwrap(), 50); // tip leading edge
        assert!(mesh.element_outer_corner(43).is_err());
        assert_eq!(mesh.root_grids(), &[0, 1, 2, 3, 4, 5, 6]);
    }

    /// Element areas sum to the trapezoid area (c_r + c_t)·b/2.
    #[test]
    fn element_areas_sum_to_planform_area() {
        let p = reference();
        let mesh = Mesh::trapezoid(
            &p,
            MeshSpec {
                chordwise: 5,
                spanwise: 3,
            },
        )
        .unwrap();
        let total: f64 = (0..mesh.element_count())
            .map(|e| mesh.element_area(e))
            .sum();
        assert!((total - p.area()).abs() < 1e-15);
        assert!((0..mesh.element_count()).all(|e| mesh.element_area(e) > 0.0));
    }

    /// A general mesh of the trapezoid's own grids and elements is the same mesh; bad
    /// corners and off-plane grids are named errors.
    #[test]
    fn general_mesh_of_the_trapezoid_data() {
        let t = Mesh::trapezoid(&reference(), MeshSpec::default()).unwrap();
        let g = Mesh::general(
            t.grids().to_vec(),
            t.elements().to_vec(),
            t.root_grids().to_vec(),
        )
        .unwrap();
        assert_eq!(
            (g.grids(), g.elements(), g.root_grids()),
            (t.grids(), t.elements(), t.root_grids())
        );
        assert_eq!(g.element_outer_corner(42).unwrap(), 56);
        let e = Mesh::general(t.grids().to_vec(), vec![[0, 1, 1, 8]], vec![0]).unwrap_err();
        assert!(e.to_string().contains("mesh element 1"), "{e}");
        let mut grids = t.grids().to_vec();
        grids[3][2] = 0.01;
        let e = Mesh::general(grids, t.elements().to_vec(), vec![0]).unwrap_err();
        assert!(e.to_string().contains("mesh grid 4"), "{e}");
    }

    /// Zero elements and non-positive dimensions are errors naming the key.
    #[test]
    fn bad_planform_and_mesh_are_named_errors() {
        let mut p = reference();
        p.span = 0.0;
        let err = Mesh::trapezoid(&p, MeshSpec::default()).unwrap_err();
        assert!(err.to_string().contains("fin.span"), "{err}");
        let mut p = reference();
        p.root_chord = -0.1;
        assert!(
            Mesh::trapezoid(&p, MeshSpec::default())
                .unwrap_err()
                .to_string()
                .contains("fin.root_chord")
        );
        let mut p = reference();
        p.tip_chord = f64::NAN;
        assert!(
            Mesh::trapezoid(&p, MeshSpec::default())
                .unwrap_err()
                .to_string()
                .contains("fin.tip_chord")
        );
        let err = Mesh::trapezoid(
            &reference(),
            MeshSpec {
                chordwise: 0,
                spanwise: 7,
            },
        )
        .unwrap_err();
        assert!(err.to_string().contains("mesh.chordwise"), "{err}");
        let err = Mesh::trapezoid(
            &reference(),
            MeshSpec {
                chordwise: 6,
                spanwise: 0,
            },
        )
        .unwrap_err();
        assert!(err.to_string().contains("mesh.spanwise"), "{err}");
    }
}
