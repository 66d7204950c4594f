/* rtbench's command line: see cli.h. Options are "--name value" or
 * "--name=value"; harness/options.h lists them, with the commands that
 * take each. */
#include "harness/cli.h"

#include <string.h>

#include "cell/spe.h"
#include "harness/options.h"
#include "harness/registry.h"

static const struct {
    const char *name;
    enum cli_command cmd;
    const char *help;
} commands[] = {
    {"render", CMD_RENDER, "one image with one tracer: build, render, time-to-image, rays"},
    {"verify", CMD_VERIFY, "every ray of a render re-traced by Embree: agreement"},
    {"bench", CMD_BENCH, "a tracer and Embree on the same work in one run, as ratios"},
    {"figures", CMD_FIGURES, "regenerate the paper's figures and tables into results/"},
    {"tiles", CMD_TILES, "render time over tile sizes and shapes (Fig. 3)"},
    {"table1", CMD_TABLE1, "the paper's Table 1: modelled and measured load costs"},
    {"scenes", CMD_SCENES, "list the built-in scenes"},
    {"compare", CMD_COMPARE,
     "BASE NEW: result files or folders against each other; exit 1 on a regression"},
    {"baseline", CMD_BASELINE, "the fixed suite CI compares against (--out DIR)"},
    {"track", CMD_TRACK, "RESULT...: add results to a per-commit history (--history FILE)"},
    {"trend", CMD_TREND, "plot a history over its commits (--history FILE --out DIR)"},
    {"hardcases", CMD_HARDCASES, "numerically hard cases through every tracer: failures, ns/ray"},
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

enum err_status cli_parse(int argc, char **argv, struct cli *c, struct err *e)
{
    memset(c, 0, sizeof *c);
    c->scene = "spherebox";
    c->tracer = "grid";
    c->vs = "embree";
    c->spes = 6;
    if (argc < 2)
        return err_set(e, ERR_USAGE, "no command given (try rtbench --help)");
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        c->help = true;
        return ERR_OK;
    }
    if (strcmp(cmd, "--version") == 0) {
        c->version = true;
        return ERR_OK;
    }
    for (size_t i = 0; i < NCOMMANDS; i++)
        if (strcmp(cmd, commands[i].name) == 0) {
            c->command = commands[i].cmd;
            c->command_name = commands[i].name;
        }
    /* One untimed run before the timed ones, but a render is one render
     * unless asked. */
    c->warmup = c->command == CMD_RENDER ? 0 : 1;
    if (!c->command)
        return err_set(e, ERR_USAGE,
                       "unknown command '%s' (render, verify, bench, figures, tiles, table1, "
                       "scenes, compare, baseline, track, trend, hardcases)",
                       cmd);
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-h") == 0) {
            c->help = true;
            continue;
        }
        if (strncmp(a, "--", 2) != 0) {
            unsigned most = c->command == CMD_COMPARE ? 2 : c->command == CMD_TRACK ? CLI_MAX_ARGS : 0;
            if (c->nargs < most) {
                c->args[c->nargs++] = a;
                continue;
            }
            return err_set(e, ERR_USAGE, "%s: unexpected argument '%s'", cmd, a);
        }
        const char *name = a + 2, *eq = strchr(name, '=');
        size_t len = eq ? (size_t)(eq - name) : strlen(name);
        const enum opt_id o = options_find(name, len, c->command);
        if (o == OPT_COUNT)
            return err_set(e, ERR_USAGE, "%s: unknown option '--%.*s' (try rtbench %s --help)",
                           cmd, (int)len, name, cmd);
        const char *v = NULL;
        if (options_takes_value(o)) {
            if (eq)
                v = eq + 1;
            else if (i + 1 < argc)
                v = argv[++i];
            else
                return err_set(e, ERR_USAGE, "--%s needs a value", options_name(o));
        } else if (eq) {
            return err_set(e, ERR_USAGE, "--%s takes no value", options_name(o));
        }
        if (options_apply(c, o, v, e) != ERR_OK)
            return e->status;
    }
    /* The builds default to as many threads as the render has workers:
     * the cores the run was given (1 is the paper's PPU, asked for with
     * --build-threads 1). Every result then records the number used. */
    if (!c->desc.build_threads) {
        unsigned w = c->render.spe.workers ? c->render.spe.workers : spe_default_workers();
        c->desc.build_threads = w < BUILD_MAX_THREADS ? w : BUILD_MAX_THREADS;
    }
    return ERR_OK;
}

void cli_usage(enum cli_command command, FILE *f)
{
    if (!command) {
        char names[128];
        registry_names(names, sizeof names);
        fprintf(f, "usage: rtbench COMMAND [options]\n\ncommands:\n");
        for (size_t i = 0; i < NCOMMANDS; i++)
            fprintf(f, "  %-8s %s\n", commands[i].name, commands[i].help);
        fprintf(f, "\ntracers: %s\nrtbench COMMAND --help lists the command's options.\n", names);
        fprintf(f, "Exit status: 0 success, 2 bad usage or bad input, 1 other failures.\n");
        return;
    }
    for (size_t i = 0; i < NCOMMANDS; i++)
        if (commands[i].cmd == command)
            fprintf(f, "usage: rtbench %s [options]\n%s\n\noptions:\n", commands[i].name,
                    commands[i].help);
    options_usage(command, f);
}
