/* results/REPORT.md, assembled from one section per figure: see report.h. */
#include "harness/report.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#define VERDICT_MARK "<!-- verdict: "

const char *report_verdict_text(enum report_verdict v)
{
    switch (v) {
    case REPORT_HOLDS: return "holds";
    case REPORT_PARTLY: return "holds partly";
    case REPORT_NOT: return "does not hold on this CPU";
    case REPORT_UNMEASURED: return "not measured";
    case REPORT_NOISE: return "inconclusive";
    }
    return "?";
}

enum report_verdict report_combine(const struct report_claim *c, unsigned n)
{
    unsigned measured = 0, holds = 0, partly = 0, noisy = 0;
    for (unsigned i = 0; i < n; i++) {
        noisy += c[i].verdict == REPORT_NOISE;
        if (c[i].verdict == REPORT_UNMEASURED || c[i].verdict == REPORT_NOISE)
            continue;
        measured++;
        holds += c[i].verdict == REPORT_HOLDS;
        partly += c[i].verdict == REPORT_PARTLY;
    }
    if (!measured)
        return noisy ? REPORT_NOISE : REPORT_UNMEASURED;
    if (holds == measured)
        return REPORT_HOLDS;
    if (holds + partly == 0)
        return REPORT_NOT;
    return REPORT_PARTLY;
}

enum err_status report_begin(struct report_section *s, const char *dir, const char *name,
                             const char *title, const char *run_line, struct err *e)
{
    char sub[1100], file[300];
    snprintf(sub, sizeof sub, "%s/report", dir);
    snprintf(file, sizeof file, "%s.md", name);
    enum err_status st = results_mkdir(sub, e);
    if (st == ERR_OK)
        st = results_open(&s->rf, sub, file, e);
    if (st != ERR_OK)
        return st;
    s->f = s->rf.f;
    snprintf(s->dir, sizeof s->dir, "%s", sub);
    snprintf(s->name, sizeof s->name, "%s", name);
    snprintf(s->title, sizeof s->title, "%s", title);
    s->claims = cJSON_CreateArray();
    s->verdict[0] = '\0';
    fprintf(s->f, "<a id=\"%s\"></a>\n## %s\n\n_%s_\n\n", name, title, run_line);
    return ERR_OK;
}

void report_quote(struct report_section *s, const char *where, const char *quote)
{
    fprintf(s->f, "> \"%s\" (paper, %s)\n\n", quote, where);
}

void report_image(struct report_section *s, const char *path, const char *alt)
{
    fprintf(s->f, "![%s](%s)\n\n", alt, path);
}

/* Table cells cannot hold a '|' or a newline. */
static void cell(FILE *f, const char *text)
{
    for (const char *p = text; *p; p++)
        fputc(*p == '|' ? '/' : *p == '\n' ? ' ' : *p, f);
}

cJSON *report_claim_json(const struct report_claim *c)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "claim", c->claim);
    cJSON_AddStringToObject(j, "rule", c->rule);
    cJSON_AddStringToObject(j, "measured", c->measured);
    cJSON_AddStringToObject(j, "verdict", report_verdict_text(c->verdict));
    if (c->timed) {
        cJSON *x = cJSON_AddObjectToObject(j, "interval");
        cJSON_AddNumberToObject(x, "median", c->est.median);
        cJSON_AddNumberToObject(x, "lo", c->est.lo);
        cJSON_AddNumberToObject(x, "hi", c->est.hi);
        cJSON_AddNumberToObject(x, "rounds", c->est.n);
        cJSON_AddNumberToObject(x, "coverage", c->est.coverage);
        cJSON_AddNumberToObject(x, "threshold", c->threshold);
    } else {
        cJSON_AddNullToObject(j, "interval");
    }
    cJSON_AddStringToObject(j, "mechanism", c->mechanism);
    cJSON_AddBoolToObject(j, "under_load", c->under_load);
    return j;
}

void report_claims(struct report_section *s, const struct report_claim *c, unsigned n,
                   const char *why)
{
    fprintf(s->f, "| claim | rule (in code) | measured | interval (rounds) | verdict | why |\n"
                  "|---|---|---|---|---|---|\n");
    for (unsigned i = 0; i < n; i++) {
        fputs("| ", s->f);
        cell(s->f, c[i].claim);
        fputs(" | ", s->f);
        cell(s->f, c[i].rule);
        fputs(" | ", s->f);
        cell(s->f, c[i].measured);
        if (c[i].timed)
            fprintf(s->f, " | %.3g [%.3g, %.3g] (%u, %.0f %%)", c[i].est.median, c[i].est.lo,
                    c[i].est.hi, c[i].est.n, 100.0 * c[i].est.coverage);
        else
            fputs(" | exact", s->f);
        fprintf(s->f, " | %s%s | ", report_verdict_text(c[i].verdict),
                c[i].under_load ? " (measured under load)" : "");
        cell(s->f, c[i].mechanism);
        fputs(" |\n", s->f);
        cJSON_AddItemToArray(s->claims, report_claim_json(&c[i]));
    }
    enum report_verdict v = report_combine(c, n);
    unsigned decided = 0;
    for (unsigned i = 0; i < n; i++)
        decided += c[i].verdict != REPORT_UNMEASURED && c[i].verdict != REPORT_NOISE;
    snprintf(s->verdict, sizeof s->verdict, "%s", report_verdict_text(v));
    fprintf(s->f, "\n**Verdict: %s** (%u of %u claims decided). %s\n\n%s%s (%u of %u claims "
                  "decided) -->\n\n",
            report_verdict_text(v), decided, n, why, VERDICT_MARK, report_verdict_text(v),
            decided, n);
}

