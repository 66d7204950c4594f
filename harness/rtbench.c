/* rtbench: the harness's command-line tool (docs/cli-contract.md).
 * Each command is a function here; shared steps live in run.c, options in
 * cli.c. Exit status: 0 success, 2 bad usage or bad input (a limit the
 * input or the options pass included), 1 otherwise (compare: a regression). */
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/img.h"
#include "harness/embree_scene.h"
#include "harness/options.h"
#include "harness/outpath.h"
#include "harness/provenance.h"
#include "harness/run.h"
#include "harness/table1.h"
#include "scenes/scene.h"

/* The highest mmap threshold glibc's own adjustment reaches on 64-bit
 * (DEFAULT_MMAP_THRESHOLD_MAX): blocks under it come from the heap. */
#define RTBENCH_MMAP_THRESHOLD (32 * 1024 * 1024)

static int exit_code(enum err_status st)
{
    switch (st) {
    case ERR_OK: return 0;
    case ERR_USAGE:
    case ERR_INPUT:
    case ERR_LIMIT: return 2; /* an input or a request beyond what the tool handles */
    default: return 1;
    }
}

static enum err_status cmd_scenes(const struct cli *c, struct err *e)
{
    unsigned n;
    const struct scene_builtin *b = scene_builtins(&n);
    cJSON *list = cJSON_CreateArray();
    if (!c->json)
        printf("%-10s %10s  %-28s %s\n", "scene", "triangles", "effects", "character");
    for (unsigned i = 0; i < n; i++) {
        struct scene *s = NULL;
        enum err_status st = scene_load(b[i].name, NULL, &s, e);
        if (st != ERR_OK) {
            cJSON_Delete(list);
            return st;
        }
        char fx[64];
        scene_effects_text(s->effects, fx, sizeof fx);
        if (c->json) {
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "scene", b[i].name);
            cJSON_AddNumberToObject(o, "triangles", s->ntris);
            cJSON_AddItemToObject(o, "effects", run_effects_json(s->effects));
            cJSON_AddStringToObject(o, "summary", b[i].summary);
            cJSON_AddItemToArray(list, o);
        } else {
            printf("%-10s %10u  %-28s %s\n", b[i].name, s->ntris, fx, b[i].summary);
        }
        scene_free(s);
    }
    if (c->json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddItemToObject(j, "scenes", list);
        run_print_json(j, stdout);
        cJSON_Delete(j);
    } else {
        cJSON_Delete(list);
        printf("\nParameters: NAME:tris=N,shadows=0|1 (e.g. spherebox:tris=200000).\n");
    }
    return ERR_OK;
}

static void print_render(const struct run_setup *s, const struct render_opts *o,
                         const struct run_render *r)
{
    const struct spe_counters *c = &r->res.spe.sum;
    char fx[64];
    scene_effects_text(s->scene->effects & ~o->shade.effects_off, fx, sizeof fx);
    printf("%s (%u triangles; effects %s) with %s: %ux%u, depth %u, %u workers\n",
           s->scene->name, s->scene->ntris, fx, s->ops->name, r->res.width, r->res.height,
           o->shade.max_depth, r->workers);
    const struct scene_import *im = &s->scene->import;
    if (im->total_ms > 0.0)
        printf("  import         %10.2f ms  (%.2f ms in the importer%s, peak %.0f MB)\n",
               im->total_ms, im->importer_ms, im->sandboxed ? ", a child process" : "",
               (double)im->peak_rss_bytes / 1048576.0);
    printf("  build          %10.2f ms  (%s; %.1f MB)\n", s->build.build_ms, s->build.detail,
           (double)s->build.bytes / 1e6);
    if (s->build.peak_bytes >= 0 && s->build.kernel_ms >= 0)
        printf("  build memory   %10.1f MB  peak added by the build; %.1f ms of its time in "
               "the kernel\n",
               (double)s->build.peak_bytes / 1e6, s->build.kernel_ms);
    printf("  render         %10.2f ms  (%.2f Mrays/s)\n", r->render_ms,
           r->render_ms > 0 ? (double)c->rays / r->render_ms / 1e3 : 0.0);
    printf("  time-to-image  %10.2f ms\n", s->build.build_ms + r->render_ms);
    printf("  rays           %10llu  (shadow %llu)\n", (unsigned long long)c->rays,
           (unsigned long long)c->rays_shadow);
    printf("  rays per depth");
    for (unsigned k = 0; k <= o->shade.max_depth; k++)
        printf(" %u:%llu", k, (unsigned long long)c->rays_per_depth[k]);
    printf("\n");
    if (r->modelled_cell_ms >= 0)
        printf("  Cell time      %10.2f ms  MODELLED (cost model, %u SPEs at 3.2 GHz)\n",
               r->modelled_cell_ms, r->spes);
    else
        printf("  Cell time             n/a  (host-side tracer: not a Cell program)\n");
    if (s->ops->on_runtime)
        printf("  local store    %10llu bytes at the high-water mark (of %u)\n",
               (unsigned long long)c->ls_high_water, LS_SIZE);
}

