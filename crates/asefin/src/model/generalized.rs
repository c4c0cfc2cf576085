//! The keys of a generalized-matrix model: modes and aerodynamics read from Nastran's matrices
//! (`[modes] source = "op4"` or `"f06"`, `[aero] source = "op4"`), no geometry. This module
//! gathers what else the file gives (`GivenKeys`) for asefin-nastran's
//! [`asefin_nastran::generalized::check_keys`], which checks that the keys fit together before
//! any file is read, and locates its refusal; asefin-nastran's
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

use super::{ModelError, ModelFile};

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
        self.structure_model == super::Structure::Generalized
    }

    /// The checks of the generalized-matrix keys of `[modes]` and `[aero]`
    /// ([`asefin_nastran::generalized::check_keys`]), located at the key.
    pub(super) fn validate_generalized(&self) -> Result<(), ModelError> {
        let given = asefin_nastran::generalized::GivenKeys {
            damping_ratio: self.source().key_position("modes.damping_ratio").is_some(),
            reduced_frequencies: self
                .source()
                .key_position("aero.reduced_frequencies")
                .is_some(),
            loop_sections: [
                ("actuator", self.actuator.is_some()),
                ("controller", self.controller.is_some()),
                ("nonlinearities", self.nonlinearities.is_some()),
            ],
        };
        asefin_nastran::generalized::check_keys(&self.modes, self.aero.as_ref(), &given)
            .map_err(|p| self.located(p))
    }
}
