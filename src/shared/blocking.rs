//! Blocking work (an fsync, grounding a large problem, reading a file) called from async code:
//! on a multi-threaded runtime it runs through `block_in_place`, so the runtime hands this
//! worker's other tasks to another thread while it waits, instead of stalling them behind the
//! disk. A current-thread runtime (the unit tests') or no runtime at all runs it directly:
//! `block_in_place` would panic there, and there is no other worker to hand tasks to.

use tokio::runtime::{Handle, RuntimeFlavor};

/// Runs `work` where blocking is allowed and returns what it returns.
pub fn off_runtime<T>(work: impl FnOnce() -> T) -> T {
    match Handle::try_current() {
        Ok(handle) if handle.runtime_flavor() == RuntimeFlavor::MultiThread => tokio::task::block_in_place(work),
        _ => work(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::Arc;

    #[test]
    fn runs_without_a_runtime() {
        assert_eq!(off_runtime(|| 2 + 2), 4);
    }

    #[tokio::test(flavor = "current_thread")]
    async fn runs_on_a_current_thread_runtime_without_panicking() {
        assert_eq!(off_runtime(|| "done"), "done");
    }

    /// On one worker thread, a task that blocks inside `off_runtime` does not hold up another
    /// task: the other one runs to completion while the first still waits for it (without
    /// `block_in_place` the single worker is stuck in the first task until its wait gives up,
    /// and the other task has not run).
    #[tokio::test(flavor = "multi_thread", worker_threads = 1)]
    async fn another_task_runs_while_one_blocks() {
        let other_ran = Arc::new(AtomicBool::new(false));
        let (tx, rx) = std::sync::mpsc::channel::<()>();
        let flag = other_ran.clone();
        let blocker = tokio::spawn(async move {
            // The bound only ends a broken run; a working one is woken at once.
            let _ = off_runtime(move || rx.recv_timeout(std::time::Duration::from_secs(120)));
            flag.load(Ordering::SeqCst)
        });
        let flag = other_ran.clone();
        let other = tokio::spawn(async move {
            flag.store(true, Ordering::SeqCst);
            let _ = tx.send(());
        });
        assert!(blocker.await.expect("the blocker ends"), "the other task did not run while the first one blocked");
        other.await.expect("the other task ends");
    }
}
