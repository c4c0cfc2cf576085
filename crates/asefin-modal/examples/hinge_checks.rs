//! Prints the measured hinge-mode checks quoted in docs/validation.md (asefin-modal section):
//! M_cc vs the analytic inertia, √(K_θ/J) vs the first elastic frequency, and the
//! orthogonality residuals of the reference-like fin.
//!
//! Run: `cargo run -p asefin-modal --example hinge_checks`

#[path = "../tests/it/common/mod.rs"]
mod common;

use asefin_modal::{FinStructure, Material, MeshSpec, Planform, RootAttachment, Shaft, Thickness};
use common::{
    GL5, REFERENCE_HINGE_X, REFERENCE_THICKNESS, aluminium, reference_fin_on_shaft,
    reference_planform, reference_shaft,
};

/// ∫∫ (x − x_h)² dA over the trapezoid \[m⁴\]: 5-point Gauss–Legendre in y of the analytic
/// chordwise integral (exact: degree 3 in y).
fn second_moment(p: &Planform, x_h: f64) -> f64 {
    GL5.iter()
        .map(|&(s, w)| {
            let y = 0.5 * p.span * (s + 1.0);
            let x0 = y * p.le_sweep.tan();
            let x1 = x0 + p.chord(y);
            0.5 * p.span * w * ((x1 - x_h).powi(3) - (x0 - x_h).powi(3)) / 3.0
        })
        .sum()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let p = reference_planform();
    let al = aluminium();
    let (t, x_h) = (REFERENCE_THICKNESS, REFERENCE_HINGE_X);
    let j_s = reference_shaft(2000.0, 5000.0).inertia;
    let fin = reference_fin_on_shaft(MeshSpec::default(), 2000.0, 5000.0);
    let model = fin.modal_model(5, 0.02)?;
    let j_plate =
        al.density * t * second_moment(&p, x_h) + al.density * t.powi(3) / 12.0 * p.area();
    let j = j_plate + j_s;
    println!(
        "M_cc = {:.10e}, analytic = {:.10e}, rel. diff = {:.2e}",
        model.m_cc(),
        j,
        model.m_cc() / j - 1.0
    );
    let (mut e_m, mut e_k) = (0.0_f64, 0.0_f64);
    let (m_ss, k_ss) = (model.m_ss(), model.k_ss());
    let w2: Vec<f64> = model
        .elastic_frequencies_hz()
        .iter()
        .map(|f| (2.0 * std::f64::consts::PI * f).powi(2))
        .collect();
    for i in 0..5 {
        for k in 0..5 {
            let id = if i == k { 1.0 } else { 0.0 };
            e_m = e_m.max((m_ss[(i, k)] - id).abs());
            e_k = e_k.max((k_ss[(i, k)] - id * w2[i]).abs() / (w2[i] * w2[k]).sqrt());
        }
    }
    println!("max |φsᵀMφs − I| = {e_m:.2e}, max |φsᵀKφs − diag ω²|/(ω_i ω_j) = {e_k:.2e}");

    let stiff = Material {
        youngs_modulus: al.youngs_modulus * 1e4,
        ..al
    };
    for k_theta in [10.0, 50.0, 200.0] {
        let soft = Shaft {
            torsional_stiffness: k_theta,
            bending_stiffness: None,
            translational_stiffness: None,
            inertia: 2e-5,
            attachment: RootAttachment::WholeRootChord,
        };
        let fin = FinStructure::new(
            p,
            stiff,
            Thickness::Uniform(t),
            MeshSpec::default(),
            Some(soft),
            &[],
            x_h,
        )?;
        let f1 = fin.modal_model(1, 0.0)?.elastic_frequencies_hz()[0];
        let f = (k_theta / (j_plate + 2e-5 / 3.0)).sqrt() / (2.0 * std::f64::consts::PI);
        println!(
            "K_θ = {k_theta}: f1 = {f1:.6} Hz, √(K/J)/2π = {f:.6} Hz, rel. diff = {:.2e}",
            f1 / f - 1.0
        );
    }
    Ok(())
}
