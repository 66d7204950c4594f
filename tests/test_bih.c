/* Tests of the packet BIH tracer (tracers/bih_packet/): the build's
 * invariants and hard cases, the packet traversal against itself (one packet
 * against 16 single rays, masked lanes) and against Embree on the same rays,
 * and the renders the worker program makes (workers, tile shapes, DMA modes,
 * local-store limits, lane counters).
 *
 * Worker programs never assert (a Criterion assertion must run on the
 * test's own thread): they record what they saw, and the test checks it
 * after spe_run() has joined the workers. */
#include <criterion/criterion.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cell/spe.h"
#include "harness/registry.h"
#include "scenes/scene.h"
#include "tracers/bih_packet/bih.h"
#include "tracers/frame.h"

/* Distances agree to this relative difference (docs/ARCHITECTURE.md, rtbench verify). */
#define REL_T 1e-4f

/* --- helpers ---------------------------------------------------------------- */

/* xorshift64 from a fixed seed, not tests/rng.h: this file's rays stay the
 * sequence its tests were written against. */
static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

/* Uniform in [lo, hi). */
static float rng_uniform(uint64_t *s, float lo, float hi)
{
    return lo + (hi - lo) * (float)(rng_next(s) >> 40) / (float)(1u << 24);
}

static void rng_dir(uint64_t *s, float d[3])
{
    float len;
    do {
        for (int a = 0; a < 3; a++)
            d[a] = rng_uniform(s, -1.0f, 1.0f);
        len = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    } while (len < 0.1f || len > 1.0f);
    for (int a = 0; a < 3; a++)
        d[a] /= len;
}

static struct ray make_ray(const float o[3], const float d[3], enum ray_kind kind, float tmax)
{
    struct ray r;
    memset(&r, 0, sizeof r);
    memcpy(r.org, o, sizeof r.org);
    memcpy(r.dir, d, sizeof r.dir);
    r.tmin = 0.0f;
    r.tmax = tmax;
    r.kind = (uint8_t)kind;
    return r;
}

static struct scene *load(const char *spec)
{
    struct scene *s;
    struct err e = {0};
    cr_assert_eq(scene_load(spec, NULL, &s, &e), ERR_OK, "%s", e.msg);
    return s;
}

static struct tracer *build(const struct tracer_ops *ops, const struct scene *s, uint32_t leaf)
{
    struct tracer_desc d = {.bih_leaf_size = leaf};
    struct tracer *t;
    struct build_stats bs;
    struct err e = {0};
    cr_assert_eq(ops->build(s, &d, &t, &bs, &e), ERR_OK, "%s build: %s", ops->name, e.msg);
    return t;
}

/* Traces n rays with ops (workers, DMA mode) into hits; returns the counters. */
static struct spe_counters trace(const struct tracer_ops *ops, struct tracer *t,
                                 const struct scene *s, const struct ray *rays, struct hit *hits,
                                 uint32_t n, unsigned workers, enum dma_mode dma)
{
    struct render_opts o = {.spe = {.workers = workers, .dma = dma}};
    struct render_result r;
    struct err e = {0};
    cr_assert_eq(frame_trace(ops, t, s, rays, hits, n, &o, &r, &e), ERR_OK, "%s: %s", ops->name,
                 e.msg);
    struct spe_counters c = r.spe.sum;
    render_result_free(&r);
    return c;
}

/* The contract of rtbench verify: hit/miss match, and the same triangle or
 * the same distance to 1e-4 relative. Shadow rays: occluded or not. */
static bool agrees(const struct ray *r, const struct hit *a, const struct hit *b)
{
    bool ha = a->prim != HIT_NONE, hb = b->prim != HIT_NONE;
    if (ha != hb)
        return false;
    if (!ha || r->kind == RAY_SHADOW)
        return true;
    if (a->prim == b->prim)
        return true;
    return fabsf(a->t - b->t) <= REL_T * fmaxf(fabsf(a->t), fabsf(b->t));
}

