//! Rigid-body coordinates of the plate on the shaft top, for a rigid plate and for a very
//! stiff one.
//!
//! The change of coordinates q = T q' writes every free plate DOF as the rigid motion carried
//! by the shaft top plus a deformation u:
//!
//! w = u_w + w_s + (y − y_r)·θx_s − (x − x_h)·θy_s,  θx = u_θx + θx_s,  θy = u_θy + θy_s,
//!
//! (y_r the root plane), the shaft-top DOFs (w_s, θx_s, θy_s) and θ_b unchanged; the root
//! grids tied to the shaft top already move this way (u = 0 there). A rigid motion strains
//! no plate element, so K' = Tᵀ K T is block diagonal: the plate stiffness on u and the shaft
//! springs on the shaft top and θ_b, exactly; M' = Tᵀ M T keeps every inertial coupling.
//!
//! - **Rigid plate** (`material.rigid`): u = 0, leaving the 1–3 shaft-top DOFs (torsion θy_s
//!   always, roll θx_s and plunge w_s when their springs are finite) and θ_b. K' is the
//!   springs alone, M' the rigid-body mass of plate, point masses and shaft.
//! - **Very stiff plate** on soft springs: in the nodal DOFs the springs appear in K only as
//!   a small difference of large plate terms and are lost to rounding (E × 10¹⁰ turned the
//!   reference fin's rigid-body modes into noise). When the rounding bound of the springs'
//!   energy in a rigid motion exceeds [`NODAL_ROUNDING_LIMIT`], the eigenproblem is solved in
//!   (u, shaft top) instead, where the springs and the plate are separate blocks. A normal
//!   plate keeps the nodal DOFs (and bit-identical results).

use super::FinStructure;
use asefin_core::{Mat, MatRef};

/// Largest relative rounding bound ε·(|r|ᵀ|K||r|)/(rᵀ K_spring r) of a shaft spring's energy
/// in a rigid motion r for which the nodal DOFs are used: the spring-dominated frequencies lose
/// at most about this much. The reference fin's bound is 4.9e-11 (E = 55 GPa); E × 10¹⁰
/// gives 0.49.
const NODAL_ROUNDING_LIMIT: f64 = 1e-6;

/// The coordinates of the eigenproblem and, unless nodal, K' and M' over them (θ_b last).
#[derive(Debug, Clone)]
pub(super) enum Pencil {
    /// The nodal independent DOFs, K and M as assembled.
    Nodal,
    /// (u, shaft top, θ_b), as many DOFs as the nodal set; K' block diagonal.
    Decoupled {
        /// K' = Tᵀ K T with the plate–spring coupling zero.
        k: Mat<f64>,
        /// M' = Tᵀ M T.
        m: Mat<f64>,
    },
    /// (shaft top, θ_b): the rigid plate.
    Rigid {
        /// The shaft springs.
        k: Mat<f64>,
        /// The rigid-body mass.
        m: Mat<f64>,
    },
}

impl FinStructure {
    /// Number of free nodal DOFs (the plate DOFs not tied to the shaft top); the shaft-top
    /// DOFs follow them, then θ_b.
    pub(super) fn free_dof_count(&self) -> usize {
        match &self.shaft {
            Some(s) => s.w.or(s.theta_x).unwrap_or(s.theta_y),
            None => self.base_dof(),
        }
    }

    /// Number of shaft-top DOFs (0 without a shaft): the rigid-plate DOF count.
    pub(super) fn shaft_top_dof_count(&self) -> usize {
        self.base_dof() - self.free_dof_count()
    }

    /// R: the free-DOF motion (rows) of a unit motion of each shaft-top DOF (columns, in DOF
    /// order w_s, θx_s, θy_s).
    fn rigid_rows(&self) -> Mat<f64> {
        let nf = self.free_dof_count();
        let mut r = Mat::<f64>::zeros(nf, self.shaft_top_dof_count());
        let Some(s) = &self.shaft else {
            return r;
        };
        let y_root = self
            .mesh
            .root_grids()
            .first()
            .map_or(0.0, |&g| self.mesh.grids()[g][1]);
        let column = |dof: usize| dof - nf;
        for g in (0..self.mesh.grid_count()).filter(|&g| !self.tied[g]) {
            let [x, y, _] = self.mesh.grids()[g];
            let [iw, ix, iy] = [0, 1, 2].map(|k| self.dof_map[3 * g + k].index[0]);
            if let Some(d) = s.w {
                r[(iw, column(d))] = 1.0;
            }
            if let Some(d) = s.theta_x {
                r[(iw, column(d))] = y - y_root;
                r[(ix, column(d))] = 1.0;
            }
            let d = column(s.theta_y);
            r[(iw, d)] = -(x - self.hinge_axis_x);
            r[(iy, d)] = 1.0;
        }
        r
    }

