/* The 8-wide SIMD operations under cross-check, listed once and compiled
 * twice: tests/simd8_ref.c against the scalar twin (ref8_<op>), and
 * tests/test_simd8.c against the build's implementation (sut8_<op>: AVX2 in
 * make SIMD=avx2, the twin otherwise); the test compares them bit for bit on
 * the same inputs. Each X(op, exact) names an operation or a w8_* wrapper;
 * exact = 1 when a float result must match in every bit, NaN payload too
 * (the operation only moves bits). Arrays are float[8] or int32_t[8]; a mask
 * travels as int32_t[8] of -1 or 0. */
#ifndef CELLRT_TESTS_SIMD8_OPS_H
#define CELLRT_TESTS_SIMD8_OPS_H

#include <stdint.h>

#include "cell/simd8.h"

/* ---- wrappers: one vector signature for scalar results and constants ---- */

static inline v8f w8_load_store(v8f a)
{
    _Alignas(32) float buf[8];
    v8f_store(buf, a);
    return v8f_load(buf);
}
static inline v8f w8_halves(v8f a) { return v8f_from_v4f(v8f_hi(a), v8f_lo(a)); }
static inline v8f w8_hmin(v8f a) { return v8f_splat(v8f_hmin(a)); }
static inline v8i w8_argmin(v8f a) { return v8i_splat(v8f_argmin(a)); }
/* Lanes picked at run time by b's bits. */
static inline v8f w8_extract(v8f a, v8f b)
{
    _Alignas(32) float t[8];
    for (int k = 0; k < 8; k++)
        t[k] = v8f_extract(a, v8i_extract(v8f_as_v8i(b), k));
    return v8f_load(t);
}
static inline v8i w8_i_load_store(v8i a)
{
    _Alignas(32) int32_t buf[8];
    v8i_store(buf, a);
    return v8i_load(buf);
}
static inline v8i w8_i_halves(v8i a) { return v8i_from_v4i(v8i_hi(a), v8i_lo(a)); }
static inline v8i w8_sll1(v8i a) { return v8i_sll(a, 1); }
static inline v8i w8_sll31(v8i a) { return v8i_sll(a, 31); }
static inline v8i w8_sll32(v8i a) { return v8i_sll(a, 32); }
static inline v8i w8_srl3(v8i a) { return v8i_srl(a, 3); }
static inline v8i w8_srl40(v8i a) { return v8i_srl(a, 40); }
static inline v8i w8_sra5(v8i a) { return v8i_sra(a, 5); }
static inline v8i w8_sra33(v8i a) { return v8i_sra(a, 33); }
/* Shifts by a run-time count 0..63 from b's lane 0. */
static inline v8i w8_shifts_var(v8i a, v8i b)
{
    int n = v8i_extract(b, 0) & 63;
    return v8i_xor(v8i_xor(v8i_sll(a, n), v8i_srl(a, n)), v8i_sra(a, n));
}
static inline v8i w8_i_extract(v8i a, v8i b)
{
    _Alignas(32) int32_t t[8];
    for (int k = 0; k < 8; k++)
        t[k] = v8i_extract(a, v8i_extract(b, k));
    return v8i_load(t);
}
/* Every scalar view of a mask. */
static inline v8i w8_reduce(v8b m)
{
    _Alignas(32) int32_t t[8] = {v8b_movemask(m), v8b_any(m), v8b_all(m), v8b_none(m),
                                 v8b_count(m), v8b_extract(m, 3), v8b_extract(m, 6), 0};
    return v8i_load(t);
}
/* From the low 8 bits of a's lane 0 (higher bits must not matter). */
static inline v8b w8_from_movemask(v8i a) { return v8b_from_movemask(v8i_extract(a, 0) & 0xff); }
static inline v8f w8_b_as_f(v8b m) { return v8b_as_v8f(m); }
static inline v8i w8_b_as_i(v8b m) { return v8b_as_v8i(m); }
static inline v8b w8_true_and(v8b m) { return v8b_and(m, v8b_true()); }
static inline v8b w8_false_or(v8b m) { return v8b_or(m, v8b_false()); }
static inline v8f w8_splat3(v8f a) { return v8f_splat(v8f_extract(a, 3)); }
static inline v8f w8_zero_add(v8f a) { return v8f_add(a, v8f_zero()); }
static inline v8i w8_i_splat5(v8i a) { return v8i_splat(v8i_extract(a, 5)); }
static inline v8i w8_i_zero_or(v8i a) { return v8i_or(a, v8i_zero()); }

/* ---- the lists, by signature: inputs "_" output; F v8f, I v8i, M v8b ---- */

