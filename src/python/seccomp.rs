//! The worker's system-call filter (seccomp-bpf): once the interpreter is set up, the worker
//! keeps only the calls it needs to compute and to talk over the pipes it already holds, so that
//! a flaw in the interpreter still cannot open a socket, start a process, write a file or trace
//! another process. This is defence in depth behind the builtins and source checks, which are
//! what keep well-behaved-but-hostile Python away from the host in the first place.
//!
//! The policy is an allowlist. Everything not on it fails with `EPERM` rather than killing the
//! process: an unexpected call of the interpreter then shows up as an ordinary error in the
//! learned code's observation instead of a crashed worker, and a refused call gives an attacker
//! nothing either way. (SIGSYS would make a probing exploit noisier, but the parent already
//! turns every crash into a restart, so it would be noise for us rather than for it.)
//!
//! Built only on Linux for the architectures `seccompiler` supports (x86_64, aarch64,
//! riscv64); elsewhere [`install`] does nothing and the worker has its resource limits only.

// The allowlist asks the kernel for its own pid with a plain libc call.
#![allow(unsafe_code)]

/// Installs the filter on every thread of the calling process (threads already started keep
/// running under it, and any started later inherit it). Irreversible.
#[cfg(all(target_os = "linux", any(target_arch = "x86_64", target_arch = "aarch64", target_arch = "riscv64")))]
pub fn install() -> Result<(), String> {
    // The TSYNC flag fails if another thread already has a different filter; none of ours does.
    for program in imp::programs()? {
        seccompiler::apply_filter_all_threads(&program).map_err(|e| format!("the system-call filter could not be installed ({e})"))?;
    }
    Ok(())
}

/// Elsewhere there is no seccomp: a no-op, and the worker relies on its resource limits.
#[cfg(not(all(target_os = "linux", any(target_arch = "x86_64", target_arch = "aarch64", target_arch = "riscv64"))))]
pub fn install() -> Result<(), String> {
    Ok(())
}

/// Whether [`install`] really filters system calls on this platform.
pub const ACTIVE: bool = cfg!(all(target_os = "linux", any(target_arch = "x86_64", target_arch = "aarch64", target_arch = "riscv64")));

#[cfg(all(target_os = "linux", any(target_arch = "x86_64", target_arch = "aarch64", target_arch = "riscv64")))]
mod imp {
    use std::collections::BTreeMap;

    use seccompiler::{BpfProgram, SeccompAction, SeccompCmpArgLen, SeccompCmpOp, SeccompCondition, SeccompFilter, SeccompRule};

    /// Calls allowed whatever their arguments: memory, time, signals of the process itself,
    /// I/O on descriptors it already has, and ending. Found by tracing a worker (`strace -f`)
    /// through ordinary calls, errors, recursion, a timeout and a memory bomb, and a thread
    /// started after the lock-down; the few not seen there (vectored I/O, other clocks and
    /// sleeps, signal return and restart) are of the same kind as calls that were.
    ///
    /// Not here, so refused: every `open`, even read-only. The worker opens nothing once it is
    /// set up; only rustpython's tracebacks try to read the learned code's "file" from the
    /// working directory, and a refused open reads as a missing file to them. So is the
    /// backtrace Rust prints when an allocation fails, which is not needed to classify it.
    const ALWAYS: &[i64] = &[
        // The pipes to the parent (and stderr).
        libc::SYS_read,
        libc::SYS_write,
        libc::SYS_readv,
        libc::SYS_writev,
        libc::SYS_ppoll,
        #[cfg(target_arch = "x86_64")]
        libc::SYS_poll,
        libc::SYS_close,
        // Memory: the allocator grows and returns the heap, threads map their stacks.
        libc::SYS_brk,
        libc::SYS_mmap,
        libc::SYS_munmap,
        libc::SYS_mremap,
        libc::SYS_mprotect,
        libc::SYS_madvise,
        // Locks, time, sleeping, yielding.
        libc::SYS_futex,
        libc::SYS_clock_gettime,
        libc::SYS_clock_getres,
        libc::SYS_clock_nanosleep,
        libc::SYS_nanosleep,
        libc::SYS_gettimeofday,
        libc::SYS_sched_yield,
        libc::SYS_restart_syscall,
        // Signal state of the process itself (Rust's stack-overflow guard, abort).
        libc::SYS_rt_sigaction,
        libc::SYS_rt_sigprocmask,
        libc::SYS_rt_sigreturn,
        libc::SYS_sigaltstack,
        // Who am I, and is my parent still there (the worker exits when it is gone).
        libc::SYS_getpid,
        libc::SYS_gettid,
        libc::SYS_getppid,
        libc::SYS_getrandom,
        // A new thread's bookkeeping (glibc registers these for each thread it starts).
        libc::SYS_set_robust_list,
        libc::SYS_rseq,
        libc::SYS_sched_getaffinity,
        // Refused with ENOSYS by the filter installed before this one (see `programs`).
        libc::SYS_clone3,
        libc::SYS_exit,
        libc::SYS_exit_group,
    ];

