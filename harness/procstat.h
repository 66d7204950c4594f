/* What the kernel did for the process over a stretch of work (a build):
 * the CPU time it spent for the process (mostly providing and clearing
 * fresh pages, on a build) and the most memory the stretch added to the
 * process. Linux only (getrusage, /proc/self); where a figure cannot be
 * read it is reported as unknown (negative), never guessed. */
#ifndef CELLRT_HARNESS_PROCSTAT_H
#define CELLRT_HARNESS_PROCSTAT_H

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
struct tracer_desc;
enum err_status proc_cold_build(const char *scene_spec, const char *tracer,
                                const struct tracer_desc *desc, struct cold_build *out,
                                struct err *e);

#endif
