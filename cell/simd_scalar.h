/* The 4-wide SIMD layer in plain C, one loop over the lanes per operation:
 * the twin of cell/simd_sse.h, chosen when CELLRT_SIMD_SCALAR is defined.
 * It reproduces SSE's answers bit for bit (NaN payloads excepted), so where
 * SSE differs from naive C (min/max, float->int conversion, shifts past 31)
 * the code spells out SSE's rule. The semantics are documented once, in
 * cell/simd.h. Assumes IEEE single floats evaluated in single precision
 * (FLT_EVAL_METHOD 0, true on x86-64) and no contraction into FMA. */
#ifndef CELLRT_SIMD_SCALAR_H
#define CELLRT_SIMD_SCALAR_H

#include <assert.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "cell/simd_lane.h"

#define CELLRT_SIMD_IMPL "scalar"

/* Four floats; aligned as an SSE register so the layouts match. */
typedef struct { _Alignas(16) float f[4]; } v4f;
/* Four int32. */
typedef struct { _Alignas(16) int32_t i[4]; } v4i;
/* Four lane masks, each -1 (all ones) or 0. */
typedef struct { _Alignas(16) int32_t b[4]; } v4b;

/* The lane rules (minss, cvttss2si, ...): cell/simd_lane.h. */

/* ---- v4f: construction, memory ---- */

/* Lanes 0..3 = a, b, c, d. */
static inline v4f v4f_set(float a, float b, float c, float d) { v4f r = {{a, b, c, d}}; return r; }
/* All lanes = x. */
static inline v4f v4f_splat(float x) { return v4f_set(x, x, x, x); }
/* All lanes +0. */
static inline v4f v4f_zero(void) { return v4f_splat(0.0f); }
/* Loads 4 floats from a 16-byte aligned address; checks the alignment that
 * SSE would fault on, so a scalar build does not hide a misaligned load. */
static inline v4f v4f_load(const float *p)
{
    assert(((uintptr_t)p & 15u) == 0);
    v4f r;
    memcpy(r.f, p, sizeof r.f);
    return r;
}
/* Loads 4 floats from any address. */
static inline v4f v4f_loadu(const float *p) { v4f r; memcpy(r.f, p, sizeof r.f); return r; }
/* Stores 4 floats to a 16-byte aligned address. */
static inline void v4f_store(float *p, v4f v)
{
    assert(((uintptr_t)p & 15u) == 0);
    memcpy(p, v.f, sizeof v.f);
}
/* Stores 4 floats to any address. */
static inline void v4f_storeu(float *p, v4f v) { memcpy(p, v.f, sizeof v.f); }

/* ---- v4f: arithmetic ---- */

/* Lane-wise a + b. */
static inline v4f v4f_add(v4f a, v4f b) { for (int k = 0; k < 4; k++) a.f[k] += b.f[k]; return a; }
/* Lane-wise a - b. */
static inline v4f v4f_sub(v4f a, v4f b) { for (int k = 0; k < 4; k++) a.f[k] -= b.f[k]; return a; }
/* Lane-wise a * b. */
static inline v4f v4f_mul(v4f a, v4f b) { for (int k = 0; k < 4; k++) a.f[k] *= b.f[k]; return a; }
/* Lane-wise a / b. */
static inline v4f v4f_div(v4f a, v4f b) { for (int k = 0; k < 4; k++) a.f[k] /= b.f[k]; return a; }
/* a*b + c, two roundings (the build has -ffp-contract=off). */
static inline v4f v4f_madd(v4f a, v4f b, v4f c) { return v4f_add(v4f_mul(a, b), c); }
/* a*b - c. */
static inline v4f v4f_msub(v4f a, v4f b, v4f c) { return v4f_sub(v4f_mul(a, b), c); }
/* c - a*b. */
static inline v4f v4f_nmsub(v4f a, v4f b, v4f c) { return v4f_sub(c, v4f_mul(a, b)); }
/* SSE's minimum rule per lane. */
static inline v4f v4f_min(v4f a, v4f b) { for (int k = 0; k < 4; k++) a.f[k] = lane_min(a.f[k], b.f[k]); return a; }
/* SSE's maximum rule per lane. */
static inline v4f v4f_max(v4f a, v4f b) { for (int k = 0; k < 4; k++) a.f[k] = lane_max(a.f[k], b.f[k]); return a; }
/* min(max(x, lo), hi). */
static inline v4f v4f_clamp(v4f x, v4f lo, v4f hi) { return v4f_min(v4f_max(x, lo), hi); }
/* Clears the sign bit. */
static inline v4f v4f_abs(v4f a)
{
    for (int k = 0; k < 4; k++) a.f[k] = lane_float(lane_bits(a.f[k]) & 0x7fffffffu);
    return a;
}
/* Flips the sign bit. */
static inline v4f v4f_neg(v4f a)
{
    for (int k = 0; k < 4; k++) a.f[k] = lane_float(lane_bits(a.f[k]) ^ 0x80000000u);
    return a;
}
/* Correctly rounded square root; sqrtf is IEEE's, like sqrtps. */
static inline v4f v4f_sqrt(v4f a) { for (int k = 0; k < 4; k++) a.f[k] = sqrtf(a.f[k]); return a; }
/* floorf per lane (roundps with the floor mode gives the same, ±0 included). */
static inline v4f v4f_floor(v4f a) { for (int k = 0; k < 4; k++) a.f[k] = floorf(a.f[k]); return a; }

