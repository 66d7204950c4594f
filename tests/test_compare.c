/* rtbench compare: the pure comparison on made-up records (matching,
 * counts compared exactly or within a tolerance, timings through the U
 * test, gated or not), then the commands as a user runs them: a baseline
 * compared with itself exits 0; with a count changed it exits 1 and names
 * the counter; a run that matches nothing exits 2 and names its key;
 * verify --min-agreement exits 1 below its share. make test sets RTBENCH. */
#include <criterion/criterion.h>

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/compare.h"
#include "tests/rtbench_run.h"
#include "tests/tmpdir.h"

/* A render record: scene, tracer, workers, two counters, timings. */
static cJSON *record(const char *scene, const char *tracer, double workers, double hits,
                     double loads, const double *ms, unsigned nms)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "scene", scene);
    cJSON_AddStringToObject(j, "tracer", tracer);
    cJSON_AddNumberToObject(j, "workers", workers);
    cJSON_AddNumberToObject(j, "depth", 3);
    cJSON_AddNumberToObject(j, "width", 160);
    cJSON_AddNumberToObject(j, "height", 128);
    cJSON_AddNumberToObject(j, "rays", 1000);
    cJSON_AddNumberToObject(j, "modelled_cycles", 5e6);
    cJSON *c = cJSON_AddObjectToObject(j, "counters");
    cJSON_AddNumberToObject(c, "microcache_hits", hits);
    cJSON_AddNumberToObject(c, "atomic_loads", loads);
    cJSON *rpd = cJSON_AddArrayToObject(c, "rays_per_depth");
    cJSON_AddItemToArray(rpd, cJSON_CreateNumber(800));
    cJSON_AddItemToArray(rpd, cJSON_CreateNumber(200));
    cJSON *o = cJSON_AddObjectToObject(j, "options");
    cJSON_AddBoolToObject(o, "no_microcache", false);
    cJSON_AddNumberToObject(o, "workers", workers);
    cJSON *s = cJSON_AddArrayToObject(j, "render_ms_samples");
    for (unsigned i = 0; i < nms; i++)
        cJSON_AddItemToArray(s, cJSON_CreateNumber(ms[i]));
    return j;
}

static const double steady[] = {10.0, 10.2, 9.9, 10.1, 10.0};

Test(compare, identical_records_match_and_nothing_moves)
{
    cJSON *a = record("eye", "grid", 1, 500, 900, steady, 5), *b = cJSON_Duplicate(a, true);
    cr_assert_null(compare_mismatch(a, b));
    struct compare_pair p;
    compare_pair(a, b, &(struct compare_opts){.tolerance = 0.05, .alpha = 0.05}, &p);
    cr_assert_eq(p.nchanges, 0u, "nothing moved, got %u changes", p.nchanges);
    cr_assert_eq(p.counters_moved, 0u);
    cr_assert_eq(p.counters_same, 6u, "rays, cycles, both counters and both depths: %u",
                 p.counters_same);
    cJSON_Delete(a);
    cJSON_Delete(b);
}

Test(compare, a_changed_counter_is_caught_and_named)
{
    cJSON *a = record("eye", "grid", 1, 500, 900, steady, 5),
          *b = record("eye", "grid", 1, 0, 1400, steady, 5);
    struct compare_pair p;
    struct compare_opts o = compare_defaults();
    compare_pair(a, b, &o, &p);
    cr_assert_eq(p.counters_moved, 2u);
    bool hits = false, loads = false;
    for (unsigned i = 0; i < p.nchanges; i++) {
        hits |= strcmp(p.change[i].metric, "microcache_hits") == 0 && p.change[i].base == 500 &&
                p.change[i].now == 0 && p.change[i].regression;
        loads |= strcmp(p.change[i].metric, "atomic_loads") == 0 && p.change[i].regression;
    }
    cr_assert(hits && loads, "both counters are named, with their values, as regressions");
    cJSON_Delete(a);
    cJSON_Delete(b);
}

