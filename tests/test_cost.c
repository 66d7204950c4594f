/* Tests of the Cell cost model (cell/cost.h): the paper's constants, cycles
 * for a hand-computed count vector, no double counting of software-cache
 * misses, and the modelled schedule of tiles over SPEs. */
#include <criterion/criterion.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cell/cost.h"
#include "cell/spe.h"
#include "cell/swcache.h"

static double item(const char *name)
{
    for (unsigned i = 0; i < cost_item_count(); i++)
        if (strcmp(cost_item_name(i), name) == 0)
            return cost_item_value(cost_paper(), i);
    cr_assert_fail("no cost item %s", name);
    return 0.0;
}

Test(cost, the_paper_constants)
{
    const struct cost_model *m = cost_paper();
    cr_assert_eq(m->clock_hz, 3.2e9);
    cr_assert_eq(m->swc_access, 315.0);
    cr_assert_eq(m->dma_exposed, 986.0);
    cr_assert_eq(m->dma_overlapped, 609.0);
    cr_assert_eq(m->atomic_exposed, 470.0);
    cr_assert_eq(m->atomic_overlapped, 269.0);
    cr_assert_eq(m->cell_step, 21.0);
    cr_assert_eq(item("swc_access"), 315.0, "the table and the struct agree");
    cr_assert_eq(item("atomic_overlapped"), 269.0);
    cr_assert_eq(item("dma_byte"), 0.125);
}

Test(cost, every_item_has_a_source_and_estimates_say_so)
{
    unsigned n = cost_item_count();
    cr_assert_eq(n, 15u);
    for (unsigned i = 0; i < n; i++) {
        const char *src = cost_item_source(i);
        cr_assert_not_null(cost_item_name(i));
        cr_assert_not_null(cost_item_text(i));
        cr_assert_not_null(src, "item %s", cost_item_name(i));
        cr_assert(strstr(src, "paper") == src || strstr(src, "estimate") == src,
                  "%s: a source is the paper or an estimate: %s", cost_item_name(i), src);
        cr_assert_gt(cost_item_value(cost_paper(), i), 0.0);
    }
    cr_assert(strstr(cost_item_source(0), "Table 1") != NULL);
    cr_assert_null(cost_item_source(n));
    cr_assert_not_null(strstr(cost_clock_source(), "3.2 GHz"));
}

Test(cost, cycles_for_a_known_count_vector)
{
    struct spe_counters c = {0};
    c.swc_hits = 10;
    c.swc_misses = 2;
    c.dma_exposed = 7;       /* 2 of them the misses' line fills */
    c.dma_overlapped = 5;
    c.dma_bulk_bytes = 1000; /* 2 * 112 of them the line fills */
    c.atomic_exposed = 3;
    c.atomic_overlapped = 4;
    c.atomic_adds = 6;
    c.cells_stepped = 100;
    c.subcells_stepped = 50;
    c.block_jumps = 10;
    c.box_tests = 5;
    c.box_culls = 3; /* informational: the test is charged */
    c.packet_tests = 20;
    c.node_visits = 30;
    c.rays = 8;
    c.tri_tests = 999; /* informational: not charged */
    c.dma_gets = 77;   /* charged through exposed/overlapped, not per command */
    struct cost_breakdown b;
    double cycles = cost_cycles(cost_paper(), &c, &b);
    /* 315*12 + 986*2 + 986*(7-2) + 609*5 + 0.125*(1000-224) + 470*3 + 269*4
     * + 940*6 + 21*100 + 21*50 + 48*10 + 24*5 + 48*20 + 64*30 + 400*8 */
    cr_assert_eq(b.swc_access, 3780.0);
    cr_assert_eq(b.swc_miss, 1972.0);
    cr_assert_eq(b.dma_exposed, 4930.0);
    cr_assert_eq(b.dma_overlapped, 3045.0);
    cr_assert_eq(b.dma_byte, 97.0);
    cr_assert_eq(b.atomic_exposed, 1410.0);
    cr_assert_eq(b.atomic_overlapped, 1076.0);
    cr_assert_eq(b.atomic_add, 5640.0);
    cr_assert_eq(b.cell_step, 2100.0);
    cr_assert_eq(b.subcell_step, 1050.0);
    cr_assert_eq(b.block_jump, 480.0);
    cr_assert_eq(b.box_test, 120.0);
    cr_assert_eq(b.packet_test, 960.0);
    cr_assert_eq(b.node_visit, 1920.0);
    cr_assert_eq(b.ray_shade, 3200.0);
    cr_assert_eq(cycles, 31780.0);
    cr_assert_eq(b.total, cycles);
    cr_assert_eq(cost_cycles(cost_paper(), &c, NULL), cycles, "the same counts, the same cycles");
}

