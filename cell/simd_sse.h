/* The 4-wide SIMD layer over SSE: SSE4.1 where it saves instructions (blendv,
 * pminsd/pmaxsd, pmulld, roundps), SSE2 otherwise, chosen by __SSE4_1__.
 * The operations and their exact semantics are documented once, in
 * cell/simd.h; this file only says why an implementation is the way it is.
 * cell/simd_scalar.h must give bitwise the same results (NaN payloads
 * excepted), so every trick here has a plain-C twin there.
 *
 * The types wrap the SSE registers in structs so that a float vector, an int
 * vector and a mask never convert into each other silently (Embree's vfloat4,
 * vint4, vboolf4). Members are private: use the v4*_as_* casts. */
#ifndef CELLRT_SIMD_SSE_H
#define CELLRT_SIMD_SSE_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __SSE4_1__
#include <smmintrin.h>
#define CELLRT_SIMD_IMPL "sse4.1"
#else
#include <emmintrin.h>
#define CELLRT_SIMD_IMPL "sse2"
#endif

/* Four floats in one SSE register. */
typedef struct { __m128 m; } v4f;
/* Four int32 in one SSE register. */
typedef struct { __m128i m; } v4i;
/* Four lane masks, each all-ones or all-zero, kept as float bits so that
 * movmskps and blendvps take them as they are. */
typedef struct { __m128 m; } v4b;

/* ---- wrapping (private; the shuffle macros need expression forms) ---- */

/* Wraps a float register; the macros below use it instead of compound literals. */
static inline v4f v4f_wrap_(__m128 m) { v4f r; r.m = m; return r; }
/* Wraps an int register. */
static inline v4i v4i_wrap_(__m128i m) { v4i r; r.m = m; return r; }
/* Wraps a mask register; callers guarantee all-ones or zero lanes. */
static inline v4b v4b_wrap_(__m128 m) { v4b r; r.m = m; return r; }

/* ---- v4f: construction, memory ---- */

/* Lanes 0..3 = a, b, c, d (memory order, unlike _mm_set_ps). */
static inline v4f v4f_set(float a, float b, float c, float d) { return v4f_wrap_(_mm_setr_ps(a, b, c, d)); }
/* All lanes = x. */
static inline v4f v4f_splat(float x) { return v4f_wrap_(_mm_set1_ps(x)); }
/* All lanes +0. */
static inline v4f v4f_zero(void) { return v4f_wrap_(_mm_setzero_ps()); }
/* Loads 4 floats from a 16-byte aligned address. */
static inline v4f v4f_load(const float *p) { return v4f_wrap_(_mm_load_ps(p)); }
/* Loads 4 floats from any address. */
static inline v4f v4f_loadu(const float *p) { return v4f_wrap_(_mm_loadu_ps(p)); }
/* Stores 4 floats to a 16-byte aligned address. */
static inline void v4f_store(float *p, v4f v) { _mm_store_ps(p, v.m); }
/* Stores 4 floats to any address. */
static inline void v4f_storeu(float *p, v4f v) { _mm_storeu_ps(p, v.m); }

/* ---- v4f: arithmetic ---- */

