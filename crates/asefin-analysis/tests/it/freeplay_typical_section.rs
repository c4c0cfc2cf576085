//! A two-degree-of-freedom typical section (plunge h, pitch α about the elastic axis) with
//! pitch freeplay and quasi-steady aerodynamics (Fung, "An introduction to the theory of
//! aeroelasticity", 1955, §6: circulatory lift 2πρU²b·(α + ḣ/U + b(½ − a)α̇/U) at the quarter
//! chord, non-circulatory pitch damping πρb³U(½ − a)α̇): the describing-function harmonic
//! balance against time marching with event location (asefin-sim), and the homogeneity of
//! the limit cycles in δ.
#![allow(clippy::unwrap_used)]

use asefin_analysis::describing::{
    FloquetOptions, FreeplayChannels, FreeplayFamily, HarmonicBalanceOptions, HarmonicBranch,
    HarmonicCycle, LcoSolution, MultiHarmonicOptions, floquet_multipliers,
    freeplay_harmonic_balance, multi_harmonic_at_velocity, multi_harmonic_branch,
};
use asefin_analysis::spectral_abscissa;
use asefin_core::{Mat, StateSpace};
use asefin_sim::{
    Command, Freeplay, LimitCycleOptions, NonlinearLoop, NonlinearSignals, SimOptions, Trend,
    detect_limit_cycle, simulate_nonlinear,
};

struct Section {
    b: f64,
    a: f64,
    m: f64,
    s: f64,
    i: f64,
    kh: f64,
    ka: f64,
    rho: f64,
}

/// μ = 100, elastic axis a = −0.4, x_α = 0.25, r_α² = 0.25, ω_h/ω_α = 0.2; b = 0.5 m,
/// ω_α = 2π·10 rad/s: parameters in the style of Price, Alighanbari & Lee (1994), whose section
/// has a = −0.5 (this one's elastic axis is a tenth of the semichord further aft).
fn section() -> Section {
    let (b, rho) = (0.5, 1.225);
    let m = 100.0 * std::f64::consts::PI * rho * b * b;
    let wa = std::f64::consts::TAU * 10.0;
    let i = m * 0.25 * b * b;
    Section {
        b,
        a: -0.4,
        m,
        s: m * 0.25 * b,
        i,
        kh: m * (0.2 * wa).powi(2),
        ka: i * wa * wa,
        rho,
    }
}

/// States [h, α, ḣ, α̇]; input `freeplay_torque` (a pitch moment); output `freeplay_twist` = α.
fn plant(sec: &Section, u: f64) -> StateSpace {
    let Section {
        b,
        a,
        m,
        s,
        i,
        kh,
        ka,
        rho,
    } = *sec;
    let l_alpha = 2.0 * std::f64::consts::PI * rho * u * u * b; // lift per rad
    let l_rate = 2.0 * std::f64::consts::PI * rho * u * b; // lift per (m/s)
    let e = b * (0.5 + a); // lift arm ahead of the elastic axis
    // Stiffness and damping (structure + aerodynamics), generalized forces on the left.
    let k = [[kh, l_alpha], [0.0, ka - e * l_alpha]];
    let c = [
        [l_rate, l_rate * b * (0.5 - a)],
        [
            -e * l_rate,
            -e * l_rate * b * (0.5 - a) + std::f64::consts::PI * rho * b.powi(3) * u * (0.5 - a),
        ],
    ];
    let det = m * i - s * s;
    let minv = [[i / det, -s / det], [-s / det, m / det]];
    let mul = |p: &[[f64; 2]; 2], r: usize, q: usize| minv[r][0] * p[0][q] + minv[r][1] * p[1][q];
    let amat = Mat::from_fn(4, 4, |r, q| match (r, q) {
        (0, 2) | (1, 3) => 1.0,
        (2..=3, 0..=1) => -mul(&k, r - 2, q),
        (2..=3, 2..=3) => -mul(&c, r - 2, q - 2),
        _ => 0.0,
    });
    let bmat = Mat::from_fn(4, 1, |r, _| match r {
        2 => minv[0][1],
        3 => minv[1][1],
        _ => 0.0,
    });
    let cmat = Mat::from_fn(1, 4, |_, q| if q == 1 { 1.0 } else { 0.0 });
    StateSpace::new(amat, bmat, cmat, Mat::zeros(1, 1))
        .unwrap()
        .with_names(
            ["h", "alpha", "h_dot", "alpha_dot"],
            ["freeplay_torque"],
            ["freeplay_twist"],
        )
        .unwrap()
}

