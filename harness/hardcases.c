/* rtbench hardcases: see hardcases.h. Each family builds its points'
 * scenes and rays (fixed seeds), traces them with every tracer and method,
 * and counts what went wrong; the figures part (figures_hardcases.c)
 * judges and reports the rows. */
#include "harness/hardcases.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/spe.h"
#include "harness/brute.h"
#include "harness/registry.h"
#include "harness/run.h"
#include "harness/verify.h"
#include "scenes/procgen.h"
#include "scenes/scene.h"
#include "scenes/vec3.h"
#include "tracers/frame.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"

/* Rays a point, full run and --quick. */
#define RAYS_FULL 1000000u
#define RAYS_QUICK 50000u
/* Rays are traced in chunks of this many (extreme rays: in chunks of
 * HARDCASES_CHUNK_EXTREME). */
#define CHUNK 65536u

static enum err_status nomem(struct err *e) { return err_set(e, ERR_NOMEM, "out of memory"); }

/* ---- small geometry in double ------------------------------------------ */

static void d3_norm(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; k++)
        v[k] /= l;
}

static void d3_cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* A plane's unit normal n (from n_dir) and two unit tangents. */
static void plane_basis(const double n_dir[3], double n[3], double t1[3], double t2[3])
{
    memcpy(n, n_dir, 3 * sizeof *n);
    d3_norm(n);
    const double z[3] = {0, 0, 1}, x[3] = {1, 0, 0};
    d3_cross(n, fabs(n[2]) < 0.9 ? z : x, t1);
    d3_norm(t1);
    d3_cross(n, t1, t2);
}

/* p = o + a t1 + b t2 + c n. */
static void plane_point(const double o[3], const double t1[3], const double t2[3],
                        const double n[3], double a, double b, double c, double p[3])
{
    for (int k = 0; k < 3; k++)
        p[k] = o[k] + a * t1[k] + b * t2[k] + c * n[k];
}

/* Uniform in [0, 1), from 53 random bits. */
static double rng_double(struct procgen_rng *r)
{
    uint64_t bits = ((uint64_t)procgen_rng_u32(r) << 21) ^ procgen_rng_u32(r);
    return (double)(bits & ((1ull << 53) - 1)) * (1.0 / 9007199254740992.0);
}

static double rng_range(struct procgen_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * rng_double(r);
}


static struct ray make_ray(const double o[3], const double d[3], float tmax, enum ray_kind kind)
{
    struct ray r;
    memset(&r, 0, sizeof r);
    for (int k = 0; k < 3; k++) {
        r.org[k] = (float)o[k];
        r.dir[k] = (float)d[k];
    }
    r.tmax = tmax;
    r.weight[0] = r.weight[1] = r.weight[2] = 1.0f;
    r.kind = (uint8_t)kind;
    return r;
}

/* ---- scenes from indexed meshes ---------------------------------------- */

/* An indexed mesh in double: vertices are rounded to float32 once, so
 * every triangle sharing a vertex gets the same coordinates. */
struct mesh {
    double (*v)[3];
    uint32_t (*t)[3];
    uint32_t nv, nt, cap_v, cap_t;
};

static void mesh_free(struct mesh *m)
{
    free(m->v);
    free(m->t);
    memset(m, 0, sizeof *m);
}

static bool mesh_vertex(struct mesh *m, const double p[3])
{
    if (m->nv == m->cap_v) {
        uint32_t cap = m->cap_v ? 2 * m->cap_v : 64;
        void *v = realloc(m->v, cap * sizeof *m->v);
        if (!v)
            return false;
        m->v = v;
        m->cap_v = cap;
    }
    memcpy(m->v[m->nv++], p, sizeof m->v[0]);
    return true;
}

static bool mesh_tri(struct mesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    if (m->nt == m->cap_t) {
        uint32_t cap = m->cap_t ? 2 * m->cap_t : 64;
        void *t = realloc(m->t, cap * sizeof *m->t);
        if (!t)
            return false;
        m->t = t;
        m->cap_t = cap;
    }
    m->t[m->nt][0] = a, m->t[m->nt][1] = b, m->t[m->nt][2] = c;
    m->nt++;
    return true;
}