Test(compare, one_count_more_is_a_change_unless_a_tolerance_allows_it)
{
    cJSON *a = record("eye", "grid", 1, 500, 900, steady, 5),
          *b = record("eye", "grid", 1, 501, 900, steady, 5);
    struct compare_pair p;
    struct compare_opts o = compare_defaults();
    compare_pair(a, b, &o, &p);
    cr_assert_eq(p.counters_moved, 1u, "exact by default");
    o.counter_tolerance = 0.01;
    compare_pair(a, b, &o, &p);
    cr_assert_eq(p.counters_moved, 0u, "0.2 %% is within a 1 %% tolerance");
    cJSON_Delete(a);
    cJSON_Delete(b);
}

Test(compare, rays_per_depth_are_compared_depth_by_depth)
{
    cJSON *a = record("eye", "grid", 1, 500, 900, steady, 5), *b = cJSON_Duplicate(a, true);
    cJSON *rpd = cJSON_GetObjectItem(cJSON_GetObjectItem(b, "counters"), "rays_per_depth");
    cJSON_ReplaceItemInArray(rpd, 1, cJSON_CreateNumber(201));
    struct compare_pair p;
    struct compare_opts o = compare_defaults();
    compare_pair(a, b, &o, &p);
    cr_assert_eq(p.counters_moved, 1u);
    cr_assert_str_eq(p.change[0].metric, "rays_per_depth[1]");
    cJSON_Delete(a);
    cJSON_Delete(b);
}

Test(compare, workers_scene_tracer_and_options_refuse_a_match_by_name)
{
    cJSON *a = record("eye", "grid", 1, 500, 900, steady, 5);
    cJSON *w = record("eye", "grid", 2, 500, 900, steady, 5),
          *s = record("forest", "grid", 1, 500, 900, steady, 5),
          *t = record("eye", "bih", 1, 500, 900, steady, 5),
          *o = record("eye", "grid", 1, 500, 900, steady, 5);
    cJSON_ReplaceItemInObject(cJSON_GetObjectItem(o, "options"), "no_microcache",
                              cJSON_CreateTrue());
    cr_assert(strstr(compare_mismatch(a, w), "worker"));
    cr_assert(strstr(compare_mismatch(a, s), "scene"));
    cr_assert(strstr(compare_mismatch(a, t), "tracer"));
    cr_assert(strstr(compare_mismatch(a, o), "option"));
    /* An option only one side records (added since) does not stop it. */
    cJSON *n = cJSON_Duplicate(a, true);
    cJSON_AddBoolToObject(cJSON_GetObjectItem(n, "options"), "new_switch", false);
    cr_assert_null(compare_mismatch(a, n));
    struct compare_pair p;
    struct compare_opts d = compare_defaults();
    compare_pair(a, n, &d, &p);
    cr_assert(strstr(p.notes, "new option new_switch"), "and is named: %s", p.notes);
    cJSON *all[] = {a, w, s, t, o, n};
    for (unsigned i = 0; i < 6; i++)
        cJSON_Delete(all[i]);
}

Test(compare, mann_whitney_matches_the_normal_approximation)
{
    const double a[] = {1, 2, 3, 4, 5}, b[] = {6, 7, 8, 9, 10};
    /* U = 0, mean 12.5, sd sqrt(25 * 11 / 12): z = 12 / 4.787, p = 0.0122
     * (scipy.stats.mannwhitneyu, method "asymptotic", with continuity). */
    cr_assert_float_eq(compare_mann_whitney(a, 5, b, 5), 0.01219, 2e-4);
    cr_assert_float_eq(compare_mann_whitney(b, 5, a, 5), 0.01219, 2e-4, "two-sided");
    cr_assert_float_eq(compare_mann_whitney(a, 5, a, 5), 1.0, 1e-12, "the same samples");
    const double same[] = {2, 2, 2};
    cr_assert_float_eq(compare_mann_whitney(same, 3, same, 3), 1.0, 1e-12, "all tied");
    cr_assert(isnan(compare_mann_whitney(a, 2, b, 5)), "too few to test");
}

