/* rtbench hardcases: numerically hard cases as a measured study (ours).
 *
 * Every case is generated deterministically (fixed seeds) and traced by
 * grid, hgrid, bih, embree and embree16, each with Moller-Trumbore and with
 * the watertight test (for Embree: its default and its robust mode). A row
 * is one point of one family on one tracer with one method: the rays
 * traced, the rays whose answer the reference cannot decide (left out of
 * the rates), the failures of the family's kinds, and ns per ray (the
 * trace's wall time over its rays, on the run's workers, build excluded).
 *
 *   escape      rays from inside a closed geosphere (shared vertices) at
 *               distances 0 .. 1e6 from the origin and scales 1e-3 .. 1e3,
 *               a third aimed exactly at a vertex or an edge; failure: no
 *               hit (and, counted apart, no hit of a random-direction
 *               ray). A point whose sphere float32 cannot hold
 *               (radius under HARDCASES_MIN_ULPS of the centre's spacing) is
 *               run and marked not representable.
 *   shared      rays aimed exactly at interior vertices and edges of a fan
 *               and of a regular mesh; failures: a miss, and a hit on a
 *               triangle that does not own the point.
 *   offset      secondary rays leaving a surface at growing distance from
 *               the origin toward a thin slab 0.01 above it, offset by the
 *               shader's own rule (scaled or fixed, over a sweep of
 *               epsilons); failures: acne (the ray hits its own surface) and
 *               leak (it does not hit the slab's near face).
 *   extreme     +-0, denormal, NaN and Inf components, tmax = inf, origins on
 *               cell, grid and sub-grid walls, rays in a face's plane and
 *               grazing ones; failure: an unclean hit (distance not in
 *               (tmin, tmax], a triangle that does not exist) or an answer
 *               unlike the double-precision reference (harness/brute.h);
 *               the slowest chunk's ns per ray against ordinary rays'.
 *   degenerate  zero-area and needle triangles, one triangle spanning the
 *               grid, 100 000 overlapping triangles in one cell, a closed
 *               sphere at scale 1e-7; failure as for extreme. */
#ifndef CELLRT_HARNESS_HARDCASES_H
#define CELLRT_HARNESS_HARDCASES_H

#include <stdbool.h>
#include <stdint.h>

#include "cell/err.h"
#include "harness/table.h"

struct ray;
struct scene;

/* A sphere is representable when its radius spans at least this many
 * float32 steps of its centre's largest coordinate. */
#define HARDCASES_MIN_ULPS 64.0

/* The slowest chunk of extreme rays may take at most this many times the
 * slowest chunk of as many ordinary rays on the same scene ("bounded
 * time": a ray that looped or crawled through the grid would show; the
 * noise of a shared machine falls on both slowest chunks alike). */
#define HARDCASES_TIME_BOUND 10.0

/* Extreme rays are traced in chunks of this many, so one slow ray shows
 * in its chunk's time. */
#define HARDCASES_CHUNK_EXTREME 4096u

struct hardcases_opts {
    bool quick;       /* fewer rays a point (the run takes well under a minute) */
    unsigned workers; /* workers of every trace (0: the machine's cores) */
    bool progress;    /* a line a point on stderr */
};

struct hardcases_row {
    const char *family, *point, *tracer, *method;
    bool ours;                /* grid, hgrid or bih (not an Embree reference) */
    bool robust;              /* watertight test, or Embree's robust mode */
    double distance, scale;   /* the point's placement (NaN where it has none) */
    const char *offset;       /* offset: scaled or fixed ("" otherwise) */
    double eps;               /* offset: its epsilon (NaN otherwise) */
    bool representable;       /* escape: float32 holds the sphere (else true) */
    uint64_t triangles, degenerate_triangles; /* of the point's scene (zero area in float32) */
    uint64_t rays, ambiguous; /* ambiguous: the reference cannot decide (offset: the primary
                                 ray missed the surface); not in the rates */
    const char *failure, *failure2; /* what failures and failures2 count */
    uint64_t failures, failures2;
    uint64_t rays2;           /* the rays failures2 is counted over (escape: the random-direction
                                 ones; extreme, degenerate: every ray; elsewhere rays -
                                 ambiguous) */
    double rate, rate2;       /* failures / (rays - ambiguous), failures2 / rays2 */
    double ns_per_ray;        /* trace wall time / rays */
    double worst_chunk_ns_per_ray; /* extreme: the slowest chunk of rays (NaN otherwise) */
    double control_ns_per_ray;     /* extreme: ordinary rays on the same scene (NaN otherwise) */
    double control_worst_chunk_ns_per_ray; /* extreme: their slowest chunk (NaN otherwise) */
    char point_text[96];      /* point's storage */
};

struct hardcases_result {
    struct hardcases_row *rows;
    unsigned n, cap;
    unsigned workers;
    uint64_t rays_a_point; /* of every family but degenerate (a tenth, a 500th with 100 000
                              triangles: its reference tests every triangle a ray) */
    double wall_s;
};

/* The escape family's distances and the offset family's (the plot places
 * points by them). */
#define HARDCASES_NESCAPE 5
extern const double hardcases_escape_distances[HARDCASES_NESCAPE];
#define HARDCASES_NOFFSET 5
/* The offset family's gap between the surface and the slab beyond it. */
#define HARDCASES_SLAB_GAP 0.01
extern const double hardcases_offset_distances[HARDCASES_NOFFSET];

/* Runs every family. */
enum err_status hardcases_run(const struct hardcases_opts *o, struct hardcases_result *r,
                              struct err *e);

void hardcases_result_free(struct hardcases_result *r);

/* The rows' columns (CSV and JSON). */
struct table hardcases_table(const struct hardcases_result *r);

/* ---- the generators, for the tests ------------------------------------ */

/* A closed geosphere (icosahedron subdivided `levels` times, every vertex
 * shared) of radius `radius` around centre, in a new scene. */
enum err_status hardcases_geosphere(const double centre[3], double radius, unsigned levels,
                                    struct scene **out, struct err *e);

/* n rays from inside the ball of radius 0.5 * radius around centre: a third
 * aimed exactly at a vertex or an edge point of s's triangles, the rest in
 * random directions. */
void hardcases_inside_rays(const struct scene *s, const double centre[3], double radius,
                           uint64_t seed, struct ray *rays, uint32_t n);

/* The box [-1, 1]^3 (12 triangles, shared vertices) with one triangle
 * inside in the plane z = 0: the scene of the extreme rays. */
enum err_status hardcases_extreme_scene(struct scene **out, struct err *e);

/* n extreme rays for hardcases_extreme_scene; in_plane[i] (may be NULL)
 * marks rays in or grazing the inner triangle's plane, whose answer float
 * rounding decides. */
void hardcases_extreme_rays(uint64_t seed, struct ray *rays, bool *in_plane, uint32_t n);

#endif
