/* The image figures of rtbench figures: reference images of every scene by
 * every tracer with their differences to Embree's, Fig. 7 (spherebox at
 * depths 0, 1, 2, 3 and 9) and the accuracy-versus-time study (image error
 * against a depth-16 all-rays reference, and render time, over depth and
 * over the intersection and offset methods).
 *
 * Each is measure -> rows -> emit -> judge -> report (figures.h): the rows
 * hold the judge's struct (harness/judge.h) beside what only the files and
 * the report show, one column schema writes them to CSV and JSON, and the
 * verdicts are harness/judge.c's. Errors are OpenImageIO's compare over RGB
 * clamped to [0, 1], the range a PNG shows. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/figures.h"
#include "harness/img.h"
#include "harness/judge.h"
#include "harness/paired.h"
#include "harness/results.h"
#include "harness/table.h"

#define IMAGES_DEPTH 9
/* Difference images are |a - b| times this gain, so one 8-bit step shows. */
#define DIFF_GAIN 16.0
/* A pixel differs visibly when a channel is off by more than one 8-bit step. */
#define VISIBLE (1.0 / 255.0)
/* PSNR is capped here in rows, files and plots (identical images are
 * infinite), and tables show the cap as ">= 100". */
#define PSNR_CAP 100.0
/* Images kept in results/ other than the Embree references and the
 * difference images are stored at most this wide (halved as often as
 * needed, averaged), so a full run's results stay a few megabytes; every
 * metric is computed on the full-size render. Difference images stay full
 * size: shrinking averages a single differing pixel away, and mostly black
 * they take 8 to 20 kB each at 1280x1024. */
#define STORED_MAX_WIDTH 320u

#define FIG7_SCENE "spherebox"
#define FIG7_TRACER "grid"

#define ACC_REF_DEPTH 16
#define ACC_DEPTHS 10 /* 0 .. 9 */
#define ACC_NVARIANTS (ACC_DEPTHS + 9)
#define ACC_NROWS (FIGURES_NSCENES * ACC_NVARIANTS)

#define NCOLS(a) ((unsigned)(sizeof(a) / sizeof((a)[0])))

static enum err_status nomem(struct err *e) { return err_set(e, ERR_NOMEM, "out of memory"); }

static double psnr_capped(double p) { return isfinite(p) && p < PSNR_CAP ? p : PSNR_CAP; }

/* PSNR for a table: one decimal, or ">= 100" at the cap. */
static const char *psnr_text(double p, char *buf, size_t size)
{
    if (psnr_capped(p) >= PSNR_CAP)
        snprintf(buf, size, ">= %.0f", PSNR_CAP);
    else
        snprintf(buf, size, "%.1f", p);
    return buf;
}

static double share_over(const struct img_diff *d)
{
    return figures_ratio((double)d->pixels_over, (double)d->pixels);
}

/* The verdict of the first claim whose statement contains what (not
 * measured if none does): the why-texts follow the verdicts by what the
 * claims say, not by their place in the judge's list. */
static enum report_verdict verdict_of(const struct report_claim *c, unsigned n, const char *what)
{
    for (unsigned i = 0; i < n; i++)
        if (strstr(c[i].claim, what))
            return c[i].verdict;
    return REPORT_UNMEASURED;
}

/* Renders s once (untimed) into an RGB image. */
static enum err_status render_image(const struct figures_ctx *f, const struct run_setup *s,
                                    const struct render_opts *o, struct img *out,
                                    uint64_t *rays, double *ms, struct err *e)
{
    struct run_render r;
    enum err_status st = run_render(s, o, f->spes, &r, e);
    if (st == ERR_OK) {
        st = figures_image_of(&r, out, e);
        if (rays)
            *rays = r.res.spe.sum.rays;
        if (ms)
            *ms = r.render_ms;
    }
    run_render_free(&r);
    return st;
}

/* ---- stored images ----------------------------------------------------- */

/* Writes im to dir/name; full: at its size, else halved until at most
 * STORED_MAX_WIDTH wide (averaged: a picture). The size written goes to
 * *w x *h. */
static enum err_status write_img(const char *dir, const char *name, const struct img *im,
                                 bool full, uint64_t *w, uint64_t *h, struct err *e)
{
    char path[1400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    uint32_t sw = im->width, sh = im->height;
    while (!full && sw > STORED_MAX_WIDTH && sh > 1) {
        sw /= 2;
        sh /= 2;
    }
    *w = sw;
    *h = sh;
    if (sw == im->width)
        return img_write(path, im->pixels, im->width, im->height, im->channels, e);
    struct img small;
    enum err_status st = img_resize(im, sw, sh, &small, e);
    if (st == ERR_OK)
        st = img_write(path, small.pixels, small.width, small.height, small.channels, e);
    img_free(&small);
    return st;
}

/* ---- reference images -------------------------------------------------- */

/* One tracer's image of one scene against Embree's: the judge's row and
 * what the CSV adds (the files it names and their real sizes). */
struct image_entry {
    struct images_row cmp;
    const char *label, *image, *reference, *difference; /* paths relative to the results */
    uint64_t width, height, depth;                        /* of the render compared */
    uint64_t pixels_over;
    uint64_t image_w, image_h, reference_w, reference_h, diff_w, diff_h; /* as stored */
    char image_buf[96], reference_buf[96], diff_buf[96];
};

#define NIMAGES (FIGURES_NSCENES * (FIGURES_NTRACERS - 1))

#define IE(name, kind, field) TABLE_COL(name, kind, struct image_entry, field)
static const struct col images_cols[] = {
    IE("scene", COL_TEXT, cmp.scene),
    IE("tracer", COL_TEXT, cmp.tracer),
    IE("label", COL_TEXT, label),
    IE("width", COL_UINT, width),
    IE("height", COL_UINT, height),
    IE("depth", COL_UINT, depth),
    IE("rays", COL_UINT, cmp.rays),
    IE("rays_embree", COL_UINT, cmp.rays_embree),
    IE("rmse", COL_NUM, cmp.rmse),
    IE("psnr_db", COL_NUM, cmp.psnr),
    IE("max_error", COL_NUM, cmp.max_error),
    IE("pixels_over_1_255", COL_UINT, pixels_over),
    IE("share_over_1_255", COL_NUM, cmp.share_over),
    IE("image", COL_TEXT, image),
    IE("image_width", COL_UINT, image_w),
    IE("image_height", COL_UINT, image_h),
    IE("reference_image", COL_TEXT, reference),
    IE("reference_width", COL_UINT, reference_w),
    IE("reference_height", COL_UINT, reference_h),
    IE("difference_image", COL_TEXT, difference),
    IE("difference_width", COL_UINT, diff_w),
    IE("difference_height", COL_UINT, diff_h),
};
#undef IE

/* The entry's names and what it shares with its scene's reference. */
static void image_entry_init(struct image_entry *x, const struct figures_ctx *f, unsigned s,
                             const char *tracer, uint64_t ref_rays, uint64_t ref_w,
                             uint64_t ref_h)
{
    memset(x, 0, sizeof *x);
    const char *scene = figures_scenes[s];
    x->cmp.scene = scene;
    x->cmp.tracer = tracer;
    x->cmp.rays_embree = ref_rays;
    x->label = figures_label(tracer);
    x->width = f->width;
    x->height = f->height;
    x->depth = IMAGES_DEPTH;
    x->reference_w = ref_w;
    x->reference_h = ref_h;
    snprintf(x->image_buf, sizeof x->image_buf, "images/%s_%s.png", scene, tracer);
    snprintf(x->reference_buf, sizeof x->reference_buf, "images/%s_embree.png", scene);
    snprintf(x->diff_buf, sizeof x->diff_buf, "images/%s_%s_diff_x%.0f.png", scene, tracer,
             DIFF_GAIN);
    x->image = x->image_buf;
    x->reference = x->reference_buf;
    x->difference = x->diff_buf;
}

/* Renders x's tracer over ref's scene, stores its image and its difference
 * to ref_img, and fills x's comparison. */
static enum err_status images_tracer(struct figures_ctx *f, const struct run_setup *ref,
                                     const struct img *ref_img, const struct render_opts *o,
                                     struct image_entry *x, struct err *e)
{
    struct run_setup t;
    struct img im = {0}, diff = {0};
    struct img_diff d = {0};
    enum err_status st = run_setup_same_scene(ref, x->cmp.tracer, &f->cli->desc, &t, e);
    if (st == ERR_OK)
        st = render_image(f, &t, o, &im, &x->cmp.rays, NULL, e);
    run_teardown(&t);
    figures_step(f, x->cmp.tracer);
    if (st == ERR_OK)
        st = write_img(f->dir, x->image, &im, false, &x->image_w, &x->image_h, e);
    if (st == ERR_OK)
        st = img_compare(&im, ref_img, VISIBLE, &d, e);
    if (st == ERR_OK)
        st = img_difference(&im, ref_img, (float)DIFF_GAIN, &diff, e);
    if (st == ERR_OK)
        st = write_img(f->dir, x->difference, &diff, true, &x->diff_w, &x->diff_h, e);
    x->cmp.rmse = d.rmse;
    x->cmp.psnr = psnr_capped(d.psnr);
    x->cmp.max_error = d.max_error;
    x->cmp.share_over = share_over(&d);
    x->pixels_over = d.pixels_over;
    img_free(&im);
    img_free(&diff);
    return st;
}

/* Scene s by Embree (the reference, stored full size) and by every other
 * tracer against it: fills the scene's FIGURES_NTRACERS - 1 entries. */
static enum err_status images_scene(struct figures_ctx *f, unsigned s, struct image_entry *out,
                                    struct err *e)
{
    struct run_setup ref;
    struct img ref_img = {0};
    uint64_t ref_rays = 0, ref_w = 0, ref_h = 0;
    struct render_opts o = figures_opts(f, IMAGES_DEPTH);
    enum err_status st = run_setup(figures_scenes[s], NULL, "embree", &f->cli->desc, &ref, e);
    if (st == ERR_OK)
        st = render_image(f, &ref, &o, &ref_img, &ref_rays, NULL, e);
    figures_step(f, "embree");
    char name[128];
    snprintf(name, sizeof name, "images/%s_embree.png", figures_scenes[s]);
    if (st == ERR_OK)
        st = write_img(f->dir, name, &ref_img, true, &ref_w, &ref_h, e);
    unsigned k = 0;
    for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
        if (strcmp(figures_tracers[t], "embree") == 0)
            continue;
        image_entry_init(&out[k], f, s, figures_tracers[t], ref_rays, ref_w, ref_h);
        st = images_tracer(f, &ref, &ref_img, &o, &out[k++], e);
    }
    img_free(&ref_img);
    run_teardown(&ref);
    return st;
}

