//! The classical PDDL subset beyond STRIPS (issue 21, item 2), on real IPC files vendored in
//! `tests/data/pddl-features` (see its SOURCE.md) and on small domains written here: each
//! feature loads, grounds, words its refusals in both dialects, and a fixed plan written in the
//! test data replays to the goal. An opt-in test walks a local copy of a benchmark suite.

use std::path::Path;
use std::sync::Arc;

use learnact::env::pddl::text::LEARNACT;
use learnact::env::pddl::{load_world, parse_domain, planner, LoadError, PddlEnv, PddlSpec, PddlWorld, Source};
use learnact::env::{Dialect, Environment};

fn world_from(domain: &str, problem: &str, dialect: Dialect) -> Result<Arc<PddlWorld>, LoadError> {
    let d = parse_domain(&Source { name: "domain.pddl", text: domain })?;
    load_world(d, &Source { name: "problem.pddl", text: problem }, |d| Ok(PddlSpec::derive(d)), dialect)
}

fn vendored(dir: &str, problem: &str) -> (String, String) {
    let root = super::support::data("pddl-features").join(dir);
    let read = |f: &str| std::fs::read_to_string(root.join(f)).unwrap_or_else(|e| panic!("{dir}/{f}: {e}"));
    (read("domain.pddl"), read(problem))
}

fn env_for(dir: &str, problem: &str, dialect: Dialect) -> PddlEnv {
    let (d, p) = vendored(dir, problem);
    PddlEnv::new(world_from(&d, &p, dialect).unwrap_or_else(|e| panic!("{dir}: {e}")))
}

/// The call an agent writes for a plan line such as `(fly plane1 city0 city1 fl2 fl1)`.
fn call_for(world: &PddlWorld, line: &str) -> String {
    let inner = line.trim().trim_start_matches('(').trim_end_matches(')').to_lowercase();
    let mut words = inner.split_whitespace();
    let name = words.next().unwrap();
    let task = &world.task;
    let schema = task.domain.actions.iter().position(|a| a.name == name).unwrap_or_else(|| panic!("no action {name}"));
    let objects: Vec<_> = words.map(|w| task.object_id(w).unwrap_or_else(|| panic!("no object {w}"))).collect();
    let id = task.action_id(schema, &objects).unwrap_or_else(|| panic!("{line} was not grounded"));
    world.call_text(id)
}

/// Replays every line of a plan file, each valid, the goal reached only after the last.
fn replay(env: &mut PddlEnv, plan: &str) -> usize {
    let world = env.world().clone();
    let lines: Vec<&str> = plan.lines().filter(|l| l.trim_start().starts_with('(')).collect();
    env.reset();
    assert!(!env.success(), "the goal must not hold before the plan");
    for (i, line) in lines.iter().enumerate() {
        let r = env.step(&call_for(&world, line));
        assert!(r.valid, "step {} {line}: {}", i + 1, r.observation);
        assert_eq!(r.done, i + 1 == lines.len(), "step {} {line}: done too early or not at the end", i + 1);
    }
    assert!(env.success());
    lines.len()
}

fn plan_file(dir: &str, name: &str) -> String {
    std::fs::read_to_string(super::support::data("pddl-features").join(dir).join(name)).unwrap()
}

#[test]
fn zenotravel_with_glued_variables_replays_in_both_dialects() {
    // The FD suite's zenotravel writes `(aircraft?a)` and upper-case names in its problem.
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        let mut env = env_for("zenotravel", "p01.pddl", dialect);
        assert_eq!(replay(&mut env, &plan_file("zenotravel", "p01.plan")), 7);
        assert_eq!(env.plan_cost(), None, "a domain without action costs reports none");
    }
}

#[test]
fn storage_either_and_a_type_declared_twice_replay() {
    let env = env_for("storage", "p01.pddl", Dialect::Clean);
    let domain = &env.world().task.domain;
    assert!(domain.is_subtype("storearea", "surface"), "the second declaration of area gives its parent");
    assert_eq!(domain.predicates[1].params[0].ty, "(either storearea crate)");
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        let mut env = env_for("storage", "p01.pddl", dialect);
        assert_eq!(replay(&mut env, &plan_file("storage", "p01.plan")), 2);
    }
}

#[test]
fn elevators_action_costs_add_up_and_leave_the_goal_test_alone() {
    let mut env = env_for("elevators", "p01.pddl", Dialect::Clean);
    let world = env.world().clone();
    assert!(world.task.domain.has_costs);
    assert_eq!(replay(&mut env, &plan_file("elevators", "p01.plan")), 14);
    // 9 + 9 + 6 + 7 + 6 + 7, worked out by hand from the problem's travel-slow table.
    assert_eq!(env.plan_cost(), Some(44));
    env.reset();
    assert_eq!(env.plan_cost(), Some(0));
    let first = call_for(&world, "(move-up-slow slow1-0 n4 n8)");
    let r = env.step(&first);
    assert!(r.valid && !r.done, "{first}: {}", r.observation);
    assert_eq!(env.plan_cost(), Some(9));
    // A refused step costs nothing.
    let r = env.step(&first);
    assert!(!r.valid);
    assert_eq!(env.plan_cost(), Some(9));
}

