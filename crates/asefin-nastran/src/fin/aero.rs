//! The aerodynamics of a fin deck: one CAERO1 panel as asefin's trapezoidal lifting surface
//! (uniform boxes), the spline check, the reflection (AERO/AEROS SYMXZ), the reference
//! semichord REFC/2, the MKAERO (Mach, k) pairs, and the flutter conditions of the FLUTTER
//! card (densities ρ = ratio × RHOREF; PK: every density with every Mach number over all the
//! velocities, a repeated pair once; PKNL: the matched triples grouped by density and Mach).

use super::Context;
use crate::bulk::Caero1;
use crate::cards::{Deck, aero, flfact, flutter};
use crate::error::Result;

/// The deck's lifting surface and aerodynamic lists, in asefin's terms.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckAero {
    /// Root chord X12 \[m\].
    pub root_chord: f64,
    /// Tip chord X43 \[m\].
    pub tip_chord: f64,
    /// Span y4 − y1 \[m\].
    pub span: f64,
    /// Leading-edge sweep atan((x4 − x1)/(y4 − y1)) \[deg\].
    pub le_sweep_deg: f64,
    /// Boxes along the chord (NCHORD).
    pub chordwise: usize,
    /// Boxes along the span (NSPAN).
    pub spanwise: usize,
    /// Mirror image in the root plane (SYMXZ = 1 of AERO or AEROS).
    pub root_reflection: bool,
    /// Reference semichord REFC/2 of AERO (or AEROS) \[m\].
    pub reference_semichord: Option<f64>,
    /// The MKAERO1/MKAERO2 (Mach, k) pairs in deck order.
    pub mkaero: Vec<(f64, f64)>,
}

impl DeckAero {
    /// The reduced frequencies of the MKAERO Mach number nearest `mach`, increasing [-].
    pub fn reduced_frequencies_at(&self, mach: f64) -> Vec<f64> {
        crate::bulk::mkaero_frequencies_near(&self.mkaero, mach).1
    }
}

/// One flutter condition of the deck: a density and a Mach number over velocities.
#[derive(Debug, Clone, PartialEq)]
pub struct FlutterCondition {
    /// FLUTTER method (`PK`, `PKNL`).
    pub method: String,
    /// Air density ρ = ratio × RHOREF [kg/m³].
    pub density: f64,
    /// The AERO card's RHOREF [kg/m³] the density ratios multiply.
    pub reference_density: f64,
    /// Mach number [-].
    pub mach: f64,
    /// Velocities, increasing \[m/s\].
    pub velocities: Vec<f64>,
}

/// The deck's CAERO1 with P1 and P4 in the basic system, or `None` without one.
pub(super) fn caero(ctx: &Context<'_>) -> Result<Option<Caero1>> {
    let b = ctx.bulk;
    let mut panels = b.caero1s.values();
    let Some(c) = panels.next() else {
        return Ok(None);
    };
    if let Some(second) = panels.next() {
        return Err(ctx.at(
            &second.card,
            format!(
                "asefin's fin is one lifting surface: a second CAERO1 after {}",
                c.id
            ),
        ));
    }
    let mut c = c.clone();
    if c.cp != 0 {
        let ex = ctx.to_basic([1.0, 0.0, 0.0], c.cp, &c.card)?;
        let o = ctx.to_basic([0.0; 3], c.cp, &c.card)?;
        if ((ex[0] - o[0]) - 1.0).abs() > 1e-12 {
            return Err(ctx.at(
                &c.card,
                "CP's x axis must be the basic x axis (the chords run along the flow)",
            ));
        }
        c.p1 = ctx.to_basic(c.p1, c.cp, &c.card)?;
        c.p4 = ctx.to_basic(c.p4, c.cp, &c.card)?;
    }
    Ok(Some(c))
}

/// The number of equal divisions of `n` or of AEFACT `list` (which must be uniform).
fn divisions(ctx: &Context<'_>, c: &Caero1, n: i64, list: i64, what: &str) -> Result<usize> {
    if n > 0 {
        return Ok(n as usize);
    }
    let f = ctx.bulk.aefacts.get(&list).ok_or_else(|| {
        ctx.at(
            &c.card,
            format!("N{what} is blank and AEFACT {list} is not in the deck"),
        )
    })?;
    let m = f.values.len().saturating_sub(1);
    let uniform = m >= 1
        && f.values
            .iter()
            .enumerate()
            .all(|(i, &v)| (v - i as f64 / m as f64).abs() <= 1e-9);
    if !uniform {
        return Err(ctx.at(
            &c.card,
            format!("AEFACT {list}: asefin's boxes are equal divisions 0, 1/n, …, 1"),
        ));
    }
    Ok(m)
}

