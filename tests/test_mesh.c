/* Tests of mesh loading through Assimp (scenes/mesh.c) on real third-party
 * files from Debian's assimp-testmodels (installed by make deps) and on small
 * files written here whose every number is known.
 *
 * Triangle counts were worked out independently of Assimp: from the face
 * lines of the OBJ files (a face of n corners is n - 2 triangles), the
 * "element face" lines of the PLY headers and the index count of the glTF
 * binary; material values are read off the .mtl files; the glTF texture size
 * off the PNG header inside the .glb. */
#include <criterion/criterion.h>
#include <criterion/redirect.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "harness/img.h"
#include "scenes/scene.h"
#include "tests/tmpdir.h"

#define MODELS "/usr/share/assimp/models/"

static void write_text(const char *dir, const char *name, const char *text)
{
    char path[256];
    tmpdir_path(path, sizeof path, dir, name);
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f, "cannot create %s", path);
    fputs(text, f);
    fclose(f);
}

/* Loads path, asserting success; the scene must be freed by the caller. */
static struct scene *load_ok(const char *path)
{
    struct scene *s = NULL;
    struct err e = {0};
    enum err_status st = scene_load_mesh(path, NULL, NULL, &s, &e);
    cr_assert_eq(st, ERR_OK, "%s: %s", path, e.msg);
    cr_assert_not_null(s);
    return s;
}

/* Loads path, asserting the status and that the message names the file. */
static void load_fails(const char *path, enum err_status want, const char *needle)
{
    struct scene *s = (struct scene *)1;
    struct err e = {0};
    enum err_status st = scene_load_mesh(path, NULL, NULL, &s, &e);
    cr_assert_eq(st, want, "%s: status %d (%s), want %d", path, st, e.msg, want);
    cr_assert_null(s, "%s: no scene may come back with an error", path);
    cr_assert_not_null(strstr(e.msg, path), "%s: the message does not name it: %s", path, e.msg);
    if (needle)
        cr_assert_not_null(strstr(e.msg, needle), "%s: expected '%s' in: %s", path, needle, e.msg);
}

static void assert_bounds(const struct scene *s, float lo, float hi)
{
    for (int k = 0; k < 3; k++) {
        cr_assert_float_eq(s->bounds_lo[k], lo, 1e-6f, "lo[%d] = %g", k, (double)s->bounds_lo[k]);
        cr_assert_float_eq(s->bounds_hi[k], hi, 1e-6f, "hi[%d] = %g", k, (double)s->bounds_hi[k]);
    }
}

static int near3(const float a[3], float x, float y, float z, float eps)
{
    return fabsf(a[0] - x) <= eps && fabsf(a[1] - y) <= eps && fabsf(a[2] - z) <= eps;
}

/* The material whose diffuse red is r (the test files make them distinct). */
static const struct material *material_by_red(const struct scene *s, float r)
{
    for (uint32_t m = 0; m < s->nmaterials; m++)
        if (fabsf(s->materials[m].diffuse[0] - r) < 1e-5f)
            return &s->materials[m];
    cr_assert_fail("no material with diffuse red %g", (double)r);
    return NULL;
}

/* The texture coordinates loaded for the corner at position p with normal n. */
static int uv_at(const struct scene *s, const float p[3], const float n[3], float uv[2])
{
    for (uint32_t t = 0; t < s->ntris; t++)
        for (int k = 0; k < 3; k++)
            if (near3(s->tris[t].v[k], p[0], p[1], p[2], 1e-5f) &&
                near3(s->shading[t].n[k], n[0], n[1], n[2], 1e-4f)) {
                uv[0] = s->shading[t].uv[k][0];
                uv[1] = s->shading[t].uv[k][1];
                return 1;
            }
    return 0;
}

/* The texel scene.h's convention puts at (u, v) in [0, 1): (0, 0) is the
 * bottom-left of the image, texels are stored top row first. */
static const uint8_t *texel_at(const struct scene *s, int32_t tex, float u, float v)
{
    const struct texture *t = &s->textures[tex];
    uint32_t x = (uint32_t)(u * (float)t->width), row = (uint32_t)(v * (float)t->height);
    const uint8_t *texels = ea_host_ptr(t->texels);
    return texels + ((uint64_t)(t->height - 1 - row) * t->width + x) * 4;
}

/* Interpolates the texture coordinates at (x, y) on the z = 0 plane. */
static int uv_on_plane(const struct scene *s, float x, float y, float uv[2], uint32_t *tri)
{
    for (uint32_t t = 0; t < s->ntris; t++) {
        float(*v)[3] = s->tris[t].v;
        float ex = v[1][0] - v[0][0], ey = v[1][1] - v[0][1];
        float fx = v[2][0] - v[0][0], fy = v[2][1] - v[0][1];
        float px = x - v[0][0], py = y - v[0][1];
        float d = ex * fy - fx * ey;
        float b1 = (px * fy - fx * py) / d;
        float b2 = (ex * py - px * ey) / d;
        float b0 = 1.0f - b1 - b2;
        if (b0 < 0 || b1 < 0 || b2 < 0)
            continue;
        float(*w)[2] = s->shading[t].uv;
        uv[0] = b0 * w[0][0] + b1 * w[1][0] + b2 * w[2][0];
        uv[1] = b0 * w[0][1] + b1 * w[1][1] + b2 * w[2][1];
        *tri = t;
        return 1;
    }
    return 0;
}

/* ---- real files that load ---- */

