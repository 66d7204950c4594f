/* Running a tracer over a frame or a batch of rays: see frame.h.
 *
 * The worker program here is the outer loop every tracer shares (paper
 * §3.9: each SPE runs a complete renderer and takes tiles from one atomic
 * counter); the tracer supplies what happens inside a tile. */
#include "tracers/frame.h"

#include <stdlib.h>
#include <string.h>

#include "cell/clock.h"
#include "cell/host_alloc.h"
#include "tracers/tracer.h"

/* Largest image side accepted; a frame of 16384^2 RGBA floats is 4 GiB. */
#define FRAME_MAX_SIDE 16384u

void frame_opts_defaults(struct render_opts *o)
{
    if (!o->width)
        o->width = FRAME_DEFAULT_W;
    if (!o->height)
        o->height = FRAME_DEFAULT_H;
    if (!o->tile_w)
        o->tile_w = FRAME_DEFAULT_TILE;
    if (!o->tile_h)
        o->tile_h = FRAME_DEFAULT_TILE;
    if (!o->spe.workers)
        o->spe.workers = spe_default_workers();
}

static void worker_program(struct spe *spe, void *arg)
{
    const struct job *job = arg;
    const struct tracer_ops *ops = job->ops;
    void *w = ops->worker_begin(job->tracer, spe, job);
    if (!w) {
        if (!spe_failed(spe))
            spe_fail(spe, ERR_RUNTIME, "tracer '%s' could not set up worker %u", ops->name,
                     spe_id(spe));
        return;
    }
    struct tile t;
    /* A tile's counts start before the fetch-and-add that hands it out:
     * the tile counter is part of what a tile costs (what makes small tiles
     * slow in Fig. 3). */
    struct spe_counters before = *spe_counters(spe);
    while (!spe_failed(spe) && sched_next(spe, &job->sched, &t)) {
        if (job->kind == JOB_RENDER)
            ops->render_tile(w, &t);
        else
            ops->trace_rays(w, &t);
        spe_counters(spe)->tiles++;
        if (job->tile_ctr)
            counters_sub(&job->tile_ctr[t.index], spe_counters(spe), &before);
        before = *spe_counters(spe);
    }
    ops->worker_end(w);
}

/* Starts the workers on job and collects what they produced into out. */
static enum err_status run_job(struct job *job, const struct render_opts *o,
                               struct render_result *out, struct err *e)
{
    uint32_t ntiles = job->sched.ntiles;
    if (o->record_rays && !(job->logs = calloc(ntiles, sizeof *job->logs)))
        return err_set(e, ERR_NOMEM, "out of memory for the ray logs of %u tiles", ntiles);
    if (o->tile_counters && !(job->tile_ctr = calloc(ntiles, sizeof *job->tile_ctr))) {
        free(job->logs);
        return err_set(e, ERR_NOMEM, "out of memory for the counters of %u tiles", ntiles);
    }
    double t0 = clock_now_ms();
    enum err_status st = spe_run(&o->spe, worker_program, job, &out->spe, e);
    out->wall_ms = clock_now_ms() - t0;
    out->ntiles = ntiles;
    out->tile_ctr = job->tile_ctr;
    if (job->logs) {
        for (uint32_t i = 0; i < ntiles; i++)
            ray_log_merge(&out->log, &job->logs[i]);
        free(job->logs);
        job->logs = NULL;
        if (st == ERR_OK && out->log.failed)
            st = err_set(e, ERR_NOMEM, "out of memory while recording rays");
    }
    return st;
}

/* The tile counter: one line of its own, which workers reach by line loads. */
static void *alloc_counter(void) { return host_alloc_zeroed(LS_LINE, LS_LINE); }

enum err_status frame_render(const struct tracer_ops *ops, struct tracer *t,
                             const struct scene *s, const struct render_opts *opts,
                             struct render_result *out, struct err *e)
{
    memset(out, 0, sizeof *out);
    struct render_opts o = *opts;
    frame_opts_defaults(&o);
    if (o.width > FRAME_MAX_SIDE || o.height > FRAME_MAX_SIDE)
        return err_set(e, ERR_USAGE, "image %ux%u: each side must be at most %u", o.width,
                       o.height, FRAME_MAX_SIDE);
    if (o.shade.max_depth > DEPTH_MAX)
        return err_set(e, ERR_USAGE, "depth %u: at most %u", o.shade.max_depth, DEPTH_MAX);
    struct job job = {.kind = JOB_RENDER, .ops = ops, .tracer = t, .scene = s, .shade = o.shade};
    uint32_t *counter = alloc_counter();
    size_t bytes = (size_t)o.width * o.height * 4 * sizeof(float);
    void *frame = host_alloc(bytes, LS_LINE);
    if (!counter || !frame) {
        free(counter);
        free(frame);
        return err_set(e, ERR_NOMEM, "out of memory for a %ux%u frame", o.width, o.height);
    }
    memset(frame, 0, bytes);
    enum err_status st =
        sched_init(&job.sched, o.width, o.height, o.tile_w, o.tile_h, counter, e);
    if (st == ERR_OK) {
        shade_scene_init(&job.sc, s, o.width, o.height, &o.shade);
        job.frame = ea_from_ptr(frame);
        st = run_job(&job, &o, out, e);
    }
    free(counter);
    out->width = o.width;
    out->height = o.height;
    out->frame = frame;
    if (st != ERR_OK)
        render_result_free(out);
    return st;
}

enum err_status frame_trace(const struct tracer_ops *ops, struct tracer *t,
                            const struct scene *s, const struct ray *rays, struct hit *hits,
                            uint32_t n, const struct render_opts *opts, struct render_result *out,
                            struct err *e)
{
    memset(out, 0, sizeof *out);
    struct render_opts o = *opts;
    frame_opts_defaults(&o);
    struct job job = {.kind = JOB_TRACE, .ops = ops, .tracer = t, .scene = s, .shade = o.shade};
    if (n == 0)
        return ERR_OK;
    uint32_t *counter = alloc_counter();
    if (!counter)
        return err_set(e, ERR_NOMEM, "out of memory");
    enum err_status st = sched_init(&job.sched, n, 1, FRAME_TRACE_CHUNK, 1, counter, e);
    if (st == ERR_OK) {
        shade_scene_init(&job.sc, s, o.width, o.height, &o.shade);
        job.rays = ea_from_ptr(rays);
        job.hits = ea_from_ptr(hits);
        job.nrays = n;
        st = run_job(&job, &o, out, e);
    }
    free(counter);
    if (st != ERR_OK)
        render_result_free(out);
    return st;
}

void render_result_free(struct render_result *r)
{
    free(r->frame);
    free(r->tile_ctr);
    ray_log_free(&r->log);
    memset(r, 0, sizeof *r);
}
