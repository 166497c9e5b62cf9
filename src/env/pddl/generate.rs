//! Deterministic generator of the PDDL problem files shipped with learnact.
//!
//! The four planning domains (blockworld, gripper, barman, tyreworld) live in
//! `envs/<domain>/domain.pddl`; their problems in `envs/<domain>/problems/` are
//! exactly the output of [`problem_set`]. Every problem is produced by a small
//! private SplitMix64 generator seeded from the domain name and the problem
//! index, so the text is byte-stable across platforms and releases and a test
//! can check the checked-in files against this module.
//!
//! Problem sizes follow the AgentBoard problems the LearnAct paper evaluates on:
//! blockworld 3-7 blocks with 2-6 `on` goals, gripper 4-12 balls in two rooms,
//! barman 4-8 shots with 1-3 `contains` goals, tyreworld 1-9 hubs with goals of
//! 2-12 literals taken from the "replace the flat tyres" goal. Every problem is
//! solvable and its goal does not hold in the initial state.
//!
//! This file uses `std` only and no `crate::` paths, so it also compiles on its
//! own: `rustc --edition 2021 --test src/env/pddl/generate.rs`.

use std::collections::BTreeSet;
use std::fmt::Write;

/// One generated problem: its short name (`p01`, ...) and its PDDL text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GeneratedProblem {
    pub name: String,
    pub pddl: String,
}

/// The domains this module can generate problems for, in the usual order.
pub const DOMAINS: [&str; 4] = ["blockworld", "gripper", "barman", "tyreworld"];

/// All shipped problems of a domain ("blockworld" | "gripper" | "barman" |
/// "tyreworld"), in order; `None` for an unknown domain.
pub fn problem_set(domain: &str) -> Option<Vec<GeneratedProblem>> {
    let make: fn(&mut Rng, usize) -> Problem = match domain {
        "blockworld" => blockworld,
        "gripper" => gripper,
        "barman" => barman,
        "tyreworld" => tyreworld,
        _ => return None,
    };
    let problems = (0..PROBLEMS_PER_DOMAIN)
        .map(|index| {
            let name = format!("p{:02}", index + 1);
            let mut rng = Rng::for_problem(domain, index);
            let problem = make(&mut rng, index);
            GeneratedProblem { pddl: problem.render(domain, &name), name }
        })
        .collect();
    Some(problems)
}

const PROBLEMS_PER_DOMAIN: usize = 20;

// ---------------------------------------------------------------------------
// Random numbers

/// SplitMix64 (Steele, Lea and Flood 2014): tiny, fast and fully specified.
struct Rng(u64);

impl Rng {
    /// A generator seeded from the domain name (FNV-1a) and the problem index.
    fn for_problem(domain: &str, index: usize) -> Rng {
        let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
        for byte in domain.bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
        let mut rng = Rng(hash ^ (index as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15));
        rng.next_u64();
        rng
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (`n > 0`), by rejection so there is no modulo bias.
    fn below(&mut self, n: usize) -> usize {
        let n = n as u64;
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.next_u64();
            if x < zone {
                return (x % n) as usize;
            }
        }
    }

    /// True with probability `percent / 100`.
    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }

    fn shuffle<T>(&mut self, items: &mut [T]) {
        for i in (1..items.len()).rev() {
            let j = self.below(i + 1);
            items.swap(i, j);
        }
    }

    /// `k` distinct values of `0..n`, in increasing order.
    fn subset(&mut self, n: usize, k: usize) -> Vec<usize> {
        let mut all: Vec<usize> = (0..n).collect();
        self.shuffle(&mut all);
        let mut chosen = all[..k].to_vec();
        chosen.sort_unstable();
        chosen
    }
}

// ---------------------------------------------------------------------------
// Problem representation and rendering

/// Ground atoms are stored as their token lists, e.g. `["on", "b1", "b2"]`.
type Atom = Vec<String>;

fn atom(parts: &[&str]) -> Atom {
    parts.iter().map(|p| p.to_string()).collect()
}

