/* Scenes and rays built by hand for the tracer tests, and helpers that
 * trace them through frame_trace and render through frame_render: shared by
 * tests/test_grid.c and tests/test_hgrid.c. Each helper fails the calling test (a Criterion
 * assertion) on any error, so a test reads as the scene and rays it is
 * about. */
#ifndef CELLRT_TESTS_FIXTURE_H
#define CELLRT_TESTS_FIXTURE_H

#include <stddef.h>
#include <stdint.h>

#include "cell/counters.h"
#include "tracers/shade.h"

struct render_opts;
struct scene;
struct tracer;
struct tracer_desc;
struct tracer_ops;

/* A new empty scene named name, with one grey material (index 0). */
struct scene *fixture_scene_begin(const char *name);

/* Adds triangle abc with material 0; returns its index. */
uint32_t fixture_tri(struct scene *s, const float a[3], const float b[3], const float c[3]);

/* Adds the 12 triangles of the box lo..hi, with its 8 vertices shared
 * exactly (a closed, watertight mesh). */
void fixture_box(struct scene *s, const float lo[3], const float hi[3]);

/* Finalizes s (bounds, ready to build). */
void fixture_scene_end(struct scene *s);

/* A ray from o along d over (tmin, tmax) of weight 1, depth 0, other fields zero. */
struct ray fixture_ray(const float o[3], const float d[3], float tmin, float tmax,
                       enum ray_kind kind);

/* Builds ops from s under desc, traces the n rays with frame_trace (JOB_TRACE)
 * on `workers` workers into hits, destroys the tracer; returns the summed
 * counters. */
struct spe_counters fixture_trace(const struct tracer_ops *ops, const struct scene *s,
                                  const struct tracer_desc *desc, const struct ray *rays,
                                  struct hit *hits, uint32_t n, unsigned workers);

/* A rendered frame: RGBA float pixels (malloc'd, the caller frees px), their
 * size in bytes, and the counters summed over the workers. */
struct fixture_image {
    float *px;
    size_t bytes;
    struct spe_counters c;
};

/* Renders s with t (built by ops) under o. */
struct fixture_image fixture_render(const struct tracer_ops *ops, struct tracer *t,
                                    const struct scene *s, const struct render_opts *o);

/* Walk-on changes only which iteration a ray's next cell is found in:
 * fails the test unless the counters of a render with walk-on (on) and
 * without it (off) show rays walking on only in the first, more exposed
 * line-load waits there (the rays that walked on loaded lines in later
 * rounds), and the same cells and sub-cells stepped, boxes tested and
 * culled, visits, packet tests and rays. */
void fixture_expect_walk_on_only(const struct spe_counters *on, const struct spe_counters *off);

#endif
