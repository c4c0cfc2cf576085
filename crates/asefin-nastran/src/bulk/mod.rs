//! Typed bulk-data cards of a fin deck, read from the generic [`Deck`] of
//! [`crate::cards`]: the structure (GRID, CORD2R, CQUAD4, CTRIA3, PSHELL, PCOMP, MAT1, MAT8,
//! CONM2, CMASS2, CELAS1/CELAS2 + PELAS, CBUSH + PBUSH, CBAR and CBEAM + PBAR, PBARL, PBEAM or
//! PBEAML, CROD + PROD, CONROD, RBE2,
//! RBAR, RBE3, MPC, SPC1/SPC, EIGRL/EIGR), the aerodynamics (CAERO1 + PAERO1 + AEFACT, SPLINE1, SPLINE2,
//! SPLINE4, SET1, AELIST, AERO, AEROS, MKAERO1/MKAERO2, FLFACT, FLUTTER) and PARAM; MDLPRM's
//! HDF5 output switches are ignored.
//!
//! [`BulkData::from_deck`] sorts every card of the deck into one of three kinds:
//! - a **model card** of the lists above: parsed into its typed struct (a malformed field is a
//!   [`NastranError::Card`] naming the card, its id, file and line);
//! - an **ignored card** (plot elements and the like, [`IGNORED_CARDS`]), and PARAMs that
//!   do not change asefin's answer: listed once each in [`BulkData::ignored`];
//! - any other card: an error naming the card, its file and line (asefin does not know what
//!   it would change).
//!
//! Ids are Nastran's (any positive integer); a duplicate id of the same card family is an
//! error. The `THRU` form of SET1, AELIST and SPC1 is expanded.

use crate::cards::{Card, Deck, parse_real};
use crate::error::{NastranError, Result};
use std::collections::BTreeMap;

mod aero;
pub mod beam_properties;
mod coords;
mod line;
mod mass;
mod scalar;
mod structural;

pub use aero::{
    Aefact, Aeros, Caero1, Caero2, Mkaero, Paero1, Set2, SetList, Spline, Spline2,
    mkaero_deck_pairs, mkaero_frequencies_near,
};
pub use coords::{CoordKind, Cord2r};
pub use line::{Mpc, Prod, Rbar, Rbe3, Rod, RodProperty};
pub use mass::Conm1;
pub use scalar::{Cmass2, Tabdmp1};
pub use structural::{
    BarOrientation, Cbar, Cbush, Celas, Conm2, Cquad4, Ctria3, Eigen, Grid, Mat1, Mat8, Pbar,
    Pbush, Pcomp, PcompPly, Pelas, PlateElement, Pshell, Rbe2, Spc,
};

/// Plot and bookkeeping cards that do not change a model (listed once as ignored).
pub const IGNORED_CARDS: &[&str] = &["PLOTEL", "DTI", "PAERO3"];

/// PARAMs that change asefin's answer and are honoured (the others are listed as ignored).
pub const HONOURED_PARAMS: &[&str] = &["COUPMASS", "WTMASS", "G", "KDAMP", "AUTOSPC", "LMODES"];

