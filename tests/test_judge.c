/* The verdict rules of rtbench figures (harness/judge.h), held against
 * made-up tables. For every claim of every judge: a clear hold, a clear
 * failure (and the partial level where the rule has one), and rounds whose
 * interval straddles the threshold, which must stay inconclusive
 * (REPORT_NOISE), marked undecided and naming the points it read, so that
 * figures_decide can time them again. Also: modelled and counted claims
 * are exact (never undecided, never timed), the measured text names the
 * numbers read, a missing row leaves its claim "not measured", and a claim
 * that fails says why where its judge promises a mechanism.
 *
 * Rounds are built so the interval lands where a test wants it. For 9
 * rounds paired_estimate brackets the median by the order statistics x(2)
 * and x(8) (k = 2: coverage 1 - 2 P(B < 2) = 1 - 20/512 = 0.961; k = 3
 * would give 0.82), so around(lo, med, hi) makes 9 rounds with x(2) = lo,
 * x(5) = med, x(8) = hi and one round outside the interval on each side
 * (which the interval must not read), in a scrambled order. Ratios are
 * made exact by giving the denominator the same value every round, or by a
 * shared per-round slowdown (noisy()): the machine is slower in some
 * rounds, every configuration alike, so each row's own interval is wide
 * but the per-round ratios are exact; the rules must decide on those.
 *
 * Claims are found by index, in the order each judge emits them; pick()
 * checks each index against words of the claim's text, so a reordering
 * fails loudly. The order relied on:
 *   judge_images    0 the same images
 *   judge_fig2      0 measured speed-up, 1 modelled speed-up
 *   judge_fig3      0..2 measured: 8x8 vs 32x32, 640x2 best block, 1280x1 slower;
 *                   3..5 the same, modelled
 *   judge_fig5      0 forest primary, 1 eye secondary, 2 spherebox secondary, 3 coherence
 *   judge_fig6      0 builds, 1 forest build ratio, 2..6 measured renders (spherebox,
 *                   eye equal, eye hierarchy, forest BIH, forest hgrid), 7..11 the same
 *                   modelled, 12 forest time to image, 13 time-to-image order
 *   judge_fig7      0 depth 3, 1 depth 2
 *   judge_fig8      0..2 measured: grids stable, BIH rises more steeply, depth costs BIH
 *                   more; 3..5 the same, modelled
 *   judge_table1    0 atomic vs DMA sync, 1 atomic async cheapest, 2 cold vs hot cache
 *   judge_ablations 0..2 measured: micro-cache, unroll, direct secondary; 3..5 modelled
 *   judge_accuracy  0 spherebox depth 4, 1 weight cut-off's images, 2 scaled offset,
 *                   3 weight cut-off's time saved, 4 watertight test's cost, 5 hgrid's
 *                   watertight cost, 6 hgrid's scaled offset, 7 bih's watertight cost,
 *                   8 bih's scaled offset
 *   judge_hardcases 0 watertight escapes, 1 shared edges, 2 Moller-Trumbore over distance,
 *                   3 scaled against fixed offset, 4 bounded time, 5 extreme rays with
 *                   Moller-Trumbore, 6 with the watertight test, 7 degenerate geometry
 *
 * What is missing is "not measured": a missing row, scene or switch
 * leaves its claims unmeasured, neither judged on zeros or on nothing
 * (fig2's modelled claim, fig5), nor dropped (fig8, ablations), nor
 * inconclusive (table1 without repeats); and a round with no time does not
 * corrupt an interval (judge_ratio). */
#include <criterion/criterion.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "harness/judge.h"

/* ---- rounds ---- */

#define ROUNDS 9
#define POOL 16384

/* Every row's rounds live here: the judges only read them, and nothing is
 * left to free. Reset before each test (Criterion forks each one anyway). */
static double pool[POOL];
static unsigned pool_used;

static void pool_reset(void) { pool_used = 0; }

static struct samples take(unsigned n)
{
    cr_assert_leq(pool_used + n, POOL, "the test's sample pool is exhausted");
    struct samples s = {pool + pool_used, n, n};
    pool_used += n;
    return s;
}

/* A fixed order the rounds come in (sorted position of round i). */
static const unsigned scramble[ROUNDS] = {4, 0, 7, 2, 8, 1, 5, 3, 6};

/* 9 rounds whose interval is exactly [lo, hi] around the median med. */
static struct samples around(double lo, double med, double hi)
{
    cr_assert(lo <= med && med <= hi, "around(%g, %g, %g): not in order", lo, med, hi);
    const double out = 0.5 * (hi - lo) + 1e-3 * (1 + fabs(med));
    /* a positive value (a time) stays positive */
    const double below = lo > 0 && lo - out <= 0 ? 0.5 * lo : lo - out;
    const double sorted[ROUNDS] = {below,
                                   lo,
                                   lo + (med - lo) / 3,
                                   lo + 2 * (med - lo) / 3,
                                   med,
                                   med + (hi - med) / 3,
                                   med + 2 * (hi - med) / 3,
                                   hi,
                                   hi + out};
    struct samples s = take(ROUNDS);
    for (unsigned i = 0; i < ROUNDS; i++)
        s.v[i] = sorted[scramble[i]];
    return s;
}

/* Rounds around med, +-rel of it. */
static struct samples about(double med, double rel)
{
    return around(med * (1 - rel), med, med * (1 + rel));
}

/* The same value every round. */
static struct samples consts(double v)
{
    struct samples s = take(ROUNDS);
    for (unsigned i = 0; i < ROUNDS; i++)
        s.v[i] = v;
    return s;
}

/* The machine's slowdown in each round, alike for every configuration:
 * each row's own interval is [0.93 v, 1.21 v], per-round ratios are exact. */
static const double slowdown[ROUNDS] = {1.00, 0.93, 1.21, 1.05, 0.90, 1.12, 0.97, 1.35, 0.98};

static struct samples noisy(double v)
{
    struct samples s = take(ROUNDS);
    for (unsigned i = 0; i < ROUNDS; i++)
        s.v[i] = v * slowdown[i];
    return s;
}

/* s with its rounds rotated by `by`: rows built alike by around() rank
 * their rounds alike, so their ratios are exact; rotated, they are not. */
static struct samples rotated(struct samples s, unsigned by)
{
    double v[ROUNDS];
    cr_assert_eq(s.n, ROUNDS);
    for (unsigned i = 0; i < ROUNDS; i++)
        v[i] = s.v[(i + by) % ROUNDS];
    memcpy(s.v, v, sizeof v);
    return s;
}

static struct samples times(double v, bool noise) { return noise ? noisy(v) : consts(v); }

static uint64_t bit(int point) { return (uint64_t)1 << point; }

/* ---- claims ---- */

/* Room for more claims than any judge may emit, to see an overrun. */
#define ROOM (JUDGE_MAX_CLAIMS + 8)

/* Claim i of n, checked to be the one about `words`. */
static const struct report_claim *pick(const struct report_claim *c, unsigned n, unsigned i,
                                       const char *words)
{
    cr_assert_leq(n, JUDGE_MAX_CLAIMS, "the judge emitted %u claims, more than %d", n,
                  JUDGE_MAX_CLAIMS);
    cr_assert_lt(i, n, "claim %u (\"%s\") missing: the judge emitted %u", i, words, n);
    cr_assert(strstr(c[i].claim, words), "claim %u is \"%s\", expected the one about \"%s\"", i,
              c[i].claim, words);
    return &c[i];
}

#define VERDICT(x, v)                                                                            \
    cr_assert_eq((x)->verdict, (v), "%s: measured \"%s\" gave \"%s\", expected \"%s\"",         \
                 (x)->claim, (x)->measured, report_verdict_text((x)->verdict),                  \
                 report_verdict_text(v))

/* Decided: verdict v and not asking for more rounds. */
#define DECIDED(x, v)                                                                            \
    do {                                                                                         \
        VERDICT(x, v);                                                                           \
        cr_assert(!(x)->undecided, "%s: decided (%s) yet marked undecided", (x)->claim,          \
                  report_verdict_text(v));                                                      \
    } while (0)

/* A timed claim decided on its interval. */
#define TIMED(x, v)                                                                              \
    do {                                                                                         \
        DECIDED(x, v);                                                                           \
        cr_assert((x)->timed, "%s: decided on rounds, so timed", (x)->claim);                    \
        cr_assert((x)->est.n > 0, "%s: its estimate has no rounds", (x)->claim);                 \
    } while (0)

/* An exact claim (counts, modelled cycles, image errors): no interval, no points. */
#define EXACT(x, v)                                                                              \
    do {                                                                                         \
        DECIDED(x, v);                                                                           \
        cr_assert(!(x)->timed, "%s: exact, yet timed", (x)->claim);                              \
        cr_assert_eq((x)->points, (uint64_t)0, "%s: exact, yet reads points %#llx", (x)->claim,  \
                     (unsigned long long)(x)->points);                                           \
    } while (0)

/* Inconclusive: the interval shown straddles the threshold, and the claim
 * asks for more rounds of exactly the points `pts`. */
#define INCONCLUSIVE(x, pts)                                                                     \
    do {                                                                                         \
        VERDICT(x, REPORT_NOISE);                                                                \
        cr_assert((x)->undecided, "%s: inconclusive, so undecided", (x)->claim);                 \
        cr_assert((x)->timed, "%s: inconclusive on rounds, so timed", (x)->claim);               \
        cr_assert_eq((x)->points, (uint64_t)(pts), "%s: reads points %#llx, expected %#llx",     \
                     (x)->claim, (unsigned long long)(x)->points, (unsigned long long)(pts));    \
        cr_assert((x)->est.lo <= (x)->threshold && (x)->threshold <= (x)->est.hi,                \
                  "%s: the interval shown [%g, %g] should straddle its threshold %g",            \
                  (x)->claim, (x)->est.lo, (x)->est.hi, (x)->threshold);                         \
    } while (0)

#define SAYS(x, text)                                                                            \
    cr_assert(strstr((x)->measured, text), "%s: measured \"%s\" should name \"%s\"", (x)->claim, \
              (x)->measured, text)

#define EXPLAINS(x, text)                                                                        \
    cr_assert((x)->mechanism[0] && strstr((x)->mechanism, text),                                 \
              "%s (%s): mechanism \"%s\" should name \"%s\"", (x)->claim,                        \
              report_verdict_text((x)->verdict), (x)->mechanism, text)

#define NO_MECHANISM(x)                                                                          \
    cr_assert_eq((x)->mechanism[0], '\0', "%s holds, yet explains \"%s\"", (x)->claim,           \
                 (x)->mechanism)

TestSuite(judge_rounds, .init = pool_reset);
TestSuite(judge_images, .init = pool_reset);
TestSuite(judge_fig2, .init = pool_reset);
TestSuite(judge_fig3, .init = pool_reset);
TestSuite(judge_fig5, .init = pool_reset);
TestSuite(judge_fig6, .init = pool_reset);
TestSuite(judge_fig7, .init = pool_reset);
TestSuite(judge_fig8, .init = pool_reset);
TestSuite(judge_table1, .init = pool_reset);
TestSuite(judge_ablations, .init = pool_reset);
TestSuite(judge_accuracy, .init = pool_reset);

/* ---- the helpers themselves ---- */

Test(judge_rounds, around_puts_the_interval_exactly_where_asked)
{
    struct samples s = around(0.9, 1.0, 1.2);
    struct estimate e = paired_estimate(s.v, s.n);
    cr_assert_eq(e.n, ROUNDS);
    cr_assert_eq(e.lo, 0.9, "x(2) is lo: %g", e.lo);
    cr_assert_eq(e.hi, 1.2, "x(8) is hi: %g", e.hi);
    cr_assert_eq(e.median, 1.0);
    cr_assert_geq(e.coverage, PAIRED_LEVEL);
    cr_assert_float_eq(e.coverage, 1.0 - 20.0 / 512.0, 1e-12);
    /* the outer rounds are outside the interval */
    double lo = INFINITY, hi = -INFINITY;
    for (unsigned i = 0; i < s.n; i++) {
        lo = fmin(lo, s.v[i]);
        hi = fmax(hi, s.v[i]);
    }
    cr_assert(lo < e.lo && hi > e.hi);
}

Test(judge_rounds, judge_ratio_pairs_rounds_so_a_shared_slowdown_cancels)
{
    struct samples a = noisy(100), b = noisy(110);
    struct estimate ea = paired_estimate(a.v, a.n), eb = paired_estimate(b.v, b.n);
    cr_assert_lt(eb.lo, ea.hi, "apart, the two rows' intervals overlap");
    struct estimate r = judge_ratio(&a, &b);
    cr_assert_float_eq(r.lo, 1.1, 1e-12);
    cr_assert_float_eq(r.hi, 1.1, 1e-12);
    cr_assert_eq(r.n, ROUNDS);
    /* over the rounds both have */
    b.n = 7;
    cr_assert_eq(judge_ratio(&a, &b).n, 7u);
}

Test(judge_rounds, a_round_with_no_time_leaves_the_ratio_interval_ordered)
{
    /* round 6's denominator is 0 (a render that failed): its ratio is no
     * number, and the interval must come from the other 8 rounds */
    double d[ROUNDS], v[ROUNDS] = {110, 90, 130, 100, 105, 95, 120, 101, 99};
    for (unsigned i = 0; i < ROUNDS; i++)
        d[i] = i == 6 ? 0 : 100;
    struct samples den = {d, ROUNDS, ROUNDS}, num = {v, ROUNDS, ROUNDS};
    struct estimate e = judge_ratio(&den, &num);
    cr_assert(!isnan(e.median) && !isnan(e.lo) && !isnan(e.hi),
              "median %g [%g, %g]: a NaN round leaked into the estimate", e.median, e.lo, e.hi);
    cr_assert(e.lo <= e.median && e.median <= e.hi, "median %g outside its interval [%g, %g]",
              e.median, e.lo, e.hi);
    cr_assert(e.lo >= 0.9 - 1e-12 && e.hi <= 1.3 + 1e-12, "[%g, %g] beyond the rounds' ratios",
              e.lo, e.hi);
}

/* ---- reference images ---- */

static void images_make(struct images_row r[4])
{
    static const char *const scenes[2] = {"spherebox", "forest"}, *const tr[2] = {"grid", "bih"};
    for (unsigned i = 0; i < 4; i++)
        r[i] = (struct images_row){.scene = scenes[i / 2], .tracer = tr[i % 2], .rmse = 0.001,
                                   .psnr = 55, .max_error = 0.02, .share_over = 0.001,
                                   .rays = 1000, .rays_embree = 1000};
    r[3].psnr = 45.0;
    r[3].share_over = 0.004;
}

Test(judge_images, all_images_above_40db_with_few_pixels_off_hold)
{
    struct images_row r[4];
    images_make(r);
    struct report_claim c[ROOM];
    unsigned n = judge_images(r, 4, c);
    cr_assert_eq(n, 1u);
    const struct report_claim *x = pick(c, n, 0, "same images");
    EXACT(x, REPORT_HOLDS);
    SAYS(x, "45.0 dB (forest)");
    SAYS(x, "0.400 %");
    NO_MECHANISM(x);
}