struct Problem {
    domain_name: &'static str,
    /// What the problem asks for, in a few words, for the header comment.
    summary: String,
    /// Object groups: names and their type (`None` for untyped domains).
    objects: Vec<(Vec<String>, Option<&'static str>)>,
    init: Vec<Atom>,
    goal: Vec<Atom>,
}

impl Problem {
    fn render(&self, domain: &str, name: &str) -> String {
        let mut out = String::new();
        let _ = writeln!(out, ";;; learnact {domain} problem {name}: {}", self.summary);
        let _ = writeln!(out, ";;; Generated by src/env/pddl/generate.rs; do not edit by hand.");
        out.push('\n');
        let _ = writeln!(out, "(define (problem {domain}-{name})");
        let _ = writeln!(out, "  (:domain {})", self.domain_name);
        out.push_str("  (:objects\n");
        for (names, ty) in &self.objects {
            out.push_str("    ");
            out.push_str(&names.join(" "));
            if let Some(ty) = ty {
                out.push_str(" - ");
                out.push_str(ty);
            }
            out.push('\n');
        }
        out.push_str("  )\n");
        out.push_str("  (:init\n");
        for a in &self.init {
            let _ = writeln!(out, "    ({})", a.join(" "));
        }
        out.push_str("  )\n");
        out.push_str("  (:goal (and\n");
        for a in &self.goal {
            let _ = writeln!(out, "    ({})", a.join(" "));
        }
        out.push_str("  ))\n");
        out.push_str(")\n");
        out
    }
}

fn names(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{prefix}{i}")).collect()
}

// ---------------------------------------------------------------------------
// Blockworld

/// (blocks, goal `on` literals) for p01..p20.
const BLOCKWORLD_SIZES: [(usize, usize); PROBLEMS_PER_DOMAIN] = [
    (3, 2),
    (3, 2),
    (4, 2),
    (4, 3),
    (4, 3),
    (5, 2),
    (5, 3),
    (5, 4),
    (5, 4),
    (6, 2),
    (6, 3),
    (6, 4),
    (6, 5),
    (6, 5),
    (7, 3),
    (7, 4),
    (7, 5),
    (7, 6),
    (7, 6),
    (7, 6),
];

/// Cuts a permutation of blocks into towers (bottom first). `cut[i]` says
/// whether a new tower starts after position `i`.
fn towers(order: &[usize], cut: &[bool]) -> Vec<Vec<usize>> {
    let mut result: Vec<Vec<usize>> = Vec::new();
    for (i, &b) in order.iter().enumerate() {
        match result.last_mut() {
            Some(tower) if !cut[i - 1] => tower.push(b),
            _ => result.push(vec![b]),
        }
    }
    result
}

/// (block, block below it) pairs of a set of towers.
fn on_pairs(towers: &[Vec<usize>]) -> Vec<(usize, usize)> {
    towers.iter().flat_map(|t| t.windows(2).map(|w| (w[1], w[0]))).collect()
}

fn blockworld(rng: &mut Rng, index: usize) -> Problem {
    let (n, k) = BLOCKWORLD_SIZES[index];
    let blocks = names("b", n);
    loop {
        // Initial state: random towers (each gap is cut with probability 2/5).
        let mut order: Vec<usize> = (0..n).collect();
        rng.shuffle(&mut order);
        let cut: Vec<bool> = (1..n).map(|_| rng.chance(40)).collect();
        let start = towers(&order, &cut);
        // Goal: random towers with exactly k `on` relations (n - k towers).
        let mut goal_order: Vec<usize> = (0..n).collect();
        rng.shuffle(&mut goal_order);
        let cuts = rng.subset(n - 1, n - k - 1);
        let goal_cut: Vec<bool> = (0..n - 1).map(|i| cuts.contains(&i)).collect();
        let target = towers(&goal_order, &goal_cut);

        let init_on: BTreeSet<(usize, usize)> = on_pairs(&start).into_iter().collect();
        let mut goal_on = on_pairs(&target);
        if goal_on.iter().all(|p| init_on.contains(p)) {
            continue; // already solved: draw again
        }
        goal_on.sort_unstable();

        let mut below = vec![None; n];
        let mut clear = vec![true; n];
        for &(top, under) in &init_on {
            below[top] = Some(under);
            clear[under] = false;
        }
        let mut init = vec![atom(&["arm-empty"])];
        for b in 0..n {
            init.push(match below[b] {
                None => atom(&["on-table", &blocks[b]]),
                Some(u) => atom(&["on", &blocks[b], &blocks[u]]),
            });
        }
        for b in (0..n).filter(|&b| clear[b]) {
            init.push(atom(&["clear", &blocks[b]]));
        }
        let goal = goal_on.iter().map(|&(top, under)| atom(&["on", &blocks[top], &blocks[under]])).collect();
        return Problem { domain_name: "blocksworld-4ops", summary: format!("{n} blocks, {k} goal relations"), objects: vec![(blocks, None)], init, goal };
    }
}

// ---------------------------------------------------------------------------
// Gripper

const GRIPPER_BALLS: [usize; PROBLEMS_PER_DOMAIN] = [4, 4, 4, 5, 5, 6, 6, 6, 7, 7, 8, 8, 8, 9, 10, 10, 11, 12, 12, 12];

fn gripper(rng: &mut Rng, index: usize) -> Problem {
    let n = GRIPPER_BALLS[index];
    let rooms = ["rooma", "roomb"];
    let balls = names("ball", n);
    // As in the IPC and AgentBoard problems every ball has to change rooms.
    // Every fourth problem starts with all balls in one room (the classic
    // "carry everything over"); the others spread them over both rooms, so the
    // robot has to carry balls in both directions.
    let start: Vec<usize> = if index.is_multiple_of(4) {
        vec![(index / 4) % 2; n]
    } else {
        loop {
            let start: Vec<usize> = (0..n).map(|_| rng.below(2)).collect();
            if start.contains(&0) && start.contains(&1) {
                break start;
            }
        }
    };
    let target: Vec<usize> = start.iter().map(|&r| 1 - r).collect();
    let robby = rng.below(2);
    let mut init = Vec::new();
    for r in rooms {
        init.push(atom(&["room", r]));
    }
    for b in &balls {
        init.push(atom(&["ball", b]));
    }
    for g in ["left", "right"] {
        init.push(atom(&["gripper", g]));
    }
    init.push(atom(&["at-robby", rooms[robby]]));
    for g in ["left", "right"] {
        init.push(atom(&["free", g]));
    }
    for (b, &r) in balls.iter().zip(&start) {
        init.push(atom(&["at", b, rooms[r]]));
    }
    let goal = balls.iter().zip(&target).map(|(b, &r)| atom(&["at", b, rooms[r]])).collect();
    let mut objects: Vec<String> = rooms.iter().map(|r| r.to_string()).collect();
    objects.extend(balls);
    objects.extend(["left".to_string(), "right".to_string()]);
    Problem { domain_name: "gripper-strips", summary: format!("{n} balls, two rooms"), objects: vec![(objects, None)], init, goal }
}

// ---------------------------------------------------------------------------
// Barman

/// (shots, goal literals) for p01..p20.
const BARMAN_SIZES: [(usize, usize); PROBLEMS_PER_DOMAIN] = [
    (4, 1),
    (4, 1),
    (4, 2),
    (4, 2),
    (4, 3),
    (5, 1),
    (5, 2),
    (5, 2),
    (5, 3),
    (5, 3),
    (6, 1),
    (6, 2),
    (6, 2),
    (6, 3),
    (7, 1),
    (7, 2),
    (7, 3),
    (8, 1),
    (8, 2),
    (8, 3),
];

fn barman(rng: &mut Rng, index: usize) -> Problem {
    let (n_shots, n_goals) = BARMAN_SIZES[index];
    let n_cocktails = if n_shots <= 6 { n_shots - 1 } else { n_shots - 2 };
    let shots = names("shot", n_shots);
    let ingredients = names("ingredient", 3);
    let cocktails = names("cocktail", n_cocktails);
    let dispensers = names("dispenser", 3);
    let levels = names_from_zero("l", 3);

    // Recipes: ordered pairs of distinct ingredients, all six used before any
    // repeats.
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    while pairs.len() < n_cocktails {
        let mut round: Vec<(usize, usize)> = (0..3).flat_map(|a| (0..3).filter(move |&b| b != a).map(move |b| (a, b))).collect();
        rng.shuffle(&mut round);
        pairs.extend(round);
    }

    // Goal: distinct shots, each with a cocktail or a plain ingredient (a
    // lone goal is nearly always a cocktail: one ingredient is two steps).
    let mut goal_shots: Vec<usize> = (0..n_shots).collect();
    rng.shuffle(&mut goal_shots);
    goal_shots.truncate(n_goals);
    goal_shots.sort_unstable();
    let goal = goal_shots
        .iter()
        .map(|&s| {
            let drink = if rng.chance(if n_goals == 1 { 90 } else { 67 }) { &cocktails[rng.below(n_cocktails)] } else { &ingredients[rng.below(3)] };
            atom(&["contains", &shots[s], drink])
        })
        .collect();

    let mut init = vec![atom(&["ontable", "shaker1"])];
    init.extend(shots.iter().map(|s| atom(&["ontable", s])));
    for (d, i) in dispensers.iter().zip(&ingredients) {
        init.push(atom(&["dispenses", d, i]));
    }
    init.push(atom(&["clean", "shaker1"]));
    init.extend(shots.iter().map(|s| atom(&["clean", s])));
    init.push(atom(&["empty", "shaker1"]));
    init.extend(shots.iter().map(|s| atom(&["empty", s])));
    init.push(atom(&["handempty", "left"]));
    init.push(atom(&["handempty", "right"]));
    init.push(atom(&["shaker-empty-level", "shaker1", "l0"]));
    init.push(atom(&["shaker-level", "shaker1", "l0"]));
    init.push(atom(&["next", "l0", "l1"]));
    init.push(atom(&["next", "l1", "l2"]));
    for (c, &(a, b)) in cocktails.iter().zip(&pairs) {
        init.push(atom(&["cocktail-part1", c, &ingredients[a]]));
        init.push(atom(&["cocktail-part2", c, &ingredients[b]]));
    }

    Problem {
        domain_name: "barman",
        summary: format!("{n_shots} shots, {n_cocktails} cocktails, {n_goals} drink{} to serve", if n_goals == 1 { "" } else { "s" }),
        objects: vec![
            (vec!["shaker1".to_string()], Some("shaker")),
            (vec!["left".to_string(), "right".to_string()], Some("hand")),
            (shots, Some("shot")),
            (ingredients, Some("ingredient")),
            (cocktails, Some("cocktail")),
            (dispensers, Some("dispenser")),
            (levels, Some("level")),
        ],
        init,
        goal,
    }
}

fn names_from_zero(prefix: &str, n: usize) -> Vec<String> {
    (0..n).map(|i| format!("{prefix}{i}")).collect()
}

// ---------------------------------------------------------------------------
// Tyreworld

/// (hubs, hubs named in the goal) for p01..p20.
const TYREWORLD_SIZES: [(usize, usize); PROBLEMS_PER_DOMAIN] = [
    (1, 1),
    (1, 1),
    (1, 1),
    (1, 1),
    (1, 1),
    (2, 1),
    (2, 2),
    (2, 2),
    (2, 2),
    (3, 1),
    (3, 2),
    (3, 3),
    (3, 3),
    (3, 3),
    (4, 2),
    (4, 3),
    (4, 4),
    (5, 2),
    (6, 3),
    (9, 2),
];

fn tyreworld(rng: &mut Rng, index: usize) -> Problem {
    let (n, n_target) = TYREWORLD_SIZES[index];
    let hubs = names("the-hub", n);
    let nuts = names("nuts", n);
    let spares = names("r", n);
    let flats = names("w", n);

    // Initial state: all tools and spares in the unlocked boot, a flat wheel
    // fastened on every hub. Some problems start part-way: boot already open,
    // some nuts already loose, some spares already inflated.
    let boot_open = rng.chance(20);
    let nut_loose: Vec<bool> = (0..n).map(|_| rng.chance(15)).collect();
    let spare_inflated: Vec<bool> = (0..n).map(|_| rng.chance(15)).collect();

    let mut init = vec![
        atom(&["in", "jack", "boot"]),
        atom(&["in", "pump", "boot"]),
        atom(&["in", "wrench", "boot"]),
        atom(&["unlocked", "boot"]),
        atom(&[if boot_open { "isopen" } else { "closed" }, "boot"]),
    ];
    for i in 0..n {
        init.push(atom(&["intact", &spares[i]]));
        init.push(atom(&["in", &spares[i], "boot"]));
        let air = if spare_inflated[i] { "inflated" } else { "not-inflated" };
        init.push(atom(&[air, &spares[i]]));
    }
    for i in 0..n {
        init.push(atom(&["on", &flats[i], &hubs[i]]));
        init.push(atom(&["on-ground", &hubs[i]]));
        let grip = if nut_loose[i] { "loose" } else { "tight" };
        init.push(atom(&[grip, &nuts[i], &hubs[i]]));
        init.push(atom(&["fastened", &hubs[i]]));
    }

    // Goal: part of "every flat wheel replaced by its inflated spare, nuts
    // tight, flat wheels and tools stowed, boot closed". For each target hub
    // some of {spare on hub, spare inflated, flat wheel in boot, nut tight};
    // literals that already hold are only asked for when the plan has to undo
    // them on the way (a nut must come off to change a wheel, the wrench and
    // jack are needed for a change, the pump for inflating).
    let targets = rng.subset(n, n_target);
    let mut goal: Vec<Atom> = Vec::new();
    let mut swap_any = false;
    let mut inflate_any = false;
    for &i in &targets {
        let mut parts: Vec<Atom> = Vec::new();
        let swap = rng.chance(80);
        let mut inflate_goal = !spare_inflated[i] && rng.chance(if swap { 70 } else { 100 });
        if swap {
            let (on, stow) = match rng.below(4) {
                0 => (true, false),
                1 => (false, true),
                _ => (true, true),
            };
            if on {
                parts.push(atom(&["on", &spares[i], &hubs[i]]));
            }
            if !on && !inflate_goal && !spare_inflated[i] && rng.chance(50) {
                inflate_goal = true;
            }
            if inflate_goal {
                parts.push(atom(&["inflated", &spares[i]]));
            }
            if stow {
                parts.push(atom(&["in", &flats[i], "boot"]));
            }
            if nut_loose[i] || rng.chance(40) {
                parts.push(atom(&["tight", &nuts[i], &hubs[i]]));
            }
            swap_any = true;
        } else if inflate_goal {
            parts.push(atom(&["inflated", &spares[i]]));
            if nut_loose[i] && rng.chance(50) {
                parts.push(atom(&["tight", &nuts[i], &hubs[i]]));
            }
        } else {
            // Spare already inflated: ask for the wheel change instead.
            parts.push(atom(&["on", &spares[i], &hubs[i]]));
            swap_any = true;
        }
        inflate_any |= inflate_goal;
        goal.extend(parts);
    }
    // Tidying up, sometimes.
    if rng.chance(40) {
        if swap_any && rng.chance(60) {
            goal.push(atom(&["in", "wrench", "boot"]));
        }
        if swap_any && rng.chance(40) {
            goal.push(atom(&["in", "jack", "boot"]));
        }
        if inflate_any && rng.chance(50) {
            goal.push(atom(&["in", "pump", "boot"]));
        }
        goal.push(atom(&["closed", "boot"]));
    }
    // Keep 2..=12 literals: pad with the target hubs' flat wheels stowed (or
    // the boot closed), trim the tail.
    for &i in &targets {
        if goal.len() >= 2 {
            break;
        }
        let stow = atom(&["in", &flats[i], "boot"]);
        if !goal.contains(&stow) {
            goal.push(stow);
        }
    }
    if goal.len() < 2 {
        goal.push(atom(&["closed", "boot"]));
    }
    goal.truncate(12);

    let mut wheels = Vec::new();
    for i in 0..n {
        wheels.push(spares[i].clone());
        wheels.push(flats[i].clone());
    }
    Problem {
        domain_name: "tyreworld",
        summary: format!("{n} hub{}, {} goal literals", if n == 1 { "" } else { "s" }, goal.len()),
        objects: vec![(hubs, Some("hub")), (nuts, Some("nut")), (vec!["boot".to_string()], Some("container")), (wheels, Some("wheel"))],
        init,
        goal,
    }
}

// ---------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;

