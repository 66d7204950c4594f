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
 * NULL = Embree's choice, the widest the CPU has) and fills the build's
 * time, bytes and detail ("Embree 3.13.5 BVH, <what>"). */
enum err_status embree_scene_build(struct embree_scene *es, const struct scene *s,
                                   unsigned threads, const char *max_isa, const char *what,
                                   struct build_stats *stats, struct err *e);

/* True if name is an instruction set Embree's max_isa accepts. */
bool embree_isa_known(const char *name);

void embree_scene_release(struct embree_scene *es);

#endif
