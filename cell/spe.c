/* Workers ("SPEs") and their local stores: see spe.h.
 *
 * Follows the paper's machine model (§1: six SPEs, each with a 256 KiB local
 * store that holds all of its working data) on a pool of pthreads. The
 * local store is a bump allocator with stack-style release; each allocation
 * is remembered under its region name so an overflow can say what filled
 * the store. */
#include "cell/spe.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cell/clock.h"
#include "cell/spe_impl.h"

#define LS_BASE_ALIGN 4096u

unsigned spe_default_workers(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        return 1;
    return n > (long)SPE_MAX_WORKERS ? SPE_MAX_WORKERS : (unsigned)n;
}

static const char *const mode_names[] = {
    [DMA_PREFETCH] = "prefetch",
    [DMA_CHECKING] = "checking",
    [DMA_EAGER] = "eager",
};

const char *spe_dma_mode_name(enum dma_mode m)
{
    return (unsigned)m < sizeof mode_names / sizeof mode_names[0] ? mode_names[m] : "unknown";
}

bool spe_dma_mode_parse(const char *name, enum dma_mode *m)
{
    for (unsigned i = 0; name && i < sizeof mode_names / sizeof mode_names[0]; i++)
        if (strcmp(name, mode_names[i]) == 0) {
            *m = (enum dma_mode)i;
            return true;
        }
    return false;
}

unsigned spe_id(const struct spe *spe) { return spe->id; }
unsigned spe_workers(const struct spe *spe) { return spe->workers; }
struct spe_counters *spe_counters(struct spe *spe) { return &spe->ctr; }
enum dma_mode spe_dma_mode(const struct spe *spe) { return spe->mode; }
bool spe_failed(const struct spe *spe) { return spe->failed; }
const struct err *spe_error(const struct spe *spe) { return &spe->err; }

void spe_fail(struct spe *spe, enum err_status status, const char *fmt, ...)
{
    if (spe->failed)
        return; /* the first error is the one worth reading; later ones follow from it */
    va_list ap;
    va_start(ap, fmt);
    spe->err.status = status == ERR_OK ? ERR_RUNTIME : status; /* a failure is never "ok" */
    vsnprintf(spe->err.msg, sizeof spe->err.msg, fmt, ap);
    va_end(ap);
    spe->failed = true;
}

/* --- local store ------------------------------------------------------- */

bool ls_contains(const struct spe *spe, const void *p, uint32_t size)
{
    return ls_range_ok(spe, p, size);
}

uint32_t ls_mark(const struct spe *spe) { return spe->ls_top; }
uint32_t ls_free_bytes(const struct spe *spe) { return spe->ls_size - spe->ls_top; }
uint32_t ls_high_water(const struct spe *spe) { return spe->ls_high; }

/* "rays 131072, tris 16384, ..." : the biggest regions first, so the message
 * says what to shrink. */
static void describe_regions(const struct spe *spe, char *out, size_t cap)
{
    bool used[SPE_REGIONS] = {false};
    size_t len = 0;
    out[0] = '\0';
    for (unsigned k = 0; k < spe->nregions && len + 1 < cap; k++) {
        unsigned best = SPE_REGIONS;
        for (unsigned i = 0; i < spe->nregions; i++)
            if (!used[i] && (best == SPE_REGIONS || spe->regions[i].size > spe->regions[best].size))
                best = i;
        used[best] = true;
        int w = snprintf(out + len, cap - len, "%s'%s' %u", k ? ", " : "",
                         spe->regions[best].name, spe->regions[best].size);
        if (w < 0)
            break;
        len += (size_t)w;
    }
    if (len >= cap)
        out[cap - 1] = '\0';
}