#[test]
fn elevators_costs_in_the_learnact_dialect() {
    // The original's parser skips groundings with a repeated object, so only the first moves
    // are replayed here (the plan's `leave p2 slow0-0 n1 n1 n0` repeats n1).
    let mut env = env_for("elevators", "p01.pddl", Dialect::Learnact);
    let world = env.world().clone();
    for line in ["(move-up-slow slow1-0 n4 n8)", "(board p0 slow1-0 n8 n0 n1)", "(move-down-slow slow1-0 n8 n4)"] {
        assert!(env.step(&call_for(&world, line)).valid, "{line}");
    }
    assert_eq!(env.plan_cost(), Some(18));
}

#[test]
fn assembly_quantifiers_disjunctions_and_conditional_effects_replay() {
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        let mut env = env_for("assembly", "prob02.pddl", dialect);
        assert_eq!(replay(&mut env, &plan_file("assembly", "prob02.plan")), 28);
    }
}

#[test]
fn assembly_conditional_effect_fires_only_when_its_condition_holds() {
    let mut env = env_for("assembly", "prob02.pddl", Dialect::Clean);
    let world = env.world().clone();
    let task = &world.task;
    let complete = |env: &PddlEnv, whole: &str| {
        let pred = task.domain.predicates.iter().position(|p| p.name == "complete").unwrap() as u16;
        task.atom_id(pred, &[task.object_id(whole).unwrap()]).is_some_and(|a| env.state().contains(a))
    };
    // Each part is assembled (a refused step would leave `complete` false for another reason),
    // and hack is not the whole goal.
    let assemble = |env: &mut PddlEnv, line: &str| {
        let r = env.step(&call_for(&world, line));
        assert!(r.valid && !r.done, "{line}: {}", r.observation);
    };
    assemble(&mut env, "(assemble frob hack)");
    assemble(&mut env, "(assemble foobar hack)");
    assert!(!complete(&env, "hack"), "tube is still missing");
    assemble(&mut env, "(assemble tube hack)");
    assert!(complete(&env, "hack"), "the last part completes the whole");
}

#[test]
fn assembly_refusals_name_the_failing_condition() {
    let mut env = env_for("assembly", "prob02.pddl", Dialect::Clean);
    let world = env.world().clone();
    let call = call_for(&world, "(assemble whatsis socket)");
    let r = env.step(&call);
    assert!(!r.valid);
    assert_eq!(
        r.observation,
        format!(
            "{call} is not possible now: its condition (forall (?res - resource) (or (not (requires socket ?res)) (committed ?res socket))) does not hold."
        )
    );
    let mut env = env_for("assembly", "prob02.pddl", Dialect::Learnact);
    let r = env.step(&call);
    assert_eq!((r.valid, r.observation.as_str()), (false, LEARNACT.no_effect.as_str()));
}

#[test]
fn derived_predicates_are_recomputed_after_every_action() {
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        let mut env = env_for("blocks-axioms", "p01.pddl", dialect);
        assert_eq!(replay(&mut env, &plan_file("blocks-axioms", "p01.plan")), 6);
    }
    let mut env = env_for("blocks-axioms", "p01.pddl", Dialect::Clean);
    let world = env.world().clone();
    assert!(!world.task.axioms.is_empty());
    // (clear a) is derived: c is on a, so a cannot be picked up.
    let call = call_for(&world, "(pick-up a)");
    let r = env.step(&call);
    assert!(!r.valid);
    assert!(r.observation.starts_with(&format!("{call} is not possible now: it requires that ")), "{}", r.observation);
    assert!(r.observation.contains("clear") && r.observation.ends_with("which is not the case."), "{}", r.observation);
    // Holding c makes (handempty) false and (clear a) true at once.
    let r = env.step(&call_for(&world, "(unstack c a)"));
    assert!(r.valid);
    // Derived facts change with every step, so the observation states them each time.
    let clear_a = learnact::env::pddl::text::clean_literal(&world.spec, "clear", &["a"]);
    assert!(r.observation.contains(clear_a.trim_end_matches('.')), "{}", r.observation);
    assert!(!env.step(&call_for(&world, "(pick-up b)")).valid, "the hand is not empty");
    assert!(env.step(&call_for(&world, "(put-down c)")).valid);
    assert!(env.step(&call_for(&world, "(pick-up a)")).valid, "a is clear now");
}

