//! asefin's own fin model from a Nastran deck: the finite-element structure (a general
//! [`Mesh`] of the deck's CQUAD4 plates, its PSHELL/MAT1 or PCOMP/MAT8 plate law, CONM2 point
//! masses, the hinge spring and the root's rigid tie), the doublet-lattice boxes (CAERO1), the
//! spline check (SPLINE1/SPLINE4 on every plate grid), the Mach and reduced-frequency lists
//! (MKAERO1/MKAERO2), the reference chord and density (AERO) and the flutter conditions
//! (FLUTTER/FLFACT).
//!
//! # Where the actuator acts ([`DeckOptions`])
//!
//! - `hinge_spring = E`: the scalar spring (CELAS1/CELAS2, component 5 at both ends) or bush
//!   (CBUSH, K5) between the shaft top S and the transmission output B. S is the independent
//!   grid of the RBE2 that ties the fin root (dependent components 3, 4, 5); its x is the hinge
//!   axis. Springs from S to ground (or to B, which is clamped for the elastic modes) in
//!   component 4 and 3 (CELAS, or CBUSH K4 and K3) are the shaft's bending and translational
//!   stiffnesses; a component of S constrained by SPC/SPC1 is rigid.
//!   The spindle may also be a beam: CBAR/PBAR (with MAT1) from S down the hinge axis (basic y)
//!   to B, orientation by X1–X3 or G0 (`hinge_spring` may name the bar itself). Its
//!   Euler–Bernoulli/St-Venant stiffness and its mass (consistent or lumped, as the plate's) are
//!   condensed onto (w_s, θx_s, θy_s, θ_b) with B's other components held (S's in-plane
//!   components condensed unless SPC'd): torsion GJ/L, plunge 12EI/L³ and roll 4EI/L join the
//!   shaft's springs, the coupling 6EI/L² and the mass go to [`FinDeck::spindle`]. Offsets
//!   (W1A–W3B), pin flags, PBAR K1/K2 (shear flexibility), I12 and NSM are refused.
//! - `hinge_grid = B`: no spring; the RBE2 ties the root directly to the transmission output B
//!   (asefin's root clamped to the transmission output, `[shaft]` absent).
//! - neither: a **pure flutter model**. The root is the plate grids constrained by SPC/SPC1 or
//!   GRID PS in components 3, 4 and 5; asefin clamps them as it clamps a root edge without a
//!   shaft (the hinge coordinate, a rotation about the root leading edge, stays held: no
//!   result of the hinge-held flutter analysis depends on it).
//!
//! # What the builder takes and what it refuses
//!
//! The deck is read in SI units (m, kg, s, N; PARAM,WTMASS multiplies every mass and density).
//! Coordinates are moved so that asefin's origin is the CAERO1 root leading edge P1 (or, without
//! aerodynamics, the root grid with the smallest x); asefin grid and element numbers are the
//! deck's ids in increasing order, 1-based ([`FinDeck::grid_ids`]). Every SPC/SPC1 card applies
//! (the case control is not read), as does the first EIGRL/EIGR and FLUTTER card.
//!
//! The plate mass is Nastran's choice: PARAM,COUPMASS,1 (any value > 0) takes the consistent
//! MITC4 mass (with rotary inertia), no PARAM,COUPMASS (or a value ≤ 0) Nastran's default
//! lumped mass, translational only at the grids with the plate rotations massless
//! ([`MassMatrix::Lumped`]: corner a carries ∫ m N_a dA); [`DeckOptions::consistent_mass`]
//! takes the consistent mass in its place. CONM2 masses and inertias are the same either way.
//! PARAM,G becomes the modal damping ratio ζ = G/2 of every elastic mode (the equivalent
//! viscous damping at resonance; PARAM,KDAMP does not change this); without PARAM,G or TABDMP1
//! the plate's MAT1 GE does the same (ζ = GE/2), and with them it is noted as not added.
//! PSHELL: bending and shear from MID2, the mass from MID1's density (Nastran's structural mass
//! is the membrane material's), MID3 blank (Nastran rigid in transverse shear) noted, a MID3
//! of another shear modulus refused; a MAT8 without G1Z/G2Z (Nastran: rigid in transverse
//! shear) takes G12, noted. A CTRIA3 is the MITC4 element with its last edge collapsed
//! (`plate` module docs). Refused: a CBAR anywhere but the spindle, offsets
//! (ZOFFS, CONM2 offsets), membrane-only shells,
//! 12I/T³ ≠ 1, non-structural mass, TS/T ≠ 5/6, more than one CAERO1, bodies (PAERO1 B1–B6),
//! non-uniform AEFACT divisions and splines that do not join every plate grid to every box.

