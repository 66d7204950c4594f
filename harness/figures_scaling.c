/* rtbench figures --only scaling: build, render, time-to-image and bytes
 * over scene size (ours; the paper argues it in §3.8 without a figure).
 * spherebox:tris=N and forest:tris=N from 50 000 to 3 200 000 triangles
 * (--quick: to 800 000; --scaling-sizes sets them), every tracer: fresh
 * builds on one thread (the paper's PPU) and on the run's threads (ours),
 * renders at depth 0 and 9, the bytes of the structure and the most bytes
 * its build added, and the grid's cells against the local-store cell
 * limit. Each scene and size is one set of points timed in the same rounds
 * (harness/figures.h), its claims decided there; judge_scaling then reads
 * every size at once. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/figures.h"
#include "harness/judge.h"
#include "harness/procstat.h"
#include "harness/results.h"
#include "tracers/grid/grid.h"

#define SC_NSCENES 2
static const char *const sc_scenes[SC_NSCENES] = {"spherebox", "forest"};
static const uint32_t sc_sizes_full[] = {50000, 200000, 800000, 3200000};
static const uint32_t sc_sizes_quick[] = {50000, 200000, 800000};

/* The points of one scene and size, per tracer t: render depth 0 (t),
 * depth 9 (5 + t), a build on one thread (10 + t), on the run's (15 + t). */
enum { SC_RENDER0 = 0, SC_RENDER9 = 5, SC_BUILD1 = 10, SC_BUILDN = 15, SC_POINTS = 20 };
#define SC_DEEP 9

struct sc_group {
    struct run_setup su[FIGURES_NTRACERS];
    struct figures_point p[SC_POINTS];
    char label[SC_POINTS][96];
    struct tracer_desc one, many;
    struct scaling_row *rows; /* its FIGURES_NTRACERS rows */
};

struct sc_state {
    struct scaling_row *rows;
    char (*detail)[256];
    unsigned nrows, nsizes;
    const uint32_t *sizes;
    uint32_t width, height;
    unsigned threads;
};

static enum err_status nomem(struct err *e) { return err_set(e, ERR_NOMEM, "out of memory"); }

/* The grid's cell limit in this run (--grid-max-cells). */
static uint32_t sc_cell_limit(const struct figures_ctx *f)
{
    return f->cli->desc.grid_max_cells ? f->cli->desc.grid_max_cells : GRID_DEFAULT_MAX_CELLS;
}


/* A group's rows from its points as they are now. */
static void sc_refresh(struct sc_group *g)
{
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
        struct scaling_row *r = &g->rows[t];
        samples_copy(&r->build1, &g->p[SC_BUILD1 + t].ms);
        samples_copy(&r->buildn, &g->p[SC_BUILDN + t].ms);
        samples_copy(&r->render0, &g->p[SC_RENDER0 + t].ms);
        samples_copy(&r->render9, &g->p[SC_RENDER9 + t].ms);
        samples_free(&r->tti9);
        unsigned n = r->buildn.n < r->render9.n ? r->buildn.n : r->render9.n;
        for (unsigned i = 0; i < n; i++)
            samples_add(&r->tti9, r->buildn.v[i] + r->render9.v[i]);
        r->point_render0 = SC_RENDER0 + (int)t;
        r->point_render9 = SC_RENDER9 + (int)t;
        r->point_build1 = SC_BUILD1 + (int)t;
        r->point_buildn = SC_BUILDN + (int)t;
        r->build1_us_per_tri = r->tris ? 1e3 * figures_median(&r->build1) / r->tris : (double)NAN;
    }
}

static unsigned sc_group_judge(void *arg, struct report_claim *c)
{
    struct sc_group *g = arg;
    sc_refresh(g);
    return judge_scaling(g->rows, FIGURES_NTRACERS, c);
}

