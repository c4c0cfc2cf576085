//! Measures the numbers of `docs/validation.md (asefin-actuator section)`:
//! `cargo run -p asefin-actuator --example actuator_validation`.
//!
//! Eq (24) coefficient errors of the rigid topology and of AEM1 on the assembled aeroelastic
//! model with n_s = 0 in vacuo; the catalogue actuator's PD design (gains, poles, step
//! metrics); the Table 1 checks; a failing slow motor; FWTF1 crossover.

#[path = "../tests/it/support.rs"]
#[allow(dead_code)]
mod support;

use asefin_actuator::ActuatorParameters;
use asefin_actuator::bode::{forward_path_bode, log_frequency_grid};
use asefin_actuator::design::{PdDesign, PdDesignSpec, design_pd};
use asefin_actuator::requirements::{
    RequirementCheck, Requirements, check_requirements, torque_speed_checks,
};
use asefin_actuator::topology::{self, RigidFin};
use asefin_core::Mat;
use asefin_rfa::RfaModel;
use asefin_statespace::{FlightCondition, StructuralPartition, aeroelastic_state_space};
use support::{J_FIN, eq24, sprung_fin};

/// Eq (24) of the test fin, highest power first: the monic denominator and the numerator
/// without its leading zeros (as the closed-loop transfer functions hold them).
fn eq24_monic(p: &ActuatorParameters) -> (Vec<f64>, Vec<f64>) {
    let (mut num, mut den) = eq24(p, p.total_inertia_at_motor(J_FIN));
    num.reverse();
    den.reverse();
    (num.into_iter().skip_while(|&a| a == 0.0).collect(), den)
}

fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}

/// The gains and natural frequency of a PD design.
fn gains(d: &PdDesign) -> String {
    format!(
        "K_P = {:.4} V/rad, K_D = {:.5} V·s/rad, ω_n = {:.3} rad/s",
        d.controller.kp(),
        d.controller.kd(),
        d.natural_frequency
    )
}

/// The table of requirement checks.
fn print_checks(checks: &[RequirementCheck]) {
    println!("| check | measured | requirement | unit | pass |\n|---|---|---|---|---|");
    for c in checks {
        println!(
            "| {} | {:.6} | {:?} {:.6} | {} | {} |",
            c.name, c.measured, c.comparison, c.requirement, c.unit, c.passed
        );
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let p = ActuatorParameters::catalogue_example();
    let fin = RigidFin::in_vacuum(J_FIN);
    let (num, den) = eq24_monic(&p);

    println!("## Eq (24)\n");
    println!("| model | max rel. error denominator | max rel. error numerator |\n|---|---|---|");
    let rigid = topology::rigid(&p, &fin)?;
    let structure = StructuralPartition::rigid(J_FIN);
    let rfa = RfaModel::roger(vec![], vec![Mat::zeros(1, 1); 3])?;
    let aero = aeroelastic_state_space(&structure, &rfa, 0.075, &FlightCondition::vacuum())?;
    let aem1 = topology::aem1(&p, &aero)?;
    for (model, lp) in [
        ("rigid, q = 0, ideal PD", &rigid),
        ("AEM1, n_s = 0, vacuum (asefin-statespace assembly)", &aem1),
    ] {
        let tf = lp.closed_loop_transfer_function("transmission_output")?;
        println!(
            "| {model} | {:.2e} | {:.2e} |",
            max_rel(&tf.den, &den),
            max_rel(&tf.num, &num)
        );
    }

    println!("\n## PD design (rigid fin, J_fin = {J_FIN} kg·m², q = 0)\n");
    let spec = PdDesignSpec::default();
    let d = design_pd(&p, &fin, &spec)?;
    println!("{}, ζ = {}", gains(&d), d.damping_ratio);
    println!(
        "\npoles [1/s]: {}",
        d.closed_loop_poles
            .iter()
            .map(|(r, i)| format!("{r:.3}{i:+.3}i"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!(
        "\n| step | settling 2 % [ms] | overshoot [%] | rise 10–90 % [ms] | steady-state error |\n|---|---|---|---|---|"
    );
    for m in &d.step_metrics {
        println!(
            "| {:.0}° | {:.3} | {:.3} | {:.3} | {:.1e} |",
            m.amplitude.to_degrees(),
            m.settling_time.unwrap_or(f64::INFINITY) * 1e3,
            m.overshoot_percent(),
            m.rise_time.unwrap_or(f64::INFINITY) * 1e3,
            m.steady_state_error
        );
    }
    let ds = design_pd(&p, &sprung_fin(-30.0), &spec)?;
    println!(
        "\nwith a restoring steady hinge stiffness k_a = −30 N·m/rad: {}, settling {:.3} ms, steady-state error {:.3} %",
        gains(&ds),
        ds.step_metrics[1].settling_time.unwrap_or(f64::INFINITY) * 1e3,
        ds.step_metrics[1].steady_state_error * 100.0
    );

    println!(
        "\n## Table 1 checks, catalogue actuator (K_P = {}, K_D = {})\n",
        p.controller.kp(),
        p.controller.kd()
    );
    let report = check_requirements(&p, &fin, &Requirements::table_1())?;
    print_checks(&report.checks);

    println!("\n## Slow motor (K_t = K_b = 0.1, c = 0)\n");
    let mut slow = p;
    slow.motor.torque_constant = 0.1;
    slow.motor.back_emf_constant = 0.1;
    slow.motor.viscous_damping = 0.0;
    print_checks(&torque_speed_checks(&slow, &Requirements::table_1())?);

    println!("\n## FWTF1 (rigid, q = 0)\n");
    let grid = log_frequency_grid(1.0, 1e5, 20001)?;
    let bode = forward_path_bode(&rigid, &grid)?;
    if let Some(k) = bode
        .magnitude_db
        .windows(2)
        .position(|w| w[0] >= 0.0 && w[1] < 0.0)
    {
        println!(
            "gain crossover ≈ {:.2} rad/s ({:.2} Hz), phase there {:.2}° (phase margin ≈ {:.2}°)",
            grid[k],
            bode.frequency_hz[k],
            bode.phase_deg[k],
            180.0 + bode.phase_deg[k]
        );
    }
    Ok(())
}
