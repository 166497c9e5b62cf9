//! The join grounding runs each round: the bindings of one schema's precondition atoms among
//! the atoms reached so far. It binds atoms in a chosen order (the atom with the most arguments
//! already bound next) and finds candidates through an index by bound argument, as Fast
//! Downward's translator joins, instead of in the order the domain writes them over every
//! reached atom; sokoban (IPC 2011) writes `(at ?p ?ppos) (at ?s ?from) (clear ?to)` before the
//! `MOVE-DIR` facts that connect them, a cross product of all positions. The bindings found are
//! then sorted into the order the written-order walk gave, so that ground actions keep their
//! ids (the learnact dialect, planners' tie-breaks and every recorded trace depend on them).

use rustc_hash::FxHashMap;

use super::ground::MAX_GROUND_ACTIONS;
use super::state::{AtomId, ObjId};

/// An argument of a compiled schema atom.
#[derive(Debug, Clone, Copy)]
pub(super) enum CTerm {
    Param(usize),
    Obj(ObjId),
}

/// One join that finds candidate bindings of a schema.
#[derive(Debug, Clone)]
pub(super) struct MatchVariant {
    /// For each parameter, which objects may fill it.
    pub(super) allowed: Vec<Vec<bool>>,
    pub(super) pre: Vec<(u16, Vec<CTerm>)>,
    /// Parameters an equality of the alternative fixes: to another parameter's object or to a
    /// constant. No atom of `pre` names them; the binding takes their value at the end.
    pub(super) alias: Vec<Option<CTerm>>,
}

/// The atoms reached so far, per predicate in the order they were reached, and where each
/// argument's objects sit in those lists.
#[derive(Default)]
pub(super) struct Reached {
    pub(super) by_pred: Vec<Vec<AtomId>>,
    /// (predicate, argument position, object) → positions in `by_pred[predicate]`, ascending.
    by_arg: FxHashMap<(u16, u8, ObjId), Vec<u32>>,
}

impl Reached {
    pub(super) fn new(predicates: usize) -> Reached {
        Reached { by_pred: vec![Vec::new(); predicates], by_arg: FxHashMap::default() }
    }

    pub(super) fn push(&mut self, atom: AtomId, pred: u16, args: &[ObjId]) {
        let list = &mut self.by_pred[pred as usize];
        let pos = list.len() as u32;
        list.push(atom);
        for (i, &o) in args.iter().enumerate() {
            self.by_arg.entry((pred, i as u8, o)).or_default().push(pos);
        }
    }
}

/// One walk of a variant's join: the round's reached atoms and which position must match a new
/// atom (semi-naive: None in the first round, any atom anywhere).
pub(super) struct MatchScope<'a> {
    pub(super) schema: &'a MatchVariant,
    pub(super) reached: &'a Reached,
    /// Per predicate, where the atoms reached in the previous round begin.
    pub(super) delta_start: &'a [usize],
    pub(super) delta_pos: Option<usize>,
    /// The arguments of each atom id.
    pub(super) atoms: &'a [(u16, Vec<ObjId>)],
    /// Per predicate, whether no action changes it.
    pub(super) is_static: &'a [bool],
}

/// A binding found, with the key that orders it as the written-order walk found it.
type Found = (Vec<u32>, Vec<ObjId>);

/// Every binding of the variant's atoms in `scope` (beyond `MAX_GROUND_ACTIONS` the walk
/// stops: the caller refuses the task), in the order of the written-order walk.
pub(super) fn bindings(scope: &MatchScope) -> Vec<Vec<ObjId>> {
    let schema = scope.schema;
    let order = join_order(scope);
    let mut walk = Walk { scope, order: &order, pos_of: vec![0; schema.pre.len()], out: Vec::new() };
    let mut binding = vec![None; schema.allowed.len()];
    walk.atom(0, &mut binding);
    let mut out = walk.out;
    out.sort_unstable_by(|a, b| a.0.cmp(&b.0));
    out.into_iter().map(|(_, args)| args).collect()
}

/// The delta atom first (or, in the first round, the atom of the predicate with the fewest
/// reached atoms); then, each time, a remaining atom with every argument bound, else the one
/// with the most, static before fluent, the written order breaking ties.
fn join_order(scope: &MatchScope) -> Vec<usize> {
    let pre = &scope.schema.pre;
    let mut bound = vec![false; scope.schema.allowed.len()];
    let mut left: Vec<usize> = (0..pre.len()).collect();
    let mut order = Vec::with_capacity(pre.len());
    let first = scope.delta_pos.or_else(|| left.iter().copied().min_by_key(|&k| scope.reached.by_pred[pre[k].0 as usize].len()));
    let mut next = first;
    while let Some(k) = next {
        left.retain(|&l| l != k);
        order.push(k);
        for t in &pre[k].1 {
            if let CTerm::Param(p) = *t {
                bound[p] = true;
            }
        }
        next = left.iter().copied().max_by_key(|&l| {
            let terms = &pre[l].1;
            let known = terms.iter().filter(|t| matches!(t, CTerm::Obj(_)) || matches!(t, CTerm::Param(p) if bound[*p])).count();
            (known == terms.len(), known, scope.is_static[pre[l].0 as usize], std::cmp::Reverse(l))
        });
    }
    order
}