/* The facts of each row from its first timed builds. */
static void sc_facts(struct sc_group *g, char (*detail)[256])
{
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
        struct scaling_row *r = &g->rows[t];
        const struct build_stats *b1 = &g->p[SC_BUILD1 + t].build;
        r->bytes = b1->bytes;
        r->bytes_per_tri = r->tris ? (double)r->bytes / r->tris : (double)NAN;
        r->cells = b1->cells;
        r->nonempty = b1->nonempty;
        r->refs = b1->refs;
        r->cell_limited = b1->cell_limited;
        r->tris_per_cell = r->nonempty ? (double)r->refs / (double)r->nonempty : 0.0;
        snprintf(detail[t], sizeof detail[t], "%s", b1->detail);
        r->build_detail = detail[t];
    }
}

/* Measures one scene at one size into g->rows (FIGURES_NTRACERS of them,
 * scene, size and places already set). */
static enum err_status sc_group_run(struct figures_ctx *f, const struct sc_state *s,
                                    struct sc_group *g, const char *scene, uint32_t tris,
                                    char (*detail)[256], struct report_claim *c, unsigned *nc,
                                    struct err *e)
{
    char spec[64];
    snprintf(spec, sizeof spec, "%s:tris=%u", scene, tris);
    g->one = g->many = f->cli->desc;
    g->one.build_threads = 1;
    g->many.build_threads = s->threads;
    enum err_status st = run_setup(spec, NULL, figures_tracers[0], &g->many, &g->su[0], e);
    for (unsigned t = 1; st == ERR_OK && t < FIGURES_NTRACERS; t++)
        st = run_setup_same_scene(&g->su[0], figures_tracers[t], &g->many, &g->su[t], e);
    if (st != ERR_OK)
        return st;
    /* The scene's own count: a generator's is close to tris=N, not equal. */
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
        g->rows[t].tris = g->su[0].scene->ntris;
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
        const char *tr = figures_tracers[t];
        for (unsigned k = 0; k < 4; k++) {
            static const char *const what[4] = {"depth 0", "depth 9", "build, 1 thread",
                                                "build, threads"};
            struct figures_point *p = &g->p[5 * k + t];
            snprintf(g->label[5 * k + t], sizeof g->label[0], "%s %s %s", tr, spec, what[k]);
            p->label = g->label[5 * k + t];
            p->setup = &g->su[k < 2 ? t : 0];
            p->opts = figures_opts(f, k == 1 ? SC_DEEP : 0);
            p->opts.width = s->width;
            p->opts.height = s->height;
            if (k >= 2) {
                p->build_tracer = tr;
                p->build_desc = k == 2 ? &g->one : &g->many;
            }
        }
    }
    st = figures_time(f, g->p, SC_POINTS, e);
    for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
        struct cold_build cb;
        st = proc_cold_build(spec, figures_tracers[t], &g->one, &cb, e);
        struct scaling_row *r = &g->rows[t];
        r->cold_ms = cb.build_ms;
        r->cold_kernel_ms = cb.kernel_ms >= 0 ? cb.kernel_ms : (double)NAN;
        r->cold_peak_bytes = cb.peak_bytes >= 0 ? cb.peak_bytes : (double)NAN;
        figures_step(f, "a cold build");
    }
    if (st == ERR_OK) {
        sc_facts(g, detail);
        st = figures_decide(f, g->p, SC_POINTS, sc_group_judge, g, c, nc, e);
    }
    return st;
}

static void sc_group_free(struct sc_group *g)
{
    for (unsigned i = 0; i < SC_POINTS; i++)
        figures_point_free(&g->p[i]);
    for (unsigned t = FIGURES_NTRACERS; t-- > 0;)
        run_teardown(&g->su[t]);
}

