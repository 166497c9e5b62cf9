//! What a reviewer gets of a proposal that failed before it could be one: code that failed its
//! check, an answer that could not be read, a note on no function (`ReviewRequest::failed_check`).

use serde::{Deserialize, Serialize};

/// A proposal whose code still failed its check after the automatic tries (or whose answer
/// could not be read, or whose note names no function): what a reviewer needs to put it into
/// shape.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FailedCheck {
    /// The last error of the check.
    pub error: String,
    /// The learner's last reply.
    pub reply: String,
    /// The code read from that reply (what an edit starts from).
    pub code: String,
    /// What failed: the code check (left out of the log), or something before it.
    #[serde(default, skip_serializing_if = "CheckFailed::is_code")]
    pub failed: CheckFailed,
}

impl FailedCheck {
    /// What failed, as a sentence: "Failed its code check after the automatic tries: …", or the
    /// reason an answer was not a proposal ("Unreadable answer after 2 tries: …").
    pub fn sentence(&self) -> String {
        let error = self.error.trim();
        if self.failed.is_code() {
            return format!("Failed its code check after the automatic tries: {error}");
        }
        let mut chars = error.chars();
        chars.next().map(|c| c.to_uppercase().chain(chars).collect()).unwrap_or_default()
    }
}

/// What a [`FailedCheck`] is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CheckFailed {
    /// The code failed its check after the automatic tries.
    #[default]
    Code,
    /// The answer could not be read as a proposal after the automatic tries: `code` is its
    /// text, to be edited into one.
    Unreadable,
    /// A Plan's note names no function of the library: `code` shows the note, to be put on a
    /// function (or, in a library without functions, to become one).
    NoteWithoutFunction,
}

impl CheckFailed {
    pub fn is_code(&self) -> bool {
        *self == CheckFailed::Code
    }

    /// A few words for a review's one-line summary.
    pub fn short(self) -> &'static str {
        match self {
            CheckFailed::Code => "failed its check",
            CheckFailed::Unreadable => "answer unreadable",
            CheckFailed::NoteWithoutFunction => "note on no function",
        }
    }
}
