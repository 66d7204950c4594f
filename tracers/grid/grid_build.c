/* Host-side ("PPU") build of the uniform grid (paper §3.1).
 *
 * Resolution by the cube-root rule: cells ~ lambda * N, each axis in
 * proportion to the box's extent, capped so the one-bit-per-cell array fits
 * the workers' local store (§3.8: ~800 000 cells). Triangles go into every
 * cell their slightly padded box touches that their plane actually crosses
 * (a separating-axis triangle/box test, Akenine-Möller 2001), so a triangle
 * on a cell wall is in both cells and no cell holds triangles that miss it.
 * Each cell's triangles become packets of four (§3.6). */
#include <float.h>
#include <stdatomic.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cell/clock.h"
#include "scenes/scene.h"
#include "scenes/vec3.h"
#include "tracers/grid/grid.h"
#include "cell/host_alloc.h"
#include "tracers/build_threads.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"

/* Boxes are padded (grid_cell_pad: GRID_CELL_PAD of a cell, at least
 * grid_pad_floor) so that rounding in the DDA (entry cell, accumulated
 * boundary distances) never misses a triangle. */

/* The grid box is padded by this fraction of the scene's largest extent. */
#define BOX_PAD 1e-5
/* No axis of the grid box is thinner than this fraction of the largest. */
#define THIN 1e-3

/* The insertion works in chunks of this many triangles, which threads
 * take in turn: a faster core does more of them (equal halves waited for
 * the slower one). */
#define INSERT_CHUNK 8192u

/* One chunk of the insertion: the (cell, triangle) pairs of its
 * triangles, in triangle order. */
struct ref {
    uint32_t cell, tri;
};

struct part {
    struct ref *r;
    size_t n, cap;
    bool failed; /* out of memory */
};

static bool part_push(struct part *p, uint32_t cell, uint32_t tri)
{
    if (p->n == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 1u << 12;
        struct ref *r = realloc(p->r, cap * sizeof *r);
        if (!r)
            return false;
        p->r = r;
        p->cap = cap;
    }
    p->r[p->n++] = (struct ref){cell, tri};
    return true;
}

/* min and max of three floats, inline (libm's fminf and fmaxf are calls
 * under this build's flags, 10 % of a build). A NaN, which only an
 * overflow could make, compares false below: the triangle is kept. */
static inline float min3f(float a, float b, float c)
{
    float m = b < a ? b : a;
    return c < m ? c : m;
}

static inline float max3f(float a, float b, float c)
{
    float m = b > a ? b : a;
    return c > m ? c : m;
}

/* Separating-axis test of a triangle against a box given by its centre and
 * half size (Akenine-Möller, "Fast 3D triangle-box overlap testing", 2001):
 * the box's three face normals, the triangle's normal and the nine edge
 * cross products. */
int grid_tri_box_overlap(const float *centre_p, const float *half_p, const float (*tv)[3])
{
    vec3 centre = v3_load(centre_p);
    vec3 v[3];
    for (int i = 0; i < 3; i++)
        v[i] = v3_sub(v3_load(tv[i]), centre);
    float h[3] = {half_p[0], half_p[1], half_p[2]};
    /* Box face normals: the triangle's extent against the box's. */
    for (int a = 0; a < 3; a++) {
        float p0 = v3_get(v[0], a), p1 = v3_get(v[1], a), p2 = v3_get(v[2], a);
        if (min3f(p0, p1, p2) > h[a] || max3f(p0, p1, p2) < -h[a])
            return 0;
    }
    vec3 e[3] = {v3_sub(v[1], v[0]), v3_sub(v[2], v[1]), v3_sub(v[0], v[2])};
    /* The triangle's plane. */
    vec3 n = v3_cross(e[0], e[1]);
    float r = h[0] * fabsf(n.x) + h[1] * fabsf(n.y) + h[2] * fabsf(n.z);
    float d = v3_dot(n, v[0]);
    if (d > r || d < -r)
        return 0;
    /* Edges crossed with the box axes. */
    for (int i = 0; i < 3; i++) {
        for (int a = 0; a < 3; a++) {
            vec3 axis = a == 0 ? v3(0, -e[i].z, e[i].y)
                        : a == 1 ? v3(e[i].z, 0, -e[i].x)
                                 : v3(-e[i].y, e[i].x, 0);
            float p0 = v3_dot(axis, v[0]), p1 = v3_dot(axis, v[1]), p2 = v3_dot(axis, v[2]);
            float rad = h[0] * fabsf(axis.x) + h[1] * fabsf(axis.y) + h[2] * fabsf(axis.z);
            if (min3f(p0, p1, p2) > rad || max3f(p0, p1, p2) < -rad)
                return 0;
        }
    }
    return 1;
}

