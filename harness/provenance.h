/* Where a result came from: commit, compiler, flags, CPU, time. Every file
 * written to results/ carries it, so a number can be traced back to the
 * build and the machine that made it (docs/ARCHITECTURE.md, "Result JSON"). */
#ifndef CELLRT_PROVENANCE_H
#define CELLRT_PROVENANCE_H

#include <stdbool.h>

/* The facts, as strings owned by the module (valid for the program's life). */
struct provenance {
    const char *commit;   /* git describe --always --dirty at build time (+ a checksum of
                             the changes when dirty) */
    const char *compiler; /* compiler name and version */
    const char *flags;    /* C compiler flags of this build */
    const char *simd;     /* "sse4.1", "sse2" or "scalar"; wide builds add their packets' */
    char cpu[128];        /* model name from /proc/cpuinfo */
    unsigned cores;       /* online cores */
    char date[32];        /* UTC, ISO 8601 */
};

/* Fills *p for this binary on this machine, now. */
void provenance_get(struct provenance *p);

/* The lanes of this build's packet vector (cell/simdw.h: 4, 8 or 16; what
 * the compiler was allowed, SIMD= or ARCH=/NATIVE=), and whether its SIMD
 * layers are the scalar twins (SIMD=scalar). */
unsigned provenance_packet_lanes(void);
bool provenance_scalar(void);

/* Embree's name of the instruction set that matches lanes (4: "sse4.2",
 * 8: "avx2", 16: "avx512"), what bench and figures hold Embree to when
 * they compare it at our width; this build's own when lanes is 0 ("sse2"
 * for the scalar twins). */
const char *provenance_embree_isa(unsigned lanes);

/* One line for the head of CSV files and reports ("# commit ... cpu ..."). */
void provenance_line(const struct provenance *p, char *out, unsigned size);

#endif