static bool same_hit(const struct hit *a, const struct hit *b)
{
    return a->prim == b->prim && memcmp(&a->t, &b->t, sizeof a->t) == 0 &&
           memcmp(&a->u, &b->u, sizeof a->u) == 0 && memcmp(&a->v, &b->v, sizeof a->v) == 0;
}

static struct render_result render(const struct tracer_ops *ops, struct tracer *t,
                                   const struct scene *s, uint32_t w, uint32_t h, unsigned depth,
                                   uint32_t tw, uint32_t th, unsigned workers, enum dma_mode dma)
{
    struct render_opts o = {.width = w,
                            .height = h,
                            .tile_w = tw,
                            .tile_h = th,
                            .spe = {.workers = workers, .dma = dma},
                            .shade = {.max_depth = depth}};
    struct render_result r;
    struct err e = {0};
    cr_assert_eq(frame_render(ops, t, s, &o, &r, &e), ERR_OK, "%s: %s", ops->name, e.msg);
    return r;
}

static void add_tri(struct scene *s, float a0, float a1, float a2, float b0, float b1, float b2,
                    float c0, float c1, float c2, uint32_t mat)
{
    const float v[3][3] = {{a0, a1, a2}, {b0, b1, b2}, {c0, c1, c2}};
    struct err e = {0};
    cr_assert_eq(scene_add_triangle(s, v, NULL, NULL, mat, &e), ERR_OK, "%s", e.msg);
}

static struct scene *new_scene(const char *name)
{
    struct scene *s = scene_new(name);
    cr_assert_not_null(s);
    struct material m = {.diffuse = {0.8f, 0.8f, 0.8f}, .ambient = {1, 1, 1}, .texture = -1};
    struct err e = {0};
    cr_assert_eq(scene_add_material(s, &m, &e), 0, "%s", e.msg);
    return s;
}

/* --- the build ---------------------------------------------------------------- */

Test(bih, invariants_hold_on_procedural_scenes)
{
    const char *specs[] = {"spherebox:tris=5000", "eye:tris=5000", "forest:tris=20000"};
    for (unsigned i = 0; i < sizeof specs / sizeof specs[0]; i++) {
        struct scene *s = load(specs[i]);
        for (uint32_t leaf = 1; leaf <= 8; leaf *= 2) {
            struct tracer *t = build(&bih_tracer, s, leaf);
            struct err e = {0};
            cr_expect_eq(bih_validate(t, s, &e), ERR_OK, "%s, leaf %u: %s", specs[i], leaf,
                         e.msg);
            cr_expect_leq(t->depth, BIH_MAX_DEPTH);
            cr_expect_gt(t->leaves, 1u, "%s: a real tree", specs[i]);
            cr_expect_gt(t->one_sided, 0u, "%s: empty space is cut off", specs[i]);
            bih_destroy(t);
        }
        scene_free(s);
    }
}

