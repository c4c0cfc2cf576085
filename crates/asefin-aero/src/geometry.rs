//! Lifting surfaces (Nastran CAERO1-style trapezoids), their boxes, and the aerodynamic model.
//!
//! A surface is the trapezoid spanned by a root leading-edge point with its chord and a tip
//! leading-edge point with its chord, chords parallel to x. It is divided into chordwise ×
//! spanwise boxes (uniform, or at given division fractions). Each box carries the
//! doublet-lattice points of Albano & Rodden (1969):
//!
//! - the doublet line along the box quarter chord, from its inboard to its outboard edge;
//! - the force point, the mid-span point of the doublet line (where φ_i is evaluated in Q_ij);
//! - the collocation point at three-quarter chord, mid-span (where the downwash is imposed);
//! - the area A and the unit normal n = x̂ × d, d the unit root→tip direction in the y–z plane
//!   (n = +z for a surface in the x–y plane spanning +y, the fin convention of asefin).
//!
//! With `root_reflection` the model also carries the mirror image of every box in the plane
//! y = 0 (Nastran's SYMXZ with symmetric motion): a fin on a missile body or a wall.

use crate::error::{AeroError, Result};
use serde::{Deserialize, Serialize};

/// Smallest accepted box aspect ratio (width / chord).
pub const MIN_BOX_ASPECT_RATIO: f64 = 0.04;
/// Largest accepted box aspect ratio (width / chord).
pub const MAX_BOX_ASPECT_RATIO: f64 = 25.0;

/// How an edge of a surface is divided into boxes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Divisions {
    /// `n` equal divisions.
    Uniform(usize),
    /// Division fractions 0 = f₀ < f₁ < … < f_n = 1 of the edge (Nastran's AEFACT list).
    Fractions(Vec<f64>),
}

impl Divisions {
    /// The division fractions 0 = f₀ < … < f_n = 1.
    ///
    /// # Errors
    /// [`AeroError::InvalidSurface`] for zero divisions or fractions that are not strictly
    /// increasing from 0 to 1.
    pub fn fractions(&self, surface: usize, what: &str) -> Result<Vec<f64>> {
        let bad = |problem: String| AeroError::InvalidSurface { surface, problem };
        match self {
            Divisions::Uniform(0) => Err(bad(format!("{what} divisions: 0, expected at least 1"))),
            Divisions::Uniform(n) => Ok((0..=*n).map(|i| i as f64 / *n as f64).collect()),
            Divisions::Fractions(f) => {
                let ok = f.len() >= 2
                    && f.first() == Some(&0.0)
                    && f.last() == Some(&1.0)
                    && f.windows(2).all(|w| w[1] > w[0])
                    && f.iter().all(|x| x.is_finite());
                if ok {
                    Ok(f.clone())
                } else {
                    Err(bad(format!(
                        "{what} division fractions {f:?}: expected strictly increasing values from 0 to 1"
                    )))
                }
            }
        }
    }

    /// Number of divisions.
    pub fn count(&self) -> usize {
        match self {
            Divisions::Uniform(n) => *n,
            Divisions::Fractions(f) => f.len().saturating_sub(1),
        }
    }
}

/// A trapezoidal lifting surface defined like Nastran's CAERO1 \[m\].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LiftingSurface {
    /// Root leading-edge point [x, y, z] \[m\].
    pub root_leading_edge: [f64; 3],
    /// Root chord (along +x) \[m\].
    pub root_chord: f64,
    /// Tip leading-edge point [x, y, z] \[m\].
    pub tip_leading_edge: [f64; 3],
    /// Tip chord (along +x) \[m\].
    pub tip_chord: f64,
    /// Chordwise divisions (leading edge → trailing edge).
    pub chordwise: Divisions,
    /// Spanwise divisions (root → tip).
    pub spanwise: Divisions,
}

