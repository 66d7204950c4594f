/* The timing figures of rtbench figures: Fig. 2 (speed-up over workers),
 * Fig. 6 (build, render, time-to-image), Fig. 8 (render time over
 * recursion depth), Table 1 (load costs) and the ablations of the paper's
 * optimisations (§3.5, §3.6, §3.7) and of ours. Each is measure -> rows ->
 * judge -> emit -> report (figures.h): its points are timed in paired
 * rounds, read into rows of the structs harness/judge.h judges, written
 * once through one column schema (CSV and JSON), plotted and reported. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/cost.h"
#include "harness/cli.h"
#include "harness/figures.h"
#include "harness/judge.h"
#include "harness/options.h"
#include "harness/provenance.h"
#include "harness/results.h"
#include "harness/table1.h"
#include "scenes/scene.h"

/* Every figure here renders at the paper's usual depth unless it sweeps it. */
#define PERF_DEPTH 9

#define FIG2_SCENE "eye"
/* A claim names its points as bits of a 64-bit mask: 3 tracers x 21. */
#define FIG2_MAX_WORKERS 21

#define FIG8_SCENE "spherebox"
#define FIG8_DEPTHS 10 /* 0 .. 9 */

static const char *const runtime_tracers[3] = {"grid", "hgrid", "bih"};

static enum err_status set_fail(struct err *e) { return err_set(e, ERR_NOMEM, "out of memory"); }

/* Writes the plot of body, or fails if the text ran out of memory. */
static enum err_status plot(const struct figures_ctx *f, const char *stem, struct figures_text *body,
                            struct err *e)
{
    char csv[128];
    snprintf(csv, sizeof csv, "%s.csv", stem);
    enum err_status st = body->failed ? set_fail(e)
                                      : results_plot(f->dir, stem, csv, figures_str(body), e);
    figures_text_free(body);
    return st;
}

/* The data files every timing figure writes, for its report section. */
static void report_data_files(struct report_section *r, const char *stem)
{
    static const char *const ext[] = {"csv", "json", "png", "svg", "gp"};
    char names[5][96];
    const char *files[5];
    for (unsigned i = 0; i < 5; i++) {
        snprintf(names[i], sizeof names[i], "%s.%s", stem, ext[i]);
        files[i] = names[i];
    }
    report_files(r, files, 5);
}

/* "12.3 [12.1, 12.6]": a per-round median and its interval, with
 * `decimals` digits, and a + on positive numbers if signed_. */
static const char *est_text(const struct samples *s, int decimals, bool signed_, char *out,
                            size_t size)
{
    struct estimate x = paired_estimate(s->v, s->n);
    if (signed_)
        snprintf(out, size, "%+.*f [%+.*f, %+.*f]", decimals, x.median, decimals, x.lo, decimals,
                 x.hi);
    else
        snprintf(out, size, "%.*f [%.*f, %.*f]", decimals, x.median, decimals, x.lo, decimals,
                 x.hi);
    return out;
}

/* A figure's points and their labels. */
struct point_set {
    struct figures_point *p;
    char (*label)[96];
    unsigned n;
};

static enum err_status points_alloc(struct point_set *ps, unsigned n, struct err *e)
{
    ps->n = n;
    ps->p = calloc(n ? n : 1, sizeof *ps->p);
    ps->label = calloc(n ? n : 1, sizeof *ps->label);
    for (unsigned i = 0; ps->p && ps->label && i < n; i++)
        ps->p[i].label = ps->label[i];
    return ps->p && ps->label ? ERR_OK : set_fail(e);
}

static void points_free(struct point_set *ps)
{
    for (unsigned i = 0; ps->p && i < ps->n; i++)
        figures_point_free(&ps->p[i]);
    free(ps->p);
    free(ps->label);
    memset(ps, 0, sizeof *ps);
}

/* A section's run line, heading and the paper's words. */
static enum err_status section_begin(const struct figures_ctx *f, struct report_section *r,
                                     const char *name, const char *title, const char *extra,
                                     struct err *e)
{
    char run_line[768];
    figures_run_line(f, extra, run_line, sizeof run_line);
    return report_begin(r, f->dir, name, title, run_line, e);
}

/* Claims, files and the end of a section. */
static enum err_status section_end(struct report_section *r, const struct report_claim *c,
                                   unsigned n, const char *why, const char *stem, struct err *e)
{
    report_claims(r, c, n, why);
    report_data_files(r, stem);
    return report_end(r, e);
}

static bool verdict_is(const struct report_claim *c, enum report_verdict v) { return c->verdict == v; }

static bool falls_short(const struct report_claim *c)
{
    return c->verdict == REPORT_NOT || c->verdict == REPORT_PARTLY;
}

/* ---- Fig. 2 ------------------------------------------------------------ */

struct fig2 {
    struct point_set ps;
    struct fig2_row *rows;
    unsigned nrows, nw; /* rows; workers measured */
};

/* Rows from the points as they are now (speed-ups per round). */
static void fig2_refresh(struct fig2 *s)
{
    for (unsigned i = 0; i < s->nrows; i++) {
        struct fig2_row *r = &s->rows[i];
        if (r->point < 0)
            continue;
        const struct figures_point *p = &s->ps.p[r->point];
        const struct figures_point *one = &s->ps.p[r->point - (int)(r->k - 1)];
        r->ms = p->ms;
        r->cpu_util = p->cpu_util;
        samples_ratio(&r->speedup, &one->ms, &p->ms, 1.0, 0.0);
    }
}

static unsigned fig2_judge(void *arg, struct report_claim *c)
{
    struct fig2 *s = arg;
    fig2_refresh(s);
    return judge_fig2(s->rows, s->nrows, s->nw, c);
}

/* The modelled Cell: one render's per-tile modelled cycles scheduled over
 * 1..FIG2_SPES SPEs (the counts do not depend on the host's workers). */
static enum err_status fig2_model(struct figures_ctx *f, const struct run_setup *su,
                                  struct fig2_row *rows, unsigned per_tracer, struct err *e)
{
    struct render_opts o = figures_opts(f, PERF_DEPTH);
    struct run_render r;
    enum err_status st = run_render(su, &o, f->spes, &r, e);
    figures_step(f, "modelled schedule");
    double *cyc = st == ERR_OK ? malloc((r.res.ntiles + 1) * sizeof *cyc) : NULL;
    if (st == ERR_OK && !cyc)
        st = set_fail(e);
    if (st == ERR_OK) {
        const struct cost_model *m = cost_paper();
        for (uint32_t i = 0; i < r.res.ntiles; i++)
            cyc[i] = cost_cycles(m, &r.res.tile_ctr[i], NULL);
        for (unsigned k = 0; k < per_tracer && k < FIG2_SPES; k++)
            rows[k].modelled_ms = cost_schedule_ms(m, cyc, r.res.ntiles, k + 1);
        for (unsigned k = 0; k < per_tracer && k < FIG2_SPES; k++)
            rows[k].modelled_speedup = figures_ratio(rows[0].modelled_ms, rows[k].modelled_ms);
    }
    free(cyc);
    run_render_free(&r);
    return st;
}

static const struct col fig2_cols[] = {
    TABLE_COL("tracer", COL_TEXT, struct fig2_row, tracer),
    TABLE_COL("workers", COL_UNSIGNED, struct fig2_row, k),
    TABLE_COL("measured", COL_BOOL, struct fig2_row, measured),
    TABLE_COL("render_ms", COL_SAMPLES, struct fig2_row, ms),
    TABLE_COL("speedup", COL_SAMPLES, struct fig2_row, speedup),
    TABLE_COL("cpu_cores_busy", COL_NUM, struct fig2_row, cpu_util),
    TABLE_COL("modelled_cell_ms", COL_NUM, struct fig2_row, modelled_ms),
    TABLE_COL("modelled_speedup", COL_NUM, struct fig2_row, modelled_speedup),
};

