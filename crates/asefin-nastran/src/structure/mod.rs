//! The general structure of a deck: whatever its bulk data defines, in the deck's own degrees
//! of freedom (six per GRID), as asefin-modal's [`GridModel`], with no hinge and no fin
//! assumed. A stick wing (CBAR, CONM2, RBAR), a rigid body on springs, or a clamped,
//! spring-supported or free-free model all read; their modes are the deck's normal modes.
//!
//! What is read, and how:
//! - GRID in any CORD2R, CORD2C or CORD2S system (CP), displacement systems CD of any of the
//!   three (the components, constraints and shapes of the grid are then along the system's
//!   local axes at the grid: e_R, e_θ, e_z for a cylinder), permanent constraints PS;
//! - CBAR + PBAR + MAT1: the beam of asefin-modal's `beam` module (bending with I12 and the
//!   shear flexibility of K1/K2, St-Venant torsion), orientation by X1–X3 (in GA's displacement
//!   system, or basic with OFFT B..) or G0, offsets W1A–W3B in the grids' displacement systems
//!   (OFFT .GG; element-system offsets refused), pin flags PA/PB, mass ρA + NSM (lumped, or
//!   consistent with PARAM,COUPMASS > 0) and torsional inertia ρ(I1 + I2) when consistent; E
//!   and G by MAT1's rule ([`crate::bulk::Mat1::moduli`]);
//! - CROD + PROD, CONROD: EA/L and GJ/L, mass ρA + NSM;
//! - CELAS1 (PELAS) / CELAS2 between two grid components or to ground, CMASS1 (PMASS) / CMASS2
//!   likewise; scalar points (SPOINT, or named with component 0) with CELAS1–4 and CMASS1–4,
//!   each point a grid at the origin whose components 2–6 are held (it follows the grids in
//!   [`DeckStructure::grid_ids`]);
//!   CBUSH with K1–K6 on coincident grids or to ground in GA's displacement system (CID blank),
//!   and between any two grids (or to ground) along a rectangular CID's axes or, CID blank, x
//!   from GA to GB and y by X1–X3 or G0, acting at the spring point S (or S1–S3 in OCID) rigidly
//!   joined to both grids (asefin-modal `grid_model::bush`);
//! - CONM1's 6 × 6 matrix in the basic system or a CORD2R (CID), CMASS1 with its PMASS;
//! - CONM2 with its offset and inertia in the basic system (CID = 0), in a CORD2R system
//!   (CID > 0), or at the absolute centre of gravity (CID = −1); the products of inertia enter
//!   with Nastran's sign, J = [[I11, −I21, −I31], [−I21, I22, −I32], [−I31, −I32, I33]];
//! - RBE2 (GN independent, components CM of every GMi dependent) and RBAR with all six
//!   independent components at one end; RBE3 (REFC of the reference grid the weighted
//!   least-squares average of the groups' motion, rotation weights scaled by the mean distance
//!   squared; grids in the basic system; UM, ALPHA refused); MPC (A₁u₁ + Σ Aᵢuᵢ = 0, every card);
//! - SPC1, SPC (every card: the case control is not read) and GRID PS; components their grid's
//!   stiffness does not hold are held as Nastran's AUTOSPC holds them (PARAM,AUTOSPC,NO refuses
//!   them);
//! - PARAM,WTMASS (every mass and density), PARAM,COUPMASS; EIGRL/EIGR's ND (the first card).
//!
//! - CQUAD4 and CTRIA3 with PSHELL/MAT1 or PCOMP/MAT8, read and checked by the fin builder's
//!   plate reader (one plate law, thickness per element, ZOFFS refused), PSHELL's 12I/T³ and
//!   TS/T taken (bending and rotary inertia of 12I/T³ · T³, shear of TS/T · T; the fin builder
//!   takes only the solid plate), the membrane MID1's, each a flat shell: MITC4 bending, bilinear membrane and a
//!   drilling penalty (asefin-modal `grid_model` shell docs).
//!
//! ```
//! use asefin_nastran::{Deck, bulk::BulkData, structure::DeckStructure};
//! // A 2 kg mass on a 800 N/m spring in z, the other components held.
//! let deck = Deck::parse(
//!     "GRID,1,,0.,0.,0.,,12456\nCELAS2,1,800.,1,3\nCMASS2,2,2.,1,3\n",
//!     "spring.bdf",
//! ).unwrap();
//! let s = DeckStructure::from_bulk(&BulkData::from_deck(&deck).unwrap(), "spring.bdf".as_ref()).unwrap();
//! let modes = s.model.modes(1).unwrap();
//! // ω = √(800 / 2) = 20 rad/s.
//! assert!((modes.frequencies_hz()[0] - 10.0 / std::f64::consts::PI).abs() < 1e-12);
//! ```