#define SIMD8_F_F(X)                                                                       \
    X(v8f_abs, 1) X(v8f_neg, 1) X(v8f_sqrt, 0) X(v8f_floor, 0) X(w8_load_store, 1)          \
    X(w8_halves, 1) X(w8_hmin, 0) X(w8_splat3, 1) X(w8_zero_add, 0)
#define SIMD8_FF_F(X)                                                                      \
    X(v8f_add, 0) X(v8f_sub, 0) X(v8f_mul, 0) X(v8f_div, 0) X(v8f_min, 1) X(v8f_max, 1)     \
    X(v8f_and, 1) X(v8f_or, 1) X(v8f_xor, 1) X(v8f_andnot, 1) X(v8f_xorsign, 1)             \
    X(w8_extract, 1)
#define SIMD8_FFF_F(X) X(v8f_madd, 0) X(v8f_msub, 0) X(v8f_nmsub, 0)
#define SIMD8_FF_M(X)                                                                      \
    X(v8f_lt, 1) X(v8f_le, 1) X(v8f_gt, 1) X(v8f_ge, 1) X(v8f_eq, 1) X(v8f_neq, 1)
#define SIMD8_F_M(X) X(v8f_isnan, 1) X(v8f_signbit, 1)
#define SIMD8_F_I(X) X(v8f_as_v8i, 1) X(v8f_to_v8i, 1) X(v8f_floor_v8i, 1) X(w8_argmin, 1)
#define SIMD8_I_F(X) X(v8i_as_v8f, 1) X(v8i_to_v8f, 1)
#define SIMD8_I_I(X)                                                                       \
    X(w8_i_load_store, 1) X(w8_i_halves, 1) X(w8_sll1, 1) X(w8_sll31, 1) X(w8_sll32, 1)      \
    X(w8_srl3, 1) X(w8_srl40, 1) X(w8_sra5, 1) X(w8_sra33, 1) X(w8_i_splat5, 1)            \
    X(w8_i_zero_or, 1)
#define SIMD8_II_I(X)                                                                      \
    X(v8i_add, 1) X(v8i_sub, 1) X(v8i_mullo, 1) X(v8i_min, 1) X(v8i_max, 1) X(v8i_and, 1)   \
    X(v8i_or, 1) X(v8i_xor, 1) X(v8i_andnot, 1) X(w8_shifts_var, 1) X(w8_i_extract, 1)
#define SIMD8_II_M(X)                                                                      \
    X(v8i_eq, 1) X(v8i_neq, 1) X(v8i_lt, 1) X(v8i_le, 1) X(v8i_gt, 1) X(v8i_ge, 1)
#define SIMD8_MFF_F(X) X(v8f_select, 1)
#define SIMD8_MII_I(X) X(v8i_select, 1)
#define SIMD8_M_M(X) X(v8b_not, 1) X(w8_true_and, 1) X(w8_false_or, 1)
#define SIMD8_MM_M(X) X(v8b_and, 1) X(v8b_or, 1) X(v8b_xor, 1) X(v8b_andnot, 1)
#define SIMD8_MMM_M(X) X(v8b_select, 1)
#define SIMD8_M_I(X) X(w8_reduce, 1) X(w8_b_as_i, 1)
#define SIMD8_M_F(X) X(w8_b_as_f, 1)
#define SIMD8_I_M(X) X(w8_from_movemask, 1)

/* Array forms, loaded and stored at this width (tests/simd_wide_gen.h). */
#define SW_LDF(p) v8f_loadu(p)
#define SW_LDI(p) v8i_loadu(p)
#define SW_LDM(p) v8i_eq(v8i_loadu(p), v8i_splat(-1))
#define SW_STF(p, v) v8f_storeu(p, v)
#define SW_STI(p, v) v8i_storeu(p, v)
#define SW_STM(p, v) v8i_storeu(p, v8b_as_v8i(v))
#include "tests/simd_wide_gen.h"

/* All the lists through one generator family G##_<sig>(op). */
#define SIMD8_ALL(G)                                                                       \
    SIMD8_F_F(G##_F_F) SIMD8_FF_F(G##_FF_F) SIMD8_FFF_F(G##_FFF_F) SIMD8_FF_M(G##_FF_M)    \
    SIMD8_F_M(G##_F_M) SIMD8_F_I(G##_F_I) SIMD8_I_F(G##_I_F) SIMD8_I_I(G##_I_I)            \
    SIMD8_II_I(G##_II_I) SIMD8_II_M(G##_II_M) SIMD8_MFF_F(G##_MFF_F)                       \
    SIMD8_MII_I(G##_MII_I) SIMD8_M_M(G##_M_M) SIMD8_MM_M(G##_MM_M) SIMD8_MMM_M(G##_MMM_M)  \
    SIMD8_M_I(G##_M_I) SIMD8_M_F(G##_M_F) SIMD8_I_M(G##_I_M)

#endif
