/* The verdict rules of rtbench figures: see judge.h. Every rule is the
 * paper's claim turned into tests with thresholds; the thresholds and
 * their reasons are in the rule text each claim prints. */
#include "harness/judge.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- helpers ---- */

/* A test of a rule: its outcome, the estimate it read and its threshold. */
struct test {
    enum tri t;
    struct estimate e;
    double threshold;
};

static struct estimate exact(double x)
{
    return (struct estimate){.n = 1, .median = x, .lo = x, .hi = x, .coverage = 1.0};
}

/* A test that needs no interval (counts, modelled numbers, image errors). */
static struct test exact_test(bool b) { return (struct test){tri_of(b), exact((double)NAN), (double)NAN}; }

static struct test at_least(struct estimate e, double t)
{
    return (struct test){paired_at_least(&e, t), e, t};
}

static struct test at_most(struct estimate e, double t)
{
    return (struct test){paired_at_most(&e, t), e, t};
}

/* How far an estimate's interval is from deciding against its threshold:
 * the smaller, the closer the test came to going the other way. */
static double margin(const struct test *x)
{
    return fmin(fabs(x->e.lo - x->threshold), fabs(x->e.hi - x->threshold));
}

/* a and b; the test that decided (or failed to) stays in *a. */
static struct test and_test(struct test a, struct test b)
{
    enum tri t = tri_and(a.t, b.t);
    struct test keep = a;
    if (b.t == TRI_FALSE && a.t != TRI_FALSE)
        keep = b;
    else if (b.t == TRI_UNDECIDED && a.t == TRI_TRUE)
        keep = b;
    else if (a.t == b.t && margin(&b) < margin(&a))
        keep = b;
    keep.t = t;
    return keep;
}

static struct test or_test(struct test a, struct test b)
{
    enum tri t = tri_or(a.t, b.t);
    struct test keep = a;
    if (b.t == TRI_TRUE && a.t != TRI_TRUE)
        keep = b;
    else if (b.t == TRI_UNDECIDED && a.t == TRI_FALSE)
        keep = b;
    else if (a.t == b.t && margin(&b) < margin(&a))
        keep = b;
    keep.t = t;
    return keep;
}

static struct test not_test(struct test a)
{
    a.t = tri_not(a.t);
    return a;
}

/* A claim's tests over many cases: it holds if all hold, partly if any
 * does; with the timed points the tests read. */
struct tally {
    struct test all, any;
    uint64_t points;
    unsigned seen; /* tests added */
};

static struct tally tally_new(void)
{
    return (struct tally){{TRI_TRUE, exact((double)INFINITY), 1.0},
                          {TRI_FALSE, exact(-(double)INFINITY), 1.0}, 0, 0};
}

static void tally_add(struct tally *t, struct test x)
{
    t->all = and_test(t->all, x);
    t->any = or_test(t->any, x);
    t->seen++;
}

/* A test's interval as an estimate: the median (or max, or min) of a few
 * estimates is bracketed by that of their bounds, as each is monotone. */
static struct estimate est_median3(struct estimate a, struct estimate b, struct estimate c)
{
    double m[3][3] = {{a.median, b.median, c.median}, {a.lo, b.lo, c.lo}, {a.hi, b.hi, c.hi}};
    double out[3];
    for (int k = 0; k < 3; k++) {
        double x = m[k][0], y = m[k][1], z = m[k][2];
        out[k] = fmax(fmin(x, y), fmin(fmax(x, y), z));
    }
    unsigned n = a.n < b.n ? a.n : b.n;
    n = n < c.n ? n : c.n;
    return (struct estimate){n, out[0], out[1], out[2],
                             fmin(a.coverage, fmin(b.coverage, c.coverage))};
}

static struct estimate est_max(struct estimate a, struct estimate b)
{
    return (struct estimate){a.n < b.n ? a.n : b.n, fmax(a.median, b.median), fmax(a.lo, b.lo),
                             fmax(a.hi, b.hi), fmin(a.coverage, b.coverage)};
}

struct estimate judge_ratio(const struct samples *den, const struct samples *num)
{
    unsigned n = den->n < num->n ? den->n : num->n;
    double *r = malloc((n ? n : 1) * sizeof *r);
    if (!r)
        return paired_estimate(NULL, 0);
    struct estimate e = paired_ratio(den->v, num->v, n, r);
    free(r);
    return e;
}

/* t(b) / t(a): per round from the samples, or exact from modelled times
 * (the figures that judge the cost model with the same rules). */
static struct estimate time_ratio(const struct samples *a, double modelled_a,
                                  const struct samples *b, double modelled_b, bool modelled)
{
    return modelled ? exact(modelled_b / modelled_a) : judge_ratio(a, b);
}

/* The estimate of one row's own per-round values. */
static struct estimate est_of(const struct samples *s) { return paired_estimate(s->v, s->n); }

static uint64_t bit(int point) { return point >= 0 && point < 64 ? (uint64_t)1 << point : 0; }

/* A fresh claim: the statement and the rule. */
static struct report_claim *claim(struct report_claim *c, unsigned *n, const char *text,
                                  const char *rule, ...) __attribute__((format(printf, 4, 5)));
static struct report_claim *claim(struct report_claim *c, unsigned *n, const char *text,
                                  const char *rule, ...)
{
    struct report_claim *x = &c[(*n)++];
    memset(x, 0, sizeof *x);
    snprintf(x->claim, sizeof x->claim, "%s", text);
    va_list ap;
    va_start(ap, rule);
    vsnprintf(x->rule, sizeof x->rule, rule, ap);
    va_end(ap);
    return x;
}

static void say(char *out, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void say(char *out, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out, size, fmt, ap);
    va_end(ap);
}

/* Sets a claim's verdict from its tests and, if timed, its estimate. */
static void decide(struct report_claim *x, struct test holds, struct test partly, bool timed,
                   uint64_t points)
{
    report_claim_decide(x, holds.t, partly.t);
    x->timed = timed;
    x->points = points;
    /* The estimate shown: the holding test's, or where that failed, the
     * weaker test's that decided a partial or failed verdict. */
    const struct test *shown = holds.t == TRI_FALSE ? &partly : &holds;
    x->est = shown->e;
    x->threshold = shown->threshold;
    /* An interval of no rounds: nothing was measured, more rounds of nothing
     * decide nothing. */
    if (x->verdict == REPORT_NOISE && timed && !(shown->e.lo == shown->e.lo)) {
        x->verdict = REPORT_UNMEASURED;
        x->undecided = false;
    }
}

/* A claim that could not be measured. */
static void unmeasured(struct report_claim *x, const char *why)
{
    snprintf(x->measured, sizeof x->measured, "%s", why);
    x->verdict = REPORT_UNMEASURED;
}

/* ---- reference images ---- */

unsigned judge_images(const struct images_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    double worst_psnr = (double)INFINITY, worst_share = 0.0;
    const char *where = "";
    for (unsigned i = 0; i < n; i++) {
        if (rows[i].psnr < worst_psnr) {
            worst_psnr = rows[i].psnr;
            where = rows[i].scene;
        }
        worst_share = fmax(worst_share, rows[i].share_over);
    }
    struct report_claim *x = claim(
        c, &k, "every tracer renders the same images (shared shading; only intersections differ)",
        "holds if every image is >= %.0f dB PSNR from Embree's with <= %.0f %% of pixels off by "
        "more than 1/255; partly if all >= %.0f dB",
        IMAGES_PSNR_HOLDS, 100 * IMAGES_SHARE_HOLDS, IMAGES_PSNR_PARTLY);
    if (!n) {
        unmeasured(x, "no images compared");
        return k;
    }
    say(x->measured, sizeof x->measured,
        "worst PSNR %.1f dB (%s), worst share of visibly different pixels %.3f %%", worst_psnr,
        where, 100 * worst_share);
    struct test holds = {tri_of(worst_psnr >= IMAGES_PSNR_HOLDS &&
                                worst_share <= IMAGES_SHARE_HOLDS),
                         exact(worst_psnr), IMAGES_PSNR_HOLDS};
    struct test partly = {tri_of(worst_psnr >= IMAGES_PSNR_PARTLY), exact(worst_psnr),
                          IMAGES_PSNR_PARTLY};
    decide(x, holds, partly, false, 0);
    if (x->verdict != REPORT_HOLDS)
        say(x->mechanism, sizeof x->mechanism,
            "rays that hit a different triangle at a shared edge or graze a surface, and the "
            "secondary rays those spawn: %.3f %% of pixels differ visibly",
            100 * worst_share);
    return k;
}

/* ---- Fig. 2 ---- */

unsigned judge_fig2(const struct fig2_row *rows, unsigned n, unsigned nw, struct report_claim *c)
{
    unsigned k = 0;
    struct report_claim *x = claim(
        c, &k, "measured: the speed-up is nearly linear",
        "efficiency = speed-up / workers at %u workers, a round each; holds if its interval is "
        ">= %.0f %% for all three tracers, partly if for one, or >= %.0f %% for all; not "
        "measured if the workers kept fewer than %.0f %% of their cores busy (other processes "
        "had them)",
        nw, 100 * FIG2_LINEAR, 100 * FIG2_PARTLY, 100 * FIG2_BUSY);
    struct test linear_all = {TRI_TRUE, exact((double)INFINITY), FIG2_LINEAR};
    struct test linear_any = {TRI_FALSE, exact(-(double)INFINITY), FIG2_LINEAR};
    struct test seventy_all = {TRI_TRUE, exact((double)INFINITY), FIG2_PARTLY};
    double least_util = (double)INFINITY;
    uint64_t points = 0;
    char meas[400] = "";
    unsigned tracers = 0;
    for (unsigned i = 0; i < n; i++) {
        const struct fig2_row *r = &rows[i];
        points |= bit(r->point);
        if (!r->measured || r->k != nw)
            continue;
        tracers++;
        double *eff = malloc((r->speedup.n ? r->speedup.n : 1) * sizeof *eff);
        if (!eff)
            continue;
        for (unsigned j = 0; j < r->speedup.n; j++)
            eff[j] = r->speedup.v[j] / nw;
        struct estimate e = paired_estimate(eff, r->speedup.n);
        free(eff);
        linear_all = and_test(linear_all, at_least(e, FIG2_LINEAR));
        linear_any = or_test(linear_any, at_least(e, FIG2_LINEAR));
        seventy_all = and_test(seventy_all, at_least(e, FIG2_PARTLY));
        least_util = fmin(least_util, r->cpu_util);
        size_t m = strlen(meas);
        say(meas + m, sizeof meas - m, "%s%s %.0f %% [%.0f, %.0f]", m ? ", " : "", r->tracer,
            100 * e.median, 100 * e.lo, 100 * e.hi);
    }
    if (nw < 2 || !tracers) {
        unmeasured(x, "this machine has one core: nothing to speed up");
    } else if (least_util < FIG2_BUSY * nw) {
        say(x->measured, sizeof x->measured,
            "efficiency at %u workers: %s; but only %.2f of %u cores were kept busy", nw, meas,
            least_util, nw);
        x->verdict = REPORT_UNMEASURED;
        say(x->mechanism, sizeof x->mechanism,
            "other processes held the cores: the workers kept %.2f of %u busy", least_util, nw);
    } else {
        say(x->measured, sizeof x->measured, "efficiency at %u workers: %s; cores kept busy "
                                             ">= %.2f",
            nw, meas, least_util);
        decide(x, linear_all, or_test(linear_any, seventy_all), true, points);
        if (x->verdict != REPORT_HOLDS && x->verdict != REPORT_NOISE)
            say(x->mechanism, sizeof x->mechanism,
                "the workers kept %.2f of %u cores busy, so none waited for work or for the "
                "tile counter; the modelled Cell, whose SPEs share no cache, scales linearly "
                "(next claim): the loss is the host's shared caches, memory and clock",
                least_util, nw);
    }

    x = claim(c, &k, "modelled: nearly linear from 1 to 6 SPEs",
              "MODELLED efficiency at %d SPEs (one render's per-tile cycles scheduled over "
              "them); holds if >= %.0f %% for all three, partly if for one",
              FIG2_SPES, 100 * FIG2_LINEAR);
    unsigned mlinear = 0, mtracers = 0;
    char mod[320] = "";
    for (unsigned i = 0; i < n; i++) {
        if (rows[i].k != FIG2_SPES || !(rows[i].modelled_ms > 0))
            continue;
        double one = -1;
        for (unsigned j = 0; j < n; j++)
            if (rows[j].k == 1 && strcmp(rows[j].tracer, rows[i].tracer) == 0)
                one = rows[j].modelled_ms;
        if (!(one > 0))
            continue;
        double meff = one / rows[i].modelled_ms / FIG2_SPES;
        mtracers++;
        mlinear += meff >= FIG2_LINEAR;
        size_t m = strlen(mod);
        say(mod + m, sizeof mod - m, "%s%s %.0f %%", m ? ", " : "", rows[i].tracer, 100 * meff);
    }
    if (!mtracers) {
        unmeasured(x, "no tracer was modelled on 1 and 6 SPEs");
    } else {
        say(x->measured, sizeof x->measured, "modelled efficiency at %d SPEs: %s", FIG2_SPES,
            mod);
        decide(x, exact_test(mlinear == mtracers), exact_test(mlinear > 0), false, 0);
    }
    return k;
}

/* ---- Fig. 3 ---- */

