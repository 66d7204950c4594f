/* Every registered tracer on the same rays: invalid rays (NaN or infinite
 * origins and directions, a zero direction, a range with tmin > tmax) come
 * back as misses without crashing or hanging, and valid rays mixed in with
 * them still get Embree's answers; and Embree held to narrower instruction
 * sets is still the same oracle. Tracer-specific hard cases live in
 * test_grid.c, test_hgrid.c and test_bih.c. */
#include <criterion/criterion.h>
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness/embree_scene.h"
#include "harness/hardcases.h"
#include "harness/registry.h"
#include "harness/verify.h"
#include "scenes/scene.h"
#include "tests/fixture.h"
#include "tests/rng.h"
#include "tracers/frame.h"
#include "tracers/tracer.h"

#define NRAYS 64

static void make_rays(struct ray *rays)
{
    memset(rays, 0, NRAYS * sizeof *rays);
    for (int i = 0; i < NRAYS; i++) {
        /* Valid rays from a point inside the box, fanned out. */
        float a = 0.37f * (float)i, b = 0.11f * (float)i;
        rays[i].org[0] = 0.5f;
        rays[i].org[1] = 1.5f;
        rays[i].org[2] = 0.25f;
        rays[i].dir[0] = cosf(a) * cosf(b);
        rays[i].dir[1] = sinf(b);
        rays[i].dir[2] = sinf(a) * cosf(b);
        rays[i].tmax = INFINITY;
        rays[i].kind = i % 5 == 4 ? RAY_SHADOW : RAY_PRIMARY;
        if (rays[i].kind == RAY_SHADOW)
            rays[i].tmax = 3.0f;
    }
    /* Every fourth ray made invalid in a different way. */
    rays[0].org[0] = NAN;
    rays[4].org[1] = INFINITY;
    rays[8].dir[2] = NAN;
    rays[12].dir[0] = INFINITY;
    rays[16].org[2] = -INFINITY, rays[16].dir[0] = INFINITY;
    rays[20].dir[0] = rays[20].dir[1] = rays[20].dir[2] = 0.0f;
    rays[24].tmin = 2.0f, rays[24].tmax = 1.0f;
    rays[28].tmax = NAN;
    rays[32].org[0] = NAN, rays[32].kind = RAY_SHADOW;
}

Test(tracers, invalid_rays_miss_and_valid_ones_agree, .timeout = 120)
{
    struct err e = {0};
    struct scene *s = NULL;
    cr_assert_eq(scene_load("spherebox:tris=5000", NULL, &s, &e), ERR_OK, "%s", e.msg);
    struct ray rays[NRAYS];
    make_rays(rays);
    struct hit ref[NRAYS];
    unsigned n;
    const struct tracer_ops *const *all = registry_all(&n);
    const struct tracer_ops *oracle = registry_find("embree");
    for (unsigned pass = 0; pass < 2; pass++) {
        /* First the oracle, then every tracer against it. */
        for (unsigned k = 0; k < n; k++) {
            const struct tracer_ops *ops = pass == 0 ? oracle : all[k];
            struct tracer *t;
            struct build_stats bs;
            struct tracer_desc d = {0};
            cr_assert_eq(ops->build(s, &d, &t, &bs, &e), ERR_OK, "%s: %s", ops->name, e.msg);
            struct hit h[NRAYS];
            struct render_result res;
            struct render_opts o = {0};
            o.spe.workers = 2;
            cr_assert_eq(frame_trace(ops, t, s, rays, h, NRAYS, &o, &res, &e), ERR_OK,
                         "%s: %s", ops->name, e.msg);
            render_result_free(&res);
            ops->destroy(t);
            for (int i = 0; i < NRAYS; i++) {
                if (!ray_valid(&rays[i])) {
                    cr_assert_eq(h[i].prim, HIT_NONE, "%s: invalid ray %d hit %u", ops->name, i,
                                 h[i].prim);
                    continue;
                }
                if (pass == 0) {
                    ref[i] = h[i];
                    continue;
                }
                double dt;
                cr_assert_eq(verify_classify(&rays[i], &h[i], &ref[i], &dt), VERIFY_AGREE,
                             "%s: ray %d: prim %u t %g, Embree prim %u t %g", ops->name, i,
                             h[i].prim, (double)h[i].t, ref[i].prim, (double)ref[i].t);
            }
            if (pass == 0)
                break;
        }
    }
    unsigned valid = 0, hits = 0;
    for (int i = 0; i < NRAYS; i++)
        if (ray_valid(&rays[i])) {
            valid++;
            hits += ref[i].prim != HIT_NONE;
        }
    cr_assert_gt(hits, valid / 2, "rays from inside the box hit something (%u of %u)", hits, valid);
    cr_assert_eq(valid, NRAYS - 9);
    scene_free(s);
}

