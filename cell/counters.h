/* Per-worker event counters, summed per render.
 *
 * The runtime counts its own events (DMA, atomic unit, software cache); the
 * tracers count theirs through the same struct (cells stepped, triangle
 * tests, rays per depth). Every field is a uint64_t so sums are generic, and
 * one X-list gives each counter its JSON key and its description. Counts are
 * deterministic for a given scene, options and tile order: the cost model and
 * CI performance tracking read them. */
#ifndef CELLRT_COUNTERS_H
#define CELLRT_COUNTERS_H

#include <stdint.h>

/* Depths 0 .. DEPTH_MAX can be counted (and rendered). */
#define DEPTH_MAX 32
#define DEPTH_SLOTS (DEPTH_MAX + 1)

/* X(name, description) */
#define SPE_COUNTER_LIST(X)                                                              \
    X(dma_gets, "DMA get commands (a list counts once)")                                 \
    X(dma_puts, "DMA put commands")                                                      \
    X(dma_list_elems, "elements of DMA list commands")                                   \
    X(dma_get_bytes, "bytes moved by DMA gets")                                          \
    X(dma_put_bytes, "bytes moved by DMA puts")                                          \
    X(dma_bulk_bytes, "bytes beyond the first 16 of each DMA command (a list is one)")   \
    X(dma_waits, "tag-group waits")                                                      \
    X(dma_exposed, "DMA commands whose latency a wait exposed (first of each wait)")     \
    X(dma_overlapped, "DMA commands completed in the shadow of another at a wait")       \
    X(atomic_loads, "128-byte atomic line loads (getllar)")                              \
    X(atomic_exposed, "line loads whose latency a wait exposed")                          \
    X(atomic_overlapped, "line loads completed in the shadow of another")                \
    X(atomic_adds, "atomic fetch-and-add on main memory")                                \
    X(swc_hits, "software-cache hits")                                                   \
    X(swc_misses, "software-cache misses (each a 128-byte line DMA)")                    \
    X(tiles, "tiles rendered (or ray chunks traced)")                                    \
    X(rays, "rays traced, shadow rays included")                                         \
    X(rays_shadow, "shadow rays")                                                        \
    X(rays_reflect, "reflection rays")                                                   \
    X(rays_refract, "refraction rays")                                                   \
    X(hits, "rays that hit a triangle")                                                  \
    X(cells_stepped, "top-level grid cells stepped by the DDA")                          \
    X(subcells_stepped, "sub-grid cells stepped (hgrid)")                                \
    X(block_jumps, "empty 8x8x8 blocks of cells crossed in one DDA jump")                \
    X(cells_visited, "non-empty cells whose triangles were intersected")                 \
    X(box_tests, "rays tested against the box of a cell's triangles (ours)")              \
    X(box_culls, "cell visits skipped: the ray missed the box of the cell's triangles")   \
    X(walk_ons, "rays walked on past a cell with nothing to test, same iteration (ours)") \
    X(tri_tests, "ray-triangle tests (one ray against one triangle)")                    \
    X(packet_tests, "one-ray-against-four-triangle SIMD tests")                          \
    X(microcache_lookups, "micro-cache lookups (paper 3.5)")                             \
    X(microcache_hits, "micro-cache hits")                                               \
    X(direct_secondary_hits, "secondary rays resolved in their start cell (paper 3.7)")  \
    X(node_visits, "BIH nodes visited (per packet or ray)")                              \
    X(leaf_visits, "BIH leaves intersected")                                             \
    X(packets, "ray packets traced")                                                     \
    X(ls_high_water, "local-store bytes in use at the worst moment (max, not sum)")

/* Counters of one worker, or their sum. */
struct spe_counters {
#define SPE_COUNTER_FIELD(name, text) uint64_t name;
    SPE_COUNTER_LIST(SPE_COUNTER_FIELD)
#undef SPE_COUNTER_FIELD
    uint64_t rays_per_depth[DEPTH_SLOTS];         /* camera, reflection and refraction rays */
    uint64_t lanes_active_per_depth[DEPTH_SLOTS]; /* packet tracers: active lanes traced */
    uint64_t lanes_total_per_depth[DEPTH_SLOTS];  /* packet tracers: lanes of those packets */
};

/* sum += c; ls_high_water takes the maximum. */
void counters_add(struct spe_counters *sum, const struct spe_counters *c);

/* d = a - b (for per-tile deltas); ls_high_water is a's. */
void counters_sub(struct spe_counters *d, const struct spe_counters *a,
                  const struct spe_counters *b);

/* Number of named scalar counters, and the name and description of the i-th. */
unsigned counters_count(void);
const char *counters_name(unsigned i);
const char *counters_text(unsigned i);
uint64_t counters_get(const struct spe_counters *c, unsigned i);

#endif
