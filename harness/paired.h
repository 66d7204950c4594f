/* Decisions on paired measurements: a claim compares configurations that
 * were measured in the same rounds, back to back (figures_time), so it
 * reads one number per round (a ratio of two renders, a speed-up, the
 * slowest of three over the fastest) and decides on their distribution,
 * not on medians measured apart.
 *
 * The interval is distribution-free: for n rounds, the order statistics
 * x(k) and x(n+1-k) bracket the median with probability 1 - 2 P(B < k),
 * B ~ Binomial(n, 1/2), and k is the largest for which that is at least
 * PAIRED_LEVEL. It needs no model of the noise (timings are skewed: a
 * round is slowed by a neighbour, never sped up), nothing random (the same
 * samples give the same interval), and at least PAIRED_MIN_ROUNDS rounds;
 * fewer give [min, max] and a lower coverage, which the estimate says. */
#ifndef CELLRT_PAIRED_H
#define CELLRT_PAIRED_H

#include <stdbool.h>

/* Confidence of every interval, and the fewest rounds that reach it. */
#define PAIRED_LEVEL 0.95
#define PAIRED_MIN_ROUNDS 6

/* A per-round statistic: its median over n rounds and an interval for it. */
struct estimate {
    unsigned n;
    double median, lo, hi;
    double coverage; /* the interval's probability of holding the median (>= PAIRED_LEVEL
                        from PAIRED_MIN_ROUNDS rounds on) */
};

/* The estimate of x[0..n-1] (x is not reordered). n = 0 gives all NaN. */
struct estimate paired_estimate(const double *x, unsigned n);

/* Per-round ratios b[i] / a[i] of n rounds into out, and their estimate. */
struct estimate paired_ratio(const double *a, const double *b, unsigned n, double *out);

/* A test of a rule on an estimate: decided by its interval, or not yet. */
enum tri { TRI_FALSE, TRI_TRUE, TRI_UNDECIDED };

/* Whether the statistic is at least t: true if its interval lies at or
 * above t, false if wholly below, undecided if it straddles t. */
enum tri paired_at_least(const struct estimate *e, double t);

/* Whether the statistic is at most t (the mirror of paired_at_least). */
enum tri paired_at_most(const struct estimate *e, double t);

/* Kleene's three-valued and, or, not. */
enum tri tri_and(enum tri a, enum tri b);
enum tri tri_or(enum tri a, enum tri b);
enum tri tri_not(enum tri a);

/* A tri of a test that needs no interval (counts, modelled numbers). */
static inline enum tri tri_of(bool b) { return b ? TRI_TRUE : TRI_FALSE; }

#endif
