//! Nastran's own normal modes as input (the ZAERO way): the eigenvalues and eigenvectors of a
//! SOL 103 run, read from its punch file (`.pch`, DISP(PUNCH) or SVECTOR(PUNCH)) or from its
//! f06 listing (the REAL EIGENVECTOR tables, with the generalized masses of its REAL
//! EIGENVALUES table), so that a structure asefin does not assemble (solid elements, a
//! detailed fin) flutters with asefin's aerodynamics. The writers produce the same two layouts
//! from asefin's modes (what a test, or a user comparing with Nastran, needs).
//!
//! Punch layout (every line 72 characters and a sequence number): `$EIGENVALUE = λ MODE = n`
//! opens a mode; each grid is a line `ID G T1 T2 T3` (I10, A8, 3E18) and a line
//! `-CONT- R1 R2 R3` (A18, 3E18); asefin writes ten significant digits where Nastran writes
//! seven. f06 layout:
//! `EIGENVALUE = λ`, then `R E A L   E I G E N V E C T O R   N O .   n`, a `POINT ID.` header
//! and rows `ID G T1 T2 T3 R1 R2 R3` (repeated after page breaks). The components are in each
//! grid's displacement system (CD), as asefin's g-set.
//!
//! ```
//! use asefin_nastran::modes_file::{NastranModes, write_punch};
//! use std::collections::BTreeMap;
//! let mut shapes = BTreeMap::new();
//! shapes.insert(7, vec![[0.0, 0.0, 1.0, 0.0, 0.5, 0.0]]);
//! let modes = NastranModes { eigenvalues: vec![100.0], generalized_masses: None, shapes };
//! let text = write_punch(&modes, "fin");
//! let back = NastranModes::parse(&text, "fin.pch".as_ref()).unwrap();
//! assert_eq!(back, modes);
//! ```

use crate::error::{NastranError, Result, read_text};
use crate::f06::F06;
use crate::f06_write::fortran_e;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// Normal modes as Nastran writes them.
#[derive(Debug, Clone, PartialEq)]
pub struct NastranModes {
    /// ω² of each mode, in file order [rad²/s² in the deck's time unit].
    pub eigenvalues: Vec<f64>,
    /// Generalized masses φᵀ M φ (the f06's REAL EIGENVALUES table), `None` from a punch file
    /// (Nastran's default NORM = MASS: 1).
    pub generalized_masses: Option<Vec<f64>>,
    /// Per grid id, per mode, the six components T1 T2 T3 R1 R2 R3.
    pub shapes: BTreeMap<i64, Vec<[f64; 6]>>,
}

fn bad(file: &Path, line: usize, message: impl Into<String>) -> NastranError {
    NastranError::F06 {
        file: file.to_path_buf(),
        line,
        table: "eigenvectors".into(),
        message: message.into(),
    }
}

fn number(text: &str, file: &Path, line: usize) -> Result<f64> {
    crate::cards::parse_real(text)
        .or_else(|| text.parse::<f64>().ok())
        .ok_or_else(|| bad(file, line, format!("{text:?} is not a number")))
}

impl NastranModes {
    /// The modes of asefin's general structure (`asefin_modal::GridModes`: g-set columns, six
    /// components per grid in `grid_ids` order, mass-normalized), as a SOL 103 run would punch
    /// them: what a user comparing with Nastran, or a round trip through the readers, writes.
    pub fn from_grid_modes(grid_ids: &[i64], modes: &asefin_modal::GridModes) -> Self {
        let n = modes.eigenvalues.len();
        let shapes = grid_ids
            .iter()
            .enumerate()
            .map(|(g, &id)| {
                let per_mode = (0..n)
                    .map(|m| std::array::from_fn(|c| modes.shapes[(6 * g + c, m)]))
                    .collect();
                (id, per_mode)
            })
            .collect();
        Self {
            eigenvalues: modes.eigenvalues.clone(),
            generalized_masses: None,
            shapes,
        }
    }

