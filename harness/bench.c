/* rtbench bench: a tracer against an opponent (Embree single rays by
 * default, or Embree's 16-wide packets with --vs embree16) on the same work
 * in one run, as ratios of medians (its JSON: docs/ARCHITECTURE.md).
 *
 *   build   both builds, repeated and interleaved;
 *   render  the same image, repeats interleaved A B / B A so drift and
 *           turbo effects fall on both alike;
 *   trace   tracing alone: every ray of one render of the tracer (primary,
 *           secondary, shadow; in the tracer's own order, so a packet
 *           tracer's packets stay packets) re-traced by both, interleaved.
 * ratio = opponent_ms / tracer_ms: above 1 the tracer is faster. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/run.h"
#include "harness/stats.h"
#include "scenes/scene.h"

#define DEFAULT_REPEATS 5

struct side {
    const char *name;
    struct run_setup s;
    double *build_ms, *render_ms, *trace_ms;
    struct stats build, render, trace;
};

/* Times one fresh build of tracer over the scene of base. */
static enum err_status time_build(const struct run_setup *base, const char *tracer,
                                  const struct tracer_desc *desc, double *ms, struct err *e)
{
    struct run_setup x;
    enum err_status st = run_setup_same_scene(base, tracer, desc, &x, e);
    if (st == ERR_OK)
        *ms = x.build.build_ms;
    run_teardown(&x);
    return st;
}

static enum err_status time_render(struct side *sd, const struct render_opts *o, unsigned spes,
                                   double *ms, uint64_t *rays, struct err *e)
{
    struct run_render r;
    enum err_status st = run_render(&sd->s, o, spes, &r, e);
    if (st == ERR_OK) {
        *ms = r.render_ms;
        if (rays)
            *rays = r.res.spe.sum.rays;
    }
    run_render_free(&r);
    return st;
}

static enum err_status time_trace(struct side *sd, const struct ray *rays, struct hit *hits,
                                  uint32_t n, const struct render_opts *o, double *ms,
                                  struct err *e)
{
    struct render_result r;
    enum err_status st = frame_trace(sd->s.ops, sd->s.tracer, sd->s.scene, rays, hits, n, o, &r, e);
    *ms = r.wall_ms;
    render_result_free(&r);
    return st;
}

static cJSON *side_json(const struct side *sd)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "tracer", sd->name);
    cJSON_AddItemToObject(j, "build_ms", stats_json(&sd->build));
    cJSON_AddItemToObject(j, "render_ms", stats_json(&sd->render));
    cJSON_AddItemToObject(j, "trace_ms", stats_json(&sd->trace));
    cJSON_AddStringToObject(j, "build_detail", sd->s.build.detail);
    return j;
}

static double ratio(double opponent, double tracer) { return tracer > 0 ? opponent / tracer : 0; }

