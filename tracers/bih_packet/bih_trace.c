/* The packet BIH tracer's worker program ("bih"): the paper's baseline
 * (§2, §4): a Bounding Interval Hierarchy (Wächter & Keller 2006) traced in
 * 4x4 packets, as in [BMH09], on the emulated Cell runtime.
 *
 * Packets. 16 rays travel as four 4-wide SIMD vectors in structure-of-arrays
 * form, as on the SPU; a build with AVX2 holds them in two 8-wide vectors,
 * one with AVX-512 in one 16-wide vector (ours, cell/simdw.h): the same
 * arithmetic lane for lane, so the same results and the same counts, which
 * stay the SPU's 4-wide work. The traversal is the kd-tree-style packet
 * traversal of Wald et al. (2001, "Interactive Rendering with Coherent Ray Tracing") that W&K §2.2
 * adapt to the BIH's two clip planes: every ray keeps its own interval
 * [tnear, tfar]; at an inner node each ray's interval is cut by the near
 * child's far plane and the far child's near plane; the packet descends into
 * the near child if any ray needs it and pushes the far child with all 16
 * intervals if any ray needs that too. Near and far come from the packet's
 * direction signs, so they serve the packet only if its rays share them: a
 * packet whose rays do not is split by direction octant into masked passes
 * (bih_trace_packet). A popped entry is skipped when no active ray's
 * interval still starts before its nearest hit (early exit). Leaves test one
 * triangle against a vector of rays at a time (Möller & Trumbore 1997),
 * skipping vectors without an active ray. Each octant pass gathers its live
 * lanes into the leading vectors and runs a traversal instance specialised
 * on their number (1..4; 1..2 at 8 wide, 1 at 16), so a sparse packet pays
 * only for its live vectors; camera packets, whose rays share one origin,
 * get their own instance.
 *
 * Secondary rays are regrouped as a packet tracer on the Cell has to: the
 * rays a packet's shading spawns are gathered by kind in the order they occur
 * (lane order) into new packets of 16, and the lanes of rays that died stay
 * masked: a reflection packet has one lane per parent ray that reflected,
 * the shadow rays of a packet (all lights) are cut into packets of 16. Packets
 * are traced depth first from a small stack in local store, so at most one
 * pending sibling per recursion level is held. This is where packets lose
 * efficiency with depth (the paper's Fig. 8); lanes_active_per_depth /
 * lanes_total_per_depth show it.
 *
 * Memory. Nodes and triangles are read through two software caches in local
 * store (128-byte lines, cell/swcache.h), the way the packet tracers on the
 * Cell did it ([BWSF06]: Benthin et al. 2006, "Ray Tracing on the Cell
 * Processor", software-cached kd-tree nodes and triangles; the paper itself
 * sets its own cache-free streaming against this): a coherent packet reuses
 * the same few lines over and over, which is what makes packets on the Cell
 * work, and what breaks down for incoherent secondary packets. Shading
 * records arrive by DMA (up to 16 at once, one wait), materials and textures
 * through a third software cache, as the paper does. Every cache is emptied
 * at the start of each tile so a tile's counts do not depend on which worker
 * ran before. */
#include <math.h>
#include <string.h>

#include "cell/dma.h"
#include "cell/sched.h"
#include "cell/spe.h"
#include "cell/swcache.h"
#include "scenes/scene.h"
#include "tracers/bih_packet/bih.h"
#include "tracers/isect.h"
#include "tracers/frame.h"

/* Software caches in local store (bytes of data; 128-byte lines). */
#define BIH_NODE_CACHE_BYTES (64u * 1024u)  /* node lines: 10 nodes per line */
#define BIH_NODE_CACHE_WAYS 4u
#define BIH_TRI_CACHE_BYTES (64u * 1024u)   /* triangle lines: 3 records per line */
#define BIH_TRI_CACHE_WAYS 4u
#define BIH_SHADE_CACHE_BYTES (16u * 1024u) /* materials and texels (paper §3.7) */
#define BIH_SHADE_CACHE_WAYS 4u

/* Rays per DMA batch of a trace job (64 bytes each: 8 KiB in, 2 KiB of hits out). */
#define BIH_TRACE_BATCH 128u

/* Shadow rays one packet can spawn: one per lane and light. */
#define BIH_SHADOW_CAP (BIH_PACKET * SCENE_MAX_LIGHTS)

/* DMA tags (0..29 are the tracers'). */
#define TAG_PARAMS 0u
#define TAG_RECORDS 1u
#define TAG_IN 2u  /* and 3: double-buffered ray batches */
#define TAG_OUT 4u /* and 5: double-buffered hit batches */

#define LANES_ALL 0xFFFFu

/* A packet of rays in flight (local store). */
struct packet {
    struct ray ray[BIH_PACKET];
    uint32_t n;     /* rays 0..n-1 are set */
    uint32_t lanes; /* bit i: lane i is a live ray */
    uint32_t depth; /* recursion depth of its rays */
    uint32_t pad;
};

/* A far child waiting on the traversal stack with all 16 intervals; its
 * node index is kept beside it (worker.stack_node), so an entry is whole
 * vectors and takes the same local store at every width. */
struct stack_entry {
    vwf tn[BIH_VECS], tf[BIH_VECS];
};

