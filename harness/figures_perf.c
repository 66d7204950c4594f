/* The timing figures of rtbench figures: Fig. 2 (speed-up over workers),
 * Fig. 6 (build, render, time-to-image), Fig. 8 (render time over
 * recursion depth), Table 1 (load costs) and the three ablations of the
 * paper's optimisations (§3.5, §3.6, §3.7). Each writes CSV, JSON, a
 * gnuplot plot (PNG and SVG) and its REPORT.md section with verdicts from
 * explicit rules (see figures.h for how points are timed). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/cost.h"
#include "harness/cli.h"
#include "harness/figures.h"
#include "harness/provenance.h"
#include "harness/results.h"
#include "harness/table1.h"
#include "scenes/scene.h"

/* Every figure here renders at the paper's usual depth unless it sweeps it. */
#define PERF_DEPTH 9

/* A time counts as clearly below another when it is below by this share
 * (the spread of repeated renders on a quiet machine is a few per cent). */
#define MARGIN 0.03

#define FIG2_SCENE "eye"
#define FIG2_MAX_SPES 6
#define FIG2_MAX_WORKERS 64
/* Fig. 2: "nearly linear" is at least this parallel efficiency. */
#define FIG2_LINEAR 0.85
#define FIG2_PARTLY 0.70
/* Below this many busy cores per worker, the workers did not get their cores. */
#define FIG2_BUSY 0.80

#define FIG8_SCENE "spherebox"
#define FIG8_DEPTHS 10 /* 0 .. 9 */

static const char *const runtime_tracers[3] = {"grid", "hgrid", "bih"};

static enum err_status set_fail(struct err *e) { return err_set(e, ERR_NOMEM, "out of memory"); }

/* Writes the plot of body, or fails if the text ran out of memory. */
static enum err_status plot(const struct figures_ctx *f, const char *stem, const char *csv,
                            struct figures_text *body, struct err *e)
{
    enum err_status st = body->failed ? set_fail(e)
                                      : results_plot(f->dir, stem, csv, figures_str(body), e);
    figures_text_free(body);
    return st;
}

static void csv_stats(FILE *fp, const struct stats *s)
{
    fprintf(fp, "%.3f,%.3f,%.3f,%.3f,%.3f,%u", s->median, s->q1, s->q3, s->min, s->max, s->n);
}

static void csv_modelled(FILE *fp, double ms)
{
    if (ms >= 0)
        fprintf(fp, "%.3f", ms);
}

/* ---- Fig. 2 ------------------------------------------------------------ */

struct fig2_row {
    struct stats measured;   /* ms at k workers */
    struct stats speedup;    /* per round t(1) / t(k) */
    double cpu_util;         /* cores the render kept busy (CPU time / wall time) */
    double modelled_ms;      /* MODELLED on k SPEs */
};

