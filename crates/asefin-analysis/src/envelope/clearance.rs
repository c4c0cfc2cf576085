//! The clearance of a flight envelope from its computed grid ([`clear_envelope`]): the matched
//! flutter boundary and the EAS margins at constant Mach and constant altitude
//! ([`super::margins`]), the least damping and loop margins inside the envelope, the governing
//! requirement and the worst point, the trajectory against the constant-Mach flutter EAS line
//! (never interpolated across the transonic gap), and the verdict.

use super::checks::{
    ClearanceRequirements, EnvelopeTopology, GainSchedule, LoopMargin, PointCheck,
};
use super::geometry::{FlightEnvelope, equivalent_airspeed_at};
use super::margins::{self, EasMargin, GridFlutter};
use super::point::EnvelopePoint;
use serde::{Deserialize, Serialize};

/// A flown path (`[envelope.trajectory]` of a model file): time \[s\], Mach [-] and altitude
/// \[m\] per sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trajectory {
    /// Time of each sample \[s\], increasing.
    pub time: Vec<f64>,
    /// Flight Mach number of each sample [-].
    pub mach: Vec<f64>,
    /// Geometric altitude of each sample \[m\].
    pub altitude: Vec<f64>,
}

/// Wall-clock and summed task times of a run \[s\] (task times add up over threads).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StageTimes {
    /// GAF tables, summed over the Mach tasks \[s\].
    pub gaf_seconds: f64,
    /// RFA and aeroelastic model, summed over the Mach tasks \[s\].
    pub rfa_seconds: f64,
    /// Flutter sweeps (and damping), summed over the point tasks \[s\].
    pub flutter_seconds: f64,
    /// AEM1/AEM2 loop margins, summed over the point tasks \[s\].
    pub loop_margin_seconds: f64,
    /// Wall clock of the modes \[s\].
    pub modes_wall_seconds: f64,
    /// Wall clock of the per-Mach stage (GAF + RFA, parallel) \[s\].
    pub mach_stage_wall_seconds: f64,
    /// Wall clock of the per-point stage (flutter + margins, parallel) \[s\].
    pub point_stage_wall_seconds: f64,
}

/// The `method` of a grid Mach of the transonic band left without a method.
pub const NOT_ANALYSED: &str = "not analysed";

/// The `method` of a grid Mach whose GAF table is imported (`[[envelope.methods]]`
/// `source = "file"`).
pub const IMPORTED_TABLE: &str = "imported GAF table";

/// The aerodynamic method of one grid Mach.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MachMethod {
    /// Grid Mach [-].
    pub mach: f64,
    /// The method's model-file name, or `"not analysed"` (the transonic band).
    pub method: &'static str,
    /// The imported GAF table's path (`"imported GAF table"`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub path: Option<String>,
    /// Piston theory's Mach factor (`[aero] mach_factor`) when the method is piston theory.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mach_factor: Option<asefin_aero::piston::MachFactor>,
}

impl MachMethod {
    /// Whether the Mach number has aerodynamics (a method or an imported table).
    pub fn analysed(&self) -> bool {
        self.method != NOT_ANALYSED
    }

    /// Whether its aerodynamics are an imported GAF table.
    pub fn imported(&self) -> bool {
        self.method == IMPORTED_TABLE
    }
}

/// One sample of the trajectory against the boundary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrajectoryPoint {
    /// Time \[s\].
    pub time: f64,
    /// Mach [-].
    pub mach: f64,
    /// Altitude \[m\].
    pub altitude: f64,
    /// Equivalent airspeed \[m/s\].
    pub equivalent_airspeed: f64,
    /// Whether the sample lies inside the flight envelope.
    pub inside_envelope: bool,
    /// Flutter EAS at constant Mach, interpolated between the two grid Machs around the
    /// sample (`None` outside the grid or across the transonic gap) \[m/s\].
    pub flutter_equivalent_airspeed: Option<f64>,
    /// EAS_f/EAS − 1 [-].
    pub margin: Option<f64>,
    /// margin ≥ the constant-Mach requirement.
    pub passed: Option<bool>,
}

