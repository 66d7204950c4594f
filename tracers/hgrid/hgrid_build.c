/* Host-side build of the hierarchical grid (paper §3.8): the top grid as in
 * grid_build.c, then an 8x8x8 sub-grid in every cell holding more than the
 * threshold of triangles, its triangles inserted into the sub-cells with the
 * grid's own insertion (grid_tri_cells). See hgrid.h for the layout.
 *
 * The sub-grids are built in two passes over the dense cells, each on the
 * build's threads, which take chunks of dense cells in turn:
 *   sort  each dense cell's triangles into its sub-cells: its record's mask,
 *         and per chunk the sub-cells' counts and triangles in sub-cell order;
 *   pack  after the counts have laid out every sub-cell record and packet,
 *         the packets and records written where they belong.
 * Between them the top grid's packets shrink to those of the plain cells,
 * so the dense cells' triangles are never held as packets twice. Arrays are
 * allocated once at their final size; the result is the same for any
 * thread count (positions follow the cell order, not the threads). */
#include "tracers/hgrid/hgrid.h"

#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "scenes/scene.h"
#include "cell/clock.h"
#include "cell/host_alloc.h"
#include "tracers/build_threads.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"

/* Dense cells per chunk of either pass. */
#define SUBGRID_CHUNK 8u

/* A top cell above the threshold. */
struct dense {
    uint32_t cell, rec;          /* its top cell and its record */
    uint32_t nsub, npackets;     /* after the sort: its non-empty sub-cells and their packets */
    uint64_t first_sub, first_packet; /* after the layout: where they go */
};

/* What the sort leaves for the pack, per chunk: for each of its dense cells
 * in order, for each non-empty sub-cell in sub-cell order, the count of its
 * triangles (counts) and the triangles themselves (tris). */
struct sorted {
    uint32_t *counts, *tris;
    size_t ncounts, ntris, cap_counts, cap_tris;
};

struct subgrid_job {
    const struct scene *s;
    struct hgrid *h;
    bool watertight;
    float pad_floor;
    struct dense *dense;
    uint32_t ndense;
    struct sorted *chunks;
    uint32_t nchunks;
    _Atomic uint32_t next_chunk;
    unsigned nthreads_asked;     /* desc->build_threads */
    _Atomic bool failed;         /* out of memory */
};

static bool grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return true;
    size_t c = *cap ? *cap : 1024;
    while (c < need)
        c *= 2;
    void *q = realloc(*p, c * elem);
    if (!q)
        return false;
    *p = q;
    *cap = c;
    return true;
}

/* The triangles of top cell c, from the top grid's packets. */
static uint32_t cell_prims(const struct grid *g, uint32_t c, uint32_t *out)
{
    const struct grid_cell *rec = &g->cells[c];
    const struct grid_packet *p = ea_host_ptr(rec->packets);
    uint32_t n = 0;
    for (uint32_t i = 0; i < grid_cell_npackets(rec); i++)
        for (int k = 0; k < 4; k++)
            if (p[i].prim[k] != HIT_NONE)
                out[n++] = p[i].prim[k];
    return n;
}

/* The sub-grid over top cell c. Sub-cells are padded by the top cell's
 * padding (not an eighth of it): every triangle that reached the top cell
 * through its padding reaches a sub-cell too. */
static struct grid_space subgrid_space(const struct grid_params *gp, uint32_t c, float pad_floor)
{
    uint32_t rx = (uint32_t)gp->res[0], ry = (uint32_t)gp->res[1];
    uint32_t cc[3] = {c % rx, (c / rx) % ry, c / (rx * ry)};
    struct grid_space sub;
    for (int a = 0; a < 3; a++) {
        sub.cs[a] = gp->cell_size[a] / HGRID_SUB;
        sub.inv[a] = 1.0f / sub.cs[a];
        sub.lo[a] = gp->lo[a] + (float)cc[a] * gp->cell_size[a];
        sub.res[a] = HGRID_SUB;
        sub.pad[a] = grid_cell_pad(gp->cell_size[a], pad_floor);
    }
    return sub;
}

/* The record of a top cell without a sub-grid: the top grid's list. */
static void plain_record(struct hgrid_record *rec, const struct grid_cell *gc)
{
    memset(rec, 0, sizeof *rec);
    rec->packets = gc->packets;
    rec->ntris = gc->ntris;
    rec->npackets = grid_cell_npackets(gc);
    rec->box = gc->box;
}

/* A thread's scratch for the sort: a cell's triangles and their
 * (sub-cell, triangle) pairs. */
struct sub_ref {
    uint32_t sub, tri;
};

struct sort_scratch {
    uint32_t *prims;
    struct sub_ref *refs;
    size_t cap_refs;
};

