//! The episode an agent call of an older log (event schema 2 and older) belongs to.

use crate::llm::types::Message;

use super::{Episode, EpisodeStatus, RunState};

impl RunState {
    /// Which episode an agent call of an older log belongs to, whose `ModelCallStarted` does
    /// not say. The rule:
    /// 1. candidates are the running episodes with no agent call in flight (an episode asks
    ///    for one step at a time);
    /// 2. if several, prefer those whose latest observation (the initial one before any step)
    ///    appears in the call's last message: the agent prompt always ends with it;
    /// 3. among those left, the most recently started episode wins (sequential engines start an
    ///    episode and then call the agent for it).
    ///
    /// With one episode at a time (the engine's default) rule 1 alone decides.
    pub(super) fn guess_agent_call(&self, messages: &[Message]) -> Option<u64> {
        let open: Vec<&Episode> = self.episodes.iter().filter(|e| e.status == EpisodeStatus::Running && e.live_call.is_none()).collect();
        if open.len() <= 1 {
            return open.first().map(|e| e.id);
        }
        let last = messages.last().map(|m| m.content.as_str()).unwrap_or("");
        let matching: Vec<&&Episode> = open
            .iter()
            .filter(|e| {
                let obs = e.steps.last().map(|s| s.observation.as_str()).unwrap_or(e.observation.as_str());
                !obs.is_empty() && last.contains(obs)
            })
            .collect();
        if let Some(e) = matching.last() {
            return Some(e.id);
        }
        open.last().map(|e| e.id)
    }
}
