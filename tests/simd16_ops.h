/* The 16-wide SIMD operations under cross-check, listed once and compiled
 * twice: tests/simd16_ref.c against the scalar twin (ref16_<op>), and
 * tests/test_simd16.c against the build's implementation (sut16_<op>:
 * AVX-512 in make SIMD=avx512, the twin otherwise). The lists and their
 * signatures are tests/simd8_ops.h's; a mask travels as int32_t[16] of -1
 * or 0. */
#ifndef CELLRT_TESTS_SIMD16_OPS_H
#define CELLRT_TESTS_SIMD16_OPS_H

#include <stdint.h>

#include "cell/simd16.h"

/* ---- wrappers: one vector signature for scalar results and constants ---- */

static inline v16f w16_load_store(v16f a)
{
    _Alignas(64) float buf[16];
    v16f_store(buf, a);
    return v16f_load(buf);
}
static inline v16f w16_halves(v16f a) { return v16f_from_v8f(v16f_hi(a), v16f_lo(a)); }
static inline v16f w16_splat11(v16f a) { return v16f_splat(v16f_extract(a, 11)); }
static inline v16f w16_zero_add(v16f a) { return v16f_add(a, v16f_zero()); }
/* Lanes picked at run time by b's bits. */
static inline v16f w16_extract(v16f a, v16f b)
{
    _Alignas(64) float t[16];
    for (int k = 0; k < 16; k++)
        t[k] = v16f_extract(a, v16i_extract(v16f_as_v16i(b), k));
    return v16f_load(t);
}
static inline v16i w16_as_i(v16f a) { return v16f_as_v16i(a); }
static inline v16f w16_as_f(v16i a) { return v16i_as_v16f(a); }
static inline v16i w16_i_load_store(v16i a)
{
    _Alignas(64) int32_t buf[16];
    v16i_store(buf, a);
    return v16i_load(buf);
}
static inline v16i w16_i_splat13(v16i a) { return v16i_splat(v16i_extract(a, 13)); }
static inline v16i w16_i_zero_or(v16i a) { return v16i_or(a, v16i_zero()); }
static inline v16i w16_i_extract(v16i a, v16i b)
{
    _Alignas(64) int32_t t[16];
    for (int k = 0; k < 16; k++)
        t[k] = v16i_extract(a, v16i_extract(b, k));
    return v16i_load(t);
}
/* Every scalar view of a mask. */
static inline v16i w16_reduce(v16b m)
{
    _Alignas(64) int32_t t[16] = {v16b_movemask(m), v16b_any(m), v16b_all(m), v16b_none(m),
                                  v16b_count(m), v16b_extract(m, 3), v16b_extract(m, 12),
                                  v16b_extract(m, 15)};
    return v16i_load(t);
}
/* From the low 16 bits of a's lane 0 (higher bits must not matter). */
static inline v16b w16_from_movemask(v16i a) { return v16b_from_movemask(v16i_extract(a, 0)); }
static inline v16b w16_true_and(v16b m) { return v16b_and(m, v16b_true()); }
static inline v16b w16_false_or(v16b m) { return v16b_or(m, v16b_false()); }

/* ---- the lists, by signature: inputs "_" output; F v16f, I v16i, M v16b ---- */

#define SIMD16_F_F(X)                                                                      \
    X(v16f_abs, 1) X(v16f_neg, 1) X(w16_load_store, 1) X(w16_halves, 1) X(w16_splat11, 1)   \
    X(w16_zero_add, 0)
#define SIMD16_FF_F(X)                                                                     \
    X(v16f_add, 0) X(v16f_sub, 0) X(v16f_mul, 0) X(v16f_div, 0) X(v16f_min, 1)              \
    X(v16f_max, 1) X(v16f_and, 1) X(v16f_or, 1) X(v16f_xor, 1) X(w16_extract, 1)
#define SIMD16_FFF_F(X) X(v16f_madd, 0) X(v16f_msub, 0) X(v16f_nmsub, 0)
#define SIMD16_FF_M(X)                                                                     \
    X(v16f_lt, 1) X(v16f_le, 1) X(v16f_gt, 1) X(v16f_ge, 1) X(v16f_eq, 1) X(v16f_neq, 1)
#define SIMD16_F_M(X) X(v16f_signbit, 1)
#define SIMD16_F_I(X) X(w16_as_i, 1)
#define SIMD16_I_F(X) X(w16_as_f, 1)
#define SIMD16_I_I(X) X(w16_i_load_store, 1) X(w16_i_splat13, 1) X(w16_i_zero_or, 1)
#define SIMD16_II_I(X)                                                                     \
    X(v16i_add, 1) X(v16i_sub, 1) X(v16i_and, 1) X(v16i_or, 1) X(v16i_xor, 1)               \
    X(w16_i_extract, 1)
#define SIMD16_II_M(X) X(v16i_eq, 1) X(v16i_neq, 1)
#define SIMD16_MFF_F(X) X(v16f_select, 1)
#define SIMD16_MII_I(X) X(v16i_select, 1)
#define SIMD16_M_M(X) X(v16b_not, 1) X(w16_true_and, 1) X(w16_false_or, 1)
#define SIMD16_MM_M(X) X(v16b_and, 1) X(v16b_or, 1) X(v16b_xor, 1) X(v16b_andnot, 1)
#define SIMD16_M_I(X) X(w16_reduce, 1)
#define SIMD16_I_M(X) X(w16_from_movemask, 1)

/* Array forms, loaded and stored at this width (tests/simd_wide_gen.h); a
 * mask from int32_t[16] of -1 or 0, and back. */
#define SW_LDF(p) v16f_loadu(p)
#define SW_LDI(p) v16i_loadu(p)
#define SW_LDM(p) v16i_eq(v16i_loadu(p), v16i_splat(-1))
#define SW_STF(p, v) v16f_storeu(p, v)
#define SW_STI(p, v) v16i_storeu(p, v)
#define SW_STM(p, v) v16i_storeu(p, v16i_select(v, v16i_splat(-1), v16i_zero()))
#include "tests/simd_wide_gen.h"

/* All the lists through one generator family G##_<sig>(op). */
#define SIMD16_ALL(G)                                                                      \
    SIMD16_F_F(G##_F_F) SIMD16_FF_F(G##_FF_F) SIMD16_FFF_F(G##_FFF_F)                      \
    SIMD16_FF_M(G##_FF_M) SIMD16_F_M(G##_F_M) SIMD16_F_I(G##_F_I) SIMD16_I_F(G##_I_F)      \
    SIMD16_I_I(G##_I_I) SIMD16_II_I(G##_II_I) SIMD16_II_M(G##_II_M)                        \
    SIMD16_MFF_F(G##_MFF_F) SIMD16_MII_I(G##_MII_I) SIMD16_M_M(G##_M_M)                    \
    SIMD16_MM_M(G##_MM_M) SIMD16_M_I(G##_M_I) SIMD16_I_M(G##_I_M)

#endif
