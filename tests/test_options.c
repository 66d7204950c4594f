/* rtbench's options (harness/options.h): one list parses the command line,
 * writes --help and records every option that can change a number in each
 * result, with the defaults filled in; two runs that differ in one option
 * never write options that cannot be told apart. */
#include <criterion/criterion.h>

#include <cjson/cJSON.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/options.h"
#include "tests/rtbench_run.h"

static cJSON *options_of(int argc, char **argv)
{
    struct cli c;
    struct err e = {0};
    cr_assert_eq(cli_parse(argc, argv, &c, &e), ERR_OK, "%s", e.msg);
    return options_json(&c);
}

/* Every switch and number a result depends on is there, by its name. */
Test(options, every_recorded_option_is_in_the_json_with_its_default)
{
    char *argv[] = {"rtbench", "render"};
    cJSON *j = options_of(2, argv);
    static const char *const keys[] = {
        "width", "height", "depth", "workers", "tile", "dma", "spes", "offset", "offset_eps",
        "min_weight", "disable", "no_microcache", "no_unroll", "no_direct_secondary",
        "no_cell_boxes", "no_walk_on", "block_skip", "watertight", "grid_lambda",
        "grid_max_cells", "hgrid_threshold", "bih_leaf", "embree_max_isa"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        cr_assert_not_null(cJSON_GetObjectItem(j, keys[i]), "no '%s'", keys[i]);
    /* Defaults, not zeros. */
    cr_assert_eq(cJSON_GetObjectItem(j, "width")->valuedouble, 1280);
    cr_assert_eq(cJSON_GetObjectItem(j, "grid_lambda")->valuedouble, 4);
    cr_assert_eq(cJSON_GetObjectItem(j, "grid_max_cells")->valuedouble, 800000);
    cr_assert_eq(cJSON_GetObjectItem(j, "min_weight")->valuedouble, 1.0 / 512.0);
    cr_assert_eq(cJSON_GetObjectItem(j, "offset_eps")->valuedouble, 1e-5);
    cr_assert_str_eq(cJSON_GetObjectItem(j, "tile")->valuestring, "32x32");
    cr_assert(cJSON_IsFalse(cJSON_GetObjectItem(j, "no_microcache")));
    cr_assert_gt(cJSON_GetObjectItem(j, "workers")->valuedouble, 0, "the machine's cores");
    cJSON_Delete(j);
}

/* Each option changes its own key and no other (the offset method also
 * changes the default epsilon that goes with it). */
Test(options, one_option_changes_one_key)
{
    char *plain[] = {"rtbench", "render"};
    cJSON *base = options_of(2, plain);
    static const struct {
        const char *arg, *value, *key, *also;
    } cases[] = {
        {"--no-microcache", NULL, "no_microcache", NULL}, {"--no-unroll", NULL, "no_unroll", NULL},
        {"--block-skip", NULL, "block_skip", NULL},       {"--watertight", NULL, "watertight", NULL},
        {"--min-weight", "0", "min_weight", NULL},        {"--offset", "fixed", "offset", "offset_eps"},
        {"--grid-lambda", "6.5", "grid_lambda", NULL},    {"--tile", "8x8", "tile", NULL},
        {"--dma", "checking", "dma", NULL},               {"--disable", "shadows", "disable", NULL},
        {"--bih-leaf", "4", "bih_leaf", NULL},            {"--spes", "3", "spes", NULL},
        {"--embree-max-isa", "sse4.2", "embree_max_isa", NULL},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *argv[] = {"rtbench", "render", (char *)cases[i].arg, (char *)cases[i].value};
        cJSON *j = options_of(cases[i].value ? 4 : 3, argv);
        for (cJSON *k = base->child; k; k = k->next) {
            cJSON *v = cJSON_GetObjectItem(j, k->string);
            cr_assert_not_null(v);
            const bool same = cJSON_Compare(k, v, 1);
            if (strcmp(k->string, cases[i].key) == 0 ||
                (cases[i].also && strcmp(k->string, cases[i].also) == 0))
                cr_assert(!same, "%s did not change '%s'", cases[i].arg, k->string);
            else
                cr_assert(same, "%s changed '%s' too", cases[i].arg, k->string);
        }
        cJSON_Delete(j);
    }
    cJSON_Delete(base);
}

Test(options, a_tracer_flag_is_found_inside_a_tracer_desc)
{
    struct tracer_desc d = {0};
    bool *f = options_desc_flag(&d, OPT_NO_MICROCACHE);
    cr_assert_not_null(f);
    *f = true;
    cr_assert(d.no_microcache);
    cr_assert_null(options_desc_flag(&d, OPT_WIDTH), "not a tracer flag");
    cr_assert_null(options_desc_flag(&d, OPT_JSON), "a flag, but not a tracer's");
}

Test(options, out_of_range_values_are_refused_by_name)
{
    static const char *const bad[][2] = {{"--grid-lambda", "0"},     {"--grid-lambda", "1e9"},
                                         {"--bih-leaf", "0"},        {"--min-weight", "2"},
                                         {"--offset-eps", "-1"},     {"--import-memory", "1"},
                                         {"--import-timeout", "nan"}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char *argv[] = {"rtbench", "render", (char *)bad[i][0], (char *)bad[i][1]};
        struct cli c;
        struct err e = {0};
        cr_assert_eq(cli_parse(4, argv, &c, &e), ERR_USAGE, "%s %s", bad[i][0], bad[i][1]);
        cr_assert(strstr(e.msg, bad[i][0]), "'%s' does not name %s", e.msg, bad[i][0]);
    }
}

/* The command line's JSON says which options made it, and its schema. */
Test(options, render_json_names_its_options_and_schema, .timeout = 60)
{
    static char out[1 << 20], err[1 << 14];
    int rc = rtbench_run("render --scene spherebox:tris=5000 --width 32 --height 32 "
                         "--no-microcache --min-weight 0 --json",
                         out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "%s", err);
    cJSON *j = cJSON_Parse(out);
    cr_assert_not_null(j);
    cr_assert_eq(cJSON_GetObjectItem(j, "schema_version")->valuedouble, 2);
    cJSON *o = cJSON_GetObjectItem(j, "options");
    cr_assert(cJSON_IsTrue(cJSON_GetObjectItem(o, "no_microcache")));
    cr_assert_eq(cJSON_GetObjectItem(o, "min_weight")->valuedouble, 0.0);
    cr_assert(cJSON_IsString(cJSON_GetObjectItem(j, "embree_isa")));
    cr_assert(cJSON_IsString(
        cJSON_GetObjectItem(cJSON_GetObjectItem(j, "provenance"), "embree_version")));
    cJSON_Delete(j);
}
