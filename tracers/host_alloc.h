/* Main-memory arrays of the builds (the "PPU" side): what the workers'
 * DMA and line loads read. */
#ifndef CELLRT_HOST_ALLOC_H
#define CELLRT_HOST_ALLOC_H

#include <stddef.h>

/* bytes, rounded up to a whole number of align (a power of two, at most 2
 * MiB; a whole 128-byte line can then be loaded from the array's end),
 * aligned to align, or NULL. An array of HOST_ALLOC_HUGE bytes or more starts on a 2 MiB boundary
 * and is advised as transparent huge pages, as Embree backs its own arrays
 * on Linux by default: a build's first touch of its arrays then takes one
 * page fault per 2 MiB instead of one per 4 KiB, which on forest's hgrid
 * was a quarter of a fresh build's time. Released with free(). */
void *host_alloc(size_t bytes, size_t align);

/* host_alloc, zeroed to the end of its last align. */
void *host_alloc_zeroed(size_t bytes, size_t align);

#define HOST_ALLOC_HUGE ((size_t)4 << 20)

#endif
