//! The sandboxed Python action runtime: learned functions are checked (`source`), run in a
//! restricted rustpython interpreter (`interp`) inside a separate worker process with hard
//! limits (`worker`, whose system calls `seccomp` filters), and their basic-action calls become recorded atomic sub-steps of the
//! episode (`runtime`).

pub mod interp;
pub mod names;
pub mod reach;
pub mod runtime;
pub mod seccomp;
pub mod source;
pub mod unknown_call;
pub mod worker;
