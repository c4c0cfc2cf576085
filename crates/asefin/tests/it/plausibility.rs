//! The model file's plausibility warnings: legal values that are probably not what was meant,
//! each named by the key the user wrote.
#![allow(clippy::unwrap_used)]

use asefin::model::ModelFile;

/// The thin-plate warning compares a thickness with the chord where it sits: a user's
/// double-wedge fin (root chord 0.3 m, tip 0.1 m, t/c 4 % root to 3 % tip: 12 mm at the
/// root) is thin everywhere and gets no warning (it was warned of "0.012 m, more than a
/// tenth of the fin's smallest dimension (0.1 m)" under `fin.thickness`, a key it never
/// wrote); a 15 % tip is warned of under `fin.profile`, and a uniform plate of 12 mm on the
/// same planform under `fin.thickness`, against its tip chord.
#[test]
fn thin_plate_warning_is_local_and_names_the_key_written() {
    let fin = |section: &str| {
        format!(
            "[fin]\nroot_chord = 0.3\ntip_chord = 0.1\nspan = 0.25\nle_sweep_deg = 40.0\nhinge_x = 0.12\n{section}\n[material]\nyoungs_modulus = 1.1e11\npoisson = 0.31\ndensity = 4430.0\n[modes]\ncount = 4\n"
        )
    };
    let wedge = |tip: f64| {
        format!(
            "profile = {{ kind = \"double-wedge\", thickness_ratio_root = 0.04, thickness_ratio_tip = {tip} }}"
        )
    };
    let thin = ModelFile::from_toml_str(&fin(&wedge(0.03)), "fin.toml").unwrap();
    assert!(
        thin.warnings().iter().all(|w| !w.contains("thin fin")),
        "{:?}",
        thin.warnings()
    );
    let thick_tip = ModelFile::from_toml_str(&fin(&wedge(0.15)), "fin.toml").unwrap();
    let w = thick_tip.warnings().join("\n");
    assert!(w.contains("fin.profile") && w.contains("at the tip"), "{w}");
    let plate = ModelFile::from_toml_str(&fin("thickness = 0.012"), "fin.toml").unwrap();
    let w = plate.warnings().join("\n");
    assert!(w.contains("fin.thickness") && w.contains("(0.1 m)"), "{w}");
}
