//! The goal test: the problem's `(:goal ...)` formula (and/or/not/exists/forall/=, atoms over the
//! ALFRED predicates), compiled once and evaluated against the game state after every step, the
//! way Fast Downward's `check_goal` does. Existential variables are bound by matching atoms
//! against the facts that hold, cheapest atom first, so the goal test stays in the microseconds
//! even on large scenes.

use rustc_hash::FxHashMap;

use super::entities::{Entities, Kind};
use super::error::AlfworldError;
use super::pddl::{typed_names, Sexpr};
use super::rules::{State, FLAG_CLEAN, FLAG_COOL, FLAG_HOT, FLAG_ON, FLAG_SLICED, FLAG_TOGGLED};

/// A predicate of the ALFRED domain, or one the rules do not model (kept as static init facts).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pred {
    AtLocation,
    ReceptacleAtLocation,
    ObjectAtLocation,
    Openable,
    Opened,
    InReceptacle,
    IsReceptacleObject,
    InReceptacleObject,
    ReceptacleType,
    ObjectType,
    CanContain,
    Holds,
    HoldsAny,
    Flag(u8),
    Cleanable,
    Heatable,
    Coolable,
    Pickupable,
    Moveable,
    Toggleable,
    Sliceable,
    /// Index into `Entities::other_fact_preds`.
    Other(usize),
    /// A predicate with no initial fact and no action that adds it: never true.
    Never,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Term {
    Var(usize),
    Const(usize),
}

#[derive(Debug, Clone)]
pub enum Formula {
    And(Vec<Node>),
    Or(Vec<Node>),
    Not(Box<Node>),
    Exists(Vec<(usize, Option<Kind>)>, Box<Node>),
    /// Universal quantifier over the listed variables (slot, kind).
    Forall(Vec<(usize, Option<Kind>)>, Box<Node>),
    Atom(Pred, Vec<Term>),
    Eq(Term, Term),
}

/// A formula with its free variables (slots), computed once.
#[derive(Debug, Clone)]
pub struct Node {
    pub formula: Formula,
    pub free: Vec<usize>,
}

#[derive(Debug, Clone)]
pub struct Goal {
    root: Node,
    /// The kind each variable slot ranges over (`None`: any entity).
    slot_kinds: Vec<Option<Kind>>,
}

struct Compiler<'a> {
    by_id: &'a FxHashMap<String, usize>,
    other: &'a FxHashMap<String, usize>,
    scopes: Vec<(String, usize)>,
    slot_kinds: Vec<Option<Kind>>,
}

fn pred_of(name: &str, other: &FxHashMap<String, usize>) -> Pred {
    match name {
        "atlocation" => Pred::AtLocation,
        "receptacleatlocation" => Pred::ReceptacleAtLocation,
        "objectatlocation" => Pred::ObjectAtLocation,
        "openable" => Pred::Openable,
        "opened" => Pred::Opened,
        "inreceptacle" => Pred::InReceptacle,
        "isreceptacleobject" => Pred::IsReceptacleObject,
        "inreceptacleobject" => Pred::InReceptacleObject,
        "receptacletype" => Pred::ReceptacleType,
        "objecttype" => Pred::ObjectType,
        "cancontain" => Pred::CanContain,
        "holds" => Pred::Holds,
        "holdsany" => Pred::HoldsAny,
        "isclean" => Pred::Flag(FLAG_CLEAN),
        "ishot" => Pred::Flag(FLAG_HOT),
        "iscool" => Pred::Flag(FLAG_COOL),
        "ison" => Pred::Flag(FLAG_ON),
        "istoggled" => Pred::Flag(FLAG_TOGGLED),
        "issliced" => Pred::Flag(FLAG_SLICED),
        "cleanable" => Pred::Cleanable,
        "heatable" => Pred::Heatable,
        "coolable" => Pred::Coolable,
        "pickupable" => Pred::Pickupable,
        "moveable" => Pred::Moveable,
        "toggleable" => Pred::Toggleable,
        "sliceable" => Pred::Sliceable,
        other_name => other.get(other_name).map(|&i| Pred::Other(i)).unwrap_or(Pred::Never),
    }
}

