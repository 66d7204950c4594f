/* The streamed single-ray tracer over the uniform grid: the worker program
 * (paper §3.2-3.7, Figure 1), written against the emulated Cell runtime.
 *
 * A tile's rays live in a FIFO ring buffer in local store. Each iteration
 * takes up to eight rays and
 *   1. traverses each to its next non-empty cell (the SIMD DDA of §3.3 over
 *      the bit array in local store) and issues the atomic line load of that
 *      cell's record (§3.4), unless an earlier ray of the iteration already
 *      loads the same cell (the micro-cache, §3.5); a ray that misses the
 *      box of the cell's triangles (cell boxes, ours) walks on to its next
 *      cell and loads that record in the same iteration (walk-on, ours);
 *   2. gives each triangle list visited one buffer (rays in the same cell
 *      share it, the micro-cache again); hgrid loads the records of the
 *      sub-cells the rays stopped in, once per sub-cell;
 *   3. issues the DMA of each list's triangle packets into its buffer,
 *      under its own tag, so the loads overlap;
 *   4. "VisitVoxel": intersects each ray with its cell's packets, two per
 *      loop iteration (§3.6); a ray whose nearest hit lies beyond the cell is
 *      written back into the ring buffer;
 *   5. shades the finished rays (shared shading; materials and textures through
 *      the software cache), intersecting their secondary rays at once with the
 *      triangles of the cell they start in (§3.7) before writing them into
 *      the ring buffer.
 * When fewer than eight rays are left, a 4x2 block of primary rays is added
 * (§3.9: 4x2 is more coherent than a row of 8); when the tile has no more,
 * the last rays go through one at a time. Pixels accumulate in a local-store
 * tile that is written back by DMA. A ring buffer that fills up spills rays
 * to a per-worker area in main memory by DMA.
 *
 * The hierarchical grid (paper §3.8, tracers/hgrid/) runs this same
 * pipeline; only the cell visit differs. Its top cell's record line brings a
 * 512-bit sub-grid mask, the ray walks the 8x8x8 sub-grid in local store with
 * the same DDA, and the sub-cell it stops in has its record fetched by a
 * second line load before its triangles are loaded and intersected. A ray
 * with no hit in its sub-cell goes round again and resumes in the sub-grid.
 *
 * JOB_TRACE runs the same pipeline with rays read from main memory and their
 * nearest hits written back, without shading. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cell/atomic.h"
#include "cell/dma.h"
#include "cell/host_alloc.h"
#include "cell/sched.h"
#include "cell/simd.h"
#include "cell/spe.h"
#include "cell/swcache.h"
#include "scenes/scene.h"
#include "tracers/frame.h"
#include "tracers/grid/grid.h"
#include "tracers/grid/grid_dda.h"
#include "tracers/grid/grid_isect.h"
#include "tracers/grid/grid_trace.h"
#include "tracers/hgrid/hgrid.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"

#define PIPE_RAYS 8        /* rays per pipeline iteration (§3.2) */
#define MAX_TILE_PIXELS 1280 /* §3.9: the local store holds no larger pixel tile */
#define RING_RAYS 256      /* ray ring buffer in local store */
#define SLOT_PACKETS 48    /* triangle packets per triangle buffer (7.5 KiB) */
#define SPILL_RAYS 65536   /* rays a worker may spill to main memory */
#define TAG_REC 8u         /* tags 8..15: shading records; 0..7: triangle buffers */
#define TAG_SPILL 16u
#define TAG_IO 17u         /* JOB_TRACE rays and hits */
#define WALK_ON_ROUNDS 4   /* walk-on: line-load rounds per iteration at most */

/* Where a ray stands in its current top cell. */
enum ray_state {
    RS_UNTESTED = 0, /* the cell's triangles are still to be tested */
    RS_DONE = 1,     /* the cell is finished: step on */
    RS_SUB = 2,      /* hgrid: in the cell's sub-grid, to resume after sub-cell last_sub */
};

/* A ray in the ring buffer (128 bytes). */
struct gray {
    struct ray r;
    _Alignas(16) float tmax[4]; /* the DDA: far-boundary distances of the current cell */
    int32_t cell[4];            /* the DDA: cell coordinates; lane 3 the linear index */
    float t, u, v;              /* the nearest candidate so far */
    uint32_t prim;              /* HIT_NONE if none */
    float t1;                   /* where the ray leaves the grid */
    uint16_t state;             /* enum ray_state */
    uint16_t last_sub;          /* RS_SUB: the sub-cell visited last */
    uint32_t index;             /* JOB_TRACE: the ray's index in the batch */
    uint32_t pad;
};
_Static_assert(sizeof(struct gray) == 128, "two rays per 256 bytes of ring");

/* A triangle buffer and the triangle list it holds. */
struct slot {
    struct grid_packet *buf;   /* SLOT_PACKETS packets in local store */
    struct grid_cell list;     /* the list's record */
    int32_t cell, sub;         /* the top cell, and the sub-cell or -1 */
    uint32_t chunk;            /* which SLOT_PACKETS-sized chunk of the list is in buf */
    int loading;               /* a DMA into buf is outstanding under tag = slot index */
};

/* A box test's terms for one level of cells (the top grid, or a sub-grid):
 * a box code's step, a sixteenth of a cell; the widening pad, GRID_BOX_MARGIN
 * of a cell and some ulps of the grid's coordinates, so that a box side on
 * a cell wall never lies an ulp inside a ray that runs in the wall (the
 * build clamps the box to the cell); and step + pad. */
struct box_level {
    v4f step, pad, step_pad;
};

static struct box_level box_level_of(const struct dda_grid *g, v4f cell_size)
{
    v4f extent = v4f_max(v4f_abs(g->lo), v4f_abs(g->hi));
    float big = v4f_hmax(v4f_insert(extent, 3, 0.0f));
    struct box_level k;
    k.step = v4f_mul(cell_size, v4f_splat(1.0f / GRID_BOX_STEPS));
    k.pad = v4f_madd(cell_size, v4f_splat(GRID_BOX_MARGIN), v4f_splat(big * 0x1p-20f));
    k.step_pad = v4f_add(k.step, k.pad);
    return k;
}

