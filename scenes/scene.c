/* The scene model: building, validation, effects, loading by name.
 * See scene.h for the layout contract the tracers rely on. */
#include "scenes/scene.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cell/host_alloc.h"
#include "scenes/vec3.h"

static const struct scene_builtin builtins[] = {
    {"spherebox", "mirror spheres in a box: many widely spread secondary rays", 50000,
     scene_make_spherebox},
    {"eye", "layered transparent eye (cornea, lens): many bundled secondary rays", 50000,
     scene_make_eye},
    {"forest", "textured sparse terrain with small dense detail: nearly all rays primary",
     170000, scene_make_forest},
};

const struct scene_builtin *scene_builtins(unsigned *count)
{
    *count = (unsigned)(sizeof builtins / sizeof builtins[0]);
    return builtins;
}

/* What workers read through their software cache (materials, textures,
 * texels) starts on this boundary, larger than any cache way: a line's set
 * then depends on its offset in the table, not on where the heap put it, so
 * hit and miss counts are the same in every run. */
#define CACHED_ALIGN 65536u

/* Every array workers reach comes from host_alloc (whole 128-byte lines, so
 * a cache fill of an array's last line stays inside it); growing one copies. */
static void *aligned_realloc(void *old, size_t old_bytes, size_t bytes, size_t align)
{
    void *p = host_alloc(bytes, align);
    if (!p)
        return NULL;
    if (old) {
        memcpy(p, old, old_bytes < bytes ? old_bytes : bytes);
        free(old);
    }
    return p;
}

struct scene *scene_new(const char *name)
{
    struct scene *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    snprintf(s->name, sizeof s->name, "%s", name);
    for (int i = 0; i < 3; i++)
        s->ambient[i] = 0.1f;
    s->camera = (struct camera){{0, 0, -5}, {0, 0, 0}, {0, 1, 0}, 45.0f};
    return s;
}

enum err_status scene_reserve(struct scene *s, uint32_t n, struct err *e)
{
    uint64_t want = (uint64_t)s->ntris + n;
    if (want > UINT32_MAX / 2)
        return err_set(e, ERR_LIMIT, "scene '%s': %llu triangles is more than this tool handles",
                       s->name, (unsigned long long)want);
    if (want <= s->cap_tris)
        return ERR_OK;
    uint32_t cap = s->cap_tris ? s->cap_tris : 1024;
    while (cap < want)
        cap *= 2;
    struct scene_tri *t =
        aligned_realloc(s->tris, s->ntris * sizeof *t, (size_t)cap * sizeof *t, 16);
    if (!t)
        return err_set(e, ERR_NOMEM, "scene '%s': out of memory for %u triangles", s->name, cap);
    s->tris = t;
    struct scene_shading *sh =
        aligned_realloc(s->shading, s->ntris * sizeof *sh, (size_t)cap * sizeof *sh, 16);
    if (!sh)
        return err_set(e, ERR_NOMEM, "scene '%s': out of memory for %u triangles", s->name, cap);
    s->shading = sh;
    s->cap_tris = cap;
    return ERR_OK;
}

int32_t scene_add_material(struct scene *s, const struct material *m, struct err *e)
{
    if (s->nmaterials == s->cap_materials) {
        uint32_t cap = s->cap_materials ? 2 * s->cap_materials : 16;
        struct material *p = aligned_realloc(s->materials, s->nmaterials * sizeof *p,
                                             cap * sizeof *p, CACHED_ALIGN);
        if (!p) {
            err_set(e, ERR_NOMEM, "scene '%s': out of memory for materials", s->name);
            return -1;
        }
        s->materials = p;
        s->cap_materials = cap;
    }
    s->materials[s->nmaterials] = *m;
    return (int32_t)s->nmaterials++;
}