use crate::bulk::{BarOrientation, BulkData, CoordKind, card_error, property};
use crate::cards::Card;
use crate::error::{NastranError, Result};
use asefin_core::geometry::Matrix3;
use asefin_modal::beam::{BeamEnds, BeamSection};
use asefin_modal::plate::PlateSection;
use asefin_modal::{GridModel, MassMatrix, PlateLaw, RodSection, ShellSection};
use std::collections::BTreeMap;
use std::path::Path;

mod lines;
mod masses;
mod springs;

use lines::{bars, rods};
use springs::{scalar_points, scalars};

/// A deck's general structure (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct DeckStructure {
    /// The model, grid `i` being the deck's GRID (or scalar point) `grid_ids[i]`.
    pub model: GridModel,
    /// The deck's grid ids in increasing order, then its scalar points' (each a grid at the
    /// origin with component 1 only).
    pub grid_ids: Vec<i64>,
    /// Modes requested by the first EIGRL/EIGR (ND), if any.
    pub requested_modes: Option<usize>,
    /// What was read in a way worth saying (mass kind, PARAMs).
    pub notes: Vec<String>,
}

/// What the builder's steps share.
struct Builder<'a> {
    bulk: &'a BulkData,
    index: BTreeMap<i64, usize>,
    basic: Vec<[f64; 3]>,
    wtmass: f64,
    mass: MassMatrix,
}

impl Builder<'_> {
    /// The index of GRID `id` named by `card` (a scalar point is refused: it has no position
    /// and one component).
    fn grid(&self, id: i64, card: &Card) -> Result<usize> {
        if !self.bulk.grids.contains_key(&id) {
            return Err(card_error(
                card,
                if self.index.contains_key(&id) {
                    format!("{id} is a scalar point: this card joins GRIDs")
                } else {
                    format!("grid {id} is not a GRID of the deck")
                },
            ));
        }
        self.point(id, card)
    }

    /// The index of GRID or scalar point `id` named by `card`.
    fn point(&self, id: i64, card: &Card) -> Result<usize> {
        self.index.get(&id).copied().ok_or_else(|| {
            card_error(
                card,
                format!("{id} is not a GRID or scalar point of the deck"),
            )
        })
    }

    /// Whether `id` is a scalar point of the deck.
    fn is_scalar_point(&self, id: i64) -> bool {
        self.index.contains_key(&id) && !self.bulk.grids.contains_key(&id)
    }

    fn modal(card: &Card) -> impl Fn(asefin_modal::ModalError) -> NastranError + '_ {
        move |e| card_error(card, e.to_string())
    }

    /// The moduli and density of MAT1 `mid` named by `card`.
    fn mat1(&self, mid: i64, card: &Card) -> Result<(f64, f64, f64)> {
        let m =
            self.bulk.mat1s.get(&mid).ok_or_else(|| {
                card_error(card, format!("material {mid} is not a MAT1 of the deck"))
            })?;
        let (e, g) = m.moduli();
        Ok((e, g, m.rho * self.wtmass))
    }

    /// The axes (rows in basic) of rectangular system `cid`, the field `what` of `card` (a
    /// cylindrical or spherical system has no axes of its own: refused, naming the field).
    fn rectangular_axes(&self, cid: i64, what: &str, card: &Card) -> Result<[[f64; 3]; 3]> {
        if self
            .bulk
            .coords
            .get(&cid)
            .is_some_and(|s| s.kind != CoordKind::Rectangular)
        {
            return Err(card_error(
                card,
                format!(
                    "{what} = {cid} is cylindrical or spherical: asefin reads a {} in a rectangular system",
                    card.name
                ),
            ));
        }
        Ok(self.bulk.basic_axes(cid, card)?.1)
    }

    /// Vector `v` written in grid `id`'s displacement system, in the basic system.
    fn in_grid_axes(&self, id: i64, v: [f64; 3]) -> Result<[f64; 3]> {
        Ok(match self.displacement_axes(id)? {
            None => v,
            Some(rows) => turned_to_basic(&rows, v),
        })
    }

    /// The orientation vector v (basic) of a CBAR, CBEAM or CBUSH from grid `ga` (its index
    /// `ga_index`): X1–X3 in GA's displacement system (`in_ga_axes`) or in basic, or from GA
    /// to G0; `blank` is the error when neither is given.
    fn orientation(
        &self,
        orientation: Option<BarOrientation>,
        (ga, ga_index): (i64, usize),
        in_ga_axes: bool,
        card: &Card,
        blank: &str,
    ) -> Result<[f64; 3]> {
        match orientation {
            Some(BarOrientation::Vector(v)) if in_ga_axes => self.in_grid_axes(ga, v),
            Some(BarOrientation::Vector(v)) => Ok(v),
            Some(BarOrientation::Grid(g0)) => {
                let (x0, xa) = (self.basic[self.grid(g0, card)?], self.basic[ga_index]);
                Ok([0, 1, 2].map(|k| x0[k] - xa[k]))
            }
            None => Err(card_error(card, blank)),
        }
    }

    /// The displacement axes (rows in basic) of grid `id` at its position, `None` for the
    /// basic system.
    fn displacement_axes(&self, id: i64) -> Result<Option<[[f64; 3]; 3]>> {
        let Some(g) = self.bulk.grids.get(&id) else {
            return Ok(None);
        };
        if g.cd == 0 {
            return Ok(None);
        }
        let position = self.basic[self.grid(id, &g.card)?];
        Ok(Some(self.bulk.displacement_axes(g.cd, position, &g.card)?))
    }
}