Test(judge_images, one_image_at_35db_holds_partly_and_says_why)
{
    struct images_row r[4];
    images_make(r);
    r[1].psnr = 35.0;
    r[1].share_over = 0.02;
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_images(r, 4, c), 0, "same images");
    EXACT(x, REPORT_PARTLY);
    SAYS(x, "35.0 dB (spherebox)");
    EXPLAINS(x, "2.000 % of pixels");
}

Test(judge_images, many_pixels_off_at_a_high_psnr_holds_only_partly)
{
    struct images_row r[4];
    images_make(r);
    r[2].share_over = 0.05; /* PSNR 55 dB, yet 5 % of pixels visibly off */
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_images(r, 4, c), 0, "same images");
    EXACT(x, REPORT_PARTLY);
    SAYS(x, "5.000 %");
    EXPLAINS(x, "5.000 %");
}

Test(judge_images, an_image_below_30db_does_not_hold)
{
    struct images_row r[4];
    images_make(r);
    r[0].psnr = 24.0;
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_images(r, 4, c), 0, "same images");
    EXACT(x, REPORT_NOT);
    SAYS(x, "24.0 dB (spherebox)");
    EXPLAINS(x, "shared edge");
}

Test(judge_images, exactly_40db_is_decided_exactly_not_inconclusive)
{
    struct images_row r[4];
    images_make(r);
    r[3].psnr = IMAGES_PSNR_HOLDS;
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_images(r, 4, c), 0, "same images");
    EXACT(x, REPORT_HOLDS);
    r[3].psnr = IMAGES_PSNR_PARTLY - 1e-9;
    x = pick(c, judge_images(r, 4, c), 0, "same images");
    EXACT(x, REPORT_NOT);
}

Test(judge_images, no_images_compared_is_unmeasured)
{
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_images(NULL, 0, c), 0, "same images");
    VERDICT(x, REPORT_UNMEASURED);
    cr_assert(!x->undecided);
}

/* ---- Fig. 2 ---- */

static const char *const tracers3[3] = {"grid", "hgrid", "bih"};

/* Rows of three tracers at k = 1..FIG2_SPES (tracer t, k at index
 * FIG2_SPES t + k - 1), measured up to nw workers. eff[t]: tracer t's
 * efficiency at nw workers, {lo, median, hi}; meff[t]: its modelled
 * efficiency at 6 SPEs (< 0: not modelled); busy: the share of its cores
 * each row kept busy. *need: the points the efficiency is read from (k = 1,
 * whose time the speed-up divides, and k = nw); *all: every measured row. */
#define F2_N (3 * FIG2_SPES)
static unsigned fig2_make(struct fig2_row *r, unsigned nw, const double eff[3][3],
                          const double meff[3], double busy, uint64_t *need, uint64_t *all)
{
    unsigned i = 0;
    *need = *all = 0;
    for (unsigned t = 0; t < 3; t++)
        for (unsigned k = 1; k <= FIG2_SPES; k++, i++) {
            struct fig2_row *x = &r[i];
            memset(x, 0, sizeof *x);
            x->tracer = tracers3[t];
            x->k = k;
            x->measured = k <= nw;
            x->point = x->measured ? (int)i : -1;
            if (x->measured) {
                x->ms = consts(600.0 / k);
                x->speedup = k == nw ? around(nw * eff[t][0], nw * eff[t][1], nw * eff[t][2])
                             : k == 1 ? consts(1.0)
                                      : consts(0.9 * k);
                x->cpu_util = busy * k;
                *all |= bit(x->point);
                if (k == 1 || k == nw)
                    *need |= bit(x->point);
            }
            x->modelled_ms = meff[t] < 0 ? (double)NAN
                             : k == FIG2_SPES ? 6000.0 / (FIG2_SPES * meff[t])
                                              : 6000.0 / k;
            x->modelled_speedup = 6000.0 / x->modelled_ms;
        }
    return i;
}

static const double linear3[3][3] = {{0.92, 0.95, 0.97}, {0.90, 0.93, 0.96}, {0.91, 0.94, 0.98}};
static const double mlinear3[3] = {0.97, 0.95, 0.92};

Test(judge_fig2, efficiency_above_85pct_for_all_three_holds)
{
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, linear3, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    unsigned k = judge_fig2(r, n, 4, c);
    cr_assert_eq(k, 2u);
    const struct report_claim *x = pick(c, k, 0, "measured: the speed-up");
    TIMED(x, REPORT_HOLDS);
    cr_assert_geq(x->est.lo, FIG2_LINEAR, "the interval shown is the one that decided");
    SAYS(x, "grid 95 % [92, 97]");
    SAYS(x, "hgrid 93 % [90, 96]");
    SAYS(x, "bih 94 % [91, 98]");
    SAYS(x, "3.92");
    NO_MECHANISM(x);
}

Test(judge_fig2, one_tracer_linear_the_others_at_75pct_holds_partly)
{
    const double eff[3][3] = {{0.92, 0.95, 0.97}, {0.72, 0.75, 0.78}, {0.72, 0.75, 0.78}};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, eff, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 0, "measured: the speed-up");
    TIMED(x, REPORT_PARTLY);
    EXPLAINS(x, "3.92 of 4 cores busy");
}

Test(judge_fig2, all_three_between_70_and_85pct_holds_partly)
{
    const double eff[3][3] = {{0.75, 0.78, 0.80}, {0.74, 0.77, 0.80}, {0.71, 0.76, 0.82}};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, eff, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 0, "measured: the speed-up");
    TIMED(x, REPORT_PARTLY);
}

Test(judge_fig2, efficiency_of_60pct_does_not_hold_and_blames_the_host)
{
    const double eff[3][3] = {{0.55, 0.60, 0.65}, {0.55, 0.60, 0.65}, {0.50, 0.58, 0.66}};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, eff, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 0, "measured: the speed-up");
    TIMED(x, REPORT_NOT);
    cr_assert_lt(x->est.hi, FIG2_PARTLY, "shown: the weaker test that failed");
    SAYS(x, "grid 60 % [55, 65]");
    EXPLAINS(x, "shared caches");
}

Test(judge_fig2, efficiency_straddling_85pct_is_inconclusive)
{
    const double eff[3][3] = {{0.92, 0.95, 0.97}, {0.80, 0.86, 0.90}, {0.90, 0.93, 0.96}};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, eff, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 0, "measured: the speed-up");
    INCONCLUSIVE(x, x->points); /* the points are checked below */
    cr_assert_eq(x->threshold, FIG2_LINEAR);
    cr_assert_float_eq(x->est.lo, 0.80, 1e-12, "shown: hgrid's, the undecided one");
    cr_assert_eq(x->points & need, need, "reads the k = 1 and k = 4 points: %#llx of %#llx",
                 (unsigned long long)x->points, (unsigned long long)need);
    cr_assert_eq(x->points & ~all, (uint64_t)0, "reads only measured points");
    cr_assert_eq(x->mechanism[0], '\0', "inconclusive: nothing to explain yet");
}

Test(judge_fig2, efficiency_straddling_70pct_is_inconclusive)
{
    const double eff[3][3] = {{0.65, 0.72, 0.78}, {0.66, 0.72, 0.77}, {0.65, 0.73, 0.79}};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, eff, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 0, "measured: the speed-up");
    INCONCLUSIVE(x, x->points);
    cr_assert_eq(x->threshold, FIG2_PARTLY, "the partial level is what is undecided");
    cr_assert_eq(x->points & need, need);
}

Test(judge_fig2, cores_not_kept_busy_is_unmeasured_with_a_mechanism)
{
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, linear3, mlinear3, 0.60, &need, &all); /* 2.4 of 4 cores */
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 0, "measured: the speed-up");
    VERDICT(x, REPORT_UNMEASURED);
    cr_assert(!x->undecided, "more rounds would not free the cores");
    SAYS(x, "2.40 of 4 cores");
    SAYS(x, "grid 95 %");
    EXPLAINS(x, "other processes held the cores");
    EXPLAINS(x, "2.40 of 4");
}

Test(judge_fig2, one_core_or_no_row_at_the_workers_is_unmeasured)
{
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 1, linear3, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 1, c), 0, "measured: the speed-up");
    VERDICT(x, REPORT_UNMEASURED);
    /* four workers measured, but the rows asked about (5 workers) are not */
    n = fig2_make(r, 4, linear3, mlinear3, 0.98, &need, &all);
    x = pick(c, judge_fig2(r, n, 5, c), 0, "measured: the speed-up");
    VERDICT(x, REPORT_UNMEASURED);
}

Test(judge_fig2, modelled_efficiency_above_85pct_holds_exactly_while_rounds_straddle)
{
    const double eff[3][3] = {{0.80, 0.86, 0.90}, {0.80, 0.86, 0.90}, {0.80, 0.86, 0.90}};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, eff, mlinear3, 0.98, &need, &all);
    struct report_claim c[ROOM];
    unsigned k = judge_fig2(r, n, 4, c);
    VERDICT(pick(c, k, 0, "measured: the speed-up"), REPORT_NOISE);
    const struct report_claim *x = pick(c, k, 1, "modelled: nearly linear");
    EXACT(x, REPORT_HOLDS);
    SAYS(x, "grid 97 %, hgrid 95 %, bih 92 %");
}

Test(judge_fig2, modelled_efficiency_linear_for_one_tracer_holds_partly)
{
    const double meff[3] = {0.95, 0.60, 0.50};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, linear3, meff, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 1, "modelled: nearly linear");
    EXACT(x, REPORT_PARTLY);
    SAYS(x, "hgrid 60 %");
}

Test(judge_fig2, modelled_efficiency_of_50pct_does_not_hold)
{
    const double meff[3] = {0.50, 0.55, 0.45};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, linear3, meff, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 1, "modelled: nearly linear");
    EXACT(x, REPORT_NOT);
    SAYS(x, "bih 45 %");
}

Test(judge_fig2, no_modelled_rows_leave_the_modelled_claim_unmeasured)
{
    const double none[3] = {-1, -1, -1};
    struct fig2_row r[F2_N];
    uint64_t need, all;
    unsigned n = fig2_make(r, 4, linear3, none, 0.98, &need, &all);
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig2(r, n, 4, c), 1, "modelled: nearly linear");
    VERDICT(x, REPORT_UNMEASURED);
}

/* ---- Fig. 3 ---- */

enum { F3_8, F3_16, F3_32, F3_64, F3_1280, F3_640, F3_320, F3_160, F3_80, F3_40, F3_N };
static const struct {
    uint32_t w, h;
    double ms;
} f3_paper[F3_N] = {{8, 8, 120},     {16, 16, 104}, {32, 32, 100}, {64, 64, 101},
                    {1280, 1, 100},  {640, 2, 90},  {320, 4, 95},  {160, 8, 97},
                    {80, 16, 98},    {40, 32, 99}};

/* The paper's shapes (row i has point i), measured and modelled alike:
 * 8x8 20 % slower than 32x32, no square faster; 640x2 the fastest block,
 * 1280x1 11 % slower than it. Counts of a 1280x720 image. */
static void fig3_make(struct fig3_row *r, bool noise)
{
    for (unsigned i = 0; i < F3_N; i++) {
        struct fig3_row *x = &r[i];
        memset(x, 0, sizeof *x);
        x->w = f3_paper[i].w;
        x->h = f3_paper[i].h;
        x->ms = times(f3_paper[i].ms, noise);
        x->modelled_ms = 0.25 * f3_paper[i].ms;
        x->tiles = 1280u * 720u / (x->w * x->h);
        x->rays = 1280u * 720u;
        x->dma_puts = x->tiles;
        x->modelled_setup_share = 0.02;
        x->point = (int)i;
    }
}

static uint64_t f3_bits(unsigned a, unsigned b) /* rows a..b */
{
    uint64_t m = 0;
    for (unsigned i = a; i <= b; i++)
        m |= bit((int)i);
    return m;
}

Test(judge_fig3, paper_like_shapes_hold_every_claim_on_paired_rounds)
{
    struct fig3_row r[F3_N];
    fig3_make(r, true);
    /* apart, 8x8's rounds and 32x32's overlap; paired, 8x8 is 1.2x every round */
    struct estimate e8 = paired_estimate(r[F3_8].ms.v, ROUNDS),
                    e32 = paired_estimate(r[F3_32].ms.v, ROUNDS);
    cr_assert_lt(e8.lo, e32.hi);
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    cr_assert_eq(n, 6u);
    TIMED(pick(c, n, 0, "measured: 8x8 tiles"), REPORT_HOLDS);
    TIMED(pick(c, n, 1, "measured: 640x2 is the best"), REPORT_HOLDS);
    TIMED(pick(c, n, 2, "measured: single lines"), REPORT_HOLDS);
    EXACT(pick(c, n, 3, "modelled: 8x8 tiles"), REPORT_HOLDS);
    EXACT(pick(c, n, 4, "modelled: 640x2 is the best"), REPORT_HOLDS);
    EXACT(pick(c, n, 5, "modelled: single lines"), REPORT_HOLDS);
    SAYS(&c[0], "t(8x8)/t(32x32) 1.200");
    SAYS(&c[1], "640x2 90.0 ms; fastest block 640x2 90.0 ms");
    SAYS(&c[2], "1280x1 100.0 ms, 640x2 90.0 ms: ratio 1.111");
    SAYS(&c[3], "8x8 30.0 ms, 32x32 25.0 ms");
    for (unsigned i = 0; i < n; i++)
        NO_MECHANISM(&c[i]);
}

Test(judge_fig3, a_square_faster_than_32x32_holds_only_partly)
{
    struct fig3_row r[F3_N];
    fig3_make(r, true);
    r[F3_64].ms = noisy(90); /* 64x64 10 % faster than 32x32 */
    r[F3_64].modelled_ms = 0.25 * 90;
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    const struct report_claim *x = pick(c, n, 0, "measured: 8x8 tiles");
    TIMED(x, REPORT_PARTLY);
    EXPLAINS(x, "8x8 renders 14400 tiles to 32x32's 900");
    x = pick(c, n, 3, "modelled: 8x8 tiles");
    EXACT(x, REPORT_PARTLY);
    EXPLAINS(x, "2.0 % of the modelled 8x8 time");
}

Test(judge_fig3, 8x8_as_fast_as_32x32_does_not_hold_and_counts_the_tiles)
{
    struct fig3_row r[F3_N];
    fig3_make(r, true);
    r[F3_8].ms = noisy(100.5);
    r[F3_8].modelled_ms = 25.0;
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    const struct report_claim *x = pick(c, n, 0, "measured: 8x8 tiles");
    TIMED(x, REPORT_NOT);
    SAYS(x, "t(8x8)/t(32x32) 1.005");
    EXPLAINS(x, "13500 tile-counter fetches");
    x = pick(c, n, 3, "modelled: 8x8 tiles");
    EXACT(x, REPORT_NOT);
    EXPLAINS(x, "14400 tiles");
}