use crate::bulk::BulkData;
use crate::cards::Deck;
use crate::error::{NastranError, Result};
use asefin_modal::{
    FinStructure, MassMatrix, Mesh, PlateLaw, PointMass, Shaft, ShaftMatrices, Thickness,
};
use std::path::{Path, PathBuf};

mod aero;
mod external;
mod hinge;
mod plate;
pub mod sections;
mod spindle;

pub use aero::{DeckAero, FlutterCondition};
pub use external::{
    CARDS_WITH_EXTERNAL_MODES, ExternalModesFin, HingeDof, keep_cards_with_external_modes,
};

/// Where the actuator acts and how the deck's mass is taken (module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DeckOptions {
    /// Element id of the hinge spring (CELAS1/CELAS2/CBUSH) between the shaft top and the
    /// transmission output.
    pub hinge_spring: Option<i64>,
    /// Grid id of the transmission output the fin root is tied to (no spring).
    pub hinge_grid: Option<i64>,
    /// Take the consistent plate mass for a deck that asks for Nastran's lumped mass (no
    /// PARAM,COUPMASS,1).
    pub consistent_mass: bool,
    /// Mass moment of inertia J_s of the shaft about its axis [kg·m²] (asefin's uniform
    /// torsion rod between the shaft top and the transmission output, which a deck's
    /// concentrated masses cannot express; 0 = a massless shaft).
    pub shaft_inertia: f64,
}

/// How the deck's hinge was identified.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HingeSource {
    /// The hinge spring element and its shaft-top and transmission-output grids.
    Spring {
        /// The spring's element id.
        element: i64,
        /// The shaft-top grid S (the root tie's independent grid).
        shaft_top: i64,
        /// The transmission-output grid B.
        output: i64,
    },
    /// The root tied directly to the transmission-output grid.
    Grid(i64),
    /// No hinge: a pure flutter model with the root clamped.
    None,
}

/// asefin's fin model built from a deck.
#[derive(Debug, Clone, PartialEq)]
pub struct FinDeck {
    /// The deck's top file.
    pub file: PathBuf,
    /// The plate mesh (asefin coordinates: origin at the CAERO1 root leading edge) \[m\].
    pub mesh: Mesh,
    /// Deck id of each asefin grid (index = asefin grid id − 1).
    pub grid_ids: Vec<i64>,
    /// Deck id of each asefin element (index = asefin element id − 1).
    pub element_ids: Vec<i64>,
    /// What the plate is made of.
    pub plate: PlateLaw,
    /// Plate thickness (uniform, or per element) \[m\].
    pub thickness: Thickness,
    /// The plate's element mass: lumped (no PARAM,COUPMASS,1) or consistent.
    pub mass: MassMatrix,
    /// The hinge shaft (`None`: root tied to the transmission output, or clamped).
    pub shaft: Option<Shaft>,
    /// The spindle bars' (CBAR/PBAR) plunge–roll coupling and mass on the shaft top, beyond
    /// the torsion, plunge and roll springs they add to `shaft`.
    pub spindle: Option<ShaftMatrices>,
    /// CONM2 masses at plate grids (asefin grid ids).
    pub point_masses: Vec<PointMass>,
    /// Hinge axis x in asefin coordinates \[m\].
    pub hinge_x: f64,
    /// How the hinge was found.
    pub hinge: HingeSource,
    /// The deck point (basic system) at asefin's origin \[m\].
    pub origin: [f64; 3],
    /// Elastic modes requested by EIGRL/EIGR (ND).
    pub mode_count: Option<usize>,
    /// Modal damping ratio ζ = G/2 from PARAM,G [-].
    pub damping_ratio: Option<f64>,
    /// The card that gave [`FinDeck::damping_ratio`], for the outputs that state the damping
    /// flown (`PARAM,G = 0.02`, `TABDMP1 7`, `MAT1 GE = 0.03`).
    pub damping_source: Option<String>,
    /// The aerodynamics (CAERO1 …), when the deck has them.
    pub aero: Option<DeckAero>,
    /// The flutter conditions (FLUTTER/FLFACT), when the deck has them.
    pub flutter: Vec<FlutterCondition>,
    /// Cards and PARAMs read and ignored, one line each.
    pub ignored: Vec<String>,
    /// What asefin takes differently from Nastran for this deck, one line each.
    pub notes: Vec<String>,
}

