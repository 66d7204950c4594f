/* The tile size and shape sweep (paper §3.9, Fig. 3): render time of one
 * scene and tracer over square tiles 8x8 ... 32x32 and over blocks of 1280
 * pixels from 40x32 to 1280x1, the local store's limit for the grid
 * tracer's pixel tile. The shapes are timed in the same interleaved rounds
 * (figures_time), so each shape's time pairs with 32x32's round by round,
 * beside the modelled Cell time of the same render.
 *
 * Fig. 3 is measure -> rows -> emit -> judge -> report: the points become
 * struct fig3_row for the rules (judge_fig3, harness/judge.c) and struct
 * tile_row for the CSV and JSON (one schema, tile_cols), and figures_decide
 * adds rounds while a claim is undecided.
 *
 * `rtbench tiles` runs the sweep alone for any scene and tracer (and any
 * --tiles list), prints it, and with --out DIR writes tiles_SCENE_TRACER
 * .csv/.json/.png/.svg there through the same rows and schema, so tile
 * sizes can be regression-benchmarked; `rtbench figures --only fig3` runs
 * the paper's sweep into results/ with its report section. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/cost.h"
#include "cell/dma.h"
#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/figures.h"
#include "harness/judge.h"
#include "harness/results.h"
#include "harness/table.h"
#include "scenes/scene.h"
#include "tracers/shade.h"

/* figures_decide's masks hold 64 points. */
#define MAX_SHAPES 64

/* Fig. 3 renders the eye scene with the uniform grid (see figures_fig3). */
#define FIG3_SCENE "eye"
#define FIG3_TRACER "grid"
#define FIG3_DEPTH 9
/* --quick renders Fig. 3 at this size, so blocks up to 640x2 fit across. */
#define FIG3_QUICK_W 640
#define FIG3_QUICK_H 512

/* Bytes of one frame pixel: RGBA floats (tracers/frame.c). */
#define PIXEL_BYTES (4u * (uint32_t)sizeof(float))

struct shape {
    uint32_t w, h;
};

/* Fig. 3's shapes: the blue bars (squares), then the red (1280 pixels). */
static const struct shape paper_shapes[] = {
    {8, 8},    {16, 16},  {24, 24}, {32, 32}, {40, 32},
    {80, 16},  {160, 8},  {320, 4}, {640, 2}, {1280, 1},
};
#define NPAPER (sizeof paper_shapes / sizeof paper_shapes[0])

/* Every ratio is to this shape, the paper's best square. */
static const struct shape reference = {32, 32};

static const char *family(struct shape s)
{
    return s.w == s.h ? "square" : s.w * s.h == 1280 ? "1280-pixel block" : "other";
}

/* One shape as the CSV and JSON show it (Fig. 3 and rtbench tiles alike). */
struct tile_row {
    const char *tile, *family;       /* "8x8", family() */
    uint64_t tile_w, tile_h, pixels, tiles;
    struct samples ms;               /* render ms a round: the point's (not owned) */
    struct samples ratio;            /* t(tile) / t(32x32) of the same round (owned) */
    struct samples load;             /* other processes' cores a round: the point's */
    double cpu_util;                 /* median cores the render kept busy */
    double modelled_ms;              /* MODELLED Cell ms; NaN for host tracers */
    double modelled_ratio;           /* MODELLED t(tile) / t(32x32); NaN if none */
    double modelled_setup_share;     /* MODELLED share of the work that is tile set-up */
    uint64_t rays, dma_puts, atomic_adds;
    double microcache_hit_rate;      /* NaN where the tracer has no micro-cache */
    cJSON *counters;                 /* every counter of the first timed render (owned) */
};

static const struct col tile_cols[] = {
    TABLE_COL("tile", COL_TEXT, struct tile_row, tile),
    TABLE_COL("tile_w", COL_UINT, struct tile_row, tile_w),
    TABLE_COL("tile_h", COL_UINT, struct tile_row, tile_h),
    TABLE_COL("pixels", COL_UINT, struct tile_row, pixels),
    TABLE_COL("family", COL_TEXT, struct tile_row, family),
    TABLE_COL("tiles", COL_UINT, struct tile_row, tiles),
    TABLE_COL("render_ms", COL_SAMPLES, struct tile_row, ms),
    TABLE_COL("ratio_to_32x32", COL_SAMPLES, struct tile_row, ratio),
    TABLE_COL("modelled_cell_ms", COL_NUM, struct tile_row, modelled_ms),
    TABLE_COL("modelled_ratio_to_32x32", COL_NUM, struct tile_row, modelled_ratio),
    TABLE_COL("modelled_setup_share", COL_NUM, struct tile_row, modelled_setup_share),
    TABLE_COL("cpu_util", COL_NUM, struct tile_row, cpu_util),
    TABLE_COL("other_load_cores", COL_SAMPLES, struct tile_row, load),
    TABLE_COL("rays", COL_UINT, struct tile_row, rays),
    TABLE_COL("dma_puts", COL_UINT, struct tile_row, dma_puts),
    TABLE_COL("atomic_adds", COL_UINT, struct tile_row, atomic_adds),
    TABLE_COL("microcache_hit_rate", COL_NUM, struct tile_row, microcache_hit_rate),
    TABLE_COL("counters", COL_JSON, struct tile_row, counters),
};
#define NCOLS (sizeof tile_cols / sizeof tile_cols[0])