/// Every typed card of a deck, by id.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BulkData {
    /// GRID by grid id (coordinates as written, in system `cp`).
    pub grids: BTreeMap<i64, Grid>,
    /// CORD2R, CORD2C, CORD2S by coordinate-system id, and CORD1R/C/S as the CORD2 through
    /// their three grids' basic positions.
    pub coords: BTreeMap<i64, Cord2r>,
    /// CQUAD4 by element id.
    pub quads: BTreeMap<i64, Cquad4>,
    /// CTRIA3 by element id.
    pub trias: BTreeMap<i64, Ctria3>,
    /// PSHELL by property id.
    pub pshells: BTreeMap<i64, Pshell>,
    /// PCOMP by property id.
    pub pcomps: BTreeMap<i64, Pcomp>,
    /// MAT1 by material id.
    pub mat1s: BTreeMap<i64, Mat1>,
    /// MAT8 by material id.
    pub mat8s: BTreeMap<i64, Mat8>,
    /// CONM2 by element id.
    pub conm2s: BTreeMap<i64, Conm2>,
    /// CMASS1 and CMASS2 scalar masses by element id (CMASS1's mass from its PMASS).
    pub cmass2s: BTreeMap<i64, Cmass2>,
    /// PMASS masses by property id.
    pub pmasses: BTreeMap<i64, f64>,
    /// CONM1 mass matrices by element id.
    pub conm1s: BTreeMap<i64, Conm1>,
    /// TABDMP1 modal damping tables by id.
    pub tabdmp1s: BTreeMap<i64, Tabdmp1>,
    /// SPOINT scalar points by id (the card that names each first).
    pub spoints: BTreeMap<i64, Card>,
    /// CELAS1–CELAS4 by element id (CELAS1's and CELAS3's stiffness from its PELAS).
    pub celas: BTreeMap<i64, Celas>,
    /// PELAS by property id.
    pub pelas: BTreeMap<i64, Pelas>,
    /// CBUSH by element id.
    pub cbushes: BTreeMap<i64, Cbush>,
    /// PBUSH by property id.
    pub pbushes: BTreeMap<i64, Pbush>,
    /// CBAR and CBEAM by element id.
    pub cbars: BTreeMap<i64, Cbar>,
    /// PBAR, PBARL, PBEAM and PBEAML by property id, each as the PBAR values it gives
    /// ([`beam_properties`]).
    pub pbars: BTreeMap<i64, Pbar>,
    /// RBE2 by element id.
    pub rbe2s: BTreeMap<i64, Rbe2>,
    /// RBAR by element id.
    pub rbars: BTreeMap<i64, Rbar>,
    /// RBE3 by element id.
    pub rbe3s: BTreeMap<i64, Rbe3>,
    /// MPC cards, in order (every card applies: the case control is not read).
    pub mpcs: Vec<Mpc>,
    /// CROD and CONROD by element id.
    pub rods: BTreeMap<i64, Rod>,
    /// PROD by property id.
    pub prods: BTreeMap<i64, Prod>,
    /// SPC1 and SPC constraints (every card, in order).
    pub spcs: Vec<Spc>,
    /// SPCADD: the SPC sets each set id joins.
    pub spcadds: BTreeMap<i64, Vec<i64>>,
    /// MPCADD: the MPC sets each set id joins.
    pub mpcadds: BTreeMap<i64, Vec<i64>>,
    /// EIGRL and EIGR by set id.
    pub eigens: BTreeMap<i64, Eigen>,
    /// CAERO1 by element id.
    pub caero1s: BTreeMap<i64, Caero1>,
    /// CAERO2 slender bodies by element id (read to be named, not modelled).
    pub caero2s: BTreeMap<i64, Caero2>,
    /// PAERO1 by property id.
    pub paero1s: BTreeMap<i64, Paero1>,
    /// AEFACT by set id.
    pub aefacts: BTreeMap<i64, Aefact>,
    /// SPLINE1 and SPLINE4 by element id.
    pub splines: BTreeMap<i64, Spline>,
    /// SPLINE2 by element id.
    pub spline2s: BTreeMap<i64, Spline2>,
    /// SET1 by set id (THRU expanded).
    pub set1s: BTreeMap<i64, SetList>,
    /// SET2 by set id.
    pub set2s: BTreeMap<i64, Set2>,
    /// AELIST by set id (THRU expanded).
    pub aelists: BTreeMap<i64, SetList>,
    /// AEROS (static reference values), if present.
    pub aeros: Option<Aeros>,
    /// MKAERO1 and MKAERO2 as (Mach, k) pairs in deck order.
    pub mkaero: Vec<Mkaero>,
    /// PARAM values by name (upper case), as written.
    pub params: BTreeMap<String, String>,
    /// Cards and PARAMs that were read and ignored, one line each (`PLOTEL (3 cards)`,
    /// `PARAM,POST`).
    pub ignored: Vec<String>,
}