/* One worker's state; it and everything it points to live in local store. */
struct worker {
    struct spe *spe;
    struct spe_counters *ctr;
    const struct job *job;      /* the parameter block (frame.h), for its effective addresses */
    struct bih_params *p;       /* DMAed from the tracer */
    struct shade_scene *sc;     /* DMAed from the job */
    struct shade_opts opts;
    struct shade_ctx ctx;
    struct swc *ncache, *tcache, *scache;
    ea_t nodes, tris;
    /* The node and triangle lines read last: swc_read's pointer stays valid
     * until the next read on the same cache, and only node_read
     * (tri_line_read) reads the node (triangle) cache. */
    const struct bih_node_line *memo;
    uint32_t memo_line;
    const struct bih_tri_line *tmemo;
    uint32_t tmemo_line;
    struct pixel_acc *acc;
    struct bih_rays *rays;
    struct bih_rays *scratch;   /* a pass's live lanes, gathered */
    struct stack_entry *stack;
    uint32_t *stack_node;       /* the node of each stack entry */
    struct packet *cur, *refl, *refr;
    struct packet *pend;        /* pending packets, depth first */
    uint32_t npend, pend_cap;
    struct ray *shadow;         /* BIH_SHADOW_CAP */
    uint32_t nshadow;
    struct ray *spawn;          /* SHADE_MAX_SPAWN */
    struct hit *hits;           /* BIH_PACKET */
    struct scene_shading *rec;  /* BIH_PACKET */
    struct ray *in[2];          /* trace jobs: BIH_TRACE_BATCH each */
    struct hit *out[2];
};

/* --- reading the tree ------------------------------------------------------ */

static inline const struct bih_node *node_read(struct worker *w, uint32_t i)
{
    uint32_t line = i / BIH_NODES_PER_LINE, slot = i - line * BIH_NODES_PER_LINE;
    if (line != w->memo_line) {
        w->memo = swc_read(w->ncache, w->nodes + (ea_t)line * BIH_LINE, BIH_LINE);
        w->memo_line = line;
    }
    return &w->memo->n[slot];
}

static inline const struct bih_tri_line *tri_line_read(struct worker *w, uint32_t line)
{
    if (line != w->tmemo_line) {
        w->tmemo = swc_read(w->tcache, w->tris + (ea_t)line * BIH_LINE, BIH_LINE);
        w->tmemo_line = line;
    }
    return w->tmemo;
}

/* --- intersection ---------------------------------------------------------- */

/* One triangle against the VW_LANES rays of vector k, by the arithmetic every
 * tracer shares (tracers/isect.h): Möller-Trumbore, or the watertight test
 * over the permuted vertices, updating the lanes in act whose hit is
 * nearer. co: the rays share the origin o (per axis, splat), as camera rays
 * do. */
/* Coordinate (m0: axis 0, else m1: axis 1, else axis 2) of x, y, z, per lane. */
static inline vwf pick(vwb m0, vwb m1, vwf x, vwf y, vwf z)
{
    return vwf_select(m0, x, vwf_select(m1, y, z));
}

/* The watertight test's per-lane axes and shear for the first nv vectors
 * of r: kz the dominant axis of the direction, kx and ky the next two,
 * swapped where d[kz] < 0 to keep the winding. */
static void shear_prepare(struct bih_rays *r, unsigned nv)
{
    for (unsigned k = 0; k < nv; k++) {
        vwf dx = r->d[0][k], dy = r->d[1][k], dz = r->d[2][k];
        vwf ax = vwf_abs(dx), ay = vwf_abs(dy), az = vwf_abs(dz);
        vwb xy = vwf_gt(ax, ay);
        vwb z0 = vwb_and(xy, vwf_gt(ax, az));
        vwb z1 = vwb_and(vwb_not(xy), vwf_gt(ay, az));
        vwb z2 = vwb_not(vwb_or(z0, z1));
        /* kx = kz + 1, ky = kz + 2 (mod 3), then swapped where d[kz] < 0 */
        vwb neg = vwf_lt(pick(z0, z1, dx, dy, dz), vwf_zero());
        vwb x0 = z2, x1 = z0, y0 = z1, y1 = z2;
        r->kx0[k] = vwb_or(vwb_and(neg, y0), vwb_and(vwb_not(neg), x0));
        r->kx1[k] = vwb_or(vwb_and(neg, y1), vwb_and(vwb_not(neg), x1));
        r->ky0[k] = vwb_or(vwb_and(neg, x0), vwb_and(vwb_not(neg), y0));
        r->ky1[k] = vwb_or(vwb_and(neg, x1), vwb_and(vwb_not(neg), y1));
        r->kz0[k] = z0;
        r->kz1[k] = z1;
        vwf dkz = pick(z0, z1, dx, dy, dz);
        r->shear[0][k] = vwf_div(pick(r->kx0[k], r->kx1[k], dx, dy, dz), dkz);
        r->shear[1][k] = vwf_div(pick(r->ky0[k], r->ky1[k], dx, dy, dz), dkz);
        r->shear[2][k] = vwf_div(vwf_splat(1.0f), dkz);
    }
}

/* One coordinate of a vertex relative to the rays' origins, permuted. */
static inline struct vwx3 wt_vertex(const struct bih_rays *r, unsigned k, const float v[3],
                                    struct vwx3 o)
{
    vwf x = vwf_sub(vwf_splat(v[0]), o.x), y = vwf_sub(vwf_splat(v[1]), o.y),
        z = vwf_sub(vwf_splat(v[2]), o.z);
    return (struct vwx3){pick(r->kx0[k], r->kx1[k], x, y, z), pick(r->ky0[k], r->ky1[k], x, y, z),
                         pick(r->kz0[k], r->kz1[k], x, y, z)};
}

