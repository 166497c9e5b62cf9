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

    pub(super) fn term_object(&self, term: &Term, binding: &[ObjId]) -> Option<ObjId> {
        match term {
            Term::Param(i) => binding.get(*i).copied(),
            Term::Const(c) => self.object_id(c),
        }
    }

    /// Grounds a condition under `binding` (`positive` false: its negation), simplified with
    /// the static facts and equality.
    pub(super) fn ground_condition(&mut self, ctx: &mut GroundCtx, cond: &Condition, binding: &mut Vec<ObjId>, positive: bool) -> Result<GCond, GroundError> {
        lifted_condition(&mut Grounding { task: self, ctx }, cond, binding, positive)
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

/// What the atoms of a lifted condition become under a binding. Grounding keeps a fluent atom
/// as an atom of the task and decides a static one from `:init`; the explanation of a refused
/// step decides each in the state at hand. Everything else (negation, equality, the
/// connectives, quantifiers) is read by [`lifted_condition`] alone, so the two cannot drift.
pub(super) trait AtomLeaves {
    fn task(&self) -> &Task;
    /// The atom `pred(args)` (`positive` false: its negation) as a ground condition.
    fn atom(&mut self, pred: u16, args: Vec<ObjId>, positive: bool) -> GCond;
    /// The objects that may fill a quantified variable of type `ty`, in id order.
    fn members(&mut self, ty: &str) -> Vec<ObjId>;
    /// Counts one part of a formula read, for the limit grounding keeps.
    fn count_part(&mut self) -> Result<(), GroundError>;
}

/// A lifted condition under `binding` (`positive` false: its negation) as a ground condition,
/// simplified: a conjunction stops at its first false part, a disjunction at its first true
/// one. A predicate or argument that names nothing (a parameter past the binding, an unknown
/// constant) makes its atom false rather than a panic.
pub(super) fn lifted_condition<L: AtomLeaves>(leaves: &mut L, cond: &Condition, binding: &mut Vec<ObjId>, positive: bool) -> Result<GCond, GroundError> {
    leaves.count_part()?;
    let truth = |holds: bool| if holds == positive { GCond::True } else { GCond::False };
    Ok(match cond {
        Condition::Atom(pattern) => {
            let task = leaves.task();
            let Some(pred) = task.predicate_index.get(&pattern.predicate).copied() else {
                return Ok(truth(false));
            };
            let Some(args) = pattern.args.iter().map(|t| task.term_object(t, binding)).collect::<Option<Vec<ObjId>>>() else {
                return Ok(truth(false));
            };
            leaves.atom(pred, args, positive)
        }
        Condition::Not(inner) => lifted_condition(leaves, inner, binding, !positive)?,
        Condition::Equal(a, b) => {
            let task = leaves.task();
            truth(task.term_object(a, binding) == task.term_object(b, binding))
        }
        Condition::And(parts) | Condition::Or(parts) => {
            let conjunction = matches!(cond, Condition::And(_)) == positive;
            let mut out = Vec::with_capacity(parts.len());
            for p in parts {
                let g = lifted_condition(leaves, p, binding, positive)?;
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
            let q = Quantifier { body, positive, conjunction: matches!(cond, Condition::Forall(..)) == positive };
            let mut out = Vec::new();
            match quantified(leaves, &q, vars, binding, &mut out)? {
                Some(g) => g,
                None if q.conjunction => GCond::all(out),
                None => GCond::any(out),
            }
        }
    })
}

/// A quantifier being read: its body, the sign it is read with, and whether the parts it yields
/// form a conjunction (a `forall` read positively, an `exists` negatively) or a disjunction.
struct Quantifier<'c> {
    body: &'c Condition,
    positive: bool,
    conjunction: bool,
}

impl Quantifier<'_> {
    /// Whether one part decides the whole: false in a conjunction, true in a disjunction.
    fn decides(&self, part: &GCond) -> bool {
        (self.conjunction && *part == GCond::False) || (!self.conjunction && *part == GCond::True)
    }
}

/// The body of `q` under every extension of `binding` by objects for `vars`, pushed to `out`;
/// the part that decides the whole as soon as one appears.
fn quantified<L: AtomLeaves>(
    leaves: &mut L,
    q: &Quantifier,
    vars: &[TypedName],
    binding: &mut Vec<ObjId>,
    out: &mut Vec<GCond>,
) -> Result<Option<GCond>, GroundError> {
    let Some((first, rest)) = vars.split_first() else {
        let g = lifted_condition(leaves, q.body, binding, q.positive)?;
        if q.decides(&g) {
            return Ok(Some(g));
        }
        out.push(g);
        return Ok(None);
    };
    for obj in leaves.members(&first.ty) {
        binding.push(obj);
        let decided = quantified(leaves, q, rest, binding, out);
        binding.pop();
        if let Some(g) = decided? {
            return Ok(Some(g));
        }
    }
    Ok(None)
}

/// Grounding's leaves: static atoms are decided by `:init`, fluent ones become atoms of the task.
struct Grounding<'a> {
    task: &'a mut Task,
    ctx: &'a mut GroundCtx,
}

impl AtomLeaves for Grounding<'_> {
    fn task(&self) -> &Task {
        self.task
    }

    fn atom(&mut self, pred: u16, args: Vec<ObjId>, positive: bool) -> GCond {
        if self.ctx.is_static[pred as usize] {
            let holds = self.task.atom_id(pred, &args).is_some_and(|a| self.ctx.init.contains(a));
            return if holds == positive { GCond::True } else { GCond::False };
        }
        let id = self.task.intern(pred, args);
        if positive {
            GCond::Atom(id)
        } else {
            GCond::NotAtom(id)
        }
    }

    fn members(&mut self, ty: &str) -> Vec<ObjId> {
        self.task.members(self.ctx, ty)
    }

    fn count_part(&mut self) -> Result<(), GroundError> {
        self.ctx.parts += 1;
        if self.ctx.parts > MAX_CONDITION_PARTS {
            return Err(GroundError::TooLargeConditions);
        }
        Ok(())
    }
}
