//! Rebuilds the crate when its embedded data changes: `include_dir!` (prompts/, envs/) does not
//! tell cargo on stable Rust which files it read, so an edited prompt template or environment
//! file would otherwise leave the old text in the binary and the tests.

fn main() {
    println!("cargo:rerun-if-changed=prompts");
    println!("cargo:rerun-if-changed=envs");
    println!("cargo:rerun-if-changed=build.rs");
}