/* Sorts dense cell d's triangles into its sub-cells: the record's mask,
 * d's counts, and the chunk's counts and triangles. */
static bool sort_cell(struct subgrid_job *j, struct dense *d, struct sort_scratch *w,
                      struct sorted *out)
{
    const struct grid *g = &j->h->top;
    struct grid_space sub = subgrid_space(&g->p, d->cell, j->pad_floor);
    uint32_t n = cell_prims(g, d->cell, w->prims);
    uint32_t count[HGRID_SUBCELLS] = {0}, cells[HGRID_SUBCELLS];
    size_t nrefs = 0;
    for (uint32_t i = 0; i < n; i++) {
        uint32_t m = grid_tri_cells((const float(*)[3])j->s->tris[w->prims[i]].v, &sub, cells,
                                    HGRID_SUBCELLS); /* at most every sub-cell: it fits */
        /* (a cell's references are numbered in 32 bits below) */
        if (nrefs + m > UINT32_MAX ||
            !grow((void **)&w->refs, &w->cap_refs, nrefs + m, sizeof *w->refs))
            return false;
        for (uint32_t k = 0; k < m; k++) {
            w->refs[nrefs++] = (struct sub_ref){cells[k], w->prims[i]};
            count[cells[k]]++;
        }
    }
    struct hgrid_record *rec = &j->h->records[d->rec];
    memset(rec, 0, sizeof *rec);
    rec->ntris = n;
    uint32_t start[HGRID_SUBCELLS], next = 0;
    for (uint32_t k = 0; k < HGRID_SUBCELLS; k++) {
        start[k] = next;
        next += count[k];
        if (!count[k])
            continue;
        rec->mask[k / 64] |= 1ull << (k % 64);
        d->nsub++;
        d->npackets += (count[k] + 3) / 4;
    }
    rec->nsub = d->nsub;
    if (!d->nsub) {
        /* No sub-cell holds a triangle (they only graze the cell): a
         * sub-grid would give the walk nothing to visit; keep the list. */
        plain_record(rec, &g->cells[d->cell]);
        return true;
    }
    if (!grow((void **)&out->counts, &out->cap_counts, out->ncounts + d->nsub,
              sizeof *out->counts) ||
        !grow((void **)&out->tris, &out->cap_tris, out->ntris + nrefs, sizeof *out->tris))
        return false;
    for (uint32_t k = 0; k < HGRID_SUBCELLS; k++)
        if (count[k])
            out->counts[out->ncounts++] = count[k];
    /* In sub-cell order, each sub-cell's triangles in the top cell's order. */
    uint32_t *tris = out->tris + out->ntris;
    for (size_t r = 0; r < nrefs; r++)
        tris[start[w->refs[r].sub]++] = w->refs[r].tri;
    out->ntris += nrefs;
    return true;
}

/* The next chunk of dense cells for this thread, or false when none is
 * left (or a thread ran out of memory). */
static bool take_chunk(struct subgrid_job *j, uint32_t *c, uint32_t *lo, uint32_t *hi)
{
    if (atomic_load(&j->failed) || !build_take(&j->next_chunk, j->nchunks, c))
        return false;
    *lo = *c * SUBGRID_CHUNK;
    *hi = *lo + SUBGRID_CHUNK < j->ndense ? *lo + SUBGRID_CHUNK : j->ndense;
    return true;
}

/* The sort on one thread. */
static void sort_range(void *arg, unsigned k, unsigned n)
{
    (void)k, (void)n;
    struct subgrid_job *j = arg;
    struct sort_scratch w = {
        .prims = malloc((size_t)(j->h->top.max_tris ? j->h->top.max_tris : 1) * sizeof *w.prims)};
    bool ok = w.prims != NULL;
    uint32_t c, lo, hi;
    while (ok && take_chunk(j, &c, &lo, &hi))
        for (uint32_t d = lo; ok && d < hi; d++)
            ok = sort_cell(j, &j->dense[d], &w, &j->chunks[c]);
    if (!ok)
        atomic_store(&j->failed, true);
    free(w.prims);
    free(w.refs);
}

/* Writes dense cell d's sub-cell records and packets from the sort's
 * counts and triangles (*counts and *tris advance past them). */
