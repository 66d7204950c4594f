/* Tests of the 4-wide SIMD layer (cell/simd.h).
 *
 * simd/cross: every operation of tests/simd_scalar_ref.h run through this
 * build's implementation (SSE4.1, SSE2, or scalar in `make scalar`) and through
 * the scalar reference on the same inputs: every combination of special values
 * (NaN of both signs and several payloads, ±Inf, ±0, denormals, the float
 * limits of int32, INT32_MIN/MAX) and random inputs from a fixed seed. Results
 * must agree bit for bit; a float result may differ only in a NaN's payload,
 * and only where the operation computes rather than moves bits. Masks must be
 * whole lanes in both.
 *
 * The other tests pin the tricky semantics to hand-computed values, so that
 * the two implementations cannot agree on a wrong answer. */
#include <criterion/criterion.h>
#include <criterion/parameterized.h>

#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "cell/simd.h"
#include "tests/simd_scalar_ref.h"

/* ---- the implementation under test, through the same glue as the reference ---- */

#define IMPL_DEF(sig, op) SIMD_GEN_##sig(static, impl_##op, op)
#define IMPL_F_F(op, exact) IMPL_DEF(F_F, op)
#define IMPL_FF_F(op, exact) IMPL_DEF(FF_F, op)
#define IMPL_FFF_F(op, exact) IMPL_DEF(FFF_F, op)
#define IMPL_FF_M(op, exact) IMPL_DEF(FF_M, op)
#define IMPL_F_M(op, exact) IMPL_DEF(F_M, op)
#define IMPL_F_I(op, exact) IMPL_DEF(F_I, op)
#define IMPL_I_F(op, exact) IMPL_DEF(I_F, op)
#define IMPL_I_I(op, exact) IMPL_DEF(I_I, op)
#define IMPL_II_I(op, exact) IMPL_DEF(II_I, op)
#define IMPL_III_I(op, exact) IMPL_DEF(III_I, op)
#define IMPL_II_M(op, exact) IMPL_DEF(II_M, op)
#define IMPL_MFF_F(op, exact) IMPL_DEF(MFF_F, op)
#define IMPL_MII_I(op, exact) IMPL_DEF(MII_I, op)
#define IMPL_M_M(op, exact) IMPL_DEF(M_M, op)
#define IMPL_MM_M(op, exact) IMPL_DEF(MM_M, op)
#define IMPL_MMM_M(op, exact) IMPL_DEF(MMM_M, op)
#define IMPL_M_I(op, exact) IMPL_DEF(M_I, op)
#define IMPL_M_F(op, exact) IMPL_DEF(M_F, op)
#define IMPL_I_M(op, exact) IMPL_DEF(I_M, op)

SIMD_OPS_ALL(IMPL)

/* Any function; cast back to its signature (sig says which) before the call. */
typedef void (*any_fn)(void);

/* One operation: its name, its signature (e.g. "MFF_F"), both implementations. */
struct op_case {
    const char *name;
    const char *sig;
    any_fn ref, impl;
    int exact;
};

#define CASE(sig, op, exact) {#op, #sig, (any_fn)ref_##op, (any_fn)impl_##op, exact},
#define CASE_F_F(op, exact) CASE(F_F, op, exact)
#define CASE_FF_F(op, exact) CASE(FF_F, op, exact)
#define CASE_FFF_F(op, exact) CASE(FFF_F, op, exact)
#define CASE_FF_M(op, exact) CASE(FF_M, op, exact)
#define CASE_F_M(op, exact) CASE(F_M, op, exact)
#define CASE_F_I(op, exact) CASE(F_I, op, exact)
#define CASE_I_F(op, exact) CASE(I_F, op, exact)
#define CASE_I_I(op, exact) CASE(I_I, op, exact)
#define CASE_II_I(op, exact) CASE(II_I, op, exact)
#define CASE_III_I(op, exact) CASE(III_I, op, exact)
#define CASE_II_M(op, exact) CASE(II_M, op, exact)
#define CASE_MFF_F(op, exact) CASE(MFF_F, op, exact)
#define CASE_MII_I(op, exact) CASE(MII_I, op, exact)
#define CASE_M_M(op, exact) CASE(M_M, op, exact)
#define CASE_MM_M(op, exact) CASE(MM_M, op, exact)
#define CASE_MMM_M(op, exact) CASE(MMM_M, op, exact)
#define CASE_M_I(op, exact) CASE(M_I, op, exact)
#define CASE_M_F(op, exact) CASE(M_F, op, exact)
#define CASE_I_M(op, exact) CASE(I_M, op, exact)

static const struct op_case cases[] = {SIMD_OPS_ALL(CASE)};
#define N_CASES ((int)(sizeof cases / sizeof cases[0]))

/* ---- inputs ---- */

