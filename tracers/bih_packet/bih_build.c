/* Host-side ("PPU") build of the Bounding Interval Hierarchy: Wächter &
 * Keller 2006, "Instant Ray Tracing: The Bounding Interval Hierarchy"
 * (EGSR), §2.1-2.3 and §3.1; the paper's baseline (§4).
 *
 * The global heuristic: split the CANDIDATE box (at first the scene's box, a
 * kd-tree-like cell that ignores where the objects are) in the middle of its
 * longest axis, and partition the objects by the centres of their boxes. A
 * node stores the two clip planes of that partition (the left part's
 * maximum, the right part's minimum on the axis), so children may overlap or
 * leave a gap. When every object falls on one side, the candidate box is
 * halved towards it and the split retried, without a node; if that side's
 * objects leave enough of the node's extent empty, a one-sided node cuts the
 * empty space off first (W&K §3.1, "empty volume cut off"). Recursion stops
 * at the leaf size, at BIH_MAX_DEPTH, or when the candidate box can no longer
 * be halved in float.
 *
 * Every partition is one branchless pass over the node's objects (between
 * two buffers) that also gathers each side's object bounds and centre
 * bounds, so a retry that the centre bounds already decide costs no pass:
 * the build is O(N log N), O(N) per level.
 *
 * On threads (ours, --build-threads): the top of the tree is built on one
 * thread down to the subtrees of at most a 1/BIH_TASK_SHARE share of the
 * triangles (a share never under BIH_TASK_MIN), which the threads then take
 * in turn, each
 * into its own node array; the arrays are joined in subtree order. Where a
 * subtree starts does not depend on the thread count, and the node layout
 * (relayout) follows the tree, not the arrays: the BIH is the same, byte
 * for byte, for any thread count, and the same as the one-thread build. */
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell/clock.h"
#include "scenes/scene.h"
#include "tracers/bih_packet/bih.h"
#include "cell/host_alloc.h"
#include "tracers/build_threads.h"

/* A one-sided node is made when the objects leave more than this fraction of
 * the node's extent on the split axis empty (dimensionless). */
#define BIH_EMPTY_CUT 0.2f

/* The node and triangle arrays start on this boundary (bytes): a software
 * cache picks a line's set from address bits 7 and up, so arrays that moved
 * with the heap between runs would miss differently; at this alignment the
 * counts repeat for every cache of up to 64 KiB per way. */
#define BIH_ARRAY_ALIGN (64u * 1024u)

/* Nodes reserved per triangle at the start (the array grows as needed). */
#define BIH_NODES_PER_TRI_GUESS 1u

/* A subtree of at most 1/BIH_TASK_SHARE of the triangles, and of at least
 * BIH_TASK_MIN, is built as one task (a thread's unit of work). */
#define BIH_TASK_SHARE 64u
#define BIH_TASK_MIN 4096u

struct box {
    float lo[3], hi[3];
};

/* A triangle's box as the build moves it: records are partitioned in place,
 * so every pass reads memory in order (32 bytes, 16-byte aligned). */
struct prim {
    _Alignas(16) float lo[3];
    uint32_t id; /* the scene's triangle index */
    float hi[3];
    float pad;
};

/* Bounds of a set of objects: of their boxes and of their centres (x, y, z
 * in lanes 0..2; lane 3 is meaningless). */
struct bounds {
    v4f olo, ohi, clo, chi;
};

/* A subtree left for a task: its slot in the top of the tree and
 * subdivide()'s arguments. */
struct task {
    uint32_t slot, begin, end;
    struct box node, cand;
    struct bounds have;
    unsigned depth;
    bool in_other;
};

/* A build of the top of the tree (tasks set: subtrees of at most
 * task_prims are left to tasks) or of one task's subtree (into its own
 * nodes, its root at 0 and 1 unused, as the whole tree's). */
struct build {
    struct prim *prims;  /* the final order: a leaf is a range of them */
    struct prim *other;  /* the second buffer partitions write into */
    struct bih_node *nodes;
    uint32_t nnodes, cap;
    uint32_t leaf_size;
    bool failed;         /* out of memory or too many nodes */
    uint32_t leaves, empty_leaves, one_sided, depth, largest_leaf;
    struct task *tasks;  /* the top's build: the subtrees left */
    uint32_t ntasks, cap_tasks, task_prims;
};


