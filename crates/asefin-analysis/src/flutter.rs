//! Flutter and divergence from the state-space aeroelastic system: the root locus of
//! ż = A(U) z against velocity, branches tracked by eigenvector correlation.
//!
//! The model is any closure U ↦ A(U) (for the hinge-held fin, the A of the Karpel state space,
//! eq 11 of the paper, with ζ_c = 0, built from M̄ = M − (ρb²/2)A₂, C̄ = C − (ρbU/2)A₁,
//! K̄ = K − (ρU²/2)A₀ and the lag roots (U/b)β_n; or the closed-loop ASE system). Along the
//! velocity grid every branch keeps the label of the in-vacuo mode it starts from
//! ([`crate::tracking`]). A flutter point is a branch with Im λ > 0 whose damping
//! g = 2 Re λ/|λ| changes sign from − to +; it is refined by Brent's method on Re λ(U).
//! A divergence point is a sign change of det A(U) = Π λ_i (a real eigenvalue through zero);
//! it is refined by bisection. Both to `velocity_tolerance` (default 10⁻³ m/s).
//!
//! [`first_flutter_crossing`] is the cheaper search of studies (Monte Carlo samples, parameter
//! sweeps), which want only the lowest flutter speed: no eigenvectors and no tracking. It
//! scans the velocity grid upward for the first interval where the largest damping of the
//! oscillatory roots, g_max(U) = max_{Im λ > 0} 2 Re λ/|λ|, goes from − to +, refines
//! max_{Im λ > 0} Re λ(U) = 0 on that interval by Brent's method to the same tolerance and
//! stops there. It finds what the tracked locus lists first whenever the lowest onset is the
//! first upward crossing of g_max on the grid; a root already unstable at the first velocity
//! (or a hump mode still unstable) hides a later onset of another root until it restabilizes.

use crate::damping::DampingConvention;
use crate::error::{AnalysisError, Result, check_increasing, check_positive};
use crate::flight::FlightSchedule;
use crate::roots::{bisect_switch, brent, brent_from};
use crate::tracking::{
    BranchState, Candidate, ModeLabels, assign, candidates, cost, damping_g, initial_assignment,
    modal_assurance, onset_brackets, reference_scale,
};
use asefin_core::flight::FlightCondition;
use asefin_core::linalg;
use asefin_core::{Mat, c64};
use serde::{Deserialize, Serialize};
use std::fmt::Display;
use std::ops::Range;

/// Which flutter method produced a result.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FlutterMethod {
    /// Eigenvalues of the state-space aeroelastic system (RFA-based).
    #[serde(rename = "state-space")]
    StateSpace,
    /// The p-k method on the tabulated Q(k).
    #[serde(rename = "pk")]
    Pk,
}

impl FlutterMethod {
    /// The method in the field's words: `root locus` (state space) or `p-k`.
    pub fn label(self) -> &'static str {
        match self {
            Self::StateSpace => "root locus",
            Self::Pk => "p-k",
        }
    }
}

pub use asefin_core::atmosphere::SEA_LEVEL_DENSITY;

/// A flutter or divergence point (the CLI's JSON record) with the whole flight condition at
/// the crossing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlutterCrossing {
    /// Velocity U at the crossing (true airspeed) \[m/s\].
    pub velocity: f64,
    /// Frequency Im λ / 2π at the crossing \[Hz\] (0 for divergence).
    pub frequency_hz: f64,
    /// Label of the in-vacuo mode the branch starts from.
    pub mode: String,
    /// Dynamic pressure q = ρU²/2 at the crossing \[Pa\].
    pub dynamic_pressure: f64,
    /// Geometric altitude h of the ISA state \[m\], when the schedule has one.
    pub altitude: Option<f64>,
    /// Air density ρ [kg/m³].
    pub density: f64,
    /// Mach number of the flight U/a [-], when the speed of sound is known.
    pub flight_mach: Option<f64>,
    /// Mach number of the aerodynamics [-] (the GAF table's in a fixed-Mach analysis, U/a on
    /// a matched-point schedule).
    pub aero_mach: Option<f64>,
    /// Equivalent airspeed U·√(ρ/ρ₀), ρ₀ = [`SEA_LEVEL_DENSITY`] \[m/s\].
    pub equivalent_airspeed: f64,
}

