//! Opaque handles for instances (`fmi2Component`) and FMU states (`fmi2FMUstate`).
//!
//! A master may pass anything back: a freed handle, a handle freed twice, a handle of another
//! FMU loaded in the same process, or garbage such as `(void*)0x10`. A raw pointer cannot be
//! checked without reading the memory it points to, which is undefined behaviour for all of
//! these. So the layer never hands out a pointer: a handle is a number that names a slot of
//! this registry and the slot's generation, and it is resolved without dereferencing it.
//!
//! Layout of a handle (64 bits): `tag (16) | generation (28) | slot (20)`.
//! - The tag is derived from the owner (model identifier and kind) with the top bit set, so a
//!   handle is never a user-space address on x86-64 or AArch64 Linux: a real pointer passed
//!   by mistake can never be taken for one of ours.
//! - A slot's generation counts every registration and every release; it is odd while the slot
//!   is live. A freed handle therefore no longer matches, and a handle whose slot was reused
//!   does not drive the new occupant. A stale handle matches again only after 2^27 reuses of
//!   its slot.
//! - Up to 2^20 objects live at once per process and FMU binary.
//!
//! Resolving a handle costs two atomic loads and a compare (no lock, no allocation), which
//! is all the hot path (`fmi2DoStep`, get/set) pays. Registering and releasing take a mutex;
//! they happen in `fmi2Instantiate`, `fmi2FreeInstance` and the FMU-state calls only.
//!
//! What is not detected: a handle used on one thread while another thread frees it (FMI 2.0
//! forbids concurrent calls on one instance, and freeing is such a call).

use std::collections::VecDeque;
use std::sync::atomic::{AtomicPtr, AtomicU32, AtomicU64, Ordering};
use std::sync::Mutex;

#[cfg(not(target_pointer_width = "64"))]
compile_error!("handles are 64-bit values: fmi2-export supports 64-bit targets only");

const SLOT_BITS: u32 = 20;
const GENERATION_BITS: u32 = 28;
const TAG_SHIFT: u32 = SLOT_BITS + GENERATION_BITS;
const SLOT_MASK: u64 = (1 << SLOT_BITS) - 1;
const GENERATION_MASK: u32 = (1 << GENERATION_BITS) - 1;
/// Slots per chunk; chunks are allocated on demand and never moved or freed, so a lookup
/// never races with growth.
const CHUNK: usize = 1024;
const CHUNKS: usize = (1 << SLOT_BITS) / CHUNK;
pub const CAPACITY: usize = 1 << SLOT_BITS;

/// Who owns a registered object: a model's instances, or its FMU states. Two owners never
/// resolve each other's handles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Owner(pub u64);

impl Owner {
    /// The 16-bit tag carried by this owner's handles, top bit set.
    #[inline]
    fn tag(self) -> u64 {
        ((self.0 ^ (self.0 >> 16) ^ (self.0 >> 32) ^ (self.0 >> 48)) & 0xffff) | 0x8000
    }
}

struct Slot {
    generation: AtomicU32,
    owner: AtomicU64,
    object: AtomicPtr<()>,
}

struct Chunk([Slot; CHUNK]);

/// The process-wide table of live objects of this FMU binary.
struct Registry {
    chunks: [AtomicPtr<Chunk>; CHUNKS],
    allocation: Mutex<Allocation>,
}

struct Allocation {
    /// Released slots, reused oldest first so a stale handle waits as long as possible.
    free: VecDeque<u32>,
    /// Slots below this index have been handed out at least once.
    used: u32,
}

static REGISTRY: Registry = Registry {
    chunks: [const { AtomicPtr::new(std::ptr::null_mut()) }; CHUNKS],
    allocation: Mutex::new(Allocation {
        free: VecDeque::new(),
        used: 0,
    }),
};

#[inline]
fn slot(index: u32) -> Option<&'static Slot> {
    let chunk = REGISTRY
        .chunks
        .get(index as usize / CHUNK)?
        .load(Ordering::Acquire);
    if chunk.is_null() {
        return None;
    }
    // SAFETY: chunks are allocated once, published with Release and never freed.
    Some(unsafe { &(*chunk).0[index as usize % CHUNK] })
}

