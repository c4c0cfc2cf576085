//! The keys of a generalized-matrix model: modes and aerodynamics read from Nastran's matrices
//! (`[modes] source = "op4"` or `"f06"`, `[aero] source = "op4"`), no geometry. This module
//! checks that the keys fit together (before any file is read); asefin-nastran's
//! [`asefin_nastran::generalized`] reads the matrices and builds the modal model and the GAF table.
//!
//! ```toml
//! [modes]
//! source = "op4"           # or "f06": diagonal M, K of a REAL EIGENVALUES table
//! path = "fin.op4"         # relative to the model file
//! mass = "MHH"
//! stiffness = "KHH"
//! damping = "BHH"          # optional (absent: no structural damping)
//! hinge_mode = 1           # optional, 1-based; absent: a pure flutter model
//!
//! [aero]
//! source = "op4"
//! path = "fin.op4"
//! matrix = "QHH"           # Q/q, one matrix per (Mach, k) pair
//! machs = [0.0, 0.5]       # with reduced_frequencies: MKAERO1 order; or mkaero_bdf = "fin.bdf"
//! reduced_frequencies = [0.0, 0.1, 0.5]
//! mach = 0.5               # the Mach number used, one of the table's
//! reference_semichord = 0.08
//! ```

use super::{ModelError, ModelFile, Source};

impl ModelFile {
    /// Whether the modes are Nastran's generalized matrices (`[modes] source = "op4"` or
    /// `"f06"`): no geometry, no mode shapes, the `[fin]` planform a placeholder.
    ///
    /// ```
    /// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
    ///     .join("tests/data/generalized/reference-fin-op4.toml");
    /// let pipeline = asefin::Pipeline::from_path(&path).unwrap();
    /// assert!(pipeline.model().is_generalized());
    /// let modal = pipeline.modal().unwrap(); // MHH, KHH, BHH of the OP4 file
    /// assert_eq!(modal.mode_names()[0], "hinge (mode 1)");
    /// assert_eq!(pipeline.gaf().unwrap().reduced_frequencies.len(), 13); // QHH at Mach 0.75
    /// ```
    pub fn is_generalized(&self) -> bool {
        self.modes.source.is_nastran()
    }

    /// The checks of the generalized-matrix keys of `[modes]` and `[aero]` (module docs).
    pub(super) fn validate_generalized(&self) -> Result<(), ModelError> {
        let m = &self.modes;
        let op4_keys = [
            ("mass", m.mass.is_some()),
            ("stiffness", m.stiffness.is_some()),
            ("damping", m.damping.is_some()),
        ];
        let only = |section: &str, key: &str, sources: &str| {
            self.invalid(
                section,
                key,
                "(given)",
                &format!("this key applies to source = {sources} only: remove it"),
            )
        };
        if m.source != Source::Op4
            && let Some((key, _)) = op4_keys.iter().find(|k| k.1)
        {
            return Err(only("modes", key, "\"op4\""));
        }
        if !m.source.is_nastran() && m.hinge_mode.is_some() {
            return Err(only("modes", "hinge_mode", "\"op4\" or \"f06\""));
        }
        if m.source != Source::F06 && m.f06_table.is_some() {
            return Err(only("modes", "f06_table", "\"f06\""));
        }
        if let Some(a) = &self.aero {
            for (key, given) in [
                ("matrix", a.matrix.is_some()),
                ("machs", a.machs.is_some()),
                ("mkaero_bdf", a.mkaero_bdf.is_some()),
            ] {
                if given && a.source != Source::Op4 {
                    return Err(only("aero", key, "\"op4\""));
                }
            }
            if a.source == Source::F06 {
                return Err(self.invalid(
                    "aero",
                    "source",
                    "f06",
                    "expected \"compute\", \"file\" or \"op4\" (an f06 listing holds no GAF matrices)",
                ));
            }
            if a.source == Source::Op4 {
                self.validate_op4_aero(a)?;
            }
        }
        if !m.source.is_nastran() {
            return Ok(());
        }
        let source = m.source.name();
        if m.path.is_none() {
            return Err(self.invalid(
                "modes",
                "path",
                "(absent)",
                &format!("expected the {source} file (relative to the model file)"),
            ));
        }
        if m.source == Source::Op4 {
            for (key, given) in &op4_keys[..2] {
                if !given {
                    return Err(self.invalid(
                        "modes",
                        key,
                        "(absent)",
                        "expected the name of the matrix in the OP4 file (e.g. \"MHH\", \"KHH\")",
                    ));
                }
            }
        }
        if m.hinge_mode == Some(0) {
            return Err(self.invalid(
                "modes",
                "hinge_mode",
                0,
                "expected a 1-based mode number (column of the matrices)",
            ));
        }
        if self.source().key_position("modes.damping_ratio").is_some() {
            return Err(self.invalid(
                "modes",
                "damping_ratio",
                m.damping_ratio,
                "imported generalized matrices carry their own damping: remove damping_ratio (source = \"op4\" takes damping = \"BHH\")",
            ));
        }
        if let Some(a) = &self.aero
            && a.source == Source::Compute
        {
            return Err(self.invalid(
                "aero",
                "source",
                "compute",
                &format!(
                    "expected \"op4\" or \"file\": modes from source = \"{source}\" have no mode shapes to compute aerodynamics on"
                ),
            ));
        }
        if m.hinge_mode.is_none() {
            for (section, given) in [
                ("actuator", self.actuator.is_some()),
                ("controller", self.controller.is_some()),
                ("nonlinearities", self.nonlinearities.is_some()),
            ] {
                if given {
                    return Err(self.invalid(
                        section,
                        "",
                        format!("[{section}]"),
                        "a generalized-matrix model without [modes] hinge_mode is a pure flutter model: it has no hinge for an actuator (name the hinge mode, or remove this section)",
                    ));
                }
            }
        }
        Ok(())
    }

