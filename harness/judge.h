/* The verdict rules of rtbench figures, as pure functions: each takes a
 * figure's rows (what was measured, as plain numbers and per-round
 * samples) and returns its claims (the rule in words, the numbers it read,
 * the interval it decided on, the verdict, and what explains it where it
 * does not hold). Nothing here measures, writes or prints, so the rules
 * can be tested with made-up tables (tests/test_judge.c), and the figures
 * (harness/figures*.c, tiles.c) only measure, emit and report.
 *
 * Timed claims decide on per-round statistics (harness/paired.h): rows of
 * one figure measured in the same rounds pair round by round, and a test
 * is true when the interval of its statistic lies on the holding side of
 * its threshold, false when on the other, undecided otherwise (and the
 * claim then asks for more rounds, through its points). Claims on counts,
 * modelled cycles and image errors are exact. */
#ifndef CELLRT_JUDGE_H
#define CELLRT_JUDGE_H

#include <stdbool.h>
#include <stdint.h>

#include "harness/hardcases.h"
#include "harness/paired.h"
#include "harness/report.h"
#include "harness/table.h"

/* Most claims one figure makes. */
#define JUDGE_MAX_CLAIMS 16

/* A time is clearly above another when above it by this share. */
#define JUDGE_MARGIN 0.03

/* The per-round ratio num / den over the rounds both have (their first n). */
struct estimate judge_ratio(const struct samples *den, const struct samples *num);

/* ---- reference images ---- */

struct images_row {
    const char *scene, *tracer;
    double rmse, psnr, max_error, share_over; /* against Embree; share of pixels off by > 1/255 */
    uint64_t rays, rays_embree;
};
#define IMAGES_PSNR_HOLDS 40.0
#define IMAGES_PSNR_PARTLY 30.0
#define IMAGES_SHARE_HOLDS 0.01
unsigned judge_images(const struct images_row *rows, unsigned n, struct report_claim *c);

/* ---- Fig. 2: speed-up over workers ---- */

struct fig2_row {
    const char *tracer;
    unsigned k;              /* workers (measured) and SPEs (modelled) of this row */
    bool measured;           /* k <= the cores measured */
    struct samples ms;       /* render ms at k workers, a round each */
    struct samples speedup;  /* t(1 worker) / t(k workers), a round each */
    double cpu_util;         /* cores the render kept busy (median) */
    double modelled_ms;      /* MODELLED Cell ms on k SPEs; NaN if k > the SPEs modelled */
    double modelled_speedup; /* MODELLED t(1 SPE) / t(k SPEs); NaN likewise */
    int point;               /* its timed point, -1 if none */
};
#define FIG2_LINEAR 0.85
#define FIG2_PARTLY 0.70
#define FIG2_BUSY 0.80
#define FIG2_SPES 6
/* rows: every tracer's rows, k = 1, 2, ...; nw: the most workers measured. */
unsigned judge_fig2(const struct fig2_row *rows, unsigned n, unsigned nw, struct report_claim *c);

/* ---- Fig. 3: tile sizes and shapes ---- */

struct fig3_row {
    uint32_t w, h;
    struct samples ms;
    double modelled_ms;          /* MODELLED */
    uint64_t tiles, rays, dma_puts; /* counts of the render */
    double modelled_setup_share; /* MODELLED share of the tile's set-up (counter, pixel store) */
    int point;
};
unsigned judge_fig3(const struct fig3_row *rows, unsigned n, struct report_claim *c);

/* ---- Fig. 5: rays per recursion depth ---- */

#define FIG5_DEPTH 8
#define FIG5_COHERENCE_MARGIN 1.10
struct fig5_scene {
    const char *scene;
    uint64_t rays[FIG5_DEPTH + 1];             /* Embree's, shadow rays excluded */
    uint64_t lanes_active[FIG5_DEPTH + 1], lanes_total[FIG5_DEPTH + 1]; /* BIH packets */
};
/* s: spherebox, eye, forest. */
unsigned judge_fig5(const struct fig5_scene s[3], struct report_claim *c);

/* ---- Fig. 6: build, render, time-to-image ---- */

