/* Hard cases of the uniform-grid tracer (tracers/grid/), against brute force.
 *
 * Two kinds of brute force (the pitfalls grid_dda.h lists, and the hard
 * cases of numerical stability):
 *   1. cell sequences: the SIMD 3D-DDA (grid_dda.h) walked over an all-ones
 *      bit array must visit exactly the cells a double-precision slab
 *      computation says the ray passes through. A cell counts as "required"
 *      when the ray crosses it shrunk by 1e-4 of a cell, "allowed" when it
 *      meets it grown by as much: only cells the ray touches at an edge or a
 *      corner (where the DDA steps all tied axes at once) may be skipped.
 *      The same over sparse occupancy with empty-block skipping: the walk
 *      stops in exactly the occupied cells the ray crosses.
 *   2. nearest hits: rays traced by the grid tracer through frame_trace
 *      (JOB_TRACE) against a double-precision loop over all triangles and
 *      against Embree, with the agreement rule of docs/ARCHITECTURE.md (verify_classify). The
 *      loop knows when float rounding could decide a ray (a hit within a few
 *      ulp of an edge or of tmin/tmax, a nearer hit that is only possible)
 *      and leaves such rays out; everything else must agree exactly.
 * Then the images: identical for 1 and 2 workers, for every tile shape, for
 * every switch of the paper's optimisations and in DMA checking mode.
 *
 * Möller-Trumbore (the default) may let rays through shared edges and
 * vertices; the watertight tests report how many and assert none only for
 * the watertight variant. */
#include <criterion/criterion.h>
#include <criterion/logging.h>

#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cell/simd.h"
#include "cell/spe.h"
#include "harness/registry.h"
#include "harness/verify.h"
#include "scenes/scene.h"
#include "tracers/frame.h"
#include "tracers/grid/grid.h"
#include "tracers/grid/grid_dda.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"
#include "harness/brute.h"
#include "tests/fixture.h"
#include "tests/rng.h"

/* ---- hang guard ------------------------------------------------------------- */

/* Every test here takes a second or two (ten under the sanitizers). A ray
 * that neither steps nor ends keeps its worker spinning for ever, and
 * Criterion's .timeout did not always stop such a test under --jobs 2, so
 * each test arms its own alarm: a hang fails that one test, with a message,
 * and never holds up the suite. */
#define HANG_TEST_S 20u
#define HANG_NAN_S 3u /* the NaN and Inf tests trace a few hundred rays */

static char hang_msg[160];
static size_t hang_len;

/* Writes the message prepared by hang_guard (no formatting in the handler). */
static void on_hang(int sig)
{
    (void)sig;
    ssize_t r = write(STDERR_FILENO, hang_msg, hang_len);
    (void)r;
    _exit(3);
}

static void hang_guard(unsigned seconds)
{
    int n = snprintf(hang_msg, sizeof hang_msg,
                     "test_grid: the test did not finish within %u s: a ray that neither "
                     "steps nor ends keeps a worker spinning\n",
                     seconds);
    hang_len = n > 0 && (size_t)n < sizeof hang_msg ? (size_t)n : 0;
    signal(SIGALRM, on_hang);
    alarm(seconds);
}

static void guard_test(void) { hang_guard(HANG_TEST_S); }

TestSuite(grid_dda, .init = guard_test);
TestSuite(grid_trace, .init = guard_test);
TestSuite(grid_image, .init = guard_test);

/* ---- part 1: the DDA's cell sequence against brute force ------------------ */

#define WALK_MAX 512

/* What a walk visited. */
struct walk {
    bool entered;
    float t0, t1;
    int n;
    int32_t c[WALK_MAX][3];
    float exit[WALK_MAX];
    enum dda_result end;
    int bad_index; /* visits whose linear index disagreed with the coordinates */
    uint64_t jumps; /* empty blocks crossed in one jump */
    int runaway;   /* the walk did not end within the cells the grid has */
};

/* The all-ones bit array: every cell is non-empty. */
static uint8_t ONES[1u << 16];

/* Which cells a walk stops in: every cell (bits NULL), or those set in bits,
 * with empty-block skipping over bbits (bres blocks per axis) if not NULL. */
struct occupancy {
    const uint8_t *bits;
    const uint8_t *bbits;
    int32_t bres[3];
};

static void walk_ray(const struct dda_grid *g0, const int32_t res[3], const float o[3],
                     const float d[3], float tmin, float tmax, const struct occupancy *occ,
                     struct walk *w)
{
    memset(w, 0, sizeof *w);
    memset(ONES, 0xff, sizeof ONES);
    struct dda_grid g = *g0;
    uint64_t jumps = 0;
    const uint8_t *bits = occ && occ->bits ? occ->bits : ONES;
    if (occ && occ->bbits)
        dda_grid_blocks(&g, occ->bbits, occ->bres, &jumps);
    struct dda dd;
    memset(&dd, 0, sizeof dd);
    w->entered = dda_setup(&dd, &g, v4f_set(o[0], o[1], o[2], 0.0f),
                           v4f_set(d[0], d[1], d[2], 0.0f), tmin, tmax, &w->t0, &w->t1);
    if (!w->entered)
        return;
    uint64_t steps = 0;
    int bound = res[0] + res[1] + res[2] + 4;
    for (bool first = true;; first = false) {
        enum dda_result r = dda_walk(&dd, &g, bits, w->t1, first, &steps);
        w->jumps = jumps;
        if (r != DDA_FOUND) {
            w->end = r;
            return;
        }
        if (w->n >= bound || w->n == WALK_MAX) {
            w->runaway = 1;
            return;
        }
        int32_t c[4] __attribute__((aligned(16)));
        v4i_store(c, dd.cell);
        memcpy(w->c[w->n], c, sizeof w->c[0]);
        if (dd.index != c[0] + res[0] * (c[1] + res[1] * c[2]))
            w->bad_index++;
        w->exit[w->n] = dda_exit(&dd);
        w->n++;
    }
}

/* The ray's t-interval in one axis slab [a, b] (grown or shrunk already). */
static void slab(double o, double d, double a, double b, double *t0, double *t1)
{
    if (d == 0.0) {
        bool in = o >= a && o <= b;
        *t0 = in ? -INFINITY : INFINITY;
        *t1 = in ? INFINITY : -INFINITY;
        return;
    }
    double x = (a - o) / d, y = (b - o) / d;
    *t0 = fmin(x, y);
    *t1 = fmax(x, y);
}

struct dda_case {
    const char *name;
    float o[3], d[3];
    float tmin, tmax;
    int expect_cells; /* > 0: exactly this many cells (a known answer); -1: must miss */
};

/* Checks one walk against the brute force; returns the number of failures
 * (each explained in the log). */
static int check_walk(const float lo[3], const float hi[3], const int32_t res[3],
                      const struct dda_case *k, const struct occupancy *occ)
{
    struct dda_grid g = dda_grid_make(lo, hi, res);
    struct walk w;
    walk_ray(&g, res, k->o, k->d, k->tmin, k->tmax, occ, &w);
    const uint8_t *bits = occ && occ->bits ? occ->bits : NULL;
    int fail = 0;
#define WFAIL(...)                                                                         \
    do {                                                                                   \
        char m_[256];                                                                      \
        snprintf(m_, sizeof m_, __VA_ARGS__);                                              \
        cr_log_error("%s: org (%.9g %.9g %.9g) dir (%.9g %.9g %.9g) t [%g, %g], grid "     \
                     "(%.9g %.9g %.9g)-(%.9g %.9g %.9g) %dx%dx%d: %s",                     \
                     k->name, (double)k->o[0], (double)k->o[1], (double)k->o[2],           \
                     (double)k->d[0], (double)k->d[1], (double)k->d[2], (double)k->tmin,   \
                     (double)k->tmax, (double)lo[0], (double)lo[1], (double)lo[2],         \
                     (double)hi[0], (double)hi[1], (double)hi[2], res[0], res[1], res[2],  \
                     m_);                                                                  \
        fail++;                                                                            \
    } while (0)
    double cs[3], eps[3], dd[3], oo[3];
    for (int a = 0; a < 3; a++) {
        cs[a] = ((double)hi[a] - (double)lo[a]) / res[a];
        double mag = fmax(fmax(fabs((double)lo[a]), fabs((double)hi[a])), fabs((double)k->o[a]));
        eps[a] = 1e-4 * cs[a] + 8.0 * (double)FLT_EPSILON * mag;
        dd[a] = k->d[a];
        oo[a] = k->o[a];
    }
    double tcell = INFINITY, tmag = fabs((double)k->tmin);
    for (int a = 0; a < 3; a++)
        if (dd[a] != 0.0)
            tcell = fmin(tcell, cs[a] / fabs(dd[a]));
    if (isfinite(k->tmax))
        tmag = fmax(tmag, fabs((double)k->tmax));
    double tau = 1e-4 * (isfinite(tcell) ? tcell : 0.0) + 1e-5 * tmag;
    if (w.runaway)
        WFAIL("the walk did not end after %d cells", w.n);
    if (w.bad_index)
        WFAIL("%d visits with a linear index that is not the cell's", w.bad_index);
    if (w.entered && w.n == 0 && !bits)
        WFAIL("entered the grid but visited no cell");
    /* Zero components keep their cell coordinate: one row, chosen by the DDA. */
    int32_t fixed[3] = {-1, -1, -1};
    for (int a = 0; a < 3; a++) {
        if (dd[a] != 0.0 || w.n == 0)
            continue;
        fixed[a] = w.c[0][a];
        for (int i = 1; i < w.n; i++)
            if (w.c[i][a] != fixed[a]) {
                WFAIL("axis %d has a zero direction component but the walk left its row", a);
                break;
            }
    }
    /* Steps go to a neighbour (when every cell stops the walk), in the
     * direction of the ray, never back. */
    for (int i = 0; i < w.n; i++) {
        for (int a = 0; a < 3; a++)
            if (w.c[i][a] < 0 || w.c[i][a] >= res[a])
                WFAIL("visit %d: cell (%d %d %d) outside the grid", i, w.c[i][0], w.c[i][1],
                      w.c[i][2]);
        if (i == 0)
            continue;
        int moved = 0;
        for (int a = 0; a < 3; a++) {
            int32_t s = w.c[i][a] - w.c[i - 1][a];
            int32_t want = dd[a] == 0.0 ? 0 : signbit(dd[a]) ? -1 : 1;
            if (s != 0 && (bits ? s * want < 0 : s != want))
                WFAIL("visit %d: axis %d stepped by %d (direction %g)", i, a, s, dd[a]);
            moved |= s != 0;
        }
        if (!moved)
            WFAIL("visit %d: cell (%d %d %d) visited twice in a row", i, w.c[i][0], w.c[i][1],
                  w.c[i][2]);
    }
    /* Required cells are visited; visited cells are allowed. */
    int32_t ncells = res[0] * res[1] * res[2];
    uint8_t *visited = calloc((size_t)ncells, 1);
    cr_assert_not_null(visited);
    for (int i = 0; i < w.n; i++) {
        int32_t c = w.c[i][0] + res[0] * (w.c[i][1] + res[1] * w.c[i][2]);
        if (c >= 0 && c < ncells && visited[c]++)
            WFAIL("cell (%d %d %d) visited twice", w.c[i][0], w.c[i][1], w.c[i][2]);
    }
    int required = 0;
    for (int32_t z = 0; z < res[2]; z++)
        for (int32_t y = 0; y < res[1]; y++)
            for (int32_t x = 0; x < res[0]; x++) {
                int32_t c3[3] = {x, y, z};
                double rin = (double)k->tmin + tau, rout = (double)k->tmax - tau;
                double ain = (double)k->tmin - tau, aout = (double)k->tmax + tau;
                double xout = INFINITY, tfar[3]; /* exact: for the exit distance */
                for (int a = 0; a < 3; a++) {
                    double l = (double)lo[a] + c3[a] * cs[a], h = l + cs[a];
                    double t0, t1;
                    slab(oo[a], dd[a], l - eps[a], h + eps[a], &t0, &t1);
                    ain = fmax(ain, t0);
                    aout = fmin(aout, t1);
                    if (fixed[a] >= 0) /* the DDA's row is the one that counts */
                        slab(oo[a], dd[a], fixed[a] == c3[a] ? -INFINITY : INFINITY,
                             fixed[a] == c3[a] ? INFINITY : -INFINITY, &t0, &t1);
                    else
                        slab(oo[a], dd[a], l + eps[a], h - eps[a], &t0, &t1);
                    rin = fmax(rin, t0);
                    rout = fmin(rout, t1);
                    slab(oo[a], dd[a], l, h, &t0, &t1);
                    tfar[a] = t1;
                    xout = fmin(xout, t1);
                }
                int32_t c = x + res[0] * (y + res[1] * z);
                bool set = !bits || dda_bit(bits, c);
                bool req = rin < rout && set, allow = ain <= aout && set;
                required += req;
                if (req && !visited[c])
                    WFAIL("cell (%d %d %d) skipped: the ray crosses it over t [%.9g, %.9g]", x,
                          y, z, rin, rout);
                if (visited[c] && !allow)
                    WFAIL("cell (%d %d %d) visited: the ray does not meet it", x, y, z);
                /* The exit distance the pipeline compares hits with: the far
                 * plane of the axis (or one of the axes) that leaves first,
                 * within the planes' rounding (eps) along that axis. */
                for (int i = 0; visited[c] && i < w.n; i++) {
                    if (w.c[i][0] != x || w.c[i][1] != y || w.c[i][2] != z || !isfinite(xout))
                        continue;
                    bool ok = false;
                    for (int a = 0; a < 3; a++) {
                        if (dd[a] == 0.0)
                            continue;
                        double tol = eps[a] / fabs(dd[a]) + 1e-5 * fabs(tfar[a]);
                        ok |= fabs((double)w.exit[i] - tfar[a]) <= tol && tfar[a] <= xout + tol;
                    }
                    if (!ok)
                        WFAIL("cell (%d %d %d): exit distance %.9g, brute force %.9g", x, y, z,
                              (double)w.exit[i], xout);
                }
            }
    free(visited);
    if (required && !w.entered)
        WFAIL("dda_setup says the ray misses, but it crosses %d cells", required);
    if (w.entered && !w.runaway && w.end != DDA_OUT && w.end != DDA_LIMIT)
        WFAIL("walk ended with %d", (int)w.end);
    if (k->expect_cells > 0 && w.n != k->expect_cells)
        WFAIL("visited %d cells, expected %d", w.n, k->expect_cells);
    if (k->expect_cells < 0 && (w.entered && w.n > 0))
        WFAIL("must miss the grid, visited %d cells", w.n);
#undef WFAIL
    return fail;
}

/* An 8x6x4 grid of unit cells at the origin: every plane is exact in float,
 * so rays can lie exactly in walls, on edges and through corners. */
static const float A_LO[3] = {0, 0, 0}, A_HI[3] = {8, 6, 4};
static const int32_t A_RES[3] = {8, 6, 4};