void *ls_alloc(struct spe *spe, const char *region, uint32_t size, uint32_t align)
{
    if (!region)
        region = "(unnamed)";
    if (align < 16 || (align & (align - 1)) != 0) {
        spe_fail(spe, ERR_USAGE,
                 "local store: region '%s' asks alignment %u; it must be a power of two, "
                 "at least 16",
                 region, align);
        return NULL;
    }
    uint64_t start = ((uint64_t)spe->ls_top + align - 1) & ~(uint64_t)(align - 1);
    if (start + size > spe->ls_size) {
        char in_use[320];
        describe_regions(spe, in_use, sizeof in_use);
        uint32_t left = start <= spe->ls_size ? spe->ls_size - (uint32_t)start : 0;
        spe_fail(spe, ERR_LIMIT,
                 "local store overflow: region '%s' asks %u bytes (aligned to %u) but only %u "
                 "of %u bytes are left (in use: %s)",
                 region, size, align, left, spe->ls_size, in_use[0] ? in_use : "nothing");
        return NULL;
    }
    spe->ls_top = (uint32_t)(start + size);
    if (spe->ls_top > spe->ls_high) {
        spe->ls_high = spe->ls_top;
        spe->ctr.ls_high_water = spe->ls_high;
    }
    if (spe->nregions < SPE_REGIONS) {
        struct ls_region *r = &spe->regions[spe->nregions++];
        snprintf(r->name, sizeof r->name, "%s", region);
        r->offset = (uint32_t)start;
        r->size = size;
    }
    uint8_t *p = spe->ls + start;
    if (spe->mode == DMA_CHECKING)
        memset(p, LS_POISON_BYTE, size);
    return p;
}

void ls_release(struct spe *spe, uint32_t mark)
{
    if (mark > spe->ls_top) {
        spe_fail(spe, ERR_USAGE,
                 "local store: release to mark %u is above the allocation position %u "
                 "(marks must be released in reverse order)",
                 mark, spe->ls_top);
        return;
    }
    if (spe->mode == DMA_CHECKING)
        memset(spe->ls + mark, LS_POISON_BYTE, spe->ls_top - mark);
    spe->ls_top = mark;
    while (spe->nregions > 0 && spe->regions[spe->nregions - 1].offset >= mark)
        spe->nregions--;
}

/* --- running workers ----------------------------------------------------- */

/* After the program: anything still queued would never land (checking mode
 * copies only at the wait), so it is the program's bug. */
static void check_drained(struct spe *spe)
{
    if (spe->ndma == 0 && spe->natomic == 0)
        return;
    uint32_t tags = 0;
    for (unsigned i = 0; i < spe->ndma; i++)
        tags |= 1u << spe->dma[i].tag;
    spe_fail(spe, ERR_RUNTIME,
             "worker program returned with %u DMA commands outstanding (tag mask 0x%08x) and "
             "%u atomic line loads outstanding: dma_wait()/atomic_wait() on them before "
             "returning",
             spe->ndma, tags, spe->natomic);
}

static void *worker_main(void *p)
{
    struct spe *spe = p;
    spe->t_start = clock_now_ms();
    spe->program(spe, spe->arg);
    spe->t_end = clock_now_ms();
    check_drained(spe);
    return NULL;
}

static void spe_free(struct spe *spe)
{
    if (!spe)
        return;
    free(spe->ls);
    free(spe->snap);
    free(spe);
}

/* One worker record and its store; sizes are rounded to whole 128-byte lines
 * so two workers never share a cache line. */
static struct spe *spe_new(const struct spe_desc *d, unsigned id, unsigned workers)
{
    size_t rec = (sizeof(struct spe) + LS_LINE - 1) / LS_LINE * LS_LINE;
    struct spe *spe = aligned_alloc(LS_LINE, rec);
    if (!spe)
        return NULL;
    memset(spe, 0, sizeof *spe);
    spe->ls_size = d->ls_size;
    spe->mode = d->dma;
    spe->id = id;
    spe->workers = workers;
    /* Page-aligned, so an ls_alloc alignment up to 4096 holds for the host
     * pointer as well as for the local-store offset. */
    spe->ls = aligned_alloc(LS_BASE_ALIGN, (spe->ls_size + LS_BASE_ALIGN - 1) / LS_BASE_ALIGN *
                                               LS_BASE_ALIGN);
    if (d->dma == DMA_CHECKING) {
        spe->snap = malloc((size_t)DMA_QUEUE_DEPTH * DMA_MAX_SIZE);
        spe->snap_free = (1u << DMA_QUEUE_DEPTH) - 1;
    }
    if (!spe->ls || (d->dma == DMA_CHECKING && !spe->snap)) {
        spe_free(spe);
        return NULL;
    }
    memset(spe->ls, d->dma == DMA_CHECKING ? LS_POISON_BYTE : 0, spe->ls_size);
    return spe;
}