Test(mesh, box_obj)
{
    struct scene *s = load_ok(MODELS "OBJ/box.obj");
    cr_assert_eq(s->ntris, 12); /* 6 quads */
    assert_bounds(s, -0.5f, 0.5f);
    cr_assert_str_eq(s->name, MODELS "OBJ/box.obj");
    /* No mtllib: Assimp's default material (Kd 0.6), Ka 0 replaced by Kd. */
    cr_assert_eq(s->nmaterials, 1);
    cr_assert(near3(s->materials[0].diffuse, 0.6f, 0.6f, 0.6f, 1e-6f));
    cr_assert(near3(s->materials[0].ambient, 0.6f, 0.6f, 0.6f, 1e-6f));
    cr_assert_eq(s->materials[0].texture, -1);
    cr_assert_eq(s->effects, 0u);
    /* The file brings no camera and no light: the defaults. */
    cr_assert_eq(s->nlights, 1);
    cr_assert_eq(s->lights[0].casts_shadows, 0);
    for (uint32_t t = 0; t < s->ntris; t++)
        for (int k = 0; k < 3; k++) {
            const float *n = s->shading[t].n[k], *g = s->shading[t].ng;
            cr_assert_float_eq(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-5f);
            cr_assert_float_eq(g[0] * g[0] + g[1] * g[1] + g[2] * g[2], 1.0f, 1e-5f);
        }
    scene_free(s);
}

Test(mesh, obj_materials_from_mtl)
{
    /* cube_usemtl.mtl: mtl Kd 1 Ka 1 Ks 0.05 Ns 200; mtl2 Kd 1 Ka 1 Ks 0.375 Ns 16;
     * mtl3 is used but not defined, so Assimp's default (Kd 0.6). */
    struct scene *s = load_ok(MODELS "OBJ/cube_usemtl.obj");
    cr_assert_eq(s->ntris, 12);
    assert_bounds(s, 0.0f, 1.0f);
    cr_assert_eq(s->nmaterials, 3);
    int seen_mtl = 0, seen_mtl2 = 0;
    for (uint32_t m = 0; m < s->nmaterials; m++) {
        const struct material *mt = &s->materials[m];
        if (fabsf(mt->specular[0] - 0.05f) < 1e-6f) {
            seen_mtl = 1;
            cr_assert(near3(mt->diffuse, 1, 1, 1, 1e-6f));
            cr_assert(near3(mt->ambient, 1, 1, 1, 1e-6f));
            cr_assert_float_eq(mt->shininess, 200.0f, 1e-4f);
        } else if (fabsf(mt->specular[0] - 0.375f) < 1e-6f) {
            seen_mtl2 = 1;
            cr_assert_float_eq(mt->shininess, 16.0f, 1e-4f);
        }
        cr_assert_eq(mt->reflect, 0.0f);
        cr_assert_eq(mt->transmit, 0.0f);
    }
    cr_assert(seen_mtl && seen_mtl2);
    scene_free(s);
}

Test(mesh, spider_obj_with_mtl_textures)
{
    struct scene *s = load_ok(MODELS "OBJ/spider.obj");
    cr_assert_eq(s->ntris, 1368);
    cr_assert(s->effects & EFFECT_TEXTURE);
    /* spider.mtl, "Skin": Ka 0.2, Kd 0.827451 0.792157 0.772549, map_Kd .\wal67ar_small.jpg
     * (a Windows path: the backslash is read as a folder separator). */
    const struct material *skin = material_by_red(s, 0.827451f);
    cr_assert(near3(skin->diffuse, 0.827451f, 0.792157f, 0.772549f, 1e-6f));
    cr_assert(near3(skin->ambient, 0.2f, 0.2f, 0.2f, 1e-6f));
    cr_assert_geq(skin->texture, 0);
    uint8_t *want = NULL;
    uint32_t w = 0, h = 0;
    struct err e = {0};
    cr_assert_eq(img_read_rgba8(MODELS "OBJ/wal67ar_small.jpg", SCENE_MAX_TEXELS, &want, &w, &h, &e), ERR_OK, "%s",
                 e.msg);
    const struct texture *t = &s->textures[skin->texture];
    cr_assert_eq(t->kind, TEXTURE_IMAGE);
    cr_assert_eq(t->width, w);
    cr_assert_eq(t->height, h);
    cr_assert_eq(memcmp(ea_host_ptr(t->texels), want, (size_t)w * h * 4), 0);
    free(want);
    /* Only the materials the triangles use are loaded (4 of the file's 5). */
    cr_assert_eq(s->nmaterials, 4);
    cr_assert_eq(s->ntextures, 4);
    for (uint32_t i = 0; i < s->nmaterials; i++)
        cr_assert_geq(s->materials[i].texture, 0);
    scene_free(s);
}

Test(mesh, ply_ascii_and_binary)
{
    struct scene *a = load_ok(MODELS "PLY/cube.ply"); /* element face 6 (quads) */
    cr_assert_eq(a->ntris, 12);
    assert_bounds(a, 0.0f, 1.0f);
    struct scene *b = load_ok(MODELS "PLY/cube_binary.ply"); /* element face 12 */
    cr_assert_eq(b->ntris, 12);
    scene_free(a);
    scene_free(b);
}

