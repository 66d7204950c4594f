/* The 3D-DDA of Amanatides & Woo ("A fast voxel traversal algorithm for ray
 * tracing", Eurographics 1987), branch-free in 4-wide SIMD as in the paper's
 * Listing 1 (§3.3): x, y, z in lanes 0..2 of one vector each for the cell,
 * the next boundary distances (tMax), their spacing (tDelta) and the step.
 *
 * One step finds the smallest tMax by comparing with the lanes rotated (the
 * paper's rot3_1 / rot3_2), then adds step and tDelta on the lanes equal to
 * it: a ray through an edge or corner steps every tied axis at once instead
 * of stalling (the paper's compare picks no lane when all three tie). Lane 3
 * of tMax is NaN, so it is never equal to the minimum.
 *
 * Pitfalls handled: a ±0 direction component
 * has an infinite tMax and tDelta and no step, tested as == 0 so that -0
 * never steps the ray out of the grid; an origin on a slab plane with a zero
 * component decides by "inside the slab", never by a NaN; rays starting
 * outside the grid are clipped to its box and their entry cell clamped.
 * Used by the uniform grid and the hierarchical grid's sub-grids alike. */
#ifndef CELLRT_GRID_DDA_H
#define CELLRT_GRID_DDA_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "cell/simd.h"
#include "tracers/grid/grid.h"

/* A box of cells: what a DDA walks (the top grid, or one 8x8x8 sub-grid). */
struct dda_grid {
    v4f lo, hi;          /* box corners (lane 3 unused) */
    v4f cell_size, inv_cell_size;
    v4i res;             /* cells per axis */
    v4i stride;          /* linear index step per axis: (1, rx, rx*ry, 0) */
    const uint8_t *bbits; /* one bit per GRID_BLOCK^3 block, or NULL: no block skipping */
    v4i bstride;         /* block index step per axis */
    uint64_t *jumps;     /* where block jumps are counted */
};

#define DDA_BLOCK GRID_BLOCK /* cells per axis of a block */

/* A ray's walk through a dda_grid. */
struct dda {
    v4f tmax;        /* distance to the cell's far boundary per axis; lane 3 NaN */
    v4f tdelta;      /* distance between boundaries per axis */
    v4i cell;        /* cell coordinates */
    v4i step;        /* +1 / -1 per axis, 0 for a zero component */
    v4i just_out;    /* the first coordinate outside the grid in the step direction */
    int32_t index;   /* linear index of cell */
    /* The change of index for each set of axes stepped together (bit i =
     * axis i): a table lookup instead of a horizontal sum keeps the step's
     * dependency chain short. */
    int32_t index_step[8];
    v4f inv;             /* 1 / direction */
    /* Empty-block skipping (set only when the grid has block bits): */
    v4f inv_tdelta;      /* cells per unit of t along each axis */
    v4i block_entry;     /* cell & 3 when a step enters a new block (-1: never) */
    int32_t bindex;      /* linear index of the cell's block */
    int32_t bindex_step[8];
};

enum dda_result {
    DDA_FOUND, /* stopped in a non-empty cell (d->index) */
    DDA_LIMIT, /* the cell holds the limit distance: a candidate is final, or the ray ended */
    DDA_OUT,   /* left the grid */
};

static inline struct dda_grid dda_grid_make(const float lo[3], const float hi[3],
                                            const int32_t res[3])
{
    struct dda_grid g;
    g.lo = v4f_set(lo[0], lo[1], lo[2], 0.0f);
    g.hi = v4f_set(hi[0], hi[1], hi[2], 0.0f);
    g.res = v4i_set(res[0], res[1], res[2], 1);
    v4f ext = v4f_sub(g.hi, g.lo);
    v4f r = v4i_to_v4f(g.res);
    g.cell_size = v4f_div(ext, r);
    g.inv_cell_size = v4f_select(v4f_gt(ext, v4f_zero()), v4f_div(r, ext), v4f_zero());
    g.stride = v4i_set(1, res[0], res[0] * res[1], 0);
    g.bbits = NULL;
    g.bstride = v4i_zero();
    g.jumps = NULL;
    return g;
}

/* Turns on empty-block skipping: bbits has one bit per block of DDA_BLOCK^3
 * cells, bres blocks per axis; jumps are counted in *jumps. */
