//! "Did you mean": the known name closest to a misspelt one.

/// The candidate most similar to `name`, if any is similar enough to be a likely typo.
/// Similarity is Jaro-Winkler (Winkler 1990), which favours shared prefixes, as typos of
/// long names usually keep them.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|candidate| (strsim::jaro_winkler(name, candidate), candidate))
        .filter(|(similarity, _)| *similarity >= 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, candidate)| candidate)
}

/// "did you mean `x`?" for the closest candidate, or the list of all of them.
pub fn hint(name: &str, candidates: &[&str]) -> String {
    match closest(name, candidates.iter().copied()) {
        Some(best) => format!("did you mean `{best}`?"),
        None => format!("expected one of {}", quoted_list(candidates)),
    }
}

/// `a`, `b` or `c`
pub fn quoted_list(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|name| format!("`{name}`")).collect();
    match quoted.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_misspellings_are_found_and_far_ones_are_not() {
        let names = ["glass", "water", "diamond", "mirror"];
        assert_eq!(closest("glas", names), Some("glass"));
        assert_eq!(closest("diamnod", names), Some("diamond"));
        assert_eq!(closest("xyz", names), None);
        assert_eq!(hint("xyz", &["a", "b", "c"]), "expected one of `a`, `b` or `c`");
    }
}
