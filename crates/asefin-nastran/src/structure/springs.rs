//! Springs and scalar masses of a deck's general structure: CELAS1–4, CMASS1–4, CBUSH, and
//! the scalar points they may join.

use super::*;

/// The deck's scalar points: its SPOINTs and the points its scalar elements name with
/// component 0 (CELAS3/4, CMASS3/4, or CELAS1/2, CMASS1/2 with C = 0), none of them a GRID.
pub(super) fn scalar_points(bulk: &BulkData) -> Result<std::collections::BTreeSet<i64>> {
    let mut points: std::collections::BTreeSet<i64> = bulk.spoints.keys().copied().collect();
    if let Some((id, card)) = bulk
        .spoints
        .iter()
        .find(|(id, _)| bulk.grids.contains_key(id))
    {
        return Err(card_error(
            card,
            format!("scalar point {id} is also a GRID"),
        ));
    }
    let ends = bulk
        .celas
        .values()
        .flat_map(|e| [e.end1, e.end2])
        .chain(bulk.cmass2s.values().flat_map(|m| [m.end1, m.end2]));
    points.extend(
        ends.flatten()
            .filter(|(g, k)| *k == 0 && !bulk.grids.contains_key(g))
            .map(|(g, _)| g),
    );
    Ok(points)
}

/// CELAS1/CELAS2, CBUSH, CMASS2.
pub(super) fn scalars(b: &Builder<'_>, model: &mut GridModel) -> Result<()> {
    use asefin_modal::grid_model::Component;
    // A grid's component 1–6, or a scalar point's (component 0) only one, 1.
    let end = |e: Option<(i64, u8)>, c: &Card| -> Result<Option<Component>> {
        e.map(|(g, k)| {
            let is_grid = b.bulk.grids.contains_key(&g);
            match (is_grid, k) {
                (true, 0) => Err(card_error(
                    c,
                    format!("component 0 names a scalar point, but {g} is a GRID: give its component 1-6"),
                )),
                (false, 1..) if b.index.contains_key(&g) => Err(card_error(
                    c,
                    format!("{g} is a scalar point: its component is 0 or blank"),
                )),
                (_, 0) => Ok((b.point(g, c)?, 1)),
                _ => Ok((b.grid(g, c)?, usize::from(k))),
            }
        })
        .transpose()
    };
    // A scalar element's two ends, the first given one first (the other may be ground).
    let ends = |e1, e2, c: &Card| -> Result<(Component, Option<Component>)> {
        match (end(e1, c)?, end(e2, c)?) {
            (Some(a), other) => Ok((a, other)),
            (None, Some(a)) => Ok((a, None)),
            (None, None) => Err(card_error(c, "both ends are blank")),
        }
    };
    for s in b.bulk.celas.values() {
        let c = &s.card;
        let k = match (s.k, s.pid) {
            (Some(k), _) => k,
            (None, Some(pid)) => property(&b.bulk.pelas, pid, c, "PELAS")?.k,
            (None, None) => return Err(card_error(c, "no stiffness")),
        };
        let (a, other) = ends(s.end1, s.end2, c)?;
        model.add_spring(a, other, k).map_err(Builder::modal(c))?;
    }
    for m in b.bulk.cmass2s.values() {
        let c = &m.card;
        let (a, other) = ends(m.end1, m.end2, c)?;
        model
            .add_scalar_mass(a, other, m.mass * b.wtmass)
            .map_err(Builder::modal(c))?;
    }
    for bush in b.bulk.cbushes.values() {
        let c = &bush.card;
        let p = property(&b.bulk.pbushes, bush.pid, c, "PBUSH")?;
        let ga = b.grid(bush.ga, c)?;
        let gb = bush.gb.map(|g| b.grid(g, c)).transpose()?;
        let distinct = gb.is_some_and(|gb| b.basic[ga] != b.basic[gb]);
        if bush.cid.is_some_and(|cid| cid >= 0) || distinct {
            let (axes, location) = bush_frame(b, bush, ga, gb)?;
            model
                .add_bush((ga, gb), axes, location, p.k)
                .map_err(Builder::modal(c))?;
            continue;
        }
        // Coincident grids or ground, CID blank: K1-K6 along GA's displacement components.
        let cd = |g: i64| b.bulk.grids.get(&g).map_or(0, |g| g.cd);
        if let Some(gb) = bush.gb
            && cd(gb) != cd(bush.ga)
        {
            return Err(card_error(
                c,
                format!(
                    "GA and GB have displacement systems {} and {}: give the CBUSH a CID, or ends that share one",
                    cd(bush.ga),
                    cd(gb)
                ),
            ));
        }
        for (k, value) in p.k.iter().enumerate() {
            if *value != 0.0 {
                model
                    .add_spring((ga, k + 1), gb.map(|g| (g, k + 1)), *value)
                    .map_err(Builder::modal(c))?;
            }
        }
    }
    Ok(())
}

/// The element axes (rows, basic) and spring point (basic) of a CBUSH between GA and GB
/// (`ga`, `gb` their indices): CID's axes when CID ≥ 0 (rectangular), else x from GA to GB and
/// y in the plane of x and the orientation vector (X1–X3 in GA's displacement system, or G0);
/// the spring point at S along GA–GB (OCID −1) or at S1–S3 from GA in system OCID.
pub(super) fn bush_frame(
    b: &Builder<'_>,
    bush: &crate::bulk::Cbush,
    ga: usize,
    gb: Option<usize>,
) -> Result<([[f64; 3]; 3], [f64; 3])> {
    let c = &bush.card;
    let xa = b.basic[ga];
    let axes = match (bush.cid, gb) {
        (Some(cid), _) if cid >= 0 => b.rectangular_axes(cid, "CID", c)?,
        (_, Some(gb)) => {
            let v = b.orientation(
                bush.orientation,
                (bush.ga, ga),
                true,
                c,
                "a CBUSH between grids at different points needs its orientation (X1-X3 or G0) or a CID",
            )?;
            asefin_modal::beam::BeamAxes::new(xa, b.basic[gb], v)
                .map_err(Builder::modal(c))?
                .rows
        }
        (_, None) => {
            return Err(card_error(
                c,
                "a grounded CBUSH needs a CID for its element axes",
            ));
        }
    };
    let location = if bush.ocid >= 0 {
        let rows = b.rectangular_axes(bush.ocid, "OCID", c)?;
        let w = turned_to_basic(&rows, bush.offsets);
        [0, 1, 2].map(|k| xa[k] + w[k])
    } else {
        let xb = gb.map_or(xa, |g| b.basic[g]);
        [0, 1, 2].map(|k| xa[k] + bush.s * (xb[k] - xa[k]))
    };
    Ok((axes, location))
}
