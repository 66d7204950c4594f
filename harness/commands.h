/* rtbench's commands that live outside rtbench.c. */
#ifndef CELLRT_COMMANDS_H
#define CELLRT_COMMANDS_H

#include "cell/err.h"

struct cli;

/* rtbench figures (harness/figures.c). */
enum err_status cmd_figures(const struct cli *c, struct err *e);

/* The folder rtbench figures writes: --out, or "results". */
const char *figures_out_folder(const struct cli *c);

/* rtbench tiles (harness/tiles.c). */
enum err_status cmd_tiles(const struct cli *c, struct err *e);

/* rtbench verify (harness/verify.c). */
enum err_status cmd_verify(const struct cli *c, struct err *e);

/* The file rtbench verify writes its worst rays to: --worst, or verify-worst.json. */
const char *verify_worst_path(const struct cli *c);

/* rtbench bench (harness/bench.c). */
enum err_status cmd_bench(const struct cli *c, struct err *e);

#endif
