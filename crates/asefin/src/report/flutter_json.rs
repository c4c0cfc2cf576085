//! `asefin flutter --json`: one schema whatever the model. A model file's velocity sweep, a
//! deck's FLUTTER conditions and a `[flutter]` schedule all print every crossing under
//! `flutter` and `divergence` (each crossing carrying its whole flight condition) and the
//! conditions analysed under `conditions` (one for a model file's sweep).

use asefin_analysis::{
    DampingConvention, FlutterCrossing, FlutterMethod, FlutterReport, MatchedPoint,
    MatchedPointSearch,
};
use serde::Serialize;

/// `asefin flutter --json`.
#[derive(Debug, Clone, Serialize)]
pub struct FlutterJson {
    /// The method: `state-space` (root locus) or `pk`.
    pub method: FlutterMethod,
    /// The damping convention of the branches (the crossings are the same in every one).
    pub damping_convention: DampingConvention,
    /// Every flutter onset, condition by condition.
    pub flutter: Vec<FlutterCrossing>,
    /// Every static divergence point, condition by condition.
    pub divergence: Vec<FlutterCrossing>,
    /// The conditions analysed, in order.
    pub conditions: Vec<FlutterConditionJson>,
    /// Reference density of the density ratios (a `[flutter]` schedule, a deck's RHOREF)
    /// [kg/m³].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_density: Option<f64>,
    /// The matched point (`--matched`, when the iteration found one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub matched_point: Option<MatchedPoint>,
    /// How the matched-point iteration ended (`--matched`): `{"outcome": "matched", …}` with
    /// the point, or `{"outcome": "no-flutter", "mach", "iteration"}` naming the Mach number
    /// whose analysis found no flutter in the velocity grid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub matched_point_search: Option<MatchedPointSearch>,
    /// The structural damping ratio ζ of each elastic mode flown [-].
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub structural_damping_ratios: Vec<f64>,
}

/// One condition of [`FlutterJson::conditions`].
#[derive(Debug, Clone, Serialize)]
pub struct FlutterConditionJson {
    /// Air density ρ of the sweep [kg/m³] (`null` for a model file's sweep at changing
    /// density, a matched iteration).
    pub density: Option<f64>,
    /// Density ratio ρ / reference density (a schedule's or deck's condition) [-].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density_ratio: Option<f64>,
    /// Mach number of the aerodynamics [-].
    pub mach: f64,
    /// Nastran's method of the condition (`PK`, `PKNL`, `K`, `KE`), for a deck or schedule.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nastran_method: Option<String>,
    /// The sweep's velocities \[m/s\] (first and last of a model file's grid, or the list).
    pub velocities: Vec<f64>,
    /// Flutter onsets of this condition.
    pub flutter: Vec<FlutterCrossing>,
    /// Divergence points of this condition.
    pub divergence: Vec<FlutterCrossing>,
}

impl FlutterConditionJson {
    /// The condition of `report` at `density`, `mach` over `velocities`.
    pub fn new(
        report: &FlutterReport,
        density: Option<f64>,
        mach: f64,
        velocities: Vec<f64>,
    ) -> Self {
        Self {
            density,
            density_ratio: None,
            mach,
            nastran_method: None,
            velocities,
            flutter: report.flutter.clone(),
            divergence: report.divergence.clone(),
        }
    }
}

impl FlutterJson {
    /// The report of a model file's velocity sweep `result` over `velocities` (the flight
    /// air of `pipeline`, the GAF's Mach number): `asefin flutter --json` and the Python
    /// `Model.flutter`.
    ///
    /// # Errors
    /// The pipeline's flight air or Mach number.
    pub fn of_sweep(
        pipeline: &crate::Pipeline,
        result: &asefin_analysis::FlutterAnalysis,
        velocities: &crate::analyses::VelocityGrid,
    ) -> crate::pipeline::Result<Self> {
        let condition = FlutterConditionJson::new(
            &result.report,
            Some(pipeline.flight_atmosphere()?.density),
            pipeline.mach()?,
            vec![velocities.start, velocities.stop],
        );
        let mut json = Self::new(
            result.report.method,
            result.report.damping_convention,
            vec![condition],
        );
        json.structural_damping_ratios = result.report.structural_damping_ratios.clone();
        Ok(json)
    }

    /// The report of `conditions` by `method`, damping in `damping`.
    pub fn new(
        method: FlutterMethod,
        damping: DampingConvention,
        conditions: Vec<FlutterConditionJson>,
    ) -> Self {
        Self {
            method,
            damping_convention: damping,
            flutter: conditions.iter().flat_map(|c| c.flutter.clone()).collect(),
            divergence: conditions
                .iter()
                .flat_map(|c| c.divergence.clone())
                .collect(),
            conditions,
            reference_density: None,
            matched_point: None,
            matched_point_search: None,
            structural_damping_ratios: Vec::new(),
        }
    }
}
