/* Build and render for the fuzz targets: see fuzz_common.h. */
#include "tests/fuzz/fuzz_common.h"

#include <stddef.h>

#include "harness/registry.h"
#include "scenes/scene.h"
#include "tracers/frame.h"
#include "tracers/tracer.h"

void fuzz_build_and_render(const struct scene *s, unsigned which, uint8_t opt, unsigned depth)
{
    const struct tracer_ops *const ops[] = {&grid_tracer, &hgrid_tracer, &bih_tracer};
    struct tracer_desc d = {0};
    d.watertight = opt & 1;
    d.grid_lambda = opt & 2 ? 64.0f : 0.0f;       /* many cells, or the default */
    d.grid_max_cells = opt & 4 ? 8u : 0u;         /* a handful of huge cells */
    d.hgrid_threshold = opt & 8 ? 1u : 0u;        /* sub-grids everywhere */
    d.bih_leaf_size = opt & 16 ? 1u : 0u;         /* deepest tree */
    d.no_cell_boxes = opt & 32;
    d.block_skip = opt & 64;
    struct render_opts o = {0};
    o.width = o.height = 8;
    o.tile_w = o.tile_h = 8;
    o.spe.workers = 1;
    o.shade.max_depth = depth;
    o.shade.min_weight = -1.0f; /* every ray to the depth limit */
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++) {
        if (which < 3 && i != which)
            continue;
        struct tracer *t = NULL;
        struct build_stats bs;
        struct err e = {0};
        if (ops[i]->build(s, &d, &t, &bs, &e) != ERR_OK)
            continue;
        struct render_result r;
        if (frame_render(ops[i], t, s, &o, &r, &e) == ERR_OK)
            render_result_free(&r);
        ops[i]->destroy(t);
    }
}