static enum err_status images_emit(const struct figures_ctx *f, const struct image_entry *rows,
                                   unsigned n, struct err *e)
{
    const struct table t = {images_cols, NCOLS(images_cols), rows, sizeof *rows, n};
    cJSON *head = figures_json(f, "images", "every scene by every tracer at depth 9, compared "
                                            "with Embree's image (RGB clamped to [0, 1])");
    if (!head)
        return nomem(e);
    cJSON_AddNumberToObject(head, "depth", IMAGES_DEPTH);
    cJSON_AddNumberToObject(head, "difference_gain", DIFF_GAIN);
    cJSON_AddStringToObject(head, "difference_size", "full size, as rendered");
    cJSON_AddNumberToObject(head, "psnr_cap_db", PSNR_CAP);
    cJSON_AddNumberToObject(head, "visible_threshold", VISIBLE);
    return figures_emit(f, "images_compare", &t, head, e);
}

static const struct image_entry *image_find(const struct image_entry *rows, unsigned n,
                                            const char *scene, const char *tracer)
{
    for (unsigned i = 0; i < n; i++)
        if (strcmp(rows[i].cmp.scene, scene) == 0 && strcmp(rows[i].cmp.tracer, tracer) == 0)
            return &rows[i];
    return NULL;
}

/* Every scene by every tracer, each with its difference image below it;
 * each image links to its file, as the table shows them smaller. */
static void images_gallery(struct report_section *r, const struct image_entry *rows, unsigned n)
{
    fprintf(r->f, "| scene |");
    for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
        fprintf(r->f, " %s |", figures_label(figures_tracers[t]));
    fprintf(r->f, "\n|---|---|---|---|---|---|\n");
    for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
        const char *scene = figures_scenes[s];
        fprintf(r->f, "| %s |", scene);
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            fprintf(r->f, " <a href=\"images/%s_%s.png\"><img src=\"images/%s_%s.png\" "
                          "width=\"170\"></a> |",
                    scene, figures_tracers[t], scene, figures_tracers[t]);
        fprintf(r->f, "\n| difference x%.0f |", DIFF_GAIN);
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            const struct image_entry *x = image_find(rows, n, scene, figures_tracers[t]);
            if (x)
                fprintf(r->f, " <a href=\"%s\"><img src=\"%s\" width=\"170\"></a> |",
                        x->difference, x->difference);
            else
                fprintf(r->f, " (reference) |");
        }
        fprintf(r->f, "\n");
    }
    fputs("\n", r->f);
}

static void images_table(struct report_section *r, const struct image_entry *rows, unsigned n)
{
    fprintf(r->f, "| scene | tracer | RMSE | PSNR dB | max error | pixels off by > 1/255 | rays "
                  "(Embree) | difference image |\n|---|---|---|---|---|---|---|---|\n");
    for (unsigned i = 0; i < n; i++) {
        const struct image_entry *x = &rows[i];
        char pb[16];
        fprintf(r->f, "| %s | %s | %.5f | %s | %.3f | %.3f %% (%llu) | %llu (%llu) | "
                      "[%ux%u](%s) |\n",
                x->cmp.scene, x->label, x->cmp.rmse, psnr_text(x->cmp.psnr, pb, sizeof pb),
                x->cmp.max_error, 100 * x->cmp.share_over, (unsigned long long)x->pixels_over,
                (unsigned long long)x->cmp.rays, (unsigned long long)x->cmp.rays_embree,
                (unsigned)x->diff_w, (unsigned)x->diff_h, x->difference);
    }
    fputs("\n", r->f);
}

/* Why, from the verdict and the worst image. */
static void images_why(const struct image_entry *rows, unsigned n, const struct report_claim *c,
                       unsigned nc, struct figures_text *why)
{
    const struct image_entry *worst = NULL;
    for (unsigned i = 0; i < n; i++)
        if (!worst || rows[i].cmp.psnr < worst->cmp.psnr)
            worst = &rows[i];
    if (!worst)
        return;
    enum report_verdict v = verdict_of(c, nc, "same images");
    char pb[16];
    if (v == REPORT_HOLDS)
        figures_cat(why, "Shading is shared, so the images agree; the few pixels that differ "
                         "(worst: %s by the %s, %s dB) ",
                    worst->cmp.scene, worst->label, psnr_text(worst->cmp.psnr, pb, sizeof pb));
    else
        figures_cat(why, "The worst image is %s by the %s: %s dB, %.3f %% of pixels off by "
                         "more than 1/255 (see %s). These pixels ",
                    worst->cmp.scene, worst->label, psnr_text(worst->cmp.psnr, pb, sizeof pb),
                    100 * worst->cmp.share_over, worst->difference);
    figures_cat(why, "come from rays that hit a different triangle at a shared edge or graze a "
                     "surface, and from the secondary rays those spawn; the difference images "
                     "show where.");
}