/* One ray of the current iteration. */
struct lane {
    struct gray *g;            /* in the pool */
    uint16_t index;            /* its pool entry */
    struct dda d;              /* its top-level walk */
    int found;                 /* stopped in a non-empty top cell */
    int line;                  /* the lane whose line buffer holds that cell's record */
    int resolved;              /* has a triangle list to visit */
    int list;                  /* the slot whose buffer holds it */
    int32_t key;               /* which list: list_key(cell, sub-cell) */
    int32_t sub;               /* hgrid: the sub-cell, or -1 */
    struct grid_cell rec;      /* the list's record */
    float exit;                /* where the visited (sub-)cell ends */
    ea_t sub_rec;              /* hgrid: the sub-cell record's address */
    v4f sub_lo;                /* hgrid: the sub-cell's corner, for its box */
    bool misses_cell;          /* the ray misses the box of the cell's triangles */
    bool misses_sub;           /* hgrid: the ray misses the sub-cell's box (not visited) */
};

struct grid_worker {
    struct spe *spe;
    const struct job *job;
    const struct tracer_desc *desc;
    struct spe_counters *ctr;
    bool boxes;                /* cull visits by the cells' boxes (grid.h) */
    bool walk_on;              /* a lane with nothing to visit walks on in the iteration */
    struct box_level box_top, box_sub;
    struct grid_params *gp;    /* local store */
    struct hgrid_params *hp;   /* local store; NULL for the uniform grid */
    uint32_t *ranks;           /* local store: hgrid's rank table */
    struct dda_grid dg;
    uint8_t *bits;             /* local store: the bit array */
    uint8_t *bbits;            /* local store: the block bit array */
    struct gray *pool;         /* local store: the rays in flight */
    uint16_t *fifo;            /* local store: the ring buffer, indices into pool */
    uint16_t *free;            /* local store: unused pool entries */
    uint32_t head, count, nfree;
    ea_t spill;                /* main memory: SPILL_RAYS rays */
    uint32_t nspill;
    struct gray *spill_buf;    /* local store: the ray being spilled */
    struct slot slot[PIPE_RAYS];
    uint8_t *lines;            /* local store: PIPE_RAYS 128-byte lines of top-cell records */
    uint8_t *sub_lines;        /* local store: PIPE_RAYS lines of sub-cell records (hgrid) */
    struct scene_shading *recs; /* local store: PIPE_RAYS shading records */
    struct lane lane[PIPE_RAYS];
    struct shade_scene *sc;    /* local store copy of the parameter block */
    struct shade_opts opts;
    struct shade_ctx ctx;
    struct swc *cache;
    struct pixel_acc *acc;     /* local store: the tile's pixels (JOB_RENDER) */
    struct hit *hits;          /* local store: a chunk's hits (JOB_TRACE) */
    struct ray *io;            /* local store: rays being read (JOB_TRACE) */
    /* primary-ray generation over the current tile */
    struct tile tile;
    uint32_t next_block;
    uint32_t nblocks;
};

/* --- the ring buffer ------------------------------------------------------ */

static void spill_push(struct grid_worker *w, const struct gray *g)
{
    if (w->nspill == SPILL_RAYS) {
        spe_fail(w->spe, ERR_LIMIT,
                 "grid: more than %u rays in flight in one tile (ring buffer of %u and spill "
                 "area full); use a smaller tile or a lower --depth",
                 SPILL_RAYS + RING_RAYS, RING_RAYS);
        return;
    }
    /* DMA reads local store only: stage the ray there. */
    *w->spill_buf = *g;
    dma_put(w->spe, w->spill_buf, w->spill + (ea_t)w->nspill * sizeof *g, sizeof *g, TAG_SPILL);
    dma_wait(w->spe, 1u << TAG_SPILL);
    w->nspill++;
}

/* The ring buffer holds pool indices, so a ray that goes round again is
 * not copied: only its index moves. */
static void ring_push_index(struct grid_worker *w, uint16_t i)
{
    w->fifo[(w->head + w->count) % RING_RAYS] = i;
    w->count++;
}

/* Adds a new ray (copied into the pool, or spilled when the pool is full). */
static void ring_push(struct grid_worker *w, const struct gray *g)
{
    if (w->nfree == 0) {
        spill_push(w, g);
        return;
    }
    uint16_t i = w->free[--w->nfree];
    w->pool[i] = *g;
    ring_push_index(w, i);
}

static uint16_t ring_pop(struct grid_worker *w)
{
    uint16_t i = w->fifo[w->head];
    w->head = (w->head + 1) % RING_RAYS;
    w->count--;
    return i;
}

/* Returns a finished ray's pool entry. */
static void ray_release(struct grid_worker *w, uint16_t i) { w->free[w->nfree++] = i; }

/* Brings spilled rays back while the pool has room. */
static void spill_refill(struct grid_worker *w)
{
    while (w->nspill && w->nfree) {
        w->nspill--;
        uint16_t i = w->free[--w->nfree];
        dma_get(w->spe, &w->pool[i], w->spill + (ea_t)w->nspill * sizeof w->pool[i],
                sizeof w->pool[i], TAG_SPILL);
        dma_wait(w->spe, 1u << TAG_SPILL);
        ring_push_index(w, i);
    }
}

/* --- rays in, results out ------------------------------------------------- */

static inline v4f vec_of(const float p[3]) { return v4f_set(p[0], p[1], p[2], 0.0f); }

/* The key of a triangle list: a whole cell, or one sub-cell of it. */
static inline int32_t list_key(int32_t cell, int32_t sub)
{
    return cell * (HGRID_SUBCELLS + 1) + (sub >= 0 ? sub : HGRID_SUBCELLS);
}

/* The 8x8x8 sub-grid over top cell `cell` (coordinates in c). */
static struct dda_grid subgrid_of(const struct dda_grid *top, v4i c)
{
    struct dda_grid g;
    g.cell_size = v4f_mul(top->cell_size, v4f_splat(1.0f / HGRID_SUB));
    g.inv_cell_size = v4f_mul(top->inv_cell_size, v4f_splat((float)HGRID_SUB));
    g.lo = v4f_madd(v4i_to_v4f(c), top->cell_size, top->lo);
    g.hi = v4f_madd(v4i_to_v4f(v4i_add(c, v4i_splat(1))), top->cell_size, top->lo);
    g.res = v4i_set(HGRID_SUB, HGRID_SUB, HGRID_SUB, 1);
    g.stride = v4i_set(1, HGRID_SUB, HGRID_SUB * HGRID_SUB, 0);
    g.bbits = NULL;
    g.bstride = v4i_zero();
    g.jumps = NULL;
    return g;
}

