/* The Cell cost model: MODELLED SPE cycles from event counts (see cost.h).
 *
 * One table of constants, each with its source. Measured figures come from
 * the paper (Table 1, §3.3); the rest are estimates from SPU instruction
 * counts or the Cell B.E. Programming Handbook, marked "estimate".
 *
 * Which counters each item charges (cost_cycles):
 *   swc_access     swc_hits + swc_misses: every software-cache access pays
 *                  Table 1's 315, the paper's best-case average with a
 *                  cache-friendly data set, i.e. a lookup that hits;
 *   swc_miss       swc_misses: a miss pays one synchronous line DMA on top;
 *   dma_exposed    dma_exposed - swc_misses, and
 *   dma_byte       dma_bulk_bytes - 112 * swc_misses: each miss's line fill
 *                  went through the DMA path (one get of 128 bytes, one wait,
 *                  one exposed command), and swc_miss already charges it, so
 *                  it is taken out here rather than counted twice;
 *   dma_overlapped, atomic_exposed, atomic_overlapped: their counters;
 *   atomic_add     atomic_adds;
 *   cell_step      cells_stepped;      subcell_step  subcells_stepped;
 *   block_jump     block_jumps;        box_test      box_tests;
 *   packet_test    packet_tests (tracers count every 1-ray x 4-triangle SIMD
 *                  test there; tri_tests is informational, not charged);
 *   node_visit     node_visits;        ray_shade     rays (shadow rays too).
 * Bytes of a command up to 16 ride in its latency figure; dma_byte charges
 * the bandwidth of the rest. */
#include "cell/cost.h"

#include <stdbool.h>
#include <stddef.h>

#define COST_MAX_SPES 1024u /* cost_schedule_ms clamps spes to this */

#define COST_CLOCK_HZ 3.2e9
#define COST_CLOCK_SOURCE                                                                     \
    "Cell B.E. clock of the paper's PlayStation 3 (Cell B.E. Programming Handbook: 3.2 GHz)"

/* X(item, cycles per event, source): the model's one table of constants. */
#define COST_CONSTANTS(X)                                                                     \
    X(swc_access, 315.0,                                                                      \
      "paper Table 1: software cache, 315 cycles per 8-byte load (best case, cache-friendly " \
      "data), charged per access as the cost of a lookup that hits")                          \
    X(swc_miss, 986.0,                                                                        \
      "paper Table 1: DMA sync, 986 cycles: a miss is one synchronous 128-byte line DMA")     \
    X(dma_exposed, 986.0, "paper Table 1: DMA sync, 986 cycles per 8-byte load")              \
    X(dma_overlapped, 609.0,                                                                  \
      "paper Table 1: DMA async, 609 cycles per 8-byte load with several in flight")          \
    X(dma_byte, 0.125,                                                                        \
      "estimate: 25.6 GB/s per SPE bus port (Cell B.E. Programming Handbook) at 3.2 GHz is "  \
      "8 bytes per cycle")                                                                    \
    X(atomic_exposed, 470.0,                                                                  \
      "paper Table 1: atomic sync, 470 cycles per 8-byte load (§3.4: 200-300 cycles latency "  \
      "plus issue and wait)")                                                                 \
    X(atomic_overlapped, 269.0,                                                               \
      "paper Table 1: atomic async, 269 cycles per 8-byte load with several in flight")       \
    X(atomic_add, 940.0,                                                                      \
      "estimate: getllar + modify + putllc, two atomic-unit round trips at Table 1's 470")   \
    X(cell_step, 21.0, "paper §3.3: 21 cycles per grid cell for the branchless SIMD DDA")      \
    X(subcell_step, 21.0,                                                                     \
      "estimate: the same SIMD DDA loop as §3.3, over the 8x8x8 mask that arrives in the "     \
      "cell's 128-byte line (§3.8)")                                                           \
    X(block_jump, 48.0,                                                                       \
      "estimate: about twice a cell step: the block's exit distance, the crossings per axis "  \
      "and the new cell and block index, about 45 SIMD instructions")                          \
    X(box_test, 24.0,                                                                         \
      "estimate: the slab test of one ray against a cell's box (decode, two products and "    \
      "the min/max reductions), about 22 SIMD instructions")                                   \
    X(packet_test, 48.0,                                                                      \
      "estimate: Moeller-Trumbore of 1 ray against 4 triangles is about 45 SIMD "             \
      "instructions on the SPU's even pipe at one per cycle, two packets per loop (§3.6)")     \
    X(node_visit, 64.0,                                                                       \
      "estimate: a 16-ray packet against two BIH clip planes, about 12 SIMD instructions per " \
      "4 rays, plus node decode and stack push")                                              \
    X(ray_shade, 400.0,                                                                       \
      "estimate: Phong per light, normal interpolation and child-ray set-up, about 200 SPU "  \
      "instructions at half the issue rate (cache reads charged separately)")

static const struct cost_model paper = {
    .clock_hz = COST_CLOCK_HZ,
#define COST_VALUE(name, cycles, source) .name = cycles,
    COST_CONSTANTS(COST_VALUE)
#undef COST_VALUE
};

