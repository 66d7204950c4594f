/* The packet BIH tracer's private types: the paper's baseline (§2, §4:
 * "an implementation of the BIH data structure [WK06] in combination with a
 * 4*4 packet tracing ... [BMH09]").
 *
 * The Bounding Interval Hierarchy of Wächter & Keller 2006 ("Instant Ray
 * Tracing: The Bounding Interval Hierarchy", EGSR) is built on the host
 * (bih_build.c); the worker program (bih_trace.c) traces 4x4 packets of
 * primary rays and regrouped packets of secondary rays through it, with SIMD
 * over 4 rays (8 or 16 in the wide builds), on the Cell runtime. Only the
 * tracer's own files and its tests include this header.
 *
 * Main memory holds two arrays, both laid out in 128-byte lines, the unit of
 * the software cache through which the worker reads them (see bih_trace.c
 * for why a cache):
 *
 *   node lines    10 nodes of 12 bytes + 8 bytes of padding per line, so no
 *                 node straddles a line; node i is at line i / 10, byte
 *                 (i % 10) * 12. Node 0 is the root, node 1 an unused empty
 *                 leaf, and every node's two children form a pair at an even
 *                 index (2k, 2k+1), so a pair never straddles a line either.
 *   triangle lines 3 triangle records of 40 bytes + 8 bytes of padding per
 *                 line; record i at line i / 3, byte (i % 3) * 40. Records
 *                 are in leaf order: a leaf names a range of them, so there is
 *                 no index list to chase.
 *
 * A node, byte by byte (little endian, 12 bytes, 4-byte aligned):
 *
 *   bytes 0..3   word: bits 31..30 the axis (0 x, 1 y, 2 z, 3 leaf);
 *                bits 29..0 the first child (inner: the left child; the
 *                right one follows it) or the first triangle record (leaf)
 *   bytes 4..7   inner: clip[0], float, the LEFT child's maximum on the axis
 *                (everything in the left child lies at or below it)
 *                leaf:  the number of triangle records (uint32)
 *   bytes 8..11  inner: clip[1], float, the RIGHT child's minimum on the axis
 *                (everything in the right child lies at or above it)
 *                leaf:  0
 *
 * A one-sided node (empty space cut off, W&K §3.1) is an inner node whose
 * empty child is an empty leaf with its clip plane at -inf (left) or +inf
 * (right), so no ray ever enters it. */
#ifndef CELLRT_BIH_H
#define CELLRT_BIH_H

#include <stdbool.h>
#include <stdint.h>

#include "cell/ea.h"
#include "cell/simdw.h"
#include "tracers/shade.h"
#include "tracers/tracer.h"

struct scene;
struct spe;

#define BIH_LINE 128u             /* bytes per node or triangle line (the cache line) */
#define BIH_NODES_PER_LINE 10u    /* 12-byte nodes per line */
#define BIH_TRIS_PER_LINE 3u      /* 40-byte triangle records per line */
#define BIH_AXIS_LEAF 3u          /* the axis code of a leaf */
#define BIH_INDEX_BITS 30u
#define BIH_INDEX_MASK ((1u << BIH_INDEX_BITS) - 1u)
#define BIH_MAX_DEPTH 64u         /* deepest node; also the traversal stack's entries */
#define BIH_DEFAULT_LEAF_SIZE 2u  /* triangles per leaf unless tracer_desc says otherwise */
#define BIH_PACKET 16u            /* rays per packet: 4x4 pixels */
/* Vectors per packet: 4 on the SPU, 2 with AVX2, 1 with AVX-512. */
#define BIH_VECS (BIH_PACKET / VW_LANES)

/* One BIH node (12 bytes; see the byte layout above). */
struct bih_node {
    uint32_t word;
    union {
        float clip[2];
        struct {
            uint32_t count, zero;
        } leaf;
    };
};

/* A 128-byte line of nodes. */
struct bih_node_line {
    _Alignas(128) struct bih_node n[BIH_NODES_PER_LINE];
    uint32_t pad[2];
};

/* A triangle as the intersection test wants it (40 bytes): a vertex, the two
 * edges from it, and the scene's triangle index. With --watertight the three
 * vertices themselves (v0, v1 in e1, v2 in e2): edges rounded in float would
 * let neighbours' shared vertices differ, and the watertight test is exact
 * only on identical ones. */
struct bih_tri {
    float v0[3], e1[3], e2[3]; /* e1 = v1 - v0, e2 = v2 - v0; v1, v2 if watertight */
    uint32_t prim;
};

