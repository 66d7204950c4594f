/* Tests of the procedural scenes (spherebox, eye, forest) and of the
 * generators they share (scenes/procgen.c).
 *
 * Besides the contract every built-in scene keeps (deterministic bytes,
 * triangle counts within 10 % of the target, valid geometry, normals and
 * materials, declared effects, parameter errors), each scene is checked for
 * the character it stands in for in the paper: spherebox is a closed room
 * (every ray from the camera hits something), the eye has transparent
 * layers on its optical axis, the forest has a very uneven triangle
 * density. Geometric checks cast rays by brute force, so they do not depend
 * on any tracer. */
#include <criterion/criterion.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenes/procgen.h"
#include "scenes/scene.h"
#include "scenes/vec3.h"

static const char *const SCENES[] = {"spherebox", "eye", "forest"};
#define NSCENES 3

static struct scene *load(const char *spec)
{
    struct err e = {0};
    struct scene *s = NULL;
    enum err_status st = scene_load(spec, NULL, &s, &e);
    cr_assert_eq(st, ERR_OK, "scene_load(\"%s\"): %s", spec, e.msg);
    cr_assert_not_null(s);
    return s;
}

static uint32_t default_tris(const char *name)
{
    unsigned n;
    const struct scene_builtin *b = scene_builtins(&n);
    for (unsigned i = 0; i < n; i++)
        if (strcmp(b[i].name, name) == 0)
            return b[i].default_tris;
    cr_assert_fail("no built-in scene '%s'", name);
    return 0;
}

/* ---- determinism ------------------------------------------------------- */

Test(scene, same_params_same_bytes)
{
    for (int i = 0; i < NSCENES; i++) {
        struct scene *a = load(SCENES[i]), *b = load(SCENES[i]);
        cr_expect_eq(a->ntris, b->ntris, "%s", SCENES[i]);
        cr_expect_eq(scene_hash(a), scene_hash(b), "%s: two builds differ", SCENES[i]);
        scene_free(a);
        scene_free(b);
    }
}

Test(scene, different_params_different_bytes)
{
    for (int i = 0; i < NSCENES; i++) {
        char spec[64];
        struct scene *a = load(SCENES[i]);
        snprintf(spec, sizeof spec, "%s:tris=20000", SCENES[i]);
        struct scene *b = load(spec);
        snprintf(spec, sizeof spec, "%s:shadows=1", SCENES[i]);
        struct scene *c = load(spec);
        cr_expect_neq(scene_hash(a), scene_hash(b), "%s: tris=20000 changes nothing", SCENES[i]);
        cr_expect_neq(scene_hash(a), scene_hash(c), "%s: shadows=1 changes nothing", SCENES[i]);
        scene_free(a);
        scene_free(b);
        scene_free(c);
    }
}

/* ---- sizes ------------------------------------------------------------- */

Test(scene, counts_within_ten_percent)
{
    const uint32_t targets[] = {0, 20000, 200000};
    for (int i = 0; i < NSCENES; i++)
        for (int k = 0; k < 3; k++) {
            char spec[64];
            uint32_t want = targets[k] ? targets[k] : default_tris(SCENES[i]);
            if (targets[k])
                snprintf(spec, sizeof spec, "%s:tris=%u", SCENES[i], targets[k]);
            else
                snprintf(spec, sizeof spec, "%s", SCENES[i]);
            struct scene *s = load(spec);
            double dev = fabs((double)s->ntris - want) / want;
            cr_expect(dev <= 0.10, "%s: %u triangles for a target of %u (%.1f %% off)", spec,
                      s->ntris, want, 100.0 * dev);
            scene_free(s);
        }
}

Test(scene, paper_sizes_at_default)
{
    /* the paper: spherebox and eye about 50 000, FairyForest about 170 000 */
    const uint32_t paper[NSCENES] = {50000, 50000, 170000};
    for (int i = 0; i < NSCENES; i++)
        cr_expect_eq(default_tris(SCENES[i]), paper[i], "%s", SCENES[i]);
}

/* ---- geometry and materials -------------------------------------------- */

