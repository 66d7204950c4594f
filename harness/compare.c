/* rtbench compare: the pure part (compare.h). */
#include "harness/compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/counters.h"
#include "harness/paired.h"

struct compare_opts compare_defaults(void)
{
    return (struct compare_opts){.counter_tolerance = 0.0, .tolerance = 0.05, .alpha = 0.05};
}

static const char *text_of(const cJSON *j, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(j, key);
    return cJSON_IsString(v) ? v->valuestring : NULL;
}

static double number_of(const cJSON *j, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(j, key);
    return cJSON_IsNumber(v) ? v->valuedouble : (double)NAN;
}

/* A render record has a scene, a tracer and its counters. */
static bool is_run(const cJSON *j)
{
    return cJSON_IsObject(j) && text_of(j, "scene") && text_of(j, "tracer") &&
           cJSON_IsObject(cJSON_GetObjectItemCaseSensitive(j, "counters"));
}

/* A row of a figure's or tiles' JSON as a run of its own: the row's
 * fields, with the file's figure, scene, tracer, workers and options where
 * the row lacks them, and "row": true (kept in root, freed with it). */
static cJSON *row_run(cJSON *root, const cJSON *row)
{
    if (!cJSON_IsObject(row))
        return NULL;
    cJSON *r = cJSON_Duplicate(row, true);
    if (!r)
        return NULL;
    cJSON_DeleteItemFromObjectCaseSensitive(r, "row");
    cJSON_AddBoolToObject(r, "row", true);
    static const char *const from_file[] = {"figure", "scene", "tracer", "options"};
    for (size_t i = 0; i < sizeof from_file / sizeof from_file[0]; i++) {
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(root, from_file[i]);
        if (v && !cJSON_GetObjectItemCaseSensitive(r, from_file[i]))
            cJSON_AddItemToObject(r, from_file[i], cJSON_Duplicate(v, true));
    }
    double w = number_of(cJSON_GetObjectItemCaseSensitive(root, "run"), "workers");
    if (isnan(w))
        w = number_of(cJSON_GetObjectItemCaseSensitive(root, "options"), "workers");
    if (!cJSON_GetObjectItemCaseSensitive(r, "workers") && !isnan(w))
        cJSON_AddNumberToObject(r, "workers", w);
    return r;
}

unsigned compare_collect(cJSON *root, const cJSON **out, unsigned max)
{
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(root, "rows");
    if (text_of(root, "figure") && cJSON_IsArray(rows)) {
        cJSON *kept = cJSON_AddArrayToObject(root, "compare_rows");
        unsigned n = 0;
        const cJSON *row;
        cJSON_ArrayForEach(row, rows)
        {
            cJSON *r = row_run(root, row);
            if (!r || !kept)
                return 0;
            cJSON_AddItemToArray(kept, r);
            if (n < max)
                out[n] = r;
            n++;
        }
        return n;
    }
    if (is_run(root)) {
        if (max)
            out[0] = root;
        return 1;
    }
    const cJSON *runs = cJSON_GetObjectItemCaseSensitive(root, "runs");
    if (!cJSON_IsArray(runs))
        return 0;
    unsigned n = 0;
    const cJSON *r;
    cJSON_ArrayForEach(r, runs)
    {
        if (!is_run(r))
            return 0;
        if (n < max)
            out[n] = r;
        n++;
    }
    return n;
}

static double workers_of(const cJSON *run)
{
    double w = number_of(run, "workers");
    return isnan(w) ? number_of(cJSON_GetObjectItemCaseSensitive(run, "options"), "workers") : w;
}

/* Whether a row's text field names the row (a tile shape, a variant)
 * rather than describes what was measured (a build's detail and phases,
 * which carry times). */
static bool names_row(const cJSON *x)
{
    if (!cJSON_IsString(x))
        return false;
    size_t n = strlen(x->string);
    return !(n >= 7 && strcmp(x->string + n - 7, "_detail") == 0) &&
           !(n >= 7 && strcmp(x->string + n - 7, "_phases") == 0);
}

