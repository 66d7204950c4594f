/* What every rtbench command does the same way: load a scene, build a
 * tracer, render or trace with timing, apply the cost model, and describe
 * the result as JSON (cJSON) for --json and for results/ files. */
#ifndef CELLRT_RUN_H
#define CELLRT_RUN_H

#include <cjson/cJSON.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "cell/err.h"
#include "tracers/frame.h"
#include "tracers/tracer.h"

struct cli;
struct scene;
struct scene_load_desc;

/* A scene and a tracer built over it. */
struct run_setup {
    struct scene *scene;
    const struct tracer_ops *ops;
    struct tracer *tracer;
    struct build_stats build;
    bool owns_scene;
};

/* One timed render, with what the cost model makes of it. */
struct run_render {
    struct render_result res;
    double render_ms;
    unsigned workers;
    unsigned spes;               /* of the modelled Cell */
    double modelled_cell_ms;     /* MODELLED; < 0 for host-side tracers */
    double modelled_cycles;      /* MODELLED total SPE cycles; < 0 for host-side tracers */
};

/* Loads scene_spec (a mesh file imported as load says; NULL: the defaults)
 * and builds tracer_name over it. */
enum err_status run_setup(const char *scene_spec, const struct scene_load_desc *load,
                          const char *tracer_name, const struct tracer_desc *desc,
                          struct run_setup *out, struct err *e);

/* Builds another tracer over the scene of base (which keeps owning it). */
enum err_status run_setup_same_scene(const struct run_setup *base, const char *tracer_name,
                                     const struct tracer_desc *desc, struct run_setup *out,
                                     struct err *e);

/* Frees the tracer and, if owned, the scene. */
void run_teardown(struct run_setup *s);

/* Renders under opts; the modelled Cell has spes SPEs. */
enum err_status run_render(const struct run_setup *s, const struct render_opts *opts,
                           unsigned spes, struct run_render *out, struct err *e);

void run_render_free(struct run_render *r);

/* Writes the frame of r to path as RGB (format from the extension). */
enum err_status run_write_image(const struct run_render *r, const char *path, struct err *e);

/* How a mesh file was imported (scene.h struct scene_import): its times,
 * the sandbox's share of them, the importer's peak memory; null for a
 * built-in scene. */
cJSON *run_import_json(const struct scene *s);

/* A scene's effects (EFFECT_* bits) as the JSON every result uses: an
 * array of their names ("reflection", "refraction", "texture", "shadows"). */
cJSON *run_effects_json(unsigned effects);

/* The render as its JSON object (docs/ARCHITECTURE.md, "Result JSON"). */
cJSON *run_render_json(const struct run_setup *s, const struct render_opts *opts,
                       const struct run_render *r);

/* The counters as a JSON object of name: count, plus rays_per_depth up to depth. */
cJSON *run_counters_json(const struct spe_counters *c, unsigned depth);

/* The provenance of this binary and machine as JSON. */
cJSON *run_provenance_json(void);

/* A build's phases as JSON ([{phase, ms}, ...]) and as one line of text
 * ("grid: insert triangles ... 812 ms, ..."; cut to size). */
cJSON *run_build_phases_json(const struct build_stats *b);
void run_build_phases_text(const struct build_stats *b, char *out, size_t size);

/* Adds what made a result to j (each result JSON of render, verify, bench,
 * tiles, table1 and figures): "schema_version" (RESULTS_SCHEMA_VERSION),
 * "options" (every option that can change a number, defaults filled in:
 * harness/options.h), "embree_max_isa" (the limit the run held the Embree
 * references to, or null), "embree_isa" (the instruction set Embree then
 * picks here) and "provenance" (commit, compiler, flags, CPU, Embree's
 * version). Keys already in j stay. docs/ARCHITECTURE.md, "Result JSON". */
void run_stamp_json(cJSON *j, const struct cli *c);

/* Prints j to f (pretty) followed by a newline. */
void run_print_json(cJSON *j, FILE *f);

/* Milliseconds of a monotonic clock. */
double run_now_ms(void);

#endif
