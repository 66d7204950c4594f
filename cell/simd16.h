/* The 16-wide SIMD layer (ours, beyond the SPU's 128-bit registers): the
 * operations the packet tracers use (cell/simdw.h), over 16 lanes, for a
 * build with AVX-512 (make SIMD=avx512). One 512-bit register holds the
 * BIH's whole 4x4 packet.
 *
 *   AVX-512 F and DQ, not CELLRT_SIMD_SCALAR   cell/simd16_avx512.h ("avx512")
 *   otherwise                                  cell/simd16_scalar.h ("scalar"):
 *                                              two 8-wide halves, the twin
 *
 * CELLRT_SIMD16_IMPL names the one in use. The semantics are cell/simd8.h's,
 * lane for lane (SSE's min/max rule, ordered compares false on NaN and neq
 * true, madd/msub/nmsub rounded twice with no FMA, correctly rounded div,
 * wrapping integer arithmetic); both implementations give bitwise the same
 * results for every input (NaN payloads excepted), which tests/test_simd16.c
 * checks.
 *
 * Types (members private; load and store need 64-byte aligned memory in
 * both implementations, the AVX-512 types are 64-byte aligned):
 *   v16f  16 x float   v16i  16 x int32   v16b  16 x lane mask
 * Lane 0 is the lowest address and bit 0 of v16b_movemask.
 *
 * ---- v16f ----
 * v16f_splat(x), v16f_zero(), v16f_load(p) (64-byte aligned), v16f_loadu(p),
 * v16f_store(p, v), v16f_storeu(p, v), v16f_from_v8f(lo, hi), v16f_lo(v),
 * v16f_hi(v) (lanes 0..7 and 8..15 as v8f)
 * v16f_add/sub/mul/div, v16f_madd(a, b, c) = a*b + c, v16f_msub = a*b - c,
 * v16f_nmsub = c - a*b, v16f_min/max (SSE rule), v16f_abs, v16f_neg
 * v16f_lt/le/gt/ge/eq/neq -> v16b, v16f_signbit
 * v16f_select(m, t, f), v16f_and/or/xor, v16f_extract(v, lane) (lane & 15),
 * v16f_as_v16i
 * ---- v16i ----
 * v16i_splat, v16i_zero, v16i_load/loadu/store/storeu, v16i_add/sub,
 * v16i_and/or/xor, v16i_eq/neq -> v16b, v16i_select, v16i_extract,
 * v16i_as_v16f
 * ---- v16b ----
 * v16b_true/false, v16b_from_movemask(bits), v16b_and/or/xor/andnot/not,
 * v16b_movemask (0..65535), v16b_any/all/none, v16b_count, v16b_extract
 *
 * Everything is static inline and keeps no state. */
#ifndef CELLRT_SIMD16_H
#define CELLRT_SIMD16_H

#include "cell/simd8.h"

#if defined(__AVX512F__) && defined(__AVX512DQ__) && !defined(CELLRT_SIMD_SCALAR)
#include "cell/simd16_avx512.h"
#else
#include "cell/simd16_scalar.h"
#endif

#endif
