//! `learnact mcp`: the flags of the MCP server, the library it serves (any source `eval`
//! takes), the problems and settings of the runs its connections are recorded as; then
//! `mcp::serve` on stdio or streamable HTTP.

use std::net::SocketAddr;
use std::path::PathBuf;

use anyhow::{bail, Result};

use crate::learn::session::{self, ProblemSource, RunRequest};
use crate::learn::settings::{Method, ModelChoice};
use crate::mcp::{self, http::Guard, Served, Transport};

use super::models;
use super::run_cmd::{given_library, DataArgs};

#[derive(Debug, Clone, clap::Args)]
pub struct McpArgs {
    /// The library to serve: a run directory (its last adopted library), or a file that
    /// `learnact export` wrote (actions.py, actions.json) or a folder holding one.
    #[arg(long, value_name = "SOURCE")]
    pub library: PathBuf,
    /// The environment (default: the library's run's).
    #[arg(long)]
    pub env: Option<String>,
    /// The problems a client may reset to, comma-separated (default: all of them).
    #[arg(long, value_delimiter = ',')]
    pub problem: Option<Vec<String>>,
    #[command(flatten)]
    pub data: DataArgs,
    /// Serve streamable HTTP on this address (e.g. 8765 or 127.0.0.1:8765; a bare port is
    /// on 127.0.0.1) instead of stdio.
    #[arg(long, value_name = "ADDR")]
    pub http: Option<String>,
    /// With --http: require `Authorization: Bearer TOKEN` on every request (a call runs
    /// learned code).
    #[arg(long, value_name = "TOKEN", requires = "http")]
    pub token: Option<String>,
    /// With --http: a browser origin allowed besides the local ones (repeatable).
    #[arg(long, value_name = "ORIGIN", requires = "http")]
    pub allow_origin: Vec<String>,
    /// Step limit of an episode (default: the run's, else 30).
    #[arg(long)]
    pub max_steps: Option<u32>,
    /// Where each connection's run is written.
    #[arg(long, default_value = "runs")]
    pub root: PathBuf,
    /// A configuration file instead of the default one.
    #[arg(long)]
    pub config: Option<PathBuf>,
}

/// `8765` → 127.0.0.1:8765; `host:port` as given.
pub fn http_address(text: &str) -> Result<SocketAddr> {
    let text = text.trim();
    if let Ok(port) = text.parse::<u16>() {
        return Ok(SocketAddr::from(([127, 0, 0, 1], port)));
    }
    let with_port = if text.starts_with(':') { format!("127.0.0.1{text}") } else { text.to_string() };
    with_port.parse().map_err(|_| anyhow::anyhow!("--http {text} is not an address: give a port (8765) or host:port (127.0.0.1:8765)"))
}

pub fn run(args: &McpArgs) -> Result<()> {
    let file = models::load_config(&models::ModelArgs { config: args.config.clone(), ..Default::default() })?;
    let (loaded, base, env) = given_library(&args.library, None, args.env.as_ref(), &args.library)?;
    // The problems: the flags', else the folder the library's run used, else the environment's.
    let source = if args.data.problems.is_some() || args.data.domain.is_some() {
        args.data.source()
    } else {
        match base.as_ref().and_then(|b| b.problem_set.as_ref()) {
            Some(set) => ProblemSource { problems: Some(set.dir.clone()), domain: set.domain.as_ref().map(|d| d.path.clone()), split: None },
            None => ProblemSource::default(),
        }
    };
    let all = session::problems_from(&env, &source)?.all;
    let offered = match &args.problem {
        Some(list) => {
            if let Some(unknown) = list.iter().find(|p| !all.contains(p)) {
                bail!("there is no problem '{unknown}' in {env}; it has {}", all.join(", "));
            }
            list.clone()
        }
        None => all,
    };
    let client = ModelChoice { model: "mcp client".into(), ..ModelChoice::scripted() };
    let request = RunRequest {
        source,
        train: Some(Vec::new()),
        test: Some(offered),
        max_steps: args.max_steps.or(base.as_ref().map(|b| b.test_max_steps)),
        dialect: base.as_ref().map(|b| b.dialect),
        ..RunRequest::new(env, Method::Mcp, client.clone(), client)
    };
    let settings = session::settings(&request, &file, &args.root.join("mcp"))?;
    let served = Served::new(settings, loaded.library, loaded.source, args.root.clone());
    let transport = Transport {
        http: args.http.as_deref().map(http_address).transpose()?,
        guard: Guard { allowed_origins: args.allow_origin.clone(), token: args.token.clone() },
    };
    let rt = session::runtime()?;
    let out = rt.block_on(mcp::serve(served, transport, super::output::note));
    // Stdin may still be read by a blocking thread: do not wait for it.
    rt.shutdown_background();
    out.map_err(anyhow::Error::msg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bare_port_is_local_and_a_named_address_is_kept() {
        assert_eq!(http_address("8765").unwrap(), "127.0.0.1:8765".parse().unwrap());
        assert_eq!(http_address(":9000").unwrap(), "127.0.0.1:9000".parse().unwrap());
        assert_eq!(http_address("0.0.0.0:80").unwrap(), "0.0.0.0:80".parse().unwrap());
        assert!(http_address("localhost").unwrap_err().to_string().contains("not an address"));
    }
}
