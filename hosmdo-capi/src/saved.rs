//! The state as portable bytes (`hosmdo_save` / `hosmdo_restore`), for a warm restart.
//!
//! Layout (little-endian): magic `HOSMDOSV` (8 bytes), format version (u32), payload length
//! (u32), delay-buffer entries (u32), reserved 0 (u32); the payload (postcard: the controller
//! with its parameters, the clock, the pending evaluation); the delay entries, 4 f64 each
//! (time, u_x, u_y, u_z); an FNV-1a 64 checksum (u64) of everything before it.

use core::ffi::c_void;

use hosmdo_control::CommandSample;

use crate::state::{self, Block, Core};
use crate::{
    CallResult, HosmdoParams, HosmdoState, HosmdoStatus, HOSMDO_DELAY_ENTRY_SIZE,
    HOSMDO_ERR_BUFFER_TOO_SMALL, HOSMDO_ERR_INTERNAL, HOSMDO_ERR_SAVED_STATE,
    HOSMDO_SAVED_STATE_FORMAT, HOSMDO_STATE_SIZE,
};

const MAGIC: [u8; 8] = *b"HOSMDOSV";
const HEADER: usize = 24;
const CHECKSUM: usize = 8;

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn u32_at(bytes: &[u8], at: usize) -> u32 {
    let mut b = [0; 4];
    b.copy_from_slice(&bytes[at..at + 4]);
    u32::from_le_bytes(b)
}

fn f64_at(bytes: &[u8], at: usize) -> f64 {
    let mut b = [0; 8];
    b.copy_from_slice(&bytes[at..at + 8]);
    f64::from_le_bytes(b)
}

/// (payload length, total length) of the saved form of `b`.
fn sizes(b: &Block) -> Result<(usize, usize), HosmdoStatus> {
    let payload_len =
        postcard::serialize_with_flavor(&b.core, postcard::ser_flavors::Size::default())
            .map_err(|_| HOSMDO_ERR_INTERNAL)?;
    let total = b
        .delay_entries()
        .len()
        .checked_mul(HOSMDO_DELAY_ENTRY_SIZE)
        .and_then(|d| d.checked_add(HEADER + CHECKSUM + payload_len))
        .ok_or(HOSMDO_ERR_INTERNAL)?;
    Ok((payload_len, total))
}

/// `hosmdo_saved_size`.
pub(crate) fn size(b: &Block) -> Result<usize, HosmdoStatus> {
    sizes(b).map(|(_, total)| total)
}

/// `hosmdo_save`: the bytes written.
pub(crate) fn save(b: &Block, out: &mut [u8]) -> Result<usize, HosmdoStatus> {
    let (payload_len, total) = sizes(b)?;
    if out.len() < total {
        return Err(HOSMDO_ERR_BUFFER_TOO_SMALL);
    }
    let entries = b.delay_entries();
    let as_u32 = |n: usize| u32::try_from(n).map_err(|_| HOSMDO_ERR_INTERNAL);
    let out = &mut out[..total];
    out[0..8].copy_from_slice(&MAGIC);
    out[8..12].copy_from_slice(&HOSMDO_SAVED_STATE_FORMAT.to_le_bytes());
    out[12..16].copy_from_slice(&as_u32(payload_len)?.to_le_bytes());
    out[16..20].copy_from_slice(&as_u32(entries.len())?.to_le_bytes());
    out[20..24].copy_from_slice(&0u32.to_le_bytes());
    let end = HEADER + payload_len;
    postcard::to_slice(&b.core, &mut out[HEADER..end]).map_err(|_| HOSMDO_ERR_INTERNAL)?;
    for (chunk, e) in out[end..total - CHECKSUM]
        .chunks_exact_mut(HOSMDO_DELAY_ENTRY_SIZE)
        .zip(entries)
    {
        let values = [e.time, e.command[0], e.command[1], e.command[2]];
        for (c, v) in chunk.chunks_exact_mut(8).zip(values) {
            c.copy_from_slice(&v.to_le_bytes());
        }
    }
    let sum = fnv1a(&out[..total - CHECKSUM]);
    out[total - CHECKSUM..].copy_from_slice(&sum.to_le_bytes());
    Ok(total)
}

