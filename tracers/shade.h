/* Shading, written once and used by every tracer (so images differ only where the tracers differ).
 *
 * Phong shading with point lights, textures, mirror reflection, refraction
 * (Snell's law, total internal reflection, Schlick's Fresnel weight) and
 * optional shadow rays, all iterative: a ray carries its pixel and weight,
 * and shade_result() turns its nearest hit into a contribution to that pixel
 * plus the rays it spawns, which go back into the tracer's own ray flow
 * (a ring buffer for the grid tracers, regrouped packets for the BIH tracer,
 * a stack for the Embree reference). Only the effects the scene declares are
 * simulated: a scene without transparent materials never reaches the
 * refraction code.
 *
 * Pixels accumulate in 16.16 fixed point, so the sum of a pixel's
 * contributions is exact and independent of the order in which a tracer
 * finishes its rays: images are bit-identical across tile shapes and worker
 * counts.
 *
 * Materials and textures are read through the context: through the worker's
 * software cache for programs on the Cell runtime, straight from main memory
 * for host-side tracers. */
#ifndef CELLRT_SHADE_H
#define CELLRT_SHADE_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cell/counters.h"
#include "cell/ea.h"
#include "scenes/scene.h"

struct spe;
struct swc;
struct tile;

enum ray_kind {
    RAY_PRIMARY = 0,
    RAY_REFLECT = 1,
    RAY_REFRACT = 2,
    RAY_SHADOW = 3, /* any hit in (tmin, tmax) occludes; the nearest is not needed */
};

/* A ray in flight (64 bytes). Directions of camera rays are unit length;
 * secondary directions are unit length up to rounding. */
struct ray {
    _Alignas(16) float org[3];
    float tmin;
    float dir[3];
    float tmax;
    float weight[3]; /* what this ray's result is multiplied by */
    uint32_t pixel;  /* index into the tile's accumulators */
    uint8_t depth;   /* 0 for camera rays; shadow rays carry their parent's */
    uint8_t kind;    /* enum ray_kind */
    uint16_t pad0;
    float user[3];   /* free for the tracer (the grid tracers keep 1 / dir here) */
};

#define HIT_NONE UINT32_MAX
#define HIT_ANY (UINT32_MAX - 1) /* a shadow ray is occluded; which triangle is not known */

/* A nearest hit: distance along the ray, barycentrics (point =
 * (1-u-v) v0 + u v1 + v v2) and the triangle, or prim == HIT_NONE. Shadow
 * rays may stop at any hit and report HIT_ANY. */
struct hit {
    float t, u, v;
    uint32_t prim;
};

/* True if r can be traced: a finite origin and direction, a direction that
 * is not zero, and 0 <= tmin <= tmax (tmax may be infinite). Tracers report
 * any other ray as a miss rather than trace it. */
static inline bool ray_valid(const struct ray *r)
{
    int nonzero = 0;
    for (int a = 0; a < 3; a++) {
        if (!isfinite(r->org[a]) || !isfinite(r->dir[a]))
            return false;
        nonzero |= r->dir[a] != 0.0f;
    }
    return nonzero && r->tmin >= 0.0f && r->tmin <= r->tmax && !isnan(r->tmax);
}

/* A pixel's accumulated colour, 16.16 fixed point per channel (16 bytes). */
struct pixel_acc {
    _Alignas(16) int32_t rgb[3];
    int32_t pad;
};

/* The defaults of struct shade_opts' zero fields: the offset epsilon of
 * each method (relative to |P| + the scene's extent, or in world units),
 * and the weight below which no ray is spawned. A ray weaker than half an
 * 8-bit step in every channel cannot change a stored 8-bit pixel by
 * itself; not spawning it keeps layered glass (the eye) from doubling its
 * rays at every surface. */
#define SHADE_OFFSET_SCALED_EPS 1e-5f
#define SHADE_OFFSET_FIXED_EPS 1e-4f
#define SHADE_DEFAULT_MIN_WEIGHT (1.0f / 512.0f)

/* Tile stores issue this many row DMAs before waiting (half the MFC queue). */
#define SHADE_STORE_BATCH 8u

/* How secondary rays leave a surface (the accuracy study compares them). */
enum offset_method {
    OFFSET_SCALED = 0, /* eps * (|P|max + scene extent): follows float precision at P */
    OFFSET_FIXED = 1,  /* eps in world units */
};

