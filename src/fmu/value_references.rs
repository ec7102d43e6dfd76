//! The value references of every variable, read from the committed list
//! `value_references.txt`: one number per variable, unique across base types (FMI 3.0 requires
//! it, and FMI 2.0 allows it, so both archives use the same numbers).
//!
//! The list is append-only. A number, once given, names the same variable for ever: a stored
//! study spec, a host's saved connection table or a script with numbers in it keeps working
//! across releases. A variable that is not in the list yet (just added to the parameter or
//! output table) gets the next free number after the list's largest, in table order, and is
//! reported by [`Assignment::unlisted`] so that a test fails until the list is extended
//! (`UPDATE_GOLDEN=1 cargo test --release --test golden_files` appends the lines). A variable
//! that is removed keeps its line, marked `retired`, so that its number is never reused.

use std::collections::HashMap;

/// The committed list.
pub const LIST: &str = include_str!("value_references.txt");

/// One line of the list: number, name, and whether the variable is retired.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    pub vr: u32,
    pub name: String,
    pub retired: bool,
}

/// Parses the list: `<vr> <name>` or `<vr> <name> retired` per line, `#` comments and blank
/// lines ignored. A malformed line is an error naming it.
pub fn parse(text: &str) -> Result<Vec<Entry>, String> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut words = line.split_whitespace();
        let (Some(vr), Some(name)) = (words.next(), words.next()) else {
            return Err(format!("value_references.txt line {}: expected \"<vr> <name>\", got \"{line}\"", i + 1));
        };
        let vr: u32 = vr
            .parse()
            .map_err(|_| format!("value_references.txt line {}: \"{vr}\" is not a value reference", i + 1))?;
        let retired = match words.next() {
            None => false,
            Some("retired") => true,
            Some(w) => return Err(format!("value_references.txt line {}: unexpected \"{w}\"", i + 1)),
        };
        out.push(Entry { vr, name: name.to_string(), retired });
    }
    Ok(out)
}

/// The result of giving the table's variables their numbers.
pub struct Assignment {
    /// Each variable's number, in the order of the names given.
    pub numbers: Vec<u32>,
    /// Index into the variables by value reference (`None` for a retired number).
    pub by_vr: Vec<Option<usize>>,
    /// Variables not in the committed list, with the numbers they were given.
    pub unlisted: Vec<(u32, String)>,
}

/// Gives each variable its number from the committed list (the next free ones to variables
/// the list does not have yet).
pub fn assign<'a>(names: impl Iterator<Item = &'a str>) -> Assignment {
    // The list is compiled in; that it parses, has unique numbers and names, and grows only
    // at the end is `tests/value_references.rs`'s, so a broken list cannot reach a release.
    let entries = parse(LIST).unwrap_or_default();
    let listed: HashMap<&str, u32> = entries.iter().filter(|e| !e.retired).map(|e| (e.name.as_str(), e.vr)).collect();
    let mut next = entries.iter().map(|e| e.vr + 1).max().unwrap_or(0);
    let mut unlisted = Vec::new();
    let numbers: Vec<u32> = names
        .map(|name| match listed.get(name) {
            Some(&vr) => vr,
            None => {
                next += 1;
                unlisted.push((next - 1, name.to_string()));
                next - 1
            }
        })
        .collect();
    let mut by_vr = vec![None; next as usize];
    for (i, &vr) in numbers.iter().enumerate() {
        by_vr[vr as usize] = Some(i);
    }
    Assignment { numbers, by_vr, unlisted }
}
