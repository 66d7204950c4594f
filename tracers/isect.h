/* The ray-triangle arithmetic every tracer shares: grid and hgrid test one
 * ray against a packet of four triangles (paper §3.6), the BIH four rays
 * of a packet against one triangle; both call the functions below, so an
 * edge hit differs between tracers only when their structures hand them
 * different triangles, never because of the test's own rounding.
 *
 * Four lanes: lane i tests ray i against triangle i, either side may be the
 * same in every lane (a splat). Each function returns the lanes that hit
 * with tmin < t < tbest, and their t, u (the weight of v1) and v (of v2).
 *
 * - Möller-Trumbore ("Fast, minimum storage ray/triangle intersection",
 *   1997), as in the Cell SDK's example library the paper used, over v0 and
 *   the edges e1 = v1 - v0, e2 = v2 - v0. The tests run on u, v and t
 *   before the division by the determinant (its sign folded into |det|, as
 *   Embree does), so the division is paid only when a lane hits.
 * - Watertight (Woop, Benthin and Wald, "Watertight ray/triangle
 *   intersection", JCGT 2013) over the three vertices relative to the
 *   ray's origin, already permuted so that the ray's dominant axis is z and
 *   sheared along it: the 2D edge functions then decide with the same
 *   result on both sides of a shared edge.
 *
 * A zero determinant (a ray in the triangle's plane, a degenerate or
 * padding triangle) never hits: its comparisons are false or NaN. */
#ifndef CELLRT_ISECT_H
#define CELLRT_ISECT_H

#include "cell/simd.h"

/* Three coordinates of four lanes. */
struct v4x3 {
    v4f x, y, z;
};

/* What a test found: the lanes that hit, and their t, u, v (valid where ok). */
struct isect4 {
    v4b ok;
    v4f t, u, v;
};

static inline struct isect4 isect_mt4(struct v4x3 o, struct v4x3 d, struct v4x3 v0,
                                      struct v4x3 e1, struct v4x3 e2, v4f tmin, v4f tbest)
{
    /* pvec = d x e2 */
    v4f px = v4f_msub(d.y, e2.z, v4f_mul(d.z, e2.y));
    v4f py = v4f_msub(d.z, e2.x, v4f_mul(d.x, e2.z));
    v4f pz = v4f_msub(d.x, e2.y, v4f_mul(d.y, e2.x));
    v4f det = v4f_madd(e1.x, px, v4f_madd(e1.y, py, v4f_mul(e1.z, pz)));
    v4f tx = v4f_sub(o.x, v0.x), ty = v4f_sub(o.y, v0.y), tz = v4f_sub(o.z, v0.z);
    v4f sign = v4f_and(det, v4f_splat(-0.0f));
    v4f adet = v4f_abs(det);
    v4f u = v4f_xor(v4f_madd(tx, px, v4f_madd(ty, py, v4f_mul(tz, pz))), sign);
    /* qvec = tvec x e1 */
    v4f qx = v4f_msub(ty, e1.z, v4f_mul(tz, e1.y));
    v4f qy = v4f_msub(tz, e1.x, v4f_mul(tx, e1.z));
    v4f qz = v4f_msub(tx, e1.y, v4f_mul(ty, e1.x));
    v4f v = v4f_xor(v4f_madd(d.x, qx, v4f_madd(d.y, qy, v4f_mul(d.z, qz))), sign);
    v4f t = v4f_xor(v4f_madd(e2.x, qx, v4f_madd(e2.y, qy, v4f_mul(e2.z, qz))), sign);
    v4b ok = v4b_and(v4f_ge(u, v4f_zero()), v4f_ge(v, v4f_zero()));
    ok = v4b_and(ok, v4b_and(v4f_le(v4f_add(u, v), adet), v4f_gt(adet, v4f_zero())));
    ok = v4b_and(ok, v4f_gt(t, v4f_mul(tmin, adet)));
    ok = v4b_and(ok, v4f_lt(t, v4f_mul(tbest, adet)));
    struct isect4 r = {ok, t, u, v};
    if (!v4b_any(ok))
        return r; /* most tests miss: no division */
    v4f inv = v4f_div(v4f_splat(1.0f), adet);
    r.t = v4f_div(t, adet);
    /* The divided t decides: rounding must not let a farther hit win. */
    r.ok = v4b_and(ok, v4b_and(v4f_gt(r.t, tmin), v4f_lt(r.t, tbest)));
    r.u = v4f_mul(u, inv);
    r.v = v4f_mul(v, inv);
    return r;
}

/* a, b, c: v0, v1, v2 minus the ray's origin, permuted to (kx, ky, kz);
 * s: the shear (d[kx] / d[kz], d[ky] / d[kz], 1 / d[kz]). */
static inline struct isect4 isect_wt4(struct v4x3 a, struct v4x3 b, struct v4x3 c,
                                      struct v4x3 s, v4f tmin, v4f tbest)
{
    v4f ax = v4f_nmsub(s.x, a.z, a.x), ay = v4f_nmsub(s.y, a.z, a.y);
    v4f bx = v4f_nmsub(s.x, b.z, b.x), by = v4f_nmsub(s.y, b.z, b.y);
    v4f cx = v4f_nmsub(s.x, c.z, c.x), cy = v4f_nmsub(s.y, c.z, c.y);
    v4f eu = v4f_msub(cx, by, v4f_mul(cy, bx));
    v4f ev = v4f_msub(ax, cy, v4f_mul(ay, cx));
    v4f ew = v4f_msub(bx, ay, v4f_mul(by, ax));
    v4f zero = v4f_zero();
    v4b neg = v4b_or(v4f_lt(eu, zero), v4b_or(v4f_lt(ev, zero), v4f_lt(ew, zero)));
    v4b pos = v4b_or(v4f_gt(eu, zero), v4b_or(v4f_gt(ev, zero), v4f_gt(ew, zero)));
    v4f det = v4f_add(eu, v4f_add(ev, ew));
    v4b ok = v4b_and(v4b_not(v4b_and(neg, pos)), v4f_neq(det, zero));
    v4f az = v4f_mul(s.z, a.z), bz = v4f_mul(s.z, b.z), cz = v4f_mul(s.z, c.z);
    v4f tt = v4f_madd(eu, az, v4f_madd(ev, bz, v4f_mul(ew, cz)));
    v4f inv = v4f_div(v4f_splat(1.0f), det);
    struct isect4 r;
    r.t = v4f_mul(tt, inv);
    r.ok = v4b_and(ok, v4b_and(v4f_gt(r.t, tmin), v4f_lt(r.t, tbest)));
    r.u = v4f_mul(ev, inv);
    r.v = v4f_mul(ew, inv);
    return r;
}

#endif