static void dda_store(struct gray *g, const struct dda *d)
{
    v4f_store(g->tmax, d->tmax);
    v4i_store(g->cell, v4i_insert(d->cell, 3, d->index));
}

/* The walk of a ray from the ring; 1 / dir was kept at admission, so a
 * reload makes no division. */
static void dda_load(struct dda *d, const struct dda_grid *dg, const struct gray *g)
{
    dda_direction_inv(d, dg, vec_of(g->r.dir), vec_of(g->r.user));
    d->tmax = v4f_load(g->tmax);
    v4i c = v4i_load(g->cell);
    d->index = v4i_extract(c, 3);
    d->cell = v4i_insert(c, 3, 0);
    dda_block_index(d, dg);
}

static void finish(struct grid_worker *w, const struct gray *g);

/* Prepares a new ray: clipped to the grid and placed at its entry cell, or
 * finished at once as a miss when it does not meet the grid. Returns false
 * then. */
static bool admit(struct grid_worker *w, struct gray *g, struct dda *d)
{
    g->t = g->r.tmax;
    g->prim = HIT_NONE;
    g->u = g->v = 0.0f;
    g->state = RS_UNTESTED;
    g->last_sub = 0;
    float t0, t1;
    if (!dda_setup(d, &w->dg, vec_of(g->r.org), vec_of(g->r.dir), g->r.tmin, g->r.tmax, &t0,
                   &t1)) {
        finish(w, g);
        return false;
    }
    g->t1 = t1;
    dda_store(g, d);
    float inv[4];
    v4f_storeu(inv, d->inv);
    memcpy(g->r.user, inv, sizeof g->r.user);
    return true;
}

/* The JOB_TRACE ray index or the tile's pixel travels in the gray. */
static void push_new(struct grid_worker *w, const struct ray *r, uint32_t index)
{
    struct gray g;
    g.r = *r;
    g.index = index;
    struct dda d;
    if (admit(w, &g, &d))
        ring_push(w, &g);
}

/* --- visiting a cell -------------------------------------------------------- */

/* Intersects the lane's ray with the packets in buf, keeping the nearest. */
static void intersect_packets(struct grid_worker *w, struct gray *g, const struct grid_packet *buf,
                              uint32_t n)
{
    struct ray4 r = ray4_make(g->r.org, g->r.dir, g->r.tmin, (int)w->gp->watertight);
    struct hit4 h = hit4_make(g->t);
    uint32_t i = 0;
    if (w->gp->watertight) {
        for (; i < n; i++)
            isect_watertight(&buf[i], &r, &h);
    } else if (!w->desc->no_unroll && n >= 2) {
        /* Two packets per iteration (§3.6): two accumulators, two independent
         * dependency chains, merged once at the end. */
        struct hit4 h2 = h;
#if VW_LANES >= 8
        /* ... held in one 8-wide register, both packets in one test (ours). */
        struct ray8 r8 = ray8_of(&r);
        struct hit8 h8 = hit8_of(&h, &h2);
        for (; i + 1 < n; i += 2)
            isect_mt_pair(&buf[i], &buf[i + 1], &r8, &h8);
        hit8_halves(&h8, &h, &h2);
#else
        for (; i + 1 < n; i += 2) {
            isect_mt(&buf[i], &r, &h);
            isect_mt(&buf[i + 1], &r, &h2);
        }
#endif
        hit4_keep(&h, v4f_lt(h2.t, h.t), h2.t, h2.u, h2.v, h2.prim);
    }
    for (; i < n; i++)
        isect_mt(&buf[i], &r, &h);
    w->ctr->packet_tests += n;
    w->ctr->tri_tests += 4ull * n;
    int k = hit4_nearest(&h, g->t);
    if (k >= 0) {
        g->t = v4f_extract(h.t, k);
        g->u = v4f_extract(h.u, k);
        g->v = v4f_extract(h.v, k);
        g->prim = (uint32_t)v4i_extract(h.prim, k);
    }
}

/* The packets of a list that chunk c (one buffer's worth) holds. */
static uint32_t chunk_packets(const struct grid_cell *list, uint32_t c)
{
    uint32_t left = grid_cell_npackets(list) - c * SLOT_PACKETS;
    return left < SLOT_PACKETS ? left : SLOT_PACKETS;
}

/* Loads chunk c of slot s's cell into its buffer, synchronously. */
static void load_chunk(struct grid_worker *w, struct slot *s, unsigned tag, uint32_t c)
{
    uint32_t first = c * SLOT_PACKETS, n = chunk_packets(&s->list, c);
    dma_get(w->spe, s->buf, s->list.packets + (ea_t)first * sizeof *s->buf,
            n * (uint32_t)sizeof *s->buf, tag);
    dma_wait(w->spe, 1u << tag);
    s->chunk = c;
}

/* Tests the lane's ray against every triangle of the cell in slot s. */
static void visit(struct grid_worker *w, struct gray *g, unsigned si)
{
    struct slot *s = &w->slot[si];
    if (s->loading) {
        dma_wait(w->spe, 1u << si);
        s->loading = 0;
    }
    uint32_t nchunks = (grid_cell_npackets(&s->list) + SLOT_PACKETS - 1) / SLOT_PACKETS;
    for (uint32_t c = 0; c < nchunks; c++) {
        /* The buffer holds the last chunk used; a big cell reloads the others. */
        if (s->chunk != c)
            load_chunk(w, s, si, c);
        intersect_packets(w, g, s->buf, chunk_packets(&s->list, c));
        /* A shadow ray needs any hit, not the nearest. */
        if (g->r.kind == RAY_SHADOW && g->prim != HIT_NONE)
            break;
    }
    w->ctr->cells_visited++;
}

/* --- finishing rays ---------------------------------------------------------- */

static void spawn(struct grid_worker *w, const struct ray *r, int parent_slot);

/* Delivers a finished ray: its nearest hit to shading (JOB_RENDER, with the
 * rays it spawns) or to the batch's results (JOB_TRACE). rec is the hit
 * triangle's shading record if already fetched. */