static float len3(const float *v) { return sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

Test(scene, vertices_finite_and_inside_bounds)
{
    for (int i = 0; i < NSCENES; i++) {
        struct scene *s = load(SCENES[i]);
        cr_assert_gt(s->ntris, 0);
        uint32_t bad = 0;
        for (uint32_t t = 0; t < s->ntris; t++)
            for (int k = 0; k < 3; k++)
                for (int a = 0; a < 3; a++) {
                    float x = s->tris[t].v[k][a];
                    if (!isfinite(x) || x < s->bounds_lo[a] || x > s->bounds_hi[a])
                        bad++;
                }
        cr_expect_eq(bad, 0, "%s: %u coordinates non-finite or outside the bounds", SCENES[i],
                     bad);
        for (int a = 0; a < 3; a++)
            cr_expect_lt(s->bounds_lo[a], s->bounds_hi[a], "%s: flat bounds on axis %d",
                         SCENES[i], a);
        scene_free(s);
    }
}

Test(scene, normals_unit_and_no_degenerate_triangles)
{
    for (int i = 0; i < NSCENES; i++) {
        struct scene *s = load(SCENES[i]);
        uint32_t bad_n = 0, degenerate = 0, flipped = 0;
        for (uint32_t t = 0; t < s->ntris; t++) {
            const struct scene_shading *sh = &s->shading[t];
            vec3 a = v3_load(s->tris[t].v[0]), b = v3_load(s->tris[t].v[1]);
            vec3 c = v3_load(s->tris[t].v[2]);
            double area2 = v3_len(v3_cross(v3_sub(b, a), v3_sub(c, a)));
            if (!(area2 > 0.0) || v3_len(v3_sub(a, b)) == 0.0f || v3_len(v3_sub(b, c)) == 0.0f ||
                v3_len(v3_sub(c, a)) == 0.0f)
                degenerate++;
            if (fabsf(len3(sh->ng) - 1.0f) > 1e-4f)
                bad_n++;
            float agree = 0.0f;
            for (int k = 0; k < 3; k++) {
                if (fabsf(len3(sh->n[k]) - 1.0f) > 1e-4f)
                    bad_n++;
                agree += v3_dot(v3_load(sh->n[k]), v3_load(sh->ng));
            }
            /* the generators wind every triangle to agree with its normals */
            if (agree < 0.0f)
                flipped++;
        }
        cr_expect_eq(degenerate, 0, "%s: %u degenerate triangles", SCENES[i], degenerate);
        cr_expect_eq(bad_n, 0, "%s: %u normals not of unit length", SCENES[i], bad_n);
        cr_expect_eq(flipped, 0, "%s: %u triangles wound against their normals", SCENES[i],
                     flipped);
        scene_free(s);
    }
}

static int in01(float x) { return x >= 0.0f && x <= 1.0f; }

Test(scene, materials_textures_lights_valid)
{
    for (int i = 0; i < NSCENES; i++) {
        struct scene *s = load(SCENES[i]);
        cr_expect_gt(s->nmaterials, 0);
        for (uint32_t m = 0; m < s->nmaterials; m++) {
            const struct material *mt = &s->materials[m];
            cr_expect(in01(mt->reflect) && in01(mt->transmit),
                      "%s: material %u: reflect %g transmit %g", SCENES[i], m,
                      (double)mt->reflect, (double)mt->transmit);
            cr_expect(mt->ior >= 1.0f && mt->ior < 3.0f, "%s: material %u: ior %g", SCENES[i], m,
                      (double)mt->ior);
            cr_expect(mt->shininess >= 0.0f && isfinite(mt->shininess));
            cr_expect(mt->texture >= -1 && mt->texture < (int32_t)s->ntextures);
            for (int k = 0; k < 3; k++) {
                cr_expect(in01(mt->diffuse[k]) && in01(mt->ambient[k]),
                          "%s: material %u: colour out of 0..1", SCENES[i], m);
                cr_expect(mt->specular[k] >= 0.0f && isfinite(mt->specular[k]));
            }
        }
        for (uint32_t t = 0; t < s->ntextures; t++) {
            const struct texture *tx = &s->textures[t];
            if (tx->kind == TEXTURE_IMAGE)
                cr_expect(tx->width > 0 && tx->height > 0 && tx->texels != 0);
            else
                cr_expect(tx->kind == TEXTURE_CHECKER && tx->scale > 0.0f);
        }
        cr_expect_gt(s->nlights, 0, "%s: no light", SCENES[i]);
        for (uint32_t l = 0; l < s->nlights; l++) {
            float sum = 0.0f;
            for (int k = 0; k < 3; k++)
                sum += s->lights[l].color[k];
            /* no fall-off: intensities near 1 keep the images exposed */
            cr_expect(sum > 0.0f && sum < 3.0f, "%s: light %u intensity %g", SCENES[i], l,
                      (double)sum);
        }
        for (int k = 0; k < 3; k++)
            cr_expect(in01(s->ambient[k]) && in01(s->background[k]));
        cr_expect(s->camera.fov_y_deg > 10.0f && s->camera.fov_y_deg < 120.0f);
        scene_free(s);
    }
}

/* ---- effects ----------------------------------------------------------- */

Test(scene, declared_effects)
{
    struct scene *s = load("spherebox");
    cr_expect(s->effects & EFFECT_REFLECTION, "spherebox: mirror spheres reflect");
    cr_expect(s->effects & EFFECT_TEXTURE, "spherebox: walls are textured");
    cr_expect(!(s->effects & EFFECT_REFRACTION), "spherebox: nothing is transparent");
    cr_expect(!(s->effects & EFFECT_SHADOWS), "spherebox: no shadows by default");
    scene_free(s);

    s = load("eye");
    cr_expect(s->effects & EFFECT_REFRACTION, "eye: transparent layers");
    cr_expect(s->effects & EFFECT_REFLECTION, "eye: Fresnel reflection");
    cr_expect(s->effects & EFFECT_TEXTURE, "eye: textured iris");
    cr_expect(!(s->effects & EFFECT_SHADOWS));
    scene_free(s);

    s = load("forest");
    cr_expect(s->effects & EFFECT_TEXTURE, "forest: textured");
    cr_expect(!(s->effects & EFFECT_REFRACTION), "forest: nothing is transparent");
    cr_expect(!(s->effects & EFFECT_SHADOWS));
    scene_free(s);
}

Test(scene, shadows_param_turns_shadows_on_and_off)
{
    for (int i = 0; i < NSCENES; i++) {
        char spec[64];
        snprintf(spec, sizeof spec, "%s:shadows=1", SCENES[i]);
        struct scene *on = load(spec);
        snprintf(spec, sizeof spec, "%s:shadows=0", SCENES[i]);
        struct scene *off = load(spec);
        cr_expect(on->effects & EFFECT_SHADOWS, "%s:shadows=1 casts no shadows", SCENES[i]);
        cr_expect(!(off->effects & EFFECT_SHADOWS), "%s:shadows=0 casts shadows", SCENES[i]);
        for (uint32_t l = 0; l < on->nlights; l++)
            cr_expect(on->lights[l].casts_shadows, "%s: light %u", SCENES[i], l);
        /* only the lights change */
        cr_expect_eq(on->ntris, off->ntris);
        scene_free(on);
        scene_free(off);
    }
}

/* ---- parameters -------------------------------------------------------- */

Test(scene, load_with_params)
{
    struct scene *s = load("spherebox:tris=20000");
    cr_expect_str_eq(s->name, "spherebox");
    cr_expect(fabs((double)s->ntris - 20000.0) <= 2000.0, "%u triangles", s->ntris);
    scene_free(s);
    s = load("eye:tris=30000,shadows=1");
    cr_expect(fabs((double)s->ntris - 30000.0) <= 3000.0, "%u triangles", s->ntris);
    cr_expect(s->effects & EFFECT_SHADOWS);
    scene_free(s);
}

static void expect_usage(const char *spec, const char *needle)
{
    struct err e = {0};
    struct scene *s = (struct scene *)&e; /* must be reset to NULL */
    enum err_status st = scene_load(spec, NULL, &s, &e);
    cr_expect_eq(st, ERR_USAGE, "%s: status %d (%s)", spec, st, e.msg);
    cr_expect_null(s, "%s: a scene came back with an error", spec);
    cr_expect(strstr(e.msg, needle) != NULL, "%s: message '%s' does not name '%s'", spec, e.msg,
              needle);
}

Test(scene, bad_params_rejected)
{
    expect_usage("spherebox:colour=3", "colour");
    expect_usage("eye:tris=many", "tris");
    expect_usage("forest:tris=0", "tris");
    expect_usage("spherebox:tris=-5", "tris");
    expect_usage("eye:shadows=2", "shadows");
    expect_usage("forest:tris", "tris");
    /* below what the scene can be built with and stay within 10 % */
    expect_usage("spherebox:tris=100", "tris");
    expect_usage("eye:tris=100", "tris");
    expect_usage("forest:tris=1000", "tris");
}

Test(scene, unknown_scene_rejected)
{
    expect_usage("spherebux", "spherebux");
    expect_usage("nosuchscene:tris=20000", "nosuchscene");
}

/* ---- each scene's character -------------------------------------------- */

/* Möller-Trumbore; the distance of the hit or -1. */
static float ray_tri(vec3 o, vec3 d, const struct scene_tri *t)
{
    vec3 a = v3_load(t->v[0]), e1 = v3_sub(v3_load(t->v[1]), a), e2 = v3_sub(v3_load(t->v[2]), a);
    vec3 p = v3_cross(d, e2);
    float det = v3_dot(e1, p);
    if (fabsf(det) < 1e-12f)
        return -1.0f;
    float inv = 1.0f / det;
    vec3 s = v3_sub(o, a);
    float u = v3_dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f)
        return -1.0f;
    vec3 q = v3_cross(s, e1);
    float v = v3_dot(d, q) * inv;
    if (v < 0.0f || u + v > 1.0f)
        return -1.0f;
    float t_hit = v3_dot(e2, q) * inv;
    return t_hit > 1e-6f ? t_hit : -1.0f;
}

