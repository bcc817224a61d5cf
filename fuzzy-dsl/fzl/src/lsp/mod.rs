//! `fzl lsp`: the Language Server Protocol over stdio, on rust-analyzer's
//! `lsp-server` (synchronous message passing, no async runtime) and
//! `lsp-types`.
//!
//! [`Server::handle`] maps one client message to the messages to send back,
//! without I/O, so that tests can drive it directly; [`run`] is the stdio
//! loop around it. Documents are synchronised in full; every change
//! re-parses and re-validates the text and publishes its diagnostics.

mod completion;
mod context;
mod definition;
mod diagnostics;
mod document;
mod hover;
mod index;
mod language;
mod position;
mod symbols;

use std::collections::HashMap;

use lsp_server::{Connection, ErrorCode, Message, Notification, Request, Response};
use lsp_types::notification::{
    DidChangeTextDocument, DidCloseTextDocument, DidOpenTextDocument, Notification as _,
    PublishDiagnostics,
};
use lsp_types::request::{
    Completion, DocumentSymbolRequest, Formatting, GotoDefinition, HoverRequest, References,
    Request as _,
};
use lsp_types::{
    CompletionOptions, CompletionResponse, DocumentSymbolResponse, GotoDefinitionResponse, Hover,
    HoverContents, HoverProviderCapability, Location, MarkupContent, MarkupKind, OneOf,
    PublishDiagnosticsParams, ServerCapabilities, TextDocumentPositionParams,
    TextDocumentSyncCapability, TextDocumentSyncKind, TextEdit, Uri,
};
use serde_json::Value;

use document::Document;

/// Why the server stopped abnormally.
#[derive(Debug)]
pub struct LspError(pub String);

impl std::fmt::Display for LspError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// What the server announces.
pub fn capabilities() -> ServerCapabilities {
    ServerCapabilities {
        text_document_sync: Some(TextDocumentSyncCapability::Kind(TextDocumentSyncKind::FULL)),
        hover_provider: Some(HoverProviderCapability::Simple(true)),
        completion_provider: Some(CompletionOptions {
            trigger_characters: Some(vec!["/".into(), " ".into(), "=".into()]),
            ..CompletionOptions::default()
        }),
        definition_provider: Some(OneOf::Left(true)),
        references_provider: Some(OneOf::Left(true)),
        document_formatting_provider: Some(OneOf::Left(true)),
        document_symbol_provider: Some(OneOf::Left(true)),
        ..ServerCapabilities::default()
    }
}

/// Serves the protocol on stdin/stdout until the client exits.
pub fn run() -> Result<(), LspError> {
    let (connection, io) = Connection::stdio();
    let caps = serde_json::to_value(capabilities()).map_err(|e| LspError(e.to_string()))?;
    connection.initialize(caps).map_err(|e| LspError(e.to_string()))?;
    serve(&connection)?;
    drop(connection);
    io.join().map_err(|e| LspError(e.to_string()))
}

fn serve(connection: &Connection) -> Result<(), LspError> {
    let mut server = Server::default();
    for msg in &connection.receiver {
        if let Message::Request(req) = &msg
            && connection.handle_shutdown(req).map_err(|e| LspError(e.to_string()))?
        {
            return Ok(());
        }
        let id = match &msg {
            Message::Request(r) => Some(r.id.clone()),
            Message::Response(_) | Message::Notification(_) => None,
        };
        // A bug in one feature must not take the editor's server down: it
        // becomes an error response (or, for a notification, nothing).
        let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| server.handle(msg)));
        let out = match (out, id) {
            (Ok(out), _) => out,
            (Err(_), Some(id)) => vec![Message::Response(Response::new_err(
                id,
                ErrorCode::InternalError as i32,
                "internal error in fzl lsp".to_string(),
            ))],
            (Err(_), None) => Vec::new(),
        };
        for m in out {
            connection.sender.send(m).map_err(|e| LspError(e.to_string()))?;
        }
    }
    Ok(())
}

/// The open documents and the message handlers.
#[derive(Debug, Default)]
pub struct Server {
    docs: HashMap<String, Document>,
}

impl Server {
    /// The messages to send in answer to `msg` (responses to requests,
    /// diagnostics after changes).
    pub fn handle(&mut self, msg: Message) -> Vec<Message> {
        match msg {
            Message::Request(req) => vec![Message::Response(self.request(req))],
            Message::Notification(n) => self.notification(n),
            Message::Response(_) => Vec::new(),
        }
    }

    fn notification(&mut self, n: Notification) -> Vec<Message> {
        let uri = match n.method.as_str() {
            DidOpenTextDocument::METHOD => {
                let Ok(p) =
                    serde_json::from_value::<lsp_types::DidOpenTextDocumentParams>(n.params)
                else {
                    return Vec::new();
                };
                let uri = p.text_document.uri;
                self.docs.insert(
                    uri.as_str().to_string(),
                    Document::new(uri.clone(), p.text_document.text),
                );
                uri
            }
            DidChangeTextDocument::METHOD => {
                let Ok(p) =
                    serde_json::from_value::<lsp_types::DidChangeTextDocumentParams>(n.params)
                else {
                    return Vec::new();
                };
                let uri = p.text_document.uri;
                // Full sync: the last change holds the whole text. A ranged
                // change (a client ignoring our sync kind) is applied too.
                let Some(doc) = self.docs.get_mut(uri.as_str()) else { return Vec::new() };
                let mut text = doc.text.clone();
                for change in p.content_changes {
                    match change.range {
                        None => text = change.text,
                        Some(r) => {
                            let lines = position::Lines::new(&text);
                            let (a, b) = (lines.offset(r.start), lines.offset(r.end));
                            let (a, b) = (a.min(b), a.max(b));
                            text.replace_range(a..b, &change.text);
                        }
                    }
                }
                doc.set_text(text);
                uri
            }
            DidCloseTextDocument::METHOD => {
                let Ok(p) =
                    serde_json::from_value::<lsp_types::DidCloseTextDocumentParams>(n.params)
                else {
                    return Vec::new();
                };
                self.docs.remove(p.text_document.uri.as_str());
                return vec![publish(p.text_document.uri, Vec::new())];
            }
            _ => return Vec::new(),
        };
        match self.docs.get(uri.as_str()) {
            Some(doc) => vec![publish(uri, doc.diagnostics.clone())],
            None => Vec::new(),
        }
    }

