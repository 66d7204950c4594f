/* The instruction-set level a build targets (2: x86-64-v2, the default; 3:
 * x86-64-v3 with AVX2, make SIMD=avx2; 4: x86-64-v4 with AVX-512, make
 * SIMD=avx512), and whether this CPU runs a level. A program built for a
 * level its CPU lacks exits 2 with a message before main (cell/isa_check.c). */
#ifndef CELLRT_ISA_CHECK_H
#define CELLRT_ISA_CHECK_H

#include <stdbool.h>

extern const int cellrt_isa_level;

/* Whether this CPU has every feature of x86-64 level `level` (2..4). */
bool cellrt_isa_supported(int level);

#endif
