//! A grounded planning task: objects, ground atoms and ground actions of one problem, found by
//! relaxed reachability from the initial state, plus the bit-set states they act on.

use rustc_hash::FxHashMap;

use super::ast::{ActionSchema, AtomPattern, Domain, GroundAtom, Problem, Term};

pub type ObjId = u16;
pub type AtomId = u32;
pub type ActionId = u32;

/// A set of ground atoms, one bit per atom of the task.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct State {
    bits: Vec<u64>,
}

impl State {
    pub fn empty(atoms: usize) -> State {
        State { bits: vec![0; atoms.div_ceil(64)] }
    }

    #[inline]
    pub fn contains(&self, atom: AtomId) -> bool {
        let i = atom as usize;
        self.bits.get(i / 64).is_some_and(|w| w & (1 << (i % 64)) != 0)
    }

    #[inline]
    pub fn insert(&mut self, atom: AtomId) {
        let i = atom as usize;
        if i / 64 >= self.bits.len() {
            self.bits.resize(i / 64 + 1, 0);
        }
        self.bits[i / 64] |= 1 << (i % 64);
    }

    #[inline]
    pub fn remove(&mut self, atom: AtomId) {
        let i = atom as usize;
        if let Some(w) = self.bits.get_mut(i / 64) {
            *w &= !(1 << (i % 64));
        }
    }

    pub fn iter(&self) -> impl Iterator<Item = AtomId> + '_ {
        self.bits.iter().enumerate().flat_map(|(wi, &w)| {
            let mut word = w;
            std::iter::from_fn(move || {
                if word == 0 {
                    return None;
                }
                let tz = word.trailing_zeros();
                word &= word - 1;
                Some((wi * 64) as AtomId + tz)
            })
        })
    }

    pub fn len(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The atoms that hold in exactly one of the two states, in id order: what a step changed.
    pub fn changed_atoms(&self, other: &State) -> Vec<AtomId> {
        let words = self.bits.len().max(other.bits.len());
        let mut out = Vec::new();
        for wi in 0..words {
            let mut word = self.bits.get(wi).copied().unwrap_or(0) ^ other.bits.get(wi).copied().unwrap_or(0);
            while word != 0 {
                out.push((wi * 64) as AtomId + word.trailing_zeros());
                word &= word - 1;
            }
        }
        out
    }

    pub fn is_empty(&self) -> bool {
        self.bits.iter().all(|&w| w == 0)
    }
}

#[derive(Debug, Clone)]
pub struct GroundAction {
    pub schema: usize,
    pub args: Vec<ObjId>,
    pub pre: Vec<AtomId>,
    pub add: Vec<AtomId>,
    pub del: Vec<AtomId>,
}

impl GroundAction {
    pub fn applicable(&self, state: &State) -> bool {
        self.pre.iter().all(|&a| state.contains(a))
    }

    /// Applies the action: all deletes first, then all adds (so an atom both deleted and added
    /// stays true).
    pub fn apply(&self, state: &State) -> State {
        let mut next = state.clone();
        for &d in &self.del {
            next.remove(d);
        }
        for &a in &self.add {
            next.insert(a);
        }
        next
    }

    pub fn has_repeated_args(&self) -> bool {
        self.args.iter().enumerate().any(|(i, a)| self.args[..i].contains(a))
    }
}

/// An argument of a compiled schema atom.
#[derive(Debug, Clone, Copy)]
enum CTerm {
    Param(usize),
    Obj(ObjId),
}

/// An action schema with names resolved to indices, for the grounding loop.
#[derive(Debug, Clone)]
struct CompiledSchema {
    /// For each parameter, which objects may fill it.
    allowed: Vec<Vec<bool>>,
    pre: Vec<(u16, Vec<CTerm>)>,
    add: Vec<(u16, Vec<CTerm>)>,
    del: Vec<(u16, Vec<CTerm>)>,
}