/// The lifting surface, spline check and lists of the deck.
pub(super) fn deck_aero(
    ctx: &Context<'_>,
    deck: &Deck,
    c: &Caero1,
    plate_grids: &[i64],
) -> Result<DeckAero> {
    let b = ctx.bulk;
    let span = c.p4[1] - c.p1[1];
    if span.is_nan() || span <= 0.0 || (c.p4[2] - c.p1[2]).abs() > 1e-9 * span.abs().max(1.0) {
        return Err(ctx.at(
            &c.card,
            "the tip P4 must lie outboard of the root P1 (y4 > y1) in its plane z4 = z1",
        ));
    }
    let chordwise = divisions(ctx, c, c.nchord, c.lchord, "CHORD")?;
    let spanwise = divisions(ctx, c, c.nspan, c.lspan, "SPAN")?;
    // The doublet lattice's boxes are a dense problem: beyond this count the deck is a typo,
    // not a fin (the model's [limits] check the work of what is accepted).
    const MAX_BOXES: usize = 100_000;
    let boxes = match chordwise.checked_mul(spanwise) {
        Some(n) if n <= MAX_BOXES => n as i64,
        _ => {
            return Err(ctx.at(
                &c.card,
                format!("{chordwise} x {spanwise} boxes: more than {MAX_BOXES} boxes"),
            ));
        }
    };
    let mut splines = b.splines.values();
    let Some(s) = splines.next() else {
        return Err(ctx.at(
            &c.card,
            "no SPLINE1 or SPLINE4 joins the boxes to the structure",
        ));
    };
    if let Some(second) = splines.next() {
        return Err(ctx.at(
            &second.card,
            "asefin's spline is one surface spline of every plate grid: one SPLINE1/SPLINE4",
        ));
    }
    if s.caero != c.id {
        return Err(ctx.at(
            &s.card,
            format!("CAERO = {} is not the deck's CAERO1 {}", s.caero, c.id),
        ));
    }
    if s.method != "IPS" || s.dz != 0.0 {
        return Err(ctx.at(&s.card, format!("METH = {}, DZ = {}: asefin's spline is the infinite-plate spline through the grids (IPS, DZ = 0)", s.method, s.dz)));
    }
    let all_boxes = match (s.boxes, s.aelist) {
        (Some((b1, b2)), _) => b1 == c.id && b2 == c.id.saturating_add(boxes - 1),
        (None, Some(l)) => b.aelists.get(&l).is_some_and(|l| {
            let mut ids = l.ids.clone();
            ids.sort_unstable();
            ids == (c.id..c.id.saturating_add(boxes)).collect::<Vec<_>>()
        }),
        _ => false,
    };
    if !all_boxes {
        return Err(ctx.at(
            &s.card,
            format!(
                "the spline must take every box {} to {}",
                c.id,
                c.id.saturating_add(boxes - 1)
            ),
        ));
    }
    let set = b
        .set1s
        .get(&s.setg)
        .ok_or_else(|| ctx.at(&s.card, format!("SET1 {} is not in the deck", s.setg)))?;
    let mut ids = set.ids.clone();
    ids.sort_unstable();
    ids.dedup();
    if ids != plate_grids {
        return Err(ctx.at(
            &s.card,
            format!(
                "SET1 {} must list every plate grid and only those ({} grids; it has {})",
                s.setg,
                plate_grids.len(),
                ids.len()
            ),
        ));
    }
    let aero_card = deck.cards_named("AERO").next();
    if let Some(a) = aero_card {
        // ACSID turns the flow direction; SYMXY mirrors in the fin's own plane (ground effect):
        // both change the answer, and asefin's flow is +x with no such image.
        let acsid = a.int(0)?.unwrap_or(0);
        if acsid != 0 {
            return Err(ctx.at(
                a,
                format!(
                    "ACSID = {acsid}: asefin's flow is along +x of the basic system (ACSID = 0)"
                ),
            ));
        }
        let symxy = a.int(5)?.unwrap_or(0);
        if symxy != 0 {
            return Err(ctx.at(
                a,
                format!("SYMXY = {symxy}: asefin's fin has no image in its own plane (SYMXY = 0)"),
            ));
        }
    }
    let symxz = match aero_card {
        Some(a) => a.int(4)?.unwrap_or(0),
        None => b.aeros.map_or(0, |a| a.symxz),
    };
    let root_reflection = match symxz {
        0 => false,
        1 if c.p1[1].abs() <= 1e-9 * span => true,
        1 => return Err(ctx.at(&c.card, format!("SYMXZ = 1 mirrors in y = 0: asefin's mirror is the root plane, so the root P1 must be at y = 0 (got {})", c.p1[1]))),
        other => return Err(ctx.absent("AERO", format!("SYMXZ = {other}: asefin's fin has a symmetric image or none"))),
    };
    let refc = match aero_card {
        Some(_) => Some(aero(deck)?.refc),
        None => b.aeros.map(|a| a.refc),
    };
    Ok(DeckAero {
        root_chord: c.x12,
        tip_chord: c.x43,
        span,
        le_sweep_deg: ((c.p4[0] - c.p1[0]) / span).atan().to_degrees(),
        chordwise,
        spanwise,
        root_reflection,
        reference_semichord: refc.map(|r| 0.5 * r),
        mkaero: b
            .mkaero
            .iter()
            .flat_map(|m| m.pairs.iter().copied())
            .collect(),
    })
}

