//! A Nastran deck solved as it is (SOL 103 normal modes, SOL 145 flutter; the command line's
//! `asefin modes DECK.bdf`, `asefin flutter DECK.bdf`): its
//! case control selects what runs, its general structure gives the modes, its CAERO1 panels
//! and splines the aerodynamics, its FLUTTER cards the conditions. No hinge and no fin are
//! assumed: a stick wing, a plate on springs or a free-free model flutters as the deck
//! defines it.
//!
//! Per subcase (the lines above the first SUBCASE apply to all, Nastran's rule): SPC and MPC
//! select the constraint sets (a deck without case control applies every SPC and MPC card),
//! METHOD the EIGRL/EIGR whose ND sets the mode count, PARAM,LMODES the modes the flutter
//! analysis keeps; FMETHOD the FLUTTER card (PK and PKNL: asefin's p-k over its FLFACT lists).
//! The modes are mass-normalized (M = I, K = diag ω²), the GAF the doublet lattice's at each
//! Mach number of the FLUTTER card, at the reduced frequencies of the nearest MKAERO Mach.
//!
//! SDAMP selects a TABDMP1 whose g(f) (G, CRIT or Q) is flown as viscous modal damping
//! c_i = g(f_i) ω_i (Nastran's PK with KDAMP = 1); without SDAMP the modes fly undamped.
//!
//! Errors: the readers' [`NastranError`]s; what the deck asks that asefin does not do, or a
//! subcase that selects what the bulk data lacks, is [`NastranError::Solution`] (naming the
//! file); the doublet lattice's and the p-k analysis' errors are carried as they are.
//!
//! Deviations from Nastran, said in the notes: Nastran augments the ND modes with residual
//! vectors before keeping LMODES; asefin computes LMODES eigenmodes instead. PARAM,G and
//! PARAM,KDAMP = −1 are refused rather than approximated.

use crate::aeroelastic::DeckAerodynamics;
use crate::bulk::BulkData;
use crate::case_control::{CaseControl, Subcase};
use crate::modes_file::NastranModes;
use crate::structure::DeckStructure;
use crate::{Deck, NastranError, Result};
use asefin_aero::GafTable;
use asefin_aero::dlm::compute_gaf_from_box_shapes;
use asefin_analysis::{
    FlutterSchedule, GafInterpolant, ModeLabels, PkOptions, PkProblem, ScheduleMethod,
    ScheduledFlutter, pk_schedule,
};
use asefin_core::Mat;
use asefin_modal::GridModes;
use std::path::{Path, PathBuf};

/// Velocities of the p-k sweep that answers a K or KE method FLUTTER card.
pub const K_METHOD_VELOCITIES: usize = 100;

/// Mode count without EIGRL/EIGR.
pub const DEFAULT_MODE_COUNT: usize = 10;

/// The schedule of FLUTTER card `id` of `deck`: its method (PK or PKNL), the FLFACT lists of
/// density ratios, Mach numbers and velocities, and the AERO card's RHOREF (deck units).
///
/// # Errors
/// [`NastranError::Card`] for a missing or malformed card, or a method other than PK and PKNL
/// (named with the card's file and line).
pub fn flutter_schedule(deck: &Deck, id: i64) -> Result<FlutterSchedule> {
    let card = crate::flutter(deck, id)?;
    let method = match card.method.as_str() {
        "PK" => ScheduleMethod::Pk,
        "PKNL" => ScheduleMethod::Pknl,
        other => {
            let c = deck
                .cards_named("FLUTTER")
                .find(|c| c.int(0).ok().flatten() == Some(id));
            return Err(NastranError::Card {
                file: c.map(|c| c.file.clone()).unwrap_or_default(),
                line: c.map_or(0, |c| c.line),
                card: format!("FLUTTER {id}"),
                message: format!("method {other:?}: asefin runs PK and PKNL only"),
            });
        }
    };
    Ok(FlutterSchedule {
        method,
        reference_density: crate::aero(deck)?.rhoref,
        density_ratios: crate::flfact(deck, card.density)?,
        machs: crate::flfact(deck, card.mach)?,
        velocities: crate::flfact(deck, card.velocity)?,
    })
}