/// The result of an envelope run (the JSON of `asefin envelope --json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvelopeResult {
    /// Grid Mach numbers [-].
    pub machs: Vec<f64>,
    /// Grid altitudes \[m\].
    pub altitudes: Vec<f64>,
    /// The method of every grid Mach.
    pub methods: Vec<MachMethod>,
    /// The flutter method (`state-space` or `pk`).
    pub flutter_method: crate::FlutterMethod,
    /// The flight envelope analysed.
    pub envelope: FlightEnvelope,
    /// Every grid point, Mach-major (`points[i·altitudes + j]`).
    pub points: Vec<EnvelopePoint>,
    /// The matched flutter boundary: per grid Mach, the altitude \[m\] where U_f = M·a(h)
    /// (`None` when the column does not bracket it).
    pub boundary: Vec<Option<f64>>,
    /// Margins on EAS at constant Mach (every grid Mach inside the envelope).
    pub constant_mach: Vec<EasMargin>,
    /// Margins on EAS at constant altitude (every grid altitude inside the envelope).
    pub constant_altitude: Vec<EasMargin>,
    /// The requirements checked.
    pub requirements: ClearanceRequirements,
    /// Least damping −g over the envelope's points [-].
    pub min_damping: Option<f64>,
    /// Least AEM1/AEM2 gain margin over the envelope's points \[dB\].
    pub min_gain_margin_db: Option<f64>,
    /// Least AEM1/AEM2 phase margin over the envelope's points \[deg\].
    pub min_phase_margin_deg: Option<f64>,
    /// The loop models checked at every point inside the envelope.
    pub topologies: Vec<EnvelopeTopology>,
    /// The transonic band (0.95 to the first supersonic method's Mach): never interpolated
    /// across; its grid Machs without a method are not analysed.
    pub transonic_gap: (f64, f64),
    /// The flight envelope reaches Machs of the transonic band that no method analyses (at a
    /// grid altitude), sampled by the grid or not: the envelope is not cleared.
    pub transonic_band_in_envelope: bool,
    /// One controller everywhere, or re-designed per point.
    pub gain_schedule: GainSchedule,
    /// The governing requirement: the check of least margin inside the envelope (the worst
    /// failure, or the nearest to failing) and its point.
    pub governing: Option<Governing>,
    /// Index (into `points`) of the worst point inside the envelope: the governing
    /// requirement's point (without checks: the least speed ratio U_f/U).
    pub worst_point: Option<usize>,
    /// The trajectory, sample by sample.
    pub trajectory: Vec<TrajectoryPoint>,
    /// Every check passed: both EAS margins, damping, loop margins, the trajectory, every
    /// point's checks.
    pub passed: bool,
    /// Times of the stages.
    pub times: StageTimes,
}

/// The requirement that governs the clearance, and where.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Governing {
    /// Index into [`EnvelopeResult::points`].
    pub point: usize,
    /// The check.
    pub check: PointCheck,
}

/// What a clearance is judged against, besides the grid's points.
#[derive(Debug, Clone, PartialEq)]
pub struct ClearanceSetup {
    /// The requirements.
    pub requirements: ClearanceRequirements,
    /// The loop models checked at every point inside the envelope.
    pub topologies: Vec<EnvelopeTopology>,
    /// One controller everywhere, or re-designed per point.
    pub gain_schedule: GainSchedule,
    /// The flutter method of the points.
    pub flutter_method: crate::FlutterMethod,
    /// A flown path to check against the constant-Mach flutter EAS line.
    pub trajectory: Option<Trajectory>,
    /// The transonic band (lowest, highest Mach) [-]: never interpolated across.
    pub transonic_gap: (f64, f64),
}

