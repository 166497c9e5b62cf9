//! The frame around the run screens: the header (run identity, progress, spend) with the
//! screen tabs, and the footer (a message, or the active screen's key hints). They draw from
//! `&App` and own no state; the screens themselves are components in `screens/`.
pub mod footer;
pub mod header;
