//! The error type of asefin-nastran: a reader's error names the file and the line (1-based)
//! of the bad input, and the matrix or card it belongs to; a deck's solution refuses what it
//! does not do naming the file, and carries the doublet lattice's and the analysis' errors.

use std::path::PathBuf;
use thiserror::Error;

/// Errors reading Nastran files (OP4, f06, bulk data) and solving a deck as it is.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum NastranError {
    /// The file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// A malformed or inconsistent record of an OP4 file.
    #[error("{}:{line}: OP4 matrix `{matrix}`: {message}", file.display())]
    Op4 {
        /// The file (or the name given to a parsed string).
        file: PathBuf,
        /// 1-based line of the record.
        line: usize,
        /// The matrix being read (empty before its header).
        matrix: String,
        /// What is wrong.
        message: String,
    },
    /// A malformed row or a missing table of an f06 listing.
    #[error("{}:{line}: f06 {table}: {message}", file.display())]
    F06 {
        /// The file.
        file: PathBuf,
        /// 1-based line (0 when the table is missing altogether).
        line: usize,
        /// The table being read (`REAL EIGENVALUES`, `FLUTTER SUMMARY`).
        table: String,
        /// What is wrong.
        message: String,
    },
    /// A modal solution (punch or f06 file) that cannot serve as the modes asked of it.
    #[error("{}: the modes: {message}", file.display())]
    Modes {
        /// The punch or f06 file.
        file: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A malformed bulk-data card, or one the reader needs but cannot find.
    #[error("{}:{line}: card {card}: {message}", file.display())]
    Card {
        /// The file.
        file: PathBuf,
        /// 1-based line of the card's first line (0 when the card is missing).
        line: usize,
        /// The card name and id, e.g. `FLFACT 3`.
        card: String,
        /// What is wrong.
        message: String,
    },
    /// A reading option (a `[structure]` key of the model file: `hinge_spring`, `hinge_grid`,
    /// `shaft_inertia`) that the deck contradicts; the model file locates it at that key.
    #[error("{}: {message}", file.display())]
    Option {
        /// The deck's file.
        file: PathBuf,
        /// The option's key in `[structure]`.
        key: &'static str,
        /// What is wrong.
        message: String,
    },
    /// What a deck asks of its solution that asefin does not do, or a subcase that selects
    /// what the bulk data lacks (the message names the file).
    #[error("{0}")]
    Solution(String),
    /// The doublet lattice of a deck's panels failed.
    #[error(transparent)]
    Aero(#[from] asefin_aero::AeroError),
    /// A flutter analysis of a deck failed.
    #[error(transparent)]
    Analysis(#[from] asefin_analysis::AnalysisError),
    /// A key of the model file that names what the Nastran file does not hold (a matrix
    /// name, a mode number, a Mach number), located by the model file's reader.
    #[error(transparent)]
    Input(#[from] asefin_core::KeyProblem),
    /// The generalized matrices do not make a modal model.
    #[error(transparent)]
    Modal(#[from] asefin_modal::ModalError),
}

/// Result with [`NastranError`].
pub type Result<T> = std::result::Result<T, NastranError>;

/// Reads a text file, mapping the error to [`NastranError::Io`].
pub(crate) fn read_text(path: &std::path::Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|source| NastranError::Io {
        path: path.to_path_buf(),
        source,
    })
}