static void deliver(struct grid_worker *w, const struct gray *g, const struct scene_shading *rec,
                    int parent_slot)
{
    struct hit h = {.t = g->t, .u = g->u, .v = g->v, .prim = g->prim};
    if (g->prim == HIT_NONE)
        h.t = INFINITY;
    if (w->job->kind == JOB_TRACE) {
        w->hits[g->index - w->tile.x] = h;
        w->ctr->rays++;
        return;
    }
    struct ray out[SHADE_MAX_SPAWN];
    if (h.prim != HIT_NONE && g->r.kind != RAY_SHADOW && !rec)
        rec = shade_fetch_record(&w->ctx, h.prim, &w->recs[0]);
    unsigned n = shade_result(&w->ctx, &g->r, &h, rec, w->acc, out);
    for (unsigned i = 0; i < n; i++)
        spawn(w, &out[i], parent_slot);
}

/* A ray finished outside the pipeline's shading step (a miss at admission). */
static void finish(struct grid_worker *w, const struct gray *g) { deliver(w, g, NULL, -1); }

/* A secondary ray: admitted, and if it starts in the cell (or sub-cell)
 * whose triangles are still in its parent's buffer, intersected with them at
 * once (§3.7), so that its walk starts after that cell. */
static void spawn(struct grid_worker *w, const struct ray *r, int parent_slot)
{
    struct gray g;
    g.r = *r;
    g.index = 0;
    struct dda d;
    if (!admit(w, &g, &d))
        return;
    const struct slot *s = parent_slot >= 0 ? &w->slot[parent_slot] : NULL;
    /* Only a list that fits in one buffer is all there. */
    if (s && !w->desc->no_direct_secondary && s->cell == d.index &&
        grid_cell_npackets(&s->list) <= SLOT_PACKETS && s->chunk == 0) {
        int start_here = s->sub < 0;
        struct dda sd;
        float t0, t1;
        if (s->sub >= 0) {
            struct dda_grid sg = subgrid_of(&w->dg, d.cell);
            start_here = dda_setup(&sd, &sg, vec_of(g.r.org), vec_of(g.r.dir), g.r.tmin, g.t1,
                                   &t0, &t1) &&
                         sd.index == s->sub;
        }
        if (start_here) {
            intersect_packets(w, &g, s->buf, grid_cell_npackets(&s->list));
            w->ctr->direct_secondary_hits++;
            g.state = s->sub < 0 ? RS_DONE : RS_SUB;
            g.last_sub = (uint16_t)(s->sub < 0 ? 0 : s->sub);
        }
    }
    ring_push(w, &g);
}

/* --- one iteration ---------------------------------------------------------- */

/* The micro-cache's keys (§3.5): one per lane of the iteration, in two
 * 4-wide vectors, -1 for lanes that load nothing themselves. They are set
 * with vector inserts: a scalar store followed by the vector load of the
 * compare would stall store forwarding on every lookup. */
struct mc_keys {
    v4i v[2];
};

static inline void mc_reset(struct mc_keys *k) { k->v[0] = k->v[1] = v4i_splat(-1); }

static inline void mc_set(struct mc_keys *k, unsigned i, int32_t key)
{
    k->v[i >> 2] = v4i_insert(k->v[i >> 2], (int)(i & 3), key);
}

/* The micro-cache: the lane of this iteration that already loads key,
 * found with two 4-wide compares, or -1; nkeys lanes have set a key. The
 * counters count the lookups that may save a load (count). */
static int microcache(struct grid_worker *w, const struct mc_keys *keys, unsigned nkeys,
                      int32_t key, bool count)
{
    if (w->desc->no_microcache || nkeys == 0)
        return -1;
    w->ctr->microcache_lookups += count;
    v4i k = v4i_splat(key);
    unsigned m = (unsigned)v4b_movemask(v4i_eq(keys->v[0], k)) |
                 (unsigned)v4b_movemask(v4i_eq(keys->v[1], k)) << 4;
    if (!m)
        return -1;
    w->ctr->microcache_hits += count;
    return __builtin_ctz(m);
}

/* Cell boxes (grid.h): true if the ray's part from tmin to t1 misses box
 * code `box` of the cell (or sub-cell) at corner lo; inv = 1 / dir. A zero
 * direction component has an infinite 1 / dir: its slab gives -inf..inf or
 * an empty range, and 0 x inf (the origin on the slab's plane) is NaN, which
 * the min and max below turn into "no bound". */
static inline bool misses_box(struct grid_worker *w, const struct gray *g, v4f inv, uint32_t box,
                              v4f lo, const struct box_level *k, float t1)
{
    w->ctr->box_tests++;
    v4i b = v4i_from_bytes(box);
    v4f blo = v4f_madd(v4i_to_v4f(v4i_and(b, v4i_splat(15))), k->step, v4f_sub(lo, k->pad));
    v4f bhi = v4f_madd(v4i_to_v4f(v4i_srl(b, 4)), k->step, v4f_add(lo, k->step_pad));
    v4f org = v4f_load(g->r.org);
    v4f ta = v4f_mul(v4f_sub(blo, org), inv), tb = v4f_mul(v4f_sub(bhi, org), inv);
    v4f inf = v4f_splat(INFINITY), ninf = v4f_splat(-INFINITY);
    v4f tn = v4f_min(v4f_max(ta, ninf), v4f_max(tb, ninf));
    v4f tf = v4f_max(v4f_min(ta, inf), v4f_min(tb, inf));
    float near = v4f_hmax(v4f_insert(tn, 3, g->r.tmin));
    float far = v4f_hmin(v4f_insert(tf, 3, t1));
    /* The slack covers the rounding of the slab distances. */
    bool miss = near > far + 0x1p-16f * fabsf(far);
    w->ctr->box_culls += miss;
    return miss;
}

/* Step 1's first test for a lane that found a cell: where the cell ends,
 * the uniform grid's record, and whether the ray misses the box of the
 * cell's triangles. Made for every lane before any is resolved, so that the
 * tests' latencies overlap instead of each one stalling the branch that
 * reads it (half the tests cull, so that branch is a coin toss). */
static void test_cell(struct grid_worker *w, struct lane *l)
{
    const uint8_t *line = w->lines + (unsigned)l->line * LS_LINE;
    l->exit = dda_exit(&l->d);
    uint32_t box;
    if (w->hp) {
        box = ((const struct hgrid_record *)line)->box;
    } else {
        l->rec = ((const struct grid_cell *)line)[(uint32_t)l->d.index % (LS_LINE / sizeof l->rec)];
        box = l->rec.box;
    }
    l->misses_cell = w->boxes &&
                     misses_box(w, l->g, l->d.inv, box,
                                v4f_madd(v4i_to_v4f(l->d.cell), w->dg.cell_size, w->dg.lo),
                                &w->box_top, dda_fmin(l->exit, l->g->t));
}