static enum err_status cmd_render(const struct cli *c, struct err *e)
{
    struct run_setup s;
    enum err_status st = run_setup(c->scene, &c->load, c->tracer, &c->desc, &s, e);
    if (st != ERR_OK)
        return st;
    struct run_render r = {0};
    for (unsigned w = 0; st == ERR_OK && w < c->warmup; w++) {
        st = run_render(&s, &c->render, c->spes, &r, e);
        run_render_free(&r);
    }
    if (st == ERR_OK)
        st = run_render(&s, &c->render, c->spes, &r, e);
    if (st == ERR_OK && c->out)
        st = run_write_image(&r, c->out, e);
    if (st == ERR_OK) {
        if (c->json) {
            cJSON *j = run_render_json(&s, &c->render, &r);
            cJSON_AddNumberToObject(j, "warmup_renders", c->warmup);
            if (c->out)
                cJSON_AddStringToObject(j, "out", c->out);
            run_stamp_json(j, c);
            run_print_json(j, stdout);
            cJSON_Delete(j);
        } else {
            print_render(&s, &c->render, &r);
            if (c->out)
                printf("  image          %s\n", c->out);
        }
    }
    run_render_free(&r);
    run_teardown(&s);
    return st;
}

static enum err_status cmd_table1(const struct cli *c, struct err *e)
{
    struct table1_opts o;
    if (c->quick)
        table1_opts_quick(&o);
    else
        table1_opts_default(&o);
    if (c->repeats)
        o.repeats = c->repeats;
    o.mode = c->render.spe.dma;
    struct table1_result r;
    enum err_status st = table1_run(&o, &r, e);
    if (st != ERR_OK)
        return st;
    if (c->json) {
        cJSON *j = table1_json(&r);
        if (!j)
            return err_set(e, ERR_NOMEM, "out of memory");
        run_stamp_json(j, c);
        run_print_json(j, stdout);
        cJSON_Delete(j);
    } else {
        table1_print(&r, stdout);
    }
    return ERR_OK;
}

/* What the command will write, checked before it starts, so that a path
 * that cannot be written fails at once, not after the render. */
static enum err_status check_outputs(const struct cli *c, struct err *e)
{
    enum err_status st = ERR_OK;
    if ((c->command & (CMD_RENDER | CMD_VERIFY)) && c->out) {
        st = outpath_check_file("--out", c->out, e);
        if (st == ERR_OK)
            st = img_check_format(c->out, e);
    }
    if (st == ERR_OK && c->command == CMD_VERIFY && verify_worst_path(c))
        st = outpath_check_file("--worst", verify_worst_path(c), e);
    if (st == ERR_OK && c->command == CMD_TILES && c->out)
        st = outpath_check_folder("--out", c->out, e);
    if (st == ERR_OK && c->command == CMD_FIGURES)
        st = outpath_check_folder("--out", figures_out_folder(c), e);
    if (st == ERR_OK && c->command == CMD_TREND && c->out)
        st = outpath_check_folder("--out", c->out, e);
    if (st == ERR_OK && c->command == CMD_TRACK && c->history)
        st = outpath_check_file("--history", c->history, e);
    if (st == ERR_OK && c->command == CMD_BASELINE) {
        if (!c->out)
            return err_set(e, ERR_USAGE, "baseline: --out DIR is needed (the suite's folder)");
        st = outpath_check_folder("--out", c->out, e);
    }
    return st;
}

