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
#include <pthread.h>
#include <sched.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "cell/spe.h"
#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/embree_scene.h"
#include "harness/judge.h"
#include "harness/options.h"
#include "harness/paired.h"
#include "harness/procstat.h"
#include "harness/provenance.h"
#include "harness/results.h"
#include "harness/run.h"
#include "scenes/scene.h"

#define QUICK_W 320
#define QUICK_H 256

/* Progress lines at most this often (milliseconds). */
#define PROGRESS_EVERY_MS 2000.0

const char *const figures_scenes[FIGURES_NSCENES] = {"spherebox", "eye", "forest"};
const char *const figures_tracers[FIGURES_NTRACERS] = {"grid", "hgrid", "bih", "embree",
                                                       "embree16"};

struct figure {
    const char *name;
    const char *title;
    enum err_status (*run)(struct figures_ctx *, struct err *);
    double est_quick_s, est_full_s; /* estimated seconds for --quick and for full size,
                                       from runs on an idle 2-core AMD EPYC; the progress
                                       line's "expected" reads them */
};

static const struct figure figures[] = {
    {"images", "Reference images of every scene by every tracer", figures_images, 4, 17},
    {"fig2", "Fig. 2: speed-up over workers (eye)", figures_fig2, 3, 31},
    {"fig3", "Fig. 3: render time over tile size and shape", figures_fig3, 18, 62},
    {"fig5", "Fig. 5: share of rays per recursion depth", figures_fig5, 2, 3},
    {"fig6", "Fig. 6: build time, render time and time-to-image", figures_fig6, 18, 108},
    {"fig7", "Fig. 7: spherebox at recursion depth 0, 1, 2 and 9", figures_fig7, 2, 5},
    {"fig8", "Fig. 8: render time over recursion depth (spherebox)", figures_fig8, 19, 225},
    {"table1", "Table 1: cost of loading 8 bytes from main memory", figures_table1, 1, 2},
    {"ablations", "Ablations: micro-cache, loop unrolling, direct secondary intersection",
     figures_ablations, 24, 290},
    {"accuracy", "Accuracy versus time: image error and render time over depth",
     figures_accuracy, 48, 160},
    {"hardcases", "Hard cases: escapes, shared edges, offsets, extreme rays, degenerate geometry",
     figures_hardcases, 14, 220},
    {"scaling", "Scaling over scene size: build, render, bytes and the grid's cell limit",
     figures_scaling, 90, 420},
    {"simd", "SIMD width: what 8 and 16 lanes buy single rays and packets", figures_simd, 300,
     900},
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

double figures_median(const struct samples *s) { return paired_estimate(s->v, s->n).median; }

double figures_ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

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

void figures_tracer_key(struct figures_text *gp, double h, const char *style)
{
    const char *titles[FIGURES_NTRACERS], *styles[FIGURES_NTRACERS];
    char text[FIGURES_NTRACERS][96];
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
        snprintf(text[t], sizeof text[t], style, figures_colour(figures_tracers[t]));
        titles[t] = figures_label(figures_tracers[t]);
        styles[t] = text[t];
    }
    figures_key_strip(gp, h, titles, styles, FIGURES_NTRACERS);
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

const char *figures_scene_colour(const char *scene)
{
    static const struct {
        const char *name, *colour;
    } colours[] = {
        {"spherebox", "#d62728"}, {"eye", "#17becf"}, {"forest", "#8c564b"},
    };
    for (size_t i = 0; i < sizeof colours / sizeof colours[0]; i++)
        if (strcmp(colours[i].name, scene) == 0)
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
    o.spe.no_pin = f->cli->render.spe.no_pin;
    o.shade.max_depth = depth;
    return o;
}

/* The options of the figures' renders: the run's size and workers, not
 * the command line's render defaults; depths are the rows' (or the
 * figure's "depth"), and a row that flips a switch says so. */
static cJSON *figure_options(const struct figures_ctx *f)
{
    struct render_opts r = figures_opts(f, 0);
    r.tile_w = f->cli->render.tile_w;
    r.tile_h = f->cli->render.tile_h;
    r.shade = f->cli->render.shade;
    cJSON *options = options_json_for(f->cli, &f->cli->desc, &r);
    cJSON_ReplaceItemInObject(options, "depth", cJSON_CreateNull());
    return options;
}

cJSON *figures_json(const struct figures_ctx *f, const char *figure, const char *what)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "figure", figure);
    cJSON_AddStringToObject(j, "what", what);
    cJSON *o = cJSON_AddObjectToObject(j, "run");
    cJSON_AddNumberToObject(o, "width", f->width);
    cJSON_AddNumberToObject(o, "height", f->height);
    cJSON_AddNumberToObject(o, "workers", f->workers);
    cJSON_AddNumberToObject(o, "warmup", f->warmup);
    cJSON_AddNumberToObject(o, "rounds", f->rounds);
    cJSON_AddNumberToObject(o, "max_rounds", f->max_rounds);
    cJSON_AddStringToObject(o, "pairs", f->at_once ? "at-once" : "back-to-back");
    if (f->at_once) {
        cJSON *cpus = cJSON_AddArrayToObject(o, "pair_cpus");
        for (unsigned k = 0; k < 2; k++)
            cJSON_AddItemToArray(cpus, cJSON_CreateNumber(f->pair_cpu[k]));
    }
    cJSON_AddNumberToObject(o, "interval_level", PAIRED_LEVEL);
    cJSON_AddNumberToObject(o, "modelled_spes", f->spes);
    cJSON_AddBoolToObject(o, "quick", f->quick);
    cJSON_AddStringToObject(o, "governor", f->governor);
    cJSON_AddStringToObject(o, "loadavg_start", f->loadavg_start);
    cJSON_AddItemToObject(j, "options", figure_options(f));
    run_stamp_json(j, f->cli);
    return j;
}