Test(mesh, same_model_in_two_formats_has_the_same_triangles, .init = cr_redirect_stderr)
{
    struct scene *obj = load_ok(MODELS "OBJ/WusonOBJ.obj");
    struct scene *ply = load_ok(MODELS "PLY/Wuson.ply"); /* element face 3732 */
    cr_assert_eq(obj->ntris, 3732);
    cr_assert_eq(ply->ntris, 3732);
    scene_free(obj);
    scene_free(ply);
    struct scene *sobj = load_ok(MODELS "OBJ/spider.obj");
    struct scene *sfbx = load_ok(MODELS "FBX/spider.fbx");
    cr_assert_eq(sfbx->ntris, sobj->ntris);
    scene_free(sobj);
    scene_free(sfbx);
}

Test(mesh, gltf_binary_with_embedded_texture)
{
    struct scene *s = load_ok(MODELS "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
    cr_assert_eq(s->ntris, 12); /* 36 indices */
    assert_bounds(s, -0.5f, 0.5f);
    cr_assert(s->effects & EFFECT_TEXTURE);
    cr_assert_eq(s->nmaterials, 1);
    cr_assert_eq(s->ntextures, 1);
    cr_assert_eq(s->materials[0].texture, 0);
    /* The PNG embedded in the .glb is 211 x 211. */
    cr_assert_eq(s->textures[0].width, 211);
    cr_assert_eq(s->textures[0].height, 211);
    scene_free(s);
}

Test(mesh, gltf_texture_coordinates_are_flipped_to_bottom_left)
{
    /* BoxTextured's root node turns (x, y, z) into (x, z, -y). On the face
     * towards +z (where the default camera looks from), the glTF texture
     * coordinates of the corners (0.5, 0.5, 0.5) and (-0.5, -0.5, 0.5) are
     * (3, 0) and (4, 1); glTF's v = 0 is the image's top row, so in scene.h's
     * convention (v = 0 at the bottom) they must be (3, 1) and (4, 0). */
    struct scene *s = load_ok(MODELS "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
    const float n[3] = {0, 0, 1}, top_right[3] = {0.5f, 0.5f, 0.5f},
                bottom_left[3] = {-0.5f, -0.5f, 0.5f};
    float uv[2];
    cr_assert(uv_at(s, top_right, n, uv), "corner not found");
    cr_assert_float_eq(uv[0], 3.0f, 1e-5f);
    cr_assert_float_eq(uv[1], 1.0f, 1e-5f, "v = %g", (double)uv[1]);
    cr_assert(uv_at(s, bottom_left, n, uv), "corner not found");
    cr_assert_float_eq(uv[0], 4.0f, 1e-5f);
    cr_assert_float_eq(uv[1], 0.0f, 1e-5f, "v = %g", (double)uv[1]);
    scene_free(s);
}

Test(mesh, gltf_camera_through_its_node)
{
    /* Cameras.gltf: camera 0 on a node translated to (0.5, 0.5, 3), looking
     * down -z (glTF's default), yfov 0.7 rad, aspect 1; camera 1 is
     * orthographic and skipped. */
    struct scene *s = load_ok(MODELS "glTF2/cameras/Cameras.gltf");
    cr_assert_eq(s->ntris, 2);
    cr_assert(near3(s->camera.eye, 0.5f, 0.5f, 3.0f, 1e-5f), "eye %g %g %g",
              (double)s->camera.eye[0], (double)s->camera.eye[1], (double)s->camera.eye[2]);
    cr_assert(near3(s->camera.target, 0.5f, 0.5f, 2.0f, 1e-5f));
    cr_assert(near3(s->camera.up, 0.0f, 1.0f, 0.0f, 1e-5f));
    cr_assert_float_eq(s->camera.fov_y_deg, 0.7f * 180.0f / (float)M_PI, 1e-3f, "fov %g",
                       (double)s->camera.fov_y_deg);
    scene_free(s);
}

Test(mesh, collada_camera_with_scaled_node)
{
    /* duck.dae: yfov 37.8492 degrees, aspect 1.5; its node has a unit scale,
     * which must not shrink the up vector. */
    struct scene *s = load_ok(MODELS "Collada/duck.dae");
    cr_assert_eq(s->ntris, 4212);
    cr_assert_float_eq(s->camera.fov_y_deg, 37.8492f, 1e-3f, "fov %g",
                       (double)s->camera.fov_y_deg);
    const float *u = s->camera.up;
    cr_assert_float_eq(u[0] * u[0] + u[1] * u[1] + u[2] * u[2], 1.0f, 1e-5f);
    scene_free(s);
}

/* ---- files written here ---- */

/* One triangle in the xy plane with normals +z, on a node that mirrors x;
 * a camera at (1, 2, 10), yfov 0.5, aspect 2; a point light at (3, 4, 5),
 * colour (1, 0.5, 0.25) x intensity 2. */
static const char *const gltf_scene =
    "{\"asset\": {\"version\": \"2.0\"},\n"
    " \"extensionsUsed\": [\"KHR_lights_punctual\"],\n"
    " \"extensions\": {\"KHR_lights_punctual\": {\"lights\": [\n"
    "   {\"type\": \"point\", \"color\": [1.0, 0.5, 0.25], \"intensity\": 2.0}]}},\n"
    " \"scene\": 0, \"scenes\": [{\"nodes\": [0, 1, 2]}],\n"
    " \"nodes\": [\n"
    "  {\"name\": \"tri\", \"mesh\": 0, \"translation\": [0, 0, -1], \"scale\": [-1, 1, 1]},\n"
    "  {\"name\": \"cam\", \"camera\": 0, \"translation\": [1, 2, 10]},\n"
    "  {\"name\": \"lamp\", \"translation\": [3, 4, 5],\n"
    "   \"extensions\": {\"KHR_lights_punctual\": {\"light\": 0}}}],\n"
    " \"cameras\": [{\"type\": \"perspective\", \"perspective\":\n"
    "   {\"yfov\": 0.5, \"aspectRatio\": 2.0, \"znear\": 0.1, \"zfar\": 100.0}}],\n"
    " \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0, \"NORMAL\": 1}}]}],\n"
    " \"buffers\": [{\"byteLength\": 72, \"uri\": \"data:application/octet-stream;base64,"
    "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/"
    "AAAAAAAAAAAAAIA/\"}],\n"
    " \"bufferViews\": [{\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": 72}],\n"
    " \"accessors\": [\n"
    "  {\"bufferView\": 0, \"byteOffset\": 0, \"componentType\": 5126, \"count\": 3,\n"
    "   \"type\": \"VEC3\", \"min\": [0, 0, 0], \"max\": [1, 1, 0]},\n"
    "  {\"bufferView\": 0, \"byteOffset\": 36, \"componentType\": 5126, \"count\": 3,\n"
    "   \"type\": \"VEC3\"}]}\n";

