/* The 8-wide SIMD layer in plain C, a loop over the lanes per operation:
 * the twin of cell/simd8_avx2.h (see cell/simd8.h for the semantics), with
 * the 4-wide twin's lane rules (cell/simd_lane.h). */
#ifndef CELLRT_SIMD8_SCALAR_H
#define CELLRT_SIMD8_SCALAR_H

#include <assert.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "cell/simd.h"
#include "cell/simd_lane.h"

#define CELLRT_SIMD8_IMPL "scalar"

/* 16-byte aligned: a 32-byte aligned struct passed by value draws GCC's psABI note. */
typedef struct { _Alignas(16) float f[8]; } v8f;
typedef struct { _Alignas(16) int32_t i[8]; } v8i;
typedef struct { _Alignas(16) int32_t b[8]; } v8b;

/* The lane rules (minss, cvttss2si, ...): cell/simd_lane.h. */

/* One lane-wise loop: r.<fr>[k] = expr over k. */
#define V8S_MAP_(type, fr, expr)                                                           \
    do {                                                                                   \
        for (int k = 0; k < 8; k++)                                                        \
            r.fr[k] = (expr);                                                              \
    } while (0)

/* ---- v8f: construction, memory ---- */

static inline v8f v8f_splat(float x) { v8f r; V8S_MAP_(v8f, f, x); return r; }
static inline v8f v8f_zero(void) { return v8f_splat(0.0f); }
static inline v8f v8f_load(const float *p)
{
    assert(((uintptr_t)p & 31u) == 0); /* AVX faults there */
    v8f r;
    memcpy(r.f, p, sizeof r.f);
    return r;
}
static inline v8f v8f_loadu(const float *p) { v8f r; memcpy(r.f, p, sizeof r.f); return r; }
static inline void v8f_store(float *p, v8f v)
{
    assert(((uintptr_t)p & 31u) == 0);
    memcpy(p, v.f, sizeof v.f);
}
static inline void v8f_storeu(float *p, v8f v) { memcpy(p, v.f, sizeof v.f); }
static inline v8f v8f_from_v4f(v4f lo, v4f hi)
{
    v8f r;
    v4f_storeu(r.f, lo);
    v4f_storeu(r.f + 4, hi);
    return r;
}
static inline v4f v8f_lo(v8f v) { return v4f_loadu(v.f); }
static inline v4f v8f_hi(v8f v) { return v4f_loadu(v.f + 4); }

/* ---- v8f: arithmetic ---- */

static inline v8f v8f_add(v8f a, v8f b) { v8f r; V8S_MAP_(v8f, f, a.f[k] + b.f[k]); return r; }
static inline v8f v8f_sub(v8f a, v8f b) { v8f r; V8S_MAP_(v8f, f, a.f[k] - b.f[k]); return r; }
static inline v8f v8f_mul(v8f a, v8f b) { v8f r; V8S_MAP_(v8f, f, a.f[k] * b.f[k]); return r; }
static inline v8f v8f_div(v8f a, v8f b) { v8f r; V8S_MAP_(v8f, f, a.f[k] / b.f[k]); return r; }
static inline v8f v8f_madd(v8f a, v8f b, v8f c) { return v8f_add(v8f_mul(a, b), c); }
static inline v8f v8f_msub(v8f a, v8f b, v8f c) { return v8f_sub(v8f_mul(a, b), c); }
static inline v8f v8f_nmsub(v8f a, v8f b, v8f c) { return v8f_sub(c, v8f_mul(a, b)); }
static inline v8f v8f_min(v8f a, v8f b) { v8f r; V8S_MAP_(v8f, f, lane_min(a.f[k], b.f[k])); return r; }
static inline v8f v8f_max(v8f a, v8f b) { v8f r; V8S_MAP_(v8f, f, lane_max(a.f[k], b.f[k])); return r; }
static inline v8f v8f_abs(v8f a)
{
    v8f r;
    V8S_MAP_(v8f, f, lane_float(lane_bits(a.f[k]) & 0x7fffffffu));
    return r;
}
static inline v8f v8f_neg(v8f a)
{
    v8f r;
    V8S_MAP_(v8f, f, lane_float(lane_bits(a.f[k]) ^ 0x80000000u));
    return r;
}
static inline v8f v8f_sqrt(v8f a) { v8f r; V8S_MAP_(v8f, f, sqrtf(a.f[k])); return r; }
static inline v8f v8f_floor(v8f a) { v8f r; V8S_MAP_(v8f, f, floorf(a.f[k])); return r; }

/* ---- v8f: compares ---- */