    /// `[aero] source = "op4"`: the file, the matrix name, the reference semichord and one
    /// (Mach, k) layout.
    fn validate_op4_aero(&self, a: &super::AeroSection) -> Result<(), ModelError> {
        for (key, given, what) in [
            (
                "path",
                a.path.is_some(),
                "the OP4 file (relative to the model file)",
            ),
            (
                "matrix",
                a.matrix.is_some(),
                "the name of the GAF matrices in the OP4 file (e.g. \"QHH\")",
            ),
            (
                "reference_semichord",
                a.reference_semichord.is_some(),
                "the reference semichord b of the table's k = ωb/U, in the matrices' length unit (Nastran's REFC/2)",
            ),
        ] {
            if !given {
                return Err(self.invalid("aero", key, "(absent)", &format!("expected {what}")));
            }
        }
        let ks_given = self
            .source()
            .key_position("aero.reduced_frequencies")
            .is_some();
        match (&a.machs, &a.mkaero_bdf) {
            (Some(_), Some(_)) => Err(self.invalid(
                "aero",
                "mkaero_bdf",
                "(given with machs)",
                "expected either machs with reduced_frequencies or mkaero_bdf, not both",
            )),
            (None, None) => Err(self.invalid(
                "aero",
                "machs",
                "(absent)",
                "expected the (Mach, k) layout of the OP4 matrices: machs and reduced_frequencies (MKAERO1 order), or mkaero_bdf",
            )),
            (Some(machs), None) => {
                if !ks_given {
                    return Err(self.invalid(
                        "aero",
                        "reduced_frequencies",
                        "(absent)",
                        "expected the k list of the OP4's MKAERO1 layout (with machs)",
                    ));
                }
                if machs.is_empty() {
                    return Err(self.invalid("aero", "machs", "[]", "expected at least one Mach number"));
                }
                if let Some(bad) = machs.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
                    return Err(self.invalid("aero", "machs", bad, "expected Mach numbers >= 0"));
                }
                Ok(())
            }
            (None, Some(_)) if ks_given => Err(self.invalid(
                "aero",
                "reduced_frequencies",
                "(given with mkaero_bdf)",
                "the deck's MKAERO cards give the reduced frequencies: remove this key",
            )),
            (None, Some(_)) => Ok(()),
        }
    }
}
