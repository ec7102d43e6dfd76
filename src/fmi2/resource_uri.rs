//! fmuResourceLocation, the URI a host passes to fmi2Instantiate, decoded into a directory.
//! Separate from `instance.rs` because it is plain text handling with its own rules (the forms
//! hosts actually send, percent-encoding) and tests, and needs nothing of the instance.

use std::path::PathBuf;

fn percent_decode(s: &str) -> Result<String, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s.get(i + 1..i + 3).ok_or_else(|| format!("truncated percent escape in \"{s}\""))?;
            let v = u8::from_str_radix(hex, 16).map_err(|_| format!("bad percent escape %{hex} in \"{s}\""))?;
            if v == 0 {
                return Err(format!("percent escape %00 (a NUL byte) in \"{s}\": no file name holds one"));
            }
            out.push(v);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("resource location \"{s}\" is not UTF-8 after percent-decoding"))
}

/// fmuResourceLocation as a directory. Accepts `file:///abs`, `file:/abs`,
/// `file://localhost/abs`, the sloppy `file:////abs`, a trailing slash and percent-encoding.
pub fn parse_resource_location(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
        .ok_or_else(|| format!("resource location \"{uri}\" is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // Authority form: empty or localhost, then an absolute path.
        let (authority, path) = match after.find('/') {
            Some(k) => (&after[..k], &after[k..]),
            None => (after, ""),
        };
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location \"{uri}\" names host \"{authority}\"; only local files are supported"
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location \"{uri}\" has no absolute path"));
    }
    let mut p = percent_decode(path)?;
    while p.starts_with("//") {
        p.remove(0);
    }
    while p.len() > 1 && p.ends_with('/') {
        p.pop();
    }
    Ok(PathBuf::from(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations() {
        for (uri, want) in [
            ("file:///tmp/a/resources", "/tmp/a/resources"),
            ("file:///tmp/a/resources/", "/tmp/a/resources"),
            ("file:/tmp/a/resources", "/tmp/a/resources"),
            ("file://localhost/tmp/a/resources", "/tmp/a/resources"),
            ("file:////tmp/a/resources", "/tmp/a/resources"),
            ("file:///tmp/my%20fmu/res%25ources", "/tmp/my fmu/res%ources"),
        ] {
            assert_eq!(parse_resource_location(uri).unwrap(), PathBuf::from(want), "{uri}");
        }
        for bad in [
            "http://x/y",
            "file://server/share",
            "file:relative",
            "file:///a%zz",
            "/tmp/x",
            "file:///tmp/a%00b/resources",
        ] {
            assert!(parse_resource_location(bad).is_err(), "{bad}");
        }
    }
}