Test(mesh, node_transforms_camera_and_light)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_text(dir, "scene.gltf", gltf_scene);
    tmpdir_path(path, sizeof path, dir, "scene.gltf");
    struct scene *s = load_ok(path);
    cr_assert_eq(s->ntris, 1);
    /* Mirrored in x and moved to z = -1. */
    cr_assert_float_eq(s->bounds_lo[0], -1.0f, 1e-6f);
    cr_assert_float_eq(s->bounds_hi[0], 0.0f, 1e-6f);
    cr_assert_float_eq(s->bounds_lo[2], -1.0f, 1e-6f);
    cr_assert_float_eq(s->bounds_hi[2], -1.0f, 1e-6f);
    /* A mirror reverses the winding; the loader turns it back, so the
     * geometric normal still agrees with the vertex normals (+z). */
    const struct scene_shading *sh = &s->shading[0];
    cr_assert(near3(sh->ng, 0, 0, 1, 1e-6f), "ng %g %g %g", (double)sh->ng[0],
              (double)sh->ng[1], (double)sh->ng[2]);
    for (int k = 0; k < 3; k++)
        cr_assert(near3(sh->n[k], 0, 0, 1, 1e-6f));
    cr_assert(near3(s->camera.eye, 1, 2, 10, 1e-5f));
    cr_assert(near3(s->camera.target, 1, 2, 9, 1e-5f));
    cr_assert_float_eq(s->camera.fov_y_deg, 0.5f * 180.0f / (float)M_PI, 1e-3f, "fov %g",
                       (double)s->camera.fov_y_deg);
    cr_assert_eq(s->nlights, 1);
    cr_assert(near3(s->lights[0].pos, 3, 4, 5, 1e-5f));
    cr_assert(near3(s->lights[0].color, 2.0f, 1.0f, 0.5f, 1e-5f));
    cr_assert_eq(s->lights[0].casts_shadows, 0);
    scene_free(s);

    struct scene_params p = {.tris = 0, .shadows = 1};
    struct err e = {0};
    cr_assert_eq(scene_load_mesh(path, &p, NULL, &s, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(s->lights[0].casts_shadows, 1);
    cr_assert(s->effects & EFFECT_SHADOWS);
    scene_free(s);
    tmpdir_remove(dir);
}

static const char *const mats_mtl =
    "newmtl plain\nKd 0.25 0.5 0.75\nKa 0 0 0\nKs 0 0 0\nNs 0\nillum 2\n\n"
    "newmtl glass\nKd 0.3 0.9 0.9\nKa 0.1 0.1 0.1\nKs 0.5 0.5 0.5\nNs 100\nd 0.25\nNi 1.5\n"
    "illum 4\n\n"
    "newmtl mirror\nKd 0.35 0.1 0.1\nKs 0.7 0.8 0.9\nNs 50\nillum 3\n\n"
    "newmtl shiny\nKd 0.4 0.1 0.1\nKs 0.7 0.7 0.7\nNs 20\nillum 2\n\n"
    "newmtl tr\nKd 0.45 0.1 0.1\nTr 0.3\n\n"
    "newmtl inverted\nKd 0.5 0.1 0.1\nd 0\n";

static const char *const mats_obj =
    "mtllib mats.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 2 1 0\nv 4 0 0\nv 5 0 0\nv 4 1 0\n"
    "v 6 0 0\nv 7 0 0\nv 6 1 0\nv 8 0 0\nv 9 0 0\nv 8 1 0\nv 10 0 0\nv 11 0 0\nv 10 1 0\n"
    "usemtl plain\nf 1 2 3\nusemtl glass\nf 4 5 6\nusemtl mirror\nf 7 8 9\n"
    "usemtl shiny\nf 10 11 12\nusemtl tr\nf 13 14 15\nusemtl inverted\nf 16 17 18\n";

Test(mesh, mtl_mapping, .init = cr_redirect_stderr)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_text(dir, "mats.mtl", mats_mtl);
    write_text(dir, "mats.obj", mats_obj);
    tmpdir_path(path, sizeof path, dir, "mats.obj");
    struct scene *s = load_ok(path);
    cr_assert_eq(s->ntris, 6);
    cr_assert_eq(s->nmaterials, 6);

    const struct material *m = material_by_red(s, 0.25f); /* plain */
    cr_assert(near3(m->ambient, 0.25f, 0.5f, 0.75f, 1e-6f), "Ka 0 becomes Kd");
    cr_assert_float_eq(m->shininess, 32.0f, 1e-6f, "Ns 0 becomes the default");
    cr_assert_eq(m->reflect, 0.0f);
    cr_assert_eq(m->transmit, 0.0f);
    cr_assert_eq(m->ior, 1.0f);

    m = material_by_red(s, 0.3f); /* glass: d 0.25, Ni 1.5, illum 4, Ks 0.5 */
    cr_assert(near3(m->ambient, 0.1f, 0.1f, 0.1f, 1e-6f));
    cr_assert(near3(m->specular, 0.5f, 0.5f, 0.5f, 1e-6f));
    cr_assert_float_eq(m->shininess, 100.0f, 1e-4f);
    cr_assert_float_eq(m->transmit, 0.75f, 1e-6f);
    cr_assert_float_eq(m->ior, 1.5f, 1e-6f);
    cr_assert_float_eq(m->reflect, 0.5f, 1e-6f);

    m = material_by_red(s, 0.35f); /* mirror: illum 3, Ks 0.7 0.8 0.9 */
    cr_assert_float_eq(m->reflect, 0.9f, 1e-6f);
    cr_assert_eq(m->transmit, 0.0f);

    m = material_by_red(s, 0.4f); /* shiny: illum 2 has no mirror */
    cr_assert_eq(m->reflect, 0.0f);
    cr_assert_float_eq(m->shininess, 20.0f, 1e-4f);

    m = material_by_red(s, 0.45f); /* Tr 0.3 */
    cr_assert_float_eq(m->transmit, 0.3f, 1e-6f);

    m = material_by_red(s, 0.5f); /* d 0: opaque, with a warning */
    cr_assert_eq(m->transmit, 0.0f);

    cr_assert_eq(s->effects, (unsigned)(EFFECT_REFLECTION | EFFECT_REFRACTION));
    scene_free(s);

    fflush(stderr);
    char buf[4096] = {0};
    FILE *f = cr_get_redirected_stderr();
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    cr_assert_not_null(strstr(buf, "'inverted'"), "stderr: %s", buf);
    cr_assert_not_null(strstr(buf, "opacity 0"), "stderr: %s", buf);
    tmpdir_remove(dir);
}

