/* A figure's rows from one schema: see table.h. */
#include "harness/table.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/paired.h"
#include "harness/provenance.h"
#include "harness/results.h"
#include "harness/stats.h"

int samples_add(struct samples *s, double x)
{
    if (s->n == s->cap) {
        unsigned cap = s->cap ? 2 * s->cap : 8;
        double *v = realloc(s->v, cap * sizeof *v);
        if (!v)
            return 0;
        s->v = v;
        s->cap = cap;
    }
    s->v[s->n++] = x;
    return 1;
}

void samples_free(struct samples *s)
{
    free(s->v);
    memset(s, 0, sizeof *s);
}

int samples_copy(struct samples *to, const struct samples *from)
{
    samples_free(to);
    for (unsigned i = 0; i < from->n; i++)
        if (!samples_add(to, from->v[i]))
            return 0;
    return 1;
}

int samples_ratio(struct samples *out, const struct samples *num, const struct samples *den,
                  double scale, double offset)
{
    out->n = 0;
    unsigned n = num->n < den->n ? num->n : den->n;
    for (unsigned i = 0; i < n; i++)
        if (!samples_add(out, scale * (num->v[i] / den->v[i] - offset)))
            return 0;
    return 1;
}

static const void *field(const struct table *t, unsigned row, const struct col *c)
{
    return (const char *)t->rows + (size_t)row * t->row_size + c->offset;
}

static cJSON *number_or_null(double x)
{
    return isfinite(x) ? cJSON_CreateNumber(x) : cJSON_CreateNull();
}

static cJSON *samples_json(const struct samples *s)
{
    cJSON *j = cJSON_CreateObject();
    struct stats st = stats_of(s->v, s->n);
    struct estimate est = paired_estimate(s->v, s->n);
    cJSON_AddItemToObject(j, "median", number_or_null(est.median));
    cJSON_AddItemToObject(j, "lo", number_or_null(est.lo));
    cJSON_AddItemToObject(j, "hi", number_or_null(est.hi));
    cJSON_AddNumberToObject(j, "coverage", est.coverage);
    cJSON_AddItemToObject(j, "q1", number_or_null(s->n ? st.q1 : (double)NAN));
    cJSON_AddItemToObject(j, "q3", number_or_null(s->n ? st.q3 : (double)NAN));
    cJSON_AddNumberToObject(j, "n", s->n);
    cJSON *a = cJSON_AddArrayToObject(j, "samples");
    for (unsigned i = 0; i < s->n; i++)
        cJSON_AddItemToArray(a, number_or_null(s->v[i]));
    return j;
}

cJSON *table_json(const struct table *t)
{
    cJSON *rows = cJSON_CreateArray();
    for (unsigned r = 0; r < t->nrows; r++) {
        cJSON *o = cJSON_CreateObject();
        for (unsigned k = 0; k < t->ncols; k++) {
            const struct col *c = &t->cols[k];
            const void *p = field(t, r, c);
            switch (c->kind) {
            case COL_TEXT: {
                const char *s = *(const char *const *)p;
                cJSON_AddStringToObject(o, c->name, s ? s : "");
                break;
            }
            case COL_UINT: cJSON_AddNumberToObject(o, c->name, (double)*(const uint64_t *)p); break;
            case COL_UNSIGNED: cJSON_AddNumberToObject(o, c->name, *(const unsigned *)p); break;
            case COL_NUM: cJSON_AddItemToObject(o, c->name, number_or_null(*(const double *)p)); break;
            case COL_BOOL: cJSON_AddBoolToObject(o, c->name, *(const bool *)p); break;
            case COL_SAMPLES:
                cJSON_AddItemToObject(o, c->name, samples_json((const struct samples *)p));
                break;
            case COL_JSON: {
                const cJSON *x = *(const cJSON *const *)p;
                cJSON_AddItemToObject(o, c->name, x ? cJSON_Duplicate(x, 1) : cJSON_CreateNull());
                break;
            }
            }
        }
        cJSON_AddItemToArray(rows, o);
    }
    return rows;
}

