//! The types the parameter table (`table.rs`) is written in: a row per parameter, or per kind of
//! parameter repeated over legs, links or swings, with its name and description as templates
//! and its access as plain functions. Kept apart from the table so that the table and the
//! lookups that expand it (`fields.rs`) both read these types and neither reads the other's
//! file back.

use super::Params;
use super::ranges::Range;

/// Where a row is expanded: the leg, link and swing (0-based) of the repetitions around it,
/// `None` outside one. Accessors of rows inside a repetition read its index.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct At {
    pub leg: Option<usize>,
    pub link: Option<usize>,
    pub swing: Option<usize>,
    /// The drive (joint index of a leg, 0-based) of a row inside [`Entry::EachDrive`].
    pub drive: Option<usize>,
}

impl At {
    /// The leg of a row inside [`Entry::EachLeg`]; a panic here is a table written wrong, which
    /// every test that reads all fields catches.
    pub fn leg(self) -> usize {
        self.leg.expect("a per-leg row outside Entry::EachLeg")
    }
    pub fn link(self) -> usize {
        self.link.expect("a per-link row outside Entry::EachLink")
    }
    pub fn swing(self) -> usize {
        self.swing.expect("a per-swing row outside Entry::EachSwing")
    }
    pub fn drive(self) -> usize {
        self.drive.expect("a per-drive row outside Entry::EachDrive")
    }
}

/// How a parameter is read and written, with what a setter checks. A Real's one accessor
/// serves both directions (reading goes through a copy), so it cannot name two places.
#[derive(Clone, Copy)]
pub(super) enum Access {
    Real {
        range: Range,
        at: fn(&mut Params, At) -> &mut f64,
    },
    Bool(fn(&mut Params) -> &mut bool),
    Int {
        min: i64,
        max: i64,
        get: fn(&Params, At) -> i64,
        set: fn(&mut Params, At, i64),
    },
    /// A named enum, as the index into `names` ([`super::LAW_CHOICES`] and the like).
    Choice {
        names: &'static [&'static str],
        get: fn(&Params) -> usize,
        set: fn(&mut Params, usize),
    },
}

/// One row: `name` and `description` are templates, filled in where the row is expanded:
/// `{i}`, `{j}`, `{k}` the 1-based leg, link and swing, `{leg}` and `{link}` their names, `{d}`
/// and `{joint}` the 1-based joint of a drive and its name,
/// `{body}` and `{what}` the body a mass row is inside (`platform` or `leg[i].link[j]`, and in
/// words).
pub(super) struct Row {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// A change between communication points makes physical sense (contact law, gravity).
    pub tunable: bool,
    pub access: Access,
}

/// The table's structure: rows in order, and the repetitions that give the indices.
pub(super) enum Entry {
    Rows(&'static [Row]),
    EachLeg(&'static [Entry]),
    EachLink(&'static [Entry]),
    EachSwing(&'static [Entry]),
    /// Once per drive, [`super::DRIVES`] of them.
    EachDrive(&'static [Entry]),
}

pub(super) const TUNABLE: bool = true;
pub(super) const FIXED: bool = false;

pub(super) const fn real(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    tunable: bool,
    range: Range,
    at: fn(&mut Params, At) -> &mut f64,
) -> Row {
    Row { name, unit, description, tunable, access: Access::Real { range, at } }
}

pub(super) const fn boolean(
    name: &'static str,
    description: &'static str,
    tunable: bool,
    at: fn(&mut Params) -> &mut bool,
) -> Row {
    Row { name, unit: "", description, tunable, access: Access::Bool(at) }
}

pub(super) const fn int(
    name: &'static str,
    description: &'static str,
    (min, max): (i64, i64),
    get: fn(&Params, At) -> i64,
    set: fn(&mut Params, At, i64),
) -> Row {
    Row { name, unit: "", description, tunable: FIXED, access: Access::Int { min, max, get, set } }
}

/// `description` gets the names and their indices appended when the row is expanded.
pub(super) const fn choice(
    name: &'static str,
    description: &'static str,
    names: &'static [&'static str],
    get: fn(&Params) -> usize,
    set: fn(&mut Params, usize),
) -> Row {
    Row { name, unit: "", description, tunable: FIXED, access: Access::Choice { names, get, set } }
}