impl BulkData {
    /// Types every card of `deck` (module docs for the three kinds).
    ///
    /// ```
    /// use asefin_nastran::{Deck, bulk::BulkData};
    /// let deck = Deck::parse(
    ///     "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nMAT1,7,7.e10,,.33,2800.\nPARAM,POST,-1\n",
    ///     "fin.bdf",
    /// ).unwrap();
    /// let bulk = BulkData::from_deck(&deck).unwrap();
    /// assert_eq!(bulk.grids[&2].x, [1.0, 0.0, 0.0]);
    /// assert_eq!(bulk.mat1s[&7].nu, Some(0.33));
    /// assert_eq!(bulk.ignored, vec!["PARAM,POST".to_string()]);
    /// ```
    ///
    /// # Errors
    /// [`NastranError::Card`] for a malformed field, a duplicate id, or a card asefin does
    /// not know (naming the card, its file and line).
    pub fn from_deck(deck: &Deck) -> Result<Self> {
        let mut b = BulkData::default();
        let mut cord1s = Vec::new();
        let mut ignored: BTreeMap<String, usize> = BTreeMap::new();
        for c in &deck.cards {
            match c.name.as_str() {
                "GRID" => insert(&mut b.grids, c, Grid::parse(c)?)?,
                "CORD2R" | "CORD2C" | "CORD2S" => insert(&mut b.coords, c, Cord2r::parse(c)?)?,
                "CQUAD4" => insert(&mut b.quads, c, Cquad4::parse(c)?)?,
                "CTRIA3" => insert(&mut b.trias, c, Ctria3::parse(c)?)?,
                "PSHELL" => insert(&mut b.pshells, c, Pshell::parse(c)?)?,
                "PCOMP" => insert(&mut b.pcomps, c, Pcomp::parse(c)?)?,
                "MAT1" => insert(&mut b.mat1s, c, Mat1::parse(c)?)?,
                "MAT8" => insert(&mut b.mat8s, c, Mat8::parse(c)?)?,
                "CONM2" => insert(&mut b.conm2s, c, Conm2::parse(c)?)?,
                "CMASS1" | "CMASS2" | "CMASS3" | "CMASS4" => {
                    insert(&mut b.cmass2s, c, Cmass2::parse(c)?)?;
                    if let Some(second) = Cmass2::parse_second(c)? {
                        insert(&mut b.cmass2s, c, second)?;
                    }
                }
                "SPOINT" => {
                    for id in c.id_list(0)? {
                        b.spoints.entry(id).or_insert_with(|| c.clone());
                    }
                }
                "PMASS" => {
                    for (pid, m) in mass::parse_pmass(c)? {
                        insert_id(&mut b.pmasses, c, pid, m)?;
                    }
                }
                "CONM1" => insert(&mut b.conm1s, c, Conm1::parse(c)?)?,
                "CORD1R" | "CORD1C" | "CORD1S" => cord1s.extend(coords::parse_cord1(c)?),
                "TABDMP1" => insert(&mut b.tabdmp1s, c, Tabdmp1::parse(c)?)?,
                "CELAS1" | "CELAS2" | "CELAS3" | "CELAS4" => {
                    insert(&mut b.celas, c, Celas::parse(c)?)?;
                }
                "PELAS" => {
                    for p in Pelas::parse(c)? {
                        insert_id(&mut b.pelas, c, p.id, p)?;
                    }
                }
                "CBUSH" => insert(&mut b.cbushes, c, Cbush::parse(c)?)?,
                "PBUSH" => insert(&mut b.pbushes, c, Pbush::parse(c)?)?,
                "CBAR" | "CBEAM" => insert(&mut b.cbars, c, Cbar::parse(c)?)?,
                "PBAR" => insert(&mut b.pbars, c, Pbar::parse(c)?)?,
                "PBARL" => insert(&mut b.pbars, c, beam_properties::parse_pbarl(c)?)?,
                "PBEAM" => insert(&mut b.pbars, c, beam_properties::parse_pbeam(c)?)?,
                "PBEAML" => insert(&mut b.pbars, c, beam_properties::parse_pbeaml(c)?)?,
                "RBE2" => insert(&mut b.rbe2s, c, Rbe2::parse(c)?)?,
                "RBAR" => insert(&mut b.rbars, c, Rbar::parse(c)?)?,
                "RBE3" => insert(&mut b.rbe3s, c, Rbe3::parse(c)?)?,
                "MPC" => b.mpcs.push(Mpc::parse(c)?),
                "CROD" | "CONROD" => insert(&mut b.rods, c, Rod::parse(c)?)?,
                "PROD" => insert(&mut b.prods, c, Prod::parse(c)?)?,
                "SPC1" | "SPC" => b.spcs.extend(Spc::parse(c)?),
                "SPCADD" | "MPCADD" => {
                    let sets = SetList::parse(c)?;
                    let map = if c.name == "SPCADD" {
                        &mut b.spcadds
                    } else {
                        &mut b.mpcadds
                    };
                    insert_id(map, c, sets.id, sets.ids)?;
                }
                "EIGRL" | "EIGR" => insert(&mut b.eigens, c, Eigen::parse(c)?)?,
                "CAERO1" => insert(&mut b.caero1s, c, Caero1::parse(c)?)?,
                "CAERO2" => insert(&mut b.caero2s, c, Caero2::parse(c)?)?,
                // A body's property: the body is named, not modelled (`body_notes`).
                "PAERO2" => {}
                "PAERO1" => insert(&mut b.paero1s, c, Paero1::parse(c)?)?,
                "AEFACT" => insert(&mut b.aefacts, c, Aefact::parse(c)?)?,
                "SPLINE1" | "SPLINE4" => insert(&mut b.splines, c, Spline::parse(c)?)?,
                "SPLINE2" | "SPLINE5" => insert(&mut b.spline2s, c, Spline2::parse(c)?)?,
                // MDLPRM's HDF5 output switches (HDF5, H5…) change no answer; others would.
                "MDLPRM" if is_output_mdlprm(c) => {
                    *ignored.entry("MDLPRM".to_string()).or_default() += 1;
                }
                "SET1" => insert(&mut b.set1s, c, SetList::parse(c)?)?,
                "SET2" => insert(&mut b.set2s, c, Set2::parse(c)?)?,
                "AELIST" => insert(&mut b.aelists, c, SetList::parse(c)?)?,
                "AEROS" => b.aeros = Some(Aeros::parse(c)?),
                "MKAERO1" | "MKAERO2" => b.mkaero.push(Mkaero::parse(c)?),
                // Read where they are used (crate::cards): AERO, FLFACT, FLUTTER.
                "AERO" | "FLFACT" | "FLUTTER" => {}
                "PARAM" => {
                    let name = c.field(0).to_ascii_uppercase();
                    if !HONOURED_PARAMS.contains(&name.as_str()) {
                        *ignored.entry(format!("PARAM,{name}")).or_default() += 1;
                    }
                    b.params.insert(name, c.field(1).to_string());
                }
                name if IGNORED_CARDS.contains(&name) => {
                    *ignored.entry(name.to_string()).or_default() += 1;
                }
                other => {
                    return Err(card_error(
                        c,
                        format!(
                            "asefin does not read {other} cards (it reads {}; plot cards {} are ignored); for elements asefin does not assemble, give Nastran's own modes: `asefin flutter DECK.bdf --modes sol103.pch`",
                            MODEL_CARDS.join(", "),
                            IGNORED_CARDS.join(", ")
                        ),
                    ));
                }
            }
        }
        for m in b.cmass2s.values_mut() {
            if let Some(pid) = m.pid {
                m.mass = *property(&b.pmasses, pid, &m.card, "PMASS")?;
            }
        }
        b.resolve_cord1(cord1s)?;
        b.ignored = ignored
            .into_iter()
            .map(|(n, count)| {
                if count > 1 {
                    format!("{n} ({count} cards)")
                } else {
                    n
                }
            })
            .collect();
        Ok(b)
    }