Test(grid_dda, hard_cases_against_brute_force)
{
    const float inf = INFINITY, nz = -0.0f;
    const struct dda_case cases[] = {
        /* axis-parallel, +0 and -0 components */
        {"+x, +0 +0", {0.5f, 2.5f, 1.5f}, {1, 0.0f, 0.0f}, 0, inf, 8},
        {"-x, -0 -0", {7.5f, 2.5f, 1.5f}, {-1, nz, nz}, 0, inf, 8},
        {"+x, -0 -0", {0.5f, 2.5f, 1.5f}, {1, nz, nz}, 0, inf, 8},
        {"+z, -0 -0", {3.5f, 4.5f, 0.5f}, {nz, nz, 1}, 0, inf, 4},
        {"-z, -0 +0", {3.5f, 4.5f, 3.5f}, {nz, 0.0f, -1}, 0, inf, 4},
        {"-y, +0 -0", {3.5f, 5.5f, 2.5f}, {0.0f, -1, nz}, 0, inf, 6},
        {"+y, -0 +0, tiny", {3.5f, 0.5f, 2.5f}, {nz, 1e-30f, 0.0f}, 0, inf, 6},
        /* exactly along cell walls and edges */
        {"+x in the wall y = 3", {0.5f, 3.0f, 1.5f}, {1, 0, 0}, 0, inf, 8},
        {"-x in the wall y = 3, -0", {7.5f, 3.0f, 1.5f}, {-1, nz, nz}, 0, inf, 8},
        {"+x along the edge y = 3, z = 2", {0.5f, 3.0f, 2.0f}, {1, 0, 0}, 0, inf, 8},
        {"-x along the edge y = 3, z = 2, -0", {7.5f, 3.0f, 2.0f}, {-1, nz, nz}, 0, inf, 8},
        {"+z along the edge x = 4, y = 3", {4.0f, 3.0f, 0.5f}, {0, 0, 1}, 0, inf, 4},
        {"diagonal in the wall y = 3", {0.5f, 3.0f, 0.25f}, {1, 0, 0.5f}, 0, inf, 0},
        {"diagonal in the wall y = 3, -0", {7.5f, 3.0f, 3.75f}, {-1, nz, -0.5f}, 0, inf, 0},
        /* origins on cell boundaries */
        {"origin on a corner, +", {2, 3, 1}, {0.6f, 0.3f, 0.2f}, 0, inf, 0},
        {"origin on a corner, -", {2, 3, 1}, {-0.6f, -0.3f, -0.2f}, 0, inf, 0},
        {"origin on a wall, along it", {2, 2.5f, 1.5f}, {0, 0.7f, -0.3f}, 0, inf, 0},
        {"origin on a wall, away from it", {2, 2.5f, 1.5f}, {-0.7f, 0.2f, 0.1f}, 0, inf, 0},
        /* origins at the grid's faces */
        {"on face x = lo, entering", {0, 2.5f, 1.5f}, {1, 0.1f, 0.05f}, 0, inf, 0},
        {"on face x = hi, leaving", {8, 2.5f, 1.5f}, {1, 0.1f, 0.05f}, 0, inf, 0},
        {"on face x = hi, entering", {8, 2.5f, 1.5f}, {-1, 0.1f, 0.05f}, 0, inf, 0},
        {"on the grid's corner, entering", {0, 0, 0}, {0.5f, 0.4f, 0.3f}, 0, inf, 0},
        {"on the grid's far corner, entering", {8, 6, 4}, {-0.5f, -0.4f, -0.3f}, 0, inf, 0},
        /* outside */
        {"outside, through a face", {-3, 2.5f, 1.5f}, {1, 0.1f, 0.05f}, 0, inf, 0},
        {"outside, through the grid's edge", {-2, -2, 1.5f}, {1, 1, 0}, 0, inf, 0},
        {"outside, through the grid's corner", {-1, -1, -1}, {1, 1, 1}, 0, inf, 4},
        {"outside, from the far side", {20, 9, 7}, {-1, -0.4f, -0.35f}, 0, inf, 0},
        {"outside, missing", {-1, 7, 1}, {1, 0, 0}, 0, inf, -1},
        {"outside, pointing away", {-1, 2.5f, 1.5f}, {-1, 0, 0}, 0, inf, -1},
        {"outside, ends before the grid", {-5, 2.5f, 1.5f}, {1, 0, 0}, 0, 3, -1},
        {"inside, starts after the grid", {0.5f, 2.5f, 1.5f}, {1, 0, 0}, 9, inf, -1},
        /* inside, clipped ranges */
        {"inside, t in [2, 4]", {0.5f, 0.5f, 0.5f}, {1, 0.8f, 0.5f}, 2, 4, 0},
        {"outside, t in [5, 7.5]", {-3, 2.5f, 1.5f}, {1, 0.1f, 0.05f}, 5, 7.5f, 0},
        /* grazing cell corners and edges */
        {"through the corner (4, 3, 2)", {1.5f, 0.75f, 0}, {1, 0.9f, 0.8f}, 0, inf, 0},
        {"through the edge x = 4, y = 3", {1.5f, 0.75f, 0.2f}, {1, 0.9f, 0.3f}, 0, inf, 0},
        {"along corners, 2D diagonal", {0, 0, 2.5f}, {1, 1, 0}, 0, inf, 6},
        {"along corners, 3D diagonal", {0, 0, 0}, {1, 1, 1}, 0, inf, 4},
        {"along corners, 3D diagonal, -", {4, 4, 4}, {-1, -1, -1}, 0, inf, 0},
        {"through corners, slope 1/2", {0, 0, 1.5f}, {1, 0.5f, 0}, 0, inf, 0},
        /* parallel to a face, exactly on the grid's slab planes: no NaN decides */
        {"on the slab plane y = lo, dy = +0", {-1, 0, 1.5f}, {1, 0, 0}, 0, inf, 8},
        {"on the slab plane y = lo, dy = -0", {-1, 0, 1.5f}, {1, nz, 0}, 0, inf, 8},
        {"on the slab plane y = hi, dy = +0", {-1, 6, 1.5f}, {1, 0, 0}, 0, inf, 8},
        {"on the slab plane z = hi, dz = -0", {9, 2.5f, 4}, {-1, 0, nz}, 0, inf, 8},
        {"on the slab edge y = lo, z = lo", {-1, 0, 0}, {1, nz, nz}, 0, inf, 8},
        {"on the slab plane x = lo, inside, dx = 0", {0, 0.5f, 0.5f}, {0, 1, 1}, 0, inf, 0},
        {"just outside the slab plane y = lo", {-1, -1e-6f, 1.5f}, {1, 0, 0}, 0, inf, -1},
        {"just outside the slab plane y = hi", {-1, 6.000001f, 1.5f}, {1, nz, 0}, 0, inf, -1},
    };
    int fail = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        fail += check_walk(A_LO, A_HI, A_RES, &cases[i], NULL);
    cr_assert_eq(fail, 0, "%d failures (see the log)", fail);
}

/* Random grids and rays: inside, outside, on faces, on cell boundaries,
 * with zero components of either sign, with clipped ranges. */
Test(grid_dda, random_rays_against_brute_force)
{
    struct rng r = {12345};
    int fail = 0, rays = 0, entered = 0;
    for (int gi = 0; gi < 40; gi++) {
        float lo[3], hi[3];
        int32_t res[3];
        for (int a = 0; a < 3; a++) {
            lo[a] = rng_uniform(&r, -10, 10);
            hi[a] = lo[a] + rng_uniform(&r, 0.5f, 20);
            res[a] = 1 + (int32_t)rng_below(&r, 12);
        }
        if (gi == 1) /* a grid far from the origin */
            for (int a = 0; a < 3; a++) {
                lo[a] += 1e4f;
                hi[a] += 1e4f;
            }
        struct dda_grid g = dda_grid_make(lo, hi, res);
        float cs[4];
        v4f_storeu(cs, g.cell_size);
        for (int ri = 0; ri < 150; ri++) {
            struct dda_case k = {"random", {0}, {0}, 0, INFINITY, 0};
            uint32_t kind = rng_below(&r, 5);
            for (int a = 0; a < 3; a++) {
                float ext = hi[a] - lo[a];
                switch (kind) {
                case 0: /* inside */
                    k.o[a] = rng_uniform(&r, lo[a], hi[a]);
                    break;
                case 1: /* around */
                    k.o[a] = rng_uniform(&r, lo[a] - ext, hi[a] + ext);
                    break;
                default: /* on cell boundary planes (the DDA's own formula) */
                    k.o[a] = (float)rng_below(&r, (uint32_t)res[a] + 1) * cs[a] + lo[a];
                    if (kind == 4 && a == 0)
                        k.o[a] = rng_uniform(&r, lo[a], hi[a]);
                    break;
                }
            }
            if (kind == 3 || rng_below(&r, 4) == 0) { /* one face exactly */
                int a = (int)rng_below(&r, 3);
                k.o[a] = rng_below(&r, 2) ? hi[a] : lo[a];
            }
            rng_dir(&r, k.d);
            uint32_t z = rng_below(&r, 6);
            if (z < 3) /* zero components of either sign */
                for (int a = 0; a < 3; a++)
                    if (rng_below(&r, 2))
                        k.d[a] = rng_below(&r, 2) ? 0.0f : -0.0f;
            if (k.d[0] == 0 && k.d[1] == 0 && k.d[2] == 0)
                k.d[rng_below(&r, 3)] = rng_below(&r, 2) ? 1.0f : -1.0f;
            if (rng_below(&r, 4) == 0) {
                k.tmin = rng_uniform(&r, 0, 10);
                k.tmax = k.tmin + rng_uniform(&r, 0, 20);
            }
            rays++;
            struct walk w;
            walk_ray(&g, res, k.o, k.d, k.tmin, k.tmax, NULL, &w);
            entered += w.entered;
            fail += check_walk(lo, hi, res, &k, NULL);
        }
    }
    cr_log_info("grid_dda.random: %d rays, %d entered their grid", rays, entered);
    cr_assert_gt(entered, rays / 3, "the random rays must mostly meet their grids");
    cr_assert_eq(fail, 0, "%d failures (see the log)", fail);
}

/* Sparse occupancy in clusters, so that whole GRID_BLOCK^3 blocks are empty,
 * and the block bits derived from it (a block is set when any cell is). */
static void clustered_bits(struct rng *r, const int32_t res[3], uint8_t *bits, size_t nbytes,
                           uint8_t *bbits, size_t bbytes, int32_t bres[3])
{
    memset(bits, 0, nbytes);
    memset(bbits, 0, bbytes);
    for (int a = 0; a < 3; a++)
        bres[a] = (res[a] + GRID_BLOCK - 1) / GRID_BLOCK;
    int32_t nblocks = bres[0] * bres[1] * bres[2];
    for (int32_t b = 0; b < nblocks; b++) {
        if (rng_below(r, 3) != 0)
            continue; /* two blocks in three stay empty */
        int32_t bc[3] = {b % bres[0], (b / bres[0]) % bres[1], b / (bres[0] * bres[1])};
        uint32_t density = 1 + rng_below(r, 20); /* per mille ... per 50 */
        for (int32_t z = bc[2] * GRID_BLOCK; z < (bc[2] + 1) * GRID_BLOCK && z < res[2]; z++)
            for (int32_t y = bc[1] * GRID_BLOCK; y < (bc[1] + 1) * GRID_BLOCK && y < res[1]; y++)
                for (int32_t x = bc[0] * GRID_BLOCK; x < (bc[0] + 1) * GRID_BLOCK && x < res[0];
                     x++)
                    if (rng_below(r, 50) < density) {
                        int32_t c = x + res[0] * (y + res[1] * z);
                        bits[c >> 3] |= (uint8_t)(1u << (c & 7));
                        bbits[b >> 3] |= (uint8_t)(1u << (b & 7));
                    }
    }
}

/* Empty-block skipping against brute force: with sparse occupancy the walk
 * must stop in exactly the occupied cells the ray crosses (touching cells
 * allowed), jumping empty blocks; and in the same cells as without it. */
Test(grid_dda, block_skipping_against_brute_force)
{
    struct rng r = {4242};
    static uint8_t bits[40 * 40 * 40 / 8 + 16], bbits[64];
    int fail = 0, rays = 0, differ = 0, found = 0;
    uint64_t jumps_total = 0;
    for (int gi = 0; gi < 14; gi++) {
        float lo[3], hi[3];
        int32_t res[3], bres[3];
        for (int a = 0; a < 3; a++) {
            lo[a] = rng_uniform(&r, -10, 10);
            hi[a] = lo[a] + rng_uniform(&r, 2, 30);
            res[a] = gi == 0 ? 32 : 9 + (int32_t)rng_below(&r, 20);
        }
        if (gi == 1) /* exact planes: walls, edges and corners tie exactly */
            for (int a = 0; a < 3; a++) {
                lo[a] = 0;
                res[a] = 24;
                hi[a] = 24;
            }
        clustered_bits(&r, res, bits, sizeof bits, bbits, sizeof bbits, bres);
        struct occupancy skip = {bits, bbits, {bres[0], bres[1], bres[2]}};
        struct occupancy noskip = {bits, NULL, {0, 0, 0}};
        struct dda_grid g = dda_grid_make(lo, hi, res);
        float cs[4];
        v4f_storeu(cs, g.cell_size);
        for (int ri = 0; ri < 80; ri++) {
            struct dda_case k = {"block skipping", {0}, {0}, 0, INFINITY, 0};
            uint32_t kind = rng_below(&r, 3);
            for (int a = 0; a < 3; a++) {
                float ext = hi[a] - lo[a];
                k.o[a] = kind == 0   ? rng_uniform(&r, lo[a], hi[a])
                         : kind == 1 ? rng_uniform(&r, lo[a] - ext, hi[a] + ext)
                                     : (float)rng_below(&r, (uint32_t)res[a] + 1) * cs[a] + lo[a];
            }
            rng_dir(&r, k.d);
            if (rng_below(&r, 3) == 0)
                k.d[rng_below(&r, 3)] = rng_below(&r, 2) ? 0.0f : -0.0f;
            if (gi == 1 && rng_below(&r, 2)) /* along diagonals through cell corners */
                for (int a = 0; a < 3; a++)
                    k.d[a] = (float)((int)rng_below(&r, 3) - 1);
            if (k.d[0] == 0 && k.d[1] == 0 && k.d[2] == 0)
                k.d[0] = 1;
            if (rng_below(&r, 3) == 0) {
                k.tmin = rng_uniform(&r, 0, 10);
                k.tmax = k.tmin + rng_uniform(&r, 0, 30);
            }
            rays++;
            fail += check_walk(lo, hi, res, &k, &skip);
            struct walk a, b;
            walk_ray(&g, res, k.o, k.d, k.tmin, k.tmax, &skip, &a);
            walk_ray(&g, res, k.o, k.d, k.tmin, k.tmax, &noskip, &b);
            found += a.n;
            jumps_total += a.jumps;
            /* (Whether a walk that found nothing more ends as DDA_OUT or
             * DDA_LIMIT does not matter: the ray is finished either way.) */
            if (a.n != b.n || memcmp(a.c, b.c, (size_t)a.n * sizeof a.c[0]) != 0) {
                if (differ++ < 5)
                    cr_log_error("block skipping: org (%.9g %.9g %.9g) dir (%.9g %.9g %.9g) "
                                 "t [%g, %g], grid %dx%dx%d: %d cells with skipping, %d without",
                                 (double)k.o[0], (double)k.o[1], (double)k.o[2], (double)k.d[0],
                                 (double)k.d[1], (double)k.d[2], (double)k.tmin,
                                 (double)k.tmax, res[0], res[1], res[2], a.n, b.n);
            }
        }
        /* the jumps happen at all */
        struct dda_grid gb = g;
        dda_grid_blocks(&gb, bbits, bres, &jumps_total);
        struct dda d;
        float t0, t1;
        uint64_t steps = 0;
        v4f o = v4f_set(lo[0] - 1, lo[1] - 1, lo[2] - 1, 0);
        v4f dir = v4f_set(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0);
        if (dda_setup(&d, &gb, o, dir, 0, INFINITY, &t0, &t1))
            for (bool first = true; dda_walk(&d, &gb, bits, t1, first, &steps) == DDA_FOUND;
                 first = false)
                ;
    }
    cr_log_info("grid_dda.block_skipping: %d rays, %d cells found, %llu block jumps", rays,
                found, (unsigned long long)jumps_total);
    cr_assert_gt(found, 100, "the test needs walks that find cells");
    cr_assert_gt(jumps_total, 0, "the walks must jump empty blocks");
    cr_assert_eq(fail, 0, "%d failures (see the log)", fail);
    cr_assert_eq(differ, 0, "%d walks stop in other cells with block skipping than without",
                 differ);
}

