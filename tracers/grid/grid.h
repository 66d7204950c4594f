/* The uniform grid of the streamed single-ray tracer (paper §3.1-3.7):
 * the data layout the host build writes and the worker program reads.
 *
 * Main memory holds, per grid:
 *   cells    one 16-byte struct grid_cell per cell, in x-fastest order;
 *            eight share a 128-byte line, so one atomic line load (getllar,
 *            §3.4) returns the record of the cell asked for;
 *   packets  the triangles of every non-empty cell, as packets of four in
 *            structure-of-arrays form (struct grid_packet, 160 bytes; §3.6),
 *            each cell's packets contiguous, the last one padded with
 *            triangles that can never be hit (zero edges, prim HIT_NONE);
 *   bits     one bit per cell, set when the cell holds triangles: the array
 *            every worker keeps in its local store during traversal (§3.3,
 *            §3.8: ~100 KB, ~800 000 cells);
 *   bbits    one bit per block of 8x8x8 cells, set when any of them holds
 *            triangles: with it a walk crosses an empty block in one jump
 *            (empty-block skipping, beyond the paper: --block-skip; it did not
 *            pay on our scenes, so it is off by default).
 * The worker receives the effective addresses in struct grid_params. */
#ifndef CELLRT_GRID_H
#define CELLRT_GRID_H

#include <stdbool.h>
#include <stdint.h>

#include "cell/ea.h"
#include "cell/err.h"
#include "tracers/tracer.h"

struct scene;
struct tracer_desc;
struct build_stats;

#define GRID_DEFAULT_LAMBDA 4.0f        /* cells per triangle (cube-root rule) */
#define GRID_DEFAULT_MAX_CELLS 800000u  /* paper §3.8: the bit array's local-store limit */
#define GRID_MAX_RES 2048               /* cells per axis */
#define GRID_MIN_CELL_STEPS 16.0        /* float steps of the box's largest coordinate a cell
                                           spans at least (grid_build.c choose_resolution) */
#define GRID_PAD_STEPS 2.0              /* and the cell padding spans at least (grid_pad_floor) */
#define GRID_CELL_PAD 1e-3f             /* cells are padded by this fraction in insertion */
/* Empty-block skipping tests blocks of GRID_BLOCK^3 cells (8^3 was a little
 * faster than 4^3: results/notes/measurements.md). */
#define GRID_BLOCK_SHIFT 3
#define GRID_BLOCK (1 << GRID_BLOCK_SHIFT)

/* A cell's record: what the line load of §3.4 fetches (16 bytes). */
struct grid_cell {
    uint32_t ntris;    /* triangles in the cell, in ceil(ntris / 4) packets */
    uint32_t box;      /* the box of its triangles inside the cell (a box code, below) */
    ea_t packets;      /* the first packet (0 when empty) */
};

static inline uint32_t grid_cell_npackets(const struct grid_cell *c) { return (c->ntris + 3) / 4; }

/* Cell boxes (ours, beyond the paper; --no-cell-boxes turns them off): a
 * cell's record carries the bounding box of its triangles' parts inside the
 * cell (each bounded by its plane within the cell, so a slanted one adds
 * little more than what lies there), in sixteenths of the cell per axis. A ray that misses it is
 * not intersected with the cell's triangles and their DMA is not made; the
 * record line brings the box for free. A box code holds in byte a (a = x,
 * y, z) lo in the low and hi in the high nibble: the box spans [lo, hi + 1]
 * sixteenths of the cell along axis a. The build pads it (GRID_BOX_MARGIN of
 * the cell and a few ulps of the coordinates), rounds it outwards and clamps
 * it to the cell; the ray's test widens it by the margin again, so that
 * rounding never culls a triangle the ray reaches. */
#define GRID_BOX_STEPS 16
#define GRID_BOX_MARGIN (1.0f / 64.0f)
#define GRID_BOX_FULL 0x00f0f0f0u /* the whole cell */

/* Four triangles, structure of arrays (160 bytes): for the Möller-Trumbore
 * test v0 and the edges e1 = v1 - v0, e2 = v2 - v0; for the watertight test
 * (--watertight) the three vertices, in the same slots (v0, v1, v2). */
struct grid_packet {
    _Alignas(16) float v0[3][4];
    float e1[3][4];
    float e2[3][4];
    uint32_t prim[4];
};