static enum err_status fig2_plot(struct figures_ctx *f, unsigned per_tracer, struct err *e)
{
    struct figures_text gp = {0};
    figures_cat(&gp, FIGURES_GP_CSV
                "set multiplot layout 1,3 title 'Fig. 2: eye, depth %u - measured on this "
                "CPU cores (medians, %.0f %% intervals) and modelled Cell SPEs'\n"
                "set xtics 1\nset xrange [0.7:%u.3]\nset grid\nset key top left font ',9'\n",
                PERF_DEPTH, 100 * PAIRED_LEVEL, per_tracer);
    figures_cat(&gp, "set title 'measured speed-up'\nset xlabel 'workers'\n"
                     "set ylabel 'speed-up over one worker (x)'\nset yrange [0:*]\n"
                     "plot x with lines dt 3 lc rgb '#555555' title 'linear'");
    for (unsigned t = 0; t < 3; t++) {
        const char *n = runtime_tracers[t];
        figures_cat(&gp,
                    ", datafile using (column('workers')+%.2f):(strcol('tracer') eq '%s' && "
                    "column('measured') > 0 ? column('speedup_median') : NaN):'speedup_lo':"
                    "'speedup_hi' with yerrorlines lw 2 pt 7 lc rgb '%s' title '%s'",
                    0.06 * ((int)t - 1), n, figures_colour(n), figures_label(n));
    }
    /* Efficiency, not speed-up: the three modelled curves lie within a
     * few per cent of linear, where speed-ups would hide each other. */
    figures_cat(&gp, "\nset title 'modelled Cell (cost model): efficiency'\n"
                     "set xlabel 'SPEs'\nset ylabel 'speed-up / SPEs (%%)'\nset yrange [*:100.5]\n"
                     "plot ");
    for (unsigned t = 0; t < 3; t++) {
        const char *n = runtime_tracers[t];
        figures_cat(&gp,
                    "%sdatafile using 'workers':(strcol('tracer') eq '%s' ? "
                    "100*column('modelled_speedup')/column('workers') : NaN) with linespoints "
                    "dt %u lw 2 pt %u ps 1.3 lc rgb '%s' title '%s (modelled)'",
                    t ? ", " : "", n, t + 2, 4 + 2 * t, figures_colour(n), figures_label(n));
    }
    figures_cat(&gp, "\nset title 'measured render time'\nset xlabel 'workers'\n"
                     "set ylabel 'render time (ms, log scale)'\nset logscale y\n"
                     "set yrange [*:*]\nset key top right\nplot ");
    for (unsigned t = 0; t < 3; t++) {
        const char *n = runtime_tracers[t];
        figures_cat(&gp,
                    "%sdatafile using (column('workers')+%.2f):(strcol('tracer') eq '%s' && "
                    "column('measured') > 0 ? column('render_ms_median') : NaN):'render_ms_lo':"
                    "'render_ms_hi' with yerrorlines lw 2 pt 7 lc rgb '%s' title '%s'",
                    t ? ", " : "", 0.06 * ((int)t - 1), n, figures_colour(n), figures_label(n));
    }
    figures_cat(&gp, "\nunset multiplot\n");
    return plot(f, "fig2_speedup", &gp, e);
}

static void fig2_table(struct report_section *r, const struct fig2 *s)
{
    fprintf(r->f, "| tracer | workers | measured ms [interval] | measured speed-up [interval] | "
                  "cores kept busy | rounds | modelled Cell ms | modelled speed-up |\n"
                  "|---|---|---|---|---|---|---|---|\n");
    char a[96], b[96];
    for (unsigned i = 0; i < s->nrows; i++) {
        const struct fig2_row *w = &s->rows[i];
        fprintf(r->f, "| %s | %u | ", figures_label(w->tracer), w->k);
        if (w->measured)
            fprintf(r->f, "%s | %s | %.2f | %u | ", est_text(&w->ms, 1, false, a, sizeof a),
                    est_text(&w->speedup, 2, false, b, sizeof b), w->cpu_util, w->ms.n);
        else
            fprintf(r->f, "- | - | - | - | ");
        if (isfinite(w->modelled_ms))
            fprintf(r->f, "%.1f | %.2f |\n", w->modelled_ms, w->modelled_speedup);
        else
            fprintf(r->f, "- | - |\n");
    }
    fputs("\n", r->f);
}

static enum err_status fig2_report(struct figures_ctx *f, const struct fig2 *s,
                                   const struct report_claim *c, unsigned n, struct err *e)
{
    struct report_section r;
    char extra[128];
    snprintf(extra, sizeof extra, "scene %s, depth %u; workers 1..%u", FIG2_SCENE, PERF_DEPTH,
             s->nw);
    enum err_status st =
        section_begin(f, &r, "fig2", "Fig. 2: speed-up over workers (eye)", extra, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§3.9, Fig. 2",
                 "The speed-up for using one to six SPEs is nearly linear (cf. figure 2). "
                 "The memory controller which connects all SPEs to main memory limits the "
                 "parallel processing by only a few percent.");
    fprintf(r.f, "This machine has %u cores, so the measured curve ends at %u workers; the "
                 "modelled curve schedules one render's per-tile modelled cycles over 1..%u "
                 "SPEs (it has no memory contention: only load imbalance and the tile counter "
                 "bend it). A speed-up is the ratio of the one-worker render to the k-worker "
                 "render of the same round.\n\n",
            f->cores, s->nw, FIG2_SPES);
    report_image(&r, "fig2_speedup.png", "Fig. 2");
    fig2_table(&r, s);
    const char *why = verdict_is(&c[0], REPORT_HOLDS)
                          ? "Workers share nothing but the tile counter, as on the Cell; the "
                            "measured speed-up is nearly linear here too."
                      : verdict_is(&c[0], REPORT_UNMEASURED)
                          ? "Other processes held the cores in this run (see 'cores kept "
                            "busy'), so the measured curve says nothing about the tracers."
                      : verdict_is(&c[0], REPORT_NOISE)
                          ? "The measured efficiency's interval still straddles the threshold "
                            "after the most rounds this run allows."
                          : "Workers share nothing but the tile counter, yet the measured "
                            "curve falls short: see the mechanism beside the claim.";
    return section_end(&r, c, n, why, "fig2_speedup", e);
}

enum err_status figures_fig2(struct figures_ctx *f, struct err *e)
{
    struct fig2 s = {.nw = f->cores < FIG2_MAX_WORKERS ? f->cores : FIG2_MAX_WORKERS};
    const unsigned per_tracer = s.nw > FIG2_SPES ? s.nw : FIG2_SPES;
    s.nrows = 3 * per_tracer;
    s.rows = calloc(s.nrows, sizeof *s.rows);
    struct run_setup su[3];
    memset(su, 0, sizeof su);
    enum err_status st = s.rows ? points_alloc(&s.ps, 3 * s.nw, e) : set_fail(e);
    if (st == ERR_OK)
        st = run_setup(FIG2_SCENE, NULL, runtime_tracers[0], &f->cli->desc, &su[0], e);
    for (unsigned t = 1; st == ERR_OK && t < 3; t++)
        st = run_setup_same_scene(&su[0], runtime_tracers[t], &f->cli->desc, &su[t], e);
    figures_begin(f, figures_time_steps(f, 3 * s.nw) + 3);
    for (unsigned t = 0; st == ERR_OK && t < 3; t++)
        for (unsigned k = 0; k < per_tracer; k++) {
            struct fig2_row *w = &s.rows[t * per_tracer + k];
            *w = (struct fig2_row){.tracer = runtime_tracers[t], .k = k + 1,
                                   .measured = k < s.nw, .modelled_ms = (double)NAN,
                                   .modelled_speedup = (double)NAN,
                                   .cpu_util = (double)NAN, .point = -1};
            if (k >= s.nw)
                continue;
            unsigned i = t * s.nw + k;
            w->point = (int)i;
            snprintf(s.ps.label[i], sizeof s.ps.label[i], "%s, %u worker%s", runtime_tracers[t],
                     k + 1, k ? "s" : "");
            s.ps.p[i].setup = &su[t];
            s.ps.p[i].opts = figures_opts(f, PERF_DEPTH);
            s.ps.p[i].opts.spe.workers = k + 1;
        }
    if (st == ERR_OK)
        st = figures_time(f, s.ps.p, s.ps.n, e);
    for (unsigned t = 0; st == ERR_OK && t < 3; t++)
        st = fig2_model(f, &su[t], &s.rows[t * per_tracer], per_tracer, e);
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned n = 0;
    if (st == ERR_OK)
        st = figures_decide(f, s.ps.p, s.ps.n, fig2_judge, &s, c, &n, e);
    if (st == ERR_OK) {
        struct table t = {fig2_cols, sizeof fig2_cols / sizeof fig2_cols[0], s.rows,
                          sizeof *s.rows, s.nrows};
        cJSON *j = figures_json(f, "fig2", "speed-up over workers, eye scene, depth 9: measured "
                                           "on this CPU's cores and modelled Cell SPEs");
        cJSON_AddStringToObject(j, "scene", FIG2_SCENE);
        cJSON_AddNumberToObject(j, "depth", PERF_DEPTH);
        st = figures_emit(f, "fig2_speedup", &t, j, e);
    }
    if (st == ERR_OK)
        st = fig2_plot(f, per_tracer, e);
    if (st == ERR_OK)
        st = fig2_report(f, &s, c, n, e);
    for (unsigned i = 0; s.rows && i < s.nrows; i++)
        samples_free(&s.rows[i].speedup);
    free(s.rows);
    points_free(&s.ps);
    for (unsigned t = 0; t < 3; t++)
        run_teardown(&su[2 - t]);
    return st;
}

/* ---- Fig. 6 ------------------------------------------------------------ */

enum { FIG6_ROWS = FIGURES_NSCENES * FIGURES_NTRACERS };

