/* Hard cases of the hierarchical grid (tracers/hgrid/, paper §3.8): a
 * uniform top grid whose cells holding more than a threshold of triangles
 * hold an 8x8x8 sub-grid, walked by the grid tracer's pipeline
 * (tracers/grid/grid_trace.c: resolve, leave_cell, spawn, iterate).
 *
 *   1. The rank functions that find a record from the bit array alone
 *      (hgrid_rank, hgrid_subrank) against a naive count over the bits.
 *   2. The build's invariants, on scenes with forced small thresholds so most
 *      top cells are sub-gridded: the top grid is grid_build's, the rank table
 *      and the records follow the bit array, masks are set exactly for
 *      non-empty sub-cells, sub-cell lists hold every triangle a
 *      double-precision separating-axis test puts in the sub-cell and no
 *      triangle that misses it (grown by the padding), plain cells keep the
 *      top grid's lists.
 *   3. Nearest hits through frame_trace (JOB_TRACE) against a
 *      double-precision loop over all triangles and against Embree with
 *      the agreement rule of docs/ARCHITECTURE.md (verify_classify): random rays, rays from
 *      inside dense cells (secondary-ray-like), rays through top-cell edges
 *      and corners and along top-cell walls with signed zeros, shadow rays,
 *      a candidate in a later sub-cell behind a big triangle, a top cell whose
 *      triangles all lie in one sub-cell. The brute force leaves out rays
 *      float rounding could decide; the grid tracer, which runs the same
 *      intersection code on the same top grid, must agree with the hgrid on
 *      every ray, ambiguous or not. (JOB_TRACE spawns no rays, so the direct
 *      test of secondary rays against their parent's sub-cell, spawn() in
 *      grid_trace.c, is checked by the images of part 4.)
 *   4. Images: hgrid and grid identical; identical across workers, tile
 *      shapes, the paper's switches and DMA checking mode; a full-size render
 *      that must end.
 * Part 3 ends with two tests of bugs this file found (see their comments):
 * one fixed since, one open. */
#include <criterion/criterion.h>
#include <criterion/logging.h>

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/spe.h"
#include "harness/registry.h"
#include "harness/verify.h"
#include "scenes/scene.h"
#include "tracers/frame.h"
#include "tracers/grid/grid.h"
#include "tracers/hgrid/hgrid.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"
#include "harness/brute.h"
#include "tests/fixture.h"
#include "tests/rng.h"

/* ---- part 1: the rank functions ------------------------------------------------ */

static bool bit_of(const uint8_t *bits, uint32_t i) { return (bits[i >> 3] >> (i & 7)) & 1u; }

static bool mask_bit(const uint64_t mask[8], uint32_t k) { return (mask[k / 64] >> (k % 64)) & 1u; }

/* The rank table as hgrid.h defines it: non-empty cells before each block. */
static void naive_ranks(const uint8_t *bits, uint32_t ncells, uint32_t *ranks)
{
    uint32_t r = 0;
    for (uint32_t c = 0; c < ncells; c++) {
        if (c % HGRID_RANK_BLOCK == 0)
            ranks[c / HGRID_RANK_BLOCK] = r;
        r += bit_of(bits, c);
    }
}

/* Every cell of bit arrays of many lengths (one cell, just below, at and
 * just above the 64-bit words and the 512-cell blocks, many blocks) and
 * densities (empty, sparse, half, dense, full): the rank is the number of
 * set bits before the cell. */
Test(hgrid_rank, every_cell_against_a_naive_count)
{
    static const uint32_t sizes[] = {1, 63, 64, 65, 511, 512, 513, 1023, 1024, 1025, 1536,
                                     4099, 20000};
    struct rng r = {2024};
    uint64_t checked = 0, boundary = 0;
    for (size_t si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
        uint32_t n = sizes[si];
        uint32_t bytes = ((n + 7) / 8 + 15) & ~15u; /* as grid_build sizes it */
        uint32_t nblocks = (n + HGRID_RANK_BLOCK - 1) / HGRID_RANK_BLOCK;
        uint8_t *bits = aligned_alloc(16, bytes);
        uint32_t *ranks = calloc(nblocks, sizeof *ranks);
        cr_assert(bits && ranks);
        for (int density = 0; density < 6; density++) {
            memset(bits, 0, bytes);
            for (uint32_t c = 0; c < n; c++) {
                uint64_t x = rng_next(&r);
                bool on = density == 0   ? false
                          : density == 1 ? (x & 63) == 0
                          : density == 2 ? (x & 7) == 0
                          : density == 3 ? (x & 1) == 0
                          : density == 4 ? (x & 7) != 0
                                         : true;
                if (on)
                    bits[c >> 3] |= (uint8_t)(1u << (c & 7));
            }
            naive_ranks(bits, n, ranks);
            uint32_t count = 0;
            for (uint32_t c = 0; c < n; c++) {
                uint32_t got = hgrid_rank(bits, ranks, c);
                cr_assert_eq(got, count,
                             "%u cells, density %d: hgrid_rank(cell %u) = %u, %u bits are set "
                             "before it",
                             n, density, c, got, count);
                checked++;
                boundary += c == 511 || c == 512 || c == 513 || c == n - 1;
                count += bit_of(bits, c);
            }
        }
        free(bits);
        free(ranks);
    }
    cr_assert_geq(boundary, 6 * 3 * 10, "cells at block boundaries must be among those checked");
    cr_log_info("hgrid_rank: %llu cells checked", (unsigned long long)checked);
}

/* All 512 positions of empty, full, single-bit, word-boundary, alternating
 * and random masks. */
Test(hgrid_subrank, all_positions_against_a_naive_count)
{
    struct rng r = {7};
    enum { NMASKS = 2 + 512 + 8 + 2 + 200 };
    static uint64_t masks[NMASKS][8];
    int m = 0;
    memset(masks, 0, sizeof masks);
    m++; /* empty */
    memset(masks[m++], 0xff, sizeof masks[0]);
    for (int b = 0; b < 512; b++, m++)
        masks[m][b / 64] = 1ull << (b % 64);
    for (int w = 0; w < 8; w++, m++) { /* the last bit of a word and the first of the next */
        masks[m][w] = 1ull << 63;
        masks[m][(w + 1) % 8] |= 1ull;
    }
    for (int w = 0; w < 8; w++) {
        masks[m][w] = 0x5555555555555555ull;
        masks[m + 1][w] = 0xAAAAAAAAAAAAAAAAull;
    }
    m += 2;
    for (; m < NMASKS; m++)
        for (int w = 0; w < 8; w++)
            masks[m][w] = rng_next(&r) & (m % 3 ? rng_next(&r) : ~0ull);
    for (int i = 0; i < NMASKS; i++) {
        uint32_t count = 0;
        for (uint32_t k = 0; k < HGRID_SUBCELLS; k++) {
            uint32_t got = hgrid_subrank(masks[i], k);
            cr_assert_eq(got, count, "mask %d: hgrid_subrank(%u) = %u, %u bits are set before it",
                         i, k, got, count);
            count += mask_bit(masks[i], k);
        }
    }
}

/* ---- scenes and rays ------------------------------------------------------------ */

/* Two tiny triangles that fix the scene's bounds to [lo, hi]^3. */
static void add_bounds(struct scene *s, float lo, float hi)
{
    float k = 1e-3f * (hi - lo);
    float a[3] = {lo, lo, lo}, b[3] = {lo + k, lo, lo}, c[3] = {lo, lo + k, lo};
    fixture_tri(s, a, b, c);
    float d[3] = {hi, hi, hi}, e[3] = {hi - k, hi, hi}, f[3] = {hi, hi - k, hi};
    fixture_tri(s, d, e, f);
}

/* n random triangles of up to frac * size across, centred in the box
 * [c - size / 2, c + size / 2]^3. */
static void add_soup(struct scene *s, struct rng *r, uint32_t n, const float c[3], float size,
                     float frac)
{
    for (uint32_t i = 0; i < n; i++) {
        float m[3], v[3][3];
        for (int k = 0; k < 3; k++)
            m[k] = c[k] + rng_uniform(r, -0.45f, 0.45f) * size;
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                v[j][k] = m[k] + rng_uniform(r, -0.5f, 0.5f) * frac * size;
        fixture_tri(s, v[0], v[1], v[2]);
    }
}

/* Uneven density, what the hierarchy is for: a sparse soup over [off, off +
 * size]^3 and three dense clusters of small triangles. */
static struct scene *uneven(const char *name, float off, float size, uint64_t seed)
{
    struct scene *s = fixture_scene_begin(name);
    struct rng r = {seed};
    add_bounds(s, off, off + size);
    float mid[3] = {off + 0.5f * size, off + 0.5f * size, off + 0.5f * size};
    add_soup(s, &r, 250, mid, size, 0.15f);
    float c1[3] = {off + 0.3f * size, off + 0.35f * size, off + 0.6f * size};
    add_soup(s, &r, 250, c1, 0.12f * size, 0.15f);
    float c2[3] = {off + 0.75f * size, off + 0.7f * size, off + 0.25f * size};
    add_soup(s, &r, 150, c2, 0.2f * size, 0.08f);
    /* A tight cluster denser than the default threshold (96), so that the
     * default configuration has sub-grids too. */
    float c3[3] = {off + 0.2f * size, off + 0.8f * size, off + 0.8f * size};
    add_soup(s, &r, 300, c3, 0.04f * size, 0.15f);
    fixture_scene_end(s);
    return s;
}

/* A fixture_ray at depth 1 unless primary, as the renderer spawns them. */
static struct ray mkray(const float o[3], const float d[3], float tmin, float tmax,
                        enum ray_kind kind)
{
    struct ray r = fixture_ray(o, d, tmin, tmax, kind);
    r.depth = kind == RAY_PRIMARY ? 0 : 1;
    return r;
}

static struct hgrid build_hgrid(const struct scene *s, const struct tracer_desc *desc)
{
    struct hgrid h;
    struct err e = {0};
    cr_assert_eq(hgrid_build(s, desc, &h, NULL, &e), ERR_OK, "hgrid_build: %s", e.msg);
    return h;
}

/* The walls the DDA walks: top-cell wall i of axis a, and sub-cell wall k
 * of top cell c (the float formulas of grid_dda.h and subgrid_of). */
static float top_wall(const struct grid_params *p, int a, int32_t i)
{
    return (float)i * p->cell_size[a] + p->lo[a];
}

static float sub_wall(const struct grid_params *p, int a, int32_t c, int32_t k)
{
    return (float)k * (p->cell_size[a] * (1.0f / HGRID_SUB)) + top_wall(p, a, c);
}

/* Top cell coordinates of a linear index. */
static void cell_xyz(const struct grid_params *p, uint32_t c, int32_t xyz[3])
{
    xyz[0] = (int32_t)(c % (uint32_t)p->res[0]);
    xyz[1] = (int32_t)((c / (uint32_t)p->res[0]) % (uint32_t)p->res[1]);
    xyz[2] = (int32_t)(c / ((uint32_t)p->res[0] * (uint32_t)p->res[1]));
}

/* ---- part 2: the build ---------------------------------------------------------- */

/* Separating-axis test in double precision of a triangle against the box
 * [lo, hi] (Akenine-Möller 2001): the brute force the build is checked by. */
