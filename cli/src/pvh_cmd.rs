//! (in progress)
use clap::Args;
#[derive(Args)]
pub struct PvhArgs {}
pub fn run(_a: PvhArgs) -> crate::CliResult { Ok(()) }
