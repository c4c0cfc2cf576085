//! A hinged fin on Nastran's own modes (the ZAERO way): the deck gives the grids, the panel, the
//! spline and the flutter cards, a SOL 103 punch or f06 file the normal modes of the structure
//! with its hinge free, so a fin asefin does not assemble (solid elements, a detailed fitting)
//! still gets asefin's hinge mode, elastic modes and servo loops.
//!
//! **The modes it needs.** The SOL 103 run holds the transmission output free to rotate (no
//! SPC on the hinge grid's component): its lowest mode φ_r is then the rigid rotation of the
//! fin about the hinge, at 0 Hz, the others are the hinge-free elastic modes φ_j. With the
//! modes mass-normalized (each φ divided by √(generalized mass)), M = I and K = diag(ω_j²).
//!
//! **asefin's partition** (module docs of asefin-modal's `model`: column 0 the hinge
//! coordinate ζ_c, the transmission output's rotation; the others elastic coordinates that
//! leave it at rest). With h_j = φ_j(hinge grid, component), the hinge rotation is
//! θ = Σ h_j η_j; the coordinates ξ = (θ, η_j for j ≠ r) are η = T ξ,
//!
//! ```text
//! η_r = (θ − Σ_{j≠r} h_j η_j) / h_r,   η_j = η_j  (j ≠ r),
//! ```
//!
//! so the shapes are ψ_c = φ_r / h_r (the rigid rotation with a unit hinge rotation) and
//! ψ_j = φ_j − (h_j/h_r) φ_r (hinge rotation 0), and M' = Tᵀ T (coupled), K' = Tᵀ diag(ω²) T
//! = diag(0, ω_j²) since ω_r = 0, C' = Tᵀ diag(0, 2ζ ω_j) T. The span of (ψ_c, ψ_j) is that of
//! the file's modes: the flutter of this model is that of the SOL 103 modes, and a fin whose
//! modes were written from asefin's own basis reads back to the same flutter.
//!
//! The elastic frequencies reported are those of the hinge-held pencil (K'_ss, M'_ss); a
//! fin-root grid (`root`) gives each elastic coordinate's root rotation (the AEM2 loop's
//! fin-root angle), without it the root turns with the hinge grid (a rigid shaft, noted).
//! Shapes at the spline's SET1 grids: w = T3, ∂w/∂x = −R2, ∂w/∂y = R1 in the basic system
//! (the panel in the basic x-y plane, as the plate-fin reader takes it).

use super::aero::{self, DeckAero, FlutterCondition};
use super::{Context, DeckOptions, deck_damping};
use crate::bulk::BulkData;
use crate::cards::Deck;
use crate::error::{NastranError, Result};
use crate::modes_file::NastranModes;
use asefin_core::Mat;
use asefin_modal::ModalModelFile;
use asefin_modal::model::{GridPoint, GridShape, SCHEMA};
use std::path::{Path, PathBuf};

/// The cards the deck of a fin on Nastran's own modes is read for (its grids, panels, splines,
/// flutter request and damping); the structural elements, properties and constraints are
/// Nastran's and are listed as not assembled.
pub const CARDS_WITH_EXTERNAL_MODES: &[&str] = &[
    "GRID", "CORD2R", "CORD2C", "CORD2S", "CAERO1", "CAERO2", "PAERO1", "AEFACT", "SPLINE1",
    "SPLINE2", "SPLINE4", "SET1", "AELIST", "AERO", "AEROS", "MKAERO1", "MKAERO2", "FLFACT",
    "FLUTTER", "PARAM", "EIGRL", "EIGR", "TABDMP1", "MDLPRM", "PLOTEL",
];

/// Keeps the [`CARDS_WITH_EXTERNAL_MODES`] of `deck`; returns the names of the others, once
/// each in deck order (the cards not assembled).
pub fn keep_cards_with_external_modes(deck: &mut Deck) -> Vec<String> {
    let mut not_assembled: Vec<String> = Vec::new();
    deck.cards.retain(|c| {
        let keep = CARDS_WITH_EXTERNAL_MODES.contains(&c.name.as_str());
        if !keep && !not_assembled.contains(&c.name) {
            not_assembled.push(c.name.clone());
        }
        keep
    });
    not_assembled
}