/* min and max of numbers that are never NaN, without libm's calls. */
static inline double min_d(double a, double b) { return b < a ? b : a; }
static inline double max_d(double a, double b) { return b > a ? b : a; }

uint32_t grid_tri_cells(const float (*v)[3], const struct grid_space *g, uint32_t *out,
                        uint32_t cap)
{
    int32_t c0[3], c1[3];
    bool clamped = false;
    for (int a = 0; a < 3; a++) {
        float tlo = min3f(v[0][a], v[1][a], v[2][a]) - g->pad[a];
        float thi = max3f(v[0][a], v[1][a], v[2][a]) + g->pad[a];
        int32_t i0 = (int32_t)floorf((tlo - g->lo[a]) * g->inv[a]);
        int32_t i1 = (int32_t)floorf((thi - g->lo[a]) * g->inv[a]);
        c0[a] = i0 < 0 ? 0 : i0 >= g->res[a] ? g->res[a] - 1 : i0;
        c1[a] = i1 < 0 ? 0 : i1 >= g->res[a] ? g->res[a] - 1 : i1;
        clamped |= c0[a] != i0 || c1[a] != i1;
    }
    /* The padded bounds decide when they span more than one cell along one
     * axis at most: the triangle's extent along that axis is an interval
     * (it is convex), so it reaches every cell of the row, and it lies
     * within the row's one cell along the others; unless they reach out of
     * the grid (a sub-grid's triangles do), where that cell is the clamp's. */
    int spans = (c1[0] > c0[0]) + (c1[1] > c0[1]) + (c1[2] > c0[2]);
    bool test = spans > 1 || (spans == 1 && clamped);
    float half[3];
    for (int a = 0; a < 3; a++)
        half[a] = 0.5f * g->cs[a] + g->pad[a];
    /* Before the full test, the cells clearly off the triangle's plane go,
     * by their centre's distance from it (in double): a cell stays unless
     * that exceeds its half-extent along the normal by a margin above the
     * full test's float rounding, which grows with the coordinates'
     * magnitude (v - centre rounds there) and, for a sliver, with the
     * edges' lengths (its float normal is mostly rounding). So the full
     * test still decides every cell it would keep (tests/test_grid.c). */
    double nrm[3] = {0, 0, 0}, reach = 0, slack = 0;
    if (test) {
        double e1[3], e2[3], ext = 0, mag = 0, l1 = 0, l2 = 0;
        for (int a = 0; a < 3; a++) {
            e1[a] = (double)v[1][a] - (double)v[0][a];
            e2[a] = (double)v[2][a] - (double)v[0][a];
            l1 += e1[a] * e1[a];
            l2 += e2[a] * e2[a];
            ext += (double)(max3f(v[0][a], v[1][a], v[2][a]) - min3f(v[0][a], v[1][a], v[2][a])) +
                   2.0 * (double)half[a];
            mag = max_d(mag, max_d(fabs((double)v[0][a]),
                                   max_d(fabs((double)v[1][a]), fabs((double)v[2][a]))));
        }
        nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
        nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
        nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
        double nabs = fabs(nrm[0]) + fabs(nrm[1]) + fabs(nrm[2]);
        for (int a = 0; a < 3; a++)
            reach += (double)half[a] * fabs(nrm[a]);
        const double eps = (double)FLT_EPSILON;
        slack = 1e-3 * reach + nabs * (1e-4 * ext + 8.0 * eps * (mag + ext)) +
                8.0 * eps * sqrt(l1 * l2) * ext;
    }
    uint32_t n = 0;
    for (int32_t z = c0[2]; z <= c1[2]; z++)
        for (int32_t y = c0[1]; y <= c1[1]; y++)
            for (int32_t x = c0[0]; x <= c1[0]; x++) {
                float centre[3] = {g->lo[0] + ((float)x + 0.5f) * g->cs[0],
                                   g->lo[1] + ((float)y + 0.5f) * g->cs[1],
                                   g->lo[2] + ((float)z + 0.5f) * g->cs[2]};
                if (test) {
                    double off = 0;
                    for (int a = 0; a < 3; a++)
                        off += nrm[a] * ((double)centre[a] - (double)v[0][a]);
                    if (fabs(off) > reach + slack || !grid_tri_box_overlap(centre, half, v))
                        continue;
                }
                if (n < cap)
                    out[n] = (uint32_t)x +
                             (uint32_t)g->res[0] * ((uint32_t)y + (uint32_t)g->res[1] * (uint32_t)z);
                n++;
            }
    return n;
}