/* A sweep: its settings, one timed point per shape that fits, and the
 * rows read from the points (judged: for judge_fig3; rows: for the files). */
struct sweep {
    const char *scene, *tracer;
    unsigned depth;
    uint32_t width, height;
    struct render_opts base; /* every option but the tile's size */
    unsigned n;
    struct shape shapes[MAX_SHAPES];
    char names[MAX_SHAPES][24];  /* "8x8" */
    char labels[MAX_SHAPES][32]; /* "tile 8x8", for progress lines */
    struct figures_point pts[MAX_SHAPES];
    struct fig3_row judged[MAX_SHAPES];
    struct tile_row rows[MAX_SHAPES];
    char skipped[256]; /* shapes wider or taller than the image */
};

/* ---- shapes and points ------------------------------------------------ */

static enum err_status parse_shapes(const char *list, struct shape *out, unsigned *n,
                                    struct err *e)
{
    char buf[512];
    if (strlen(list) >= sizeof buf || !*list)
        return err_set(e, ERR_USAGE, "--tiles: expected a list like 8x8,32x32,640x2, got '%s'",
                       list);
    strcpy(buf, list);
    *n = 0;
    for (char *save = NULL, *it = strtok_r(buf, ",", &save); it; it = strtok_r(NULL, ",", &save)) {
        char *end = NULL;
        unsigned long w = strtoul(it, &end, 10);
        if (end == it || (*end != 'x' && *end != 'X') || it[0] == '-')
            return err_set(e, ERR_USAGE, "--tiles: expected WxH, got '%s'", it);
        const char *hs = end + 1;
        unsigned long h = strtoul(hs, &end, 10);
        if (end == hs || *end || hs[0] == '-' || w == 0 || h == 0 || w > 16384 || h > 16384)
            return err_set(e, ERR_USAGE, "--tiles: expected WxH with sides 1..16384, got '%s'",
                           it);
        if (*n == MAX_SHAPES)
            return err_set(e, ERR_USAGE, "--tiles: at most %d shapes", MAX_SHAPES);
        out[(*n)++] = (struct shape){(uint32_t)w, (uint32_t)h};
    }
    return ERR_OK;
}

/* Keeps the shapes that fit the image; notes the others. */
static void sweep_shapes(struct sweep *sw, const struct shape *shapes, unsigned n)
{
    sw->n = 0;
    sw->skipped[0] = '\0';
    for (unsigned i = 0; i < n; i++) {
        if (shapes[i].w > sw->width || shapes[i].h > sw->height) {
            size_t k = strlen(sw->skipped);
            snprintf(sw->skipped + k, sizeof sw->skipped - k, "%s%ux%u", k ? ", " : "",
                     shapes[i].w, shapes[i].h);
            continue;
        }
        sw->shapes[sw->n] = shapes[i];
        snprintf(sw->names[sw->n], sizeof sw->names[0], "%ux%u", shapes[i].w, shapes[i].h);
        snprintf(sw->labels[sw->n], sizeof sw->labels[0], "tile %ux%u", shapes[i].w,
                 shapes[i].h);
        sw->n++;
    }
}

/* The index of shape s in the sweep, or -1. */
static int find_shape(const struct sweep *sw, struct shape s)
{
    for (unsigned i = 0; i < sw->n; i++)
        if (sw->shapes[i].w == s.w && sw->shapes[i].h == s.h)
            return (int)i;
    return -1;
}

/* Times every shape of sw over s in interleaved rounds (sw->base gives the
 * other options). */
static enum err_status sweep_time(struct figures_ctx *f, const struct run_setup *s,
                                  struct sweep *sw, struct err *e)
{
    memset(sw->pts, 0, sizeof sw->pts);
    for (unsigned i = 0; i < sw->n; i++) {
        struct figures_point *p = &sw->pts[i];
        p->label = sw->labels[i];
        p->setup = s;
        p->opts = sw->base;
        p->opts.width = sw->width;
        p->opts.height = sw->height;
        p->opts.tile_w = sw->shapes[i].w;
        p->opts.tile_h = sw->shapes[i].h;
    }
    figures_begin(f, figures_time_steps(f, sw->n));
    return figures_time(f, sw->pts, sw->n, e);
}

static void sweep_free(struct sweep *sw)
{
    for (unsigned i = 0; i < sw->n; i++) {
        samples_free(&sw->rows[i].ratio);
        cJSON_Delete(sw->rows[i].counters);
        sw->rows[i].counters = NULL;
        figures_point_free(&sw->pts[i]);
    }
}

static bool has_modelled(const struct sweep *sw)
{
    return sw->n && sw->pts[0].modelled_cell_ms >= 0;
}

/* ---- the modelled set-up of a tile ------------------------------------ */

/* Adds the pixel stores of ntiles tiles of w x h to c, as shade_tile_store
 * issues them: a put per tile row (per DMA_MAX_SIZE bytes of one), a wait
 * after every SHADE_STORE_BATCH puts and at the end; a wait exposes one put's
 * latency and overlaps the rest, and bytes beyond 16 a put are bandwidth. */
