//! pest grammar (`fzl.pest`) and the conversion of its parse tree into the
//! [`ast`](super::ast).

use pest::Parser as _;
use pest::iterators::Pair;

use super::ast::*;
use super::expr::eval;
use super::{LineIndex, parse_error};
use crate::diagnostic::Diagnostic;

pub use grammar::{FzlParser, Rule};

#[allow(missing_docs)]
mod grammar {
    /// The generated pest parser (`Rule` lists the grammar's rules).
    #[derive(pest_derive::Parser)]
    #[grammar = "syntax/fzl.pest"]
    pub struct FzlParser;
}

/// Deepest parenthesis nesting accepted in a source (keeps pest's and our
/// recursion far from the stack limit).
const MAX_NESTING: usize = 64;

/// Parses a whole source into a [`Controller`], or the parse error.
pub fn parse(source: &str) -> Result<Controller, Diagnostic> {
    let index = LineIndex::new(source);
    check_nesting(source, &index)?;
    pest::set_error_detail(true);
    let mut pairs = FzlParser::parse(Rule::file, source).map_err(|e| parse_error(&e, &index))?;
    let controller = pairs
        .next()
        .and_then(|file| file.into_inner().find(|p| p.as_rule() == Rule::controller))
        .ok_or_else(|| Diagnostic::error("expected `controller`", index.location(0), 1))?;
    Ok(Walker { source }.controller(controller))
}

fn check_nesting(source: &str, index: &LineIndex<'_>) -> Result<(), Diagnostic> {
    let mut depth = 0usize;
    for (i, c) in source.char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        if depth > MAX_NESTING {
            return Err(Diagnostic::error(
                format!("brackets nested deeper than {MAX_NESTING} levels"),
                index.location(i),
                1,
            ));
        }
    }
    Ok(())
}

fn span(p: &Pair<'_, Rule>) -> Span {
    Span::new(p.as_span().start(), p.as_span().end())
}

fn ident(p: &Pair<'_, Rule>) -> Ident {
    Ident { name: p.as_str().to_string(), span: span(p) }
}

struct Walker<'s> {
    source: &'s str,
}