Test(judge_fig3, 8x8_ratio_straddling_3pct_is_inconclusive)
{
    struct fig3_row r[F3_N];
    fig3_make(r, false);
    r[F3_8].ms = around(101, 103.5, 106); /* t(8x8)/t(32x32) in [1.01, 1.06] */
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    const struct report_claim *x = pick(c, n, 0, "measured: 8x8 tiles");
    INCONCLUSIVE(x, f3_bits(F3_8, F3_64)); /* every square */
    cr_assert_float_eq(x->threshold, 1 + JUDGE_MARGIN, 1e-12);
    cr_assert_eq(x->mechanism[0], '\0');
    EXACT(pick(c, n, 3, "modelled: 8x8 tiles"), REPORT_HOLDS);
}

Test(judge_fig3, a_square_straddling_3pct_faster_is_inconclusive)
{
    struct fig3_row r[F3_N];
    fig3_make(r, false);
    r[F3_16].ms = around(95, 97, 99); /* t(16x16)/t(32x32) in [0.95, 0.99] around 1/1.03 */
    struct report_claim c[ROOM];
    const struct report_claim *x = pick(c, judge_fig3(r, F3_N, c), 0, "measured: 8x8 tiles");
    INCONCLUSIVE(x, f3_bits(F3_8, F3_64));
    cr_assert_float_eq(x->threshold, 1 / (1 + JUDGE_MARGIN), 1e-12);
}

Test(judge_fig3, a_block_faster_than_640x2_but_not_40x32_holds_partly)
{
    struct fig3_row r[F3_N];
    fig3_make(r, true);
    r[F3_320].ms = noisy(80);
    r[F3_320].modelled_ms = 20.0;
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    const struct report_claim *x = pick(c, n, 1, "measured: 640x2 is the best");
    TIMED(x, REPORT_PARTLY);
    SAYS(x, "fastest block 320x4 80.0 ms");
    EXPLAINS(x, "320x4 renders as many pixels in 11.1 % less time");
    x = pick(c, n, 4, "modelled: 640x2 is the best");
    EXACT(x, REPORT_PARTLY);
    EXPLAINS(x, "320x4");
}

Test(judge_fig3, 640x2_slower_than_40x32_does_not_hold)
{
    struct fig3_row r[F3_N];
    fig3_make(r, true);
    r[F3_320].ms = noisy(80);
    r[F3_40].ms = noisy(85);
    r[F3_40].modelled_ms = 0.25 * 85;
    r[F3_320].modelled_ms = 0.25 * 80;
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    const struct report_claim *x = pick(c, n, 1, "measured: 640x2 is the best");
    TIMED(x, REPORT_NOT);
    EXPLAINS(x, "320x4");
    EXACT(pick(c, n, 4, "modelled: 640x2 is the best"), REPORT_NOT);
}

Test(judge_fig3, 640x2_straddling_3pct_slower_than_a_block_is_inconclusive)
{
    struct fig3_row r[F3_N];
    fig3_make(r, false);
    r[F3_320].ms = consts(92);
    r[F3_640].ms = around(91, 95, 99); /* /92: [0.989, 1.076] around 1.03 */
    struct report_claim c[ROOM];
    const struct report_claim *x =
        pick(c, judge_fig3(r, F3_N, c), 1, "measured: 640x2 is the best");
    INCONCLUSIVE(x, f3_bits(F3_1280, F3_40)); /* every 1280-pixel block */
}

Test(judge_fig3, single_lines_as_fast_as_640x2_do_not_hold)
{
    struct fig3_row r[F3_N];
    fig3_make(r, true);
    r[F3_1280].ms = noisy(90);
    r[F3_1280].modelled_ms = 0.25 * 90;
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    const struct report_claim *x = pick(c, n, 2, "measured: single lines");
    TIMED(x, REPORT_NOT);
    SAYS(x, "ratio 1.000");
    EXPLAINS(x, "921600 rays");
    EXACT(pick(c, n, 5, "modelled: single lines"), REPORT_NOT);
}

Test(judge_fig3, single_lines_straddling_3pct_slower_are_inconclusive)
{
    struct fig3_row r[F3_N];
    fig3_make(r, false);
    r[F3_1280].ms = around(90.5, 93, 95); /* /90: [1.006, 1.056] */
    struct report_claim c[ROOM];
    unsigned n = judge_fig3(r, F3_N, c);
    INCONCLUSIVE(pick(c, n, 2, "measured: single lines"), bit(F3_1280) | bit(F3_640));
    EXACT(pick(c, n, 5, "modelled: single lines"), REPORT_HOLDS);
}

Test(judge_fig3, shapes_not_in_the_sweep_are_unmeasured)
{
    struct fig3_row r[F3_N];
    fig3_make(r, true);
    struct report_claim c[ROOM];
    /* only the squares 16..64: no 8x8, no 640x2, no 1280x1 */
    unsigned n = judge_fig3(r + F3_16, 3, c);
    cr_assert_eq(n, 6u, "every claim is reported, measured or not");
    for (unsigned i = 0; i < n; i++)
        VERDICT(&c[i], REPORT_UNMEASURED);
    /* 640x2 without 1280x1 */
    r[F3_1280].w = 1;
    r[F3_1280].h = 1280;
    n = judge_fig3(r, F3_N, c);
    VERDICT(pick(c, n, 2, "measured: single lines"), REPORT_UNMEASURED);
    VERDICT(pick(c, n, 5, "modelled: single lines"), REPORT_UNMEASURED);
    TIMED(pick(c, n, 1, "measured: 640x2 is the best"), REPORT_HOLDS);
}

/* ---- Fig. 5 ---- */

/* spherebox 50 % secondary, eye 40 %, forest 95 % primary; BIH packets of
 * secondary rays keep 80 % of their lanes in eye, 40 % in spherebox. */
static void fig5_make(struct fig5_scene s[3])
{
    memset(s, 0, 3 * sizeof *s);
    s[0].scene = "spherebox";
    s[1].scene = "eye";
    s[2].scene = "forest";
    s[0].rays[0] = 500;
    for (unsigned d = 1; d <= 4; d++)
        s[0].rays[d] = 125;
    s[1].rays[0] = 600;
    s[1].rays[1] = 300;
    s[1].rays[2] = 100;
    s[2].rays[0] = 950;
    s[2].rays[1] = 50;
    for (unsigned i = 0; i < 3; i++)
        s[i].lanes_active[0] = s[i].lanes_total[0] = 1000;
    s[0].lanes_active[1] = 40;
    s[0].lanes_total[1] = 100;
    s[1].lanes_active[1] = 70;
    s[1].lanes_active[2] = 10;
    s[1].lanes_total[1] = 90;
    s[1].lanes_total[2] = 10;
}

Test(judge_fig5, paper_like_counts_hold_every_claim_exactly)
{
    struct fig5_scene s[3];
    fig5_make(s);
    struct report_claim c[ROOM];
    unsigned n = judge_fig5(s, c);
    cr_assert_eq(n, 4u);
    EXACT(pick(c, n, 0, "FairyForest"), REPORT_HOLDS);
    EXACT(pick(c, n, 1, "eye: many secondary"), REPORT_HOLDS);
    EXACT(pick(c, n, 2, "spherebox: many secondary"), REPORT_HOLDS);
    EXACT(pick(c, n, 3, "bundled"), REPORT_HOLDS);
    SAYS(&c[0], "95.0 % primary");
    SAYS(&c[1], "40.0 % secondary");
    SAYS(&c[2], "50.0 % secondary");
    SAYS(&c[3], "eye 80.0 %, spherebox 40.0 %");
}

Test(judge_fig5, exactly_90pct_primary_holds_exactly)
{
    struct fig5_scene s[3];
    fig5_make(s);
    s[2].rays[0] = 900;
    s[2].rays[1] = 100;
    struct report_claim c[ROOM];
    EXACT(pick(c, judge_fig5(s, c), 0, "FairyForest"), REPORT_HOLDS);
}

Test(judge_fig5, weaker_shares_hold_partly)
{
    struct fig5_scene s[3];
    fig5_make(s);
    s[2].rays[0] = 800; /* forest 80 % primary */
    s[2].rays[1] = 200;
    s[1].rays[0] = 800; /* eye 20 % secondary */
    s[1].rays[1] = 150;
    s[1].rays[2] = 50;
    s[0].rays[0] = 800; /* spherebox 20 % secondary */
    s[0].rays[1] = 200;
    for (unsigned d = 2; d <= 4; d++)
        s[0].rays[d] = 0;
    s[1].lanes_active[1] = 38; /* eye 42 % against spherebox's 40 %: more, not 1.1x */
    s[1].lanes_active[2] = 4;
    struct report_claim c[ROOM];
    unsigned n = judge_fig5(s, c);
    EXACT(pick(c, n, 0, "FairyForest"), REPORT_PARTLY);
    EXACT(pick(c, n, 1, "eye: many secondary"), REPORT_PARTLY);
    EXACT(pick(c, n, 2, "spherebox: many secondary"), REPORT_PARTLY);
    EXACT(pick(c, n, 3, "bundled"), REPORT_PARTLY);
    SAYS(&c[0], "80.0 %");
    SAYS(&c[3], "eye 42.0 %");
}

Test(judge_fig5, shares_far_off_do_not_hold)
{
    struct fig5_scene s[3];
    fig5_make(s);
    s[2].rays[0] = 600; /* forest 60 % primary */
    s[2].rays[1] = 400;
    s[1].rays[0] = 880; /* eye 12 % secondary: below 15 % */
    s[1].rays[1] = 120;
    s[1].rays[2] = 0;
    s[0].rays[0] = 950; /* spherebox 5 % */
    s[0].rays[1] = 50;
    for (unsigned d = 2; d <= 4; d++)
        s[0].rays[d] = 0;
    s[1].lanes_active[1] = 20; /* eye 30 % against 40 % */
    s[1].lanes_active[2] = 10;
    struct report_claim c[ROOM];
    unsigned n = judge_fig5(s, c);
    for (unsigned i = 0; i < n; i++)
        EXACT(&c[i], REPORT_NOT);
    SAYS(&c[2], "5.0 % secondary");
}

Test(judge_fig5, no_secondary_packets_leave_the_coherence_claim_unmeasured)
{
    struct fig5_scene s[3];
    fig5_make(s);
    s[1].lanes_total[1] = s[1].lanes_total[2] = 0;
    s[1].lanes_active[1] = s[1].lanes_active[2] = 0;
    struct report_claim c[ROOM];
    unsigned n = judge_fig5(s, c);
    VERDICT(pick(c, n, 3, "bundled"), REPORT_UNMEASURED);
    EXACT(pick(c, n, 1, "eye: many secondary"), REPORT_HOLDS);
}

Test(judge_fig5, a_scene_that_traced_no_rays_is_unmeasured_not_judged)
{
    /* eye and forest did not render (no rays counted): "eye: many
     * secondary rays" must not come out as holding 100 % secondary */
    struct fig5_scene s[3];
    fig5_make(s);
    memset(s[1].rays, 0, sizeof s[1].rays);
    memset(s[2].rays, 0, sizeof s[2].rays);
    struct report_claim c[ROOM];
    unsigned n = judge_fig5(s, c);
    VERDICT(pick(c, n, 0, "FairyForest"), REPORT_UNMEASURED);
    VERDICT(pick(c, n, 1, "eye: many secondary"), REPORT_UNMEASURED);
    EXACT(pick(c, n, 2, "spherebox: many secondary"), REPORT_HOLDS);
}

/* ---- Fig. 6 ---- */

enum { SB, EYE, FOREST };
enum { GRID, HGRID, BIH };
static const char *const scenes3[3] = {"spherebox", "eye", "forest"};
#define F6(s, t) (3 * (s) + (t))
#define F6_N 12
static const double f6_build[3][3] = {{10, 12, 20}, {5, 6, 10}, {50, 60, 300}};
static const double f6_render[3][3] = {{100, 100, 130}, {100, 101, 105}, {300, 200, 100}};

/* The paper's Fig. 6: grids build faster everywhere, BIH 6x slower on
 * forest; grids beat BIH on spherebox, all equal on eye, BIH 2x faster
 * than the hierarchical grid on forest, which beats the grid 1.5x. Row
 * i = F6(scene, tracer) has render point i and build point F6_B + i; rows
 * 9..11 are Embree's, impossibly fast: no rule may read them. Modelled =
 * 0.1 x the render. */
#define F6_B 16
static void fig6_make(struct fig6_row *r, bool noise)
{
    for (unsigned i = 0; i < F6_N; i++) {
        struct fig6_row *x = &r[i];
        memset(x, 0, sizeof *x);
        unsigned s = i < 9 ? i / 3 : i - 9, t = i % 3;
        x->scene = scenes3[s];
        x->rays = 1000000;
        x->build_bytes = 12000000;
        x->scene_index = s;
        x->point = (int)i;
        x->build_point = F6_B + (int)i;
        if (i >= 9) {
            x->tracer = "embree";
            x->tracer_index = 3;
            x->build = consts(0.5);
            x->render = consts(1.0);
            x->tti = consts(1.5);
            x->modelled_ms = NAN;
            continue;
        }
        x->tracer_index = t;
        x->tracer = tracers3[t];
        x->build = times(f6_build[s][t], noise);
        x->render = times(f6_render[s][t], noise);
        x->modelled_ms = 0.1 * f6_render[s][t];
        x->tti = times(f6_build[s][t] + f6_render[s][t], noise);
        x->build_detail = t == BIH ? "bih: 9 levels" : "grid: 2.1 cells a triangle";
        x->build_phases = t == BIH ? "sort 4 ms, split 6 ms" : "bin 3 ms, insert 7 ms";
        if (t == BIH) {
            x->node_visits = 30000000;
            x->leaf_visits = 4000000;
        } else {
            x->cells_stepped = 20000000;
            x->packet_tests = 5000000;
        }
    }
}

/* Render points of scene s's tracers; F6_BUILDS: their build points. */
static uint64_t f6_bits(unsigned s, const int *tr, unsigned nt)
{
    uint64_t m = 0;
    for (unsigned i = 0; i < nt; i++)
        m |= bit(F6(s, tr[i]));
    return m;
}
#define F6_BUILDS(bits) ((bits) << F6_B)
#define F6_BITS(s, ...) f6_bits(s, (const int[]){__VA_ARGS__}, sizeof((int[]){__VA_ARGS__}) / sizeof(int))

static const char *const f6_words[14] = {
    "build: both grids",
    "build, forest",
    "measured render, spherebox",
    "measured render, eye: all three",
    "measured render, eye: the hierarchy",
    "measured render, forest: a clear",
    "measured render, forest: the hierarchical",
    "modelled render, spherebox",
    "modelled render, eye: all three",
    "modelled render, eye: the hierarchy",
    "modelled render, forest: a clear",
    "modelled render, forest: the hierarchical",
    "time to image, forest",
    "time to image, spherebox and eye",
};

static unsigned fig6_judge(const struct fig6_row *r, struct report_claim *c)
{
    unsigned n = judge_fig6(r, F6_N, c);
    cr_assert_eq(n, 14u, "judge_fig6 emits 14 claims on a full table");
    for (unsigned i = 0; i < n; i++)
        pick(c, n, i, f6_words[i]);
    return n;
}