    /// The coordinates to solve in: rigid for a rigid plate, decoupled for a plate so stiff
    /// that the nodal K loses the springs (module docs), nodal otherwise.
    pub(super) fn pencil(&self) -> Pencil {
        if self.shaft.is_none() {
            return Pencil::Nodal;
        }
        if self.rigid {
            let (k, m) = self.transformed(true);
            return Pencil::Rigid { k, m };
        }
        if self.nodal_rounding_bound() > NODAL_ROUNDING_LIMIT {
            let (k, m) = self.transformed(false);
            return Pencil::Decoupled { k, m };
        }
        Pencil::Nodal
    }

    /// max over the shaft-top DOFs j of ε·(|r_j|ᵀ|K||r_j|)/k_j, r_j = T e_j the rigid motion
    /// of shaft-top DOF j and k_j its spring: the relative rounding bound of the spring
    /// energy as the nodal K holds it.
    fn nodal_rounding_bound(&self) -> f64 {
        let (nf, n) = (self.free_dof_count(), self.dof_count());
        let r = self.rigid_rows();
        let mut worst = 0.0_f64;
        for j in 0..self.shaft_top_dof_count() {
            let dof = nf + j;
            let mut v = vec![0.0; n];
            for (f, vf) in v.iter_mut().enumerate().take(nf) {
                *vf = r[(f, j)].abs();
            }
            v[dof] = 1.0;
            let mut energy = 0.0;
            for (a, &va) in v.iter().enumerate().filter(|(_, va)| **va != 0.0) {
                let row: f64 = (0..n).map(|b| self.stiffness[(a, b)].abs() * v[b]).sum();
                energy += va * row;
            }
            let spring: f64 = self
                .springs
                .iter()
                .filter(|&&(a, b, _)| a == dof && b == dof)
                .map(|&(_, _, k)| k)
                .sum();
            worst = worst.max(f64::EPSILON * energy / spring);
        }
        worst
    }

    /// Tᵀ y for a nodal `y` (n × c): the rows of the pencil's coordinates.
    fn t_transpose_times(&self, y: MatRef<'_, f64>, rigid: bool) -> Mat<f64> {
        let (nf, nst, n) = (
            self.free_dof_count(),
            self.shaft_top_dof_count(),
            self.dof_count(),
        );
        let r = self.rigid_rows();
        let offset = if rigid { nf } else { 0 };
        let mut out = Mat::<f64>::zeros(n - offset, y.ncols());
        for c in 0..y.ncols() {
            if !rigid {
                for f in 0..nf {
                    out[(f, c)] = y[(f, c)];
                }
            }
            for j in 0..nst {
                let mut acc = y[(nf + j, c)];
                for f in 0..nf {
                    acc += r[(f, j)] * y[(f, c)];
                }
                out[(nf + j - offset, c)] = acc;
            }
            out[(n - 1 - offset, c)] = y[(n - 1, c)];
        }
        out
    }

    /// (K', M') of the rigid (`rigid`) or decoupled coordinates (module docs).
    fn transformed(&self, rigid: bool) -> (Mat<f64>, Mat<f64>) {
        let nf = self.free_dof_count();
        let offset = if rigid { nf } else { 0 };
        let tm = self.t_transpose_times(self.mass.as_ref(), rigid);
        let mt = tm.transpose().to_owned();
        let m_raw = self.t_transpose_times(mt.as_ref(), rigid);
        let np = m_raw.nrows();
        let m = Mat::from_fn(np, np, |i, j| 0.5 * (m_raw[(i, j)] + m_raw[(j, i)]));
        let mut k = Mat::<f64>::zeros(np, np);
        if !rigid {
            k.as_mut()
                .submatrix_mut(0, 0, nf, nf)
                .copy_from(self.stiffness.as_ref().submatrix(0, 0, nf, nf));
        }
        for &(i, j, value) in &self.springs {
            k[(i - offset, j - offset)] += value;
        }
        (k, m)
    }