/* A 128-byte line of triangle records. */
struct bih_tri_line {
    _Alignas(128) struct bih_tri t[BIH_TRIS_PER_LINE];
    uint32_t pad[2];
};

/* What a worker needs of the tree: one 128-byte block it DMAs into its local
 * store at worker_begin (on the Cell, the SPE's parameter block). */
struct bih_params {
    _Alignas(128) ea_t nodes; /* struct bih_node_line[] */
    ea_t tris;                /* struct bih_tri_line[] */
    float lo[3], hi[3];       /* the root's box: the scene's bounds */
    uint32_t nnodes, ntris;
    uint32_t empty;           /* 1: no triangles, every ray misses */
    uint32_t watertight;      /* 1: the watertight test (tris hold vertices) */
    uint32_t pad[18];
};

/* The built tracer (host memory). */
struct tracer {
    struct bih_params params;
    struct bih_node_line *lines; /* nnodes nodes */
    struct bih_tri_line *tris;   /* ntris records */
    uint32_t nlines, ntri_lines;
    uint32_t leaf_size;          /* the build's leaf size parameter */
    /* build statistics */
    uint32_t leaves, empty_leaves, one_sided, depth, largest_leaf;
};

/* Node i of the host-side tree (tests and the build only). */
static inline const struct bih_node *bih_node_at(const struct tracer *t, uint32_t i)
{
    return &t->lines[i / BIH_NODES_PER_LINE].n[i % BIH_NODES_PER_LINE];
}

/* Triangle record i of the host-side tree (tests and the build only). */
static inline const struct bih_tri *bih_tri_at(const struct tracer *t, uint32_t i)
{
    return &t->tris[i / BIH_TRIS_PER_LINE].t[i % BIH_TRIS_PER_LINE];
}

/* Builds the BIH of s (bih_build.c): the tracer_ops build entry. */
enum err_status bih_build(const struct scene *s, const struct tracer_desc *desc,
                          struct tracer **out, struct build_stats *stats, struct err *e);

/* Frees a built tree (NULL is fine). */
void bih_destroy(struct tracer *t);

/* Checks the tree against the scene: every triangle in exactly one leaf,
 * every triangle's box inside the clip interval of every inner node above
 * it, depth within BIH_MAX_DEPTH, child and record indices in range. On a
 * violation returns ERR_INPUT with a message naming the node and triangle. */
enum err_status bih_validate(const struct tracer *t, const struct scene *s, struct err *e);

/* A packet of up to 16 rays in structure-of-arrays form, in local store:
 * vector k holds rays VW_LANES k .. VW_LANES (k + 1) - 1 (cell/simdw.h).
 * The traversal reads the rays and updates t, u, v and prim of the lanes it
 * traces, and only those. */
struct bih_rays {
    vwf o[3][BIH_VECS];  /* origin, by axis */
    vwf d[3][BIH_VECS];  /* direction, by axis */
    vwf rd[3][BIH_VECS]; /* 1 / direction (signed infinity for a zero component) */
    vwf tmin[BIH_VECS];
    vwf t[BIH_VECS];     /* in: tmax; out: the nearest hit's distance (tmax if none) */
    vwf u[BIH_VECS], v[BIH_VECS];
    vwi prim[BIH_VECS];  /* in: HIT_NONE; out: the hit triangle, or HIT_NONE */
    /* The watertight test's per-lane axes (kx, ky, kz as masks: axis 0, axis
     * 1, else 2) and shear, made for each pass (tracers/isect.h). */
    vwb kx0[BIH_VECS], kx1[BIH_VECS], ky0[BIH_VECS], ky1[BIH_VECS], kz0[BIH_VECS],
        kz1[BIH_VECS];
    vwf shear[3][BIH_VECS];
};

/* Traces the lanes of r set in lanes (bit i = ray i) through the tree in a
 * worker's state (from bih_tracer.worker_begin); lanes set in anyhit may stop
 * at any hit (shadow rays). Lanes not in lanes are neither read for anything
 * that decides a result nor written. Splits the packet by direction octant
 * when its rays do not share direction signs. depth is the packet's
 * recursion depth for the lane counters (a value > DEPTH_MAX counts nothing). */
void bih_trace_packet(void *worker, struct bih_rays *r, unsigned lanes, unsigned anyhit,
                      unsigned depth);

/* Fills r from n (1..16) rays: lanes n..15 get a harmless dummy ray. */
void bih_rays_load(struct bih_rays *r, const struct ray *rays, unsigned n);

extern const struct tracer_ops bih_tracer;

#endif
