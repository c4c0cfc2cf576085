//! The physical-range checks of a parsed model file: every value outside its range is an
//! error naming `[section] key = value`, the file and the key's line, before any computation.

use super::keys::NumericKeys;
use super::{ModelError, ModelFile, Source};
use asefin_aero::AeroMethod;
use asefin_aero::piston::ACCURATE_MACH as PISTON_THEORY_ACCURATE_MACH;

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
        let mut warn = |section: &str, key: &str, value: String, why: String| {
            warnings.push(self.invalid(section, key, value, &why).to_string());
        };
        if let Some(a) = self
            .aero
            .as_ref()
            .filter(|a| a.method() == asefin_aero::AeroMethod::PistonTheory)
        {
            if a.piston_theory_min_mach < asefin_aero::piston::DEFAULT_MIN_MACH {
                warn(
                    "aero",
                    "piston_theory_min_mach",
                    a.piston_theory_min_mach.to_string(),
                    format!(
                        "below {}: piston theory loses accuracy towards M = 1 (it neglects the flow's memory, which grows as M -> 1)",
                        asefin_aero::piston::DEFAULT_MIN_MACH
                    ),
                );
            }
            if a.mach < PISTON_THEORY_ACCURATE_MACH && a.source == Source::Compute {
                warn(
                    "aero",
                    "method",
                    "piston-theory".into(),
                    format!(
                        "at M = {} piston theory is inaccurate: it needs M² ≫ 1 (Ashley & Zartarian 1956); on the typical section of docs/validation.md its flutter speed is 35 % (ackeret) to 65 % (classical) above linear supersonic theory at M = 1.3, unconservative; use method = \"supersonic-lifting-surface\" below M = {PISTON_THEORY_ACCURATE_MACH} (or leave method out)",
                        a.mach
                    ),
                );
            }
            if a.order > 1 && self.fin.profile.is_none_or(|p| !p.gives_thickness()) {
                warn(
                    "aero",
                    "order",
                    a.order.to_string(),
                    "the fin has no section profile ([fin] profile with thickness ratios), so the thickness terms of orders 2 and 3 vanish".into(),
                );
            }
        }
        if let Some(a) = self.aero.as_ref().filter(|a| {
            a.is_computed_doublet_lattice() && a.mach >= asefin_aero::method::TRANSONIC_START
        }) {
            warn(
                "aero",
                "mach",
                a.mach.to_string(),
                format!(
                    "transonic: the doublet lattice is linear subsonic theory, and from M = {} to 1.05 shocks and thickness govern the pressures (asefin's flight envelope marks this range not analysed); bring a transonic GAF table with source = \"file\" where it matters",
                    asefin_aero::method::TRANSONIC_START
                ),
            );
        }
        if let Some(b) = self
            .aero
            .as_ref()
            .and_then(|a| a.reference_semichord)
            .filter(|_| !self.modes.source.is_nastran())
        {
            let half_mac = 0.5 * self.mean_aerodynamic_chord();
            let ratio = b / half_mac;
            if !(0.5..=2.0).contains(&ratio) {
                warn(
                    "aero",
                    "reference_semichord",
                    b.to_string(),
                    format!(
                        "{ratio:.2} times the half mean aerodynamic chord {half_mac:.4} m: reduced frequencies k = ωb/U and the RFA lag roots scale with it"
                    ),
                );
            }
        }
        if let (Some(a), Some(fl)) = (&self.aero, &self.flight)
            && let Some(m) = fl.mach
            && (m - a.mach).abs() > MACH_MISMATCH_WARNING
        {
            warn(
                "flight",
                "mach",
                m.to_string(),
                format!(
                    "the aerodynamics are at [aero] mach = {}: the state space at this flight point uses GAFs of another Mach number (not a matched point; set [aero] mach = {m} or use flutter --matched)",
                    a.mach
                ),
            );
        }
        // Thin-plate check, station by station: a thickness against the chord where it sits
        // (and the span), under the key the user wrote.
        let f = &self.fin;
        let (root, tip) = (f.root_chord.min(f.span), f.tip_chord.min(f.span));
        let mut stations: Vec<(&str, String, f64, f64)> = Vec::new();
        if let Some(p) = &f.profile
            && (p.thickness_ratio_root.is_some() || p.thickness_ratio_tip.is_some())
        {
            let (r, t) = (
                p.thickness_ratio_root.unwrap_or(0.0),
                p.thickness_ratio_tip.unwrap_or(0.0),
            );
            stations.push(("profile", "at the root".into(), f.root_chord * r, root));
            stations.push(("profile", "at the tip".into(), f.tip_chord * t, tip));
        }
        if let Some(t) = f.thickness {
            stations.push(("thickness", "at the tip".into(), t, tip));
        }
        if let Some(t) = self.laminate_thickness() {
            stations.push(("plies", "at the tip".into(), t, tip));
        }
        if let Some(ts) = &f.thickness_per_element {
            let chord_at = |eta: f64| f.root_chord + eta * (f.tip_chord - f.root_chord);
            if let Some(deck) = self.structure_model.plate_deck() {
                // A deck's elements, each at its centroid's spanwise station.
                let mesh = &deck.mesh;
                let grids = mesh.grids();
                let y0 = mesh.root_grids().first().map_or(0.0, |&g| grids[g][1]);
                for (e, &t) in ts.iter().enumerate().take(mesh.element_count()) {
                    let corners = mesh.corners(e);
                    let y = corners.iter().map(|&g| grids[g][1]).sum::<f64>()
                        / corners.len().max(1) as f64;
                    let eta = ((y - y0) / f.span).clamp(0.0, 1.0);
                    stations.push((
                        "thickness_per_element",
                        match deck.element_ids.get(e) {
                            Some(id) if mesh.is_triangle(e) => format!("in CTRIA3 {id}"),
                            Some(id) => format!("in CQUAD4 {id}"),
                            None => format!("in element {} of the deck", e + 1),
                        },
                        t,
                        chord_at(eta).min(f.span),
                    ));
                }
            } else {
                // Elements run root to tip in spanwise strips of `chordwise` elements.
                let per_strip = self.mesh.chordwise.max(1);
                let strips = self.mesh.spanwise.max(1);
                for (strip, row) in ts.chunks(per_strip).enumerate() {
                    let eta = (strip as f64 + 0.5) / strips as f64;
                    let thickest = row.iter().copied().fold(0.0, f64::max);
                    stations.push((
                        "thickness_per_element",
                        "in its thickest strip".into(),
                        thickest,
                        chord_at(eta).min(f.span),
                    ));
                }
            }
        }
        if let Some((key, where_, t, dimension)) = stations
            .into_iter()
            .filter(|(_, _, t, d)| *t > 0.1 * d)
            .max_by(|a, b| (a.2 / a.3).total_cmp(&(b.2 / b.3)))
        {
            warn(
                "fin",
                key,
                t.to_string(),
                format!(
                    "{t} m thick {where_}, more than a tenth of the local chord or the span there ({dimension} m): plate theory assumes a thin fin"
                ),
            );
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
