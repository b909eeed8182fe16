//! FMU states (fmi2GetFMUstate, fmi3GetFMUState …) and their portable byte format.
//!
//! An `fmi2FMUstate` is a pointer to a boxed [`FmuState`]: a [`SavedState`] (plain data,
//! never a memory image) plus a magic number. The serialised form is
//!
//! | bytes | content |
//! |---|---|
//! | 0..8 | magic `KAYAKFMU` |
//! | 8..12 | format version, u32 little-endian ([`FORMAT_VERSION`]) |
//! | 12..20 | payload length n, u64 little-endian |
//! | 20..20+n | payload: UTF-8 JSON of [`SavedState`] (serde_json, shortest round-trip floats) |
//!
//! JSON with round-trip float formatting restores every f64 bit for bit, on any machine and
//! in any process; the GUID inside the payload refuses a state of another model version.

use super::instance::SavedState;

/// First bytes of a serialised FMU state.
pub const MAGIC: [u8; 8] = *b"KAYAKFMU";
/// Version of the serialised format.
pub const FORMAT_VERSION: u32 = 1;
/// Marks a live FMU state.
pub const STATE_MAGIC: u64 = 0x4b41_5941_4b5f_5354; // "KAYAK_ST"
const HEADER: usize = 8 + 4 + 8;

/// What an `fmi2FMUstate` points to (`#[repr(C)]`, the tag first: checking a foreign pointer
/// reads only its first 8 bytes).
#[repr(C)]
pub struct FmuState {
    /// [`STATE_MAGIC`] while alive.
    pub magic: u64,
    /// The saved instance state.
    pub saved: SavedState,
    /// The serialised bytes, computed by fmi2SerializedFMUstateSize and reused by
    /// fmi2SerializeFMUstate.
    pub bytes: Option<Vec<u8>>,
}

impl FmuState {
    /// A live state.
    pub fn new(saved: SavedState) -> Self {
        Self {
            magic: STATE_MAGIC,
            saved,
            bytes: None,
        }
    }

    /// The serialised bytes (computed once).
    pub fn bytes(&mut self) -> Result<&[u8], String> {
        if self.bytes.is_none() {
            self.bytes = Some(serialize(&self.saved)?);
        }
        Ok(self.bytes.as_deref().unwrap_or(&[]))
    }
}

/// Serialises a saved state.
pub fn serialize(s: &SavedState) -> Result<Vec<u8>, String> {
    let payload =
        serde_json::to_vec(s).map_err(|e| format!("cannot serialise the FMU state: {e}"))?;
    let mut out = Vec::with_capacity(HEADER + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// Parses serialised bytes.
pub fn deserialize(bytes: &[u8]) -> Result<SavedState, String> {
    if bytes.len() < HEADER || bytes[..8] != MAGIC {
        return Err("not a serialised KayakErgometer FMU state (bad magic bytes)".into());
    }
    let mut v = [0u8; 4];
    v.copy_from_slice(&bytes[8..12]);
    let version = u32::from_le_bytes(v);
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialised FMU state format version {version} is not supported (expected {FORMAT_VERSION})"
        ));
    }
    let mut n = [0u8; 8];
    n.copy_from_slice(&bytes[12..20]);
    let n = u64::from_le_bytes(n);
    if n != (bytes.len() - HEADER) as u64 {
        return Err(format!(
            "serialised FMU state payload length {n} does not match the {} bytes given",
            bytes.len() - HEADER
        ));
    }
    serde_json::from_slice(&bytes[HEADER..])
        .map_err(|e| format!("corrupt serialised FMU state: {e}"))
}