static inline v8b v8f_lt(v8f a, v8f b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.f[k] < b.f[k])); return r; }
static inline v8b v8f_le(v8f a, v8f b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.f[k] <= b.f[k])); return r; }
static inline v8b v8f_gt(v8f a, v8f b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.f[k] > b.f[k])); return r; }
static inline v8b v8f_ge(v8f a, v8f b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.f[k] >= b.f[k])); return r; }
static inline v8b v8f_eq(v8f a, v8f b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.f[k] == b.f[k])); return r; }
static inline v8b v8f_neq(v8f a, v8f b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.f[k] != b.f[k])); return r; }
static inline v8b v8f_isnan(v8f a) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.f[k] != a.f[k])); return r; }
static inline v8b v8f_signbit(v8f a)
{
    v8b r;
    V8S_MAP_(v8b, b, lane_mask((lane_bits(a.f[k]) >> 31) != 0));
    return r;
}

/* ---- v8f: bits, select, lanes ---- */

static inline v8f v8f_select(v8b m, v8f t, v8f f) { v8f r; V8S_MAP_(v8f, f, m.b[k] ? t.f[k] : f.f[k]); return r; }
#define V8S_BITS_(name, expr)                                                              \
    static inline v8f name(v8f a, v8f b)                                                   \
    {                                                                                      \
        v8f r;                                                                             \
        for (int k = 0; k < 8; k++) {                                                      \
            uint32_t x = lane_bits(a.f[k]), y = lane_bits(b.f[k]);                         \
            r.f[k] = lane_float(expr);                                                     \
        }                                                                                  \
        return r;                                                                          \
    }
V8S_BITS_(v8f_and, x & y)
V8S_BITS_(v8f_or, x | y)
V8S_BITS_(v8f_xor, x ^ y)
V8S_BITS_(v8f_andnot, x & ~y)
V8S_BITS_(v8f_xorsign, x ^ (y & 0x80000000u))
#undef V8S_BITS_
static inline float v8f_extract(v8f v, int lane) { return v.f[lane & 7]; }
static inline float v8f_hmin(v8f v) { return v4f_hmin(v4f_min(v8f_lo(v), v8f_hi(v))); }

/* ---- conversions ---- */

static inline v8i v8f_as_v8i(v8f a) { v8i r; memcpy(r.i, a.f, sizeof r.i); return r; }
static inline v8f v8i_as_v8f(v8i a) { v8f r; memcpy(r.f, a.i, sizeof r.f); return r; }
static inline v8i v8f_to_v8i(v8f a) { v8i r; V8S_MAP_(v8i, i, lane_cvtt(a.f[k])); return r; }
static inline v8i v8f_floor_v8i(v8f a) { return v8f_to_v8i(v8f_floor(a)); }
static inline v8f v8i_to_v8f(v8i a) { v8f r; V8S_MAP_(v8f, f, (float)a.i[k]); return r; }

/* ---- v8i ---- */

