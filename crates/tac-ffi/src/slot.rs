//! Storage the caller owns (a static, the stack, a struct member: no allocation) for a Rust
//! value behind a handle: the handle is a fixed array of 8-byte words, and its first word is a
//! tag saying what was put there. A handle whose tag is not the value's own (zeroed memory, a
//! handle of the other precision, one never set up) is refused, never read as the value.

use core::mem::{align_of, size_of};

/// A value kept in a handle, with its tag.
pub(crate) trait Stored: Sized {
    /// The tag: "TAC", the ABI version and the kind, so that a handle of one kind (or of an
    /// older library) is not read as another.
    const TAG: u64;
}

/// The layout in the handle's words.
#[repr(C)]
struct Slot<V> {
    tag: u64,
    value: V,
}

/// Whether a `V` fits in a handle of `words` words (checked at compile time by each handle).
pub(crate) const fn fits<V>(words: usize) -> bool {
    size_of::<Slot<V>>() <= words * 8 && align_of::<Slot<V>>() <= 8
}

/// Puts `value` into the handle at `mem`.
///
/// # Safety
/// `mem` is non-NULL, 8-aligned and valid for writes of the handle's words, and `fits::<V>` of
/// them holds (the handles' compile-time checks).
pub(crate) unsafe fn put<V: Stored>(mem: *mut u64, value: V) {
    // SAFETY: the caller's contract: `mem` is writable for a `Slot<V>` and aligned for it.
    unsafe { mem.cast::<Slot<V>>().write(Slot { tag: V::TAG, value }) }
}

/// The value in the handle at `mem`, if `put` put a `V` there.
///
/// # Safety
/// `mem` is NULL, or non-NULL, 8-aligned and valid for reads and writes of the handle's
/// words with `fits::<V>` of them; if its first word is `V::TAG`, `put::<V>` wrote it (and
/// nothing but this crate wrote to the handle since: a copy of the whole handle is fine). The
/// value is not aliased for `'a`.
pub(crate) unsafe fn get<'a, V: Stored>(mem: *mut u64) -> Option<&'a mut V> {
    if mem.is_null() {
        return None;
    }
    // SAFETY: `mem` is valid for reads of its first word; every bit pattern is a u64.
    if unsafe { mem.read() } != V::TAG {
        return None;
    }
    // SAFETY: the tag says `put::<V>` initialised the slot; the caller guarantees the access
    // is exclusive.
    Some(unsafe { &mut (*mem.cast::<Slot<V>>()).value })
}
