//! The hinge of a fin deck: the spring between the shaft top and the transmission output, the
//! shaft's bending and translational springs, the RBE2 that ties the root to the shaft top,
//! and the constraints (SPC/SPC1, GRID PS); or, without a hinge, the clamped root of a pure
//! flutter model (module docs of [`super`]).

use super::plate::Plate;
use super::{Context, HingeSource};
use crate::cards::Card;
use crate::error::Result;
use asefin_modal::{RootAttachment, Shaft, ShaftMatrices};
use std::collections::{BTreeMap, BTreeSet};

/// The hinge as asefin models it.
pub(super) struct Hinge {
    /// The shaft, `None` for a root tied to the transmission output or clamped.
    pub shaft: Option<Shaft>,
    /// Hinge axis x in the basic system.
    pub hinge_x: f64,
    /// How it was found.
    pub source: HingeSource,
    /// Root grids (deck ids), leading to trailing edge.
    pub root: Vec<i64>,
    /// The root grid with the smallest x (basic system).
    pub root_leading_edge: [f64; 3],
    /// Grids of the hinge that are not plate grids (shaft top, transmission output).
    pub excluded_grids: Vec<i64>,
    /// The spindle bars' coupling and mass beyond the shaft's springs (CBAR/PBAR).
    pub spindle: Option<ShaftMatrices>,
}

/// Components (digits 1–6) constrained at each grid by SPC, SPC1 and GRID PS.
fn constraints(ctx: &Context<'_>) -> BTreeMap<i64, BTreeSet<u8>> {
    let mut out: BTreeMap<i64, BTreeSet<u8>> = BTreeMap::new();
    let digits = |s: &str| -> Vec<u8> {
        s.bytes()
            .filter(|b| (b'1'..=b'6').contains(b))
            .map(|b| b - b'0')
            .collect()
    };
    for s in &ctx.bulk.spcs {
        for g in &s.grids {
            out.entry(*g).or_default().extend(digits(&s.components));
        }
    }
    for (id, g) in &ctx.bulk.grids {
        if !g.ps.is_empty() {
            out.entry(*id).or_default().extend(digits(&g.ps));
        }
    }
    out
}

fn has_all(set: Option<&BTreeSet<u8>>, comps: &[u8]) -> bool {
    set.is_some_and(|s| comps.iter().all(|c| s.contains(c)))
}

