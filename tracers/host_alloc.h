/* Main-memory arrays of the builds (the "PPU" side), which the workers'
 * DMA and line loads read: big ones on transparent huge pages. */
#ifndef CELLRT_HOST_ALLOC_H
#define CELLRT_HOST_ALLOC_H

#include <stddef.h>

/* Arrays of at least this many bytes go on huge pages (host_alloc.c). */
#define HOST_ALLOC_HUGE ((size_t)4 << 20)

/* bytes rounded up to whole aligns (align: a power of two), aligned to
 * align, or NULL; release with free(). */
void *host_alloc(size_t bytes, size_t align);

/* host_alloc, zeroed up to the end of its last align. */
void *host_alloc_zeroed(size_t bytes, size_t align);

#endif
