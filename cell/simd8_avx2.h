/* The 8-wide SIMD layer over AVX2: see cell/simd8.h for the operations and
 * their semantics. cell/simd8_scalar.h must give bitwise the same results
 * (NaN payloads excepted), so every trick here has a plain-C twin there.
 * No FMA instruction is used: madd rounds twice, as on the 4-wide layer. */
#ifndef CELLRT_SIMD8_AVX2_H
#define CELLRT_SIMD8_AVX2_H

#ifndef __AVX2__
#error "cell/simd8_avx2.h needs AVX2 (make SIMD=avx2); include cell/simd8.h, which picks the twin otherwise"
#endif

#include <immintrin.h>
#include <stdbool.h>
#include <stdint.h>

#include "cell/simd.h"

#define CELLRT_SIMD8_IMPL "avx2"

/* Eight floats in one AVX register. */
typedef struct { __m256 m; } v8f;
/* Eight int32. */
typedef struct { __m256i m; } v8i;
/* Eight lane masks kept as float bits (vmovmskps and vblendvps take them). */
typedef struct { __m256 m; } v8b;

static inline v8f v8f_wrap_(__m256 m) { v8f r; r.m = m; return r; }
static inline v8i v8i_wrap_(__m256i m) { v8i r; r.m = m; return r; }
static inline v8b v8b_wrap_(__m256 m) { v8b r; r.m = m; return r; }

/* ---- v8f: construction, memory ---- */

static inline v8f v8f_splat(float x) { return v8f_wrap_(_mm256_set1_ps(x)); }
static inline v8f v8f_zero(void) { return v8f_wrap_(_mm256_setzero_ps()); }
static inline v8f v8f_load(const float *p) { return v8f_wrap_(_mm256_load_ps(p)); }
static inline v8f v8f_loadu(const float *p) { return v8f_wrap_(_mm256_loadu_ps(p)); }
static inline void v8f_store(float *p, v8f v) { _mm256_store_ps(p, v.m); }
static inline void v8f_storeu(float *p, v8f v) { _mm256_storeu_ps(p, v.m); }
/* Lanes 0..3 from lo, 4..7 from hi. The SSE layer's registers are used as
 * they are (cell/simd_sse.h: the low half of an AVX register). */
static inline v8f v8f_from_v4f(v4f lo, v4f hi) { return v8f_wrap_(_mm256_set_m128(hi.m, lo.m)); }
static inline v4f v8f_lo(v8f v) { v4f r; r.m = _mm256_castps256_ps128(v.m); return r; }
static inline v4f v8f_hi(v8f v) { v4f r; r.m = _mm256_extractf128_ps(v.m, 1); return r; }

/* ---- v8f: arithmetic ---- */

static inline v8f v8f_add(v8f a, v8f b) { return v8f_wrap_(_mm256_add_ps(a.m, b.m)); }
static inline v8f v8f_sub(v8f a, v8f b) { return v8f_wrap_(_mm256_sub_ps(a.m, b.m)); }
static inline v8f v8f_mul(v8f a, v8f b) { return v8f_wrap_(_mm256_mul_ps(a.m, b.m)); }
static inline v8f v8f_div(v8f a, v8f b) { return v8f_wrap_(_mm256_div_ps(a.m, b.m)); }
/* Two roundings: no vfmadd (the twin could not reproduce it). */
static inline v8f v8f_madd(v8f a, v8f b, v8f c) { return v8f_add(v8f_mul(a, b), c); }
static inline v8f v8f_msub(v8f a, v8f b, v8f c) { return v8f_sub(v8f_mul(a, b), c); }
static inline v8f v8f_nmsub(v8f a, v8f b, v8f c) { return v8f_sub(c, v8f_mul(a, b)); }
/* vminps: a < b ? a : b. */
static inline v8f v8f_min(v8f a, v8f b) { return v8f_wrap_(_mm256_min_ps(a.m, b.m)); }
/* vmaxps: a > b ? a : b. */
static inline v8f v8f_max(v8f a, v8f b) { return v8f_wrap_(_mm256_max_ps(a.m, b.m)); }
static inline v8f v8f_abs(v8f a)
{
    return v8f_wrap_(_mm256_and_ps(a.m, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff))));
}
static inline v8f v8f_neg(v8f a) { return v8f_wrap_(_mm256_xor_ps(a.m, _mm256_set1_ps(-0.0f))); }
static inline v8f v8f_sqrt(v8f a) { return v8f_wrap_(_mm256_sqrt_ps(a.m)); }
/* vroundps toward -Inf: floorf's results for ±0, ±Inf and NaN. */
static inline v8f v8f_floor(v8f a) { return v8f_wrap_(_mm256_floor_ps(a.m)); }