struct Walk<'a> {
    scope: &'a MatchScope<'a>,
    order: &'a [usize],
    /// Per atom of the variant, the position of the atom it matched in its predicate's list.
    pos_of: Vec<u32>,
    out: Vec<Found>,
}

impl Walk<'_> {
    fn atom(&mut self, depth: usize, binding: &mut Vec<Option<ObjId>>) {
        if self.out.len() > MAX_GROUND_ACTIONS {
            return;
        }
        let scope = self.scope;
        let schema = scope.schema;
        let Some(&k) = self.order.get(depth) else {
            let prefix = self.written_order_key();
            self.free_params(0, binding, prefix);
            return;
        };
        let (pred, terms) = &schema.pre[k];
        let all = &scope.reached.by_pred[*pred as usize];
        let split = scope.delta_start[*pred as usize];
        // Semi-naive: atoms before the delta position are old, the one at it new.
        let range = match scope.delta_pos {
            Some(j) if k < j => 0..split,
            Some(j) if k == j => split..all.len(),
            _ => 0..all.len(),
        };
        // The fewest candidates a bound argument gives, else every atom of the predicate.
        let mut shortest: Option<&[u32]> = None;
        for (i, t) in terms.iter().enumerate() {
            let known = match *t {
                CTerm::Obj(o) => Some(o),
                CTerm::Param(p) => binding[p],
            };
            if let Some(o) = known {
                let list = scope.reached.by_arg.get(&(*pred, i as u8, o)).map(Vec::as_slice).unwrap_or(&[]);
                if shortest.is_none_or(|s| list.len() < s.len()) {
                    shortest = Some(list);
                }
            }
        }
        let positions: Box<dyn Iterator<Item = u32>> = match shortest {
            Some(list) => {
                let lo = list.partition_point(|&p| (p as usize) < range.start);
                let hi = list.partition_point(|&p| (p as usize) < range.end);
                Box::new(list[lo..hi].iter().copied())
            }
            None => Box::new(range.map(|p| p as u32)),
        };
        let mut newly_bound: Vec<usize> = Vec::with_capacity(terms.len());
        for pos in positions {
            let args = &scope.atoms[all[pos as usize] as usize].1;
            newly_bound.clear();
            let mut ok = true;
            for (term, &obj) in terms.iter().zip(args) {
                match *term {
                    CTerm::Obj(c) => ok = c == obj,
                    CTerm::Param(p) => match binding[p] {
                        Some(b) => ok = b == obj,
                        None if schema.allowed[p][obj as usize] => {
                            binding[p] = Some(obj);
                            newly_bound.push(p);
                        }
                        None => ok = false,
                    },
                }
                if !ok {
                    break;
                }
            }
            if ok {
                self.pos_of[k] = pos;
                self.atom(depth + 1, binding);
            }
            for &p in &newly_bound {
                binding[p] = None;
            }
        }
    }

    /// The written-order walk matched the delta atom first, then the others as written; its
    /// bindings come in the order of the positions of the atoms they matched, in that sequence.
    fn written_order_key(&self) -> Vec<u32> {
        let n = self.pos_of.len();
        match self.scope.delta_pos {
            None => self.pos_of.clone(),
            Some(j) => std::iter::once(j).chain(0..j).chain(j + 1..n).map(|k| self.pos_of[k]).collect(),
        }
    }

    /// Parameters that no atom binds range over every object of their type, in id order; those
    /// an equality fixed take their value last.
    fn free_params(&mut self, i: usize, binding: &mut Vec<Option<ObjId>>, key: Vec<u32>) {
        if self.out.len() > MAX_GROUND_ACTIONS {
            return;
        }
        let schema = self.scope.schema;
        if i == binding.len() {
            let value = |p: usize| match schema.alias[p] {
                Some(CTerm::Obj(o)) => Some(o),
                Some(CTerm::Param(r)) => binding[r],
                None => binding[p],
            };
            if let Some(args) = (0..binding.len()).map(value).collect::<Option<Vec<ObjId>>>() {
                self.out.push((key, args));
            }
            return;
        }
        if binding[i].is_some() || schema.alias[i].is_some() {
            self.free_params(i + 1, binding, key);
            return;
        }
        for obj in 0..schema.allowed[i].len() {
            if schema.allowed[i][obj] {
                binding[i] = Some(obj as ObjId);
                let mut key = key.clone();
                key.push(obj as u32);
                self.free_params(i + 1, binding, key);
            }
        }
        binding[i] = None;
    }
}
