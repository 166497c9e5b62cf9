//! Whether a run's engine is alive: the engine holds an exclusive lock on `engine.lock` in the
//! run directory for as long as it runs. The operating system drops the lock when the process
//! ends in any way (kill -9 included), so a stale file never makes a dead run look alive, and
//! a second engine on the same run is refused instead of interleaving its events. The file
//! also names the engine's process, so a viewer can stop a run it came back to.

use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn lock_path(run_dir: &Path) -> PathBuf {
    run_dir.join("engine.lock")
}

/// Held while an engine runs on a run directory.
#[derive(Debug)]
pub struct EngineLock {
    _file: File,
}

#[derive(Debug, thiserror::Error)]
pub enum LockError {
    #[error("{dir} is being run by another learnact process{}; watch it with `learnact show --follow {dir}`", pid.map(|p| format!(" (pid {p})")).unwrap_or_default())]
    Busy { dir: String, pid: Option<u32> },
    #[error("cannot lock {path}: {error}")]
    Io { path: String, error: String },
}

/// Takes the run's engine lock, recording this process's id in the file.
pub fn hold(run_dir: &Path) -> Result<EngineLock, LockError> {
    let path = lock_path(run_dir);
    let io = |e: std::io::Error| LockError::Io { path: path.display().to_string(), error: e.to_string() };
    let mut file = OpenOptions::new().read(true).write(true).create(true).truncate(false).open(&path).map_err(io)?;
    match file.try_lock() {
        Ok(()) => {}
        Err(TryLockError::WouldBlock) => {
            let mut text = String::new();
            let _ = file.read_to_string(&mut text);
            return Err(LockError::Busy { dir: run_dir.display().to_string(), pid: text.trim().parse().ok() });
        }
        Err(TryLockError::Error(e)) => return Err(io(e)),
    }
    file.set_len(0).map_err(io)?;
    file.seek(SeekFrom::Start(0)).map_err(io)?;
    writeln!(file, "{}", std::process::id()).map_err(io)?;
    Ok(EngineLock { _file: file })
}

/// The process id the engine recorded, while it holds the lock.
pub fn engine_pid(run_dir: &Path) -> Option<u32> {
    if !is_live(run_dir) {
        return None;
    }
    std::fs::read_to_string(lock_path(run_dir)).ok()?.trim().parse().ok()
}

/// Stops the run's engine: SIGTERM to the process holding the lock, and SIGKILL if it still
/// holds it after `patience`. True when an engine was running. The run stays resumable, as
/// after any kill.
pub fn stop(run_dir: &Path, patience: Duration) -> bool {
    let Some(pid) = engine_pid(run_dir).and_then(|p| rustix::process::Pid::from_raw(p as i32)) else { return false };
    let _ = rustix::process::kill_process(pid, rustix::process::Signal::TERM);
    let start = Instant::now();
    while is_live(run_dir) {
        if start.elapsed() > patience {
            let _ = rustix::process::kill_process(pid, rustix::process::Signal::KILL);
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    true
}

/// True while some process holds the run's engine lock.
pub fn is_live(run_dir: &Path) -> bool {
    let Ok(file) = File::open(lock_path(run_dir)) else { return false };
    match file.try_lock_shared() {
        Ok(()) => false,
        Err(TryLockError::WouldBlock) => true,
        Err(TryLockError::Error(_)) => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_makes_the_run_live_and_refuses_a_second_engine() {
        let dir = std::env::temp_dir().join(format!("learnact-liveness-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        assert!(!is_live(&dir));
        let lock = hold(&dir).unwrap();
        assert!(is_live(&dir));
        let err = hold(&dir).unwrap_err().to_string();
        assert!(err.contains("another learnact process") && err.contains(&std::process::id().to_string()), "{err}");
        drop(lock);
        assert!(!is_live(&dir));
        let _again = hold(&dir).unwrap();
    }
}