struct hitrec {
    float t;
    uint32_t prim;
};

static int cmp_hit(const void *a, const void *b)
{
    float x = ((const struct hitrec *)a)->t, y = ((const struct hitrec *)b)->t;
    return (x > y) - (x < y);
}

/* Every hit along a ray, nearest first; returns their number. */
static unsigned all_hits(const struct scene *s, vec3 o, vec3 d, struct hitrec *out, unsigned cap)
{
    unsigned n = 0;
    for (uint32_t i = 0; i < s->ntris && n < cap; i++) {
        float t = ray_tri(o, d, &s->tris[i]);
        if (t > 0.0f)
            out[n++] = (struct hitrec){t, i};
    }
    qsort(out, n, sizeof *out, cmp_hit);
    return n;
}

Test(scene, spherebox_is_a_closed_room_with_the_camera_inside)
{
    struct scene *s = load("spherebox:tris=20000");
    vec3 eye = v3_load(s->camera.eye);
    for (int a = 0; a < 3; a++)
        cr_assert(v3_get(eye, a) > s->bounds_lo[a] && v3_get(eye, a) < s->bounds_hi[a]);
    /* rays in every direction hit something: nothing leaves the room, so
     * every reflected ray finds another surface */
    struct procgen_rng rng = procgen_rng_make(42);
    struct hitrec h[64];
    for (int i = 0; i < 64; i++) {
        vec3 d = procgen_rng_unit(&rng);
        unsigned n = all_hits(s, eye, d, h, 64);
        cr_expect_gt(n, 0, "a ray from the camera leaves the room");
        /* the camera is not inside a sphere: the first hit is not a back face */
        if (n)
            cr_expect_lt(v3_dot(d, v3_load(s->shading[h[0].prim].ng)), 0.0f);
    }
    /* the mirrors fill a good part of the view: camera rays on an 8x8 grid
     * over the image (the camera model of tracers/shade.c, aspect 1.25) */
    vec3 fwd = v3_norm(v3_sub(v3_load(s->camera.target), eye));
    vec3 right = v3_norm(v3_cross(fwd, v3_load(s->camera.up))), up = v3_cross(right, fwd);
    float hh = tanf(0.5f * s->camera.fov_y_deg * (float)M_PI / 180.0f), hw = 1.25f * hh;
    unsigned mirrors = 0;
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            float sx = hw * ((float)x + 0.5f - 4.0f) / 4.0f;
            float sy = hh * (4.0f - (float)y - 0.5f) / 4.0f;
            vec3 d = v3_norm(v3_add(fwd, v3_add(v3_scale(right, sx), v3_scale(up, sy))));
            unsigned n = all_hits(s, eye, d, h, 64);
            cr_assert_gt(n, 0);
            if (s->materials[s->shading[h[0].prim].material].reflect > 0.5f)
                mirrors++;
        }
    cr_expect_gt(mirrors, 24, "only %u of 64 camera rays see a mirror", mirrors);
    scene_free(s);
}

