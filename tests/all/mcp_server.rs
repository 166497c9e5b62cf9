//! `learnact mcp` against a real MCP client, the Python `mcp` SDK's (installed by `.ci/run`
//! into `.ci/venv`, with `skills-ref` for the exported skill): over stdio and over streamable
//! HTTP it lists the tools, plays blockworld p01 to the goal with a learned function, gets a
//! tool error for a function that loops forever and carries on; the client's play is a run
//! that `runs` and `show` read. Raw JSON-RPC lines check that bad input gets sentences, not a
//! crash. Without the venv the tests fail under CI=true and are listed as skipped elsewhere.

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use super::support::{fresh_dir, learnact_command, require};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn library() -> PathBuf {
    root().join("tests/data/mcp/blockworld-library.json")
}

/// The venv's python when it has the `mcp` SDK (and `skills-ref` when `skills` is asked for).
fn venv_python(test: &str, skills: bool) -> Option<PathBuf> {
    let python = root().join(".ci/venv/bin/python");
    let module = if skills { "skills_ref" } else { "mcp" };
    let present = python.is_file() && Command::new(&python).args(["-c", &format!("import {module}")]).stderr(Stdio::null()).status().is_ok_and(|s| s.success());
    let what = format!("the Python package {} is not in .ci/venv (.ci/run installs it)", if skills { "skills-ref" } else { "mcp" });
    require(test, &what, present).then_some(python)
}

fn mcp_args(runs: &Path) -> Vec<String> {
    ["mcp", "--env", "blockworld", "--library", library().to_str().unwrap(), "--root", runs.to_str().unwrap()].map(str::to_string).to_vec()
}

/// `learnact runs --root` and `learnact show` on the one run the client left.
fn the_clients_run(runs: &Path) -> (String, String) {
    let listed = learnact_command().args(["runs", "--root", runs.to_str().unwrap()]).stdin(Stdio::null()).output().unwrap();
    let listed = String::from_utf8_lossy(&listed.stdout).to_string();
    let dirs: Vec<PathBuf> = std::fs::read_dir(runs).unwrap().map(|e| e.unwrap().path()).filter(|p| p.join("run.toml").is_file()).collect();
    assert_eq!(dirs.len(), 1, "one connection, one run: {dirs:?}");
    let shown = learnact_command().arg("show").arg(&dirs[0]).stdin(Stdio::null()).output().unwrap();
    (listed, String::from_utf8_lossy(&shown.stdout).to_string())
}

fn client_output(out: std::process::Output) -> serde_json::Value {
    let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "the MCP client failed:\n{stderr}\n{stdout}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    serde_json::from_str(stdout.lines().last().unwrap_or("")).unwrap_or_else(|e| panic!("{e}: {stdout}"))
}

fn assert_played(seen: &serde_json::Value, listed: &str, shown: &str) {
    assert!(seen["checks"].as_u64().unwrap() > 30, "{seen}");
    assert!(seen["hostile"].as_str().unwrap().contains("TimeoutError"), "{seen}");
    assert_eq!(seen["steps"], 5, "clear_off, spin, a refused Stack and two move_onto: {seen}");
    assert!(listed.contains("blockworld") && listed.contains("mcp") && listed.contains("learnact-test-client"), "{listed}");
    assert!(listed.contains("finished: 100.0% success"), "{listed}");
    assert!(shown.contains("learnact-test-client 1.0") && shown.contains("| method | mcp |"), "{shown}");
    assert!(shown.contains("p01"), "{shown}");
}

