//! How the reference-like fin's elastic frequencies move with the shaft torsional and bending
//! stiffness (the tuning knobs for the flutter target of later stages).
//!
//! Run: `cargo run -p asefin-modal --example shaft_tuning`

#[path = "../tests/it/common/mod.rs"]
mod common;

use asefin_modal::MeshSpec;
use common::reference_fin_on_shaft;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("| K_θ [N·m/rad] | K_φ [N·m/rad] | f1 | f2 | f3 | f4 | f5 [Hz] |");
    println!("|---|---|---|---|---|---|---|");
    for (k_theta, k_phi) in [
        (500.0, 5000.0),
        (2000.0, 5000.0),
        (8000.0, 5000.0),
        (2000.0, 1000.0),
        (2000.0, 20000.0),
    ] {
        let fin = reference_fin_on_shaft(MeshSpec::default(), k_theta, k_phi);
        let f = fin.modal_model(5, 0.02)?.elastic_frequencies_hz().to_vec();
        println!(
            "| {k_theta} | {k_phi} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |",
            f[0], f[1], f[2], f[3], f[4]
        );
    }
    Ok(())
}
