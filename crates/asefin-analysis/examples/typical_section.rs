//! V-g-f tables of the Hodges & Pierce typical section (p-k on the tabulated Theodorsen Q(k),
//! and the Roger RFA + Karpel state space), printed as Markdown for the validation draft.
//!
//! Run: `cargo run -p asefin-analysis --example typical_section`.
#![allow(clippy::unwrap_used, missing_docs)]

#[path = "../tests/it/support/mod.rs"]
mod support;

use asefin_analysis::{
    FlightSchedule, FlutterAnalysis, PkOptions, fin_state_space_flutter, pk_flutter,
};
use asefin_rfa::RationalApproximation;
use support::{TypicalSection, exact_flutter, pk_problem, roger_model};

fn main() {
    let s = TypicalSection::hodges_pierce();
    let schedule = FlightSchedule::Fixed {
        density: s.rho,
        mach: 0.0,
    };
    let scale = s.b * s.omega_theta;
    let velocities: Vec<f64> = (1..=30).map(|i| 0.1 * i as f64 * scale).collect();
    let pk = pk_flutter(
        &pk_problem(&s),
        &schedule,
        &velocities,
        &PkOptions::default(),
    )
    .unwrap();
    let (model, labels) = roger_model(&s, vec![0.05, 0.2, 0.5, 1.0]);
    let ss = fin_state_space_flutter(&model, &schedule, &velocities, labels).unwrap();
    let fit = model.rfa().report();

    println!(
        "| U/(bω_θ) | p-k plunge ω/ω_θ | p-k plunge g | p-k pitch ω/ω_θ | p-k pitch g | SS plunge ω/ω_θ | SS plunge g | SS pitch ω/ω_θ | SS pitch g |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for i in (1..velocities.len()).step_by(2) {
        let row = |a: &FlutterAnalysis, b: usize| {
            let p = &a.branches[b].points[i];
            format!(
                "{:.4} | {:+.4}",
                p.eigenvalue_imag / s.omega_theta,
                p.damping
            )
        };
        println!(
            "| {:.1} | {} | {} | {} | {} |",
            velocities[i] / scale,
            row(&pk, 0),
            row(&pk, 1),
            row(&ss, 0),
            row(&ss, 1)
        );
    }
    let (ue, we) = exact_flutter(&s);
    println!();
    println!("| method | U_F/(bω_θ) | ω_F/ω_θ | mode | divergence U_D/(bω_θ) |");
    println!("|---|---|---|---|---|");
    println!(
        "| flutter determinant, exact C(k) (k-method, g = 0) | {:.5} | {:.5} | — | — |",
        ue / scale,
        we / s.omega_theta
    );
    for (name, a) in [
        ("p-k (spline of Q(k), 26 k)", &pk),
        ("Roger RFA (4 lags) + Karpel state space", &ss),
    ] {
        let f = a.report.first_flutter().unwrap();
        let d = a.report.first_divergence().map_or_else(
            || "— (above 3.0)".to_string(),
            |d| format!("{:.5}", d.velocity / scale),
        );
        println!(
            "| {name} | {:.5} | {:.5} | {} | {d} |",
            f.velocity / scale,
            f.frequency_hz * 2.0 * std::f64::consts::PI / s.omega_theta,
            f.mode
        );
    }
    println!();
    println!(
        "Roger fit: max error {:.3e}, rms error {:.3e} (asefin-rfa report, normalized as documented there)",
        fit.max_error, fit.rms_error
    );
}
