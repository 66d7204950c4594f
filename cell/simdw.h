/* The build's packet vector (ours): code written once for any width names
 * vwf, vwi, vwb and their operations, and gets the widest vector the build
 * has instructions for:
 *
 *   SIMD=avx512 (AVX-512 F, DQ) v16f, v16i, v16b (cell/simd16.h)   VW_LANES 16
 *   SIMD=avx2 (__AVX2__)        v8f, v8i, v8b (cell/simd8.h)       VW_LANES 8
 *   otherwise                   v4f, v4i, v4b (cell/simd.h)        VW_LANES 4
 *
 * The semantics are the same at every width, lane for lane (cell/simd.h,
 * cell/simd8.h, cell/simd16.h), so a tracer written over vw gives bitwise
 * the same results at any width. The width follows what the compiler may
 * use, so make NATIVE=1 or ARCH= widen it too (provenance_packet_lanes()
 * tells). A build forced to the scalar twins (CELLRT_SIMD_SCALAR)
 * stays at 4: the wide twins are loops per lane and would only be slower.
 * VW_IMPL names the width for provenance. Only the operations a tracer uses
 * are named here; add one beside its 4-, 8- and 16-wide definitions. */
#ifndef CELLRT_SIMDW_H
#define CELLRT_SIMDW_H

#include "cell/simd.h"

#if defined(__AVX512F__) && defined(__AVX512DQ__) && !defined(CELLRT_SIMD_SCALAR)
#include "cell/simd16.h"
#define VW_LANES 16
#define VW_(name) v16##name
#elif defined(__AVX2__) && !defined(CELLRT_SIMD_SCALAR)
#include "cell/simd8.h"
#define VW_LANES 8
#define VW_(name) v8##name
#else
#define VW_LANES 4
#define VW_(name) v4##name
#endif

/* Lanes as a bit mask of one vector (VW_LANES bits). */
#define VW_MASK ((1u << VW_LANES) - 1u)

typedef VW_(f) vwf;
typedef VW_(i) vwi;
typedef VW_(b) vwb;

#define vwf_splat VW_(f_splat)
#define vwf_zero VW_(f_zero)
#define vwf_load VW_(f_load)
#define vwf_store VW_(f_store)
#define vwf_add VW_(f_add)
#define vwf_sub VW_(f_sub)
#define vwf_mul VW_(f_mul)
#define vwf_div VW_(f_div)
#define vwf_madd VW_(f_madd)
#define vwf_msub VW_(f_msub)
#define vwf_nmsub VW_(f_nmsub)
#define vwf_min VW_(f_min)
#define vwf_max VW_(f_max)
#define vwf_abs VW_(f_abs)
#define vwf_lt VW_(f_lt)
#define vwf_le VW_(f_le)
#define vwf_gt VW_(f_gt)
#define vwf_ge VW_(f_ge)
#define vwf_neq VW_(f_neq)
#define vwf_signbit VW_(f_signbit)
#define vwf_select VW_(f_select)
#define vwf_and VW_(f_and)
#define vwf_xor VW_(f_xor)
#define vwf_extract VW_(f_extract)

#define vwi_splat VW_(i_splat)
#define vwi_load VW_(i_load)
#define vwi_store VW_(i_store)
#define vwi_eq VW_(i_eq)
#define vwi_neq VW_(i_neq)
#define vwi_select VW_(i_select)

#define vwb_false VW_(b_false)
#define vwb_from_movemask VW_(b_from_movemask)
#define vwb_movemask VW_(b_movemask)
#define vwb_and VW_(b_and)
#define vwb_or VW_(b_or)
#define vwb_not VW_(b_not)
#define vwb_any VW_(b_any)
#define vwb_count VW_(b_count)

/* The one name that carries the width twice. */
#if VW_LANES == 16
#define vwf_as_vwi v16f_as_v16i
#define VW_IMPL "16-wide " CELLRT_SIMD16_IMPL
#elif VW_LANES == 8
#define vwf_as_vwi v8f_as_v8i
#define VW_IMPL "8-wide " CELLRT_SIMD8_IMPL
#else
#define vwf_as_vwi v4f_as_v4i
#define VW_IMPL "4-wide"
#endif

#endif