static inline __attribute__((always_inline)) void
isect_vec(struct bih_rays *r, unsigned k, vwb act, const struct bih_tri *tri, const bool co,
          const vwf *o, const bool watertight)
{
    struct vwx3 ro = {co ? o[0] : r->o[0][k], co ? o[1] : r->o[1][k], co ? o[2] : r->o[2][k]};
    struct isectw x;
    if (watertight) {
        struct vwx3 s = {r->shear[0][k], r->shear[1][k], r->shear[2][k]};
        x = isect_wtw(wt_vertex(r, k, tri->v0, ro), wt_vertex(r, k, tri->e1, ro),
                      wt_vertex(r, k, tri->e2, ro), s, r->tmin[k], r->t[k]);
    } else {
        struct vwx3 d = {r->d[0][k], r->d[1][k], r->d[2][k]};
        struct vwx3 v0 = {vwf_splat(tri->v0[0]), vwf_splat(tri->v0[1]), vwf_splat(tri->v0[2])};
        struct vwx3 e1 = {vwf_splat(tri->e1[0]), vwf_splat(tri->e1[1]), vwf_splat(tri->e1[2])};
        struct vwx3 e2 = {vwf_splat(tri->e2[0]), vwf_splat(tri->e2[1]), vwf_splat(tri->e2[2])};
        x = isect_mtw(ro, d, v0, e1, e2, r->tmin[k], r->t[k]);
    }
    vwb hit = vwb_and(act, x.ok);
    if (vwb_any(hit)) {
        r->t[k] = vwf_select(hit, x.t, r->t[k]);
        r->u[k] = vwf_select(hit, x.u, r->u[k]);
        r->v[k] = vwf_select(hit, x.v, r->v[k]);
        r->prim[k] = vwi_select(hit, vwi_splat((int32_t)tri->prim), r->prim[k]);
    }
}

/* A pass's event counts, kept out of memory until the pass ends. They count
 * the SPU's 4-wide work at any host width: packet_tests one per 4 lanes
 * with a live ray, as the 4-wide build tests them, so counts and the cost
 * model (cell/cost.h) do not depend on the build. */
struct pass_count {
    uint64_t nodes, leaves, packet_tests, tri_tests;
};

/* The SPU vectors (4 lanes each) of one vector's lane mask that hold a live lane. */
static inline unsigned spu_vectors(unsigned mask)
{
    unsigned n = 0;
    for (unsigned q = 0; q < VW_LANES; q += 4)
        n += ((mask >> q) & 15u) != 0;
    return n;
}

/* Tests the leaf's triangles against the rays (of the first nv vectors)
 * whose interval is not empty; vectors without one are skipped. */
static inline __attribute__((always_inline)) void
leaf_visit(struct worker *w, struct bih_rays *r, uint32_t first, uint32_t count, const vwf *tn,
           const vwf *tf, struct pass_count *pc, const unsigned nv, const bool co, const vwf *o)
{
    vwb act[BIH_VECS];
    unsigned nact[BIH_VECS], quads[BIH_VECS];
    const bool watertight = w->p->watertight; /* read once a leaf, not once a test */
    for (unsigned k = 0; k < nv; k++) {
        act[k] = vwf_le(tn[k], tf[k]);
        nact[k] = (unsigned)vwb_count(act[k]);
        quads[k] = spu_vectors((unsigned)vwb_movemask(act[k]));
    }
    pc->leaves++;
    uint32_t i = first, end = first + count;
    while (i < end) {
        uint32_t line = i / BIH_TRIS_PER_LINE, slot = i - line * BIH_TRIS_PER_LINE;
        const struct bih_tri_line *L = tri_line_read(w, line);
        for (; slot < BIH_TRIS_PER_LINE && i < end; slot++, i++) {
            const struct bih_tri *tri = &L->t[slot];
            for (unsigned k = 0; k < nv; k++) {
                if (!nact[k])
                    continue;
                isect_vec(r, k, act[k], tri, co, o, watertight);
                pc->packet_tests += quads[k];
                pc->tri_tests += nact[k];
            }
        }
    }
}

/* --- traversal ------------------------------------------------------------- */

/* One pass over the tree for the lanes in `lanes`, all in the first nv
 * vectors and of direction octant sign[] (1: negative along that axis).
 * nv is a constant in each instance (trace_pass1 .. trace_pass4), so a
 * packet with few live rays does the SIMD work of its live vectors only; co
 * (a constant too): every ray starts at the origin of lane 0, so each clip
 * plane's offset from it is one scalar subtraction, not one per vector. */
