/* A figure's rows, written from one declared schema: the CSV and the JSON
 * come from the same columns, so they cannot disagree or drift apart.
 *
 * A figure keeps its rows as an array of its own struct; a schema is an
 * array of columns, each naming a field of that struct (offsetof) and its
 * kind. table_write() writes STEM.csv (a provenance line, an options line,
 * the header, a line a row) and STEM.json (the figure's object, given by
 * the caller, with "rows": one object a row). A SAMPLES column carries
 * every per-round value: the JSON keeps them all ("samples") beside their
 * median, quartiles and interval; the CSV gets the summary columns. */
#ifndef CELLRT_TABLE_H
#define CELLRT_TABLE_H

#include <cjson/cJSON.h>
#include <stddef.h>
#include <stdint.h>

#include "cell/err.h"

/* Per-round values of one measured point (ms, or a ratio per round). */
struct samples {
    double *v;
    unsigned n, cap;
};

/* Appends x; false if out of memory. */
int samples_add(struct samples *s, double x);

void samples_free(struct samples *s);

/* *to becomes a copy of from's samples (to's old ones freed); 0 if out of memory. */
int samples_copy(struct samples *to, const struct samples *from);

/* out = scale * (num / den - offset), round by round, over the rounds both
 * have (out's old values are dropped); false if out of memory. */
int samples_ratio(struct samples *out, const struct samples *num, const struct samples *den,
                  double scale, double offset);

enum col_kind {
    COL_TEXT,    /* const char * ("" when NULL) */
    COL_UINT,    /* uint64_t */
    COL_UNSIGNED, /* unsigned */
    COL_NUM,     /* double; NaN is empty in the CSV, null in the JSON */
    COL_BOOL,    /* bool */
    COL_SAMPLES, /* struct samples: NAME_median, NAME_lo, NAME_hi, NAME_q1, NAME_q3, NAME_n in
                    the CSV; NAME: {median, lo, hi, coverage, q1, q3, n, samples} in the JSON */
    COL_JSON,    /* cJSON * the row owns (JSON only: the row's options, its counters) */
};

struct col {
    const char *name; /* CSV header and JSON key */
    enum col_kind kind;
    size_t offset;    /* of the field in the row struct */
};

/* A column of row type T's field f. */
#define TABLE_COL(name, kind, T, f) {name, kind, offsetof(T, f)}

struct table {
    const struct col *cols;
    unsigned ncols;
    const void *rows;
    size_t row_size;
    unsigned nrows;
};

/* The rows as a JSON array (one object a row). */
cJSON *table_json(const struct table *t);

/* Writes DIR/STEM.csv and DIR/STEM.json: head (the figure's JSON object,
 * from figures_json; taken over and freed) gets "rows". options is the
 * run's options as JSON (put on the CSV's second line; may be NULL). */
enum err_status table_write(const char *dir, const char *stem, const struct table *t,
                            cJSON *head, const cJSON *options, struct err *e);

#endif
