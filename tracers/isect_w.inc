/* The body of tracers/isect.h at one width, ISECT_W (4, 8 or 16) lanes: that
 * header includes it once per width, so the arithmetic is written once.
 * IW(a, b) pastes a, the width and b: IW(isect_mt, ) is isect_mt4,
 * isect_mt8 or isect_mt16; vf and vf_add stand for v4f and v4f_add, v8f
 * and v8f_add, or v16f and v16f_add.
 * Not a header of its own (hence .inc): no include guard, and it needs
 * ISECT_W and the SIMD layer of that width defined first. */
#define IW_(a, w, b) a##w##b
#define IW__(a, w, b) IW_(a, w, b)
#define IW(a, b) IW__(a, ISECT_W, b)
#define vf IW(v, f)
#define vx3 struct IW(v, x3)
#define visect struct IW(isect, )
#define vb IW(v, b)
#define vf_abs IW(v, f_abs)
#define vf_add IW(v, f_add)
#define vf_and IW(v, f_and)
#define vf_div IW(v, f_div)
#define vf_ge IW(v, f_ge)
#define vf_gt IW(v, f_gt)
#define vf_le IW(v, f_le)
#define vf_lt IW(v, f_lt)
#define vf_madd IW(v, f_madd)
#define vf_msub IW(v, f_msub)
#define vf_mul IW(v, f_mul)
#define vf_neq IW(v, f_neq)
#define vf_nmsub IW(v, f_nmsub)
#define vf_splat IW(v, f_splat)
#define vf_sub IW(v, f_sub)
#define vf_xor IW(v, f_xor)
#define vf_zero IW(v, f_zero)
#define vb_and IW(v, b_and)
#define vb_any IW(v, b_any)
#define vb_not IW(v, b_not)
#define vb_or IW(v, b_or)

/* Three coordinates of ISECT_W lanes. */
struct IW(v, x3) {
    vf x, y, z;
};

/* What a test found: the lanes that hit, and their t, u, v (valid where ok). */
struct IW(isect, ) {
    vb ok;
    vf t, u, v;
};

static inline visect IW(isect_mt, )(vx3 o, vx3 d, vx3 v0, vx3 e1, vx3 e2, vf tmin, vf tbest)
{
    /* pvec = d x e2 */
    vf px = vf_msub(d.y, e2.z, vf_mul(d.z, e2.y));
    vf py = vf_msub(d.z, e2.x, vf_mul(d.x, e2.z));
    vf pz = vf_msub(d.x, e2.y, vf_mul(d.y, e2.x));
    vf det = vf_madd(e1.x, px, vf_madd(e1.y, py, vf_mul(e1.z, pz)));
    vf tx = vf_sub(o.x, v0.x), ty = vf_sub(o.y, v0.y), tz = vf_sub(o.z, v0.z);
    vf sign = vf_and(det, vf_splat(-0.0f));
    vf adet = vf_abs(det);
    vf u = vf_xor(vf_madd(tx, px, vf_madd(ty, py, vf_mul(tz, pz))), sign);
    /* qvec = tvec x e1 */
    vf qx = vf_msub(ty, e1.z, vf_mul(tz, e1.y));
    vf qy = vf_msub(tz, e1.x, vf_mul(tx, e1.z));
    vf qz = vf_msub(tx, e1.y, vf_mul(ty, e1.x));
    vf v = vf_xor(vf_madd(d.x, qx, vf_madd(d.y, qy, vf_mul(d.z, qz))), sign);
    vf t = vf_xor(vf_madd(e2.x, qx, vf_madd(e2.y, qy, vf_mul(e2.z, qz))), sign);
    vb ok = vb_and(vf_ge(u, vf_zero()), vf_ge(v, vf_zero()));
    ok = vb_and(ok, vb_and(vf_le(vf_add(u, v), adet), vf_gt(adet, vf_zero())));
    ok = vb_and(ok, vf_gt(t, vf_mul(tmin, adet)));
    ok = vb_and(ok, vf_lt(t, vf_mul(tbest, adet)));
    visect r = {ok, t, u, v};
    if (!vb_any(ok))
        return r; /* most tests miss: no division */
    vf inv = vf_div(vf_splat(1.0f), adet);
    r.t = vf_div(t, adet);
    /* The divided t decides: rounding must not let a farther hit win. */
    r.ok = vb_and(ok, vb_and(vf_gt(r.t, tmin), vf_lt(r.t, tbest)));
    r.u = vf_mul(u, inv);
    r.v = vf_mul(v, inv);
    return r;
}

/* a, b, c: v0, v1, v2 minus the ray's origin, permuted to (kx, ky, kz);
 * s: the shear (d[kx] / d[kz], d[ky] / d[kz], 1 / d[kz]). */
static inline visect IW(isect_wt, )(vx3 a, vx3 b, vx3 c, vx3 s, vf tmin, vf tbest)
{
    vf ax = vf_nmsub(s.x, a.z, a.x), ay = vf_nmsub(s.y, a.z, a.y);
    vf bx = vf_nmsub(s.x, b.z, b.x), by = vf_nmsub(s.y, b.z, b.y);
    vf cx = vf_nmsub(s.x, c.z, c.x), cy = vf_nmsub(s.y, c.z, c.y);
    vf eu = vf_msub(cx, by, vf_mul(cy, bx));
    vf ev = vf_msub(ax, cy, vf_mul(ay, cx));
    vf ew = vf_msub(bx, ay, vf_mul(by, ax));
    vf zero = vf_zero();
    vb neg = vb_or(vf_lt(eu, zero), vb_or(vf_lt(ev, zero), vf_lt(ew, zero)));
    vb pos = vb_or(vf_gt(eu, zero), vb_or(vf_gt(ev, zero), vf_gt(ew, zero)));
    vf det = vf_add(eu, vf_add(ev, ew));
    vb ok = vb_and(vb_not(vb_and(neg, pos)), vf_neq(det, zero));
    vf az = vf_mul(s.z, a.z), bz = vf_mul(s.z, b.z), cz = vf_mul(s.z, c.z);
    vf tt = vf_madd(eu, az, vf_madd(ev, bz, vf_mul(ew, cz)));
    vf inv = vf_div(vf_splat(1.0f), det);
    visect r;
    r.t = vf_mul(tt, inv);
    r.ok = vb_and(ok, vb_and(vf_gt(r.t, tmin), vf_lt(r.t, tbest)));
    r.u = vf_mul(ev, inv);
    r.v = vf_mul(ew, inv);
    return r;
}

#undef vf
#undef vx3
#undef visect
#undef vb
#undef vf_abs
#undef vf_add
#undef vf_and
#undef vf_div
#undef vf_ge
#undef vf_gt
#undef vf_le
#undef vf_lt
#undef vf_madd
#undef vf_msub
#undef vf_mul
#undef vf_neq
#undef vf_nmsub
#undef vf_splat
#undef vf_sub
#undef vf_xor
#undef vf_zero
#undef vb_and
#undef vb_any
#undef vb_not
#undef vb_or
#undef IW
#undef IW__
#undef IW_