/// A small domain for the sentences of negation, equality and `either`.
const ROOMS: &str = "(define (domain rooms) (:requirements :typing :negative-preconditions :equality)
  (:types robot box - thing room)
  (:predicates (at ?t - (either robot box) ?r - room) (locked ?r - room) (holding ?r - robot ?b - box) (free ?r - robot))
  (:action go :parameters (?r - robot ?from ?to - room)
    :precondition (and (at ?r ?from) (not (= ?from ?to)) (not (locked ?to)))
    :effect (and (at ?r ?to) (not (at ?r ?from))))
  (:action push :parameters (?t - (either robot box) ?from ?to - room)
    :precondition (and (at ?t ?from) (not (= ?from ?to)) (not (locked ?to)))
    :effect (and (at ?t ?to) (not (at ?t ?from))))
  (:action unlock :parameters (?r - robot ?x - room) :precondition (and (locked ?x) (exists (?y - room) (at ?r ?y))) :effect (not (locked ?x))))";
const ROOMS_P: &str = "(define (problem r1) (:domain rooms) (:objects r2d2 - robot crate - box kitchen hall - room)
  (:init (at r2d2 kitchen) (at crate kitchen) (locked hall) (free r2d2))
  (:goal (and (at crate hall) (not (locked hall)) (not (at r2d2 kitchen)))))";

#[test]
fn negation_equality_and_either_in_both_dialects() {
    let world = world_from(ROOMS, ROOMS_P, Dialect::Clean).unwrap();
    let mut env = PddlEnv::new(world.clone());
    let go = call_for(&world, "(go r2d2 kitchen hall)");
    let r = env.step(&go);
    // The sentence of the atom is the spec's (derived from the PDDL here).
    let locked = learnact::env::pddl::text::clean_literal(&world.spec, "locked", &["hall"]);
    assert_eq!(
        r.observation,
        format!("{go} is not possible now: it requires this to be false, and it is true: {}", learnact::env::pddl::text::lower_first(&locked))
    );
    // Equality is settled at grounding, so this action is not even grounded; the refusal still
    // names the reason.
    let same = format!("{}('r2d2', 'kitchen', 'kitchen')", world.spec.actions[0].python);
    let r = env.step(&same);
    assert_eq!(r.observation, format!("{same} is not possible now: it requires two different objects, and 'kitchen' is given twice."));
    for line in ["(unlock r2d2 hall)", "(push crate kitchen hall)", "(go r2d2 kitchen hall)"] {
        let r = env.step(&call_for(&world, line));
        assert!(r.valid, "{line}: {}", r.observation);
    }
    assert!(env.success(), "a goal with negative conjuncts holds");
    // `either`: push takes the robot and the box, but not a room.
    let push = &world.actions[1];
    assert_eq!(push.params[0].kind, "(either robot box)");
    let r = env.step("push('hall', 'kitchen', 'hall')");
    assert!(!r.valid && r.observation.contains("(either robot box)"), "{}", r.observation);
    let learnact = PddlEnv::new(world_from(ROOMS, ROOMS_P, Dialect::Learnact).unwrap());
    let mut learnact = learnact;
    // The original's parser looks for an action with some applicable grounding; no `go`
    // applies while the hall is locked, so it answers as for an unreadable command.
    let r = learnact.step(&go);
    assert_eq!((r.valid, r.observation.as_str()), (false, LEARNACT.parse_failure.as_str()));
    assert!(learnact.step(&call_for(&world, "(unlock r2d2 hall)")).valid);
    assert!(learnact.step(&go).valid);
}

#[test]
fn goal_progress_counts_conditions_beyond_atoms() {
    let mut env = PddlEnv::new(world_from(ROOMS, ROOMS_P, Dialect::Clean).unwrap());
    let world = env.world().clone();
    assert_eq!(world.task.goal_size(), 3);
    // (not (locked hall)) is one of three conjuncts.
    let r = env.step(&call_for(&world, "(unlock r2d2 hall)"));
    assert!((r.progress - 1.0 / 3.0).abs() < 1e-9, "{}", r.progress);
}