static void pack_cell(const struct subgrid_job *j, const struct dense *d, const uint32_t **counts,
                      const uint32_t **tris)
{
    struct hgrid *h = j->h;
    const struct grid_params *gp = &h->top.p;
    struct hgrid_record *rec = &h->records[d->rec];
    struct grid_space sub = subgrid_space(gp, d->cell, j->pad_floor);
    struct grid_cell *sc = &h->subcells[d->first_sub];
    struct grid_packet *pk = &h->subpackets[d->first_packet];
    for (uint32_t k = 0; k < HGRID_SUBCELLS; k++) {
        if (!(rec->mask[k / 64] >> (k % 64) & 1u))
            continue;
        uint32_t n = *(*counts)++, np = (n + 3) / 4;
        for (uint32_t l = 0; l < n; l++)
            grid_pack(&pk[l / 4], (int)(l % 4), j->s, (*tris)[l], j->watertight);
        for (uint32_t l = n; l < np * 4; l++)
            grid_pad_lane(&pk[l / 4], (int)(l % 4), gp);
        *tris += n;
        uint32_t kc[3] = {k % HGRID_SUB, (k / HGRID_SUB) % HGRID_SUB, k / (HGRID_SUB * HGRID_SUB)};
        float slo[3];
        for (int a = 0; a < 3; a++)
            slo[a] = sub.lo[a] + (float)kc[a] * sub.cs[a];
        *sc = (struct grid_cell){.ntris = n, .packets = ea_from_ptr(pk)};
        sc->box = grid_box_code(pk, np, j->watertight, slo, sub.cs, j->pad_floor);
        sc++;
        pk += np;
    }
    rec->subcells = ea_from_ptr(&h->subcells[d->first_sub]);
    rec->box = h->top.cells[d->cell].box;
}

/* The pack on one thread. */
static void pack_range(void *arg, unsigned k, unsigned n)
{
    (void)k, (void)n;
    struct subgrid_job *j = arg;
    uint32_t c, lo, hi;
    while (take_chunk(j, &c, &lo, &hi)) {
        const uint32_t *counts = j->chunks[c].counts, *tris = j->chunks[c].tris;
        for (uint32_t d = lo; d < hi; d++)
            if (j->dense[d].nsub)
                pack_cell(j, &j->dense[d], &counts, &tris);
    }
}

/* The top grid's packets cut down to the plain cells' (in cell order),
 * their records and the top grid's cells pointed at them; a sub-gridded
 * cell keeps its count and box but no packets. */
static bool keep_plain_packets(struct hgrid *h)
{
    struct grid *g = &h->top;
    uint64_t npackets = 0;
    for (uint32_t r = 0; r < h->nonempty; r++)
        npackets += h->records[r].nsub ? 0 : h->records[r].npackets;
    struct grid_packet *packets = host_alloc((size_t)npackets * sizeof *packets, 128);
    if (!packets)
        return false;
    host_alloc_zero_tail(packets, (size_t)npackets * sizeof *packets, 128);
    uint64_t next = 0;
    uint32_t r = 0;
    for (uint32_t c = 0; c < g->p.ncells; c++) {
        struct grid_cell *gc = &g->cells[c];
        if (!gc->ntris)
            continue;
        struct hgrid_record *rec = &h->records[r++];
        if (rec->nsub) {
            gc->packets = 0;
            continue;
        }
        memcpy(&packets[next], ea_host_ptr(gc->packets), rec->npackets * sizeof *packets);
        gc->packets = rec->packets = ea_from_ptr(&packets[next]);
        next += rec->npackets;
    }
    free(g->packets);
    g->packets = packets;
    g->npackets = npackets;
    return true;
}

/* The sub-grids of the dense cells (see the top of this file). */
static enum err_status build_subgrids(struct subgrid_job *j, struct err *e)
{
    struct hgrid *h = j->h;
    unsigned nthreads = build_thread_count(j->nthreads_asked);
    j->nchunks = (j->ndense + SUBGRID_CHUNK - 1) / SUBGRID_CHUNK;
    j->chunks = calloc(j->nchunks ? j->nchunks : 1, sizeof *j->chunks);
    if (!j->chunks)
        return err_set(e, ERR_NOMEM, "hgrid build: out of memory");
    atomic_init(&j->failed, false);
    atomic_init(&j->next_chunk, 0);
    build_parallel(nthreads, sort_range, j);
    if (atomic_load(&j->failed))
        return err_set(e, ERR_NOMEM,
                       "hgrid build: out of memory (or a cell of over 2^32 references) "
                       "sorting %u dense cells",
                       j->ndense);
    uint64_t nsub = 0, npackets = 0;
    for (uint32_t d = 0; d < j->ndense; d++) {
        j->dense[d].first_sub = nsub;
        j->dense[d].first_packet = npackets;
        nsub += j->dense[d].nsub;
        npackets += j->dense[d].npackets;
        h->nsubgrids += j->dense[d].nsub > 0;
    }
    for (uint32_t c = 0; c < j->nchunks; c++)
        h->subrefs += j->chunks[c].ntris;
    if (h->nsubgrids && !keep_plain_packets(h))
        return err_set(e, ERR_NOMEM, "hgrid build: out of memory for the plain cells' packets");
    size_t packet_bytes = (size_t)npackets * sizeof *h->subpackets;
    h->subcells = host_alloc_zeroed((size_t)nsub * sizeof *h->subcells, 128);
    h->subpackets = host_alloc(packet_bytes, 128);
    if (!h->subcells || !h->subpackets)
        return err_set(e, ERR_NOMEM, "hgrid build: out of memory for %llu sub-cells",
                       (unsigned long long)nsub);
    host_alloc_zero_tail(h->subpackets, packet_bytes, 128); /* the packets are written below */
    h->nsubcells = nsub;
    h->nsubpackets = npackets;
    atomic_store(&j->next_chunk, 0);
    build_parallel(nthreads, pack_range, j);
    return ERR_OK;
}