/* Lane-wise a + b. */
static inline v4f v4f_add(v4f a, v4f b) { return v4f_wrap_(_mm_add_ps(a.m, b.m)); }
/* Lane-wise a - b. */
static inline v4f v4f_sub(v4f a, v4f b) { return v4f_wrap_(_mm_sub_ps(a.m, b.m)); }
/* Lane-wise a * b. */
static inline v4f v4f_mul(v4f a, v4f b) { return v4f_wrap_(_mm_mul_ps(a.m, b.m)); }
/* Lane-wise a / b, correctly rounded (divps, never rcpps). */
static inline v4f v4f_div(v4f a, v4f b) { return v4f_wrap_(_mm_div_ps(a.m, b.m)); }
/* a*b + c with two roundings: a fused form would differ from the scalar twin. */
static inline v4f v4f_madd(v4f a, v4f b, v4f c) { return v4f_wrap_(_mm_add_ps(_mm_mul_ps(a.m, b.m), c.m)); }
/* a*b - c with two roundings. */
static inline v4f v4f_msub(v4f a, v4f b, v4f c) { return v4f_wrap_(_mm_sub_ps(_mm_mul_ps(a.m, b.m), c.m)); }
/* c - a*b with two roundings. */
static inline v4f v4f_nmsub(v4f a, v4f b, v4f c) { return v4f_wrap_(_mm_sub_ps(c.m, _mm_mul_ps(a.m, b.m))); }
/* minps: a < b ? a : b, so b when either is NaN or both are zero. */
static inline v4f v4f_min(v4f a, v4f b) { return v4f_wrap_(_mm_min_ps(a.m, b.m)); }
/* maxps: a > b ? a : b, so b when either is NaN or both are zero. */
static inline v4f v4f_max(v4f a, v4f b) { return v4f_wrap_(_mm_max_ps(a.m, b.m)); }
/* min(max(x, lo), hi): a NaN x becomes lo (maxps returns its second operand). */
static inline v4f v4f_clamp(v4f x, v4f lo, v4f hi) { return v4f_min(v4f_max(x, lo), hi); }
/* Clears the sign bit (also of NaN), as fabsf does. */
static inline v4f v4f_abs(v4f a) { return v4f_wrap_(_mm_and_ps(a.m, _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)))); }
/* Flips the sign bit (also of 0 and NaN), as unary minus does. */
static inline v4f v4f_neg(v4f a) { return v4f_wrap_(_mm_xor_ps(a.m, _mm_set1_ps(-0.0f))); }
/* Correctly rounded square root (sqrtps, never rsqrtps). */
static inline v4f v4f_sqrt(v4f a) { return v4f_wrap_(_mm_sqrt_ps(a.m)); }

/* Largest integer <= a, as a float; floorf's results for ±0, ±Inf and NaN. */
static inline v4f v4f_floor(v4f a)
{
#ifdef __SSE4_1__
    return v4f_wrap_(_mm_floor_ps(a.m));
#else
    /* Below 2^23 the float goes through int32 exactly; truncation rounds toward
     * zero, so negative non-integers come back one too high and get 1 taken
     * off. OR-ing in the input's sign keeps floor(-0) = -0 (the only case
     * where the int path loses a sign: (-1, 0) already gives -1). From 2^23
     * up, and for Inf and NaN, the input is its own floor. */
    __m128 sign = _mm_set1_ps(-0.0f);
    __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(a.m));
    t = _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, a.m), _mm_set1_ps(1.0f)));
    t = _mm_or_ps(t, _mm_and_ps(a.m, sign));
    __m128 small = _mm_cmplt_ps(_mm_andnot_ps(sign, a.m), _mm_set1_ps(8388608.0f));
    return v4f_wrap_(_mm_or_ps(_mm_and_ps(small, t), _mm_andnot_ps(small, a.m)));
#endif
}

/* ---- v4f: compares, classification ---- */

/* Ordered a < b: false if either is NaN. */
static inline v4b v4f_lt(v4f a, v4f b) { return v4b_wrap_(_mm_cmplt_ps(a.m, b.m)); }
/* Ordered a <= b. */
static inline v4b v4f_le(v4f a, v4f b) { return v4b_wrap_(_mm_cmple_ps(a.m, b.m)); }
/* Ordered a > b. */
static inline v4b v4f_gt(v4f a, v4f b) { return v4b_wrap_(_mm_cmpgt_ps(a.m, b.m)); }
/* Ordered a >= b. */
static inline v4b v4f_ge(v4f a, v4f b) { return v4b_wrap_(_mm_cmpge_ps(a.m, b.m)); }
/* Ordered a == b (+0 == -0). */
static inline v4b v4f_eq(v4f a, v4f b) { return v4b_wrap_(_mm_cmpeq_ps(a.m, b.m)); }
/* Unordered a != b: true if either is NaN, as C's != is. */
static inline v4b v4f_neq(v4f a, v4f b) { return v4b_wrap_(_mm_cmpneq_ps(a.m, b.m)); }
/* True where a is NaN (any sign, any payload). */
static inline v4b v4f_isnan(v4f a) { return v4b_wrap_(_mm_cmpunord_ps(a.m, a.m)); }
/* True where a is neither Inf nor NaN: |a| < Inf is false for both. */
static inline v4b v4f_isfinite(v4f a)
{
    __m128 abs = _mm_and_ps(a.m, _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)));
    return v4b_wrap_(_mm_cmplt_ps(abs, _mm_castsi128_ps(_mm_set1_epi32(0x7f800000))));
}
/* True where the sign bit is set: -0, negatives, -Inf, negative NaN. The
 * arithmetic shift spreads the sign bit over the lane. */
