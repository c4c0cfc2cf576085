//! `asefin flutter --format nastran` and FLFACT schedules:
//!
//! - a p-k result formatted as Nastran's FLUTTER SUMMARY and read back by asefin-nastran's f06
//!   reader gives the branch points (to the printed digits), and its DAMPING column is
//!   Nastran's g = 2 Re λ / Im λ of the p-k result itself (not asefin's 2 Re λ / |λ|);
//! - the BAH wing deck's FLUTTER/FLFACT sets (MSC Nastran SOL 145, two PK subcases) expand to
//!   the points its f06 lists (Mach, density ratio, every velocity), and p-k over that schedule
//!   on Nastran's own QHH and generalized masses and stiffnesses gives the f06's frequencies.

#![allow(clippy::unwrap_used)]

use crate::support::gaf_at;
use asefin::nastran::{SummaryOptions, flutter_summaries, scheduled_summaries};
use asefin_analysis::{
    DampingConvention, FlightSchedule, GafInterpolant, ModeLabels, PkOptions, PkProblem,
    ScheduleMethod, pk_flutter, pk_schedule,
};
use asefin_core::{Mat, c64};
use asefin_nastran::solution::flutter_schedule;
use asefin_nastran::{Deck, F06, aero, write_flutter_summaries};
use std::path::PathBuf;

fn bah(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../asefin-nastran/tests/data/bah_plane")
        .join(name)
}

/// A two-mode typical section with a GAF that couples the modes (flutters near 60 m/s).
fn typical_section() -> PkProblem {
    let ks = [0.0, 0.2, 0.5, 1.0, 2.0];
    let q: Vec<Mat<c64>> = ks
        .iter()
        .map(|&k| {
            Mat::from_fn(2, 2, |i, j| match (i, j) {
                (0, 0) => c64::new(0.0, -0.8 * k),
                (0, 1) => c64::new(-1.2, -0.6 * k),
                (1, 0) => c64::new(0.0, 0.1 * k),
                _ => c64::new(0.25, -0.05 * k),
            })
        })
        .collect();
    PkProblem {
        mass: Mat::from_fn(2, 2, |i, j| if i == j { [1.0, 0.25][i] } else { 0.1 }),
        damping: Mat::zeros(2, 2),
        stiffness: Mat::from_fn(2, 2, |i, j| if i == j { [4.0e3, 2.5e4][i] } else { 0.0 }),
        semichord: 0.1,
        gaf: GafInterpolant::new(&ks, &q).unwrap(),
        labels: ModeLabels::modal(["bending", "torsion"]),
    }
}

#[test]
fn summary_round_trip_and_nastran_damping() {
    let problem = typical_section();
    let flight = FlightSchedule::Fixed {
        density: 1.225,
        mach: 0.3,
    };
    let velocities: Vec<f64> = (1..=12).map(|i| 10.0 * i as f64).collect();
    let analysis = pk_flutter(&problem, &flight, &velocities, &PkOptions::default()).unwrap();
    let options = SummaryOptions {
        semichord: problem.semichord,
        reference_density: 1.225,
        subcase: 4,
        method: "PK".into(),
        density_and_mach_columns: true,
        xz_symmetric: false,
    };
    let summaries = flutter_summaries(&analysis, &options, 1);
    let text = write_flutter_summaries(&summaries, "TYPICAL SECTION", "PK METHOD");
    let back = F06::parse(&text, "ts.f06").unwrap();
    assert_eq!(back.flutter_summaries.len(), 2);
    // asefin's own result in Nastran's convention, and in its own.
    let nastran = analysis
        .clone()
        .with_damping_convention(DampingConvention::Nastran, Some(problem.semichord));
    let mut differ = 0usize;
    for (s, (branch, own)) in back
        .flutter_summaries
        .iter()
        .zip(nastran.branches.iter().zip(&analysis.branches))
    {
        assert_eq!((s.subcase, s.mach, s.density_ratio), (Some(4), 0.3, 1.0));
        assert_eq!(s.rows.len(), branch.points.len());
        for ((r, p), a) in s.rows.iter().zip(&branch.points).zip(&own.points) {
            let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(1e-30);
            assert!(rel(r.velocity, p.velocity) < 1e-7);
            assert!(rel(r.frequency, p.frequency_hz) < 1e-7);
            assert!(rel(r.eigenvalue.re, p.eigenvalue_real) < 1e-7);
            assert!(rel(r.eigenvalue.im, p.eigenvalue_imag) < 1e-7);
            assert!((r.kfreq - p.reduced_frequency.unwrap()).abs() < 5e-5);
            assert_eq!(r.density, Some(1.225));
            // DAMPING is the p-k result's own 2 Re λ / Im λ …
            assert!((r.damping - p.damping).abs() <= 1e-7 * p.damping.abs().max(1e-6));
            assert!(
                (r.damping - 2.0 * p.eigenvalue_real / p.eigenvalue_imag).abs()
                    <= 1e-7 * r.damping.abs().max(1e-6)
            );
            // … and not asefin's 2 Re λ / |λ| where the damping is not light.
            if rel(r.damping, a.damping) > 1e-5 {
                differ += 1;
            }
        }
    }
    assert!(
        differ > 0,
        "the two conventions differ on heavily damped rows"
    );
}

