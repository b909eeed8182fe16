//! The one global allocator of the integration-test binary: the system allocator, counting
//! the allocations (and reallocations) of each thread separately, so that tests running in
//! parallel on other threads do not disturb a test that counts its own.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

/// Allocations made so far by the calling thread.
pub fn count() -> u64 {
    COUNT.with(|c| c.get())
}

/// Allocations made by the calling thread while `f` runs.
pub fn allocations(f: impl FnOnce()) -> u64 {
    let before = count();
    f();
    count() - before
}

fn bump() {
    // try_with: the thread-local may already be gone while a thread exits
    let _ = COUNT.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc_zeroed(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump();
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn the_counter_counts_this_thread_only() {
    let mut keep = Vec::new();
    let n = allocations(|| keep.push(vec![1u8; 64]));
    assert_eq!(n, 2, "the outer Vec's buffer and the inner vec");
    let other = allocations(|| {
        std::thread::spawn(|| {
            let v = vec![0u8; 1 << 16];
            v.len()
        })
        .join()
        .unwrap();
    });
    // spawning allocates on this thread (the thread's handle), but the 64 KiB vector of
    // the other thread is not counted here: check the count does not depend on its size
    let other_big = allocations(|| {
        std::thread::spawn(|| {
            let v: Vec<Vec<u8>> = (0..100).map(|_| vec![0u8; 8]).collect();
            v.len()
        })
        .join()
        .unwrap();
    });
    assert_eq!(
        other, other_big,
        "another thread's allocations are not counted"
    );
    drop(keep);
}
