/* Hand-built scenes and rays of the tracer tests: see fixture.h. */
#include "tests/fixture.h"

#include <criterion/criterion.h>

#include <string.h>

#include "scenes/scene.h"
#include "tracers/frame.h"
#include "tracers/tracer.h"

struct scene *fixture_scene_begin(const char *name)
{
    struct scene *s = scene_new(name);
    cr_assert_not_null(s);
    struct err e = {0};
    struct material m = {.ambient = {1, 1, 1}, .diffuse = {0.8f, 0.8f, 0.8f}, .ior = 1.0f,
                         .texture = -1};
    cr_assert_eq(scene_add_material(s, &m, &e), 0, "%s", e.msg);
    return s;
}

uint32_t fixture_tri(struct scene *s, const float a[3], const float b[3], const float c[3])
{
    float v[3][3];
    memcpy(v[0], a, sizeof v[0]);
    memcpy(v[1], b, sizeof v[1]);
    memcpy(v[2], c, sizeof v[2]);
    struct err e = {0};
    cr_assert_eq(scene_add_triangle(s, (const float(*)[3])v, NULL, NULL, 0, &e), ERR_OK, "%s",
                 e.msg);
    return s->ntris - 1;
}

void fixture_box(struct scene *s, const float lo[3], const float hi[3])
{
    float v[8][3];
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 3; k++)
            v[i][k] = (i >> k) & 1 ? hi[k] : lo[k];
    static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                    {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (int f = 0; f < 6; f++) {
        fixture_tri(s, v[faces[f][0]], v[faces[f][1]], v[faces[f][2]]);
        fixture_tri(s, v[faces[f][0]], v[faces[f][2]], v[faces[f][3]]);
    }
}

void fixture_scene_end(struct scene *s)
{
    struct err e = {0};
    cr_assert_eq(scene_finalize(s, &e), ERR_OK, "%s", e.msg);
}

struct ray fixture_ray(const float o[3], const float d[3], float tmin, float tmax,
                       enum ray_kind kind)
{
    struct ray r;
    memset(&r, 0, sizeof r);
    memcpy(r.org, o, sizeof r.org);
    memcpy(r.dir, d, sizeof r.dir);
    r.tmin = tmin;
    r.tmax = tmax;
    r.weight[0] = r.weight[1] = r.weight[2] = 1.0f;
    r.kind = (uint8_t)kind;
    return r;
}

struct spe_counters fixture_trace(const struct tracer_ops *ops, const struct scene *s,
                                  const struct tracer_desc *desc, const struct ray *rays,
                                  struct hit *hits, uint32_t n, unsigned workers)
{
    struct err e = {0};
    struct tracer *t = NULL;
    struct build_stats bs;
    cr_assert_eq(ops->build(s, desc, &t, &bs, &e), ERR_OK, "%s build: %s", ops->name, e.msg);
    struct render_opts o = {0};
    o.spe.workers = workers;
    struct render_result res;
    for (uint32_t i = 0; i < n; i++)
        hits[i] = (struct hit){.t = -1.0f, .prim = 0xdeadbeefu};
    cr_assert_eq(frame_trace(ops, t, s, rays, hits, n, &o, &res, &e), ERR_OK, "%s trace: %s",
                 ops->name, e.msg);
    struct spe_counters c = res.spe.sum;
    render_result_free(&res);
    ops->destroy(t);
    return c;
}

struct fixture_image fixture_render(const struct tracer_ops *ops, struct tracer *t,
                                    const struct scene *s, const struct render_opts *o)
{
    struct render_result r;
    struct err e = {0};
    cr_assert_eq(frame_render(ops, t, s, o, &r, &e), ERR_OK, "%s render %ux%u, %u workers: %s",
                 ops->name, o->tile_w, o->tile_h, o->spe.workers, e.msg);
    struct fixture_image im = {r.frame, (size_t)r.width * r.height * 4 * sizeof(float),
                               r.spe.sum};
    r.frame = NULL;
    render_result_free(&r);
    return im;
}

void fixture_expect_walk_on_only(const struct spe_counters *on, const struct spe_counters *off)
{
    cr_assert_gt(on->walk_ons, 0, "walk-on is on by default and must walk on here");
    cr_assert_eq(off->walk_ons, 0);
    cr_assert_gt(on->atomic_exposed, off->atomic_exposed);
    cr_assert_eq(off->cells_stepped, on->cells_stepped);
    cr_assert_eq(off->subcells_stepped, on->subcells_stepped);
    cr_assert_eq(off->box_tests, on->box_tests);
    cr_assert_eq(off->box_culls, on->box_culls);
    cr_assert_eq(off->cells_visited, on->cells_visited);
    cr_assert_eq(off->packet_tests, on->packet_tests);
    cr_assert_eq(off->rays, on->rays);
}