    /// Keeps the constraints a subcase selects: the SPC/SPC1 cards of set `spc` (or of the
    /// sets its SPCADD joins) and the MPC cards of set `mpc` (or its MPCADD's); `None` keeps
    /// none of that kind (Nastran applies only the sets the case control names; GRID PS stays).
    ///
    /// ```
    /// use asefin_nastran::{Deck, bulk::BulkData};
    /// let deck = Deck::parse("SPC1,1,3,7\nSPC1,2,4,7\nSPCADD,9,1,2\nSPC1,5,6,7\n", "c.bdf").unwrap();
    /// let mut bulk = BulkData::from_deck(&deck).unwrap();
    /// bulk.select_constraint_sets(Some(9), None).unwrap();
    /// assert_eq!(bulk.spcs.iter().map(|s| s.sid).collect::<Vec<_>>(), vec![1, 2]);
    /// ```
    ///
    /// # Errors
    /// [`NastranError::Card`] when a selected set has no card (named as the case control's
    /// request).
    pub fn select_constraint_sets(&mut self, spc: Option<i64>, mpc: Option<i64>) -> Result<()> {
        let sets = |id: Option<i64>, adds: &BTreeMap<i64, Vec<i64>>| -> Vec<i64> {
            match id {
                None => Vec::new(),
                Some(id) => adds.get(&id).cloned().unwrap_or_else(|| vec![id]),
            }
        };
        let (spc_sets, mpc_sets) = (sets(spc, &self.spcadds), sets(mpc, &self.mpcadds));
        for (kind, id, wanted, present) in [
            (
                "SPC",
                spc,
                &spc_sets,
                self.spcs.iter().map(|s| s.sid).collect::<Vec<_>>(),
            ),
            (
                "MPC",
                mpc,
                &mpc_sets,
                self.mpcs.iter().map(|m| m.sid).collect(),
            ),
        ] {
            if let Some(missing) = wanted.iter().find(|w| !present.contains(w)) {
                return Err(NastranError::Card {
                    file: self
                        .grids
                        .values()
                        .next()
                        .map(|g| g.card.file.clone())
                        .unwrap_or_default(),
                    line: 0,
                    card: format!("case control {kind} = {}", id.unwrap_or(0)),
                    message: format!("no {kind} card of set {missing} in the bulk data"),
                });
            }
        }
        self.spcs.retain(|s| spc_sets.contains(&s.sid));
        self.mpcs.retain(|m| mpc_sets.contains(&m.sid));
        Ok(())
    }

