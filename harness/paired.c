/* Decisions on paired measurements: see paired.h. */
#include "harness/paired.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    if (isnan(x) || isnan(y)) /* rounds with no number sort last */
        return isnan(x) - isnan(y);
    return (x > y) - (x < y);
}

/* P(B < k) for B ~ Binomial(n, 1/2). */
static double below(unsigned n, unsigned k)
{
    double p = 0.0, term = ldexp(1.0, -(int)n); /* C(n, 0) / 2^n */
    for (unsigned i = 0; i < k && i <= n; i++) {
        p += term;
        term = term * (double)(n - i) / (double)(i + 1);
    }
    return p;
}

struct estimate paired_estimate(const double *x, unsigned n)
{
    const double nan = (double)NAN;
    struct estimate e = {.n = n, .median = nan, .lo = nan, .hi = nan, .coverage = 0.0};
    if (n == 0)
        return e;
    double *s = malloc(n * sizeof *s);
    if (!s)
        return e;
    memcpy(s, x, n * sizeof *s);
    qsort(s, n, sizeof *s, cmp_double);
    while (n && isnan(s[n - 1])) /* left out: the estimate is of the rounds that have one */
        n--;
    e.n = n;
    if (!n) {
        free(s);
        return e;
    }
    e.median = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
    /* The largest k with coverage 1 - 2 P(B < k) >= the level; at least 1. */
    unsigned k = 1;
    while (k + 1 <= (n + 1) / 2 && 1.0 - 2.0 * below(n, k + 1) >= PAIRED_LEVEL)
        k++;
    e.lo = s[k - 1];
    e.hi = s[n - k];
    e.coverage = 1.0 - 2.0 * below(n, k);
    free(s);
    return e;
}

struct estimate paired_ratio(const double *a, const double *b, unsigned n, double *out)
{
    for (unsigned i = 0; i < n; i++)
        out[i] = a[i] > 0.0 ? b[i] / a[i] : (double)NAN;
    return paired_estimate(out, n);
}

enum tri paired_at_least(const struct estimate *e, double t)
{
    if (!(e->lo == e->lo) || !(e->hi == e->hi)) /* NaN: nothing measured */
        return TRI_UNDECIDED;
    if (e->lo >= t)
        return TRI_TRUE;
    if (e->hi < t)
        return TRI_FALSE;
    return TRI_UNDECIDED;
}

enum tri paired_at_most(const struct estimate *e, double t)
{
    if (!(e->lo == e->lo) || !(e->hi == e->hi))
        return TRI_UNDECIDED;
    if (e->hi <= t)
        return TRI_TRUE;
    if (e->lo > t)
        return TRI_FALSE;
    return TRI_UNDECIDED;
}

enum tri tri_and(enum tri a, enum tri b)
{
    if (a == TRI_FALSE || b == TRI_FALSE)
        return TRI_FALSE;
    return a == TRI_TRUE && b == TRI_TRUE ? TRI_TRUE : TRI_UNDECIDED;
}

enum tri tri_or(enum tri a, enum tri b)
{
    if (a == TRI_TRUE || b == TRI_TRUE)
        return TRI_TRUE;
    return a == TRI_FALSE && b == TRI_FALSE ? TRI_FALSE : TRI_UNDECIDED;
}

enum tri tri_not(enum tri a)
{
    return a == TRI_TRUE ? TRI_FALSE : a == TRI_FALSE ? TRI_TRUE : TRI_UNDECIDED;
}
