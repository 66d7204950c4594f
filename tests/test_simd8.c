/* The 8-wide SIMD layer (cell/simd8.h) against its scalar twin, lane for
 * lane: every operation of tests/simd8_ops.h on the same inputs through the
 * build's implementation (AVX2 in make SIMD=avx2; the twin itself otherwise,
 * which checks the harness) and through tests/simd8_ref.c's twin, bit for
 * bit (two NaNs count as equal where the operation computes rather than
 * moves bits). Inputs mix the values where implementations part ways: ±0,
 * ±Inf, NaNs of both signs, denormals, FLT_MIN and FLT_MAX, 2^23 and 2^31
 * and their neighbours, halves, and random floats and integers. */
#include <criterion/criterion.h>
#include <criterion/logging.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "tests/rng.h"
#include "tests/simd8_ops.h"

#define SW_PFX sut8_
SIMD8_ALL(SWD)

const char *ref8_impl(void);

#define SW_N 8
#define SW_ALL SIMD8_ALL
#define SW_REF_PFX ref8_
#define SW_SUT_PFX sut8_
#include "tests/simd_wide_check.inc"

Test(simd8, every_operation_matches_the_scalar_twin_lane_for_lane, .timeout = 60)
{
    cr_assert_str_eq(ref8_impl(), "scalar", "the reference is the scalar twin");
    unsigned failed = sw_check_all();
    cr_log_info("simd8: %zu operations, %s against the scalar twin, %d vectors each",
                SW_NCHECKS, CELLRT_SIMD8_IMPL, NVEC);
    cr_assert_eq(failed, 0, "%u operations differ (see the log)", failed);
}

/* The tree of hmin and the lane argmin picks are part of the contract. */
Test(simd8, hmin_and_argmin_follow_the_documented_tree)
{
    _Alignas(32) float a[8] = {3, 1, 4, 1, 5, 9, 2, 6};
    v8f v = v8f_load(a);
    cr_assert_eq(v8f_hmin(v), 1.0f);
    cr_assert_eq(v8f_argmin(v), 1, "the lowest lane holding the minimum");
    _Alignas(32) float z[8] = {0.0f, 1, 1, 1, -0.0f, 1, 1, 1};
    /* lanes 0 and 4 pair first: min(+0, -0) = -0 (the second operand) */
    cr_assert(signbit(v8f_hmin(v8f_load(z))), "min(+0, -0) keeps the second operand");
    _Alignas(32) float n[8] = {1, 2, 3, 4, 5, 6, NAN, 8};
    cr_assert_eq(v8f_argmin(v8f_load(n)) >= 0 && v8f_argmin(v8f_load(n)) < 8, 1);
}
