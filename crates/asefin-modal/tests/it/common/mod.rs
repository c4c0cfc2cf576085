//! Shared fixtures of the validation tests, also linked into the crate's examples and
//! benchmark (`#[path]`): the reference fin's planform, material and build, the square plate,
//! exact integrals over the trapezoid and a rectangle plate assembled from element matrices.
#![allow(dead_code)]

use asefin_modal::{
    EigenSolver, FinStructure, MassMatrix, Material, Mesh, MeshSpec, Planform, PointMass,
    ProfileKind, ProfiledFin, RootAttachment, SectionProfile, Shaft, Thickness,
};

/// The reference fin's trapezoid (fixtures/reference-fin.toml): c_r = 0.20 m, c_t = 0.10 m, b = 0.15 m, Λ = 30°.
pub fn reference_planform() -> Planform {
    Planform {
        root_chord: 0.20,
        tip_chord: 0.10,
        span: 0.15,
        le_sweep: 30f64.to_radians(),
    }
}

/// Aluminium.
pub fn aluminium() -> Material {
    Material {
        youngs_modulus: 71.7e9,
        poisson: 0.33,
        density: 2810.0,
        rigid: false,
    }
}

/// Plate thickness of the reference-like fin \[m\] (6 mm).
pub const REFERENCE_THICKNESS: f64 = 0.006;
/// Hinge axis of the reference-like fin, x aft of the root leading edge \[m\].
pub const REFERENCE_HINGE_X: f64 = 0.08;

/// The reference-like fin: [`reference_planform`] of [`aluminium`], hinge axis at
/// [`REFERENCE_HINGE_X`], of `thickness` on `mesh`, with `shaft` (`None`: clamped root) and
/// `point_masses`.
#[allow(clippy::unwrap_used)]
pub fn reference_like_fin(
    thickness: Thickness,
    mesh: MeshSpec,
    shaft: Option<Shaft>,
    point_masses: &[PointMass],
) -> FinStructure {
    FinStructure::new(
        reference_planform(),
        aluminium(),
        thickness,
        mesh,
        shaft,
        point_masses,
        REFERENCE_HINGE_X,
    )
    .unwrap()
}

/// The shaft of the reference-like fin's examples: `torsional_stiffness` K_θ and
/// `bending_stiffness` K_φ \[N·m/rad\], inertia 1e-5 kg·m², no translational spring, attached
/// around the hinge over 0.06 m.
pub fn reference_shaft(torsional_stiffness: f64, bending_stiffness: f64) -> Shaft {
    Shaft {
        torsional_stiffness,
        bending_stiffness: Some(bending_stiffness),
        translational_stiffness: None,
        inertia: 1e-5,
        attachment: RootAttachment::AroundHinge { length: 0.06 },
    }
}

/// The reference-like fin of [`REFERENCE_THICKNESS`] on `mesh`, on
/// [`reference_shaft`]`(torsional_stiffness, bending_stiffness)` \[N·m/rad\].
pub fn reference_fin_on_shaft(
    mesh: MeshSpec,
    torsional_stiffness: f64,
    bending_stiffness: f64,
) -> FinStructure {
    reference_like_fin(
        Thickness::Uniform(REFERENCE_THICKNESS),
        mesh,
        Some(reference_shaft(torsional_stiffness, bending_stiffness)),
        &[],
    )
}

/// The double-wedge profile on the reference planform: thickness ratio 0.04 at the root to
/// 0.03 at the tip.
#[allow(clippy::unwrap_used)]
pub fn double_wedge_profile() -> ProfiledFin {
    ProfiledFin::new(
        reference_planform(),
        SectionProfile::new(ProfileKind::DoubleWedge, 0.04, 0.03),
    )
    .unwrap()
}

/// Each element's thickness at its centroid (the mean of its four corners) \[m\], of the
/// thickness field `thickness(x, y)` \[m\].
pub fn centroid_thickness(mesh: &Mesh, thickness: impl Fn(f64, f64) -> f64) -> Vec<f64> {
    (0..mesh.element_count())
        .map(|e| {
            let g = mesh.elements()[e].map(|n| mesh.grids()[n]);
            let x = g.iter().map(|p| p[0]).sum::<f64>() / 4.0;
            let y = g.iter().map(|p| p[1]).sum::<f64>() / 4.0;
            thickness(x, y)
        })
        .collect()
}