enum {
#define COST_INDEX(name, text) COST_IDX_##name,
    COST_ITEM_LIST(COST_INDEX)
#undef COST_INDEX
    NITEMS
};

static const char *const sources[NITEMS] = {
#define COST_SOURCE(name, cycles, source) [COST_IDX_##name] = source,
    COST_CONSTANTS(COST_SOURCE)
#undef COST_SOURCE
};

/* One item of COST_ITEM_LIST: its name, text and place in struct cost_model. */
struct cost_item {
    const char *name, *text;
    size_t offset;
};

static const struct cost_item items[NITEMS] = {
#define COST_ITEM(name, text) {#name, text, offsetof(struct cost_model, name)},
    COST_ITEM_LIST(COST_ITEM)
#undef COST_ITEM
};

const char *cost_clock_source(void) { return COST_CLOCK_SOURCE; }

const struct cost_model *cost_paper(void) { return &paper; }

unsigned cost_item_count(void) { return (unsigned)NITEMS; }
const char *cost_item_name(unsigned i) { return i < NITEMS ? items[i].name : NULL; }
const char *cost_item_text(unsigned i) { return i < NITEMS ? items[i].text : NULL; }
const char *cost_item_source(unsigned i) { return i < NITEMS ? sources[i] : NULL; }

double cost_item_value(const struct cost_model *m, unsigned i)
{
    if (i >= NITEMS)
        return 0.0;
    return *(const double *)(const void *)((const char *)m + items[i].offset);
}

static double minus(uint64_t a, uint64_t b) { return a > b ? (double)(a - b) : 0.0; }

double cost_cycles(const struct cost_model *m, const struct spe_counters *c,
                   struct cost_breakdown *breakdown)
{
    struct cost_breakdown b;
    b.swc_access = m->swc_access * (double)(c->swc_hits + c->swc_misses);
    b.swc_miss = m->swc_miss * (double)c->swc_misses;
    b.dma_exposed = m->dma_exposed * minus(c->dma_exposed, c->swc_misses);
    b.dma_overlapped = m->dma_overlapped * (double)c->dma_overlapped;
    b.dma_byte = m->dma_byte * minus(c->dma_bulk_bytes, 112u * c->swc_misses);
    b.atomic_exposed = m->atomic_exposed * (double)c->atomic_exposed;
    b.atomic_overlapped = m->atomic_overlapped * (double)c->atomic_overlapped;
    b.atomic_add = m->atomic_add * (double)c->atomic_adds;
    b.cell_step = m->cell_step * (double)c->cells_stepped;
    b.subcell_step = m->subcell_step * (double)c->subcells_stepped;
    b.block_jump = m->block_jump * (double)c->block_jumps;
    b.box_test = m->box_test * (double)c->box_tests;
    b.packet_test = m->packet_test * (double)c->packet_tests;
    b.node_visit = m->node_visit * (double)c->node_visits;
    b.ray_shade = m->ray_shade * (double)c->rays;
    /* Summed in list order, so the total is the same bit for bit every time. */
    b.total = 0.0;
#define COST_SUM(name, text) b.total += b.name;
    COST_ITEM_LIST(COST_SUM)
#undef COST_SUM
    if (breakdown)
        *breakdown = b;
    return b.total;
}

double cost_ms(const struct cost_model *m, double cycles, unsigned spes)
{
    return cycles / (spes ? spes : 1u) / m->clock_hz * 1e3;
}

/* A min-heap of SPEs keyed by (time it becomes free, index): the SPE that
 * takes the next tile is the first free one, ties to the lowest index. */
struct free_spe {
    double t;
    unsigned id;
};

static bool before(const struct free_spe *a, const struct free_spe *b)
{
    return a->t < b->t || (a->t == b->t && a->id < b->id);
}

static void sift_down(struct free_spe *h, unsigned n, unsigned i)
{
    for (;;) {
        unsigned l = 2 * i + 1, r = l + 1, m = i;
        if (l < n && before(&h[l], &h[m]))
            m = l;
        if (r < n && before(&h[r], &h[m]))
            m = r;
        if (m == i)
            return;
        struct free_spe tmp = h[i];
        h[i] = h[m];
        h[m] = tmp;
        i = m;
    }
}

double cost_schedule_ms(const struct cost_model *m, const double *tile_cycles, uint32_t ntiles,
                        unsigned spes)
{
    if (spes == 0)
        spes = 1;
    if (spes > COST_MAX_SPES)
        spes = COST_MAX_SPES;
    struct free_spe heap[COST_MAX_SPES];
    for (unsigned i = 0; i < spes; i++)
        heap[i] = (struct free_spe){0.0, i}; /* already a heap: equal times, ids ascending */
    double makespan = 0.0;
    for (uint32_t k = 0; k < ntiles; k++) {
        heap[0].t += tile_cycles[k];
        if (heap[0].t > makespan)
            makespan = heap[0].t;
        sift_down(heap, spes, 0);
    }
    return makespan / m->clock_hz * 1e3;
}
