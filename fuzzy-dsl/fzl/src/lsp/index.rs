//! What is where in a parsed spec: every name with the variable or term it
//! stands for (definitions and uses, table headers and cells included), the
//! settings and shape calls, and the rule each use belongs to. Hover,
//! definition, references and symbols are lookups in this index.

use fuzzy_dsl::shapes::ShapeKind;
use fuzzy_dsl::syntax::ast::{self, Controller, Item, Span, Table, VarKind};
use fuzzy_dsl::validate::settings::SettingKey;

/// What a name stands for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// A variable.
    Var(String),
    /// Term `term` of variable `var`.
    Term {
        /// The variable.
        var: String,
        /// The term.
        term: String,
    },
}

/// One written name.
#[derive(Debug, Clone)]
pub struct Occurrence {
    /// Where it is written.
    pub span: Span,
    /// What it stands for.
    pub target: Target,
    /// Whether this is the declaration.
    pub is_def: bool,
    /// The rule this use is part of, in `if … then …` form.
    pub rule: Option<String>,
}

/// Something under the cursor.
#[derive(Debug, Clone, Copy)]
pub enum Hit<'a> {
    /// A variable or term name.
    Name(&'a Occurrence),
    /// A setting's name (`None`: unknown).
    Setting(&'a ast::Setting, Option<SettingKey>),
    /// A shape call's function name.
    Shape(ShapeKind),
    /// A table cell (the cursor may be on one of its parts, then the
    /// `Name` hit is more precise and preferred by the callers that want it).
    Cell(&'a CellInfo),
}

/// A rule-table cell and the rule it stands for.
#[derive(Debug, Clone)]
pub struct CellInfo {
    /// The whole cell.
    pub span: Span,
    /// `if … then …` (`None` when the table's shape does not give one).
    pub rule: Option<String>,
}

/// The index of one parsed spec.
#[derive(Debug, Clone)]
pub struct Index {
    /// The syntax tree.
    pub ast: Controller,
    /// Every variable and term name, in source order.
    pub names: Vec<Occurrence>,
    /// Every table cell.
    pub cells: Vec<CellInfo>,
    /// Shape calls: the function name's span and shape.
    pub shapes: Vec<(Span, ShapeKind)>,
}

fn contains(span: Span, offset: usize) -> bool {
    span.start <= offset && offset <= span.end
}

impl Index {
    /// Indexes a syntax tree.
    pub fn new(ast: Controller) -> Self {
        let mut names = Vec::new();
        let mut cells = Vec::new();
        let mut shapes = Vec::new();
        for item in &ast.items {
            match item {
                Item::Setting(_) => {}
                Item::Variable(v) => {
                    names.push(def(v.name.span, Target::Var(v.name.name.clone())));
                    for t in &v.terms {
                        let target = term(&v.name.name, &t.name.name);
                        names.push(def(t.name.span, target));
                        let calls = std::iter::once(&t.upper).chain(t.lower.as_ref().map(|l| &l.1));
                        for call in calls {
                            if let Some(k) = ShapeKind::from_keyword(&call.func.name) {
                                shapes.push((call.func.span, k));
                            }
                        }
                    }
                }
                Item::List(list) => {
                    for r in &list.rules {
                        let text = list_rule(r);
                        for c in r.condition.clauses().into_iter().chain(&r.consequents) {
                            names.push(use_(c.var.span, Target::Var(c.var.name.clone()), &text));
                            let target = term(&c.var.name, &c.term.name);
                            names.push(use_(c.term.span, target, &text));
                        }
                    }
                }
                Item::Table(t) => table(t, &mut names, &mut cells),
            }
        }
        names.sort_by_key(|o| o.span.start);
        Index { ast, names, cells, shapes }
    }

    /// What is at byte `offset` (a name before a cell: a cell part is also a
    /// term name).
    pub fn at(&self, offset: usize) -> Option<Hit<'_>> {
        if let Some(o) = self.names.iter().find(|o| contains(o.span, offset)) {
            return Some(Hit::Name(o));
        }
        if let Some(c) = self.cells.iter().find(|c| contains(c.span, offset)) {
            return Some(Hit::Cell(c));
        }
        if let Some(&(_, k)) = self.shapes.iter().find(|(s, _)| contains(*s, offset)) {
            return Some(Hit::Shape(k));
        }
        self.settings().find(|s| contains(s.name.span, offset)).map(|s| {
            let key = SettingKey::parse(&s.name.name).ok();
            Hit::Setting(s, key)
        })
    }

    /// The cell at `offset`, if any.
    pub fn cell_at(&self, offset: usize) -> Option<&CellInfo> {
        self.cells.iter().find(|c| contains(c.span, offset))
    }

    /// The settings, in order.
    pub fn settings(&self) -> impl Iterator<Item = &ast::Setting> {
        self.ast.items.iter().filter_map(|i| match i {
            Item::Setting(s) => Some(s),
            _ => None,
        })
    }

    /// The variables, in order.
    pub fn variables(&self) -> impl Iterator<Item = &ast::VariableDecl> {
        self.ast.items.iter().filter_map(|i| match i {
            Item::Variable(v) => Some(v),
            _ => None,
        })
    }

    /// The first variable named `name`.
    pub fn variable(&self, name: &str) -> Option<&ast::VariableDecl> {
        self.variables().find(|v| v.name.name == name)
    }

    /// The variables of one kind.
    pub fn of_kind(&self, kind: VarKind) -> impl Iterator<Item = &ast::VariableDecl> {
        self.variables().filter(move |v| v.kind == kind)
    }

    /// The first term `term` of variable `var`.
    pub fn term(&self, var: &str, term: &str) -> Option<&ast::TermDecl> {
        self.variable(var)?.terms.iter().find(|t| t.name.name == term)
    }

    /// Where `target` is declared.
    pub fn definition(&self, target: &Target) -> Option<Span> {
        match target {
            Target::Var(v) => self.variable(v).map(|v| v.name.span),
            Target::Term { var, term } => self.term(var, term).map(|t| t.name.span),
        }
    }

    /// Every occurrence of `target`, in source order.
    pub fn references<'a>(&'a self, target: &'a Target) -> impl Iterator<Item = &'a Occurrence> {
        self.names.iter().filter(move |o| &o.target == target)
    }
}

fn term(var: &str, term: &str) -> Target {
    Target::Term { var: var.to_string(), term: term.to_string() }
}

fn def(span: Span, target: Target) -> Occurrence {
    Occurrence { span, target, is_def: true, rule: None }
}

fn use_(span: Span, target: Target, rule: &str) -> Occurrence {
    Occurrence { span, target, is_def: false, rule: Some(rule.to_string()) }
}

/// `if a is X and (b is very Y or c is not W) then u is Z[ weight w]`: the
/// rule's words, with parentheses only where `or` is inside `and`.
fn list_rule(r: &ast::ListRule) -> String {
    let clause = |c: &ast::Clause| {
        let mut s = format!("{} is ", c.var.name);
        for h in &c.hedges {
            s.push_str(&h.name);
            s.push(' ');
        }
        s.push_str(&c.term.name);
        s
    };
    let c: Vec<String> = r.consequents.iter().map(clause).collect();
    let mut s = format!("if {} then {}", condition(&r.condition, &clause), c.join(", "));
    if let Some(w) = r.weight {
        s.push_str(&format!(" weight {}", w.value));
    }
    s
}

fn condition(c: &ast::Condition, clause: &impl Fn(&ast::Clause) -> String) -> String {
    match c {
        ast::Condition::Is(x) => clause(x),
        ast::Condition::And(a, b) => {
            let part = |x: &ast::Condition| match x {
                ast::Condition::Or(..) => format!("({})", condition(x, clause)),
                ast::Condition::Is(_) | ast::Condition::And(..) => condition(x, clause),
            };
            format!("{} and {}", part(a), part(b))
        }
        ast::Condition::Or(a, b) => format!("{} or {}", condition(a, clause), condition(b, clause)),
    }
}

/// The `/`-separated parts of a cell with their spans.
pub fn cell_parts(cell: &ast::Ident) -> Vec<(Span, &str)> {
    let mut at = cell.span.start;
    cell.name
        .split('/')
        .map(|p| {
            let span = Span::new(at, at + p.len());
            at += p.len() + 1;
            (span, p)
        })
        .collect()
}

/// Indexes a rule table: inputs and outputs, headers (terms of the second
/// input), row labels (terms of the first) and cell parts (terms of the
/// outputs, in order).
fn table(t: &Table, names: &mut Vec<Occurrence>, cells: &mut Vec<CellInfo>) {
    let ins: Vec<&str> = t.inputs.iter().map(|i| i.name.as_str()).collect();
    let outs: Vec<&str> = t.outputs.iter().map(|o| o.name.as_str()).collect();
    let heading = format!("rules ({}) -> ({})", ins.join(", "), outs.join(", "));
    for v in t.inputs.iter().chain(&t.outputs) {
        names.push(use_(v.span, Target::Var(v.name.clone()), &heading));
    }
    let [rows, cols] = ins[..] else {
        return;
    };
    for h in &t.header {
        names.push(use_(h.span, term(cols, &h.name), &format!("column of `{cols}` in {heading}")));
    }
    for row in &t.rows {
        let label = &row.label;
        names.push(use_(
            label.span,
            term(rows, &label.name),
            &format!("row of `{rows}` in {heading}"),
        ));
        for (k, cell) in row.cells.iter().enumerate() {
            let parts = cell_parts(cell);
            let column = t.header.get(k);
            let rule = column.filter(|_| parts.len() == outs.len() && cell.name != "-").map(|c| {
                let then: Vec<String> = outs
                    .iter()
                    .zip(&parts)
                    .filter(|(_, (_, p))| *p != "-")
                    .map(|(o, (_, p))| format!("{o} is {p}"))
                    .collect();
                format!(
                    "if {rows} is {} and {cols} is {} then {}",
                    label.name,
                    c.name,
                    then.join(", ")
                )
            });
            if cell.name != "-" {
                for (out, (span, p)) in outs.iter().zip(&parts) {
                    if *p != "-" && !p.is_empty() {
                        let text = rule.clone().unwrap_or_else(|| heading.clone());
                        names.push(use_(*span, term(out, p), &text));
                    }
                }
            }
            cells.push(CellInfo { span: cell.span, rule });
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const SPEC: &str = "controller c {
    input a [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    input b [0, 1] { L = tri(0, 0, 1); H = tri(0, 1, 1); }
    output y [0, 1] { Lo = tri(0, 0, 1); Hi = tri(0, 1, 1); }
    output z [0, 1] { Lo = tri(0, 0, 1); Hi = tri(0, 1, 1); }
    rules (a, b) -> (y, z) {
          L      H
       L  Lo/Hi  Lo/-
       H  Hi/Hi  -
    }
    rules { if a is H then z is Lo; }
}";

    fn index() -> Index {
        Index::new(fuzzy_dsl::syntax::parse(SPEC).unwrap())
    }

    #[test]
    fn a_cell_part_is_a_term_of_its_output() {
        let ix = index();
        let at = SPEC.find("Lo/-").unwrap() + 3;
        let Some(Hit::Cell(c)) = ix.at(at) else { panic!("no cell at the `-`") };
        assert_eq!(c.rule.as_deref(), Some("if a is L and b is H then y is Lo"));
        let Some(Hit::Name(o)) = ix.at(SPEC.find("Lo/Hi").unwrap() + 3) else { panic!() };
        assert_eq!(o.target, term("z", "Hi"));
        assert_eq!(o.rule.as_deref(), Some("if a is L and b is L then y is Lo, z is Hi"));
    }

    #[test]
    fn references_cover_headers_labels_cells_and_lists() {
        let ix = index();
        // Term `H` of `a`: its definition, row label `H` and the list rule.
        let h = term("a", "H");
        let spans: Vec<&str> = ix.references(&h).map(|o| &SPEC[o.span.start..o.span.end]).collect();
        assert_eq!(spans, ["H", "H", "H"]);
        assert_eq!(ix.references(&h).filter(|o| o.is_def).count(), 1);
        // `Lo` of `z`: definition, the `Lo/-` cell's… no: `Lo/-` puts Lo in `y`.
        // So z's Lo is its definition and the list rule only.
        assert_eq!(ix.references(&term("z", "Lo")).count(), 2);
        // `Lo` of `y`: definition and two cells.
        assert_eq!(ix.references(&term("y", "Lo")).count(), 3);
        assert_eq!(
            ix.definition(&Target::Var("z".into())),
            Some(ix.variable("z").unwrap().name.span)
        );
    }
}
