//! The parts of an MSC Nastran f06 listing a flutter comparison needs: the REAL EIGENVALUES
//! tables (mode, extraction order, eigenvalue ω² \[rad²/s²\], ω \[rad/s\], f \[Hz\], generalized
//! mass and stiffness) and the p-k FLUTTER SUMMARY of each point (KFREQ, 1./KFREQ, optional
//! DENSITY and MACH columns, VELOCITY, DAMPING, FREQUENCY, complex eigenvalue).
//!
//! Nastran's DAMPING column is g = 2 Re λ / Im λ (a real root prints its decay rate instead),
//! the complex eigenvalue is λ = ω(γ ± i) in 1/s, FREQUENCY is Im λ / 2π in Hz, KFREQ = ωb/V.
//! The velocity is in the deck's units. A table that continues on a new page is read up to the
//! page break (a row that does not parse ends it); a repeated header on the next page starts a
//! new table with the same title.

use crate::error::{NastranError, Result, read_text};
use asefin_core::c64;
use std::path::{Path, PathBuf};

/// One row of a REAL EIGENVALUES table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RealEigenRow {
    /// Mode number.
    pub mode: usize,
    /// Extraction order.
    pub order: usize,
    /// Eigenvalue ω² \[rad²/s²\].
    pub eigenvalue: f64,
    /// Circular frequency ω \[rad/s\].
    pub radians: f64,
    /// Frequency f \[Hz\].
    pub cycles: f64,
    /// Generalized mass (deck units).
    pub generalized_mass: f64,
    /// Generalized stiffness (deck units).
    pub generalized_stiffness: f64,
}

/// One REAL EIGENVALUES table of an f06.
#[derive(Debug, Clone, PartialEq)]
pub struct RealEigenTable {
    /// Subcase of the page the table starts on (None when the page names none).
    pub subcase: Option<u32>,
    /// The parenthesized qualifier under the title, e.g. `ACTUAL MODES USED IN THE DYNAMIC
    /// ANALYSIS` or `AFTER AUGMENTATION OF RESIDUAL VECTORS` (empty if none).
    pub qualifier: String,
    /// 1-based line of the title.
    pub line: usize,
    /// The rows, in printed order.
    pub rows: Vec<RealEigenRow>,
}

/// One row of a p-k FLUTTER SUMMARY (one velocity of one mode).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlutterRow {
    /// Reduced frequency KFREQ = ωb/V [-].
    pub kfreq: f64,
    /// 1./KFREQ as printed [-].
    pub inverse_kfreq: f64,
    /// Density column, when printed (deck units).
    pub density: Option<f64>,
    /// Mach column, when printed [-].
    pub mach: Option<f64>,
    /// Velocity (deck units).
    pub velocity: f64,
    /// Nastran's damping g = 2 Re λ / Im λ (decay rate for a real root) [-].
    pub damping: f64,
    /// Frequency \[Hz\].
    pub frequency: f64,
    /// Complex eigenvalue λ [1/s].
    pub eigenvalue: c64,
}

/// The FLUTTER SUMMARY of one point (one mode) of one subcase.
#[derive(Debug, Clone, PartialEq)]
pub struct FlutterSummary {
    /// Subcase of the page.
    pub subcase: Option<u32>,
    /// POINT number (the mode, in the order of the structural modes used).
    pub point: usize,
    /// MACH NUMBER of the point header [-].
    pub mach: f64,
    /// DENSITY RATIO of the point header [-].
    pub density_ratio: f64,
    /// METHOD of the point header (`PK`, `PKNL`, ...).
    pub method: String,
    /// `XZ-SYMMETRY = SYMMETRIC` of the configuration line: the aerodynamic model mirrors
    /// itself in the root (y = 0) plane (AERO/AEROS SYMXZ = 1; asefin's `root_reflection`).
    /// `false` for `ASYMMETRIC` or when the line does not say.
    pub xz_symmetric: bool,
    /// 1-based line of the FLUTTER SUMMARY title.
    pub line: usize,
    /// The rows, in printed order (Nastran repeats the last velocity when it prints vectors).
    pub rows: Vec<FlutterRow>,
}

/// The tables read from one f06 listing.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct F06 {
    /// Every REAL EIGENVALUES table, in file order.
    pub real_eigenvalues: Vec<RealEigenTable>,
    /// Every FLUTTER SUMMARY, in file order.
    pub flutter_summaries: Vec<FlutterSummary>,
}

impl F06 {
    /// Reads an f06 file.
    ///
    /// # Errors
    /// [`NastranError::Io`], or [`NastranError::F06`] for a malformed point header.
    pub fn read(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        Self::parse(&read_text(path)?, path)
    }