/// Gauss–Legendre 5-point nodes/weights on [−1, 1].
pub const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// ∫∫ (x − x_h)² dA over the trapezoid, integrating the chordwise cube analytically and the
/// spanwise polynomial (degree 3 in y) with 5-point Gauss–Legendre: exact, independent of
/// the finite-element mesh.
pub fn trapezoid_second_moment(p: &Planform, x_h: f64) -> f64 {
    GL5.iter()
        .map(|&(s, w)| {
            let y = 0.5 * p.span * (s + 1.0);
            let x0 = y * p.le_sweep.tan();
            let x1 = x0 + p.root_chord + (p.tip_chord - p.root_chord) * y / p.span;
            0.5 * p.span * w * ((x1 - x_h).powi(3) - (x0 - x_h).powi(3)) / 3.0
        })
        .sum()
}

/// ∫∫ f(x, y) dA over the trapezoid (x from the root leading edge, y from the root) by 5 × 5
/// Gauss–Legendre on the map (ξ, η) → (x0(y) + chord(y)·ξ, y): exact for f a polynomial of
/// degree ≤ 8, independent of the finite-element mesh.
pub fn trapezoid_integral(p: &Planform, f: impl Fn(f64, f64) -> f64) -> f64 {
    let mut sum = 0.0;
    for &(s, ws) in &GL5 {
        let y = 0.5 * p.span * (s + 1.0);
        let x0 = y * p.le_sweep.tan();
        let chord = p.root_chord + (p.tip_chord - p.root_chord) * y / p.span;
        for &(r, wr) in &GL5 {
            let x = x0 + 0.5 * chord * (r + 1.0);
            sum += 0.25 * p.span * chord * ws * wr * f(x, y);
        }
    }
    sum
}

/// Stiffness and mass of a rectangular a × b plate \[m\] on an nx × ny grid of MITC4 elements
/// of one `section`, assembled here from the element matrices (independent of the fin's
/// assembly): DOFs (w, θx, θy) per node, node (i, j) at (i a/nx, j b/ny) numbered i + (nx+1) j,
/// with the DOFs for which `fixed(node_i, node_j, dof)` is true removed.
pub fn rectangle_plate(
    a: f64,
    b: f64,
    (nx, ny): (usize, usize),
    section: &asefin_modal::plate::PlateSection,
    fixed: impl Fn(usize, usize, usize) -> bool,
) -> (asefin_core::Mat<f64>, asefin_core::Mat<f64>) {
    use asefin_modal::plate::{mitc4_mass, mitc4_stiffness};
    let node = |i: usize, j: usize| i + (nx + 1) * j;
    let nnode = (nx + 1) * (ny + 1);
    let mut index = vec![usize::MAX; 3 * nnode];
    let mut n = 0;
    for j in 0..=ny {
        for i in 0..=nx {
            for d in 0..3 {
                if !fixed(i, j, d) {
                    index[3 * node(i, j) + d] = n;
                    n += 1;
                }
            }
        }
    }
    let (hx, hy) = (a / nx as f64, b / ny as f64);
    let xy = [[0.0, 0.0], [hx, 0.0], [hx, hy], [0.0, hy]];
    let ke = mitc4_stiffness(&xy, section);
    let me = mitc4_mass(&xy, section);
    let mut k = asefin_core::Mat::<f64>::zeros(n, n);
    let mut m = asefin_core::Mat::<f64>::zeros(n, n);
    for j in 0..ny {
        for i in 0..nx {
            let corners = [
                node(i, j),
                node(i + 1, j),
                node(i + 1, j + 1),
                node(i, j + 1),
            ];
            for r in 0..12 {
                let gr = index[3 * corners[r / 3] + r % 3];
                if gr == usize::MAX {
                    continue;
                }
                for c in 0..12 {
                    let gc = index[3 * corners[c / 3] + c % 3];
                    if gc != usize::MAX {
                        k[(gr, gc)] += ke[(r, c)];
                        m[(gr, gc)] += me[(r, c)];
                    }
                }
            }
        }
    }
    (k, m)
}

// The clamped square plate of the plate tests (lumped mass, triangles): side 0.5 m, t/a = 0.01.