impl LiftingSurface {
    /// The fin planform of asefin: root leading edge at the origin, x aft, y spanwise
    /// root → tip, z up; dihedral rotates the span direction about x towards +z.
    ///
    /// `root_chord`, `tip_chord`, `span` \[m\] (measured in the surface's plane), `le_sweep`
    /// (leading-edge sweep in the surface's plane) and `dihedral` \[rad\], `chordwise` × `spanwise`
    /// uniform boxes. The tip leading edge is at (span·tan Λ, span·cos Γ, span·sin Γ).
    pub fn trapezoid(
        root_chord: f64,
        tip_chord: f64,
        span: f64,
        le_sweep: f64,
        dihedral: f64,
        chordwise: usize,
        spanwise: usize,
    ) -> Self {
        LiftingSurface {
            root_leading_edge: [0.0; 3],
            root_chord,
            tip_leading_edge: [
                span * le_sweep.tan(),
                span * dihedral.cos(),
                span * dihedral.sin(),
            ],
            tip_chord,
            chordwise: Divisions::Uniform(chordwise),
            spanwise: Divisions::Uniform(spanwise),
        }
    }

    /// Planform area (true area of the flat trapezoid) \[m²\].
    pub fn area(&self) -> f64 {
        let dy = self.tip_leading_edge[1] - self.root_leading_edge[1];
        let dz = self.tip_leading_edge[2] - self.root_leading_edge[2];
        0.5 * (self.root_chord + self.tip_chord) * dy.hypot(dz)
    }

    fn check(&self, surface: usize) -> Result<()> {
        let scalars = [
            ("root_leading_edge.x", self.root_leading_edge[0]),
            ("root_leading_edge.y", self.root_leading_edge[1]),
            ("root_leading_edge.z", self.root_leading_edge[2]),
            ("tip_leading_edge.x", self.tip_leading_edge[0]),
            ("tip_leading_edge.y", self.tip_leading_edge[1]),
            ("tip_leading_edge.z", self.tip_leading_edge[2]),
            ("root_chord", self.root_chord),
            ("tip_chord", self.tip_chord),
        ];
        for (name, v) in scalars {
            if !v.is_finite() {
                return Err(AeroError::NonFiniteGeometry {
                    what: format!("lifting surface {surface} {name}"),
                    value: v,
                });
            }
        }
        if self.root_chord < 0.0 || self.tip_chord < 0.0 {
            return Err(AeroError::InvalidSurface {
                surface,
                problem: format!(
                    "chords root {} m, tip {} m: expected non-negative chords",
                    self.root_chord, self.tip_chord
                ),
            });
        }
        Ok(())
    }
}

/// One doublet-lattice box (all points in model axes) \[m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroBox {
    /// Index of the surface the box belongs to.
    pub surface: usize,
    /// Chordwise index inside its strip (0 at the leading edge).
    pub chordwise_index: usize,
    /// Spanwise strip index inside its surface (0 at the root).
    pub strip_index: usize,
    /// Inboard end of the quarter-chord doublet line \[m\].
    pub doublet_inboard: [f64; 3],
    /// Outboard end of the quarter-chord doublet line \[m\].
    pub doublet_outboard: [f64; 3],
    /// Force point: mid-span of the doublet line \[m\].
    pub force_point: [f64; 3],
    /// Collocation point: three-quarter chord, mid-span \[m\].
    pub collocation_point: [f64; 3],
    /// Unit normal n = x̂ × d (d the root → tip direction in the y–z plane).
    pub normal: [f64; 3],
    /// Box area \[m²\].
    pub area: f64,
    /// Mean box chord Δx = A / width \[m\].
    pub chord: f64,
    /// Box width in the y–z plane (twice the doublet semi-width e) \[m\].
    pub width: f64,
    /// Local surface chord at the box mid-span \[m\].
    pub strip_chord: f64,
    /// Leading-edge x of the local surface chord at the box mid-span \[m\].
    pub strip_leading_edge_x: f64,
}

