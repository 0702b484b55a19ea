//! The serialized form of an FMU state: plain versioned bytes, never pointers, so a state
//! serialized in one process restores in another (FMPy#811).
//!
//! Layout (little-endian):
//! `magic[8] | format version u32 | GUID length u32 | GUID bytes | payload length u64 |
//!  payload (postcard) | FNV-1a 64 of everything before it`.

use crate::instance::InstanceState;
use crate::model::Fmi2Model;

pub const STATE_MAGIC: &[u8; 8] = b"RSFMI2ST";
pub const FORMAT_VERSION: u32 = 1;

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

pub fn serialize<M: Fmi2Model>(state: &InstanceState<M>, guid: &str) -> Result<Vec<u8>, String> {
    let payload =
        postcard::to_allocvec(state).map_err(|e| format!("cannot encode the state: {e}"))?;
    let mut out = Vec::with_capacity(32 + guid.len() + payload.len());
    out.extend_from_slice(STATE_MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    Ok(out)
}

fn take<'a>(bytes: &mut &'a [u8], n: usize, what: &str) -> Result<&'a [u8], String> {
    if bytes.len() < n {
        return Err(format!("the bytes end inside the {what}"));
    }
    let (head, rest) = bytes.split_at(n);
    *bytes = rest;
    Ok(head)
}

pub fn deserialize<M: Fmi2Model>(bytes: &[u8], guid: &str) -> Result<InstanceState<M>, String> {
    let mut r = bytes;
    let magic = take(&mut r, 8, "header")?;
    if magic != STATE_MAGIC {
        return Err("not a serialized state of an fmi2-export FMU (wrong magic number)".into());
    }
    let version = u32::from_le_bytes(take(&mut r, 4, "header")?.try_into().unwrap_or_default());
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state format version {version} is not supported (this FMU reads {FORMAT_VERSION})"
        ));
    }
    let glen =
        u32::from_le_bytes(take(&mut r, 4, "header")?.try_into().unwrap_or_default()) as usize;
    let g = take(&mut r, glen, "GUID")?;
    if g != guid.as_bytes() {
        return Err(format!(
            "the state belongs to another FMU (GUID {}, this FMU is {guid})",
            String::from_utf8_lossy(g)
        ));
    }
    let plen = u64::from_le_bytes(take(&mut r, 8, "header")?.try_into().unwrap_or_default());
    let plen = usize::try_from(plen).map_err(|_| "payload length out of range".to_string())?;
    if r.len() != plen.saturating_add(8) {
        return Err(format!(
            "wrong size: the header announces {} bytes, {} were given",
            bytes.len() - r.len() + plen + 8,
            bytes.len()
        ));
    }
    let payload = take(&mut r, plen, "payload")?;
    let body_len = bytes.len() - 8;
    let sum = u64::from_le_bytes(take(&mut r, 8, "checksum")?.try_into().unwrap_or_default());
    if sum != fnv1a(&bytes[..body_len]) {
        return Err("the checksum does not match: the bytes were altered".into());
    }
    let (state, rest): (InstanceState<M>, &[u8]) =
        postcard::take_from_bytes(payload).map_err(|e| format!("cannot decode the state: {e}"))?;
    if !rest.is_empty() {
        return Err("trailing bytes after the state".into());
    }
    Ok(state)
}