/// Source: MSC Nastran's f06 of the BAH wing (the points of its FLUTTER SUMMARY pages).
#[test]
fn bah_flfact_schedules_give_the_f06_points() {
    let deck = Deck::read(bah("bah_plane_qhh.bdf")).unwrap();
    let f06 = F06::read(bah("bah_plane_qhh.f06")).unwrap();
    for (subcase, id) in [(1u32, 501i64), (2, 502)] {
        let schedule = flutter_schedule(&deck, id).unwrap();
        assert_eq!(schedule.method, ScheduleMethod::Pk);
        let groups = schedule.groups().unwrap();
        assert_eq!(groups.len(), 1, "one density and one Mach per subcase");
        let g = &groups[0];
        let summaries = f06.summaries_of(subcase);
        assert_eq!(summaries.len(), 10, "one point per mode");
        for s in summaries {
            assert!(
                (s.mach - g.mach).abs() < 1e-4 && (s.density_ratio - g.density_ratio).abs() < 1e-4
            );
            // Nastran repeats the last velocity when it prints vectors (a negative FLFACT).
            let mut printed: Vec<f64> = s.rows.iter().map(|r| r.velocity).collect();
            printed.dedup();
            assert_eq!(printed.len(), g.velocities.len(), "subcase {subcase}");
            for (p, v) in printed.iter().zip(&g.velocities) {
                assert!((p - v).abs() < 1e-4 * v, "subcase {subcase}: {p} vs {v}");
            }
        }
    }
    let e = flutter_schedule(&deck, 999).unwrap_err().to_string();
    assert!(e.contains("FLUTTER 999"), "{e}");
}

/// Source: MSC Nastran's f06 of the BAH wing, subcase 2 (PK, Mach 0.2, 30 velocities): p-k
/// over the deck's own schedule on Nastran's QHH and generalized matrices, and the summary
/// printed by asefin and read back, against the f06's oscillatory roots (frequency, damping).
#[test]
fn bah_schedule_pk_against_the_f06() {
    let crate::support::BahPlane {
        deck,
        pairs,
        qhh,
        modes,
        f06,
    } = crate::support::BahPlane::read();
    let aero = aero(&deck).unwrap();
    let n = modes.rows.len();
    let diag = |v: Vec<f64>| Mat::from_fn(n, n, |i, j| if i == j { v[i] } else { 0.0 });
    let schedule = flutter_schedule(&deck, 502).unwrap();
    let problem_at = |mach: f64| -> Result<PkProblem, asefin_analysis::AnalysisError> {
        let t = gaf_at(mach, &pairs, &qhh, aero.refc / 2.0);
        let mut labels = ModeLabels::modal(t.mode_names.clone());
        labels.frequencies = Some(modes.rows.iter().map(|r| r.radians).collect());
        Ok(PkProblem {
            mass: diag(modes.rows.iter().map(|r| r.generalized_mass).collect()),
            damping: Mat::zeros(n, n),
            stiffness: diag(modes.rows.iter().map(|r| r.generalized_stiffness).collect()),
            semichord: t.reference_semichord,
            gaf: GafInterpolant::new(&t.reduced_frequencies, &t.matrices)?,
            labels,
        })
    };
    let results = pk_schedule(problem_at, &schedule, &PkOptions::default()).unwrap();
    let options = SummaryOptions {
        semichord: aero.refc / 2.0,
        reference_density: aero.rhoref,
        subcase: 2,
        method: "PK".into(),
        density_and_mach_columns: false,
        // The deck's `AERO,2,1.,4.,1.225, 1`: SYMXZ = 1, a half model mirrored in y = 0.
        xz_symmetric: true,
    };
    let text = write_flutter_summaries(
        &scheduled_summaries(&results, schedule.method, &options),
        "BAH WING",
        "PK METHOD",
    );
    let ours = F06::parse(&text, "asefin.f06").unwrap();
    assert_eq!(ours.flutter_summaries.len(), n);
    // The configuration line as the f06 prints it: the BAH wing's AERO has SYMXZ = 1.
    assert!(f06.flutter_summaries.iter().all(|s| s.xz_symmetric));
    assert!(ours.flutter_summaries.iter().all(|s| s.xz_symmetric));
    let (compared, worst) = against_bah_subcase_2(&ours, &f06);
    eprintln!(
        "BAH subcase 2 by schedule: {compared} roots, worst |dλ|/|λ| {:.2e} (k ≥ 0.05), {:.2e} (k < 0.05)",
        worst.0, worst.1
    );
}

