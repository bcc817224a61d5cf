//! Name suggestions ("did you mean …?") by edit distance.

/// The edit distance between two strings, in characters: insertions,
/// deletions, substitutions and transpositions of adjacent characters
/// (`adn` → `and`) each count 1 (optimal string alignment distance).
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    // Three rows: i − 2, i − 1, i.
    let mut before: Vec<usize> = vec![0; b.len() + 1];
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, &ca) in a.iter().enumerate() {
        cur[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            let mut d = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
            if i > 0 && j > 0 && ca == b[j - 1] && a[i - 1] == cb {
                d = d.min(before[j - 1] + 1);
            }
            cur[j + 1] = d;
        }
        std::mem::swap(&mut before, &mut prev);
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
        assert_eq!(edit_distance("adn", "and"), 1);
        assert_eq!(edit_distance("vrey", "very"), 1);
        assert_eq!(edit_distance("ca", "abc"), 3);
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
