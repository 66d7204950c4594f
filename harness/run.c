/* Shared plumbing of the rtbench commands: see run.h. */
#include "harness/run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cell/clock.h"
#include "cell/cost.h"
#include "harness/embree_scene.h"
#include "harness/img.h"
#include "harness/options.h"
#include "harness/procstat.h"
#include "harness/provenance.h"
#include "harness/registry.h"
#include "harness/results.h"
#include "scenes/scene.h"

double run_now_ms(void) { return clock_now_ms(); }

static enum err_status build_tracer(struct run_setup *out, const char *tracer_name,
                                    const struct tracer_desc *desc, struct err *e)
{
    out->ops = registry_find(tracer_name);
    if (!out->ops)
        return err_set(e, ERR_USAGE, "unknown tracer '%s'", tracer_name);
    memset(&out->build, 0, sizeof out->build);
    struct proc_mark mark;
    proc_mark_begin(&mark);
    enum err_status st = out->ops->build(out->scene, desc, &out->tracer, &out->build, e);
    out->build.kernel_ms = proc_stretch_kernel_ms(&mark);
    out->build.peak_bytes = proc_stretch_peak(&mark);
    if (st != ERR_OK)
        err_prefix(e, "building %s over '%s': ", tracer_name, out->scene->name);
    return st;
}

enum err_status run_setup(const char *scene_spec, const struct scene_load_desc *load,
                          const char *tracer_name, const struct tracer_desc *desc,
                          struct run_setup *out, struct err *e)
{
    memset(out, 0, sizeof *out);
    if (!registry_find(tracer_name))
        return err_set(e, ERR_USAGE, "unknown tracer '%s'", tracer_name);
    enum err_status st = scene_load(scene_spec, load, &out->scene, e);
    if (st != ERR_OK)
        return st;
    out->owns_scene = true;
    st = build_tracer(out, tracer_name, desc, e);
    if (st != ERR_OK)
        run_teardown(out);
    return st;
}

enum err_status run_setup_same_scene(const struct run_setup *base, const char *tracer_name,
                                     const struct tracer_desc *desc, struct run_setup *out,
                                     struct err *e)
{
    memset(out, 0, sizeof *out);
    out->scene = base->scene;
    enum err_status st = build_tracer(out, tracer_name, desc, e);
    if (st != ERR_OK)
        run_teardown(out);
    return st;
}

void run_teardown(struct run_setup *s)
{
    if (s->tracer)
        s->ops->destroy(s->tracer);
    if (s->owns_scene)
        scene_free(s->scene);
    memset(s, 0, sizeof *s);
}

enum err_status run_render(const struct run_setup *s, const struct render_opts *opts,
                           unsigned spes, struct run_render *out, struct err *e)
{
    memset(out, 0, sizeof *out);
    struct render_opts o = *opts;
    frame_opts_defaults(&o);
    o.tile_counters = s->ops->on_runtime;
    enum err_status st = frame_render(s->ops, s->tracer, s->scene, &o, &out->res, e);
    if (st != ERR_OK)
        return st;
    out->render_ms = out->res.wall_ms;
    out->workers = o.spe.workers;
    out->spes = spes;
    out->modelled_cell_ms = -1.0;
    out->modelled_cycles = -1.0;
    if (s->ops->on_runtime) {
        const struct cost_model *m = cost_paper();
        double *cycles = malloc((out->res.ntiles ? out->res.ntiles : 1) * sizeof *cycles);
        if (!cycles)
            return err_set(e, ERR_NOMEM, "out of memory");
        for (uint32_t i = 0; i < out->res.ntiles; i++)
            cycles[i] = cost_cycles(m, &out->res.tile_ctr[i], NULL);
        out->modelled_cycles = cost_cycles(m, &out->res.spe.sum, NULL);
        out->modelled_cell_ms = cost_schedule_ms(m, cycles, out->res.ntiles, spes);
        free(cycles);
    }
    return ERR_OK;
}

void run_render_free(struct run_render *r)
{
    render_result_free(&r->res);
    memset(r, 0, sizeof *r);
}

enum err_status run_write_image(const struct run_render *r, const char *path, struct err *e)
{
    size_t n = (size_t)r->res.width * r->res.height;
    float *rgb = malloc(n * 3 * sizeof *rgb);
    if (!rgb)
        return err_set(e, ERR_NOMEM, "out of memory for the image");
    for (size_t i = 0; i < n; i++)
        memcpy(&rgb[3 * i], &r->res.frame[4 * i], 3 * sizeof(float));
    enum err_status st = img_write(path, rgb, r->res.width, r->res.height, 3, e);
    free(rgb);
    return st;
}

