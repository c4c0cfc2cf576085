//! The Rust side of the Python overhead measurement: 100 flutter analyses of the reference fin,
//! each on the model with `shaft.torsional_stiffness` changed (150 + 2 i N·m/rad), done through
//! the facade exactly as the Python package does them (`ModelFile::with_value`, a pipeline
//! sharing the first model's doublet-lattice factors, `analyses::flutter` on the default
//! velocity grid). `crates/asefin-python/bench/flutter_loop.py` times the same 100 from Python.
//!
//! ```text
//! cargo run -p asefin --example flutter_loop [REPEATS]
//! ```
//! prints the median and total wall time of one call per repeat, the last line as
//! `rust median_ms=… total_s=…`.

use asefin::Pipeline;
use asefin::analyses::{self, VelocityGrid};
use asefin::model::ModelFile;
use asefin_analysis::{DampingConvention, FlutterMethod};
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

/// Number of flutter analyses per repeat.
const CALLS: usize = 100;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let repeats: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(1);
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/reference-fin.toml");
    let base = ModelFile::from_path(&path)?;
    let factors = Arc::new(Pipeline::new(base.clone()).dlm_factors()?);
    let mut times = Vec::with_capacity(CALLS * repeats);
    let mut speeds = 0.0;
    let started = Instant::now();
    for _ in 0..repeats {
        for i in 0..CALLS {
            let t = Instant::now();
            let stiffness = 150.0 + 2.0 * i as f64;
            let model = base.with_value("shaft.torsional_stiffness", stiffness)?;
            let pipeline = Pipeline::new(model).with_dlm_factors(Arc::clone(&factors));
            let grid = VelocityGrid::default_for(&pipeline)?;
            let result = analyses::flutter(&pipeline, FlutterMethod::StateSpace, &grid)?;
            let semichord = pipeline.reference_semichord_of_gaf()?;
            let result = result.with_damping_convention(DampingConvention::Asefin, Some(semichord));
            speeds += result.report.flutter.first().map_or(0.0, |f| f.velocity);
            times.push(t.elapsed().as_secs_f64());
        }
    }
    let total = started.elapsed().as_secs_f64() / repeats as f64;
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    println!("sum of flutter speeds {speeds:.6} m/s");
    println!("rust median_ms={:.3} total_s={total:.3}", 1e3 * median);
    Ok(())
}
