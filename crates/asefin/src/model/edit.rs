//! A model with one numeric key changed: the model of a study point (and of a design loop),
//! checked like the file itself and located in the user's file.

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
        if (self.deck.is_some() || self.external_modes.is_some())
            && super::DECK_SECTIONS.contains(&top)
        {
            return Err(not_a_key(
                "the structure comes from the [structure] deck: change the deck instead",
            ));
        }
        if (self.deck.is_some() || self.external_modes.is_some()) && top == "structure" {
            // The deck was read with these keys (shaft inertia, hinge element, mass option):
            // an edit here would leave the fin built from the old values.
            return Err(not_a_key(
                "[structure] keys are applied when the deck is read: change them in the model file",
            ));
        }
        let mut json = serde_json::to_value(self).map_err(|e| not_a_key(&e.to_string()))?;
        let slot = key_slot(&mut json, key, &not_a_key)?;
        let (section, field) = key.rsplit_once('.').unwrap_or(("", key));
        *slot = if slot.is_u64() || slot.is_i64() {
            if !(value.is_finite() && value.fract() == 0.0 && value >= 0.0) {
                return Err(self.invalid(section, field, value, "expected a whole number"));
            }
            serde_json::json!(value as u64)
        } else if slot.is_null() && value.is_finite() && value.fract() == 0.0 && value.abs() < 1e15
        {
            // An absent key of unknown type: a whole number reads as an integer or a float.
            serde_json::json!(value as i64)
        } else if slot.is_number() || slot.is_null() {
            serde_json::json!(value)
        } else {
            return Err(not_a_key("it is not a number"));
        };
        strip_nulls(&mut json);
        let mut model: ModelFile = serde_json::from_value(json).map_err(|e| {
            self.invalid(
                section,
                field,
                value,
                &format!("expected a value of this key's type ({e})"),
            )
        })?;
        model.file_name = self.file_name.clone();
        model.base_dir = self.base_dir.clone();
        model.source = self.source.clone();
        model.deck = self.deck.clone();
        model.external_modes = self.external_modes.clone();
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
        let mut json = serde_json::to_value(self).map_err(|e| not_a_key(&e.to_string()))?;
        key_slot(&mut json, key, &not_a_key)?
            .as_f64()
            .ok_or_else(|| not_a_key("it has no numeric value"))
    }
}

/// The member of the serialized model `json` that the dotted key `key` names (`name[i]` for an
/// array entry), or the error `not_a_key` makes of what is wrong.
fn key_slot<'a>(
    json: &'a mut serde_json::Value,
    key: &str,
    not_a_key: &dyn Fn(&str) -> ModelError,
) -> Result<&'a mut serde_json::Value, ModelError> {
    let mut slot = json;
    for part in key.split('.') {
        // `name[i]` selects entry i of an array (`point_masses[1].mass`).
        let (name, index) = match part.split_once('[') {
            Some((name, rest)) => {
                let index = rest
                    .strip_suffix(']')
                    .and_then(|i| i.parse::<usize>().ok())
                    .ok_or_else(|| not_a_key(&format!("`{part}` is not name[index]")))?;
                (name, Some(index))
            }
            None => (part, None),
        };
        slot = match slot {
            serde_json::Value::Object(map) => map
                .get_mut(name)
                .ok_or_else(|| not_a_key(&format!("no `{name}` here")))?,
            serde_json::Value::Null => {
                return Err(not_a_key("its section is absent from the model file"));
            }
            _ => return Err(not_a_key(&format!("`{part}` is inside a value"))),
        };
        if let Some(i) = index {
            let len = slot.as_array().map_or(0, Vec::len);
            slot = slot
                .get_mut(i)
                .ok_or_else(|| not_a_key(&format!("`{name}` has {len} entries, no [{i}]")))?;
        }
    }
    Ok(slot)
}

/// Removes `null` members (absent optional keys) of a serialized model: before deserializing
/// the edited model, and for a model's JSON that is itself a valid model (the Python
/// package's `Model.to_dict`).
pub fn strip_nulls(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(map) => {
            map.retain(|_, x| !x.is_null());
            map.values_mut().for_each(strip_nulls);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_nulls),
        _ => {}
    }
}
