//! Flutter schedules as MSC Nastran's FLUTTER card gives them: three FLFACT lists (density
//! ratios ρ/ρ_ref, Mach numbers, velocities) and a method that says how they combine, and the
//! p-k analysis over them ([`pk_schedule`]).
//!
//! - **PK**: every combination. The loops are Mach (outer, one GAF table each), density
//!   ratio, velocity (inner); each (Mach, density) pair is one [`ScheduleGroup`] whose
//!   velocities are swept by [`pk_flutter`] (sorted, duplicates dropped).
//! - **PKNL**: matched triples (ρ_i/ρ_ref, M_i, U_i), the three lists of equal length.
//!   Consecutive triples of the same density and Mach with increasing velocity form one group;
//!   any other triple starts a new group.
//!
//! A negative velocity (Nastran's request for eigenvectors) counts by its magnitude. The
//! density of a group is ρ = ρ_ref · ratio (Nastran's AERO RHOREF times the FLFACT ratio);
//! units are the caller's (SI for a model file, the deck's for a Nastran deck). A model file
//! gives the schedule in its `[flutter]` section ([`FlutterSection`]).

use crate::SEA_LEVEL_DENSITY;
use crate::error::{AnalysisError, Result};
use crate::flight::FlightSchedule;
use crate::flutter::FlutterAnalysis;
use crate::pk::{PkOptions, PkProblem, pk_flutter};
use asefin_core::KeyProblem;
use serde::{Deserialize, Serialize};

/// How the three lists of a schedule combine (the METHOD field of Nastran's FLUTTER card).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ScheduleMethod {
    /// Every (Mach, density ratio, velocity) combination (Nastran's `PK`).
    #[default]
    Pk,
    /// Matched triples, the i-th entry of each list together (Nastran's `PKNL`).
    Pknl,
}

impl ScheduleMethod {
    /// Nastran's name of the method: `PK` or `PKNL`.
    pub fn nastran_name(self) -> &'static str {
        match self {
            Self::Pk => "PK",
            Self::Pknl => "PKNL",
        }
    }
}

/// A flutter schedule: the FLFACT lists of a FLUTTER card and the reference density.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlutterSchedule {
    /// How the lists combine.
    pub method: ScheduleMethod,
    /// Reference density ρ_ref (Nastran's AERO RHOREF) [kg/m³ or deck units].
    pub reference_density: f64,
    /// Density ratios ρ/ρ_ref [-] (each > 0).
    pub density_ratios: Vec<f64>,
    /// Mach numbers of the aerodynamics [-] (each ≥ 0).
    pub machs: Vec<f64>,
    /// Velocities \[m/s or deck units\] (magnitudes > 0; the sign is ignored).
    pub velocities: Vec<f64>,
}

/// One fixed (density, Mach) condition of a schedule and its velocities.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduleGroup {
    /// Density ratio ρ/ρ_ref [-].
    pub density_ratio: f64,
    /// Density ρ = ρ_ref · ratio [kg/m³ or deck units].
    pub density: f64,
    /// Mach number of the aerodynamics [-].
    pub mach: f64,
    /// Velocities, strictly increasing \[m/s or deck units\].
    pub velocities: Vec<f64>,
}

fn invalid(what: String, value: f64, expected: &str) -> AnalysisError {
    AnalysisError::InvalidValue {
        what,
        value,
        expected: expected.into(),
    }
}

