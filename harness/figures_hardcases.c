/* rtbench figures --only hardcases: the hard cases (harness/hardcases.h)
 * as a figure: their rows as CSV and JSON, a plot (escapes over distance,
 * acne and leaks over the offset's epsilon, ns per ray, the extreme rays'
 * slowest chunk) and a report section with the claims judge_hardcases
 * decides. The study is ours: the paper has no hard cases. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness/figures.h"
#include "harness/hardcases.h"
#include "harness/judge.h"
#include "harness/results.h"
#include "tracers/shade.h"

static enum err_status nomem(struct err *e) { return err_set(e, ERR_NOMEM, "out of memory"); }

/* The row of family, point, tracer and robustness (NULL if none). */
static const struct hardcases_row *find(const struct hardcases_result *r, const char *family,
                                        const char *point, const char *tracer, bool robust)
{
    for (unsigned i = 0; i < r->n; i++) {
        const struct hardcases_row *x = &r->rows[i];
        if (!strcmp(x->family, family) && !strcmp(x->point, point) &&
            !strcmp(x->tracer, tracer) && x->robust == robust)
            return x;
    }
    return NULL;
}

/* ---- the plot ------------------------------------------------------------ */

/* The x position of an escape distance (its index among them). */
static int distance_index(double d)
{
    for (int k = 0; k < HARDCASES_NESCAPE; k++)
        if (d == hardcases_escape_distances[k])
            return k;
    return -1;
}

/* The escape rows at distance 0 and radius 1: one a configuration, in
 * order; each configuration is one series of the plot. */
static bool series_row(const struct hardcases_row *x)
{
    return !strcmp(x->family, "escape") && x->scale == 1 && x->distance == 0;
}

/* A value for a log axis: NaN stays NaN (gnuplot leaves it out), zero and
 * anything under floor is drawn at floor. */
static double log_floor(double x, double floor)
{
    return isnan(x) ? x : x > floor ? x : floor;
}

/* Each series is a datablock of its own rows ($NAME << EOD ... EOD):
 * gnuplot breaks a line at every row a filter leaves out of a CSV. */
static void block_end(struct figures_text *gp) { figures_cat(gp, "EOD\n"); }

/* The escape family's distances as xtics, label and range. */
static void distance_axis(struct figures_text *gp)
{
    figures_cat(gp, "set xtics (");
    for (int k = 0; k < HARDCASES_NESCAPE; k++)
        figures_cat(gp, "%s'%g' %d", k ? ", " : "", hardcases_escape_distances[k], k);
    figures_cat(gp, ")\nset xlabel 'distance of the centre from the origin'\n"
                    "set xrange [-0.2:%.1f]\n",
                HARDCASES_NESCAPE - 0.8);
}

/* One line a configuration through its escape datablock, column col. */
static void escape_series(const struct hardcases_result *r, struct figures_text *gp, int col,
                          bool titled)
{
    bool first = true;
    for (unsigned i = 0; i < r->n; i++) {
        const struct hardcases_row *x = &r->rows[i];
        if (!series_row(x))
            continue;
        figures_cat(gp, "%s $esc_%s_%d using 1:%d with linespoints lw 2 dt %d pt %d lc rgb '%s' ",
                    first ? "plot" : ", \\\n    ", x->tracer, x->robust, col, x->robust ? 2 : 1,
                    x->robust ? 6 : 7, figures_colour(x->tracer));
        if (titled)
            figures_cat(gp, "title '%s %s'", x->tracer, x->method);
        else
            figures_cat(gp, "notitle");
        first = false;
    }
    figures_cat(gp, "\n");
}

/* 2x2: escapes per million rays over distance (radius 1), each tracer with
 * each method; acne and leaks over the epsilon (grid, Moller-Trumbore) at
 * two distances; ns per ray over distance; the extreme rays' slowest chunk
 * against ordinary rays', each configuration. Zero is drawn at the axis'
 * floor (a log axis has no zero). */