void report_files(struct report_section *s, const char *const *files, unsigned n)
{
    fputs("Data and plots: ", s->f);
    for (unsigned i = 0; i < n; i++)
        fprintf(s->f, "%s[`%s`](%s)", i ? ", " : "", files[i], files[i]);
    fputs(".\n\n", s->f);
}

enum err_status report_end(struct report_section *s, struct err *e)
{
    s->f = NULL;
    enum err_status st = results_close(&s->rf, e);
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "section", s->name);
    cJSON_AddStringToObject(j, "title", s->title);
    cJSON_AddStringToObject(j, "verdict", s->verdict);
    cJSON_AddItemToObject(j, "claims", s->claims);
    s->claims = NULL;
    char file[128];
    snprintf(file, sizeof file, "%s.json", s->name);
    if (st == ERR_OK)
        st = results_json_write(s->dir, file, j, e);
    cJSON_Delete(j);
    return st;
}

void report_abandon(struct report_section *s)
{
    results_abandon(&s->rf);
    cJSON_Delete(s->claims);
    s->claims = NULL;
    s->f = NULL;
}

enum err_status report_assemble(const char *dir, const char *header_md,
                                const struct report_entry *entries, unsigned n, struct err *e)
{
    char **text = calloc(n ? n : 1, sizeof *text);
    if (!text)
        return err_set(e, ERR_NOMEM, "out of memory for the report");
    for (unsigned i = 0; i < n; i++) {
        char path[1200];
        snprintf(path, sizeof path, "%s/report/%s.md", dir, entries[i].name);
        text[i] = results_read_all(path);
    }
    struct results_file rf;
    enum err_status st = results_open(&rf, dir, "REPORT.md", e);
    if (st == ERR_OK) {
        fputs(header_md, rf.f);
        fputs("\n## Summary\n\n| section | verdict |\n|---|---|\n", rf.f);
        for (unsigned i = 0; i < n; i++) {
            const char *v = "not run yet";
            char buf[64];
            const char *m = text[i] ? strstr(text[i], VERDICT_MARK) : NULL;
            if (m) {
                m += strlen(VERDICT_MARK);
                const char *end = strstr(m, " -->");
                size_t len = end ? (size_t)(end - m) : strcspn(m, "\n");
                snprintf(buf, sizeof buf, "%.*s", (int)len, m);
                v = buf;
            } else if (text[i]) {
                v = "(no verdict)";
            }
            fprintf(rf.f, "| [%s](#%s) | %s |\n", entries[i].title, entries[i].name, v);
        }
        fputs("\n", rf.f);
        for (unsigned i = 0; i < n; i++) {
            if (text[i])
                fputs(text[i], rf.f);
            else
                fprintf(rf.f, "<a id=\"%s\"></a>\n## %s\n\nNot run yet: `rtbench figures "
                              "--only %s`.\n\n",
                        entries[i].name, entries[i].title, entries[i].name);
        }
        st = results_close(&rf, e);
    }
    for (unsigned i = 0; i < n; i++)
        free(text[i]);
    free(text);
    /* verdicts.json: each section's claims, as the sections left them,
     * and every claim in one list that names its section. */
    cJSON *v = cJSON_CreateObject();
    cJSON_AddNumberToObject(v, "schema_version", RESULTS_SCHEMA_VERSION);
    cJSON *sections = cJSON_AddArrayToObject(v, "sections");
    cJSON *all = cJSON_AddArrayToObject(v, "claims");
    for (unsigned i = 0; st == ERR_OK && i < n; i++) {
        char path[1200];
        snprintf(path, sizeof path, "%s/report/%s.json", dir, entries[i].name);
        char *json = results_read_all(path);
        cJSON *sec = json ? cJSON_Parse(json) : NULL;
        free(json);
        if (sec) {
            cJSON_DeleteItemFromObject(sec, "provenance");
            cJSON_DeleteItemFromObject(sec, "schema_version");
            const cJSON *claim;
            cJSON_ArrayForEach(claim, cJSON_GetObjectItem(sec, "claims"))
            {
                cJSON *c = cJSON_Duplicate(claim, 1);
                cJSON_AddStringToObject(c, "section", entries[i].name);
                cJSON_AddItemToArray(all, c);
            }
            cJSON_AddItemToArray(sections, sec);
        }
    }
    if (st == ERR_OK)
        st = results_json_write(dir, "verdicts.json", v, e);
    cJSON_Delete(v);
    return st;
}

void report_claim_decide(struct report_claim *c, enum tri holds, enum tri partly)
{
    c->undecided = false;
    if (holds == TRI_TRUE)
        c->verdict = REPORT_HOLDS;
    else if (holds == TRI_FALSE && partly == TRI_TRUE)
        c->verdict = REPORT_PARTLY;
    else if (holds == TRI_FALSE && partly == TRI_FALSE)
        c->verdict = REPORT_NOT;
    else {
        c->verdict = REPORT_NOISE;
        c->undecided = true;
    }
}

void report_claim_set(struct report_claim *c, enum report_verdict v, const char *text,
                      const char *rule, const char *fmt, ...)
{
    memset(c, 0, sizeof *c);
    snprintf(c->claim, sizeof c->claim, "%s", text);
    snprintf(c->rule, sizeof c->rule, "%s", rule);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->measured, sizeof c->measured, fmt, ap);
    va_end(ap);
    c->verdict = v;
}