impl<'s> Walker<'s> {
    fn controller(&self, p: Pair<'s, Rule>) -> Controller {
        let mut name = Ident { name: String::new(), span: span(&p) };
        let mut items = Vec::new();
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::ident => name = ident(&c),
                Rule::setting => items.push(Item::Setting(self.setting(c))),
                Rule::variable => items.push(Item::Variable(self.variable(c))),
                Rule::rules_list => items.push(Item::List(self.rule_list(c))),
                Rule::rules_table => items.push(Item::Table(self.table(c))),
                _ => {}
            }
        }
        Controller { name, items }
    }

    fn setting(&self, p: Pair<'s, Rule>) -> Setting {
        let sp = span(&p);
        let mut name = Ident { name: String::new(), span: sp };
        let mut value = SettingValue::Number(Number { value: f64::NAN, span: sp });
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::ident => name = ident(&c),
                Rule::setting_value => {
                    if let Some(v) = c.into_inner().next() {
                        value = match v.as_rule() {
                            Rule::expr => SettingValue::Number(self.number(v)),
                            _ => SettingValue::Ident(ident(&v)),
                        };
                    }
                }
                _ => {}
            }
        }
        Setting { name, value }
    }

    fn variable(&self, p: Pair<'s, Rule>) -> VariableDecl {
        let sp = span(&p);
        let nan = Number { value: f64::NAN, span: sp };
        let mut v = VariableDecl {
            kind: VarKind::Input,
            name: Ident { name: String::new(), span: sp },
            lo: nan,
            hi: nan,
            universe_span: sp,
            unit: None,
            default: None,
            terms: Vec::new(),
        };
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::var_kind if c.as_str().starts_with("output") => v.kind = VarKind::Output,
                Rule::ident => v.name = ident(&c),
                Rule::universe => {
                    v.universe_span = span(&c);
                    let mut ends = c.into_inner().map(|e| self.number(e));
                    v.lo = ends.next().unwrap_or(nan);
                    v.hi = ends.next().unwrap_or(nan);
                }
                Rule::unit => v.unit = Some(ident(&c)),
                Rule::default => v.default = self.keyword_number(c),
                Rule::term_def => v.terms.push(self.term(c)),
                _ => {}
            }
        }
        v
    }

    /// `kw expr` pairs (`default x`, `height h`).
    fn keyword_number(&self, p: Pair<'s, Rule>) -> Option<(Span, Number)> {
        let mut inner = p.into_inner();
        let kw = span(&inner.next()?);
        Some((kw, self.number(inner.next()?)))
    }

    fn term(&self, p: Pair<'s, Rule>) -> TermDecl {
        let sp = span(&p);
        let mut name = Ident { name: String::new(), span: sp };
        let mut upper = None;
        let mut lower = None;
        let (mut start, mut end) = (sp.start, sp.end);
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::ident => name = ident(&c),
                Rule::mf => {
                    start = c.as_span().start();
                    end = c.as_span().end();
                    upper = Some(self.mf(c));
                }
                Rule::lower => {
                    end = c.as_span().end();
                    let mut inner = c.into_inner();
                    if let (Some(kw), Some(mf)) = (inner.next(), inner.next()) {
                        lower = Some((span(&kw), self.mf(mf)));
                    }
                }
                _ => {}
            }
        }
        let text = self.source.get(start..end).unwrap_or("");
        let source = text.split_whitespace().collect::<Vec<_>>().join(" ");
        let upper = upper.unwrap_or(MfCall {
            func: Ident { name: String::new(), span: sp },
            args: Vec::new(),
            points: Vec::new(),
            args_span: sp,
            height: None,
        });
        TermDecl { name, upper, lower, source }
    }

    fn mf(&self, p: Pair<'s, Rule>) -> MfCall {
        let sp = span(&p);
        let mut call = MfCall {
            func: Ident { name: String::new(), span: sp },
            args: Vec::new(),
            points: Vec::new(),
            args_span: sp,
            height: None,
        };
        let mut open = None;
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::ident => {
                    call.func = ident(&c);
                    open =
                        self.source[c.as_span().end()..].find('(').map(|i| c.as_span().end() + i);
                }
                Rule::args => {
                    for a in c.into_inner() {
                        match a.as_rule() {
                            Rule::point => {
                                let sp = span(&a);
                                let mut xy = a.into_inner().map(|e| self.number(e));
                                if let (Some(x), Some(y)) = (xy.next(), xy.next()) {
                                    call.points.push(Point { x, y, span: sp });
                                }
                            }
                            _ => call.args.push(self.number(a)),
                        }
                    }
                }
                Rule::height => {
                    if let Some(close) = self.source[..c.as_span().start()].rfind(')') {
                        call.args_span = Span::new(open.unwrap_or(close), close + 1);
                    }
                    call.height = self.keyword_number(c);
                }
                _ => {}
            }
        }
        if call.height.is_none() {
            call.args_span = Span::new(open.unwrap_or(sp.start), sp.end);
        }
        call
    }

    fn rule_list(&self, p: Pair<'s, Rule>) -> RuleList {
        let rules = p.into_inner().filter(|c| c.as_rule() == Rule::rule).map(|r| self.rule(r));
        RuleList { rules: rules.collect() }
    }

    fn rule(&self, p: Pair<'s, Rule>) -> ListRule {
        let mut r = ListRule {
            condition: Condition::Is(empty_clause()),
            consequents: Vec::new(),
            weight: None,
            span: span(&p),
        };
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::kw_if => r.span = span(&c),
                Rule::condition => r.condition = condition(c),
                Rule::consequent => r.consequents.push(clause(c)),
                Rule::weight => r.weight = self.keyword_number(c).map(|(_, n)| n),
                _ => {}
            }
        }
        r
    }

    fn table(&self, p: Pair<'s, Rule>) -> Table {
        let sp = span(&p);
        let mut t = Table {
            keyword: sp,
            inputs: Vec::new(),
            inputs_span: sp,
            outputs: Vec::new(),
            header: Vec::new(),
            rows: Vec::new(),
            close: Span::new(sp.end.saturating_sub(1), sp.end),
        };
        let mut names_seen = 0;
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::kw_rules => t.keyword = span(&c),
                Rule::names if names_seen == 0 => {
                    names_seen += 1;
                    t.inputs_span = span(&c);
                    t.inputs = c.into_inner().map(|i| ident(&i)).collect();
                }
                Rule::names => t.outputs = c.into_inner().map(|i| ident(&i)).collect(),
                Rule::table_body => self.table_body(&c, &mut t),
                _ => {}
            }
        }
        t
    }

    /// The table's lines of cells: the first non-empty line is the header,
    /// each further one a row (its first cell the label).
    fn table_body(&self, p: &Pair<'s, Rule>, t: &mut Table) {
        let lines = p.clone().into_inner().filter(|l| l.as_rule() == Rule::table_line);
        let mut lines = lines
            .map(|l| l.into_inner().filter(|c| c.as_rule() == Rule::cell).map(|c| ident(&c)))
            .map(Iterator::collect::<Vec<Ident>>)
            .filter(|cells| !cells.is_empty());
        t.header = lines.next().unwrap_or_default();
        for cells in lines {
            let mut cells = cells.into_iter();
            if let Some(label) = cells.next() {
                t.rows.push(Row { label, cells: cells.collect() });
            }
        }
    }

    fn number(&self, p: Pair<'s, Rule>) -> Number {
        Number { value: eval(&p), span: span(&p) }
    }
}

fn empty_clause() -> Clause {
    let empty = Ident { name: String::new(), span: Span::default() };
    Clause { var: empty.clone(), hedges: Vec::new(), term: empty }
}

/// A `condition` (terms joined by `or`), a `conjunction` (joined by `and`)
/// or an `antecedent`; both connectives associate to the left.
fn condition(p: Pair<'_, Rule>) -> Condition {
    let kind = p.as_rule();
    if kind == Rule::antecedent {
        return Condition::Is(clause(p));
    }
    let parts = p
        .into_inner()
        .filter(|c| matches!(c.as_rule(), Rule::condition | Rule::conjunction | Rule::antecedent))
        .map(condition);
    let join = |a, b| match kind {
        Rule::conjunction => Condition::And(Box::new(a), Box::new(b)),
        _ => Condition::Or(Box::new(a), Box::new(b)),
    };
    parts.reduce(join).unwrap_or_else(|| Condition::Is(empty_clause()))
}

fn clause(p: Pair<'_, Rule>) -> Clause {
    let mut c = empty_clause();
    let mut names = Vec::new();
    for x in p.into_inner() {
        match x.as_rule() {
            Rule::ident => names.push(ident(&x)),
            Rule::hedge => c.hedges.extend(x.into_inner().map(|h| ident(&h))),
            _ => {}
        }
    }
    let mut names = names.into_iter();
    if let Some(var) = names.next() {
        c.var = var;
    }
    if let Some(term) = names.next() {
        c.term = term;
    }
    c
}
