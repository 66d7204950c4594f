/* rtbench track and rtbench trend: a per-commit history of the baseline
 * suite, and its plots.
 *
 * track --history FILE RESULT... appends one JSON line per run of the
 * results (baseline.json files or render --json objects) to FILE, keyed by
 * the commit, date and CPU of the binary that made them (their
 * provenance), so several machines can share one history. Render records
 * of one commit, CPU and run key given together are one line with their
 * render times as samples (a suite run by turns with an older binary that
 * has no baseline command). The file is rewritten whole through a
 * temporary, so an interrupted track loses nothing already in it.
 *
 * trend --history FILE --out DIR plots, for the CPU with the most lines
 * (or --cpu-like TEXT), the modelled cycles of each tracer and scene over
 * the commits, and the render time's ratio against Embree with the
 * interval of its median over rounds (harness/paired.h: 95 % from 6
 * rounds on, [min, max] with fewer). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/cli.h"
#include "harness/commands.h"
#include "harness/compare.h"
#include "harness/figures.h"
#include "harness/paired.h"
#include "harness/results.h"
#include "harness/run.h"

#define MAX_RUNS 512
#define MAX_SAMPLES 64

static const char *text_or(const cJSON *j, const char *key, const char *dflt)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(j, key);
    return cJSON_IsString(v) ? v->valuestring : dflt;
}

static double num(const cJSON *j, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(j, key);
    return cJSON_IsNumber(v) ? v->valuedouble : (double)NAN;
}

/* The file at path into *out; a missing file is *out = NULL when missing_ok. */
static enum err_status slurp(const char *path, char **out, bool missing_ok, struct err *e)
{
    *out = results_read_all(path);
    if (*out || (missing_ok && errno == ENOENT))
        return ERR_OK;
    return err_set(e, errno == ENOMEM ? ERR_NOMEM : ERR_INPUT, "%s: cannot read it: %s", path,
                   strerror(errno));
}

/* ---- track ---- */

/* A line being made: the run's key and its samples. */
struct line {
    const cJSON *run;
    const char *commit, *date, *cpu;
    double ms[MAX_SAMPLES], ratio[MAX_SAMPLES];
    unsigned nms, nratio;
};

static void add_samples(const cJSON *run, const char *key, double *v, unsigned *n)
{
    char name[64];
    snprintf(name, sizeof name, "%s_samples", key);
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(run, name), *x;
    if (cJSON_IsArray(a)) {
        cJSON_ArrayForEach(x, a) if (cJSON_IsNumber(x) && *n < MAX_SAMPLES) v[(*n)++] =
            x->valuedouble;
    } else if (!isnan(num(run, key)) && *n < MAX_SAMPLES) {
        v[(*n)++] = num(run, key);
    }
}

static bool same_line(const struct line *l, const cJSON *run, const char *commit, const char *cpu)
{
    return strcmp(l->commit, commit) == 0 && strcmp(l->cpu, cpu) == 0 &&
           compare_mismatch(l->run, run) == NULL;
}

static cJSON *line_json(const struct line *l)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "commit", l->commit);
    cJSON_AddStringToObject(j, "date", l->date);
    cJSON_AddStringToObject(j, "cpu", l->cpu);
    static const char *const keys[] = {"scene", "tracer"};
    for (unsigned i = 0; i < 2; i++)
        cJSON_AddStringToObject(j, keys[i], text_or(l->run, keys[i], "?"));
    static const char *const nums[] = {"width", "height", "depth", "workers", "rays",
                                       "modelled_cycles"};
    for (unsigned i = 0; i < sizeof nums / sizeof nums[0]; i++) {
        double v = num(l->run, nums[i]);
        if (isnan(v))
            cJSON_AddNullToObject(j, nums[i]);
        else
            cJSON_AddNumberToObject(j, nums[i], v);
    }
    /* What the ratio is against: Embree held to an instruction set, or at
     * its widest (null: an older binary, or no limit asked for). */
    const char *isa = text_or(l->run, "embree_max_isa", NULL);
    if (!isa)
        isa = text_or(cJSON_GetObjectItemCaseSensitive(l->run, "options"), "embree_max_isa", NULL);
    cJSON_AddStringToObject(j, "embree_max_isa", isa ? isa : "widest");
    cJSON_AddItemToObject(j, "render_ms", cJSON_CreateDoubleArray(l->ms, (int)l->nms));
    cJSON_AddItemToObject(j, "ratio_vs_embree",
                          cJSON_CreateDoubleArray(l->ratio, (int)l->nratio));
    return j;
}