impl FinDeck {
    /// Reads the deck at `path` (and its includes) and builds the fin.
    ///
    /// ```
    /// use asefin_nastran::fin::{DeckOptions, FinDeck};
    /// let deck = "PARAM,COUPMASS,1\nMAT1,1,7.e10,,.3,2800.\nPSHELL,1,1,.002,1,,1\n\
    ///     GRID,1,,0.,0.,0.\nGRID,2,,.1,0.,0.\nGRID,3,,.1,.1,0.\nGRID,4,,0.,.1,0.\n\
    ///     CQUAD4,1,1,1,2,3,4\nSPC1,1,345,1,2\nEIGRL,1,,,3\n";
    /// let fin = FinDeck::parse(deck, "plate.bdf", &DeckOptions::default()).unwrap();
    /// assert_eq!((fin.mesh.grid_count(), fin.mode_count), (4, Some(3)));
    /// assert_eq!(fin.mesh.root_grids(), &[0, 1]);
    /// let modes = fin.structure().unwrap().modal_model(3, 0.0).unwrap();
    /// assert!(modes.elastic_frequencies_hz()[0] > 0.0);
    /// ```
    ///
    /// # Errors
    /// [`NastranError::Io`] for an unreadable file, [`NastranError::Card`] for a card that is
    /// malformed, unknown, or outside what the builder takes (module docs).
    pub fn read(path: impl AsRef<Path>, options: &DeckOptions) -> Result<Self> {
        let path = path.as_ref();
        Self::from_deck(&Deck::read(path)?, path, options)
    }

    /// As [`FinDeck::read`] on deck text (`file` names it in errors).
    ///
    /// # Errors
    /// As [`FinDeck::read`].
    pub fn parse(text: &str, file: impl AsRef<Path>, options: &DeckOptions) -> Result<Self> {
        let file = file.as_ref();
        Self::from_deck(&Deck::parse(text, file)?, file, options)
    }