fn freeplay(sec: &Section, delta: f64) -> Freeplay {
    Freeplay {
        half_gap: delta,
        preload: 0.0,
        contact_stiffness: sec.ka,
        nominal_stiffness: sec.ka,
    }
}

/// The freeplay of half gap `delta` \[rad\] in the typical section's pitch spring, on `sys`'s
/// torque input and twist output 0.
fn channels<'a>(sys: &'a StateSpace, sec: &Section, delta: f64) -> FreeplayChannels<'a> {
    FreeplayChannels {
        system: sys,
        torque_input: 0,
        twist_output: 0,
        freeplay: freeplay(sec, delta),
    }
}

/// The same freeplay on the plant family `build` (the section's [`plant`] at each velocity),
/// for the multi-harmonic balance.
fn family<'a>(
    build: &'a dyn Fn(f64) -> asefin_analysis::Result<StateSpace>,
    sec: &Section,
    delta: f64,
) -> FreeplayFamily<'a> {
    FreeplayFamily {
        system: build,
        torque_input: 0,
        twist_output: 0,
        freeplay: freeplay(sec, delta),
    }
}

fn balance(sec: &Section, u: f64, delta: f64) -> Vec<LcoSolution> {
    let sys = plant(sec, u);
    let ch = channels(&sys, sec, delta);
    let opts = HarmonicBalanceOptions {
        min_frequency_hz: 0.2,
        max_frequency_hz: 50.0,
        ..Default::default()
    };
    freeplay_harmonic_balance(&ch, &opts).unwrap()
}

/// The freeplay loop marched from the state `x0` with `options`: the limit cycle of α on the
/// last quarter (its amplitude at least 10⁻³ δ) and the history.
fn marched(
    sec: &Section,
    u: f64,
    delta: f64,
    x0: &[f64],
    options: &SimOptions,
) -> (Option<asefin_sim::LimitCycle>, asefin_sim::TimeHistory) {
    let lp = NonlinearLoop::new(
        plant(sec, u),
        &NonlinearSignals {
            command: None,
            ..Default::default()
        },
        Some(freeplay(sec, delta)),
        None,
    )
    .unwrap();
    let command = Command::Step {
        amplitude: 0.0,
        start_time: 0.0,
    };
    let sim = simulate_nonlinear(&lp, &command, Some(x0), options).unwrap();
    let alpha = sim.history.signal("freeplay_twist").unwrap();
    let lc = detect_limit_cycle(
        &sim.history.time,
        alpha,
        &LimitCycleOptions {
            tail_fraction: 0.25,
            min_amplitude: 1e-3 * delta,
            ..Default::default()
        },
    );
    (lc, sim.history)
}

/// Time march from α₀ = `start`·δ; (amplitude/δ, frequency, trend) of the last quarter.
fn march(sec: &Section, u: f64, delta: f64, start: f64) -> Option<(f64, f64, Trend)> {
    let x0 = [0.0, start * delta, 0.0, 0.0];
    let lc = marched(sec, u, delta, &x0, &SimOptions::new(40.0, 2e-3)).0?;
    Some((
        lc.amplitude_deg.to_radians() / delta,
        lc.frequency_hz,
        lc.trend,
    ))
}

/// The linear flutter speed with pitch stiffness `ka` \[m/s\] (bisection on the abscissa).
fn flutter_speed(sec: &Section, ka: f64) -> f64 {
    let s2 = Section { ka, ..*sec };
    let unstable = |u: f64| spectral_abscissa(plant(&s2, u).a.as_ref()).unwrap() > 0.0;
    let (mut lo, mut hi) = (1.0, 1.0);
    while !unstable(hi) {
        lo = hi;
        hi *= 1.5;
        assert!(hi < 1e4);
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) { hi = mid } else { lo = mid }
    }
    0.5 * (lo + hi)
}

/// The lowest speed with a describing-function LCO: min over κ ∈ (0, k_α) of the flutter
/// speed with pitch stiffness κ (the equivalent stiffness sweeps (0, k_α) as A/δ grows).
fn df_onset(sec: &Section) -> f64 {
    (1..200)
        .map(|j| flutter_speed(sec, sec.ka * j as f64 / 200.0))
        .fold(f64::INFINITY, f64::min)
}