/// Registers `object` for `owner` and returns its handle, or `None` when the table is full.
pub fn register(owner: Owner, object: *mut ()) -> Option<*mut std::ffi::c_void> {
    let mut a = REGISTRY
        .allocation
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    let index = match a.free.pop_front() {
        Some(i) => i,
        None => {
            if a.used as usize >= CAPACITY {
                return None;
            }
            let i = a.used;
            let c = &REGISTRY.chunks[i as usize / CHUNK];
            if c.load(Ordering::Acquire).is_null() {
                let chunk = Box::new(Chunk(std::array::from_fn(|_| Slot {
                    generation: AtomicU32::new(0),
                    owner: AtomicU64::new(0),
                    object: AtomicPtr::new(std::ptr::null_mut()),
                })));
                c.store(Box::into_raw(chunk), Ordering::Release);
            }
            a.used += 1;
            i
        }
    };
    let s = slot(index)?;
    let generation = s.generation.load(Ordering::Relaxed).wrapping_add(1) & GENERATION_MASK;
    s.owner.store(owner.0, Ordering::Relaxed);
    s.object.store(object, Ordering::Relaxed);
    // Publishing the odd generation makes the slot live, with its owner and object visible.
    s.generation.store(generation, Ordering::Release);
    let handle =
        (owner.tag() << TAG_SHIFT) | (u64::from(generation) << SLOT_BITS) | u64::from(index);
    Some(handle as usize as *mut std::ffi::c_void)
}

#[inline]
fn decode(owner: Owner, handle: *const std::ffi::c_void) -> Option<(u32, u32, &'static Slot)> {
    let h = handle as usize as u64;
    if h >> TAG_SHIFT != owner.tag() {
        return None;
    }
    let generation = ((h >> SLOT_BITS) as u32) & GENERATION_MASK;
    if generation & 1 == 0 {
        return None;
    }
    let index = (h & SLOT_MASK) as u32;
    Some((index, generation, slot(index)?))
}

/// The object behind a live handle of `owner`, or `None` for anything else (NULL, freed,
/// foreign, another owner's), found without reading any memory the handle points to.
#[inline]
pub fn resolve(owner: Owner, handle: *const std::ffi::c_void) -> Option<*mut ()> {
    let (_, generation, s) = decode(owner, handle)?;
    if s.generation.load(Ordering::Acquire) != generation
        || s.owner.load(Ordering::Relaxed) != owner.0
    {
        return None;
    }
    Some(s.object.load(Ordering::Relaxed))
}

/// Releases a live handle and returns its object (the caller drops it), or `None` if the
/// handle is not live: a second release of the same handle finds nothing.
pub fn release(owner: Owner, handle: *const std::ffi::c_void) -> Option<*mut ()> {
    let mut a = REGISTRY
        .allocation
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    let (index, generation, s) = decode(owner, handle)?;
    if s.generation.load(Ordering::Acquire) != generation
        || s.owner.load(Ordering::Relaxed) != owner.0
    {
        return None;
    }
    let object = s.object.load(Ordering::Relaxed);
    s.generation.store(
        generation.wrapping_add(1) & GENERATION_MASK,
        Ordering::Release,
    );
    s.object.store(std::ptr::null_mut(), Ordering::Relaxed);
    s.owner.store(0, Ordering::Relaxed);
    a.free.push_back(index);
    Some(object)
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: Owner = Owner(0x1234_5678_9abc_def1);
    const B: Owner = Owner(0x0fed_cba9_8765_4321);

    #[test]
    fn live_handles_resolve_and_nothing_else_does() {
        let mut x = 5u8;
        let p = &mut x as *mut u8 as *mut ();
        let h = register(A, p).unwrap();
        assert_eq!(resolve(A, h), Some(p));
        assert_eq!(resolve(B, h), None, "another owner's handle");
        for foreign in [0usize, 0x10, p as usize, usize::MAX, h as usize ^ 1 << 20] {
            assert_eq!(resolve(A, foreign as *const _), None, "{foreign:#x}");
        }
        assert_eq!(release(A, h), Some(p));
        assert_eq!(resolve(A, h), None, "freed");
        assert_eq!(release(A, h), None, "freed twice");
    }

    #[test]
    fn a_reused_slot_does_not_answer_to_its_old_handle() {
        let mut x = 1u8;
        let mut y = 2u8;
        let px = &mut x as *mut u8 as *mut ();
        let py = &mut y as *mut u8 as *mut ();
        // Drain the free list so the next registration reuses the slot just released.
        let old = register(B, px).unwrap();
        release(B, old).unwrap();
        let mut fresh = Vec::new();
        loop {
            let h = register(B, py).unwrap();
            fresh.push(h);
            if (h as u64 & SLOT_MASK) == (old as u64 & SLOT_MASK) {
                break;
            }
        }
        assert_eq!(resolve(B, old), None);
        assert_eq!(resolve(B, *fresh.last().unwrap()), Some(py));
        for h in fresh {
            release(B, h).unwrap();
        }
    }
}
