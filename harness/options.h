/* Every rtbench option, once: its name, its argument, the commands that
 * take it, how it is read, where it lands in struct cli, its default, and
 * whether results record it. cli.c parses the command line and writes
 * --help from this list; options_json() writes every recorded option's
 * value (the default where none was given) into each result, so two runs
 * that differ in one option never write JSON that cannot be told apart; the
 * ablations name the switches they flip by it.
 *
 * X(id, name, arg, commands, kind, field, lo, hi, dflt, recorded, help)
 *   kind     FLAG sets a bool; UINT and FLOAT read a number in lo..hi; TEXT
 *            keeps the string; CUSTOM has its own reader (and JSON writer)
 *            in options.c
 *   field    a member of struct cli (a path: desc.grid_lambda)
 *   dflt     what 0 in a UINT or FLOAT field stands for in the JSON (0: 0)
 *   recorded 1 if results record it: every option that can change a number */
#ifndef CELLRT_OPTIONS_H
#define CELLRT_OPTIONS_H

#include <cjson/cJSON.h>
#include <stdbool.h>

#include "cell/err.h"
#include "harness/cli.h"
#include "tracers/build_threads.h"

#define CMD_TRACING (CMD_RENDER | CMD_VERIFY | CMD_BENCH | CMD_TILES)
/* The tracers' switches: also for the baseline suite, whose scenes, sizes and
 * workers are fixed. */
#define CMD_SWITCHES (CMD_TRACING | CMD_BASELINE)
#define CMD_ALL 0xfffu

