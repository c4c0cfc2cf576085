//! Which aerodynamic method serves each Mach number of the envelope's grid:
//! `[[envelope.methods]]` ranges, `[aero] method`, or the method of the Mach number (doublet
//! lattice below 1, the supersonic lifting surface from 1.05); the transonic band between them,
//! whose grid Machs are not analysed; the checks and warnings of both ([`EnvelopeMethods`]).
//!
//! ```
//! use asefin_aero::{AeroMethod, section::AeroSection};
//! use asefin_analysis::envelope::methods::EnvelopeMethods;
//! let aero: AeroSection = serde_json::from_str(r#"{"mach": 0.8}"#).unwrap();
//! let methods = EnvelopeMethods { envelope: None, aero: Some(&aero) };
//! // Without [[envelope.methods]] the method follows the Mach number; M = 1 has none.
//! assert_eq!(methods.transonic_band(), (0.95, 1.05));
//! assert!(methods.mach_not_analysed(1.0));
//! assert!(methods.method_accepts_mach(AeroMethod::PistonTheory, 2.0));
//! ```

use super::section::{EnvelopeSection, MachAerodynamics, MethodRange, TRANSONIC_GAP_END, grid_key};
use asefin_aero::AeroMethod;
use asefin_aero::piston::ACCURATE_MACH;
use asefin_aero::section::AeroSection;
use asefin_core::{KeyProblem, Source};

/// The aerodynamics of the envelope's Mach numbers: its `[[envelope.methods]]` (none without
/// an `[envelope]`) and `[aero]`, whose method and piston-theory settings apply where no range
/// names a method.
#[derive(Debug, Clone, Copy)]
pub struct EnvelopeMethods<'a> {
    /// `[envelope]`, when the model has one.
    pub envelope: Option<&'a EnvelopeSection>,
    /// `[aero]`, when the model has one.
    pub aero: Option<&'a AeroSection>,
}