struct fig6_row {
    const char *scene, *tracer;
    unsigned scene_index, tracer_index; /* places in the plots */
    struct samples build, render; /* ms, a round each (a fresh build and a render each round) */
    struct samples tti;           /* build + render of each round */
    double modelled_ms;           /* MODELLED; NaN for Embree */
    uint64_t rays, cells_stepped, packet_tests, node_visits, leaf_visits;
    uint64_t build_bytes;
    const char *build_detail;
    const char *build_phases;     /* the first build's phases as text ("" if none) */
    int point, build_point;       /* its render point and its build point */
};
#define FIG6_FOREST_BUILD 2.0
#define FIG6_EYE_APART 1.25
#define FIG6_FOREST_CLEAR 1.25
/* Time to image of each round: build + render of the same round (the
 * caller frees it). */
struct samples judge_fig6_tti(const struct fig6_row *r);
/* rows: for each of spherebox, eye, forest: grid, hgrid, bih, (Embree ...). */
unsigned judge_fig6(const struct fig6_row *rows, unsigned n, struct report_claim *c);

/* ---- Fig. 7: spherebox over depth ---- */

struct fig7_row {
    unsigned depth;
    double psnr, rmse, max_error; /* against depth 9; max_error: largest channel difference */
    double share_over;            /* share of pixels off by more than 1/255 */
    uint64_t rays;
};
#define FIG7_D3_HOLDS 40.0 /* dB: depth 3 against depth 9 */
#define FIG7_D3_PARTLY 30.0
#define FIG7_D2_HOLDS 30.0 /* dB: depth 2 against depth 9 ("very little") */
#define FIG7_D2_PARTLY 25.0
unsigned judge_fig7(const struct fig7_row *rows, unsigned n, struct report_claim *c);

/* ---- Fig. 8: render time over recursion depth ---- */

struct fig8_row {
    const char *tracer;
    unsigned depth;
    struct samples ms;
    double modelled_ms;   /* MODELLED; NaN for Embree */
    uint64_t rays;
    double lane_share;    /* BIH: active lanes of its packets up to this depth; NaN if none */
    int point;
};
#define FIG8_STABLE 1.15
#define FIG8_STEEPER 0.05
#define FIG8_MORE 1.10
unsigned judge_fig8(const struct fig8_row *rows, unsigned n, struct report_claim *c);

/* ---- Table 1: loading 8 bytes ---- */

enum table1_method_id { T1_DMA_SYNC, T1_DMA_ASYNC, T1_ATOMIC_SYNC, T1_ATOMIC_ASYNC, T1_CACHE_HOT,
                        T1_CACHE_COLD, T1_METHODS };
struct table1_load_row {
    const char *method;
    double paper_cycles;    /* the paper's Table 1 */
    double modelled_cycles; /* MODELLED: the cost model's */
    struct samples ns;      /* measured ns per load, a repeat each (repeats paired) */
};
unsigned judge_table1(const struct table1_load_row rows[T1_METHODS], struct report_claim *c);

/* ---- Ablations ---- */

struct ablation_row {
    const char *scene, *tracer;
    const char *option;       /* the switch (harness/options.h name) */
    const char *title;        /* what it switches, e.g. "micro-cache (3.5)" */
    bool ours;                /* beyond the paper */
    double paper_pct;         /* the paper's gain (NaN for ours) */
    unsigned group, switch_index; /* places in the plot */
    struct samples on, off;   /* ms with the optimisation and without, a round each */
    struct samples gain_pct;  /* 100 (off / on - 1), a round each */
    double modelled_gain_pct; /* MODELLED */
    uint64_t counter_on, counter_off; /* the switch's own count with it and without */
    uint64_t rays;            /* rays of the render with it */
    const char *counter;      /* its name */
    unsigned workers;         /* of its renders */
    const char *timing;       /* "at once" (a pair, cores swapped) or "back to back" */
    int point_on, point_off;
};
/* rows: scene x tracer x switch; the paper's claims read the uniform grid's
 * rows of no-microcache, no-unroll and no-direct-secondary. */
unsigned judge_ablations(const struct ablation_row *rows, unsigned n, struct report_claim *c);
/* Direct intersection's share of a scene's rays (direct_secondary_hits /
 * rays) below which the scene is left out of "the worst scene loses
 * nothing": it has nothing there to gain or lose. */
#define AB_DIRECT_ACTS 0.05

/* ---- Accuracy ---- */

struct accuracy_row {
    const char *scene, *variant; /* variant: "depth", "fixed offset", "every ray", "watertight" */
    unsigned depth;
    double psnr;                 /* against the converged reference */
    struct samples ms;
    uint64_t rays;
    int point;
};
/* Against the converged reference, an image this close shows no
 * difference a viewer could see, whatever another variant gains. */
