//! The resource location a master passes to `fmi2Instantiate` (a URI), turned into a path,
//! and the reading of the files there.
//!
//! Accepted: `file:///abs/path`, `file://localhost/abs/path`, `file:/abs/path` (RFC 8089;
//! percent-encoding, `%20` …, is decoded; a query `?…` or fragment `#…` is refused, since
//! it names no file: a literal `?` or `#` in a directory name is `%3F` / `%23`), and a plain
//! absolute path, taken literally (no decoding: `%` is an ordinary character of a file
//! name). A trailing slash is optional.

use std::fs::File;
use std::io::Read;
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::{Path, PathBuf};

use crate::error::Error;
use crate::Result;

/// The directory a resource location URI points to.
pub fn resource_dir(location: &str) -> Result<PathBuf> {
    let expected =
        "a file URI such as file:///path/to/resources (or file:/path, or an absolute path)";
    let uri_path = if let Some(r) = location.strip_prefix("file://") {
        if let Some(r) = r.strip_prefix("localhost") {
            r
        } else if r.starts_with('/') {
            r
        } else {
            return Err(Error::invalid(
                "fmuResourceLocation",
                location,
                format!("{expected}; remote hosts are not supported"),
            ));
        }
    } else if let Some(r) = location.strip_prefix("file:") {
        r
    } else if location.starts_with('/') {
        // A plain path, not a URI: nothing to decode.
        return Ok(PathBuf::from(without_trailing_slashes(location)));
    } else {
        return Err(Error::invalid("fmuResourceLocation", location, expected));
    };
    if !uri_path.starts_with('/') {
        return Err(Error::invalid("fmuResourceLocation", location, expected));
    }
    if uri_path.contains(['?', '#']) {
        return Err(Error::invalid(
            "fmuResourceLocation",
            location,
            format!("{expected} without a query or fragment (? and # in a directory name are %3F and %23)"),
        ));
    }
    let decoded = percent_decode(uri_path).ok_or_else(|| {
        Error::invalid(
            "fmuResourceLocation",
            location,
            format!("{expected} with valid percent-encoding (%XX, UTF-8)"),
        )
    })?;
    Ok(PathBuf::from(without_trailing_slashes(&decoded)))
}

fn without_trailing_slashes(mut path: &str) -> &str {
    while path.len() > 1 && path.ends_with('/') {
        path = &path[..path.len() - 1];
    }
    path
}

/// What a file that is not a regular one is, for messages.
fn kind(t: std::fs::FileType) -> &'static str {
    if t.is_dir() {
        "a directory"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_char_device() || t.is_block_device() {
        "a device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a plain file"
    }
}

/// The text of the resource file `path`: only a regular file (a symlink is followed only to
/// one) of at most `cap` bytes. A FIFO is never opened (it could block fmi2Instantiate
/// forever), a device never read (/dev/zero never ends); the open is non-blocking and the
/// type checked again on the open file, in case the path changed in between.
pub fn read_resource(path: &Path, cap: u64) -> std::result::Result<String, String> {
    let refuse = |t| {
        format!(
            "not a regular file ({}); the FMU reads only regular files",
            kind(t)
        )
    };
    let too_big = |n: u64| {
        format!(
            "{n} bytes is larger than the {} MiB the FMU reads",
            cap >> 20
        )
    };
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err(refuse(meta.file_type()));
    }
    let file = File::options()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
        .map_err(|e| e.to_string())?;
    let meta = file.metadata().map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err(refuse(meta.file_type()));
    }
    if meta.len() > cap {
        return Err(too_big(meta.len()));
    }
    let mut bytes = Vec::new();
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > cap {
        return Err(too_big(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))
}

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Decode `%XX` escapes; None when an escape is malformed or the result is not UTF-8.
pub fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hi = hex(*bytes.get(i + 1)?)?;
            let lo = hex(*bytes.get(i + 2)?)?;
            out.push(hi * 16 + lo);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// `resources/` of the unzipped FMU this shared library was loaded from
/// (`binaries/linux64/TrackSettlement.so` → `../../resources`), if it holds a configuration:
/// the fallback when a master passes no resource location.
pub fn own_resources_dir() -> Option<PathBuf> {
    // SAFETY: Dl_info is plain C data (pointers and integers): all zeros is a valid value.
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    let addr = own_resources_dir as *const std::ffi::c_void;
    // SAFETY: dladdr only reads the loader's tables and fills `info`.
    if unsafe { libc::dladdr(addr, &mut info) } == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: dli_fname is a NUL-terminated path owned by the loader.
    let so = unsafe { std::ffi::CStr::from_ptr(info.dli_fname) };
    let so = PathBuf::from(so.to_string_lossy().into_owned());
    let dir = so.parent()?.parent()?.parent()?.join("resources");
    dir.join(super::package::CONFIG_FILE)
        .is_file()
        .then_some(dir)
}

/// A `file:///` URI for a directory (percent-encoding what needs it), as masters build it.
pub fn dir_to_uri(dir: &std::path::Path) -> String {
    let mut uri = String::from("file://");
    for b in dir.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri.push('/');
    uri
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_usual_forms() {
        for loc in [
            "file:///tmp/a b/resources",
            "file:///tmp/a%20b/resources/",
            "file:/tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources/",
            "/tmp/a b/resources",
        ] {
            assert_eq!(
                resource_dir(loc).unwrap(),
                PathBuf::from("/tmp/a b/resources"),
                "{loc}"
            );
        }
        assert_eq!(
            resource_dir(&dir_to_uri(std::path::Path::new("/x/ü %/r"))).unwrap(),
            PathBuf::from("/x/ü %/r")
        );
    }

    #[test]
    fn refuses_others() {
        for loc in [
            "http://x/y",
            "file://host/y",
            "relative/path",
            "file:///bad%zz",
            "file:///bad%e2%28",
        ] {
            let e = resource_dir(loc).unwrap_err().to_string();
            assert!(e.contains("fmuResourceLocation"), "{e}");
        }
    }
}