static int32_t add_texture(struct scene *s, const struct texture *t, uint8_t *block, struct err *e)
{
    if (s->ntextures == s->cap_textures) {
        uint32_t cap = s->cap_textures ? 2 * s->cap_textures : 8;
        struct texture *p =
            aligned_realloc(s->textures, s->ntextures * sizeof *p, cap * sizeof *p, CACHED_ALIGN);
        uint8_t **blocks = realloc(s->texel_blocks, cap * sizeof *blocks);
        if (p)
            s->textures = p;
        if (blocks)
            s->texel_blocks = blocks;
        if (!p || !blocks) {
            free(block);
            err_set(e, ERR_NOMEM, "scene '%s': out of memory for textures", s->name);
            return -1;
        }
        s->cap_textures = cap;
    }
    s->textures[s->ntextures] = *t;
    s->texel_blocks[s->ntextures] = block;
    return (int32_t)s->ntextures++;
}

int32_t scene_add_texture_image(struct scene *s, uint32_t width, uint32_t height,
                                const uint8_t *rgba, struct err *e)
{
    if (width == 0 || height == 0 || (uint64_t)width * height > SCENE_MAX_TEXELS) {
        err_set(e, ERR_INPUT,
                "scene '%s': texture of %ux%u texels is empty or more than %llu texels",
                s->name, width, height, (unsigned long long)SCENE_MAX_TEXELS);
        return -1;
    }
    size_t bytes = (size_t)width * height * 4;
    uint8_t *block = aligned_realloc(NULL, 0, bytes, CACHED_ALIGN);
    if (!block) {
        err_set(e, ERR_NOMEM, "scene '%s': out of memory for a %ux%u texture", s->name, width,
                height);
        return -1;
    }
    memcpy(block, rgba, bytes);
    struct texture t = {.kind = TEXTURE_IMAGE, .width = width, .height = height,
                        .texels = ea_from_ptr(block)};
    return add_texture(s, &t, block, e);
}

int32_t scene_add_texture_checker(struct scene *s, float scale, const float a[3],
                                  const float b[3], struct err *e)
{
    struct texture t = {.kind = TEXTURE_CHECKER, .scale = scale};
    memcpy(t.color_a, a, sizeof t.color_a);
    memcpy(t.color_b, b, sizeof t.color_b);
    return add_texture(s, &t, NULL, e);
}

enum err_status scene_add_triangle(struct scene *s, const float v[3][3], const float n[3][3],
                                   const float uv[3][2], uint32_t material, struct err *e)
{
    if (s->ntris == s->cap_tris && scene_reserve(s, 1, e) != ERR_OK)
        return e ? e->status : ERR_NOMEM;
    uint32_t i = s->ntris++;
    memcpy(s->tris[i].v, v, sizeof s->tris[i].v);
    struct scene_shading *sh = &s->shading[i];
    memset(sh, 0, sizeof *sh);
    if (n)
        memcpy(sh->n, n, sizeof sh->n);
    if (uv)
        memcpy(sh->uv, uv, sizeof sh->uv);
    sh->material = material; /* zero normals (none given) become the face's in scene_finalize */
    return ERR_OK;
}

enum err_status scene_add_light(struct scene *s, const float pos[3], const float color[3],
                                int casts_shadows, struct err *e)
{
    if (s->nlights == SCENE_MAX_LIGHTS)
        return err_set(e, ERR_LIMIT, "scene '%s': more than %d lights", s->name,
                       SCENE_MAX_LIGHTS);
    struct light *l = &s->lights[s->nlights++];
    memset(l, 0, sizeof *l);
    memcpy(l->pos, pos, sizeof l->pos);
    memcpy(l->color, color, sizeof l->color);
    l->casts_shadows = casts_shadows != 0;
    return ERR_OK;
}

static int finite3(const float *p) { return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]); }

/* Finite and not negative, each of n values. */
static int colour_ok(const float *c, int n)
{
    for (int k = 0; k < n; k++)
        if (!(isfinite(c[k]) && c[k] >= 0.0f))
            return 0;
    return 1;
}

