/* One ray against a packet of four triangles at once (paper §3.6), by the
 * arithmetic every tracer shares (tracers/isect.h): Möller-Trumbore by
 * default, the watertight test with --watertight (it costs more and shows
 * what exactness on shared edges costs in time).
 *
 * Both keep the nearest candidate per lane (struct hit4) and accept a hit
 * with tmin < t < best. Padding lanes have a zero determinant and never hit. */
#ifndef CELLRT_GRID_ISECT_H
#define CELLRT_GRID_ISECT_H

#include <math.h>
#include <stdint.h>

#include "cell/simd.h"
#include "tracers/grid/grid.h"
#include "tracers/isect.h"

/* A ray splatted into vectors, with what the watertight test precomputes. */
struct ray4 {
    v4f ox, oy, oz, dx, dy, dz, tmin;
    int kx, ky, kz;    /* watertight: axes, kz the dominant one */
    v4f sx, sy, sz;    /* watertight: shear constants */
};

/* The nearest candidate per lane. */
struct hit4 {
    v4f t, u, v;
    v4i prim;
};

/* The splatted ray; the watertight test's shear only when asked for (it
 * costs three divisions). */
static inline struct ray4 ray4_make(const float org[3], const float dir[3], float tmin,
                                    int watertight)
{
    struct ray4 r;
    r.ox = v4f_splat(org[0]);
    r.oy = v4f_splat(org[1]);
    r.oz = v4f_splat(org[2]);
    r.dx = v4f_splat(dir[0]);
    r.dy = v4f_splat(dir[1]);
    r.dz = v4f_splat(dir[2]);
    r.tmin = v4f_splat(tmin);
    if (!watertight)
        return r;
    float ax = fabsf(dir[0]), ay = fabsf(dir[1]), az = fabsf(dir[2]);
    r.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    if (dir[r.kz] < 0.0f) { /* keep the winding */
        int t = r.kx;
        r.kx = r.ky;
        r.ky = t;
    }
    r.sx = v4f_splat(dir[r.kx] / dir[r.kz]);
    r.sy = v4f_splat(dir[r.ky] / dir[r.kz]);
    r.sz = v4f_splat(1.0f / dir[r.kz]);
    return r;
}

static inline struct hit4 hit4_make(float t)
{
    struct hit4 h = {v4f_splat(t), v4f_zero(), v4f_zero(), v4i_splat(-1)};
    return h;
}

/* Keeps the lanes of (t, u, v, prim) where ok. */
static inline void hit4_keep(struct hit4 *h, v4b ok, v4f t, v4f u, v4f v, v4i prim)
{
    h->t = v4f_select(ok, t, h->t);
    h->u = v4f_select(ok, u, h->u);
    h->v = v4f_select(ok, v, h->v);
    h->prim = v4i_select(ok, prim, h->prim);
}

/* One ray against the four triangles of p, by Möller-Trumbore over v0 and
 * the packet's edges (tracers/isect.h). */
static inline void isect_mt(const struct grid_packet *p, const struct ray4 *r, struct hit4 *h)
{
    struct v4x3 o = {r->ox, r->oy, r->oz}, d = {r->dx, r->dy, r->dz};
    struct v4x3 v0 = {v4f_load(p->v0[0]), v4f_load(p->v0[1]), v4f_load(p->v0[2])};
    struct v4x3 e1 = {v4f_load(p->e1[0]), v4f_load(p->e1[1]), v4f_load(p->e1[2])};
    struct v4x3 e2 = {v4f_load(p->e2[0]), v4f_load(p->e2[1]), v4f_load(p->e2[2])};
    struct isect4 x = isect_mt4(o, d, v0, e1, e2, r->tmin, h->t);
    if (v4b_any(x.ok))
        hit4_keep(h, x.ok, x.t, x.u, x.v, v4i_load((const int32_t *)p->prim));
}

/* Component k of a packet's vertex slot. */
static inline v4f slot_axis(const float s[3][4], int k) { return v4f_load(s[k]); }

/* One ray against the four triangles of p, by the watertight test; with
 * --watertight the packet holds the vertices v0, v1, v2 (in v0, e1, e2). The
 * ray's axes are the same in every lane, so the permutation is a choice of
 * rows. */