/// A sending element: a box or the mirror image of a box (internal).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sender {
    /// Doublet line start, ordered so that (b − a) in the y–z plane is along n × x̂.
    pub a: [f64; 3],
    /// Doublet line end.
    pub b: [f64; 3],
    /// Unit normal.
    pub normal: [f64; 3],
    /// Mean box chord \[m\].
    pub chord: f64,
}

/// The aerodynamic model: boxes of all surfaces, and the root reflection choice.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroModel {
    surfaces: Vec<LiftingSurface>,
    boxes: Vec<AeroBox>,
    root_reflection: bool,
}

impl AeroModel {
    /// Divides the surfaces into boxes; with `root_reflection` the mirror image in the plane
    /// y = 0 is included in every influence (symmetric motion).
    ///
    /// # Errors
    /// [`AeroError::EmptyModel`], [`AeroError::NonFiniteGeometry`], [`AeroError::InvalidSurface`]
    /// (bad divisions, a reflected surface crossing y = 0), [`AeroError::ZeroAreaBox`],
    /// [`AeroError::BoxAspectRatio`] outside [`MIN_BOX_ASPECT_RATIO`]…[`MAX_BOX_ASPECT_RATIO`].
    pub fn new(surfaces: Vec<LiftingSurface>, root_reflection: bool) -> Result<AeroModel> {
        if surfaces.is_empty() {
            return Err(AeroError::EmptyModel);
        }
        let mut boxes = Vec::new();
        for (s, surf) in surfaces.iter().enumerate() {
            surf.check(s)?;
            if root_reflection
                && (surf.root_leading_edge[1] < -1e-12 || surf.tip_leading_edge[1] < -1e-12)
            {
                return Err(AeroError::InvalidSurface {
                    surface: s,
                    problem: format!(
                        "root_reflection mirrors the model in y = 0, but the surface reaches y = {} m: \
                         expected y >= 0",
                        surf.root_leading_edge[1].min(surf.tip_leading_edge[1])
                    ),
                });
            }
            let cf = surf.chordwise.fractions(s, "chordwise")?;
            let sf = surf.spanwise.fractions(s, "spanwise")?;
            let le = |f: f64| -> [f64; 3] {
                let r = surf.root_leading_edge;
                let t = surf.tip_leading_edge;
                [
                    r[0] + f * (t[0] - r[0]),
                    r[1] + f * (t[1] - r[1]),
                    r[2] + f * (t[2] - r[2]),
                ]
            };
            let chord_at = |f: f64| surf.root_chord + f * (surf.tip_chord - surf.root_chord);
            let point = |fs: f64, fc: f64| -> [f64; 3] {
                let p = le(fs);
                [p[0] + fc * chord_at(fs), p[1], p[2]]
            };
            let dy = surf.tip_leading_edge[1] - surf.root_leading_edge[1];
            let dz = surf.tip_leading_edge[2] - surf.root_leading_edge[2];
            let len = dy.hypot(dz);
            if len.is_nan() || len <= 0.0 {
                return Err(AeroError::InvalidSurface {
                    surface: s,
                    problem:
                        "root and tip leading edges coincide in the y-z plane: expected a span > 0"
                            .into(),
                });
            }
            let normal = [0.0, -dz / len, dy / len];
            let mut index = 0;
            for js in 0..sf.len() - 1 {
                let (s0, s1) = (sf[js], sf[js + 1]);
                let sm = 0.5 * (s0 + s1);
                let width = (s1 - s0) * len;
                for ic in 0..cf.len() - 1 {
                    let (c0, c1) = (cf[ic], cf[ic + 1]);
                    let quarter = c0 + 0.25 * (c1 - c0);
                    let area = 0.5 * (chord_at(s0) + chord_at(s1)) * (c1 - c0) * width;
                    if area.is_nan() || area <= 1e-14 * surf.area().max(f64::MIN_POSITIVE) {
                        return Err(AeroError::ZeroAreaBox {
                            surface: s,
                            index,
                            area,
                        });
                    }
                    let chord = area / width;
                    let aspect_ratio = width / chord;
                    if !(MIN_BOX_ASPECT_RATIO..=MAX_BOX_ASPECT_RATIO).contains(&aspect_ratio) {
                        return Err(AeroError::BoxAspectRatio {
                            surface: s,
                            index,
                            aspect_ratio,
                            min: MIN_BOX_ASPECT_RATIO,
                            max: MAX_BOX_ASPECT_RATIO,
                        });
                    }
                    boxes.push(AeroBox {
                        surface: s,
                        chordwise_index: ic,
                        strip_index: js,
                        doublet_inboard: point(s0, quarter),
                        doublet_outboard: point(s1, quarter),
                        force_point: point(sm, quarter),
                        collocation_point: point(sm, c0 + 0.75 * (c1 - c0)),
                        normal,
                        area,
                        chord,
                        width,
                        strip_chord: chord_at(sm),
                        strip_leading_edge_x: le(sm)[0],
                    });
                    index += 1;
                }
            }
        }
        Ok(AeroModel {
            surfaces,
            boxes,
            root_reflection,
        })
    }