Test(judge_fig6, paper_like_table_holds_every_claim_on_paired_rounds)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    struct report_claim c[ROOM];
    unsigned n = fig6_judge(r, c);
    for (unsigned i = 0; i < n; i++) {
        if (i >= 7 && i <= 11)
            EXACT(&c[i], REPORT_HOLDS);
        else
            TIMED(&c[i], REPORT_HOLDS);
        NO_MECHANISM(&c[i]);
    }
    SAYS(&c[0], "forest: grid 50, hgrid 60, bih 300 ms");
    SAYS(&c[1], "6.00x [6.00, 6.00]");
    SAYS(&c[2], "grid 100.0, hgrid 100.0, bih 130.0 ms");
    SAYS(&c[5], "bih 100.0 ms, faster grid (hgrid) 200.0 ms");
    SAYS(&c[7], "grid 10.0, hgrid 10.0, bih 13.0 ms");
    SAYS(&c[12], "grid 350.0, bih 400.0 ms");
    SAYS(&c[13], "the same order on both");
    /* builds read build points, renders render points, tti both */
    uint64_t all9 = F6_BITS(SB, GRID, HGRID, BIH) | F6_BITS(EYE, GRID, HGRID, BIH) |
                    F6_BITS(FOREST, GRID, HGRID, BIH);
    cr_assert_eq(c[0].points, F6_BUILDS(all9));
    cr_assert_eq(c[1].points, F6_BUILDS(F6_BITS(FOREST, GRID, BIH)));
    cr_assert_eq(c[2].points, F6_BITS(SB, GRID, HGRID, BIH));
    cr_assert_eq(c[12].points, F6_BITS(FOREST, GRID, BIH) | F6_BUILDS(F6_BITS(FOREST, GRID, BIH)));
}

Test(judge_fig6, grid_building_slower_than_bih_on_forest_holds_partly_and_names_the_builds)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(FOREST, GRID)].build = noisy(400);
    struct report_claim c[ROOM];
    unsigned n = fig6_judge(r, c);
    TIMED(&c[0], REPORT_PARTLY);
    EXPLAINS(&c[0], "bin 3 ms, insert 7 ms"); /* the grid's build phases */
    EXPLAINS(&c[0], "sort 4 ms, split 6 ms"); /* against BIH's */
    TIMED(&c[1], REPORT_NOT);
    SAYS(&c[1], "0.75x");
    EXPLAINS(&c[1], "400 ms for grid: 2.1 cells a triangle");
    (void)n;
}

Test(judge_fig6, bih_building_faster_everywhere_does_not_hold)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    for (unsigned s = 0; s < 3; s++)
        r[F6(s, BIH)].build = noisy(0.5 * f6_build[s][GRID]);
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[0], REPORT_NOT);
    EXPLAINS(&c[0], "spherebox build phases");
    EXPLAINS(&c[0], "per cell");
}

Test(judge_fig6, builds_straddling_equal_are_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(FOREST, BIH)].build = around(45, 62, 80); /* / grid 50: [0.9, 1.6] */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[0], F6_BUILDS(F6_BITS(SB, GRID, HGRID, BIH) | F6_BITS(EYE, GRID, HGRID, BIH) |
                                  F6_BITS(FOREST, GRID, HGRID, BIH)));
    cr_assert_eq(c[0].threshold, 1.0);
}

Test(judge_fig6, forest_build_ratio_of_1_6x_holds_partly)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(FOREST, BIH)].build = noisy(80);
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[1], REPORT_PARTLY);
    SAYS(&c[1], "1.60x [1.60, 1.60]");
    EXPLAINS(&c[1], "50 ms for grid: 2.1 cells a triangle");
    EXPLAINS(&c[1], "80 ms");
    cr_assert_eq(c[1].threshold, 1.0, "shown: the partial test that held");
}

Test(judge_fig6, forest_build_ratio_straddling_2x_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(FOREST, BIH)].build = around(90, 110, 130); /* / 50: [1.8, 2.6] */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[1], F6_BUILDS(F6_BITS(FOREST, GRID, BIH)));
    cr_assert_eq(c[1].threshold, FIG6_FOREST_BUILD);
    SAYS(&c[1], "2.20x [1.80, 2.60]");
    cr_assert_eq(c[1].mechanism[0], '\0');
}

Test(judge_fig6, spherebox_bih_as_fast_as_hgrid_holds_partly_with_its_work_per_ray)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(SB, HGRID)].render = noisy(130);
    r[F6(SB, HGRID)].modelled_ms = 13;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[2], REPORT_PARTLY);
    EXPLAINS(&c[2], "grid: 20.0 cells stepped, 5.0 packet tests a ray");
    EXPLAINS(&c[2], "bih: 30.0 node visits, 4.0 leaf visits a ray");
    EXACT(&c[7], REPORT_PARTLY);
}

Test(judge_fig6, spherebox_bih_faster_than_both_grids_does_not_hold)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(SB, BIH)].render = noisy(90);
    r[F6(SB, BIH)].modelled_ms = 9;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[2], REPORT_NOT);
    EXPLAINS(&c[2], "node visits");
    EXACT(&c[7], REPORT_NOT);
}

Test(judge_fig6, spherebox_bih_straddling_3pct_slower_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(SB, BIH)].render = around(100, 103, 106); /* / 100: [1.0, 1.06] */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[2], F6_BITS(SB, GRID, HGRID, BIH));
    EXACT(&c[7], REPORT_HOLDS); /* modelled: exact, whatever the rounds */
}

Test(judge_fig6, eye_bih_1_4x_faster_holds_partly_naming_the_slowest)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(EYE, BIH)].render = noisy(70); /* grid / bih 1.43: within 0.67..1.5 */
    r[F6(EYE, BIH)].modelled_ms = 7;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[3], REPORT_PARTLY);
    EXPLAINS(&c[3], "slowest hgrid: 20.0 cells stepped");
    EXPLAINS(&c[3], "against bih");
    EXACT(&c[8], REPORT_PARTLY);
}

Test(judge_fig6, eye_bih_2x_faster_does_not_hold)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(EYE, BIH)].render = noisy(50);
    r[F6(EYE, BIH)].modelled_ms = 5;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[3], REPORT_NOT);
    EXPLAINS(&c[3], "slowest");
    EXACT(&c[8], REPORT_NOT);
}

Test(judge_fig6, eye_pair_straddling_1_25x_apart_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(EYE, BIH)].render = around(80, 83, 86); /* hgrid / bih: [1.174, 1.263] */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[3], F6_BITS(EYE, GRID, HGRID, BIH));
    cr_assert_eq(c[3].threshold, FIG6_EYE_APART);
}

Test(judge_fig6, eye_hgrid_paying_off_does_not_hold)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(EYE, HGRID)].render = noisy(80); /* grid / hgrid 1.25 */
    r[F6(EYE, HGRID)].modelled_ms = 8;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[4], REPORT_NOT);
    SAYS(&c[4], "grid 100.0, hgrid 80.0 ms");
    EXPLAINS(&c[4], "grid: 20.0 cells stepped");
    EXACT(&c[9], REPORT_NOT);
}

Test(judge_fig6, eye_hgrid_straddling_3pct_faster_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(EYE, HGRID)].render = around(95, 97.5, 100); /* grid / hgrid: [1.0, 1.053] */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[4], F6_BITS(EYE, GRID, HGRID));
    EXACT(&c[9], REPORT_HOLDS);
}

Test(judge_fig6, forest_bih_only_11pct_faster_holds_partly)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(FOREST, BIH)].render = noisy(180);
    r[F6(FOREST, BIH)].modelled_ms = 18;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[5], REPORT_PARTLY);
    EXPLAINS(&c[5], "hgrid: 20.0 cells stepped");
    EXACT(&c[10], REPORT_PARTLY);
}

Test(judge_fig6, forest_bih_slower_than_the_faster_grid_does_not_hold)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(FOREST, BIH)].render = noisy(250);
    r[F6(FOREST, BIH)].modelled_ms = 25;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[5], REPORT_NOT);
    EXPLAINS(&c[5], "bih: 30.0 node visits");
    EXACT(&c[10], REPORT_NOT);
}

Test(judge_fig6, forest_bih_advantage_straddling_1_25x_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(FOREST, BIH)].render = around(150, 160, 170); /* hgrid 200 / bih: [1.176, 1.333] */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[5], F6_BITS(FOREST, GRID, HGRID, BIH));
    cr_assert_eq(c[5].threshold, FIG6_FOREST_CLEAR);
    EXACT(&c[10], REPORT_HOLDS);
}

Test(judge_fig6, forest_hgrid_no_faster_than_the_grid_does_not_hold)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(FOREST, HGRID)].render = noisy(300);
    r[F6(FOREST, HGRID)].modelled_ms = 30;
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[6], REPORT_NOT);
    SAYS(&c[6], "grid 300.0, hgrid 300.0 ms");
    EXPLAINS(&c[6], "hgrid: 20.0 cells stepped");
    EXACT(&c[11], REPORT_NOT);
}

Test(judge_fig6, forest_hgrid_straddling_3pct_faster_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(FOREST, HGRID)].render = around(285, 291, 297); /* grid 300 / hgrid: [1.010, 1.053] */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[6], F6_BITS(FOREST, GRID, HGRID));
    EXACT(&c[11], REPORT_HOLDS);
}

Test(judge_fig6, modelled_renders_are_decided_exactly_when_every_round_straddles)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    for (unsigned i = 0; i < 9; i++) /* every render +-10 %, each slowed in rounds of its own */
        r[i].render = rotated(about(f6_render[i / 3][i % 3], 0.10), i);
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    for (unsigned i = 7; i <= 11; i++)
        EXACT(&c[i], REPORT_HOLDS);
    unsigned noise = 0;
    for (unsigned i = 2; i <= 6; i++)
        noise += c[i].verdict == REPORT_NOISE;
    cr_assert_gt(noise, 0u, "some measured render claim straddles");
}

Test(judge_fig6, forest_tti_with_a_fast_bih_build_does_not_hold_and_says_why)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(FOREST, BIH)].build = noisy(40); /* tti: bih 140, grid 350 */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[12], REPORT_NOT);
    SAYS(&c[12], "grid 350.0, bih 140.0 ms");
    EXPLAINS(&c[12], "BIH builds faster here (40 against 50 ms) and renders faster (100 against 300 ms)");
}

Test(judge_fig6, forest_tti_straddling_equal_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(FOREST, BIH)].render = around(30, 50, 70); /* tti bih 330..370 / grid 350 */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    INCONCLUSIVE(&c[12], F6_BITS(FOREST, GRID, BIH) | F6_BUILDS(F6_BITS(FOREST, GRID, BIH)));
    cr_assert_eq(c[12].threshold, 1.0);
}

Test(judge_fig6, tti_order_flipping_on_spherebox_does_not_hold)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    /* renders: grid faster (bih 1.3x); tti: grid 200, bih 150, bih faster */
    r[F6(SB, GRID)].build = noisy(100);
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[13], REPORT_NOT);
    SAYS(&c[13], "flips");
}

Test(judge_fig6, tti_order_both_ways_bih_faster_holds)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    /* spherebox: bih faster both by render and by tti */
    r[F6(SB, BIH)].render = noisy(60);
    r[F6(SB, BIH)].build = noisy(5);
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    TIMED(&c[13], REPORT_HOLDS);
    TIMED(&c[2], REPORT_NOT);
}

Test(judge_fig6, tti_order_with_a_render_straddling_equal_is_inconclusive)
{
    struct fig6_row r[F6_N];
    fig6_make(r, false);
    r[F6(SB, BIH)].render = around(95, 100, 105); /* render order within its interval */
    struct report_claim c[ROOM];
    fig6_judge(r, c);
    const uint64_t tti = F6_BITS(SB, GRID, BIH) | F6_BITS(EYE, GRID, BIH);
    INCONCLUSIVE(&c[13], tti | F6_BUILDS(tti));
    SAYS(&c[13], "within its interval");
}

Test(judge_fig6, a_missing_tracer_leaves_the_build_claim_unmeasured)
{
    struct fig6_row r[F6_N];
    fig6_make(r, true);
    r[F6(EYE, HGRID)].tracer = "hgrid-not-run";
    struct report_claim c[ROOM];
    unsigned n = judge_fig6(r, F6_N, c);
    VERDICT(pick(c, n, 0, "build: both grids"), REPORT_UNMEASURED);
    SAYS(&c[0], "missing");
    for (unsigned i = 0; i < n; i++)
        cr_assert_neq(c[i].verdict, REPORT_HOLDS, "%s: judged on a table missing a row",
                      c[i].claim);
}

/* ---- Fig. 7 ---- */

static void fig7_make(struct fig7_row r[10])
{
    for (unsigned d = 0; d < 10; d++)
        r[d] = (struct fig7_row){.depth = d, .psnr = 20.0 + 5 * d, .rmse = 0.1 / (d + 1),
                                 .max_error = 0.5 / (d + 1), .share_over = 0.01 * (9 - d),
                                 .rays = 1000u * (d + 1)};
    r[2].psnr = 35.0;
    r[3].psnr = 45.0;
}

Test(judge_fig7, depth_3_at_45db_and_depth_2_at_35db_hold)
{
    struct fig7_row r[10];
    fig7_make(r);
    struct report_claim c[ROOM];
    unsigned n = judge_fig7(r, 10, c);
    cr_assert_eq(n, 2u);
    EXACT(pick(c, n, 0, "depths 3 to 9"), REPORT_HOLDS);
    EXACT(pick(c, n, 1, "depths 2 and 9"), REPORT_HOLDS);
    SAYS(&c[0], "45.0 dB");
    SAYS(&c[1], "35.0 dB");
    NO_MECHANISM(&c[0]);
    NO_MECHANISM(&c[1]);
}

Test(judge_fig7, weaker_psnr_holds_partly_and_says_why)
{
    struct fig7_row r[10];
    fig7_make(r);
    r[3].psnr = 35.0;
    r[2].psnr = 27.0;
    struct report_claim c[ROOM];
    unsigned n = judge_fig7(r, 10, c);
    EXACT(pick(c, n, 0, "depths 3 to 9"), REPORT_PARTLY);
    EXACT(pick(c, n, 1, "depths 2 and 9"), REPORT_PARTLY);
    EXPLAINS(&c[0], "RMSE 0.0250");
    EXPLAINS(&c[1], "RMSE 0.0333");
}

Test(judge_fig7, low_psnr_does_not_hold)
{
    struct fig7_row r[10];
    fig7_make(r);
    r[3].psnr = 20.0;
    r[2].psnr = 20.0;
    struct report_claim c[ROOM];
    unsigned n = judge_fig7(r, 10, c);
    EXACT(pick(c, n, 0, "depths 3 to 9"), REPORT_NOT);
    EXACT(pick(c, n, 1, "depths 2 and 9"), REPORT_NOT);
    EXPLAINS(&c[0], "6.00 % of the pixels"); /* share_over of depth 3 */
    EXPLAINS(&c[0], "RMSE 0.0250");
    EXPLAINS(&c[1], "7.00 % of the pixels");
}