/// A problem grounded against its domain.
#[derive(Debug, Clone)]
pub struct Task {
    pub domain: Domain,
    pub problem: Problem,
    pub objects: Vec<String>,
    pub object_types: Vec<String>,
    object_index: FxHashMap<String, ObjId>,
    predicate_index: FxHashMap<String, u16>,
    /// Every atom that can ever hold, as (predicate index into `domain.predicates`, objects).
    pub atoms: Vec<(u16, Vec<ObjId>)>,
    atom_index: FxHashMap<(u16, Vec<ObjId>), AtomId>,
    pub actions: Vec<GroundAction>,
    action_index: ActionIndex,
    /// Ground actions of each schema, in grounding order.
    pub actions_of_schema: Vec<Vec<ActionId>>,
    pub init: State,
    pub goal: Vec<AtomId>,
    /// Per type name, which objects are of that type (or a subtype).
    type_members: FxHashMap<String, Vec<bool>>,
}

/// Ground actions by (schema, objects). Arguments are packed into one integer when they fit,
/// which keeps a lookup free of allocation on the step path.
#[derive(Debug, Clone, Default)]
struct ActionIndex {
    packed: FxHashMap<(usize, u64), ActionId>,
    wide: FxHashMap<(usize, Vec<ObjId>), ActionId>,
}

impl ActionIndex {
    /// Seven bits per object for up to nine arguments, else the wide map.
    fn pack(args: &[ObjId]) -> Option<u64> {
        if args.len() > 9 || args.iter().any(|&a| a >= 127) {
            return None;
        }
        Some(args.iter().fold(args.len() as u64, |k, &a| (k << 7) | (a as u64 + 1)))
    }

    fn get(&self, schema: usize, args: &[ObjId]) -> Option<ActionId> {
        match Self::pack(args) {
            Some(k) => self.packed.get(&(schema, k)).copied(),
            None => self.wide.get(&(schema, args.to_vec())).copied(),
        }
    }

    fn insert(&mut self, schema: usize, args: &[ObjId], id: ActionId) {
        match Self::pack(args) {
            Some(k) => self.packed.insert((schema, k), id),
            None => self.wide.insert((schema, args.to_vec()), id),
        };
    }
}

/// Refuses tasks whose grounding would not fit in memory or time.
const MAX_GROUND_ACTIONS: usize = 500_000;

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GroundError {
    #[error("the problem has too many objects ({0}; at most 65535)")]
    TooManyObjects(usize),
    #[error("grounding produced more than {MAX_GROUND_ACTIONS} actions; the problem is too large")]
    TooManyActions,
}

impl Task {
    pub fn new(domain: Domain, problem: Problem) -> Result<Task, GroundError> {
        if problem.objects.len() > ObjId::MAX as usize {
            return Err(GroundError::TooManyObjects(problem.objects.len()));
        }
        let objects: Vec<String> = problem.objects.iter().map(|o| o.name.clone()).collect();
        let object_types = problem.objects.iter().map(|o| o.ty.clone()).collect();
        let object_index = objects.iter().enumerate().map(|(i, o)| (o.clone(), i as ObjId)).collect();
        let predicate_index = domain.predicates.iter().enumerate().map(|(i, p)| (p.name.clone(), i as u16)).collect();
        let mut task = Task {
            actions_of_schema: vec![Vec::new(); domain.actions.len()],
            domain,
            problem,
            objects,
            object_types,
            object_index,
            predicate_index,
            atoms: Vec::new(),
            atom_index: FxHashMap::default(),
            actions: Vec::new(),
            action_index: ActionIndex::default(),
            init: State::empty(0),
            goal: Vec::new(),
            type_members: FxHashMap::default(),
        };
        let mut types: Vec<String> = task.domain.types.iter().map(|t| t.name.clone()).collect();
        types.push("object".into());
        for ty in types {
            let members = (0..task.objects.len()).map(|o| task.domain.is_subtype(&task.object_types[o], &ty)).collect();
            task.type_members.insert(ty, members);
        }
        let init: Vec<AtomId> = task.problem.init.clone().iter().map(|a| task.intern_ground(a)).collect();
        task.goal = task.problem.goal.clone().iter().map(|a| task.intern_ground(a)).collect();
        task.ground(&init)?;
        let mut state = State::empty(task.atoms.len());
        for a in init {
            state.insert(a);
        }
        task.init = state;
        Ok(task)
    }