/* Chooses the resolution: k = cbrt(lambda N / V) cells per unit length,
 * shrunk until the cell count fits the limit (returns whether it had to). No axis gets cells narrower
 * than GRID_MIN_CELL_STEPS float steps (step: grid_coord_step): the DDA's cell walls would round onto each other (a small
 * object far from the origin let watertight rays escape through them). */
static bool choose_resolution(vec3 ext, double step, uint32_t ntris, float lambda,
                              uint32_t max_cells, int32_t res[3])
{
    double vol = (double)ext.x * (double)ext.y * (double)ext.z;
    double k = cbrt((double)lambda * (ntris ? ntris : 1) / vol);
    for (int iter = 0; iter < 2000; iter++) {
        uint64_t cells = 1;
        for (int a = 0; a < 3; a++) {
            double r = floor((double)v3_get(ext, a) * k + 0.5);
            r = fmin(r, floor((double)v3_get(ext, a) / (GRID_MIN_CELL_STEPS * step)));
            res[a] = (int32_t)(!(r >= 1) ? 1 : r > GRID_MAX_RES ? GRID_MAX_RES : r);
            cells *= (uint64_t)res[a];
        }
        if (cells <= max_cells)
            return iter > 0; /* shrunk: the limit binds */
        k *= 0.99;
    }
    res[0] = res[1] = res[2] = 1;
    return true;
}

double grid_coord_step(const struct grid_params *p)
{
    float mag = 0;
    for (int a = 0; a < 3; a++)
        mag = fmaxf(mag, fmaxf(fabsf(p->lo[a]), fabsf(p->hi[a])));
    return float_spacing(mag);
}

float grid_pad_floor(const struct grid_params *p)
{
    return (float)(GRID_PAD_STEPS * grid_coord_step(p));
}

void grid_pack(struct grid_packet *p, int k, const struct scene *s, uint32_t t, bool watertight)
{
    const struct scene_tri *tri = &s->tris[t];
    for (int a = 0; a < 3; a++) {
        float v0 = tri->v[0][a], v1 = tri->v[1][a], v2 = tri->v[2][a];
        p->v0[a][k] = v0;
        p->e1[a][k] = watertight ? v1 : v1 - v0;
        p->e2[a][k] = watertight ? v2 : v2 - v0;
    }
    p->prim[k] = t;
}

void grid_pad_lane(struct grid_packet *p, int k, const struct grid_params *gp)
{
    for (int a = 0; a < 3; a++) {
        /* Beyond the grid box; at most FLT_MAX, so that no lane holds an
         * infinity (the box's corner can be near FLT_MAX). */
        float h = gp->hi[a];
        float v = h > 0.25f * FLT_MAX ? FLT_MAX : h + 1.0f + fabsf(h);
        p->v0[a][k] = v;
        p->e1[a][k] = p->e2[a][k] = gp->watertight ? v : 0.0f;
    }
    p->prim[k] = HIT_NONE;
}