    fn goal_lines(pddl: &str) -> Vec<String> {
        let start = pddl.find("(:goal").expect("goal section");
        pddl[start..].lines().skip(1).map(str::trim).filter(|l| l.starts_with('(') && l.ends_with(')')).map(String::from).collect()
    }

    fn init_lines(pddl: &str) -> BTreeSet<String> {
        let start = pddl.find("(:init").expect("init section");
        let end = pddl.find("(:goal").expect("goal section");
        pddl[start..end].lines().skip(1).map(str::trim).filter(|l| l.starts_with('(')).map(String::from).collect()
    }

    #[test]
    fn unknown_domain_is_none() {
        assert!(problem_set("hanoi").is_none());
        assert!(problem_set("").is_none());
    }

    #[test]
    fn deterministic() {
        for d in DOMAINS {
            assert_eq!(problem_set(d), problem_set(d), "{d}");
        }
    }

    #[test]
    fn counts_and_names() {
        for d in DOMAINS {
            let set = problem_set(d).unwrap();
            assert!(set.len() >= 20, "{d}");
            for (i, p) in set.iter().enumerate() {
                assert_eq!(p.name, format!("p{:02}", i + 1));
            }
            let names: BTreeSet<&str> = set.iter().map(|p| p.name.as_str()).collect();
            assert_eq!(names.len(), set.len(), "{d}: duplicate names");
            let texts: BTreeSet<&str> = set.iter().map(|p| p.pddl.as_str()).collect();
            assert_eq!(texts.len(), set.len(), "{d}: duplicate problems");
        }
    }