impl FlutterCrossing {
    /// The crossing of branch `mode` at the flight condition `point` with frequency
    /// `frequency_hz` \[Hz\].
    pub fn at(point: &FlightCondition, frequency_hz: f64, mode: String) -> Self {
        Self {
            velocity: point.velocity,
            frequency_hz,
            mode,
            dynamic_pressure: point.dynamic_pressure(),
            altitude: point.altitude,
            density: point.density,
            flight_mach: point.flight_mach(),
            aero_mach: point.mach,
            equivalent_airspeed: point.equivalent_airspeed(),
        }
    }
}

/// Flutter and divergence points of one analysis, each list ordered by velocity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlutterReport {
    /// Flutter onsets (damping of an oscillatory branch crosses zero upward).
    pub flutter: Vec<FlutterCrossing>,
    /// Static divergence points (a real root through zero).
    pub divergence: Vec<FlutterCrossing>,
    /// The method used.
    pub method: FlutterMethod,
    /// The convention of the damping reported in the branches (the crossings are the same in
    /// every convention).
    #[serde(default)]
    pub damping_convention: DampingConvention,
    /// The structural damping ratio ζ of each elastic mode the analysis flew [-] (set by the
    /// caller that knows the modal model; empty when not given).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub structural_damping_ratios: Vec<f64>,
}

impl FlutterReport {
    /// The lowest-speed flutter point, if any.
    pub fn first_flutter(&self) -> Option<&FlutterCrossing> {
        self.flutter.first()
    }

    /// The lowest-speed divergence point, if any.
    pub fn first_divergence(&self) -> Option<&FlutterCrossing> {
        self.divergence.first()
    }
}

/// One point of a V-g-f branch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BranchPoint {
    /// Velocity U \[m/s\].
    pub velocity: f64,
    /// Dynamic pressure q \[Pa\].
    pub dynamic_pressure: f64,
    /// Mach number of the aerodynamics [-].
    pub mach: f64,
    /// Re λ [1/s].
    pub eigenvalue_real: f64,
    /// Im λ \[rad/s\].
    pub eigenvalue_imag: f64,
    /// Frequency Im λ / 2π \[Hz\].
    pub frequency_hz: f64,
    /// Damping g [-] (positive: unstable) in the report's [`DampingConvention`]: 2 Re λ / |λ|
    /// by default, 2 Re λ / Im λ for Nastran's.
    pub damping: f64,
    /// Reduced frequency k = b·Im λ / U [-] (p-k only).
    pub reduced_frequency: Option<f64>,
}

impl BranchPoint {
    pub(crate) fn new(
        point: &FlightCondition,
        lambda: c64,
        reduced_frequency: Option<f64>,
    ) -> Self {
        Self {
            velocity: point.velocity,
            dynamic_pressure: point.dynamic_pressure(),
            // Schedules always set the Mach number of the aerodynamics.
            mach: point.mach.unwrap_or(f64::NAN),
            eigenvalue_real: lambda.re,
            eigenvalue_imag: lambda.im,
            frequency_hz: lambda.im / (2.0 * std::f64::consts::PI),
            damping: damping_g(lambda),
            reduced_frequency,
        }
    }

    /// The eigenvalue λ [1/s].
    pub fn eigenvalue(&self) -> c64 {
        c64::new(self.eigenvalue_real, self.eigenvalue_imag)
    }
}

/// A tracked root-locus / V-g-f branch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeBranch {
    /// Label of the in-vacuo mode the branch starts from.
    pub mode: String,
    /// Points in increasing velocity.
    pub points: Vec<BranchPoint>,
}