    fn request(&mut self, req: Request) -> Response {
        let id = req.id.clone();
        let result = match req.method.as_str() {
            HoverRequest::METHOD => self.at(req, |doc, offset| {
                let (text, span) = hover::hover(doc, offset)?;
                Some(Hover {
                    contents: HoverContents::Markup(MarkupContent {
                        kind: MarkupKind::Markdown,
                        value: text,
                    }),
                    range: Some(doc.lines().range(span)),
                })
            }),
            Completion::METHOD => self.at(req, |doc, offset| {
                Some(CompletionResponse::Array(completion::complete(doc, offset)))
            }),
            GotoDefinition::METHOD => self.at(req, |doc, offset| {
                let span = definition::definition(doc.index.as_ref()?, offset)?;
                let range = doc.lines().range(span);
                Some(GotoDefinitionResponse::Scalar(Location { uri: doc.uri.clone(), range }))
            }),
            References::METHOD => {
                match serde_json::from_value::<lsp_types::ReferenceParams>(req.params) {
                    Ok(p) => {
                        let declaration = p.context.include_declaration;
                        self.with_position(&p.text_document_position, |doc, offset| {
                            let ix = doc.index.as_ref()?;
                            let lines = doc.lines();
                            let locs: Vec<Location> =
                                definition::references(ix, offset, declaration)
                                    .into_iter()
                                    .map(|s| Location {
                                        uri: doc.uri.clone(),
                                        range: lines.range(s),
                                    })
                                    .collect();
                            Some(locs)
                        })
                    }
                    Err(e) => Err(invalid(e)),
                }
            }
            Formatting::METHOD => {
                match serde_json::from_value::<lsp_types::DocumentFormattingParams>(req.params) {
                    Ok(p) => {
                        Ok(self.docs.get(p.text_document.uri.as_str()).map_or(Value::Null, |doc| {
                            match fuzzy_dsl::format::format(&doc.text) {
                                Ok(new) if new == doc.text => json(Vec::<TextEdit>::new()),
                                Ok(new) => json(vec![TextEdit {
                                    range: doc.lines().full(),
                                    new_text: new,
                                }]),
                                // A spec that does not parse is left alone; its
                                // diagnostics say why.
                                Err(_) => Value::Null,
                            }
                        }))
                    }
                    Err(e) => Err(invalid(e)),
                }
            }
            DocumentSymbolRequest::METHOD => {
                match serde_json::from_value::<lsp_types::DocumentSymbolParams>(req.params) {
                    Ok(p) => {
                        Ok(self.docs.get(p.text_document.uri.as_str()).map_or(Value::Null, |doc| {
                            doc.index.as_ref().map_or(Value::Null, |ix| {
                                let syms = symbols::symbols(ix, &doc.lines(), &doc.text);
                                json(DocumentSymbolResponse::Nested(syms))
                            })
                        }))
                    }
                    Err(e) => Err(invalid(e)),
                }
            }
            _ => Err((ErrorCode::MethodNotFound, format!("unsupported request `{}`", req.method))),
        };
        match result {
            Ok(v) => Response::new_ok(id, v),
            Err((code, msg)) => Response::new_err(id, code as i32, msg),
        }
    }

    /// Answers a request whose parameters are a document position.
    fn at<R: serde::Serialize>(
        &self,
        req: Request,
        f: impl FnOnce(&Document, usize) -> Option<R>,
    ) -> Result<Value, (ErrorCode, String)> {
        let p: TextDocumentPositionParams = serde_json::from_value(req.params).map_err(invalid)?;
        self.with_position(&p, f)
    }

    fn with_position<R: serde::Serialize>(
        &self,
        pos: &TextDocumentPositionParams,
        f: impl FnOnce(&Document, usize) -> Option<R>,
    ) -> Result<Value, (ErrorCode, String)> {
        let Some(doc) = self.docs.get(pos.text_document.uri.as_str()) else {
            return Ok(Value::Null);
        };
        let offset = doc.lines().offset(pos.position);
        Ok(f(doc, offset).map_or(Value::Null, json))
    }
}

fn json(v: impl serde::Serialize) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}

fn invalid(e: serde_json::Error) -> (ErrorCode, String) {
    (ErrorCode::InvalidParams, e.to_string())
}

fn publish(uri: Uri, diagnostics: Vec<lsp_types::Diagnostic>) -> Message {
    let params = PublishDiagnosticsParams { uri, diagnostics, version: None };
    Message::Notification(Notification::new(PublishDiagnostics::METHOD.to_string(), params))
}

#[cfg(test)]
mod tests;
