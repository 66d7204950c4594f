/* rtbench figures: regenerates the paper's figures and tables, and the
 * studies it lacked, into a results folder, with results/REPORT.md setting
 * each of the paper's claims beside what was measured.
 *
 * Each figure is an entry of one table (name for --only, title, the
 * function that measures it and writes its CSV, JSON, plot and report
 * section, and how long it is expected to take, which the progress lines
 * use for the time left). This file holds the table, the run's settings,
 * the timing and progress machinery every figure uses (figures.h) and
 * Fig. 5; the other figures live in figures_image.c (reference images,
 * Fig. 7, accuracy), figures_perf.c (Fig. 2, 6, 8, Table 1, ablations) and
 * tiles.c (Fig. 3 and rtbench tiles). */
#include "harness/figures.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "cell/spe.h"
#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/provenance.h"
#include "harness/results.h"
#include "harness/run.h"
#include "scenes/scene.h"

/* Fig. 5 counts rays up to depth 8, as the paper's Fig. 5 shows 0..8. */
#define FIG5_DEPTH 8

/* Default repeats: a full run, and --quick (the whole set in minutes). */
#define FULL_REPEATS 5
#define FULL_REPEATS_SLOW 3
#define QUICK_REPEATS 3
#define QUICK_W 320
#define QUICK_H 256

/* Progress lines at most this often (milliseconds). */
#define PROGRESS_EVERY_MS 2000.0

/* The coherence claim of Fig. 5: eye's secondary rays keep this many times
 * spherebox's share of active BIH packet lanes. */
#define FIG5_COHERENCE_MARGIN 1.10

const char *const figures_scenes[FIGURES_NSCENES] = {"spherebox", "eye", "forest"};
const char *const figures_tracers[FIGURES_NTRACERS] = {"grid", "hgrid", "bih", "embree",
                                                       "embree16"};

struct figure {
    const char *name;
    const char *title;
    enum err_status (*run)(struct figures_ctx *, struct err *);
    double est_quick_s, est_full_s; /* seconds measured on the 2-core AMD EPYC machine this was
                                       written on (under other load): --quick, and full size */
};

static const struct figure figures[] = {
    {"images", "Reference images of every scene by every tracer", figures_images, 4, 55},
    {"fig2", "Fig. 2: speed-up over workers (eye)", figures_fig2, 3, 75},
    {"fig3", "Fig. 3: render time over tile size and shape", figures_fig3, 18, 175},
    {"fig5", "Fig. 5: share of rays per recursion depth", figures_fig5, 2, 20},
    {"fig6", "Fig. 6: build time, render time and time-to-image", figures_fig6, 18, 165},
    {"fig7", "Fig. 7: spherebox at recursion depth 0, 1, 2 and 9", figures_fig7, 2, 20},
    {"fig8", "Fig. 8: render time over recursion depth (spherebox)", figures_fig8, 36, 550},
    {"table1", "Table 1: cost of loading 8 bytes from main memory", figures_table1, 1, 5},
    {"ablations", "Ablations: micro-cache, loop unrolling, direct secondary intersection",
     figures_ablations, 38, 495},
    {"accuracy", "Accuracy versus time: image error and render time over depth",
     figures_accuracy, 33, 540},
};
#define NFIGURES (sizeof figures / sizeof figures[0])

/* ---- small helpers ---------------------------------------------------- */

void figures_cat(struct figures_text *t, const char *fmt, ...)
{
    if (t->failed)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = t->cap - t->n;
        int k = vsnprintf(t->s ? t->s + t->n : NULL, t->s ? room : 0, fmt, ap);
        va_end(ap);
        if (k < 0) {
            t->failed = true;
            return;
        }
        if (t->s && (size_t)k < room) {
            t->n += (size_t)k;
            return;
        }
        size_t cap = t->cap ? t->cap : 4096;
        while (cap - t->n <= (size_t)k)
            cap *= 2;
        char *s = realloc(t->s, cap);
        if (!s) {
            t->failed = true;
            return;
        }
        t->s = s;
        t->cap = cap;
    }
}

const char *figures_str(const struct figures_text *t)
{
    return t->s && !t->failed ? t->s : "";
}

void figures_text_free(struct figures_text *t)
{
    free(t->s);
    memset(t, 0, sizeof *t);
}

double figures_ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

double figures_noise(const struct stats *s)
{
    return figures_ratio(0.5 * (s->q3 - s->q1), s->median);
}

bool figures_at_least(double value, double threshold, double noise, bool *noisy)
{
    if (fabs(value - threshold) < noise)
        *noisy = true;
    return value >= threshold;
}

enum report_verdict figures_unless_noisy(enum report_verdict v, bool noisy)
{
    return noisy ? REPORT_NOISE : v;
}

