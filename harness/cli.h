/* rtbench's command line: one option table for every command, so names,
 * parsing, range checks and --help text live in one place (the contract is
 * docs/cli-contract.md). Bad values are ERR_USAGE errors naming the option
 * and the value; the caller exits with status 2. */
#ifndef CELLRT_CLI_H
#define CELLRT_CLI_H

#include <stdbool.h>
#include <stdio.h>

#include "cell/err.h"
#include "scenes/scene.h"
#include "tracers/frame.h"
#include "tracers/tracer.h"

/* The commands, as bits so an option can name the commands it belongs to. */
enum cli_command {
    CMD_RENDER = 1u << 0,
    CMD_VERIFY = 1u << 1,
    CMD_BENCH = 1u << 2,
    CMD_FIGURES = 1u << 3,
    CMD_TILES = 1u << 4,
    CMD_TABLE1 = 1u << 5,
    CMD_SCENES = 1u << 6,
    CMD_COMPARE = 1u << 7,
    CMD_BASELINE = 1u << 8,
    CMD_TRACK = 1u << 9,
    CMD_TREND = 1u << 10,
    CMD_HARDCASES = 1u << 11,
};

/* The most arguments that are not options a command takes (compare: 2,
 * track: its result files). */
#define CLI_MAX_ARGS 64
/* Most sizes --scaling-sizes takes. */
#define CLI_MAX_SCALING_SIZES 8

/* How figures times the two configurations of an ablation claim: back to
 * back (the default), or at once, one per core (ours). */
enum pairs_mode { PAIRS_DEFAULT, PAIRS_AT_ONCE, PAIRS_BACK_TO_BACK };

/* Everything the command line can set. */
struct cli {
    enum cli_command command;
    const char *command_name;
    const char *scene;        /* --scene; default "spherebox" */
    const char *tracer;       /* --tracer; default "grid" */
    struct render_opts render; /* --width --height --depth --workers --tile --dma --offset ... */
    struct tracer_desc desc;  /* --no-microcache --grid-lambda ... */
    struct scene_load_desc load; /* --import-timeout --import-memory --allow-outside-textures */
    unsigned spes;            /* --spes: SPEs of the modelled Cell (default 6, a PS3) */
    const char *out;          /* --out: image file, or results folder for figures */
    const char *vs;           /* --vs: bench opponent (default "embree") */
    const char *only;         /* --only: figures to run */
    const char *tiles;        /* --tiles: tile shapes rtbench tiles sweeps (default the paper's) */
    uint32_t scaling_sizes[CLI_MAX_SCALING_SIZES]; /* --scaling-sizes, increasing */
    unsigned nscaling_sizes;  /* 0: the figure's default */
    unsigned simd_scenes;     /* --simd-scenes: bit i for figures_scenes[i]; 0: all */
    const char *worst;        /* --worst: where verify writes its worst rays */
    unsigned repeats;         /* --repeats (bench, figures) */
    unsigned warmup;          /* --warmup */
    unsigned max_rounds;      /* --max-rounds (figures) */
    enum pairs_mode pairs;    /* --pairs (figures) */
    float tolerance_pct;      /* --tolerance (compare; 0: the default 5) */
    float counter_tolerance_pct; /* --counter-tolerance (compare; 0: exact) */
    bool gate_timing;         /* --gate-timing (compare) */
    float min_agreement;      /* --min-agreement (verify; 0: none) */
    const char *history;      /* --history (track, trend) */
    const char *cpu_like;     /* --cpu-like (trend) */
    const char *args[CLI_MAX_ARGS]; /* compare's BASE and NEW, track's results */
    unsigned nargs;
    bool json;                /* --json */
    bool quick;               /* --quick */
    bool help;                /* --help, -h */
    bool version;             /* rtbench --version */
};

/* Parses argv (argv[1] is the command). */
enum err_status cli_parse(int argc, char **argv, struct cli *c, struct err *e);

/* Prints the usage of command (0: the overview) to f. */
void cli_usage(enum cli_command command, FILE *f);

#endif