/// Finds the hinge (module docs of [`super`]).
pub(super) fn hinge(
    ctx: &Context<'_>,
    plate: &Plate,
    basic: &BTreeMap<i64, [f64; 3]>,
) -> Result<Hinge> {
    let b = ctx.bulk;
    let spc = constraints(ctx);
    let is_plate = |g: i64| plate.grid_ids.binary_search(&g).is_ok();
    let o = ctx.options;
    if o.hinge_spring.is_some() && o.hinge_grid.is_some() {
        return Err(ctx.option(
            "hinge_spring",
            "give hinge_spring (a spring to the transmission output) or hinge_grid (the root tied to it), not both",
        ));
    }
    if o.hinge_spring.is_none()
        && let Some(bar) = b.cbars.values().next()
    {
        return Err(ctx.at(
            &bar.card,
            "asefin takes a CBAR as the spindle between the shaft top and the transmission output: name the hinge spring (hinge_spring), which may be the bar itself",
        ));
    }
    let mut spindle = None;
    let (source, independent, shaft) = match (o.hinge_spring, o.hinge_grid) {
        (Some(e), _) => {
            let (s, out, kt, extra) = hinge_spring(ctx, e, &is_plate)?;
            let bars = super::spindle::spindle(ctx, s, out, basic, spc.get(&s), plate.mass)?;
            let added = bars
                .as_ref()
                .map_or([0.0; 3], |b| [b.torsion, b.plunge, b.roll]);
            spindle = bars.map(|b| b.extra);
            let shaft = shaft_springs(ctx, s, out, kt, extra, added, spc.get(&s))?;
            (
                HingeSource::Spring {
                    element: e,
                    shaft_top: s,
                    output: out,
                },
                Some(s),
                Some(shaft),
            )
        }
        (None, Some(g)) => {
            if !b.grids.contains_key(&g) || is_plate(g) {
                return Err(ctx.option(
                    "hinge_grid",
                    format!("GRID {g}: hinge_grid must be a grid of the deck outside the plate (the transmission output)"),
                ));
            }
            if let Some(c) = b
                .celas
                .values()
                .map(|c| &c.card)
                .chain(b.cbushes.values().map(|c| &c.card))
                .next()
            {
                return Err(ctx.at(
                    c,
                    "a spring in a deck whose root is tied to hinge_grid: name it as hinge_spring",
                ));
            }
            (HingeSource::Grid(g), Some(g), None)
        }
        (None, None) => {
            if let Some(c) = b
                .celas
                .values()
                .map(|c| &c.card)
                .chain(b.cbushes.values().map(|c| &c.card))
                .chain(b.rbe2s.values().map(|c| &c.card))
                .next()
            {
                return Err(ctx.at(
                    c,
                    "springs and rigid elements need the hinge: give hinge_spring or hinge_grid (a pure flutter model has a clamped root only)",
                ));
            }
            (HingeSource::None, None, None)
        }
    };
    if let Some(g) = independent
        && !basic.contains_key(&g)
    {
        return Err(ctx.absent(
            &format!("GRID {g}"),
            "the shaft top (the root tie's independent grid) is not a GRID of the deck",
        ));
    }
    let root: Vec<i64> = match independent {
        Some(gn) => {
            let mut root = BTreeSet::new();
            for r in b.rbe2s.values() {
                if r.gn != gn {
                    return Err(ctx.at(&r.card, format!("asefin takes one rigid tie, the root to grid {gn}: this RBE2's GN is {}", r.gn)));
                }
                if !"345".chars().all(|d| r.cm.contains(d)) {
                    return Err(ctx.at(
                        &r.card,
                        format!(
                            "CM = {}: the root tie must include components 3, 4 and 5",
                            r.cm
                        ),
                    ));
                }
                for g in &r.gm {
                    if !is_plate(*g) {
                        return Err(
                            ctx.at(&r.card, format!("dependent grid {g} is not a plate grid"))
                        );
                    }
                    root.insert(*g);
                }
            }
            if root.is_empty() {
                return Err(ctx.absent("RBE2", format!("no RBE2 ties the fin root to grid {gn}")));
            }
            for (g, comps) in &spc {
                if is_plate(*g) && comps.iter().any(|c| (3..=5).contains(c)) {
                    let card = b.spcs.iter().find(|s| s.grids.contains(g)).map(|s| &s.card);
                    let msg = format!(
                        "plate grid {g} is constrained in w, θx or θy: with a hinge the root is held by its tie only"
                    );
                    return Err(match card {
                        Some(c) => ctx.at(c, msg),
                        None => ctx.at(&b.grids[g].card, msg),
                    });
                }
            }
            root.into_iter().collect()
        }
        None => {
            let mut root = Vec::new();
            for g in &plate.grid_ids {
                let s = spc.get(g);
                if has_all(s, &[3, 4, 5]) {
                    root.push(*g);
                } else if s.is_some_and(|s| s.iter().any(|c| (3..=5).contains(c))) {
                    return Err(ctx.at(&b.grids[g].card, "constrained in some but not all of components 3, 4, 5: asefin clamps a root (all three) or nothing"));
                }
            }
            if root.is_empty() {
                return Err(ctx.absent(
                    "SPC1",
                    "no hinge (hinge_spring, hinge_grid) and no plate grid clamped in components 3, 4, 5: the fin has no root",
                ));
            }
            root
        }
    };
    let mut root = root;
    root.sort_by(|a, c| basic[a][0].total_cmp(&basic[c][0]));
    let y0 = basic[&root[0]][1];
    let scale = plate
        .grid_ids
        .iter()
        .map(|g| basic[g][0].abs().max(basic[g][1].abs()))
        .fold(1.0, f64::max);
    let tol = 1e-9 * scale;
    for g in root
        .iter()
        .chain(independent.iter().take(usize::from(shaft.is_some())))
    {
        if (basic[g][1] - y0).abs() > tol {
            return Err(ctx.at(&b.grids[g].card, format!("y = {} off the root plane y = {y0}: asefin's root grids and shaft top lie in one root plane", basic[g][1])));
        }
    }
    let hinge_x = match independent {
        Some(g) => basic[&g][0],
        None => basic[&root[0]][0],
    };
    let excluded_grids = match source {
        HingeSource::Spring {
            shaft_top, output, ..
        } => vec![shaft_top, output],
        HingeSource::Grid(g) => vec![g],
        HingeSource::None => Vec::new(),
    };
    Ok(Hinge {
        shaft,
        hinge_x,
        source,
        root_leading_edge: basic[&root[0]],
        root,
        excluded_grids,
        spindle,
    })
}

