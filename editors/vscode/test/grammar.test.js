// Tokenises specs/flc_rt.fzl (and a small spec with a rule list and `-`
// cells) with the TextMate grammar, through vscode-textmate and
// vscode-oniguruma (the engine VS Code uses), and checks the scopes of
// chosen tokens. Run: `cd editors/vscode && npm install && npm test`.
'use strict';

const assert = require('node:assert');
const fs = require('node:fs');
const path = require('node:path');
const vsctm = require('vscode-textmate');
const oniguruma = require('vscode-oniguruma');

const grammarPath = path.join(__dirname, '..', 'syntaxes', 'fzl.tmLanguage.json');
const specPath = path.join(__dirname, '..', '..', '..', 'specs', 'flc_rt.fzl');

async function loadGrammar() {
  const wasm = fs.readFileSync(path.join(path.dirname(require.resolve('vscode-oniguruma')), 'onig.wasm'));
  await oniguruma.loadWASM(wasm.buffer.slice(wasm.byteOffset, wasm.byteOffset + wasm.byteLength));
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (s) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async (scope) =>
      scope === 'source.fzl' ? vsctm.parseRawGrammar(fs.readFileSync(grammarPath, 'utf8'), grammarPath) : null,
  });
  return registry.loadGrammar('source.fzl');
}

// Every token of every line: { line, text, scopes }.
function tokenise(grammar, source) {
  const out = [];
  let stack = vsctm.INITIAL;
  source.split('\n').forEach((line, n) => {
    const r = grammar.tokenizeLine(line, stack);
    for (const t of r.tokens) {
      out.push({ line: n, lineText: line, text: line.slice(t.startIndex, t.endIndex), scopes: t.scopes });
    }
    stack = r.ruleStack;
  });
  return out;
}

// The scopes of the token `text` on the first line matching `lineRe`
// (a token whose trimmed text is `text`).
function scopes(tokens, lineRe, text) {
  const line = tokens.find((t) => lineRe.test(t.lineText));
  assert.ok(line, `no line matches ${lineRe}`);
  const tok = tokens.find((t) => t.line === line.line && t.text.trim() === text);
  assert.ok(tok, `no token \`${text}\` on line ${line.line + 1}: ${line.lineText}`);
  return tok.scopes;
}

function expect(tokens, lineRe, text, scope) {
  const s = scopes(tokens, lineRe, text);
  assert.ok(s.includes(scope), `\`${text}\` on ${lineRe}: expected ${scope}, got ${s.join(' ')}`);
}

function refuse(tokens, lineRe, text, scope) {
  const s = scopes(tokens, lineRe, text);
  assert.ok(!s.includes(scope), `\`${text}\` on ${lineRe}: unexpected ${scope}`);
}