#[test]
fn a_python_mcp_client_plays_blockworld_over_stdio_and_its_play_is_a_run() {
    let Some(python) = venv_python("mcp_server::a_python_mcp_client_plays_blockworld_over_stdio_and_its_play_is_a_run", false) else { return };
    let runs = fresh_dir("mcp", "stdio");
    let out = Command::new(python)
        .arg(root().join("tests/mcp_client.py"))
        .arg("stdio")
        .arg(env!("CARGO_BIN_EXE_learnact"))
        .args(mcp_args(&runs))
        .env_remove("OPENAI_API_KEY")
        .env("XDG_CONFIG_HOME", "/nonexistent-learnact-test")
        .output()
        .unwrap();
    let seen = client_output(out);
    let (listed, shown) = the_clients_run(&runs);
    assert_played(&seen, &listed, &shown);
}

struct Server(Child);

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

/// One raw HTTP POST of an `initialize` with these extra headers; the status line back.
fn raw_post(port: u16, headers: &str) -> String {
    let body = r#"{"jsonrpc":"2.0","id":1,"method":"initialize","params":{"protocolVersion":"2025-06-18","capabilities":{},"clientInfo":{"name":"raw","version":"0"}}}"#;
    let mut s = std::net::TcpStream::connect(("127.0.0.1", port)).unwrap();
    let req = format!(
        "POST /mcp HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json\r\nAccept: application/json, text/event-stream\r\nContent-Length: {}\r\nConnection: close\r\n{headers}\r\n{body}",
        body.len()
    );
    s.write_all(req.as_bytes()).unwrap();
    let mut answer = String::new();
    let _ = s.read_to_string(&mut answer);
    answer.lines().next().unwrap_or("").to_string() + "\n" + answer.split("\r\n\r\n").nth(1).unwrap_or("")
}

#[test]
fn the_same_over_streamable_http_with_a_token_and_foreign_origins_refused() {
    let Some(python) = venv_python("mcp_server::the_same_over_streamable_http_with_a_token_and_foreign_origins_refused", false) else { return };
    let runs = fresh_dir("mcp", "http");
    let port = free_port();
    let mut args = mcp_args(&runs);
    args.extend(["--http".into(), port.to_string(), "--token".into(), "s3cret".into()]);
    let server = Server(learnact_command().args(&args).stdin(Stdio::null()).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap());
    let deadline = Instant::now() + Duration::from_secs(60);
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(Instant::now() < deadline, "learnact mcp --http did not listen");
        std::thread::sleep(Duration::from_millis(100));
    }
    let foreign = raw_post(port, "Origin: https://evil.example\r\nAuthorization: Bearer s3cret\r\n");
    assert!(foreign.starts_with("HTTP/1.1 403") && foreign.contains("origin https://evil.example"), "{foreign}");
    let no_token = raw_post(port, "");
    assert!(no_token.starts_with("HTTP/1.1 401"), "{no_token}");
    let out = Command::new(python).arg(root().join("tests/mcp_client.py")).args(["http", &format!("http://127.0.0.1:{port}/mcp"), "s3cret"]).output().unwrap();
    let seen = client_output(out);
    // The client ended its session; stopping the server closes any run still open.
    let pid = rustix::process::Pid::from_raw(server.0.id() as i32).unwrap();
    rustix::process::kill_process(pid, rustix::process::Signal::TERM).unwrap();
    let mut server = server;
    let deadline = Instant::now() + Duration::from_secs(30);
    while server.0.try_wait().unwrap().is_none() {
        assert!(Instant::now() < deadline, "learnact mcp did not stop on SIGTERM");
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut stderr = String::new();
    server.0.stderr.take().unwrap().read_to_string(&mut stderr).unwrap();
    assert!(!stderr.contains("panicked"), "{stderr}");
    let (listed, shown) = the_clients_run(&runs);
    assert_played(&seen, &listed, &shown);
}

/// `learnact mcp` on stdio driven by hand: lines in, the answers to requests with an id out.
struct Raw {
    child: Child,
    out: BufReader<std::process::ChildStdout>,
}

impl Raw {
    fn start(runs: &Path) -> Raw {
        let mut child = learnact_command().args(mcp_args(runs)).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
        let out = BufReader::new(child.stdout.take().unwrap());
        Raw { child, out }
    }