/// The hinge spring `e`: (shaft top S, transmission output B, torsional stiffness, the
/// extra bush stiffnesses (K3, K4) of a CBUSH).
fn hinge_spring(
    ctx: &Context<'_>,
    e: i64,
    is_plate: &dyn Fn(i64) -> bool,
) -> Result<(i64, i64, f64, [f64; 2])> {
    let b = ctx.bulk;
    let is_gn = |g: i64| b.rbe2s.values().any(|r| r.gn == g);
    let pick = |card: &Card, g1: i64, g2: i64| -> Result<(i64, i64)> {
        for g in [g1, g2] {
            if is_plate(g) {
                return Err(ctx.at(card, format!("grid {g} is a plate grid: the hinge spring joins the shaft top to the transmission output")));
            }
        }
        match (is_gn(g1), is_gn(g2)) {
            (true, false) => Ok((g1, g2)),
            (false, true) => Ok((g2, g1)),
            _ => Err(ctx.at(card, format!("exactly one of grids {g1}, {g2} must be the independent grid of the RBE2 tying the fin root (the shaft top)"))),
        }
    };
    if let Some(c) = b.celas.get(&e) {
        let (Some((g1, 5)), Some((g2, 5))) = (c.end1, c.end2) else {
            return Err(ctx.at(&c.card, "the hinge spring joins component 5 (rotation about y) of the shaft top and of the transmission output"));
        };
        let (s, out) = pick(&c.card, g1, g2)?;
        return Ok((s, out, spring_k(ctx, c)?, [0.0; 2]));
    }
    if let Some(bar) = b.cbars.get(&e) {
        // The bar's torsion is the hinge stiffness (added with its bending by `spindle`).
        let (s, out) = pick(&bar.card, bar.grids[0], bar.grids[1])?;
        return Ok((s, out, 0.0, [0.0; 2]));
    }
    if let Some(c) = b.cbushes.get(&e) {
        let Some(gb) = c.gb else {
            return Err(ctx.at(&c.card, "the hinge bush needs GB (the transmission output)"));
        };
        if c.cid != Some(0) {
            return Err(ctx.at(
                &c.card,
                "asefin takes a hinge bush in the basic system: CID = 0",
            ));
        }
        let p = b
            .pbushes
            .get(&c.pid)
            .ok_or_else(|| ctx.at(&c.card, format!("PBUSH {} is not in the deck", c.pid)))?;
        let (s, out) = pick(&c.card, c.ga, gb)?;
        return Ok((s, out, p.k[4], [p.k[2], p.k[3]]));
    }
    Err(ctx.option(
        "hinge_spring",
        format!("element {e} is not a CELAS1, CELAS2, CBUSH or CBAR of the deck"),
    ))
}

/// K of a CELAS1 (its PELAS) or CELAS2.
fn spring_k(ctx: &Context<'_>, c: &crate::bulk::Celas) -> Result<f64> {
    match (c.k, c.pid) {
        (Some(k), _) => Ok(k),
        (None, Some(pid)) => ctx
            .bulk
            .pelas
            .get(&pid)
            .map(|p| p.k)
            .ok_or_else(|| ctx.at(&c.card, format!("PELAS {pid} is not in the deck"))),
        (None, None) => Err(ctx.at(&c.card, "no stiffness")),
    }
}