enum err_status figures_emit(const struct figures_ctx *f, const char *stem,
                             const struct table *t, cJSON *head, struct err *e)
{
    cJSON *options = figure_options(f);
    enum err_status st = table_write(f->dir, stem, t, head, options, e);
    cJSON_Delete(options);
    return st;
}

/* The first line of a small file ("" if it cannot be read). */
static void read_line(const char *path, char *out, size_t size)
{
    out[0] = '\0';
    FILE *fp = fopen(path, "r");
    if (!fp)
        return;
    if (!fgets(out, (int)size, fp))
        out[0] = '\0';
    out[strcspn(out, "\n")] = '\0';
    fclose(fp);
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
             "Made %s by commit %s on %s (%u cores, governor %s, load average %s when done): "
             "%ux%u pixels, %u workers, DMA %s, warm-up %u, %u to %u paired rounds, medians "
             "with %.0f %% intervals%s%s%s.",
             p.date, p.commit, p.cpu, p.cores, *f->governor ? f->governor : "not shown", load,
             f->width, f->height, f->workers, spe_dma_mode_name(f->cli->render.spe.dma),
             f->warmup, f->rounds, f->max_rounds, 100 * PAIRED_LEVEL,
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
    samples_free(&p->ms);
    samples_free(&p->util);
    samples_free(&p->load);
    img_free(&p->image);
    cJSON_Delete(p->json);
    p->json = NULL;
}

/* CPU time (all threads) in milliseconds of this process and of the
 * children it has waited for (external points, cold builds): its own work,
 * not other processes' load. */
