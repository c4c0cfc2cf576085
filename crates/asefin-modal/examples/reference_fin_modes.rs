//! Modes of a reference-like fin (0.20/0.10 m trapezoid, 6 mm aluminium, on a shaft):
//! prints frequencies, M_cc, M_cs, root rotations and writes the modal JSON
//! (`asefin modes MODEL --out DIR` draws the mode shapes).
//!
//! Run: `cargo run -p asefin-modal --example reference_fin_modes -- [OUT_DIR]`

#[path = "../tests/it/common/mod.rs"]
mod common;

use asefin_modal::MeshSpec;
use common::reference_fin_on_shaft;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target/reference-fin-modes".into()),
    );
    std::fs::create_dir_all(&out)?;
    let fin = reference_fin_on_shaft(MeshSpec::default(), 2000.0, 5000.0);
    let model = fin.modal_model(5, 0.02)?;
    println!(
        "total mass {:.4} kg, hinge inertia M_cc {:.4e} kg.m2",
        model.total_mass(),
        model.m_cc()
    );
    println!("| mode | f [Hz] | M_cs | root rotation |");
    println!("|---|---|---|---|");
    for i in 0..model.elastic_count() {
        println!(
            "| {} | {:.2} | {:.4e} | {:.4e} |",
            i + 1,
            model.elastic_frequencies_hz()[i],
            model.m_cs()[(0, i)],
            model.root_rotation()[i]
        );
    }
    std::fs::write(out.join("modes.json"), model.to_json_string()?)?;
    println!("wrote {}", out.display());
    Ok(())
}