static inline v4b v4f_signbit(v4f a) { return v4b_wrap_(_mm_castsi128_ps(_mm_srai_epi32(_mm_castps_si128(a.m), 31))); }

/* ---- v4f: bits, select ---- */

/* Lane-wise m ? t : f, bits copied unchanged. blendvps reads only each lane's
 * top bit, the SSE2 and/andnot/or all of it; masks are whole, so both agree. */
static inline v4f v4f_select(v4b m, v4f t, v4f f)
{
#ifdef __SSE4_1__
    return v4f_wrap_(_mm_blendv_ps(f.m, t.m, m.m));
#else
    return v4f_wrap_(_mm_or_ps(_mm_and_ps(m.m, t.m), _mm_andnot_ps(m.m, f.m)));
#endif
}
/* Bitwise a & b. */
static inline v4f v4f_and(v4f a, v4f b) { return v4f_wrap_(_mm_and_ps(a.m, b.m)); }
/* Bitwise a | b. */
static inline v4f v4f_or(v4f a, v4f b) { return v4f_wrap_(_mm_or_ps(a.m, b.m)); }
/* Bitwise a & ~b (SPU spu_andc; note _mm_andnot_ps(x, y) is ~x & y). */
static inline v4f v4f_andnot(v4f a, v4f b) { return v4f_wrap_(_mm_andnot_ps(b.m, a.m)); }
/* Bitwise a ^ b. */
static inline v4f v4f_xor(v4f a, v4f b) { return v4f_wrap_(_mm_xor_ps(a.m, b.m)); }
/* a with its sign flipped where b's sign bit is set (a * sign(b) without a multiply). */
static inline v4f v4f_xorsign(v4f a, v4f b) { return v4f_wrap_(_mm_xor_ps(a.m, _mm_and_ps(b.m, _mm_set1_ps(-0.0f)))); }

/* ---- v4f: lanes ---- */

/* Lane (lane & 3) of v; with a constant lane the store folds into a shuffle. */
static inline float v4f_extract(v4f v, int lane)
{
    float t[4];
    _mm_storeu_ps(t, v.m);
    return t[lane & 3];
}
/* v with lane (lane & 3) replaced by x. */
static inline v4f v4f_insert(v4f v, int lane, float x)
{
    __m128 m = _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_setr_epi32(0, 1, 2, 3), _mm_set1_epi32(lane & 3)));
    return v4f_select(v4b_wrap_(m), v4f_splat(x), v);
}
/* The shuffle immediate for result lanes 0..3 taking source lanes i0..i3. */
#define CELLRT_SHUF_(i0, i1, i2, i3) \
    ((((i3) & 3) << 6) | (((i2) & 3) << 4) | (((i1) & 3) << 2) | ((i0) & 3))
/* Result lane k = a[ik]; indices are constants. pshufd rather than shufps so
 * that a is evaluated once. */
#define v4f_shuffle(a, i0, i1, i2, i3) \
    v4f_wrap_(_mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128((a).m), CELLRT_SHUF_(i0, i1, i2, i3))))
/* Result = {a[i0], a[i1], b[j0], b[j1]} (shufps); indices are constants. */
#define v4f_shuffle2(a, b, i0, i1, j0, j1) \
    v4f_wrap_(_mm_shuffle_ps((a).m, (b).m, CELLRT_SHUF_(i0, i1, j0, j1)))
