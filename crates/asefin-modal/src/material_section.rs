//! The model file's `[material]`, `[laminae.NAME]` and `[[plies]]`: what the plate is made of,
//! turned into a [`PlateLaw`] ([`plate_law`]), each bad value named by its key
//! ([`KeyProblem`]: `material.e1`, `laminae.t300.nu12`, `plies[2].angle_deg`,
//! `plies[1].lamina`; docs/theory.md, "Orthotropic plates and laminates").
//!
//! Three forms, exactly one per model:
//! - isotropic `[material]`: `youngs_modulus`, `poisson`, `density`;
//! - orthotropic `[material]` (Nastran MAT8): `e1`, `e2`, `g12`, `nu12`, `density`,
//!   `angle_deg` (the 1-axis from the fin's x axis, positive towards +y; absent = 0), optional
//!   `g13`, `g23` (absent = `g12`); one homogeneous plate of `[fin] thickness`;
//! - a laminate (Nastran PCOMP): named `[laminae.NAME]` (the MAT8 keys) and `[[plies]]`
//!   (`lamina`, `thickness`, `angle_deg`) bottom to top, and no `[material]`; the plate's
//!   thickness is the plies' sum.
//!
//! ```
//! use asefin_modal::PlateLaw;
//! use asefin_modal::material_section::{MaterialSection, plate_law};
//! let aluminium: MaterialSection = asefin_modal::Material {
//!     youngs_modulus: 7.0e10, poisson: 0.33, density: 2800.0, rigid: false,
//! }.into();
//! let law = plate_law(Some(&aluminium), &Default::default(), &[]).unwrap();
//! assert!(matches!(law, Some(PlateLaw::Isotropic(_))));
//! // One orthotropic key in an isotropic [material]: refused, naming the key.
//! let mixed = MaterialSection { e1: Some(1.35e11), ..aluminium };
//! let problem = plate_law(Some(&mixed), &Default::default(), &[]).unwrap_err();
//! assert_eq!((problem.section.as_str(), problem.key.as_str()), ("material", "e1"));
//! ```

use crate::{Lamina, Laminate, ModalError, PlateLaw, Ply};
use asefin_core::KeyProblem;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// `[material]`: an isotropic material (`youngs_modulus`, `poisson`) or an orthotropic lamina
/// (`e1`, `e2`, `g12`, `nu12`, `angle_deg`, `g13`, `g23`), with `density` and `rigid`. A study
/// can set an absent key (e.g. `material.angle_deg`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSection {
    /// Young's modulus E \[Pa\] (isotropic).
    #[serde(default)]
    pub youngs_modulus: Option<f64>,
    /// Poisson ratio ν [-] (isotropic; −1 < ν < 0.5).
    #[serde(default)]
    pub poisson: Option<f64>,
    /// Density ρ [kg/m³].
    pub density: f64,
    /// A rigid plate (no elastic plate modes; mass and inertia kept) on the shaft springs.
    #[serde(default)]
    pub rigid: bool,
    /// Young's modulus along the 1-axis E1 \[Pa\] (orthotropic).
    #[serde(default)]
    pub e1: Option<f64>,
    /// Young's modulus along the 2-axis E2 \[Pa\] (orthotropic).
    #[serde(default)]
    pub e2: Option<f64>,
    /// In-plane shear modulus G12 \[Pa\] (orthotropic).
    #[serde(default)]
    pub g12: Option<f64>,
    /// Major Poisson ratio ν12 [-] (orthotropic).
    #[serde(default)]
    pub nu12: Option<f64>,
    /// Transverse shear modulus G13 \[Pa\] (orthotropic; absent = G12).
    #[serde(default)]
    pub g13: Option<f64>,
    /// Transverse shear modulus G23 \[Pa\] (orthotropic; absent = G12).
    #[serde(default)]
    pub g23: Option<f64>,
    /// Angle of the 1-axis from the fin's x axis, positive towards +y \[deg\] (orthotropic;
    /// absent = 0).
    #[serde(default)]
    pub angle_deg: Option<f64>,
}

impl From<crate::Material> for MaterialSection {
    fn from(m: crate::Material) -> Self {
        Self {
            youngs_modulus: Some(m.youngs_modulus),
            poisson: Some(m.poisson),
            density: m.density,
            rigid: m.rigid,
            e1: None,
            e2: None,
            g12: None,
            nu12: None,
            g13: None,
            g23: None,
            angle_deg: None,
        }
    }
}