static const struct fig3_row *fig3_find(const struct fig3_row *r, unsigned n, uint32_t w,
                                        uint32_t h)
{
    for (unsigned i = 0; i < n; i++)
        if (r[i].w == w && r[i].h == h)
            return &r[i];
    return NULL;
}

/* The ratio t(b) / t(a) of two shapes: per round, or of modelled times. */
static struct estimate fig3_ratio(const struct fig3_row *a, const struct fig3_row *b,
                                  bool modelled)
{
    return time_ratio(&a->ms, a->modelled_ms, &b->ms, b->modelled_ms, modelled);
}

static double fig3_ms(const struct fig3_row *r, bool modelled)
{
    return modelled ? r->modelled_ms : est_of(&r->ms).median;
}

static void fig3_kind(const struct fig3_row *rows, unsigned n, bool modelled,
                      struct report_claim *c, unsigned *k)
{
    const char *kind = modelled ? "modelled" : "measured";
    const struct fig3_row *s8 = fig3_find(rows, n, 8, 8), *s32 = fig3_find(rows, n, 32, 32),
                          *b2 = fig3_find(rows, n, 640, 2), *b1 = fig3_find(rows, n, 1280, 1),
                          *b40 = fig3_find(rows, n, 40, 32);
    char text[256];
    snprintf(text, sizeof text,
             "%s: 8x8 tiles are slowed by synchronisation; square tiles speed up to 32x32", kind);
    struct report_claim *x = claim(
        c, k, text,
        "holds if t(8x8) / t(32x32) >= %.2f and no square is more than %.0f %% faster than "
        "32x32 (t(square) / t(32x32) >= %.2f); partly if only the first",
        1 + JUDGE_MARGIN, 100 * JUDGE_MARGIN, 1 / (1 + JUDGE_MARGIN));
    if (s8 && s32) {
        struct test slower = at_least(fig3_ratio(s32, s8, modelled), 1 + JUDGE_MARGIN);
        struct test fastest = {TRI_TRUE, exact((double)INFINITY), 1 / (1 + JUDGE_MARGIN)};
        uint64_t points = bit(s8->point) | bit(s32->point);
        for (unsigned i = 0; i < n; i++)
            if (rows[i].w == rows[i].h && &rows[i] != s32) {
                fastest = and_test(fastest, at_least(fig3_ratio(s32, &rows[i], modelled),
                                                     1 / (1 + JUDGE_MARGIN)));
                points |= bit(rows[i].point);
            }
        say(x->measured, sizeof x->measured, "8x8 %.1f ms, 32x32 %.1f ms: t(8x8)/t(32x32) %.3f",
            fig3_ms(s8, modelled), fig3_ms(s32, modelled), slower.e.median);
        decide(x, and_test(slower, fastest), slower, !modelled, modelled ? 0 : points);
        if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY) {
            /* Per-tile set-up: what 8x8 does more of than 32x32. */
            double extra_tiles = (double)s8->tiles - (double)s32->tiles;
            double extra_ms = fig3_ms(s8, modelled) - fig3_ms(s32, modelled);
            say(x->mechanism, sizeof x->mechanism,
                "8x8 renders %llu tiles to 32x32's %llu (%llu tile-counter fetches and %llu "
                "pixel stores more); they cost %.2f us a tile in %s time%s; the tiles' set-up "
                "is %.1f %% of the modelled 8x8 time on the Cell",
                (unsigned long long)s8->tiles, (unsigned long long)s32->tiles,
                (unsigned long long)(s8->tiles - s32->tiles),
                (unsigned long long)(s8->dma_puts - s32->dma_puts),
                extra_tiles > 0 ? 1e3 * extra_ms / extra_tiles : 0.0, kind,
                extra_ms < 0 ? " (8x8 is faster: the tiles' set-up is hidden by other costs)"
                             : "",
                100 * s8->modelled_setup_share);
        }
    } else {
        unmeasured(x, "8x8 or 32x32 not in the sweep");
    }

    snprintf(text, sizeof text, "%s: 640x2 is the best trade-off of the 1280-pixel blocks", kind);
    x = claim(c, k, text,
              "holds if t(640x2) / t(b) < %.2f for every 1280-pixel block b; partly if for "
              "b = 40x32, the squarest",
              1 + JUDGE_MARGIN);
    if (b2) {
        struct test best = {TRI_TRUE, exact(-(double)INFINITY), 1 + JUDGE_MARGIN};
        uint64_t points = bit(b2->point);
        const struct fig3_row *fastest = b2;
        for (unsigned i = 0; i < n; i++)
            if (rows[i].w * rows[i].h == 1280 && &rows[i] != b2) {
                best = and_test(best, at_most(fig3_ratio(&rows[i], b2, modelled),
                                              1 + JUDGE_MARGIN));
                points |= bit(rows[i].point);
                if (fig3_ms(&rows[i], modelled) < fig3_ms(fastest, modelled))
                    fastest = &rows[i];
            }
        struct test beats40 = b40 ? at_most(fig3_ratio(b40, b2, modelled), 1 + JUDGE_MARGIN)
                                  : (struct test){TRI_FALSE, exact((double)NAN), 1 + JUDGE_MARGIN};
        say(x->measured, sizeof x->measured, "640x2 %.1f ms; fastest block %ux%u %.1f ms",
            fig3_ms(b2, modelled), fastest->w, fastest->h, fig3_ms(fastest, modelled));
        decide(x, best, beats40, !modelled, modelled ? 0 : points);
        if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
            say(x->mechanism, sizeof x->mechanism,
                "%ux%u renders as many pixels in %.1f %% less time; every block holds 1280 "
                "pixels, so tile set-up is equal and what differs is how the 8-ray groups of a "
                "row share cells",
                fastest->w, fastest->h,
                100 * (1 - fig3_ms(fastest, modelled) / fig3_ms(b2, modelled)));
    } else {
        unmeasured(x, "640x2 does not fit the image");
    }

    snprintf(text, sizeof text, "%s: single lines (1280x1) lose coherence and are slower than "
                                "640x2",
             kind);
    x = claim(c, k, text, "holds if t(1280x1) / t(640x2) >= %.2f", 1 + JUDGE_MARGIN);
    if (b1 && b2) {
        struct test slower = at_least(fig3_ratio(b2, b1, modelled), 1 + JUDGE_MARGIN);
        say(x->measured, sizeof x->measured, "1280x1 %.1f ms, 640x2 %.1f ms: ratio %.3f",
            fig3_ms(b1, modelled), fig3_ms(b2, modelled), slower.e.median);
        decide(x, slower, slower, !modelled, modelled ? 0 : bit(b1->point) | bit(b2->point));
        if (x->verdict == REPORT_NOT && modelled)
            say(x->mechanism, sizeof x->mechanism,
                "both shapes trace the same %llu rays in the same number of tiles, and the cost "
                "model charges their counts nearly alike: what a second row shares shows only "
                "in the micro-cache's hits",
                (unsigned long long)b1->rays);
        else if (x->verdict == REPORT_NOT)
            say(x->mechanism, sizeof x->mechanism,
                "both shapes trace the same %llu rays in the same number of tiles; on a CPU "
                "with caches the second row of 640x2 does not find its cells still in a small "
                "local store, so the coherence the paper counted on buys little here",
                (unsigned long long)b1->rays);
    } else {
        unmeasured(x, "1280x1 does not fit the image");
    }
}

unsigned judge_fig3(const struct fig3_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    fig3_kind(rows, n, false, c, &k);
    fig3_kind(rows, n, true, c, &k);
    return k;
}

/* ---- Fig. 5 ---- */

static double share(uint64_t a, uint64_t b) { return b ? (double)a / (double)b : 0.0; }

static double secondary_lanes(const struct fig5_scene *s)
{
    uint64_t a = 0, t = 0;
    for (unsigned d = 1; d <= FIG5_DEPTH; d++) {
        a += s->lanes_active[d];
        t += s->lanes_total[d];
    }
    return t ? (double)a / (double)t : -1.0;
}

static uint64_t total_rays(const struct fig5_scene *s)
{
    uint64_t t = 0;
    for (unsigned d = 0; d <= FIG5_DEPTH; d++)
        t += s->rays[d];
    return t;
}

unsigned judge_fig5(const struct fig5_scene s[3], struct report_claim *c)
{
    unsigned k = 0;
    const double primary_forest = share(s[2].rays[0], total_rays(&s[2]));
    const double sec_eye = 1 - share(s[1].rays[0], total_rays(&s[1]));
    const double sec_sb = 1 - share(s[0].rays[0], total_rays(&s[0]));
    struct report_claim *x =
        claim(c, &k, "FairyForest: nearly all rays are primary",
              "holds if >= 90 %% of forest's rays are primary; partly if >= 75 %%");
    if (!total_rays(&s[2])) {
        unmeasured(x, "forest traced no rays");
    } else {
        say(x->measured, sizeof x->measured, "forest: %.1f %% primary", 100 * primary_forest);
        decide(x, exact_test(primary_forest >= 0.90), exact_test(primary_forest >= 0.75), false,
               0);
    }
    x = claim(c, &k, "eye: many secondary rays",
              "holds if >= 30 %% of eye's rays are secondary; partly if >= 15 %%");
    if (!total_rays(&s[1])) {
        unmeasured(x, "eye traced no rays");
    } else {
        say(x->measured, sizeof x->measured, "eye: %.1f %% secondary", 100 * sec_eye);
        decide(x, exact_test(sec_eye >= 0.30), exact_test(sec_eye >= 0.15), false, 0);
    }
    x = claim(c, &k, "spherebox: many secondary rays",
              "holds if >= 30 %% of spherebox's rays are secondary; partly if >= 15 %%");
    if (!total_rays(&s[0])) {
        unmeasured(x, "spherebox traced no rays");
    } else {
        say(x->measured, sizeof x->measured, "spherebox: %.1f %% secondary", 100 * sec_sb);
        decide(x, exact_test(sec_sb >= 0.30), exact_test(sec_sb >= 0.15), false, 0);
    }
    const double lane_sb = secondary_lanes(&s[0]), lane_eye = secondary_lanes(&s[1]);
    x = claim(c, &k, "eye's secondary rays are bundled (coherent), spherebox's widely spread",
              "holds if BIH packets of secondary rays keep >= %.2fx as many active lanes in "
              "eye as in spherebox; partly if more at all",
              FIG5_COHERENCE_MARGIN);
    if (lane_eye < 0 || lane_sb <= 0) {
        unmeasured(x, "no secondary packets were traced");
    } else {
        say(x->measured, sizeof x->measured,
            "active lanes, depth >= 1: eye %.1f %%, spherebox %.1f %%", 100 * lane_eye,
            100 * lane_sb);
        decide(x, exact_test(lane_eye >= FIG5_COHERENCE_MARGIN * lane_sb),
               exact_test(lane_eye > lane_sb), false, 0);
    }
    return k;
}

/* ---- Fig. 6 ---- */

static const struct fig6_row *fig6_find(const struct fig6_row *r, unsigned n, const char *scene,
                                        const char *tracer)
{
    for (unsigned i = 0; i < n; i++)
        if (strcmp(r[i].scene, scene) == 0 && strcmp(r[i].tracer, tracer) == 0)
            return &r[i];
    return NULL;
}

/* t(b) / t(a) of renders: per round, or of modelled times. */
static struct estimate fig6_render(const struct fig6_row *a, const struct fig6_row *b,
                                   bool modelled)
{
    return time_ratio(&a->render, a->modelled_ms, &b->render, b->modelled_ms, modelled);
}

static double fig6_ms(const struct fig6_row *r, bool modelled)
{
    return modelled ? r->modelled_ms : est_of(&r->render).median;
}

/* Per ray: what a tracer's render did, for the mechanism of a claim. */
static void fig6_work(const struct fig6_row *r, char *out, size_t size)
{
    double rays = r->rays ? (double)r->rays : 1.0;
    if (r->node_visits)
        say(out, size, "%s: %.1f node visits, %.1f leaf visits a ray", r->tracer,
            (double)r->node_visits / rays, (double)r->leaf_visits / rays);
    else
        say(out, size, "%s: %.1f cells stepped, %.1f packet tests a ray", r->tracer,
            (double)r->cells_stepped / rays, (double)r->packet_tests / rays);
}

static void fig6_render_claims(const struct fig6_row *rows, unsigned n, bool modelled,
                               struct report_claim *c, unsigned *k)
{
    const char *kind = modelled ? "modelled" : "measured";
    const struct fig6_row *sg = fig6_find(rows, n, "spherebox", "grid"),
                          *sh = fig6_find(rows, n, "spherebox", "hgrid"),
                          *sb = fig6_find(rows, n, "spherebox", "bih"),
                          *eg = fig6_find(rows, n, "eye", "grid"),
                          *eh = fig6_find(rows, n, "eye", "hgrid"),
                          *eb = fig6_find(rows, n, "eye", "bih"),
                          *fg = fig6_find(rows, n, "forest", "grid"),
                          *fh = fig6_find(rows, n, "forest", "hgrid"),
                          *fb = fig6_find(rows, n, "forest", "bih");
    char text[256], a[160], b[160];
    const double beat = 1 + JUDGE_MARGIN;
    const bool timed = !modelled;
    if (!sg || !sh || !sb || !eg || !eh || !eb || !fg || !fh || !fb)
        return;