Test(bih, validate_catches_a_clip_plane_that_cuts_a_triangle)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 2);
    /* Move the root's left clip plane below what the left child holds. */
    struct bih_node *root = &t->lines[0].n[0];
    cr_assert_neq(root->word >> BIH_INDEX_BITS, BIH_AXIS_LEAF);
    root->clip[0] = -INFINITY;
    struct err e = {0};
    cr_expect_eq(bih_validate(t, s, &e), ERR_INPUT);
    cr_expect(strstr(e.msg, "outside its clip interval") != NULL, "message: %s", e.msg);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, identical_triangles_end_in_one_leaf, .timeout = 20)
{
    struct scene *s = new_scene("identical");
    for (int i = 0; i < 10000; i++)
        add_tri(s, -1, -1, 0, 1, -1, 0, 0, 1, 0, 0);
    struct err e = {0};
    cr_assert_eq(scene_finalize(s, &e), ERR_OK, "%s", e.msg);
    struct tracer *t = build(&bih_tracer, s, 2);
    cr_expect_eq(bih_validate(t, s, &e), ERR_OK, "%s", e.msg);
    cr_expect_eq(t->largest_leaf, 10000u, "no split can part identical triangles");
    cr_expect_leq(t->depth, BIH_MAX_DEPTH);
    /* And the leaf traces: a ray through the triangle hits one of them at 5. */
    float o[3] = {0.1f, 0.0f, -5.0f}, d[3] = {0, 0, 1};
    struct ray r = make_ray(o, d, RAY_PRIMARY, INFINITY);
    struct hit h;
    trace(&bih_tracer, t, s, &r, &h, 1, 1, DMA_PREFETCH);
    cr_expect_lt(h.prim, 10000u);
    cr_expect_float_eq(h.t, 5.0f, 1e-5f);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, overlapping_children_give_the_nearest_hit)
{
    /* A at z = 5 spans x in [0, 9] (box centre 4.5, left of the root split
     * at 5), B at z = 2 spans x in [6, 10] (centre 8, right): the children
     * overlap on [6, 9]. At y = 0, A covers x in [4.5, 9] and B x in [6, 8],
     * so a ray down x = 7 meets A in the left child and, nearer, B in the
     * right one. */
    struct scene *s = new_scene("overlap");
    add_tri(s, 0, -1, 5, 9, -1, 5, 9, 1, 5, 0);
    add_tri(s, 6, -1, 2, 10, -1, 2, 6, 1, 2, 0);
    struct err e = {0};
    cr_assert_eq(scene_finalize(s, &e), ERR_OK, "%s", e.msg);
    struct tracer *t = build(&bih_tracer, s, 1);
    const struct bih_node *root = bih_node_at(t, 0);
    cr_assert_eq(root->word >> BIH_INDEX_BITS, 0u, "root splits x");
    cr_assert_gt(root->clip[0], root->clip[1], "the children overlap (%g > %g)",
                 (double)root->clip[0], (double)root->clip[1]);
    /* Both direction signs along x, so each child is the near one once. */
    const float dxs[] = {0.0f, 1e-3f, -1e-3f, -0.0f};
    struct ray rays[4];
    struct hit hb[4], he[4];
    for (unsigned i = 0; i < 4; i++) {
        float o[3] = {7.0f, 0.0f, -1.0f}, d[3] = {dxs[i], 0.0f, 1.0f};
        rays[i] = make_ray(o, d, RAY_PRIMARY, INFINITY);
    }
    trace(&bih_tracer, t, s, rays, hb, 4, 1, DMA_PREFETCH);
    struct tracer *em = build(&embree_tracer, s, 0);
    trace(&embree_tracer, em, s, rays, he, 4, 1, DMA_PREFETCH);
    for (unsigned i = 0; i < 4; i++) {
        cr_expect_eq(hb[i].prim, 1u, "dx %g: B (t = 3) is nearer than A (t = 6), got %u",
                     (double)dxs[i], hb[i].prim);
        cr_expect_float_eq(hb[i].t, 3.0f, 1e-4f);
        cr_expect(agrees(&rays[i], &hb[i], &he[i]));
    }
    embree_tracer.destroy(em);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, empty_scene)
{
    struct scene *s = new_scene("empty");
    struct err e = {0};
    cr_assert_eq(scene_finalize(s, &e), ERR_OK, "%s", e.msg);
    struct tracer *t = build(&bih_tracer, s, 0);
    cr_expect_eq(bih_validate(t, s, &e), ERR_OK, "%s", e.msg);
    uint64_t seed = 7;
    struct ray rays[40];
    struct hit hits[40];
    for (unsigned i = 0; i < 40; i++) {
        float o[3] = {0, 0, 0}, d[3];
        rng_dir(&seed, d);
        rays[i] = make_ray(o, d, i % 5 ? RAY_PRIMARY : RAY_SHADOW, INFINITY);
    }
    trace(&bih_tracer, t, s, rays, hits, 40, 2, DMA_CHECKING);
    for (unsigned i = 0; i < 40; i++)
        cr_expect_eq(hits[i].prim, HIT_NONE, "ray %u", i);
    struct render_result r = render(&bih_tracer, t, s, 16, 8, 2, 8, 8, 1, DMA_CHECKING);
    for (unsigned i = 0; i < 16 * 8; i++)
        for (unsigned c = 0; c < 3; c++)
            cr_expect_float_eq(r.frame[4 * i + c], s->background[c], 1e-4f, "pixel %u", i);
    render_result_free(&r);
    bih_destroy(t);
    scene_free(s);
}

