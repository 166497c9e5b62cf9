//! Grounding a schema's formulas under a binding: conditions, effects, costs and derived rules.

use rustc_hash::{FxHashMap, FxHashSet};

use super::ast::{ActionSchema, AtomPattern, Condition, CostTerm, GroundAtom, Term, TypedName};
use super::axioms::{derived_strata, Axiom};
use super::ground::{GCond, GroundEffect, GroundError, MAX_CONDITION_PARTS, MAX_GROUND_ACTIONS};
use super::state::{AtomId, ObjId, State};
use super::task::Task;

/// What [`Task::for_each_binding`] calls for each binding: false stops the walk.
type BindingVisitor<'a> = dyn FnMut(&mut Task, &mut GroundCtx, &mut Vec<ObjId>) -> Result<bool, GroundError> + 'a;

/// What grounding knows before it starts: which facts are fixed, and how much it has built.
pub(super) struct GroundCtx {
    /// Per predicate, whether no action or rule changes it.
    pub(super) is_static: Vec<bool>,
    /// The initial atoms, by id.
    pub(super) init: State,
    pub(super) parts: usize,
    pub(super) members: FxHashMap<String, Vec<ObjId>>,
    pub(super) costs: FxHashMap<(String, Vec<ObjId>), u64>,
}

impl Task {
    /// The objects that may fill a variable of type `ty`.
    fn members(&self, ctx: &mut GroundCtx, ty: &str) -> Vec<ObjId> {
        if let Some(m) = ctx.members.get(ty) {
            return m.clone();
        }
        let m: Vec<ObjId> = (0..self.objects.len() as ObjId).filter(|&o| self.fits(o, ty)).collect();
        ctx.members.insert(ty.to_string(), m.clone());
        m
    }

    fn count_part(ctx: &mut GroundCtx) -> Result<(), GroundError> {
        ctx.parts += 1;
        if ctx.parts > MAX_CONDITION_PARTS {
            return Err(GroundError::TooLargeConditions);
        }
        Ok(())
    }

    fn term_object(&self, term: &Term, binding: &[ObjId]) -> Option<ObjId> {
        match term {
            Term::Param(i) => binding.get(*i).copied(),
            Term::Const(c) => self.object_id(c),
        }
    }

    /// Grounds a condition under `binding` (`positive` false: its negation), simplified with
    /// the static facts and equality.
    pub(super) fn ground_condition(&mut self, ctx: &mut GroundCtx, cond: &Condition, binding: &mut Vec<ObjId>, positive: bool) -> Result<GCond, GroundError> {
        Self::count_part(ctx)?;
        let truth = |holds: bool| if holds == positive { GCond::True } else { GCond::False };
        Ok(match cond {
            Condition::Atom(pattern) => {
                let Some(pred) = self.predicate_index.get(&pattern.predicate).copied() else {
                    return Ok(truth(false));
                };
                let Some(args) = pattern.args.iter().map(|t| self.term_object(t, binding)).collect::<Option<Vec<ObjId>>>() else {
                    return Ok(truth(false));
                };
                if ctx.is_static[pred as usize] {
                    truth(self.atom_id(pred, &args).is_some_and(|a| ctx.init.contains(a)))
                } else {
                    let id = self.intern(pred, args);
                    if positive {
                        GCond::Atom(id)
                    } else {
                        GCond::NotAtom(id)
                    }
                }
            }
            Condition::Not(inner) => self.ground_condition(ctx, inner, binding, !positive)?,
            Condition::Equal(a, b) => truth(self.term_object(a, binding) == self.term_object(b, binding)),
            Condition::And(parts) | Condition::Or(parts) => {
                let conjunction = matches!(cond, Condition::And(_)) == positive;
                let mut out = Vec::with_capacity(parts.len());
                for p in parts {
                    let g = self.ground_condition(ctx, p, binding, positive)?;
                    // A conjunction with a false part is false; a disjunction with a true one true.
                    if (conjunction && g == GCond::False) || (!conjunction && g == GCond::True) {
                        return Ok(g);
                    }
                    out.push(g);
                }
                if conjunction {
                    GCond::all(out)
                } else {
                    GCond::any(out)
                }
            }
            Condition::Forall(vars, body) | Condition::Exists(vars, body) => {
                let conjunction = matches!(cond, Condition::Forall(..)) == positive;
                let mut out = Vec::new();
                let mut stop = None;
                self.for_each_binding(ctx, vars, binding, &mut |task, ctx, binding| {
                    let g = task.ground_condition(ctx, body, binding, positive)?;
                    if (conjunction && g == GCond::False) || (!conjunction && g == GCond::True) {
                        stop = Some(g);
                        return Ok(false);
                    }
                    out.push(g);
                    Ok(true)
                })?;
                match stop {
                    Some(g) => g,
                    None if conjunction => GCond::all(out),
                    None => GCond::any(out),
                }
            }
        })
    }

    /// Calls `f` with `binding` extended by every combination of objects for `vars`, until it
    /// returns false.
    fn for_each_binding(&mut self, ctx: &mut GroundCtx, vars: &[TypedName], binding: &mut Vec<ObjId>, f: &mut BindingVisitor) -> Result<bool, GroundError> {
        let Some((first, rest)) = vars.split_first() else {
            return f(self, ctx, binding);
        };
        for obj in self.members(ctx, &first.ty) {
            binding.push(obj);
            let go_on = self.for_each_binding(ctx, rest, binding, f);
            binding.pop();
            if !go_on? {
                return Ok(false);
            }
        }
        Ok(true)
    }