    fn send(&mut self, line: &str) {
        let stdin = self.child.stdin.as_mut().unwrap();
        stdin.write_all(line.as_bytes()).unwrap();
        stdin.write_all(b"\n").unwrap();
        stdin.flush().unwrap();
    }

    /// The next message the server writes.
    fn next(&mut self) -> serde_json::Value {
        let mut line = String::new();
        self.out.read_line(&mut line).unwrap();
        serde_json::from_str(&line).unwrap_or_else(|e| panic!("{e}: {line:?}"))
    }

    fn call(&mut self, id: u32, tool: &str, args: serde_json::Value) -> serde_json::Value {
        self.send(&serde_json::json!({"jsonrpc": "2.0", "id": id, "method": "tools/call", "params": {"name": tool, "arguments": args}}).to_string());
        self.next()
    }

    /// Closes stdin, as a client that goes away; the server's exit status and stderr.
    fn finish(mut self) -> (bool, String) {
        drop(self.child.stdin.take());
        let status = self.child.wait().unwrap();
        let mut err = String::new();
        self.child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
        (status.success(), err)
    }
}

const INITIALIZE: &str = r#"{"jsonrpc":"2.0","id":0,"method":"initialize","params":{"protocolVersion":"2025-06-18","capabilities":{},"clientInfo":{"name":"raw-client","version":"0.1"}}}"#;

