//! The physical-range checks of a parsed model file: every value outside its range is an
//! error naming `[section] key = value`, the file and the key's line, before any computation.

use super::keys::NumericKeys;
use super::{ModelError, ModelFile, Source};
use asefin_aero::AeroMethod;
use asefin_modal::fin_section::ElementLayout;

/// Largest magnitude of any number of a model file (and smallest non-zero one): no SI quantity
/// of a fin model comes near these, and the arithmetic of the chain overflows beyond them.
pub(crate) const MAX_MAGNITUDE: f64 = 1e30;

/// Flight and aerodynamic Mach numbers further apart than this are warned about when the flight
/// is given by its Mach number [-].
const MACH_MISMATCH_WARNING: f64 = 0.05;

impl ModelFile {
    /// Checks every section (called once by [`ModelFile::from_toml_str`]).
    pub(super) fn validate(&self) -> Result<(), ModelError> {
        use asefin_core::check;
        let positive = |section: &str, key: &str, v: f64| -> Result<(), ModelError> {
            check::positive(key, v)
                .map(|_| ())
                .map_err(|_| self.invalid(section, key, v, "expected a positive finite number"))
        };
        let non_negative = |section: &str, key: &str, v: f64| -> Result<(), ModelError> {
            check::non_negative(key, v)
                .map(|_| ())
                .map_err(|_| self.invalid(section, key, v, "expected a non-negative finite number"))
        };
        let f = &self.fin;
        self.check_magnitudes()?;
        f.check(self.element_count()).map_err(|p| self.located(p))?;
        let shortest = f.shortest_dimension();
        self.validate_profile()?;
        // asefin-modal checks the material or laminate (once); the error names the key.
        self.plate_law()?;
        if let Some(h) = self.laminate_thickness() {
            if let Some(t) = f.thickness
                && (t - h).abs() > 1e-9 * h
            {
                return Err(self.invalid(
                    "fin",
                    "thickness",
                    t,
                    &format!("a laminate's thickness is the sum of plies[].thickness = {h} m: remove fin.thickness or make it equal"),
                ));
            }
            if f.thickness_per_element.is_some() {
                return Err(self.invalid(
                    "fin",
                    "thickness_per_element",
                    "[list]",
                    "a laminate's thickness is the sum of plies[].thickness: per-element thickness cannot be combined with [[plies]]",
                ));
            }
            if f.profile.is_some_and(|p| p.gives_thickness()) {
                return Err(self.invalid(
                    "fin",
                    "profile",
                    "(a thickness profile)",
                    "a laminate's thickness is the sum of plies[].thickness: a section profile (ply drop-offs) cannot be combined with [[plies]]",
                ));
            }
            if h > 0.5 * shortest {
                return Err(self.invalid(
                    "",
                    "plies",
                    format!("[{} plies]", self.plies.len()),
                    &format!("the laminate ({h} m) must be thinner than half the fin's smallest dimension ({shortest} m)"),
                ));
            }
        }
        if let Some(s) = &self.shaft {
            s.check().map_err(|p| self.located(p))?;
        }
        asefin_modal::fin_section::check_mesh(&self.mesh).map_err(|p| self.located(p))?;
        asefin_modal::fin_section::check_point_masses(&self.point_masses)
            .map_err(|p| self.located(p))?;
        let modes = &self.modes;
        modes.check_damping_ratio().map_err(|p| self.located(p))?;
        match modes.source {
            Source::Compute => {
                if self.material.is_none() && !self.is_laminate() {
                    return Err(self.missing(
                        "material",
                        "(or [laminae] with [[plies]]) when [modes] are computed (source = \"compute\")",
                    ));
                }
                if !self.thickness_is_given() {
                    return Err(self.invalid(
                        "fin",
                        "thickness",
                        "(absent)",
                        "expected thickness or thickness_per_element",
                    ));
                }
                if modes.count == Some(0) {
                    return Err(self.invalid(
                        "modes",
                        "count",
                        0,
                        "expected at least one elastic mode",
                    ));
                }
            }
            Source::Op4 | Source::F06 => {}
            Source::File => {
                if modes.path.is_none() {
                    return Err(self.invalid(
                        "modes",
                        "path",
                        "(absent)",
                        "expected a path when source = \"file\"",
                    ));
                }
            }
        }
        self.validate_generalized()?;
        if let Some(a) = &self.aero {
            if a.source == Source::Op4 {
                // An imported QHH is valid at the Mach numbers of its own table.
                non_negative("aero", "mach", a.mach)?;
            } else if a.aerodynamics().computes(AeroMethod::PistonTheory) {
                a.check_piston_theory().map_err(|p| self.located(p))?;
            } else if let Err(asefin_aero::AeroError::TransonicGap { min_mach, .. }) =
                a.method().check_mach(a.mach)
            {
                return Err(self.invalid(
                    "aero",
                    "mach",
                    a.mach,
                    &format!(
                        "expected M < 1 (method = \"doublet-lattice\") or M >= {min_mach} (\"supersonic-lifting-surface\"): 1 <= M < {min_mach} is the transonic gap, where asefin has no method"
                    ),
                ));
            } else if !a.method().accepts_mach(a.mach) {
                let hint = match a.method() {
                    asefin_aero::AeroMethod::DoubletLattice if a.mach >= 1.0 => {
                        "; for supersonic flow use method = \"supersonic-lifting-surface\" (or leave method out: it follows the Mach number)"
                    }
                    asefin_aero::AeroMethod::SupersonicLiftingSurface if a.mach < 1.0 => {
                        "; for subsonic flow use method = \"doublet-lattice\" (or leave method out: it follows the Mach number)"
                    }
                    asefin_aero::AeroMethod::SupersonicLiftingSurface => {
                        "; above M = 5 use method = \"piston-theory\" (with the section's thickness, order 3)"
                    }
                    _ => "",
                };
                return Err(self.invalid(
                    "aero",
                    "mach",
                    a.mach,
                    &format!(
                        "expected {} (the range of method = \"{}\"){hint}",
                        a.method().mach_range(),
                        a.method().name()
                    ),
                ));
            }
            if a.aerodynamics()
                .computes(AeroMethod::SupersonicLiftingSurface)
            {
                // The fin's edges at this Mach number, before any grid is built.
                let surface = self.fin_planform(1, 1);
                if let Err(asefin_aero::AeroError::InvalidSurface { problem, .. }) =
                    asefin_aero::supersonic::grid::check_surface(&surface, a.mach)
                {
                    return Err(self.invalid(
                        "aero",
                        "mach",
                        a.mach,
                        &format!("the supersonic lifting surface cannot take this fin: {problem}"),
                    ));
                }
            }
            if a.method() == asefin_aero::AeroMethod::SupersonicLiftingSurface
                && !(4..=400).contains(&a.supersonic_chordwise_boxes)
            {
                return Err(self.invalid(
                    "aero",
                    "supersonic_chordwise_boxes",
                    a.supersonic_chordwise_boxes,
                    "expected 4 to 400 grid boxes along the planform",
                ));
            }
            if let Some(b) = a.reference_semichord {
                positive("aero", "reference_semichord", b)?;
            }
            if a.chordwise_panels == 0 {
                return Err(self.invalid(
                    "aero",
                    "chordwise_panels",
                    0,
                    "expected at least one box",
                ));
            }
            if a.spanwise_panels == 0 {
                return Err(self.invalid(
                    "aero",
                    "spanwise_panels",
                    0,
                    "expected at least one box",
                ));
            }
            if a.reduced_frequencies.is_empty() {
                return Err(self.invalid(
                    "aero",
                    "reduced_frequencies",
                    "[]",
                    "expected at least one reduced frequency",
                ));
            }
            if let Some(k) = a
                .reduced_frequencies
                .iter()
                .find(|k| !(k.is_finite() && **k >= 0.0))
            {
                return Err(self.invalid(
                    "aero",
                    "reduced_frequencies",
                    k,
                    "expected reduced frequencies >= 0",
                ));
            }
            if let Some(w) = a
                .reduced_frequencies
                .windows(2)
                .find(|w| w[1] <= w[0] && a.source != Source::Op4)
            {
                return Err(self.invalid(
                    "aero",
                    "reduced_frequencies",
                    format!("[… {}, {} …]", w[0], w[1]),
                    "expected strictly increasing reduced frequencies",
                ));
            }
            if let Some(b) = a
                .reference_semichord
                .filter(|_| !self.modes.source.is_nastran())
            {
                let half_mac = 0.5 * self.mean_aerodynamic_chord();
                let ratio = b / half_mac;
                if !(0.1..=10.0).contains(&ratio) {
                    return Err(self.invalid(
                        "aero",
                        "reference_semichord",
                        b,
                        &format!(
                            "expected a length comparable with the planform's half mean aerodynamic chord {half_mac:.4} m (this is {ratio:.3e} times it; lengths are in metres)"
                        ),
                    ));
                }
            }
            if a.source == Source::File && a.path.is_none() {
                return Err(self.invalid(
                    "aero",
                    "path",
                    "(absent)",
                    "expected a path when source = \"file\"",
                ));
            }
        }
        if let Some(r) = &self.rfa {
            r.check().map_err(|p| self.located(p))?;
        }
        // The actuator crate checks its own sections (once); the error names the key.
        let actuator_error = |section: &str, e: asefin_actuator::ActuatorError| match &e {
            asefin_actuator::ActuatorError::InvalidParameter {
                value, expected, ..
            } => self.invalid(
                section,
                asefin_actuator::file_key(&e).unwrap_or("?"),
                value,
                &format!("expected {expected}"),
            ),
            _ => self.invalid(section, "?", "?", &e.to_string()),
        };
        if let Some(a) = &self.actuator {
            a.validate().map_err(|e| actuator_error("actuator", e))?;
        }
        if let Some(c) = &self.controller {
            c.check().map_err(|p| self.located(p))?;
        }
        if let Some(f) = &self.flight {
            f.check().map_err(|p| self.located(p))?;
        }
        self.validate_envelope()?;
        self.check_nonlinearities()?;
        self.check_flutter_schedule()?;
        self.check_limits()?;
        Ok(())
    }
}

