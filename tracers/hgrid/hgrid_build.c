/* Host-side build of the hierarchical grid (paper §3.8): the top grid as in
 * grid_build.c, then an 8x8x8 sub-grid in every cell holding more than the
 * threshold of triangles, its triangles inserted into the sub-cells with the
 * same padded separating-axis test. See hgrid.h for the layout. */
#include "tracers/hgrid/hgrid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scenes/scene.h"
#include "cell/clock.h"
#include "cell/host_alloc.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"

/* Growable arrays of the sub-grids' records and packets, and a reference list. */
struct build {
    struct grid_cell *cells;
    size_t ncells, cap_cells;
    struct grid_packet *packets;
    size_t npackets, cap_packets;
    uint32_t *sub_of; /* per triangle reference: its sub-cell */
    uint32_t *tri_of; /* per triangle reference: the triangle */
    size_t nrefs, cap_sub, cap_tri;
};

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 1;
    size_t c = *cap ? *cap : 1024;
    while (c < need)
        c *= 2;
    void *q = realloc(*p, c * elem);
    if (!q)
        return 0;
    *p = q;
    *cap = c;
    return 1;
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

/* Builds the sub-grid of top cell c holding prims[0..n-1] into rec. Sub-cell
 * records go to b->cells (their packets' ea are fixed up at the end, when
 * the packet array has stopped moving). */