/* ---- v8f: compares ---- */

/* The _OQ predicates: ordered and quiet, false on NaN, as cmpltps is. */
static inline v8b v8f_lt(v8f a, v8f b) { return v8b_wrap_(_mm256_cmp_ps(a.m, b.m, _CMP_LT_OQ)); }
static inline v8b v8f_le(v8f a, v8f b) { return v8b_wrap_(_mm256_cmp_ps(a.m, b.m, _CMP_LE_OQ)); }
static inline v8b v8f_gt(v8f a, v8f b) { return v8b_wrap_(_mm256_cmp_ps(a.m, b.m, _CMP_GT_OQ)); }
static inline v8b v8f_ge(v8f a, v8f b) { return v8b_wrap_(_mm256_cmp_ps(a.m, b.m, _CMP_GE_OQ)); }
static inline v8b v8f_eq(v8f a, v8f b) { return v8b_wrap_(_mm256_cmp_ps(a.m, b.m, _CMP_EQ_OQ)); }
/* Unordered not-equal: true on NaN, as C's != is. */
static inline v8b v8f_neq(v8f a, v8f b) { return v8b_wrap_(_mm256_cmp_ps(a.m, b.m, _CMP_NEQ_UQ)); }
static inline v8b v8f_isnan(v8f a) { return v8b_wrap_(_mm256_cmp_ps(a.m, a.m, _CMP_UNORD_Q)); }
static inline v8b v8f_signbit(v8f a)
{
    return v8b_wrap_(_mm256_castsi256_ps(_mm256_srai_epi32(_mm256_castps_si256(a.m), 31)));
}

/* ---- v8f: bits, select, lanes ---- */

static inline v8f v8f_select(v8b m, v8f t, v8f f) { return v8f_wrap_(_mm256_blendv_ps(f.m, t.m, m.m)); }
static inline v8f v8f_and(v8f a, v8f b) { return v8f_wrap_(_mm256_and_ps(a.m, b.m)); }
static inline v8f v8f_or(v8f a, v8f b) { return v8f_wrap_(_mm256_or_ps(a.m, b.m)); }
static inline v8f v8f_xor(v8f a, v8f b) { return v8f_wrap_(_mm256_xor_ps(a.m, b.m)); }
/* a & ~b (vandnps(x, y) is ~x & y). */
static inline v8f v8f_andnot(v8f a, v8f b) { return v8f_wrap_(_mm256_andnot_ps(b.m, a.m)); }
static inline v8f v8f_xorsign(v8f a, v8f b)
{
    return v8f_wrap_(_mm256_xor_ps(a.m, _mm256_and_ps(b.m, _mm256_set1_ps(-0.0f))));
}
static inline float v8f_extract(v8f v, int lane)
{
    float t[8];
    _mm256_storeu_ps(t, v.m);
    return t[lane & 7];
}
/* v4f_hmin of the halves' lane-wise minimum. */
static inline float v8f_hmin(v8f v) { return v4f_hmin(v4f_min(v8f_lo(v), v8f_hi(v))); }

/* ---- conversions ---- */

