/* The Embree reference ("embree"): Embree 3 single rays (rtcIntersect1 and
 * rtcOccluded1) through the shared shading. It produces the reference
 * images and the per-ray results every other tracer is checked against.
 *
 * It is a host-side tracer: it runs on the same workers and tile scheduler
 * as the Cell-runtime tracers, so worker counts and tile shapes mean the same
 * for all, but it reads main memory directly and has no local store. Within
 * a tile it renders pixel by pixel, depth first from a small stack. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/spe.h"
#include "harness/embree_scene.h"
#include "harness/registry.h"
#include "scenes/scene.h"
#include "tracers/frame.h"
#include "tracers/tracer.h"

struct tracer {
    struct embree_scene es;
};

/* One worker's state (host memory: the reference has no local store). */
struct oracle_worker {
    struct tracer *t;
    const struct job *job;
    struct shade_ctx ctx;
    struct pixel_acc *acc;
    struct ray *stack;
    uint32_t stack_cap;
    struct RTCIntersectContext ictx;
};

static void oracle_destroy(struct tracer *t)
{
    if (!t)
        return;
    embree_scene_release(&t->es);
    free(t);
}

static enum err_status oracle_build(const struct scene *s, const struct tracer_desc *desc,
                                    struct tracer **out, struct build_stats *stats,
                                    struct err *e)
{
    *out = NULL;
    struct tracer *t = calloc(1, sizeof *t);
    if (!t)
        return err_set(e, ERR_NOMEM, "out of memory");
    enum err_status st =
        embree_scene_build(&t->es, s, desc->build_threads, desc->embree_max_isa,
                           desc->watertight, "default quality", stats, e);
    if (st != ERR_OK) {
        free(t);
        return st;
    }
    *out = t;
    return ERR_OK;
}

static void *oracle_worker_begin(struct tracer *t, struct spe *spe, const struct job *job)
{
    struct oracle_worker *w = calloc(1, sizeof *w);
    uint32_t npix = job->sched.tile_w * job->sched.tile_h;
    /* Depth first: each result pushes at most SHADE_MAX_SPAWN rays. */
    uint32_t cap = (DEPTH_MAX + 2) * SHADE_MAX_SPAWN;
    if (w) {
        w->acc = aligned_alloc(16, ((size_t)npix * sizeof *w->acc + 15) & ~(size_t)15);
        w->stack = malloc(cap * sizeof *w->stack);
    }
    if (!w || !w->acc || !w->stack) {
        if (w) {
            free(w->acc);
            free(w->stack);
            free(w);
        }
        spe_fail(spe, ERR_NOMEM, "embree worker: out of memory for a %u-pixel tile", npix);
        return NULL;
    }
    w->t = t;
    w->job = job;
    w->stack_cap = cap;
    w->ctx = (struct shade_ctx){.sc = &job->sc, .opts = &job->shade, .ctr = spe_counters(spe)};
    rtcInitIntersectContext(&w->ictx);
    return w;
}

/* Traces one ray: the nearest hit, or for a shadow ray whether anything is in the way. */
static void oracle_trace1(struct oracle_worker *w, const struct ray *r, struct hit *h)
{
    /* Embree asserts on invalid rays (NaN, infinite origins). */
    if (!ray_valid(r)) {
        *h = (struct hit){.t = INFINITY, .prim = HIT_NONE};
        return;
    }
    struct RTCRayHit rh;
    rh.ray.org_x = r->org[0];
    rh.ray.org_y = r->org[1];
    rh.ray.org_z = r->org[2];
    rh.ray.dir_x = r->dir[0];
    rh.ray.dir_y = r->dir[1];
    rh.ray.dir_z = r->dir[2];
    rh.ray.tnear = r->tmin;
    rh.ray.tfar = r->tmax;
    rh.ray.time = 0.0f;
    rh.ray.mask = UINT32_MAX;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    if (r->kind == RAY_SHADOW) {
        rtcOccluded1(w->t->es.scene, &w->ictx, &rh.ray);
        *h = (struct hit){.t = NAN, .prim = rh.ray.tfar == -INFINITY ? HIT_ANY : HIT_NONE};
        return;
    }
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(w->t->es.scene, &w->ictx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        *h = (struct hit){.t = INFINITY, .prim = HIT_NONE};
    else
        *h = (struct hit){.t = rh.ray.tfar, .u = rh.hit.u, .v = rh.hit.v, .prim = rh.hit.primID};
}

static void oracle_render_tile(void *worker, const struct tile *tile)
{
    struct oracle_worker *w = worker;
    w->ctx.log = frame_tile_log(w->job, tile);
    shade_acc_clear(w->acc, tile->w * tile->h);
    for (uint32_t y = 0; y < tile->h; y++) {
        for (uint32_t x = 0; x < tile->w; x++) {
            uint32_t top = 0;
            shade_primary(&w->ctx, tile->x + x, tile->y + y, y * tile->w + x, &w->stack[top++]);
            while (top) {
                struct ray r = w->stack[--top];
                struct hit h;
                oracle_trace1(w, &r, &h);
                const struct scene_shading *rec = NULL;
                if (h.prim < HIT_ANY && r.kind != RAY_SHADOW)
                    rec = shade_fetch_record(&w->ctx, h.prim, NULL);
                top += shade_result(&w->ctx, &r, &h, rec, w->acc, &w->stack[top]);
            }
        }
    }
    shade_tile_store(&w->ctx, tile, w->acc, w->job->frame, w->job->sc.width);
}

static void oracle_trace_rays(void *worker, const struct tile *chunk)
{
    struct oracle_worker *w = worker;
    const struct ray *rays = ea_host_ptr(w->job->rays);
    struct hit *hits = ea_host_ptr(w->job->hits);
    for (uint32_t i = chunk->x; i < chunk->x + chunk->w; i++)
        oracle_trace1(w, &rays[i], &hits[i]);
    w->ctx.ctr->rays += chunk->w;
}

static void oracle_worker_end(void *worker)
{
    struct oracle_worker *w = worker;
    free(w->acc);
    free(w->stack);
    free(w);
}

const struct tracer_ops embree_tracer = {
    .name = "embree",
    .summary = "Embree 3 single rays (rtcIntersect1): the reference and oracle",
    .on_runtime = false,
    .build = oracle_build,
    .worker_begin = oracle_worker_begin,
    .render_tile = oracle_render_tile,
    .trace_rays = oracle_trace_rays,
    .worker_end = oracle_worker_end,
    .destroy = oracle_destroy,
};