struct fig6 {
    struct point_set ps; /* row i: render point i, build point FIG6_ROWS + i */
    struct tracer_desc ppu; /* the builds' description: one thread, as the paper's PPU */
    struct run_setup su[FIG6_ROWS];
    struct fig6_row rows[FIG6_ROWS];
    char phases[FIG6_ROWS][512];
};

static void fig6_refresh(struct fig6 *s)
{
    for (unsigned i = 0; i < FIG6_ROWS; i++) {
        struct fig6_row *r = &s->rows[i];
        const struct figures_point *render = &s->ps.p[i], *build = &s->ps.p[FIG6_ROWS + i];
        r->render = render->ms;
        r->build = build->ms;
        samples_free(&r->tti);
        r->tti = judge_fig6_tti(r);
    }
}

static unsigned fig6_judge(void *arg, struct report_claim *c)
{
    struct fig6 *s = arg;
    fig6_refresh(s);
    return judge_fig6(s->rows, FIG6_ROWS, c);
}

/* Counts and build facts of each row, from the first timed render and build. */
static void fig6_facts(struct fig6 *s)
{
    for (unsigned i = 0; i < FIG6_ROWS; i++) {
        struct fig6_row *r = &s->rows[i];
        const struct figures_point *p = &s->ps.p[i];
        const struct build_stats *b = &s->ps.p[FIG6_ROWS + i].build;
        r->modelled_ms = p->modelled_cell_ms >= 0 ? p->modelled_cell_ms : (double)NAN;
        r->rays = p->ctr.rays;
        r->cells_stepped = p->ctr.cells_stepped;
        r->packet_tests = p->ctr.packet_tests;
        r->node_visits = p->ctr.node_visits;
        r->leaf_visits = p->ctr.leaf_visits;
        r->build_bytes = b->bytes;
        r->build_detail = b->detail;
        run_build_phases_text(b, s->phases[i], sizeof s->phases[i]);
        r->build_phases = s->phases[i];
    }
}

static const struct col fig6_cols[] = {
    TABLE_COL("scene", COL_TEXT, struct fig6_row, scene),
    TABLE_COL("scene_index", COL_UNSIGNED, struct fig6_row, scene_index),
    TABLE_COL("tracer", COL_TEXT, struct fig6_row, tracer),
    TABLE_COL("tracer_index", COL_UNSIGNED, struct fig6_row, tracer_index),
    TABLE_COL("build_ms", COL_SAMPLES, struct fig6_row, build),
    TABLE_COL("render_ms", COL_SAMPLES, struct fig6_row, render),
    TABLE_COL("tti_ms", COL_SAMPLES, struct fig6_row, tti),
    TABLE_COL("modelled_cell_ms", COL_NUM, struct fig6_row, modelled_ms),
    TABLE_COL("rays", COL_UINT, struct fig6_row, rays),
    TABLE_COL("cells_stepped", COL_UINT, struct fig6_row, cells_stepped),
    TABLE_COL("packet_tests", COL_UINT, struct fig6_row, packet_tests),
    TABLE_COL("node_visits", COL_UINT, struct fig6_row, node_visits),
    TABLE_COL("leaf_visits", COL_UINT, struct fig6_row, leaf_visits),
    TABLE_COL("build_bytes", COL_UINT, struct fig6_row, build_bytes),
    TABLE_COL("build_detail", COL_TEXT, struct fig6_row, build_detail),
    TABLE_COL("build_phases", COL_TEXT, struct fig6_row, build_phases),
};

/* Points with interval bars on log axes: a bar's length on a log axis
 * means nothing, a point's height does. */
static enum err_status fig6_plot(struct figures_ctx *f, struct err *e)
{
    static const struct {
        const char *col, *title, *ylabel;
        bool interval;
        unsigned ntracers;
    } panels[4] = {
        {"build_ms", "build time (fresh builds)", "build time (ms, log scale)", true,
         FIGURES_NTRACERS},
        {"render_ms", "render time (measured)", "render time (ms, log scale)", true,
         FIGURES_NTRACERS},
        {"tti_ms", "time to image = build + render, per round", "time to image (ms, log scale)",
         true, FIGURES_NTRACERS},
        {"modelled_cell_ms", "modelled Cell render time (cost model)",
         "modelled render time (ms, log scale)", false, 3},
    };
    struct figures_text gp = {0};
    figures_cat(&gp,
                FIGURES_GP_CSV
                "set multiplot title 'Fig. 6: 3 scenes x 5 tracers, %ux%u, depth %u (medians "
                "with %.0f %% intervals; modelled: %u SPEs)' font ',12'\n"
                "set logscale y\nset grid ytics\nset xrange [-0.5:2.5]\n"
                "set xtics ('spherebox' 0, 'eye' 1, 'forest' 2)\nunset key\n",
                f->width, f->height, PERF_DEPTH, 100 * PAIRED_LEVEL, f->spes);
    for (unsigned p = 0; p < 4; p++) {
        figures_panel(&gp, 2, 2, p, 0.06, 0.07);
        figures_cat(&gp, "set title '%s'\nset ylabel '%s'\nplot ", panels[p].title,
                    panels[p].ylabel);
        for (unsigned t = 0; t < panels[p].ntracers; t++) {
            const char *x = "column('scene_index')+(column('tracer_index')-2)*0.15";
            if (panels[p].interval)
                figures_cat(&gp,
                            "%sdatafile using (%s):(column('tracer_index')==%u ? "
                            "column('%s_median') : NaN):'%s_lo':'%s_hi' with yerrorbars pt 7 "
                            "ps 1.2 lw 1.5 lc rgb '%s' title '%s'",
                            t ? ", " : "", x, t, panels[p].col, panels[p].col, panels[p].col,
                            figures_colour(figures_tracers[t]), figures_label(figures_tracers[t]));
            else
                figures_cat(&gp,
                            "%sdatafile using (%s):(column('tracer_index')==%u ? column('%s') : "
                            "NaN) with points pt 5 ps 1.4 lc rgb '%s' title '%s'",
                            t ? ", " : "", x, t, panels[p].col, figures_colour(figures_tracers[t]),
                            figures_label(figures_tracers[t]));
        }
        figures_cat(&gp, "\n");
    }
    figures_tracer_key(&gp, 0.06, "with points pt 7 ps 1.5 lc rgb '%s'");
    figures_cat(&gp, "unset multiplot\n");
    return plot(f, "fig6_build_render_tti", &gp, e);
}

static void fig6_table(struct report_section *r, const struct fig6 *s)
{
    fprintf(r->f, "| scene | tracer | build ms [interval] | render ms [interval] | time to "
                  "image ms [interval] | rounds | modelled Cell ms |\n"
                  "|---|---|---|---|---|---|---|\n");
    char a[96], b[96], c[96];
    for (unsigned i = 0; i < FIG6_ROWS; i++) {
        const struct fig6_row *w = &s->rows[i];
        fprintf(r->f, "| %s | %s | %s | %s | %s | %u | ", w->scene, figures_label(w->tracer),
                est_text(&w->build, 1, false, a, sizeof a),
                est_text(&w->render, 1, false, b, sizeof b),
                est_text(&w->tti, 1, false, c, sizeof c), w->render.n);
        if (isfinite(w->modelled_ms))
            fprintf(r->f, "%.1f |\n", w->modelled_ms);
        else
            fprintf(r->f, "- |\n");
    }
    fprintf(r->f, "\nBuild phases (first timed build of each):\n\n");
    for (unsigned i = 0; i < FIG6_ROWS; i++)
        if (*s->phases[i])
            fprintf(r->f, "- %s, %s: %s\n", s->rows[i].scene, s->rows[i].tracer, s->phases[i]);
    fputs("\n", r->f);
}

static enum err_status fig6_report(struct figures_ctx *f, const struct fig6 *s,
                                   const struct report_claim *c, unsigned n, struct err *e)
{
    struct report_section r;
    char extra[64];
    snprintf(extra, sizeof extra, "depth %u for every scene", PERF_DEPTH);
    enum err_status st = section_begin(f, &r, "fig6",
                                       "Fig. 6: build time, render time and time-to-image", extra, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§4.2",
                 "both the uniform grid and the hierarchical grid are built faster than the "
                 "BIH structure [...] sphereBox [...] Both grid-based ray tracers are "
                 "advantageous over the BIH [...] In the eye-scene all ray tracers are almost "
                 "equally fast, only the overhead of the hierarchical grid does not pay off "
                 "[...] The fairy scene [...] shows a clear advantage of the BIH [...] the "
                 "hierarchical grid is the better one of the grids. [...] For the fairy scene "
                 "the BIH ray tracer suffers from the very slow buildtime, leading to even "
                 "slower performance than the uniform grid.");
    fprintf(r.f, "All scenes at depth %u (the paper rendered each scene at its usual depth and "
                 "does not state it; 9 is Fig. 7 and 8's deepest). Each round builds every "
                 "acceleration structure afresh over the loaded scene and renders with every "
                 "tracer, in alternating order, so build and render ratios pair round by "
                 "round. Every build runs on one thread, as the paper's PPU builds did, "
                 "Embree's too (the scaling section has the threaded builds, ours).\n\n",
            PERF_DEPTH);
    report_image(&r, "fig6_build_render_tti.png", "Fig. 6");
    fig6_table(&r, s);
    struct figures_text why = {0};
    figures_cat(&why, "Render-time claims are judged twice: measured on this CPU and modelled "
                      "for the Cell (grid, hgrid, bih only). ");
    if (falls_short(&c[0]) || falls_short(&c[1]))
        figures_cat(&why, "The builds do not order as on the PPU. Each build's phases and "
                          "the kernel's share of its time (fresh pages provided and cleared) "
                          "are listed above; the scaling section follows both over scene "
                          "size. ");
    if (falls_short(&c[2]) && verdict_is(&c[7], REPORT_HOLDS))
        figures_cat(&why, "On spherebox the cost model, which charges the Cell's DMA and atomic "
                          "latencies, keeps the grids ahead of BIH, but on this CPU the packet "
                          "tracer is not slower: caches hide much of what its incoherent "
                          "secondary packets would wait for on an SPE (see the counts beside "
                          "the claim). ");
    report_claims(&r, c, n, figures_str(&why));
    figures_text_free(&why);
    report_data_files(&r, "fig6_build_render_tti");
    return report_end(&r, e);
}