    fn intern_ground(&mut self, atom: &GroundAtom) -> AtomId {
        let pred = self.predicate_index[&atom.predicate];
        let args = atom.args.iter().map(|a| self.object_index[a]).collect();
        self.intern(pred, args)
    }

    fn intern(&mut self, pred: u16, args: Vec<ObjId>) -> AtomId {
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

    pub fn object_id(&self, name: &str) -> Option<ObjId> {
        self.object_index.get(name).copied()
    }

    pub fn atom_id(&self, pred: u16, args: &[ObjId]) -> Option<AtomId> {
        self.atom_index.get(&(pred, args.to_vec())).copied()
    }

    pub fn action_id(&self, schema: usize, args: &[ObjId]) -> Option<ActionId> {
        self.action_index.get(schema, args)
    }

    /// Whether an object may fill a parameter of the given type.
    pub fn fits(&self, obj: ObjId, ty: &str) -> bool {
        match self.type_members.get(ty) {
            Some(members) => members[obj as usize],
            None => self.domain.is_subtype(&self.object_types[obj as usize], ty),
        }
    }

    fn compile(&self, schema: &ActionSchema) -> CompiledSchema {
        let allowed = schema.params.iter().map(|p| (0..self.objects.len() as ObjId).map(|o| self.fits(o, &p.ty)).collect()).collect();
        let atoms = |pats: &[AtomPattern]| -> Vec<(u16, Vec<CTerm>)> {
            pats.iter()
                .map(|pat| {
                    let terms = pat
                        .args
                        .iter()
                        .map(|t| match t {
                            Term::Param(i) => CTerm::Param(*i),
                            Term::Const(c) => CTerm::Obj(self.object_index[c]),
                        })
                        .collect();
                    (self.predicate_index[&pat.predicate], terms)
                })
                .collect()
        };
        CompiledSchema { allowed, pre: atoms(&schema.precondition), add: atoms(&schema.add), del: atoms(&schema.delete) }
    }

    pub fn atom_to_ground(&self, atom: AtomId) -> GroundAtom {
        let (pred, args) = &self.atoms[atom as usize];
        GroundAtom { predicate: self.domain.predicates[*pred as usize].name.clone(), args: args.iter().map(|&o| self.objects[o as usize].clone()).collect() }
    }

    /// Resolves a schema atom under a binding to (predicate, objects).
    pub fn resolve(&self, pattern: &AtomPattern, binding: &[ObjId]) -> (u16, Vec<ObjId>) {
        let pred = self.predicate_index[&pattern.predicate];
        let args = pattern
            .args
            .iter()
            .map(|t| match t {
                Term::Param(i) => binding[*i],
                Term::Const(c) => self.object_index[c],
            })
            .collect();
        (pred, args)
    }

    pub fn is_goal(&self, state: &State) -> bool {
        self.goal.iter().all(|&g| state.contains(g))
    }

    pub fn goal_satisfied_count(&self, state: &State) -> usize {
        self.goal.iter().filter(|&&g| state.contains(g)).count()
    }

    pub fn applicable(&self, state: &State) -> impl Iterator<Item = ActionId> + '_ {
        let state = state.clone();
        (0..self.actions.len() as ActionId).filter(move |&a| self.actions[a as usize].applicable(&state))
    }

