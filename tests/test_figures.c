/* rtbench figures and rtbench tiles, run as a user runs them: one small
 * figure (Fig. 5, --quick) into a fresh folder, then the files it wrote are
 * read back: the CSV's provenance line, columns and rows, the PNG (magic
 * bytes) and SVG, the JSON with its provenance, and the Fig. 5 section of
 * REPORT.md with its verdict. A bad --only name is a usage error (exit 2)
 * that names it and writes nothing. The ablations' pairs are timed as the
 * run's --pairs says. make test sets RTBENCH to the binary. */
#include <criterion/criterion.h>

#include <cjson/cJSON.h>
#include <math.h>
#include <sched.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tests/rtbench_run.h"

/* The whole file (malloc'd, NUL-terminated), its size in *size; fails the test if missing. */
static char *slurp(const char *dir, const char *name, size_t *size)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "rb");
    cr_assert_not_null(f, "%s was not written", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    cr_assert_geq(n, 0);
    char *buf = malloc((size_t)n + 1);
    cr_assert_not_null(buf);
    cr_assert_eq(fread(buf, 1, (size_t)n, f), (size_t)n);
    buf[n] = '\0';
    fclose(f);
    if (size)
        *size = (size_t)n;
    return buf;
}

static void remove_tree(const char *dir)
{
    char cmd[1100];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_assert_eq(system(cmd), 0);
}

static unsigned count_fields(const char *line, size_t len)
{
    unsigned n = 1;
    for (size_t i = 0; i < len; i++)
        n += line[i] == ',';
    return n;
}

