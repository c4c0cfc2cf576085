//! `[limits]`: the largest run a model may start, and the estimate that enforces it.
//!
//! Before any computation, the model's estimated peak memory and work (the finite-element
//! eigenproblem of asefin-modal, the aerodynamic influence matrices of asefin-aero, each
//! stating its own [`Cost`]) are compared with these limits; a model above them is refused
//! with the estimate and the key that drives it, so a typo such as `chordwise = 1000` ends in
//! a one-line error instead of an allocation of tens of gigabytes. Users with larger machines
//! raise the limits in the model file:
//!
//! ```toml
//! [limits]
//! memory_gb = 16.0      # estimated peak memory allowed [GB] (default 4)
//! work_gflop = 20000.0  # estimated work allowed [Gflop] (default 3000, ≈ 10 min on 2 cores)
//! ```

use super::{ModelError, ModelFile, Source};
use asefin_core::cost::{Cost, format_bytes};
use serde::{Deserialize, Serialize};

/// `[limits]`: refusal thresholds of the resource estimate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LimitsSection {
    /// Largest estimated peak memory of a run \[GB\] (10⁹ bytes).
    pub memory_gb: f64,
    /// Largest estimated work of a run \[Gflop\] (10⁹ floating-point operations; the
    /// reference fin's whole chain is about 1 Gflop, and a 2-core machine does about 5 Gflop
    /// per second on the doublet-lattice kernel).
    pub work_gflop: f64,
}

impl Default for LimitsSection {
    fn default() -> Self {
        Self {
            memory_gb: 4.0,
            work_gflop: 3000.0,
        }
    }
}

/// Measured throughput used to turn an estimated work into a time in messages [flop/s]
/// (the doublet-lattice kernel of the reference fin on a 2-core machine).
const MEASURED_FLOP_RATE: f64 = 5.0e9;

/// Which stage an estimate belongs to, and the key that sizes it.
struct StageCost {
    cost: Cost,
    section: &'static str,
    key: &'static str,
    value: String,
    detail: String,
}

impl ModelFile {
    /// Estimated peak memory and work of computing this model's modes and GAF table (the
    /// stages whose size the model file sets; a stage read from a file costs nothing here).
    pub fn cost(&self) -> Cost {
        self.stage_costs()
            .iter()
            .fold(Cost::default(), |total, s| total.then(s.cost))
    }

    fn stage_costs(&self) -> Vec<StageCost> {
        let mut stages = Vec::new();
        if self.modes.source == Source::Compute {
            let mesh = self.mesh;
            let (key, value) = if mesh.chordwise >= mesh.spanwise {
                ("chordwise", mesh.chordwise)
            } else {
                ("spanwise", mesh.spanwise)
            };
            stages.push(StageCost {
                cost: mesh.solution_cost(self.modes.computed_count()),
                section: "mesh",
                key,
                value: value.to_string(),
                detail: format!(
                    "{} × {} plate elements, {:.0} degrees of freedom, dense stiffness and mass",
                    mesh.chordwise,
                    mesh.spanwise,
                    mesh.plate_dof_count()
                ),
            });
        }
        if let Some(a) = self.aero.as_ref().filter(|a| a.source == Source::Compute) {
            let boxes = a.chordwise_panels.saturating_mul(a.spanwise_panels);
            let k = a.reduced_frequencies.len();
            let modes = self.modes.computed_count() + 1;
            let cost = if a.method() == asefin_aero::AeroMethod::SupersonicLiftingSurface {
                // Its cost follows its own grid, not the boxes.
                a.supersonic_lifting_surface().gaf_cost(modes, k)
            } else {
                a.method().gaf_cost(boxes, modes, k, threads())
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

    /// Refuses a model whose estimated memory or work exceeds `[limits]`, naming the key of
    /// the stage that dominates, the estimate and the limit.
    pub(super) fn check_limits(&self) -> Result<(), ModelError> {
        let limits = self.limits;
        if !(limits.memory_gb.is_finite() && limits.memory_gb > 0.0) {
            return Err(self.invalid(
                "limits",
                "memory_gb",
                limits.memory_gb,
                "expected a positive number of GB",
            ));
        }
        if !(limits.work_gflop.is_finite() && limits.work_gflop > 0.0) {
            return Err(self.invalid(
                "limits",
                "work_gflop",
                limits.work_gflop,
                "expected a positive number of Gflop",
            ));
        }
        let stages = self.stage_costs();
        let total = stages
            .iter()
            .fold(Cost::default(), |total, s| total.then(s.cost));
        // The stage that dominates a measure of the estimate is the one whose key is named.
        let dominant = |measure: fn(&Cost) -> f64| {
            stages
                .iter()
                .max_by(|a, b| measure(&a.cost).total_cmp(&measure(&b.cost)))
        };
        if total.bytes > limits.memory_gb * 1e9
            && let Some(s) = dominant(|c| c.bytes)
        {
            return Err(self.invalid(
                s.section,
                s.key,
                &s.value,
                &format!(
                    "expected a model within [limits] memory_gb = {}: {} need about {} (raise [limits] memory_gb to run it on a larger machine)",
                    limits.memory_gb,
                    s.detail,
                    format_bytes(s.cost.bytes)
                ),
            ));
        }
        if total.flops > limits.work_gflop * 1e9
            && let Some(s) = dominant(|c| c.flops)
        {
            return Err(self.invalid(
                s.section,
                s.key,
                &s.value,
                &format!(
                    "expected a model within [limits] work_gflop = {}: {} need about {:.0} Gflop, {} on 2 cores (raise [limits] work_gflop to run it)",
                    limits.work_gflop,
                    s.detail,
                    s.cost.flops / 1e9,
                    format_duration(s.cost.flops / MEASURED_FLOP_RATE)
                ),
            ));
        }
        Ok(())
    }
}

/// `45 min`, `3.2 h`, `12 s`.
fn format_duration(seconds: f64) -> String {
    if seconds >= 7200.0 {
        format!("about {:.1} h", seconds / 3600.0)
    } else if seconds >= 120.0 {
        format!("about {:.0} min", seconds / 60.0)
    } else {
        format!("about {seconds:.0} s")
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