/* Bits of the special floats every operation sees in every combination. */
static const uint32_t special_f[] = {
    0x00000000u, 0x80000000u,             /* +0, -0 */
    0x3f800000u, 0xbf800000u,             /* ±1 */
    0x3f000000u, 0xbf000000u,             /* ±0.5 */
    0x3fc00000u, 0xbfc00000u,             /* ±1.5 */
    0x40200000u, 0xc0200000u,             /* ±2.5 */
    0x3f7fffffu, 0xbf7fffffu,             /* ±(1 - 2^-24) */
    0x00000001u, 0x80000001u,             /* smallest denormals */
    0x007fffffu, 0x807fffffu,             /* largest denormals */
    0x00800000u, 0x80800000u,             /* ±FLT_MIN */
    0x7f7fffffu, 0xff7fffffu,             /* ±FLT_MAX */
    0x7f800000u, 0xff800000u,             /* ±Inf */
    0x7fc00000u, 0xffc00000u,             /* quiet NaN, both signs */
    0x7fc12345u, 0xffd00001u,             /* quiet NaN with payloads */
    0x7f800001u, 0xff812345u,             /* signalling NaN */
    0x4afffffeu, 0xcafffffeu,             /* ±(2^23 - 1) */
    0x4affffffu, 0xcaffffffu,             /* ±(2^23 - 0.5) */
    0x4b000000u, 0xcb000000u,             /* ±2^23 */
    0x4effffffu, 0xceffffffu,             /* ±2147483520, largest below 2^31 */
    0x4f000000u, 0xcf000000u,             /* ±2^31 */
    0xcf000001u, 0x501502f9u, 0xd01502f9u /* below -2^31, ±1e10 */
};
#define N_SPECIAL_F ((int)(sizeof special_f / sizeof special_f[0]))

/* Special int32 values. */
static const int32_t special_i[] = {
    0, 1, -1, 2, -2, 3, 31, 32, 33, 63, INT32_MIN, INT32_MAX, INT32_MIN + 1, INT32_MAX - 1,
    0x55555555, (int32_t)0xaaaaaaaau, 16777216, 16777217, 16777219, -16777217, 65536, -65536,
    0x7fffff80, (int32_t)0x80000080u, 0x40000000, 15, 16
};
#define N_SPECIAL_I ((int)(sizeof special_i / sizeof special_i[0]))

/* xorshift64*: a fixed, fast, well-mixed sequence. */
static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 0x2545f4914f6cdd1dull;
}

/* The float bits of a. */
static uint32_t fbits(float a) { uint32_t u; memcpy(&u, &a, sizeof u); return u; }
/* The float with bits u. */
static float fval(uint32_t u) { float a; memcpy(&a, &u, sizeof a); return a; }

/* A random float lane, weighted toward the values where implementations part. */
static uint32_t random_f(uint64_t *s)
{
    uint64_t r = rng_next(s);
    uint32_t hi = (uint32_t)(r >> 32);
    switch (r % 8) {
    case 0: return special_f[hi % N_SPECIAL_F];
    case 1: case 2: return hi;                                      /* any bits */
    case 3: return fbits((float)((int32_t)(hi % 17) - 8) * 0.5f);  /* small halves */
    case 4: return fbits((float)(hi >> 8) * (200.0f / 16777216.0f) - 100.0f);
    case 5: return (hi & 0x807fffffu) | ((127u + 16u + (hi >> 8) % 18u) << 23); /* 2^16..2^33 */
    case 6: return hi & 0x807fffffu;                                /* denormals */
    default: return (hi & 0x80ffffffu) | 0x3f000000u;               /* 0.5..2 */
    }
}

/* A random int32 lane. */
static uint32_t random_i(uint64_t *s)
{
    uint64_t r = rng_next(s);
    uint32_t hi = (uint32_t)(r >> 32);
    switch (r % 6) {
    case 0: return (uint32_t)special_i[hi % N_SPECIAL_I];
    case 1: case 2: return hi;
    case 3: return (uint32_t)((int32_t)(hi % 17) - 8);
    case 4: return (uint32_t)(1u << (hi % 32)) + (hi >> 30) - 2u;   /* near powers of 2 */
    default: return (hi & 0x01ffffffu) - 0x01000000u;               /* around ±2^24 */
    }
}

/* The operand kinds of sig, e.g. "MFF" for "MFF_F", and the result kind. */
static void sig_kinds(const char *sig, char in[4], char *out)
{
    int n = 0;
    while (sig[n] != '_') { in[n] = sig[n]; n++; }
    in[n] = 0;
    *out = sig[n + 1];
}

/* Random operands; later operands of a kind often reuse the first's lane, or
 * its negation, so that equal values, ±0 pairs and ties are common. */
static void random_operands(uint64_t *s, const char *kinds, uint32_t in[3][4])
{
    for (int j = 0; kinds[j]; j++)
        for (int k = 0; k < 4; k++) {
            uint64_t r = rng_next(s) % 16;
            if (kinds[j] == 'M') {
                in[j][k] = (r & 1) ? 0xffffffffu : 0u;
                continue;
            }
            in[j][k] = kinds[j] == 'F' ? random_f(s) : random_i(s);
            int first = kinds[0] == 'M' ? 1 : 0;
            if (j > first && kinds[j] == kinds[first]) {
                if (r < 4) in[j][k] = in[first][k];
                else if (r < 6) in[j][k] = kinds[j] == 'F' ? in[first][k] ^ 0x80000000u : 0u - in[first][k];
            }
        }
}

/* Operands of the special-value sweep number `round`: operand j's lane 0 walks
 * every value (its index the j-th digit of round), the other lanes take other
 * offsets so that cross-lane operations see mixes too. */