Test(judge_fig7, the_thresholds_themselves_are_decided_exactly)
{
    struct fig7_row r[10];
    fig7_make(r);
    r[3].psnr = 40.0;
    r[2].psnr = 25.0;
    struct report_claim c[ROOM];
    unsigned n = judge_fig7(r, 10, c);
    EXACT(pick(c, n, 0, "depths 3 to 9"), REPORT_HOLDS);
    EXACT(pick(c, n, 1, "depths 2 and 9"), REPORT_PARTLY);
}

Test(judge_fig7, depths_not_rendered_are_unmeasured)
{
    struct fig7_row r[10];
    fig7_make(r);
    struct report_claim c[ROOM];
    unsigned n = judge_fig7(r + 4, 6, c); /* depths 4..9 */
    VERDICT(pick(c, n, 0, "depths 3 to 9"), REPORT_UNMEASURED);
    VERDICT(pick(c, n, 1, "depths 2 and 9"), REPORT_UNMEASURED);
}

/* ---- Fig. 8 ---- */

#define F8(t, d) (10 * (t) + (d))
#define F8_N 33
static const double f8_paper[3][10] = {
    {50, 80, 90, 95, 100, 101, 102, 103, 104, 105},         /* grid: t9/t4 1.05 */
    {55, 88, 99, 104.5, 110, 110.5, 111, 112, 113, 114.4},  /* hgrid: 1.04 */
    {40, 70, 85, 95, 100, 110, 120, 130, 140, 150},         /* bih: 1.5, rising */
};

/* The paper's Fig. 8: the grids flat from depth 4 on, BIH rising every
 * step and (t9/t0) 1.79x the grid's growth. Row F8(tracer, depth) has
 * that point; rows 30..32 are Embree's (ignored). Modelled = 0.2 x ms. */
static void fig8_make(struct fig8_row *r, bool noise)
{
    for (unsigned i = 0; i < F8_N; i++) {
        struct fig8_row *x = &r[i];
        memset(x, 0, sizeof *x);
        x->point = (int)i;
        if (i >= 30) {
            x->tracer = "embree";
            x->depth = 4 + 5 * (i - 30) / 2;
            x->ms = consts(1.0);
            x->modelled_ms = NAN;
            x->lane_share = NAN;
            continue;
        }
        unsigned t = i / 10, d = i % 10;
        x->tracer = tracers3[t];
        x->depth = d;
        x->ms = times(f8_paper[t][d], noise);
        x->modelled_ms = 0.2 * f8_paper[t][d];
        x->rays = 1000u * (10 + d * d);
        x->lane_share = t == BIH ? 0.9 - 0.05 * d : (double)NAN;
    }
}

/* Tracer t at depth d takes ms (measured, with or without the shared
 * slowdown, and modelled alike). */
static void fig8_set(struct fig8_row *r, unsigned t, unsigned d, double ms, bool noise)
{
    r[F8(t, d)].ms = times(ms, noise);
    r[F8(t, d)].modelled_ms = 0.2 * ms;
}

static unsigned fig8_judge(const struct fig8_row *r, struct report_claim *c)
{
    unsigned n = judge_fig8(r, F8_N, c);
    cr_assert_eq(n, 6u, "judge_fig8 emits 6 claims");
    static const char *const words[6] = {
        "measured: the grids' render time is stable", "measured: BIH's time rises",
        "measured: the depth costs BIH more",          "modelled: the grids' render time is stable",
        "modelled: BIH's time rises",                  "modelled: the depth costs BIH more"};
    for (unsigned i = 0; i < n; i++)
        pick(c, n, i, words[i]);
    return n;
}

static uint64_t f8_bits(unsigned t, unsigned d0, unsigned d1)
{
    uint64_t m = 0;
    for (unsigned d = d0; d <= d1; d++)
        m |= bit(F8(t, d));
    return m;
}

Test(judge_fig8, paper_like_depths_hold_every_claim_on_paired_rounds)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    for (unsigned i = 0; i < 3; i++) {
        TIMED(&c[i], REPORT_HOLDS);
        EXACT(&c[i + 3], REPORT_HOLDS);
        NO_MECHANISM(&c[i]);
    }
    SAYS(&c[0], "grid 1.050, hgrid 1.040");
    SAYS(&c[1], "bih t(9)/t(4) 1.500");
    SAYS(&c[1], "minus grid's: 0.450");
    SAYS(&c[1], "5 of the 5 steps");
    SAYS(&c[2], "1.786");
    cr_assert_eq(c[0].points, bit(F8(GRID, 4)) | bit(F8(GRID, 9)) | bit(F8(HGRID, 4)) |
                                  bit(F8(HGRID, 9)));
}

Test(judge_fig8, hgrid_rising_30pct_holds_partly_and_counts_the_rays)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    fig8_set(r, HGRID, 9, 143, true); /* 1.3 x 110 */
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[0], REPORT_PARTLY);
    SAYS(&c[0], "hgrid 1.300");
    EXPLAINS(&c[0], "3.50x as many rays"); /* (10 + 81) / (10 + 16) */
    EXACT(&c[3], REPORT_PARTLY);
}

Test(judge_fig8, both_grids_rising_30pct_do_not_hold)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    fig8_set(r, HGRID, 9, 143, true);
    fig8_set(r, GRID, 9, 130, true);
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[0], REPORT_NOT);
    EXPLAINS(&c[0], "rays past depth 4");
    EXACT(&c[3], REPORT_NOT);
}

Test(judge_fig8, grid_straddling_15pct_growth_is_inconclusive)
{
    struct fig8_row r[F8_N];
    fig8_make(r, false);
    r[F8(GRID, 9)].ms = around(110, 115, 120); /* / 100: [1.10, 1.20] */
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    INCONCLUSIVE(&c[0], bit(F8(GRID, 4)) | bit(F8(GRID, 9)) | bit(F8(HGRID, 4)) |
                            bit(F8(HGRID, 9)));
    cr_assert_float_eq(c[0].threshold, FIG8_STABLE, 1e-12);
    EXACT(&c[3], REPORT_HOLDS);
}

Test(judge_fig8, bih_rising_every_step_but_not_steeper_holds_partly)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    const double flatter[6] = {100, 101, 102, 104, 105, 107}; /* t9/t4 1.07: 0.02 over the grid */
    for (unsigned d = 4; d <= 9; d++)
        fig8_set(r, BIH, d, flatter[d - 4], true);
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[1], REPORT_PARTLY);
    SAYS(&c[1], "1.070");
    SAYS(&c[1], "0.020");
    SAYS(&c[1], "5 of the 5 steps");
    EXPLAINS(&c[1], "70 % of their lanes busy up to depth 4 and 45 % up to depth 9");
    EXACT(&c[4], REPORT_PARTLY);
}

Test(judge_fig8, bih_flat_but_steeper_than_falling_grids_holds_partly)
{
    /* both grids fall 10 % from depth 4 to 9, BIH stays flat: it does not
     * rise, yet grows by 0.1 more than the worse grid */
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    fig8_set(r, GRID, 9, 90, true);
    fig8_set(r, HGRID, 9, 99, true);
    for (unsigned d = 5; d <= 9; d++)
        fig8_set(r, BIH, d, 100, true);
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[1], REPORT_PARTLY);
    SAYS(&c[1], "bih t(9)/t(4) 1.000");
    SAYS(&c[1], "0.100");
    EXACT(&c[4], REPORT_PARTLY);
    TIMED(&c[0], REPORT_HOLDS); /* falling is stable enough */
}

Test(judge_fig8, bih_falling_with_depth_does_not_hold)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    for (unsigned d = 4; d <= 9; d++)
        fig8_set(r, BIH, d, 104.0 - d, true);
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[1], REPORT_NOT);
    SAYS(&c[1], "0.950");
    SAYS(&c[1], "0 of the 5 steps");
    EXPLAINS(&c[1], "lanes");
    EXACT(&c[4], REPORT_NOT);
}

Test(judge_fig8, bih_steepness_straddling_0_05_is_inconclusive)
{
    struct fig8_row r[F8_N];
    fig8_make(r, false);
    const double rising[5] = {100, 102, 104, 106, 107};
    for (unsigned d = 4; d <= 8; d++)
        fig8_set(r, BIH, d, rising[d - 4], false);
    r[F8(BIH, 9)].ms = around(108, 110, 112); /* t9/t4 - 1.05: [0.03, 0.07] */
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    INCONCLUSIVE(&c[1], f8_bits(BIH, 4, 9) | bit(F8(GRID, 4)) | bit(F8(GRID, 9)));
    cr_assert_float_eq(c[1].threshold, FIG8_STEEPER, 1e-12);
    SAYS(&c[1], "5 of the 5 steps");
}

Test(judge_fig8, bih_rise_straddling_3pct_is_inconclusive)
{
    /* t9/t4 in [1.01, 1.05] around 1.03, and surely not steeper than the
     * grid's 1.05: "partly" then hangs on the rise alone */
    struct fig8_row r[F8_N];
    fig8_make(r, false);
    const double flat[5] = {100, 100.5, 101, 101.5, 102};
    for (unsigned d = 4; d <= 8; d++)
        fig8_set(r, BIH, d, flat[d - 4], false);
    r[F8(BIH, 9)].ms = around(101, 103, 105);
    r[F8(BIH, 9)].modelled_ms = 0.2 * 102;
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    INCONCLUSIVE(&c[1], f8_bits(BIH, 4, 9) | bit(F8(GRID, 4)) | bit(F8(GRID, 9)));
    cr_assert_float_eq(c[1].threshold, 1 + JUDGE_MARGIN, 1e-12, "shown: the undecided rise");
    EXACT(&c[4], REPORT_NOT); /* modelled t9/t4 1.02: neither rises nor steeper, exactly */
}

Test(judge_fig8, bih_steps_are_counted_by_their_medians_not_tested)
{
    /* one step falls, one is within its interval: the claim reads t9/t4 */
    struct fig8_row r[F8_N];
    fig8_make(r, false);
    fig8_set(r, BIH, 5, 95, false);
    r[F8(BIH, 8)].ms = around(125, 131, 137);
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[1], REPORT_HOLDS);
    SAYS(&c[1], "4 of the 5 steps");
}

Test(judge_fig8, bih_growth_only_5pct_over_the_grid_holds_partly)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    fig8_set(r, BIH, 9, 88, true); /* (88 / 40) / (105 / 50) = 1.048 */
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[2], REPORT_PARTLY);
    SAYS(&c[2], "1.048");
    EXACT(&c[5], REPORT_PARTLY);
}

Test(judge_fig8, bih_growing_less_than_the_grid_does_not_hold)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    fig8_set(r, BIH, 9, 60, true); /* 1.5 / 2.1 */
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    TIMED(&c[2], REPORT_NOT);
    SAYS(&c[2], "0.714");
    EXACT(&c[5], REPORT_NOT);
}

Test(judge_fig8, bih_growth_straddling_1_1x_is_inconclusive)
{
    struct fig8_row r[F8_N];
    fig8_make(r, false);
    r[F8(BIH, 9)].ms = around(88, 92, 96); /* (t / 40) / 2.1: [1.048, 1.143] */
    struct report_claim c[ROOM];
    fig8_judge(r, c);
    INCONCLUSIVE(&c[2], bit(F8(GRID, 0)) | bit(F8(GRID, 9)) | bit(F8(BIH, 0)) | bit(F8(BIH, 9)));
    cr_assert_float_eq(c[2].threshold, FIG8_MORE, 1e-12);
    EXACT(&c[5], REPORT_HOLDS);
}

Test(judge_fig8, a_missing_depth_leaves_the_claims_unmeasured)
{
    struct fig8_row r[F8_N];
    fig8_make(r, true);
    r[F8(HGRID, 9)].depth = 99; /* hgrid at depth 9 not rendered */
    struct report_claim c[ROOM];
    unsigned n = judge_fig8(r, F8_N, c);
    cr_assert_eq(n, 6u, "the claims are reported as not measured, not dropped");
    for (unsigned i = 0; i < n; i++)
        VERDICT(&c[i], REPORT_UNMEASURED);
}

/* ---- Table 1 ---- */

/* ns a load: DMA sync 100, async 60, atomic sync 45, async 20, cache hot
 * 30, cold 90: atomic sync 0.45 of DMA sync, atomic async the cheapest,
 * the cold cache 3x the hot. */
static const double t1_ns[T1_METHODS] = {100, 60, 45, 20, 30, 90};

static void table1_make(struct table1_load_row r[T1_METHODS], bool noise)
{
    static const char *const names[T1_METHODS] = {"DMA sync",    "DMA async",      "atomic sync",
                                                  "atomic async", "software cache, hot",
                                                  "software cache, cold"};
    static const double paper[T1_METHODS] = {986, 609, 470, 269, 315, 315};
    for (unsigned i = 0; i < T1_METHODS; i++)
        r[i] = (struct table1_load_row){.method = names[i], .paper_cycles = paper[i],
                                   .modelled_cycles = paper[i], .ns = times(t1_ns[i], noise)};
}

static unsigned table1_judge(const struct table1_load_row *r, struct report_claim *c)
{
    unsigned n = judge_table1(r, c);
    cr_assert_eq(n, 3u);
    pick(c, n, 0, "synchronous atomic load");
    pick(c, n, 1, "asynchronous atomic load is the cheapest");
    pick(c, n, 2, "software cache");
    return n;
}

Test(judge_table1, paper_like_loads_hold_every_claim_on_paired_repeats)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    struct report_claim c[ROOM];
    table1_judge(r, c);
    for (unsigned i = 0; i < 3; i++) {
        TIMED(&c[i], REPORT_HOLDS);
        NO_MECHANISM(&c[i]);
        cr_assert_eq(c[i].points, (uint64_t)0, "Table 1 has no figure points");
    }
    SAYS(&c[0], "0.45 [0.45, 0.45]");
    SAYS(&c[1], "atomic async / cheapest other: 0.44; / atomic sync 0.44");
    SAYS(&c[2], "3.00 [3.00, 3.00]");
}

Test(judge_table1, atomic_sync_at_0_8_of_dma_holds_partly_and_says_why)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    r[T1_ATOMIC_SYNC].ns = noisy(80);
    struct report_claim c[ROOM];
    table1_judge(r, c);
    TIMED(&c[0], REPORT_PARTLY);
    EXPLAINS(&c[0], "(100 and 80 ns a load)");
    EXPLAINS(&c[0], "986 against 470 cycles");
}

Test(judge_table1, atomic_sync_as_slow_as_dma_does_not_hold)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    r[T1_ATOMIC_SYNC].ns = noisy(100);
    struct report_claim c[ROOM];
    table1_judge(r, c);
    TIMED(&c[0], REPORT_NOT);
    SAYS(&c[0], "1.00");
    EXPLAINS(&c[0], "MFC queue");
}

Test(judge_table1, atomic_sync_ratio_straddling_0_67_is_inconclusive)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, false);
    r[T1_ATOMIC_SYNC].ns = around(60, 67, 74); /* / 100: [0.60, 0.74] */
    struct report_claim c[ROOM];
    table1_judge(r, c);
    INCONCLUSIVE(&c[0], 0); /* no points: repeats are Table 1's own */
    cr_assert_eq(c[0].threshold, 0.67);
    SAYS(&c[0], "0.67 [0.60, 0.74]");
}

