//! Where a model ingredient comes from: computed by asefin, or read from a file of asefin's
//! JSON or of Nastran's matrices. The model file's `source` key of `[modes]`, `[aero]` and
//! `[[envelope.methods]]` (`"compute"`, `"file"`, `"op4"`, `"f06"`); each section says which of
//! them it accepts.
//!
//! ```
//! use asefin_core::Source;
//! assert_eq!(Source::default(), Source::Compute);
//! assert_eq!(Source::Op4.name(), "op4");
//! assert!(Source::F06.is_nastran() && !Source::File.is_nastran());
//! ```

use serde::{Deserialize, Serialize};

/// Where a model ingredient comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Source {
    /// Computed by asefin (finite elements for modes, doublet lattice for GAFs).
    #[default]
    Compute,
    /// Read from a JSON file (`path`).
    File,
    /// Read from a Nastran OUTPUT4 file (`path`): the generalized matrices MHH, KHH, BHH of
    /// `[modes]`, the QHH of `[aero]` (a generalized-matrix model, docs/nastran.md).
    Op4,
    /// `[modes]` only: the generalized masses and stiffnesses of an f06 listing's REAL
    /// EIGENVALUES table (`path`; diagonal M and K).
    F06,
}

impl Source {
    /// The model-file spelling (`"compute"`, `"file"`, `"op4"`, `"f06"`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Compute => "compute",
            Self::File => "file",
            Self::Op4 => "op4",
            Self::F06 => "f06",
        }
    }

    /// Whether the ingredient is read from Nastran's matrices (`op4` or `f06`): no geometry,
    /// no mode shapes.
    pub fn is_nastran(self) -> bool {
        matches!(self, Self::Op4 | Self::F06)
    }
}
