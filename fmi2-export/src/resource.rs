//! `fmuResourceLocation`: a URI in FMI 2.0 (a path only from FMI 3.0 on). Every form seen in
//! the field is accepted: `file:///abs`, `file:/abs`, `file://localhost/abs`, a trailing slash
//! or none, percent escapes, NULL and the empty string (no resources).

use std::path::PathBuf;

/// The resources folder named by the URI, `None` when no location was given.
pub fn parse_resource_location(uri: Option<&str>) -> Result<Option<PathBuf>, String> {
    let Some(uri) = uri.map(str::trim).filter(|u| !u.is_empty()) else {
        return Ok(None);
    };
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("{uri:?} is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // file://<authority>/path: only an empty authority or localhost names this machine.
        let slash = after.find('/').unwrap_or(after.len());
        let (authority, p) = after.split_at(slash);
        if !authority.is_empty() && !authority.eq_ignore_ascii_case("localhost") {
            return Err(format!("{uri:?} names another host ({authority})"));
        }
        p
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("{uri:?} does not hold an absolute path"));
    }
    let decoded =
        percent_decode(path).ok_or_else(|| format!("{uri:?} has a bad percent escape"))?;
    let trimmed = if decoded.len() > 1 {
        decoded.trim_end_matches('/').to_string()
    } else {
        decoded
    };
    Ok(Some(PathBuf::from(trimmed)))
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_uri_form_of_the_field_is_accepted() {
        let want = Some(PathBuf::from("/tmp/my fmu/resources"));
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:///tmp/my%20fmu/resources/",
            "file:/tmp/my%20fmu/resources",
            "file:/tmp/my fmu/resources/",
            "file://localhost/tmp/my%20fmu/resources",
        ] {
            assert_eq!(parse_resource_location(Some(uri)).unwrap(), want, "{uri}");
        }
        assert_eq!(parse_resource_location(None).unwrap(), None);
        assert_eq!(parse_resource_location(Some("")).unwrap(), None);
        assert!(parse_resource_location(Some("http://x/y")).is_err());
        assert!(parse_resource_location(Some("file://server/share")).is_err());
        assert!(parse_resource_location(Some("file:///bad%zz")).is_err());
    }
}