/* Whether a row's number names the row: a depth, an index, a tile's
 * size, a worker count (fig8's rows differ by depth alone). */
static bool keys_row(const cJSON *x)
{
    static const char *const keys[] = {"depth", "index", "tile_w", "tile_h", "workers",
                                       "group", "switch_index", "scene_index", "tracer_index",
                                       "spes", "pattern"};
    if (!cJSON_IsNumber(x))
        return false;
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (strcmp(x->string, keys[i]) == 0)
            return true;
    return false;
}

static bool same_text(const cJSON *a, const cJSON *b, const char *key)
{
    const char *x = text_of(a, key), *y = text_of(b, key);
    return (!x && !y) || (x && y && strcmp(x, y) == 0);
}

const char *compare_mismatch(const cJSON *base, const cJSON *now)
{
    if (cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(base, "row")) !=
        cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(now, "row")))
        return "a figure's row against a render";
    if (!same_text(base, now, "figure"))
        return "another figure";
    if (!same_text(base, now, "scene"))
        return "another scene";
    if (!same_text(base, now, "tracer"))
        return "another tracer";
    /* A row is named by its text fields (a tile shape, a variant, ...). */
    const cJSON *x;
    if (cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(base, "row")))
    {
        cJSON_ArrayForEach(x, base)
        {
            const cJSON *y = cJSON_GetObjectItemCaseSensitive(now, x->string);
            if (!y) /* a field one side lacks (added since) is no key */
                continue;
            if (names_row(x) && !same_text(base, now, x->string))
                return "another row";
            if (keys_row(x) && !cJSON_Compare(x, y, true))
                return "another row";
        }
    }
    double wb = workers_of(base), wn = workers_of(now);
    if (!(wb == wn || (isnan(wb) && isnan(wn))))
        return "another worker count (counters depend on it)";
    const cJSON *ob = cJSON_GetObjectItemCaseSensitive(base, "options"),
                *on = cJSON_GetObjectItemCaseSensitive(now, "options");
    if (!cJSON_IsObject(ob) || !cJSON_IsObject(on))
        return cJSON_IsObject(ob) == cJSON_IsObject(on) ? NULL : "options missing on one side";
    const cJSON *o;
    cJSON_ArrayForEach(o, ob)
    {
        const cJSON *other = cJSON_GetObjectItemCaseSensitive(on, o->string);
        if (other && !cJSON_Compare(o, other, true))
            return "another value of a recorded option";
    }
    return NULL;
}

/* ---- the U test ---- */

struct ranked {
    double v;
    int side;
};

static int cmp_ranked(const void *a, const void *b)
{
    double x = ((const struct ranked *)a)->v, y = ((const struct ranked *)b)->v;
    return (x > y) - (x < y);
}

double compare_mann_whitney(const double *a, unsigned na, const double *b, unsigned nb)
{
    if (na < 3 || nb < 3)
        return (double)NAN;
    unsigned n = na + nb;
    struct ranked *r = malloc(n * sizeof *r);
    if (!r)
        return (double)NAN;
    for (unsigned i = 0; i < na; i++)
        r[i] = (struct ranked){a[i], 0};
    for (unsigned i = 0; i < nb; i++)
        r[na + i] = (struct ranked){b[i], 1};
    qsort(r, n, sizeof *r, cmp_ranked);
    /* Rank sum of a, ties given their mean rank; ties also shrink the variance. */
    double ra = 0.0, ties = 0.0;
    for (unsigned i = 0; i < n;) {
        unsigned j = i;
        while (j < n && r[j].v == r[i].v)
            j++;
        double rank = 0.5 * (double)(i + 1 + j), t = (double)(j - i);
        for (unsigned k = i; k < j; k++)
            if (r[k].side == 0)
                ra += rank;
        ties += t * t * t - t;
        i = j;
    }
    free(r);
    double u = ra - 0.5 * (double)na * (double)(na + 1), mean = 0.5 * (double)na * (double)nb;
    double var = (double)na * (double)nb / 12.0 *
                 ((double)(n + 1) - ties / ((double)n * (double)(n - 1)));
    if (var <= 0.0)
        return 1.0; /* every sample equal */
    double z = (fabs(u - mean) - 0.5) / sqrt(var);
    if (z < 0.0)
        z = 0.0;
    return erfc(z / sqrt(2.0));
}

