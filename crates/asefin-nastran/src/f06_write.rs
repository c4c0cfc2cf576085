//! Writing p-k FLUTTER SUMMARY tables laid out as MSC Nastran prints them in its f06 listing,
//! so that a user can diff asefin's flutter results against their own run (and so that
//! [`crate::F06`] reads them back).
//!
//! Each [`FlutterSummary`] becomes one page: the page line `1 TITLE`, the subcase line
//! `0 METHOD ... SUBCASE n`, the title `FLUTTER  SUMMARY`, the configuration line, the point
//! header (`POINT =`, `MACH NUMBER =`, `DENSITY RATIO =`, `METHOD =`), the column header and
//! one row per velocity. The columns are Nastran's Fortran edit descriptors:
//!
//! - with density and Mach columns (every row carries both; the layout of current MSC Nastran
//!   releases, needed for PKNL where they change from row to row):
//!   `F14.4, 1PE20.7, 1PE13.4, 0PF9.4, 1PE16.7, 4(1PE18.7)` for KFREQ, 1./KFREQ, DENSITY,
//!   MACH NO., VELOCITY, DAMPING, FREQUENCY, Re λ, Im λ;
//! - without (a row without density or Mach; the layout of older releases such as the BAH wing
//!   listing): `F14.4, 1PE20.7, 5(1PE18.7)`.
//!
//! DAMPING is Nastran's g = 2 Re λ / Im λ (for a real root, its decay rate 2bσ/(U ln 2)), the
//! FREQUENCY Im λ / 2π \[Hz\], KFREQ = b Im λ / U. The writer prints the rows as given; it
//! does not repeat the last row as Nastran does when it prints eigenvectors.

use crate::f06::{FlutterRow, FlutterSummary};
use std::fmt::Write as _;

/// 1./KFREQ printed for a real root (KFREQ = 0), as Nastran prints it: its single-precision
/// 1.0E+25 marker, `9.9999996E+24`.
pub const INVERSE_KFREQ_OF_REAL_ROOT: f64 = 1.0e25_f32 as f64;