enum err_status figures_fig2(struct figures_ctx *f, struct err *e)
{
    unsigned nw = f->cores < FIG2_MAX_WORKERS ? f->cores : FIG2_MAX_WORKERS;
    unsigned rows = nw > FIG2_MAX_SPES ? nw : FIG2_MAX_SPES;
    struct fig2_row(*res)[FIG2_MAX_WORKERS] = calloc(3, sizeof *res);
    struct figures_point *pts = calloc(nw, sizeof *pts);
    char(*labels)[48] = calloc(nw, sizeof *labels);
    if (!res || !pts || !labels) {
        free(res), free(pts), free(labels);
        return set_fail(e);
    }
    struct run_setup base;
    enum err_status st = run_setup(FIG2_SCENE, NULL, "grid", &f->cli->desc, &base, e);
    figures_begin(f, 3 * (nw * (f->warmup + f->repeats) + 1));
    const struct cost_model *m = cost_paper();
    for (unsigned t = 0; st == ERR_OK && t < 3; t++) {
        struct run_setup other, *s = &base;
        memset(&other, 0, sizeof other);
        if (t > 0) {
            st = run_setup_same_scene(&base, runtime_tracers[t], &f->cli->desc, &other, e);
            s = &other;
        }
        for (unsigned k = 0; st == ERR_OK && k < nw; k++) {
            snprintf(labels[k], sizeof labels[k], "%s, %u worker%s", runtime_tracers[t], k + 1,
                     k ? "s" : "");
            memset(&pts[k], 0, sizeof pts[k]);
            pts[k].label = labels[k];
            pts[k].setup = s;
            pts[k].opts = figures_opts(f, PERF_DEPTH);
            pts[k].opts.spe.workers = k + 1;
        }
        if (st == ERR_OK)
            st = figures_time(f, pts, nw, f->repeats, e);
        for (unsigned k = 0; st == ERR_OK && k < nw; k++) {
            res[t][k].measured = pts[k].render;
            res[t][k].cpu_util = pts[k].cpu_util;
            double sp[1024];
            unsigned n = pts[k].n < 1024 ? pts[k].n : 1024;
            for (unsigned r = 0; r < n; r++)
                sp[r] = figures_ratio(pts[0].ms[r], pts[k].ms[r]);
            res[t][k].speedup = stats_of(sp, n);
        }
        for (unsigned k = 0; k < nw; k++)
            figures_point_free(&pts[k]);
        /* The modelled Cell: one render's per-tile modelled cycles scheduled
         * over 1..6 SPEs (the counts do not depend on the host's workers). */
        if (st == ERR_OK) {
            struct render_opts o = figures_opts(f, PERF_DEPTH);
            struct run_render r;
            st = run_render(s, &o, f->spes, &r, e);
            figures_step(f, "modelled schedule");
            double *cyc = st == ERR_OK ? malloc((r.res.ntiles + 1) * sizeof *cyc) : NULL;
            if (st == ERR_OK && !cyc)
                st = set_fail(e);
            if (st == ERR_OK) {
                for (uint32_t i = 0; i < r.res.ntiles; i++)
                    cyc[i] = cost_cycles(m, &r.res.tile_ctr[i], NULL);
                for (unsigned k = 0; k < FIG2_MAX_SPES; k++)
                    res[t][k].modelled_ms = cost_schedule_ms(m, cyc, r.res.ntiles, k + 1);
            }
            free(cyc);
            run_render_free(&r);
        }
        run_teardown(&other);
    }
    run_teardown(&base);
    free(pts);
    free(labels);

    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(
            &csv, f->dir, "fig2_speedup.csv",
            "tracer,label,workers,measured_ms,measured_ms_q1,measured_ms_q3,measured_ms_min,"
            "measured_ms_max,repeats,measured_speedup,measured_speedup_min,"
            "measured_speedup_max,measured_efficiency,measured_cpu_cores,modelled_spes,"
            "modelled_cell_ms,"
            "modelled_speedup,modelled_efficiency",
            e);
    cJSON *j = figures_json(f, "fig2", "speed-up over workers, eye scene, depth 9: measured "
                                       "on this CPU's cores and modelled Cell SPEs");
    cJSON_AddStringToObject(j, "scene", FIG2_SCENE);
    cJSON_AddNumberToObject(j, "depth", PERF_DEPTH);
    cJSON *tj = cJSON_AddArrayToObject(j, "tracers");
    for (unsigned t = 0; st == ERR_OK && t < 3; t++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "tracer", runtime_tracers[t]);
        cJSON_AddStringToObject(o, "label", figures_label(runtime_tracers[t]));
        cJSON *mj = cJSON_AddArrayToObject(o, "measured");
        cJSON *dj = cJSON_AddArrayToObject(o, "modelled");
        cJSON_AddItemToArray(tj, o);
        for (unsigned k = 0; k < rows; k++) {
            const struct fig2_row *w = &res[t][k];
            fprintf(csv.f, "%s,%s,%u,", runtime_tracers[t], figures_label(runtime_tracers[t]),
                    k + 1);
            if (k < nw) {
                csv_stats(csv.f, &w->measured);
                fprintf(csv.f, ",%.4f,%.4f,%.4f,%.4f,%.3f,", w->speedup.median, w->speedup.min,
                        w->speedup.max, w->speedup.median / (k + 1), w->cpu_util);
                cJSON *x = cJSON_CreateObject();
                cJSON_AddNumberToObject(x, "workers", k + 1);
                cJSON_AddItemToObject(x, "render_ms", stats_json(&w->measured));
                cJSON_AddItemToObject(x, "speedup", stats_json(&w->speedup));
                cJSON_AddNumberToObject(x, "cpu_cores_busy", w->cpu_util);
                cJSON_AddItemToArray(mj, x);
            } else {
                fprintf(csv.f, ",,,,,,,,,,,");
            }
            if (k < FIG2_MAX_SPES) {
                double sp = figures_ratio(res[t][0].modelled_ms, w->modelled_ms);
                fprintf(csv.f, "%u,%.3f,%.4f,%.4f\n", k + 1, w->modelled_ms, sp, sp / (k + 1));
                cJSON *x = cJSON_CreateObject();
                cJSON_AddNumberToObject(x, "modelled_spes", k + 1);
                cJSON_AddNumberToObject(x, "modelled_cell_ms", w->modelled_ms);
                cJSON_AddNumberToObject(x, "modelled_speedup", sp);
                cJSON_AddItemToArray(dj, x);
            } else {
                fprintf(csv.f, ",,,\n");
            }
        }
    }
    if (st == ERR_OK)
        st = results_close(&csv, e);
    if (st == ERR_OK)
        st = results_json_write(f->dir, "fig2_speedup.json", j, e);
    cJSON_Delete(j);
    if (st == ERR_OK) {
        struct figures_text gp = {0};
        figures_cat(&gp, FIGURES_GP_CSV
                         "set multiplot layout 1,2 title 'Fig. 2: eye scene, depth 9 - "
                         "measured on this CPU (solid) and modelled Cell SPEs (dashed)'\n");
        figures_cat(&gp, "set xlabel 'workers (measured) / SPEs (modelled)'\nset xtics 1\n"
                         "set xrange [0.8:%u.2]\nset grid\nset key top left\n",
                    rows);
        figures_cat(&gp, "set title 'speed-up over one worker'\nset ylabel 'speed-up (x)'\n"
                         "set yrange [0:%u.5]\nplot x with lines dt 3 lc rgb '#555555' "
                         "title 'linear'",
                    rows);
        for (unsigned t = 0; t < 3; t++) {
            const char *n = runtime_tracers[t];
            figures_cat(&gp,
                        ", datafile using 'workers':(strcol('tracer') eq '%s' ? "
                        "column('measured_speedup') : NaN):'measured_speedup_min':"
                        "'measured_speedup_max' with yerrorlines lw 2 pt 7 lc rgb '%s' "
                        "title '%s (measured)'",
                        n, figures_colour(n), figures_label(n));
            figures_cat(&gp,
                        ", datafile using 'workers':(strcol('tracer') eq '%s' ? "
                        "column('modelled_speedup') : NaN) with linespoints dt 2 lw 2 pt 6 "
                        "lc rgb '%s' title '%s (modelled)'",
                        n, figures_colour(n), figures_label(n));
        }
        figures_cat(&gp, "\nset title 'render time'\nset ylabel 'render time (ms, log scale)'\n"
                         "set logscale y\nset yrange [*:*]\nset key top right\nplot ");
        for (unsigned t = 0; t < 3; t++) {
            const char *n = runtime_tracers[t];
            figures_cat(&gp,
                        "%sdatafile using 'workers':(strcol('tracer') eq '%s' ? "
                        "column('measured_ms') : NaN):'measured_ms_min':'measured_ms_max' "
                        "with yerrorlines lw 2 pt 7 lc rgb '%s' title '%s (measured)'",
                        t ? ", " : "", n, figures_colour(n), figures_label(n));
            figures_cat(&gp,
                        ", datafile using 'workers':(strcol('tracer') eq '%s' ? "
                        "column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt 6 "
                        "lc rgb '%s' title '%s (modelled Cell)'",
                        n, figures_colour(n), figures_label(n));
        }
        figures_cat(&gp, "\nunset multiplot\n");
        st = plot(f, "fig2_speedup", "fig2_speedup.csv", &gp, e);
    }
    /* The report. */
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640], extra[128];
        snprintf(extra, sizeof extra, "scene %s, depth %u; workers 1..%u", FIG2_SCENE,
                 PERF_DEPTH, nw);
        figures_run_line(f, extra, run_line, sizeof run_line);
        st = report_begin(&r, f->dir, "fig2", "Fig. 2: speed-up over workers (eye)", run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§3.9, Fig. 2",
                     "The speed-up for using one to six SPEs is nearly linear (cf. figure 2). "
                     "The memory controller which connects all SPEs to main memory limits the "
                     "parallel processing by only a few percent.");
        fprintf(r.f, "This machine has %u cores, so the measured curve ends at %u workers; "
                     "the modelled curve schedules one render's per-tile modelled cycles over "
                     "1..%u SPEs (it has no memory contention: only load imbalance and the "
                     "tile counter bend it).\n\n",
                nw, nw, FIG2_MAX_SPES);
        report_image(&r, "fig2_speedup.png", "Fig. 2");
        fprintf(r.f, "| tracer | workers | measured ms [q1-q3] | measured speed-up [q1-q3] | "
                     "cores kept busy | modelled SPEs | modelled Cell ms | modelled speed-up |\n"
                     "|---|---|---|---|---|---|---|---|\n");
        for (unsigned t = 0; t < 3; t++)
            for (unsigned k = 0; k < rows; k++) {
                const struct fig2_row *w = &res[t][k];
                fprintf(r.f, "| %s | ", figures_label(runtime_tracers[t]));
                if (k < nw)
                    fprintf(r.f, "%u | %.1f [%.1f-%.1f] | %.2f [%.2f-%.2f] | %.2f | ", k + 1,
                            w->measured.median, w->measured.q1, w->measured.q3,
                            w->speedup.median, w->speedup.q1, w->speedup.q3, w->cpu_util);
                else
                    fprintf(r.f, "- | - | - | - | ");
                if (k < FIG2_MAX_SPES)
                    fprintf(r.f, "%u | %.1f | %.2f |\n", k + 1, w->modelled_ms,
                            figures_ratio(res[t][0].modelled_ms, w->modelled_ms));
                else
                    fprintf(r.f, "- | - | - |\n");
            }
        fputs("\n", r.f);
        struct report_claim c[2];
        memset(c, 0, sizeof c);
        unsigned linear = 0, partly = 0;
        char meas[256] = "", mod[256] = "";
        unsigned mlinear = 0;
        bool noisy = false;
        double least_util = 1e9;
        for (unsigned t = 0; t < 3; t++) {
            const struct stats *sp = &res[t][nw - 1].speedup;
            double eff = sp->median / nw;
            linear += figures_at_least(eff, FIG2_LINEAR, 0.5 * (sp->q3 - sp->q1) / nw, &noisy);
            partly += eff >= FIG2_PARTLY;
            least_util = fmin(least_util, res[t][nw - 1].cpu_util);
            snprintf(meas + strlen(meas), sizeof meas - strlen(meas), "%s%s %.0f %%",
                     t ? ", " : "", runtime_tracers[t], 100 * eff);
            double meff =
                figures_ratio(res[t][0].modelled_ms, res[t][FIG2_MAX_SPES - 1].modelled_ms) /
                FIG2_MAX_SPES;
            mlinear += meff >= FIG2_LINEAR;
            snprintf(mod + strlen(mod), sizeof mod - strlen(mod), "%s%s %.0f %%", t ? ", " : "",
                     runtime_tracers[t], 100 * meff);
        }
        snprintf(c[0].claim, sizeof c[0].claim, "measured: the speed-up is nearly linear");
        snprintf(c[0].rule, sizeof c[0].rule,
                 "efficiency = speed-up / workers at %u workers; holds if >= %.0f %% for all "
                 "three tracers, partly if for one, or >= %.0f %% for all; not measured if "
                 "the %u workers kept fewer than %.1f cores busy (other processes had them)",
                 nw, 100 * FIG2_LINEAR, 100 * FIG2_PARTLY, nw, FIG2_BUSY * nw);
        snprintf(c[0].measured, sizeof c[0].measured,
                 "efficiency at %u workers: %s; cores kept busy >= %.2f", nw, meas, least_util);
        bool starved = least_util < FIG2_BUSY * nw;
        c[0].verdict = nw < 2 || starved ? REPORT_UNMEASURED
                       : figures_unless_noisy(linear == 3 ? REPORT_HOLDS
                                              : linear > 0 || partly == 3 ? REPORT_PARTLY
                                                                          : REPORT_NOT,
                                              noisy);
        snprintf(c[1].claim, sizeof c[1].claim, "modelled: nearly linear from 1 to 6 SPEs");
        snprintf(c[1].rule, sizeof c[1].rule,
                 "modelled efficiency at 6 SPEs; holds if >= %.0f %% for all three, partly if "
                 "for one",
                 100 * FIG2_LINEAR);
        snprintf(c[1].measured, sizeof c[1].measured, "modelled efficiency at 6 SPEs: %s", mod);
        c[1].verdict = mlinear == 3 ? REPORT_HOLDS : mlinear > 0 ? REPORT_PARTLY : REPORT_NOT;
        char why[512];
        snprintf(why, sizeof why,
                 "Workers share nothing but the tile counter, as on the Cell; %s",
                 c[0].verdict == REPORT_HOLDS ? "the measured speed-up is nearly linear here too."
                 : starved ? "but in this run other processes held the cores (see 'cores kept "
                             "busy'), so the measured curve says nothing about the tracers."
                 : c[0].verdict == REPORT_NOISE
                     ? "the measured speed-ups are within the noise of the threshold."
                     : "the measured curve falls short: the cores share caches, memory "
                       "bandwidth and turbo headroom, unlike SPEs with private local stores.");
        report_claims(&r, c, 2, why);
        static const char *const files[] = {"fig2_speedup.csv", "fig2_speedup.json",
                                            "fig2_speedup.png", "fig2_speedup.svg"};
        report_files(&r, files, 4);
        st = report_end(&r, e);
    }
    free(res);
    return st;
}

/* ---- Fig. 6 ------------------------------------------------------------ */

struct fig6_cell {
    struct stats build, render;
    double modelled_ms;
    uint64_t rays;
    char detail[256];
};

/* c = claim with the verdict from two conditions: both -> holds, one -> partly. */
static enum report_verdict both(bool a, bool b)
{
    return a && b ? REPORT_HOLDS : a || b ? REPORT_PARTLY : REPORT_NOT;
}


/* Fig. 6's claims on render times rd[scene][tracer] (measured or modelled)
 * with their noise nz (zero for modelled times). */
