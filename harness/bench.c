/* rtbench bench: a tracer against an opponent (Embree single rays by
 * default, or Embree's 16-wide packets with --vs embree16) on the same work
 * in one run, as ratios of medians (its JSON: docs/ARCHITECTURE.md). The
 * opponent runs twice: at its widest instruction set (what a user would
 * pick instead) and held to the tracer's own (embree_max_isa: sse4.2 for
 * the default build, avx2 or avx512 for the wide ones), side by side; with
 * --embree-max-isa it runs once, at the set asked.
 *
 *   build   every side's build, repeated and interleaved;
 *   render  the same image, the order turning each round (A B M, B M A,
 *           M A B) so drift and turbo effects fall on all sides alike;
 *   trace   tracing alone: every ray of one render of the tracer (primary,
 *           secondary, shadow; in the tracer's own order, so a packet
 *           tracer's packets stay packets) re-traced by every side.
 * ratio = opponent_ms / tracer_ms: above 1 the tracer is faster. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/embree_scene.h"
#include "harness/provenance.h"
#include "harness/run.h"
#include "harness/stats.h"
#include "scenes/scene.h"

#define DEFAULT_REPEATS 5

struct side {
    const char *name;
    const struct tracer_desc *desc;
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

/* The side to run i-th in round r: every order of the sides in turn (A B M,
 * B M A, M A B, M B A, A M B, B A M; A B, B A), so over whole cycles each
 * side runs first, middle and last equally often and drift falls on all
 * sides alike. */
static struct side *side_at(struct side *const *sides, unsigned n, unsigned r, unsigned i)
{
    static const unsigned three[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                         {2, 1, 0}, {0, 2, 1}, {1, 0, 2}};
    return n == 3 ? sides[three[r % 6][i]] : sides[(r + i) % n];
}

/* The instruction set of Embree's kernels that matches this build's own
 * (harness/provenance.h: sse4.2 for the default 4-lane build, avx2 and
 * avx512 for the 8- and 16-lane builds, sse2 for the scalar twins). */
static const char *own_isa(void) { return provenance_embree_isa(0); }

