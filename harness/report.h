/* results/REPORT.md: one section per figure that sets the paper's claim
 * beside what was measured here, with a verdict computed from the numbers.
 *
 * Each figure writes its own section to DIR/report/NAME.md when it runs, so
 * `rtbench figures --only fig8` replaces the Fig. 8 section and keeps the
 * others; report_assemble() then joins a header (machine, compiler, flags,
 * commit, what is modelled), a summary of the verdicts and every section
 * into DIR/REPORT.md. Verdicts are never written by hand: each claim gets a
 * rule in code (harness/judge.c), and the rule, the numbers and the
 * outcome are printed side by side. Each section also leaves its claims as
 * data in DIR/report/NAME.json, which report_assemble() joins into
 * DIR/verdicts.json. */
#ifndef CELLRT_REPORT_H
#define CELLRT_REPORT_H

#include <cjson/cJSON.h>
#include <stdio.h>

#include <stdbool.h>
#include <stdint.h>

#include "cell/err.h"
#include "harness/paired.h"
#include "harness/results.h"

/* The outcome of a claim's rule. */
enum report_verdict {
    REPORT_HOLDS,
    REPORT_PARTLY,
    REPORT_NOT,        /* does not hold on this CPU */
    REPORT_UNMEASURED, /* this run did not measure what the rule needs */
    REPORT_NOISE,      /* inconclusive: the interval of the number the rule decides on
                          straddles its threshold, and rounds ran out */
};

/* "holds", "holds partly", "does not hold on this CPU", "not measured",
 * "inconclusive". */
const char *report_verdict_text(enum report_verdict v);

/* One claim of the paper, its rule, what was measured and the outcome. */
struct report_claim {
    char claim[256];     /* the statement, shortened */
    char rule[320];      /* the rule in words, with its thresholds */
    char measured[400];  /* the numbers the rule read */
    enum report_verdict verdict;
    char mechanism[400]; /* why, from counters or build phases, where the claim does not hold
                            or holds only partly ("" if no count explains it) */
    bool timed;          /* decided on per-round timings: est is its estimate */
    struct estimate est; /* the per-round statistic the rule decides on */
    double threshold;    /* the threshold it was held against */
    bool undecided;      /* an interval straddles a threshold: more rounds may decide it */
    uint64_t points;     /* bits of the timed points it reads (figures_decide adds rounds) */
    bool under_load;     /* other processes held a core during its rounds */
};

/* Fills *c: the claim, its rule, the numbers it read (printf-style) and its verdict. */
void report_claim_set(struct report_claim *c, enum report_verdict v, const char *text,
                      const char *rule, const char *fmt, ...) __attribute__((format(printf, 5, 6)));

/* The verdict of a claim whose rule came out as test t: holds, holds
 * partly (where partly says the weaker test held), does not hold, or, with
 * t undecided, inconclusive and marked undecided. */
void report_claim_decide(struct report_claim *c, enum tri holds, enum tri partly);

/* The claim as data: {claim, rule, measured, verdict, interval, ...}. */
cJSON *report_claim_json(const struct report_claim *c);

/* The section verdict from its claims: holds if every decided claim holds,
 * does not hold if none holds even partly, otherwise holds partly;
 * unmeasured and inconclusive claims are left out (if all are: inconclusive
 * when any was, else unmeasured). */
enum report_verdict report_combine(const struct report_claim *c, unsigned n);

/* A section being written (a results file, so nothing is half-written). */
struct report_section {
    struct results_file rf;
    FILE *f;      /* rf.f */
    char dir[1100], name[64], title[160];
    cJSON *claims; /* what report_claims wrote, for NAME.json */
    char verdict[96];
};

/* Opens DIR/report/NAME.md and writes its heading and the line saying which
 * run produced it (run_line: image size, workers, repeats, ...). */
enum err_status report_begin(struct report_section *s, const char *dir, const char *name,
                             const char *title, const char *run_line, struct err *e);

/* The paper's words, quoted, with the section they are from. */
void report_quote(struct report_section *s, const char *where, const char *quote);

/* A markdown image link (path relative to REPORT.md). */
void report_image(struct report_section *s, const char *path, const char *alt);

/* The claims as a table (with each timed claim's interval and rounds, and
 * each mechanism), then the section verdict in bold with why. The verdict
 * is also left in a comment the assembler reads for the summary, and the
 * claims as data for NAME.json. */
void report_claims(struct report_section *s, const struct report_claim *c, unsigned n,
                   const char *why);

/* Lists the data files of the section. */
void report_files(struct report_section *s, const char *const *files, unsigned n);

/* Closes the section (renames it into place) and writes NAME.json. */
enum err_status report_end(struct report_section *s, struct err *e);

/* Drops the section (after a failure: the old one, if any, stays). */
void report_abandon(struct report_section *s);

/* One section of the report in the assembled order. */
struct report_entry {
    const char *name;  /* file stem under report/ and --only name */
    const char *title; /* shown when the section has not been made yet */
};

/* Writes DIR/REPORT.md: header_md, a summary table of the sections'
 * verdicts, then each section (or a line saying how to make it); and
 * DIR/verdicts.json: every section's claims as data. */
enum err_status report_assemble(const char *dir, const char *header_md,
                                const struct report_entry *entries, unsigned n, struct err *e);

#endif
