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
use asefin_testing::tables::{at_mach, numbered_modes};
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
    /// Eigenvalue λ \[rad/s\] (deck units of time): (f06, asefin).
    eigenvalue: (c64, c64),
}

/// The per-point comparison of one subcase.
struct Comparison {
    /// Every oscillatory root of the f06 (KFREQ > 0), on its one asefin branch.
    rows: Vec<Row>,
    /// The f06's real roots (KFREQ = 0), counted and not compared (see `real_roots_are_counted`).
    real_roots: usize,
}

/// GAF table of Mach `mach` from the QHH matrices in MKAERO1 order.
fn gaf_at(mach: f64, pairs: &[(f64, f64)], qhh: &[Mat<c64>], b: f64) -> GafTable {
    let (k, matrices) = at_mach(mach, pairs, qhh);
    GafTable::new(mach, b, k, numbered_modes(qhh[0].nrows()), matrices).unwrap()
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
    compare_with(subcase, flutter_id, interp, 1.0)
}

/// `compare` with Im Q scaled by `im_scale` (1 for Nastran's table; otherwise an injected
/// error in the aerodynamic damping, for the negative control).
fn compare_with(subcase: u32, flutter_id: i64, interp: Interp, im_scale: f64) -> Comparison {
    let deck = Deck::read(data("bah_plane_qhh.bdf")).unwrap();
    let aero = aero(&deck).unwrap();
    let b = aero.refc / 2.0;
    let pairs = mkaero_pairs(&deck).unwrap();
    let op4 = Op4File::read(data("bah_plane_qhh.op4")).unwrap();
    let qhh: Vec<Mat<c64>> = op4
        .all("QHH")
        .map(|m| {
            let q = m.to_complex();
            Mat::from_fn(q.nrows(), q.ncols(), |i, j| {
                c64::new(q[(i, j)].re, im_scale * q[(i, j)].im)
            })
        })
        .collect();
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
    let at = |branch: usize, velocity: f64| {
        analysis.branches[branch]
            .points
            .iter()
            .find(|p| (p.velocity - velocity).abs() < 1e-6 * velocity)
            .unwrap_or_else(|| panic!("velocity {velocity} in asefin's list"))
    };
    let distance = |branch: usize, r: &asefin_nastran::FlutterRow| {
        let p = at(branch, r.velocity);
        (c64::new(p.eigenvalue_real, p.eigenvalue_imag) - r.eigenvalue).norm()
    };
    // One asefin branch per Nastran POINT, fixed for the whole sweep: the pairs of least
    // eigenvalue distance at each point's first oscillatory velocity, taken one to one
    // (greedy on the sorted distances). The labels may differ (asefin follows each branch
    // from V₀/20 by continuation, Nastran restarts every velocity from the in-vacuo mode);
    // every later root of a POINT is compared on its one branch, never re-matched.
    let mut candidates: Vec<(f64, usize, usize)> = Vec::new();
    for (s_index, s) in summaries.iter().enumerate() {
        if let Some(first) = s.rows.iter().find(|r| r.kfreq > 0.0) {
            for b in 0..analysis.branches.len() {
                candidates.push((distance(b, first), s_index, b));
            }
        }
    }
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut branch_of: Vec<Option<usize>> = vec![None; summaries.len()];
    let mut taken = vec![false; analysis.branches.len()];
    for (_, s_index, b) in candidates {
        if branch_of[s_index].is_none() && !taken[b] {
            branch_of[s_index] = Some(b);
            taken[b] = true;
        }
    }
    let mut rows = Vec::new();
    let mut real_roots = 0;
    for (s, branch) in summaries.iter().zip(&branch_of) {
        assert!((s.mach - mach).abs() < 1e-4);
        real_roots += s.rows.iter().filter(|r| r.kfreq == 0.0).count();
        let Some(branch) = *branch else { continue };
        for r in s.rows.iter().filter(|r| r.kfreq > 0.0) {
            let p = at(branch, r.velocity);
            let lambda = c64::new(p.eigenvalue_real, p.eigenvalue_imag);
            let g = DampingConvention::Nastran.damping(lambda);
            rows.push(Row {
                mode: s.point,
                asefin_branch: branch + 1,
                velocity: r.velocity,
                kfreq: r.kfreq,
                frequency: (r.frequency, p.frequency_hz),
                damping: (r.damping, g),
                eigenvalue: (r.eigenvalue, lambda),
            });
        }
    }
    let total: usize = summaries.iter().map(|s| s.rows.len()).sum();
    assert_eq!(
        rows.len() + real_roots,
        total,
        "every f06 row compared or counted as real"
    );
    Comparison { rows, real_roots }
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

/// The upper end of the MKAERO1 table's widest interval, (0.001, 0.05): a root whose reduced
/// frequency lies below it sits where Q(k) is interpolated across a factor of 50 in k, so Q there
/// is a property of the interpolant, not of the data.
const WIDE_INTERVAL_END: f64 = 0.05;

/// Relative eigenvalue tolerance |Δλ|/|λ| of a root inside the tabulated k: twice the largest
/// measured, 5.4e-4 (subcase 2 mode 7 at k ≈ 0.33).
const TABULATED: f64 = 1e-3;

/// Relative eigenvalue tolerance below `WIDE_INTERVAL_END`: twice the largest measured there,
/// 4.9e-2 (subcase 2 mode 2 at 334 m/s, k = 0.008).
const WIDE_INTERVAL: f64 = 0.1;

/// The worst ratio of error to bound over every oscillatory root of the f06, against asefin's
/// root on the same branch at the same velocity with asefin's spline (`cubic`); the check passes
/// below 1. Inside the tabulated k the bound is |Δλ|/|λ| < `TABULATED`. Below
/// `WIDE_INTERVAL_END` both of these hold: `WIDE_INTERVAL`, and 1e-3 plus twice the distance
/// between asefin's roots with two interpolants of the same table (`linear`: linear in k), the
/// model-form uncertainty of Q there (Nastran's own interpolant measured within 1.3 times that
/// distance, subcase 1 mode 4, k ≈ 0.005).
fn worst_ratio(subcase: u32, cubic: &Comparison, linear: &Comparison) -> f64 {
    assert_eq!(cubic.rows.len(), linear.rows.len());
    let (mut worst, mut ratio) = ((0.0_f64, 0.0_f64), 0.0_f64);
    for (c, l) in cubic.rows.iter().zip(&linear.rows) {
        assert_eq!((c.mode, c.asefin_branch), (l.mode, l.asefin_branch));
        let (nastran, asefin) = c.eigenvalue;
        let scale = nastran.norm();
        let error = (asefin - nastran).norm() / scale;
        let here = if c.kfreq < WIDE_INTERVAL_END {
            let interpolant = TABULATED + 2.0 * (asefin - l.eigenvalue.1).norm() / scale;
            (error / WIDE_INTERVAL).max(error / interpolant)
        } else {
            error / TABULATED
        };
        if here >= 1.0 {
            eprintln!(
                "subcase {subcase} point {} V {} k {}: |dλ|/|λ| {error:.3e}, {here:.2} of its bound \
                 (f {:?}, g {:?})",
                c.mode, c.velocity, c.kfreq, c.frequency, c.damping
            );
        }
        ratio = ratio.max(here);
        let slot = if c.kfreq < WIDE_INTERVAL_END {
            &mut worst.1
        } else {
            &mut worst.0
        };
        *slot = slot.max(error);
    }
    eprintln!(
        "subcase {subcase}: {} roots, worst |dλ|/|λ| {:.2e} tabulated k, {:.2e} below k = 0.05; \
         {ratio:.2} of the bound",
        cubic.rows.len(),
        worst.0,
        worst.1
    );
    ratio
}

fn check(subcase: u32, cubic: &Comparison, linear: &Comparison) {
    let ratio = worst_ratio(subcase, cubic, linear);
    assert!(ratio < 1.0, "subcase {subcase}: {ratio:.2} of the bound");
}

/// Each Nastran POINT on one asefin branch: (POINT, asefin branch), both 1-based.
fn branch_map(c: &Comparison) -> Vec<(usize, usize)> {
    let mut map: Vec<(usize, usize)> = c.rows.iter().map(|r| (r.mode, r.asefin_branch)).collect();
    map.dedup();
    map
}

#[test]
fn subcase_1_mach_0() {
    let c = compare(1, 501, Interp::Cubic);
    let linear = compare(1, 501, Interp::Linear);
    report("subcase 1", &c);
    check(1, &c, &linear);
    // Every oscillatory POINT compared at every velocity; asefin's continuation labels
    // Nastran's points 6 and 7 the other way round (its branch 7 starts from in-vacuo mode 7
    // at V₀/20 and arrives below branch 6), so they are paired across.
    assert_eq!(
        branch_map(&c),
        [(4, 4), (5, 5), (6, 7), (7, 6), (8, 8), (9, 9), (10, 10)]
    );
    // The sensitivity to the interpolation in k (for docs/validation.md): linear in k, and
    // linear in Re Q and Im Q / k, move the k ≈ 0.006 root by 3 % (away from Nastran's).
    let linear = report("subcase 1 linear", &linear);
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
    report("subcase 2", &c);
    check(2, &c, &compare(2, 502, Interp::Linear));
    // Nastran's POINT 2 (the heavily damped short-period-like root, g ≈ −2.3) is asefin's
    // branch 1; asefin's branch 2 holds Nastran's real POINT 1.
    assert_eq!(
        branch_map(&c),
        [
            (2, 1),
            (3, 3),
            (4, 4),
            (5, 5),
            (6, 6),
            (7, 7),
            (8, 8),
            (9, 9),
            (10, 10)
        ]
    );
}

/// The f06's real roots (KFREQ = 0) are not compared, and the test says how many there are:
/// Nastran evaluates them with its own k → 0 limit of Q_I/k, asefin at the table's smallest
/// k = 0.001 (`PkOptions`' floor), and the two disagree (subcase 1 at V = 4774: Nastran
/// 0.260, 80.4, 492.1 1/s; asefin +0.339 (twice), −137.3 1/s). Counted so that a change in the
/// f06 reading or in the oscillatory filter shows here: subcase 1 POINTs 1–3 at its 22
/// velocities; subcase 2 POINT 1 at its 30 velocities and POINT 2 at the 8 past 334 m/s, where
/// its k has reached 0 (its oscillatory rows up to there are compared).
#[test]
fn real_roots_are_counted() {
    assert_eq!(compare(1, 501, Interp::Cubic).real_roots, 3 * 22);
    assert_eq!(compare(2, 502, Interp::Cubic).real_roots, 30 + 8);
}

/// Negative control: Nastran's table with its imaginary part (the aerodynamic damping) 3 % too
/// small, a factor error in one term of the p-k equation, exceeds the bound of subcase 2.
#[test]
fn a_damping_term_three_percent_low_fails_the_check() {
    let wrong = compare_with(2, 502, Interp::Cubic, 0.97);
    let linear = compare_with(2, 502, Interp::Linear, 0.97);
    let ratio = worst_ratio(2, &wrong, &linear);
    assert!(
        ratio > 1.0,
        "a 3 % error in Im Q passed the BAH comparison ({ratio:.2})"
    );
}