    /// Reads a punch (`.pch`, `.punch`) or f06 file, told apart by its content.
    ///
    /// # Errors
    /// [`NastranError::Io`], or [`NastranError::F06`] naming the line of a malformed row, a
    /// grid missing from a mode, or a file with no eigenvector.
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(&read_text(path)?, path)
    }

    /// Parses punch or f06 text (`file` names it in errors).
    ///
    /// # Errors
    /// As [`NastranModes::read`].
    pub fn parse(text: &str, file: &Path) -> Result<Self> {
        let modes = if text.contains("$EIGENVECTOR") || text.contains("$EIGENVALUE") {
            Self::parse_punch(text, file)?
        } else {
            Self::parse_f06(text, file)?
        };
        let n = modes.eigenvalues.len();
        if n == 0 {
            return Err(bad(file, 0, "no eigenvector in the file"));
        }
        if let Some((id, _)) = modes.shapes.iter().find(|(_, v)| v.len() != n) {
            return Err(bad(
                file,
                0,
                format!("grid {id} is not in every one of the {n} modes"),
            ));
        }
        Ok(modes)
    }

    fn parse_punch(text: &str, file: &Path) -> Result<Self> {
        // Only the eigenvector blocks of the first subcase count: a header of another output
        // ($SPCF, $ELEMENT STRESSES, …) ends the block, a second subcase ends the reading.
        const BLOCK_LINES: &[&str] = &[
            "$TITLE",
            "$SUBTITLE",
            "$LABEL",
            "$REAL",
            "$EIGENVALUE",
            "$EIGENVECTOR",
            "$DISPLACEMENTS",
        ];
        let mut eigenvalues = Vec::new();
        let mut shapes: BTreeMap<i64, Vec<[f64; 6]>> = BTreeMap::new();
        let mut last: Option<i64> = None;
        let mut in_vectors = false;
        let mut subcase: Option<String> = None;
        for (i, raw) in text.lines().enumerate() {
            let line = raw.get(..72).unwrap_or(raw);
            let words: Vec<&str> = line.split_whitespace().collect();
            let Some(first) = words.first() else { continue };
            if first.starts_with("$SUBCASE") {
                let id = line.split('=').nth(1).unwrap_or("").trim().to_string();
                match &subcase {
                    Some(s) if *s != id => break,
                    _ => subcase = Some(id),
                }
                continue;
            }
            if first.starts_with('$') {
                let header = first.to_ascii_uppercase();
                if header.starts_with("$EIGENVECTOR") || header.starts_with("$DISPLACEMENTS") {
                    in_vectors = true;
                } else if !BLOCK_LINES.iter().any(|b| header.starts_with(b)) {
                    in_vectors = false;
                }
                if in_vectors && header.starts_with("$EIGENVALUE") {
                    let value = line
                        .split('=')
                        .nth(1)
                        .and_then(|v| v.split_whitespace().next())
                        .ok_or_else(|| bad(file, i + 1, "$EIGENVALUE without a value"))?;
                    eigenvalues.push(number(value, file, i + 1)?);
                    last = None;
                }
                continue;
            }
            if !in_vectors {
                continue;
            }
            if *first == "-CONT-" {
                let id = last.ok_or_else(|| bad(file, i + 1, "-CONT- without its grid line"))?;
                let r = three(&words[1..], file, i + 1)?;
                if let Some(v) = shapes.get_mut(&id).and_then(|v| v.last_mut()) {
                    v[3..].copy_from_slice(&r);
                }
            } else {
                if eigenvalues.is_empty() {
                    return Err(bad(file, i + 1, "a grid line before any $EIGENVALUE"));
                }
                let id: i64 = first
                    .parse()
                    .map_err(|_| bad(file, i + 1, format!("{first:?}: expected a grid id")))?;
                let t = three(words.get(2..).unwrap_or(&[]), file, i + 1)?;
                shapes
                    .entry(id)
                    .or_default()
                    .push([t[0], t[1], t[2], 0.0, 0.0, 0.0]);
                last = Some(id);
            }
        }
        Ok(Self {
            eigenvalues,
            generalized_masses: None,
            shapes,
        })
    }

    fn parse_f06(text: &str, file: &Path) -> Result<Self> {
        let mut eigenvalues = Vec::new();
        let mut shapes: BTreeMap<i64, Vec<[f64; 6]>> = BTreeMap::new();
        let mut pending: Option<f64> = None;
        let mut in_table = false;
        let mut current_mode: Option<usize> = None;
        for (i, line) in text.lines().enumerate() {
            let t = line.trim();
            if let Some(rest) = t.strip_prefix("EIGENVALUE =") {
                let v = rest.split_whitespace().next().unwrap_or("");
                pending = Some(number(v, file, i + 1)?);
                in_table = false;
                continue;
            }
            if let Some(pos) = line.find("R E A L   E I G E N V E C T O R   N O .") {
                let no: usize = line[pos + 39..]
                    .trim()
                    .parse()
                    .map_err(|_| bad(file, i + 1, "eigenvector number"))?;
                if current_mode != Some(no) {
                    let value = pending
                        .ok_or_else(|| bad(file, i + 1, "an eigenvector without EIGENVALUE ="))?;
                    eigenvalues.push(value);
                    current_mode = Some(no);
                }
                in_table = false;
                continue;
            }
            if t.starts_with("POINT ID.") {
                in_table = current_mode.is_some();
                continue;
            }
            if !in_table {
                continue;
            }
            let words: Vec<&str> = t.split_whitespace().collect();
            if words.len() < 8 || words[0].parse::<i64>().is_err() {
                in_table = !t.is_empty() && !t.starts_with('1');
                continue;
            }
            let id: i64 = words[0].parse().unwrap_or_default();
            let mut v = [0.0; 6];
            for (k, w) in words[2..8].iter().enumerate() {
                v[k] = number(w, file, i + 1)?;
            }
            let per_grid = shapes.entry(id).or_default();
            if per_grid.len() + 1 == eigenvalues.len() {
                per_grid.push(v);
            }
        }
        let f06 = F06::parse(text, file)?;
        let generalized_masses = f06
            .real_eigen_table("", file)
            .ok()
            .map(|t| {
                t.rows
                    .iter()
                    .map(|r| r.generalized_mass)
                    .collect::<Vec<f64>>()
            })
            .filter(|g| g.len() >= eigenvalues.len())
            .map(|g| g[..eigenvalues.len()].to_vec());
        Ok(Self {
            eigenvalues,
            generalized_masses,
            shapes,
        })
    }
}