/* ---- v4f: compares, classification ---- */

/* Ordered a < b. */
static inline v4b v4f_lt(v4f a, v4f b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.f[k] < b.f[k]); return r; }
/* Ordered a <= b. */
static inline v4b v4f_le(v4f a, v4f b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.f[k] <= b.f[k]); return r; }
/* Ordered a > b. */
static inline v4b v4f_gt(v4f a, v4f b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.f[k] > b.f[k]); return r; }
/* Ordered a >= b. */
static inline v4b v4f_ge(v4f a, v4f b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.f[k] >= b.f[k]); return r; }
/* Ordered a == b. */
static inline v4b v4f_eq(v4f a, v4f b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.f[k] == b.f[k]); return r; }
/* Unordered a != b (C's != is already unordered). */
static inline v4b v4f_neq(v4f a, v4f b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.f[k] != b.f[k]); return r; }
/* True where a is NaN. */
static inline v4b v4f_isnan(v4f a) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.f[k] != a.f[k]); return r; }
/* True where a is neither Inf nor NaN, tested on the bits (exponent not all ones). */
static inline v4b v4f_isfinite(v4f a)
{
    v4b r;
    for (int k = 0; k < 4; k++) r.b[k] = lane_mask((lane_bits(a.f[k]) & 0x7f800000u) != 0x7f800000u);
    return r;
}
/* True where the sign bit is set. */
static inline v4b v4f_signbit(v4f a) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(lane_bits(a.f[k]) >> 31); return r; }

/* ---- v4f: bits, select ---- */

/* Lane-wise m ? t : f, bits copied. */
static inline v4f v4f_select(v4b m, v4f t, v4f f) { for (int k = 0; k < 4; k++) if (m.b[k]) f.f[k] = t.f[k]; return f; }
/* Bitwise a & b. */
static inline v4f v4f_and(v4f a, v4f b)
{
    for (int k = 0; k < 4; k++) a.f[k] = lane_float(lane_bits(a.f[k]) & lane_bits(b.f[k]));
    return a;
}
/* Bitwise a | b. */
static inline v4f v4f_or(v4f a, v4f b)
{
    for (int k = 0; k < 4; k++) a.f[k] = lane_float(lane_bits(a.f[k]) | lane_bits(b.f[k]));
    return a;
}
/* Bitwise a & ~b. */
static inline v4f v4f_andnot(v4f a, v4f b)
{
    for (int k = 0; k < 4; k++) a.f[k] = lane_float(lane_bits(a.f[k]) & ~lane_bits(b.f[k]));
    return a;
}
/* Bitwise a ^ b. */
static inline v4f v4f_xor(v4f a, v4f b)
{
    for (int k = 0; k < 4; k++) a.f[k] = lane_float(lane_bits(a.f[k]) ^ lane_bits(b.f[k]));
    return a;
}
/* a with its sign flipped where b's sign bit is set. */
static inline v4f v4f_xorsign(v4f a, v4f b)
{
    for (int k = 0; k < 4; k++) a.f[k] = lane_float(lane_bits(a.f[k]) ^ (lane_bits(b.f[k]) & 0x80000000u));
    return a;
}

