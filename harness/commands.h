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

/* The file rtbench verify writes its worst rays to: --worst, or NULL (none). */
const char *verify_worst_path(const struct cli *c);

/* rtbench bench (harness/bench.c). */
enum err_status cmd_bench(const struct cli *c, struct err *e);

/* rtbench compare (harness/compare_cmd.c). */
enum err_status cmd_compare(const struct cli *c, struct err *e);

/* rtbench baseline (harness/baseline.c). */
enum err_status cmd_baseline(const struct cli *c, struct err *e);

/* rtbench track and rtbench trend (harness/track.c). */
enum err_status cmd_track(const struct cli *c, struct err *e);
enum err_status cmd_trend(const struct cli *c, struct err *e);

/* rtbench hardcases (harness/hardcases_cmd.c). */
enum err_status cmd_hardcases(const struct cli *c, struct err *e);

#endif
