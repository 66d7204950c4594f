/* What both fuzz targets do with a scene that loaded: build every tracer
 * of ours over it and render a tiny image with each, so that the builds
 * and the traversal meet whatever the input made of the scene. Errors are
 * answers (a build may refuse a scene); only a crash, a hang, a sanitizer
 * report or a leak is a finding. */
#ifndef CELLRT_TESTS_FUZZ_COMMON_H
#define CELLRT_TESTS_FUZZ_COMMON_H

#include <stdint.h>

struct scene;

/* Builds grid, hgrid or bih over s (which: 0, 1, 2; 3 is all three) under
 * options picked by the bits of opt (watertight, grid resolution, sub-grid
 * threshold, leaf size, cell boxes, block skipping) and renders 8x8 pixels
 * with each, recursion depth depth. */
void fuzz_build_and_render(const struct scene *s, unsigned which, uint8_t opt, unsigned depth);

#endif
