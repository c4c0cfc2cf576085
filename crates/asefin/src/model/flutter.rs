//! The `[flutter]` section: a flutter schedule as MSC Nastran's FLUTTER card and its FLFACT
//! lists give it (density ratios, Mach numbers, velocities, and the method that combines them,
//! asefin-analysis's [`asefin_analysis::FlutterSchedule`]). `asefin flutter` runs p-k over it
//! instead of the `--v-min`/`--v-max` grid, and `asefin export nastran` writes it as the
//! deck's FLUTTER/FLFACT cards.
//!
//! ```toml
//! [flutter]
//! method = "pk"                 # "pk": every combination; "pknl": matched triples
//! reference_density = 1.225     # kg/m3, Nastran's AERO RHOREF (default: ISA sea level)
//! density_ratios = [1.0, 0.5]   # rho / reference_density
//! machs = [0.75]                # default: [aero] mach
//! velocities = [100.0, 150.0, 200.0, 250.0, 300.0]   # m/s
//! ```

use super::{ModelError, ModelFile};
use asefin_analysis::FlutterSchedule;
pub use asefin_analysis::schedule::FlutterSection;

impl ModelFile {
    /// The `[flutter]` schedule, `None` without the section (Mach numbers defaulting to
    /// `[aero] mach`, the reference density to 1.225 kg/m³).
    pub fn flutter_schedule(&self) -> Option<FlutterSchedule> {
        let aero_mach = self.aero.as_ref().map_or(0.0, |a| a.mach);
        Some(self.flutter.as_ref()?.schedule(aero_mach))
    }

    /// Checks `[flutter]` ([`FlutterSection::check`]), located at the key.
    pub(super) fn check_flutter_schedule(&self) -> Result<(), ModelError> {
        let Some(f) = &self.flutter else {
            return Ok(());
        };
        f.check(self.aero.as_ref().map(|a| a.mach))
            .map_err(|p| self.located(p))
    }
}

#[cfg(test)]
mod tests {
    use crate::model::ModelFile;

    const BASE: &str = "[fin]\nroot_chord = 0.2\ntip_chord = 0.1\nspan = 0.15\nle_sweep_deg = 30.0\nthickness = 0.006\nhinge_x = 0.08\n[material]\nyoungs_modulus = 7.0e10\npoisson = 0.33\ndensity = 2800.0\n[modes]\ncount = 5\n[aero]\nmach = 0.5\nreduced_frequencies = [0.0, 0.5]\n";

    #[test]
    fn schedule_defaults_and_errors() {
        let m = ModelFile::from_toml_str(
            &format!("{BASE}[flutter]\ndensity_ratios = [1.0]\nvelocities = [50.0, 100.0]\n"),
            "f.toml",
        )
        .unwrap();
        let s = m.flutter_schedule().unwrap();
        assert_eq!(
            (s.machs.clone(), s.reference_density),
            (vec![0.5], asefin_analysis::SEA_LEVEL_DENSITY)
        );
        let e = ModelFile::from_toml_str(
            &format!("{BASE}[flutter]\nmethod = \"pknl\"\ndensity_ratios = [1.0]\nvelocities = [50.0, 100.0]\n"),
            "f.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("f.toml:") && e.contains("flutter.density_ratios"),
            "{e}"
        );
        let e = ModelFile::from_toml_str(
            &format!("{BASE}[flutter]\ndensity_ratios = [1.0, -2.0]\nvelocities = [50.0]\n"),
            "f.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("flutter.density_ratios") && e.contains("-2"),
            "{e}"
        );
    }
}