cJSON *run_counters_json(const struct spe_counters *c, unsigned depth)
{
    cJSON *j = cJSON_CreateObject();
    for (unsigned i = 0; i < counters_count(); i++)
        cJSON_AddNumberToObject(j, counters_name(i), (double)counters_get(c, i));
    cJSON *d = cJSON_AddArrayToObject(j, "rays_per_depth");
    cJSON *la = cJSON_AddArrayToObject(j, "lanes_active_per_depth");
    cJSON *lt = cJSON_AddArrayToObject(j, "lanes_total_per_depth");
    for (unsigned k = 0; k <= depth && k < DEPTH_SLOTS; k++) {
        cJSON_AddItemToArray(d, cJSON_CreateNumber((double)c->rays_per_depth[k]));
        cJSON_AddItemToArray(la, cJSON_CreateNumber((double)c->lanes_active_per_depth[k]));
        cJSON_AddItemToArray(lt, cJSON_CreateNumber((double)c->lanes_total_per_depth[k]));
    }
    return j;
}

cJSON *run_provenance_json(void)
{
    struct provenance p;
    provenance_get(&p);
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "commit", p.commit);
    cJSON_AddStringToObject(j, "compiler", p.compiler);
    cJSON_AddStringToObject(j, "flags", p.flags);
    cJSON_AddStringToObject(j, "simd", p.simd);
    cJSON_AddStringToObject(j, "cpu", p.cpu);
    cJSON_AddNumberToObject(j, "cores", p.cores);
    cJSON_AddStringToObject(j, "date", p.date);
    cJSON_AddStringToObject(j, "embree_version", embree_version());
    return j;
}

void run_stamp_json(cJSON *j, const struct cli *c)
{
    if (!cJSON_GetObjectItem(j, "schema_version"))
        cJSON_AddNumberToObject(j, "schema_version", RESULTS_SCHEMA_VERSION);
    if (!cJSON_GetObjectItem(j, "options"))
        cJSON_AddItemToObject(j, "options", options_json(c));
    if (!cJSON_GetObjectItem(j, "embree_max_isa")) {
        if (c->desc.embree_max_isa)
            cJSON_AddStringToObject(j, "embree_max_isa", c->desc.embree_max_isa);
        else
            cJSON_AddNullToObject(j, "embree_max_isa");
    }
    if (!cJSON_GetObjectItem(j, "embree_isa"))
        cJSON_AddStringToObject(j, "embree_isa", embree_isa_chosen(c->desc.embree_max_isa));
    if (!cJSON_GetObjectItem(j, "provenance"))
        cJSON_AddItemToObject(j, "provenance", run_provenance_json());
}

cJSON *run_build_phases_json(const struct build_stats *b)
{
    cJSON *a = cJSON_CreateArray();
    for (unsigned i = 0; i < b->nphases; i++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "phase", b->phases[i].name);
        cJSON_AddNumberToObject(o, "ms", b->phases[i].ms);
        cJSON_AddItemToArray(a, o);
    }
    return a;
}

void run_build_phases_text(const struct build_stats *b, char *out, size_t size)
{
    size_t n = 0;
    out[0] = '\0';
    for (unsigned i = 0; i < b->nphases && n < size; i++) {
        int k = snprintf(out + n, size - n, "%s%s %.0f ms", i ? ", " : "", b->phases[i].name,
                         b->phases[i].ms);
        if (k < 0)
            break;
        n += (size_t)k;
    }
    if (b->kernel_ms >= 0.0 && n < size)
        snprintf(out + n, size - n, "%s(of the whole, %.0f ms in the kernel)", n ? "; " : "",
                 b->kernel_ms);
}

cJSON *run_import_json(const struct scene *s)
{
    const struct scene_import *im = &s->import;
    if (!(im->total_ms > 0.0))
        return cJSON_CreateNull(); /* a built-in scene: nothing was imported */
    cJSON *j = cJSON_CreateObject();
    cJSON_AddBoolToObject(j, "sandboxed", im->sandboxed);
    cJSON_AddNumberToObject(j, "total_ms", im->total_ms);
    cJSON_AddNumberToObject(j, "importer_ms", im->importer_ms);
    cJSON_AddNumberToObject(j, "sandbox_overhead_ms", im->total_ms - im->importer_ms);
    cJSON_AddNumberToObject(j, "importer_peak_rss_mb", (double)im->peak_rss_bytes / 1048576.0);
    cJSON_AddNumberToObject(j, "transfer_mb", (double)im->transfer_bytes / 1048576.0);
    return j;
}

