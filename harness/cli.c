/* rtbench's command line: see cli.h. Options are "--name value" or
 * "--name=value"; each entry of the table says which commands take it. */
#include "harness/cli.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cell/spe.h"
#include "harness/embree_scene.h"
#include "harness/registry.h"
#include "scenes/scene.h"

#define CMD_TRACING (CMD_RENDER | CMD_VERIFY | CMD_BENCH | CMD_TILES)
#define CMD_ALL 0x7fu

enum opt_id {
    OPT_SCENE, OPT_TRACER, OPT_WIDTH, OPT_HEIGHT, OPT_DEPTH, OPT_WORKERS, OPT_TILE, OPT_OUT,
    OPT_JSON, OPT_DMA, OPT_SPES, OPT_OFFSET, OPT_OFFSET_EPS, OPT_MIN_WEIGHT, OPT_DISABLE,
    OPT_NO_MICROCACHE, OPT_NO_UNROLL, OPT_NO_DIRECT_SECONDARY, OPT_NO_CELL_BOXES, OPT_NO_WALK_ON,
    OPT_BLOCK_SKIP,
    OPT_WATERTIGHT, OPT_GRID_LAMBDA,
    OPT_GRID_MAX_CELLS, OPT_HGRID_THRESHOLD, OPT_BIH_LEAF, OPT_REPEATS, OPT_WARMUP, OPT_QUICK,
    OPT_ONLY, OPT_TILES, OPT_VS, OPT_EMBREE_MAX_ISA, OPT_WORST, OPT_IMPORT_TIMEOUT,
    OPT_IMPORT_MEMORY, OPT_ALLOW_OUTSIDE, OPT_IMPORT_IN_PROCESS, OPT_HELP,
};

struct opt {
    const char *name;
    enum opt_id id;
    const char *arg; /* NULL: a flag */
    unsigned commands;
    const char *help;
};

