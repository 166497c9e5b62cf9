//! Budgets of model use: a run may be capped by cost (USD), tokens (prompt and completion) and
//! model calls. The [`Ledger`] books every call that is asked of a model before it is asked, so
//! concurrent calls never overshoot the call limit; tokens and cost are only known afterwards,
//! so a call under way when those limits are reached still finishes, and the next one is refused.
//!
//! What counts as spent: calls that were asked of a model for this run, each once. A call
//! answered from the run's cache costs nothing now and is not booked again; a resumed run
//! starts from what its earlier processes spent (read from its log by the engine).

use std::sync::Mutex;

pub use crate::shared::{Budget, BudgetLimit, Spend};

/// The sentence a run stopped by its budget ends with.
pub fn budget_sentence(limit: BudgetLimit, budget: &Budget, spent: &Spend) -> String {
    let what = match limit {
        BudgetLimit::ModelCalls => format!("{} model calls", budget.max_model_calls.unwrap_or(0)),
        BudgetLimit::Tokens => format!("{} tokens", budget.max_tokens.unwrap_or(0)),
        BudgetLimit::CostUsd => format!("${:.2}", budget.max_cost_usd.unwrap_or(0.0)),
    };
    format!(
        "the run reached its budget of {what} ({} calls, {} tokens, ${:.4} spent); resume it with a larger {} to go on",
        spent.calls,
        spent.tokens,
        spent.cost_usd,
        limit.flag()
    )
}

struct Books {
    spent: Spend,
    /// Calls booked and not yet answered.
    in_flight: u64,
}

/// The running account of a run's spending against its budget.
pub struct Ledger {
    budget: Budget,
    books: Mutex<Books>,
}

impl Ledger {
    /// A ledger that starts from what earlier processes of the run spent.
    pub fn new(budget: Budget, earlier: Spend) -> Ledger {
        Ledger { budget, books: Mutex::new(Books { spent: earlier, in_flight: 0 }) }
    }

    pub fn budget(&self) -> &Budget {
        &self.budget
    }

    pub fn spent(&self) -> Spend {
        self.books.lock().unwrap_or_else(|p| p.into_inner()).spent
    }

    /// Books one call before it is asked, or says which limit forbids it.
    pub fn book(&self) -> Result<(), BudgetLimit> {
        let mut b = self.books.lock().unwrap_or_else(|p| p.into_inner());
        let mut with_pending = b.spent;
        with_pending.calls += b.in_flight;
        if let Some(limit) = self.budget.reached(&with_pending) {
            return Err(limit);
        }
        b.in_flight += 1;
        Ok(())
    }

    /// The booked call was answered by a model: its figures are spent.
    pub fn settle(&self, tokens: u64, cost_usd: f64) {
        let mut b = self.books.lock().unwrap_or_else(|p| p.into_inner());
        b.in_flight = b.in_flight.saturating_sub(1);
        b.spent.add(tokens, cost_usd);
    }

    /// The booked call was not asked after all (it failed, or the cache answered it).
    pub fn release(&self) {
        let mut b = self.books.lock().unwrap_or_else(|p| p.into_inner());
        b.in_flight = b.in_flight.saturating_sub(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calls_booked_ahead_never_overshoot_the_call_limit() {
        let ledger = Ledger::new(Budget { max_model_calls: Some(3), ..Budget::default() }, Spend { calls: 1, tokens: 10, cost_usd: 0.0 });
        assert!(ledger.book().is_ok());
        assert!(ledger.book().is_ok());
        assert_eq!(ledger.book(), Err(BudgetLimit::ModelCalls), "two under way and one spent earlier make three");
        ledger.release();
        assert!(ledger.book().is_ok());
        ledger.settle(5, 0.0);
        ledger.settle(5, 0.0);
        assert_eq!(ledger.spent(), Spend { calls: 3, tokens: 20, cost_usd: 0.0 });
        assert_eq!(ledger.book(), Err(BudgetLimit::ModelCalls));
    }

    #[test]
    fn token_and_cost_limits_stop_the_call_after_the_one_that_reached_them() {
        let ledger = Ledger::new(Budget { max_tokens: Some(100), max_cost_usd: Some(1.0), ..Budget::default() }, Spend::default());
        assert!(ledger.book().is_ok());
        ledger.settle(150, 0.5);
        assert_eq!(ledger.book(), Err(BudgetLimit::Tokens));
        let cost = Ledger::new(Budget { max_cost_usd: Some(1.0), ..Budget::default() }, Spend { calls: 4, tokens: 0, cost_usd: 1.25 });
        assert_eq!(cost.book(), Err(BudgetLimit::CostUsd));
        assert!(Ledger::new(Budget::default(), Spend { calls: 1_000_000, tokens: u64::MAX, cost_usd: 1e9 }).book().is_ok(), "no budget, no limit");
    }

    #[test]
    fn the_sentence_names_the_limit_and_the_flag() {
        let b = Budget { max_model_calls: Some(50), ..Budget::default() };
        let s = budget_sentence(BudgetLimit::ModelCalls, &b, &Spend { calls: 50, tokens: 1234, cost_usd: 0.0 });
        assert_eq!(
            s,
            "the run reached its budget of 50 model calls (50 calls, 1234 tokens, $0.0000 spent); resume it with a larger --max-model-calls to go on"
        );
        assert_eq!(Budget { max_cost_usd: Some(2.0), max_model_calls: Some(9), ..b }.summary(), "9 model calls, $2.00");
        let lower = Budget { max_tokens: Some(7), max_model_calls: Some(1), ..Budget::default() };
        assert_eq!(b.over(&lower), Budget { max_tokens: Some(7), max_model_calls: Some(50), max_cost_usd: None });
    }
}