    snprintf(text, sizeof text, "%s render, spherebox: both grids beat BIH (incoherent rays)",
             kind);
    struct report_claim *x = claim(
        c, k, text, "holds if t(bih)/t(grid) >= %.2f and t(bih)/t(hgrid) >= %.2f; partly if one",
        beat, beat);
    struct test g = at_least(fig6_render(sg, sb, modelled), beat);
    struct test h = at_least(fig6_render(sh, sb, modelled), beat);
    say(x->measured, sizeof x->measured, "grid %.1f, hgrid %.1f, bih %.1f ms", fig6_ms(sg, modelled),
        fig6_ms(sh, modelled), fig6_ms(sb, modelled));
    decide(x, and_test(g, h), or_test(g, h), timed,
           timed ? bit(sg->point) | bit(sh->point) | bit(sb->point) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY) {
        fig6_work(sg, a, sizeof a);
        fig6_work(sb, b, sizeof b);
        say(x->mechanism, sizeof x->mechanism, "%s; %s", a, b);
    }

    snprintf(text, sizeof text, "%s render, eye: all three almost equally fast", kind);
    x = claim(c, k, text,
              "holds if slowest / fastest < %.2f for every pair; partly if t(grid) / t(bih) "
              "lies within 0.67..1.5",
              FIG6_EYE_APART);
    const struct fig6_row *three[3] = {eg, eh, eb};
    struct test close = {TRI_TRUE, exact(-(double)INFINITY), FIG6_EYE_APART};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (i != j)
                close = and_test(close, at_most(fig6_render(three[i], three[j], modelled),
                                                FIG6_EYE_APART));
    struct estimate gb = fig6_render(eb, eg, modelled);
    struct test within = and_test(at_least(gb, 0.67), at_most(gb, 1.5));
    say(x->measured, sizeof x->measured, "grid %.1f, hgrid %.1f, bih %.1f ms",
        fig6_ms(eg, modelled), fig6_ms(eh, modelled), fig6_ms(eb, modelled));
    decide(x, close, within, timed, timed ? bit(eg->point) | bit(eh->point) | bit(eb->point) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY) {
        const struct fig6_row *slow = eg;
        for (int i = 1; i < 3; i++)
            if (fig6_ms(three[i], modelled) > fig6_ms(slow, modelled))
                slow = three[i];
        fig6_work(slow, a, sizeof a);
        fig6_work(eb == slow ? eg : eb, b, sizeof b);
        say(x->mechanism, sizeof x->mechanism, "slowest %s; against %s", a, b);
    }

    snprintf(text, sizeof text, "%s render, eye: the hierarchy does not pay off (small scene)",
             kind);
    x = claim(c, k, text, "holds unless t(grid)/t(hgrid) >= %.2f", beat);
    struct test pays = at_least(fig6_render(eh, eg, modelled), beat);
    say(x->measured, sizeof x->measured, "grid %.1f, hgrid %.1f ms", fig6_ms(eg, modelled),
        fig6_ms(eh, modelled));
    decide(x, not_test(pays), not_test(pays), timed, timed ? bit(eg->point) | bit(eh->point) : 0);
    if (x->verdict == REPORT_NOT) {
        fig6_work(eg, a, sizeof a);
        fig6_work(eh, b, sizeof b);
        say(x->mechanism, sizeof x->mechanism, "%s; %s", a, b);
    }

    const struct fig6_row *fgr = fig6_ms(fg, modelled) < fig6_ms(fh, modelled) ? fg : fh;
    snprintf(text, sizeof text, "%s render, forest: a clear advantage of BIH", kind);
    x = claim(c, k, text,
              "holds if t(faster grid)/t(bih) >= %.2f; partly if bih is faster at all",
              FIG6_FOREST_CLEAR);
    struct estimate adv = fig6_render(fb, fgr, modelled);
    say(x->measured, sizeof x->measured, "bih %.1f ms, faster grid (%s) %.1f ms",
        fig6_ms(fb, modelled), fgr->tracer, fig6_ms(fgr, modelled));
    decide(x, at_least(adv, FIG6_FOREST_CLEAR), at_least(adv, 1.0), timed,
           timed ? bit(fg->point) | bit(fh->point) | bit(fb->point) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY) {
        fig6_work(fgr, a, sizeof a);
        fig6_work(fb, b, sizeof b);
        say(x->mechanism, sizeof x->mechanism, "%s; %s", a, b);
    }

    snprintf(text, sizeof text, "%s render, forest: the hierarchical grid is the better grid",
             kind);
    x = claim(c, k, text, "holds if t(grid)/t(hgrid) >= %.2f", beat);
    struct test better = at_least(fig6_render(fh, fg, modelled), beat);
    say(x->measured, sizeof x->measured, "grid %.1f, hgrid %.1f ms", fig6_ms(fg, modelled),
        fig6_ms(fh, modelled));
    decide(x, better, better, timed, timed ? bit(fg->point) | bit(fh->point) : 0);
    if (x->verdict == REPORT_NOT) {
        fig6_work(fg, a, sizeof a);
        fig6_work(fh, b, sizeof b);
        say(x->mechanism, sizeof x->mechanism, "%s; %s", a, b);
    }
}

struct samples judge_fig6_tti(const struct fig6_row *r)
{
    struct samples t = {0};
    unsigned n = r->build.n < r->render.n ? r->build.n : r->render.n;
    for (unsigned i = 0; i < n; i++)
        samples_add(&t, r->build.v[i] + r->render.v[i]);
    return t;
}

unsigned judge_fig6(const struct fig6_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    static const char *const scenes[3] = {"spherebox", "eye", "forest"};
    struct report_claim *x = claim(
        c, &k, "build: both grids build faster than BIH",
        "t(bih build)/t(grid build) >= 1 and the same for hgrid, a round each, on all 3 scenes: "
        "holds if all 6 hold; partly if some do");
    struct test all = {TRI_TRUE, exact((double)INFINITY), 1.0}, any = {TRI_FALSE, exact(-(double)INFINITY), 1.0};
    char meas[400] = "";
    bool have = true;
    uint64_t builds = 0;
    for (int s = 0; s < 3; s++) {
        const struct fig6_row *g = fig6_find(rows, n, scenes[s], "grid"),
                              *h = fig6_find(rows, n, scenes[s], "hgrid"),
                              *b = fig6_find(rows, n, scenes[s], "bih");
        if (!g || !h || !b) {
            have = false;
            continue;
        }
        struct test tg = at_least(judge_ratio(&g->build, &b->build), 1.0);
        struct test th = at_least(judge_ratio(&h->build, &b->build), 1.0);
        all = and_test(and_test(all, tg), th);
        any = or_test(or_test(any, tg), th);
        builds |= bit(g->build_point) | bit(h->build_point) | bit(b->build_point);
        size_t m = strlen(meas);
        say(meas + m, sizeof meas - m, "%s%s: grid %.0f, hgrid %.0f, bih %.0f ms", m ? "; " : "",
            scenes[s], est_of(&g->build).median, est_of(&h->build).median,
            est_of(&b->build).median);
    }
    const struct fig6_row *fgr = fig6_find(rows, n, "forest", "grid"),
                          *fbi = fig6_find(rows, n, "forest", "bih");
    if (!have || !fgr || !fbi) {
        unmeasured(x, "a scene or tracer is missing");
        return k;
    }
    say(x->measured, sizeof x->measured, "%s", meas);
    decide(x, all, any, true, builds);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
    {
        const struct fig6_row *sg = fig6_find(rows, n, "spherebox", "grid"),
                              *sb = fig6_find(rows, n, "spherebox", "bih");
        say(x->mechanism, sizeof x->mechanism,
            "spherebox build phases: %s; against %s. The grid's build works per cell (the "
            "cube-root rule's lambda cells a triangle, 4 by default: the insertion's tests, "
            "every cell's box and layout), the BIH's per triangle: on small scenes the cells "
            "cost more than the partitions (the scaling section follows both over size)",
            sg && sg->build_phases ? sg->build_phases : "",
            sb && sb->build_phases ? sb->build_phases : "");
    }

    x = claim(c, &k, "build, forest: a huge difference in favour of the grid",
              "holds if bih's build takes >= %.0fx the grid's on forest, a round each; partly if "
              "longer at all",
              FIG6_FOREST_BUILD);
    struct estimate fb = judge_ratio(&fgr->build, &fbi->build);
    say(x->measured, sizeof x->measured, "bih / grid build on forest: %.2fx [%.2f, %.2f]",
        fb.median, fb.lo, fb.hi);
    decide(x, at_least(fb, FIG6_FOREST_BUILD), at_least(fb, 1.0), true,
           bit(fgr->build_point) | bit(fbi->build_point));
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "the grid build costs %.0f ms for %s (%s); BIH's %.0f ms (%s): our grid build is "
            "the slow one",
            est_of(&fgr->build).median, fgr->build_detail ? fgr->build_detail : "",
            fgr->build_phases ? fgr->build_phases : "", est_of(&fbi->build).median,
            fbi->build_phases ? fbi->build_phases : "");

    fig6_render_claims(rows, n, false, c, &k);
    fig6_render_claims(rows, n, true, c, &k);

    x = claim(c, &k, "time to image, forest: BIH's slow build makes it slower than the uniform "
                     "grid",
              "holds if tti(bih) / tti(grid) >= 1 on forest, tti = build + render of one round");
    struct samples tg = judge_fig6_tti(fgr), tb = judge_fig6_tti(fbi);
    struct estimate tr = judge_ratio(&tg, &tb);
    say(x->measured, sizeof x->measured, "forest tti: grid %.1f, bih %.1f ms",
        est_of(&tg).median, est_of(&tb).median);
    decide(x, at_least(tr, 1.0), at_least(tr, 1.0), true,
           bit(fgr->point) | bit(fbi->point) | bit(fgr->build_point) | bit(fbi->build_point));
    if (x->verdict == REPORT_NOT)
        say(x->mechanism, sizeof x->mechanism,
            "BIH builds faster here (%.0f against %.0f ms) and renders faster (%.0f against "
            "%.0f ms): nothing is left for the grid to win back",
            est_of(&fbi->build).median, est_of(&fgr->build).median,
            est_of(&fbi->render).median, est_of(&fgr->render).median);
    samples_free(&tg);
    samples_free(&tb);

    x = claim(c, &k, "time to image, spherebox and eye: the same order as the render times",
              "holds if grid against bih orders the same by tti as by render time on both "
              "scenes, each order decided by its interval");
    struct test same = {TRI_TRUE, exact((double)INFINITY), 1.0};
    uint64_t points = 0;
    for (int s = 0; s < 2; s++) {
        const struct fig6_row *g = fig6_find(rows, n, scenes[s], "grid"),
                              *b = fig6_find(rows, n, scenes[s], "bih");
        if (!g || !b)
            continue;
        struct samples ttg = judge_fig6_tti(g), ttb = judge_fig6_tti(b);
        struct test by_tti = at_least(judge_ratio(&ttg, &ttb), 1.0);
        struct test by_render = at_least(judge_ratio(&g->render, &b->render), 1.0);
        samples_free(&ttg);
        samples_free(&ttb);
        /* the same order: both grid-faster, or both bih-faster */
        struct test agree = or_test(and_test(by_tti, by_render),
                                    and_test(not_test(by_tti), not_test(by_render)));
        same = and_test(same, agree);
        points |= bit(g->point) | bit(b->point) | bit(g->build_point) | bit(b->build_point);
    }
    say(x->measured, sizeof x->measured, "%s",
        same.t == TRI_TRUE    ? "the same order on both"
        : same.t == TRI_FALSE ? "the order flips on at least one scene"
                              : "an order is within its interval");
    decide(x, same, same, true, points);
    return k;
}

/* ---- Fig. 7 ---- */

static const struct fig7_row *fig7_find(const struct fig7_row *r, unsigned n, unsigned depth)
{
    for (unsigned i = 0; i < n; i++)
        if (r[i].depth == depth)
            return &r[i];
    return NULL;
}

unsigned judge_fig7(const struct fig7_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    const struct fig7_row *d3 = fig7_find(rows, n, 3), *d2 = fig7_find(rows, n, 2);
    struct report_claim *x =
        claim(c, &k, "depths 3 to 9 hardly differ",
              "PSNR of the depth-3 image against depth 9's: holds if >= %.0f dB; partly if >= "
              "%.0f dB",
              FIG7_D3_HOLDS, FIG7_D3_PARTLY);
    if (d3) {
        say(x->measured, sizeof x->measured, "depth 3 vs 9: %.1f dB", d3->psnr);
        decide(x, exact_test(d3->psnr >= FIG7_D3_HOLDS), exact_test(d3->psnr >= FIG7_D3_PARTLY),
               false, 0);
        if (x->verdict != REPORT_HOLDS)
            say(x->mechanism, sizeof x->mechanism,
                "%.2f %% of the pixels differ by more than 1/255 (RMSE %.4f, largest channel "
                "difference %.2f): the rays past depth 3 still change those pixels",
                100 * d3->share_over, d3->rmse, d3->max_error);
    } else {
        unmeasured(x, "depth 3 was not rendered");
    }
    x = claim(c, &k, "depths 2 and 9 differ very little",
              "PSNR of the depth-2 image against depth 9's: holds if >= %.0f dB; partly if >= "
              "%.0f dB",
              FIG7_D2_HOLDS, FIG7_D2_PARTLY);
    if (d2) {
        say(x->measured, sizeof x->measured, "depth 2 vs 9: %.1f dB", d2->psnr);
        decide(x, exact_test(d2->psnr >= FIG7_D2_HOLDS), exact_test(d2->psnr >= FIG7_D2_PARTLY),
               false, 0);
        if (x->verdict != REPORT_HOLDS)
            say(x->mechanism, sizeof x->mechanism,
                "%.2f %% of the pixels differ by more than 1/255 (RMSE %.4f, largest channel "
                "difference %.2f): the rays past depth 2 still change those pixels",
                100 * d2->share_over, d2->rmse, d2->max_error);
    } else {
        unmeasured(x, "depth 2 was not rendered");
    }
    return k;
}