static void special_operands(long round, const char *kinds, uint32_t in[3][4])
{
    long base = round;
    for (int j = 0; kinds[j]; j++) {
        int n = kinds[j] == 'F' ? N_SPECIAL_F : kinds[j] == 'I' ? N_SPECIAL_I : 16;
        long d = base % n;
        base /= n;
        for (int k = 0; k < 4; k++) {
            long idx = (d + (long)k * (2 * j + 1) * 7) % n;
            if (kinds[j] == 'F') in[j][k] = special_f[idx];
            else if (kinds[j] == 'I') in[j][k] = (uint32_t)special_i[idx];
            else in[j][k] = ((d >> k) & 1) ? 0xffffffffu : 0u;
        }
    }
}

/* The number of special-value rounds for kinds: every combination. */
static long special_rounds(const char *kinds)
{
    long n = 1;
    for (int j = 0; kinds[j]; j++)
        n *= kinds[j] == 'F' ? N_SPECIAL_F : kinds[j] == 'I' ? N_SPECIAL_I : 16;
    return n;
}

/* ---- calling either implementation on bit arrays ---- */

typedef void (*fn1)(const float *, float *);
typedef void (*fn1fi)(const float *, int32_t *);
typedef void (*fn1if)(const int32_t *, float *);
typedef void (*fn1ii)(const int32_t *, int32_t *);
typedef void (*fn2f)(const float *, const float *, float *);
typedef void (*fn2fi)(const float *, const float *, int32_t *);
typedef void (*fn2ii)(const int32_t *, const int32_t *, int32_t *);
typedef void (*fn3f)(const float *, const float *, const float *, float *);
typedef void (*fn3ii)(const int32_t *, const int32_t *, const int32_t *, int32_t *);
typedef void (*fn3iff)(const int32_t *, const float *, const float *, float *);

/* Runs fn (of signature sig) on the operand bits in, result bits to out. The
 * bits go through arrays of the right type so no pointer is type-punned. */
static void call(const char *sig, any_fn fn, uint32_t in[3][4], uint32_t out[4])
{
    float f[3][4], fo[4];
    int32_t i[3][4], io[4];
    memcpy(f, in, sizeof f);
    memcpy(i, in, sizeof i);
    char kinds[4], res;
    sig_kinds(sig, kinds, &res);
    bool float_out = res == 'F';
    /* The C signature: M travels as int32_t, like I. */
    char c[5] = {0};
    for (int j = 0; kinds[j]; j++) c[j] = kinds[j] == 'F' ? 'F' : 'I';
    if (!strcmp(c, "F") && float_out) ((fn1)fn)(f[0], fo);
    else if (!strcmp(c, "F")) ((fn1fi)fn)(f[0], io);
    else if (!strcmp(c, "I") && float_out) ((fn1if)fn)(i[0], fo);
    else if (!strcmp(c, "I")) ((fn1ii)fn)(i[0], io);
    else if (!strcmp(c, "FF") && float_out) ((fn2f)fn)(f[0], f[1], fo);
    else if (!strcmp(c, "FF")) ((fn2fi)fn)(f[0], f[1], io);
    else if (!strcmp(c, "II")) ((fn2ii)fn)(i[0], i[1], io);
    else if (!strcmp(c, "FFF")) ((fn3f)fn)(f[0], f[1], f[2], fo);
    else if (!strcmp(c, "III")) ((fn3ii)fn)(i[0], i[1], i[2], io);
    else if (!strcmp(c, "IFF")) ((fn3iff)fn)(i[0], f[1], f[2], fo);
    else cr_assert_fail("no caller for signature %s", sig);
    if (float_out) memcpy(out, fo, sizeof fo);
    else memcpy(out, io, sizeof io);
}

/* Bits x and y agree: equal, or both NaN where payloads may differ. */
static bool agree(uint32_t x, uint32_t y, char kind, int exact)
{
    if (x == y) return true;
    if (kind != 'F' || exact) return false;
    return (x & 0x7fffffffu) > 0x7f800000u && (y & 0x7fffffffu) > 0x7f800000u;
}

/* Formats four lanes of bits as hex. */
static void fmt_lanes(char *buf, size_t n, const uint32_t v[4])
{
    snprintf(buf, n, "%08x %08x %08x %08x", v[0], v[1], v[2], v[3]);
}

/* Runs one input through both implementations; returns false (and describes
 * the first difference in msg) on a mismatch or a partial mask. */
static bool check_one(const struct op_case *c, uint32_t in[3][4], char *msg, size_t n)
{
    uint32_t r[4], t[4];
    char kinds[4], res;
    sig_kinds(c->sig, kinds, &res);
    call(c->sig, c->ref, in, r);
    call(c->sig, c->impl, in, t);
    bool ok = true;
    for (int k = 0; k < 4; k++) {
        if (!agree(r[k], t[k], res, c->exact)) ok = false;
        if (res == 'M' && ((r[k] != 0 && r[k] != 0xffffffffu) || (t[k] != 0 && t[k] != 0xffffffffu))) ok = false;
    }
    if (!ok) {
        char a[3][48] = {{0}}, rb[48], tb[48];
        for (int j = 0; kinds[j]; j++) fmt_lanes(a[j], sizeof a[j], in[j]);
        fmt_lanes(rb, sizeof rb, r);
        fmt_lanes(tb, sizeof tb, t);
        snprintf(msg, n, "%s (%s): in [%s] [%s] [%s] -> scalar [%s], %s [%s]", c->name, c->sig, a[0], a[1],
                 a[2], rb, CELLRT_SIMD_IMPL, tb);
    }
    return ok;
}