impl Compiler<'_> {
    fn err(&self, msg: String) -> AlfworldError {
        AlfworldError::Pddl(format!("in the goal: {msg}"))
    }

    fn term(&self, a: &str) -> Result<Term, AlfworldError> {
        if a.starts_with('?') {
            self.scopes
                .iter()
                .rev()
                .find(|(n, _)| n == a)
                .map(|&(_, s)| Term::Var(s))
                .ok_or_else(|| self.err(format!("variable {a} is not bound by exists/forall")))
        } else {
            self.by_id.get(a).map(|&e| Term::Const(e)).ok_or_else(|| self.err(format!("unknown object '{a}'")))
        }
    }

    fn vars(&mut self, decl: &Sexpr) -> Result<Vec<(usize, Option<Kind>)>, AlfworldError> {
        let items = decl.list().ok_or_else(|| self.err("a quantifier without a variable list".into()))?;
        let mut out = Vec::new();
        for (name, ty) in typed_names(items) {
            // `object` is PDDL's root type: a variable of that type ranges over everything.
            let kind = match Kind::from_pddl_type(&ty) {
                Kind::Other | Kind::Object => None,
                k => Some(k),
            };
            let slot = self.slot_kinds.len();
            self.slot_kinds.push(kind);
            self.scopes.push((name, slot));
            out.push((slot, kind));
        }
        Ok(out)
    }

    fn node(&mut self, e: &Sexpr) -> Result<Node, AlfworldError> {
        let items = e.list().ok_or_else(|| self.err(format!("expected a formula, found '{}'", e.atom().unwrap_or(""))))?;
        // Fast Downward refuses an empty formula too (it reads the head of every list).
        if items.is_empty() {
            return Err(self.err("an empty formula '()'".into()));
        }
        let head = items.first().and_then(Sexpr::atom).unwrap_or("and");
        let rest = &items[1..];
        let formula = match head {
            "and" | "or" => {
                let parts = rest.iter().map(|x| self.node(x)).collect::<Result<Vec<_>, _>>()?;
                if head == "and" {
                    Formula::And(parts)
                } else {
                    Formula::Or(parts)
                }
            }
            "not" => Formula::Not(Box::new(self.node(items.get(1).ok_or_else(|| self.err("empty (not)".into()))?)?)),
            "imply" => {
                let a = self.node(items.get(1).ok_or_else(|| self.err("empty (imply)".into()))?)?;
                let b = self.node(items.get(2).ok_or_else(|| self.err("(imply) needs two parts".into()))?)?;
                let not_a = Node { free: a.free.clone(), formula: Formula::Not(Box::new(a)) };
                Formula::Or(vec![not_a, b])
            }
            "exists" | "forall" => {
                let depth = self.scopes.len();
                let vars = self.vars(items.get(1).ok_or_else(|| self.err(format!("empty ({head})")))?)?;
                let body = self.node(items.get(2).ok_or_else(|| self.err(format!("({head}) without a body")))?)?;
                self.scopes.truncate(depth);
                if head == "exists" {
                    Formula::Exists(vars, Box::new(body))
                } else {
                    Formula::Forall(vars, Box::new(body))
                }
            }
            "=" => {
                let a = self.term(items.get(1).and_then(Sexpr::atom).unwrap_or(""))?;
                let b = self.term(items.get(2).and_then(Sexpr::atom).unwrap_or(""))?;
                Formula::Eq(a, b)
            }
            name => {
                let args = rest
                    .iter()
                    .map(|x| x.atom().ok_or_else(|| self.err(format!("nested list inside ({name} ...)"))).and_then(|a| self.term(a)))
                    .collect::<Result<Vec<_>, _>>()?;
                Formula::Atom(pred_of(name, self.other), args)
            }
        };
        let mut free = Vec::new();
        let mut add = |t: &Term| {
            if let Term::Var(s) = t {
                if !free.contains(s) {
                    free.push(*s);
                }
            }
        };
        match &formula {
            Formula::Atom(_, args) => args.iter().for_each(&mut add),
            Formula::Eq(a, b) => {
                add(a);
                add(b);
            }
            _ => {}
        }
        let free_of_children = |n: &Node, bound: &[usize], free: &mut Vec<usize>| {
            for s in &n.free {
                if !bound.contains(s) && !free.contains(s) {
                    free.push(*s);
                }
            }
        };
        match &formula {
            Formula::And(ps) | Formula::Or(ps) => ps.iter().for_each(|p| free_of_children(p, &[], &mut free)),
            Formula::Not(p) => free_of_children(p, &[], &mut free),
            Formula::Exists(vars, body) | Formula::Forall(vars, body) => {
                let own: Vec<usize> = vars.iter().map(|v| v.0).collect();
                free_of_children(body, &own, &mut free)
            }
            _ => {}
        }
        Ok(Node { formula, free })
    }
}

