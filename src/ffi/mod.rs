//! The crate's C boundary: what the two FMI layers ([`crate::fmi2`], [`crate::fmi3`]) share
//! and the only other module with `unsafe` code. Neither layer imports from the other; both
//! import from here.
//!
//! - [`boundary`]: the panic boundary (no panic crosses the C ABI: a C caller cannot
//!   handle an unwinding Rust panic, and both standards know only status codes);
//! - [`stack`]: calls whose physics needs more stack than a small host thread has left run on
//!   a helper thread;
//! - [`unload`]: the lazily built process-wide items and their release at dlclose, through a
//!   registry the items join when they are built;
//! - [`pointers`]: checked slices, C strings and tagged handles from the importer's pointers;
//! - [`uri`]: the `file:` URI of an FMI 2.0 `fmuResourceLocation` (which some FMI 3.0
//!   importers still pass as `resourcePath`).

pub mod boundary;
pub mod pointers;
pub mod stack;
pub mod unload;
pub mod uri;