static const struct col sc_cols[] = {
    TABLE_COL("scene", COL_TEXT, struct scaling_row, scene),
    TABLE_COL("scene_index", COL_UNSIGNED, struct scaling_row, scene_index),
    TABLE_COL("triangles", COL_UNSIGNED, struct scaling_row, tris),
    TABLE_COL("size_index", COL_UNSIGNED, struct scaling_row, size_index),
    TABLE_COL("tracer", COL_TEXT, struct scaling_row, tracer),
    TABLE_COL("tracer_index", COL_UNSIGNED, struct scaling_row, tracer_index),
    TABLE_COL("ours", COL_BOOL, struct scaling_row, ours),
    TABLE_COL("build_threads", COL_UNSIGNED, struct scaling_row, build_threads),
    TABLE_COL("build_1_thread_ms", COL_SAMPLES, struct scaling_row, build1),
    TABLE_COL("build_threads_ms", COL_SAMPLES, struct scaling_row, buildn),
    TABLE_COL("cold_build_ms", COL_NUM, struct scaling_row, cold_ms),
    TABLE_COL("cold_build_kernel_ms", COL_NUM, struct scaling_row, cold_kernel_ms),
    TABLE_COL("cold_build_peak_bytes", COL_NUM, struct scaling_row, cold_peak_bytes),
    TABLE_COL("build_1_thread_us_per_triangle", COL_NUM, struct scaling_row, build1_us_per_tri),
    TABLE_COL("render_depth0_ms", COL_SAMPLES, struct scaling_row, render0),
    TABLE_COL("render_depth9_ms", COL_SAMPLES, struct scaling_row, render9),
    TABLE_COL("tti_depth9_ms", COL_SAMPLES, struct scaling_row, tti9),
    TABLE_COL("bytes", COL_UINT, struct scaling_row, bytes),
    TABLE_COL("bytes_per_triangle", COL_NUM, struct scaling_row, bytes_per_tri),
    TABLE_COL("cells", COL_UINT, struct scaling_row, cells),
    TABLE_COL("nonempty", COL_UINT, struct scaling_row, nonempty),
    TABLE_COL("refs", COL_UINT, struct scaling_row, refs),
    TABLE_COL("triangles_per_nonempty_cell", COL_NUM, struct scaling_row, tris_per_cell),
    TABLE_COL("cell_limited", COL_BOOL, struct scaling_row, cell_limited),
    TABLE_COL("build_detail", COL_TEXT, struct scaling_row, build_detail),
};

/* ---- the plot ---------------------------------------------------------- */

/* One series as a datablock: x (triangles), y, and an interval when given. */
static void sc_block(struct figures_text *gp, const struct sc_state *s, unsigned scene,
                     unsigned tracer, const char *name, double (*y)(const struct scaling_row *),
                     const struct samples *(*iv)(const struct scaling_row *))
{
    figures_cat(gp, "$%s_%u_%u << EOD\n", name, scene, tracer);
    for (unsigned i = 0; i < s->nrows; i++) {
        const struct scaling_row *r = &s->rows[i];
        if (r->scene_index != scene || r->tracer_index != tracer)
            continue;
        double v = y(r);
        if (!(v > 0))
            continue;
        if (iv) {
            struct estimate x = paired_estimate(iv(r)->v, iv(r)->n);
            figures_cat(gp, "%u %.6g %.6g %.6g\n", r->tris, v, x.lo, x.hi);
        } else
            figures_cat(gp, "%u %.6g\n", r->tris, v);
    }
    figures_cat(gp, "EOD\n");
}

static double y_build1(const struct scaling_row *r) { return figures_median(&r->build1); }
static double y_buildn(const struct scaling_row *r) { return figures_median(&r->buildn); }
static double y_render0(const struct scaling_row *r) { return figures_median(&r->render0); }
static double y_render9(const struct scaling_row *r) { return figures_median(&r->render9); }
static double y_bytes(const struct scaling_row *r) { return r->bytes_per_tri; }
static double y_peak(const struct scaling_row *r)
{
    return r->tris && r->cold_peak_bytes > 0 ? r->cold_peak_bytes / r->tris : (double)NAN;
}
static double y_per_cell(const struct scaling_row *r)
{
    return r->tris_per_cell > 0 ? r->tris_per_cell : (double)NAN;
}
static const struct samples *iv_build1(const struct scaling_row *r) { return &r->build1; }
static const struct samples *iv_render9(const struct scaling_row *r) { return &r->render9; }