static enum err_status images_report(struct figures_ctx *f, const struct image_entry *rows,
                                     unsigned n, const struct report_claim *c, unsigned nc,
                                     struct err *e)
{
    char run_line[640], extra[64];
    snprintf(extra, sizeof extra, "depth %u, single renders", IMAGES_DEPTH);
    figures_run_line(f, extra, run_line, sizeof run_line);
    struct report_section r;
    enum err_status st = report_begin(&r, f->dir, "images",
                                      "Reference images of every scene by every tracer",
                                      run_line, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§4, Fig. 4 and 7",
                 "Different scenes ray traced with a 1280*1024 pixel resolution.");
    fprintf(r.f, "Shading is one module shared by every tracer, so images should differ only "
                 "where the tracers' intersections differ. Each tracer's image is compared "
                 "with Embree's (single rays) over RGB clamped to [0, 1], at full size. "
                 "Difference images show |tracer - Embree| x %.0f (one 8-bit step becomes 16 "
                 "steps) and are stored at full size, %ux%u (not shrunk, so no differing pixel "
                 "is averaged away); the tracers' images are stored at most %u pixels wide. "
                 "The thumbnails below are scaled down by the browser: open one to see single "
                 "pixels.\n\n",
            DIFF_GAIN, f->width, f->height, STORED_MAX_WIDTH);
    images_gallery(&r, rows, n);
    images_table(&r, rows, n);
    struct figures_text why = {0};
    images_why(rows, n, c, nc, &why);
    if (why.failed) {
        report_abandon(&r);
        figures_text_free(&why);
        return nomem(e);
    }
    report_claims(&r, c, nc, figures_str(&why));
    figures_text_free(&why);
    static const char *const files[] = {"images_compare.csv", "images_compare.json", "images/"};
    report_files(&r, files, NCOLS(files));
    return report_end(&r, e);
}

enum err_status figures_images(struct figures_ctx *f, struct err *e)
{
    char dir[1100];
    snprintf(dir, sizeof dir, "%s/images", f->dir);
    enum err_status st = results_mkdir(dir, e);
    struct image_entry rows[NIMAGES];
    figures_begin(f, FIGURES_NSCENES * FIGURES_NTRACERS);
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++)
        st = images_scene(f, s, &rows[s * (FIGURES_NTRACERS - 1)], e);
    if (st == ERR_OK)
        st = images_emit(f, rows, NIMAGES, e);
    if (st != ERR_OK)
        return st;
    struct images_row judged[NIMAGES];
    for (unsigned i = 0; i < NIMAGES; i++)
        judged[i] = rows[i].cmp;
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = judge_images(judged, NIMAGES, c);
    return images_report(f, rows, NIMAGES, c, nc, e);
}

/* ---- Fig. 7 ------------------------------------------------------------ */

/* 3: the paper's "from 3 to 9"; the last is the reference of the others. */
static const unsigned fig7_depths[] = {0, 1, 2, 3, 9};
#define FIG7_ND NCOLS(fig7_depths)

/* One depth of Fig. 7: the judge's row and what the CSV adds. */
struct fig7_entry {
    struct fig7_row r;
    uint64_t depth, pixels_over, image_w, image_h;
    const char *image;
    char image_buf[64];
};

#define FE(name, kind, field) TABLE_COL(name, kind, struct fig7_entry, field)
static const struct col fig7_cols[] = {
    FE("depth", COL_UINT, depth),
    FE("image", COL_TEXT, image),
    FE("image_width", COL_UINT, image_w),
    FE("image_height", COL_UINT, image_h),
    FE("rays", COL_UINT, r.rays),
    FE("rmse_vs_depth9", COL_NUM, r.rmse),
    FE("psnr_vs_depth9_db", COL_NUM, r.psnr),
    FE("max_error", COL_NUM, r.max_error),
    FE("pixels_over_1_255", COL_UINT, pixels_over),
    FE("share_over_1_255", COL_NUM, r.share_over),
};
#undef FE

/* Renders every depth, stores its image and compares it with the last. */
static enum err_status fig7_measure(struct figures_ctx *f, struct fig7_entry *rows,
                                    struct err *e)
{
    struct img im[FIG7_ND];
    memset(im, 0, sizeof im);
    struct run_setup s;
    enum err_status st = run_setup(FIG7_SCENE, NULL, FIG7_TRACER, &f->cli->desc, &s, e);
    for (unsigned i = 0; st == ERR_OK && i < FIG7_ND; i++) {
        struct fig7_entry *x = &rows[i];
        memset(x, 0, sizeof *x);
        x->depth = x->r.depth = fig7_depths[i];
        snprintf(x->image_buf, sizeof x->image_buf, "images/fig7_spherebox_depth%u.png",
                 fig7_depths[i]);
        x->image = x->image_buf;
        struct render_opts o = figures_opts(f, fig7_depths[i]);
        st = render_image(f, &s, &o, &im[i], &x->r.rays, NULL, e);
        if (st == ERR_OK)
            st = write_img(f->dir, x->image, &im[i], false, &x->image_w, &x->image_h, e);
        figures_step(f, x->image);
    }
    for (unsigned i = 0; st == ERR_OK && i < FIG7_ND; i++) {
        struct img_diff d;
        st = img_compare(&im[i], &im[FIG7_ND - 1], VISIBLE, &d, e);
        rows[i].r.rmse = d.rmse;
        rows[i].r.psnr = psnr_capped(d.psnr);
        rows[i].r.max_error = d.max_error;
        rows[i].pixels_over = d.pixels_over;
        rows[i].r.share_over = share_over(&d);
    }
    run_teardown(&s); /* safe after a failed run_setup: it leaves s zeroed */
    for (unsigned i = 0; i < FIG7_ND; i++)
        img_free(&im[i]);
    return st;
}

static enum err_status fig7_emit(const struct figures_ctx *f, const struct fig7_entry *rows,
                                 struct err *e)
{
    const struct table t = {fig7_cols, NCOLS(fig7_cols), rows, sizeof *rows, FIG7_ND};
    cJSON *head = figures_json(f, "fig7", "spherebox by the uniform grid at depths 0, 1, 2, 3, "
                                          "9, each compared with the depth-9 image");
    if (!head)
        return nomem(e);
    cJSON_AddStringToObject(head, "scene", FIG7_SCENE);
    cJSON_AddStringToObject(head, "tracer", FIG7_TRACER);
    cJSON_AddNumberToObject(head, "psnr_cap_db", PSNR_CAP);
    return figures_emit(f, "fig7_spherebox_depths", &t, head, e);
}

/* A 2x2 montage of depths 0, 1, 2 and 9, each panel titled. */
static enum err_status fig7_plot(const struct figures_ctx *f, const struct fig7_entry *rows,
                                 struct err *e)
{
    static const unsigned shown[4] = {0, 1, 2, FIG7_ND - 1};
    struct figures_text gp = {0};
    figures_cat(&gp, "set termoption noenhanced\n"
                     "set multiplot title 'Fig. 7: spherebox (Uniform Grid), %ux%u, at "
                     "recursion depth 0 (ray casting), 1, 2 and 9' font ',12'\n"
                     "unset key\nunset tics\nunset border\nset size ratio -1\n"
                     "set lmargin 1\nset rmargin 1\nset tmargin 2\nset bmargin 1\n",
                f->width, f->height);
    for (unsigned k = 0; k < 4; k++) {
        const struct fig7_entry *x = &rows[shown[k]];
        char psnr[48], pb[16];
        if (shown[k] == FIG7_ND - 1)
            snprintf(psnr, sizeof psnr, "the reference");
        else
            snprintf(psnr, sizeof psnr, "%s dB vs depth 9", psnr_text(x->r.psnr, pb, sizeof pb));
        figures_panel(&gp, 2, 2, k, 0.06, 0.0);
        figures_cat(&gp, "set title 'depth %u%s: %llu rays, %s'\n", x->r.depth,
                    x->r.depth == 0 ? " (ray casting)" : "", (unsigned long long)x->r.rays,
                    psnr);
        figures_cat(&gp, "plot '%s' binary filetype=png with rgbimage\n", x->image);
    }
    figures_cat(&gp, "unset multiplot\n");
    enum err_status st = gp.failed ? nomem(e)
                                   : results_plot(f->dir, "fig7_spherebox_depths",
                                                  "fig7_spherebox_depths.csv", figures_str(&gp),
                                                  e);
    figures_text_free(&gp);
    return st;
}

static const struct fig7_entry *fig7_find(const struct fig7_entry *rows, unsigned depth)
{
    for (unsigned i = 0; i < FIG7_ND; i++)
        if (rows[i].r.depth == depth)
            return &rows[i];
    return NULL;
}

