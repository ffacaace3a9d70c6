//! The `tracksettle` command line: one subcommand per job, each in `src/cli/`.
//! Errors end the process with one line on stderr and exit code 1 (2 for usage errors); a
//! run stopped by SIGINT (with its checkpoint written) with one line and 130 (128 + SIGINT).

#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

mod cli;

use clap::Parser;

fn main() {
    let args = cli::Cli::parse();
    match cli::dispatch(args) {
        Ok(()) => {}
        Err(e @ tracksettle::Error::Interrupted(_)) => {
            eprintln!("tracksettle: {e}");
            std::process::exit(130);
        }
        Err(e) => {
            eprintln!("tracksettle: error: {e}");
            std::process::exit(1);
        }
    }
}
