//! The CSV tables of `asefin flutter --out DIR` (the plots in [`crate::plot`] draw the same
//! data): the V-g-f branches and root locus, and the flutter and divergence points with their
//! flight condition.

use asefin_analysis::{FlutterAnalysis, FlutterReport};
use std::io::{Result, Write};

fn opt(x: Option<f64>) -> String {
    x.map_or_else(String::new, |v| format!("{v}"))
}

/// Writes the V-g-f branches of `analysis` as CSV, one row per branch point:
/// `mode,velocity,dynamic_pressure,mach,frequency_hz,damping,eigenvalue_real,eigenvalue_imag,reduced_frequency,damping_convention`
/// (SI units: m/s, Pa, Hz, 1/s, rad/s; `reduced_frequency` empty for the state-space method;
/// `damping` in the report's convention, named in the last column: `asefin` or `nastran`).
///
/// # Errors
/// The writer's error.
pub fn write_branches_csv<W: Write>(mut w: W, analysis: &FlutterAnalysis) -> Result<()> {
    writeln!(
        w,
        "mode,velocity,dynamic_pressure,mach,frequency_hz,damping,eigenvalue_real,eigenvalue_imag,reduced_frequency,damping_convention"
    )?;
    let convention = analysis.report.damping_convention;
    for b in &analysis.branches {
        for p in &b.points {
            writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{convention}",
                b.mode,
                p.velocity,
                p.dynamic_pressure,
                p.mach,
                p.frequency_hz,
                p.damping,
                p.eigenvalue_real,
                p.eigenvalue_imag,
                opt(p.reduced_frequency)
            )?;
        }
    }
    Ok(())
}

/// Writes flutter and divergence points with their flight condition as CSV:
/// `kind,mode,velocity,dynamic_pressure,frequency_hz,altitude,density,flight_mach,aero_mach,equivalent_airspeed`
/// (kind = `flutter` | `divergence`; m/s, Pa, Hz, m, kg/m³, -, -, m/s; `altitude` and
/// `flight_mach` empty when unknown). The crossings are the same in every damping convention.
///
/// # Errors
/// The writer's error.
pub fn write_crossings_csv<W: Write>(mut w: W, report: &FlutterReport) -> Result<()> {
    writeln!(
        w,
        "kind,mode,velocity,dynamic_pressure,frequency_hz,altitude,density,flight_mach,aero_mach,equivalent_airspeed"
    )?;
    for (kind, list) in [
        ("flutter", &report.flutter),
        ("divergence", &report.divergence),
    ] {
        for c in list {
            writeln!(
                w,
                "{kind},{},{},{},{},{},{},{},{},{}",
                c.mode,
                c.velocity,
                c.dynamic_pressure,
                c.frequency_hz,
                opt(c.altitude),
                c.density,
                opt(c.flight_mach),
                opt(c.aero_mach),
                c.equivalent_airspeed
            )?;
        }
    }
    Ok(())
}