static enum err_status sc_plot(struct figures_ctx *f, const struct sc_state *s, struct err *e)
{
    struct figures_text gp = {0};
    static const struct {
        const char *a, *b; /* datablock names: solid and dashed */
        double (*ya)(const struct scaling_row *), (*yb)(const struct scaling_row *);
        const struct samples *(*iv)(const struct scaling_row *);
        const char *title, *ylabel;
        unsigned ntracers;
    } panels[4] = {
        {"b1", "bn", y_build1, y_buildn, iv_build1, "build: 1 thread, -- %u", "build ms",
         FIGURES_NTRACERS},
        {"r9", "r0", y_render9, y_render0, iv_render9, "render: depth 9, -- 0", "render ms",
         FIGURES_NTRACERS},
        {"by", "pk", y_bytes, y_peak, NULL, "bytes/tri, -- cold peak", "bytes per triangle",
         FIGURES_NTRACERS},
        {"pc", NULL, y_per_cell, NULL, NULL, "tris/cell, o: limit", "triangles per cell or leaf",
         3},
    };
    for (unsigned sc = 0; sc < SC_NSCENES; sc++)
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            for (unsigned p = 0; p < 4; p++) {
                sc_block(&gp, s, sc, t, panels[p].a, panels[p].ya, panels[p].iv);
                if (panels[p].b)
                    sc_block(&gp, s, sc, t, panels[p].b, panels[p].yb, NULL);
            }
    /* The sizes where the grid's cell limit binds, marked in the last panel. */
    unsigned nlimited[SC_NSCENES] = {0};
    for (unsigned sc = 0; sc < SC_NSCENES; sc++) {
        figures_cat(&gp, "$lim_%u << EOD\n", sc);
        for (unsigned i = 0; i < s->nrows; i++) {
            const struct scaling_row *r = &s->rows[i];
            if (r->scene_index == sc && !strcmp(r->tracer, "grid") && r->cell_limited) {
                figures_cat(&gp, "%u %.6g\n", r->tris, r->tris_per_cell);
                nlimited[sc]++;
            }
        }
        figures_cat(&gp, "EOD\n");
    }
    figures_cat(&gp,
                "set termoption noenhanced\n"
                "set multiplot title 'Scaling over scene size (ours): %ux%u, %u workers; medians, "
                "%.0f %% intervals on solid builds and renders' font ',11'\n"
                "set logscale xy\nset grid\nset format x '%%.0s%%c'\nunset key\n",
                s->width, s->height, f->workers, 100 * PAIRED_LEVEL);
    for (unsigned sc = 0; sc < SC_NSCENES; sc++)
        for (unsigned p = 0; p < 4; p++) {
            figures_panel(&gp, SC_NSCENES, 4, sc * 4 + p, 0.06, 0.07);
            char title[128];
            snprintf(title, sizeof title, panels[p].title, s->threads);
            figures_cat(&gp, "set title '%s: %s' font ',9'\nset ylabel '%s'\nset xlabel "
                             "'triangles'\nplot ",
                        sc_scenes[sc], title, panels[p].ylabel);
            for (unsigned t = 0; t < panels[p].ntracers; t++) {
                const char *col = figures_colour(figures_tracers[t]);
                figures_cat(&gp, "%s$%s_%u_%u using 1:2 with linespoints lw 2 pt 7 lc rgb '%s'",
                            t ? ", " : "", panels[p].a, sc, t, col);
                if (panels[p].iv)
                    figures_cat(&gp, ", $%s_%u_%u using 1:2:3:4 with yerrorbars pt 7 lc rgb '%s'",
                                panels[p].a, sc, t, col);
                if (panels[p].b)
                    figures_cat(&gp, ", $%s_%u_%u using 1:2 with linespoints lw 1.5 dt 2 pt 6 "
                                     "lc rgb '%s'",
                                panels[p].b, sc, t, col);
            }
            if (p == 3 && nlimited[sc])
                figures_cat(&gp, ", $lim_%u using 1:2 with points pt 6 ps 2.5 lw 2 lc rgb "
                                 "'#000000'",
                            sc);
            figures_cat(&gp, "\n");
        }
    figures_tracer_key(&gp, 0.06, "with linespoints lw 2 pt 7 lc rgb '%s'");
    figures_cat(&gp, "unset multiplot\n");
    enum err_status st = gp.failed ? nomem(e)
                                   : results_plot(f->dir, "scaling", "scaling.csv",
                                                  figures_str(&gp), e);
    figures_text_free(&gp);
    return st;
}

