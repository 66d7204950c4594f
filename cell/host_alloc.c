/* Main-memory arrays in whole lines, big ones on huge pages: see host_alloc.h.
 *
 * An array of HOST_ALLOC_HUGE bytes or more starts on a 2 MiB boundary and
 * is advised as transparent huge pages (madvise MADV_HUGEPAGE), which Embree
 * 3 does for its BVH blocks on Linux by default (after trying MAP_HUGETLB).
 * Where the array is a fresh mapping, the build's first touch of it then
 * takes one page fault per 2 MiB instead of one per 4 KiB, which made
 * fresh builds much faster (results/notes/measurements.md). glibc serves
 * big blocks from its heap, already faulted in, once a big block has been
 * freed (its mmap threshold rises), so repeated builds in one process gain
 * less; rtbench sets the thresholds where glibc's adjustment takes them
 * (harness/rtbench.c), so that a run's first builds are timed as its later
 * ones. */
#include "cell/host_alloc.h"

#include <assert.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#define HUGE_PAGE ((size_t)2 << 20) /* bytes of an x86-64 huge page */

/* The alignment host_alloc uses for align: at least one line. */
static size_t line_align(size_t align)
{
    assert(align && (align & (align - 1)) == 0);
    return align < HOST_ALLOC_LINE ? HOST_ALLOC_LINE : align;
}

size_t host_alloc_size(size_t bytes, size_t align)
{
    align = line_align(align);
    if (bytes > SIZE_MAX - HUGE_PAGE - align)
        return 0;
    return ((bytes ? bytes : 1) + HOST_ALLOC_LINE - 1) & ~(HOST_ALLOC_LINE - 1);
}

void *host_alloc(size_t bytes, size_t align)
{
    size_t size = host_alloc_size(bytes, align);
    align = line_align(align);
    void *p = NULL;
    if (!size)
        return NULL;
    if (size >= HOST_ALLOC_HUGE && align <= HUGE_PAGE) {
        size_t whole = (size + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
        if (posix_memalign(&p, HUGE_PAGE, whole) != 0)
            return NULL;
        /* Only advice: without transparent huge pages the array is still
         * there, on small pages. */
        (void)madvise(p, whole, MADV_HUGEPAGE);
        return p;
    }
    return posix_memalign(&p, align, size) == 0 ? p : NULL;
}

void *host_alloc_zeroed(size_t bytes, size_t align)
{
    void *p = host_alloc(bytes, align);
    if (p)
        memset(p, 0, host_alloc_size(bytes, align));
    return p;
}

void host_alloc_zero_tail(void *p, size_t bytes, size_t align)
{
    memset((char *)p + bytes, 0, host_alloc_size(bytes, align) - bytes);
}
