/* Workers ("SPEs") with private local stores (paper §1; docs/ARCHITECTURE.md).
 *
 * A worker is a thread with a 256 KiB, 128-byte aligned local store. Every
 * piece of its working data is allocated from that store by ls_alloc() under
 * a region name; an overflow is an error naming the region, the size asked and
 * what is left. Main memory is reached only through cell/dma.h and
 * cell/atomic.h with effective addresses (cell/ea.h).
 *
 * Errors inside worker code (a DMA rule broken, a local store overflow) do
 * not abort: the first one is recorded in the worker, later work is skipped,
 * and spe_run() returns it. */
#ifndef CELLRT_SPE_H
#define CELLRT_SPE_H

#include <stdbool.h>
#include <stdint.h>

#include "cell/counters.h"
#include "cell/ea.h"
#include "cell/err.h"

#define LS_SIZE (256u * 1024u) /* bytes of local store per SPE */
#define LS_LINE 128u           /* bytes in an atomic line and a cache line */
#define LS_MIN_SIZE 4096u      /* smallest local store spe_run accepts */
#define LS_POISON_BYTE 0xCDu   /* fills fresh (and released) local store in DMA_CHECKING */
#define SPE_MAX_WORKERS 1024u  /* most workers spe_run starts */

/* How a DMA get completes (cell/dma.h). */
enum dma_mode {
    DMA_PREFETCH = 0, /* fast: prefetch at issue, copy at wait (multi-buffering on a cached CPU) */
    DMA_CHECKING,     /* copy at wait; target poisoned until then; every rule checked */
    DMA_EAGER,        /* copy at issue; wait only bookkeeping (for comparison) */
};

/* How to run workers; zero fields mean the defaults. */
struct spe_desc {
    unsigned workers;  /* 0: the machine's cores; at most SPE_MAX_WORKERS */
    uint32_t ls_size;  /* 0: LS_SIZE; a multiple of LS_LINE, at least LS_MIN_SIZE;
                          tests use less to force overflows */
    enum dma_mode dma; /* default DMA_PREFETCH */
    bool no_pin;       /* false: worker i runs on the i-th CPU this process may use, when
                          there are at least as many as workers (timings then repeat better;
                          a run under taskset pins inside its CPUs) */
};

struct spe;

/* Summary of one spe_run(). */
struct spe_report {
    unsigned workers;
    struct spe_counters sum;     /* summed over workers; ls_high_water is the maximum */
    double wall_ms;              /* from start of the first worker to end of the last */
    bool pinned;                 /* each worker had a CPU of its own */
};

/* A worker program: runs on every worker with the same argument. */
typedef void (*spe_program)(struct spe *spe, void *arg);

/* Runs program on desc->workers threads and waits for them. Each worker gets
 * a fresh local store: zeroed, or LS_POISON_BYTE in DMA_CHECKING (so reads of
 * uninitialised local store show). A program that returns with DMA commands
 * or line loads not waited for is an error. Returns ERR_USAGE for a bad desc,
 * else the error of the lowest-numbered failed worker (its message, prefixed
 * "worker N: ", in *e), or ERR_OK. report may be NULL. */
enum err_status spe_run(const struct spe_desc *desc, spe_program program, void *arg,
                        struct spe_report *report, struct err *e);

/* The machine's online cores. */
unsigned spe_default_workers(void);

/* The name of a DMA mode ("prefetch"), and back (returns false if unknown). */
const char *spe_dma_mode_name(enum dma_mode m);
bool spe_dma_mode_parse(const char *name, enum dma_mode *m);

/* This worker's index, 0 .. workers-1, and the worker count. */
unsigned spe_id(const struct spe *spe);
unsigned spe_workers(const struct spe *spe);

/* This worker's counters (tracers add their own counts here). */
struct spe_counters *spe_counters(struct spe *spe);

/* The DMA mode this worker runs in. */
enum dma_mode spe_dma_mode(const struct spe *spe);

/* Allocates size bytes aligned to align (a power of two, at least 16) from
 * the local store, under a region name. On overflow returns NULL and records
 * an ERR_LIMIT error naming the region, the size and the bytes left. In
 * DMA_CHECKING the bytes are LS_POISON_BYTE, otherwise whatever was there. */
void *ls_alloc(struct spe *spe, const char *region, uint32_t size, uint32_t align);

/* Allocation position, and release back to it (stack discipline; DMA_CHECKING
 * poisons what is released, so a use after release shows). */
uint32_t ls_mark(const struct spe *spe);
void ls_release(struct spe *spe, uint32_t mark);

/* Bytes still free, and the most ever in use in this run. */
uint32_t ls_free_bytes(const struct spe *spe);
uint32_t ls_high_water(const struct spe *spe);

/* True if the local-store range [p, p + size) lies inside this worker's store. */
bool ls_contains(const struct spe *spe, const void *p, uint32_t size);

/* Records an error in the worker (the first one wins) and marks it failed. */
void spe_fail(struct spe *spe, enum err_status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* True once the worker has failed; worker programs check it between tiles. */
bool spe_failed(const struct spe *spe);

/* The recorded error (status ERR_OK if none). */
const struct err *spe_error(const struct spe *spe);

#endif