/* ---- the report -------------------------------------------------------- */

static void sc_table(struct report_section *r, const struct sc_state *s)
{
    fprintf(r->f,
            "| scene | triangles | tracer | build, 1 thread ms | build, %u threads ms | cold "
            "build ms (kernel ms) | render depth 0 ms | render depth 9 ms | tti depth 9 ms | MB "
            "(bytes/triangle) | cold build peak MB | cells (non-empty) | triangles per "
            "non-empty |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
            s->threads);
    for (unsigned i = 0; i < s->nrows; i++) {
        const struct scaling_row *w = &s->rows[i];
        fprintf(r->f,
                "| %s | %u | %s | %.0f | %.0f | %.0f (%.0f) | %.1f | %.1f | %.0f | %.1f (%.0f) | "
                "%.1f | ",
                w->scene, w->tris, w->tracer, figures_median(&w->build1), figures_median(&w->buildn),
                w->cold_ms, w->cold_kernel_ms, figures_median(&w->render0), figures_median(&w->render9),
                figures_median(&w->tti9), (double)w->bytes / 1e6, w->bytes_per_tri,
                w->cold_peak_bytes / 1e6);
        if (w->cells)
            fprintf(r->f, "%llu (%llu)%s | %.1f |\n", (unsigned long long)w->cells,
                    (unsigned long long)w->nonempty, w->cell_limited ? ", limit binds" : "",
                    w->tris_per_cell);
        else
            fprintf(r->f, "- | - |\n");
    }
    fputc('\n', r->f);
}

static enum err_status sc_report(struct figures_ctx *f, const struct sc_state *s,
                                 const struct report_claim *c, unsigned nc, struct err *e)
{
    char run_line[640], extra[192];
    snprintf(extra, sizeof extra, "%ux%u images; builds on 1 and on %u threads", s->width,
             s->height, s->threads);
    figures_run_line(f, extra, run_line, sizeof run_line);
    struct report_section r;
    enum err_status st = report_begin(&r, f->dir, "scaling",
                                      "Scaling over scene size: build, render, bytes and the "
                                      "grid's cell limit (ours)",
                                      run_line, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§3.8",
                 "Since only about 100 KByte can be used for this, the size of the grid is "
                 "limited to about 800000 cells. The performance of larger scenes, like the "
                 "\"fairy\" scene (cf. figure 4) suffers from this limitation. [...] This way "
                 "the extended grid can efficiently handle much bigger scenes than the simple "
                 "uniform grid.");
    fprintf(r.f,
            "Beyond the paper's figures: spherebox and forest with `tris=N`, from %u to %u "
            "triangles, every tracer. Each size is one set of points timed in the same "
            "rounds: a fresh build on one thread (the paper's PPU), a fresh build on %u "
            "threads (ours; grid, hgrid and bih build the same structure for any count), and "
            "renders at depth 0 and "
            "%u. Builds in one process reuse the memory earlier builds freed; a cold build "
            "is one build on one thread in a fresh rtbench process, as a user's first build "
            "meets the machine, measured once: its kernel ms is the kernel's CPU time during "
            "it (fresh pages provided and cleared), its peak the most memory it added to the "
            "process (the structure and its temporaries; /proc's high-water mark, reset "
            "before the build). The grid's cell limit is %u cells (the "
            "local-store bit array); \"limit binds\" marks sizes where the cube-root rule "
            "asked for more.\n\n",
            s->sizes[0], s->sizes[s->nsizes - 1], s->threads, SC_DEEP, sc_cell_limit(f));
    report_image(&r, "scaling.png", "Scaling over scene size");
    sc_table(&r, s);
    report_claims(&r, c, nc,
                  "Claims across sizes read medians and intervals of points timed in different "
                  "rounds (one set of rounds per size); those within one size pair round by "
                  "round.");
    static const char *const files[] = {"scaling.csv", "scaling.json", "scaling.png",
                                        "scaling.svg"};
    report_files(&r, files, sizeof files / sizeof files[0]);
    return report_end(&r, e);
}

