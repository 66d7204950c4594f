/* The hierarchical grid (paper §3.8): the uniform grid of tracers/grid/,
 * whose cells holding more than a threshold of triangles hold an 8x8x8
 * sub-grid over their box. It runs on the grid tracer's pipeline; only the
 * cell visit differs (tracers/grid/grid_trace.c).
 *
 * Main memory, per hierarchical grid:
 *   bits      the top grid's bit array, as in grid (in every worker's local store);
 *   ranks     uint32_t per 512 top cells: the non-empty cells before it, so a
 *             worker finds a cell's record from the bit array alone (in local
 *             store too: 4 bytes per 512 cells);
 *   records   one 128-byte struct hgrid_record per non-empty top cell, in cell
 *             order: the one atomic line load of §3.4 brings the whole record;
 *   subcells  for each sub-grid, the struct grid_cell of its non-empty
 *             sub-cells in sub-cell order (eight per 128-byte line);
 *   packets   triangle packets of plain cells (the top grid's) and of
 *             sub-cells.
 *
 * struct hgrid_record, byte by byte:
 *    0..63  mask      512 bits, bit (x + 8 y + 64 z) set when sub-cell
 *                     (x, y, z) holds triangles; all zero for a plain cell
 *   64..71  packets   plain cell: its first triangle packet
 *   72..79  subcells  sub-grid: the record of its first non-empty sub-cell
 *   80..83  ntris     triangles in the top cell
 *   84..87  npackets  plain cell: packets; sub-grid: 0
 *   88..91  nsub      sub-grid: non-empty sub-cells; plain cell: 0
 *   92..95  box       the box code of the cell's triangles (grid.h)
 *   96..127 unused
 * A sub-cell's record sits at subcells + 16 * (its rank among the mask's set
 * bits): everything needed to walk the sub-grid comes in the one line, and
 * the sub-cell's triangles take one more line load (its record) and their
 * DMA, as a top-level cell's do. A 128-byte line cannot also hold 512
 * sub-cells' counts. */
#ifndef CELLRT_HGRID_H
#define CELLRT_HGRID_H

#include <stddef.h>
#include <stdint.h>

#include "cell/ea.h"
#include "cell/err.h"
#include "tracers/grid/grid.h"

struct scene;
struct tracer_desc;

#define HGRID_SUB 8                    /* sub-cells per axis */
#define HGRID_SUBCELLS 512             /* HGRID_SUB^3 */
#define HGRID_RANK_BLOCK 512           /* top cells per rank-table entry */
/* Triangles above which a cell holds a sub-grid. 96 renders forest as fast
 * as lower thresholds and eye faster, and builds much faster than 24
 * (results/notes/measurements.md). */
#define HGRID_DEFAULT_THRESHOLD 96

/* A non-empty top cell: what its one line load brings (128 bytes). */
struct hgrid_record {
    _Alignas(128) uint64_t mask[8];
    ea_t packets;
    ea_t subcells;
    uint32_t ntris;
    uint32_t npackets;
    uint32_t nsub;
    uint32_t box;
    uint32_t pad[8];
};

/* What a worker needs besides struct grid_params. */
struct hgrid_params {
    _Alignas(16) ea_t records;   /* struct hgrid_record[nonempty] */
    ea_t ranks;                  /* uint32_t[rank_entries] */
    uint32_t rank_bytes;         /* a multiple of 16 */
    uint32_t threshold;
};

/* The host-side hierarchical grid. */
struct hgrid {
    struct grid top;             /* the top grid: params, bits, plain cells' packets */
    struct hgrid_params hp;
    struct hgrid_record *records;
    uint32_t *ranks;
    struct grid_cell *subcells;
    struct grid_packet *subpackets;
    uint64_t nsubcells, nsubpackets, subrefs;
    uint32_t nsubgrids;          /* top cells with a sub-grid */
    uint32_t nonempty;
    bool too_fine;               /* sub-cells would be narrower than GRID_MIN_CELL_STEPS float
                                    steps: no cell got a sub-grid */
};

/* Builds the hierarchy over s (host side); records its phases in stats
 * (may be NULL). */
enum err_status hgrid_build(const struct scene *s, const struct tracer_desc *desc,
                            struct hgrid *h, struct build_stats *stats, struct err *e);

/* Bytes of main memory the hierarchy occupies (what the workers read). */
uint64_t hgrid_bytes(const struct hgrid *h);

void hgrid_free(struct hgrid *h);

/* The rank of top cell `cell` among the non-empty cells (bits and ranks in
 * local store; bits is 16-byte aligned and a multiple of 16 bytes long). */
static inline uint32_t hgrid_rank(const uint8_t *bits, const uint32_t *ranks, uint32_t cell)
{
    uint32_t block = cell / HGRID_RANK_BLOCK, off = cell % HGRID_RANK_BLOCK, r = ranks[block];
    const uint8_t *b = bits + (size_t)block * (HGRID_RANK_BLOCK / 8);
    uint64_t word;
    for (uint32_t w = 0; w < off / 64; w++) {
        __builtin_memcpy(&word, b + 8 * w, 8);
        r += (uint32_t)__builtin_popcountll(word);
    }
    __builtin_memcpy(&word, b + 8 * (off / 64), 8);
    return r + (uint32_t)__builtin_popcountll(off % 64 ? word & ((1ull << (off % 64)) - 1ull) : 0);
}

/* The rank of sub-cell k among the set bits of a 512-bit mask. */
static inline uint32_t hgrid_subrank(const uint64_t mask[8], uint32_t k)
{
    uint32_t r = 0;
    for (uint32_t w = 0; w < k / 64; w++)
        r += (uint32_t)__builtin_popcountll(mask[w]);
    uint64_t low = k % 64 ? mask[k / 64] & ((1ull << (k % 64)) - 1ull) : 0;
    return r + (uint32_t)__builtin_popcountll(low);
}

#endif
