/* The body of the wide SIMD layers' cross-checks (tests/test_simd8.c,
 * tests/test_simd16.c): the inputs, one checker per operation of the ops
 * header's lists, and sw_check_all(), which runs them all. Before including
 * it, define SW_N (the lanes), SW_ALL (the lists, e.g. SIMD8_ALL), and
 * SW_REF_PFX and SW_SUT_PFX (the prefixes of the twin's and the build's
 * array forms). Not a header of its own (hence .inc). */
#include <criterion/criterion.h>
#include <criterion/logging.h>

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "tests/rng.h"

#define NVEC 4000

static float fin[3][NVEC][SW_N];
static int32_t iin[3][NVEC][SW_N], min_[3][NVEC][SW_N];

static float special(struct rng *r)
{
    static const float s[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.5f, -2.5f,
                              8388608.0f, -8388608.0f, 8388607.5f, 2147483648.0f,
                              -2147483648.0f, 2147483520.0f, -2147483904.0f, FLT_MAX, -FLT_MAX,
                              FLT_MIN, -FLT_MIN, 1e-40f, -1e-40f, 1e-45f, INFINITY, -INFINITY,
                              NAN, -NAN, 3.0f, 7.25f, 1e-3f, 1e30f};
    uint32_t k = rng_below(r, 3);
    if (k == 0)
        return s[rng_below(r, sizeof s / sizeof s[0])];
    if (k == 1)
        return rng_uniform(r, -100.0f, 100.0f);
    uint32_t bits = (uint32_t)rng_next(r); /* any float, NaNs with payloads too */
    float x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static int32_t ispecial(struct rng *r)
{
    static const int32_t s[] = {0, 1, -1, 2, 7, 31, 32, 33, 63, 255, INT32_MIN, INT32_MAX,
                                INT32_MIN + 1, INT32_MAX - 1, 0x55555555, -0x55555556};
    return rng_below(r, 2) ? s[rng_below(r, sizeof s / sizeof s[0])] : (int32_t)rng_next(r);
}

static void make_inputs(void)
{
    struct rng r = {8080};
    for (int o = 0; o < 3; o++)
        for (int v = 0; v < NVEC; v++)
            for (int k = 0; k < SW_N; k++) {
                fin[o][v][k] = special(&r);
                iin[o][v][k] = ispecial(&r);
                min_[o][v][k] = rng_below(&r, 2) ? -1 : 0;
            }
    /* Some vectors alike across operands: equal lanes and equal vectors. */
    for (int v = 0; v < NVEC; v += 7)
        memcpy(fin[1][v], fin[0][v], sizeof fin[0][v]);
}

static bool same_f(float a, float b, int exact)
{
    uint32_t x, y;
    memcpy(&x, &a, sizeof x);
    memcpy(&y, &b, sizeof y);
    return x == y || (!exact && a != a && b != b);
}

/* One operation over every input: the outputs of both implementations,
 * compared lane by lane; returns the mismatches (the first few logged). */
#define CHECK_LOOP(name, ocount_t, call_ref, call_sut, cmp)                               \
    unsigned bad = 0;                                                                      \
    for (int v = 0; v < NVEC; v++) {                                                       \
        ocount_t want[SW_N], got[SW_N];                                                          \
        call_ref;                                                                          \
        call_sut;                                                                          \
        for (int k = 0; k < SW_N; k++)                                                        \
            if (!(cmp)) {                                                                  \
                if (bad++ < 5)                                                             \
                    cr_log_error("%s: vector %d lane %d differs", name, v, k);             \
            }                                                                              \
    }                                                                                      \
    return bad;

/* A checker per signature and operation; the table lists them all. */
#define IN_F(o) fin[o][v]
#define IN_I(o) iin[o][v]
#define IN_M(o) min_[o][v]
#define CMP_F(e) same_f(want[k], got[k], e)
#define CMP_I(e) (want[k] == got[k])
#define TY_F float
#define TY_I int32_t
#define TY_M int32_t
/* The twin's and the build's array form of op. */
#define REF_(op) SW_CAT(SW_REF_PFX, op)
#define SUT_(op) SW_CAT(SW_SUT_PFX, op)
#define CHK1(op, e, A, OT, CMP)                                                            \
    void REF_(op)(const TY_##A *, OT *);                                                   \
    static unsigned chk_##op(void)                                                         \
    {                                                                                      \
        CHECK_LOOP(#op, OT, REF_(op)(IN_##A(0), want), SUT_(op)(IN_##A(0), got), CMP(e))   \
    }
#define CHK2(op, e, A, B, OT, CMP)                                                         \
    void REF_(op)(const TY_##A *, const TY_##B *, OT *);                                   \
    static unsigned chk_##op(void)                                                         \
    {                                                                                      \
        CHECK_LOOP(#op, OT, REF_(op)(IN_##A(0), IN_##B(1), want),                          \
                   SUT_(op)(IN_##A(0), IN_##B(1), got), CMP(e))                            \
    }
#define CHK3(op, e, A, B, C, OT, CMP)                                                      \
    void REF_(op)(const TY_##A *, const TY_##B *, const TY_##C *, OT *);                   \
    static unsigned chk_##op(void)                                                         \
    {                                                                                      \
        CHECK_LOOP(#op, OT, REF_(op)(IN_##A(0), IN_##B(1), IN_##C(2), want),               \
                   SUT_(op)(IN_##A(0), IN_##B(1), IN_##C(2), got), CMP(e))                 \
    }

#define C__F_F(op, e) CHK1(op, e, F, float, CMP_F)
#define C__FF_F(op, e) CHK2(op, e, F, F, float, CMP_F)
#define C__FFF_F(op, e) CHK3(op, e, F, F, F, float, CMP_F)
#define C__FF_M(op, e) CHK2(op, e, F, F, int32_t, CMP_I)
#define C__F_M(op, e) CHK1(op, e, F, int32_t, CMP_I)
#define C__F_I(op, e) CHK1(op, e, F, int32_t, CMP_I)
#define C__I_F(op, e) CHK1(op, e, I, float, CMP_F)
#define C__I_I(op, e) CHK1(op, e, I, int32_t, CMP_I)
#define C__II_I(op, e) CHK2(op, e, I, I, int32_t, CMP_I)
#define C__II_M(op, e) CHK2(op, e, I, I, int32_t, CMP_I)
#define C__MFF_F(op, e) CHK3(op, e, M, F, F, float, CMP_F)
#define C__MII_I(op, e) CHK3(op, e, M, I, I, int32_t, CMP_I)
#define C__M_M(op, e) CHK1(op, e, M, int32_t, CMP_I)
#define C__MM_M(op, e) CHK2(op, e, M, M, int32_t, CMP_I)
#define C__MMM_M(op, e) CHK3(op, e, M, M, M, int32_t, CMP_I)
#define C__M_I(op, e) CHK1(op, e, M, int32_t, CMP_I)
#define C__M_F(op, e) CHK1(op, e, M, float, CMP_F)
#define C__I_M(op, e) CHK1(op, e, I, int32_t, CMP_I)
SW_ALL(C_)

static const struct {
    const char *name;
    unsigned (*check)(void);
} sw_checks[] = {
#define E_(op, e) {#op, chk_##op},
#define E__F_F E_
#define E__FF_F E_
#define E__FFF_F E_
#define E__FF_M E_
#define E__F_M E_
#define E__F_I E_
#define E__I_F E_
#define E__I_I E_
#define E__II_I E_
#define E__II_M E_
#define E__MFF_F E_
#define E__MII_I E_
#define E__M_M E_
#define E__MM_M E_
#define E__MMM_M E_
#define E__M_I E_
#define E__M_F E_
#define E__I_M E_
    SW_ALL(E_)
};

/* Runs every check; returns the operations that differ (each logged). */
static unsigned sw_check_all(void)
{
    make_inputs();
    unsigned failed = 0;
    for (size_t i = 0; i < sizeof sw_checks / sizeof sw_checks[0]; i++) {
        unsigned bad = sw_checks[i].check();
        if (bad)
            cr_log_error("%s: %u lanes differ from the scalar twin", sw_checks[i].name, bad);
        failed += bad != 0;
    }
    return failed;
}

/* The number of operations checked. */
#define SW_NCHECKS (sizeof sw_checks / sizeof sw_checks[0])