/// The flutter conditions of the deck's (first) FLUTTER card; empty without one.
pub(super) fn flutter_conditions(ctx: &Context<'_>, deck: &Deck) -> Result<Vec<FlutterCondition>> {
    let Some(card) = deck.cards_named("FLUTTER").next() else {
        return Ok(Vec::new());
    };
    let id = card.int(0)?.unwrap_or(0);
    let f = flutter(deck, id)?;
    let rhoref = aero(deck)?.rhoref;
    let dens: Vec<f64> = flfact(deck, f.density)?
        .iter()
        .map(|r| r * rhoref)
        .collect();
    let machs = flfact(deck, f.mach)?;
    let vels: Vec<f64> = flfact(deck, f.velocity)?.iter().map(|v| v.abs()).collect();
    let mut out: Vec<FlutterCondition> = Vec::new();
    let sorted = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    match f.method.as_str() {
        "PK" => {
            for &density in &dens {
                for &mach in &machs {
                    if out.iter().any(|c| c.density == density && c.mach == mach) {
                        continue;
                    }
                    out.push(FlutterCondition {
                        method: f.method.clone(),
                        density,
                        reference_density: rhoref,
                        mach,
                        velocities: sorted(vels.clone()),
                    });
                }
            }
        }
        "PKNL" => {
            if dens.len() != machs.len() || dens.len() != vels.len() {
                return Err(ctx.at(
                    card,
                    format!(
                        "PKNL takes matched lists: {} densities, {} Mach numbers, {} velocities",
                        dens.len(),
                        machs.len(),
                        vels.len()
                    ),
                ));
            }
            for i in 0..dens.len() {
                match out
                    .iter_mut()
                    .find(|c| c.density == dens[i] && c.mach == machs[i])
                {
                    Some(c) => c.velocities.push(vels[i]),
                    None => out.push(FlutterCondition {
                        method: f.method.clone(),
                        density: dens[i],
                        reference_density: rhoref,
                        mach: machs[i],
                        velocities: vec![vels[i]],
                    }),
                }
            }
            for c in &mut out {
                c.velocities = sorted(std::mem::take(&mut c.velocities));
            }
        }
        other => {
            return Err(ctx.at(card, format!("method {other}: asefin's flutter solutions are p-k (PK, PKNL) and the state-space root locus")));
        }
    }
    if deck.cards_named("FLUTTER").nth(1).is_some() {
        // Nastran picks one by FMETHOD in the case control, which is not read.
        return Err(ctx.absent(
            "FLUTTER",
            "asefin reads one FLUTTER card (the case control's FMETHOD is not read): keep one",
        ));
    }
    Ok(out)
}