/// λ = ω a² √(ρ t / D) of the cantilever square plate (one edge clamped, three free), modes
/// 1–5, ν = 0.3: the converged Rayleigh–Ritz values, which the Legendre-polynomial Ritz solution
/// of `laminated_cantilever.rs` reproduces (16 × 16 terms, within 3e-4;
/// `ritz_reproduces_the_converged_isotropic_cantilever`).
/// Leissa's *Vibration of Plates* (NASA SP-160, 1969) quotes 3.492, 8.525, 21.43, 27.33, 31.11
/// for this plate, from Barton's (1951) few-term beam-function Ritz solution: upper bounds
/// 0.2–0.7 % above the converged values.
pub const CANTILEVER_SQUARE_LAMBDA: [f64; 5] = [3.471, 8.506, 21.28, 27.20, 30.96];

/// Side of the square \[m\].
pub const SQUARE_SIDE: f64 = 0.5;
/// Plate thickness \[m\] (t/a = 0.01).
pub const SQUARE_THICKNESS: f64 = 0.005;

/// The square plate's material (aluminium-like, ν = 0.3).
pub fn square_material() -> Material {
    Material {
        youngs_modulus: 70e9,
        poisson: 0.3,
        density: 2700.0,
        rigid: false,
    }
}

/// The square planform of side `side` \[m\], root edge at y = 0.
pub fn square_planform(side: f64) -> Planform {
    Planform {
        root_chord: side,
        tip_chord: side,
        span: side,
        le_sweep: 0.0,
    }
}

/// λ = ω a² √(ρ t / D) of modes 1–5 of the square plate of side a = `side` \[m\] of
/// [`square_material`], thickness `t` \[m\], on an n × n mesh, clamped at its root edge (no
/// shaft; hinge line at `hinge_x` \[m\]).
#[allow(clippy::unwrap_used)]
pub fn square_cantilever_lambdas(side: f64, t: f64, n: usize, hinge_x: f64) -> Vec<f64> {
    let material = square_material();
    let fin = FinStructure::new(
        square_planform(side),
        material,
        Thickness::Uniform(t),
        MeshSpec {
            chordwise: n,
            spanwise: n,
        },
        None,
        &[],
        hinge_x,
    )
    .unwrap();
    let scale = side * side * (material.density * t / material.bending_rigidity(t)).sqrt();
    let (omega2, _) = fin.elastic_modes(5).unwrap();
    omega2.iter().map(|w2| w2.sqrt() * scale).collect()
}

/// The structured n × n mesh of the square, root edge at y = 0.
#[allow(clippy::unwrap_used)]
pub fn square_mesh(n: usize) -> Mesh {
    Mesh::trapezoid(
        &square_planform(SQUARE_SIDE),
        MeshSpec {
            chordwise: n,
            spanwise: n,
        },
    )
    .unwrap()
}

/// The plate on `mesh`, clamped at its root edge (no shaft), with the element mass `mass`.
#[allow(clippy::unwrap_used)]
pub fn cantilever(mesh: Mesh, mass: MassMatrix) -> FinStructure {
    FinStructure::from_mesh_with_mass(
        mesh,
        square_material(),
        &Thickness::Uniform(SQUARE_THICKNESS),
        None,
        &[],
        0.3 * SQUARE_SIDE,
        mass,
    )
    .unwrap()
}

/// λ of the lowest `count` elastic modes of `fin` by `solver`.
#[allow(clippy::unwrap_used)]
pub fn square_lambdas(fin: &FinStructure, count: usize, solver: EigenSolver) -> Vec<f64> {
    let m = square_material();
    let scale = SQUARE_SIDE
        * SQUARE_SIDE
        * (m.density * SQUARE_THICKNESS / m.bending_rigidity(SQUARE_THICKNESS)).sqrt();
    let (omega2, _) = fin.elastic_modes_with(count, solver).unwrap();
    omega2.iter().map(|w2| w2.sqrt() * scale).collect()
}

/// An aluminium bar section of the beam tests: A = 3 cm², I1 = 2e-8 m⁴, I2 = 5e-8 m⁴,
/// J = 4e-8 m⁴.
pub fn bar_section() -> asefin_modal::beam::BeamSection {
    asefin_modal::beam::BeamSection {
        area: 3e-4,
        i1: 2e-8,
        i2: 5e-8,
        torsion_constant: 4e-8,
        youngs_modulus: 70e9,
        shear_modulus: 26e9,
        density: 2700.0,
        ..Default::default()
    }
}