/// Full result of a flutter analysis: the crossings and the V-g-f branches.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlutterAnalysis {
    /// Flutter and divergence points.
    pub report: FlutterReport,
    /// Tracked branches (one per in-vacuo mode).
    pub branches: Vec<ModeBranch>,
}

impl FlutterAnalysis {
    /// The analysis of a sweep by `method`: the crossings (flutter sorted by velocity,
    /// divergence as found) and one branch per mode of `labels`, its point at each of the
    /// `velocities` sweep velocities given by `point(velocity index, mode index)`.
    pub(crate) fn assemble(
        method: FlutterMethod,
        labels: &ModeLabels,
        (mut flutter, divergence): (Vec<FlutterCrossing>, Vec<FlutterCrossing>),
        velocities: usize,
        point: impl Fn(usize, usize) -> BranchPoint,
    ) -> Self {
        flutter.sort_by(|a, b| a.velocity.total_cmp(&b.velocity));
        let branches = labels
            .names
            .iter()
            .enumerate()
            .map(|(i, name)| ModeBranch {
                mode: name.clone(),
                points: (0..velocities).map(|k| point(k, i)).collect(),
            })
            .collect();
        FlutterAnalysis {
            report: FlutterReport {
                flutter,
                divergence,
                method,
                damping_convention: DampingConvention::Asefin,
                structural_damping_ratios: Vec::new(),
            },
            branches,
        }
    }

    /// Reports the damping of every branch point in `convention` (recomputed from its
    /// eigenvalue) and records the convention in the report. `semichord` \[m\] gives
    /// Nastran's real-root value 2bσ/(U ln 2) (NaN without it). The crossings, found on
    /// Re λ(U), are unchanged.
    pub fn with_damping_convention(
        mut self,
        convention: DampingConvention,
        semichord: Option<f64>,
    ) -> Self {
        for b in &mut self.branches {
            for p in &mut b.points {
                p.damping = convention.damping_at(p.eigenvalue(), p.velocity, semichord);
            }
        }
        self.report.damping_convention = convention;
        self
    }
}

/// Options of the state-space flutter analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpaceFlutterOptions {
    /// Rows of the state vector holding the structural displacements (the coordinates of
    /// `labels.shapes`), e.g. `0..n_s` for the Karpel state [ζ_s, ζ̇_s, lags].
    pub displacement_states: Range<usize>,
    /// Names and in-vacuo shapes of the tracked modes.
    pub labels: ModeLabels,
    /// Tolerance of refined crossings \[m/s\].
    pub velocity_tolerance: f64,
    /// A velocity step is halved (at most `max_subdivisions` times) while some branch
    /// matches with MAC below `min_mac` or jumps by more than `max_relative_jump`·|λ|.
    pub max_subdivisions: usize,
    /// Minimum eigenvector correlation accepted without subdividing the step [-].
    pub min_mac: f64,
    /// Largest eigenvalue jump per step accepted without subdividing, relative to |λ| + ω_ref.
    pub max_relative_jump: f64,
    /// Damping |g| below which a sign change is treated as round-off [-].
    pub damping_tolerance: f64,
    /// Stop the sweep at the first grid velocity at or above this one \[m/s\] by which some
    /// branch has a flutter onset (`None`: sweep the whole grid). Tracking is causal, so the
    /// lowest flutter crossing and every branch point up to the stop are those of the whole
    /// sweep; the grid beyond is not solved, and later crossings are not listed. For a caller
    /// that reads only the first crossing and the damping up to a flight speed (the envelope).
    pub stop_after_first_onset: Option<f64>,
}

impl StateSpaceFlutterOptions {
    /// Defaults: 10⁻³ m/s, 6 subdivisions, MAC ≥ 0.8, jump ≤ 0.2, |g| tolerance 10⁻⁹, the
    /// whole grid swept.
    pub fn new(displacement_states: Range<usize>, labels: ModeLabels) -> Self {
        Self {
            displacement_states,
            labels,
            velocity_tolerance: 1e-3,
            max_subdivisions: 6,
            min_mac: 0.8,
            max_relative_jump: 0.2,
            damping_tolerance: 1e-9,
            stop_after_first_onset: None,
        }
    }
}

