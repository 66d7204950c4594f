/* Main-memory arrays (cell/host_alloc.h): aligned as asked and at least to
 * a line, whole lines long, zeroed to the end of the last line when asked
 * (a line load may read it), big ones on huge-page boundaries and advised
 * as huge pages. */
#include <criterion/criterion.h>
#include <malloc.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/host_alloc.h"

Test(host_alloc, aligned_whole_and_zeroed)
{
    const size_t aligns[] = {1, 16, 128, 65536};
    for (size_t k = 0; k < sizeof aligns / sizeof aligns[0]; k++)
        for (size_t bytes = 0; bytes < 300; bytes += 37) {
            /* A line load of the array's last line must stay inside it:
             * whole 128-byte lines, whatever the alignment asked for. */
            size_t whole = bytes ? (bytes + 127) / 128 * 128 : 128;
            cr_assert_eq(host_alloc_size(bytes, aligns[k]), whole, "%zu bytes at %zu", bytes,
                         aligns[k]);
            /* Dirty a block first, so that heap reuse cannot hand back zeros by chance. */
            unsigned char *dirty = host_alloc(bytes, aligns[k]);
            cr_assert(dirty);
            memset(dirty, 0xa5, whole);
            free(dirty);
            unsigned char *p = host_alloc_zeroed(bytes, aligns[k]);
            cr_assert(p, "%zu bytes at %zu", bytes, aligns[k]);
            cr_assert_geq(malloc_usable_size(p), whole, "%zu bytes at %zu", bytes, aligns[k]);
            cr_assert_eq((uintptr_t)p % (aligns[k] < 128 ? 128 : aligns[k]), 0, "%zu bytes at %zu: %p", bytes,
                         aligns[k], (void *)p);
            for (size_t i = 0; i < whole; i++)
                cr_assert_eq(p[i], 0, "%zu bytes at %zu: byte %zu not zero", bytes, aligns[k], i);
            free(p);
        }
}

/* The VmFlags of the mapping holding p in /proc/self/smaps, or "" if none. */
static void vm_flags(const void *p, char *out, size_t size)
{
    out[0] = 0;
    FILE *f = fopen("/proc/self/smaps", "r");
    if (!f)
        return;
    char line[512];
    int inside = 0;
    while (fgets(line, sizeof line, f)) {
        unsigned long lo, hi;
        if (sscanf(line, "%lx-%lx ", &lo, &hi) == 2 && strchr(line, '-') < strchr(line, ' '))
            inside = (uintptr_t)p >= lo && (uintptr_t)p < hi;
        else if (inside && strncmp(line, "VmFlags:", 8) == 0) {
            snprintf(out, size, "%s", line + 8);
            break;
        }
    }
    fclose(f);
}

Test(host_alloc, big_arrays_on_huge_page_boundaries_advised_as_huge_pages)
{
    unsigned char *big = host_alloc_zeroed(HOST_ALLOC_HUGE + 1, 128);
    cr_assert(big);
    cr_assert_eq((uintptr_t)big % ((size_t)2 << 20), 0, "a big array starts at %p", (void *)big);
    cr_assert_eq(big[HOST_ALLOC_HUGE], 0, "its last byte is there, zeroed");
    char flags[512];
    vm_flags(big, flags, sizeof flags);
    FILE *thp = fopen("/sys/kernel/mm/transparent_hugepage/enabled", "r");
    if (thp && flags[0])
        cr_assert(strstr(flags, " hg"), "the big array is not advised as huge pages: VmFlags%s",
                  flags);
    else
        cr_log_info("no transparent huge pages or smaps here: the advice is not checked");
    if (thp)
        fclose(thp);
    free(big);
}