Test(cost, zero_counts_cost_nothing)
{
    struct spe_counters c = {0};
    c.ls_high_water = 200000; /* a level, not an event */
    c.dma_gets = 5;
    cr_assert_eq(cost_cycles(cost_paper(), &c, NULL), 0.0);
}

struct miss_arg {
    const uint8_t *mem;
    struct spe_counters ctr;
};

static void prog_misses(struct spe *spe, void *arg)
{
    struct miss_arg *a = arg;
    struct swc *c = swc_create(spe, "cache", NULL);
    for (unsigned i = 0; i < 50; i++)
        swc_read(c, ea_from_ptr(a->mem) + 128u * i, 8); /* 50 misses */
    for (unsigned i = 0; i < 50; i++)
        swc_read(c, ea_from_ptr(a->mem) + 128u * i + 64, 8); /* 50 hits */
    a->ctr = *spe_counters(spe);
}

Test(cost, software_cache_misses_are_not_counted_twice)
{
    struct miss_arg a = {.mem = aligned_alloc(128, 8192)};
    memset((void *)a.mem, 1, 8192);
    struct spe_desc d = {.workers = 1};
    struct err e = {0};
    cr_assert_eq(spe_run(&d, prog_misses, &a, NULL, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(a.ctr.swc_misses, 50u);
    cr_assert_eq(a.ctr.dma_exposed, 50u, "the line fills went through the DMA path");
    struct cost_breakdown b;
    double cycles = cost_cycles(cost_paper(), &a.ctr, &b);
    cr_assert_eq(b.dma_exposed, 0.0, "the fills are charged as swc_miss, not again as DMA");
    cr_assert_eq(b.dma_byte, 0.0);
    cr_assert_eq(b.swc_miss, 50 * 986.0);
    cr_assert_eq(cycles, 100 * 315.0 + 50 * 986.0);
    free((void *)a.mem);
}

Test(cost, milliseconds_spread_over_spes)
{
    cr_assert_eq(cost_ms(cost_paper(), 3.2e9, 1), 1000.0);
    cr_assert_eq(cost_ms(cost_paper(), 3.2e9, 4), 250.0);
    cr_assert_eq(cost_ms(cost_paper(), 3.2e9, 0), 1000.0, "0 SPEs count as 1");
}

Test(cost, schedule_of_a_hand_made_tile_list)
{
    const double M = 1e6;
    const double tiles[] = {5 * M, 3 * M, 8 * M, 2 * M, 2 * M, 6 * M};
    const struct cost_model *m = cost_paper();
    /* 2 SPEs, each taking the next tile when free (ties: SPE 0):
     *   t0 -> S0 [0,5)   t1 -> S1 [0,3)   t2 -> S1 [3,11)
     *   t3 -> S0 [5,7)   t4 -> S0 [7,9)   t5 -> S0 [9,15)   makespan 15 */
    cr_assert_float_eq(cost_schedule_ms(m, tiles, 6, 2), 15 * M / 3.2e9 * 1e3, 1e-12);
    /* 1 SPE: the sum; more SPEs than tiles: the longest tile. */
    cr_assert_float_eq(cost_schedule_ms(m, tiles, 6, 1), 26 * M / 3.2e9 * 1e3, 1e-12);
    cr_assert_float_eq(cost_schedule_ms(m, tiles, 6, 8), 8 * M / 3.2e9 * 1e3, 1e-12);
    /* 3 SPEs: S0 5, S1 3, S2 8; t3 -> S1 5; t4 -> S0 7 (tie with S1 at 5, S0 wins)
     * t5 -> S1 [5,11): makespan 11. */
    cr_assert_float_eq(cost_schedule_ms(m, tiles, 6, 3), 11 * M / 3.2e9 * 1e3, 1e-12);
    cr_assert_eq(cost_schedule_ms(m, tiles, 0, 4), 0.0);
    cr_assert_eq(cost_schedule_ms(m, tiles, 6, 0), cost_schedule_ms(m, tiles, 6, 1));
}

Test(cost, schedule_is_not_a_greedy_bin_packing)
{
    /* Taking tiles in index order matters: a long last tile lands on whichever
     * SPE is free first, even if sorting would have balanced better. */
    const double tiles[] = {1, 1, 1, 1, 10};
    double ms = cost_schedule_ms(cost_paper(), tiles, 5, 2);
    cr_assert_float_eq(ms, 12.0 / 3.2e9 * 1e3, 1e-15);
}
