/* rtbench table1: the paper's Table 1 (cycles to load 8 bytes from main
 * memory, five ways: software cache, DMA sync and async, atomic line load
 * sync and async; §3.4) rebuilt two ways side by side:
 *
 *   modelled  the cost model's constants (cell/cost.c), i.e. the paper's
 *             Cell cycles, also in ns at the modelled 3.2 GHz clock;
 *   measured  nanoseconds per load on this CPU through the cellrt runtime:
 *             random 8-byte loads from a main-memory buffer much larger
 *             than the caches, one worker, medians over repeats.
 *
 * A sixth row measures the software cache on a hot working set, the
 * "very cache friendly dataset" the paper's 315 cycles were measured on. */
#ifndef CELLRT_TABLE1_H
#define CELLRT_TABLE1_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "cell/err.h"
#include "cell/spe.h"

struct cJSON;

#define TABLE1_INFLIGHT 16u /* loads in flight in the async patterns (the MFC queue depth) */

/* The rows: Table 1's five columns in the paper's order, then the hot cache. */
#define TABLE1_PATTERN_LIST(X)                                                          \
    X(swc, "SW-Cache", "swc_access",                                                   \
      "swc_read of 8 bytes at a random address (16 KiB 4-way cache: nearly all miss)") \
    X(dma_sync, "DMA sync.", "dma_exposed", "dma_get of 8 bytes, then dma_wait, one at a time")  \
    X(dma_async, "DMA async.", "dma_overlapped",                                       \
      "16 dma_gets of 8 bytes in flight, then one dma_wait")                          \
    X(atomic_sync, "Atomic sync.", "atomic_exposed",                                   \
      "atomic_getllar of the 128-byte line, then atomic_wait, one at a time")          \
    X(atomic_async, "Atomic async.", "atomic_overlapped",                              \
      "16 line loads in flight, then one atomic_wait")                                \
    X(swc_hot, "SW-Cache, hot", "swc_access",                                          \
      "swc_read of 8 bytes in a working set of half the cache (the paper's best case)")

enum table1_pattern {
#define TABLE1_ENUM(name, column, item, method) TABLE1_##name,
    TABLE1_PATTERN_LIST(TABLE1_ENUM)
#undef TABLE1_ENUM
    TABLE1_NPATTERNS
};

/* What to measure; zero fields mean the defaults. */
struct table1_opts {
    size_t bytes;       /* main-memory buffer; 0: 256 MiB */
    unsigned loads;     /* loads per pattern and repeat (rounded up to 16); 0: 100000 */
    unsigned repeats;   /* 0: 5; at most TABLE1_MAX_REPEATS */
    enum dma_mode mode; /* the runtime's DMA mode (default prefetch) */
    bool small_pages;   /* do not ask for 2 MiB pages (then TLB misses and page walks
                           join the latency) */
};

/* Most repeats a table holds (each keeps its own sample). */
#define TABLE1_MAX_REPEATS 100u

/* One row of the table. */
struct table1_row {
    const char *name;         /* "dma_async" */
    const char *column;       /* the paper's column, "DMA async." */
    const char *method;       /* how the measured half was made */
    double modelled_cycles;   /* the cost-model constant (cell/cost.c): Table 1's figure */
    double modelled_ns;       /* the same at the modelled clock */
    double modelled_run_cycles; /* cost_cycles of this pattern's own counts, per load */
    double ns_median, ns_min, ns_max; /* measured per load, over the repeats */
    double ns[TABLE1_MAX_REPEATS];    /* measured per load in each repeat, in repeat order: the
                                         patterns of one repeat ran back to back, so ratios of
                                         two rows pair repeat by repeat */
    double swc_hit_rate;      /* software-cache rows: hits / accesses; else 0 */
};

/* The whole table and how it was made. */
struct table1_result {
    struct table1_opts opts; /* with the defaults filled in */
    double clock_hz;         /* the modelled clock */
    double loop_ns;          /* the loop without loads (address generation, check), per load */
    uint64_t huge_page_bytes; /* of this process on transparent huge pages, after the fill */
    char cpu[128];           /* model name of this CPU */
    struct table1_row rows[TABLE1_NPATTERNS];
};

/* The defaults, or the small --quick set (a 4 MiB buffer, 4096 loads, 3
 * repeats: seconds, for tests; the buffer fits in caches, so the measured
 * half then says little). */
void table1_opts_default(struct table1_opts *o);
void table1_opts_quick(struct table1_opts *o);

/* Measures the table. ERR_USAGE for bad options, ERR_NOMEM if the buffer
 * cannot be had, ERR_RUNTIME if a load returned wrong data. */
enum err_status table1_run(const struct table1_opts *opts, struct table1_result *r,
                           struct err *e);

/* Prints the table, the method and the latency each async pattern hid. */
void table1_print(const struct table1_result *r, FILE *out);

/* The table as one JSON object (the caller frees it with cJSON_Delete);
 * NULL if out of memory. */
struct cJSON *table1_json(const struct table1_result *r);

#endif