Test(scene, eye_has_transparent_layers_on_its_axis)
{
    struct scene *s = load("eye:tris=20000");
    /* through the pupil along the optical axis (off the exact axis, where
     * the fans of the poles meet in one vertex) */
    vec3 o = v3(0.3f, 0.2f, -100.0f), d = v3(0, 0, 1);
    struct hitrec h[64];
    unsigned n = all_hits(s, o, d, h, 64);
    unsigned layers = 0;
    int opaque = 0;
    for (unsigned i = 0; i < n && !opaque; i++) {
        const struct material *m = &s->materials[s->shading[h[i].prim].material];
        if (m->transmit > 0.0f) {
            layers++;
            cr_expect(m->ior > 1.3f && m->ior < 1.45f, "ior %g is not an eye's", (double)m->ior);
            cr_expect_geq(m->transmit, 0.9f);
        } else {
            opaque = 1;
        }
    }
    cr_expect_geq(layers, 4, "%u transparent surfaces before the first opaque one", layers);
    cr_expect_leq(layers, 6, "%u transparent layers multiply rays", layers);
    cr_expect(opaque, "the axis ends on nothing opaque (no retina)");
    /* the camera looks at the eye from the front */
    cr_expect_lt(s->camera.eye[2], s->bounds_lo[2]);
    scene_free(s);
}