/// The parsed, checked parts of saved bytes: the payload and the delay entries' bytes.
fn parse(bytes: &[u8]) -> Result<(Core, &[u8]), HosmdoStatus> {
    let bad = HOSMDO_ERR_SAVED_STATE;
    if bytes.len() < HEADER + CHECKSUM || bytes[0..8] != MAGIC {
        return Err(bad);
    }
    if u32_at(bytes, 8) != HOSMDO_SAVED_STATE_FORMAT || u32_at(bytes, 20) != 0 {
        return Err(bad);
    }
    let payload_len = u32_at(bytes, 12) as usize;
    let entries = u32_at(bytes, 16) as usize;
    let total = entries
        .checked_mul(HOSMDO_DELAY_ENTRY_SIZE)
        .and_then(|d| d.checked_add(payload_len))
        .and_then(|d| d.checked_add(HEADER + CHECKSUM))
        .ok_or(bad)?;
    if bytes.len() < total {
        return Err(bad);
    }
    let mut sum = [0; 8];
    sum.copy_from_slice(&bytes[total - CHECKSUM..total]);
    if fnv1a(&bytes[..total - CHECKSUM]) != u64::from_le_bytes(sum) {
        return Err(bad);
    }
    let end = HEADER + payload_len;
    let (p, rest): (Core, _) = postcard::take_from_bytes(&bytes[HEADER..end]).map_err(|_| bad)?;
    if !rest.is_empty() {
        return Err(bad);
    }
    // Everything the core would not check on its own use.
    let params = HosmdoParams::from_core(p.controller.params(), p.start_time);
    let params_ok = params.to_core().is_ok_and(|c| c == *p.controller.params());
    let clock_ok = p.clock_is_valid();
    if !params_ok || !clock_ok || entries != p.controller.params().delay_buffer_len() {
        return Err(bad);
    }
    Ok((p, &bytes[end..total - CHECKSUM]))
}

/// `hosmdo_restore`.
///
/// # Safety
/// The buffer contracts of `hosmdo_restore` (`bytes` is the caller's readable buffer).
pub(crate) unsafe fn restore(
    target: *mut HosmdoState,
    state_size: usize,
    bytes: &[u8],
    delay: *mut c_void,
    delay_size: usize,
) -> CallResult {
    state::check_state_buffer(target, state_size)?;
    let (p, entry_bytes) = parse(bytes)?;
    let params = *p.controller.params();
    let (delay, delay_len) = state::check_delay_buffer(target, &params, delay, delay_size)?;
    let at = bytes.as_ptr() as usize;
    let len = bytes.len();
    let delay_bytes = delay_len * HOSMDO_DELAY_ENTRY_SIZE;
    if state::overlap(at, len, target as usize, HOSMDO_STATE_SIZE)
        || state::overlap(at, len, delay as usize, delay_bytes)
    {
        return Err(crate::HOSMDO_ERR_DELAY_BUFFER);
    }
    let block = Block::new(p, (delay, delay_len));
    // SAFETY: both buffers checked; `install` zeroes the delay buffer, filled below.
    unsafe { state::install(target, block) };
    for (i, chunk) in entry_bytes
        .chunks_exact(HOSMDO_DELAY_ENTRY_SIZE)
        .enumerate()
    {
        let entry = CommandSample {
            time: f64_at(chunk, 0),
            command: [f64_at(chunk, 8), f64_at(chunk, 16), f64_at(chunk, 24)],
        };
        // SAFETY: `delay_len` entries, checked; `entries == delay_len` checked in `parse`.
        unsafe { core::ptr::write(delay.add(i), entry) };
    }
    Ok(())
}
