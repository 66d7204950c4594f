/* rtbench's options, read and recorded from one list: see options.h. */
#include "harness/options.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cell/counters.h"
#include "cell/spe.h"
#include "harness/embree_scene.h"
#include "harness/figures.h"
#include "harness/registry.h"
#include "scenes/scene.h"
#include "tracers/bih_packet/bih.h"
#include "tracers/frame.h"
#include "tracers/grid/grid.h"
#include "tracers/hgrid/hgrid.h"
#include "tracers/shade.h"

enum opt_kind { FLAG, UINT, FLOAT, TEXT, CUSTOM };

struct opt {
    const char *name, *arg;
    unsigned commands;
    enum opt_kind kind;
    size_t offset, size; /* of the field in struct cli */
    double lo, hi;
    int recorded;
    const char *help;
};

#define FIELD_SIZE(field) sizeof(((struct cli *)0)->field)

static const struct opt opts[OPT_COUNT] = {
#define OPTIONS_ENTRY(id, name, arg, commands, kind, field, lo, hi, dflt, recorded, help)          \
    [OPT_##id] = {name, arg, commands, kind, offsetof(struct cli, field), FIELD_SIZE(field),      \
                  lo, hi, recorded, help},
    OPTIONS_LIST(OPTIONS_ENTRY)
#undef OPTIONS_ENTRY
};

/* Each kind's field has the size its reader writes. */
#define OPTIONS_CHECK(id, name, arg, commands, kind, field, lo, hi, dflt, recorded, help)           \
    _Static_assert(kind != FLAG || FIELD_SIZE(field) == sizeof(bool), "--" name ": not a bool");   \
    _Static_assert(kind != UINT || FIELD_SIZE(field) == sizeof(unsigned), "--" name ": not 32 bits"); \
    _Static_assert(kind != FLOAT || FIELD_SIZE(field) == sizeof(float), "--" name ": not a float"); \
    _Static_assert(kind != TEXT || FIELD_SIZE(field) == sizeof(char *), "--" name ": not a string");
OPTIONS_LIST(OPTIONS_CHECK)
#undef OPTIONS_CHECK

/* What 0 stands for in a UINT or FLOAT field (evaluated when asked: the
 * machine's cores, say). */
static double default_of(enum opt_id id)
{
    switch (id) {
#define OPTIONS_DEFAULT(id, name, arg, commands, kind, field, lo, hi, dflt, recorded, help)         \
    case OPT_##id: return (double)(dflt);
        OPTIONS_LIST(OPTIONS_DEFAULT)
#undef OPTIONS_DEFAULT
    case OPT_COUNT: break;
    }
    return 0.0;
}

static void *field_of(struct cli *c, enum opt_id id) { return (char *)c + opts[id].offset; }

static const void *cfield_of(const struct cli *c, enum opt_id id)
{
    return (const char *)c + opts[id].offset;
}

const char *options_name(enum opt_id id) { return id < OPT_COUNT ? opts[id].name : "?"; }

bool options_takes_value(enum opt_id id) { return id < OPT_COUNT && opts[id].arg; }

enum opt_id options_find(const char *name, size_t len, enum cli_command command)
{
    for (unsigned i = 0; i < OPT_COUNT; i++)
        if (strlen(opts[i].name) == len && strncmp(opts[i].name, name, len) == 0 &&
            (opts[i].commands & command))
            return (enum opt_id)i;
    return OPT_COUNT;
}

/* ---- readers ---- */

static enum err_status parse_uint(const char *name, const char *v, double lo, double hi,
                                  unsigned *out, struct err *e)
{
    char *end = NULL;
    errno = 0;
    unsigned long x = strtoul(v, &end, 10);
    if (!*v || *end || v[0] == '-' || v[0] == '+' || errno || (double)x < lo || (double)x > hi)
        return err_set(e, ERR_USAGE, "--%s: expected an integer in %.0f..%.0f, got '%s'", name,
                       lo, hi, v);
    *out = (unsigned)x;
    return ERR_OK;
}