/* The Embree reference limited to narrower instruction sets (as narrow as
 * the grid tracers' 4-wide SSE, and narrower) is the same oracle: every ray
 * agrees with Embree at the CPU's widest set, and the build says which set
 * it was limited to. An unknown set is refused by name. */
Test(tracers, embree_at_a_narrower_isa_agrees_with_embree, .timeout = 120)
{
    struct err e = {0};
    struct scene *s = NULL;
    cr_assert_eq(scene_load("spherebox:tris=5000", NULL, &s, &e), ERR_OK, "%s", e.msg);
    enum { N = 4096 };
    static struct ray rays[N];
    static struct hit ref[N], h[N];
    for (int i = 0; i < N; i++) {
        /* A fan from inside the closed box: every ray hits a wall or a sphere. */
        float a = 0.0137f * (float)i, b = 1.3f * sinf(0.071f * (float)i);
        float o[3] = {0.5f, 1.5f, 0.25f};
        float d[3] = {cosf(a) * cosf(b), sinf(b), sinf(a) * cosf(b)};
        rays[i] = fixture_ray(o, d, 0.0f, INFINITY, RAY_PRIMARY);
    }
    const struct tracer_ops *oracle = registry_find("embree");
    struct tracer_desc widest = {0};
    fixture_trace(oracle, s, &widest, rays, ref, N, 2);
    const char *isas[] = {"sse4.2", "sse2"};
    for (unsigned k = 0; k < 2; k++) {
        struct tracer_desc d = {.embree_max_isa = isas[k]};
        struct tracer *t;
        struct build_stats bs;
        cr_assert_eq(oracle->build(s, &d, &t, &bs, &e), ERR_OK, "%s: %s", isas[k], e.msg);
        char want[32];
        snprintf(want, sizeof want, "at most %s", isas[k]);
        cr_assert(strstr(bs.detail, want), "build detail '%s' does not say '%s'", bs.detail,
                  want);
        oracle->destroy(t);
        /* The limit reaches Embree: its 8-wide ray kernels go (where the CPU
         * had them). */
        struct embree_scene es = {0}, limited = {0};
        cr_assert_eq(embree_scene_build(&es, s, 0, NULL, false, "widest", &bs, &e), ERR_OK, "%s",
                     e.msg);
        cr_assert_eq(embree_scene_build(&limited, s, 0, isas[k], false, "limited", &bs, &e),
                     ERR_OK, "%s", e.msg);
        ssize_t wide = rtcGetDeviceProperty(es.device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED);
        ssize_t narrow =
            rtcGetDeviceProperty(limited.device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED);
        if (wide)
            cr_assert_eq(narrow, 0, "%s: Embree still has 8-wide ray kernels", isas[k]);
        else
            cr_log_info("%s: this CPU has no 8-wide Embree kernels to lose", isas[k]);
        embree_scene_release(&es);
        embree_scene_release(&limited);
        fixture_trace(oracle, s, &d, rays, h, N, 2);
        unsigned hits = 0;
        for (int i = 0; i < N; i++) {
            double dt;
            cr_assert_eq(verify_classify(&rays[i], &h[i], &ref[i], &dt), VERIFY_AGREE,
                         "%s: ray %d: prim %u t %g, widest Embree prim %u t %g", isas[k], i,
                         h[i].prim, (double)h[i].t, ref[i].prim, (double)ref[i].t);
            hits += h[i].prim != HIT_NONE;
        }
        cr_assert_eq(hits, N, "%s: %u of %d rays from inside the closed box hit", isas[k], hits,
                     N);
    }
    struct tracer_desc bad = {.embree_max_isa = "sse5"};
    struct tracer *t = NULL;
    struct build_stats bs;
    cr_assert_eq(oracle->build(s, &bad, &t, &bs, &e), ERR_USAGE);
    cr_assert(strstr(e.msg, "sse5"), "message '%s' does not name the set", e.msg);
    scene_free(s);
}