Test(compare, a_slower_median_counts_only_past_the_tolerance_and_the_noise)
{
    const double slow[] = {12.0, 12.1, 11.9, 12.2, 12.0}, noisy[] = {8, 14, 9, 13, 10.6};
    cJSON *a = record("eye", "grid", 1, 500, 900, steady, 5),
          *b = record("eye", "grid", 1, 500, 900, slow, 5),
          *c = record("eye", "grid", 1, 500, 900, noisy, 5);
    struct compare_pair p;
    struct compare_opts o = compare_defaults();
    compare_pair(a, b, &o, &p);
    cr_assert_eq(p.timing_regressions, 1u, "20 %% slower, every sample: a regression");
    cr_assert_eq(p.nchanges, 1u);
    cr_assert(!p.change[0].regression, "reported, not gated, by default");
    o.gate_timing = true;
    compare_pair(a, b, &o, &p);
    cr_assert(p.change[0].regression, "gated with --gate-timing");
    compare_pair(a, c, &o, &p);
    cr_assert_eq(p.timing_regressions, 0u, "a 6 %% slower median within noise is no change");
    o.tolerance = 0.25;
    compare_pair(a, b, &o, &p);
    cr_assert_eq(p.timing_regressions, 0u, "20 %% is within a 25 %% tolerance");
    cJSON_Delete(a);
    cJSON_Delete(b);
    cJSON_Delete(c);
}

Test(compare, collect_reads_a_render_record_or_a_baselines_runs)
{
    cJSON *a = record("eye", "grid", 1, 500, 900, steady, 5);
    const cJSON *out[4];
    cr_assert_eq(compare_collect(a, out, 4), 1u);
    cJSON *base = cJSON_CreateObject(), *runs = cJSON_AddArrayToObject(base, "runs");
    cJSON_AddItemToArray(runs, cJSON_Duplicate(a, true));
    cJSON_AddItemToArray(runs, cJSON_Duplicate(a, true));
    cr_assert_eq(compare_collect(base, out, 4), 2u);
    cJSON *other = cJSON_CreateObject();
    cJSON_AddStringToObject(other, "figure", "fig3");
    cr_assert_eq(compare_collect(other, out, 4), 0u, "a figure's JSON is not read");
    cJSON_Delete(a);
    cJSON_Delete(base);
    cJSON_Delete(other);
}

/* ---- as a user runs it ---- */

static char out[1 << 18], err[1 << 16];

static char *slurp_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    cr_assert_not_null(f, "%s", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    cr_assert_eq(fread(s, 1, (size_t)n, f), (size_t)n);
    s[n] = '\0';
    fclose(f);
    return s;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f);
    fputs(text, f);
    fclose(f);
}

/* Each test below gets a folder (root) with one baseline of the suite in
 * root/base (about 5 s), removed after it. */
static char root[512], suite_dir[600];

static void suite_make(void)
{
    tmpdir_make(root, sizeof root, "compare");
    tmpdir_path(suite_dir, sizeof suite_dir, root, "base");
    char args[700];
    snprintf(args, sizeof args, "baseline --repeats 3 --out %s", suite_dir);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "baseline: exit %d (%s)", rc, err);
}

static void suite_remove(void) { tmpdir_remove(root); }

/* root/name in out. */
static void in_root(char *out_path, size_t size, const char *name)
{
    tmpdir_path(out_path, size, root, name);
}

Test(compare_cmd, a_baseline_against_a_second_run_of_the_suite_exits_0, .init = suite_make,
     .fini = suite_remove, .timeout = 240)
{
    char now[1200], args[2600];
    in_root(now, sizeof now, "again");
    snprintf(args, sizeof args, "baseline --repeats 3 --out %s", now);
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 0, "%s", err);
    snprintf(args, sizeof args, "compare %s %s", suite_dir, now);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "exit %d: %s %s", rc, out, err);
    cr_assert(strstr(out, "15 runs compared, 0 regressions"), "%s", out);
}