impl EnvelopeMethods<'_> {
    /// Lowest Mach number of supersonic aerodynamics in this model [-]: the upper end of the
    /// transonic gap. [`TRANSONIC_GAP_END`] (the supersonic lifting surface), or `[aero]
    /// piston_theory_min_mach` when piston theory is the model's only supersonic method (named
    /// by `[aero] method` without `[[envelope.methods]]`, or by every supersonic range of them).
    pub fn transonic_gap_end(&self) -> f64 {
        let Some(a) = self.aero else {
            return TRANSONIC_GAP_END;
        };
        let ranges = self.envelope.map_or(&[][..], |e| &e.methods[..]);
        let supersonic: Vec<AeroMethod> = if ranges.is_empty() {
            a.method
                .into_iter()
                .filter(|m| *m != AeroMethod::DoubletLattice)
                .collect()
        } else {
            ranges
                .iter()
                .filter(|r| r.mach_max >= 1.0)
                .filter_map(|r| r.method)
                .collect()
        };
        if !supersonic.is_empty() && supersonic.iter().all(|m| *m == AeroMethod::PistonTheory) {
            a.piston_theory_min_mach
        } else {
            TRANSONIC_GAP_END
        }
    }

    /// The transonic band of the envelope (0.95, gap end) [-]: a grid Mach inside it without
    /// a method of its own (`[[envelope.methods]]`) is not analysed, and the envelope is not
    /// cleared there.
    pub fn transonic_band(&self) -> (f64, f64) {
        (
            asefin_aero::method::TRANSONIC_START,
            self.transonic_gap_end(),
        )
    }

    /// Whether the envelope's grid Mach `mach` [-] is left not analysed: inside the transonic
    /// band with no method for it.
    pub fn mach_not_analysed(&self, mach: f64) -> bool {
        let (lo, hi) = self.transonic_band();
        mach > lo && mach < hi && self.aerodynamics(mach).is_none()
    }

    /// Whether `method` can compute at `mach` in this model (piston theory with the `[aero]`
    /// settings, its lowest Mach `piston_theory_min_mach`).
    pub fn method_accepts_mach(&self, method: AeroMethod, mach: f64) -> bool {
        match (method, self.aero) {
            (AeroMethod::PistonTheory, Some(a)) => a.piston_theory().check_mach(mach).is_ok(),
            _ => method.accepts_mach(mach),
        }
    }

    /// The aerodynamic method of the envelope's Mach `mach` [-]: the `[[envelope.methods]]`
    /// range that holds it, or `[aero] method` when there are none (absent: the method of the
    /// Mach number, [`AeroMethod::for_mach`], none in the transonic band 0.95 < M < 1.05);
    /// `None` when no range holds it.
    pub fn method(&self, mach: f64) -> Option<AeroMethod> {
        let e = self.envelope?;
        if e.methods.is_empty() {
            let a = self.aero?;
            return match a.method {
                Some(m) => Some(m),
                // Following the Mach number: nothing in the transonic band.
                None if mach > asefin_aero::method::TRANSONIC_START && mach < TRANSONIC_GAP_END => {
                    None
                }
                None => Some(AeroMethod::for_mach(mach)),
            };
        }
        e.methods
            .iter()
            .find(|r| r.mach_min <= mach && mach <= r.mach_max)
            .and_then(|r| r.method.filter(|_| r.source == Source::Compute))
    }

    /// The aerodynamics of the envelope's Mach `mach` [-]: its method
    /// ([`EnvelopeMethods::method`]) or the imported table of the `[[envelope.methods]]`
    /// entry that holds it; `None` when neither.
    pub fn aerodynamics(&self, mach: f64) -> Option<MachAerodynamics> {
        let table = self.envelope.and_then(|e| {
            e.methods
                .iter()
                .find(|r| r.source == Source::File && r.mach_min <= mach && mach <= r.mach_max)
                .and_then(|r| r.path.clone())
        });
        table
            .map(MachAerodynamics::Table)
            .or_else(|| self.method(mach).map(MachAerodynamics::Method))
    }

    /// Warnings of `[envelope]`: grid Machs of the transonic band left not analysed, and
    /// piston theory named for Machs where it is inaccurate.
    pub fn warnings(&self) -> Vec<KeyProblem> {
        let Some(e) = self.envelope else {
            return Vec::new();
        };
        let (lo, hi) = self.transonic_band();
        let mut warnings = Vec::new();
        for (i, m) in e.machs().into_iter().enumerate() {
            if self.mach_not_analysed(m) {
                let (key, value) = grid_key(e.mach.is_some(), "mach", i, m);
                warnings.push(
                    KeyProblem::new(
                        "envelope",
                        &key,
                        value,
                        format!(
                            "not analysed: {lo} < M < {hi} is transonic, where asefin has no method; the envelope is not cleared there (leaving the Mach out of the grid does not clear the band either)"
                        ),
                    ),
                );
            }
        }
        for (i, r) in e.methods.iter().enumerate() {
            if r.method == Some(AeroMethod::PistonTheory) && r.mach_min < ACCURATE_MACH {
                warnings.push(
                    KeyProblem::new(
                        &format!("envelope.methods[{i}]"),
                        "mach_min",
                        r.mach_min,
                        format!(
                            "piston theory from M = {} is inaccurate below M = {} (unconservative near M = 1, docs/validation.md): use method = \"supersonic-lifting-surface\" there",
                            r.mach_min,
                            ACCURATE_MACH
                        ),
                    ),
                );
            }
        }
        warnings
    }

    /// Each range: mach_min ≤ mach_max, inside its method's Mach range, and no two ranges
    /// overlapping.
    pub fn check_ranges(&self, e: &EnvelopeSection) -> Result<(), KeyProblem> {
        let gap = self.transonic_gap_end();
        for (i, r) in e.methods.iter().enumerate() {
            let section = format!("envelope.methods[{i}]");
            if !(r.mach_min.is_finite() && r.mach_min >= 0.0) {
                return Err(KeyProblem::new(
                    &section,
                    "mach_min",
                    r.mach_min,
                    "expected a finite Mach number ≥ 0",
                ));
            }
            if !(r.mach_max.is_finite() && r.mach_max >= r.mach_min) {
                return Err(KeyProblem::new(
                    &section,
                    "mach_max",
                    r.mach_max,
                    format!("expected a Mach number ≥ mach_min = {}", r.mach_min),
                ));
            }
            if r.source == Source::File {
                if r.path.is_none() {
                    return Err(KeyProblem::new(
                        &section,
                        "path",
                        "(absent)",
                        "expected the GAF table JSON's path with source = \"file\"",
                    ));
                }
                if r.mach_max != r.mach_min {
                    return Err(KeyProblem::new(
                        &section,
                        "mach_max",
                        r.mach_max,
                        format!(
                            "expected mach_max = mach_min = {}: an imported GAF table holds one Mach number (give one entry per table)",
                            r.mach_min
                        ),
                    ));
                }
            } else if !matches!(r.source, Source::Compute) {
                return Err(KeyProblem::new(
                    &section,
                    "source",
                    r.source.name(),
                    "expected \"compute\" (with method) or \"file\" (with path)",
                ));
            }
            let Some(method) = r.method.filter(|_| r.source == Source::Compute) else {
                if r.source == Source::Compute {
                    return Err(KeyProblem::new(
                        &section,
                        "method",
                        "(absent)",
                        "expected a method (\"doublet-lattice\", \"supersonic-lifting-surface\", \"piston-theory\"), or source = \"file\" with path",
                    ));
                }
                check_no_overlap(e, i, r)?;
                continue;
            };
            for (key, m) in [("mach_min", r.mach_min), ("mach_max", r.mach_max)] {
                if !self.method_accepts_mach(method, m) {
                    return Err(KeyProblem::new(
                        &section,
                        key,
                        m,
                        format!(
                            "{}; method = \"{}\" accepts {}",
                            gap_sentence(m, gap)
                                .unwrap_or_else(|| "outside the method's range".into()),
                            method.name(),
                            method.mach_range()
                        ),
                    ));
                }
            }
            check_no_overlap(e, i, r)?;
        }
        Ok(())
    }

    /// The `i`-th grid Mach `m`: a method holds it (M = 1 and the transonic gap named).
    pub fn check_mach(&self, e: &EnvelopeSection, i: usize, m: f64) -> Result<(), KeyProblem> {
        let (key, value) = grid_key(e.mach.is_some(), "mach", i, m);
        let gap = self.transonic_gap_end();
        let method = self.method(m);
        if method.is_some_and(|method| self.method_accepts_mach(method, m))
            || self.mach_not_analysed(m)
            || matches!(self.aerodynamics(m), Some(MachAerodynamics::Table(_)))
        {
            return Ok(());
        }
        let reason = match (gap_sentence(m, gap), method) {
            (Some(s), _) => s,
            (None, Some(method)) => format!(
                "outside the range of method = \"{}\" ({})",
                method.name(),
                method.mach_range()
            ),
            (None, None) => {
                "no [[envelope.methods]] range holds this Mach number (a Mach range without a method): add one".into()
            }
        };
        Err(KeyProblem::new("envelope", &key, value, &reason))
    }
}

