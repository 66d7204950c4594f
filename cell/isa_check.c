/* The instruction sets a binary was built for, checked before anything of
 * ours runs: a binary built with make SIMD=avx2 (x86-64-v3) or SIMD=avx512
 * (x86-64-v4) on a CPU without them would die of SIGILL at its first wide
 * instruction. This file is compiled for baseline x86-64 whatever the build
 * (the Makefile adds -march=x86-64), and its constructor runs before main
 * and before C++ static initialisers (priority 101), so the check itself
 * cannot fault. The Makefile links it into every program. */
#include "cell/isa_check.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#ifndef CELLRT_ISA_LEVEL
#define CELLRT_ISA_LEVEL 2
#endif

const int cellrt_isa_level = CELLRT_ISA_LEVEL;

/* The first feature of level `level` the CPU lacks, or NULL. */
static const char *missing_feature(int level)
{
    __builtin_cpu_init();
    if (level >= 2) {
        if (!__builtin_cpu_supports("sse4.2"))
            return "sse4.2";
        if (!__builtin_cpu_supports("popcnt"))
            return "popcnt";
    }
    if (level >= 3) {
        if (!__builtin_cpu_supports("avx2"))
            return "avx2";
        if (!__builtin_cpu_supports("fma"))
            return "fma";
        if (!__builtin_cpu_supports("bmi2"))
            return "bmi2";
    }
    if (level >= 4) {
        if (!__builtin_cpu_supports("avx512f"))
            return "avx512f";
        if (!__builtin_cpu_supports("avx512bw"))
            return "avx512bw";
        if (!__builtin_cpu_supports("avx512dq"))
            return "avx512dq";
        if (!__builtin_cpu_supports("avx512vl"))
            return "avx512vl";
    }
    return NULL;
}

bool cellrt_isa_supported(int level) { return missing_feature(level) == NULL; }

__attribute__((constructor(101))) static void check_isa(void)
{
    const char *missing = missing_feature(CELLRT_ISA_LEVEL);
    /* For the tests: a CPU that lacks this feature, as far as the check goes
     * (the failure path cannot be reached on a CPU that has everything). */
    const char *pretend = getenv("CELLRT_ISA_PRETEND_LACKING");
    if (!missing && pretend && *pretend)
        missing = pretend;
    if (!missing)
        return;
    static const char *const make[] = {"", "", "the default build", "make SIMD=avx2",
                                       "make SIMD=avx512"};
    fprintf(stderr,
            "cellrt: this binary was built for x86-64-v%d (%s), and this CPU lacks %s; "
            "rebuild it with a narrower SIMD= (plain make builds x86-64-v2)\n",
            CELLRT_ISA_LEVEL, make[CELLRT_ISA_LEVEL], missing);
    _exit(2);
}