/* ---- Fig. 8 ---- */

static const struct fig8_row *fig8_find(const struct fig8_row *r, unsigned n, const char *tracer,
                                        unsigned depth)
{
    for (unsigned i = 0; i < n; i++)
        if (r[i].depth == depth && strcmp(r[i].tracer, tracer) == 0)
            return &r[i];
    return NULL;
}

static struct estimate fig8_ratio(const struct fig8_row *a, const struct fig8_row *b,
                                  bool modelled)
{
    return time_ratio(&a->ms, a->modelled_ms, &b->ms, b->modelled_ms, modelled);
}

/* Per round: t9/t4 of tracer b minus t9/t4 of tracer a. */
static struct estimate fig8_steeper(const struct fig8_row *a4, const struct fig8_row *a9,
                                    const struct fig8_row *b4, const struct fig8_row *b9,
                                    bool modelled)
{
    if (modelled)
        return exact(b9->modelled_ms / b4->modelled_ms - a9->modelled_ms / a4->modelled_ms);
    unsigned m = a4->ms.n;
    m = a9->ms.n < m ? a9->ms.n : m;
    m = b4->ms.n < m ? b4->ms.n : m;
    m = b9->ms.n < m ? b9->ms.n : m;
    double *d = malloc((m ? m : 1) * sizeof *d);
    if (!d)
        return paired_estimate(NULL, 0);
    for (unsigned i = 0; i < m; i++)
        d[i] = b9->ms.v[i] / b4->ms.v[i] - a9->ms.v[i] / a4->ms.v[i];
    struct estimate e = paired_estimate(d, m);
    free(d);
    return e;
}

static void fig8_kind(const struct fig8_row *rows, unsigned n, bool modelled,
                      struct report_claim *c, unsigned *k)
{
    const char *kind = modelled ? "modelled" : "measured";
    const bool timed = !modelled;
    char text[256];
    const struct fig8_row *g4 = fig8_find(rows, n, "grid", 4), *g9 = fig8_find(rows, n, "grid", 9),
                          *h4 = fig8_find(rows, n, "hgrid", 4),
                          *h9 = fig8_find(rows, n, "hgrid", 9), *b4 = fig8_find(rows, n, "bih", 4),
                          *b9 = fig8_find(rows, n, "bih", 9), *g0 = fig8_find(rows, n, "grid", 0),
                          *b0 = fig8_find(rows, n, "bih", 0);
    if (!g4 || !g9 || !h4 || !h9 || !b4 || !b9 || !g0 || !b0) {
        static const char *const what[3] = {
            "the grids' render time is stable from depth 4 on",
            "BIH's time rises with every depth and more steeply",
            "the depth costs BIH more than the grid (0 to 9)"};
        for (int i = 0; i < 3; i++) {
            snprintf(text, sizeof text, "%s: %s", kind, what[i]);
            unmeasured(claim(c, k, text, "needs grid, hgrid and bih at depths 0, 4 and 9"),
                       "a tracer or depth was not rendered");
        }
        return;
    }
    snprintf(text, sizeof text, "%s: the grids' render time is stable from depth 4 on", kind);
    struct report_claim *x = claim(c, k, text,
                                   "t(9)/t(4) <= %.2f: holds for both grids, partly for one",
                                   FIG8_STABLE);
    struct test sg = at_most(fig8_ratio(g4, g9, modelled), FIG8_STABLE);
    struct test sh = at_most(fig8_ratio(h4, h9, modelled), FIG8_STABLE);
    say(x->measured, sizeof x->measured, "t(9)/t(4): grid %.3f, hgrid %.3f", sg.e.median,
        sh.e.median);
    decide(x, and_test(sg, sh), or_test(sg, sh), timed,
           timed ? bit(g4->point) | bit(g9->point) | bit(h4->point) | bit(h9->point) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "the grid traces %.2fx as many rays at depth 9 as at depth 4: the rays past depth 4 "
            "are what costs",
            (double)g9->rays / (double)(g4->rays ? g4->rays : 1));

    snprintf(text, sizeof text, "%s: BIH's time rises with every depth and more steeply", kind);
    x = claim(c, k, text,
              "holds if bih's t(9)/t(4) >= %.2f (it rises) and exceeds the worse grid's by >= "
              "%.2f (more steeply), a round each; partly if one. A single step adds too few "
              "rays to decide alone, so the steps that rose are counted, not tested",
              1 + JUDGE_MARGIN, FIG8_STEEPER);
    unsigned up = 0;
    uint64_t points = 0;
    for (unsigned d = 4; d < 9; d++) {
        const struct fig8_row *a = fig8_find(rows, n, "bih", d), *b = fig8_find(rows, n, "bih", d + 1);
        if (!a || !b)
            continue;
        up += fig8_ratio(a, b, modelled).median > 1.0;
        points |= bit(a->point) | bit(b->point);
    }
    struct test rises = at_least(fig8_ratio(b4, b9, modelled), 1 + JUDGE_MARGIN);
    bool grid_worse = fig8_ratio(g4, g9, modelled).median >= fig8_ratio(h4, h9, modelled).median;
    const struct fig8_row *w4 = grid_worse ? g4 : h4, *w9 = grid_worse ? g9 : h9;
    struct test steeper = at_least(fig8_steeper(w4, w9, b4, b9, modelled), FIG8_STEEPER);
    say(x->measured, sizeof x->measured,
        "bih t(9)/t(4) %.3f; minus %s's: %.3f; its median rose in %u of the 5 steps",
        rises.e.median, w4->tracer, steeper.e.median, up);
    decide(x, and_test(rises, steeper), or_test(rises, steeper), timed,
           timed ? points | bit(w4->point) | bit(w9->point) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "BIH packets keep %.0f %% of their lanes busy up to depth 4 and %.0f %% up to depth 9",
            100 * b4->lane_share, 100 * b9->lane_share);

    snprintf(text, sizeof text, "%s: the depth costs BIH more than the grid (0 to 9)", kind);
    x = claim(c, k, text,
              "(t(9)/t(0) of bih) / (t(9)/t(0) of grid), a round each: holds if >= %.2f; partly "
              "if > 1",
              FIG8_MORE);
    struct estimate more;
    if (modelled) {
        more = exact((b9->modelled_ms / b0->modelled_ms) / (g9->modelled_ms / g0->modelled_ms));
    } else {
        unsigned m = g0->ms.n;
        m = g9->ms.n < m ? g9->ms.n : m;
        m = b0->ms.n < m ? b0->ms.n : m;
        m = b9->ms.n < m ? b9->ms.n : m;
        double *r = malloc((m ? m : 1) * sizeof *r);
        for (unsigned i = 0; r && i < m; i++)
            r[i] = (b9->ms.v[i] / b0->ms.v[i]) / (g9->ms.v[i] / g0->ms.v[i]);
        more = paired_estimate(r, r ? m : 0);
        free(r);
    }
    say(x->measured, sizeof x->measured, "bih's growth over the grid's: %.3f", more.median);
    decide(x, at_least(more, FIG8_MORE), at_least(more, 1.0), timed,
           timed ? bit(g0->point) | bit(g9->point) | bit(b0->point) | bit(b9->point) : 0);
}

unsigned judge_fig8(const struct fig8_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    fig8_kind(rows, n, false, c, &k);
    fig8_kind(rows, n, true, c, &k);
    return k;
}

/* ---- Table 1 ---- */

unsigned judge_table1(const struct table1_load_row r[T1_METHODS], struct report_claim *c)
{
    unsigned k = 0;
    const struct samples *ds = &r[T1_DMA_SYNC].ns, *da = &r[T1_DMA_ASYNC].ns,
                         *as = &r[T1_ATOMIC_SYNC].ns, *aa = &r[T1_ATOMIC_ASYNC].ns,
                         *sh = &r[T1_CACHE_HOT].ns, *sc = &r[T1_CACHE_COLD].ns;
    struct report_claim *x =
        claim(c, &k, "a synchronous atomic load costs about half a synchronous DMA",
              "t(atomic sync) / t(DMA sync), a repeat each: holds if <= 0.67; partly if < 0.9");
    struct estimate half = judge_ratio(ds, as);
    say(x->measured, sizeof x->measured, "atomic sync / DMA sync: %.2f [%.2f, %.2f]",
        half.median, half.lo, half.hi);
    decide(x, at_most(half, 0.67), at_most(half, 0.9), true, 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "here both are a copy of a line from the host's caches (%.0f and %.0f ns a load); "
            "the Cell's MFC queue, which made a DMA twice a line load (%.0f against %.0f "
            "cycles), has no counterpart on this CPU",
            est_of(ds).median, est_of(as).median, r[T1_DMA_SYNC].paper_cycles,
            r[T1_ATOMIC_SYNC].paper_cycles);

    x = claim(c, &k, "the asynchronous atomic load is the cheapest way to load",
              "t(atomic async) / t(the cheapest other way), a repeat each: holds if <= 1.1; "
              "partly if t(atomic async) < t(atomic sync) / 1.5");
    unsigned m = aa->n;
    const struct samples *others[4] = {ds, da, as, sc};
    for (int i = 0; i < 4; i++)
        m = others[i]->n < m ? others[i]->n : m;
    double *q = malloc((m ? m : 1) * sizeof *q);
    for (unsigned i = 0; q && i < m; i++) {
        double least = (double)INFINITY;
        for (int j = 0; j < 4; j++)
            least = fmin(least, others[j]->v[i]);
        q[i] = aa->v[i] / least;
    }
    struct estimate cheapest = paired_estimate(q, q ? m : 0);
    free(q);
    struct estimate vs_sync = judge_ratio(as, aa);
    say(x->measured, sizeof x->measured, "atomic async / cheapest other: %.2f; / atomic sync %.2f",
        cheapest.median, vs_sync.median);
    decide(x, at_most(cheapest, 1.1), at_most(vs_sync, 1 / 1.5), true, 0);

    x = claim(c, &k, "the software cache's 315 cycles are a best case (hot cache)",
              "t(cold cache) / t(hot cache), a repeat each: holds if >= 1.5; partly if > 1");
    struct estimate cold = judge_ratio(sh, sc);
    say(x->measured, sizeof x->measured, "cold / hot: %.2f [%.2f, %.2f]", cold.median, cold.lo,
        cold.hi);
    decide(x, at_least(cold, 1.5), at_least(cold, 1.0), true, 0);
    return k;
}

/* ---- Ablations ---- */

static const struct ablation_row *ablation_find(const struct ablation_row *r, unsigned n,
                                                const char *scene, const char *tracer,
                                                const char *option)
{
    for (unsigned i = 0; i < n; i++)
        if (strcmp(r[i].scene, scene) == 0 && strcmp(r[i].tracer, tracer) == 0 &&
            strcmp(r[i].option, option) == 0)
            return &r[i];
    return NULL;
}

static struct estimate gain(const struct ablation_row *r, bool modelled)
{
    return modelled ? exact(r->modelled_gain_pct) : est_of(&r->gain_pct);
}

static uint64_t ab_points(const struct ablation_row *r)
{
    return bit(r->point_on) | bit(r->point_off);
}

/* What the switch's own count did, for a mechanism. */
static void ab_counts(const struct ablation_row *r, char *out, size_t size)
{
    say(out, size, "%s: %s %llu with it, %llu without", r->scene, r->counter ? r->counter : "count",
        (unsigned long long)r->counter_on, (unsigned long long)r->counter_off);
}

static void ablation_kind(const struct ablation_row *rows, unsigned n, bool modelled,
                          struct report_claim *c, unsigned *k)
{
    const char *kind = modelled ? "modelled" : "measured";
    const bool timed = !modelled;
    char text[256];
    static const char *const scenes[3] = {"spherebox", "eye", "forest"};
    const struct ablation_row *mc[3], *un[3], *ds[3];
    for (int s = 0; s < 3; s++) {
        mc[s] = ablation_find(rows, n, scenes[s], "grid", "no-microcache");
        un[s] = ablation_find(rows, n, scenes[s], "grid", "no-unroll");
        ds[s] = ablation_find(rows, n, scenes[s], "grid", "no-direct-secondary");
        if (!mc[s] || !un[s] || !ds[s]) {
            static const char *const what[3] = {
                ("the micro-cache gains about 20 % on coherent scenes, loses nothing on "
                 "incoherent ones"),
                "unrolling the packet loop gains about 10 %",
                "direct intersection of secondary rays gains 1-7 %"};
            for (int i = 0; i < 3; i++) {
                snprintf(text, sizeof text, "%s: %s", kind, what[i]);
                unmeasured(claim(c, k, text, "needs the uniform grid's rows of the switch on "
                                             "spherebox, eye and forest"),
                           "a scene or switch was not measured");
            }
            return;
        }
    }