static void add_store(uint32_t w, uint32_t h, uint64_t ntiles, struct spe_counters *c)
{
    uint64_t row = (uint64_t)w * PIXEL_BYTES;
    uint64_t puts = (uint64_t)h * ((row + DMA_MAX_SIZE - 1) / DMA_MAX_SIZE);
    uint64_t waits = (puts + SHADE_STORE_BATCH - 1) / SHADE_STORE_BATCH;
    c->dma_exposed += ntiles * waits;
    c->dma_overlapped += ntiles * (puts - waits);
    c->dma_bulk_bytes += ntiles * ((uint64_t)h * row - 16 * puts);
}

/* The share of the modelled work of point p that is tile set-up: the tile
 * counter's fetch-and-adds (the render's atomic_adds: one a tile, one a
 * worker past the end) and the pixel stores, priced by cost_cycles like
 * the rest. The stores are counted from the tile grid (full tiles, the
 * ragged last column and row), as the render's put and wait counters mix
 * them with other DMA (the grid tracer's ray spills). The share is of the
 * total modelled cycles, which charge the fetch-and-adds; the modelled
 * time (a schedule of per-tile cycles) does not see them, as frame.c's
 * per-tile counts start after the fetch. NaN for host tracers. */
static double setup_share(const struct figures_point *p)
{
    const struct render_opts *o = &p->opts;
    if (p->modelled_cell_ms < 0 || !o->tile_w || !o->tile_h)
        return (double)NAN;
    struct spe_counters c;
    memset(&c, 0, sizeof c);
    c.atomic_adds = p->ctr.atomic_adds;
    uint64_t across = o->width / o->tile_w, down = o->height / o->tile_h;
    uint32_t last_w = o->width % o->tile_w, last_h = o->height % o->tile_h;
    add_store(o->tile_w, o->tile_h, across * down, &c);
    add_store(last_w, o->tile_h, last_w ? down : 0, &c);
    add_store(o->tile_w, last_h, last_h ? across : 0, &c);
    add_store(last_w, last_h, last_w && last_h ? 1 : 0, &c);
    double total = cost_cycles(cost_paper(), &p->ctr, NULL);
    return total > 0 ? cost_cycles(cost_paper(), &c, NULL) / total : (double)NAN;
}

/* ---- rows ------------------------------------------------------------- */

/* Reads the points into the rows judge_fig3 reads (the samples stay the
 * points'). */
static void judged_rows_fill(struct sweep *sw)
{
    for (unsigned i = 0; i < sw->n; i++) {
        const struct figures_point *p = &sw->pts[i];
        sw->judged[i] = (struct fig3_row){
            .w = sw->shapes[i].w,
            .h = sw->shapes[i].h,
            .ms = p->ms,
            .modelled_ms = p->modelled_cell_ms,
            .tiles = p->ntiles,
            .rays = p->ctr.rays,
            .dma_puts = p->ctr.dma_puts,
            .modelled_setup_share = setup_share(p),
            .point = (int)i,
        };
    }
}

/* Fig. 3's judge for figures_decide: the rules of judge_fig3 on the points
 * as they are now. */
static unsigned fig3_judge(void *arg, struct report_claim *c)
{
    struct sweep *sw = arg;
    judged_rows_fill(sw);
    return judge_fig3(sw->judged, sw->n, c);
}

/* t(x) / t(ref) a round, over the rounds both have, as the judge pairs
 * them: round k of every point a claim reads was timed in the same
 * interleaved round (figures_decide adds rounds to them together). */
static enum err_status ratio_samples(const struct samples *ref, const struct samples *x,
                                     struct samples *out, struct err *e)
{
    memset(out, 0, sizeof *out);
    return samples_ratio(out, x, ref, 1.0, 0.0) ? ERR_OK : err_set(e, ERR_NOMEM, "out of memory");
}

static double positive_or_nan(double x) { return x > 0 ? x : (double)NAN; }

static double hit_rate(const struct spe_counters *c)
{
    return c->microcache_lookups ? (double)c->microcache_hits / (double)c->microcache_lookups
                                 : (double)NAN;
}

/* Reads the points into the rows of the CSV and JSON. */
static enum err_status tile_rows_fill(struct sweep *sw, struct err *e)
{
    int ref = find_shape(sw, reference);
    double ref_modelled = ref >= 0 ? positive_or_nan(sw->pts[ref].modelled_cell_ms) : (double)NAN;
    for (unsigned i = 0; i < sw->n; i++) {
        const struct figures_point *p = &sw->pts[i];
        struct tile_row *r = &sw->rows[i];
        *r = (struct tile_row){
            .tile = sw->names[i],
            .family = family(sw->shapes[i]),
            .tile_w = sw->shapes[i].w,
            .tile_h = sw->shapes[i].h,
            .pixels = (uint64_t)sw->shapes[i].w * sw->shapes[i].h,
            .tiles = p->ntiles,
            .ms = p->ms,
            .load = p->load,
            .cpu_util = p->cpu_util,
            .modelled_ms = positive_or_nan(p->modelled_cell_ms),
            .modelled_ratio = positive_or_nan(p->modelled_cell_ms) / ref_modelled,
            .modelled_setup_share = setup_share(p),
            .rays = p->ctr.rays,
            .dma_puts = p->ctr.dma_puts,
            .atomic_adds = p->ctr.atomic_adds,
            .microcache_hit_rate = hit_rate(&p->ctr),
            .counters = run_counters_json(&p->ctr, sw->depth),
        };
        if (!r->counters)
            return err_set(e, ERR_NOMEM, "out of memory");
        if (ref >= 0) {
            enum err_status st = ratio_samples(&sw->pts[ref].ms, &p->ms, &r->ratio, e);
            if (st != ERR_OK)
                return st;
        }
    }
    return ERR_OK;
}