#[test]
fn unsupported_pddl_is_not_called_malformed() {
    let durative = "(define (domain d) (:requirements :durative-actions) (:predicates (p))\n  (:durative-action a :parameters () :duration (= ?duration 1)\n    :condition (at start (p)) :effect (at end (p))))";
    let e = world_from(durative, "(define (problem q) (:domain d) (:init) (:goal (p)))", Dialect::Clean).unwrap_err().to_string();
    assert_eq!(e, "domain domain.pddl: unsupported PDDL: durative actions (line 2, column 3)");
    let numeric = "(define (domain n) (:predicates (at ?x)) (:functions (fuel) - number)\n (:action go :parameters (?x) :precondition (>= (fuel) 1) :effect (and (at ?x) (decrease (fuel) 1))))";
    let e = world_from(numeric, "(define (problem q) (:domain n) (:init) (:goal (at a)))", Dialect::Clean).unwrap_err().to_string();
    assert_eq!(e, "domain domain.pddl: unsupported PDDL: numeric fluents (the comparison '>=') (line 2, column 46)");
    let e = world_from(ROOMS, "(define (problem q) (:domain rooms) (:objects a - robot) (:init (free a)) (:goal (at a)))", Dialect::Clean).unwrap_err();
    assert!(e.to_string().starts_with("malformed problem problem.pddl: "), "{e}");
}

#[test]
fn grounding_stays_bounded_with_the_bound_in_the_sentence() {
    let objects: Vec<String> = (0..48).map(|i| format!("o{i}")).collect();
    let domain = "(define (domain big) (:predicates (p ?a ?b ?c ?d) (q))
      (:action a :parameters () :precondition (forall (?a ?b ?c ?d) (p ?a ?b ?c ?d)) :effect (q))
      (:action b :parameters (?a ?b ?c ?d) :precondition (q) :effect (p ?a ?b ?c ?d)))";
    let problem = format!("(define (problem b) (:domain big) (:objects {}) (:init) (:goal (q)))", objects.join(" "));
    let e = world_from(domain, &problem, Dialect::Clean).unwrap_err().to_string();
    assert_eq!(e, "cannot ground problem problem.pddl: the ground conditions and effects have more than 5000000 parts; the problem is too large");
}

/// Folding (IPC 2023), the one problem of Fast Downward's collection grounding refused (more
/// than 5,000,000 parts): `rotate-second-pass` reads four disjuncts of equalities and
/// `COORD-INC` facts that, tested after the top-level atoms, let every pair of free
/// coordinates through. Split as Fast Downward's translator splits disjunctions, each
/// disjunct's facts join the match, and the task grounds; Fast Downward's own plan (178 steps,
/// cost 12) replays with the cost it reports (in the clean dialect: the learnact dialect keeps
/// the original's refusal of repeated objects).
#[test]
fn folding_grounds_through_its_disjuncts_and_fast_downwards_plan_replays() {
    let root = super::support::data("folding");
    let read = |f: &str| std::fs::read_to_string(root.join(f)).unwrap();
    let (d, p, plan) = (read("domain.pddl"), read("p01.pddl"), read("p01.plan"));
    for dialect in [Dialect::Clean, Dialect::Learnact] {
        let world = world_from(&d, &p, dialect).unwrap_or_else(|e| panic!("{e}"));
        let task = &world.task;
        let second_pass = task.domain.actions.iter().position(|a| a.name == "rotate-second-pass").unwrap();
        // Each ground second pass moves a node to a free neighbour of its predecessor: the
        // disjunct its heading names holds for it, whatever the state.
        let neighbours = task.actions_of_schema[second_pass].iter().all(|&a| {
            let action = &task.actions[a as usize];
            let name = |i: usize| task.objects[action.args[i] as usize].as_str();
            let coord = |i: usize| name(i)[1..].parse::<i32>().unwrap();
            let (dx, dy) = (coord(5) - coord(1), coord(6) - coord(2));
            matches!((name(3), dx, dy), ("up", 0, 1) | ("down", 0, -1) | ("left", -1, 0) | ("right", 1, 0))
        });
        assert!(neighbours, "a second pass grounded for a coordinate its heading does not lead to");
        let mut env = PddlEnv::new(world.clone());
        if dialect == Dialect::Learnact {
            // The original environment takes no action whose objects repeat, and the plan's
            // second step names n1 twice (`rotate-first-pass n1 clockwise n1 n2 …`).
            env.reset();
            let first_two: Vec<&str> = plan.lines().take(2).collect();
            assert!(env.step(&call_for(&world, first_two[0])).valid);
            assert!(!env.step(&call_for(&world, first_two[1])).valid, "the learnact dialect keeps the original's rule");
            continue;
        }
        assert_eq!(replay(&mut env, &plan), 178);
        assert_eq!(env.plan_cost(), Some(12), "Fast Downward's `; cost = 12`");
    }
}

#[test]
fn a_missing_action_cost_is_one_sentence() {
    let (d, p) = vendored("elevators", "p01.pddl");
    let p = p.replace("(= (travel-slow n4 n8) 9)", "");
    let e = world_from(&d, &p, Dialect::Clean).unwrap_err().to_string();
    assert!(e.contains("costs (travel-slow n4 n8), which ':init' gives no value"), "{e}");
}

