//! # asefin-analysis
//!
//! The analyses an aeroelastician runs on the models the other asefin crates build:
//!
//! - **Flutter, state space** ([`state_space_flutter`]): the root locus of the aeroelastic
//!   system ż = A(U) z (the Karpel state space of the paper's eq 11 with ζ_c = 0, or a closed
//!   ASE loop) against velocity, at fixed Mach and density or matched point
//!   ([`FlightSchedule`], [`iterate_matched_point`]). Branches are tracked by eigenvector
//!   correlation (MAC + Hungarian assignment, [`tracking`]), each labelled with the in-vacuo
//!   mode it starts from; flutter (damping g = 2Re λ/|λ| through zero) and divergence
//!   (det A through zero) are refined by root finding (Brent, bisection) to 10⁻³ m/s. The
//!   paper's Table 2 (flutter of aeroelastic mode 3 at 253.11 m/s, 144.1 Hz) is obtained this
//!   way. Studies, which want only the lowest flutter speed, take [`first_flutter_crossing`]:
//!   eigenvalues only, the first upward crossing of the largest oscillatory damping on the grid,
//!   refined by Brent's method.
//! - **The fin** ([`fin`]): [`fin_state_space_flutter`] runs the root locus on the hinge-held
//!   Karpel state space of asefin-statespace, [`PkProblem::hinge_held`] takes the elastic
//!   block of an asefin-aero GAF table for p-k.
//! - **Flutter, p-k** ([`pk_flutter`]): Nastran's PK method on the tabulated Q(k) directly,
//!   interpolated by cubic splines in k ([`GafInterpolant`]), independent of the RFA; over
//!   Nastran-style FLFACT schedules (PK combinations, PKNL matched triples) by [`pk_schedule`].
//! - **Stability of loops** ([`loop_stability`], [`margins_from_response`]): gain and phase
//!   margins with crossover frequencies, the Nyquist encirclement count with the open-loop
//!   right-half-plane poles, and the closed-loop eigenvalue verdict — the eigenvalues decide.
//! - **Sweeps** ([`run_sweep`]): the deterministic parallel runner on rayon behind the
//!   facade's TOML studies (results in input order, identical for any thread count), and the
//!   per-point stability kernel [`spectral_abscissa`] (eigenvalues with decoupled states
//!   isolated first, [`spectrum`]).
//! - **Envelope clearance** ([`envelope`]): the flight envelope in the Mach–altitude plane,
//!   the matched flutter boundary and the margins on equivalent airspeed at constant Mach and
//!   altitude, each grid point's checks against its requirement, the governing requirement and
//!   the verdict, from the points the caller computed.
//! - **Monte Carlo** ([`montecarlo`]): input distributions, the sampler whose draws depend
//!   only on (seed, sample index), and the estimators of the outputs with their intervals.
//! - The results are data (serde types); the `asefin` facade writes their tables and draws
//!   their figures.
//!
//! Conventions: SI units, radians inside; GAF force = q Q(k) ζ with k = ωb/U and e^{iωt};
//! eigenvalues λ [1/s] of e^{λt}; damping g = 2 Re λ/|λ| (positive = unstable), or MSC Nastran's
//! 2 Re λ/Im λ in reports ([`DampingConvention`]; the crossings are the same in both).
//!
//! ```
//! use asefin_analysis::{FlightSchedule, ModeLabels, StateSpaceFlutterOptions, state_space_flutter};
//! use asefin_core::Mat;
//! // Two modes whose frequencies cross (ω₁ rises, ω₂ falls) and whose damping becomes
//! // negative for mode 2 above 60 m/s; tracking keeps the labels through the crossing.
//! let system = |p: &asefin_analysis::FlightCondition| -> Result<Mat<f64>, String> {
//!     let u = p.velocity;
//!     let (w1, w2) = (10.0 + 0.1 * u, 20.0 - 0.1 * u);
//!     let (c1, c2) = (0.5, 0.5 * (1.0 - u / 60.0));
//!     let mut a = Mat::zeros(4, 4);
//!     a[(0, 2)] = 1.0; a[(1, 3)] = 1.0;
//!     a[(2, 0)] = -w1 * w1; a[(3, 1)] = -w2 * w2;
//!     a[(2, 2)] = -c1; a[(3, 3)] = -c2;
//!     Ok(a)
//! };
//! let schedule = FlightSchedule::Fixed { density: 1.225, mach: 0.3 };
//! let velocities: Vec<f64> = (0..=20).map(|i| 5.0 * i as f64).collect();
//! let options = StateSpaceFlutterOptions::new(0..2, ModeLabels::modal(["bending", "torsion"]));
//! let result = state_space_flutter(system, &schedule, &velocities, &options).unwrap();
//! let f = &result.report.flutter[0];
//! assert_eq!(f.mode, "torsion");
//! assert!((f.velocity - 60.0).abs() < 0.01);
//! assert!((f.frequency_hz * 2.0 * std::f64::consts::PI - 14.0).abs() < 0.01);
//! ```

pub mod assignment;
pub mod damping;
pub mod describing;
pub mod envelope;
mod error;
pub mod fin;
pub mod flight;
pub mod flutter;
pub mod gaf_interp;
pub mod limit_cycles;
pub mod margins;
pub mod montecarlo;
pub mod pk;
pub mod roots;
pub mod schedule;
pub mod spectrum;
pub mod sweep;
pub mod tracking;

pub use asefin_core::flight::FlightCondition;
pub use damping::DampingConvention;
pub use error::{AnalysisError, Result};
pub use fin::{elastic_mode_labels, fin_state_space_flutter};
pub use flight::{FlightSchedule, MatchedPoint, MatchedPointSearch, iterate_matched_point};
pub use flutter::{
    BranchPoint, FirstCrossingOptions, FirstCrossingScan, FlutterAnalysis, FlutterCrossing,
    FlutterMethod, FlutterReport, ModeBranch, SEA_LEVEL_DENSITY, StateSpaceFlutterOptions,
    first_crossing_scan, first_flutter_crossing, state_space_flutter,
};
pub use gaf_interp::GafInterpolant;
pub use margins::{
    GainCrossover, LoopMargins, LoopStability, MarginOptions, Margins, PhaseCrossover,
    loop_margins, loop_stability, margins_from_response,
};
pub use pk::{PkOptions, PkProblem, pk_flutter};
pub use schedule::{FlutterSchedule, ScheduleGroup, ScheduleMethod, ScheduledFlutter, pk_schedule};
pub use spectrum::spectral_abscissa;
pub use sweep::{Progress, run_sweep, run_sweep_with_threads};
pub use tracking::{ModeLabels, damping_g, modal_assurance};