/* Why, from the verdicts and the rays each level adds. */
static void fig7_why(const struct fig7_entry *rows, const struct report_claim *c, unsigned nc,
                     char *out, size_t size)
{
    const struct fig7_entry *d2 = fig7_find(rows, 2), *d3 = fig7_find(rows, 3),
                            *d9 = fig7_find(rows, 9);
    if (!d2 || !d3 || !d9) {
        snprintf(out, size, "Not every depth was rendered.");
        return;
    }
    double more3 = 100 * (figures_ratio((double)d3->r.rays, (double)d2->r.rays) - 1);
    double more9 = 100 * (figures_ratio((double)d9->r.rays, (double)d3->r.rays) - 1);
    bool hold = verdict_of(c, nc, "3 to 9") == REPORT_HOLDS &&
                verdict_of(c, nc, "2 and 9") == REPORT_HOLDS;
    if (hold)
        snprintf(out, size,
                 "Depth 3 adds %.1f %% rays over depth 2 and depth 9 another %.1f %% over depth "
                 "3: most mirror paths end on a wall or fall below the 1/512 weight cut-off "
                 "within a few bounces, so the deeper levels barely change a pixel.",
                 more3, more9);
    else
        snprintf(out, size,
                 "Depth 3 adds %.1f %% rays over depth 2 and depth 9 another %.1f %% over depth "
                 "3, yet they change %.2f %% (depth 2) and %.2f %% (depth 3) of the pixels by "
                 "more than 1/255: the rays past those depths are few but carry enough weight "
                 "where the spheres reflect each other.",
                 more3, more9, 100 * d2->r.share_over, 100 * d3->r.share_over);
}

static enum err_status fig7_report(struct figures_ctx *f, const struct fig7_entry *rows,
                                   const struct report_claim *c, unsigned nc, struct err *e)
{
    char run_line[640];
    figures_run_line(f, "scene spherebox, Uniform Grid, single renders", run_line,
                     sizeof run_line);
    struct report_section r;
    enum err_status st = report_begin(&r, f->dir, "fig7",
                                      "Fig. 7: spherebox at recursion depth 0, 1, 2 and 9",
                                      run_line, e);
    if (st != ERR_OK)
        return st;
    report_quote(&r, "§4.3, Fig. 7",
                 "The differences of the recursion depths from 3 to 9 are only hardly "
                 "noticeable. [...] The difference in the images of depths 2 and 9 is very "
                 "small, only a small fraction of rays is active in the third and following "
                 "recursions");
    report_image(&r, "fig7_spherebox_depths.png", "Fig. 7");
    fprintf(r.f, "| depth | rays | RMSE vs depth 9 | PSNR vs depth 9 | max error | pixels off "
                 "by > 1/255 |\n|---|---|---|---|---|---|\n");
    for (unsigned i = 0; i < FIG7_ND; i++) {
        char pb[16];
        fprintf(r.f, "| %u | %llu | %.5f | %s dB | %.3f | %.2f %% |\n", rows[i].r.depth,
                (unsigned long long)rows[i].r.rays, rows[i].r.rmse,
                psnr_text(rows[i].r.psnr, pb, sizeof pb), rows[i].r.max_error,
                100 * rows[i].r.share_over);
    }
    fputs("\n", r.f);
    char why[600];
    fig7_why(rows, c, nc, why, sizeof why);
    report_claims(&r, c, nc, why);
    static const char *const files[] = {"fig7_spherebox_depths.csv", "fig7_spherebox_depths.json",
                                        "fig7_spherebox_depths.png", "fig7_spherebox_depths.svg"};
    report_files(&r, files, NCOLS(files));
    return report_end(&r, e);
}

enum err_status figures_fig7(struct figures_ctx *f, struct err *e)
{
    char dir[1100];
    snprintf(dir, sizeof dir, "%s/images", f->dir);
    enum err_status st = results_mkdir(dir, e);
    struct fig7_entry rows[FIG7_ND];
    figures_begin(f, FIG7_ND);
    if (st == ERR_OK)
        st = fig7_measure(f, rows, e);
    if (st == ERR_OK)
        st = fig7_emit(f, rows, e);
    if (st == ERR_OK)
        st = fig7_plot(f, rows, e);
    if (st != ERR_OK)
        return st;
    struct fig7_row judged[FIG7_ND];
    for (unsigned i = 0; i < FIG7_ND; i++)
        judged[i] = rows[i].r;
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = judge_fig7(judged, FIG7_ND, c);
    return fig7_report(f, rows, c, nc, e);
}

/* ---- accuracy versus time ---------------------------------------------- */

/* The variants of a scene: the Uniform Grid at depth 0..9 with the
 * defaults, then at depth 9 one change each; then hgrid and bih at depth
 * 9, each with the defaults, the watertight test and the fixed offset. */
enum {
    V_FIXED = ACC_DEPTHS, V_ALLRAYS, V_WATERTIGHT,
    V_HGRID, V_HGRID_WATERTIGHT, V_HGRID_FIXED,
    V_BIH, V_BIH_WATERTIGHT, V_BIH_FIXED
};
_Static_assert(V_BIH_FIXED + 1 == ACC_NVARIANTS, "every variant counted");
_Static_assert(ACC_NROWS <= 64, "figures_decide adds rounds to points 0..63");

/* The judge's names (judge.h struct accuracy_row). */
static const char *variant_name(unsigned v)
{
    static const char *const names[] = {"fixed offset", "every ray", "watertight",
                                        "hgrid", "hgrid watertight", "hgrid fixed offset",
                                        "bih", "bih watertight", "bih fixed offset"};
    return v < ACC_DEPTHS ? "depth" : names[v - ACC_DEPTHS];
}

static const char *variant_text(unsigned v)
{
    static const char *const texts[] = {
        "fixed offset (1e-4) instead of scaled", "every ray (min-weight 0) instead of 1/512",
        "watertight triangle test instead of Moller-Trumbore", "hgrid, defaults",
        "hgrid, watertight test", "hgrid, fixed offset", "bih, defaults", "bih, watertight test",
        "bih, fixed offset"};
    return v < ACC_DEPTHS ? "defaults" : texts[v - ACC_DEPTHS];
}

static const char *variant_tracer(unsigned v)
{
    return v >= V_BIH ? "bih" : v >= V_HGRID ? "hgrid" : "grid";
}

static bool variant_watertight(unsigned v)
{
    return v == V_WATERTIGHT || v == V_HGRID_WATERTIGHT || v == V_BIH_WATERTIGHT;
}

static bool variant_fixed(unsigned v)
{
    return v == V_FIXED || v == V_HGRID_FIXED || v == V_BIH_FIXED;
}

static unsigned variant_depth(unsigned v) { return v < ACC_DEPTHS ? v : ACC_DEPTHS - 1; }

/* The variant a row's step is measured from: the depth below; for a change
 * of the grid, and for hgrid's and bih's defaults, the grid's defaults at
 * depth 9; for a change of hgrid or bih, that tracer's defaults; -1 for
 * depth 0. */
static int variant_base(unsigned v)
{
    if (v == 0)
        return -1;
    if (v < ACC_DEPTHS)
        return (int)v - 1;
    if (v > V_HGRID && v < V_BIH)
        return V_HGRID;
    if (v > V_BIH)
        return V_BIH;
    return ACC_DEPTHS - 1;
}

/* One render of the accuracy study: the judge's row and what the CSV adds. */
struct acc_entry {
    struct accuracy_row r;          /* r.ms: the point's samples (the point owns them) */
    const char *tracer, *what, *base; /* base: what the step columns compare with ("" if none) */
    uint64_t scene_index, depth;
    double rmse, max_error, share_over;
    double psnr_gain_db;            /* over base (NaN if none) */
    struct samples time_vs_depth9;  /* ms / the defaults' ms at depth 9, a round each (owned) */
    struct samples time_vs_base;    /* ms / base's ms, a round each (owned) */
};

