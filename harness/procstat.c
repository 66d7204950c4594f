/* The kernel's share of a stretch of work: see procstat.h. */
#include "harness/procstat.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <limits.h>
#include <stddef.h>
#include <spawn.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "harness/options.h"
#include "tracers/tracer.h"

extern char **environ;

static double proc_now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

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

/* The number at key of j, or fallback when absent or null. */
static double json_number(const cJSON *j, const char *key, double fallback)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(j, key);
    return cJSON_IsNumber(x) ? x->valuedouble : fallback;
}

enum err_status proc_self_exe(char *out, size_t size, struct err *e)
{
    ssize_t len = readlink("/proc/self/exe", out, size - 1);
    if (len <= 0 || (size_t)len >= size - 1)
        return err_set(e, ERR_IO, "cannot find rtbench itself (/proc/self/exe)");
    out[len] = '\0';
    return ERR_OK;
}

enum err_status proc_run_json(char *const argv[], cJSON **out, struct err *e)
{
    *out = NULL;
    if (!argv[0])
        return err_set(e, ERR_LIMIT, "a child's command line overflowed (%d words)",
                       PROC_MAX_ARGS);
    int fd[2];
    if (pipe2(fd, O_CLOEXEC) != 0)
        return err_set(e, ERR_IO, "%s: no pipe", argv[0]);
    posix_spawn_file_actions_t actions;
    pid_t pid = -1;
    int rc = posix_spawn_file_actions_init(&actions);
    if (rc == 0) {
        /* dup2 clears close-on-exec on the copy: the child's stdout is the pipe. */
        rc = posix_spawn_file_actions_adddup2(&actions, fd[1], STDOUT_FILENO);
        if (rc == 0)
            rc = posix_spawn(&pid, argv[0], &actions, NULL, argv, environ);
        posix_spawn_file_actions_destroy(&actions);
    }
    close(fd[1]);
    if (rc != 0) {
        close(fd[0]);
        return err_set(e, ERR_IO, "cannot start %s", argv[0]);
    }
    /* Read until the child closes its output, it prints more than any
     * result does, or PROC_CHILD_SECONDS pass: the last two kill it. */
    size_t got_bytes = 0, cap = 1 << 16;
    char *text = malloc(cap);
    const char *killed_why = NULL;
    double deadline = proc_now_s() + PROC_CHILD_SECONDS;
    while (text) {
        struct pollfd pf = {.fd = fd[0], .events = POLLIN};
        double left = deadline - proc_now_s();
        int ready = left > 0 ? poll(&pf, 1, (int)(left * 1e3) + 1) : 0;
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready == 0) {
            killed_why = "it ran past the time limit";
            break;
        }
        ssize_t got = ready < 0 ? -1 : read(fd[0], text + got_bytes, cap - got_bytes - 1);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            break;
        got_bytes += (size_t)got;
        if (got_bytes + 1 == cap) {
            if (cap >= PROC_MAX_OUTPUT) {
                killed_why = "it printed more than any result does";
                break;
            }
            char *more = realloc(text, 2 * cap);
            if (!more) {
                free(text);
                text = NULL;
                break;
            }
            text = more;
            cap *= 2;
        }
    }
    if (killed_why || !text)
        kill(pid, SIGKILL);
    close(fd[0]);
    int status = 0;
    pid_t w;
    while ((w = waitpid(pid, &status, 0)) < 0 && errno == EINTR)
        ;
    if (!text)
        return err_set(e, ERR_NOMEM, "%s: out of memory for its output", argv[0]);
    text[got_bytes] = '\0';
    if (killed_why || w != pid) {
        free(text);
        return err_set(e, ERR_IO, "%s %s: %s", argv[0], argv[1] ? argv[1] : "",
                       killed_why ? killed_why : "its exit status could not be read");
    }
    bool exited = WIFEXITED(status);
    int code = exited ? WEXITSTATUS(status) : -1;
    const char *end = NULL;
    *out = exited && code == 0 ? cJSON_ParseWithOpts(text, &end, 1) : NULL;
    free(text);
    if (*out && !cJSON_IsObject(*out)) {
        cJSON_Delete(*out);
        *out = NULL;
    }
    if (*out)
        return ERR_OK;
    if (!exited)
        return err_set(e, ERR_IO, "%s %s was killed by signal %d", argv[0], argv[1] ? argv[1] : "",
                       WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    return err_set(e, ERR_IO, "%s %s %s", argv[0], argv[1] ? argv[1] : "",
                   code ? "failed (non-zero exit)" : "printed no JSON object");
}

void proc_args_add(struct proc_args *a, const char *arg)
{
    if (a->n + 1 < PROC_MAX_ARGS && !a->overflow) {
        a->argv[a->n++] = (char *)arg;
        a->argv[a->n] = NULL;
    } else {
        /* An empty command line: proc_run_json refuses it, naming why. */
        a->overflow = true;
        a->argv[0] = NULL;
    }
}

void proc_args_desc(struct proc_args *a, const struct tracer_desc *desc, const char *tracer)
{
    const char *words[PROC_MAX_ARGS];
    unsigned used = 0;
    unsigned n = options_desc_words(desc, tracer, words, PROC_MAX_ARGS, a->num + a->nv,
                                    PROC_MAX_NUMBERS - a->nv, &used);
    a->nv += used;
    if (n > PROC_MAX_ARGS) {
        a->overflow = true;
        a->argv[0] = NULL;
        return;
    }
    for (unsigned k = 0; k < n; k++)
        proc_args_add(a, words[k]);
}

enum err_status proc_cold_build(const char *scene_spec, const char *tracer,
                                const struct tracer_desc *desc, struct cold_build *out,
                                struct err *e)
{
    *out = (struct cold_build){-1.0, -1.0, -1.0};
    char exe[PATH_MAX];
    enum err_status st = proc_self_exe(exe, sizeof exe, e);
    if (st != ERR_OK)
        return st;
    struct proc_args a = {.n = 0};
    const char *head[] = {exe, "render", "--scene", scene_spec, "--tracer", tracer,
                          "--workers", "1", "--width", "8", "--height", "8", "--json"};
    for (size_t k = 0; k < sizeof head / sizeof head[0]; k++)
        proc_args_add(&a, head[k]);
    proc_args_desc(&a, desc, tracer);
    cJSON *j;
    st = proc_run_json(a.argv, &j, e);
    if (st != ERR_OK) {
        err_prefix(e, "cold build of %s over '%s' in a fresh process: ", tracer, scene_spec);
        return st;
    }
    out->build_ms = json_number(j, "build_ms", -1.0);
    out->kernel_ms = json_number(j, "build_kernel_ms", -1.0);
    out->peak_bytes = json_number(j, "build_peak_bytes", -1.0);
    cJSON_Delete(j);
    return out->build_ms >= 0 ? ERR_OK
                              : err_set(e, ERR_IO, "cold build of %s: no build_ms in its JSON",
                                        tracer);
}