/// Vector `v` of a system whose axes are `rows` (unit, in basic), in the basic system: Rᵀ v.
fn turned_to_basic(rows: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|k| (0..3).map(|i| v[i] * rows[i][k]).sum())
}

/// Component digits of a field (e.g. `123456`), refusing anything else.
fn components(digits: &str, card: &Card) -> Result<Vec<usize>> {
    digits
        .chars()
        .map(|ch| match ch.to_digit(10) {
            Some(d @ 1..=6) => Ok(d as usize),
            _ => Err(card_error(
                card,
                format!("components {digits:?}: expected digits 1-6"),
            )),
        })
        .collect()
}

impl DeckStructure {
    /// Builds the general structure of `bulk` (`file` names the deck in errors about the
    /// deck as a whole).
    ///
    /// # Errors
    /// [`NastranError::Card`] naming the card, its file and line, for a card the general
    /// assembly refuses (module docs), a missing grid, property or material, or a value
    /// asefin-modal rejects.
    pub fn from_bulk(bulk: &BulkData, file: &Path) -> Result<Self> {
        let scalar_points = scalar_points(bulk)?;
        if bulk.grids.is_empty() && scalar_points.is_empty() {
            return Err(NastranError::Card {
                file: file.to_path_buf(),
                line: 0,
                card: "GRID".into(),
                message: "the deck has no GRID and no scalar point".into(),
            });
        }
        let grid_ids: Vec<i64> = bulk
            .grids
            .keys()
            .chain(scalar_points.iter())
            .copied()
            .collect();
        let index = grid_ids
            .iter()
            .enumerate()
            .map(|(i, id)| (*id, i))
            .collect();
        let mut basic = bulk
            .grids
            .values()
            .map(|g| bulk.to_basic(g.x, g.cp, &g.card))
            .collect::<Result<Vec<_>>>()?;
        // A scalar point is a grid at the origin with component 1 only.
        basic.extend(scalar_points.iter().map(|_| [0.0; 3]));
        let mut notes = Vec::new();
        let wtmass = bulk.param_real("WTMASS")?.unwrap_or(1.0);
        if wtmass != 1.0 {
            notes.push(format!(
                "PARAM,WTMASS = {wtmass}: every mass and density scaled"
            ));
        }
        let mass = match bulk.param_real("COUPMASS")? {
            Some(v) if v > 0.0 => MassMatrix::Consistent,
            _ => MassMatrix::Lumped,
        };
        let b = Builder {
            bulk,
            index,
            basic: basic.clone(),
            wtmass,
            mass,
        };
        let mut model = GridModel::new(basic).map_err(|e| NastranError::Card {
            file: file.to_path_buf(),
            line: 0,
            card: "GRID".into(),
            message: e.to_string(),
        })?;
        for (i, id) in grid_ids.iter().enumerate() {
            if !bulk.grids.contains_key(id) {
                for c in 2..=6 {
                    model.fix(i, c).map_err(|e| NastranError::Card {
                        file: file.to_path_buf(),
                        line: 0,
                        card: format!("scalar point {id}"),
                        message: e.to_string(),
                    })?;
                }
            } else if let Some(rows) = b.displacement_axes(*id)? {
                model
                    .set_displacement_axes(i, rows)
                    .map_err(Builder::modal(&bulk.grids[id].card))?;
            }
        }
        if bulk
            .params
            .get("AUTOSPC")
            .is_some_and(|v| v.trim().eq_ignore_ascii_case("NO"))
        {
            model.set_auto_hold(false);
        }
        bars(&b, &mut model)?;
        if !bulk.quads.is_empty() || !bulk.trias.is_empty() {
            shells(&b, file, &mut model, &mut notes)?;
        }
        rods(&b, &mut model)?;
        scalars(&b, &mut model)?;
        masses::masses(&b, &mut model)?;
        rigid(&b, &mut model)?;
        constraints(&b, &mut model)?;
        let requested_modes = bulk
            .eigens
            .values()
            .next()
            .and_then(|e| e.count)
            .and_then(|n| usize::try_from(n).ok());
        Ok(Self {
            model,
            grid_ids,
            requested_modes,
            notes,
        })
    }
}

