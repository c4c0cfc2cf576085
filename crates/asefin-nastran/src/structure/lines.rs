//! Line elements of a deck's general structure: CBAR and CBEAM (their PBAR, PBARL, PBEAM or
//! PBEAML, offsets and pin flags) and CROD, CONROD.

use super::*;

/// The pin flags of field `flags` (digits 1–6, element axes) of `card`.
pub(super) fn pin_flags(flags: &str, card: &Card) -> Result<[bool; 6]> {
    let mut released = [false; 6];
    let flags = flags.trim();
    if flags.is_empty() || flags == "0" {
        return Ok(released);
    }
    for c in components(flags, card)? {
        released[c - 1] = true;
    }
    Ok(released)
}

/// CBAR + PBAR + MAT1.
pub(super) fn bars(b: &Builder<'_>, model: &mut GridModel) -> Result<()> {
    for bar in b.bulk.cbars.values() {
        let c = &bar.card;
        let (kinds, names) = if c.name == "CBEAM" {
            ("PBEAM or PBEAML", ["PBEAM", "PBEAML"])
        } else {
            ("PBAR or PBARL", ["PBAR", "PBARL"])
        };
        // PBAR, PBARL, PBEAM and PBEAML share one map: a CBAR takes the first two only, a
        // CBEAM the last two (as Nastran).
        let p = b
            .bulk
            .pbars
            .get(&bar.pid)
            .filter(|p| names.contains(&p.card.name.as_str()))
            .ok_or_else(|| {
                card_error(
                    c,
                    format!("property {} is not a {kinds} of the deck", bar.pid),
                )
            })?;
        let (e, g, rho) = b.mat1(p.mid, &p.card)?;
        let [i1, i2, j] = p.i1_i2_j;
        let section = BeamSection {
            area: p.area,
            i1,
            i2,
            torsion_constant: j,
            youngs_modulus: e,
            shear_modulus: g,
            density: rho,
            product_of_inertia: p.i12,
            nonstructural_mass: p.nsm * b.wtmass,
            // Blank or 0: no shear flexibility (Nastran's infinite K).
            shear_factors: p.shear_factors.map(|k| k.unwrap_or(0.0)),
        };
        let (ga, gb) = (b.grid(bar.grids[0], c)?, b.grid(bar.grids[1], c)?);
        // OFFT: the orientation vector's system (G: GA's displacement system, B: basic),
        // then each end's offset system (G: its grid's displacement system).
        let offt = if bar.offt.trim().is_empty() {
            "GGG".to_string()
        } else {
            bar.offt.trim().to_ascii_uppercase()
        };
        let flags: Vec<char> = offt.chars().collect();
        if flags.len() != 3
            || !matches!(flags[0], 'G' | 'B')
            || !flags[1..].iter().all(|f| matches!(f, 'G' | 'O'))
        {
            return Err(card_error(
                c,
                format!("OFFT {offt:?}: expected GGG, BGG, GGO, BGO, GOG, BOG, GOO or BOO"),
            ));
        }
        let mut offsets = [[0.0; 3]; 2];
        for end in 0..2 {
            let w = [0, 1, 2].map(|k| bar.offsets[3 * end + k]);
            if w.iter().all(|x| *x == 0.0) {
                continue;
            }
            offsets[end] = match flags[1 + end] {
                'G' => b.in_grid_axes(bar.grids[end], w)?,
                _ => {
                    return Err(card_error(
                        c,
                        format!(
                            "OFFT {offt:?}: offsets in the element system (O) are not read; give them in the grids' systems (G)"
                        ),
                    ));
                }
            };
        }
        let v = b.orientation(
            bar.orientation,
            (bar.grids[0], ga),
            flags[0] == 'G',
            c,
            "the orientation X1-X3 or G0 (fields 6-8) is blank",
        )?;
        let ends = BeamEnds {
            offsets,
            released: [pin_flags(&bar.pins[0], c)?, pin_flags(&bar.pins[1], c)?],
        };
        model
            .add_beam((ga, gb), v, &section, &ends, b.mass)
            .map_err(Builder::modal(c))?;
    }
    Ok(())
}

/// CROD + PROD, CONROD.
pub(super) fn rods(b: &Builder<'_>, model: &mut GridModel) -> Result<()> {
    for rod in b.bulk.rods.values() {
        let c = &rod.card;
        let section = match (rod.section, rod.pid) {
            (Some(s), _) => s,
            (None, Some(pid)) => property(&b.bulk.prods, pid, c, "PROD")?.section,
            (None, None) => return Err(card_error(c, "no property")),
        };
        let (e, g, rho) = b.mat1(section.mid, c)?;
        let rs = RodSection {
            area: section.area,
            torsion_constant: section.torsion_constant,
            youngs_modulus: e,
            shear_modulus: g,
            mass_per_length: rho * section.area + section.nsm * b.wtmass,
        };
        let (ga, gb) = (b.grid(rod.grids[0], c)?, b.grid(rod.grids[1], c)?);
        model
            .add_rod((ga, gb), &rs, b.mass)
            .map_err(Builder::modal(c))?;
    }
    Ok(())
}
