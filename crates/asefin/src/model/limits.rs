//! `[limits]` (asefin-core's [`LimitsSection`]) against this model's stages: the estimated
//! peak memory and work of the finite-element eigenproblem (asefin-modal) and the aerodynamic
//! influence matrices (asefin-aero), each stating its own [`Cost`], with the model-file key
//! that sizes it; a model above the limits is refused with the estimate and that key, so a typo
//! such as `chordwise = 1000` ends in a one-line error instead of an allocation of tens of
//! gigabytes.

use super::{ModelError, ModelFile, Source};
pub use asefin_core::cost::LimitsSection;
use asefin_core::cost::{Cost, StageCost};

impl ModelFile {
    /// Estimated peak memory and work of computing this model's modes and GAF table (the
    /// stages whose size the model file sets; a stage read from a file costs nothing here).
    pub fn cost(&self) -> Cost {
        self.stage_costs()
            .iter()
            .fold(Cost::default(), |total, s| total.then(s.cost))
    }

    /// Estimated peak memory and work of computing this model's modes alone (nothing when they
    /// are read from a file).
    pub fn modes_cost(&self) -> Cost {
        self.modes_stage().map_or(Cost::default(), |s| s.cost)
    }

    /// The finite-element eigenproblem's stage: on the structured `[mesh]`, or on the
    /// `[structure]` deck's own mesh (sized by its `bdf`).
    fn modes_stage(&self) -> Option<StageCost> {
        if self.modes.source != Source::Compute {
            return None;
        }
        let modes = self.modes.computed_count();
        if let Some(deck) = self.structure_model.plate_deck() {
            let mesh = &deck.mesh;
            return Some(StageCost {
                cost: mesh.solution_cost(modes),
                section: "structure",
                key: "bdf",
                value: self.structure.as_ref().map_or_else(
                    || deck.file.display().to_string(),
                    |s| s.bdf.display().to_string(),
                ),
                detail: format!(
                    "the deck's {} plate elements on {} grids, {:.0} degrees of freedom, dense stiffness and mass",
                    mesh.element_count(),
                    mesh.grid_count(),
                    mesh.plate_dof_count()
                ),
            });
        }
        let mesh = self.mesh;
        let (key, value) = if mesh.chordwise >= mesh.spanwise {
            ("chordwise", mesh.chordwise)
        } else {
            ("spanwise", mesh.spanwise)
        };
        Some(StageCost {
            cost: mesh.solution_cost(modes),
            section: "mesh",
            key,
            value: value.to_string(),
            detail: format!(
                "{} × {} plate elements, {:.0} degrees of freedom, dense stiffness and mass",
                mesh.chordwise,
                mesh.spanwise,
                mesh.plate_dof_count()
            ),
        })
    }

    fn stage_costs(&self) -> Vec<StageCost> {
        let mut stages: Vec<StageCost> = self.modes_stage().into_iter().collect();
        let computed = self
            .aero
            .as_ref()
            .and_then(|a| Some((a, a.aerodynamics().computed()?)));
        if let Some((a, method)) = computed {
            let boxes = a.chordwise_panels.saturating_mul(a.spanwise_panels);
            let k = a.reduced_frequencies.len();
            let modes = self.modes.computed_count() + 1;
            let cost = if method == asefin_aero::AeroMethod::SupersonicLiftingSurface {
                // Its cost follows its own grid, not the boxes.
                a.supersonic_lifting_surface().gaf_cost(modes, k)
            } else {
                method.gaf_cost(boxes, modes, k, threads())
            };
            let by_frequencies = k > 200;
            let (key, value) = if by_frequencies {
                ("reduced_frequencies", format!("[{k} values]"))
            } else if a.chordwise_panels >= a.spanwise_panels {
                ("chordwise_panels", a.chordwise_panels.to_string())
            } else {
                ("spanwise_panels", a.spanwise_panels.to_string())
            };
            stages.push(StageCost {
                cost,
                section: "aero",
                key,
                value,
                detail: format!(
                    "{} × {} = {boxes} boxes, {k} reduced frequencies",
                    a.chordwise_panels, a.spanwise_panels
                ),
            });
        }
        stages
    }

    /// Refuses a model whose estimated memory or work exceeds `[limits]`
    /// ([`LimitsSection::check`]), located at the key of the stage that dominates.
    pub(super) fn check_limits(&self) -> Result<(), ModelError> {
        self.limits
            .check(&self.stage_costs())
            .map_err(|p| self.located(p))
    }
}

/// Threads the parallel stages will use: `RAYON_NUM_THREADS` or the machine's parallelism
/// (read without starting the thread pool, so a refused run stays small).
fn threads() -> usize {
    std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|n: &usize| *n > 0)
        .unwrap_or_else(|| {
            // The machine's parallelism is read from the cgroup files: once per process, not
            // once per Monte Carlo sample.
            static AVAILABLE: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
            *AVAILABLE.get_or_init(|| std::thread::available_parallelism().map_or(1, usize::from))
        })
}