/// Source: a second method — the time march of the same system with exact event location
/// (asefin-sim), 40 s, amplitude = half peak-to-peak over the last 10 s. Describing function
/// and march agree within 5 % in amplitude and frequency from 0.6 to 0.95 U_F (measured
/// 4.2 % at 0.6 U_F, falling to < 1 % at 0.9 U_F).
#[test]
fn describing_function_against_time_march() {
    let sec = section();
    let uf = flutter_speed(&sec, sec.ka);
    let delta = 0.5f64.to_radians();
    for frac in [0.6, 0.7, 0.8, 0.9, 0.95] {
        let u = frac * uf;
        let hb = balance(&sec, u, delta);
        assert_eq!(hb.len(), 1, "{hb:?}");
        assert!(hb[0].stable);
        let (amp, freq, trend) = march(&sec, u, delta, 20.0).unwrap();
        assert_eq!(trend, Trend::Sustained);
        let df = hb[0].amplitude / delta;
        assert!(
            (df / amp - 1.0).abs() < 0.05,
            "U/U_F {frac}: DF {df} vs march {amp}"
        );
        assert!((hb[0].frequency_hz / freq - 1.0).abs() < 0.05);
    }
}

/// One 60 s march from the state `x0` (1 ms output step): the limit cycle of α on the last
/// quarter and the final state.
fn march_from(
    sec: &Section,
    u: f64,
    delta: f64,
    x0: &[f64],
) -> (Option<asefin_sim::LimitCycle>, Vec<f64>) {
    let options = SimOptions {
        record_states: true,
        ..SimOptions::new(60.0, 1e-3)
    };
    let (lc, history) = marched(sec, u, delta, x0, &options);
    let last = ["h", "alpha", "h_dot", "alpha_dot"].map(|n| {
        *history
            .signal(&format!("state:{n}"))
            .unwrap()
            .last()
            .unwrap()
    });
    (lc.filter(|l| l.trend == Trend::Sustained), last.to_vec())
}