/* {a0, b0, a1, b1}. */
static inline v4f v4f_unpacklo(v4f a, v4f b) { return v4f_wrap_(_mm_unpacklo_ps(a.m, b.m)); }
/* {a2, b2, a3, b3}. */
static inline v4f v4f_unpackhi(v4f a, v4f b) { return v4f_wrap_(_mm_unpackhi_ps(a.m, b.m)); }
/* Transposes the 4x4 matrix whose rows are *r0..*r3, in place (AoS <-> SoA). */
static inline void v4f_transpose(v4f *r0, v4f *r1, v4f *r2, v4f *r3)
{
    __m128 t0 = _mm_unpacklo_ps(r0->m, r1->m); /* a0 b0 a1 b1 */
    __m128 t1 = _mm_unpacklo_ps(r2->m, r3->m); /* c0 d0 c1 d1 */
    __m128 t2 = _mm_unpackhi_ps(r0->m, r1->m); /* a2 b2 a3 b3 */
    __m128 t3 = _mm_unpackhi_ps(r2->m, r3->m); /* c2 d2 c3 d3 */
    r0->m = _mm_movelh_ps(t0, t1);
    r1->m = _mm_movehl_ps(t1, t0);
    r2->m = _mm_movelh_ps(t2, t3);
    r3->m = _mm_movehl_ps(t3, t2);
}
/* Lane i = a[(i+1)&3]: {a1, a2, a3, a0} (SPU spu_rlqwbyte(a, 4)). */
#define v4f_rot1(a) v4f_shuffle(a, 1, 2, 3, 0)
/* Lane i = a[(i+2)&3]: {a2, a3, a0, a1}. */
#define v4f_rot2(a) v4f_shuffle(a, 2, 3, 0, 1)
/* Lane i = a[(i+3)&3]: {a3, a0, a1, a2}. */
#define v4f_rot3(a) v4f_shuffle(a, 3, 0, 1, 2)
/* x, y, z rotated by one, lane 3 kept: {a1, a2, a0, a3} (the paper's rot3_1). */
#define v4f_rotxyz1(a) v4f_shuffle(a, 1, 2, 0, 3)
/* x, y, z rotated by two, lane 3 kept: {a2, a0, a1, a3} (the paper's rot3_2). */
#define v4f_rotxyz2(a) v4f_shuffle(a, 2, 0, 1, 3)

/* ---- v4f: across lanes ---- */

/* min(min(a0, a2), min(a1, a3)) with v4f_min's rule; the scalar twin uses the
 * same tree, which matters only when NaN or ±0 make min order-dependent. */
static inline float v4f_hmin(v4f v)
{
    __m128 t = _mm_min_ps(v.m, _mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128(v.m), CELLRT_SHUF_(2, 3, 0, 1))));
    t = _mm_min_ps(t, _mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128(t), CELLRT_SHUF_(1, 0, 3, 2))));
    return _mm_cvtss_f32(t);
}
/* max(max(a0, a2), max(a1, a3)) with v4f_max's rule. */
static inline float v4f_hmax(v4f v)
{
    __m128 t = _mm_max_ps(v.m, _mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128(v.m), CELLRT_SHUF_(2, 3, 0, 1))));
    t = _mm_max_ps(t, _mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128(t), CELLRT_SHUF_(1, 0, 3, 2))));
    return _mm_cvtss_f32(t);
}
/* Lowest lane equal to m, or holding a NaN when m is NaN. min/max return one
 * of their operands, so m is some lane's value and the mask is never empty. */
static inline int v4f_lane_of_(v4f v, float m)
{
    __m128 s = _mm_set1_ps(m);
    __m128 hit = _mm_or_ps(_mm_cmpeq_ps(v.m, s), _mm_and_ps(_mm_cmpunord_ps(v.m, v.m), _mm_cmpunord_ps(s, s)));
    return __builtin_ctz((unsigned)_mm_movemask_ps(hit) | 16u);
}
/* Lowest lane holding v4f_hmin(v) (the nearest hit of 4). */
static inline int v4f_argmin(v4f v) { return v4f_lane_of_(v, v4f_hmin(v)); }
/* Lowest lane holding v4f_hmax(v). */
static inline int v4f_argmax(v4f v) { return v4f_lane_of_(v, v4f_hmax(v)); }

/* ---- v4f: conversions ---- */

/* Same bits as int32 lanes. */
static inline v4i v4f_as_v4i(v4f a) { return v4i_wrap_(_mm_castps_si128(a.m)); }
/* Truncates toward zero; NaN and out-of-range give INT32_MIN, as cvttps2dq
 * does at run time. GCC folds the instruction on constants by C's rules
 * instead (NaN -> 0, 3e9 -> INT32_MAX), so lanes with |a| >= 2^31 or NaN are
 * set to INT32_MIN explicitly; -2^31 itself converts to INT32_MIN anyway. */