/* ---- v4f: lanes ---- */

/* Lane (lane & 3) of v. */
static inline float v4f_extract(v4f v, int lane) { return v.f[lane & 3]; }
/* v with lane (lane & 3) replaced by x. */
static inline v4f v4f_insert(v4f v, int lane, float x) { v.f[lane & 3] = x; return v; }
/* The lane permutation behind v4f_shuffle. */
static inline v4f v4f_shuffle_(v4f a, int i0, int i1, int i2, int i3)
{
    return v4f_set(a.f[i0 & 3], a.f[i1 & 3], a.f[i2 & 3], a.f[i3 & 3]);
}
/* Result lane k = a[ik]. Indices must be constants, as the SSE build needs. */
#define v4f_shuffle(a, i0, i1, i2, i3) v4f_shuffle_((a), (i0), (i1), (i2), (i3))
/* The two-source permutation behind v4f_shuffle2. */
static inline v4f v4f_shuffle2_(v4f a, v4f b, int i0, int i1, int j0, int j1)
{
    return v4f_set(a.f[i0 & 3], a.f[i1 & 3], b.f[j0 & 3], b.f[j1 & 3]);
}
/* Result = {a[i0], a[i1], b[j0], b[j1]}; indices are constants. */
#define v4f_shuffle2(a, b, i0, i1, j0, j1) v4f_shuffle2_((a), (b), (i0), (i1), (j0), (j1))
/* {a0, b0, a1, b1}. */
static inline v4f v4f_unpacklo(v4f a, v4f b) { return v4f_set(a.f[0], b.f[0], a.f[1], b.f[1]); }
/* {a2, b2, a3, b3}. */
static inline v4f v4f_unpackhi(v4f a, v4f b) { return v4f_set(a.f[2], b.f[2], a.f[3], b.f[3]); }
/* Transposes the 4x4 matrix whose rows are *r0..*r3, in place. */
static inline void v4f_transpose(v4f *r0, v4f *r1, v4f *r2, v4f *r3)
{
    v4f *row[4] = {r0, r1, r2, r3};
    float m[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            m[j][i] = row[i]->f[j];
    for (int i = 0; i < 4; i++)
        memcpy(row[i]->f, m[i], sizeof m[i]);
}
/* Lane i = a[(i+1)&3]. */
#define v4f_rot1(a) v4f_shuffle(a, 1, 2, 3, 0)
/* Lane i = a[(i+2)&3]. */
#define v4f_rot2(a) v4f_shuffle(a, 2, 3, 0, 1)
/* Lane i = a[(i+3)&3]. */
#define v4f_rot3(a) v4f_shuffle(a, 3, 0, 1, 2)
/* {a1, a2, a0, a3}. */
#define v4f_rotxyz1(a) v4f_shuffle(a, 1, 2, 0, 3)
/* {a2, a0, a1, a3}. */
#define v4f_rotxyz2(a) v4f_shuffle(a, 2, 0, 1, 3)

/* ---- v4f: across lanes ---- */

/* The SSE build's reduction tree: min(min(a0, a2), min(a1, a3)). */
static inline float v4f_hmin(v4f v) { return lane_min(lane_min(v.f[0], v.f[2]), lane_min(v.f[1], v.f[3])); }
/* max(max(a0, a2), max(a1, a3)). */
static inline float v4f_hmax(v4f v) { return lane_max(lane_max(v.f[0], v.f[2]), lane_max(v.f[1], v.f[3])); }
/* Lowest lane equal to m, or holding a NaN when m is NaN (never none: m is a lane's value). */
static inline int v4f_lane_of_(v4f v, float m)
{
    for (int k = 0; k < 4; k++)
        if (v.f[k] == m || (v.f[k] != v.f[k] && m != m))
            return k;
    return 4;
}
/* Lowest lane holding v4f_hmin(v). */
static inline int v4f_argmin(v4f v) { return v4f_lane_of_(v, v4f_hmin(v)); }
/* Lowest lane holding v4f_hmax(v). */
static inline int v4f_argmax(v4f v) { return v4f_lane_of_(v, v4f_hmax(v)); }

/* ---- v4f: conversions ---- */

/* Same bits as int32 lanes. */
static inline v4i v4f_as_v4i(v4f a) { v4i r; memcpy(r.i, a.f, sizeof r.i); return r; }
/* Truncates; NaN and out-of-range give INT32_MIN. */
static inline v4i v4f_to_v4i(v4f a) { v4i r; for (int k = 0; k < 4; k++) r.i[k] = lane_cvtt(a.f[k]); return r; }
/* Rounds toward -Inf; NaN and out-of-range give INT32_MIN. */
static inline v4i v4f_floor_v4i(v4f a) { return v4f_to_v4i(v4f_floor(a)); }

/* ---- v4i: construction, memory ---- */

/* Lanes 0..3 = a, b, c, d. */
static inline v4i v4i_set(int32_t a, int32_t b, int32_t c, int32_t d) { v4i r = {{a, b, c, d}}; return r; }
/* All lanes = x. */
static inline v4i v4i_splat(int32_t x) { return v4i_set(x, x, x, x); }
static inline v4i v4i_from_bytes(uint32_t x)
{
    return v4i_set((int32_t)(x & 255u), (int32_t)(x >> 8 & 255u), (int32_t)(x >> 16 & 255u),
                   (int32_t)(x >> 24));
}
/* All lanes 0. */
static inline v4i v4i_zero(void) { return v4i_splat(0); }
/* Loads 4 int32 from a 16-byte aligned address. */
static inline v4i v4i_load(const int32_t *p)
{
    assert(((uintptr_t)p & 15u) == 0);
    v4i r;
    memcpy(r.i, p, sizeof r.i);
    return r;
}
/* Loads 4 int32 from any address. */
static inline v4i v4i_loadu(const int32_t *p) { v4i r; memcpy(r.i, p, sizeof r.i); return r; }
/* Stores 4 int32 to a 16-byte aligned address. */
static inline void v4i_store(int32_t *p, v4i v)
{
    assert(((uintptr_t)p & 15u) == 0);
    memcpy(p, v.i, sizeof v.i);
}
/* Stores 4 int32 to any address. */
static inline void v4i_storeu(int32_t *p, v4i v) { memcpy(p, v.i, sizeof v.i); }

/* ---- v4i: arithmetic ---- */

/* Lane-wise a + b, wrapping (in uint32, where overflow is defined). */
static inline v4i v4i_add(v4i a, v4i b)
{
    for (int k = 0; k < 4; k++) a.i[k] = (int32_t)((uint32_t)a.i[k] + (uint32_t)b.i[k]);
    return a;
}
/* Lane-wise a - b, wrapping. */
static inline v4i v4i_sub(v4i a, v4i b)
{
    for (int k = 0; k < 4; k++) a.i[k] = (int32_t)((uint32_t)a.i[k] - (uint32_t)b.i[k]);
    return a;
}
/* Low 32 bits of a * b. */
static inline v4i v4i_mullo(v4i a, v4i b)
{
    for (int k = 0; k < 4; k++) a.i[k] = (int32_t)((uint32_t)a.i[k] * (uint32_t)b.i[k]);
    return a;
}
/* Lane-wise m ? t : f. */
static inline v4i v4i_select(v4b m, v4i t, v4i f) { for (int k = 0; k < 4; k++) if (m.b[k]) f.i[k] = t.i[k]; return f; }
/* Signed lane-wise minimum. */
static inline v4i v4i_min(v4i a, v4i b) { for (int k = 0; k < 4; k++) if (b.i[k] < a.i[k]) a.i[k] = b.i[k]; return a; }
/* Signed lane-wise maximum. */
static inline v4i v4i_max(v4i a, v4i b) { for (int k = 0; k < 4; k++) if (b.i[k] > a.i[k]) a.i[k] = b.i[k]; return a; }
/* min(max(x, lo), hi). */
static inline v4i v4i_clamp(v4i x, v4i lo, v4i hi) { return v4i_min(v4i_max(x, lo), hi); }

/* ---- v4i: bits, shifts ---- */

/* Bitwise a & b. */
static inline v4i v4i_and(v4i a, v4i b) { for (int k = 0; k < 4; k++) a.i[k] &= b.i[k]; return a; }
/* Bitwise a | b. */
static inline v4i v4i_or(v4i a, v4i b) { for (int k = 0; k < 4; k++) a.i[k] |= b.i[k]; return a; }
/* Bitwise a & ~b. */
static inline v4i v4i_andnot(v4i a, v4i b) { for (int k = 0; k < 4; k++) a.i[k] &= ~b.i[k]; return a; }
/* Bitwise a ^ b. */
static inline v4i v4i_xor(v4i a, v4i b) { for (int k = 0; k < 4; k++) a.i[k] ^= b.i[k]; return a; }
/* Shift left by n; counts past 31 give 0 as pslld does (C leaves them undefined). */
static inline v4i v4i_sll(v4i a, int n)
{
    for (int k = 0; k < 4; k++) a.i[k] = (unsigned)n > 31u ? 0 : (int32_t)((uint32_t)a.i[k] << n);
    return a;
}
/* Logical shift right by n; counts past 31 give 0. */
static inline v4i v4i_srl(v4i a, int n)
{
    for (int k = 0; k < 4; k++) a.i[k] = (unsigned)n > 31u ? 0 : (int32_t)((uint32_t)a.i[k] >> n);
    return a;
}
/* Arithmetic shift right by n; counts past 31 act as 31 (fill with the sign).
 * GCC shifts negative signed values arithmetically. */
static inline v4i v4i_sra(v4i a, int n)
{
    int s = (unsigned)n > 31u ? 31 : n;
    for (int k = 0; k < 4; k++) a.i[k] >>= s;
    return a;
}

/* ---- v4i: compares (signed) ---- */

/* a == b. */
static inline v4b v4i_eq(v4i a, v4i b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.i[k] == b.i[k]); return r; }
/* a != b. */
static inline v4b v4i_neq(v4i a, v4i b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.i[k] != b.i[k]); return r; }
/* a < b. */
static inline v4b v4i_lt(v4i a, v4i b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.i[k] < b.i[k]); return r; }
/* a > b. */
static inline v4b v4i_gt(v4i a, v4i b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.i[k] > b.i[k]); return r; }
/* a <= b. */
static inline v4b v4i_le(v4i a, v4i b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.i[k] <= b.i[k]); return r; }
/* a >= b. */
static inline v4b v4i_ge(v4i a, v4i b) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask(a.i[k] >= b.i[k]); return r; }

