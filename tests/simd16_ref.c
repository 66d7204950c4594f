/* The scalar twin of the 16-wide layer as functions over arrays
 * (ref16_<op>), so that tests/test_simd16.c, compiled against the build's
 * implementation, can call both on the same inputs. The Makefile compiles
 * this file with CELLRT_SIMD_SCALAR in every build. */
#ifndef CELLRT_SIMD_SCALAR
#error "tests/simd16_ref.c must be compiled with -DCELLRT_SIMD_SCALAR (see the Makefile)"
#endif

#include "tests/simd16_ops.h"

const char *ref16_impl(void);
const char *ref16_impl(void) { return CELLRT_SIMD16_IMPL; }

#define SW_PFX ref16_
SIMD16_ALL(SWD)