/* Random vectors per operation, on top of the special-value sweep. */
#define RANDOM_ROUNDS 20000

ParameterizedTestParameters(simd, cross)
{
    static int idx[N_CASES];
    for (int k = 0; k < N_CASES; k++) idx[k] = k;
    return cr_make_param_array(int, idx, N_CASES);
}

/* One operation against the scalar reference on every special combination
 * and RANDOM_ROUNDS random inputs. */
ParameterizedTest(int *which, simd, cross)
{
    const struct op_case *c = &cases[*which];
    char kinds[4], res, first[600] = "", msg[600];
    sig_kinds(c->sig, kinds, &res);
    long fails = 0, rounds = special_rounds(kinds);
    uint32_t in[3][4] = {{0}};
    for (long r = 0; r < rounds; r++) {
        special_operands(r, kinds, in);
        if (!check_one(c, in, msg, sizeof msg) && fails++ == 0) strcpy(first, msg);
    }
    uint64_t s = 0x9e3779b97f4a7c15ull ^ (uint64_t)(*which + 1) * 0x100000001b3ull;
    for (long r = 0; r < RANDOM_ROUNDS; r++) {
        random_operands(&s, kinds, in);
        if (!check_one(c, in, msg, sizeof msg) && fails++ == 0) strcpy(first, msg);
    }
    cr_expect(fails == 0, "%ld of %ld inputs differ; first: %s", fails, rounds + RANDOM_ROUNDS, first);
}

/* The reference really is the scalar build, and this build is what the
 * compiler flags say, so the cross-check compares what it claims to. */
Test(simd, implementations)
{
    cr_expect_str_eq(ref_simd_impl(), "scalar");
#if defined(CELLRT_SIMD_SCALAR)
    cr_expect_str_eq(CELLRT_SIMD_IMPL, "scalar");
#elif defined(__SSE4_1__)
    cr_expect_str_eq(CELLRT_SIMD_IMPL, "sse4.1");
#else
    cr_expect_str_eq(CELLRT_SIMD_IMPL, "sse2");
#endif
    cr_expect_eq(sizeof(v4f), 16);
    cr_expect_eq(sizeof(v4i), 16);
    cr_expect_eq(sizeof(v4b), 16);
    cr_expect_eq(_Alignof(v4f), 16);
    cr_expect_eq(_Alignof(v4i), 16);
    cr_expect_eq(_Alignof(v4b), 16);
}

/* The transpose against the reference and against its definition. */
Test(simd, transpose)
{
    float m[4][4], want[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) m[i][j] = (float)(10 * i + j);
    memcpy(want, m, sizeof m);
    ref_v4f_transpose(want);
    v4f r0 = v4f_loadu(m[0]), r1 = v4f_loadu(m[1]), r2 = v4f_loadu(m[2]), r3 = v4f_loadu(m[3]);
    v4f_transpose(&r0, &r1, &r2, &r3);
    v4f rows[4] = {r0, r1, r2, r3};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            cr_expect_eq(fbits(v4f_extract(rows[i], j)), fbits(m[j][i]), "row %d lane %d", i, j);
            cr_expect_eq(fbits(want[i][j]), fbits(m[j][i]), "reference row %d lane %d", i, j);
        }
}

/* ---- hand-computed semantics ---- */

/* Expects lanes of v to have the bits b0..b3. */
static void expect_fbits(v4f v, uint32_t b0, uint32_t b1, uint32_t b2, uint32_t b3, const char *what)
{
    uint32_t want[4] = {b0, b1, b2, b3};
    for (int k = 0; k < 4; k++)
        cr_expect_eq(fbits(v4f_extract(v, k)), want[k], "%s lane %d: %08x, want %08x", what, k,
                     fbits(v4f_extract(v, k)), want[k]);
}

/* Expects lanes of v to be a..d. */
static void expect_i(v4i v, int32_t a, int32_t b, int32_t c, int32_t d, const char *what)
{
    int32_t want[4] = {a, b, c, d};
    for (int k = 0; k < 4; k++)
        cr_expect_eq(v4i_extract(v, k), want[k], "%s lane %d: %d, want %d", what, k, v4i_extract(v, k), want[k]);
}

#define QNAN 0x7fc00000u
#define F_NAN fval(QNAN)
#define F_INF fval(0x7f800000u)

/* minps/maxps: the second operand wins on NaN and on two zeros. */
Test(simd, min_max_nan_and_zero)
{
    v4f a = v4f_set(F_NAN, 1.0f, 0.0f, -0.0f);
    v4f b = v4f_set(1.0f, F_NAN, -0.0f, 0.0f);
    expect_fbits(v4f_min(a, b), 0x3f800000u, QNAN, 0x80000000u, 0x00000000u, "min");
    expect_fbits(v4f_max(a, b), 0x3f800000u, QNAN, 0x80000000u, 0x00000000u, "max");
    expect_fbits(v4f_min(v4f_set(1, 2, -3, F_INF), v4f_set(2, 1, -2, 5)), 0x3f800000u, 0x3f800000u,
                 fbits(-3.0f), fbits(5.0f), "min plain");
    expect_fbits(v4f_max(v4f_set(1, 2, -3, -F_INF), v4f_set(2, 1, -2, 5)), fbits(2.0f), fbits(2.0f),
                 fbits(-2.0f), fbits(5.0f), "max plain");
    /* clamp: NaN goes to lo */
    expect_fbits(v4f_clamp(v4f_set(F_NAN, -5, 5, 0.5f), v4f_zero(), v4f_splat(1)), 0, 0, 0x3f800000u,
                 0x3f000000u, "clamp");
}