/* --- the traversal ---------------------------------------------------------------- */

Test(bih, random_rays_agree_with_embree)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    struct tracer *em = build(&embree_tracer, s, 0);
    enum { N = 4096 };
    struct ray *rays = malloc(N * sizeof *rays);
    struct hit *hb = malloc(N * sizeof *hb), *he = malloc(N * sizeof *he);
    cr_assert(rays && hb && he);
    uint64_t seed = 0x9E3779B97F4A7C15ull;
    float ext[3];
    for (int a = 0; a < 3; a++)
        ext[a] = s->bounds_hi[a] - s->bounds_lo[a];
    for (unsigned i = 0; i < N; i++) {
        /* Origins inside the box and up to half an extent outside; a tenth
         * are shadow rays of random length. */
        float o[3], d[3];
        for (int a = 0; a < 3; a++)
            o[a] = rng_uniform(&seed, s->bounds_lo[a] - 0.5f * ext[a],
                               s->bounds_hi[a] + 0.5f * ext[a]);
        rng_dir(&seed, d);
        bool shadow = i % 10 == 9;
        rays[i] = make_ray(o, d, shadow ? RAY_SHADOW : RAY_PRIMARY,
                           shadow ? rng_uniform(&seed, 0.0f, ext[0]) : INFINITY);
    }
    trace(&bih_tracer, t, s, rays, hb, N, 2, DMA_PREFETCH);
    trace(&embree_tracer, em, s, rays, he, N, 2, DMA_PREFETCH);
    unsigned agree = 0, hits = 0;
    for (unsigned i = 0; i < N; i++) {
        agree += agrees(&rays[i], &hb[i], &he[i]);
        hits += he[i].prim != HIT_NONE;
    }
    cr_expect_gt(hits, N / 4, "the rays should mostly hit something (%u of %u)", hits, N);
    /* The bar is 99.99 %: at most 0 of 4096 may disagree. */
    cr_expect_geq((double)agree / N, 0.9999, "%u of %u rays agree", agree, N);
    free(rays);
    free(hb);
    free(he);
    embree_tracer.destroy(em);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, mixed_sign_packet_equals_sixteen_single_rays)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    uint64_t seed = 12345;
    struct ray rays[16];
    float o[3];
    for (int a = 0; a < 3; a++)
        o[a] = 0.5f * (s->bounds_lo[a] + s->bounds_hi[a]);
    for (unsigned i = 0; i < 16; i++) {
        float d[3];
        rng_dir(&seed, d);
        /* Lanes 3 and 12 get an axis-parallel ray with zero components of both signs. */
        if (i == 3)
            d[0] = 0.0f, d[1] = -0.0f, d[2] = 1.0f;
        if (i == 12)
            d[0] = -0.0f, d[1] = 1.0f, d[2] = 0.0f;
        rays[i] = make_ray(o, d, i == 7 ? RAY_SHADOW : RAY_PRIMARY,
                           i == 7 ? 1.0f : INFINITY);
    }
    unsigned octants = 0;
    for (unsigned i = 0; i < 16; i++)
        octants |= 1u << ((signbit(rays[i].dir[0]) ? 1 : 0) | (signbit(rays[i].dir[1]) ? 2 : 0) |
                          (signbit(rays[i].dir[2]) ? 4 : 0));
    cr_assert_gt(__builtin_popcount(octants), 4, "the packet mixes direction signs");
    struct hit packet[16], single[16];
    struct spe_counters c = trace(&bih_tracer, t, s, rays, packet, 16, 1, DMA_CHECKING);
    cr_expect_eq(c.packets, (uint64_t)__builtin_popcount(octants),
                 "one masked pass per octant");
    for (unsigned i = 0; i < 16; i++)
        trace(&bih_tracer, t, s, &rays[i], &single[i], 1, 1, DMA_CHECKING);
    for (unsigned i = 0; i < 16; i++)
        cr_expect(same_hit(&packet[i], &single[i]), "lane %u: packet %u t %g, single %u t %g", i,
                  packet[i].prim, (double)packet[i].t, single[i].prim, (double)single[i].t);
    /* And both are right. */
    struct tracer *em = build(&embree_tracer, s, 0);
    struct hit ref[16];
    trace(&embree_tracer, em, s, rays, ref, 16, 1, DMA_PREFETCH);
    for (unsigned i = 0; i < 16; i++)
        cr_expect(agrees(&rays[i], &packet[i], &ref[i]), "lane %u against Embree", i);
    embree_tracer.destroy(em);
    bih_destroy(t);
    scene_free(s);
}