enum err_status cmd_bench(const struct cli *c, struct err *e)
{
    unsigned repeats = c->repeats ? c->repeats : DEFAULT_REPEATS;
    /* a: the tracer; b: the opponent at its widest (or at --embree-max-isa);
     * m: the opponent held to the tracer's own instruction set, unless the
     * user chose one for it. */
    struct tracer_desc matched = c->desc;
    matched.embree_max_isa = own_isa();
    struct side a = {.name = c->tracer, .desc = &c->desc}, b = {.name = c->vs, .desc = &c->desc},
                m = {.name = c->vs, .desc = &matched};
    struct side *sides[3] = {&a, &b, &m};
    /* Where Embree's widest is the tracer's own set, the matched side would
     * only repeat b: b's numbers then stand for both. */
    bool matched_is_widest =
        !strcmp(embree_isa_chosen(NULL), embree_isa_chosen(matched.embree_max_isa));
    unsigned nsides = c->desc.embree_max_isa || matched_is_widest ? 2 : 3;
    double *times = calloc(9 * (size_t)repeats, sizeof *times);
    if (!times)
        return err_set(e, ERR_NOMEM, "out of memory");
    for (unsigned i = 0; i < 3; i++) {
        sides[i]->build_ms = times + (3 * i) * repeats;
        sides[i]->render_ms = times + (3 * i + 1) * repeats;
        sides[i]->trace_ms = times + (3 * i + 2) * repeats;
    }
    enum err_status st = run_setup(c->scene, &c->load, a.name, &c->desc, &a.s, e);
    for (unsigned i = 1; st == ERR_OK && i < nsides; i++)
        st = run_setup_same_scene(&a.s, sides[i]->name, sides[i]->desc, &sides[i]->s, e);
    struct render_opts o = c->render;
    frame_opts_defaults(&o);
    uint64_t rays = 0;
    double dummy;
    for (unsigned r = 0; r < repeats; r++)
        for (unsigned i = 0; st == ERR_OK && i < nsides; i++) {
            struct side *sd = side_at(sides, nsides, r, i);
            st = time_build(&a.s, sd->name, sd->desc, &sd->build_ms[r], e);
        }
    for (unsigned r = 0; r < c->warmup; r++)
        for (unsigned i = 0; st == ERR_OK && i < nsides; i++)
            st = time_render(side_at(sides, nsides, r, i), &o, c->spes, &dummy, NULL, e);
    for (unsigned r = 0; r < repeats; r++)
        for (unsigned i = 0; st == ERR_OK && i < nsides; i++) {
            struct side *sd = side_at(sides, nsides, r, i);
            st = time_render(sd, &o, c->spes, &sd->render_ms[r], sd == &a ? &rays : NULL, e);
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
    for (unsigned r = 0; r < c->warmup; r++)
        for (unsigned i = 0; st == ERR_OK && i < nsides; i++)
            st = time_trace(side_at(sides, nsides, r, i), batch, hits, n, &o, &dummy, e);
    for (unsigned r = 0; r < repeats; r++)
        for (unsigned i = 0; st == ERR_OK && i < nsides; i++) {
            struct side *sd = side_at(sides, nsides, r, i);
            st = time_trace(sd, batch, hits, n, &o, &sd->trace_ms[r], e);
        }
    if (st == ERR_OK) {
        for (unsigned i = 0; i < nsides; i++) {
            sides[i]->build = stats_of(sides[i]->build_ms, repeats);
            sides[i]->render = stats_of(sides[i]->render_ms, repeats);
            sides[i]->trace = stats_of(sides[i]->trace_ms, repeats);
        }
        double r_render = ratio(b.render.median, a.render.median);
        double r_trace = ratio(b.trace.median, a.trace.median);
        double r_build = ratio(b.build.median, a.build.median);
        double tti_a = a.build.median + a.render.median, tti_b = b.build.median + b.render.median;
        const char *b_isa = embree_isa_chosen(c->desc.embree_max_isa);
        const char *m_isa = embree_isa_chosen(matched.embree_max_isa);
        if (c->json) {
            cJSON *j = cJSON_CreateObject();
            cJSON_AddStringToObject(j, "scene", a.s.scene->name);
            cJSON_AddStringToObject(j, "tracer", a.name);
            cJSON_AddStringToObject(j, "vs", b.name);
            run_stamp_json(j, c);
            cJSON_AddStringToObject(j, "tracer_isa", own_isa());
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
            if (!c->desc.embree_max_isa) {
                const struct side *ms = nsides == 3 ? &m : &b;
                cJSON *mj = side_json(ms);
                cJSON_AddStringToObject(mj, "max_isa", matched.embree_max_isa);
                cJSON_AddStringToObject(mj, "isa", m_isa);
                cJSON_AddBoolToObject(mj, "same_as_widest", nsides == 2);
                cJSON_AddNumberToObject(mj, "ratio", ratio(ms->render.median, a.render.median));
                cJSON_AddNumberToObject(mj, "trace_ratio",
                                        ratio(ms->trace.median, a.trace.median));
                cJSON_AddNumberToObject(mj, "build_ratio",
                                        ratio(ms->build.median, a.build.median));
                cJSON_AddItemToObject(j, "vs_matched", mj);
            } else {
                cJSON_AddNullToObject(j, "vs_matched");
            }
            run_print_json(j, stdout);
            cJSON_Delete(j);
        } else {
            printf("%s: %s (%s) against %s (%s%s), %ux%u, depth %u, %u workers, tile %ux%u, "
                   "%u repeats (medians; ratio = %s / %s, above 1 means %s is faster)\n",
                   a.s.scene->name, a.name, own_isa(), b.name, b_isa,
                   c->desc.embree_max_isa ? ", as asked" : ", its widest", o.width, o.height,
                   o.shade.max_depth, o.spe.workers, o.tile_w, o.tile_h, repeats, b.name, a.name,
                   a.name);
            char mhead[48] = "";
            if (nsides == 3)
                snprintf(mhead, sizeof mhead, "%s at %s", m.name, m_isa);
            printf("  %-14s %12s %12s %8s", "", a.name, b.name, "ratio");
            if (nsides == 3)
                printf(" %18s %8s", mhead, "ratio");
            printf("\n");
            const char *rows[] = {"build", "render", "time-to-image", "trace alone"};
            for (unsigned k = 0; k < 4; k++) {
                const struct stats *sa = k == 0 ? &a.build : k == 3 ? &a.trace : &a.render;
                double va = sa->median + (k == 2 ? a.build.median : 0);
                printf("  %-14s %9.2f ms", rows[k], va);
                for (unsigned i = 1; i < nsides; i++) {
                    const struct side *sd = sides[i];
                    const struct stats *so = k == 0 ? &sd->build : k == 3 ? &sd->trace
                                                                           : &sd->render;
                    double v = so->median + (k == 2 ? sd->build.median : 0);
                    printf(i == 1 ? " %9.2f ms %8.3f" : " %15.2f ms %8.3f", v, ratio(v, va));
                }
                if (k == 1)
                    printf("   (%llu rays)", (unsigned long long)rays);
                if (k == 3)
                    printf("   (%u recorded rays)", n);
                printf("\n");
            }
            if (!c->desc.embree_max_isa && nsides == 2)
                printf("  (Embree's widest here is the tracer's own set, %s)\n", m_isa);
            printf("  spread (min-max): render %.1f-%.1f / %.1f-%.1f ms, trace %.1f-%.1f / "
                   "%.1f-%.1f ms",
                   a.render.min, a.render.max, b.render.min, b.render.max, a.trace.min,
                   a.trace.max, b.trace.min, b.trace.max);
            if (nsides == 3)
                printf("; %s at %s: render %.1f-%.1f ms, trace %.1f-%.1f ms", m.name, m_isa,
                       m.render.min, m.render.max, m.trace.min, m.trace.max);
            printf("\n");
        }
    }
    free(batch);
    free(hits);
    free(times);
    for (unsigned i = nsides; i-- > 0;)
        run_teardown(&sides[i]->s);
    return st;
}
