//! `- define: NAME` items: a material (a mapping) or a transform (a list) that later items
//! name, optionally `extend`ing an earlier define (a material's keys override the one it
//! extends; a transform list is applied after the one it extends).
//!
//! Every define is resolved once, on first use or at the end, so errors in unused defines
//! are reported too. `extend` chains and transform lists that name each other are followed
//! with cycle detection; a define must stand above every item that names it, as in the
//! book's files, where a define is read when the parser reaches it.

use super::material::{self, MaterialKeys};
use super::transform;
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Node, Value};
use crate::source::SourceFile;
use crate::suggest;
use glint_core::math::Transform;

/// A define's value, resolved.
#[derive(Clone, Debug, PartialEq)]
pub enum Resolved {
    Material(MaterialKeys),
    Transform(Transform),
}

impl Resolved {
    fn kind(&self) -> &'static str {
        match self {
            Resolved::Material(_) => "a material",
            Resolved::Transform(_) => "a transform",
        }
    }
}

/// How a define is named where it is used, for the message of a cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reference {
    Extend,
    Use,
}

#[derive(Clone, Debug)]
enum State {
    Unresolved,
    InProgress,
    Done(Box<Resolved>),
    Failed,
}

#[derive(Clone, Debug)]
struct Define<'doc> {
    name: String,
    name_span: Span,
    extend: Option<(String, Span)>,
    /// `None` when missing (already reported).
    value: Option<&'doc Node>,
}

/// The file's defines, by name.
pub struct Defines<'doc> {
    source: &'doc SourceFile,
    items: Vec<Define<'doc>>,
    state: Vec<State>,
    /// The defines being resolved, outermost first: the chain a cycle is reported with.
    stack: Vec<usize>,
}

impl<'doc> Defines<'doc> {
    pub fn new(source: &'doc SourceFile) -> Self {
        Self { source, items: Vec::new(), state: Vec::new(), stack: Vec::new() }
    }

    /// Records a define; a second define of one name is an error.
    pub fn add(
        &mut self,
        name: &str,
        name_span: Span,
        extend: Option<(String, Span)>,
        value: Option<&'doc Node>,
        diagnostics: &mut Diagnostics,
    ) {
        if let Some(first) = self.items.iter().find(|define| define.name == name) {
            let line = self.line(first.name_span.start);
            diagnostics
                .error(name_span, format!("`{name}` is defined twice"))
                .set_label(format!("first defined on line {line}"))
                .set_help("give this define a name of its own");
            return;
        }
        self.items.push(Define { name: name.to_string(), name_span, extend, value });
        self.state.push(State::Unresolved);
    }

    /// Resolves every define, reporting the errors of those nothing uses.
    pub fn resolve_all(&mut self, diagnostics: &mut Diagnostics) {
        for index in 0..self.items.len() {
            let _ = self.resolve(index, None, diagnostics);
        }
    }

    /// The material define `name`, used at `span`: its index (for its name) and its keys.
    pub fn material(
        &mut self,
        name: &str,
        span: &Span,
        diagnostics: &mut Diagnostics,
    ) -> Option<(usize, MaterialKeys)> {
        let index = self.find(name, span, "a material", diagnostics)?;
        match self.used(index, span, Reference::Use, diagnostics)? {
            Resolved::Material(keys) => Some((index, keys)),
            other => {
                wrong_kind(name, span, &other, "a material", diagnostics);
                None
            }
        }
    }

    /// The transform define `name`, used at `span`.
    pub fn transform(&mut self, name: &str, span: &Span, diagnostics: &mut Diagnostics) -> Option<Transform> {
        let index = self.find(name, span, "a transform", diagnostics)?;
        match self.used(index, span, Reference::Use, diagnostics)? {
            Resolved::Transform(transform) => Some(transform),
            other => {
                wrong_kind(name, span, &other, "a transform", diagnostics);
                None
            }
        }
    }

    pub fn name(&self, index: usize) -> &str {
        &self.items[index].name
    }

    /// Where define `index` names itself.
    pub fn name_span(&self, index: usize) -> Span {
        self.items[index].name_span.clone()
    }

    fn line(&self, offset: usize) -> usize {
        self.source.line_column(offset).line
    }

    /// The index of `name`, or an error with the closest name.
    fn find(&self, name: &str, span: &Span, wanted: &str, diagnostics: &mut Diagnostics) -> Option<usize> {
        if let Some(index) = self.items.iter().position(|define| define.name == name) {
            return Some(index);
        }
        let names: Vec<&str> = self.items.iter().map(|define| define.name.as_str()).collect();
        let help = match suggest::closest(name, names.iter().copied()) {
            Some(best) => format!("did you mean `{best}`?"),
            None if names.is_empty() => {
                format!("the file has no defines: add `- define: {name}` with its `value` above")
            }
            None => format!("the file defines {}", suggest::quoted_list(&names)),
        };
        diagnostics
            .error(span.clone(), format!("unknown define `{name}`"))
            .set_label(format!("expected the name of {wanted} define"))
            .set_help(help);
        None
    }

