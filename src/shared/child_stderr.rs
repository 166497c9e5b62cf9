//! The end of a child process's stderr, read on a thread of its own: what an external
//! environment or a Python worker said last before it died.

use std::io::Read;
use std::sync::mpsc::{self, Receiver};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How much of the stream is kept at most; when it grows past this, only the last
/// [`KEPT_AFTER_CUT`] bytes stay, since a traceback's or a panic's last lines say what happened.
const MAX_KEPT: usize = 8192;
const KEPT_AFTER_CUT: usize = 4096;

/// The last few kilobytes a child wrote to stderr, filled by a reader thread until the pipe ends.
pub struct ChildStderr {
    tail: Arc<Mutex<String>>,
    /// Closed by the reader when the pipe ends, i.e. when all of the child's stderr has been read.
    ended: Receiver<()>,
}

impl ChildStderr {
    /// Starts reading `pipe` (a child's stderr) on a thread of its own.
    pub fn read<R: Read + Send + 'static>(mut pipe: R) -> ChildStderr {
        let tail = Arc::new(Mutex::new(String::new()));
        let (ended_tx, ended) = mpsc::channel::<()>();
        let kept = tail.clone();
        std::thread::spawn(move || {
            let _ended = ended_tx;
            let mut buf = [0u8; 4096];
            while let Ok(n) = pipe.read(&mut buf) {
                if n == 0 {
                    break;
                }
                let mut t = kept.lock().unwrap_or_else(|p| p.into_inner());
                t.push_str(&String::from_utf8_lossy(&buf[..n]));
                if t.len() > MAX_KEPT {
                    let cut = t.len() - KEPT_AFTER_CUT;
                    let cut = (cut..t.len()).find(|&i| t.is_char_boundary(i)).unwrap_or(t.len());
                    t.drain(..cut);
                }
            }
        });
        ChildStderr { tail, ended }
    }

    /// What the child wrote, once the pipe has ended or `wait` has passed (the bound matters
    /// only while something else still holds the pipe open, or the child is still running).
    pub fn text_after_end(&self, wait: Duration) -> String {
        let _ = self.ended.recv_timeout(wait);
        self.tail.lock().unwrap_or_else(|p| p.into_inner()).clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_end_of_a_long_stream() {
        let text: String = (0..2000).map(|i| format!("line {i}\n")).collect();
        let stderr = ChildStderr::read(std::io::Cursor::new(text.into_bytes()));
        let kept = stderr.text_after_end(Duration::from_secs(5));
        assert!(kept.len() <= MAX_KEPT && kept.ends_with("line 1999\n"), "{}", kept.len());
        assert!(!kept.contains("line 0\n"));
    }
}
