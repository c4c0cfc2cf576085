//! The plate of a fin deck: CQUAD4 and CTRIA3 elements and their PSHELL/MAT1 or PCOMP/MAT8 law,
//! the thickness, the mass option (PARAM,COUPMASS, PARAM,WTMASS) and the CONM2 point masses.
//! A CTRIA3 becomes asefin's MITC4 element with its last edge collapsed (corners
//! `[g1, g2, g3, g3]`, `asefin_modal::Mesh::general`); the elements are taken in element-id
//! order, quadrilaterals and triangles together.

use super::Context;
use crate::bulk::{Mat1, Pcomp, Pshell};
use crate::error::Result;
use asefin_modal::{Lamina, Laminate, MassMatrix, Material, PlateLaw, Ply, PointMass, Thickness};
use std::collections::{BTreeMap, BTreeSet};

/// The plate elements with their law.
pub(crate) struct Plate {
    /// Plate grid ids, increasing (asefin grid i + 1 = `grid_ids[i]`).
    pub grid_ids: Vec<i64>,
    /// CQUAD4 and CTRIA3 ids, increasing.
    pub element_ids: Vec<i64>,
    /// Corners (deck grid ids) of each element (a triangle's third corner repeated).
    pub elements: Vec<[i64; 4]>,
    /// The plate law.
    pub law: PlateLaw,
    /// The thickness.
    pub thickness: Thickness,
    /// The element mass: lumped (Nastran's default) or consistent (PARAM,COUPMASS,1).
    pub mass: MassMatrix,
    /// GE of the plates' bending MAT1 when every PSHELL has the same (`None` for PCOMP plates
    /// or GE values that differ).
    pub structural_damping: Option<f64>,
    /// Each element's PSHELL bending ratio 12I/T³ and shear ratio TS/T (1 and 5/6 for a PCOMP),
    /// with the PSHELL card: the general structure takes them, the fin builder only the solid
    /// plate ([`Plate::check_solid`]).
    pub section_ratios: Vec<(f64, f64, Option<crate::cards::Card>)>,
}