/* NaN and Inf: dda_setup refuses the ray, or the walk ends within the grid's
 * cells without visiting one twice. */
Test(grid_dda, nan_and_inf_rays_end)
{
    const float nan = NAN, inf = INFINITY;
    const struct dda_case cases[] = {
        {"NaN direction x", {0.5f, 2.5f, 1.5f}, {nan, 0.1f, 0.1f}, 0, inf, -1},
        {"NaN direction all", {0.5f, 2.5f, 1.5f}, {nan, nan, nan}, 0, inf, -1},
        {"zero direction", {0.5f, 2.5f, 1.5f}, {0, -0.0f, 0}, 0, inf, -1},
        {"NaN origin x", {nan, 2.5f, 1.5f}, {1, 0.1f, 0.1f}, 0, inf, -1},
        {"NaN origin y, dy = 0", {0.5f, nan, 1.5f}, {1, 0, 0.1f}, 0, inf, -1},
        {"NaN origin all", {nan, nan, nan}, {1, 0.1f, 0.1f}, 0, inf, -1},
        {"+Inf origin x, towards the grid", {inf, 2.5f, 1.5f}, {-1, 0, 0}, 0, inf, 0},
        {"-Inf origin x, towards the grid", {-inf, 2.5f, 1.5f}, {1, 0.1f, 0}, 0, inf, -1},
        {"Inf direction x", {0.5f, 2.5f, 1.5f}, {inf, 0, 0}, 0, inf, 0},
        {"Inf direction x, y", {0.5f, 2.5f, 1.5f}, {inf, -inf, 0.5f}, 0, inf, 0},
        {"+Inf origin x, Inf direction x", {inf, 2.5f, 1.5f}, {inf, 1, 0.5f}, 0, inf, 0},
        {"-Inf origin x, Inf direction x", {-inf, 2.5f, 1.5f}, {inf, 1, 0.5f}, 0, inf, 0},
    };
    int fail = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        struct dda_grid g = dda_grid_make(A_LO, A_HI, A_RES);
        struct walk w;
        walk_ray(&g, A_RES, cases[i].o, cases[i].d, cases[i].tmin, cases[i].tmax, NULL, &w);
        bool dup = false;
        for (int a = 0; a < w.n; a++)
            for (int b = 0; b < a; b++)
                dup |= memcmp(w.c[a], w.c[b], sizeof w.c[a]) == 0;
        if (w.runaway || dup) {
            cr_log_error("%s: the walk %s (%d cells visited, setup %s, t [%g, %g])",
                         cases[i].name, w.runaway ? "does not end" : "visits a cell twice", w.n,
                         w.entered ? "accepted the ray" : "refused", (double)w.t0,
                         (double)w.t1);
            fail++;
        } else if (cases[i].expect_cells < 0 && w.entered) {
            cr_log_error("%s: dda_setup accepts a ray that is not a number (t [%g, %g], %d "
                         "cells)", cases[i].name, (double)w.t0, (double)w.t1, w.n);
            fail++;
        }
    }
    cr_assert_eq(fail, 0, "%d failures (see the log)", fail);
}

/* What dda_walk_all reported in one round: each walk's end, and how often. */
struct walk_report {
    enum dda_result end[8];
    int calls[8];
};

static void record_end(void *ctx, unsigned k, enum dda_result r)
{
    struct walk_report *rep = ctx;
    rep->end[k] = r;
    rep->calls[k]++;
}

/* dda_walk_all is n dda_walk calls, two in flight at a time: same cells,
 * same ends, same step count, each walk reported exactly once per round,
 * over a sparse bit array, with and without empty-block skipping. */
Test(grid_dda, walk_all_equals_single_walks)
{
    struct rng r = {777};
    float lo[3] = {-2, 1, 3}, hi[3] = {7, 5.5f, 9};
    int32_t res[3] = {11, 7, 13};
    struct dda_grid g = dda_grid_make(lo, hi, res);
    static uint8_t bits[1024];
    static uint8_t bbits[16];
    int32_t bres[3];
    clustered_bits(&r, res, bits, sizeof bits, bbits, sizeof bbits, bres);
    uint64_t jumps = 0;
    struct dda_grid gb = g;
    dda_grid_blocks(&gb, bbits, bres, &jumps);
    int mismatches = 0, step_mismatches = 0, report_errors = 0, groups = 0;
    for (int group = 0; group < 400; group++) {
        /* half the groups with empty-block skipping; 1 to 8 walks each */
        const struct dda_grid *gp = group & 1 ? &gb : &g;
        unsigned n = 1 + rng_below(&r, 8);
        struct dda d1[8], d2[8];
        memset(d1, 0, sizeof d1);
        float t0[8], t1[8];
        bool ok = true;
        for (unsigned j = 0; j < n && ok; j++) {
            /* a ray that meets the grid (most do within a few tries) */
            ok = false;
            for (int tries = 0; tries < 100 && !ok; tries++) {
                float o[3], d[3];
                for (int a = 0; a < 3; a++)
                    o[a] = rng_uniform(&r, lo[a] - 3, hi[a] + 3);
                rng_dir(&r, d);
                if (rng_below(&r, 3) == 0)
                    d[rng_below(&r, 3)] = 0.0f;
                ok = dda_setup(&d1[j], gp, v4f_set(o[0], o[1], o[2], 0),
                               v4f_set(d[0], d[1], d[2], 0), 0, INFINITY, &t0[j], &t1[j]);
            }
            d2[j] = d1[j];
        }
        if (!ok)
            continue;
        groups++;
        /* one after the other */
        int32_t seq1[8][64], n1[8] = {0};
        enum dda_result end1[8];
        uint64_t steps1 = 0, steps2 = 0;
        for (unsigned j = 0; j < n; j++)
            for (bool first = true;; first = false) {
                enum dda_result x = dda_walk(&d1[j], gp, bits, t1[j], first, &steps1);
                if (x != DDA_FOUND || n1[j] == 64) {
                    end1[j] = x;
                    break;
                }
                seq1[j][n1[j]++] = d1[j].index;
            }
        /* together, round after round over the walks not yet ended */
        int32_t seq2[8][64], n2[8] = {0};
        enum dda_result end2[8];
        bool first[8], done[8] = {false};
        for (unsigned j = 0; j < n; j++)
            first[j] = true;
        for (;;) {
            struct dda *d[8];
            float limit[8];
            bool test[8];
            unsigned which[8], m = 0;
            for (unsigned j = 0; j < n; j++)
                if (!done[j]) {
                    d[m] = &d2[j];
                    limit[m] = t1[j];
                    test[m] = first[j];
                    which[m++] = j;
                }
            if (m == 0)
                break;
            struct walk_report rep = {0};
            dda_walk_all(d, limit, test, m, gp, bits, &steps2, record_end, &rep);
            for (unsigned k = 0; k < m; k++) {
                unsigned j = which[k];
                if (rep.calls[k] != 1 && report_errors++ < 6)
                    cr_log_error("group %d: walk %u reported %d times in one round", group, k,
                                 rep.calls[k]);
                first[j] = false;
                if (rep.end[k] != DDA_FOUND || n2[j] == 64) {
                    done[j] = true;
                    end2[j] = rep.end[k];
                } else {
                    seq2[j][n2[j]++] = d2[j].index;
                }
            }
        }
        for (unsigned j = 0; j < n; j++)
            if (n1[j] != n2[j] || end1[j] != end2[j] ||
                memcmp(seq1[j], seq2[j], (size_t)n1[j] * sizeof seq1[j][0]) != 0) {
                if (mismatches++ < 6)
                    cr_log_error("group %d, ray %u of %u (%s): %d cells ending %d alone, %d "
                                 "cells ending %d in dda_walk_all", group, j, n,
                                 gp == &gb ? "block skipping" : "no block skipping", n1[j],
                                 (int)end1[j], n2[j], (int)end2[j]);
            }
        if (steps1 != steps2 && step_mismatches++ < 6)
            cr_log_error("group %d (%s): %llu cells stepped alone, %llu in dda_walk_all", group,
                         gp == &gb ? "block skipping" : "no block skipping",
                         (unsigned long long)steps1, (unsigned long long)steps2);
    }
    cr_assert_gt(groups, 390, "the groups' rays must meet the grid (%d groups did)", groups);
    cr_assert_gt(jumps, 0, "some walks must jump empty blocks");
    cr_assert_eq(report_errors, 0, "dda_walk_all must report each walk once per round");
    cr_assert_eq(mismatches, 0, "dda_walk_all stops in other cells than single dda_walk calls "
                 "(%d walks)", mismatches);
    /* The cells stepped are counters the cost model and CI read. */
    cr_assert_eq(step_mismatches, 0, "dda_walk_all counts other cells stepped than single "
                 "dda_walk calls (%d groups)", step_mismatches);
}

/* ---- part 2: nearest hits against brute force and Embree ------------------- */

struct tally {
    uint32_t rays, skipped, agree, hits, mismatch;
};

/* Compares hits (from tracer `who`) with the brute force on every
 * unambiguous ray; logs the first disagreements in full. */
static struct tally compare(const char *who, const struct scene *s, const struct ray *rays,
                            const struct hit *hits, const struct brute_expect *ex, uint32_t n)
{
    struct tally y = {0};
    for (uint32_t i = 0; i < n; i++) {
        y.rays++;
        if (ex[i].ambiguous) {
            y.skipped++;
            continue;
        }
        double dt;
        enum verify_class c = verify_classify(&rays[i], &hits[i], &ex[i].h, &dt);
        y.hits += ex[i].h.prim != HIT_NONE;
        if (c == VERIFY_AGREE) {
            y.agree++;
            continue;
        }
        if (y.mismatch++ < 8) {
            const struct ray *r = &rays[i];
            cr_log_error("%s on '%s', ray %u (kind %u): org (%.9g, %.9g, %.9g) dir (%.9g, "
                         "%.9g, %.9g) t (%.9g, %.9g): got prim %u t %.9g, expected prim %u t "
                         "%.9g (%s)",
                         who, s->name, i, (unsigned)r->kind, (double)r->org[0],
                         (double)r->org[1], (double)r->org[2], (double)r->dir[0],
                         (double)r->dir[1], (double)r->dir[2], (double)r->tmin,
                         (double)r->tmax, hits[i].prim, (double)hits[i].t, ex[i].h.prim,
                         (double)ex[i].h.t,
                         c == VERIFY_HIT_MISMATCH ? "hit/miss" : "other triangle");
        }
    }
    return y;
}

/* Traces rays with the grid under desc and with Embree, and compares both
 * with the brute force; fails on any disagreement. */
static void check_rays(const char *label, const struct scene *s, const struct tracer_desc *desc,
                       const struct ray *rays, uint32_t n, double max_skipped)
{
    struct hit *hg = calloc(n, sizeof *hg), *he = calloc(n, sizeof *he);
    struct brute_expect *ex = calloc(n, sizeof *ex);
    cr_assert(hg && he && ex);
    for (uint32_t i = 0; i < n; i++)
        ex[i] = brute_nearest(s, &rays[i]);
    fixture_trace(&grid_tracer, s, desc, rays, hg, n, 2);
    struct tracer_desc none = {0};
    fixture_trace(&embree_tracer, s, &none, rays, he, n, 2);
    struct tally tg = compare("grid", s, rays, hg, ex, n);
    struct tally te = compare("embree", s, rays, he, ex, n);
    cr_log_info("%s: %u rays, %u left out as ambiguous, %u hits; grid agrees on %u, embree on "
                "%u", label, tg.rays, tg.skipped, tg.hits, tg.agree, te.agree);
    cr_expect_eq(te.mismatch, 0, "%s: Embree disagrees with the brute force on %u rays", label,
                 te.mismatch);
    cr_assert_eq(tg.mismatch, 0, "%s: the grid disagrees with the brute force on %u rays "
                 "(Embree on %u)", label, tg.mismatch, te.mismatch);
    cr_assert_leq(tg.skipped, (uint32_t)(max_skipped * n) + 1,
                  "%s: %u of %u rays ambiguous: the test has lost its teeth", label, tg.skipped,
                  n);
    free(hg);
    free(he);
    free(ex);
}

/* The grid's planes as the build makes them. */
static struct grid_params grid_planes(const struct scene *s, const struct tracer_desc *desc)
{
    struct grid g;
    struct err e = {0};
    cr_assert_eq(grid_build(s, desc, &g, NULL, &e), ERR_OK, "%s", e.msg);
    struct grid_params p = g.p;
    grid_free(&g);
    return p;
}

/* A random triangle soup in [off, off + size]^3, of triangles up to frac *
 * size across, plus two tiny triangles fixing the corners of the bounds. */
static struct scene *soup(const char *name, uint32_t n, float off, float size, float frac,
                          uint64_t seed)
{
    struct scene *s = fixture_scene_begin(name);
    struct rng r = {seed};
    for (uint32_t i = 0; i < n; i++) {
        float c[3], v[3][3];
        for (int k = 0; k < 3; k++)
            c[k] = off + rng_uniform(&r, 0.05f, 0.95f) * size;
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                v[j][k] = c[k] + rng_uniform(&r, -0.5f, 0.5f) * frac * size;
        fixture_tri(s, v[0], v[1], v[2]);
    }
    float a[3] = {off, off, off}, b[3] = {off + 1e-3f * size, off, off},
          c2[3] = {off, off + 1e-3f * size, off};
    fixture_tri(s, a, b, c2);
    float e[3] = {off + size, off + size, off + size},
          f[3] = {off + size - 1e-3f * size, off + size, off + size},
          g[3] = {off + size, off + size - 1e-3f * size, off + size};
    fixture_tri(s, e, f, g);
    fixture_scene_end(s);
    return s;
}

/* Rays for a scene with grid planes p: origins inside, outside, on cell
 * boundaries and on the grid's faces; directions random, axis-parallel (±0),
 * through cell corners; some with clipped ranges, some shadow rays. */