static inline __attribute__((always_inline)) void
trace_pass(struct worker *w, struct bih_rays *r, unsigned lanes, unsigned anyhit,
           const unsigned sign[3], const unsigned nv, const bool co)
{
    const struct bih_params *p = w->p;
    struct pass_count pc = {0};
    vwf tn[BIH_VECS], tf[BIH_VECS], cut[BIH_VECS];
    /* Watertight needs a traversal that never loses a leaf to rounding:
     * every distance where a ray leaves a box is scaled by 1 + 2 gamma(3)
     * (Ize, "Robust BVH ray traversal", JCGT 2013), gamma(3) = 3 u / (1 -
     * 3 u), u = 2^-24. Without it a ray aimed at a box's corner or at a clip
     * plane could skip the leaf its hit is in. By default the factor is 1,
     * which changes no distance (x * 1 = x exactly). */
    const vwf far_scale = vwf_splat(p->watertight ? 1.0f + 2.0f * (3.0f * 0x1p-24f) /
                                                           (1.0f - 3.0f * 0x1p-24f)
                                                  : 1.0f);
    vwf inf = vwf_splat(INFINITY), ninf = vwf_splat(-INFINITY);
    vwb any_lanes[BIH_VECS];

    /* Clip every ray to the scene's box. Slab distances are NaN for a zero
     * direction component on a slab plane; putting them first in min/max
     * lets the other operand win, so such a slab imposes nothing. */
    bool live = false;
    for (unsigned k = 0; k < nv; k++) {
        vwb lm = vwb_from_movemask((int)((lanes >> (VW_LANES * k)) & VW_MASK));
        any_lanes[k] = vwb_from_movemask((int)((anyhit >> (VW_LANES * k)) & VW_MASK));
        vwf n = r->tmin[k], f = r->t[k];
        for (unsigned a = 0; a < 3; a++) {
            vwf near = vwf_splat(sign[a] ? p->hi[a] : p->lo[a]);
            vwf far = vwf_splat(sign[a] ? p->lo[a] : p->hi[a]);
            n = vwf_max(vwf_mul(vwf_sub(near, r->o[a][k]), r->rd[a][k]), n);
            f = vwf_min(vwf_mul(vwf_mul(vwf_sub(far, r->o[a][k]), r->rd[a][k]), far_scale), f);
        }
        tn[k] = vwf_select(lm, n, inf);
        tf[k] = vwf_select(lm, f, ninf);
        cut[k] = r->t[k];
        live |= vwb_any(vwf_le(tn[k], tf[k]));
    }
    if (!live)
        return;
    vwf o[3];
    for (unsigned a = 0; a < 3; a++)
        o[a] = vwf_splat(vwf_extract(r->o[a][0], 0));

    struct stack_entry *stack = w->stack;
    uint32_t *stack_node = w->stack_node;
    uint32_t sp = 0;
    uint32_t node = 0;
    for (;;) {
        const struct bih_node *n = node_read(w, node);
        uint32_t word = n->word;
        unsigned axis = word >> BIH_INDEX_BITS;
        pc.nodes++;
        if (axis != BIH_AXIS_LEAF) {
            uint32_t child = word & BIH_INDEX_MASK;
            unsigned s = sign[axis];
            /* Near child: the ray leaves it at its clip plane; far child:
             * the ray enters it at its clip plane. */
            vwf cn = vwf_splat(n->clip[s]), cf = vwf_splat(n->clip[s ^ 1u]);
            vwf nx[BIH_VECS], fe[BIH_VECS];
            vwb nm = vwb_false(), fm = vwb_false();
            vwf dn = vwf_sub(cn, o[axis]), df = vwf_sub(cf, o[axis]);
            for (unsigned k = 0; k < nv; k++) {
                vwf rd = r->rd[axis][k];
                if (!co) {
                    dn = vwf_sub(cn, r->o[axis][k]);
                    df = vwf_sub(cf, r->o[axis][k]);
                }
                nx[k] = vwf_min(vwf_mul(vwf_mul(dn, rd), far_scale), tf[k]);
                fe[k] = vwf_max(vwf_mul(df, rd), tn[k]);
                nm = vwb_or(nm, vwf_le(tn[k], nx[k]));
                fm = vwb_or(fm, vwf_le(fe[k], tf[k]));
            }
            bool go_near = vwb_any(nm), go_far = vwb_any(fm);
            if (go_near) {
                if (go_far) {
                    struct stack_entry *e = &stack[sp++];
                    for (unsigned k = 0; k < nv; k++) {
                        e->tn[k] = fe[k];
                        e->tf[k] = tf[k];
                    }
                    stack_node[sp - 1] = child + (s ^ 1u);
                }
                for (unsigned k = 0; k < nv; k++)
                    tf[k] = nx[k];
                node = child + s;
                continue;
            }
            if (go_far) {
                for (unsigned k = 0; k < nv; k++)
                    tn[k] = fe[k];
                node = child + (s ^ 1u);
                continue;
            }
        } else if (n->leaf.count) {
            leaf_visit(w, r, word & BIH_INDEX_MASK, n->leaf.count, tn, tf, &pc, nv, co, o);
            for (unsigned k = 0; k < nv; k++) {
                cut[k] = r->t[k];
                if (anyhit) {
                    vwb done = vwb_and(any_lanes[k],
                                       vwb_not(vwi_eq(r->prim[k], vwi_splat((int32_t)HIT_NONE))));
                    cut[k] = vwf_select(done, ninf, cut[k]);
                }
            }
        }
        /* Pop the nearest pending far child that a ray still needs. */
        for (;;) {
            if (sp == 0) {
                struct spe_counters *c = w->ctr;
                c->node_visits += pc.nodes;
                c->leaf_visits += pc.leaves;
                c->packet_tests += pc.packet_tests;
                c->tri_tests += pc.tri_tests;
                return;
            }
            const struct stack_entry *e = &stack[--sp];
            vwb need = vwb_false();
            for (unsigned k = 0; k < nv; k++) {
                tn[k] = e->tn[k];
                tf[k] = vwf_min(e->tf[k], cut[k]);
                need = vwb_or(need, vwf_le(tn[k], tf[k]));
            }
            if (vwb_any(need)) {
                node = stack_node[sp];
                break;
            }
        }
    }
}

#define TRACE_PASS_N(name, nv, co)                                                            \
    static void name(struct worker *w, struct bih_rays *r, unsigned lanes, unsigned anyhit,  \
                     const unsigned sign[3])                                                  \
    {                                                                                         \
        trace_pass(w, r, lanes, anyhit, sign, nv, co);                                        \
    }
TRACE_PASS_N(trace_pass1, 1, false)
#if BIH_VECS >= 2
TRACE_PASS_N(trace_pass2, 2, false)
#endif
#if BIH_VECS == 4
TRACE_PASS_N(trace_pass3, 3, false)
TRACE_PASS_N(trace_pass4, 4, false)
#endif
TRACE_PASS_N(trace_pass_full_common_origin, BIH_VECS, true)

/* The traversal instance for lanes within the first nv vectors; co: they
 * all start at one point. */
static inline void trace_pass_nv(struct worker *w, struct bih_rays *r, unsigned lanes,
                                 unsigned anyhit, const unsigned sign[3], unsigned nv, bool co)
{
    if (w->p->watertight)
        shear_prepare(r, nv);
    if (nv == BIH_VECS && co) {
        trace_pass_full_common_origin(w, r, lanes, anyhit, sign);
        return;
    }
    switch (nv) {
    case 1: trace_pass1(w, r, lanes, anyhit, sign); break;
#if BIH_VECS == 4
    case 2: trace_pass2(w, r, lanes, anyhit, sign); break;
    case 3: trace_pass3(w, r, lanes, anyhit, sign); break;
    default: trace_pass4(w, r, lanes, anyhit, sign); break;
#elif BIH_VECS == 2
    default: trace_pass2(w, r, lanes, anyhit, sign); break;
#endif
    }
}

/* Lane-wise views of a packet's fields (gathering, scattering, results). */
struct lanes_f {
    _Alignas(sizeof(vwf)) float f[BIH_PACKET];
};
struct lanes_i {
    _Alignas(sizeof(vwi)) int32_t i[BIH_PACKET];
};