    #[test]
    fn well_formed_text() {
        for d in DOMAINS {
            for p in problem_set(d).unwrap() {
                let text = &p.pddl;
                assert!(text.contains(&format!("(define (problem {d}-{})", p.name)));
                let opens = text.matches('(').count();
                let closes = text.matches(')').count();
                assert_eq!(opens, closes, "{d} {}", p.name);
                for line in text.lines().filter(|l| !l.starts_with(';')) {
                    assert_eq!(line, line.to_lowercase(), "{d} {}", p.name);
                }
                assert!(text.ends_with(")\n"));
            }
        }
    }

    #[test]
    fn goal_sizes_and_not_already_solved() {
        let ranges = [("blockworld", 2, 6), ("gripper", 4, 12), ("barman", 1, 3), ("tyreworld", 2, 12)];
        for (d, lo, hi) in ranges {
            let mut seen = BTreeSet::new();
            for p in problem_set(d).unwrap() {
                let goal = goal_lines(&p.pddl);
                assert!(goal.len() >= lo && goal.len() <= hi, "{d} {}: {}", p.name, goal.len());
                seen.insert(goal.len());
                let init = init_lines(&p.pddl);
                assert!(goal.iter().any(|g| !init.contains(g)), "{d} {} solved at start", p.name);
                if d == "blockworld" {
                    assert!(goal.iter().all(|g| g.starts_with("(on ")));
                }
                if d == "barman" {
                    assert!(goal.iter().all(|g| g.starts_with("(contains shot")));
                }
            }
            // The extremes of the range are covered.
            assert!(seen.contains(&lo) && seen.contains(&hi), "{d}: {seen:?}");
        }
    }