enum err_status cmd_track(const struct cli *c, struct err *e)
{
    if (!c->history)
        return err_set(e, ERR_USAGE, "track: --history FILE is needed");
    if (c->nargs == 0)
        return err_set(e, ERR_USAGE, "track: give the result files to add");
    static struct line lines[MAX_RUNS];
    unsigned nlines = 0;
    cJSON *roots[CLI_MAX_ARGS] = {0};
    enum err_status st = ERR_OK;
    for (unsigned a = 0; st == ERR_OK && a < c->nargs; a++) {
        char *text = NULL;
        st = slurp(c->args[a], &text, false, e);
        if (st != ERR_OK)
            break;
        roots[a] = cJSON_Parse(text);
        free(text);
        const cJSON *runs[MAX_RUNS];
        unsigned n = roots[a] ? compare_collect(roots[a], runs, MAX_RUNS) : 0;
        if (n == 0) {
            st = err_set(e, ERR_INPUT,
                         "%s: not a result rtbench track reads (baseline.json or the JSON of "
                         "render --json)",
                         c->args[a]);
            break;
        }
        /* The commit and CPU of the binary that made it: the record's own
         * provenance, else the file's. */
        const cJSON *fprov = cJSON_GetObjectItemCaseSensitive(roots[a], "provenance");
        if (cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(runs[0], "row"))) {
            st = err_set(e, ERR_INPUT,
                         "%s: a figure's rows are not tracked (track reads baseline.json or "
                         "the JSON of render --json)",
                         c->args[a]);
            break;
        }
        for (unsigned i = 0; st == ERR_OK && i < n && i < MAX_RUNS; i++) {
            const cJSON *prov = cJSON_GetObjectItemCaseSensitive(runs[i], "provenance");
            if (!prov)
                prov = fprov;
            const char *commit = text_or(prov, "commit", NULL), *cpu = text_or(prov, "cpu", NULL);
            if (!commit || !cpu) {
                st = err_set(e, ERR_INPUT, "%s: a run without the commit and CPU that made it",
                             c->args[a]);
                break;
            }
            struct line *l = NULL;
            for (unsigned k = 0; k < nlines && !l; k++)
                if (same_line(&lines[k], runs[i], commit, cpu))
                    l = &lines[k];
            if (!l) {
                if (nlines == MAX_RUNS) {
                    st = err_set(e, ERR_LIMIT, "track: more than %d runs at once", MAX_RUNS);
                    break;
                }
                l = &lines[nlines++];
                *l = (struct line){.run = runs[i], .commit = commit, .cpu = cpu,
                                   .date = text_or(prov, "date", "")};
            }
            add_samples(runs[i], "render_ms", l->ms, &l->nms);
            add_samples(runs[i], "ratio_vs_embree", l->ratio, &l->nratio);
        }
    }
    /* Render records by turns carry no ratio: pair their rounds with the
     * Embree line of the same commit, CPU and scene, round by round. */
    for (unsigned i = 0; st == ERR_OK && i < nlines; i++) {
        struct line *l = &lines[i];
        if (l->nratio)
            continue;
        for (unsigned k = 0; k < nlines; k++) {
            const struct line *v = &lines[k];
            if (strcmp(text_or(v->run, "tracer", ""), "embree") != 0 ||
                strcmp(v->commit, l->commit) != 0 || strcmp(v->cpu, l->cpu) != 0 ||
                strcmp(text_or(v->run, "scene", ""), text_or(l->run, "scene", "")) != 0)
                continue;
            for (unsigned r = 0; r < l->nms && r < v->nms; r++)
                l->ratio[l->nratio++] = l->ms[r] / v->ms[r];
            break;
        }
    }
    char *old = NULL;
    if (st == ERR_OK)
        st = slurp(c->history, &old, true, e);
    if (st == ERR_OK) {
        char dir[1024], name[256];
        const char *slash = strrchr(c->history, '/');
        snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - c->history) : 1,
                 slash ? c->history : ".");
        snprintf(name, sizeof name, "%s", slash ? slash + 1 : c->history);
        struct results_file rf;
        st = results_open(&rf, dir, name, e);
        if (st == ERR_OK) {
            if (old)
                fputs(old, rf.f);
            if (old && *old && old[strlen(old) - 1] != '\n')
                fputc('\n', rf.f);
            for (unsigned i = 0; i < nlines; i++) {
                cJSON *j = line_json(&lines[i]);
                char *s = cJSON_PrintUnformatted(j);
                if (s)
                    fprintf(rf.f, "%s\n", s);
                free(s);
                cJSON_Delete(j);
            }
            st = results_close(&rf, e);
        }
    }
    if (st == ERR_OK)
        printf("track: %u lines added to %s\n", nlines, c->history);
    free(old);
    for (unsigned a = 0; a < c->nargs; a++)
        cJSON_Delete(roots[a]);
    return st;
}