static inline void lanes_get(struct lanes_f *out, const vwf *v)
{
    for (unsigned k = 0; k < BIH_VECS; k++)
        vwf_store(&out->f[VW_LANES * k], v[k]);
}

static inline void lanes_put(vwf *v, const struct lanes_f *in)
{
    for (unsigned k = 0; k < BIH_VECS; k++)
        v[k] = vwf_load(&in->f[VW_LANES * k]);
}

static inline void lanes_get_i(struct lanes_i *out, const vwi *v)
{
    for (unsigned k = 0; k < BIH_VECS; k++)
        vwi_store(&out->i[VW_LANES * k], v[k]);
}

static inline void lanes_put_i(vwi *v, const struct lanes_i *in)
{
    for (unsigned k = 0; k < BIH_VECS; k++)
        v[k] = vwi_load(&in->i[VW_LANES * k]);
}

/* True if every lane in lanes starts where the lowest one does (bitwise). */
static bool common_origin(const struct bih_rays *r, unsigned lanes)
{
    unsigned l = (unsigned)__builtin_ctz(lanes);
    unsigned same = LANES_ALL;
    for (unsigned a = 0; a < 3; a++) {
        struct lanes_f f;
        lanes_get(&f, r->o[a]);
        int32_t bits;
        memcpy(&bits, &f.f[l], sizeof bits);
        vwi ol = vwi_splat(bits);
        for (unsigned k = 0; k < BIH_VECS; k++)
            same &= ~((unsigned)vwb_movemask(vwi_neq(vwf_as_vwi(r->o[a][k]), ol))
                      << (VW_LANES * k));
    }
    return (same & lanes) == lanes;
}

/* dst's first m lanes = src's lanes idx[0..m) (every field); the rest copy lane idx[0]. */
static void rays_gather(struct bih_rays *dst, const struct bih_rays *src, const unsigned *idx,
                        unsigned m)
{
    const vwf *sf[] = {src->o[0], src->o[1], src->o[2], src->d[0], src->d[1], src->d[2],
                       src->rd[0], src->rd[1], src->rd[2], src->tmin, src->t, src->u, src->v};
    vwf *df[] = {dst->o[0], dst->o[1], dst->o[2], dst->d[0], dst->d[1], dst->d[2],
                 dst->rd[0], dst->rd[1], dst->rd[2], dst->tmin, dst->t, dst->u, dst->v};
    struct lanes_f a, b;
    for (unsigned f = 0; f < sizeof sf / sizeof sf[0]; f++) {
        lanes_get(&a, sf[f]);
        for (unsigned i = 0; i < BIH_PACKET; i++)
            b.f[i] = a.f[idx[i < m ? i : 0]];
        lanes_put(df[f], &b);
    }
    struct lanes_i pa, pb;
    lanes_get_i(&pa, src->prim);
    for (unsigned i = 0; i < BIH_PACKET; i++)
        pb.i[i] = pa.i[idx[i < m ? i : 0]];
    lanes_put_i(dst->prim, &pb);
}

/* dst's lanes idx[0..m) = src's first m lanes, results only (t, u, v, prim). */
static void rays_scatter(struct bih_rays *dst, const struct bih_rays *src, const unsigned *idx,
                         unsigned m)
{
    vwf *df[] = {dst->t, dst->u, dst->v};
    const vwf *sf[] = {src->t, src->u, src->v};
    struct lanes_f a, b;
    for (unsigned f = 0; f < 3; f++) {
        lanes_get(&a, sf[f]);
        lanes_get(&b, df[f]);
        for (unsigned i = 0; i < m; i++)
            b.f[idx[i]] = a.f[i];
        lanes_put(df[f], &b);
    }
    struct lanes_i pa, pb;
    lanes_get_i(&pa, src->prim);
    lanes_get_i(&pb, dst->prim);
    for (unsigned i = 0; i < m; i++)
        pb.i[idx[i]] = pa.i[i];
    lanes_put_i(dst->prim, &pb);
}

/* The vectors that hold lanes 0..m-1. */
static inline unsigned vectors_for(unsigned m) { return (m + VW_LANES - 1) / VW_LANES; }

void bih_trace_packet(void *worker, struct bih_rays *r, unsigned lanes, unsigned anyhit,
                      unsigned depth)
{
    struct worker *w = worker;
    lanes &= LANES_ALL;
    if (!lanes || w->p->empty)
        return;
    unsigned sgn[3] = {0, 0, 0};
    for (unsigned a = 0; a < 3; a++)
        for (unsigned k = 0; k < BIH_VECS; k++)
            sgn[a] |= (unsigned)vwb_movemask(vwf_signbit(r->d[a][k])) << (VW_LANES * k);
    struct spe_counters *c = w->ctr;
    while (lanes) {
        unsigned l = (unsigned)__builtin_ctz(lanes);
        unsigned sign[3], same = lanes;
        for (unsigned a = 0; a < 3; a++) {
            sign[a] = (sgn[a] >> l) & 1u;
            same &= sign[a] ? sgn[a] : ~sgn[a];
        }
        unsigned m = (unsigned)__builtin_popcount(same);
        unsigned prefix = (1u << m) - 1u;
        /* The SPU's rule (4-lane vectors) decides whether to gather, at
         * any width, so the counts do not depend on the build. */
        if (same == prefix || (same >> 4 * ((m + 3) / 4)) == 0) {
            /* The live lanes already sit in the first vectors. */
            unsigned last = 32u - (unsigned)__builtin_clz(same);
            /* The common-origin instance reads the origin from lane 0. */
            bool co = (same & 1u) && common_origin(r, same);
            trace_pass_nv(w, r, same, anyhit & same, sign, vectors_for(last), co);
        } else {
            /* Gather them into the first vectors of a scratch packet. */
            unsigned idx[BIH_PACKET], ah = 0;
            unsigned i = 0;
            for (unsigned b = same; b; b &= b - 1, i++) {
                idx[i] = (unsigned)__builtin_ctz(b);
                ah |= ((anyhit >> idx[i]) & 1u) << i;
            }
            rays_gather(w->scratch, r, idx, m);
            trace_pass_nv(w, w->scratch, prefix, ah, sign, vectors_for(m),
                          common_origin(w->scratch, prefix));
            rays_scatter(r, w->scratch, idx, m);
        }
        c->packets++;
        if (depth <= DEPTH_MAX) {
            c->lanes_active_per_depth[depth] += m;
            c->lanes_total_per_depth[depth] += BIH_PACKET;
        }
        lanes &= ~same;
    }
}