#define OPTIONS_LIST(X)                                                                          \
    X(SCENE, "scene", "NAME|FILE", CMD_TRACING, TEXT, scene, 0, 0, 0, 0,                          \
      "spherebox (default), eye, forest (with :tris=N,shadows=0|1), or a mesh file")            \
    X(TRACER, "tracer", "NAME", CMD_TRACING, CUSTOM, tracer, 0, 0, 0, 0,                          \
      "the tracer (default grid):")                                                              \
    X(WIDTH, "width", "W", CMD_TRACING | CMD_FIGURES, UINT, render.width, 1, 16384,              \
      FRAME_DEFAULT_W, 1, "image width (default 1280)")                                          \
    X(HEIGHT, "height", "H", CMD_TRACING | CMD_FIGURES, UINT, render.height, 1, 16384,           \
      FRAME_DEFAULT_H, 1, "image height (default 1024)")                                         \
    X(DEPTH, "depth", "D", CMD_TRACING, UINT, render.shade.max_depth, 0, DEPTH_MAX, 0, 1,        \
      "maximum recursion depth (default 0: ray casting)")                                        \
    X(WORKERS, "workers", "N", CMD_TRACING | CMD_FIGURES | CMD_HARDCASES, UINT, render.spe.workers, 1, 256,      \
      spe_default_workers(), 1, "worker threads (\"SPEs\"); default: the machine's cores")       \
    X(TILE, "tile", "WxH", CMD_TRACING, CUSTOM, render.tile_w, 0, 0, 0, 1,                        \
      "tile size (default 32x32)")                                                               \
    X(OUT, "out", "FILE", CMD_RENDER | CMD_VERIFY | CMD_FIGURES | CMD_TILES | CMD_BASELINE |      \
      CMD_TREND, TEXT, out, 0, 0, 0, 0,                                                          \
      "image to write (.png, .exr, ...); for figures, tiles, baseline and trend a folder")      \
    X(JSON, "json", NULL, CMD_ALL & ~CMD_FIGURES, FLAG, json, 0, 0, 0, 0,                        \
      "print one JSON object")                                                                   \
    X(DMA, "dma", "MODE", CMD_SWITCHES | CMD_TABLE1, CUSTOM, render.spe.dma, 0, 0, 0, 1,           \
      "DMA completion: prefetch (default), checking, eager")                                     \
    X(SPES, "spes", "N", CMD_TRACING, UINT, spes, 1, 64, 0, 1,                                   \
      "SPEs of the modelled Cell (default 6, as a PS3)")                                         \
    X(OFFSET, "offset", "METHOD", CMD_TRACING, CUSTOM, render.shade.offset, 0, 0, 0, 1,           \
      "secondary-ray offset: scaled (default, follows |P|) or fixed")                            \
    X(OFFSET_EPS, "offset-eps", "E", CMD_TRACING, CUSTOM, render.shade.offset_eps, 0, 0, 0, 1,    \
      "offset epsilon (scaled 1e-5, fixed 1e-4)")                                                \
    X(MIN_WEIGHT, "min-weight", "W", CMD_TRACING, CUSTOM, render.shade.min_weight, 0, 0, 0, 1,    \
      "do not spawn rays weaker than W (default 1/512; 0 spawns every ray)")                     \
    X(DISABLE, "disable", "EFFECTS", CMD_TRACING, CUSTOM, render.shade.effects_off, 0, 0, 0, 1,   \
      "switch effects off: reflection,refraction,texture,shadows")                               \
    X(NO_MICROCACHE, "no-microcache", NULL, CMD_SWITCHES, FLAG, desc.no_microcache, 0, 0, 0, 1,   \
      "grid: no micro-cache (paper 3.5)")                                                        \
    X(NO_UNROLL, "no-unroll", NULL, CMD_SWITCHES, FLAG, desc.no_unroll, 0, 0, 0, 1,                \
      "grid: one triangle packet per loop iteration (paper 3.6)")                                \
    X(NO_DIRECT_SECONDARY, "no-direct-secondary", NULL, CMD_SWITCHES, FLAG,                       \
      desc.no_direct_secondary, 0, 0, 0, 1,                                                      \
      "grid: no direct intersection of secondary rays (paper 3.7)")                              \
    X(NO_CELL_BOXES, "no-cell-boxes", NULL, CMD_SWITCHES, FLAG, desc.no_cell_boxes, 0, 0, 0, 1,   \
      "grid: no cell boxes (ours, on by default): test every non-empty cell's triangles")        \
    X(NO_WALK_ON, "no-walk-on", NULL, CMD_SWITCHES, FLAG, desc.no_walk_on, 0, 0, 0, 1,             \
      "grid: no walk-on (ours, on by default): a ray with nothing to test in its cell waits a "  \
      "pipeline iteration")                                                                      \
    X(BLOCK_SKIP, "block-skip", NULL, CMD_SWITCHES, FLAG, desc.block_skip, 0, 0, 0, 1,             \
      "grid: jump across empty 8x8x8 blocks of cells (ours, off by default)")                    \
    X(WATERTIGHT, "watertight", NULL, CMD_SWITCHES, FLAG, desc.watertight, 0, 0, 0, 1,             \
      "grid, hgrid, bih: the watertight ray-triangle test instead of Moller-Trumbore (bih: "   \
      "with a robust traversal); Embree: its robust mode")                                       \
    X(GRID_LAMBDA, "grid-lambda", "L", CMD_SWITCHES, FLOAT, desc.grid_lambda, 0.01, 1000.0,        \
      GRID_DEFAULT_LAMBDA, 1, "grid cells per triangle")                                         \
    X(GRID_MAX_CELLS, "grid-max-cells", "N", CMD_SWITCHES, UINT, desc.grid_max_cells, 1,           \
      100000000, GRID_DEFAULT_MAX_CELLS, 1,                                                      \
      "grid cell limit of the local-store bit array (paper: 800000)")                            \
    X(HGRID_THRESHOLD, "hgrid-threshold", "N", CMD_SWITCHES, UINT, desc.hgrid_threshold, 1,        \
      1000000, HGRID_DEFAULT_THRESHOLD, 1, "hgrid: triangles above which a cell holds a sub-grid") \
    X(BIH_LEAF, "bih-leaf", "N", CMD_SWITCHES, UINT, desc.bih_leaf_size, 1, 1024,                  \
      BIH_DEFAULT_LEAF_SIZE, 1, "bih: triangles per leaf")                                       \
    X(BUILD_THREADS, "build-threads", "N", CMD_SWITCHES, UINT, desc.build_threads, 1,             \
      BUILD_MAX_THREADS, 0, 1,                                                                   \
      "host threads of every tracer's build (default: the worker count; 1 is the paper's "      \
      "PPU); grid, hgrid and bih build the same structure for any N")                            \
    X(NO_PIN, "no-pin", NULL, CMD_TRACING | CMD_FIGURES, FLAG, render.spe.no_pin, 0, 0, 0, 1,     \
      "do not pin worker threads to CPUs (pinned when each worker gets its own)")               \
    X(MAX_ROUNDS, "max-rounds", "N", CMD_FIGURES, UINT, max_rounds, 2, 1000, 0, 0,               \
      "most timed rounds a point gets while a claim reading it is undecided (default 10, 8 "    \
      "with --quick)")                                                                           \
    X(PAIRS, "pairs", "MODE", CMD_FIGURES, CUSTOM, pairs, 0, 0, 0, 0,                            \
      "ablations: back-to-back (default) or at-once (ours: a claim's two configurations "      \
      "render together, one per core with 1 worker each, then with the cores swapped)")        \
    X(REPEATS, "repeats", "N", CMD_BENCH | CMD_FIGURES | CMD_TILES | CMD_TABLE1 | CMD_BASELINE,   \
      UINT, repeats,                                                                             \
      1, 1000, 0, 0, "timed repeats (medians are reported); figures: rounds every point starts "\
      "with (default 6)")                                     \
    X(WARMUP, "warmup", "N", CMD_RENDER | CMD_BENCH | CMD_FIGURES | CMD_TILES, UINT, warmup, 0,  \
      1000, 0, 0,                                                                                \
      "untimed warm-up runs (default 1)")                                                        \
    X(QUICK, "quick", NULL, CMD_FIGURES | CMD_TABLE1 | CMD_HARDCASES, FLAG, quick, 0, 0, 0, 0,                    \
      "smaller images and fewer repeats")                                                        \
    X(ONLY, "only", "LIST", CMD_FIGURES, TEXT, only, 0, 0, 0, 0,                                  \
      "figures to run, e.g. fig3,fig8 (default: all)")                                           \
    X(SCALING_SIZES, "scaling-sizes", "LIST", CMD_FIGURES, CUSTOM, scaling_sizes, 0, 0, 0, 0,     \
      "scaling: the triangle counts to measure, e.g. 50000,200000 (default 50000 to 3200000, "  \
      "4x apart; --quick: to 800000)")                                                           \
    X(SIMD_SCENES, "simd-scenes", "LIST", CMD_FIGURES, CUSTOM, simd_scenes, 0, 0, 0, 0,         \
      "simd: the scenes to measure, e.g. spherebox,forest (default: all three)")                 \
    X(TILES, "tiles", "LIST", CMD_TILES, TEXT, tiles, 0, 0, 0, 0,                                 \
      "tile shapes to sweep, e.g. 8x8,32x32,640x2 (default: the paper's Fig. 3 set)")            \
    X(VS, "vs", "NAME", CMD_BENCH, CUSTOM, vs, 0, 0, 0, 0,                                        \
      "the opponent: embree (default) or embree16")                                              \
    X(EMBREE_MAX_ISA, "embree-max-isa", "ISA", CMD_SWITCHES, CUSTOM, desc.embree_max_isa, 0, 0, 0, \
      1, "Embree references: widest instruction set, one of" EMBREE_ISA_LIST " (grid: sse4.2)")  \
    X(WORST, "worst", "FILE", CMD_VERIFY, TEXT, worst, 0, 0, 0, 0,                                \
      "where to write the worst disagreeing rays (default: not written)")                        \
    X(MIN_AGREEMENT, "min-agreement", "F", CMD_VERIFY, FLOAT, min_agreement, 0.0, 1.0, 0, 0,      \
      "exit 1 when the share of rays that agree with Embree is below F (e.g. 0.9999)")          \
    X(IMPORT_TIMEOUT, "import-timeout", "S", CMD_TRACING, CUSTOM, load.import_timeout_s, 0, 0, 0, \
      0, "mesh files: seconds the importer (a child process) may take (default 30, plus 1 per "  \
         "MB)")                                                                                  \
    X(IMPORT_MEMORY, "import-memory", "MB", CMD_TRACING, UINT, load.import_memory_mb, 64,         \
      16u << 20, 0, 0,                                                                           \
      "mesh files: memory the importer may add (default: half the machine's)")                   \
    X(ALLOW_OUTSIDE_TEXTURES, "allow-outside-textures", NULL, CMD_TRACING, FLAG,                 \
      load.allow_outside_files, 0, 0, 0, 1,                                                      \
      "mesh files: read textures and other files they name outside their folder")              \
    X(IMPORT_IN_PROCESS, "import-in-process", NULL, CMD_TRACING, FLAG, load.in_process, 0, 0, 0,  \
      0, "mesh files: import in rtbench itself, to measure what the sandbox costs (a crash or "  \
         "hang of the importer then stops rtbench)")                                             \
    X(TOLERANCE, "tolerance", "P", CMD_COMPARE, FLOAT, tolerance_pct, 0.0, 1000.0, 5, 0,          \
      "timings: the change of a median, in percent, that counts (default 5) when the U test "  \
      "also says it is not noise")                                                               \
    X(COUNTER_TOLERANCE, "counter-tolerance", "P", CMD_COMPARE, FLOAT, counter_tolerance_pct,    \
      0.0, 1000.0, 0, 0, "counters: the change, in percent, tolerated (default 0: exact)")       \
    X(GATE_TIMING, "gate-timing", NULL, CMD_COMPARE, FLAG, gate_timing, 0, 0, 0, 0,               \
      "a timing regression fails the comparison too (for a dedicated machine)")                 \
    X(HISTORY, "history", "FILE", CMD_TRACK | CMD_TREND, TEXT, history, 0, 0, 0, 0,               \
      "the history: JSON Lines, one run of one commit on one CPU a line")                       \
    X(CPU_LIKE, "cpu-like", "TEXT", CMD_TREND, TEXT, cpu_like, 0, 0, 0, 0,                        \
      "plot the CPU whose name holds TEXT (default: the CPU with the most lines)")              \
    X(HELP, "help", NULL, CMD_ALL, FLAG, help, 0, 0, 0, 0, "this help")