    /// Parses the text of an f06 listing; `file` names it in errors.
    ///
    /// ```
    /// use asefin_nastran::F06;
    /// let text = "\
    ///                       R E A L   E I G E N V A L U E S
    ///    MODE    EXTRACTION      EIGENVALUE            RADIANS             CYCLES            GENERALIZED         GENERALIZED
    ///     NO.       ORDER                                                                       MASS              STIFFNESS
    ///         1         1        2.377467E+02        1.541904E+01        2.454016E+00        1.000000E+00        2.377467E+02
    /// ";
    /// let f06 = F06::parse(text, "run.f06").unwrap();
    /// assert_eq!(f06.real_eigenvalues[0].rows[0].generalized_stiffness, 237.7467);
    /// ```
    ///
    /// # Errors
    /// [`NastranError::F06`] for a malformed point header of a flutter summary.
    pub fn parse(text: &str, file: impl AsRef<Path>) -> Result<Self> {
        let file = file.as_ref().to_path_buf();
        let lines: Vec<&str> = text.lines().collect();
        let mut out = F06::default();
        let mut subcase = None;
        let mut i = 0;
        while i < lines.len() {
            let l = lines[i];
            if let Some(s) = page_subcase(l) {
                subcase = Some(s);
            }
            if l.contains("R E A L   E I G E N V A L U E S") {
                let (table, next) = real_table(&lines, i, subcase);
                out.real_eigenvalues.push(table);
                i = next;
                continue;
            }
            if l.contains("FLUTTER  SUMMARY") {
                let (summary, next) = flutter_summary(&lines, i, subcase, &file)?;
                out.flutter_summaries.push(summary);
                i = next;
                continue;
            }
            i += 1;
        }
        Ok(out)
    }

    /// The last REAL EIGENVALUES table whose qualifier contains `qualifier` (e.g. `ACTUAL
    /// MODES USED`), or the last table when `qualifier` is empty.
    ///
    /// # Errors
    /// [`NastranError::F06`] when there is none; `file` names the listing.
    pub fn real_eigen_table(
        &self,
        qualifier: &str,
        file: impl AsRef<Path>,
    ) -> Result<&RealEigenTable> {
        self.real_eigenvalues
            .iter()
            .rev()
            .find(|t| t.qualifier.contains(qualifier))
            .ok_or_else(|| NastranError::F06 {
                file: file.as_ref().to_path_buf(),
                line: 0,
                table: "REAL EIGENVALUES".into(),
                message: format!("no table with qualifier containing {qualifier:?}"),
            })
    }

    /// The flutter summaries of subcase `subcase`, by point.
    pub fn summaries_of(&self, subcase: u32) -> Vec<&FlutterSummary> {
        self.flutter_summaries
            .iter()
            .filter(|s| s.subcase == Some(subcase))
            .collect()
    }
}

/// The subcase named at the right of a page-header line `0 ... SUBCASE n`.
fn page_subcase(line: &str) -> Option<u32> {
    if !line.starts_with('0') {
        return None;
    }
    let idx = line.rfind("SUBCASE ")?;
    line[idx + 8..].split_whitespace().next()?.parse().ok()
}

/// Whitespace-separated numbers of a line, if every token is a number.
fn numbers(line: &str) -> Option<Vec<f64>> {
    line.split_whitespace()
        .map(|t| t.parse::<f64>().ok())
        .collect()
}

fn real_table(lines: &[&str], title: usize, subcase: Option<u32>) -> (RealEigenTable, usize) {
    let mut qualifier = String::new();
    let mut i = title + 1;
    // Qualifier line, then the two header lines; rows follow.
    while i < lines.len() && !lines[i].trim_start().starts_with("MODE") {
        let t = lines[i].trim();
        if t.starts_with('(') && t.ends_with(')') {
            qualifier = t.trim_matches(['(', ')']).trim().to_string();
        }
        i += 1;
        if i > title + 4 {
            break;
        }
    }
    i += 2; // "MODE EXTRACTION ..." and "NO. ORDER ..."
    let mut rows = Vec::new();
    while i < lines.len() {
        match numbers(lines[i]).as_deref() {
            Some(&[mode, order, eigenvalue, radians, cycles, mass, stiffness]) => {
                rows.push(RealEigenRow {
                    mode: mode as usize,
                    order: order as usize,
                    eigenvalue,
                    radians,
                    cycles,
                    generalized_mass: mass,
                    generalized_stiffness: stiffness,
                });
                i += 1;
            }
            _ => break,
        }
    }
    (
        RealEigenTable {
            subcase,
            qualifier,
            line: title + 1,
            rows,
        },
        i,
    )
}

/// Value after `key` in a point header (`MACH NUMBER =  0.0000`).
fn after<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let idx = line.find(key)?;
    line[idx + key.len()..].split_whitespace().next()
}