Test(figures, quick_fig5_writes_csv_json_plots_and_its_report_section, .timeout = 120)
{
    char dir[] = "/tmp/rtbench-figures-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    static char out[1 << 16], err[1 << 16];
    char args[256];
    snprintf(args, sizeof args, "figures --quick --only fig5 --out %s", dir);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "rtbench %s: exit %d (stderr: %s)", args, rc, err);
    cr_assert(strstr(err, "fig5"), "a progress line names the figure: %s", err);

    /* CSV: provenance line, options line, the header, one row per depth 0..8. */
    char *csv = slurp(dir, "fig5_rays_per_depth.csv", NULL);
    cr_assert(strncmp(csv, "# commit ", 9) == 0, "provenance first: %.80s", csv);
    cr_assert(strstr(csv, "cpu "), "the provenance names the CPU");
    char *options = strchr(csv, '\n');
    cr_assert_not_null(options);
    options++;
    cr_assert(strncmp(options, "# options {", 11) == 0, "the options second: %.80s", options);
    cr_assert(strstr(options, "\"width\":320"), "with the figure's own size: %.200s", options);
    cr_assert(strstr(options, "\"no_microcache\":false"), "and every switch: %.200s", options);
    char *header = strchr(options, '\n');
    cr_assert_not_null(header);
    header++;
    static const char want[] = "depth,spherebox_rays,eye_rays,forest_rays,spherebox_share,"
                               "eye_share,forest_share,spherebox_bih_lanes,eye_bih_lanes,"
                               "forest_bih_lanes\n";
    cr_assert(strncmp(header, want, strlen(want)) == 0, "header: %.200s", header);
    unsigned rows = 0;
    double share_sum[3] = {0};
    for (char *line = header + strlen(want); *line;) {
        char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        cr_assert_eq(count_fields(line, len), 10, "row %u: %.*s", rows, (int)len, line);
        unsigned depth;
        unsigned long long r0, r1, r2;
        double s0, s1, s2;
        cr_assert_eq(sscanf(line, "%u,%llu,%llu,%llu,%lf,%lf,%lf", &depth, &r0, &r1, &r2, &s0,
                            &s1, &s2),
                     7, "row %u: %.*s", rows, (int)len, line);
        cr_assert_eq(depth, rows, "rows are depths 0, 1, ...");
        share_sum[0] += s0, share_sum[1] += s1, share_sum[2] += s2;
        rows++;
        line += len + (end ? 1 : 0);
    }
    cr_assert_eq(rows, 9, "depths 0..8");
    for (int i = 0; i < 3; i++)
        cr_assert_float_eq(share_sum[i], 1.0, 1e-4, "the shares of scene %d sum to 1", i);
    free(csv);

    /* The plot: a real PNG and an SVG. */
    size_t n = 0;
    char *png = slurp(dir, "fig5_rays_per_depth.png", &n);
    cr_assert_gt(n, 1000, "the PNG has content (%zu bytes)", n);
    cr_assert(memcmp(png, "\x89PNG\r\n\x1a\n", 8) == 0, "PNG magic bytes");
    free(png);
    char *svg = slurp(dir, "fig5_rays_per_depth.svg", &n);
    cr_assert_gt(n, 1000);
    cr_assert(strstr(svg, "<svg"), "an SVG document");
    free(svg);
    free(slurp(dir, "fig5_rays_per_depth.gp", NULL)); /* the script stays for reruns */

    /* JSON with provenance, options and a row per depth. */
    char *text = slurp(dir, "fig5_rays_per_depth.json", NULL);
    cJSON *j = cJSON_Parse(text);
    cr_assert_not_null(j, "the JSON parses");
    cJSON *prov = cJSON_GetObjectItem(j, "provenance");
    cr_assert(cJSON_IsObject(prov));
    cr_assert(cJSON_IsString(cJSON_GetObjectItem(prov, "commit")));
    cr_assert(cJSON_IsString(cJSON_GetObjectItem(prov, "cpu")));
    cr_assert(cJSON_IsString(cJSON_GetObjectItem(prov, "flags")));
    cr_assert(cJSON_IsString(cJSON_GetObjectItem(prov, "embree_version")));
    cr_assert_eq(cJSON_GetObjectItem(j, "schema_version")->valueint, 2);
    cJSON *depths = cJSON_GetObjectItem(j, "rows");
    cr_assert_eq(cJSON_GetArraySize(depths), 9, "a row per depth");
    cJSON *d0 = cJSON_GetArrayItem(depths, 0);
    cr_assert(cJSON_IsNumber(cJSON_GetObjectItem(d0, "spherebox_rays")));
    cr_assert_gt(cJSON_GetObjectItem(d0, "forest_share")->valuedouble, 0.5,
                 "forest's rays are mostly primary");
    cr_assert(cJSON_IsObject(cJSON_GetObjectItem(j, "options")));
    cJSON_Delete(j);
    free(text);

    /* REPORT.md: the header, the Fig. 5 section with its plot and a verdict. */
    char *report = slurp(dir, "REPORT.md", NULL);
    cr_assert(strstr(report, "modelled"), "the header says what is modelled");
    cr_assert(strstr(report, "| commit |"), "the header names the commit");
    char *sec = strstr(report, "## Fig. 5");
    cr_assert_not_null(sec, "a Fig. 5 section");
    cr_assert(strstr(sec, "(fig5_rays_per_depth.png)"), "the section shows the plot");
    cr_assert(strstr(sec, "§4.1"), "the section quotes the paper with its section");
    cr_assert(strstr(sec, "**Verdict: "), "the section has a verdict");
    cr_assert(strstr(sec, "of 4 claims decided)"), "from its four claims");
    cr_assert(strstr(sec, "| claim | rule (in code) | measured | interval (rounds) | verdict |"),
              "each claim beside its rule, numbers and interval");
    const char *row = strstr(report, "| [Fig. 5: share of rays per recursion depth](#fig5) | ");
    cr_assert_not_null(row, "the summary lists Fig. 5");
    cr_assert(strncmp(row + strlen("| [Fig. 5: share of rays per recursion depth](#fig5) | "),
                      "not run yet", 11) != 0,
              "with its verdict");
    cr_assert(strstr(report, "Not run yet: `rtbench figures --only fig8`"),
              "sections not made say how to make them");
    free(report);
    free(slurp(dir, "report/fig5.md", NULL));

    /* verdicts.json: the section's four claims as data. */
    text = slurp(dir, "verdicts.json", NULL);
    j = cJSON_Parse(text);
    cr_assert_not_null(j, "verdicts.json parses");
    unsigned fig5_claims = 0;
    const cJSON *claim;
    cJSON_ArrayForEach(claim, cJSON_GetObjectItem(j, "claims"))
    {
        const cJSON *section = cJSON_GetObjectItem(claim, "section");
        if (cJSON_IsString(section) && strcmp(section->valuestring, "fig5") == 0) {
            fig5_claims++;
            cr_assert(cJSON_IsString(cJSON_GetObjectItem(claim, "rule")));
            cr_assert(cJSON_IsString(cJSON_GetObjectItem(claim, "verdict")));
        }
    }
    cr_assert_eq(fig5_claims, 4, "Fig. 5's claims are in verdicts.json");
    cJSON_Delete(j);
    free(text);
    remove_tree(dir);
}

