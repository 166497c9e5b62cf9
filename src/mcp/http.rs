//! Streamable HTTP: rmcp's service behind a guard that refuses, before anything runs, a
//! request from a browser page of another site (its `Origin` is not local and not allowed:
//! 403) and, with `--token`, one without the bearer token (401): a call runs learned code.

use std::convert::Infallible;
use std::net::SocketAddr;
use std::sync::Arc;

use http_body_util::{BodyExt, Full};
use hyper::body::{Bytes, Incoming};
use hyper::header::{HeaderValue, AUTHORIZATION, ORIGIN, WWW_AUTHENTICATE};
use hyper::{Request, Response, StatusCode};
use hyper_util::rt::TokioIo;
use rmcp::transport::streamable_http_server::session::local::LocalSessionManager;
use rmcp::transport::{StreamableHttpServerConfig, StreamableHttpService};
use tokio::net::TcpListener;

use super::catalog::Catalog;
use super::handler::Handler;
use super::session::Served;

type Body = http_body_util::combinators::BoxBody<Bytes, Infallible>;

/// Who may call: origins besides the local ones, and the bearer token if one is required.
#[derive(Debug, Clone, Default)]
pub struct Guard {
    pub allowed_origins: Vec<String>,
    pub token: Option<String>,
}

/// Whether a browser page from `origin` may call: a local one (`http(s)://localhost`,
/// `127.0.0.1` or `[::1]`, any port) or one named in `allowed`, compared as written less a
/// trailing slash and case. `null` (a sandboxed page, a file) is local to nobody.
pub fn origin_allowed(origin: &str, allowed: &[String]) -> bool {
    let norm = |s: &str| s.trim().trim_end_matches('/').to_ascii_lowercase();
    let origin = norm(origin);
    if allowed.iter().any(|a| norm(a) == origin) {
        return true;
    }
    let Some((scheme, rest)) = origin.split_once("://") else { return false };
    if !matches!(scheme, "http" | "https") || rest.contains(['/', '@', '?', '#']) {
        return false;
    }
    let (host, port) = match rest.strip_prefix('[') {
        Some(v6) => match v6.split_once(']') {
            Some((host, after)) => (host, after.strip_prefix(':')),
            None => return false,
        },
        None => match rest.split_once(':') {
            Some((host, port)) => (host, Some(port)),
            None => (rest, None),
        },
    };
    let port_ok = port.is_none_or(|p| !p.is_empty() && p.len() <= 5 && p.chars().all(|c| c.is_ascii_digit()));
    port_ok && matches!(host, "localhost" | "127.0.0.1" | "::1")
}

