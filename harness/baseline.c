/* rtbench baseline --out DIR: the fixed suite CI compares against. Every
 * scene with every tracer at a small size, one worker (the counters are
 * then the same on any machine and under any load: with two workers the
 * tiles each worker gets, and so its caches' hits, follow the timing),
 * each render repeated in rounds, the tracers in turn within a round, so
 * that each round gives a ratio against Embree single rays (held to SSE4.2
 * unless --embree-max-isa says otherwise: see SUITE_EMBREE_ISA). Writes
 * DIR/baseline.json: {"suite", "runs": [render records]}, each record the
 * JSON of render --json plus render_ms_samples, build_ms_samples (a fresh
 * build each round), tti_ms_samples and ratio_vs_embree(_samples). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/figures.h"
#include "harness/results.h"
#include "harness/run.h"
#include "harness/stats.h"

#define SUITE_W 160
#define SUITE_H 128
#define SUITE_DEPTH 3
#define SUITE_REPEATS 5
/* The tracer the ratios are against (figures_tracers[SUITE_VS]). */
#define SUITE_VS 3

struct point {
    struct run_setup s;
    cJSON *record;
    double ms[64], build_ms[64], tti_ms[64];
};

static cJSON *samples_json(const double *v, unsigned n)
{
    cJSON *a = cJSON_CreateArray();
    for (unsigned i = 0; i < n; i++)
        cJSON_AddItemToArray(a, cJSON_CreateNumber(v[i]));
    return a;
}

static enum err_status scene_points(const struct cli *c, const char *scene,
                                    const struct render_opts *o, unsigned repeats,
                                    cJSON *runs, struct err *e)
{
    struct point p[FIGURES_NTRACERS];
    memset(p, 0, sizeof p);
    enum err_status st = ERR_OK;
    for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++)
        st = t == 0 ? run_setup(scene, NULL, figures_tracers[t], &c->desc, &p[t].s, e)
                    : run_setup_same_scene(&p[0].s, figures_tracers[t], &c->desc, &p[t].s, e);
    /* Rounds: every tracer once, in alternating order; the first round's
     * render gives the record (its counts repeat exactly). */
    for (unsigned r = 0; st == ERR_OK && r < repeats; r++)
        for (unsigned k = 0; st == ERR_OK && k < FIGURES_NTRACERS; k++) {
            unsigned t = r % 2 ? FIGURES_NTRACERS - 1 - k : k;
            struct run_render out;
            /* A fresh build each round, so builds have samples too. */
            struct run_setup fresh;
            st = run_setup_same_scene(&p[0].s, figures_tracers[t], &c->desc, &fresh, e);
            if (st != ERR_OK)
                break;
            p[t].build_ms[r] = fresh.build.build_ms;
            run_teardown(&fresh);
            st = run_render(&p[t].s, o, 6, &out, e);
            if (st != ERR_OK)
                break;
            p[t].ms[r] = out.render_ms;
            p[t].tti_ms[r] = p[t].build_ms[r] + out.render_ms;
            if (!p[t].record) {
                p[t].record = run_render_json(&p[t].s, o, &out);
                struct cli x = *c;
                x.render = *o;
                x.scene = scene;
                x.tracer = figures_tracers[t];
                run_stamp_json(p[t].record, &x);
            }
            run_render_free(&out);
        }
    for (unsigned t = 0; st == ERR_OK && t < FIGURES_NTRACERS; t++) {
        cJSON *j = p[t].record;
        double ratio[64];
        for (unsigned r = 0; r < repeats; r++)
            ratio[r] = p[t].ms[r] / p[SUITE_VS].ms[r];
        cJSON_AddItemToObject(j, "render_ms_samples", samples_json(p[t].ms, repeats));
        cJSON_AddItemToObject(j, "build_ms_samples", samples_json(p[t].build_ms, repeats));
        cJSON_AddItemToObject(j, "tti_ms_samples", samples_json(p[t].tti_ms, repeats));
        cJSON_AddStringToObject(j, "ratio_vs", figures_tracers[SUITE_VS]);
        cJSON_AddItemToObject(j, "ratio_vs_embree_samples", samples_json(ratio, repeats));
        cJSON_AddNumberToObject(j, "ratio_vs_embree",
                                stats_of(p[t].ms, repeats).median /
                                    stats_of(p[SUITE_VS].ms, repeats).median);
        cJSON_AddItemToArray(runs, j);
        p[t].record = NULL;
        double cycles = cJSON_GetNumberValue(cJSON_GetObjectItemCaseSensitive(j, "modelled_cycles"));
        char modelled[48] = "no modelled cycles (host tracer)";
        if (cycles == cycles)
            snprintf(modelled, sizeof modelled, "modelled cycles %.0f", cycles);
        printf("%-10s %-9s build %8.1f ms  render %8.1f ms (medians of %u)  %.3fx %s  %s\n",
               scene, figures_tracers[t], stats_of(p[t].build_ms, repeats).median,
               stats_of(p[t].ms, repeats).median, repeats,
               stats_of(p[t].ms, repeats).median / stats_of(p[SUITE_VS].ms, repeats).median,
               figures_tracers[SUITE_VS], modelled);
    }
    for (unsigned t = FIGURES_NTRACERS; t-- > 0;) {
        cJSON_Delete(p[t].record);
        run_teardown(&p[t].s);
    }
    return st;
}