static struct ray *hard_rays(const struct grid_params *p, uint32_t n, uint64_t seed)
{
    struct ray *rays = calloc(n, sizeof *rays);
    cr_assert_not_null(rays);
    struct rng r = {seed};
    for (uint32_t i = 0; i < n; i++) {
        float o[3], d[3], ext[3];
        uint32_t kind = rng_below(&r, 5);
        for (int a = 0; a < 3; a++) {
            ext[a] = p->hi[a] - p->lo[a];
            float on_plane = (float)rng_below(&r, (uint32_t)p->res[a] + 1) * p->cell_size[a] +
                             p->lo[a];
            switch (kind) {
            case 0:
                o[a] = rng_uniform(&r, p->lo[a], p->hi[a]);
                break;
            case 1:
                o[a] = rng_uniform(&r, p->lo[a] - ext[a], p->hi[a] + ext[a]);
                break;
            case 2:
                o[a] = on_plane;
                break;
            default:
                o[a] = rng_below(&r, 2) ? on_plane : rng_uniform(&r, p->lo[a], p->hi[a]);
                break;
            }
        }
        if (kind == 3) {
            int a = (int)rng_below(&r, 3);
            o[a] = rng_below(&r, 2) ? p->lo[a] : p->hi[a];
        }
        uint32_t dk = rng_below(&r, 6);
        if (dk == 0) { /* axis-parallel with signed zeros */
            for (int a = 0; a < 3; a++)
                d[a] = rng_below(&r, 2) ? 0.0f : -0.0f;
            d[rng_below(&r, 3)] = rng_below(&r, 2) ? 1.0f : -1.0f;
        } else if (dk == 1) { /* in a plane of two axes */
            rng_dir(&r, d);
            d[rng_below(&r, 3)] = rng_below(&r, 2) ? 0.0f : -0.0f;
        } else if (dk == 2) { /* through a cell corner */
            float c[3];
            for (int a = 0; a < 3; a++)
                c[a] = (float)rng_below(&r, (uint32_t)p->res[a] + 1) * p->cell_size[a] + p->lo[a];
            for (int a = 0; a < 3; a++)
                d[a] = c[a] - o[a];
            if (d[0] == 0 && d[1] == 0 && d[2] == 0)
                d[0] = 1;
        } else {
            rng_dir(&r, d);
        }
        float tmin = 0, tmax = INFINITY;
        float big = fmaxf(ext[0], fmaxf(ext[1], ext[2]));
        float dl = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (rng_below(&r, 4) == 0) {
            tmin = rng_uniform(&r, 0, big / dl);
            tmax = tmin + rng_uniform(&r, 0, big / dl);
        }
        rays[i] = fixture_ray(o, d, tmin, tmax,
                              rng_below(&r, 5) == 0 ? RAY_SHADOW : RAY_PRIMARY);
    }
    return rays;
}

/* The configurations every soup is traced under: default, many cells, one
 * cell, a handful of cells, watertight, and without cell boxes or walk-on. */
static const struct tracer_desc CONFIGS[] = {
    {0},
    {.grid_lambda = 64.0f},
    {.grid_max_cells = 1},
    {.grid_max_cells = 8},
    {.grid_lambda = 24.0f, .watertight = true},
    {.grid_lambda = 24.0f, .no_unroll = true},
    {.grid_lambda = 64.0f, .block_skip = true},
    {.grid_lambda = 64.0f, .no_cell_boxes = true},
    {.grid_lambda = 64.0f, .no_walk_on = true},
};
static const char *const CONFIG_NAMES[] = {"default",    "lambda 64",     "1 cell",
                                           "8 cells",    "watertight",    "no unroll",
                                           "block skip", "no cell boxes",
                                           "lambda 64, no walk-on"};
#define NCONFIGS (sizeof CONFIGS / sizeof CONFIGS[0])

static void soup_case(const char *name, float off, float size, uint64_t seed)
{
    struct scene *s = soup(name, 300, off, size, 0.2f, seed);
    for (size_t c = 0; c < NCONFIGS; c++) {
        struct grid_params p = grid_planes(s, &CONFIGS[c]);
        struct ray *rays = hard_rays(&p, 1500, seed + c);
        char label[128];
        snprintf(label, sizeof label, "%s, %s (grid %dx%dx%d)", name, CONFIG_NAMES[c], p.res[0],
                 p.res[1], p.res[2]);
        check_rays(label, s, &CONFIGS[c], rays, 1500, 0.05);
        free(rays);
    }
    scene_free(s);
}

Test(grid_trace, random_soup) { soup_case("soup", 0.0f, 10.0f, 1); }
Test(grid_trace, random_soup_tiny_scale) { soup_case("soup 1e-3", -4e-4f, 1e-3f, 2); }
Test(grid_trace, random_soup_huge_scale) { soup_case("soup 1e5", -3e4f, 1e5f, 3); }
Test(grid_trace, random_soup_far_from_origin) { soup_case("soup +1e4", 1e4f, 10.0f, 4); }
/* An extent of 1e38 is still a float: the grid builds over it and agrees.
 * The triangles are small and near the origin (with two far away that make
 * the extent): a triangle test itself overflows when a triangle's edges are
 * near 1e38, in every tracer and in Embree, so that is not what this asks. */
Test(grid_trace, extent_near_float_max)
{
    struct scene *s = soup("soup in 1e38", 300, -5.0f, 10.0f, 0.2f, 5);
    const float far[2] = {-5e37f, 5e37f};
    for (int k = 0; k < 2; k++) {
        const float a[3] = {far[k], far[k], far[k]}, b[3] = {far[k] + 1, far[k], far[k]},
                    c[3] = {far[k], far[k] + 1, far[k]};
        fixture_tri(s, a, b, c);
    }
    fixture_scene_end(s);
    enum { N = 1500 };
    struct ray *rays = calloc(N, sizeof *rays);
    struct rng r = {55};
    for (int i = 0; i < N; i++) {
        float o[3], d[3];
        for (int a = 0; a < 3; a++)
            o[a] = rng_uniform(&r, -6.0f, 6.0f);
        rng_dir(&r, d);
        rays[i] = fixture_ray(o, d, 0.0f, INFINITY, i % 5 ? RAY_PRIMARY : RAY_SHADOW);
    }
    const struct tracer_desc configs[] = {{0}, {.grid_lambda = 64.0f}, {.watertight = true}};
    for (size_t c = 0; c < sizeof configs / sizeof configs[0]; c++) {
        struct grid_params p = grid_planes(s, &configs[c]);
        cr_assert(p.hi[0] - p.lo[0] > 9e37f, "the grid spans the far triangles");
        check_rays("soup in 1e38", s, &configs[c], rays, N, 0.05);
    }
    free(rays);
    scene_free(s);
}

/* A scene whose extent is not a float (finite coordinates of +-3e38 differ
 * by 6e38) made the resolution NaN, the cell count wrap and the build write
 * past its arrays. Both grids refuse it by name, and so do they a scene too
 * small for float cells; the BIH builds over both. */
Test(grid_trace, extent_beyond_float_range_is_refused)
{
    const struct {
        float lo, hi;
        const char *says;
    } cases[] = {{-3e38f, 3e38f, "more than a float holds"},
                 {-3e38f, 1e38f, "more than a float holds"},
                 {1e-41f, 3e-41f, "smaller than float's normal range"}};
    const struct tracer_ops *ops[] = {&grid_tracer, &hgrid_tracer};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        struct scene *s = fixture_scene_begin("extreme extent");
        const float a[3] = {cases[k].lo, cases[k].lo, 0}, b[3] = {cases[k].hi, cases[k].lo, 0},
                    c[3] = {0, cases[k].hi, cases[k].hi};
        fixture_tri(s, a, b, c);
        fixture_scene_end(s);
        for (size_t t = 0; t < 2; t++) {
            struct tracer *tr = NULL;
            struct build_stats bs;
            struct tracer_desc d = {0};
            struct err e = {0};
            cr_assert_eq(ops[t]->build(s, &d, &tr, &bs, &e), ERR_INPUT,
                         "%s over %g..%g: %s", ops[t]->name, (double)cases[k].lo,
                         (double)cases[k].hi, e.msg);
            cr_assert(strstr(e.msg, cases[k].says), "%s: '%s'", ops[t]->name, e.msg);
            cr_assert_null(tr);
        }
        struct tracer *tr = NULL;
        struct build_stats bs;
        struct tracer_desc d = {0};
        struct err e = {0};
        cr_assert_eq(bih_tracer.build(s, &d, &tr, &bs, &e), ERR_OK, "bih: %s", e.msg);
        bih_tracer.destroy(tr);
        scene_free(s);
    }
}

/* A large quad across many cells in front of (or behind) small triangles in
 * later cells. The rays run nearly parallel to the quad, so the quad is in
 * every cell they cross long before they reach it: its hit lies beyond the
 * current cell's exit and must stay a candidate, and a small triangle in a
 * cell in between must still win. */
Test(grid_trace, large_quad_and_small_triangles)
{
    struct scene *s = fixture_scene_begin("quad and small triangles");
    const float zq = 5.3f;
    float q0[3] = {0, 0, zq}, q1[3] = {10, 0, zq}, q2[3] = {10, 10, zq}, q3[3] = {0, 10, zq};
    uint32_t qa = fixture_tri(s, q0, q1, q2), qb = fixture_tri(s, q0, q2, q3);
    /* Bounds [0, 10]^3. */
    float c0[3] = {0, 0, 0}, c1[3] = {0.01f, 0, 0}, c2[3] = {0, 0.01f, 0};
    float d0[3] = {10, 10, 10}, d1[3] = {9.99f, 10, 10}, d2[3] = {10, 9.99f, 10};
    fixture_tri(s, c0, c1, c2);
    fixture_tri(s, d0, d1, d2);
    /* Ray row k at y = ys[k] runs from x = 0.5, z = 5.2 with slope 0.02 and
     * meets the quad at x = 5.5; its small triangle stands at x = xs[k]. */
    const float ys[] = {0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 6.5f, 7.5f, 8.5f};
    const float xs[] = {1.5f, 2.5f, 3.5f, 4.5f, 6.5f, 7.5f, 8.5f, 9.5f};
    enum { ROWS = 8 };
    uint32_t small[ROWS];
    for (int k = 0; k < ROWS; k++) {
        float zr = 5.2f + 0.02f * (xs[k] - 0.5f);
        float a[3] = {xs[k], ys[k] - 0.4f, zr - 0.1f}, b[3] = {xs[k], ys[k] + 0.4f, zr - 0.1f},
              c[3] = {xs[k], ys[k], zr + 0.1f};
        small[k] = fixture_tri(s, a, b, c);
    }
    fixture_scene_end(s);
    const struct tracer_desc descs[] = {
        {.grid_max_cells = 1000, .grid_lambda = 1e4f},
        {.grid_max_cells = 8000, .grid_lambda = 1e4f},
        {.grid_max_cells = 1000, .grid_lambda = 1e4f, .watertight = true},
        {.grid_max_cells = 1000, .grid_lambda = 1e4f, .no_direct_secondary = true,
         .no_microcache = true},
    };
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct grid_params p = grid_planes(s, &descs[di]);
        cr_assert_geq(p.res[0], 9, "the test needs rays to cross many cells (grid %dx%dx%d)",
                      p.res[0], p.res[1], p.res[2]);
        /* Both directions along x, and each as a shadow ray ending before,
         * between and after the two candidates. */
        struct ray rays[ROWS * 8];
        uint32_t want[ROWS * 8];
        uint32_t n = 0;
        for (int k = 0; k < ROWS; k++) {
            float o[3] = {0.5f, ys[k], 5.2f}, d[3] = {1, 0, 0.02f};
            float t_small = xs[k] - 0.5f, t_quad = 5.0f;
            uint32_t nearest = xs[k] < 5.5f ? small[k] : HIT_NONE; /* HIT_NONE: the quad */
            float t_near = fminf(t_small, t_quad), t_far = fmaxf(t_small, t_quad);
            want[n] = nearest;
            rays[n++] = fixture_ray(o, d, 0, INFINITY, RAY_PRIMARY);
            /* the same line from the other end: the other triangle is nearer */
            float o2[3] = {10.5f, ys[k], 5.2f + 0.2f}, dr[3] = {-1, 0, -0.02f};
            want[n] = xs[k] > 5.5f ? small[k] : HIT_NONE;
            rays[n++] = fixture_ray(o2, dr, 0, INFINITY, RAY_PRIMARY);
            /* a range that starts past the nearer one: the farther one */
            want[n] = xs[k] < 5.5f ? HIT_NONE : small[k];
            rays[n++] = fixture_ray(o, d, 0.5f * (t_near + t_far), INFINITY, RAY_PRIMARY);
            /* a range that ends before both: a miss */
            want[n] = HIT_NONE - 1; /* marks an expected miss */
            rays[n++] = fixture_ray(o, d, 0, t_near - 0.5f, RAY_PRIMARY);
            /* shadow rays: before both, between, after both */
            want[n] = HIT_NONE - 1;
            rays[n++] = fixture_ray(o, d, 0, t_near - 0.5f, RAY_SHADOW);
            want[n] = nearest;
            rays[n++] = fixture_ray(o, d, 0, 0.5f * (t_near + t_far), RAY_SHADOW);
            want[n] = xs[k] < 5.5f ? HIT_NONE : small[k];
            rays[n++] = fixture_ray(o, d, 0.5f * (t_near + t_far), INFINITY, RAY_SHADOW);
            want[n] = HIT_NONE - 1;
            rays[n++] = fixture_ray(o, d, t_far + 0.5f, INFINITY, RAY_SHADOW);
        }
        struct hit hits[ROWS * 8];
        fixture_trace(&grid_tracer, s, &descs[di], rays, hits, n, 1);
        int bad = 0;
        for (uint32_t i = 0; i < n; i++) {
            bool want_miss = want[i] == HIT_NONE - 1;
            bool want_quad = want[i] == HIT_NONE;
            bool ok = want_miss ? hits[i].prim == HIT_NONE
                      : want_quad ? (hits[i].prim == qa || hits[i].prim == qb)
                                  : hits[i].prim == want[i];
            if (rays[i].kind == RAY_SHADOW && !want_miss)
                ok = hits[i].prim != HIT_NONE;
            if (!ok) {
                cr_log_error("config %zu, ray %u (%s, t (%g, %g)), org (%g %g %g) dir (%g %g "
                             "%g): got prim %u at t %g, expected %s %u",
                             di, i, rays[i].kind == RAY_SHADOW ? "shadow" : "nearest",
                             (double)rays[i].tmin, (double)rays[i].tmax, (double)rays[i].org[0],
                             (double)rays[i].org[1], (double)rays[i].org[2],
                             (double)rays[i].dir[0], (double)rays[i].dir[1],
                             (double)rays[i].dir[2], hits[i].prim, (double)hits[i].t,
                             want_miss ? "a miss" : want_quad ? "the quad" : "small triangle",
                             want_miss || want_quad ? 0 : want[i]);
                bad++;
            }
        }
        cr_assert_eq(bad, 0, "config %zu: %d rays wrong (see the log)", di, bad);
        check_rays("quad and small triangles", s, &descs[di], rays, n, 0.0);
    }
    scene_free(s);
}

/* Triangles lying exactly in cell walls, and slanted ones with vertices on
 * cell edges and corners: the padded insertion must put each into every cell
 * a ray can find it from. The grid's planes come from a frame of two tiny
 * corner triangles; the resolution is fixed by grid_max_cells alone, so the
 * triangles added on those planes leave the grid unchanged. */