    /// The lifting surfaces.
    pub fn surfaces(&self) -> &[LiftingSurface] {
        &self.surfaces
    }

    /// All boxes, surface by surface, strip by strip (root → tip), chordwise fastest.
    pub fn boxes(&self) -> &[AeroBox] {
        &self.boxes
    }

    /// Number of boxes (the mirror image not counted).
    pub fn box_count(&self) -> usize {
        self.boxes.len()
    }

    /// Whether the mirror image in y = 0 is included.
    pub fn root_reflection(&self) -> bool {
        self.root_reflection
    }

    /// Total area of the boxes (the mirror image not counted) \[m²\].
    pub fn reference_area(&self) -> f64 {
        self.boxes.iter().map(|b| b.area).sum()
    }

    /// The sending elements of box `j`: the box itself and, with root reflection, its image.
    pub(crate) fn senders(&self, j: usize) -> ([Sender; 2], usize) {
        let b = &self.boxes[j];
        let own = Sender {
            a: b.doublet_inboard,
            b: b.doublet_outboard,
            normal: b.normal,
            chord: b.chord,
        };
        let mirror = |p: [f64; 3]| [p[0], -p[1], p[2]];
        let image = Sender {
            a: mirror(b.doublet_outboard),
            b: mirror(b.doublet_inboard),
            normal: mirror(b.normal),
            chord: b.chord,
        };
        ([own, image], if self.root_reflection { 2 } else { 1 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_boxes_have_the_planform_area_and_points() {
        let s = LiftingSurface::trapezoid(0.2, 0.1, 0.15, 30f64.to_radians(), 0.0, 4, 3);
        let m = AeroModel::new(vec![s.clone()], true).unwrap();
        assert_eq!(m.box_count(), 12);
        let area: f64 = m.reference_area();
        assert!((area - 0.5 * 0.3 * 0.15).abs() < 1e-14);
        assert!((s.area() - area).abs() < 1e-14);
        let b = m.boxes()[0];
        // first box: root strip, leading-edge box; collocation aft of the force point
        assert!(b.collocation_point[0] > b.force_point[0]);
        assert_eq!(b.normal, [0.0, -0.0, 1.0]);
        let (senders, n) = m.senders(0);
        assert_eq!(n, 2);
        assert_eq!(senders[1].normal[2], 1.0);
        assert!(senders[1].b[1] > senders[1].a[1]);
    }

    #[test]
    fn divisions_are_checked() {
        assert!(
            Divisions::Fractions(vec![0.0, 0.6, 0.5, 1.0])
                .fractions(0, "x")
                .is_err()
        );
        assert!(Divisions::Uniform(0).fractions(0, "x").is_err());
        assert_eq!(Divisions::Fractions(vec![0.0, 0.3, 1.0]).count(), 2);
    }
}
