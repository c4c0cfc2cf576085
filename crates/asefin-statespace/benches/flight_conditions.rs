//! Benchmark: assembling the aeroelastic state space for 1000 flight conditions from one RFA
//! (no refit: only the flight-dependent scalings and M̄_ss⁻¹ per condition), and a 1000-point
//! frequency response of one model.
//!
//! Run: `cargo bench -p asefin-statespace --bench flight_conditions`.
#![allow(clippy::unwrap_used, missing_docs)]

use asefin_core::Mat;
use asefin_rfa::RfaModel;
use asefin_statespace::*;

/// Paper-sized model: 5 elastic modes, 4 lags (n = 2·5 + 4·6 = 34 states), 6 grid outputs.
fn model() -> AeroelasticModel {
    let ns = 5;
    let mut state = 42u64;
    let mut rnd = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let omega = [600.0, 1300.0, 2500.0, 3800.0, 5200.0];
    let st = StructuralPartition {
        m_cc: 2.0e-3,
        m_cs: Mat::from_fn(1, ns, |_, _| 1e-4 * rnd()),
        m_ss: Mat::<f64>::identity(ns, ns),
        c_ss: Mat::from_fn(ns, ns, |i, j| if i == j { 0.04 * omega[i] } else { 0.0 }),
        k_ss: Mat::from_fn(
            ns,
            ns,
            |i, j| if i == j { omega[i] * omega[i] } else { 0.0 },
        ),
        root_rotation: (0..ns).map(|_| 0.1 * rnd()).collect(),
        output_shapes: Some(OutputShapes {
            names: (0..6).map(|i| format!("grid_{i}")).collect(),
            shapes: Mat::from_fn(6, ns + 1, |_, _| 0.05 * rnd()),
        }),
    };
    let lags = vec![0.1, 0.3, 0.7, 1.5];
    let coefficients = (0..lags.len() + 3)
        .map(|_| Mat::from_fn(ns + 1, ns + 1, |_, _| 1e-3 * rnd()))
        .collect();
    let rfa = RfaModel::roger(lags, coefficients).unwrap();
    AeroelasticModel::new(st, rfa, 0.075).unwrap()
}

fn flights() -> Vec<FlightCondition> {
    (0..1000)
        .map(|i| {
            FlightCondition::from_altitude_mach(10.0 * i as f64, 0.3 + 0.5 * i as f64 / 1000.0)
                .unwrap()
        })
        .collect()
}

#[divan::bench]
fn assemble_1000_flight_conditions(bencher: divan::Bencher) {
    let fin = model();
    let f = flights();
    bencher.bench(|| {
        for flight in &f {
            divan::black_box(fin.state_space(flight).unwrap());
        }
    });
}

#[divan::bench]
fn frequency_response_1000_points(bencher: divan::Bencher) {
    let g = model()
        .state_space(&FlightCondition::from_altitude_mach(0.0, 0.75).unwrap())
        .unwrap();
    let omegas: Vec<f64> = (0..1000)
        .map(|i| 10f64.powf(i as f64 * 4.0 / 999.0))
        .collect();
    bencher.bench(|| {
        let fr = FrequencyResponse::new(&g).unwrap();
        divan::black_box(fr.eval_many(&omegas).unwrap())
    });
}

fn main() {
    divan::main();
}