fn three(words: &[&str], file: &Path, line: usize) -> Result<[f64; 3]> {
    if words.len() < 3 {
        return Err(bad(file, line, "expected three components"));
    }
    Ok([
        number(words[0], file, line)?,
        number(words[1], file, line)?,
        number(words[2], file, line)?,
    ])
}

/// `modes` as a punch file (module docs), titled `title`.
pub fn write_punch(modes: &NastranModes, title: &str) -> String {
    let mut out = String::new();
    let mut seq = 0;
    let mut line = |text: String, out: &mut String| {
        seq += 1;
        let _ = writeln!(out, "{text:<72}{seq:>8}");
    };
    line(format!("$TITLE   = {title}"), &mut out);
    line("$EIGENVECTOR".into(), &mut out);
    line("$REAL OUTPUT".into(), &mut out);
    for (m, value) in modes.eigenvalues.iter().enumerate() {
        line(
            format!(
                "$EIGENVALUE = {}  MODE = {:>5}",
                fortran_e(*value, 9, 16),
                m + 1
            ),
            &mut out,
        );
        for (id, v) in &modes.shapes {
            // T1–T3 on the grid's line, R1–R3 on its continuation.
            let s = v[m];
            for (lead, three) in [
                (format!("{id:>10}{:>8}", "G"), &s[..3]),
                (format!("{:<18}", "-CONT-"), &s[3..]),
            ] {
                let [a, b, c] = [0, 1, 2].map(|i| fortran_e(three[i], 9, 16));
                line(format!("{lead}{a:>18}{b:>18}{c:>18}"), &mut out);
            }
        }
    }
    out
}