static inline v8i v8i_splat(int32_t x) { v8i r; V8S_MAP_(v8i, i, x); return r; }
static inline v8i v8i_zero(void) { return v8i_splat(0); }
static inline v8i v8i_load(const int32_t *p)
{
    assert(((uintptr_t)p & 31u) == 0);
    v8i r;
    memcpy(r.i, p, sizeof r.i);
    return r;
}
static inline v8i v8i_loadu(const int32_t *p) { v8i r; memcpy(r.i, p, sizeof r.i); return r; }
static inline void v8i_store(int32_t *p, v8i v)
{
    assert(((uintptr_t)p & 31u) == 0);
    memcpy(p, v.i, sizeof v.i);
}
static inline void v8i_storeu(int32_t *p, v8i v) { memcpy(p, v.i, sizeof v.i); }
static inline v8i v8i_from_v4i(v4i lo, v4i hi)
{
    v8i r;
    v4i_storeu(r.i, lo);
    v4i_storeu(r.i + 4, hi);
    return r;
}
static inline v4i v8i_lo(v8i v) { return v4i_loadu(v.i); }
static inline v4i v8i_hi(v8i v) { return v4i_loadu(v.i + 4); }
/* Wrapping arithmetic through uint32_t (signed overflow is undefined in C). */
static inline v8i v8i_add(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, (int32_t)((uint32_t)a.i[k] + (uint32_t)b.i[k])); return r; }
static inline v8i v8i_sub(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, (int32_t)((uint32_t)a.i[k] - (uint32_t)b.i[k])); return r; }
static inline v8i v8i_mullo(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, (int32_t)((uint32_t)a.i[k] * (uint32_t)b.i[k])); return r; }
static inline v8i v8i_min(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, a.i[k] < b.i[k] ? a.i[k] : b.i[k]); return r; }
static inline v8i v8i_max(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, a.i[k] > b.i[k] ? a.i[k] : b.i[k]); return r; }
static inline v8i v8i_and(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, a.i[k] & b.i[k]); return r; }
static inline v8i v8i_or(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, a.i[k] | b.i[k]); return r; }
static inline v8i v8i_xor(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, a.i[k] ^ b.i[k]); return r; }
static inline v8i v8i_andnot(v8i a, v8i b) { v8i r; V8S_MAP_(v8i, i, a.i[k] & ~b.i[k]); return r; }
/* SSE's counts: 32 and more (as unsigned) give 0, or the sign for sra. */
static inline v8i v8i_sll(v8i a, int n)
{
    v8i r;
    V8S_MAP_(v8i, i, (uint32_t)n > 31u ? 0 : (int32_t)((uint32_t)a.i[k] << n));
    return r;
}
static inline v8i v8i_srl(v8i a, int n)
{
    v8i r;
    V8S_MAP_(v8i, i, (uint32_t)n > 31u ? 0 : (int32_t)((uint32_t)a.i[k] >> n));
    return r;
}
static inline v8i v8i_sra(v8i a, int n)
{
    v8i r;
    V8S_MAP_(v8i, i, (uint32_t)n > 31u ? (a.i[k] < 0 ? -1 : 0) : (a.i[k] < 0 ? ~(~a.i[k] >> n) : a.i[k] >> n));
    return r;
}
static inline v8b v8i_eq(v8i a, v8i b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.i[k] == b.i[k])); return r; }
static inline v8b v8i_neq(v8i a, v8i b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.i[k] != b.i[k])); return r; }
static inline v8b v8i_lt(v8i a, v8i b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.i[k] < b.i[k])); return r; }
static inline v8b v8i_le(v8i a, v8i b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.i[k] <= b.i[k])); return r; }
static inline v8b v8i_gt(v8i a, v8i b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.i[k] > b.i[k])); return r; }
static inline v8b v8i_ge(v8i a, v8i b) { v8b r; V8S_MAP_(v8b, b, lane_mask(a.i[k] >= b.i[k])); return r; }
static inline v8i v8i_select(v8b m, v8i t, v8i f) { v8i r; V8S_MAP_(v8i, i, m.b[k] ? t.i[k] : f.i[k]); return r; }
static inline int32_t v8i_extract(v8i v, int lane) { return v.i[lane & 7]; }

/* ---- v8b ---- */

static inline v8b v8b_true(void) { v8b r; V8S_MAP_(v8b, b, -1); return r; }
static inline v8b v8b_false(void) { v8b r; V8S_MAP_(v8b, b, 0); return r; }
static inline v8b v8b_from_movemask(int bits) { v8b r; V8S_MAP_(v8b, b, lane_mask((bits >> k) & 1)); return r; }
static inline v8b v8b_and(v8b a, v8b b) { v8b r; V8S_MAP_(v8b, b, a.b[k] & b.b[k]); return r; }
static inline v8b v8b_or(v8b a, v8b b) { v8b r; V8S_MAP_(v8b, b, a.b[k] | b.b[k]); return r; }
static inline v8b v8b_xor(v8b a, v8b b) { v8b r; V8S_MAP_(v8b, b, a.b[k] ^ b.b[k]); return r; }
static inline v8b v8b_andnot(v8b a, v8b b) { v8b r; V8S_MAP_(v8b, b, a.b[k] & ~b.b[k]); return r; }
static inline v8b v8b_not(v8b a) { v8b r; V8S_MAP_(v8b, b, ~a.b[k]); return r; }
static inline v8b v8b_select(v8b m, v8b t, v8b f) { v8b r; V8S_MAP_(v8b, b, m.b[k] ? t.b[k] : f.b[k]); return r; }
static inline int v8b_movemask(v8b a)
{
    int bits = 0;
    for (int k = 0; k < 8; k++)
        bits |= (a.b[k] < 0) << k;
    return bits;
}
static inline bool v8b_any(v8b a) { return v8b_movemask(a) != 0; }
static inline bool v8b_all(v8b a) { return v8b_movemask(a) == 0xff; }
static inline bool v8b_none(v8b a) { return v8b_movemask(a) == 0; }
static inline int v8b_count(v8b a) { return __builtin_popcount((unsigned)v8b_movemask(a)); }
static inline bool v8b_extract(v8b a, int lane) { return a.b[lane & 7] != 0; }
static inline v8f v8b_as_v8f(v8b a) { v8f r; memcpy(r.f, a.b, sizeof r.f); return r; }
static inline v8i v8b_as_v8i(v8b a) { v8i r; memcpy(r.i, a.b, sizeof r.i); return r; }

static inline int v8f_argmin(v8f v)
{
    float h = v8f_hmin(v);
    for (int k = 0; k < 8; k++)
        if (h == h ? v.f[k] == h : v.f[k] != v.f[k])
            return k;
    return 0;
}

#undef V8S_MAP_
#endif