static bool tri_box_d(const double lo[3], const double hi[3], const struct scene_tri *t)
{
    const float(*tv)[3] = t->v;
    double c[3], h[3], v[3][3];
    for (int a = 0; a < 3; a++) {
        c[a] = 0.5 * (lo[a] + hi[a]);
        h[a] = 0.5 * (hi[a] - lo[a]);
        for (int j = 0; j < 3; j++)
            v[j][a] = (double)tv[j][a] - c[a];
    }
    for (int a = 0; a < 3; a++) {
        double mn = fmin(v[0][a], fmin(v[1][a], v[2][a]));
        double mx = fmax(v[0][a], fmax(v[1][a], v[2][a]));
        if (mn > h[a] || mx < -h[a])
            return false;
    }
    double e[3][3];
    for (int a = 0; a < 3; a++) {
        e[0][a] = v[1][a] - v[0][a];
        e[1][a] = v[2][a] - v[1][a];
        e[2][a] = v[0][a] - v[2][a];
    }
    double n[3] = {e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
                   e[0][0] * e[1][1] - e[0][1] * e[1][0]};
    double rad = h[0] * fabs(n[0]) + h[1] * fabs(n[1]) + h[2] * fabs(n[2]);
    double d = n[0] * v[0][0] + n[1] * v[0][1] + n[2] * v[0][2];
    if (d > rad || d < -rad)
        return false;
    for (int i = 0; i < 3; i++)
        for (int a = 0; a < 3; a++) {
            double ax[3] = {0, 0, 0};
            int b = (a + 1) % 3, cc = (a + 2) % 3;
            ax[b] = -e[i][cc];
            ax[cc] = e[i][b];
            double p[3];
            for (int j = 0; j < 3; j++)
                p[j] = ax[0] * v[j][0] + ax[1] * v[j][1] + ax[2] * v[j][2];
            double r = h[0] * fabs(ax[0]) + h[1] * fabs(ax[1]) + h[2] * fabs(ax[2]);
            if (fmin(p[0], fmin(p[1], p[2])) > r || fmax(p[0], fmax(p[1], p[2])) < -r)
                return false;
        }
    return true;
}

/* The box of sub-cell k of top cell c, grown by g of a sub-cell (shrunk if g < 0). */
static void sub_box(const struct grid_params *p, uint32_t c, uint32_t k, double g, double lo[3],
                    double hi[3])
{
    int32_t xyz[3], kk[3] = {(int32_t)(k % 8), (int32_t)((k / 8) % 8), (int32_t)(k / 64)};
    cell_xyz(p, c, xyz);
    for (int a = 0; a < 3; a++) {
        double l = sub_wall(p, a, xyz[a], kk[a]), h = sub_wall(p, a, xyz[a], kk[a] + 1);
        double m = g * (h - l);
        lo[a] = l - m;
        hi[a] = h + m;
    }
}

/* Checks a list record's box code (grid.h) against its triangles prims in
 * the cell [lo, hi]: every point of a triangle inside the cell (sampled on
 * a barycentric lattice, vertices and edges included) lies in the decoded
 * box, and along each axis the box reaches no further than the hull of the
 * triangles' ranges inside the cell grown by the margin and one sixteenth
 * (the rounding outwards). Returns the failures. */
static int check_box(const struct grid_cell *rec, const struct scene *s, const uint32_t *prims,
                     const double lo[3], const double hi[3], const char *what)
{
    int fail = 0;
    double blo[3], bhi[3], ulps[3];
    for (int a = 0; a < 3; a++) {
        uint32_t q = rec->box >> (8 * a) & 255u;
        double size = hi[a] - lo[a];
        blo[a] = lo[a] + (double)(q & 15u) * size / GRID_BOX_STEPS;
        bhi[a] = lo[a] + (double)((q >> 4) + 1) * size / GRID_BOX_STEPS;
        ulps[a] = 16.0 * (double)FLT_EPSILON * fmax(fabs(lo[a]), fabs(hi[a]));
    }
    enum { LATTICE = 16 };
    for (uint32_t i = 0; i < rec->ntris && !fail; i++) {
        const struct scene_tri *t = &s->tris[prims[i]];
        for (int u = 0; u <= LATTICE && !fail; u++)
            for (int v = 0; v <= LATTICE - u && !fail; v++) {
                double p[3], fu = (double)u / LATTICE, fv = (double)v / LATTICE;
                bool inside = true, in_box = true;
                for (int a = 0; a < 3; a++) {
                    double v0 = t->v[0][a], v1 = t->v[1][a], v2 = t->v[2][a];
                    p[a] = v0 + fu * (v1 - v0) + fv * (v2 - v0);
                    inside &= p[a] >= lo[a] && p[a] <= hi[a];
                    in_box &= p[a] >= blo[a] - ulps[a] && p[a] <= bhi[a] + ulps[a];
                }
                if (inside && !in_box) {
                    cr_log_error("%s: prim %u's point (%.9g %.9g %.9g) in the cell lies outside "
                                 "its box [%.9g %.9g %.9g] - [%.9g %.9g %.9g] (code 0x%06x)",
                                 what, prims[i], p[0], p[1], p[2], blo[0], blo[1], blo[2],
                                 bhi[0], bhi[1], bhi[2], rec->box);
                    fail++;
                }
            }
    }
    for (int a = 0; a < 3; a++) {
        double size = hi[a] - lo[a], in = hi[a], out = lo[a];
        for (uint32_t i = 0; i < rec->ntris; i++) {
            const struct scene_tri *t = &s->tris[prims[i]];
            double tl = fmin(t->v[0][a], fmin(t->v[1][a], t->v[2][a]));
            double th = fmax(t->v[0][a], fmax(t->v[1][a], t->v[2][a]));
            in = fmin(in, fmin(fmax(tl, lo[a]), hi[a]));
            out = fmax(out, fmax(fmin(th, hi[a]), lo[a]));
        }
        uint32_t q = rec->box >> (8 * a) & 255u;
        double slack = ((double)GRID_BOX_MARGIN + 1.0 / GRID_BOX_STEPS) * size + ulps[a];
        if ((q & 15u) > q >> 4 || blo[a] < in - slack || bhi[a] > out + slack) {
            cr_log_error("%s: axis %d: box [%.9g, %.9g] (code 0x%06x) for triangles over "
                         "[%.9g, %.9g] in the cell [%.9g, %.9g]",
                         what, a, blo[a], bhi[a], rec->box, in, out, lo[a], hi[a]);
            fail++;
        }
    }
    return fail;
}

/* Checks a list record's packets: ceil(n / 4) packets, n lanes holding
 * distinct triangles of s exactly as grid_pack writes them, the rest padding
 * that can never hit. Writes the triangles to out; returns the failures. */
static int check_list(const struct grid_cell *rec, const struct scene *s, bool watertight,
                      uint32_t *out, const char *what)
{
    int fail = 0;
    const struct grid_packet *pk = ea_host_ptr(rec->packets);
    if (rec->ntris && (!pk || (uintptr_t)pk % 16)) {
        cr_log_error("%s: packets at %p", what, (const void *)pk);
        return 1;
    }
    for (uint32_t l = 0; l < grid_cell_npackets(rec) * 4; l++) {
        const struct grid_packet *q = &pk[l / 4];
        int k = (int)(l % 4);
        uint32_t t = q->prim[k];
        if (l >= rec->ntris) {
            if (t != HIT_NONE) {
                cr_log_error("%s: padding lane %u holds prim %u", what, l, t);
                fail++;
            }
            continue;
        }
        out[l] = t;
        if (t >= s->ntris) {
            cr_log_error("%s: lane %u holds prim %u of %u", what, l, t, s->ntris);
            fail++;
            continue;
        }
        for (uint32_t j = 0; j < l; j++)
            if (out[j] == t) {
                cr_log_error("%s: prim %u listed twice", what, t);
                fail++;
            }
        const struct scene_tri *tr = &s->tris[t];
        for (int a = 0; a < 3; a++) {
            float v0 = tr->v[0][a], v1 = tr->v[1][a], v2 = tr->v[2][a];
            float e1 = watertight ? v1 : v1 - v0, e2 = watertight ? v2 : v2 - v0;
            if (q->v0[a][k] != v0 || q->e1[a][k] != e1 || q->e2[a][k] != e2) {
                cr_log_error("%s: lane %u (prim %u) does not hold the triangle", what, l, t);
                fail++;
                break;
            }
        }
    }
    return fail;
}

static bool listed(const uint32_t *list, uint32_t n, uint32_t t)
{
    for (uint32_t i = 0; i < n; i++)
        if (list[i] == t)
            return true;
    return false;
}

/* What the invariants saw, so a test can insist the case it needs occurred. */
struct build_seen {
    uint32_t plain, subgridded, at_threshold;
    uint64_t required, subrefs;
    uint64_t tight_boxes; /* cell and sub-cell boxes smaller than their cell */
};

/* Every invariant of hgrid.h's layout for s built under desc; returns the
 * failures (each explained in the log). */