/* Embree's instruction set when none is asked for: every x86-64-v2 CPU
 * has it, so Embree takes the same path, and hits the same edges, on
 * every machine CI may run on (its ray counts are compared exactly). */
#define SUITE_EMBREE_ISA "sse4.2"

enum err_status cmd_baseline(const struct cli *cli, struct err *e)
{
    struct cli x = *cli;
    if (!x.desc.embree_max_isa)
        x.desc.embree_max_isa = SUITE_EMBREE_ISA;
    const struct cli *c = &x;
    unsigned repeats = c->repeats ? c->repeats : SUITE_REPEATS;
    if (repeats > 64)
        return err_set(e, ERR_USAGE, "baseline: --repeats %u: at most 64", repeats);
    struct render_opts o = c->render;
    o.width = SUITE_W;
    o.height = SUITE_H;
    o.shade.max_depth = SUITE_DEPTH;
    o.spe.workers = 1;
    cJSON *root = cJSON_CreateObject();
    cJSON *suite = cJSON_AddObjectToObject(root, "suite");
    cJSON_AddNumberToObject(suite, "width", SUITE_W);
    cJSON_AddNumberToObject(suite, "height", SUITE_H);
    cJSON_AddNumberToObject(suite, "depth", SUITE_DEPTH);
    cJSON_AddNumberToObject(suite, "workers", 1);
    cJSON_AddNumberToObject(suite, "repeats", repeats);
    cJSON_AddStringToObject(suite, "why_one_worker",
                            "with one worker every count is the same on any machine and "
                            "under any load");
    cJSON_AddStringToObject(suite, "embree_max_isa", c->desc.embree_max_isa);
    cJSON *runs = cJSON_AddArrayToObject(root, "runs");
    double t0 = run_now_ms();
    enum err_status st = results_mkdir(c->out, e);
    for (unsigned s = 0; st == ERR_OK && s < FIGURES_NSCENES; s++)
        st = scene_points(c, figures_scenes[s], &o, repeats, runs, e);
    if (st == ERR_OK) {
        cJSON_AddNumberToObject(suite, "seconds", (run_now_ms() - t0) / 1e3);
        run_stamp_json(root, c);
        st = results_json_write(c->out, "baseline.json", root, e);
    }
    if (st == ERR_OK)
        printf("baseline: %d runs in %.1f s -> %s/baseline.json\n", cJSON_GetArraySize(runs),
               (run_now_ms() - t0) / 1e3, c->out);
    cJSON_Delete(root);
    return st;
}