static inline void dda_grid_blocks(struct dda_grid *g, const uint8_t *bbits, const int32_t bres[3],
                                   uint64_t *jumps)
{
    g->bbits = bbits;
    g->bstride = v4i_set(1, bres[0], bres[0] * bres[1], 0);
    g->jumps = jumps;
}

/* fminf and fmaxf without libm's call: a NaN second argument gives a, as
 * fminf/fmaxf do, but a NaN first argument gives NaN (fminf would give b).
 * dda_setup relies on that: a ray with a NaN tmin or tmax is refused. */
static inline float dda_fmin(float a, float b) { return b < a ? b : a; }
static inline float dda_fmax(float a, float b) { return b > a ? b : a; }

/* Bit index of a bit array (bit i of byte i / 8), read as the 32-bit
 * little-endian word that holds it: a shorter test than a byte's. Bit
 * arrays are therefore a whole number of words long. */
static inline bool dda_bit(const uint8_t *bits, int32_t index)
{
    uint32_t word;
    memcpy(&word, bits + (((uint32_t)index >> 5) << 2), sizeof word);
    return (word >> ((uint32_t)index & 31u)) & 1u;
}

/* The 8 sums of any subset of a vector's x, y, z lanes, subset bit i = lane
 * i: what the index moves by when those axes step together. */
static inline void dda_subset_sums(int32_t out[8], v4i v)
{
    int32_t x = v4i_extract(v, 0), y = v4i_extract(v, 1), z = v4i_extract(v, 2);
    v4i lo = v4i_set(0, x, y, x + y);
    v4i_storeu(out, lo);
    v4i_storeu(out + 4, v4i_add(lo, v4i_splat(z)));
}

/* The direction-dependent terms of a walk (everything but the position),
 * given inv = 1 / dir. */
static inline void dda_direction_inv(struct dda *d, const struct dda_grid *g, v4f dir, v4f inv)
{
    v4b zero = v4f_eq(dir, v4f_zero());
    v4f inf = v4f_splat(INFINITY);
    d->inv = inv;
    d->tdelta = v4f_select(zero, inf, v4f_mul(g->cell_size, v4f_abs(inv)));
    v4i up = v4i_splat(1), down = v4i_splat(-1);
    d->step = v4i_select(zero, v4i_zero(), v4i_select(v4f_signbit(dir), down, up));
    d->step = v4i_insert(d->step, 3, 0);
    d->just_out = v4i_select(v4i_gt(d->step, v4i_zero()), g->res, down);
    d->just_out = v4i_insert(d->just_out, 3, INT32_MIN);
    dda_subset_sums(d->index_step, v4i_mullo(d->step, g->stride));
    if (!g->bbits)
        return;
    dda_subset_sums(d->bindex_step, v4i_mullo(d->step, g->bstride));
    d->inv_tdelta = v4f_select(zero, v4f_zero(), v4f_mul(v4f_abs(dir), g->inv_cell_size));
    d->block_entry = v4i_select(v4i_gt(d->step, v4i_zero()), v4i_zero(), v4i_splat(DDA_BLOCK - 1));
    d->block_entry = v4i_select(v4i_eq(d->step, v4i_zero()), v4i_splat(-1), d->block_entry);
    d->block_entry = v4i_insert(d->block_entry, 3, -1);
}

/* The direction-dependent terms of a walk. */
static inline void dda_direction(struct dda *d, const struct dda_grid *g, v4f dir)
{
    dda_direction_inv(d, g, dir, v4f_div(v4f_splat(1.0f), dir));
}

/* The block index of the current cell. */
static inline void dda_block_index(struct dda *d, const struct dda_grid *g)
{
    if (!g->bbits) {
        d->bindex = 0;
        return;
    }
    d->bindex = v4i_hsum(v4i_mullo(v4i_sra(d->cell, GRID_BLOCK_SHIFT), g->bstride));
}

/* The far-boundary distances of the current cell, from scratch (no drift);
 * inv = 1 / dir. */
static inline v4f dda_boundaries(const struct dda_grid *g, const struct dda *d, v4f org, v4f dir,
                                 v4f inv)
{
    v4i far = v4i_add(d->cell, v4i_and(v4b_as_v4i(v4i_gt(d->step, v4i_zero())), v4i_splat(1)));
    v4f plane = v4f_madd(v4i_to_v4f(far), g->cell_size, g->lo);
    v4f t = v4f_mul(v4f_sub(plane, org), inv);
    /* 0 x inf (an origin on the wall, a denormal component whose 1 / d
     * overflows): the ray is on that wall at 0, as in dda_entry(). Left NaN,
     * no lane of the walk's step would be the nearest and it never moved:
     * an extreme-ray test hung on it. */
    t = v4f_select(v4f_eq(t, t), t, v4f_zero());
    t = v4f_select(v4f_eq(dir, v4f_zero()), v4f_splat(INFINITY), t);
    return v4f_insert(t, 3, NAN);
}