    /// Builds the fin from a read deck (`file`: the top file, for errors about absent cards).
    ///
    /// # Errors
    /// As [`FinDeck::read`].
    pub fn from_deck(deck: &Deck, file: &Path, options: &DeckOptions) -> Result<Self> {
        let bulk = BulkData::from_deck(deck)?;
        refuse_stick_cards(&bulk)?;
        let ctx = Context {
            bulk: &bulk,
            file,
            options,
        };
        // A slender body is named (or, splined, refused) before the panel is read.
        let mut notes = bulk.body_notes()?;
        let basic = ctx.basic_coordinates()?;
        let aero_cards = aero::caero(&ctx)?;
        let plate = plate::plate(&ctx, &mut notes)?;
        plate.check_solid()?;
        let hinge = hinge::hinge(&ctx, &plate, &basic)?;
        let origin = match &aero_cards {
            Some(c) => c.p1,
            None => hinge.root_leading_edge,
        };
        let mut index = std::collections::BTreeMap::new();
        for (i, id) in plate.grid_ids.iter().enumerate() {
            index.insert(*id, i);
        }
        let grids: Vec<[f64; 3]> = plate
            .grid_ids
            .iter()
            .map(|id| {
                let p = basic[id];
                [p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]]
            })
            .collect();
        let root = hinge.root.iter().map(|g| index[g]).collect();
        let elements = plate
            .elements
            .iter()
            .map(|e| e.map(|g| index[&g]))
            .collect();
        let mesh = Mesh::general(grids, elements, root).map_err(|e| ctx.absent("CQUAD4", e))?;
        let point_masses = plate::point_masses(&ctx, &index, &hinge.excluded_grids)?;
        let aero = aero_cards
            .map(|c| aero::deck_aero(&ctx, deck, &c, &plate.grid_ids))
            .transpose()?;
        let flutter = aero::flutter_conditions(&ctx, deck)?;
        let (damping_ratio, damping_source) =
            deck_damping(&ctx, plate.structural_damping, &mut notes)?;
        if let Some(kdamp) = bulk.params.get("KDAMP") {
            notes.push(format!(
                "PARAM,KDAMP,{kdamp}: asefin's modal damping is viscous (ζ = G/2) either way"
            ));
        }
        let mode_count = match bulk.eigens.values().next() {
            Some(e) => match e.count {
                Some(n) if n > 0 => Some(n as usize),
                Some(n) => return Err(ctx.at(&e.card, format!("ND = {n}: expected > 0"))),
                None => None,
            },
            None => None,
        };
        if bulk.eigens.len() > 1 {
            notes.push("several EIGRL/EIGR cards: the first is used".into());
        }
        if let Some(e) = bulk.eigens.values().next()
            && e.range_hz.iter().any(Option::is_some)
        {
            notes.push(format!(
                "{} {}: the frequency range V1-V2 is not applied; asefin keeps the lowest {} modes",
                e.card.name,
                e.id,
                e.count
                    .map_or("[modes] count (default 5)".to_string(), |n| n.to_string())
            ));
        }
        let wtmass = bulk.param_real("WTMASS")?.unwrap_or(1.0);
        if wtmass != 1.0 {
            notes.push(format!(
                "PARAM,WTMASS,{wtmass}: the deck's masses are scaled to SI masses, but its lengths and forces must already be in m and N (the model file, the flight condition and the actuator are SI)"
            ));
        }
        let spc_sets: std::collections::BTreeSet<i64> = bulk.spcs.iter().map(|s| s.sid).collect();
        if spc_sets.len() > 1 {
            notes.push(format!(
                "SPC sets {spc_sets:?}: the case control is not read, so every set is applied"
            ));
        }
        for name in ["LMODES", "LFREQ", "HFREQ"] {
            if let Some(v) = bulk.params.get(name) {
                notes.push(format!(
                    "PARAM,{name},{v} is not applied: asefin's flutter uses every mode it keeps"
                ));
            }
        }
        Ok(Self {
            file: file.to_path_buf(),
            mesh,
            grid_ids: plate.grid_ids,
            element_ids: plate.element_ids,
            plate: plate.law,
            thickness: plate.thickness,
            mass: plate.mass,
            shaft: hinge.shaft,
            spindle: hinge.spindle,
            point_masses,
            hinge_x: hinge.hinge_x - origin[0],
            hinge: hinge.source,
            origin,
            mode_count,
            damping_ratio,
            damping_source,
            aero,
            flutter,
            ignored: bulk.ignored.clone(),
            notes,
        })
    }

    /// The finite-element structure (asefin-modal's [`FinStructure`]) of the deck.
    ///
    /// # Errors
    /// asefin-modal's checks of the mesh, plate law, thickness, shaft and masses.
    pub fn structure(&self) -> asefin_modal::Result<FinStructure> {
        let fin = FinStructure::from_mesh_with_mass(
            self.mesh.clone(),
            self.plate.clone(),
            &self.thickness,
            self.shaft,
            &self.point_masses,
            self.hinge_x,
            self.mass,
        )?;
        match &self.spindle {
            Some(extra) => fin.with_shaft_matrices(extra),
            None => Ok(fin),
        }
    }

    /// Whether the deck has a hinge (a spring or a transmission-output grid); `false` for a
    /// pure flutter model.
    pub fn has_hinge(&self) -> bool {
        self.hinge != HingeSource::None
    }
}

/// The deck's modal damping ratio and the card it came from: a TABDMP1 constant in frequency
/// (CRIT or G), else PARAM,G (ζ = G/2), else the plate's MAT1 GE (`plate_ge`; ζ = GE/2); what
/// asefin takes differently from Nastran is noted.
fn deck_damping(
    ctx: &Context<'_>,
    plate_ge: Option<f64>,
    notes: &mut Vec<String>,
) -> Result<(Option<f64>, Option<String>)> {
    let bulk = ctx.bulk;
    let mut damping_source = None;
    let damping_ratio = match bulk.tabdmp1s.values().next() {
        Some(t) => {
            damping_source = Some(format!("TABDMP1 {}", t.id));
            let zeta = t.uniform_damping_ratio().ok_or_else(|| {
                ctx.at(
                    &t.card,
                    "asefin's modal damping is one ratio: a CRIT or G table constant in frequency",
                )
            })?;
            notes.push(format!(
                "TABDMP1 {}: modal damping ratio {zeta} for every mode (the case control's SDAMP is not read{})",
                t.id,
                if bulk.params.contains_key("G") { "; PARAM,G is not used" } else { "" }
            ));
            if plate_ge.is_some_and(|ge| ge != 0.0) {
                notes.push(
                    "MAT1 GE of the plate is not used: the TABDMP1 gives the modal damping".into(),
                );
            }
            Some(zeta)
        }
        None => match (bulk.param_real("G")?, plate_ge) {
            (Some(g), ge) => {
                damping_source = Some(format!("PARAM,G = {g}"));
                if let Some(ge) = ge.filter(|&ge| ge != 0.0) {
                    notes.push(format!(
                        "MAT1 GE = {ge} of the plate is not added to PARAM,G = {g}: asefin's modal damping is one ratio, ζ = G/2"
                    ));
                }
                Some(0.5 * g)
            }
            (None, Some(ge)) if ge != 0.0 => {
                damping_source = Some(format!("MAT1 GE = {ge}"));
                notes.push(format!(
                    "MAT1 GE = {ge} of the plate: modal damping ratio ζ = GE/2 for every elastic mode (the plate's element damping K4 = GE·K at resonance; the springs' share is not separated)"
                ));
                Some(0.5 * ge)
            }
            _ => None,
        },
    };
    Ok((damping_ratio, damping_source))
}