/* The coordinates of cell c of a grid of res cells per axis. */
static void cell_xyz(uint32_t c, const int32_t res[3], uint32_t xyz[3])
{
    xyz[0] = c % (uint32_t)res[0];
    xyz[1] = (c / (uint32_t)res[0]) % (uint32_t)res[1];
    xyz[2] = c / ((uint32_t)res[0] * (uint32_t)res[1]);
}


/* Widens [lo, hi] (per axis) to hold the part of triangle v inside the box
 * [clo, chi]. That part lies in the triangle's bounds clamped to the box,
 * and in its plane: along each axis the plane spans, over the clamped
 * bounds of the other two, a range its corners give. For a slanted
 * triangle (terrain, a sphere's patch) that range is much smaller than the
 * bounds; a plane almost parallel to the axis bounds nothing. A triangle
 * that only touches the box adds its bounds clamped to the box. */
static void add_part_in_box(double v[3][3], const double clo[3], const double chi[3],
                            double lo[3], double hi[3])
{
    double b0[3], b1[3];
    for (int a = 0; a < 3; a++) {
        double l = min_d(v[0][a], min_d(v[1][a], v[2][a]));
        double h = max_d(v[0][a], max_d(v[1][a], v[2][a]));
        b0[a] = min_d(max_d(l, clo[a]), chi[a]);
        b1[a] = max_d(min_d(h, chi[a]), clo[a]);
    }
    double e1[3], e2[3];
    for (int a = 0; a < 3; a++) {
        e1[a] = v[1][a] - v[0][a];
        e2[a] = v[2][a] - v[0][a];
    }
    double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                   e1[0] * e2[1] - e1[1] * e2[0]};
    double d = n[0] * v[0][0] + n[1] * v[0][1] + n[2] * v[0][2];
    double big = max_d(fabs(n[0]), max_d(fabs(n[1]), fabs(n[2])));
    for (int a = 0; a < 3; a++) {
        int b = (a + 1) % 3, c = (a + 2) % 3;
        double l = b0[a], h = b1[a];
        if (fabs(n[a]) > 1e-3 * big) {
            /* x_a = (d - n_b x_b - n_c x_c) / n_a over the other axes' ranges */
            double rb = max_d(n[b] * b0[b], n[b] * b1[b]), sb = min_d(n[b] * b0[b], n[b] * b1[b]);
            double rc = max_d(n[c] * b0[c], n[c] * b1[c]), sc = min_d(n[c] * b0[c], n[c] * b1[c]);
            double p = (d - rb - rc) / n[a], q = (d - sb - sc) / n[a];
            l = max_d(l, min_d(p, q));
            h = min_d(h, max_d(p, q));
            if (l > h) { /* rounding, or a touch: keep the clamped bounds */
                l = b0[a];
                h = b1[a];
            }
        }
        lo[a] = min_d(lo[a], l);
        hi[a] = max_d(hi[a], h);
    }
}

uint32_t grid_box_code(const struct grid_packet *p, uint32_t npackets, bool watertight,
                       const float lo[3], const float size[3], float pad_floor)
{
    double blo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, bhi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    /* The cell padded as the uniform grid inserts into it (a sub-grid pads
     * its sub-cells more; what lies beyond this padding ends in the clamp
     * to the cell below, as it would anyway). */
    double clo[3], chi[3];
    for (int a = 0; a < 3; a++) {
        double pad = (double)grid_cell_pad(size[a], pad_floor);
        clo[a] = (double)lo[a] - pad;
        chi[a] = (double)lo[a] + (double)size[a] + pad;
    }
    /* The vertices from the packets (read in order, unlike the scene's). */
    for (uint32_t i = 0; i < npackets; i++)
        for (int k = 0; k < 4; k++) {
            if (p[i].prim[k] == HIT_NONE)
                continue;
            double v[3][3];
            for (int a = 0; a < 3; a++) {
                double v0 = (double)p[i].v0[a][k], e1 = (double)p[i].e1[a][k],
                       e2 = (double)p[i].e2[a][k];
                v[0][a] = v0;
                v[1][a] = watertight ? e1 : v0 + e1;
                v[2][a] = watertight ? e2 : v0 + e2;
            }
            add_part_in_box(v, clo, chi, blo, bhi);
        }
    if (!(blo[0] <= bhi[0]))
        return GRID_BOX_FULL;
    uint32_t code = 0;
    for (int a = 0; a < 3; a++) {
        double l = (double)lo[a], w = (double)size[a];
        double margin = (double)GRID_BOX_MARGIN * w +
                        8.0 * (double)FLT_EPSILON * max_d(fabs(l), fabs(l + w));
        double steps = GRID_BOX_STEPS, top = steps - 1.0;
        /* Clamped to the cell: a triangle that reached it through the
         * insertion padding gets the slab at the face it lies beyond. */
        double fl = min_d(max_d(floor((blo[a] - margin - l) / w * steps), 0.0), top);
        double fh = min_d(max_d(ceil((bhi[a] + margin - l) / w * steps) - 1.0, fl), top);
        code |= ((uint32_t)fl | (uint32_t)fh << 4) << (8 * a);
    }
    return code;
}

