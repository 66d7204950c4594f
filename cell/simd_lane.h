/* One lane of the SIMD layers in plain C: the rules the scalar twins
 * (cell/simd_scalar.h, cell/simd8_scalar.h) apply per lane to give SSE's
 * and AVX's answers bit for bit. */
#ifndef CELLRT_SIMD_LANE_H
#define CELLRT_SIMD_LANE_H

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

/* The bits of a float: memcpy is the aliasing-safe cast and compiles to a move. */
static inline uint32_t lane_bits(float x) { uint32_t u; memcpy(&u, &x, sizeof u); return u; }
/* The float with bits u. */
static inline float lane_float(uint32_t u) { float x; memcpy(&x, &u, sizeof x); return x; }
/* minss: a < b ? a : b, so b for NaN and for two zeros. */
static inline float lane_min(float a, float b) { return a < b ? a : b; }
/* maxss: a > b ? a : b. */
static inline float lane_max(float a, float b) { return a > b ? a : b; }
/* cvttss2si: truncation in range, INT32_MIN for NaN and outside [-2^31, 2^31). */
static inline int32_t lane_cvtt(float x)
{
    if (!(x >= -2147483648.0f && x < 2147483648.0f))
        return INT32_MIN;
    return (int32_t)x;
}
/* A mask lane from a truth value. */
static inline int32_t lane_mask(bool t) { return t ? -1 : 0; }

#endif