Test(figures, unknown_only_name_is_a_usage_error_that_names_it, .timeout = 30)
{
    char dir[] = "/tmp/rtbench-figures-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char sub[1100];
    snprintf(sub, sizeof sub, "%s/out", dir);
    static char out[1 << 14], err[1 << 14];
    char args[1200];
    snprintf(args, sizeof args, "figures --quick --only fig5,fig99 --out %s", sub);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2, "exit %d, expected 2 (stderr: %s)", rc, err);
    cr_assert(strstr(err, "fig99"), "the message names the bad figure: %s", err);
    cr_assert(strstr(err, "fig5") && strstr(err, "accuracy"), "and lists the known: %s", err);
    struct stat stbuf;
    cr_assert_neq(stat(sub, &stbuf), 0, "nothing is written after a usage error");
    remove_tree(dir);
}

Test(tiles, sweep_json_keeps_the_shapes_that_fit, .timeout = 60)
{
    static char out[1 << 16], err[1 << 14];
    const char *args = "tiles --scene spherebox:tris=5000 --tracer grid --width 64 --height 48 "
                       "--depth 1 --workers 1 --tiles 8x8,16x16,640x2 --repeats 1 --warmup 0 "
                       "--json";
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "exit %d (stderr: %s)", rc, err);
    cJSON *j = cJSON_Parse(out);
    cr_assert_not_null(j, "one JSON object: %.200s", out);
    cJSON *tiles = cJSON_GetObjectItem(j, "tiles");
    cr_assert_eq(cJSON_GetArraySize(tiles), 2, "8x8 and 16x16 fit, 640x2 does not");
    cr_assert_str_eq(cJSON_GetStringValue(cJSON_GetObjectItem(j, "skipped_shapes")), "640x2");
    cJSON *t0 = cJSON_GetArrayItem(tiles, 0);
    cr_assert_str_eq(cJSON_GetStringValue(cJSON_GetObjectItem(t0, "tile")), "8x8");
    cr_assert_eq(cJSON_GetObjectItem(t0, "tiles")->valuedouble, 8 * 6, "64x48 in 8x8 tiles");
    cJSON *ms = cJSON_GetObjectItem(cJSON_GetObjectItem(t0, "render_ms"), "median");
    cr_assert_gt(ms->valuedouble, 0.0);
    cr_assert(cJSON_IsNumber(cJSON_GetObjectItem(t0, "modelled_cell_ms")),
              "the grid tracer has a modelled time");
    cr_assert(cJSON_IsObject(cJSON_GetObjectItem(j, "provenance")));
    cJSON_Delete(j);
}

Test(tiles, bad_tile_lists_exit_2_naming_the_value, .timeout = 30)
{
    static char out[1 << 14], err[1 << 14];
    int rc = rtbench_run("tiles --tiles 8x8,9y9 --width 64 --height 64", out, sizeof out, err,
                         sizeof err);
    cr_assert_eq(rc, 2, "exit %d (stderr: %s)", rc, err);
    cr_assert(strstr(err, "9y9"), "names the bad shape: %s", err);
    rc = rtbench_run("tiles --tiles 2000x1 --width 64 --height 64", out, sizeof out, err,
                     sizeof err);
    cr_assert_eq(rc, 2, "exit %d (stderr: %s)", rc, err);
    cr_assert(strstr(err, "no shape fits"), "says why: %s", err);
}