/* Edges of the triangles of material m that break a closed, consistently
 * oriented surface: directed edges that appear twice or whose reverse is
 * missing (1 if the material has no triangles). */
struct edge {
    float a[3], b[3];
};

static int cmp_edge(const void *x, const void *y) { return memcmp(x, y, sizeof(struct edge)); }

static unsigned open_edges(const struct scene *s, uint32_t material)
{
    size_t n = 0;
    struct edge *ed = malloc((size_t)s->ntris * 3 * sizeof *ed);
    cr_assert_not_null(ed);
    for (uint32_t t = 0; t < s->ntris; t++) {
        if (s->shading[t].material != material)
            continue;
        for (int k = 0; k < 3; k++) {
            memcpy(ed[n].a, s->tris[t].v[k], 12);
            memcpy(ed[n].b, s->tris[t].v[(k + 1) % 3], 12);
            n++;
        }
    }
    qsort(ed, n, sizeof *ed, cmp_edge);
    unsigned bad = 0;
    for (size_t i = 0; i < n; i++) {
        /* each directed edge once, and its reverse present */
        struct edge r;
        memcpy(r.a, ed[i].b, 12);
        memcpy(r.b, ed[i].a, 12);
        if ((i + 1 < n && cmp_edge(&ed[i], &ed[i + 1]) == 0) ||
            !bsearch(&r, ed, n, sizeof *ed, cmp_edge))
            bad++;
    }
    free(ed);
    return n ? bad : 1;
}

Test(scene, eye_transparent_bodies_are_closed)
{
    struct scene *s = load("eye");
    unsigned transparent = 0;
    for (uint32_t m = 0; m < s->nmaterials; m++) {
        if (s->materials[m].transmit <= 0.0f || s->materials[m].ior < 1.35f)
            continue; /* the vitreous (1.336) is closed by the lens and the retina */
        transparent++;
        cr_expect_eq(open_edges(s, m), 0, "eye: material %u (ior %g) is not a closed body", m,
                     (double)s->materials[m].ior);
    }
    cr_expect_geq(transparent, 2, "cornea and lens");
    scene_free(s);
}