static void bounds_empty(struct bounds *b)
{
    b->olo = b->clo = v4f_splat(INFINITY);
    b->ohi = b->chi = v4f_splat(-INFINITY);
}

static inline void bounds_add(struct bounds *b, const struct prim *p)
{
    v4f lo = v4f_load(p->lo), hi = v4f_load(p->hi);
    v4f c = v4f_mul(v4f_add(lo, hi), v4f_splat(0.5f));
    b->olo = v4f_min(lo, b->olo);
    b->ohi = v4f_max(hi, b->ohi);
    b->clo = v4f_min(c, b->clo);
    b->chi = v4f_max(c, b->chi);
}

static inline float lane(v4f v, unsigned a) { return v4f_extract(v, (int)a); }

/* A box's centre on axis a, exactly as bounds_add computes it. */
static inline float centre(const struct prim *p, unsigned a) { return (p->lo[a] + p->hi[a]) * 0.5f; }

/* Two consecutive node slots (a child pair at an even index); UINT32_MAX on failure. */
static uint32_t alloc_pair(struct build *b)
{
    if (b->nnodes + 2 > b->cap) {
        uint64_t cap = (uint64_t)b->cap * 2;
        if (cap > BIH_INDEX_MASK + 1ull) {
            cap = BIH_INDEX_MASK + 1ull;
            if (b->nnodes + 2 > cap) {
                b->failed = true;
                return UINT32_MAX;
            }
        }
        struct bih_node *p = realloc(b->nodes, (size_t)cap * sizeof *p);
        if (!p) {
            b->failed = true;
            return UINT32_MAX;
        }
        b->nodes = p;
        b->cap = (uint32_t)cap;
    }
    uint32_t i = b->nnodes;
    b->nnodes += 2;
    return i;
}

/* A leaf of records [first, first + count); in_other: they are still in the
 * second buffer and move to the final one. */
static void make_leaf(struct build *b, uint32_t slot, uint32_t first, uint32_t count,
                      unsigned depth, bool in_other)
{
    if (in_other)
        memcpy(&b->prims[first], &b->other[first], (size_t)count * sizeof *b->prims);
    b->nodes[slot] = (struct bih_node){.word = (BIH_AXIS_LEAF << BIH_INDEX_BITS) | first,
                                       .leaf = {count, 0}};
    b->leaves++;
    if (count == 0)
        b->empty_leaves++;
    if (count > b->largest_leaf)
        b->largest_leaf = count;
    if (depth > b->depth)
        b->depth = depth;
}

static void make_inner(struct build *b, uint32_t slot, unsigned axis, uint32_t child, float left,
                       float right)
{
    b->nodes[slot] = (struct bih_node){.word = ((uint32_t)axis << BIH_INDEX_BITS) | child,
                                       .clip = {left, right}};
}

static unsigned longest_axis(const struct box *c)
{
    float ex = c->hi[0] - c->lo[0], ey = c->hi[1] - c->lo[1], ez = c->hi[2] - c->lo[2];
    if (ex >= ey && ex >= ez)
        return 0;
    return ey >= ez ? 1 : 2;
}

/* Partitions src[begin, end) by centre < split on axis a into dst[begin,
 * end); returns the first right index and each side's bounds. Branchless
 * (the side is data, not control): every record is written to both ends,
 * and the end it belongs to advances; a record written to the wrong end is
 * overwritten later. */
static uint32_t partition(const struct prim *src, struct prim *dst, uint32_t begin,
                          uint32_t end, unsigned a, float split, struct bounds *left,
                          struct bounds *right)
{
    uint32_t lo = begin, hi = end - 1;
    for (uint32_t i = begin; i < end; i++) {
        const struct prim *p = &src[i];
        unsigned is_left = centre(p, a) < split;
        dst[lo] = *p;
        dst[hi] = *p;
        lo += is_left;
        hi -= 1u - is_left;
    }
    /* Each side's bounds in a second, sequential pass: accumulating them in
     * the first one makes every record wait for the previous one's. */
    bounds_empty(left);
    bounds_empty(right);
    for (uint32_t i = begin; i < lo; i++)
        bounds_add(left, &dst[i]);
    for (uint32_t i = lo; i < end; i++)
        bounds_add(right, &dst[i]);
    return lo;
}