impl Plate {
    /// `Ok` when every element is a solid plate (12I/T³ = 1, TS/T = 5/6), as asefin's fin
    /// plate takes it.
    ///
    /// # Errors
    /// [`NastranError::Card`] naming the first PSHELL with another ratio.
    pub(crate) fn check_solid(&self) -> Result<()> {
        for (bending, shear, card) in &self.section_ratios {
            let Some(card) = card else { continue };
            if *bending != 1.0 {
                return Err(crate::bulk::card_error(
                    card,
                    format!(
                        "12I/T^3 = {bending}: asefin's fin plate is solid (1.0); a general structure (`asefin modes <deck>.bdf`) takes it"
                    ),
                ));
            }
            if (shear - 5.0 / 6.0).abs() > 1e-6 {
                return Err(crate::bulk::card_error(
                    card,
                    format!(
                        "TS/T = {shear}: asefin's fin plate takes the shear correction 5/6; a general structure (`asefin modes <deck>.bdf`) takes it"
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// The fields of a CQUAD4 or CTRIA3 the plate reads.
struct ShellCard<'a> {
    id: i64,
    pid: i64,
    grids: [i64; 4],
    theta: &'a str,
    zoffs: f64,
    corner_thickness: &'a [Option<f64>],
    card: &'a crate::cards::Card,
    /// A CTRIA3 (grids `[g1, g2, g3, g3]`).
    triangle: bool,
}

/// Builds the plate (module docs).
pub(super) fn plate(ctx: &Context<'_>, notes: &mut Vec<String>) -> Result<Plate> {
    let b = ctx.bulk;
    if b.quads.is_empty() && b.trias.is_empty() {
        return Err(ctx.absent("CQUAD4", "a fin deck needs CQUAD4 or CTRIA3 plate elements"));
    }
    if let Some(t) = b.trias.values().find(|t| b.quads.contains_key(&t.id)) {
        return Err(ctx.at(&t.card, "a CQUAD4 has the same element id"));
    }
    // Quadrilaterals and triangles in element-id order, each with the fields the plate reads.
    let mut cards: Vec<ShellCard<'_>> = b
        .quads
        .values()
        .map(|q| ShellCard {
            id: q.id,
            pid: q.pid,
            grids: q.grids,
            theta: &q.theta,
            zoffs: q.zoffs,
            corner_thickness: &q.corner_thickness,
            card: &q.card,
            triangle: false,
        })
        .chain(b.trias.values().map(|t| ShellCard {
            id: t.id,
            pid: t.pid,
            grids: [t.grids[0], t.grids[1], t.grids[2], t.grids[2]],
            theta: &t.theta,
            zoffs: t.zoffs,
            corner_thickness: &t.corner_thickness,
            card: &t.card,
            triangle: true,
        }))
        .collect();
    cards.sort_by_key(|c| c.id);
    let mass = match b
        .params
        .get("COUPMASS")
        .map(|v| crate::cards::parse_real(v))
    {
        Some(Some(v)) if v > 0.0 => MassMatrix::Consistent,
        Some(None) => {
            return Err(ctx.absent(
                "PARAM COUPMASS",
                "the value is not a number (1 for coupled mass, -1 or absent for lumped)",
            ));
        }
        _ if ctx.options.consistent_mass => {
            notes.push(
                "the deck asks for Nastran's lumped mass (no PARAM,COUPMASS,1); asefin uses its consistent MITC4 mass (consistent_mass = true)".into(),
            );
            MassMatrix::Consistent
        }
        _ => {
            notes.push(
                "lumped plate mass (no PARAM,COUPMASS,1, Nastran's default): translational mass at the grids, the plate rotations massless".into(),
            );
            MassMatrix::Lumped
        }
    };
    let wtmass = ctx.wtmass()?;
    let mut grid_set = BTreeSet::new();
    let mut elements = Vec::new();
    let mut thickness = Vec::new();
    let mut section_ratios = Vec::new();
    let mut laws: Vec<(i64, PlateLaw)> = Vec::new();
    let mut damping = BTreeSet::new();
    for q in &cards {
        if q.zoffs != 0.0 {
            return Err(ctx.at(
                q.card,
                "ZOFFS offsets are not supported (asefin's plate lies in its mid-plane)",
            ));
        }
        let distinct = if q.triangle { 3 } else { 4 };
        if (0..distinct).any(|i| (i + 1..distinct).any(|j| q.grids[i] == q.grids[j])) {
            return Err(ctx.at(q.card, "a corner grid is repeated (a triangle is a CTRIA3)"));
        }
        for g in q.grids {
            if !b.grids.contains_key(&g) {
                return Err(ctx.at(q.card, format!("grid {g} is not in the deck")));
            }
            grid_set.insert(g);
        }
        let (law, t) = if let Some(p) = b.pshells.get(&q.pid) {
            let (law, t, ge) = pshell_law(ctx, p, wtmass, notes)?;
            damping.insert(ge.to_bits());
            section_ratios.push((p.bending_ratio, p.shear_ratio, Some(p.card.clone())));
            (law, t)
        } else if let Some(p) = b.pcomps.get(&q.pid) {
            if q.theta.trim() != "0" {
                return Err(ctx.at(
                    q.card,
                    format!("a PCOMP element's material axis must be given as MCID = 0 (basic x, asefin's fin x) in field {}", if q.triangle { 7 } else { 8 }),
                ));
            }
            section_ratios.push((1.0, 5.0 / 6.0, None));
            pcomp_law(ctx, p, wtmass, notes)?
        } else {
            return Err(ctx.at(
                q.card,
                format!("property {} is not a PSHELL or PCOMP of the deck", q.pid),
            ));
        };
        if let Some(tc) = q.corner_thickness.iter().flatten().find(|&&tc| tc != t) {
            return Err(ctx.at(q.card, format!("corner thickness {tc} differs from the property's {t}: asefin's plate elements have one thickness")));
        }
        match laws.first() {
            None => laws.push((q.pid, law)),
            Some((pid, first)) if *first != law => {
                return Err(ctx.at(q.card, format!("property {} makes a plate of another material than property {pid}: asefin's fin is one plate law (thickness may vary)", q.pid)));
            }
            Some(_) => {}
        }
        elements.push(q.grids);
        thickness.push(t);
    }
    let law = laws.remove(0).1;
    let uniform = thickness.iter().all(|&t| t == thickness[0]);
    let thickness = match (&law, uniform) {
        (_, true) => Thickness::Uniform(thickness[0]),
        (PlateLaw::Laminate(_), false) => {
            return Err(ctx.absent(
                "PCOMP",
                "one laminate for the whole fin: asefin does not vary a laminate over the plate",
            ));
        }
        (_, false) => Thickness::PerElement(thickness),
    };
    Ok(Plate {
        grid_ids: grid_set.into_iter().collect(),
        element_ids: cards.iter().map(|c| c.id).collect(),
        elements,
        law,
        thickness,
        mass,
        structural_damping: match damping.len() {
            1 => damping.first().map(|&g| f64::from_bits(g)),
            _ => None,
        },
        section_ratios,
    })
}

/// The isotropic plate of a PSHELL with its MAT1s, its thickness and the bending material's
/// structural damping GE. Bending and transverse shear come from MID2 (MID3 must give the same
/// G, or be blank: noted), the mass from the membrane material MID1 (Nastran's structural mass
/// uses the membrane material and thickness; MID2 when MID1 is blank); the membrane stiffness
/// of MID1 does not act on asefin's flat plate.
fn pshell_law(
    ctx: &Context<'_>,
    p: &Pshell,
    wtmass: f64,
    notes: &mut Vec<String>,
) -> Result<(PlateLaw, f64, f64)> {
    let mut note = |n: String| {
        if !notes.contains(&n) {
            notes.push(n);
        }
    };
    let Some(mid2) = p.mid2 else {
        return Err(ctx.at(
            &p.card,
            "MID2 is blank (a membrane): asefin's fin is a bending plate",
        ));
    };
    let mat1 = |mid: i64, field: &str| {
        ctx.bulk.mat1s.get(&mid).ok_or_else(|| {
            ctx.at(
                &p.card,
                format!("{field}: material {mid} is not a MAT1 of the deck (a MAT8 takes a PCOMP)"),
            )
        })
    };
    let bending = isotropic(ctx, mat1(mid2, "MID2")?, wtmass)?;
    let g2 = bending.youngs_modulus / (2.0 * (1.0 + bending.poisson));
    let density = match p.mid1 {
        Some(m1) if m1 != mid2 => {
            let membrane = isotropic(ctx, mat1(m1, "MID1")?, wtmass)?;
            note(format!(
                "PSHELL {}: MID1 = {m1} differs from MID2 = {mid2}: bending and shear from MAT1 {mid2}, mass from MAT1 {m1}'s RHO (Nastran's structural mass is the membrane material's); the membrane stiffness does not act on asefin's flat plate",
                p.id
            ));
            membrane.density
        }
        _ => bending.density,
    };
    match p.mid3 {
        None => note(format!(
            "PSHELL {}: MID3 is blank (Nastran's plate is then rigid in transverse shear); asefin's MITC4 keeps the shear of MID2 (G = {g2:.6e}, k = 5/6), a difference of order (t/L)^2",
            p.id
        )),
        Some(m3) if m3 != mid2 => {
            let shear = isotropic(ctx, mat1(m3, "MID3")?, wtmass)?;
            let g3 = shear.youngs_modulus / (2.0 * (1.0 + shear.poisson));
            if (g3 - g2).abs() > 1e-9 * g2 {
                return Err(ctx.at(&p.card, format!("MID3 = {m3} gives the transverse shear modulus G = {g3:.6e}, MID2 = {mid2} G = {g2:.6e}: asefin's plate takes its shear modulus from the bending material")));
            }
        }
        Some(_) => {}
    }
    if p.nsm != 0.0 {
        return Err(ctx.at(
            &p.card,
            "NSM is not supported: model the mass as CONM2 or in the density",
        ));
    }
    if !(p.t > 0.0 && p.t.is_finite()) {
        return Err(ctx.at(
            &p.card,
            format!("T = {}: expected a positive thickness", p.t),
        ));
    }
    let ge = ctx.bulk.mat1s.get(&mid2).map_or(0.0, |m| m.ge);
    Ok((
        PlateLaw::Isotropic(Material { density, ..bending }),
        p.t,
        ge,
    ))
}

/// E, ν, ρ of a MAT1 (the third of E, G, ν from the other two; all three must agree).
pub(super) fn isotropic(ctx: &Context<'_>, m: &Mat1, wtmass: f64) -> Result<Material> {
    let (e, nu) = match (m.e, m.g, m.nu) {
        (Some(e), g, Some(nu)) => {
            if let Some(g) = g {
                let want = e / (2.0 * (1.0 + nu));
                if (g - want).abs() > 1e-6 * want.abs() {
                    return Err(ctx.at(&m.card, format!("G = {g} differs from E/(2(1+NU)) = {want}: asefin's material is isotropic")));
                }
            }
            (e, nu)
        }
        (Some(e), Some(g), None) => (e, e / (2.0 * g) - 1.0),
        (None, Some(g), Some(nu)) => (2.0 * g * (1.0 + nu), nu),
        _ => return Err(ctx.at(&m.card, "needs two of E, G and NU")),
    };
    Ok(Material {
        youngs_modulus: e,
        poisson: nu,
        density: m.rho * wtmass,
        rigid: false,
    })
}

/// The laminate of a PCOMP of MAT8 plies, and its total thickness.
fn pcomp_law(
    ctx: &Context<'_>,
    p: &Pcomp,
    wtmass: f64,
    notes: &mut Vec<String>,
) -> Result<(PlateLaw, f64)> {
    if p.nsm != 0.0 {
        return Err(ctx.at(
            &p.card,
            "NSM is not supported: model the mass as CONM2 or in the density",
        ));
    }
    let mut plies: Vec<_> = p.plies.clone();
    match p.lam.as_str() {
        "" => {}
        "SYM" => {
            let mirror: Vec<_> = plies.iter().rev().copied().collect();
            plies.extend(mirror);
        }
        other => return Err(ctx.at(&p.card, format!("LAM = {other}: asefin takes blank or SYM"))),
    }
    let total: f64 = plies.iter().map(|q| q.t).sum();
    if let Some(z0) = p.z0
        && (z0 + 0.5 * total).abs() > 1e-9 * total
    {
        return Err(ctx.at(
            &p.card,
            format!(
                "Z0 = {z0}: asefin's laminate is centred (Z0 = -T/2 = {})",
                -0.5 * total
            ),
        ));
    }
    let mut laminae = BTreeMap::new();
    let mut out = Vec::new();
    for q in &plies {
        let m = ctx.bulk.mat8s.get(&q.mid).ok_or_else(|| {
            ctx.at(
                &p.card,
                format!("ply material {} is not a MAT8 of the deck", q.mid),
            )
        })?;
        if m.g1z.is_none() || m.g2z.is_none() {
            let n = format!(
                "MAT8 {}: G1Z/G2Z blank (Nastran's default: rigid in transverse shear); asefin takes G12 = {:.6e} for the blank ones, a difference of order (E1/G12)(t/L)^2",
                q.mid, m.g12
            );
            if !notes.contains(&n) {
                notes.push(n);
            }
        }
        let name = format!("mat8_{}", q.mid);
        laminae.insert(
            name.clone(),
            Lamina {
                e1: m.e1,
                e2: m.e2,
                g12: m.g12,
                nu12: m.nu12,
                g13: m.g1z,
                g23: m.g2z,
                density: m.rho * wtmass,
            },
        );
        out.push(Ply {
            lamina: name,
            thickness: q.t,
            angle_deg: q.theta_deg,
        });
    }
    let laminate = Laminate::new(laminae, out).map_err(|e| ctx.at(&p.card, e.to_string()))?;
    Ok((PlateLaw::Laminate(Box::new(laminate)), total))
}

/// The CONM2 masses at plate grids; one at a grid of `excluded` (the shaft top, the
/// transmission output) or elsewhere is refused.
pub(super) fn point_masses(
    ctx: &Context<'_>,
    index: &BTreeMap<i64, usize>,
    excluded: &[i64],
) -> Result<Vec<PointMass>> {
    let wtmass = ctx.wtmass()?;
    let mut out = Vec::new();
    for m in ctx.bulk.conm2s.values() {
        let Some(&i) = index.get(&m.grid) else {
            let why = if excluded.contains(&m.grid) {
                "the shaft top and the transmission output carry no mass in asefin (the shaft's inertia is [shaft] inertia)"
            } else {
                "asefin's point masses sit at plate grids"
            };
            return Err(ctx.at(&m.card, format!("grid {}: {why}", m.grid)));
        };
        if m.cid != 0 || m.offset != [0.0; 3] {
            return Err(ctx.at(
                &m.card,
                "CID and offsets are not supported: put the mass at its grid in the basic system",
            ));
        }
        let [i11, i21, i22, i31, i32, _i33] = m.inertia;
        if i21 != 0.0 || i31 != 0.0 || i32 != 0.0 {
            return Err(ctx.at(
                &m.card,
                "products of inertia I21, I31, I32 are not supported",
            ));
        }
        out.push(PointMass {
            grid: i + 1,
            mass: m.mass * wtmass,
            ixx: i11 * wtmass,
            iyy: i22 * wtmass,
        });
    }
    Ok(out)
}
