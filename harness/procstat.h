/* What the kernel did for the process over a stretch of work (a build):
 * the CPU time it spent for the process (mostly providing and clearing
 * fresh pages, on a build) and the most memory the stretch added to the
 * process. Linux only (getrusage, /proc/self); where a figure cannot be
 * read it is reported as unknown (negative), never guessed. */
#ifndef CELLRT_HARNESS_PROCSTAT_H
#define CELLRT_HARNESS_PROCSTAT_H

#include <cjson/cJSON.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cell/err.h"

struct proc_mark {
    double sys_ms;      /* the process's kernel CPU time so far (all threads) */
    int64_t rss_bytes;  /* resident bytes at the mark, or -1 */
    int peak_reset;     /* the peak (VmHWM) was reset to the resident bytes at the mark */
};

/* Marks the start of a stretch; resets the process's resident peak
 * (/proc/self/clear_refs), so proc_stretch_peak() reads this stretch's. */
void proc_mark_begin(struct proc_mark *m);

/* Kernel CPU milliseconds since the mark, or -1. */
double proc_stretch_kernel_ms(const struct proc_mark *m);

/* The most bytes resident during the stretch beyond those at the mark, or
 * -1 if the peak could not be reset or read. */
int64_t proc_stretch_peak(const struct proc_mark *m);

/* The path of this program (/proc/self/exe). */
enum err_status proc_self_exe(char *out, size_t size, struct err *e);

/* Runs argv (argv[0] a path, NULL-terminated) in a child process and parses
 * what it prints as one JSON object into *out (the caller frees it). An
 * error names the program and whether it could not start, failed (exit
 * status), was killed, or printed no JSON object. A child that runs past
 * PROC_CHILD_SECONDS or prints more than PROC_MAX_OUTPUT bytes is killed. */
#define PROC_CHILD_SECONDS 900.0
#define PROC_MAX_OUTPUT ((size_t)64 << 20)
enum err_status proc_run_json(char *const argv[], cJSON **out, struct err *e);

/* A child's command line, built up argument by argument (NULL-terminated;
 * one argument too many empties it, which proc_run_json refuses). */
#define PROC_MAX_ARGS 64
#define PROC_MAX_NUMBERS 8
struct proc_args {
    char *argv[PROC_MAX_ARGS];
    unsigned n, nv;
    bool overflow;                  /* an argument did not fit: argv is emptied */
    char num[PROC_MAX_NUMBERS][32]; /* room for the numbers in argv */
};

/* Appends one argument (kept by pointer: it must outlive the args). */
void proc_args_add(struct proc_args *a, const char *arg);

/* Appends the options that give desc's tracer options, switches and build
 * threads to tracer on the command line (options_desc_words: those it
 * honours), so a child builds and traces as this process would. */
struct tracer_desc;
void proc_args_desc(struct proc_args *a, const struct tracer_desc *desc, const char *tracer);

/* A build in a fresh process, as a user's first build meets the machine:
 * rtbench itself (/proc/self/exe) renders a tiny image of scene_spec with
 * tracer, built under desc (its tracer options and build threads), and
 * reports its build. */
struct cold_build {
    double build_ms;   /* the build's wall time */
    double kernel_ms;  /* the kernel's part of it; -1 if unknown */
    double peak_bytes; /* the most bytes it added to the fresh process; -1 if unknown */
};

/* Runs the cold build; an error names what failed (the child's exit, its
 * output). */
enum err_status proc_cold_build(const char *scene_spec, const char *tracer,
                                const struct tracer_desc *desc, struct cold_build *out,
                                struct err *e);

#endif