Test(grid_trace, triangles_on_cell_walls)
{
    const struct tracer_desc descs[] = {{.grid_lambda = 1e4f, .grid_max_cells = 512},
                                        {.grid_lambda = 1e4f, .grid_max_cells = 512,
                                         .watertight = true}};
    struct scene *frame = soup("frame", 0, 0.0f, 8.0f, 0.1f, 7);
    struct grid_params p = grid_planes(frame, &descs[0]);
    scene_free(frame);
    cr_assert(p.res[0] == 8 && p.res[1] == 8 && p.res[2] == 8, "grid %dx%dx%d", p.res[0],
              p.res[1], p.res[2]);
    struct scene *s = soup("walls", 0, 0.0f, 8.0f, 0.1f, 7);
    /* soup() finalised s; its triangles stay, more are added and it is
     * finalised again. */
    struct rng r = {8};
    float plane[3][9];
    for (int a = 0; a < 3; a++)
        for (int i = 0; i <= p.res[a]; i++)
            plane[a][i] = (float)i * p.cell_size[a] + p.lo[a];
    uint32_t first = s->ntris;
    for (int a = 0; a < 3; a++)
        for (int i = 1; i < p.res[a]; i++)
            for (int j = 0; j < 3; j++) {
                /* in the wall a = plane i, corners on cell edges of the other axes */
                int b = (a + 1) % 3, c = (a + 2) % 3;
                /* planes 1 .. res-1 only: 0 and res lie outside the scene's
                 * bounds (the grid box is padded) and would change the grid */
                int i0 = 1 + (int)rng_below(&r, (uint32_t)p.res[b] - 2);
                int k0 = 1 + (int)rng_below(&r, (uint32_t)p.res[c] - 2);
                int i1 = i0 + 1 + (int)rng_below(&r, (uint32_t)(p.res[b] - 1 - i0));
                int k1 = k0 + 1 + (int)rng_below(&r, (uint32_t)(p.res[c] - 1 - k0));
                float v[3][3];
                v[0][a] = v[1][a] = v[2][a] = plane[a][i];
                v[0][b] = plane[b][i0], v[0][c] = plane[c][k0];
                v[1][b] = plane[b][i1], v[1][c] = plane[c][k0];
                v[2][b] = plane[b][i0], v[2][c] = plane[c][k1];
                if (j == 2) /* slanted: its far vertex one cell off the wall */
                    v[2][a] = plane[a][i + 1 < p.res[a] ? i + 1 : i - 1];
                fixture_tri(s, v[0], v[1], v[2]);
            }
    uint32_t last = s->ntris;
    fixture_scene_end(s);
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct grid_params q = grid_planes(s, &descs[di]);
        cr_assert(memcmp(q.lo, p.lo, sizeof p.lo) == 0 &&
                      memcmp(q.cell_size, p.cell_size, sizeof p.cell_size) == 0 &&
                      memcmp(q.res, p.res, sizeof p.res) == 0,
                  "adding the wall triangles changed the grid");
    }
    enum { N = 3000 };
    struct ray *rays = calloc(N, sizeof *rays);
    cr_assert_not_null(rays);
    for (uint32_t i = 0; i < N; i++) {
        const struct scene_tri *t = &s->tris[first + rng_below(&r, last - first)];
        float u = rng_uniform(&r, 0.02f, 0.96f), v = rng_uniform(&r, 0.02f, 0.98f - u);
        float target[3], o[3], d[3];
        for (int k = 0; k < 3; k++)
            target[k] = t->v[0][k] + u * (t->v[1][k] - t->v[0][k]) + v * (t->v[2][k] - t->v[0][k]);
        uint32_t kind = i % 3;
        for (int k = 0; k < 3; k++)
            o[k] = kind == 0 ? rng_uniform(&r, -4, 12) : rng_uniform(&r, p.lo[k], p.hi[k]);
        int aw = -1; /* the wall the triangle lies in, if it does */
        for (int k = 0; k < 3; k++)
            if (t->v[0][k] == t->v[1][k] && t->v[0][k] == t->v[2][k])
                aw = k;
        if (kind == 2 && aw >= 0) {
            /* In the wall of another axis, with a zero component: the ray
             * meets the triangle on a cell edge, where two walls cross. */
            int a = (aw + 1 + (int)rng_below(&r, 2)) % 3;
            float cell = (target[a] - p.lo[a]) / p.cell_size[a];
            o[a] = target[a] = plane[a][(int)floorf(cell + 0.5f)];
        } else if (kind == 2) {
            kind = 1;
        }
        for (int k = 0; k < 3; k++)
            d[k] = target[k] - o[k];
        if (kind == 2)
            for (int k = 0; k < 3; k++)
                if (o[k] == target[k])
                    d[k] = rng_below(&r, 2) ? 0.0f : -0.0f;
        if (d[0] == 0 && d[1] == 0 && d[2] == 0)
            d[0] = 1;
        rays[i] = fixture_ray(o, d, 0, INFINITY, i % 5 == 4 ? RAY_SHADOW : RAY_PRIMARY);
    }
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++)
        check_rays(descs[di].watertight ? "walls, watertight" : "walls", s, &descs[di], rays, N,
                   0.2);
    free(rays);
    scene_free(s);
}

/* Empty-block skipping in the tracer: two clusters of triangles in opposite
 * corners of a fine grid, rays through the empty space between them. The
 * hits are those of the brute force and the same without skipping; the
 * walks do jump (and never without it). */
Test(grid_trace, block_skipping_same_hits)
{
    struct scene *s = fixture_scene_begin("two clusters");
    struct rng r = {77};
    for (int i = 0; i < 160; i++) {
        float base = i % 2 ? 17.0f : 0.0f, v[3][3];
        float c[3] = {base + rng_uniform(&r, 0, 3), base + rng_uniform(&r, 0, 3),
                      base + rng_uniform(&r, 0, 3)};
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                v[j][k] = c[k] + rng_uniform(&r, -0.4f, 0.4f);
        fixture_tri(s, v[0], v[1], v[2]);
    }
    fixture_scene_end(s);
    const struct tracer_desc skip = {.grid_lambda = 400.0f, .grid_max_cells = 64000,
                                     .block_skip = true};
    const struct tracer_desc noskip = {.grid_lambda = 400.0f, .grid_max_cells = 64000};
    struct grid_params p = grid_planes(s, &skip);
    cr_assert(p.res[0] >= 3 * GRID_BLOCK, "grid %dx%dx%d: too few blocks", p.res[0], p.res[1],
              p.res[2]);
    enum { N = 2000 };
    struct ray *rays = calloc(N, sizeof *rays);
    cr_assert_not_null(rays);
    for (uint32_t i = 0; i < N; i++) {
        float o[3], target[3], d[3];
        for (int k = 0; k < 3; k++) {
            float from = i % 2 ? 0.0f : 17.0f, to = i % 2 ? 17.0f : 0.0f;
            o[k] = rng_uniform(&r, from - 1, from + 4);
            target[k] = rng_uniform(&r, to - 1, to + 4);
            d[k] = target[k] - o[k];
        }
        if (i % 7 == 0)
            d[rng_below(&r, 3)] = rng_below(&r, 2) ? 0.0f : -0.0f;
        rays[i] = fixture_ray(o, d, i % 3 == 0 ? 0.5f : 0.0f, INFINITY,
                              i % 5 == 0 ? RAY_SHADOW : RAY_PRIMARY);
    }
    check_rays("two clusters, block skipping", s, &skip, rays, N, 0.05);
    check_rays("two clusters, no block skipping", s, &noskip, rays, N, 0.05);
    struct hit *h1 = calloc(N, sizeof *h1), *h2 = calloc(N, sizeof *h2);
    cr_assert(h1 && h2);
    struct spe_counters c1 = fixture_trace(&grid_tracer, s, &skip, rays, h1, N, 2);
    struct spe_counters c2 = fixture_trace(&grid_tracer, s, &noskip, rays, h2, N, 2);
    cr_assert_eq(memcmp(h1, h2, N * sizeof *h1), 0, "block skipping changes hits");
    cr_log_info("two clusters: %llu cells stepped and %llu block jumps with skipping, %llu "
                "cells without", (unsigned long long)c1.cells_stepped,
                (unsigned long long)c1.block_jumps, (unsigned long long)c2.cells_stepped);
    cr_assert_gt(c1.block_jumps, 0, "the rays cross empty blocks: they must jump");
    cr_assert_eq(c2.block_jumps, 0);
    cr_assert_lt(c1.cells_stepped, c2.cells_stepped, "jumps must save cell steps");
    free(h1);
    free(h2);
    free(rays);
    scene_free(s);
}

/* From inside the unit cube every ray hits: random directions, towards
 * every vertex, along the face diagonals the triangles share, along axes
 * with signed zeros; from outside through the faces and past the cube. */
Test(grid_trace, unit_cube)
{
    struct scene *s = fixture_scene_begin("unit cube");
    float lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
    fixture_box(s, lo, hi);
    fixture_scene_end(s);
    enum { N = 2000 };
    struct ray *rays = calloc(N, sizeof *rays);
    cr_assert_not_null(rays);
    struct rng r = {99};
    for (uint32_t i = 0; i < N; i++) {
        float o[3], d[3];
        uint32_t k = i % 4;
        for (int a = 0; a < 3; a++)
            o[a] = k == 3 ? rng_uniform(&r, -2, 3) : rng_uniform(&r, 0.05f, 0.95f);
        if (k == 0) {
            rng_dir(&r, d);
        } else if (k == 1) { /* towards a vertex or a face-diagonal point */
            float t = rng_uniform(&r, 0, 1);
            int f = (int)rng_below(&r, 3);
            for (int a = 0; a < 3; a++)
                d[a] = (float)rng_below(&r, 2) - o[a];
            d[(f + 1) % 3] = t - o[(f + 1) % 3];
            d[(f + 2) % 3] = t - o[(f + 2) % 3];
        } else if (k == 2) {
            for (int a = 0; a < 3; a++)
                d[a] = rng_below(&r, 2) ? 0.0f : -0.0f;
            d[rng_below(&r, 3)] = rng_below(&r, 2) ? 1.0f : -1.0f;
        } else {
            rng_dir(&r, d);
        }
        rays[i] = fixture_ray(o, d, 0, INFINITY, i % 7 == 0 ? RAY_SHADOW : RAY_PRIMARY);
    }
    /* A quarter of the rays aim at edges and vertices: ambiguous for the
     * brute force, checked below by their known distance instead. */
    for (size_t c = 0; c < NCONFIGS; c++)
        check_rays(CONFIG_NAMES[c], s, &CONFIGS[c], rays, N, 0.3);
    /* From inside, every ray leaves the cube where the slabs say: a hit at
     * that distance in every configuration (vertices and diagonals are where
     * Möller-Trumbore may slip through: reported; watertight must not). */
    struct hit *h = calloc(N, sizeof *h);
    cr_assert_not_null(h);
    for (size_t c = 0; c < NCONFIGS; c++) {
        fixture_trace(&grid_tracer, s, &CONFIGS[c], rays, h, N, 2);
        uint32_t miss = 0, wrong = 0, inside = 0;
        for (uint32_t i = 0; i < N; i++) {
            if (i % 4 == 3)
                continue;
            inside++;
            double t_exit = INFINITY;
            for (int a = 0; a < 3; a++)
                if (rays[i].dir[a] != 0)
                    t_exit = fmin(t_exit, ((rays[i].dir[a] > 0 ? 1.0 : 0.0) - (double)rays[i].org[a]) /
                                              (double)rays[i].dir[a]);
            if (h[i].prim == HIT_NONE) {
                miss++;
            } else if (rays[i].kind != RAY_SHADOW &&
                       fabs((double)h[i].t - t_exit) > 1e-5 * t_exit) {
                if (wrong++ < 5)
                    cr_log_error("%s: ray %u from inside: t %.9g, the cube is left at %.9g",
                                 CONFIG_NAMES[c], i, (double)h[i].t, t_exit);
            }
        }
        cr_log_info("unit cube, %s: %u of %u rays from inside escape", CONFIG_NAMES[c], miss,
                    inside);
        cr_assert_eq(wrong, 0, "%s: %u rays from inside hit at the wrong distance",
                     CONFIG_NAMES[c], wrong);
        if (CONFIGS[c].watertight)
            cr_assert_eq(miss, 0, "watertight: %u rays escape the closed cube from inside", miss);
    }
    free(h);
    free(rays);
    scene_free(s);
}

/* Degenerate triangles (a point, two equal vertices, three collinear points
 * in general position and along an axis) are never hit, not even by rays
 * straight through their vertices and along their segments, and never hide
 * the wall behind them. */
static void degenerate_case(bool watertight)
{
    struct scene *s = fixture_scene_begin("degenerate");
    float wall[4][3] = {{-16, -16, 6}, {16, -16, 6}, {16, 16, 6}, {-16, 16, 6}};
    uint32_t w0 = fixture_tri(s, wall[0], wall[1], wall[2]);
    uint32_t w1 = fixture_tri(s, wall[0], wall[2], wall[3]);
    /* Exactly degenerate in float: b - a = 2 (m - a) for the collinear ones. */
    static const float tri[][3][3] = {
        {{0.3f, 0.2f, 1}, {0.3f, 0.2f, 1}, {0.3f, 0.2f, 1}},          /* a point */
        {{-1, -0.5f, 2}, {1, 0.5f, 2}, {1, 0.5f, 2}},                 /* two equal vertices */
        {{-1, -0.5f, 2}, {0, 0, 2}, {1, 0.5f, 2}},                    /* collinear, in a plane z = c */
        {{-1.1f, 1.3f, 3}, {0.4f, 1.3f, 3}, {1.9f, 1.3f, 3}},         /* collinear along x */
        {{-1.25f, -1, 2.5f}, {1.25f, 0.75f, 2.5f}, {-1.25f, -1, 2.5f}}, /* first and last equal */
        {{0.5f, -1.5f, 1.5f}, {0.75f, -1, 2.25f}, {1, -0.5f, 3}},     /* collinear, general direction */
        {{-2, 1, 1}, {-1.5f, 1.25f, 1.125f}, {-1, 1.5f, 1.25f}},       /* collinear, general direction */
    };
    enum { NT = sizeof tri / sizeof tri[0] };
    uint32_t first = s->ntris;
    for (int i = 0; i < NT; i++)
        fixture_tri(s, tri[i][0], tri[i][1], tri[i][2]);
    uint32_t last = s->ntris;
    fixture_scene_end(s);
    for (uint32_t i = first; i < last; i++)
        cr_assert(brute_degenerate(&s->tris[i]), "triangle %u must have zero area", i);
    /* From three eyes through each vertex and through points along each
     * segment; and along +z through the same points. */
    const float eyes[3][3] = {{0.05f, -0.03f, -1}, {-2.5f, 1.75f, -3}, {3, 2, -3}};
    const float fr[5] = {0, 0.25f, 0.5f, 0.75f, 1};
    enum { NR = NT * 3 * 5 * 4 };
    struct ray rays[NR];
    uint32_t n = 0;
    for (int i = 0; i < NT; i++)
        for (int e = 0; e < 3; e++)
            for (int f = 0; f < 5; f++) {
                const float *p0 = tri[i][e], *p1 = tri[i][(e + 1) % 3];
                float p[3];
                for (int k = 0; k < 3; k++)
                    p[k] = p0[k] + fr[f] * (p1[k] - p0[k]);
                for (int j = 0; j < 3; j++) {
                    float d[3] = {p[0] - eyes[j][0], p[1] - eyes[j][1], p[2] - eyes[j][2]};
                    rays[n++] = fixture_ray(eyes[j], d, 0, INFINITY,
                                            j == 2 ? RAY_SHADOW : RAY_PRIMARY);
                }
                float o2[3] = {p[0], p[1], p[2] - 0.5f}, d2[3] = {0, 0, 1};
                rays[n++] = fixture_ray(o2, d2, 0, INFINITY, RAY_PRIMARY);
            }
    const struct tracer_desc descs[] = {{.watertight = watertight},
                                        {.grid_lambda = 200, .watertight = watertight},
                                        {.grid_max_cells = 1, .watertight = watertight}};
    int bad = 0;
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct hit h[NR];
        fixture_trace(&grid_tracer, s, &descs[di], rays, h, n, 1);
        for (uint32_t i = 0; i < n; i++) {
            if (h[i].prim >= first && h[i].prim < last) {
                if (bad++ < 12)
                    cr_log_error("%s, config %zu: ray %u org (%.9g %.9g %.9g) dir (%.9g %.9g "
                                 "%.9g) hits degenerate triangle %u at t %.9g (u %g v %g)",
                                 watertight ? "watertight" : "Moller-Trumbore", di, i,
                                 (double)rays[i].org[0], (double)rays[i].org[1],
                                 (double)rays[i].org[2], (double)rays[i].dir[0],
                                 (double)rays[i].dir[1], (double)rays[i].dir[2], h[i].prim,
                                 (double)h[i].t, (double)h[i].u, (double)h[i].v);
            } else if (h[i].prim != w0 && h[i].prim != w1) {
                if (bad++ < 12)
                    cr_log_error("config %zu, ray %u: the wall behind is not hit (prim %u)", di,
                                 i, h[i].prim);
            }
        }
    }
    cr_assert_eq(bad, 0, "%s: %d rays hit a zero-area triangle or miss the wall behind",
                 watertight ? "watertight" : "Moller-Trumbore", bad);
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++)
        check_rays("degenerate", s, &descs[di], rays, n, 0.1);
    scene_free(s);
}