/* What the masked-lane program saw. */
struct lanes_arg {
    struct tracer *t;
    const struct job *job;
    struct ray rays[16];
    unsigned lanes;
    _Alignas(sizeof(vwf)) float tout[16], uout[16], vout[16];
    _Alignas(sizeof(vwf)) int32_t pout[16];
    bool ran;
};

#define SENTINEL_T 1e30f
#define SENTINEL_UV -7.0f
#define SENTINEL_PRIM 0x0BADF00D

static void prog_lanes(struct spe *spe, void *p)
{
    struct lanes_arg *a = p;
    void *w = bih_tracer.worker_begin(a->t, spe, a->job);
    struct bih_rays *r = ls_alloc(spe, "test packet", sizeof *r, _Alignof(struct bih_rays));
    if (!w || !r)
        return;
    bih_rays_load(r, a->rays, 16);
    /* Inactive lanes carry results a traversal would overwrite. */
    for (unsigned k = 0; k < BIH_VECS; k++) {
        vwb off = vwb_not(vwb_from_movemask((int)((a->lanes >> (VW_LANES * k)) & VW_MASK)));
        r->t[k] = vwf_select(off, vwf_splat(SENTINEL_T), r->t[k]);
        r->u[k] = vwf_select(off, vwf_splat(SENTINEL_UV), r->u[k]);
        r->v[k] = vwf_select(off, vwf_splat(SENTINEL_UV), r->v[k]);
        r->prim[k] = vwi_select(off, vwi_splat(SENTINEL_PRIM), r->prim[k]);
    }
    bih_trace_packet(w, r, a->lanes, 0, 0);
    for (unsigned k = 0; k < BIH_VECS; k++) {
        vwf_store(&a->tout[VW_LANES * k], r->t[k]);
        vwf_store(&a->uout[VW_LANES * k], r->u[k]);
        vwf_store(&a->vout[VW_LANES * k], r->v[k]);
        vwi_store(&a->pout[VW_LANES * k], r->prim[k]);
    }
    bih_tracer.worker_end(w);
    a->ran = true;
}