Test(judge_table1, atomic_async_not_cheapest_but_beating_atomic_sync_holds_partly)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    r[T1_ATOMIC_SYNC].ns = noisy(90);
    r[T1_DMA_ASYNC].ns = noisy(30);
    r[T1_ATOMIC_ASYNC].ns = noisy(50); /* 50 / 30 = 1.67; 50 / 90 = 0.56 */
    struct report_claim c[ROOM];
    table1_judge(r, c);
    TIMED(&c[1], REPORT_PARTLY);
    SAYS(&c[1], "cheapest other: 1.67; / atomic sync 0.56");
}

Test(judge_table1, atomic_async_dearer_than_dma_async_does_not_hold)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    r[T1_DMA_ASYNC].ns = noisy(40);
    r[T1_ATOMIC_ASYNC].ns = noisy(56); /* 56 / 40 = 1.4; 56 / 45 = 1.24 */
    struct report_claim c[ROOM];
    table1_judge(r, c);
    TIMED(&c[1], REPORT_NOT);
    SAYS(&c[1], "1.40");
}

Test(judge_table1, atomic_async_straddling_1_1x_the_cheapest_is_inconclusive)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, false);
    r[T1_ATOMIC_ASYNC].ns = around(42, 47, 52); /* / atomic sync 45: [0.93, 1.16] */
    struct report_claim c[ROOM];
    table1_judge(r, c);
    INCONCLUSIVE(&c[1], 0);
    cr_assert_eq(c[1].threshold, 1.1);
}

Test(judge_table1, cold_cache_1_2x_the_hot_holds_partly)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    r[T1_CACHE_COLD].ns = noisy(36);
    struct report_claim c[ROOM];
    table1_judge(r, c);
    TIMED(&c[2], REPORT_PARTLY);
    SAYS(&c[2], "1.20");
}

Test(judge_table1, cold_cache_faster_than_hot_does_not_hold)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    r[T1_CACHE_COLD].ns = noisy(27);
    struct report_claim c[ROOM];
    table1_judge(r, c);
    TIMED(&c[2], REPORT_NOT);
    SAYS(&c[2], "0.90");
}

Test(judge_table1, cold_cache_straddling_1_5x_is_inconclusive)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, false);
    r[T1_CACHE_COLD].ns = around(40, 45, 50); /* / 30: [1.33, 1.67] */
    struct report_claim c[ROOM];
    table1_judge(r, c);
    INCONCLUSIVE(&c[2], 0);
    cr_assert_eq(c[2].threshold, 1.5);
}

Test(judge_table1, loads_not_measured_are_unmeasured_not_inconclusive)
{
    struct table1_load_row r[T1_METHODS];
    table1_make(r, true);
    for (unsigned i = 0; i < T1_METHODS; i++)
        r[i].ns.n = 0;
    struct report_claim c[ROOM];
    table1_judge(r, c);
    for (unsigned i = 0; i < 3; i++) {
        VERDICT(&c[i], REPORT_UNMEASURED);
        cr_assert(!c[i].undecided, "%s: no rounds to add", c[i].claim);
    }
}

/* ---- Ablations ---- */

static const char *const switches[3] = {"no-microcache", "no-unroll", "no-direct-secondary"};
enum { MC, UN, DS };
/* gain_pct[switch][scene]: the paper's (micro-cache ~20 % on coherent
 * scenes, nothing lost on spherebox; unrolling ~10 %; direct secondary 1-7 %). */
static const double ab_paper[3][3] = {{0, 20, 15}, {8, 10, 12}, {3, 5, 2}};
#define AB(sw, s) (3 * (sw) + (s))
#define AB_N 18

/* Grid rows AB(switch, scene) (points 2i, 2i + 1), gains +-0.5 %; rows
 * 9..17 are the hierarchical grid's, losing 50 % everywhere: the paper's
 * claims read the uniform grid only. */
static void ablations_make(struct ablation_row *r)
{
    for (unsigned i = 0; i < AB_N; i++) {
        struct ablation_row *x = &r[i];
        memset(x, 0, sizeof *x);
        unsigned sw = (i % 9) / 3, s = i % 3;
        double g = i < 9 ? ab_paper[sw][s] : -50;
        x->scene = scenes3[s];
        x->tracer = i < 9 ? "grid" : "hgrid";
        x->option = switches[sw];
        x->on = consts(100);
        x->off = consts(100 + g);
        x->gain_pct = around(g - 0.5, g, g + 0.5);
        x->modelled_gain_pct = g;
        x->counter = sw == MC ? "micro-cache hits" : sw == UN ? "packet tests" : "direct tests";
        x->counter_on = sw == MC ? 5000 : 777;
        x->rays = 10000;
        x->counter_off = sw == MC ? 0 : sw == UN ? 777 : 0;
        x->point_on = (int)(2 * i);
        x->point_off = (int)(2 * i + 1);
    }
}

static void ab_set(struct ablation_row *r, unsigned sw, unsigned s, double lo, double med,
                   double hi)
{
    r[AB(sw, s)].gain_pct = around(lo, med, hi);
    r[AB(sw, s)].modelled_gain_pct = med;
}

static uint64_t ab_bits(unsigned sw)
{
    uint64_t m = 0;
    for (unsigned s = 0; s < 3; s++)
        m |= bit(2 * AB(sw, s)) | bit(2 * AB(sw, s) + 1);
    return m;
}

static unsigned ablations_judge(const struct ablation_row *r, struct report_claim *c)
{
    unsigned n = judge_ablations(r, AB_N, c);
    cr_assert_eq(n, 6u, "judge_ablations emits 6 claims");
    static const char *const words[6] = {
        "measured: the micro-cache", "measured: unrolling", "measured: direct intersection",
        "modelled: the micro-cache", "modelled: unrolling", "modelled: direct intersection"};
    for (unsigned i = 0; i < n; i++)
        pick(c, n, i, words[i]);
    return n;
}

Test(judge_ablations, paper_like_gains_of_the_uniform_grid_hold_every_claim)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    for (unsigned i = 0; i < 3; i++) {
        TIMED(&c[i], REPORT_HOLDS);
        EXACT(&c[i + 3], REPORT_HOLDS);
        NO_MECHANISM(&c[i]);
    }
    SAYS(&c[0], "spherebox +0.0, eye +20.0, forest +15.0 %");
    SAYS(&c[1], "spherebox +8.0, eye +10.0, forest +12.0 %");
    SAYS(&c[2], "spherebox +3.0, eye +5.0, forest +2.0 %");
    for (unsigned i = 0; i < 3; i++)
        cr_assert_eq(c[i].points, ab_bits(i), "%s: reads its switch's on and off points",
                     c[i].claim);
}

Test(judge_ablations, micro_cache_gaining_5pct_holds_partly_and_counts_the_hits)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, MC, 1, 4, 5, 6);
    ab_set(r, MC, 2, 0.5, 1, 1.5); /* eye alone reaches 3 % */
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[0], REPORT_PARTLY);
    /* the coherent scene that gained less (forest), against spherebox */
    EXPLAINS(&c[0], "forest: micro-cache hits 5000 with it, 0 without");
    EXPLAINS(&c[0], "spherebox: micro-cache hits");
    EXPLAINS(&c[0], "270-470 cycles");
    EXACT(&c[3], REPORT_PARTLY);
}

Test(judge_ablations, micro_cache_losing_10pct_on_spherebox_does_not_hold)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, MC, 0, -11, -10, -9);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[0], REPORT_NOT);
    SAYS(&c[0], "spherebox -10.0");
    EXPLAINS(&c[0], "spherebox: micro-cache hits");
    EXACT(&c[3], REPORT_NOT);
}

Test(judge_ablations, micro_cache_gain_straddling_10pct_is_inconclusive)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, MC, 1, 8, 11, 14);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    INCONCLUSIVE(&c[0], ab_bits(MC));
    cr_assert_eq(c[0].threshold, 10.0);
    EXACT(&c[3], REPORT_HOLDS);
}

Test(judge_ablations, micro_cache_loss_straddling_3pct_on_spherebox_is_inconclusive)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, MC, 0, -5, -2, 1);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    INCONCLUSIVE(&c[0], ab_bits(MC));
    cr_assert_eq(c[0].threshold, -3.0);
}

Test(judge_ablations, unrolling_gaining_2pct_holds_partly_and_says_no_count_changes)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, UN, 0, 1.8, 2, 2.2);
    ab_set(r, UN, 1, 2.8, 3, 3.2);
    ab_set(r, UN, 2, 1.8, 2, 2.2);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[1], REPORT_PARTLY);
    EXPLAINS(&c[1], "packet tests: 777 both ways on eye");
    EXACT(&c[4], REPORT_PARTLY);
    EXPLAINS(&c[4], "by construction");
}

Test(judge_ablations, unrolling_gaining_nothing_does_not_hold)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, UN, 0, 0.6, 0.8, 1.0); /* the median [0.8, 1.2]: under 1.5 % */
    ab_set(r, UN, 1, 0.8, 1, 1.2);
    ab_set(r, UN, 2, 1.0, 1.2, 1.4);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[1], REPORT_NOT);
    EXPLAINS(&c[1], "loop overhead");
    EXACT(&c[4], REPORT_NOT);
}

Test(judge_ablations, unrolling_judges_the_median_scene_not_an_outlier)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, UN, 2, -31, -30, -29); /* forest loses 30 %: the median is spherebox's 8 % */
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[1], REPORT_HOLDS);
    cr_assert_float_eq(c[1].est.median, 8.0, 1e-12, "the median of 8, 10, -30");
}

Test(judge_ablations, unrolling_median_straddling_5pct_is_inconclusive)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, UN, 0, 2, 4, 6);
    ab_set(r, UN, 1, 3, 5, 7);
    ab_set(r, UN, 2, 4, 6, 8);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    INCONCLUSIVE(&c[1], ab_bits(UN));
    cr_assert_eq(c[1].threshold, 5.0);
    EXACT(&c[4], REPORT_HOLDS);
}

Test(judge_ablations, direct_secondary_gaining_under_1pct_holds_partly_with_its_count)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, DS, 0, 0.7, 0.8, 0.9);
    ab_set(r, DS, 1, 0.5, 0.6, 0.7);
    ab_set(r, DS, 2, 0.6, 0.7, 0.8);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[2], REPORT_PARTLY);
    EXPLAINS(&c[2], "spherebox: direct tests 777 with it, 0 without");
    EXACT(&c[5], REPORT_PARTLY);
}

Test(judge_ablations, direct_secondary_gaining_20pct_is_more_than_claimed)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, DS, 1, 19, 20, 21);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[2], REPORT_PARTLY);
    EXACT(&c[5], REPORT_PARTLY);
}

Test(judge_ablations, direct_secondary_gaining_nothing_does_not_hold)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, DS, 0, -0.1, 0, 0.1);
    ab_set(r, DS, 1, -0.6, -0.5, -0.4);
    ab_set(r, DS, 2, 0.1, 0.2, 0.3);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    TIMED(&c[2], REPORT_NOT);
    EXACT(&c[5], REPORT_NOT);
}

Test(judge_ablations, direct_secondary_best_straddling_1pct_is_inconclusive)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, DS, 0, 0.6, 1.0, 1.4);
    ab_set(r, DS, 1, 0.4, 0.8, 1.2);
    ab_set(r, DS, 2, 0.2, 0.5, 0.8);
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    INCONCLUSIVE(&c[2], ab_bits(DS));
    cr_assert_eq(c[2].threshold, 1.0);
    EXACT(&c[5], REPORT_HOLDS); /* modelled: best gain 1.0 %, worst 0.5 %, exactly */
}

/* forest's secondary rays are under 2 % of its rays: its gain, noise about
 * zero, is left out of "the worst scene loses nothing". */
Test(judge_ablations, a_scene_where_direct_intersection_acts_on_few_rays_is_left_out_of_the_worst)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    ab_set(r, DS, 2, -1.5, -0.3, 1.2); /* straddles -1 */
    struct report_claim c[ROOM];
    ablations_judge(r, c);
    INCONCLUSIVE(&c[2], ab_bits(DS));
    r[AB(DS, 2)].counter_on = 200; /* 2 % of forest's 10000 rays */
    ablations_judge(r, c);
    TIMED(&c[2], REPORT_HOLDS);
    SAYS(&c[2], "it resolves few rays on: forest 2.0 %");
    cr_assert(strstr(c[2].rule, "resolves under 5 % of the rays counts for the worst"),
              "the rule names its share: \"%s\"", c[2].rule);
    EXACT(&c[5], REPORT_HOLDS);
    /* a clear loss there still counts */
    ab_set(r, DS, 2, -9, -8, -7);
    ablations_judge(r, c);
    TIMED(&c[2], REPORT_PARTLY);
    /* two such scenes are both named */
    ab_set(r, DS, 2, -1.5, -0.3, 1.2);
    r[AB(DS, 1)].counter_on = 300;
    ablations_judge(r, c);
    TIMED(&c[2], REPORT_HOLDS);
    SAYS(&c[2], "it resolves few rays on: eye 3.0 %, forest 2.0 %");
}

Test(judge_ablations, a_missing_switch_leaves_the_claims_unmeasured)
{
    struct ablation_row r[AB_N];
    ablations_make(r);
    r[AB(UN, 2)].option = "no-unroll-not-run";
    struct report_claim c[ROOM];
    unsigned n = judge_ablations(r, AB_N, c);
    cr_assert_eq(n, 6u, "the claims are reported as not measured, not dropped");
    VERDICT(&c[1], REPORT_UNMEASURED);
    VERDICT(&c[4], REPORT_UNMEASURED);
}

/* ---- Accuracy ---- */

enum { ACC_D9, ACC_EVERY, ACC_FIXED, ACC_WATER };
static const char *const acc_variants[4] = {"depth", "every ray", "fixed offset", "watertight"};
#define ACC(s, v) (1 + 4 * (s) + (v))
#define ACC_N 13

/* Row 0: spherebox at depth 4, 36 dB. Rows ACC(scene, variant) at depth
 * 9: the defaults 35 dB (below ACC_INVISIBLE_DB: their losses count),
 * every ray +0.2 dB, 1.2x the rays and 1.1x the time, a fixed offset
 * -1 dB, watertight 1.05x the time. Row i has point i. */
static void accuracy_make(struct accuracy_row *r, bool noise)
{
    static const double psnr[4] = {35, 35.2, 34, 35}, ms[4] = {100, 110, 100, 105};
    r[0] = (struct accuracy_row){.scene = "spherebox", .variant = "depth", .depth = 4,
                                 .psnr = 36, .ms = times(60, noise), .rays = 500, .point = 0};
    for (unsigned s = 0; s < 3; s++)
        for (unsigned v = 0; v < 4; v++)
            r[ACC(s, v)] = (struct accuracy_row){.scene = scenes3[s], .variant = acc_variants[v],
                                                 .depth = 9, .psnr = psnr[v],
                                                 .ms = times(ms[v], noise),
                                                 .rays = v == ACC_EVERY ? 1200 : 1000,
                                                 .point = ACC(s, v)};
}