    /// Relaxed reachability, semi-naive: each round matches every schema's preconditions
    /// against the reachable atoms, keeping only bindings that use at least one atom reached in
    /// the previous round, until no new ground action appears.
    fn ground(&mut self, init: &[AtomId]) -> Result<(), GroundError> {
        let npred = self.domain.predicates.len();
        let mut reached_by_pred: Vec<Vec<AtomId>> = vec![Vec::new(); npred];
        let mut reached = State::empty(self.atoms.len());
        for &a in init {
            if !reached.contains(a) {
                reached.insert(a);
                reached_by_pred[self.atoms[a as usize].0 as usize].push(a);
            }
        }
        let compiled: Vec<CompiledSchema> = self.domain.actions.iter().map(|s| self.compile(s)).collect();
        let mut delta_start = vec![0usize; npred];
        let mut first_round = true;
        loop {
            let mut new_actions: Vec<(usize, Vec<ObjId>)> = Vec::new();
            let mut seen = rustc_hash::FxHashSet::default();
            for (si, schema) in compiled.iter().enumerate() {
                if schema.pre.is_empty() && !first_round {
                    continue;
                }
                let mut binding: Vec<Option<ObjId>> = vec![None; schema.allowed.len()];
                let mut found = Vec::new();
                if first_round {
                    let scope = MatchScope { schema, reached: &reached_by_pred, delta_start: &delta_start, delta_pos: None };
                    self.match_preconditions(&scope, 0, &mut binding, &mut found);
                } else {
                    // Each new binding uses a new atom at some first position j: atoms before j
                    // are old, the one at j is new, those after j may be either.
                    for j in 0..schema.pre.len() {
                        let scope = MatchScope { schema, reached: &reached_by_pred, delta_start: &delta_start, delta_pos: Some(j) };
                        self.match_preconditions(&scope, 0, &mut binding, &mut found);
                    }
                }
                if found.len() > MAX_GROUND_ACTIONS {
                    return Err(GroundError::TooManyActions);
                }
                for args in found {
                    if self.action_index.get(si, &args).is_none() && seen.insert((si, args.clone())) {
                        new_actions.push((si, args));
                    }
                }
            }
            if new_actions.is_empty() {
                return Ok(());
            }
            first_round = false;
            delta_start = reached_by_pred.iter().map(Vec::len).collect();
            for (si, args) in new_actions {
                if self.actions.len() >= MAX_GROUND_ACTIONS {
                    return Err(GroundError::TooManyActions);
                }
                let schema = &compiled[si];
                let ground = |pats: &[(u16, Vec<CTerm>)], task: &mut Task| -> Vec<AtomId> {
                    pats.iter()
                        .map(|(pred, terms)| {
                            let a = terms
                                .iter()
                                .map(|t| match *t {
                                    CTerm::Param(i) => args[i],
                                    CTerm::Obj(o) => o,
                                })
                                .collect();
                            task.intern(*pred, a)
                        })
                        .collect()
                };
                let pre = ground(&schema.pre, self);
                let add = ground(&schema.add, self);
                let del = ground(&schema.del, self);
                for &a in &add {
                    if !reached.contains(a) {
                        reached.insert(a);
                        reached_by_pred[self.atoms[a as usize].0 as usize].push(a);
                    }
                }
                let id = self.actions.len() as ActionId;
                self.action_index.insert(si, &args, id);
                self.actions_of_schema[si].push(id);
                self.actions.push(GroundAction { schema: si, args, pre, add, del });
            }
        }
    }

    fn match_preconditions(&self, scope: &MatchScope, k: usize, binding: &mut Vec<Option<ObjId>>, out: &mut Vec<Vec<ObjId>>) {
        let schema = scope.schema;
        if out.len() > MAX_GROUND_ACTIONS {
            return;
        }
        if k == schema.pre.len() {
            Self::bind_free_params(schema, 0, binding, out);
            return;
        }
        // With a delta position j, precondition j is matched first (it has the fewest
        // candidates), then the others in order.
        let pos = k;
        let k = match scope.delta_pos {
            None => pos,
            Some(j) if pos == 0 => j,
            Some(j) if pos <= j => pos - 1,
            Some(_) => pos,
        };
        let (pred, terms) = &schema.pre[k];
        let pred = *pred as usize;
        let all = &scope.reached[pred];
        let candidates = match scope.delta_pos {
            None => &all[..],
            Some(j) if k < j => &all[..scope.delta_start[pred]],
            Some(j) if k == j => &all[scope.delta_start[pred]..],
            Some(_) => &all[..],
        };
        let mut newly_bound: Vec<usize> = Vec::with_capacity(terms.len());
        for &atom in candidates {
            let args = &self.atoms[atom as usize].1;
            newly_bound.clear();
            let mut ok = true;
            for (term, &obj) in terms.iter().zip(args) {
                match *term {
                    CTerm::Obj(c) => {
                        if c != obj {
                            ok = false;
                            break;
                        }
                    }
                    CTerm::Param(p) => match binding[p] {
                        Some(b) if b != obj => {
                            ok = false;
                            break;
                        }
                        Some(_) => {}
                        None => {
                            if !schema.allowed[p][obj as usize] {
                                ok = false;
                                break;
                            }
                            binding[p] = Some(obj);
                            newly_bound.push(p);
                        }
                    },
                }
            }
            if ok {
                self.match_preconditions(scope, pos + 1, binding, out);
            }
            for &p in &newly_bound {
                binding[p] = None;
            }
        }
    }