    /// (K, M) of `pencil` over its coordinates, θ_b last.
    pub(super) fn pencil_matrices<'a>(
        &'a self,
        pencil: &'a Pencil,
    ) -> (MatRef<'a, f64>, MatRef<'a, f64>) {
        match pencil {
            Pencil::Nodal => (self.stiffness.as_ref(), self.mass.as_ref()),
            Pencil::Decoupled { k, m } | Pencil::Rigid { k, m } => (k.as_ref(), m.as_ref()),
        }
    }

    /// The hinge mode φ_c in the coordinates of `pencil` (θy_s = θ_b = 1, u = 0).
    pub(super) fn hinge_mode_in(&self, pencil: &Pencil) -> Vec<f64> {
        match (pencil, &self.shaft) {
            (Pencil::Nodal, _) | (_, None) => self.hinge_mode(),
            (Pencil::Decoupled { k, .. } | Pencil::Rigid { k, .. }, Some(s)) => {
                let offset = self.dof_count() - k.nrows();
                let mut q = vec![0.0; k.nrows()];
                q[s.theta_y - offset] = 1.0;
                q[k.nrows() - 1] = 1.0;
                q
            }
        }
    }

    /// The nodal independent-DOF vector q = T q' of a vector `q` in the coordinates of
    /// `pencil`.
    pub(super) fn to_nodal(&self, pencil: &Pencil, q: &[f64]) -> Vec<f64> {
        let rigid = match pencil {
            Pencil::Nodal => return q.to_vec(),
            Pencil::Decoupled { .. } => false,
            Pencil::Rigid { .. } => true,
        };
        let (nf, nst, n) = (
            self.free_dof_count(),
            self.shaft_top_dof_count(),
            self.dof_count(),
        );
        let offset = if rigid { nf } else { 0 };
        let mut out = vec![0.0; n];
        if !rigid {
            out[..nf].copy_from_slice(&q[..nf]);
        }
        let r = self.rigid_rows();
        for j in 0..nst {
            let s = q[nf + j - offset];
            out[nf + j] = s;
            for (f, o) in out.iter_mut().enumerate().take(nf) {
                *o += r[(f, j)] * s;
            }
        }
        out[n - 1] = q[n - 1 - offset];
        out
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::{Material, MeshSpec, Planform, RootAttachment, Shaft, Thickness};

    /// The reference fin of fixtures/reference-fin.toml with Young's modulus `e` [Pa].
    pub(in crate::structure) fn reference_fin(e: f64, rigid: bool) -> FinStructure {
        let planform = Planform {
            root_chord: 0.20,
            tip_chord: 0.10,
            span: 0.1422845,
            le_sweep: 30f64.to_radians(),
        };
        let material = Material {
            youngs_modulus: e,
            poisson: 0.30,
            density: 1600.0,
            rigid,
        };
        let shaft = Shaft {
            torsional_stiffness: 187.7094,
            bending_stiffness: Some(2.0e4),
            translational_stiffness: Some(1.0e7),
            inertia: 1.0e-5,
            attachment: RootAttachment::WholeRootChord,
        };
        FinStructure::new(
            planform,
            material,
            Thickness::Uniform(2.128384e-3),
            MeshSpec::default(),
            Some(shaft),
            &[],
            0.07,
        )
        .unwrap()
    }

    /// The reference fin stays in the nodal DOFs (its results are unchanged, bit for bit);
    /// E × 10¹⁰ needs the decoupled coordinates, a rigid plate the rigid ones.
    #[test]
    fn coordinates_are_chosen_by_the_rounding_bound() {
        let nominal = reference_fin(55e9, false);
        let bound = nominal.nodal_rounding_bound();
        assert!(bound < 1e-10 && bound > 1e-12, "{bound:e}");
        assert!(matches!(nominal.pencil(), Pencil::Nodal));
        let stiff = reference_fin(55e19, false);
        assert!(stiff.nodal_rounding_bound() > 0.1);
        assert!(matches!(stiff.pencil(), Pencil::Decoupled { .. }));
        assert!(matches!(
            reference_fin(55e9, true).pencil(),
            Pencil::Rigid { .. }
        ));
    }

    /// T maps the hinge mode of the transformed coordinates onto the nodal hinge mode, and
    /// K' = Tᵀ K T (computed directly, coupling kept) agrees with the block-diagonal K'
    /// at a nominal modulus, where rounding is harmless.
    #[test]
    fn transformation_is_a_congruence_with_zero_plate_coupling() {
        let fin = reference_fin(55e9, false);
        let (k, m) = fin.transformed(false);
        let pencil = Pencil::Decoupled { k: k.clone(), m };
        assert_eq!(
            fin.to_nodal(&pencil, &fin.hinge_mode_in(&pencil)),
            fin.hinge_mode()
        );
        let tk = fin.t_transpose_times(fin.stiffness.as_ref(), false);
        let ktk = fin.t_transpose_times(tk.transpose(), false);
        let scale = asefin_core::linalg::max_abs(k.as_ref());
        let n = k.nrows();
        for i in 0..n {
            for j in 0..n {
                assert!(
                    (ktk[(i, j)] - k[(i, j)]).abs() < 1e-9 * scale,
                    "({i}, {j}): {} vs {}",
                    ktk[(i, j)],
                    k[(i, j)]
                );
            }
        }
    }
}