Test(bih, inactive_lanes_come_back_unchanged)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    /* aligned_alloc: the results are stored as vectors of the build's width. */
    struct lanes_arg *a = aligned_alloc(_Alignof(struct lanes_arg), sizeof *a);
    cr_assert_not_null(a);
    memset(a, 0, sizeof *a);
    a->t = t;
    /* Every ray starts at the camera and looks into the scene: traced, each would hit. */
    uint64_t seed = 99;
    for (unsigned i = 0; i < 16; i++) {
        float d[3], c[3];
        for (int k = 0; k < 3; k++)
            c[k] = 0.5f * (s->bounds_lo[k] + s->bounds_hi[k]) + rng_uniform(&seed, -0.1f, 0.1f);
        float len = 0.0f;
        for (int k = 0; k < 3; k++) {
            d[k] = c[k] - s->camera.eye[k];
            len += d[k] * d[k];
        }
        for (int k = 0; k < 3; k++)
            d[k] /= sqrtf(len);
        a->rays[i] = make_ray(s->camera.eye, d, RAY_PRIMARY, INFINITY);
    }
    struct job job = {.kind = JOB_TRACE, .ops = &bih_tracer, .tracer = t, .scene = s};
    struct shade_opts so = {0};
    shade_scene_init(&job.sc, s, 64, 64, &so);
    a->job = &job;
    const unsigned masks[] = {0x5A5Au, 0x0001u, 0x8000u, 0xFFFFu, 0x0F0Fu};
    struct hit ref[16];
    trace(&bih_tracer, t, s, a->rays, ref, 16, 1, DMA_PREFETCH);
    for (unsigned m = 0; m < sizeof masks / sizeof masks[0]; m++) {
        a->lanes = masks[m];
        a->ran = false;
        struct spe_desc d = {.workers = 1, .dma = DMA_CHECKING};
        struct err e = {0};
        cr_assert_eq(spe_run(&d, prog_lanes, a, NULL, &e), ERR_OK, "%s", e.msg);
        cr_assert(a->ran);
        for (unsigned i = 0; i < 16; i++) {
            if (masks[m] >> i & 1u) {
                cr_expect_eq((uint32_t)a->pout[i], ref[i].prim, "mask %04x lane %u", masks[m], i);
                cr_expect_eq(a->tout[i], ref[i].t, "mask %04x lane %u", masks[m], i);
                cr_expect_neq(ref[i].prim, HIT_NONE, "lane %u should hit", i);
            } else {
                cr_expect_eq(a->tout[i], SENTINEL_T, "mask %04x lane %u: t changed", masks[m], i);
                cr_expect_eq(a->uout[i], SENTINEL_UV, "mask %04x lane %u: u changed", masks[m], i);
                cr_expect_eq(a->vout[i], SENTINEL_UV, "mask %04x lane %u: v changed", masks[m], i);
                cr_expect_eq(a->pout[i], SENTINEL_PRIM, "mask %04x lane %u: prim changed",
                             masks[m], i);
            }
        }
    }
    free(a);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, trace_job_writes_only_its_rays)
{
    /* 20 rays: a packet of 16 and a ragged one of 4; the hits beyond stay untouched. */
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    struct ray rays[20];
    struct hit hits[32];
    uint64_t seed = 5;
    for (unsigned i = 0; i < 20; i++) {
        float d[3];
        rng_dir(&seed, d);
        rays[i] = make_ray(s->camera.eye, d, RAY_PRIMARY, INFINITY);
    }
    memset(hits, 0x5C, sizeof hits);
    trace(&bih_tracer, t, s, rays, hits, 20, 1, DMA_CHECKING);
    const uint8_t *b = (const uint8_t *)&hits[20];
    for (size_t i = 0; i < 12 * sizeof(struct hit); i++)
        cr_assert_eq(b[i], 0x5C, "byte %zu past the last hit was written", i);
    bih_destroy(t);
    scene_free(s);
}

/* --- rendering ---------------------------------------------------------------- */

