/* The kernel's share of a stretch of work: see procstat.h. */
#include "harness/procstat.h"

#include <stdio.h>
#include <string.h>
#include <sys/resource.h>

static double sys_ms_now(void)
{
    struct rusage u;
    if (getrusage(RUSAGE_SELF, &u) != 0)
        return -1.0;
    return (double)u.ru_stime.tv_sec * 1e3 + (double)u.ru_stime.tv_usec * 1e-3;
}

/* A "Name:   N kB" line of /proc/self/status, in bytes, or -1. */
static int64_t status_bytes(const char *name)
{
    FILE *fp = fopen("/proc/self/status", "r");
    if (!fp)
        return -1;
    char line[256];
    long long kb = -1;
    size_t n = strlen(name);
    while (fgets(line, sizeof line, fp))
        if (!strncmp(line, name, n) && line[n] == ':' && sscanf(line + n + 1, "%lld", &kb) == 1)
            break;
    fclose(fp);
    return kb < 0 ? -1 : (int64_t)kb * 1024;
}

void proc_mark_begin(struct proc_mark *m)
{
    /* "5" resets the peak resident size to the current (Linux 4.0 on). */
    FILE *fp = fopen("/proc/self/clear_refs", "w");
    m->peak_reset = fp && fputs("5", fp) >= 0;
    if (fp && fclose(fp) != 0)
        m->peak_reset = 0;
    m->rss_bytes = status_bytes("VmRSS");
    m->sys_ms = sys_ms_now();
}

double proc_stretch_kernel_ms(const struct proc_mark *m)
{
    double now = sys_ms_now();
    return m->sys_ms < 0 || now < 0 ? -1.0 : now - m->sys_ms;
}

int64_t proc_stretch_peak(const struct proc_mark *m)
{
    int64_t peak = m->peak_reset && m->rss_bytes >= 0 ? status_bytes("VmHWM") : -1;
    return peak < 0 ? -1 : peak > m->rss_bytes ? peak - m->rss_bytes : 0;
}
