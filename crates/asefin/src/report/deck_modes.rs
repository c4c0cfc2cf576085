//! `asefin modes DECK.bdf`: the normal modes of a Nastran deck's general structure
//! (`asefin_nastran::structure`), as a table in the f06's REAL EIGENVALUES columns and as JSON.

use asefin_modal::GridModes;
use serde::Serialize;
use std::fmt::Write as _;

/// `asefin modes DECK.bdf --json`.
#[derive(Debug, Clone, Serialize)]
pub struct DeckModesReport {
    /// The deck read.
    pub file: String,
    /// What was solved: `general structure (bulk data)`.
    pub structure: String,
    /// Number of GRIDs.
    pub grids: usize,
    /// The modes, lowest first.
    pub modes: Vec<DeckMode>,
    /// Modes whose ω² is zero to rounding (rigid-body motions).
    pub rigid_body_modes: usize,
    /// Notes on how the deck was read (mass kind, PARAMs).
    pub notes: Vec<String>,
    /// Cards and PARAMs read and ignored (they do not change the answer).
    pub ignored: Vec<String>,
}

/// One mode of [`DeckModesReport`], in the f06's units (the deck's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DeckMode {
    /// Mode number (1-based).
    pub mode: usize,
    /// Eigenvalue ω² \[rad²/s²\].
    pub eigenvalue: f64,
    /// Circular frequency ω = √max(ω², 0) \[rad/s\].
    pub radians: f64,
    /// Frequency f = ω / 2π \[Hz\].
    pub cycles: f64,
    /// Generalized mass φᵀ M φ (mass normalization: 1).
    pub generalized_mass: f64,
    /// Whether ω² is zero to rounding (a rigid-body motion).
    pub rigid_body: bool,
}

/// Relative size of ω² (against the largest found) below which a mode is rigid-body.
const RIGID_BODY_TOLERANCE: f64 = 1e-9;

impl DeckModesReport {
    /// The report of `modes` of the deck `file` with `grids` GRIDs.
    pub fn new(file: &str, grids: usize, modes: &GridModes) -> Self {
        let rigid = modes.rigid_body_count(RIGID_BODY_TOLERANCE);
        let hz = modes.frequencies_hz();
        let list = modes
            .eigenvalues
            .iter()
            .zip(&hz)
            .enumerate()
            .map(|(i, (&eigenvalue, &cycles))| DeckMode {
                mode: i + 1,
                eigenvalue,
                radians: eigenvalue.max(0.0).sqrt(),
                cycles,
                generalized_mass: 1.0,
                rigid_body: i < rigid,
            })
            .collect();
        Self {
            file: file.to_string(),
            structure: "general structure (bulk data)".into(),
            grids,
            modes: list,
            rigid_body_modes: rigid,
            notes: Vec::new(),
            ignored: Vec::new(),
        }
    }

    /// The terminal table.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{}: {} of {} grids, normal modes",
            self.file, self.structure, self.grids
        );
        let _ = writeln!(
            s,
            "{:>5} {:>15} {:>15} {:>15} {:>12}",
            "mode", "eigenvalue", "radians", "cycles", "gen. mass"
        );
        // The f06's number format (seven digits, two-digit exponent).
        let e = |x: f64, width: usize| asefin_nastran::fortran_e(x, 6, width);
        for m in &self.modes {
            let _ = writeln!(
                s,
                "{:>5} {} {} {} {}{}",
                m.mode,
                e(m.eigenvalue, 15),
                e(m.radians, 15),
                e(m.cycles, 15),
                e(m.generalized_mass, 12),
                if m.rigid_body { "  rigid body" } else { "" }
            );
        }
        for n in &self.notes {
            let _ = writeln!(s, "note: {n}");
        }
        s
    }
}