impl FlutterSchedule {
    /// Checks the lists: not empty, ρ_ref and every ratio finite and > 0, every Mach finite
    /// and ≥ 0, every velocity finite and non-zero; for PKNL the three lists of equal length.
    ///
    /// # Errors
    /// [`AnalysisError::Empty`], [`AnalysisError::InvalidValue`] naming the list and the index,
    /// [`AnalysisError::DimensionMismatch`] for PKNL lists of different lengths.
    pub fn validate(&self) -> Result<()> {
        if !(self.reference_density.is_finite() && self.reference_density > 0.0) {
            return Err(invalid(
                "reference density".into(),
                self.reference_density,
                "a finite value > 0",
            ));
        }
        for (name, list) in [
            ("density_ratios", &self.density_ratios),
            ("machs", &self.machs),
            ("velocities", &self.velocities),
        ] {
            if list.is_empty() {
                return Err(AnalysisError::Empty {
                    what: name.into(),
                    minimum: 1,
                });
            }
            for (i, &v) in list.iter().enumerate() {
                let (ok, expected) = match name {
                    "density_ratios" => (v.is_finite() && v > 0.0, "a finite value > 0"),
                    "machs" => (v.is_finite() && v >= 0.0, "a finite value ≥ 0"),
                    _ => (v.is_finite() && v != 0.0, "a finite non-zero velocity"),
                };
                if !ok {
                    return Err(invalid(format!("{name}[{i}]"), v, expected));
                }
            }
        }
        if self.method == ScheduleMethod::Pknl {
            let n = self.velocities.len();
            for (name, list) in [
                ("density_ratios", &self.density_ratios),
                ("machs", &self.machs),
            ] {
                if list.len() != n {
                    return Err(AnalysisError::DimensionMismatch {
                        what: format!("PKNL {name}"),
                        expected: format!("{n} values (one per velocity: matched triples)"),
                        found: format!("{}", list.len()),
                    });
                }
            }
        }
        Ok(())
    }

    /// The (density, Mach) groups in analysis order (module docs).
    ///
    /// ```
    /// use asefin_analysis::{FlutterSchedule, ScheduleMethod};
    /// let s = FlutterSchedule {
    ///     method: ScheduleMethod::Pk,
    ///     reference_density: 1.225,
    ///     density_ratios: vec![1.0, 0.5],
    ///     machs: vec![0.3],
    ///     velocities: vec![200.0, 100.0, -200.0],
    /// };
    /// let g = s.groups().unwrap();
    /// assert_eq!(g.len(), 2);
    /// assert_eq!(g[1].density, 0.6125);
    /// assert_eq!(g[0].velocities, vec![100.0, 200.0]);
    /// ```
    ///
    /// # Errors
    /// As [`FlutterSchedule::validate`].
    pub fn groups(&self) -> Result<Vec<ScheduleGroup>> {
        self.validate()?;
        let rho = self.reference_density;
        match self.method {
            ScheduleMethod::Pk => {
                let mut velocities: Vec<f64> = self.velocities.iter().map(|v| v.abs()).collect();
                velocities.sort_by(f64::total_cmp);
                velocities.dedup();
                let mut groups = Vec::new();
                for &mach in &self.machs {
                    for &ratio in &self.density_ratios {
                        groups.push(ScheduleGroup {
                            density_ratio: ratio,
                            density: rho * ratio,
                            mach,
                            velocities: velocities.clone(),
                        });
                    }
                }
                Ok(groups)
            }
            ScheduleMethod::Pknl => {
                let mut groups: Vec<ScheduleGroup> = Vec::new();
                for ((&ratio, &mach), &v) in self
                    .density_ratios
                    .iter()
                    .zip(&self.machs)
                    .zip(&self.velocities)
                {
                    let v = v.abs();
                    match groups.last_mut() {
                        Some(g)
                            if g.density_ratio == ratio
                                && g.mach == mach
                                && g.velocities.last().is_some_and(|&last| v > last) =>
                        {
                            g.velocities.push(v);
                        }
                        Some(g)
                            if g.density_ratio == ratio
                                && g.mach == mach
                                && g.velocities.last() == Some(&v) => {}
                        _ => groups.push(ScheduleGroup {
                            density_ratio: ratio,
                            density: rho * ratio,
                            mach,
                            velocities: vec![v],
                        }),
                    }
                }
                Ok(groups)
            }
        }
    }
}