/// Evaluates the model closure and checks its matrix.
fn system_at<F, E>(
    system: &F,
    schedule: &FlightSchedule,
    velocity: f64,
    min_size: usize,
) -> Result<(FlightCondition, Mat<f64>)>
where
    F: Fn(&FlightCondition) -> std::result::Result<Mat<f64>, E>,
    E: Display,
{
    let point = schedule.at_velocity(velocity)?;
    let a = system(&point).map_err(|e| AnalysisError::Model {
        at: format!("U = {velocity} m/s"),
        message: e.to_string(),
    })?;
    if a.nrows() != a.ncols() || a.nrows() < min_size {
        return Err(AnalysisError::DimensionMismatch {
            what: format!("system matrix at U = {velocity} m/s"),
            expected: format!("square, at least {min_size}x{min_size}"),
            found: format!("{}x{}", a.nrows(), a.ncols()),
        });
    }
    Ok((point, a))
}

/// Tracks one branch from a known state `from` (at velocity `from.velocity`, with the next
/// known eigenvalue `to_lambda` at `to_velocity`) to velocity `u`: the candidate of least
/// tracking cost against the linear interpolation of λ.
pub(crate) fn track_single(
    cands: &[Candidate],
    from: &BranchState,
    to_velocity: f64,
    to_lambda: c64,
    u: f64,
    omega_ref: f64,
) -> Option<usize> {
    let t = if to_velocity != from.velocity {
        (u - from.velocity) / (to_velocity - from.velocity)
    } else {
        0.0
    };
    let predicted = from.lambda + (to_lambda - from.lambda) * t;
    let scale = from.lambda.norm() + omega_ref;
    cands
        .iter()
        .enumerate()
        .map(|(j, c)| (j, cost(&from.shape, predicted, scale, c)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(j, _)| j)
}

/// Root locus of the state-space aeroelastic system over `velocities` \[m/s\] (strictly
/// increasing), with mode tracking and refined flutter and divergence points.
///
/// `system` returns A(U) for a flight point (its error is reported with the velocity).
///
/// ```
/// use asefin_analysis::{FlightSchedule, ModeLabels, StateSpaceFlutterOptions, state_space_flutter};
/// use asefin_core::Mat;
/// // One mode ẍ + c(U) ẋ + ω² x = 0 with c(U) = 2ζω(1 − U/100): flutter at 100 m/s.
/// let w = 10.0_f64;
/// let system = |p: &asefin_analysis::FlightCondition| -> Result<Mat<f64>, String> {
///     let c = 0.1 * w * (1.0 - p.velocity / 100.0);
///     Ok(Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-w * w, -c]][i][j]))
/// };
/// let schedule = FlightSchedule::Fixed { density: 1.225, mach: 0.5 };
/// let velocities: Vec<f64> = (0..=15).map(|i| 10.0 * i as f64).collect();
/// let options = StateSpaceFlutterOptions::new(0..1, ModeLabels::modal(["mode 1"]));
/// let result = state_space_flutter(system, &schedule, &velocities, &options).unwrap();
/// let f = &result.report.flutter[0];
/// assert!((f.velocity - 100.0).abs() < 0.01);
/// assert_eq!(f.mode, "mode 1");
/// ```
///
/// # Errors
/// Empty or non-increasing velocities, a bad schedule, a model error, or fewer eigenvalues
/// than tracked modes.
pub fn state_space_flutter<F, E>(
    system: F,
    schedule: &FlightSchedule,
    velocities: &[f64],
    options: &StateSpaceFlutterOptions,
) -> Result<FlutterAnalysis>
where
    F: Fn(&FlightCondition) -> std::result::Result<Mat<f64>, E>,
    E: Display,
{
    check_increasing(velocities, "velocities [m/s]", 1)?;
    check_positive(options.velocity_tolerance, "velocity tolerance [m/s]")?;
    schedule.validate()?;
    let disp = options.displacement_states.clone();
    if disp.is_empty() {
        return Err(AnalysisError::Empty {
            what: "displacement states".into(),
            minimum: 1,
        });
    }
    options.labels.validate(disp.len())?;
    let labels = &options.labels;
    let what = "aeroelastic system matrix";

    let (p0, a0) = system_at(&system, schedule, velocities[0], disp.end)?;
    let (c0, s0) = candidates(a0.as_ref(), disp.clone(), what)?;
    let init = initial_assignment(labels, &c0)?;
    let mut branches: Vec<BranchState> = init
        .iter()
        .map(|&j| BranchState {
            lambda: c0[j].lambda,
            previous_lambda: None,
            velocity: velocities[0],
            shape: c0[j].shape.clone(),
        })
        .collect();
    let omega_ref = reference_scale(&branches.iter().map(|b| b.lambda).collect::<Vec<_>>());
    let osc_tol = 1e-9 * omega_ref;
    // The onset brackets of branch i along the accepted points.
    let branch_onsets = |history: &[(FlightCondition, f64, Vec<BranchState>)], i: usize| {
        let g: Vec<f64> = history.iter().map(|h| damping_g(h.2[i].lambda)).collect();
        let osc: Vec<bool> = history.iter().map(|h| h.2[i].lambda.im > osc_tol).collect();
        onset_brackets(&g, &osc, options.damping_tolerance)
    };

    // Accepted points: (flight point, det sign, branch states).
    let mut history: Vec<(FlightCondition, f64, Vec<BranchState>)> =
        vec![(p0, s0, branches.clone())];
    for w in velocities.windows(2) {
        let min_step = (w[1] - w[0]) / f64::powi(2.0, options.max_subdivisions as i32);
        let mut targets = vec![w[1]];
        let mut current = w[0];
        while let Some(&u) = targets.last() {
            let (p, a) = system_at(&system, schedule, u, disp.end)?;
            let (cands, sign) = candidates(a.as_ref(), disp.clone(), what)?;
            let matched = assign(&branches, &cands, u, omega_ref)?;
            let acceptable = matched.iter().zip(&branches).all(|(&(j, mac), b)| {
                let jump = (cands[j].lambda - b.predict(u)).norm() / (b.lambda.norm() + omega_ref);
                mac >= options.min_mac && jump <= options.max_relative_jump
            });
            if acceptable || u - current <= min_step * 1.000_001 {
                for (b, &(j, _)) in branches.iter_mut().zip(&matched) {
                    b.previous_lambda = Some((b.velocity, b.lambda));
                    b.velocity = u;
                    b.lambda = cands[j].lambda;
                    b.shape.clone_from(&cands[j].shape);
                }
                history.push((p, sign, branches.clone()));
                current = u;
                targets.pop();
            } else {
                targets.push(0.5 * (current + u));
            }
        }
        if options
            .stop_after_first_onset
            .is_some_and(|stop| w[1] >= stop)
            && (0..labels.names.len()).any(|i| !branch_onsets(&history, i).is_empty())
        {
            break;
        }
    }

    let mut flutter = Vec::new();
    let mut divergence = Vec::new();
    for (i, name) in labels.names.iter().enumerate() {
        for (ia, ib) in branch_onsets(&history, i) {
            let (pa, _, ba) = &history[ia];
            let (pb, _, bb) = &history[ib];
            let (x, y) = (&ba[i], &bb[i]);
            let eval = |u: f64| -> Result<c64> {
                let (_, a) = system_at(&system, schedule, u, disp.end)?;
                let (cands, _) = candidates(a.as_ref(), disp.clone(), what)?;
                let j = track_single(&cands, x, pb.velocity, y.lambda, u, omega_ref).ok_or_else(
                    || AnalysisError::Empty {
                        what: format!("eigenvalues at U = {u} m/s"),
                        minimum: 1,
                    },
                )?;
                Ok(cands[j].lambda)
            };
            let u = brent(
                |u| eval(u).map(|l| l.re),
                pa.velocity,
                pb.velocity,
                options.velocity_tolerance,
            )?;
            let lambda = eval(u)?;
            let point = schedule.at_velocity(u)?;
            flutter.push(FlutterCrossing::at(
                &point,
                lambda.im / (2.0 * std::f64::consts::PI),
                name.clone(),
            ));
        }
    }
    for pair in history.windows(2) {
        let (pa, sa, ba) = &pair[0];
        let (pb, sb, _) = &pair[1];
        if sa != sb && *sa != 0.0 && *sb != 0.0 {
            let positive_at_a = *sa > 0.0;
            let u = bisect_switch(
                |u| {
                    let (_, a) = system_at(&system, schedule, u, disp.end)?;
                    let (_, s) = candidates(a.as_ref(), disp.clone(), what)?;
                    Ok((s > 0.0) == positive_at_a)
                },
                pa.velocity,
                pb.velocity,
                options.velocity_tolerance,
            )?;
            let (point, a) = system_at(&system, schedule, u, disp.end)?;
            let (cands, _) = candidates(a.as_ref(), disp.clone(), what)?;
            let mode = divergence_label(&cands, ba, labels);
            divergence.push(FlutterCrossing::at(&point, 0.0, mode));
        }
    }
    Ok(FlutterAnalysis::assemble(
        FlutterMethod::StateSpace,
        labels,
        (flutter, divergence),
        history.len(),
        |k, i| {
            let (p, _, bs) = &history[k];
            BranchPoint::new(p, bs[i].lambda, None)
        },
    ))
}

/// Label of a divergence: the branch whose last shape correlates best with the eigenvector of
/// the eigenvalue nearest zero.
pub(crate) fn divergence_label(
    cands: &[Candidate],
    branches: &[BranchState],
    labels: &ModeLabels,
) -> String {
    let Some(zero) = cands
        .iter()
        .min_by(|a, b| a.lambda.norm().total_cmp(&b.lambda.norm()))
    else {
        return String::new();
    };
    branches
        .iter()
        .enumerate()
        .map(|(i, b)| (i, modal_assurance(&b.shape, &zero.shape)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or_else(String::new, |(i, _)| labels.names[i].clone())
}

/// Options of [`first_flutter_crossing`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstCrossingOptions {
    /// Tolerance of the refined crossing \[m/s\].
    pub velocity_tolerance: f64,
    /// Damping |g| below which a grid point is treated as on the crossing (neither stable nor
    /// unstable) [-].
    pub damping_tolerance: f64,
}

impl Default for FirstCrossingOptions {
    /// As [`StateSpaceFlutterOptions::new`]: 10⁻³ m/s, |g| tolerance 10⁻⁹.
    fn default() -> Self {
        Self {
            velocity_tolerance: 1e-3,
            damping_tolerance: 1e-9,
        }
    }
}

/// The oscillatory roots (Im λ > `osc_tol`) of A at one velocity, reduced to what the
/// first-crossing search needs: the largest damping g, and the root of largest Re λ.
struct Spectrum {
    /// max 2 Re λ/|λ| over the oscillatory roots, `None` without any.
    max_damping: Option<f64>,
    /// The oscillatory root of largest Re λ.
    least_stable: Option<c64>,
}

/// The oscillatory roots (Im λ > `osc_tol`) of `eigenvalues`: their largest damping and least
/// stable root.
fn classify_spectrum(eigenvalues: &[c64], osc_tol: f64) -> Spectrum {
    let mut max_damping: Option<f64> = None;
    let mut least_stable: Option<c64> = None;
    for &l in eigenvalues.iter().filter(|l| l.im > osc_tol) {
        let g = damping_g(l);
        max_damping = Some(max_damping.map_or(g, |m| m.max(g)));
        if least_stable.is_none_or(|m| l.re > m.re) {
            least_stable = Some(l);
        }
    }
    Spectrum {
        max_damping,
        least_stable,
    }
}

/// The lowest flutter speed of ż = A(U) z on `velocities` \[m/s\] (strictly increasing) by
/// eigenvalues alone, or `None` when no oscillatory root becomes unstable on the grid.
///
/// The grid is scanned upward. A point is stable when g_max = max 2 Re λ/|λ| over the
/// oscillatory roots (Im λ > 10⁻⁹·max|λ| of the first point) is below −`damping_tolerance`,
/// unstable above +`damping_tolerance`, on the crossing in between. The first unstable point
/// preceded by a stable one (with only on-crossing points between, all with oscillatory
/// roots) brackets the crossing; max Re λ over the oscillatory roots, continuous in U, is
/// refined to zero there by Brent's method to `velocity_tolerance`, and the search stops: the
/// grid beyond is never solved. The frequency is Im λ/2π of the least stable root at the
/// crossing. The result's `mode` is empty: without eigenvectors the roots carry no labels.
///
/// Roots that are unstable from the first velocity, and hump modes (a root that goes unstable
/// and returns), are seen on the grid only: a hump between two grid points is missed (as by
/// [`state_space_flutter`], which adds points only where its tracking needs them), a hump
/// over a grid point is reported by its onset, and while it is unstable the onset of another
/// root is not seen. Static divergence (a real root through zero) is not looked for.
///
/// ```
/// use asefin_analysis::{FirstCrossingOptions, FlightSchedule, first_flutter_crossing};
/// use asefin_core::Mat;
/// // One mode ẍ + c(U) ẋ + ω² x = 0 with c(U) = 2ζω(1 − U/100): flutter at 100 m/s.
/// let w = 10.0_f64;
/// let system = |p: &asefin_analysis::FlightCondition| -> Result<Mat<f64>, String> {
///     let c = 0.1 * w * (1.0 - p.velocity / 100.0);
///     Ok(Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-w * w, -c]][i][j]))
/// };
/// let schedule = FlightSchedule::Fixed { density: 1.225, mach: 0.5 };
/// let velocities: Vec<f64> = (0..=15).map(|i| 10.0 * i as f64).collect();
/// let f = first_flutter_crossing(system, &schedule, &velocities, &FirstCrossingOptions::default())
///     .unwrap()
///     .unwrap();
/// assert!((f.velocity - 100.0).abs() < 0.01);
/// assert!((f.frequency_hz * 2.0 * std::f64::consts::PI - w).abs() < 1e-6);
/// ```
///
/// # Errors
/// Empty or non-increasing velocities, a non-positive tolerance, a bad schedule, a model error
/// or a non-square matrix, an eigenvalue iteration that does not converge.
pub fn first_flutter_crossing<F, E>(
    system: F,
    schedule: &FlightSchedule,
    velocities: &[f64],
    options: &FirstCrossingOptions,
) -> Result<Option<FlutterCrossing>>
where
    F: Fn(&FlightCondition) -> std::result::Result<Mat<f64>, E>,
    E: Display,
{
    Ok(first_crossing_scan(system, schedule, velocities, f64::NEG_INFINITY, options)?.crossing)
}

/// What [`first_crossing_scan`] found: the first flutter crossing, and the least damping on the
/// grid up to a velocity.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstCrossingScan {
    /// The lowest flutter crossing (as [`first_flutter_crossing`]).
    pub crossing: Option<FlutterCrossing>,
    /// The least damping −g_max = min over the grid velocities ≤ `damping_up_to` of
    /// −max 2 Re λ/|λ| over the oscillatory roots [-] (positive = damped); `None` when no grid
    /// velocity that was solved lies there (the scan stops at the first crossing, where the
    /// damping is already ≤ 0).
    pub least_damping: Option<f64>,
    /// An oscillatory root is unstable at the first velocity already (then no crossing can be
    /// bracketed from below: the system is unstable from the start of the sweep).
    pub unstable_from_start: bool,
}

/// [`first_flutter_crossing`], also recording the least damping on the grid velocities up to
/// `damping_up_to` \[m/s\] (a closed loop's damping requirement up to the flight speed), from the
/// same eigenvalues.
///
/// # Errors
/// As [`first_flutter_crossing`].
pub fn first_crossing_scan<F, E>(
    system: F,
    schedule: &FlightSchedule,
    velocities: &[f64],
    damping_up_to: f64,
    options: &FirstCrossingOptions,
) -> Result<FirstCrossingScan>
where
    F: Fn(&FlightCondition) -> std::result::Result<Mat<f64>, E>,
    E: Display,
{
    check_increasing(velocities, "velocities [m/s]", 1)?;
    check_positive(options.velocity_tolerance, "velocity tolerance [m/s]")?;
    schedule.validate()?;
    let what = "aeroelastic system matrix";
    let eigenvalues_at = |u: f64| -> Result<Vec<c64>> {
        let (_, a) = system_at(&system, schedule, u, 1)?;
        Ok(linalg::eigenvalues(a.as_ref(), what)?)
    };
    // The first point's eigenvalues set the oscillation threshold and are its spectrum.
    let first = eigenvalues_at(velocities[0])?;
    let scale = first.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let osc_tol = 1e-9 * if scale > 0.0 { scale } else { 1.0 };
    let spectrum_at =
        |u: f64| -> Result<Spectrum> { Ok(classify_spectrum(&eigenvalues_at(u)?, osc_tol)) };
    let least_stable_re = |s: &Spectrum, u: f64| -> Result<f64> {
        s.least_stable
            .map(|l| l.re)
            .ok_or_else(|| AnalysisError::Empty {
                what: format!("oscillatory eigenvalues at U = {u} m/s"),
                minimum: 1,
            })
    };
    let tol = options.damping_tolerance;
    // The last stable grid point and its spectrum (the bracket's lower end).
    let mut last_stable: Option<(f64, Spectrum)> = None;
    let mut least_damping: Option<f64> = None;
    let mut unstable_from_start = false;
    for (k, &u) in velocities.iter().enumerate() {
        let spectrum = if k == 0 {
            classify_spectrum(&first, osc_tol)
        } else {
            spectrum_at(u)?
        };
        let g = spectrum.max_damping;
        if k == 0 {
            unstable_from_start = g.is_some_and(|g| g > tol);
        }
        if let Some(g) = g
            && u <= damping_up_to * (1.0 + 1e-12)
        {
            least_damping = Some(least_damping.map_or(-g, |d: f64| d.min(-g)));
        }
        match g {
            None => last_stable = None,
            Some(g) if g < -tol => last_stable = Some((u, spectrum)),
            Some(g) if g > tol => {
                if let Some((ua, stable)) = last_stable.take() {
                    // Brent from the grid's own end values; its iterates are kept, since the
                    // crossing it returns is one of them (or a bracket end).
                    let mut iterates: Vec<(f64, Spectrum)> = Vec::new();
                    let re = |v: f64| -> Result<f64> {
                        let s = spectrum_at(v)?;
                        let r = least_stable_re(&s, v)?;
                        iterates.push((v, s));
                        Ok(r)
                    };
                    let crossing = brent_from(
                        re,
                        (ua, least_stable_re(&stable, ua)?),
                        (u, least_stable_re(&spectrum, u)?),
                        options.velocity_tolerance,
                    )?;
                    let at_crossing = match iterates.into_iter().find(|(v, _)| *v == crossing) {
                        Some((_, s)) => s,
                        None if crossing == ua => stable,
                        None if crossing == u => spectrum,
                        None => spectrum_at(crossing)?,
                    };
                    let lambda = at_crossing.least_stable.unwrap_or_default();
                    let point = schedule.at_velocity(crossing)?;
                    return Ok(FirstCrossingScan {
                        crossing: Some(FlutterCrossing::at(
                            &point,
                            lambda.im / (2.0 * std::f64::consts::PI),
                            String::new(),
                        )),
                        least_damping,
                        unstable_from_start,
                    });
                }
            }
            Some(_) => {}
        }
    }
    Ok(FirstCrossingScan {
        crossing: None,
        least_damping,
        unstable_from_start,
    })
}