/* The ablations with pairs at once: the rows the claims read (the paper's
 * three switches on the uniform grid) are pairs timed at once with one
 * worker each, the others back to back at the run's workers, every row
 * with a gain for each round both its points have; the run records its
 * mode. On fewer than
 * two CPUs the run falls back to back to back and says so. */
static void ablations_pairs_check(const char *mode, bool want_at_once)
{
    char dir[] = "/tmp/rtbench-figures-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    static char out[1 << 16], err[1 << 18];
    char args[300];
    snprintf(args, sizeof args,
             "figures --quick --only ablations --width 48 --height 40 --workers 2 --pairs %s "
             "--out %s",
             mode, dir);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "rtbench %s: exit %d (stderr: %.2000s)", args, rc, err);
    char *text = slurp(dir, "ablations.json", NULL);
    cJSON *j = cJSON_Parse(text);
    cr_assert_not_null(j, "the JSON parses");
    const cJSON *pairs = cJSON_GetObjectItem(cJSON_GetObjectItem(j, "run"), "pairs");
    cr_assert(cJSON_IsString(pairs), "the run records how pairs were timed");
    cr_assert_str_eq(pairs->valuestring, want_at_once ? "at-once" : "back-to-back");
    unsigned at_once = 0, rows = 0;
    const cJSON *row;
    cJSON_ArrayForEach(row, cJSON_GetObjectItem(j, "rows"))
    {
        const char *timing = cJSON_GetObjectItem(row, "timing")->valuestring;
        const char *tracer = cJSON_GetObjectItem(row, "tracer")->valuestring;
        bool ours = cJSON_IsTrue(cJSON_GetObjectItem(row, "ours"));
        unsigned workers = (unsigned)cJSON_GetObjectItem(row, "workers")->valuedouble;
        bool claim_row = strcmp(tracer, "grid") == 0 && !ours;
        rows++;
        if (strcmp(timing, "at once") == 0) {
            at_once++;
            cr_assert(claim_row, "only the rows the claims read are timed at once");
            cr_assert_eq(workers, 1u, "a pair at once renders with one worker each");
        } else {
            cr_assert_str_eq(timing, "back to back");
            cr_assert(!(want_at_once && claim_row), "a claim's row is at once when the run is");
            cr_assert_eq(workers, 2u, "back to back at the run's workers");
        }
        /* A shared point of the defaults may have more rounds than a flip no
         * claim reads; the gains pair the rounds both have. */
        double n_on = cJSON_GetObjectItem(cJSON_GetObjectItem(row, "on_ms"), "n")->valuedouble;
        double n_off = cJSON_GetObjectItem(cJSON_GetObjectItem(row, "off_ms"), "n")->valuedouble;
        double n_gain =
            cJSON_GetObjectItem(cJSON_GetObjectItem(row, "gain_pct"), "n")->valuedouble;
        cr_assert(n_on >= 6 && n_off >= 6, "every point has its rounds: %g on, %g off", n_on,
                  n_off);
        cr_assert(n_gain == fmin(n_on, n_off), "a gain a round both have: %g", n_gain);
        if (strcmp(timing, "at once") == 0)
            cr_assert(n_on == n_off, "a pair at once has its rounds together");
    }
    cr_assert_eq(rows, 30u, "5 groups of 6 switches");
    cr_assert_eq(at_once, want_at_once ? 9u : 0u, "3 switches on 3 scenes at once");
    cJSON_Delete(j);
    free(text);
    char *report = slurp(dir, "REPORT.md", NULL);
    cr_assert(strstr(report, want_at_once ? "at once (ours)" : "back to back"),
              "the report says how the pairs were timed");
    free(report);
    remove_tree(dir);
}

Test(figures, ablation_claims_are_timed_as_pairs_at_once_where_two_cpus_are_free, .timeout = 240)
{
    cpu_set_t allowed;
    cr_assert_eq(sched_getaffinity(0, sizeof allowed, &allowed), 0);
    ablations_pairs_check("at-once", CPU_COUNT(&allowed) >= 2);
}

