/* rtbench verify: every ray a tracer traces in a render, primary and
 * secondary, re-traced by Embree on the same origin, direction and range.
 *
 * A ray agrees (docs/ARCHITECTURE.md, "Agreement with Embree") when hit or
 * miss matches and either the primitive matches or both distances agree to
 * 1e-4 relative (two triangles at one distance, as on a shared edge).
 * Shadow rays agree when both or neither are occluded. The worst
 * disagreements are written to a JSON file for debugging. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/registry.h"
#include "harness/results.h"
#include "harness/run.h"
#include "harness/verify.h"
#include "scenes/scene.h"

#define WORST_KEPT 100
#define REL_DT 1e-4

static int hit_of(const struct hit *h) { return h->prim != HIT_NONE; }

/* How far apart two distances are, relative to the larger. */
static double rel_dt(float a, float b)
{
    double m = fmax(fabs((double)a), fabs((double)b));
    return m > 0 ? fabs((double)a - (double)b) / m : 0.0;
}

enum verify_class verify_classify(const struct ray *r, const struct hit *a, const struct hit *b,
                                  double *dt)
{
    *dt = 0.0;
    if (hit_of(a) != hit_of(b))
        return VERIFY_HIT_MISMATCH;
    if (!hit_of(a) || r->kind == RAY_SHADOW)
        return VERIFY_AGREE;
    *dt = rel_dt(a->t, b->t);
    if (a->prim == b->prim || *dt <= REL_DT)
        return VERIFY_AGREE;
    return VERIFY_PRIM_MISMATCH;
}

/* A disagreement, ranked: hit/miss mismatches first, then by distance. */
struct worst {
    size_t index;
    enum verify_class cls;
    double dt;
};

static int worse(const struct worst *a, const struct worst *b)
{
    if (a->cls != b->cls)
        return a->cls == VERIFY_HIT_MISMATCH;
    return a->dt > b->dt;
}

static void keep_worst(struct worst *w, unsigned *n, struct worst x)
{
    if (*n < WORST_KEPT) {
        w[(*n)++] = x;
        return;
    }
    unsigned least = 0;
    for (unsigned i = 1; i < *n; i++)
        if (worse(&w[least], &w[i]))
            least = i;
    if (worse(&x, &w[least]))
        w[least] = x;
}

static cJSON *ray_json(const struct ray *r)
{
    cJSON *j = cJSON_CreateObject();
    cJSON *o = cJSON_AddArrayToObject(j, "org"), *d = cJSON_AddArrayToObject(j, "dir");
    for (int k = 0; k < 3; k++) {
        cJSON_AddItemToArray(o, cJSON_CreateNumber((double)r->org[k]));
        cJSON_AddItemToArray(d, cJSON_CreateNumber((double)r->dir[k]));
    }
    cJSON_AddNumberToObject(j, "tmin", (double)r->tmin);
    if (isfinite(r->tmax))
        cJSON_AddNumberToObject(j, "tmax", (double)r->tmax);
    else
        cJSON_AddStringToObject(j, "tmax", "inf");
    cJSON_AddNumberToObject(j, "depth", r->depth);
    static const char *const kinds[] = {"primary", "reflect", "refract", "shadow"};
    cJSON_AddStringToObject(j, "kind", kinds[r->kind & 3]);
    return j;
}

static cJSON *hit_json(const struct hit *h)
{
    cJSON *j = cJSON_CreateObject();
    if (h->prim == HIT_NONE) {
        cJSON_AddStringToObject(j, "result", "miss");
        return j;
    }
    if (h->prim == HIT_ANY) {
        cJSON_AddStringToObject(j, "result", "occluded");
        return j;
    }
    cJSON_AddNumberToObject(j, "t", (double)h->t);
    cJSON_AddNumberToObject(j, "u", (double)h->u);
    cJSON_AddNumberToObject(j, "v", (double)h->v);
    cJSON_AddNumberToObject(j, "prim", h->prim);
    return j;
}