(async () => {
  const grammar = await loadGrammar();
  const t = tokenise(grammar, fs.readFileSync(specPath, 'utf8'));
  let checks = 0;
  const ok = (f, ...a) => { f(t, ...a); checks += 1; };
  ok(expect, /^\/\/ FLC-RT/, '// FLC-RT: the robot-to-target controller of Hachani & Nechadi (Table 1).', 'comment.line.double-slash.fzl');
  ok(expect, /^controller flc_rt/, 'controller', 'storage.type.controller.fzl');
  ok(expect, /^controller flc_rt/, 'flc_rt', 'entity.name.type.controller.fzl');
  ok(expect, /^\s+and = min;/, 'and', 'variable.other.setting.fzl');
  ok(refuse, /^\s+and = min;/, 'and', 'keyword.operator.word.fzl');
  ok(expect, /^\s+and = min;/, 'min', 'constant.language.setting-value.fzl');
  ok(expect, /^\s+resolution = 101;/, '101', 'constant.numeric.fzl');
  ok(expect, /^\s+input d_rt/, 'input', 'storage.type.variable.fzl');
  ok(expect, /^\s+input d_rt/, 'd_rt', 'variable.other.declaration.fzl');
  ok(expect, /^\s+output v_l/, 'v_l', 'variable.other.declaration.fzl');
  ok(expect, /^\s+output v_l/, 'default', 'keyword.control.fzl');
  ok(expect, /^\s+input theta_rt/, 'pi', 'constant.language.pi.fzl');
  ok(expect, /^\s+S = trap/, 'S', 'entity.name.constant.term.fzl');
  ok(expect, /^\s+S = trap/, 'trap', 'support.function.shape.fzl');
  ok(expect, /^\s+S = trap/, '0.05', 'constant.numeric.fzl');
  ok(expect, /^\s+S = trap/, 'lower', 'keyword.control.fzl');
  ok(expect, /^\s+S = trap/, 'height', 'keyword.control.fzl');
  ok(expect, /^\s+rules \(d_rt/, 'rules', 'keyword.control.fzl');
  ok(expect, /^\s+rules \(d_rt/, 'theta_rt', 'variable.other.fzl');
  ok(expect, /^\s+rules \(d_rt/, 'v_l', 'variable.other.fzl');
  ok(expect, /^\s+NB\s+N\s+Z/, 'NB', 'constant.other.term.fzl');
  ok(expect, /^\s+NB\s+N\s+Z/, 'PB', 'meta.rule-table.fzl');
  ok(expect, /^\s+M\s+F\/UM/, 'M', 'constant.other.term.fzl');
  ok(expect, /^\s+M\s+F\/UM/, 'UM', 'constant.other.term.fzl');
  ok(expect, /^\s+M\s+F\/UM/, '/', 'punctuation.separator.cell.fzl');
  // The table ends at its `}`: the controller's `}` is outside it.
  ok(refuse, /^}$/, '}', 'meta.rule-table.fzl');

  const small = [
    'controller s {',
    '    rules { if a is L and b is H then y is Lo weight 0.5; }',
    '    rules (a, b) -> (y, z) {',
    '          L      H',
    '       L  Lo/-   -  // none',
    '    }',
    '}',
  ].join('\n');
  const u = tokenise(grammar, small);
  const ok2 = (f, ...a) => { f(u, ...a); checks += 1; };
  ok2(expect, /rules \{ if/, 'if', 'keyword.control.fzl');
  ok2(expect, /rules \{ if/, 'is', 'keyword.operator.word.fzl');
  ok2(expect, /rules \{ if/, 'and', 'keyword.operator.word.fzl');
  ok2(expect, /rules \{ if/, 'then', 'keyword.control.fzl');
  ok2(expect, /rules \{ if/, 'weight', 'keyword.control.fzl');
  ok2(expect, /Lo\/-/, '-', 'keyword.operator.no-conclusion.fzl');
  ok2(expect, /Lo\/-/, '// none', 'comment.line.double-slash.fzl');

  const conditions = [
    'controller c {',
    '    or = probabilistic;',
    '    sampling = midpoint;',
    '    rules { if (a is very L or b is not H) and a is seldom extremely H then y is somewhat_ok; }',
    '}',
  ].join('\n');
  const v = tokenise(grammar, conditions);
  const ok3 = (f, ...a) => { f(v, ...a); checks += 1; };
  ok3(expect, /^\s+or = probabilistic;/, 'or', 'variable.other.setting.fzl');
  ok3(refuse, /^\s+or = probabilistic;/, 'or', 'keyword.operator.word.fzl');
  ok3(expect, /^\s+or = probabilistic;/, 'probabilistic', 'constant.language.setting-value.fzl');
  ok3(expect, /^\s+sampling = midpoint;/, 'sampling', 'variable.other.setting.fzl');
  for (const w of ['or', 'not', 'very', 'seldom', 'extremely']) {
    ok3(expect, /rules \{ if \(/, w, 'keyword.operator.word.fzl');
  }
  // A term named like a hedge's prefix is no keyword.
  ok3(refuse, /rules \{ if \(/, 'somewhat_ok', 'keyword.operator.word.fzl');
  console.log(`grammar: ${checks} scope checks passed`);
})().catch((e) => {
  console.error(e.message || e);
  process.exit(1);
});