/// The deck as read: its cards, typed bulk data and case control.
#[derive(Debug, Clone)]
pub struct GeneralDeck {
    /// The main file.
    pub path: PathBuf,
    /// Every bulk-data card (includes resolved).
    pub deck: Deck,
    /// The typed bulk data, every constraint set.
    pub bulk: BulkData,
    /// The case control.
    pub case_control: CaseControl,
    /// Nastran's own modes (`--modes FILE`), which replace the assembly of the structure.
    pub external: Option<ExternalModes>,
}

/// Nastran's normal modes read from a punch or f06 file, in place of the deck's assembly.
#[derive(Debug, Clone)]
pub struct ExternalModes {
    /// The file.
    pub path: PathBuf,
    /// Its eigenvalues, generalized masses and eigenvectors.
    pub modes: NastranModes,
    /// The structural cards not assembled (they are the file's business).
    pub not_assembled: Vec<String>,
}

/// The normal modes one subcase selects.
#[derive(Debug, Clone)]
pub struct SubcaseModes {
    /// The subcase.
    pub subcase: Subcase,
    /// Its general structure (its constraint sets only).
    pub structure: DeckStructure,
    /// Its bulk data, the constraint sets it selects only.
    pub bulk: BulkData,
    /// The modes (ND of its EIGRL/EIGR, or LMODES for flutter).
    pub modes: GridModes,
    /// The modes asked for.
    pub requested: usize,
    /// What was read in a way worth saying.
    pub notes: Vec<String>,
}

/// The flutter analysis of one subcase.
#[derive(Debug, Clone)]
pub struct SubcaseFlutter {
    /// The subcase and its modes.
    pub modes: SubcaseModes,
    /// Its FLUTTER card's schedule (deck units).
    pub schedule: FlutterSchedule,
    /// p-k over the schedule, group by group.
    pub results: Vec<ScheduledFlutter>,
    /// Reference semichord REFC/2 [deck length].
    pub semichord: f64,
    /// Whether AERO's SYMXZ mirrors the model.
    pub xz_symmetric: bool,
    /// Number of aerodynamic boxes (the mirror image not counted).
    pub box_count: usize,
    /// The FLUTTER card's METHOD as written (`PK`, `PKNL`, `K`, `KE`; the last two answered by
    /// p-k).
    pub card_method: String,
}

impl GeneralDeck {
    /// Reads the deck `path` and its case control.
    ///
    /// # Errors
    /// The readers' [`NastranError`]s, each naming the card, file and line.
    pub fn read(path: &Path) -> Result<Self> {
        let deck = Deck::read(path)?;
        let bulk = BulkData::from_deck(&deck)?;
        let case_control = CaseControl::read(path)?;
        Ok(Self {
            path: path.to_path_buf(),
            deck,
            bulk,
            case_control,
            external: None,
        })
    }

    /// Reads the deck `path` with Nastran's own modes from `modes` (a SOL 103 punch or f06
    /// file): only the deck's grids, panels, splines and flutter cards are read, so a structure
    /// asefin does not assemble (solid elements) flutters with asefin's aerodynamics.
    ///
    /// # Errors
    /// As [`GeneralDeck::read`], and the modes file's reader.
    pub fn read_with_modes(path: &Path, modes: &Path) -> Result<Self> {
        let mut deck = Deck::read(path)?;
        let not_assembled = crate::fin::keep_cards_with_external_modes(&mut deck);
        let bulk = BulkData::from_deck(&deck)?;
        let case_control = CaseControl::read(path)?;
        let file = NastranModes::read(modes)?;
        Ok(Self {
            path: path.to_path_buf(),
            deck,
            bulk,
            case_control,
            external: Some(ExternalModes {
                path: modes.to_path_buf(),
                modes: file,
                not_assembled,
            }),
        })
    }