    /// Origin and unit axes (rows) in the basic system of coordinate system `cid` (0 = basic):
    /// its points A, B, C taken to the basic system through its reference system (of any
    /// kind); `card` is the card that names `cid` (for errors).
    ///
    /// # Errors
    /// [`NastranError::Card`] naming `card` when `cid` is not a CORD2R/C/S of the deck or its
    /// chain does not end at the basic system within 32 links.
    pub fn basic_axes(&self, cid: i64, card: &Card) -> Result<([f64; 3], [[f64; 3]; 3])> {
        self.basic_axes_within(cid, card, 0)
    }

    fn basic_axes_within(
        &self,
        cid: i64,
        card: &Card,
        depth: usize,
    ) -> Result<([f64; 3], [[f64; 3]; 3])> {
        if cid == 0 {
            return Ok((
                [0.0; 3],
                [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            ));
        }
        if depth == 32 {
            return Err(card_error(
                card,
                "coordinate-system reference chain longer than 32 (a cycle?)",
            ));
        }
        let c = self.coords.get(&cid).ok_or_else(|| {
            card_error(
                card,
                format!("coordinate system {cid} is not a CORD1R/C/S or CORD2R/C/S of the deck"),
            )
        })?;
        let [a, b, p] = [c.a, c.b, c.c].map(|x| self.to_basic_within(x, c.rid, card, depth + 1));
        coords::axes_from_points(a?, b?, p?, &c.card)
    }

    /// Point `x` of system `cp` (its own kind of coordinates) in the basic system (`card`
    /// names `cp`, for errors).
    ///
    /// # Errors
    /// As [`BulkData::basic_axes`].
    pub fn to_basic(&self, x: [f64; 3], cp: i64, card: &Card) -> Result<[f64; 3]> {
        self.to_basic_within(x, cp, card, 0)
    }

    fn to_basic_within(&self, x: [f64; 3], cp: i64, card: &Card, depth: usize) -> Result<[f64; 3]> {
        if cp == 0 {
            return Ok(x);
        }
        let (o, e) = self.basic_axes_within(cp, card, depth)?;
        let r = self.coords[&cp].kind.to_rectangular(x);
        Ok([0, 1, 2].map(|k| o[k] + r[0] * e[0][k] + r[1] * e[1][k] + r[2] * e[2][k]))
    }

    /// The displacement axes (rows, in the basic system) of system `cd` at the point
    /// `position` (basic): a rectangular system's axes, or the local e_R, e_θ, e_z (cylindrical)
    /// and e_R, e_θ, e_φ (spherical) there.
    ///
    /// # Errors
    /// As [`BulkData::basic_axes`].
    pub fn displacement_axes(
        &self,
        cd: i64,
        position: [f64; 3],
        card: &Card,
    ) -> Result<[[f64; 3]; 3]> {
        let (o, e) = self.basic_axes(cd, card)?;
        let Some(system) = self.coords.get(&cd) else {
            return Ok(e);
        };
        let d = [0, 1, 2].map(|k| position[k] - o[k]);
        let r = e.map(|row| row[0] * d[0] + row[1] * d[1] + row[2] * d[2]);
        let local = system.kind.local_axes(r);
        Ok(local.map(|l| [0, 1, 2].map(|k| l[0] * e[0][k] + l[1] * e[1][k] + l[2] * e[2][k])))
    }

    /// Places the CORD1R/C/S systems `pending` as CORD2s through their grids' basic positions,
    /// in as many passes as the grids' own systems need (a grid may lie in another CORD1).
    ///
    /// # Errors
    /// [`NastranError::Card`] naming the CORD1 card for a grid that is not a GRID of the deck,
    /// a duplicate system id, collinear grids, or systems that place each other's grids.
    fn resolve_cord1(&mut self, mut pending: Vec<coords::Cord1>) -> Result<()> {
        while !pending.is_empty() {
            let before = pending.len();
            let mut waiting = Vec::new();
            let mut first_error = None;
            for system in pending {
                let mut placed = Vec::with_capacity(3);
                for g in system.grids {
                    let grid = self.grids.get(&g).ok_or_else(|| {
                        card_error(&system.card, format!("G = {g} is not a GRID of the deck"))
                    })?;
                    match self.to_basic(grid.x, grid.cp, &grid.card) {
                        Ok(x) => placed.push(x),
                        Err(e) => {
                            first_error.get_or_insert(e);
                            break;
                        }
                    }
                }
                if placed.len() < 3 {
                    waiting.push(system);
                    continue;
                }
                let cord = Cord2r {
                    id: system.id,
                    rid: 0,
                    kind: system.kind,
                    a: placed[0],
                    b: placed[1],
                    c: placed[2],
                    card: system.card.clone(),
                };
                cord.axes()?;
                insert_id(&mut self.coords, &system.card, system.id, cord)?;
            }
            if waiting.len() == before
                && let Some(e) = first_error
            {
                return Err(e);
            }
            pending = waiting;
        }
        Ok(())
    }

    /// PARAM `name` as a real number, `None` when absent.
    ///
    /// # Errors
    /// [`NastranError::Card`] when the value is not a number.
    pub fn param_real(&self, name: &str) -> Result<Option<f64>> {
        match self.params.get(name) {
            None => Ok(None),
            Some(v) => parse_real(v).map(Some).ok_or_else(|| NastranError::Card {
                file: Default::default(),
                line: 0,
                card: format!("PARAM {name}"),
                message: format!("value {v:?} is not a number"),
            }),
        }
    }
}

/// The model cards [`BulkData::from_deck`] types.
pub const MODEL_CARDS: &[&str] = &[
    "GRID", "CORD2R", "CORD2C", "CORD2S", "CQUAD4", "CTRIA3", "PSHELL", "PCOMP", "MAT1", "MAT8",
    "CONM1", "CONM2", "CMASS1", "CMASS2", "CMASS3", "CMASS4", "PMASS", "SPOINT", "CORD1R",
    "CORD1C", "CORD1S", "CELAS1", "CELAS3", "CELAS4", "CELAS2", "PELAS", "CBUSH", "PBUSH", "CBAR",
    "PBAR", "PBARL", "CBEAM", "PBEAM", "PBEAML", "CROD", "CONROD", "PROD", "RBE2", "RBAR", "RBE3",
    "MPC", "MPCADD", "SPC1", "SPC", "SPCADD", "EIGRL", "EIGR", "CAERO1", "CAERO2", "PAERO1",
    "PAERO2", "AEFACT", "SPLINE1", "SPLINE2", "SPLINE4", "SPLINE5", "SET1", "SET2", "AELIST",
    "AERO", "AEROS", "MKAERO1", "MKAERO2", "FLFACT", "FLUTTER", "TABDMP1", "PARAM",
];

/// Whether an MDLPRM card sets only HDF5 output switches (`HDF5`, `H5…` names), which change
/// no answer.
fn is_output_mdlprm(c: &Card) -> bool {
    let names: Vec<&str> = c.fields.iter().step_by(2).map(|f| f.trim()).collect();
    !names.is_empty()
        && names.iter().all(|n| {
            let n = n.to_ascii_uppercase();
            n.is_empty() || n == "HDF5" || n.starts_with("H5")
        })
}

/// Typed cards that carry their id.
trait HasId {
    fn id(&self) -> i64;
}

fn insert<T: HasId>(map: &mut BTreeMap<i64, T>, c: &Card, value: T) -> Result<()> {
    let id = value.id();
    insert_id(map, c, id, value)
}

fn insert_id<T>(map: &mut BTreeMap<i64, T>, c: &Card, id: i64, value: T) -> Result<()> {
    if map.insert(id, value).is_some() {
        return Err(card_error(c, format!("duplicate id {id}")));
    }
    Ok(())
}

/// The error of card `c`: `file:line: card NAME ID: message`.
/// The most ids one `THRU` range may expand to (a deck of a fin has thousands of grids; a
/// typo such as `1 THRU 1000000000` would otherwise allocate gigabytes).
pub const MAX_THRU_IDS: i64 = 1_000_000;

/// The ids `a + 1 ..= b` of `a THRU b` on card `c`, refused when the range decreases or holds
/// more than [`MAX_THRU_IDS`] ids.
pub(crate) fn thru_range(c: &Card, a: i64, b: i64) -> Result<std::ops::RangeInclusive<i64>> {
    if b < a {
        return Err(card_error(c, format!("THRU range {a} to {b} decreases")));
    }
    if b.saturating_sub(a) > MAX_THRU_IDS {
        return Err(card_error(
            c,
            format!("THRU range {a} to {b} holds more than {MAX_THRU_IDS} ids"),
        ));
    }
    Ok(a + 1..=b)
}

/// The property `pid` of card `c` in `table` (the deck's `kind` cards: "PROD", "PELAS", …),
/// or an error on `c` that names the missing property.
pub(crate) fn property<'a, P>(
    table: &'a BTreeMap<i64, P>,
    pid: i64,
    c: &Card,
    kind: &str,
) -> Result<&'a P> {
    table
        .get(&pid)
        .ok_or_else(|| card_error(c, format!("property {pid} is not a {kind} of the deck")))
}

