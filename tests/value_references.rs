//! The committed value references (`src/fmi2/value_references.txt`) grow only at their end:
//! numbers once given never change, so a study spec, a host's connection table or a script
//! with numbers keeps working across releases (issue 31, item 2). The numbering of the FMI 3.0
//! issue is frozen here by its count and checksum; a later list must start with exactly those
//! lines, and every line after them must take a larger number than any before.

use triwheel::fmu::value_references::{LIST, parse};
use triwheel::fmu::variables::{Table, fnv1a_64};

/// The lines of the first numbering (FMI 3.0 issue): how many, and the FNV-1a 64 of their text
/// as `"<vr> <name>\n"` each.
const FROZEN_COUNT: usize = 303;
const FROZEN_FNV: u64 = 7452599764822987380;

fn canonical(entries: &[triwheel::fmu::value_references::Entry]) -> String {
    entries.iter().map(|e| format!("{} {}{}\n", e.vr, e.name, if e.retired { " retired" } else { "" })).collect()
}

#[test]
fn the_list_keeps_the_first_numbering_and_grows_at_its_end() {
    let entries = parse(LIST).unwrap();
    assert!(entries.len() >= FROZEN_COUNT, "the list lost lines: {} < {FROZEN_COUNT}", entries.len());
    let frozen = canonical(&entries[..FROZEN_COUNT]);
    assert_eq!(
        fnv1a_64(frozen.as_bytes()),
        FROZEN_FNV,
        "a number of the first {FROZEN_COUNT} lines changed (a retired mark is the only change allowed there, and needs this checksum updated with a reason)"
    );
    for w in entries.windows(2) {
        assert!(
            w[1].vr > w[0].vr,
            "value reference {} ({}) after {} ({}): new lines go at the end with the next free number",
            w[1].vr,
            w[1].name,
            w[0].vr,
            w[0].name
        );
    }
    let mut names = std::collections::HashSet::new();
    for e in &entries {
        assert!(names.insert(e.name.as_str()), "{} is listed twice", e.name);
    }
}

/// Every listed (not retired) name is a variable of the table, and every variable is listed.
#[test]
fn the_list_and_the_table_name_the_same_variables() {
    let t = Table::new();
    assert!(
        t.unlisted.is_empty(),
        "add to value_references.txt (UPDATE_GOLDEN=1 cargo test --release --test golden_files): {:?}",
        t.unlisted
    );
    for e in parse(LIST).unwrap().iter().filter(|e| !e.retired) {
        let v = t
            .variable(e.vr)
            .unwrap_or_else(|| panic!("{} ({}) is no variable of the table; mark it retired", e.name, e.vr));
        assert_eq!(v.name, e.name);
    }
}

/// The parser refuses what a hand edit can get wrong, naming the line.
#[test]
fn malformed_lines_are_refused_with_their_line() {
    assert!(parse("0 time\nx y\n").unwrap_err().contains("line 2"));
    assert!(parse("0\n").unwrap_err().contains("line 1"));
    assert!(parse("0 time old\n").unwrap_err().contains("\"old\""));
    assert!(parse("# c\n\n3 a retired\n").unwrap()[0].retired);
}