/// The speed \[m/s\] where the oscillatory pair of the system with no pitch stiffness (the
/// motion inside the gap, N = 0) crosses the imaginary axis (bisection on its real part).
fn in_gap_flutter_speed(sec: &Section) -> f64 {
    let s0 = Section { ka: 0.0, ..*sec };
    let growth = |u: f64| {
        asefin_core::linalg::eigenvalues(plant(&s0, u).a.as_ref(), "in-gap system")
            .unwrap()
            .iter()
            .filter(|l| l.im.abs() > 1.0)
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let (mut lo, mut hi) = (1.0, 100.0);
    assert!(growth(lo) < 0.0 && growth(hi) > 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if growth(mid) > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    0.5 * (lo + hi)
}

/// Source: a second method — the march's stable limit cycle followed down in speed by
/// continuation (each march starts from the last state of the one above) until it is lost,
/// and marches from a grid of starts below that speed.
///
/// What is comparable and what is not (docs/theory.md §11, "the describing function near the
/// onset"):
/// - the describing function's turning point (its lowest speed with a limit cycle, where its
///   stable and unstable branches meet, A/δ ≈ 1.09) is **not** the march's onset: the march
///   has no limit cycle there; the measured gap (−30 %) is pinned;
/// - the describing function's unstable branch ends (A → δ, N → 0) exactly at the flutter
///   speed of the system with no pitch stiffness, where the first-harmonic balance is exact
///   (the motion never leaves the gap): checked to 0.5 %;
/// - on the branch the march does have, from its turning point up to 0.9 U_F, the describing
///   function's amplitude is within 6 % (measured worst 5.2 % on these points, 4–5 % near the
///   march's turning point; 5.4 % at 50 m/s).
#[test]
fn onset_of_the_limit_cycles() {
    let sec = section();
    let uf = flutter_speed(&sec, sec.ka);
    let delta = 0.5f64.to_radians();
    // The describing function's turning point: min over κ of the flutter speed with pitch
    // stiffness κ (N(A) sweeps (0, k_α) as A/δ grows).
    let df_fold = df_onset(&sec);
    assert!(balance(&sec, 0.99 * df_fold, delta).is_empty());
    assert!(!balance(&sec, 1.01 * df_fold, delta).is_empty());
    // The end of the unstable branch: the lowest speed with no unstable solution.
    let has_unstable = |u: f64| balance(&sec, u, delta).iter().any(|l| !l.stable);
    let (mut lo, mut hi) = (1.01 * df_fold, 2.0 * df_fold);
    assert!(has_unstable(lo) && !has_unstable(hi));
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if has_unstable(mid) {
            lo = mid
        } else {
            hi = mid
        }
    }
    let df_end = 0.5 * (lo + hi);
    let in_gap = in_gap_flutter_speed(&sec);
    assert!(
        (df_end / in_gap - 1.0).abs() < 0.005,
        "{df_end} vs {in_gap}"
    );

    // The march's branch, by continuation from 40 m/s down in steps of 0.1 m/s below 30 m/s.
    let mut x0 = vec![-0.1 * sec.b * 10.0 * delta, 10.0 * delta, 0.0, 0.0];
    let (mut u, mut last_found) = (40.0, f64::NAN);
    let mut worst: f64 = 0.0;
    let mut march_points = Vec::new();
    loop {
        let (lc, xf) = march_from(&sec, u, delta, &x0);
        let Some(lc) = lc else { break };
        let amp = lc.amplitude_deg.to_radians() / delta;
        let hb = balance(&sec, u, delta);
        let stable: Vec<_> = hb.iter().filter(|l| l.stable).collect();
        assert_eq!(stable.len(), 1, "{u}: {hb:?}");
        worst = worst.max((stable[0].amplitude / delta / amp - 1.0).abs());
        march_points.push((u, amp));
        (last_found, x0) = (u, xf);
        u -= if u > 30.05 { 1.0 } else { 0.1 };
        assert!(
            u > df_fold,
            "the march's branch reaches the describing function's turning point"
        );
    }
    let march_fold = last_found;
    for frac in [0.5, 0.6, 0.7, 0.8, 0.9] {
        let u = frac * uf;
        let (lc, _) = march_from(
            &sec,
            u,
            delta,
            &[-0.5 * sec.b * delta, 5.0 * delta, 0.0, 0.0],
        );
        let amp = lc.unwrap().amplitude_deg.to_radians() / delta;
        let df = balance(&sec, u, delta)[0].amplitude / delta;
        worst = worst.max((df / amp - 1.0).abs());
    }
    // Below the march's turning point no start reaches a limit cycle (they settle on the
    // static equilibria just beyond the gap edges, or decay).
    for u in [1.1 * df_fold, 0.97 * march_fold] {
        for a0 in [1.5, 3.0, 10.0, 50.0] {
            for (h0, ad0) in [(-0.1, 0.0), (0.0, 5.0), (0.1, 50.0)] {
                let x = [h0 * sec.b * a0 * delta, a0 * delta, 0.0, ad0 * delta];
                let (lc, _) = march_from(&sec, u, delta, &x);
                assert!(lc.is_none(), "{u} m/s from {x:?}: {lc:?}");
            }
        }
    }
    eprintln!(
        "describing function: turning point {df_fold:.2} m/s, unstable branch ends {df_end:.2} m/s \
         (in-gap flutter {in_gap:.2} m/s); march: turning point {march_fold:.2} m/s; \
         amplitude worst {:.1} %; U_F {uf:.2} m/s",
        100.0 * worst
    );
    assert!(worst < 0.06, "{worst}");
    let gap = df_fold / march_fold - 1.0;
    assert!((-0.35..-0.25).contains(&gap), "{df_fold} vs {march_fold}");
    harmonic_balance_onset(&sec, delta, march_fold, &march_points);
}

/// The multi-harmonic part of [`onset_of_the_limit_cycles`] (module docs of
/// `describing::multi` and `describing::floquet`), against the march's branch:
/// - the harmonic-balance branch (N = 11) is a true periodic orbit of the march: shooting
///   from its start closes it (checked inside `floquet_multipliers`), and its amplitude is
///   the march's within 1 % on every march point of the continuation;
/// - its fold (18.78 m/s, the lowest speed with a periodic orbit) is not the march's onset
///   either (−30 %, pinned), so the first harmonic was not what separated the describing
///   function from the march;
/// - the cycle between that fold and the march's turning point is unstable although the
///   amplitude rises with speed there (the fold rule calls it stable): a complex pair of
///   Floquet multipliers leaves the unit circle (a torus bifurcation), and the speed where
///   it does is the march's onset within 2.2 % (measured 1.1 %); the multipliers' product obeys
///   Liouville's formula exp(tr A · T).
fn harmonic_balance_onset(sec: &Section, delta: f64, march_fold: f64, march: &[(f64, f64)]) {
    let n = 11;
    let m = 4096;
    let br = harmonic_branch(sec, delta, n, m, 60);
    let build = |u: f64| Ok(plant(sec, u));
    let family = family(&build, sec, delta);
    let opts = family_options(n, m);
    // The stable-side cycle at u (the largest amplitude) and its largest Floquet multiplier.
    let cycle_at = |u: f64| {
        let cycles = multi_harmonic_at_velocity(&family, &br, u, &opts).unwrap();
        cycles.last().cloned().unwrap()
    };
    // The Floquet multipliers of the cycle at u and the plant they belong to.
    let orbit_at = |u: f64| {
        let sys = plant(sec, u);
        let ch = channels(&sys, sec, delta);
        let orbit = floquet_multipliers(&ch, &cycle_at(u), &FloquetOptions::default()).unwrap();
        (orbit, sys)
    };
    let largest = |u: f64| {
        let (orbit, _) = orbit_at(u);
        assert!(orbit.closure < 1e-9, "{u}: {}", orbit.closure);
        orbit.multipliers[0].norm()
    };
    // Liouville: the vector field is continuous across the gap edges (T(r) is), so the
    // monodromy determinant is exp(∮ tr A dt) = exp(tr A · T) (the regions differ in
    // stiffness only); with the trivial multiplier 1 it is the product of the others.
    {
        let (orbit, sys) = orbit_at(30.0);
        let trace: f64 = (0..4).map(|i| sys.a[(i, i)]).sum();
        let product = orbit
            .multipliers
            .iter()
            .fold(asefin_core::c64::new(1.0, 0.0), |p, m| p * m);
        let expect = (trace * orbit.period).exp();
        assert!(
            product.im.abs() < 1e-9 && (product.re / expect - 1.0).abs() < 1e-5,
            "{product} vs {expect}"
        );
    }
    let mut worst: f64 = 0.0;
    for &(u, amp) in march {
        let c = cycle_at(u);
        assert!(c.stable, "{u}");
        worst = worst.max((c.amplitude() / delta / amp - 1.0).abs());
    }
    let fold = br.fold.clone().unwrap().velocity;
    let (mut lo, mut hi) = (0.5 * (fold + march_fold), 1.5 * march_fold);
    assert!(
        cycle_at(lo).stable,
        "the fold rule calls the cycle at {lo} m/s stable"
    );
    assert!(largest(lo) > 1.0 && largest(hi) < 1.0);
    while hi - lo > 0.01 {
        let mid = 0.5 * (lo + hi);
        if largest(mid) > 1.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let onset = 0.5 * (lo + hi);
    eprintln!(
        "harmonic balance N = {n}: fold {fold:.2} m/s, Floquet onset {onset:.2} m/s \
         (march {march_fold:.2} m/s); amplitude on the march's branch worst {:.2} %",
        100.0 * worst
    );
    assert!(worst < 0.01, "{worst}");
    assert!(
        (fold / march_fold - 1.0 + 0.3).abs() < 0.05,
        "{fold} vs {march_fold}"
    );
    // The Floquet onset against the march's turning point (two methods; the march's is found
    // in 0.1 m/s steps): measured +1.1 %, twice that.
    assert!(
        (onset / march_fold - 1.0).abs() < 0.022,
        "{onset} vs {march_fold}"
    );
}

/// Source: homogeneity of the freeplay problem with zero preload and linear aerodynamics
/// (the equations are invariant under x → x·δ₂/δ₁): amplitude/δ is independent of δ for
/// both methods (three δ).
#[test]
fn limit_cycles_are_homogeneous_in_the_gap() {
    let sec = section();
    let u = 0.8 * flutter_speed(&sec, sec.ka);
    let deltas = [0.05f64, 0.25, 1.0].map(f64::to_radians);
    let df: Vec<f64> = deltas
        .iter()
        .map(|&d| balance(&sec, u, d)[0].amplitude / d)
        .collect();
    let tm: Vec<f64> = deltas
        .iter()
        .map(|&d| march(&sec, u, d, 20.0).unwrap().0)
        .collect();
    for k in 1..3 {
        assert!((df[k] / df[0] - 1.0).abs() < 1e-9, "{df:?}");
        assert!((tm[k] / tm[0] - 1.0).abs() < 1e-6, "{tm:?}");
    }
}

/// The multi-harmonic branch with `n` harmonics, seeded from the describing function at
/// 0.8 U_F, over A/δ = 1 + ε, ε from 1e-3 to 30 (first harmonic, `points` + 1 values).
fn harmonic_branch(sec: &Section, delta: f64, n: usize, m: usize, points: usize) -> HarmonicBranch {
    let uf = flutter_speed(sec, sec.ka);
    let u0 = 0.8 * uf;
    let seed = balance(sec, u0, delta)[0];
    let build = |u: f64| Ok(plant(sec, u));
    let family = family(&build, sec, delta);
    let amps: Vec<f64> = (0..=points)
        .map(|k| delta * (1.0 + 1e-3 * (3e4f64).powf(k as f64 / points as f64)))
        .collect();
    multi_harmonic_branch(&family, u0, &seed, &amps, &family_options(n, m)).unwrap()
}

fn family_options(n: usize, m: usize) -> MultiHarmonicOptions {
    MultiHarmonicOptions {
        harmonics: n,
        time_points: m,
        ..Default::default()
    }
}

/// Source: the describing function of `asefin_analysis::describing::balance` (closed-form
/// first harmonic): the multi-harmonic balance with N = 1 and zero preload is that balance
/// (its mean vanishes), so on the same section its cycles at 0.6–0.95 U_F have the
/// describing function's amplitude and frequency to 8e-10, and the same stability verdicts
/// (both criteria reduce to dRe λ/dA < 0 there). M = 2^16 points: the AFT's trapezoid
/// harmonic of the kinked T(r) is exact to O(1/M²).
#[test]
fn one_harmonic_is_the_describing_function() {
    let sec = section();
    let delta = 0.5f64.to_radians();
    let uf = flutter_speed(&sec, sec.ka);
    let m = 1 << 16;
    let br = harmonic_branch(&sec, delta, 1, m, 60);
    let build = |u: f64| Ok(plant(&sec, u));
    let family = family(&build, &sec, delta);
    let mut worst: f64 = 0.0;
    for frac in [0.6, 0.7, 0.8, 0.9, 0.95] {
        let u = frac * uf;
        let df = balance(&sec, u, delta);
        let hb = multi_harmonic_at_velocity(&family, &br, u, &family_options(1, m)).unwrap();
        assert_eq!(hb.len(), df.len(), "{u}: {hb:?} vs {df:?}");
        for (h, d) in hb.iter().zip(&df) {
            let ea = (h.first_harmonic() / d.amplitude - 1.0).abs();
            let ef = (h.frequency_hz() / d.frequency_hz - 1.0).abs();
            assert!(
                h.twist[0].norm() < 1e-12 * d.amplitude,
                "mean {:?}",
                h.twist[0]
            );
            assert_eq!(h.stable, d.stable, "{u}");
            worst = worst.max(ea).max(ef);
        }
    }
    eprintln!("N = 1 against the describing function: worst relative difference {worst:.1e}");
    // Measured 3.7e-10 (the quadrature of the harmonics on 2¹⁶ points): about twice that.
    assert!(worst < 8e-10, "{worst}");
}

/// Source: convergence in N (a second computation with more harmonics) and, for N = 1, the
/// describing function's turning point (the minimum over κ of the flutter speed with pitch
/// stiffness κ, on a 200-point κ grid, which can only lie above the true minimum): the fold
/// of the branch converges with N to 18.78 m/s (N = 11 and 15 agree to 0.01 %), from
/// 18.58 m/s at N = 1.
#[test]
fn harmonic_balance_fold_converges_in_n() {
    let sec = section();
    let delta = 0.5f64.to_radians();
    let folds: Vec<(usize, HarmonicCycle)> = [1usize, 3, 5, 7, 9, 11, 15]
        .iter()
        .map(|&n| (n, harmonic_branch(&sec, delta, n, 4096, 60).fold.unwrap()))
        .collect();
    for (n, f) in &folds {
        eprintln!(
            "N = {n:2}: fold {:.3} m/s, A/δ {:.4} (first harmonic {:.4}), {:.3} Hz",
            f.velocity,
            f.amplitude() / delta,
            f.first_harmonic() / delta,
            f.frequency_hz()
        );
    }
    let df = df_onset(&sec);
    let u1 = folds[0].1.velocity;
    assert!(u1 <= df * (1.0 + 1e-6) && u1 > 0.995 * df, "{u1} vs {df}");
    let (u11, u15) = (folds[5].1.velocity, folds[6].1.velocity);
    // Measured 5e-5 (18.783 against 18.784 m/s): twice that.
    assert!((u15 / u11 - 1.0).abs() < 1e-4, "{u11} vs {u15}");
    assert!((u15 / u1 - 1.0) > 0.005, "{u1} vs {u15}");
}
