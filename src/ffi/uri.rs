//! Parsing of `fmuResourceLocation`: a `file:` URI of the FMU's `resources` directory.
//!
//! Accepted forms (RFC 8089 and the forms masters produce in practice): `file:///abs/path`,
//! `file://localhost/abs/path`, `file://` followed by an absolute path (the same as the
//! first), and `file:/abs/path`. The path is percent-decoded (`%20` → space); a trailing
//! slash is allowed. Anything else (another scheme, a remote host, a bad escape) is refused.

use std::path::PathBuf;

/// The local directory named by a `file:` URI, or `None` if it is not one.
pub fn resource_dir(uri: &str) -> Option<PathBuf> {
    let scheme = uri.get(..5)?;
    if !scheme.eq_ignore_ascii_case("file:") {
        return None;
    }
    let rest = &uri[5..];
    let path = if let Some(r) = rest.strip_prefix("//") {
        // An authority follows: empty or localhost.
        let slash = r.find('/')?;
        let host = &r[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &r[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let bytes = percent_decode(path)?;
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

fn percent_decode(s: &str) -> Option<Vec<u8>> {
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
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_usual_forms_parse() {
        for uri in [
            "file:///tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
            "file:/tmp/a%20b/resources",
            "FILE:///tmp/a b/resources",
        ] {
            assert_eq!(
                resource_dir(uri),
                Some(PathBuf::from("/tmp/a b/resources")),
                "{uri}"
            );
        }
        assert_eq!(
            resource_dir("file:///tmp/r/"),
            Some(PathBuf::from("/tmp/r/"))
        );
    }

    #[test]
    fn other_forms_are_refused() {
        for uri in [
            "",
            "http://x/y",
            "file://server/share",
            "file:relative/path",
            "file:///bad%zzescape",
            "file:///trunc%2",
        ] {
            assert_eq!(resource_dir(uri), None, "{uri}");
        }
    }
}
