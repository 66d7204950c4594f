/* What the figures of rtbench figures share (harness/figures*.c,
 * harness/tiles.c): the run's settings, timed points with warm-up and
 * interleaved rounds, adaptive rounds until claims decide, the emission of
 * a figure's rows, progress lines with the time left, the paper's series
 * names and colours, and a text buffer for gnuplot scripts.
 *
 * Every figure is measure -> rows -> emit -> judge -> report: it measures
 * its points (figures_time), reads them into a plain table of rows, lets
 * its judge (harness/judge.h, pure functions) turn the rows into claims,
 * adds rounds to the points of undecided claims (figures_decide), writes
 * the rows once through their column schema (figures_emit: CSV and JSON
 * from the same table), plots them and reports rows and claims.
 *
 * Timing rules: the points of one figure that are compared with each other
 * are measured in the same rounds, each round in the order A B C ... and
 * the next C B A ..., so drift of the machine falls on all of them alike
 * and a claim reads one ratio per round (harness/paired.h). Every point
 * starts with ctx->rounds rounds; an undecided claim's points get two more
 * at a time up to ctx->max_rounds. A figure whose claims each compare two
 * configurations can mark them as pairs (at_once_with_next): with
 * ctx->at_once a round of a pair renders both at the same moment, one per
 * core with one worker each, then again with the cores swapped, and keeps
 * each one's geometric mean: both see the same load, and each core's speed
 * cancels out of their ratio (ours; a pair is one unit of the round order). Modelled numbers are exact counts turned
 * into cycles: no rounds, no interval. */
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
#include "harness/table.h"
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
    unsigned warmup;        /* untimed runs before the timed ones (of each build point,
                               and of the deepest render of each scene) */
    unsigned rounds;        /* timed rounds every point starts with */
    unsigned max_rounds;    /* most rounds a point gets while a claim reading it is undecided */
    bool quick;
    bool at_once;           /* pairs of points (figures_point.at_once_with_next) render at
                               once, on pair_cpu[0] and [1], then swapped (ours) */
    int pair_cpu[2];
    char governor[32];      /* the CPU frequency governor ("" where Linux shows none) */
    char loadavg_start[64]; /* the load average when the run began */
    struct figures_progress prog;
};

/* A render to time (a built tracer under render options), or, with
 * build_tracer set, a fresh build of that tracer over setup's scene. */
struct figures_point {
    const char *label;             /* for progress lines, e.g. "grid depth 3" */
    const struct run_setup *setup;
    struct render_opts opts;
    bool keep_image;               /* keep the first timed render's image */
    const char *build_tracer;      /* time builds of this tracer instead of renders */
    const struct tracer_desc *build_desc;
    bool at_once_with_next;        /* with ctx->at_once: this point and the next render at the
                                      same time, one per core (both must render with 1 worker) */
    char *const *argv;             /* an external point (ours): each run is this command, a
                                      render --json of some rtbench binary (NULL-terminated),
                                      in a fresh process; its ms is the render_ms it prints.
                                      setup and opts are not used */
    /* filled by figures_time */
    struct samples ms;             /* render (or build) ms, one a round */
    struct samples util;           /* process CPU time / wall time of each round's render:
                                      about the workers' count when each got a core (an
                                      external point: the child's whole run, start-up and
                                      build included) */
    struct samples load;           /* CPU other processes used during each round's render, in
                                      cores (from /proc/stat, this process's own taken out) */
    struct stats render;           /* of ms */
    struct spe_counters ctr;       /* of the first timed render (counts repeat exactly) */
    struct build_stats build;      /* of the first timed build */
    double modelled_cell_ms;       /* MODELLED on ctx->spes SPEs; < 0 for host tracers */
    uint32_t ntiles;
    struct img image;              /* RGB in [0, 1], if keep_image */
    double cpu_util;               /* median of util */
    cJSON *json;                   /* an external point: the first timed run's JSON */
};

