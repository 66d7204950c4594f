/* The "grid" and "hgrid" tracers' entries in the one interface: single rays
 * streamed through a uniform grid (paper §3.1-3.7), and the same pipeline
 * over the hierarchical grid (§3.8). The builds are grid_build.c and
 * tracers/hgrid/hgrid_build.c; the worker program, shared, is
 * grid_trace.c, with the sub-grid level switched on for hgrid. */
#include "tracers/grid/grid.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

#include "cell/clock.h"
#include "scenes/scene.h"
#include "tracers/grid/grid_trace.h"
#include "tracers/hgrid/hgrid.h"
#include "tracers/tracer.h"

struct tracer {
    struct hgrid h; /* the uniform grid is h.top alone */
    bool hier;
    struct tracer_desc desc;
};

static enum err_status build(const struct scene *s, const struct tracer_desc *desc, bool hier,
                             struct tracer **out, struct build_stats *stats, struct err *e)
{
    *out = NULL;
    struct tracer *t = calloc(1, sizeof *t);
    if (!t)
        return err_set(e, ERR_NOMEM, "out of memory");
    t->desc = *desc;
    t->hier = hier;
    double t0 = clock_now_ms();
    enum err_status st = hier ? hgrid_build(s, desc, &t->h, stats, e)
                              : grid_build(s, desc, &t->h.top, stats, e);
    stats->build_ms = clock_now_ms() - t0;
    if (st != ERR_OK) {
        free(t);
        return st;
    }
    const struct grid *g = &t->h.top;
    const struct grid_params *p = &g->p;
    stats->cell_limited = g->cell_limited;
    if (hier) {
        stats->bytes = hgrid_bytes(&t->h);
        stats->cells = p->ncells + t->h.nsubcells;
        stats->nonempty = t->h.nonempty - t->h.nsubgrids + t->h.nsubcells;
        stats->refs = t->h.subrefs;
        for (uint32_t r = 0; r < t->h.nonempty; r++)
            stats->refs += t->h.records[r].nsub ? 0 : t->h.records[r].ntris;
        snprintf(stats->detail, sizeof stats->detail,
                 "hgrid %dx%dx%d, %u of %u non-empty cells with 8x8x8 sub-grids (threshold %u), "
                 "%llu sub-cells, %.2f sub-cell refs/triangle, %llu + %llu packets (plain + "
                 "sub-cells)%s%s",
                 p->res[0], p->res[1], p->res[2], t->h.nsubgrids, t->h.nonempty,
                 t->h.hp.threshold, (unsigned long long)t->h.nsubcells,
                 s->ntris ? (double)t->h.subrefs / s->ntris : 0.0,
                 (unsigned long long)g->npackets, (unsigned long long)t->h.nsubpackets,
                 t->h.too_fine ? " (none: sub-cells would span too few float steps)" : "",
                 p->watertight ? ", watertight" : "");
    } else {
        stats->bytes = grid_bytes(g);
        stats->cells = p->ncells;
        stats->nonempty = g->nonempty;
        stats->refs = g->refs;
        snprintf(stats->detail, sizeof stats->detail,
                 "grid %dx%dx%d (%u cells, %.1f%% non-empty; %.0f%% of 8^3 blocks empty), "
                 "%.2f refs/triangle, max %u per cell%s",
                 p->res[0], p->res[1], p->res[2], p->ncells,
                 p->ncells ? 100.0 * g->nonempty / p->ncells : 0.0,
                 g->nblocks ? 100.0 * (g->nblocks - g->nonempty_blocks) / g->nblocks : 0.0,
                 s->ntris ? (double)g->refs / s->ntris : 0.0, g->max_tris,
                 p->watertight ? ", watertight" : "");
    }
    *out = t;
    return ERR_OK;
}

static enum err_status build_grid(const struct scene *s, const struct tracer_desc *desc,
                                  struct tracer **out, struct build_stats *stats, struct err *e)
{
    return build(s, desc, false, out, stats, e);
}

static enum err_status build_hgrid(const struct scene *s, const struct tracer_desc *desc,
                                   struct tracer **out, struct build_stats *stats, struct err *e)
{
    return build(s, desc, true, out, stats, e);
}

static void *worker_begin(struct tracer *t, struct spe *spe, const struct job *job)
{
    return grid_worker_begin(&t->h.top.p, t->hier ? &t->h.hp : NULL, &t->desc, spe, job);
}

static void destroy(struct tracer *t)
{
    if (!t)
        return;
    if (t->hier)
        hgrid_free(&t->h);
    else
        grid_free(&t->h.top);
    free(t);
}

const struct tracer_ops grid_tracer = {
    .name = "grid",
    .summary = "single rays streamed through a uniform grid (paper 3.1-3.7)",
    .on_runtime = true,
    .build = build_grid,
    .worker_begin = worker_begin,
    .render_tile = grid_render_tile,
    .trace_rays = grid_trace_rays,
    .worker_end = grid_worker_end,
    .destroy = destroy,
};

const struct tracer_ops hgrid_tracer = {
    .name = "hgrid",
    .summary = "the grid's pipeline over a grid whose dense cells hold 8x8x8 sub-grids (3.8)",
    .on_runtime = true,
    .build = build_hgrid,
    .worker_begin = worker_begin,
    .render_tile = grid_render_tile,
    .trace_rays = grid_trace_rays,
    .worker_end = grid_worker_end,
    .destroy = destroy,
};
