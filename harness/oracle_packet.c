/* Embree's packet mode as a second host reference ("embree16"): Embree 3
 * 16-wide packets (rtcIntersect16 / rtcOccluded16) over the same BVH as the
 * "embree" reference, through the shared shading.
 *
 * It mirrors the BIH packet tracer's ray flow (tracers/bih_packet/), so
 * "Embree's 16-wide packets on the same packets" means the same thing:
 * primary rays in 4x4 pixel packets; the rays a packet's shading spawns
 * regrouped by kind, in the order they occur, into packets of 16 (shadow
 * rays of all lights together), lanes of rays that died left invalid;
 * packets traced depth first. Trace jobs take consecutive groups of 16 rays
 * of the chunk as packets, with a valid mask for the ragged last group.
 *
 * The build is Embree's default, as for harness/oracle.c (harness/embree_scene.c). */
#include <embree3/rtcore.h>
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

#define E16 16u /* rays per packet */
#define E16_SHADOW_CAP (E16 * SCENE_MAX_LIGHTS)

struct tracer {
    struct embree_scene es;
};

/* A packet in flight: rays 0..n-1, lane i live if bit i of lanes. */
struct e16_packet {
    struct ray ray[E16];
    unsigned n, lanes, depth;
};

/* One worker's state (host memory: the reference has no local store). */
struct e16_worker {
    struct RTCRayHit16 rh; /* first: 64-byte aligned with the struct */
    struct tracer *t;
    const struct job *job;
    struct shade_ctx ctx;
    struct RTCIntersectContext ictx;
    struct pixel_acc *acc;
    struct e16_packet *pend;
    unsigned npend, pend_cap;
    struct e16_packet cur, refl, refr;
    struct ray shadow[E16_SHADOW_CAP];
    unsigned nshadow;
    struct ray spawn[SHADE_MAX_SPAWN];
    struct hit hits[E16];
};

static void e16_destroy(struct tracer *t)
{
    if (!t)
        return;
    embree_scene_release(&t->es);
    free(t);
}

static enum err_status e16_build(const struct scene *s, const struct tracer_desc *desc,
                                 struct tracer **out, struct build_stats *stats, struct err *e)
{
    *out = NULL;
    struct tracer *t = calloc(1, sizeof *t);
    if (!t)
        return err_set(e, ERR_NOMEM, "out of memory");
    enum err_status st =
        embree_scene_build(&t->es, s, desc->build_threads, desc->embree_max_isa,
                           desc->watertight, "default quality, 16-wide packets", stats, e);
    if (st != ERR_OK) {
        free(t);
        return st;
    }
    *out = t;
    return ERR_OK;
}

static void *e16_worker_begin(struct tracer *t, struct spe *spe, const struct job *job)
{
    uint32_t npix = job->sched.tile_w * job->sched.tile_h;
    struct e16_worker *w = aligned_alloc(64, (sizeof *w + 63) & ~(size_t)63);
    if (w) {
        memset(w, 0, sizeof *w);
        w->pend_cap = job->shade.max_depth + 2;
        w->acc = malloc(((size_t)npix ? npix : 1) * sizeof *w->acc);
        w->pend = malloc(w->pend_cap * sizeof *w->pend);
    }
    if (!w || !w->acc || !w->pend) {
        if (w) {
            free(w->acc);
            free(w->pend);
            free(w);
        }
        spe_fail(spe, ERR_NOMEM, "embree16 worker: out of memory for a %u-pixel tile", npix);
        return NULL;
    }
    w->t = t;
    w->job = job;
    w->ctx = (struct shade_ctx){.sc = &job->sc, .opts = &job->shade, .ctr = spe_counters(spe)};
    rtcInitIntersectContext(&w->ictx);
    return w;
}

/* Traces rays[0..n) as one packet, lanes in `lanes`; results into h. Shadow
 * rays go through rtcOccluded16, the others through rtcIntersect16. */
static void e16_trace(struct e16_worker *w, const struct ray *rays, unsigned n, unsigned lanes,
                      struct hit *h)
{
    struct RTCRayHit16 *rh = &w->rh;
    _Alignas(64) int valid_hit[E16], valid_occ[E16];
    unsigned nhit = 0, nocc = 0;
    for (unsigned i = 0; i < E16; i++) {
        bool live = i < n && (lanes >> i & 1u);
        const struct ray *r = live ? &rays[i] : NULL;
        /* Embree asserts on invalid rays: they stay out of the packet (misses). */
        live = live && ray_valid(r);
        valid_hit[i] = live && r->kind != RAY_SHADOW ? -1 : 0;
        valid_occ[i] = live && r->kind == RAY_SHADOW ? -1 : 0;
        nhit += valid_hit[i] != 0;
        nocc += valid_occ[i] != 0;
        if (!live)
            continue;
        rh->ray.org_x[i] = r->org[0];
        rh->ray.org_y[i] = r->org[1];
        rh->ray.org_z[i] = r->org[2];
        rh->ray.dir_x[i] = r->dir[0];
        rh->ray.dir_y[i] = r->dir[1];
        rh->ray.dir_z[i] = r->dir[2];
        rh->ray.tnear[i] = r->tmin;
        rh->ray.tfar[i] = r->tmax;
        rh->ray.time[i] = 0.0f;
        rh->ray.mask[i] = UINT32_MAX;
        rh->ray.id[i] = i;
        rh->ray.flags[i] = 0;
        rh->hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh->hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
    }
    if (nhit)
        rtcIntersect16(valid_hit, w->t->es.scene, &w->ictx, rh);
    if (nocc)
        rtcOccluded16(valid_occ, w->t->es.scene, &w->ictx, &rh->ray);
    for (unsigned i = 0; i < n; i++) {
        if (valid_occ[i])
            h[i] = (struct hit){.t = NAN,
                                .prim = rh->ray.tfar[i] == -INFINITY ? HIT_ANY : HIT_NONE};
        else if (!valid_hit[i] || rh->hit.geomID[i] == RTC_INVALID_GEOMETRY_ID)
            h[i] = (struct hit){.t = INFINITY, .prim = HIT_NONE};
        else
            h[i] = (struct hit){.t = rh->ray.tfar[i], .u = rh->hit.u[i], .v = rh->hit.v[i],
                                .prim = rh->hit.primID[i]};
    }
}