enum err_status verify_rays(const struct run_setup *oracle, const struct ray_log *log,
                            const struct render_opts *opts, struct verify_report *rep,
                            struct err *e)
{
    memset(rep, 0, sizeof *rep);
    size_t n = log->n;
    if (n > UINT32_MAX)
        return err_set(e, ERR_LIMIT, "verify: %zu rays is more than one batch holds", n);
    struct ray *rays = malloc((n ? n : 1) * sizeof *rays);
    struct hit *hits = malloc((n ? n : 1) * sizeof *hits);
    rep->worst = calloc(WORST_KEPT, sizeof *rep->worst);
    if (!rays || !hits || !rep->worst) {
        free(rays);
        free(hits);
        free(rep->worst);
        rep->worst = NULL;
        return err_set(e, ERR_NOMEM, "verify: out of memory for %zu rays", n);
    }
    for (size_t i = 0; i < n; i++)
        rays[i] = log->rec[i].ray;
    struct render_result res;
    enum err_status st =
        frame_trace(oracle->ops, oracle->tracer, oracle->scene, rays, hits, (uint32_t)n, opts,
                    &res, e);
    render_result_free(&res);
    struct worst worst[WORST_KEPT];
    unsigned nworst = 0;
    for (size_t i = 0; st == ERR_OK && i < n; i++) {
        const struct ray *r = &rays[i];
        double dt;
        enum verify_class c = verify_classify(r, &log->rec[i].hit, &hits[i], &dt);
        unsigned d = r->depth < DEPTH_MAX ? r->depth : DEPTH_MAX;
        rep->rays++;
        rep->rays_per_depth[d]++;
        if (hit_of(&log->rec[i].hit) && hit_of(&hits[i]) && r->kind != RAY_SHADOW &&
            dt > rep->max_rel_dt && c == VERIFY_AGREE)
            rep->max_rel_dt = dt;
        if (c == VERIFY_AGREE) {
            rep->agree++;
            rep->agree_per_depth[d]++;
            continue;
        }
        if (c == VERIFY_HIT_MISMATCH)
            rep->hit_mismatch++;
        else
            rep->prim_mismatch++;
        keep_worst(worst, &nworst, (struct worst){i, c, dt});
    }
    /* Sort the kept ones, worst first. */
    for (unsigned i = 0; i < nworst; i++)
        for (unsigned k = i + 1; k < nworst; k++)
            if (worse(&worst[k], &worst[i])) {
                struct worst t = worst[i];
                worst[i] = worst[k];
                worst[k] = t;
            }
    for (unsigned i = 0; i < nworst; i++) {
        struct verify_case *vc = &rep->worst[i];
        vc->ray = rays[worst[i].index];
        vc->tracer_hit = log->rec[worst[i].index].hit;
        vc->oracle_hit = hits[worst[i].index];
        vc->cls = worst[i].cls;
        vc->rel_dt = worst[i].dt;
    }
    rep->nworst = nworst;
    free(rays);
    free(hits);
    return st;
}

void verify_report_free(struct verify_report *rep)
{
    free(rep->worst);
    memset(rep, 0, sizeof *rep);
}

cJSON *verify_worst_json(const struct verify_report *rep)
{
    cJSON *a = cJSON_CreateArray();
    for (unsigned i = 0; i < rep->nworst; i++) {
        const struct verify_case *c = &rep->worst[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "class",
                                c->cls == VERIFY_HIT_MISMATCH ? "hit_mismatch" : "prim_mismatch");
        cJSON_AddNumberToObject(o, "rel_dt", c->rel_dt);
        cJSON_AddItemToObject(o, "ray", ray_json(&c->ray));
        cJSON_AddItemToObject(o, "tracer", hit_json(&c->tracer_hit));
        cJSON_AddItemToObject(o, "embree", hit_json(&c->oracle_hit));
        cJSON_AddItemToArray(a, o);
    }
    return a;
}

const char *verify_worst_path(const struct cli *c)
{
    return c->worst;
}