/* cvttps2dq: truncation, INT32_MIN for NaN, Inf and out of range. */
Test(simd, to_int_truncates_and_saturates_to_int_min)
{
    expect_i(v4f_to_v4i(v4f_set(F_NAN, F_INF, -F_INF, 2147483648.0f)), INT32_MIN, INT32_MIN, INT32_MIN,
             INT32_MIN, "special");
    expect_i(v4f_to_v4i(v4f_set(2147483520.0f, -2147483648.0f, fval(0xcf000001u), 3e9f)), 2147483520,
             INT32_MIN, INT32_MIN, INT32_MIN, "edges");
    expect_i(v4f_to_v4i(v4f_set(-1.9f, 1.9f, -0.0f, -0.5f)), -1, 1, 0, 0, "truncation");
    expect_i(v4f_floor_v4i(v4f_set(-1.9f, 1.9f, -0.0f, -0.5f)), -2, 1, 0, -1, "floor");
    expect_i(v4f_floor_v4i(v4f_set(F_NAN, 3e9f, -3e9f, -2147483648.0f)), INT32_MIN, INT32_MIN, INT32_MIN,
             INT32_MIN, "floor special");
    expect_i(v4f_floor_v4i(v4f_set(fval(0x80000001u), 8388607.5f, -8388607.5f, -3.0f)), -1, 8388607, -8388608,
             -3, "floor edges");
    expect_i(v4f_floor_v4i(v4f_set(fval(0x00000001u), 2147483520.0f, fval(0xceffffffu), 1.0f)), 0, 2147483520,
             -2147483520, 1, "floor big");
}

/* floorf's float results: sign of zero kept, Inf and NaN unchanged. */
Test(simd, floor_float)
{
    expect_fbits(v4f_floor(v4f_set(-0.0f, -0.5f, 0.5f, fval(0x80000001u))), 0x80000000u, fbits(-1.0f), 0,
                 fbits(-1.0f), "small");
    expect_fbits(v4f_floor(v4f_set(F_INF, -F_INF, 8388608.5f, -8388607.5f)), 0x7f800000u, 0xff800000u,
                 fbits(8388608.0f), fbits(-8388608.0f), "big");
    cr_expect(v4b_all(v4f_isnan(v4f_floor(v4f_splat(F_NAN)))));
}

/* signbit, isnan, isfinite on the special values. */
Test(simd, classification)
{
    v4f a = v4f_set(-0.0f, 0.0f, fval(0xffc00000u), F_NAN);
    cr_expect_eq(v4b_movemask(v4f_signbit(a)), 0x5);
    cr_expect_eq(v4b_movemask(v4f_isnan(a)), 0xc);
    cr_expect_eq(v4b_movemask(v4f_isfinite(a)), 0x3);
    v4f b = v4f_set(-F_INF, F_INF, fval(0x80000001u), 1.0f);
    cr_expect_eq(v4b_movemask(v4f_signbit(b)), 0x5);
    cr_expect_eq(v4b_movemask(v4f_isnan(b)), 0x0);
    cr_expect_eq(v4b_movemask(v4f_isfinite(b)), 0xc);
}

/* Ordered compares are false on NaN, neq true; +0 == -0. */
Test(simd, compares_with_nan)
{
    v4f a = v4f_set(F_NAN, 1.0f, F_NAN, 0.0f);
    v4f b = v4f_set(1.0f, F_NAN, F_NAN, -0.0f);
    cr_expect_eq(v4b_movemask(v4f_lt(a, b)), 0);
    cr_expect_eq(v4b_movemask(v4f_le(a, b)), 0x8);
    cr_expect_eq(v4b_movemask(v4f_gt(a, b)), 0);
    cr_expect_eq(v4b_movemask(v4f_ge(a, b)), 0x8);
    cr_expect_eq(v4b_movemask(v4f_eq(a, b)), 0x8);
    cr_expect_eq(v4b_movemask(v4f_neq(a, b)), 0x7);
    v4f c = v4f_set(1, 2, 3, 4), d = v4f_set(2, 2, 4, 0);
    cr_expect_eq(v4b_movemask(v4f_lt(c, d)), 0x5);
    cr_expect_eq(v4b_movemask(v4f_le(c, d)), 0x7);
    cr_expect_eq(v4b_movemask(v4f_gt(c, d)), 0x8);
    cr_expect_eq(v4b_movemask(v4f_ge(c, d)), 0xa);
}