/* The options, by id: OPT_SCENE, OPT_NO_MICROCACHE, ... */
enum opt_id {
#define OPTIONS_ENUM(id, ...) OPT_##id,
    OPTIONS_LIST(OPTIONS_ENUM)
#undef OPTIONS_ENUM
    OPT_COUNT
};

/* ERR_USAGE naming the option if c sets one its tracer (c->tracer) cannot
 * honour: a grid switch for bih or Embree, --bih-leaf for a grid, and so
 * on. An option is never silently ignored. */
enum err_status options_check_tracer(const struct cli *c, struct err *e);

/* The words of a command line that give a child rtbench desc's tracer
 * options (switches, grid and BIH parameters, build threads, Embree's
 * instruction-set limit), those tracer honours, so that it builds and traces
 * as desc says: at most max words into words (pointing at static strings
 * and at num, room for max_num numbers, *nnum of which it used). Returns
 * the count of words, or max + 1 if they do not fit. Options not tied to
 * a tracer (build threads, Embree's limit) go to every tracer. */
struct tracer_desc;
unsigned options_desc_words(const struct tracer_desc *desc, const char *tracer,
                            const char *words[], unsigned max, char (*num)[32], unsigned max_num,
                            unsigned *nnum);

/* The option's name as the command line has it ("no-microcache"). */
const char *options_name(enum opt_id id);

/* Applies --name [value] to c: ERR_USAGE naming the option and the value
 * if the value is bad. */
enum err_status options_apply(struct cli *c, enum opt_id id, const char *value, struct err *e);

/* The option called name (len bytes of it) that command takes; OPT_COUNT if none. */
enum opt_id options_find(const char *name, size_t len, enum cli_command command);

/* Whether the option takes a value. */
bool options_takes_value(enum opt_id id);

/* Prints the options of command, one line each, to f. */
void options_usage(enum cli_command command, FILE *f);

/* Every recorded option of c as a JSON object of name: value (names with
 * '_' for '-'), the defaults filled in: {"no_microcache": false,
 * "grid_lambda": 4, "min_weight": 0.001953125, "tile": "32x32", ...}. */
cJSON *options_json(const struct cli *c);

/* The same for the options of one configuration: c's, with its tracer
 * options and render options replaced by desc and r (a figures point). */
cJSON *options_json_for(const struct cli *c, const struct tracer_desc *desc,
                        const struct render_opts *r);

/* The bool of a FLAG option that lives in struct tracer_desc, inside d;
 * NULL for any other option. */
bool *options_desc_flag(struct tracer_desc *d, enum opt_id id);

#endif