enum err_status figures_scaling(struct figures_ctx *f, struct err *e)
{
    struct sc_state s = {0};
    const struct cli *cli = f->cli;
    if (cli->nscaling_sizes) {
        s.sizes = cli->scaling_sizes;
        s.nsizes = cli->nscaling_sizes;
    } else if (f->quick) {
        s.sizes = sc_sizes_quick;
        s.nsizes = sizeof sc_sizes_quick / sizeof sc_sizes_quick[0];
    } else {
        s.sizes = sc_sizes_full;
        s.nsizes = sizeof sc_sizes_full / sizeof sc_sizes_full[0];
    }
    /* A quarter of the run's image each way: the largest scenes' deep
     * renders on the grid take seconds a round. */
    s.width = f->width / 4 ? f->width / 4 : 1;
    s.height = f->height / 4 ? f->height / 4 : 1;
    s.threads = cli->desc.build_threads ? cli->desc.build_threads : f->workers;
    s.nrows = SC_NSCENES * s.nsizes * FIGURES_NTRACERS;
    s.rows = calloc(s.nrows, sizeof *s.rows);
    s.detail = calloc(s.nrows, sizeof *s.detail);
    struct sc_group *g = calloc(1, sizeof *g);
    enum err_status st = s.rows && s.detail && g ? ERR_OK : nomem(e);
    figures_begin(f, SC_NSCENES * s.nsizes * (figures_time_steps(f, SC_POINTS) + FIGURES_NTRACERS));
    for (unsigned sc = 0; st == ERR_OK && sc < SC_NSCENES; sc++)
        for (unsigned z = 0; st == ERR_OK && z < s.nsizes; z++) {
            struct scaling_row *rows = &s.rows[(sc * s.nsizes + z) * FIGURES_NTRACERS];
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
                rows[t] = (struct scaling_row){
                    .scene = sc_scenes[sc], .tracer = figures_tracers[t], .tris = s.sizes[z],
                    .scene_index = sc, .tracer_index = t, .size_index = z,
                    .ours = t < 3, .build_threads = s.threads};
            memset(g, 0, sizeof *g);
            g->rows = rows;
            struct report_claim c[JUDGE_MAX_CLAIMS];
            unsigned nc = 0;
            st = sc_group_run(f, &s, g, sc_scenes[sc], s.sizes[z],
                              &s.detail[(sc * s.nsizes + z) * FIGURES_NTRACERS], c, &nc, e);
            if (st == ERR_OK)
                sc_refresh(g);
            sc_group_free(g);
        }
    free(g);
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = st == ERR_OK ? judge_scaling(s.rows, s.nrows, c) : 0;
    if (st == ERR_OK) {
        struct table t = {sc_cols, sizeof sc_cols / sizeof sc_cols[0], s.rows, sizeof *s.rows,
                          s.nrows};
        cJSON *head = figures_json(f, "scaling", "build, render, time-to-image and bytes over "
                                                 "scene size, every tracer (ours)");
        st = head ? ERR_OK : nomem(e);
        if (st == ERR_OK) {
            cJSON_AddNumberToObject(head, "image_width", s.width);
            cJSON_AddNumberToObject(head, "image_height", s.height);
            cJSON_AddNumberToObject(head, "deep_depth", SC_DEEP);
            cJSON_AddNumberToObject(head, "grid_cell_limit", sc_cell_limit(f));
            st = figures_emit(f, "scaling", &t, head, e);
        }
    }
    if (st == ERR_OK)
        st = sc_plot(f, &s, e);
    if (st == ERR_OK)
        st = sc_report(f, &s, c, nc, e);
    for (unsigned i = 0; s.rows && i < s.nrows; i++) {
        samples_free(&s.rows[i].build1);
        samples_free(&s.rows[i].buildn);
        samples_free(&s.rows[i].render0);
        samples_free(&s.rows[i].render9);
        samples_free(&s.rows[i].tti9);
    }
    free(s.rows);
    free(s.detail);
    return st;
}