static int check_build(const struct scene *s, const struct tracer_desc *desc, const char *label,
                       struct build_seen *seen)
{
    memset(seen, 0, sizeof *seen);
    struct hgrid h = build_hgrid(s, desc);
    struct grid g;
    struct err e = {0};
    cr_assert_eq(grid_build(s, desc, &g, NULL, &e), ERR_OK, "grid_build: %s", e.msg);
    const struct grid_params *p = &h.top.p;
    int fail = 0;
#define BFAIL(...)                                                                         \
    do {                                                                                   \
        char m_[256];                                                                      \
        snprintf(m_, sizeof m_, __VA_ARGS__);                                              \
        if (fail < 40)                                                                     \
            cr_log_error("%s (top %dx%dx%d, threshold %u): %s", label, p->res[0], p->res[1], \
                         p->res[2], h.hp.threshold, m_);                                   \
        fail++;                                                                            \
    } while (0)
    /* The top grid is the uniform grid of the same description. */
    for (int a = 0; a < 3; a++)
        if (p->res[a] != g.p.res[a] || p->lo[a] != g.p.lo[a] || p->cell_size[a] != g.p.cell_size[a])
            BFAIL("top grid axis %d differs from grid_build's", a);
    if (p->ncells != g.p.ncells || p->bits_bytes != g.p.bits_bytes ||
        memcmp(h.top.bits, g.bits, p->bits_bytes) != 0)
        BFAIL("the top bit array differs from grid_build's");
    uint32_t want_thr = desc->hgrid_threshold ? desc->hgrid_threshold : HGRID_DEFAULT_THRESHOLD;
    if (h.hp.threshold != want_thr)
        BFAIL("threshold %u, asked for %u", h.hp.threshold, want_thr);
    /* The rank table and the records' addresses, as a worker receives them. */
    uint32_t nblocks = (p->ncells + HGRID_RANK_BLOCK - 1) / HGRID_RANK_BLOCK;
    if (h.hp.rank_bytes % 16 || h.hp.rank_bytes < 4 * nblocks)
        BFAIL("rank table of %u bytes for %u blocks", h.hp.rank_bytes, nblocks);
    if (h.hp.ranks != ea_from_ptr(h.ranks) || h.hp.records != ea_from_ptr(h.records) ||
        (uintptr_t)h.records % 128 || (uintptr_t)h.ranks % 16 || (uintptr_t)h.top.bits % 16)
        BFAIL("records, ranks or bits not where or as aligned as the workers expect");
    uint32_t *ranks = calloc(nblocks, sizeof *ranks);
    cr_assert_not_null(ranks);
    naive_ranks(h.top.bits, p->ncells, ranks);
    for (uint32_t b = 0; b < nblocks; b++)
        if (h.ranks[b] != ranks[b])
            BFAIL("rank table entry %u is %u, %u cells before it are non-empty", b, h.ranks[b],
                  ranks[b]);
    free(ranks);
    /* Records in cell order, one per set bit. */
    uint32_t *top = malloc((size_t)(g.max_tris + 1) * sizeof *top);
    uint32_t *sub = malloc((size_t)(g.max_tris + 1) * sizeof *sub);
    cr_assert(top && sub);
    uint32_t r = 0, nsubgrids = 0;
    uint64_t plain_packets = 0;
    uint64_t nsubcells = 0;
    const struct grid_cell *next_sub = h.subcells;
    for (uint32_t c = 0; c < p->ncells; c++) {
        bool on = bit_of(h.top.bits, c);
        if (on != (g.cells[c].ntris > 0))
            BFAIL("cell %u: bit %d with %u triangles", c, on, g.cells[c].ntris);
        if (!on)
            continue;
        if (hgrid_rank(h.top.bits, h.ranks, c) != r)
            BFAIL("cell %u: hgrid_rank %u, it is non-empty cell %u", c,
                  hgrid_rank(h.top.bits, h.ranks, c), r);
        const struct hgrid_record *rec = &h.records[r++];
        uint32_t n = g.cells[c].ntris;
        if (rec->ntris != n)
            BFAIL("cell %u: record says %u triangles, the top grid %u", c, rec->ntris, n);
        char what[96];
        snprintf(what, sizeof what, "%s, top cell %u", label, c);
        /* the top grid's list, from the independent build */
        fail += check_list(&g.cells[c], s, desc->watertight, top, what);
        {
            double lo[3], hi[3];
            int32_t xyz[3];
            cell_xyz(p, c, xyz);
            for (int a = 0; a < 3; a++) {
                lo[a] = top_wall(p, a, xyz[a]);
                hi[a] = top_wall(p, a, xyz[a] + 1);
            }
            fail += check_box(&g.cells[c], s, top, lo, hi, what);
            seen->tight_boxes += g.cells[c].box != GRID_BOX_FULL;
        }
        if (n <= h.hp.threshold) {
            seen->plain++;
            seen->at_threshold += n == h.hp.threshold;
            bool zero = true;
            for (int w = 0; w < 8; w++)
                zero &= rec->mask[w] == 0;
            if (!zero || rec->nsub || rec->subcells)
                BFAIL("plain cell %u (%u triangles) has a sub-grid mask or sub-cells", c, n);
            struct grid_cell plain = {.ntris = rec->ntris, .box = rec->box, .packets = rec->packets};
            if (rec->packets != h.top.cells[c].packets ||
                rec->npackets != grid_cell_npackets(&h.top.cells[c]) ||
                rec->box != h.top.cells[c].box)
                BFAIL("plain cell %u does not keep the top grid's packets and box", c);
            plain_packets += rec->npackets;
            fail += check_list(&plain, s, desc->watertight, sub, what);
            for (uint32_t i = 0; i < n; i++)
                if (!listed(top, n, sub[i]))
                    BFAIL("plain cell %u lists prim %u, the top grid's list does not", c, sub[i]);
            continue;
        }
        seen->subgridded++;
        nsubgrids++;
        if (h.top.cells[c].packets)
            BFAIL("sub-grid cell %u keeps its top-level packets too", c);
        uint32_t bits = 0;
        for (int w = 0; w < 8; w++)
            bits += (uint32_t)__builtin_popcountll(rec->mask[w]);
        if (rec->npackets || rec->nsub != bits)
            BFAIL("sub-grid cell %u: %u packets, nsub %u, %u mask bits", c, rec->npackets,
                  rec->nsub, bits);
        if (rec->nsub && (ea_host_ptr(rec->subcells) != next_sub))
            BFAIL("sub-grid cell %u: its sub-cell records do not follow the previous cell's", c);
        if (rec->nsub)
            next_sub = (const struct grid_cell *)ea_host_ptr(rec->subcells) + rec->nsub;
        nsubcells += rec->nsub;
        for (uint32_t k = 0; k < HGRID_SUBCELLS; k++) {
            if (!mask_bit(rec->mask, k))
                continue;
            const struct grid_cell *sc = (const struct grid_cell *)ea_host_ptr(rec->subcells) +
                                         hgrid_subrank(rec->mask, k);
            snprintf(what, sizeof what, "%s, top cell %u sub-cell %u", label, c, k);
            if (sc->ntris == 0) {
                BFAIL("cell %u: mask bit %u set for an empty sub-cell", c, k);
                continue;
            }
            fail += check_list(sc, s, desc->watertight, sub, what);
            seen->subrefs += sc->ntris;
            double lo[3], hi[3];
            sub_box(p, c, k, 0.0, lo, hi);
            fail += check_box(sc, s, sub, lo, hi, what);
            seen->tight_boxes += sc->box != GRID_BOX_FULL;
            /* Sub-cells are padded by the top cell's padding: GRID_CELL_PAD of a
             * top cell, HGRID_SUB times that of a sub-cell (three times it here). */
            sub_box(p, c, k, 3.0 * (double)GRID_CELL_PAD * HGRID_SUB, lo, hi);
            for (uint32_t i = 0; i < sc->ntris; i++) {
                if (!listed(top, n, sub[i]))
                    BFAIL("cell %u sub-cell %u lists prim %u, not one of the top cell's", c, k,
                          sub[i]);
                else if (!tri_box_d(lo, hi, &s->tris[sub[i]]))
                    BFAIL("cell %u sub-cell %u lists prim %u, which misses it", c, k, sub[i]);
            }
        }
    }
    /* Only the plain cells' packets stay: the dense cells' triangles are
     * not held twice. */
    if (h.nsubgrids && h.top.npackets != plain_packets)
        BFAIL("the top grid keeps %llu packets, its plain cells have %llu",
              (unsigned long long)h.top.npackets, (unsigned long long)plain_packets);
    if (r != h.nonempty || r != g.nonempty)
        BFAIL("%u set bits, %u records (%u non-empty cells in the grid)", r, h.nonempty,
              g.nonempty);
    if (nsubgrids != h.nsubgrids || nsubcells != h.nsubcells)
        BFAIL("%u sub-grids with %llu sub-cells, the build says %u and %llu", nsubgrids,
              (unsigned long long)nsubcells, h.nsubgrids, (unsigned long long)h.nsubcells);
    /* Every triangle is in every sub-cell it crosses (shrunk by 1e-4 of a
     * sub-cell: only rounding decides closer than that), brute force over
     * the triangle's box, independent of the lists. */
    for (uint32_t t = 0; t < s->ntris; t++) {
        const struct scene_tri *tr = &s->tris[t];
        int32_t c0[3], c1[3];
        for (int a = 0; a < 3; a++) {
            double mn = fmin(tr->v[0][a], fmin(tr->v[1][a], tr->v[2][a]));
            double mx = fmax(tr->v[0][a], fmax(tr->v[1][a], tr->v[2][a]));
            double cs = p->cell_size[a];
            c0[a] = (int32_t)floor((mn - (double)p->lo[a]) / cs) - 1;
            c1[a] = (int32_t)floor((mx - (double)p->lo[a]) / cs) + 1;
            c0[a] = c0[a] < 0 ? 0 : c0[a];
            c1[a] = c1[a] >= p->res[a] ? p->res[a] - 1 : c1[a];
        }
        for (int32_t z = c0[2]; z <= c1[2]; z++)
            for (int32_t y = c0[1]; y <= c1[1]; y++)
                for (int32_t x = c0[0]; x <= c1[0]; x++) {
                    uint32_t c = (uint32_t)(x + p->res[0] * (y + p->res[1] * z));
                    if (g.cells[c].ntris <= h.hp.threshold)
                        continue;
                    const struct hgrid_record *rec =
                        &h.records[hgrid_rank(h.top.bits, h.ranks, c)];
                    /* the sub-cells within one of the triangle's box */
                    int32_t xyz[3] = {x, y, z}, k0[3], k1[3];
                    for (int a = 0; a < 3; a++) {
                        double mn = fmin(tr->v[0][a], fmin(tr->v[1][a], tr->v[2][a]));
                        double mx = fmax(tr->v[0][a], fmax(tr->v[1][a], tr->v[2][a]));
                        double l = top_wall(p, a, xyz[a]), cs = p->cell_size[a] / HGRID_SUB;
                        k0[a] = (int32_t)floor((mn - l) / cs) - 1;
                        k1[a] = (int32_t)floor((mx - l) / cs) + 1;
                        k0[a] = k0[a] < 0 ? 0 : k0[a] > HGRID_SUB - 1 ? HGRID_SUB - 1 : k0[a];
                        k1[a] = k1[a] < 0 ? 0 : k1[a] > HGRID_SUB - 1 ? HGRID_SUB - 1 : k1[a];
                    }
                    for (uint32_t k = 0; k < HGRID_SUBCELLS; k++) {
                        int32_t kx = (int32_t)(k % 8), ky = (int32_t)((k / 8) % 8),
                                kz = (int32_t)(k / 64);
                        if (kx < k0[0] || kx > k1[0] || ky < k0[1] || ky > k1[1] ||
                            kz < k0[2] || kz > k1[2])
                            continue;
                        double lo[3], hi[3];
                        sub_box(p, c, k, -1e-4, lo, hi);
                        if (!tri_box_d(lo, hi, tr))
                            continue;
                        seen->required++;
                        bool in = false;
                        if (mask_bit(rec->mask, k)) {
                            const struct grid_cell *sc =
                                (const struct grid_cell *)ea_host_ptr(rec->subcells) +
                                hgrid_subrank(rec->mask, k);
                            const struct grid_packet *pk = ea_host_ptr(sc->packets);
                            for (uint32_t l = 0; l < sc->ntris && !in; l++)
                                in = pk[l / 4].prim[l % 4] == t;
                        }
                        if (!in)
                            BFAIL("prim %u crosses sub-cell %u of cell %u but is not listed "
                                  "there (mask bit %d)",
                                  t, k, c, mask_bit(rec->mask, k));
                    }
                }
    }
#undef BFAIL
    free(top);
    free(sub);
    grid_free(&g);
    hgrid_free(&h);
    return fail;
}

/* Forced small thresholds and few, dense top cells (most of them
 * sub-gridded), the default, one top cell, and the watertight packets. */
Test(hgrid_build, invariants_on_an_uneven_scene, .timeout = 60)
{
    struct scene *s = uneven("uneven", 0.0f, 10.0f, 11);
    const struct tracer_desc descs[] = {
        {.grid_lambda = 0.5f, .hgrid_threshold = 1},
        {.grid_lambda = 0.5f, .hgrid_threshold = 2},
        {.grid_lambda = 1.0f, .hgrid_threshold = 3},
        {.grid_lambda = 0.2f, .hgrid_threshold = 4},
        {.grid_lambda = 0.5f, .hgrid_threshold = 4, .watertight = true},
        {.grid_max_cells = 1, .hgrid_threshold = 1},
        {.grid_lambda = 0},
    };
    for (size_t i = 0; i < sizeof descs / sizeof descs[0]; i++) {
        char label[64];
        snprintf(label, sizeof label, "uneven, config %zu", i);
        struct build_seen seen;
        int fail = check_build(s, &descs[i], label, &seen);
        cr_log_info("%s: %u plain and %u sub-gridded cells (%u at the threshold), %llu "
                    "sub-cell references, %llu (triangle, sub-cell) crossings checked, %llu "
                    "boxes smaller than their cell",
                    label, seen.plain, seen.subgridded, seen.at_threshold,
                    (unsigned long long)seen.subrefs, (unsigned long long)seen.required,
                    (unsigned long long)seen.tight_boxes);
        cr_assert_eq(fail, 0, "%s: %d build invariants fail (see the log)", label, fail);
        cr_assert_gt(seen.subgridded, 0, "%s: the test needs sub-gridded cells", label);
        cr_assert_gt(seen.required, 0);
        cr_assert_gt(seen.tight_boxes, 0, "%s: some cell boxes must be smaller than the cell",
                     label);
        if (descs[i].grid_max_cells != 1)
            cr_assert_gt(seen.plain, 0, "%s: the test needs plain cells too", label);
    }
    /* Cells with exactly the threshold of triangles stay plain somewhere. */
    uint32_t at = 0;
    for (uint32_t thr = 1; thr <= 4; thr++) {
        struct tracer_desc d = {.grid_lambda = 0.5f, .hgrid_threshold = thr};
        struct build_seen seen;
        cr_assert_eq(check_build(s, &d, "uneven, threshold sweep", &seen), 0);
        at += seen.at_threshold;
    }
    cr_assert_gt(at, 0, "no cell held exactly the threshold: the boundary was not tested");
    scene_free(s);
}

