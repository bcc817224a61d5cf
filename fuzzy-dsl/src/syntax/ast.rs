//! The syntax tree of a `.fzl` spec, as written: names are not resolved and
//! numbers are evaluated but not checked. Every node carries its [`Span`].

/// A byte range `[start, end)` in the source.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// `[start, end)`.
    pub const fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }
}

/// A name (or, in rule tables, any whitespace-free word) and where it is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ident {
    /// The text.
    pub name: String,
    /// Where it is written.
    pub span: Span,
}

/// A number expression, already evaluated (possibly to an infinity or NaN).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Number {
    /// The value of the expression.
    pub value: f64,
    /// Where the expression is written.
    pub span: Span,
}

/// A whole spec: one controller.
#[derive(Debug, Clone, PartialEq)]
pub struct Controller {
    /// The controller's name.
    pub name: Ident,
    /// Its items, in source order.
    pub items: Vec<Item>,
}

/// One item of a controller body.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    /// `name = value;`
    Setting(Setting),
    /// `input …` or `output …`
    Variable(VariableDecl),
    /// `rules (a, b) -> (c, …) { … }`
    Table(Table),
    /// `rules { if … ; … }`
    List(RuleList),
}

/// `name = value;`
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    /// The setting's name.
    pub name: Ident,
    /// Its value.
    pub value: SettingValue,
}

/// The right-hand side of a setting.
#[derive(Debug, Clone, PartialEq)]
pub enum SettingValue {
    /// A keyword (`min`, `km`, …).
    Ident(Ident),
    /// A number expression.
    Number(Number),
}

/// Input or output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarKind {
    /// `input`
    Input,
    /// `output`
    Output,
}

/// `input name [lo, hi] unit default x { terms }`
#[derive(Debug, Clone, PartialEq)]
pub struct VariableDecl {
    /// Input or output.
    pub kind: VarKind,
    /// The variable's name.
    pub name: Ident,
    /// Lower end of the universe.
    pub lo: Number,
    /// Upper end of the universe.
    pub hi: Number,
    /// The whole `[lo, hi]`.
    pub universe_span: Span,
    /// The unit annotation (`m/s`).
    pub unit: Option<Ident>,
    /// `default x`: the keyword's span and the value.
    pub default: Option<(Span, Number)>,
    /// The terms, in order.
    pub terms: Vec<TermDecl>,
}

/// `Name = upper [lower lower_mf];`
#[derive(Debug, Clone, PartialEq)]
pub struct TermDecl {
    /// The term's name.
    pub name: Ident,
    /// The upper MF (or an IT2 constructor).
    pub upper: MfCall,
    /// `lower …`: the keyword's span and the lower MF.
    pub lower: Option<(Span, MfCall)>,
    /// The MF text as written, whitespace runs collapsed to one space.
    pub source: String,
}

/// `func(args) [height h]`
#[derive(Debug, Clone, PartialEq)]
pub struct MfCall {
    /// The function name (`tri`, `trap`, `gauss`, …).
    pub func: Ident,
    /// The number arguments.
    pub args: Vec<Number>,
    /// The `(x, y)` point arguments (`discrete`), in order; number and point
    /// arguments are kept apart, validation refuses a call that mixes them.
    pub points: Vec<Point>,
    /// The span of `(args)`, parentheses included.
    pub args_span: Span,
    /// `height h`: the keyword's span and the value.
    pub height: Option<(Span, Number)>,
}

/// `(x, y)`: a point argument.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// The abscissa.
    pub x: Number,
    /// The ordinate.
    pub y: Number,
    /// The whole `(x, y)`, parentheses included.
    pub span: Span,
}

/// `rules { … }`
#[derive(Debug, Clone, PartialEq)]
pub struct RuleList {
    /// The rules, in order.
    pub rules: Vec<ListRule>,
}

/// `var is [hedges] term`
#[derive(Debug, Clone, PartialEq)]
pub struct Clause {
    /// The variable.
    pub var: Ident,
    /// The hedges (and `not`) between `is` and the term, as written (not
    /// checked; empty in consequents).
    pub hedges: Vec<Ident>,
    /// The term.
    pub term: Ident,
}

/// The condition of a list rule: clauses joined by `and` / `or`, grouped
/// by parentheses (`and` binds tighter).
#[derive(Debug, Clone, PartialEq)]
pub enum Condition {
    /// `var is [hedges] term`
    Is(Clause),
    /// `a and b`
    And(Box<Condition>, Box<Condition>),
    /// `a or b`
    Or(Box<Condition>, Box<Condition>),
}

impl Condition {
    /// The clauses, left to right.
    pub fn clauses(&self) -> Vec<&Clause> {
        let mut out = Vec::new();
        let mut stack = vec![self];
        while let Some(c) = stack.pop() {
            match c {
                Condition::Is(clause) => out.push(clause),
                Condition::And(a, b) | Condition::Or(a, b) => {
                    stack.push(b);
                    stack.push(a);
                }
            }
        }
        out
    }
}

/// `if … then … [weight w];`
#[derive(Debug, Clone, PartialEq)]
pub struct ListRule {
    /// The condition between `if` and `then`.
    pub condition: Condition,
    /// The consequent clauses, in order.
    pub consequents: Vec<Clause>,
    /// `weight w`.
    pub weight: Option<Number>,
    /// The `if` keyword (where the rule starts).
    pub span: Span,
}

/// A rule table `rules (in1, in2) -> (out, …) { header; rows }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The `rules` keyword.
    pub keyword: Span,
    /// The input names.
    pub inputs: Vec<Ident>,
    /// The span of the input names.
    pub inputs_span: Span,
    /// The output names.
    pub outputs: Vec<Ident>,
    /// The column headers (the first non-empty line), if any.
    pub header: Vec<Ident>,
    /// The rows after the header.
    pub rows: Vec<Row>,
    /// The closing brace of the table.
    pub close: Span,
}

/// One table row: its label and its cells (whitespace-separated words).
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The first word: a term of the first input.
    pub label: Ident,
    /// The remaining words.
    pub cells: Vec<Ident>,
}