static unsigned fig6_render_claims(double rd[3][FIGURES_NTRACERS],
                                   double nz[3][FIGURES_NTRACERS], const char *kind,
                                   struct report_claim *c)
{
    enum { G, H, B };
    char text[256], rule[256];
    unsigned n = 0;
    const double beat = 1 + MARGIN;
    bool noisy = false;
    /* spherebox */
    snprintf(text, sizeof text, "%s render, spherebox: both grids beat BIH (incoherent rays)",
             kind);
    snprintf(rule, sizeof rule,
             "holds if t(bih)/t(grid) >= %.2f and t(bih)/t(hgrid) >= %.2f; partly if one",
             beat, beat);
    bool g = figures_at_least(figures_ratio(rd[0][B], rd[0][G]), beat, nz[0][B] + nz[0][G], &noisy);
    bool h = figures_at_least(figures_ratio(rd[0][B], rd[0][H]), beat, nz[0][B] + nz[0][H], &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(both(g, h), noisy), text, rule,
          "grid %.1f, hgrid %.1f, bih %.1f ms", rd[0][G], rd[0][H], rd[0][B]);
    /* eye: almost equal */
    unsigned lo = G, hi = G;
    for (unsigned t = H; t <= B; t++) {
        lo = rd[1][t] < rd[1][lo] ? t : lo;
        hi = rd[1][t] > rd[1][hi] ? t : hi;
    }
    double gb = figures_ratio(rd[1][G], rd[1][B]);
    snprintf(text, sizeof text, "%s render, eye: all three almost equally fast", kind);
    snprintf(rule, sizeof rule,
             "holds if slowest / fastest < 1.25; partly if grid / bih is within 0.67..1.5");
    noisy = false;
    bool apart = figures_at_least(figures_ratio(rd[1][hi], rd[1][lo]), 1.25,
                                  nz[1][hi] + nz[1][lo], &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(!apart ? REPORT_HOLDS
                                        : gb >= 0.67 && gb <= 1.5 ? REPORT_PARTLY : REPORT_NOT,
                                        noisy),
          text, rule, "grid %.1f, hgrid %.1f, bih %.1f ms (slowest/fastest %.2f)", rd[1][G],
          rd[1][H], rd[1][B], figures_ratio(rd[1][hi], rd[1][lo]));
    snprintf(text, sizeof text, "%s render, eye: the hierarchy does not pay off (small scene)",
             kind);
    snprintf(rule, sizeof rule, "holds unless t(grid)/t(hgrid) >= %.2f", beat);
    noisy = false;
    bool pays = figures_at_least(figures_ratio(rd[1][G], rd[1][H]), beat, nz[1][G] + nz[1][H],
                                 &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(pays ? REPORT_NOT : REPORT_HOLDS, noisy), text, rule,
          "grid %.1f, hgrid %.1f ms", rd[1][G], rd[1][H]);
    /* forest */
    unsigned fg = rd[2][G] < rd[2][H] ? G : H;
    snprintf(text, sizeof text, "%s render, forest: a clear advantage of BIH", kind);
    snprintf(rule, sizeof rule,
             "holds if t(faster grid)/t(bih) >= 1.25; partly if bih is faster at all");
    noisy = false;
    bool clear = figures_at_least(figures_ratio(rd[2][fg], rd[2][B]), 1.25, nz[2][fg] + nz[2][B],
                                  &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(clear ? REPORT_HOLDS
                                        : rd[2][B] < rd[2][fg] ? REPORT_PARTLY : REPORT_NOT,
                                        noisy),
          text, rule, "bih %.1f ms, faster grid %.1f ms", rd[2][B], rd[2][fg]);
    snprintf(text, sizeof text, "%s render, forest: the hierarchical grid is the better grid",
             kind);
    snprintf(rule, sizeof rule, "holds if t(grid)/t(hgrid) >= %.2f", beat);
    noisy = false;
    bool better = figures_at_least(figures_ratio(rd[2][G], rd[2][H]), beat, nz[2][G] + nz[2][H],
                                   &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(better ? REPORT_HOLDS : REPORT_NOT, noisy), text, rule,
          "grid %.1f, hgrid %.1f ms", rd[2][G], rd[2][H]);
    return n;
}

