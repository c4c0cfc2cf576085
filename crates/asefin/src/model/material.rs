//! `[material]`, `[laminae.NAME]` and `[[plies]]`: what the plate is made of. The section
//! types and their checks are asefin-modal's ([`asefin_modal::material_section`], which turns
//! them into a [`PlateLaw`]); this module gives the model's plate law with its refusals
//! located at the file's line, and tests the three forms through the model file.

use super::{ModelError, ModelFile};
use asefin_modal::PlateLaw;

impl ModelFile {
    /// Whether the plate is a laminate (`[[plies]]` given).
    pub fn is_laminate(&self) -> bool {
        !self.plies.is_empty()
    }

    /// What the plate is made of (`None`: neither `[material]` nor `[[plies]]`), checked by
    /// asefin-modal's [`asefin_modal::material_section::plate_law`]: every bad value is an
    /// error naming its key (`material.e1`, `laminae.t300.nu12`, `plies[2].angle_deg`,
    /// `plies[1].lamina`).
    ///
    /// # Errors
    /// [`ModelError::Invalid`] located at the key.
    pub fn plate_law(&self) -> Result<Option<PlateLaw>, ModelError> {
        asefin_modal::material_section::plate_law(
            self.material.as_ref(),
            &self.laminae,
            &self.plies,
        )
        .map_err(|p| self.located(p))
    }