/* ---- one pair ---- */

static void add_change(struct compare_pair *out, const char *metric, double base, double now,
                       double p, bool timing, bool regression)
{
    if (out->nchanges >= COMPARE_MAX_CHANGES)
        return;
    struct compare_change *c = &out->change[out->nchanges++];
    snprintf(c->metric, sizeof c->metric, "%s", metric);
    c->base = base;
    c->now = now;
    c->p = p;
    c->timing = timing;
    c->regression = regression;
}

static bool moved(double base, double now, double tol)
{
    if (base == now)
        return false;
    return fabs(now - base) > tol * fabs(base);
}

/* A count (a number or an array of them, element by element). */
static void compare_count(const char *name, const cJSON *b, const cJSON *n,
                          const struct compare_opts *o, struct compare_pair *out)
{
    char metric[64];
    if (cJSON_IsArray(b) || cJSON_IsArray(n)) {
        int nb = cJSON_GetArraySize(b), nn = cJSON_GetArraySize(n);
        int len = nb > nn ? nb : nn;
        for (int i = 0; i < len; i++) {
            const cJSON *x = cJSON_GetArrayItem(b, i), *y = cJSON_GetArrayItem(n, i);
            double vb = cJSON_IsNumber(x) ? x->valuedouble : 0.0,
                   vn = cJSON_IsNumber(y) ? y->valuedouble : 0.0;
            snprintf(metric, sizeof metric, "%.50s[%d]", name, i);
            if (moved(vb, vn, o->counter_tolerance)) {
                out->counters_moved++;
                add_change(out, metric, vb, vn, (double)NAN, false, true);
            } else {
                out->counters_same++;
            }
        }
        return;
    }
    double vb = cJSON_IsNumber(b) ? b->valuedouble : (double)NAN,
           vn = cJSON_IsNumber(n) ? n->valuedouble : (double)NAN;
    if (isnan(vb) && isnan(vn))
        return;
    if (isnan(vb) || isnan(vn) || moved(vb, vn, o->counter_tolerance)) {
        out->counters_moved++;
        add_change(out, name, vb, vn, (double)NAN, false, true);
    } else {
        out->counters_same++;
    }
}

/* The per-repeat samples of a timing (KEY_samples), or its one value. */
static unsigned samples_of(const cJSON *run, const char *key, double *v, unsigned max)
{
    char name[64];
    snprintf(name, sizeof name, "%s_samples", key);
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(run, name), *x;
    unsigned n = 0;
    if (cJSON_IsArray(a)) {
        cJSON_ArrayForEach(x, a) if (cJSON_IsNumber(x) && n < max) v[n++] = x->valuedouble;
        return n;
    }
    double one = number_of(run, key);
    if (!isnan(one) && max)
        v[n++] = one;
    return n;
}

#define MAX_SAMPLES 256

/* A timing: moved when the medians differ by more than the tolerance and
 * the U test, where both sides have samples enough, says it is not noise. */
