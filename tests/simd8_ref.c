/* The scalar twin of the 8-wide layer as functions over arrays (ref8_<op>),
 * so that tests/test_simd8.c, compiled against the build's implementation,
 * can call both on the same inputs. The Makefile compiles this file with
 * CELLRT_SIMD_SCALAR in every build. */
#ifndef CELLRT_SIMD_SCALAR
#error "tests/simd8_ref.c must be compiled with -DCELLRT_SIMD_SCALAR (see the Makefile)"
#endif

#include "tests/simd8_ops.h"

const char *ref8_impl(void);
const char *ref8_impl(void) { return CELLRT_SIMD8_IMPL; }

#define SW_PFX ref8_
SIMD8_ALL(SWD)