/* Setups of every scene and tracer, and their render and build points. */
static enum err_status fig6_points(struct figures_ctx *f, struct fig6 *s, struct err *e)
{
    enum err_status st = points_alloc(&s->ps, 2 * FIG6_ROWS, e);
    s->ppu = f->cli->desc;
    s->ppu.build_threads = 1;
    for (unsigned sc = 0; st == ERR_OK && sc < FIGURES_NSCENES; sc++)
        for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
            unsigned i = sc * FIGURES_NTRACERS + t;
            struct run_setup *base = &s->su[sc * FIGURES_NTRACERS];
            st = t == 0 ? run_setup(figures_scenes[sc], NULL, figures_tracers[t], &f->cli->desc,
                                    base, e)
                        : run_setup_same_scene(base, figures_tracers[t], &f->cli->desc,
                                               &s->su[i], e);
            s->rows[i] = (struct fig6_row){.scene = figures_scenes[sc],
                                           .tracer = figures_tracers[t], .scene_index = sc,
                                           .tracer_index = t, .point = (int)i,
                                           .build_point = (int)(FIG6_ROWS + i)};
            struct figures_point *render = &s->ps.p[i], *build = &s->ps.p[FIG6_ROWS + i];
            snprintf(s->ps.label[i], sizeof s->ps.label[i], "%s on %s", figures_tracers[t],
                     figures_scenes[sc]);
            render->setup = &s->su[i];
            render->opts = figures_opts(f, PERF_DEPTH);
            snprintf(s->ps.label[FIG6_ROWS + i], sizeof s->ps.label[0], "build %s over %s",
                     figures_tracers[t], figures_scenes[sc]);
            build->setup = base;
            build->build_tracer = figures_tracers[t];
            build->build_desc = &s->ppu;
        }
    return st;
}

enum err_status figures_fig6(struct figures_ctx *f, struct err *e)
{
    struct fig6 *s = calloc(1, sizeof *s);
    if (!s)
        return set_fail(e);
    figures_begin(f, figures_time_steps(f, 2 * FIG6_ROWS));
    enum err_status st = fig6_points(f, s, e);
    if (st == ERR_OK)
        st = figures_time(f, s->ps.p, s->ps.n, e);
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned n = 0;
    if (st == ERR_OK) {
        fig6_facts(s);
        st = figures_decide(f, s->ps.p, s->ps.n, fig6_judge, s, c, &n, e);
    }
    if (st == ERR_OK) {
        struct table t = {fig6_cols, sizeof fig6_cols / sizeof fig6_cols[0], s->rows,
                          sizeof *s->rows, FIG6_ROWS};
        cJSON *j = figures_json(f, "fig6", "build time, render time and time-to-image, 3 scenes "
                                           "x 5 tracers, depth 9");
        cJSON_AddNumberToObject(j, "depth", PERF_DEPTH);
        st = figures_emit(f, "fig6_build_render_tti", &t, j, e);
    }
    if (st == ERR_OK)
        st = fig6_plot(f, e);
    if (st == ERR_OK)
        st = fig6_report(f, s, c, n, e);
    for (unsigned i = 0; i < FIG6_ROWS; i++)
        samples_free(&s->rows[i].tti);
    points_free(&s->ps);
    for (unsigned i = FIG6_ROWS; i-- > 0;)
        run_teardown(&s->su[i]);
    free(s);
    return st;
}

/* ---- Fig. 8 ------------------------------------------------------------ */

/* Fig. 8's tracers: the paper's three and Embree's single rays, the first
 * FIG8_NTRACERS of figures_tracers (Embree's packets carry no claim here
 * and would add a fifth of the figure's time). */
enum { FIG8_NTRACERS = 4, FIG8_ROWS = FIG8_DEPTHS * FIG8_NTRACERS };

struct fig8 {
    struct point_set ps; /* point t * FIG8_DEPTHS + d, as the rows */
    struct fig8_row rows[FIG8_ROWS]; /* tracer by tracer: each plotted series unbroken */
};

static unsigned fig8_judge(void *arg, struct report_claim *c)
{
    struct fig8 *s = arg;
    for (unsigned i = 0; i < FIG8_ROWS; i++)
        s->rows[i].ms = s->ps.p[s->rows[i].point].ms;
    return judge_fig8(s->rows, FIG8_ROWS, c);
}

/* Counts of each row from its first timed render. */
static void fig8_facts(struct fig8 *s)
{
    for (unsigned i = 0; i < FIG8_ROWS; i++) {
        struct fig8_row *r = &s->rows[i];
        const struct figures_point *p = &s->ps.p[r->point];
        r->modelled_ms = p->modelled_cell_ms >= 0 ? p->modelled_cell_ms : (double)NAN;
        r->rays = p->ctr.rays;
        uint64_t active = 0, total = 0;
        for (unsigned k = 0; k <= r->depth; k++) {
            active += p->ctr.lanes_active_per_depth[k];
            total += p->ctr.lanes_total_per_depth[k];
        }
        r->lane_share = total ? (double)active / (double)total : (double)NAN;
    }
}

static const struct col fig8_cols[] = {
    TABLE_COL("tracer", COL_TEXT, struct fig8_row, tracer),
    TABLE_COL("depth", COL_UNSIGNED, struct fig8_row, depth),
    TABLE_COL("render_ms", COL_SAMPLES, struct fig8_row, ms),
    TABLE_COL("modelled_cell_ms", COL_NUM, struct fig8_row, modelled_ms),
    TABLE_COL("rays", COL_UINT, struct fig8_row, rays),
    TABLE_COL("lane_utilisation", COL_NUM, struct fig8_row, lane_share),
};

static enum err_status fig8_plot(struct figures_ctx *f, struct err *e)
{
    struct figures_text gp = {0};
    figures_cat(&gp,
                FIGURES_GP_CSV
                "set multiplot layout 1,2 title 'Fig. 8: spherebox, %ux%u, render time over "
                "recursion depth'\nset xlabel 'maximum recursion depth (0 = ray casting)'\n"
                "set xtics 1\nset xrange [-0.3:9.3]\nset grid\nset key top left font ',9'\n"
                "set yrange [0:*]\n",
                f->width, f->height);
    figures_cat(&gp, "set title 'measured on this CPU, %u workers (medians, %.0f %% intervals)'\n"
                     "set ylabel 'render time (ms)'\nplot ",
                f->workers, 100 * PAIRED_LEVEL);
    for (unsigned t = 0; t < FIG8_NTRACERS; t++)
        figures_cat(&gp,
                    "%sdatafile using 'depth':(strcol('tracer') eq '%s' ? "
                    "column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with "
                    "yerrorlines lw 2 pt %u lc rgb '%s' title '%s'",
                    t ? ", " : "", figures_tracers[t], 5 + 2 * t,
                    figures_colour(figures_tracers[t]), figures_label(figures_tracers[t]));
    figures_cat(&gp, "\nset title 'modelled Cell time, %u SPEs (cost model)'\n"
                     "set ylabel 'modelled render time (ms)'\nplot ",
                f->spes);
    for (unsigned t = 0; t < 3; t++)
        figures_cat(&gp,
                    "%sdatafile using 'depth':(strcol('tracer') eq '%s' ? "
                    "column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt %u "
                    "lc rgb '%s' title '%s (modelled)'",
                    t ? ", " : "", figures_tracers[t], 5 + 2 * t,
                    figures_colour(figures_tracers[t]), figures_label(figures_tracers[t]));
    figures_cat(&gp, "\nunset multiplot\n");
    return plot(f, "fig8_depth", &gp, e);
}