static void hc_plot_script(const struct hardcases_result *r, struct figures_text *gp)
{
    figures_cat(gp, "set termoption noenhanced\n");
    for (unsigned i = 0; i < r->n; i++) { /* one block a configuration: escapes, ns per ray */
        const struct hardcases_row *x = &r->rows[i];
        if (!series_row(x))
            continue;
        figures_cat(gp, "$esc_%s_%d << EOD\n", x->tracer, x->robust);
        for (unsigned j = 0; j < r->n; j++) {
            const struct hardcases_row *y = &r->rows[j];
            if (!strcmp(y->family, "escape") && y->scale == 1 && !strcmp(y->tracer, x->tracer) &&
                y->robust == x->robust)
                figures_cat(gp, "%d %.6g %.6g\n", distance_index(y->distance),
                            log_floor(y->rate * 1e6, 0.1), y->ns_per_ray);
        }
        block_end(gp);
    }
    static const double dists[2] = {100, 10000};
    for (unsigned d = 0; d < 2; d++)
        for (unsigned o = 0; o < 2; o++) {
            const char *method = o ? "fixed" : "scaled";
            figures_cat(gp, "$off_%s_%u << EOD\n", method, d);
            for (unsigned j = 0; j < r->n; j++) {
                const struct hardcases_row *y = &r->rows[j];
                if (!strcmp(y->family, "offset") && !strcmp(y->tracer, "grid") && !y->robust &&
                    !strcmp(y->offset, method) && y->distance == dists[d])
                    figures_cat(gp, "%.6g %.6g %.6g\n", y->eps, log_floor(y->rate, 1e-7),
                                log_floor(y->rate2, 1e-7));
            }
            block_end(gp);
        }
    figures_cat(gp, "$extreme << EOD\n");
    for (unsigned j = 0, t = 0; j < r->n; j++) {
        const struct hardcases_row *y = &r->rows[j];
        if (strcmp(y->family, "extreme"))
            continue;
        figures_cat(gp, "%.2f %d %.6g\n", t / 2 + (y->robust ? 0.1 : -0.1), y->robust,
                    y->worst_chunk_ns_per_ray / y->control_worst_chunk_ns_per_ray);
        t++; /* the extreme rows: one a configuration, two a tracer, in registry order */
    }
    block_end(gp);
    figures_cat(gp, "set multiplot layout 2,2 title 'Hard cases (ours): %u rays a point, %u "
                    "worker%s' font ',12'\nset grid\nset key top left font ',8'\n",
                (unsigned)r->rays_a_point, r->workers, r->workers == 1 ? "" : "s");
    figures_cat(gp, "set title 'escapes from a closed sphere of radius 1'\n");
    distance_axis(gp);
    figures_cat(gp, "set logscale y\nset yrange [0.05:*]\nset ylabel 'escapes per million rays "
                    "(0 at 0.1)'\n");
    escape_series(r, gp, 2, true);
    figures_cat(gp, "set title 'offsets: acne and leaks (grid, Moller-Trumbore)'\nset xrange "
                    "[*:*]\nset xtics auto\nset format x '%%.0e'\nset logscale x\nset xlabel "
                    "'epsilon (scaled: of |P| + extent; fixed: world units)'\nset yrange "
                    "[5e-8:1e3]\nset format y '%%g'\nset ylabel 'share of secondary rays (0 at "
                    "1e-7)'\n");
    static const char *const colours[2][2] = {{"#1f77b4", "#d62728"}, {"#6baed6", "#ff9896"}};
    bool first = true;
    for (unsigned d = 0; d < 2; d++)
        for (unsigned o = 0; o < 2; o++)
            for (unsigned k = 0; k < 2; k++) {
                const char *method = o ? "fixed" : "scaled";
                figures_cat(gp, "%s $off_%s_%u using 1:%u with linespoints lw 2 dt %u pt %u lc "
                                "rgb '%s' title '%s, %s at %g'",
                            first ? "plot" : ", \\\n    ", method, d, k ? 3u : 2u, k ? 2u : 1u,
                            o ? 5u : 7u, colours[d][o], method, k ? "leak" : "acne", dists[d]);
                first = false;
            }
    figures_cat(gp, "\nset title 'ns per ray, escape rays (radius 1)'\nunset logscale\n"
                    "set format x '%%g'\n");
    distance_axis(gp);
    figures_cat(gp, "set yrange [0:*]\nset ylabel 'ns per ray (wall)'\n");
    escape_series(r, gp, 3, false);
    figures_cat(gp, "set title 'extreme rays: slowest chunk of %u, against ordinary rays'\n"
                    "set xtics (",
                HARDCASES_CHUNK_EXTREME);
    for (unsigned j = 0, t = 0; j < r->n; j++)
        if (!strcmp(r->rows[j].family, "extreme") && !r->rows[j].robust) {
            figures_cat(gp, "%s'%s' %u", t ? ", " : "", r->rows[j].tracer, t);
            t++;
        }
    figures_cat(gp, ")\nset xlabel ''\nset xrange [-0.5:*]\nset yrange [0:*]\nset ylabel "
                    "'slowest chunk: extreme / ordinary'\n");
    figures_cat(gp, "plot $extreme using 1:($2 == 0 ? $3 : NaN) with points pt 7 ps 1.5 lc rgb "
                    "'#444444' title 'Moller-Trumbore / default', \\\n    $extreme using 1:($2 "
                    "== 1 ? $3 : NaN) with points pt 6 ps 1.5 lw 2 lc rgb '#444444' title "
                    "'watertight / robust', \\\n    %g with lines dt 2 lc rgb '#d62728' title "
                    "'bound (ours)'\nunset multiplot\n",
                HARDCASES_TIME_BOUND);
}