impl ModelFile {
    /// Refuses any number of the model whose magnitude is beyond [`MAX_MAGNITUDE`] (or non-zero
    /// below its inverse), naming its key: one check for every key, present and future.
    fn check_magnitudes(&self) -> Result<(), ModelError> {
        let mut first = None;
        self.each_real(&mut String::new(), &mut |key, x| {
            if first.is_none()
                && (x.abs() > MAX_MAGNITUDE || (x != 0.0 && x.abs() < 1.0 / MAX_MAGNITUDE))
            {
                first = Some((key.to_string(), x));
            }
        });
        match first {
            Some((path, x)) => {
                let (section, key) = path.rsplit_once('.').unwrap_or(("", &path));
                Err(self.invalid(
                    section,
                    key,
                    x,
                    &format!(
                        "expected a magnitude between 1e-30 and {MAX_MAGNITUDE:e} in SI units (a rigid part is a key of its own, e.g. [material] rigid = true)"
                    ),
                ))
            }
            None => Ok(()),
        }
    }

    /// Mean aerodynamic chord of the trapezoid \[m\] ([`super::FinSection::mean_aerodynamic_chord`]).
    pub fn mean_aerodynamic_chord(&self) -> f64 {
        self.fin.mean_aerodynamic_chord()
    }

    /// Values that are legal but probably not what was meant (run after [`Self::validate`]).
    pub(super) fn plausibility_warnings(&self) -> Vec<String> {
        let mut warnings = Vec::new();
        if let Some(a) = &self.aero {
            let profile = self.fin.profile.is_some_and(|p| p.gives_thickness());
            // A generalized-matrix model's planform is a placeholder.
            let half_mac =
                (!self.modes.source.is_nastran()).then(|| 0.5 * self.mean_aerodynamic_chord());
            let located = a.warnings(profile, half_mac).into_iter();
            warnings.extend(located.map(|p| self.located(p).to_string()));
        }
        if let (Some(a), Some(fl)) = (&self.aero, &self.flight)
            && let Some(m) = fl.mach
            && (m - a.mach).abs() > MACH_MISMATCH_WARNING
        {
            let why = format!(
                "the aerodynamics are at [aero] mach = {}: the state space at this flight point uses GAFs of another Mach number (not a matched point; set [aero] mach = {m} or use flutter --matched)",
                a.mach
            );
            warnings.push(self.invalid("flight", "mach", m, &why).to_string());
        }
        let layout = match self.structure_model.plate_deck() {
            Some(deck) => ElementLayout::General {
                mesh: &deck.mesh,
                ids: &deck.element_ids,
            },
            None => ElementLayout::Structured(self.mesh),
        };
        if let Some(p) = self
            .fin
            .thin_plate_warning(layout, self.laminate_thickness())
        {
            warnings.push(self.located(p).to_string());
        }
        // The servo loops need both the motor and the controller: half of the pair is unused.
        let missing = match (&self.actuator, &self.controller) {
            (None, Some(_)) => Some(("actuator", "[controller]", "motor and gearbox")),
            (Some(_), None) => Some(("controller", "[actuator]", "PD")),
            _ => None,
        };
        if let Some((section, given, what)) = missing {
            let why = format!(
                "with {given}: the servo loops (margins, step, actuator, lco's AEM1/AEM2, the envelope's loop checks) need the {what} of [{section}]"
            );
            warnings.push(self.missing(section, &why).to_string());
        }
        warnings.extend(
            self.envelope_methods()
                .warnings()
                .into_iter()
                .map(|p| self.located(p).to_string()),
        );
        warnings
    }
}

impl ModelFile {
    /// `[fin] profile`: its keys (checked by asefin-modal, the error located at the key), and
    /// no second thickness beside a profile that gives one.
    fn validate_profile(&self) -> Result<(), ModelError> {
        self.fin.check_profile().map_err(|p| self.located(p))
    }
}
