//! The analyses at one point of a study: a flight-condition point on the shared pipeline, or a
//! model-parameter (or Mach) point on a pipeline of its own.

use super::{MonteCarlo, Study, StudyPoint, empty};
use crate::analyses::{self, VelocityGrid};
use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_actuator::PdController;
use asefin_actuator::topology::Topology;
use asefin_statespace::FlightCondition;
use std::sync::Arc;

/// The doublet-lattice factors shared by the points of a study.
pub(super) type SharedAero = Arc<asefin_aero::dlm::DlmFactors>;

/// `[fin]` keys that move the boxes (any `aero.*` key changes the aerodynamics too).
const PLANFORM_KEYS: [&str; 4] = [
    "fin.root_chord",
    "fin.tip_chord",
    "fin.span",
    "fin.le_sweep_deg",
];

impl Study {
    /// The flight condition of a flight-sweep point: the model's `[flight]` with the swept
    /// quantity set to `value` (dynamic pressure or velocity at the flight's density; altitude
    /// at the flight's Mach number, velocity or dynamic pressure).
    pub(super) fn flight_condition(&self, value: f64) -> Result<FlightCondition> {
        let model = &self.model;
        let spec = model
            .flight
            .as_ref()
            .ok_or_else(|| model.missing("flight", "for a flight-condition study"))?;
        let base = spec
            .condition()
            .map_err(|e| PipelineError::Inconsistent(e.to_string()))?;
        let parameter = self.section.parameter.as_str();
        let bad = |expected: String| PipelineError::InvalidOption {
            option: parameter.to_string(),
            value: value.to_string(),
            expected,
        };
        let flight = match parameter {
            "dynamic_pressure" => {
                FlightCondition::from_density_dynamic_pressure(base.density, value)
                    .map_err(|_| bad("expected a non-negative dynamic pressure in Pa".into()))?
            }
            "velocity" => FlightCondition::new(base.density, value)
                .map_err(|_| bad("expected a non-negative velocity in m/s".into()))?,
            _ if spec.density.is_some() => {
                return Err(bad(
                    "a [flight] given by its density (a wind tunnel) has no altitude to sweep: sweep velocity or dynamic_pressure, or give [flight] altitude".into(),
                ));
            }
            _ => {
                let atm = asefin_core::atmosphere::Atmosphere::at_altitude(value).map_err(|e| {
                    bad(format!(
                        "expected an altitude of the standard atmosphere ({e})"
                    ))
                })?;
                let velocity = match (spec.mach, spec.velocity, spec.dynamic_pressure) {
                    (Some(m), _, _) => m * atm.speed_of_sound,
                    (_, Some(v), _) => v,
                    (_, _, Some(q)) => {
                        asefin_core::atmosphere::velocity_of_dynamic_pressure(q, atm.density)
                    }
                    _ => base.velocity,
                };
                FlightCondition::from_atmosphere_velocity(&atm, velocity)?
            }
        };
        let speed_of_sound = flight.speed_of_sound.or(base.speed_of_sound);
        if let Some(a) = speed_of_sound
            && flight.velocity > crate::model::MAX_FLIGHT_MACH * a
        {
            return Err(bad(format!(
                "expected a flight speed up to Mach {} ({:.0} m/s); this point flies at U = {:.4e} m/s",
                crate::model::MAX_FLIGHT_MACH,
                crate::model::MAX_FLIGHT_MACH * a,
                flight.velocity
            )));
        }
        Ok(flight)
    }

    pub(super) fn flight_point(&self, pipeline: &Pipeline, value: f64) -> Result<StudyPoint> {
        let flight = self.flight_condition(value)?;
        self.analyse(pipeline, &flight, value)
    }

    /// Whether the points of this study share the base model's doublet-lattice factors: a
    /// model-parameter sweep or a Monte Carlo study whose keys leave the planform, the `[aero]`
    /// section and the Mach number alone, on computed doublet-lattice aerodynamics.
    pub fn shares_aerodynamics(&self) -> bool {
        let keys: Vec<&str> = match &self.monte_carlo {
            Some(mc) => mc.keys.iter().map(String::as_str).collect(),
            None if self.is_flight_sweep() || self.section.parameter == "mach" => return false,
            None => vec![self.section.parameter.as_str()],
        };
        let aero_key = |k: &&str| k.starts_with("aero.") || PLANFORM_KEYS.contains(k);
        self.model
            .aero
            .as_ref()
            .is_some_and(crate::model::AeroSection::is_computed_doublet_lattice)
            && !keys.iter().any(aero_key)
    }

    /// The factors every point reuses ([`Study::shares_aerodynamics`]), built once on `base`,
    /// the base model's pipeline.
    pub(super) fn shared_aerodynamics(&self, base: &Pipeline) -> Result<Option<SharedAero>> {
        if !(self.reuse_aerodynamics && self.shares_aerodynamics()) {
            return Ok(None);
        }
        Ok(Some(Arc::new(base.dlm_factors()?)))
    }