void bih_rays_load(struct bih_rays *r, const struct ray *rays, unsigned n)
{
    static const struct ray dummy = {.dir = {0.0f, 0.0f, 1.0f}, .tmax = 0.0f};
    /* Four rays at a time are transposed into lanes (ox, oy, oz, tmin and
     * dx, dy, dz, tmax), then read as vectors of the build's width. */
    _Alignas(sizeof(vwf)) float f[8][BIH_PACKET];
    for (unsigned g = 0; g < BIH_PACKET; g += 4) {
        const struct ray *q[4];
        for (unsigned i = 0; i < 4; i++)
            q[i] = g + i < n ? &rays[g + i] : &dummy;
        v4f o[4], d[4];
        for (unsigned i = 0; i < 4; i++) {
            o[i] = v4f_load(q[i]->org);
            d[i] = v4f_load(q[i]->dir);
        }
        v4f_transpose(&o[0], &o[1], &o[2], &o[3]);
        v4f_transpose(&d[0], &d[1], &d[2], &d[3]);
        for (unsigned a = 0; a < 4; a++) {
            v4f_store(&f[a][g], o[a]);
            v4f_store(&f[4 + a][g], d[a]);
        }
    }
    vwf one = vwf_splat(1.0f);
    for (unsigned k = 0; k < BIH_VECS; k++) {
        for (unsigned a = 0; a < 3; a++) {
            r->o[a][k] = vwf_load(&f[a][VW_LANES * k]);
            r->d[a][k] = vwf_load(&f[4 + a][VW_LANES * k]);
            r->rd[a][k] = vwf_div(one, r->d[a][k]);
        }
        r->tmin[k] = vwf_load(&f[3][VW_LANES * k]);
        r->t[k] = vwf_load(&f[7][VW_LANES * k]);
        r->u[k] = r->v[k] = vwf_zero();
        r->prim[k] = vwi_splat((int32_t)HIT_NONE);
    }
}

/* The results of the first n lanes, as the shading and the oracle want
 * them: misses at +inf, shadow rays as HIT_ANY / HIT_NONE. */
static void rays_results(const struct bih_rays *r, const struct ray *rays, unsigned n,
                         struct hit *h)
{
    struct lanes_f t, u, v;
    struct lanes_i prim;
    lanes_get(&t, r->t);
    lanes_get(&u, r->u);
    lanes_get(&v, r->v);
    lanes_get_i(&prim, r->prim);
    for (unsigned i = 0; i < n; i++) {
        uint32_t pr = (uint32_t)prim.i[i];
        if (rays[i].kind == RAY_SHADOW)
            h[i] = (struct hit){.t = NAN, .prim = pr == HIT_NONE ? HIT_NONE : HIT_ANY};
        else if (pr == HIT_NONE)
            h[i] = (struct hit){.t = INFINITY, .prim = HIT_NONE};
        else
            h[i] = (struct hit){.t = t.f[i], .u = u.f[i], .v = v.f[i], .prim = pr};
    }
}

/* --- rendering: packets, shading, regrouping ------------------------------- */

static void packet_add(struct packet *pk, const struct ray *r)
{
    pk->ray[pk->n] = *r;
    pk->lanes |= 1u << pk->n;
    pk->n++;
}

/* Traces the shadow rays gathered so far, 16 at a time, and shades them. */
static void flush_shadows(struct worker *w)
{
    for (uint32_t first = 0; first < w->nshadow; first += BIH_PACKET) {
        unsigned n = w->nshadow - first < BIH_PACKET ? w->nshadow - first : BIH_PACKET;
        const struct ray *rays = &w->shadow[first];
        bih_rays_load(w->rays, rays, n);
        unsigned lanes = (1u << n) - 1u;
        bih_trace_packet(w, w->rays, lanes, lanes, DEPTH_MAX + 1);
        rays_results(w->rays, rays, n, w->hits);
        for (unsigned i = 0; i < n; i++)
            shade_result(&w->ctx, &rays[i], &w->hits[i], NULL, w->acc, w->spawn);
    }
    w->nshadow = 0;
}

static void push_pending(struct worker *w, const struct packet *pk)
{
    if (!pk->n)
        return;
    if (w->npend == w->pend_cap) {
        /* Cannot happen: depth first holds one sibling per level. */
        spe_fail(w->spe, ERR_LIMIT, "bih: packet stack of %u entries overflowed", w->pend_cap);
        return;
    }
    struct packet *dst = &w->pend[w->npend++];
    memcpy(dst->ray, pk->ray, pk->n * sizeof pk->ray[0]);
    dst->n = pk->n;
    dst->lanes = pk->lanes;
    dst->depth = pk->depth;
}

