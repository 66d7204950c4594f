/* The tile size and shape sweep (paper §3.9, Fig. 3): render time of one
 * scene and tracer over square tiles 8x8 ... 32x32 and over blocks of 1280
 * pixels from 40x32 to 1280x1, the local store's limit for the grid
 * tracer's pixel tile. Shapes are measured in one run, interleaved, as
 * medians with min-max, beside the modelled Cell time of the same render.
 *
 * `rtbench tiles` runs the sweep alone for any scene and tracer (and any
 * --tiles list), prints it, and with --out DIR writes tiles_SCENE_TRACER
 * .csv/.json/.png/.svg there, so tile sizes can be regression-benchmarked;
 * `rtbench figures --only fig3` runs the paper's sweep into results/ with
 * its report section. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/figures.h"
#include "harness/results.h"
#include "scenes/scene.h"

#define MAX_SHAPES 64

/* Fig. 3 renders the eye scene with the uniform grid (see figures_fig3). */
#define FIG3_SCENE "eye"
#define FIG3_TRACER "grid"
#define FIG3_DEPTH 9
/* --quick renders Fig. 3 at this size, so blocks up to 640x2 fit across. */
#define FIG3_QUICK_W 640
#define FIG3_QUICK_H 512

/* A time counts as clearly above another when it exceeds it by this share. */
#define TILES_MARGIN 0.03

struct shape {
    uint32_t w, h;
};

/* Fig. 3's shapes: the blue bars (squares), then the red (1280 pixels). */
static const struct shape paper_shapes[] = {
    {8, 8},    {16, 16},  {24, 24}, {32, 32}, {40, 32},
    {80, 16},  {160, 8},  {320, 4}, {640, 2}, {1280, 1},
};
#define NPAPER (sizeof paper_shapes / sizeof paper_shapes[0])

static const char *family(struct shape s)
{
    return s.w == s.h ? "square" : s.w * s.h == 1280 ? "1280-pixel block" : "other";
}

/* A sweep: its settings and one timed point per shape that fits. */
struct sweep {
    const char *scene, *tracer;
    unsigned depth;
    uint32_t width, height;
    struct render_opts base; /* every option but the tile's size */
    unsigned n;
    struct shape shapes[MAX_SHAPES];
    char labels[MAX_SHAPES][24];
    struct figures_point pts[MAX_SHAPES];
    char skipped[256]; /* shapes wider or taller than the image */
};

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
        snprintf(sw->labels[sw->n], sizeof sw->labels[0], "tile %ux%u", shapes[i].w,
                 shapes[i].h);
        sw->n++;
    }
}

/* Times every shape of sw over s, interleaved (sw->base gives the other options). */
static enum err_status sweep_run(struct figures_ctx *f, const struct run_setup *s,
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
    figures_begin(f, sw->n * (f->warmup + f->repeats));
    return figures_time(f, sw->pts, sw->n, f->repeats, e);
}

static void sweep_free(struct sweep *sw)
{
    for (unsigned i = 0; i < sw->n; i++)
        figures_point_free(&sw->pts[i]);
}

static double microcache_rate(const struct spe_counters *c)
{
    return c->microcache_lookups ? (double)c->microcache_hits / (double)c->microcache_lookups
                                 : -1.0;
}

static cJSON *sweep_json(const struct figures_ctx *f, const struct sweep *sw, const char *fig)
{
    cJSON *j = figures_json(f, fig, "render time over tile size and shape (paper Fig. 3)");
    cJSON_AddStringToObject(j, "scene", sw->scene);
    cJSON_AddStringToObject(j, "tracer", sw->tracer);
    cJSON_AddStringToObject(j, "label", figures_label(sw->tracer));
    cJSON_AddNumberToObject(j, "width", sw->width);
    cJSON_AddNumberToObject(j, "height", sw->height);
    cJSON_AddNumberToObject(j, "depth", sw->depth);
    cJSON_AddStringToObject(j, "skipped_shapes", sw->skipped);
    cJSON *a = cJSON_AddArrayToObject(j, "tiles");
    for (unsigned i = 0; i < sw->n; i++) {
        const struct figures_point *p = &sw->pts[i];
        cJSON *o = cJSON_CreateObject();
        char name[32];
        snprintf(name, sizeof name, "%ux%u", sw->shapes[i].w, sw->shapes[i].h);
        cJSON_AddStringToObject(o, "tile", name);
        cJSON_AddNumberToObject(o, "tile_w", sw->shapes[i].w);
        cJSON_AddNumberToObject(o, "tile_h", sw->shapes[i].h);
        cJSON_AddStringToObject(o, "family", family(sw->shapes[i]));
        cJSON_AddNumberToObject(o, "tiles", p->ntiles);
        cJSON_AddItemToObject(o, "render_ms", stats_json(&p->render));
        results_json_number_or_null(o, "modelled_cell_ms", p->modelled_cell_ms);
        cJSON_AddNumberToObject(o, "atomic_adds", (double)p->ctr.atomic_adds);
        cJSON_AddNumberToObject(o, "microcache_lookups", (double)p->ctr.microcache_lookups);
        cJSON_AddNumberToObject(o, "microcache_hits", (double)p->ctr.microcache_hits);
        cJSON_AddNumberToObject(o, "rays", (double)p->ctr.rays);
        cJSON_AddItemToArray(a, o);
    }
    cJSON_AddNumberToObject(j, "modelled_spes", f->spes);
    return j;
}