#define AE(name, kind, field) TABLE_COL(name, kind, struct acc_entry, field)
static const struct col acc_cols[] = {
    AE("scene", COL_TEXT, r.scene),
    AE("scene_index", COL_UINT, scene_index),
    AE("variant", COL_TEXT, r.variant),
    AE("tracer", COL_TEXT, tracer),
    AE("what", COL_TEXT, what),
    AE("depth", COL_UINT, depth),
    AE("render_ms", COL_SAMPLES, r.ms),
    AE("time_vs_depth9", COL_SAMPLES, time_vs_depth9),
    AE("base", COL_TEXT, base),
    AE("time_vs_base", COL_SAMPLES, time_vs_base),
    AE("psnr_gain_db", COL_NUM, psnr_gain_db),
    AE("rays", COL_UINT, r.rays),
    AE("rmse", COL_NUM, rmse),
    AE("psnr_db", COL_NUM, r.psnr),
    AE("max_error", COL_NUM, max_error),
    AE("share_over_1_255", COL_NUM, share_over),
};
#undef AE

/* What a scene's points render with: kept until the claims are decided,
 * since rounds added then render again. */
struct acc_scene {
    struct run_setup ref;                 /* Embree, which also holds the scene */
    struct run_setup tracers[3][2];       /* grid, hgrid, bih; [1]: watertight */
    struct tracer_desc watertight_desc;
    uint64_t ref_rays;
    double ref_ms;
};

struct acc_state {
    struct figures_point pts[ACC_NROWS]; /* scene-major, variants in order */
    char labels[ACC_NROWS][80];
    struct acc_entry rows[ACC_NROWS];
    struct accuracy_row judged[ACC_NROWS];
    struct acc_scene scenes[FIGURES_NSCENES];
};

static const char *const acc_tracers[3] = {"grid", "hgrid", "bih"};

static unsigned tracer_index(const char *tracer)
{
    unsigned t = 0;
    while (t + 1 < 3 && strcmp(acc_tracers[t], tracer))
        t++;
    return t;
}

static void acc_teardown(struct acc_scene *s)
{
    for (unsigned t = 0; t < 3; t++)
        for (unsigned w = 0; w < 2; w++)
            run_teardown(&s->tracers[t][w]);
    run_teardown(&s->ref);
}

static void acc_free(struct acc_state *a)
{
    for (unsigned i = 0; i < ACC_NROWS; i++) {
        figures_point_free(&a->pts[i]);
        samples_free(&a->rows[i].time_vs_depth9);
        samples_free(&a->rows[i].time_vs_base);
    }
    for (unsigned s = 0; s < FIGURES_NSCENES; s++)
        acc_teardown(&a->scenes[s]);
    free(a);
}

/* The points of scene s: every variant of the grid, keeping its image. */
static void acc_points(const struct figures_ctx *f, struct acc_state *a, unsigned s)
{
    for (unsigned v = 0; v < ACC_NVARIANTS; v++) {
        unsigned i = s * ACC_NVARIANTS + v;
        struct figures_point *p = &a->pts[i];
        p->opts = figures_opts(f, variant_depth(v));
        p->setup = &a->scenes[s].tracers[tracer_index(variant_tracer(v))][variant_watertight(v)];
        p->keep_image = true;
        if (variant_fixed(v))
            p->opts.shade.offset = OFFSET_FIXED;
        if (v == V_ALLRAYS)
            p->opts.shade.min_weight = -1.0f;
        const bool method = v >= ACC_DEPTHS;
        snprintf(a->labels[i], sizeof a->labels[i], "%s depth %u%s%s", figures_scenes[s],
                 variant_depth(v), method ? ", " : "", method ? variant_name(v) : "");
        p->label = a->labels[i];
    }
}

/* Compares each of scene s's images with the reference, then frees the
 * image (only the errors are kept). */
static enum err_status acc_compare(struct acc_state *a, unsigned s, const struct img *ref,
                                   struct err *e)
{
    enum err_status st = ERR_OK;
    for (unsigned v = 0; st == ERR_OK && v < ACC_NVARIANTS; v++) {
        unsigned i = s * ACC_NVARIANTS + v;
        struct acc_entry *x = &a->rows[i];
        struct img_diff d;
        st = img_compare(&a->pts[i].image, ref, VISIBLE, &d, e);
        if (st != ERR_OK)
            break;
        x->r.scene = figures_scenes[s];
        x->r.variant = variant_name(v);
        x->r.depth = variant_depth(v);
        x->r.psnr = psnr_capped(d.psnr);
        x->r.rays = a->pts[i].ctr.rays;
        x->r.point = (int)i;
        x->what = variant_text(v);
        x->tracer = variant_tracer(v);
        x->scene_index = s;
        x->depth = variant_depth(v);
        x->rmse = d.rmse;
        x->max_error = d.max_error;
        x->share_over = share_over(&d);
        img_free(&a->pts[i].image);
    }
    return st;
}

/* Scene s: the reference (Embree, depth 16, every ray), then every
 * variant timed in the same interleaved rounds, each compared with it. */
static enum err_status acc_measure_scene(struct figures_ctx *f, struct acc_state *a, unsigned s,
                                         struct err *e)
{
    struct acc_scene *sc = &a->scenes[s];
    struct img ref_img = {0};
    enum err_status st = run_setup(figures_scenes[s], NULL, "embree", &f->cli->desc, &sc->ref,
                                   e);
    struct render_opts ro = figures_opts(f, ACC_REF_DEPTH);
    ro.shade.min_weight = -1.0f; /* every ray */
    if (st == ERR_OK)
        st = render_image(f, &sc->ref, &ro, &ref_img, &sc->ref_rays, &sc->ref_ms, e);
    figures_step(f, "reference (Embree, depth 16, every ray)");
    sc->watertight_desc = f->cli->desc;
    sc->watertight_desc.watertight = true;
    for (unsigned t = 0; st == ERR_OK && t < 3; t++)
        for (unsigned w = 0; st == ERR_OK && w < 2; w++)
            st = run_setup_same_scene(&sc->ref, acc_tracers[t],
                                      w ? &sc->watertight_desc : &f->cli->desc,
                                      &sc->tracers[t][w], e);
    acc_points(f, a, s);
    if (st == ERR_OK)
        st = figures_time(f, &a->pts[s * ACC_NVARIANTS], ACC_NVARIANTS, e);
    if (st == ERR_OK)
        st = acc_compare(a, s, &ref_img, e);
    img_free(&ref_img);
    return st;
}

/* The judge as figures_decide calls it: rows read the points' samples as
 * they are now (added rounds may have moved them). */
static unsigned acc_judge(void *arg, struct report_claim *c)
{
    struct acc_state *a = arg;
    for (unsigned i = 0; i < ACC_NROWS; i++) {
        a->rows[i].r.ms = a->pts[i].ms;
        a->judged[i] = a->rows[i].r;
    }
    return judge_accuracy(a->judged, ACC_NROWS, c);
}

/* out = num / den a round, over the rounds both have. */
static enum err_status round_ratio(const struct samples *den, const struct samples *num,
                                   struct samples *out, struct err *e)
{
    return samples_ratio(out, num, den, 1.0, 0.0) ? ERR_OK : nomem(e);
}

/* Each row's time against the defaults at depth 9 and against its base, a
 * round each, and its PSNR gain over the base. */
static enum err_status acc_steps(struct acc_state *a, struct err *e)
{
    enum err_status st = ERR_OK;
    for (unsigned i = 0; st == ERR_OK && i < ACC_NROWS; i++) {
        unsigned s = i / ACC_NVARIANTS, v = i % ACC_NVARIANTS;
        struct acc_entry *x = &a->rows[i];
        x->r.ms = a->pts[i].ms;
        st = round_ratio(&a->pts[s * ACC_NVARIANTS + ACC_DEPTHS - 1].ms, &x->r.ms,
                         &x->time_vs_depth9, e);
        int b = variant_base(v);
        x->base = b < 0 ? "" : v < ACC_DEPTHS ? "the depth below"
                  : b == V_HGRID ? "hgrid's defaults at depth 9"
                  : b == V_BIH ? "bih's defaults at depth 9" : "the grid's defaults at depth 9";
        x->psnr_gain_db = (double)NAN;
        if (b < 0 || st != ERR_OK)
            continue;
        const unsigned bi = s * ACC_NVARIANTS + (unsigned)b;
        st = round_ratio(&a->pts[bi].ms, &x->r.ms, &x->time_vs_base, e);
        x->psnr_gain_db = x->r.psnr - a->rows[bi].r.psnr;
    }
    return st;
}