/// Every oscillatory root of the BAH f06's subcase 2 against asefin's printed summary `ours`,
/// POINT by POINT: each f06 POINT is paired, one to one, with the asefin POINT whose root is
/// nearest at the f06 POINT's first oscillatory velocity, and every later root of the POINT is
/// compared on that pairing (never re-matched per velocity). Tolerances on |Δλ|/|λ|: 1e-3 at
/// k ≥ 0.05, twice the 5.4e-4 measured on these roots in `asefin-nastran`'s `bah_wing`; below
/// k = 0.05, inside the MKAERO1 table's widest interval (0.001, 0.05) where Q(k) is the
/// interpolant's, 0.1, twice the 4.9e-2 measured there (POINT 2 at 334 m/s, k = 0.008), the
/// model-form bound that `bah_wing` derives from two interpolants of the same table. Returns
/// the number of roots compared and the worst error (k ≥ 0.05, k < 0.05).
pub(crate) fn against_bah_subcase_2(ours: &F06, f06: &F06) -> (usize, (f64, f64)) {
    let nastran = f06.summaries_of(2);
    let points = &ours.flutter_summaries;
    let root_at = |point: usize, velocity: f64| {
        points[point]
            .rows
            .iter()
            .find(|o| (o.velocity - velocity).abs() < 1e-4 * velocity)
            .unwrap_or_else(|| panic!("velocity {velocity} in asefin's POINT {}", point + 1))
    };
    let mut candidates: Vec<(f64, usize, usize)> = Vec::new();
    for (i, s) in nastran.iter().enumerate() {
        if let Some(first) = s.rows.iter().find(|r| r.kfreq > 0.0) {
            for j in 0..points.len() {
                let d = (root_at(j, first.velocity).eigenvalue - first.eigenvalue).norm();
                candidates.push((d, i, j));
            }
        }
    }
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut pair: Vec<Option<usize>> = vec![None; nastran.len()];
    let mut taken = vec![false; points.len()];
    for (_, i, j) in candidates {
        if pair[i].is_none() && !taken[j] {
            pair[i] = Some(j);
            taken[j] = true;
        }
    }
    let (mut compared, mut worst) = (0usize, (0.0_f64, 0.0_f64));
    for (s, j) in nastran.iter().zip(&pair) {
        let Some(j) = *j else { continue };
        for r in s.rows.iter().filter(|r| r.kfreq > 0.0) {
            let o = root_at(j, r.velocity);
            let error = (o.eigenvalue - r.eigenvalue).norm() / r.eigenvalue.norm();
            let (bound, slot) = if r.kfreq >= 0.05 {
                (1e-3, &mut worst.0)
            } else {
                (0.1, &mut worst.1)
            };
            assert!(
                error < bound,
                "f06 POINT {} (asefin POINT {}) V {} k {}: |dλ|/|λ| {error:.3e} (f {} / {}, g {} / {})",
                s.point,
                j + 1,
                r.velocity,
                r.kfreq,
                r.frequency,
                o.frequency,
                r.damping,
                o.damping
            );
            *slot = slot.max(error);
            compared += 1;
        }
    }
    // Every oscillatory row of the subcase (the real roots are counted in `bah_wing`).
    assert_eq!(compared, 262);
    (compared, worst)
}
