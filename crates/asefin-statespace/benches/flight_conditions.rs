//! Benchmark: assembling the aeroelastic state space for 1000 flight conditions from one RFA
//! (no refit: only the flight-dependent scalings and M̄_ss⁻¹ per condition), and a 1000-point
//! frequency response of one model.
//!
//! Run: `cargo bench -p asefin-statespace --bench flight_conditions`.
#![allow(clippy::unwrap_used, missing_docs)]

use asefin_core::Mat;
use asefin_rfa::RfaModel;
use asefin_statespace::*;
use asefin_testing::matrices::diagonal;
use asefin_testing::random::Lcg;

/// Paper-sized model: 5 elastic modes, 4 lags (n = 2·5 + 4·6 = 34 states), 6 grid outputs.
fn model() -> AeroelasticModel {
    let ns = 5;
    let mut rng = Lcg(42);
    let omega = [600.0, 1300.0, 2500.0, 3800.0, 5200.0];
    let st = StructuralPartition {
        m_cc: 2.0e-3,
        m_cs: rng.scaled_matrix(1, ns, 1e-4),
        m_ss: Mat::<f64>::identity(ns, ns),
        c_ss: diagonal(&omega.map(|w| 0.04 * w)),
        k_ss: diagonal(&omega.map(|w| w * w)),
        root_rotation: (0..ns).map(|_| 0.1 * rng.next()).collect(),
        output_shapes: Some(OutputShapes {
            names: (0..6).map(|i| format!("grid_{i}")).collect(),
            shapes: rng.scaled_matrix(6, ns + 1, 0.05),
        }),
    };
    let lags = vec![0.1, 0.3, 0.7, 1.5];
    let coefficients = (0..lags.len() + 3)
        .map(|_| rng.scaled_matrix(ns + 1, ns + 1, 1e-3))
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
