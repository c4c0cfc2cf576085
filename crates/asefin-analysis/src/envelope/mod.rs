//! Flutter clearance of a flight envelope over a Mach–altitude grid: the vehicle's envelope in
//! that plane ([`geometry`]), the requirements and their checks at a point ([`checks`]), the
//! grid point's results ([`point`]), the matched flutter boundary and the margins on
//! equivalent airspeed ([`margins`]), and the clearance of the whole grid ([`clearance`]); the
//! model file's `[envelope]` section ([`section`]) and the method of each grid Mach
//! ([`methods`]).
//!
//! The caller computes the points (the `asefin` facade flies one pipeline per grid Mach); this
//! module turns them into the margins, the governing requirement and the verdict. Atmosphere:
//! ISA-1976 (asefin-core), EAS = U·√(ρ/ρ₀).
//!
//! ```
//! use asefin_analysis::envelope::{geometry::FlightEnvelope, margins};
//! // A square envelope up to Mach 2 and 10 km: at 5 km its largest Mach is the edge.
//! let envelope = FlightEnvelope {
//!     points: Some(vec![[0.5, 0.0], [2.0, 0.0], [2.0, 10_000.0], [0.5, 10_000.0]]),
//!     dynamic_pressure_limit: None,
//!     mach_span: (0.5, 3.0),
//! };
//! assert_eq!(envelope.limit_mach_at(5000.0), Some(2.0));
//! // A fin whose flutter speed is 500 m/s at Mach 0.8 at sea level, 272 m/s flight speed:
//! // no flutter in flight on the line, and the margin is read at the envelope's limit.
//! let point = margins::GridFlutter {
//!     mach: 0.8, altitude: 0.0, flutter_velocity: Some(500.0), sweep_end: 600.0, analysed: true,
//! };
//! let (_, eas, kind) = margins::constant_mach_flutter(&[point], 0.0);
//! assert_eq!(kind, margins::MarginKind::NoMatchedFlutter);
//! assert!((eas - 500.0).abs() < 1e-9); // at sea level EAS = TAS
//! ```

pub mod checks;
pub mod clearance;
pub mod geometry;
pub mod margins;
pub mod methods;
pub mod point;
pub mod section;

pub use checks::{
    ClearanceRequirements, EnvelopeTopology, GainSchedule, LoopMargin, PointCheck, Requirement,
};
pub use clearance::{
    ClearanceSetup, EnvelopeResult, Governing, IMPORTED_TABLE, MachMethod, NOT_ANALYSED,
    StageTimes, Trajectory, TrajectoryPoint, clear_envelope,
};
pub use geometry::FlightEnvelope;
pub use methods::EnvelopeMethods;
pub use point::EnvelopePoint;
pub use section::{
    EnvelopeFlutterMethod, EnvelopeSection, GridRange, MachAerodynamics, MethodRange,
    TRANSONIC_GAP_END,
};