/* The box lo..hi as 12 triangles over 8 shared vertices. */
static bool mesh_box(struct mesh *m, const double lo[3], const double hi[3])
{
    uint32_t base = m->nv;
    for (int i = 0; i < 8; i++) {
        double p[3];
        for (int k = 0; k < 3; k++)
            p[k] = (i >> k) & 1 ? hi[k] : lo[k];
        if (!mesh_vertex(m, p))
            return false;
    }
    static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                    {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (int f = 0; f < 6; f++)
        if (!mesh_tri(m, base + faces[f][0], base + faces[f][1], base + faces[f][2]) ||
            !mesh_tri(m, base + faces[f][0], base + faces[f][2], base + faces[f][3]))
            return false;
    return true;
}

/* A new scene (one grey material) holding m's triangles, finalised. */
static enum err_status mesh_scene(const struct mesh *m, const char *name, struct scene **out,
                                  struct err *e)
{
    struct scene *s = scene_new(name);
    if (!s)
        return nomem(e);
    struct material mat = {.ambient = {1, 1, 1}, .diffuse = {0.8f, 0.8f, 0.8f}, .ior = 1.0f,
                           .texture = -1};
    enum err_status st = scene_add_material(s, &mat, e) >= 0 ? ERR_OK : e->status;
    if (st == ERR_OK)
        st = scene_reserve(s, m->nt, e);
    for (uint32_t i = 0; st == ERR_OK && i < m->nt; i++) {
        float v[3][3];
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                v[j][k] = (float)m->v[m->t[i][j]][k];
        st = scene_add_triangle(s, (const float(*)[3])v, NULL, NULL, 0, e);
    }
    if (st == ERR_OK)
        st = scene_finalize(s, e);
    if (st != ERR_OK) {
        scene_free(s);
        return st;
    }
    *out = s;
    return ERR_OK;
}

/* Subdivides every triangle of m (from triangle `first` on) into four,
 * with one shared midpoint an edge (found through a hash of the edge). */
static bool mesh_subdivide(struct mesh *m, uint32_t first)
{
    uint32_t ne = 4 * (m->nt - first) + 16, size = 1;
    while (size < 2 * ne)
        size *= 2;
    uint64_t *key = calloc(size, sizeof *key);
    uint32_t *mid = calloc(size, sizeof *mid);
    uint32_t old_nt = m->nt;
    uint32_t(*old)[3] = malloc((old_nt - first) * sizeof *old);
    bool ok = key && mid && old;
    if (ok) {
        memcpy(old, m->t + first, (old_nt - first) * sizeof *old);
        m->nt = first;
    }
    for (uint32_t i = 0; ok && i < old_nt - first; i++) {
        uint32_t c[3];
        for (int j = 0; ok && j < 3; j++) {
            uint32_t a = old[i][j], b = old[i][(j + 1) % 3];
            uint64_t k = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
            uint32_t h = (uint32_t)((k * 0x9E3779B97F4A7C15ull) >> 40) & (size - 1);
            while (key[h] && key[h] != k + 1)
                h = (h + 1) & (size - 1);
            if (!key[h]) {
                double p[3];
                for (int q = 0; q < 3; q++)
                    p[q] = 0.5 * (m->v[a][q] + m->v[b][q]);
                ok = mesh_vertex(m, p);
                key[h] = k + 1;
                mid[h] = m->nv - 1;
            }
            c[j] = mid[h];
        }
        ok = ok && mesh_tri(m, old[i][0], c[0], c[2]) && mesh_tri(m, c[0], old[i][1], c[1]) &&
             mesh_tri(m, c[2], c[1], old[i][2]) && mesh_tri(m, c[0], c[1], c[2]);
    }
    free(key);
    free(mid);
    free(old);
    return ok;
}

/* Adds a geosphere of radius r around centre to m. */
static bool mesh_geosphere(struct mesh *m, const double centre[3], double radius,
                           unsigned levels)
{
    const double g = (1.0 + sqrt(5.0)) / 2.0;
    const double iv[12][3] = {{-1, g, 0}, {1, g, 0},  {-1, -g, 0}, {1, -g, 0},
                              {0, -1, g}, {0, 1, g},  {0, -1, -g}, {0, 1, -g},
                              {g, 0, -1}, {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    static const uint32_t it[20][3] = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    uint32_t v0 = m->nv, t0 = m->nt;
    for (int i = 0; i < 12; i++)
        if (!mesh_vertex(m, iv[i]))
            return false;
    for (int i = 0; i < 20; i++)
        if (!mesh_tri(m, v0 + it[i][0], v0 + it[i][1], v0 + it[i][2]))
            return false;
    for (unsigned l = 0; l < levels; l++)
        if (!mesh_subdivide(m, t0))
            return false;
    for (uint32_t i = v0; i < m->nv; i++) {
        d3_norm(m->v[i]);
        for (int k = 0; k < 3; k++)
            m->v[i][k] = centre[k] + radius * m->v[i][k];
    }
    return true;
}

enum err_status hardcases_geosphere(const double centre[3], double radius, unsigned levels,
                                    struct scene **out, struct err *e)
{
    struct mesh m = {0};
    enum err_status st = mesh_geosphere(&m, centre, radius, levels)
                             ? mesh_scene(&m, "geosphere", out, e)
                             : nomem(e);
    mesh_free(&m);
    return st;
}

/* Ray i of hardcases_inside_rays is aimed at a vertex or an edge point. */
static bool inside_ray_aimed(uint32_t i) { return i % 3 == 0; }

void hardcases_inside_rays(const struct scene *s, const double centre[3], double radius,
                           uint64_t seed, struct ray *rays, uint32_t n)
{
    struct procgen_rng r = procgen_rng_make(seed);
    for (uint32_t i = 0; i < n; i++) {
        double o[3], d[3];
        do { /* uniform in the ball of radius 0.5 */
            for (int k = 0; k < 3; k++)
                d[k] = rng_range(&r, -1, 1);
        } while (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1.0);
        for (int k = 0; k < 3; k++)
            o[k] = centre[k] + 0.5 * radius * d[k];
        if (inside_ray_aimed(i)) { /* exactly at a vertex, or at a point of an edge */
            const struct scene_tri *t = &s->tris[procgen_rng_u32(&r) % s->ntris];
            unsigned j = procgen_rng_u32(&r) % 3;
            double u = i % 2 ? 0.0 : rng_double(&r);
            for (int k = 0; k < 3; k++) {
                double a = (double)t->v[j][k], b = (double)t->v[(j + 1) % 3][k];
                d[k] = a + u * (b - a) - (double)(float)o[k];
            }
        } else {
            vec3 u = procgen_rng_unit(&r);
            d[0] = (double)u.x, d[1] = (double)u.y, d[2] = (double)u.z;
        }
        rays[i] = make_ray(o, d, INFINITY, RAY_PRIMARY);
    }
}

/* ---- running one tracer over one point ---------------------------------- */

struct hc_run {
    const struct hardcases_opts *o;
    struct hardcases_result *r;
    uint32_t nrays;   /* rays a point */
    struct ray *rays; /* room for nrays */
    struct hit *hits;
};

/* The configurations of a point: every registered tracer with each method
 * (configuration c: tracer c / 2, robust c % 2). */
static unsigned nconfigs(void)
{
    unsigned n;
    registry_all(&n);
    return 2 * n;
}

static const struct tracer_ops *config_ops(unsigned c)
{
    unsigned n;
    return registry_all(&n)[c / 2];
}

static const char *method_name(const struct tracer_ops *ops, bool robust)
{
    return !ops->on_runtime ? (robust ? "robust" : "default")
                            : robust ? "watertight" : "moller-trumbore";
}

/* Builds configuration c over s. */
static enum err_status config_build(unsigned c, const struct scene *s, const struct tracer_ops **ops,
                                    struct tracer **t, struct err *e)
{
    *ops = config_ops(c);
    struct tracer_desc d = {.watertight = c % 2 == 1};
    struct build_stats bs;
    return (*ops)->build(s, &d, t, &bs, e);
}

/* Traces rays[0..n) in chunks: *ns the wall time a ray, *worst the
 * slowest chunk's (NULL: not wanted). */
static enum err_status trace_chunks(const struct hc_run *run, const struct tracer_ops *ops,
                                    struct tracer *t, const struct scene *s,
                                    const struct ray *rays, struct hit *hits, uint32_t n,
                                    uint32_t chunk, double *ns, double *worst, struct err *e)
{
    struct render_opts o = {0};
    o.spe.workers = run->r->workers;
    double total_ms = 0, worst_ns = 0;
    for (uint32_t i = 0; i < n; i += chunk) {
        uint32_t k = n - i < chunk ? n - i : chunk;
        struct render_result res;
        enum err_status st = frame_trace(ops, t, s, rays + i, hits + i, k, &o, &res, e);
        double ms = res.wall_ms;
        render_result_free(&res);
        if (st != ERR_OK)
            return st;
        total_ms += ms;
        worst_ns = fmax(worst_ns, ms * 1e6 / k);
    }
    *ns = n ? total_ms * 1e6 / n : (double)NAN;
    if (worst)
        *worst = worst_ns;
    return ERR_OK;
}

/* Builds configuration c over s, traces the run's rays into its hits
 * once (*ns: the wall time a ray), and frees the tracer. */
static enum err_status trace_config(const struct hc_run *run, unsigned c, const struct scene *s,
                                    double *ns, struct err *e)
{
    const struct tracer_ops *ops;
    struct tracer *t = NULL;
    enum err_status st = config_build(c, s, &ops, &t, e);
    if (st == ERR_OK)
        st = trace_chunks(run, ops, t, s, run->rays, run->hits, run->nrays, CHUNK, ns, NULL, e);
    if (t)
        ops->destroy(t);
    return st;
}

/* A row for configuration c of a point, its counts filled by the family. */
static struct hardcases_row row_begin(const char *family, const char *point, unsigned c,
                                      const struct scene *s)
{
    struct hardcases_row x;
    memset(&x, 0, sizeof x);
    x.family = family;
    snprintf(x.point_text, sizeof x.point_text, "%s", point);
    const struct tracer_ops *ops = config_ops(c);
    x.tracer = ops->name;
    x.ours = ops->on_runtime;
    x.robust = c % 2 == 1;
    x.method = method_name(ops, x.robust);
    x.distance = x.scale = x.eps = (double)NAN;
    x.offset = "";
    x.failure = x.failure2 = "";
    x.representable = true;
    x.worst_chunk_ns_per_ray = x.control_ns_per_ray = x.control_worst_chunk_ns_per_ray =
        (double)NAN;
    x.triangles = s->ntris;
    for (uint32_t i = 0; i < s->ntris; i++)
        x.degenerate_triangles += brute_degenerate(&s->tris[i]);
    return x;
}

static enum err_status row_push(struct hc_run *run, struct hardcases_row *x, struct err *e)
{
    struct hardcases_result *r = run->r;
    uint64_t judged = x->rays - x->ambiguous;
    if (!x->rays2)
        x->rays2 = judged;
    x->rate = judged ? (double)x->failures / (double)judged : (double)NAN;
    x->rate2 = x->rays2 ? (double)x->failures2 / (double)x->rays2 : (double)NAN;
    if (r->n == r->cap) {
        unsigned cap = r->cap ? 2 * r->cap : 256;
        void *p = realloc(r->rows, cap * sizeof *r->rows);
        if (!p)
            return nomem(e);
        r->rows = p;
        r->cap = cap;
    }
    r->rows[r->n++] = *x;
    if (run->o->progress) {
        fprintf(stderr, "hardcases: %s %s, %s %s: %llu %s of %llu rays (%llu ambiguous)",
                x->family, x->point_text, x->tracer, x->method, (unsigned long long)x->failures,
                x->failure, (unsigned long long)x->rays, (unsigned long long)x->ambiguous);
        if (*x->failure2)
            fprintf(stderr, ", %llu %s of %llu", (unsigned long long)x->failures2, x->failure2,
                    (unsigned long long)x->rays2);
        fprintf(stderr, ", %.0f ns/ray\n", x->ns_per_ray);
    }
    return ERR_OK;
}

/* ---- escape: rays from inside a closed geosphere ------------------------ */

const double hardcases_escape_distances[HARDCASES_NESCAPE] = {0, 1e2, 1e4, 1.5e5, 1e6};
static const double escape_scales[] = {1e-3, 1, 1e3};
#define GEOSPHERE_LEVELS 4 /* 5120 triangles */

static enum err_status escape_point(struct hc_run *run, double dist, double scale, struct err *e)
{
    /* Along the direction of the point Embree's verify suite uses. */
    double u[3] = {148376.0, 1234.0, -223423.0}, c[3];
    d3_norm(u);
    for (int k = 0; k < 3; k++)
        c[k] = dist * u[k];
    struct scene *s = NULL;
    enum err_status st = hardcases_geosphere(c, scale, GEOSPHERE_LEVELS, &s, e);
    if (st != ERR_OK)
        return st;
    hardcases_inside_rays(s, c, scale, 1000 + (uint64_t)(dist + 7 * scale), run->rays,
                          run->nrays);
    double big = fmax(fabs(c[0]), fmax(fabs(c[1]), fabs(c[2]))) + scale;
    char point[96];
    snprintf(point, sizeof point, "distance %g, scale %g", dist, scale);
    for (unsigned cf = 0; st == ERR_OK && cf < nconfigs(); cf++) {
        struct hardcases_row x = row_begin("escape", point, cf, s);
        x.distance = dist;
        x.scale = scale;
        x.representable = scale >= HARDCASES_MIN_ULPS * float_spacing((float)big);
        x.failure = "escapes";
        x.failure2 = "escapes of random rays";
        st = trace_config(run, cf, s, &x.ns_per_ray, e);
        x.rays = run->nrays;
        for (uint32_t i = 0; st == ERR_OK && i < run->nrays; i++) {
            bool escaped = run->hits[i].prim == HIT_NONE, aimed = inside_ray_aimed(i);
            x.failures += escaped;
            x.failures2 += escaped && !aimed;
            x.rays2 += !aimed;
        }
        if (st == ERR_OK)
            st = row_push(run, &x, e);
    }
    scene_free(s);
    return st;
}

/* ---- shared: rays at the vertices and edges triangles share ------------- */

/* A point triangles share: vertex a (b == a) or the edge a-b, and the
 * triangles that own it. */
#define MAX_OWNERS 64
struct target {
    uint32_t a, b, nown;
    uint32_t own[MAX_OWNERS];
};

/* The triangles of m holding vertex a and vertex b. */
static uint32_t owners(const struct mesh *m, uint32_t a, uint32_t b, uint32_t *own, uint32_t cap)
{
    uint32_t n = 0;
    for (uint32_t i = 0; i < m->nt; i++) {
        bool has_a = false, has_b = false;
        for (int j = 0; j < 3; j++)
            has_a |= m->t[i][j] == a, has_b |= m->t[i][j] == b;
        if (has_a && has_b) {
            if (n < cap)
                own[n] = i;
            n++;
        }
    }
    return n; /* all of them, even beyond cap */
}

/* Target a-b (a == b: the vertex a) if it is interior: an edge that two
 * triangles share, or a vertex none of whose edges lies on the boundary. */
static bool add_target(const struct mesh *m, uint32_t a, uint32_t b, struct target *out)
{
    memset(out, 0, sizeof *out);
    out->a = a, out->b = b;
    out->nown = owners(m, a, b, out->own, MAX_OWNERS);
    if (out->nown > MAX_OWNERS)
        return false; /* more owners than a target holds: not a case these meshes make */
    if (a != b)
        return out->nown == 2;
    for (uint32_t i = 0; i < out->nown; i++)
        for (int j = 0; j < 3; j++) {
            uint32_t w = m->t[out->own[i]][j], tmp[2];
            if (w != a && owners(m, a, w, tmp, 2) != 2)
                return false; /* a boundary edge: a is on the boundary */
        }
    return out->nown >= 3;
}

/* The tilted planes the shared and offset families lie in. */
static const double shared_normal[3] = {1, 2, 3}, offset_normal[3] = {0.3, 0.9, 0.3};

/* A fan of 64 triangles around a centre vertex, or a regular 32x32 mesh
 * of quads split on their diagonals, in a tilted plane through o; targets:
 * the shared vertices and edges (interior ones). */
static enum err_status shared_mesh(bool fan, const double o[3], struct mesh *m,
                                   struct target **targets, uint32_t *ntargets, struct err *e)
{
    double n[3], t1[3], t2[3], p[3];
    plane_basis(shared_normal, n, t1, t2);
    const uint32_t N = fan ? 64 : 32;
    bool ok = true;
    if (fan) {
        ok = mesh_vertex(m, o);
        for (uint32_t i = 0; ok && i < N; i++) {
            double a = 2 * M_PI * i / N;
            plane_point(o, t1, t2, n, cos(a), sin(a), 0, p);
            ok = mesh_vertex(m, p);
        }
        for (uint32_t i = 0; ok && i < N; i++)
            ok = mesh_tri(m, 0, 1 + i, 1 + (i + 1) % N);
    } else {
        for (uint32_t j = 0; ok && j <= N; j++)
            for (uint32_t i = 0; ok && i <= N; i++) {
                plane_point(o, t1, t2, n, (double)i / N, (double)j / N, 0, p);
                ok = mesh_vertex(m, p);
            }
        for (uint32_t j = 0; ok && j < N; j++)
            for (uint32_t i = 0; ok && i < N; i++) {
                uint32_t v00 = j * (N + 1) + i, v10 = v00 + 1, v01 = v00 + N + 1, v11 = v01 + 1;
                ok = mesh_tri(m, v00, v10, v11) && mesh_tri(m, v00, v11, v01);
            }
    }
    uint32_t cap = 4 * m->nv + 8, k = 0;
    struct target *t = ok ? malloc(cap * sizeof *t) : NULL;
    if (!t)
        return nomem(e);
    /* Every vertex, and every edge of every triangle once (a < b). */
    for (uint32_t v = 0; v < m->nv && k < cap; v++)
        k += add_target(m, v, v, &t[k]);
    for (uint32_t i = 0; i < m->nt && k < cap; i++)
        for (int j = 0; j < 3 && k < cap; j++) {
            uint32_t a = m->t[i][j], b = m->t[i][(j + 1) % 3];
            if (a < b)
                k += add_target(m, a, b, &t[k]);
        }
    *targets = t;
    *ntargets = k;
    return ERR_OK;
}

/* Rays from above and below the plane, at angles up to 75 degrees from
 * its normal, aimed exactly at a random target (an edge at a point along it). */
static void shared_rays(const struct mesh *m, const struct target *t, uint32_t nt,
                        struct ray *rays, uint32_t *which, uint32_t n, uint64_t seed)
{
    double pn[3], t1[3], t2[3];
    plane_basis(shared_normal, pn, t1, t2);
    struct procgen_rng r = procgen_rng_make(seed);
    for (uint32_t i = 0; i < n; i++) {
        uint32_t k = procgen_rng_u32(&r) % nt;
        double u = t[k].a == t[k].b ? 0.0 : rng_range(&r, 0.05, 0.95), p[3], o[3], d[3];
        for (int q = 0; q < 3; q++) {
            double a = (double)(float)m->v[t[k].a][q], b = (double)(float)m->v[t[k].b][q];
            p[q] = a + u * (b - a);
        }
        double th = rng_range(&r, 0, 75 * M_PI / 180), ph = rng_range(&r, 0, 2 * M_PI);
        double h = rng_range(&r, 0.5, 2.0) * (i % 2 ? 1 : -1);
        plane_point(p, t1, t2, pn, h * sin(th) * cos(ph), h * sin(th) * sin(ph), h * cos(th),
                    o);
        for (int q = 0; q < 3; q++)
            d[q] = p[q] - (double)(float)o[q];
        rays[i] = make_ray(o, d, INFINITY, RAY_PRIMARY);
        which[i] = k;
    }
}

static enum err_status shared_point(struct hc_run *run, bool fan, double dist, struct err *e)
{
    double o[3] = {0.3, 0.1, 0.2};
    if (dist > 0) {
        double u[3] = {0.8, -0.5, 0.3};
        d3_norm(u);
        for (int k = 0; k < 3; k++)
            o[k] = dist * u[k];
    }
    struct mesh m = {0};
    struct target *tg = NULL;
    uint32_t ntg = 0;
    struct scene *s = NULL;
    uint32_t *which = malloc(run->nrays * sizeof *which);
    enum err_status st = which ? shared_mesh(fan, o, &m, &tg, &ntg, e) : nomem(e);
    if (st == ERR_OK)
        st = mesh_scene(&m, fan ? "fan" : "regular mesh", &s, e);
    if (st == ERR_OK)
        shared_rays(&m, tg, ntg, run->rays, which, run->nrays, fan ? 21 : 22);
    char point[96];
    snprintf(point, sizeof point, "%s at distance %g", fan ? "fan of 64" : "mesh of 32x32x2",
             dist);
    for (unsigned cf = 0; st == ERR_OK && cf < nconfigs(); cf++) {
        struct hardcases_row x = row_begin("shared", point, cf, s);
        x.distance = dist;
        x.failure = "misses";
        x.failure2 = "wrong owner";
        st = trace_config(run, cf, s, &x.ns_per_ray, e);
        x.rays = run->nrays;
        for (uint32_t i = 0; st == ERR_OK && i < run->nrays; i++) {
            const struct target *k = &tg[which[i]];
            uint32_t prim = run->hits[i].prim;
            bool owner = false;
            for (uint32_t j = 0; j < k->nown; j++)
                owner |= k->own[j] == prim;
            x.failures += prim == HIT_NONE;
            x.failures2 += prim != HIT_NONE && !owner;
        }
        if (st == ERR_OK)
            st = row_push(run, &x, e);
    }
    scene_free(s);
    free(tg);
    free(which);
    mesh_free(&m);
    return st;
}

/* ---- offset: acne against leaks ------------------------------------------ */

const double hardcases_offset_distances[HARDCASES_NOFFSET] = {0, 1e1, 1e2, 1e3, 1e4};
static const struct {
    enum offset_method m;
    float eps;
} offset_settings[] = {
    {OFFSET_SCALED, 1e-7f}, {OFFSET_SCALED, 1e-6f}, {OFFSET_SCALED, 1e-5f},
    {OFFSET_SCALED, 1e-4f}, {OFFSET_SCALED, 1e-3f}, {OFFSET_FIXED, 1e-6f},
    {OFFSET_FIXED, 1e-5f},  {OFFSET_FIXED, 1e-4f},  {OFFSET_FIXED, 1e-3f},
    {OFFSET_FIXED, 1e-2f},
};
#define NSETTINGS (sizeof offset_settings / sizeof offset_settings[0])
#define SLAB_THICKNESS 0.01

/* The surface A (a 2x2 quad, triangles 0 and 1) through c and the slab B
 * (a closed 1x1 box HARDCASES_SLAB_GAP above it, SLAB_THICKNESS thick; its near face
 * is triangles 2 and 3); primary rays from below A toward the slab's
 * footprint. */
static enum err_status offset_scene(const double c[3], struct mesh *m, struct scene **s,
                                    struct err *e)
{
    double n[3], t1[3], t2[3], p[3];
    plane_basis(offset_normal, n, t1, t2);
    bool ok = true;
    for (int i = 0; ok && i < 4; i++) {
        plane_point(c, t1, t2, n, i & 1 ? 1 : -1, i & 2 ? 1 : -1, 0, p);
        ok = mesh_vertex(m, p);
    }
    ok = ok && mesh_tri(m, 0, 1, 3) && mesh_tri(m, 0, 3, 2);
    uint32_t b = m->nv;
    for (int i = 0; ok && i < 8; i++) {
        plane_point(c, t1, t2, n, i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5,
                    i & 4 ? HARDCASES_SLAB_GAP + SLAB_THICKNESS : HARDCASES_SLAB_GAP, p);
        ok = mesh_vertex(m, p);
    }
    /* near face first (triangles 2, 3), then the rest of the box */
    static const int f[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (int q = 0; ok && q < 6; q++)
        ok = mesh_tri(m, b + f[q][0], b + f[q][1], b + f[q][2]) &&
             mesh_tri(m, b + f[q][0], b + f[q][2], b + f[q][3]);
    return ok ? mesh_scene(m, "surface and slab", s, e) : nomem(e);
}

static void offset_primaries(const double c[3], struct ray *rays, uint32_t n, uint64_t seed)
{
    double pn[3], t1[3], t2[3], o[3], q[3], d[3];
    plane_basis(offset_normal, pn, t1, t2);
    struct procgen_rng r = procgen_rng_make(seed);
    for (uint32_t i = 0; i < n; i++) {
        plane_point(c, t1, t2, pn, rng_range(&r, -0.3, 0.3), rng_range(&r, -0.3, 0.3), -0.5, o);
        plane_point(c, t1, t2, pn, rng_range(&r, -0.3, 0.3), rng_range(&r, -0.3, 0.3), 0, q);
        for (int k = 0; k < 3; k++)
            d[k] = q[k] - (double)(float)o[k];
        rays[i] = make_ray(o, d, INFINITY, RAY_PRIMARY);
    }
}

/* Secondary ray i: from the primary's hit, offset through the surface the
 * way the shader offsets a refracted ray, toward a random point of the
 * slab's near face; false if the primary did not hit A. */
static bool offset_secondary(const struct scene *s, const struct ray *pr, const struct hit *h,
                             const struct shade_opts *so, float extent, struct procgen_rng *r,
                             const double c[3], struct ray *out)
{
    if (h->prim > 1)
        return false;
    vec3 d = v3_load(pr->dir);
    vec3 p = v3_madd(v3_load(pr->org), d, h->t);
    vec3 ng = v3_load(s->shading[h->prim].ng);
    if (!(v3_dot(d, ng) < 0.0f))
        ng = v3_neg(ng);
    float pa[3];
    v3_store(pa, p);
    vec3 org = v3_madd(p, ng, -shade_offset_distance(so, extent, pa));
    double pn[3], t1[3], t2[3], q[3], dir[3], o[3];
    plane_basis(offset_normal, pn, t1, t2);
    plane_point(c, t1, t2, pn, rng_range(r, -0.4, 0.4), rng_range(r, -0.4, 0.4), HARDCASES_SLAB_GAP, q);
    o[0] = (double)org.x, o[1] = (double)org.y, o[2] = (double)org.z;
    for (int k = 0; k < 3; k++)
        dir[k] = q[k] - o[k];
    *out = make_ray(o, dir, INFINITY, RAY_REFRACT);
    return true;
}

static enum err_status offset_point(struct hc_run *run, double dist, struct err *e)
{
    double u[3] = {0.6, 0.7, 0.4}, c[3];
    d3_norm(u);
    for (int k = 0; k < 3; k++)
        c[k] = dist * u[k];
    struct mesh m = {0};
    struct scene *s = NULL;
    struct ray *sec = malloc(run->nrays * sizeof *sec);
    struct hit *hs = malloc(run->nrays * sizeof *hs); /* the secondaries' (the primaries'
                                                         stay in run->hits for every setting) */
    bool *primary_hit = malloc(run->nrays * sizeof *primary_hit);
    enum err_status st = sec && hs && primary_hit ? offset_scene(c, &m, &s, e) : nomem(e);
    float extent = 0;
    if (st == ERR_OK) {
        offset_primaries(c, run->rays, run->nrays, 31 + (uint64_t)dist);
        extent = scene_extent(s);
    }
    for (unsigned cf = 0; st == ERR_OK && cf < nconfigs(); cf++) {
        const struct tracer_ops *ops;
        struct tracer *t = NULL;
        double ns;
        st = config_build(cf, s, &ops, &t, e);
        if (st == ERR_OK) /* the primaries: this tracer's own hit points */
            st = trace_chunks(run, ops, t, s, run->rays, run->hits, run->nrays, CHUNK, &ns,
                              NULL, e);
        for (unsigned k = 0; st == ERR_OK && k < NSETTINGS; k++) {
            struct shade_opts so = {.offset = offset_settings[k].m,
                                    .offset_eps = offset_settings[k].eps};
            struct procgen_rng r = procgen_rng_make(41 + k);
            uint64_t missed = 0;
            for (uint32_t i = 0; i < run->nrays; i++) {
                primary_hit[i] = offset_secondary(s, &run->rays[i], &run->hits[i], &so, extent,
                                                  &r, c, &sec[i]);
                if (!primary_hit[i]) { /* traced anyway, as a harmless ray */
                    sec[i] = run->rays[i];
                    missed++;
                }
            }
            char point[96];
            snprintf(point, sizeof point, "%s %g at distance %g",
                     so.offset == OFFSET_FIXED ? "fixed" : "scaled", (double)so.offset_eps,
                     dist);
            struct hardcases_row x = row_begin("offset", point, cf, s);
            x.distance = dist;
            x.offset = so.offset == OFFSET_FIXED ? "fixed" : "scaled";
            x.eps = (double)so.offset_eps;
            x.failure = "acne";
            x.failure2 = "leaks";
            st = trace_chunks(run, ops, t, s, sec, hs, run->nrays, CHUNK, &x.ns_per_ray, NULL,
                              e);
            x.rays = run->nrays;
            x.ambiguous = missed;
            for (uint32_t i = 0; st == ERR_OK && i < run->nrays; i++) {
                if (!primary_hit[i])
                    continue;
                uint32_t prim = hs[i].prim;
                x.failures += prim <= 1;                          /* its own surface */
                x.failures2 += prim > 1 && prim != 2 && prim != 3; /* not the near face */
            }
            if (st == ERR_OK)
                st = row_push(run, &x, e);
        }
        if (t)
            ops->destroy(t);
    }
    scene_free(s);
    mesh_free(&m);
    free(sec);
    free(hs);
    free(primary_hit);
    return st;
}

/* ---- extreme rays and degenerate geometry: against the double reference */

enum err_status hardcases_extreme_scene(struct scene **out, struct err *e)
{
    struct mesh m = {0};
    const double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
    const double a[3] = {-0.5, -0.5, 0}, b[3] = {0.5, -0.5, 0}, c[3] = {0, 0.5, 0};
    bool ok = mesh_box(&m, lo, hi) && mesh_vertex(&m, a) && mesh_vertex(&m, b) &&
              mesh_vertex(&m, c) && mesh_tri(&m, m.nv - 3, m.nv - 2, m.nv - 1);
    enum err_status st = ok ? mesh_scene(&m, "box for extreme rays", out, e) : nomem(e);
    mesh_free(&m);
    return st;
}

void hardcases_extreme_rays(uint64_t seed, struct ray *rays, bool *in_plane, uint32_t n)
{
    struct procgen_rng r = procgen_rng_make(seed);
    static const float odd[] = {0.0f, -0.0f, 1e-40f, -1e-40f, 1.0f, -1.0f, 1e-30f};
    static const float bad[] = {NAN, INFINITY, -INFINITY};
    for (uint32_t i = 0; i < n; i++) {
        float o[3], d[3];
        bool plane = false;
        unsigned where = procgen_rng_u32(&r) % 5;
        for (int k = 0; k < 3; k++) {
            switch (where) {
            case 0: o[k] = -1.0f + (float)(procgen_rng_u32(&r) % 33) / 16.0f; break;  /* cell walls */
            case 1: o[k] = procgen_rng_u32(&r) % 2 ? 1.0f : -1.0f; break;             /* grid box */
            case 2: o[k] = -1.0f + (float)(procgen_rng_u32(&r) % 257) / 128.0f; break; /* sub-cells */
            default: o[k] = procgen_rng_range(&r, -0.9f, 0.9f); break;
            }
            d[k] = odd[procgen_rng_u32(&r) % (sizeof odd / sizeof odd[0])];
        }
        if (d[0] == 0.0f && d[1] == 0.0f && d[2] == 0.0f)
            d[2] = 1.0f;
        if (i % 10 == 9) { /* in the plane z = 0 of the inner triangle */
            o[2] = 0.0f;
            d[2] = i % 20 == 9 ? 0.0f : -0.0f;
            if (d[0] == 0.0f && d[1] == 0.0f)
                d[0] = 1.0f;
            plane = true;
        } else if (i % 10 == 8) { /* grazing the inner triangle: z = 0 at t = 1, x = 0.1 */
            o[0] = -0.9f, o[1] = procgen_rng_range(&r, -0.45f, 0.0f), o[2] = 1e-7f;
            d[0] = 1.0f, d[1] = procgen_rng_range(&r, -0.01f, 0.01f), d[2] = -1e-7f;
            plane = true;
        } else if (i % 10 == 7) { /* not a ray: NaN or Inf in the origin or the direction */
            float *v = procgen_rng_u32(&r) % 2 ? o : d;
            v[procgen_rng_u32(&r) % 3] = bad[procgen_rng_u32(&r) % 3];
        }
        /* make_ray rounds through double exactly: -0, denormals, NaN and Inf stay. */
        const double od[3] = {(double)o[0], (double)o[1], (double)o[2]},
                     dd[3] = {(double)d[0], (double)d[1], (double)d[2]};
        rays[i] = make_ray(od, dd, INFINITY, i % 7 == 6 ? RAY_SHADOW : RAY_PRIMARY);
        if (in_plane)
            in_plane[i] = plane;
    }
}

/* Ordinary rays: uniform origins in [-0.9, 0.9]^3, random directions. */
static void ordinary_rays(struct ray *rays, uint32_t n, uint64_t seed)
{
    struct procgen_rng r = procgen_rng_make(seed);
    for (uint32_t i = 0; i < n; i++) {
        double o[3], d[3];
        for (int k = 0; k < 3; k++)
            o[k] = rng_range(&r, -0.9, 0.9);
        vec3 u = procgen_rng_unit(&r);
        d[0] = (double)u.x, d[1] = (double)u.y, d[2] = (double)u.z;
        rays[i] = make_ray(o, d, INFINITY, RAY_PRIMARY);
    }
}

/* The double-precision answers of rays[0..n); skip[i] (may be NULL) marks
 * rays whose answer rounding decides: they count as ambiguous. */
static enum err_status reference_answers(const struct scene *s, const struct ray *rays,
                                         const bool *skip, uint32_t n,
                                         struct brute_expect **out, struct err *e)
{
    struct brute_expect *x = malloc((size_t)n * sizeof *x);
    if (!x)
        return nomem(e);
    for (uint32_t i = 0; i < n; i++) {
        x[i] = brute_nearest(s, &rays[i]);
        /* A direction with only denormal components has fewer bits than a
         * float: its hit lies past 1e37 or beyond float32 altogether, and
         * a float tracer's miss is as right as its hit. */
        const float *d = rays[i].dir;
        bool denormal = fmaxf(fabsf(d[0]), fmaxf(fabsf(d[1]), fabsf(d[2]))) < FLT_MIN;
        x[i].ambiguous |= (skip && skip[i]) || (x[i].h.prim != HIT_NONE && denormal);
    }
    *out = x;
    return ERR_OK;
}

/* A hit is clean if it is a miss, an occluded shadow ray, or a real
 * triangle of non-zero area at a distance in (tmin, tmax]. */
static bool hit_clean(const struct scene *s, const struct ray *r, const struct hit *h)
{
    if (h->prim == HIT_NONE || (h->prim == HIT_ANY && r->kind == RAY_SHADOW))
        return true;
    return h->prim < s->ntris && !brute_degenerate(&s->tris[h->prim]) && isfinite(h->t) &&
           h->t > r->tmin && h->t <= r->tmax;
}

/* Counts a configuration's wrong answers (failures: unlike the reference
 * where it decides) and unclean hits (failures2). */
static void judge_reference(const struct scene *s, const struct ray *rays,
                            const struct hit *hits, const struct brute_expect *x, uint32_t n,
                            struct hardcases_row *row)
{
    for (uint32_t i = 0; i < n; i++) {
        row->failures2 += !hit_clean(s, &rays[i], &hits[i]);
        if (x[i].ambiguous) {
            row->ambiguous++;
            continue;
        }
        double dt;
        row->failures += verify_classify(&rays[i], &hits[i], &x[i].h, &dt) != VERIFY_AGREE;
    }
}

/* Every configuration over scene s and rays[0..n), judged against the
 * reference; with control rays (nc > 0) also their ns per ray, for the
 * bounded-time check. */
static enum err_status reference_point(struct hc_run *run, const char *family, const char *point,
                                       const struct scene *s, const struct ray *rays,
                                       const bool *skip, uint32_t n, const struct ray *control,
                                       uint32_t nc, struct err *e)
{
    struct brute_expect *x = NULL;
    struct hit *hits = malloc(((size_t)n + nc) * sizeof *hits);
    enum err_status st = hits ? reference_answers(s, rays, skip, n, &x, e) : nomem(e);
    for (unsigned cf = 0; st == ERR_OK && cf < nconfigs(); cf++) {
        const struct tracer_ops *ops;
        struct tracer *t = NULL;
        struct hardcases_row row = row_begin(family, point, cf, s);
        row.failure = "wrong";
        row.failure2 = "unclean";
        row.rays2 = n; /* cleanliness is checked on every ray */
        st = config_build(cf, s, &ops, &t, e);
        if (st == ERR_OK)
            st = trace_chunks(run, ops, t, s, rays, hits, n, nc ? HARDCASES_CHUNK_EXTREME : CHUNK,
                              &row.ns_per_ray, nc ? &row.worst_chunk_ns_per_ray : NULL, e);
        if (st == ERR_OK && nc)
            st = trace_chunks(run, ops, t, s, control, hits + n, nc, HARDCASES_CHUNK_EXTREME,
                              &row.control_ns_per_ray, &row.control_worst_chunk_ns_per_ray, e);
        if (t)
            ops->destroy(t);
        row.rays = n;
        if (st == ERR_OK) {
            judge_reference(s, rays, hits, x, n, &row);
            st = row_push(run, &row, e);
        }
    }
    free(x);
    free(hits);
    return st;
}

static enum err_status extreme_point(struct hc_run *run, struct err *e)
{
    struct scene *s = NULL;
    uint32_t n = run->nrays, nc = n; /* as many ordinary rays: as many chunks */
    bool *in_plane = malloc(n * sizeof *in_plane);
    struct ray *control = malloc(nc * sizeof *control);
    enum err_status st = in_plane && control ? hardcases_extreme_scene(&s, e) : nomem(e);
    if (st == ERR_OK) {
        hardcases_extreme_rays(51, run->rays, in_plane, n);
        ordinary_rays(control, nc, 52);
        st = reference_point(run, "extreme", "box [-1, 1]^3 and a triangle inside", s,
                             run->rays, in_plane, n, control, nc, e);
    }
    scene_free(s);
    free(in_plane);
    free(control);
    return st;
}

/* The degenerate scenes: inside the closed box [-1, 1]^3, but the sphere at
 * scale 1e-7, which stands alone. */
enum degenerate { DEG_ZERO_AREA, DEG_SPANNING, DEG_OVERLAP, DEG_TINY, DEG_COUNT };
static const char *const degenerate_names[DEG_COUNT] = {
    "1000 zero-area and 1000 needle triangles", "one triangle spanning the grid",
    "100000 overlapping triangles in one cell", "closed sphere at scale 1e-7"};

static bool degenerate_mesh(enum degenerate k, struct mesh *m)
{
    struct procgen_rng r = procgen_rng_make(61 + k);
    const double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
    bool ok = k == DEG_TINY || mesh_box(m, lo, hi);
    double p[3][3];
    switch (k) {
    case DEG_ZERO_AREA:
        for (int i = 0; ok && i < 2000; i++) {
            for (int q = 0; q < 3; q++)
                p[0][q] = rng_range(&r, -0.8, 0.8), p[1][q] = p[0][q] + rng_range(&r, -0.2, 0.2);
            for (int q = 0; q < 3; q++) /* collinear (or a repeated vertex), or a needle */
                p[2][q] = i % 2 ? p[0][q] + (i % 4 == 1 ? 0.5 : 0.0) * (p[1][q] - p[0][q])
                                : p[1][q] + (q == 0 ? 1e-6 : 0.0);
            uint32_t b = m->nv;
            ok = mesh_vertex(m, p[0]) && mesh_vertex(m, p[1]) && mesh_vertex(m, p[2]) &&
                 mesh_tri(m, b, b + 1, b + 2);
        }
        break;
    case DEG_SPANNING: {
        const double a[3] = {-0.99, -0.99, 0.99}, b[3] = {0.99, -0.99, -0.99},
                     c[3] = {0, 0.99, 0};
        uint32_t v = m->nv;
        ok = ok && mesh_vertex(m, a) && mesh_vertex(m, b) && mesh_vertex(m, c) &&
             mesh_tri(m, v, v + 1, v + 2);
        for (int i = 0; ok && i < 2000; i++) { /* small ones in a corner: a fine grid */
            uint32_t b0 = m->nv;
            for (int j = 0; j < 3; j++)
                for (int q = 0; q < 3; q++)
                    p[j][q] = (j ? p[0][q] : rng_range(&r, 0.5, 0.9)) + (j ? rng_range(&r, -0.01, 0.01) : 0);
            ok = mesh_vertex(m, p[0]) && mesh_vertex(m, p[1]) && mesh_vertex(m, p[2]) &&
                 mesh_tri(m, b0, b0 + 1, b0 + 2);
        }
        break;
    }
    case DEG_OVERLAP:
        for (int i = 0; ok && i < 100000; i++) {
            static const double base[3][3] = {{0.1, 0.2, 0.3}, {0.11, 0.2, 0.3}, {0.1, 0.21, 0.3}};
            uint32_t b0 = m->nv;
            for (int j = 0; j < 3; j++)
                for (int q = 0; q < 3; q++)
                    p[j][q] = base[j][q] + rng_range(&r, -1e-3, 1e-3);
            ok = mesh_vertex(m, p[0]) && mesh_vertex(m, p[1]) && mesh_vertex(m, p[2]) &&
                 mesh_tri(m, b0, b0 + 1, b0 + 2);
        }
        break;
    case DEG_TINY: {
        const double c[3] = {0, 0, 0};
        ok = mesh_geosphere(m, c, 1e-7, 3);
        break;
    }
    case DEG_COUNT: break;
    }
    return ok;
}

static enum err_status degenerate_point(struct hc_run *run, enum degenerate k, struct err *e)
{
    struct mesh m = {0};
    struct scene *s = NULL;
    /* The reference tests every triangle a ray: fewer rays where there are many. */
    uint32_t n = k == DEG_OVERLAP ? run->nrays / 500 : run->nrays / 10;
    enum err_status st = degenerate_mesh(k, &m) ? mesh_scene(&m, degenerate_names[k], &s, e)
                                                : nomem(e);
    if (st == ERR_OK) {
        const double c[3] = {0, 0, 0};
        if (k == DEG_TINY)
            hardcases_inside_rays(s, c, 1e-7, 71, run->rays, n);
        else
            ordinary_rays(run->rays, n, 72 + k);
        if (k == DEG_OVERLAP) /* aimed at the pile */
            for (uint32_t i = 0; i < n; i++)
                for (int q = 0; q < 3; q++)
                    run->rays[i].dir[q] = (float)(q == 0 ? 0.103 : q == 1 ? 0.203 : 0.3) +
                                          (float)(i % 7) * 1e-3f - run->rays[i].org[q];
        st = reference_point(run, "degenerate", degenerate_names[k], s, run->rays, NULL, n, NULL,
                             0, e);
    }
    scene_free(s);
    mesh_free(&m);
    return st;
}

/* ---- the run -------------------------------------------------------------- */

enum err_status hardcases_run(const struct hardcases_opts *o, struct hardcases_result *r,
                              struct err *e)
{
    memset(r, 0, sizeof *r);
    r->workers = o->workers ? o->workers : spe_default_workers();
    struct hc_run run = {o, r, o->quick ? RAYS_QUICK : RAYS_FULL, NULL, NULL};
    r->rays_a_point = run.nrays;
    run.rays = malloc((size_t)run.nrays * sizeof *run.rays);
    run.hits = malloc((size_t)run.nrays * sizeof *run.hits);
    double t0 = run_now_ms();
    enum err_status st = run.rays && run.hits ? ERR_OK : nomem(e);
    for (unsigned d = 0; st == ERR_OK && d < HARDCASES_NESCAPE;
         d++)
        for (unsigned k = 0; st == ERR_OK && k < sizeof escape_scales / sizeof *escape_scales;
             k++)
            st = escape_point(&run, hardcases_escape_distances[d], escape_scales[k], e);
    for (int fan = 1; st == ERR_OK && fan >= 0; fan--)
        for (int far = 0; st == ERR_OK && far < 2; far++)
            st = shared_point(&run, fan, far ? 1e4 : 0, e);
    for (unsigned d = 0; st == ERR_OK && d < HARDCASES_NOFFSET;
         d++)
        st = offset_point(&run, hardcases_offset_distances[d], e);
    if (st == ERR_OK)
        st = extreme_point(&run, e);
    for (unsigned k = 0; st == ERR_OK && k < DEG_COUNT; k++)
        st = degenerate_point(&run, (enum degenerate)k, e);
    r->wall_s = (run_now_ms() - t0) / 1000.0;
    for (unsigned i = 0; i < r->n; i++)
        r->rows[i].point = r->rows[i].point_text;
    free(run.rays);
    free(run.hits);
    if (st != ERR_OK)
        hardcases_result_free(r);
    return st;
}

void hardcases_result_free(struct hardcases_result *r)
{
    free(r->rows);
    memset(r, 0, sizeof *r);
}

#define HC(name, kind, field) TABLE_COL(name, kind, struct hardcases_row, field)
static const struct col hardcases_cols[] = {
    HC("family", COL_TEXT, family),
    HC("point", COL_TEXT, point),
    HC("tracer", COL_TEXT, tracer),
    HC("method", COL_TEXT, method),
    HC("ours", COL_BOOL, ours),
    HC("robust", COL_BOOL, robust),
    HC("distance", COL_NUM, distance),
    HC("scale", COL_NUM, scale),
    HC("offset", COL_TEXT, offset),
    HC("eps", COL_NUM, eps),
    HC("representable", COL_BOOL, representable),
    HC("triangles", COL_UINT, triangles),
    HC("degenerate_triangles", COL_UINT, degenerate_triangles),
    HC("rays", COL_UINT, rays),
    HC("ambiguous", COL_UINT, ambiguous),
    HC("failure", COL_TEXT, failure),
    HC("failures", COL_UINT, failures),
    HC("rate", COL_NUM, rate),
    HC("failure2", COL_TEXT, failure2),
    HC("failures2", COL_UINT, failures2),
    HC("rays2", COL_UINT, rays2),
    HC("rate2", COL_NUM, rate2),
    HC("ns_per_ray", COL_NUM, ns_per_ray),
    HC("worst_chunk_ns_per_ray", COL_NUM, worst_chunk_ns_per_ray),
    HC("control_ns_per_ray", COL_NUM, control_ns_per_ray),
    HC("control_worst_chunk_ns_per_ray", COL_NUM, control_worst_chunk_ns_per_ray),
};
#undef HC

struct table hardcases_table(const struct hardcases_result *r)
{
    return (struct table){hardcases_cols, sizeof hardcases_cols / sizeof hardcases_cols[0], r->rows,
                          sizeof r->rows[0],
                          r->n};
}