/* Leaves subtree t to a task. */
static void leave_task(struct build *b, struct task t)
{
    if (b->ntasks == b->cap_tasks) {
        uint32_t cap = b->cap_tasks ? 2 * b->cap_tasks : 256;
        struct task *p = realloc(b->tasks, (size_t)cap * sizeof *p);
        if (!p) {
            b->failed = true;
            return;
        }
        b->tasks = p;
        b->cap_tasks = cap;
    }
    b->tasks[b->ntasks++] = t;
}

/* Builds the subtree of prims[begin, end) into node slot. node is the region
 * the clip planes above leave this node, cand its candidate box, have the
 * bounds of its objects. Recurses on left children, iterates on right ones. */
static void subdivide(struct build *b, uint32_t slot, uint32_t begin, uint32_t end,
                      struct box node, struct box cand, struct bounds have, unsigned depth,
                      bool in_other)
{
    for (;;) {
        uint32_t n = end - begin;
        if (b->failed)
            return;
        if (b->task_prims && n <= b->task_prims && n > b->leaf_size && depth < BIH_MAX_DEPTH) {
            leave_task(b, (struct task){slot, begin, end, node, cand, have, depth, in_other});
            return;
        }
        if (n <= b->leaf_size || depth >= BIH_MAX_DEPTH) {
            make_leaf(b, slot, begin, n, depth, in_other);
            return;
        }
        unsigned a = longest_axis(&cand);
        float split = 0.5f * (cand.lo[a] + cand.hi[a]);
        if (!(split > cand.lo[a] && split < cand.hi[a])) {
            /* The candidate box is down to float precision (or flat): the
             * objects cannot be told apart by it, e.g. identical triangles. */
            make_leaf(b, slot, begin, n, depth, in_other);
            return;
        }
        struct bounds l, r;
        uint32_t mid;
        /* The centre bounds decide a one-sided split without a pass. */
        if (lane(have.clo, a) >= split)
            mid = begin;
        else if (lane(have.chi, a) < split)
            mid = end;
        else
        {
            const struct prim *src = in_other ? b->other : b->prims;
            struct prim *dst = in_other ? b->prims : b->other;
            mid = partition(src, dst, begin, end, a, split, &l, &r);
            in_other = !in_other;
        }

        if (mid == begin || mid == end) {
            bool all_left = mid == end;
            float ext = node.hi[a] - node.lo[a];
            float ohi = lane(have.ohi, a), olo = lane(have.olo, a);
            float empty = all_left ? node.hi[a] - ohi : olo - node.lo[a];
            if (empty > BIH_EMPTY_CUT * ext && depth + 1 < BIH_MAX_DEPTH) {
                /* One-sided node: the empty child is an empty leaf behind an
                 * infinite clip plane, so no ray enters it. */
                uint32_t pair = alloc_pair(b);
                if (pair == UINT32_MAX)
                    return;
                if (all_left) {
                    make_inner(b, slot, a, pair, ohi, INFINITY);
                    make_leaf(b, pair + 1, end, 0, depth + 1, false);
                    slot = pair;
                    node.hi[a] = ohi;
                } else {
                    make_inner(b, slot, a, pair, -INFINITY, olo);
                    make_leaf(b, pair, begin, 0, depth + 1, false);
                    slot = pair + 1;
                    node.lo[a] = olo;
                }
                b->one_sided++;
                depth++;
            }
            /* Retry on the half of the candidate box that holds the objects. */
            if (all_left)
                cand.hi[a] = split;
            else
                cand.lo[a] = split;
            continue;
        }

        uint32_t pair = alloc_pair(b);
        if (pair == UINT32_MAX)
            return;
        make_inner(b, slot, a, pair, lane(l.ohi, a), lane(r.olo, a));
        struct box ln = node, lc = cand, rn = node, rc = cand;
        ln.hi[a] = lane(l.ohi, a);
        lc.hi[a] = split;
        rn.lo[a] = lane(r.olo, a);
        rc.lo[a] = split;
        subdivide(b, pair, begin, mid, ln, lc, l, depth + 1, in_other);
        slot = pair + 1;
        begin = mid;
        node = rn;
        cand = rc;
        have = r;
        depth++;
    }
}