enum err_status hgrid_build(const struct scene *s, const struct tracer_desc *desc,
                            struct hgrid *h, struct build_stats *stats, struct err *e)
{
    memset(h, 0, sizeof *h);
    enum err_status st = grid_build(s, desc, &h->top, stats, e);
    if (st != ERR_OK)
        return st;
    double phase_t0 = clock_now_ms();
    struct grid *g = &h->top;
    uint32_t threshold = desc->hgrid_threshold ? desc->hgrid_threshold : HGRID_DEFAULT_THRESHOLD;
    uint32_t ncells = g->p.ncells, nblocks = (ncells + HGRID_RANK_BLOCK - 1) / HGRID_RANK_BLOCK;
    h->hp.threshold = threshold;
    h->hp.rank_bytes = (nblocks * 4 + 15) & ~15u;
    h->ranks = host_alloc_zeroed(h->hp.rank_bytes, 128);
    h->records = host_alloc_zeroed((size_t)g->nonempty * sizeof *h->records, 128);
    struct subgrid_job j = {.s = s, .h = h, .watertight = desc->watertight,
                            .pad_floor = grid_pad_floor(&g->p),
                            .nthreads_asked = desc->build_threads};
    j.dense = malloc((size_t)(g->nonempty ? g->nonempty : 1) * sizeof *j.dense);
    st = h->ranks && h->records && j.dense
             ? ERR_OK
             : err_set(e, ERR_NOMEM, "hgrid build: out of memory for %u records", g->nonempty);
    /* Sub-cells narrower than the top grid's own floor (GRID_MIN_CELL_STEPS
     * float steps, grid.h) would round onto each other: then no cell gets
     * a sub-grid. */
    double step = grid_coord_step(&g->p);
    bool subgrids = true;
    for (int a = 0; a < 3; a++)
        subgrids &= (double)g->p.cell_size[a] / HGRID_SUB >= GRID_MIN_CELL_STEPS * step;
    h->too_fine = !subgrids;
    uint32_t r = 0;
    for (uint32_t c = 0; st == ERR_OK && c < ncells; c++) {
        if (c % HGRID_RANK_BLOCK == 0)
            h->ranks[c / HGRID_RANK_BLOCK] = r;
        const struct grid_cell *gc = &g->cells[c];
        if (!gc->ntris)
            continue;
        if (gc->ntris > threshold && subgrids)
            j.dense[j.ndense++] = (struct dense){.cell = c, .rec = r};
        else
            plain_record(&h->records[r], gc);
        r++;
    }
    h->nonempty = r;
    if (st == ERR_OK)
        st = build_subgrids(&j, e);
    build_phase_end(stats, "hgrid: sub-grids of the dense cells", &phase_t0, clock_now_ms());
    for (uint32_t c = 0; c < j.nchunks && j.chunks; c++) {
        free(j.chunks[c].counts);
        free(j.chunks[c].tris);
    }
    free(j.chunks);
    free(j.dense);
    if (st != ERR_OK) {
        hgrid_free(h);
        return st;
    }
    h->hp.records = ea_from_ptr(h->records);
    h->hp.ranks = ea_from_ptr(h->ranks);
    return ERR_OK;
}

uint64_t hgrid_bytes(const struct hgrid *h)
{
    /* The top grid's 16-byte records are not read by hgrid workers. */
    return (uint64_t)h->top.p.bits_bytes + h->hp.rank_bytes +
           (uint64_t)h->nonempty * sizeof *h->records + h->top.npackets * sizeof(struct grid_packet) +
           h->nsubcells * sizeof *h->subcells + h->nsubpackets * sizeof *h->subpackets;
}

void hgrid_free(struct hgrid *h)
{
    grid_free(&h->top);
    free(h->records);
    free(h->ranks);
    free(h->subcells);
    free(h->subpackets);
    memset(h, 0, sizeof *h);
}