/* ---- the report ---------------------------------------------------------- */

/* A rate as failures per million, "0" for none. */
static const char *per_million(uint64_t failures, double rate, char *buf, size_t size)
{
    if (!failures)
        snprintf(buf, size, "0");
    else
        snprintf(buf, size, "%.0f", rate * 1e6);
    return buf;
}

/* Points in order of first appearance, for one family. */
static unsigned points_of(const struct hardcases_result *r, const char *family,
                          const char **out, unsigned cap)
{
    unsigned n = 0;
    for (unsigned i = 0; i < r->n; i++) {
        if (strcmp(r->rows[i].family, family))
            continue;
        bool seen = false;
        for (unsigned k = 0; k < n; k++)
            seen |= !strcmp(out[k], r->rows[i].point);
        if (!seen && n < cap)
            out[n++] = r->rows[i].point;
    }
    return n;
}

/* A table a family: a line a point, a column a tracer with both methods'
 * "first / second method" counts of failures (per million rays for
 * escape), and the grid's ns per ray. */
static void hc_table(struct report_section *s, const struct hardcases_result *r,
                     const char *family, const char *heading, bool second_kind)
{
    const char *pts[64];
    unsigned np = points_of(r, family, pts, 64);
    fprintf(s->f, "**%s**\n\n| point |", heading);
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
        fprintf(s->f, " %s |", figures_tracers[t]);
    fprintf(s->f, " ns per ray: grid MT / WT, bih MT / WT, embree default / robust |\n|---|");
    for (unsigned t = 0; t <= FIGURES_NTRACERS; t++)
        fprintf(s->f, "---|");
    fputc('\n', s->f);
    for (unsigned p = 0; p < np; p++) {
        const struct hardcases_row *any = find(r, family, pts[p], "grid", false);
        fprintf(s->f, "| %s%s |", pts[p], any && !any->representable ? " (float32 cannot "
                                                                        "hold it)" : "");
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            const struct hardcases_row *a = find(r, family, pts[p], figures_tracers[t], false),
                                       *b = find(r, family, pts[p], figures_tracers[t], true);
            char x[32], y[32];
            if (!a || !b) {
                fprintf(s->f, " - |");
            } else if (!strcmp(family, "escape")) {
                fprintf(s->f, " %s / %s |", per_million(a->failures, a->rate, x, sizeof x),
                        per_million(b->failures, b->rate, y, sizeof y));
            } else {
                fprintf(s->f, " %llu / %llu", (unsigned long long)a->failures,
                        (unsigned long long)b->failures);
                if (second_kind)
                    fprintf(s->f, "; %llu / %llu", (unsigned long long)a->failures2,
                            (unsigned long long)b->failures2);
                fprintf(s->f, " |");
            }
        }
        static const char *const timed[3] = {"grid", "bih", "embree"};
        for (unsigned k = 0; k < 3; k++) {
            const struct hardcases_row *a = find(r, family, pts[p], timed[k], false),
                                       *b = find(r, family, pts[p], timed[k], true);
            if (a && b)
                fprintf(s->f, "%s %.0f / %.0f", k ? "," : "", a->ns_per_ray, b->ns_per_ray);
        }
        fprintf(s->f, " |\n");
    }
    fputc('\n', s->f);
}

/* The offset sweep for the grid with Moller-Trumbore: acne and leak
 * shares, a column a distance (the other tracers are in the CSV). */