enum err_status figures_fig6(struct figures_ctx *f, struct err *e)
{
    struct fig6_cell(*res)[FIGURES_NTRACERS] = calloc(FIGURES_NSCENES, sizeof *res);
    double *bms = calloc((size_t)FIGURES_NTRACERS * f->repeats, sizeof *bms);
    if (!res || !bms) {
        free(res), free(bms);
        return set_fail(e);
    }
    struct tracer_desc descs[FIGURES_NTRACERS];
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
        descs[t] = f->cli->desc;
    figures_begin(f, FIGURES_NSCENES * FIGURES_NTRACERS *
                         (1 + f->repeats + f->warmup + f->repeats));
    enum err_status st = ERR_OK;
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++) {
        struct run_setup su[FIGURES_NTRACERS];
        memset(su, 0, sizeof su);
        st = run_setup(figures_scenes[s], NULL, figures_tracers[0], &descs[0], &su[0], e);
        figures_step(f, "build");
        for (unsigned t = 1; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
            st = run_setup_same_scene(&su[0], figures_tracers[t], &descs[t], &su[t], e);
            figures_step(f, "build");
        }
        if (st == ERR_OK)
            st = figures_time_builds(f, &su[0], figures_tracers, descs, FIGURES_NTRACERS,
                                     f->repeats, bms, e);
        struct figures_point pts[FIGURES_NTRACERS];
        char labels[FIGURES_NTRACERS][64];
        memset(pts, 0, sizeof pts);
        for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
            snprintf(labels[t], sizeof labels[t], "%s on %s", figures_tracers[t],
                     figures_scenes[s]);
            pts[t].label = labels[t];
            pts[t].setup = &su[t];
            pts[t].opts = figures_opts(f, PERF_DEPTH);
        }
        if (st == ERR_OK)
            st = figures_time(f, pts, FIGURES_NTRACERS, f->repeats, e);
        for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
            struct fig6_cell *c = &res[s][t];
            c->build = stats_of(bms + (size_t)t * f->repeats, f->repeats);
            c->render = pts[t].render;
            c->modelled_ms = pts[t].modelled_cell_ms;
            c->rays = pts[t].ctr.rays;
            snprintf(c->detail, sizeof c->detail, "%s", su[t].build.detail);
        }
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            figures_point_free(&pts[t]);
            run_teardown(&su[FIGURES_NTRACERS - 1 - t]);
        }
    }
    free(bms);
    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(&csv, f->dir, "fig6_build_render_tti.csv",
                              "scene,scene_index,tracer,tracer_index,label,build_ms,"
                              "build_ms_min,build_ms_max,render_ms,render_ms_q1,render_ms_q3,"
                              "render_ms_min,render_ms_max,repeats,tti_ms,rays,mrays_per_s,"
                              "modelled_cell_ms,modelled_spes",
                              e);
    cJSON *j = figures_json(f, "fig6", "build time, render time and time-to-image, 3 scenes x "
                                       "5 tracers, depth 9");
    cJSON_AddNumberToObject(j, "depth", PERF_DEPTH);
    cJSON *rows = cJSON_AddArrayToObject(j, "rows");
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++)
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            const struct fig6_cell *c = &res[s][t];
            double tti = c->build.median + c->render.median;
            fprintf(csv.f, "%s,%u,%s,%u,%s,%.3f,%.3f,%.3f,", figures_scenes[s], s,
                    figures_tracers[t], t, figures_label(figures_tracers[t]), c->build.median,
                    c->build.min, c->build.max);
            csv_stats(csv.f, &c->render);
            fprintf(csv.f, ",%.3f,%llu,%.3f,", tti, (unsigned long long)c->rays,
                    figures_ratio((double)c->rays / 1e3, c->render.median));
            csv_modelled(csv.f, c->modelled_ms);
            fprintf(csv.f, ",%u\n", f->spes);
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "scene", figures_scenes[s]);
            cJSON_AddStringToObject(o, "tracer", figures_tracers[t]);
            cJSON_AddStringToObject(o, "label", figures_label(figures_tracers[t]));
            cJSON_AddItemToObject(o, "build_ms", stats_json(&c->build));
            cJSON_AddItemToObject(o, "render_ms", stats_json(&c->render));
            cJSON_AddNumberToObject(o, "tti_ms", tti);
            cJSON_AddNumberToObject(o, "rays", (double)c->rays);
            results_json_number_or_null(o, "modelled_cell_ms", c->modelled_ms);
            cJSON_AddStringToObject(o, "build_detail", c->detail);
            cJSON_AddItemToArray(rows, o);
        }
    if (st == ERR_OK)
        st = results_close(&csv, e);
    if (st == ERR_OK)
        st = results_json_write(f->dir, "fig6_build_render_tti.json", j, e);
    cJSON_Delete(j);
    if (st == ERR_OK) {
        struct figures_text gp = {0};
        static const struct {
            const char *col, *title, *ylabel;
            unsigned ntracers;
        } panels[4] = {
            {"build_ms", "build time", "build time (ms, log scale)", FIGURES_NTRACERS},
            {"render_ms", "render time (measured)", "render time (ms, log scale)",
             FIGURES_NTRACERS},
            {"tti_ms", "time to image = build + render", "time to image (ms, log scale)",
             FIGURES_NTRACERS},
            {"modelled_cell_ms", "modelled Cell render time (cost model)",
             "modelled render time (ms, log scale)", 3},
        };
        figures_cat(&gp,
                    FIGURES_GP_CSV
                    "set multiplot title 'Fig. 6: 3 scenes x 5 tracers, %ux%u, depth %u "
                    "(modelled: %u SPEs)' font ',12'\n"
                    "set style fill solid 0.85 border -1\nset boxwidth 0.15\nset logscale y\n"
                    "set grid ytics\nset xrange [-0.5:2.5]\n"
                    "set xtics ('spherebox' 0, 'eye' 1, 'forest' 2)\nunset key\n",
                    f->width, f->height, PERF_DEPTH, f->spes);
        for (unsigned p = 0; p < 4; p++) {
            figures_panel(&gp, 2, 2, p, 0.06, 0.07);
            figures_cat(&gp, "set title '%s'\nset ylabel '%s'\nplot ", panels[p].title,
                        panels[p].ylabel);
            for (unsigned t = 0; t < panels[p].ntracers; t++)
                figures_cat(&gp,
                            "%sdatafile using (column('scene_index')+(%d)*0.16):"
                            "(column('tracer_index')==%u ? column('%s') : NaN) with boxes "
                            "lc rgb '%s' title '%s'",
                            t ? ", " : "", (int)t - 2, t, panels[p].col,
                            figures_colour(figures_tracers[t]),
                            figures_label(figures_tracers[t]));
            if (p == 1)
                for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
                    figures_cat(&gp,
                                ", datafile using (column('scene_index')+(%d)*0.16):"
                                "(column('tracer_index')==%u ? column('render_ms_min') : NaN):"
                                "(0):(column('render_ms_max')-column('render_ms_min')) with "
                                "vectors nohead lc rgb 'black' notitle",
                                (int)t - 2, t);
            figures_cat(&gp, "\n");
        }
        const char *titles[FIGURES_NTRACERS + 1], *styles[FIGURES_NTRACERS + 1];
        char style[FIGURES_NTRACERS][64];
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            snprintf(style[t], sizeof style[t], "with boxes lc rgb '%s'",
                     figures_colour(figures_tracers[t]));
            titles[t] = figures_label(figures_tracers[t]);
            styles[t] = style[t];
        }
        titles[FIGURES_NTRACERS] = "min-max of the renders";
        styles[FIGURES_NTRACERS] = "with vectors nohead lc rgb 'black'";
        figures_key_strip(&gp, 0.06, titles, styles, FIGURES_NTRACERS + 1);
        figures_cat(&gp, "unset multiplot\n");
        st = plot(f, "fig6_build_render_tti", "fig6_build_render_tti.csv", &gp, e);
    }
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640], extra[64];
        snprintf(extra, sizeof extra, "depth %u for every scene", PERF_DEPTH);
        figures_run_line(f, extra, run_line, sizeof run_line);
        st = report_begin(&r, f->dir, "fig6",
                          "Fig. 6: build time, render time and time-to-image", run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§4.2",
                     "both the uniform grid and the hierarchical grid are built faster than the "
                     "BIH structure [...] sphereBox [...] Both grid-based ray tracers are "
                     "advantageous over the BIH [...] In the eye-scene all ray tracers are "
                     "almost equally fast, only the overhead of the hierarchical grid does not "
                     "pay off [...] The fairy scene [...] shows a clear advantage of the BIH "
                     "[...] the hierarchical grid is the better one of the grids. [...] For the "
                     "fairy scene the BIH ray tracer suffers from the very slow buildtime, "
                     "leading to even slower performance than the uniform grid.");
        fprintf(r.f, "All scenes at depth %u (the paper rendered each scene at its usual "
                     "depth and does not state it; 9 is Fig. 7 and 8's deepest). Builds are "
                     "fresh builds of the acceleration structure over the loaded scene, "
                     "repeated and interleaved; Embree builds with all cores, the other "
                     "builds run on one thread as the paper's PPU builds did.\n\n",
                PERF_DEPTH);
        report_image(&r, "fig6_build_render_tti.png", "Fig. 6");
        fprintf(r.f, "| scene | tracer | build ms [q1-q3] | render ms [q1-q3] | time to image ms | "
                     "modelled Cell ms |\n|---|---|---|---|---|---|\n");
        for (unsigned s = 0; s < FIGURES_NSCENES; s++)
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
                const struct fig6_cell *c = &res[s][t];
                fprintf(r.f, "| %s | %s | %.1f [%.1f-%.1f] | %.1f [%.1f-%.1f] | %.1f | ",
                        figures_scenes[s], figures_label(figures_tracers[t]), c->build.median,
                        c->build.q1, c->build.q3, c->render.median, c->render.q1, c->render.q3,
                        c->build.median + c->render.median);
                if (c->modelled_ms >= 0)
                    fprintf(r.f, "%.1f |\n", c->modelled_ms);
                else
                    fprintf(r.f, "- |\n");
            }
        fputs("\n", r.f);
        enum { G, H, B };
        double rd[3][FIGURES_NTRACERS], md[3][FIGURES_NTRACERS];
        double rn[3][FIGURES_NTRACERS], zero[3][FIGURES_NTRACERS];
        memset(zero, 0, sizeof zero);
        for (unsigned s = 0; s < 3; s++)
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
                rd[s][t] = res[s][t].render.median;
                rn[s][t] = figures_noise(&res[s][t].render);
                md[s][t] = res[s][t].modelled_ms;
            }
        struct report_claim c[16];
        unsigned n = 0;
        unsigned faster = 0;
        bool noisy = false;
        char meas[320] = "";
        for (unsigned s = 0; s < 3; s++) {
            const struct stats *bg = &res[s][G].build, *bh = &res[s][H].build,
                               *bb = &res[s][B].build;
            faster += figures_at_least(figures_ratio(bb->median, bg->median), 1.0,
                                       figures_noise(bb) + figures_noise(bg), &noisy);
            faster += figures_at_least(figures_ratio(bb->median, bh->median), 1.0,
                                       figures_noise(bb) + figures_noise(bh), &noisy);
            snprintf(meas + strlen(meas), sizeof meas - strlen(meas),
                     "%s%s: grid %.0f, hgrid %.0f, bih %.0f ms", s ? "; " : "",
                     figures_scenes[s], bg->median, bh->median, bb->median);
        }
        report_claim_set(&c[n++],
              figures_unless_noisy(faster == 6 ? REPORT_HOLDS
                                   : faster > 0 ? REPORT_PARTLY : REPORT_NOT,
                                   noisy),
              "build: both grids build faster than BIH",
              "holds if t(bih build)/t(grid build) >= 1 and the same for hgrid on all 3 "
              "scenes; partly if in some of the 6 comparisons",
              "%s", meas);
        noisy = false;
        double fb = figures_ratio(res[2][B].build.median, res[2][G].build.median);
        bool huge = figures_at_least(fb, 2.0,
                                     2 * (figures_noise(&res[2][B].build) +
                                          figures_noise(&res[2][G].build)),
                                     &noisy);
        report_claim_set(&c[n++],
              figures_unless_noisy(huge ? REPORT_HOLDS : fb > 1 ? REPORT_PARTLY : REPORT_NOT,
                                   noisy),
              "build, forest: a huge difference in favour of the grid",
              "holds if bih's build takes >= 2x the grid's on forest; partly if longer at all",
              "bih / grid build on forest: %.2fx", fb);
        n += fig6_render_claims(rd, rn, "measured", &c[n]);
        n += fig6_render_claims(md, zero, "modelled", &c[n]);
        double tg = res[2][G].build.median + rd[2][G], tb = res[2][B].build.median + rd[2][B];
        double tn = figures_ratio(0.5 * (res[2][G].build.q3 - res[2][G].build.q1 +
                                         res[2][G].render.q3 - res[2][G].render.q1),
                                  tg) +
                    figures_ratio(0.5 * (res[2][B].build.q3 - res[2][B].build.q1 +
                                         res[2][B].render.q3 - res[2][B].render.q1),
                                  tb);
        noisy = false;
        bool slower = figures_at_least(figures_ratio(tb, tg), 1.0, tn, &noisy);
        report_claim_set(&c[n++], figures_unless_noisy(slower ? REPORT_HOLDS : REPORT_NOT, noisy),
              "time to image, forest: BIH's slow build makes it slower than the uniform grid",
              "holds if tti(bih) / tti(grid) >= 1 on forest",
              "forest tti: grid %.1f, bih %.1f ms", tg, tb);
        bool same = true;
        for (unsigned s = 0; s < 2; s++) {
            double a = res[s][G].build.median + rd[s][G] - res[s][B].build.median - rd[s][B];
            double b = rd[s][G] - rd[s][B];
            same = same && ((a < 0) == (b < 0));
        }
        report_claim_set(&c[n++], same ? REPORT_HOLDS : REPORT_NOT,
              "time to image, spherebox and eye: the same order as the render times",
              "holds if grid vs bih orders the same by tti as by render time on both scenes",
              "%s", same ? "same order on both" : "the order flips on at least one scene");
        struct figures_text why = {0};
        figures_cat(&why, "Render-time claims are judged twice: measured on this CPU and "
                          "modelled for the Cell (grid, hgrid, bih only). ");
        bool failed_build = c[0].verdict == REPORT_NOT || c[0].verdict == REPORT_PARTLY;
        bool failed_sb = c[2].verdict == REPORT_NOT || c[2].verdict == REPORT_PARTLY;
        if (failed_build)
            figures_cat(&why, "The builds do not order as on the PPU: this BIH build is a "
                              "streamlined single-thread partition by box centres, while the "
                              "grid builds insert every triangle into each cell it overlaps "
                              "(and hgrid builds sub-grids on top). ");
        if (failed_sb && c[7].verdict == REPORT_HOLDS)
            figures_cat(&why, "On spherebox the cost model, which charges the Cell's DMA and "
                              "atomic latencies, keeps the grids ahead of BIH, but on this CPU "
                              "the packet tracer is not slower: caches hide much of what its "
                              "incoherent secondary packets would wait for on an SPE. ");
        else if (failed_sb)
            figures_cat(&why, "On spherebox neither this CPU nor the cost model puts the "
                              "grids clearly ahead of BIH at this depth. ");
        report_claims(&r, c, n, figures_str(&why));
        figures_text_free(&why);
        static const char *const files[] = {"fig6_build_render_tti.csv",
                                            "fig6_build_render_tti.json",
                                            "fig6_build_render_tti.png",
                                            "fig6_build_render_tti.svg"};
        report_files(&r, files, 4);
        st = report_end(&r, e);
    }
    free(res);
    return st;
}

/* ---- Fig. 8 ------------------------------------------------------------ */

struct fig8_cell {
    struct stats render;
    double modelled_ms;
    uint64_t rays;
    double lanes; /* packet tracers: active share of lanes over all depths; else -1 */
};

/* t[d]: times over depth; fills rise4 (t(9)/t(4)), rise0 (t(9)/t(0)), steps (rises 4->9). */
static void slope(const double *t, double *rise4, double *rise0, unsigned *steps)
{
    *rise4 = figures_ratio(t[9], t[4]);
    *rise0 = figures_ratio(t[9], t[0]);
    *steps = 0;
    for (unsigned d = 4; d < 9; d++)
        *steps += t[d + 1] > t[d];
}

/* Fig. 8's claims on times t[tracer][depth] with their noise nz (zero for
 * modelled times). */
static unsigned fig8_claims(double t[FIGURES_NTRACERS][FIG8_DEPTHS],
                            double nz[FIGURES_NTRACERS][FIG8_DEPTHS], const char *kind,
                            struct report_claim *c)
{
    enum { G, H, B };
    double r4[3], r0[3], n4[3], n0[3];
    unsigned steps[3];
    for (unsigned k = 0; k < 3; k++) {
        slope(t[k], &r4[k], &r0[k], &steps[k]);
        n4[k] = nz[k][9] + nz[k][4];
        n0[k] = nz[k][9] + nz[k][0];
    }
    char text[256];
    unsigned n = 0;
    bool noisy = false;
    snprintf(text, sizeof text, "%s: from depth 4 on, the grids' render times are stable",
             kind);
    bool g = !figures_at_least(r4[G], 1.15, n4[G], &noisy);
    bool h = !figures_at_least(r4[H], 1.15, n4[H], &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(both(g, h), noisy), text,
          "t(9) / t(4) < 1.15 (the rays added past depth 4 cost little); holds for both "
          "grids, partly for one",
          "t(9)/t(4): grid %.3f, hgrid %.3f", r4[G], r4[H]);
    unsigned fg = r4[G] > r4[H] ? G : H;
    snprintf(text, sizeof text,
             "%s: BIH's time increases with every additional recursion step", kind);
    noisy = false;
    bool steeper = figures_at_least(r4[B] - r4[fg], 0.05, n4[B] + n4[fg], &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(both(steps[B] >= 4, steeper), noisy), text,
          "bih's time rises in >= 4 of the 5 steps 4->9, and its t(9)/t(4) exceeds both "
          "grids' by >= 0.05; holds if both, partly if one",
          "bih rises in %u of 5 steps; t(9)/t(4) bih %.3f vs grids <= %.3f", steps[B], r4[B],
          r4[fg]);
    snprintf(text, sizeof text, "%s: depth costs BIH more than the uniform grid (0 -> 9)",
             kind);
    noisy = false;
    double rel = figures_ratio(r0[B], r0[G]);
    bool more = figures_at_least(rel, 1.10, n0[B] + n0[G], &noisy);
    report_claim_set(&c[n++], figures_unless_noisy(more ? REPORT_HOLDS
                                        : rel > 1 ? REPORT_PARTLY : REPORT_NOT,
                                        noisy),
          text, "holds if bih's t(9)/t(0) >= 1.10 x grid's; partly if larger at all",
          "t(9)/t(0): bih %.2f, grid %.2f", r0[B], r0[G]);
    return n;
}

