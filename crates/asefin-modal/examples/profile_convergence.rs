//! Mesh convergence of a double-wedge fin (the reference planform, aluminium, t/c 0.04 at
//! the root to 0.03 at the tip, root clamped): the first four frequencies with
//! element-integrated sections (the profile path) and with the centroid thickness of each
//! element (`Thickness::PerElement`, the same shape), and for scale a flat 6 mm plate, on
//! 6 × 7 … 24 × 28 meshes: the table of docs/validation.md.
//!
//! Run: `cargo run -p asefin-modal --example profile_convergence`

#![allow(clippy::unwrap_used)]

#[path = "../tests/it/common/mod.rs"]
mod common;

use asefin_modal::{Mesh, MeshSpec, Thickness};
use common::{centroid_thickness, double_wedge_profile, reference_like_fin, reference_planform};

fn frequencies(thickness: Thickness, mesh: MeshSpec) -> Vec<f64> {
    reference_like_fin(thickness, mesh, None, &[])
        .modal_model(4, 0.0)
        .unwrap()
        .elastic_frequencies_hz()
        .to_vec()
}

fn main() {
    let planform = reference_planform();
    let profile = double_wedge_profile();
    println!("| mesh | sections | f1 [Hz] | f2 [Hz] | f3 [Hz] | f4 [Hz] |");
    println!("|---|---|---|---|---|---|");
    for (nc, ns) in [(6, 7), (12, 14), (24, 28)] {
        let spec = MeshSpec {
            chordwise: nc,
            spanwise: ns,
        };
        let mesh = Mesh::trapezoid(&planform, spec).unwrap();
        let centroid = centroid_thickness(&mesh, |x, y| profile.thickness(x, y));
        for (name, thickness) in [
            ("integrated", Thickness::Profile(profile)),
            ("centroid", Thickness::PerElement(centroid)),
            ("flat 6 mm", Thickness::Uniform(0.006)),
        ] {
            let f = frequencies(thickness, spec);
            println!(
                "| {nc} × {ns} | {name} | {:.2} | {:.2} | {:.2} | {:.2} |",
                f[0], f[1], f[2], f[3]
            );
        }
    }
}