/* Shading options; zero fields mean the defaults. */
struct shade_opts {
    unsigned max_depth;        /* deepest recursion: 0 = ray casting */
    unsigned effects_off;      /* enum scene_effect bits to switch off */
    enum offset_method offset;
    float offset_eps;          /* 0: 1e-5 (scaled) or 1e-4 (fixed) */
    float min_weight;          /* rays weaker than this in every channel are not spawned; 0: the
                                  default 1/512 (half an 8-bit step); negative: spawn every ray */
};

/* How far a secondary ray starts off the surface at p, along the face
 * normal, under o (extent: the diagonal of the scene's bounds). rtbench
 * hardcases offsets its rays with it, so it measures the shader's offsets. */
float shade_offset_distance(const struct shade_opts *o, float extent, const float p[3]);

/* A camera set up for one image size: the ray through pixel (x, y) has
 * direction corner + (x + 0.5) dx + (y + 0.5) dy, normalised; y = 0 is the top row. */
struct camera_frame {
    float eye[3], corner[3], dx[3], dy[3];
};

/* What shading needs of the scene: a parameter block worker programs copy
 * into their local store. Tables stay in main memory (effective addresses). */
struct shade_scene {
    _Alignas(16) struct camera_frame cam;
    struct light lights[SCENE_MAX_LIGHTS];
    uint32_t nlights;
    uint32_t effects; /* scene's effects minus shade_opts.effects_off */
    float ambient[3];
    float background[3];
    float extent;     /* diagonal of the scene's bounds */
    uint32_t width, height;
    uint32_t ntris, nmaterials, ntextures;
    ea_t materials, textures, shading;
};

/* One traced ray and its result, for rtbench verify and bench. */
struct ray_record {
    struct ray ray;
    struct hit hit;
};

/* A growable log of ray records (host memory: harness instrumentation). */
struct ray_log {
    struct ray_record *rec;
    size_t n, cap;
    int failed; /* out of memory: the log is incomplete */
};

/* Everything shade_result needs; one per worker. */
struct shade_ctx {
    const struct shade_scene *sc;
    const struct shade_opts *opts;
    struct spe *spe;         /* NULL for host-side tracers */
    struct swc *cache;       /* materials and textures; NULL: read main memory directly */
    struct spe_counters *ctr;
    struct ray_log *log;     /* the current tile's log (frame_tile_log), NULL unless recording */
};

/* Most rays one result can spawn: reflection, refraction, one shadow ray per light. */
#define SHADE_MAX_SPAWN (2 + SCENE_MAX_LIGHTS)

/* The DMA tag shading uses for its own synchronous loads. */
#define SHADE_DMA_TAG 31u

/* Fills the parameter block for scene s at width x height under opts. */
void shade_scene_init(struct shade_scene *sc, const struct scene *s, uint32_t width,
                      uint32_t height, const struct shade_opts *opts);

/* The camera ray through pixel (x, y), accumulating into acc[pixel]. */
void shade_primary(const struct shade_ctx *ctx, uint32_t x, uint32_t y, uint32_t pixel,
                   struct ray *r);

/* Finishes ray r with its nearest hit h (h->prim == HIT_NONE for a miss):
 * adds its contribution to acc[r->pixel], writes the rays it spawns to spawn
 * (room for SHADE_MAX_SPAWN) and returns their number. rec is the hit
 * triangle's shading record, needed only when a non-shadow ray hits. Counts
 * the ray in ctx->ctr (rays, rays per depth, kinds) and logs it if asked. */
unsigned shade_result(const struct shade_ctx *ctx, const struct ray *r, const struct hit *h,
                      const struct scene_shading *rec, struct pixel_acc *acc, struct ray *spawn);

/* The shading record of triangle prim: a pointer into main memory for host
 * tracers, or a synchronous DMA into buf (local store) for worker programs. */
const struct scene_shading *shade_fetch_record(const struct shade_ctx *ctx, uint32_t prim,
                                               struct scene_shading *buf);

/* Zeroes n accumulators. */
void shade_acc_clear(struct pixel_acc *acc, uint32_t n);

/* Converts the tile's accumulators to RGBA floats, in place, and stores them
 * into the RGBA float frame (frame_w pixels per row) at the tile's place: by
 * DMA for worker programs (acc must be in local store), by copy otherwise. */
void shade_tile_store(const struct shade_ctx *ctx, const struct tile *t, struct pixel_acc *acc,
                      ea_t frame, uint32_t frame_w);

/* Appends a record to the log (marks it failed when memory runs out). */
void ray_log_push(struct ray_log *log, const struct ray *r, const struct hit *h);

/* Appends every record of src to dst and empties src. */
void ray_log_merge(struct ray_log *dst, struct ray_log *src);

void ray_log_free(struct ray_log *log);

#endif
