// The VS Code client of `fzl lsp`: starts the server over stdio for `.fzl`
// documents. Everything else (diagnostics, hover, completion, definitions,
// references, formatting, outline) comes from the server.
'use strict';

const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration('fzl').get('server.path', 'fzl');
  const server = { command, args: ['lsp'], transport: TransportKind.stdio };
  client = new LanguageClient(
    'fzl',
    'fzl language server',
    { run: server, debug: server },
    { documentSelector: [{ language: 'fzl' }] },
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