    /// The viscous modal damping c_i = g(f_i) ω_i (M = I) of the subcase's SDAMP table
    /// (Nastran's PK with KDAMP = 1), none without SDAMP (noted either way).
    ///
    /// # Errors
    /// An SDAMP naming no TABDMP1, PARAM,KDAMP = −1 (the complex-stiffness form, not applied).
    fn modal_damping(&self, subcase: &Subcase, modes: &mut SubcaseModes) -> Result<Vec<f64>> {
        let n = modes.modes.eigenvalues.len();
        let Some(id) = subcase.sdamp else {
            modes.notes.push("no SDAMP: the modes fly undamped".into());
            return Ok(vec![0.0; n]);
        };
        let table = self.bulk.tabdmp1s.get(&id).ok_or_else(|| {
            NastranError::Solution(format!(
                "{}: subcase {}: SDAMP = {id}: no TABDMP1 {id} in the bulk data",
                self.path.display(),
                subcase.id
            ))
        })?;
        if self
            .bulk
            .params
            .get("KDAMP")
            .is_some_and(|v| v.trim().starts_with('-'))
        {
            return Err(NastranError::Solution(format!(
                "{}: PARAM,KDAMP = -1 (modal damping as complex stiffness): asefin's p-k takes the viscous form (KDAMP = 1): remove it",
                self.path.display()
            )));
        }
        let g: Vec<f64> = modes
            .modes
            .frequencies_hz()
            .iter()
            .map(|&f| table.damping_g_at(f))
            .collect();
        let (lo, hi) = g
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        modes.notes.push(format!(
            "SDAMP = {id}: TABDMP1 {id} ({}) gives g = {lo:.4} to {hi:.4} over the modes, flown as viscous damping g omega (KDAMP = 1)",
            table.kind
        ));
        Ok(modes
            .modes
            .eigenvalues
            .iter()
            .zip(&g)
            .map(|(l, g)| g * l.max(0.0).sqrt())
            .collect())
    }

    /// The p-k schedule of FLUTTER card `id` and the card's METHOD: PK and PKNL as written; K and KE (whose third
    /// FLFACT lists reduced frequencies) answered by p-k over [`K_METHOD_VELOCITIES`]
    /// velocities spanning U = ω b / k for the elastic modes kept and the listed k (noted).
    fn schedule(
        &self,
        id: i64,
        modes: &mut SubcaseModes,
        aero: &DeckAerodynamics,
    ) -> Result<(FlutterSchedule, String)> {
        let card = crate::flutter(&self.deck, id)?;
        if !matches!(card.method.as_str(), "K" | "KE") {
            let schedule = flutter_schedule(&self.deck, id)?;
            return Ok((schedule, card.method));
        }
        let ks: Vec<f64> = crate::flfact(&self.deck, card.velocity)?
            .iter()
            .map(|k| k.abs())
            .filter(|k| *k > 0.0)
            .collect();
        let rigid = modes.modes.rigid_body_count(1e-9);
        let omegas: Vec<f64> = modes.modes.eigenvalues[rigid.min(modes.modes.eigenvalues.len())..]
            .iter()
            .map(|l| l.max(0.0).sqrt())
            .filter(|w| *w > 0.0)
            .collect();
        let (Some(k_lo), Some(k_hi), Some(w_lo), Some(w_hi)) = (
            ks.iter().copied().reduce(f64::min),
            ks.iter().copied().reduce(f64::max),
            omegas.iter().copied().reduce(f64::min),
            omegas.iter().copied().reduce(f64::max),
        ) else {
            return Err(NastranError::Solution(format!(
                "{}: FLUTTER {id} ({}): no positive reduced frequency in FLFACT {} or no elastic mode",
                self.path.display(),
                card.method,
                card.velocity
            )));
        };
        let b = aero.reference_semichord;
        let (v_lo, v_hi) = (w_lo * b / k_hi, w_hi * b / k_lo);
        let n = K_METHOD_VELOCITIES;
        modes.notes.push(format!(
            "FLUTTER {id} is a {} method card: answered by p-k over {n} velocities {v_lo:.4} to {v_hi:.4} (U = omega b / k for the elastic modes kept and k = {k_lo} to {k_hi} of FLFACT {})",
            card.method, card.velocity
        ));
        let schedule = FlutterSchedule {
            method: ScheduleMethod::Pk,
            reference_density: crate::aero(&self.deck)?.rhoref,
            density_ratios: crate::flfact(&self.deck, card.density)?,
            machs: crate::flfact(&self.deck, card.mach)?,
            velocities: (0..n)
                .map(|i| v_lo + (v_hi - v_lo) * i as f64 / (n - 1) as f64)
                .collect(),
        };
        Ok((schedule, card.method))
    }