/* Traces and shades one packet (w->cur); pushes the packets its rays spawn. */
static void process_packet(struct worker *w)
{
    struct packet *pk = w->cur;
    struct spe *spe = w->spe;
    bih_rays_load(w->rays, pk->ray, pk->n);
    bih_trace_packet(w, w->rays, pk->lanes, 0, pk->depth);
    rays_results(w->rays, pk->ray, pk->n, w->hits);

    /* Shading records of the hit triangles: all DMAs in flight, one wait. */
    const struct scene_shading *rec[BIH_PACKET];
    uint32_t last = HIT_NONE;
    const struct scene_shading *last_rec = NULL;
    unsigned nrec = 0;
    for (unsigned i = 0; i < pk->n; i++) {
        rec[i] = NULL;
        uint32_t prim = w->hits[i].prim;
        if (!(pk->lanes >> i & 1u) || prim >= HIT_ANY)
            continue;
        if (prim != last) {
            struct scene_shading *buf = &w->rec[nrec++];
            dma_get(spe, buf, w->sc->shading + (ea_t)prim * sizeof *buf, sizeof *buf,
                    TAG_RECORDS);
            last = prim;
            last_rec = buf;
        }
        rec[i] = last_rec;
    }
    if (nrec)
        dma_wait(spe, 1u << TAG_RECORDS);

    struct packet *rp = w->refl, *tp = w->refr;
    rp->n = tp->n = 0;
    rp->lanes = tp->lanes = 0;
    rp->depth = tp->depth = pk->depth + 1;
    for (unsigned i = 0; i < pk->n; i++) {
        if (!(pk->lanes >> i & 1u))
            continue;
        unsigned ns = shade_result(&w->ctx, &pk->ray[i], &w->hits[i], rec[i], w->acc, w->spawn);
        for (unsigned j = 0; j < ns; j++) {
            const struct ray *s = &w->spawn[j];
            if (s->kind == RAY_SHADOW)
                w->shadow[w->nshadow++] = *s;
            else if (s->kind == RAY_REFRACT)
                packet_add(tp, s);
            else
                packet_add(rp, s);
        }
    }
    flush_shadows(w);
    push_pending(w, tp);
    push_pending(w, rp);
}

static void reset_caches(struct worker *w)
{
    w->memo_line = w->tmemo_line = UINT32_MAX;
    swc_invalidate(w->ncache);
    swc_invalidate(w->tcache);
    swc_invalidate(w->scache);
}

static void bih_render_tile(void *worker, const struct tile *tile)
{
    struct worker *w = worker;
    const struct job *job = w->job;
    w->ctx.log = frame_tile_log(job, tile);
    reset_caches(w);
    shade_acc_clear(w->acc, tile->w * tile->h);
    for (uint32_t by = 0; by < tile->h; by += 4) {
        for (uint32_t bx = 0; bx < tile->w; bx += 4) {
            struct packet *pk = w->cur;
            pk->n = BIH_PACKET;
            pk->lanes = 0;
            pk->depth = 0;
            for (uint32_t j = 0; j < 4; j++) {
                for (uint32_t i = 0; i < 4; i++) {
                    uint32_t x = bx + i, y = by + j, lane = 4 * j + i;
                    if (x < tile->w && y < tile->h) {
                        shade_primary(&w->ctx, tile->x + x, tile->y + y, y * tile->w + x,
                                      &pk->ray[lane]);
                        pk->lanes |= 1u << lane;
                    } else {
                        memset(&pk->ray[lane], 0, sizeof pk->ray[lane]);
                    }
                }
            }
            process_packet(w);
            while (w->npend && !spe_failed(w->spe)) {
                const struct packet *top = &w->pend[--w->npend];
                memcpy(w->cur->ray, top->ray, top->n * sizeof top->ray[0]);
                w->cur->n = top->n;
                w->cur->lanes = top->lanes;
                w->cur->depth = top->depth;
                process_packet(w);
            }
        }
    }
    shade_tile_store(&w->ctx, tile, w->acc, job->frame, w->sc->width);
}

/* --- trace jobs ------------------------------------------------------------ */

static void bih_trace_rays(void *worker, const struct tile *chunk)
{
    struct worker *w = worker;
    struct spe *spe = w->spe;
    const struct job *job = w->job;
    reset_caches(w);
    uint32_t first = chunk->x, end = chunk->x + chunk->w;
    uint32_t nb = (chunk->w + BIH_TRACE_BATCH - 1) / BIH_TRACE_BATCH;
    uint32_t n0 = chunk->w < BIH_TRACE_BATCH ? chunk->w : BIH_TRACE_BATCH;
    dma_get(spe, w->in[0], job->rays + (ea_t)first * sizeof(struct ray),
            n0 * (uint32_t)sizeof(struct ray), TAG_IN);
    for (uint32_t b = 0; b < nb; b++) {
        unsigned cb = b & 1u;
        uint32_t start = first + b * BIH_TRACE_BATCH;
        uint32_t n = end - start < BIH_TRACE_BATCH ? end - start : BIH_TRACE_BATCH;
        if (b + 1 < nb) {
            uint32_t s1 = start + BIH_TRACE_BATCH;
            uint32_t n1 = end - s1 < BIH_TRACE_BATCH ? end - s1 : BIH_TRACE_BATCH;
            dma_get(spe, w->in[cb ^ 1u], job->rays + (ea_t)s1 * sizeof(struct ray),
                    n1 * (uint32_t)sizeof(struct ray), TAG_IN + (cb ^ 1u));
        }
        /* This batch's rays, and the hit buffer free again (its put done). */
        dma_wait(spe, (1u << (TAG_IN + cb)) | (1u << (TAG_OUT + cb)));
        const struct ray *rays = w->in[cb];
        struct hit *out = w->out[cb];
        for (uint32_t i = 0; i < n; i += BIH_PACKET) {
            unsigned m = n - i < BIH_PACKET ? n - i : BIH_PACKET;
            unsigned anyhit = 0, depth = DEPTH_MAX + 1;
            for (unsigned l = 0; l < m; l++) {
                if (rays[i + l].kind == RAY_SHADOW)
                    anyhit |= 1u << l;
                else if (depth > DEPTH_MAX)
                    depth = rays[i + l].depth;
            }
            bih_rays_load(w->rays, &rays[i], m);
            bih_trace_packet(w, w->rays, (1u << m) - 1u, anyhit, depth);
            rays_results(w->rays, &rays[i], m, &out[i]);
        }
        w->ctr->rays += n;
        dma_put(spe, out, job->hits + (ea_t)start * sizeof(struct hit),
                n * (uint32_t)sizeof(struct hit), TAG_OUT + cb);
    }
    dma_wait(spe, (1u << TAG_OUT) | (1u << (TAG_OUT + 1)));
}