/* The real thing: forest, default threshold, and forced small ones. */
Test(hgrid_build, invariants_on_forest, .timeout = 60)
{
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load("forest:tris=20000", NULL, &s, &e), ERR_OK, "%s", e.msg);
    const struct tracer_desc descs[] = {{0}, {.grid_lambda = 1.0f, .hgrid_threshold = 8}};
    for (size_t i = 0; i < sizeof descs / sizeof descs[0]; i++) {
        struct build_seen seen;
        char label[64];
        snprintf(label, sizeof label, "forest, config %zu", i);
        int fail = check_build(s, &descs[i], label, &seen);
        cr_assert_eq(fail, 0, "%s: %d build invariants fail (see the log)", label, fail);
        cr_assert_gt(seen.subgridded, 0, "%s: forest must have sub-gridded cells", label);
    }
    scene_free(s);
}

/* Offset of packet address x in array base (records hold addresses). */
static ptrdiff_t packet_at(ea_t x, const struct grid_packet *base)
{
    return x ? (const struct grid_packet *)ea_host_ptr(x) - base : -1;
}

/* --build-threads changes how fast the hierarchy is built, never what is
 * built: 2, 3 and 7 threads give the records, sub-cells and packets one
 * thread gives, byte for byte (addresses compared as positions in their
 * arrays), with each triangle test. */
Test(hgrid_build, builds_are_the_same_for_any_thread_count, .timeout = 120)
{
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load("forest:tris=60000", NULL, &s, &e), ERR_OK, "%s", e.msg);
    for (int wt = 0; wt < 2; wt++) {
        struct tracer_desc d1 = {.build_threads = 1, .watertight = wt, .hgrid_threshold = 24};
        struct hgrid one;
        cr_assert_eq(hgrid_build(s, &d1, &one, NULL, &e), ERR_OK, "%s", e.msg);
        cr_assert_gt(one.nsubgrids, 100, "the scene must give many sub-grids (%u)", one.nsubgrids);
        static const unsigned threads[] = {2, 3, 7};
        for (size_t k = 0; k < sizeof threads / sizeof threads[0]; k++) {
            struct tracer_desc dk = d1;
            dk.build_threads = threads[k];
            struct hgrid many;
            cr_assert_eq(hgrid_build(s, &dk, &many, NULL, &e), ERR_OK, "%s", e.msg);
            const char *what = wt ? "watertight" : "Moller-Trumbore";
            cr_assert_eq(one.nonempty, many.nonempty, "%u threads, %s: records", threads[k], what);
            cr_assert_eq(one.nsubcells, many.nsubcells, "%u threads, %s: sub-cells", threads[k],
                         what);
            cr_assert_eq(one.nsubpackets, many.nsubpackets, "%u threads, %s", threads[k], what);
            cr_assert_eq(one.top.npackets, many.top.npackets, "%u threads, %s", threads[k], what);
            cr_assert(!memcmp(one.ranks, many.ranks, one.hp.rank_bytes), "%u threads: ranks",
                      threads[k]);
            cr_assert(!memcmp(one.subpackets, many.subpackets,
                              one.nsubpackets * sizeof *one.subpackets),
                      "%u threads, %s: sub-cell packets differ", threads[k], what);
            cr_assert(!memcmp(one.top.packets, many.top.packets,
                              one.top.npackets * sizeof *one.top.packets),
                      "%u threads, %s: plain cells' packets differ", threads[k], what);
            for (uint32_t r = 0; r < one.nonempty; r++) {
                struct hgrid_record x = one.records[r], y = many.records[r];
                cr_assert_eq(packet_at(x.packets, one.top.packets),
                             packet_at(y.packets, many.top.packets), "record %u's packets", r);
                cr_assert_eq(x.subcells ? (const struct grid_cell *)ea_host_ptr(x.subcells) -
                                              one.subcells
                                        : -1,
                             y.subcells ? (const struct grid_cell *)ea_host_ptr(y.subcells) -
                                              many.subcells
                                        : -1,
                             "record %u's sub-cells", r);
                x.packets = y.packets = x.subcells = y.subcells = 0;
                cr_assert(!memcmp(&x, &y, sizeof x), "%u threads, %s: record %u differs",
                          threads[k], what, r);
            }
            for (uint64_t i = 0; i < one.nsubcells; i++) {
                const struct grid_cell *x = &one.subcells[i], *y = &many.subcells[i];
                cr_assert(x->ntris == y->ntris && x->box == y->box &&
                              packet_at(x->packets, one.subpackets) ==
                                  packet_at(y->packets, many.subpackets),
                          "%u threads, %s: sub-cell %llu differs", threads[k], what,
                          (unsigned long long)i);
            }
            hgrid_free(&many);
        }
        hgrid_free(&one);
    }
    scene_free(s);
}

/* ---- part 3: nearest hits ---------------------------------------------------------- */

static void log_ray(const char *who, const char *label, uint32_t i, const struct ray *r,
                    const struct hit *got, const struct hit *want, const char *want_who)
{
    cr_log_error("%s, %s, ray %u (kind %u): org (%.9g, %.9g, %.9g) dir (%.9g, %.9g, %.9g) t "
                 "(%.9g, %.9g): got prim %u t %.9g, %s prim %u t %.9g",
                 label, who, i, (unsigned)r->kind, (double)r->org[0], (double)r->org[1],
                 (double)r->org[2], (double)r->dir[0], (double)r->dir[1], (double)r->dir[2],
                 (double)r->tmin, (double)r->tmax, got->prim, (double)got->t, want_who,
                 want->prim, (double)want->t);
}

/* Whether a zero direction component leaves the ray outside, in that axis,
 * the top cell the DDA puts it in: the DDA keeps the cell floor((o - lo) *
 * inv_cell_size) in that axis for the whole walk, and the sub-grid walk must
 * still find the triangles across the wall (see
 * zero_component_rays_just_past_a_top_cell_wall). Logs the axes if asked. */
static bool past_a_wall(const struct grid_params *p, const struct ray *r, bool log)
{
    bool past = false;
    for (int a = 0; a < 3; a++) {
        if (r->dir[a] != 0.0f)
            continue;
        float o = r->org[a];
        int32_t c = (int32_t)floorf((o - p->lo[a]) * p->inv_cell_size[a]);
        c = c < 0 ? 0 : c >= p->res[a] ? p->res[a] - 1 : c;
        float lo = top_wall(p, a, c), hi = top_wall(p, a, c + 1);
        bool out = o < lo || o > hi;
        past |= out;
        if (log)
            cr_log_error("  ... axis %d: direction %s0, the DDA's top cell %d of [%.9g, %.9g]: "
                         "the origin %.9g is %s",
                         a, signbit(r->dir[a]) ? "-" : "+", c, (double)lo, (double)hi, (double)o,
                         out ? "OUTSIDE the cell's box" : "inside it");
    }
    return past;
}

/* Traces rays with the hgrid under desc, the grid under the same desc and
 * Embree. The hgrid must agree with the brute force on every unambiguous
 * ray and with the grid on every ray (the same intersection code over the
 * same top grid: only ties may pick other triangles, and verify_classify
 * accepts those). Rays with a zero component just past a top-cell wall (a
 * bug until 1eb9843) are counted apart, so that each failure names its
 * kind. Too
 * many ambiguous rays or too few hits fail too: the test would mean
 * nothing. */
static void check_rays(const char *label, const struct scene *s, const struct tracer_desc *desc,
                       const struct ray *rays, uint32_t n, double max_skipped)
{
    struct hit *hh = calloc(n, sizeof *hh), *hg = calloc(n, sizeof *hg),
               *he = calloc(n, sizeof *he);
    struct brute_expect *ex = calloc(n, sizeof *ex);
    cr_assert(hh && hg && he && ex);
    uint32_t skipped = 0, hits = 0;
    for (uint32_t i = 0; i < n; i++) {
        ex[i] = brute_nearest(s, &rays[i]);
        skipped += ex[i].ambiguous;
        hits += !ex[i].ambiguous && ex[i].h.prim != HIT_NONE;
    }
    fixture_trace(&hgrid_tracer, s, desc, rays, hh, n, 2);
    fixture_trace(&grid_tracer, s, desc, rays, hg, n, 2);
    struct tracer_desc none = {0};
    fixture_trace(&embree_tracer, s, &none, rays, he, n, 2);
    struct hgrid h = build_hgrid(s, desc);
    uint32_t bad_brute = 0, bad_grid = 0, bad_embree = 0, other = 0, past = 0;
    for (uint32_t i = 0; i < n; i++) {
        double dt;
        bool vs_brute = !ex[i].ambiguous &&
                        verify_classify(&rays[i], &hh[i], &ex[i].h, &dt) != VERIFY_AGREE;
        bool vs_grid = verify_classify(&rays[i], &hh[i], &hg[i], &dt) != VERIFY_AGREE;
        if (!ex[i].ambiguous &&
            verify_classify(&rays[i], &he[i], &ex[i].h, &dt) != VERIFY_AGREE &&
            bad_embree++ < 4)
            log_ray("embree", label, i, &rays[i], &he[i], &ex[i].h, "brute force");
        if (!vs_brute && !vs_grid)
            continue;
        bad_brute += vs_brute;
        bad_grid += vs_grid;
        bool known = past_a_wall(&h.top.p, &rays[i], false);
        uint32_t k = known ? past++ : other++;
        if (k < (known ? 2u : 8u)) {
            log_ray("hgrid", label, i, &rays[i], &hh[i], &hg[i], "grid");
            cr_log_error("  ... Embree: prim %u t %.9g; brute force: prim %u t %.9g%s",
                         he[i].prim, (double)he[i].t, ex[i].h.prim, (double)ex[i].h.t,
                         ex[i].ambiguous ? " (ambiguous)" : "");
            past_a_wall(&h.top.p, &rays[i], true);
        }
    }
    cr_log_info("%s: %u rays, %u ambiguous, %u hits; the hgrid disagrees with the brute force "
                "on %u, with the grid on %u (%u of them zero components past a wall); Embree "
                "with the brute force on %u",
                label, n, skipped, hits, bad_brute, bad_grid, past, bad_embree);
    cr_expect_eq(bad_embree, 0, "%s: Embree disagrees with the brute force on %u rays", label,
                 bad_embree);
    cr_assert_eq(other, 0, "%s: the hgrid disagrees with the brute force or the grid on %u of %u "
                 "rays", label, other, n);
    cr_assert_eq(past, 0, "%s: the hgrid disagrees with the brute force or the grid on %u of %u "
                 "rays whose zero direction component leaves them outside their DDA cell (see "
                 "zero_component_rays_just_past_a_top_cell_wall)", label, past, n);
    cr_assert_leq(skipped, (uint32_t)(max_skipped * n) + 1,
                  "%s: %u of %u rays ambiguous: the test has lost its teeth", label, skipped, n);
    cr_assert_gt(hits, n / 10, "%s: only %u of %u rays hit: the test has lost its teeth", label,
                 hits, n);
    hgrid_free(&h);
    free(hh);
    free(hg);
    free(he);
    free(ex);
}

/* A direction: random, axis-parallel with signed zeros in the other two
 * components, or in a plane of two axes with a signed zero in the third. */
static void hard_dir(struct rng *r, float d[3])
{
    uint32_t k = rng_below(r, 4);
    if (k == 0) {
        for (int a = 0; a < 3; a++)
            d[a] = rng_below(r, 2) ? 0.0f : -0.0f;
        d[rng_below(r, 3)] = rng_below(r, 2) ? 1.0f : -1.0f;
    } else if (k == 1) {
        rng_dir(r, d);
        d[rng_below(r, 3)] = rng_below(r, 2) ? 0.0f : -0.0f;
    } else {
        rng_dir(r, d);
    }
}

/* A point inside a random sub-gridded top cell of h: anywhere, on one of its
 * sub-cell walls, or on a sub-cell corner (all DDA formulas). */
