/* An Embree 3 device and scene over a cellrt scene: what the single-ray
 * ("embree") and packet ("embree16") references share. Embree's default
 * build quality and flags, as a user of Embree would get them. */
#ifndef CELLRT_EMBREE_SCENE_H
#define CELLRT_EMBREE_SCENE_H

#include <embree3/rtcore.h>
#include <stdbool.h>
#include <stdint.h>

#include "cell/err.h"

struct scene;
struct build_stats;

struct embree_scene {
    RTCDevice device;
    RTCScene scene;
    _Atomic int64_t bytes; /* Embree's allocations, from its memory monitor */
    struct err *build_err; /* where Embree's error callback writes during the build */
};

/* Builds the BVH of s (threads: 0 = Embree's choice, every core; max_isa:
 * NULL = Embree's choice, the widest the CPU has; robust: Embree's robust
 * mode, RTC_SCENE_FLAG_ROBUST, whose triangle test is watertight, for
 * --watertight) and fills the build's time, bytes and detail ("Embree
 * 3.13.5 BVH, <what>"). */
enum err_status embree_scene_build(struct embree_scene *es, const struct scene *s,
                                   unsigned threads, const char *max_isa, bool robust,
                                   const char *what, struct build_stats *stats, struct err *e);

/* X(name): the instruction sets of Embree's max_isa (rtcNewDevice(3)), one
 * list for the check, the help and the messages. */
#define EMBREE_ISAS(X) X("sse2") X("sse4.2") X("avx") X("avx2") X("avx512")
#define EMBREE_ISA_WORD(name) " " name
/* The list as one string: " sse2 sse4.2 avx avx2 avx512". */
#define EMBREE_ISA_LIST EMBREE_ISAS(EMBREE_ISA_WORD)

/* True if name is one of EMBREE_ISAS. */
bool embree_isa_known(const char *name);

/* The instruction set Embree's kernels use on this CPU when held to
 * max_isa (NULL: no limit), one of EMBREE_ISAS: the widest that the CPU
 * has, Embree was built for and max_isa allows, as Embree picks it, checked
 * against the native packet widths the device reports. "unknown" if no
 * device can be made. */
const char *embree_isa_chosen(const char *max_isa);

/* Embree's version, "3.13.5". */
const char *embree_version(void);

void embree_scene_release(struct embree_scene *es);

#endif