/* Rotations and shuffles move lanes as documented. */
Test(simd, rotations_and_shuffles)
{
    v4f a = v4f_set(0, 1, 2, 3);
    expect_fbits(v4f_rot1(a), fbits(1), fbits(2), fbits(3), fbits(0), "rot1");
    expect_fbits(v4f_rot2(a), fbits(2), fbits(3), fbits(0), fbits(1), "rot2");
    expect_fbits(v4f_rot3(a), fbits(3), fbits(0), fbits(1), fbits(2), "rot3");
    expect_fbits(v4f_rotxyz1(a), fbits(1), fbits(2), fbits(0), fbits(3), "rotxyz1");
    expect_fbits(v4f_rotxyz2(a), fbits(2), fbits(0), fbits(1), fbits(3), "rotxyz2");
    expect_fbits(v4f_shuffle(a, 3, 3, 0, 1), fbits(3), fbits(3), fbits(0), fbits(1), "shuffle");
    v4f b = v4f_set(10, 11, 12, 13);
    expect_fbits(v4f_shuffle2(a, b, 2, 0, 3, 1), fbits(2), fbits(0), fbits(13), fbits(11), "shuffle2");
    expect_fbits(v4f_unpacklo(a, b), fbits(0), fbits(10), fbits(1), fbits(11), "unpacklo");
    expect_fbits(v4f_unpackhi(a, b), fbits(2), fbits(12), fbits(3), fbits(13), "unpackhi");
    v4i c = v4i_set(0, 1, 2, 3);
    expect_i(v4i_rot1(c), 1, 2, 3, 0, "v4i_rot1");
    expect_i(v4i_rot3(c), 3, 0, 1, 2, "v4i_rot3");
    expect_i(v4i_rotxyz1(c), 1, 2, 0, 3, "v4i_rotxyz1");
    expect_i(v4i_shuffle(c, 0, 0, 3, 2), 0, 0, 3, 2, "v4i_shuffle");
    /* the macros evaluate their argument once */
    int calls = 0;
    v4f d = v4f_rot1((calls++, a));
    v4i e = v4i_rot2((calls++, c));
    cr_expect_eq(calls, 2);
    (void)d;
    (void)e;
}

/* movemask bit i is lane i; from_movemask inverts it; any/all/none/count. */
Test(simd, masks)
{
    v4b m = v4f_lt(v4f_set(1, 2, 3, 4), v4f_set(2, 2, 4, 0)); /* T F T F */
    cr_expect_eq(v4b_movemask(m), 0x5);
    cr_expect(v4b_extract(m, 0) && !v4b_extract(m, 1) && v4b_extract(m, 2) && !v4b_extract(m, 3));
    for (int bits = 0; bits < 16; bits++) {
        v4b b = v4b_from_movemask(bits);
        cr_expect_eq(v4b_movemask(b), bits);
        cr_expect_eq(v4b_any(b), bits != 0);
        cr_expect_eq(v4b_all(b), bits == 15);
        cr_expect_eq(v4b_none(b), bits == 0);
        cr_expect_eq(v4b_count(b), __builtin_popcount((unsigned)bits));
        cr_expect_eq(v4b_movemask(v4b_not(b)), 15 - bits);
        cr_expect_eq(v4b_movemask(v4b_andnot(v4b_true(), b)), 15 - bits);
        expect_i(v4b_as_v4i(b), -(bits & 1), -((bits >> 1) & 1), -((bits >> 2) & 1), -((bits >> 3) & 1),
                 "as_v4i");
    }
    cr_expect_eq(v4b_movemask(v4b_from_movemask(0x35)), 0x5); /* high bits ignored */
    cr_expect_eq(v4b_movemask(v4b_true()), 15);
    cr_expect_eq(v4b_movemask(v4b_false()), 0);
    cr_expect_eq(v4b_movemask(v4b_and(v4b_from_movemask(0xc), v4b_from_movemask(0xa))), 0x8);
    cr_expect_eq(v4b_movemask(v4b_or(v4b_from_movemask(0xc), v4b_from_movemask(0xa))), 0xe);
    cr_expect_eq(v4b_movemask(v4b_xor(v4b_from_movemask(0xc), v4b_from_movemask(0xa))), 0x6);
    cr_expect_eq(v4b_movemask(v4b_andnot(v4b_from_movemask(0xc), v4b_from_movemask(0xa))), 0x4);
    cr_expect_eq(v4b_movemask(v4b_select(v4b_from_movemask(0x3), v4b_from_movemask(0x5),
                                         v4b_from_movemask(0xa))), 0x9);
}

/* select copies whole lanes, NaN payloads included. */
Test(simd, select)
{
    v4b m = v4b_from_movemask(0xa); /* F T F T */
    v4f a = v4f_set(1, fval(0x7fc12345u), 3, -0.0f), b = v4f_set(fval(0xffd00001u), 6, 7, 8);
    expect_fbits(v4f_select(m, a, b), 0xffd00001u, 0x7fc12345u, fbits(7), 0x80000000u, "v4f_select");
    expect_i(v4i_select(m, v4i_set(1, 2, 3, 4), v4i_set(5, 6, 7, 8)), 5, 2, 7, 4, "v4i_select");
    /* the paper's spu_and(step, compare) */
    expect_i(v4i_and(v4i_set(1, -1, 1, -1), v4b_as_v4i(m)), 0, -1, 0, -1, "and mask");
    expect_fbits(v4f_and(v4f_splat(2.0f), v4b_as_v4f(m)), 0, fbits(2), 0, fbits(2), "and mask float");
}

