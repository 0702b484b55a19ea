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

/// Bytes before the payload: magic, version, GUID length, GUID, payload length.
fn header_len(guid: &str) -> usize {
    8 + 4 + 4 + guid.len() + 8
}

fn payload_len<M: Fmi2Model>(state: &InstanceState<M>) -> Result<usize, String> {
    postcard::serialize_with_flavor(state, postcard::ser_flavors::Size::default())
        .map_err(|e| format!("cannot encode the state: {e}"))
}

/// The size of the serialized state, measured without encoding it.
pub fn serialized_size<M: Fmi2Model>(
    state: &InstanceState<M>,
    guid: &str,
) -> Result<usize, String> {
    Ok(header_len(guid) + payload_len(state)? + 8)
}

/// Serializes `state` into `out`, which must hold exactly [`serialized_size`] bytes; nothing
/// else is allocated.
pub fn serialize_into<M: Fmi2Model>(
    state: &InstanceState<M>,
    guid: &str,
    out: &mut [u8],
) -> Result<(), String> {
    let plen = payload_len(state)?;
    let want = header_len(guid) + plen + 8;
    if out.len() != want {
        return Err(format!(
            "size = {}, but the state takes {want} bytes (fmi2SerializedFMUstateSize)",
            out.len()
        ));
    }
    let glen = u32::try_from(guid.len()).map_err(|_| "GUID too long".to_string())?;
    let (header, rest) = out.split_at_mut(header_len(guid));
    header[..8].copy_from_slice(STATE_MAGIC);
    header[8..12].copy_from_slice(&FORMAT_VERSION.to_le_bytes());
    header[12..16].copy_from_slice(&glen.to_le_bytes());
    header[16..16 + guid.len()].copy_from_slice(guid.as_bytes());
    header[16 + guid.len()..].copy_from_slice(&(plen as u64).to_le_bytes());
    postcard::to_slice(state, &mut rest[..plen])
        .map_err(|e| format!("cannot encode the state: {e}"))?;
    let body = want - 8;
    let sum = fnv1a(&out[..body]);
    out[body..].copy_from_slice(&sum.to_le_bytes());
    Ok(())
}

/// The serialized state as a new vector (for tests and tools; the C layer writes into the
/// caller's buffer with [`serialize_into`]).
pub fn serialize<M: Fmi2Model>(state: &InstanceState<M>, guid: &str) -> Result<Vec<u8>, String> {
    let mut out = vec![0; serialized_size(state, guid)?];
    serialize_into(state, guid, &mut out)?;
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
    // The announced length is untrusted: compare it with what is there, without arithmetic
    // that a length near 2^64 could overflow.
    let given = r.len().saturating_sub(8) as u64;
    if r.len() < 8 || plen != given {
        return Err(format!(
            "wrong size: the header announces a payload of {plen} bytes, the bytes hold {given} \
             (after a {}-byte header, with an 8-byte checksum)",
            bytes.len() - r.len()
        ));
    }
    let plen = plen as usize;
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