static int build_subgrid(const struct scene *s, const struct grid *g, uint32_t c,
                         const uint32_t *prims, uint32_t n, bool watertight, struct build *b,
                         struct hgrid_record *rec, uint32_t *count)
{
    const struct grid_params *gp = &g->p;
    /* Sub-cells are padded by the top cell's padding (not an eighth of it):
     * every triangle that reached the top cell through its padding reaches
     * a sub-cell too. */
    float pad_floor = grid_pad_floor(gp);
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
    const float *lo = sub.lo, *cs = sub.cs;
    b->nrefs = 0;
    memset(count, 0, HGRID_SUBCELLS * sizeof *count);
    uint32_t cells[HGRID_SUBCELLS];
    for (uint32_t i = 0; i < n; i++) {
        uint32_t m = grid_tri_cells((const float(*)[3])s->tris[prims[i]].v, &sub, cells,
                                    HGRID_SUBCELLS); /* at most every sub-cell: it fits */
        if (!grow((void **)&b->sub_of, &b->cap_sub, b->nrefs + m, sizeof *b->sub_of) ||
            !grow((void **)&b->tri_of, &b->cap_tri, b->nrefs + m, sizeof *b->tri_of))
            return 0;
        for (uint32_t k = 0; k < m; k++) {
            b->sub_of[b->nrefs] = cells[k];
            b->tri_of[b->nrefs] = prims[i];
            b->nrefs++;
            count[cells[k]]++;
        }
    }
    /* Records of the non-empty sub-cells in sub-cell order; their packets follow. */
    memset(rec, 0, sizeof *rec);
    rec->ntris = n;
    rec->subcells = (ea_t)b->ncells; /* an index until the array is final */
    uint64_t first_packet[HGRID_SUBCELLS];
    uint32_t lane_of[HGRID_SUBCELLS];
    size_t record_of[HGRID_SUBCELLS];
    for (uint32_t k = 0; k < HGRID_SUBCELLS; k++) {
        if (!count[k])
            continue;
        rec->mask[k / 64] |= 1ull << (k % 64);
        rec->nsub++;
        uint32_t np = (count[k] + 3) / 4;
        if (!grow((void **)&b->cells, &b->cap_cells, b->ncells + 1, sizeof *b->cells) ||
            !grow((void **)&b->packets, &b->cap_packets, b->npackets + np, sizeof *b->packets))
            return 0;
        record_of[k] = b->ncells;
        b->cells[b->ncells++] = (struct grid_cell){.ntris = count[k], .packets = (ea_t)b->npackets};
        first_packet[k] = b->npackets;
        lane_of[k] = 0;
        for (uint32_t l = count[k]; l < np * 4; l++)
            grid_pad_lane(&b->packets[b->npackets + l / 4], (int)(l % 4), gp);
        b->npackets += np;
    }
    for (size_t r = 0; r < b->nrefs; r++) {
        uint32_t k = b->sub_of[r], l = lane_of[k]++;
        grid_pack(&b->packets[first_packet[k] + l / 4], (int)(l % 4), s, b->tri_of[r], watertight);
    }
    for (uint32_t k = 0; k < HGRID_SUBCELLS; k++) {
        if (!count[k])
            continue;
        uint32_t kc[3] = {k % HGRID_SUB, (k / HGRID_SUB) % HGRID_SUB, k / (HGRID_SUB * HGRID_SUB)};
        float slo[3];
        for (int a = 0; a < 3; a++)
            slo[a] = lo[a] + (float)kc[a] * cs[a];
        struct grid_cell *sc = &b->cells[record_of[k]];
        sc->box = grid_box_code(&b->packets[first_packet[k]], grid_cell_npackets(sc), watertight,
                                slo, cs, pad_floor);
    }
    return 1;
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
    uint32_t *prims = malloc((size_t)(g->max_tris ? g->max_tris : 1) * sizeof *prims);
    uint32_t *count = malloc(HGRID_SUBCELLS * sizeof *count);
    struct build b = {0};
    int ok = h->ranks && h->records && prims && count;
    /* Sub-cells narrower than the top grid's own floor (GRID_MIN_CELL_STEPS
     * float steps, grid.h) would round onto each other: then no cell gets
     * a sub-grid. */
    double step = grid_coord_step(&g->p);
    bool subgrids = true;
    for (int a = 0; a < 3; a++)
        subgrids &= (double)g->p.cell_size[a] / HGRID_SUB >= GRID_MIN_CELL_STEPS * step;
    h->too_fine = !subgrids;
    uint32_t r = 0;
    for (uint32_t c = 0; ok && c < ncells; c++) {
        if (c % HGRID_RANK_BLOCK == 0)
            h->ranks[c / HGRID_RANK_BLOCK] = r;
        const struct grid_cell *gc = &g->cells[c];
        if (!gc->ntris)
            continue;
        struct hgrid_record *rec = &h->records[r++];
        if (gc->ntris <= threshold || !subgrids) {
            plain_record(rec, gc);
            continue;
        }
        uint32_t n = cell_prims(g, c, prims);
        size_t cells_before = b.ncells, packets_before = b.npackets;
        ok = build_subgrid(s, g, c, prims, n, desc->watertight, &b, rec, count);
        if (ok && rec->nsub == 0) {
            /* No sub-cell holds a triangle (they only graze the cell): a
             * sub-grid would give the walk nothing to visit; keep the list. */
            b.ncells = cells_before;
            b.npackets = packets_before;
            plain_record(rec, gc);
            continue;
        }
        rec->box = gc->box;
        h->nsubgrids++;
        h->subrefs += b.nrefs;
    }
    if (ok) {
        h->subcells = host_alloc_zeroed(b.ncells * sizeof *h->subcells, 128);
        h->subpackets = host_alloc_zeroed(b.npackets * sizeof *h->subpackets, 128);
        ok = h->subcells && h->subpackets;
    }
    if (ok) {
        if (b.npackets) /* with no packets b.packets may be NULL */
            memcpy(h->subpackets, b.packets, b.npackets * sizeof *b.packets);
        for (size_t i = 0; i < b.ncells; i++) {
            h->subcells[i] = b.cells[i];
            h->subcells[i].packets = ea_from_ptr(&h->subpackets[b.cells[i].packets]);
        }
        for (uint32_t i = 0; i < r; i++)
            if (h->records[i].nsub)
                h->records[i].subcells = ea_from_ptr(&h->subcells[h->records[i].subcells]);
        h->nsubcells = b.ncells;
        h->nsubpackets = b.npackets;
    }
    build_phase_end(stats, "hgrid: sub-grids of the dense cells", &phase_t0, clock_now_ms());
    free(b.cells);
    free(b.packets);
    free(b.sub_of);
    free(b.tri_of);
    free(prims);
    free(count);
    if (!ok) {
        hgrid_free(h);
        return err_set(e, ERR_NOMEM, "hgrid build: out of memory");
    }
    h->nonempty = r;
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
