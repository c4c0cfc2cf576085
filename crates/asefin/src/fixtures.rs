//! The reference fin's generated fixture files (`cargo xtask fixtures` writes them into
//! `fixtures/`; a test regenerates them and fails when the committed ones are stale).
//!
//! | file | content |
//! |---|---|
//! | `reference-fin.modes.json` | modal model (asefin-modal JSON schema, also the import format) |
//! | `reference-fin.gaf.json` | GAF table Q(M, k) (asefin-aero JSON schema, also the import format) |
//! | `reference-fin.rfa.json` | RFA coefficients (asefin-rfa JSON) |
//! | `reference-fin.statespace.json` | aeroelastic state space at the nominal flight condition |

use crate::pipeline::{Pipeline, PipelineError, Result};
use asefin_core::geometry::to_rows;
use asefin_rfa::RfaModel;
use serde_json::json;

/// Generates the fixture files of a pipeline: (file name, JSON text), deterministic.
pub fn generate(pipeline: &Pipeline) -> Result<Vec<(String, String)>> {
    let json_err = |e: serde_json::Error| PipelineError::Inconsistent(e.to_string());
    let modal = pipeline.modal()?.to_json_string()?;
    let gaf = pipeline.gaf()?.to_json_string();
    let rfa = match pipeline.rfa()? {
        RfaModel::Roger(f) => serde_json::to_string_pretty(f.as_ref()),
        RfaModel::MinimumState(f) => serde_json::to_string_pretty(f.as_ref()),
    }
    .map_err(json_err)?;
    let flight = pipeline.flight()?;
    let ss = pipeline.aeroelastic_at(&flight)?;
    let state_space = serde_json::to_string_pretty(&json!({
        "format": "asefin-statespace",
        "version": 1,
        "flight": {"density": flight.density, "velocity": flight.velocity, "dynamic_pressure": flight.dynamic_pressure()},
        "state_names": ss.state_names,
        "input_names": ss.input_names,
        "output_names": ss.output_names,
        "a": to_rows(ss.a.as_ref()),
        "b": to_rows(ss.b.as_ref()),
        "c": to_rows(ss.c.as_ref()),
        "d": to_rows(ss.d.as_ref()),
    }))
    .map_err(json_err)?;
    Ok(vec![
        ("reference-fin.modes.json".into(), modal),
        ("reference-fin.gaf.json".into(), gaf),
        ("reference-fin.rfa.json".into(), rfa),
        ("reference-fin.statespace.json".into(), state_space),
    ])
}

/// Largest difference between two JSON documents: numbers compared relative to
/// max(|a|, |b|, `floor`), everything else exactly. `None` when the structures differ.
pub fn max_relative_difference(
    a: &serde_json::Value,
    b: &serde_json::Value,
    floor: f64,
) -> Option<f64> {
    use serde_json::Value;
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64()?, y.as_f64()?);
            Some((x - y).abs() / x.abs().max(y.abs()).max(floor))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .map(|(x, y)| max_relative_difference(x, y, floor))
            .try_fold(0.0_f64, |acc, d| d.map(|d| acc.max(d))),
        (Value::Object(x), Value::Object(y)) if x.len() == y.len() => x
            .iter()
            .map(|(k, v)| max_relative_difference(v, y.get(k)?, floor))
            .try_fold(0.0_f64, |acc, d| d.map(|d| acc.max(d))),
        _ => (a == b).then_some(0.0),
    }
}