/// The domain file of a problem in a benchmark folder: `domain.pddl`, or one named after the
/// problem (`p01-domain.pddl`, `domain_p01.pddl`, `domain-p01.pddl`).
fn domain_of(dir: &Path, problem: &str) -> Option<std::path::PathBuf> {
    let stem = problem.trim_end_matches(".pddl");
    [format!("{stem}-domain.pddl"), format!("domain_{stem}.pddl"), format!("domain-{stem}.pddl"), "domain.pddl".to_string()]
        .into_iter()
        .map(|n| dir.join(n))
        .find(|p| p.exists())
}

/// What a walk over a folder of benchmark domains found: for each domain folder with a domain
/// file and a problem, its name and what became of its first problem.
#[derive(Default)]
struct SuiteShare {
    total: usize,
    loaded: usize,
    replayed: usize,
    /// `domain: what went wrong`, for every domain that did not load or did not replay.
    failures: Vec<String>,
}

impl SuiteShare {
    fn summary(&self) -> String {
        let pct = |n: usize| if self.total == 0 { 0.0 } else { 100.0 * n as f64 / self.total as f64 };
        format!("{} of {} domains load ({:.0}%); {} replay a plan ({:.0}%)", self.loaded, self.total, pct(self.loaded), self.replayed, pct(self.replayed))
    }
}

/// Loads the first problem of every domain folder under `root`, finds a plan with the crate's
/// planner (at most `expansions` expansions) and replays it in the environment: every step
/// valid, the goal reached after the last.
fn suite_share(root: &Path, expansions: usize) -> SuiteShare {
    let mut dirs: Vec<_> = std::fs::read_dir(root).unwrap().filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_dir()).collect();
    dirs.sort();
    let mut share = SuiteShare::default();
    for dir in dirs {
        let mut problems: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".pddl") && !n.contains("domain"))
            .collect();
        problems.sort();
        let Some(problem) = problems.first() else { continue };
        let Some(domain) = domain_of(&dir, problem) else { continue };
        share.total += 1;
        let name = dir.file_name().unwrap().to_string_lossy().into_owned();
        let d = std::fs::read_to_string(&domain).unwrap();
        let p = std::fs::read_to_string(dir.join(problem)).unwrap();
        let world = match world_from(&d, &p, Dialect::Clean) {
            Ok(w) => w,
            Err(e) => {
                share.failures.push(format!("{name}: does not load: {e}"));
                continue;
            }
        };
        share.loaded += 1;
        let plan = match planner::plan(&world.task, expansions) {
            Ok(plan) => plan,
            Err(e) => {
                share.failures.push(format!("{name}: loads; no plan found ({e})"));
                continue;
            }
        };
        let mut env = PddlEnv::new(world.clone());
        env.reset();
        let refused = plan.iter().enumerate().find_map(|(i, &a)| {
            let call = world.call_text(a);
            let r = env.step(&call);
            (!r.valid).then(|| format!("step {} {call} was refused: {}", i + 1, r.observation))
        });
        match refused {
            Some(why) => share.failures.push(format!("{name}: a plan of {} steps does not replay: {why}", plan.len())),
            None if !env.success() => share.failures.push(format!("{name}: a plan of {} steps does not reach the goal", plan.len())),
            None => share.replayed += 1,
        }
    }
    share
}

/// The walk itself, on the five domains vendored here: all load, and four replay the planner's
/// plan; the crate's planner finds none for assembly's prob02 within 200,000 expansions (its
/// hand-written plan replays in `assembly_quantifiers_disjunctions_and_conditional_effects_replay`).
/// A walk that counted nothing, or a replay that stopped checking, fails here.
#[test]
fn the_vendored_domains_load_and_replay_the_planners_plan() {
    let share = suite_share(&super::support::data("pddl-features"), 200_000);
    let failed = share.failures.join("\n");
    assert_eq!((share.total, share.loaded, share.replayed), (5, 5, 4), "{}:\n{failed}", share.summary());
    assert_eq!(share.failures.len(), 1, "{failed}");
    assert!(share.failures[0].starts_with("assembly: loads; no plan found"), "{failed}");
}

/// What the walk over Fast Downward's benchmark collection (`aibasel/downward-benchmarks` at
/// commit e21d49c) found on 2026-12-22 with the crate's planner at 200,000 expansions (two hours
/// on a busy machine): 145 domain folders with a domain file and a problem; all load but
/// folding-sat23-adl (its grounding passes the bound); the planner finds no plan for 16 of them
/// (assembly, barman-mco14, caldera-split-sat18, cavediving, citycar-sat14, flashfill,
/// labyrinth-sat23, both quantum-layout, both ricochet-robots, schedule, both snake,
/// visitall-sat11 and -sat14); every plan it finds replays to the goal. The test fails when a
/// smaller share loads or replays. Since then folding loads too (grounding splits disjunctions:
/// `folding_grounds_through_its_disjuncts_and_fast_downwards_plan_replays`); the two-hour walk
/// has not been rerun, so the pinned share stays the one measured.
const SUITE_TOTAL: usize = 145;
const SUITE_LOADED: usize = 144;
const SUITE_REPLAYED: usize = 128;

