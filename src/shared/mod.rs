//! The plain data every layer reads: chat messages, the learned action library, budgets; and
//! the one reader of a child process's stderr that environments and Python workers share, and
//! the one way async code runs blocking work. It
//! depends on nothing else in the crate, so that `agent` need not import the run log to show a
//! library, nor the run log the model layer to record a message; the old paths
//! (`llm::types`, `llm::budget`, `run::events`) re-export these types.

pub mod blocking;
pub mod budget;
pub mod child_stderr;
pub mod library;
pub mod message;

pub use budget::{Budget, BudgetLimit, RetrySpent, Spend};
pub use library::{LearnedAction, Library};
pub use message::{Message, Role, UsageSource};
