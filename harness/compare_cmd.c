/* rtbench compare BASE NEW: reads two result files or folders of them,
 * matches their runs (harness/compare.h) and prints what moved, as a table
 * or with --json as one object. Exit 0 within bounds, 1 on a regression
 * (ERR_REGRESSION), 2 on bad input: a file that is not a result, or a run
 * of NEW that matches none of BASE, named by its key and the reason. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/compare.h"
#include "harness/results.h"
#include "harness/run.h"

/* The most runs one side may hold. */
#define MAX_RUNS 512
#define MAX_FILES 256

/* One side: its parsed files and the runs in them. */
struct side {
    cJSON *root[MAX_FILES];
    unsigned nroots;
    const cJSON *run[MAX_RUNS];
    char file[MAX_RUNS][256]; /* the file each run came from */
    unsigned n;
};

static void side_free(struct side *s)
{
    for (unsigned i = 0; i < s->nroots; i++)
        cJSON_Delete(s->root[i]);
    s->nroots = s->n = 0;
}

/* Adds the runs of one file; in_folder: a JSON that is no result (a
 * figures folder's verdicts.json, say) is skipped and named, not an error. */
static enum err_status add_file(struct side *s, const char *path, bool in_folder, struct err *e)
{
    if (s->nroots >= MAX_FILES)
        return err_set(e, ERR_LIMIT, "%s: more than %d result files on one side", path,
                       MAX_FILES);
    char *text = results_read_all(path);
    if (!text)
        return err_set(e, errno == ENOMEM ? ERR_NOMEM : ERR_INPUT, "%s: cannot read it: %s",
                       path, strerror(errno));
    cJSON *root = cJSON_Parse(text);
    free(text);
    if (!root)
        return err_set(e, ERR_INPUT, "%s: not JSON", path);
    s->root[s->nroots++] = root;
    const cJSON *runs[MAX_RUNS];
    unsigned n = compare_collect(root, runs, MAX_RUNS);
    if (n == 0 && in_folder) {
        fprintf(stderr, "compare: %s: not a result, skipped\n", path);
        return ERR_OK;
    }
    if (n == 0)
        return err_set(e, ERR_INPUT,
                       "%s: not a result rtbench compare reads (the JSON of render --json, "
                       "rtbench baseline's baseline.json, or a figure's or tiles' JSON)",
                       path);
    if (n > MAX_RUNS - s->n)
        return err_set(e, ERR_LIMIT, "%s: more than %d runs on one side", path, MAX_RUNS);
    for (unsigned i = 0; i < n; i++) {
        s->run[s->n] = runs[i];
        snprintf(s->file[s->n], sizeof s->file[0], "%s", path);
        s->n++;
    }
    return ERR_OK;
}

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* A file, or every *.json of a folder (in name order). */
static enum err_status side_load(struct side *s, const char *path, struct err *e)
{
    struct stat st_buf;
    if (stat(path, &st_buf) != 0)
        return err_set(e, ERR_INPUT, "%s: no such file or folder", path);
    if (!S_ISDIR(st_buf.st_mode))
        return add_file(s, path, false, e);
    DIR *d = opendir(path);
    if (!d)
        return err_set(e, ERR_INPUT, "%s: cannot open the folder", path);
    char *names[MAX_FILES];
    unsigned n = 0;
    enum err_status st = ERR_OK;
    for (struct dirent *x; st == ERR_OK && (x = readdir(d));) {
        size_t len = strlen(x->d_name);
        if (len < 6 || strcmp(x->d_name + len - 5, ".json") != 0 || x->d_name[0] == '.')
            continue;
        if (n >= MAX_FILES)
            st = err_set(e, ERR_LIMIT, "%s: more than %d JSON files", path, MAX_FILES);
        else if (!(names[n++] = strdup(x->d_name)))
            st = err_set(e, ERR_NOMEM, "out of memory");
    }
    closedir(d);
    qsort(names, n, sizeof *names, cmp_names);
    for (unsigned i = 0; i < n; i++) {
        char full[1024];
        snprintf(full, sizeof full, "%s/%s", path, names[i]);
        if (st == ERR_OK)
            st = add_file(s, full, true, e);
        free(names[i]);
    }
    if (st == ERR_OK && s->n == 0)
        st = err_set(e, ERR_INPUT, "%s: no result JSON in the folder", path);
    return st;
}

static void print_value(char *out, size_t size, double v)
{
    if (isnan(v))
        snprintf(out, size, "-");
    else if (v == floor(v) && fabs(v) < 1e15)
        snprintf(out, size, "%.0f", v);
    else
        snprintf(out, size, "%.3f", v);
}

static void print_pair(const struct compare_pair *p)
{
    printf("%s: %u of %u counts the same", p->key, p->counters_same,
           p->counters_same + p->counters_moved);
    if (p->timing_regressions || p->timing_improvements)
        printf("; timing: %u slower, %u faster", p->timing_regressions, p->timing_improvements);
    printf("%s%s\n", *p->notes ? "; " : "", p->notes);
    for (unsigned i = 0; i < p->nchanges; i++) {
        const struct compare_change *c = &p->change[i];
        char b[32], n[32], pv[32] = "";
        print_value(b, sizeof b, c->base);
        print_value(n, sizeof n, c->now);
        if (c->timing)
            snprintf(pv, sizeof pv, isnan(c->p) ? ", untested" : ", p %.3f", c->p);
        double pct = c->base != 0.0 ? 100.0 * (c->now / c->base - 1.0) : (double)NAN;
        printf("  %-28s %14s -> %-14s (%+.2f %%%s)%s\n", c->metric, b, n, pct, pv,
               c->regression ? "  REGRESSION" : c->timing ? "  (reported, not gated)" : "");
    }
}