    /// Resolves define `index` for a use at `span`, which must come after the define.
    fn used(
        &mut self,
        index: usize,
        span: &Span,
        reference: Reference,
        diagnostics: &mut Diagnostics,
    ) -> Option<Resolved> {
        let resolved = self.resolve(index, Some((span, reference)), diagnostics)?;
        let define = &self.items[index];
        if define.name_span.start > span.start {
            let line = self.line(define.name_span.start);
            diagnostics
                .error(span.clone(), format!("`{}` is used before it is defined", define.name))
                .set_label(format!("defined below, on line {line}"))
                .set_help(format!("move `- define: {}` above its first use", define.name));
            return None;
        }
        Some(resolved)
    }

    fn resolve(
        &mut self,
        index: usize,
        reference: Option<(&Span, Reference)>,
        diagnostics: &mut Diagnostics,
    ) -> Option<Resolved> {
        match &self.state[index] {
            State::Done(resolved) => return Some(resolved.as_ref().clone()),
            State::Failed => return None,
            State::InProgress => {
                if let Some((span, reference)) = reference {
                    self.report_cycle(index, span, reference, diagnostics);
                }
                return None;
            }
            State::Unresolved => {}
        }
        self.state[index] = State::InProgress;
        self.stack.push(index);
        let resolved = self.evaluate(index, diagnostics);
        self.stack.pop();
        self.state[index] = resolved.clone().map_or(State::Failed, |resolved| State::Done(Box::new(resolved)));
        resolved
    }

    fn report_cycle(&self, index: usize, span: &Span, reference: Reference, diagnostics: &mut Diagnostics) {
        let start = self.stack.iter().position(|open| *open == index).unwrap_or(0);
        let last = self.stack.last().copied().unwrap_or(index);
        let (from, to) = (&self.items[last].name, &self.items[index].name);
        let verb = match reference {
            Reference::Extend => "extends",
            Reference::Use => "uses",
        };
        let message = if last == index {
            format!("`{from}` {verb} itself")
        } else {
            // From the define that closes the cycle, round to it again.
            let round = [last].into_iter().chain(self.stack[start..self.stack.len() - 1].iter().copied()).chain([last]);
            let chain: Vec<&str> = round.map(|open| self.items[open].name.as_str()).collect();
            format!("`{from}` {verb} `{to}`, which leads back to `{from}`: {}", chain.join(" -> "))
        };
        diagnostics
            .error(span.clone(), message)
            .set_help("a define can build only on the defines above it, and never on itself");
    }

    /// A define's value on top of what it extends.
    fn evaluate(&mut self, index: usize, diagnostics: &mut Diagnostics) -> Option<Resolved> {
        let define = self.items[index].clone();
        let base = define.extend.as_ref().map(|(name, span)| {
            let target = self.find(name, span, "a", diagnostics)?;
            self.used(target, span, Reference::Extend, diagnostics)
        });
        let context = format!("define `{}`", define.name);
        let own = match define.value.map(|node| (node, &node.value)) {
            None => None,
            Some((node, Value::Table(_))) => {
                material::decode_keys(node, &context, self, diagnostics).map(Resolved::Material)
            }
            Some((node, Value::Array(_))) => transform::decode(node, self, diagnostics).map(Resolved::Transform),
            Some((node, other)) => {
                diagnostics
                    .error(
                        node.span.clone(),
                        format!("the value of {context} must be a mapping or a list, not {}", other.kind()),
                    )
                    .set_help(
                        "a material define's value is a mapping of material keys, a transform define's a list of steps",
                    );
                None
            }
        };
        match (base, own?) {
            (None, own) => Some(own),
            (Some(None), _) => None,
            (Some(Some(Resolved::Material(base))), Resolved::Material(keys)) => {
                Some(Resolved::Material(keys.over(&base)))
            }
            (Some(Some(Resolved::Transform(base))), Resolved::Transform(steps)) => {
                Some(Resolved::Transform(base.then(&steps)))
            }
            (Some(Some(base)), own) => {
                let (name, span) = define.extend.as_ref()?;
                diagnostics
                    .error(
                        span.clone(),
                        format!("`{}` is {} and cannot extend `{name}`, {}", define.name, own.kind(), base.kind()),
                    )
                    .set_help("a material extends a material, a transform a transform");
                None
            }
        }
    }
}

fn wrong_kind(name: &str, span: &Span, found: &Resolved, wanted: &str, diagnostics: &mut Diagnostics) {
    diagnostics
        .error(span.clone(), format!("`{name}` is {}, not {wanted}", found.kind()))
        .set_label(format!("expected {wanted}"));
}