/* Bitwise float ops, andnot's operand order, xorsign, abs/neg of NaN and 0. */
Test(simd, bits)
{
    v4f a = v4f_set(-1.0f, 2.0f, -0.0f, fval(0xffc00001u));
    expect_fbits(v4f_abs(a), fbits(1), fbits(2), 0, 0x7fc00001u, "abs");
    expect_fbits(v4f_neg(a), fbits(1), fbits(-2), 0, 0x7fc00001u, "neg");
    v4f x = v4i_as_v4f(v4i_splat(0x0ff0)), y = v4i_as_v4f(v4i_splat(0x00ff));
    expect_i(v4f_as_v4i(v4f_andnot(x, y)), 0x0f00, 0x0f00, 0x0f00, 0x0f00, "andnot = a & ~b");
    expect_i(v4i_andnot(v4i_splat(0x0ff0), v4i_splat(0x00ff)), 0x0f00, 0x0f00, 0x0f00, 0x0f00, "v4i_andnot");
    expect_fbits(v4f_xorsign(v4f_set(1, -2, 3, -4), v4f_set(-0.0f, -1, 0, F_NAN)), fbits(-1), fbits(2), fbits(3),
                 fbits(-4), "xorsign");
}

/* Arithmetic: madd rounds twice, nmsub's zero is +0, div/sqrt exact. */
Test(simd, arithmetic)
{
    float e = 1.0f + 1.0f / 4096.0f; /* e*e = 1 + 2^-11 + 2^-24: the 2^-24 rounds away */
    float c = -(1.0f + 1.0f / 2048.0f);
    expect_fbits(v4f_madd(v4f_splat(e), v4f_splat(e), v4f_splat(c)), 0, 0, 0, 0, "madd rounds twice");
    expect_fbits(v4f_msub(v4f_splat(e), v4f_splat(e), v4f_splat(-c)), 0, 0, 0, 0, "msub rounds twice");
    expect_fbits(v4f_nmsub(v4f_splat(1), v4f_splat(1), v4f_splat(1)), 0, 0, 0, 0, "nmsub zero is +0");
    expect_fbits(v4f_madd(v4f_set(2, 3, 4, 5), v4f_set(1, 2, 3, 4), v4f_set(1, 1, 1, 1)), fbits(3), fbits(7),
                 fbits(13), fbits(21), "madd");
    expect_fbits(v4f_nmsub(v4f_set(2, 3, 4, 5), v4f_set(1, 2, 3, 4), v4f_set(1, 1, 1, 1)), fbits(-1), fbits(-5),
                 fbits(-11), fbits(-19), "nmsub");
    float third = 1.0f / 3.0f;
    expect_fbits(v4f_div(v4f_splat(1), v4f_set(3, 0, -0.0f, F_INF)), fbits(third), 0x7f800000u, 0xff800000u, 0,
                 "div");
    expect_fbits(v4f_sqrt(v4f_set(2, 4, -0.0f, F_INF)), 0x3fb504f3u, fbits(2), 0x80000000u, 0x7f800000u, "sqrt");
    cr_expect(v4b_all(v4f_isnan(v4f_sqrt(v4f_splat(-1)))));
}

/* Integer semantics: wrapping, signed min/max, shifts past 31, conversions. */
Test(simd, integers)
{
    expect_i(v4i_mullo(v4i_set(INT32_MAX, -3, 65536, 7), v4i_set(2, 5, 65536, -1)), -2, -15, 0, -7, "mullo");
    expect_i(v4i_add(v4i_set(INT32_MAX, INT32_MIN, 1, -1), v4i_set(1, -1, 2, -2)), INT32_MIN, INT32_MAX, 3, -3,
             "add wraps");
    expect_i(v4i_min(v4i_set(INT32_MIN, 5, -1, 0), v4i_set(INT32_MAX, 4, 1, 0)), INT32_MIN, 4, -1, 0, "min");
    expect_i(v4i_max(v4i_set(INT32_MIN, 5, -1, 0), v4i_set(INT32_MAX, 4, 1, 0)), INT32_MAX, 5, 1, 0, "max");
    expect_i(v4i_clamp(v4i_set(-5, 3, 99, INT32_MIN), v4i_zero(), v4i_splat(10)), 0, 3, 10, 0, "clamp");
    expect_i(v4i_from_bytes(0xff80f001u), 1, 0xf0, 0x80, 0xff, "from_bytes: zero-extended, low byte first");
    v4i a = v4i_set(-8, 1, INT32_MIN, 0x40000000);
    expect_i(v4i_sra(a, 1), -4, 0, -1073741824, 0x20000000, "sra 1");
    expect_i(v4i_srl(a, 28), 15, 0, 8, 4, "srl 28");
    expect_i(v4i_sll(a, 31), 0, INT32_MIN, 0, 0, "sll 31");
    expect_i(v4i_sll(a, 32), 0, 0, 0, 0, "sll 32");
    expect_i(v4i_srl(a, 32), 0, 0, 0, 0, "srl 32");
    expect_i(v4i_sra(a, 40), -1, 0, -1, 0, "sra 40");
    cr_expect_eq(v4b_movemask(v4i_lt(v4i_set(INT32_MIN, 0, 1, -1), v4i_set(INT32_MAX, 0, 0, 0))), 0x9);
    cr_expect_eq(v4b_movemask(v4i_gt(v4i_set(INT32_MIN, 0, 1, -1), v4i_set(INT32_MAX, 0, 0, 0))), 0x4);
    cr_expect_eq(v4b_movemask(v4i_eq(v4i_set(INT32_MIN, 0, 1, -1), v4i_set(INT32_MAX, 0, 0, 0))), 0x2);
    cr_expect_eq(v4b_movemask(v4i_neq(v4i_set(INT32_MIN, 0, 1, -1), v4i_set(INT32_MAX, 0, 0, 0))), 0xd);
    cr_expect_eq(v4b_movemask(v4i_le(v4i_set(INT32_MIN, 0, 1, -1), v4i_set(INT32_MAX, 0, 0, 0))), 0xb);
    cr_expect_eq(v4b_movemask(v4i_ge(v4i_set(INT32_MIN, 0, 1, -1), v4i_set(INT32_MAX, 0, 0, 0))), 0x6);
    expect_fbits(v4i_to_v4f(v4i_set(16777217, 16777219, INT32_MAX, INT32_MIN)), fbits(16777216.0f),
                 fbits(16777220.0f), fbits(2147483648.0f), fbits(-2147483648.0f), "to_v4f rounds to even");
}

