/* The registry of tracers, by name. Each tracer exports one const table. */
#ifndef CELLRT_REGISTRY_H
#define CELLRT_REGISTRY_H

struct tracer_ops;

/* The streamed uniform-grid tracer (tracers/grid/). */
extern const struct tracer_ops grid_tracer;

/* The same pipeline over the hierarchical grid (entry in tracers/grid/grid.c,
 * build in tracers/hgrid/). */
extern const struct tracer_ops hgrid_tracer;

/* The 4x4 packet BIH tracer, the paper's baseline (tracers/bih_packet/). */
extern const struct tracer_ops bih_tracer;

/* The Embree reference (harness/oracle.c). */
extern const struct tracer_ops embree_tracer;

/* Embree's 16-wide packets in the BIH tracer's packet flow (harness/oracle_packet.c). */
extern const struct tracer_ops embree16_tracer;

/* The tracer called name, or NULL. */
const struct tracer_ops *registry_find(const char *name);

/* Every registered tracer, in a fixed order; *count receives their number. */
const struct tracer_ops *const *registry_all(unsigned *count);

/* Writes the registered names as "grid, hgrid, bih, embree" into out. */
void registry_names(char *out, unsigned size);

#endif