static enum err_status acc_emit(const struct figures_ctx *f, const struct acc_state *a,
                                struct err *e)
{
    const struct table t = {acc_cols, NCOLS(acc_cols), a->rows, sizeof a->rows[0], ACC_NROWS};
    cJSON *head = figures_json(f, "accuracy",
                               "image error against Embree at depth 16 with every ray, and "
                               "render time, of the Uniform Grid over depth 0..9 and over "
                               "methods, and of hgrid and bih with each method at depth 9; "
                               "times of a scene measured in the same rounds");
    if (!head)
        return nomem(e);
    cJSON_AddNumberToObject(head, "reference_depth", ACC_REF_DEPTH);
    cJSON_AddStringToObject(head, "reference", "embree, min-weight 0 (every ray)");
    cJSON_AddNumberToObject(head, "psnr_cap_db", PSNR_CAP);
    cJSON *refs = cJSON_AddArrayToObject(head, "references");
    for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "scene", figures_scenes[s]);
        cJSON_AddNumberToObject(o, "rays", (double)a->scenes[s].ref_rays);
        cJSON_AddNumberToObject(o, "render_ms", a->scenes[s].ref_ms);
        cJSON_AddItemToArray(refs, o);
    }
    return figures_emit(f, "accuracy", &t, head, e);
}

/* The point types of the methods in the plot (gnuplot pt). */
static const unsigned method_pt[3] = {9, 5, 13};

/* One element of a "plot" command: scene's rows of variant, columns cols
 * (x, y and, for error bars, the interval's low and high; NULL-ended),
 * each NaN off those rows (the script's on()), so neither the points nor
 * the autoscaled ranges see other rows. */
static void acc_series(struct figures_text *gp, bool first, const char *scene,
                       const char *variant, const char *const *cols, const char *style,
                       const char *colour)
{
    figures_cat(gp, "%sdatafile using ", first ? "plot " : ", \\\n     ");
    for (unsigned k = 0; cols[k]; k++)
        figures_cat(gp, "%s(on('%s', '%s', '%s'))", k ? ":" : "", scene, variant, cols[k]);
    figures_cat(gp, " %s lc rgb '%s' notitle", style, colour);
}

/* A line a scene through its depth rows. */
static void acc_plot_depths(struct figures_text *gp, const char *const *cols, const char *style)
{
    for (unsigned s = 0; s < FIGURES_NSCENES; s++)
        acc_series(gp, s == 0, figures_scenes[s], "depth", cols, style,
                   figures_scene_colour(figures_scenes[s]));
    figures_cat(gp, "\n");
}

/* The methods at depth 9: a point each a scene (its colour) and method
 * (its point type), with its time interval. */
static void acc_plot_methods(struct figures_text *gp, const char *const *cols)
{
    for (unsigned s = 0; s < FIGURES_NSCENES; s++)
        for (unsigned m = 0; m < 3; m++) {
            char style[64];
            snprintf(style, sizeof style, "with xerrorbars pt %u ps 1.4 lw 1.5", method_pt[m]);
            acc_series(gp, !s && !m, figures_scenes[s], variant_name(ACC_DEPTHS + m), cols,
                       style, figures_scene_colour(figures_scenes[s]));
        }
    figures_cat(gp, "\n");
}

/* The key strip: scenes by colour, methods by point type. */
static void acc_plot_key(struct figures_text *gp)
{
    const char *titles[FIGURES_NSCENES + 3];
    char styles[FIGURES_NSCENES + 3][96];
    const char *sp[FIGURES_NSCENES + 3];
    for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
        titles[s] = figures_scenes[s];
        snprintf(styles[s], sizeof styles[s], "with linespoints lw 2 pt 7 lc rgb '%s'",
                 figures_scene_colour(figures_scenes[s]));
    }
    static const char *const mt[3] = {"fixed offset (depth 9)", "every ray (depth 9)",
                                      "watertight (depth 9)"};
    for (unsigned m = 0; m < 3; m++) {
        titles[FIGURES_NSCENES + m] = mt[m];
        snprintf(styles[FIGURES_NSCENES + m], sizeof styles[0],
                 "with points pt %u ps 1.4 lc rgb '#333333'", method_pt[m]);
    }
    for (unsigned k = 0; k < FIGURES_NSCENES + 3; k++)
        sp[k] = styles[k];
    figures_key_strip(gp, 0.06, titles, sp, FIGURES_NSCENES + 3);
}

/* 2x2: what each level buys (PSNR over depth), what it costs (time over
 * depth), both against each other (the cost of accuracy), and the methods'
 * cost and gain at depth 9. Times are ratios a round against the defaults
 * at depth 9, with their intervals, on linear axes. */
static void acc_plot_script(const struct figures_ctx *f, struct figures_text *gp)
{
    static const char *const buys[] = {"depth", "psnr_db", NULL};
    static const char *const costs[] = {"depth", "time_vs_depth9_median", "time_vs_depth9_lo",
                                        "time_vs_depth9_hi", NULL};
    static const char *const error_time[] = {"time_vs_depth9_median", "psnr_db",
                                             "time_vs_depth9_lo", "time_vs_depth9_hi", NULL};
    static const char *const methods[] = {"time_vs_base_median", "psnr_gain_db",
                                          "time_vs_base_lo", "time_vs_base_hi", NULL};
    figures_cat(gp, FIGURES_GP_CSV
                "on(s, v, c) = strcol('scene') eq s && strcol('variant') eq v ? column(c) : NaN\n"
                "set multiplot title 'Accuracy versus time: Uniform Grid, %ux%u, against "
                "Embree at depth 16 with every ray (PSNR capped at %.0f dB)' font ',12'\n"
                "set grid\nunset key\n",
                f->width, f->height, PSNR_CAP);
    figures_panel(gp, 2, 2, 0, 0.06, 0.07);
    figures_cat(gp, "set title 'what each level buys: image error over depth'\nset xlabel "
                    "'maximum recursion depth'\nset ylabel 'PSNR vs reference (dB)'\n"
                    "set xtics 1\n");
    acc_plot_depths(gp, buys, "with linespoints lw 2 pt 7");
    figures_panel(gp, 2, 2, 1, 0.06, 0.07);
    figures_cat(gp, "set title 'what each level costs: render time over depth'\nset ylabel "
                    "'time / time at depth 9 (95 %% interval)'\n");
    acc_plot_depths(gp, costs, "with yerrorlines lw 2 pt 7");
    figures_panel(gp, 2, 2, 2, 0.06, 0.07);
    figures_cat(gp, "set title 'the cost of accuracy: error against time (depth 0 to 9)'\n"
                    "set xlabel 'time / time at depth 9 (95 %% interval)'\nset ylabel "
                    "'PSNR vs reference (dB)'\nset xtics auto\n");
    acc_plot_depths(gp, error_time, "with xerrorlines lw 2 pt 7");
    figures_panel(gp, 2, 2, 3, 0.06, 0.07);
    figures_cat(gp, "set title 'each method at depth 9 against the defaults'\nset xlabel "
                    "'time / time of the defaults (95 %% interval)'\nset ylabel 'PSNR gained "
                    "(dB)'\nset arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2\n"
                    "set arrow 2 from graph 0, first 0 to graph 1, first 0 nohead dt 2\n"
                    "set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1\n");
    acc_plot_methods(gp, methods);
    acc_plot_key(gp);
    figures_cat(gp, "unset multiplot\n");
}

static enum err_status acc_plot(const struct figures_ctx *f, struct err *e)
{
    struct figures_text gp = {0};
    acc_plot_script(f, &gp);
    enum err_status st = gp.failed ? nomem(e)
                                   : results_plot(f->dir, "accuracy", "accuracy.csv",
                                                  figures_str(&gp), e);
    figures_text_free(&gp);
    return st;
}

