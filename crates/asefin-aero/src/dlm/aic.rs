//! Aerodynamic influence coefficients D(M, k): normalwash w/U at every collocation point per
//! unit pressure jump ΔCp on every box, w/U = D · ΔCp (Albano & Rodden 1969).
//!
//! D = D⁰(M) + ΔD(M, k): D⁰ is the vortex lattice (horseshoe vortices in Prandtl–Glauert
//! coordinates x/β, Γ = U ΔCp Δx / 2), ΔD the oscillatory increment of the doublet-lattice
//! kernel (equations in the `kernel` module and docs/theory.md). ΔD(k = 0) is exactly 0, so k = 0 is the
//! vortex-lattice result, and ΔD → 0 continuously as k → 0.
//!
//! Assembly is parallel over sending boxes (rayon, one column of D per task, columns are
//! contiguous in faer's column-major storage); the kernel loop does not allocate.

use super::kernel::{PLANAR_TOLERANCE, Sample, fast_sin_cos, horseshoe_velocity, spanwise_weights};
use crate::error::{AeroError, Result};
use crate::geometry::{AeroModel, Sender};
use asefin_core::{Mat, c64};
use rayon::prelude::*;
use std::f64::consts::PI;

/// Checks 0 ≤ M < 1 (the range of [`crate::AeroMethod::DoubletLattice`]).
pub(crate) fn check_mach(mach: f64) -> Result<()> {
    crate::AeroMethod::DoubletLattice.check_mach(mach)
}

pub(crate) fn check_semichord(b: f64) -> Result<()> {
    if b.is_finite() && b > 0.0 {
        Ok(())
    } else {
        Err(AeroError::InvalidReferenceSemichord { value: b })
    }
}

pub(crate) fn check_frequency(k: f64) -> Result<()> {
    if k.is_finite() && k >= 0.0 {
        Ok(())
    } else {
        Err(AeroError::InvalidReducedFrequency { value: k })
    }
}

/// A sending element in its own frame.
#[derive(Debug, Clone, Copy)]
struct Frame {
    mid: [f64; 3],
    /// Unit spanwise direction d_s (y, z components).
    d: [f64; 2],
    /// Unit normal n_s (y, z components).
    n: [f64; 2],
    /// Semi-width e \[m\].
    e: f64,
    tan_sweep: f64,
    chord: f64,
}

impl Frame {
    fn new(s: &Sender) -> Frame {
        let (dy, dz) = (s.b[1] - s.a[1], s.b[2] - s.a[2]);
        let w = dy.hypot(dz);
        Frame {
            mid: [
                0.5 * (s.a[0] + s.b[0]),
                0.5 * (s.a[1] + s.b[1]),
                0.5 * (s.a[2] + s.b[2]),
            ],
            d: [dy / w, dz / w],
            n: [s.normal[1], s.normal[2]],
            e: 0.5 * w,
            tan_sweep: (s.b[0] - s.a[0]) / w,
            chord: s.chord,
        }
    }
}

/// Oscillatory increments ΔD of one receiving point (`r`, normal `nr`) and one sending
/// element at every ω/U of `omega_over_u`, added to row `receiving` of `columns[l]` (the
/// sending box's column of frequency l). The geometry (samples, spanwise weights) is computed
/// once for all frequencies.
#[inline]
fn add_oscillatory_elements(
    r: [f64; 3],
    nr: [f64; 3],
    f: &Frame,
    mach: f64,
    beta2: f64,
    omega_over_u: &[f64],
    phase_steps: &[c64],
    columns: &mut [&mut [c64]],
    receiving: usize,
) {
    let rel = [r[0] - f.mid[0], r[1] - f.mid[1], r[2] - f.mid[2]];
    let yb = rel[1] * f.d[0] + rel[2] * f.d[1];
    let zb = rel[1] * f.n[0] + rel[2] * f.n[1];
    let t1 = nr[1] * f.n[0] + nr[2] * f.n[1];
    let nr_ds = nr[1] * f.d[0] + nr[2] * f.d[1];
    let planar = zb.abs() <= PLANAR_TOLERANCE * f.e;
    let z = if planar { 0.0 } else { zb };
    let samples: [Sample; 5] = std::array::from_fn(|m| {
        let eta = SAMPLE_POINTS[m] * f.e;
        Sample::new(
            rel[0] - eta * f.tan_sweep,
            yb - eta,
            z,
            t1,
            nr_ds,
            mach,
            beta2,
            !planar,
        )
    });
    let (w1, w2) = spanwise_weights(yb / f.e, z / f.e, planar);
    let e = f.e;
    let c1 = -(f.chord / (8.0 * PI)) / e;
    let c2 = c1 / (e * e);
    let w1: [f64; 5] = std::array::from_fn(|m| w1[m] * c1);
    let w2: [f64; 5] = std::array::from_fn(|m| w2[m] * c2);
    for (l, (&ou, &step)) in omega_over_u.iter().zip(phase_steps).enumerate() {
        // e^{−iωx₀/U} at the samples: x₀ = x̄ − ξ e tanΛ, a geometric progression in ξ.
        let (sb, cb) = fast_sin_cos(ou * rel[0]);
        let base = c64::new(cb, -sb);
        let step2 = step * step;
        let phases = [
            base * step2.conj(),
            base * step.conj(),
            base,
            base * step,
            base * step2,
        ];
        let mut acc = c64::new(0.0, 0.0);
        for m in 0..5 {
            let (p1, p2) = samples[m].numerators_with_phase(ou, phases[m]);
            acc += p1 * w1[m];
            if !planar {
                acc += p2 * w2[m];
            }
        }
        columns[l][receiving] += acc;
    }
}