    snprintf(text, sizeof text,
             "%s: the micro-cache gains about 20 %% on coherent scenes, loses nothing on "
             "incoherent ones",
             kind);
    struct report_claim *x = claim(
        c, k, text,
        "gain = 100 (t(off)/t(on) - 1), a round each: holds if spherebox >= -3 %% and eye and "
        "forest >= 10 %%; partly if spherebox >= -3 %% and eye or forest >= 3 %%");
    struct test sb = at_least(gain(mc[0], modelled), -3);
    struct test ten = and_test(at_least(gain(mc[1], modelled), 10), at_least(gain(mc[2], modelled), 10));
    struct test three = or_test(at_least(gain(mc[1], modelled), 3), at_least(gain(mc[2], modelled), 3));
    say(x->measured, sizeof x->measured, "gain: spherebox %+.1f, eye %+.1f, forest %+.1f %%",
        gain(mc[0], modelled).median, gain(mc[1], modelled).median, gain(mc[2], modelled).median);
    decide(x, and_test(sb, ten), and_test(sb, three), timed,
           timed ? ab_points(mc[0]) | ab_points(mc[1]) | ab_points(mc[2]) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY) {
        /* The coherent scene that gained less, against the incoherent one. */
        const struct ablation_row *weak =
            gain(mc[1], modelled).median < gain(mc[2], modelled).median ? mc[1] : mc[2];
        char a[160], b[160];
        ab_counts(weak, a, sizeof a);
        ab_counts(mc[0], b, sizeof b);
        say(x->mechanism, sizeof x->mechanism,
            modelled ? "%s; %s: each hit saves a 128-byte line load (270-470 modelled cycles); "
                       "few hits on a scene leave little to save"
                     : "%s; %s: each hit saves a 128-byte line load, which on the Cell costs "
                       "270-470 cycles but here is a copy from the host's caches",
            a, b);
    }

    snprintf(text, sizeof text, "%s: unrolling the packet loop gains about 10 %%", kind);
    x = claim(c, k, text,
              "the median of the three scenes' gains: holds if >= 5 %%; partly if >= 1.5 %%");
    struct estimate med = est_median3(gain(un[0], modelled), gain(un[1], modelled),
                                      gain(un[2], modelled));
    say(x->measured, sizeof x->measured, "gain: spherebox %+.1f, eye %+.1f, forest %+.1f %%",
        gain(un[0], modelled).median, gain(un[1], modelled).median, gain(un[2], modelled).median);
    decide(x, at_least(med, 5), at_least(med, 1.5), timed,
           timed ? ab_points(un[0]) | ab_points(un[1]) | ab_points(un[2]) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            modelled ? "unrolling changes no count the cost model charges (packet tests are "
                       "the same), so its modelled gain is zero by construction"
                     : "unrolling changes no count (packet tests: %llu both ways on eye): what "
                       "it saves is loop overhead, which an out-of-order CPU hides",
            (unsigned long long)un[1]->counter_on);

    snprintf(text, sizeof text, "%s: direct intersection of secondary rays gains 1-7 %%", kind);
    char rule[320];
    snprintf(rule, sizeof rule,
             "holds if the best scene gains >= 1 %% and <= 10 %% and the worst >= -1 %%, where "
             "a scene on which it resolves under %.0f %% of the rays counts for the worst only "
             "with a clear loss; partly if the best gains >= 0.5 %%",
             100 * AB_DIRECT_ACTS);
    x = claim(c, k, text, "%s", rule);
    struct estimate best = est_max(est_max(gain(ds[0], modelled), gain(ds[1], modelled)),
                                   gain(ds[2], modelled));
    /* A scene where direct intersection resolves almost no ray (forest's
     * secondary rays are under 2 % of its rays) has next to nothing to gain
     * or lose: its gain is noise about zero, which must not keep "the
     * worst" undecided. A clear loss there still counts (the start-cell
     * test runs on every secondary ray). */
    struct test no_loss = exact_test(true);
    char left_out[200] = "";
    for (int s = 0; s < 3; s++) {
        struct test t = at_least(gain(ds[s], modelled), -1);
        if ((double)ds[s]->counter_on >= AB_DIRECT_ACTS * (double)ds[s]->rays) {
            no_loss = and_test(no_loss, t);
            continue;
        }
        if (t.t == TRI_FALSE)
            no_loss = and_test(no_loss, t);
        size_t m = strlen(left_out);
        say(left_out + m, sizeof left_out - m, "%s %s %.1f %%", m ? "," : "; it resolves few rays on:",
            scenes[s], ds[s]->rays ? 100.0 * (double)ds[s]->counter_on / (double)ds[s]->rays : 0.0);
    }
    say(x->measured, sizeof x->measured, "gain: spherebox %+.1f, eye %+.1f, forest %+.1f %%%s",
        gain(ds[0], modelled).median, gain(ds[1], modelled).median, gain(ds[2], modelled).median,
        left_out);
    decide(x, and_test(and_test(at_least(best, 1), at_most(best, 10)), no_loss),
           at_least(best, 0.5), timed,
           timed ? ab_points(ds[0]) | ab_points(ds[1]) | ab_points(ds[2]) : 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY) {
        char a[160];
        ab_counts(ds[0], a, sizeof a);
        say(x->mechanism, sizeof x->mechanism, "%s", a);
    }
}

unsigned judge_ablations(const struct ablation_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    ablation_kind(rows, n, false, c, &k);
    ablation_kind(rows, n, true, c, &k);
    return k;
}

/* ---- Accuracy ---- */

static const struct accuracy_row *acc_find(const struct accuracy_row *r, unsigned n,
                                           const char *scene, const char *variant, unsigned depth)
{
    for (unsigned i = 0; i < n; i++)
        if (strcmp(r[i].scene, scene) == 0 && strcmp(r[i].variant, variant) == 0 &&
            r[i].depth == depth)
            return &r[i];
    return NULL;
}

/* Whether the defaults lose anything visible against a variant: the worst
 * scene's PSNR(variant) - PSNR(defaults) at depth 9, where a scene whose
 * default image is already within ACC_INVISIBLE_DB of the converged
 * reference cannot lose visibly. */
static void accuracy_visible(const struct accuracy_row *rows, unsigned n, const char *variant,
                             const char *base, struct report_claim *x)
{
    static const char *const scenes[3] = {"spherebox", "eye", "forest"};
    double worst = -HUGE_VAL;
    bool invisible = true;
    unsigned have = 0;
    char text[300] = "";
    for (int s = 0; s < 3; s++) {
        const struct accuracy_row *d9 = acc_find(rows, n, scenes[s], base, 9),
                                  *v = acc_find(rows, n, scenes[s], variant, 9);
        if (!d9 || !v)
            continue;
        have++;
        double loss = v->psnr - d9->psnr;
        if (d9->psnr < ACC_INVISIBLE_DB) {
            invisible = false;
            worst = fmax(worst, loss);
        }
        size_t m = strlen(text);
        say(text + m, sizeof text - m, "%s%s %.1f dB (%+.2f)", m ? ", " : "", scenes[s],
            d9->psnr, loss);
    }
    if (have < 3) {
        unmeasured(x, "a scene's renders are missing");
        return;
    }
    say(x->measured, sizeof x->measured, "defaults' PSNR against the reference (%s's gain): %s",
        variant, text);
    decide(x, exact_test(invisible || worst <= 0.5), exact_test(invisible || worst <= 2), false, 0);
}

/* A timed claim on what a variant costs at depth 9: t(variant) / t(default)
 * on every scene, a round each. With only_more_rays, a scene where the
 * variant traces no more rays than the defaults (ACC_MORE_RAYS) is left
 * out: the variant changes nothing there to cost time. */
static void accuracy_cost(const struct accuracy_row *rows, unsigned n, const char *variant,
                          const char *base, bool at_least_t, double t, double partly_t,
                          bool only_more_rays, struct report_claim *x)
{
    static const char *const scenes[3] = {"spherebox", "eye", "forest"};
    struct test all = {TRI_TRUE, exact(at_least_t ? (double)INFINITY : -(double)INFINITY), t};
    struct test part = {TRI_TRUE, exact(at_least_t ? (double)INFINITY : -(double)INFINITY), partly_t};
    uint64_t points = 0;
    unsigned have = 0, kept = 0;
    char text[300] = "";
    for (int s = 0; s < 3; s++) {
        const struct accuracy_row *d9 = acc_find(rows, n, scenes[s], base, 9),
                                  *v = acc_find(rows, n, scenes[s], variant, 9);
        if (!d9 || !v)
            continue;
        have++;
        struct estimate r = judge_ratio(&d9->ms, &v->ms);
        size_t m = strlen(text);
        if (only_more_rays && (double)v->rays < ACC_MORE_RAYS * (double)d9->rays) {
            say(text + m, sizeof text - m, "%s%s left out (%+.1f %% rays: %.2fx)", m ? ", " : "",
                scenes[s],
                d9->rays ? 100.0 * ((double)v->rays / (double)d9->rays - 1) : 0.0, r.median);
            continue;
        }
        kept++;
        all = and_test(all, at_least_t ? at_least(r, t) : at_most(r, t));
        part = and_test(part, at_least_t ? at_least(r, partly_t) : at_most(r, partly_t));
        points |= bit(d9->point) | bit(v->point);
        say(text + m, sizeof text - m, "%s%s %.2fx [%.2f, %.2f]", m ? ", " : "", scenes[s],
            r.median, r.lo, r.hi);
    }
    if (have < 3) {
        unmeasured(x, "a scene's renders are missing");
        return;
    }
    say(x->measured, sizeof x->measured, "t(%s) / t(%s) at depth 9: %s", variant,
        strcmp(base, "depth") ? base : "default", text);
    if (!kept) { /* it changed nothing on any scene: nothing was saved */
        decide(x, exact_test(false), exact_test(false), false, 0);
        return;
    }
    decide(x, all, part, true, points);
}

unsigned judge_accuracy(const struct accuracy_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    const struct accuracy_row *d4 = acc_find(rows, n, "spherebox", "depth", 4);
    struct report_claim *x = claim(
        c, &k, "spherebox: rays past depth 4 hardly change the image",
        "PSNR of depth 4 against the converged reference (depth 16, every ray): holds if >= 35 "
        "dB; partly if >= 30 dB");
    if (d4) {
        say(x->measured, sizeof x->measured, "depth 4: %.1f dB", d4->psnr);
        decide(x, exact_test(d4->psnr >= 35), exact_test(d4->psnr >= 30),
               false, 0);
    } else {
        unmeasured(x, "depth 4 was not rendered");
    }
    x = claim(c, &k, "(design) the 1/512 weight cut-off loses nothing visible",
              "PSNR(every ray) - PSNR(cut-off) at depth 9 against the converged reference, worst "
              "scene: holds if <= 0.5 dB; partly if <= 2 dB; a scene whose cut-off image is "
              "already >= %.0f dB has nothing visible left to lose and is left out",
              ACC_INVISIBLE_DB);
    accuracy_visible(rows, n, "every ray", "depth", x);
    x = claim(c, &k, "(design) the scaled offset is at least as accurate as a fixed one",
              "PSNR(fixed) - PSNR(scaled) at depth 9, worst scene: holds if <= 0.5 dB; partly if "
              "<= 2 dB; a scene whose scaled image is already >= %.0f dB is left out",
              ACC_INVISIBLE_DB);
    accuracy_visible(rows, n, "fixed offset", "depth", x);
    x = claim(c, &k, "(design) what the cut-off saves: tracing every ray costs more time",
              "t(every ray) / t(cut-off) at depth 9, a round each: holds if >= %.2f on every "
              "scene where the every-ray render traces >= %.0f %% more rays (elsewhere the "
              "cut-off cut nothing); partly if >= 1 on each of them; does not hold if it cut "
              "nothing anywhere",
              ACC_CUTOFF_SAVES, 100 * (ACC_MORE_RAYS - 1));
    accuracy_cost(rows, n, "every ray", "depth", true, ACC_CUTOFF_SAVES, 1.0, true, x);
    x = claim(c, &k, "(ours) the watertight triangle test costs little time",
              "t(watertight) / t(Moller-Trumbore) at depth 9, a round each: holds if <= %.2f on "
              "every scene; partly if <= %.2f",
              ACC_WATERTIGHT_COST, 1.25);
    accuracy_cost(rows, n, "watertight", "depth", false, ACC_WATERTIGHT_COST, 1.25, false, x);
    static const char *const others[2] = {"hgrid", "bih"};
    for (int t = 0; t < 2; t++) {
        char variant[32], text[96];
        snprintf(variant, sizeof variant, "%s watertight", others[t]);
        snprintf(text, sizeof text, "(ours) %s: the watertight test costs little time",
                 others[t]);
        x = claim(c, &k, text,
                  "t(watertight) / t(Moller-Trumbore) of %s at depth 9, a round each: holds if "
                  "<= %.2f on every scene; partly if <= %.2f",
                  others[t], ACC_WATERTIGHT_COST, 1.25);
        accuracy_cost(rows, n, variant, others[t], false, ACC_WATERTIGHT_COST, 1.25, false, x);
        snprintf(variant, sizeof variant, "%s fixed offset", others[t]);
        snprintf(text, sizeof text, "(design) %s: the scaled offset is at least as accurate as "
                 "a fixed one", others[t]);
        x = claim(c, &k, text,
                  "PSNR(fixed) - PSNR(scaled) of %s at depth 9, worst scene: holds if <= 0.5 "
                  "dB; partly if <= 2 dB; a scene whose scaled image is already >= %.0f dB is "
                  "left out",
                  others[t], ACC_INVISIBLE_DB);
        accuracy_visible(rows, n, variant, others[t], x);
    }
    return k;
}