/// Opt-in: `LEARNACT_PDDL_SUITE=/path/to/downward-benchmarks cargo test --test all suite_share -- --ignored --nocapture`
/// loads the first problem of every domain folder, finds a plan with the crate's planner and
/// replays it in the environment, prints what failed and the shares, and fails when a smaller
/// share loads or replays than the one measured (`SUITE_*` above), or a plan found does not
/// replay, naming what failed.
#[test]
#[ignore = "needs LEARNACT_PDDL_SUITE: a folder of benchmark domains (e.g. downward-benchmarks), not shipped"]
fn suite_share_that_loads_and_replays() {
    let Ok(root) = std::env::var("LEARNACT_PDDL_SUITE") else {
        panic!("set LEARNACT_PDDL_SUITE to a folder of benchmark domains (one folder per domain)");
    };
    let share = suite_share(Path::new(&root), 200_000);
    for failure in &share.failures {
        println!("{failure}");
    }
    println!("{}", share.summary());
    let failed = share.failures.join("\n");
    assert!(share.total > 0, "{root} holds no domain folder with a domain file and a problem");
    // At least the measured share: n of total >= pinned of pinned total, in integers.
    assert!(
        share.loaded * SUITE_TOTAL >= SUITE_LOADED * share.total,
        "{}; measured before: {SUITE_LOADED} of {SUITE_TOTAL} load. What failed:\n{failed}",
        share.summary()
    );
    assert!(
        share.replayed * SUITE_TOTAL >= SUITE_REPLAYED * share.total,
        "{}; measured before: {SUITE_REPLAYED} of {SUITE_TOTAL} replay. What failed:\n{failed}",
        share.summary()
    );
    // The planner may fall short; the environment may not: a plan it found that does not
    // replay is a fidelity failure whatever the share.
    let unfaithful: Vec<&String> = share.failures.iter().filter(|f| f.contains("does not replay") || f.contains("does not reach the goal")).collect();
    assert!(unfaithful.is_empty(), "plans that do not replay: {unfaithful:#?}");
}