pub(crate) fn card_error(c: &Card, message: impl Into<String>) -> NastranError {
    NastranError::Card {
        file: c.file.clone(),
        line: c.line,
        card: format!("{} {}", c.name, c.field(0)).trim().to_string(),
        message: message.into(),
    }
}

/// Field readers with the card's errors (`i` is the 0-based data field, field i + 2).
pub(crate) trait Fields {
    /// A required integer.
    fn req_int(&self, i: usize, what: &str) -> Result<i64>;
    /// An optional integer, `default` when blank.
    fn int_or(&self, i: usize, default: i64) -> Result<i64>;
    /// A required real.
    fn req_real(&self, i: usize, what: &str) -> Result<f64>;
    /// An optional real, `default` when blank.
    fn real_or(&self, i: usize, default: f64) -> Result<f64>;
    /// Integers of fields `from..`, `THRU` ranges expanded, blanks skipped.
    fn id_list(&self, from: usize) -> Result<Vec<i64>>;
}

impl Fields for Card {
    fn req_int(&self, i: usize, what: &str) -> Result<i64> {
        self.int(i)?
            .ok_or_else(|| card_error(self, format!("field {} ({what}) is blank", i + 2)))
    }
    fn int_or(&self, i: usize, default: i64) -> Result<i64> {
        Ok(self.int(i)?.unwrap_or(default))
    }
    fn req_real(&self, i: usize, what: &str) -> Result<f64> {
        self.real(i)?
            .ok_or_else(|| card_error(self, format!("field {} ({what}) is blank", i + 2)))
    }
    fn real_or(&self, i: usize, default: f64) -> Result<f64> {
        Ok(self.real(i)?.unwrap_or(default))
    }
    fn id_list(&self, from: usize) -> Result<Vec<i64>> {
        let mut out = Vec::new();
        let mut i = from;
        while i < self.fields.len() {
            let f = self.field(i);
            if f.eq_ignore_ascii_case("THRU") {
                let (Some(&a), Some(b)) = (out.last(), self.int(i + 1)?) else {
                    return Err(card_error(self, "THRU needs an id on both sides"));
                };
                out.extend(thru_range(self, a, b)?);
                i += 2;
                continue;
            }
            if let Some(v) = self.int(i)? {
                out.push(v);
            }
            i += 1;
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests;