static const struct fig8_row *fig8_at(const struct fig8 *s, unsigned t, unsigned d)
{
    return &s->rows[t * FIG8_DEPTHS + d];
}

static void fig8_table(struct report_section *r, const struct fig8 *s)
{
    fprintf(r->f, "Measured: median [%.0f %% interval] of the rounds; modelled: the cost "
                  "model.\n\n| depth | rays |",
            100 * PAIRED_LEVEL);
    for (unsigned t = 0; t < FIG8_NTRACERS; t++)
        fprintf(r->f, " %s ms |", figures_label(figures_tracers[t]));
    for (unsigned t = 0; t < 3; t++)
        fprintf(r->f, " %s modelled ms |", figures_label(figures_tracers[t]));
    fprintf(r->f, " BIH active lanes |\n|---|---|");
    for (unsigned t = 0; t < FIG8_NTRACERS + 3 + 1; t++)
        fprintf(r->f, "---|");
    fputs("\n", r->f);
    char a[96];
    for (unsigned d = 0; d < FIG8_DEPTHS; d++) {
        fprintf(r->f, "| %u | %llu |", d, (unsigned long long)fig8_at(s, 0, d)->rays);
        for (unsigned t = 0; t < FIG8_NTRACERS; t++)
            fprintf(r->f, " %s |", est_text(&fig8_at(s, t, d)->ms, 1, false, a, sizeof a));
        for (unsigned t = 0; t < 3; t++)
            fprintf(r->f, " %.1f |", fig8_at(s, t, d)->modelled_ms);
        fprintf(r->f, " %.1f %% |\n", 100 * fig8_at(s, 2, d)->lane_share);
    }
    fputs("\n", r->f);
}

static enum err_status fig8_report(struct figures_ctx *f, const struct fig8 *s,
                                   const struct report_claim *c, unsigned n, struct err *e)
{
    struct report_section r;
    enum err_status st = section_begin(f, &r, "fig8",
                                       "Fig. 8: render time over recursion depth (spherebox)",
                                       "scene spherebox, depth 0..9", e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§4.3",
                 "Starting at a depth of four, the render times for the grids are stable [...] "
                 "The few additional rays don't influence the rendering very much. For the "
                 "BIH-ray tracer the times increase for every additional recursion step, which "
                 "indicates a bad efficiency for the ray packets from a recursion depth of 3 "
                 "upwards.");
    report_image(&r, "fig8_depth.png", "Fig. 8");
    fig8_table(&r, s);
    const struct fig8_row *g4 = fig8_at(s, 0, 4), *g9 = fig8_at(s, 0, 9),
                          *b0 = fig8_at(s, 2, 0), *b9 = fig8_at(s, 2, 9);
    char why[768];
    snprintf(why, sizeof why,
             "From depth 4 to 9 the image gains %.1f %% more rays, which bounds what a tracer "
             "whose cost follows its rays should add. BIH's active lanes fall from %.1f %% "
             "(primary rays only) to %.1f %% over all depths at depth 9: packets of secondary "
             "rays carry mostly idle lanes; %s",
             100 * (figures_ratio((double)g9->rays, (double)g4->rays) - 1), 100 * b0->lane_share,
             100 * b9->lane_share,
             verdict_is(&c[1], REPORT_HOLDS) ? "and its measured time keeps rising as the paper saw."
             : verdict_is(&c[1], REPORT_NOISE)
                 ? "whether its measured time keeps rising is still undecided after the most "
                   "rounds this run allows."
             : verdict_is(&c[4], REPORT_HOLDS)
                 ? "the modelled Cell time shows the paper's rise, but on this CPU the idle lanes "
                   "cost less and the measured time does not keep rising."
                 : "yet neither the measured nor the modelled time keeps rising at every step "
                   "here.");
    return section_end(&r, c, n, why, "fig8_depth", e);
}

enum err_status figures_fig8(struct figures_ctx *f, struct err *e)
{
    struct fig8 *s = calloc(1, sizeof *s);
    if (!s)
        return set_fail(e);
    struct run_setup su[FIG8_NTRACERS];
    memset(su, 0, sizeof su);
    enum err_status st = points_alloc(&s->ps, FIG8_ROWS, e);
    if (st == ERR_OK)
        st = run_setup(FIG8_SCENE, NULL, figures_tracers[0], &f->cli->desc, &su[0], e);
    for (unsigned t = 1; st == ERR_OK && t < FIG8_NTRACERS; t++)
        st = run_setup_same_scene(&su[0], figures_tracers[t], &f->cli->desc, &su[t], e);
    figures_begin(f, figures_time_steps(f, FIG8_ROWS));
    /* Every depth and tracer in the same rounds, a tracer's depths one
     * after another: its claims compare its own depths (t(9) / t(4)), which
     * are then measured seconds apart, not a whole round. */
    for (unsigned t = 0; st == ERR_OK && t < FIG8_NTRACERS; t++)
        for (unsigned d = 0; d < FIG8_DEPTHS; d++) {
            unsigned k = t * FIG8_DEPTHS + d;
            s->rows[t * FIG8_DEPTHS + d] =
                (struct fig8_row){.tracer = figures_tracers[t], .depth = d, .point = (int)k};
            snprintf(s->ps.label[k], sizeof s->ps.label[k], "%s depth %u", figures_tracers[t], d);
            s->ps.p[k].setup = &su[t];
            s->ps.p[k].opts = figures_opts(f, d);
        }
    if (st == ERR_OK)
        st = figures_time(f, s->ps.p, s->ps.n, e);
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned n = 0;
    if (st == ERR_OK) {
        fig8_facts(s);
        st = figures_decide(f, s->ps.p, s->ps.n, fig8_judge, s, c, &n, e);
    }
    if (st == ERR_OK) {
        struct table t = {fig8_cols, sizeof fig8_cols / sizeof fig8_cols[0], s->rows,
                          sizeof *s->rows, FIG8_ROWS};
        cJSON *j = figures_json(f, "fig8", "render time over recursion depth 0..9, spherebox");
        cJSON_AddStringToObject(j, "scene", FIG8_SCENE);
        st = figures_emit(f, "fig8_depth", &t, j, e);
    }
    if (st == ERR_OK)
        st = fig8_plot(f, e);
    if (st == ERR_OK)
        st = fig8_report(f, s, c, n, e);
    points_free(&s->ps);
    for (unsigned t = FIG8_NTRACERS; t-- > 0;)
        run_teardown(&su[t]);
    free(s);
    return st;
}

/* ---- Table 1 ----------------------------------------------------------- */

/* One pattern of the table as emitted. */
struct table1_line {
    const char *pattern, *column, *method;
    unsigned index;
    double modelled_cycles, modelled_ns, modelled_run_cycles, swc_hit_rate;
    struct samples ns; /* measured per load, a repeat each */
};

static const struct col table1_cols[] = {
    TABLE_COL("pattern", COL_TEXT, struct table1_line, pattern),
    TABLE_COL("index", COL_UNSIGNED, struct table1_line, index),
    TABLE_COL("paper_column", COL_TEXT, struct table1_line, column),
    TABLE_COL("modelled_cycles", COL_NUM, struct table1_line, modelled_cycles),
    TABLE_COL("modelled_ns", COL_NUM, struct table1_line, modelled_ns),
    TABLE_COL("modelled_run_cycles", COL_NUM, struct table1_line, modelled_run_cycles),
    TABLE_COL("measured_ns", COL_SAMPLES, struct table1_line, ns),
    TABLE_COL("swc_hit_rate", COL_NUM, struct table1_line, swc_hit_rate),
    TABLE_COL("method", COL_TEXT, struct table1_line, method),
};

/* The judge's rows: the methods its rules name, from the table's patterns. */
static void table1_judge_rows(const struct table1_line *l, struct table1_load_row *r)
{
    static const struct {
        enum table1_method_id id;
        enum table1_pattern pattern;
    } map[T1_METHODS] = {
        {T1_DMA_SYNC, TABLE1_dma_sync},       {T1_DMA_ASYNC, TABLE1_dma_async},
        {T1_ATOMIC_SYNC, TABLE1_atomic_sync}, {T1_ATOMIC_ASYNC, TABLE1_atomic_async},
        {T1_CACHE_HOT, TABLE1_swc_hot},       {T1_CACHE_COLD, TABLE1_swc},
    };
    for (unsigned i = 0; i < T1_METHODS; i++) {
        const struct table1_line *x = &l[map[i].pattern];
        r[map[i].id] = (struct table1_load_row){.method = x->pattern,
                                                .paper_cycles = x->modelled_cycles,
                                                .modelled_cycles = x->modelled_cycles,
                                                .ns = x->ns};
    }
}