/* The grid's box: the scene's bounds padded by BOX_PAD of its largest
 * extent (and a few ulps of its magnitude), each axis at least THIN of the
 * largest extent thick. Worked in double, then checked as float, which is
 * what the DDA computes in: an extent that overflows a float (coordinates
 * of +-3e38 are finite, their difference is not) would make the resolution
 * NaN, the cell count wrap and the build write past its arrays; a cell
 * size below float's normal range would make its reciprocal infinite.
 * Such a scene is refused; the BIH and Embree trace it. */
static enum err_status grid_box(const struct scene *s, struct grid_params *p, struct err *e)
{
    double lo[3], hi[3], big = 0.0, mag = 0.0;
    for (int a = 0; a < 3; a++) {
        lo[a] = s->ntris ? (double)s->bounds_lo[a] : -1.0;
        hi[a] = s->ntris ? (double)s->bounds_hi[a] : 1.0;
        big = max_d(big, hi[a] - lo[a]);
        mag = max_d(mag, max_d(fabs(lo[a]), fabs(hi[a])));
    }
    if (!(big > 0.0))
        big = max_d(1.0, mag);
    /* A flat scene still needs cells of some thickness. */
    const double pad = big * BOX_PAD + 4.0 * (double)FLT_EPSILON * mag, thin = big * THIN;
    for (int a = 0; a < 3; a++) {
        double l = lo[a] - pad, h = hi[a] + pad;
        if (h - l < thin) {
            double mid = 0.5 * (l + h);
            l = mid - 0.5 * thin;
            h = mid + 0.5 * thin;
        }
        p->lo[a] = (float)l;
        p->hi[a] = (float)h;
        const float ext = p->hi[a] - p->lo[a];
        if (!isfinite(p->lo[a]) || !isfinite(p->hi[a]) || !isfinite(ext))
            return err_set(e, ERR_INPUT,
                           "grid: scene '%s' spans %.4g along %c (from %.4g to %.4g), more than "
                           "a float holds (%.4g): the grid's arithmetic would overflow; rescale "
                           "the scene (bih and embree trace it as it is)",
                           s->name, h - l, "xyz"[a], l, h, (double)FLT_MAX);
        if (!(ext / (float)GRID_MAX_RES >= FLT_MIN))
            return err_set(e, ERR_INPUT,
                           "grid: scene '%s' spans only %.4g along %c: its cells would be "
                           "smaller than float's normal range (%.4g); rescale the scene",
                           s->name, (double)ext, "xyz"[a], (double)FLT_MIN);
    }
    return ERR_OK;
}

/* A build's shared state: what the threads read, the chunks, and the
 * next chunk to take. */
struct build_job {
    const struct scene *s;
    struct grid *g;
    bool watertight;
    unsigned nthreads;
    struct grid_space space;
    float pad_floor;
    struct part *chunks;
    uint32_t nchunks;
    _Atomic uint32_t next_chunk;
    uint32_t *next_lane; /* ncells: the next free lane of each cell */
};