/// CQUAD4 and CTRIA3 with their PSHELL/MAT1 or PCOMP/MAT8 law, read by the fin builder's
/// plate reader (its checks and notes): each a flat shell (asefin-modal `grid_model::shell`).
fn shells(
    b: &Builder<'_>,
    file: &Path,
    model: &mut GridModel,
    notes: &mut Vec<String>,
) -> Result<()> {
    let (plate, plate_notes) = crate::fin::deck_plate(b.bulk, file)?;
    notes.extend(plate_notes);
    for (e, (corners, id)) in plate.elements.iter().zip(&plate.element_ids).enumerate() {
        let (card, pid) = b
            .bulk
            .quads
            .get(id)
            .map(|q| (&q.card, q.pid))
            .or_else(|| b.bulk.trias.get(id).map(|t| (&t.card, t.pid)))
            .ok_or_else(|| NastranError::Card {
                file: file.to_path_buf(),
                line: 0,
                card: format!("element {id}"),
                message: "not a CQUAD4 or CTRIA3".into(),
            })?;
        let t = plate.thickness.of_element(e);
        // PSHELL 12I/T³ and TS/T: bending stiffness and rotary inertia of ⟨t³⟩ = 12I/T³ · T³,
        // transverse shear TS/T · T (asefin's homogeneous section takes 5/6).
        let (bending_ratio, shear_ratio, _) = plate.section_ratios[e];
        let homogeneous = |pm: &asefin_modal::PlateMaterial| {
            let mut plate = PlateSection::from_thickness_moments(pm, t, bending_ratio * t.powi(3));
            let scale = shear_ratio / asefin_modal::plate::SHEAR_CORRECTION;
            plate.shear = plate.shear.map(|row| row.map(|h| h * scale));
            ShellSection {
                plate,
                membrane: pm.plane_stress * t,
            }
        };
        let section = match &plate.law {
            PlateLaw::Isotropic(m) => {
                homogeneous(&m.plate_material().map_err(Builder::modal(card))?)
            }
            PlateLaw::Orthotropic {
                lamina, angle_deg, ..
            } => homogeneous(&lamina.plate_material(*angle_deg)),
            PlateLaw::Laminate(l) => ShellSection {
                plate: l.stiffness().section(),
                membrane: l.stiffness().a,
            },
        };
        let section = ShellSection {
            membrane: membrane(b, pid, t, section.membrane)?,
            ..section
        };
        let grids = [0, 1, 2, 3].map(|k| b.grid(corners[k], card));
        let [g0, g1, g2, g3] = grids;
        model
            .add_shell([g0?, g1?, g2?, g3?], &section, plate.mass)
            .map_err(Builder::modal(card))?;
    }
    Ok(())
}

