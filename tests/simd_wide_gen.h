/* The generators of the wide SIMD tests' array forms, for any width: an
 * ops header (tests/simd8_ops.h, tests/simd16_ops.h) defines its lists, the
 * loads and stores SW_LDF, SW_LDI, SW_LDM, SW_STF, SW_STI, SW_STM of its
 * width, and includes this; SWD_<sig>(op, exact) then defines
 * SW_PFX##op(inputs..., out) over arrays (define SW_PFX first). */
#ifndef CELLRT_TESTS_SIMD_WIDE_GEN_H
#define CELLRT_TESTS_SIMD_WIDE_GEN_H

#include <stdint.h>

/* PFX (a macro naming the prefix) expanded, then pasted to op. */
#define SW_CAT_(a, b) a##b
#define SW_CAT(a, b) SW_CAT_(a, b)
#define SW_GEN_1(PFX, op, TA, LA, TO, SO)                                                  \
    void SW_CAT(PFX, op)(const TA *a, TO *out);                                           \
    void SW_CAT(PFX, op)(const TA *a, TO *out) { SO(out, op(LA(a))); }
#define SW_GEN_2(PFX, op, TA, LA, TB, LB, TO, SO)                                          \
    void SW_CAT(PFX, op)(const TA *a, const TB *b, TO *out);                              \
    void SW_CAT(PFX, op)(const TA *a, const TB *b, TO *out) { SO(out, op(LA(a), LB(b))); }
#define SW_GEN_3(PFX, op, TA, LA, TB, LB, TC, LC, TO, SO)                                  \
    void SW_CAT(PFX, op)(const TA *a, const TB *b, const TC *c, TO *out);                 \
    void SW_CAT(PFX, op)(const TA *a, const TB *b, const TC *c, TO *out)                  \
    {                                                                                      \
        SO(out, op(LA(a), LB(b), LC(c)));                                                  \
    }

/* The generators for prefix PFX . */
#define SWD_F_F(op, e) SW_GEN_1(SW_PFX, op, float, SW_LDF, float, SW_STF)
#define SWD_FF_F(op, e) SW_GEN_2(SW_PFX, op, float, SW_LDF, float, SW_LDF, float, SW_STF)
#define SWD_FFF_F(op, e) SW_GEN_3(SW_PFX, op, float, SW_LDF, float, SW_LDF, float, SW_LDF, float, SW_STF)
#define SWD_FF_M(op, e) SW_GEN_2(SW_PFX, op, float, SW_LDF, float, SW_LDF, int32_t, SW_STM)
#define SWD_F_M(op, e) SW_GEN_1(SW_PFX, op, float, SW_LDF, int32_t, SW_STM)
#define SWD_F_I(op, e) SW_GEN_1(SW_PFX, op, float, SW_LDF, int32_t, SW_STI)
#define SWD_I_F(op, e) SW_GEN_1(SW_PFX, op, int32_t, SW_LDI, float, SW_STF)
#define SWD_I_I(op, e) SW_GEN_1(SW_PFX, op, int32_t, SW_LDI, int32_t, SW_STI)
#define SWD_II_I(op, e) SW_GEN_2(SW_PFX, op, int32_t, SW_LDI, int32_t, SW_LDI, int32_t, SW_STI)
#define SWD_II_M(op, e) SW_GEN_2(SW_PFX, op, int32_t, SW_LDI, int32_t, SW_LDI, int32_t, SW_STM)
#define SWD_MFF_F(op, e) SW_GEN_3(SW_PFX, op, int32_t, SW_LDM, float, SW_LDF, float, SW_LDF, float, SW_STF)
#define SWD_MII_I(op, e) SW_GEN_3(SW_PFX, op, int32_t, SW_LDM, int32_t, SW_LDI, int32_t, SW_LDI, int32_t, SW_STI)
#define SWD_M_M(op, e) SW_GEN_1(SW_PFX, op, int32_t, SW_LDM, int32_t, SW_STM)
#define SWD_MM_M(op, e) SW_GEN_2(SW_PFX, op, int32_t, SW_LDM, int32_t, SW_LDM, int32_t, SW_STM)
#define SWD_MMM_M(op, e) SW_GEN_3(SW_PFX, op, int32_t, SW_LDM, int32_t, SW_LDM, int32_t, SW_LDM, int32_t, SW_STM)
#define SWD_M_I(op, e) SW_GEN_1(SW_PFX, op, int32_t, SW_LDM, int32_t, SW_STI)
#define SWD_M_F(op, e) SW_GEN_1(SW_PFX, op, int32_t, SW_LDM, float, SW_STF)
#define SWD_I_M(op, e) SW_GEN_1(SW_PFX, op, int32_t, SW_LDI, int32_t, SW_STM)

#endif