/* Clips the ray org + t dir, t in [tmin, tmax], to the grid's box and sets up
 * the walk at its entry cell. Returns false if the ray misses the box (or its
 * direction is zero or not a number); *t0 and *t1 receive the clipped range. */
static inline bool dda_setup(struct dda *d, const struct dda_grid *g, v4f org, v4f dir,
                             float tmin, float tmax, float *t0, float *t1)
{
    v4b zero = v4f_eq(dir, v4f_zero());
    /* A zero or non-finite direction, or a non-finite origin, meets nothing:
     * the horizontal min/max below would drop a NaN lane and leave a walk
     * that never moves. */
    if ((v4b_movemask(zero) & 7) == 7 ||
        (v4b_movemask(v4b_and(v4f_isfinite(dir), v4f_isfinite(org))) & 7) != 7)
        return false;
    v4f inv = v4f_div(v4f_splat(1.0f), dir);
    v4f ta = v4f_mul(v4f_sub(g->lo, org), inv), tb = v4f_mul(v4f_sub(g->hi, org), inv);
    v4f tn = v4f_min(ta, tb), tf = v4f_max(ta, tb);
    /* A zero component: inside its slab for all t, or never. */
    v4b inside = v4b_and(v4f_ge(org, g->lo), v4f_le(org, g->hi));
    v4f inf = v4f_splat(INFINITY), ninf = v4f_splat(-INFINITY);
    tn = v4f_select(zero, v4f_select(inside, ninf, inf), tn);
    tf = v4f_select(zero, v4f_select(inside, inf, ninf), tf);
    tn = v4f_insert(tn, 3, -INFINITY);
    tf = v4f_insert(tf, 3, INFINITY);
    float enter = dda_fmax(tmin, v4f_hmax(tn)), leave = dda_fmin(tmax, v4f_hmin(tf));
    if (!(enter <= leave))
        return false;
    *t0 = enter;
    *t1 = leave;
    dda_direction_inv(d, g, dir, inv);
    v4f p = v4f_select(zero, org, v4f_madd(dir, v4f_splat(enter), org));
    v4i hi_cell = v4i_sub(g->res, v4i_splat(1));
    d->cell = v4i_clamp(v4f_floor_v4i(v4f_clamp(v4f_mul(v4f_sub(p, g->lo), g->inv_cell_size),
                                                v4f_splat(-1.0f), v4f_splat(4096.0f))),
                        v4i_zero(), hi_cell);
    d->cell = v4i_insert(d->cell, 3, 0);
    d->index = v4i_hsum(v4i_mullo(d->cell, g->stride));
    dda_block_index(d, g);
    d->tmax = dda_boundaries(g, d, org, dir, inv);
    return true;
}

/* Places a walk whose direction terms are set at the cell of g holding the
 * point org + t dir (clamped into g): how a walk enters a sub-grid whose box
 * the ray is known to cross from t on. */
static inline void dda_enter(struct dda *d, const struct dda_grid *g, v4f org, v4f dir, float t)
{
    v4f p = v4f_madd(dir, v4f_splat(t), org);
    p = v4f_select(v4f_eq(dir, v4f_zero()), org, p);
    d->cell = v4i_clamp(v4f_floor_v4i(v4f_clamp(v4f_mul(v4f_sub(p, g->lo), g->inv_cell_size),
                                                v4f_splat(-1.0f), v4f_splat(4096.0f))),
                        v4i_zero(), v4i_sub(g->res, v4i_splat(1)));
    d->cell = v4i_insert(d->cell, 3, 0);
    d->index = v4i_hsum(v4i_mullo(d->cell, g->stride));
    d->tmax = dda_boundaries(g, d, org, dir, d->inv);
}

/* Where the ray entered the current cell: the farthest of its near walls,
 * from the walls themselves. tMax - tDelta would cancel: for a tiny
 * direction component both are huge (~1e6) and their difference is off by
 * whole ulps (0.25 and more), enough to place the entry behind the cell's
 * exit. A zero component has no near wall. */