bool scene_camera_valid(const struct camera *c)
{
    if (!finite3(c->eye) || !finite3(c->target) || !finite3(c->up) ||
        !(c->fov_y_deg > 0.0f && c->fov_y_deg < 180.0f))
        return false;
    vec3 d = v3_sub(v3_load(c->target), v3_load(c->eye)), up = v3_load(c->up);
    float dl = v3_len(d), ul = v3_len(up);
    return dl > 0.0f && ul > 0.0f && isfinite(dl) && isfinite(ul) &&
           v3_len(v3_cross(d, up)) > 1e-6f * dl * ul;
}

/* Whether material m holds only numbers shading can use: finite, colours
 * not negative, reflect and transmit in [0, 1], and a positive index of
 * refraction where it refracts. */
static int material_ok(const struct material *m)
{
    return colour_ok(m->ambient, 3) && colour_ok(m->diffuse, 3) && colour_ok(m->specular, 3) &&
           colour_ok(&m->shininess, 1) && colour_ok(&m->reflect, 1) && m->reflect <= 1.0f &&
           colour_ok(&m->transmit, 1) && m->transmit <= 1.0f && isfinite(m->ior) &&
           (m->transmit == 0.0f || m->ior > 0.0f);
}

/* Whether texture t can be sampled: an image of at most SCENE_MAX_TEXELS,
 * or a checker whose scale and colours are finite. */
static int texture_ok(const struct texture *t)
{
    if (t->kind == TEXTURE_IMAGE)
        return t->width && t->height && (uint64_t)t->width * t->height <= SCENE_MAX_TEXELS;
    return t->kind == TEXTURE_CHECKER && isfinite(t->scale) &&
           fabsf(t->scale) <= SCENE_MAX_CHECKER_SCALE && colour_ok(t->color_a, 3) &&
           colour_ok(t->color_b, 3);
}