Test(bih, frames_are_identical_across_workers_tiles_and_dma_modes)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    const uint32_t W = 96, H = 64;
    struct render_result a = render(&bih_tracer, t, s, W, H, 4, 32, 32, 1, DMA_PREFETCH);
    struct {
        uint32_t tw, th;
        unsigned workers;
        enum dma_mode dma;
    } runs[] = {{32, 32, 2, DMA_PREFETCH}, {20, 6, 1, DMA_PREFETCH}, {20, 6, 2, DMA_CHECKING},
                {96, 2, 2, DMA_EAGER}};
    for (unsigned i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        struct render_result b =
            render(&bih_tracer, t, s, W, H, 4, runs[i].tw, runs[i].th, runs[i].workers,
                   runs[i].dma);
        cr_expect(memcmp(a.frame, b.frame, (size_t)W * H * 4 * sizeof(float)) == 0,
                  "tile %ux%u, %u workers, dma %s: the frame differs", runs[i].tw, runs[i].th,
                  runs[i].workers, spe_dma_mode_name(runs[i].dma));
        cr_expect_eq(a.spe.sum.rays, b.spe.sum.rays);
        render_result_free(&b);
    }
    /* The same tiles on one or two workers: the same counts (caches restart per tile). */
    struct render_result c = render(&bih_tracer, t, s, W, H, 4, 32, 32, 2, DMA_PREFETCH);
    cr_expect_eq(a.spe.sum.node_visits, c.spe.sum.node_visits);
    cr_expect_eq(a.spe.sum.swc_hits, c.spe.sum.swc_hits);
    cr_expect_eq(a.spe.sum.swc_misses, c.spe.sum.swc_misses);
    cr_expect_eq(a.spe.sum.packet_tests, c.spe.sum.packet_tests);
    render_result_free(&c);
    /* And the image is Embree's, but for rounding at edges. */
    struct tracer *em = build(&embree_tracer, s, 0);
    struct render_result r = render(&embree_tracer, em, s, W, H, 4, 32, 32, 2, DMA_PREFETCH);
    unsigned off = 0;
    for (uint32_t i = 0; i < W * H; i++)
        for (unsigned k = 0; k < 3; k++)
            off += fabsf(a.frame[4 * i + k] - r.frame[4 * i + k]) > 1e-3f;
    cr_expect_leq(off, W * H * 3 / 100, "%u channels differ from Embree's image", off);
    render_result_free(&r);
    embree_tracer.destroy(em);
    render_result_free(&a);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, lane_utilisation_falls_with_depth_on_spherebox)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    struct render_result r = render(&bih_tracer, t, s, 128, 96, 6, 32, 32, 2, DMA_PREFETCH);
    const struct spe_counters *c = &r.spe.sum;
    double prev = 1.0;
    for (unsigned d = 0; d <= 3; d++) {
        cr_assert_gt(c->lanes_total_per_depth[d], 0u, "depth %u traced packets", d);
        double u = (double)c->lanes_active_per_depth[d] / (double)c->lanes_total_per_depth[d];
        cr_expect_lt(u, prev + 1e-12, "depth %u: utilisation %.3f after %.3f", d, u, prev);
        prev = u;
    }
    double u0 = (double)c->lanes_active_per_depth[0] / (double)c->lanes_total_per_depth[0];
    cr_expect_gt(u0, 0.95, "camera packets are nearly full (%.3f)", u0);
    cr_expect_lt(prev, 0.6 * u0, "depth 3 uses few lanes (%.3f)", prev);
    /* Every camera, reflection and refraction ray is one active lane once. */
    for (unsigned d = 0; d <= 6; d++)
        cr_expect_eq(c->lanes_active_per_depth[d], c->rays_per_depth[d], "depth %u", d);
    cr_expect_gt(c->node_visits, 0u);
    cr_expect_gt(c->leaf_visits, 0u);
    cr_expect_geq(c->tri_tests, c->packet_tests);
    cr_expect_leq(c->tri_tests, 4 * c->packet_tests);
    render_result_free(&r);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, an_absurd_tile_is_a_clear_error)
{
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    struct render_opts o = {.width = 4096, .height = 64, .tile_w = 4096, .tile_h = 4096,
                            .spe = {.workers = 2}};
    struct render_result r;
    struct err e = {0};
    cr_expect_eq(frame_render(&bih_tracer, t, s, &o, &r, &e), ERR_LIMIT, "%s", e.msg);
    cr_expect(strstr(e.msg, "local store") != NULL, "message names the limit: %s", e.msg);
    cr_expect(strstr(e.msg, "4096x4096") != NULL, "message names the tile: %s", e.msg);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, deepest_recursion_fits_the_local_store)
{
    /* Depth DEPTH_MAX with the paper's largest tile (1280 pixels). */
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t = build(&bih_tracer, s, 0);
    struct render_result r = render(&bih_tracer, t, s, 1280, 4, DEPTH_MAX, 1280, 1, 2, DMA_PREFETCH);
    cr_expect_gt(r.spe.sum.rays, 1280u * 4u);
    cr_expect_leq(r.spe.sum.ls_high_water, LS_SIZE);
    render_result_free(&r);
    bih_destroy(t);
    scene_free(s);
}