/* A 2 x 2 texture: top row red, green; bottom row blue, white. */
static void write_texture(const char *dir, const char *name)
{
    const float px[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
    char path[256];
    tmpdir_path(path, sizeof path, dir, name);
    struct err e = {0};
    cr_assert_eq(img_write(path, px, 2, 2, 3, &e), ERR_OK, "%s", e.msg);
}

/* A unit quad on z = 0 whose texture coordinates follow its corners (OBJ's
 * vt 0 0 is the image's bottom-left corner). */
static const char *const quad_obj = "mtllib quad.mtl\n"
                                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                    "usemtl tex\nf 1/1 2/2 3/3 4/4\n";

Test(mesh, obj_texture_looks_right_side_up)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_texture(dir, "tex.png");
    write_text(dir, "quad.mtl", "newmtl tex\nKd 1 1 1\nmap_Kd tex.png\n");
    write_text(dir, "quad.obj", quad_obj);
    tmpdir_path(path, sizeof path, dir, "quad.obj");
    struct scene *s = load_ok(path);
    cr_assert_eq(s->ntris, 2);
    cr_assert_eq(s->ntextures, 1);
    const int32_t tex = s->materials[0].texture;
    cr_assert_eq(tex, 0);
    /* Texels are stored top row first: red, green, then blue, white. */
    const uint8_t *texels = ea_host_ptr(s->textures[0].texels);
    const uint8_t want[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    cr_assert_arr_eq(texels, want, 16);
    /* Each quarter of the quad shows the quarter of the image at the same place. */
    const struct {
        float x, y;
        uint8_t r, g, b;
    } probe[4] = {{0.25f, 0.75f, 255, 0, 0},
                  {0.75f, 0.75f, 0, 255, 0},
                  {0.25f, 0.25f, 0, 0, 255},
                  {0.75f, 0.25f, 255, 255, 255}};
    for (int i = 0; i < 4; i++) {
        float uv[2];
        uint32_t tri;
        cr_assert(uv_on_plane(s, probe[i].x, probe[i].y, uv, &tri));
        const int32_t t = s->materials[s->shading[tri].material].texture;
        const uint8_t *c = texel_at(s, t, uv[0], uv[1]);
        cr_assert(c[0] == probe[i].r && c[1] == probe[i].g && c[2] == probe[i].b,
                  "at (%g, %g): uv (%g, %g) shows %u %u %u", (double)probe[i].x,
                  (double)probe[i].y, (double)uv[0], (double)uv[1], c[0], c[1], c[2]);
    }
    scene_free(s);
    tmpdir_remove(dir);
}

Test(mesh, missing_texture_warns_and_leaves_the_material_untextured, .init = cr_redirect_stderr)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_texture(dir, "tex.png");
    /* "a" names a file that is not there; "b" names the existing tex.png by a
     * Windows path in another case, found by its file name. */
    write_text(dir, "quad.mtl",
               "newmtl a\nKd 0.2 1 1\nmap_Kd nothere.png\n\n"
               "newmtl b\nKd 0.3 1 1\nmap_Kd C:\\Users\\someone\\TEX.PNG\n");
    write_text(dir, "quad.obj",
               "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
               "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
               "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 3/3 4/4\n");
    tmpdir_path(path, sizeof path, dir, "quad.obj");
    struct scene *s = load_ok(path);
    cr_assert_eq(s->ntris, 2);
    cr_assert_eq(material_by_red(s, 0.2f)->texture, -1);
    cr_assert_geq(material_by_red(s, 0.3f)->texture, 0);
    cr_assert_eq(s->ntextures, 1);
    cr_assert(s->effects & EFFECT_TEXTURE);
    scene_free(s);

    fflush(stderr);
    char buf[4096] = {0};
    FILE *f = cr_get_redirected_stderr();
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    cr_assert_not_null(strstr(buf, "warning"), "stderr: %s", buf);
    cr_assert_not_null(strstr(buf, "nothere.png"), "stderr: %s", buf);
    cr_assert_not_null(strstr(buf, "untextured"), "stderr: %s", buf);
    cr_assert_null(strstr(buf, "TEX.PNG"), "the found texture was warned about: %s", buf);
    tmpdir_remove(dir);
}

