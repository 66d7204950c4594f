/* Main memory that worker programs reach: the one allocator for every array
 * a DMA, an atomic line load or a software-cache line fill may read or
 * write (the scene's arrays, the builds' arrays, frames and spill areas).
 *
 * The runtime's rule is that a 128-byte line load stays inside the array it
 * reads. Callers ask for the bytes they use; host_alloc rounds every array
 * up to whole HOST_ALLOC_LINE lines on a line boundary, so a line load or a
 * cache fill of the array's last line never reads past its end, whatever
 * the caller's size (a 1x1 texture's 4 texels are one 128-byte line). Big
 * arrays also go on transparent huge pages. */
#ifndef CELLRT_HOST_ALLOC_H
#define CELLRT_HOST_ALLOC_H

#include <stddef.h>

/* Every array is whole lines of this many bytes, aligned to at least one line. */
#define HOST_ALLOC_LINE ((size_t)128)

/* Arrays of at least this many bytes go on huge pages (host_alloc.c). */
#define HOST_ALLOC_HUGE ((size_t)4 << 20)

/* bytes rounded up to whole lines, aligned to align (a power of two; raised
 * to HOST_ALLOC_LINE), or NULL; release with free(). */
void *host_alloc(size_t bytes, size_t align);

/* host_alloc, zeroed up to the end of its last line. */
void *host_alloc_zeroed(size_t bytes, size_t align);

/* Zeroes what host_alloc(bytes, align) gave p beyond its first bytes: the
 * rest of the last line, which a line load or a cache fill reads, for an
 * array the caller writes whole itself. */
void host_alloc_zero_tail(void *p, size_t bytes, size_t align);

/* The bytes host_alloc(bytes, align) provides: what a caller may read. 0 if too big. */
size_t host_alloc_size(size_t bytes, size_t align);

#endif
