/* What the figures of rtbench figures share (harness/figures*.c,
 * harness/tiles.c): the run's settings, timed points with warm-up,
 * interleaved repeats and medians, progress lines with the time left, the
 * paper's series names, and a text buffer for gnuplot scripts.
 *
 * Timing rules: every timed point has warm-up runs
 * and repeats, and is reported as a median with its spread; the points of
 * one figure that are compared with each other are measured in one call of
 * figures_time(), which runs them in rounds, each round in the order
 * A B C ... and the next C B A ..., so drift of the machine falls on all of
 * them alike and ratios can be taken per round.
 *
 * Noise rule of every verdict on measured times: a claim is inconclusive
 * when the number its rule decides on lies within the measured noise of the
 * rule's threshold, the noise being half the interquartile range of each
 * point it reads, relative to its median, added over the points (for a
 * ratio of two points: the sum of their two noises; figures_noise,
 * figures_at_least).
 * Modelled numbers are exact counts turned into cycles: no noise. */
#ifndef CELLRT_FIGURES_H
#define CELLRT_FIGURES_H

#include <stdbool.h>
#include <stdint.h>

#include "cell/counters.h"
#include "cell/err.h"
#include "harness/img.h"
#include "harness/report.h"
#include "harness/run.h"
#include "harness/stats.h"
#include "tracers/frame.h"

struct cli;

/* The three scenes of the paper, in its order. */
#define FIGURES_NSCENES 3
extern const char *const figures_scenes[FIGURES_NSCENES];

/* The five tracers, in the order of every plot and table. */
#define FIGURES_NTRACERS 5
extern const char *const figures_tracers[FIGURES_NTRACERS];

/* Progress of a figures run: where it is and how long the rest will take. */
struct figures_progress {
    double t0_ms;          /* start of the run */
    double fig_t0_ms;      /* start of the current figure */
    double last_print_ms;
    const char *fig;       /* current figure */
    unsigned done, total;  /* renders (and builds) of the current figure */
    double rest_est_s;     /* estimated seconds of the figures after this one */
    double fig_est_s;      /* estimated seconds of this figure */
    double scale;          /* measured / estimated over the figures finished so far */
};

/* The settings of one figures run. */
struct figures_ctx {
    const struct cli *cli;
    const char *dir;        /* results folder */
    uint32_t width, height; /* image size of most figures */
    unsigned workers;       /* workers of every render but Fig. 2's sweep */
    unsigned cores;         /* online cores of this machine */
    unsigned spes;          /* SPEs of the modelled Cell */
    unsigned warmup;        /* untimed renders before the timed ones */
    unsigned repeats;       /* timed repeats of a point */
    unsigned repeats_slow;  /* timed repeats of the slow sweeps (Fig. 8, accuracy) */
    bool quick;
    struct figures_progress prog;
};

/* A render to time: a built tracer under render options. */
struct figures_point {
    const char *label;             /* for progress lines, e.g. "grid depth 3" */
    const struct run_setup *setup;
    struct render_opts opts;
    bool keep_image;               /* keep the first timed render's image */
    /* filled by figures_time */
    double *ms;                    /* render ms of each round (n of them) */
    unsigned n;
    struct stats render;           /* of ms */
    struct spe_counters ctr;       /* of the first timed render (counts repeat exactly) */
    double modelled_cell_ms;       /* MODELLED on ctx->spes SPEs; < 0 for host tracers */
    uint32_t ntiles;
    struct img image;              /* RGB in [0, 1], if keep_image */
    double cpu_util;               /* median of process CPU time / wall time over the timed
                                      renders: about the workers' count when each got a core */
};

/* Fills in the run's settings from the command line (defaults: 1280x1024,
 * or 320x256 with --quick; the machine's cores; 5 repeats and 3 for the slow
 * sweeps, 3 with --quick). */
void figures_ctx_init(struct figures_ctx *f, const struct cli *c);

/* A figure's JSON object with the run's settings (the caller adds its data). */
cJSON *figures_json(const struct figures_ctx *f, const char *figure, const char *what);

/* The options of a figure render: the run's size and workers, at depth. */
struct render_opts figures_opts(const struct figures_ctx *f, unsigned depth);

