//! Resolving material names: `[materials]` of the file first, then the ready materials;
//! `extends` chains followed with cycle detection. Each name an object uses is listed once
//! in the scene description's materials.

use crate::description::NamedMaterial;
use crate::diagnostic::{Diagnostics, Span};
use crate::schema::{MaterialBase, MaterialDefinition, MaterialDto};
use crate::suggest;
use glint_core::material::{Material, ReadyMaterial};
use std::collections::HashMap;

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Unresolved,
    InProgress,
    Failed,
}

/// The file's materials, resolved on demand and listed in the description once each.
pub struct Materials<'dto> {
    definitions: &'dto [MaterialDefinition],
    resolved: Vec<Option<Material>>,
    state: Vec<State>,
    /// Where each name used so far is in the description's list.
    listed: HashMap<String, usize>,
}

impl<'dto> Materials<'dto> {
    pub fn new(definitions: &'dto [MaterialDefinition]) -> Self {
        Self {
            definitions,
            resolved: vec![None; definitions.len()],
            state: vec![State::Unresolved; definitions.len()],
            listed: HashMap::new(),
        }
    }

    /// Resolves every definition, so errors in unused materials are reported too.
    pub fn resolve_all(&mut self, diagnostics: &mut Diagnostics) {
        for index in 0..self.definitions.len() {
            let _ = self.definition(index, diagnostics);
        }
    }

    /// The index in `list` of the material `name`, listing it on first use.
    pub fn index_of(
        &mut self,
        name: &str,
        span: &Span,
        list: &mut Vec<NamedMaterial>,
        diagnostics: &mut Diagnostics,
    ) -> Option<usize> {
        if let Some(index) = self.listed.get(name) {
            return Some(*index);
        }
        let (material, place) = match self.definitions.iter().position(|definition| definition.name == name) {
            Some(index) => {
                let place = diagnostics.place(self.definitions[index].name_span.clone());
                (self.definition(index, diagnostics)?, Some(place))
            }
            None => match ReadyMaterial::from_name(name) {
                Some(ready) => (ready.material(), None),
                None => {
                    self.unknown(name, span, diagnostics);
                    return None;
                }
            },
        };
        list.push(NamedMaterial::new(name, material, place));
        self.listed.insert(name.to_string(), list.len() - 1);
        Some(list.len() - 1)
    }

    /// An inline material: its base resolved, its keys applied.
    pub fn inline(&mut self, dto: &MaterialDto, diagnostics: &mut Diagnostics) -> Option<Material> {
        let base = self.base(&dto.base, diagnostics)?;
        Some(dto.apply(base))
    }

    fn definition(&mut self, index: usize, diagnostics: &mut Diagnostics) -> Option<Material> {
        if let Some(material) = &self.resolved[index] {
            return Some(material.clone());
        }
        match self.state[index] {
            State::Failed => return None,
            State::InProgress => {
                let name = &self.definitions[index].name;
                let span = match &self.definitions[index].material.base {
                    MaterialBase::Extends { span, .. } => span.clone(),
                    _ => self.definitions[index].name_span.clone(),
                };
                diagnostics
                    .error(span, format!("material `{name}` extends itself"))
                    .set_help(format!("follow the `extends` chain from `{name}`: it comes back to `{name}`"));
                self.state[index] = State::Failed;
                return None;
            }
            State::Unresolved => {}
        }
        self.state[index] = State::InProgress;
        let definitions = self.definitions;
        let dto = &definitions[index].material;
        let material = self.base(&dto.base, diagnostics).map(|base| dto.apply(base));
        match &material {
            Some(material) => self.resolved[index] = Some(material.clone()),
            None => self.state[index] = State::Failed,
        }
        material
    }

    fn base(&mut self, base: &MaterialBase, diagnostics: &mut Diagnostics) -> Option<Material> {
        match base {
            MaterialBase::Default => Some(Material::default()),
            MaterialBase::Preset(ready) => Some(ready.material()),
            MaterialBase::Extends { name, span } => {
                match self.definitions.iter().position(|definition| &definition.name == name) {
                    Some(index) => self.definition(index, diagnostics),
                    None => {
                        let names: Vec<&str> = self.definitions.iter().map(|d| d.name.as_str()).collect();
                        let error = diagnostics
                            .error(span.clone(), format!("`extends` names `{name}`, which is not in [materials]"));
                        match suggest::closest(name, names.iter().copied()) {
                            Some(best) => error.set_help(format!("did you mean `{best}`?")),
                            None if ReadyMaterial::from_name(name).is_some() => {
                                error.set_help(format!("`{name}` is a ready material: write preset = \"{name}\""))
                            }
                            None => error,
                        };
                        None
                    }
                }
            }
        }
    }

    fn unknown(&self, name: &str, span: &Span, diagnostics: &mut Diagnostics) {
        let mut names: Vec<&str> = self.definitions.iter().map(|definition| definition.name.as_str()).collect();
        names.extend(ReadyMaterial::ALL.iter().map(|ready| ready.name()));
        let error = diagnostics
            .error(span.clone(), format!("unknown material `{name}`"))
            .set_label("not in [materials] and not a ready material");
        if let Some(best) = suggest::closest(name, names.iter().copied()) {
            error.set_help(format!("did you mean `{best}`?"));
        } else {
            error.set_help(format!(
                "the ready materials are {}",
                suggest::quoted_list(&names[self.definitions.len()..])
            ));
        }
    }
}