static void hc_offset_table(struct report_section *s, const struct hardcases_result *r)
{
    const double *dists = hardcases_offset_distances;
    fprintf(s->f, "**Offsets: acne / leak, share of secondary rays** (grid, Moller-Trumbore; "
                  "the other tracers agree within a few rays, see hardcases.csv)\n\n| epsilon |");
    for (unsigned d = 0; d < HARDCASES_NOFFSET; d++)
        fprintf(s->f, " at %g |", dists[d]);
    fprintf(s->f, "\n|---|");
    for (unsigned d = 0; d < HARDCASES_NOFFSET; d++)
        fprintf(s->f, "---|");
    fputc('\n', s->f);
    for (unsigned i = 0; i < r->n; i++) {
        const struct hardcases_row *x = &r->rows[i];
        if (strcmp(x->family, "offset") || strcmp(x->tracer, "grid") || x->robust ||
            x->distance != 0)
            continue;
        fprintf(s->f, "| %s %g%s |", x->offset, x->eps,
                (!strcmp(x->offset, "scaled") && x->eps == (double)SHADE_OFFSET_SCALED_EPS) ||
                        (!strcmp(x->offset, "fixed") && x->eps == (double)SHADE_OFFSET_FIXED_EPS)
                    ? " (default)"
                    : "");
        for (unsigned d = 0; d < HARDCASES_NOFFSET; d++)
            for (unsigned j = 0; j < r->n; j++) {
                const struct hardcases_row *y = &r->rows[j];
                if (!strcmp(y->family, "offset") && !strcmp(y->tracer, "grid") && !y->robust &&
                    y->distance == dists[d] && !strcmp(y->offset, x->offset) && y->eps == x->eps)
                    fprintf(s->f, " %.3g / %.3g |", y->rate, y->rate2);
            }
        fputc('\n', s->f);
    }
    fputc('\n', s->f);
    /* What the shipped defaults do, in words. */
    fprintf(s->f, "The defaults, acne / leak (scaled %g, fixed %g):", (double)SHADE_OFFSET_SCALED_EPS,
            (double)SHADE_OFFSET_FIXED_EPS);
    for (unsigned d = 0; d < HARDCASES_NOFFSET; d++) {
        const struct hardcases_row *sc = NULL, *fx = NULL;
        for (unsigned j = 0; j < r->n; j++) {
            const struct hardcases_row *y = &r->rows[j];
            if (strcmp(y->family, "offset") || strcmp(y->tracer, "grid") || y->robust ||
                y->distance != dists[d])
                continue;
            if (!strcmp(y->offset, "scaled") && y->eps == (double)SHADE_OFFSET_SCALED_EPS)
                sc = y;
            if (!strcmp(y->offset, "fixed") && y->eps == (double)SHADE_OFFSET_FIXED_EPS)
                fx = y;
        }
        if (sc && fx)
            fprintf(s->f, "%s at %g scaled %.3g / %.3g, fixed %.3g / %.3g", d ? ";" : "",
                    dists[d], sc->rate, sc->rate2, fx->rate, fx->rate2);
    }
    fprintf(s->f, ". The slab is %g beyond the surface: a scaled offset of %g x (|P| + extent) "
                  "passes it once |P| nears %g / %g, while a fixed offset re-hits its own "
                  "surface once the float spacing at |P| outgrows it.\n\n",
            HARDCASES_SLAB_GAP, (double)SHADE_OFFSET_SCALED_EPS, HARDCASES_SLAB_GAP,
            (double)SHADE_OFFSET_SCALED_EPS);
}

/* The extreme rays, a line a configuration. */
static void hc_extreme_table(struct report_section *s, const struct hardcases_result *r)
{
    fprintf(s->f, "**Extreme rays** (the reference decides %s of them)\n\n| tracer | method | "
                  "wrong | unclean | ns per ray | slowest chunk of %u | ordinary rays: ns per ray, "
                  "slowest chunk | slowest / slowest |\n|---|---|---|---|---|---|---|---|\n",
            "most", HARDCASES_CHUNK_EXTREME);
    for (unsigned i = 0; i < r->n; i++) {
        const struct hardcases_row *x = &r->rows[i];
        if (strcmp(x->family, "extreme"))
            continue;
        fprintf(s->f, "| %s | %s | %llu of %llu | %llu of %llu | %.0f | %.0f | %.0f, %.0f | "
                      "%.2f |\n",
                x->tracer, x->method, (unsigned long long)x->failures,
                (unsigned long long)(x->rays - x->ambiguous), (unsigned long long)x->failures2,
                (unsigned long long)x->rays2, x->ns_per_ray, x->worst_chunk_ns_per_ray,
                x->control_ns_per_ray, x->control_worst_chunk_ns_per_ray,
                x->worst_chunk_ns_per_ray / x->control_worst_chunk_ns_per_ray);
    }
    fputc('\n', s->f);
}