static const struct opt opts[] = {
    {"scene", OPT_SCENE, "NAME|FILE", CMD_TRACING,
     "spherebox, eye, forest (with :tris=N,shadows=0|1), or a mesh file"},
    {"tracer", OPT_TRACER, "NAME", CMD_TRACING, "the tracer (see rtbench --help)"},
    {"width", OPT_WIDTH, "W", CMD_TRACING | CMD_FIGURES, "image width (default 1280)"},
    {"height", OPT_HEIGHT, "H", CMD_TRACING | CMD_FIGURES, "image height (default 1024)"},
    {"depth", OPT_DEPTH, "D", CMD_TRACING, "maximum recursion depth, 0 = ray casting"},
    {"workers", OPT_WORKERS, "N", CMD_TRACING | CMD_FIGURES,
     "worker threads (\"SPEs\"); default: the machine's cores"},
    {"tile", OPT_TILE, "WxH", CMD_TRACING, "tile size (default 32x32)"},
    {"out", OPT_OUT, "FILE", CMD_RENDER | CMD_VERIFY | CMD_FIGURES | CMD_TILES,
     "image to write (.png, .exr, ...); for figures the results folder"},
    {"json", OPT_JSON, NULL, CMD_ALL & ~CMD_FIGURES, "print one JSON object"},
    {"dma", OPT_DMA, "MODE", CMD_TRACING | CMD_TABLE1,
     "DMA completion: prefetch (default), checking, eager"},
    {"spes", OPT_SPES, "N", CMD_TRACING, "SPEs of the modelled Cell (default 6, as a PS3)"},
    {"offset", OPT_OFFSET, "METHOD", CMD_TRACING,
     "secondary-ray offset: scaled (default, follows |P|) or fixed"},
    {"offset-eps", OPT_OFFSET_EPS, "E", CMD_TRACING, "offset epsilon (scaled 1e-5, fixed 1e-4)"},
    {"min-weight", OPT_MIN_WEIGHT, "W", CMD_TRACING,
     "do not spawn rays weaker than W (default 1/512; 0 spawns every ray)"},
    {"disable", OPT_DISABLE, "EFFECTS", CMD_TRACING,
     "switch effects off: reflection,refraction,texture,shadows"},
    {"no-microcache", OPT_NO_MICROCACHE, NULL, CMD_TRACING, "grid: no micro-cache (paper 3.5)"},
    {"no-unroll", OPT_NO_UNROLL, NULL, CMD_TRACING,
     "grid: one triangle packet per loop iteration (paper 3.6)"},
    {"no-direct-secondary", OPT_NO_DIRECT_SECONDARY, NULL, CMD_TRACING,
     "grid: no direct intersection of secondary rays (paper 3.7)"},
    {"no-cell-boxes", OPT_NO_CELL_BOXES, NULL, CMD_TRACING,
     "grid: no cell boxes (ours, on by default): test every non-empty cell's triangles"},
    {"no-walk-on", OPT_NO_WALK_ON, NULL, CMD_TRACING,
     "grid: no walk-on (ours, on by default): a ray with nothing to test in its cell waits a "
     "pipeline iteration"},
    {"block-skip", OPT_BLOCK_SKIP, NULL, CMD_TRACING,
     "grid: jump across empty 8x8x8 blocks of cells (ours, off by default)"},
    {"watertight", OPT_WATERTIGHT, NULL, CMD_TRACING,
     "watertight ray-triangle test instead of Moller-Trumbore"},
    {"grid-lambda", OPT_GRID_LAMBDA, "L", CMD_TRACING, "grid cells per triangle"},
    {"grid-max-cells", OPT_GRID_MAX_CELLS, "N", CMD_TRACING,
     "grid cell limit of the local-store bit array (paper: 800000)"},
    {"hgrid-threshold", OPT_HGRID_THRESHOLD, "N", CMD_TRACING,
     "hgrid: triangles above which a cell holds a sub-grid"},
    {"bih-leaf", OPT_BIH_LEAF, "N", CMD_TRACING, "bih: triangles per leaf"},
    {"repeats", OPT_REPEATS, "N", CMD_BENCH | CMD_FIGURES | CMD_TILES | CMD_TABLE1,
     "timed repeats (medians are reported)"},
    {"warmup", OPT_WARMUP, "N", CMD_BENCH | CMD_FIGURES | CMD_TILES, "untimed warm-up runs"},
    {"quick", OPT_QUICK, NULL, CMD_FIGURES | CMD_TABLE1, "smaller images and fewer repeats"},
    {"only", OPT_ONLY, "LIST", CMD_FIGURES, "figures to run, e.g. fig3,fig8"},
    {"tiles", OPT_TILES, "LIST", CMD_TILES,
     "tile shapes to sweep, e.g. 8x8,32x32,640x2 (default: the paper's Fig. 3 set)"},
    {"vs", OPT_VS, "NAME", CMD_BENCH, "the opponent: embree (default) or embree16"},
    {"embree-max-isa", OPT_EMBREE_MAX_ISA, "ISA", CMD_TRACING,
     "Embree references: widest instruction set, one of" EMBREE_ISA_LIST " (grid: sse4.2)"},
    {"worst", OPT_WORST, "FILE", CMD_VERIFY,
     "where to write the worst disagreeing rays (default verify-worst.json)"},
    {"import-timeout", OPT_IMPORT_TIMEOUT, "S", CMD_TRACING,
     "mesh files: seconds the importer (a child process) may take (default 30, plus 1 per MB)"},
    {"import-memory", OPT_IMPORT_MEMORY, "MB", CMD_TRACING,
     "mesh files: resident memory the importer may use (default: half the machine's)"},
    {"allow-outside-textures", OPT_ALLOW_OUTSIDE, NULL, CMD_TRACING,
     "mesh files: read textures and other files they name outside their folder"},
    {"import-in-process", OPT_IMPORT_IN_PROCESS, NULL, CMD_TRACING,
     "mesh files: import in rtbench itself, to measure what the sandbox costs (a crash or "
     "hang of the importer then stops rtbench)"},
    {"help", OPT_HELP, NULL, CMD_ALL, "this help"},
};
#define NOPTS (sizeof opts / sizeof opts[0])