    /// The modes of the file, on the grids of `structure`: the first `count` (all without),
    /// mass-normalized by the generalized masses when the file gives them.
    fn external_modes(
        &self,
        external: &ExternalModes,
        structure: &DeckStructure,
        count: Option<usize>,
    ) -> Result<GridModes> {
        let file = &external.modes;
        // A punch file carries no generalized masses: its vectors must be mass-normalized.
        if file.generalized_masses.is_none()
            && let Some(e) = self
                .bulk
                .eigens
                .values()
                .find(|e| !e.norm.is_empty() && !e.norm.eq_ignore_ascii_case("MASS"))
        {
            return Err(NastranError::Solution(format!(
                "{}: EIGRL/EIGR {} normalizes the modes by {}: a punch file's vectors must be mass-normalized (NORM = MASS), or give the f06 with its generalized masses",
                external.path.display(),
                e.id,
                e.norm
            )));
        }
        let n = count.map_or(file.eigenvalues.len(), |c| c.min(file.eigenvalues.len()));
        // Every grid a spline carries must have its vector in the file.
        for set in self
            .bulk
            .splines
            .values()
            .map(|s| s.setg)
            .chain(self.bulk.spline2s.values().map(|s| s.setg))
        {
            if let Some(missing) = self
                .bulk
                .set1s
                .get(&set)
                .and_then(|s| s.ids.iter().find(|id| !file.shapes.contains_key(id)))
            {
                return Err(NastranError::Solution(format!(
                    "{}: grid {missing} of SET1 {set} has no eigenvector in the modes file",
                    external.path.display()
                )));
            }
        }
        let shapes = Mat::from_fn(6 * structure.grid_ids.len(), n, |row, m| {
            let (g, c) = (row / 6, row % 6);
            let scale = file
                .generalized_masses
                .as_ref()
                .map_or(1.0, |gm| 1.0 / gm[m].sqrt());
            file.shapes
                .get(&structure.grid_ids[g])
                .map_or(0.0, |v| v[m][c] * scale)
        });
        Ok(GridModes {
            eigenvalues: file.eigenvalues[..n].to_vec(),
            shapes,
            shift: 0.0,
            auto_held: Vec::new(),
        })
    }

    /// The modes of `subcase`: its constraint sets, its METHOD's count (or `count`).
    ///
    /// # Errors
    /// A selected set or METHOD missing from the bulk data, the structure's errors.
    pub fn modes(&self, subcase: &Subcase, count: Option<usize>) -> Result<SubcaseModes> {
        let mut bulk = self.bulk.clone();
        let mut notes = Vec::new();
        if self.external.is_some() {
            // The constraints are in the modes already.
        } else if self.case_control.present {
            bulk.select_constraint_sets(subcase.spc, subcase.mpc)?;
        } else if !bulk.spcs.is_empty() || !bulk.mpcs.is_empty() {
            notes.push(
                "no case control: every SPC and MPC card of the bulk data applies".to_string(),
            );
        }
        let structure = DeckStructure::from_bulk(&bulk, &self.path)?;
        if let Some(external) = &self.external {
            let modes = self.external_modes(external, &structure, count)?;
            notes.push(format!(
                "the modes are Nastran's, from {} ({} of them); not assembled: {}",
                external.path.display(),
                modes.eigenvalues.len(),
                if external.not_assembled.is_empty() {
                    "no card".to_string()
                } else {
                    external.not_assembled.join(", ")
                }
            ));
            return Ok(SubcaseModes {
                subcase: subcase.clone(),
                requested: modes.eigenvalues.len(),
                structure,
                bulk,
                modes,
                notes,
            });
        }
        let eigen = match subcase.method {
            Some(id) => Some(bulk.eigens.get(&id).ok_or_else(|| {
                NastranError::Solution(format!(
                    "{}: case control METHOD = {id}: no EIGRL or EIGR {id} in the bulk data",
                    self.path.display()
                ))
            })?),
            None => bulk.eigens.values().next(),
        };
        let nd = eigen
            .and_then(|e| e.count)
            .and_then(|n| usize::try_from(n).ok())
            .unwrap_or(DEFAULT_MODE_COUNT);
        if let Some(e) =
            eigen.filter(|e| e.count.is_none() && e.range_hz.iter().any(Option::is_some))
        {
            notes.push(format!(
                "EIGRL/EIGR {} gives a frequency range and no ND: asefin takes the {nd} lowest modes, not every mode in the range",
                e.id
            ));
        }
        let requested = count.unwrap_or(nd);
        let modes = structure
            .model
            .modes(requested)
            .map_err(|e| NastranError::Solution(format!("{}: {e}", self.path.display())))?;
        notes.extend(structure.notes.iter().cloned());
        Ok(SubcaseModes {
            subcase: subcase.clone(),
            structure,
            bulk,
            modes,
            requested,
            notes,
        })
    }