static bool has_modelled(const struct sweep *sw)
{
    return sw->n && sw->pts[0].modelled_cell_ms >= 0;
}

/* Writes stem.csv, stem.json and the plot stem.png/.svg into dir. */
static enum err_status sweep_write(const struct figures_ctx *f, const struct sweep *sw,
                                   const char *dir, const char *stem, const char *fig,
                                   struct err *e)
{
    char name[300];
    snprintf(name, sizeof name, "%s.csv", stem);
    struct results_file csv;
    enum err_status st = results_csv_open(
        &csv, dir, name,
        "tile,tile_w,tile_h,pixels,family,tiles,render_ms,render_ms_q1,render_ms_q3,"
        "render_ms_min,render_ms_max,repeats,modelled_cell_ms,modelled_spes,atomic_adds,"
        "microcache_hit_rate,rays",
        e);
    if (st != ERR_OK)
        return st;
    for (unsigned i = 0; i < sw->n; i++) {
        const struct figures_point *p = &sw->pts[i];
        const struct stats *r = &p->render;
        fprintf(csv.f, "%ux%u,%u,%u,%u,%s,%u,%.3f,%.3f,%.3f,%.3f,%.3f,%u,", sw->shapes[i].w,
                sw->shapes[i].h, sw->shapes[i].w, sw->shapes[i].h,
                sw->shapes[i].w * sw->shapes[i].h, family(sw->shapes[i]), p->ntiles, r->median,
                r->q1, r->q3, r->min, r->max, r->n);
        if (p->modelled_cell_ms >= 0)
            fprintf(csv.f, "%.3f", p->modelled_cell_ms);
        double mc = microcache_rate(&p->ctr);
        fprintf(csv.f, ",%u,%llu,", f->spes, (unsigned long long)p->ctr.atomic_adds);
        if (mc >= 0)
            fprintf(csv.f, "%.4f", mc);
        fprintf(csv.f, ",%llu\n", (unsigned long long)p->ctr.rays);
    }
    st = results_close(&csv, e);
    cJSON *j = sweep_json(f, sw, fig);
    snprintf(name, sizeof name, "%s.json", stem);
    if (st == ERR_OK)
        st = results_json_write(dir, name, j, e);
    cJSON_Delete(j);
    if (st != ERR_OK)
        return st;
    struct figures_text gp = {0};
    bool modelled = has_modelled(sw);
    figures_cat(&gp, FIGURES_GP_CSV);
    if (modelled)
        figures_cat(&gp, "set multiplot layout 2,1 title 'Fig. 3: %s, %s, %ux%u, depth %u'\n",
                    sw->scene, figures_label(sw->tracer), sw->width, sw->height, sw->depth);
    else
        figures_cat(&gp, "set multiplot layout 1,1 title 'Fig. 3: %s, %s, %ux%u, depth %u'\n",
                    sw->scene, figures_label(sw->tracer), sw->width, sw->height, sw->depth);
    figures_cat(&gp,
                "set style fill solid 0.8 border -1\nset boxwidth 0.7\nset grid ytics\n"
                "set key top left horizontal\nset yrange [0:*]\nset offsets 0,0,graph 0.2,0\n"
                "set xrange [-0.6:%u.6]\n"
                "set xtics rotate by -30 nomirror\nset xlabel 'tile width x height (pixels)'\n",
                sw->n ? sw->n - 1 : 0);
    static const char *const series =
        "plot datafile using 0:(strcol('family') eq 'square' ? column('%s') : NaN):xtic(1) "
        "with boxes lc rgb '#1f77b4' title 'square tiles', "
        "'' using 0:(strcol('family') ne 'square' ? column('%s') : NaN):xtic(1) with boxes "
        "lc rgb '#d62728' title 'blocks of 1280 pixels'%s\n";
    figures_cat(&gp, "set title 'measured on this CPU: %u workers (median, bars min-max)'\n",
                f->workers);
    figures_cat(&gp, "set ylabel 'render time (ms)'\n");
    figures_cat(&gp, series, "render_ms", "render_ms",
                ", '' using 0:'render_ms_min':(0):(column('render_ms_max')-"
                "column('render_ms_min')) with vectors nohead lc rgb 'black' notitle");
    if (modelled) {
        figures_cat(&gp, "set title 'modelled Cell time: %u SPEs at 3.2 GHz (cost model)'\n",
                    f->spes);
        figures_cat(&gp, "set ylabel 'modelled render time (ms)'\nunset key\n");
        figures_cat(&gp, series, "modelled_cell_ms", "modelled_cell_ms", "");
    }
    figures_cat(&gp, "unset multiplot\n");
    snprintf(name, sizeof name, "%s.csv", stem);
    st = gp.failed ? err_set(e, ERR_NOMEM, "out of memory")
                   : results_plot(dir, stem, name, figures_str(&gp), e);
    figures_text_free(&gp);
    return st;
}