static inline float dda_entry(const struct dda_grid *g, const struct dda *d, v4f org, v4f dir)
{
    v4i down = v4b_as_v4i(v4i_lt(d->step, v4i_zero()));
    v4i near = v4i_add(d->cell, v4i_and(down, v4i_splat(1)));
    v4f plane = v4f_madd(v4i_to_v4f(near), g->cell_size, g->lo);
    v4f t = v4f_mul(v4f_sub(plane, org), d->inv);
    /* 0 x inf (an origin on the wall, a denormal component): on the wall at 0. */
    t = v4f_select(v4f_eq(t, t), t, v4f_zero());
    t = v4f_select(v4f_eq(dir, v4f_zero()), v4f_splat(-INFINITY), t);
    t = v4f_insert(t, 3, -INFINITY);
    return v4f_hmax(t);
}

/* The distance at which the ray leaves the current cell. */
static inline float dda_exit(const struct dda *d)
{
    v4f m = v4f_min(v4f_min(d->tmax, v4f_rotxyz1(d->tmax)), v4f_rotxyz2(d->tmax));
    return v4f_extract(m, 0);
}

/* Crosses the current block (GRID_BLOCK^3 cells), which holds no triangles,
 * in one jump: the
 * block's exit distance is where the first axis reaches the block's far
 * wall; every axis then advances by the cell walls it crosses before that.
 * Returns DDA_LIMIT if the limit lies inside the block, else -1. */
static inline int dda_jump(struct dda *d, const struct dda_grid *g, v4f limit)
{
    v4i c3 = v4i_and(d->cell, v4i_splat(DDA_BLOCK - 1));
    v4b up = v4i_gt(d->step, v4i_zero()), still = v4i_eq(d->step, v4i_zero());
    /* Cell walls left inside the block along each axis. */
    v4i k = v4i_select(up, v4i_sub(v4i_splat(DDA_BLOCK - 1), c3), c3);
    v4f inf = v4f_splat(INFINITY);
    v4f wall = v4f_select(v4i_eq(k, v4i_zero()), d->tmax,
                          v4f_madd(v4i_to_v4f(k), d->tdelta, d->tmax));
    wall = v4f_insert(v4f_select(still, inf, wall), 3, NAN);
    v4f m = v4f_min(v4f_min(wall, v4f_rotxyz1(wall)), v4f_rotxyz2(wall));
    if (!(v4f_extract(m, 0) < v4f_extract(limit, 0)))
        return DDA_LIMIT;
    /* Walls crossed before the exit; the exit axes cross the block's wall too. */
    v4f cross = v4f_mul(v4f_sub(m, d->tmax), d->inv_tdelta);
    v4i n = v4i_add(v4f_floor_v4i(v4f_clamp(cross, v4f_splat(-1.0f), v4f_splat(DDA_BLOCK))),
                    v4i_splat(1));
    n = v4i_clamp(n, v4i_zero(), k);
    n = v4i_select(v4f_le(wall, m), v4i_add(k, v4i_splat(1)), n);
    n = v4i_insert(v4i_select(still, v4i_zero(), n), 3, 0);
    v4i moved = v4i_mullo(d->step, n);
    d->cell = v4i_add(d->cell, moved);
    d->tmax = v4f_select(still, d->tmax, v4f_madd(v4i_to_v4f(n), d->tdelta, d->tmax));
    d->tmax = v4f_insert(d->tmax, 3, NAN);
    d->index += v4i_hsum(v4i_mullo(moved, g->stride));
    dda_block_index(d, g);
    return -1;
}

/* Jumps across empty blocks until the walk is in a block with triangles;
 * returns DDA_LIMIT or DDA_OUT if it ends first, else -1. */
static inline int dda_skip_empty(struct dda *d, const struct dda_grid *g, v4f limit)
{
    while (!dda_bit(g->bbits, d->bindex)) {
        if (dda_jump(d, g, limit) == DDA_LIMIT)
            return DDA_LIMIT;
        (*g->jumps)++;
        if (v4b_any(v4i_eq(d->cell, d->just_out)))
            return DDA_OUT;
    }
    return -1;
}

/* A walk's working set while it steps, held in locals (registers): the
 * moving part, and copies of the direction terms a step reads. In struct
 * dda the moving part would be stored and reloaded every step, because the
 * bit array's loads may alias it, which adds store-forwarding latency to
 * the step's dependency chain. */
