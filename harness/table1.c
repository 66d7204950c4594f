/* rtbench table1: the paper's Table 1 (§3.4), modelled and measured; see
 * table1.h.
 *
 * Method of the measured half: one worker of the runtime, in the DMA mode
 * asked for, loads 8-byte words at random addresses (a fixed-seed
 * splitmix64 stream, a random 128-byte line of the buffer and a random word
 * in it) of a main-memory buffer much larger than the caches, each pattern
 * `loads` times per repeat. Repeats interleave the patterns, so drift of
 * the machine hits them alike, and each repeat draws fresh addresses, so a
 * repeat does not find the last one's lines in the CPU caches. Every load
 * is checked against the value the buffer was filled with. Reported: the
 * median over repeats of nanoseconds per load, and min-max. The loop alone
 * (address generation and check, no load) is timed too and printed, not
 * subtracted. */
#include "harness/table1.h"

#include <cjson/cJSON.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/mman.h>

#include "cell/atomic.h"
#include "cell/cost.h"
#include "cell/dma.h"
#include "cell/swcache.h"

#define DEFAULT_BYTES ((size_t)256 << 20)
#define DEFAULT_LOADS 100000u
#define DEFAULT_REPEATS 5u
#define QUICK_BYTES ((size_t)4 << 20)
#define QUICK_LOADS 4096u
#define QUICK_REPEATS 3u
#define MIN_BYTES ((size_t)64 << 10)
#define MAX_LOADS 100000000u
#define MAX_REPEATS TABLE1_MAX_REPEATS
#define SEED 0x7ab1e1c311ull /* fixed: the same addresses every run */
#define WORD_KEY 0x9e3779b97f4a7c15ull

__extension__ typedef unsigned __int128 u128;

static const struct {
    const char *name, *column, *item, *method;
} patterns[TABLE1_NPATTERNS] = {
#define TABLE1_META(name, column, item, method) {#name, column, item, method},
    TABLE1_PATTERN_LIST(TABLE1_META)
#undef TABLE1_META
};

void table1_opts_default(struct table1_opts *o)
{
    *o = (struct table1_opts){
        .bytes = DEFAULT_BYTES, .loads = DEFAULT_LOADS, .repeats = DEFAULT_REPEATS};
}

