/* The 16-wide SIMD layer over AVX-512 (F, DQ: x86-64-v4): see
 * cell/simd16.h for the operations and their semantics. Masks live in the
 * mask registers (__mmask16), not in vectors. cell/simd16_scalar.h must
 * give bitwise the same results (NaN payloads excepted). No FMA
 * instruction is used: madd rounds twice, as on the 4- and 8-wide layers. */
#ifndef CELLRT_SIMD16_AVX512_H
#define CELLRT_SIMD16_AVX512_H

#if !defined(__AVX512F__) || !defined(__AVX512DQ__)
#error "cell/simd16_avx512.h needs AVX-512 F and DQ (make SIMD=avx512); include cell/simd16.h, which picks the twin otherwise"
#endif

#include <immintrin.h>
#include <stdbool.h>
#include <stdint.h>

#include "cell/simd8.h"

#define CELLRT_SIMD16_IMPL "avx512"

typedef struct { __m512 m; } v16f;
typedef struct { __m512i m; } v16i;
typedef struct { __mmask16 m; } v16b;

static inline v16f v16f_wrap_(__m512 m) { v16f r; r.m = m; return r; }
static inline v16i v16i_wrap_(__m512i m) { v16i r; r.m = m; return r; }
static inline v16b v16b_wrap_(__mmask16 m) { v16b r; r.m = m; return r; }

/* ---- v16f ---- */

static inline v16f v16f_splat(float x) { return v16f_wrap_(_mm512_set1_ps(x)); }
static inline v16f v16f_zero(void) { return v16f_wrap_(_mm512_setzero_ps()); }
static inline v16f v16f_load(const float *p) { return v16f_wrap_(_mm512_load_ps(p)); }
static inline v16f v16f_loadu(const float *p) { return v16f_wrap_(_mm512_loadu_ps(p)); }
static inline void v16f_store(float *p, v16f v) { _mm512_store_ps(p, v.m); }
static inline void v16f_storeu(float *p, v16f v) { _mm512_storeu_ps(p, v.m); }
/* The AVX2 layer's registers are used as they are (cell/simd8_avx2.h). */
static inline v16f v16f_from_v8f(v8f lo, v8f hi)
{
    return v16f_wrap_(_mm512_insertf32x8(_mm512_castps256_ps512(lo.m), hi.m, 1));
}
static inline v8f v16f_lo(v16f v) { v8f r; r.m = _mm512_castps512_ps256(v.m); return r; }
static inline v8f v16f_hi(v16f v) { v8f r; r.m = _mm512_extractf32x8_ps(v.m, 1); return r; }

static inline v16f v16f_add(v16f a, v16f b) { return v16f_wrap_(_mm512_add_ps(a.m, b.m)); }
static inline v16f v16f_sub(v16f a, v16f b) { return v16f_wrap_(_mm512_sub_ps(a.m, b.m)); }
static inline v16f v16f_mul(v16f a, v16f b) { return v16f_wrap_(_mm512_mul_ps(a.m, b.m)); }
static inline v16f v16f_div(v16f a, v16f b) { return v16f_wrap_(_mm512_div_ps(a.m, b.m)); }
static inline v16f v16f_madd(v16f a, v16f b, v16f c) { return v16f_add(v16f_mul(a, b), c); }
static inline v16f v16f_msub(v16f a, v16f b, v16f c) { return v16f_sub(v16f_mul(a, b), c); }
static inline v16f v16f_nmsub(v16f a, v16f b, v16f c) { return v16f_sub(c, v16f_mul(a, b)); }
/* vminps/vmaxps: the second operand on NaN and on two zeros, as SSE. */
static inline v16f v16f_min(v16f a, v16f b) { return v16f_wrap_(_mm512_min_ps(a.m, b.m)); }
static inline v16f v16f_max(v16f a, v16f b) { return v16f_wrap_(_mm512_max_ps(a.m, b.m)); }
static inline v16f v16f_and(v16f a, v16f b) { return v16f_wrap_(_mm512_and_ps(a.m, b.m)); }
static inline v16f v16f_or(v16f a, v16f b) { return v16f_wrap_(_mm512_or_ps(a.m, b.m)); }
static inline v16f v16f_xor(v16f a, v16f b) { return v16f_wrap_(_mm512_xor_ps(a.m, b.m)); }
static inline v16f v16f_abs(v16f a)
{
    return v16f_and(a, v16f_wrap_(_mm512_castsi512_ps(_mm512_set1_epi32(0x7fffffff))));
}
static inline v16f v16f_neg(v16f a) { return v16f_xor(a, v16f_splat(-0.0f)); }