/* orx and hsum across lanes; extract and insert with a run-time lane. */
Test(simd, across_lanes)
{
    expect_i(v4i_orx(v4i_set(1, 2, 4, 0x100)), 0x107, 0x107, 0x107, 0x107, "orx");
    expect_i(v4i_orx(v4i_zero()), 0, 0, 0, 0, "orx zero");
    cr_expect_eq(v4i_hsum(v4i_set(1, 20, 300, 4000)), 4321);
    cr_expect_eq(v4i_hsum(v4i_set(INT32_MAX, 1, 0, 0)), INT32_MIN);
    v4f a = v4f_set(0, 1, 2, 3);
    for (int k = 0; k < 4; k++) {
        cr_expect_eq(fbits(v4f_extract(a, k)), fbits((float)k));
        cr_expect_eq(v4i_extract(v4i_set(7, 8, 9, 10), k), 7 + k);
        expect_fbits(v4f_insert(a, k, 9), fbits(k == 0 ? 9.0f : 0.0f), fbits(k == 1 ? 9.0f : 1.0f),
                     fbits(k == 2 ? 9.0f : 2.0f), fbits(k == 3 ? 9.0f : 3.0f), "insert");
        expect_i(v4i_insert(v4i_zero(), k, -5), k == 0 ? -5 : 0, k == 1 ? -5 : 0, k == 2 ? -5 : 0,
                 k == 3 ? -5 : 0, "v4i_insert");
    }
}

/* hmin/hmax and argmin/argmax, including their NaN and zero cases. */
Test(simd, horizontal_min_and_argmin)
{
    v4f a = v4f_set(3, 1, 2, 1);
    cr_expect_eq(fbits(v4f_hmin(a)), fbits(1));
    cr_expect_eq(v4f_argmin(a), 1);
    cr_expect_eq(fbits(v4f_hmax(a)), fbits(3));
    cr_expect_eq(v4f_argmax(a), 0);
    cr_expect_eq(v4f_argmin(v4f_set(5, 4, 3, -2)), 3);
    cr_expect_eq(v4f_argmax(v4f_set(5, 4, 3, 6)), 3);
    cr_expect_eq(v4f_argmin(v4f_splat(F_INF)), 0);
    /* min(min(NaN, 2), min(1, 3)) = min(2, 1) = 1 */
    v4f n0 = v4f_set(F_NAN, 1, 2, 3);
    cr_expect_eq(fbits(v4f_hmin(n0)), fbits(1));
    cr_expect_eq(v4f_argmin(n0), 1);
    /* min(min(1, 3), min(2, NaN)) = min(1, NaN) = NaN: argmin is the NaN lane */
    v4f n3 = v4f_set(1, 2, 3, F_NAN);
    cr_expect(v4b_all(v4f_isnan(v4f_splat(v4f_hmin(n3)))));
    cr_expect_eq(v4f_argmin(n3), 3);
    cr_expect_eq(v4f_argmin(v4f_splat(F_NAN)), 0);
    /* min(min(+0, 5), min(-0, 5)) = min(+0, -0) = -0, which equals lane 0 */
    v4f z = v4f_set(0.0f, -0.0f, 5, 5);
    cr_expect_eq(fbits(v4f_hmin(z)), 0x80000000u);
    cr_expect_eq(v4f_argmin(z), 0);
}

/* Aligned and unaligned loads and stores keep the lane order. */
Test(simd, memory)
{
    _Alignas(16) float buf[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    _Alignas(16) int32_t ibuf[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    expect_fbits(v4f_load(buf), fbits(1), fbits(2), fbits(3), fbits(4), "load");
    expect_fbits(v4f_loadu(buf + 1), fbits(2), fbits(3), fbits(4), fbits(5), "loadu");
    expect_i(v4i_load(ibuf + 4), 5, 6, 7, 8, "v4i_load");
    expect_i(v4i_loadu(ibuf + 3), 4, 5, 6, 7, "v4i_loadu");
    v4f_storeu(buf + 3, v4f_set(-1, -2, -3, -4));
    v4f_store(buf + 4, v4f_loadu(buf + 3));
    cr_expect_eq(fbits(buf[7]), fbits(-4.0f));
    cr_expect_eq(fbits(buf[2]), fbits(3.0f));
    v4i_storeu(ibuf + 1, v4i_set(-1, -2, -3, -4));
    v4i_store(ibuf + 4, v4i_splat(9));
    cr_expect(ibuf[0] == 1 && ibuf[1] == -1 && ibuf[3] == -3 && ibuf[4] == 9 && ibuf[7] == 9);
    expect_fbits(v4f_zero(), 0, 0, 0, 0, "zero");
    expect_i(v4i_zero(), 0, 0, 0, 0, "v4i_zero");
}