/// The boundary, margins, worst point and verdict of a computed grid: `points` Mach-major
/// (`points[i·altitudes + j]`), `methods` one per grid Mach; `not_analysed(M)` tells whether
/// a Mach number of the transonic band has no method (the envelope is not cleared where the
/// flight envelope reaches one, unless imported tables on both sides cover it).
pub fn clear_envelope(
    setup: ClearanceSetup,
    (machs, altitudes): (&[f64], &[f64]),
    methods: Vec<MachMethod>,
    envelope: FlightEnvelope,
    points: Vec<EnvelopePoint>,
    times: StageTimes,
    not_analysed: impl Fn(f64) -> bool,
) -> EnvelopeResult {
    let nh = altitudes.len();
    let req = setup.requirements;
    let grid: Vec<Vec<GridFlutter>> = (0..machs.len())
        .map(|i| {
            points[i * nh..(i + 1) * nh]
                .iter()
                .map(EnvelopePoint::grid_flutter)
                .collect()
        })
        .collect();
    let gap = setup.transonic_gap;
    let lowest = altitudes.first().copied().unwrap_or(0.0);
    let boundary = grid
        .iter()
        .map(|c| margins::constant_mach_flutter(c, lowest).0)
        .collect();
    let constant_mach =
        margins::constant_mach_margins(&grid, &envelope, lowest, req.eas_margin_constant_mach);
    let constant_altitude =
        margins::constant_altitude_margins(&grid, &envelope, req.eas_margin_constant_altitude);
    let inside: Vec<&EnvelopePoint> = points.iter().filter(|p| p.inside_envelope).collect();
    let least = |f: &dyn Fn(&EnvelopePoint) -> Option<f64>| {
        inside.iter().filter_map(|p| f(p)).reduce(f64::min)
    };
    let min_damping = least(&|p| p.min_damping);
    let loop_min = |f: &dyn Fn(&LoopMargin) -> Option<f64>| {
        least(&|p| {
            [&p.aem1, &p.aem2]
                .into_iter()
                .flatten()
                .filter_map(f)
                .reduce(f64::min)
        })
    };
    let min_gain_margin_db = loop_min(&|l| l.gain_margin_db);
    let min_phase_margin_deg = loop_min(&|l| l.phase_margin_deg);
    // The governing requirement: the smallest margin of any check inside the envelope.
    let governing = points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.inside_envelope)
        .filter_map(|(k, p)| p.governing.map(|g| (k, &p.checks[g])))
        .min_by(|a, b| a.1.margin.total_cmp(&b.1.margin))
        .map(|(point, check)| Governing {
            point,
            check: check.clone(),
        });
    // The worst point is the governing requirement's; without checks, the least speed ratio.
    let worst_point = governing.as_ref().map(|g| g.point).or_else(|| {
        points
            .iter()
            .enumerate()
            .filter(|(_, p)| p.inside_envelope && p.analysed)
            .min_by(|a, b| {
                a.1.grid_flutter()
                    .ratio()
                    .total_cmp(&b.1.grid_flutter().ratio())
            })
            .map(|(k, _)| k)
    });
    let trajectory = trajectory_points(
        setup.trajectory.as_ref(),
        req.eas_margin_constant_mach,
        &envelope,
        &constant_mach_line(&grid, machs, &envelope, lowest),
        gap,
    );
    // Whether the flight envelope reaches Machs of the transonic band that no method analyses,
    // whether or not the grid samples them (leaving Mach 1 out of the grid clears nothing).
    // A band Mach between two grid Machs with aerodynamics, one of them an imported table, is
    // covered by the user's data.
    let covered_by_tables = |m: f64| {
        let below = machs.iter().rposition(|&g| g <= m);
        let above = machs.iter().position(|&g| g >= m);
        match (below, above) {
            (Some(i), Some(j)) => {
                methods[i].analysed()
                    && methods[j].analysed()
                    && [i, j].iter().any(|&k| methods[k].imported())
            }
            _ => false,
        }
    };
    let transonic_band_in_envelope = (1..20).any(|k| {
        let m = gap.0 + (gap.1 - gap.0) * k as f64 / 20.0;
        not_analysed(m)
            && !covered_by_tables(m)
            && altitudes.iter().any(|&h| envelope.contains(m, h))
    });
    let passed = !transonic_band_in_envelope
        && constant_mach.iter().all(|m| m.passed)
        && constant_altitude.iter().all(|m| m.passed)
        // The locked fin's damping counts when it is a loop model checked (then it is also
        // every point's `locked damping` check, on the map).
        && (!setup.topologies.contains(&EnvelopeTopology::Locked)
            || min_damping.is_none_or(|d| d >= req.min_damping))
        && inside
            .iter()
            .all(|p| [&p.aem1, &p.aem2].into_iter().flatten().all(|l| l.passed))
        && trajectory.iter().all(|t| t.passed != Some(false))
        && inside.iter().all(|p| p.analysed && p.checks.iter().all(|c| c.passed));
    EnvelopeResult {
        machs: machs.to_vec(),
        altitudes: altitudes.to_vec(),
        methods,
        flutter_method: setup.flutter_method,
        envelope,
        points,
        boundary,
        constant_mach,
        constant_altitude,
        requirements: req,
        min_damping,
        min_gain_margin_db,
        min_phase_margin_deg,
        topologies: setup.topologies,
        transonic_gap: gap,
        transonic_band_in_envelope,
        gain_schedule: setup.gain_schedule,
        governing,
        worst_point,
        trajectory,
        passed,
        times,
    }
}

/// (Mach, flutter EAS at constant Mach) of every grid Mach.
fn constant_mach_line(
    grid: &[Vec<GridFlutter>],
    machs: &[f64],
    envelope: &FlightEnvelope,
    lowest: f64,
) -> Vec<(f64, f64)> {
    grid.iter()
        .zip(machs)
        .map(|(c, &m)| {
            let limit = envelope.limit_altitude_at(m, lowest).unwrap_or(lowest);
            (m, margins::constant_mach_flutter(c, limit).1)
        })
        .collect()
}

/// The trajectory's samples against the constant-Mach flutter EAS `line` (Mach, EAS_f), each
/// margin against `required` [-].
fn trajectory_points(
    trajectory: Option<&Trajectory>,
    required: f64,
    envelope: &FlightEnvelope,
    line: &[(f64, f64)],
    gap: (f64, f64),
) -> Vec<TrajectoryPoint> {
    let Some(t) = trajectory else {
        return Vec::new();
    };
    (0..t.time.len())
        .map(|k| {
            let (mach, altitude) = (t.mach[k], t.altitude[k]);
            let eas = equivalent_airspeed_at(mach, altitude);
            let flutter = line.windows(2).find_map(|w| {
                let ((m0, e0), (m1, e1)) = (w[0], w[1]);
                let across_gap = m0 < gap.0 && m1 >= gap.0;
                (m0 <= mach && mach <= m1 && !across_gap)
                    .then(|| e0 + (mach - m0) / (m1 - m0) * (e1 - e0))
            });
            let flutter = flutter.or_else(|| line.iter().find(|(m, _)| *m == mach).map(|l| l.1));
            let margin = flutter.map(|f| f / eas - 1.0);
            TrajectoryPoint {
                time: t.time[k],
                mach,
                altitude,
                equivalent_airspeed: eas,
                inside_envelope: envelope.contains(mach, altitude),
                flutter_equivalent_airspeed: flutter,
                margin,
                passed: margin.map(|m| m >= required),
            }
        })
        .collect()
}