/* From a lane's top-cell record to the triangle list it visits next. For the
 * uniform grid that is the cell's list; for hgrid a plain cell's list, or the
 * sub-cell the ray's walk through the sub-grid stops in (whose record is then
 * still to load: l->sub_rec). Sets l->resolved to 0 when the ray misses
 * the cell's box (test_cell) or meets no non-empty sub-cell in this cell. */
static void resolve(struct grid_worker *w, struct lane *l)
{
    const struct hgrid_record *rec =
        (const struct hgrid_record *)(w->lines + (unsigned)l->line * LS_LINE);
    int32_t cell = l->d.index;
    /* A ray that misses the box of the cell's triangles has nothing to
     * visit in it (the record is kept: a lane sharing the line may need
     * it). The uniform grid's outcome is data, not a branch. */
    l->resolved = !l->misses_cell;
    l->key = list_key(cell, -1); /* l->sub is -1 from the walk round's reset */
    if (!w->hp || l->misses_cell)
        return;
    if (!rec->nsub) {
        l->rec = (struct grid_cell){.ntris = rec->ntris, .box = rec->box, .packets = rec->packets};
        return;
    }
    struct gray *g = l->g;
    struct dda_grid sg = subgrid_of(&w->dg, l->d.cell);
    struct dda sd;
    float limit = dda_fmin(g->t, g->t1);
    v4f org = vec_of(g->r.org), dir = vec_of(g->r.dir);
    enum dda_result r;
    /* The sub-grid walk shares the top walk's direction terms (no divisions). */
    dda_direction_inv(&sd, &sg, dir, l->d.inv);
    if (g->state == RS_SUB) {
        /* Resume from the sub-cell visited last, at its exact walls, and step
         * on: re-entering from a point on its wall could round back into it. */
        int32_t k = g->last_sub;
        sd.cell = v4i_set(k % HGRID_SUB, (k / HGRID_SUB) % HGRID_SUB, k / (HGRID_SUB * HGRID_SUB), 0);
        sd.index = k;
        sd.tmax = dda_boundaries(&sg, &sd, org, dir, sd.inv);
        r = dda_walk(&sd, &sg, (const uint8_t *)rec->mask, limit, false,
                     &w->ctr->subcells_stepped);
    } else {
        /* Enter where the ray enters the top cell (or starts, if inside it). */
        dda_enter(&sd, &sg, org, dir, dda_fmax(g->r.tmin, dda_entry(&w->dg, &l->d, org, dir)));
        r = dda_walk(&sd, &sg, (const uint8_t *)rec->mask, limit, true,
                     &w->ctr->subcells_stepped);
    }
    if (r != DDA_FOUND) {
        l->resolved = 0;
        return;
    }
    l->sub = sd.index;
    l->exit = dda_exit(&sd);
    l->sub_lo = v4f_madd(v4i_to_v4f(sd.cell), sg.cell_size, sg.lo);
    l->key = list_key(cell, l->sub);
    l->sub_rec = rec->subcells + (ea_t)hgrid_subrank(rec->mask, (uint32_t)l->sub) * sizeof l->rec;
}

/* The state a visited ray leaves with when its candidate is not final. */
static void leave_cell(const struct lane *l)
{
    struct gray *g = l->g;
    if (l->sub < 0 || !(l->exit < dda_exit(&l->d))) {
        g->state = RS_DONE;
        return;
    }
    g->state = RS_SUB;
    g->last_sub = (uint16_t)l->sub;
}

/* Step 4 of an iteration for one lane: its cell's triangles tested (when it
 * has a list to visit); a ray whose candidate is not final goes back into
 * the ring. Returns 1 if the ray is finished. */
static int visit_lane(struct grid_worker *w, struct lane *l)
{
    struct gray *g = l->g;
    if (!l->found)
        return 1;
    if (l->resolved && !l->misses_sub)
        visit(w, g, (unsigned)l->list);
    /* l->exit ends the (sub-)cell visited, or culled, or the top cell when
     * nothing in it was left to visit (no sub-cell: leave_cell steps on). */
    if ((g->r.kind == RAY_SHADOW && g->prim != HIT_NONE) || g->t <= l->exit)
        return 1;
    leave_cell(l);
    dda_store(g, &l->d);
    if (dda_exit(&l->d) < g->t1 || g->state == RS_SUB) {
        ring_push_index(w, l->index);
        return 0;
    }
    return 1;
}

/* Step 1 of an iteration: the lanes' walks and their record-line loads. */
struct walk_phase {
    struct grid_worker *w;
    struct mc_keys *keys;      /* the lines loaded in this iteration, by cell */
    unsigned *nkeys;
    int loads;
    uint8_t lane[PIPE_RAYS]; /* walk k is lane lane[k] */
};

/* A lane's walk has ended with r: if it stopped in a non-empty cell, the
 * cell's record line is loaded, unless a lane of this iteration already
 * loads it (the micro-cache). Called as each walk ends, so that the loads
 * overlap the walks still going. */
static void lane_walked(void *ctx, unsigned k, enum dda_result r)
{
    struct walk_phase *ph = ctx;
    struct grid_worker *w = ph->w;
    unsigned i = ph->lane[k];
    struct lane *l = &w->lane[i];
    l->found = r == DDA_FOUND;
    if (!l->found)
        return;
    int32_t cell = l->d.index;
    int j = microcache(w, ph->keys, *ph->nkeys, cell, true);
    l->line = j >= 0 ? j : (int)i;
    if (j >= 0)
        return;
    mc_set(ph->keys, i, cell);
    (*ph->nkeys)++;
    ea_t at = w->hp ? w->hp->records + (ea_t)hgrid_rank(w->bits, w->ranks, (uint32_t)cell) *
                                           sizeof(struct hgrid_record)
                    : w->gp->cells + (ea_t)cell * sizeof(struct grid_cell);
    atomic_getllar(w->spe, w->lines + i * LS_LINE, at & ~(ea_t)(LS_LINE - 1));
    ph->loads++;
}

/* Walks lanes which[0..n-1] to their next non-empty top cells, two at a
 * time, and issues each one's record-line load as its walk ends, unless a
 * line in keys already holds the cell; a lane inside a sub-grid stays in its
 * cell. Returns the number of loads issued. */