/* --- set-up ---------------------------------------------------------------- */

static void *bih_worker_begin(struct tracer *t, struct spe *spe, const struct job *job)
{
    struct worker *w = ls_alloc(spe, "bih worker", sizeof *w, 16);
    if (!w)
        return NULL;
    memset(w, 0, sizeof *w);
    w->spe = spe;
    w->ctr = spe_counters(spe);
    w->job = job;
    w->memo_line = w->tmemo_line = UINT32_MAX;
    w->p = ls_alloc(spe, "bih parameters", sizeof *w->p, BIH_LINE);
    w->sc = ls_alloc(spe, "bih scene parameters", sizeof *w->sc, 16);
    if (!w->p || !w->sc)
        return NULL;
    dma_get(spe, w->p, ea_from_ptr(&t->params), sizeof *w->p, TAG_PARAMS);
    dma_get(spe, w->sc, ea_from_ptr(&job->sc), sizeof *w->sc, TAG_PARAMS);
    dma_wait(spe, 1u << TAG_PARAMS);
    w->opts = job->shade;
    w->nodes = w->p->nodes;
    w->tris = w->p->tris;

    struct swc_desc nd = {.bytes = BIH_NODE_CACHE_BYTES, .ways = BIH_NODE_CACHE_WAYS};
    struct swc_desc td = {.bytes = BIH_TRI_CACHE_BYTES, .ways = BIH_TRI_CACHE_WAYS};
    struct swc_desc sd = {.bytes = BIH_SHADE_CACHE_BYTES, .ways = BIH_SHADE_CACHE_WAYS};
    w->ncache = swc_create(spe, "bih node cache", &nd);
    w->tcache = swc_create(spe, "bih triangle cache", &td);
    w->scache = swc_create(spe, "bih shading cache", &sd);
    w->rays = ls_alloc(spe, "bih packet", sizeof *w->rays, _Alignof(struct bih_rays));
    w->scratch =
        ls_alloc(spe, "bih gathered lanes", sizeof *w->scratch, _Alignof(struct bih_rays));
    w->stack = ls_alloc(spe, "bih traversal stack", BIH_MAX_DEPTH * sizeof *w->stack,
                        _Alignof(struct stack_entry));
    w->stack_node = ls_alloc(spe, "bih traversal stack nodes",
                             BIH_MAX_DEPTH * sizeof *w->stack_node, 16);
    w->hits = ls_alloc(spe, "bih packet hits", BIH_PACKET * sizeof *w->hits, 16);
    if (!w->ncache || !w->tcache || !w->scache || !w->rays || !w->scratch || !w->stack ||
        !w->stack_node || !w->hits)
        return NULL;

    if (job->kind == JOB_RENDER) {
        uint32_t npix = job->sched.tile_w * job->sched.tile_h;
        uint64_t acc_bytes = (uint64_t)npix * sizeof(struct pixel_acc);
        if (acc_bytes > LS_SIZE) {
            spe_fail(spe, ERR_LIMIT,
                     "bih: a %ux%u tile needs %llu bytes of pixel accumulators, more than the "
                     "%u-byte local store",
                     job->sched.tile_w, job->sched.tile_h, (unsigned long long)acc_bytes,
                     LS_SIZE);
            return NULL;
        }
        w->acc = ls_alloc(spe, "bih tile accumulators", (uint32_t)acc_bytes, 16);
        /* Depth first: one pending sibling per level, plus the current one's children. */
        w->pend_cap = job->shade.max_depth + 2;
        w->pend = ls_alloc(spe, "bih pending packets", w->pend_cap * sizeof *w->pend, 16);
        w->cur = ls_alloc(spe, "bih current packet", sizeof *w->cur, 16);
        w->refl = ls_alloc(spe, "bih reflection packet", sizeof *w->refl, 16);
        w->refr = ls_alloc(spe, "bih refraction packet", sizeof *w->refr, 16);
        w->shadow = ls_alloc(spe, "bih shadow rays", BIH_SHADOW_CAP * sizeof *w->shadow, 16);
        w->spawn = ls_alloc(spe, "bih spawned rays", SHADE_MAX_SPAWN * sizeof *w->spawn, 16);
        w->rec = ls_alloc(spe, "bih shading records", BIH_PACKET * sizeof *w->rec, 16);
        if (!w->acc || !w->pend || !w->cur || !w->refl || !w->refr || !w->shadow ||
            !w->spawn || !w->rec)
            return NULL;
    } else {
        for (unsigned i = 0; i < 2; i++) {
            w->in[i] = ls_alloc(spe, "bih ray batch", BIH_TRACE_BATCH * sizeof(struct ray), 16);
            w->out[i] = ls_alloc(spe, "bih hit batch", BIH_TRACE_BATCH * sizeof(struct hit), 16);
            if (!w->in[i] || !w->out[i])
                return NULL;
        }
    }
    w->ctx = (struct shade_ctx){
        .sc = w->sc, .opts = &w->opts, .spe = spe, .cache = w->scache, .ctr = w->ctr};
    return w;
}

static void bih_worker_end(void *worker)
{
    /* Everything lives in the local store, which goes with the worker. */
    (void)worker;
}

const struct tracer_ops bih_tracer = {
    .name = "bih",
    .summary = "4x4 packets over a Bounding Interval Hierarchy (Waechter & Keller 2006): the "
               "paper's baseline",
    .on_runtime = true,
    .build = bih_build,
    .worker_begin = bih_worker_begin,
    .render_tile = bih_render_tile,
    .trace_rays = bih_trace_rays,
    .worker_end = bih_worker_end,
    .destroy = bih_destroy,
};