static void point_in_dense_cell(struct rng *r, const struct hgrid *h, const uint32_t *dense,
                                uint32_t ndense, float o[3])
{
    const struct grid_params *p = &h->top.p;
    int32_t xyz[3];
    cell_xyz(p, dense[rng_below(r, ndense)], xyz);
    uint32_t k = rng_below(r, 3);
    for (int a = 0; a < 3; a++) {
        float lo = top_wall(p, a, xyz[a]), hi = top_wall(p, a, xyz[a] + 1);
        o[a] = rng_uniform(r, lo, hi);
        if (k == 2 || (k == 1 && rng_below(r, 2)))
            o[a] = sub_wall(p, a, xyz[a], (int32_t)rng_below(r, HGRID_SUB + 1));
    }
}

/* The sub-gridded top cells of h. */
static uint32_t dense_cells(const struct hgrid *h, uint32_t *out)
{
    uint32_t n = 0;
    for (uint32_t c = 0; c < h->top.p.ncells; c++)
        if (h->top.cells[c].ntris > h->hp.threshold)
            out[n++] = c;
    return n;
}

/* Random rays for s built under desc: half from around and inside the
 * scene's box (random origins, origins on top-cell walls), half starting
 * inside sub-gridded cells as secondary rays do (depth 1, reflection rays
 * and shadow rays to a point with tmax its distance: any-hit). */
static struct ray *random_rays(const struct scene *s, const struct tracer_desc *desc, uint32_t n,
                               uint64_t seed)
{
    struct hgrid h = build_hgrid(s, desc);
    const struct grid_params *p = &h.top.p;
    uint32_t *dense = malloc(p->ncells * sizeof *dense);
    cr_assert_not_null(dense);
    uint32_t ndense = dense_cells(&h, dense);
    cr_assert_gt(ndense, 0, "the scene needs sub-gridded cells");
    struct ray *rays = calloc(n, sizeof *rays);
    cr_assert_not_null(rays);
    struct rng r = {seed};
    for (uint32_t i = 0; i < n; i++) {
        float o[3], d[3];
        if (i % 2 == 0) {
            uint32_t k = rng_below(&r, 3);
            for (int a = 0; a < 3; a++) {
                float ext = p->hi[a] - p->lo[a];
                o[a] = k == 0 ? rng_uniform(&r, p->lo[a] - ext, p->hi[a] + ext)
                              : rng_uniform(&r, p->lo[a], p->hi[a]);
                if (k == 2 && rng_below(&r, 2))
                    o[a] = top_wall(p, a, (int32_t)rng_below(&r, (uint32_t)p->res[a] + 1));
            }
            hard_dir(&r, d);
            float tmin = 0, tmax = INFINITY;
            if (rng_below(&r, 6) == 0) {
                tmin = rng_uniform(&r, 0, 0.5f * (p->hi[0] - p->lo[0]));
                tmax = tmin + rng_uniform(&r, 0, p->hi[0] - p->lo[0]);
            }
            rays[i] = mkray(o, d, tmin, tmax, rng_below(&r, 6) == 0 ? RAY_SHADOW : RAY_PRIMARY);
            continue;
        }
        point_in_dense_cell(&r, &h, dense, ndense, o);
        if (rng_below(&r, 4) == 0) {
            /* to a point: a shadow ray that ends there */
            float q[3];
            point_in_dense_cell(&r, &h, dense, ndense, q);
            for (int a = 0; a < 3; a++)
                d[a] = q[a] - o[a];
            if (d[0] == 0 && d[1] == 0 && d[2] == 0)
                d[0] = 1;
            rays[i] = mkray(o, d, 1e-4f, 1.0f, RAY_SHADOW);
        } else {
            hard_dir(&r, d);
            rays[i] = mkray(o, d, 1e-4f, INFINITY, RAY_REFLECT);
        }
    }
    free(dense);
    hgrid_free(&h);
    return rays;
}

/* Forced thresholds on few dense top cells, one top cell holding the whole
 * scene's sub-grid, eight top cells, watertight packets, the switches off,
 * many top cells without and with block skipping (the top-level walk jumps
 * across empty 8x8x8 blocks), the default, and without cell boxes or
 * walk-on. */
static const struct tracer_desc CONFIGS[] = {
    {.grid_lambda = 0.5f, .hgrid_threshold = 2},
    {.grid_lambda = 1.0f, .hgrid_threshold = 4},
    {.grid_max_cells = 1, .hgrid_threshold = 1},
    {.grid_max_cells = 8, .hgrid_threshold = 1},
    {.grid_lambda = 0.5f, .hgrid_threshold = 2, .watertight = true},
    {.grid_lambda = 0.5f, .hgrid_threshold = 2, .no_unroll = true, .no_microcache = true},
    {.grid_lambda = 4.0f, .hgrid_threshold = 2},
    {.grid_lambda = 4.0f, .hgrid_threshold = 2, .block_skip = true},
    {.grid_lambda = 0},
    {.grid_lambda = 0.5f, .hgrid_threshold = 2, .no_cell_boxes = true},
    {.grid_lambda = 0.5f, .hgrid_threshold = 2, .no_walk_on = true},
};
static const char *const CONFIG_NAMES[] = {
    "lambda 0.5, threshold 2", "lambda 1, threshold 4", "1 top cell",
    "8 top cells",             "watertight",            "no unroll, no micro-cache",
    "lambda 4, threshold 2",   "lambda 4, block skip",  "default",
    "lambda 0.5, threshold 2, no cell boxes", "lambda 0.5, threshold 2, no walk-on"};
#define NCONFIGS (sizeof CONFIGS / sizeof CONFIGS[0])

/* Every configuration, or (all = false, for the other scales) the ones
 * that change the geometry: few dense top cells, one top cell, watertight,
 * many top cells with block skipping. */
static void random_case(const char *name, float off, float size, uint64_t seed, bool all)
{
    struct scene *s = uneven(name, off, size, seed);
    for (size_t c = 0; c < NCONFIGS; c++) {
        if (!all && c != 0 && c != 2 && c != 4 && c != 7)
            continue;
        struct ray *rays = random_rays(s, &CONFIGS[c], 2000, seed * 100 + c);
        char label[128];
        snprintf(label, sizeof label, "%s, %s", name, CONFIG_NAMES[c]);
        check_rays(label, s, &CONFIGS[c], rays, 2000, 0.05);
        free(rays);
    }
    scene_free(s);
}

Test(hgrid_trace, random_rays_outside_and_inside_dense_cells, .timeout = 60)
{
    random_case("uneven", 0.0f, 10.0f, 1, true);
}

/* Rays with one tiny direction component (a ulp or so of the coordinates,
 * as between two points on one sub-cell wall) starting inside dense cells:
 * their tMax and tDelta on that axis are ~1e6, so the cell entry must come
 * from the walls, not from tMax - tDelta (a regression: the sub-grid walk
 * once started behind the cell's exit and missed its triangles). */
Test(hgrid_trace, tiny_direction_components_in_dense_cells, .timeout = 60)
{
    struct scene *s = uneven("uneven tiny components", 0.0f, 10.0f, 4);
    const struct tracer_desc desc = {.grid_lambda = 0.5f, .hgrid_threshold = 2};
    struct hgrid h = build_hgrid(s, &desc);
    uint32_t *dense = malloc(h.top.p.ncells * sizeof *dense);
    cr_assert_not_null(dense);
    uint32_t ndense = dense_cells(&h, dense);
    cr_assert_gt(ndense, 0);
    enum { N = 2000 };
    struct ray *rays = calloc(N, sizeof *rays);
    cr_assert_not_null(rays);
    struct rng r = {77};
    for (uint32_t i = 0; i < N; i++) {
        /* From inside a dense cell, or from the top-cell wall the tiny axis
         * crosses (where tMax and tDelta on it nearly cancel), towards a
         * point a few ulps off along that axis. */
        float o[3], q[3], d[3];
        int32_t xyz[3];
        uint32_t c = dense[rng_below(&r, ndense)];
        cell_xyz(&h.top.p, c, xyz);
        for (int k = 0; k < 3; k++)
            o[k] = rng_uniform(&r, top_wall(&h.top.p, k, xyz[k]), top_wall(&h.top.p, k, xyz[k] + 1));
        point_in_dense_cell(&r, &h, dense, ndense, q);
        uint32_t a = rng_below(&r, 3);
        if (rng_below(&r, 4))
            o[a] = top_wall(&h.top.p, (int)a, xyz[a] + (int32_t)rng_below(&r, 2));
        q[a] = o[a];
        for (uint32_t k = rng_below(&r, 3) + 1; k > 0; k--)
            q[a] = nextafterf(q[a], rng_below(&r, 2) ? INFINITY : -INFINITY);
        for (int k = 0; k < 3; k++)
            d[k] = q[k] - o[k];
        if (d[(a + 1) % 3] == 0 && d[(a + 2) % 3] == 0)
            d[(a + 1) % 3] = 1;
        rays[i] = i % 2 ? mkray(o, d, 1e-4f, 1.0f, RAY_SHADOW)
                        : mkray(o, d, 1e-4f, INFINITY, RAY_REFLECT);
    }
    check_rays("uneven, tiny components", s, &desc, rays, N, 0.05);
    free(rays);
    free(dense);
    hgrid_free(&h);
    scene_free(s);
}

Test(hgrid_trace, random_rays_tiny_scale, .timeout = 60)
{
    random_case("uneven 1e-3", -4e-4f, 1e-3f, 2, false);
}

Test(hgrid_trace, random_rays_far_from_origin, .timeout = 60)
{
    random_case("uneven +1e4", 1e4f, 10.0f, 3, false);
}

/* A scene dense everywhere (every top cell sub-gridded) and rays that meet
 * the top grid's edges and corners exactly, computed from the build's box
 * and cell size: towards edge and corner points from outside and inside,
 * along edges and walls with signed zeros, and along the diagonals through
 * corners; the same at sub-cell walls. */