static int walk_lanes(struct grid_worker *w, const uint8_t *which, unsigned n,
                      struct mc_keys *keys, unsigned *nkeys)
{
    struct walk_phase ph = {.w = w, .keys = keys, .nkeys = nkeys};
    struct dda *d[PIPE_RAYS];
    float limit[PIPE_RAYS];
    bool test_current[PIPE_RAYS];
    unsigned nwalks = 0;
    for (unsigned k = 0; k < n; k++) {
        struct lane *l = &w->lane[which[k]];
        ph.lane[nwalks] = which[k];
        if (l->g->state == RS_SUB) {
            lane_walked(&ph, nwalks, DDA_FOUND);
            continue;
        }
        d[nwalks] = &l->d;
        limit[nwalks] = dda_fmin(l->g->t, l->g->t1);
        test_current[nwalks] = l->g->state == RS_UNTESTED;
        nwalks++;
    }
    dda_walk_all(d, limit, test_current, nwalks, &w->dg, w->bits, &w->ctr->cells_stepped,
                 lane_walked, &ph);
    return ph.loads;
}

/* Step 1 of an iteration: walks the lanes to their next non-empty cells,
 * loads the cells' record lines, and resolves each to the list it visits.
 * A lane with nothing to visit in its cell (it misses the cell's box, or
 * meets no non-empty sub-cell) walks on at once to the cell after it (ours:
 * walk-on, unless --no-walk-on) rather than spend a whole iteration on the
 * cell; the lanes that walk on load their lines together again, sharing the
 * lines of the lanes that stay (the micro-cache's keys last the iteration). */
static void walk_and_resolve(struct grid_worker *w, unsigned n)
{
    uint8_t which[PIPE_RAYS];
    for (unsigned i = 0; i < n; i++)
        which[i] = (uint8_t)i;
    unsigned nwhich = n;
    struct mc_keys keys;
    mc_reset(&keys);
    unsigned nkeys = 0;
    for (unsigned round = 0;; round++) {
        if (walk_lanes(w, which, nwhich, &keys, &nkeys))
            atomic_wait(w->spe);
        for (unsigned k = 0; k < nwhich; k++) {
            struct lane *l = &w->lane[which[k]];
            l->misses_sub = false;
            l->resolved = 0;
            l->sub = -1;
            if (l->found)
                test_cell(w, l);
        }
        unsigned again = 0;
        for (unsigned k = 0; k < nwhich; k++) {
            struct lane *l = &w->lane[which[k]];
            if (!l->found)
                continue;
            resolve(w, l);
            /* Branch-free: about half the box tests cull, at random. A ray
             * whose candidate lies in this cell is finished, not walked on. */
            which[again] = which[k];
            again += !l->resolved & (l->exit < l->g->t);
        }
        if (!again || !w->walk_on || round + 1 == WALK_ON_ROUNDS)
            return;
        /* RS_DONE: the walk steps off the cell (a lane resuming in a
         * sub-grid leaves it). The lanes that shared a walking lane's line
         * have taken what they need from it, so its key goes and the line
         * may be reloaded. */
        for (unsigned k = 0; k < again; k++) {
            w->lane[which[k]].g->state = RS_DONE;
            mc_set(&keys, which[k], -1);
        }
        w->ctr->walk_ons += again;
        nwhich = again;
    }
}

/* Runs n (1..PIPE_RAYS) rays from the ring through one pipeline iteration. */
static void iterate(struct grid_worker *w, unsigned n)
{
    struct lane *L = w->lane;
    for (unsigned i = 0; i < n; i++) {
        L[i].index = ring_pop(w);
        L[i].g = &w->pool[L[i].index];
        dda_load(&L[i].d, &w->dg, L[i].g);
    }
    /* 1. Traverse to the next non-empty cell; load its record line, once per
     * cell in the iteration (the micro-cache). Resolve each cell to a
     * triangle list; a lane with none there walks on (walk_and_resolve). */
    walk_and_resolve(w, n);
    /* 2. One triangle buffer per list (the micro-cache again): lane i's
     * list goes into slot i; hgrid loads sub-cell records, once per list. */
    int loads = 0;
    struct mc_keys keys;
    mc_reset(&keys);
    unsigned nkeys = 0;
    for (unsigned i = 0; i < n; i++) {
        L[i].list = (int)i;
        if (!L[i].found || !L[i].resolved)
            continue;
        /* In the uniform grid a shared list saves a triangle DMA, not a
         * line load: the micro-cache's counters count line loads. */
        int j = microcache(w, &keys, nkeys, L[i].key, w->hp != NULL);
        L[i].list = j >= 0 ? j : (int)i;
        if (j >= 0)
            continue;
        mc_set(&keys, i, L[i].key);
        nkeys++;
        if (L[i].sub >= 0) {
            atomic_getllar(w->spe, w->sub_lines + i * LS_LINE, L[i].sub_rec & ~(ea_t)(LS_LINE - 1));
            loads++;
        }
    }
    if (loads)
        atomic_wait(w->spe);
    /* 3. Sub-cell records are in: a ray that misses its sub-cell's box
     * visits nothing there. Then the triangle DMAs of the lists some lane
     * visits, each into its own buffer and tag (lane i's list into slot i). */
    bool visited[PIPE_RAYS] = {false};
    for (unsigned i = 0; i < n; i++) {
        struct lane *l = &L[i];
        if (l->sub >= 0) { /* hgrid: found and resolved in a sub-cell */
            l->rec = ((const struct grid_cell *)(w->sub_lines + (unsigned)l->list * LS_LINE))
                [(l->sub_rec % LS_LINE) / sizeof l->rec];
            l->misses_sub = w->boxes &&
                        misses_box(w, l->g, l->d.inv, l->rec.box, l->sub_lo, &w->box_sub,
                                   dda_fmin(l->exit, l->g->t));
        }
        /* Branch-free: about half the lanes of an iteration may be culled,
         * at random, which a branch would mispredict. */
        visited[l->list] |= l->found & l->resolved & !l->misses_sub;
    }
    for (unsigned i = 0; i < n; i++) {
        struct lane *l = &L[i];
        if (!visited[i])
            continue;
        struct slot *s = &w->slot[i];
        s->list = l->rec;
        s->cell = l->d.index;
        s->sub = l->sub;
        uint32_t bytes = chunk_packets(&s->list, 0) * (uint32_t)sizeof *s->buf;
        dma_get(w->spe, s->buf, s->list.packets, bytes, i);
        s->chunk = 0;
        s->loading = 1;
    }
    /* 4. VisitVoxel: intersect; unfinished rays go back into the ring. A
     * finished ray's shading record is requested at once, so that it loads
     * while the other lanes are visited. */
    int fetch = w->job->kind == JOB_RENDER;
    int done[PIPE_RAYS];
    for (unsigned i = 0; i < n; i++) {
        done[i] = visit_lane(w, &L[i]);
        const struct gray *g = L[i].g;
        if (done[i] && fetch && g->prim != HIT_NONE && g->r.kind != RAY_SHADOW)
            dma_get(w->spe, &w->recs[i],
                    w->sc->shading + (ea_t)g->prim * sizeof(struct scene_shading),
                    sizeof(struct scene_shading), TAG_REC + i);
    }
    /* 5. Shade the finished rays. */
    for (unsigned i = 0; i < n; i++) {
        if (!done[i])
            continue;
        const struct scene_shading *rec = NULL;
        if (fetch && L[i].g->prim != HIT_NONE && L[i].g->r.kind != RAY_SHADOW) {
            dma_wait(w->spe, 1u << (TAG_REC + i));
            rec = &w->recs[i];
        }
        int parent = L[i].found && L[i].resolved && !L[i].misses_sub ? L[i].list : -1;
        deliver(w, L[i].g, rec, parent);
        ray_release(w, L[i].index);
    }
}