fn flutter_summary(
    lines: &[&str],
    title: usize,
    subcase: Option<u32>,
    file: &Path,
) -> Result<(FlutterSummary, usize)> {
    let err = |line: usize, message: String| NastranError::F06 {
        file: PathBuf::from(file),
        line,
        table: "FLUTTER SUMMARY".into(),
        message,
    };
    let mut i = title + 1;
    while i < lines.len() && !lines[i].contains("POINT =") {
        i += 1;
        if i > title + 4 {
            return Err(err(title + 1, "no POINT = line under the title".into()));
        }
    }
    let Some(&head) = lines.get(i) else {
        return Err(err(title + 1, "no POINT = line under the title".into()));
    };
    let xz_symmetric = lines[title + 1..i]
        .iter()
        .find_map(|l| after(l, "XZ-SYMMETRY ="))
        .is_some_and(|v| v == "SYMMETRIC");
    let num = |key: &str| -> Result<f64> {
        after(head, key)
            .and_then(|t| t.parse().ok())
            .ok_or_else(|| err(i + 1, format!("no number after {key:?}: {head:?}")))
    };
    let point = num("POINT =")? as usize;
    let mach = num("MACH NUMBER =")?;
    let density_ratio = num("DENSITY RATIO =")?;
    let method = after(head, "METHOD =").unwrap_or("").to_string();
    // Column header: decides whether DENSITY and MACH are printed.
    while i < lines.len() && !lines[i].contains("KFREQ") {
        i += 1;
    }
    let Some(&columns) = lines.get(i) else {
        return Err(err(title + 1, "no KFREQ column header".into()));
    };
    let with_density = columns.contains("DENSITY");
    i += 1;
    let mut rows = Vec::new();
    while i < lines.len() {
        let Some(v) = numbers(lines[i]) else { break };
        let row = match (with_density, v.as_slice()) {
            (false, &[k, ik, u, g, f, re, im]) => FlutterRow {
                kfreq: k,
                inverse_kfreq: ik,
                density: None,
                mach: None,
                velocity: u,
                damping: g,
                frequency: f,
                eigenvalue: c64::new(re, im),
            },
            (true, &[k, ik, rho, m, u, g, f, re, im]) => FlutterRow {
                kfreq: k,
                inverse_kfreq: ik,
                density: Some(rho),
                mach: Some(m),
                velocity: u,
                damping: g,
                frequency: f,
                eigenvalue: c64::new(re, im),
            },
            _ => break,
        };
        rows.push(row);
        i += 1;
    }
    Ok((
        FlutterSummary {
            subcase,
            point,
            mach,
            density_ratio,
            method,
            xz_symmetric,
            line: title + 1,
            rows,
        },
        i,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SUMMARY: &str = "\
0     PK METHOD                                                         SUBCASE 7
0                                                       FLUTTER  SUMMARY
                         CONFIGURATION = AEROSG2D     XY-SYMMETRY = ASYMMETRIC
       POINT =    3     MACH NUMBER =  0.2000     DENSITY RATIO =  1.0000E+00     METHOD = PK


       KFREQ            1./KFREQ       DENSITY      MACH NO.      VELOCITY            DAMPING         FREQUENCY            COMPLEX   EIGENVALUE
        0.1000       1.0000000E+01   1.2250E+00   0.2000   3.0000000E+01    -2.0000000E-02     2.3873241E-01    -1.5000000E-02     1.5000000E+00
        0.0500       2.0000000E+01   1.2250E+00   0.2000   6.0000000E+01    -3.0000000E-02     2.3873241E-01    -2.2500000E-02     1.5000000E+00
1    NEXT PAGE
";

    #[test]
    fn summary_with_density_and_mach_columns() {
        let f = F06::parse(SUMMARY, "x.f06").unwrap();
        let s = &f.flutter_summaries[0];
        assert_eq!(
            (s.subcase, s.point, s.mach, s.method.as_str()),
            (Some(7), 3, 0.2, "PK")
        );
        assert_eq!(s.rows.len(), 2);
        assert_eq!(s.rows[1].density, Some(1.225));
        assert_eq!(s.rows[1].mach, Some(0.2));
        assert_eq!(s.rows[1].velocity, 60.0);
        assert_eq!(s.rows[1].eigenvalue, c64::new(-0.0225, 1.5));
        assert_eq!(f.summaries_of(7).len(), 1);
        assert!(f.summaries_of(1).is_empty());
    }

    #[test]
    fn bad_point_header_names_file_and_line() {
        let text = SUMMARY.replace("MACH NUMBER =  0.2000", "MACH NUMBER = x");
        let e = F06::parse(&text, "x.f06").unwrap_err().to_string();
        assert!(e.contains("x.f06:4") && e.contains("MACH NUMBER"), "{e}");
    }

    #[test]
    fn missing_table_is_an_error() {
        let f = F06::parse(SUMMARY, "x.f06").unwrap();
        assert!(f.real_eigen_table("ACTUAL", "x.f06").is_err());
    }
}