/* What a worker needs to traverse the grid: its parameter block (one DMA). */
struct grid_params {
    _Alignas(16) float lo[4];       /* grid box corner (lane 3 unused) */
    float cell_size[4];             /* per axis */
    float inv_cell_size[4];
    float hi[4];                    /* grid box far corner */
    int32_t res[4];                 /* cells per axis (lane 3: 1) */
    uint32_t ncells;
    uint32_t bits_bytes;            /* ncells / 8 rounded up to 16 */
    uint32_t watertight;            /* packets hold v0, v1, v2 */
    uint32_t pad;
    ea_t cells;                     /* struct grid_cell[ncells], 128-byte aligned */
    ea_t bits;                      /* bit array, 128-byte aligned */
    int32_t bres[4];                /* blocks of GRID_BLOCK^3 cells per axis (lane 3: 1) */
    uint32_t bbits_bytes;           /* one bit per block, rounded up to 16 */
    uint32_t pad2;
    ea_t bbits;                     /* block bit array: set when a block holds triangles */
};

/* The host-side grid. */
struct grid {
    struct grid_params p;
    struct grid_cell *cells;
    struct grid_packet *packets;
    uint8_t *bits;
    uint8_t *bbits;
    uint64_t npackets;
    uint64_t refs;                  /* triangle references over all cells */
    uint32_t nonempty;              /* non-empty cells */
    uint32_t nblocks, nonempty_blocks;
    uint32_t max_tris;              /* most triangles in one cell */
    bool cell_limited;              /* the cube-root rule asked for more cells than the limit */
};

/* The float32 spacing at the largest coordinate of p's box (its lo, hi):
 * no cell, nor sub-cell of the hgrid, is narrower than GRID_MIN_CELL_STEPS
 * of it. */
double grid_coord_step(const struct grid_params *p);

/* The least padding of a cell in insertion and in its box code:
 * GRID_PAD_STEPS float steps. Far from the origin GRID_CELL_PAD of a cell
 * is less than one step, and a triangle whose vertex lay on a cell wall
 * was missed by the cell the DDA computed for it (watertight rays escaped
 * a sphere 1e-3 wide at distance 100). */
float grid_pad_floor(const struct grid_params *p);

/* How far a cell of width size is padded in insertion and in its box code
 * (an hgrid sub-cell: by its top cell's): GRID_CELL_PAD of it, or
 * pad_floor where that is more. */
static inline float grid_cell_pad(float size, float pad_floor)
{
    float pad = GRID_CELL_PAD * size;
    return pad > pad_floor ? pad : pad_floor;
}

/* Builds a grid over s (host side, "PPU"); records its phases in stats
 * (may be NULL). */
enum err_status grid_build(const struct scene *s, const struct tracer_desc *desc, struct grid *g,
                           struct build_stats *stats, struct err *e);

/* The separating-axis test of a triangle against the box centre +- half
 * (Akenine-Möller 2001): true if they overlap. */
int grid_tri_box_overlap(const float *centre, const float *half, const float (*tri)[3]);

/* A grid's cells as insertion sees them: origin, cell size and its
 * inverse, cells per axis, and the padding of a cell (grid_cell_pad). The
 * top grid and an hgrid sub-grid (8x8x8 cells, padded as its top cell)
 * insert through it alike. */
struct grid_space {
    float lo[3], cs[3], inv[3], pad[3];
    int32_t res[3];
};

/* The cells of g that triangle v overlaps: the cells of its padded bounds;
 * where those span more than one row (or reach out of g), each cell not
 * clearly off the triangle's plane is tested by grid_tri_box_overlap.
 * Writes up to cap cell indices (x + res x (y + res y z)) to out, in that
 * order, and returns how many there are (more than cap: call again with
 * room for them). */
uint32_t grid_tri_cells(const float (*v)[3], const struct grid_space *g, uint32_t *out,
                        uint32_t cap);

/* Writes triangle t of s into lane k of packet p (v0 and edges, or the
 * three vertices for the watertight test). */
void grid_pack(struct grid_packet *p, int k, const struct scene *s, uint32_t t, bool watertight);

/* The box code (above) of the triangles in packets p[0..npackets-1]
 * (padding lanes skipped; packed for the watertight test or not) inside the
 * cell at lo of the given size, padded by at least pad_floor. */
uint32_t grid_box_code(const struct grid_packet *p, uint32_t npackets, bool watertight,
                       const float lo[3], const float size[3], float pad_floor);

/* Makes lane k of p a triangle that can never be hit: collapsed to one point
 * outside the grid (a zero determinant in either test). */
void grid_pad_lane(struct grid_packet *p, int k, const struct grid_params *gp);

/* Bytes of main memory the grid occupies. */
uint64_t grid_bytes(const struct grid *g);

void grid_free(struct grid *g);

#endif