/* What each step of accuracy costs, every tracer: a panel a scene, a
 * point a tracer (its colour) and method (defaults, watertight, fixed
 * offset: the point type) at depth 9, PSNR against render time over the
 * grid's defaults (a round each, 95 % interval). Each series is a
 * datablock of its own point. */
static void acc_tracers_script(const struct figures_ctx *f, const struct acc_state *a,
                               struct figures_text *gp)
{
    static const unsigned first[3] = {ACC_DEPTHS - 1, V_HGRID, V_BIH};
    static const unsigned watertight[3] = {V_WATERTIGHT, V_HGRID_WATERTIGHT, V_BIH_WATERTIGHT};
    static const unsigned fixed[3] = {V_FIXED, V_HGRID_FIXED, V_BIH_FIXED};
    static const char *const methods[3] = {"defaults", "watertight", "fixed offset"};
    static const unsigned pts[3] = {7, 9, 5};
    figures_cat(gp, "set termoption noenhanced\n");
    for (unsigned s = 0; s < FIGURES_NSCENES; s++)
        for (unsigned t = 0; t < 3; t++)
            for (unsigned m = 0; m < 3; m++) {
                unsigned v = m == 0 ? first[t] : m == 1 ? watertight[t] : fixed[t];
                const struct acc_entry *x = &a->rows[s * ACC_NVARIANTS + v];
                struct estimate r = paired_estimate(x->time_vs_depth9.v, x->time_vs_depth9.n);
                figures_cat(gp, "$p%u_%u_%u << EOD\n%.6g %.6g %.6g %.6g\nEOD\n", s, t, m,
                            r.median, x->r.psnr, r.lo, r.hi);
            }
    figures_cat(gp, "set multiplot title 'What accuracy costs: every tracer at depth 9, %ux%u, "
                    "against Embree at depth 16 with every ray (PSNR capped at %.0f dB)' font "
                    "',11'\nset grid\nunset key\nset xlabel 'time / grid defaults (95 %% "
                    "interval)'\nset ylabel 'PSNR (dB)'\nset offsets graph 0.08, graph 0.08, "
                    "graph 0.1, graph 0.1\n",
                f->width, f->height, PSNR_CAP);
    for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
        figures_panel(gp, 1, FIGURES_NSCENES, s, 0.07, 0.08);
        figures_cat(gp, "set title '%s'\n", figures_scenes[s]);
        for (unsigned t = 0; t < 3; t++)
            for (unsigned m = 0; m < 3; m++)
                figures_cat(gp, "%s $p%u_%u_%u using 1:2:3:4 with xerrorbars pt %u ps 1.5 lw 1.5 "
                                "lc rgb '%s' notitle",
                            t || m ? ", \\\n    " : "plot", s, t, m, pts[m],
                            figures_colour(acc_tracers[t]));
        figures_cat(gp, "\n");
    }
    const char *titles[6];
    char styles[6][96];
    const char *sp[6];
    for (unsigned t = 0; t < 3; t++) {
        titles[t] = acc_tracers[t];
        snprintf(styles[t], sizeof styles[t], "with points pt 7 ps 1.4 lc rgb '%s'",
                 figures_colour(acc_tracers[t]));
        titles[3 + t] = methods[t];
        snprintf(styles[3 + t], sizeof styles[3 + t], "with points pt %u ps 1.4 lc rgb "
                 "'#333333'", pts[t]);
    }
    for (unsigned k = 0; k < 6; k++)
        sp[k] = styles[k];
    figures_key_strip(gp, 0.07, titles, sp, 6);
    figures_cat(gp, "unset multiplot\n");
}

static enum err_status acc_tracers_plot(const struct figures_ctx *f, const struct acc_state *a,
                                        struct err *e)
{
    struct figures_text gp = {0};
    acc_tracers_script(f, a, &gp);
    enum err_status st = gp.failed ? nomem(e)
                                   : results_plot(f->dir, "accuracy_tracers", "accuracy.csv",
                                                  figures_str(&gp), e);
    figures_text_free(&gp);
    return st;
}

/* A per-round statistic for a table: "median [lo, hi]" with decimals and
 * unit after each number, or "-" if there are no rounds. */
static const char *est_text(const struct samples *s, int decimals, const char *unit, char *buf,
                            size_t size)
{
    if (!s->n) {
        snprintf(buf, size, "-");
        return buf;
    }
    struct estimate x = paired_estimate(s->v, s->n);
    snprintf(buf, size, "%.*f%s [%.*f, %.*f]", decimals, x.median, unit, decimals, x.lo,
             decimals, x.hi);
    return buf;
}

/* Scene s's rows: time and its intervals, what each step costs and buys. */
static void acc_table(struct report_section *r, const struct acc_state *a, unsigned s)
{
    fprintf(r->f, "**%s** (reference: %llu rays)\n\n| variant | depth | render ms [95 %% "
                  "interval] (rounds) | time / depth 9 | step: time | step: PSNR | rays | RMSE "
                  "| PSNR dB |\n|---|---|---|---|---|---|---|---|---|\n",
            figures_scenes[s], (unsigned long long)a->scenes[s].ref_rays);
    for (unsigned v = 0; v < ACC_NVARIANTS; v++) {
        const struct acc_entry *x = &a->rows[s * ACC_NVARIANTS + v];
        char ms[96], t9[96], tb[96], pb[16], gain[32];
        if (isfinite(x->psnr_gain_db))
            snprintf(gain, sizeof gain, "%+.2f dB", x->psnr_gain_db);
        else
            snprintf(gain, sizeof gain, "-");
        fprintf(r->f, "| %s | %u | %s (%u) | %s | %s | %s | %llu | %.5f | %s |\n", x->what,
                x->r.depth, est_text(&x->r.ms, 1, "", ms, sizeof ms), x->r.ms.n,
                est_text(&x->time_vs_depth9, 3, "", t9, sizeof t9),
                est_text(&x->time_vs_base, 3, "", tb, sizeof tb), gain,
                (unsigned long long)x->r.rays, x->rmse, psnr_text(x->r.psnr, pb, sizeof pb));
    }
    fputs("\n", r->f);
}

/* What accuracy costs, scene by scene: the depth that reaches 40 dB and
 * its share of depth 9's time, and the methods' time ratios. */
static void acc_why_costs(const struct acc_state *a, struct figures_text *why)
{
    for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
        const struct acc_entry *rows = &a->rows[s * ACC_NVARIANTS];
        unsigned d = 0;
        while (d < ACC_DEPTHS && rows[d].r.psnr < 40)
            d++;
        char t[96];
        if (d == ACC_DEPTHS)
            figures_cat(why, "%s stays below 40 dB up to depth 9", figures_scenes[s]);
        else
            figures_cat(why, "%s reaches 40 dB at depth %u, in %s of depth 9's time",
                        figures_scenes[s], d,
                        est_text(&rows[d].time_vs_depth9, 2, "", t, sizeof t));
        figures_cat(why, "; at depth 9 every ray takes %s the time for %+.2f dB, ",
                    est_text(&rows[V_ALLRAYS].time_vs_base, 2, "x", t, sizeof t),
                    rows[V_ALLRAYS].psnr_gain_db);
        char th[96], tb[96];
        figures_cat(why, "the watertight test %s for %+.2f dB (hgrid %s, bih %s). ",
                    est_text(&rows[V_WATERTIGHT].time_vs_base, 2, "x", t, sizeof t),
                    rows[V_WATERTIGHT].psnr_gain_db,
                    est_text(&rows[V_HGRID_WATERTIGHT].time_vs_base, 2, "x", th, sizeof th),
                    est_text(&rows[V_BIH_WATERTIGHT].time_vs_base, 2, "x", tb, sizeof tb));
    }
}

/* A decided verdict that is not a full hold. */
static bool fell_short(enum report_verdict v) { return v == REPORT_PARTLY || v == REPORT_NOT; }

/* The scene's row where method v at depth 9 gains the most PSNR (most:
 * else the least) over the defaults. */