void figures_panel(struct figures_text *gp, unsigned rows, unsigned cols, unsigned k,
                   double top, double bottom)
{
    double w = 1.0 / cols, h = (1.0 - top - bottom) / rows;
    unsigned r = k / cols, c = k % cols;
    figures_cat(gp, "set origin %.4f,%.4f\nset size %.4f,%.4f\n", c * w,
                bottom + (rows - 1 - r) * h, w, h);
}

void figures_key_strip(struct figures_text *gp, double h, const char *const *titles,
                       const char *const *styles, unsigned n)
{
    /* Every entry is drawn outside the strip's ranges, so only the key shows. */
    figures_cat(gp, "set origin 0,0\nset size 1,%.4f\nset lmargin 0\nset rmargin 0\n"
                    "set tmargin 0\nset bmargin 0\nunset border\nunset tics\nunset grid\n"
                    "unset xlabel\nunset ylabel\nunset title\nunset logscale\nunset arrow\n"
                    "unset offsets\nset xrange [0:1]\nset yrange [0:1]\n"
                    "set key center center horizontal font ',10' samplen 2\nplot ",
                h);
    for (unsigned i = 0; i < n; i++)
        figures_cat(gp, "%s'+' using (-1):(-1)%s %s title '%s'", i ? ", " : "",
                    strstr(styles[i], "vectors") ? ":(0):(0)" : "", styles[i],
                    titles[i]);
    figures_cat(gp, "\n");
}

const char *figures_label(const char *tracer)
{
    static const struct {
        const char *name, *label;
    } labels[] = {
        {"grid", "Uniform Grid"},
        {"hgrid", "Hierarchical Grid"},
        {"bih", "BIH (4x4 packets)"},
        {"embree", "Embree (single rays)"},
        {"embree16", "Embree (16-wide packets)"},
    };
    for (size_t i = 0; i < sizeof labels / sizeof labels[0]; i++)
        if (strcmp(labels[i].name, tracer) == 0)
            return labels[i].label;
    return tracer;
}

const char *figures_colour(const char *tracer)
{
    static const struct {
        const char *name, *colour;
    } colours[] = {
        {"grid", "#1f77b4"},  {"hgrid", "#ff7f0e"},    {"bih", "#2ca02c"},
        {"embree", "#7f7f7f"}, {"embree16", "#9467bd"},
    };
    for (size_t i = 0; i < sizeof colours / sizeof colours[0]; i++)
        if (strcmp(colours[i].name, tracer) == 0)
            return colours[i].colour;
    return "#000000";
}

struct render_opts figures_opts(const struct figures_ctx *f, unsigned depth)
{
    struct render_opts o = {0};
    o.width = f->width;
    o.height = f->height;
    o.spe.workers = f->workers;
    o.spe.dma = f->cli->render.spe.dma;
    o.shade.max_depth = depth;
    return o;
}

cJSON *figures_json(const struct figures_ctx *f, const char *figure, const char *what)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "figure", figure);
    cJSON_AddStringToObject(j, "what", what);
    cJSON *o = cJSON_AddObjectToObject(j, "options");
    cJSON_AddNumberToObject(o, "width", f->width);
    cJSON_AddNumberToObject(o, "height", f->height);
    cJSON_AddNumberToObject(o, "workers", f->workers);
    cJSON_AddNumberToObject(o, "warmup", f->warmup);
    cJSON_AddNumberToObject(o, "repeats", f->repeats);
    cJSON_AddNumberToObject(o, "repeats_slow", f->repeats_slow);
    cJSON_AddNumberToObject(o, "modelled_spes", f->spes);
    if (f->cli->desc.embree_max_isa)
        cJSON_AddStringToObject(o, "embree_max_isa", f->cli->desc.embree_max_isa);
    else
        cJSON_AddNullToObject(o, "embree_max_isa");
    cJSON_AddStringToObject(o, "dma", spe_dma_mode_name(f->cli->render.spe.dma));
    cJSON_AddBoolToObject(o, "quick", f->quick);
    return j;
}

static void read_loadavg(char *out, size_t size)
{
    snprintf(out, size, "unknown");
    FILE *fp = fopen("/proc/loadavg", "r");
    if (!fp)
        return;
    double a, b, c;
    if (fscanf(fp, "%lf %lf %lf", &a, &b, &c) == 3)
        snprintf(out, size, "%.2f %.2f %.2f (1, 5, 15 min)", a, b, c);
    fclose(fp);
}

