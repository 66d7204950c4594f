/* Host threads for the builds ("PPU" work): one function run on n threads
 * at once, each told its index, for the parts of a build that split into
 * independent ranges. The builds that use it keep their output the same
 * for any thread count: each thread works on its own range, and ranges are
 * combined in thread order (tests/test_grid.c checks it byte for byte). */
#ifndef CELLRT_TRACERS_BUILD_THREADS_H
#define CELLRT_TRACERS_BUILD_THREADS_H

#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>

/* Most threads a build uses. */
#define BUILD_MAX_THREADS 64

/* Runs fn(arg, k, n) for k = 0..n-1 (n at most BUILD_MAX_THREADS), on n
 * threads, the caller's being thread 0. A range whose thread could not be
 * started runs on the caller's after its own: the result is the same. */
void build_parallel(unsigned n, void (*fn)(void *arg, unsigned k, unsigned n), void *arg);

/* The part [*lo, *hi) of [0, total) that thread k of n works on. */
static inline void build_range(uint64_t total, unsigned k, unsigned n, uint64_t *lo, uint64_t *hi)
{
    *lo = total * k / n;
    *hi = total * (k + 1) / n;
}

/* The next of n work items for the calling thread, taken in turn from a
 * shared counter (a faster core takes more of them); false when none is
 * left. Where each item's output goes must not depend on who took it. */
static inline bool build_take(_Atomic uint32_t *next, uint32_t n, uint32_t *item)
{
    *item = atomic_fetch_add(next, 1);
    return *item < n;
}

/* The threads a build asked for with desc->build_threads (0: one, as the
 * paper's PPU), capped at BUILD_MAX_THREADS. */
unsigned build_thread_count(unsigned asked);

#endif