/// The sentence naming M = 1 or the transonic gap 1 < M < `gap_end`, if `mach` is there.
fn gap_sentence(mach: f64, gap_end: f64) -> Option<String> {
    if mach == 1.0 {
        Some(format!(
            "M = 1 is sonic: no aerodynamic method applies there (the doublet lattice needs M < 1, the supersonic methods M ≥ {gap_end}); leave it out of the grid or leave it to the transonic band's \"not analysed\""
        ))
    } else if (1.0..gap_end).contains(&mach) {
        Some(format!(
            "M = {mach} lies in the transonic gap 1 ≤ M < {gap_end} where no aerodynamic method of asefin applies (doublet lattice M < 1, supersonic lifting surface M ≥ 1.05, piston theory M ≥ its piston_theory_min_mach); it is not bridged: leave it out of the grid"
        ))
    } else {
        None
    }
}

/// Entry `i` of `[[envelope.methods]]` overlaps none before it.
fn check_no_overlap(e: &EnvelopeSection, i: usize, r: &MethodRange) -> Result<(), KeyProblem> {
    for (j, other) in e.methods.iter().enumerate().take(i) {
        if r.mach_min <= other.mach_max && other.mach_min <= r.mach_max {
            return Err(KeyProblem::new(
                &format!("envelope.methods[{i}]"),
                "mach_min",
                r.mach_min,
                format!(
                    "the range {}–{} overlaps envelope.methods[{j}] ({}–{}): each Mach number must have one method",
                    r.mach_min, r.mach_max, other.mach_min, other.mach_max
                ),
            ));
        }
    }
    Ok(())
}