static const struct {
    const char *name;
    enum cli_command cmd;
    const char *help;
} commands[] = {
    {"render", CMD_RENDER, "one image with one tracer: build, render, time-to-image, rays"},
    {"verify", CMD_VERIFY, "every ray of a render re-traced by Embree: agreement"},
    {"bench", CMD_BENCH, "a tracer and Embree on the same work in one run, as ratios"},
    {"figures", CMD_FIGURES, "regenerate the paper's figures and tables into results/"},
    {"tiles", CMD_TILES, "render time over tile sizes and shapes (Fig. 3)"},
    {"table1", CMD_TABLE1, "the paper's Table 1: modelled and measured load costs"},
    {"scenes", CMD_SCENES, "list the built-in scenes"},
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

static enum err_status parse_uint(const char *name, const char *v, unsigned long lo,
                                  unsigned long hi, unsigned *out, struct err *e)
{
    char *end = NULL;
    errno = 0;
    unsigned long x = strtoul(v, &end, 10);
    if (!*v || *end || v[0] == '-' || v[0] == '+' || errno || x < lo || x > hi)
        return err_set(e, ERR_USAGE, "--%s: expected an integer in %lu..%lu, got '%s'", name, lo,
                       hi, v);
    *out = (unsigned)x;
    return ERR_OK;
}

static enum err_status parse_float(const char *name, const char *v, double lo, double hi,
                                   float *out, struct err *e)
{
    char *end = NULL;
    errno = 0;
    double x = strtod(v, &end);
    if (!*v || *end || errno || !isfinite(x) || x < lo || x > hi)
        return err_set(e, ERR_USAGE, "--%s: expected a number in %g..%g, got '%s'", name, lo, hi,
                       v);
    *out = (float)x;
    return ERR_OK;
}

static enum err_status parse_tile(const char *v, struct render_opts *r, struct err *e)
{
    char *end = NULL;
    unsigned long w = strtoul(v, &end, 10);
    if (end == v || (*end != 'x' && *end != 'X'))
        return err_set(e, ERR_USAGE, "--tile: expected WxH (e.g. 32x32), got '%s'", v);
    const char *hs = end + 1;
    unsigned long h = strtoul(hs, &end, 10);
    if (end == hs || *end || w == 0 || h == 0 || w > 16384 || h > 16384 || v[0] == '-' ||
        hs[0] == '-')
        return err_set(e, ERR_USAGE, "--tile: expected WxH with sides 1..16384, got '%s'", v);
    r->tile_w = (uint32_t)w;
    r->tile_h = (uint32_t)h;
    return ERR_OK;
}

static enum err_status parse_effects(const char *v, unsigned *bits, struct err *e)
{
    static const struct {
        const char *name;
        unsigned bit;
    } names[] = {{"reflection", EFFECT_REFLECTION},
                 {"refraction", EFFECT_REFRACTION},
                 {"texture", EFFECT_TEXTURE},
                 {"shadows", EFFECT_SHADOWS}};
    char buf[128];
    if (strlen(v) >= sizeof buf || !*v)
        return err_set(e, ERR_USAGE, "--disable: expected a list of effects, got '%s'", v);
    strcpy(buf, v);
    for (char *save = NULL, *it = strtok_r(buf, ",", &save); it; it = strtok_r(NULL, ",", &save)) {
        size_t i = 0;
        while (i < 4 && strcmp(it, names[i].name) != 0)
            i++;
        if (i == 4)
            return err_set(e, ERR_USAGE,
                           "--disable: unknown effect '%s' (reflection, refraction, texture, "
                           "shadows)",
                           it);
        *bits |= names[i].bit;
    }
    return ERR_OK;
}

static enum err_status apply(struct cli *c, const struct opt *o, const char *v, struct err *e)
{
    struct render_opts *r = &c->render;
    struct tracer_desc *d = &c->desc;
    unsigned u = 0;
    switch (o->id) {
    case OPT_SCENE: c->scene = v; return ERR_OK;
    case OPT_TRACER:
        if (!registry_find(v)) {
            char names[128];
            registry_names(names, sizeof names);
            return err_set(e, ERR_USAGE, "--tracer: unknown tracer '%s' (known: %s)", v, names);
        }
        c->tracer = v;
        return ERR_OK;
    case OPT_WIDTH: return parse_uint(o->name, v, 1, 16384, &r->width, e);
    case OPT_HEIGHT: return parse_uint(o->name, v, 1, 16384, &r->height, e);
    case OPT_DEPTH: return parse_uint(o->name, v, 0, DEPTH_MAX, &r->shade.max_depth, e);
    case OPT_WORKERS: return parse_uint(o->name, v, 1, 256, &r->spe.workers, e);
    case OPT_TILE: return parse_tile(v, r, e);
    case OPT_OUT: c->out = v; return ERR_OK;
    case OPT_JSON: c->json = true; return ERR_OK;
    case OPT_DMA:
        if (!spe_dma_mode_parse(v, &r->spe.dma))
            return err_set(e, ERR_USAGE,
                           "--dma: unknown mode '%s' (prefetch, checking, eager)", v);
        return ERR_OK;
    case OPT_SPES: return parse_uint(o->name, v, 1, 64, &c->spes, e);
    case OPT_OFFSET:
        if (strcmp(v, "scaled") == 0)
            r->shade.offset = OFFSET_SCALED;
        else if (strcmp(v, "fixed") == 0)
            r->shade.offset = OFFSET_FIXED;
        else
            return err_set(e, ERR_USAGE, "--offset: unknown method '%s' (scaled, fixed)", v);
        return ERR_OK;
    case OPT_OFFSET_EPS: return parse_float(o->name, v, 0.0, 1.0, &r->shade.offset_eps, e);
    case OPT_MIN_WEIGHT:
        if (parse_float(o->name, v, 0.0, 1.0, &r->shade.min_weight, e) != ERR_OK)
            return e->status;
        /* In shade_opts 0 means the default; no cut-off is negative. */
        if (r->shade.min_weight == 0.0f)
            r->shade.min_weight = -1.0f;
        return ERR_OK;
    case OPT_DISABLE: return parse_effects(v, &r->shade.effects_off, e);
    case OPT_NO_MICROCACHE: d->no_microcache = true; return ERR_OK;
    case OPT_NO_UNROLL: d->no_unroll = true; return ERR_OK;
    case OPT_NO_DIRECT_SECONDARY: d->no_direct_secondary = true; return ERR_OK;
    case OPT_NO_CELL_BOXES: d->no_cell_boxes = true; return ERR_OK;
    case OPT_NO_WALK_ON: d->no_walk_on = true; return ERR_OK;
    case OPT_BLOCK_SKIP: d->block_skip = true; return ERR_OK;
    case OPT_WATERTIGHT: d->watertight = true; return ERR_OK;
    case OPT_GRID_LAMBDA: return parse_float(o->name, v, 0.01, 1000.0, &d->grid_lambda, e);
    case OPT_GRID_MAX_CELLS: return parse_uint(o->name, v, 1, 100000000, &d->grid_max_cells, e);
    case OPT_HGRID_THRESHOLD: return parse_uint(o->name, v, 1, 1000000, &d->hgrid_threshold, e);
    case OPT_BIH_LEAF: return parse_uint(o->name, v, 1, 1024, &d->bih_leaf_size, e);
    case OPT_REPEATS:
        if (parse_uint(o->name, v, 1, 1000, &u, e) != ERR_OK)
            return e->status;
        c->repeats = u;
        return ERR_OK;
    case OPT_WARMUP:
        if (parse_uint(o->name, v, 0, 1000, &u, e) != ERR_OK)
            return e->status;
        c->warmup = u;
        return ERR_OK;
    case OPT_QUICK: c->quick = true; return ERR_OK;
    case OPT_ONLY: c->only = v; return ERR_OK;
    case OPT_TILES: c->tiles = v; return ERR_OK;
    case OPT_VS:
        if (!registry_find(v))
            return err_set(e, ERR_USAGE, "--vs: unknown tracer '%s'", v);
        c->vs = v;
        return ERR_OK;
    case OPT_EMBREE_MAX_ISA:
        if (!embree_isa_known(v))
            return err_set(e, ERR_USAGE,
                           "--embree-max-isa: unknown instruction set '%s' (one of" EMBREE_ISA_LIST
                           ")", v);
        d->embree_max_isa = v;
        return ERR_OK;
    case OPT_WORST: c->worst = v; return ERR_OK;
    case OPT_IMPORT_TIMEOUT: {
        float seconds = 0.0f;
        if (parse_float(o->name, v, 0.1, 86400.0, &seconds, e) != ERR_OK)
            return e->status;
        c->load.import_timeout_s = (double)seconds;
        return ERR_OK;
    }
    case OPT_IMPORT_MEMORY:
        return parse_uint(o->name, v, 64, 16u << 20, &c->load.import_memory_mb, e);
    case OPT_ALLOW_OUTSIDE: c->load.allow_outside_files = true; return ERR_OK;
    case OPT_IMPORT_IN_PROCESS: c->load.in_process = true; return ERR_OK;
    case OPT_HELP: c->help = true; return ERR_OK;
    }
    return err_set(e, ERR_USAGE, "internal: option --%s has no handler", o->name);
}

enum err_status cli_parse(int argc, char **argv, struct cli *c, struct err *e)
{
    memset(c, 0, sizeof *c);
    c->scene = "spherebox";
    c->tracer = "grid";
    c->vs = "embree";
    c->spes = 6;
    c->warmup = 1;
    if (argc < 2)
        return err_set(e, ERR_USAGE, "no command given (try rtbench --help)");
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        c->help = true;
        return ERR_OK;
    }
    for (size_t i = 0; i < NCOMMANDS; i++)
        if (strcmp(cmd, commands[i].name) == 0) {
            c->command = commands[i].cmd;
            c->command_name = commands[i].name;
        }
    if (!c->command)
        return err_set(e, ERR_USAGE,
                       "unknown command '%s' (render, verify, bench, figures, tiles, table1, "
                       "scenes)",
                       cmd);
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        if (strncmp(a, "--", 2) != 0)
            return err_set(e, ERR_USAGE, "%s: unexpected argument '%s'", cmd, a);
        const char *name = a + 2, *eq = strchr(name, '=');
        size_t len = eq ? (size_t)(eq - name) : strlen(name);
        const struct opt *o = NULL;
        for (size_t k = 0; k < NOPTS; k++)
            if (strlen(opts[k].name) == len && strncmp(opts[k].name, name, len) == 0)
                o = &opts[k];
        if (!o || !(o->commands & c->command))
            return err_set(e, ERR_USAGE, "%s: unknown option '--%.*s' (try rtbench %s --help)",
                           cmd, (int)len, name, cmd);
        const char *v = NULL;
        if (o->arg) {
            if (eq)
                v = eq + 1;
            else if (i + 1 < argc)
                v = argv[++i];
            else
                return err_set(e, ERR_USAGE, "--%s needs a value (%s)", o->name, o->arg);
        } else if (eq) {
            return err_set(e, ERR_USAGE, "--%s takes no value", o->name);
        }
        if (apply(c, o, v, e) != ERR_OK)
            return e->status;
    }
    return ERR_OK;
}

void cli_usage(enum cli_command command, FILE *f)
{
    if (!command) {
        char names[128];
        registry_names(names, sizeof names);
        fprintf(f, "usage: rtbench COMMAND [options]\n\ncommands:\n");
        for (size_t i = 0; i < NCOMMANDS; i++)
            fprintf(f, "  %-8s %s\n", commands[i].name, commands[i].help);
        fprintf(f, "\ntracers: %s\nrtbench COMMAND --help lists the command's options.\n", names);
        fprintf(f, "Exit status: 0 success, 2 bad usage or bad input, 1 other failures.\n");
        return;
    }
    for (size_t i = 0; i < NCOMMANDS; i++)
        if (commands[i].cmd == command)
            fprintf(f, "usage: rtbench %s [options]\n%s\n\noptions:\n", commands[i].name,
                    commands[i].help);
    for (size_t k = 0; k < NOPTS; k++) {
        if (!(opts[k].commands & command))
            continue;
        char head[48];
        snprintf(head, sizeof head, "--%s%s%s", opts[k].name, opts[k].arg ? " " : "",
                 opts[k].arg ? opts[k].arg : "");
        fprintf(f, "  %-26s %s\n", head, opts[k].help);
    }
}
