/* The decisions every timed claim is made by (harness/paired.h): the
 * interval of the median from order statistics, at the binomial coverage
 * the tables give, and the three-valued tests that read it. */
#include <criterion/criterion.h>

#include <math.h>

#include "harness/paired.h"

Test(paired, intervals_are_the_order_statistics_the_binomial_tables_give)
{
    /* n = 6: [x(1), x(6)], 1 - 2/64; n = 10: [x(2), x(9)]; n = 15: [x(4), x(12)]. */
    const double six[] = {6, 1, 5, 2, 4, 3};
    struct estimate e = paired_estimate(six, 6);
    cr_assert_eq(e.n, 6);
    cr_assert_float_eq(e.median, 3.5, 1e-12);
    cr_assert_eq(e.lo, 1);
    cr_assert_eq(e.hi, 6);
    cr_assert_float_eq(e.coverage, 1.0 - 2.0 / 64.0, 1e-12);
    double ten[10], fifteen[15];
    for (int i = 0; i < 10; i++)
        ten[i] = 10 - i;
    e = paired_estimate(ten, 10);
    cr_assert_eq(e.lo, 2);
    cr_assert_eq(e.hi, 9);
    cr_assert_float_eq(e.coverage, 1.0 - 2.0 * 11.0 / 1024.0, 1e-12);
    for (int i = 0; i < 15; i++)
        fifteen[i] = i + 1;
    e = paired_estimate(fifteen, 15);
    cr_assert_eq(e.median, 8);
    cr_assert_eq(e.lo, 4);
    cr_assert_eq(e.hi, 12);
    cr_assert_geq(e.coverage, 0.95);
    /* Below PAIRED_MIN_ROUNDS the interval is [min, max] and says so. */
    const double three[] = {2, 1, 3};
    e = paired_estimate(three, 3);
    cr_assert(e.lo == 1 && e.hi == 3 && e.coverage < PAIRED_LEVEL);
    e = paired_estimate(NULL, 0);
    cr_assert(isnan(e.median));
}

Test(paired, ratios_are_taken_round_by_round)
{
    /* A machine that slows in the middle: the medians of a and b, taken
     * apart, barely differ; the per-round ratio shows b is 10 % slower. */
    const double a[] = {100, 100, 200, 200, 100, 100};
    const double b[] = {110, 110, 220, 220, 110, 110};
    double r[6];
    struct estimate e = paired_ratio(a, b, 6, r);
    cr_assert_float_eq(e.lo, 1.1, 1e-12);
    cr_assert_float_eq(e.hi, 1.1, 1e-12);
    cr_assert_eq(paired_at_least(&e, 1.05), TRI_TRUE);
}

Test(paired, a_test_is_decided_only_by_an_interval_on_one_side)
{
    const struct estimate above = {.n = 6, .median = 1.2, .lo = 1.1, .hi = 1.3};
    const struct estimate below = {.n = 6, .median = 0.9, .lo = 0.8, .hi = 0.95};
    const struct estimate across = {.n = 6, .median = 1.0, .lo = 0.9, .hi = 1.1};
    cr_assert_eq(paired_at_least(&above, 1.05), TRI_TRUE);
    cr_assert_eq(paired_at_least(&below, 1.0), TRI_FALSE);
    cr_assert_eq(paired_at_least(&across, 1.0), TRI_UNDECIDED);
    cr_assert_eq(paired_at_most(&below, 1.0), TRI_TRUE);
    cr_assert_eq(paired_at_most(&above, 1.0), TRI_FALSE);
    cr_assert_eq(paired_at_most(&across, 1.0), TRI_UNDECIDED);
    const struct estimate none = paired_estimate(NULL, 0);
    cr_assert_eq(paired_at_least(&none, 0.0), TRI_UNDECIDED);
}

Test(paired, three_valued_logic)
{
    const enum tri T = TRI_TRUE, F = TRI_FALSE, U = TRI_UNDECIDED;
    cr_assert_eq(tri_and(T, T), T);
    cr_assert_eq(tri_and(T, U), U);
    cr_assert_eq(tri_and(F, U), F);
    cr_assert_eq(tri_or(F, F), F);
    cr_assert_eq(tri_or(F, U), U);
    cr_assert_eq(tri_or(T, U), T);
    cr_assert_eq(tri_not(U), U);
    cr_assert_eq(tri_not(T), F);
}