/* Times np points: warm-up renders of each, then `repeats` interleaved
 * rounds (see the top of this file). Counts each render as one step of the
 * figure's progress. */
enum err_status figures_time(struct figures_ctx *f, struct figures_point *p, unsigned np,
                             unsigned repeats, struct err *e);

/* Frees what figures_time allocated in p. */
void figures_point_free(struct figures_point *p);

/* Times `repeats` fresh builds of each of n tracers over the scene of base,
 * interleaved; ms[t * repeats + r]. Each build is one progress step. */
enum err_status figures_time_builds(struct figures_ctx *f, const struct run_setup *base,
                                    const char *const *tracers, const struct tracer_desc *descs,
                                    unsigned n, unsigned repeats, double *ms, struct err *e);

/* The frame of a render as an RGB image clamped to [0, 1] (what a PNG shows). */
enum err_status figures_image_of(const struct run_render *r, struct img *out, struct err *e);

/* Starts the progress of a figure with total steps. */
void figures_begin(struct figures_ctx *f, unsigned total);

/* One step done (what: the point just finished); prints a progress line on
 * stderr at most every two seconds, with the time left. */
void figures_step(struct figures_ctx *f, const char *what);

/* The paper's name of a tracer's series ("Uniform Grid", ...). */
const char *figures_label(const char *tracer);

/* The colour of a tracer in every plot (gnuplot rgb string). */
const char *figures_colour(const char *tracer);

/* The line saying how a figure was made (size, workers, repeats, commit). */
void figures_run_line(const struct figures_ctx *f, const char *extra, char *out, unsigned size);

/* A growing text (gnuplot scripts, report tables). */
struct figures_text {
    char *s;
    size_t n, cap;
    bool failed; /* out of memory: the text is incomplete */
};

/* Appends to t. */
void figures_cat(struct figures_text *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* How every plot script reads its CSV: columns by header name, text as is
 * (no enhanced-text markup, so '_' and '~' in names print as themselves). */
#define FIGURES_GP_CSV                                                                    \
    "set termoption noenhanced\nset datafile separator ','\nset datafile columnheaders\n"


/* The text ("" if empty or failed). */
const char *figures_str(const struct figures_text *t);

void figures_text_free(struct figures_text *t);

/* Places the next plot of a manual multiplot in panel k (row-major) of a
 * rows x cols grid, leaving the top and bottom shares of the canvas free for
 * the title and a key strip. */
void figures_panel(struct figures_text *gp, unsigned rows, unsigned cols, unsigned k,
                   double top, double bottom);

/* Plots, across the bottom strip of height h (share of the canvas), a key of
 * n entries: titles[i] drawn in styles[i] ("with boxes lc rgb '#1f77b4'").
 * Gnuplot wraps a key to the width of one panel; a strip of its own lets one
 * key serve every panel. It must be the multiplot's last plot. */
void figures_key_strip(struct figures_text *gp, double h, const char *const *titles,
                       const char *const *styles, unsigned n);

/* The noise of a timed point: half its interquartile range over its median. */
double figures_noise(const struct stats *s);

/* A rule's test value >= threshold; sets *noisy (never clears it) when the
 * value lies within noise of the threshold, so the test could go either way. */
bool figures_at_least(double value, double threshold, double noise, bool *noisy);

/* v, or REPORT_NOISE if noisy. */
enum report_verdict figures_unless_noisy(enum report_verdict v, bool noisy);

/* r = a / b, or 0 when b is not positive. */
double figures_ratio(double a, double b);

/* The figures (each writes its CSV, JSON, plot and report section). */
enum err_status figures_images(struct figures_ctx *f, struct err *e);
enum err_status figures_fig2(struct figures_ctx *f, struct err *e);
enum err_status figures_fig3(struct figures_ctx *f, struct err *e);
enum err_status figures_fig5(struct figures_ctx *f, struct err *e);
enum err_status figures_fig6(struct figures_ctx *f, struct err *e);
enum err_status figures_fig7(struct figures_ctx *f, struct err *e);
enum err_status figures_fig8(struct figures_ctx *f, struct err *e);
enum err_status figures_table1(struct figures_ctx *f, struct err *e);
enum err_status figures_ablations(struct figures_ctx *f, struct err *e);
enum err_status figures_accuracy(struct figures_ctx *f, struct err *e);

#endif