/* ---- Hard cases ---- */

/* The rows of one family and method (robust: 0 or 1, -1 for both), of our
 * tracers or Embree's (and only representable points, if asked), summed:
 * failures of both kinds and the rays each is counted over, rows, and the
 * tracers seen and those with any failure (by name, each once). */
#define HC_MAX_TRACERS 8
struct hc_sum {
    uint64_t fail, fail2, rays, rays2;
    unsigned rows, bad_rows, ntracers, nbad;
    const char *tracers[HC_MAX_TRACERS], *bad[HC_MAX_TRACERS];
};

/* Adds name to list (of n) unless it is there. */
static void hc_add_name(const char **list, unsigned *n, const char *name)
{
    for (unsigned i = 0; i < *n; i++)
        if (!strcmp(list[i], name))
            return;
    if (*n < HC_MAX_TRACERS)
        list[(*n)++] = name;
}

static struct hc_sum hc_sum(const struct hardcases_row *rows, unsigned n, const char *family,
                            int robust, bool ours, bool representable_only)
{
    struct hc_sum x = {0};
    for (unsigned i = 0; i < n; i++) {
        const struct hardcases_row *r = &rows[i];
        if (strcmp(r->family, family) != 0 || (robust >= 0 && r->robust != (robust == 1)) ||
            r->ours != ours || (representable_only && !r->representable))
            continue;
        x.rows++;
        x.fail += r->failures;
        x.fail2 += r->failures2;
        x.rays += r->rays - r->ambiguous;
        x.rays2 += r->rays2;
        hc_add_name(x.tracers, &x.ntracers, r->tracer);
        if (r->failures || r->failures2) {
            x.bad_rows++;
            hc_add_name(x.bad, &x.nbad, r->tracer);
        }
    }
    return x;
}

/* The names of list, comma-separated, into out. */
static void hc_names(const char *const *list, unsigned n, char *out, size_t size)
{
    out[0] = '\0';
    for (unsigned i = 0, k = 0; i < n && k < size; i++)
        k += (size_t)snprintf(out + k, size - k, "%s%s", i ? ", " : "", list[i]);
}

/* Holds if no row of ours fails; partly if some tracer of ours never does;
 * otherwise does not hold. */
static void hc_none_fail(struct report_claim *x, const struct hardcases_row *rows, unsigned n,
                         const char *family, int robust, bool representable_only)
{
    struct hc_sum o = hc_sum(rows, n, family, robust, true, representable_only);
    struct hc_sum m = hc_sum(rows, n, family, robust, false, representable_only);
    if (!o.rows) {
        unmeasured(x, "no rows");
        return;
    }
    const struct hardcases_row *f = rows;
    while (strcmp(f->family, family) != 0)
        f++; /* o.rows > 0: one is there */
    char bad[96];
    hc_names(o.bad, o.nbad, bad, sizeof bad);
    say(x->measured, sizeof x->measured,
        "grid, hgrid, bih: %llu %s of %llu decided rays, %llu %s of %llu, in %u rows%s%s; "
        "Embree (%s): %llu and %llu",
        (unsigned long long)o.fail, f->failure, (unsigned long long)o.rays,
        (unsigned long long)o.fail2, f->failure2, (unsigned long long)o.rays2, o.rows,
        o.nbad ? "; failing: " : "", bad,
        robust < 0 ? "both modes" : robust ? "robust" : "default", (unsigned long long)m.fail,
        (unsigned long long)m.fail2);
    decide(x, exact_test(o.bad_rows == 0), exact_test(o.nbad < o.ntracers), false, 0);
}

/* Moller-Trumbore's escapes of random-direction rays at distance 0 and at
 * the farthest representable distance, every tracer of ours and scale:
 * holds if the far rate is above the near one everywhere; partly if for
 * some; does not hold if nowhere. */
static void hc_grows(struct report_claim *x, const struct hardcases_row *rows, unsigned n)
{
    unsigned grew = 0, pairs = 0;
    char text[400] = "";
    size_t len = 0;
    for (unsigned i = 0; i < n; i++) {
        const struct hardcases_row *near = &rows[i];
        if (strcmp(near->family, "escape") || near->robust || !near->ours ||
            near->distance != 0)
            continue;
        const struct hardcases_row *far = NULL;
        for (unsigned j = 0; j < n; j++) {
            const struct hardcases_row *r = &rows[j];
            if (!strcmp(r->family, "escape") && !r->robust && r->representable &&
                !strcmp(r->tracer, near->tracer) && r->scale == near->scale &&
                (!far || r->distance > far->distance))
                far = r;
        }
        if (!far || far->distance <= 0)
            continue;
        pairs++;
        grew += far->rate2 > near->rate2;
        if (!strcmp(near->tracer, "grid") && len < sizeof text)
            len += (size_t)snprintf(text + len, sizeof text - len,
                                    "%sscale %g: %.2e at 0, %.2e at %g", len ? "; " : "",
                                    near->scale, near->rate2, far->rate2, far->distance);
    }
    if (!pairs) {
        unmeasured(x, "no representable point away from the origin");
        return;
    }
    say(x->measured, sizeof x->measured, "grid, random rays: %s (far above near in %u of %u "
        "tracer-scale pairs)", text, grew, pairs);
    decide(x, exact_test(grew == pairs), exact_test(grew > 0), false, 0);
    if (grew == pairs)
        return;
    /* Why, at radius 1: the aimed rays' rate near and far for the grid, and
     * Embree's default test's random rays, which do grow. */
    const struct hardcases_row *g0 = NULL, *g1 = NULL, *e0 = NULL, *e1 = NULL;
    for (unsigned i = 0; i < n; i++) {
        const struct hardcases_row *r = &rows[i];
        if (strcmp(r->family, "escape") || r->robust || !r->representable || r->scale != 1)
            continue;
        const struct hardcases_row **lo = !strcmp(r->tracer, "grid")     ? &g0
                                          : !strcmp(r->tracer, "embree") ? &e0
                                                                         : NULL;
        if (!lo)
            continue;
        const struct hardcases_row **hi = lo == &g0 ? &g1 : &e1;
        if (r->distance == 0)
            *lo = r;
        else if (!*hi || r->distance > (*hi)->distance)
            *hi = r;
    }
    if (!g0 || !g1 || !e0 || !e1 || g0->rays <= g0->rays2 || g1->rays <= g1->rays2)
        return;
    double a0 = (double)(g0->failures - g0->failures2) / (double)(g0->rays - g0->rays2),
           a1 = (double)(g1->failures - g1->failures2) / (double)(g1->rays - g1->rays2);
    size_t k = (size_t)snprintf(x->mechanism, sizeof x->mechanism,
                                "counted, not timed: the grid's Moller-Trumbore loses %llu and "
                                "%llu random rays at 0 and %g (radius 1), and %.2f %% and %.2f "
                                "%% of the rays aimed exactly at a vertex or an edge",
                                (unsigned long long)g0->failures2,
                                (unsigned long long)g1->failures2, g1->distance, 100 * a0,
                                100 * a1);
    if (k < sizeof x->mechanism)
        snprintf(x->mechanism + k, sizeof x->mechanism - k,
                 "; Embree's default test loses %s random rays far away (%.1e at 0, %.1e at "
                 "%g)",
                 e1->rate2 > e0->rate2 ? "more" : "no more", e0->rate2, e1->rate2,
                 e1->distance);
}

/* At each distance and configuration, every fixed epsilon's (acne, leak)
 * is matched by a scaled epsilon with no more of either; holds if so
 * everywhere and a scaled one does strictly better somewhere; partly if
 * matched at all but some points. */
static void hc_offsets(struct report_claim *x, const struct hardcases_row *rows, unsigned n)
{
    unsigned fixed = 0, matched = 0, beaten = 0;
    for (unsigned i = 0; i < n; i++) {
        const struct hardcases_row *f = &rows[i];
        if (strcmp(f->family, "offset") || strcmp(f->offset, "fixed"))
            continue;
        fixed++;
        bool match = false, beat = false;
        for (unsigned j = 0; j < n; j++) {
            const struct hardcases_row *r = &rows[j];
            if (strcmp(r->family, "offset") || strcmp(r->offset, "scaled") ||
                r->distance != f->distance || strcmp(r->tracer, f->tracer) ||
                r->robust != f->robust)
                continue;
            if (r->rate <= f->rate && r->rate2 <= f->rate2) {
                match = true;
                beat |= r->rate < f->rate || r->rate2 < f->rate2;
            }
        }
        matched += match;
        beaten += beat;
    }
    if (!fixed) {
        unmeasured(x, "no offset rows");
        return;
    }
    say(x->measured, sizeof x->measured,
        "of %u (fixed epsilon, distance, configuration) points, %u are matched by a scaled "
        "epsilon with no more acne and no more leaks, %u beaten by one", fixed, matched, beaten);
    decide(x, exact_test(matched == fixed && beaten > 0), exact_test(matched * 2 >= fixed), false,
           0);
}

/* The slowest chunk of extreme rays against the ordinary rays' ns per ray,
 * every configuration: holds if within the bound everywhere; partly if
 * within twice it. */
static void hc_bounded(struct report_claim *x, const struct hardcases_row *rows, unsigned n)
{
    double worst = 0;
    const char *who = "";
    for (unsigned i = 0; i < n; i++) {
        const struct hardcases_row *r = &rows[i];
        if (strcmp(r->family, "extreme") || !r->ours || !(r->control_worst_chunk_ns_per_ray > 0))
            continue;
        double q = r->worst_chunk_ns_per_ray / r->control_worst_chunk_ns_per_ray;
        if (q > worst)
            worst = q, who = r->tracer;
    }
    if (!(worst > 0)) {
        unmeasured(x, "no extreme rows");
        return;
    }
    say(x->measured, sizeof x->measured,
        "slowest chunk of %u extreme rays: at most %.2fx the slowest chunk of as many "
        "ordinary rays (%s); one measurement a configuration", HARDCASES_CHUNK_EXTREME, worst,
        who);
    decide(x, exact_test(worst <= HARDCASES_TIME_BOUND),
           exact_test(worst <= 2 * HARDCASES_TIME_BOUND), false, 0);
}

unsigned judge_hardcases(const struct hardcases_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    struct report_claim *x = claim(
        c, &k, "(ours) watertight: no ray escapes a closed mesh at any distance or scale, "
        "grid, hgrid and bih",
        "escapes with the watertight test, over every representable point (radius >= %.0f "
        "float steps of the centre): holds if none; partly if one or two of the three tracers "
        "have none; does not hold otherwise. Embree's robust mode is shown beside",
        HARDCASES_MIN_ULPS);
    hc_none_fail(x, rows, n, "escape", 1, true);
    x = claim(c, &k, "(ours) watertight: no ray slips through an edge or a vertex two "
              "triangles share",
              "misses and hits on a triangle that does not own the point, watertight test, fan "
              "and regular mesh at distance 0 and 1e4: holds if none; partly if one or two "
              "tracers have none");
    hc_none_fail(x, rows, n, "shared", 1, false);
    x = claim(c, &k, "Moller-Trumbore escapes grow with distance from the origin",
              "escape rate of random-direction rays (those aimed at vertices and edges fail at "
              "any distance) at the farthest representable distance against distance 0, each "
              "tracer of ours and scale: holds if higher in every pair; partly if in some");
    hc_grows(x, rows, n);
    x = claim(c, &k, "the scaled offset has less acne than the fixed one at equal leak",
              "the sweeps against each other: each fixed epsilon's (acne rate, leak rate) at "
              "each distance, tracer and method against the scaled epsilons' there: holds if "
              "for every one a scaled epsilon has no more acne and no more leaks, and for some "
              "one less; partly if for half of them");
    hc_offsets(x, rows, n);
    x = claim(c, &k, "(ours) extreme rays end in bounded time",
              "ns per ray of the slowest chunk of extreme rays over the slowest chunk of as many "
              "ordinary rays on the same scene, grid, hgrid and bih with both methods (one "
              "measurement each): holds if <= %.0fx; partly if <= %.0fx",
              HARDCASES_TIME_BOUND, 2 * HARDCASES_TIME_BOUND);
    hc_bounded(x, rows, n);
    for (int robust = 0; robust < 2; robust++) {
        x = claim(c, &k, robust ? "(ours) extreme rays: a clean miss or the right hit, watertight"
                                : "(ours) extreme rays: a clean miss or the right hit, "
                                  "Moller-Trumbore",
                  "answers unlike the double-precision reference (where it decides) and unclean "
                  "hits (a distance not in (tmin, tmax], a missing or zero-area triangle), grid, "
                  "hgrid and bih: holds if none; partly if one or two tracers have none");
        hc_none_fail(x, rows, n, "extreme", robust, false);
    }
    x = claim(c, &k, "(ours) degenerate geometry: right and clean answers",
              "the same counts over zero-area and needle triangles, a triangle spanning the grid, "
              "100 000 overlapping triangles and a sphere at scale 1e-7, both methods: holds if "
              "none; partly if one or two tracers have none");
    hc_none_fail(x, rows, n, "degenerate", -1, false);
    return k;
}

