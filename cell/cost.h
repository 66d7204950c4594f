/* The Cell cost model: turns a worker's event counts into MODELLED SPE
 * cycles and milliseconds. Nothing here is measured; every number printed
 * from it is labelled "modelled".
 *
 * The constants are in one table (cost.c) with their sources: the paper's
 * Table 1 (software cache 315, DMA sync 986, DMA async 609, atomic sync 470,
 * atomic async 269 cycles per load), §3.3 (21 cycles per grid cell step), a
 * 3.2 GHz clock, and estimates for the rest, each marked as such. */
#ifndef CELLRT_COST_H
#define CELLRT_COST_H

#include <stdint.h>

#include "cell/counters.h"

/* X(name, description): the model's items, each cycles per counted event. */
#define COST_ITEM_LIST(X)                                                      \
    X(swc_access, "software-cache access")                                     \
    X(swc_miss, "software-cache miss: one synchronous line DMA")               \
    X(dma_exposed, "DMA command whose latency is exposed")                    \
    X(dma_overlapped, "DMA command overlapped with another")                  \
    X(dma_byte, "DMA transfer per byte beyond the first 16")                   \
    X(atomic_exposed, "atomic line load, latency exposed")                     \
    X(atomic_overlapped, "atomic line load, overlapped")                      \
    X(atomic_add, "atomic fetch-and-add")                                      \
    X(cell_step, "grid cell step of the SIMD DDA")                             \
    X(subcell_step, "sub-grid cell step")                                      \
    X(block_jump, "DDA jump across an empty 8x8x8 block of cells")             \
    X(box_test, "ray against the box of a cell's triangles")                   \
    X(packet_test, "one ray against four triangles (SIMD)")                    \
    X(node_visit, "BIH node visit")                                            \
    X(ray_shade, "shading one ray result and spawning its children")

struct cost_model {
    double clock_hz;
#define COST_FIELD(name, text) double name;
    COST_ITEM_LIST(COST_FIELD)
#undef COST_FIELD
};

/* Modelled cycles per item for one count vector. */
struct cost_breakdown {
#define COST_FIELD(name, text) double name;
    COST_ITEM_LIST(COST_FIELD)
#undef COST_FIELD
    double total;
};

/* The model with the paper's constants. */
const struct cost_model *cost_paper(void);

/* Modelled SPE cycles for the counts c (breakdown may be NULL). */
double cost_cycles(const struct cost_model *m, const struct spe_counters *c,
                   struct cost_breakdown *breakdown);

/* Modelled milliseconds for cycles spread evenly over spes SPEs. */
double cost_ms(const struct cost_model *m, double cycles, unsigned spes);

/* Modelled makespan in milliseconds of tiles with the given modelled cycles,
 * taken in index order from the shared counter by spes SPEs (each SPE takes
 * the next tile when it finishes its last one; SPEs free at the same time
 * take tiles lowest index first). spes 0 counts as 1; at most 1024. */
double cost_schedule_ms(const struct cost_model *m, const double *tile_cycles, uint32_t ntiles,
                        unsigned spes);

/* Where the clock frequency of the model comes from. */
const char *cost_clock_source(void);

/* Number of items, and the name, description and source of the i-th. */
unsigned cost_item_count(void);
const char *cost_item_name(unsigned i);
const char *cost_item_text(unsigned i);
const char *cost_item_source(unsigned i);
double cost_item_value(const struct cost_model *m, unsigned i);

#endif
