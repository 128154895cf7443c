//! `turnpath`: the command-line interface over the same core the browser uses.
//!
//! ```text
//! turnpath detect IMAGE [options]      turning points as JSON
//! turnpath scene IMAGE --start x,y --goal x,y [detect options]   a scene JSON
//! turnpath plan SCENE.json|- [options] the shortest path as JSON
//! ```
//! Errors: one line on stderr, exit status 2.

use std::process::ExitCode;

fn usage() -> &'static str {
    "usage: turnpath detect IMAGE [options] | turnpath scene IMAGE --start x,y --goal x,y | turnpath plan SCENE.json|- [options]"
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result: Result<String, String> = match args.first().map(String::as_str) {
        Some("--help") | Some("-h") | None => Ok(usage().to_string()),
        Some(other) => Err(format!("unknown command {other:?}; {}", usage())),
    };
    match result {
        Ok(out) => {
            println!("{out}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("turnpath: {message}");
            ExitCode::from(2)
        }
    }
}