static enum err_status table1_plot(struct figures_ctx *f, const struct table1_result *t,
                                   struct err *e)
{
    struct figures_text gp = {0};
    figures_cat(&gp,
                FIGURES_GP_CSV
                "set title 'Table 1: cost of one 8-byte load from main memory (%s, %zu MiB "
                "buffer)'\nset ylabel 'ns per load (log scale)'\nset logscale y\nset grid ytics\n"
                "set xrange [-0.6:%u.6]\nset key top right box opaque\nset rmargin 8\n"
                "set xtics rotate by -20 nomirror\n",
                t->cpu, t->opts.bytes >> 20, TABLE1_NPATTERNS - 1);
    figures_cat(&gp,
                "plot datafile using ($2-0.12):'modelled_ns':xtic(3) with points pt 5 ps 1.6 "
                "lc rgb '#1f77b4' title 'modelled: Cell SPE (paper Table 1 cycles at 3.2 GHz)', "
                "'' using ($2+0.12):'measured_ns_median':'measured_ns_lo':'measured_ns_hi' with "
                "yerrorbars pt 7 ps 1.6 lw 1.5 lc rgb '#d62728' title 'measured: this CPU "
                "through the cellrt runtime (median, %.0f %% interval)'\n",
                100 * PAIRED_LEVEL);
    return plot(f, "table1_load_costs", &gp, e);
}

static enum err_status table1_text(struct figures_ctx *f, const struct table1_result *t,
                                   struct err *e)
{
    struct results_file txt;
    enum err_status st = results_open(&txt, f->dir, "table1_load_costs.txt", e);
    if (st != ERR_OK)
        return st;
    struct provenance pv;
    char line[1024];
    provenance_get(&pv);
    provenance_line(&pv, line, sizeof line);
    fprintf(txt.f, "# %s\n\n", line);
    table1_print(t, txt.f);
    return results_close(&txt, e);
}

static enum err_status table1_report(struct figures_ctx *f, const struct table1_result *t,
                                     const struct table1_line *l, const struct report_claim *c,
                                     unsigned n, struct err *e)
{
    struct report_section r;
    char extra[200];
    snprintf(extra, sizeof extra,
             "%zu MiB buffer, %u loads per pattern, %u repeats in alternating pattern order, "
             "1 worker",
             t->opts.bytes >> 20, t->opts.loads, t->opts.repeats);
    enum err_status st = section_begin(f, &r, "table1",
                                       "Table 1: cost of loading 8 bytes from main memory",
                                       extra, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§3.4, Table 1",
                 "This operation implements a high priority, 128 Byte load in about 200 - 300 "
                 "processor cycles, opposed to at least 800 - 900 cycles latency needed for a "
                 "standard DMA access. [...] By using an asynchronous atomic load, the latency "
                 "can be minimized without the need of a software managed cache.");
    fprintf(r.f, "The modelled half is the cost model's constants, which are the paper's "
                 "Table 1, so it matches the paper by construction; the verdicts read the "
                 "measured half, as ratios of patterns measured in the same repeat.%s\n\n",
            f->quick ? " **--quick: the 4 MiB buffer fits in this CPU's caches, so the measured "
                       "half says little about main memory.**"
                     : "");
    report_image(&r, "table1_load_costs.png", "Table 1");
    fprintf(r.f, "| pattern | paper cycles (modelled) | modelled ns @3.2 GHz | measured ns "
                 "[interval] |\n|---|---|---|---|\n");
    char a[96];
    for (unsigned p = 0; p < TABLE1_NPATTERNS; p++)
        fprintf(r.f, "| %s | %.0f | %.1f | %s |\n", l[p].column, l[p].modelled_cycles,
                l[p].modelled_ns, est_text(&l[p].ns, 1, false, a, sizeof a));
    fputs("\n", r.f);
    char why[512];
    snprintf(why, sizeof why,
             "On a CPU an atomic line load and a DMA are both ordinary loads through the same "
             "caches, so what the Cell's atomic unit bought (priority and a short path) %s; "
             "keeping %u loads in flight, the asynchronous patterns, is what hides latency "
             "here.",
             verdict_is(&c[0], REPORT_HOLDS)     ? "shows here as well"
             : verdict_is(&c[0], REPORT_PARTLY) ? "shows only weakly here"
                                                 : "does not exist here",
             TABLE1_INFLIGHT);
    return section_end(&r, c, n, why, "table1_load_costs", e);
}

enum err_status figures_table1(struct figures_ctx *f, struct err *e)
{
    struct table1_opts o;
    if (f->quick)
        table1_opts_quick(&o);
    else
        table1_opts_default(&o);
    /* Repeats are cheap here (milliseconds each): every repeat the budget
     * allows, so no claim waits for more. */
    o.repeats = f->max_rounds < TABLE1_MAX_REPEATS ? f->max_rounds : TABLE1_MAX_REPEATS;
    o.mode = f->cli->render.spe.dma;
    struct table1_result *t = calloc(1, sizeof *t);
    struct table1_line l[TABLE1_NPATTERNS];
    memset(l, 0, sizeof l);
    if (!t)
        return set_fail(e);
    figures_begin(f, 1);
    enum err_status st = table1_run(&o, t, e);
    figures_step(f, "table1");
    for (unsigned p = 0; st == ERR_OK && p < TABLE1_NPATTERNS; p++) {
        const struct table1_row *w = &t->rows[p];
        l[p] = (struct table1_line){w->name, w->column, w->method, p, w->modelled_cycles,
                                    w->modelled_ns, w->modelled_run_cycles, w->swc_hit_rate,
                                    {0}};
        for (unsigned k = 0; k < t->opts.repeats; k++)
            if (!samples_add(&l[p].ns, w->ns[k]))
                st = set_fail(e);
    }
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned n = 0;
    if (st == ERR_OK) {
        struct table1_load_row jr[T1_METHODS];
        table1_judge_rows(l, jr);
        n = judge_table1(jr, c);
    }
    if (st == ERR_OK)
        st = table1_text(f, t, e);
    if (st == ERR_OK) {
        struct table tb = {table1_cols, sizeof table1_cols / sizeof table1_cols[0], l, sizeof *l,
                           TABLE1_NPATTERNS};
        cJSON *j = figures_json(f, "table1", "cost of one 8-byte load from main memory, five "
                                             "ways, modelled and measured");
        cJSON *full = table1_json(t);
        if (full)
            cJSON_AddItemToObject(j, "table1", full);
        st = figures_emit(f, "table1_load_costs", &tb, j, e);
    }
    if (st == ERR_OK)
        st = table1_plot(f, t, e);
    if (st == ERR_OK)
        st = table1_report(f, t, l, c, n, e);
    for (unsigned p = 0; p < TABLE1_NPATTERNS; p++)
        samples_free(&l[p].ns);
    free(t);
    return st;
}

/* ---- Ablations ---------------------------------------------------------- */

/* The switches, named by their options: the paper's three optimisations,
 * then three of ours. An option called "no-..." turns its optimisation
 * off; any other turns one on (so block-skip is off by default). */
static const struct ablation_switch {
    enum opt_id option;
    const char *title;
    const char *counter; /* the count the switch changes (cell/counters.h) */
    double paper_pct;    /* the paper's gain; NaN for ours */
} switches[] = {
    {OPT_NO_MICROCACHE, "micro-cache (3.5)", "microcache_hits", 20},
    {OPT_NO_UNROLL, "loop unrolling (3.6)", "packet_tests", 10},
    {OPT_NO_DIRECT_SECONDARY, "direct secondary intersection (3.7)", "direct_secondary_hits", 4},
    {OPT_BLOCK_SKIP, "empty-block skipping (ours)", "block_jumps", (double)NAN},
    {OPT_NO_CELL_BOXES, "cell boxes (ours)", "box_culls", (double)NAN},
    {OPT_NO_WALK_ON, "walk-on (ours)", "walk_ons", (double)NAN},
};
#define NSWITCH (sizeof switches / sizeof switches[0])
/* The groups: a tracer on a scene (an index into figures_scenes). The
 * uniform grid on every scene; the hierarchical grid where it has
 * sub-grids: on spherebox it has none (threshold 96) and is the uniform
 * grid cell for cell, so its rows there only repeated the grid's. */
static const struct {
    const char *tracer;
    unsigned scene;
    const char *tic; /* the plot's label */
} ab_groups[] = {
    {"grid", 0, "spherebox\\nUniform Grid"},
    {"grid", 1, "eye\\nUniform Grid"},
    {"grid", 2, "forest\\nUniform Grid"},
    {"hgrid", 1, "eye\\nHier. Grid"},
    {"hgrid", 2, "forest\\nHier. Grid"},
};
/* Per group: the defaults, then each switch flipped alone. */
#define NVARIANT (NSWITCH + 1)
enum { AB_GROUPS = sizeof ab_groups / sizeof ab_groups[0], AB_ROWS = AB_GROUPS * NSWITCH };
/* Points: a row whose switch carries a claim (the paper's three on the
 * uniform grid) is a pair of its own, the defaults then the switch
 * flipped, rendered at once where the run can (figures.h); the others of a
 * group are timed back to back at the run's workers, against one point of
 * the defaults they share. At most two points a row. */
enum { AB_MAX_POINTS = 2 * AB_ROWS };