/* The points of the default and variant v on every scene. */
static uint64_t acc_bits(unsigned v)
{
    uint64_t m = 0;
    for (unsigned s = 0; s < 3; s++)
        m |= bit(ACC(s, ACC_D9)) | bit(ACC(s, v));
    return m;
}

static unsigned accuracy_judge(const struct accuracy_row *r, unsigned nr, struct report_claim *c)
{
    unsigned n = judge_accuracy(r, nr, c);
    cr_assert_eq(n, 9u, "judge_accuracy emits 9 claims");
    pick(c, n, 0, "past depth 4");
    pick(c, n, 1, "cut-off loses nothing visible");
    pick(c, n, 2, "scaled offset");
    pick(c, n, 3, "what the cut-off saves");
    pick(c, n, 4, "watertight");
    pick(c, n, 5, "hgrid: the watertight");
    pick(c, n, 6, "hgrid: the scaled offset");
    pick(c, n, 7, "bih: the watertight");
    pick(c, n, 8, "bih: the scaled offset");
    return n;
}

/* hgrid and bih at depth 9 on every scene (defaults 35 dB, 100 ms):
 * hgrid's watertight test 1.05x and its fixed offset -1 dB hold; bih's
 * watertight 1.30x and a fixed offset 3 dB better than its scaled one do
 * not. */
Test(judge_accuracy, hgrid_and_bih_methods_are_judged_against_their_own_defaults)
{
    struct accuracy_row r[ACC_N + 18];
    accuracy_make(r, false);
    static const char *const v[6] = {"hgrid", "hgrid watertight", "hgrid fixed offset",
                                     "bih", "bih watertight", "bih fixed offset"};
    static const double psnr[6] = {35, 35, 34, 35, 35, 38}, ms[6] = {100, 105, 100,
                                                                      100, 130, 100};
    unsigned n = ACC_N;
    for (unsigned sc = 0; sc < 3; sc++)
        for (unsigned k = 0; k < 6; k++, n++)
            r[n] = (struct accuracy_row){.scene = scenes3[sc], .variant = v[k], .depth = 9,
                                         .psnr = psnr[k], .ms = times(ms[k], false),
                                         .rays = 1000, .point = (int)n};
    struct report_claim c[ROOM];
    accuracy_judge(r, n, c);
    TIMED(&c[5], REPORT_HOLDS);
    EXACT(&c[6], REPORT_HOLDS);
    TIMED(&c[7], REPORT_NOT);
    EXACT(&c[8], REPORT_NOT);
    SAYS(&c[5], "t(hgrid watertight) / t(hgrid) at depth 9: spherebox 1.05x");
    SAYS(&c[7], "t(bih watertight) / t(bih) at depth 9: spherebox 1.30x");
}

Test(judge_accuracy, paper_like_images_and_times_hold_every_claim)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, true);
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    for (unsigned i = 0; i < 3; i++)
        EXACT(&c[i], REPORT_HOLDS);
    TIMED(&c[3], REPORT_HOLDS);
    TIMED(&c[4], REPORT_HOLDS);
    SAYS(&c[0], "depth 4: 36.0 dB");
    SAYS(&c[1], "spherebox 35.0 dB (+0.20), eye 35.0 dB (+0.20), forest 35.0 dB (+0.20)");
    SAYS(&c[2], "spherebox 35.0 dB (-1.00)");
    SAYS(&c[3], "spherebox 1.10x [1.10, 1.10]");
    SAYS(&c[4], "forest 1.05x [1.05, 1.05]");
    cr_assert_eq(c[3].points, acc_bits(ACC_EVERY));
    cr_assert_eq(c[4].points, acc_bits(ACC_WATER));
}

Test(judge_accuracy, weaker_images_and_times_hold_partly)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, true);
    r[0].psnr = 32;
    r[ACC(EYE, ACC_EVERY)].psnr = 36.5;  /* +1.5 dB */
    r[ACC(FOREST, ACC_FIXED)].psnr = 36; /* +1.0 dB */
    r[ACC(SB, ACC_EVERY)].ms = noisy(102); /* saves only 2 % */
    r[ACC(EYE, ACC_WATER)].ms = noisy(120);
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    for (unsigned i = 0; i < 3; i++)
        EXACT(&c[i], REPORT_PARTLY);
    TIMED(&c[3], REPORT_PARTLY);
    TIMED(&c[4], REPORT_PARTLY);
    SAYS(&c[1], "eye 35.0 dB (+1.50)");
    SAYS(&c[2], "forest 35.0 dB (+1.00)");
    SAYS(&c[3], "spherebox 1.02x");
    SAYS(&c[4], "eye 1.20x");
}

Test(judge_accuracy, images_and_times_far_off_do_not_hold)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, true);
    r[0].psnr = 25;
    r[ACC(SB, ACC_EVERY)].psnr = 40;  /* +5 dB */
    r[ACC(EYE, ACC_FIXED)].psnr = 45; /* +10 dB */
    r[ACC(FOREST, ACC_EVERY)].ms = noisy(95);
    r[ACC(SB, ACC_WATER)].ms = noisy(140);
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    for (unsigned i = 0; i < 3; i++)
        EXACT(&c[i], REPORT_NOT);
    TIMED(&c[3], REPORT_NOT);
    TIMED(&c[4], REPORT_NOT);
    SAYS(&c[1], "spherebox 35.0 dB (+5.00)");
    SAYS(&c[2], "eye 35.0 dB (+10.00)");
    SAYS(&c[3], "forest 0.95x");
    SAYS(&c[4], "spherebox 1.40x");
}

Test(judge_accuracy, the_worst_scene_decides)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, true);
    r[ACC(FOREST, ACC_EVERY)].psnr = 35.6; /* 0.6 dB: just over 0.5 */
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    EXACT(&c[1], REPORT_PARTLY);
    EXACT(&c[2], REPORT_HOLDS);
}

Test(judge_accuracy, a_scene_already_invisibly_close_is_left_out)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, true);
    r[ACC(FOREST, ACC_D9)].psnr = ACC_INVISIBLE_DB + 5;
    r[ACC(FOREST, ACC_EVERY)].psnr = ACC_INVISIBLE_DB + 15; /* gains 10 dB, none of it visible */
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    EXACT(&c[1], REPORT_HOLDS);
    SAYS(&c[1], "forest 45.0 dB (+10.00)");
    /* but the same gain below the line is a loss */
    r[ACC(FOREST, ACC_D9)].psnr = ACC_INVISIBLE_DB - 5;
    r[ACC(FOREST, ACC_EVERY)].psnr = ACC_INVISIBLE_DB + 5;
    accuracy_judge(r, ACC_N, c);
    EXACT(&c[1], REPORT_NOT);
}

Test(judge_accuracy, cut_off_saving_straddling_3pct_is_inconclusive)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, false);
    r[ACC(EYE, ACC_EVERY)].ms = around(101, 103.5, 106); /* / 100: [1.01, 1.06] */
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    INCONCLUSIVE(&c[3], acc_bits(ACC_EVERY));
    cr_assert_eq(c[3].threshold, ACC_CUTOFF_SAVES);
    EXACT(&c[1], REPORT_HOLDS); /* the images' claim is exact whatever the rounds */
}

Test(judge_accuracy, cut_off_saving_straddling_equal_is_inconclusive)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, false);
    r[ACC(EYE, ACC_EVERY)].ms = around(96, 99, 102); /* surely < 1.03, around 1 */
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    INCONCLUSIVE(&c[3], acc_bits(ACC_EVERY));
    cr_assert_eq(c[3].threshold, 1.0, "shown: the partial level, undecided");
}

/* forest traces no ray more without the cut-off: it cuts nothing there,
 * so forest's time ratio, noise about 1, does not decide the saving. */
Test(judge_accuracy, a_scene_where_the_cut_off_cuts_nothing_is_left_out_of_its_saving)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, false);
    r[ACC(FOREST, ACC_EVERY)].ms = around(90, 99, 104);
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    INCONCLUSIVE(&c[3], acc_bits(ACC_EVERY));
    r[ACC(FOREST, ACC_EVERY)].rays = 1005; /* under ACC_MORE_RAYS times the defaults' */
    accuracy_judge(r, ACC_N, c);
    TIMED(&c[3], REPORT_HOLDS);
    SAYS(&c[3], "forest left out (+0.5 % rays: 0.99x)");
    cr_assert_eq(c[3].points, acc_bits(ACC_EVERY) & ~(bit(ACC(FOREST, ACC_D9)) |
                                                       bit(ACC(FOREST, ACC_EVERY))),
                 "a scene left out gets no rounds for this claim");
    /* a cut-off that cuts nothing anywhere saves nothing */
    for (unsigned s = 0; s < 3; s++)
        r[ACC(s, ACC_EVERY)].rays = 1000;
    accuracy_judge(r, ACC_N, c);
    EXACT(&c[3], REPORT_NOT);
}

Test(judge_accuracy, watertight_cost_straddling_10pct_is_inconclusive)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, false);
    r[ACC(FOREST, ACC_WATER)].ms = around(105, 110, 115);
    struct report_claim c[ROOM];
    accuracy_judge(r, ACC_N, c);
    INCONCLUSIVE(&c[4], acc_bits(ACC_WATER));
    cr_assert_float_eq(c[4].threshold, ACC_WATERTIGHT_COST, 1e-12);
}

Test(judge_accuracy, renders_not_made_are_unmeasured)
{
    struct accuracy_row r[ACC_N];
    accuracy_make(r, true);
    struct report_claim c[ROOM];
    /* without spherebox's depth 4 (row 0) */
    accuracy_judge(r + 1, ACC_N - 1, c);
    VERDICT(&c[0], REPORT_UNMEASURED);
    EXACT(&c[1], REPORT_HOLDS);
    /* one scene's every-ray render missing: both every-ray claims */
    r[ACC(EYE, ACC_EVERY)].variant = "every ray (not run)";
    accuracy_judge(r, ACC_N, c);
    VERDICT(&c[1], REPORT_UNMEASURED);
    VERDICT(&c[3], REPORT_UNMEASURED);
    cr_assert(!c[3].undecided);
    EXACT(&c[2], REPORT_HOLDS);
    TIMED(&c[4], REPORT_HOLDS);
    /* only the default renders */
    struct accuracy_row d[4];
    unsigned nd = 0;
    for (unsigned i = 0; i < ACC_N; i++)
        if (!strcmp(r[i].variant, "depth"))
            d[nd++] = r[i];
    accuracy_judge(d, nd, c);
    EXACT(&c[0], REPORT_HOLDS);
    for (unsigned i = 1; i < 5; i++)
        VERDICT(&c[i], REPORT_UNMEASURED);
}

/* ---- hard cases ---- */

/* A hard-case row: family, point, tracer (index into the five), method,
 * failures of each kind over 1000 rays. */
static struct hardcases_row hc_row(const char *family, double distance, double scale,
                                   unsigned tracer, bool robust, uint64_t f, uint64_t f2)
{
    static const char *const tracers[] = {"grid", "hgrid", "bih", "embree", "embree16"};
    struct hardcases_row r;
    memset(&r, 0, sizeof r);
    r.family = family;
    r.point = "p";
    r.tracer = tracers[tracer];
    r.ours = tracer < 3;
    r.method = robust ? "watertight" : "moller-trumbore";
    r.robust = robust;
    r.distance = distance;
    r.scale = scale;
    r.offset = "";
    r.eps = NAN;
    r.representable = true;
    r.rays = r.rays2 = 1000;
    r.failure = "a";
    r.failure2 = "b";
    r.failures = f;
    r.failures2 = f2;
    r.rate = f / 1000.0;
    r.rate2 = f2 / 1000.0;
    r.worst_chunk_ns_per_ray = r.control_ns_per_ray = r.control_worst_chunk_ns_per_ray = NAN;
    return r;
}

/* Every family, every tracer and method: clean where robust, Moller-Trumbore
 * escapes growing with distance, a scaled offset matching each fixed one
 * and beating one, extreme rays within the time bound. */
static unsigned hc_table(struct hardcases_row *rows)
{
    unsigned n = 0;
    for (unsigned t = 0; t < 5; t++)
        for (int robust = 0; robust < 2; robust++) {
            rows[n++] = hc_row("escape", 0, 1, t, robust, robust ? 0 : 5, robust ? 0 : 1);
            rows[n++] = hc_row("escape", 1e4, 1, t, robust, robust ? 0 : 9, robust ? 0 : 4);
            rows[n++] = hc_row("shared", 0, NAN, t, robust, robust ? 0 : 30, 0);
            struct hardcases_row x = hc_row("extreme", NAN, NAN, t, robust, 0, 0);
            x.worst_chunk_ns_per_ray = 300;
            x.control_worst_chunk_ns_per_ray = 100;
            rows[n++] = x;
            rows[n++] = hc_row("degenerate", NAN, NAN, t, robust, 0, 0);
            for (int o = 0; o < 2; o++) {
                x = hc_row("offset", 100, NAN, t, robust, o ? 40 : 0, 0);
                x.offset = o ? "fixed" : "scaled";
                rows[n++] = x;
            }
        }
    return n;
}

Test(judge_hardcases, clean_counts_and_growing_escapes_hold)
{
    struct hardcases_row rows[128];
    unsigned n = hc_table(rows);
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = judge_hardcases(rows, n, c);
    const char *words[] = {"no ray escapes", "slips through", "grow with distance",
                           "scaled offset", "bounded time", "Moller-Trumbore", "watertight",
                           "degenerate"};
    for (unsigned i = 0; i < 8; i++) {
        const struct report_claim *x = pick(c, nc, i, words[i]);
        VERDICT(x, REPORT_HOLDS);
        cr_assert(!x->timed && !x->undecided, "%s: counts are exact", x->claim);
    }
}

Test(judge_hardcases, one_watertight_escape_or_a_slow_chunk_fails_its_claim)
{
    struct hardcases_row rows[128];
    unsigned n = hc_table(rows);
    for (unsigned i = 0; i < n; i++) {
        struct hardcases_row *r = &rows[i];
        if (!strcmp(r->family, "escape") && r->robust && !strcmp(r->tracer, "hgrid"))
            r->failures = 1; /* one tracer of three: partly */
        if (!strcmp(r->family, "extreme") && !strcmp(r->tracer, "bih"))
            r->worst_chunk_ns_per_ray = 1500; /* 15x: within twice the bound */
        if (!strcmp(r->family, "escape") && !r->robust && r->distance > 0)
            r->rate2 = 0; /* fewer far away: does not grow */
        if (!strcmp(r->family, "offset") && !strcmp(r->offset, "scaled"))
            r->rate2 = 0.5; /* the scaled one leaks: it matches no fixed one */
    }
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = judge_hardcases(rows, n, c);
    VERDICT(pick(c, nc, 0, "no ray escapes"), REPORT_PARTLY);
    cr_assert(strstr(c[0].measured, "failing: hgrid"), "names the tracer: %s", c[0].measured);
    VERDICT(pick(c, nc, 2, "grow with distance"), REPORT_NOT);
    VERDICT(pick(c, nc, 3, "scaled offset"), REPORT_NOT);
    VERDICT(pick(c, nc, 4, "bounded time"), REPORT_PARTLY);
    for (unsigned i = 0; i < n; i++)
        if (!strcmp(rows[i].family, "extreme"))
            rows[i].worst_chunk_ns_per_ray = 2500; /* 25x */
    nc = judge_hardcases(rows, n, c);
    VERDICT(pick(c, nc, 4, "bounded time"), REPORT_NOT);
}