/* The tasks' subtrees, each into its own build, taken in turn. */
struct task_job {
    const struct build *top;
    struct build *sub; /* one per task */
    _Atomic uint32_t next;
};

static void run_tasks(void *arg, unsigned k, unsigned n)
{
    (void)k, (void)n;
    struct task_job *j = arg;
    uint32_t i;
    while (build_take(&j->next, j->top->ntasks, &i)) {
        const struct task *t = &j->top->tasks[i];
        struct build *b = &j->sub[i];
        *b = (struct build){.prims = j->top->prims, .other = j->top->other,
                            .leaf_size = j->top->leaf_size,
                            .cap = 2 * (t->end - t->begin) + 16}; /* seldom outgrown */
        b->nodes = malloc((size_t)b->cap * sizeof *b->nodes);
        if (!b->nodes) {
            b->failed = true;
            continue;
        }
        b->nnodes = 2; /* the root at 0; 1 is not used, and dropped in the join */
        b->nodes[1] = (struct bih_node){0};
        subdivide(b, 0, t->begin, t->end, t->node, t->cand, t->have, t->depth, t->in_other);
    }
}

/* Node n of a task's array as it reads once the array sits at base. */
static struct bih_node rebase(struct bih_node n, uint32_t base)
{
    if (n.word >> BIH_INDEX_BITS != BIH_AXIS_LEAF)
        n.word = (n.word & ~BIH_INDEX_MASK) | ((n.word & BIH_INDEX_MASK) - 2 + base);
    return n;
}

/* Appends each task's nodes to the top's, in task order, and puts its root
 * in its slot; frees them. False when out of memory or node indices. */
static bool join_tasks(struct build *top, struct build *sub)
{
    uint64_t total = top->nnodes;
    bool ok = !top->failed;
    for (uint32_t i = 0; i < top->ntasks; i++) {
        ok &= !sub[i].failed;
        total += sub[i].nnodes >= 2 ? sub[i].nnodes - 2 : 0;
    }
    ok &= total <= BIH_INDEX_MASK + 1ull;
    struct bih_node *nodes = ok ? realloc(top->nodes, (size_t)total * sizeof *nodes) : NULL;
    if (nodes) {
        top->nodes = nodes;
        top->cap = (uint32_t)total;
    }
    for (uint32_t i = 0; i < top->ntasks; i++) {
        struct build *b = &sub[i];
        if (nodes) {
            uint32_t base = top->nnodes; /* even: both arrays hold whole pairs */
            for (uint32_t k = 2; k < b->nnodes; k++)
                nodes[base + k - 2] = rebase(b->nodes[k], base);
            nodes[top->tasks[i].slot] = rebase(b->nodes[0], base);
            top->nnodes += b->nnodes - 2;
            top->leaves += b->leaves;
            top->empty_leaves += b->empty_leaves;
            top->one_sided += b->one_sided;
            top->depth = b->depth > top->depth ? b->depth : top->depth;
            top->largest_leaf = b->largest_leaf > top->largest_leaf ? b->largest_leaf
                                                                    : top->largest_leaf;
        }
        free(b->nodes);
    }
    if (!nodes)
        top->failed = true;
    return nodes != NULL;
}

void bih_destroy(struct tracer *t)
{
    if (!t)
        return;
    free(t->lines);
    free(t->tris);
    free(t);
}

static void build_free(struct build *b)
{
    free(b->prims);
    free(b->other);
    free(b->nodes);
    free(b->tasks);
}

#define PAIRS_PER_LINE (BIH_NODES_PER_LINE / 2)

/* Renumbers the child pairs so that each 128-byte line holds a small
 * breadth-first treelet (a pair, then its children's pairs, ...): a packet
 * going down three levels then reads one line, not three. Lines are seeded
 * depth first, and a treelet that ends early leaves its line to the next
 * seed, so no slot is wasted. Returns false when out of memory. */
