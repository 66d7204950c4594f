/* rtbench figures --only simd (ours): what SIMD width buys single rays
 * against packets. The paper's tracers are written for the SPU's 128-bit
 * registers (§3.3, §3.6); today's CPUs have 256 and 512 bits. Each of grid,
 * hgrid and bih runs from three builds of rtbench: the default 4-wide one
 * (this binary), make SIMD=avx2 (8 lanes) and make SIMD=avx512 (16 lanes),
 * found beside this binary as avx2/rtbench and avx512/rtbench (make figures
 * builds them where the CPU has their instructions). Embree's single rays
 * and 16-wide packets run held to sse4.2, avx2 and avx512 (--embree-max-isa),
 * where the CPU has them. Every point is a render in a fresh process (the
 * wide code lives in other binaries): render --json --warmup 1, its
 * render_ms, at half the run's image size each way, on the three scenes at
 * depth 0 and depth 9. One scene's points are timed in the same rounds, so
 * a claim reads a speed-up per round (harness/figures.h). */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cell/isa_check.h"
#include "harness/cli.h"
#include "harness/embree_scene.h"
#include "harness/figures.h"
#include "harness/judge.h"
#include "harness/procstat.h"
#include "harness/provenance.h"
#include "harness/results.h"

#define SD_NDEPTHS 2
static const unsigned sd_depths[SD_NDEPTHS] = {0, 9};
#define SD_NWIDTHS 3
/* Per width: lanes, the x86-64 level of its build and its name, the
 * build's folder beside this binary ("": this binary). Embree runs the
 * matching set, provenance_embree_isa(lanes). */
static const struct {
    unsigned lanes;
    int level;
    const char *march, *folder;
} sd_widths[SD_NWIDTHS] = {
    {4, 2, "x86-64-v2", ""}, {8, 3, "x86-64-v3", "avx2"}, {16, 4, "x86-64-v4", "avx512"}};

/* Tracer t of figures_tracers is one of ours (grid, hgrid, bih), not Embree. */
static bool sd_ours(unsigned t) { return t < 3; }
/* Points per scene: 2 depths x (3 of ours + 2 Embree) x 3 widths. */
#define SD_POINTS (SD_NDEPTHS * FIGURES_NTRACERS * SD_NWIDTHS)

/* What this machine can run at each width. */
struct sd_builds {
    char exe[SD_NWIDTHS][PATH_MAX]; /* ours: the binary ("" where missing) */
    const char *missing[SD_NWIDTHS]; /* why ours is missing at a width (NULL: present) */
    char why[SD_NWIDTHS][PATH_MAX + 160];
    bool embree[SD_NWIDTHS];        /* Embree runs that instruction set here */
};

/* A point's command line and the room its numbers need. */
struct sd_cmd {
    struct proc_args a;
    char width[16], height[16], depth[16], workers[16], spes[16];
};

struct sd_state {
    struct sd_builds b;
    struct simd_row *rows; /* FIGURES_NSCENES x SD_POINTS, -1 point where not measured */
    unsigned nrows;
    uint32_t width, height;
    /* What each row's render ran, kept after its point's JSON is freed. */
    char (*isa)[16], (*simd)[64];
};

struct sd_group {
    struct figures_point p[SD_POINTS];
    struct sd_cmd cmd[SD_POINTS];
    char label[SD_POINTS][96];
    struct simd_row *rows; /* its SD_POINTS rows */
    unsigned np;
};

static enum err_status nomem(struct err *e) { return err_set(e, ERR_NOMEM, "out of memory"); }

static bool sd_scene_selected(const struct figures_ctx *f, unsigned sc)
{
    return !f->cli->simd_scenes || (f->cli->simd_scenes >> sc & 1u);
}

/* Whether the rtbench at exe was built from this binary's commit (a wide
 * build left from an older commit would measure other code); why not in why. */
static bool sd_same_commit(const char *exe, char *why, size_t size)
{
    char *argv[] = {(char *)exe, "render", "--scene", "spherebox:tris=4000", "--width", "8",
                    "--height", "8", "--workers", "1", "--json", NULL};
    cJSON *j = NULL;
    struct err e = {0};
    struct provenance mine;
    provenance_get(&mine);
    const char *theirs = NULL;
    bool ran = proc_run_json(argv, &j, &e) == ERR_OK;
    if (ran) {
        const cJSON *c = cJSON_GetObjectItemCaseSensitive(
            cJSON_GetObjectItemCaseSensitive(j, "provenance"), "commit");
        theirs = cJSON_IsString(c) ? c->valuestring : NULL;
    }
    bool same = theirs && !strcmp(theirs, mine.commit);
    if (!ran)
        snprintf(why, size, "%s did not run (%s)", exe, e.msg);
    else if (!theirs)
        snprintf(why, size, "%s reports no commit", exe);
    else if (!same)
        snprintf(why, size, "%s was built from commit %s, this rtbench from %s: rebuild it", exe,
                 theirs, mine.commit);
    cJSON_Delete(j);
    return same;
}