static void e16_add(struct e16_packet *p, const struct ray *r)
{
    p->ray[p->n] = *r;
    p->lanes |= 1u << p->n;
    p->n++;
}

/* Traces and shades w->cur, traces its shadow rays 16 at a time, and pushes
 * its reflection and refraction packets. */
static void e16_process(struct e16_worker *w)
{
    struct e16_packet *p = &w->cur;
    e16_trace(w, p->ray, p->n, p->lanes, w->hits);
    w->refl = (struct e16_packet){.depth = p->depth + 1};
    w->refr = (struct e16_packet){.depth = p->depth + 1};
    for (unsigned i = 0; i < p->n; i++) {
        if (!(p->lanes >> i & 1u))
            continue;
        const struct scene_shading *rec = NULL;
        if (w->hits[i].prim < HIT_ANY)
            rec = shade_fetch_record(&w->ctx, w->hits[i].prim, NULL);
        unsigned ns = shade_result(&w->ctx, &p->ray[i], &w->hits[i], rec, w->acc, w->spawn);
        for (unsigned j = 0; j < ns; j++) {
            const struct ray *s = &w->spawn[j];
            if (s->kind == RAY_SHADOW)
                w->shadow[w->nshadow++] = *s;
            else
                e16_add(s->kind == RAY_REFRACT ? &w->refr : &w->refl, s);
        }
    }
    struct hit h[E16];
    for (unsigned f = 0; f < w->nshadow; f += E16) {
        unsigned n = w->nshadow - f < E16 ? w->nshadow - f : E16;
        e16_trace(w, &w->shadow[f], n, (1u << n) - 1u, h);
        for (unsigned i = 0; i < n; i++)
            shade_result(&w->ctx, &w->shadow[f + i], &h[i], NULL, w->acc, w->spawn);
    }
    w->nshadow = 0;
    const struct e16_packet *kids[2] = {&w->refr, &w->refl};
    for (unsigned k = 0; k < 2; k++)
        if (kids[k]->n && w->npend < w->pend_cap)
            w->pend[w->npend++] = *kids[k];
}

static void e16_render_tile(void *worker, const struct tile *tile)
{
    struct e16_worker *w = worker;
    w->ctx.log = frame_tile_log(w->job, tile);
    shade_acc_clear(w->acc, tile->w * tile->h);
    for (uint32_t by = 0; by < tile->h; by += 4) {
        for (uint32_t bx = 0; bx < tile->w; bx += 4) {
            struct e16_packet *p = &w->cur;
            p->n = E16;
            p->lanes = 0;
            p->depth = 0;
            for (uint32_t j = 0; j < 4; j++)
                for (uint32_t i = 0; i < 4; i++) {
                    uint32_t x = bx + i, y = by + j;
                    if (x < tile->w && y < tile->h) {
                        shade_primary(&w->ctx, tile->x + x, tile->y + y, y * tile->w + x,
                                      &p->ray[4 * j + i]);
                        p->lanes |= 1u << (4 * j + i);
                    }
                }
            e16_process(w);
            while (w->npend) {
                w->cur = w->pend[--w->npend];
                e16_process(w);
            }
        }
    }
    shade_tile_store(&w->ctx, tile, w->acc, w->job->frame, w->job->sc.width);
}

static void e16_trace_rays(void *worker, const struct tile *chunk)
{
    struct e16_worker *w = worker;
    const struct ray *rays = ea_host_ptr(w->job->rays);
    struct hit *hits = ea_host_ptr(w->job->hits);
    for (uint32_t i = chunk->x; i < chunk->x + chunk->w; i += E16) {
        unsigned n = chunk->x + chunk->w - i < E16 ? chunk->x + chunk->w - i : E16;
        e16_trace(w, &rays[i], n, (1u << n) - 1u, &hits[i]);
    }
    w->ctx.ctr->rays += chunk->w;
}

static void e16_worker_end(void *worker)
{
    struct e16_worker *w = worker;
    free(w->acc);
    free(w->pend);
    free(w);
}

const struct tracer_ops embree16_tracer = {
    .name = "embree16",
    .summary = "Embree 3 16-wide packets (rtcIntersect16) in the BIH tracer's packet flow",
    .on_runtime = false,
    .build = e16_build,
    .worker_begin = e16_worker_begin,
    .render_tile = e16_render_tile,
    .trace_rays = e16_trace_rays,
    .worker_end = e16_worker_end,
    .destroy = e16_destroy,
};