static inline v4i v4f_to_v4i(v4f a)
{
    __m128i t = _mm_cvttps_epi32(a.m);
    __m128i ok = _mm_castps_si128(_mm_cmplt_ps(_mm_andnot_ps(_mm_set1_ps(-0.0f), a.m), _mm_set1_ps(2147483648.0f)));
    __m128i bad = _mm_set1_epi32(INT32_MIN);
#ifdef __SSE4_1__
    return v4i_wrap_(_mm_blendv_epi8(bad, t, ok));
#else
    return v4i_wrap_(_mm_or_si128(_mm_and_si128(ok, t), _mm_andnot_si128(ok, bad)));
#endif
}
/* Rounds toward -Inf to int32; NaN and out-of-range give INT32_MIN. */
static inline v4i v4f_floor_v4i(v4f a) { return v4f_to_v4i(v4f_floor(a)); }

/* ---- v4i: construction, memory ---- */

/* Lanes 0..3 = a, b, c, d. */
static inline v4i v4i_set(int32_t a, int32_t b, int32_t c, int32_t d) { return v4i_wrap_(_mm_setr_epi32(a, b, c, d)); }
/* All lanes = x. */
static inline v4i v4i_splat(int32_t x) { return v4i_wrap_(_mm_set1_epi32(x)); }
static inline v4i v4i_from_bytes(uint32_t x) { return v4i_wrap_(_mm_cvtepu8_epi32(_mm_cvtsi32_si128((int)x))); }
/* All lanes 0. */
static inline v4i v4i_zero(void) { return v4i_wrap_(_mm_setzero_si128()); }
/* Loads 4 int32 from a 16-byte aligned address. */
static inline v4i v4i_load(const int32_t *p) { return v4i_wrap_(_mm_load_si128((const __m128i *)(const void *)p)); }
/* Loads 4 int32 from any address. */
static inline v4i v4i_loadu(const int32_t *p) { return v4i_wrap_(_mm_loadu_si128((const __m128i *)(const void *)p)); }
/* Stores 4 int32 to a 16-byte aligned address. */
static inline void v4i_store(int32_t *p, v4i v) { _mm_store_si128((__m128i *)(void *)p, v.m); }
/* Stores 4 int32 to any address. */
static inline void v4i_storeu(int32_t *p, v4i v) { _mm_storeu_si128((__m128i *)(void *)p, v.m); }

/* ---- v4i: arithmetic ---- */

/* Lane-wise a + b, wrapping. */
static inline v4i v4i_add(v4i a, v4i b) { return v4i_wrap_(_mm_add_epi32(a.m, b.m)); }
/* Lane-wise a - b, wrapping. */
static inline v4i v4i_sub(v4i a, v4i b) { return v4i_wrap_(_mm_sub_epi32(a.m, b.m)); }
/* Low 32 bits of a * b (signed and unsigned agree there). */
static inline v4i v4i_mullo(v4i a, v4i b)
{
#ifdef __SSE4_1__
    return v4i_wrap_(_mm_mullo_epi32(a.m, b.m));
#else
    /* pmuludq multiplies lanes 0 and 2 into 64 bits; lanes 1 and 3 go through
     * it shifted down, and the low halves are woven back together. */
    __m128i p02 = _mm_mul_epu32(a.m, b.m);
    __m128i p13 = _mm_mul_epu32(_mm_srli_epi64(a.m, 32), _mm_srli_epi64(b.m, 32));
    return v4i_wrap_(_mm_unpacklo_epi32(_mm_shuffle_epi32(p02, CELLRT_SHUF_(0, 2, 0, 0)),
                                        _mm_shuffle_epi32(p13, CELLRT_SHUF_(0, 2, 0, 0))));
#endif
}
/* Lane-wise m ? t : f. */
static inline v4i v4i_select(v4b m, v4i t, v4i f)
{
#ifdef __SSE4_1__
    return v4i_wrap_(_mm_blendv_epi8(f.m, t.m, _mm_castps_si128(m.m)));
#else
    __m128i mi = _mm_castps_si128(m.m);
    return v4i_wrap_(_mm_or_si128(_mm_and_si128(mi, t.m), _mm_andnot_si128(mi, f.m)));
#endif
}
/* Signed lane-wise minimum. */
static inline v4i v4i_min(v4i a, v4i b)
{
#ifdef __SSE4_1__
    return v4i_wrap_(_mm_min_epi32(a.m, b.m));
#else
    return v4i_select(v4b_wrap_(_mm_castsi128_ps(_mm_cmplt_epi32(a.m, b.m))), a, b);
#endif
}
/* Signed lane-wise maximum. */
static inline v4i v4i_max(v4i a, v4i b)
{
#ifdef __SSE4_1__
    return v4i_wrap_(_mm_max_epi32(a.m, b.m));
#else
    return v4i_select(v4b_wrap_(_mm_castsi128_ps(_mm_cmpgt_epi32(a.m, b.m))), a, b);
#endif
}
/* min(max(x, lo), hi): hi wins if lo > hi. */
static inline v4i v4i_clamp(v4i x, v4i lo, v4i hi) { return v4i_min(v4i_max(x, lo), hi); }