static const struct acc_entry *acc_extreme(const struct acc_state *a, unsigned v, bool most)
{
    const struct acc_entry *best = &a->rows[v];
    for (unsigned s = 1; s < FIGURES_NSCENES; s++) {
        const struct acc_entry *x = &a->rows[s * ACC_NVARIANTS + v];
        if (most ? x->psnr_gain_db > best->psnr_gain_db : x->psnr_gain_db < best->psnr_gain_db)
            best = x;
    }
    return best;
}

/* What tracing every ray buys, as numbers: the gain in dB and the errors
 * it is between (one 8-bit step is 1/255 = 0.0039). */
static void acc_why_cut(const struct acc_state *a, enum report_verdict cut,
                        struct figures_text *why)
{
    const struct acc_entry *x = acc_extreme(a, V_ALLRAYS, true);
    const struct acc_entry *d9 = &a->rows[x->scene_index * ACC_NVARIANTS + ACC_DEPTHS - 1];
    char t[96];
    if (cut == REPORT_HOLDS)
        figures_cat(why, "Tracing every ray gains at most %+.2f dB (%s), so the 1/512 cut-off "
                         "loses nothing visible and saves that time. ",
                    x->psnr_gain_db, x->r.scene);
    else if (fell_short(cut))
        figures_cat(why, "Tracing every ray still gains %+.2f dB on %s, at %s the time; its "
                         "RMSE against the reference goes from %.5f to %.5f (one 8-bit step is "
                         "0.0039). ",
                    x->psnr_gain_db, x->r.scene,
                    est_text(&x->time_vs_base, 2, "x", t, sizeof t), d9->rmse, x->rmse);
}

/* Why, from the verdicts and what each bit of accuracy costs. */
static void acc_why(const struct acc_state *a, const struct report_claim *c, unsigned nc,
                    struct figures_text *why)
{
    enum report_verdict depth = verdict_of(c, nc, "past depth 4"),
                        offset = verdict_of(c, nc, "scaled offset");
    if (depth == REPORT_HOLDS)
        figures_cat(why, "Each level adds fewer and weaker rays, so the error falls fast over "
                         "the first levels and then flattens while the time still grows. ");
    else if (fell_short(depth))
        figures_cat(why, "On spherebox the mirror spheres keep reflecting each other, so "
                         "levels past 4 still change the image. ");
    acc_why_cut(a, verdict_of(c, nc, "weight cut-off"), why);
    const struct acc_entry *fixed = acc_extreme(a, V_FIXED, offset != REPORT_HOLDS);
    const struct acc_entry *scaled =
        &a->rows[fixed->scene_index * ACC_NVARIANTS + ACC_DEPTHS - 1];
    if (offset == REPORT_HOLDS)
        figures_cat(why, "The fixed offset loses up to %.2f dB (%s) against the scaled one%s. ",
                    -fixed->psnr_gain_db, fixed->r.scene,
                    scaled->r.psnr >= PSNR_CAP ? ", whose PSNR is at the cap: more, uncapped"
                                               : "");
    else if (fell_short(offset))
        figures_cat(why, "The fixed offset gains %+.2f dB on %s over the scaled one. ",
                    fixed->psnr_gain_db, fixed->r.scene);
    acc_why_costs(a, why);
}

static enum err_status acc_report(struct figures_ctx *f, const struct acc_state *a,
                                  const struct report_claim *c, unsigned nc, struct err *e)
{
    struct figures_text why = {0};
    acc_why(a, c, nc, &why);
    if (why.failed) {
        figures_text_free(&why);
        return nomem(e);
    }
    char run_line[640];
    figures_run_line(f, "grid, hgrid and bih against Embree at depth 16, min-weight 0", run_line,
                     sizeof run_line);
    struct report_section r;
    enum err_status st = report_begin(&r, f->dir, "accuracy",
                                      "Accuracy versus time: image error and render time over "
                                      "depth",
                                      run_line, e);
    if (st == ERR_OK) {
        report_quote(&r, "§4.3",
                     "only a small fraction of rays is active in the third and following "
                     "recursions [...] The few additional rays don't influence the rendering "
                     "very much.");
        fprintf(r.f, "Beyond the paper: how much each level of recursion costs (render time) "
                     "and buys (image error). The reference is each scene rendered by Embree at "
                     "depth %u with every ray (min-weight 0); the Uniform Grid renders depths "
                     "0..9 with the defaults (offset scaled to the hit point, rays weaker than "
                     "1/512 not spawned, Moller-Trumbore), and at depth 9 one method changed at "
                     "a time; hgrid and bih render depth 9 with the defaults, the watertight "
                     "test and the fixed offset. All points of a scene are timed in the same interleaved rounds, "
                     "so each time ratio is one per round, shown as its median with the 95 %% "
                     "interval. It renders at %ux%u, every render and the reference alike: "
                     "a full run halves the paper's size here, since this study has the most "
                     "renders of any and is ours, not the paper's.\n\n",
                ACC_REF_DEPTH, f->width, f->height);
        report_image(&r, "accuracy.png", "Accuracy versus time");
        fprintf(r.f, "Every tracer at depth 9 with each method (ours): the grid, hgrid and "
                     "bih share one triangle intersector, so a method costs each what its "
                     "traversal adds.\n\n");
        report_image(&r, "accuracy_tracers.png", "What accuracy costs, every tracer");
        for (unsigned s = 0; s < FIGURES_NSCENES; s++)
            acc_table(&r, a, s);
        fprintf(r.f, "\"time / depth 9\" is each render's time over the defaults' at depth 9, "
                     "a round each; \"step\" compares each depth with the one below it, and "
                     "each method with the defaults at depth 9: what that bit of accuracy "
                     "costs in time and buys in PSNR.\n\n");
        report_claims(&r, c, nc, figures_str(&why));
        static const char *const files[] = {"accuracy.csv", "accuracy.json", "accuracy.png",
                                            "accuracy.svg", "accuracy_tracers.png",
                                            "accuracy_tracers.svg"};
        report_files(&r, files, NCOLS(files));
        st = report_end(&r, e);
    }
    figures_text_free(&why);
    return st;
}

/* The accuracy study is ours, not the paper's, and its renders are the
 * run's largest share: unless the size was given, it renders at half the
 * run's width and height while those exceed ACC_MAX_W x ACC_MAX_H (640x512
 * for the paper's 1280x1024), which keeps a full run within 15 minutes.
 * Its errors and time ratios compare renders of that one size. */
#define ACC_MAX_W 640
#define ACC_MAX_H 512

enum err_status figures_accuracy(struct figures_ctx *f, struct err *e)
{
    struct acc_state *a = calloc(1, sizeof *a);
    if (!a)
        return nomem(e);
    const uint32_t run_w = f->width, run_h = f->height;
    if (!f->cli->render.width && !f->cli->render.height)
        while (f->width > ACC_MAX_W || f->height > ACC_MAX_H) {
            f->width /= 2;
            f->height /= 2;
        }
    figures_begin(f, FIGURES_NSCENES * (1 + figures_time_steps(f, ACC_NVARIANTS)));
    enum err_status st = ERR_OK;
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++)
        st = acc_measure_scene(f, a, s, e);
    struct report_claim c[JUDGE_MAX_CLAIMS];
    unsigned nc = 0;
    if (st == ERR_OK)
        st = figures_decide(f, a->pts, ACC_NROWS, acc_judge, a, c, &nc, e);
    for (unsigned s = 0; s < FIGURES_NSCENES; s++)
        acc_teardown(&a->scenes[s]); /* every round is in: free the scenes before writing */
    if (st == ERR_OK)
        st = acc_steps(a, e);
    if (st == ERR_OK)
        st = acc_emit(f, a, e);
    if (st == ERR_OK)
        st = acc_plot(f, e);
    if (st == ERR_OK)
        st = acc_tracers_plot(f, a, e);
    if (st == ERR_OK)
        st = acc_report(f, a, c, nc, e);
    acc_free(a);
    f->width = run_w;
    f->height = run_h;
    return st;
}
