//! The servo loop a pipeline flies: the actuator and controller of `[actuator]` +
//! `[controller]` (given gains, or the PD designed once on the rigid fin at `[flight]`, shared
//! by every Mach of the model, [`Pipeline::at_mach_with_method`]), the rigid fin with steady
//! aerodynamics (the design model, FWTF1), and the closed loops of every topology (eqs 19–24,
//! asefin-actuator).

use super::{Pipeline, Result};
use asefin_actuator::{
    ActuatorParameters, Gains,
    design::PdDesignSpec,
    topology::{
        ActuatorLoop, FinModel, RigidFin, Topology, build_topology, closed_loop_matrix,
        closed_loop_poles,
    },
};
use asefin_core::StateSpace;
use asefin_statespace::FlightCondition;

impl Pipeline {
    /// Actuator, transmission, controller and power limits of `[actuator]` + `[controller]`
    /// (built and checked once per pipeline).
    pub fn actuator_parameters(&self) -> Result<ActuatorParameters> {
        if let Some(p) = self.actuator.get() {
            return Ok(*p);
        }
        let (a, c) = self.servo_sections()?;
        let params = match c.gains().map_err(|p| self.model.located(p))? {
            Gains::Given(pd) => a.parameters(pd)?,
            Gains::Designed(spec) => self.designed_actuator(&spec)?,
        };
        Ok(*self.actuator.get_or_init(|| params))
    }

    /// `[controller] gains = "designed"`: the actuator with K_P, K_D placed on the rigid fin
    /// at the nominal flight condition by asefin-actuator's `design_pd` (the design of
    /// `asefin actuator --design`), from the section's design spec.
    fn designed_actuator(&self, spec: &PdDesignSpec) -> Result<ActuatorParameters> {
        self.design_actuator(spec, &self.flight()?).map_err(|e| {
            self.model
                .invalid(
                    "controller",
                    "gains",
                    "designed",
                    &format!("a PD designed on the rigid model at [flight] ({e})"),
                )
                .into()
        })
    }

    /// The actuator with K_P, K_D designed on the rigid fin at `flight` (this pipeline's Mach
    /// number): a gain-scheduled envelope designs one per point with it.
    ///
    /// # Errors
    /// A missing `[actuator]` or `[controller]`; the design's failure (which constraint, what
    /// was required, what was reached).
    pub fn actuator_designed_at(&self, flight: &FlightCondition) -> Result<ActuatorParameters> {
        let (_, c) = self.servo_sections()?;
        self.design_actuator(&c.design_spec(), flight)
    }

    /// The actuator of `[actuator]` with the design's trial gains (K_P = 1, K_D = 0, the
    /// `[controller]` filter): what does not depend on the gains (the motor's limits, the stall
    /// torque) even where no PD could be designed.
    ///
    /// # Errors
    /// A missing `[actuator]` or `[controller]`, invalid actuator parameters.
    pub fn actuator_with_trial_gains(&self) -> Result<ActuatorParameters> {
        let (a, c) = self.servo_sections()?;
        Ok(a.parameters(asefin_actuator::PdController::new(
            1.0,
            0.0,
            c.derivative_time_constant,
        )?)?)
    }

    /// The `[actuator]` and `[controller]` sections, or the error naming the missing one.
    fn servo_sections(
        &self,
    ) -> Result<(
        &crate::model::ActuatorSection,
        &crate::model::ControllerSection,
    )> {
        let a = self
            .model
            .actuator
            .as_ref()
            .ok_or_else(|| self.model.missing("actuator", "for the servo actuator"))?;
        let c = self
            .model
            .controller
            .as_ref()
            .ok_or_else(|| self.model.missing("controller", "for the servo actuator"))?;
        Ok((a, c))
    }

    fn design_actuator(
        &self,
        spec: &PdDesignSpec,
        flight: &FlightCondition,
    ) -> Result<ActuatorParameters> {
        let trial = self.actuator_with_trial_gains()?;
        let rigid = self.rigid_fin_at(flight)?;
        let design = asefin_actuator::design::design_pd(&trial, &rigid, spec)?;
        Ok(ActuatorParameters {
            controller: design.controller,
            ..trial
        })
    }