Test(hgrid_trace, rays_through_top_cell_edges_and_corners, .timeout = 60)
{
    struct scene *s = fixture_scene_begin("dense");
    struct rng r = {21};
    add_bounds(s, 0.0f, 8.0f);
    float mid[3] = {4, 4, 4};
    add_soup(s, &r, 1200, mid, 8.0f, 0.12f);
    fixture_scene_end(s);
    const struct tracer_desc descs[] = {{.grid_max_cells = 27, .hgrid_threshold = 2},
                                        {.grid_max_cells = 64, .hgrid_threshold = 2},
                                        {.grid_max_cells = 64, .hgrid_threshold = 2,
                                         .watertight = true}};
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct hgrid h = build_hgrid(s, &descs[di]);
        const struct grid_params *p = &h.top.p;
        cr_assert_eq(h.nsubgrids, h.nonempty, "every top cell must be sub-gridded (%u of %u)",
                     h.nsubgrids, h.nonempty);
        cr_assert_geq(p->res[0], 3);
        enum { N = 4000 };
        struct ray *rays = calloc(N, sizeof *rays);
        cr_assert_not_null(rays);
        for (uint32_t i = 0; i < N; i++) {
            float q[3], o[3], d[3];
            int32_t cell[3];
            bool sub = rng_below(&r, 4) == 0; /* sub-cell walls instead of top-cell walls */
            for (int a = 0; a < 3; a++) {
                cell[a] = (int32_t)rng_below(&r, (uint32_t)p->res[a]);
                q[a] = sub ? sub_wall(p, a, cell[a], (int32_t)rng_below(&r, HGRID_SUB + 1))
                           : top_wall(p, a, (int32_t)rng_below(&r, (uint32_t)p->res[a] + 1));
            }
            uint32_t kind = i % 5;
            int free_axis = (int)rng_below(&r, 3);
            if (kind == 0 || kind == 1) {
                /* towards an edge point (kind 0) or a corner (kind 1) from
                 * outside or inside */
                if (kind == 0)
                    q[free_axis] = rng_uniform(&r, top_wall(p, free_axis, cell[free_axis]),
                                               top_wall(p, free_axis, cell[free_axis] + 1));
                bool outside = rng_below(&r, 2);
                for (int a = 0; a < 3; a++) {
                    float ext = p->hi[a] - p->lo[a];
                    o[a] = outside ? rng_uniform(&r, p->lo[a] - ext, p->hi[a] + ext)
                                   : rng_uniform(&r, p->lo[a], p->hi[a]);
                    d[a] = q[a] - o[a];
                }
            } else if (kind == 2) {
                /* along an edge: two coordinates on walls, ±0 components */
                memcpy(o, q, sizeof o);
                o[free_axis] = rng_uniform(&r, p->lo[free_axis] - 1, p->hi[free_axis] + 1);
                for (int a = 0; a < 3; a++)
                    d[a] = rng_below(&r, 2) ? 0.0f : -0.0f;
                d[free_axis] = rng_below(&r, 2) ? 1.0f : -1.0f;
            } else if (kind == 3) {
                /* in a wall: one coordinate on it, that component ±0 */
                int wall = (int)rng_below(&r, 3);
                for (int a = 0; a < 3; a++)
                    o[a] = a == wall ? q[a] : rng_uniform(&r, p->lo[a] - 1, p->hi[a] + 1);
                rng_dir(&r, d);
                d[wall] = rng_below(&r, 2) ? 0.0f : -0.0f;
                if (rng_below(&r, 2)) /* and along a second axis: an edge-parallel ray */
                    d[(wall + 1 + (int)rng_below(&r, 2)) % 3] = rng_below(&r, 2) ? 0.0f : -0.0f;
            } else {
                /* along a diagonal through corners: from a corner, a step of
                 * one cell (or sub-cell) per axis */
                memcpy(o, q, sizeof o);
                for (int a = 0; a < 3; a++)
                    d[a] = (rng_below(&r, 2) ? 1.0f : -1.0f) * p->cell_size[a] *
                           (sub ? 1.0f / HGRID_SUB : 1.0f);
            }
            if (d[0] == 0 && d[1] == 0 && d[2] == 0)
                d[0] = 1;
            enum ray_kind k = rng_below(&r, 6) == 0 ? RAY_SHADOW : RAY_PRIMARY;
            rays[i] = mkray(o, d, k == RAY_SHADOW ? 1e-4f : 0.0f, INFINITY, k);
        }
        char label[96];
        snprintf(label, sizeof label, "edges and corners, top %dx%dx%d%s", p->res[0], p->res[1],
                 p->res[2], descs[di].watertight ? ", watertight" : "");
        check_rays(label, s, &descs[di], rays, N, 0.15);
        free(rays);
        hgrid_free(&h);
    }
    scene_free(s);
}

/* Secondary rays start inside sub-grids: origins anywhere in dense cells,
 * on sub-cell walls and corners and on the triangles themselves (offset
 * along the normal, as shading spawns them), in every direction: random,
 * the six axis directions with each sign of zero in the other components,
 * and the twelve two-axis diagonals. */
Test(hgrid_trace, secondary_rays_from_inside_dense_cells, .timeout = 60)
{
    struct scene *s = uneven("uneven", 0.0f, 10.0f, 5);
    const struct tracer_desc descs[] = {{.grid_lambda = 0.5f, .hgrid_threshold = 2},
                                        {.grid_max_cells = 1, .hgrid_threshold = 1}};
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct hgrid h = build_hgrid(s, &descs[di]);
        /* The dense cells' triangles, from the uniform grid of the same
         * description (the hierarchy keeps packets for its plain cells only). */
        struct grid g;
        struct err e = {0};
        cr_assert_eq(grid_build(s, &descs[di], &g, NULL, &e), ERR_OK, "grid_build: %s", e.msg);
        uint32_t *dense = malloc(h.top.p.ncells * sizeof *dense);
        cr_assert_not_null(dense);
        uint32_t ndense = dense_cells(&h, dense);
        enum { N = 4000 };
        struct ray *rays = calloc(N, sizeof *rays);
        cr_assert_not_null(rays);
        struct rng r = {40 + di};
        for (uint32_t i = 0; i < N; i++) {
            float o[3], d[3];
            if (i % 3 == 0) {
                /* on a triangle of a dense cell, just off its surface */
                const struct grid_cell *gc = &g.cells[dense[rng_below(&r, ndense)]];
                const struct grid_packet *pk = ea_host_ptr(gc->packets);
                uint32_t l = rng_below(&r, gc->ntris);
                const struct scene_tri *t = &s->tris[pk[l / 4].prim[l % 4]];
                float u = rng_uniform(&r, 0, 1), v = rng_uniform(&r, 0, 1 - u);
                const float *ng = s->shading[pk[l / 4].prim[l % 4]].ng;
                float side = rng_below(&r, 2) ? 1e-4f : -1e-4f;
                for (int a = 0; a < 3; a++)
                    o[a] = (1 - u - v) * t->v[0][a] + u * t->v[1][a] + v * t->v[2][a] +
                           side * ng[a];
            } else {
                point_in_dense_cell(&r, &h, dense, ndense, o);
            }
            uint32_t k = rng_below(&r, 3);
            if (k == 0) {
                rng_dir(&r, d);
            } else if (k == 1) {
                /* one of 24: the axis, its sign, the signs of the two zeros */
                uint32_t j = rng_below(&r, 24);
                int a = (int)(j % 3);
                d[(a + 1) % 3] = (j / 6) % 2 ? -0.0f : 0.0f;
                d[(a + 2) % 3] = (j / 12) % 2 ? -0.0f : 0.0f;
                d[a] = (j / 3) % 2 ? -1.0f : 1.0f;
            } else {
                int z = (int)rng_below(&r, 3);
                for (int b = 0; b < 3; b++)
                    d[b] = rng_below(&r, 2) ? 1.0f : -1.0f;
                d[z] = rng_below(&r, 2) ? 0.0f : -0.0f;
            }
            bool shadow = rng_below(&r, 5) == 0;
            rays[i] = mkray(o, d, 1e-5f, shadow ? rng_uniform(&r, 0.01f, 3.0f) : INFINITY,
                            shadow ? RAY_SHADOW : RAY_REFLECT);
        }
        char label[64];
        snprintf(label, sizeof label, "secondary rays, %s", di ? "1 top cell" : "lambda 0.5");
        check_rays(label, s, &descs[di], rays, N, 0.1);
        free(rays);
        free(dense);
        grid_free(&g);
        hgrid_free(&h);
    }
    scene_free(s);
}

/* A big quad runs through every sub-cell the rays cross (they are nearly
 * parallel to it) and is hit far beyond the sub-cell it is first met in: a
 * candidate that must survive sub-cell and top-cell exits, while a small
 * triangle in a sub-cell in between must win. One top cell (the whole scene
 * is one 8x8x8 sub-grid) and eight. Shadow rays end before, between and
 * after the two. */
Test(hgrid_trace, candidate_behind_a_big_triangle, .timeout = 30)
{
    struct scene *s = fixture_scene_begin("quad and small triangles");
    const float zq = 5.3f;
    float q0[3] = {0, 0, zq}, q1[3] = {10, 0, zq}, q2[3] = {10, 10, zq}, q3[3] = {0, 10, zq};
    uint32_t qa = fixture_tri(s, q0, q1, q2), qb = fixture_tri(s, q0, q2, q3);
    add_bounds(s, 0.0f, 10.0f);
    const float ys[] = {0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 6.5f, 7.5f, 8.5f};
    const float xs[] = {1.5f, 2.2f, 3.4f, 4.6f, 6.3f, 7.5f, 8.5f, 9.4f};
    enum { ROWS = 8 };
    uint32_t small[ROWS];
    for (int k = 0; k < ROWS; k++) {
        float zr = 5.2f + 0.02f * (xs[k] - 0.5f);
        float a[3] = {xs[k], ys[k] - 0.3f, zr - 0.05f}, b[3] = {xs[k], ys[k] + 0.3f, zr - 0.05f},
              c[3] = {xs[k], ys[k], zr + 0.05f};
        small[k] = fixture_tri(s, a, b, c);
    }
    fixture_scene_end(s);
    const struct tracer_desc descs[] = {{.grid_max_cells = 1, .hgrid_threshold = 1},
                                        {.grid_max_cells = 8, .hgrid_threshold = 1},
                                        {.grid_max_cells = 1, .hgrid_threshold = 1,
                                         .watertight = true},
                                        {.grid_max_cells = 8, .hgrid_threshold = 1,
                                         .no_microcache = true, .no_direct_secondary = true}};
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct hgrid h = build_hgrid(s, &descs[di]);
        cr_assert_gt(h.nsubgrids, 0);
        hgrid_free(&h);
        struct ray rays[ROWS * 8];
        uint32_t want[ROWS * 8];
        const uint32_t MISS = HIT_NONE - 1, QUAD = HIT_NONE;
        uint32_t n = 0;
        for (int k = 0; k < ROWS; k++) {
            float o[3] = {0.5f, ys[k], 5.2f}, d[3] = {1, 0, 0.02f};
            float t_small = xs[k] - 0.5f, t_quad = 5.0f;
            uint32_t nearest = xs[k] < 5.5f ? small[k] : QUAD;
            float t_near = fminf(t_small, t_quad), t_far = fmaxf(t_small, t_quad);
            want[n] = nearest;
            rays[n++] = mkray(o, d, 0, INFINITY, RAY_PRIMARY);
            float o2[3] = {10.5f, ys[k], 5.2f + 0.2f}, dr[3] = {-1, 0, -0.02f};
            want[n] = xs[k] > 5.5f ? small[k] : QUAD;
            rays[n++] = mkray(o2, dr, 0, INFINITY, RAY_PRIMARY);
            want[n] = xs[k] < 5.5f ? QUAD : small[k];
            rays[n++] = mkray(o, d, 0.5f * (t_near + t_far), INFINITY, RAY_REFLECT);
            want[n] = MISS;
            rays[n++] = mkray(o, d, 0, t_near - 0.5f, RAY_PRIMARY);
            want[n] = MISS;
            rays[n++] = mkray(o, d, 0, t_near - 0.5f, RAY_SHADOW);
            want[n] = nearest;
            rays[n++] = mkray(o, d, 0, 0.5f * (t_near + t_far), RAY_SHADOW);
            want[n] = xs[k] < 5.5f ? QUAD : small[k];
            rays[n++] = mkray(o, d, 0.5f * (t_near + t_far), INFINITY, RAY_SHADOW);
            want[n] = MISS;
            rays[n++] = mkray(o, d, t_far + 0.5f, INFINITY, RAY_SHADOW);
        }
        struct hit hits[ROWS * 8];
        fixture_trace(&hgrid_tracer, s, &descs[di], rays, hits, n, 1);
        int bad = 0;
        for (uint32_t i = 0; i < n; i++) {
            bool ok = want[i] == MISS   ? hits[i].prim == HIT_NONE
                      : want[i] == QUAD ? (hits[i].prim == qa || hits[i].prim == qb)
                                        : hits[i].prim == want[i];
            if (rays[i].kind == RAY_SHADOW && want[i] != MISS)
                ok = hits[i].prim != HIT_NONE;
            if (!ok) {
                cr_log_error("config %zu, ray %u (kind %u, t (%g, %g)): got prim %u at t %g, "
                             "expected %s %u",
                             di, i, (unsigned)rays[i].kind, (double)rays[i].tmin,
                             (double)rays[i].tmax, hits[i].prim, (double)hits[i].t,
                             want[i] == MISS ? "a miss" : want[i] == QUAD ? "the quad" : "prim",
                             want[i] == MISS || want[i] == QUAD ? 0 : want[i]);
                bad++;
            }
        }
        cr_assert_eq(bad, 0, "config %zu: %d rays wrong (see the log)", di, bad);
        check_rays("quad and small triangles", s, &descs[di], rays, n, 0.0);
    }
    scene_free(s);
}

/* A top cell whose triangles all lie in one sub-cell: a tiny dense cluster
 * in the first sub-cell of one top cell and another in the last sub-cell of
 * another (2x2x2 top cells of 4 units, sub-cells of half a unit). The first
 * cluster holds more triangles than one triangle buffer (48 packets), so
 * its list arrives in pieces. Exactly one mask bit each; rays at the
 * clusters from all around, from inside them, along axes, shadow rays. */