enum err_status figures_fig8(struct figures_ctx *f, struct err *e)
{
    struct fig8_cell(*res)[FIG8_DEPTHS] = calloc(FIGURES_NTRACERS, sizeof *res);
    if (!res)
        return set_fail(e);
    struct run_setup su[FIGURES_NTRACERS];
    memset(su, 0, sizeof su);
    enum err_status st = run_setup(FIG8_SCENE, NULL, figures_tracers[0], &f->cli->desc, &su[0], e);
    for (unsigned t = 1; st == ERR_OK && t < FIGURES_NTRACERS; t++)
        st = run_setup_same_scene(&su[0], figures_tracers[t], &f->cli->desc, &su[t], e);
    figures_begin(f, FIG8_DEPTHS * FIGURES_NTRACERS * (f->warmup + f->repeats_slow));
    /* Every depth and tracer in one interleaved run: a burst of load on the
     * machine then falls on all depths of a round, not on one depth's points. */
    enum { NP = FIG8_DEPTHS * FIGURES_NTRACERS };
    struct figures_point *pts = calloc(NP, sizeof *pts);
    char(*labels)[48] = calloc(NP, sizeof *labels);
    if (st == ERR_OK && (!pts || !labels))
        st = set_fail(e);
    for (unsigned d = 0; st == ERR_OK && d < FIG8_DEPTHS; d++)
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            unsigned k = d * FIGURES_NTRACERS + t;
            snprintf(labels[k], sizeof labels[k], "%s depth %u", figures_tracers[t], d);
            pts[k].label = labels[k];
            pts[k].setup = &su[t];
            pts[k].opts = figures_opts(f, d);
        }
    if (st == ERR_OK)
        st = figures_time(f, pts, NP, f->repeats_slow, e);
    for (unsigned d = 0; st == ERR_OK && d < FIG8_DEPTHS; d++)
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            const struct figures_point *p = &pts[d * FIGURES_NTRACERS + t];
            struct fig8_cell *c = &res[t][d];
            c->render = p->render;
            c->modelled_ms = p->modelled_cell_ms;
            c->rays = p->ctr.rays;
            uint64_t a = 0, tot = 0;
            for (unsigned k = 0; k <= d; k++) {
                a += p->ctr.lanes_active_per_depth[k];
                tot += p->ctr.lanes_total_per_depth[k];
            }
            c->lanes = tot ? (double)a / (double)tot : -1.0;
        }
    for (unsigned k = 0; pts && k < NP; k++)
        figures_point_free(&pts[k]);
    free(pts);
    free(labels);
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
        run_teardown(&su[FIGURES_NTRACERS - 1 - t]);
    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(&csv, f->dir, "fig8_depth.csv",
                              "tracer,tracer_index,label,depth,render_ms,render_ms_q1,"
                              "render_ms_q3,render_ms_min,render_ms_max,repeats,rays,"
                              "ns_per_ray,lane_utilisation,modelled_cell_ms,modelled_spes",
                              e);
    cJSON *j = figures_json(f, "fig8", "render time over recursion depth 0..9, spherebox");
    cJSON_AddStringToObject(j, "scene", FIG8_SCENE);
    cJSON *rows = cJSON_AddArrayToObject(j, "rows");
    /* Rows tracer by tracer, so each plotted series is one unbroken run. */
    for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++)
        for (unsigned d = 0; d < FIG8_DEPTHS; d++) {
            const struct fig8_cell *c = &res[t][d];
            fprintf(csv.f, "%s,%u,%s,%u,", figures_tracers[t], t,
                    figures_label(figures_tracers[t]), d);
            csv_stats(csv.f, &c->render);
            fprintf(csv.f, ",%llu,%.2f,", (unsigned long long)c->rays,
                    figures_ratio(c->render.median * 1e6, (double)c->rays));
            if (c->lanes >= 0)
                fprintf(csv.f, "%.4f", c->lanes);
            fprintf(csv.f, ",");
            csv_modelled(csv.f, c->modelled_ms);
            fprintf(csv.f, ",%u\n", f->spes);
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "tracer", figures_tracers[t]);
            cJSON_AddNumberToObject(o, "depth", d);
            cJSON_AddItemToObject(o, "render_ms", stats_json(&c->render));
            cJSON_AddNumberToObject(o, "rays", (double)c->rays);
            results_json_number_or_null(o, "modelled_cell_ms", c->modelled_ms);
            if (c->lanes >= 0)
                cJSON_AddNumberToObject(o, "lane_utilisation", c->lanes);
            cJSON_AddItemToArray(rows, o);
        }
    if (st == ERR_OK)
        st = results_close(&csv, e);
    if (st == ERR_OK)
        st = results_json_write(f->dir, "fig8_depth.json", j, e);
    cJSON_Delete(j);
    if (st == ERR_OK) {
        struct figures_text gp = {0};
        figures_cat(&gp,
                    FIGURES_GP_CSV
                    "set multiplot layout 1,2 title 'Fig. 8: spherebox, %ux%u, render time over "
                    "recursion depth'\nset xlabel 'maximum recursion depth (0 = ray casting)'\n"
                    "set xtics 1\nset xrange [-0.3:9.3]\nset grid\nset key top left font ',9'\n"
                    "set yrange [0:*]\n",
                    f->width, f->height);
        figures_cat(&gp, "set title 'measured on this CPU, %u workers (min-max bars)'\n"
                         "set ylabel 'render time (ms)'\nplot ",
                    f->workers);
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            figures_cat(&gp,
                        "%sdatafile using 'depth':(strcol('tracer') eq '%s' ? "
                        "column('render_ms') : NaN):'render_ms_min':'render_ms_max' with "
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
        st = plot(f, "fig8_depth", "fig8_depth.csv", &gp, e);
    }
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640];
        figures_run_line(f, "scene spherebox, depth 0..9", run_line, sizeof run_line);
        st = report_begin(&r, f->dir, "fig8",
                          "Fig. 8: render time over recursion depth (spherebox)", run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§4.3",
                     "Starting at a depth of four, the render times for the grids are stable "
                     "[...] The few additional rays don't influence the rendering very much. "
                     "For the BIH-ray tracer the times increase for every additional recursion "
                     "step, which indicates a bad efficiency for the ray packets from a "
                     "recursion depth of 3 upwards.");
        report_image(&r, "fig8_depth.png", "Fig. 8");
        fprintf(r.f, "Measured: median [q1-q3] of the repeats; modelled: the cost model.\n\n"
                     "| depth | rays |");
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            fprintf(r.f, " %s ms |", figures_label(figures_tracers[t]));
        for (unsigned t = 0; t < 3; t++)
            fprintf(r.f, " %s modelled ms |", figures_label(figures_tracers[t]));
        fprintf(r.f, " BIH active lanes |\n|---|---|");
        for (unsigned t = 0; t < FIGURES_NTRACERS + 3 + 1; t++)
            fprintf(r.f, "---|");
        fputs("\n", r.f);
        for (unsigned d = 0; d < FIG8_DEPTHS; d++) {
            fprintf(r.f, "| %u | %llu |", d, (unsigned long long)res[0][d].rays);
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
                fprintf(r.f, " %.1f [%.1f-%.1f] |", res[t][d].render.median,
                        res[t][d].render.q1, res[t][d].render.q3);
            for (unsigned t = 0; t < 3; t++)
                fprintf(r.f, " %.1f |", res[t][d].modelled_ms);
            fprintf(r.f, " %.1f %% |\n", 100 * res[2][d].lanes);
        }
        fputs("\n", r.f);
        double tm[FIGURES_NTRACERS][FIG8_DEPTHS], tmod[FIGURES_NTRACERS][FIG8_DEPTHS];
        double nz[FIGURES_NTRACERS][FIG8_DEPTHS], zero[FIGURES_NTRACERS][FIG8_DEPTHS];
        memset(zero, 0, sizeof zero);
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            for (unsigned d = 0; d < FIG8_DEPTHS; d++) {
                tm[t][d] = res[t][d].render.median;
                nz[t][d] = figures_noise(&res[t][d].render);
                tmod[t][d] = res[t][d].modelled_ms;
            }
        struct report_claim c[8];
        unsigned n = fig8_claims(tm, nz, "measured", c);
        n += fig8_claims(tmod, zero, "modelled", c + n);
        double added = figures_ratio((double)res[0][9].rays, (double)res[0][4].rays) - 1;
        char why[640];
        snprintf(why, sizeof why,
                 "From depth 4 to 9 the image gains %.1f %% more rays, which bounds what a "
                 "tracer whose cost follows its rays should add. BIH's active lanes fall from "
                 "%.1f %% (primary rays only) to %.1f %% over all depths at depth 9: packets "
                 "of secondary rays carry mostly idle lanes; %s",
                 100 * added, 100 * res[2][0].lanes, 100 * res[2][9].lanes,
                 c[1].verdict == REPORT_HOLDS
                     ? "and its measured time keeps rising as the paper saw."
                 : c[1].verdict == REPORT_NOISE
                     ? "whether its measured time keeps rising is within the noise of this run."
                 : c[4].verdict == REPORT_HOLDS
                     ? "the modelled Cell time shows the paper's rise, but on this CPU the idle "
                       "lanes cost less and the measured time does not keep rising."
                     : "yet neither the measured nor the modelled time keeps rising at every "
                       "step here.");
        report_claims(&r, c, n, why);
        static const char *const files[] = {"fig8_depth.csv", "fig8_depth.json",
                                            "fig8_depth.png", "fig8_depth.svg"};
        report_files(&r, files, 4);
        st = report_end(&r, e);
    }
    free(res);
    return st;
}

