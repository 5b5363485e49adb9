//! Nothing allocates inside a step after the first: a counting global allocator
//! (this test binary only) sees zero allocations over many communication steps of a
//! constrained and of a stiff system, including rejections and refactorizations, with
//! either factorization and with Anderson acceleration.

mod common;

use common::{params, start, PenaltyPendulum, Pendulum};
use dynamics::{Landing, LinearSolver, NewtonParams, Params, State};
use std::alloc::{GlobalAlloc, Layout, System as Heap};
use std::cell::Cell;

thread_local! {
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

struct Counting;

// SAFETY: forwards to the system allocator; the counter is thread-local, so tests
// running in parallel do not see each other's allocations.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        unsafe { Heap.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { Heap.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        unsafe { Heap.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    COUNT.with(Cell::get)
}

#[test]
fn constrained_pendulum_steps_allocate_nothing() {
    for landing in [Landing::ShortenLast, Landing::Even] {
        pendulum_steps(landing);
    }
}

fn pendulum_steps(landing: Landing) {
    let mut sys = Pendulum::new();
    let s0 = sys.start(1.5);
    let p = Params { landing, ..params(0.01, 0.8) };
    let (mut int, mut s) = start(&mut sys, p, s0);
    int.integrate_to(&mut sys, &mut s, 0.05).unwrap();
    let before = (allocations(), int.stats());
    for k in 1..=200 {
        int.integrate_to(&mut sys, &mut s, 0.05 + f64::from(k) * 0.013).unwrap();
    }
    let after = (allocations(), int.stats());
    println!(
        "pendulum, {landing:?} landing in communication steps of 1.3 h: {} steps, {} factorizations, {} allocations",
        after.1.steps - before.1.steps,
        after.1.factorizations - before.1.factorizations,
        after.0 - before.0
    );
    assert!(after.1.factorizations > before.1.factorizations);
    assert_eq!(after.0, before.0);
}

/// Also with Anderson acceleration and with the symmetric LDLT.
#[test]
fn stiff_penalty_steps_allocate_nothing() {
    let accelerated = NewtonParams { anderson_depth: 2, ..NewtonParams::default() };
    let variants = [
        params(0.01, 0.5),
        Params { newton: accelerated, ..params(0.01, 0.5) },
        Params { linear_solver: LinearSolver::SymmetricLdlt, ..params(0.01, 0.5) },
    ];
    for p in variants {
        let mut sys = PenaltyPendulum { m: 1.0, l: 1.0, kp: 1e9 };
        let q0 = [0.8, -0.6];
        let (mut int, mut s) = start(&mut sys, p, State::new(0.0, &q0, &[0.0, 0.0], 0));
        int.integrate_to(&mut sys, &mut s, 0.02).unwrap();
        let before = allocations();
        int.integrate_to(&mut sys, &mut s, 2.0).unwrap();
        assert_eq!(allocations(), before, "{p:?}");
    }
}
