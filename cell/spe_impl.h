/* Runtime-internal: the worker ("SPE") record shared by spe.c, dma.c,
 * atomic.c and swcache.c. Tracers and the harness never include this; they
 * see struct spe only as an opaque handle (cell/spe.h).
 *
 * Everything a worker touches lives here or in its local store, so workers
 * share nothing but main memory: there are no mutable globals, the tile
 * counter is the only memory workers write in common, and ThreadSanitizer
 * runs (make tsan) mean something. The record is owned by one thread; only
 * spe_run() reads it after the join. */
#ifndef CELLRT_SPE_IMPL_H
#define CELLRT_SPE_IMPL_H

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>

#include "cell/atomic.h"
#include "cell/counters.h"
#include "cell/dma.h"
#include "cell/ea.h"
#include "cell/err.h"
#include "cell/spe.h"

/* Named local-store regions remembered for the overflow message. */
#define SPE_REGIONS 32u
#define SPE_REGION_NAME 32u

/* What a queued MFC command does when its tag is waited on. */
enum dma_kind { DMA_KIND_GET, DMA_KIND_PUT, DMA_KIND_LIST };

/* One outstanding MFC command. */
struct dma_cmd {
    uint8_t *ls;                       /* get/list target, put source */
    const struct dma_list_elem *list;  /* list commands: the elements (in local store) */
    ea_t ea;                           /* get/put: main-memory address */
    uint64_t list_hash;                /* checking mode: the list's bytes at issue */
    uint32_t size;                     /* get/put bytes; list: element count */
    uint8_t tag;
    uint8_t kind;                      /* enum dma_kind */
    uint8_t snap;                      /* checking-mode put: snapshot slot */
};

/* One outstanding atomic line load. */
struct atomic_cmd {
    uint8_t *ls;
    ea_t ea;
};

/* A named local-store allocation. */
struct ls_region {
    char name[SPE_REGION_NAME];
    uint32_t offset, size;
};

struct spe {
    /* Hot: read on every DMA command. */
    uint8_t *ls;          /* the local store, 128-byte aligned */
    uint32_t ls_size;
    uint32_t ls_top;      /* bump-allocation position */
    enum dma_mode mode;
    unsigned ndma;        /* outstanding MFC commands, in issue order */
    struct dma_cmd dma[DMA_QUEUE_DEPTH];
    unsigned natomic;     /* outstanding line loads, in issue order */
    struct atomic_cmd atomic[ATOMIC_QUEUE_DEPTH];
    struct spe_counters ctr;

    /* Checking mode: a copy of each outstanding put's source, to catch a
     * program that changes the source before the wait. */
    uint8_t *snap;        /* DMA_QUEUE_DEPTH slots of DMA_MAX_SIZE bytes */
    uint32_t snap_free;   /* bit i set: slot i free */

    /* Cold. */
    unsigned id, workers;
    uint32_t ls_high;
    unsigned nregions;
    struct ls_region regions[SPE_REGIONS];
    bool failed;
    struct err err;
    spe_program program;
    void *arg;
    pthread_t thread;
    double t_start, t_end; /* monotonic ms around the program */
};

/* ls_contains() for the hot paths of dma.c and atomic.c, inlined. */
static inline bool ls_range_ok(const struct spe *spe, const void *p, uint32_t size)
{
    uintptr_t a = (uintptr_t)p, base = (uintptr_t)spe->ls;
    return a >= base && a - base <= spe->ls_size && size <= spe->ls_size - (a - base);
}

#endif
