/* rtbench compare: a run against a baseline (harness/compare.c).
 *
 * A run is one render record: the JSON of `render --json`, or one of the
 * "runs" of `rtbench baseline`; or one row of a figure's or `tiles`' JSON,
 * whose samples are timings and whose numbers are counts (compared only
 * when one worker made them). Runs are matched by scene, tracer and every
 * recorded option both sides have; a side's option the other lacks (an
 * option added since) is named but does not stop the match, and a
 * different worker count refuses it (counters depend on it).
 *
 * Two kinds of metric:
 *  - deterministic: every counter, the rays per depth, rays, shadow rays
 *    and modelled cycles. The runtime counts the same work the same way
 *    every time, so any difference means the work changed; compared
 *    exactly unless a relative tolerance is given.
 *  - timing: render, build and time-to-image in ms, and the render's ratio
 *    against Embree in the same suite. A change counts when the medians
 *    differ by more than the tolerance and a Mann-Whitney U test on the
 *    per-repeat samples says the difference is not noise (p < 0.05); with
 *    fewer than 3 samples a side it is shown as untested and never counts.
 *
 * The functions below are pure (JSON in, findings out) so that
 * tests/test_compare.c can test them on made-up records. */
#ifndef CELLRT_COMPARE_H
#define CELLRT_COMPARE_H

#include <cjson/cJSON.h>
#include <stdbool.h>

#include "cell/err.h"

/* What a comparison tolerates. */
struct compare_opts {
    double counter_tolerance; /* relative, 0 = exact */
    double tolerance;         /* relative change of a timing median that counts (0.05) */
    double alpha;             /* significance of the U test (0.05) */
    bool gate_timing;         /* a timing regression fails the comparison too */
};

/* The default tolerances: counters exact, timings 5 %, alpha 0.05. */
struct compare_opts compare_defaults(void);

/* A metric that moved. */
struct compare_change {
    char metric[64];
    double base, now;
    double p;         /* U test's two-sided p-value; NaN when not tested */
    bool timing;      /* a timing, not a count */
    bool regression;  /* counts against the exit status */
};

#define COMPARE_MAX_CHANGES 64

/* The comparison of one pair of matched runs. */
struct compare_pair {
    char key[160];       /* "forest grid depth 3 160x128 1 worker" */
    unsigned nchanges;
    struct compare_change change[COMPARE_MAX_CHANGES];
    unsigned counters_moved; /* deterministic metrics that moved */
    unsigned counters_same;
    unsigned timing_regressions, timing_improvements;
    char notes[256];     /* options one side lacks, ... */
};

/* Why two runs do not match (NULL when they do): same scene and tracer,
 * equal options where both record them, the same workers. */
const char *compare_mismatch(const cJSON *base, const cJSON *now);

/* Compares matched runs base and now into out. */
void compare_pair(const cJSON *base, const cJSON *now, const struct compare_opts *o,
                  struct compare_pair *out);

/* The two-sided p-value of the Mann-Whitney U test of samples a[0..na-1]
 * against b[0..nb-1] (normal approximation with ties corrected and a
 * continuity correction); NaN when either side has fewer than 3. */
double compare_mann_whitney(const double *a, unsigned na, const double *b, unsigned nb);

/* The runs in a result file's JSON into out (at most max): the object
 * itself when it is a render record, its "runs" when it is a baseline,
 * and each of its rows when it is a figure's or tiles' JSON (made into
 * runs kept in root: see compare_row). Returns their number; 0 when root
 * is none of these. */
unsigned compare_collect(cJSON *root, const cJSON **out, unsigned max);

#endif