static bool switch_disables(const struct ablation_switch *w)
{
    return strncmp(options_name(w->option), "no-", 3) == 0;
}

/* Whether the optimisation of w is on in d. */
static bool optimisation_on(const struct ablation_switch *w, const struct tracer_desc *d)
{
    struct tracer_desc x = *d;
    const bool *flag = options_desc_flag(&x, w->option);
    return flag && *flag != switch_disables(w);
}

static uint64_t counter_named(const struct spe_counters *c, const char *name)
{
    for (unsigned i = 0; i < counters_count(); i++)
        if (strcmp(counters_name(i), name) == 0)
            return counters_get(c, i);
    return 0;
}

struct ablations {
    struct point_set ps;
    int point_defaults[AB_ROWS], point_flipped[AB_ROWS]; /* of each row */
    struct tracer_desc desc[AB_GROUPS * NVARIANT]; /* group g's variant v: g * NVARIANT + v */
    struct run_setup su[AB_GROUPS * NVARIANT];
    struct scene *scenes[FIGURES_NSCENES];
    struct ablation_row rows[AB_ROWS]; /* group by group, switch by switch */
};

static unsigned ablations_judge(void *arg, struct report_claim *c)
{
    struct ablations *s = arg;
    for (unsigned i = 0; i < AB_ROWS; i++) {
        struct ablation_row *r = &s->rows[i];
        r->on = s->ps.p[r->point_on].ms;
        r->off = s->ps.p[r->point_off].ms;
        samples_ratio(&r->gain_pct, &r->off, &r->on, 100.0, 1.0);
    }
    return judge_ablations(s->rows, AB_ROWS, c);
}

/* Whether switch w of group g is timed as a pair at once. */
static bool ab_at_once(const struct figures_ctx *f, unsigned g, unsigned w)
{
    return f->at_once && strcmp(ab_groups[g].tracer, "grid") == 0 && !isnan(switches[w].paper_pct);
}

/* Sets up point i of s as variant v of group g (0: the defaults). */
static void ab_point(struct figures_ctx *f, struct ablations *s, unsigned i, unsigned g,
                     unsigned v, const char *what, bool at_once)
{
    struct figures_point *p = &s->ps.p[i];
    snprintf(s->ps.label[i], sizeof s->ps.label[i], "%.8s on %.12s, %.60s", ab_groups[g].tracer,
             figures_scenes[ab_groups[g].scene], what);
    p->setup = &s->su[g * NVARIANT + v];
    p->opts = figures_opts(f, PERF_DEPTH);
    if (at_once) {
        p->at_once_with_next = v == 0;
        p->opts.spe.workers = 1;
    }
}

/* The builds of every group's variants, and the points of its rows. */
static enum err_status ablations_points(struct figures_ctx *f, struct ablations *s,
                                        struct err *e)
{
    enum err_status st = points_alloc(&s->ps, AB_MAX_POINTS, e);
    for (unsigned sc = 0; st == ERR_OK && sc < FIGURES_NSCENES; sc++)
        st = scene_load(figures_scenes[sc], NULL, &s->scenes[sc], e);
    unsigned n = 0;
    char what[64];
    for (unsigned g = 0; st == ERR_OK && g < AB_GROUPS; g++) {
        struct run_setup host = {.scene = s->scenes[ab_groups[g].scene]};
        for (unsigned v = 0; st == ERR_OK && v < NVARIANT; v++) {
            unsigned i = g * NVARIANT + v;
            s->desc[i] = f->cli->desc;
            if (v > 0) {
                bool *flag = options_desc_flag(&s->desc[i], switches[v - 1].option);
                *flag = !*flag;
            }
            st = run_setup_same_scene(&host, ab_groups[g].tracer, &s->desc[i], &s->su[i], e);
            figures_step(f, "build");
        }
        int shared = -1;
        for (unsigned w = 0; st == ERR_OK && w < NSWITCH; w++) {
            const unsigned row = g * NSWITCH + w;
            const char *name = options_name(switches[w].option);
            if (ab_at_once(f, g, w)) {
                snprintf(what, sizeof what, "defaults against %s", name);
                ab_point(f, s, n, g, 0, what, true);
                s->point_defaults[row] = (int)n++;
            } else {
                if (shared < 0) {
                    ab_point(f, s, n, g, 0, "defaults", false);
                    shared = (int)n++;
                }
                s->point_defaults[row] = shared;
            }
            snprintf(what, sizeof what, "flipped %s", name);
            ab_point(f, s, n, g, 1 + w, what, ab_at_once(f, g, w));
            s->point_flipped[row] = (int)n++;
        }
    }
    s->ps.n = n;
    return st;
}

/* Rows: which point has each optimisation on, and its counts. */
static void ablations_rows(struct ablations *s)
{
    for (unsigned g = 0; g < AB_GROUPS; g++)
        for (unsigned w = 0; w < NSWITCH; w++) {
            const struct ablation_switch *sw = &switches[w];
            int base = s->point_defaults[g * NSWITCH + w], flipped = s->point_flipped[g * NSWITCH + w];
            bool on_by_default = optimisation_on(sw, &s->desc[g * NVARIANT]);
            int on = on_by_default ? base : flipped, off = on_by_default ? flipped : base;
            const struct figures_point *pon = &s->ps.p[on], *poff = &s->ps.p[off];
            s->rows[g * NSWITCH + w] = (struct ablation_row){
                .scene = figures_scenes[ab_groups[g].scene],
                .tracer = ab_groups[g].tracer,
                .option = options_name(sw->option),
                .title = sw->title,
                .ours = isnan(sw->paper_pct),
                .paper_pct = sw->paper_pct,
                .group = g,
                .switch_index = w,
                .modelled_gain_pct =
                    100 * (figures_ratio(poff->modelled_cell_ms, pon->modelled_cell_ms) - 1),
                .counter_on = counter_named(&pon->ctr, sw->counter),
                .counter_off = counter_named(&poff->ctr, sw->counter),
                .rays = pon->ctr.rays,
                .counter = sw->counter,
                .workers = pon->opts.spe.workers,
                .timing = pon->at_once_with_next || poff->at_once_with_next ? "at once"
                                                                             : "back to back",
                .point_on = on,
                .point_off = off,
            };
        }
}

static const struct col ablation_cols[] = {
    TABLE_COL("tracer", COL_TEXT, struct ablation_row, tracer),
    TABLE_COL("scene", COL_TEXT, struct ablation_row, scene),
    TABLE_COL("option", COL_TEXT, struct ablation_row, option),
    TABLE_COL("switch", COL_TEXT, struct ablation_row, title),
    TABLE_COL("ours", COL_BOOL, struct ablation_row, ours),
    TABLE_COL("group", COL_UNSIGNED, struct ablation_row, group),
    TABLE_COL("switch_index", COL_UNSIGNED, struct ablation_row, switch_index),
    TABLE_COL("paper_pct", COL_NUM, struct ablation_row, paper_pct),
    TABLE_COL("timing", COL_TEXT, struct ablation_row, timing),
    TABLE_COL("workers", COL_UNSIGNED, struct ablation_row, workers),
    TABLE_COL("on_ms", COL_SAMPLES, struct ablation_row, on),
    TABLE_COL("off_ms", COL_SAMPLES, struct ablation_row, off),
    TABLE_COL("gain_pct", COL_SAMPLES, struct ablation_row, gain_pct),
    TABLE_COL("rays", COL_UINT, struct ablation_row, rays),
    TABLE_COL("modelled_gain_pct", COL_NUM, struct ablation_row, modelled_gain_pct),
    TABLE_COL("counter", COL_TEXT, struct ablation_row, counter),
    TABLE_COL("counter_on", COL_UINT, struct ablation_row, counter_on),
    TABLE_COL("counter_off", COL_UINT, struct ablation_row, counter_off),
};