static enum err_status sd_find_builds(struct sd_builds *b, struct err *e)
{
    memset(b, 0, sizeof *b);
    char self[PATH_MAX];
    enum err_status st = proc_self_exe(self, sizeof self, e);
    if (st != ERR_OK)
        return st;
    char *slash = strrchr(self, '/');
    size_t dir_len = slash ? (size_t)(slash - self) : 0;
    for (unsigned w = 0; w < SD_NWIDTHS; w++) {
        const char *isa = provenance_embree_isa(sd_widths[w].lanes);
        b->embree[w] = !strcmp(embree_isa_chosen(isa), isa);
        if (w == 0) {
            /* The packet width the compiler was allowed, not the Makefile's
             * level: make NATIVE=1 or ARCH= can widen a "default" build. */
            if (provenance_packet_lanes() != 4 || provenance_scalar())
                snprintf(b->why[w], sizeof b->why[w],
                         "this rtbench runs %u-lane%s packets, not the default build's 4: run "
                         "figures from the default build",
                         provenance_packet_lanes(), provenance_scalar() ? " scalar" : "");
            else
                snprintf(b->exe[w], sizeof b->exe[w], "%s", self);
            b->missing[w] = b->exe[w][0] ? NULL : b->why[w];
            continue;
        }
        if (!cellrt_isa_supported(sd_widths[w].level)) {
            snprintf(b->why[w], sizeof b->why[w], "this CPU lacks %s", sd_widths[w].march);
            b->missing[w] = b->why[w];
            continue;
        }
        int n = snprintf(b->exe[w], sizeof b->exe[w], "%.*s/%s/rtbench", (int)dir_len, self,
                         sd_widths[w].folder);
        if (n < 0 || (size_t)n >= sizeof b->exe[w] || access(b->exe[w], X_OK) != 0) {
            snprintf(b->why[w], sizeof b->why[w], "no make SIMD=%s build beside this one (%s)",
                     sd_widths[w].folder, b->exe[w]);
            b->missing[w] = b->why[w];
            b->exe[w][0] = '\0';
        } else if (!sd_same_commit(b->exe[w], b->why[w], sizeof b->why[w])) {
            b->missing[w] = b->why[w];
            b->exe[w][0] = '\0';
        }
    }
    return ERR_OK;
}

/* Point k of a scene: depth d, tracer t, width w. */
static unsigned sd_index(unsigned d, unsigned t, unsigned w)
{
    return (d * FIGURES_NTRACERS + t) * SD_NWIDTHS + w;
}

static bool sd_present(const struct sd_builds *b, unsigned t, unsigned w)
{
    return sd_ours(t) ? b->exe[w][0] != '\0' : b->embree[w] && b->exe[0][0] != '\0';
}

/* The rows of a group from its points as they are now: render ms, and
 * each row's speed-up over its tracer's 4-lane row, round by round. */
static void sd_refresh(struct sd_group *g)
{
    for (unsigned k = 0; k < SD_POINTS; k++) {
        struct simd_row *r = &g->rows[k];
        if (r->point < 0)
            continue;
        samples_copy(&r->ms, &g->p[r->point].ms);
        double m = g->p[r->point].modelled_cell_ms;
        r->modelled_ms = m >= 0 ? m : (double)NAN;
    }
    for (unsigned k = 0; k < SD_POINTS; k++) {
        struct simd_row *r = &g->rows[k];
        const struct simd_row *four = &g->rows[k - k % SD_NWIDTHS];
        samples_free(&r->speedup);
        if (r->point >= 0 && four->point >= 0)
            samples_ratio(&r->speedup, &four->ms, &r->ms, 1.0, 0.0);
    }
}

static unsigned sd_group_judge(void *arg, struct report_claim *c)
{
    struct sd_group *g = arg;
    sd_refresh(g);
    return judge_simd(g->rows, SD_POINTS, c);
}