static struct table tile_table(const struct sweep *sw)
{
    return (struct table){tile_cols, NCOLS, sw->rows, sizeof sw->rows[0], sw->n};
}

/* ---- emit ------------------------------------------------------------- */

/* The sweep's JSON object without its rows (figures_json stamps the run's
 * options and provenance). */
static cJSON *sweep_head(const struct figures_ctx *f, const struct sweep *sw, const char *fig)
{
    cJSON *j = figures_json(f, fig, "render time over tile size and shape (paper Fig. 3)");
    if (!j)
        return NULL;
    cJSON_AddStringToObject(j, "scene", sw->scene);
    cJSON_AddStringToObject(j, "tracer", sw->tracer);
    cJSON_AddStringToObject(j, "label", figures_label(sw->tracer));
    cJSON_AddNumberToObject(j, "width", sw->width);
    cJSON_AddNumberToObject(j, "height", sw->height);
    cJSON_AddNumberToObject(j, "depth", sw->depth);
    cJSON_AddStringToObject(j, "skipped_shapes", sw->skipped);
    cJSON_AddStringToObject(j, "ratios",
                            "ratio_to_32x32: t(tile) / t(32x32) of the same round, one a round; "
                            "modelled_ratio_to_32x32: of the modelled Cell times");
    cJSON_AddNumberToObject(j, "modelled_spes", f->spes);
    return j;
}

/* The y range of the ratio panel: every interval and modelled ratio, and
 * the claims' margin around 1, so the few-percent differences fill it. */
static void ratio_range(const struct sweep *sw, double *lo, double *hi)
{
    *lo = 1 / (1 + JUDGE_MARGIN);
    *hi = 1 + JUDGE_MARGIN;
    for (unsigned i = 0; i < sw->n; i++) {
        const struct tile_row *r = &sw->rows[i];
        struct estimate est = paired_estimate(r->ratio.v, r->ratio.n);
        double x[3] = {est.lo, est.hi, r->modelled_ratio};
        for (int k = 0; k < 3; k++)
            if (isfinite(x[k])) {
                *lo = fmin(*lo, x[k]);
                *hi = fmax(*hi, x[k]);
            }
    }
    double range = *hi - *lo;
    *lo -= 0.06 * range;
    *hi += 0.35 * range; /* room for the key */
}

/* One series a family present in the sweep: squares blue, 1280-pixel
 * blocks red (the paper's colours), other shapes grey. */
static const struct {
    const char *family, *title, *colour;
} families[] = {
    {"square", "squares", "#1f77b4"},
    {"1280-pixel block", "1280-pixel blocks", "#d62728"},
    {"other", "other shapes", "#7f7f7f"},
};
#define NFAMILIES (sizeof families / sizeof families[0])

static bool has_family(const struct sweep *sw, const char *fam)
{
    for (unsigned i = 0; i < sw->n; i++)
        if (strcmp(family(sw->shapes[i]), fam) == 0)
            return true;
    return false;
}

/* A plot command: one series a family present, x its row, y and the rest
 * from `using` (which picks the family's rows: "column(..) : NaN):..."),
 * drawn with style in the family's colour (titles get suffix), then the
 * extra series (which start with ", "). */
static void plot_families(struct figures_text *gp, const struct sweep *sw, const char *using,
                          const char *style, const char *suffix, const char *extra)
{
    const char *sep = "plot datafile";
    for (size_t k = 0; k < NFAMILIES; k++) {
        if (!has_family(sw, families[k].family))
            continue;
        figures_cat(gp, "%s using ($0):(strcol('family') eq '%s' ? %s with %s lc rgb '%s' "
                        "title '%s%s'",
                    sep, families[k].family, using, style, families[k].colour,
                    families[k].title, suffix);
        sep = ", ''";
    }
    figures_cat(gp, "%s\n", extra);
}

/* The panel the verdicts turn on: t(tile) / t(32x32) a round, its median
 * and interval, beside the modelled ratio; the grey band is the claims'
 * margin. */