struct dda_pos {
    v4f tmax;
    v4i cell;
    int32_t index, bindex;
    v4f tdelta;
    v4i step;
    v4i last; /* the last coordinate inside the grid in the step direction */
};

static inline __attribute__((always_inline)) struct dda_pos dda_pos_get(const struct dda *d)
{
    return (struct dda_pos){.tmax = d->tmax, .cell = d->cell, .index = d->index,
                            .bindex = d->bindex, .tdelta = d->tdelta, .step = d->step,
                            .last = v4i_sub(d->just_out, d->step)};
}

/* Writes the moving part back. */
static inline __attribute__((always_inline)) void dda_pos_put(struct dda *d, struct dda_pos p)
{
    d->tmax = p.tmax;
    d->cell = p.cell;
    d->index = p.index;
    d->bindex = p.bindex;
}

/* One step of a walk that has not stopped: the axes to step are those whose
 * tMax is no larger than either other (two compares against the rotated
 * lanes, in parallel, as in Listing 1); the current cell holds the limit when
 * a stepped axis's tMax reaches it. On entering a block without triangles
 * the walk jumps across it. Returns the walk's end, or -1 to go on. */
static inline __attribute__((always_inline)) int dda_step(struct dda_pos *p, struct dda *d,
                                                         const struct dda_grid *g,
                                                         const uint8_t *bits, v4f limit,
                                                         bool blocks)
{
    v4f t = p->tmax;
    v4b axis = v4b_and(v4f_le(t, v4f_rotxyz1(t)), v4f_le(t, v4f_rotxyz2(t)));
    /* One branch for both ends: the limit is in this cell, or a step would
     * leave the grid (the limit first). */
    v4b at_limit = v4f_ge(t, limit);
    if (v4b_any(v4b_and(axis, v4b_or(at_limit, v4i_eq(p->cell, p->last)))))
        return v4b_any(v4b_and(axis, at_limit)) ? DDA_LIMIT : DDA_OUT;
    /* The sum is made on every lane, beside the compares, and then picked:
     * the select is shorter than an and followed by the add on the chain
     * that carries tMax from step to step. */
    p->tmax = v4f_select(axis, v4f_add(t, p->tdelta), t);
    p->cell = v4i_add(p->cell, v4i_and(p->step, v4b_as_v4i(axis)));
    p->index += d->index_step[v4b_movemask(axis) & 7];
    if (blocks) {
        int entered = v4b_movemask(v4b_and(axis, v4i_eq(v4i_and(p->cell, v4i_splat(DDA_BLOCK - 1)),
                                                        d->block_entry))) & 7;
        if (entered) {
            p->bindex += d->bindex_step[entered];
            dda_pos_put(d, *p);
            int r = dda_skip_empty(d, g, limit);
            *p = dda_pos_get(d);
            if (r >= 0)
                return r;
        }
    }
    return dda_bit(bits, p->index) ? DDA_FOUND : -1;
}

/* How every walk starts: the current cell is tested unless it has been
 * visited, and a walk that starts in an empty block crosses it at once and
 * tests the cell it lands in. Returns the walk's end, or -1 to go on. */
static inline int dda_start(struct dda *d, const struct dda_grid *g, const uint8_t *bits,
                            v4f limit, bool test_current)
{
    if (test_current && dda_bit(bits, d->index))
        return DDA_FOUND;
    if (g->bbits && !dda_bit(g->bbits, d->bindex)) {
        int r = dda_skip_empty(d, g, limit);
        if (r >= 0)
            return r;
        if (dda_bit(bits, d->index))
            return DDA_FOUND;
    }
    return -1;
}

/* Walks to the next non-empty cell of bits. The current cell is tested first
 * unless it has been visited; the walk stops in the cell that holds t_limit
 * (the nearest candidate, or the ray's end) and when it leaves the grid.
 * Adds the cells stepped to *steps. */