Test(compare_cmd, no_microcache_forced_into_the_key_exits_1_naming_the_counters,
     .init = suite_make, .fini = suite_remove, .timeout = 240)
{
    char now[1200], args[2600];
    in_root(now, sizeof now, "nomc");
    snprintf(args, sizeof args, "baseline --repeats 3 --no-microcache --out %s", now);
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 0, "%s", err);
    char file[1300];
    snprintf(file, sizeof file, "%s/baseline.json", now);
    /* As if the switch had been lost from the code: same key, other work. */
    char *text = slurp_file(file);
    cJSON *j = cJSON_Parse(text);
    free(text);
    cr_assert_not_null(j);
    cJSON *run;
    cJSON_ArrayForEach(run, cJSON_GetObjectItem(j, "runs"))
        cJSON_ReplaceItemInObject(cJSON_GetObjectItem(run, "options"), "no_microcache",
                                  cJSON_CreateFalse());
    text = cJSON_Print(j);
    write_file(file, text);
    free(text);
    cJSON_Delete(j);
    snprintf(args, sizeof args, "compare %s %s", suite_dir, now);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 1, "exit %d: %.3000s %s", rc, out, err);
    cr_assert(strstr(out, "microcache_hits") && strstr(out, "REGRESSION"), "%.3000s", out);
    cr_assert(strstr(err, "regressions"), "%s", err);
}

Test(compare_cmd, a_run_that_matches_nothing_exits_2_naming_its_key, .init = suite_make,
     .fini = suite_remove, .timeout = 240)
{
    char one[1200], args[2600];
    in_root(one, sizeof one, "render.json");
    snprintf(args, sizeof args,
             "render --scene eye --tracer grid --width 160 --height 128 --depth 3 --workers 2 "
             "--json");
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 0, "%s", err);
    write_file(one, out);
    snprintf(args, sizeof args, "compare %s %s", suite_dir, one);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2, "exit %d: %s", rc, err);
    cr_assert(strstr(err, "eye grid") && strstr(err, "worker"), "names key and reason: %s", err);
    snprintf(args, sizeof args, "compare %s", suite_dir);
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 2, "needs two");
    snprintf(args, sizeof args, "compare %s /nonexistent/x", suite_dir);
    rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2);
    cr_assert(strstr(err, "/nonexistent/x"), "%s", err);
}

Test(verify_cmd, min_agreement_exits_1_below_its_share_and_0_at_it, .timeout = 120)
{
    /* An offset of 1e-12 is far too small: secondary rays start on their
     * own surface, and whether they re-hit it at t ~ 0 depends on each
     * tracer's arithmetic, so about 1 % of the rays disagree, the same
     * rays every time. */
    static const char base[] = "verify --scene spherebox:tris=4000 --tracer grid --width 64 "
                               "--height 48 --depth 2 --offset fixed --offset-eps 1e-12";
    char args[512];
    snprintf(args, sizeof args, "%s --json", base);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "exit %d: %s", rc, err);
    cJSON *j = cJSON_Parse(out);
    cr_assert_not_null(j);
    double agreement = cJSON_GetObjectItem(j, "agreement")->valuedouble;
    cr_assert(!cJSON_GetObjectItem(j, "worst_file"), "no worst file unasked");
    cJSON_Delete(j);
    cr_assert(agreement > 0.9 && agreement < 0.999, "some rays disagree: %g", agreement);
    snprintf(args, sizeof args, "%s --min-agreement 0.999", base);
    rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 1, "below the share: exit %d: %s", rc, err);
    cr_assert(strstr(err, "--min-agreement 0.999") && strstr(err, "disagree"), "%s", err);
    snprintf(args, sizeof args, "%s --min-agreement %.9f", base, agreement - 1e-6);
    rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "at the share: exit %d: %s", rc, err);
    snprintf(args, sizeof args, "%s --min-agreement 1.5", base);
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 2, "out of range");
}

/* Writes the suite's baseline.json again as if commit `commit` had made it. */
static void as_commit(const char *from, const char *to, const char *commit)
{
    char *text = slurp_file(from);
    cJSON *j = cJSON_Parse(text);
    free(text);
    cr_assert_not_null(j);
    cJSON *run;
    cJSON_ArrayForEach(run, cJSON_GetObjectItem(j, "runs"))
        cJSON_ReplaceItemInObject(cJSON_GetObjectItem(run, "provenance"), "commit",
                                  cJSON_CreateString(commit));
    text = cJSON_Print(j);
    write_file(to, text);
    free(text);
    cJSON_Delete(j);
}

static unsigned count_lines(const char *text)
{
    unsigned n = 0;
    for (const char *p = text; *p; p++)
        n += *p == '\n';
    return n;
}

