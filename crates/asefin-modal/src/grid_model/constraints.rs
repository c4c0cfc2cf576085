//! The constraint relations of a [`GridModel`]: every g-set component as a linear combination
//! of the free components (held: none; free: itself; dependent: its rigid link's motion of the
//! independent grid, or its relation's combination, resolved through chains of rigid elements
//! and relations).

use super::{COMPONENTS, Component, GridModel};
use crate::error::{ModalError, Result};

/// A linear combination of free components: (index into the free list, coefficient).
pub(super) type Combination = Vec<(usize, f64)>;

/// The relations of one model (module docs).
pub(super) struct Relations {
    /// The free components, by grid then component.
    pub free: Vec<Component>,
    /// Every g-set component (index [`GridModel::dof`]) as a combination of free components.
    local: Vec<Combination>,
}

/// The cross-product matrix \[r\]ₓ (so that \[r\]ₓ a = r × a).
fn cross_matrix(r: [f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]]
}

impl Relations {
    pub(super) fn new(model: &GridModel) -> Result<Self> {
        let n = model.grid_count() * COMPONENTS;
        let mut free = Vec::new();
        let mut index = vec![None; n];
        for g in 0..model.grid_count() {
            for c in 1..=COMPONENTS {
                let held = model.fixed.contains(&(g, c));
                let dependent = model.dependent.contains_key(&(g, c));
                if held && dependent {
                    return Err(ModalError::InvalidModalData {
                        field: format!("grid {} component {c}", g + 1),
                        reason: "held by a single-point constraint and dependent in a rigid element (Nastran's m-set and s-set must not overlap)".into(),
                    });
                }
                if !held && !dependent {
                    index[GridModel::dof((g, c))] = Some(free.len());
                    free.push((g, c));
                }
            }
        }
        let mut resolved: Vec<Option<Combination>> = index
            .iter()
            .enumerate()
            .map(|(d, i)| match i {
                Some(i) => Some(vec![(*i, 1.0)]),
                None if model.fixed.contains(&(d / COMPONENTS, d % COMPONENTS + 1)) => {
                    Some(Vec::new())
                }
                None => None,
            })
            .collect();
        let dependent: Vec<Component> = model.dependent.keys().copied().collect();
        for c in dependent {
            let mut stack = Vec::new();
            resolve(model, c, &mut resolved, &mut stack)?;
        }
        let local = resolved
            .into_iter()
            .map(Option::unwrap_or_default)
            .collect();
        Ok(Self { free, local })
    }

    /// G-set component `d` ([`GridModel::dof`], in the grid's displacement axes) as a
    /// combination of free components.
    pub(super) fn local(&self, d: usize) -> &Combination {
        &self.local[d]
    }

    /// Basic-axes component `(g, c)` as a combination of free components.
    pub(super) fn basic_component(&self, model: &GridModel, (g, c): Component) -> Combination {
        basic_of(model, (g, c), |d| &self.local[d])
    }
}

/// `terms` with the entries of one free component added together (chains of rigid elements
/// would otherwise repeat them at every link).
fn merged(mut terms: Combination) -> Combination {
    terms.sort_by_key(|&(i, _)| i);
    let mut out: Combination = Vec::with_capacity(terms.len());
    for (i, a) in terms {
        match out.last_mut() {
            Some((j, b)) if *j == i => *b += a,
            _ => out.push((i, a)),
        }
    }
    out.retain(|&(_, a)| a != 0.0);
    out
}

/// Basic-axes component `(g, c)` from the grid's local components given by `local` (the
/// g-set index to its combination).
fn basic_of<'a>(
    model: &GridModel,
    (g, c): Component,
    local: impl Fn(usize) -> &'a Combination,
) -> Combination {
    match model.axes[g] {
        None => local(GridModel::dof((g, c))).clone(),
        Some(rows) => {
            let (offset, axis) = if c <= 3 { (1, c - 1) } else { (4, c - 4) };
            let mut out = Vec::new();
            for (l, row) in rows.iter().enumerate() {
                let w = row[axis];
                if w != 0.0 {
                    let d = GridModel::dof((g, offset + l));
                    out.extend(local(d).iter().map(|&(i, a)| (i, a * w)));
                }
            }
            merged(out)
        }
    }
}

/// Resolves dependent component `c` (and, first, what it depends on) into `resolved`; `stack`
/// holds the components being resolved, to name a loop of rigid elements.
fn resolve(
    model: &GridModel,
    c: Component,
    resolved: &mut Vec<Option<Combination>>,
    stack: &mut Vec<Component>,
) -> Result<()> {
    let d = GridModel::dof(c);
    if resolved[d].is_some() {
        return Ok(());
    }
    if stack.contains(&c) {
        return Err(ModalError::InvalidModalData {
            field: format!("grid {} component {}", c.0 + 1, c.1),
            reason: "rigid elements depend on each other in a loop".into(),
        });
    }
    stack.push(c);
    static NONE: Combination = Vec::new();
    let i = match &model.dependent[&c] {
        super::Link::Rigid { independent } => *independent,
        super::Link::Combination(terms) => {
            for (t, _) in terms {
                if resolved[GridModel::dof(*t)].is_none() {
                    resolve(model, *t, resolved, stack)?;
                }
            }
            stack.pop();
            let mut value = Vec::new();
            for (t, coef) in terms {
                let at = resolved[GridModel::dof(*t)].as_ref().unwrap_or(&NONE);
                value.extend(at.iter().map(|&(p, a)| (p, a * coef)));
            }
            resolved[d] = Some(merged(value));
            return Ok(());
        }
    };
    // What the dependent component moves with must be resolved first: the independent grid's
    // rotations for a rotation, all six for a translation (u_d = u_i − [r]ₓ θ_i).
    let needed = if c.1 > 3 {
        4..=COMPONENTS
    } else {
        1..=COMPONENTS
    };
    for k in needed {
        let dk = GridModel::dof((i, k));
        if resolved[dk].is_none() {
            resolve(model, (i, k), resolved, stack)?;
        }
    }
    stack.pop();
    let at = |d: usize| -> &Combination { resolved[d].as_ref().unwrap_or(&NONE) };
    let basic_independent: Vec<Combination> = (1..=COMPONENTS)
        .map(|k| basic_of(model, (i, k), at))
        .collect();
    let (xd, xi) = (model.positions[c.0], model.positions[i]);
    let rx = cross_matrix([xd[0] - xi[0], xd[1] - xi[1], xd[2] - xi[2]]);
    // The dependent grid's six basic components: u_d = u_i − [r]ₓ θ_i, θ_d = θ_i.
    let basic_dependent = |k: usize| -> Combination {
        let mut out = basic_independent[k - 1].clone();
        if k <= 3 {
            for (j, w) in rx[k - 1].iter().enumerate() {
                if *w != 0.0 {
                    out.extend(basic_independent[3 + j].iter().map(|&(p, a)| (p, -w * a)));
                }
            }
        }
        merged(out)
    };
    let value = match model.axes[c.0] {
        None => basic_dependent(c.1),
        Some(rows) => {
            let (offset, l) = if c.1 <= 3 { (1, c.1 - 1) } else { (4, c.1 - 4) };
            let mut out = Vec::new();
            for (axis, w) in rows[l].iter().enumerate() {
                if *w != 0.0 {
                    out.extend(
                        basic_dependent(offset + axis)
                            .into_iter()
                            .map(|(p, a)| (p, a * w)),
                    );
                }
            }
            out
        }
    };
    resolved[d] = Some(merged(value));
    Ok(())
}
