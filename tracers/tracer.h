/* The one tracer interface.
 *
 * Each tracer exports one const struct tracer_ops (a table of functions and
 * a name) and keeps its state private behind struct tracer. The harness
 * picks tracers by name from a registry (harness/registry.c).
 *
 * A tracer builds its acceleration structure on the host ("PPU"), then runs
 * as a worker program: tracers/frame.c starts the workers, and each worker
 * calls worker_begin once, then render_tile (or trace_rays) for every tile
 * it takes from the shared scheduler, then worker_end. Inside a tile the
 * tracer owns the ray flow (the grid tracers' 8-ray ring-buffer pipeline,
 * the BIH tracer's 16-ray packets, the Embree reference's stack) and shares
 * camera rays, shading, accumulation and the frame through tracers/shade.h.
 * Dispatch is per tile or per chunk of rays, never per ray. */
#ifndef CELLRT_TRACER_H
#define CELLRT_TRACER_H

#include <stdbool.h>
#include <stdint.h>

#include "cell/err.h"

struct scene;
struct spe;
struct tile;
struct job;
struct tracer;

/* Build options of every tracer; zero fields mean the defaults. */
struct tracer_desc {
    /* grid and hgrid (paper §3.1, §3.8) */
    float grid_lambda;        /* cells per triangle of the cube-root rule */
    uint32_t grid_max_cells;  /* local-store limit of the bit array (paper: ~800 000) */
    uint32_t hgrid_threshold; /* triangles above which a cell holds an 8x8x8 sub-grid */
    /* bih (Wächter & Keller 2006) */
    uint32_t bih_leaf_size;   /* at most this many triangles per leaf */
    /* the paper's optimisations, as switches the harness can turn off */
    bool no_microcache;       /* §3.5 */
    bool no_unroll;           /* §3.6: two triangle packets per loop iteration */
    bool no_direct_secondary; /* §3.7 */
    bool no_cell_boxes;       /* grid, hgrid: no culling by the box of a cell's triangles (ours;
                                 on by default; off is the paper's VisitVoxel) */
    bool no_walk_on;          /* grid, hgrid: a lane with nothing to visit in its cell waits for
                                 the next iteration (ours; walk-on is on by default) */
    bool block_skip;          /* grid, hgrid: jump across empty 8x8x8 blocks (ours; off by default:
                                 the paper's DDA, which steps every empty cell) */
    bool watertight;          /* watertight ray-triangle test instead of Möller-Trumbore */
    unsigned build_threads;   /* host threads for the build; 0: the tracer's choice */
    /* the Embree references: the widest instruction set Embree may pick
     * (its max_isa, harness/embree_scene.h), NULL for Embree's own choice,
     * the widest the CPU has; the grid tracers are 4-wide SSE */
    const char *embree_max_isa;
};

/* What a build cost. */
/* A named step of a build and its time: what the report names when a
 * build claim does not hold. */
#define BUILD_MAX_PHASES 8
struct build_phase {
    const char *name; /* a string literal, e.g. "insert triangles into cells" */
    double ms;
};

struct build_stats {
    double build_ms;
    uint64_t bytes;   /* acceleration structure in main memory, scene excluded */
    char detail[256]; /* e.g. "grid 94x60x88, 2.7 refs/triangle" */
    unsigned nphases;
    struct build_phase phases[BUILD_MAX_PHASES]; /* in build order; they add up to about
                                                    build_ms */
    /* Filled by the harness around the build (harness/procstat.h), -1 where
     * unknown: the kernel's CPU time for the process during the build
     * (mostly fresh pages provided and cleared), and the most bytes the
     * build added to the process (its structure and temporaries). */
    double kernel_ms;
    int64_t peak_bytes;
    /* The structure's shape, where the tracer has one (0 otherwise): grid
     * and hgrid cells (hgrid: top cells and sub-cells), BIH nodes; the
     * non-empty ones (cells, or leaves); the triangle references they hold
     * (a traversal's view: hgrid's sub-gridded cells count their
     * sub-cells'); whether the grid's resolution was cut to the cell limit
     * of the local-store bit array (paper §3.8). */
    uint64_t cells, nonempty, refs;
    bool cell_limited;
};

/* Ends phase `name` of a build at now_ms; *since_ms is when it began and
 * becomes now_ms. A NULL s (a caller that wants no phases) is ignored. */
static inline void build_phase_end(struct build_stats *s, const char *name, double *since_ms,
                                   double now_ms)
{
    if (s && s->nphases < BUILD_MAX_PHASES)
        s->phases[s->nphases++] = (struct build_phase){name, now_ms - *since_ms};
    *since_ms = now_ms;
}

struct tracer_ops {
    const char *name;    /* "grid", "hgrid", "bih", "embree" */
    const char *summary; /* one line for --help */
    bool on_runtime;     /* true: a worker program on the Cell runtime; false: a host reference */

    /* Builds the acceleration structure for s. */
    enum err_status (*build)(const struct scene *s, const struct tracer_desc *desc,
                             struct tracer **out, struct build_stats *stats, struct err *e);

    /* Sets up one worker's state (local store regions, caches) for job;
     * returns NULL after recording an error in the worker. */
    void *(*worker_begin)(struct tracer *t, struct spe *spe, const struct job *job);

    /* Renders one tile of a JOB_RENDER job: camera rays, all their secondary
     * rays, and the tile's pixels stored into the frame. */
    void (*render_tile)(void *worker, const struct tile *tile);

    /* Nearest hits of rays [chunk->x, chunk->x + chunk->w) of a JOB_TRACE job. */
    void (*trace_rays)(void *worker, const struct tile *chunk);

    /* Releases one worker's state. */
    void (*worker_end)(void *worker);

    void (*destroy)(struct tracer *t);
};

#endif