static void sweep_print(const struct figures_ctx *f, const struct sweep *sw, FILE *out)
{
    fprintf(out, "%s with %s (%s): %ux%u, depth %u, %u workers, warm-up %u, %u repeats\n",
            sw->scene, sw->tracer, figures_label(sw->tracer), sw->width, sw->height, sw->depth,
            f->workers, f->warmup, f->repeats);
    fprintf(out, "  %-10s %-17s %7s %10s %21s %14s\n", "tile", "family", "tiles", "median ms",
            "min - max ms", "modelled ms");
    for (unsigned i = 0; i < sw->n; i++) {
        const struct figures_point *p = &sw->pts[i];
        char name[32], range[48], mod[32] = "n/a";
        snprintf(name, sizeof name, "%ux%u", sw->shapes[i].w, sw->shapes[i].h);
        snprintf(range, sizeof range, "%.1f - %.1f", p->render.min, p->render.max);
        if (p->modelled_cell_ms >= 0)
            snprintf(mod, sizeof mod, "%.1f", p->modelled_cell_ms);
        fprintf(out, "  %-10s %-17s %7u %10.1f %21s %14s\n", name, family(sw->shapes[i]),
                p->ntiles, p->render.median, range, mod);
    }
    if (sw->skipped[0])
        fprintf(out, "  skipped (larger than the image): %s\n", sw->skipped);
    if (has_modelled(sw))
        fprintf(out, "  modelled: Cell time from the cost model on %u SPEs (not measured)\n",
                f->spes);
}

enum err_status cmd_tiles(const struct cli *c, struct err *e)
{
    struct shape shapes[MAX_SHAPES];
    unsigned n = NPAPER;
    memcpy(shapes, paper_shapes, sizeof paper_shapes);
    enum err_status st = c->tiles ? parse_shapes(c->tiles, shapes, &n, e) : ERR_OK;
    if (st != ERR_OK)
        return st;
    struct figures_ctx f;
    figures_ctx_init(&f, c);
    f.prog.fig = "tiles";
    f.prog.fig_t0_ms = run_now_ms();
    struct sweep *sw = calloc(1, sizeof *sw);
    if (!sw)
        return err_set(e, ERR_NOMEM, "out of memory");
    sw->scene = c->scene;
    sw->tracer = c->tracer;
    sw->depth = c->render.shade.max_depth;
    sw->width = f.width;
    sw->height = f.height;
    sw->base = c->render; /* --offset, --min-weight, --disable, --dma, --workers ... */
    sw->base.spe.workers = f.workers;
    sweep_shapes(sw, shapes, n);
    if (sw->n == 0) {
        st = err_set(e, ERR_USAGE, "--tiles: no shape fits a %ux%u image (skipped %s)",
                     sw->width, sw->height, sw->skipped);
        free(sw);
        return st;
    }
    struct run_setup s;
    st = run_setup(c->scene, &c->load, c->tracer, &c->desc, &s, e);
    if (st == ERR_OK) {
        sw->scene = s.scene->name;
        st = sweep_run(&f, &s, sw, e);
    }
    if (st == ERR_OK && c->out) {
        char stem[256];
        snprintf(stem, sizeof stem, "tiles_%s_%s", sw->scene, sw->tracer);
        for (char *p = stem; *p; p++)
            if (*p == '/' || *p == ':' || *p == ',' || *p == '=' || *p == ' ')
                *p = '_';
        st = results_mkdir(c->out, e);
        if (st == ERR_OK)
            st = sweep_write(&f, sw, c->out, stem, "tiles", e);
        if (st == ERR_OK && !c->json)
            printf("wrote %s/%s.csv, .json, .png, .svg\n", c->out, stem);
    }
    if (st == ERR_OK) {
        if (c->json) {
            cJSON *j = sweep_json(&f, sw, "tiles");
            run_stamp_json(j, c);
            run_print_json(j, stdout);
            cJSON_Delete(j);
        } else {
            sweep_print(&f, sw, stdout);
        }
    }
    sweep_free(sw);
    run_teardown(&s);
    free(sw);
    return st;
}