static inline enum dda_result dda_walk(struct dda *d, const struct dda_grid *g,
                                       const uint8_t *bits, float t_limit, bool test_current,
                                       uint64_t *steps)
{
    v4f limit = v4f_splat(t_limit);
    int r = dda_start(d, g, bits, limit, test_current);
    if (r >= 0)
        return (enum dda_result)r;
    uint64_t n = 0;
    struct dda_pos p = dda_pos_get(d);
    /* Two loops, so that the common walk without block bits tests nothing
     * for them per step. */
    if (g->bbits)
        do
            n++;
        while ((r = dda_step(&p, d, g, bits, limit, true)) < 0);
    else
        do
            n++;
        while ((r = dda_step(&p, d, g, bits, limit, false)) < 0);
    dda_pos_put(d, p);
    /* A stop at the limit did not step. */
    *steps += n - (r == DDA_LIMIT);
    return (enum dda_result)r;
}

/* Steps two walks together until one of them ends. */
static inline __attribute__((always_inline)) void dda_steps2(struct dda *a, struct dda *b,
                                                           const struct dda_grid *g,
                                                           const uint8_t *bits, v4f la, v4f lb,
                                                           int *xa, int *xb, uint64_t *steps,
                                                           bool blocks)
{
    uint64_t n = 0;
    struct dda_pos pa = dda_pos_get(a), pb = dda_pos_get(b);
    int ra = *xa, rb = *xb;
    while (ra < 0 && rb < 0) {
        ra = dda_step(&pa, a, g, bits, la, blocks);
        rb = dda_step(&pb, b, g, bits, lb, blocks);
        n += 2;
    }
    /* Only the last round can stop at a limit, which did not step. */
    if (n)
        n -= (uint64_t)(ra == DDA_LIMIT) + (uint64_t)(rb == DDA_LIMIT);
    dda_pos_put(a, pa);
    dda_pos_put(b, pb);
    *xa = ra;
    *xb = rb;
    *steps += n;
}

/* Starts the next of the walks d[*next..n-1] that does not end at once;
 * those that do are reported to ended(). Returns its index, or -1. */
static inline __attribute__((always_inline)) int
dda_start_next(struct dda *const *d, const float *limit, const bool *test_current, unsigned n,
               unsigned *next, const struct dda_grid *g, const uint8_t *bits,
               void (*ended)(void *, unsigned, enum dda_result), void *ctx)
{
    while (*next < n) {
        unsigned k = (*next)++;
        int r = dda_start(d[k], g, bits, v4f_splat(limit[k]), test_current[k]);
        if (r < 0)
            return (int)k;
        ended(ctx, k, (enum dda_result)r);
    }
    return -1;
}

/* Walks d[0..n-1] each to its next non-empty cell (as n dda_walk calls:
 * same cells, same ends, same steps), two at a time, and calls
 * ended(ctx, k, result) as each walk k ends, in the order they end, so
 * that the caller can issue each walk's load while the others go on. Each
 * step of a walk is one long dependency chain (the SPU hid its latency by
 * instruction scheduling, §3.3); on an out-of-order CPU the other walk's
 * chain fills the gaps. A walk that ends is replaced by the next at once
 * (finishing its partner alone first was no faster:
 * results/notes/measurements.md). */
static inline __attribute__((always_inline)) void
dda_walk_all(struct dda *const *d, const float *limit, const bool *test_current, unsigned n,
             const struct dda_grid *g, const uint8_t *bits, uint64_t *steps,
             void (*ended)(void *, unsigned, enum dda_result), void *ctx)
{
    unsigned next = 0;
    int a = dda_start_next(d, limit, test_current, n, &next, g, bits, ended, ctx);
    int b = dda_start_next(d, limit, test_current, n, &next, g, bits, ended, ctx);
    while (a >= 0 && b >= 0) {
        int xa = -1, xb = -1;
        v4f la = v4f_splat(limit[a]), lb = v4f_splat(limit[b]);
        if (g->bbits)
            dda_steps2(d[a], d[b], g, bits, la, lb, &xa, &xb, steps, true);
        else
            dda_steps2(d[a], d[b], g, bits, la, lb, &xa, &xb, steps, false);
        if (xa >= 0) {
            ended(ctx, (unsigned)a, (enum dda_result)xa);
            a = dda_start_next(d, limit, test_current, n, &next, g, bits, ended, ctx);
        }
        if (xb >= 0) {
            ended(ctx, (unsigned)b, (enum dda_result)xb);
            b = dda_start_next(d, limit, test_current, n, &next, g, bits, ended, ctx);
        }
    }
    int last = a >= 0 ? a : b;
    if (last >= 0)
        ended(ctx, (unsigned)last, dda_walk(d[last], g, bits, limit[last], false, steps));
}

#endif