    /// The flutter analyses of every subcase with an FMETHOD (module docs).
    ///
    /// # Errors
    /// No subcase with FMETHOD, SDAMP or PARAM,G (refused), the readers', the doublet
    /// lattice's and the p-k analysis' errors.
    pub fn flutter(&self) -> Result<Vec<SubcaseFlutter>> {
        if self.bulk.param_real("G")?.is_some_and(|g| g != 0.0) {
            return Err(NastranError::Solution(format!(
                "{}: PARAM,G: asefin's flutter of a deck as it is takes modal damping from SDAMP and TABDMP1 only: remove it (or give the table)",
                self.path.display()
            )));
        }
        let subcases: Vec<Subcase> = self
            .case_control
            .subcases()
            .into_iter()
            .filter(|s| s.fmethod.is_some())
            .collect();
        let fmethod = |s: &Subcase| s.fmethod.unwrap_or(0);
        let implicit_fmethod = subcases.is_empty();
        let subcases = if subcases.is_empty() {
            // A deck without FMETHOD: its only FLUTTER card, as Nastran would need it named.
            let ids: Vec<i64> = self
                .deck
                .cards_named("FLUTTER")
                .filter_map(|c| c.int(0).ok().flatten())
                .collect();
            match ids.as_slice() {
                [id] => vec![Subcase {
                    fmethod: Some(*id),
                    ..self.case_control.subcases().remove(0)
                }],
                [] => {
                    return Err(NastranError::Solution(format!(
                        "{}: no FLUTTER card: asefin flutter runs the deck's FLUTTER/FLFACT request",
                        self.path.display()
                    )));
                }
                _ => {
                    return Err(NastranError::Solution(format!(
                        "{}: {} FLUTTER cards and no FMETHOD in the case control: name one by FMETHOD",
                        self.path.display(),
                        ids.len()
                    )));
                }
            }
        } else {
            subcases
        };
        let lmodes = self
            .bulk
            .params
            .get("LMODES")
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&n| n > 0);
        let mut out = Vec::new();
        // Subcases that select the same constraints and METHOD share their modes and splines
        // (the BAH wing's two subcases differ in FMETHOD only).
        let mut built: Vec<(SubcaseModes, DeckAerodynamics)> = Vec::new();
        for subcase in subcases {
            let same = |m: &SubcaseModes| {
                (m.subcase.spc, m.subcase.mpc, m.subcase.method)
                    == (subcase.spc, subcase.mpc, subcase.method)
            };
            let (mut modes, aero) = match built.iter().find(|(m, _)| same(m)) {
                Some((m, a)) => (
                    SubcaseModes {
                        subcase: subcase.clone(),
                        ..m.clone()
                    },
                    a.clone(),
                ),
                None => {
                    let mut m = self.modes(&subcase, lmodes)?;
                    let a = DeckAerodynamics::from_bulk(&m.bulk, &self.deck, &m.structure)?;
                    m.notes.extend(a.notes.iter().cloned());
                    if let Some(n) = lmodes {
                        m.notes.push(format!(
                            "PARAM,LMODES = {n}: the {n} lowest eigenmodes (Nastran keeps LMODES of the ND modes augmented with residual vectors)"
                        ));
                    }
                    built.push((m.clone(), a.clone()));
                    (m, a)
                }
            };
            let damping = self.modal_damping(&subcase, &mut modes)?;
            let (schedule, card_method) = self.schedule(fmethod(&subcase), &mut modes, &aero)?;
            for &mach in &schedule.machs {
                let (nearest, _) = aero.reduced_frequencies_at(mach);
                if (nearest - mach).abs() > 1e-9 {
                    modes.notes.push(format!(
                        "Mach {mach} of the FLUTTER card is not an MKAERO Mach number: asefin computes the doublet lattice at Mach {mach} itself, at the reduced frequencies of MKAERO Mach {nearest}"
                    ));
                }
            }
            if implicit_fmethod {
                modes.notes.push(format!(
                    "no FMETHOD in the case control: the deck's only FLUTTER card, {}, runs",
                    fmethod(&subcase)
                ));
            }
            let mut problem = DeckFlutterProblem::new(&modes.modes, &aero)?;
            problem.damping = damping;
            let results = pk_schedule::<_, NastranError>(
                |mach| problem.at_mach(mach),
                &schedule,
                &PkOptions::default(),
            )?;
            out.push(SubcaseFlutter {
                semichord: aero.reference_semichord,
                xz_symmetric: aero.model.root_reflection(),
                box_count: aero.model.box_count(),
                card_method,
                modes,
                schedule,
                results,
            });
        }
        Ok(out)
    }
}

