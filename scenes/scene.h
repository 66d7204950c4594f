/* The scene model every tracer reads: a triangle soup with per-triangle
 * shading data, Phong materials, textures, point lights and a pinhole camera.
 *
 * All arrays live in main memory. Worker programs reach them only through
 * effective addresses (cell/ea.h): intersection data by DMA, shading records
 * by DMA, materials and textures through the software cache (paper §3.7).
 * Records are therefore fixed-size, 16-byte aligned and sized for DMA.
 *
 * A scene is built through the scene_add_* calls and then sealed by
 * scene_finalize(), which validates it (finite coordinates, valid indices),
 * computes bounds and geometric normals, and derives the effects it needs. */
#ifndef CELLRT_SCENE_H
#define CELLRT_SCENE_H

#include <stdbool.h>
#include <stdint.h>

#include "cell/ea.h"
#include "cell/err.h"

#define SCENE_MAX_LIGHTS 8

/* Effects a scene declares; the renderer simulates only these. */
enum scene_effect {
    EFFECT_REFLECTION = 1u << 0, /* some material has reflect > 0 or is transparent */
    EFFECT_REFRACTION = 1u << 1, /* some material has transmit > 0 */
    EFFECT_TEXTURE = 1u << 2,    /* some material has a texture */
    EFFECT_SHADOWS = 1u << 3,    /* some light casts shadows */
};
#define EFFECT_ALL (EFFECT_REFLECTION | EFFECT_REFRACTION | EFFECT_TEXTURE | EFFECT_SHADOWS)

/* A triangle's vertex positions: what intersection reads (36 bytes). */
struct scene_tri {
    float v[3][3];
};

/* What shading reads of a hit triangle (80 bytes, one DMA). */
struct scene_shading {
    _Alignas(16) float n[3][3]; /* unit vertex normals; the geometric normal if the mesh has none */
    float uv[3][2];             /* texture coordinates, (0,0) = bottom-left of the image (OpenGL); 0 if none */
    float ng[3];                /* unit geometric normal, (v1 - v0) x (v2 - v0) */
    uint32_t material;          /* index into scene.materials */
    uint32_t pad;
};

/* A Phong material (64 bytes: two per 128-byte software-cache line). */
struct material {
    _Alignas(16) float ambient[3]; /* times scene.ambient */
    float shininess;               /* Phong exponent */
    float diffuse[3];              /* times the texture colour, if any */
    float reflect;                 /* mirror reflectivity of the opaque part, 0..1 */
    float specular[3];
    float transmit;                /* transparency, 0..1; Fresnel splits it */
    float ior;                     /* index of refraction (transparent materials) */
    int32_t texture;               /* index into scene.textures, or -1 */
    float pad[2];
};

enum texture_kind {
    TEXTURE_IMAGE = 0,   /* RGBA8 texels in main memory */
    TEXTURE_CHECKER = 1, /* computed from uv, no memory read */
};

/* A texture (64 bytes). Image texels are RGBA8, row-major, top row first,
 * sampled bilinearly with wrap-around. */
struct texture {
    _Alignas(16) uint32_t kind; /* enum texture_kind */
    uint32_t width, height;
    uint32_t pad0;
    ea_t texels;        /* TEXTURE_IMAGE: width * height * 4 bytes */
    float scale;        /* TEXTURE_CHECKER: squares per unit of uv */
    float color_a[3];   /* TEXTURE_CHECKER: the two colours (linear RGB) */
    float color_b[3];
    float pad1[3];
};

/* A point light (32 bytes). */
struct light {
    _Alignas(16) float pos[3];
    uint32_t casts_shadows;
    float color[3]; /* intensity per channel, no fall-off */
    float pad;
};

/* A pinhole camera, right-handed: image right is forward x up. */
struct camera {
    float eye[3], target[3], up[3];
    float fov_y_deg; /* vertical field of view */
};

/* Most texels one image texture may have (256 MB of RGBA8); a texture file
 * is measured by its header and refused above this before it is decoded. */
#define SCENE_MAX_TEXELS ((uint64_t)1 << 26)

/* Largest checker texture scale (squares per unit of uv). */
#define SCENE_MAX_CHECKER_SCALE 1e6f

/* How a mesh file is imported (scenes/import.c); zero fields mean the defaults. */
struct scene_load_desc {
    double import_timeout_s;   /* the importer's time limit; 0: SCENE_IMPORT_TIMEOUT_S, plus
                                  SCENE_IMPORT_TIMEOUT_S_PER_MB for each MB of the file */
    uint32_t import_memory_mb; /* its resident-memory limit; 0: half the machine's memory */
    bool allow_outside_files;  /* read textures and other files the mesh names outside its folder */
    bool in_process;           /* import in this process, not a child: the fuzzer's way (it
                                  must see the import's coverage and crashes), and a way to
                                  measure what the child costs */
};

/* Default time limit of a mesh import, in seconds, and what each MB of the
 * file adds to it: an honest import of a big file stays well inside the
 * limit (results/notes/measurements.md) and a small file that hangs is
 * stopped after half a minute. */
#define SCENE_IMPORT_TIMEOUT_S 30.0
#define SCENE_IMPORT_TIMEOUT_S_PER_MB 1.0

/* How a scene was imported (all zero for built-in scenes). */
struct scene_import {
    bool sandboxed;          /* imported in a child process */
    double total_ms;         /* from the request to the scene in this process */
    double importer_ms;      /* of which the import itself (Assimp, textures) took */
    uint64_t peak_rss_bytes; /* the child's peak resident memory (0 in process) */
    uint64_t transfer_bytes; /* the scene as handed back from the child */
};