static double cpu_ms(void)
{
    double ms = 0;
    const int who[2] = {RUSAGE_SELF, RUSAGE_CHILDREN};
    for (int k = 0; k < 2; k++) {
        struct rusage u;
        if (getrusage(who[k], &u) == 0)
            ms += (double)(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
                  (double)(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
    }
    return ms;
}

/* CPU time every process has used, in milliseconds (from /proc/stat's
 * first line: all but idle and iowait); -1 if it cannot be read. */
static double machine_busy_ms(void)
{
    FILE *fp = fopen("/proc/stat", "r");
    if (!fp)
        return -1.0;
    unsigned long long v[10] = {0};
    int got = fscanf(fp, "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &v[0], &v[1], &v[2],
                     &v[3], &v[4], &v[5], &v[6], &v[7]);
    fclose(fp);
    if (got < 5)
        return -1.0;
    unsigned long long busy = v[0] + v[1] + v[2] + v[5] + v[6] + v[7];
    long hz = sysconf(_SC_CLK_TCK);
    return hz > 0 ? (double)busy * 1e3 / (double)hz : -1.0;
}

/* One run of a point: a render, a fresh build, or an external render. */
struct one_run {
    struct run_render r;
    struct run_setup fresh;
    cJSON *json;
};

static enum err_status run_point(const struct figures_ctx *f, struct figures_point *p,
                                 struct one_run *o, struct err *e)
{
    memset(o, 0, sizeof *o);
    if (p->argv) {
        enum err_status st = proc_run_json(p->argv, &o->json, e);
        const cJSON *ms = cJSON_GetObjectItemCaseSensitive(o->json, "render_ms");
        if (st == ERR_OK && !cJSON_IsNumber(ms))
            st = err_set(e, ERR_IO, "%s printed no render_ms", p->argv[0]);
        return st;
    }
    return p->build_tracer
               ? run_setup_same_scene(p->setup, p->build_tracer, p->build_desc, &o->fresh, e)
               : run_render(p->setup, &p->opts, f->spes, &o->r, e);
}

/* Adds a round to p: its time ms, the process's CPU over wall time (util)
 * and other processes' cores (other) while it ran; the first timed round
 * also keeps run o's counts, build phases and image. */
static enum err_status keep_round(struct figures_point *p, struct one_run *o, double ms,
                                  double util, double other, struct err *e)
{
    enum err_status st = ERR_OK;
    if (p->ms.n == 0) {
        if (p->argv) {
            const cJSON *m = cJSON_GetObjectItemCaseSensitive(o->json, "modelled_cell_ms");
            p->modelled_cell_ms = cJSON_IsNumber(m) ? m->valuedouble : -1.0;
            /* The point takes the run's JSON over. */
            cJSON_Delete(p->json);
            p->json = o->json;
            o->json = NULL;
        } else if (p->build_tracer) {
            p->build = o->fresh.build;
        } else {
            p->ctr = o->r.res.spe.sum;
            p->modelled_cell_ms = o->r.modelled_cell_ms;
            p->ntiles = o->r.res.ntiles;
            if (p->keep_image)
                st = figures_image_of(&o->r, &p->image, e);
        }
    }
    if (st == ERR_OK && (!samples_add(&p->ms, ms) || !samples_add(&p->util, util) ||
                         !samples_add(&p->load, other > 0 ? other : 0.0)))
        st = err_set(e, ERR_NOMEM, "out of memory");
    return st;
}

static double run_ms(const struct figures_point *p, const struct one_run *o)
{
    if (p->argv)
        return cJSON_GetObjectItemCaseSensitive(o->json, "render_ms")->valuedouble;
    return p->build_tracer ? o->fresh.build.build_ms : o->r.render_ms;
}

static void run_free(const struct figures_point *p, struct one_run *o)
{
    if (p->argv)
        cJSON_Delete(o->json);
    else if (p->build_tracer)
        run_teardown(&o->fresh);
    else
        run_render_free(&o->r);
}

/* What the machine did while one unit of a round ran. */
struct meter {
    double busy_ms, cpu_ms, wall_ms;
};

static struct meter meter_now(void)
{
    return (struct meter){machine_busy_ms(), cpu_ms(), run_now_ms()};
}

/* Other processes' cores between a and b: the machine's CPU, this
 * process's taken out (/proc/stat counts in ticks: a short run reads as
 * noise). */
static double meter_other(struct meter a, struct meter b)
{
    if (a.busy_ms < 0 || b.busy_ms < 0 || b.wall_ms <= a.wall_ms)
        return 0.0;
    return ((b.busy_ms - a.busy_ms) - (b.cpu_ms - a.cpu_ms)) / (b.wall_ms - a.wall_ms);
}

/* Runs point p once; a timed run adds a round to its samples. */
static enum err_status time_one(struct figures_ctx *f, struct figures_point *p, bool timed,
                                struct err *e)
{
    struct one_run o;
    struct meter m0 = meter_now();
    enum err_status st = run_point(f, p, &o, e);
    struct meter m1 = meter_now();
    if (st == ERR_OK && timed)
        st = keep_round(p, &o, run_ms(p, &o),
                        figures_ratio(m1.cpu_ms - m0.cpu_ms, m1.wall_ms - m0.wall_ms),
                        meter_other(m0, m1), e);
    run_free(p, &o);
    if (st != ERR_OK)
        err_prefix(e, "%s: ", p->label);
    return st;
}

/* The start of a pair: both sides wait until it opens (go) or is called
 * off (a side could not be started). */
struct gate {
    pthread_mutex_t m;
    pthread_cond_t c;
    enum { GATE_SHUT, GATE_GO, GATE_OFF } state;
};

static void gate_set(struct gate *g, int state)
{
    pthread_mutex_lock(&g->m);
    g->state = state;
    pthread_cond_broadcast(&g->c);
    pthread_mutex_unlock(&g->m);
}

/* One side of a pair rendered at once: a thread pinned to its CPU, which
 * the render's one worker inherits (spe_run pins to the caller's CPUs). */
struct pair_side {
    const struct figures_ctx *f;
    struct figures_point *p;
    struct gate *gate;
    bool ran;
    struct one_run o;
    enum err_status st;
    struct err e;
};

static void *pair_side_main(void *arg)
{
    struct pair_side *s = arg;
    pthread_mutex_lock(&s->gate->m);
    while (s->gate->state == GATE_SHUT)
        pthread_cond_wait(&s->gate->c, &s->gate->m);
    bool go = s->gate->state == GATE_GO;
    pthread_mutex_unlock(&s->gate->m);
    if (go) {
        s->st = run_point(s->f, s->p, &s->o, &s->e);
        s->ran = true;
    }
    return NULL;
}

/* Runs points p[0] and p[1] at the same moment, p[0] on CPU cpu[0] and
 * p[1] on cpu[1], into side[0] and [1] (side[k].ran: a result to free). */
static enum err_status run_pair(const struct figures_ctx *f, struct figures_point *p,
                                const int cpu[2], struct pair_side side[2], struct err *e)
{
    struct gate gate = {PTHREAD_MUTEX_INITIALIZER, PTHREAD_COND_INITIALIZER, GATE_SHUT};
    pthread_t th[2];
    unsigned started = 0;
    int rc = 0;
    for (; started < 2; started++) {
        side[started] = (struct pair_side){.f = f, .p = &p[started], .gate = &gate};
        pthread_attr_t attr;
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cpu[started], &one);
        if ((rc = pthread_attr_init(&attr)) != 0)
            break;
        rc = pthread_attr_setaffinity_np(&attr, sizeof one, &one);
        if (rc == 0)
            rc = pthread_create(&th[started], &attr, pair_side_main, &side[started]);
        pthread_attr_destroy(&attr);
        if (rc != 0)
            break;
    }
    gate_set(&gate, started == 2 ? GATE_GO : GATE_OFF);
    for (unsigned k = 0; k < started; k++)
        pthread_join(th[k], NULL);
    if (started < 2)
        return err_set(e, ERR_EXTERNAL, "%s: could not start a thread pinned to CPU %d: %s",
                       p[started].label, cpu[started], strerror(rc));
    for (unsigned k = 0; k < 2; k++)
        if (side[k].st != ERR_OK) {
            *e = side[k].e;
            err_prefix(e, "%s: ", p[k].label);
            return side[k].st;
        }
    return ERR_OK;
}

/* A round of a pair at once: p[0] and p[1] render at the same moment on
 * the two CPUs, then again with the CPUs swapped, and each keeps the
 * geometric mean of its two times. The two CPUs of a virtual machine can
 * differ by tens of percent while both are busy; over the swap each
 * configuration meets both, so t(p[1]) / t(p[0]) is the square root of the
 * two runs' ratios, in which the CPUs' speeds cancel. */
static enum err_status time_pair(struct figures_ctx *f, struct figures_point *p, bool timed,
                                 struct err *e)
{
    struct pair_side side[2][2];
    memset(side, 0, sizeof side);
    struct meter m0 = meter_now();
    enum err_status st = ERR_OK;
    for (unsigned run = 0; st == ERR_OK && run < 2; run++) {
        const int cpu[2] = {f->pair_cpu[run], f->pair_cpu[1 - run]};
        st = run_pair(f, p, cpu, side[run], e);
    }
    struct meter m1 = meter_now();
    const double util = figures_ratio(m1.cpu_ms - m0.cpu_ms, m1.wall_ms - m0.wall_ms),
                 other = meter_other(m0, m1);
    for (unsigned k = 0; st == ERR_OK && timed && k < 2; k++) {
        double ms = sqrt(run_ms(&p[k], &side[0][k].o) * run_ms(&p[k], &side[1][k].o));
        if ((st = keep_round(&p[k], &side[0][k].o, ms, util, other, e)) != ERR_OK)
            err_prefix(e, "%s: ", p[k].label);
    }
    for (unsigned run = 0; run < 2; run++)
        for (unsigned k = 0; k < 2; k++)
            if (side[run][k].ran)
                run_free(&p[k], &side[run][k].o);
    return st;
}

/* Whether point i starts a pair that renders at once. */
static bool pair_at(const struct figures_ctx *f, const struct figures_point *p, unsigned np,
                    unsigned i)
{
    return f->at_once && p[i].at_once_with_next && i + 1 < np;
}

/* mask with both points of every pair one of whose points it has. */
static uint64_t pairs_closed(const struct figures_point *p, unsigned np, uint64_t mask)
{
    for (unsigned i = 0; i + 1 < np && i + 1 < 64; i++)
        if (p[i].at_once_with_next && (mask >> i & 3))
            mask |= (uint64_t)3 << i;
    return mask;
}

/* Runs one round of the points in mask: units (a point, or a pair at once)
 * in the order A B C for even rounds and C B A for odd ones. */
static enum err_status time_round(struct figures_ctx *f, struct figures_point *p, unsigned np,
                                  uint64_t mask, unsigned round, bool timed, const char *tag,
                                  struct err *e)
{
    unsigned unit[64], nu = 0;
    for (unsigned i = 0; i < np && i < 64; i += pair_at(f, p, np, i) ? 2 : 1)
        if (mask >> i & 1 || (pair_at(f, p, np, i) && mask >> (i + 1) & 1))
            unit[nu++] = i;
    char what[160];
    enum err_status st = ERR_OK;
    for (unsigned k = 0; st == ERR_OK && k < nu; k++) {
        unsigned i = unit[round % 2 ? nu - 1 - k : k];
        bool pair = pair_at(f, p, np, i);
        st = pair ? time_pair(f, &p[i], timed, e) : time_one(f, &p[i], timed, e);
        for (unsigned j = i; j <= i + pair; j++) {
            snprintf(what, sizeof what, "%s (%s%s)", p[j].label, tag, pair ? ", at once" : "");
            figures_step(f, what);
        }
    }
    return st;
}

/* Summaries of every point from its samples. */
static void summarise(struct figures_point *p, unsigned np)
{
    for (unsigned i = 0; i < np; i++) {
        p[i].render = stats_of(p[i].ms.v, p[i].ms.n);
        p[i].cpu_util = stats_of(p[i].util.v, p[i].util.n).median;
    }
}

enum err_status figures_time_more(struct figures_ctx *f, struct figures_point *p, unsigned np,
                                  uint64_t mask, unsigned rounds, struct err *e)
{
    mask = pairs_closed(p, np, mask);
    unsigned first = 0;
    while (first < np && first < 64 && !(mask >> first & 1))
        first++;
    enum err_status st = ERR_OK;
    for (unsigned r = 0; st == ERR_OK && first < np && first < 64 && r < rounds; r++) {
        /* The round's parity follows the points' own count of rounds, so
         * added rounds keep the order (and a pair's cores) balanced. */
        const unsigned round = p[first].ms.n;
        char tag[32];
        snprintf(tag, sizeof tag, "round %u", round + 1);
        st = time_round(f, p, np, mask, round, true, tag, e);
    }
    summarise(p, np);
    return st;
}

/* Whether point i gets the warm-up: every build point does, and of the
 * renders of one scene only the deepest (the first of equals). The
 * warm-up is for what the first renders of a process and of a scene pay
 * (code and scene pages, the workers' first start); a structure is warm
 * from its build, and every render's own memory is fresh in every round
 * (rtbench fixes the mmap threshold), so a warm-up per structure measured
 * nothing the rounds do not. */
static bool warms_up(const struct figures_point *p, unsigned np, unsigned i)
{
    /* An external point's warm-up brings its binary and libraries into the
     * page cache (the process renders untimed first itself). */
    if (p[i].build_tracer || p[i].argv)
        return true;
    for (unsigned j = 0; j < np; j++) {
        if (j == i || p[j].build_tracer || p[j].argv || p[j].setup->scene != p[i].setup->scene)
            continue;
        unsigned dj = p[j].opts.shade.max_depth, di = p[i].opts.shade.max_depth;
        if (dj > di || (dj == di && j < i))
            return false;
    }
    return true;
}

unsigned figures_time_steps(const struct figures_ctx *f, unsigned np)
{
    return np * (f->warmup + f->rounds);
}

enum err_status figures_time(struct figures_ctx *f, struct figures_point *p, unsigned np,
                             struct err *e)
{
    for (unsigned i = 0; i < np; i++) {
        memset(&p[i].ms, 0, sizeof p[i].ms);
        memset(&p[i].util, 0, sizeof p[i].util);
        memset(&p[i].load, 0, sizeof p[i].load);
        memset(&p[i].build, 0, sizeof p[i].build);
        p[i].modelled_cell_ms = -1.0;
        memset(&p[i].image, 0, sizeof p[i].image);
    }
    uint64_t warm = 0, all = 0;
    for (unsigned i = 0; i < np && i < 64; i++) {
        all |= (uint64_t)1 << i;
        if (warms_up(p, np, i))
            warm |= (uint64_t)1 << i;
    }
    warm = pairs_closed(p, np, warm);
    for (unsigned i = 0; i < np && i < 64; i++)
        if (!(warm >> i & 1))
            f->prog.total -= f->warmup;
    enum err_status st = ERR_OK;
    for (unsigned w = 0; st == ERR_OK && w < f->warmup; w++)
        st = time_round(f, p, np, warm, w, false, "warm-up", e);
    for (unsigned r = 0; st == ERR_OK && r < f->rounds; r++) {
        char tag[32];
        snprintf(tag, sizeof tag, "round %u/%u", r + 1, f->rounds);
        st = time_round(f, p, np, all, r, true, tag, e);
    }
    summarise(p, np);
    return st;
}

enum err_status figures_decide(struct figures_ctx *f, struct figures_point *p, unsigned np,
                               figures_judge_fn judge, void *arg, struct report_claim *c,
                               unsigned *n, struct err *e)
{
    enum err_status st = ERR_OK;
    for (;;) {
        *n = judge(arg, c);
        uint64_t need = 0;
        for (unsigned k = 0; k < *n; k++)
            if (c[k].undecided)
                need |= c[k].points;
        /* Every claim that shares a point with one that gets rounds gets
         * them too, and so on: the points a claim reads then always have
         * the same rounds, and round i of each was measured in the same
         * round of the figure, which is what pairing by index assumes. */
        for (uint64_t before = 0; before != need;) {
            before = need;
            for (unsigned k = 0; k < *n; k++)
                if (c[k].points & need)
                    need |= c[k].points;
        }
        need = pairs_closed(p, np, need);
        for (unsigned i = 0; i < np && i < 64; i++)
            if (p[i].ms.n + 2 > f->max_rounds)
                need &= ~((uint64_t)1 << i);
        if (!need || st != ERR_OK)
            break;
        unsigned added = 0;
        for (unsigned i = 0; i < np && i < 64; i++)
            added += (unsigned)(need >> i & 1);
        f->prog.total += 2 * added;
        st = figures_time_more(f, p, np, need, 2, e);
    }
    /* Under load: most of a claim's rounds saw other processes on a core. */
    for (unsigned k = 0; k < *n; k++) {
        unsigned loaded = 0, rounds = 0;
        for (unsigned i = 0; i < np && i < 64; i++)
            if (c[k].points >> i & 1)
                for (unsigned r = 0; r < p[i].load.n; r++) {
                    rounds++;
                    loaded += p[i].load.v[r] >= FIGURES_LOAD_CORES;
                }
        c[k].under_load = rounds && 2 * loaded > rounds;
    }
    return st;
}

/* ---- Fig. 5 ----------------------------------------------------------- */

/* Fig. 5's rows: one a depth, the three scenes side by side. */
struct fig5_line {
    unsigned depth;
    uint64_t rays[FIGURES_NSCENES];
    double share[FIGURES_NSCENES]; /* of the scene's rays */
    double lanes[FIGURES_NSCENES]; /* active share of BIH packet lanes; NaN if none */
};

#define FIG5_COLS(what, kind, field)                                                         \
    TABLE_COL("spherebox_" what, kind, struct fig5_line, field[0]),                          \
    TABLE_COL("eye_" what, kind, struct fig5_line, field[1]),                                \
    TABLE_COL("forest_" what, kind, struct fig5_line, field[2])
static const struct col fig5_cols[] = {
    TABLE_COL("depth", COL_UNSIGNED, struct fig5_line, depth),
    FIG5_COLS("rays", COL_UINT, rays),
    FIG5_COLS("share", COL_NUM, share),
    FIG5_COLS("bih_lanes", COL_NUM, lanes),
};

/* Rays per depth (Embree's) and BIH packet lanes per depth of one scene. */
static enum err_status fig5_measure(struct figures_ctx *f, const char *scene,
                                    struct fig5_scene *out, struct err *e)
{
    struct run_setup s, b;
    memset(&b, 0, sizeof b);
    *out = (struct fig5_scene){.scene = scene};
    struct render_opts o = figures_opts(f, FIG5_DEPTH);
    struct run_render r;
    enum err_status st = run_setup(scene, NULL, "embree", &f->cli->desc, &s, e);
    if (st != ERR_OK)
        return st;
    st = run_render(&s, &o, f->spes, &r, e);
    figures_step(f, scene);
    for (unsigned d = 0; st == ERR_OK && d <= FIG5_DEPTH; d++)
        out->rays[d] = r.res.spe.sum.rays_per_depth[d];
    run_render_free(&r);
    if (st == ERR_OK)
        st = run_setup_same_scene(&s, "bih", &f->cli->desc, &b, e);
    if (st == ERR_OK) {
        st = run_render(&b, &o, f->spes, &r, e);
        figures_step(f, "bih lanes");
        for (unsigned d = 0; st == ERR_OK && d <= FIG5_DEPTH; d++) {
            out->lanes_active[d] = r.res.spe.sum.lanes_active_per_depth[d];
            out->lanes_total[d] = r.res.spe.sum.lanes_total_per_depth[d];
        }
        run_render_free(&r);
    }
    run_teardown(&b);
    run_teardown(&s);
    return st;
}

static void fig5_lines(const struct fig5_scene s[FIGURES_NSCENES],
                       struct fig5_line l[FIG5_DEPTH + 1])
{
    for (unsigned d = 0; d <= FIG5_DEPTH; d++) {
        l[d].depth = d;
        for (unsigned i = 0; i < FIGURES_NSCENES; i++) {
            uint64_t total = 0;
            for (unsigned k = 0; k <= FIG5_DEPTH; k++)
                total += s[i].rays[k];
            l[d].rays[i] = s[i].rays[d];
            l[d].share[i] = figures_ratio((double)s[i].rays[d], (double)total);
            l[d].lanes[i] = s[i].lanes_total[d] ? (double)s[i].lanes_active[d] /
                                                      (double)s[i].lanes_total[d]
                                                : (double)NAN;
        }
    }
}

static enum err_status fig5_plot(const struct figures_ctx *f, struct err *e)
{
    struct figures_text gp = {0};
    figures_cat(&gp, FIGURES_GP_CSV
                "set multiplot layout 1,2 title 'Fig. 5: rays per recursion depth (depth limit "
                "%u)'\nset title 'share of all rays traced'\n"
                "set xlabel 'recursion depth (0 = primary rays)'\n"
                "set ylabel 'share of all rays (%%)'\n"
                "set style data histogram\nset style histogram clustered gap 1\n"
                "set style fill solid 0.85 border -1\nset boxwidth 0.9\n"
                "set key top right\nset grid ytics\nset yrange [0:100]\nplot ",
                FIG5_DEPTH);
    for (unsigned i = 0; i < FIGURES_NSCENES; i++)
        figures_cat(&gp, "%sdatafile using (100*column('%s_share'))%s title '%s' lc rgb '%s'",
                    i ? ", " : "", figures_scenes[i], i ? "" : ":xtic(1)", figures_scenes[i],
                    figures_scene_colour(figures_scenes[i]));
    figures_cat(&gp, "\nset title 'coherence: active lanes of BIH (4x4 packets)'\n"
                     "set style data linespoints\nset ylabel 'active lanes per packet (%%)'\n"
                     "set xrange [-0.3:%u.3]\nset xtics 1\nplot ",
                FIG5_DEPTH);
    for (unsigned i = 0; i < FIGURES_NSCENES; i++)
        figures_cat(&gp,
                    "%sdatafile using 'depth':(100*column('%s_bih_lanes')) title '%s' lw 2 "
                    "pt %u lc rgb '%s'",
                    i ? ", " : "", figures_scenes[i], figures_scenes[i], 5 + 2 * i,
                    figures_scene_colour(figures_scenes[i]));
    figures_cat(&gp, "\nunset multiplot\n");
    enum err_status st = gp.failed ? err_set(e, ERR_NOMEM, "out of memory")
                                   : results_plot(f->dir, "fig5_rays_per_depth",
                                                  "fig5_rays_per_depth.csv", figures_str(&gp), e);
    figures_text_free(&gp);
    return st;
}

static enum err_status fig5_report(const struct figures_ctx *f,
                                   const struct fig5_line l[FIG5_DEPTH + 1],
                                   const struct report_claim *c, unsigned n, struct err *e)
{
    char run_line[768], extra[128];
    snprintf(extra, sizeof extra,
             "rays counted by the Embree reference, lanes by the BIH tracer, depth limit %u",
             FIG5_DEPTH);
    figures_run_line(f, extra, run_line, sizeof run_line);
    struct report_section s;
    enum err_status st = report_begin(&s, f->dir, "fig5", "Fig. 5: share of rays per recursion "
                                                          "depth",
                                      run_line, e);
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
            fprintf(s.f, " | %.2f %%", 100 * l[d].share[i]);
        for (size_t i = 0; i < FIGURES_NSCENES; i++)
            if (isfinite(l[d].lanes[i]))
                fprintf(s.f, " | %.1f %%", 100 * l[d].lanes[i]);
            else
                fprintf(s.f, " | -");
        fprintf(s.f, " |\n");
    }
    fputs("\n", s.f);
    report_claims(&s, c, n,
                  "The shares are properties of the procedural scenes, which were built to "
                  "keep the character of the paper's; the BIH lane share measures how well "
                  "16-ray packets stay together, i.e. ray coherence. Counts repeat exactly, so "
                  "these claims need no rounds.");
    static const char *const files[] = {"fig5_rays_per_depth.csv", "fig5_rays_per_depth.json",
                                        "fig5_rays_per_depth.png", "fig5_rays_per_depth.svg",
                                        "fig5_rays_per_depth.gp"};
    report_files(&s, files, 5);
    return report_end(&s, e);
}