/* ---- Table 1 ----------------------------------------------------------- */

enum err_status figures_table1(struct figures_ctx *f, struct err *e)
{
    struct table1_opts o;
    if (f->quick)
        table1_opts_quick(&o);
    else
        table1_opts_default(&o);
    if (f->cli->repeats)
        o.repeats = f->cli->repeats;
    o.mode = f->cli->render.spe.dma;
    struct table1_result *t = calloc(1, sizeof *t);
    if (!t)
        return set_fail(e);
    figures_begin(f, 1);
    enum err_status st = table1_run(&o, t, e);
    figures_step(f, "table1");
    struct results_file txt, csv;
    if (st == ERR_OK)
        st = results_open(&txt, f->dir, "table1_load_costs.txt", e);
    if (st == ERR_OK) {
        struct provenance pv;
        char line[1024];
        provenance_get(&pv);
        provenance_line(&pv, line, sizeof line);
        fprintf(txt.f, "# %s\n\n", line);
        table1_print(t, txt.f);
        st = results_close(&txt, e);
    }
    if (st == ERR_OK) {
        cJSON *j = table1_json(t);
        if (!j)
            st = set_fail(e);
        else {
            cJSON_AddBoolToObject(j, "quick", f->quick);
            st = results_json_write(f->dir, "table1_load_costs.json", j, e);
            cJSON_Delete(j);
        }
    }
    if (st == ERR_OK)
        st = results_csv_open(&csv, f->dir, "table1_load_costs.csv",
                              "pattern,index,paper_column,modelled_cycles,modelled_ns,"
                              "modelled_run_cycles,measured_ns,measured_ns_min,measured_ns_max,"
                              "swc_hit_rate,method",
                              e);
    if (st == ERR_OK) {
        for (unsigned p = 0; p < TABLE1_NPATTERNS; p++) {
            const struct table1_row *w = &t->rows[p];
            char column[64]; /* the paper's column name, without the CSV's separator */
            snprintf(column, sizeof column, "%s", w->column);
            for (char *q = column; *q; q++)
                if (*q == ',')
                    *q = ';';
            fprintf(csv.f, "%s,%u,%s,%.0f,%.2f,%.1f,%.2f,%.2f,%.2f,%.4f,\"", w->name, p,
                    column, w->modelled_cycles, w->modelled_ns, w->modelled_run_cycles,
                    w->ns_median, w->ns_min, w->ns_max, w->swc_hit_rate);
            for (const char *q = w->method; *q; q++)
                fputc(*q == '"' ? '\'' : *q, csv.f);
            fputs("\"\n", csv.f);
        }
        st = results_close(&csv, e);
    }
    if (st == ERR_OK) {
        struct figures_text gp = {0};
        figures_cat(&gp,
                    FIGURES_GP_CSV
                    "set title 'Table 1: cost of one 8-byte load from main memory (%s, %zu MiB "
                    "buffer)'\nset ylabel 'ns per load (log scale)'\nset logscale y\n"
                    "set style fill solid 0.85 border -1\nset boxwidth 0.35\nset grid ytics\n"
                    "set xrange [-0.6:%u.6]\nset key below\n"
                    "set xtics rotate by -20 nomirror\n",
                    t->cpu, o.bytes >> 20, TABLE1_NPATTERNS - 1);
        figures_cat(&gp,
                    "plot datafile using ($2-0.18):'modelled_ns':xtic(3) with boxes lc rgb "
                    "'#1f77b4' title 'modelled: Cell SPE (paper Table 1 cycles at 3.2 GHz)', "
                    "'' using ($2+0.18):'measured_ns' with boxes lc rgb '#d62728' title "
                    "'measured: this CPU through the cellrt runtime (median)', "
                    "'' using ($2+0.18):'measured_ns_min':(0):(column('measured_ns_max')-"
                    "column('measured_ns_min')) with vectors nohead lc rgb 'black' "
                    "title 'measured min-max'\n");
        st = plot(f, "table1_load_costs", "table1_load_costs.csv", &gp, e);
    }
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640], extra[200];
        snprintf(extra, sizeof extra, "%zu MiB buffer, %u loads per pattern, %u repeats, 1 worker",
                 o.bytes >> 20, o.loads, o.repeats);
        figures_run_line(f, extra, run_line, sizeof run_line);
        st = report_begin(&r, f->dir, "table1",
                          "Table 1: cost of loading 8 bytes from main memory", run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§3.4, Table 1",
                     "This operation implements a high priority, 128 Byte load in about 200 - "
                     "300 processor cycles, opposed to at least 800 - 900 cycles latency needed "
                     "for a standard DMA access. [...] By using an asynchronous atomic load, "
                     "the latency can be minimized without the need of a software managed "
                     "cache.");
        fprintf(r.f, "The modelled half is the cost model's constants, which are the paper's "
                     "Table 1, so it matches the paper by construction; the verdicts read the "
                     "measured half.%s\n\n",
                f->quick ? " **--quick: the 4 MiB buffer fits in this CPU's caches, so the "
                           "measured half says little about main memory.**"
                         : "");
        report_image(&r, "table1_load_costs.png", "Table 1");
        fprintf(r.f, "| pattern | paper cycles (modelled) | modelled ns @3.2 GHz | measured ns "
                     "(min-max) |\n|---|---|---|---|\n");
        for (unsigned p = 0; p < TABLE1_NPATTERNS; p++) {
            const struct table1_row *w = &t->rows[p];
            fprintf(r.f, "| %s | %.0f | %.1f | %.1f (%.1f-%.1f) |\n", w->column,
                    w->modelled_cycles, w->modelled_ns, w->ns_median, w->ns_min, w->ns_max);
        }
        fputs("\n", r.f);
        const struct table1_row *R = t->rows;
        double as = R[TABLE1_atomic_sync].ns_median, ds = R[TABLE1_dma_sync].ns_median,
               aa = R[TABLE1_atomic_async].ns_median, da = R[TABLE1_dma_async].ns_median,
               sc = R[TABLE1_swc].ns_median, sh = R[TABLE1_swc_hot].ns_median;
        double cheapest = fmin(fmin(as, ds), fmin(da, sc));
        struct report_claim c[3];
        report_claim_set(&c[0], as <= 0.67 * ds ? REPORT_HOLDS : as < 0.9 * ds ? REPORT_PARTLY : REPORT_NOT,
              "a synchronous atomic line load is about half the latency of a DMA",
              "holds if atomic sync <= 0.67 x DMA sync (paper 470 / 986 = 0.48); partly if < "
              "0.9 x",
              "atomic sync %.1f ns, DMA sync %.1f ns (%.2fx)", as, ds, figures_ratio(as, ds));
        report_claim_set(&c[1], aa <= 1.1 * cheapest ? REPORT_HOLDS
                     : aa < as / 1.5 ? REPORT_PARTLY : REPORT_NOT,
              "the asynchronous atomic load is the cheapest way, no software cache needed",
              "holds if atomic async is within 10 % of the cheapest of the other cold "
              "patterns or below; partly if it is at least 1.5x faster than atomic sync",
              "atomic async %.1f ns; cheapest other cold pattern %.1f ns", aa, cheapest);
        report_claim_set(&c[2], sc >= 1.5 * sh ? REPORT_HOLDS : sc > sh ? REPORT_PARTLY : REPORT_NOT,
              "the software cache's 315 cycles are a best case, higher in practice",
              "holds if the cold software cache costs >= 1.5x the hot one; partly if more",
              "cold %.1f ns, hot %.1f ns", sc, sh);
        char why[512];
        snprintf(why, sizeof why,
                 "On a CPU an atomic line load and a DMA are both ordinary loads through the "
                 "same caches, so what the Cell's atomic unit bought (priority and a short "
                 "path) %s; keeping 16 loads in flight, the asynchronous patterns, is what "
                 "hides latency here.",
                 c[0].verdict == REPORT_HOLDS     ? "shows here as well"
                 : c[0].verdict == REPORT_PARTLY ? "shows only weakly here"
                                                 : "does not exist here");
        report_claims(&r, c, 3, why);
        static const char *const files[] = {"table1_load_costs.csv", "table1_load_costs.json",
                                            "table1_load_costs.txt", "table1_load_costs.png",
                                            "table1_load_costs.svg"};
        report_files(&r, files, 5);
        st = report_end(&r, e);
    }
    free(t);
    return st;
}

/* ---- Ablations ---------------------------------------------------------- */

/* The paper's three optimisations, then three of ours (no paper figure, 0).
 * A switch on by default is "off" in the run that flips it; one off by
 * default is "on" there. */
#define NSWITCH 6
#define NPAPER 3
static const struct {
    const char *name, *title, *counter;
    double paper_pct; /* the paper's speed-up */
    bool default_on;
} switches[NSWITCH] = {
    {"microcache", "micro-cache (3.5)", "microcache_hits", 20, true},
    {"unroll", "loop unrolling (3.6)", "packet_tests", 10, true},
    {"direct_secondary", "direct secondary intersection (3.7)", "direct_secondary_hits", 4, true},
    {"block_skip", "empty-block skipping (ours)", "block_jumps", 0, false},
    {"cell_boxes", "cell boxes (ours)", "box_culls", 0, true},
    {"walk_on", "walk-on (ours)", "walk_ons", 0, true},
};
static const char *const ablation_tracers[2] = {"grid", "hgrid"};

struct ablation {
    struct stats on, off, speedup; /* speed-up % per round: off / on - 1 */
    double mod_on, mod_off;        /* MODELLED */
    struct spe_counters c_on, c_off;
};

static double modelled_pct(const struct ablation *a)
{
    return 100 * (figures_ratio(a->mod_off, a->mod_on) - 1);
}