/* Parameters of a scene specification "name:key=value,...". */
struct scene_params {
    uint32_t tris;  /* target triangle count; 0: the scene's default */
    int shadows;    /* -1: the scene's default; 0 off; 1 on */
};

struct scene {
    char name[256];            /* built-in name, or the file's path */
    uint32_t ntris, nmaterials, ntextures, nlights;
    struct scene_tri *tris;        /* ntris */
    struct scene_shading *shading; /* ntris, 16-byte aligned */
    struct material *materials;    /* nmaterials, 64 KiB aligned (see scene.c) */
    struct texture *textures;      /* ntextures, 64 KiB aligned */
    struct light lights[SCENE_MAX_LIGHTS];
    float ambient[3];
    float background[3];           /* colour of rays that leave the scene */
    struct camera camera;
    float bounds_lo[3], bounds_hi[3]; /* of all triangles; set by scene_finalize */
    unsigned effects;              /* enum scene_effect bits; set by scene_finalize */
    struct scene_import import;    /* mesh files: how the import went */
    /* builder state */
    uint32_t cap_tris, cap_materials, cap_textures;
    uint8_t **texel_blocks;        /* owned texel storage, one per texture */
};

/* A built-in scene. */
struct scene_builtin {
    const char *name;
    const char *summary;
    uint32_t default_tris;
    enum err_status (*make)(const struct scene_params *, struct scene **, struct err *);
};

/* The built-in scenes, in a fixed order; *count receives their number. */
const struct scene_builtin *scene_builtins(unsigned *count);

/* Loads "spherebox", "eye:tris=200000,shadows=1", or a mesh file's path
 * (imported as desc says; NULL: the defaults). */
enum err_status scene_load(const char *spec, const struct scene_load_desc *desc,
                           struct scene **out, struct err *e);

/* Parses "key=value,..." into *p (defaults first). */
enum err_status scene_parse_params(const char *text, struct scene_params *p, struct err *e);

/* An empty scene named name, with a default camera, white ambient 0.1 and a black background. */
struct scene *scene_new(const char *name);

/* Makes room for n more triangles. */
enum err_status scene_reserve(struct scene *s, uint32_t n, struct err *e);

/* Adds a material; returns its index, or -1 (error in *e). */
int32_t scene_add_material(struct scene *s, const struct material *m, struct err *e);

/* Adds an image texture (copies width*height RGBA8 texels); returns its index or -1. */
int32_t scene_add_texture_image(struct scene *s, uint32_t width, uint32_t height,
                                const uint8_t *rgba, struct err *e);

/* Adds a procedural checker texture; returns its index or -1. */
int32_t scene_add_texture_checker(struct scene *s, float scale, const float a[3],
                                  const float b[3], struct err *e);

/* Adds a triangle. n (vertex normals) and uv may be NULL. */
enum err_status scene_add_triangle(struct scene *s, const float v[3][3], const float n[3][3],
                                   const float uv[3][2], uint32_t material, struct err *e);

/* Adds a point light. */
enum err_status scene_add_light(struct scene *s, const float pos[3], const float color[3],
                                int casts_shadows, struct err *e);

/* Validates and seals the scene: every coordinate finite, every index valid,
 * materials, textures, lights, ambient light, background and camera usable
 * by shading; computes bounds, geometric normals and effects. */
enum err_status scene_finalize(struct scene *s, struct err *e);

/* Whether a camera can make rays: finite, its eye apart from its target,
 * its up not along its view, a field of view in (0, 180) degrees. */
bool scene_camera_valid(const struct camera *c);

/* A camera looking at the scene's bounds from the front (the +z side looking
 * towards -z, y up: the OpenGL convention), for meshes that bring none. */
enum err_status scene_default_camera(struct scene *s, struct err *e);

/* A light above and behind the default camera, for meshes that bring none.
 * Both are ERR_INPUT when the place they need is beyond float range. */
enum err_status scene_default_light(struct scene *s, struct err *e);

/* Bytes of main memory the scene occupies. */
/* The diagonal of the scene's bounds (after scene_finalize): the scale the
 * scaled secondary-ray offset adds to |P|. */
float scene_extent(const struct scene *s);

uint64_t scene_bytes(const struct scene *s);

/* A 64-bit hash of every byte that describes the scene (determinism tests). */
uint64_t scene_hash(const struct scene *s);

/* Writes the names of the effects in bits as "reflection,refraction" (or "none"). */
void scene_effects_text(unsigned bits, char *out, unsigned size);

void scene_free(struct scene *s);

/* The procedural scenes (scenes/spherebox.c, eye.c, forest.c). */
enum err_status scene_make_spherebox(const struct scene_params *, struct scene **, struct err *);
enum err_status scene_make_eye(const struct scene_params *, struct scene **, struct err *);
enum err_status scene_make_forest(const struct scene_params *, struct scene **, struct err *);

/* Loads a mesh file through Assimp, with its materials and textures
 * (scenes/mesh.c), in a child process under desc's time and memory limits
 * (scenes/import.c): a crash, hang or abort of the importer is an
 * ERR_INPUT that names the file and what happened. desc NULL: the defaults. */
enum err_status scene_load_mesh(const char *path, const struct scene_params *params,
                                const struct scene_load_desc *desc, struct scene **out,
                                struct err *e);

#endif