    /// Namespace flags a thread must not ask for (the kernel refuses most of them together with
    /// CLONE_THREAD anyway; the filter does not rely on that).
    const CLONE_NAMESPACES: u64 =
        (libc::CLONE_NEWNS | libc::CLONE_NEWUTS | libc::CLONE_NEWIPC | libc::CLONE_NEWUSER | libc::CLONE_NEWPID | libc::CLONE_NEWNET | libc::CLONE_NEWCGROUP)
            as u64;

    fn cond(arg: u8, op: SeccompCmpOp, value: u64) -> Result<SeccompCondition, String> {
        SeccompCondition::new(arg, SeccompCmpArgLen::Qword, op, value).map_err(|e| e.to_string())
    }

    fn rule(conditions: Vec<SeccompCondition>) -> Result<SeccompRule, String> {
        SeccompRule::new(conditions).map_err(|e| e.to_string())
    }

    fn arch() -> Result<seccompiler::TargetArch, String> {
        std::env::consts::ARCH.try_into().map_err(|e: seccompiler::BackendError| e.to_string())
    }

    /// The filters in the order they are installed: the answer for clone3, then the allowlist.
    ///
    /// glibc starts threads with clone3 and falls back to clone only when clone3 fails with
    /// ENOSYS; clone3 passes its flags in memory, where a filter cannot read them, so it gets
    /// ENOSYS and the flags are checked on clone instead. A filter has one errno for everything
    /// it refuses, so this takes a filter of its own; the allowlist lets clone3 through and the
    /// kernel applies the stricter answer of the two. It goes first because installing a filter
    /// needs `prctl(PR_SET_NO_NEW_PRIVS)` and `seccomp`, which the allowlist refuses.
    pub fn programs() -> Result<Vec<BpfProgram>, String> {
        Ok(vec![clone3_enosys()?, allowlist()?])
    }

    fn clone3_enosys() -> Result<BpfProgram, String> {
        let rules: BTreeMap<i64, Vec<SeccompRule>> = [(libc::SYS_clone3, vec![])].into_iter().collect();
        let filter = SeccompFilter::new(rules, SeccompAction::Allow, SeccompAction::Errno(libc::ENOSYS as u32), arch()?).map_err(|e| e.to_string())?;
        filter.try_into().map_err(|e: seccompiler::BackendError| e.to_string())
    }

    fn allowlist() -> Result<BpfProgram, String> {
        let mut rules: BTreeMap<i64, Vec<SeccompRule>> = ALWAYS.iter().map(|&nr| (nr, vec![])).collect();
        // SAFETY: getpid has no preconditions.
        let me = unsafe { libc::getpid() } as u64;
        // New threads, but no new processes: `fork`, `vfork` and `posix_spawn` all come down to
        // a clone without CLONE_THREAD (the flags are argument 0 on every supported
        // architecture).
        rules.insert(
            libc::SYS_clone,
            vec![rule(vec![cond(0, SeccompCmpOp::MaskedEq(libc::CLONE_THREAD as u64 | CLONE_NAMESPACES), libc::CLONE_THREAD as u64)?])?],
        );
        // Signals only to this process itself: `abort` after a failed allocation raises
        // SIGABRT with tgkill, which is how the parent learns the memory budget was hit.
        rules.insert(libc::SYS_tgkill, vec![rule(vec![cond(0, SeccompCmpOp::Eq, me)?])?]);
        let filter = SeccompFilter::new(rules, SeccompAction::Errno(libc::EPERM as u32), SeccompAction::Allow, arch()?).map_err(|e| e.to_string())?;
        filter.try_into().map_err(|e: seccompiler::BackendError| e.to_string())
    }
}

#[cfg(all(test, target_os = "linux", any(target_arch = "x86_64", target_arch = "aarch64", target_arch = "riscv64")))]
mod tests {
    #[test]
    fn the_filters_build_for_this_architecture() {
        // Building is checked here; installing is irreversible, so the integration tests do it
        // in child processes (the worker, and a probe).
        let programs = super::imp::programs().unwrap();
        assert_eq!(programs.len(), 2);
        assert!(programs.iter().all(|p| !p.is_empty() && p.len() < 4096), "within the kernel's BPF length limit");
    }
}