/* Textures smaller than one 128-byte line (a 1x1 texture is 4 bytes, a 3x3
 * one 36) are read by the software cache in whole lines. Their texels come
 * from host_alloc, so the line is inside the texture's block: the block is
 * at least a line long, and every tracer renders such a scene (under
 * `make asan` a read past the block fails the test) to the same image as
 * the first tracer's (the Embree references included). */
Test(tracers, textures_smaller_than_a_line_are_read_inside_their_block, .timeout = 120)
{
    struct err e = {0};
    struct scene *s = scene_new("tiny textures");
    const uint8_t one[4] = {200, 40, 40, 255};
    uint8_t nine[9 * 4];
    for (int i = 0; i < 9; i++)
        nine[4 * i] = (uint8_t)(25 * i), nine[4 * i + 1] = 90, nine[4 * i + 2] = 160,
                 nine[4 * i + 3] = 255;
    int32_t t1 = scene_add_texture_image(s, 1, 1, one, &e);
    int32_t t3 = scene_add_texture_image(s, 3, 3, nine, &e);
    cr_assert(t1 >= 0 && t3 >= 0, "%s", e.msg);
    for (uint32_t t = 0; t < s->ntextures; t++)
        cr_assert_geq(malloc_usable_size(s->texel_blocks[t]), 128,
                      "texture %u's block is shorter than the line a cache fill reads", t);
    struct material m = {.diffuse = {1, 1, 1}, .ambient = {1, 1, 1}, .ior = 1, .texture = t1};
    uint32_t m1 = (uint32_t)scene_add_material(s, &m, &e);
    m.texture = t3;
    uint32_t m3 = (uint32_t)scene_add_material(s, &m, &e);
    /* Two quads facing the camera, one per texture. */
    const float quads[2][4][3] = {{{-2, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-2, 1, 0}},
                                  {{0, -1, 0}, {2, -1, 0}, {2, 1, 0}, {0, 1, 0}}};
    const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int q = 0; q < 2; q++) {
        const int idx[2][3] = {{0, 1, 2}, {0, 2, 3}};
        for (int k = 0; k < 2; k++) {
            float v[3][3], t[3][2];
            for (int c = 0; c < 3; c++) {
                memcpy(v[c], quads[q][idx[k][c]], sizeof v[c]);
                memcpy(t[c], uv[idx[k][c]], sizeof t[c]);
            }
            cr_assert_eq(scene_add_triangle(s, (const float(*)[3])v, NULL,
                                            (const float(*)[2])t, q ? m3 : m1, &e),
                         ERR_OK, "%s", e.msg);
        }
    }
    const float lp[3] = {0, 0, 5}, lc[3] = {1, 1, 1};
    cr_assert_eq(scene_add_light(s, lp, lc, 0, &e), ERR_OK);
    s->camera = (struct camera){{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 60.0f};
    cr_assert_eq(scene_finalize(s, &e), ERR_OK, "%s", e.msg);
    cr_assert(s->effects & EFFECT_TEXTURE);

    struct render_opts o = {0};
    o.width = 48, o.height = 32, o.tile_w = o.tile_h = 8, o.spe.workers = 2;
    unsigned n;
    const struct tracer_ops *const *all = registry_all(&n);
    struct fixture_image ref = {0};
    for (unsigned k = 0; k < n; k++) {
        struct tracer *t;
        struct build_stats bs;
        struct tracer_desc d = {0};
        cr_assert_eq(all[k]->build(s, &d, &t, &bs, &e), ERR_OK, "%s: %s", all[k]->name, e.msg);
        struct fixture_image im = fixture_render(all[k], t, s, &o);
        all[k]->destroy(t);
        if (!ref.px) {
            ref = im;
            continue;
        }
        cr_assert_eq(im.bytes, ref.bytes);
        cr_assert(memcmp(im.px, ref.px, im.bytes) == 0, "%s renders the tiny textures unlike %s",
                  all[k]->name, all[0]->name);
        free(im.px);
    }
    free(ref.px);
    scene_free(s);
}

/* Traces the n rays (from inside a closed mesh s, which where says) with
 * grid, hgrid and bih and each triangle test: every escape is logged, and
 * with the watertight test none is allowed. */
