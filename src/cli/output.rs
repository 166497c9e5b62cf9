//! A command's output on stdout, written so that a reader that went away (`learnact runs |
//! head -1`) ends the command quietly, as git and rg do. `println!` panics on a closed pipe;
//! these return the error instead, and `cli::main` takes a broken pipe for success. Messages
//! for the person go to stderr with [`note`], which `eprintln!` would panic on too.

use std::fmt::Display;
use std::io::Write;

/// `text` and a newline.
pub fn line(text: impl Display) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    writeln!(out, "{text}")?;
    out.flush()
}

/// `text` as it is (it usually ends with its own newline).
pub fn text(text: impl Display) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    write!(out, "{text}")?;
    out.flush()
}

/// A message for the person on stderr, and a newline. When nobody reads stderr any more the
/// message is lost and the command goes on.
pub fn note(text: impl Display) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{text}").and_then(|()| err.flush());
}

/// Whether `e` is the reader of stdout (or stderr) having gone away.
pub fn is_broken_pipe(e: &std::io::Error) -> bool {
    e.kind() == std::io::ErrorKind::BrokenPipe
}