void figures_run_line(const struct figures_ctx *f, const char *extra, char *out, unsigned size)
{
    struct provenance p;
    provenance_get(&p);
    char load[64];
    read_loadavg(load, sizeof load);
    snprintf(out, size,
             "Made %s by commit %s on %s (%u cores, load average %s when done): %ux%u pixels, "
             "%u workers, DMA %s, warm-up %u, %u repeats (%u for the slow sweeps), "
             "medians%s%s%s.",
             p.date, p.commit, p.cpu, p.cores, load, f->width, f->height, f->workers,
             spe_dma_mode_name(f->cli->render.spe.dma), f->warmup, f->repeats, f->repeats_slow,
             f->quick ? "; --quick" : "", extra && *extra ? "; " : "", extra ? extra : "");
}

enum err_status figures_image_of(const struct run_render *r, struct img *out, struct err *e)
{
    size_t n = (size_t)r->res.width * r->res.height;
    memset(out, 0, sizeof *out);
    out->pixels = malloc((n ? n : 1) * 3 * sizeof *out->pixels);
    if (!out->pixels)
        return err_set(e, ERR_NOMEM, "out of memory for a %ux%u image", r->res.width,
                       r->res.height);
    out->width = r->res.width;
    out->height = r->res.height;
    out->channels = 3;
    for (size_t i = 0; i < n; i++)
        for (unsigned c = 0; c < 3; c++) {
            float v = r->res.frame[4 * i + c];
            out->pixels[3 * i + c] = v > 1.0f ? 1.0f : v > 0.0f ? v : 0.0f; /* NaN -> 0 */
        }
    return ERR_OK;
}

/* ---- progress --------------------------------------------------------- */

void figures_begin(struct figures_ctx *f, unsigned total)
{
    f->prog.done = 0;
    f->prog.total = total ? total : 1;
    f->prog.last_print_ms = 0;
}

static void print_minutes(char *out, size_t size, double s)
{
    if (s < 90)
        snprintf(out, size, "%.0f s", s);
    else
        snprintf(out, size, "%.1f min", s / 60);
}

void figures_step(struct figures_ctx *f, const char *what)
{
    struct figures_progress *p = &f->prog;
    if (p->done < p->total)
        p->done++;
    double now = run_now_ms();
    if (p->last_print_ms > 0 && now - p->last_print_ms < PROGRESS_EVERY_MS && p->done < p->total)
        return;
    p->last_print_ms = now;
    double fig_s = (now - p->fig_t0_ms) / 1e3;
    double fig_left = fig_s * (double)(p->total - p->done) / (double)p->done;
    /* The figures still to come, at the pace measured so far: the finished
     * figures' if any, else this one's. */
    double scale = p->scale;
    if (scale <= 0 && p->fig_est_s > 0)
        scale = (fig_s + fig_left) / p->fig_est_s;
    if (scale <= 0)
        scale = 1;
    char a[32], b[32], c[32];
    print_minutes(a, sizeof a, fig_s);
    print_minutes(b, sizeof b, fig_left);
    print_minutes(c, sizeof c, fig_left + p->rest_est_s * scale);
    fprintf(stderr, "figures: %s [%u/%u] %s | %s in, ~%s left | all selected: ~%s left\n",
            p->fig, p->done, p->total, what, a, b, c);
}

/* ---- timing ----------------------------------------------------------- */

void figures_point_free(struct figures_point *p)
{
    free(p->ms);
    p->ms = NULL;
    img_free(&p->image);
}