static bool relayout(struct build *b)
{
    uint32_t npairs = b->nnodes / 2; /* pair 0 is the root and the padding slot */
    uint32_t *to = malloc((size_t)npairs * sizeof *to);    /* old pair -> new pair */
    uint32_t *seeds = malloc((size_t)npairs * sizeof *seeds);
    struct bih_node *out = malloc((size_t)b->nnodes * sizeof *out);
    if (!to || !seeds || !out) {
        free(to);
        free(seeds);
        free(out);
        return false;
    }
    uint32_t nseeds = 0, next = 1; /* pair 0 stays where it is */
    if (b->nodes[0].word >> BIH_INDEX_BITS != BIH_AXIS_LEAF)
        seeds[nseeds++] = (b->nodes[0].word & BIH_INDEX_MASK) / 2;
    uint32_t queue[4 * PAIRS_PER_LINE];
    while (nseeds) {
        /* Fill the rest of the current line breadth first from one seed. */
        uint32_t head = 0, tail = 0;
        queue[tail++] = seeds[--nseeds];
        do {
            uint32_t q = queue[head++];
            to[q] = next++;
            for (uint32_t k = 0; k < 2; k++) {
                const struct bih_node *n = &b->nodes[2 * q + k];
                if (n->word >> BIH_INDEX_BITS != BIH_AXIS_LEAF)
                    queue[tail++] = (n->word & BIH_INDEX_MASK) / 2;
            }
        } while (head < tail && next % PAIRS_PER_LINE != 0);
        /* What did not fit seeds later lines; the nearest first. */
        while (tail > head)
            seeds[nseeds++] = queue[--tail];
    }
    to[0] = 0;
    for (uint32_t q = 0; q < npairs; q++)
        for (uint32_t k = 0; k < 2; k++) {
            struct bih_node n = b->nodes[2 * q + k];
            if (n.word >> BIH_INDEX_BITS != BIH_AXIS_LEAF)
                n.word = (n.word & ~BIH_INDEX_MASK) | 2 * to[(n.word & BIH_INDEX_MASK) / 2];
            out[2 * to[q] + k] = n;
        }
    free(to);
    free(seeds);
    free(b->nodes);
    b->nodes = out;
    return true;
}

/* The packing's shared state: thread k writes its range of node lines
 * and of triangle lines. */
struct pack_job {
    struct tracer *t;
    const struct build *b;
    const struct scene *s;
    bool watertight;
};

static void pack_range(void *arg, unsigned k, unsigned n)
{
    const struct pack_job *j = arg;
    struct tracer *t = j->t;
    const struct build *b = j->b;
    uint64_t lo, hi;
    /* Padding and unused slots are zero, so the arrays' bytes are deterministic. */
    build_range(t->nlines, k, n, &lo, &hi);
    for (uint64_t l = lo; l < hi; l++) {
        struct bih_node_line *L = &t->lines[l];
        L->pad[0] = L->pad[1] = 0;
        for (uint32_t m = 0; m < BIH_NODES_PER_LINE; m++) {
            uint64_t i = l * BIH_NODES_PER_LINE + m;
            L->n[m] = i < b->nnodes ? b->nodes[i] : (struct bih_node){0};
        }
    }
    build_range(t->ntri_lines, k, n, &lo, &hi);
    for (uint64_t l = lo; l < hi; l++) {
        struct bih_tri_line *L = &t->tris[l];
        memset(L, 0, sizeof *L);
        for (uint32_t m = 0; m < BIH_TRIS_PER_LINE; m++) {
            uint64_t i = l * BIH_TRIS_PER_LINE + m;
            if (i >= j->s->ntris)
                break;
            const struct scene_tri *st = &j->s->tris[b->prims[i].id];
            struct bih_tri *r = &L->t[m];
            for (int a = 0; a < 3; a++) {
                r->v0[a] = st->v[0][a];
                r->e1[a] = j->watertight ? st->v[1][a] : st->v[1][a] - st->v[0][a];
                r->e2[a] = j->watertight ? st->v[2][a] : st->v[2][a] - st->v[0][a];
            }
            r->prim = b->prims[i].id;
        }
    }
}