Test(scene, spherebox_spheres_are_closed)
{
    struct scene *s = load("spherebox:tris=20000");
    unsigned mirrors = 0;
    for (uint32_t m = 0; m < s->nmaterials; m++)
        if (s->materials[m].reflect >= 0.5f) {
            mirrors++;
            cr_expect_eq(open_edges(s, m), 0, "spherebox: mirror material %u has open edges", m);
        }
    cr_expect_geq(mirrors, 4);
    scene_free(s);
}

/* Triangles per cell of a g^3 grid over the bounds (by bounding box). */
struct density {
    double empty;      /* fraction of empty cells */
    double mean;       /* triangles per non-empty cell */
    uint32_t max;      /* triangles in the fullest cell */
};

static struct density grid_density(const struct scene *s, int g)
{
    uint32_t *cnt = calloc((size_t)g * g * g, sizeof *cnt);
    cr_assert_not_null(cnt);
    float cell[3];
    for (int a = 0; a < 3; a++)
        cell[a] = (s->bounds_hi[a] - s->bounds_lo[a]) / (float)g;
    for (uint32_t t = 0; t < s->ntris; t++) {
        int lo[3], hi[3];
        for (int a = 0; a < 3; a++) {
            float(*v)[3] = s->tris[t].v;
            float mn = fminf(v[0][a], fminf(v[1][a], v[2][a]));
            float mx = fmaxf(v[0][a], fmaxf(v[1][a], v[2][a]));
            lo[a] = (int)((mn - s->bounds_lo[a]) / cell[a]);
            hi[a] = (int)((mx - s->bounds_lo[a]) / cell[a]);
            lo[a] = lo[a] < 0 ? 0 : lo[a] >= g ? g - 1 : lo[a];
            hi[a] = hi[a] < 0 ? 0 : hi[a] >= g ? g - 1 : hi[a];
        }
        for (int z = lo[2]; z <= hi[2]; z++)
            for (int y = lo[1]; y <= hi[1]; y++)
                for (int x = lo[0]; x <= hi[0]; x++)
                    cnt[((size_t)z * g + y) * g + x]++;
    }
    struct density d = {0};
    uint64_t full = 0, sum = 0;
    for (size_t i = 0; i < (size_t)g * g * g; i++) {
        if (cnt[i]) {
            full++;
            sum += cnt[i];
        }
        if (cnt[i] > d.max)
            d.max = cnt[i];
    }
    d.empty = 1.0 - (double)full / ((double)g * g * g);
    d.mean = full ? (double)sum / (double)full : 0.0;
    free(cnt);
    return d;
}

Test(scene, forest_density_is_very_uneven)
{
    struct scene *f = load("forest");
    struct density df = grid_density(f, 64);
    cr_log_info("forest 64^3: %.1f %% of cells empty, %.1f triangles per non-empty cell, "
                "%u in the fullest", 100.0 * df.empty, df.mean, df.max);
    cr_expect_gt(df.empty, 0.85, "forest: only %.1f %% of cells empty", 100.0 * df.empty);
    cr_expect_gt(df.max, 5000u, "forest: fullest cell holds %u triangles", df.max);
    cr_expect_gt(df.max / df.mean, 500.0, "forest: max/mean %.0f", df.max / df.mean);
    /* spherebox, for contrast, spreads its triangles evenly over its cells */
    struct scene *sb = load("spherebox");
    struct density ds = grid_density(sb, 64);
    cr_expect_lt(ds.max / ds.mean, 50.0, "spherebox: max/mean %.0f", ds.max / ds.mean);
    cr_expect_gt(df.max / df.mean, 20.0 * (ds.max / ds.mean));
    scene_free(f);
    scene_free(sb);
}