Test(grid_trace, degenerate_triangles_never_hit) { degenerate_case(false); }

Test(grid_trace, degenerate_triangles_never_hit_watertight)
{
    degenerate_case(true);
}

/* A flat scene (every z = 0): the build gives its cells some thickness, and
 * rays from above, from below and at grazing angles agree with brute force. */
Test(grid_trace, flat_scene)
{
    struct scene *s = fixture_scene_begin("flat");
    struct rng r = {5};
    for (int i = 0; i < 200; i++) {
        float c[2] = {rng_uniform(&r, 0, 10), rng_uniform(&r, 0, 10)}, v[3][3];
        for (int j = 0; j < 3; j++) {
            v[j][0] = c[0] + rng_uniform(&r, -0.6f, 0.6f);
            v[j][1] = c[1] + rng_uniform(&r, -0.6f, 0.6f);
            v[j][2] = 0.0f;
        }
        fixture_tri(s, v[0], v[1], v[2]);
    }
    fixture_scene_end(s);
    cr_assert_eq(s->bounds_lo[2], 0.0f);
    cr_assert_eq(s->bounds_hi[2], 0.0f);
    for (size_t c = 0; c < NCONFIGS; c++) {
        struct grid_params p = grid_planes(s, &CONFIGS[c]);
        cr_assert(p.hi[2] > p.lo[2] && p.cell_size[2] > 0 && p.inv_cell_size[2] > 0 &&
                      isfinite(p.inv_cell_size[2]),
                  "%s: the flat grid has no thickness: z [%g, %g], cell %g", CONFIG_NAMES[c],
                  (double)p.lo[2], (double)p.hi[2], (double)p.cell_size[2]);
        cr_assert(p.lo[2] < 0 && p.hi[2] > 0, "%s: z = 0 must lie inside the grid's box",
                  CONFIG_NAMES[c]);
        enum { N = 1200 };
        struct ray *rays = calloc(N, sizeof *rays);
        cr_assert_not_null(rays);
        for (uint32_t i = 0; i < N; i++) {
            float o[3] = {rng_uniform(&r, -1, 11), rng_uniform(&r, -1, 11), 0}, d[3];
            uint32_t k = i % 4;
            if (k == 0) { /* from above and below */
                o[2] = rng_below(&r, 2) ? 3.0f : -3.0f;
                d[0] = rng_uniform(&r, -0.5f, 0.5f);
                d[1] = rng_uniform(&r, -0.5f, 0.5f);
                d[2] = o[2] > 0 ? -1.0f : 1.0f;
            } else if (k == 1) { /* straight down, -0 components */
                o[2] = 2.0f;
                d[0] = -0.0f;
                d[1] = -0.0f;
                d[2] = -1.0f;
            } else if (k == 2) { /* grazing */
                o[2] = rng_uniform(&r, -0.05f, 0.05f);
                d[0] = rng_uniform(&r, -1, 1);
                d[1] = rng_uniform(&r, -1, 1);
                d[2] = -o[2] * rng_uniform(&r, 0.05f, 0.5f);
            } else { /* starting on the plane, leaving it */
                rng_dir(&r, d);
            }
            rays[i] = fixture_ray(o, d, k == 3 ? 1e-3f : 0.0f, INFINITY,
                                  i % 5 == 0 ? RAY_SHADOW : RAY_PRIMARY);
        }
        char label[64];
        snprintf(label, sizeof label, "flat, %s", CONFIG_NAMES[c]);
        check_rays(label, s, &CONFIGS[c], rays, N, 0.1);
        /* Rays in the plane itself (dz = 0): no crash, no hit from the side
         * of a triangle (its determinant is zero). */
        struct ray side[4];
        float o1[3] = {-1, 5, 0}, dx[3] = {1, 0, 0}, o2[3] = {5, -1, 0}, dy[3] = {-0.0f, 1, -0.0f};
        side[0] = fixture_ray(o1, dx, 0, INFINITY, RAY_PRIMARY);
        side[1] = fixture_ray(o2, dy, 0, INFINITY, RAY_PRIMARY);
        side[2] = fixture_ray(o1, dx, 0, INFINITY, RAY_SHADOW);
        side[3] = fixture_ray(o2, dy, 0, INFINITY, RAY_SHADOW);
        struct hit hs[4];
        fixture_trace(&grid_tracer, s, &CONFIGS[c], side, hs, 4, 1);
        for (int i = 0; i < 4; i++)
            cr_log_info("flat, %s: ray in the plane %d: prim %u", CONFIG_NAMES[c], i,
                        hs[i].prim);
        free(rays);
    }
    scene_free(s);
}

/* The empty scene: every ray misses (and nothing crashes). */
Test(grid_trace, empty_scene)
{
    struct scene *s = fixture_scene_begin("empty");
    fixture_scene_end(s);
    struct grid_params p = grid_planes(s, &(struct tracer_desc){0});
    cr_assert(p.ncells >= 1);
    struct ray *rays = hard_rays(&p, 500, 11);
    struct hit *h = calloc(500, sizeof *h);
    cr_assert_not_null(h);
    for (size_t c = 0; c < NCONFIGS; c++) {
        fixture_trace(&grid_tracer, s, &CONFIGS[c], rays, h, 500, 2);
        for (uint32_t i = 0; i < 500; i++)
            cr_assert_eq(h[i].prim, HIT_NONE, "%s: ray %u hits prim %u in an empty scene",
                         CONFIG_NAMES[c], i, h[i].prim);
    }
    free(h);
    free(rays);
    scene_free(s);
}

/* tmin and tmax cut triangles out of the ray: three parallel squares at
 * z = 3, 5 and 7, rays along +z through all three. */
Test(grid_trace, ray_range_cuts_triangles)
{
    struct scene *s = fixture_scene_begin("three squares");
    const float zs[3] = {3, 5, 7};
    for (int k = 0; k < 3; k++) {
        float a[3] = {-2, -2, zs[k]}, b[3] = {2, -2, zs[k]}, c[3] = {2, 2, zs[k]},
              d[3] = {-2, 2, zs[k]};
        fixture_tri(s, a, b, c);
        fixture_tri(s, a, c, d);
    }
    fixture_scene_end(s);
    struct {
        float tmin, tmax;
        int want; /* square index, or -1 for a miss */
    } cases[] = {
        {0, INFINITY, 0}, {0, 2.9f, -1},     {3.1f, INFINITY, 1}, {3.1f, 4.9f, -1},
        {4.9f, 5.1f, 1},  {5.1f, INFINITY, 2}, {5.1f, 6.9f, -1},  {7.1f, INFINITY, -1},
        {2.9f, 3.1f, 0},  {6.9f, 7.1f, 2},   {6.9f, 100.0f, 2},   {100.0f, 200.0f, -1},
    };
    enum { NC = sizeof cases / sizeof cases[0] };
    struct ray rays[NC * 4];
    uint32_t n = 0;
    const float o[3] = {0.3f, -0.2f, 0}, d[3] = {-0.0f, 0.0f, 1};
    const float o2[3] = {0.3f, -0.2f, 10}, d2[3] = {0.0f, -0.0f, -1};
    const float o3[3] = {-0.6f, 0.6f, 0}, d3[3] = {0.1f, -0.1f, 1};
    for (uint32_t i = 0; i < NC; i++) {
        rays[n++] = fixture_ray(o, d, cases[i].tmin, cases[i].tmax, RAY_PRIMARY);
        rays[n++] = fixture_ray(o, d, cases[i].tmin, cases[i].tmax, RAY_SHADOW);
        rays[n++] = fixture_ray(o2, d2, cases[i].tmin, cases[i].tmax, RAY_PRIMARY);
        rays[n++] = fixture_ray(o3, d3, cases[i].tmin, cases[i].tmax, RAY_PRIMARY);
    }
    const struct tracer_desc descs[] = {{0}, {.grid_lambda = 300}, {.grid_max_cells = 1},
                                        {.grid_lambda = 300, .watertight = true}};
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct hit h[NC * 4];
        fixture_trace(&grid_tracer, s, &descs[di], rays, h, n, 1);
        for (uint32_t i = 0; i < NC; i++) {
            int want = cases[i].want;
            uint32_t p0 = h[4 * i].prim, p1 = h[4 * i + 1].prim;
            bool ok = want < 0 ? p0 == HIT_NONE : p0 / 2 == (uint32_t)want;
            cr_assert(ok, "config %zu, t (%g, %g): prim %u at t %g, expected square %d", di,
                      (double)cases[i].tmin, (double)cases[i].tmax, p0, (double)h[4 * i].t,
                      want);
            if (want >= 0)
                cr_assert_float_eq(h[4 * i].t, zs[want], 1e-5f);
            cr_assert_eq(p1 != HIT_NONE, want >= 0, "config %zu, shadow ray t (%g, %g): %s", di,
                         (double)cases[i].tmin, (double)cases[i].tmax,
                         p1 != HIT_NONE ? "occluded" : "not occluded");
        }
        check_rays("three squares", s, &descs[di], rays, n, 0.0);
    }
    scene_free(s);
}

/* A closed mesh: an octahedron subdivided `levels` times onto a sphere of
 * radius rad around c, vertices shared exactly (each computed once). */
struct mesh {
    float (*v)[3];
    uint32_t nv;
    uint32_t (*f)[3];
    uint32_t nf;
};

static uint32_t mesh_mid(struct mesh *m, uint32_t a, uint32_t b, uint32_t (*cache)[3],
                         uint32_t *ncache, const float c[3], float rad)
{
    uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
    for (uint32_t i = 0; i < *ncache; i++)
        if (cache[i][0] == lo && cache[i][1] == hi)
            return cache[i][2];
    double p[3], l = 0;
    for (int k = 0; k < 3; k++) {
        p[k] = 0.5 * (((double)m->v[a][k] - (double)c[k]) + ((double)m->v[b][k] - (double)c[k]));
        l += p[k] * p[k];
    }
    l = sqrt(l);
    for (int k = 0; k < 3; k++)
        m->v[m->nv][k] = (float)((double)c[k] + (double)rad * p[k] / l);
    cache[*ncache][0] = lo;
    cache[*ncache][1] = hi;
    cache[(*ncache)++][2] = m->nv;
    return m->nv++;
}