/// Spanwise sample points ξ = η/e of the quartic approximation.
const SAMPLE_POINTS: [f64; 5] = [-1.0, -0.5, 0.0, 0.5, 1.0];

/// Steady (horseshoe) element D⁰ in Prandtl–Glauert coordinates.
#[inline]
fn steady_element(r: [f64; 3], nr: [f64; 3], s: &Sender, beta: f64) -> f64 {
    let sc = |p: [f64; 3]| [p[0] / beta, p[1], p[2]];
    let v = horseshoe_velocity(sc(r), sc(s.a), sc(s.b));
    0.5 * s.chord * (v[0] * nr[0] + v[1] * nr[1] + v[2] * nr[2])
}

fn receivers(model: &AeroModel) -> Vec<([f64; 3], [f64; 3])> {
    model
        .boxes()
        .iter()
        .map(|b| (b.collocation_point, b.normal))
        .collect()
}

/// The vortex-lattice (steady) AIC D⁰(M): normalwash w/U per unit ΔCp \[dimensionless\].
///
/// # Errors
/// [`AeroError::MachOutOfRange`] unless 0 ≤ M < 1; [`AeroError::SingularInfluence`] when an
/// entry is not finite.
pub fn steady_aic(model: &AeroModel, mach: f64) -> Result<Mat<f64>> {
    check_mach(mach)?;
    let n = model.box_count();
    let beta = (1.0 - mach * mach).sqrt();
    let recv = receivers(model);
    let mut buf = vec![0.0_f64; n * n];
    buf.par_chunks_mut(n.max(1))
        .enumerate()
        .for_each(|(j, col)| {
            let (senders, count) = model.senders(j);
            for s in &senders[..count] {
                for (i, &(r, nr)) in recv.iter().enumerate() {
                    col[i] += steady_element(r, nr, s, beta);
                }
            }
        });
    let d = Mat::from_fn(n, n, |i, j| buf[j * n + i]);
    check_finite_real(&d)?;
    Ok(d)
}

fn check_finite_real(d: &Mat<f64>) -> Result<()> {
    for j in 0..d.ncols() {
        for i in 0..d.nrows() {
            if !d[(i, j)].is_finite() {
                return Err(AeroError::SingularInfluence {
                    receiving: i,
                    sending: j,
                });
            }
        }
    }
    Ok(())
}

/// The oscillatory increment ΔD(M, k) of the doublet-lattice kernel (zero at k = 0).
///
/// `reduced_frequency` k = ωb/U, `reference_semichord` b \[m\].
///
/// # Errors
/// As [`aic`].
pub fn oscillatory_aic_increment(
    model: &AeroModel,
    mach: f64,
    reduced_frequency: f64,
    reference_semichord: f64,
) -> Result<Mat<c64>> {
    let mut v = oscillatory_aic_increments(model, mach, &[reduced_frequency], reference_semichord)?;
    Ok(v.remove(0))
}

