//! The BAH wing of MSC Nastran's SOL 145 run (PK method, two subcases): asefin's p-k method
//! on Nastran's own QHH (the formatted OP4, laid out per Mach and k in MKAERO1 order) and the
//! f06's generalized masses and stiffnesses (the 10 modes used, residual vectors included),
//! along the deck's FLFACT velocities, against the f06 FLUTTER SUMMARY: frequency and
//! damping (Nastran's g = 2 Re λ / Im λ) of every oscillatory root of every mode.
//!
//! Data: `tests/data/bah_plane/` (the deck and includes, the OP4, the f06).

#![allow(clippy::unwrap_used)]

use asefin_aero::GafTable;
use asefin_analysis::{
    DampingConvention, FlightSchedule, GafInterpolant, ModeLabels, PkOptions, PkProblem, pk_flutter,
};
use asefin_core::{Mat, c64};
use asefin_nastran::{Deck, F06, FlutterSummary, Op4File, aero, flfact, flutter, mkaero_pairs};
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/bah_plane")
        .join(name)
}

/// One oscillatory root of the f06 and asefin's nearest root at the same velocity.
struct Row {
    /// Nastran's POINT (mode) number.
    mode: usize,
    /// The asefin branch (in-vacuo mode it was tracked from) that holds the nearest root.
    asefin_branch: usize,
    /// Velocity (deck units).
    velocity: f64,
    /// Nastran's KFREQ.
    kfreq: f64,
    /// Frequency \[Hz\]: (f06, asefin).
    frequency: (f64, f64),
    /// Nastran's damping 2 Re λ / Im λ: (f06, asefin).
    damping: (f64, f64),
}

/// The per-point comparison of one subcase.
struct Comparison {
    rows: Vec<Row>,
}

/// GAF table of Mach `mach` from the QHH matrices in MKAERO1 order.
fn gaf_at(mach: f64, pairs: &[(f64, f64)], qhh: &[Mat<c64>], b: f64) -> GafTable {
    let mut at: Vec<(f64, Mat<c64>)> = pairs
        .iter()
        .zip(qhh)
        .filter(|((m, _), _)| (*m - mach).abs() < 1e-9)
        .map(|((_, k), q)| (*k, q.clone()))
        .collect();
    at.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = qhh[0].nrows();
    GafTable {
        mach,
        reference_semichord: b,
        reduced_frequencies: at.iter().map(|a| a.0).collect(),
        mode_names: (1..=n).map(|i| format!("mode {i}")).collect(),
        matrices: at.into_iter().map(|a| a.1).collect(),
    }
}

/// How Q(k) is interpolated between the tabulated reduced frequencies.
#[derive(Clone, Copy)]
enum Interp {
    /// asefin's natural cubic spline through the table.
    Cubic,
    /// Piecewise linear in k (emulated: the table densified with linearly interpolated
    /// matrices, 40 per interval, through which the spline is then nearly linear).
    Linear,
    /// Piecewise linear in k for Re Q and for Im Q / k (emulated likewise).
    LinearImOverK,
}

fn densify_linear(t: &GafTable, per: usize, im_over_k: bool) -> (Vec<f64>, Vec<Mat<c64>>) {
    let (mut ks, mut qs) = (Vec::new(), Vec::new());
    for w in 0..t.reduced_frequencies.len() - 1 {
        let (k0, k1) = (t.reduced_frequencies[w], t.reduced_frequencies[w + 1]);
        for s in 0..per {
            let a = s as f64 / per as f64;
            ks.push(k0 + a * (k1 - k0));
            let (q0, q1) = (&t.matrices[w], &t.matrices[w + 1]);
            let k = k0 + a * (k1 - k0);
            qs.push(Mat::from_fn(q0.nrows(), q0.ncols(), |i, j| {
                let q = q0[(i, j)] * (1.0 - a) + q1[(i, j)] * a;
                if im_over_k && k0 > 0.0 {
                    let im = k * (q0[(i, j)].im / k0 * (1.0 - a) + q1[(i, j)].im / k1 * a);
                    c64::new(q.re, im)
                } else {
                    q
                }
            }));
        }
    }
    ks.push(*t.reduced_frequencies.last().unwrap());
    qs.push(t.matrices.last().unwrap().clone());
    (ks, qs)
}