/* What a test printed on stderr (redirected by cr_redirect_stderr). */
static void read_stderr(char *buf, size_t size)
{
    fflush(stderr);
    FILE *f = cr_get_redirected_stderr();
    size_t n = fread(buf, 1, size - 1, f);
    buf[n] = '\0';
}

/* Textures and material libraries are read from the mesh's folder (and
 * below) only: "../secret.png", an absolute path and a link that leads out
 * are not followed, and the warning for a file outside is the same whether
 * it exists or not. --allow-outside-textures (allow_outside_files) reads
 * them. */
Test(mesh, files_outside_the_mesh_folder_are_not_read, .init = cr_redirect_stderr)
{
    char dir[64], sub[128], path[256], line[512];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_texture(dir, "secret.png");
    write_text(dir, "outside.mtl", "newmtl tex\nKd 0.7 1 1\nmap_Kd secret.png\n");
    tmpdir_path(sub, sizeof sub, dir, "model");
    cr_assert_eq(mkdir(sub, 0777), 0);
    char secret[256], link[256];
    tmpdir_path(secret, sizeof secret, dir, "secret.png");
    tmpdir_path(link, sizeof link, sub, "link.png");
    cr_assert_eq(symlink(secret, link), 0);
    snprintf(line, sizeof line,
             "newmtl a\nKd 0.2 1 1\nmap_Kd ../secret.png\n\n"
             "newmtl b\nKd 0.3 1 1\nmap_Kd ../missing.png\n\n"
             "newmtl c\nKd 0.4 1 1\nmap_Kd %s\n\n"
             "newmtl d\nKd 0.5 1 1\nmap_Kd link.png\n",
             secret);
    write_text(sub, "quad.mtl", line);
    write_text(sub, "quad.obj",
               "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
               "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
               "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 3/3 4/4\n"
               "usemtl c\nf 2/1 5/2 6/3\nusemtl d\nf 2/1 6/3 3/4\n");
    write_text(sub, "lib.obj", "mtllib ../outside.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                               "usemtl tex\nf 1 2 3\n");
    tmpdir_path(path, sizeof path, sub, "quad.obj");
    struct scene *s = load_ok(path);
    for (float red = 0.2f; red < 0.55f; red += 0.1f)
        cr_assert_eq(material_by_red(s, red)->texture, -1, "material %g is textured",
                     (double)red);
    scene_free(s);
    char buf[8192];
    read_stderr(buf, sizeof buf);
    /* The same words for the file that is there and the one that is not. */
    char there[256], missing[256];
    snprintf(there, sizeof there, "texture '../secret.png' lies outside the mesh's folder");
    snprintf(missing, sizeof missing, "texture '../missing.png' lies outside the mesh's folder");
    cr_assert(strstr(buf, there) && strstr(buf, missing), "stderr: %s", buf);
    cr_assert(strstr(buf, "--allow-outside-textures"), "stderr: %s", buf);

    tmpdir_path(path, sizeof path, sub, "lib.obj");
    s = load_ok(path);
    for (uint32_t m = 0; m < s->nmaterials; m++)
        cr_assert(fabsf(s->materials[m].diffuse[0] - 0.7f) > 1e-5f,
                  "the material library outside the folder was read");
    scene_free(s);

    const struct scene_load_desc allow = {.allow_outside_files = true};
    struct err e = {0};
    tmpdir_path(path, sizeof path, sub, "quad.obj");
    cr_assert_eq(scene_load_mesh(path, NULL, &allow, &s, &e), ERR_OK, "%s", e.msg);
    cr_assert_geq(material_by_red(s, 0.2f)->texture, 0);
    cr_assert_eq(material_by_red(s, 0.3f)->texture, -1);
    cr_assert_geq(material_by_red(s, 0.4f)->texture, 0);
    cr_assert_geq(material_by_red(s, 0.5f)->texture, 0);
    scene_free(s);
    tmpdir_path(path, sizeof path, sub, "lib.obj");
    cr_assert_eq(scene_load_mesh(path, NULL, &allow, &s, &e), ERR_OK, "%s", e.msg);
    material_by_red(s, 0.7f); /* the library outside was read */
    scene_free(s);
    tmpdir_remove(dir);
}

static uint32_t crc32_of(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    }
    return ~c;
}

/* Appends a PNG chunk (length, type, data, CRC) to buf at *n. */
static void png_chunk(unsigned char *buf, size_t *n, const char *type, const unsigned char *data,
                      uint32_t len)
{
    unsigned char *p = buf + *n;
    p[0] = (unsigned char)(len >> 24), p[1] = (unsigned char)(len >> 16);
    p[2] = (unsigned char)(len >> 8), p[3] = (unsigned char)len;
    memcpy(p + 4, type, 4);
    if (len)
        memcpy(p + 8, data, len);
    uint32_t crc = crc32_of(p + 4, 4 + len);
    p[8 + len] = (unsigned char)(crc >> 24), p[9 + len] = (unsigned char)(crc >> 16);
    p[10 + len] = (unsigned char)(crc >> 8), p[11 + len] = (unsigned char)crc;
    *n += 12 + len;
}