/// Where the actuator acts on a fin whose modes come from a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HingeDof {
    /// Grid id (the transmission output, free in the SOL 103 run).
    pub grid: i64,
    /// Its rotation component: 4, 5 or 6, about x, y or z of the basic system.
    pub component: u8,
}

/// A hinged fin from a deck and Nastran's modes (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct ExternalModesFin {
    /// The deck.
    pub file: PathBuf,
    /// The punch or f06 file of the modes.
    pub modes_file: PathBuf,
    /// asefin's modal model: the hinge coordinate and the elastic coordinates (module docs),
    /// at the spline's grids in asefin's coordinates (origin at the CAERO1 root leading edge)
    /// \[m, kg, s\].
    pub modal: ModalModelFile,
    /// The panel and its lists.
    pub aero: DeckAero,
    /// The flutter conditions (FLUTTER/FLFACT).
    pub flutter: Vec<FlutterCondition>,
    /// The modal damping ratio of the deck (TABDMP1 or PARAM,G), when it gives one [-].
    pub damping_ratio: Option<f64>,
    /// The ratio the elastic modes are damped at (module docs of [`ExternalModesFin::read`]) [-].
    pub damping_flown: f64,
    /// Cards and PARAMs read and ignored, and the cards not assembled, one line each.
    pub ignored: Vec<String>,
    /// What was read in a way worth saying.
    pub notes: Vec<String>,
}