    fn ground_conjunction(&mut self, ctx: &mut GroundCtx, conds: &[Condition], binding: &mut Vec<ObjId>) -> Result<GCond, GroundError> {
        let mut out = Vec::with_capacity(conds.len());
        for c in conds {
            let g = self.ground_condition(ctx, c, binding, true)?;
            if g == GCond::False {
                return Ok(g);
            }
            out.push(g);
        }
        Ok(GCond::all(out))
    }

    fn ground_atoms(&mut self, pats: &[AtomPattern], binding: &[ObjId]) -> Vec<AtomId> {
        pats.iter()
            .filter_map(|p| {
                let pred = *self.predicate_index.get(&p.predicate)?;
                let args = p.args.iter().map(|t| self.term_object(t, binding)).collect::<Option<Vec<ObjId>>>()?;
                Some(self.intern(pred, args))
            })
            .collect()
    }

    /// The parts of a new ground action beyond its atoms: its condition, its conditional effects
    /// and its cost; None when the condition is false whatever the state.
    pub(super) fn ground_extras(
        &mut self,
        ctx: &mut GroundCtx,
        schema: &ActionSchema,
        args: &[ObjId],
    ) -> Result<Option<(GCond, Vec<GroundEffect>, u64)>, GroundError> {
        let mut binding = args.to_vec();
        let condition = self.ground_conjunction(ctx, &schema.condition, &mut binding)?;
        if condition == GCond::False {
            return Ok(None);
        }
        let mut effects = Vec::new();
        for ce in &schema.conditional {
            self.for_each_binding(ctx, &ce.vars, &mut binding, &mut |task, ctx, binding| {
                let condition = task.ground_conjunction(ctx, &ce.condition, binding)?;
                if condition != GCond::False {
                    let add = task.ground_atoms(&ce.add, binding);
                    let del = task.ground_atoms(&ce.delete, binding);
                    ctx.parts += add.len() + del.len();
                    effects.push(GroundEffect { condition, add, del });
                }
                Ok(true)
            })?;
        }
        // As Fast Downward counts: what the action adds to total-cost when the problem's metric
        // minimises it (nothing when it adds nothing), else 1, with no function value read.
        let metric = self.problem.metric;
        let mut cost = if metric { 0 } else { 1 };
        for term in schema.cost.iter().filter(|_| metric) {
            cost += match term {
                CostTerm::Number(n) => *n,
                CostTerm::Function(name, terms) => {
                    let objs: Vec<ObjId> = terms.iter().filter_map(|t| self.term_object(t, args)).collect();
                    match ctx.costs.get(&(name.clone(), objs.clone())) {
                        Some(v) => *v,
                        None => {
                            let names: Vec<&str> = objs.iter().map(|&o| self.objects[o as usize].as_str()).collect();
                            let argv: Vec<&str> = args.iter().map(|&o| self.objects[o as usize].as_str()).collect();
                            return Err(GroundError::MissingCost {
                                action: format!("({} {})", schema.name, argv.join(" ")).replace(" )", ")"),
                                function: std::iter::once(name.as_str()).chain(names).collect::<Vec<_>>().join(" "),
                            });
                        }
                    }
                }
            };
        }
        Ok(Some((condition, effects, cost)))
    }

    /// Grounds the rules of derived predicates for every binding of their heads and orders
    /// them in strata.
    pub(super) fn ground_axioms(&mut self, ctx: &mut GroundCtx) -> Result<(), GroundError> {
        let rules = self.domain.derived.clone();
        if rules.is_empty() {
            return Ok(());
        }
        let strata = derived_strata(&self.domain)?;
        let mut by_stratum: Vec<Vec<Axiom>> = vec![Vec::new(); strata.values().copied().max().unwrap_or(0) + 1];
        let mut count = 0usize;
        let mut derived = FxHashSet::default();
        for rule in &rules {
            let Some(pred) = self.predicate_index.get(&rule.predicate).copied() else { continue };
            let stratum = strata.get(&rule.predicate).copied().unwrap_or(0);
            let mut found = Vec::new();
            self.for_each_binding(ctx, &rule.params, &mut Vec::new(), &mut |task, ctx, binding| {
                let body = task.ground_condition(ctx, &rule.body, binding, true)?;
                if body != GCond::False {
                    let head = task.intern(pred, binding.clone());
                    found.push(Axiom { head, body });
                    count += 1;
                    if count > MAX_GROUND_ACTIONS {
                        return Err(GroundError::TooManyAxioms);
                    }
                }
                Ok(true)
            })?;
            derived.extend(found.iter().map(|a| a.head));
            by_stratum[stratum].extend(found);
        }
        // Every atom of a derived predicate is recomputed, also those no rule can make true.
        let derived_preds: FxHashSet<u16> = rules.iter().filter_map(|r| self.predicate_index.get(&r.predicate).copied()).collect();
        let mut all: Vec<AtomId> = (0..self.atoms.len() as AtomId).filter(|&a| derived_preds.contains(&self.atoms[a as usize].0)).collect();
        all.sort_unstable();
        self.derived_atoms = all;
        self.axioms = by_stratum;
        Ok(())
    }

    pub(super) fn intern_ground(&mut self, atom: &GroundAtom) -> AtomId {
        let pred = self.predicate_index[&atom.predicate];
        let args = atom.args.iter().map(|a| self.object_index[a]).collect();
        self.intern(pred, args)
    }

    pub(super) fn intern(&mut self, pred: u16, args: Vec<ObjId>) -> AtomId {
        let next = self.atoms.len() as AtomId;
        match self.atom_index.entry((pred, args)) {
            std::collections::hash_map::Entry::Occupied(e) => *e.get(),
            std::collections::hash_map::Entry::Vacant(e) => {
                self.atoms.push(e.key().clone());
                e.insert(next);
                next
            }
        }
    }
}