Test(figures, pairs_back_to_back_times_every_ablation_row_in_turn, .timeout = 240)
{
    ablations_pairs_check("back-to-back", false);
}

Test(figures, unknown_pairs_mode_is_a_usage_error_that_names_it, .timeout = 30)
{
    static char out[1 << 12], err[1 << 12];
    int rc = rtbench_run("figures --pairs sideways --only ablations --out /nonexistent/x", out,
                         sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2, "exit %d (stderr: %s)", rc, err);
    cr_assert(strstr(err, "sideways") && strstr(err, "at-once"), "names it and the modes: %s",
              err);
}

/* The scaling part at two small sizes: a row per scene, size and tracer in
 * the CSV and JSON, with builds on one and on two threads, a cold build,
 * the grid's cells, and the report section with its eight claims. A bad
 * --scaling-sizes is a usage error that names it. */
Test(figures, quick_scaling_writes_a_row_per_scene_size_and_tracer, .timeout = 240)
{
    char dir[] = "/tmp/rtbench-scaling-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    static char out[1 << 16], err[1 << 16];
    char args[256];
    snprintf(args, sizeof args,
             "figures --quick --only scaling --scaling-sizes 20000,40000 --width 64 --height 64 "
             "--workers 2 --out %s",
             dir);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "rtbench %s: exit %d (stderr: %s)", args, rc, err);
    char *text = slurp(dir, "scaling.json", NULL);
    cJSON *j = cJSON_Parse(text);
    cr_assert_not_null(j, "scaling.json parses");
    const cJSON *rows = cJSON_GetObjectItem(j, "rows");
    cr_assert_eq(cJSON_GetArraySize(rows), 2 * 2 * 5, "2 scenes x 2 sizes x 5 tracers");
    unsigned limited = 0;
    for (const cJSON *r = rows->child; r; r = r->next) {
        const char *tracer = cJSON_GetObjectItem(r, "tracer")->valuestring;
        double tris = cJSON_GetObjectItem(r, "triangles")->valuedouble;
        cr_assert(tris >= 19000 && tris <= 41000, "%s: %g triangles", tracer, tris);
        cr_assert_eq(cJSON_GetObjectItem(r, "build_threads")->valuedouble, 2);
        const cJSON *b1 = cJSON_GetObjectItem(r, "build_1_thread_ms"),
                    *bn = cJSON_GetObjectItem(r, "build_threads_ms");
        cr_assert_gt(cJSON_GetObjectItem(b1, "median")->valuedouble, 0, "%s builds", tracer);
        cr_assert_gt(cJSON_GetObjectItem(bn, "median")->valuedouble, 0, "%s builds", tracer);
        cr_assert_geq(cJSON_GetArraySize(cJSON_GetObjectItem(b1, "samples")), 6,
                      "a sample a round");
        cr_assert_gt(cJSON_GetObjectItem(r, "cold_build_ms")->valuedouble, 0,
                     "%s: a cold build in a fresh process", tracer);
        cr_assert_gt(cJSON_GetObjectItem(r, "bytes")->valuedouble, 0);
        const cJSON *cells = cJSON_GetObjectItem(r, "cells");
        if (!strcmp(tracer, "grid") || !strcmp(tracer, "hgrid") || !strcmp(tracer, "bih"))
            cr_assert_gt(cells->valuedouble, 0, "%s reports its cells", tracer);
        else
            cr_assert_eq(cells->valuedouble, 0, "%s has no cells of ours", tracer);
        limited += cJSON_IsTrue(cJSON_GetObjectItem(r, "cell_limited"));
    }
    cr_assert_eq(limited, 0, "40 000 triangles stay under the 800 000-cell limit");
    cJSON_Delete(j);
    free(text);
    char *csv = slurp(dir, "scaling.csv", NULL);
    cr_assert(strstr(csv, "\ntriangles,") || strstr(csv, ",triangles,"), "a triangles column");
    free(csv);
    size_t n = 0;
    char *png = slurp(dir, "scaling.png", &n);
    cr_assert(n > 1000 && memcmp(png, "\x89PNG\r\n\x1a\n", 8) == 0, "a PNG");
    free(png);
    char *report = slurp(dir, "REPORT.md", NULL);
    const char *sec = strstr(report, "<a id=\"scaling\"></a>");
    cr_assert_not_null(sec, "the report has the scaling section");
    static const char *const claims[] = {"faster than BIH at every size", "linearly",
                                         "cell limit binds", "hgrid's much less",
                                         "hgrid renders faster", "threads are faster",
                                         "1.5x the grid's bytes", "third of BIH's"};
    for (unsigned i = 0; i < 8; i++)
        cr_assert(strstr(sec, claims[i]), "the claim about \"%s\"", claims[i]);
    cr_assert(strstr(sec, "the cell limit does not bind"),
              "the limit's claims say why they are unmeasured at these sizes");
    free(report);
    remove_tree(dir);

    rc = rtbench_run("figures --only scaling --scaling-sizes 40000,20000 --out /tmp/x", out,
                     sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2, "sizes that do not increase: exit 2 (%s)", err);
    cr_assert(strstr(err, "--scaling-sizes") && strstr(err, "does not increase"), "%s", err);
    rc = rtbench_run("figures --only scaling --scaling-sizes 5k --out /tmp/x", out, sizeof out,
                     err, sizeof err);
    cr_assert_eq(rc, 2, "not a number: exit 2 (%s)", err);
    cr_assert(strstr(err, "'5k'"), "the message names the value: %s", err);
}

