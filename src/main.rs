//! The `learnact` binary: everything lives in the library; this only hands over to the CLI.

fn main() -> std::process::ExitCode {
    learnact::cli::main()
}
