/* The 16-wide SIMD layer as two 8-wide halves: the twin of
 * cell/simd16_avx512.h (see cell/simd16.h for the semantics). Lane-wise
 * operations run on each half with cell/simd8.h's operation of the same
 * name, so the lane rules are the 8-wide layer's (and, compiled with
 * CELLRT_SIMD_SCALAR, the scalar twins' own); only the operations across
 * lanes (movemask, extract, halves) are written here. */
#ifndef CELLRT_SIMD16_SCALAR_H
#define CELLRT_SIMD16_SCALAR_H

#include <assert.h>
#include <stdbool.h>
#include <stdint.h>

#include "cell/simd8.h"

#define CELLRT_SIMD16_IMPL "scalar"

/* Lanes 0..7 in h[0], 8..15 in h[1]. */
typedef struct { v8f h[2]; } v16f;
typedef struct { v8i h[2]; } v16i;
typedef struct { v8b h[2]; } v16b;

/* One operation of the 8-wide layer on both halves: v16<name> from v8<name>. */
#define V16S_1_(name, R, A)                                                                \
    static inline R v16##name(A a)                                                         \
    {                                                                                      \
        R r = {{v8##name(a.h[0]), v8##name(a.h[1])}};                                      \
        return r;                                                                          \
    }
#define V16S_2_(name, R, A, B)                                                             \
    static inline R v16##name(A a, B b)                                                    \
    {                                                                                      \
        R r = {{v8##name(a.h[0], b.h[0]), v8##name(a.h[1], b.h[1])}};                      \
        return r;                                                                          \
    }
#define V16S_3_(name, R, A, B, C)                                                          \
    static inline R v16##name(A a, B b, C c)                                               \
    {                                                                                      \
        R r = {{v8##name(a.h[0], b.h[0], c.h[0]), v8##name(a.h[1], b.h[1], c.h[1])}};      \
        return r;                                                                          \
    }

/* ---- v16f ---- */

static inline v16f v16f_splat(float x) { v16f r = {{v8f_splat(x), v8f_splat(x)}}; return r; }
static inline v16f v16f_zero(void) { return v16f_splat(0.0f); }
static inline v16f v16f_loadu(const float *p) { v16f r = {{v8f_loadu(p), v8f_loadu(p + 8)}}; return r; }
static inline v16f v16f_load(const float *p)
{
    assert(((uintptr_t)p & 63u) == 0); /* AVX-512 faults there */
    return v16f_loadu(p);
}
static inline void v16f_storeu(float *p, v16f v)
{
    v8f_storeu(p, v.h[0]);
    v8f_storeu(p + 8, v.h[1]);
}
static inline void v16f_store(float *p, v16f v)
{
    assert(((uintptr_t)p & 63u) == 0);
    v16f_storeu(p, v);
}
static inline v16f v16f_from_v8f(v8f lo, v8f hi) { v16f r = {{lo, hi}}; return r; }
static inline v8f v16f_lo(v16f v) { return v.h[0]; }
static inline v8f v16f_hi(v16f v) { return v.h[1]; }

V16S_2_(f_add, v16f, v16f, v16f)
V16S_2_(f_sub, v16f, v16f, v16f)
V16S_2_(f_mul, v16f, v16f, v16f)
V16S_2_(f_div, v16f, v16f, v16f)
V16S_3_(f_madd, v16f, v16f, v16f, v16f)
V16S_3_(f_msub, v16f, v16f, v16f, v16f)
V16S_3_(f_nmsub, v16f, v16f, v16f, v16f)
V16S_2_(f_min, v16f, v16f, v16f)
V16S_2_(f_max, v16f, v16f, v16f)
V16S_2_(f_and, v16f, v16f, v16f)
V16S_2_(f_or, v16f, v16f, v16f)
V16S_2_(f_xor, v16f, v16f, v16f)
V16S_1_(f_abs, v16f, v16f)
V16S_1_(f_neg, v16f, v16f)
V16S_2_(f_lt, v16b, v16f, v16f)
V16S_2_(f_le, v16b, v16f, v16f)
V16S_2_(f_gt, v16b, v16f, v16f)
V16S_2_(f_ge, v16b, v16f, v16f)
V16S_2_(f_eq, v16b, v16f, v16f)
V16S_2_(f_neq, v16b, v16f, v16f)
V16S_1_(f_signbit, v16b, v16f)
V16S_3_(f_select, v16f, v16b, v16f, v16f)
static inline float v16f_extract(v16f v, int lane) { return v8f_extract(v.h[(lane >> 3) & 1], lane & 7); }
static inline v16i v16f_as_v16i(v16f a) { v16i r = {{v8f_as_v8i(a.h[0]), v8f_as_v8i(a.h[1])}}; return r; }

/* ---- v16i ---- */

static inline v16i v16i_splat(int32_t x) { v16i r = {{v8i_splat(x), v8i_splat(x)}}; return r; }
static inline v16i v16i_zero(void) { return v16i_splat(0); }
static inline v16i v16i_loadu(const int32_t *p) { v16i r = {{v8i_loadu(p), v8i_loadu(p + 8)}}; return r; }
static inline v16i v16i_load(const int32_t *p)
{
    assert(((uintptr_t)p & 63u) == 0);
    return v16i_loadu(p);
}
static inline void v16i_storeu(int32_t *p, v16i v)
{
    v8i_storeu(p, v.h[0]);
    v8i_storeu(p + 8, v.h[1]);
}
static inline void v16i_store(int32_t *p, v16i v)
{
    assert(((uintptr_t)p & 63u) == 0);
    v16i_storeu(p, v);
}
V16S_2_(i_add, v16i, v16i, v16i)
V16S_2_(i_sub, v16i, v16i, v16i)
V16S_2_(i_and, v16i, v16i, v16i)
V16S_2_(i_or, v16i, v16i, v16i)
V16S_2_(i_xor, v16i, v16i, v16i)
V16S_2_(i_eq, v16b, v16i, v16i)
V16S_2_(i_neq, v16b, v16i, v16i)
V16S_3_(i_select, v16i, v16b, v16i, v16i)
static inline int32_t v16i_extract(v16i v, int lane) { return v8i_extract(v.h[(lane >> 3) & 1], lane & 7); }
static inline v16f v16i_as_v16f(v16i a) { v16f r = {{v8i_as_v8f(a.h[0]), v8i_as_v8f(a.h[1])}}; return r; }

/* ---- v16b ---- */

static inline v16b v16b_true(void) { v16b r = {{v8b_true(), v8b_true()}}; return r; }
static inline v16b v16b_false(void) { v16b r = {{v8b_false(), v8b_false()}}; return r; }
static inline v16b v16b_from_movemask(int bits)
{
    v16b r = {{v8b_from_movemask(bits & 0xff), v8b_from_movemask((bits >> 8) & 0xff)}};
    return r;
}
V16S_2_(b_and, v16b, v16b, v16b)
V16S_2_(b_or, v16b, v16b, v16b)
V16S_2_(b_xor, v16b, v16b, v16b)
V16S_2_(b_andnot, v16b, v16b, v16b)
V16S_1_(b_not, v16b, v16b)
static inline int v16b_movemask(v16b a) { return v8b_movemask(a.h[0]) | v8b_movemask(a.h[1]) << 8; }
static inline bool v16b_any(v16b a) { return v16b_movemask(a) != 0; }
static inline bool v16b_all(v16b a) { return v16b_movemask(a) == 0xffff; }
static inline bool v16b_none(v16b a) { return v16b_movemask(a) == 0; }
static inline int v16b_count(v16b a) { return __builtin_popcount((unsigned)v16b_movemask(a)); }
static inline bool v16b_extract(v16b a, int lane) { return (v16b_movemask(a) >> (lane & 15)) & 1; }

#undef V16S_1_
#undef V16S_2_
#undef V16S_3_
#endif