/// A number in Fortran's `1PEw.d` form: one digit before the point, `d` after, a signed
/// two-digit exponent (`-2.5000000E-02`), right-aligned in `width` characters. An exponent of
/// three digits drops the `E` as Fortran does (`1.0000000-100`); a non-finite value prints as
/// `NaN` or `Infinity` (signed).
pub fn fortran_e(value: f64, decimals: usize, width: usize) -> String {
    if !value.is_finite() {
        let text = if value.is_nan() {
            "NaN".to_string()
        } else if value > 0.0 {
            "Infinity".to_string()
        } else {
            "-Infinity".to_string()
        };
        return format!("{text:>width$}");
    }
    let text = format!("{value:.decimals$E}");
    // Rust prints `2.5000000E-2`: split mantissa and exponent and pad the exponent.
    let (mantissa, exponent) = text.split_once('E').unwrap_or((text.as_str(), "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    let sign = if exponent < 0 { '-' } else { '+' };
    let e = exponent.abs();
    let body = if e >= 100 {
        format!("{mantissa}{sign}{e}")
    } else {
        format!("{mantissa}E{sign}{e:02}")
    };
    format!("{body:>width$}")
}

/// A number in Fortran's `Fw.d` form (`{:w.d}`).
fn fortran_f(value: f64, decimals: usize, width: usize) -> String {
    format!("{value:>width$.decimals$}")
}

/// Whether a summary is printed with its DENSITY and MACH NO. columns (every row has both).
fn with_density_and_mach(summary: &FlutterSummary) -> bool {
    summary
        .rows
        .iter()
        .all(|r| r.density.is_some() && r.mach.is_some())
}

fn write_row(out: &mut String, row: &FlutterRow, wide: bool) {
    out.push_str(&fortran_f(row.kfreq, 4, 14));
    out.push_str(&fortran_e(row.inverse_kfreq, 7, 20));
    match (wide, row.density, row.mach) {
        (true, Some(rho), Some(m)) => {
            out.push_str(&fortran_e(rho, 4, 13));
            out.push_str(&fortran_f(m, 4, 9));
            out.push_str(&fortran_e(row.velocity, 7, 16));
        }
        _ => out.push_str(&fortran_e(row.velocity, 7, 18)),
    }
    for v in [
        row.damping,
        row.frequency,
        row.eigenvalue.re,
        row.eigenvalue.im,
    ] {
        out.push_str(&fortran_e(v, 7, 18));
    }
    out.push('\n');
}

/// The f06 text of `summaries` (one page each, in order) under the page title `title` (e.g.
/// the deck's `TITLE`), the method line naming `label` (e.g. `PK METHOD`).
///
/// ```
/// use asefin_nastran::{F06, FlutterRow, FlutterSummary, write_flutter_summaries};
/// use asefin_core::c64;
/// let lambda = c64::new(-0.5, 100.0);
/// let row = FlutterRow {
///     kfreq: 0.2, inverse_kfreq: 5.0, density: Some(1.225), mach: Some(0.5),
///     velocity: 50.0, damping: 2.0 * lambda.re / lambda.im,
///     frequency: lambda.im / (2.0 * std::f64::consts::PI), eigenvalue: lambda,
/// };
/// let summary = FlutterSummary {
///     subcase: Some(1), point: 1, mach: 0.5, density_ratio: 1.0, method: "PK".into(),
///     xz_symmetric: true, line: 0, rows: vec![row],
/// };
/// let text = write_flutter_summaries(&[summary], "FIN", "PK METHOD");
/// let back = F06::parse(&text, "fin.f06").unwrap();
/// assert_eq!(back.flutter_summaries[0].rows[0].velocity, 50.0);
/// assert_eq!(back.flutter_summaries[0].rows[0].damping, -0.01);
/// assert!(text.contains("XZ-SYMMETRY = SYMMETRIC") && back.flutter_summaries[0].xz_symmetric);
/// ```
pub fn write_flutter_summaries(summaries: &[FlutterSummary], title: &str, label: &str) -> String {
    let mut out = String::new();
    for (page, s) in summaries.iter().enumerate() {
        let wide = with_density_and_mach(s);
        let _ = writeln!(out, "1    {title:<70}asefin   PAGE {:>5}", page + 1);
        match s.subcase {
            Some(n) => {
                let _ = writeln!(out, "0     {label:<101}SUBCASE {n}");
            }
            None => {
                let _ = writeln!(out, "0     {label}");
            }
        }
        let _ = writeln!(out, "0{:55}FLUTTER  SUMMARY", "");
        let _ = writeln!(
            out,
            "{:25}CONFIGURATION = AEROSG2D     XY-SYMMETRY = ASYMMETRIC     XZ-SYMMETRY = {}",
            "",
            if s.xz_symmetric {
                "SYMMETRIC"
            } else {
                "ASYMMETRIC"
            }
        );
        let _ = writeln!(
            out,
            "       POINT = {:>4}     MACH NUMBER = {}     DENSITY RATIO = {}     METHOD = {:<4}",
            s.point,
            fortran_f(s.mach, 4, 7),
            fortran_e(s.density_ratio, 4, 11),
            s.method
        );
        out.push_str("\n\n");
        if wide {
            out.push_str("       KFREQ            1./KFREQ       DENSITY      MACH NO.      VELOCITY            DAMPING         FREQUENCY            COMPLEX   EIGENVALUE\n");
        } else {
            out.push_str("       KFREQ            1./KFREQ         VELOCITY            DAMPING         FREQUENCY            COMPLEX   EIGENVALUE\n");
        }
        for row in &s.rows {
            write_row(&mut out, row, wide);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::F06;
    use asefin_core::c64;

    /// Source: two rows of the BAH wing listing (MSC Nastran, SOL 145, subcase 2, point 4):
    /// the writer reproduces them character for character.
    #[test]
    fn bah_rows_are_reproduced_exactly() {
        let printed = [
            "        1.5677       6.3785750E-01     3.0000000E+01    -7.9827234E-03     3.7427232E+00    -9.3861759E-02     2.3516224E+01",
            "        0.0000       9.9999996E+24     4.7742998E+03     3.1462344E-04     0.0000000E+00     2.6029253E-01     0.0000000E+00",
        ];
        for line in printed {
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            let row = FlutterRow {
                kfreq: v[0],
                inverse_kfreq: v[1],
                density: None,
                mach: None,
                velocity: v[2],
                damping: v[3],
                frequency: v[4],
                eigenvalue: c64::new(v[5], v[6]),
            };
            let mut out = String::new();
            write_row(&mut out, &row, false);
            assert_eq!(out.trim_end(), line);
        }
    }

    #[test]
    fn fortran_e_forms() {
        assert_eq!(fortran_e(-0.025, 7, 18), "    -2.5000000E-02");
        assert_eq!(fortran_e(0.0, 7, 18), "     0.0000000E+00");
        assert_eq!(fortran_e(1.225, 4, 13), "   1.2250E+00");
        assert_eq!(fortran_e(1e-100, 7, 18), "     1.0000000-100");
        assert_eq!(fortran_e(f64::NAN, 7, 6), "   NaN");
        // The layout of the density/Mach row of the reader's own test.
        assert_eq!(fortran_f(0.2, 4, 9), "   0.2000");
    }

    /// A summary written with and without the density and Mach columns reads back to itself
    /// (to the 8 printed digits).
    #[test]
    fn both_layouts_read_back() {
        let lambda = c64::new(-0.0225, 1.5);
        let row = |density: Option<f64>, mach: Option<f64>| FlutterRow {
            kfreq: 0.05,
            inverse_kfreq: 20.0,
            density,
            mach,
            velocity: 60.0,
            damping: 2.0 * lambda.re / lambda.im,
            frequency: lambda.im / std::f64::consts::TAU,
            eigenvalue: lambda,
        };
        for (d, m) in [(Some(1.225), Some(0.2)), (None, None)] {
            let s = FlutterSummary {
                subcase: Some(3),
                point: 2,
                mach: 0.2,
                density_ratio: 1.0,
                method: "PKNL".into(),
                xz_symmetric: false,
                line: 0,
                rows: vec![row(d, m), row(d, m)],
            };
            let text = write_flutter_summaries(std::slice::from_ref(&s), "T", "PKNL METHOD");
            let back = F06::parse(&text, "t.f06").unwrap();
            let b = &back.flutter_summaries[0];
            assert_eq!(
                (b.subcase, b.point, b.method.as_str()),
                (Some(3), 2, "PKNL")
            );
            assert_eq!(b.rows.len(), 2);
            assert_eq!(b.rows[0].density, d);
            assert_eq!(b.rows[0].mach, m);
            assert!((b.rows[1].frequency - s.rows[1].frequency).abs() < 1e-7);
            assert_eq!(b.rows[1].damping, -0.03);
        }
    }
}