/* The command line of one point. */
static void sd_command(const struct figures_ctx *f, const struct sd_state *s, struct sd_cmd *m,
                       const char *exe, const char *scene, const char *tracer, unsigned depth,
                       const char *embree_isa)
{
    memset(m, 0, sizeof *m);
    snprintf(m->width, sizeof m->width, "%u", s->width);
    snprintf(m->height, sizeof m->height, "%u", s->height);
    snprintf(m->depth, sizeof m->depth, "%u", depth);
    snprintf(m->workers, sizeof m->workers, "%u", f->workers);
    snprintf(m->spes, sizeof m->spes, "%u", f->spes);
    const char *words[] = {exe,      "render", "--scene", scene,     "--tracer", tracer,
                           "--depth", m->depth, "--width", m->width, "--height", m->height,
                           "--workers", m->workers, "--spes", m->spes, "--warmup", "1",
                           "--json"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        proc_args_add(&m->a, words[i]);
    if (embree_isa) {
        proc_args_add(&m->a, "--embree-max-isa");
        proc_args_add(&m->a, embree_isa);
    }
    if (f->cli->render.spe.no_pin)
        proc_args_add(&m->a, "--no-pin");
    proc_args_desc(&m->a, &f->cli->desc, tracer);
}

static enum err_status sd_group_run(struct figures_ctx *f, struct sd_state *s, struct sd_group *g,
                                    unsigned sc, unsigned gi, struct report_claim *c, unsigned *nc,
                                    struct err *e)
{
    const char *scene = figures_scenes[sc];
    g->np = 0;
    for (unsigned d = 0; d < SD_NDEPTHS; d++)
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            for (unsigned w = 0; w < SD_NWIDTHS; w++) {
                unsigned at = gi * SD_POINTS + sd_index(d, t, w);
                struct simd_row *r = &s->rows[at];
                bool ours = sd_ours(t);
                /* What it runs: ours its build's level, Embree the set asked
                 * (replaced by the one it reports having run). */
                snprintf(s->isa[at], sizeof s->isa[at], "%s",
                         ours ? sd_widths[w].march : provenance_embree_isa(sd_widths[w].lanes));
                *r = (struct simd_row){.scene = scene, .tracer = figures_tracers[t],
                                       .scene_index = sc, .tracer_index = t,
                                       .depth = sd_depths[d], .lanes = sd_widths[w].lanes,
                                       .isa = s->isa[at], .ours = ours, .simd = "",
                                       .point = -1, .modelled_ms = (double)NAN};
                if (!sd_present(&s->b, t, w))
                    continue;
                unsigned k = g->np++;
                r->point = (int)k;
                sd_command(f, s, &g->cmd[k], ours ? s->b.exe[w] : s->b.exe[0], scene,
                           figures_tracers[t], sd_depths[d],
                           ours ? NULL : provenance_embree_isa(sd_widths[w].lanes));
                snprintf(g->label[k], sizeof g->label[k], "%s %s depth %u at %u lanes",
                         figures_tracers[t], scene, sd_depths[d], sd_widths[w].lanes);
                g->p[k].label = g->label[k];
                g->p[k].argv = g->cmd[k].a.argv;
            }
    enum err_status st = figures_time(f, g->p, g->np, e);
    if (st == ERR_OK)
        st = figures_decide(f, g->p, g->np, sd_group_judge, g, c, nc, e);
    if (st == ERR_OK) {
        sd_refresh(g);
        /* What each side ran, from its own JSON. */
        for (unsigned k = 0; k < SD_POINTS; k++) {
            struct simd_row *r = &g->rows[k];
            if (r->point < 0)
                continue;
            const cJSON *j = g->p[r->point].json;
            const cJSON *isa = cJSON_GetObjectItemCaseSensitive(j, "embree_isa");
            const cJSON *prov = cJSON_GetObjectItemCaseSensitive(j, "provenance");
            const cJSON *simd = cJSON_GetObjectItemCaseSensitive(prov, "simd");
            unsigned at = gi * SD_POINTS + k;
            if (!r->ours && cJSON_IsString(isa))
                snprintf(s->isa[at], sizeof s->isa[at], "%s", isa->valuestring);
            snprintf(s->simd[at], sizeof s->simd[at], "%s",
                     cJSON_IsString(simd) ? simd->valuestring : "");
            r->simd = s->simd[at];
        }
    }
    return st;
}

static const struct col sd_cols[] = {
    TABLE_COL("scene", COL_TEXT, struct simd_row, scene),
    TABLE_COL("scene_index", COL_UNSIGNED, struct simd_row, scene_index),
    TABLE_COL("depth", COL_UNSIGNED, struct simd_row, depth),
    TABLE_COL("tracer", COL_TEXT, struct simd_row, tracer),
    TABLE_COL("tracer_index", COL_UNSIGNED, struct simd_row, tracer_index),
    TABLE_COL("ours", COL_BOOL, struct simd_row, ours),
    TABLE_COL("lanes", COL_UNSIGNED, struct simd_row, lanes),
    TABLE_COL("isa", COL_TEXT, struct simd_row, isa),
    TABLE_COL("simd", COL_TEXT, struct simd_row, simd),
    TABLE_COL("render_ms", COL_SAMPLES, struct simd_row, ms),
    TABLE_COL("speedup_over_4_lanes", COL_SAMPLES, struct simd_row, speedup),
    TABLE_COL("modelled_cell_ms", COL_NUM, struct simd_row, modelled_ms),
};

/* ---- the plot ---------------------------------------------------------- */

static enum err_status sd_plot(struct figures_ctx *f, const struct sd_state *s,
                               const struct simd_row *rows, unsigned n, struct err *e)
{
    struct figures_text gp = {0};
    /* The scenes measured (--simd-scenes may leave some out): a row of panels each. */
    unsigned sel[FIGURES_NSCENES], ns = 0;
    for (unsigned sc = 0; sc < FIGURES_NSCENES; sc++)
        for (unsigned i = 0; i < n; i++)
            if (rows[i].scene_index == sc) {
                sel[ns++] = sc;
                break;
            }
    for (unsigned sc = 0; sc < FIGURES_NSCENES; sc++)
        for (unsigned d = 0; d < SD_NDEPTHS; d++)
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
                figures_cat(&gp, "$sp_%u_%u_%u << EOD\n", sc, d, t);
                for (unsigned i = 0; i < n; i++) {
                    const struct simd_row *r = &rows[i];
                    if (r->scene_index != sc || r->depth != sd_depths[d] ||
                        r->tracer_index != t || !r->speedup.n)
                        continue;
                    struct estimate x = paired_estimate(r->speedup.v, r->speedup.n);
                    figures_cat(&gp, "%u %.6g %.6g %.6g\n", r->lanes, x.median, x.lo, x.hi);
                }
                figures_cat(&gp, "EOD\n");
            }
    figures_cat(&gp,
                "set termoption noenhanced\n"
                "set multiplot title 'SIMD width (ours): speed-up over 4 lanes (Embree dashed: "
                "over sse4.2), %ux%u, %u workers; medians, %.0f %% intervals' font ',11'\n"
                "set logscale x 2\nset xrange [3.4:19]\nset xtics (4, 8, 16)\nset grid\n"
                "unset key\n",
                s->width, s->height, f->workers, 100 * PAIRED_LEVEL);
    for (unsigned q = 0; q < ns; q++)
        for (unsigned d = 0; d < SD_NDEPTHS; d++) {
            unsigned sc = sel[q];
            figures_panel(&gp, ns, SD_NDEPTHS, q * SD_NDEPTHS + d, 0.06, 0.07);
            figures_cat(&gp, "set title '%s, depth %u' font ',9'\nset ylabel 'speed-up'\n"
                             "set xlabel 'lanes (Embree: sse4.2, avx2, avx512)'\nplot ",
                        figures_scenes[sc], sd_depths[d]);
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
                const char *col = figures_colour(figures_tracers[t]);
                figures_cat(&gp,
                            "%s$sp_%u_%u_%u using 1:2 with linespoints lw 2 pt 7 lc rgb '%s'%s, "
                            "$sp_%u_%u_%u using 1:2:3:4 with yerrorbars pt 7 lc rgb '%s'",
                            t ? ", " : "", sc, d, t, col, t >= 3 ? " dt 2" : "", sc, d, t, col);
            }
            figures_cat(&gp, ", 1 with lines lc rgb '#888888' dt 3\n");
        }
    figures_tracer_key(&gp, 0.06, "with linespoints lw 2 pt 7 lc rgb '%s'");
    figures_cat(&gp, "unset multiplot\n");
    enum err_status st = gp.failed ? nomem(e)
                                   : results_plot(f->dir, "simd", "simd.csv", figures_str(&gp), e);
    figures_text_free(&gp);
    return st;
}

