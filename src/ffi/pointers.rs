//! The importer's pointers made into Rust references: slices of a given length, C strings,
//! and the tagged handles (instances, FMU states) that both FMI layers hand out.
//!
//! A handle is a boxed `#[repr(C)]` struct whose first field is a `u64` tag: checking a
//! pointer reads only those 8 bytes, so a foreign or freed pointer is refused (both standards
//! make the importer pass only handles of this FMU; the check is a courtesy to a faulty
//! importer, not a guarantee).

use std::ffi::{c_char, c_void, CStr};

/// A slice of `n` elements at `p` (empty for `n == 0`, whatever `p`), or `None` for NULL or
/// a misaligned pointer.
///
/// # Safety
///
/// A non-NULL, aligned `p` must point to `n` initialised elements that outlive `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null()
        || !p.is_aligned()
        || n > isize::MAX as usize / std::mem::size_of::<T>().max(1)
    {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

/// A mutable slice of `n` elements at `p` (see [`slice`]).
///
/// # Safety
///
/// As [`slice`], and nothing else may access the elements during `'a`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null()
        || !p.is_aligned()
        || n > isize::MAX as usize / std::mem::size_of::<T>().max(1)
    {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

/// The UTF-8 text of a NUL-terminated C string, or `None` for NULL or invalid UTF-8.
///
/// # Safety
///
/// A non-NULL `s` must point to a NUL-terminated string that outlives `'a`.
pub unsafe fn c_str<'a>(s: *const c_char) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        CStr::from_ptr(s).to_str().ok()
    }
}

/// The handle of type `T` behind `p`, when `p` is non-NULL, aligned for `T` and starts with
/// the tag `magic`; `None` otherwise.
///
/// # Safety
///
/// A non-NULL, aligned `p` must be readable for 8 bytes; when it carries the tag it must be
/// a live `T` (a `#[repr(C)]` struct whose first field is that `u64` tag).
pub unsafe fn tagged<T>(p: *mut c_void, magic: u64) -> Option<*mut T> {
    let p = p as *mut T;
    if p.is_null() || !p.is_aligned() || *(p as *const u64) != magic {
        return None;
    }
    Some(p)
}