static void compare_timing(const char *key, const cJSON *b, const cJSON *n,
                           const struct compare_opts *o, struct compare_pair *out)
{
    double sb[MAX_SAMPLES], sn[MAX_SAMPLES];
    unsigned nb = samples_of(b, key, sb, MAX_SAMPLES), nn = samples_of(n, key, sn, MAX_SAMPLES);
    if (!nb || !nn)
        return;
    double p = compare_mann_whitney(sb, nb, sn, nn);
    /* The smallest p these sample sizes can give (every sample of one side
     * beyond the other's): if it is not below alpha, the test cannot say
     * anything, and the change is shown as untested (3 against 3 gives
     * 0.081). */
    if (!isnan(p)) {
        double all_apart[MAX_SAMPLES], above[MAX_SAMPLES];
        for (unsigned i = 0; i < nb; i++)
            all_apart[i] = (double)i;
        for (unsigned i = 0; i < nn; i++)
            above[i] = (double)(nb + i);
        if (compare_mann_whitney(all_apart, nb, above, nn) >= o->alpha)
            p = (double)NAN;
    }
    double mb = paired_estimate(sb, nb).median, mn = paired_estimate(sn, nn).median;
    if (!(mb > 0.0) || !moved(mb, mn, o->tolerance))
        return;
    if (!isnan(p) && p >= o->alpha)
        return; /* within the noise of the samples */
    if (isnan(p)) { /* too few samples to tell from noise: shown, never counted */
        add_change(out, key, mb, mn, p, true, false);
        return;
    }
    bool slower = mn > mb;
    if (slower)
        out->timing_regressions++;
    else
        out->timing_improvements++;
    add_change(out, key, mb, mn, p, true, slower && o->gate_timing);
}

/* Beside every counter (rays per depth among them). */
static const char *const deterministic[] = {"rays", "shadow_rays", "modelled_cycles"};
static const char *const timings[] = {"render_ms", "build_ms", "tti_ms", "ratio_vs_embree"};

/* Whether a row's number is a count: a runtime counter, rays, a build's
 * bytes, a modelled number or a counter's value (counter_on, ...). Other
 * numbers (CPU use, hit rates, image errors) are measured or derived. */
static bool is_count(const char *name)
{
    static const char *const counts[] = {"rays", "shadow_rays", "build_bytes", "tiles"};
    for (size_t i = 0; i < sizeof counts / sizeof counts[0]; i++)
        if (strcmp(name, counts[i]) == 0)
            return true;
    if (strncmp(name, "modelled_", 9) == 0 || strncmp(name, "counter_", 8) == 0)
        return true;
    for (unsigned i = 0; i < counters_count(); i++)
        if (strcmp(name, counters_name(i)) == 0)
            return true;
    return false;
}

/* A row: each samples object is a timing; each count (is_count) is
 * compared only when one worker made it (with more, which worker gets
 * which tile, and so the caches' hits, follows the timing). */
static void compare_row(const cJSON *base, const cJSON *now, const struct compare_opts *o,
                        struct compare_pair *out)
{
    size_t m = 0;
    m += (size_t)snprintf(out->key, sizeof out->key, "%s", text_of(base, "figure") ? text_of(base, "figure") : "?");
    const cJSON *x;
    cJSON_ArrayForEach(x, base)
    {
        if (m + 2 >= sizeof out->key)
            break;
        if (names_row(x) && strcmp(x->string, "figure") != 0)
            m += (size_t)snprintf(out->key + m, sizeof out->key - m, " %s", x->valuestring);
        else if (keys_row(x))
            m += (size_t)snprintf(out->key + m, sizeof out->key - m, " %s %g", x->string,
                                  x->valuedouble);
    }
    const bool one_worker = workers_of(base) == 1;
    unsigned skipped = 0;
    cJSON_ArrayForEach(x, base)
    {
        const cJSON *y = cJSON_GetObjectItemCaseSensitive(now, x->string);
        const cJSON *sx = cJSON_GetObjectItemCaseSensitive(x, "samples");
        size_t len = strlen(x->string);
        /* Only times are timings: a speed-up or a gain is better when
         * higher, a load is no timing; they are not compared. */
        bool time = len > 3 && (strcmp(x->string + len - 3, "_ms") == 0 ||
                                strcmp(x->string + len - 3, "_ns") == 0);
        if (cJSON_IsObject(x) && cJSON_IsArray(sx) && time && len < 48) {
            cJSON *a = cJSON_CreateObject(), *b = cJSON_CreateObject();
            char key[64];
            snprintf(key, sizeof key, "%s_samples", x->string);
            cJSON_AddItemToObject(a, key, cJSON_Duplicate(sx, true));
            const cJSON *sy = cJSON_GetObjectItemCaseSensitive(y, "samples");
            if (cJSON_IsArray(sy))
                cJSON_AddItemToObject(b, key, cJSON_Duplicate(sy, true));
            compare_timing(x->string, a, b, o, out);
            cJSON_Delete(a);
            cJSON_Delete(b);
        } else if (cJSON_IsNumber(x) && is_count(x->string)) {
            if (one_worker)
                compare_count(x->string, x, y, o, out);
            else
                skipped++;
        }
    }
    if (skipped)
        snprintf(out->notes, sizeof out->notes,
                 "%u numbers not compared: %g workers make them vary with the schedule",
                 skipped, workers_of(base));
}

