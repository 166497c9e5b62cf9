//! The short names people see for candidates and episodes: `iteration 1 · candidate B`,
//! `p03 · episode 2`. Events carry numbers and 64-bit ids; every viewer (the TUI, transcripts,
//! `compare`, headless output) names them here, so one proposal or episode reads the same
//! everywhere.

use std::collections::HashMap;

/// A candidate's letter: 0 → A, 25 → Z, 26 → AA.
pub fn candidate_letter(candidate: u32) -> String {
    let mut n = candidate as u64 + 1;
    let mut out = Vec::new();
    while n > 0 {
        n -= 1;
        out.push(b'A' + (n % 26) as u8);
        n /= 26;
    }
    out.reverse();
    String::from_utf8_lossy(&out).into_owned()
}

/// `candidate B`.
pub fn candidate_name(candidate: u32) -> String {
    format!("candidate {}", candidate_letter(candidate))
}

/// `kept v1 (μ 0.200) over the proposals B (μ 0.150), C (μ 0.100)`: a round that chose the
/// library in use again, as the History and the console say it.
pub fn kept_sentence(version: u32, mu: f64, proposals: &[(u32, f64)]) -> String {
    if proposals.is_empty() {
        return format!("kept v{version} (μ {mu:.3}): no proposal was scored against it");
    }
    let others: Vec<String> = proposals.iter().map(|(c, m)| format!("{} (μ {m:.3})", candidate_letter(*c))).collect();
    let what = if others.len() == 1 { "the proposal" } else { "the proposals" };
    format!("kept v{version} (μ {mu:.3}) over {what} {}", others.join(", "))
}

/// `iteration 1 · candidate B`.
pub fn proposal_name(iteration: u32, candidate: u32) -> String {
    format!("iteration {iteration} · {}", candidate_name(candidate))
}

/// Names episodes by their problem and how many episodes of that problem the run had begun
/// by then: the second episode on p03 is `p03 · episode 2`. Fed in log order, so every
/// reader of the same log gives the same names.
#[derive(Debug, Clone, Default)]
pub struct EpisodeNames {
    names: HashMap<u64, String>,
    per_problem: HashMap<String, u32>,
}

impl EpisodeNames {
    /// Records an episode as it starts (an id seen again keeps its first name).
    pub fn started(&mut self, episode: u64, problem: &str) -> String {
        if let Some(name) = self.names.get(&episode) {
            return name.clone();
        }
        let n = self.per_problem.entry(problem.to_string()).or_insert(0);
        *n += 1;
        let name = format!("{problem} · episode {n}");
        self.names.insert(episode, name.clone());
        name
    }

    /// The episode's name, or a plain `episode` for one the log never started.
    pub fn name(&self, episode: u64) -> String {
        self.names.get(&episode).cloned().unwrap_or_else(|| "an episode not in the log".to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn letters_run_past_z() {
        let letters: Vec<String> = [0, 1, 25, 26, 27, 51, 52].into_iter().map(candidate_letter).collect();
        assert_eq!(letters, ["A", "B", "Z", "AA", "AB", "AZ", "BA"]);
        assert_eq!(proposal_name(1, 1), "iteration 1 · candidate B");
    }

    #[test]
    fn episodes_are_counted_per_problem_in_log_order() {
        let mut names = EpisodeNames::default();
        assert_eq!(names.started(4597280474338011, "p03"), "p03 · episode 1");
        assert_eq!(names.started(17, "p07"), "p07 · episode 1");
        assert_eq!(names.started(99, "p03"), "p03 · episode 2");
        assert_eq!(names.started(4597280474338011, "p03"), "p03 · episode 1", "a resumed run's episode keeps its name");
        assert_eq!(names.name(99), "p03 · episode 2");
        assert!(!names.name(5).contains('5'), "no internal id is shown");
    }
}