/* Lays the nodes out in lines and the triangles in leaf order. */
static enum err_status pack(struct tracer *t, const struct build *b, const struct scene *s,
                            bool watertight, unsigned nthreads, struct err *e)
{
    t->nlines = (b->nnodes + BIH_NODES_PER_LINE - 1) / BIH_NODES_PER_LINE;
    t->ntri_lines = (s->ntris + BIH_TRIS_PER_LINE - 1) / BIH_TRIS_PER_LINE;
    size_t nbytes = (size_t)t->nlines * sizeof *t->lines;
    size_t tbytes = (size_t)(t->ntri_lines ? t->ntri_lines : 1) * sizeof *t->tris;
    t->lines = host_alloc(nbytes, BIH_ARRAY_ALIGN);
    t->tris = host_alloc(tbytes, BIH_ARRAY_ALIGN);
    if (!t->lines || !t->tris)
        return err_set(e, ERR_NOMEM, "bih: out of memory for %u nodes and %u triangles",
                       b->nnodes, s->ntris);
    if (!t->ntri_lines)
        memset(t->tris, 0, sizeof *t->tris);
    struct pack_job j = {t, b, s, watertight};
    build_parallel(nthreads, pack_range, &j);
    return ERR_OK;
}

/* The triangles' boxes; thread k's part of them, and their bounds. */
struct boxes_job {
    const struct scene *s;
    struct prim *prims;
    struct bounds part[BUILD_MAX_THREADS];
};

static void boxes_range(void *arg, unsigned k, unsigned n)
{
    struct boxes_job *j = arg;
    uint64_t lo, hi;
    build_range(j->s->ntris, k, n, &lo, &hi);
    bounds_empty(&j->part[k]);
    for (uint64_t i = lo; i < hi; i++) {
        const struct scene_tri *st = &j->s->tris[i];
        struct prim *p = &j->prims[i];
        for (int a = 0; a < 3; a++) {
            float v0 = st->v[0][a], v1 = st->v[1][a], v2 = st->v[2][a];
            float l = v0 < v1 ? v0 : v1, h = v0 > v1 ? v0 : v1;
            p->lo[a] = l < v2 ? l : v2;
            p->hi[a] = h > v2 ? h : v2;
        }
        p->id = (uint32_t)i;
        p->pad = 0.0f;
        bounds_add(&j->part[k], p);
    }
}