/* The simd part on one scene, from a copy of rtbench whose "avx2 build"
 * beside it is a script that claims another commit: the part must refuse
 * it, say why in the JSON and the report, and still measure the 4-lane
 * builds and every instruction set Embree runs here, each point a render
 * in a fresh process, a speed-up over 4 lanes per round. A bad
 * --simd-scenes is a usage error that names it. */
Test(figures, quick_simd_measures_what_it_has_and_refuses_a_stale_wide_build, .timeout = 240)
{
    char dir[] = "/tmp/rtbench-simd-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    const char *self = getenv("RTBENCH") ? getenv("RTBENCH") : "build/rtbench";
    char self_copy[1024];
    snprintf(self_copy, sizeof self_copy, "%s", self);
    char cmd[2048];
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s/bin/avx2' && cp '%s' '%s/bin/rtbench' && "
             "printf '#!/bin/sh\\necho \"{\\\\\"provenance\\\\\": {\\\\\"commit\\\\\": "
             "\\\\\"0000000\\\\\"}}\"\\n' > '%s/bin/avx2/rtbench' && chmod +x '%s/bin/avx2/rtbench'",
             dir, self, dir, dir, dir);
    cr_assert_eq(system(cmd), 0, "%s", cmd);
    char bin[1100];
    snprintf(bin, sizeof bin, "%s/bin/rtbench", dir);
    setenv("RTBENCH", bin, 1);
    static char out[1 << 16], err[1 << 16];
    char args[512];
    snprintf(args, sizeof args,
             "figures --quick --only simd --simd-scenes spherebox --repeats 2 --max-rounds 2 "
             "--warmup 0 --width 32 --height 32 --workers 2 --out %s/out",
             dir);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "rtbench %s: exit %d (stderr: %s)", args, rc, err);
    char sub[1100];
    snprintf(sub, sizeof sub, "%s/out", dir);
    char *text = slurp(sub, "simd.json", NULL);
    cJSON *j = cJSON_Parse(text);
    cr_assert_not_null(j, "simd.json parses");
    const cJSON *builds = cJSON_GetObjectItem(j, "builds");
    cr_assert_eq(cJSON_GetArraySize(builds), 3, "4, 8 and 16 lanes");
    const cJSON *b8 = cJSON_GetArrayItem(builds, 1);
    const cJSON *why = cJSON_GetObjectItem(b8, "missing");
    cr_assert(cJSON_IsString(why), "the stale avx2 build is not used");
    if (strstr(why->valuestring, "lacks") == NULL)
        cr_assert(strstr(why->valuestring, "0000000") && strstr(why->valuestring, "rebuild"),
                  "it says the avx2 build is from another commit: %s", why->valuestring);
    bool embree_at[3];
    for (unsigned w = 0; w < 3; w++)
        embree_at[w] = cJSON_IsTrue(cJSON_GetObjectItem(cJSON_GetArrayItem(builds, w),
                                                        "embree_runs_it"));
    cr_assert(embree_at[0], "Embree runs sse4.2 on any x86-64-v2 CPU");
    const cJSON *rows = cJSON_GetObjectItem(j, "rows");
    unsigned ours4 = 0, embree = 0;
    for (const cJSON *r = rows->child; r; r = r->next) {
        const char *tracer = cJSON_GetObjectItem(r, "tracer")->valuestring;
        unsigned lanes = (unsigned)cJSON_GetObjectItem(r, "lanes")->valuedouble;
        bool ours = cJSON_IsTrue(cJSON_GetObjectItem(r, "ours"));
        cr_assert_str_eq(cJSON_GetObjectItem(r, "scene")->valuestring, "spherebox");
        cr_assert(!(ours && lanes == 8), "%s: no row from the refused avx2 build", tracer);
        const cJSON *ms = cJSON_GetObjectItem(r, "render_ms");
        cr_assert_gt(cJSON_GetObjectItem(ms, "median")->valuedouble, 0, "%s renders", tracer);
        cr_assert_eq(cJSON_GetArraySize(cJSON_GetObjectItem(ms, "samples")), 2, "a round each");
        const cJSON *sp = cJSON_GetObjectItem(r, "speedup_over_4_lanes");
        if (lanes == 4)
            cr_assert_eq(cJSON_GetObjectItem(sp, "median")->valuedouble, 1.0,
                         "%s: 4 lanes over itself", tracer);
        else
            cr_assert_gt(cJSON_GetObjectItem(sp, "median")->valuedouble, 0);
        if (ours) {
            ours4 += lanes == 4;
            cr_assert_gt(cJSON_GetObjectItem(r, "modelled_cell_ms")->valuedouble, 0,
                         "%s: MODELLED from the child's JSON", tracer);
        } else {
            embree++;
            cr_assert(embree_at[lanes == 4 ? 0 : lanes == 8 ? 1 : 2], "Embree at what it runs");
            cr_assert_str_eq(cJSON_GetObjectItem(r, "isa")->valuestring,
                             lanes == 4 ? "sse4.2" : lanes == 8 ? "avx2" : "avx512");
        }
    }
    cr_assert_eq(ours4, 3 * 2, "grid, hgrid, bih at 4 lanes, depths 0 and 9");
    cr_assert_eq(embree, 2u * 2u * (embree_at[0] + embree_at[1] + embree_at[2]));
    cJSON_Delete(j);
    free(text);
    char *report = slurp(sub, "REPORT.md", NULL);
    const char *sec = strstr(report, "<a id=\"simd\"></a>");
    cr_assert_not_null(sec, "the report has the simd section");
    cr_assert(strstr(sec, "Not measured: our 8-lane build"), "it says what it did not measure");
    cr_assert(strstr(sec, "packets gain more from width") && strstr(sec, "gain less from width") &&
                  strstr(sec, "at equal width"),
              "the issue's three claims");
    free(report);
    size_t n = 0;
    char *png = slurp(sub, "simd.png", &n);
    cr_assert(n > 1000 && memcmp(png, "\x89PNG\r\n\x1a\n", 8) == 0, "a PNG");
    free(png);
    setenv("RTBENCH", self_copy, 1);
    remove_tree(dir);

    rc = rtbench_run("figures --only simd --simd-scenes spherebox,moon --out /tmp/x", out,
                     sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2, "an unknown scene: exit 2 (%s)", err);
    cr_assert(strstr(err, "--simd-scenes") && strstr(err, "'moon'"), "%s", err);
}