/* ---- Scaling over scene size (ours) ---- */

static const struct scaling_row *scaling_find(const struct scaling_row *rows, unsigned n,
                                              const char *scene, const char *tracer,
                                              uint32_t tris)
{
    for (unsigned i = 0; i < n; i++)
        if (!strcmp(rows[i].scene, scene) && !strcmp(rows[i].tracer, tracer) &&
            rows[i].tris == tris)
            return &rows[i];
    return NULL;
}

/* The scenes of rows (at most 4), in first-seen order, and each one's
 * sizes in increasing order (at most 16). */
struct scaling_axes {
    const char *scene[4];
    uint32_t size[4][16];
    unsigned nscenes, nsizes[4];
};

static struct scaling_axes scaling_axes(const struct scaling_row *rows, unsigned n)
{
    struct scaling_axes a = {0};
    for (unsigned i = 0; i < n; i++) {
        unsigned s = 0;
        while (s < a.nscenes && strcmp(a.scene[s], rows[i].scene))
            s++;
        if (s == a.nscenes) {
            if (a.nscenes == 4)
                continue;
            a.scene[a.nscenes++] = rows[i].scene;
        }
        unsigned k = 0;
        while (k < a.nsizes[s] && a.size[s][k] < rows[i].tris)
            k++;
        if ((k < a.nsizes[s] && a.size[s][k] == rows[i].tris) || a.nsizes[s] == 16)
            continue;
        memmove(&a.size[s][k + 1], &a.size[s][k], (a.nsizes[s] - k) * sizeof a.size[s][0]);
        a.size[s][k] = rows[i].tris;
        a.nsizes[s]++;
    }
    return a;
}

/* Appends to a claim's measured text. */
static void say_more(char *out, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void say_more(char *out, size_t size, const char *fmt, ...)
{
    size_t m = strlen(out);
    if (m + 1 >= size)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out + m, size - m, fmt, ap);
    va_end(ap);
}

/* A ratio of two per-round ratios measured in different rounds (a / b):
 * its interval is bracketed by those of its terms, and covers at least
 * what both of theirs cover at once (Bonferroni). */
static struct estimate est_quotient(struct estimate a, struct estimate b)
{
    return (struct estimate){a.n < b.n ? a.n : b.n, a.median / b.median, a.lo / b.hi,
                             a.hi / b.lo, fmax(0.0, a.coverage + b.coverage - 1.0)};
}

static const char *const scaling_ours[3] = {"grid", "hgrid", "bih"};

unsigned judge_scaling(const struct scaling_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    const struct scaling_axes ax = scaling_axes(rows, n);
    struct tally tl;

    /* 1. The paper's: the grids build faster than BIH, one thread, every size. */
    struct report_claim *x = claim(
        c, &k, "build: both grids build faster than BIH at every size (§4.2, one thread)",
        "t(bih build) / t(grid build) >= 1 and the same for hgrid, one build thread each as the "
        "paper's PPU, a round each, at every scene and size: holds if all hold; partly if some "
        "do");
    tl = tally_new();
    for (unsigned s = 0; s < ax.nscenes; s++)
        for (unsigned z = 0; z < ax.nsizes[s]; z++) {
            const struct scaling_row *g = scaling_find(rows, n, ax.scene[s], "grid", ax.size[s][z]),
                                     *h = scaling_find(rows, n, ax.scene[s], "hgrid", ax.size[s][z]),
                                     *b = scaling_find(rows, n, ax.scene[s], "bih", ax.size[s][z]);
            if (!g || !h || !b)
                continue;
            struct estimate rg = judge_ratio(&g->build1, &b->build1),
                            rh = judge_ratio(&h->build1, &b->build1);
            tally_add(&tl, at_least(rg, 1.0));
            tally_add(&tl, at_least(rh, 1.0));
            tl.points |= bit(g->point_build1) | bit(h->point_build1) | bit(b->point_build1);
            say_more(x->measured, sizeof x->measured, "%s%s %u k: bih/grid %.2f, bih/hgrid %.2f",
                     *x->measured ? "; " : "", ax.scene[s], ax.size[s][z] / 1000, rg.median,
                     rh.median);
        }
    if (!tl.seen)
        unmeasured(x, "no size has grid, hgrid and bih builds");
    else
        decide(x, tl.all, tl.any, true, tl.points);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "the table's cold builds give the kernel's part of a fresh build (pages provided "
            "and cleared): where it is large, the bytes a build touches decide the order");

    /* 2. Ours: build time linear in the triangles. */
    x = claim(c, &k, "build time grows linearly with the triangles (grid, hgrid, bih; one thread)",
              "median build ms per triangle varies by at most %.1fx across the sizes, for each of "
              "our tracers on each scene: holds if all do; partly if some do (medians of the "
              "rounds: the sizes are timed in different rounds)",
              SCALING_LINEAR);
    bool have = false, every = true, some = false;
    for (unsigned s = 0; s < ax.nscenes; s++)
        for (unsigned t = 0; t < 3; t++) {
            double lo = (double)INFINITY, hi = 0.0;
            unsigned m = 0;
            for (unsigned z = 0; z < ax.nsizes[s]; z++) {
                const struct scaling_row *r =
                    scaling_find(rows, n, ax.scene[s], scaling_ours[t], ax.size[s][z]);
                if (!r || !r->build1.n)
                    continue;
                double per = est_of(&r->build1).median / r->tris;
                lo = fmin(lo, per);
                hi = fmax(hi, per);
                m++;
            }
            if (m < 2)
                continue;
            have = true;
            every &= hi / lo <= SCALING_LINEAR;
            some |= hi / lo <= SCALING_LINEAR;
            say_more(x->measured, sizeof x->measured, "%s%s %s %.2fx", *x->measured ? "; " : "",
                     ax.scene[s], scaling_ours[t], hi / lo);
        }
    if (!have)
        unmeasured(x, "fewer than two sizes");
    else
        decide(x, exact_test(every), exact_test(some), false, 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "per-triangle cost falls where fixed costs (threads, the cell array of up to the "
            "cell limit) are spread over more triangles, and rises where the kernel's page "
            "work or the hierarchy's sub-cells grow faster than the triangles (see the table)");

    /* 3. The paper's §3.8: the cell limit binds on large scenes. */
    x = claim(c, &k, "the local-store bit array's cell limit binds on large scenes (§3.8)",
              "the grid's resolution is cut to the cell limit at the largest size of every "
              "scene: holds if on all; partly if on some (exact)");
    have = false, every = true, some = false;
    for (unsigned s = 0; s < ax.nscenes; s++) {
        if (ax.nsizes[s] < 2)
            continue;
        uint32_t top = ax.size[s][ax.nsizes[s] - 1];
        const struct scaling_row *g = scaling_find(rows, n, ax.scene[s], "grid", top);
        if (!g)
            continue;
        have = true;
        every &= g->cell_limited;
        some |= g->cell_limited;
        say_more(x->measured, sizeof x->measured, "%s%s:", *x->measured ? "; " : "", ax.scene[s]);
        for (unsigned z = 0; z < ax.nsizes[s]; z++) {
            const struct scaling_row *r = scaling_find(rows, n, ax.scene[s], "grid", ax.size[s][z]);
            if (r)
                say_more(x->measured, sizeof x->measured, " %u k %llu cells%s, %.1f tris/cell",
                         r->tris / 1000, (unsigned long long)r->cells,
                         r->cell_limited ? " (limit)" : "", r->tris_per_cell);
        }
    }
    if (!have)
        unmeasured(x, "fewer than two sizes");
    else
        decide(x, exact_test(every), exact_test(some), false, 0);

    /* 4. §3.8: once the limit binds the grid's render time grows, hgrid's much less. */
    x = claim(c, &k,
              "once the limit binds, the grid's render time grows and hgrid's much less (§3.8)",
              "from the last size under the limit (or the smallest) to the largest, the grid's "
              "render time grows >= %.2fx more than hgrid's: (grid/hgrid at the largest) / "
              "(grid/hgrid at the first), each a round each, at depth 0 and 9 on every scene "
              "whose limit binds: holds if all; partly if some",
              SCALING_RECOVERS);
    tl = tally_new();
    have = false;
    for (unsigned s = 0; s < ax.nscenes; s++) {
        if (ax.nsizes[s] < 2)
            continue;
        uint32_t top = ax.size[s][ax.nsizes[s] - 1], first = ax.size[s][0];
        const struct scaling_row *gt = scaling_find(rows, n, ax.scene[s], "grid", top),
                                 *ht = scaling_find(rows, n, ax.scene[s], "hgrid", top);
        if (!gt || !ht || !gt->cell_limited)
            continue;
        for (unsigned z = 0; z + 1 < ax.nsizes[s]; z++) {
            const struct scaling_row *r = scaling_find(rows, n, ax.scene[s], "grid", ax.size[s][z]);
            if (r && !r->cell_limited)
                first = ax.size[s][z];
        }
        const struct scaling_row *gf = scaling_find(rows, n, ax.scene[s], "grid", first),
                                 *hf = scaling_find(rows, n, ax.scene[s], "hgrid", first);
        if (!gf || !hf)
            continue; /* a size without both: left out, as the rule reads both */
        have = true;
        for (int d = 0; d < 2; d++) {
            struct estimate at_top = judge_ratio(d ? &ht->render9 : &ht->render0,
                                                 d ? &gt->render9 : &gt->render0),
                            at_first = judge_ratio(d ? &hf->render9 : &hf->render0,
                                                   d ? &gf->render9 : &gf->render0);
            struct estimate q = est_quotient(at_top, at_first);
            tally_add(&tl, at_least(q, SCALING_RECOVERS));
            say_more(x->measured, sizeof x->measured,
                     "%s%s depth %d, %u k -> %u k: grid/hgrid %.2f -> %.2f (%.2fx)",
                     *x->measured ? "; " : "", ax.scene[s], d ? 9 : 0, first / 1000, top / 1000,
                     at_first.median, at_top.median, q.median);
        }
    }
    if (!have)
        unmeasured(x, "the cell limit does not bind at the largest size of any scene measured");
    else
        decide(x, tl.all, tl.any, true, 0);

    /* 5. The paper's: hgrid recovers where the limit binds. */
    x = claim(c, &k, "where the limit binds, hgrid renders faster than the grid (§3.8)",
              "t(grid) / t(hgrid) >= 1 at the largest size of every scene whose limit binds, "
              "at depth 0 and at depth 9, a round each: holds if all; partly if some");
    tl = tally_new();
    for (unsigned s = 0; s < ax.nscenes; s++) {
        uint32_t top = ax.nsizes[s] ? ax.size[s][ax.nsizes[s] - 1] : 0;
        const struct scaling_row *g = scaling_find(rows, n, ax.scene[s], "grid", top),
                                 *h = scaling_find(rows, n, ax.scene[s], "hgrid", top);
        if (!g || !h || !g->cell_limited)
            continue;
        struct estimate r0 = judge_ratio(&h->render0, &g->render0),
                        r9 = judge_ratio(&h->render9, &g->render9);
        tally_add(&tl, at_least(r0, 1.0));
        tally_add(&tl, at_least(r9, 1.0));
        tl.points |= bit(g->point_render0) | bit(h->point_render0) | bit(g->point_render9) |
                  bit(h->point_render9);
        say_more(x->measured, sizeof x->measured, "%s%s %u k: grid/hgrid %.2f (depth 0), %.2f "
                 "(depth 9)", *x->measured ? "; " : "", ax.scene[s], top / 1000, r0.median,
                 r9.median);
    }
    if (!tl.seen)
        unmeasured(x, "the cell limit does not bind at the largest size of any scene measured");
    else
        decide(x, tl.all, tl.any, true, tl.points);

    /* 6. Ours: threaded builds. */
    unsigned nthreads = n ? rows[0].build_threads : 1;
    x = claim(c, &k, "ours: builds on the run's threads are faster than on one",
              "t(1 thread) / t(%u threads) >= %.1f for grid, hgrid and bih at the largest size "
              "of every scene, a round each: holds if all; partly if all are >= 1.1",
              nthreads, SCALING_THREADS);
    tl = tally_new();
    struct test partly_all = {TRI_TRUE, exact((double)INFINITY), 1.1};
    for (unsigned s = 0; s < ax.nscenes && nthreads > 1; s++) {
        uint32_t top = ax.nsizes[s] ? ax.size[s][ax.nsizes[s] - 1] : 0;
        for (unsigned t = 0; t < 3; t++) {
            const struct scaling_row *r = scaling_find(rows, n, ax.scene[s], scaling_ours[t], top);
            if (!r)
                continue;
            struct estimate q = judge_ratio(&r->buildn, &r->build1);
            tally_add(&tl, at_least(q, SCALING_THREADS));
            partly_all = and_test(partly_all, at_least(q, 1.1));
            tl.points |= bit(r->point_build1) | bit(r->point_buildn);
            say_more(x->measured, sizeof x->measured, "%s%s %u k %s %.2fx",
                     *x->measured ? "; " : "", ax.scene[s], top / 1000, scaling_ours[t], q.median);
        }
    }
    if (nthreads <= 1)
        unmeasured(x, "the run had one build thread");
    else if (!tl.seen)
        unmeasured(x, "no threaded builds");
    else
        decide(x, tl.all, partly_all, true, tl.points);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "the serial parts (the grid's count and layout, the BIH's top levels and node "
            "layout) and the kernel's page work, which threads share, bound the gain");

    /* 7. Ours: hgrid's memory. */
    x = claim(c, &k, "ours: hgrid's structure stays within 1.5x the grid's bytes",
              "bytes(hgrid) / bytes(grid) <= %.1f at the largest size of every scene: holds if "
              "all; partly if some (exact)",
              SCALING_HGRID_BYTES);
    have = false, every = true, some = false;
    const char *detail = "";
    for (unsigned s = 0; s < ax.nscenes; s++) {
        uint32_t top = ax.nsizes[s] ? ax.size[s][ax.nsizes[s] - 1] : 0;
        const struct scaling_row *g = scaling_find(rows, n, ax.scene[s], "grid", top),
                                 *h = scaling_find(rows, n, ax.scene[s], "hgrid", top);
        if (!g || !h || !g->bytes)
            continue;
        have = true;
        double q = (double)h->bytes / (double)g->bytes;
        every &= q <= SCALING_HGRID_BYTES;
        some |= q <= SCALING_HGRID_BYTES;
        if (q > SCALING_HGRID_BYTES)
            detail = h->build_detail ? h->build_detail : "";
        say_more(x->measured, sizeof x->measured, "%s%s %u k: %.1f / %.1f MB = %.2fx",
                 *x->measured ? "; " : "", ax.scene[s], top / 1000, (double)h->bytes / 1e6,
                 (double)g->bytes / 1e6, q);
    }
    if (!have)
        unmeasured(x, "no size has grid and hgrid");
    else
        decide(x, exact_test(every), exact_test(some), false, 0);
    if (x->verdict == REPORT_NOT || x->verdict == REPORT_PARTLY)
        say(x->mechanism, sizeof x->mechanism,
            "a sub-grid holds each triangle in every sub-cell it crosses, each sub-cell's "
            "triangles in whole 4-wide packets (the paper's layout): %s", detail);

    /* 8. Ours: grid build against BIH's and Embree's. */
    x = claim(c, &k, "ours: the grid builds in a third of BIH's time and half of Embree's",
              "t(bih build) / t(grid build) >= %.0f and t(embree build) / t(grid build) >= %.0f, "
              "one thread each, a round each, at every scene and size: holds if all; partly if "
              "the grid is faster than both at every size",
              SCALING_GRID_VS_BIH, SCALING_GRID_VS_EMBREE);
    tl = tally_new();
    partly_all = (struct test){TRI_TRUE, exact((double)INFINITY), 1.0};
    for (unsigned s = 0; s < ax.nscenes; s++)
        for (unsigned z = 0; z < ax.nsizes[s]; z++) {
            const struct scaling_row *g = scaling_find(rows, n, ax.scene[s], "grid", ax.size[s][z]),
                                     *b = scaling_find(rows, n, ax.scene[s], "bih", ax.size[s][z]),
                                     *m = scaling_find(rows, n, ax.scene[s], "embree", ax.size[s][z]);
            if (!g || !b || !m)
                continue;
            struct estimate rb = judge_ratio(&g->build1, &b->build1),
                            rm = judge_ratio(&g->build1, &m->build1);
            tally_add(&tl, and_test(at_least(rb, SCALING_GRID_VS_BIH),
                            at_least(rm, SCALING_GRID_VS_EMBREE)));
            partly_all = and_test(partly_all, and_test(at_least(rb, 1.0), at_least(rm, 1.0)));
            tl.points |= bit(g->point_build1) | bit(b->point_build1) | bit(m->point_build1);
            say_more(x->measured, sizeof x->measured, "%s%s %u k: bih/grid %.2f, embree/grid %.2f",
                     *x->measured ? "; " : "", ax.scene[s], ax.size[s][z] / 1000, rb.median,
                     rm.median);
        }
    if (!tl.seen)
        unmeasured(x, "no size has grid, bih and embree builds");
    else
        decide(x, tl.all, partly_all, true, tl.points);
    (void)tl.any;
    return k;
}