static inline v16b v16f_lt(v16f a, v16f b) { return v16b_wrap_(_mm512_cmp_ps_mask(a.m, b.m, _CMP_LT_OQ)); }
static inline v16b v16f_le(v16f a, v16f b) { return v16b_wrap_(_mm512_cmp_ps_mask(a.m, b.m, _CMP_LE_OQ)); }
static inline v16b v16f_gt(v16f a, v16f b) { return v16b_wrap_(_mm512_cmp_ps_mask(a.m, b.m, _CMP_GT_OQ)); }
static inline v16b v16f_ge(v16f a, v16f b) { return v16b_wrap_(_mm512_cmp_ps_mask(a.m, b.m, _CMP_GE_OQ)); }
static inline v16b v16f_eq(v16f a, v16f b) { return v16b_wrap_(_mm512_cmp_ps_mask(a.m, b.m, _CMP_EQ_OQ)); }
/* Unordered: true on NaN, as != in C. */
static inline v16b v16f_neq(v16f a, v16f b) { return v16b_wrap_(_mm512_cmp_ps_mask(a.m, b.m, _CMP_NEQ_UQ)); }
static inline v16b v16f_signbit(v16f a) { return v16b_wrap_(_mm512_movepi32_mask(_mm512_castps_si512(a.m))); }

static inline v16f v16f_select(v16b m, v16f t, v16f f) { return v16f_wrap_(_mm512_mask_blend_ps(m.m, f.m, t.m)); }
static inline float v16f_extract(v16f v, int lane)
{
    _Alignas(64) float t[16];
    _mm512_store_ps(t, v.m);
    return t[lane & 15];
}
static inline v16i v16f_as_v16i(v16f a) { return v16i_wrap_(_mm512_castps_si512(a.m)); }

/* ---- v16i ---- */

static inline v16i v16i_splat(int32_t x) { return v16i_wrap_(_mm512_set1_epi32(x)); }
static inline v16i v16i_zero(void) { return v16i_wrap_(_mm512_setzero_si512()); }
static inline v16i v16i_load(const int32_t *p) { return v16i_wrap_(_mm512_load_si512(p)); }
static inline v16i v16i_loadu(const int32_t *p) { return v16i_wrap_(_mm512_loadu_si512(p)); }
static inline void v16i_store(int32_t *p, v16i v) { _mm512_store_si512(p, v.m); }
static inline void v16i_storeu(int32_t *p, v16i v) { _mm512_storeu_si512(p, v.m); }
static inline v16i v16i_add(v16i a, v16i b) { return v16i_wrap_(_mm512_add_epi32(a.m, b.m)); }
static inline v16i v16i_sub(v16i a, v16i b) { return v16i_wrap_(_mm512_sub_epi32(a.m, b.m)); }
static inline v16i v16i_and(v16i a, v16i b) { return v16i_wrap_(_mm512_and_si512(a.m, b.m)); }
static inline v16i v16i_or(v16i a, v16i b) { return v16i_wrap_(_mm512_or_si512(a.m, b.m)); }
static inline v16i v16i_xor(v16i a, v16i b) { return v16i_wrap_(_mm512_xor_si512(a.m, b.m)); }
static inline v16b v16i_eq(v16i a, v16i b) { return v16b_wrap_(_mm512_cmpeq_epi32_mask(a.m, b.m)); }
static inline v16b v16i_neq(v16i a, v16i b) { return v16b_wrap_(_mm512_cmpneq_epi32_mask(a.m, b.m)); }
static inline v16i v16i_select(v16b m, v16i t, v16i f) { return v16i_wrap_(_mm512_mask_blend_epi32(m.m, f.m, t.m)); }
static inline int32_t v16i_extract(v16i v, int lane)
{
    _Alignas(64) int32_t t[16];
    _mm512_store_si512(t, v.m);
    return t[lane & 15];
}
static inline v16f v16i_as_v16f(v16i a) { return v16f_wrap_(_mm512_castsi512_ps(a.m)); }

/* ---- v16b ---- */

static inline v16b v16b_true(void) { return v16b_wrap_((__mmask16)0xffff); }
static inline v16b v16b_false(void) { return v16b_wrap_((__mmask16)0); }
static inline v16b v16b_from_movemask(int bits) { return v16b_wrap_((__mmask16)(bits & 0xffff)); }
static inline v16b v16b_and(v16b a, v16b b) { return v16b_wrap_((__mmask16)(a.m & b.m)); }
static inline v16b v16b_or(v16b a, v16b b) { return v16b_wrap_((__mmask16)(a.m | b.m)); }
static inline v16b v16b_xor(v16b a, v16b b) { return v16b_wrap_((__mmask16)(a.m ^ b.m)); }
/* a & ~b */
static inline v16b v16b_andnot(v16b a, v16b b) { return v16b_wrap_((__mmask16)(a.m & ~b.m)); }
static inline v16b v16b_not(v16b a) { return v16b_wrap_((__mmask16)~a.m); }
static inline int v16b_movemask(v16b a) { return (int)a.m; }
static inline bool v16b_any(v16b a) { return a.m != 0; }
static inline bool v16b_all(v16b a) { return a.m == 0xffff; }
static inline bool v16b_none(v16b a) { return a.m == 0; }
static inline int v16b_count(v16b a) { return __builtin_popcount((unsigned)a.m); }
static inline bool v16b_extract(v16b a, int lane) { return (a.m >> (lane & 15)) & 1; }

#endif