/// The cards of a stick or general model that the plate-fin builder does not take (it ties
/// the root by one RBE2 and splines every plate grid to the boxes): an error naming the first.
fn refuse_stick_cards(bulk: &BulkData) -> Result<()> {
    let first = [
        bulk.rbars.values().next().map(|r| &r.card),
        bulk.rods.values().next().map(|r| &r.card),
        bulk.spline2s.values().next().map(|s| &s.card),
    ];
    match first.into_iter().flatten().next() {
        Some(card) => Err(crate::bulk::card_error(
            card,
            format!(
                "the plate-fin builder (a plate tied to its hinge) does not take {} cards; a stick or general model is read as a general structure (`asefin modes <deck>.bdf`)",
                card.name
            ),
        )),
        None => Ok(()),
    }
}

/// The plate of a deck read as the fin builder reads it (law, thickness, mass kind and every
/// check of [`plate`]), for the shells of the general structure ([`crate::structure`]), with
/// its notes.
pub(crate) fn deck_plate(bulk: &BulkData, file: &Path) -> Result<(plate::Plate, Vec<String>)> {
    let options = DeckOptions::default();
    let ctx = Context {
        bulk,
        file,
        options: &options,
    };
    let mut notes = Vec::new();
    let plate = plate::plate(&ctx, &mut notes)?;
    Ok((plate, notes))
}

/// What the parts of the builder share.
struct Context<'a> {
    bulk: &'a BulkData,
    file: &'a Path,
    options: &'a DeckOptions,
}

impl Context<'_> {
    /// An error about card `c`.
    fn at(&self, c: &crate::cards::Card, message: impl Into<String>) -> NastranError {
        crate::bulk::card_error(c, message)
    }

    /// An error about the reading option `key` (a `[structure]` key) that the deck contradicts.
    fn option(&self, key: &'static str, message: impl ToString) -> NastranError {
        NastranError::Option {
            file: self.file.to_path_buf(),
            key,
            message: message.to_string(),
        }
    }

    /// An error about the deck as a whole (a card that is missing, or a combination).
    fn absent(&self, card: &str, message: impl ToString) -> NastranError {
        NastranError::Card {
            file: self.file.to_path_buf(),
            line: 0,
            card: card.into(),
            message: message.to_string(),
        }
    }

    /// Every GRID in the basic system (CORD2R chains resolved); a displacement system CD ≠ 0
    /// is refused.
    fn basic_coordinates(&self) -> Result<std::collections::BTreeMap<i64, [f64; 3]>> {
        for id in self.bulk.grids.keys() {
            self.displacements_in_basic(*id)?;
        }
        self.basic_positions()
    }

    /// Every grid's position in the basic system, whatever its displacement system.
    fn basic_positions(&self) -> Result<std::collections::BTreeMap<i64, [f64; 3]>> {
        let mut out = std::collections::BTreeMap::new();
        for (id, g) in &self.bulk.grids {
            out.insert(*id, self.to_basic(g.x, g.cp, &g.card)?);
        }
        Ok(out)
    }

    /// An error unless grid `id` (when in the deck) gives its displacements in the basic
    /// system (CD = 0).
    fn displacements_in_basic(&self, id: i64) -> Result<()> {
        match self.bulk.grids.get(&id) {
            Some(g) if g.cd != 0 => Err(self.at(
                &g.card,
                format!(
                    "CD = {}: asefin takes displacements in the basic system only",
                    g.cd
                ),
            )),
            _ => Ok(()),
        }
    }

    /// Point `x` of system `cp` in the basic system.
    fn to_basic(&self, x: [f64; 3], cp: i64, card: &crate::cards::Card) -> Result<[f64; 3]> {
        self.bulk.to_basic(x, cp, card)
    }

    /// PARAM,WTMASS (1 when absent).
    fn wtmass(&self) -> Result<f64> {
        Ok(self.bulk.param_real("WTMASS")?.unwrap_or(1.0))
    }
}