/// The oscillatory increments ΔD(M, k_l) for several reduced frequencies at once: the
/// frequency-independent geometry of every box pair is computed once (memory: one n × n complex
/// matrix per frequency).
///
/// # Errors
/// As [`aic`].
pub fn oscillatory_aic_increments(
    model: &AeroModel,
    mach: f64,
    reduced_frequencies: &[f64],
    reference_semichord: f64,
) -> Result<Vec<Mat<c64>>> {
    check_mach(mach)?;
    check_semichord(reference_semichord)?;
    for &k in reduced_frequencies {
        check_frequency(k)?;
    }
    let n = model.box_count();
    let omega_over_u: Vec<f64> = reduced_frequencies
        .iter()
        .map(|k| k / reference_semichord)
        .collect();
    let nk = omega_over_u.len();
    let beta2 = 1.0 - mach * mach;
    let recv = receivers(model);
    // The increments are written in place: sending box j (one rayon task) owns column j of
    // every frequency's matrix, so no n² × nk staging buffer is filled and copied out.
    let mut out: Vec<Mat<c64>> = (0..nk).map(|_| Mat::<c64>::zeros(n, n)).collect();
    if nk > 0 && n > 0 && omega_over_u.iter().any(|&w| w != 0.0) {
        let mut columns: Vec<Vec<&mut [c64]>> = (0..n).map(|_| Vec::with_capacity(nk)).collect();
        for m in &mut out {
            for (j, col) in m.as_mut().col_iter_mut().enumerate() {
                // Unreachable `expect`: an owned faer matrix is column-major with unit row
                // stride, so every column is one contiguous slice (no input changes that).
                columns[j].push(
                    col.try_as_col_major_mut()
                        .expect("faer stores the columns of an owned matrix contiguously")
                        .as_slice_mut(),
                );
            }
        }
        columns
            .into_par_iter()
            .enumerate()
            .for_each(|(j, mut cols)| {
                let (senders, count) = model.senders(j);
                for s in &senders[..count] {
                    let frame = Frame::new(s);
                    // e^{iω e tanΛ/(2U)}: phase step between neighbouring samples, per frequency
                    // (allocated once per sending element, outside the kernel loop).
                    let steps: Vec<c64> = omega_over_u
                        .iter()
                        .map(|&ou| {
                            let (sn, cs) = (0.5 * ou * frame.e * frame.tan_sweep).sin_cos();
                            c64::new(cs, sn)
                        })
                        .collect();
                    for (i, &(r, nr)) in recv.iter().enumerate() {
                        add_oscillatory_elements(
                            r,
                            nr,
                            &frame,
                            mach,
                            beta2,
                            &omega_over_u,
                            &steps,
                            &mut cols,
                            i,
                        );
                    }
                }
            });
    }
    for (l, d) in out.iter_mut().enumerate() {
        if omega_over_u[l] == 0.0 {
            // k = 0: the increment is zero by definition (the kernel's value there is
            // round-off).
            d.fill(c64::new(0.0, 0.0));
            continue;
        }
        for j in 0..n {
            for i in 0..n {
                let z = d[(i, j)];
                if !(z.re.is_finite() && z.im.is_finite()) {
                    return Err(AeroError::SingularInfluence {
                        receiving: i,
                        sending: j,
                    });
                }
            }
        }
    }
    Ok(out)
}

/// The AIC matrix D(M, k) = D⁰(M) + ΔD(M, k): w/U at collocation point i per unit ΔCp on box j.
///
/// `mach` M (0 ≤ M < 1), `reduced_frequency` k = ωb/U ≥ 0, `reference_semichord` b \[m\].
///
/// # Errors
/// [`AeroError::MachOutOfRange`] for M ≥ 1 or M < 0, [`AeroError::InvalidReducedFrequency`],
/// [`AeroError::InvalidReferenceSemichord`], [`AeroError::SingularInfluence`].
pub fn aic(
    model: &AeroModel,
    mach: f64,
    reduced_frequency: f64,
    reference_semichord: f64,
) -> Result<Mat<c64>> {
    let steady = steady_aic(model, mach)?;
    let mut d = oscillatory_aic_increment(model, mach, reduced_frequency, reference_semichord)?;
    add_steady(&mut d, &steady);
    Ok(d)
}

pub(crate) fn add_steady(d: &mut Mat<c64>, steady: &Mat<f64>) {
    for j in 0..d.ncols() {
        for i in 0..d.nrows() {
            d[(i, j)].re += steady[(i, j)];
        }
    }
}
