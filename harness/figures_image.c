/* The image figures of rtbench figures: reference images of every scene by
 * every tracer with their differences to Embree's, Fig. 7 (spherebox at
 * depths 0, 1, 2 and 9) and the accuracy-versus-time study (image error
 * against a depth-16 all-rays reference, and render time, over depth and
 * over the intersection and offset methods). Errors are OpenImageIO's
 * compare over RGB clamped to [0, 1], the range a PNG shows. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/figures.h"
#include "harness/img.h"
#include "harness/results.h"
#include "scenes/scene.h"

#define IMAGES_DEPTH 9
/* Difference images are |a - b| times this gain, so one 8-bit step shows. */
#define DIFF_GAIN 16.0
/* A pixel differs visibly when a channel is off by more than one 8-bit step. */
#define VISIBLE (1.0 / 255.0)
/* PSNR is capped here in CSV and plots (identical images are infinite), and
 * tables show the cap as ">= 100". */
#define PSNR_CAP 100.0

#define FIG7_SCENE "spherebox"
#define FIG7_TRACER "grid"

#define ACC_REF_DEPTH 16
#define ACC_DEPTHS 10 /* 0 .. 9 */
#define ACC_NVARIANTS (ACC_DEPTHS + 3)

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

/* Images kept in results/ other than the Embree references are stored at
 * most this wide (halved as often as needed), so a full run's results stay
 * a few megabytes; every metric is computed on the full-size render. */
#define STORED_MAX_WIDTH 320u

/* Writes im to dir/name; full: at its size (the reference images), else
 * halved until at most STORED_MAX_WIDTH wide. */
