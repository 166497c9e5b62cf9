//! One module per part of the screen; each draws from `&App` into a `Rect` and owns no state.
pub mod candidates;
pub mod episodes;
pub mod footer;
pub mod header;
pub mod help;
pub mod history;
pub mod home;
pub mod library;
pub mod model_log;
pub mod results;
pub mod review;