static void expect_no_watertight_escape(const struct scene *s, const struct ray *rays,
                                        struct hit *h, uint32_t n, const char *where)
{
    static const char *const tracers[] = {"grid", "hgrid", "bih"};
    for (int t = 0; t < 3; t++)
        for (int wt = 0; wt < 2; wt++) {
            struct tracer_desc desc = {.watertight = wt};
            fixture_trace(registry_find(tracers[t]), s, &desc, rays, h, n, 2);
            uint32_t escaped = 0;
            for (uint32_t i = 0; i < n; i++)
                escaped += h[i].prim == HIT_NONE;
            cr_log_info("%s, %s, %s: %u of %u rays escape", where, tracers[t],
                        wt ? "watertight" : "Moller-Trumbore", escaped, n);
            if (wt)
                cr_assert_eq(escaped, 0, "%s, watertight, %s: %u of %u rays escape", tracers[t],
                             where, escaped, n);
        }
}

/* Watertight through the one shared intersector: from inside a closed box
 * (8 shared vertices) no ray escapes, for grid, hgrid and BIH, at the
 * origin and 2.6e5 away (Embree's own verify suite checks a watertight
 * sphere near (148376, 1234, -223423)). A third of the rays aim exactly at
 * vertices and along the face diagonals the triangles share, where
 * Möller-Trumbore may slip through (reported). */
Test(tracers, watertight_rays_never_escape_a_closed_box_for_any_tracer, .timeout = 120)
{
    static const float centre[2][3] = {{0.5f, 0.5f, 0.5f}, {148376.0f, 1234.0f, -223423.0f}};
    enum { N = 30000 };
    struct ray *rays = calloc(N, sizeof *rays);
    struct hit *h = calloc(N, sizeof *h);
    cr_assert(rays && h);
    for (int c = 0; c < 2; c++) {
        struct scene *s = fixture_scene_begin("closed box");
        float lo[3], hi[3];
        for (int a = 0; a < 3; a++)
            lo[a] = centre[c][a] - 0.5f, hi[a] = centre[c][a] + 0.5f;
        fixture_box(s, lo, hi);
        fixture_scene_end(s);
        struct rng r = {(uint64_t)(7 + c)};
        for (uint32_t i = 0; i < N; i++) {
            float o[3], d[3];
            for (int a = 0; a < 3; a++)
                o[a] = rng_uniform(&r, lo[a] + 0.05f, hi[a] - 0.05f);
            if (i % 3 == 0) { /* at a vertex, or a point of a face diagonal */
                float t = i % 2 ? 1.0f : rng_uniform(&r, 0, 1);
                int f = (int)rng_below(&r, 3);
                for (int a = 0; a < 3; a++)
                    d[a] = (rng_below(&r, 2) ? hi[a] : lo[a]) - o[a];
                d[(f + 1) % 3] = lo[(f + 1) % 3] + t * (hi[(f + 1) % 3] - lo[(f + 1) % 3]) -
                                 o[(f + 1) % 3];
                d[(f + 2) % 3] = lo[(f + 2) % 3] + t * (hi[(f + 2) % 3] - lo[(f + 2) % 3]) -
                                 o[(f + 2) % 3];
            } else {
                rng_dir(&r, d);
            }
            rays[i] = fixture_ray(o, d, 0, INFINITY, RAY_PRIMARY);
        }
        char where[96];
        snprintf(where, sizeof where, "box at (%g, %g, %g)", (double)centre[c][0],
                 (double)centre[c][1], (double)centre[c][2]);
        expect_no_watertight_escape(s, rays, h, N, where);
        scene_free(s);
    }
    free(rays);
    free(h);
}

/* The watertight test on rtbench hardcases' closed geosphere (5120
 * triangles, shared vertices; a third of the rays aimed exactly at its
 * vertices and edges): no ray escapes for grid, hgrid and bih, from the
 * origin to 1e6 away, at every point float32 can hold (radius >= 64 float
 * steps of the centre: radius 1 at 1e6 is 16, and its rounded vertices
 * collapse 43 triangles). Radius 1e-3 at distance 100 and radius 1 at
 * 1.5e5 are where the grids lost a vertex on a cell wall before the
 * padding of grid_pad_floor (grid.h). Moller-Trumbore is logged. */