void table1_opts_quick(struct table1_opts *o)
{
    *o = (struct table1_opts){
        .bytes = QUICK_BYTES, .loads = QUICK_LOADS, .repeats = QUICK_REPEATS};
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* The word the buffer holds at byte offset off: a load that returns
 * anything else came from the wrong place or too early. */
static inline uint64_t expected(uint64_t off) { return (off * WORD_KEY) ^ (off >> 7); }

static inline uint64_t splitmix(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/* Random 8-byte words in nlines 128-byte lines from line first of the
 * buffer at base. */
struct gen {
    ea_t base;
    uint64_t first, nlines;
    uint64_t s;
};

/* Offset from base of the next word (multiply-high maps the 64-bit draw
 * onto the lines without a division). */
static inline uint64_t next_off(struct gen *g)
{
    uint64_t r = splitmix(&g->s);
    uint64_t line = g->first + (uint64_t)(((u128)r * g->nlines) >> 64);
    return line * LS_LINE + (r & 15u) * 8u;
}

struct job {
    struct table1_opts o;
    const uint8_t *buf;
    double *ns;        /* [pattern][repeat] */
    double *loop;      /* [repeat] */
    struct spe_counters ctr[TABLE1_NPATTERNS]; /* of the first repeat */
    uint64_t sink;     /* the overhead loop's result, so it is not optimised away */
};

/* Per worker: the local-store buffers the patterns load into. */
struct bufs {
    struct swc *cold, *hot;
    uint8_t *slots;    /* TABLE1_INFLIGHT DMA targets, 16 bytes each */
    uint8_t *lines;    /* TABLE1_INFLIGHT 128-byte lines */
    uint64_t *offs;    /* TABLE1_INFLIGHT offsets in flight */
};

static inline uint64_t load8(const void *p)
{
    uint64_t v;
    memcpy(&v, p, 8);
    return v;
}

/* Checks one loaded word. The difference (0 when right) is folded into the
 * address stream, which leaves the addresses as they were but makes the
 * next address depend on this load: "one at a time" then really waits for
 * each load, instead of letting an out-of-order CPU run ahead into the
 * next one. */
static inline uint64_t check(struct gen *g, uint64_t v, uint64_t off)
{
    uint64_t d = v ^ expected(off);
    g->s += d;
    return d != 0;
}

/* Runs n loads of pattern p; returns how many came back wrong. */
static uint64_t pattern_loop(struct spe *spe, const struct bufs *b, enum table1_pattern p,
                             struct gen *g, unsigned n)
{
    uint64_t bad = 0;
    switch (p) {
    case TABLE1_swc:
    case TABLE1_swc_hot: {
        struct swc *c = p == TABLE1_swc ? b->cold : b->hot;
        for (unsigned i = 0; i < n; i++) {
            uint64_t off = next_off(g);
            bad += check(g, load8(swc_read(c, g->base + off, 8)), off);
        }
        break;
    }
    case TABLE1_dma_sync:
        for (unsigned i = 0; i < n; i++) {
            uint64_t off = next_off(g);
            uint8_t *dst = b->slots + ((g->base + off) & 15u); /* same low 4 bits as the ea */
            dma_get(spe, dst, g->base + off, 8, 0);
            dma_wait(spe, 1u << 0);
            bad += check(g, load8(dst), off);
        }
        break;
    case TABLE1_dma_async:
        for (unsigned i = 0; i < n; i += TABLE1_INFLIGHT) {
            for (unsigned k = 0; k < TABLE1_INFLIGHT; k++) {
                uint64_t off = b->offs[k] = next_off(g);
                dma_get(spe, b->slots + 16 * k + ((g->base + off) & 15u), g->base + off, 8, 0);
            }
            dma_wait(spe, 1u << 0);
            for (unsigned k = 0; k < TABLE1_INFLIGHT; k++)
                bad += check(g, load8(b->slots + 16 * k + ((g->base + b->offs[k]) & 15u)),
                             b->offs[k]);
        }
        break;
    case TABLE1_atomic_sync:
        for (unsigned i = 0; i < n; i++) {
            uint64_t off = next_off(g);
            atomic_getllar(spe, b->lines, (g->base + off) & ~(ea_t)(LS_LINE - 1));
            atomic_wait(spe);
            bad += check(g, load8(b->lines + (off & (LS_LINE - 1))), off);
        }
        break;
    case TABLE1_atomic_async:
        for (unsigned i = 0; i < n; i += TABLE1_INFLIGHT) {
            for (unsigned k = 0; k < TABLE1_INFLIGHT; k++) {
                uint64_t off = b->offs[k] = next_off(g);
                atomic_getllar(spe, b->lines + LS_LINE * k,
                               (g->base + off) & ~(ea_t)(LS_LINE - 1));
            }
            atomic_wait(spe);
            for (unsigned k = 0; k < TABLE1_INFLIGHT; k++)
                bad += check(g, load8(b->lines + LS_LINE * k + (b->offs[k] & (LS_LINE - 1))),
                             b->offs[k]);
        }
        break;
    case TABLE1_NPATTERNS: break;
    }
    return bad;
}

/* The loop without the load: address generation and the check (against a
 * local-store word, so it "fails"; the count is only kept alive). */
static uint64_t overhead_loop(const struct bufs *b, struct gen *g, unsigned n)
{
    uint64_t bad = 0;
    for (unsigned i = 0; i < n; i++) {
        uint64_t off = next_off(g);
        uint64_t d = load8(b->slots + (off & 8u)) ^ expected(off);
        bad += d != 0;
        g->s += d & 0x8000000000000000ull; /* the same dependency shape, almost never taken */
    }
    return bad;
}

/* Where pattern p draws its addresses in repeat r. The hot set is half the
 * hot cache, in the middle of the buffer. */
static struct gen gen_for(const struct job *j, enum table1_pattern p, unsigned r)
{
    struct gen g = {.base = ea_from_ptr(j->buf),
                    .nlines = j->o.bytes / LS_LINE,
                    .s = SEED + 1000003ull * r + 7919ull * (unsigned)p};
    if (p == TABLE1_swc_hot) {
        g.nlines = SWC_DEFAULT_BYTES / LS_LINE / 2;
        g.first = j->o.bytes / 2 / LS_LINE;
        g.s = SEED; /* the same hot set every repeat: it stays in the cache */
    }
    return g;
}

static void prog_table1(struct spe *spe, void *arg)
{
    struct job *j = arg;
    if (spe_id(spe) != 0)
        return; /* one worker measures; table1_run starts only one */
    struct bufs b = {
        .cold = swc_create(spe, "table1 cache", NULL),
        .hot = swc_create(spe, "table1 hot cache", NULL),
        .slots = ls_alloc(spe, "table1 DMA slots", 16 * TABLE1_INFLIGHT, LS_LINE),
        .lines = ls_alloc(spe, "table1 lines", LS_LINE * TABLE1_INFLIGHT, LS_LINE),
        .offs = ls_alloc(spe, "table1 offsets", 8 * TABLE1_INFLIGHT, 16),
    };
    if (spe_failed(spe))
        return;
    memset(b.slots, 0, 16 * TABLE1_INFLIGHT);
    /* Warm the hot cache: the paper's best case has its data already cached. */
    struct gen warm = gen_for(j, TABLE1_swc_hot, 0);
    for (uint64_t l = warm.first; l < warm.first + warm.nlines; l++)
        swc_read(b.hot, warm.base + l * LS_LINE, 8);

    unsigned n = j->o.loads;
    for (unsigned r = 0; r < j->o.repeats && !spe_failed(spe); r++) {
        struct gen g = gen_for(j, TABLE1_swc, r);
        double t0 = now_ns();
        uint64_t sink = overhead_loop(&b, &g, n);
        j->loop[r] = (now_ns() - t0) / n;
        j->sink += sink;
        for (unsigned k = 0; k < TABLE1_NPATTERNS; k++) {
            /* Forward, then backward: drift falls on every pattern alike. */
            unsigned p = r % 2 ? TABLE1_NPATTERNS - 1 - k : k;
            g = gen_for(j, (enum table1_pattern)p, r);
            struct spe_counters before = *spe_counters(spe);
            t0 = now_ns();
            uint64_t bad = pattern_loop(spe, &b, (enum table1_pattern)p, &g, n);
            double dt = now_ns() - t0;
            j->ns[p * j->o.repeats + r] = dt / n;
            if (r == 0)
                counters_sub(&j->ctr[p], spe_counters(spe), &before);
            if (bad && !spe_failed(spe))
                spe_fail(spe, ERR_RUNTIME,
                         "pattern %s read wrong data in %llu of %u loads (DMA mode %s): "
                         "the runtime delivered data from the wrong place or before its wait",
                         patterns[p].name, (unsigned long long)bad, n,
                         spe_dma_mode_name(spe_dma_mode(spe)));
        }
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median_sorted(const double *v, unsigned n)
{
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void cpu_name(char *out, size_t cap)
{
    snprintf(out, cap, "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f)
        return;
    char line[512];
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "model name", 10) != 0)
            continue;
        const char *v = strchr(line, ':');
        if (!v)
            break;
        v++;
        while (*v == ' ' || *v == '\t')
            v++;
        snprintf(out, cap, "%s", v);
        out[strcspn(out, "\n")] = '\0';
        break;
    }
    fclose(f);
}

/* Bytes of this process on transparent huge pages (0 if not known). */
static uint64_t huge_page_bytes(void)
{
    FILE *f = fopen("/proc/self/smaps_rollup", "r");
    if (!f)
        return 0;
    char line[256];
    unsigned long long kb = 0;
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "AnonHugePages: %llu kB", &kb) == 1)
            break;
    fclose(f);
    return (uint64_t)kb * 1024u;
}

static double item_value(const char *name)
{
    const struct cost_model *m = cost_paper();
    for (unsigned i = 0; i < cost_item_count(); i++)
        if (strcmp(cost_item_name(i), name) == 0)
            return cost_item_value(m, i);
    return 0.0;
}

enum err_status table1_run(const struct table1_opts *opts, struct table1_result *r,
                           struct err *e)
{
    struct table1_opts o = opts ? *opts : (struct table1_opts){0};
    if (o.bytes == 0)
        o.bytes = DEFAULT_BYTES;
    if (o.loads == 0)
        o.loads = DEFAULT_LOADS;
    if (o.repeats == 0)
        o.repeats = DEFAULT_REPEATS;
    if (o.bytes < MIN_BYTES)
        return err_set(e, ERR_USAGE, "table1: buffer of %zu bytes: it must be at least %zu",
                       o.bytes, MIN_BYTES);
    if (o.loads > MAX_LOADS || o.repeats > MAX_REPEATS)
        return err_set(e, ERR_USAGE,
                       "table1: %u loads x %u repeats: at most %u loads and %u repeats", o.loads,
                       o.repeats, MAX_LOADS, MAX_REPEATS);
    if ((unsigned)o.mode > DMA_EAGER)
        return err_set(e, ERR_USAGE, "table1: DMA mode %d is not one of prefetch, checking, eager",
                       (int)o.mode);
    o.bytes = o.bytes / 4096 * 4096;
    o.loads = (o.loads + TABLE1_INFLIGHT - 1) / TABLE1_INFLIGHT * TABLE1_INFLIGHT;

    struct job j = {.o = o};
    uint8_t *buf = aligned_alloc(4096, o.bytes);
    j.ns = calloc((size_t)TABLE1_NPATTERNS * o.repeats, sizeof *j.ns);
    j.loop = calloc(o.repeats, sizeof *j.loop);
    if (!buf || !j.ns || !j.loop) {
        free(buf);
        free(j.ns);
        free(j.loop);
        return err_set(e, ERR_NOMEM, "table1: out of memory for a %zu-byte buffer", o.bytes);
    }
    /* 2 MiB pages where the kernel allows: with 4 KiB pages a random load over
     * the buffer also misses the TLB, and on a virtual machine the nested page
     * walk can cost more than the DRAM access that the table is about. */
    if (!o.small_pages)
        (void)madvise(buf, o.bytes, MADV_HUGEPAGE);
    /* Filling also faults every page in before anything is timed. */
    for (size_t off = 0; off < o.bytes; off += 8) {
        uint64_t v = expected(off);
        memcpy(buf + off, &v, 8);
    }
    j.buf = buf;
    uint64_t huge = huge_page_bytes();

    struct spe_desc d = {.workers = 1, .dma = o.mode};
    enum err_status st = spe_run(&d, prog_table1, &j, NULL, e);
    if (st == ERR_OK) {
        memset(r, 0, sizeof *r);
        r->opts = o;
        r->clock_hz = cost_paper()->clock_hz;
        r->huge_page_bytes = huge;
        cpu_name(r->cpu, sizeof r->cpu);
        qsort(j.loop, o.repeats, sizeof *j.loop, cmp_double);
        r->loop_ns = median_sorted(j.loop, o.repeats);
        for (unsigned p = 0; p < TABLE1_NPATTERNS; p++) {
            struct table1_row *row = &r->rows[p];
            double *v = j.ns + (size_t)p * o.repeats;
            memcpy(row->ns, v, o.repeats * sizeof *v);
            qsort(v, o.repeats, sizeof *v, cmp_double);
            row->name = patterns[p].name;
            row->column = patterns[p].column;
            row->method = patterns[p].method;
            row->modelled_cycles = item_value(patterns[p].item);
            row->modelled_ns = row->modelled_cycles / r->clock_hz * 1e9;
            row->modelled_run_cycles = cost_cycles(cost_paper(), &j.ctr[p], NULL) / o.loads;
            row->ns_median = median_sorted(v, o.repeats);
            row->ns_min = v[0];
            row->ns_max = v[o.repeats - 1];
            uint64_t acc = j.ctr[p].swc_hits + j.ctr[p].swc_misses;
            row->swc_hit_rate = acc ? (double)j.ctr[p].swc_hits / (double)acc : 0.0;
        }
    } else {
        err_prefix(e, "table1: ");
    }
    free(buf);
    free(j.ns);
    free(j.loop);
    return st;
}

/* How much faster the async pattern is than its sync one, measured and modelled. */
static void speedup(const struct table1_result *r, enum table1_pattern sync,
                    enum table1_pattern async, double *measured, double *modelled)
{
    const struct table1_row *s = &r->rows[sync], *a = &r->rows[async];
    *measured = a->ns_median > 0 ? s->ns_median / a->ns_median : 0.0;
    *modelled = a->modelled_cycles > 0 ? s->modelled_cycles / a->modelled_cycles : 0.0;
}

void table1_print(const struct table1_result *r, FILE *out)
{
    const struct table1_opts *o = &r->opts;
    fprintf(out, "Table 1: cost of loading 8 bytes from main memory (paper §3.4)\n");
    fprintf(out,
            "  modelled: Cell B.E. SPE cycles, the cost model's constants (cell/cost.c, the "
            "paper's Table 1), and ns at %.1f GHz;\n"
            "            'from counts' = the model applied to this run's own event counts, per "
            "load\n",
            r->clock_hz / 1e9);
    fprintf(out,
            "  measured: ns per load on %s through the cellrt runtime: 1 worker, DMA mode %s,\n"
            "            %zu MiB buffer, %u random 8-byte loads per pattern (random 128-byte "
            "line, random word),\n"
            "            %s pages (%llu MiB on huge pages); each load's address depends on the "
            "last checked word,\n"
            "            median of %u repeats (min - max); the loop alone costs %.2f ns per "
            "load (not subtracted)\n\n",
            r->cpu, spe_dma_mode_name(o->mode), o->bytes >> 20, o->loads,
            o->small_pages ? "4 KiB" : "2 MiB transparent huge",
            (unsigned long long)(r->huge_page_bytes >> 20), o->repeats, r->loop_ns);
    fprintf(out, "  %-14s | %8s %8s %11s | %9s %19s | %s\n", "pattern", "modelled", "ns",
            "from counts", "measured", "(min - max) ns", "method");
    fprintf(out, "  %-14s | %8s %8s %11s | %9s %19s |\n", "", "cycles", "@3.2GHz", "cycles",
            "ns", "");
    for (unsigned p = 0; p < TABLE1_NPATTERNS; p++) {
        const struct table1_row *w = &r->rows[p];
        char range[40];
        snprintf(range, sizeof range, "(%.1f - %.1f)", w->ns_min, w->ns_max);
        fprintf(out, "  %-14s | %8.0f %8.1f %11.0f | %9.1f %19s | %s", w->column,
                w->modelled_cycles, w->modelled_ns, w->modelled_run_cycles, w->ns_median, range,
                w->method);
        if (p == TABLE1_swc || p == TABLE1_swc_hot)
            fprintf(out, "; hit rate %.3f", w->swc_hit_rate);
        fputc('\n', out);
    }
    double dm, dmod, am, amod;
    speedup(r, TABLE1_dma_sync, TABLE1_dma_async, &dm, &dmod);
    speedup(r, TABLE1_atomic_sync, TABLE1_atomic_async, &am, &amod);
    fprintf(out,
            "\n  latency hidden by %u loads in flight: DMA async is %.2fx faster than DMA sync "
            "(modelled %.2fx),\n"
            "  atomic async %.2fx faster than atomic sync (modelled %.2fx)\n",
            TABLE1_INFLIGHT, dm, dmod, am, amod);
    if (o->mode == DMA_EAGER)
        fprintf(out, "  (DMA mode eager copies at issue; the CPU still overlaps the independent "
                     "copies of one batch while they fit its out-of-order window)\n");
}

struct cJSON *table1_json(const struct table1_result *r)
{
    cJSON *root = cJSON_CreateObject();
    cJSON *method = cJSON_AddObjectToObject(root, "method");
    cJSON *rows = cJSON_AddArrayToObject(root, "patterns");
    cJSON *hidden = cJSON_AddObjectToObject(root, "latency_hidden");
    if (!root || !method || !rows || !hidden) {
        cJSON_Delete(root);
        return NULL;
    }
    cJSON_AddStringToObject(root, "table", "table1");
    cJSON_AddStringToObject(method, "modelled",
                            "cost-model constants (cell/cost.c) = the paper's Table 1, Cell SPE "
                            "cycles per 8-byte load");
    cJSON_AddNumberToObject(method, "modelled_clock_hz", r->clock_hz);
    cJSON_AddStringToObject(method, "measured",
                            "ns per random 8-byte load on this CPU through the cellrt runtime, "
                            "1 worker, median over repeats");
    cJSON_AddStringToObject(method, "cpu", r->cpu);
    cJSON_AddStringToObject(method, "dma_mode", spe_dma_mode_name(r->opts.mode));
    cJSON_AddNumberToObject(method, "bytes", (double)r->opts.bytes);
    cJSON_AddNumberToObject(method, "loads", r->opts.loads);
    cJSON_AddNumberToObject(method, "repeats", r->opts.repeats);
    cJSON_AddNumberToObject(method, "inflight", TABLE1_INFLIGHT);
    cJSON_AddNumberToObject(method, "loop_ns", r->loop_ns);
    cJSON_AddBoolToObject(method, "huge_pages_requested", !r->opts.small_pages);
    cJSON_AddNumberToObject(method, "huge_page_bytes", (double)r->huge_page_bytes);
    for (unsigned p = 0; p < TABLE1_NPATTERNS; p++) {
        const struct table1_row *w = &r->rows[p];
        cJSON *row = cJSON_CreateObject();
        if (!row || !cJSON_AddItemToArray(rows, row)) {
            cJSON_Delete(row);
            cJSON_Delete(root);
            return NULL;
        }
        cJSON_AddStringToObject(row, "name", w->name);
        cJSON_AddStringToObject(row, "paper_column", w->column);
        cJSON_AddStringToObject(row, "method", w->method);
        cJSON *mod = cJSON_AddObjectToObject(row, "modelled");
        cJSON_AddNumberToObject(mod, "cycles", w->modelled_cycles);
        cJSON_AddNumberToObject(mod, "ns", w->modelled_ns);
        cJSON_AddNumberToObject(mod, "run_cycles", w->modelled_run_cycles);
        cJSON *mea = cJSON_AddObjectToObject(row, "measured");
        cJSON_AddNumberToObject(mea, "ns_median", w->ns_median);
        cJSON_AddNumberToObject(mea, "ns_min", w->ns_min);
        cJSON_AddNumberToObject(mea, "ns_max", w->ns_max);
        if (p == TABLE1_swc || p == TABLE1_swc_hot)
            cJSON_AddNumberToObject(mea, "swc_hit_rate", w->swc_hit_rate);
    }
    double dm, dmod, am, amod;
    speedup(r, TABLE1_dma_sync, TABLE1_dma_async, &dm, &dmod);
    speedup(r, TABLE1_atomic_sync, TABLE1_atomic_async, &am, &amod);
    cJSON *d = cJSON_AddObjectToObject(hidden, "dma_async_vs_sync");
    cJSON_AddNumberToObject(d, "measured", dm);
    cJSON_AddNumberToObject(d, "modelled", dmod);
    cJSON *a = cJSON_AddObjectToObject(hidden, "atomic_async_vs_sync");
    cJSON_AddNumberToObject(a, "measured", am);
    cJSON_AddNumberToObject(a, "modelled", amod);
    return root;
}