/* ---- the report -------------------------------------------------------- */

static void sd_table(struct report_section *r, const struct simd_row *rows, unsigned n)
{
    fprintf(r->f, "| scene | depth | tracer | lanes | instruction set | render ms | speed-up over "
                  "4 lanes [interval] | t(embree at this width) / t | t(embree at its widest) "
                  "/ t | MODELLED Cell ms |\n"
                  "|---|---|---|---|---|---|---|---|---|---|\n");
    for (unsigned i = 0; i < n; i++) {
        const struct simd_row *w = &rows[i];
        if (w->point < 0)
            continue;
        struct estimate x = paired_estimate(w->speedup.v, w->speedup.n);
        fprintf(r->f, "| %s | %u | %s | %u | %s | %.1f | %.2f [%.2f, %.2f] | ", w->scene, w->depth,
                w->tracer, w->lanes, w->isa, figures_median(&w->ms), x.median, x.lo, x.hi);
        /* Embree single rays at this width, and at the widest it ran. */
        const struct simd_row *m = NULL, *widest = NULL;
        for (unsigned j = 0; j < n && w->ours; j++)
            if (rows[j].scene_index == w->scene_index && rows[j].depth == w->depth &&
                !strcmp(rows[j].tracer, "embree") && rows[j].point >= 0) {
                if (rows[j].lanes == w->lanes)
                    m = &rows[j];
                if (!widest || rows[j].lanes > widest->lanes)
                    widest = &rows[j];
            }
        const struct simd_row *vs[2] = {m, widest};
        for (unsigned v = 0; v < 2; v++) {
            if (vs[v]) {
                struct estimate q = judge_ratio(&w->ms, &vs[v]->ms);
                fprintf(r->f, "%.2f [%.2f, %.2f] | ", q.median, q.lo, q.hi);
            } else {
                fprintf(r->f, "- | ");
            }
        }
        if (w->ours)
            fprintf(r->f, "%.1f |\n", w->modelled_ms);
        else
            fprintf(r->f, "n/a |\n");
    }
    fputc('\n', r->f);
}