/* The cells triangle t of s overlaps, into *cells (grown from buf as
 * needed; NULL on running out of memory); returns their number. A triangle
 * of exactly zero area is in none: it can never be hit (nor is it by
 * Embree), and left in, the watertight test's edge functions on it are
 * rounding noise and report hits. */
static uint32_t triangle_cells(const struct build_job *j, uint64_t t, uint32_t **cells,
                               uint32_t *cap, uint32_t *buf)
{
    const struct scene_tri *tri = &j->s->tris[t];
    vec3 a = v3_load(tri->v[0]), b = v3_load(tri->v[1]), c = v3_load(tri->v[2]);
    vec3 nrm = v3_cross(v3_sub(b, a), v3_sub(c, a));
    if (nrm.x == 0.0f && nrm.y == 0.0f && nrm.z == 0.0f)
        return 0;
    uint32_t m = grid_tri_cells(tri->v, &j->space, *cells, *cap);
    if (m > *cap) { /* a big triangle: room for all its cells */
        uint32_t *more = malloc((size_t)m * sizeof *more);
        if (*cells != buf)
            free(*cells);
        *cells = more;
        *cap = more ? m : 0;
        if (!more)
            return 0;
        grid_tri_cells(tri->v, &j->space, *cells, *cap);
    }
    return m;
}

/* The insertion on one thread: chunks taken in turn until none is left. */
static void insert_range(void *arg, unsigned k, unsigned n)
{
    (void)k, (void)n;
    struct build_job *j = arg;
    uint32_t buf[256], *cells = buf, cap = 256;
    uint32_t c;
    while (build_take(&j->next_chunk, j->nchunks, &c)) {
        struct part *p = &j->chunks[c];
        uint64_t lo = (uint64_t)c * INSERT_CHUNK, hi = lo + INSERT_CHUNK;
        if (hi > j->s->ntris)
            hi = j->s->ntris;
        for (uint64_t t = lo; t < hi && !p->failed; t++) {
            uint32_t m = triangle_cells(j, t, &cells, &cap, buf);
            if (!cells) {
                p->failed = true;
                return;
            }
            for (uint32_t i = 0; i < m && !p->failed; i++)
                p->failed = !part_push(p, cells[i], (uint32_t)t);
        }
    }
    if (cells != buf)
        free(cells);
}

/* Thread k's part of the packing: the pairs of its range of cells, read
 * from every chunk in chunk order, so each cell keeps its triangles in
 * index order and the grid is the same for any thread count. */
static void scatter_range(void *arg, unsigned k, unsigned n)
{
    struct build_job *j = arg;
    uint64_t lo, hi;
    build_range(j->g->p.ncells, k, n, &lo, &hi);
    for (uint32_t c = 0; c < j->nchunks; c++) {
        const struct part *p = &j->chunks[c];
        for (size_t i = 0; i < p->n; i++) {
            uint32_t cell = p->r[i].cell;
            if (cell < lo || cell >= hi)
                continue;
            uint32_t lane = j->next_lane[cell]++;
            grid_pack(&j->g->packets[lane / 4], (int)(lane % 4), j->s, p->r[i].tri,
                      j->watertight);
        }
    }
}

/* Thread k's cells' box codes. */
static void boxes_range(void *arg, unsigned k, unsigned n)
{
    struct build_job *j = arg;
    struct grid *g = j->g;
    uint64_t lo, hi;
    build_range(g->p.ncells, k, n, &lo, &hi);
    for (uint64_t c = lo; c < hi; c++) {
        if (!g->cells[c].ntris)
            continue;
        uint32_t xyz[3];
        cell_xyz((uint32_t)c, g->p.res, xyz);
        float clo[3];
        for (int a = 0; a < 3; a++)
            clo[a] = g->p.lo[a] + (float)xyz[a] * g->p.cell_size[a];
        g->cells[c].box = grid_box_code(ea_host_ptr(g->cells[c].packets),
                                        grid_cell_npackets(&g->cells[c]), j->watertight, clo,
                                        g->p.cell_size, j->pad_floor);
    }
}

/* Every (cell, triangle) pair whose padded boxes overlap and whose plane
 * crosses the cell, on the job's threads; then the cells laid out (counts,
 * packets, bits) in one pass, the triangles packed, and the cells' boxes. */