/// What the plate of `material`, `laminae` and `plies` is made of (`None`: neither
/// `[material]` nor `[[plies]]`), checked (module docs).
///
/// # Errors
/// The first bad key, with its value and what is expected.
pub fn plate_law(
    material: Option<&MaterialSection>,
    laminae: &BTreeMap<String, Lamina>,
    plies: &[Ply],
) -> Result<Option<PlateLaw>, KeyProblem> {
    if !plies.is_empty() {
        if material.is_some() {
            return Err(KeyProblem::new(
                "",
                "material",
                "[material]",
                "a laminate ([[plies]]) takes its materials from [laminae]: give either [material] or [laminae] with [[plies]], not both",
            ));
        }
        let laminate =
            Laminate::new(laminae.clone(), plies.to_vec()).map_err(|e| key_problem(e, plies))?;
        return Ok(Some(laminate.into()));
    }
    if let Some(name) = laminae.keys().next() {
        return Err(KeyProblem::new(
            "laminae",
            name,
            "[laminae]",
            "laminae are used by [[plies]], and there are none: add the plies (bottom to top) or remove [laminae]",
        ));
    }
    let Some(m) = material else {
        return Ok(None);
    };
    let orthotropic = [
        ("e1", m.e1),
        ("e2", m.e2),
        ("g12", m.g12),
        ("nu12", m.nu12),
        ("g13", m.g13),
        ("g23", m.g23),
        ("angle_deg", m.angle_deg),
    ];
    let isotropic = [("youngs_modulus", m.youngs_modulus), ("poisson", m.poisson)];
    let given = |keys: &[(&'static str, Option<f64>)]| {
        keys.iter()
            .find(|(_, v)| v.is_some())
            .map(|(k, v)| (*k, v.unwrap_or(f64::NAN)))
    };
    let law = match (given(&isotropic), given(&orthotropic)) {
        (Some(_), Some((key, value))) => {
            return Err(KeyProblem::new(
                "material",
                key,
                value,
                "an isotropic [material] (youngs_modulus, poisson) cannot also have orthotropic keys (e1, e2, g12, nu12, g13, g23, angle_deg): give one form",
            ));
        }
        (_, Some(_)) => {
            let need = |key, v| required(key, v, ORTHOTROPIC_KEYS);
            PlateLaw::Orthotropic {
                lamina: Lamina {
                    e1: need("e1", m.e1)?,
                    e2: need("e2", m.e2)?,
                    g12: need("g12", m.g12)?,
                    nu12: need("nu12", m.nu12)?,
                    g13: m.g13,
                    g23: m.g23,
                    density: m.density,
                },
                angle_deg: m.angle_deg.unwrap_or(0.0),
                rigid: m.rigid,
            }
        }
        _ => {
            let need = |key, v| required(key, v, ISOTROPIC_KEYS);
            PlateLaw::Isotropic(crate::Material {
                youngs_modulus: need("youngs_modulus", m.youngs_modulus)?,
                poisson: need("poisson", m.poisson)?,
                density: m.density,
                rigid: m.rigid,
            })
        }
    };
    match &law {
        PlateLaw::Isotropic(iso) => iso.validate(),
        PlateLaw::Orthotropic {
            lamina, angle_deg, ..
        } => lamina.validate("material").and_then(|()| {
            if angle_deg.is_finite() {
                Ok(())
            } else {
                Err(ModalError::InvalidParameter {
                    field: "material.angle_deg".into(),
                    value: *angle_deg,
                    expected: "a finite angle [deg]".into(),
                })
            }
        }),
        PlateLaw::Laminate(_) => Ok(()),
    }
    .map_err(|e| key_problem(e, plies))?;
    Ok(Some(law))
}

/// An asefin-modal error about a material key, named at that key.
fn key_problem(e: ModalError, plies: &[Ply]) -> KeyProblem {
    match e {
        ModalError::InvalidParameter {
            field,
            value,
            expected,
        } => {
            let (section, key) = field.rsplit_once('.').unwrap_or(("", &field));
            KeyProblem::new(section, key, value, format!("expected {expected}"))
        }
        ModalError::InvalidLaminate { field, reason } => {
            let (section, key) = field.rsplit_once('.').unwrap_or(("", &field));
            let value = match (section, key) {
                ("", "plies") => format!("[{} plies]", plies.len()),
                _ => section
                    .strip_prefix("plies[")
                    .and_then(|i| i.strip_suffix(']'))
                    .and_then(|i| i.parse::<usize>().ok())
                    .and_then(|i| plies.get(i))
                    .map_or_else(|| "?".to_string(), |p| format!("\"{}\"", p.lamina)),
            };
            KeyProblem::new(section, key, value, reason)
        }
        other => KeyProblem::new("material", "?", "?", other.to_string()),
    }
}

/// What a missing key of an orthotropic `[material]` is expected to be.
const ORTHOTROPIC_KEYS: &str = "expected e1, e2, g12 and nu12 for an orthotropic [material]";
/// What a missing key of a `[material]` without orthotropic keys is expected to be.
const ISOTROPIC_KEYS: &str =
    "expected youngs_modulus and poisson (isotropic) or e1, e2, g12, nu12 (orthotropic)";

/// The value of the required `[material]` key `key`, or its refusal as missing.
fn required(key: &str, value: Option<f64>, expected: &str) -> Result<f64, KeyProblem> {
    value.ok_or_else(|| KeyProblem::new("material", key, "(absent)", expected))
}