static enum err_status sd_report(struct figures_ctx *f, const struct sd_state *s,
                                 const struct report_claim *c, unsigned nc, struct err *e)
{
    char run_line[640], extra[192];
    snprintf(extra, sizeof extra, "%ux%u images; every point a render in a fresh process",
             s->width, s->height);
    figures_run_line(f, extra, run_line, sizeof run_line);
    struct report_section r;
    enum err_status st = report_begin(&r, f->dir, "simd",
                                      "SIMD width: what 8 and 16 lanes buy single rays and "
                                      "packets (ours)",
                                      run_line, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§3.6",
                 "To take advantage of the SIMD capabilities, the triangles are always organized "
                 "in packets of four. The packet size matches the SIMD width of the SPEs.");
    fprintf(r.f,
            "Beyond the paper: the same tracers built for 4 lanes (the default build, the "
            "SPU's width), 8 (`make SIMD=avx2`) and 16 (`make SIMD=avx512`). In the wide "
            "builds the BIH holds its 16-ray packet in two 8-wide vectors or one 16-wide one; "
            "grid and hgrid test one ray against both triangle packets of the unrolled loop "
            "in one 8-wide test (their 16-lane build does the same, compiled without AVX-512, "
            "which was faster: four packets at once would change which of two equal hits "
            "wins). The arithmetic is the same lane for lane, "
            "so every width renders the same image and counts the same work; the Cell cost "
            "model counts the SPU's 4-wide work at every width, so the MODELLED column does "
            "not change with the width. Embree runs single rays and 16-wide packets held to "
            "sse4.2, avx2 and avx512 (its own kernels and BVH widths per instruction set). "
            "Each point is `rtbench render --json --warmup 1` in a fresh process, timed by "
            "its render_ms; a scene's points are timed in the same rounds. ");
    for (unsigned w = 0; w < SD_NWIDTHS; w++) {
        if (s->b.missing[w])
            fprintf(r.f, "Not measured: our %u-lane build (%s). ", sd_widths[w].lanes,
                    s->b.missing[w]);
        if (!s->b.embree[w])
            fprintf(r.f, "Not measured: Embree at %s (it would run a narrower set here). ",
                    provenance_embree_isa(sd_widths[w].lanes));
    }
    fprintf(r.f, "\n\n");
    report_image(&r, "simd.png", "Speed-up over 4 lanes");
    sd_table(&r, s->rows, s->nrows);
    report_claims(&r, c, nc,
                  "Claims within one scene pair round by round; a claim over every scene holds "
                  "where it holds in each.");
    static const char *const files[] = {"simd.csv", "simd.json", "simd.png", "simd.svg"};
    report_files(&r, files, sizeof files / sizeof files[0]);
    return report_end(&r, e);
}