/* Runs the ring until it is empty, topping it up from refill(). */
static void drain(struct grid_worker *w, int (*refill)(struct grid_worker *))
{
    for (;;) {
        if (w->count < PIPE_RAYS)
            spill_refill(w);
        while (w->count < PIPE_RAYS && refill(w))
            ;
        if (w->count == 0 || spe_failed(w->spe))
            return;
        iterate(w, w->count >= PIPE_RAYS ? PIPE_RAYS : 1);
    }
}

/* --- JOB_RENDER: primary rays of a tile ------------------------------------ */

/* Adds the next 4x2 block of the tile's primary rays (a row of up to 8 when
 * the tile is one pixel high); false when the tile has none left. */
static int primaries(struct grid_worker *w)
{
    const struct tile *t = &w->tile;
    if (w->next_block == w->nblocks)
        return 0;
    uint32_t bw = t->h >= 2 ? 4 : 8, bh = t->h >= 2 ? 2 : 1;
    uint32_t bx_count = (t->w + bw - 1) / bw;
    uint32_t b = w->next_block++;
    uint32_t x0 = (b % bx_count) * bw, y0 = (b / bx_count) * bh;
    for (uint32_t y = y0; y < y0 + bh && y < t->h; y++)
        for (uint32_t x = x0; x < x0 + bw && x < t->w; x++) {
            struct ray r;
            shade_primary(&w->ctx, t->x + x, t->y + y, y * t->w + x, &r);
            push_new(w, &r, 0);
        }
    return 1;
}

void grid_render_tile(void *worker, const struct tile *t)
{
    struct grid_worker *w = worker;
    w->tile = *t;
    w->ctx.log = frame_tile_log(w->job, t);
    /* A cold cache per tile: a tile's counts do not depend on the worker's past. */
    swc_invalidate(w->cache);
    shade_acc_clear(w->acc, t->w * t->h);
    uint32_t bw = t->h >= 2 ? 4 : 8, bh = t->h >= 2 ? 2 : 1;
    w->next_block = 0;
    w->nblocks = ((t->w + bw - 1) / bw) * ((t->h + bh - 1) / bh);
    drain(w, primaries);
    if (!spe_failed(w->spe))
        shade_tile_store(&w->ctx, t, w->acc, w->job->frame, w->job->sc.width);
}

/* --- JOB_TRACE: a chunk of rays from main memory ----------------------------- */

static int batch_rays(struct grid_worker *w)
{
    const struct tile *t = &w->tile;
    uint32_t done = w->next_block;
    if (done == t->w)
        return 0;
    uint32_t n = t->w - done < PIPE_RAYS ? t->w - done : PIPE_RAYS;
    ea_t src = w->job->rays + (ea_t)(t->x + done) * sizeof(struct ray);
    dma_get(w->spe, w->io, src, n * (uint32_t)sizeof(struct ray), TAG_IO);
    dma_wait(w->spe, 1u << TAG_IO);
    for (uint32_t i = 0; i < n; i++)
        push_new(w, &w->io[i], t->x + done + i);
    w->next_block += n;
    return 1;
}

void grid_trace_rays(void *worker, const struct tile *chunk)
{
    struct grid_worker *w = worker;
    w->tile = *chunk;
    w->next_block = 0;
    drain(w, batch_rays);
    if (spe_failed(w->spe))
        return;
    /* Hits go back in pieces of at most one DMA each. */
    uint32_t per = DMA_MAX_SIZE / sizeof(struct hit);
    for (uint32_t i = 0; i < chunk->w; i += per) {
        uint32_t n = chunk->w - i < per ? chunk->w - i : per;
        dma_put(w->spe, &w->hits[i], w->job->hits + (ea_t)(chunk->x + i) * sizeof(struct hit),
                n * (uint32_t)sizeof(struct hit), TAG_IO);
    }
    dma_wait(w->spe, 1u << TAG_IO);
}

/* --- set-up ------------------------------------------------------------------ */

/* Copies size bytes from main memory into local store, in DMA-sized pieces. */
static void fetch(struct spe *spe, void *ls, ea_t ea, uint32_t size)
{
    for (uint32_t done = 0; done < size; done += DMA_MAX_SIZE) {
        uint32_t n = size - done < DMA_MAX_SIZE ? size - done : DMA_MAX_SIZE;
        dma_get(spe, (uint8_t *)ls + done, ea + done, n, TAG_IO);
        if ((done / DMA_MAX_SIZE) % 8 == 7)
            dma_wait(spe, 1u << TAG_IO);
    }
    dma_wait(spe, 1u << TAG_IO);
}