static void plot_ratio_panel(struct figures_text *gp, const struct figures_ctx *f,
                             const struct sweep *sw, bool modelled)
{
    double lo, hi;
    ratio_range(sw, &lo, &hi);
    figures_cat(gp,
                "set title 't(tile) / t(32x32) a round: measured median and %.0f %% interval "
                "(%u workers)%s'\n"
                "set ylabel 'time / time of 32x32'\nset yrange [%.4f:%.4f]\n"
                "set object 1 rect from graph 0, first %.5f to graph 1, first %.5f "
                "fc rgb '#e4e4e4' fs solid 1.0 noborder behind\n"
                "set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead dt 2 "
                "lc rgb '#555555'\n",
                100 * PAIRED_LEVEL, f->workers, modelled ? "; modelled Cell" : "", lo, hi,
                1 / (1 + JUDGE_MARGIN), 1 + JUDGE_MARGIN);
    char extra[384];
    int k = snprintf(extra, sizeof extra,
                     ", NaN with boxes fs solid 1.0 noborder lc rgb '#e4e4e4' "
                     "title 'within %.0f %% (claim margin)'",
                     100 * JUDGE_MARGIN);
    if (modelled && k > 0 && (size_t)k < sizeof extra)
        snprintf(extra + k, sizeof extra - (size_t)k,
                 ", '' using ($0+0.15):'modelled_ratio_to_32x32' with points pt 13 ps 1.5 "
                 "lc rgb '#222222' title 'modelled Cell, %u SPEs'",
                 f->spes);
    plot_families(gp, sw,
                  "column('ratio_to_32x32_median') : NaN):'ratio_to_32x32_lo':"
                  "'ratio_to_32x32_hi':xtic(strcol('tile'))",
                  "yerrorbars pt 7 ps 1.2 lw 1.5", ", measured", extra);
    figures_cat(gp, "unset object 1\nunset arrow 1\n");
}

/* The render times themselves, as the paper's bars: measured medians with
 * their intervals, the modelled Cell time as points. */
static void plot_time_panel(struct figures_text *gp, const struct figures_ctx *f,
                            const struct sweep *sw, bool modelled)
{
    figures_cat(gp,
                "set title 'render time (ms): measured median, bars its %.0f %% interval%s'\n"
                "set ylabel 'render time (ms)'\nset yrange [0:*]\n"
                "set style fill solid 0.75 border -1\nset boxwidth 0.6\n",
                100 * PAIRED_LEVEL, modelled ? "; modelled Cell time as points" : "");
    char extra[384];
    int k = snprintf(extra, sizeof extra,
                     ", '' using ($0):'render_ms_median':'render_ms_lo':'render_ms_hi' with "
                     "yerrorbars pt 0 lw 1.5 lc rgb '#000000' notitle");
    if (modelled && k > 0 && (size_t)k < sizeof extra)
        snprintf(extra + k, sizeof extra - (size_t)k,
                 ", '' using ($0):'modelled_cell_ms' with points pt 13 ps 1.5 "
                 "lc rgb '#222222' title 'modelled Cell, %u SPEs'",
                 f->spes);
    plot_families(gp, sw, "column('render_ms_median') : NaN):xtic(strcol('tile'))", "boxes",
                  ", measured", extra);
}

/* STEM.gp, .png and .svg in f->dir from STEM.csv: the ratio panel on top
 * (where the sweep has 32x32), the times below. */
static enum err_status sweep_plot(const struct figures_ctx *f, const struct sweep *sw,
                                  const char *stem, const char *title, struct err *e)
{
    struct figures_text gp = {0};
    bool modelled = has_modelled(sw), ratios = find_shape(sw, reference) >= 0;
    figures_cat(&gp, FIGURES_GP_CSV);
    figures_cat(&gp,
                "set multiplot title '%s: %s, %s, %ux%u, depth %u'\n"
                "set grid ytics\nset key top left horizontal maxrows 2\nset xrange [-0.6:%u.6]\n"
                "set xtics rotate by -30 nomirror\nset lmargin 10\nset rmargin 3\n",
                title, sw->scene, figures_label(sw->tracer), sw->width, sw->height, sw->depth,
                sw->n ? sw->n - 1 : 0);
    if (ratios) {
        figures_cat(&gp, "set origin 0,0.44\nset size 1,0.51\n");
        plot_ratio_panel(&gp, f, sw, modelled);
        figures_cat(&gp, "set origin 0,0\nset size 1,0.44\nset offsets 0,0,graph 0.3,0\n");
    } else {
        figures_cat(&gp, "set origin 0,0\nset size 1,0.95\nset offsets 0,0,graph 0.2,0\n");
    }
    figures_cat(&gp, "set xlabel 'tile width x height (pixels)'\n");
    plot_time_panel(&gp, f, sw, modelled);
    figures_cat(&gp, "unset multiplot\n");
    char csv[300];
    snprintf(csv, sizeof csv, "%s.csv", stem);
    enum err_status st = gp.failed ? err_set(e, ERR_NOMEM, "out of memory")
                                   : results_plot(f->dir, stem, csv, figures_str(&gp), e);
    figures_text_free(&gp);
    return st;
}

/* Writes STEM.csv, STEM.json (the rows through tile_cols) and the plot
 * into f->dir. */
static enum err_status sweep_write(const struct figures_ctx *f, const struct sweep *sw,
                                   const char *stem, const char *fig, const char *title,
                                   struct err *e)
{
    cJSON *head = sweep_head(f, sw, fig);
    if (!head)
        return err_set(e, ERR_NOMEM, "out of memory");
    struct table t = tile_table(sw);
    enum err_status st = figures_emit(f, stem, &t, head, e);
    return st == ERR_OK ? sweep_plot(f, sw, stem, title, e) : st;
}

/* ---- rtbench tiles ---------------------------------------------------- */