/* Process CPU time (all threads) in milliseconds. */
static double cpu_ms(void)
{
    struct rusage u;
    if (getrusage(RUSAGE_SELF, &u) != 0)
        return 0;
    return (double)(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
           (double)(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

static enum err_status time_one(struct figures_ctx *f, struct figures_point *p, bool timed,
                                double *util, struct err *e)
{
    struct run_render r;
    double c0 = cpu_ms(), w0 = run_now_ms();
    enum err_status st = run_render(p->setup, &p->opts, f->spes, &r, e);
    double c1 = cpu_ms(), w1 = run_now_ms();
    if (st == ERR_OK && timed) {
        util[p->n] = figures_ratio(c1 - c0, w1 - w0);
        if (p->n == 0) {
            p->ctr = r.res.spe.sum;
            p->modelled_cell_ms = r.modelled_cell_ms;
            p->ntiles = r.res.ntiles;
            if (p->keep_image)
                st = figures_image_of(&r, &p->image, e);
        }
        p->ms[p->n++] = r.render_ms;
    }
    run_render_free(&r);
    if (st != ERR_OK)
        err_prefix(e, "%s: ", p->label);
    return st;
}

enum err_status figures_time(struct figures_ctx *f, struct figures_point *p, unsigned np,
                             unsigned repeats, struct err *e)
{
    for (unsigned i = 0; i < np; i++) {
        p[i].ms = calloc(repeats ? repeats : 1, sizeof *p[i].ms);
        p[i].n = 0;
        p[i].modelled_cell_ms = -1.0;
        memset(&p[i].image, 0, sizeof p[i].image);
        if (!p[i].ms)
            return err_set(e, ERR_NOMEM, "out of memory");
    }
    char what[160];
    double *util = calloc((size_t)np * (repeats ? repeats : 1), sizeof *util);
    enum err_status st = util ? ERR_OK : err_set(e, ERR_NOMEM, "out of memory");
    for (unsigned w = 0; st == ERR_OK && w < f->warmup; w++)
        for (unsigned i = 0; st == ERR_OK && i < np; i++) {
            st = time_one(f, &p[i], false, NULL, e);
            snprintf(what, sizeof what, "%s (warm-up)", p[i].label);
            figures_step(f, what);
        }
    for (unsigned r = 0; st == ERR_OK && r < repeats; r++)
        for (unsigned k = 0; st == ERR_OK && k < np; k++) {
            unsigned i = r % 2 ? np - 1 - k : k; /* A B C, then C B A */
            st = time_one(f, &p[i], true, util + (size_t)i * repeats, e);
            snprintf(what, sizeof what, "%s (round %u/%u)", p[i].label, r + 1, repeats);
            figures_step(f, what);
        }
    for (unsigned i = 0; st == ERR_OK && i < np; i++) {
        p[i].render = stats_of(p[i].ms, p[i].n);
        p[i].cpu_util = stats_of(util + (size_t)i * repeats, p[i].n).median;
    }
    free(util);
    return st;
}

enum err_status figures_time_builds(struct figures_ctx *f, const struct run_setup *base,
                                    const char *const *tracers, const struct tracer_desc *descs,
                                    unsigned n, unsigned repeats, double *ms, struct err *e)
{
    enum err_status st = ERR_OK;
    char what[160];
    for (unsigned r = 0; st == ERR_OK && r < repeats; r++)
        for (unsigned k = 0; st == ERR_OK && k < n; k++) {
            unsigned t = r % 2 ? n - 1 - k : k;
            struct run_setup x;
            st = run_setup_same_scene(base, tracers[t], &descs[t], &x, e);
            if (st == ERR_OK)
                ms[t * repeats + r] = x.build.build_ms;
            run_teardown(&x);
            snprintf(what, sizeof what, "build %s over %.60s (%u/%u)", tracers[t],
                     base->scene->name, r + 1, repeats);
            figures_step(f, what);
        }
    return st;
}

/* ---- Fig. 5 ----------------------------------------------------------- */

/* Pooled share of active lanes over depths 1..d (secondary rays), or -1. */
static double secondary_lanes(const struct spe_counters *c, unsigned d)
{
    uint64_t a = 0, t = 0;
    for (unsigned k = 1; k <= d; k++) {
        a += c->lanes_active_per_depth[k];
        t += c->lanes_total_per_depth[k];
    }
    return t ? (double)a / (double)t : -1.0;
}

/* Fig. 5: the share of rays per recursion depth for the three scenes, and
 * (beyond the paper, for its coherence claim) the share of active lanes of
 * the BIH tracer's 16-ray packets per depth. */
enum err_status figures_fig5(struct figures_ctx *f, struct err *e)
{
    uint64_t rays[FIGURES_NSCENES][FIG5_DEPTH + 1];
    uint64_t total[FIGURES_NSCENES];
    struct spe_counters lanes[FIGURES_NSCENES];
    cJSON *j = figures_json(f, "fig5",
                            "share of rays per recursion depth (Embree reference), and the "
                            "share of active lanes of BIH 4x4 packets per depth");
    cJSON_AddNumberToObject(j, "width", f->width);
    cJSON_AddNumberToObject(j, "height", f->height);
    cJSON_AddNumberToObject(j, "depth", FIG5_DEPTH);
    cJSON *scenes = cJSON_AddObjectToObject(j, "scenes");
    figures_begin(f, 2 * FIGURES_NSCENES);
    enum err_status st = ERR_OK;
    for (size_t i = 0; st == ERR_OK && i < FIGURES_NSCENES; i++) {
        struct run_setup s, b;
        st = run_setup(figures_scenes[i], NULL, "embree", &f->cli->desc, &s, e);
        if (st != ERR_OK)
            break;
        struct render_opts o = figures_opts(f, FIG5_DEPTH);
        struct run_render r;
        st = run_render(&s, &o, f->spes, &r, e);
        figures_step(f, figures_scenes[i]);
        cJSON *sj = cJSON_AddObjectToObject(scenes, figures_scenes[i]);
        if (st == ERR_OK) {
            total[i] = 0;
            cJSON *a = cJSON_AddArrayToObject(sj, "rays_per_depth");
            for (unsigned d = 0; d <= FIG5_DEPTH; d++) {
                rays[i][d] = r.res.spe.sum.rays_per_depth[d];
                total[i] += rays[i][d];
                cJSON_AddItemToArray(a, cJSON_CreateNumber((double)rays[i][d]));
            }
            cJSON_AddNumberToObject(sj, "rays", (double)total[i]);
        }
        run_render_free(&r);
        if (st == ERR_OK)
            st = run_setup_same_scene(&s, "bih", &f->cli->desc, &b, e);
        if (st == ERR_OK) {
            st = run_render(&b, &o, f->spes, &r, e);
            figures_step(f, "bih lanes");
            if (st == ERR_OK) {
                lanes[i] = r.res.spe.sum;
                cJSON *a = cJSON_AddArrayToObject(sj, "bih_lane_utilisation_per_depth");
                for (unsigned d = 0; d <= FIG5_DEPTH; d++)
                    cJSON_AddItemToArray(
                        a, lanes[i].lanes_total_per_depth[d]
                               ? cJSON_CreateNumber((double)lanes[i].lanes_active_per_depth[d] /
                                                    (double)lanes[i].lanes_total_per_depth[d])
                               : cJSON_CreateNull());
                cJSON_AddNumberToObject(sj, "bih_secondary_lane_utilisation",
                                        secondary_lanes(&lanes[i], FIG5_DEPTH));
            }
            run_render_free(&r);
            run_teardown(&b);
        }
        run_teardown(&s);
    }
    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(&csv, f->dir, "fig5_rays_per_depth.csv",
                              "depth,spherebox_rays,eye_rays,forest_rays,spherebox_share,"
                              "eye_share,forest_share,spherebox_bih_lanes,eye_bih_lanes,"
                              "forest_bih_lanes",
                              e);
    if (st == ERR_OK) {
        for (unsigned d = 0; d <= FIG5_DEPTH; d++) {
            fprintf(csv.f, "%u", d);
            for (size_t i = 0; i < FIGURES_NSCENES; i++)
                fprintf(csv.f, ",%llu", (unsigned long long)rays[i][d]);
            for (size_t i = 0; i < FIGURES_NSCENES; i++)
                fprintf(csv.f, ",%.6f", figures_ratio((double)rays[i][d], (double)total[i]));
            for (size_t i = 0; i < FIGURES_NSCENES; i++) {
                uint64_t t = lanes[i].lanes_total_per_depth[d];
                if (t)
                    fprintf(csv.f, ",%.6f",
                            (double)lanes[i].lanes_active_per_depth[d] / (double)t);
                else
                    fprintf(csv.f, ",");
            }
            fprintf(csv.f, "\n");
        }
        st = results_close(&csv, e);
    }
    if (st == ERR_OK)
        st = results_json_write(f->dir, "fig5_rays_per_depth.json", j, e);
    if (st == ERR_OK)
        st = results_plot(
            f->dir, "fig5_rays_per_depth", "fig5_rays_per_depth.csv",
            FIGURES_GP_CSV
            "set multiplot layout 1,2 title 'Fig. 5: rays per recursion depth (depth limit 8)'\n"
            "set title 'share of all rays traced'\n"
            "set xlabel 'recursion depth (0 = primary rays)'\n"
            "set ylabel 'share of all rays (%)'\n"
            "set style data histogram\nset style histogram clustered gap 1\n"
            "set style fill solid 0.85 border -1\nset boxwidth 0.9\n"
            "set key top right\nset grid ytics\nset yrange [0:100]\n"
            "plot datafile using ($5*100):xtic(1) title 'spherebox' lc rgb '#1f77b4', "
            "'' using ($6*100) title 'eye' lc rgb '#2ca02c', "
            "'' using ($7*100) title 'forest (FairyForest analogue)' lc rgb '#d62728'\n"
            "set title 'coherence: active lanes of BIH (4x4 packets)'\n"
            "set style data linespoints\nset ylabel 'active lanes per packet (%)'\n"
            "set xrange [-0.3:8.3]\nset xtics 1\n"
            "plot datafile using 1:($8*100) title 'spherebox' lw 2 pt 7 lc rgb '#1f77b4', "
            "'' using 1:($9*100) title 'eye' lw 2 pt 5 lc rgb '#2ca02c', "
            "'' using 1:($10*100) title 'forest' lw 2 pt 9 lc rgb '#d62728'\n"
            "unset multiplot\n",
            e);
    cJSON_Delete(j);
    if (st != ERR_OK)
        return st;

    /* The report: the paper's three characterisations, each a rule. */
    struct report_claim c[4];
    memset(c, 0, sizeof c);
    double primary_forest = figures_ratio((double)rays[2][0], (double)total[2]);
    double sec_eye = 1.0 - figures_ratio((double)rays[1][0], (double)total[1]);
    double sec_sb = 1.0 - figures_ratio((double)rays[0][0], (double)total[0]);
    double lane_sb = secondary_lanes(&lanes[0], FIG5_DEPTH);
    double lane_eye = secondary_lanes(&lanes[1], FIG5_DEPTH);
    snprintf(c[0].claim, sizeof c[0].claim, "FairyForest: nearly all rays are primary");
    snprintf(c[0].rule, sizeof c[0].rule,
             "holds if >= 90 %% of forest's rays are primary; partly if >= 75 %%");
    snprintf(c[0].measured, sizeof c[0].measured, "forest: %.1f %% primary",
             100 * primary_forest);
    c[0].verdict = primary_forest >= 0.90 ? REPORT_HOLDS
                   : primary_forest >= 0.75 ? REPORT_PARTLY : REPORT_NOT;
    snprintf(c[1].claim, sizeof c[1].claim, "eye: many secondary rays");
    snprintf(c[1].rule, sizeof c[1].rule,
             "holds if >= 30 %% of eye's rays are secondary; partly if >= 15 %%");
    snprintf(c[1].measured, sizeof c[1].measured, "eye: %.1f %% secondary", 100 * sec_eye);
    c[1].verdict = sec_eye >= 0.30 ? REPORT_HOLDS : sec_eye >= 0.15 ? REPORT_PARTLY : REPORT_NOT;
    snprintf(c[2].claim, sizeof c[2].claim, "spherebox: many secondary rays");
    snprintf(c[2].rule, sizeof c[2].rule,
             "holds if >= 30 %% of spherebox's rays are secondary; partly if >= 15 %%");
    snprintf(c[2].measured, sizeof c[2].measured, "spherebox: %.1f %% secondary",
             100 * sec_sb);
    c[2].verdict = sec_sb >= 0.30 ? REPORT_HOLDS : sec_sb >= 0.15 ? REPORT_PARTLY : REPORT_NOT;
    snprintf(c[3].claim, sizeof c[3].claim,
             "eye's secondary rays are bundled (coherent), spherebox's widely spread");
    snprintf(c[3].rule, sizeof c[3].rule,
             "holds if BIH packets of secondary rays keep >= %.2fx as many active lanes in "
             "eye as in spherebox; partly if more at all",
             FIG5_COHERENCE_MARGIN);
    snprintf(c[3].measured, sizeof c[3].measured,
             "active lanes, depth >= 1: eye %.1f %%, spherebox %.1f %%", 100 * lane_eye,
             100 * lane_sb);
    c[3].verdict = lane_eye < 0 || lane_sb <= 0 ? REPORT_UNMEASURED
                   : lane_eye >= FIG5_COHERENCE_MARGIN * lane_sb ? REPORT_HOLDS
                   : lane_eye > lane_sb ? REPORT_PARTLY : REPORT_NOT;

    char run_line[512];
    figures_run_line(f, "rays counted by the Embree reference, lanes by the BIH tracer, depth "
                        "limit 8", run_line, sizeof run_line);
    struct report_section s;
    st = report_begin(&s, f->dir, "fig5", "Fig. 5: share of rays per recursion depth", run_line,
                      e);
    if (st != ERR_OK)
        return st;
    report_quote(&s, "§4.1",
                 "In the FairyForest scene nearly all rays are primary rays [...] The eye scene "
                 "does generate many secondary rays, but they are very coherent [...] The "
                 "spheres scene represents a scene generating many secondary rays having a "
                 "wide spreading, resulting in low ray coherence.");
    report_image(&s, "fig5_rays_per_depth.png", "Fig. 5");
    fprintf(s.f, "| depth | rays: spherebox | rays: eye | rays: forest | BIH lanes: spherebox | "
                 "BIH lanes: eye | BIH lanes: forest |\n|---|---|---|---|---|---|---|\n");
    for (unsigned d = 0; d <= FIG5_DEPTH; d++) {
        fprintf(s.f, "| %u", d);
        for (size_t i = 0; i < FIGURES_NSCENES; i++)
            fprintf(s.f, " | %.2f %%", 100 * figures_ratio((double)rays[i][d], (double)total[i]));
        for (size_t i = 0; i < FIGURES_NSCENES; i++) {
            uint64_t t = lanes[i].lanes_total_per_depth[d];
            if (t)
                fprintf(s.f, " | %.1f %%",
                        100.0 * (double)lanes[i].lanes_active_per_depth[d] / (double)t);
            else
                fprintf(s.f, " | -");
        }
        fprintf(s.f, " |\n");
    }
    fprintf(s.f, "| all rays | %llu | %llu | %llu | | | |\n\n", (unsigned long long)total[0],
            (unsigned long long)total[1], (unsigned long long)total[2]);
    report_claims(&s, c, 4,
                  "The shares are properties of the procedural scenes, which were built to "
                  "keep the character of the paper's; the BIH lane share measures how well "
                  "16-ray packets stay together, i.e. ray coherence.");
    static const char *const files[] = {"fig5_rays_per_depth.csv", "fig5_rays_per_depth.json",
                                        "fig5_rays_per_depth.png", "fig5_rays_per_depth.svg"};
    report_files(&s, files, 4);
    return report_end(&s, e);
}

/* ---- the command ------------------------------------------------------ */

/* True if name is in the comma-separated list (or the list is empty). */
static int selected(const char *list, const char *name)
{
    if (!list || !*list)
        return 1;
    size_t n = strlen(name);
    for (const char *p = list; *p;) {
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (len == n && strncmp(p, name, n) == 0)
            return 1;
        p += len + (comma ? 1 : 0);
    }
    return 0;
}

void figures_ctx_init(struct figures_ctx *f, const struct cli *c)
{
    memset(f, 0, sizeof *f);
    f->cli = c;
    f->dir = figures_out_folder(c);
    f->quick = c->quick;
    f->width = c->render.width ? c->render.width : (c->quick ? QUICK_W : FRAME_DEFAULT_W);
    f->height = c->render.height ? c->render.height : (c->quick ? QUICK_H : FRAME_DEFAULT_H);
    f->cores = spe_default_workers();
    f->workers = c->render.spe.workers ? c->render.spe.workers : f->cores;
    f->spes = c->spes ? c->spes : 6;
    f->warmup = c->warmup;
    f->repeats = c->repeats ? c->repeats : (c->quick ? QUICK_REPEATS : FULL_REPEATS);
    f->repeats_slow = c->repeats ? c->repeats : (c->quick ? QUICK_REPEATS : FULL_REPEATS_SLOW);
    f->prog.t0_ms = run_now_ms();
}

/* The head of REPORT.md: where and how the numbers were made. */
static void report_header(const struct figures_ctx *f, const char *loadavg, double total_s,
                          struct figures_text *t)
{
    struct provenance p;
    provenance_get(&p);
    figures_cat(t, "# cellrt: the paper's claims against this machine\n\n");
    figures_cat(t,
                "This report is written by `rtbench figures` (`make figures`). It rebuilds the "
                "figures of *Streamed Ray Tracing of Single Rays on the Cell Processor* "
                "(Bingel & Hinkenjann, EGPGV 2010) on a current CPU and sets each of the "
                "paper's findings beside what was measured here. Every verdict is computed "
                "by a rule written in code (`harness/figures*.c`, `harness/tiles.c`); the "
                "rule, the numbers it read and the outcome are printed together.\n\n");
    figures_cat(t, "| | |\n|---|---|\n");
    figures_cat(t, "| machine | %s, %u cores online |\n", p.cpu, p.cores);
    figures_cat(t, "| compiler | %s |\n| flags | `%s` |\n| SIMD | %s |\n", p.compiler, p.flags,
                p.simd);
    figures_cat(t, "| commit | %s |\n| date | %s (last `rtbench figures` run) |\n", p.commit,
                p.date);
    figures_cat(t, "| DMA mode | %s |\n", spe_dma_mode_name(f->cli->render.spe.dma));
    figures_cat(t, "| images | %ux%u pixels (Fig. 3 and others may say otherwise) |\n",
                f->width, f->height);
    figures_cat(t, "| workers | %u (Fig. 2 sweeps 1..%u) |\n", f->workers, f->cores);
    figures_cat(t,
                "| timing | warm-up %u, %u repeats (%u for Fig. 8 and accuracy), medians with "
                "min-max; points compared in one figure are measured in one run, "
                "interleaved |\n",
                f->warmup, f->repeats, f->repeats_slow);
    figures_cat(t, "| load average at start | %s |\n", loadavg);
    figures_cat(t, "| this run | %s, %.0f s |\n\n", f->quick ? "--quick" : "full", total_s);
    figures_cat(t,
                "**Which numbers are modelled.** Every number labelled *modelled* (columns "
                "`modelled_*`, series \"modelled\", Table 1's modelled half) comes from the "
                "cost model (`cell/cost.c`): the runtime's deterministic event counts turned "
                "into Cell SPE cycles with the paper's constants (Table 1, 21 cycles per grid "
                "cell step, 3.2 GHz) and scheduled over %u SPEs as the tile counter hands "
                "out tiles. Nothing modelled is measured, and every number not labelled "
                "modelled is measured on this machine. Embree is a host library and has no "
                "modelled time.\n\n",
                f->spes);
    figures_cat(t,
                "**How verdicts are decided.** Each claim has a rule with explicit thresholds "
                "(printed beside it): *holds*, *holds partly* or *does not hold on this CPU*. "
                "A claim on measured times is *inconclusive (within noise)* when the number "
                "its rule decides on lies within the measured noise of the threshold (half the "
                "interquartile range of each point it reads, relative to its median, added "
                "over the points), and "
                "*not measured* when this run could not measure it (e.g. Fig. 2 when other "
                "processes held the cores). A section holds when all its decided claims hold, "
                "does not hold when none holds even partly, and holds partly otherwise.\n\n");
    figures_cat(t,
                "Each section says which run made it (sections can be regenerated alone with "
                "`rtbench figures --only NAME`).\n");
}


static enum err_status assemble(const struct figures_ctx *f, const char *loadavg,
                                struct err *e)
{
    struct report_entry entries[NFIGURES];
    for (size_t i = 0; i < NFIGURES; i++)
        entries[i] = (struct report_entry){figures[i].name, figures[i].title};
    struct figures_text h = {0};
    report_header(f, loadavg, (run_now_ms() - f->prog.t0_ms) / 1e3, &h);
    enum err_status st = h.failed ? err_set(e, ERR_NOMEM, "out of memory for the report")
                                  : report_assemble(f->dir, figures_str(&h), entries,
                                                    (unsigned)NFIGURES, e);
    figures_text_free(&h);
    return st;
}

const char *figures_out_folder(const struct cli *c) { return c->out ? c->out : "results"; }

enum err_status cmd_figures(const struct cli *c, struct err *e)
{
    if (c->only) {
        /* Every name in --only must be a figure. */
        char buf[256];
        snprintf(buf, sizeof buf, "%s", c->only);
        for (char *save = NULL, *it = strtok_r(buf, ",", &save); it;
             it = strtok_r(NULL, ",", &save)) {
            size_t i = 0;
            while (i < NFIGURES && strcmp(figures[i].name, it) != 0)
                i++;
            if (i == NFIGURES) {
                char known[256] = "";
                for (size_t k = 0; k < NFIGURES; k++)
                    snprintf(known + strlen(known), sizeof known - strlen(known), "%s%s",
                             k ? ", " : "", figures[k].name);
                return err_set(e, ERR_USAGE, "--only: unknown figure '%s' (known: %s)", it,
                               known);
            }
        }
    }
    struct figures_ctx f;
    figures_ctx_init(&f, c);
    char loadavg[64];
    read_loadavg(loadavg, sizeof loadavg);
    /* The estimates are for the default sizes; other sizes scale them. */
    double pixels = (double)f.width * f.height;
    double size_scale = pixels / (c->quick ? (double)QUICK_W * QUICK_H
                                           : (double)FRAME_DEFAULT_W * FRAME_DEFAULT_H);
    double est[NFIGURES], rest = 0, done_est = 0, done_s = 0;
    for (size_t i = 0; i < NFIGURES; i++) {
        est[i] = selected(c->only, figures[i].name)
                     ? (c->quick ? figures[i].est_quick_s : figures[i].est_full_s) * size_scale
                     : 0;
        rest += est[i];
    }
    char left[32];
    print_minutes(left, sizeof left, rest);
    fprintf(stderr, "figures: %ux%u, %u workers, %u repeats, into %s/ (expected ~%s)\n",
            f.width, f.height, f.workers, f.repeats, f.dir, left);
    enum err_status st = results_mkdir(f.dir, e);
    unsigned ran = 0;
    for (size_t i = 0; st == ERR_OK && i < NFIGURES; i++) {
        if (!selected(c->only, figures[i].name))
            continue;
        rest -= est[i];
        f.prog.fig = figures[i].name;
        f.prog.fig_t0_ms = run_now_ms();
        f.prog.fig_est_s = est[i];
        f.prog.rest_est_s = rest;
        f.prog.scale = done_est > 0 ? done_s / done_est : 0;
        st = figures[i].run(&f, e);
        double s = (run_now_ms() - f.prog.fig_t0_ms) / 1e3;
        if (st == ERR_OK) {
            fprintf(stderr, "figures: %s done in %.1f s\n", figures[i].name, s);
            done_est += est[i];
            done_s += s;
            ran++;
            st = assemble(&f, loadavg, e);
        } else {
            err_prefix(e, "%s: ", figures[i].name);
        }
    }
    if (st == ERR_OK)
        fprintf(stderr, "figures: %u figure%s in %.1f s (%.1f min); report %s/REPORT.md\n", ran,
                ran == 1 ? "" : "s", (run_now_ms() - f.prog.t0_ms) / 1e3,
                (run_now_ms() - f.prog.t0_ms) / 6e4, f.dir);
    return st;
}
