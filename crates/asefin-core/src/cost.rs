//! Estimated memory and work of a computation, checked before it starts.
//!
//! Each crate states the cost of its own algorithms (asefin-modal for the finite-element
//! eigenproblem, asefin-aero for the aerodynamic influence matrices); the model file compares
//! their combination with its `[limits]`, so a run that would exhaust the machine is refused
//! with the estimate and the key that drives it before anything large is allocated
//! ([`LimitsSection::check`], over each stage's [`StageCost`]).
//!
//! ```
//! use asefin_core::cost::Cost;
//! let modes = Cost { bytes: 2.0e8, flops: 1.0e10 };
//! let aero = Cost { bytes: 5.0e8, flops: 4.0e11 };
//! // Stages run one after the other: the peak memory is the larger, the work adds up.
//! let total = modes.then(aero);
//! assert_eq!(total.bytes, 5.0e8);
//! assert_eq!(total.flops, 4.1e11);
//! ```

use crate::KeyProblem;
use serde::{Deserialize, Serialize};

/// Peak memory \[bytes\] and work \[floating-point operations, or flop-equivalents for
/// kernels calibrated against them\] of a computation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Cost {
    /// Peak memory \[bytes\].
    pub bytes: f64,
    /// Work \[flop\].
    pub flops: f64,
}

impl Cost {
    /// This stage followed by `next`: peak memory the larger of the two, work the sum.
    pub fn then(self, next: Cost) -> Cost {
        Cost {
            bytes: self.bytes.max(next.bytes),
            flops: self.flops + next.flops,
        }
    }

    /// `count` independent repetitions of this computation of which `concurrent` run at once
    /// (memory of `concurrent` copies, work of `count`).
    pub fn repeated(self, count: f64, concurrent: f64) -> Cost {
        Cost {
            bytes: self.bytes * concurrent.min(count).max(1.0),
            flops: self.flops * count,
        }
    }
}

/// Formats a byte count for messages: `13.9 GB`, `250 MB`, `12 kB` (decimal units).
pub fn format_bytes(bytes: f64) -> String {
    if bytes >= 1e9 {
        format!("{:.1} GB", bytes / 1e9)
    } else if bytes >= 1e6 {
        format!("{:.0} MB", bytes / 1e6)
    } else {
        format!("{:.0} kB", (bytes / 1e3).max(1.0))
    }
}

/// The model file's `[limits]`: refusal thresholds of the resource estimate. Users with larger
/// machines raise them:
///
/// ```toml
/// [limits]
/// memory_gb = 16.0      # estimated peak memory allowed [GB] (default 4)
/// work_gflop = 20000.0  # estimated work allowed [Gflop] (default 3000, ≈ 10 min on 2 cores)
/// ```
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
#[derive(Debug, Clone)]
pub struct StageCost {
    /// The stage's estimate.
    pub cost: Cost,
    /// The model file's section that sizes it (`mesh`, `aero`).
    pub section: &'static str,
    /// The key of that section that sizes it most (`chordwise`, `reduced_frequencies`).
    pub key: &'static str,
    /// The key's value, as text.
    pub value: String,
    /// What the stage computes, for the message (`6 × 7 plate elements, …`).
    pub detail: String,
}

impl LimitsSection {
    /// Refuses a run of `stages` (in order) whose estimated memory or work exceeds these
    /// limits, naming the key of the stage that dominates, the estimate and the limit; and
    /// limits that are not positive.
    ///
    /// # Errors
    /// The key of the dominant stage (or of the bad limit), with its value and the estimate.
    pub fn check(&self, stages: &[StageCost]) -> Result<(), KeyProblem> {
        let limits = *self;
        if !(limits.memory_gb.is_finite() && limits.memory_gb > 0.0) {
            return Err(KeyProblem::new(
                "limits",
                "memory_gb",
                limits.memory_gb,
                "expected a positive number of GB",
            ));
        }
        if !(limits.work_gflop.is_finite() && limits.work_gflop > 0.0) {
            return Err(KeyProblem::new(
                "limits",
                "work_gflop",
                limits.work_gflop,
                "expected a positive number of Gflop",
            ));
        }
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
            return Err(KeyProblem::new(
                s.section,
                s.key,
                &s.value,
                format!(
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
            return Err(KeyProblem::new(
                s.section,
                s.key,
                &s.value,
                format!(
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_runs_scale_work_by_count_and_memory_by_concurrency() {
        let one = Cost {
            bytes: 10.0,
            flops: 3.0,
        };
        let many = one.repeated(100.0, 2.0);
        assert_eq!((many.bytes, many.flops), (20.0, 300.0));
        // Fewer runs than threads: only the runs exist at once.
        assert_eq!(one.repeated(1.0, 8.0).bytes, 10.0);
        assert_eq!(format_bytes(1.39e10), "13.9 GB");
        assert_eq!(format_bytes(2.5e8), "250 MB");
    }
}
