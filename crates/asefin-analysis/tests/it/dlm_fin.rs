//! State-space (Roger RFA + Karpel) and p-k flutter agree on doublet-lattice aerodynamics: the
//! reference fin planform (root chord 0.20 m, tip 0.10 m, span 0.15 m, 30° sweep, wall-mounted
//! with root reflection) at Mach 0.75, sea level, moving rigidly in plunge and pitch about
//! x = 0.07 m on springs (a stand-in for the reference fin's modes, whose modal model the
//! facade builds). Source of truth: the two methods are independent (p-k uses Q(k) directly,
//! the state space only the RFA); the issue requires agreement within 2 %.
#![allow(clippy::unwrap_used)]

use asefin_aero::{AeroModel, GafTable, LiftingSurface};
use asefin_aero::{BoxShapes, dlm::compute_gaf_from_box_shapes};
use asefin_analysis::{
    FlightSchedule, PkOptions, PkProblem, elastic_mode_labels, fin_state_space_flutter, pk_flutter,
};
use asefin_core::Mat;
use asefin_rfa::RfaModel;
use asefin_rfa::{RogerOptions, default_lags, fit_roger};
use asefin_statespace::{AeroelasticModel, StructuralPartition};

const B: f64 = 0.075;

fn table() -> GafTable {
    let surface = LiftingSurface::trapezoid(0.20, 0.10, 0.15, 30f64.to_radians(), 0.0, 8, 10);
    let model = AeroModel::new(vec![surface], true).unwrap();
    let rigid = BoxShapes::rigid_plunge_pitch(&model, B, 0.07);
    let n = model.box_count();
    // Mode 0: a dummy hinge mode with zero shape; modes 1, 2: plunge (h = b per unit), pitch.
    let shapes = BoxShapes {
        force: Mat::from_fn(
            n,
            3,
            |i, j| if j == 0 { 0.0 } else { rigid.force[(i, j - 1)] },
        ),
        collocation: Mat::from_fn(n, 3, |i, j| {
            if j == 0 {
                0.0
            } else {
                rigid.collocation[(i, j - 1)]
            }
        }),
        slope: Mat::from_fn(
            n,
            3,
            |i, j| if j == 0 { 0.0 } else { rigid.slope[(i, j - 1)] },
        ),
    };
    let k: Vec<f64> = vec![
        0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0,
    ];
    let names = ["hinge", "plunge", "pitch"].map(String::from);
    compute_gaf_from_box_shapes(&model, &shapes, &names, 0.75, B, &k).unwrap()
}

fn structure() -> StructuralPartition {
    // Fin of 0.126 kg, centre of mass 0.025 m aft of the pitch axis, radius of gyration 0.045 m.
    let m = 0.126;
    let xcg = 0.025;
    let ih = m * 0.045 * 0.045;
    let mass = Mat::from_fn(2, 2, |i, j| {
        [[m * B * B, -m * B * xcg], [-m * B * xcg, ih]][i][j]
    });
    let (wh, wt) = (
        2.0 * std::f64::consts::PI * 90.0,
        2.0 * std::f64::consts::PI * 160.0,
    );
    let stiff = Mat::from_fn(2, 2, |i, j| {
        if i == j {
            [m * B * B * wh * wh, ih * wt * wt][i]
        } else {
            0.0
        }
    });
    StructuralPartition {
        m_cc: ih,
        m_cs: Mat::zeros(1, 2),
        m_ss: mass,
        c_ss: Mat::zeros(2, 2),
        k_ss: stiff,
        root_rotation: vec![0.0, 0.0],
        output_shapes: None,
    }
}

#[test]
fn state_space_and_pk_agree_on_dlm_fin() {
    let table = table();
    let st = structure();
    let schedule = FlightSchedule::fixed_at_altitude(0.0, 0.75).unwrap();
    let velocities: Vec<f64> = (0..=60).map(|i| 60.0 + 10.0 * i as f64).collect();
    let pk = pk_flutter(
        &PkProblem::hinge_held(&st, &table).unwrap(),
        &schedule,
        &velocities,
        &PkOptions::default(),
    )
    .unwrap();
    let lags = default_lags(3.0, 4).unwrap();
    let fit = fit_roger(
        &table.reduced_frequencies,
        &table.matrices,
        &RogerOptions::with_lags(lags),
    )
    .unwrap();

    let labels = elastic_mode_labels(&st, &table.mode_names[1..]).unwrap();
    let model = AeroelasticModel::new(st.clone(), RfaModel::Roger(Box::new(fit)), B).unwrap();
    let ss = fin_state_space_flutter(&model, &schedule, &velocities, labels).unwrap();
    eprintln!("p-k: {:?}\nss: {:?}", pk.report, ss.report);
    let (fp, fs) = (
        pk.report.first_flutter().unwrap(),
        ss.report.first_flutter().unwrap(),
    );
    // The 4-lag Roger fit against p-k on the table itself: measured −0.23 % in speed, −0.86 % in
    // frequency; twice those.
    assert!(
        (fs.velocity / fp.velocity - 1.0).abs() < 0.005,
        "{} vs {}",
        fs.velocity,
        fp.velocity
    );
    assert!((fs.frequency_hz / fp.frequency_hz - 1.0).abs() < 0.018);
    assert_eq!(fs.mode, fp.mode);
}