/* The index of shape w x h in the sweep, or -1. */
static int find(const struct sweep *sw, uint32_t w, uint32_t h)
{
    for (unsigned i = 0; i < sw->n; i++)
        if (sw->shapes[i].w == w && sw->shapes[i].h == h)
            return (int)i;
    return -1;
}

/* The time of point i: measured median, or modelled. */
static double tile_ms(const struct sweep *sw, int i, bool modelled)
{
    return modelled ? sw->pts[i].modelled_cell_ms : sw->pts[i].render.median;
}

/* The noise of point i: none for modelled times (exact counts). */
static double tile_noise(const struct sweep *sw, int i, bool modelled)
{
    return modelled ? 0.0 : figures_noise(&sw->pts[i].render);
}

/* The three claims of Fig. 3 on measured (modelled = false) or modelled times. */
static void fig3_claims(const struct sweep *sw, bool modelled, struct report_claim *c)
{
    const char *kind = modelled ? "modelled" : "measured";
    int s8 = find(sw, 8, 8), s32 = find(sw, 32, 32), b2 = find(sw, 640, 2),
        b1 = find(sw, 1280, 1), b40 = find(sw, 40, 32);
    memset(c, 0, 3 * sizeof *c);
    snprintf(c[0].claim, sizeof c[0].claim,
             "%s: 8x8 tiles are slowed by synchronisation; square tiles speed up to 32x32",
             kind);
    snprintf(c[0].rule, sizeof c[0].rule,
             "holds if t(8x8) / t(32x32) >= %.2f and no square is > %.0f %% faster than 32x32; "
             "partly if only the first",
             1 + TILES_MARGIN, 100 * TILES_MARGIN);
    if (s8 >= 0 && s32 >= 0) {
        double t8 = tile_ms(sw, s8, modelled), t32 = tile_ms(sw, s32, modelled);
        bool noisy = false, fastest = true;
        bool slower = figures_at_least(figures_ratio(t8, t32), 1 + TILES_MARGIN,
                                       tile_noise(sw, s8, modelled) + tile_noise(sw, s32, modelled),
                                       &noisy);
        for (unsigned i = 0; i < sw->n; i++)
            if (sw->shapes[i].w == sw->shapes[i].h &&
                tile_ms(sw, (int)i, modelled) * (1 + TILES_MARGIN) < t32)
                fastest = false;
        snprintf(c[0].measured, sizeof c[0].measured, "8x8 %.1f ms, 32x32 %.1f ms (%+.1f %%)%s",
                 t8, t32, 100 * (figures_ratio(t8, t32) - 1),
                 fastest ? "" : "; a smaller square is faster");
        c[0].verdict = figures_unless_noisy(slower && fastest ? REPORT_HOLDS
                                            : slower ? REPORT_PARTLY : REPORT_NOT,
                                            noisy);
    } else {
        snprintf(c[0].measured, sizeof c[0].measured, "8x8 or 32x32 not in the sweep");
        c[0].verdict = REPORT_UNMEASURED;
    }
    snprintf(c[1].claim, sizeof c[1].claim,
             "%s: 640x2 is the best trade-off of the 1280-pixel blocks", kind);
    snprintf(c[1].rule, sizeof c[1].rule,
             "holds if t(640x2) / t(fastest 1280-pixel block) < %.2f; partly if 640x2 beats "
             "40x32",
             1 + TILES_MARGIN);
    if (b2 >= 0) {
        double t2 = tile_ms(sw, b2, modelled), best = t2;
        int at = b2;
        for (unsigned i = 0; i < sw->n; i++)
            if (sw->shapes[i].w * sw->shapes[i].h == 1280 && tile_ms(sw, (int)i, modelled) < best)
                best = tile_ms(sw, (int)i, modelled), at = (int)i;
        bool noisy = false;
        bool behind = figures_at_least(figures_ratio(t2, best), 1 + TILES_MARGIN,
                                       tile_noise(sw, b2, modelled) + tile_noise(sw, at, modelled),
                                       &noisy);
        snprintf(c[1].measured, sizeof c[1].measured,
                 "640x2 %.1f ms; fastest block %ux%u %.1f ms", t2, sw->shapes[at].w,
                 sw->shapes[at].h, best);
        c[1].verdict = figures_unless_noisy(
            !behind ? REPORT_HOLDS
            : b40 >= 0 && t2 < tile_ms(sw, b40, modelled) ? REPORT_PARTLY : REPORT_NOT,
            noisy);
    } else {
        snprintf(c[1].measured, sizeof c[1].measured, "640x2 does not fit the image");
        c[1].verdict = REPORT_UNMEASURED;
    }
    snprintf(c[2].claim, sizeof c[2].claim,
             "%s: single lines (1280x1) lose coherence and are slower than 640x2", kind);
    snprintf(c[2].rule, sizeof c[2].rule, "holds if t(1280x1) / t(640x2) >= %.2f",
             1 + TILES_MARGIN);
    if (b1 >= 0 && b2 >= 0) {
        double t1 = tile_ms(sw, b1, modelled), t2 = tile_ms(sw, b2, modelled);
        bool noisy = false;
        bool slower = figures_at_least(figures_ratio(t1, t2), 1 + TILES_MARGIN,
                                       tile_noise(sw, b1, modelled) + tile_noise(sw, b2, modelled),
                                       &noisy);
        snprintf(c[2].measured, sizeof c[2].measured, "1280x1 %.1f ms, 640x2 %.1f ms (%+.1f %%)",
                 t1, t2, 100 * (figures_ratio(t1, t2) - 1));
        c[2].verdict = figures_unless_noisy(slower ? REPORT_HOLDS : REPORT_NOT, noisy);
    } else {
        snprintf(c[2].measured, sizeof c[2].measured, "1280x1 does not fit a %u-pixel row",
                 sw->width);
        c[2].verdict = REPORT_UNMEASURED;
    }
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
    sw->scene = FIG3_SCENE;
    sw->tracer = FIG3_TRACER;
    sw->depth = FIG3_DEPTH;
    bool own_size = f->cli->render.width || f->cli->render.height;
    sw->width = f->quick && !own_size ? FIG3_QUICK_W : f->width;
    sw->height = f->quick && !own_size ? FIG3_QUICK_H : f->height;
    sw->base = figures_opts(f, FIG3_DEPTH);
    sweep_shapes(sw, paper_shapes, NPAPER);
    struct run_setup s;
    enum err_status st = run_setup(FIG3_SCENE, NULL, FIG3_TRACER, &f->cli->desc, &s, e);
    if (st == ERR_OK)
        st = sweep_run(f, &s, sw, e);
    if (st == ERR_OK)
        st = sweep_write(f, sw, f->dir, "fig3_tiles", "fig3", e);
    struct report_section r;
    if (st == ERR_OK) {
        char extra[256], run_line[640];
        snprintf(extra, sizeof extra, "scene %s, %s, depth %u, %ux%u pixels", sw->scene,
                 figures_label(sw->tracer), sw->depth, sw->width, sw->height);
        figures_run_line(f, extra, run_line, sizeof run_line);
        st = report_begin(&r, f->dir, "fig3", "Fig. 3: render time over tile size and shape",
                          run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§3.9",
                     "By rendering small tiles of only 8*8 pixels the overhead for "
                     "synchronization limits the rendering speed. [...] a performance increase "
                     "for square tiles up to 32*32 pixels. [...] tiles of a size of 640*2 "
                     "pixels [...] the best trade-of of a good memory access and a high "
                     "coherency [...] Rendering single lines [...] lowering the speed.");
        fprintf(r.f,
                "Scene: **%s** with the **%s** (the paper's tracer). The paper does not name "
                "Fig. 3's scene; eye is the closest: Fig. 2 beside it is eye, and eye's rays "
                "are coherent, which is what the paper's reading of the shapes (8 neighbouring "
                "rays sharing cells, §3.5) is about.%s%s\n\n",
                sw->scene, figures_label(sw->tracer),
                sw->skipped[0] ? " Shapes wider than the image were skipped: " : "",
                sw->skipped);
        report_image(&r, "fig3_tiles.png", "Fig. 3");
        fprintf(r.f, "| tile | family | tiles | measured ms [q1-q3] | modelled Cell ms | "
                     "micro-cache hit rate |\n|---|---|---|---|---|---|\n");
        for (unsigned i = 0; i < sw->n; i++) {
            const struct figures_point *p = &sw->pts[i];
            double mc = microcache_rate(&p->ctr);
            fprintf(r.f, "| %ux%u | %s | %u | %.1f [%.1f-%.1f] | %.1f | %.1f %% |\n",
                    sw->shapes[i].w, sw->shapes[i].h, family(sw->shapes[i]), p->ntiles,
                    p->render.median, p->render.q1, p->render.q3, p->modelled_cell_ms,
                    mc >= 0 ? 100 * mc : 0.0);
        }
        fputs("\n", r.f);
        struct report_claim c[6];
        fig3_claims(sw, false, c);
        fig3_claims(sw, true, c + 3);
        struct figures_text why = {0};
        if (c[0].verdict == REPORT_HOLDS)
            figures_cat(&why, "Small tiles pay their per-tile set-up (the tile counter, "
                              "accumulators, the pixel store) on this CPU too. ");
        else if (c[3].verdict == REPORT_HOLDS)
            figures_cat(&why, "On this CPU the tile counter is one atomic add on a cached "
                              "line, so small tiles cost little; the cost model, which "
                              "charges each tile's fetch-and-add and pixel store at Cell "
                              "prices, does show the overhead. ");
        else if (c[0].verdict == REPORT_NOISE)
            figures_cat(&why, "On this CPU 8x8 and 32x32 differ by less than the noise of "
                              "the run, and the cost model shows no per-tile overhead that "
                              "matters at 8x8. ");
        else
            figures_cat(&why, "Neither this CPU nor the cost model shows a per-tile "
                              "overhead that matters at 8x8: a tile's set-up is small "
                              "against tracing its rays. ");
        if (has_modelled(sw)) {
            double lo = sw->pts[0].modelled_cell_ms, hi = lo;
            for (unsigned i = 1; i < sw->n; i++) {
                lo = fmin(lo, sw->pts[i].modelled_cell_ms);
                hi = fmax(hi, sw->pts[i].modelled_cell_ms);
            }
            if (hi < lo * 1.02)
                figures_cat(&why, "The modelled times of all shapes lie within %.1f %% of "
                                  "each other: the cost model charges little that depends on "
                                  "the tile's shape (one fetch-and-add and one pixel store per "
                                  "tile), so its 'holds' for 640x2 only means no shape is "
                                  "faster. ",
                            100 * (hi / lo - 1));
        }
        int i2 = find(sw, 640, 2), i1 = find(sw, 1280, 1);
        if (i2 >= 0 && i1 >= 0) {
            double m2 = microcache_rate(&sw->pts[i2].ctr), m1 = microcache_rate(&sw->pts[i1].ctr);
            figures_cat(&why,
                        "The grid tracer takes primary rays in 4x2 blocks (rows of 8 in "
                        "one-pixel-high tiles); the micro-cache hit rate is %.1f %% for "
                        "640x2 and %.1f %% for 1280x1, %s",
                        100 * m2, 100 * m1,
                        m1 < m2 ? "so a single line does lose coherence, as the paper says."
                                : "so here a single line loses no coherence.");
        }
        report_claims(&r, c, 6, figures_str(&why));
        figures_text_free(&why);
        static const char *const files[] = {"fig3_tiles.csv", "fig3_tiles.json",
                                            "fig3_tiles.png", "fig3_tiles.svg"};
        report_files(&r, files, 4);
        fprintf(r.f, "Run the sweep alone for any scene and tracer: `rtbench tiles --scene S "
                     "--tracer T --depth D --out DIR` (and `--tiles 8x8,640x2,...`).\n\n");
        st = report_end(&r, e);
    }
    sweep_free(sw);
    run_teardown(&s);
    free(sw);
    return st;
}
