/* Build arrays on huge pages where they are big: see host_alloc.h. */
#include "tracers/host_alloc.h"

#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#define HUGE_PAGE ((size_t)2 << 20)

/* What host_alloc allocates for bytes at align: whole aligns, at least one
 * (posix_memalign wants at least a pointer's alignment). */
static size_t alloc_size(size_t bytes, size_t *align)
{
    if (*align < sizeof(void *))
        *align = sizeof(void *);
    return ((bytes ? bytes : 1) + *align - 1) & ~(*align - 1);
}

void *host_alloc(size_t bytes, size_t align)
{
    bytes = alloc_size(bytes, &align);
    void *p = NULL;
    if (bytes >= HOST_ALLOC_HUGE && align <= HUGE_PAGE) {
        size_t whole = (bytes + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
        if (posix_memalign(&p, HUGE_PAGE, whole) != 0)
            return NULL;
        /* Only advice: without transparent huge pages the array is still
         * there, on small pages. */
        (void)madvise(p, whole, MADV_HUGEPAGE);
        return p;
    }
    return posix_memalign(&p, align, bytes) == 0 ? p : NULL;
}

void *host_alloc_zeroed(size_t bytes, size_t align)
{
    void *p = host_alloc(bytes, align);
    if (p)
        memset(p, 0, alloc_size(bytes, &align));
    return p;
}