impl Goal {
    pub fn compile(e: &Sexpr, by_id: &FxHashMap<String, usize>, other: &FxHashMap<String, usize>) -> Result<Goal, AlfworldError> {
        let mut c = Compiler { by_id, other, scopes: Vec::new(), slot_kinds: Vec::new() };
        let root = c.node(e)?;
        Ok(Goal { root, slot_kinds: c.slot_kinds })
    }

    /// Whether the goal holds in `state`.
    pub fn holds(&self, entities: &Entities, state: &State) -> bool {
        let mut ev = Eval { entities, state, kinds: &self.slot_kinds, b: vec![None; self.slot_kinds.len()] };
        ev.holds(&self.root)
    }
}

/// One fact's arguments (at most four, which covers every ALFRED predicate).
#[derive(Clone, Copy)]
struct Tup {
    a: [usize; 4],
    n: usize,
}

impl Tup {
    fn of(args: &[usize]) -> Tup {
        let mut a = [0; 4];
        a[..args.len()].copy_from_slice(args);
        Tup { a, n: args.len() }
    }

    fn args(&self) -> &[usize] {
        &self.a[..self.n]
    }
}

struct Eval<'a> {
    entities: &'a Entities,
    state: &'a State,
    kinds: &'a [Option<Kind>],
    b: Vec<Option<usize>>,
}