Test(tracers, watertight_rays_never_escape_a_closed_geosphere, .timeout = 240)
{
    static const double points[][2] = {{0, 1}, {100, 1e-3}, {1e4, 1}, {1.5e5, 1}, {1e6, 1e3}};
    enum { N = 20000 };
    struct ray *rays = calloc(N, sizeof *rays);
    struct hit *h = calloc(N, sizeof *h);
    cr_assert(rays && h);
    for (size_t p = 0; p < sizeof points / sizeof points[0]; p++) {
        double u[3] = {148376.0, 1234.0, -223423.0}, c[3];
        double l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        for (int k = 0; k < 3; k++)
            c[k] = points[p][0] * u[k] / l;
        struct err e = {0};
        struct scene *s = NULL;
        cr_assert_eq(hardcases_geosphere(c, points[p][1], 4, &s, &e), ERR_OK, "%s", e.msg);
        hardcases_inside_rays(s, c, points[p][1], 90 + p, rays, N);
        char where[96];
        snprintf(where, sizeof where, "geosphere at %g, radius %g", points[p][0], points[p][1]);
        expect_no_watertight_escape(s, rays, h, N, where);
        scene_free(s);
    }
    free(rays);
    free(h);
}

/* Extreme rays end cleanly and in bounded time (the test's timeout) for
 * every tracer and both tests, on rtbench hardcases' own generator:
 * direction components of +0, -0 and denormals, NaN and Inf in origins and
 * directions, tmax = inf, origins on the box's walls and corners and on the
 * planes k/16 and k/128 of it (cell and sub-cell walls of most
 * resolutions), rays in the plane of a face and grazing ones. Each of our
 * tracers' results is a miss or a hit on a real triangle at a distance in
 * (tmin, inf), and with the watertight test grid, hgrid and bih give the
 * same answers (one intersector, watertight traversals). Embree is logged,
 * not asserted: it reports hits with a NaN distance for hundreds of these
 * rays (denormal and zero direction components), so it cannot be the
 * reference here. */
Test(tracers, extreme_rays_end_cleanly_for_every_tracer, .timeout = 120)
{
    struct err e = {0};
    struct scene *s = NULL;
    cr_assert_eq(hardcases_extreme_scene(&s, &e), ERR_OK, "%s", e.msg);
    enum { N = 4000 };
    struct ray *rays = calloc(N, sizeof *rays);
    struct hit *h = calloc(N, sizeof *h), *ref = calloc(N, sizeof *ref);
    struct hit *first = calloc(N, sizeof *first);
    bool *in_plane = calloc(N, sizeof *in_plane);
    cr_assert(rays && h && ref && first && in_plane);
    hardcases_extreme_rays(42, rays, in_plane, N);
    static const char *const tracers[] = {"grid", "hgrid", "bih", "embree16"};
    for (int wt = 0; wt < 2; wt++) {
        struct tracer_desc desc = {.watertight = wt};
        fixture_trace(registry_find("embree"), s, &desc, rays, ref, N, 2);
        for (int t = 0; t < 4; t++) {
            fixture_trace(registry_find(tracers[t]), s, &desc, rays, h, N, 2);
            unsigned disagree = 0, bad_t = 0, vs_grid = 0;
            for (uint32_t i = 0; i < N; i++) {
                if (h[i].prim != HIT_NONE && h[i].prim != HIT_ANY) {
                    cr_assert_lt(h[i].prim, s->ntris, "%s: ray %u hit triangle %u of %u",
                                 tracers[t], i, h[i].prim, s->ntris);
                    bad_t += !(isfinite(h[i].t) && h[i].t > rays[i].tmin);
                }
                double dt;
                if (!in_plane[i] && verify_classify(&rays[i], &h[i], &ref[i], &dt) != VERIFY_AGREE)
                    disagree++;
                if (t == 0)
                    first[i] = h[i];
                else if (t < 3 && verify_classify(&rays[i], &h[i], &first[i], &dt) != VERIFY_AGREE)
                    vs_grid++;
            }
            cr_log_info("extreme rays, %s, %s: %u of %u disagree with Embree, %u with the "
                        "grid; %u hits at a distance not in (tmin, inf)",
                        tracers[t], wt ? "watertight" : "Moller-Trumbore", disagree, (unsigned)N,
                        vs_grid, bad_t);
            /* One intersector and a watertight traversal: the same answers. */
            if (wt && t < 3)
                cr_assert_eq(vs_grid, 0, "%s, watertight: %u extreme rays answered unlike the grid",
                             tracers[t], vs_grid);
            /* Our tracers' hits are clean; Embree's 16-wide packets are the
             * reference library's, reported. */
            if (t < 3)
                cr_assert_eq(bad_t, 0, "%s: %u hits at a distance not in (tmin, inf)", tracers[t],
                             bad_t);

        }
    }
    free(rays);
    free(h);
    free(ref);
    free(first);
    free(in_plane);
    scene_free(s);
}