    /// Checks every sample's model before the study (in parallel) and the study's work.
    pub(super) fn check_samples(&self, mc: &MonteCarlo) -> Result<()> {
        let indices: Vec<usize> = (0..mc.samples).collect();
        let shared = self.shares_aerodynamics();
        let works = asefin_analysis::run_sweep(
            &indices,
            |&i| {
                let m = mc.sample_model(&self.model, &mc.sample(i))?;
                Ok::<f64, PipelineError>(if shared {
                    m.modes_cost().flops
                } else {
                    m.cost().flops
                })
            },
            None,
        )?;
        let mut work = if shared { self.model.cost().flops } else { 0.0 };
        for (i, w) in works.into_iter().enumerate() {
            work += w.map_err(|e| self.point_error(i, e))?;
        }
        self.check_work(work)
    }

    /// The model-parameter (or Mach) point `value` on `model`, with the shared factors.
    pub(super) fn model_point(
        &self,
        model: crate::model::ModelFile,
        value: f64,
        aero: Option<&SharedAero>,
    ) -> Result<StudyPoint> {
        let mut pipeline = Pipeline::new(model);
        if let Some(f) = aero {
            pipeline = pipeline.with_dlm_factors(Arc::clone(f));
        }
        let flight = pipeline.flight()?;
        let mut point = self.analyse(&pipeline, &flight, value)?;
        if self.wants("flutter") {
            let grid = match &self.section.flutter_velocities {
                Some(r) => VelocityGrid {
                    start: r.start,
                    stop: r.stop,
                    count: r.count,
                },
                None => VelocityGrid::default_for(&pipeline)?,
            };
            // The lowest crossing only: eigenvalues, no tracking (analyses::first_flutter).
            point.flutter =
                analyses::first_flutter(&pipeline, &grid)?.map(|c| (c.velocity, c.frequency_hz));
        }
        Ok(point)
    }

    /// Sample `index` of a Monte Carlo study.
    pub(super) fn sample_point(
        &self,
        mc: &MonteCarlo,
        index: usize,
        gains: Option<PdController>,
        aero: Option<&SharedAero>,
    ) -> Result<StudyPoint> {
        let values = mc.sample(index);
        let model = super::gains::flying(mc.sample_model(&self.model, &values)?, gains);
        let mut point = self.model_point(model, index as f64, aero)?;
        point.parameters = values;
        Ok(point)
    }

    pub(super) fn analyse(
        &self,
        pipeline: &Pipeline,
        flight: &FlightCondition,
        value: f64,
    ) -> Result<StudyPoint> {
        let mut p = empty(value);
        let max_real =
            |v: &[asefin_core::c64]| v.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        // The aeroelastic state space of the point, assembled once for all its loops.
        let aero = if self.wants("stability") || self.wants("margins") || self.wants("step") {
            Some(pipeline.aeroelastic_at(flight)?)
        } else {
            None
        };
        if let (true, Some(aero)) = (self.wants("stability"), &aero) {
            p.aeroelastic_max_real = Some(max_real(&asefin_statespace::poles(aero)?));
            if pipeline.model().actuator.is_some() {
                p.aem1_max_real = Some(max_real(&pipeline.closed_loop_poles_with(
                    Topology::Aem1,
                    flight,
                    Some(aero),
                )?));
                p.aem2_max_real = Some(max_real(&pipeline.closed_loop_poles_with(
                    Topology::Aem2,
                    flight,
                    Some(aero),
                )?));
            }
        }
        if self.wants("margins") {
            let mut gm = [None; 3];
            let mut pm = [None; 3];
            let mut stable = [false; 3];
            for (i, t) in [Topology::Rigid, Topology::Aem1, Topology::Aem2]
                .into_iter()
                .enumerate()
            {
                let lp = pipeline.topology_with(t, flight, aero.as_ref())?;
                let s = asefin_analysis::loop_stability(
                    &lp.forward_path,
                    &asefin_analysis::MarginOptions::default(),
                )?;
                gm[i] = s.margins.gain_margin_db;
                pm[i] = s.margins.phase_margin_deg;
                stable[i] = s.stable;
            }
            p.gain_margin_db = Some(gm);
            p.phase_margin_deg = Some(pm);
            p.closed_loop_stable = Some(stable);
        }
        if self.wants("step") {
            let r = analyses::step_response(
                pipeline,
                &analyses::StepRequest {
                    flight: Some(*flight),
                    aero: aero.as_ref(),
                    ..analyses::StepRequest::new(Topology::Aem1, 1f64.to_radians())
                },
            )?;
            let m = r.summary.metrics;
            p.aem1_step = Some((
                m.settling_time,
                m.overshoot_percent(),
                m.steady_state_error_percent(),
            ));
        }
        Ok(p)
    }
}