static inline v8i v8f_as_v8i(v8f a) { return v8i_wrap_(_mm256_castps_si256(a.m)); }
static inline v8f v8i_as_v8f(v8i a) { return v8f_wrap_(_mm256_castsi256_ps(a.m)); }
/* vcvttps2dq: INT32_MIN for NaN and outside [-2^31, 2^31). */
static inline v8i v8f_to_v8i(v8f a) { return v8i_wrap_(_mm256_cvttps_epi32(a.m)); }
static inline v8i v8f_floor_v8i(v8f a) { return v8f_to_v8i(v8f_floor(a)); }
static inline v8f v8i_to_v8f(v8i a) { return v8f_wrap_(_mm256_cvtepi32_ps(a.m)); }

/* ---- v8i ---- */

static inline v8i v8i_splat(int32_t x) { return v8i_wrap_(_mm256_set1_epi32(x)); }
static inline v8i v8i_zero(void) { return v8i_wrap_(_mm256_setzero_si256()); }
static inline v8i v8i_load(const int32_t *p) { return v8i_wrap_(_mm256_load_si256((const __m256i *)p)); }
static inline v8i v8i_loadu(const int32_t *p) { return v8i_wrap_(_mm256_loadu_si256((const __m256i *)p)); }
static inline void v8i_store(int32_t *p, v8i v) { _mm256_store_si256((__m256i *)p, v.m); }
static inline void v8i_storeu(int32_t *p, v8i v) { _mm256_storeu_si256((__m256i *)p, v.m); }
static inline v8i v8i_from_v4i(v4i lo, v4i hi) { return v8i_wrap_(_mm256_set_m128i(hi.m, lo.m)); }
static inline v4i v8i_lo(v8i v) { v4i r; r.m = _mm256_castsi256_si128(v.m); return r; }
static inline v4i v8i_hi(v8i v) { v4i r; r.m = _mm256_extracti128_si256(v.m, 1); return r; }
static inline v8i v8i_add(v8i a, v8i b) { return v8i_wrap_(_mm256_add_epi32(a.m, b.m)); }
static inline v8i v8i_sub(v8i a, v8i b) { return v8i_wrap_(_mm256_sub_epi32(a.m, b.m)); }
static inline v8i v8i_mullo(v8i a, v8i b) { return v8i_wrap_(_mm256_mullo_epi32(a.m, b.m)); }
static inline v8i v8i_min(v8i a, v8i b) { return v8i_wrap_(_mm256_min_epi32(a.m, b.m)); }
static inline v8i v8i_max(v8i a, v8i b) { return v8i_wrap_(_mm256_max_epi32(a.m, b.m)); }
static inline v8i v8i_and(v8i a, v8i b) { return v8i_wrap_(_mm256_and_si256(a.m, b.m)); }
static inline v8i v8i_or(v8i a, v8i b) { return v8i_wrap_(_mm256_or_si256(a.m, b.m)); }
static inline v8i v8i_xor(v8i a, v8i b) { return v8i_wrap_(_mm256_xor_si256(a.m, b.m)); }
static inline v8i v8i_andnot(v8i a, v8i b) { return v8i_wrap_(_mm256_andnot_si256(b.m, a.m)); }
/* The count goes in a register (vpslld with an xmm count): 32 and more give
 * 0, or the sign for vpsrad, as SSE's shifts do. */