#define ACC_INVISIBLE_DB IMAGES_PSNR_HOLDS
#define ACC_CUTOFF_SAVES 1.03   /* t(every ray) / t(cut-off) that counts as a saving */
#define ACC_MORE_RAYS 1.01      /* rays(every ray) / rays(cut-off) below which it cut nothing */
#define ACC_WATERTIGHT_COST 1.10 /* t(watertight) / t(default) at most: "costs little" */
unsigned judge_accuracy(const struct accuracy_row *rows, unsigned n, struct report_claim *c);

/* ---- Hard cases (harness/hardcases.h) ---- */

/* Counts are exact: every claim is decided by its counts alone, but for
 * the bounded-time one, which reads one measurement of each configuration
 * against a bound HARDCASES_TIME_BOUND times the ordinary rays' time. */
unsigned judge_hardcases(const struct hardcases_row *rows, unsigned n, struct report_claim *c);

/* ---- Scaling over scene size (ours) ---- */

struct scaling_row {
    const char *scene, *tracer;
    uint32_t tris;                   /* the scene's triangles */
    unsigned scene_index, tracer_index, size_index; /* places in the plots */
    bool ours;                       /* grid, hgrid, bih: our builds */
    unsigned build_threads;          /* of the threaded builds */
    struct samples build1, buildn;   /* fresh builds on one thread and on build_threads, ms,
                                        a round each */
    struct samples render0, render9; /* render ms at depth 0 and depth 9, a round each */
    struct samples tti9;             /* threaded build + depth-9 render of each round */
    /* A one-thread build in a fresh process (once; harness/procstat.h):
     * its ms, the kernel's part of them, and the most bytes it added (NaN:
     * unknown). In-process builds reuse memory earlier builds freed. */
    double cold_ms, cold_kernel_ms, cold_peak_bytes;
    uint64_t bytes;                  /* the structure */
    double bytes_per_tri, build1_us_per_tri;
    uint64_t cells, nonempty, refs;  /* struct build_stats's */
    bool cell_limited;
    double tris_per_cell;            /* refs / non-empty cells (0 if none) */
    const char *build_detail;
    int point_build1, point_buildn, point_render0, point_render9;
};
/* Build ms per triangle may vary by at most this factor over the sizes. */
#define SCALING_LINEAR 1.5
/* t(1 thread) / t(N threads) at least, at the largest size. */
#define SCALING_THREADS 1.7
/* hgrid's bytes over the grid's at most, at the largest size. */
#define SCALING_HGRID_BYTES 1.5
/* The grid's render growth over hgrid's at least, once the limit binds. */
#define SCALING_RECOVERS 1.25
/* t(bih build) / t(grid build) at least: binning should cost a third of
 * a recursive partition (ours). */
#define SCALING_GRID_VS_BIH 3.0
/* t(Embree build) / t(grid build) at least, one thread each (ours). */
#define SCALING_GRID_VS_EMBREE 2.0
/* rows: scene x size x tracer, any order; a judge of one size's rows
 * decides what that size alone decides (the rest comes out unmeasured). */
unsigned judge_scaling(const struct scaling_row *rows, unsigned n, struct report_claim *c);

/* ---- simd: what SIMD width buys single rays and packets (ours) ---- */

struct simd_row {
    const char *scene, *tracer;
    unsigned scene_index, tracer_index, depth;
    unsigned lanes;         /* ours: the build's packet width (4, 8, 16); Embree: its
                               instruction set's (sse4.2 4, avx2 8, avx512 16) */
    const char *isa;        /* the instruction set the render ran: the build's, or Embree's */
    bool ours;
    struct samples ms;      /* render ms, a round each (render_ms of a fresh process) */
    struct samples speedup; /* t(the same tracer at 4 lanes) / t(this), a round each */
    double modelled_ms;     /* MODELLED Cell ms: the SPU's 4-wide work, the same at every
                               width; NaN for Embree */
    const char *simd;       /* the binary's SIMD (its provenance) */
    int point;
};
/* Embree single rays' time over the streamed grid's at the same width, at least. */
#define SIMD_GRID_VS_EMBREE 0.5
/* rows: scene x depth x tracer x lanes, any order; depths 0 and 9. */
unsigned judge_simd(const struct simd_row *rows, unsigned n, struct report_claim *c);

#endif