/* ---- v4i: bits, shifts ---- */

/* Bitwise a & b. */
static inline v4i v4i_and(v4i a, v4i b) { return v4i_wrap_(_mm_and_si128(a.m, b.m)); }
/* Bitwise a | b. */
static inline v4i v4i_or(v4i a, v4i b) { return v4i_wrap_(_mm_or_si128(a.m, b.m)); }
/* Bitwise a & ~b. */
static inline v4i v4i_andnot(v4i a, v4i b) { return v4i_wrap_(_mm_andnot_si128(b.m, a.m)); }
/* Bitwise a ^ b. */
static inline v4i v4i_xor(v4i a, v4i b) { return v4i_wrap_(_mm_xor_si128(a.m, b.m)); }
/* Shift left by n (0..31; 32..255 give 0, as pslld does). */
static inline v4i v4i_sll(v4i a, int n) { return v4i_wrap_(_mm_slli_epi32(a.m, n)); }
/* Logical shift right by n (0..31; 32..255 give 0). */
static inline v4i v4i_srl(v4i a, int n) { return v4i_wrap_(_mm_srli_epi32(a.m, n)); }
/* Arithmetic shift right by n (0..31; 32..255 fill with the sign). */
static inline v4i v4i_sra(v4i a, int n) { return v4i_wrap_(_mm_srai_epi32(a.m, n)); }

/* ---- v4i: compares (signed) ---- */

/* a == b. */
static inline v4b v4i_eq(v4i a, v4i b) { return v4b_wrap_(_mm_castsi128_ps(_mm_cmpeq_epi32(a.m, b.m))); }
/* a != b. */
static inline v4b v4i_neq(v4i a, v4i b)
{
    return v4b_wrap_(_mm_castsi128_ps(_mm_xor_si128(_mm_cmpeq_epi32(a.m, b.m), _mm_set1_epi32(-1))));
}
/* a < b. */
static inline v4b v4i_lt(v4i a, v4i b) { return v4b_wrap_(_mm_castsi128_ps(_mm_cmplt_epi32(a.m, b.m))); }
/* a > b. */
static inline v4b v4i_gt(v4i a, v4i b) { return v4b_wrap_(_mm_castsi128_ps(_mm_cmpgt_epi32(a.m, b.m))); }
/* a <= b, as not a > b. */
static inline v4b v4i_le(v4i a, v4i b)
{
    return v4b_wrap_(_mm_castsi128_ps(_mm_xor_si128(_mm_cmpgt_epi32(a.m, b.m), _mm_set1_epi32(-1))));
}
/* a >= b, as not a < b. */
static inline v4b v4i_ge(v4i a, v4i b)
{
    return v4b_wrap_(_mm_castsi128_ps(_mm_xor_si128(_mm_cmplt_epi32(a.m, b.m), _mm_set1_epi32(-1))));
}

/* ---- v4i: lanes ---- */

/* Lane (lane & 3) of v. */
static inline int32_t v4i_extract(v4i v, int lane)
{
    int32_t t[4];
    _mm_storeu_si128((__m128i *)(void *)t, v.m);
    return t[lane & 3];
}
/* v with lane (lane & 3) replaced by x. */
static inline v4i v4i_insert(v4i v, int lane, int32_t x)
{
    __m128i m = _mm_cmpeq_epi32(_mm_setr_epi32(0, 1, 2, 3), _mm_set1_epi32(lane & 3));
    return v4i_select(v4b_wrap_(_mm_castsi128_ps(m)), v4i_splat(x), v);
}
/* Result lane k = a[ik]; indices are constants. */
#define v4i_shuffle(a, i0, i1, i2, i3) v4i_wrap_(_mm_shuffle_epi32((a).m, CELLRT_SHUF_(i0, i1, i2, i3)))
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