enum err_status bih_build(const struct scene *s, const struct tracer_desc *desc,
                          struct tracer **out, struct build_stats *stats, struct err *e)
{
    *out = NULL;
    double t0 = clock_now_ms();
    uint32_t n = s->ntris;
    if (n > BIH_INDEX_MASK)
        return err_set(e, ERR_LIMIT, "bih: %u triangles: the 30-bit index holds at most %u", n,
                       BIH_INDEX_MASK);
    /* The parameter block inside is a 128-byte line for the workers' DMA. */
    struct tracer *t = aligned_alloc(_Alignof(struct tracer), sizeof *t);
    if (t)
        memset(t, 0, sizeof *t);
    struct build b = {.leaf_size = desc->bih_leaf_size ? desc->bih_leaf_size
                                                       : BIH_DEFAULT_LEAF_SIZE};
    if (!t)
        return err_set(e, ERR_NOMEM, "bih: out of memory");
    size_t nn = n ? n : 1;
    b.cap = (n * BIH_NODES_PER_TRI_GUESS + 2 < 16) ? 16 : n * BIH_NODES_PER_TRI_GUESS + 2;
    b.prims = aligned_alloc(16, nn * sizeof *b.prims);
    b.other = aligned_alloc(16, nn * sizeof *b.other);
    b.nodes = malloc((size_t)b.cap * sizeof *b.nodes);
    if (!b.prims || !b.other || !b.nodes) {
        build_free(&b);
        free(t);
        return err_set(e, ERR_NOMEM, "bih: out of memory for the build of %u triangles", n);
    }
    const unsigned nthreads = build_thread_count(desc->build_threads);
    struct boxes_job *bj = malloc(sizeof *bj);
    if (!bj) {
        build_free(&b);
        free(t);
        return err_set(e, ERR_NOMEM, "bih: out of memory");
    }
    bj->s = s;
    bj->prims = b.prims;
    build_parallel(nthreads, boxes_range, bj);
    struct bounds all = bj->part[0];
    for (unsigned k = 1; k < nthreads; k++) {
        all.olo = v4f_min(all.olo, bj->part[k].olo);
        all.ohi = v4f_max(all.ohi, bj->part[k].ohi);
        all.clo = v4f_min(all.clo, bj->part[k].clo);
        all.chi = v4f_max(all.chi, bj->part[k].chi);
    }
    free(bj);
    double phase_t0 = t0;
    build_phase_end(stats, "bih: triangle boxes", &phase_t0, clock_now_ms());
    struct box root;
    for (unsigned a = 0; a < 3; a++) {
        root.lo[a] = n ? lane(all.olo, a) : 0.0f;
        root.hi[a] = n ? lane(all.ohi, a) : 0.0f;
    }
    /* Root at 0; slot 1 is padding so that child pairs start at even indices. */
    b.nnodes = 2;
    make_leaf(&b, 1, 0, 0, 0, false);
    b.leaves = b.empty_leaves = 0;
    b.task_prims = n / BIH_TASK_SHARE > BIH_TASK_MIN ? n / BIH_TASK_SHARE : BIH_TASK_MIN;
    if (n == 0)
        make_leaf(&b, 0, 0, 0, 0, false);
    else
        subdivide(&b, 0, 0, n, root, root, all, 0, false);
    build_phase_end(stats, "bih: subdivide the top of the tree (one thread)", &phase_t0,
                    clock_now_ms());
    struct task_job tj = {.top = &b, .sub = calloc(b.ntasks ? b.ntasks : 1, sizeof *tj.sub)};
    if (tj.sub) {
        atomic_init(&tj.next, 0);
        build_parallel(nthreads, run_tasks, &tj);
        join_tasks(&b, tj.sub);
    } else
        b.failed = true;
    const uint32_t ntasks = b.ntasks;
    free(tj.sub);
    build_phase_end(stats, "bih: subdivide its subtrees (the build's threads)", &phase_t0,
                    clock_now_ms());
    enum err_status st = ERR_OK;
    if (b.failed)
        st = err_set(e, ERR_LIMIT,
                     "bih: the tree of %u triangles outgrew memory or the 30-bit node index "
                     "(%u nodes)",
                     n, b.nnodes);
    if (st == ERR_OK && !relayout(&b))
        st = err_set(e, ERR_NOMEM, "bih: out of memory laying out %u nodes", b.nnodes);
    if (st == ERR_OK)
        build_phase_end(stats, "bih: lay out nodes in lines (one thread)", &phase_t0,
                        clock_now_ms());
    if (st == ERR_OK)
        st = pack(t, &b, s, desc->watertight, nthreads, e);
    if (st != ERR_OK) {
        build_free(&b);
        bih_destroy(t);
        return st;
    }
    build_phase_end(stats, "bih: pack nodes and triangles", &phase_t0, clock_now_ms());
    t->leaf_size = b.leaf_size;
    t->leaves = b.leaves;
    t->empty_leaves = b.empty_leaves;
    t->one_sided = b.one_sided;
    t->depth = b.depth;
    t->largest_leaf = b.largest_leaf;
    struct bih_params *p = &t->params;
    memset(p, 0, sizeof *p);
    p->nodes = ea_from_ptr(t->lines);
    p->tris = ea_from_ptr(t->tris);
    memcpy(p->lo, root.lo, sizeof p->lo);
    memcpy(p->hi, root.hi, sizeof p->hi);
    p->nnodes = b.nnodes;
    p->ntris = n;
    p->empty = n == 0;
    p->watertight = desc->watertight;
    uint32_t nnodes = b.nnodes;
    build_free(&b);
    stats->build_ms = clock_now_ms() - t0;
    stats->bytes = (uint64_t)t->nlines * sizeof *t->lines +
                   (uint64_t)t->ntri_lines * sizeof *t->tris;
    stats->cells = nnodes;
    stats->nonempty = t->leaves - t->empty_leaves;
    stats->refs = n;
    snprintf(stats->detail, sizeof stats->detail,
             "BIH %u nodes (%u leaves, %u empty, %u one-sided), depth %u, leaf size %u, "
             "largest leaf %u, %.2f triangles per non-empty leaf, %u subtrees on %u build "
             "thread%s%s",
             nnodes, t->leaves, t->empty_leaves, t->one_sided, t->depth, t->leaf_size,
             t->largest_leaf,
             t->leaves > t->empty_leaves ? (double)n / (t->leaves - t->empty_leaves) : 0.0,
             ntasks, nthreads, nthreads == 1 ? "" : "s", desc->watertight ? ", watertight" : "");
    *out = t;
    return ERR_OK;
}