static enum err_status write_img(const char *dir, const char *name, const struct img *im,
                                 bool full, struct err *e)
{
    char path[1400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    uint32_t w = im->width, h = im->height;
    while (!full && w > STORED_MAX_WIDTH && h > 1) {
        w /= 2;
        h /= 2;
    }
    if (w == im->width)
        return img_write(path, im->pixels, im->width, im->height, im->channels, e);
    struct img small;
    enum err_status st = img_resize(im, w, h, &small, e);
    if (st == ERR_OK)
        st = img_write(path, small.pixels, small.width, small.height, small.channels, e);
    img_free(&small);
    return st;
}

/* ---- reference images -------------------------------------------------- */

struct image_cmp {
    struct img_diff d;
    uint64_t rays;
};

enum err_status figures_images(struct figures_ctx *f, struct err *e)
{
    char dir[1100];
    snprintf(dir, sizeof dir, "%s/images", f->dir);
    enum err_status st = results_mkdir(dir, e);
    struct image_cmp cmp[FIGURES_NSCENES][FIGURES_NTRACERS];
    memset(cmp, 0, sizeof cmp);
    figures_begin(f, FIGURES_NSCENES * FIGURES_NTRACERS);
    /* Embree (index 3) is the reference every other image is held against. */
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++) {
        struct run_setup ref;
        struct img ref_img = {0};
        st = run_setup(figures_scenes[s], NULL, "embree", &f->cli->desc, &ref, e);
        struct render_opts o = figures_opts(f, IMAGES_DEPTH);
        if (st == ERR_OK)
            st = render_image(f, &ref, &o, &ref_img, &cmp[s][3].rays, NULL, e);
        figures_step(f, "embree");
        char name[256];
        snprintf(name, sizeof name, "%s_embree.png", figures_scenes[s]);
        if (st == ERR_OK)
            st = write_img(dir, name, &ref_img, true, e);
        for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
            if (t == 3)
                continue;
            struct run_setup x;
            struct img im = {0}, diff = {0};
            st = run_setup_same_scene(&ref, figures_tracers[t], &f->cli->desc, &x, e);
            if (st == ERR_OK)
                st = render_image(f, &x, &o, &im, &cmp[s][t].rays, NULL, e);
            figures_step(f, figures_tracers[t]);
            snprintf(name, sizeof name, "%s_%s.png", figures_scenes[s], figures_tracers[t]);
            if (st == ERR_OK)
                st = write_img(dir, name, &im, false, e);
            if (st == ERR_OK)
                st = img_compare(&im, &ref_img, VISIBLE, &cmp[s][t].d, e);
            if (st == ERR_OK)
                st = img_difference(&im, &ref_img, (float)DIFF_GAIN, &diff, e);
            snprintf(name, sizeof name, "%s_%s_diff_x%.0f.png", figures_scenes[s],
                     figures_tracers[t], DIFF_GAIN);
            if (st == ERR_OK)
                st = write_img(dir, name, &diff, false, e);
            img_free(&im);
            img_free(&diff);
            run_teardown(&x);
        }
        img_free(&ref_img);
        run_teardown(&ref);
    }
    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(&csv, f->dir, "images_compare.csv",
                              "scene,tracer,label,width,height,depth,rays,rays_embree,rmse,"
                              "psnr_db,max_error,pixels_over_1_255,share_over_1_255,image,"
                              "difference_image",
                              e);
    cJSON *j = figures_json(f, "images", "every scene by every tracer at depth 9, compared "
                                         "with Embree's image (RGB clamped to [0, 1])");
    cJSON_AddNumberToObject(j, "depth", IMAGES_DEPTH);
    cJSON_AddNumberToObject(j, "difference_gain", DIFF_GAIN);
    cJSON *rows = cJSON_AddArrayToObject(j, "rows");
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++)
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
            if (t == 3)
                continue;
            const struct image_cmp *c = &cmp[s][t];
            fprintf(csv.f,
                    "%s,%s,%s,%u,%u,%u,%llu,%llu,%.6g,%.3f,%.6g,%llu,%.6f,images/%s_%s.png,"
                    "images/%s_%s_diff_x%.0f.png\n",
                    figures_scenes[s], figures_tracers[t], figures_label(figures_tracers[t]),
                    f->width, f->height, IMAGES_DEPTH, (unsigned long long)c->rays,
                    (unsigned long long)cmp[s][3].rays, c->d.rmse, psnr_capped(c->d.psnr),
                    c->d.max_error, (unsigned long long)c->d.pixels_over, share_over(&c->d),
                    figures_scenes[s], figures_tracers[t], figures_scenes[s],
                    figures_tracers[t], DIFF_GAIN);
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "scene", figures_scenes[s]);
            cJSON_AddStringToObject(o, "tracer", figures_tracers[t]);
            cJSON_AddNumberToObject(o, "rays", (double)c->rays);
            cJSON_AddNumberToObject(o, "rays_embree", (double)cmp[s][3].rays);
            cJSON_AddNumberToObject(o, "rmse", c->d.rmse);
            cJSON_AddNumberToObject(o, "psnr_db", psnr_capped(c->d.psnr));
            cJSON_AddNumberToObject(o, "max_error", c->d.max_error);
            cJSON_AddNumberToObject(o, "pixels_over_1_255", (double)c->d.pixels_over);
            cJSON_AddItemToArray(rows, o);
        }
    if (st == ERR_OK)
        st = results_close(&csv, e);
    if (st == ERR_OK)
        st = results_json_write(f->dir, "images_compare.json", j, e);
    cJSON_Delete(j);
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640], extra[64];
        snprintf(extra, sizeof extra, "depth %u, single renders", IMAGES_DEPTH);
        figures_run_line(f, extra, run_line, sizeof run_line);
        st = report_begin(&r, f->dir, "images", "Reference images of every scene by every tracer",
                          run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§4, Fig. 4 and 7",
                     "Different scenes ray traced with a 1280*1024 pixel resolution.");
        fprintf(r.f, "Shading is one module shared by every tracer, so images should differ "
                     "only where the tracers' intersections differ. Each tracer's image is "
                     "compared with Embree's (single rays) over RGB clamped to [0, 1]; "
                     "difference images show |tracer - Embree| x %.0f (one 8-bit step becomes "
                     "16 steps).\n\n",
                DIFF_GAIN);
        fprintf(r.f, "| scene |");
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            fprintf(r.f, " %s |", figures_label(figures_tracers[t]));
        fprintf(r.f, "\n|---|---|---|---|---|---|\n");
        for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
            fprintf(r.f, "| %s |", figures_scenes[s]);
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
                fprintf(r.f, " <img src=\"images/%s_%s.png\" width=\"170\"> |",
                        figures_scenes[s], figures_tracers[t]);
            fprintf(r.f, "\n| difference x%.0f |", DIFF_GAIN);
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
                if (t == 3)
                    fprintf(r.f, " (reference) |");
                else
                    fprintf(r.f, " <img src=\"images/%s_%s_diff_x%.0f.png\" width=\"170\"> |",
                            figures_scenes[s], figures_tracers[t], DIFF_GAIN);
            fprintf(r.f, "\n");
        }
        fprintf(r.f, "\n| scene | tracer | RMSE | PSNR dB | max error | pixels off by > 1/255 "
                     "| rays (Embree) |\n|---|---|---|---|---|---|---|\n");
        double worst_psnr = PSNR_CAP, worst_share = 0;
        for (unsigned s = 0; s < FIGURES_NSCENES; s++)
            for (unsigned t = 0; t < FIGURES_NTRACERS; t++) {
                if (t == 3)
                    continue;
                const struct image_cmp *c = &cmp[s][t];
                worst_psnr = fmin(worst_psnr, psnr_capped(c->d.psnr));
                worst_share = fmax(worst_share, share_over(&c->d));
                char pb[16];
                fprintf(r.f, "| %s | %s | %.5f | %s | %.3f | %.3f %% | %llu (%llu) |\n",
                        figures_scenes[s], figures_label(figures_tracers[t]), c->d.rmse,
                        psnr_text(c->d.psnr, pb, sizeof pb), c->d.max_error,
                        100 * share_over(&c->d),
                        (unsigned long long)c->rays, (unsigned long long)cmp[s][3].rays);
            }
        fputs("\n", r.f);
        struct report_claim c;
        report_claim_set(&c,
              worst_psnr >= 40 && worst_share <= 0.01 ? REPORT_HOLDS
              : worst_psnr >= 30 ? REPORT_PARTLY : REPORT_NOT,
              "every tracer renders the same images (shared shading; only intersections "
              "differ)",
              "holds if every image is >= 40 dB PSNR from Embree's with <= 1 % of pixels off "
              "by more than 1/255; partly if all >= 30 dB",
              "worst PSNR %.1f dB, worst share of visibly different pixels %.3f %%", worst_psnr,
              100 * worst_share);
        report_claims(&r, &c, 1,
                      "Remaining differences come from rays that hit a different triangle at a "
                      "shared edge or graze a surface, and from the secondary rays those "
                      "spawn; the difference images show where.");
        static const char *const files[] = {"images_compare.csv", "images_compare.json",
                                            "images/"};
        report_files(&r, files, 3);
        st = report_end(&r, e);
    }
    return st;
}