Test(scene, forest_mostly_opaque_camera_at_eye_level)
{
    struct scene *s = load("forest");
    /* nearly all rays primary: reflective surfaces are a sliver of the scene */
    double area = 0.0, shiny = 0.0;
    for (uint32_t t = 0; t < s->ntris; t++) {
        vec3 a = v3_load(s->tris[t].v[0]);
        double ar = 0.5 * (double)v3_len(v3_cross(v3_sub(v3_load(s->tris[t].v[1]), a),
                                          v3_sub(v3_load(s->tris[t].v[2]), a)));
        const struct material *m = &s->materials[s->shading[t].material];
        area += ar;
        if (m->reflect > 0.0f || m->transmit > 0.0f)
            shiny += ar;
        cr_expect_leq(m->reflect, 0.5f);
    }
    cr_expect_lt(shiny / area, 0.01, "%.2f %% of the surface reflects", 100.0 * shiny / area);
    /* standing on the ground: straight down, the ground is 1.7 m away */
    struct hitrec h[8];
    unsigned n = all_hits(s, v3_load(s->camera.eye), v3(0, -1, 0), h, 8);
    cr_assert_gt(n, 0, "nothing under the camera");
    cr_expect(h[0].t > 1.5f && h[0].t < 1.9f, "eye %g m above the ground", (double)h[0].t);
    scene_free(s);
}

/* ---- the generators ---------------------------------------------------- */

Test(procgen, rng_is_deterministic_and_in_range)
{
    struct procgen_rng a = procgen_rng_make(7), b = procgen_rng_make(7), c = procgen_rng_make(8);
    int differ = 0;
    double sum = 0.0;
    for (int i = 0; i < 10000; i++) {
        float x = procgen_rng_float(&a);
        cr_assert_eq(x, procgen_rng_float(&b));
        differ |= x != procgen_rng_float(&c);
        cr_assert(x >= 0.0f && x < 1.0f);
        sum += (double)x;
    }
    cr_expect(differ, "seeds 7 and 8 give the same stream");
    cr_expect(fabs(sum / 10000.0 - 0.5) < 0.02, "mean %g", sum / 10000.0);
    vec3 u = procgen_rng_unit(&a);
    cr_expect(fabsf(v3_len(u) - 1.0f) < 1e-5f);
}

Test(procgen, noise_in_range_and_periodic)
{
    float lo = 1.0f, hi = 0.0f;
    for (int i = 0; i < 4000; i++) {
        float x = (float)i * 0.0137f, y = (float)i * 0.0071f;
        float n = procgen_noise2(x, y, 0, 0, 3);
        float f = procgen_fbm2(x, y, 0, 0, 5, 3);
        float g = procgen_fbm3(v3(x, y, 0.5f * x), 4, 3);
        cr_assert(n >= 0.0f && n <= 1.0f && f >= 0.0f && f <= 1.0f && g >= 0.0f && g <= 1.0f);
        lo = fminf(lo, n);
        hi = fmaxf(hi, n);
        /* tiles: a period further on either axis is the same noise */
        float p = procgen_fbm2(x, y, 8, 4, 3, 11);
        cr_assert(fabsf(p - procgen_fbm2(x + 8.0f, y, 8, 4, 3, 11)) < 1e-4f);
        cr_assert(fabsf(p - procgen_fbm2(x, y + 4.0f, 8, 4, 3, 11)) < 1e-4f);
    }
    cr_expect(hi - lo > 0.5f, "noise hardly varies: %g..%g", (double)lo, (double)hi);
}

Test(procgen, counts_match_what_is_emitted)
{
    struct err e = {0};
    struct scene *s = scene_new("t");
    struct material m = {.diffuse = {1, 1, 1}, .ior = 1, .texture = -1};
    cr_assert_eq(scene_add_material(s, &m, &e), 0);
    struct procgen_profile pts[9];
    procgen_profile_ellipse(pts, 9, 1.0f, 2.0f, 0.0f, 0.0f, (float)M_PI, 0, 0.0f, 1.0f);
    cr_expect_eq(pts[0].rho, 0.0f);
    cr_expect_eq(pts[8].rho, 0.0f, "the far pole is not on the axis: %g", (double)pts[8].rho);
    struct procgen_frame f = procgen_frame_axis(v3(1, 2, 3), v3(0, 0, 1), 1.0f);
    uint32_t before = s->ntris;
    cr_assert_eq(procgen_revolve(s, &f, pts, 9, 24, 1.0f, 0, &e), ERR_OK, "%s", e.msg);
    cr_expect_eq(s->ntris - before, procgen_revolve_count(pts, 9, 24));
    cr_expect_eq(procgen_revolve_count(pts, 9, 24), 24u * (2 * 8 - 2));
    before = s->ntris;
    cr_assert_eq(procgen_uvsphere(s, v3(0, 0, 0), v3(1, 2, 3), 10, 20, 0, &e), ERR_OK);
    cr_expect_eq(s->ntris - before, procgen_uvsphere_count(10, 20));
    before = s->ntris;
    cr_assert_eq(procgen_quadgrid(s, v3(0, 0, 0), v3(1, 0, 0), v3(0, 0, 1), 5, 3, v3(0, 1, 0), 1,
                                  1, 0, &e),
                 ERR_OK);
    cr_expect_eq(s->ntris - before, 30u);
    scene_free(s);
}