static struct mesh sphere_mesh(const float c[3], float rad, int levels)
{
    struct mesh m;
    uint32_t maxf = 8u << (2 * levels), maxv = maxf * 3;
    m.v = calloc(maxv, sizeof *m.v);
    m.f = calloc(maxf, sizeof *m.f);
    uint32_t(*f2)[3] = calloc(maxf, sizeof *f2);
    uint32_t(*cache)[3] = calloc(maxv, sizeof *cache);
    cr_assert(m.v && m.f && f2 && cache);
    static const float oct[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const uint32_t of[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                      {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (int i = 0; i < 6; i++)
        for (int k = 0; k < 3; k++)
            m.v[i][k] = c[k] + rad * oct[i][k];
    m.nv = 6;
    memcpy(m.f, of, sizeof of);
    m.nf = 8;
    for (int l = 0; l < levels; l++) {
        uint32_t ncache = 0, n2 = 0;
        for (uint32_t i = 0; i < m.nf; i++) {
            uint32_t a = m.f[i][0], b = m.f[i][1], cc = m.f[i][2];
            uint32_t ab = mesh_mid(&m, a, b, cache, &ncache, c, rad);
            uint32_t bc = mesh_mid(&m, b, cc, cache, &ncache, c, rad);
            uint32_t ca = mesh_mid(&m, cc, a, cache, &ncache, c, rad);
            uint32_t nf[4][3] = {{a, ab, ca}, {ab, b, bc}, {ca, bc, cc}, {ab, bc, ca}};
            memcpy(f2[n2], nf, sizeof nf);
            n2 += 4;
        }
        memcpy(m.f, f2, n2 * sizeof *f2);
        m.nf = n2;
    }
    free(f2);
    free(cache);
    return m;
}

/* Rays from inside a closed mesh through its vertices and points on its
 * edges (where neighbouring triangles meet): counts those that escape. */
static uint32_t closed_mesh_escapes(const struct scene *s, const struct mesh *m,
                                    const float inside[3], const struct tracer_desc *desc,
                                    uint32_t *nrays)
{
    uint32_t cap = m->nv + 3 * m->nf * 3;
    struct ray *rays = calloc(cap, sizeof *rays);
    cr_assert_not_null(rays);
    uint32_t n = 0;
    for (uint32_t i = 0; i < m->nv; i++) {
        float d[3];
        for (int k = 0; k < 3; k++)
            d[k] = m->v[i][k] - inside[k];
        rays[n++] = fixture_ray(inside, d, 0, INFINITY, RAY_PRIMARY);
    }
    static const float fr[3] = {0.5f, 0.25f, 0.8125f};
    for (uint32_t i = 0; i < m->nf; i++)
        for (int e = 0; e < 3; e++) {
            const float *a = m->v[m->f[i][e]], *b = m->v[m->f[i][(e + 1) % 3]];
            for (int j = 0; j < 3; j++) {
                float d[3];
                for (int k = 0; k < 3; k++)
                    d[k] = (a[k] + fr[j] * (b[k] - a[k])) - inside[k];
                rays[n++] = fixture_ray(inside, d, 0, INFINITY, RAY_PRIMARY);
            }
        }
    struct hit *h = calloc(n, sizeof *h);
    cr_assert_not_null(h);
    fixture_trace(&grid_tracer, s, desc, rays, h, n, 2);
    uint32_t escapes = 0;
    for (uint32_t i = 0; i < n; i++)
        escapes += h[i].prim == HIT_NONE;
    *nrays = n;
    free(h);
    free(rays);
    return escapes;
}

static void watertight_case(const char *name, const float c[3], float rad)
{
    struct mesh m = sphere_mesh(c, rad, 3);
    struct scene *s = fixture_scene_begin(name);
    for (uint32_t i = 0; i < m.nf; i++)
        fixture_tri(s, m.v[m.f[i][0]], m.v[m.f[i][1]], m.v[m.f[i][2]]);
    fixture_scene_end(s);
    const float offs[3][3] = {{0, 0, 0}, {0.11f, -0.07f, 0.05f}, {-0.31f, 0.22f, -0.4f}};
    uint32_t mt_total = 0, wt_total = 0, rays_total = 0;
    for (int oi = 0; oi < 3; oi++) {
        float inside[3];
        for (int k = 0; k < 3; k++)
            inside[k] = c[k] + rad * offs[oi][k];
        const float lambdas[2] = {0.0f, 30.0f};
        for (int li = 0; li < 2; li++) {
            struct tracer_desc mt = {.grid_lambda = lambdas[li]};
            struct tracer_desc wt = {.grid_lambda = lambdas[li], .watertight = true};
            uint32_t n, n2;
            uint32_t e_mt = closed_mesh_escapes(s, &m, inside, &mt, &n);
            uint32_t e_wt = closed_mesh_escapes(s, &m, inside, &wt, &n2);
            cr_log_info("%s, from inside point %d, lambda %g: %u rays through vertices and "
                        "edges; Moller-Trumbore lets %u escape, watertight %u",
                        name, oi, (double)lambdas[li], n, e_mt, e_wt);
            mt_total += e_mt;
            wt_total += e_wt;
            rays_total += n;
            cr_expect_eq(e_wt, 0, "%s: %u of %u rays escape the closed mesh in watertight mode "
                         "(inside point %d, lambda %g)", name, e_wt, n2, oi,
                         (double)lambdas[li]);
        }
    }
    /* Reported, not asserted: what the paper's float test gives. */
    printf("test_grid: %s (%u triangles): %u rays from inside through shared vertices and "
           "edges; escapes: Moller-Trumbore %u, watertight %u\n",
           name, m.nf, rays_total, mt_total, wt_total);
    cr_assert_eq(wt_total, 0);
    free(m.v);
    free(m.f);
    scene_free(s);
}

Test(grid_trace, watertight_closed_mesh)
{
    const float c[3] = {0.2f, -0.1f, 0.3f};
    watertight_case("sphere", c, 1.0f);
}

Test(grid_trace, watertight_closed_mesh_far_from_origin)
{
    const float c[3] = {1e4f + 0.37f, 1e4f - 0.21f, 1e4f + 0.13f};
    watertight_case("sphere at +1e4", c, 1.0f);
}

/* A triangle fan in the plane z = 0: rays from above through the shared
 * centre vertex and through every shared edge hit it in watertight mode. */
Test(grid_trace, watertight_fan)
{
    struct scene *s = fixture_scene_begin("fan");
    enum { K = 17 };
    float centre[3] = {0.1f, -0.2f, 0}, rim[K][3];
    for (int i = 0; i < K; i++) {
        double a = 2.0 * M_PI * i / K;
        rim[i][0] = centre[0] + (float)cos(a);
        rim[i][1] = centre[1] + (float)sin(a);
        rim[i][2] = (float)(0.05 * sin(3 * a)); /* not quite flat */
    }
    for (int i = 0; i < K; i++)
        fixture_tri(s, centre, rim[i], rim[(i + 1) % K]);
    fixture_scene_end(s);
    enum { PER = 40 };
    struct ray rays[K * PER + 8];
    uint32_t n = 0;
    struct rng r = {31};
    for (int i = 0; i < K; i++)
        for (int j = 0; j < PER; j++) {
            /* a point on the shared edge centre-rim[i], from above, slanted */
            float f = (float)(j + 1) / (PER + 1), p[3], o[3], d[3];
            for (int k = 0; k < 3; k++)
                p[k] = centre[k] + f * (rim[i][k] - centre[k]);
            o[0] = p[0] + rng_uniform(&r, -1, 1);
            o[1] = p[1] + rng_uniform(&r, -1, 1);
            o[2] = 2.0f;
            for (int k = 0; k < 3; k++)
                d[k] = p[k] - o[k];
            rays[n++] = fixture_ray(o, d, 0, INFINITY, RAY_PRIMARY);
        }
    for (int j = 0; j < 8; j++) {
        float o[3] = {centre[0] + rng_uniform(&r, -1, 1), centre[1] + rng_uniform(&r, -1, 1), -3};
        float d[3] = {centre[0] - o[0], centre[1] - o[1], centre[2] - o[2]};
        rays[n++] = fixture_ray(o, d, 0, INFINITY, RAY_PRIMARY);
    }
    struct hit h[K * PER + 8];
    const float lambdas[3] = {0.0f, 50.0f, 500.0f};
    uint32_t mt_miss = 0, wt_miss = 0;
    for (int li = 0; li < 3; li++) {
        struct tracer_desc mt = {.grid_lambda = lambdas[li]};
        struct tracer_desc wt = {.grid_lambda = lambdas[li], .watertight = true};
        fixture_trace(&grid_tracer, s, &mt, rays, h, n, 1);
        for (uint32_t i = 0; i < n; i++)
            mt_miss += h[i].prim == HIT_NONE;
        fixture_trace(&grid_tracer, s, &wt, rays, h, n, 1);
        for (uint32_t i = 0; i < n; i++) {
            wt_miss += h[i].prim == HIT_NONE;
            if (h[i].prim == HIT_NONE)
                cr_log_error("watertight, lambda %g: ray %u through a shared edge or vertex "
                             "slips through: org (%.9g %.9g %.9g) dir (%.9g %.9g %.9g)",
                             (double)lambdas[li], i, (double)rays[i].org[0],
                             (double)rays[i].org[1], (double)rays[i].org[2],
                             (double)rays[i].dir[0], (double)rays[i].dir[1],
                             (double)rays[i].dir[2]);
        }
    }
    printf("test_grid: fan (%d triangles): %u rays through shared edges and the centre; "
           "misses: Moller-Trumbore %u, watertight %u\n",
           K, 3 * n, mt_miss, wt_miss);
    cr_assert_eq(wt_miss, 0, "watertight: %u rays slip through the fan", wt_miss);
    scene_free(s);
}

/* NaN and Inf in origins and directions: a miss, no crash, no hang. */
static void nan_inf_case(bool nan_origins)
{
    struct scene *s = fixture_scene_begin("cube for NaN");
    float lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
    fixture_box(s, lo, hi);
    /* a second box so the grid has empty cells around the first */
    float lo2[3] = {3, 3, 3}, hi2[3] = {4, 4, 4};
    fixture_box(s, lo2, hi2);
    fixture_scene_end(s);
    const float nan = NAN, inf = INFINITY;
    const float inf_o[][3] = {{inf, 0, 0},     {-inf, 0, 0}, {0, 0, inf},
                              {inf, inf, inf}, {-inf, 2, 2}, {0, -inf, 0.5f}};
    const float nan_o[][3] = {{nan, 0, 0},  {0, nan, 0},      {0, 0, nan},
                              {2, 2, nan},  {nan, nan, nan}, {nan, 0.5f, inf}};
    const float bad_d[][3] = {{nan, 0, 1},     {nan, nan, nan}, {inf, 0, 0},      {-inf, 0, 0},
                              {inf, inf, inf}, {0, 0, 0},       {-0.0f, 0, -0.0f}, {1, nan, 0},
                              {inf, 1, 0.5f},  {0, -inf, 0}};
    const float good_o[][3] = {{0.1f, 0.2f, -0.3f}, {2.5f, 2.5f, 2.5f}, {-5, 0.1f, 0.2f}};
    const float good_d[][3] = {{0.3f, 0.2f, 1}, {-1, -1, -1}, {1, 0, 0}};
    const float(*bad_o)[3] = nan_origins ? nan_o : inf_o;
    enum { NO = 6, ND = sizeof bad_d / sizeof bad_d[0], NG = 3 };
    struct ray rays[2 * (NO * NG + ND * NG + NO * ND)];
    uint32_t n = 0;
    for (int kind = 0; kind < 2; kind++) {
        enum ray_kind k = kind ? RAY_SHADOW : RAY_PRIMARY;
        for (int i = 0; i < NO; i++)
            for (int j = 0; j < NG; j++)
                rays[n++] = fixture_ray(bad_o[i], good_d[j], 0, INFINITY, k);
        for (int i = 0; i < ND && !nan_origins; i++)
            for (int j = 0; j < NG; j++)
                rays[n++] = fixture_ray(good_o[j], bad_d[i], 0, INFINITY, k);
        for (int i = 0; i < NO; i++)
            for (int j = 0; j < ND; j++)
                rays[n++] = fixture_ray(bad_o[i], bad_d[j], 0, INFINITY, k);
    }
    const struct tracer_desc descs[] = {{0}, {.grid_lambda = 100}, {.watertight = true}};
    for (size_t di = 0; di < sizeof descs / sizeof descs[0]; di++) {
        struct hit h[sizeof rays / sizeof rays[0]];
        fixture_trace(&grid_tracer, s, &descs[di], rays, h, n, 1);
        int bad = 0;
        for (uint32_t i = 0; i < n; i++)
            if (h[i].prim != HIT_NONE) {
                cr_log_error("config %zu: ray %u org (%g %g %g) dir (%g %g %g) hits prim %u at "
                             "t %g", di, i, (double)rays[i].org[0], (double)rays[i].org[1],
                             (double)rays[i].org[2], (double)rays[i].dir[0],
                             (double)rays[i].dir[1], (double)rays[i].dir[2], h[i].prim,
                             (double)h[i].t);
                bad++;
            }
        cr_assert_eq(bad, 0, "config %zu: %d rays with NaN or Inf hit something", di, bad);
    }
    scene_free(s);
}

/* Inf origins; NaN, Inf and zero directions. */
Test(grid_trace, nan_and_inf_rays_miss)
{
    hang_guard(HANG_NAN_S);
    nan_inf_case(false);
}

/* NaN origins. */
Test(grid_trace, nan_origin_rays_miss)
{
    hang_guard(HANG_NAN_S);
    nan_inf_case(true);
}

/* ---- part 3: images ---------------------------------------------------------- */

static struct fixture_image render(const struct tracer_ops *ops, struct tracer *t,
                                   const struct scene *s, unsigned workers, uint32_t tw,
                                   uint32_t th, enum dma_mode dma)
{
    struct render_opts o = {.width = 160, .height = 128, .tile_w = tw, .tile_h = th};
    o.spe.workers = workers;
    o.spe.dma = dma;
    o.shade.max_depth = 5;
    return fixture_render(ops, t, s, &o);
}

static struct tracer *build_grid(const struct scene *s, const struct tracer_desc *d)
{
    struct tracer *t = NULL;
    struct build_stats bs;
    struct err e = {0};
    cr_assert_eq(grid_tracer.build(s, d, &t, &bs, &e), ERR_OK, "%s", e.msg);
    return t;
}

static struct scene *spherebox(void)
{
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load("spherebox:tris=5000", NULL, &s, &e), ERR_OK, "%s", e.msg);
    return s;
}

Test(grid_image, workers_and_tile_shapes_identical)
{
    struct scene *s = spherebox();
    struct tracer_desc d = {0};
    struct tracer *t = build_grid(s, &d);
    struct fixture_image ref = render(&grid_tracer, t, s, 1, 32, 32, DMA_PREFETCH);
    cr_assert_gt(ref.c.rays_reflect, 0, "spherebox must spawn secondary rays");
    const uint32_t shapes[][3] = {{2, 32, 32}, {1, 8, 8}, {2, 8, 8}, {2, 640, 2}, {1, 640, 2}};
    for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; i++) {
        struct fixture_image im = render(&grid_tracer, t, s, shapes[i][0], shapes[i][1],
                                         shapes[i][2], DMA_PREFETCH);
        cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0,
                     "%u workers, %ux%u tiles: the image differs from 1 worker, 32x32",
                     shapes[i][0], shapes[i][1], shapes[i][2]);
        cr_assert_eq(im.c.rays, ref.c.rays, "%u workers, %ux%u tiles: %llu rays, not %llu",
                     shapes[i][0], shapes[i][1], shapes[i][2], (unsigned long long)im.c.rays,
                     (unsigned long long)ref.c.rays);
        free(im.px);
    }
    /* and the same image as Embree's, up to the pixels whose rays disagree */
    struct tracer *te = NULL;
    struct build_stats bs;
    struct err e = {0};
    cr_assert_eq(embree_tracer.build(s, &d, &te, &bs, &e), ERR_OK, "%s", e.msg);
    struct fixture_image em = render(&embree_tracer, te, s, 2, 32, 32, DMA_PREFETCH);
    uint32_t differ = 0, npx = 160 * 128;
    for (uint32_t i = 0; i < npx; i++)
        for (int k = 0; k < 3; k++)
            if (fabsf(em.px[4 * i + k] - ref.px[4 * i + k]) > 1.0f / 64) {
                differ++;
                break;
            }
    cr_log_info("grid vs embree: %u of %u pixels differ by more than 1/64", differ, npx);
    cr_assert_leq(differ, npx / 100, "grid and Embree images differ in %u of %u pixels", differ,
                  npx);
    embree_tracer.destroy(te);
    free(em.px);
    free(ref.px);
    grid_tracer.destroy(t);
    scene_free(s);
}