static enum err_status build_cells(struct build_job *j, struct build_stats *stats,
                                   double *phase_t0, struct err *e)
{
    struct grid *g = j->g;
    const uint32_t ncells = g->p.ncells;
    j->nchunks = (uint32_t)((j->s->ntris + INSERT_CHUNK - 1) / INSERT_CHUNK);
    j->chunks = calloc(j->nchunks ? j->nchunks : 1, sizeof *j->chunks);
    j->next_lane = malloc((size_t)ncells * sizeof *j->next_lane);
    if (!j->chunks || !j->next_lane)
        return err_set(e, ERR_NOMEM, "grid build: out of memory for %u cells", ncells);
    atomic_init(&j->next_chunk, 0);
    build_parallel(j->nthreads, insert_range, j);
    size_t nrefs = 0;
    for (uint32_t c = 0; c < j->nchunks; c++) {
        if (j->chunks[c].failed)
            return err_set(e, ERR_NOMEM, "grid build: out of memory for triangle references");
        nrefs += j->chunks[c].n;
    }
    build_phase_end(stats, "grid: insert triangles into the cells they overlap", phase_t0,
                    clock_now_ms());
    /* Whole 128-byte lines: the line load of the last cells reads the full line. */
    g->cells = host_alloc_zeroed((size_t)ncells * sizeof *g->cells, 128);
    g->bits = host_alloc_zeroed(g->p.bits_bytes, 128);
    g->bbits = host_alloc_zeroed(g->p.bbits_bytes, 128);
    if (!g->cells || !g->bits || !g->bbits)
        return err_set(e, ERR_NOMEM, "grid build: out of memory for %u cells", ncells);
    for (uint32_t c = 0; c < j->nchunks; c++)
        for (size_t i = 0; i < j->chunks[c].n; i++)
            g->cells[j->chunks[c].r[i].cell].ntris++;
    uint64_t npackets = 0;
    for (uint32_t c = 0; c < ncells; c++)
        npackets += (g->cells[c].ntris + 3) / 4;
    if (npackets > UINT32_MAX / 4) /* lanes are numbered in 32 bits below */
        return err_set(e, ERR_LIMIT,
                       "grid build: %llu triangle packets (%zu references), more than this "
                       "build numbers; lower --grid-lambda",
                       (unsigned long long)npackets, nrefs);
    g->packets = host_alloc((size_t)npackets * sizeof *g->packets, 128);
    if (!g->packets)
        return err_set(e, ERR_NOMEM, "grid build: out of memory for %llu triangle packets",
                       (unsigned long long)npackets);
    host_alloc_zero_tail(g->packets, (size_t)npackets * sizeof *g->packets, 128);
    uint64_t next = 0;
    for (uint32_t c = 0; c < ncells; c++) {
        uint32_t n = g->cells[c].ntris, np = (n + 3) / 4;
        g->cells[c].packets = n ? ea_from_ptr(&g->packets[next]) : 0;
        j->next_lane[c] = (uint32_t)(next * 4);
        if (n) {
            g->bits[c >> 3] |= (uint8_t)(1u << (c & 7));
            uint32_t xyz[3];
            cell_xyz(c, g->p.res, xyz);
            uint32_t b = xyz[0] / GRID_BLOCK +
                         (uint32_t)g->p.bres[0] *
                             (xyz[1] / GRID_BLOCK + (uint32_t)g->p.bres[1] * (xyz[2] / GRID_BLOCK));
            g->bbits[b >> 3] |= (uint8_t)(1u << (b & 7));
            g->nonempty++;
            if (n > g->max_tris)
                g->max_tris = n;
            /* The padding lanes of the cell's last packet. */
            for (uint32_t l = n; l < np * 4; l++)
                grid_pad_lane(&g->packets[next + l / 4], (int)(l % 4), &g->p);
        }
        next += np;
    }
    g->npackets = npackets;
    g->refs = nrefs;
    build_phase_end(stats, "grid: count and lay out cells", phase_t0, clock_now_ms());
    build_parallel(j->nthreads, scatter_range, j);
    build_phase_end(stats, "grid: pack triangles into 4-wide packets", phase_t0,
                    clock_now_ms());
    build_parallel(j->nthreads, boxes_range, j);
    return ERR_OK;
}