/// `modes` as f06 pages: the REAL EIGENVALUES table (generalized masses 1 when not given) and
/// one REAL EIGENVECTOR table per mode (module docs).
pub fn write_f06(modes: &NastranModes, title: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "1    {title}");
    let _ = writeln!(
        out,
        "                                              R E A L   E I G E N V A L U E S"
    );
    let _ = writeln!(
        out,
        "   MODE    EXTRACTION      EIGENVALUE            RADIANS             CYCLES            GENERALIZED         GENERALIZED"
    );
    let _ = writeln!(
        out,
        "    NO.       ORDER                                                                       MASS              STIFFNESS"
    );
    for (m, &l) in modes.eigenvalues.iter().enumerate() {
        let g = modes.generalized_masses.as_ref().map_or(1.0, |g| g[m]);
        let w = l.max(0.0).sqrt();
        let _ = writeln!(
            out,
            " {:>8}  {:>8}        {}        {}        {}        {}        {}",
            m + 1,
            m + 1,
            fortran_e(l, 9, 16),
            fortran_e(w, 9, 16),
            fortran_e(w / std::f64::consts::TAU, 9, 16),
            fortran_e(g, 9, 16),
            fortran_e(g * l, 9, 16)
        );
    }
    for (m, &l) in modes.eigenvalues.iter().enumerate() {
        let _ = writeln!(out, "1    {title}");
        let _ = writeln!(out, "      EIGENVALUE = {}", fortran_e(l, 9, 16));
        let _ = writeln!(
            out,
            "          CYCLES = {}         R E A L   E I G E N V E C T O R   N O . {:>10}",
            fortran_e(l.max(0.0).sqrt() / std::f64::consts::TAU, 6, 13),
            m + 1
        );
        let _ = writeln!(out, " ");
        let _ = writeln!(
            out,
            "      POINT ID.   TYPE          T1             T2             T3             R1             R2             R3"
        );
        for (id, v) in &modes.shapes {
            let s = v[m];
            let _ = writeln!(
                out,
                " {id:>13}      G   {}  {}  {}  {}  {}  {}",
                fortran_e(s[0], 9, 16),
                fortran_e(s[1], 9, 16),
                fortran_e(s[2], 9, 16),
                fortran_e(s[3], 9, 16),
                fortran_e(s[4], 9, 16),
                fortran_e(s[5], 9, 16)
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> NastranModes {
        let mut shapes = BTreeMap::new();
        shapes.insert(
            3,
            vec![[-1.234567891e-3, 2.0, -3.5e7, 4.0e-9, -0.125, 1.0]; 2],
        );
        shapes.insert(12, vec![[0.5, -0.25, 0.0, -7.654321e2, 1.0e-20, -9.99]; 2]);
        NastranModes {
            eigenvalues: vec![-2.5e-12, 3.1415926535e3],
            generalized_masses: Some(vec![1.0, 2.5]),
            shapes,
        }
    }

    fn close(a: &NastranModes, b: &NastranModes) -> bool {
        let near = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
        a.eigenvalues
            .iter()
            .zip(&b.eigenvalues)
            .all(|(x, y)| near(*x, *y))
            && a.shapes.keys().eq(b.shapes.keys())
            && a.shapes.values().zip(b.shapes.values()).all(|(u, v)| {
                u.iter()
                    .flatten()
                    .zip(v.iter().flatten())
                    .all(|(x, y)| near(*x, *y))
            })
    }

    /// Nastran's punch columns: 72 characters of data and an 8-character sequence number on
    /// every line (a wider value would be cut at column 72), ten digits read back.
    #[test]
    fn punch_lines_keep_nastrans_columns_and_read_back() {
        let modes = sample();
        let text = write_punch(&modes, "round trip");
        assert!(text.lines().all(|l| l.len() == 80), "{text}");
        let back = NastranModes::parse(&text, "a.pch".as_ref()).unwrap();
        assert!(back.generalized_masses.is_none());
        assert!(close(&back, &modes), "{back:?}");
    }

    #[test]
    fn f06_pages_read_back_with_their_generalized_masses() {
        let modes = sample();
        let back = NastranModes::parse(&write_f06(&modes, "round trip"), "a.f06".as_ref()).unwrap();
        assert_eq!(back.generalized_masses, modes.generalized_masses);
        assert!(close(&back, &modes), "{back:?}");
    }

    /// A punch file as Nastran writes several outputs: the SPCF block and a second subcase
    /// after the eigenvectors are not read as modes.
    #[test]
    fn only_the_first_subcases_eigenvectors_are_read() {
        let vectors = write_punch(&sample(), "blocks");
        let spcf = "$SPCF\n$EIGENVALUE = 1.0  MODE = 1\n         3       G      1.0  2.0  3.0\n";
        let text = format!(
            "$SUBCASE ID = 1\n{vectors}{spcf}$SUBCASE ID = 2\n$EIGENVECTOR\n$EIGENVALUE = 9.0 MODE = 1\n"
        );
        let back = NastranModes::parse(&text, "a.pch".as_ref()).unwrap();
        assert_eq!(back.eigenvalues.len(), 2, "{:?}", back.eigenvalues);
        assert!(close(&back, &sample()));
    }

    #[test]
    fn a_grid_missing_from_a_mode_is_refused() {
        let mut text = write_punch(&sample(), "cut");
        // Drop the last grid of the last mode (its two lines).
        let lines: Vec<&str> = text.lines().collect();
        text = lines[..lines.len() - 2].join("\n");
        let e = NastranModes::parse(&text, "cut.pch".as_ref())
            .unwrap_err()
            .to_string();
        assert!(e.contains("grid 12"), "{e}");
    }
}