/* "median [lo, hi]" of s with digits decimals, or "-" without samples. */
static void format_estimate(char *out, size_t size, const struct samples *s, int digits)
{
    struct estimate est = paired_estimate(s->v, s->n);
    if (s->n)
        snprintf(out, size, "%.*f [%.*f, %.*f]", digits, est.median, digits, est.lo, digits,
                 est.hi);
    else
        snprintf(out, size, "-");
}

static void sweep_print(const struct figures_ctx *f, const struct sweep *sw, FILE *out)
{
    fprintf(out, "%s with %s (%s): %ux%u, depth %u, %u workers, warm-up %u, %u rounds\n",
            sw->scene, sw->tracer, figures_label(sw->tracer), sw->width, sw->height, sw->depth,
            f->workers, f->warmup, f->rounds);
    fprintf(out, "  %-10s %-17s %7s %28s %28s %12s\n", "tile", "family", "tiles",
            "median ms [95 % interval]", "t/t(32x32) [95 % interval]", "modelled ms");
    for (unsigned i = 0; i < sw->n; i++) {
        const struct tile_row *r = &sw->rows[i];
        char ms[64], ratio[64], mod[32] = "n/a";
        format_estimate(ms, sizeof ms, &r->ms, 1);
        format_estimate(ratio, sizeof ratio, &r->ratio, 3);
        if (isfinite(r->modelled_ms))
            snprintf(mod, sizeof mod, "%.1f", r->modelled_ms);
        fprintf(out, "  %-10s %-17s %7llu %28s %28s %12s\n", r->tile, r->family,
                (unsigned long long)r->tiles, ms, ratio, mod);
    }
    if (sw->skipped[0])
        fprintf(out, "  skipped (larger than the image): %s\n", sw->skipped);
    if (has_modelled(sw))
        fprintf(out, "  modelled: Cell time from the cost model on %u SPEs (not measured)\n",
                f->spes);
}

/* The sweep of the command line: its scene, tracer, options and shapes. */
static enum err_status tiles_sweep_init(struct sweep *sw, const struct cli *c,
                                        const struct figures_ctx *f, struct err *e)
{
    struct shape shapes[MAX_SHAPES];
    unsigned n = NPAPER;
    memcpy(shapes, paper_shapes, sizeof paper_shapes);
    enum err_status st = c->tiles ? parse_shapes(c->tiles, shapes, &n, e) : ERR_OK;
    if (st != ERR_OK)
        return st;
    sw->scene = c->scene;
    sw->tracer = c->tracer;
    sw->depth = c->render.shade.max_depth;
    sw->width = f->width;
    sw->height = f->height;
    sw->base = c->render; /* --offset, --min-weight, --disable, --dma, --workers ... */
    sw->base.spe.workers = f->workers;
    sweep_shapes(sw, shapes, n);
    if (sw->n == 0)
        return err_set(e, ERR_USAGE, "--tiles: no shape fits a %ux%u image (skipped %s)",
                       sw->width, sw->height, sw->skipped);
    return ERR_OK;
}

/* With --out DIR: DIR/tiles_SCENE_TRACER.csv, .json, .png, .svg. */
static enum err_status tiles_write(struct figures_ctx *f, const struct sweep *sw,
                                   const struct cli *c, struct err *e)
{
    char stem[256];
    snprintf(stem, sizeof stem, "tiles_%s_%s", sw->scene, sw->tracer);
    for (char *p = stem; *p; p++)
        if (*p == '/' || *p == ':' || *p == ',' || *p == '=' || *p == ' ')
            *p = '_';
    f->dir = c->out; /* figures_emit and the plot write into f->dir */
    enum err_status st = results_mkdir(c->out, e);
    if (st == ERR_OK)
        st = sweep_write(f, sw, stem, "tiles", "Tile sweep", e);
    if (st == ERR_OK && !c->json)
        printf("wrote %s/%s.csv, .json, .png, .svg\n", c->out, stem);
    return st;
}