    /// The plate thickness of a laminate (the plies' sum) \[m\], when the plate is one.
    pub fn laminate_thickness(&self) -> Option<f64> {
        self.is_laminate()
            .then(|| self.plies.iter().map(|p| p.thickness).sum())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIN: &str = "[fin]\nroot_chord = 0.2\ntip_chord = 0.1\nspan = 0.15\nle_sweep_deg = 30.0\nhinge_x = 0.08\n";
    const LAMINA: &str =
        "[laminae.t300]\ne1 = 135e9\ne2 = 10e9\ng12 = 5.2e9\nnu12 = 0.3\ndensity = 1600.0\n";

    fn plies(angles: &[f64]) -> String {
        angles
            .iter()
            .map(|a| {
                format!("[[plies]]\nlamina = \"t300\"\nthickness = 0.125e-3\nangle_deg = {a:?}\n")
            })
            .collect()
    }

    fn parse(text: &str) -> Result<ModelFile, ModelError> {
        ModelFile::from_toml_str(text, "test.toml")
    }

    fn error(text: &str) -> String {
        parse(text).unwrap_err().to_string()
    }

    const QUASI: [f64; 8] = [0.0, 45.0, -45.0, 90.0, 90.0, -45.0, 45.0, 0.0];

    /// The three forms parse into their plate laws; the laminate's thickness is the plies'.
    #[test]
    fn material_forms_give_their_plate_laws() {
        let iso = parse(&format!("{FIN}thickness = 0.006\n[material]\nyoungs_modulus = 7e10\npoisson = 0.33\ndensity = 2800.0\n[modes]\n")).unwrap();
        assert!(matches!(
            iso.plate_law().unwrap(),
            Some(PlateLaw::Isotropic(_))
        ));
        let ortho = parse(&format!("{FIN}thickness = 0.006\n[material]\ne1 = 135e9\ne2 = 10e9\ng12 = 5.2e9\nnu12 = 0.3\ndensity = 1600.0\nangle_deg = 30.0\n[modes]\n")).unwrap();
        let Some(PlateLaw::Orthotropic {
            angle_deg, lamina, ..
        }) = ortho.plate_law().unwrap()
        else {
            panic!("orthotropic expected");
        };
        assert_eq!((angle_deg, lamina.g13), (30.0, None));
        let lam = parse(&format!("{FIN}{LAMINA}{}[modes]\n", plies(&QUASI))).unwrap();
        let Some(PlateLaw::Laminate(l)) = lam.plate_law().unwrap() else {
            panic!("laminate expected");
        };
        assert_eq!(l.plies().len(), 8);
        assert!((lam.laminate_thickness().unwrap() - 1e-3).abs() < 1e-15);
        // The same thickness repeated in [fin] is accepted.
        parse(&format!(
            "{FIN}thickness = 0.001\n{LAMINA}{}[modes]\n",
            plies(&QUASI)
        ))
        .unwrap();
    }

    /// Every bad value names its key, located in the file.
    #[test]
    fn bad_laminate_values_name_their_keys() {
        let e = error(&format!(
            "{FIN}{}{}[modes]\n",
            LAMINA.replace("e1 = 135e9", "e1 = -135e9"),
            plies(&QUASI)
        ));
        assert!(
            e.contains("test.toml:8:6: laminae.t300.e1: got -1.35e11"),
            "{e}"
        );
        let text = format!("{FIN}{LAMINA}{}[modes]\n", plies(&QUASI)).replacen(
            "lamina = \"t300\"",
            "lamina = \"t3000\"",
            2,
        );
        let e = error(&text);
        assert!(e.contains("plies[0].lamina: got \"t3000\": no lamina named \"t3000\" (the [laminae] are: t300)"), "{e}");
        let e = error(&format!(
            "{FIN}{LAMINA}{}[modes]\n",
            plies(&[0.0, 45.0, 90.0]).replace(
                "thickness = 0.125e-3\nangle_deg = 90.0",
                "thickness = 0.0\nangle_deg = 90.0"
            )
        ));
        assert!(e.contains("plies[2].thickness: got 0"), "{e}");
        let e = error(&format!("{FIN}{LAMINA}{}[modes]\n", plies(&[45.0, -45.0])));
        assert!(
            e.contains("plies: got [2 plies]: plies[0] and plies[1] are not mirror images"),
            "{e}"
        );
        assert!(e.contains("symmetric layup"), "{e}");
        let e = error(&format!(
            "{FIN}thickness = 0.002\n{LAMINA}{}[modes]\n",
            plies(&QUASI)
        ));
        assert!(
            e.contains("fin.thickness: got 0.002: a laminate's thickness is the sum"),
            "{e}"
        );
        let e = error(&format!(
            "{FIN}thickness_per_element = [0.001]\n{LAMINA}{}[modes]\n",
            plies(&QUASI)
        ));
        assert!(e.contains("fin.thickness_per_element"), "{e}");
        let e = error(&format!(
            "{FIN}{LAMINA}{}[material]\nyoungs_modulus = 7e10\npoisson = 0.3\ndensity = 2800.0\n[modes]\n",
            plies(&QUASI)
        ));
        assert!(e.contains("material") && e.contains("not both"), "{e}");
        let e = error(&format!("{FIN}thickness = 0.001\n{LAMINA}[modes]\n"));
        assert!(e.contains("laminae.t300") && e.contains("[[plies]]"), "{e}");
        let e = error(&format!(
            "{FIN}{LAMINA}{}[modes]\n",
            plies(&QUASI).replacen("angle_deg", "angle", 1)
        ));
        assert!(e.contains("angle"), "{e}");
    }

    /// The orthotropic [material] refuses mixed forms and missing keys, naming them.
    #[test]
    fn bad_orthotropic_material_names_the_key() {
        let base = format!(
            "{FIN}thickness = 0.006\n[material]\ne1 = 135e9\ne2 = 10e9\ng12 = 5.2e9\nnu12 = 0.3\ndensity = 1600.0\n"
        );
        let e = error(&format!("{base}youngs_modulus = 7e10\n[modes]\n"));
        assert!(e.contains("material.e1") && e.contains("one form"), "{e}");
        let e = error(&format!("{}[modes]\n", base.replace("nu12 = 0.3\n", "")));
        assert!(e.contains("material.nu12: missing"), "{e}");
        let e = error(&format!(
            "{}[modes]\n",
            base.replace("nu12 = 0.3", "nu12 = 4.0")
        ));
        assert!(e.contains("material.nu12: got 4"), "{e}");
        let e = error(&format!("{base}g23 = -1.0\n[modes]\n"));
        assert!(e.contains("material.g23: got -1"), "{e}");
        let e = error(&format!(
            "{FIN}thickness = 0.006\n[material]\ndensity = 1600.0\n[modes]\n"
        ));
        assert!(e.contains("material.youngs_modulus: missing"), "{e}");
    }

    /// Studies can set an absent orthotropic key and a lamina's modulus; the one-ply laminate
    /// and the orthotropic [material] of the same thickness give the same modes.
    #[test]
    fn studies_edit_material_keys_and_the_forms_agree() {
        let ortho = parse(&format!("{FIN}thickness = 0.001\n[material]\ne1 = 135e9\ne2 = 10e9\ng12 = 5.2e9\nnu12 = 0.3\ndensity = 1600.0\n[modes]\ncount = 3\n")).unwrap();
        let turned = ortho.with_value("material.angle_deg", 30.0).unwrap();
        assert_eq!(turned.material.unwrap().angle_deg, Some(30.0));
        let e = ortho
            .with_value("material.youngs_modulus", 7e10)
            .unwrap_err()
            .to_string();
        assert!(e.contains("one form"), "{e}");
        let one_ply = format!(
            "{FIN}{LAMINA}[[plies]]\nlamina = \"t300\"\nthickness = 0.001\nangle_deg = 30.0\n[modes]\ncount = 3\n"
        );
        let lam = parse(&one_ply).unwrap();
        let stiffer = lam.with_value("laminae.t300.e1", 150e9).unwrap();
        assert_eq!(stiffer.laminae["t300"].e1, 150e9);
        let modes = |m: ModelFile| {
            let (w2, _) = crate::Pipeline::new(m)
                .structure()
                .unwrap()
                .elastic_modes(3)
                .unwrap();
            w2
        };
        let (a, b) = (modes(turned), modes(lam));
        for (x, y) in a.iter().zip(&b) {
            assert!((x / y - 1.0).abs() < 1e-9, "{a:?} {b:?}");
        }
    }

    /// A laminate builds its structure through the pipeline; the quasi-isotropic [0/±45/90]s
    /// plate weighs ρ h A.
    #[test]
    fn laminate_builds_the_structure() {
        let model = parse(&format!("{FIN}{LAMINA}{}[modes]\n", plies(&QUASI))).unwrap();
        let fin = crate::Pipeline::new(model).structure().unwrap();
        let area = 0.5 * (0.2 + 0.1) * 0.15;
        assert!(
            (fin.total_mass() - 1600.0 * 1e-3 * area).abs() < 1e-12,
            "{}",
            fin.total_mass()
        );
    }
}