/* hgrid failing first must not hide grid failing later (names are whole
 * names, not substrings): with all three failing the claim does not hold. */
Test(judge_hardcases, every_failing_tracer_is_counted_by_its_whole_name)
{
    struct hardcases_row rows[128];
    unsigned n = hc_table(rows);
    for (unsigned i = 0; i < n; i++) {
        struct hardcases_row *r = &rows[i];
        if (!strcmp(r->family, "shared") && r->robust && r->ours && strcmp(r->tracer, "grid"))
            r->failures = 1;
    }
    rows[n++] = hc_row("shared", 1e4, NAN, 0, true, 1, 0); /* grid fails after hgrid */
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = judge_hardcases(rows, n, c);
    const struct report_claim *x = pick(c, nc, 1, "slips through");
    VERDICT(x, REPORT_NOT);
    SAYS(x, "failing: hgrid, bih, grid");
}

Test(judge_hardcases, unrepresentable_points_are_left_out_and_no_rows_are_unmeasured)
{
    struct hardcases_row rows[128];
    unsigned n = hc_table(rows);
    struct hardcases_row far = hc_row("escape", 1e6, 1e-3, 0, true, 1000, 1000);
    far.representable = false;
    rows[n++] = far;
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = judge_hardcases(rows, n, c);
    VERDICT(pick(c, nc, 0, "no ray escapes"), REPORT_HOLDS);
    nc = judge_hardcases(rows, 0, c);
    for (unsigned i = 0; i < nc; i++)
        VERDICT(&c[i], REPORT_UNMEASURED);
}

/* ---- scaling ---- */

/* A scaling table where every claim holds: 2 scenes x 3 sizes x 5 tracers.
 * Builds are linear (ms = per-triangle cost x triangles), the grid three
 * and a half times faster than BIH and Embree, threads halve each build,
 * the grid's cell limit binds at the largest size, where its render time
 * triples while hgrid's stays. */
static const uint32_t sc_sizes[3] = {50000, 200000, 800000};
static const char *const sc_tracers[5] = {"grid", "hgrid", "bih", "embree", "embree16"};

static unsigned sc_table(struct scaling_row *rows)
{
    static const double us_per_tri[5] = {0.2, 0.3, 0.7, 0.7, 0.7}; /* build, 1 thread */
    unsigned n = 0;
    for (unsigned s = 0; s < 2; s++)
        for (unsigned z = 0; z < 3; z++)
            for (unsigned t = 0; t < 5; t++) {
                struct scaling_row *r = &rows[n++];
                double b = us_per_tri[t] * sc_sizes[z] / 1e3;
                double render = t == 0 && z == 2 ? 30.0 : 10.0;
                *r = (struct scaling_row){.scene = s ? "forest" : "spherebox",
                                          .tracer = sc_tracers[t], .tris = sc_sizes[z],
                                          .scene_index = s, .tracer_index = t, .size_index = z,
                                          .ours = t < 3, .build_threads = 2,
                                          .build1 = noisy(b), .buildn = noisy(b / 2),
                                          .render0 = noisy(render), .render9 = noisy(2 * render),
                                          .bytes = t == 1 ? 120000000u : 100000000u,
                                          .cells = t < 2 ? 4 * sc_sizes[z] : 0,
                                          .nonempty = sc_sizes[z] / 2, .refs = sc_sizes[z],
                                          .cell_limited = t < 2 && z == 2, .tris_per_cell = 2,
                                          .build_detail = "a detail with sub-cell refs",
                                          .point_build1 = -1, .point_buildn = -1,
                                          .point_render0 = -1, .point_render9 = -1};
            }
    return n;
}

static struct scaling_row *sc_row(struct scaling_row *rows, unsigned n, unsigned scene,
                                  const char *tracer, uint32_t tris)
{
    for (unsigned i = 0; i < n; i++)
        if (rows[i].scene_index == scene && !strcmp(rows[i].tracer, tracer) &&
            rows[i].tris == tris)
            return &rows[i];
    cr_assert_fail("no row %u %s %u", scene, tracer, tris);
    return NULL;
}

static const char *const sc_words[8] = {"faster than BIH at every size", "linearly",
                                        "cell limit binds", "grows and hgrid's much less",
                                        "hgrid renders faster", "threads are faster",
                                        "1.5x the grid's bytes", "third of BIH's"};

Test(judge_scaling, linear_builds_a_binding_limit_and_hgrid_recovering_hold)
{
    pool_reset();
    struct scaling_row rows[30];
    unsigned n = sc_table(rows);
    struct report_claim c[ROOM];
    unsigned nc = judge_scaling(rows, n, c);
    cr_assert_eq(nc, 8);
    for (unsigned i = 0; i < 8; i++)
        DECIDED(pick(c, nc, i, sc_words[i]), REPORT_HOLDS);
}

Test(judge_scaling, a_slow_size_a_missing_limit_and_fat_subgrids_fail_their_claims)
{
    pool_reset();
    struct scaling_row rows[30];
    unsigned n = sc_table(rows);
    /* forest at 200 k: the grid builds slower than BIH; its time per triangle
     * triples there (not linear) */
    sc_row(rows, n, 1, "grid", 200000)->build1 = noisy(0.21 * 200000 * 5 / 1e3);
    /* spherebox: the limit never binds */
    for (unsigned z = 0; z < 3; z++)
        sc_row(rows, n, 0, "grid", sc_sizes[z])->cell_limited = false;
    /* hgrid three times the grid's bytes on forest */
    sc_row(rows, n, 1, "hgrid", 800000)->bytes = 300000000u;
    struct report_claim c[ROOM];
    unsigned nc = judge_scaling(rows, n, c);
    DECIDED(pick(c, nc, 0, sc_words[0]), REPORT_PARTLY);
    DECIDED(pick(c, nc, 1, sc_words[1]), REPORT_PARTLY);
    DECIDED(pick(c, nc, 2, sc_words[2]), REPORT_PARTLY);
    /* the limit binds on forest only: judged there, and holds */
    DECIDED(pick(c, nc, 3, sc_words[3]), REPORT_HOLDS);
    cr_assert(!strstr(c[3].measured, "spherebox"), "%s", c[3].measured);
    DECIDED(pick(c, nc, 4, sc_words[4]), REPORT_HOLDS);
    const struct report_claim *mem = pick(c, nc, 6, sc_words[6]);
    DECIDED(mem, REPORT_PARTLY);
    cr_assert(strstr(mem->mechanism, "sub-cell"), "%s", mem->mechanism);
    DECIDED(pick(c, nc, 7, sc_words[7]), REPORT_NOT);
}

Test(judge_scaling, one_size_one_thread_or_no_limit_leaves_claims_unmeasured)
{
    pool_reset();
    struct scaling_row rows[30];
    unsigned n = sc_table(rows);
    /* One size (as the figure judges each size's rounds): only its own claims. */
    struct scaling_row one[10];
    unsigned m = 0;
    for (unsigned i = 0; i < n; i++)
        if (rows[i].tris == 200000) {
            one[m] = rows[i];
            one[m].build_threads = 1;
            m++;
        }
    struct report_claim c[ROOM];
    unsigned nc = judge_scaling(one, m, c);
    DECIDED(pick(c, nc, 0, sc_words[0]), REPORT_HOLDS);
    for (unsigned i = 1; i < 4; i++)
        VERDICT(pick(c, nc, i, sc_words[i]), REPORT_UNMEASURED);
    /* 200 k is under the limit: nothing to recover from */
    VERDICT(pick(c, nc, 4, sc_words[4]), REPORT_UNMEASURED);
    VERDICT(pick(c, nc, 5, sc_words[5]), REPORT_UNMEASURED);
    cr_assert(strstr(c[5].measured, "one build thread"), "%s", c[5].measured);
    nc = judge_scaling(rows, 0, c);
    for (unsigned i = 0; i < nc; i++)
        VERDICT(&c[i], REPORT_UNMEASURED);
}

/* ---- simd ---- */

/* A simd table where every claim holds: 3 scenes x 2 depths x 5 tracers x
 * 3 widths. At depth 0 the BIH's packets gain 1.6x at 16 lanes, the grids
 * 1.15x; Embree's packets 1.5x, its single rays 1.2x; at depth 9 every
 * tracer gains half as much; the grids take 10 ms where Embree takes 6 at
 * the same width (0.6 >= 0.5). Speed-ups are exact per round, as
 * noisy() rows measured in the same rounds give them. */
static const char *const sd_scenes[3] = {"spherebox", "eye", "forest"};
static const unsigned sd_lanes[3] = {4, 8, 16};
static const char *const sd_isas[3] = {"sse4.2", "avx2", "avx512"};

static unsigned sd_table(struct simd_row *rows)
{
    static const double gain0[5][3] = {{1, 1.1, 1.15}, {1, 1.1, 1.15}, {1, 1.4, 1.6},
                                       {1, 1.1, 1.2}, {1, 1.3, 1.5}};
    static const double base[5] = {10, 10, 12, 6, 5};
    unsigned n = 0;
    for (unsigned s = 0; s < 3; s++)
        for (unsigned d = 0; d < 2; d++)
            for (unsigned t = 0; t < 5; t++)
                for (unsigned w = 0; w < 3; w++) {
                    double g = d ? 1 + (gain0[t][w] - 1) / 2 : gain0[t][w];
                    rows[n] = (struct simd_row){
                        .scene = sd_scenes[s], .tracer = sc_tracers[t], .scene_index = s,
                        .tracer_index = t, .depth = d ? 9 : 0, .lanes = sd_lanes[w],
                        .isa = sd_isas[w], .ours = t < 3, .ms = noisy(base[t] / g),
                        .speedup = consts(g), .modelled_ms = t < 3 ? 20.0 : (double)NAN,
                        .simd = "", .point = -1};
                    n++;
                }
    return n;
}

static struct simd_row *sd_row(struct simd_row *rows, unsigned n, const char *scene,
                               const char *tracer, unsigned depth, unsigned lanes)
{
    for (unsigned i = 0; i < n; i++)
        if (!strcmp(rows[i].scene, scene) && !strcmp(rows[i].tracer, tracer) &&
            rows[i].depth == depth && rows[i].lanes == lanes)
            return &rows[i];
    cr_assert_fail("no row %s %s %u %u", scene, tracer, depth, lanes);
    return NULL;
}

/* Sets a row's speed-up and its time from the 4-lane row's. */
static void sd_gain(struct simd_row *rows, unsigned n, const char *scene, const char *tracer,
                    unsigned depth, unsigned lanes, double g)
{
    struct simd_row *r = sd_row(rows, n, scene, tracer, depth, lanes);
    const struct simd_row *four = sd_row(rows, n, scene, tracer, depth, 4);
    r->speedup = consts(g);
    r->ms = noisy(four->ms.v[0] / g);
}

static const char *const sd_words[8] = {
    "our BIH's 16-ray packets", "Embree's 16-wide packets", "primary rays (ours)",
    "primary rays (Embree)",    "streamed grid is within",  "streamed hgrid is within",
    "streamed grid is within",  "streamed hgrid is within"};

Test(judge_simd, packets_gaining_more_and_secondary_rays_less_hold)
{
    pool_reset();
    struct simd_row rows[90];
    unsigned n = sd_table(rows);
    struct report_claim c[ROOM];
    unsigned nc = judge_simd(rows, n, c);
    cr_assert_eq(nc, 8);
    for (unsigned i = 0; i < 8; i++)
        DECIDED(pick(c, nc, i, sd_words[i]), REPORT_HOLDS);
    cr_assert(strstr(c[4].claim, "depth 0") && strstr(c[6].claim, "depth 9"), "%s / %s",
              c[4].claim, c[6].claim);
    cr_assert(strstr(c[0].measured, "at 16 lanes"), "read at the widest: %s", c[0].measured);
}

Test(judge_simd, a_scene_where_packets_gain_less_or_the_grid_falls_behind_holds_partly)
{
    pool_reset();
    struct simd_row rows[90];
    unsigned n = sd_table(rows);
    /* forest: the BIH gains 1.05x at 16 lanes, less than the grids' 1.15x */
    sd_gain(rows, n, "forest", "bih", 0, 16, 1.05);
    /* eye: the grid gains more at depth 9 than at depth 0 */
    sd_gain(rows, n, "eye", "grid", 9, 16, 1.4);
    /* forest: the grid takes 4x Embree's time at every width, depth 0 */
    for (unsigned w = 0; w < 3; w++) {
        struct simd_row *g = sd_row(rows, n, "forest", "grid", 0, sd_lanes[w]);
        const struct simd_row *m = sd_row(rows, n, "forest", "embree", 0, sd_lanes[w]);
        g->ms = noisy(4 * m->ms.v[0]);
    }
    struct report_claim c[ROOM];
    unsigned nc = judge_simd(rows, n, c);
    DECIDED(pick(c, nc, 0, sd_words[0]), REPORT_PARTLY);
    DECIDED(pick(c, nc, 1, sd_words[1]), REPORT_HOLDS);
    DECIDED(pick(c, nc, 2, sd_words[2]), REPORT_PARTLY);
    DECIDED(pick(c, nc, 4, sd_words[4]), REPORT_PARTLY);
    cr_assert(strstr(c[4].measured, "forest 4 lanes (Embree sse4.2): 0.25"), "%s",
              c[4].measured);
    DECIDED(pick(c, nc, 6, sd_words[6]), REPORT_HOLDS);
}

Test(judge_simd, without_wide_builds_our_width_claims_are_unmeasured)
{
    pool_reset();
    struct simd_row rows[90];
    unsigned n = sd_table(rows), m = 0;
    /* A machine without AVX2: ours at 4 lanes only; Embree at all three. */
    struct simd_row kept[90];
    for (unsigned i = 0; i < n; i++)
        if (!rows[i].ours || rows[i].lanes == 4)
            kept[m++] = rows[i];
    struct report_claim c[ROOM];
    unsigned nc = judge_simd(kept, m, c);
    VERDICT(pick(c, nc, 0, sd_words[0]), REPORT_UNMEASURED);
    cr_assert(strstr(c[0].measured, "wide build"), "%s", c[0].measured);
    VERDICT(pick(c, nc, 2, sd_words[2]), REPORT_UNMEASURED);
    DECIDED(pick(c, nc, 1, sd_words[1]), REPORT_HOLDS);
    DECIDED(pick(c, nc, 3, sd_words[3]), REPORT_HOLDS);
    /* Equal width still compares the 4-lane builds with Embree at sse4.2. */
    DECIDED(pick(c, nc, 4, sd_words[4]), REPORT_HOLDS);
    cr_assert(!strstr(c[4].measured, "8 lanes"), "%s", c[4].measured);
}