impl Eval<'_> {
    fn value(&self, t: Term) -> Option<usize> {
        match t {
            Term::Const(e) => Some(e),
            Term::Var(s) => self.b[s],
        }
    }

    fn bound(&self, n: &Node) -> bool {
        n.free.iter().all(|&s| self.b[s].is_some())
    }

    fn holds(&mut self, n: &Node) -> bool {
        match &n.formula {
            Formula::And(_) | Formula::Exists(..) => self.solve(vec![n]),
            Formula::Or(ps) => ps.iter().any(|p| if self.bound(p) { self.holds(p) } else { self.solve(vec![p]) }),
            Formula::Not(p) => {
                if self.bound(p) {
                    !self.holds(p)
                } else {
                    // Free variables under a negation range over their whole domain.
                    self.solve(vec![n])
                }
            }
            Formula::Forall(vars, body) => self.forall(vars, 0, body),
            Formula::Eq(a, b) => match (self.value(*a), self.value(*b)) {
                (Some(x), Some(y)) => x == y,
                _ => self.solve(vec![n]),
            },
            Formula::Atom(p, args) => {
                if self.bound(n) {
                    match args.iter().map(|&t| self.value(t)).collect::<Option<Vec<usize>>>() {
                        Some(vals) => self.fact(*p, &vals),
                        None => self.solve(vec![n]),
                    }
                } else {
                    self.solve(vec![n])
                }
            }
        }
    }

    fn forall(&mut self, vars: &[(usize, Option<Kind>)], i: usize, body: &Node) -> bool {
        if i == vars.len() {
            return self.holds(body);
        }
        let (slot, kind) = vars[i];
        for e in self.domain(kind) {
            self.b[slot] = Some(e);
            if !self.forall(vars, i + 1, body) {
                self.b[slot] = None;
                return false;
            }
        }
        self.b[slot] = None;
        true
    }

    fn domain(&self, kind: Option<Kind>) -> Vec<usize> {
        self.entities.all.iter().enumerate().filter(|(_, e)| kind.is_none_or(|k| e.kind == k)).map(|(i, _)| i).collect()
    }

    /// Satisfies a conjunction of pending formulas by backtracking over variable bindings.
    fn solve(&mut self, mut pending: Vec<&Node>) -> bool {
        // Flatten conjunctions and existentials (their variables are simply unbound slots).
        let mut i = 0;
        while i < pending.len() {
            match &pending[i].formula {
                Formula::And(ps) => {
                    let n = pending.swap_remove(i);
                    let _ = n;
                    pending.extend(ps.iter());
                }
                Formula::Exists(_, body) => {
                    pending[i] = body;
                }
                _ => i += 1,
            }
        }
        // Test everything already bound.
        let mut k = 0;
        while k < pending.len() {
            if self.bound(pending[k]) {
                let n = pending.swap_remove(k);
                if !self.holds(n) {
                    return false;
                }
            } else {
                k += 1;
            }
        }
        if pending.is_empty() {
            return true;
        }
        // Bind through the atom with the fewest matching facts.
        let best = pending
            .iter()
            .enumerate()
            .filter_map(|(i, n)| match &n.formula {
                Formula::Atom(p, _) => Some((self.estimate(*p), i)),
                _ => None,
            })
            .min();
        if let Some((_, i)) = best {
            let n = pending.swap_remove(i);
            let Formula::Atom(p, args) = &n.formula else { unreachable!() };
            let tuples = self.tuples(*p);
            for t in tuples {
                if t.n != args.len() {
                    continue;
                }
                let mut newly = Vec::new();
                let mut ok = true;
                for (&a, &v) in args.iter().zip(t.args()) {
                    match a {
                        Term::Const(c) => ok &= c == v,
                        Term::Var(s) => match self.b[s] {
                            Some(x) => ok &= x == v,
                            None => {
                                if self.kinds[s].is_some_and(|k| self.entities.all[v].kind != k) {
                                    ok = false;
                                } else {
                                    self.b[s] = Some(v);
                                    newly.push(s);
                                }
                            }
                        },
                    }
                    if !ok {
                        break;
                    }
                }
                if ok && self.solve(pending.clone()) {
                    for s in newly {
                        self.b[s] = None;
                    }
                    return true;
                }
                for s in newly {
                    self.b[s] = None;
                }
            }
            return false;
        }
        // Only non-atoms left with unbound variables: enumerate the first one's domain.
        let Some(slot) = pending[0].free.iter().copied().find(|&s| self.b[s].is_none()) else { return false };
        for e in self.domain(self.kinds[slot]) {
            self.b[slot] = Some(e);
            if self.solve(pending.clone()) {
                self.b[slot] = None;
                return true;
            }
        }
        self.b[slot] = None;
        false
    }

    fn estimate(&self, p: Pred) -> usize {
        match p {
            Pred::AtLocation | Pred::HoldsAny | Pred::Holds => 1,
            Pred::ObjectType | Pred::ReceptacleType => 2,
            Pred::Flag(_) | Pred::Toggleable => 3,
            Pred::InReceptacle | Pred::ReceptacleAtLocation | Pred::ObjectAtLocation => 10,
            _ => 20,
        }
    }

    /// Every fact of predicate `p` that holds now, as entity tuples.
    fn tuples(&self, p: Pred) -> Vec<Tup> {
        let g = self.entities;
        let s = self.state;
        let re = |r: usize| g.receptacles[r].entity;
        let oe = |o: usize| g.objects[o].entity;
        let le = |l: usize| g.locations[l];
        let mut out = Vec::new();
        let objs = |f: &dyn Fn(usize) -> bool, out: &mut Vec<Tup>| {
            for o in 0..g.objects.len() {
                if f(o) {
                    out.push(Tup::of(&[oe(o)]));
                }
            }
        };
        match p {
            Pred::AtLocation => {
                if let (Some(a), Some(l)) = (g.agent, s.agent_location) {
                    out.push(Tup::of(&[a, le(l)]));
                }
            }
            Pred::ReceptacleAtLocation => {
                for (r, info) in g.receptacles.iter().enumerate() {
                    if let Some(l) = info.location {
                        out.push(Tup::of(&[re(r), le(l)]));
                    }
                }
            }
            Pred::ObjectAtLocation => {
                for (o, ls) in s.object_locations.iter().enumerate() {
                    for &l in ls {
                        out.push(Tup::of(&[oe(o), le(l)]));
                    }
                }
            }
            Pred::Openable => {
                for (r, info) in g.receptacles.iter().enumerate() {
                    if info.openable {
                        out.push(Tup::of(&[re(r)]));
                    }
                }
            }
            Pred::Opened => {
                for r in 0..g.receptacles.len() {
                    if s.opened[r] {
                        out.push(Tup::of(&[re(r)]));
                    }
                }
            }
            Pred::InReceptacle => {
                for (r, os) in s.contents.iter().enumerate() {
                    for &o in os {
                        out.push(Tup::of(&[oe(o), re(r)]));
                    }
                }
            }
            Pred::IsReceptacleObject => objs(&|o| g.objects[o].receptacle_object, &mut out),
            Pred::InReceptacleObject => {
                for &(a, b) in &g.in_receptacle_object {
                    out.push(Tup::of(&[oe(a), oe(b)]));
                }
            }
            Pred::ReceptacleType => {
                for (r, info) in g.receptacles.iter().enumerate() {
                    for &t in &info.types {
                        out.push(Tup::of(&[re(r), t]));
                    }
                }
            }
            Pred::ObjectType => {
                for (o, info) in g.objects.iter().enumerate() {
                    for &t in &info.types {
                        out.push(Tup::of(&[oe(o), t]));
                    }
                }
            }
            Pred::CanContain => {
                for &(a, b) in &g.can_contain {
                    out.push(Tup::of(&[a, b]));
                }
            }
            Pred::Holds => {
                if let Some(a) = g.agent {
                    for &o in &s.held {
                        out.push(Tup::of(&[a, oe(o)]));
                    }
                }
            }
            Pred::HoldsAny => {
                if let (Some(a), true) = (g.agent, s.holds_any) {
                    out.push(Tup::of(&[a]));
                }
            }
            Pred::Flag(f) => objs(&|o| s.flags[o] & f != 0, &mut out),
            Pred::Cleanable => objs(&|o| g.objects[o].cleanable, &mut out),
            Pred::Heatable => objs(&|o| g.objects[o].heatable, &mut out),
            Pred::Coolable => objs(&|o| g.objects[o].coolable, &mut out),
            Pred::Pickupable => objs(&|o| g.objects[o].pickupable, &mut out),
            Pred::Moveable => objs(&|o| g.objects[o].moveable, &mut out),
            Pred::Toggleable => objs(&|o| g.objects[o].toggleable, &mut out),
            Pred::Sliceable => objs(&|o| g.objects[o].sliceable, &mut out),
            Pred::Other(i) => {
                for f in &g.other_facts {
                    if f[0] == i && f.len() <= 5 {
                        out.push(Tup::of(&f[1..]));
                    }
                }
            }
            Pred::Never => {}
        }
        out
    }

    /// Whether one ground fact holds.
    fn fact(&self, p: Pred, args: &[usize]) -> bool {
        let g = self.entities;
        let s = self.state;
        let ent = |i: usize| args.get(i).map(|&e| &g.all[e]);
        let of = |i: usize, k: Kind| ent(i).filter(|e| e.kind == k).map(|e| e.index);
        let obj = |i| of(i, Kind::Object);
        let rec = |i| of(i, Kind::Receptacle);
        let loc = |i| of(i, Kind::Location);
        let is_agent = |i| ent(i).is_some_and(|e| e.kind == Kind::Agent) && g.agent == args.get(i).copied();
        match p {
            Pred::AtLocation => is_agent(0) && loc(1).is_some() && s.agent_location == loc(1),
            Pred::ReceptacleAtLocation => rec(0).is_some_and(|r| g.receptacles[r].location.is_some() && g.receptacles[r].location == loc(1)),
            Pred::ObjectAtLocation => matches!((obj(0), loc(1)), (Some(o), Some(l)) if s.object_locations[o].contains(&l)),
            Pred::Openable => rec(0).is_some_and(|r| g.receptacles[r].openable),
            Pred::Opened => rec(0).is_some_and(|r| s.opened[r]),
            Pred::InReceptacle => matches!((obj(0), rec(1)), (Some(o), Some(r)) if s.contains(r, o)),
            Pred::IsReceptacleObject => obj(0).is_some_and(|o| g.objects[o].receptacle_object),
            Pred::InReceptacleObject => {
                matches!((obj(0), obj(1)), (Some(a), Some(b)) if g.in_receptacle_object.contains(&(a, b)))
            }
            Pred::ReceptacleType => rec(0).is_some_and(|r| args.get(1).is_some_and(|t| g.receptacles[r].types.contains(t))),
            Pred::ObjectType => obj(0).is_some_and(|o| args.get(1).is_some_and(|t| g.objects[o].types.contains(t))),
            Pred::CanContain => args.len() == 2 && g.can_contain.contains(&(args[0], args[1])),
            Pred::Holds => is_agent(0) && obj(1).is_some_and(|o| s.held.contains(&o)),
            Pred::HoldsAny => is_agent(0) && s.holds_any,
            Pred::Flag(f) => obj(0).is_some_and(|o| s.flags[o] & f != 0),
            Pred::Cleanable => obj(0).is_some_and(|o| g.objects[o].cleanable),
            Pred::Heatable => obj(0).is_some_and(|o| g.objects[o].heatable),
            Pred::Coolable => obj(0).is_some_and(|o| g.objects[o].coolable),
            Pred::Pickupable => obj(0).is_some_and(|o| g.objects[o].pickupable),
            Pred::Moveable => obj(0).is_some_and(|o| g.objects[o].moveable),
            Pred::Toggleable => obj(0).is_some_and(|o| g.objects[o].toggleable),
            Pred::Sliceable => obj(0).is_some_and(|o| g.objects[o].sliceable),
            Pred::Other(i) => {
                let mut key = vec![i];
                key.extend_from_slice(args);
                g.other_facts.contains(&key)
            }
            Pred::Never => false,
        }
    }
}

impl Goal {
    /// The entities the goal names (type constants such as `appletype`), in formula order.
    pub fn constants(&self) -> Vec<usize> {
        fn walk(n: &Node, out: &mut Vec<usize>) {
            let mut term = |t: &Term| {
                if let Term::Const(c) = t {
                    if !out.contains(c) {
                        out.push(*c);
                    }
                }
            };
            match &n.formula {
                Formula::Atom(_, args) => args.iter().for_each(&mut term),
                Formula::Eq(a, b) => {
                    term(a);
                    term(b);
                }
                Formula::And(ps) | Formula::Or(ps) => ps.iter().for_each(|p| walk(p, out)),
                Formula::Not(p) | Formula::Exists(_, p) | Formula::Forall(_, p) => walk(p, out),
            }
        }
        let mut out = Vec::new();
        walk(&self.root, &mut out);
        out
    }
}
