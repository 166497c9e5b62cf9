//! The two header lines (run identity and state; then what needs the person, progress and
//! spend) and the screen tabs. The second line is cut at the right edge, so it is ordered by
//! what matters: waiting reviews, read-only, where the run is, then the budget and the totals.

use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use ratatui::Frame;

use crate::llm::budget::{Budget, Spend};
use crate::tui::app::{App, ReviewAccess, RUN_SCREENS};
use crate::tui::run_state::{phase_name, RunStatus};
use crate::tui::text::{clip, width};
use crate::tui::ui::{hms, human_count};

pub fn draw(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let run = &app.run;
    let base = t.header();
    let (env, method, agent, learner, iters) = match &run.info {
        Some(i) => (i.env.as_str(), i.method.as_str(), i.agent_model.as_str(), i.learner_model.as_str(), i.iterations),
        None => ("…", "…", "…", "…", 0),
    };
    let status = match &run.status {
        // A followed run whose engine let go of its lock: killed, or stopped without a word.
        RunStatus::Waiting | RunStatus::Running if app.engine_gone() => Span::styled("✘ engine gone", base.patch(t.failure())),
        RunStatus::Waiting => Span::styled("◌ waiting", base.patch(t.muted())),
        RunStatus::Running if app.read_only || app.review.access == ReviewAccess::Decide => Span::styled("● following", base.patch(t.running())),
        RunStatus::Running if app.live => Span::styled("● running", base.patch(t.running())),
        RunStatus::Running => Span::styled("■ stopped", base.patch(t.muted())),
        RunStatus::Finished => Span::styled("✔ finished", base.patch(t.success())),
        RunStatus::Failed(_) => Span::styled("✘ failed", base.patch(t.failure())),
        RunStatus::OverBudget(_) => Span::styled("■ budget reached", base.patch(t.warning())),
    };
    let clock = format!(" {} ", hms(app.elapsed_secs()));
    let right_w = width(&status.content) + width(&clock) + 1;
    // One model for both roles is named once: the line is cut at the right edge.
    let models = if agent == learner { format!("model {agent}") } else { format!("agent {agent} · learner {learner}") };
    let left = format!(" learnact · {env} · {method} · {models}");
    let left = clip(&left, (area.width as usize).saturating_sub(right_w + 1));
    let pad = (area.width as usize).saturating_sub(width(&left) + right_w);
    let line1 = Line::from(vec![Span::styled(left, base.add_modifier(Modifier::BOLD)), Span::styled(" ".repeat(pad), base), status, Span::styled(clock, base)]);
    let phase = run.phase.map(phase_name).unwrap_or("starting");
    let mut parts = Vec::new();
    if !app.review.queue.is_empty() {
        parts.push(Span::styled(format!(" ⚑ {} review(s) waiting (v)", app.review.queue.len()), base.patch(t.warning()).add_modifier(Modifier::BOLD)));
        parts.push(Span::styled(" ·", base));
    }
    if app.read_only {
        parts.push(Span::styled(" read-only", base.patch(t.muted())));
        parts.push(Span::styled(" ·", base));
    }
    parts.push(Span::styled(format!(" iteration {}/{} · {phase}", run.iteration, iters), base.add_modifier(Modifier::BOLD)));
    // Before the totals: with a budget, what counts against it is what matters most.
    if let Some(budget) = &run.budget {
        parts.push(Span::styled(format!(" · spent/budget {}", spent_of_budget(budget, &run.budget_spent)), base.patch(t.warning())));
    }
    parts.extend([Span::styled(
        format!(
            " · calls {} · tokens {mark}{} in / {mark}{} out · {mark}${:.4}",
            run.calls.len(),
            human_count(run.prompt_tokens),
            human_count(run.completion_tokens),
            run.cost_usd,
            // Some figures were counted here, not reported by the server.
            mark = if run.counted_calls > 0 { "~" } else { "" }
        ),
        base,
    )]);
    if let Some((parent, iteration)) = &run.forked {
        parts.push(Span::styled(format!(" · ⑂ {parent}@{iteration}"), base.patch(t.muted())));
    }
    let line2 = Line::from(parts);
    frame.render_widget(Paragraph::new(vec![line1, line2]).style(base), area);
}

pub fn draw_tabs(app: &App, frame: &mut Frame, area: Rect) {
    let t = &app.theme;
    let mut spans = vec![Span::raw(" ")];
    for (i, s) in RUN_SCREENS.iter().enumerate() {
        let label = format!("{} {}", i + 1, s.title());
        let style = if *s == app.screen { t.tab_active() } else { Style::new().patch(t.muted()) };
        spans.push(Span::styled(label, style));
        spans.push(Span::raw("  "));
    }
    // The review badge, at the right end where the eye looks for it on every screen.
    if !app.review.queue.is_empty() {
        let badge = format!("⚑ {} ", app.review.queue.len());
        let used: usize = spans.iter().map(|s| width(&s.content)).sum();
        let pad = (area.width as usize).saturating_sub(used + width(&badge));
        spans.push(Span::raw(" ".repeat(pad)));
        spans.push(Span::styled(badge, t.warning().add_modifier(Modifier::BOLD)));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// "12/50 calls, $0.20/$1.00": each limit that is set, what counts against it over the limit.
fn spent_of_budget(budget: &Budget, spent: &Spend) -> String {
    let mut parts = Vec::new();
    if let Some(m) = budget.max_model_calls {
        parts.push(format!("{}/{m} calls", spent.calls));
    }
    if let Some(m) = budget.max_tokens {
        parts.push(format!("{}/{} tokens", human_count(spent.tokens), human_count(m)));
    }
    if let Some(m) = budget.max_cost_usd {
        parts.push(format!("${:.2}/${m:.2}", spent.cost_usd));
    }
    parts.join(", ")
}