#[test]
fn bad_json_rpc_unknown_tools_wrong_arguments_and_a_call_before_reset_get_sentences_not_a_crash() {
    let runs = fresh_dir("mcp", "raw");
    let mut raw = Raw::start(&runs);
    raw.send(INITIALIZE);
    let init = raw.next();
    assert_eq!(init["result"]["serverInfo"]["name"], "learnact", "{init}");
    assert_eq!(init["result"]["protocolVersion"], "2025-06-18", "{init}");
    raw.send(r#"{"jsonrpc":"2.0","method":"notifications/initialized"}"#);
    raw.send("this is not JSON at all {");
    raw.send(r#"{"jsonrpc":"2.0","id":"x","method":42}"#);
    let shape = raw.next();
    assert_eq!(shape["error"]["code"], -32600, "well-formed JSON that is no message: {shape}");
    let unknown = raw.call(1, "fly", serde_json::json!({}));
    assert_eq!(unknown["error"]["code"], -32602, "{unknown}");
    assert!(unknown["error"]["message"].as_str().unwrap().contains("there is no tool 'fly'; the tools are: reset, observe, Pickup"), "{unknown}");
    let early = raw.call(2, "Pickup", serde_json::json!({"block": "b1"}));
    assert!(early["error"]["message"].as_str().unwrap().contains("no episode is under way: call reset"), "{early}");
    let nowhere = raw.call(3, "reset", serde_json::json!({"problem": "p99"}));
    assert!(nowhere["error"]["message"].as_str().unwrap().contains("there is no problem 'p99'"), "{nowhere}");
    let reset = raw.call(4, "reset", serde_json::json!({"problem": "p01"}));
    assert_eq!(reset["result"]["isError"], false, "{reset}");
    let wrong = raw.call(5, "Stack", serde_json::json!({"block1": ["b1"], "block2": "b2"}));
    assert!(wrong["error"]["message"].as_str().unwrap().contains("must be an object name as a string"), "{wrong}");
    let step = raw.call(6, "Unstack", serde_json::json!({"block1": "b3", "block2": "b2"}));
    assert_eq!(
        (step["result"]["structuredContent"]["valid"].clone(), step["result"]["isError"].clone()),
        (serde_json::json!(true), serde_json::json!(false)),
        "{step}"
    );
    let tools = {
        raw.send(r#"{"jsonrpc":"2.0","id":7,"method":"tools/list"}"#);
        raw.next()
    };
    let reset_tool = tools["result"]["tools"].as_array().unwrap().iter().find(|t| t["name"] == "reset").unwrap().clone();
    assert_eq!(reset_tool["inputSchema"]["required"], serde_json::json!(["problem"]), "{reset_tool}");
    let (ok, err) = raw.finish();
    assert!(ok && !err.contains("panicked"), "{err}");
    let events = super::support::log_records(&std::fs::read_dir(&runs).unwrap().next().unwrap().unwrap().path());
    let steps = events.iter().filter(|r| matches!(r.event, learnact::run::events::Event::EpisodeStep { .. })).count();
    assert_eq!(steps, 1, "only the step taken is recorded");
    assert!(matches!(events.last().map(|r| &r.event), Some(learnact::run::events::Event::RunFinished { .. })), "the run is closed when the client goes away");
}

#[test]
fn an_exported_skill_passes_the_reference_validator_and_the_name_rules() {
    // A run to export: a client connects to `learnact mcp` and goes away.
    let runs = fresh_dir("mcp", "skills");
    let mut raw = Raw::start(&runs);
    raw.send(INITIALIZE);
    let _ = raw.next();
    assert!(raw.finish().0);
    let run = std::fs::read_dir(&runs).unwrap().next().unwrap().unwrap().path();
    let out = runs.join("skills");
    let done = learnact_command().arg("export").arg(&run).arg("--skills").arg(&out).output().unwrap();
    assert!(done.status.success(), "{}", String::from_utf8_lossy(&done.stderr));
    let folders: Vec<PathBuf> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().path()).collect();
    assert_eq!(folders.len(), 1, "one skill per library");
    let folder = &folders[0];
    let name = folder.file_name().unwrap().to_str().unwrap().to_string();
    let skill = std::fs::read_to_string(folder.join("SKILL.md")).unwrap();
    // The front matter, as the format has it.
    let front = skill.strip_prefix("---\n").and_then(|s| s.split_once("\n---\n")).map(|(f, _)| f.to_string()).expect("front matter");
    let field = |key: &str| front.lines().find_map(|l| l.strip_prefix(&format!("{key}: "))).map(str::to_string);
    assert_eq!(field("name").as_deref(), Some(name.as_str()), "the name is the folder's");
    assert!(name.len() <= 64 && name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'), "{name}");
    assert!(!name.starts_with('-') && !name.ends_with('-') && !name.contains("--"), "{name}");
    let description: String = serde_json::from_str(&field("description").unwrap()).unwrap();
    assert!(!description.is_empty() && description.chars().count() <= 1024, "{description}");
    assert!(description.contains("Use when"), "says when: {description}");
    assert!(skill.contains("learnact mcp --env blockworld --library"), "{skill}");
    for f in ["clear_off(block, below)", "The arm must be empty.", "move_onto('b2', 'b1')", "(tool `reset_function`)"] {
        assert!(skill.contains(f), "{f}: {skill}");
    }
    let module = std::fs::read_to_string(folder.join("scripts/actions.py")).unwrap();
    assert!(module.contains("def clear_off(block, below):"), "{module}");
    // The format's reference validator.
    let Some(python) = venv_python("mcp_server::an_exported_skill_passes_the_reference_validator_and_the_name_rules", true) else { return };
    let check = Command::new(python).args(["-m", "skills_ref.cli", "validate"]).arg(folder).output().unwrap();
    let said = format!("{}{}", String::from_utf8_lossy(&check.stdout), String::from_utf8_lossy(&check.stderr));
    assert!(check.status.success(), "skills-ref validate refused the skill: {said}");
    // And it does fail: a folder renamed away from the skill's name is refused.
    let renamed = out.join("another-name");
    std::fs::rename(folder, &renamed).unwrap();
    let refused = Command::new(root().join(".ci/venv/bin/python")).args(["-m", "skills_ref.cli", "validate"]).arg(&renamed).output().unwrap();
    assert!(!refused.status.success(), "the validator must refuse a name that is not the folder's");
}
