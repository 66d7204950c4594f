/* The 8-wide SIMD layer (ours, beyond the SPU's 128-bit registers): the
 * v4 operations of cell/simd.h that the tracers' packet tests and pipeline
 * steps use, over 8 lanes, for a build with AVX2 (make SIMD=avx2). One
 * 256-bit register holds the grid pipeline's 8 rays lane for lane, or 8
 * triangles of a packet test.
 *
 *   __AVX2__ and not CELLRT_SIMD_SCALAR   cell/simd8_avx2.h ("avx2")
 *   otherwise                             cell/simd8_scalar.h ("scalar"): a
 *                                         loop per lane, the twin
 *
 * CELLRT_SIMD8_IMPL names the one in use. The semantics are cell/simd.h's,
 * lane for lane: SSE's min/max rule (the second operand on NaN and on two
 * zeros), truncating conversion with INT32_MIN for NaN and out of range,
 * ordered compares false on NaN (neq true), madd/msub/nmsub rounded twice
 * (no FMA: the build keeps -ffp-contract=off, and AVX2 builds do not use
 * the FMA instructions), correctly rounded div and sqrt, wrapping integer
 * arithmetic, shifts by 32 or more giving 0 (sll, srl) or the sign (sra).
 * Both implementations give bitwise the same results for every input (NaN
 * payloads excepted); tests/test_simd8.c holds one against the other.
 *
 * Types (32-byte aligned; members private):
 *   v8f  8 x float    v8i  8 x int32    v8b  8 x lane mask (all ones or zero)
 * Lane 0 is the lowest address and bit 0 of v8b_movemask.
 *
 * ---- v8f ----
 * v8f_splat(x), v8f_zero(), v8f_load(p) (32-byte aligned), v8f_loadu(p),
 * v8f_store(p, v), v8f_storeu(p, v), v8f_from_v4f(lo, hi), v8f_lo(v),
 * v8f_hi(v) (lanes 0..3 and 4..7 as v4f)
 * v8f_add/sub/mul/div, v8f_madd(a, b, c) = a*b + c, v8f_msub = a*b - c,
 * v8f_nmsub = c - a*b, v8f_min/max (SSE rule), v8f_abs, v8f_neg, v8f_sqrt,
 * v8f_floor
 * v8f_lt/le/gt/ge/eq/neq -> v8b, v8f_isnan, v8f_signbit
 * v8f_select(m, t, f), v8f_and/or/xor, v8f_andnot(a, b) = a & ~b,
 * v8f_xorsign(a, b)
 * v8f_extract(v, lane) (lane & 7), v8f_hmin(v) = v4f_hmin(v4f_min(lo, hi))
 * (the tree is part of the contract: it decides which zero or NaN wins),
 * v8f_argmin(v) (the lowest lane equal to hmin; the lowest NaN lane if hmin
 * is NaN; always 0..7)
 * v8f_as_v8i, v8f_to_v8i (truncate), v8f_floor_v8i
 * ---- v8i ----
 * v8i_splat, v8i_zero, v8i_load/loadu/store/storeu, v8i_from_v4i(lo, hi),
 * v8i_lo(v), v8i_hi(v), v8i_add/sub/mullo,
 * v8i_min/max (signed), v8i_and/or/xor/andnot, v8i_sll/srl/sra(a, n),
 * v8i_eq/neq/lt/le/gt/ge -> v8b (signed), v8i_select, v8i_extract,
 * v8i_as_v8f, v8i_to_v8f (nearest, ties to even)
 * ---- v8b ----
 * v8b_true/false, v8b_from_movemask(bits), v8b_and/or/xor/andnot/not,
 * v8b_select, v8b_movemask (0..255), v8b_any/all/none, v8b_count,
 * v8b_extract, v8b_as_v8f, v8b_as_v8i
 *
 * Everything is static inline and keeps no state. */
#ifndef CELLRT_SIMD8_H
#define CELLRT_SIMD8_H

#include "cell/simd.h"

#if defined(__AVX2__) && !defined(CELLRT_SIMD_SCALAR)
#include "cell/simd8_avx2.h"
#else
#include "cell/simd8_scalar.h"
#endif

#endif