int main(int argc, char **argv)
{
    /* glibc's allocator in its steady state from the start. glibc raises
     * its mmap threshold (up to 32 MiB) the first time a big block is
     * freed, and from then on serves big blocks from heap pages already
     * faulted in; a figure's first two rounds therefore built about 1.5x
     * slower than its later ones (Fig. 6's grid on spherebox: 47 and 46 ms,
     * then 28-33). Fixing the threshold low instead (every big block a
     * fresh mapping) made renders 10 % slower, each paying for its
     * buffers' pages and unmapping. So the threshold and the trim
     * threshold are set where glibc's own adjustment would take them.
     * One arena for every thread: a build thread's memory otherwise came
     * from an arena of its own, fresh from the kernel on every build (BIH
     * at 800 k triangles built in 299-306 ms on two threads against
     * 138-186 ms on one; with one arena 119-146 ms; renders unchanged). */
    if (mallopt(M_MMAP_THRESHOLD, RTBENCH_MMAP_THRESHOLD) != 1 ||
        mallopt(M_TRIM_THRESHOLD, 2 * RTBENCH_MMAP_THRESHOLD) != 1)
        fprintf(stderr, "rtbench: warning: the allocator refused its thresholds; a run's "
                        "first rounds may build slower than its later ones\n");
    if (mallopt(M_ARENA_MAX, 1) != 1)
        fprintf(stderr, "rtbench: warning: the allocator refused one arena; threaded builds "
                        "may take fresh memory every build\n");
    struct cli c;
    struct err e = {0};
    enum err_status st = cli_parse(argc, argv, &c, &e);
    if (st != ERR_OK) {
        fprintf(stderr, "rtbench: %s\n", e.msg);
        return exit_code(st);
    }
    if (c.help) {
        cli_usage(c.command, stdout);
        return 0;
    }
    if (c.version) {
        struct provenance p;
        provenance_get(&p);
        printf("rtbench %s (%s, %s, SIMD %s), Embree %s\n", p.commit, p.compiler, p.flags,
               p.simd, embree_version());
        return 0;
    }
    if (c.command & CMD_TRACING)
        st = options_check_tracer(&c, &e);
    if (st == ERR_OK)
        st = check_outputs(&c, &e);
    if (st != ERR_OK) {
        fprintf(stderr, "rtbench %s: %s\n", c.command_name, e.msg);
        return exit_code(st);
    }
    switch (c.command) {
    case CMD_RENDER: st = cmd_render(&c, &e); break;
    case CMD_SCENES: st = cmd_scenes(&c, &e); break;
    case CMD_TABLE1: st = cmd_table1(&c, &e); break;
    case CMD_FIGURES: st = cmd_figures(&c, &e); break;
    case CMD_VERIFY: st = cmd_verify(&c, &e); break;
    case CMD_BENCH: st = cmd_bench(&c, &e); break;
    case CMD_TILES: st = cmd_tiles(&c, &e); break;
    case CMD_COMPARE: st = cmd_compare(&c, &e); break;
    case CMD_BASELINE: st = cmd_baseline(&c, &e); break;
    case CMD_TRACK: st = cmd_track(&c, &e); break;
    case CMD_TREND: st = cmd_trend(&c, &e); break;
    case CMD_HARDCASES: st = cmd_hardcases(&c, &e); break;
    default:
        st = err_set(&e, ERR_USAGE, "%s: not available yet in this version", c.command_name);
        break;
    }
    if (st != ERR_OK) {
        fprintf(stderr, "rtbench %s: %s\n", c.command_name, e.msg);
        return exit_code(st);
    }
    return 0;
}