Test(bih, counts_repeat_across_builds)
{
    /* Later builds live at other heap addresses; the software caches must
     * still see the same sets, so CI can compare counts. */
    struct scene *s = load("spherebox:tris=5000");
    struct tracer *t0 = build(&bih_tracer, s, 0);
    /* What makes them repeat: set indices are address bits 7 to 15 at most
     * (64 KiB per way), and the arrays start on 64 KiB boundaries. */
    cr_expect_eq((uintptr_t)t0->lines % (64u * 1024u), 0u, "node lines at %p", (void *)t0->lines);
    cr_expect_eq((uintptr_t)t0->tris % (64u * 1024u), 0u, "triangle lines at %p", (void *)t0->tris);
    struct render_result a = render(&bih_tracer, t0, s, 64, 48, 4, 16, 16, 2, DMA_PREFETCH);
    cr_expect_gt(a.spe.sum.swc_misses, 0u);
    const size_t shifts[] = {200, 3 * 4096 + 640, 9000, 70000, 300000};
    for (unsigned i = 0; i < sizeof shifts / sizeof shifts[0]; i++) {
        void *spacer = malloc(shifts[i]);
        struct tracer *t = build(&bih_tracer, s, 0);
        struct render_result b = render(&bih_tracer, t, s, 64, 48, 4, 16, 16, 1, DMA_PREFETCH);
        cr_expect_eq(a.spe.sum.swc_hits, b.spe.sum.swc_hits, "shift %zu", shifts[i]);
        cr_expect_eq(a.spe.sum.swc_misses, b.spe.sum.swc_misses, "shift %zu", shifts[i]);
        cr_expect_eq(a.spe.sum.node_visits, b.spe.sum.node_visits, "shift %zu", shifts[i]);
        render_result_free(&b);
        bih_destroy(t);
        free(spacer);
    }
    render_result_free(&a);
    bih_destroy(t0);
    scene_free(s);
}

/* --build-threads changes how fast the BIH is built, never what is built:
 * 2, 3 and 7 threads give the node and triangle lines one thread gives,
 * byte for byte, with each triangle test (the subtrees the threads build
 * are fixed by the triangle count, and joined in order). */
Test(bih, builds_are_the_same_for_any_thread_count, .timeout = 60)
{
    struct scene *s = load("forest:tris=60000");
    for (int wt = 0; wt < 2; wt++) {
        struct tracer_desc d1 = {.build_threads = 1, .watertight = wt};
        struct tracer *one;
        struct build_stats bs;
        struct err e = {0};
        cr_assert_eq(bih_build(s, &d1, &one, &bs, &e), ERR_OK, "%s", e.msg);
        cr_assert_eq(bih_validate(one, s, &e), ERR_OK, "%s", e.msg);
        cr_assert_not_null(strstr(bs.detail, "subtrees on 1 build thread"), "%s", bs.detail);
        static const unsigned threads[] = {2, 3, 7};
        for (size_t k = 0; k < sizeof threads / sizeof threads[0]; k++) {
            struct tracer_desc dk = d1;
            dk.build_threads = threads[k];
            struct tracer *many;
            cr_assert_eq(bih_build(s, &dk, &many, &bs, &e), ERR_OK, "%s", e.msg);
            cr_assert_eq(one->nlines, many->nlines, "%u threads: node lines", threads[k]);
            cr_assert_eq(one->ntri_lines, many->ntri_lines, "%u threads", threads[k]);
            cr_assert(!memcmp(one->lines, many->lines, one->nlines * sizeof *one->lines),
                      "%u threads%s: the node lines differ", threads[k], wt ? ", watertight" : "");
            cr_assert(!memcmp(one->tris, many->tris, one->ntri_lines * sizeof *one->tris),
                      "%u threads%s: the triangle lines differ", threads[k],
                      wt ? ", watertight" : "");
            cr_assert_eq(one->depth, many->depth);
            cr_assert_eq(one->leaves, many->leaves);
            bih_destroy(many);
        }
        bih_destroy(one);
    }
    scene_free(s);
}