Test(hgrid_trace, all_triangles_of_a_top_cell_in_one_sub_cell, .timeout = 30)
{
    struct scene *s = fixture_scene_begin("clusters");
    struct rng r = {77};
    add_bounds(s, 0.0f, 8.0f);
    const float ca[3] = {4.25f, 0.25f, 4.25f}; /* top cell (1, 0, 1), sub-cell (0, 0, 0) */
    const float cb[3] = {3.75f, 7.75f, 3.75f}; /* top cell (0, 1, 0), sub-cell (7, 7, 7) */
    uint32_t first_a = s->ntris;
    add_soup(s, &r, 300, ca, 0.3f, 0.3f);
    uint32_t first_b = s->ntris;
    add_soup(s, &r, 40, cb, 0.3f, 0.3f);
    uint32_t end_b = s->ntris;
    fixture_scene_end(s);
    const struct tracer_desc descs[] = {{.grid_max_cells = 8, .hgrid_threshold = 4},
                                        {.grid_max_cells = 8, .hgrid_threshold = 4,
                                         .watertight = true}};
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct hgrid h = build_hgrid(s, &descs[di]);
        const struct grid_params *p = &h.top.p;
        cr_assert(p->res[0] == 2 && p->res[1] == 2 && p->res[2] == 2, "top grid %dx%dx%d",
                  p->res[0], p->res[1], p->res[2]);
        const uint32_t cell_a = 1 + 2 * 0 + 4 * 1, cell_b = 0 + 2 * 1 + 4 * 0;
        const uint32_t want_k[2] = {0, HGRID_SUBCELLS - 1}, want_n[2] = {first_b - first_a,
                                                                          end_b - first_b};
        const uint32_t cells[2] = {cell_a, cell_b};
        for (int j = 0; j < 2; j++) {
            const struct hgrid_record *rec =
                &h.records[hgrid_rank(h.top.bits, h.ranks, cells[j])];
            uint32_t bits = 0;
            for (int w = 0; w < 8; w++)
                bits += (uint32_t)__builtin_popcountll(rec->mask[w]);
            cr_assert_eq(rec->ntris, want_n[j], "cluster %d: top cell %u holds %u triangles", j,
                         cells[j], rec->ntris);
            cr_assert_eq(bits, 1, "cluster %d: %u mask bits, the cluster fills one sub-cell", j,
                         bits);
            cr_assert_eq(rec->nsub, 1);
            cr_assert(mask_bit(rec->mask, want_k[j]), "cluster %d: not in sub-cell %u", j,
                      want_k[j]);
            const struct grid_cell *sc = ea_host_ptr(rec->subcells);
            cr_assert_eq(sc->ntris, want_n[j], "cluster %d: its sub-cell lists %u of %u", j,
                         sc->ntris, want_n[j]);
        }
        cr_assert_gt((first_b - first_a + 3) / 4, 48, "cluster a must overflow a buffer");
        hgrid_free(&h);
        enum { N = 3000 };
        struct ray *rays = calloc(N, sizeof *rays);
        cr_assert_not_null(rays);
        for (uint32_t i = 0; i < N; i++) {
            const float *c = i % 2 ? cb : ca;
            float o[3], d[3], q[3];
            for (int a = 0; a < 3; a++)
                q[a] = c[a] + rng_uniform(&r, -0.15f, 0.15f);
            uint32_t k = rng_below(&r, 4);
            if (k == 0) { /* from all around, at a point of the cluster */
                float u[3];
                rng_dir(&r, u);
                for (int a = 0; a < 3; a++) {
                    o[a] = q[a] + 6.0f * u[a];
                    d[a] = q[a] - o[a];
                }
            } else if (k == 1) { /* along an axis through the cluster, signed zeros */
                int a = (int)rng_below(&r, 3);
                memcpy(o, q, sizeof o);
                o[a] = rng_below(&r, 2) ? -1.0f : 9.0f;
                for (int b = 0; b < 3; b++)
                    d[b] = rng_below(&r, 2) ? 0.0f : -0.0f;
                d[a] = o[a] < 0 ? 1.0f : -1.0f;
            } else { /* from inside, any direction */
                memcpy(o, q, sizeof o);
                hard_dir(&r, d);
            }
            bool shadow = rng_below(&r, 4) == 0;
            rays[i] = mkray(o, d, k >= 2 ? 1e-5f : 0.0f,
                            shadow ? rng_uniform(&r, 0.05f, 1.5f) : INFINITY,
                            shadow ? RAY_SHADOW : k >= 2 ? RAY_REFLECT : RAY_PRIMARY);
        }
        check_rays(descs[di].watertight ? "clusters, watertight" : "clusters", s, &descs[di],
                   rays, N, 0.1);
        free(rays);
    }
    scene_free(s);
}

/* A ray with a zero direction component whose origin lies a few ulps past
 * a top-cell wall can be placed by the DDA's floor((o - lo) *
 * inv_cell_size) in the cell on the other side of the wall (the wall as
 * subgrid_of computes it, c * cell_size + lo). It never steps in that axis,
 * so it walks a whole column or row of such cells; the grid tests their
 * whole lists, which hold the triangles across the wall (padded insertion).
 * The sub-grid walk must find them too. Until 1eb9843 it clipped the ray to
 * the cell's box (dda_setup), found it outside in that axis and tested
 * nothing: all 128 rays below missed the stack (the grid hit every one).
 * Rays: every float within 64 ulps of the top-cell walls x = c and y = c,
 * through a stack of triangles that cross the walls, along +z and -z with
 * signed zeros; those where the DDA's cell is the wall's side (and exactly
 * on the wall) are controls. */
Test(hgrid_trace, zero_component_rays_just_past_a_top_cell_wall, .timeout = 30)
{
    struct scene *s = fixture_scene_begin("stack across a wall");
    add_bounds(s, -3.7f, 3.6f);
    for (int i = 0; i < 8; i++) {
        float z = -3.0f + 0.8f * (float)i;
        float a[3] = {-2.5f, -2.5f, z}, b[3] = {2.5f, -2.5f, z + 0.05f},
              c[3] = {0.1f, 2.9f, z + 0.1f};
        fixture_tri(s, a, b, c);
    }
    fixture_scene_end(s);
    const struct tracer_desc desc = {.grid_max_cells = 8, .hgrid_threshold = 2};
    struct hgrid h = build_hgrid(s, &desc);
    struct grid_params p = h.top.p;
    cr_assert_gt(h.nsubgrids, 0);
    hgrid_free(&h);
    /* Past-the-wall rays, and controls: exactly on the wall and within 64
     * ulps where the DDA's cell is the wall's side (these must pass). */
    enum { MAXR = 2 * 2 * (2 * 64 + 1) * 2 };
    struct ray rays[MAXR];
    bool bad_side[MAXR];
    uint32_t n = 0, npast = 0;
    for (int ax = 0; ax < 2; ax++)
        for (int32_t wall = 1; wall < p.res[ax]; wall++)
            for (int k = -64; k <= 64; k++) {
                float x0 = top_wall(&p, ax, wall), x = x0;
                for (int j = 0; j < abs(k); j++)
                    x = nextafterf(x, k < 0 ? -INFINITY : INFINITY);
                int32_t dda = (int32_t)floorf((x - p.lo[ax]) * p.inv_cell_size[ax]);
                bool past = x > x0 ? dda != wall : x < x0 ? dda != wall - 1 : false;
                for (int up = 0; up < 2 && n < MAXR; up++) {
                    float o[3], d[3] = {up ? 0.0f : -0.0f, up ? 0.0f : -0.0f, up ? 1.0f : -1.0f};
                    o[ax] = x;
                    o[1 - ax] = 0.3f;
                    o[2] = up ? -9.0f : 9.0f;
                    bad_side[n] = past;
                    npast += past;
                    rays[n++] = mkray(o, d, 0, INFINITY, RAY_PRIMARY);
                }
            }
    cr_assert_gt(npast, 0, "no float near the walls where the DDA's cell is across the wall: "
                 "the test lost its teeth (top grid lo %.9g, cell %.9g)",
                 (double)p.lo[0], (double)p.cell_size[0]);
    struct hit hh[MAXR], hg[MAXR];
    fixture_trace(&hgrid_tracer, s, &desc, rays, hh, n, 1);
    fixture_trace(&grid_tracer, s, &desc, rays, hg, n, 1);
    uint32_t lost = 0, lost_control = 0;
    for (uint32_t i = 0; i < n; i++) {
        cr_assert_neq(hg[i].prim, HIT_NONE, "the grid must hit the stack (ray %u)", i);
        if (hh[i].prim == hg[i].prim)
            continue;
        if ((bad_side[i] ? lost++ : lost_control++) < 4)
            log_ray("hgrid", bad_side[i] ? "zero-component ray past a wall" : "control ray", i,
                    &rays[i], &hh[i], &hg[i], "grid");
    }
    cr_assert_eq(lost_control, 0, "the hgrid loses the hit on %u control rays", lost_control);
    cr_assert_eq(lost, 0, "the hgrid loses the hit on %u of %u rays just past a top-cell wall "
                 "(%u controls pass)", lost, npast, n - npast);
    check_rays("zero-component rays past a wall", s, &desc, rays, n, 0.0);
    scene_free(s);
}

/* A top cell can hold more than the threshold of triangles only by the top
 * grid's insertion padding (1e-3 of a top cell). Sub-cells once had an
 * eighth of that padding, so none of its sub-cells held a triangle: the
 * record had nsub = 0 and npackets = 0 and the job failed on a 0-byte DMA.
 * Sub-cells now take the top cell's padding, and a sub-grid that ends up
 * empty stays a plain cell. Scene: 3x3x3 top cells; six triangles in the
 * plane x = wall - 0.5e-3 of a cell, inside top cell 0 and within the
 * padding of top cell 1; one ray along -x through cell 1 into cell 0 (the
 * grid hits triangle 2 at t 2.33). */
Test(hgrid_trace, sub_gridded_cell_whose_triangles_reach_no_sub_cell, .timeout = 30)
{
    /* The grid's box and cells come from the scene's bounds and triangle
     * count, so the walls are computed first from a scene of the same size. */
    const uint32_t NT = 6;
    const struct tracer_desc desc = {.grid_max_cells = 27, .hgrid_threshold = 2};
    struct grid_params p;
    for (int pass = 0; pass < 2; pass++) {
        struct scene *s = fixture_scene_begin("padding band");
        add_bounds(s, 0.0f, 8.0f);
        float x = pass ? top_wall(&p, 0, 1) - 0.5e-3f * p.cell_size[0] : 1.0f;
        for (uint32_t i = 0; i < NT; i++) {
            float y = 0.5f + 0.3f * (float)i;
            float a[3] = {x, y, 0.5f}, b[3] = {x, y + 0.2f, 0.5f}, c[3] = {x, y, 0.7f};
            fixture_tri(s, a, b, c);
        }
        fixture_scene_end(s);
        struct hgrid h = build_hgrid(s, &desc);
        if (pass == 0) {
            p = h.top.p;
            hgrid_free(&h);
            scene_free(s);
            continue;
        }
        cr_assert_eq(memcmp(&p, &h.top.p, offsetof(struct grid_params, cells)), 0,
                     "the top grid must not move between the passes");
        uint32_t cell1 = 1;
        cr_assert_eq(h.top.cells[cell1].ntris, NT, "top cell 1 must hold the %u triangles by "
                     "padding (holds %u)", NT, h.top.cells[cell1].ntris);
        const struct hgrid_record *rec = &h.records[hgrid_rank(h.top.bits, h.ranks, cell1)];
        cr_log_info("top cell 1: %u triangles, %u sub-cells, %u packets", rec->ntris, rec->nsub,
                    rec->npackets);
        hgrid_free(&h);
        float o[3] = {top_wall(&p, 0, 2) - 0.1f, 0.6f, 0.55f}, d[3] = {-1, 0, 0};
        struct ray rays[2] = {mkray(o, d, 0, INFINITY, RAY_PRIMARY),
                              mkray(o, d, 0, INFINITY, RAY_SHADOW)};
        struct hit hg[2];
        fixture_trace(&grid_tracer, s, &desc, rays, hg, 2, 1);
        cr_assert_neq(hg[0].prim, HIT_NONE, "the grid must hit the triangle");
        /* fixture_trace() asserts that frame_trace succeeds */
        check_rays("padding band", s, &desc, rays, 2, 0.0);
        scene_free(s);
    }
}