static enum err_status parse_double(const char *name, const char *v, double lo, double hi,
                                    double *out, struct err *e)
{
    char *end = NULL;
    errno = 0;
    double x = strtod(v, &end);
    if (!*v || *end || errno || !isfinite(x) || x < lo || x > hi)
        return err_set(e, ERR_USAGE, "--%s: expected a number in %g..%g, got '%s'", name, lo, hi,
                       v);
    *out = x;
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

static const struct {
    const char *name;
    unsigned bit;
} effects[] = {{"reflection", EFFECT_REFLECTION},
               {"refraction", EFFECT_REFRACTION},
               {"texture", EFFECT_TEXTURE},
               {"shadows", EFFECT_SHADOWS}};
#define NEFFECTS (sizeof effects / sizeof effects[0])

static enum err_status parse_effects(const char *v, unsigned *bits, struct err *e)
{
    char buf[128];
    if (strlen(v) >= sizeof buf || !*v)
        return err_set(e, ERR_USAGE, "--disable: expected a list of effects, got '%s'", v);
    strcpy(buf, v);
    for (char *save = NULL, *it = strtok_r(buf, ",", &save); it; it = strtok_r(NULL, ",", &save)) {
        size_t i = 0;
        while (i < NEFFECTS && strcmp(it, effects[i].name) != 0)
            i++;
        if (i == NEFFECTS)
            return err_set(e, ERR_USAGE,
                           "--disable: unknown effect '%s' (reflection, refraction, texture, "
                           "shadows)",
                           it);
        *bits |= effects[i].bit;
    }
    return ERR_OK;
}

/* The CUSTOM options' readers. */
/* --scaling-sizes: triangle counts as the scenes take them (tris=N),
 * strictly increasing. */
static enum err_status parse_sizes(const char *v, struct cli *c, struct err *e)
{
    c->nscaling_sizes = 0;
    const char *p = v;
    for (;;) {
        char *end;
        errno = 0;
        unsigned long long x = strtoull(p, &end, 10);
        if (end == p || errno || (*end && *end != ',') || *p == '-' || x < 100 || x > 50000000)
            return err_set(e, ERR_USAGE,
                           "--scaling-sizes: '%s' is not a list of triangle counts from 100 to "
                           "50000000, e.g. 50000,200000",
                           v);
        if (c->nscaling_sizes == CLI_MAX_SCALING_SIZES)
            return err_set(e, ERR_USAGE, "--scaling-sizes: more than %d sizes in '%s'",
                           CLI_MAX_SCALING_SIZES, v);
        if (c->nscaling_sizes && x <= c->scaling_sizes[c->nscaling_sizes - 1])
            return err_set(e, ERR_USAGE, "--scaling-sizes: '%s' does not increase", v);
        c->scaling_sizes[c->nscaling_sizes++] = (uint32_t)x;
        if (!*end)
            return ERR_OK;
        p = end + 1;
    }
}

/* --simd-scenes: names of the figures' scenes, comma-separated. */
static enum err_status parse_simd_scenes(const char *v, struct cli *c, struct err *e)
{
    c->simd_scenes = 0;
    for (const char *p = v;;) {
        size_t n = strcspn(p, ",");
        unsigned k = 0;
        while (k < FIGURES_NSCENES &&
               (strlen(figures_scenes[k]) != n || strncmp(p, figures_scenes[k], n) != 0))
            k++;
        if (k == FIGURES_NSCENES)
            return err_set(e, ERR_USAGE,
                           "--simd-scenes: '%.*s' is not one of the figures' scenes (spherebox, "
                           "eye, forest)",
                           (int)n, p);
        c->simd_scenes |= 1u << k;
        if (!p[n])
            return ERR_OK;
        p += n + 1;
    }
}

static enum err_status apply_custom(struct cli *c, enum opt_id id, const char *v, struct err *e)
{
    struct render_opts *r = &c->render;
    double x = 0.0;
    switch (id) {
    case OPT_VS:
        if (strcmp(v, "embree") != 0 && strcmp(v, "embree16") != 0)
            return err_set(e, ERR_USAGE, "--vs: '%s' is not an opponent (embree, embree16)", v);
        c->vs = v;
        return ERR_OK;
    case OPT_TRACER:
        if (!registry_find(v)) {
            char names[128];
            registry_names(names, sizeof names);
            return err_set(e, ERR_USAGE, "--%s: unknown tracer '%s' (known: %s)",
                           opts[id].name, v, names);
        }
        *(const char **)field_of(c, id) = v;
        return ERR_OK;
    case OPT_TILE: return parse_tile(v, r, e);
    case OPT_DMA:
        if (!spe_dma_mode_parse(v, &r->spe.dma))
            return err_set(e, ERR_USAGE, "--dma: unknown mode '%s' (prefetch, checking, eager)",
                           v);
        return ERR_OK;
    case OPT_OFFSET:
        if (strcmp(v, "scaled") == 0)
            r->shade.offset = OFFSET_SCALED;
        else if (strcmp(v, "fixed") == 0)
            r->shade.offset = OFFSET_FIXED;
        else
            return err_set(e, ERR_USAGE, "--offset: unknown method '%s' (scaled, fixed)", v);
        return ERR_OK;
    case OPT_OFFSET_EPS:
        if (parse_double(opts[id].name, v, 0.0, 1.0, &x, e) != ERR_OK)
            return e->status;
        r->shade.offset_eps = (float)x;
        return ERR_OK;
    case OPT_MIN_WEIGHT:
        if (parse_double(opts[id].name, v, 0.0, 1.0, &x, e) != ERR_OK)
            return e->status;
        /* In shade_opts 0 means the default; no cut-off is negative. */
        r->shade.min_weight = x == 0.0 ? -1.0f : (float)x;
        return ERR_OK;
    case OPT_DISABLE: return parse_effects(v, &r->shade.effects_off, e);
    case OPT_EMBREE_MAX_ISA:
        if (!embree_isa_known(v))
            return err_set(e, ERR_USAGE,
                           "--embree-max-isa: unknown instruction set '%s' (one of" EMBREE_ISA_LIST
                           ")",
                           v);
        c->desc.embree_max_isa = v;
        return ERR_OK;
    case OPT_PAIRS:
        if (strcmp(v, "at-once") == 0)
            c->pairs = PAIRS_AT_ONCE;
        else if (strcmp(v, "back-to-back") == 0)
            c->pairs = PAIRS_BACK_TO_BACK;
        else
            return err_set(e, ERR_USAGE, "--pairs: unknown mode '%s' (at-once, back-to-back)", v);
        return ERR_OK;
    case OPT_SCALING_SIZES: return parse_sizes(v, c, e);
    case OPT_SIMD_SCENES: return parse_simd_scenes(v, c, e);
    case OPT_IMPORT_TIMEOUT:
        if (parse_double(opts[id].name, v, 0.1, 86400.0, &x, e) != ERR_OK)
            return e->status;
        c->load.import_timeout_s = x;
        return ERR_OK;
    default: break;
    }
    return err_set(e, ERR_USAGE, "internal: option --%s has no reader", opts[id].name);
}

enum err_status options_apply(struct cli *c, enum opt_id id, const char *v, struct err *e)
{
    const struct opt *o = &opts[id];
    double x = 0.0;
    switch (o->kind) {
    case FLAG: *(bool *)field_of(c, id) = true; return ERR_OK;
    case UINT: return parse_uint(o->name, v, o->lo, o->hi, field_of(c, id), e);
    case FLOAT:
        if (parse_double(o->name, v, o->lo, o->hi, &x, e) != ERR_OK)
            return e->status;
        *(float *)field_of(c, id) = (float)x;
        return ERR_OK;
    case TEXT: *(const char **)field_of(c, id) = v; return ERR_OK;
    case CUSTOM: return apply_custom(c, id, v, e);
    }
    return err_set(e, ERR_USAGE, "internal: option --%s has no kind", o->name);
}

/* The tracers that honour each tracer-specific option. --watertight is
 * the shared watertight test (tracers/isect.h) for grid, hgrid and BIH, and
 * Embree's robust mode for the Embree tracers. */
static const struct {
    enum opt_id id;
    const char *tracers; /* space-separated */
} honoured_by[] = {
    {OPT_NO_MICROCACHE, "grid hgrid"},   {OPT_NO_UNROLL, "grid hgrid"},
    {OPT_NO_DIRECT_SECONDARY, "grid hgrid"}, {OPT_NO_CELL_BOXES, "grid hgrid"},
    {OPT_NO_WALK_ON, "grid hgrid"},      {OPT_BLOCK_SKIP, "grid hgrid"},
    {OPT_GRID_LAMBDA, "grid hgrid"},     {OPT_GRID_MAX_CELLS, "grid hgrid"},
    {OPT_HGRID_THRESHOLD, "hgrid"},      {OPT_BIH_LEAF, "bih"},
    {OPT_WATERTIGHT, "grid hgrid bih embree embree16"},
};

/* Whether c gives option id a value other than its default. */
static bool option_given(const struct cli *c, enum opt_id id)
{
    const void *p = cfield_of(c, id);
    switch (opts[id].kind) {
    case FLAG: return *(const bool *)p;
    case UINT: return *(const unsigned *)p != 0;
    case FLOAT: return *(const float *)p != 0.0f;
    default: return false;
    }
}

/* Whether tracer honours option id (options honoured_by does not list
 * are every tracer's). */
static bool tracer_has(const char *tracer, enum opt_id id)
{
    for (size_t i = 0; i < sizeof honoured_by / sizeof honoured_by[0]; i++) {
        if (honoured_by[i].id != id)
            continue;
        const char *list = honoured_by[i].tracers;
        size_t n = strlen(tracer);
        for (const char *p = list; (p = strstr(p, tracer)); p += n)
            if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
                return true;
        return false;
    }
    return true;
}

/* Every option's name as a command line has it, "--no-unroll". */
static const char *const dashed[] = {
#define OPTIONS_DASHED(id, name, ...) "--" name,
    OPTIONS_LIST(OPTIONS_DASHED)
#undef OPTIONS_DASHED
};

unsigned options_desc_words(const struct tracer_desc *desc, const char *tracer,
                            const char *words[], unsigned max, char (*num)[32], unsigned max_num,
                            unsigned *nnum)
{
    struct cli tmp;
    memset(&tmp, 0, sizeof tmp);
    tmp.desc = *desc;
    const size_t lo = offsetof(struct cli, desc), hi = lo + sizeof tmp.desc;
    unsigned n = 0, nn = 0;
    for (unsigned k = 0; k < OPT_COUNT; k++) {
        enum opt_id id = (enum opt_id)k;
        if (opts[k].offset < lo || opts[k].offset >= hi || !tracer_has(tracer, id))
            continue;
        const char *value = NULL;
        if (k == OPT_EMBREE_MAX_ISA)
            value = desc->embree_max_isa;
        else if (option_given(&tmp, id) && opts[k].kind != FLAG) {
            if (nn == max_num)
                return max + 1;
            const void *p = cfield_of(&tmp, id);
            if (opts[k].kind == UINT)
                snprintf(num[nn], sizeof num[nn], "%u", *(const unsigned *)p);
            else
                snprintf(num[nn], sizeof num[nn], "%.9g", (double)*(const float *)p);
            value = num[nn++];
        } else if (!(option_given(&tmp, id) && opts[k].kind == FLAG))
            continue;
        if (k == OPT_EMBREE_MAX_ISA && !value)
            continue;
        if (n + 2 > max)
            return max + 1;
        words[n++] = dashed[k];
        if (value)
            words[n++] = value;
    }
    *nnum = nn;
    return n;
}

enum err_status options_check_tracer(const struct cli *c, struct err *e)
{
    for (size_t i = 0; i < sizeof honoured_by / sizeof honoured_by[0]; i++)
        if (option_given(c, honoured_by[i].id) && !tracer_has(c->tracer, honoured_by[i].id))
            return err_set(e, ERR_USAGE, "--%s: the tracer %s does not have it (only: %s)",
                           opts[honoured_by[i].id].name, c->tracer, honoured_by[i].tracers);
    return ERR_OK;
}

/* Where an option means something else under one command, its own text. */
static const struct {
    enum opt_id id;
    enum cli_command command;
    const char *arg, *help;
} help_for[] = {
    {OPT_OUT, CMD_FIGURES, "DIR", "the results folder (default results)"},
    {OPT_OUT, CMD_TILES, "DIR", "a folder for the sweep's CSV, JSON and plot (default: none)"},
    {OPT_OUT, CMD_BASELINE, "DIR", "the suite's folder: DIR/baseline.json (needed)"},
    {OPT_OUT, CMD_TREND, "DIR", "the plots' folder: trend.csv, trend_*.png and .svg (needed)"},
    {OPT_OUT, CMD_RENDER, "FILE", "image to write (.png, .exr, ...; default: none)"},
    {OPT_OUT, CMD_VERIFY, "FILE", "the render's image (.png, .exr, ...; default: none)"},
    {OPT_QUICK, CMD_TABLE1, NULL, "a 4 MiB buffer, 4096 loads and 3 repeats a pattern"},
    {OPT_QUICK, CMD_HARDCASES, NULL, "50 000 rays a point instead of 1 000 000 (under a minute)"},
    {OPT_WARMUP, CMD_RENDER, "N", "untimed renders before the timed one (default 0)"},
    {OPT_REPEATS, CMD_BASELINE, "N", "rounds of the suite (default 5)"},
    {OPT_REPEATS, CMD_BENCH, "N", "timed repeats of each side (default 5; medians reported)"},
    {OPT_REPEATS, CMD_TABLE1, "N", "timed repeats of each load pattern (default 5)"},
    {OPT_REPEATS, CMD_TILES, "N", "timed rounds of each tile shape (default 6)"},
};

void options_usage(enum cli_command command, FILE *f)
{
    char tracers[128];
    registry_names(tracers, sizeof tracers);
    for (unsigned k = 0; k < OPT_COUNT; k++) {
        if (!(opts[k].commands & command))
            continue;
        const char *arg = opts[k].arg, *help = opts[k].help;
        for (size_t i = 0; i < sizeof help_for / sizeof help_for[0]; i++)
            if (help_for[i].id == (enum opt_id)k && help_for[i].command == command)
                arg = help_for[i].arg, help = help_for[i].help;
        char head[48];
        snprintf(head, sizeof head, "--%s%s%s", opts[k].name, arg ? " " : "", arg ? arg : "");
        fprintf(f, "  %-26s %s%s%s\n", head, help, k == OPT_TRACER ? " " : "",
                k == OPT_TRACER ? tracers : "");
    }
}

/* ---- what results record ---- */

/* The JSON key of an option: its name with '_' for '-'. */
static void json_key(enum opt_id id, char *out, size_t size)
{
    snprintf(out, size, "%s", opts[id].name);
    for (char *p = out; *p; p++)
        if (*p == '-')
            *p = '_';
}

/* A float as the decimal number it was written as (1e-05, not the
 * 9.99999974737875e-06 its double is). */
static double decimal(float x)
{
    char text[32];
    snprintf(text, sizeof text, "%.7g", (double)x);
    return strtod(text, NULL);
}

/* The CUSTOM options' values, the defaults filled in. */
static cJSON *custom_json(const struct cli *c, enum opt_id id)
{
    const struct render_opts *r = &c->render;
    char text[160];
    switch (id) {
    case OPT_TILE:
        snprintf(text, sizeof text, "%ux%u", r->tile_w ? r->tile_w : FRAME_DEFAULT_TILE,
                 r->tile_h ? r->tile_h : FRAME_DEFAULT_TILE);
        return cJSON_CreateString(text);
    case OPT_DMA: return cJSON_CreateString(spe_dma_mode_name(r->spe.dma));
    case OPT_OFFSET:
        return cJSON_CreateString(r->shade.offset == OFFSET_FIXED ? "fixed" : "scaled");
    case OPT_OFFSET_EPS:
        return cJSON_CreateNumber(decimal(r->shade.offset_eps > 0.0f ? r->shade.offset_eps
                                          : r->shade.offset == OFFSET_FIXED ? SHADE_OFFSET_FIXED_EPS
                                                                            : SHADE_OFFSET_SCALED_EPS));
    case OPT_MIN_WEIGHT: /* negative: every ray is spawned */
        return cJSON_CreateNumber(r->shade.min_weight < 0.0f    ? 0.0
                                  : r->shade.min_weight == 0.0f ? decimal(SHADE_DEFAULT_MIN_WEIGHT)
                                                                : decimal(r->shade.min_weight));
    case OPT_DISABLE: {
        cJSON *a = cJSON_CreateArray();
        for (size_t i = 0; i < NEFFECTS; i++)
            if (r->shade.effects_off & effects[i].bit)
                cJSON_AddItemToArray(a, cJSON_CreateString(effects[i].name));
        return a;
    }
    case OPT_EMBREE_MAX_ISA:
        return c->desc.embree_max_isa ? cJSON_CreateString(c->desc.embree_max_isa)
                                      : cJSON_CreateNull();
    default: break;
    }
    return cJSON_CreateNull();
}

cJSON *options_json(const struct cli *c)
{
    cJSON *j = cJSON_CreateObject();
    for (unsigned i = 0; i < OPT_COUNT; i++) {
        const enum opt_id id = (enum opt_id)i;
        if (!opts[id].recorded)
            continue;
        char key[64];
        json_key(id, key, sizeof key);
        const void *p = cfield_of(c, id);
        switch (opts[id].kind) {
        case FLAG: cJSON_AddBoolToObject(j, key, *(const bool *)p); break;
        case UINT: {
            unsigned u = *(const unsigned *)p;
            cJSON_AddNumberToObject(j, key, u ? (double)u : default_of(id));
            break;
        }
        case FLOAT: {
            float x = *(const float *)p;
            cJSON_AddNumberToObject(j, key, x != 0.0f ? decimal(x) : default_of(id));
            break;
        }
        case TEXT:
            if (*(const char *const *)p)
                cJSON_AddStringToObject(j, key, *(const char *const *)p);
            else
                cJSON_AddNullToObject(j, key);
            break;
        case CUSTOM: cJSON_AddItemToObject(j, key, custom_json(c, id)); break;
        }
    }
    return j;
}

cJSON *options_json_for(const struct cli *c, const struct tracer_desc *desc,
                        const struct render_opts *r)
{
    struct cli x = *c;
    x.desc = *desc;
    x.render = *r;
    return options_json(&x);
}

bool *options_desc_flag(struct tracer_desc *d, enum opt_id id)
{
    const size_t base = offsetof(struct cli, desc);
    if (id >= OPT_COUNT || opts[id].kind != FLAG || opts[id].offset < base ||
        opts[id].offset >= base + sizeof *d)
        return NULL;
    return (bool *)((char *)d + (opts[id].offset - base));
}