/* ---- Fig. 7 ------------------------------------------------------------ */

enum err_status figures_fig7(struct figures_ctx *f, struct err *e)
{
    static const unsigned depths[] = {0, 1, 2, 3, 9}; /* 3: the paper's "from 3 to 9" */
    enum { ND = sizeof depths / sizeof depths[0] };
    char dir[1100];
    snprintf(dir, sizeof dir, "%s/images", f->dir);
    enum err_status st = results_mkdir(dir, e);
    struct img im[ND];
    struct img_diff d[ND];
    uint64_t rays[ND];
    memset(im, 0, sizeof im);
    memset(d, 0, sizeof d);
    struct run_setup s;
    if (st == ERR_OK)
        st = run_setup(FIG7_SCENE, NULL, FIG7_TRACER, &f->cli->desc, &s, e);
    else
        memset(&s, 0, sizeof s);
    figures_begin(f, ND);
    for (unsigned i = 0; st == ERR_OK && i < ND; i++) {
        struct render_opts o = figures_opts(f, depths[i]);
        st = render_image(f, &s, &o, &im[i], &rays[i], NULL, e);
        char name[128];
        snprintf(name, sizeof name, "fig7_spherebox_depth%u.png", depths[i]);
        if (st == ERR_OK)
            st = write_img(dir, name, &im[i], false, e);
        figures_step(f, name);
    }
    for (unsigned i = 0; st == ERR_OK && i < ND; i++)
        st = img_compare(&im[i], &im[ND - 1], VISIBLE, &d[i], e);
    run_teardown(&s);
    for (unsigned i = 0; i < ND; i++)
        img_free(&im[i]);
    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(&csv, f->dir, "fig7_spherebox_depths.csv",
                              "depth,image,rays,rmse_vs_depth9,psnr_vs_depth9_db,max_error,"
                              "pixels_over_1_255,share_over_1_255",
                              e);
    cJSON *j = figures_json(f, "fig7", "spherebox by the uniform grid at depths 0, 1, 2, 3, 9, "
                                       "each compared with the depth-9 image");
    cJSON *rows = cJSON_AddArrayToObject(j, "rows");
    for (unsigned i = 0; st == ERR_OK && i < ND; i++) {
        fprintf(csv.f, "%u,images/fig7_spherebox_depth%u.png,%llu,%.6g,%.3f,%.6g,%llu,%.6f\n",
                depths[i], depths[i], (unsigned long long)rays[i], d[i].rmse,
                psnr_capped(d[i].psnr), d[i].max_error, (unsigned long long)d[i].pixels_over,
                share_over(&d[i]));
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "depth", depths[i]);
        cJSON_AddNumberToObject(o, "rays", (double)rays[i]);
        cJSON_AddNumberToObject(o, "rmse_vs_depth9", d[i].rmse);
        cJSON_AddNumberToObject(o, "psnr_vs_depth9_db", psnr_capped(d[i].psnr));
        cJSON_AddNumberToObject(o, "share_over_1_255", share_over(&d[i]));
        cJSON_AddItemToArray(rows, o);
    }
    if (st == ERR_OK)
        st = results_close(&csv, e);
    if (st == ERR_OK)
        st = results_json_write(f->dir, "fig7_spherebox_depths.json", j, e);
    cJSON_Delete(j);
    if (st == ERR_OK) {
        /* A 2x2 montage of depths 0, 1, 2 and 9, each panel titled. */
        static const unsigned shown[4] = {0, 1, 2, 4};
        struct figures_text gp = {0};
        figures_cat(&gp, "set termoption noenhanced\n"
                         "set multiplot title 'Fig. 7: spherebox (Uniform Grid), "
                         "%ux%u, at recursion depth 0 (ray casting), 1, 2 and 9' font ',12'\n"
                         "unset key\nunset tics\nunset border\nset size ratio -1\n"
                         "set lmargin 1\nset rmargin 1\nset tmargin 2\nset bmargin 1\n",
                    f->width, f->height);
        for (unsigned k = 0; k < 4; k++) {
            unsigned i = shown[k];
            char psnr[48];
            if (i == ND - 1)
                snprintf(psnr, sizeof psnr, "the reference");
            else {
                char pb[16];
                snprintf(psnr, sizeof psnr, "%s dB vs depth 9",
                         psnr_text(d[i].psnr, pb, sizeof pb));
            }
            figures_panel(&gp, 2, 2, k, 0.06, 0.0);
            figures_cat(&gp, "set title 'depth %u%s: %llu rays, %s'\n", depths[i],
                        depths[i] == 0 ? " (ray casting)" : "", (unsigned long long)rays[i],
                        psnr);
            figures_cat(&gp, "plot 'images/fig7_spherebox_depth%u.png' binary filetype=png "
                             "with rgbimage\n",
                        depths[i]);
        }
        figures_cat(&gp, "unset multiplot\n");
        st = gp.failed ? nomem(e)
                       : results_plot(f->dir, "fig7_spherebox_depths",
                                      "fig7_spherebox_depths.csv", figures_str(&gp), e);
        figures_text_free(&gp);
    }
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640];
        figures_run_line(f, "scene spherebox, Uniform Grid, single renders", run_line,
                         sizeof run_line);
        st = report_begin(&r, f->dir, "fig7",
                          "Fig. 7: spherebox at recursion depth 0, 1, 2 and 9", run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§4.3, Fig. 7",
                     "The differences of the recursion depths from 3 to 9 are only hardly "
                     "noticeable. [...] The difference in the images of depths 2 and 9 is very "
                     "small, only a small fraction of rays is active in the third and following "
                     "recursions");
        report_image(&r, "fig7_spherebox_depths.png", "Fig. 7");
        fprintf(r.f, "| depth | rays | RMSE vs depth 9 | PSNR vs depth 9 | pixels off by > "
                     "1/255 |\n|---|---|---|---|---|\n");
        char pb[16];
        for (unsigned i = 0; i < ND; i++)
            fprintf(r.f, "| %u | %llu | %.5f | %s dB | %.2f %% |\n", depths[i],
                    (unsigned long long)rays[i], d[i].rmse,
                    psnr_text(d[i].psnr, pb, sizeof pb),
                    100 * share_over(&d[i]));
        fputs("\n", r.f);
        double p3 = psnr_capped(d[3].psnr), p2 = psnr_capped(d[2].psnr);
        struct report_claim c[2];
        report_claim_set(&c[0], p3 >= 40 ? REPORT_HOLDS : p3 >= 30 ? REPORT_PARTLY : REPORT_NOT,
              "depths 3 to 9 differ hardly noticeably",
              "PSNR of depth 3 against depth 9: holds if >= 40 dB (visually lossless), partly "
              "if >= 30 dB",
              "%.1f dB, %.2f %% of pixels off by > 1/255", p3, 100 * share_over(&d[3]));
        report_claim_set(&c[1], p2 >= 30 ? REPORT_HOLDS : p2 >= 25 ? REPORT_PARTLY : REPORT_NOT,
              "the difference of depths 2 and 9 is very small",
              "PSNR of depth 2 against depth 9: holds if >= 30 dB, partly if >= 25 dB",
              "%.1f dB, %.2f %% of pixels off by > 1/255", p2, 100 * share_over(&d[2]));
        char why[400];
        snprintf(why, sizeof why,
                 "Depth 3 adds %.1f %% rays over depth 2 and depth 9 another %.1f %% over "
                 "depth 3; most mirror paths end on a wall or fall below the 1/512 weight "
                 "cut-off within a few bounces.",
                 100 * (figures_ratio((double)rays[3], (double)rays[2]) - 1),
                 100 * (figures_ratio((double)rays[4], (double)rays[3]) - 1));
        report_claims(&r, c, 2, why);
        static const char *const files[] = {"fig7_spherebox_depths.csv",
                                            "fig7_spherebox_depths.json",
                                            "fig7_spherebox_depths.png",
                                            "fig7_spherebox_depths.svg"};
        report_files(&r, files, 4);
        st = report_end(&r, e);
    }
    return st;
}