static void num_or_null(cJSON *j, const char *key, double v)
{
    if (isnan(v))
        cJSON_AddNullToObject(j, key);
    else
        cJSON_AddNumberToObject(j, key, v);
}

static cJSON *pair_json(const struct compare_pair *p, const char *bf, const char *nf)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "key", p->key);
    cJSON_AddStringToObject(j, "base_file", bf);
    cJSON_AddStringToObject(j, "new_file", nf);
    cJSON_AddNumberToObject(j, "counts_same", p->counters_same);
    cJSON_AddNumberToObject(j, "counts_moved", p->counters_moved);
    cJSON_AddNumberToObject(j, "timing_slower", p->timing_regressions);
    cJSON_AddNumberToObject(j, "timing_faster", p->timing_improvements);
    cJSON_AddStringToObject(j, "notes", p->notes);
    cJSON *a = cJSON_AddArrayToObject(j, "changes");
    for (unsigned i = 0; i < p->nchanges; i++) {
        const struct compare_change *c = &p->change[i];
        cJSON *x = cJSON_CreateObject();
        cJSON_AddStringToObject(x, "metric", c->metric);
        num_or_null(x, "base", c->base);
        num_or_null(x, "new", c->now);
        num_or_null(x, "p", c->p);
        cJSON_AddBoolToObject(x, "timing", c->timing);
        cJSON_AddBoolToObject(x, "regression", c->regression);
        cJSON_AddItemToArray(a, x);
    }
    return j;
}

enum err_status cmd_compare(const struct cli *c, struct err *e)
{
    if (c->nargs != 2)
        return err_set(e, ERR_USAGE, "compare: needs BASE and NEW (result files or folders)");
    struct compare_opts o = compare_defaults();
    if (c->tolerance_pct > 0.0f)
        o.tolerance = (double)c->tolerance_pct / 100.0;
    o.counter_tolerance = (double)c->counter_tolerance_pct / 100.0;
    o.gate_timing = c->gate_timing;
    static struct side base, now;
    enum err_status st = side_load(&base, c->args[0], e);
    if (st == ERR_OK)
        st = side_load(&now, c->args[1], e);
    /* Every run of NEW must match one of BASE: an unmatched run is bad input. */
    int match[MAX_RUNS];
    for (unsigned i = 0; st == ERR_OK && i < now.n; i++) {
        match[i] = -1;
        const char *why = "BASE has no run of this scene and tracer";
        for (unsigned k = 0; k < base.n && match[i] < 0; k++) {
            const char *m = compare_mismatch(base.run[k], now.run[i]);
            if (!m)
                match[i] = (int)k;
            else if (strcmp(m, "another scene") != 0 && strcmp(m, "another tracer") != 0)
                why = m;
        }
        if (match[i] < 0) {
            struct compare_pair key;
            compare_pair(now.run[i], now.run[i], &o, &key);
            st = err_set(e, ERR_INPUT, "%s: run %s matches no run of %s: %s", now.file[i],
                         key.key, c->args[0], why);
        }
    }
    /* And every run of BASE must be in NEW: a run that disappeared (a
     * tracer that failed and wrote nothing) must not pass the gate. */
    static bool used[MAX_RUNS];
    memset(used, 0, sizeof used);
    for (unsigned i = 0; st == ERR_OK && i < now.n; i++)
        used[match[i]] = true;
    for (unsigned k = 0; st == ERR_OK && k < base.n; k++)
        if (!used[k]) {
            struct compare_pair key;
            compare_pair(base.run[k], base.run[k], &o, &key);
            st = err_set(e, ERR_INPUT, "%s: run %s has no match in %s: a run that disappeared",
                         base.file[k], key.key, c->args[1]);
        }
    unsigned regressions = 0, pairs = 0;
    cJSON *j = c->json && st == ERR_OK ? cJSON_CreateObject() : NULL;
    cJSON *list = j ? cJSON_AddArrayToObject(j, "runs") : NULL;
    for (unsigned i = 0; st == ERR_OK && i < now.n; i++) {
        static struct compare_pair p;
        compare_pair(base.run[match[i]], now.run[i], &o, &p);
        pairs++;
        for (unsigned k = 0; k < p.nchanges; k++)
            regressions += p.change[k].regression;
        if (j)
            cJSON_AddItemToArray(list, pair_json(&p, base.file[match[i]], now.file[i]));
        else
            print_pair(&p);
    }
    if (st == ERR_OK) {
        if (j) {
            cJSON_AddNumberToObject(j, "pairs", pairs);
            cJSON_AddNumberToObject(j, "regressions", regressions);
            cJSON_AddNumberToObject(j, "tolerance_pct", 100.0 * o.tolerance);
            cJSON_AddNumberToObject(j, "counter_tolerance_pct", 100.0 * o.counter_tolerance);
            cJSON_AddBoolToObject(j, "gate_timing", o.gate_timing);
            run_print_json(j, stdout);
        } else {
            printf("\n%u runs compared, %u regressions (counts %s, timing %s)\n", pairs,
                   regressions, o.counter_tolerance > 0.0 ? "within the tolerance" : "exact",
                   o.gate_timing ? "gated" : "reported only");
        }
        if (regressions)
            st = err_set(e, ERR_REGRESSION,
                         "%u regressions against %s (a different count means the work "
                         "changed: if intended, make rebaseline and say why in the commit)",
                         regressions, c->args[0]);
    }
    cJSON_Delete(j);
    side_free(&base);
    side_free(&now);
    return st;
}