static vec3 unit_star(const void *ctx, vec3 d)
{
    (void)ctx;
    return v3_scale(d, 1.0f + 0.2f * procgen_noise3(v3_scale(d, 3.0f), 5));
}

static float bumps(const void *ctx, float x, float z)
{
    (void)ctx;
    return sinf(x) * cosf(z);
}

Test(procgen, geosphere_and_heightfield_are_watertight)
{
    struct err e = {0};
    struct scene *s = scene_new("t");
    struct material m = {.diffuse = {1, 1, 1}, .ior = 1, .texture = -1};
    cr_assert_eq(scene_add_material(s, &m, &e), 0);
    cr_assert_eq(scene_add_material(s, &m, &e), 1);
    cr_assert_eq(procgen_geosphere(s, 7, unit_star, NULL, 0, &e), ERR_OK, "%s", e.msg);
    cr_expect_eq(s->ntris, procgen_geosphere_count(7));
    cr_assert_eq(procgen_heightfield(s, -2, -2, 2, 3, 6, 5, bumps, NULL, 1.0f, 1, &e), ERR_OK);
    cr_expect_eq(s->ntris, procgen_geosphere_count(7) + procgen_heightfield_count(6, 5));
    cr_assert_eq(scene_finalize(s, &e), ERR_OK, "%s", e.msg);
    cr_expect_eq(open_edges(s, 0), 0, "the geodesic sphere has cracks or flipped faces");
    /* normals point out of the star-shaped body */
    for (uint32_t t = 0; t < procgen_geosphere_count(7); t++) {
        vec3 c = v3_scale(v3_add(v3_add(v3_load(s->tris[t].v[0]), v3_load(s->tris[t].v[1])),
                                 v3_load(s->tris[t].v[2])),
                          1.0f / 3.0f);
        cr_assert_gt(v3_dot(c, v3_load(s->shading[t].ng)), 0.0f, "triangle %u faces in", t);
    }
    /* the heightfield faces up */
    for (uint32_t t = procgen_geosphere_count(7); t < s->ntris; t++)
        cr_assert_gt(s->shading[t].ng[1], 0.0f);
    scene_free(s);
}

static vec3 tube(const void *ctx, float u, float v)
{
    (void)ctx;
    float a = 6.2831853f * u;
    return v3((1.0f + 0.3f * v) * cosf(a), 2.0f * v, (1.0f + 0.3f * v) * sinf(a));
}

Test(procgen, wrapped_patch_closes_its_seam)
{
    struct err e = {0};
    struct scene *s = scene_new("t");
    struct material m = {.diffuse = {1, 1, 1}, .ior = 1, .texture = -1};
    cr_assert_eq(scene_add_material(s, &m, &e), 0);
    cr_assert_eq(procgen_patch(s, tube, NULL, 12, 5, 1, 1.0f, 1.0f, 0, &e), ERR_OK, "%s", e.msg);
    cr_expect_eq(s->ntris, procgen_patch_count(12, 5));
    cr_assert_eq(scene_finalize(s, &e), ERR_OK, "%s", e.msg);
    /* only the two rims are open: the seam at u = 0 = 1 shares its vertices */
    cr_expect_eq(open_edges(s, 0), 2u * 12u);
    scene_free(s);
}