enum err_status cmd_verify(const struct cli *c, struct err *e)
{
    struct run_setup s, oracle;
    enum err_status st = run_setup(c->scene, &c->load, c->tracer, &c->desc, &s, e);
    if (st != ERR_OK)
        return st;
    st = run_setup_same_scene(&s, "embree", &c->desc, &oracle, e);
    if (st != ERR_OK) {
        run_teardown(&s);
        return st;
    }
    struct render_opts o = c->render;
    o.record_rays = true;
    struct run_render r;
    struct verify_report rep = {0};
    st = run_render(&s, &o, c->spes, &r, e);
    if (st == ERR_OK && c->out)
        st = run_write_image(&r, c->out, e);
    if (st == ERR_OK)
        st = verify_rays(&oracle, &r.res.log, &o, &rep, e);
    const char *worst_path = verify_worst_path(c);
    if (st == ERR_OK && rep.nworst && worst_path) {
        cJSON *w = cJSON_CreateObject();
        cJSON_AddStringToObject(w, "scene", s.scene->name);
        cJSON_AddStringToObject(w, "tracer", s.ops->name);
        cJSON_AddItemToObject(w, "worst", verify_worst_json(&rep));
        char dir[1024], name[256];
        const char *slash = strrchr(worst_path, '/');
        snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - worst_path) : 1,
                 slash ? worst_path : ".");
        snprintf(name, sizeof name, "%s", slash ? slash + 1 : worst_path);
        st = results_json_write(dir, name, w, e);
        cJSON_Delete(w);
    }
    if (st == ERR_OK) {
        double agreement = rep.rays ? (double)rep.agree / (double)rep.rays : 1.0;
        unsigned depth = o.shade.max_depth;
        if (c->json) {
            cJSON *j = cJSON_CreateObject();
            cJSON_AddStringToObject(j, "scene", s.scene->name);
            cJSON_AddStringToObject(j, "tracer", s.ops->name);
            cJSON_AddNumberToObject(j, "width", r.res.width);
            cJSON_AddNumberToObject(j, "height", r.res.height);
            cJSON_AddNumberToObject(j, "depth", depth);
            cJSON_AddNumberToObject(j, "rays", (double)rep.rays);
            cJSON_AddNumberToObject(j, "agree", (double)rep.agree);
            cJSON_AddNumberToObject(j, "agreement", agreement);
            cJSON_AddNumberToObject(j, "hit_mismatch", (double)rep.hit_mismatch);
            cJSON_AddNumberToObject(j, "prim_mismatch", (double)rep.prim_mismatch);
            cJSON_AddNumberToObject(j, "max_rel_dt", rep.max_rel_dt);
            run_stamp_json(j, c);
            cJSON *pd = cJSON_AddArrayToObject(j, "per_depth");
            for (unsigned d = 0; d <= depth; d++) {
                cJSON *x = cJSON_CreateObject();
                cJSON_AddNumberToObject(x, "rays", (double)rep.rays_per_depth[d]);
                cJSON_AddNumberToObject(x, "agree", (double)rep.agree_per_depth[d]);
                cJSON_AddItemToArray(pd, x);
            }
            if (rep.nworst && worst_path)
                cJSON_AddStringToObject(j, "worst_file", worst_path);
            run_print_json(j, stdout);
            cJSON_Delete(j);
        } else {
            printf("%s with %s against Embree: %ux%u, depth %u\n", s.scene->name, s.ops->name,
                   r.res.width, r.res.height, depth);
            printf("  rays %llu, agree %llu: agreement %.6f%%\n", (unsigned long long)rep.rays,
                   (unsigned long long)rep.agree, 100.0 * agreement);
            printf("  hit/miss mismatches %llu, primitive mismatches %llu, max relative dt of "
                   "agreeing hits %.3g\n",
                   (unsigned long long)rep.hit_mismatch, (unsigned long long)rep.prim_mismatch,
                   rep.max_rel_dt);
            printf("  per depth (agree/rays):");
            for (unsigned d = 0; d <= depth; d++)
                printf(" %u:%llu/%llu", d, (unsigned long long)rep.agree_per_depth[d],
                       (unsigned long long)rep.rays_per_depth[d]);
            printf("\n");
            if (rep.nworst && worst_path)
                printf("  the %u worst disagreeing rays: %s\n", rep.nworst, worst_path);
            else if (rep.nworst)
                printf("  %u disagreeing rays (--worst FILE writes the worst of them)\n",
                       rep.nworst);
        }
        if (c->min_agreement > 0.0f && agreement < (double)c->min_agreement)
            st = err_set(e, ERR_REGRESSION,
                         "agreement %.6f %% is below --min-agreement %g (%llu of %llu rays "
                         "disagree)",
                         100.0 * agreement, (double)c->min_agreement,
                         (unsigned long long)(rep.rays - rep.agree),
                         (unsigned long long)rep.rays);
    }
    verify_report_free(&rep);
    run_render_free(&r);
    run_teardown(&oracle);
    run_teardown(&s);
    return st;
}