/* ---- trend ---- */

/* s made safe to put into a gnuplot script (out, at most size bytes): only
 * letters, digits, space and ._+-() are kept, every other byte becomes '_'.
 * A history is a file anyone may hand us, and gnuplot runs what stands
 * between backticks, even inside a quoted string. */
static void gp_safe(char *out, size_t size, const char *s)
{
    size_t n = 0;
    for (; s && *s && n + 1 < size; s++, n++) {
        char ch = *s;
        bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                  strchr(" ._+-()", ch) != NULL;
        out[n] = ok ? ch : '_';
    }
    out[n] = '\0';
}

#define MAX_LINES 8192
#define MAX_COMMITS 256

enum err_status cmd_trend(const struct cli *c, struct err *e)
{
    if (!c->history || !c->out)
        return err_set(e, ERR_USAGE, "trend: --history FILE and --out DIR are needed");
    char *text = NULL;
    enum err_status st = slurp(c->history, &text, false, e);
    if (st != ERR_OK)
        return st;
    static cJSON *line[MAX_LINES];
    unsigned n = 0, lineno = 0;
    for (char *save = NULL, *s = strtok_r(text, "\n", &save); s && st == ERR_OK;
         s = strtok_r(NULL, "\n", &save)) {
        lineno++;
        if (n == MAX_LINES) {
            st = err_set(e, ERR_LIMIT, "%s: more than %d lines", c->history, MAX_LINES);
            break;
        }
        cJSON *j = cJSON_Parse(s);
        if (!j || !text_or(j, "commit", NULL) || !text_or(j, "cpu", NULL) ||
            !text_or(j, "scene", NULL) || !text_or(j, "tracer", NULL)) {
            cJSON_Delete(j);
            st = err_set(e, ERR_INPUT, "%s:%u: not a line rtbench track writes", c->history,
                         lineno);
            break;
        }
        line[n++] = j;
    }
    free(text);
    if (st == ERR_OK && n == 0)
        st = err_set(e, ERR_INPUT, "%s: no lines", c->history);
    /* The CPU: --cpu-like's, else the one with the most lines. */
    const char *cpu = NULL;
    unsigned best = 0;
    for (unsigned i = 0; st == ERR_OK && i < n; i++) {
        const char *ci = text_or(line[i], "cpu", "");
        if (c->cpu_like && !strstr(ci, c->cpu_like))
            continue;
        unsigned count = 0;
        for (unsigned k = 0; k < n; k++)
            count += strcmp(text_or(line[k], "cpu", ""), ci) == 0;
        if (count > best)
            best = count, cpu = ci;
    }
    if (st == ERR_OK && !cpu)
        st = err_set(e, ERR_INPUT, "%s: no line of a CPU like '%s'", c->history, c->cpu_like);
    /* Commits in the order the history first names them. */
    const char *commit[MAX_COMMITS];
    unsigned ncommit = 0;
    for (unsigned i = 0; st == ERR_OK && i < n; i++) {
        if (strcmp(text_or(line[i], "cpu", ""), cpu) != 0)
            continue;
        const char *ci = text_or(line[i], "commit", "");
        unsigned k = 0;
        while (k < ncommit && strcmp(commit[k], ci) != 0)
            k++;
        if (k == ncommit && ncommit == MAX_COMMITS) {
            st = err_set(e, ERR_LIMIT, "%s: more than %d commits of one CPU", c->history,
                         MAX_COMMITS);
            break;
        }
        if (k == ncommit)
            commit[ncommit++] = ci;
    }
    /* The ratios plotted: against the Embree of the history's last line
     * of this CPU. */
    const char *isa = "widest";
    for (unsigned i = 0; st == ERR_OK && i < n; i++)
        if (strcmp(text_or(line[i], "cpu", ""), cpu) == 0)
            isa = text_or(line[i], "embree_max_isa", "widest");
    struct results_file rf;
    if (st == ERR_OK)
        st = results_mkdir(c->out, e);
    if (st == ERR_OK)
        st = results_csv_open(&rf, c->out, "trend.csv",
                              "commit_index,commit,scene,tracer,series,modelled_cycles,"
                              "render_ms_median,embree_max_isa,ratio_median,ratio_lo,ratio_hi,"
                              "rounds",
                              e);
    /* Series by series, commit by commit, so that each series' points are
     * consecutive rows and gnuplot joins them (a row of another series
     * reads as undefined and breaks a line). A commit tracked twice gives
     * its last line. */
    for (unsigned sc = 0; st == ERR_OK && sc < FIGURES_NSCENES; sc++)
        for (unsigned t = 0; t < FIGURES_NTRACERS; t++)
            for (unsigned k = 0; k < ncommit; k++) {
                const cJSON *j = NULL;
                for (unsigned i = 0; i < n; i++)
                    if (strcmp(text_or(line[i], "cpu", ""), cpu) == 0 &&
                        strcmp(text_or(line[i], "commit", ""), commit[k]) == 0 &&
                        strcmp(text_or(line[i], "scene", ""), figures_scenes[sc]) == 0 &&
                        strcmp(text_or(line[i], "tracer", ""), figures_tracers[t]) == 0)
                        j = line[i];
                if (!j)
                    continue;
                double ms[MAX_SAMPLES], ratio[MAX_SAMPLES];
                unsigned nms = 0, nr = 0;
                const cJSON *x;
                cJSON_ArrayForEach(x, cJSON_GetObjectItemCaseSensitive(j, "render_ms")) if (
                    cJSON_IsNumber(x) && nms < MAX_SAMPLES) ms[nms++] = x->valuedouble;
                cJSON_ArrayForEach(x, cJSON_GetObjectItemCaseSensitive(j, "ratio_vs_embree")) if (
                    cJSON_IsNumber(x) && nr < MAX_SAMPLES) ratio[nr++] = x->valuedouble;
                struct estimate em = paired_estimate(ms, nms), er = paired_estimate(ratio, nr);
                double cyc = num(j, "modelled_cycles");
                fprintf(rf.f, "%u,%s,%s,%s,%s %s,", k, commit[k], text_or(j, "scene", ""),
                        text_or(j, "tracer", ""), text_or(j, "scene", ""), text_or(j, "tracer", ""));
                if (isnan(cyc) || cyc < 0)
                    fprintf(rf.f, ",");
                else
                    fprintf(rf.f, "%.0f,", cyc);
                /* A ratio against another Embree is not on the same scale: its
                 * columns stay empty, and the CSV says which Embree it was. */
                const char *li = text_or(j, "embree_max_isa", "widest");
                if (strcmp(li, isa) == 0)
                    fprintf(rf.f, "%.4f,%s,%.5f,%.5f,%.5f,%u\n", em.median, li, er.median, er.lo,
                            er.hi, nr);
                else
                    fprintf(rf.f, "%.4f,%s,,,,%u\n", em.median, li, nr);
            }
    if (st == ERR_OK)
        st = results_close(&rf, e);
    /* Two plots: modelled cycles (our three tracers, one line per scene and
     * tracer), and the ratio against Embree with its interval. */
    struct figures_text gp = {0};
    static const char *const ours[] = {"grid", "hgrid", "bih"};
    char cpu_title[128], isa_title[32];
    gp_safe(cpu_title, sizeof cpu_title, cpu);
    gp_safe(isa_title, sizeof isa_title, isa);
    for (unsigned plot = 0; st == ERR_OK && plot < 2; plot++) {
        gp.n = 0;
        if (gp.s)
            gp.s[0] = '\0';
        char title[512];
        if (plot)
            snprintf(title, sizeof title,
                     "render time / Embree single rays held to %s, %s\\nbars: interval of "
                     "the median over rounds (95 %% from 6 rounds, min-max with fewer); "
                     "commits against another Embree left out",
                     isa_title, cpu_title);
        else
            snprintf(title, sizeof title, "modelled Cell cycles (cost model, exact counts), %s",
                     cpu_title);
        /* In double quotes, for the line break; no name holds a double quote. */
        figures_cat(&gp, FIGURES_GP_CSV "set multiplot layout 1,3 title \"%s\" font ',10'\n",
                    title);
        figures_cat(&gp, "set xtics rotate by -45 font ',8' (");
        for (unsigned k = 0; k < ncommit; k++) {
            char tic[16];
            gp_safe(tic, 9, commit[k]);
            figures_cat(&gp, "%s'%s' %u", k ? ", " : "", tic, k);
        }
        figures_cat(&gp, ")\nset xrange [-0.5:%u.5]\nset grid ytics\nset key below font ',9'\n",
                    ncommit ? ncommit - 1 : 0);
        for (unsigned s = 0; s < FIGURES_NSCENES; s++) {
            figures_cat(&gp, "set title '%s'\nset ylabel '%s'\nplot ", figures_scenes[s],
                        plot ? "ratio" : "modelled cycles");
            for (unsigned t = 0; t < 3; t++) {
                char series[64];
                snprintf(series, sizeof series, "%s %s", figures_scenes[s], ours[t]);
                figures_cat(&gp,
                            "%sdatafile using (strcol('series') eq '%s' ? column("
                            "'commit_index') : NaN):%s lc rgb '%s' title '%s'",
                            t ? ", " : "", series,
                            plot ? "'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines"
                                 : "'modelled_cycles' with linespoints",
                            figures_colour(ours[t]), figures_label(ours[t]));
            }
            figures_cat(&gp, "\n");
        }
        figures_cat(&gp, "unset multiplot\n");
        if (gp.failed)
            st = err_set(e, ERR_NOMEM, "out of memory");
        else
            st = results_plot(c->out, plot ? "trend_ratio" : "trend_modelled", "trend.csv",
                              figures_str(&gp), e);
    }
    figures_text_free(&gp);
    if (st == ERR_OK)
        printf("trend: %u commits of %s -> %s/trend_modelled.png, trend_ratio.png, trend.csv\n",
               ncommit, cpu, c->out);
    for (unsigned i = 0; i < n; i++)
        cJSON_Delete(line[i]);
    return st;
}