#[test]
fn play_shows_the_plan_cost_of_a_domain_with_action_costs() {
    use std::io::Write;
    let dir = super::support::data("pddl-features/elevators");
    let mut env = env_for("elevators", "p01.pddl", Dialect::Clean);
    let world = env.world().clone();
    let plan = plan_file("elevators", "p01.plan");
    let calls: Vec<String> = plan.lines().filter(|l| l.starts_with('(')).map(|l| call_for(&world, l)).collect();
    env.reset();
    let mut child = super::support::learnact_command()
        .args(["play", "--domain", dir.join("domain.pddl").to_str().unwrap(), "--problem", dir.join("p01.pddl").to_str().unwrap()])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(format!("{}\n", calls.join("\n")).as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    // Not a terminal: one JSON line per step.
    let lines: Vec<serde_json::Value> = stdout.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), calls.len() + 1);
    assert_eq!(lines[1]["cost"], 9, "{}", lines[1]);
    let last = &lines[calls.len()];
    assert_eq!((last["cost"].as_u64(), last["done"].as_bool()), (Some(44), Some(true)), "{last}");
    // Without action costs a step line has no cost field.
    let mut child = super::support::learnact_command()
        .args(["play", "--env", "blockworld"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(b"look\n").unwrap();
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let step: serde_json::Value = serde_json::from_str(stdout.lines().nth(1).unwrap()).unwrap();
    assert_eq!(step["step"], 1, "{step}");
    assert!(step.get("cost").is_none(), "{step}");
}

/// `play --plan` with the arguments after it; (exit success, stdout lines as JSON, stderr).
fn play_plan(dir: &str, problem: &str, plan_text: &str) -> (bool, Vec<serde_json::Value>, String) {
    let data = super::support::data(&format!("pddl-features/{dir}"));
    let plan = std::env::temp_dir().join(format!("learnact-plan-{}-{dir}-{}.plan", std::process::id(), plan_text.len()));
    std::fs::write(&plan, plan_text).unwrap();
    let out = super::support::learnact_command()
        .args(["play", "--domain", data.join("domain.pddl").to_str().unwrap(), "--problem", data.join(problem).to_str().unwrap()])
        .args(["--plan", plan.to_str().unwrap()])
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let _ = std::fs::remove_file(&plan);
    let lines = String::from_utf8_lossy(&out.stdout).lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    (out.status.success(), lines, String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn play_replays_a_planners_plan_file() {
    // Fast Downward writes lower case; other planners upper case. Comments and blank lines are skipped.
    let plan = plan_file("zenotravel", "p01.plan").to_uppercase().replace("; COST", "\n; cost");
    let (ok, lines, err) = play_plan("zenotravel", "p01.pddl", &plan);
    assert!(ok, "{err}");
    assert_eq!(lines.len(), 8, "the start and seven steps");
    assert_eq!(lines[1]["action"], "refuel('plane1', 'city0', 'fl1', 'fl2')");
    assert!(lines[1..].iter().all(|l| l["valid"] == true), "{lines:?}");
    assert_eq!((lines[7]["done"].as_bool(), lines[6]["done"].as_bool()), (Some(true), Some(false)));
    // Action costs: the last line carries the plan's cost.
    let (ok, lines, err) = play_plan("elevators", "p01.pddl", &plan_file("elevators", "p01.plan"));
    assert!(ok, "{err}");
    assert_eq!(lines.last().unwrap()["cost"], 44);
}

#[test]
fn play_plan_fails_with_the_step_that_was_refused_or_a_short_plan() {
    let plan = plan_file("zenotravel", "p01.plan");
    let (ok, lines, err) = play_plan("zenotravel", "p01.pddl", &plan.replacen("(refuel plane1 city0 fl1 fl2)", "(debark person1 plane1 city0)", 1));
    assert!(!ok);
    assert!(err.contains("step 1, debark('person1', 'plane1', 'city0'), was refused"), "{err}");
    assert_eq!(lines[1]["valid"], false);
    let short: String = plan.lines().take(3).map(|l| format!("{l}\n")).collect();
    let (ok, _, err) = play_plan("zenotravel", "p01.pddl", &short);
    assert!(!ok);
    assert!(err.contains("the goal does not hold after the plan's 3 steps"), "{err}");
    let (ok, _, err) = play_plan("zenotravel", "p01.pddl", "fly plane1 city0 city1 fl1 fl0\n");
    assert!(!ok);
    assert!(err.contains("line 1: \"fly plane1 city0 city1 fl1 fl0\" is not a plan step"), "{err}");
}

/// The cost of driving from t0 to the goal town of each problem in `tests/data/action-costs`.
const ROAD_COSTS: [(&str, u64); 4] = [("p1", 2), ("p2", 6), ("p3", 11), ("p4", 17)];

#[test]
fn an_episode_in_an_action_cost_domain_reports_its_plan_cost() {
    use super::support::{fresh_dir, run_learnact};
    let root = fresh_dir("action-costs", "train");
    let problems = super::support::data("action-costs");
    let run = root.join("run");
    let args = ["train", "--review", "auto", "--method", "act", "--model", "scripted", "--headless"];
    let domain = problems.join("domain.pddl");
    let dirs = ["--domain", domain.to_str().unwrap(), "--problems", problems.to_str().unwrap(), "--run-dir", run.to_str().unwrap()];
    let out = run_learnact(&[&args[..], &dirs[..]].concat());
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    // results.json: each solved test problem carries the cost of its actions.
    let results: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(run.join("results.json")).unwrap()).unwrap();
    let tested = results["problems"].as_array().unwrap();
    assert!(!tested.is_empty());
    for p in tested {
        let name = p["problem"].as_str().unwrap();
        let expected = ROAD_COSTS.iter().find(|(n, _)| name.contains(n)).map(|(_, c)| *c).unwrap_or_else(|| panic!("{name}"));
        assert_eq!((p["success"].as_bool(), p["cost"].as_u64()), (Some(true), Some(expected)), "{p}");
    }
    // The event log's episode records, the headless progress lines and the results table.
    let events = std::fs::read_to_string(run.join("events.jsonl")).unwrap();
    let finished: Vec<serde_json::Value> =
        events.lines().map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()).filter(|e| e["type"] == "episode_finished").collect();
    assert!(!finished.is_empty() && finished.iter().all(|e| e["cost"].is_u64()), "{finished:?}");
    let progress = String::from_utf8_lossy(&out.stderr);
    assert!(progress.contains("(4 valid, plan cost 17)"), "the headless progress lines: {progress}");
    let table = std::fs::read_to_string(run.join("results.md")).unwrap();
    assert!(table.contains("| valid steps | plan cost |"), "{table}");
    // compare: the mean cost over solved problems.
    let out = run_learnact(&["compare", run.to_str().unwrap(), run.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    let mean = tested.iter().map(|p| p["cost"].as_u64().unwrap()).sum::<u64>() as f64 / tested.len() as f64;
    assert!(text.contains(&format!("| plan cost (mean over solved) | {mean:.1} ({} solved) |", tested.len())), "{text}");
}

#[test]
fn a_domain_without_action_costs_reports_no_plan_cost() {
    use super::support::{fresh_dir, run_learnact};
    let root = fresh_dir("action-costs", "none");
    let run = root.join("run");
    let out = run_learnact(&[
        "train",
        "--review",
        "auto",
        "--method",
        "act",
        "--model",
        "scripted",
        "--headless",
        "--env",
        "gripper",
        "--test",
        "p01",
        "--run-dir",
        run.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let results = std::fs::read_to_string(run.join("results.json")).unwrap();
    assert!(!results.contains("\"cost\""), "{results}");
    assert!(!std::fs::read_to_string(run.join("results.md")).unwrap().contains("plan cost"));
}

#[test]
fn a_domains_instruction_says_what_each_action_costs() {
    use learnact::agent::EnvParts;
    let dir = super::support::data("action-costs");
    let d = std::fs::read_to_string(dir.join("domain.pddl")).unwrap();
    let p = std::fs::read_to_string(dir.join("p2.pddl")).unwrap();
    let parts = EnvParts::for_domain(&world_from(&d, &p, Dialect::Clean).unwrap()).unwrap();
    assert!(parts.instruction.contains("Actions have costs: each action below says what it costs"), "{}", parts.instruction);
    assert!(parts.instruction.contains("A cost written like road-length(from_, to) is a number the problem fixes"), "{}", parts.instruction);
    assert!(parts.instruction.contains("; afterwards at(from_) no longer hold; costs road-length(from_, to)."), "{}", parts.instruction);
    // Elevators: numbers and functions, and actions that cost nothing.
    let (d, p) = vendored("elevators", "p01.pddl");
    let parts = EnvParts::for_domain(&world_from(&d, &p, Dialect::Clean).unwrap()).unwrap();
    assert!(parts.instruction.contains("costs travel-slow(f1, f2).") && parts.instruction.contains("costs 0."), "{}", parts.instruction);
    // Without action costs nothing is said about them.
    let (d, p) = vendored("zenotravel", "p01.pddl");
    let parts = EnvParts::for_domain(&world_from(&d, &p, Dialect::Clean).unwrap()).unwrap();
    assert!(!parts.instruction.contains("cost"), "{}", parts.instruction);
}

#[test]
fn the_learners_prompt_says_the_domain_has_action_costs() {
    use super::support::{fresh_dir, run_learnact};
    let root = fresh_dir("action-costs", "learn");
    let problems = super::support::data("action-costs");
    let domain = problems.join("domain.pddl");
    let run = root.join("run");
    let args = ["train", "--review", "auto", "--model", "scripted", "--samples", "1", "--iterations", "1", "--headless"];
    let dirs = ["--domain", domain.to_str().unwrap(), "--problems", problems.to_str().unwrap(), "--run-dir", run.to_str().unwrap()];
    let out = run_learnact(&[&args[..], &dirs[..]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let md = root.join("run.md");
    let out = run_learnact(&["export", run.to_str().unwrap(), "--transcripts", "md", "--out", md.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&md).unwrap();
    // The learner's first exchange (creating actions), up to the next section.
    let start = text.find("## Learner exchange 1: create actions").expect("a learner exchange");
    let learner = &text[start..];
    let learner = &learner[..learner[3..].find("\n## ").map_or(learner.len(), |i| i + 3)];
    assert!(learner.contains("Actions have costs") && learner.contains("costs road-length(from_, to)"), "{learner}");
}

#[test]
fn the_goal_sentence_states_conjuncts_beyond_positive_atoms() {
    let domain = "(define (domain g) (:requirements :adl :typing) (:types ball room)
      (:predicates (at ?b - ball ?r - room) (busy))
      (:action carry :parameters (?b - ball ?from ?to - room) :precondition (at ?b ?from) :effect (and (not (at ?b ?from)) (at ?b ?to))))";
    let problem = "(define (problem g1) (:domain g) (:objects b1 b2 - ball r1 r2 - room) (:init (at b1 r1) (at b2 r1) (busy))
      (:goal (and (at b1 r2) (not (busy)) (forall (?b - ball) (at ?b r2)))))";
    let world = world_from(domain, problem, Dialect::Clean).unwrap();
    assert_eq!(world.text.goal, "The goal is that at(b1, r2), it is not the case that busy, and (forall (?b - ball) (at ?b r2)) holds.");
    // Only quantified conditions: the goal is not "already reached".
    let only = problem.replace("(and (at b1 r2) (not (busy)) (forall (?b - ball) (at ?b r2)))", "(exists (?b - ball) (at ?b r2))");
    let world = world_from(domain, &only, Dialect::Clean).unwrap();
    assert_eq!(world.text.goal, "The goal is that (exists (?b - ball) (at ?b r2)) holds.");
}