/// The membrane stiffness A [N/m] of property `pid` at thickness `t`: a PSHELL's is its MID1's
/// (none when MID1 is blank, the plate law's `law` when MID1 is the bending material MID2, a
/// MAT1's plane stress t E/(1 − ν²) [[1, ν, 0], [ν, 1, 0], [0, 0, (1 − ν)/2]] otherwise); a
/// PCOMP's the laminate's A (`law`).
fn membrane(b: &Builder<'_>, pid: i64, t: f64, law: Matrix3<f64>) -> Result<Matrix3<f64>> {
    let Some(p) = b.bulk.pshells.get(&pid) else {
        return Ok(law);
    };
    match p.mid1 {
        None => Ok(Matrix3::zeros()),
        Some(mid) if Some(mid) == p.mid2 => Ok(law),
        Some(mid) => {
            let m = b.bulk.mat1s.get(&mid).ok_or_else(|| {
                card_error(&p.card, format!("MID1 = {mid} is not a MAT1 of the deck (asefin reads a MAT1 membrane, or MID1 = MID2)"))
            })?;
            let (e, g) = m.moduli();
            let nu = if g > 0.0 { e / (2.0 * g) - 1.0 } else { 0.0 };
            let q = t * e / (1.0 - nu * nu);
            Ok(Matrix3::new(
                q,
                q * nu,
                0.0,
                q * nu,
                q,
                0.0,
                0.0,
                0.0,
                q * (1.0 - nu) / 2.0,
            ))
        }
    }
}

/// RBE2, RBE3, MPC and RBAR.
fn rigid(b: &Builder<'_>, model: &mut GridModel) -> Result<()> {
    for r in b.bulk.rbe2s.values() {
        let c = &r.card;
        let gn = b.grid(r.gn, c)?;
        let comps = components(&r.cm, c)?;
        for gm in &r.gm {
            model
                .add_rigid(gn, b.grid(*gm, c)?, &comps)
                .map_err(Builder::modal(c))?;
        }
    }
    for r in b.bulk.rbe3s.values() {
        let c = &r.card;
        let reference = b.grid(r.reference, c)?;
        let groups = r
            .groups
            .iter()
            .map(|(w, comps, grids)| {
                Ok((
                    *w,
                    components(comps, c)?,
                    grids
                        .iter()
                        .map(|g| b.grid(*g, c))
                        .collect::<Result<Vec<_>>>()?,
                ))
            })
            .collect::<Result<Vec<_>>>()?;
        model
            .add_weighted_average(reference, &components(&r.components, c)?, &groups)
            .map_err(Builder::modal(c))?;
    }
    for m in &b.bulk.mpcs {
        let c = &m.card;
        let (g, k, a) = m.terms[0];
        let terms = m.terms[1..]
            .iter()
            .map(|&(g, k, coef)| Ok(((b.grid(g, c)?, usize::from(k)), -coef / a)))
            .collect::<Result<Vec<_>>>()?;
        model
            .add_relation((b.grid(g, c)?, usize::from(k)), &terms)
            .map_err(Builder::modal(c))?;
    }
    for r in b.bulk.rbars.values() {
        let c = &r.card;
        let (independent, dependent, comps) = r.rigid_link()?;
        let comps: Vec<usize> = comps.into_iter().map(usize::from).collect();
        model
            .add_rigid(b.grid(independent, c)?, b.grid(dependent, c)?, &comps)
            .map_err(Builder::modal(c))?;
    }
    Ok(())
}

/// SPC1, SPC and GRID PS.
fn constraints(b: &Builder<'_>, model: &mut GridModel) -> Result<()> {
    for s in &b.bulk.spcs {
        let c = &s.card;
        for g in &s.grids {
            // SPC1's THRU range need not hold grids only (Nastran's rule).
            if s.thru && !b.index.contains_key(g) {
                continue;
            }
            // A scalar point's one component is written 0 or blank.
            if b.is_scalar_point(*g) {
                if !matches!(s.components.trim(), "" | "0") {
                    return Err(card_error(
                        c,
                        format!("{g} is a scalar point: its component is 0 or blank"),
                    ));
                }
                model.fix(b.point(*g, c)?, 1).map_err(Builder::modal(c))?;
                continue;
            }
            let i = b.grid(*g, c)?;
            for k in components(&s.components, c)? {
                model.fix(i, k).map_err(Builder::modal(c))?;
            }
        }
    }
    for g in b.bulk.grids.values() {
        if g.ps.trim().is_empty() || g.ps.trim() == "0" {
            continue;
        }
        let i = b.grid(g.id, &g.card)?;
        for k in components(g.ps.trim(), &g.card)? {
            model.fix(i, k).map_err(Builder::modal(&g.card))?;
        }
    }
    Ok(())
}