void *grid_worker_begin(const struct grid_params *params, const struct hgrid_params *hparams,
                        const struct tracer_desc *desc, struct spe *spe, const struct job *job)
{
    _Static_assert(sizeof(struct shade_scene) % 16 == 0, "one DMA");
    _Static_assert(sizeof(struct grid_params) % 16 == 0, "one DMA");
    uint32_t npix = job->sched.tile_w * job->sched.tile_h;
    if (job->kind == JOB_RENDER && npix > MAX_TILE_PIXELS) {
        spe_fail(spe, ERR_USAGE,
                 "grid: a %ux%u tile has %u pixels; the pixel tile must fit in the local store "
                 "next to the bit array and the ray buffers, which allows at most %u pixels "
                 "(paper 3.9), e.g. 32x32, 40x32 or 640x2",
                 job->sched.tile_w, job->sched.tile_h, npix, MAX_TILE_PIXELS);
        return NULL;
    }
    struct grid_worker *w = calloc(1, sizeof *w);
    void *spill = host_alloc((size_t)SPILL_RAYS * sizeof(struct gray), 128);
    if (!w || !spill) {
        free(w);
        free(spill);
        spe_fail(spe, ERR_NOMEM, "grid: out of memory for a worker's spill area");
        return NULL;
    }
    w->spe = spe;
    w->job = job;
    w->desc = desc;
    w->boxes = !desc->no_cell_boxes;
    w->walk_on = !desc->no_walk_on;
    w->ctr = spe_counters(spe);
    w->spill = ea_from_ptr(spill);
    w->opts = job->shade;
    /* Local store, biggest first so an overflow names what did not fit. */
    w->gp = ls_alloc(spe, "grid parameters", sizeof *w->gp, 16);
    w->bits = w->gp ? ls_alloc(spe, "grid bit array", params->bits_bytes, 128) : NULL;
    if (w->bits && desc->block_skip && !(w->bbits = ls_alloc(spe, "grid block bit array",
                                                                 params->bbits_bytes, 16)))
        w->bits = NULL;
    if (w->bits && hparams) {
        w->hp = ls_alloc(spe, "hgrid parameters", sizeof *w->hp, 16);
        w->ranks = w->hp ? ls_alloc(spe, "hgrid rank table", hparams->rank_bytes, 16) : NULL;
    }
    w->pool = w->bits && (!hparams || w->ranks)
                  ? ls_alloc(spe, "ray pool", RING_RAYS * sizeof *w->pool, 128)
                  : NULL;
    w->fifo = w->pool ? ls_alloc(spe, "ray ring buffer", RING_RAYS * sizeof *w->fifo, 16) : NULL;
    w->free = w->fifo ? ls_alloc(spe, "ray pool free list", RING_RAYS * sizeof *w->free, 16)
                      : NULL;
    int ok = w->free != NULL;
    if (ok && job->kind == JOB_RENDER) {
        w->acc = ls_alloc(spe, "pixel tile", npix * (uint32_t)sizeof *w->acc, 128);
        w->sc = w->acc ? ls_alloc(spe, "shading parameters", sizeof *w->sc, 16) : NULL;
        w->cache = w->sc ? swc_create(spe, "material and texture cache", &(struct swc_desc){0})
                         : NULL;
        ok = w->cache != NULL;
    } else if (ok) {
        w->hits = ls_alloc(spe, "hit results", FRAME_TRACE_CHUNK * sizeof *w->hits, 16);
        w->io = w->hits ? ls_alloc(spe, "ray input", PIPE_RAYS * sizeof *w->io, 16) : NULL;
        w->sc = w->io ? ls_alloc(spe, "shading parameters", sizeof *w->sc, 16) : NULL;
        ok = w->sc != NULL;
    }
    for (unsigned i = 0; ok && i < PIPE_RAYS; i++) {
        w->slot[i].buf = ls_alloc(spe, "triangle buffers", SLOT_PACKETS * sizeof(struct grid_packet),
                                  128);
        ok = w->slot[i].buf != NULL;
    }
    if (ok) {
        w->lines = ls_alloc(spe, "cell record lines", PIPE_RAYS * LS_LINE, LS_LINE);
        w->sub_lines = w->lines && hparams
                           ? ls_alloc(spe, "sub-cell record lines", PIPE_RAYS * LS_LINE, LS_LINE)
                           : w->lines;
        w->recs = w->sub_lines
                      ? ls_alloc(spe, "shading records", PIPE_RAYS * sizeof *w->recs, 16)
                      : NULL;
        w->spill_buf = w->recs ? ls_alloc(spe, "spill staging", sizeof *w->spill_buf, 128) : NULL;
        ok = w->spill_buf != NULL;
    }
    if (!ok) {
        if (job->kind == JOB_RENDER && !w->acc)
            spe_fail(spe, ERR_USAGE,
                     "grid: a %ux%u tile (%u pixels) does not fit in the local store next to "
                     "the bit array and ray buffers (the paper's limit is 1280 pixels)",
                     job->sched.tile_w, job->sched.tile_h, npix);
        free(spill);
        free(w);
        return NULL;
    }
    fetch(spe, w->gp, ea_from_ptr(params), sizeof *w->gp);
    fetch(spe, w->bits, w->gp->bits, w->gp->bits_bytes);
    if (hparams) {
        fetch(spe, w->hp, ea_from_ptr(hparams), sizeof *w->hp);
        fetch(spe, w->ranks, w->hp->ranks, w->hp->rank_bytes);
    }
    fetch(spe, w->sc, ea_from_ptr(&job->sc), sizeof *w->sc);
    w->dg = dda_grid_make(w->gp->lo, w->gp->hi, w->gp->res);
    w->box_top = box_level_of(&w->dg, w->dg.cell_size);
    w->box_sub = box_level_of(&w->dg, v4f_mul(w->dg.cell_size, v4f_splat(1.0f / HGRID_SUB)));
    if (w->bbits) {
        fetch(spe, w->bbits, w->gp->bbits, w->gp->bbits_bytes);
        dda_grid_blocks(&w->dg, w->bbits, w->gp->bres, &w->ctr->block_jumps);
    }
    w->ctx = (struct shade_ctx){.sc = w->sc, .opts = &w->opts, .spe = spe, .cache = w->cache,
                                .ctr = w->ctr};
    for (unsigned i = 0; i < PIPE_RAYS; i++)
        w->slot[i].cell = -1;
    for (unsigned i = 0; i < RING_RAYS; i++)
        w->free[i] = (uint16_t)(RING_RAYS - 1 - i);
    w->nfree = RING_RAYS;
    return w;
}

void grid_worker_end(void *worker)
{
    struct grid_worker *w = worker;
    free(ea_host_ptr(w->spill));
    free(w);
}