/* Other processes' CPU, in cores, at or above which a round counts as
 * measured under load. */
#define FIGURES_LOAD_CORES 0.25

/* Default budgets of rounds for an undecided claim's points. */
#define FIGURES_MAX_ROUNDS 10
#define FIGURES_MAX_ROUNDS_QUICK 8

/* Fills in the run's settings from the command line (defaults: 1280x1024,
 * or 320x256 with --quick; the machine's cores; PAIRED_MIN_ROUNDS rounds to
 * start, up to FIGURES_MAX_ROUNDS, or FIGURES_MAX_ROUNDS_QUICK with --quick). */
void figures_ctx_init(struct figures_ctx *f, const struct cli *c);

/* A figure's JSON object with the run's settings, options and provenance
 * (the caller adds its data; figures_emit adds its rows). */
cJSON *figures_json(const struct figures_ctx *f, const char *figure, const char *what);

/* Writes the figure's rows to DIR/STEM.csv and DIR/STEM.json (head from
 * figures_json, taken over) through their one column schema. */
enum err_status figures_emit(const struct figures_ctx *f, const char *stem,
                             const struct table *t, cJSON *head, struct err *e);

/* The options of a figure render: the run's size and workers, at depth. */
struct render_opts figures_opts(const struct figures_ctx *f, unsigned depth);

/* How the run times pairs, for report lines ("at once, one per core ..."). */
const char *figures_pairs_text(const struct figures_ctx *f);

/* Times np points: warm-up runs of each, then ctx->rounds interleaved
 * rounds (see the top of this file). Counts each run as one step of the
 * figure's progress (figures_time_steps of them). */
enum err_status figures_time(struct figures_ctx *f, struct figures_point *p, unsigned np,
                             struct err *e);

/* The progress steps figures_time takes for np points. */
unsigned figures_time_steps(const struct figures_ctx *f, unsigned np);

/* Adds `rounds` interleaved rounds of the points whose bit is set in mask
 * (points 0..63 of p). */
enum err_status figures_time_more(struct figures_ctx *f, struct figures_point *p, unsigned np,
                                  uint64_t mask, unsigned rounds, struct err *e);

/* A figure's judge as figures_decide calls it: fills c with the claims
 * read from the figure's points as they are now (arg is the figure's
 * state) and returns their number. */
typedef unsigned (*figures_judge_fn)(void *arg, struct report_claim *c);

/* Decides the figure's claims: judges them, then adds two rounds (one
 * each way) of the points of every undecided claim, and judges again,
 * until no claim is undecided or every point it reads has ctx->max_rounds
 * rounds. Marks each claim measured under load where other processes used
 * FIGURES_LOAD_CORES or more in most of its rounds. Returns the claims in
 * c (room for JUDGE_MAX_CLAIMS), *n of them. */
enum err_status figures_decide(struct figures_ctx *f, struct figures_point *p, unsigned np,
                               figures_judge_fn judge, void *arg, struct report_claim *c,
                               unsigned *n, struct err *e);

/* Frees what figures_time allocated in p. */
void figures_point_free(struct figures_point *p);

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

/* The colour of a scene where a plot tells scenes apart (Fig. 5): none is
 * a tracer's colour, so green never means BIH in one plot and eye in
 * another. */
const char *figures_scene_colour(const char *scene);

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

/* figures_key_strip of the five tracers, each drawn in style (a gnuplot
 * style with one %s for the tracer's colour). */
void figures_tracer_key(struct figures_text *gp, double h, const char *style);

/* The median of a point's per-round samples (as its interval's estimate). */
double figures_median(const struct samples *s);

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
enum err_status figures_hardcases(struct figures_ctx *f, struct err *e);
enum err_status figures_scaling(struct figures_ctx *f, struct err *e);
enum err_status figures_simd(struct figures_ctx *f, struct err *e);

#endif