/* A PNG whose header says 16384 x 16384 (1 GB of RGBA8) is refused from
 * its header, before anything is decoded (decoding it first cost gigabytes
 * and seconds: results/notes/measurements.md). The file here is 70 bytes. */
Test(mesh, textures_too_large_are_refused_from_their_header, .init = cr_redirect_stderr)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    unsigned char png[128];
    size_t n = 0;
    memcpy(png, "\x89PNG\r\n\x1a\n", 8);
    n = 8;
    const unsigned char ihdr[13] = {0, 0, 0x40, 0, 0, 0, 0x40, 0, 8, 6, 0, 0, 0};
    png_chunk(png, &n, "IHDR", ihdr, sizeof ihdr);
    const unsigned char idat[8] = {0x78, 0x9c, 0x63, 0, 0, 0, 0, 1};
    png_chunk(png, &n, "IDAT", idat, sizeof idat);
    png_chunk(png, &n, "IEND", NULL, 0);
    tmpdir_path(path, sizeof path, dir, "huge.png");
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f);
    fwrite(png, 1, n, f);
    fclose(f);
    write_text(dir, "quad.mtl", "newmtl tex\nKd 1 1 1\nmap_Kd huge.png\n");
    write_text(dir, "quad.obj", quad_obj);
    tmpdir_path(path, sizeof path, dir, "quad.obj");
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    struct scene *s = load_ok(path);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    cr_assert_eq(s->ntextures, 0);
    scene_free(s);
    char buf[4096];
    read_stderr(buf, sizeof buf);
    cr_assert(strstr(buf, "16384x16384, more than 67108864 texels; not decoded"), "stderr: %s",
              buf);
    double secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    cr_assert_lt(secs, 5.0, "took %g s: was the texture decoded?", secs);
    tmpdir_remove(dir);
}

/* ---- files that must be refused, cleanly ---- */

Test(mesh, gltf_with_infinite_vertices_is_refused)
{
    load_fails(MODELS "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", ERR_INPUT,
               "non-finite");
}

/* NaN and infinite coordinates are refused in every format, named by the
 * vertex Assimp read, before any post-processing step sees them: Assimp's
 * JoinIdenticalVertices merged a NaN vertex into a neighbour when it came
 * second among a face's vertices, so an OFF (or OBJ) file with NaN loaded
 * as a degenerate triangle and rendered nothing, with exit status 0. */
Test(mesh, nan_or_infinite_vertices_are_refused_in_every_format)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    static const struct {
        const char *name, *text, *needle;
    } files[] = {
        {"nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv 1 2 0\nv 0 2 0\nf 1 2 3\nf 4 5 6\n",
         "vertex 3 of its mesh 0"},
        /* The NaN vertex second in its face: the case the join step hid. */
        {"nan2.obj", "v 0 0 0\nv nan 1 0\nv 0 1 0\nf 1 2 3\n", "(nan, 1, 0)"},
        {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n", "(nan, 1, 0)"},
        {"inf.off", "OFF\n3 1 0\n0 0 0\ninf 1 0\n0 1 0\n3 0 1 2\n", "(inf, 1, 0)"},
        {"nan.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
         "end_header\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n",
         "(nan, 1, 0)"},
        {"nan.stl",
         "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 1 0\n"
         "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
         "non-finite"},
        /* 1e39 does not fit a float: infinity. */
        {"big.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", "non-finite"},
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        write_text(dir, files[i].name, files[i].text);
        tmpdir_path(path, sizeof path, dir, files[i].name);
        load_fails(path, ERR_INPUT, "non-finite");
        load_fails(path, ERR_INPUT, files[i].needle);
    }
    tmpdir_remove(dir);
}

/* A scene whose extent overflows a float (+-3e38 are finite, their
 * difference is not) has no place for a default camera that sees it: it is
 * refused, where it used to get a camera at infinity and a black image. */
Test(mesh, extent_beyond_float_range_without_camera_is_refused)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_text(dir, "huge.obj", "v -3e38 -3e38 0\nv 3e38 -3e38 0\nv 0 3e38 1\nf 1 2 3\n");
    tmpdir_path(path, sizeof path, dir, "huge.obj");
    load_fails(path, ERR_INPUT, "beyond float range");
    tmpdir_remove(dir);
}

