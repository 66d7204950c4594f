/* The 4-wide SIMD layer of the emulated Cell runtime: the SPU's vector
 * operations (spu_splats, spu_add, spu_madd, spu_cmpgt, spu_sel, spu_shuffle,
 * spu_rlqwbyte, spu_orx, spu_extract, ...) as the paper's kernels use them
 * (Listing 1, the grid DDA), over SSE or over plain C.
 *
 *   default                 cell/simd_sse.h: SSE4.1 if __SSE4_1__ (the default
 *                           -march=x86-64-v2), else SSE2 (make ARCH=x86-64)
 *   CELLRT_SIMD_SCALAR      cell/simd_scalar.h: a loop per lane (make SIMD=scalar)
 *
 * CELLRT_SIMD_IMPL names the one in use ("sse4.1", "sse2", "scalar") for the
 * provenance of results. Both implementations give bitwise the same results
 * for every input, NaN, ±Inf, -0 and denormals included, except that a NaN
 * result may carry a different payload or sign (it is NaN in both). That
 * holds under the default floating-point environment (round to nearest, no
 * flush-to-zero or denormals-are-zero) and without FMA contraction (the
 * build uses -ffp-contract=off); tests/test_simd.c holds one against the other.
 *
 * Types (16-byte aligned; members are private, convert with the casts below):
 *   v4f  4 x float        v4i  4 x int32        v4b  4 x lane mask (true = all
 *   ones, false = zero; every v4b producer gives whole lanes, which is what
 *   lets select use blendv on SSE4.1).
 * Lane 0 is the lowest address, the first argument of *_set, and bit 0 of
 * v4b_movemask (the SPU's "preferred slot" is element 0 too).
 *
 * Where SSE and naive C differ, the semantics are SSE's, in both builds:
 *   v4f_min(a, b) = a < b ? a : b, v4f_max(a, b) = a > b ? a : b: the SECOND
 *     operand when either is NaN or both are zero (min(+0, -0) = -0,
 *     min(-0, +0) = +0, min(NaN, 1) = 1, min(1, NaN) = NaN). Put the value that
 *     must win on NaN second: v4f_min(t, tmax) keeps tmax for a NaN t.
 *   v4f_to_v4i truncates toward zero; NaN, ±Inf and anything outside
 *     [-2^31, 2^31) give INT32_MIN (0x80000000), as cvttps2dq does.
 *   Ordered compares (lt le gt ge eq) are false when either lane is NaN;
 *     neq is true then. eq(+0, -0) is true.
 *   madd/msub/nmsub round twice (multiply, then add); there is no FMA.
 *   div and sqrt are correctly rounded; there is no rcp/rsqrt estimate (the
 *     scalar twin could not reproduce one).
 *   Integer arithmetic wraps (two's complement); shifts take a count 0..31,
 *     and 32..255 give 0 (sll, srl) or the sign in every bit (sra), as SSE does.
 *
 * ---- v4f ------------------------------------------------------------------
 * v4f_set(a,b,c,d)          {a, b, c, d}
 * v4f_splat(x)              {x, x, x, x}                      (spu_splats)
 * v4f_zero()                {+0, +0, +0, +0}
 * v4f_load(p) / v4f_store(p, v)     16-byte aligned; misalignment faults (SSE)
 *                           or asserts (scalar)
 * v4f_loadu(p) / v4f_storeu(p, v)   any alignment
 * v4f_add/sub/mul/div(a, b) lane-wise, IEEE single
 * v4f_madd(a, b, c)         a*b + c                           (spu_madd)
 * v4f_msub(a, b, c)         a*b - c                           (spu_msub)
 * v4f_nmsub(a, b, c)        c - a*b  (zero results are +0, unlike the SPU's
 *                           -(a*b - c))
 * v4f_min(a, b) / v4f_max   SSE rule above
 * v4f_clamp(x, lo, hi)      min(max(x, lo), hi): NaN x gives lo; lo > hi gives hi
 * v4f_abs(a) / v4f_neg(a)   clear / flip the sign bit (NaN and 0 included)
 * v4f_sqrt(a)               correctly rounded; sqrt(-0) = -0, sqrt(<0) = NaN
 * v4f_floor(a)              floorf per lane: floor(-0) = -0, floor(-0.5) = -1,
 *                           ±Inf and NaN unchanged
 * v4f_lt/le/gt/ge/eq/neq(a, b) -> v4b   compare (NaN rule above)
 * v4f_isnan(a) -> v4b       any NaN
 * v4f_isfinite(a) -> v4b    not Inf and not NaN
 * v4f_signbit(a) -> v4b     sign bit set: true for -0, -Inf, negative NaN
 * v4f_select(m, t, f)       m ? t : f per lane, bits copied    (spu_sel(f, t, m))
 * v4f_and/or/xor(a, b)      bitwise
 * v4f_andnot(a, b)          a & ~b (SPU spu_andc; NOT _mm_andnot_ps's ~a & b)
 * v4f_xorsign(a, b)         a with its sign flipped where b's sign bit is set
 * v4f_extract(v, lane)      lane & 3 of v, as a float           (spu_extract)
 * v4f_insert(v, lane, x)    v with lane & 3 set to x            (spu_insert)
 * v4f_shuffle(a, i0,i1,i2,i3)       macro: {a[i0], a[i1], a[i2], a[i3]}, indices
 *                           integer constants (they are masked with & 3)
 * v4f_shuffle2(a, b, i0,i1, j0,j1)  macro: {a[i0], a[i1], b[j0], b[j1]}
 * v4f_unpacklo(a, b)        {a0, b0, a1, b1}
 * v4f_unpackhi(a, b)        {a2, b2, a3, b3}
 * v4f_transpose(&r0, &r1, &r2, &r3) 4x4 transpose in place (AoS <-> SoA)
 * v4f_rot1/rot2/rot3(a)     macros: lane i takes lane (i+k) & 3, so rot1(a) =
 *                           {a1, a2, a3, a0} = spu_rlqwbyte(a, 4*k)
 * v4f_rotxyz1(a)            macro: {a1, a2, a0, a3} (the paper's rot3_1: x,y,z
 *                           rotated, lane 3 kept)
 * v4f_rotxyz2(a)            macro: {a2, a0, a1, a3} (the paper's rot3_2)
 * v4f_hmin(v) -> float      min(min(v0, v2), min(v1, v3)) with the SSE rule
 *                           (the tree is part of the contract: it decides which
 *                           zero or NaN wins). No NaN lanes: the smallest lane.
 * v4f_hmax(v) -> float      max(max(v0, v2), max(v1, v3))
 * v4f_argmin(v) -> int      lowest lane i with v[i] == hmin(v); when hmin(v) is
 *                           NaN, the lowest NaN lane. Always 0..3. For the
 *                           nearest hit: select misses to +Inf first.
 * v4f_argmax(v) -> int      the same for hmax
 * v4f_as_v4i(a)             same bits as int32
 * v4f_to_v4i(a)             truncate; NaN/out-of-range -> INT32_MIN
 * v4f_floor_v4i(a)          to_v4i(floor(a)): floor to int32 (cell indices);
 *                           NaN/out-of-range -> INT32_MIN (clamp afterwards with
 *                           v4i_clamp, or clamp the float first)
 *
 * ---- v4i ------------------------------------------------------------------
 * v4i_set(a,b,c,d) / v4i_splat(x) / v4i_zero()
 * v4i_from_bytes(x)         {x & 255, x >> 8 & 255, x >> 16 & 255, x >> 24}: the
 *                           bytes of x, little end first, zero-extended
 * v4i_load(p) / v4i_store(p, v)     16-byte aligned int32_t[4]
 * v4i_loadu(p) / v4i_storeu(p, v)   any alignment
 * v4i_add/sub(a, b)         wrapping
 * v4i_mullo(a, b)           low 32 bits of the product (wrapping)
 * v4i_min/max(a, b)         signed
 * v4i_clamp(x, lo, hi)      min(max(x, lo), hi)
 * v4i_and/or/xor(a, b)      bitwise;  v4i_andnot(a, b) = a & ~b
 * v4i_sll/srl/sra(a, n)     shift every lane by the same count n (0..31; see above)
 * v4i_eq/neq/lt/le/gt/ge(a, b) -> v4b   signed compares
 * v4i_select(m, t, f)       m ? t : f per lane
 * v4i_extract(v, lane) / v4i_insert(v, lane, x)
 * v4i_shuffle(a, i0,i1,i2,i3), v4i_rot1/rot2/rot3, v4i_rotxyz1/rotxyz2   macros,
 *                           as for v4f
 * v4i_orx(a)                a0|a1|a2|a3 in EVERY lane (spu_orx leaves it in
 *                           lane 0 and zeroes the rest; lane 0 agrees)
 * v4i_hsum(a) -> int32_t    a0+a1+a2+a3, wrapping (e.g. a cell's linear index
 *                           from v4i_mullo(cell, strides))
 * v4i_as_v4f(a)             same bits as float
 * v4i_to_v4f(a)             nearest float, ties to even (exact below 2^24)
 *
 * ---- v4b ------------------------------------------------------------------
 * v4b_true() / v4b_false()
 * v4b_from_movemask(bits)   lane i = bit i of bits (inverse of movemask)
 * v4b_and/or/xor(a, b), v4b_andnot(a, b) = a && !b, v4b_not(a)
 * v4b_select(m, t, f)       m ? t : f per lane
 * v4b_movemask(a) -> int    bit i = lane i (0..15)
 * v4b_any/all/none(a) -> bool
 * v4b_count(a) -> int       number of true lanes
 * v4b_extract(a, lane) -> bool
 * v4b_as_v4f(a) / v4b_as_v4i(a)     the mask bits (as int: -1 or 0), e.g. for
 *                           the paper's spu_and(step, compare)
 *
 * ---- idioms ---------------------------------------------------------------
 * Listing 1's step (x, y, z in lanes 0..2; lane 3 compares with itself and is
 * never chosen; ties of all three pick no lane, as in the paper's code):
 *     v4b m = v4b_and(v4f_le(tmax, v4f_rotxyz1(tmax)), v4f_lt(tmax, v4f_rotxyz2(tmax)));
 *     cell  = v4i_add(cell, v4i_and(step, v4b_as_v4i(m)));
 *     tmax  = v4f_add(tmax, v4f_select(m, tdelta, v4f_zero()));
 *     out   = v4b_any(v4i_eq(cell, just_out));
 * Nearest of 4 triangle hits:
 *     v4f t = v4f_select(hit, t_hit, v4f_splat(INFINITY));
 *     int k = v4f_argmin(t);  float t_near = v4f_hmin(t);
 * Cell index of a point p (x, y, z lanes), clamped to the grid:
 *     v4i c = v4i_clamp(v4f_floor_v4i(v4f_mul(v4f_sub(p, lo), inv_cell)),
 *                       v4i_zero(), v4i_sub(res, v4i_splat(1)));
 *
 * Everything is static inline and keeps no state. */
#ifndef CELLRT_SIMD_H
#define CELLRT_SIMD_H

#ifdef CELLRT_SIMD_SCALAR
#include "cell/simd_scalar.h"
#else
#include "cell/simd_sse.h"
#endif

#endif