enum err_status scene_finalize(struct scene *s, struct err *e)
{
    vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
    unsigned effects = 0;
    for (uint32_t i = 0; i < s->ntris; i++) {
        const struct scene_tri *t = &s->tris[i];
        for (int k = 0; k < 3; k++) {
            if (!finite3(t->v[k]))
                return err_set(e, ERR_INPUT,
                               "scene '%s': triangle %u vertex %d has a non-finite coordinate "
                               "(%g, %g, %g)",
                               s->name, i, k, (double)t->v[k][0], (double)t->v[k][1],
                               (double)t->v[k][2]);
            lo = v3_min(lo, v3_load(t->v[k]));
            hi = v3_max(hi, v3_load(t->v[k]));
        }
        struct scene_shading *sh = &s->shading[i];
        if (sh->material >= s->nmaterials)
            return err_set(e, ERR_INPUT, "scene '%s': triangle %u uses material %u of %u",
                           s->name, i, sh->material, s->nmaterials);
        vec3 a = v3_load(t->v[0]), b = v3_load(t->v[1]), c = v3_load(t->v[2]);
        vec3 ng = v3_norm(v3_cross(v3_sub(b, a), v3_sub(c, a)));
        v3_store(sh->ng, ng);
        for (int k = 0; k < 3; k++) {
            vec3 n = v3_load(sh->n[k]);
            /* A missing, zero or non-finite vertex normal falls back to the face's. */
            if (!v3_finite(n) || v3_dot(n, n) == 0.0f)
                n = ng;
            v3_store(sh->n[k], v3_norm(n));
            if (!isfinite(sh->uv[k][0]) || !isfinite(sh->uv[k][1]))
                sh->uv[k][0] = sh->uv[k][1] = 0.0f;
        }
    }
    /* Effects come from the materials triangles actually use. */
    uint8_t *used = calloc(s->nmaterials ? s->nmaterials : 1, 1);
    if (!used)
        return err_set(e, ERR_NOMEM, "scene '%s': out of memory", s->name);
    for (uint32_t i = 0; i < s->ntris; i++)
        used[s->shading[i].material] = 1;
    for (uint32_t m = 0; m < s->nmaterials; m++) {
        const struct material *mt = &s->materials[m];
        if (mt->texture >= (int32_t)s->ntextures || mt->texture < -1) {
            free(used);
            return err_set(e, ERR_INPUT, "scene '%s': material %u uses texture %d of %u",
                           s->name, m, mt->texture, s->ntextures);
        }
        if (!material_ok(mt)) {
            free(used);
            return err_set(e, ERR_INPUT,
                           "scene '%s': material %u holds a number shading cannot use (NaN, "
                           "infinite or negative, reflect or transmit outside 0..1, or a "
                           "transparent one's index of refraction not positive)",
                           s->name, m);
        }
        if (!used[m])
            continue;
        if (mt->reflect > 0.0f || mt->transmit > 0.0f)
            effects |= EFFECT_REFLECTION;
        if (mt->transmit > 0.0f)
            effects |= EFFECT_REFRACTION;
        if (mt->texture >= 0)
            effects |= EFFECT_TEXTURE;
    }
    free(used);
    for (uint32_t l = 0; l < s->nlights; l++) {
        if (!finite3(s->lights[l].pos) || !finite3(s->lights[l].color))
            return err_set(e, ERR_INPUT, "scene '%s': light %u has a non-finite value", s->name,
                           l);
        if (s->lights[l].casts_shadows)
            effects |= EFFECT_SHADOWS;
    }
    for (uint32_t t = 0; t < s->ntextures; t++)
        if (!texture_ok(&s->textures[t]))
            return err_set(e, ERR_INPUT, "scene '%s': texture %u cannot be sampled (kind %u)",
                           s->name, t, s->textures[t].kind);
    if (!colour_ok(s->ambient, 3) || !colour_ok(s->background, 3))
        return err_set(e, ERR_INPUT,
                       "scene '%s': its ambient light or background is NaN, infinite or negative",
                       s->name);
    if (!scene_camera_valid(&s->camera))
        return err_set(e, ERR_INPUT,
                       "scene '%s': its camera is not finite or degenerate (eye (%g, %g, %g), "
                       "target (%g, %g, %g), up (%g, %g, %g), field of view %g degrees)",
                       s->name, (double)s->camera.eye[0], (double)s->camera.eye[1],
                       (double)s->camera.eye[2], (double)s->camera.target[0],
                       (double)s->camera.target[1], (double)s->camera.target[2],
                       (double)s->camera.up[0], (double)s->camera.up[1],
                       (double)s->camera.up[2], (double)s->camera.fov_y_deg);
    if (s->ntris == 0)
        lo = hi = v3(0, 0, 0);
    v3_store(s->bounds_lo, lo);
    v3_store(s->bounds_hi, hi);
    s->effects = effects;
    return ERR_OK;
}

/* The scene's bounding sphere, in double: the extent of finite float
 * coordinates (+-3e38) can overflow a float. */
static double bounds_radius(const struct scene *s, double centre[3])
{
    double r2 = 0.0;
    for (int a = 0; a < 3; a++) {
        double lo = (double)s->bounds_lo[a], hi = (double)s->bounds_hi[a];
        centre[a] = 0.5 * (lo + hi);
        r2 += 0.25 * (hi - lo) * (hi - lo);
    }
    return sqrt(r2);
}

static int finite_float3(const double p[3])
{
    for (int a = 0; a < 3; a++)
        if (!(fabs(p[a]) <= (double)FLT_MAX))
            return 0;
    return 1;
}

enum err_status scene_default_camera(struct scene *s, struct err *e)
{
    double centre[3];
    double radius = bounds_radius(s, centre);
    if (!(radius > 0.0))
        radius = 1.0;
    const double fov = 45.0;
    /* Far enough that the bounding sphere fills the vertical field of view. */
    double dist = radius / sin(0.5 * fov * M_PI / 180.0);
    double eye[3] = {centre[0], centre[1], centre[2] + dist};
    if (!finite_float3(eye))
        return err_set(e, ERR_INPUT,
                       "scene '%s' spans %.4g: a camera that sees all of it would stand at "
                       "z = %.4g, beyond float range; give the scene a camera or rescale it",
                       s->name, 2.0 * radius, eye[2]);
    s->camera = (struct camera){{(float)eye[0], (float)eye[1], (float)eye[2]},
                                {(float)centre[0], (float)centre[1], (float)centre[2]},
                                {0, 1, 0},
                                (float)fov};
    return ERR_OK;
}