/* Fig. 5: the share of rays per recursion depth for the three scenes, and
 * (beyond the paper, for its coherence claim) the share of active lanes of
 * the BIH tracer's 16-ray packets per depth. */
enum err_status figures_fig5(struct figures_ctx *f, struct err *e)
{
    struct fig5_scene sc[FIGURES_NSCENES];
    struct fig5_line l[FIG5_DEPTH + 1];
    figures_begin(f, 2 * FIGURES_NSCENES);
    enum err_status st = ERR_OK;
    for (unsigned i = 0; st == ERR_OK && i < FIGURES_NSCENES; i++)
        st = fig5_measure(f, figures_scenes[i], &sc[i], e);
    if (st != ERR_OK)
        return st;
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned n = judge_fig5(sc, c);
    fig5_lines(sc, l);
    struct table t = {fig5_cols, sizeof fig5_cols / sizeof fig5_cols[0], l, sizeof *l,
                      FIG5_DEPTH + 1};
    cJSON *j = figures_json(f, "fig5",
                            "share of rays per recursion depth (Embree reference), and the "
                            "share of active lanes of BIH 4x4 packets per depth");
    cJSON_AddNumberToObject(j, "depth", FIG5_DEPTH);
    st = figures_emit(f, "fig5_rays_per_depth", &t, j, e);
    if (st == ERR_OK)
        st = fig5_plot(f, e);
    if (st == ERR_OK)
        st = fig5_report(f, l, c, n, e);
    return st;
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
    f->rounds = c->repeats ? c->repeats : PAIRED_MIN_ROUNDS;
    f->max_rounds = c->max_rounds ? c->max_rounds
                    : c->quick    ? FIGURES_MAX_ROUNDS_QUICK
                                  : FIGURES_MAX_ROUNDS;
    if (f->max_rounds < f->rounds)
        f->max_rounds = f->rounds;
    /* Pairs at once need two CPUs this process may use; on fewer the run
     * falls back to back to back and says so. Not the default: a round of
     * a pair at once costs about 2.4 back-to-back rounds (two runs, each
     * as long as the slower CPU's one-worker render), which the full run's
     * 15 minutes cannot hold at 1280x1024 (results/notes/measurements.md). */
    cpu_set_t allowed;
    unsigned ncpu = 0;
    if (c->pairs == PAIRS_AT_ONCE && sched_getaffinity(0, sizeof allowed, &allowed) == 0)
        for (int k = 0; k < CPU_SETSIZE && ncpu < 2; k++)
            if (CPU_ISSET(k, &allowed))
                f->pair_cpu[ncpu++] = k;
    f->at_once = ncpu == 2;
    read_line("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor", f->governor,
              sizeof f->governor);
    read_loadavg(f->loadavg_start, sizeof f->loadavg_start);
    f->prog.t0_ms = run_now_ms();
}