Test(track, appends_a_line_per_run_and_commit_and_trend_plots_them, .init = suite_make,
     .fini = suite_remove, .timeout = 240)
{
    char base[1200], a[1300], b[1300], hist[1300], out2[1300], args[4200];
    snprintf(base, sizeof base, "%s/baseline.json", suite_dir);
    in_root(a, sizeof a, "c1.json");
    in_root(b, sizeof b, "c2.json");
    in_root(hist, sizeof hist, "history.jsonl");
    in_root(out2, sizeof out2, "trend");
    as_commit(base, a, "c1");
    as_commit(base, b, "c2");
    snprintf(args, sizeof args, "track --history %s %s", hist, a);
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 0, "%s", err);
    snprintf(args, sizeof args, "track --history %s %s", hist, b);
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 0, "%s", err);
    char *text = slurp_file(hist);
    cr_assert_eq(count_lines(text), 30u, "15 runs of two commits, the first kept: %u",
                 count_lines(text));
    char *first = strchr(text, '\n');
    *first = '\0';
    cJSON *line = cJSON_Parse(text);
    cr_assert_not_null(line);
    cr_assert_str_eq(cJSON_GetObjectItem(line, "commit")->valuestring, "c1");
    cr_assert(cJSON_GetObjectItem(line, "cpu"), "keyed by CPU too");
    cr_assert_eq(cJSON_GetArraySize(cJSON_GetObjectItem(line, "render_ms")), 3,
                 "the rounds' samples");
    cJSON_Delete(line);
    free(text);

    snprintf(args, sizeof args, "trend --history %s --out %s", hist, out2);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "exit %d: %s", rc, err);
    char csv[1400];
    snprintf(csv, sizeof csv, "%s/trend.csv", out2);
    text = slurp_file(csv);
    cr_assert(strstr(text, "\n1,c2,forest,bih,forest bih,"), "commit c2 is the second: %.400s",
              text);
    free(text);
    snprintf(csv, sizeof csv, "%s/trend_modelled.png", out2);
    text = slurp_file(csv);
    cr_assert(memcmp(text, "\x89PNG", 4) == 0, "a PNG");
    free(text);

    /* A broken history is bad input, named by its line; the history stays. */
    FILE *f = fopen(hist, "a");
    fputs("{not json\n", f);
    fclose(f);
    rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2, "exit %d: %s", rc, err);
    cr_assert(strstr(err, ":31:"), "names the line: %s", err);
}

/* A figure's JSON: run.workers, two rows (a samples object, a count, a
 * measured share, a text naming the row and a detail that does not). */
static cJSON *figure_json(double workers, double hits)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "figure", "fig3");
    cJSON_AddStringToObject(j, "scene", "eye");
    cJSON_AddNumberToObject(cJSON_AddObjectToObject(j, "run"), "workers", workers);
    cJSON *rows = cJSON_AddArrayToObject(j, "rows");
    static const char *const tiles[] = {"8x8", "32x32"};
    for (int i = 0; i < 2; i++) {
        cJSON *r = cJSON_CreateObject();
        cJSON_AddStringToObject(r, "tile", tiles[i]);
        cJSON_AddStringToObject(r, "build_detail", i ? "12 ms" : "13 ms");
        cJSON *ms = cJSON_AddObjectToObject(r, "render_ms");
        cJSON_AddItemToObject(ms, "samples", cJSON_CreateDoubleArray(steady, 5));
        cJSON_AddNumberToObject(r, "microcache_hits", hits + i);
        cJSON_AddNumberToObject(r, "cpu_util", 1.9 + 0.01 * hits);
        cJSON_AddItemToArray(rows, r);
    }
    return j;
}