enum err_status scene_default_light(struct scene *s, struct err *e)
{
    double centre[3];
    double size = 2.0 * bounds_radius(s, centre);
    if (!(size > 0.0))
        size = 1.0;
    const float *eye = s->camera.eye;
    double pos[3] = {(double)eye[0] + 0.3 * size, (double)eye[1] + 0.6 * size, (double)eye[2]};
    if (!finite_float3(pos))
        return err_set(e, ERR_INPUT,
                       "scene '%s' spans %.4g: a light above its camera would stand beyond "
                       "float range; give the scene a light or rescale it",
                       s->name, size);
    const float p[3] = {(float)pos[0], (float)pos[1], (float)pos[2]};
    const float color[3] = {0.9f, 0.9f, 0.9f};
    return scene_add_light(s, p, color, 0, e);
}

float scene_extent(const struct scene *s)
{
    return v3_len(v3_sub(v3_load(s->bounds_hi), v3_load(s->bounds_lo)));
}

uint64_t scene_bytes(const struct scene *s)
{
    uint64_t b = sizeof *s + (uint64_t)s->ntris * (sizeof *s->tris + sizeof *s->shading) +
                 (uint64_t)s->nmaterials * sizeof *s->materials +
                 (uint64_t)s->ntextures * sizeof *s->textures;
    for (uint32_t t = 0; t < s->ntextures; t++)
        if (s->textures[t].kind == TEXTURE_IMAGE)
            b += (uint64_t)s->textures[t].width * s->textures[t].height * 4;
    return b;
}

/* FNV-1a, 64 bit. */
static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const uint8_t *p = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

uint64_t scene_hash(const struct scene *s)
{
    uint64_t h = 1469598103934665603ull;
    h = fnv(h, &s->ntris, sizeof s->ntris);
    h = fnv(h, s->tris, (size_t)s->ntris * sizeof *s->tris);
    h = fnv(h, s->shading, (size_t)s->ntris * sizeof *s->shading);
    h = fnv(h, s->materials, (size_t)s->nmaterials * sizeof *s->materials);
    for (uint32_t t = 0; t < s->ntextures; t++) {
        struct texture tx = s->textures[t];
        tx.texels = 0; /* an address, not content */
        h = fnv(h, &tx, sizeof tx);
        if (tx.kind == TEXTURE_IMAGE)
            h = fnv(h, ea_host_ptr(s->textures[t].texels), (size_t)tx.width * tx.height * 4);
    }
    h = fnv(h, s->lights, s->nlights * sizeof s->lights[0]);
    h = fnv(h, s->ambient, sizeof s->ambient);
    h = fnv(h, s->background, sizeof s->background);
    h = fnv(h, &s->camera, sizeof s->camera);
    return h;
}

void scene_effects_text(unsigned bits, char *out, unsigned size)
{
    static const char *const names[] = {"reflection", "refraction", "texture", "shadows"};
    out[0] = '\0';
    unsigned used = 0;
    for (unsigned i = 0; i < 4; i++)
        if (bits & (1u << i))
            used += (unsigned)snprintf(out + used, used < size ? size - used : 0, "%s%s",
                                       used ? "," : "", names[i]);
    if (!used)
        snprintf(out, size, "none");
}

void scene_free(struct scene *s)
{
    if (!s)
        return;
    for (uint32_t t = 0; t < s->ntextures; t++)
        free(s->texel_blocks[t]);
    free(s->texel_blocks);
    free(s->tris);
    free(s->shading);
    free(s->materials);
    free(s->textures);
    free(s);
}