/// The shaft: torsion `kt`, bending (component 4) and translation (component 3) of the shaft
/// top `s` from its other springs or its constraints, plus the spindle bars' torsion, plunge
/// and roll stiffnesses `bars`.
fn shaft_springs(
    ctx: &Context<'_>,
    s: i64,
    out: i64,
    kt: f64,
    bush: [f64; 2],
    bars: [f64; 3],
    spc: Option<&BTreeSet<u8>>,
) -> Result<Shaft> {
    let b = ctx.bulk;
    let kt = kt + bars[0];
    let mut k3 = bush[0] + bars[1];
    let mut k4 = bush[1] + bars[2];
    let hinge = ctx.options.hinge_spring;
    for c in b.celas.values().filter(|c| Some(c.id) != hinge) {
        let at_s = [c.end1, c.end2]
            .into_iter()
            .flatten()
            .find(|&(g, _)| g == s);
        let other = [c.end1, c.end2]
            .into_iter()
            .flatten()
            .find(|&(g, _)| g != s);
        let Some((_, comp)) = at_s else {
            return Err(ctx.at(
                &c.card,
                format!("asefin's fin takes springs at the shaft top (grid {s}) only"),
            ));
        };
        if other.is_some_and(|(g, _)| g != out) {
            return Err(ctx.at(&c.card, format!("a shaft spring goes from grid {s} to ground or to the transmission output {out}")));
        }
        match comp {
            3 => k3 += spring_k(ctx, c)?,
            4 => k4 += spring_k(ctx, c)?,
            _ => return Err(ctx.at(&c.card, format!("component {comp}: the shaft top's springs are 3 (plunge), 4 (roll) and the hinge spring"))),
        }
    }
    if let Some(c) = b.cbushes.values().find(|c| Some(c.id) != hinge) {
        return Err(ctx.at(&c.card, "asefin's fin takes one bush, the hinge spring"));
    }
    let stiffness = |comp: u8, k: f64, key: &str| -> Result<Option<f64>> {
        if spc.is_some_and(|c| c.contains(&comp)) {
            return Ok(None);
        }
        if k > 0.0 {
            return Ok(Some(k));
        }
        Err(ctx.absent(
            &format!("GRID {s}"),
            format!(
                "the shaft top is free in component {comp} ({key}): give it a spring or an SPC"
            ),
        ))
    };
    if spc.is_some_and(|c| c.contains(&5)) {
        return Err(ctx.absent(
            &format!("GRID {s}"),
            "the shaft top is constrained in component 5: the hinge must turn",
        ));
    }
    Ok(Shaft {
        torsional_stiffness: kt,
        bending_stiffness: stiffness(4, k4, "roll")?,
        translational_stiffness: stiffness(3, k3, "plunge")?,
        inertia: shaft_inertia(ctx, s, out)?,
        attachment: RootAttachment::WholeRootChord,
    })
}

/// The shaft inertia: the model file's `shaft_inertia`, or the CMASS2 cards on component 5 of
/// the shaft top `s` and the transmission output `out` when they form asefin's consistent
/// torsion-rod mass J·[[1/3, 1/6], [1/6, 1/3]] (what `asefin export nastran` writes).
fn shaft_inertia(ctx: &Context<'_>, s: i64, out: i64) -> Result<f64> {
    let b = ctx.bulk;
    let Some(first) = b.cmass2s.values().next() else {
        return Ok(ctx.options.shaft_inertia);
    };
    // (s,5) is index 0, (out,5) index 1.
    let mut m = [[0.0f64; 2]; 2];
    for c in b.cmass2s.values() {
        let index = |end: Option<(i64, u8)>| -> Result<Option<usize>> {
            match end {
                None => Ok(None),
                Some((g, 5)) if g == s => Ok(Some(0)),
                Some((g, 5)) if g == out => Ok(Some(1)),
                Some((g, comp)) => Err(ctx.at(&c.card, format!("grid {g} component {comp}: asefin takes scalar masses only as the shaft inertia, on component 5 of the shaft top {s} and the transmission output {out}"))),
            }
        };
        match (index(c.end1)?, index(c.end2)?) {
            (Some(i), Some(j)) if i != j => {
                m[i][i] += c.mass;
                m[j][j] += c.mass;
                m[i][j] -= c.mass;
                m[j][i] -= c.mass;
            }
            (Some(i), None) | (None, Some(i)) => m[i][i] += c.mass,
            _ => return Err(ctx.at(&c.card, "both ends on the same component")),
        }
    }
    let j = 3.0 * m[0][0];
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * j.abs();
    if !(j > 0.0 && close(m[1][1], m[0][0]) && close(m[0][1], 0.5 * m[0][0])) {
        return Err(ctx.at(
            &first.card,
            format!(
                "the CMASS2 cards give the mass matrix [[{:.6e}, {:.6e}], [{:.6e}, {:.6e}]] on component 5 of grids {s} and {out}: asefin's shaft inertia J is the rod mass J*[[1/3, 1/6], [1/6, 1/3]]",
                m[0][0], m[0][1], m[1][0], m[1][1]
            ),
        ));
    }
    if ctx.options.shaft_inertia != 0.0 {
        return Err(ctx.option(
            "shaft_inertia",
            "the deck's CMASS2 cards on the shaft already give its inertia: leave shaft_inertia out",
        ));
    }
    Ok(j)
}