Test(compare, a_figures_rows_match_by_their_names_and_compare_counts_of_one_worker)
{
    cJSON *a = figure_json(1, 100), *b = figure_json(1, 100), *c = figure_json(1, 120),
          *d = figure_json(2, 100), *e = figure_json(2, 120);
    const cJSON *ra[4], *rb[4], *rc[4], *rd[4], *re[4];
    cr_assert_eq(compare_collect(a, ra, 4), 2u, "a run a row");
    compare_collect(b, rb, 4);
    compare_collect(c, rc, 4);
    compare_collect(d, rd, 4);
    compare_collect(e, re, 4);
    cr_assert_null(compare_mismatch(ra[0], rb[0]), "same tile: the detail is no key");
    cr_assert(strstr(compare_mismatch(ra[0], rb[1]), "row"), "8x8 is not 32x32");
    struct compare_pair p;
    struct compare_opts o = compare_defaults();
    compare_pair(ra[1], rb[1], &o, &p);
    cr_assert_eq(p.nchanges, 0u);
    cr_assert_eq(p.counters_same, 1u, "the hits are a count; CPU use is not");
    cr_assert(strstr(p.key, "fig3") && strstr(p.key, "32x32"), "%s", p.key);
    compare_pair(ra[1], rc[1], &o, &p);
    cr_assert_eq(p.counters_moved, 1u, "one worker: the hits must repeat");
    compare_pair(rd[1], re[1], &o, &p);
    cr_assert_eq(p.counters_moved, 0u, "two workers: not compared");
    cr_assert(strstr(p.notes, "not compared"), "and said so: %s", p.notes);
    cJSON *all[] = {a, b, c, d, e};
    for (unsigned i = 0; i < 5; i++)
        cJSON_Delete(all[i]);
}

Test(compare, three_samples_a_side_cannot_be_significant_so_a_change_shows_untested)
{
    const double a3[] = {1.1, 1.0, 1.2}, b3[] = {9.1, 9.0, 9.2};
    cJSON *a = record("eye", "grid", 1, 500, 900, a3, 3), *b = record("eye", "grid", 1, 500, 900, b3, 3);
    struct compare_pair p;
    struct compare_opts o = compare_defaults();
    compare_pair(a, b, &o, &p);
    cr_assert_eq(p.nchanges, 1u, "a 8x slowdown is shown, not hidden by a test that cannot decide");
    cr_assert(isnan(p.change[0].p), "as untested (3 against 3 reaches p 0.081 at best)");
    cJSON_Delete(a);
    cJSON_Delete(b);
}

Test(compare, figure_rows_are_keyed_by_their_depth_too)
{
    cJSON *f = cJSON_CreateObject();
    cJSON_AddStringToObject(f, "figure", "fig8");
    cJSON *rows = cJSON_AddArrayToObject(f, "rows");
    for (int d = 0; d < 2; d++) {
        cJSON *r = cJSON_CreateObject();
        cJSON_AddStringToObject(r, "tracer", "grid");
        cJSON_AddNumberToObject(r, "depth", d);
        cJSON_AddNumberToObject(r, "rays", 100 * (d + 1));
        cJSON_AddItemToArray(rows, r);
    }
    cJSON *g = cJSON_Duplicate(f, true);
    const cJSON *rf[2], *rg[2];
    compare_collect(f, rf, 2);
    compare_collect(g, rg, 2);
    cr_assert_null(compare_mismatch(rf[1], rg[1]));
    cr_assert(strstr(compare_mismatch(rf[0], rg[1]), "row"), "depth 0 is not depth 1");
    cJSON_Delete(f);
    cJSON_Delete(g);
}

/* Names from a history go into gnuplot scripts only as safe text: a commit
 * or CPU with backticks (which gnuplot would run) runs nothing. */
Test(track, trend_runs_nothing_a_history_names, .init = suite_make, .fini = suite_remove,
     .timeout = 120)
{
    char hist[1300], dir[1300], mark[1300], args[4000];
    in_root(hist, sizeof hist, "evil.jsonl");
    in_root(dir, sizeof dir, "evil-trend");
    in_root(mark, sizeof mark, "ran");
    char line[6000];
    snprintf(line, sizeof line,
             "{\"commit\":\"'`touch %s`'\",\"date\":\"d\",\"cpu\":\"X`touch %s`\",\"scene\":"
             "\"eye\",\"tracer\":\"grid\",\"modelled_cycles\":5,\"embree_max_isa\":\"`touch "
             "%s`\",\"render_ms\":[1,2,3],\"ratio_vs_embree\":[1,1,1]}\n",
             mark, mark, mark);
    write_file(hist, line);
    snprintf(args, sizeof args, "trend --history %s --out %s", hist, dir);
    rtbench_run(args, out, sizeof out, err, sizeof err);
    FILE *f = fopen(mark, "r");
    cr_assert_null(f, "gnuplot ran a command from the history");
}