static inline v8i v8i_sll(v8i a, int n) { return v8i_wrap_(_mm256_sll_epi32(a.m, _mm_cvtsi32_si128(n))); }
static inline v8i v8i_srl(v8i a, int n) { return v8i_wrap_(_mm256_srl_epi32(a.m, _mm_cvtsi32_si128(n))); }
static inline v8i v8i_sra(v8i a, int n) { return v8i_wrap_(_mm256_sra_epi32(a.m, _mm_cvtsi32_si128(n))); }
static inline v8b v8i_eq(v8i a, v8i b) { return v8b_wrap_(_mm256_castsi256_ps(_mm256_cmpeq_epi32(a.m, b.m))); }
static inline v8b v8i_gt(v8i a, v8i b) { return v8b_wrap_(_mm256_castsi256_ps(_mm256_cmpgt_epi32(a.m, b.m))); }
static inline v8b v8i_lt(v8i a, v8i b) { return v8i_gt(b, a); }
static inline v8b v8i_neq(v8i a, v8i b)
{
    return v8b_wrap_(_mm256_xor_ps(v8i_eq(a, b).m, _mm256_castsi256_ps(_mm256_set1_epi32(-1))));
}
static inline v8b v8i_le(v8i a, v8i b)
{
    return v8b_wrap_(_mm256_xor_ps(v8i_gt(a, b).m, _mm256_castsi256_ps(_mm256_set1_epi32(-1))));
}
static inline v8b v8i_ge(v8i a, v8i b) { return v8i_le(b, a); }
static inline v8i v8i_select(v8b m, v8i t, v8i f)
{
    return v8i_wrap_(_mm256_blendv_epi8(f.m, t.m, _mm256_castps_si256(m.m)));
}
static inline int32_t v8i_extract(v8i v, int lane)
{
    int32_t t[8];
    _mm256_storeu_si256((__m256i *)t, v.m);
    return t[lane & 7];
}

/* ---- v8b ---- */

static inline v8b v8b_true(void) { return v8b_wrap_(_mm256_castsi256_ps(_mm256_set1_epi32(-1))); }
static inline v8b v8b_false(void) { return v8b_wrap_(_mm256_setzero_ps()); }
/* Lane i = bit i of bits. */
static inline v8b v8b_from_movemask(int bits)
{
    __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    __m256i m = _mm256_and_si256(_mm256_set1_epi32(bits), bit);
    return v8b_wrap_(_mm256_castsi256_ps(_mm256_cmpeq_epi32(m, bit)));
}
static inline v8b v8b_and(v8b a, v8b b) { return v8b_wrap_(_mm256_and_ps(a.m, b.m)); }
static inline v8b v8b_or(v8b a, v8b b) { return v8b_wrap_(_mm256_or_ps(a.m, b.m)); }
static inline v8b v8b_xor(v8b a, v8b b) { return v8b_wrap_(_mm256_xor_ps(a.m, b.m)); }
/* a && !b. */
static inline v8b v8b_andnot(v8b a, v8b b) { return v8b_wrap_(_mm256_andnot_ps(b.m, a.m)); }
static inline v8b v8b_not(v8b a) { return v8b_xor(a, v8b_true()); }
static inline v8b v8b_select(v8b m, v8b t, v8b f) { return v8b_wrap_(_mm256_blendv_ps(f.m, t.m, m.m)); }
static inline int v8b_movemask(v8b a) { return _mm256_movemask_ps(a.m); }
static inline bool v8b_any(v8b a) { return v8b_movemask(a) != 0; }
static inline bool v8b_all(v8b a) { return v8b_movemask(a) == 0xff; }
static inline bool v8b_none(v8b a) { return v8b_movemask(a) == 0; }
static inline int v8b_count(v8b a) { return __builtin_popcount((unsigned)v8b_movemask(a)); }
static inline bool v8b_extract(v8b a, int lane) { return (v8b_movemask(a) >> (lane & 7)) & 1; }
static inline v8f v8b_as_v8f(v8b a) { return v8f_wrap_(a.m); }
static inline v8i v8b_as_v8i(v8b a) { return v8i_wrap_(_mm256_castps_si256(a.m)); }

/* ---- after the masks: argmin ---- */

/* The lowest lane equal to hmin; with a NaN hmin, the lowest NaN lane. */
static inline int v8f_argmin(v8f v)
{
    float h = v8f_hmin(v);
    v8b m = h == h ? v8f_eq(v, v8f_splat(h)) : v8f_isnan(v);
    return __builtin_ctz((unsigned)v8b_movemask(m) | 0x100u) & 7;
}

#endif
