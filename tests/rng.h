/* The tests' pseudo-random numbers: SplitMix64 from a seed the test names.
 * Fixed seeds make a failure reproducible: the same seed gives the same rays
 * and scenes on every run and machine. Tests depend on the exact sequence,
 * so do not change the algorithm. (tests/test_bih.c and tests/test_simd.c
 * keep their own xorshift generators, whose sequences they were written
 * against.) */
#ifndef CELLRT_TESTS_RNG_H
#define CELLRT_TESTS_RNG_H

#include <stdint.h>

/* A generator: its state is the seed, e.g. struct rng r = {42}. */
struct rng {
    uint64_t s;
};

/* The next 64 random bits. */
static inline uint64_t rng_next(struct rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform in [a, b). */
static inline float rng_uniform(struct rng *r, float a, float b)
{
    double u = (double)(rng_next(r) >> 11) * (1.0 / 9007199254740992.0);
    return (float)((double)a + u * ((double)b - (double)a));
}

/* Uniform in [0, n). */
static inline uint32_t rng_below(struct rng *r, uint32_t n) { return (uint32_t)(rng_next(r) % n); }

/* A random direction (not normalised to exactly 1: the tracer must not care). */
static inline void rng_dir(struct rng *r, float d[3])
{
    float l;
    do {
        for (int k = 0; k < 3; k++)
            d[k] = rng_uniform(r, -1.0f, 1.0f);
        l = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    } while (l < 0.01f || l > 1.0f);
}

#endif
