/* Procedural generators for the built-in scenes: see procgen.h.
 *
 * Determinism is the contract: the same arguments give the same bits on the
 * same build. Random numbers come from splitmix64 with seeds the scenes fix,
 * noise from an integer hash of lattice points (no permutation table, so no
 * state), and tessellators compute every shared vertex by one expression so
 * neighbouring patches meet without cracks. */
#include "scenes/procgen.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scenes/scene.h"

/* Most steps around the axis a revolution may take (size of its angle table). */
#define PROCGEN_MAX_PHI 4096

/* Angular step (radians) of the central differences that give a geodesic
 * sphere's normals: small against any feature of the star functions used
 * here, large against float rounding of unit directions. */
#define PROCGEN_NORMAL_STEP 1e-3f

static const double procgen_two_pi = 6.283185307179586;

/* ---- random numbers ---------------------------------------------------- */

struct procgen_rng procgen_rng_make(uint64_t seed)
{
    return (struct procgen_rng){seed};
}

static uint64_t rng_next(struct procgen_rng *r)
{
    uint64_t z = (r->state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

uint32_t procgen_rng_u32(struct procgen_rng *r) { return (uint32_t)(rng_next(r) >> 32); }

float procgen_rng_float(struct procgen_rng *r)
{
    /* 24 bits: every value exactly representable, never 1.0 */
    return (float)(procgen_rng_u32(r) >> 8) * (1.0f / 16777216.0f);
}

float procgen_rng_range(struct procgen_rng *r, float lo, float hi)
{
    return lo + (hi - lo) * procgen_rng_float(r);
}

vec3 procgen_rng_unit(struct procgen_rng *r)
{
    float z = procgen_rng_range(r, -1.0f, 1.0f);
    float phi = (float)procgen_two_pi * procgen_rng_float(r);
    float s = sqrtf(fmaxf(0.0f, 1.0f - z * z));
    return v3(s * cosf(phi), s * sinf(phi), z);
}

uint32_t procgen_hash3(int32_t x, int32_t y, int32_t z, uint32_t seed)
{
    uint32_t h = seed * 0x9E3779B9u;
    h ^= (uint32_t)x * 0x8DA6B343u;
    h ^= (uint32_t)y * 0xD8163841u;
    h ^= (uint32_t)z * 0xCB1AB31Fu;
    /* murmur3's finaliser: every input bit reaches every output bit */
    h ^= h >> 16;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
    h *= 0xC2B2AE35u;
    h ^= h >> 16;
    return h;
}

/* ---- noise ------------------------------------------------------------- */

static float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

static float lattice(int32_t x, int32_t y, int32_t z, uint32_t seed)
{
    return (float)(procgen_hash3(x, y, z, seed) >> 8) * (1.0f / 16777215.0f);
}

static int32_t wrap(int32_t i, int32_t period)
{
    if (period <= 0)
        return i;
    int32_t m = i % period;
    return m < 0 ? m + period : m;
}

static float lerpf(float a, float b, float t) { return a + (b - a) * t; }

float procgen_noise2(float x, float y, int32_t px, int32_t py, uint32_t seed)
{
    float fx = floorf(x), fy = floorf(y);
    int32_t ix = (int32_t)fx, iy = (int32_t)fy;
    float tx = fade(x - fx), ty = fade(y - fy);
    int32_t x0 = wrap(ix, px), x1 = wrap(ix + 1, px);
    int32_t y0 = wrap(iy, py), y1 = wrap(iy + 1, py);
    float a = lerpf(lattice(x0, y0, 0, seed), lattice(x1, y0, 0, seed), tx);
    float b = lerpf(lattice(x0, y1, 0, seed), lattice(x1, y1, 0, seed), tx);
    return lerpf(a, b, ty);
}

float procgen_noise3(vec3 p, uint32_t seed)
{
    float fx = floorf(p.x), fy = floorf(p.y), fz = floorf(p.z);
    int32_t x = (int32_t)fx, y = (int32_t)fy, z = (int32_t)fz;
    float tx = fade(p.x - fx), ty = fade(p.y - fy), tz = fade(p.z - fz);
    float c[2];
    for (int k = 0; k < 2; k++) {
        float a = lerpf(lattice(x, y, z + k, seed), lattice(x + 1, y, z + k, seed), tx);
        float b = lerpf(lattice(x, y + 1, z + k, seed), lattice(x + 1, y + 1, z + k, seed), tx);
        c[k] = lerpf(a, b, ty);
    }
    return lerpf(c[0], c[1], tz);
}

float procgen_fbm2(float x, float y, int32_t px, int32_t py, unsigned octaves, uint32_t seed)
{
    float sum = 0.0f, amp = 1.0f, norm = 0.0f, freq = 1.0f;
    for (unsigned o = 0; o < octaves; o++) {
        sum += amp * procgen_noise2(x * freq, y * freq, px > 0 ? px << o : 0,
                                    py > 0 ? py << o : 0, seed + o);
        norm += amp;
        amp *= 0.5f;
        freq *= 2.0f;
    }
    return norm > 0.0f ? sum / norm : 0.0f;
}

float procgen_fbm3(vec3 p, unsigned octaves, uint32_t seed)
{
    float sum = 0.0f, amp = 1.0f, norm = 0.0f;
    for (unsigned o = 0; o < octaves; o++) {
        sum += amp * procgen_noise3(p, seed + o);
        norm += amp;
        amp *= 0.5f;
        p = v3_scale(p, 2.0f);
    }
    return norm > 0.0f ? sum / norm : 0.0f;
}

/* ---- images ------------------------------------------------------------ */

enum err_status procgen_image_new(struct procgen_image *im, uint32_t width, uint32_t height,
                                  struct err *e)
{
    im->width = width;
    im->height = height;
    im->rgba = calloc((size_t)width * height, 4);
    if (!im->rgba)
        return err_set(e, ERR_NOMEM, "out of memory for a %ux%u procedural texture", width,
                       height);
    for (size_t i = 0; i < (size_t)width * height; i++)
        im->rgba[4 * i + 3] = 255;
    return ERR_OK;
}

static uint8_t to_u8(float c)
{
    c = fminf(fmaxf(c, 0.0f), 1.0f);
    return (uint8_t)lrintf(c * 255.0f);
}

void procgen_image_put(struct procgen_image *im, uint32_t x, uint32_t y, vec3 c)
{
    uint8_t *p = im->rgba + 4 * ((size_t)y * im->width + x);
    p[0] = to_u8(c.x);
    p[1] = to_u8(c.y);
    p[2] = to_u8(c.z);
    p[3] = 255;
}

void procgen_image_uv(const struct procgen_image *im, uint32_t x, uint32_t y, float *u, float *v)
{
    *u = ((float)x + 0.5f) / (float)im->width;
    *v = 1.0f - ((float)y + 0.5f) / (float)im->height;
}

int32_t procgen_image_commit(struct scene *s, struct procgen_image *im, struct err *e)
{
    int32_t t = scene_add_texture_image(s, im->width, im->height, im->rgba, e);
    procgen_image_free(im);
    return t;
}

void procgen_image_free(struct procgen_image *im)
{
    free(im->rgba);
    im->rgba = NULL;
}

vec3 procgen_mix(vec3 a, vec3 b, float t) { return v3_add(a, v3_scale(v3_sub(b, a), t)); }

float procgen_smoothstep(float e0, float e1, float x)
{
    float t = fminf(fmaxf((x - e0) / (e1 - e0), 0.0f), 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

/* ---- emitting triangles ------------------------------------------------ */

enum err_status procgen_emit(struct scene *s, const vec3 p[3], const vec3 n[3],
                             const float uv[3][2], uint32_t material, struct err *e)
{
    int order[3] = {0, 1, 2};
    if (n) {
        vec3 ng = v3_cross(v3_sub(p[1], p[0]), v3_sub(p[2], p[0]));
        vec3 ns = v3_add(v3_add(n[0], n[1]), n[2]);
        if (v3_dot(ng, ns) < 0.0f) {
            order[1] = 2;
            order[2] = 1;
        }
    }
    float v[3][3], nn[3][3], tuv[3][2];
    for (int k = 0; k < 3; k++) {
        v3_store(v[k], p[order[k]]);
        if (n)
            v3_store(nn[k], v3_norm(n[order[k]]));
        if (uv) {
            tuv[k][0] = uv[order[k]][0];
            tuv[k][1] = uv[order[k]][1];
        }
    }
    return scene_add_triangle(s, (const float(*)[3])v, n ? (const float(*)[3])nn : NULL,
                              uv ? (const float(*)[2])tuv : NULL, material, e);
}

struct procgen_frame procgen_frame_axis(vec3 origin, vec3 axis, float scale)
{
    vec3 helper = fabsf(axis.x) < 0.9f ? v3(1, 0, 0) : v3(0, 1, 0);
    vec3 ax = v3_norm(v3_cross(helper, axis));
    vec3 ay = v3_cross(axis, ax);
    return (struct procgen_frame){origin, v3_scale(ax, scale), v3_scale(ay, scale),
                                  v3_scale(axis, scale)};
}

vec3 procgen_frame_point(const struct procgen_frame *f, vec3 l)
{
    return v3_add(f->origin,
                  v3_add(v3_add(v3_scale(f->ax, l.x), v3_scale(f->ay, l.y)), v3_scale(f->az, l.z)));
}

vec3 procgen_frame_normal(const struct procgen_frame *f, vec3 l)
{
    return v3_norm(
        v3_add(v3_add(v3_scale(f->ax, l.x), v3_scale(f->ay, l.y)), v3_scale(f->az, l.z)));
}

enum err_status procgen_quadgrid(struct scene *s, vec3 origin, vec3 ea, vec3 eb, unsigned na,
                                 unsigned nb, vec3 normal, float u_max, float v_max,
                                 uint32_t material, struct err *e)
{
    if (na < 1 || nb < 1 || na > 8192 || nb > 8192)
        return err_set(e, ERR_LIMIT, "procgen: quad grid of %ux%u quads (1..8192)", na, nb);
    if (scene_reserve(s, 2u * na * nb, e) != ERR_OK)
        return e->status;
    for (unsigned j = 0; j < nb; j++)
        for (unsigned i = 0; i < na; i++) {
            vec3 p[4];
            float uv[4][2];
            static const unsigned ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
            for (int q = 0; q < 4; q++) {
                /* the far edges exactly, so grids that share an edge meet without a crack */
                float ta = i + ci[q] == na ? 1.0f : (float)(i + ci[q]) / (float)na;
                float tb = j + cj[q] == nb ? 1.0f : (float)(j + cj[q]) / (float)nb;
                p[q] = v3_add(origin, v3_add(v3_scale(ea, ta), v3_scale(eb, tb)));
                uv[q][0] = u_max * ta;
                uv[q][1] = v_max * tb;
            }
            vec3 n[3] = {normal, normal, normal};
            static const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (int t = 0; t < 2; t++) {
                vec3 tp[3] = {p[tri[t][0]], p[tri[t][1]], p[tri[t][2]]};
                float tuv[3][2];
                for (int k = 0; k < 3; k++) {
                    tuv[k][0] = uv[tri[t][k]][0];
                    tuv[k][1] = uv[tri[t][k]][1];
                }
                if (procgen_emit(s, tp, n, (const float(*)[2])tuv, material, e) != ERR_OK)
                    return e->status;
            }
        }
    return ERR_OK;
}

/* ---- surfaces of revolution -------------------------------------------- */

void procgen_profile_ellipse(struct procgen_profile *pts, unsigned n, float a, float c,
                             float z0, float theta0, float theta1, int inward, float v0,
                             float v1)
{
    for (unsigned i = 0; i < n; i++) {
        float t = (float)i / (float)(n - 1);
        double th = (double)theta0 + (double)(theta1 - theta0) * (double)t;
        float st = (float)sin(th), ct = (float)cos(th);
        /* the poles land exactly on the axis, so revolve() closes them with fans */
        if (fabs(th) < 1e-6 || fabs(th - M_PI) < 1e-6)
            st = 0.0f;
        vec3 nr = v3_norm(v3(st / a, ct / c, 0.0f));
        if (inward)
            nr = v3_neg(nr);
        pts[i] = (struct procgen_profile){a * st, z0 + c * ct, nr.x, nr.y, v0 + (v1 - v0) * t};
    }
}

void procgen_profile_line(struct procgen_profile *pts, unsigned n, float rho0, float z0,
                          float rho1, float z1, float nrho, float nz, float v0, float v1)
{
    for (unsigned i = 0; i < n; i++) {
        float t = (float)i / (float)(n - 1);
        /* exact end points, so rims shared with other profiles match bit for bit */
        float rho = i == n - 1 ? rho1 : rho0 + (rho1 - rho0) * t;
        float z = i == n - 1 ? z1 : z0 + (z1 - z0) * t;
        pts[i] = (struct procgen_profile){rho, z, nrho, nz, v0 + (v1 - v0) * t};
    }
}

uint32_t procgen_revolve_count(const struct procgen_profile *pts, unsigned n, unsigned nphi)
{
    uint32_t count = 0;
    for (unsigned i = 0; i + 1 < n; i++) {
        int axis0 = pts[i].rho == 0.0f, axis1 = pts[i + 1].rho == 0.0f;
        count += axis0 && axis1 ? 0 : axis0 || axis1 ? nphi : 2 * nphi;
    }
    return count;
}

static void revolve_vertex(const struct procgen_frame *f, const struct procgen_profile *q,
                           float c, float sn, float u, vec3 *p, vec3 *nrm, float uv[2])
{
    *p = procgen_frame_point(f, v3(q->rho * c, q->rho * sn, q->z));
    *nrm = procgen_frame_normal(f, v3(q->nrho * c, q->nrho * sn, q->nz));
    uv[0] = u;
    uv[1] = q->v;
}

enum err_status procgen_revolve(struct scene *s, const struct procgen_frame *f,
                                const struct procgen_profile *pts, unsigned n, unsigned nphi,
                                float u_scale, uint32_t material, struct err *e)
{
    if (nphi < 3 || nphi > PROCGEN_MAX_PHI)
        return err_set(e, ERR_LIMIT, "procgen: revolution of %u steps (3..%d)", nphi,
                       PROCGEN_MAX_PHI);
    if (scene_reserve(s, procgen_revolve_count(pts, n, nphi), e) != ERR_OK)
        return e->status;
    float cs[PROCGEN_MAX_PHI + 1], sn[PROCGEN_MAX_PHI + 1];
    for (unsigned j = 0; j < nphi; j++) {
        double phi = procgen_two_pi * j / nphi;
        cs[j] = (float)cos(phi);
        sn[j] = (float)sin(phi);
    }
    cs[nphi] = cs[0]; /* the seam closes on the very same vertices */
    sn[nphi] = sn[0];
    for (unsigned i = 0; i + 1 < n; i++) {
        const struct procgen_profile *a = &pts[i], *b = &pts[i + 1];
        int axis0 = a->rho == 0.0f, axis1 = b->rho == 0.0f;
        if (axis0 && axis1)
            continue;
        for (unsigned j = 0; j < nphi; j++) {
            float u0 = u_scale * (float)j / (float)nphi;
            float u1 = u_scale * (float)(j + 1) / (float)nphi;
            float um = 0.5f * (u0 + u1);
            vec3 p[4], nr[4];
            float uv[4][2];
            /* 0 = (a, j), 1 = (a, j+1), 2 = (b, j+1), 3 = (b, j) */
            revolve_vertex(f, a, cs[j], sn[j], axis0 ? um : u0, &p[0], &nr[0], uv[0]);
            revolve_vertex(f, a, cs[j + 1], sn[j + 1], u1, &p[1], &nr[1], uv[1]);
            revolve_vertex(f, b, cs[j + 1], sn[j + 1], axis1 ? um : u1, &p[2], &nr[2], uv[2]);
            revolve_vertex(f, b, cs[j], sn[j], u0, &p[3], &nr[3], uv[3]);
            static const int tri_a[2][3] = {{0, 1, 2}, {0, 2, 3}};
            static const int fan0[3] = {0, 2, 3}, fan1[3] = {0, 1, 2};
            const int(*tris)[3] = tri_a;
            int ntri = 2;
            if (axis0) {
                tris = &fan0;
                ntri = 1;
            } else if (axis1) {
                tris = &fan1;
                ntri = 1;
            }
            for (int t = 0; t < ntri; t++) {
                vec3 tp[3], tn[3];
                float tuv[3][2];
                for (int k = 0; k < 3; k++) {
                    int q = tris[t][k];
                    tp[k] = p[q];
                    tn[k] = nr[q];
                    tuv[k][0] = uv[q][0];
                    tuv[k][1] = uv[q][1];
                }
                if (procgen_emit(s, tp, tn, (const float(*)[2])tuv, material, e) != ERR_OK)
                    return e->status;
            }
        }
    }
    return ERR_OK;
}

uint32_t procgen_uvsphere_count(unsigned stacks, unsigned slices)
{
    return stacks < 2 ? 0 : 2u * slices * (stacks - 1);
}

enum err_status procgen_uvsphere(struct scene *s, vec3 centre, vec3 r, unsigned stacks,
                                 unsigned slices, uint32_t material, struct err *e)
{
    if (stacks < 2 || stacks > PROCGEN_MAX_PHI)
        return err_set(e, ERR_LIMIT, "procgen: sphere of %u stacks (2..%d)", stacks,
                       PROCGEN_MAX_PHI);
    /* an ellipsoid is a unit sphere revolved about y and then scaled per axis;
     * normals scale by the inverse */
    struct procgen_profile pts[PROCGEN_MAX_PHI + 1];
    procgen_profile_ellipse(pts, stacks + 1, 1.0f, 1.0f, 0.0f, 0.0f, (float)M_PI, 0, 0.0f, 1.0f);
    struct procgen_frame unit = {v3(0, 0, 0), v3(0, 0, 1), v3(1, 0, 0), v3(0, 1, 0)};
    uint32_t first = s->ntris;
    if (procgen_revolve(s, &unit, pts, stacks + 1, slices, 1.0f, material, e) != ERR_OK)
        return e->status;
    for (uint32_t i = first; i < s->ntris; i++) {
        for (int k = 0; k < 3; k++) {
            float *v = s->tris[i].v[k], *nn = s->shading[i].n[k];
            vec3 p = v3_add(centre, v3_mul(v3_load(v), r));
            v3_store(v, p);
            v3_store(nn, v3_norm(v3(nn[0] / r.x, nn[1] / r.y, nn[2] / r.z)));
        }
    }
    return ERR_OK;
}

/* ---- geodesic spheres -------------------------------------------------- */

uint32_t procgen_geosphere_count(unsigned freq) { return 20u * freq * freq; }

static vec3 star_normal(procgen_star_fn f, const void *ctx, vec3 d)
{
    vec3 helper = fabsf(d.y) < 0.99f ? v3(0, 1, 0) : v3(1, 0, 0);
    vec3 t1 = v3_norm(v3_cross(d, helper));
    vec3 t2 = v3_cross(d, t1);
    float h = PROCGEN_NORMAL_STEP;
    vec3 a = f(ctx, v3_norm(v3_madd(d, t1, h))), b = f(ctx, v3_norm(v3_madd(d, t1, -h)));
    vec3 c = f(ctx, v3_norm(v3_madd(d, t2, h))), g = f(ctx, v3_norm(v3_madd(d, t2, -h)));
    vec3 n = v3_norm(v3_cross(v3_sub(a, b), v3_sub(c, g)));
    return v3_dot(n, d) < 0.0f ? v3_neg(n) : n;
}

enum err_status procgen_geosphere(struct scene *s, unsigned freq, procgen_star_fn f,
                                  const void *ctx, uint32_t material, struct err *e)
{
    if (freq < 1 || freq > 1024)
        return err_set(e, ERR_LIMIT, "procgen: geodesic sphere of frequency %u (1..1024)", freq);
    /* the icosahedron's corners: (+-1, +-g, 0) and its cyclic shifts, g the
     * golden ratio; 2 in the table stands for g */
    static const signed char corner[12][3] = {
        {-1, 2, 0}, {1, 2, 0}, {-1, -2, 0}, {1, -2, 0}, {0, -1, 2}, {0, 1, 2},
        {0, -1, -2}, {0, 1, -2}, {2, 0, -1}, {2, 0, 1}, {-2, 0, -1}, {-2, 0, 1}};
    static const unsigned char face[20][3] = {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    const float g = 1.6180339887f;
    vec3 c[12];
    for (int i = 0; i < 12; i++) {
        float q[3];
        for (int k = 0; k < 3; k++)
            q[k] = corner[i][k] == 2 ? g : corner[i][k] == -2 ? -g : (float)corner[i][k];
        c[i] = v3_norm(v3(q[0], q[1], q[2]));
    }
    if (scene_reserve(s, procgen_geosphere_count(freq), e) != ERR_OK)
        return e->status;
    size_t npts = (size_t)(freq + 1) * (freq + 2) / 2;
    vec3 *pos = malloc(npts * sizeof *pos), *dir = malloc(npts * sizeof *dir);
    vec3 *nrm = malloc(npts * sizeof *nrm);
    if (!pos || !dir || !nrm) {
        free(pos);
        free(dir);
        free(nrm);
        return err_set(e, ERR_NOMEM, "procgen: out of memory for a geodesic sphere");
    }
    enum err_status st = ERR_OK;
    for (int fi = 0; fi < 20 && st == ERR_OK; fi++) {
        vec3 A = c[face[fi][0]], B = c[face[fi][1]], C = c[face[fi][2]];
        size_t idx = 0;
        for (unsigned i = 0; i <= freq; i++)
            for (unsigned j = 0; i + j <= freq; j++, idx++) {
                /* the same integer weights on a shared edge from either face:
                 * terms with weight 0 add exact zeros, so the sums match */
                float wa = (float)(freq - i - j), wb = (float)i, wc = (float)j;
                vec3 d = v3_add(v3_add(v3_scale(A, wa), v3_scale(B, wb)), v3_scale(C, wc));
                if (wc == 0.0f)
                    d = v3_add(v3_scale(A, wa), v3_scale(B, wb));
                else if (wb == 0.0f)
                    d = v3_add(v3_scale(A, wa), v3_scale(C, wc));
                else if (wa == 0.0f)
                    d = v3_add(v3_scale(B, wb), v3_scale(C, wc));
                d = v3_norm(d);
                dir[idx] = d;
                pos[idx] = f(ctx, d);
                nrm[idx] = star_normal(f, ctx, d);
            }
        /* index of (i, j) in the triangular array */
#define GEO_AT(i, j) ((size_t)(i) * (2 * freq + 3 - (i)) / 2 + (j))
        for (unsigned i = 0; i < freq && st == ERR_OK; i++)
            for (unsigned j = 0; i + j < freq && st == ERR_OK; j++) {
                size_t tri[2][3] = {{GEO_AT(i, j), GEO_AT(i + 1, j), GEO_AT(i, j + 1)},
                                    {GEO_AT(i + 1, j), GEO_AT(i + 1, j + 1), GEO_AT(i, j + 1)}};
                int ntri = i + j + 1 < freq ? 2 : 1;
                for (int t = 0; t < ntri && st == ERR_OK; t++) {
                    vec3 p[3], n[3];
                    float uv[3][2];
                    float umin = 1.0f, umax = 0.0f;
                    for (int k = 0; k < 3; k++) {
                        size_t q = tri[t][k];
                        p[k] = pos[q];
                        n[k] = nrm[q];
                        vec3 d = dir[q];
                        uv[k][0] = (float)(atan2((double)d.z, (double)d.x) / procgen_two_pi) +
                                   0.5f;
                        uv[k][1] = (float)(acos(fmax(-1.0, fmin(1.0, (double)d.y))) / M_PI);
                        umin = fminf(umin, uv[k][0]);
                        umax = fmaxf(umax, uv[k][0]);
                    }
                    /* a triangle across the u seam: unwrap (textures wrap around) */
                    if (umax - umin > 0.5f)
                        for (int k = 0; k < 3; k++)
                            if (uv[k][0] < 0.5f)
                                uv[k][0] += 1.0f;
                    st = procgen_emit(s, p, n, (const float(*)[2])uv, material, e);
                }
            }
#undef GEO_AT
    }
    free(pos);
    free(dir);
    free(nrm);
    return st;
}

/* ---- parametric patches ------------------------------------------------ */

uint32_t procgen_patch_count(unsigned nu, unsigned nv) { return 2u * nu * nv; }

/* Parameter step of the patch's central differences: fine against the
 * patch's own quads (at most 4096 per side). */
#define PROCGEN_PATCH_STEP 1e-4f

static vec3 patch_normal(procgen_param_fn f, const void *ctx, float u, float v, int wrap_u)
{
    float h = PROCGEN_PATCH_STEP;
    float u0 = u - h, u1 = u + h, v0 = fmaxf(v - h, 0.0f), v1 = fminf(v + h, 1.0f);
    if (!wrap_u) {
        u0 = fmaxf(u0, 0.0f);
        u1 = fminf(u1, 1.0f);
    }
    vec3 du = v3_sub(f(ctx, u1, v), f(ctx, u0, v)), dv = v3_sub(f(ctx, u, v1), f(ctx, u, v0));
    return v3_norm(v3_cross(du, dv));
}

enum err_status procgen_patch(struct scene *s, procgen_param_fn f, const void *ctx, unsigned nu,
                              unsigned nv, int wrap_u, float u_scale, float v_scale,
                              uint32_t material, struct err *e)
{
    if (nu < 1 || nv < 1 || nu > 4096 || nv > 4096)
        return err_set(e, ERR_LIMIT, "procgen: patch of %ux%u quads (1..4096)", nu, nv);
    if (scene_reserve(s, procgen_patch_count(nu, nv), e) != ERR_OK)
        return e->status;
    size_t w = nu + 1;
    vec3 *pos = malloc(w * (nv + 1) * sizeof *pos), *nrm = malloc(w * (nv + 1) * sizeof *nrm);
    if (!pos || !nrm) {
        free(pos);
        free(nrm);
        return err_set(e, ERR_NOMEM, "procgen: out of memory for a %ux%u patch", nu, nv);
    }
    for (unsigned j = 0; j <= nv; j++)
        for (unsigned i = 0; i <= nu; i++) {
            /* a closed patch's seam: the same vertices on both sides */
            unsigned ii = wrap_u && i == nu ? 0 : i;
            float u = (float)ii / (float)nu, v = (float)j / (float)nv;
            pos[j * w + i] = f(ctx, u, v);
            nrm[j * w + i] = patch_normal(f, ctx, u, v, wrap_u);
        }
    enum err_status st = ERR_OK;
    for (unsigned j = 0; j < nv && st == ERR_OK; j++)
        for (unsigned i = 0; i < nu && st == ERR_OK; i++) {
            static const unsigned ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
            static const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (int t = 0; t < 2 && st == ERR_OK; t++) {
                vec3 p[3], n[3];
                float uv[3][2];
                for (int k = 0; k < 3; k++) {
                    unsigned a = i + ci[tri[t][k]], b = j + cj[tri[t][k]];
                    p[k] = pos[b * w + a];
                    n[k] = nrm[b * w + a];
                    uv[k][0] = u_scale * (float)a / (float)nu;
                    uv[k][1] = v_scale * (float)b / (float)nv;
                }
                st = procgen_emit(s, p, n, (const float(*)[2])uv, material, e);
            }
        }
    free(pos);
    free(nrm);
    return st;
}

/* ---- heightfields ------------------------------------------------------ */

uint32_t procgen_heightfield_count(unsigned nx, unsigned nz) { return 2u * nx * nz; }

enum err_status procgen_heightfield(struct scene *s, float x0, float z0, float x1, float z1,
                                    unsigned nx, unsigned nz, procgen_height_fn h,
                                    const void *ctx, float uv_per_unit, uint32_t material,
                                    struct err *e)
{
    if (nx < 1 || nz < 1 || nx > 8192 || nz > 8192)
        return err_set(e, ERR_LIMIT, "procgen: heightfield of %ux%u quads (1..8192)", nx, nz);
    if (scene_reserve(s, procgen_heightfield_count(nx, nz), e) != ERR_OK)
        return e->status;
    float dx = (x1 - x0) / (float)nx, dz = (z1 - z0) / (float)nz;
    /* heights with a border of one, for the central differences at the edges */
    size_t w = nx + 3, rows = nz + 3;
    float *hs = malloc(w * rows * sizeof *hs);
    if (!hs)
        return err_set(e, ERR_NOMEM, "procgen: out of memory for a %ux%u heightfield", nx, nz);
#define HF_X(i) ((i) == nx ? x1 : x0 + dx * (float)(i))
#define HF_Z(k) ((k) == nz ? z1 : z0 + dz * (float)(k))
    for (size_t k = 0; k < rows; k++)
        for (size_t i = 0; i < w; i++) {
            float x = x0 + dx * ((float)i - 1.0f), z = z0 + dz * ((float)k - 1.0f);
            if (i >= 1 && i - 1 <= nx)
                x = HF_X((unsigned)(i - 1));
            if (k >= 1 && k - 1 <= nz)
                z = HF_Z((unsigned)(k - 1));
            hs[k * w + i] = h(ctx, x, z);
        }
#define HF_H(i, k) hs[((size_t)(k) + 1) * w + (size_t)(i) + 1]
    enum err_status st = ERR_OK;
    for (unsigned k = 0; k < nz && st == ERR_OK; k++)
        for (unsigned i = 0; i < nx && st == ERR_OK; i++) {
            vec3 p[4], n[4];
            float uv[4][2];
            static const unsigned ci[4] = {0, 1, 1, 0}, ck[4] = {0, 0, 1, 1};
            for (int q = 0; q < 4; q++) {
                unsigned a = i + ci[q], b = k + ck[q];
                float x = HF_X(a), z = HF_Z(b);
                p[q] = v3(x, HF_H(a, b), z);
                float gx = (HF_H((int)a + 1, b) - HF_H((int)a - 1, b)) / (2.0f * dx);
                float gz = (HF_H(a, (int)b + 1) - HF_H(a, (int)b - 1)) / (2.0f * dz);
                n[q] = v3_norm(v3(-gx, 1.0f, -gz));
                uv[q][0] = x * uv_per_unit;
                uv[q][1] = z * uv_per_unit;
            }
            /* split along the diagonal whose mid-point is closer to the surface */
            float hc = h(ctx, 0.5f * (p[0].x + p[1].x), 0.5f * (p[0].z + p[3].z));
            float d02 = fabsf(0.5f * (p[0].y + p[2].y) - hc);
            float d13 = fabsf(0.5f * (p[1].y + p[3].y) - hc);
            static const int split[2][2][3] = {{{0, 1, 2}, {0, 2, 3}}, {{0, 1, 3}, {1, 2, 3}}};
            int which = d13 < d02;
            for (int t = 0; t < 2 && st == ERR_OK; t++) {
                vec3 tp[3], tn[3];
                float tuv[3][2];
                for (int m = 0; m < 3; m++) {
                    int q = split[which][t][m];
                    tp[m] = p[q];
                    tn[m] = n[q];
                    tuv[m][0] = uv[q][0];
                    tuv[m][1] = uv[q][1];
                }
                st = procgen_emit(s, tp, tn, (const float(*)[2])tuv, material, e);
            }
        }
#undef HF_H
#undef HF_X
#undef HF_Z
    free(hs);
    return st;
}

/* ---- budgets ----------------------------------------------------------- */

unsigned procgen_scale_res(unsigned base, double target, double base_target, unsigned min)
{
    double r = floor((double)base * sqrt(target / base_target) + 0.5);
    if (!(r >= (double)min))
        return min;
    return r > 1e6 ? 1000000u : (unsigned)r;
}