enum err_status grid_build(const struct scene *s, const struct tracer_desc *desc, struct grid *g,
                           struct build_stats *stats, struct err *e)
{
    memset(g, 0, sizeof *g);
    double phase_t0 = clock_now_ms();
    float lambda = desc->grid_lambda > 0 ? desc->grid_lambda : GRID_DEFAULT_LAMBDA;
    uint32_t max_cells = desc->grid_max_cells ? desc->grid_max_cells : GRID_DEFAULT_MAX_CELLS;
    bool watertight = desc->watertight;

    if (grid_box(s, &g->p, e) != ERR_OK)
        return e->status;
    vec3 lo = v3_load(g->p.lo), hi = v3_load(g->p.hi);
    vec3 ext = v3_sub(hi, lo);
    int32_t res[3];
    g->cell_limited = choose_resolution(ext, grid_coord_step(&g->p), s->ntris, lambda,
                                        max_cells, res);
    uint32_t ncells = (uint32_t)res[0] * (uint32_t)res[1] * (uint32_t)res[2];
    for (int a = 0; a < 3; a++) {
        g->p.res[a] = res[a];
        g->p.cell_size[a] = v3_get(ext, a) / (float)res[a];
        g->p.inv_cell_size[a] = (float)res[a] / v3_get(ext, a);
    }
    g->p.res[3] = 1;
    g->p.ncells = ncells;
    uint32_t nblocks = 1;
    for (int a = 0; a < 3; a++) {
        g->p.bres[a] = (res[a] + GRID_BLOCK - 1) / GRID_BLOCK;
        nblocks *= (uint32_t)g->p.bres[a];
    }
    g->p.bres[3] = 1;
    g->p.bbits_bytes = ((nblocks + 7) / 8 + 15) & ~15u;
    g->p.bits_bytes = ((ncells + 7) / 8 + 15) & ~15u;
    g->p.watertight = watertight;

    build_phase_end(stats, "grid: scene box and resolution", &phase_t0, clock_now_ms());
    struct build_job job = {.s = s, .g = g, .watertight = watertight,
                            .nthreads = build_thread_count(desc->build_threads)};
    const float pad_floor = grid_pad_floor(&g->p);
    for (int a = 0; a < 3; a++) {
        job.space.lo[a] = g->p.lo[a];
        job.space.cs[a] = g->p.cell_size[a];
        job.space.inv[a] = g->p.inv_cell_size[a];
        job.space.res[a] = res[a];
        job.space.pad[a] = grid_cell_pad(g->p.cell_size[a], pad_floor);
    }
    job.pad_floor = pad_floor;
    enum err_status st = build_cells(&job, stats, &phase_t0, e);
    for (uint32_t c = 0; c < job.nchunks && job.chunks; c++)
        free(job.chunks[c].r);
    free(job.chunks);
    free(job.next_lane);
    if (st != ERR_OK) {
        grid_free(g);
        return st;
    }
    g->nblocks = nblocks;
    for (uint32_t b = 0; b < nblocks; b++)
        g->nonempty_blocks += (g->bbits[b >> 3] >> (b & 7)) & 1u;
    build_phase_end(stats, "grid: cell boxes", &phase_t0, clock_now_ms());
    g->p.cells = ea_from_ptr(g->cells);
    g->p.bits = ea_from_ptr(g->bits);
    g->p.bbits = ea_from_ptr(g->bbits);
    return ERR_OK;
}

uint64_t grid_bytes(const struct grid *g)
{
    return (((uint64_t)g->p.ncells * sizeof *g->cells + 127) & ~(uint64_t)127) +
           g->npackets * sizeof *g->packets + g->p.bits_bytes + g->p.bbits_bytes;
}

void grid_free(struct grid *g)
{
    free(g->cells);
    free(g->packets);
    free(g->bits);
    free(g->bbits);
    memset(g, 0, sizeof *g);
}