/* --- validation (tests) --------------------------------------------------- */

struct check {
    const struct tracer *t;
    const struct scene *s;
    uint8_t *seen;
    struct err *e;
};

static enum err_status check_node(struct check *c, uint32_t i, struct box clip, unsigned depth)
{
    const struct tracer *t = c->t;
    if (i >= t->params.nnodes)
        return err_set(c->e, ERR_INPUT, "bih: node index %u out of range (%u nodes)", i,
                       t->params.nnodes);
    if (depth > BIH_MAX_DEPTH)
        return err_set(c->e, ERR_INPUT, "bih: node %u at depth %u, deeper than %u", i, depth,
                       BIH_MAX_DEPTH);
    const struct bih_node *n = bih_node_at(t, i);
    unsigned axis = n->word >> BIH_INDEX_BITS;
    uint32_t index = n->word & BIH_INDEX_MASK;
    if (axis == BIH_AXIS_LEAF) {
        if (n->leaf.count > t->params.ntris || index > t->params.ntris - n->leaf.count)
            return err_set(c->e, ERR_INPUT, "bih: leaf %u names records %u + %u of %u", i,
                           index, n->leaf.count, t->params.ntris);
        for (uint32_t k = index; k < index + n->leaf.count; k++) {
            uint32_t p = bih_tri_at(t, k)->prim;
            if (p >= c->s->ntris)
                return err_set(c->e, ERR_INPUT, "bih: record %u names triangle %u of %u", k, p,
                               c->s->ntris);
            if (c->seen[p]++)
                return err_set(c->e, ERR_INPUT, "bih: triangle %u is in two leaves", p);
            const struct scene_tri *st = &c->s->tris[p];
            for (int a = 0; a < 3; a++)
                for (int v = 0; v < 3; v++)
                    if (!(st->v[v][a] >= clip.lo[a] && st->v[v][a] <= clip.hi[a]))
                        return err_set(c->e, ERR_INPUT,
                                       "bih: triangle %u (leaf %u) has vertex %d at %g on axis "
                                       "%d, outside its clip interval [%g, %g]",
                                       p, i, v, (double)st->v[v][a], a, (double)clip.lo[a],
                                       (double)clip.hi[a]);
        }
        return ERR_OK;
    }
    if (index % 2 != 0 || index < 2 || index + 1 >= t->params.nnodes)
        return err_set(c->e, ERR_INPUT, "bih: node %u has child pair %u (of %u nodes)", i, index,
                       t->params.nnodes);
    struct box l = clip, r = clip;
    l.hi[axis] = fminf(l.hi[axis], n->clip[0]);
    r.lo[axis] = fmaxf(r.lo[axis], n->clip[1]);
    enum err_status st = check_node(c, index, l, depth + 1);
    return st != ERR_OK ? st : check_node(c, index + 1, r, depth + 1);
}

enum err_status bih_validate(const struct tracer *t, const struct scene *s, struct err *e)
{
    if (t->params.ntris != s->ntris)
        return err_set(e, ERR_INPUT, "bih: built for %u triangles, the scene has %u",
                       t->params.ntris, s->ntris);
    struct check c = {.t = t, .s = s, .seen = calloc(s->ntris ? s->ntris : 1, 1), .e = e};
    if (!c.seen)
        return err_set(e, ERR_NOMEM, "bih: out of memory");
    struct box all = {{-INFINITY, -INFINITY, -INFINITY}, {INFINITY, INFINITY, INFINITY}};
    enum err_status st = check_node(&c, 0, all, 0);
    for (uint32_t p = 0; st == ERR_OK && p < s->ntris; p++)
        if (!c.seen[p])
            st = err_set(e, ERR_INPUT, "bih: triangle %u is in no leaf", p);
    free(c.seen);
    return st;
}
