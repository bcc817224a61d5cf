//! Name suggestions ("did you mean …?") by edit distance.

/// The Levenshtein distance between two strings, in characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        cur[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

/// The candidate closest to `name`, if it is close enough: the same name up
/// to case, or (for names of 2 characters or more) within `max(1, len / 3)`
/// edits. Ties go to the first candidate.
pub fn closest<'c>(name: &str, candidates: &[&'c str]) -> Option<&'c str> {
    let lower = name.to_lowercase();
    if let Some(c) = candidates.iter().find(|c| c.to_lowercase() == lower) {
        return Some(c);
    }
    let len = name.chars().count();
    if len < 2 {
        return None;
    }
    let limit = (len / 3).max(1);
    let mut best: Option<(usize, &'c str)> = None;
    for &c in candidates {
        let d = edit_distance(&lower, &c.to_lowercase());
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

/// The help line for an unknown name: "did you mean `M`? (terms of `v_l`:
/// Z, UM, M, F)", or just the list when nothing is close. `what` names the
/// list ("terms of `v_l`").
pub fn help(name: &str, candidates: &[&str], what: &str) -> String {
    let list = if candidates.is_empty() { "none".to_string() } else { candidates.join(", ") };
    match closest(name, candidates) {
        Some(c) => format!("did you mean `{c}`? ({what}: {list})"),
        None => format!("{what}: {list}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(edit_distance("", ""), 0);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("tri", "trap"), 2);
        assert_eq!(edit_distance("gaus", "gauss"), 1);
        assert_eq!(edit_distance("é", "e"), 1);
    }

    #[test]
    fn suggestions() {
        assert_eq!(closest("gaus", &["tri", "trap", "gauss"]), Some("gauss"));
        assert_eq!(closest("m", &["Z", "M"]), Some("M"));
        assert_eq!(closest("XY", &["Z", "UM", "M", "F"]), None);
        assert_eq!(closest("D", &["A", "B"]), None);
        assert_eq!(closest("NX", &["Z", "N", "NB"]), Some("N"));
        assert_eq!(
            help("NBB", &["NB", "N"], "terms of `t`"),
            "did you mean `NB`? (terms of `t`: NB, N)"
        );
        assert_eq!(help("Q", &[], "inputs"), "inputs: none");
    }
}