/* With --json: the sweep's object, its rows as "tiles". */
static enum err_status tiles_print_json(const struct figures_ctx *f, const struct sweep *sw,
                                        struct err *e)
{
    cJSON *j = sweep_head(f, sw, "tiles");
    struct table t = tile_table(sw);
    if (!j || !cJSON_AddItemToObject(j, "tiles", table_json(&t))) {
        cJSON_Delete(j);
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    run_print_json(j, stdout);
    cJSON_Delete(j);
    return ERR_OK;
}

enum err_status cmd_tiles(const struct cli *c, struct err *e)
{
    struct figures_ctx f;
    figures_ctx_init(&f, c);
    f.prog.fig = "tiles";
    f.prog.fig_t0_ms = run_now_ms();
    struct sweep *sw = calloc(1, sizeof *sw);
    if (!sw)
        return err_set(e, ERR_NOMEM, "out of memory");
    struct run_setup s;
    memset(&s, 0, sizeof s);
    enum err_status st = tiles_sweep_init(sw, c, &f, e);
    if (st == ERR_OK)
        st = run_setup(c->scene, &c->load, c->tracer, &c->desc, &s, e);
    if (st == ERR_OK) {
        sw->scene = s.scene->name;
        st = sweep_time(&f, &s, sw, e);
    }
    if (st == ERR_OK)
        st = tile_rows_fill(sw, e);
    if (st == ERR_OK && c->out)
        st = tiles_write(&f, sw, c, e);
    if (st == ERR_OK) {
        if (c->json)
            st = tiles_print_json(&f, sw, e);
        else
            sweep_print(&f, sw, stdout);
    }
    sweep_free(sw);
    run_teardown(&s);
    free(sw);
    return st;
}

/* ---- Fig. 3: the report ----------------------------------------------- */

/* The claims of judge_fig3, in its order: measured, then modelled, each
 * on 8x8, on 640x2 among the blocks, on 1280x1. */
enum { C_SMALL, C_BLOCKS, C_LINES, C_MODELLED_SMALL, C_MODELLED_BLOCKS, C_MODELLED_LINES,
       FIG3_CLAIMS };

static double row_setup_share(const struct sweep *sw, struct shape s)
{
    int i = find_shape(sw, s);
    return i >= 0 ? sw->rows[i].modelled_setup_share : (double)NAN;
}

/* Why the small tiles came out as they did. */
static void why_small(const struct sweep *sw, const struct report_claim *c,
                      struct figures_text *why)
{
    double share = 100 * row_setup_share(sw, (struct shape){8, 8});
    if (c[C_SMALL].verdict == REPORT_HOLDS)
        figures_cat(why, "Small tiles pay their per-tile set-up (the tile counter, the "
                         "pixel store) on this CPU too. ");
    else if (c[C_MODELLED_SMALL].verdict == REPORT_HOLDS)
        figures_cat(why, "On this CPU the tile counter is one atomic add on a cached line, "
                         "so small tiles cost little; the cost model, which charges each "
                         "tile's fetch-and-add and pixel-store DMAs at Cell prices (%.1f %% of "
                         "its 8x8 work), does show the overhead. ",
                    share);
    else if (c[C_SMALL].verdict == REPORT_NOISE)
        figures_cat(why, "On this CPU 8x8 and 32x32 differ by less than the rounds could "
                         "resolve; the cost model puts the tiles' set-up at %.1f %% of the "
                         "8x8 work. ",
                    share);
    else
        figures_cat(why, "Neither this CPU nor the cost model shows a per-tile overhead "
                         "that matters at 8x8: the modelled set-up (fetch-and-add and pixel "
                         "store) is %.1f %% of the 8x8 work, small against tracing its "
                         "rays. ",
                    share);
}

/* Why the modelled 640x2 holds where it does: how far apart the modelled
 * blocks are. */
static void why_blocks(const struct sweep *sw, const struct report_claim *c,
                       struct figures_text *why)
{
    double lo = (double)INFINITY, hi = -(double)INFINITY;
    for (unsigned i = 0; i < sw->n; i++)
        if (sw->shapes[i].w * sw->shapes[i].h == 1280 && isfinite(sw->rows[i].modelled_ms)) {
            lo = fmin(lo, sw->rows[i].modelled_ms);
            hi = fmax(hi, sw->rows[i].modelled_ms);
        }
    if (c[C_MODELLED_BLOCKS].verdict == REPORT_HOLDS && lo > 0 && hi < lo * (1 + JUDGE_MARGIN))
        figures_cat(why, "The modelled times of the 1280-pixel blocks lie within %.1f %% of "
                         "each other: every block has the same pixels and tile count, so the "
                         "model's 'holds' for 640x2 only says no block is faster. ",
                    100 * (hi / lo - 1));
}

/* What the micro-cache says about coherence of single lines. */
static void why_lines(const struct sweep *sw, struct figures_text *why)
{
    int i2 = find_shape(sw, (struct shape){640, 2}), i1 = find_shape(sw, (struct shape){1280, 1});
    if (i2 < 0 || i1 < 0 || !isfinite(sw->rows[i2].microcache_hit_rate) ||
        !isfinite(sw->rows[i1].microcache_hit_rate))
        return;
    double m2 = sw->rows[i2].microcache_hit_rate, m1 = sw->rows[i1].microcache_hit_rate;
    figures_cat(why,
                "The grid tracer takes primary rays in 4x2 blocks (rows of 8 in "
                "one-pixel-high tiles); its micro-cache hit rate is %.1f %% for 640x2 and "
                "%.1f %% for 1280x1, %s",
                100 * m2, 100 * m1,
                m1 < m2 ? "so a single line does share fewer cells, as the paper says."
                        : "so here a single line shares as many cells.");
}

/* The rows as a table: times and ratios with their intervals. */
static void fig3_rows_table(struct report_section *r, const struct sweep *sw)
{
    fprintf(r->f, "| tile | family | measured ms [%.0f %% interval] | t / t(32x32) [interval] | "
                  "rounds | modelled Cell ms | modelled t / t(32x32) | modelled set-up share | "
                  "tiles |\n|---|---|---|---|---|---|---|---|---|\n",
            100 * PAIRED_LEVEL);
    for (unsigned i = 0; i < sw->n; i++) {
        const struct tile_row *row = &sw->rows[i];
        char ms[64], ratio[64];
        format_estimate(ms, sizeof ms, &row->ms, 1);
        format_estimate(ratio, sizeof ratio, &row->ratio, 3);
        fprintf(r->f, "| %s | %s | %s | %s | %u | %.1f | %.4f | %.2f %% | %llu |\n", row->tile,
                row->family, ms, ratio, row->ms.n, row->modelled_ms, row->modelled_ratio,
                100 * row->modelled_setup_share, (unsigned long long)row->tiles);
    }
    fputs("\n", r->f);
}

/* The section's text before its tables. */
static void fig3_intro(struct report_section *r, const struct sweep *sw)
{
    report_quote(r, "§3.9",
                 "By rendering small tiles of only 8*8 pixels the overhead for "
                 "synchronization limits the rendering speed. [...] a performance increase "
                 "for square tiles up to 32*32 pixels. [...] tiles of a size of 640*2 "
                 "pixels [...] the best trade-of of a good memory access and a high "
                 "coherency [...] Rendering single lines [...] lowering the speed.");
    fprintf(r->f,
            "Scene: **%s** with the **%s** (the paper's tracer). The paper does not name "
            "Fig. 3's scene; eye is the closest: Fig. 2 beside it is eye, and eye's rays "
            "are coherent, which is what the paper's reading of the shapes (8 neighbouring "
            "rays sharing cells, §3.5) is about. The shapes are timed in the same rounds, "
            "so each round gives one ratio t(tile) / t(32x32); the claims decide on those "
            "ratios' medians and intervals.%s%s\n\n",
            sw->scene, figures_label(sw->tracer),
            sw->skipped[0] ? " Shapes wider than the image were skipped: " : "", sw->skipped);
    report_image(r, "fig3_tiles.png", "Fig. 3");
}

static enum err_status fig3_report(const struct figures_ctx *f, const struct sweep *sw,
                                   const struct report_claim *c, unsigned nclaims,
                                   struct err *e)
{
    char extra[256], run_line[640];
    snprintf(extra, sizeof extra, "scene %s, %s, depth %u, %ux%u pixels", sw->scene,
             figures_label(sw->tracer), sw->depth, sw->width, sw->height);
    figures_run_line(f, extra, run_line, sizeof run_line);
    struct report_section r;
    enum err_status st = report_begin(&r, f->dir, "fig3",
                                      "Fig. 3: render time over tile size and shape", run_line, e);
    if (st != ERR_OK)
        return st;
    fig3_intro(&r, sw);
    fig3_rows_table(&r, sw);
    struct figures_text why = {0};
    if (nclaims >= FIG3_CLAIMS) {
        why_small(sw, c, &why);
        why_blocks(sw, c, &why);
        why_lines(sw, &why);
    }
    report_claims(&r, c, nclaims, figures_str(&why));
    bool failed = why.failed;
    figures_text_free(&why);
    static const char *const files[] = {"fig3_tiles.csv", "fig3_tiles.json", "fig3_tiles.png",
                                        "fig3_tiles.svg"};
    report_files(&r, files, 4);
    fprintf(r.f, "Run the sweep alone for any scene and tracer: `rtbench tiles --scene S "
                 "--tracer T --depth D --out DIR` (and `--tiles 8x8,640x2,...`).\n\n");
    if (failed) {
        report_abandon(&r);
        return err_set(e, ERR_NOMEM, "out of memory");
    }
    return report_end(&r, e);
}

/* ---- Fig. 3 ----------------------------------------------------------- */

/* The paper's sweep: eye with the uniform grid at depth 9 (at 640x512 with
 * --quick, so 640x2 fits, unless the size was given). */
static void fig3_sweep_init(struct sweep *sw, const struct figures_ctx *f)
{
    sw->scene = FIG3_SCENE;
    sw->tracer = FIG3_TRACER;
    sw->depth = FIG3_DEPTH;
    bool own_size = f->cli->render.width || f->cli->render.height;
    sw->width = f->quick && !own_size ? FIG3_QUICK_W : f->width;
    sw->height = f->quick && !own_size ? FIG3_QUICK_H : f->height;
    sw->base = figures_opts(f, FIG3_DEPTH);
    sweep_shapes(sw, paper_shapes, NPAPER);
}

/* Fig. 3. The paper does not say which scene it used; eye is the closest:
 * Fig. 2 beside it is the eye scene, and eye's rays are coherent (primary
 * and bundled secondary rays), which is what the paper's explanation of the
 * shapes (8 neighbouring rays sharing cells) is about. Depth 9 as Fig. 6. */
enum err_status figures_fig3(struct figures_ctx *f, struct err *e)
{
    struct sweep *sw = calloc(1, sizeof *sw);
    if (!sw)
        return err_set(e, ERR_NOMEM, "out of memory");
    fig3_sweep_init(sw, f);
    struct report_claim claims[JUDGE_MAX_CLAIMS];
    unsigned nclaims = 0;
    struct run_setup s;
    enum err_status st = run_setup(FIG3_SCENE, NULL, FIG3_TRACER, &f->cli->desc, &s, e);
    if (st == ERR_OK)
        st = sweep_time(f, &s, sw, e);
    if (st == ERR_OK)
        st = figures_decide(f, sw->pts, sw->n, fig3_judge, sw, claims, &nclaims, e);
    if (st == ERR_OK)
        st = tile_rows_fill(sw, e);
    if (st == ERR_OK)
        st = sweep_write(f, sw, "fig3_tiles", "fig3", "Fig. 3", e);
    if (st == ERR_OK)
        st = fig3_report(f, sw, claims, nclaims, e);
    sweep_free(sw);
    run_teardown(&s);
    free(sw);
    return st;
}
