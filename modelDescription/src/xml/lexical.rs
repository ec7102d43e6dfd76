//! The `xs:double` and `xs:list` spellings of the XML attributes: shortest round-trip doubles
//! with the XSD's `INF`/`NaN`, and the whitespace-separated `dependencies` and
//! `dependenciesKind` lists, as serde wrapper types the mirror's fields are declared with.
//! Separate from the mirror because they are lexical rules of XML Schema, not of FMI's layout.

use std::fmt::Write as _;

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize};

use crate::DependencyKind;

/// Shortest text that parses back to the same `f64`, in a form `xs:double`
/// accepts. Rust's `{}` never uses an exponent (1e-300 would become 300
/// zeros), so very small and very large magnitudes use `{:e}`; both are
/// shortest-round-trip. Non-finite values use the XSD spellings.
pub(crate) fn format_double(v: f64) -> String {
    if v.is_nan() {
        "NaN".to_owned()
    } else if v.is_infinite() {
        if v > 0.0 { "INF" } else { "-INF" }.to_owned()
    } else {
        let a = v.abs();
        if a == 0.0 || (1e-5..1e16).contains(&a) { format!("{v}") } else { format!("{v:e}") }
    }
}

/// Accepts the `xs:double` lexical space (including `INF`, `-INF`, `NaN`,
/// surrounding whitespace, `E` exponents).
pub(crate) fn parse_double(s: &str) -> Option<f64> {
    match s.trim() {
        "INF" | "+INF" => Some(f64::INFINITY),
        "-INF" => Some(f64::NEG_INFINITY),
        "NaN" => Some(f64::NAN),
        t => t.parse().ok(),
    }
}

/// `f64` attribute in `xs:double` spelling.
#[derive(Debug, Clone, Copy)]
pub(super) struct Double(pub(super) f64);

impl Serialize for Double {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&format_double(self.0))
    }
}

impl<'de> Deserialize<'de> for Double {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        parse_double(&s).map(Double).ok_or_else(|| D::Error::custom(format!("\"{s}\" is not an xs:double")))
    }
}

pub(super) fn double(v: Option<f64>) -> Option<Double> {
    v.map(Double)
}

pub(super) fn undouble(v: Option<Double>) -> Option<f64> {
    v.map(|d| d.0)
}

/// `dependencies`: whitespace-separated 1-based indices; an empty list is
/// meaningful (depends on nothing) and is written as `""`.
#[derive(Debug, Clone)]
pub(super) struct IndexList(pub(super) Vec<usize>);

impl Serialize for IndexList {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut text = String::new();
        for (i, index) in self.0.iter().enumerate() {
            if i > 0 {
                text.push(' ');
            }
            write!(text, "{index}").expect("writing to a String cannot fail");
        }
        s.serialize_str(&text)
    }
}

impl<'de> Deserialize<'de> for IndexList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.split_whitespace()
            .map(|item| {
                item.parse().map_err(|_| D::Error::custom(format!("\"{item}\" in dependencies is not an index")))
            })
            .collect::<Result<_, _>>()
            .map(IndexList)
    }
}

/// `dependenciesKind`: whitespace-separated kind names.
#[derive(Debug, Clone)]
pub(super) struct KindList(pub(super) Vec<DependencyKind>);

pub(crate) fn kind_name(k: DependencyKind) -> &'static str {
    match k {
        DependencyKind::Dependent => "dependent",
        DependencyKind::Constant => "constant",
        DependencyKind::Fixed => "fixed",
        DependencyKind::Tunable => "tunable",
        DependencyKind::Discrete => "discrete",
    }
}

impl Serialize for KindList {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let names: Vec<&str> = self.0.iter().map(|&k| kind_name(k)).collect();
        s.serialize_str(&names.join(" "))
    }
}

impl<'de> Deserialize<'de> for KindList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.split_whitespace()
            .map(|item| match item {
                "dependent" => Ok(DependencyKind::Dependent),
                "constant" => Ok(DependencyKind::Constant),
                "fixed" => Ok(DependencyKind::Fixed),
                "tunable" => Ok(DependencyKind::Tunable),
                "discrete" => Ok(DependencyKind::Discrete),
                other => Err(D::Error::custom(format!("\"{other}\" is not a dependenciesKind"))),
            })
            .collect::<Result<_, _>>()
            .map(KindList)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_use_exponent_only_for_extreme_magnitudes() {
        assert_eq!(format_double(0.1), "0.1");
        assert_eq!(format_double(1.0), "1");
        assert_eq!(format_double(-0.0), "-0");
        assert_eq!(format_double(1e-12), "1e-12");
        assert_eq!(format_double(1e-300), "1e-300");
        assert_eq!(format_double(2.5e20), "2.5e20");
        assert_eq!(format_double(0.00001), "0.00001");
        assert_eq!(format_double(f64::INFINITY), "INF");
        assert_eq!(format_double(f64::NEG_INFINITY), "-INF");
        assert_eq!(format_double(f64::NAN), "NaN");
    }

    #[test]
    fn doubles_parse_xsd_spellings() {
        assert_eq!(parse_double(" 1.5E3 "), Some(1500.0));
        assert_eq!(parse_double("-INF"), Some(f64::NEG_INFINITY));
        assert!(parse_double("NaN").is_some_and(f64::is_nan));
        assert_eq!(parse_double("1,5"), None);
    }
}