    /// Parameters that no precondition mentions range over every object of their type.
    fn bind_free_params(schema: &CompiledSchema, i: usize, binding: &mut Vec<Option<ObjId>>, out: &mut Vec<Vec<ObjId>>) {
        if out.len() > MAX_GROUND_ACTIONS {
            return;
        }
        if i == binding.len() {
            out.extend(binding.iter().copied().collect::<Option<Vec<ObjId>>>());
            return;
        }
        if binding[i].is_some() {
            Self::bind_free_params(schema, i + 1, binding, out);
            return;
        }
        for obj in 0..schema.allowed[i].len() {
            if schema.allowed[i][obj] {
                binding[i] = Some(obj as ObjId);
                Self::bind_free_params(schema, i + 1, binding, out);
            }
        }
        binding[i] = None;
    }
}
struct MatchScope<'a> {
    schema: &'a CompiledSchema,
    reached: &'a [Vec<AtomId>],
    /// Per predicate, where the atoms reached in the previous round begin.
    delta_start: &'a [usize],
    /// Which precondition must match a new atom (None in the first round: any atom anywhere).
    delta_pos: Option<usize>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn blocks() -> Task {
        let d = Domain::parse(
            "(define (domain b)
              (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (arm-empty) (holding ?x))
              (:action pickup :parameters (?x) :precondition (and (clear ?x) (ontable ?x) (arm-empty))
                :effect (and (holding ?x) (not (clear ?x)) (not (ontable ?x)) (not (arm-empty))))
              (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
                :effect (and (on ?x ?y) (clear ?x) (arm-empty) (not (holding ?x)) (not (clear ?y)))))",
        )
        .unwrap();
        let p = Problem::parse(
            "(define (problem p) (:domain b) (:objects a b)
              (:init (ontable a) (ontable b) (clear a) (clear b) (arm-empty)) (:goal (on a b)))",
            &d,
        )
        .unwrap();
        Task::new(d, p).unwrap()
    }

    #[test]
    fn grounds_reachable_actions_including_repeated_objects() {
        let t = blocks();
        // pickup a, pickup b, stack with any held block on any clear block (a a included).
        assert_eq!(t.actions_of_schema[0].len(), 2);
        assert_eq!(t.actions_of_schema[1].len(), 4);
        let applicable: Vec<_> = t.applicable(&t.init).collect();
        assert_eq!(applicable.len(), 2);
    }

    #[test]
    fn deletes_before_adds() {
        let t = blocks();
        let a = t.object_id("a").unwrap();
        let pick = &t.actions[t.action_id(0, &[a]).unwrap() as usize];
        let s1 = pick.apply(&t.init);
        let stack_aa = &t.actions[t.action_id(1, &[a, a]).unwrap() as usize];
        assert!(!stack_aa.applicable(&s1), "a is not clear while held");
        let b = t.object_id("b").unwrap();
        let stack = &t.actions[t.action_id(1, &[a, b]).unwrap() as usize];
        let s2 = stack.apply(&s1);
        assert!(t.is_goal(&s2));
        assert_eq!(s2.len(), 4);
    }

    #[test]
    fn state_bits() {
        let mut s = State::empty(3);
        s.insert(130);
        s.insert(2);
        assert_eq!(s.iter().collect::<Vec<_>>(), vec![2, 130]);
        s.remove(2);
        assert!(!s.contains(2) && s.contains(130));
    }
}