const char *figures_pairs_text(const struct figures_ctx *f)
{
    if (f->at_once)
        return "at once (ours): the two configurations render at the same moment, one per "
               "core with one worker each, then again with the cores swapped, and each keeps "
               "the geometric mean of its two times";
    return f->cli->pairs == PAIRS_AT_ONCE
               ? "back to back: --pairs at-once needs two CPUs this process may use"
               : "back to back, one after the other in each round";
}

/* The head of REPORT.md: where and how the numbers were made. */
static void report_header(const struct figures_ctx *f, double total_s, struct figures_text *t)
{
    struct provenance p;
    provenance_get(&p);
    figures_cat(t, "# cellrt: the paper's claims against this machine\n\n");
    figures_cat(t,
                "This report is written by `rtbench figures` (`make figures`). It rebuilds the "
                "figures of *Streamed Ray Tracing of Single Rays on the Cell Processor* "
                "(Bingel & Hinkenjann, EGPGV 2010) on a current CPU and sets each of the "
                "paper's findings beside what was measured here. Every verdict is computed "
                "by a rule written in code (`harness/judge.c`, tested in `tests/test_judge.c`); the "
                "rule, the numbers it read and the outcome are printed together.\n\n");
    figures_cat(t, "| | |\n|---|---|\n");
    figures_cat(t, "| machine | %s, %u cores online |\n", p.cpu, p.cores);
    figures_cat(t, "| compiler | %s |\n| flags | `%s` |\n| SIMD | %s |\n", p.compiler, p.flags,
                p.simd);
    figures_cat(t,
                "| Embree | %s, at its widest instruction set here (%s; single rays and "
                "16-wide packets), unless a section says it held Embree to another |\n",
                embree_version(), embree_isa_chosen(NULL));
    figures_cat(t, "| commit | %s |\n| date | %s (last `rtbench figures` run) |\n", p.commit,
                p.date);
    figures_cat(t, "| DMA mode | %s |\n", spe_dma_mode_name(f->cli->render.spe.dma));
    figures_cat(t, "| images | %ux%u pixels (Fig. 3 and others may say otherwise) |\n",
                f->width, f->height);
    figures_cat(t, "| workers | %u (Fig. 2 sweeps 1..%u) |\n", f->workers, f->cores);
    figures_cat(t,
                "| timing | warm-up %u, then %u paired rounds a point, up to %u while a claim "
                "reading it is undecided; points compared in one figure are measured in the "
                "same rounds, in alternating order |\n",
                f->warmup, f->rounds, f->max_rounds);
    figures_cat(t, "| ablation pairs | %s |\n", figures_pairs_text(f));
    figures_cat(t, "| workers pinned | %s |\n",
                f->cli->render.spe.no_pin ? "no" : "one CPU each where each gets its own");
    figures_cat(t, "| CPU frequency governor | %s |\n",
                *f->governor ? f->governor : "not shown by this system");
    figures_cat(t, "| load average at start | %s |\n", f->loadavg_start);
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
                "A claim on measured times reads one number per round (the ratio of two "
                "configurations measured back to back in that round, for example) and decides "
                "on the %.0f %% interval of their median (order statistics: no model of the "
                "noise, nothing random). A test holds when the interval lies on its holding "
                "side of the threshold and fails when it lies on the other; when it straddles "
                "the threshold, rounds are added to the points the claim reads, two at a time, "
                "up to %u; a claim still undecided then is *inconclusive*. A claim is *not "
                "measured* when this run could not measure it (e.g. Fig. 2 when other "
                "processes held the cores), and says *under load* when other processes used "
                "%.2f cores or more during most of its rounds. Where a claim does not hold, "
                "the counters or build phases that explain it are named beside it. A section "
                "holds when all its decided claims hold, does not hold when none holds even "
                "partly, and holds partly otherwise. Every claim is also in `verdicts.json`, "
                "as data.\n\n",
                100 * PAIRED_LEVEL, f->max_rounds, FIGURES_LOAD_CORES);
    figures_cat(t,
                "Each section says which run made it (sections can be regenerated alone with "
                "`rtbench figures --only NAME`).\n");
}


static enum err_status assemble(const struct figures_ctx *f, struct err *e)
{
    struct report_entry entries[NFIGURES];
    for (size_t i = 0; i < NFIGURES; i++)
        entries[i] = (struct report_entry){figures[i].name, figures[i].title};
    struct figures_text h = {0};
    report_header(f, (run_now_ms() - f->prog.t0_ms) / 1e3, &h);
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
    fprintf(stderr,
            "figures: %ux%u, %u workers, %u to %u rounds a point, into %s/ (expected ~%s)\n",
            f.width, f.height, f.workers, f.rounds, f.max_rounds, f.dir, left);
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
            st = assemble(&f, e);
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