/* ---- v4i: lanes ---- */

/* Lane (lane & 3) of v. */
static inline int32_t v4i_extract(v4i v, int lane) { return v.i[lane & 3]; }
/* v with lane (lane & 3) replaced by x. */
static inline v4i v4i_insert(v4i v, int lane, int32_t x) { v.i[lane & 3] = x; return v; }
/* The lane permutation behind v4i_shuffle. */
static inline v4i v4i_shuffle_(v4i a, int i0, int i1, int i2, int i3)
{
    return v4i_set(a.i[i0 & 3], a.i[i1 & 3], a.i[i2 & 3], a.i[i3 & 3]);
}
/* Result lane k = a[ik]; indices are constants. */
#define v4i_shuffle(a, i0, i1, i2, i3) v4i_shuffle_((a), (i0), (i1), (i2), (i3))
/* Lane i = a[(i+1)&3]. */
#define v4i_rot1(a) v4i_shuffle(a, 1, 2, 3, 0)
/* Lane i = a[(i+2)&3]. */
#define v4i_rot2(a) v4i_shuffle(a, 2, 3, 0, 1)
/* Lane i = a[(i+3)&3]. */
#define v4i_rot3(a) v4i_shuffle(a, 3, 0, 1, 2)
/* {a1, a2, a0, a3}. */
#define v4i_rotxyz1(a) v4i_shuffle(a, 1, 2, 0, 3)
/* {a2, a0, a1, a3}. */
#define v4i_rotxyz2(a) v4i_shuffle(a, 2, 0, 1, 3)

