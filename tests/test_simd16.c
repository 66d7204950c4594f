/* The 16-wide SIMD layer (cell/simd16.h) against its scalar twin, lane for
 * lane: every operation of tests/simd16_ops.h on the same inputs through the
 * build's implementation (AVX-512 in make SIMD=avx512; the twin itself
 * otherwise, which checks the harness) and through tests/simd16_ref.c's
 * twin, bit for bit, on the inputs of tests/simd_wide_check.inc (the values
 * where implementations part ways, and random floats and integers). */
#include <criterion/criterion.h>
#include <criterion/logging.h>

#include "tests/simd16_ops.h"

#define SW_PFX sut16_
SIMD16_ALL(SWD)

const char *ref16_impl(void);

#define SW_N 16
#define SW_ALL SIMD16_ALL
#define SW_REF_PFX ref16_
#define SW_SUT_PFX sut16_
#include "tests/simd_wide_check.inc"

Test(simd16, every_operation_matches_the_scalar_twin_lane_for_lane, .timeout = 60)
{
    cr_assert_str_eq(ref16_impl(), "scalar", "the reference is the scalar twin");
    unsigned failed = sw_check_all();
    cr_log_info("simd16: %zu operations, %s against the scalar twin, %d vectors each",
                SW_NCHECKS, CELLRT_SIMD16_IMPL, NVEC);
    cr_assert_eq(failed, 0, "%u operations differ (see the log)", failed);
}

/* A mask and its movemask are one and the same bits, lane i at bit i. */
Test(simd16, masks_keep_lane_order)
{
    _Alignas(64) float a[16];
    for (int k = 0; k < 16; k++)
        a[k] = (float)k;
    v16b m = v16f_lt(v16f_load(a), v16f_splat(5.0f));
    cr_assert_eq(v16b_movemask(m), 0x1f);
    cr_assert_eq(v16b_count(m), 5);
    cr_assert_eq(v16f_extract(v16f_select(m, v16f_splat(-1.0f), v16f_load(a)), 14), 14.0f);
    cr_assert_eq(v16f_extract(v16f_select(m, v16f_splat(-1.0f), v16f_load(a)), 4), -1.0f);
}
