//! The two command grammars of ALFWorld's engine. Its own file, at the bottom of the folder,
//! because the rules, the text and the loaders all branch on it.

/// Which ALFWorld version's command grammar the game speaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Grammar {
    /// alfworld ≤ 0.3.x: `put X in/on Y`, "You arrive at loc N.", no `help`. What LearnAct,
    /// ReAct and Reflexion ran.
    #[default]
    V035,
    /// alfworld ≥ 0.4.0: `move X to Y`, "You arrive at X.", `help`.
    V042,
}