enum err_status figures_simd(struct figures_ctx *f, struct err *e)
{
    struct sd_state s = {0};
    enum err_status st = sd_find_builds(&s.b, e);
    if (st != ERR_OK)
        return st;
    s.width = f->width / 2 ? f->width / 2 : 1;
    s.height = f->height / 2 ? f->height / 2 : 1;
    s.nrows = FIGURES_NSCENES * SD_POINTS;
    s.rows = calloc(s.nrows, sizeof *s.rows);
    s.isa = calloc(s.nrows, sizeof *s.isa);
    s.simd = calloc(s.nrows, sizeof *s.simd);
    struct sd_group *g = calloc(1, sizeof *g);
    st = s.rows && s.isa && s.simd && g ? ERR_OK : nomem(e);
    unsigned present = 0;
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
        for (unsigned w = 0; w < SD_NWIDTHS; w++)
            present += sd_present(&s.b, t, w);
    unsigned nscenes = 0;
    for (unsigned sc = 0; sc < FIGURES_NSCENES; sc++)
        nscenes += sd_scene_selected(f, sc);
    figures_begin(f, nscenes * figures_time_steps(f, SD_NDEPTHS * present));
    for (unsigned sc = 0, gi = 0; st == ERR_OK && sc < FIGURES_NSCENES; sc++) {
        if (!sd_scene_selected(f, sc))
            continue;
        memset(g, 0, sizeof *g);
        g->rows = &s.rows[gi++ * SD_POINTS];
        struct report_claim c[JUDGE_MAX_CLAIMS];
        unsigned nc = 0;
        st = sd_group_run(f, &s, g, sc, gi - 1, c, &nc, e);
        for (unsigned i = 0; i < g->np; i++)
            figures_point_free(&g->p[i]);
    }
    free(g);
    /* Only what was measured goes on: the widths this machine has. */
    if (st == ERR_OK) {
        unsigned kept = 0;
        for (unsigned i = 0; i < nscenes * SD_POINTS; i++) {
            if (s.rows[i].point < 0)
                continue;
            struct simd_row r = s.rows[i];
            s.rows[i] = (struct simd_row){.point = -1};
            s.rows[kept++] = r;
        }
        s.nrows = kept;
    }
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = st == ERR_OK ? judge_simd(s.rows, s.nrows, c) : 0;
    if (st == ERR_OK) {
        struct table t = {sd_cols, sizeof sd_cols / sizeof sd_cols[0], s.rows, sizeof *s.rows,
                          s.nrows};
        cJSON *head = figures_json(f, "simd", "speed-up over 4 lanes of grid, hgrid and bih "
                                              "built for 4, 8 and 16 lanes, and of Embree held "
                                              "to sse4.2, avx2 and avx512 (ours)");
        st = head ? ERR_OK : nomem(e);
        if (st == ERR_OK) {
            cJSON_AddNumberToObject(head, "image_width", s.width);
            cJSON_AddNumberToObject(head, "image_height", s.height);
            cJSON *builds = cJSON_AddArrayToObject(head, "builds");
            for (unsigned w = 0; builds && w < SD_NWIDTHS; w++) {
                cJSON *b = cJSON_CreateObject();
                cJSON_AddNumberToObject(b, "lanes", sd_widths[w].lanes);
                if (s.b.missing[w])
                    cJSON_AddStringToObject(b, "missing", s.b.missing[w]);
                else
                    cJSON_AddStringToObject(b, "binary", s.b.exe[w]);
                cJSON_AddBoolToObject(b, "embree_runs_it", s.b.embree[w]);
                cJSON_AddStringToObject(b, "march", sd_widths[w].march);
                cJSON_AddStringToObject(b, "embree_isa",
                                        provenance_embree_isa(sd_widths[w].lanes));
                cJSON_AddItemToArray(builds, b);
            }
            st = figures_emit(f, "simd", &t, head, e);
        }
    }
    if (st == ERR_OK)
        st = sd_plot(f, &s, s.rows, s.nrows, e);
    if (st == ERR_OK)
        st = sd_report(f, &s, c, nc, e);
    for (unsigned i = 0; s.rows && i < s.nrows; i++) {
        samples_free(&s.rows[i].ms);
        samples_free(&s.rows[i].speedup);
    }
    free(s.rows);
    free(s.isa);
    free(s.simd);
    return st;
}