/// The p-k problem of a deck's modes and aerodynamics at any Mach number.
pub struct DeckFlutterProblem<'a> {
    aero: &'a DeckAerodynamics,
    shapes: asefin_aero::BoxShapes,
    eigenvalues: Vec<f64>,
    names: Vec<String>,
    /// The modal viscous damping c_i (C = diag c, M = I) [1/s in the deck's time unit].
    pub damping: Vec<f64>,
}

impl<'a> DeckFlutterProblem<'a> {
    /// The modes' shapes at the boxes of `aero`.
    ///
    /// # Errors
    /// The splines' shape check.
    pub fn new(modes: &GridModes, aero: &'a DeckAerodynamics) -> Result<Self> {
        let shapes = aero.box_shapes(modes.shapes.as_ref())?;
        let names = (1..=modes.eigenvalues.len())
            .map(|i| format!("mode {i}"))
            .collect();
        Ok(Self {
            aero,
            shapes,
            eigenvalues: modes.eigenvalues.clone(),
            names,
            damping: vec![0.0; modes.eigenvalues.len()],
        })
    }

    /// The doublet-lattice GAF at `mach`, at the reduced frequencies of the MKAERO Mach number
    /// nearest it.
    ///
    /// # Errors
    /// Fewer than two reduced frequencies, the doublet lattice's errors (its Mach range).
    pub fn gaf_at(&self, mach: f64) -> Result<GafTable> {
        let (nearest, ks) = self.aero.reduced_frequencies_at(mach);
        if ks.len() < 2 {
            return Err(NastranError::Solution(format!(
                "MKAERO: {} reduced frequencies at Mach {nearest}: p-k interpolates Q(k) and needs at least two",
                ks.len()
            )));
        }
        Ok(compute_gaf_from_box_shapes(
            &self.aero.model,
            &self.shapes,
            &self.names,
            mach,
            self.aero.reference_semichord,
            &ks,
        )?)
    }

    /// The p-k problem at `mach`: M = I, K = diag ω², C = diag c, Q(k) of [`Self::gaf_at`].
    ///
    /// # Errors
    /// As [`Self::gaf_at`], and the interpolant's.
    pub fn at_mach(&self, mach: f64) -> Result<PkProblem> {
        let table = self.gaf_at(mach)?;
        let n = self.eigenvalues.len();
        Ok(PkProblem {
            mass: Mat::identity(n, n),
            damping: Mat::from_fn(n, n, |i, j| if i == j { self.damping[i] } else { 0.0 }),
            stiffness: Mat::from_fn(n, n, |i, j| if i == j { self.eigenvalues[i] } else { 0.0 }),
            semichord: self.aero.reference_semichord,
            gaf: GafInterpolant::new(&table.reduced_frequencies, &table.matrices)?,
            labels: ModeLabels {
                frequencies: Some(self.eigenvalues.iter().map(|l| l.max(0.0).sqrt()).collect()),
                ..ModeLabels::modal(self.names.clone())
            },
        })
    }
}