impl ExternalModesFin {
    /// Reads the deck `bdf` (its [`CARDS_WITH_EXTERNAL_MODES`]) and the modes file `modes`
    /// (punch or f06), with the actuator at `hinge` and the fin root at `root` (default: the
    /// hinge grid's component). Every mode of the file but the rigid one is damped at the ratio
    /// ζ of `damping_ratio` (the model file's), else the deck's (TABDMP1, PARAM,G), else
    /// `default_damping_ratio`: Nastran's modal damping, on Nastran's (hinge-free) modes.
    ///
    /// # Errors
    /// The deck's and the file's reading errors; a hinge or root grid missing from the modes; no
    /// rigid hinge mode (the SOL 103 run with the hinge held); a panel, spline or SET1 the plate
    /// reader refuses; a grid with CD ≠ 0.
    pub fn read(
        bdf: &Path,
        modes: &Path,
        hinge: HingeDof,
        root: Option<HingeDof>,
        damping_ratio: Option<f64>,
        default_damping_ratio: f64,
    ) -> Result<Self> {
        let mut deck = Deck::read(bdf)?;
        let not_assembled = keep_cards_with_external_modes(&mut deck);
        let bulk = BulkData::from_deck(&deck)?;
        let options = DeckOptions::default();
        let ctx = Context {
            bulk: &bulk,
            file: bdf,
            options: &options,
        };
        let mut notes = bulk.body_notes()?;
        let basic = ctx.basic_coordinates()?;
        let caero = aero::caero(&ctx)?.ok_or_else(|| {
            ctx.absent(
                "CAERO1",
                "the deck of a fin on Nastran's modes needs its panel",
            )
        })?;
        let spline = bulk.splines.values().next().ok_or_else(|| {
            ctx.absent(
                "SPLINE1",
                "no SPLINE1 or SPLINE4 joins the panel to the grids",
            )
        })?;
        let set = bulk.set1s.get(&spline.setg).ok_or_else(|| {
            ctx.at(
                &spline.card,
                format!("SET1 {} is not in the deck", spline.setg),
            )
        })?;
        let mut grids = set.ids.clone();
        grids.sort_unstable();
        grids.dedup();
        let panel = aero::deck_aero(&ctx, &deck, &caero, &grids)?;
        let flutter = aero::flutter_conditions(&ctx, &deck)?;
        let (deck_damping, _) = deck_damping(&ctx, None, &mut notes)?;
        let file = NastranModes::read(modes)?;
        let bad = |message: String| NastranError::F06 {
            file: modes.to_path_buf(),
            line: 0,
            table: "eigenvectors".into(),
            message,
        };
        let origin = caero.p1;
        let hinge_x = basic
            .get(&hinge.grid)
            .map(|p| p[0] - origin[0])
            .ok_or_else(|| {
                ctx.absent(
                    "GRID",
                    format!("hinge grid {} is not in the deck", hinge.grid),
                )
            })?;
        let zeta = damping_ratio
            .or(deck_damping)
            .unwrap_or(default_damping_ratio);
        let partition = HingePartition::new(&file, hinge, zeta).map_err(bad)?;
        let root_rotation = match root {
            Some(r) => partition.rotation_at(&file, r).map_err(bad)?,
            None => {
                notes.push(format!(
                    "no fin-root grid: the fin root turns with grid {} (a rigid shaft between the transmission output and the fin)",
                    hinge.grid
                ));
                vec![0.0; partition.n() - 1]
            }
        };
        let mut points = Vec::with_capacity(grids.len());
        let mut shapes = Vec::with_capacity(grids.len());
        for (k, &id) in grids.iter().enumerate() {
            let p = basic.get(&id).ok_or_else(|| {
                ctx.at(
                    &spline.card,
                    format!("grid {id} of SET1 {} is not in the deck", set.id),
                )
            })?;
            let phi = file.shapes.get(&id).ok_or_else(|| {
                bad(format!(
                    "spline grid {id} (SET1 {}) is not in the modes",
                    set.id
                ))
            })?;
            let column = |c: usize| partition.shape(phi, c);
            points.push(GridPoint {
                id: k + 1,
                x: p[0] - origin[0],
                y: p[1] - origin[1],
                z: p[2] - origin[2],
            });
            shapes.push(GridShape {
                grid: k + 1,
                w: column(2),
                dw_dx: column(4).iter().map(|r| -r).collect(),
                dw_dy: column(3),
            });
        }
        let n = partition.n();
        let mode_names = std::iter::once(format!(
            "hinge (grid {} component {})",
            hinge.grid, hinge.component
        ))
        .chain(
            partition
                .elastic
                .iter()
                .map(|&j| format!("Nastran mode {}", j + 1)),
        )
        .collect();
        let rows = |m: &Mat<f64>| -> Vec<Vec<f64>> {
            (0..n)
                .map(|i| (0..n).map(|j| m[(i, j)]).collect())
                .collect()
        };
        let modal = ModalModelFile {
            schema: SCHEMA.into(),
            grids: points,
            elements: Vec::new(),
            hinge_x,
            hinge_mode: 0,
            mode_names,
            elastic_frequencies_hz: partition.held_frequencies_hz().map_err(bad)?,
            mass: rows(&partition.mass),
            stiffness: rows(&partition.stiffness),
            damping: rows(&partition.damping),
            shapes,
            root_rotation,
            total_mass: 0.0,
        };
        let mut ignored = bulk.ignored.clone();
        if !not_assembled.is_empty() {
            ignored.push(format!(
                "not assembled (the modes of {} stand in for them): {}",
                modes
                    .file_name()
                    .map_or(modes.display(), |f| Path::new(f).display()),
                not_assembled.join(", ")
            ));
        }
        notes.push(format!(
            "modal damping ratio {zeta} on each of the file's {} hinge-free elastic modes (Nastran's modal damping on Nastran's modes; the same ratio on asefin's hinge-held modes is another damping matrix)",
            partition.n() - 1
        ));
        Ok(Self {
            file: bdf.to_path_buf(),
            modes_file: modes.to_path_buf(),
            modal,
            aero: panel,
            flutter,
            damping_ratio: deck_damping,
            damping_flown: zeta,
            ignored,
            notes,
        })
    }
}

/// The change of coordinates of the module docs: the mass-normalized file modes to (θ, η_j).
struct HingePartition {
    /// File indices of the elastic modes, in file order.
    elastic: Vec<usize>,
    /// 1/√(generalized mass) of each file mode.
    scale: Vec<f64>,
    /// T (file modes × asefin coordinates).
    t: Mat<f64>,
    mass: Mat<f64>,
    stiffness: Mat<f64>,
    damping: Mat<f64>,
}