void compare_pair(const cJSON *base, const cJSON *now, const struct compare_opts *o,
                  struct compare_pair *out)
{
    memset(out, 0, sizeof *out);
    if (cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(base, "row"))) {
        compare_row(base, now, o, out);
        return;
    }
    snprintf(out->key, sizeof out->key, "%s %s depth %g %gx%g %g worker%s",
             text_of(base, "scene"), text_of(base, "tracer"), number_of(base, "depth"),
             number_of(base, "width"), number_of(base, "height"), workers_of(base),
             workers_of(base) == 1 ? "" : "s");
    for (size_t i = 0; i < sizeof deterministic / sizeof deterministic[0]; i++)
        compare_count(deterministic[i], cJSON_GetObjectItemCaseSensitive(base, deterministic[i]),
                      cJSON_GetObjectItemCaseSensitive(now, deterministic[i]), o, out);
    const cJSON *cb = cJSON_GetObjectItemCaseSensitive(base, "counters"),
                *cn = cJSON_GetObjectItemCaseSensitive(now, "counters"), *x;
    cJSON_ArrayForEach(x, cb)
        compare_count(x->string, x, cJSON_GetObjectItemCaseSensitive(cn, x->string), o, out);
    size_t m0 = 0;
    cJSON_ArrayForEach(x, cn) if (!cJSON_GetObjectItemCaseSensitive(cb, x->string) &&
                                  m0 + 64 < sizeof out->notes)
        m0 += (size_t)snprintf(out->notes + m0, sizeof out->notes - m0, "%snew counter %s",
                               m0 ? "; " : "", x->string);
    for (size_t i = 0; i < sizeof timings / sizeof timings[0]; i++)
        compare_timing(timings[i], base, now, o, out);
    /* Options one side records and the other does not. */
    const cJSON *ob = cJSON_GetObjectItemCaseSensitive(base, "options"),
                *on = cJSON_GetObjectItemCaseSensitive(now, "options");
    size_t m = strlen(out->notes);
    if (!cJSON_IsObject(ob) || !cJSON_IsObject(on))
        return;
    cJSON_ArrayForEach(x, on) if (!cJSON_GetObjectItemCaseSensitive(ob, x->string) &&
                                  m + 64 < sizeof out->notes)
        m += (size_t)snprintf(out->notes + m, sizeof out->notes - m, "%snew option %s",
                              m ? "; " : "", x->string);
    cJSON_ArrayForEach(x, ob) if (!cJSON_GetObjectItemCaseSensitive(on, x->string) &&
                                  m + 64 < sizeof out->notes)
        m += (size_t)snprintf(out->notes + m, sizeof out->notes - m, "%soption %s gone",
                              m ? "; " : "", x->string);
}
