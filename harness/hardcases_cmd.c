/* rtbench hardcases: runs the hard cases (harness/hardcases.h) and prints
 * one line a point and configuration, or with --json one object with the
 * run's options, provenance and every row. The figures part of the same
 * name (harness/figures_hardcases.c) judges and reports them. */
#include <stdio.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/hardcases.h"
#include "harness/run.h"

/* One line a row: the counts and rates of its family, and its time. */
static void print_row(const struct hardcases_row *x, FILE *f)
{
    fprintf(f, "%-10s %-44s %-8s %-15s %9llu %-8s %-11s %8.2e", x->family, x->point, x->tracer,
            x->method, (unsigned long long)x->rays, x->representable ? "" : "(unrep.)",
            x->failure, x->rate);
    if (*x->failure2)
        fprintf(f, "  %-11s %8.2e", x->failure2, x->rate2);
    else
        fprintf(f, "  %-11s %8s", "", "");
    fprintf(f, " %8.1f", x->ns_per_ray);
    if (x->control_ns_per_ray == x->control_ns_per_ray)
        fprintf(f, "  worst chunk %.1f, ordinary rays %.1f", x->worst_chunk_ns_per_ray,
                x->control_ns_per_ray);
    fputc('\n', f);
}

enum err_status cmd_hardcases(const struct cli *c, struct err *e)
{
    struct hardcases_opts o = {.quick = c->quick, .workers = c->render.spe.workers,
                               .progress = !c->json};
    struct hardcases_result r;
    enum err_status st = hardcases_run(&o, &r, e);
    if (st != ERR_OK)
        return st;
    if (c->json) {
        cJSON *j = cJSON_CreateObject();
        struct table t = hardcases_table(&r);
        cJSON *rows = j ? table_json(&t) : NULL;
        if (!rows) {
            cJSON_Delete(j);
            hardcases_result_free(&r);
            return err_set(e, ERR_NOMEM, "out of memory");
        }
        cJSON_AddStringToObject(j, "command", "hardcases");
        cJSON_AddNumberToObject(j, "workers", r.workers);
        cJSON_AddNumberToObject(j, "rays_a_point", (double)r.rays_a_point);
        cJSON_AddNumberToObject(j, "wall_s", r.wall_s);
        cJSON_AddStringToObject(j, "ns_per_ray",
                                "each trace's wall time over its rays, on the run's workers, "
                                "build excluded; measured once, not repeated");
        cJSON_AddItemToObject(j, "rows", rows);
        run_stamp_json(j, c);
        run_print_json(j, stdout);
        cJSON_Delete(j);
    } else {
        printf("%-10s %-44s %-8s %-15s %9s %-8s %-20s  %-20s %8s\n", "family", "point",
               "tracer", "method", "rays", "", "failure rate", "second failure rate",
               "ns/ray");
        for (unsigned i = 0; i < r.n; i++)
            print_row(&r.rows[i], stdout);
        printf("%u rows in %.1f s on %u worker%s (rates leave out the rays the reference "
               "cannot decide; ns/ray measured once)\n",
               r.n, r.wall_s, r.workers, r.workers == 1 ? "" : "s");
    }
    hardcases_result_free(&r);
    return ERR_OK;
}