enum err_status cmd_bench(const struct cli *c, struct err *e)
{
    unsigned repeats = c->repeats ? c->repeats : DEFAULT_REPEATS;
    struct side a = {.name = c->tracer}, b = {.name = c->vs};
    double *times = calloc(6 * (size_t)repeats, sizeof *times);
    if (!times)
        return err_set(e, ERR_NOMEM, "out of memory");
    a.build_ms = times, a.render_ms = times + repeats, a.trace_ms = times + 2 * repeats;
    b.build_ms = times + 3 * repeats, b.render_ms = times + 4 * repeats;
    b.trace_ms = times + 5 * repeats;
    enum err_status st = run_setup(c->scene, &c->load, a.name, &c->desc, &a.s, e);
    if (st == ERR_OK)
        st = run_setup_same_scene(&a.s, b.name, &c->desc, &b.s, e);
    struct render_opts o = c->render;
    frame_opts_defaults(&o);
    uint64_t rays = 0;
    for (unsigned r = 0; st == ERR_OK && r < repeats; r++) {
        st = time_build(&a.s, a.name, &c->desc, &a.build_ms[r], e);
        if (st == ERR_OK)
            st = time_build(&a.s, b.name, &c->desc, &b.build_ms[r], e);
    }
    double dummy;
    for (unsigned r = 0; st == ERR_OK && r < c->warmup; r++) {
        st = time_render(&a, &o, c->spes, &dummy, NULL, e);
        if (st == ERR_OK)
            st = time_render(&b, &o, c->spes, &dummy, NULL, e);
    }
    for (unsigned r = 0; st == ERR_OK && r < repeats; r++) {
        struct side *first = r % 2 ? &b : &a, *second = r % 2 ? &a : &b;
        st = time_render(first, &o, c->spes, &first->render_ms[r], first == &a ? &rays : NULL, e);
        if (st == ERR_OK)
            st = time_render(second, &o, c->spes, &second->render_ms[r],
                             second == &a ? &rays : NULL, e);
    }
    /* The tracer's own rays of one render, for tracing alone. */
    struct ray *batch = NULL;
    struct hit *hits = NULL;
    uint32_t n = 0;
    if (st == ERR_OK) {
        struct render_opts rec = o;
        rec.record_rays = true;
        struct run_render r;
        st = run_render(&a.s, &rec, c->spes, &r, e);
        if (st == ERR_OK) {
            if (r.res.log.n > UINT32_MAX)
                st = err_set(e, ERR_LIMIT, "bench: too many rays to replay");
            n = (uint32_t)r.res.log.n;
            batch = malloc((n ? n : 1) * sizeof *batch);
            hits = malloc((n ? n : 1) * sizeof *hits);
            if (!batch || !hits)
                st = err_set(e, ERR_NOMEM, "bench: out of memory for %u rays", n);
            for (uint32_t i = 0; st == ERR_OK && i < n; i++)
                batch[i] = r.res.log.rec[i].ray;
        }
        run_render_free(&r);
    }
    for (unsigned r = 0; st == ERR_OK && r < c->warmup; r++) {
        st = time_trace(&a, batch, hits, n, &o, &dummy, e);
        if (st == ERR_OK)
            st = time_trace(&b, batch, hits, n, &o, &dummy, e);
    }
    for (unsigned r = 0; st == ERR_OK && r < repeats; r++) {
        struct side *first = r % 2 ? &b : &a, *second = r % 2 ? &a : &b;
        st = time_trace(first, batch, hits, n, &o, &first->trace_ms[r], e);
        if (st == ERR_OK)
            st = time_trace(second, batch, hits, n, &o, &second->trace_ms[r], e);
    }
    if (st == ERR_OK) {
        struct side *sides[2] = {&a, &b};
        for (int i = 0; i < 2; i++) {
            sides[i]->build = stats_of(sides[i]->build_ms, repeats);
            sides[i]->render = stats_of(sides[i]->render_ms, repeats);
            sides[i]->trace = stats_of(sides[i]->trace_ms, repeats);
        }
        double r_render = ratio(b.render.median, a.render.median);
        double r_trace = ratio(b.trace.median, a.trace.median);
        double r_build = ratio(b.build.median, a.build.median);
        double tti_a = a.build.median + a.render.median, tti_b = b.build.median + b.render.median;
        if (c->json) {
            cJSON *j = cJSON_CreateObject();
            cJSON_AddStringToObject(j, "scene", a.s.scene->name);
            cJSON_AddStringToObject(j, "tracer", a.name);
            cJSON_AddStringToObject(j, "vs", b.name);
            run_stamp_json(j, c);
            cJSON_AddNumberToObject(j, "width", o.width);
            cJSON_AddNumberToObject(j, "height", o.height);
            cJSON_AddNumberToObject(j, "depth", o.shade.max_depth);
            cJSON_AddNumberToObject(j, "workers", o.spe.workers);
            char tile[32];
            snprintf(tile, sizeof tile, "%ux%u", o.tile_w, o.tile_h);
            cJSON_AddStringToObject(j, "tile", tile);
            cJSON_AddNumberToObject(j, "repeats", repeats);
            cJSON_AddNumberToObject(j, "rays", (double)rays);
            cJSON_AddNumberToObject(j, "trace_rays", n);
            cJSON_AddNumberToObject(j, "tracer_ms", a.render.median);
            cJSON_AddNumberToObject(j, "vs_ms", b.render.median);
            cJSON_AddNumberToObject(j, "ratio", r_render);
            cJSON_AddNumberToObject(j, "trace_tracer_ms", a.trace.median);
            cJSON_AddNumberToObject(j, "trace_vs_ms", b.trace.median);
            cJSON_AddNumberToObject(j, "trace_ratio", r_trace);
            cJSON_AddNumberToObject(j, "build_tracer_ms", a.build.median);
            cJSON_AddNumberToObject(j, "build_vs_ms", b.build.median);
            cJSON_AddNumberToObject(j, "build_ratio", r_build);
            cJSON_AddNumberToObject(j, "tti_ratio", ratio(tti_b, tti_a));
            cJSON_AddItemToObject(j, "tracer_detail", side_json(&a));
            cJSON_AddItemToObject(j, "vs_detail", side_json(&b));
            run_print_json(j, stdout);
            cJSON_Delete(j);
        } else {
            printf("%s: %s against %s%s%s, %ux%u, depth %u, %u workers, tile %ux%u, %u repeats "
                   "(medians; ratio = %s / %s, above 1 means %s is faster)\n",
                   a.s.scene->name, a.name, b.name,
                   c->desc.embree_max_isa ? " at most " : "",
                   c->desc.embree_max_isa ? c->desc.embree_max_isa : "", o.width, o.height,
                   o.shade.max_depth, o.spe.workers, o.tile_w, o.tile_h, repeats, b.name, a.name,
                   a.name);
            printf("  %-14s %12s %12s %8s\n", "", a.name, b.name, "ratio");
            printf("  %-14s %9.2f ms %9.2f ms %8.3f\n", "build", a.build.median, b.build.median,
                   r_build);
            printf("  %-14s %9.2f ms %9.2f ms %8.3f   (%llu rays)\n", "render",
                   a.render.median, b.render.median, r_render, (unsigned long long)rays);
            printf("  %-14s %9.2f ms %9.2f ms %8.3f\n", "time-to-image", tti_a, tti_b,
                   ratio(tti_b, tti_a));
            printf("  %-14s %9.2f ms %9.2f ms %8.3f   (%u recorded rays)\n", "trace alone",
                   a.trace.median, b.trace.median, r_trace, n);
            printf("  spread (min-max): render %.1f-%.1f / %.1f-%.1f ms, trace %.1f-%.1f / "
                   "%.1f-%.1f ms\n",
                   a.render.min, a.render.max, b.render.min, b.render.max, a.trace.min,
                   a.trace.max, b.trace.min, b.trace.max);
        }
    }
    free(batch);
    free(hits);
    free(times);
    run_teardown(&b.s);
    run_teardown(&a.s);
    return st;
}