/// Whether an `Authorization` header carries `token` as a bearer token (compared in time that
/// does not depend on where they differ).
pub fn bearer_matches(header: Option<&str>, token: &str) -> bool {
    let Some(given) = header.and_then(|h| h.strip_prefix("Bearer ").or_else(|| h.strip_prefix("bearer "))) else { return false };
    let (a, b) = (given.trim().as_bytes(), token.as_bytes());
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

fn refusal(status: StatusCode, text: String) -> Response<Body> {
    let mut r = Response::new(Full::new(Bytes::from(text)).boxed());
    *r.status_mut() = status;
    r
}

impl Guard {
    /// The answer to a request that may not go through; `None` lets it pass.
    pub fn refuse<B>(&self, req: &Request<B>) -> Option<Response<Body>> {
        if let Some(origin) = req.headers().get(ORIGIN) {
            let origin = origin.to_str().unwrap_or("");
            if !origin_allowed(origin, &self.allowed_origins) {
                let text =
                    format!("Forbidden: requests from the origin {origin} are refused; learnact mcp takes local origins and those named with --allow-origin");
                return Some(refusal(StatusCode::FORBIDDEN, text));
            }
        }
        if let Some(token) = &self.token {
            let header = req.headers().get(AUTHORIZATION).and_then(|h| h.to_str().ok());
            if !bearer_matches(header, token) {
                let mut r = refusal(StatusCode::UNAUTHORIZED, "Unauthorized: this server wants the bearer token given to learnact mcp --token".into());
                r.headers_mut().insert(WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
                return Some(r);
            }
        }
        None
    }
}

/// Whether an address is this machine's own (where the default `Host` check applies).
fn loopback(addr: &SocketAddr) -> bool {
    addr.ip().is_loopback()
}

/// Serves until the listener fails; each MCP session gets its own handler, so its own run.
pub async fn serve(listener: TcpListener, served: Arc<Served>, catalog: Arc<Catalog>, guard: Guard) -> std::io::Result<()> {
    let addr = listener.local_addr()?;
    let mut config = StreamableHttpServerConfig::default();
    if !loopback(&addr) {
        // Named on purpose: the Host a client uses is this machine's name or address, not
        // localhost; the Origin check and the token still apply.
        config = config.disable_allowed_hosts();
    }
    let factory = move || Ok(Handler::new(served.clone(), catalog.clone()));
    let service = StreamableHttpService::new(factory, Arc::new(LocalSessionManager::default()), config);
    let guard = Arc::new(guard);
    loop {
        let (stream, _) = listener.accept().await?;
        let (service, guard) = (service.clone(), guard.clone());
        tokio::spawn(async move {
            let answer = hyper::service::service_fn(move |req: Request<Incoming>| {
                let (mut service, guard) = (service.clone(), guard.clone());
                async move {
                    if let Some(refused) = guard.refuse(&req) {
                        return Ok::<_, Infallible>(refused);
                    }
                    tower_service::Service::call(&mut service, req).await
                }
            });
            let _ = hyper::server::conn::http1::Builder::new().serve_connection(TokioIo::new(stream), answer).await;
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_origins_pass_others_only_when_named() {
        for local in ["http://localhost", "http://localhost:5173", "https://127.0.0.1:8080/", "http://[::1]:3000", "HTTP://LOCALHOST"] {
            assert!(origin_allowed(local, &[]), "{local}");
        }
        for foreign in [
            "https://evil.example",
            "http://localhost.evil.example",
            "http://127.0.0.1.evil.example",
            "null",
            "file://",
            "http://user@localhost",
            "http://localhost:x",
        ] {
            assert!(!origin_allowed(foreign, &[]), "{foreign}");
        }
        let allowed = vec!["https://app.example.com/".to_string()];
        assert!(origin_allowed("https://app.example.com", &allowed));
        assert!(!origin_allowed("https://app.example.com:444", &allowed));
    }

    #[test]
    fn the_guard_refuses_a_foreign_origin_with_403_and_a_missing_token_with_401() {
        let guard = Guard { allowed_origins: vec![], token: Some("s3cret".into()) };
        let req = |origin: Option<&str>, auth: Option<&str>| {
            let mut b = Request::builder().uri("/mcp");
            if let Some(o) = origin {
                b = b.header(ORIGIN, o);
            }
            if let Some(a) = auth {
                b = b.header(AUTHORIZATION, a);
            }
            b.body(()).unwrap()
        };
        assert_eq!(guard.refuse(&req(Some("https://evil.example"), Some("Bearer s3cret"))).unwrap().status(), StatusCode::FORBIDDEN);
        let no_token = guard.refuse(&req(None, None)).unwrap();
        assert_eq!((no_token.status(), no_token.headers()[WWW_AUTHENTICATE].to_str().unwrap()), (StatusCode::UNAUTHORIZED, "Bearer"));
        assert_eq!(guard.refuse(&req(None, Some("Bearer wrong!"))).unwrap().status(), StatusCode::UNAUTHORIZED);
        assert!(guard.refuse(&req(Some("http://localhost:9000"), Some("Bearer s3cret"))).is_none());
        assert!(Guard::default().refuse(&req(None, None)).is_none(), "no token asked, no origin sent: a plain client passes");
        assert!(bearer_matches(Some("Bearer abc"), "abc") && !bearer_matches(Some("Basic abc"), "abc") && !bearer_matches(None, "abc"));
    }
}