static enum err_status check_desc(const struct spe_desc *in, struct spe_desc *d, struct err *e)
{
    *d = in ? *in : (struct spe_desc){0};
    if (d->workers == 0)
        d->workers = spe_default_workers();
    if (d->ls_size == 0)
        d->ls_size = LS_SIZE;
    if (d->workers > SPE_MAX_WORKERS)
        return err_set(e, ERR_USAGE, "workers: %u is more than the %u the runtime starts",
                       d->workers, SPE_MAX_WORKERS);
    if (d->ls_size < LS_MIN_SIZE || d->ls_size % LS_LINE != 0)
        return err_set(e, ERR_USAGE,
                       "local store size %u: it must be a multiple of %u bytes and at least %u",
                       d->ls_size, LS_LINE, LS_MIN_SIZE);
    if ((unsigned)d->dma > DMA_EAGER)
        return err_set(e, ERR_USAGE, "DMA mode %d is not one of prefetch, checking, eager",
                       (int)d->dma);
    return ERR_OK;
}

enum err_status spe_run(const struct spe_desc *desc, spe_program program, void *arg,
                        struct spe_report *report, struct err *e)
{
    struct spe_desc d;
    enum err_status st = check_desc(desc, &d, e);
    if (st != ERR_OK)
        return st;
    if (!program)
        return err_set(e, ERR_USAGE, "spe_run: no worker program");
    struct spe **w = calloc(d.workers, sizeof *w);
    if (!w)
        return err_set(e, ERR_NOMEM, "out of memory for %u worker records", d.workers);
    for (unsigned i = 0; i < d.workers; i++) {
        if (!(w[i] = spe_new(&d, i, d.workers))) {
            for (unsigned j = 0; j < i; j++)
                spe_free(w[j]);
            free(w);
            return err_set(e, ERR_NOMEM,
                           "out of memory for worker %u: a %u-byte local store%s", i, d.ls_size,
                           d.dma == DMA_CHECKING ? " and its put snapshots" : "");
        }
        w[i]->program = program;
        w[i]->arg = arg;
    }

    /* Worker i on the i-th CPU this process may use, if each gets one. */
    cpu_set_t allowed;
    int cpus[SPE_MAX_WORKERS];
    unsigned ncpus = 0;
    if (!d.no_pin && sched_getaffinity(0, sizeof allowed, &allowed) == 0)
        for (int c = 0; c < CPU_SETSIZE && ncpus < SPE_MAX_WORKERS; c++)
            if (CPU_ISSET(c, &allowed))
                cpus[ncpus++] = c;
    const bool pin = !d.no_pin && ncpus >= d.workers;
    unsigned started = 0;
    int rc = 0;
    for (; started < d.workers; started++) {
        pthread_attr_t attr;
        pthread_attr_t *ap = NULL;
        if (pin && pthread_attr_init(&attr) == 0) {
            cpu_set_t one;
            CPU_ZERO(&one);
            CPU_SET(cpus[started], &one);
            if (pthread_attr_setaffinity_np(&attr, sizeof one, &one) == 0)
                ap = &attr;
        }
        rc = pthread_create(&w[started]->thread, ap, worker_main, w[started]);
        if (ap)
            pthread_attr_destroy(ap);
        if (rc != 0)
            break;
    }
    for (unsigned i = 0; i < started; i++)
        pthread_join(w[i]->thread, NULL);

    st = ERR_OK;
    if (started < d.workers)
        st = err_set(e, ERR_EXTERNAL, "could not start worker thread %u of %u: %s", started,
                     d.workers, strerror(rc));
    struct spe_report rep = {.workers = d.workers, .pinned = pin};
    double t0 = 0, t1 = 0;
    for (unsigned i = 0; i < started; i++) {
        counters_add(&rep.sum, &w[i]->ctr);
        if (i == 0 || w[i]->t_start < t0)
            t0 = w[i]->t_start;
        if (i == 0 || w[i]->t_end > t1)
            t1 = w[i]->t_end;
        if (st == ERR_OK && w[i]->failed) {
            st = w[i]->err.status;
            if (e) {
                *e = w[i]->err;
                err_prefix(e, "worker %u: ", i);
            }
        }
    }
    rep.wall_ms = t1 - t0;
    if (report)
        *report = rep;
    for (unsigned i = 0; i < d.workers; i++)
        spe_free(w[i]);
    free(w);
    return st;
}
