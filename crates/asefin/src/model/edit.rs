//! A model with one numeric key changed: the model of a study point (and of a design loop),
//! checked like the file itself and located in the user's file.

use super::keys::{self, NumericKeys};
use super::{ModelError, ModelFile};

impl ModelFile {
    /// This model with the numeric key `key` (`"section.key"`, e.g.
    /// `"shaft.torsional_stiffness"`, an array entry `"point_masses[1].mass"`, or a key absent
    /// from the file but defined by the schema) set to `value`, checked again. Errors are located in the user's model file (the line of
    /// the key when the file gives it) and name the key and the new value.
    ///
    /// # Errors
    /// [`ModelError::Syntax`] when `key` is not a numeric key of the model, and every error of
    /// the checks ([`ModelError::Invalid`]) for the new value.
    ///
    /// ```
    /// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
    ///     .join("../../fixtures/reference-fin.toml");
    /// let model = asefin::model::ModelFile::from_path(&path).unwrap();
    /// let stiffer = model.with_value("shaft.torsional_stiffness", 400.0).unwrap();
    /// assert_eq!(stiffer.shaft.unwrap().torsional_stiffness, 400.0);
    /// let e = model.with_value("point_masses[0].mass", 1.0).unwrap_err().to_string();
    /// assert!(e.contains("`point_masses` has 0 entries"), "{e}");
    /// let e = model.with_value("fin.thickness", -1e-3).unwrap_err().to_string();
    /// assert!(e.contains("fin.thickness: got -0.001"), "{e}");
    /// ```
    pub fn with_value(&self, key: &str, value: f64) -> Result<ModelFile, ModelError> {
        let not_a_key = |why: &str| ModelError::Syntax {
            path: self.file_name.clone(),
            key: Some(key.to_string()),
            message: format!(
                "not a numeric key of the model ({why}; expected \"section.key\" of a number, e.g. \"shaft.torsional_stiffness\")"
            ),
            line: None,
            column: None,
        };
        let top = key.split(['.', '[']).next().unwrap_or(key);
        let deck = self.structure_model.is_deck();
        if deck && super::DECK_SECTIONS.contains(&top) {
            return Err(not_a_key(
                "the structure comes from the [structure] deck: change the deck instead",
            ));
        }
        if deck && top == "structure" {
            // The deck was read with these keys (shaft inertia, hinge element, mass option):
            // an edit here would leave the fin built from the old values.
            return Err(not_a_key(
                "[structure] keys are applied when the deck is read: change them in the model file",
            ));
        }
        let steps = keys::steps(key).map_err(|why| not_a_key(&why))?;
        let (section, field) = key.rsplit_once('.').unwrap_or(("", key));
        let mut model = self.clone();
        model
            .member("", &steps)
            .map_err(|why| not_a_key(&why))?
            .set(value)
            .map_err(|expected| self.invalid(section, field, value, expected))?;
        model.validate()?;
        model.warnings = model.plausibility_warnings();
        model.warnings.extend(model.deck_warnings());
        Ok(model)
    }

    /// The value of the numeric key `key` (as [`ModelFile::with_value`] names keys); absent
    /// optional keys have no value.
    ///
    /// # Errors
    /// [`ModelError::Syntax`] when `key` is not a numeric key given (or defaulted) in the model.
    ///
    /// ```
    /// let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
    ///     .join("../../fixtures/reference-fin.toml");
    /// let model = asefin::model::ModelFile::from_path(&path).unwrap();
    /// let k = model.value_of("shaft.torsional_stiffness").unwrap();
    /// assert_eq!(model.with_value("shaft.torsional_stiffness", k).unwrap().value_of("shaft.torsional_stiffness").unwrap(), k);
    /// ```
    pub fn value_of(&self, key: &str) -> Result<f64, ModelError> {
        let not_a_key = |why: &str| ModelError::Syntax {
            path: self.file_name.clone(),
            key: Some(key.to_string()),
            message: format!("not a numeric key of the model ({why})"),
            line: None,
            column: None,
        };
        let steps = keys::steps(key).map_err(|why| not_a_key(&why))?;
        // The walk takes the model mutably (one walk for reading and writing): a copy of the
        // sections, not of the deck (behind an Arc).
        self.clone()
            .member("", &steps)
            .map_err(|why| not_a_key(&why))?
            .value()
            .ok_or_else(|| not_a_key("it has no value: the key is absent from the model file"))
    }
}