impl HingePartition {
    fn new(file: &NastranModes, hinge: HingeDof, zeta: f64) -> std::result::Result<Self, String> {
        let n = file.eigenvalues.len();
        if n < 2 {
            return Err(format!(
                "{n} mode(s): the hinge mode and at least one elastic mode are needed"
            ));
        }
        if !(4..=6).contains(&hinge.component) {
            return Err(format!(
                "hinge component {}: expected a rotation, 4 to 6 (about x, y or z)",
                hinge.component
            ));
        }
        let scale: Vec<f64> = match &file.generalized_masses {
            Some(gm) => gm.iter().map(|m| 1.0 / m.sqrt()).collect(),
            None => vec![1.0; n],
        };
        let h: Vec<f64> = (0..n)
            .map(|j| {
                file.shapes
                    .get(&hinge.grid)
                    .map(|v| v[j][usize::from(hinge.component) - 1] * scale[j])
                    .ok_or_else(|| format!("hinge grid {} is not in the modes", hinge.grid))
            })
            .collect::<std::result::Result<_, _>>()?;
        let rigid = (0..n)
            .min_by(|&a, &b| {
                file.eigenvalues[a]
                    .abs()
                    .total_cmp(&file.eigenvalues[b].abs())
            })
            .unwrap_or(0);
        let next = (0..n)
            .filter(|&j| j != rigid)
            .map(|j| file.eigenvalues[j].abs())
            .fold(f64::INFINITY, f64::min);
        let largest = h.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        if file.eigenvalues[rigid].abs() > 1e-6 * next || h[rigid].abs() <= 1e-9 * largest {
            return Err(format!(
                "no rigid rotation about the hinge among the modes (the lowest, mode {}, at {:.4} Hz, turns grid {} component {} by {:.3e}): run SOL 103 with that component free (no SPC on it), so that the lowest mode turns the whole fin about the hinge at 0 Hz",
                rigid + 1,
                file.eigenvalues[rigid].abs().sqrt() / (2.0 * std::f64::consts::PI),
                hinge.grid,
                hinge.component,
                h[rigid]
            ));
        }
        let elastic: Vec<usize> = (0..n).filter(|&j| j != rigid).collect();
        let mut t = Mat::<f64>::zeros(n, n);
        t[(rigid, 0)] = 1.0 / h[rigid];
        for (k, &j) in elastic.iter().enumerate() {
            t[(rigid, k + 1)] = -h[j] / h[rigid];
            t[(j, k + 1)] = 1.0;
        }
        let congruence = |d: &dyn Fn(usize) -> f64| {
            Mat::from_fn(n, n, |a, b| {
                (0..n).map(|i| t[(i, a)] * d(i) * t[(i, b)]).sum()
            })
        };
        let omega = |i: usize| {
            if i == rigid {
                0.0
            } else {
                file.eigenvalues[i].max(0.0).sqrt()
            }
        };
        let mass = congruence(&|_| 1.0);
        let stiffness = congruence(&|i| omega(i) * omega(i));
        let damping = congruence(&|i| 2.0 * zeta * omega(i));
        Ok(Self {
            elastic,
            scale,
            t,
            mass,
            stiffness,
            damping,
        })
    }

    /// Number of coordinates (the hinge and the elastic ones).
    fn n(&self) -> usize {
        self.t.ncols()
    }

    /// Component `c` (0-based: T1 … R3) of every asefin coordinate's shape at a grid whose
    /// file shapes are `phi`.
    fn shape(&self, phi: &[[f64; 6]], c: usize) -> Vec<f64> {
        (0..self.n())
            .map(|a| {
                (0..phi.len())
                    .map(|i| self.t[(i, a)] * phi[i][c] * self.scale[i])
                    .sum()
            })
            .collect()
    }

    /// The rotation `at` of each elastic coordinate (the fin root's rotation per modal unit).
    fn rotation_at(
        &self,
        file: &NastranModes,
        at: HingeDof,
    ) -> std::result::Result<Vec<f64>, String> {
        if !(4..=6).contains(&at.component) {
            return Err(format!(
                "fin-root component {}: expected a rotation, 4 to 6",
                at.component
            ));
        }
        let phi = file
            .shapes
            .get(&at.grid)
            .ok_or_else(|| format!("fin-root grid {} is not in the modes", at.grid))?;
        Ok(self.shape(phi, usize::from(at.component) - 1)[1..].to_vec())
    }

    /// Natural frequencies of the hinge-held elastic coordinates \[Hz\].
    fn held_frequencies_hz(&self) -> std::result::Result<Vec<f64>, String> {
        let n = self.n();
        let block = |m: &Mat<f64>| Mat::from_fn(n - 1, n - 1, |i, j| m[(i + 1, j + 1)]);
        let e = asefin_core::linalg::symmetric_generalized_eigen(
            block(&self.stiffness).as_ref(),
            block(&self.mass).as_ref(),
        )
        .map_err(|e| format!("the hinge-held modes: {e}"))?;
        Ok(e.eigenvalues
            .iter()
            .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect())
    }
}