/// The p-k result of one group of a schedule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduledFlutter {
    /// The condition.
    pub group: ScheduleGroup,
    /// The p-k V-g-f branches and crossings over the group's velocities.
    pub analysis: FlutterAnalysis,
}

/// p-k over every group of `schedule`: `problem_at_mach(M)` gives the p-k problem with the GAF
/// table of Mach M (called once per distinct Mach, in order); each group is a
/// [`FlightSchedule::Fixed`] sweep of [`pk_flutter`] with `options`.
///
/// # Errors
/// A bad schedule ([`FlutterSchedule::validate`]), the error of `problem_at_mach`, or of the
/// p-k analysis of a group.
pub fn pk_schedule<F, E>(
    mut problem_at_mach: F,
    schedule: &FlutterSchedule,
    options: &PkOptions,
) -> std::result::Result<Vec<ScheduledFlutter>, E>
where
    F: FnMut(f64) -> std::result::Result<PkProblem, E>,
    E: From<AnalysisError>,
{
    let groups = schedule.groups()?;
    let mut problems: Vec<(f64, PkProblem)> = Vec::new();
    let mut out = Vec::with_capacity(groups.len());
    for group in groups {
        let index = match problems.iter().position(|(m, _)| *m == group.mach) {
            Some(i) => i,
            None => {
                problems.push((group.mach, problem_at_mach(group.mach)?));
                problems.len() - 1
            }
        };
        let flight = FlightSchedule::Fixed {
            density: group.density,
            mach: group.mach,
        };
        let analysis = pk_flutter(&problems[index].1, &flight, &group.velocities, options)?;
        out.push(ScheduledFlutter { group, analysis });
    }
    Ok(out)
}

/// The model file's `[flutter]` section: a flutter schedule as MSC Nastran's FLUTTER card and
/// its FLFACT lists give it ([`FlutterSection::schedule`], checked by
/// [`FlutterSection::check`]). `asefin flutter` runs p-k over it and `asefin export nastran`
/// writes it as the deck's FLUTTER/FLFACT cards:
///
/// ```toml
/// [flutter]
/// method = "pk"                 # "pk": every combination; "pknl": matched triples
/// reference_density = 1.225     # kg/m3, Nastran's AERO RHOREF (default: ISA sea level)
/// density_ratios = [1.0, 0.5]   # rho / reference_density
/// machs = [0.75]                # default: [aero] mach
/// velocities = [100.0, 150.0, 200.0, 250.0, 300.0]   # m/s
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlutterSection {
    /// `pk` (every Mach × density ratio × velocity, Nastran's PK) or `pknl` (the i-th entries
    /// of the three lists together, Nastran's PKNL). Default `pk`.
    #[serde(default)]
    pub method: ScheduleMethod,
    /// Reference density ρ_ref [kg/m³] of the ratios (Nastran's AERO RHOREF). Default: the
    /// ISA sea-level density 1.225 kg/m³.
    #[serde(default)]
    pub reference_density: Option<f64>,
    /// Density ratios ρ/ρ_ref [-] (Nastran's FLFACT of densities), each > 0.
    pub density_ratios: Vec<f64>,
    /// Mach numbers of the aerodynamics [-] (FLFACT of Mach numbers); default `[aero] mach`.
    #[serde(default)]
    pub machs: Option<Vec<f64>>,
    /// Velocities \[m/s\] (FLFACT of velocities), each non-zero; a negative one counts by its
    /// magnitude (Nastran's request for eigenvectors).
    pub velocities: Vec<f64>,
}

impl FlutterSection {
    /// The schedule, its Mach numbers defaulting to `aero_mach` (the model's `[aero] mach`)
    /// and its reference density to the ISA sea-level 1.225 kg/m³.
    pub fn schedule(&self, aero_mach: f64) -> FlutterSchedule {
        FlutterSchedule {
            method: self.method,
            reference_density: self.reference_density.unwrap_or(SEA_LEVEL_DENSITY),
            density_ratios: self.density_ratios.clone(),
            machs: self.machs.clone().unwrap_or_else(|| vec![aero_mach]),
            velocities: self.velocities.clone(),
        }
    }