Test(grid_image, switches_keep_the_image)
{
    struct scene *s = spherebox();
    struct tracer_desc d0 = {0};
    struct tracer *t0 = build_grid(s, &d0);
    struct fixture_image ref = render(&grid_tracer, t0, s, 2, 32, 32, DMA_PREFETCH);
    cr_assert_gt(ref.c.microcache_hits, 0, "the micro-cache must hit on spherebox");
    cr_assert_gt(ref.c.direct_secondary_hits, 0, "secondary rays must start in loaded cells");
    cr_assert_gt(ref.c.packet_tests, 0);

    struct tracer_desc dm = {.no_microcache = true};
    struct tracer *tm = build_grid(s, &dm);
    struct fixture_image im = render(&grid_tracer, tm, s, 2, 32, 32, DMA_PREFETCH);
    cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0, "no_microcache changes the image");
    cr_assert_eq(im.c.microcache_hits, 0, "no_microcache: %llu micro-cache hits",
                 (unsigned long long)im.c.microcache_hits);
    cr_assert_gt(im.c.atomic_loads, ref.c.atomic_loads,
                 "without the micro-cache every found cell needs its own line load");
    cr_assert_eq(im.c.rays, ref.c.rays);
    free(im.px);
    grid_tracer.destroy(tm);

    struct tracer_desc du = {.no_unroll = true};
    struct tracer *tu = build_grid(s, &du);
    im = render(&grid_tracer, tu, s, 2, 32, 32, DMA_PREFETCH);
    cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0, "no_unroll changes the image");
    cr_assert_eq(im.c.packet_tests, ref.c.packet_tests, "no_unroll: %llu packet tests, not %llu",
                 (unsigned long long)im.c.packet_tests, (unsigned long long)ref.c.packet_tests);
    cr_assert_eq(im.c.tri_tests, ref.c.tri_tests);
    free(im.px);
    grid_tracer.destroy(tu);

    struct tracer_desc ds = {.no_direct_secondary = true};
    struct tracer *ts = build_grid(s, &ds);
    im = render(&grid_tracer, ts, s, 2, 32, 32, DMA_PREFETCH);
    cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0, "no_direct_secondary changes the image");
    cr_assert_eq(im.c.direct_secondary_hits, 0, "no_direct_secondary: %llu direct hits",
                 (unsigned long long)im.c.direct_secondary_hits);
    cr_assert_eq(im.c.rays, ref.c.rays);
    free(im.px);
    grid_tracer.destroy(ts);

    struct tracer_desc db = {.block_skip = true};
    struct tracer *tb = build_grid(s, &db);
    im = render(&grid_tracer, tb, s, 2, 32, 32, DMA_PREFETCH);
    cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0, "block_skip changes the image");
    cr_assert_eq(ref.c.block_jumps, 0, "block skipping is off by default: %llu block jumps",
                 (unsigned long long)ref.c.block_jumps);
    cr_assert_leq(im.c.cells_stepped, ref.c.cells_stepped,
                  "with block skipping the walks step at most the cells they did without");
    cr_assert_eq(im.c.rays, ref.c.rays);
    free(im.px);
    grid_tracer.destroy(tb);

    struct tracer_desc dw = {.no_walk_on = true};
    struct tracer *tw = build_grid(s, &dw);
    struct fixture_image nowalk = render(&grid_tracer, tw, s, 2, 32, 32, DMA_PREFETCH);
    cr_assert_eq(memcmp(nowalk.px, ref.px, ref.bytes), 0, "no_walk_on changes the image");
    fixture_expect_walk_on_only(&ref.c, &nowalk.c);
    grid_tracer.destroy(tw);

    /* Without walk-on on both sides, so that the iterations' line loads compare. */
    struct tracer_desc dc = {.no_cell_boxes = true, .no_walk_on = true};
    struct tracer *tc = build_grid(s, &dc);
    im = render(&grid_tracer, tc, s, 2, 32, 32, DMA_PREFETCH);
    cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0, "no_cell_boxes changes the image");
    cr_assert_gt(ref.c.box_culls, 0, "cell boxes are on by default and must cull on spherebox");
    cr_assert_eq(im.c.box_tests + im.c.box_culls, 0);
    /* A culled visit loads and tests no triangles; the walks and line loads stay. */
    cr_assert_lt(nowalk.c.packet_tests, im.c.packet_tests);
    cr_assert_lt(nowalk.c.dma_gets, im.c.dma_gets);
    cr_assert_eq(nowalk.c.cells_visited + nowalk.c.box_culls, im.c.cells_visited,
                 "%llu visits and %llu culls with boxes, %llu visits without",
                 (unsigned long long)nowalk.c.cells_visited,
                 (unsigned long long)nowalk.c.box_culls, (unsigned long long)im.c.cells_visited);
    cr_assert_eq(im.c.cells_stepped, nowalk.c.cells_stepped);
    cr_assert_eq(im.c.atomic_loads, nowalk.c.atomic_loads);
    cr_assert_eq(im.c.rays, ref.c.rays);
    free(im.px);
    free(nowalk.px);
    grid_tracer.destroy(tc);

    struct tracer_desc dall = {.no_microcache = true, .no_unroll = true,
                               .no_direct_secondary = true, .block_skip = true,
                               .no_cell_boxes = true, .no_walk_on = true};
    struct tracer *ta = build_grid(s, &dall);
    im = render(&grid_tracer, ta, s, 1, 8, 8, DMA_PREFETCH);
    cr_assert_eq(memcmp(im.px, ref.px, ref.bytes), 0, "all switches off changes the image");
    free(im.px);
    grid_tracer.destroy(ta);

    free(ref.px);
    grid_tracer.destroy(t0);
    scene_free(s);
}

Test(grid_image, dma_checking_mode_same_image)
{
    struct scene *s = spherebox();
    struct tracer_desc d = {0};
    struct tracer *t = build_grid(s, &d);
    struct fixture_image ref = render(&grid_tracer, t, s, 2, 32, 32, DMA_PREFETCH);
    struct fixture_image chk = render(&grid_tracer, t, s, 2, 32, 32, DMA_CHECKING);
    cr_assert_eq(memcmp(chk.px, ref.px, ref.bytes), 0, "DMA checking mode changes the image");
    cr_assert_eq(chk.c.rays, ref.c.rays);
    struct fixture_image eager = render(&grid_tracer, t, s, 1, 640, 2, DMA_EAGER);
    cr_assert_eq(memcmp(eager.px, ref.px, ref.bytes), 0, "eager DMA changes the image");
    free(eager.px);
    free(chk.px);
    free(ref.px);
    grid_tracer.destroy(t);
    scene_free(s);
}

Test(grid_image, tile_too_big_for_local_store)
{
    struct scene *s = spherebox();
    struct tracer_desc d = {0};
    struct tracer *t = build_grid(s, &d);
    struct render_opts o = {.width = 160, .height = 128, .tile_w = 64, .tile_h = 64};
    o.spe.workers = 2;
    o.shade.max_depth = 5;
    struct render_result r;
    struct err e = {0};
    enum err_status st = frame_render(&grid_tracer, t, s, &o, &r, &e);
    cr_assert_neq(st, ERR_OK, "a 64x64 tile cannot fit in the local store");
    cr_assert_not_null(strstr(e.msg, "64x64"), "the error must name the tile: '%s'", e.msg);
    cr_log_info("64x64 tile: %s", e.msg);
    /* the tracer is still usable */
    o.tile_w = o.tile_h = 32;
    cr_assert_eq(frame_render(&grid_tracer, t, s, &o, &r, &e), ERR_OK, "%s", e.msg);
    render_result_free(&r);
    grid_tracer.destroy(t);
    scene_free(s);
}

/* Two grids are the same structure: cells (count, box, first packet), the
 * packets byte for byte, and the bit arrays. */
static void expect_same_grid(const struct grid *a, const struct grid *b, const char *what)
{
    cr_assert_eq(a->p.ncells, b->p.ncells, "%s: cells", what);
    cr_assert_eq(a->npackets, b->npackets, "%s: packets", what);
    cr_assert_eq(a->refs, b->refs, "%s: references", what);
    cr_assert(!memcmp(a->packets, b->packets, a->npackets * sizeof *a->packets),
              "%s: packets differ", what);
    cr_assert(!memcmp(a->bits, b->bits, a->p.bits_bytes), "%s: bits differ", what);
    cr_assert(!memcmp(a->bbits, b->bbits, a->p.bbits_bytes), "%s: block bits differ", what);
    for (uint32_t c = 0; c < a->p.ncells; c++) {
        const struct grid_cell *x = &a->cells[c], *y = &b->cells[c];
        cr_assert_eq(x->ntris, y->ntris, "%s: cell %u holds %u and %u", what, c, x->ntris,
                     y->ntris);
        cr_assert_eq(x->box, y->box, "%s: cell %u's box", what, c);
        if (x->ntris)
            cr_assert_eq((const struct grid_packet *)ea_host_ptr(x->packets) - a->packets,
                         (const struct grid_packet *)ea_host_ptr(y->packets) - b->packets,
                         "%s: cell %u's first packet", what, c);
    }
}

/* --build-threads changes how fast the grid is built, never what is built:
 * 2, 3 and 7 threads give the grid one thread gives, byte for byte, with
 * each triangle test (the threads split the triangles, and their parts are
 * combined in thread order). */
Test(grid, builds_are_the_same_for_any_thread_count, .timeout = 120)
{
    struct err e = {0};
    struct scene *s = NULL;
    cr_assert_eq(scene_load("forest:tris=60000", NULL, &s, &e), ERR_OK, "%s", e.msg);
    for (int wt = 0; wt < 2; wt++) {
        struct tracer_desc d1 = {.build_threads = 1, .watertight = wt};
        struct grid one;
        cr_assert_eq(grid_build(s, &d1, &one, NULL, &e), ERR_OK, "%s", e.msg);
        static const unsigned threads[] = {2, 3, 7};
        for (size_t k = 0; k < sizeof threads / sizeof threads[0]; k++) {
            struct tracer_desc dk = {.build_threads = threads[k], .watertight = wt};
            struct grid many;
            cr_assert_eq(grid_build(s, &dk, &many, NULL, &e), ERR_OK, "%s", e.msg);
            char what[64];
            snprintf(what, sizeof what, "%u threads%s", threads[k], wt ? ", watertight" : "");
            expect_same_grid(&one, &many, what);
            grid_free(&many);
        }
        grid_free(&one);
    }
    scene_free(s);
}

/* A scene large enough that the cube-root rule asks for more cells than
 * the paper's local-store bit array holds (lambda 4 x 400 000 triangles =
 * 1.6 M against 800 000): the resolution shrinks to the limit and not
 * far under it (choose_resolution shrinks by 1 % steps), while at lambda
 * 0.5 the same scene stays under the limit (the paper's §3.8: large scenes
 * meet the bit array's limit). */
Test(grid, a_large_scene_meets_the_cell_limit, .timeout = 120)
{
    struct err e = {0};
    struct scene *s = NULL;
    cr_assert_eq(scene_load("spherebox:tris=400000", NULL, &s, &e), ERR_OK, "%s", e.msg);
    struct tracer_desc d = {0}, small = {.grid_lambda = 0.5f};
    struct grid g, ample;
    cr_assert_eq(grid_build(s, &d, &g, NULL, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(grid_build(s, &small, &ample, NULL, &e), ERR_OK, "%s", e.msg);
    cr_log_info("400 000 triangles: grid %dx%dx%d = %u cells (limit %u), %.2f refs a triangle, "
                "at most %u in a cell; at lambda 0.5: %u cells, at most %u",
                g.p.res[0], g.p.res[1], g.p.res[2], g.p.ncells, GRID_DEFAULT_MAX_CELLS,
                (double)g.refs / s->ntris, g.max_tris, ample.p.ncells, ample.max_tris);
    cr_assert_leq(g.p.ncells, GRID_DEFAULT_MAX_CELLS, "the limit holds");
    cr_assert_geq(g.p.ncells, (uint32_t)(0.9 * GRID_DEFAULT_MAX_CELLS),
                  "the resolution shrinks only as far as the limit needs: %u cells",
                  g.p.ncells);
    cr_assert_lt(ample.p.ncells, GRID_DEFAULT_MAX_CELLS, "lambda 0.5 stays under the limit");
    grid_free(&g);
    grid_free(&ample);
    scene_free(s);
}

/* The insertion's shortcuts (a one-row span decided by the bounds, the
 * plane test before the full one) drop no cell the full separating-axis
 * test keeps: on random triangles, slivers, needles and triangles far from
 * the origin, every cell of the padded bounds that grid_tri_box_overlap
 * accepts is in grid_tri_cells' list, and the list holds nothing outside
 * the bounds. */
Test(grid, insertion_keeps_every_cell_the_full_test_keeps, .timeout = 60)
{
    struct rng r = {1234};
    uint32_t got[4096];
    unsigned extra = 0, kept = 0;
    for (int k = 0; k < 40000; k++) {
        const double far = k % 4 == 0 ? 0.0 : k % 4 == 1 ? 1e2 : k % 4 == 2 ? 1e4 : 1e6;
        struct grid_space g;
        const float cell = (float)(far ? far * 1e-4 : 0.1); /* >= 16 float steps there */
        for (int a = 0; a < 3; a++) {
            g.lo[a] = (float)far - 8 * cell;
            g.cs[a] = cell;
            g.inv[a] = 1.0f / cell;
            g.res[a] = 16;
            g.pad[a] = fmaxf(1e-3f * cell, 2 * (float)far * FLT_EPSILON);
        }
        float v[3][3];
        const int shape = (int)rng_below(&r, 3); /* ordinary, sliver, needle */
        for (int a = 0; a < 3; a++) {
            v[0][a] = (float)far + rng_uniform(&r, -3, 3) * cell;
            float d1 = rng_uniform(&r, -2, 2) * cell, d2 = rng_uniform(&r, -2, 2) * cell;
            v[1][a] = v[0][a] + d1;
            v[2][a] = v[0][a] + (shape == 0 ? d2 : shape == 1 ? 0.5f * d1 + 1e-4f * d2 : 1e-3f * d2);
        }
        uint32_t m = grid_tri_cells((const float(*)[3])v, &g, got, 4096);
        cr_assert_leq(m, 4096);
        int32_t c0[3], c1[3];
        float half[3];
        for (int a = 0; a < 3; a++) {
            float lo = fminf(v[0][a], fminf(v[1][a], v[2][a])) - g.pad[a];
            float hi = fmaxf(v[0][a], fmaxf(v[1][a], v[2][a])) + g.pad[a];
            c0[a] = (int32_t)floorf((lo - g.lo[a]) * g.inv[a]);
            c1[a] = (int32_t)floorf((hi - g.lo[a]) * g.inv[a]);
            c0[a] = c0[a] < 0 ? 0 : c0[a] > 15 ? 15 : c0[a];
            c1[a] = c1[a] < 0 ? 0 : c1[a] > 15 ? 15 : c1[a];
            half[a] = 0.5f * g.cs[a] + g.pad[a];
        }
        for (uint32_t i = 0; i < m; i++) {
            int32_t x = (int32_t)(got[i] % 16), y = (int32_t)(got[i] / 16 % 16),
                    z = (int32_t)(got[i] / 256);
            cr_assert(x >= c0[0] && x <= c1[0] && y >= c0[1] && y <= c1[1] && z >= c0[2] &&
                          z <= c1[2],
                      "triangle %d: cell %u is outside its padded bounds", k, got[i]);
        }
        bool several = (c1[0] > c0[0]) + (c1[1] > c0[1]) + (c1[2] > c0[2]) > 0;
        unsigned full = 0;
        for (int32_t z = c0[2]; z <= c1[2]; z++)
            for (int32_t y = c0[1]; y <= c1[1]; y++)
                for (int32_t x = c0[0]; x <= c1[0]; x++) {
                    float centre[3] = {g.lo[0] + ((float)x + 0.5f) * g.cs[0],
                                       g.lo[1] + ((float)y + 0.5f) * g.cs[1],
                                       g.lo[2] + ((float)z + 0.5f) * g.cs[2]};
                    if (several && !grid_tri_box_overlap(centre, half, (const float(*)[3])v))
                        continue;
                    full++;
                    uint32_t want = (uint32_t)(x + 16 * (y + 16 * z));
                    bool found = false;
                    for (uint32_t i = 0; i < m && !found; i++)
                        found = got[i] == want;
                    cr_assert(found, "triangle %d (shape %d, %g from the origin): the full test "
                              "keeps cell (%d, %d, %d), the insertion drops it",
                              k, shape, far, x, y, z);
                }
        kept += full;
        extra += m - full;
    }
    cr_log_info("insertion: %u cells the full test keeps, %u more kept by a one-row span", kept,
                extra);
}
