/* Provenance of results: see provenance.h. CELLRT_COMMIT and CELLRT_FLAGS
 * come from the Makefile (build/commit.h and the compile line). */
#include "harness/provenance.h"

#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cell/simdw.h"
#include "commit.h"

#ifndef CELLRT_FLAGS
#define CELLRT_FLAGS "unknown"
#endif

unsigned provenance_packet_lanes(void) { return VW_LANES; }

bool provenance_scalar(void)
{
#if defined(CELLRT_SIMD_SCALAR)
    return true;
#else
    return false;
#endif
}

const char *provenance_embree_isa(unsigned lanes)
{
    if (!lanes) {
        if (provenance_scalar())
            return "sse2";
        lanes = VW_LANES;
    }
    return lanes >= 16 ? "avx512" : lanes >= 8 ? "avx2" : "sse4.2";
}

void provenance_get(struct provenance *p)
{
    memset(p, 0, sizeof *p);
    p->commit = CELLRT_COMMIT;
    p->compiler = "gcc " __VERSION__;
    p->flags = CELLRT_FLAGS;
    /* The 4-wide layer's implementation, and the wide packets' where the
     * build has them (make SIMD=avx2 or avx512, cell/simdw.h). */
#if defined(CELLRT_SIMD_SCALAR)
    p->simd = "scalar";
#elif defined(__AVX2__)
    p->simd = "sse4.1, packets " VW_IMPL;
#elif defined(__SSE4_1__)
    p->simd = "sse4.1";
#else
    p->simd = "sse2";
#endif
    snprintf(p->cpu, sizeof p->cpu, "unknown");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f) {
        char line[256];
        while (fgets(line, sizeof line, f)) {
            if (strncmp(line, "model name", 10) != 0)
                continue;
            const char *v = strchr(line, ':');
            if (v) {
                v++;
                while (*v == ' ' || *v == '\t')
                    v++;
                snprintf(p->cpu, sizeof p->cpu, "%s", v);
                p->cpu[strcspn(p->cpu, "\n")] = '\0';
            }
            break;
        }
        fclose(f);
    }
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    p->cores = n > 0 ? (unsigned)n : 1;
    time_t now = time(NULL);
    struct tm tm;
    gmtime_r(&now, &tm);
    strftime(p->date, sizeof p->date, "%Y-%m-%dT%H:%M:%SZ", &tm);
}

void provenance_line(const struct provenance *p, char *out, unsigned size)
{
    snprintf(out, size, "commit %s; %s; flags %s; simd %s; cpu %s (%u cores); %s", p->commit,
             p->compiler, p->flags, p->simd, p->cpu, p->cores, p->date);
}