cJSON *run_effects_json(unsigned effects)
{
    cJSON *fx = cJSON_CreateArray();
    static const char *const names[] = {"reflection", "refraction", "texture", "shadows"};
    for (unsigned i = 0; i < 4; i++)
        if (effects & (1u << i))
            cJSON_AddItemToArray(fx, cJSON_CreateString(names[i]));
    return fx;
}

cJSON *run_render_json(const struct run_setup *s, const struct render_opts *opts,
                       const struct run_render *r)
{
    const struct spe_counters *c = &r->res.spe.sum;
    unsigned depth = opts->shade.max_depth;
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "scene", s->scene->name);
    cJSON_AddStringToObject(j, "tracer", s->ops->name);
    cJSON_AddNumberToObject(j, "width", r->res.width);
    cJSON_AddNumberToObject(j, "height", r->res.height);
    cJSON_AddNumberToObject(j, "depth", depth);
    cJSON_AddNumberToObject(j, "workers", r->workers);
    cJSON_AddBoolToObject(j, "pinned", r->res.spe.pinned);
    char tile[32];
    struct render_opts o = *opts;
    frame_opts_defaults(&o);
    snprintf(tile, sizeof tile, "%ux%u", o.tile_w, o.tile_h);
    cJSON_AddStringToObject(j, "tile", tile);
    cJSON_AddNumberToObject(j, "triangles", s->scene->ntris);
    cJSON_AddItemToObject(j, "effects", run_effects_json(s->scene->effects & ~opts->shade.effects_off));
    cJSON_AddItemToObject(j, "import", run_import_json(s->scene));
    cJSON_AddNumberToObject(j, "build_ms", s->build.build_ms);
    results_json_number_or_null(j, "build_kernel_ms", s->build.kernel_ms);
    results_json_number_or_null(j, "build_peak_bytes", (double)s->build.peak_bytes);
    cJSON_AddNumberToObject(j, "build_cells", (double)s->build.cells);
    cJSON_AddNumberToObject(j, "build_nonempty", (double)s->build.nonempty);
    cJSON_AddNumberToObject(j, "build_refs", (double)s->build.refs);
    cJSON_AddBoolToObject(j, "build_cell_limited", s->build.cell_limited);
    cJSON_AddNumberToObject(j, "render_ms", r->render_ms);
    cJSON_AddNumberToObject(j, "tti_ms", s->build.build_ms + r->render_ms);
    cJSON_AddNumberToObject(j, "rays", (double)c->rays);
    cJSON *d = cJSON_AddArrayToObject(j, "rays_per_depth");
    for (unsigned k = 0; k <= depth; k++)
        cJSON_AddItemToArray(d, cJSON_CreateNumber((double)c->rays_per_depth[k]));
    cJSON_AddNumberToObject(j, "shadow_rays", (double)c->rays_shadow);
    /* Packet tracers: the share of SIMD lanes doing work, per depth (null
     * where no packet was traced, and for single-ray tracers). */
    cJSON *lu = cJSON_AddArrayToObject(j, "lane_utilisation_per_depth");
    for (unsigned k = 0; k <= depth; k++)
        cJSON_AddItemToArray(lu, c->lanes_total_per_depth[k]
                                     ? cJSON_CreateNumber((double)c->lanes_active_per_depth[k] /
                                                          (double)c->lanes_total_per_depth[k])
                                     : cJSON_CreateNull());
    cJSON_AddNumberToObject(j, "mrays_per_s",
                            r->render_ms > 0 ? (double)c->rays / r->render_ms / 1e3 : 0.0);
    results_json_number_or_null(j, "modelled_cell_ms", r->modelled_cell_ms);
    cJSON_AddNumberToObject(j, "modelled_spes", r->spes);
    results_json_number_or_null(j, "modelled_cycles", r->modelled_cycles);
    results_json_number_or_null(j, "ls_high_water_bytes",
                       s->ops->on_runtime ? (double)c->ls_high_water : -1.0);
    cJSON_AddNumberToObject(j, "build_bytes", (double)s->build.bytes);
    cJSON_AddStringToObject(j, "build_detail", s->build.detail);
    cJSON_AddItemToObject(j, "build_phases", run_build_phases_json(&s->build));
    cJSON_AddStringToObject(j, "dma", spe_dma_mode_name(o.spe.dma));
    cJSON_AddItemToObject(j, "counters", run_counters_json(c, depth));
    cJSON_AddItemToObject(j, "provenance", run_provenance_json());
    return j;
}

void run_print_json(cJSON *j, FILE *f)
{
    char *text = cJSON_Print(j);
    if (text) {
        fputs(text, f);
        fputc('\n', f);
        free(text);
    }
}
