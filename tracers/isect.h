/* The ray-triangle arithmetic every tracer shares: grid and hgrid test one
 * ray against a packet of four triangles (paper §3.6), the BIH four rays
 * of a packet against one triangle; both call the functions below, so an
 * edge hit differs between tracers only when their structures hand them
 * different triangles, never because of the test's own rounding.
 *
 * Four lanes (isect_mt4, isect_wt4: the SPU's width), eight in builds with
 * AVX2 (isect_mt8, isect_wt8, ours) and sixteen with AVX-512 (isect_mt16,
 * isect_wt16): lane i tests ray i against triangle i, either side may be
 * the same in every lane (a splat). Every width is one body
 * (tracers/isect_w.inc); isect_mtw and isect_wtw name the build's packet
 * width (cell/simdw.h). Each function returns the lanes that hit with
 * tmin < t < tbest, and their t, u (the weight of v1) and v (of v2).
 *
 * - Möller-Trumbore ("Fast, minimum storage ray/triangle intersection",
 *   1997), as in the Cell SDK's example library the paper used, over v0 and
 *   the edges e1 = v1 - v0, e2 = v2 - v0. The tests run on u, v and t
 *   before the division by the determinant (its sign folded into |det|, as
 *   Embree does), so the division is paid only when a lane hits.
 * - Watertight (Woop, Benthin and Wald, "Watertight ray/triangle
 *   intersection", JCGT 2013) over the three vertices relative to the
 *   ray's origin, already permuted so that the ray's dominant axis is z and
 *   sheared along it: the 2D edge functions then decide with the same
 *   result on both sides of a shared edge.
 *
 * A zero determinant (a ray in the triangle's plane, a degenerate or
 * padding triangle) never hits: its comparisons are false or NaN. */
#ifndef CELLRT_ISECT_H
#define CELLRT_ISECT_H

#include "cell/simdw.h"

#define ISECT_W 4
#include "tracers/isect_w.inc"
#undef ISECT_W

#if VW_LANES >= 8
#define ISECT_W 8
#include "tracers/isect_w.inc"
#undef ISECT_W
#endif

#if VW_LANES == 16
#define ISECT_W 16
#include "tracers/isect_w.inc"
#undef ISECT_W
#define vwx3 v16x3
#define isectw isect16
#define isect_mtw isect_mt16
#define isect_wtw isect_wt16
#elif VW_LANES == 8
#define vwx3 v8x3
#define isectw isect8
#define isect_mtw isect_mt8
#define isect_wtw isect_wt8
#else
#define vwx3 v4x3
#define isectw isect4
#define isect_mtw isect_mt4
#define isect_wtw isect_wt4
#endif

#endif
