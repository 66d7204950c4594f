/* A brute-force oracle: the nearest hit of one ray over every triangle of
 * a scene, in double precision, and whether float rounding in a tracer
 * could give another answer (then the caller skips the ray and counts it).
 * Used by the grid tests and by rtbench hardcases (harness/hardcases.c),
 * whose extreme rays and degenerate triangles Embree cannot referee. */
#ifndef CELLRT_HARNESS_BRUTE_H
#define CELLRT_HARNESS_BRUTE_H

#include <stdbool.h>

#include "scenes/scene.h"
#include "tracers/shade.h"

/* The brute-force answer for one ray, and whether rounding could change it. */
struct brute_expect {
    struct hit h;
    bool ambiguous;
};

/* True for a triangle of exactly zero area (never hit). */
bool brute_degenerate(const struct scene_tri *t);

/* The nearest hit of r over every triangle of s (any hit for a shadow ray). */
struct brute_expect brute_nearest(const struct scene *s, const struct ray *r);

#endif