    /// Checks the schedule ([`FlutterSchedule::validate`]); without `machs` the model's
    /// `aero_mach` is needed.
    ///
    /// # Errors
    /// The bad key of `[flutter]`, with its value and the schedule's reason.
    pub fn check(&self, aero_mach: Option<f64>) -> std::result::Result<(), KeyProblem> {
        if self.machs.is_none() && aero_mach.is_none() {
            return Err(KeyProblem::new(
                "flutter",
                "machs",
                "(absent)",
                "expected a list of Mach numbers (or an [aero] section whose mach is the default)",
            ));
        }
        self.schedule(aero_mach.unwrap_or(0.0))
            .validate()
            .map_err(|e| {
                let (key, value) = match &e {
                    AnalysisError::InvalidValue { what, value, .. } => {
                        let key = what.split('[').next().unwrap_or(what);
                        let key = if key == "reference density" {
                            "reference_density"
                        } else {
                            key
                        };
                        (key.to_string(), value.to_string())
                    }
                    AnalysisError::Empty { what, .. } => (what.clone(), "[]".into()),
                    AnalysisError::DimensionMismatch { what, found, .. } => (
                        what.trim_start_matches("PKNL ").to_string(),
                        format!("{found} values"),
                    ),
                    _ => ("method".into(), self.method.nastran_name().into()),
                };
                KeyProblem::new("flutter", &key, value, e.to_string())
            })
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn schedule(method: ScheduleMethod, r: &[f64], m: &[f64], v: &[f64]) -> FlutterSchedule {
        FlutterSchedule {
            method,
            reference_density: 2.0,
            density_ratios: r.to_vec(),
            machs: m.to_vec(),
            velocities: v.to_vec(),
        }
    }

    #[test]
    fn pk_is_every_combination_mach_outer() {
        let g = schedule(
            ScheduleMethod::Pk,
            &[1.0, 0.5],
            &[0.2, 0.4],
            &[30.0, 10.0, 20.0],
        )
        .groups()
        .unwrap();
        let pairs: Vec<(f64, f64)> = g.iter().map(|g| (g.mach, g.density)).collect();
        assert_eq!(pairs, vec![(0.2, 2.0), (0.2, 1.0), (0.4, 2.0), (0.4, 1.0)]);
        assert!(g.iter().all(|g| g.velocities == vec![10.0, 20.0, 30.0]));
    }

    #[test]
    fn pknl_triples_group_by_condition() {
        let s = schedule(
            ScheduleMethod::Pknl,
            &[1.0, 1.0, 1.0, 0.5, 0.5],
            &[0.2, 0.2, 0.2, 0.3, 0.3],
            &[10.0, 20.0, -20.0, 30.0, 25.0],
        );
        let g = s.groups().unwrap();
        assert_eq!(g.len(), 3);
        assert_eq!(g[0].velocities, vec![10.0, 20.0]);
        assert_eq!(
            (g[1].density, g[1].mach, g[1].velocities[0]),
            (1.0, 0.3, 30.0)
        );
        assert_eq!(g[2].velocities, vec![25.0]);
    }

    #[test]
    fn bad_lists_are_named() {
        let e = schedule(ScheduleMethod::Pknl, &[1.0], &[0.2, 0.3], &[1.0, 2.0])
            .groups()
            .unwrap_err()
            .to_string();
        assert!(e.contains("PKNL density_ratios"), "{e}");
        let e = schedule(ScheduleMethod::Pk, &[1.0], &[-0.2], &[1.0])
            .groups()
            .unwrap_err()
            .to_string();
        assert!(e.contains("machs[0]"), "{e}");
        let e = schedule(ScheduleMethod::Pk, &[1.0], &[0.2], &[])
            .groups()
            .unwrap_err()
            .to_string();
        assert!(e.contains("velocities is empty"), "{e}");
    }
}