static enum err_status parse_u32(const char *key, const char *val, uint32_t lo, uint32_t hi,
                                 uint32_t *out, struct err *e)
{
    char *end = NULL;
    unsigned long long v = strtoull(val, &end, 10);
    if (!*val || *end || val[0] == '-' || v < lo || v > hi)
        return err_set(e, ERR_USAGE, "scene parameter %s=%s: expected an integer in %u..%u", key,
                       val, lo, hi);
    *out = (uint32_t)v;
    return ERR_OK;
}

enum err_status scene_parse_params(const char *text, struct scene_params *p, struct err *e)
{
    *p = (struct scene_params){.tris = 0, .shadows = -1};
    if (!text || !*text)
        return ERR_OK;
    char buf[256];
    if (strlen(text) >= sizeof buf)
        return err_set(e, ERR_USAGE, "scene parameters too long: '%s'", text);
    strcpy(buf, text);
    for (char *save = NULL, *item = strtok_r(buf, ",", &save); item;
         item = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(item, '=');
        if (!eq)
            return err_set(e, ERR_USAGE, "scene parameter '%s': expected key=value", item);
        *eq = '\0';
        const char *val = eq + 1;
        uint32_t v = 0;
        if (strcmp(item, "tris") == 0) {
            if (parse_u32(item, val, 100, 50000000, &p->tris, e) != ERR_OK)
                return e->status;
        } else if (strcmp(item, "shadows") == 0) {
            if (parse_u32(item, val, 0, 1, &v, e) != ERR_OK)
                return e->status;
            p->shadows = (int)v;
        } else {
            return err_set(e, ERR_USAGE, "unknown scene parameter '%s' (known: tris, shadows)",
                           item);
        }
    }
    return ERR_OK;
}

enum err_status scene_load(const char *spec, const struct scene_load_desc *desc,
                           struct scene **out, struct err *e)
{
    *out = NULL;
    struct stat st;
    /* An existing file is a mesh; "name:params" otherwise. */
    if (stat(spec, &st) == 0) {
        struct scene_params p = {.tris = 0, .shadows = -1};
        return scene_load_mesh(spec, &p, desc, out, e);
    }
    /* "FILE:params": a mesh with the parameters that make sense for one. */
    const char *last = strrchr(spec, ':');
    if (last && (size_t)(last - spec) < PATH_MAX) {
        char path[PATH_MAX];
        snprintf(path, sizeof path, "%.*s", (int)(last - spec), spec);
        if (stat(path, &st) == 0) {
            struct scene_params p;
            if (scene_parse_params(last + 1, &p, e) != ERR_OK)
                return e->status;
            if (p.tris)
                return err_set(e, ERR_USAGE,
                               "scene parameter tris=%u: a mesh file has the triangles it has "
                               "(tris applies to the built-in scenes)",
                               p.tris);
            return scene_load_mesh(path, &p, desc, out, e);
        }
    }
    char name[64];
    const char *colon = strchr(spec, ':');
    size_t len = colon ? (size_t)(colon - spec) : strlen(spec);
    unsigned n;
    const struct scene_builtin *b = scene_builtins(&n);
    for (unsigned i = 0; i < n; i++) {
        if (len != strlen(b[i].name) || strncmp(spec, b[i].name, len) != 0)
            continue;
        struct scene_params p;
        if (scene_parse_params(colon ? colon + 1 : NULL, &p, e) != ERR_OK)
            return e->status;
        enum err_status st2 = b[i].make(&p, out, e);
        if (st2 == ERR_OK)
            st2 = scene_finalize(*out, e);
        if (st2 != ERR_OK) {
            scene_free(*out);
            *out = NULL;
        }
        return st2;
    }
    snprintf(name, sizeof name, "%.*s", (int)(len < 60 ? len : 60), spec);
    if (strchr(spec, '.') || strchr(spec, '/'))
        return err_set(e, ERR_INPUT, "scene file '%s' does not exist or cannot be read", spec);
    return err_set(e, ERR_USAGE,
                   "unknown scene '%s' (built-in: spherebox, eye, forest; or a mesh file)", name);
}