static enum err_status hc_report(struct figures_ctx *f, const struct hardcases_result *r,
                                 const struct report_claim *c, unsigned nc, struct err *e)
{
    char run_line[640], extra[192];
    snprintf(extra, sizeof extra, "%u rays a point (degenerate: a tenth, a 500th for 100 000 "
             "triangles), %u worker%s, ns per ray measured once",
             (unsigned)r->rays_a_point, r->workers, r->workers == 1 ? "" : "s");
    figures_run_line(f, extra, run_line, sizeof run_line);
    struct report_section s;
    enum err_status st = report_begin(&s, f->dir, "hardcases",
                                      "Hard cases: escapes, shared edges, offsets, extreme rays "
                                      "and degenerate geometry (ours)",
                                      run_line, e);
    if (st != ERR_OK)
        return st;
    fprintf(s.f,
            "Beyond the paper: numerically hard cases, generated from fixed seeds and traced by "
            "every tracer with Moller-Trumbore (MT) and with the watertight test (WT; for "
            "Embree its default and its robust mode). Each cell reads \"MT / WT\". The "
            "reference of the extreme rays and degenerate scenes is a double-precision brute "
            "force over every triangle; rays whose answer float rounding decides (in a "
            "triangle's plane, grazing, a second hit within rounding, a direction of denormals "
            "only) are left out of its rates and counted in the CSV's `ambiguous`. A sphere of "
            "radius under %.0f float steps of its centre is not representable: it is run, "
            "shown, and left out of the claims. `rtbench hardcases --json` prints the same "
            "rows.\n\n",
            HARDCASES_MIN_ULPS);
    report_image(&s, "hardcases.png", "Hard cases");
    hc_table(&s, r, "escape", "Escapes per million rays from inside a closed geosphere (5120 "
                              "triangles), MT / WT",
             false);
    hc_table(&s, r, "shared", "Rays aimed exactly at shared vertices and edges: misses / and "
                              "wrong-owner hits, MT / WT",
             true);
    hc_offset_table(&s, r);
    hc_extreme_table(&s, r);
    hc_table(&s, r, "degenerate", "Degenerate geometry: wrong; unclean answers, MT / WT", true);
    report_claims(&s, c, nc,
                  "The watertight test shares one intersector among grid, hgrid and bih "
                  "(tracers/isect.h), so their counts differ only where traversal does. Embree's "
                  "robust mode, the oracle's stable counterpart, still loses some of the rays "
                  "aimed exactly at a vertex or an edge (the escape and shared tables).");
    static const char *const files[] = {"hardcases.csv", "hardcases.json", "hardcases.png",
                                        "hardcases.svg"};
    report_files(&s, files, sizeof files / sizeof files[0]);
    return report_end(&s, e);
}

enum err_status figures_hardcases(struct figures_ctx *f, struct err *e)
{
    figures_begin(f, 1);
    struct hardcases_opts o = {.quick = f->quick, .workers = f->workers, .progress = false};
    struct hardcases_result r;
    enum err_status st = hardcases_run(&o, &r, e);
    if (st != ERR_OK)
        return st;
    figures_step(f, "every hard case");
    struct table t = hardcases_table(&r);
    cJSON *head = figures_json(f, "hardcases",
                               "hard cases through every tracer and method: failures a point "
                               "and ns per ray (measured once)");
    st = head ? ERR_OK : nomem(e);
    if (st == ERR_OK) {
        cJSON_AddNumberToObject(head, "rays_a_point", (double)r.rays_a_point);
        cJSON_AddNumberToObject(head, "hardcases_workers", r.workers);
        cJSON_AddNumberToObject(head, "wall_s", r.wall_s);
        st = figures_emit(f, "hardcases", &t, head, e);
    }
    struct figures_text gp = {0};
    if (st == ERR_OK) {
        hc_plot_script(&r, &gp);
        st = gp.failed ? nomem(e)
                       : results_plot(f->dir, "hardcases", "hardcases.csv", figures_str(&gp), e);
    }
    figures_text_free(&gp);
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = st == ERR_OK ? judge_hardcases(r.rows, r.n, c) : 0;
    if (st == ERR_OK)
        st = hc_report(f, &r, c, nc, e);
    hardcases_result_free(&r);
    return st;
}
