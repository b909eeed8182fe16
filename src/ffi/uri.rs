//! Parsing of `fmuResourceLocation`: a `file:` URI of the FMU's `resources` directory.
//!
//! Accepted forms (RFC 8089 and the forms masters produce in practice): `file:///abs/path`,
//! `file://localhost/abs/path`, `file://` followed by an absolute path (the same as the
//! first), and `file:/abs/path`. The path is percent-decoded (`%20` → space); a trailing
//! slash is allowed. Anything else (another scheme, a bad escape) is refused.
//!
//! On Windows the path after the authority starts with a drive (`file:///C:/Users/…`, also
//! `file:/C:/…` and `file://localhost/C:/…`, RFC 8089 appendix E.2) and becomes `C:/Users/…`;
//! a remote host names a UNC share (`file://server/share/…` becomes `\\server\share\…`,
//! appendix E.3); the decoded path must be UTF-8 there. Elsewhere a remote host is refused:
//! a POSIX path has no way to name one.

use std::path::PathBuf;

/// A `file:` URI taken apart: the host (empty for the local machine) and the decoded path.
#[derive(Debug, PartialEq, Eq)]
struct FileUri {
    host: String,
    path: Vec<u8>,
}

/// Splits and decodes a `file:` URI, or `None` if it is not one.
fn parse(uri: &str) -> Option<FileUri> {
    let scheme = uri.get(..5)?;
    if !scheme.eq_ignore_ascii_case("file:") {
        return None;
    }
    let rest = &uri[5..];
    let (host, path) = if let Some(r) = rest.strip_prefix("//") {
        // An authority follows: empty, localhost or a host name.
        let slash = r.find('/')?;
        let host = &r[..slash];
        let host = if host.eq_ignore_ascii_case("localhost") {
            ""
        } else {
            host
        };
        (host, &r[slash..])
    } else if rest.starts_with('/') {
        ("", rest)
    } else {
        return None;
    };
    Some(FileUri {
        host: host.to_string(),
        path: percent_decode(path)?,
    })
}

/// The POSIX path of a parsed URI: local files only.
#[cfg_attr(windows, allow(dead_code))]
fn posix_path(u: FileUri) -> Option<Vec<u8>> {
    u.host.is_empty().then_some(u.path)
}

/// The Windows path of a parsed URI: `/C:/x` → `C:/x` (a drive letter, then `:` or `|`),
/// a remote host → `\\host\share\x`; a local path without a drive is refused.
#[cfg_attr(not(windows), allow(dead_code))]
fn windows_path(u: FileUri) -> Option<String> {
    let path = String::from_utf8(u.path).ok()?;
    if !u.host.is_empty() {
        return Some(format!("\\\\{}{}", u.host, path.replace('/', "\\")));
    }
    let b = path.as_bytes();
    let drive = b.len() >= 3
        && b[0] == b'/'
        && b[1].is_ascii_alphabetic()
        && (b[2] == b':' || b[2] == b'|')
        && (b.len() == 3 || b[3] == b'/');
    if !drive {
        return None;
    }
    Some(format!("{}:{}", &path[1..2], &path[3..]))
}

/// The local directory named by a `file:` URI, or `None` if it is not one.
pub fn resource_dir(uri: &str) -> Option<PathBuf> {
    let u = parse(uri)?;
    #[cfg(windows)]
    {
        windows_path(u).map(PathBuf::from)
    }
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        posix_path(u).map(|b| PathBuf::from(std::ffi::OsString::from_vec(b)))
    }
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

    fn posix(uri: &str) -> Option<String> {
        posix_path(parse(uri)?).map(|b| String::from_utf8(b).unwrap())
    }

    fn windows(uri: &str) -> Option<String> {
        windows_path(parse(uri)?)
    }

    #[test]
    fn the_usual_forms_parse() {
        for uri in [
            "file:///tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
            "file:/tmp/a%20b/resources",
            "FILE:///tmp/a b/resources",
        ] {
            assert_eq!(posix(uri).as_deref(), Some("/tmp/a b/resources"), "{uri}");
        }
        assert_eq!(posix("file:///tmp/r/").as_deref(), Some("/tmp/r/"));
        #[cfg(unix)]
        assert_eq!(
            resource_dir("file:///tmp/a%20b/resources"),
            Some(PathBuf::from("/tmp/a b/resources"))
        );
    }

    #[test]
    fn other_forms_are_refused() {
        for uri in [
            "",
            "http://x/y",
            "file:relative/path",
            "file:///bad%zzescape",
            "file:///trunc%2",
        ] {
            assert_eq!(parse(uri), None, "{uri}");
        }
        // a POSIX path cannot name a remote host
        assert_eq!(posix("file://server/share"), None);
    }

    #[test]
    fn windows_drives_and_shares() {
        for uri in [
            "file:///C:/Users/a%20b/resources",
            "file:/C:/Users/a%20b/resources",
            "file://localhost/C:/Users/a%20b/resources",
            "file:///C|/Users/a%20b/resources",
        ] {
            assert_eq!(
                windows(uri).as_deref(),
                Some("C:/Users/a b/resources"),
                "{uri}"
            );
        }
        assert_eq!(windows("file:///d:/").as_deref(), Some("d:/"));
        assert_eq!(
            windows("file://server/share/fmu/resources").as_deref(),
            Some("\\\\server\\share\\fmu\\resources")
        );
        // no drive: not a Windows path; a path that is not UTF-8 neither
        assert_eq!(windows("file:///tmp/resources"), None);
        assert_eq!(windows("file:///C:/%ff"), None);
        // non-ASCII names are percent-encoded UTF-8
        assert_eq!(
            windows("file:///C:/Users/J%C3%B6rg").as_deref(),
            Some("C:/Users/Jörg")
        );
    }
}