/* a0 | a1 | a2 | a3 in every lane (spu_orx leaves it in lane 0 only). */
static inline v4i v4i_orx(v4i a)
{
    __m128i t = _mm_or_si128(a.m, _mm_shuffle_epi32(a.m, CELLRT_SHUF_(2, 3, 0, 1)));
    return v4i_wrap_(_mm_or_si128(t, _mm_shuffle_epi32(t, CELLRT_SHUF_(1, 0, 3, 2))));
}
/* a0 + a1 + a2 + a3, wrapping (order does not matter for integers). */
static inline int32_t v4i_hsum(v4i a)
{
    __m128i t = _mm_add_epi32(a.m, _mm_shuffle_epi32(a.m, CELLRT_SHUF_(2, 3, 0, 1)));
    t = _mm_add_epi32(t, _mm_shuffle_epi32(t, CELLRT_SHUF_(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(t);
}

/* ---- v4i: conversions ---- */

/* Same bits as float lanes. */
static inline v4f v4i_as_v4f(v4i a) { return v4f_wrap_(_mm_castsi128_ps(a.m)); }
/* Nearest float (ties to even) of each int32. */
static inline v4f v4i_to_v4f(v4i a) { return v4f_wrap_(_mm_cvtepi32_ps(a.m)); }

/* ---- v4b ---- */

/* All lanes true. */
static inline v4b v4b_true(void) { return v4b_wrap_(_mm_castsi128_ps(_mm_set1_epi32(-1))); }
/* All lanes false. */
static inline v4b v4b_false(void) { return v4b_wrap_(_mm_setzero_ps()); }
/* Lane i true iff bit i of bits is set (the inverse of v4b_movemask). */
static inline v4b v4b_from_movemask(int bits)
{
    __m128i sel = _mm_setr_epi32(1, 2, 4, 8);
    return v4b_wrap_(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(bits), sel), sel)));
}
/* a && b. */
static inline v4b v4b_and(v4b a, v4b b) { return v4b_wrap_(_mm_and_ps(a.m, b.m)); }
/* a || b. */
static inline v4b v4b_or(v4b a, v4b b) { return v4b_wrap_(_mm_or_ps(a.m, b.m)); }
/* a != b. */
static inline v4b v4b_xor(v4b a, v4b b) { return v4b_wrap_(_mm_xor_ps(a.m, b.m)); }
/* a && !b (e.g. active and not yet hit). */
static inline v4b v4b_andnot(v4b a, v4b b) { return v4b_wrap_(_mm_andnot_ps(b.m, a.m)); }
/* !a. */
static inline v4b v4b_not(v4b a) { return v4b_wrap_(_mm_xor_ps(a.m, _mm_castsi128_ps(_mm_set1_epi32(-1)))); }
/* Lane-wise m ? t : f. */
static inline v4b v4b_select(v4b m, v4b t, v4b f)
{
    return v4b_wrap_(_mm_or_ps(_mm_and_ps(m.m, t.m), _mm_andnot_ps(m.m, f.m)));
}
/* Bit i = lane i. */
static inline int v4b_movemask(v4b a) { return _mm_movemask_ps(a.m); }
/* Some lane true. */
static inline bool v4b_any(v4b a) { return _mm_movemask_ps(a.m) != 0; }
/* Every lane true. */
static inline bool v4b_all(v4b a) { return _mm_movemask_ps(a.m) == 15; }
/* No lane true. */
static inline bool v4b_none(v4b a) { return _mm_movemask_ps(a.m) == 0; }
/* Number of true lanes. */
static inline int v4b_count(v4b a) { return __builtin_popcount((unsigned)_mm_movemask_ps(a.m)); }
/* Lane (lane & 3) of a. */
static inline bool v4b_extract(v4b a, int lane) { return (_mm_movemask_ps(a.m) >> (lane & 3)) & 1; }
/* The mask as float bits (all-ones lanes are NaN bit patterns). */
static inline v4f v4b_as_v4f(v4b a) { return v4f_wrap_(a.m); }
/* The mask as int32 lanes, -1 or 0. */
static inline v4i v4b_as_v4i(v4b a) { return v4i_wrap_(_mm_castps_si128(a.m)); }

#endif