    /// The rigid fin with steady aerodynamics at `flight`: J_fin = M_cc and the hinge
    /// stiffness q·Re Q_cc(k = 0) (the PD design model, FWTF1).
    pub fn rigid_fin_at(&self, flight: &FlightCondition) -> Result<RigidFin> {
        let hinge = self.modal()?.hinge_mode_index();
        let q0 = self
            .rfa()?
            .approximation()
            .evaluate(asefin_core::c64::new(0.0, 0.0));
        Ok(RigidFin::from_gaf(
            self.modal()?.m_cc(),
            flight.dynamic_pressure(),
            q0[(hinge, hinge)].re,
        ))
    }

    /// The closed loop of `topology` at the nominal flight condition.
    pub fn topology(&self, topology: Topology) -> Result<ActuatorLoop> {
        self.topology_at(topology, &self.flight()?)
    }

    /// The closed loop of `topology` at any flight condition.
    pub fn topology_at(
        &self,
        topology: Topology,
        flight: &FlightCondition,
    ) -> Result<ActuatorLoop> {
        let aero = match topology {
            Topology::Rigid => None,
            Topology::Aem1 | Topology::Aem2 => Some(self.aeroelastic_at(flight)?),
        };
        self.topology_with(topology, flight, aero.as_ref())
    }

    /// The closed loop of `topology` at `flight` on an aeroelastic state space already
    /// assembled there (`aero`, needed by AEM1 and AEM2; assembled when `None`): a study point
    /// assembles it once for all its loops. `aero` must be [`Pipeline::aeroelastic_at`] of the
    /// same `flight` (the rigid loop takes its steady aerodynamics from `flight`).
    pub fn topology_with(
        &self,
        topology: Topology,
        flight: &FlightCondition,
        aero: Option<&StateSpace>,
    ) -> Result<ActuatorLoop> {
        self.topology_flown_with(&self.actuator_parameters()?, topology, flight, aero)
    }

    /// [`Pipeline::topology_with`] with the actuator and controller `params` in place of the
    /// model's (a gain-scheduled point's own design).
    pub fn topology_flown_with(
        &self,
        params: &ActuatorParameters,
        topology: Topology,
        flight: &FlightCondition,
        aero: Option<&StateSpace>,
    ) -> Result<ActuatorLoop> {
        self.with_fin_model(topology, flight, aero, |fin| {
            Ok(build_topology(params, topology, fin)?)
        })
    }

    /// The closed-loop poles of `topology` at `flight` \[1/s\] (`aero` as for
    /// [`Pipeline::topology_with`]), by asefin-actuator's `closed_loop_poles`: the loop without
    /// its forward path and extra outputs, what a stability point of a sweep needs.
    pub fn closed_loop_poles_with(
        &self,
        topology: Topology,
        flight: &FlightCondition,
        aero: Option<&StateSpace>,
    ) -> Result<Vec<asefin_core::c64>> {
        let params = self.actuator_parameters()?;
        self.with_fin_model(topology, flight, aero, |fin| {
            Ok(closed_loop_poles(&params, topology, fin)?)
        })
    }

    /// The state matrix of `topology`'s closed loop flown with `params` at `flight` (that of
    /// [`Pipeline::topology_flown_with`], built without the forward path): what a flutter scan
    /// of the loop solves at each velocity.
    pub fn closed_loop_matrix_flown_with(
        &self,
        params: &ActuatorParameters,
        topology: Topology,
        flight: &FlightCondition,
    ) -> Result<asefin_core::Mat<f64>> {
        self.with_fin_model(topology, flight, None, |fin| {
            Ok(closed_loop_matrix(params, topology, fin)?)
        })
    }

    /// Calls `f` with the fin model `topology` closes around at `flight`: the rigid fin with
    /// its steady aerodynamics, or the aeroelastic state space (`aero`, assembled when `None`).
    fn with_fin_model<R>(
        &self,
        topology: Topology,
        flight: &FlightCondition,
        aero: Option<&StateSpace>,
        f: impl FnOnce(FinModel<'_>) -> Result<R>,
    ) -> Result<R> {
        match (topology, aero) {
            (Topology::Rigid, _) => f(FinModel::Rigid(self.rigid_fin_at(flight)?)),
            (Topology::Aem1 | Topology::Aem2, Some(aero)) => f(FinModel::Aeroelastic(aero)),
            (Topology::Aem1 | Topology::Aem2, None) => {
                let aero = self.aeroelastic_at(flight)?;
                f(FinModel::Aeroelastic(&aero))
            }
        }
    }
}