/* ---- part 4: images ---------------------------------------------------------------- */

static struct fixture_image render(const struct tracer_ops *ops, struct tracer *t,
                                   const struct scene *s, unsigned depth, unsigned workers,
                                   uint32_t tw, uint32_t th, enum dma_mode dma)
{
    struct render_opts o = {.width = 160, .height = 128, .tile_w = tw, .tile_h = th};
    o.spe.workers = workers;
    o.spe.dma = dma;
    o.shade.max_depth = depth;
    return fixture_render(ops, t, s, &o);
}

static struct tracer *build(const struct tracer_ops *ops, const struct scene *s,
                            const struct tracer_desc *d, struct build_stats *bs)
{
    struct tracer *t = NULL;
    struct err e = {0};
    cr_assert_eq(ops->build(s, d, &t, bs, &e), ERR_OK, "%s: %s", ops->name, e.msg);
    return t;
}

static struct scene *load(const char *spec)
{
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load(spec, NULL, &s, &e), ERR_OK, "%s", e.msg);
    return s;
}

/* The hgrid and the grid shade the same hits the same way, so their images
 * are the same bytes (pixels accumulate in fixed point, independent of the
 * order rays finish in). Only two triangles at exactly one distance could
 * make them differ (whichever list order reaches first wins); that does not
 * happen in these scenes. */
static void same_image_case(const char *spec, const struct tracer_desc *d, unsigned depth)
{
    struct scene *s = load(spec);
    struct build_stats bs;
    struct tracer *th = build(&hgrid_tracer, s, d, &bs);
    cr_log_info("%s: %s", spec, bs.detail);
    struct tracer *tg = build(&grid_tracer, s, d, &bs);
    struct fixture_image ih = render(&hgrid_tracer, th, s, depth, 2, 32, 32, DMA_PREFETCH);
    struct fixture_image ig = render(&grid_tracer, tg, s, depth, 2, 32, 32, DMA_PREFETCH);
    cr_assert_gt(ih.c.subcells_stepped, 0, "%s: the hgrid must walk sub-grids", spec);
    cr_assert_eq(ih.c.rays, ig.c.rays, "%s: hgrid traced %llu rays, grid %llu", spec,
                 (unsigned long long)ih.c.rays, (unsigned long long)ig.c.rays);
    uint32_t npx = 160 * 128, differ = 0;
    for (uint32_t i = 0; i < npx; i++)
        if (memcmp(&ih.px[4 * i], &ig.px[4 * i], 4 * sizeof(float)) != 0 && differ++ < 5)
            cr_log_error("%s: pixel (%u, %u): hgrid (%g %g %g), grid (%g %g %g)", spec, i % 160,
                         i / 160, (double)ih.px[4 * i], (double)ih.px[4 * i + 1],
                         (double)ih.px[4 * i + 2], (double)ig.px[4 * i],
                         (double)ig.px[4 * i + 1], (double)ig.px[4 * i + 2]);
    cr_assert_eq(differ, 0, "%s: %u of %u pixels differ between hgrid and grid", spec, differ,
                 npx);
    /* one worker, a row tile, DMA checking: the same image again */
    struct fixture_image ic = render(&hgrid_tracer, th, s, depth, 1, 640, 2, DMA_CHECKING);
    cr_assert_eq(memcmp(ic.px, ih.px, ih.bytes), 0,
                 "%s: 1 worker, 640x2 tiles, DMA checking: the image differs", spec);
    free(ic.px);
    free(ih.px);
    free(ig.px);
    hgrid_tracer.destroy(th);
    grid_tracer.destroy(tg);
    scene_free(s);
}

Test(hgrid_image, same_as_grid_on_forest, .timeout = 60)
{
    same_image_case("forest:tris=20000", &(struct tracer_desc){0}, 3);
}

Test(hgrid_image, same_as_grid_on_spherebox_forced_subgrids, .timeout = 60)
{
    /* spherebox has no cell above the default threshold: force sub-grids */
    same_image_case("spherebox:tris=5000",
                    &(struct tracer_desc){.grid_lambda = 0.5f, .hgrid_threshold = 4}, 5);
}

/* Secondary rays are first tested against the list their parent's hit came
 * from when they start in that top cell and in that sub-cell (§3.7, spawn()
 * in grid_trace.c), and then resume in the sub-grid after it. Shading's
 * tiny offsets keep their origins next to the parent's sub-cell, where
 * resuming from a wrong sub-cell still happens to work; a fixed offset of
 * 1.5 sub-cells puts origins in other sub-cells, so only the check that the
 * origin is in the parent's sub-cell keeps the image the grid's. */
Test(hgrid_image, same_as_grid_with_secondary_rays_off_their_parent_sub_cell, .timeout = 60)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer_desc d = {.grid_lambda = 0.5f, .hgrid_threshold = 4};
    struct hgrid h = build_hgrid(s, &d);
    float sub = fmaxf(h.top.p.cell_size[0], fmaxf(h.top.p.cell_size[1], h.top.p.cell_size[2])) /
                HGRID_SUB;
    hgrid_free(&h);
    struct render_opts o = {.width = 160, .height = 128, .tile_w = 32, .tile_h = 32};
    o.spe.workers = 2;
    o.shade.max_depth = 4;
    o.shade.offset = OFFSET_FIXED;
    o.shade.offset_eps = 1.5f * sub;
    struct build_stats bs;
    struct tracer *th = build(&hgrid_tracer, s, &d, &bs);
    struct tracer *tg = build(&grid_tracer, s, &d, &bs);
    struct fixture_image ih = fixture_render(&hgrid_tracer, th, s, &o);
    struct fixture_image ig = fixture_render(&grid_tracer, tg, s, &o);
    cr_assert_gt(ih.c.direct_secondary_hits, 0, "secondary rays must start in loaded lists");
    cr_assert_eq(ih.c.rays, ig.c.rays, "hgrid traced %llu rays, grid %llu",
                 (unsigned long long)ih.c.rays, (unsigned long long)ig.c.rays);
    cr_assert_eq(memcmp(ih.px, ig.px, ih.bytes), 0,
                 "offset %g: the hgrid's image differs from the grid's",
                 (double)o.shade.offset_eps);
    free(ih.px);
    free(ig.px);
    hgrid_tracer.destroy(th);
    grid_tracer.destroy(tg);
    scene_free(s);
}

/* One worker and two, 32x32, 8x8 and 640x2 tiles, the paper's switches and
 * DMA checking mode (which poisons DMA targets until their wait, so a
 * triangle or record read before its wait shows): one image. */
Test(hgrid_image, workers_tiles_switches_and_dma_modes, .timeout = 120)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer_desc d = {.grid_lambda = 0.5f, .hgrid_threshold = 4};
    struct build_stats bs;
    struct tracer *t = build(&hgrid_tracer, s, &d, &bs);
    struct fixture_image ref = render(&hgrid_tracer, t, s, 5, 1, 32, 32, DMA_PREFETCH);
    cr_assert_gt(ref.c.rays_reflect, 0, "spherebox must spawn secondary rays");
    cr_assert_gt(ref.c.direct_secondary_hits, 0, "secondary rays must start in loaded lists");
    cr_assert_gt(ref.c.subcells_stepped, 0);
    const struct {
        unsigned workers;
        uint32_t tw, th;
        enum dma_mode dma;
    } runs[] = {{2, 32, 32, DMA_PREFETCH}, {1, 8, 8, DMA_PREFETCH},  {2, 8, 8, DMA_PREFETCH},
                {1, 640, 2, DMA_PREFETCH}, {2, 640, 2, DMA_PREFETCH}, {2, 32, 32, DMA_CHECKING},
                {1, 8, 8, DMA_CHECKING},   {2, 640, 2, DMA_EAGER}};
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        struct fixture_image im = render(&hgrid_tracer, t, s, 5, runs[i].workers, runs[i].tw,
                                         runs[i].th, runs[i].dma);
        cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0,
                     "%u workers, %ux%u tiles, DMA %s: the image differs from 1 worker, 32x32",
                     runs[i].workers, runs[i].tw, runs[i].th, spe_dma_mode_name(runs[i].dma));
        cr_assert_eq(im.c.rays, ref.c.rays);
        free(im.px);
    }
    hgrid_tracer.destroy(t);
    const struct tracer_desc sw[] = {
        {.grid_lambda = 0.5f, .hgrid_threshold = 4, .no_direct_secondary = true},
        {.grid_lambda = 0.5f, .hgrid_threshold = 4, .no_microcache = true},
        {.grid_lambda = 0.5f, .hgrid_threshold = 4, .no_unroll = true},
        {.grid_lambda = 0.5f, .hgrid_threshold = 4, .block_skip = true},
        {.grid_lambda = 0.5f, .hgrid_threshold = 4, .no_cell_boxes = true},
        {.grid_lambda = 0.5f, .hgrid_threshold = 4, .no_walk_on = true},
    };
    cr_assert_gt(ref.c.box_culls, 0, "cell boxes are on by default and must cull here");
    for (size_t i = 0; i < sizeof sw / sizeof sw[0]; i++) {
        struct tracer *ts = build(&hgrid_tracer, s, &sw[i], &bs);
        struct fixture_image im = render(&hgrid_tracer, ts, s, 5, 2, 32, 32, DMA_PREFETCH);
        cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0, "switch set %zu changes the image", i);
        if (sw[i].no_direct_secondary)
            cr_assert_eq(im.c.direct_secondary_hits, 0);
        if (sw[i].no_microcache)
            cr_assert_eq(im.c.microcache_hits, 0);
        if (sw[i].no_cell_boxes) {
            cr_assert_eq(im.c.box_tests, 0);
            cr_assert_lt(ref.c.packet_tests, im.c.packet_tests);
            cr_assert_leq(ref.c.subcells_stepped, im.c.subcells_stepped);
            /* Without boxes only an empty sub-grid walk sends a ray on. */
            cr_assert_gt(im.c.walk_ons, 0, "rays must walk on past sub-grids they find empty");
        }
        if (sw[i].no_walk_on)
            fixture_expect_walk_on_only(&ref.c, &im.c);
        free(im.px);
        hgrid_tracer.destroy(ts);
    }
    free(ref.px);
    scene_free(s);
}

/* A render must end: a ray that resumes in a sub-grid must make progress
 * (the hierarchy once looped forever on one). Full size, every primary ray
 * of the full forest. */
Test(hgrid_image, full_forest_render_terminates, .timeout = 60)
{
    struct scene *s = load("forest");
    struct build_stats bs;
    struct tracer *t = build(&hgrid_tracer, s, &(struct tracer_desc){0}, &bs);
    struct render_opts o = {.width = 1280, .height = 1024};
    o.spe.workers = 2;
    o.shade.max_depth = 0;
    struct render_result r;
    struct err e = {0};
    cr_assert_eq(frame_render(&hgrid_tracer, t, s, &o, &r, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(r.spe.sum.rays, 1280ull * 1024ull);
    cr_assert_gt(r.spe.sum.hits, 0);
    cr_assert_gt(r.spe.sum.subcells_stepped, 0);
    cr_log_info("forest 1280x1024, depth 0: %.0f ms (%s)", r.wall_ms, bs.detail);
    render_result_free(&r);
    hgrid_tracer.destroy(t);
    scene_free(s);
}