enum err_status figures_ablations(struct figures_ctx *f, struct err *e)
{
    struct ablation(*res)[FIGURES_NSCENES][NSWITCH] = calloc(2, sizeof *res);
    if (!res)
        return set_fail(e);
    figures_begin(f, 2 * FIGURES_NSCENES * (NSWITCH + 1) * (1 + f->warmup + f->repeats));
    enum err_status st = ERR_OK;
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++) {
        struct scene *scene = NULL;
        st = scene_load(figures_scenes[s], NULL, &scene, e);
        for (unsigned t = 0; st == ERR_OK && t < 2; t++) {
            struct run_setup su[NSWITCH + 1];
            struct run_setup host = {.scene = scene};
            memset(su, 0, sizeof su);
            for (unsigned v = 0; st == ERR_OK && v <= NSWITCH; v++) {
                struct tracer_desc d = f->cli->desc;
                d.no_microcache = d.no_microcache || v == 1;
                d.no_unroll = d.no_unroll || v == 2;
                d.no_direct_secondary = d.no_direct_secondary || v == 3;
                d.block_skip = d.block_skip || v == 4;
                d.no_cell_boxes = d.no_cell_boxes || v == 5;
                d.no_walk_on = d.no_walk_on || v == 6;
                st = run_setup_same_scene(&host, ablation_tracers[t], &d, &su[v], e);
                figures_step(f, "build");
            }
            struct figures_point pts[NSWITCH + 1];
            char labels[NSWITCH + 1][80];
            memset(pts, 0, sizeof pts);
            for (unsigned v = 0; st == ERR_OK && v <= NSWITCH; v++) {
                snprintf(labels[v], sizeof labels[v], "%s on %s, %s%s", ablation_tracers[t],
                         figures_scenes[s], !v ? "defaults"
                                            : switches[v - 1].default_on ? "no " : "with ",
                         v ? switches[v - 1].name : "");
                pts[v].label = labels[v];
                pts[v].setup = &su[v];
                pts[v].opts = figures_opts(f, PERF_DEPTH);
            }
            if (st == ERR_OK)
                st = figures_time(f, pts, NSWITCH + 1, f->repeats, e);
            for (unsigned v = 1; st == ERR_OK && v <= NSWITCH; v++) {
                struct ablation *a = &res[t][s][v - 1];
                /* Which run has the optimisation on. */
                bool flipped_off = switches[v - 1].default_on;
                const struct figures_point *on = flipped_off ? &pts[0] : &pts[v];
                const struct figures_point *off = flipped_off ? &pts[v] : &pts[0];
                a->on = on->render;
                a->off = off->render;
                double pct[1024];
                unsigned n = pts[v].n < 1024 ? pts[v].n : 1024;
                for (unsigned k = 0; k < n; k++)
                    pct[k] = 100 * (figures_ratio(off->ms[k], on->ms[k]) - 1);
                a->speedup = stats_of(pct, n);
                a->mod_on = on->modelled_cell_ms;
                a->mod_off = off->modelled_cell_ms;
                a->c_on = on->ctr;
                a->c_off = off->ctr;
            }
            for (unsigned v = 0; v <= NSWITCH; v++) {
                figures_point_free(&pts[v]);
                run_teardown(&su[v]);
            }
        }
        scene_free(scene);
    }
    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(
            &csv, f->dir, "ablations.csv",
            "tracer,label,scene,switch,group,switch_index,paper_pct,on_ms,on_ms_min,on_ms_max,"
            "off_ms,off_ms_min,off_ms_max,repeats,speedup_pct,speedup_pct_min,speedup_pct_max,"
            "modelled_on_cell_ms,modelled_off_cell_ms,modelled_speedup_pct,microcache_lookups_on,"
            "microcache_hits_on,packet_tests_on,packet_tests_off,direct_secondary_hits_on,"
            "atomic_loads_on,atomic_loads_off,dma_gets_on,dma_gets_off,block_jumps_on,"
            "cells_stepped_on,cells_stepped_off,box_tests_on,box_culls_on,walk_ons_on",
            e);
    cJSON *j = figures_json(f, "ablations",
                            "speed-up of each optimisation (off -> on), depth 9: the paper's "
                            "three, our empty-block skipping, cell boxes and walk-on");
    cJSON_AddNumberToObject(j, "depth", PERF_DEPTH);
    cJSON *rows = cJSON_AddArrayToObject(j, "rows");
    for (unsigned t = 0; st == ERR_OK && t < 2; t++)
        for (unsigned s = 0; s < FIGURES_NSCENES; s++)
            for (unsigned w = 0; w < NSWITCH; w++) {
                const struct ablation *a = &res[t][s][w];
                fprintf(csv.f,
                        "%s,%s,%s,%s,%u,%u,%.0f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%u,%.3f,%.3f,"
                        "%.3f,%.3f,%.3f,%.3f,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%llu,"
                        "%llu,%llu,%llu\n",
                        ablation_tracers[t], figures_label(ablation_tracers[t]),
                        figures_scenes[s], switches[w].name, t * FIGURES_NSCENES + s, w,
                        switches[w].paper_pct, a->on.median, a->on.min, a->on.max,
                        a->off.median, a->off.min, a->off.max, a->on.n, a->speedup.median,
                        a->speedup.min, a->speedup.max, a->mod_on, a->mod_off, modelled_pct(a),
                        (unsigned long long)a->c_on.microcache_lookups,
                        (unsigned long long)a->c_on.microcache_hits,
                        (unsigned long long)a->c_on.packet_tests,
                        (unsigned long long)a->c_off.packet_tests,
                        (unsigned long long)a->c_on.direct_secondary_hits,
                        (unsigned long long)a->c_on.atomic_loads,
                        (unsigned long long)a->c_off.atomic_loads,
                        (unsigned long long)a->c_on.dma_gets,
                        (unsigned long long)a->c_off.dma_gets,
                        (unsigned long long)a->c_on.block_jumps,
                        (unsigned long long)a->c_on.cells_stepped,
                        (unsigned long long)a->c_off.cells_stepped,
                        (unsigned long long)a->c_on.box_tests,
                        (unsigned long long)a->c_on.box_culls,
                        (unsigned long long)a->c_on.walk_ons);
                cJSON *o = cJSON_CreateObject();
                cJSON_AddStringToObject(o, "tracer", ablation_tracers[t]);
                cJSON_AddStringToObject(o, "scene", figures_scenes[s]);
                cJSON_AddStringToObject(o, "switch", switches[w].name);
                cJSON_AddNumberToObject(o, "paper_pct", switches[w].paper_pct);
                cJSON_AddItemToObject(o, "on_ms", stats_json(&a->on));
                cJSON_AddItemToObject(o, "off_ms", stats_json(&a->off));
                cJSON_AddItemToObject(o, "speedup_pct", stats_json(&a->speedup));
                cJSON_AddNumberToObject(o, "modelled_on_cell_ms", a->mod_on);
                cJSON_AddNumberToObject(o, "modelled_off_cell_ms", a->mod_off);
                cJSON_AddNumberToObject(o, "modelled_speedup_pct", modelled_pct(a));
                cJSON_AddItemToObject(o, "counters_on", run_counters_json(&a->c_on, 0));
                cJSON_AddItemToObject(o, "counters_off", run_counters_json(&a->c_off, 0));
                cJSON_AddItemToArray(rows, o);
            }
    if (st == ERR_OK)
        st = results_close(&csv, e);
    if (st == ERR_OK)
        st = results_json_write(f->dir, "ablations.json", j, e);
    cJSON_Delete(j);
    static const char *const colours[NSWITCH] = {"#1f77b4", "#ff7f0e", "#2ca02c",
                                                 "#9467bd", "#8c564b", "#e377c2"};
    /* NSWITCH bars per group, bar_step apart and centred on the group. */
    const double bar_step = 0.14, bar_first = -0.5 * (NSWITCH - 1) * bar_step;
    if (st == ERR_OK) {
        struct figures_text gp = {0};
        figures_cat(&gp,
                    FIGURES_GP_CSV
                    "set multiplot title 'Ablations: speed-up from each optimisation (switch "
                    "off -> on), %ux%u, depth %u' font ',12'\n"
                    "set style fill solid 0.85 border -1\nset boxwidth 0.12\nset grid ytics\n"
                    "set xrange [-0.5:5.5]\nunset key\n"
                    "set xtics (\"spherebox\\nUniform Grid\" 0, \"eye\\nUniform Grid\" 1, "
                    "\"forest\\nUniform Grid\" 2, \"spherebox\\nHier. Grid\" 3, "
                    "\"eye\\nHier. Grid\" 4, \"forest\\nHier. Grid\" 5) font ',9'\n"
                    "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb "
                    "'black'\n",
                    f->width, f->height, PERF_DEPTH);
        for (unsigned p = 0; p < 2; p++) {
            const char *col = p ? "modelled_speedup_pct" : "speedup_pct";
            /* The key below holds four rows. */
            figures_panel(&gp, 2, 1, p, 0.06, 0.14);
            figures_cat(&gp, "set title '%s'\nset ylabel '%sspeed-up (%%)'\nplot ",
                        p ? "modelled Cell time (cost model)"
                          : "measured on this CPU (median of paired rounds, bars min-max)",
                        p ? "modelled " : "");
            for (unsigned w = 0; w < NSWITCH; w++) {
                figures_cat(&gp,
                            "%sdatafile using (column('group')+(%.2f)):"
                            "(column('switch_index')==%u ? column('%s') : NaN) with boxes lc "
                            "rgb '%s' notitle",
                            w ? ", " : "", bar_first + w * bar_step, w, col, colours[w]);
                if (!p)
                    figures_cat(&gp,
                                ", datafile using (column('group')+(%.2f)):"
                                "(column('switch_index')==%u ? column('speedup_pct_min') : "
                                "NaN):(0):(column('speedup_pct_max')-column('speedup_pct_min')) "
                                "with vectors nohead lc rgb 'black' notitle",
                                bar_first + w * bar_step, w);
            }
            figures_cat(&gp,
                        ", 20 with lines dt 2 lc rgb '%s' notitle, 10 with lines dt 2 lc rgb "
                        "'%s' notitle, 7 with lines dt 3 lc rgb '%s' notitle, 1 with lines dt 3 "
                        "lc rgb '%s' notitle\n",
                        colours[0], colours[1], colours[2], colours[2]);
        }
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
        titles[NSWITCH + NPAPER] = "min-max over rounds";
        styles[NSWITCH + NPAPER] = "with vectors nohead lc rgb 'black'";
        figures_key_strip(&gp, 0.13, titles, styles, NSWITCH + NPAPER + 1);
        figures_cat(&gp, "unset multiplot\n");
        st = plot(f, "ablations", "ablations.csv", &gp, e);
    }
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640], extra[64];
        snprintf(extra, sizeof extra, "depth %u", PERF_DEPTH);
        figures_run_line(f, extra, run_line, sizeof run_line);
        st = report_begin(&r, f->dir, "ablations",
                          "Ablations: micro-cache, loop unrolling, direct secondary "
                          "intersection",
                          run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§3.5",
                     "In scenes producing high coherent rays this can lead to a speed-up of "
                     "about 20%, whereas in scenes producing low-coherent rays no drawback is "
                     "noticed");
        report_quote(&r, "§3.6",
                     "This loop-unrolling showed an increase of performance of about 10%");
        report_quote(&r, "§3.7", "This optimization resulted in a speed-up of 1 to 7%.");
        fprintf(r.f, "Each switch is flipped alone against the defaults (the paper's three "
                     "optimisations, our cell boxes and our walk-on on, our empty-block skipping "
                     "off); the seven builds of a scene and tracer are rendered in one run, interleaved, "
                     "and the speed-up is the median over rounds of t(off) / t(on) - 1, with "
                     "its min-max over rounds.\n\n");
        report_image(&r, "ablations.png", "Ablations");
        fprintf(r.f, "| tracer | scene | switch | on ms | off ms | speed-up %% [q1-q3] (min-max) | "
                     "modelled speed-up %% | counter (on) | atomic loads on / off |\n"
                     "|---|---|---|---|---|---|---|---|---|\n");
        for (unsigned t = 0; t < 2; t++)
            for (unsigned s = 0; s < FIGURES_NSCENES; s++)
                for (unsigned w = 0; w < NSWITCH; w++) {
                    const struct ablation *a = &res[t][s][w];
                    char ctr[160];
                    if (w == 0)
                        snprintf(ctr, sizeof ctr, "micro-cache hits %llu of %llu",
                                 (unsigned long long)a->c_on.microcache_hits,
                                 (unsigned long long)a->c_on.microcache_lookups);
                    else if (w == 1)
                        snprintf(ctr, sizeof ctr, "packet tests %llu (off: %llu)",
                                 (unsigned long long)a->c_on.packet_tests,
                                 (unsigned long long)a->c_off.packet_tests);
                    else if (w == 2)
                        snprintf(ctr, sizeof ctr, "direct secondary hits %llu",
                                 (unsigned long long)a->c_on.direct_secondary_hits);
                    else if (w == 3)
                        snprintf(ctr, sizeof ctr, "block jumps %llu; cells stepped %llu (off: %llu)",
                                 (unsigned long long)a->c_on.block_jumps,
                                 (unsigned long long)a->c_on.cells_stepped,
                                 (unsigned long long)a->c_off.cells_stepped);
                    else if (w == 5)
                        snprintf(ctr, sizeof ctr, "lanes walked on %llu; atomic loads %llu "
                                 "(off: %llu)",
                                 (unsigned long long)a->c_on.walk_ons,
                                 (unsigned long long)a->c_on.atomic_loads,
                                 (unsigned long long)a->c_off.atomic_loads);
                    else
                        snprintf(ctr, sizeof ctr,
                                 "visits culled %llu of %llu; packet tests %llu (off: %llu)",
                                 (unsigned long long)a->c_on.box_culls,
                                 (unsigned long long)a->c_on.box_tests,
                                 (unsigned long long)a->c_on.packet_tests,
                                 (unsigned long long)a->c_off.packet_tests);
                    fprintf(r.f,
                            "| %s | %s | %s | %.1f | %.1f | %+.1f [%+.1f..%+.1f] (%+.1f..%+.1f) | "
                            "%+.1f | %s | %llu / %llu |\n",
                            figures_label(ablation_tracers[t]), figures_scenes[s],
                            switches[w].title, a->on.median, a->off.median, a->speedup.median,
                            a->speedup.q1, a->speedup.q3, a->speedup.min, a->speedup.max,
                            modelled_pct(a), ctr,
                            (unsigned long long)a->c_on.atomic_loads,
                            (unsigned long long)a->c_off.atomic_loads);
                }
        fputs("\n", r.f);
        /* The rules read the uniform grid, the paper's tracer (index 0). */
        struct report_claim c[6];
        unsigned n = 0;
        for (unsigned p = 0; p < 2; p++) {
            const char *kind = p ? "modelled" : "measured";
            double v[NSWITCH][FIGURES_NSCENES], z[NSWITCH][FIGURES_NSCENES];
            for (unsigned w = 0; w < NSWITCH; w++)
                for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
                    const struct stats *sp = &res[0][s][w].speedup;
                    v[w][s] = p ? modelled_pct(&res[0][s][w]) : sp->median;
                    z[w][s] = p ? 0.0 : 0.5 * (sp->q3 - sp->q1); /* percentage points */
                }
            char text[200];
            bool noisy = false;
            /* scenes: 0 spherebox (incoherent), 1 eye, 2 forest (coherent) */
            snprintf(text, sizeof text,
                     "%s: micro-cache about 20 %% on coherent scenes, no loss on incoherent",
                     kind);
            bool no_loss = figures_at_least(v[0][0], -3, z[0][0], &noisy);
            bool eye10 = figures_at_least(v[0][1], 10, z[0][1], &noisy);
            bool forest10 = figures_at_least(v[0][2], 10, z[0][2], &noisy);
            bool some3 = v[0][1] >= 3 || v[0][2] >= 3;
            report_claim_set(&c[n++],
                  figures_unless_noisy(no_loss && eye10 && forest10 ? REPORT_HOLDS
                                       : no_loss && some3 ? REPORT_PARTLY : REPORT_NOT,
                                       noisy),
                  text,
                  "Uniform Grid; holds if eye and forest gain >= 10 % and spherebox >= -3 %; "
                  "partly if one coherent scene gains >= 3 % and spherebox >= -3 %",
                  "spherebox %+.1f %%, eye %+.1f %%, forest %+.1f %%", v[0][0], v[0][1],
                  v[0][2]);
            double u[3] = {v[1][0], v[1][1], v[1][2]};
            double uz[3] = {z[1][0], z[1][1], z[1][2]};
            double um = stats_of(u, 3).median, uzm = stats_of(uz, 3).median;
            noisy = false;
            bool u5 = figures_at_least(um, 5, uzm, &noisy);
            snprintf(text, sizeof text, "%s: loop unrolling about 10 %%", kind);
            report_claim_set(&c[n++],
                  figures_unless_noisy(u5 ? REPORT_HOLDS : um >= 1.5 ? REPORT_PARTLY : REPORT_NOT,
                                       noisy),
                  text,
                  "Uniform Grid; median over the 3 scenes: holds if >= 5 %, partly if >= 1.5 %",
                  "spherebox %+.1f %%, eye %+.1f %%, forest %+.1f %% (median %+.1f %%)", u[0],
                  u[1], u[2], um);
            unsigned best = 0, worst = 0;
            for (unsigned s = 1; s < FIGURES_NSCENES; s++) {
                best = v[2][s] > v[2][best] ? s : best;
                worst = v[2][s] < v[2][worst] ? s : worst;
            }
            noisy = false;
            bool gains = figures_at_least(v[2][best], 1, z[2][best], &noisy);
            bool modest = !figures_at_least(v[2][best], 10, z[2][best], &noisy);
            bool no_loss2 = figures_at_least(v[2][worst], -1, z[2][worst], &noisy);
            snprintf(text, sizeof text, "%s: direct secondary intersection 1-7 %%", kind);
            report_claim_set(&c[n++],
                  figures_unless_noisy(gains && modest && no_loss2 ? REPORT_HOLDS
                                       : v[2][best] >= 0.5 ? REPORT_PARTLY : REPORT_NOT,
                                       noisy),
                  text,
                  "Uniform Grid; holds if the best scene gains 1..10 % and none loses more "
                  "than 1 %; partly if one gains >= 0.5 %",
                  "spherebox %+.1f %%, eye %+.1f %%, forest %+.1f %%", v[2][0], v[2][1],
                  v[2][2]);
        }
        struct figures_text why = {0};
        figures_cat(&why, "The counters say what each switch changes: the micro-cache saves "
                          "atomic line loads and triangle DMAs of cells a neighbouring ray "
                          "of the same 8-ray iteration already fetched; unrolling changes no "
                          "count (it only schedules two packet tests per loop) so its "
                          "modelled effect is nil by construction; direct intersection "
                          "resolves secondary rays in their start cell; a cell box culls "
                          "the visits whose ray misses the box of the cell's triangles, "
                          "saving their triangle DMA and packet tests but not the walk or "
                          "the line load; walk-on sends such a ray on to its next cell in "
                          "the same iteration, which saves an iteration but exposes the "
                          "latency of one more round of line loads. ");
        if ((c[0].verdict == REPORT_NOT || c[0].verdict == REPORT_PARTLY) &&
            c[3].verdict == REPORT_HOLDS)
            figures_cat(&why, "On this CPU a line load that the micro-cache saves usually "
                              "hits in the CPU's own cache, so the measured saving is smaller "
                              "than the modelled one at the Cell's %.0f-cycle atomic latency. ",
                        cost_paper()->atomic_exposed);
        if (c[0].verdict == REPORT_NOISE || c[1].verdict == REPORT_NOISE ||
            c[2].verdict == REPORT_NOISE)
            figures_cat(&why, "Some measured effects are smaller than the round-to-round "
                              "spread of this run; more repeats on a quieter machine decide "
                              "them. ");
        report_claims(&r, c, n, figures_str(&why));
        figures_text_free(&why);
        static const char *const files[] = {"ablations.csv", "ablations.json", "ablations.png",
                                            "ablations.svg"};
        report_files(&r, files, 4);
        st = report_end(&r, e);
    }
    free(res);
    return st;
}