Test(mesh, assimp_invalid_files_are_clean_errors, .timeout = 60)
{
    static const struct {
        const char *file, *needle;
    } bad[] = {
        {"invalid/empty.3ds", "empty"},
        {"invalid/empty.ase", "empty"},
        {"invalid/empty.lwo", "empty"},
        {"invalid/empty.md5mesh", "empty"},
        {"invalid/empty.obj", "empty"},
        {"invalid/empty.off", "empty"},
        {"invalid/empty.ply", "empty"},
        {"invalid/empty.raw", "empty"},
        {"invalid/empty.smd", "empty"},
        {"invalid/empty.x", "empty"},
        {"invalid/emptyIrrMesh.xml", NULL},
        {"invalid/malformed.obj", "Invalid face index"},
        {"invalid/readme.txt", NULL},
        {"glTF2/MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
        {"glTF2/RecursiveNodes/RecursiveNodes.gltf", "recursive"},
        {"glTF2/TestNoRootNode/NoScene.gltf", "No scene"},
        {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", "no triangles"},
        {"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", NULL},
        {"OBJ/testline.obj", "no triangles"},
        {"OBJ/testpoints.obj", "no triangles"},
        {"OBJ/point_cloud.obj", NULL},
        {"PLY/points.ply", NULL},
        {"Collada/lights.dae", "no triangles"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char path[256];
        snprintf(path, sizeof path, MODELS "%s", bad[i].file);
        load_fails(path, ERR_INPUT, bad[i].needle);
    }
}

Test(mesh, off_header_asking_for_gigabytes_is_refused_at_once)
{
    /* invalid/OutOfMemory.off claims 353535235358 vertices in 309 bytes;
     * handed to Assimp 5.2 it allocates 16 GB and runs for minutes. */
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    load_fails(MODELS "invalid/OutOfMemory.off", ERR_INPUT, "353535235358");
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    cr_assert_lt(s, 5.0, "took %g s", s);
}

Test(mesh, damaged_files_that_still_load)
{
    /* malformed2.obj: an empty face and an undefined material; 5 quads remain. */
    struct scene *s = load_ok(MODELS "invalid/malformed2.obj");
    cr_assert_eq(s->ntris, 10);
    scene_free(s);
    /* glTF files with bad indices: loaded or refused, never a crash. */
    static const char *const files[] = {"glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
                                        "glTF2/IncorrectVertexArrays/Cube.gltf"};
    for (size_t i = 0; i < 2; i++) {
        char path[256];
        snprintf(path, sizeof path, MODELS "%s", files[i]);
        struct err e = {0};
        enum err_status st = scene_load_mesh(path, NULL, NULL, &s, &e);
        cr_assert(st == ERR_OK || st == ERR_INPUT, "%s: %d %s", path, st, e.msg);
        if (st == ERR_OK) {
            cr_assert_gt(s->ntris, 0);
            scene_free(s);
        }
    }
}

Test(mesh, missing_file_is_an_input_error_naming_it)
{
    load_fails("/nonexistent-cellrt/teapot.obj", ERR_INPUT, "No such file");
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load("/nonexistent-cellrt/teapot.obj", NULL, &s, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, "/nonexistent-cellrt/teapot.obj"), "%s", e.msg);
    cr_assert_null(s);
}

Test(mesh, empty_folder_and_text_files_are_input_errors)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_text(dir, "zero.obj", "");
    tmpdir_path(path, sizeof path, dir, "zero.obj");
    load_fails(path, ERR_INPUT, "empty");
    load_fails(dir, ERR_INPUT, "not a regular file");
    write_text(dir, "notes.txt", "Shopping list:\n- milk\n- a better teapot\n");
    tmpdir_path(path, sizeof path, dir, "notes.txt");
    load_fails(path, ERR_INPUT, NULL);
    write_text(dir, "prose.obj", "This is not a mesh.\nNeither is this line.\n");
    tmpdir_path(path, sizeof path, dir, "prose.obj");
    load_fails(path, ERR_INPUT, NULL);
    /* scene_load() sends an existing file to the mesh loader. */
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load(path, NULL, &s, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    tmpdir_remove(dir);
}

Test(mesh, scene_load_takes_a_mesh_file)
{
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load(MODELS "OBJ/box.obj", NULL, &s, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(s->ntris, 12);
    scene_free(s);
}

Test(mesh, tris_parameter_does_not_apply_to_files)
{
    struct scene_params p = {.tris = 5000, .shadows = -1};
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load_mesh(MODELS "OBJ/box.obj", &p, NULL, &s, &e), ERR_USAGE);
    cr_assert_not_null(strstr(e.msg, "tris"), "%s", e.msg);
    cr_assert_null(s);
}

Test(mesh, shadows_parameter_reaches_the_default_light)
{
    struct scene_params p = {.tris = 0, .shadows = 1};
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load_mesh(MODELS "OBJ/box.obj", &p, NULL, &s, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(s->nlights, 1);
    cr_assert_eq(s->lights[0].casts_shadows, 1);
    cr_assert(s->effects & EFFECT_SHADOWS);
    scene_free(s);
}

Test(mesh, loading_is_deterministic)
{
    struct scene *a = load_ok(MODELS "OBJ/spider.obj");
    struct scene *b = load_ok(MODELS "OBJ/spider.obj");
    cr_assert_eq(scene_hash(a), scene_hash(b));
    scene_free(a);
    scene_free(b);
}

Test(mesh, non_finite_material_numbers_read_as_zero)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "mesh");
    write_text(dir, "m.mtl", "newmtl broken\nKd nan 0.5 -1\nKs inf 0.25 0\nNs nan\nNi nan\n");
    write_text(dir, "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl broken\nf 1 2 3\n");
    tmpdir_path(path, sizeof path, dir, "m.obj");
    struct scene *s = load_ok(path);
    const struct material *m = &s->materials[0];
    cr_assert(near3(m->diffuse, 0.0f, 0.5f, 0.0f, 1e-6f), "Kd %g %g %g", (double)m->diffuse[0],
              (double)m->diffuse[1], (double)m->diffuse[2]);
    cr_assert(near3(m->specular, 0.0f, 0.25f, 0.0f, 1e-6f));
    cr_assert_float_eq(m->shininess, 32.0f, 1e-6f);
    cr_assert_eq(m->ior, 1.0f);
    scene_free(s);
    tmpdir_remove(dir);
}
