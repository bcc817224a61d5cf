//! `fzl lsp` over stdio: JSON-RPC messages framed with `Content-Length`, as
//! an editor sends them. The spec is `specs/flc_rt.fzl` with one cell of
//! Table 1 mistyped.
#![allow(clippy::unwrap_used)]

use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

use serde_json::{Value, json};

const SPEC: &str = include_str!("../../../specs/flc_rt.fzl");
const URI: &str = "file:///specs/flc_rt.fzl";

struct Client {
    child: Child,
    stdin: ChildStdin,
    incoming: Receiver<Value>,
    next_id: i64,
}

impl Client {
    fn start() -> Client {
        let mut child = Command::new(env!("CARGO_BIN_EXE_fzl"))
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .unwrap();
        let stdin = child.stdin.take().unwrap();
        let stdout = child.stdout.take().unwrap();
        let (tx, incoming) = channel();
        // A reader thread, so that a silent server fails the test on a
        // timeout instead of hanging it.
        std::thread::spawn(move || {
            let mut r = BufReader::new(stdout);
            loop {
                let mut len = None;
                loop {
                    let mut line = String::new();
                    if r.read_line(&mut line).unwrap_or(0) == 0 {
                        return;
                    }
                    let line = line.trim_end();
                    if line.is_empty() {
                        break;
                    }
                    if let Some(n) = line.strip_prefix("Content-Length: ") {
                        len = n.parse::<usize>().ok();
                    }
                }
                let mut body = vec![0; len.unwrap()];
                r.read_exact(&mut body).unwrap();
                if tx.send(serde_json::from_slice::<Value>(&body).unwrap()).is_err() {
                    return;
                }
            }
        });
        Client { child, stdin, incoming, next_id: 0 }
    }

    fn send(&mut self, msg: &Value) {
        let body = msg.to_string();
        write!(self.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).unwrap();
        self.stdin.flush().unwrap();
    }

    fn recv(&self) -> Value {
        self.incoming.recv_timeout(Duration::from_secs(20)).expect("no message from fzl lsp")
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(&json!({"jsonrpc": "2.0", "method": method, "params": params}));
    }

    /// Sends a request and returns its result (skipping notifications).
    fn request(&mut self, method: &str, params: Value) -> Value {
        self.next_id += 1;
        let id = self.next_id;
        self.send(&json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}));
        loop {
            let m = self.recv();
            if m["id"] == id {
                assert!(m.get("error").is_none(), "{m}");
                return m["result"].clone();
            }
        }
    }

    /// The next published diagnostics.
    fn diagnostics(&self) -> Vec<Value> {
        loop {
            let m = self.recv();
            if m["method"] == "textDocument/publishDiagnostics" {
                assert_eq!(m["params"]["uri"], URI);
                return m["params"]["diagnostics"].as_array().unwrap().clone();
            }
        }
    }
}

/// The LSP position of byte `k`: 0-based line, UTF-16 column (the spec's
/// comments have `θ`, `π`, `≈`: not ASCII).
fn pos(text: &str, k: usize) -> Value {
    let line_start = text[..k].rfind('\n').map_or(0, |i| i + 1);
    let line = text[..k].matches('\n').count();
    json!({"line": line, "character": text[line_start..k].encode_utf16().count()})
}

fn at(text: &str, k: usize) -> Value {
    json!({"textDocument": {"uri": URI}, "position": pos(text, k)})
}

#[test]
fn a_session_over_stdio() {
    let mut c = Client::start();
    let init =
        c.request("initialize", json!({"processId": null, "rootUri": null, "capabilities": {}}));
    let caps = &init["capabilities"];
    assert_eq!(caps["textDocumentSync"], 1, "full sync");
    assert_eq!(caps["hoverProvider"], true);
    c.notify("initialized", json!({}));

    // Row B, column Z of Table 1 is `F/F`; `F/FF` has an unknown v_l term.
    let cell = SPEC.find("F/F ").unwrap();
    let bad = format!("{}F/FF{}", &SPEC[..cell], &SPEC[cell + 3..]);
    c.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": URI, "languageId": "fzl", "version": 1, "text": bad}}),
    );
    let d = c.diagnostics();
    assert_eq!(d.len(), 1, "{d:?}");
    let ff = cell + 2;
    assert_eq!(d[0]["range"], json!({"start": pos(&bad, ff), "end": pos(&bad, ff + 2)}));
    assert_eq!(d[0]["severity"], 1);
    let msg = d[0]["message"].as_str().unwrap();
    assert!(msg.starts_with("unknown term `FF` of output `v_l`"), "{msg}");
    assert!(msg.contains("did you mean `F`?"), "{msg}");

    // The fix clears them (flc_rt has no warnings either).
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": URI, "version": 2}, "contentChanges": [{"text": SPEC}]}),
    );
    assert_eq!(c.diagnostics(), Vec::<Value>::new());

    // Hover on the cell: its rule.
    let h = c.request("textDocument/hover", at(SPEC, cell + 1));
    let v = h["contents"]["value"].as_str().unwrap();
    assert!(
        v.starts_with("**rule** `if d_rt is B and theta_rt is Z then v_r is F, v_l is F`"),
        "{v}"
    );

    // Completion in the cell's second part: v_l's terms only.
    let items = c.request("textDocument/completion", at(SPEC, cell + 2));
    let labels: Vec<&str> =
        items.as_array().unwrap().iter().map(|i| i["label"].as_str().unwrap()).collect();
    assert_eq!(labels, ["Z", "UM", "M", "F", "-"]);

    // Definition from that part: v_l's F, not v_r's.
    let def = c.request("textDocument/definition", at(SPEC, cell + 2));
    let v_l = SPEC.find("output v_l").unwrap();
    let f = v_l + SPEC[v_l..].find("F = trap").unwrap();
    assert_eq!(def["uri"], URI);
    assert_eq!(def["range"]["start"], pos(SPEC, f));

    // Formatting a line indented wrongly gives back the canonical file.
    let messy = SPEC.replace("    and = min;", "and   =   min ;");
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": URI, "version": 3}, "contentChanges": [{"text": messy}]}),
    );
    c.diagnostics();
    let edits = c.request(
        "textDocument/formatting",
        json!({"textDocument": {"uri": URI}, "options": {"tabSize": 4, "insertSpaces": true}}),
    );
    let edits = edits.as_array().unwrap();
    assert_eq!(edits.len(), 1);
    assert_eq!(edits[0]["newText"], SPEC);
    let end = pos(&messy, messy.len());
    assert_eq!(edits[0]["range"], json!({"start": {"line": 0, "character": 0}, "end": end}));

    assert_eq!(c.request("shutdown", Value::Null), Value::Null);
    c.notify("exit", Value::Null);
    let status = c.child.wait().unwrap();
    assert!(status.success(), "{status}");
}
