/* Writing result files: every file is written under a temporary name and
 * renamed when complete (nothing already written is lost or half-written),
 * and every data file carries its provenance. Plots are gnuplot scripts kept
 * next to their data and run through gnuplot to PNG and SVG. */
#ifndef CELLRT_RESULTS_H
#define CELLRT_RESULTS_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include "cell/err.h"

/* The layout of every result JSON, recorded in each as "schema_version":
 * 2 added "options" (every option, defaults filled in), "embree_isa",
 * "embree_version", raw samples and verdicts.json (docs/ARCHITECTURE.md). */
#define RESULTS_SCHEMA_VERSION 2

/* A file being written: data goes to tmp_path (a new file, see
 * outpath_temp) until results_close renames it. */
struct results_file {
    FILE *f;
    char path[1024];
    char tmp_path[1100];
};

/* Creates folder (and its parents) if missing. */
enum err_status results_mkdir(const char *folder, struct err *e);

/* Opens dir/name for writing (through a temporary file). */
enum err_status results_open(struct results_file *rf, const char *dir, const char *name,
                             struct err *e);

/* Finishes the file: flush, close, rename over the final path. */
enum err_status results_close(struct results_file *rf, struct err *e);

/* Abandons the file: the temporary is removed, the final path untouched. */
void results_abandon(struct results_file *rf);

/* Opens a CSV file whose first line is "# provenance ..." and second the header. */
enum err_status results_csv_open(struct results_file *rf, const char *dir, const char *name,
                                 const char *header, struct err *e);

/* Adds key: v to j, or key: null when v is negative or not finite (what
 * this project's JSON says for a number that does not apply, e.g. the
 * modelled time of Embree). */
void results_json_number_or_null(cJSON *j, const char *key, double v);

/* The whole of a file, NUL-terminated (malloc'd), or NULL with errno set
 * (ENOMEM when it does not fit in memory). */
char *results_read_all(const char *path);

/* Writes j (pretty) to dir/name, adding a "provenance" member. */
enum err_status results_json_write(const char *dir, const char *name, cJSON *j, struct err *e);

/* Writes the gnuplot script dir/stem.gp, whose body plots to the terminal
 * the caller leaves unset, then runs it twice, in dir: to stem.png
 * (pngcairo) and stem.svg. The body may use the variable `datafile` (the
 * name datafile, relative to dir) and must name other files relative to
 * dir: no path from the command line goes into a script. */
enum err_status results_plot(const char *dir, const char *stem, const char *datafile,
                             const char *body, struct err *e);

#endif