/* ---- simd ---- */

static const struct simd_row *simd_find(const struct simd_row *rows, unsigned n,
                                        const char *scene, const char *tracer, unsigned depth,
                                        unsigned lanes)
{
    for (unsigned i = 0; i < n; i++)
        if (!strcmp(rows[i].scene, scene) && !strcmp(rows[i].tracer, tracer) &&
            rows[i].depth == depth && rows[i].lanes == lanes && rows[i].ms.n)
            return &rows[i];
    return NULL;
}

/* A row's point, or -1 without the row. */
static int simd_point(const struct simd_row *r) { return r ? r->point : -1; }

/* The widest lanes every one of tracers has at this scene and depth, with
 * its 4-lane row (0: none beyond 4). */
static unsigned simd_widest(const struct simd_row *rows, unsigned n, const char *scene,
                            unsigned depth, const char *const *tracers, unsigned nt)
{
    static const unsigned widths[] = {16, 8};
    for (unsigned w = 0; w < 2; w++) {
        bool all = true;
        /* A speed-up needs the 4-lane row it is over. */
        for (unsigned t = 0; t < nt; t++)
            all &= simd_find(rows, n, scene, tracers[t], depth, widths[w]) != NULL &&
                   simd_find(rows, n, scene, tracers[t], depth, 4) != NULL;
        if (all)
            return widths[w];
    }
    return 0;
}

/* The scenes of the rows, in their order. */
static unsigned simd_scenes(const struct simd_row *rows, unsigned n, const char **out)
{
    unsigned k = 0;
    for (unsigned i = 0; i < n; i++) {
        bool seen = false;
        for (unsigned j = 0; j < k; j++)
            seen |= !strcmp(out[j], rows[i].scene);
        if (!seen && k < 8)
            out[k++] = rows[i].scene;
    }
    return k;
}

/* Claim: the packet tracer gains more from width than each single-ray
 * tracer, at depth 0, at the widest width all of them have, every scene. */
static void simd_packets_gain_more(const struct simd_row *rows, unsigned n,
                                   struct report_claim *x, const char *packet,
                                   const char *const *single, unsigned nsingle)
{
    const char *scenes[8];
    unsigned ns = simd_scenes(rows, n, scenes);
    struct tally tl = tally_new();
    for (unsigned s = 0; s < ns; s++) {
        const char *tr[4] = {packet, single[0], nsingle > 1 ? single[1] : single[0]};
        unsigned w = simd_widest(rows, n, scenes[s], 0, tr, 3);
        if (!w)
            continue;
        const struct simd_row *p = simd_find(rows, n, scenes[s], packet, 0, w);
        say_more(x->measured, sizeof x->measured, "%s%s at %u lanes: %s %.2fx", tl.seen ? "; " : "",
                 scenes[s], w, packet, est_of(&p->speedup).median);
        tl.points |= bit(p->point) | bit(simd_point(simd_find(rows, n, scenes[s], packet, 0, 4)));
        for (unsigned k = 0; k < nsingle; k++) {
            const struct simd_row *q = simd_find(rows, n, scenes[s], single[k], 0, w);
            struct estimate r = judge_ratio(&q->speedup, &p->speedup);
            struct test t = at_least(r, 1.0);
            tally_add(&tl, t);
            tl.points |= bit(q->point) |
                         bit(simd_point(simd_find(rows, n, scenes[s], single[k], 0, 4)));
            say_more(x->measured, sizeof x->measured, ", %s %.2fx", single[k],
                     est_of(&q->speedup).median);
        }
    }
    if (!tl.seen)
        unmeasured(x, "no width beyond 4 lanes was measured for all of them (a wide build, or "
                      "Embree's wider instruction sets, missing on this machine)");
    else
        decide(x, tl.all, tl.any, true, tl.points);
}

/* Claim: depth 9 gains less from width than depth 0, for each tracer at
 * its widest, every scene. */
static void simd_deep_gains_less(const struct simd_row *rows, unsigned n, struct report_claim *x,
                                 const char *const *tracers, unsigned nt)
{
    const char *scenes[8];
    unsigned ns = simd_scenes(rows, n, scenes);
    struct tally tl = tally_new();
    for (unsigned s = 0; s < ns; s++)
        for (unsigned t = 0; t < nt; t++) {
            unsigned w0 = simd_widest(rows, n, scenes[s], 0, &tracers[t], 1);
            unsigned w9 = simd_widest(rows, n, scenes[s], 9, &tracers[t], 1);
            unsigned w = w0 < w9 ? w0 : w9;
            if (!w)
                continue;
            const struct simd_row *a = simd_find(rows, n, scenes[s], tracers[t], 0, w),
                                  *b = simd_find(rows, n, scenes[s], tracers[t], 9, w);
            struct estimate r = judge_ratio(&a->speedup, &b->speedup);
            struct test x9 = at_most(r, 1.0);
            tally_add(&tl, x9);
            tl.points |= bit(a->point) | bit(b->point) |
                         bit(simd_point(simd_find(rows, n, scenes[s], tracers[t], 0, 4))) |
                         bit(simd_point(simd_find(rows, n, scenes[s], tracers[t], 9, 4)));
            say_more(x->measured, sizeof x->measured, "%s%s %s at %u: %.2fx / %.2fx",
                     tl.seen > 1 ? "; " : "", scenes[s], tracers[t], w,
                     est_of(&b->speedup).median, est_of(&a->speedup).median);
        }
    if (!tl.seen)
        unmeasured(x, "no width beyond 4 lanes was measured at both depths");
    else
        decide(x, tl.all, tl.any, true, tl.points);
}

/* Claim: tracer at each width is within SIMD_GRID_VS_EMBREE of Embree's
 * single rays at the same width, at depth, every scene. */
static void simd_equal_width(const struct simd_row *rows, unsigned n, struct report_claim *x,
                             const char *tracer, unsigned depth)
{
    const char *scenes[8];
    unsigned ns = simd_scenes(rows, n, scenes);
    struct tally tl = tally_new();
    static const unsigned widths[] = {4, 8, 16};
    for (unsigned s = 0; s < ns; s++)
        for (unsigned w = 0; w < 3; w++) {
            const struct simd_row *g = simd_find(rows, n, scenes[s], tracer, depth, widths[w]),
                                  *m = simd_find(rows, n, scenes[s], "embree", depth, widths[w]);
            if (!g || !m)
                continue;
            struct estimate r = judge_ratio(&g->ms, &m->ms);
            struct test t = at_least(r, SIMD_GRID_VS_EMBREE);
            tally_add(&tl, t);
            tl.points |= bit(g->point) | bit(m->point);
            say_more(x->measured, sizeof x->measured, "%s%s %u lanes (Embree %s): %.2f",
                     tl.seen > 1 ? "; " : "", scenes[s], widths[w], m->isa, r.median);
        }
    if (!tl.seen)
        unmeasured(x, "no width had both this tracer and Embree single rays");
    else
        decide(x, tl.all, tl.any, true, tl.points);
}

unsigned judge_simd(const struct simd_row *rows, unsigned n, struct report_claim *c)
{
    unsigned k = 0;
    static const char *const singles[2] = {"grid", "hgrid"};
    static const char *const ours[3] = {"grid", "hgrid", "bih"};
    static const char *const embrees[2] = {"embree", "embree16"};
    struct report_claim *x = claim(
        c, &k, "packets gain more from width than single rays: our BIH's 16-ray packets against "
               "the streamed grids (depth 0)",
        "speed-up over the 4-wide build, t(4 lanes) / t(W lanes) at the widest W all three have, a "
        "round each: bih's over grid's and over hgrid's >= 1 in every scene: holds if all hold; "
        "partly if some do");
    simd_packets_gain_more(rows, n, x, "bih", singles, 2);
    x = claim(c, &k, "packets gain more from width than single rays: Embree's 16-wide packets "
                     "against its single rays (depth 0)",
              "speed-up over Embree held to sse4.2, at the widest instruction set both ran, a "
              "round each: embree16's over embree's >= 1 in every scene: holds if all hold; "
              "partly if some do");
    const char *one[1] = {"embree"};
    simd_packets_gain_more(rows, n, x, "embree16", one, 1);
    x = claim(c, &k, "secondary rays (depth 9) gain less from width than primary rays (ours)",
              "speed-up over the 4-wide build at depth 9 over that at depth 0, a round each, at "
              "the widest width, <= 1 for grid, hgrid and bih in every scene: holds if all hold; "
              "partly if some do");
    simd_deep_gains_less(rows, n, x, ours, 3);
    x = claim(c, &k, "secondary rays (depth 9) gain less from width than primary rays (Embree)",
              "as the claim before, for embree and embree16 over Embree held to sse4.2");
    simd_deep_gains_less(rows, n, x, embrees, 2);
    for (unsigned d = 0; d < 2; d++) {
        for (unsigned t = 0; t < 2; t++) {
            x = claim(c, &k, "",
                      "t(embree at the same width) / t(%s) >= %.2f, a round each, at every width "
                      "measured (ours at 4, 8, 16 lanes against Embree at sse4.2, avx2, avx512) "
                      "in every scene: holds if all hold; partly if some do",
                      singles[t], SIMD_GRID_VS_EMBREE);
            snprintf(x->claim, sizeof x->claim,
                     "at equal width, the streamed %s is within %.1f of Embree's single rays "
                     "(depth %u)",
                     singles[t], SIMD_GRID_VS_EMBREE, d ? 9u : 0u);
            simd_equal_width(rows, n, x, singles[t], d ? 9 : 0);
        }
    }
    return k;
}