/* A number for the CSV: empty if not finite. */
static void csv_number(FILE *f, double x)
{
    if (isfinite(x))
        fprintf(f, ",%.9g", x);
    else
        fputc(',', f);
}

/* A text field for the CSV, quoted if it holds a comma, a quote or a newline. */
static void csv_text(FILE *f, const char *s)
{
    fputc(',', f);
    if (!s)
        return;
    if (!strpbrk(s, ",\"\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s == '\n' ? ' ' : *s, f);
    }
    fputc('"', f);
}

static const char *const sample_parts[] = {"median", "lo", "hi", "q1", "q3", "n"};
#define NPARTS (sizeof sample_parts / sizeof sample_parts[0])

static void csv_header(FILE *f, const struct table *t)
{
    bool first = true;
    for (unsigned k = 0; k < t->ncols; k++) {
        const struct col *c = &t->cols[k];
        if (c->kind == COL_JSON)
            continue;
        if (c->kind == COL_SAMPLES) {
            for (size_t i = 0; i < NPARTS; i++) {
                fprintf(f, "%s%s_%s", first ? "" : ",", c->name, sample_parts[i]);
                first = false;
            }
        } else {
            fprintf(f, "%s%s", first ? "" : ",", c->name);
            first = false;
        }
    }
    fputc('\n', f);
}

static void csv_row(FILE *f, const struct table *t, unsigned r)
{
    /* Each field is written with a leading comma; the row's first is dropped. */
    char *line = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&line, &len);
    if (!m)
        return;
    for (unsigned k = 0; k < t->ncols; k++) {
        const struct col *c = &t->cols[k];
        const void *p = field(t, r, c);
        switch (c->kind) {
        case COL_TEXT: csv_text(m, *(const char *const *)p); break;
        case COL_UINT: fprintf(m, ",%llu", (unsigned long long)*(const uint64_t *)p); break;
        case COL_UNSIGNED: fprintf(m, ",%u", *(const unsigned *)p); break;
        case COL_NUM: csv_number(m, *(const double *)p); break;
        case COL_BOOL: fprintf(m, ",%d", *(const bool *)p ? 1 : 0); break;
        case COL_SAMPLES: {
            const struct samples *s = p;
            struct estimate est = paired_estimate(s->v, s->n);
            struct stats st = stats_of(s->v, s->n);
            csv_number(m, est.median);
            csv_number(m, est.lo);
            csv_number(m, est.hi);
            csv_number(m, s->n ? st.q1 : (double)NAN);
            csv_number(m, s->n ? st.q3 : (double)NAN);
            fprintf(m, ",%u", s->n);
            break;
        }
        case COL_JSON: break;
        }
    }
    fclose(m);
    fprintf(f, "%s\n", len && line[0] == ',' ? line + 1 : line ? line : "");
    free(line);
}

enum err_status table_write(const char *dir, const char *stem, const struct table *t,
                            cJSON *head, const cJSON *options, struct err *e)
{
    char name[256];
    snprintf(name, sizeof name, "%s.csv", stem);
    struct results_file rf;
    enum err_status st = results_open(&rf, dir, name, e);
    if (st == ERR_OK) {
        struct provenance p;
        char line[1024];
        provenance_get(&p);
        provenance_line(&p, line, sizeof line);
        char *opts = options ? cJSON_PrintUnformatted(options) : NULL;
        fprintf(rf.f, "# %s\n# options %s\n", line, opts ? opts : "{}");
        free(opts);
        csv_header(rf.f, t);
        for (unsigned r = 0; r < t->nrows; r++)
            csv_row(rf.f, t, r);
        st = results_close(&rf, e);
    }
    if (st == ERR_OK) {
        cJSON_AddItemToObject(head, "rows", table_json(t));
        snprintf(name, sizeof name, "%s.json", stem);
        st = results_json_write(dir, name, head, e);
    }
    cJSON_Delete(head);
    return st;
}