    #[test]
    fn blockworld_initial_state_is_consistent() {
        for p in problem_set("blockworld").unwrap() {
            let init = init_lines(&p.pddl);
            let objects = p.pddl.lines().find(|l| l.trim().starts_with("b1")).unwrap();
            for b in objects.split_whitespace() {
                let on_table = init.contains(&format!("(on-table {b})"));
                let on_some = init.iter().filter(|l| l.starts_with(&format!("(on {b} "))).count();
                assert_eq!(usize::from(on_table) + on_some, 1, "{} {b}", p.name);
                let covered = init.iter().any(|l| l.starts_with("(on ") && l.ends_with(&format!(" {b})")));
                assert_eq!(init.contains(&format!("(clear {b})")), !covered, "{} {b}", p.name);
            }
        }
    }

    #[test]
    fn rng_is_stable() {
        // Pins the generator so a change to it is noticed.
        let mut a = Rng::for_problem("blockworld", 0);
        let mut b = Rng::for_problem("blockworld", 0);
        let mut c = Rng::for_problem("blockworld", 1);
        let xs: Vec<u64> = (0..4).map(|_| a.next_u64()).collect();
        let ys: Vec<u64> = (0..4).map(|_| b.next_u64()).collect();
        let zs: Vec<u64> = (0..4).map(|_| c.next_u64()).collect();
        assert_eq!(xs, ys);
        assert_ne!(xs, zs);
        let mut s = Rng(0);
        assert_eq!(s.next_u64(), 0xe220_a839_7b1d_cdaf); // SplitMix64 reference value
    }
}