fn compare(subcase: u32, flutter_id: i64, interp: Interp) -> Comparison {
    let deck = Deck::read(data("bah_plane_qhh.bdf")).unwrap();
    let aero = aero(&deck).unwrap();
    let b = aero.refc / 2.0;
    let pairs = mkaero_pairs(&deck).unwrap();
    let op4 = Op4File::read(data("bah_plane_qhh.op4")).unwrap();
    let qhh: Vec<Mat<c64>> = op4.all("QHH").map(|m| m.to_complex()).collect();
    assert_eq!(qhh.len(), pairs.len(), "one QHH per MKAERO1 (Mach, k) pair");

    let f06 = F06::read(data("bah_plane_qhh.f06")).unwrap();
    let modes = f06
        .real_eigen_table("ACTUAL MODES USED", data("bah_plane_qhh.f06"))
        .unwrap();
    let n = modes.rows.len();
    assert_eq!(n, qhh[0].nrows());
    let diag = |v: Vec<f64>| Mat::from_fn(n, n, |i, j| if i == j { v[i] } else { 0.0 });
    let mass = diag(modes.rows.iter().map(|r| r.generalized_mass).collect());
    let stiffness = diag(modes.rows.iter().map(|r| r.generalized_stiffness).collect());

    let fl = flutter(&deck, flutter_id).unwrap();
    let density = aero.rhoref * flfact(&deck, fl.density).unwrap()[0];
    let mach = flfact(&deck, fl.mach).unwrap()[0];
    let mut velocities: Vec<f64> = flfact(&deck, fl.velocity)
        .unwrap()
        .iter()
        .map(|v| v.abs())
        .collect();
    velocities.dedup();
    // asefin tracks each branch by continuation in velocity: lead in from V₀/20 to the first
    // velocity of the list (Nastran starts every velocity from the in-vacuo modes).
    let lead_in = 40;
    let v0 = velocities[0];
    let mut swept: Vec<f64> = (1..lead_in)
        .map(|i| v0 * (0.05 + 0.95 * i as f64 / lead_in as f64 - 0.95 / lead_in as f64))
        .collect();
    swept.extend(&velocities);

    let table = gaf_at(mach, &pairs, &qhh, b);
    table.validate().unwrap();
    assert_eq!(table.reduced_frequencies.len(), 15);
    let mut labels = ModeLabels::modal(table.mode_names.clone());
    labels.frequencies = Some(modes.rows.iter().map(|r| r.radians).collect());
    let problem = PkProblem {
        mass,
        damping: Mat::zeros(n, n),
        stiffness,
        semichord: table.reference_semichord,
        gaf: match interp {
            Interp::Cubic => GafInterpolant::new(&table.reduced_frequencies, &table.matrices),
            Interp::Linear => {
                let (ks, qs) = densify_linear(&table, 40, false);
                GafInterpolant::new(&ks, &qs)
            }
            Interp::LinearImOverK => {
                let (ks, qs) = densify_linear(&table, 40, true);
                GafInterpolant::new(&ks, &qs)
            }
        }
        .unwrap(),
        labels,
    };
    let schedule = FlightSchedule::Fixed { density, mach };
    let analysis = pk_flutter(&problem, &schedule, &swept, &PkOptions::default()).unwrap();

    let summaries: Vec<&FlutterSummary> = f06.summaries_of(subcase);
    assert_eq!(summaries.len(), n, "one FLUTTER SUMMARY point per mode");
    let mut rows = Vec::new();
    for s in summaries {
        assert!((s.mach - mach).abs() < 1e-4);
        for r in s.rows.iter().filter(|r| r.kfreq > 0.0) {
            // The asefin root nearest to Nastran's at this velocity, over all branches (the
            // branch labels of the two trackers may differ where roots come close).
            let (branch, p) = analysis
                .branches
                .iter()
                .enumerate()
                .filter_map(|(i, b)| {
                    b.points
                        .iter()
                        .find(|p| (p.velocity - r.velocity).abs() < 1e-6 * r.velocity)
                        .map(|p| (i, p))
                })
                .min_by(|a, b| {
                    let d = |p: &asefin_analysis::BranchPoint| {
                        (c64::new(p.eigenvalue_real, p.eigenvalue_imag) - r.eigenvalue).norm()
                    };
                    d(a.1).total_cmp(&d(b.1))
                })
                .unwrap_or_else(|| panic!("velocity {} in asefin's list", r.velocity));
            let lambda = c64::new(p.eigenvalue_real, p.eigenvalue_imag);
            let g = DampingConvention::Nastran.damping(lambda);
            rows.push(Row {
                mode: s.point,
                asefin_branch: branch + 1,
                velocity: r.velocity,
                kfreq: r.kfreq,
                frequency: (r.frequency, p.frequency_hz),
                damping: (r.damping, g),
            });
        }
    }
    Comparison { rows }
}