/* ---- accuracy versus time ---------------------------------------------- */

/* The variants of a scene: depth 0..9 with the defaults, then at depth 9
 * one change each. */
enum { V_FIXED = ACC_DEPTHS, V_ALLRAYS, V_WATERTIGHT };

struct acc_row {
    struct stats render;
    uint64_t rays;
    struct img_diff d;
};

static const char *variant_name(unsigned v)
{
    return v < ACC_DEPTHS ? "default" : v == V_FIXED ? "offset_fixed"
                                      : v == V_ALLRAYS ? "all_rays" : "watertight";
}

static const char *variant_text(unsigned v)
{
    return v < ACC_DEPTHS ? "defaults"
           : v == V_FIXED ? "fixed offset (1e-4) instead of scaled"
           : v == V_ALLRAYS ? "every ray (min-weight 0) instead of 1/512"
                            : "watertight triangle test instead of Moller-Trumbore";
}

enum err_status figures_accuracy(struct figures_ctx *f, struct err *e)
{
    struct acc_row(*res)[ACC_NVARIANTS] = calloc(FIGURES_NSCENES, sizeof *res);
    if (!res)
        return nomem(e);
    uint64_t ref_rays[FIGURES_NSCENES] = {0};
    double ref_ms[FIGURES_NSCENES] = {0};
    figures_begin(f, FIGURES_NSCENES * (1 + ACC_NVARIANTS * (f->warmup + f->repeats_slow)));
    enum err_status st = ERR_OK;
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++) {
        struct run_setup ref, grid, wt;
        memset(&grid, 0, sizeof grid);
        memset(&wt, 0, sizeof wt);
        struct img ref_img = {0};
        st = run_setup(figures_scenes[s], NULL, "embree", &f->cli->desc, &ref, e);
        struct render_opts ro = figures_opts(f, ACC_REF_DEPTH);
        ro.shade.min_weight = -1.0f; /* every ray */
        if (st == ERR_OK)
            st = render_image(f, &ref, &ro, &ref_img, &ref_rays[s], &ref_ms[s], e);
        figures_step(f, "reference (Embree, depth 16, every ray)");
        struct tracer_desc wd = f->cli->desc;
        wd.watertight = true;
        if (st == ERR_OK)
            st = run_setup_same_scene(&ref, "grid", &f->cli->desc, &grid, e);
        if (st == ERR_OK)
            st = run_setup_same_scene(&ref, "grid", &wd, &wt, e);
        struct figures_point pts[ACC_NVARIANTS];
        char labels[ACC_NVARIANTS][80];
        memset(pts, 0, sizeof pts);
        for (unsigned v = 0; v < ACC_NVARIANTS; v++) {
            pts[v].opts = figures_opts(f, v < ACC_DEPTHS ? v : ACC_DEPTHS - 1);
            pts[v].setup = v == V_WATERTIGHT ? &wt : &grid;
            pts[v].keep_image = true;
            if (v == V_FIXED)
                pts[v].opts.shade.offset = OFFSET_FIXED;
            if (v == V_ALLRAYS)
                pts[v].opts.shade.min_weight = -1.0f;
            snprintf(labels[v], sizeof labels[v], "%s depth %u %s", figures_scenes[s],
                     pts[v].opts.shade.max_depth, variant_name(v));
            pts[v].label = labels[v];
        }
        if (st == ERR_OK)
            st = figures_time(f, pts, ACC_NVARIANTS, f->repeats_slow, e);
        for (unsigned v = 0; st == ERR_OK && v < ACC_NVARIANTS; v++) {
            res[s][v].render = pts[v].render;
            res[s][v].rays = pts[v].ctr.rays;
            st = img_compare(&pts[v].image, &ref_img, VISIBLE, &res[s][v].d, e);
        }
        for (unsigned v = 0; v < ACC_NVARIANTS; v++)
            figures_point_free(&pts[v]);
        img_free(&ref_img);
        run_teardown(&wt);
        run_teardown(&grid);
        run_teardown(&ref);
    }
    struct results_file csv;
    if (st == ERR_OK)
        st = results_csv_open(&csv, f->dir, "accuracy.csv",
                              "scene,scene_index,variant,depth,render_ms,render_ms_q1,"
                              "render_ms_q3,render_ms_min,render_ms_max,repeats,rays,rmse,"
                              "psnr_db,max_error,share_over_1_255,time_vs_depth9_pct,"
                              "psnr_vs_depth9_db",
                              e);
    cJSON *j = figures_json(f, "accuracy",
                            "image error against Embree at depth 16 with every ray, and render "
                            "time, of the Uniform Grid over depth 0..9 and over methods");
    cJSON_AddNumberToObject(j, "reference_depth", ACC_REF_DEPTH);
    cJSON_AddStringToObject(j, "reference", "embree, min-weight 0 (every ray)");
    cJSON *rows = cJSON_AddArrayToObject(j, "rows");
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++) {
        cJSON *rj = cJSON_CreateObject();
        cJSON_AddStringToObject(rj, "scene", figures_scenes[s]);
        cJSON_AddNumberToObject(rj, "reference_rays", (double)ref_rays[s]);
        cJSON_AddNumberToObject(rj, "reference_ms", ref_ms[s]);
        cJSON *vs = cJSON_AddArrayToObject(rj, "variants");
        cJSON_AddItemToArray(rows, rj);
        const struct acc_row *d9 = &res[s][ACC_DEPTHS - 1];
        for (unsigned v = 0; v < ACC_NVARIANTS; v++) {
            const struct acc_row *a = &res[s][v];
            unsigned depth = v < ACC_DEPTHS ? v : ACC_DEPTHS - 1;
            fprintf(csv.f, "%s,%u,%s,%u,", figures_scenes[s], s, variant_name(v), depth);
            fprintf(csv.f, "%.3f,%.3f,%.3f,%.3f,%.3f,%u", a->render.median, a->render.q1,
                    a->render.q3, a->render.min, a->render.max, a->render.n);
            fprintf(csv.f, ",%llu,%.6g,%.3f,%.6g,%.6f,%.2f,%.3f\n", (unsigned long long)a->rays,
                    a->d.rmse, psnr_capped(a->d.psnr), a->d.max_error, share_over(&a->d),
                    100 * (figures_ratio(a->render.median, d9->render.median) - 1),
                    psnr_capped(a->d.psnr) - psnr_capped(d9->d.psnr));
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "variant", variant_name(v));
            cJSON_AddStringToObject(o, "what", variant_text(v));
            cJSON_AddNumberToObject(o, "depth", depth);
            cJSON_AddItemToObject(o, "render_ms", stats_json(&a->render));
            cJSON_AddNumberToObject(o, "rays", (double)a->rays);
            cJSON_AddNumberToObject(o, "rmse", a->d.rmse);
            cJSON_AddNumberToObject(o, "psnr_db", psnr_capped(a->d.psnr));
            cJSON_AddNumberToObject(o, "share_over_1_255", share_over(&a->d));
            cJSON_AddItemToArray(vs, o);
        }
    }
    if (st == ERR_OK)
        st = results_close(&csv, e);
    if (st == ERR_OK)
        st = results_json_write(f->dir, "accuracy.json", j, e);
    cJSON_Delete(j);
    static const char *const scene_colours[FIGURES_NSCENES] = {"#1f77b4", "#2ca02c", "#d62728"};
    if (st == ERR_OK) {
        struct figures_text gp = {0};
        figures_cat(&gp,
                    FIGURES_GP_CSV
                    "set multiplot layout 2,2 title 'Accuracy versus time: Uniform Grid, "
                    "%ux%u, against Embree at depth 16 with every ray' font ',12'\n"
                    "set grid\nset key font ',9'\n",
                    f->width, f->height);
        static const struct {
            const char *x, *y, *title, *xlabel, *ylabel, *extra;
        } panels[3] = {
            {"depth", "psnr_db", "image error over depth (PSNR capped at 100 dB)",
             "maximum recursion depth",
             "PSNR vs reference (dB)", "set xtics 1\nset key bottom right\n"},
            {"depth", "render_ms", "render time over depth", "maximum recursion depth",
             "render time (ms, log scale)", "set logscale y\nset key bottom right\n"},
            {"render_ms", "psnr_db", "accuracy versus time (points: depth 0..9)",
             "render time (ms, log scale)", "PSNR vs reference (dB)",
             "unset logscale y\nset logscale x\nset xtics auto\nset key top left Left reverse\n"},
        };
        for (unsigned p = 0; p < 3; p++) {
            figures_cat(&gp, "set title '%s'\nset xlabel '%s'\nset ylabel '%s'\n%splot ",
                        panels[p].title, panels[p].xlabel, panels[p].ylabel, panels[p].extra);
            for (unsigned s = 0; s < FIGURES_NSCENES; s++)
                figures_cat(&gp,
                            "%sdatafile using '%s':(strcol('scene') eq '%s' && "
                            "strcol('variant') eq 'default' ? column('%s') : NaN) with "
                            "linespoints lw 2 pt 7 lc rgb '%s' title '%s'",
                            s ? ", " : "", panels[p].x, figures_scenes[s], panels[p].y,
                            scene_colours[s], figures_scenes[s]);
            figures_cat(&gp, "\n");
        }
        /* The methods at depth 9: what each costs in time (bars) against depth 9. */
        figures_cat(&gp,
                    "unset logscale x\nset title 'methods at depth 9: time against the "
                    "defaults'\nset xlabel ''\nset ylabel 'render time change (%%)'\n"
                    "set style fill solid 0.85 border -1\nset boxwidth 0.25\nset xrange "
                    "[-0.5:2.5]\nset xtics ('spherebox' 0, 'eye' 1, 'forest' 2)\n"
                    "set key top left Left reverse\nset offsets 0,0,graph 0.3,0\nplot ");
        static const char *const vcol[3] = {"#8c564b", "#e377c2", "#17becf"};
        for (unsigned k = 0; k < 3; k++)
            figures_cat(&gp,
                        "%sdatafile using (column('scene_index')+(%d)*0.27):(strcol('variant') "
                        "eq '%s' ? column('time_vs_depth9_pct') : NaN) with boxes lc rgb '%s' "
                        "title '%s'",
                        k ? ", " : "", (int)k - 1, variant_name(ACC_DEPTHS + k), vcol[k],
                        k == 0 ? "fixed offset" : k == 1 ? "every ray" : "watertight test");
        figures_cat(&gp, "\nunset multiplot\n");
        st = gp.failed ? nomem(e)
                       : results_plot(f->dir, "accuracy", "accuracy.csv", figures_str(&gp), e);
        figures_text_free(&gp);
    }
    struct report_section r;
    if (st == ERR_OK) {
        char run_line[640];
        figures_run_line(f, "Uniform Grid against Embree at depth 16, min-weight 0", run_line,
                         sizeof run_line);
        st = report_begin(&r, f->dir, "accuracy",
                          "Accuracy versus time: image error and render time over depth",
                          run_line, e);
    }
    if (st == ERR_OK) {
        report_quote(&r, "§4.3",
                     "only a small fraction of rays is active in the third and following "
                     "recursions [...] The few additional rays don't influence the rendering "
                     "very much.");
        fprintf(r.f, "Beyond the paper: how much each level of recursion costs (render time) "
                     "and buys (image error). The reference is each scene rendered by Embree "
                     "at depth %u with every ray (min-weight 0); the Uniform Grid renders "
                     "depths 0..9 with the defaults (offset scaled to the hit point, rays "
                     "weaker than 1/512 not spawned, Moller-Trumbore), and at depth 9 one "
                     "method changed at a time. All points of a scene are timed in one run, "
                     "interleaved.\n\n",
                ACC_REF_DEPTH);
        report_image(&r, "accuracy.png", "Accuracy versus time");
        for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
            fprintf(r.f, "**%s** (reference: %llu rays)\n\n| variant | depth | render ms "
                         "(min-max) | rays | RMSE | PSNR dB | level costs | level buys |\n"
                         "|---|---|---|---|---|---|---|---|\n",
                    figures_scenes[s], (unsigned long long)ref_rays[s]);
            for (unsigned v = 0; v < ACC_NVARIANTS; v++) {
                const struct acc_row *a = &res[s][v];
                unsigned depth = v < ACC_DEPTHS ? v : ACC_DEPTHS - 1;
                const struct acc_row *prev = v == 0           ? NULL
                                             : v < ACC_DEPTHS ? &res[s][v - 1]
                                                              : &res[s][ACC_DEPTHS - 1];
                char pb[16];
                fprintf(r.f, "| %s | %u | %.1f (%.1f-%.1f) | %llu | %.5f | %s | ",
                        variant_text(v), depth, a->render.median, a->render.min, a->render.max,
                        (unsigned long long)a->rays, a->d.rmse,
                        psnr_text(a->d.psnr, pb, sizeof pb));
                if (prev)
                    fprintf(r.f, "%+.1f %% | %+.2f dB |\n",
                            100 * (figures_ratio(a->render.median, prev->render.median) - 1),
                            psnr_capped(a->d.psnr) - psnr_capped(prev->d.psnr));
                else
                    fprintf(r.f, "- | - |\n");
            }
            fputs("\n", r.f);
        }
        fprintf(r.f, "\"level costs\" and \"level buys\" compare each depth with the one below "
                     "it, and each method with the defaults at depth 9.\n\n");
        struct report_claim c[3];
        double p4 = psnr_capped(res[0][4].d.psnr), p9 = psnr_capped(res[0][9].d.psnr);
        report_claim_set(&c[0], p4 >= 35 ? REPORT_HOLDS : p4 >= 30 ? REPORT_PARTLY : REPORT_NOT,
              "spherebox: the few rays past depth 4 hardly change the image",
              "PSNR of depth 4 against the reference: holds if >= 35 dB (an RMSE under 1/56), "
              "partly if >= 30 dB",
              "depth 4 %.1f dB (RMSE %.4f); depth 9 %.1f dB", p4, res[0][4].d.rmse, p9);
        /* Beyond the paper: the defaults' design choices, each a rule. */
        double worst_cut = 0, worst_off = -1e9;
        char mc[200] = "", mo[200] = "";
        for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
            double pd = psnr_capped(res[s][ACC_DEPTHS - 1].d.psnr);
            double pa = psnr_capped(res[s][V_ALLRAYS].d.psnr);
            double pf = psnr_capped(res[s][V_FIXED].d.psnr);
            worst_cut = fmax(worst_cut, pa - pd);
            worst_off = fmax(worst_off, pf - pd);
            snprintf(mc + strlen(mc), sizeof mc - strlen(mc), "%s%s %+.2f dB", s ? ", " : "",
                     figures_scenes[s], pa - pd);
            snprintf(mo + strlen(mo), sizeof mo - strlen(mo), "%s%s %+.2f dB", s ? ", " : "",
                     figures_scenes[s], pf - pd);
        }
        report_claim_set(&c[1], worst_cut <= 0.5 ? REPORT_HOLDS : worst_cut <= 2 ? REPORT_PARTLY
                                                                     : REPORT_NOT,
              "(design) the 1/512 weight cut-off loses nothing visible",
              "PSNR gained by tracing every ray at depth 9: holds if <= 0.5 dB on every scene, "
              "partly if <= 2 dB",
              "every ray vs cut-off: %s", mc);
        report_claim_set(&c[2], worst_off <= 0.5 ? REPORT_HOLDS : worst_off <= 2 ? REPORT_PARTLY
                                                                     : REPORT_NOT,
              "(design) the scaled offset is at least as accurate as a fixed epsilon",
              "PSNR gained by the fixed offset at depth 9: holds if <= 0.5 dB on every scene, "
              "partly if <= 2 dB",
              "fixed vs scaled: %s", mo);
        /* Why, from the numbers: where each scene gets within 40 dB of the
         * reference, and what that depth costs against depth 9. */
        struct figures_text why = {0};
        figures_cat(&why, "Each level adds fewer and weaker rays, so the error falls fast over "
                          "the first levels and then flattens while the time still grows. ");
        for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
            unsigned d = 0;
            while (d < ACC_DEPTHS && psnr_capped(res[s][d].d.psnr) < 40)
                d++;
            if (d == ACC_DEPTHS)
                figures_cat(&why, "%s stays below 40 dB up to depth 9. ", figures_scenes[s]);
            else
                figures_cat(&why, "%s reaches 40 dB at depth %u, in %.0f %% of depth 9's time. ",
                            figures_scenes[s], d,
                            100 * figures_ratio(res[s][d].render.median,
                                                res[s][ACC_DEPTHS - 1].render.median));
        }
        report_claims(&r, c, 3, figures_str(&why));
        figures_text_free(&why);
        static const char *const files[] = {"accuracy.csv", "accuracy.json", "accuracy.png",
                                            "accuracy.svg"};
        report_files(&r, files, 4);
        st = report_end(&r, e);
    }
    free(res);
    return st;
}