/* ---- v4i: across lanes ---- */

/* a0 | a1 | a2 | a3 in every lane. */
static inline v4i v4i_orx(v4i a) { return v4i_splat(a.i[0] | a.i[1] | a.i[2] | a.i[3]); }
/* a0 + a1 + a2 + a3, wrapping. */
static inline int32_t v4i_hsum(v4i a)
{
    return (int32_t)((uint32_t)a.i[0] + (uint32_t)a.i[1] + (uint32_t)a.i[2] + (uint32_t)a.i[3]);
}

/* ---- v4i: conversions ---- */

/* Same bits as float lanes. */
static inline v4f v4i_as_v4f(v4i a) { v4f r; memcpy(r.f, a.i, sizeof r.f); return r; }
/* Nearest float of each int32 (C rounds by the current mode: to nearest, as cvtdq2ps). */
static inline v4f v4i_to_v4f(v4i a) { v4f r; for (int k = 0; k < 4; k++) r.f[k] = (float)a.i[k]; return r; }

/* ---- v4b ---- */

/* All lanes true. */
static inline v4b v4b_true(void) { v4b r = {{-1, -1, -1, -1}}; return r; }
/* All lanes false. */
static inline v4b v4b_false(void) { v4b r = {{0, 0, 0, 0}}; return r; }
/* Lane i true iff bit i of bits is set. */
static inline v4b v4b_from_movemask(int bits) { v4b r; for (int k = 0; k < 4; k++) r.b[k] = lane_mask((bits >> k) & 1); return r; }
/* a && b. */
static inline v4b v4b_and(v4b a, v4b b) { for (int k = 0; k < 4; k++) a.b[k] &= b.b[k]; return a; }
/* a || b. */
static inline v4b v4b_or(v4b a, v4b b) { for (int k = 0; k < 4; k++) a.b[k] |= b.b[k]; return a; }
/* a != b. */
static inline v4b v4b_xor(v4b a, v4b b) { for (int k = 0; k < 4; k++) a.b[k] ^= b.b[k]; return a; }
/* a && !b. */
static inline v4b v4b_andnot(v4b a, v4b b) { for (int k = 0; k < 4; k++) a.b[k] &= ~b.b[k]; return a; }
/* !a. */
static inline v4b v4b_not(v4b a) { for (int k = 0; k < 4; k++) a.b[k] = ~a.b[k]; return a; }
/* Lane-wise m ? t : f. */
static inline v4b v4b_select(v4b m, v4b t, v4b f) { for (int k = 0; k < 4; k++) if (m.b[k]) f.b[k] = t.b[k]; return f; }
/* Bit i = lane i. */
static inline int v4b_movemask(v4b a)
{
    int bits = 0;
    for (int k = 0; k < 4; k++) bits |= (a.b[k] & 1) << k;
    return bits;
}
/* Some lane true. */
static inline bool v4b_any(v4b a) { return v4b_movemask(a) != 0; }
/* Every lane true. */
static inline bool v4b_all(v4b a) { return v4b_movemask(a) == 15; }
/* No lane true. */
static inline bool v4b_none(v4b a) { return v4b_movemask(a) == 0; }
/* Number of true lanes. */
static inline int v4b_count(v4b a) { return __builtin_popcount((unsigned)v4b_movemask(a)); }
/* Lane (lane & 3) of a. */
static inline bool v4b_extract(v4b a, int lane) { return a.b[lane & 3] != 0; }
/* The mask as float bits. */
static inline v4f v4b_as_v4f(v4b a) { v4f r; memcpy(r.f, a.b, sizeof r.f); return r; }
/* The mask as int32 lanes, -1 or 0. */
static inline v4i v4b_as_v4i(v4b a) { v4i r; memcpy(r.i, a.b, sizeof r.i); return r; }

#endif