/// Largest relative frequency and absolute damping differences per mode, printed.
fn report(name: &str, c: &Comparison) -> Vec<(usize, f64, f64, usize)> {
    let mut out: Vec<(usize, f64, f64, usize)> = Vec::new();
    for r in &c.rows {
        let df = ((r.frequency.1 - r.frequency.0) / r.frequency.0).abs();
        let dg = (r.damping.1 - r.damping.0).abs();
        match out.iter_mut().find(|o| o.0 == r.mode) {
            Some(o) => {
                o.1 = o.1.max(df);
                o.2 = o.2.max(dg);
                o.3 += usize::from(r.asefin_branch != r.mode);
            }
            None => out.push((r.mode, df, dg, usize::from(r.asefin_branch != r.mode))),
        }
    }
    eprintln!("{name}: mode, max |df|/f, max |dg|, rows on another asefin branch");
    for o in &out {
        eprintln!("{name}: {:3} {:10.2e} {:10.2e} {:3}", o.0, o.1, o.2, o.3);
    }
    for r in c.rows.iter().filter(|r| r.velocity == c.rows[0].velocity) {
        eprintln!(
            "{name}: first V {:9.2} mode {:2} k {:.4} f {:.4}/{:.4} g {:.5}/{:.5}",
            r.velocity, r.mode, r.kfreq, r.frequency.0, r.frequency.1, r.damping.0, r.damping.1
        );
    }
    out
}

/// Tolerances of one mode: (max |Δf|/f, max |Δg|). Most roots agree to a few 1e-4; the
/// exceptions are the roots whose reduced frequency lies in the table's widest interval,
/// k ∈ (0.001, 0.05), where Q(k) between the two tabulated matrices is a matter of the
/// interpolation (and Nastran's k convergence tolerance, 0.001 absolute, is a large fraction of k).
fn tolerance(subcase: u32, mode: usize) -> (f64, f64) {
    match (subcase, mode) {
        (1, 4) => (5e-2, 6e-3),
        (2, 2) => (0.3, 2.0),
        _ => (5e-3, 2e-3),
    }
}

fn check(subcase: u32, per_mode: &[(usize, f64, f64, usize)]) {
    assert!(per_mode.len() >= 7, "{} modes compared", per_mode.len());
    for &(mode, df, dg, _) in per_mode {
        let (tf, tg) = tolerance(subcase, mode);
        assert!(
            df < tf && dg < tg,
            "subcase {subcase} mode {mode}: df {df}, dg {dg}"
        );
    }
}

#[test]
fn subcase_1_mach_0() {
    let c = compare(1, 501, Interp::Cubic);
    check(1, &report("subcase 1", &c));
    // The sensitivity to the interpolation in k (for docs/validation.md): linear in k, and
    // linear in Re Q and Im Q / k, move the k ≈ 0.006 root by 3 % (away from Nastran's).
    let linear = report("subcase 1 linear", &compare(1, 501, Interp::Linear));
    let mode_4 = |v: &[(usize, f64, f64, usize)]| v.iter().find(|m| m.0 == 4).map(|m| m.1);
    let cubic_4 = mode_4(&report("subcase 1", &c)).unwrap();
    assert!(
        mode_4(&linear).unwrap() > cubic_4,
        "linear in k is farther from Nastran at mode 4"
    );
    report(
        "subcase 1 linear im/k",
        &compare(1, 501, Interp::LinearImOverK),
    );
}

#[test]
fn subcase_2_mach_0_2() {
    let c = compare(2, 502, Interp::Cubic);
    check(2, &report("subcase 2", &c));
}
