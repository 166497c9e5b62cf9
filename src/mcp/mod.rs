//! `learnact mcp`: an environment and a library served over the Model Context Protocol (the
//! official Rust SDK, rmcp), over stdio or streamable HTTP, so that an outside agent plays
//! with the learned functions as tools; every connection is recorded as a run.

pub mod catalog;
pub mod handler;
pub mod http;
pub mod names;
pub mod schema;
pub mod session;

use std::net::SocketAddr;
use std::sync::Arc;

use rmcp::ServiceExt;

pub use session::Served;

use catalog::Catalog;
use handler::Handler;

/// How the server is reached.
#[derive(Debug, Clone, Default)]
pub struct Transport {
    /// Streamable HTTP on this address; stdio when `None`.
    pub http: Option<SocketAddr>,
    pub guard: http::Guard,
}

/// Ends on SIGINT or SIGTERM.
async fn stopped() {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{signal, SignalKind};
        match (signal(SignalKind::interrupt()), signal(SignalKind::terminate())) {
            (Ok(mut int), Ok(mut term)) => {
                tokio::select! {
                    _ = int.recv() => {}
                    _ = term.recv() => {}
                }
            }
            _ => std::future::pending::<()>().await,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = tokio::signal::ctrl_c().await;
    }
}

/// Serves until the client goes away (stdio) or the process is stopped (HTTP); the runs of
/// connections still open are closed (their results written) before it returns. `announce`
/// gets the line that says where the server listens, once it does: the command line writes it
/// for the person, as it writes everything else on stderr.
pub async fn serve(served: Served, transport: Transport, announce: impl FnOnce(String)) -> Result<(), String> {
    let served = Arc::new(served);
    let catalog = Arc::new(
        tokio::task::spawn_blocking({
            let served = served.clone();
            move || Catalog::build(&served)
        })
        .await
        .map_err(|e| e.to_string())??,
    );
    let tools = catalog.entries.len();
    match transport.http {
        None => {
            announce(format!("learnact mcp: {} with {tools} tools on stdio; each connection is a run under {}", served.settings.env, served.root.display()));
            let handler = Handler::new(served.clone(), catalog.clone());
            let running = handler.serve(rmcp::transport::stdio()).await.map_err(|e| format!("the MCP client did not open the session: {e}"))?;
            let token = running.cancellation_token();
            tokio::select! {
                _ = running.waiting() => {}
                _ = stopped() => token.cancel(),
            }
        }
        Some(addr) => {
            let listener = tokio::net::TcpListener::bind(addr).await.map_err(|e| format!("cannot listen on {addr}: {e}"))?;
            let bound = listener.local_addr().map_err(|e| e.to_string())?;
            let auth = if transport.guard.token.is_some() { ", bearer token required" } else { "" };
            announce(format!(
                "learnact mcp: {} with {tools} tools at http://{bound}/mcp (streamable HTTP{auth}); each session is a run under {}",
                served.settings.env,
                served.root.display()
            ));
            tokio::select! {
                out = http::serve(listener, served.clone(), catalog.clone(), transport.guard) => out.map_err(|e| e.to_string())?,
                _ = stopped() => {}
            }
        }
    }
    served.close_all();
    Ok(())
}