static inline void isect_watertight(const struct grid_packet *p, const struct ray4 *r,
                                    struct hit4 *h)
{
    v4f o[3] = {r->ox, r->oy, r->oz};
    struct v4x3 a = {v4f_sub(slot_axis(p->v0, r->kx), o[r->kx]),
                     v4f_sub(slot_axis(p->v0, r->ky), o[r->ky]),
                     v4f_sub(slot_axis(p->v0, r->kz), o[r->kz])};
    struct v4x3 b = {v4f_sub(slot_axis(p->e1, r->kx), o[r->kx]),
                     v4f_sub(slot_axis(p->e1, r->ky), o[r->ky]),
                     v4f_sub(slot_axis(p->e1, r->kz), o[r->kz])};
    struct v4x3 c = {v4f_sub(slot_axis(p->e2, r->kx), o[r->kx]),
                     v4f_sub(slot_axis(p->e2, r->ky), o[r->ky]),
                     v4f_sub(slot_axis(p->e2, r->kz), o[r->kz])};
    struct v4x3 shear = {r->sx, r->sy, r->sz};
    struct isect4 x = isect_wt4(a, b, c, shear, r->tmin, h->t);
    hit4_keep(h, x.ok, x.t, x.u, x.v, v4i_load((const int32_t *)p->prim));
}

#if VW_LANES >= 8
/* Two packets in one 8-wide test (ours, AVX2 and AVX-512 builds): lanes 0-3
 * test packet p, lanes 4-7 packet q, and each half keeps its own nearest
 * per lane, as the two accumulators of the unrolled 4-wide loop do
 * (grid_trace.c), so the results are the same bits. */
struct ray8 {
    v8f ox, oy, oz, dx, dy, dz, tmin;
};

struct hit8 {
    v8f t, u, v;
    v8i prim;
};

static inline v8f v8f_twice(v4f a) { return v8f_from_v4f(a, a); }

static inline struct ray8 ray8_of(const struct ray4 *r)
{
    return (struct ray8){v8f_twice(r->ox), v8f_twice(r->oy), v8f_twice(r->oz),
                         v8f_twice(r->dx), v8f_twice(r->dy), v8f_twice(r->dz),
                         v8f_twice(r->tmin)};
}

/* lo in lanes 0-3, hi in lanes 4-7. */
static inline struct hit8 hit8_of(const struct hit4 *lo, const struct hit4 *hi)
{
    return (struct hit8){v8f_from_v4f(lo->t, hi->t), v8f_from_v4f(lo->u, hi->u),
                         v8f_from_v4f(lo->v, hi->v), v8i_from_v4i(lo->prim, hi->prim)};
}

static inline void hit8_halves(const struct hit8 *h, struct hit4 *lo, struct hit4 *hi)
{
    *lo = (struct hit4){v8f_lo(h->t), v8f_lo(h->u), v8f_lo(h->v), v8i_lo(h->prim)};
    *hi = (struct hit4){v8f_hi(h->t), v8f_hi(h->u), v8f_hi(h->v), v8i_hi(h->prim)};
}

/* Row a of packet p beside row a of packet q. */
static inline v8f pair_row(const float p[4], const float q[4])
{
    return v8f_from_v4f(v4f_load(p), v4f_load(q));
}

/* One ray against the eight triangles of p and q, by Möller-Trumbore. */
static inline void isect_mt_pair(const struct grid_packet *p, const struct grid_packet *q,
                                 const struct ray8 *r, struct hit8 *h)
{
    struct v8x3 o = {r->ox, r->oy, r->oz}, d = {r->dx, r->dy, r->dz};
    struct v8x3 v0 = {pair_row(p->v0[0], q->v0[0]), pair_row(p->v0[1], q->v0[1]),
                      pair_row(p->v0[2], q->v0[2])};
    struct v8x3 e1 = {pair_row(p->e1[0], q->e1[0]), pair_row(p->e1[1], q->e1[1]),
                      pair_row(p->e1[2], q->e1[2])};
    struct v8x3 e2 = {pair_row(p->e2[0], q->e2[0]), pair_row(p->e2[1], q->e2[1]),
                      pair_row(p->e2[2], q->e2[2])};
    struct isect8 x = isect_mt8(o, d, v0, e1, e2, r->tmin, h->t);
    if (v8b_any(x.ok)) {
        v8i prim = v8i_from_v4i(v4i_load((const int32_t *)p->prim),
                                v4i_load((const int32_t *)q->prim));
        h->t = v8f_select(x.ok, x.t, h->t);
        h->u = v8f_select(x.ok, x.u, h->u);
        h->v = v8f_select(x.ok, x.v, h->v);
        h->prim = v8i_select(x.ok, prim, h->prim);
    }
}
#endif

/* The lane with the nearest candidate, or -1 if none beats t_best. */
static inline int hit4_nearest(const struct hit4 *h, float t_best)
{
    float t = v4f_hmin(h->t);
    return t < t_best ? v4f_argmin(h->t) : -1;
}

#endif