static enum err_status ablations_plot(struct figures_ctx *f, struct err *e)
{
    static const char *const colours[NSWITCH] = {"#1f77b4", "#ff7f0e", "#2ca02c",
                                                 "#9467bd", "#8c564b", "#e377c2"};
    /* NSWITCH bars per group, bar_step apart and centred on the group. */
    const double bar_step = 0.14, bar_first = -0.5 * (NSWITCH - 1) * bar_step;
    struct figures_text gp = {0};
    figures_cat(&gp,
                FIGURES_GP_CSV
                "set multiplot title 'Ablations: gain from each optimisation (switch off -> on), "
                "%ux%u, depth %u' font ',12'\n"
                "set style fill solid 0.85 border -1\nset boxwidth 0.12\nset grid ytics\n"
                "set xrange [-0.5:%u.5]\nunset key\n"
                "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb 'black'\n"
                "set xtics (",
                f->width, f->height, PERF_DEPTH, (unsigned)AB_GROUPS - 1);
    for (unsigned g = 0; g < AB_GROUPS; g++)
        figures_cat(&gp, "%s\"%s\" %u", g ? ", " : "", ab_groups[g].tic, g);
    figures_cat(&gp, ") font ',9'\n");
    for (unsigned p = 0; p < 2; p++) {
        figures_panel(&gp, 2, 1, p, 0.06, 0.14); /* the key below holds four rows */
        figures_cat(&gp, "set title '%s'\nset ylabel '%sgain (%%)'\nplot ",
                    p ? "modelled Cell time (cost model)"
                      : "measured on this CPU (median of per-round gains, bars: its interval)",
                    p ? "modelled " : "");
        for (unsigned w = 0; w < NSWITCH; w++) {
            double x = bar_first + w * bar_step;
            if (p)
                figures_cat(&gp,
                            "%sdatafile using (column('group')+(%.2f)):(column('switch_index')=="
                            "%u ? column('modelled_gain_pct') : NaN) with boxes lc rgb '%s' "
                            "notitle",
                            w ? ", " : "", x, w, colours[w]);
            else
                figures_cat(&gp,
                            "%sdatafile using (column('group')+(%.2f)):(column('switch_index')=="
                            "%u ? column('gain_pct_median') : NaN) with boxes lc rgb '%s' "
                            "notitle, datafile using (column('group')+(%.2f)):"
                            "(column('switch_index')==%u ? column('gain_pct_median') : NaN):"
                            "'gain_pct_lo':'gain_pct_hi' with yerrorbars pt -1 lc rgb 'black' "
                            "notitle",
                            w ? ", " : "", x, w, colours[w], x, w);
        }
        figures_cat(&gp,
                    ", 20 with lines dt 2 lc rgb '%s' notitle, 10 with lines dt 2 lc rgb '%s' "
                    "notitle, 7 with lines dt 3 lc rgb '%s' notitle, 1 with lines dt 3 lc rgb "
                    "'%s' notitle\n",
                    colours[0], colours[1], colours[2], colours[2]);
    }
    enum { NPAPER = 3 };
    const char *titles[NSWITCH + NPAPER + 1], *styles[NSWITCH + NPAPER + 1];
    char style[NSWITCH + NPAPER][64];
    static const char *const paper[NPAPER] = {"paper: micro-cache about 20 %",
                                              "paper: unrolling about 10 %",
                                              "paper: direct secondary 1-7 %"};
    for (unsigned w = 0; w < NSWITCH; w++) {
        snprintf(style[w], sizeof style[w], "with boxes lc rgb '%s'", colours[w]);
        titles[w] = switches[w].title;
        styles[w] = style[w];
    }
    for (unsigned w = 0; w < NPAPER; w++) {
        snprintf(style[NSWITCH + w], sizeof style[0], "with lines dt %d lc rgb '%s'",
                 w < 2 ? 2 : 3, colours[w]);
        titles[NSWITCH + w] = paper[w];
        styles[NSWITCH + w] = style[NSWITCH + w];
    }
    titles[NSWITCH + NPAPER] = "interval of the measured gain";
    styles[NSWITCH + NPAPER] = "with vectors nohead lc rgb 'black'";
    figures_key_strip(&gp, 0.13, titles, styles, NSWITCH + NPAPER + 1);
    figures_cat(&gp, "unset multiplot\n");
    return plot(f, "ablations", &gp, e);
}

static void ablations_table(struct report_section *r, const struct ablations *s)
{
    fprintf(r->f, "| tracer | scene | switch | timed | on ms | off ms | gain %% [interval] | "
                  "rounds | modelled gain %% | count it changes: on / off |\n"
                  "|---|---|---|---|---|---|---|---|---|---|\n");
    char a[96];
    for (unsigned i = 0; i < AB_ROWS; i++) {
        const struct ablation_row *w = &s->rows[i];
        fprintf(r->f, "| %s | %s | %s (`--%s`) | %s, %u worker%s | %.1f | %.1f | %s | %u | %+.1f | "
                      "%s %llu / %llu |\n",
                figures_label(w->tracer), w->scene, w->title, w->option, w->timing, w->workers,
                w->workers == 1 ? "" : "s", figures_median(&w->on),
                figures_median(&w->off), est_text(&w->gain_pct, 1, true, a, sizeof a), w->gain_pct.n,
                w->modelled_gain_pct, w->counter, (unsigned long long)w->counter_on,
                (unsigned long long)w->counter_off);
    }
    fputs("\n", r->f);
}

static enum err_status ablations_report(struct figures_ctx *f, const struct ablations *s,
                                        const struct report_claim *c, unsigned n, struct err *e)
{
    struct report_section r;
    char extra[64];
    snprintf(extra, sizeof extra, "depth %u", PERF_DEPTH);
    enum err_status st = section_begin(f, &r, "ablations",
                                       "Ablations: micro-cache, loop unrolling, direct secondary "
                                       "intersection",
                                       extra, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§3.5",
                 "In scenes producing high coherent rays this can lead to a speed-up of about "
                 "20%, whereas in scenes producing low-coherent rays no drawback is noticed");
    report_quote(&r, "§3.6", "This loop-unrolling showed an increase of performance of about 10%");
    report_quote(&r, "§3.7", "This optimization resulted in a speed-up of 1 to 7%.");
    fprintf(r.f, "Each switch is flipped alone against the defaults (the paper's three "
                 "optimisations, our cell boxes and our walk-on on, our empty-block skipping "
                 "off), and a gain is the median over rounds of 100 (t(off) / t(on) - 1), "
                 "with its %.0f %% interval. The rows the claims read (the paper's three "
                 "switches on the Uniform Grid) are pairs timed %s; their times in the table "
                 "are of one worker (column `workers`). The other rows of a scene and tracer "
                 "are timed back to back at %u workers, in the same rounds, in alternating "
                 "order, against one render of the defaults. The switches marked (ours) are "
                 "beyond the paper and carry no claim. The Hierarchical Grid is ablated where "
                 "it has sub-grids, on eye and forest: on spherebox it has none and is the "
                 "Uniform Grid cell for cell.\n\n",
            100 * PAIRED_LEVEL, figures_pairs_text(f), f->workers);
    report_image(&r, "ablations.png", "Ablations");
    ablations_table(&r, s);
    struct figures_text why = {0};
    figures_cat(&why, "The counts say what each switch changes: the micro-cache saves atomic line "
                      "loads and triangle DMAs of cells a neighbouring ray of the same 8-ray "
                      "iteration already fetched; unrolling changes no count (it only "
                      "schedules two packet tests per loop), so its modelled effect is nil by "
                      "construction; direct intersection resolves secondary rays in their start "
                      "cell; a cell box culls the visits whose ray misses the box of the cell's "
                      "triangles; walk-on sends such a ray on to its next cell in the same "
                      "iteration. ");
    if (falls_short(&c[0]) && verdict_is(&c[3], REPORT_HOLDS))
        figures_cat(&why, "On this CPU a line load that the micro-cache saves usually hits in "
                          "the CPU's own cache, so the measured saving is smaller than the "
                          "modelled one at the Cell's %.0f-cycle atomic latency. ",
                    cost_paper()->atomic_exposed);
    report_claims(&r, c, n, figures_str(&why));
    figures_text_free(&why);
    report_data_files(&r, "ablations");
    return report_end(&r, e);
}

enum err_status figures_ablations(struct figures_ctx *f, struct err *e)
{
    struct ablations *s = calloc(1, sizeof *s);
    if (!s)
        return set_fail(e);
    figures_begin(f, AB_GROUPS * NVARIANT);
    enum err_status st = ablations_points(f, s, e);
    if (st == ERR_OK) {
        f->prog.total += figures_time_steps(f, s->ps.n);
        st = figures_time(f, s->ps.p, s->ps.n, e);
    }
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned n = 0;
    if (st == ERR_OK) {
        ablations_rows(s);
        st = figures_decide(f, s->ps.p, s->ps.n, ablations_judge, s, c, &n, e);
    }
    if (st == ERR_OK) {
        struct table t = {ablation_cols, sizeof ablation_cols / sizeof ablation_cols[0], s->rows,
                          sizeof *s->rows, AB_ROWS};
        cJSON *j = figures_json(f, "ablations",
                                "gain of each optimisation (off -> on), depth 9: the paper's "
                                "three, our empty-block skipping, cell boxes and walk-on");
        cJSON_AddNumberToObject(j, "depth", PERF_DEPTH);
        st = figures_emit(f, "ablations", &t, j, e);
    }
    if (st == ERR_OK)
        st = ablations_plot(f, e);
    if (st == ERR_OK)
        st = ablations_report(f, s, c, n, e);
    for (unsigned i = 0; i < AB_ROWS; i++)
        samples_free(&s->rows[i].gain_pct);
    points_free(&s->ps);
    for (unsigned i = AB_GROUPS * NVARIANT; i-- > 0;)
        run_teardown(&s->su[i]);
    for (unsigned sc = 0; sc < FIGURES_NSCENES; sc++)
        scene_free(s->scenes[sc]);
    free(s);
    return st;
}
