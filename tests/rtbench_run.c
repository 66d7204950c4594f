/* The command-line tests' rtbench runner: see rtbench_run.h. */
#include "tests/rtbench_run.h"

#include <criterion/criterion.h>

#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

/* The binary: $RTBENCH, or build/rtbench from the top of the tree. */
static const char *rtbench_path(void)
{
    const char *p = getenv("RTBENCH");
    return p ? p : "build/rtbench";
}

int rtbench_run(const char *args, char *out, size_t out_size, char *err, size_t err_size)
{
    char errfile[] = "/tmp/rtbench-test-err-XXXXXX";
    int fd = mkstemp(errfile);
    cr_assert(fd >= 0);
    close(fd);
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%s %s 2>%s", rtbench_path(), args, errfile);
    FILE *p = popen(cmd, "r");
    cr_assert_not_null(p);
    size_t n = fread(out, 1, out_size - 1, p);
    out[n] = '\0';
    int status = pclose(p);
    FILE *f = fopen(errfile, "r");
    n = f ? fread(err, 1, err_size - 1, f) : 0;
    err[n] = '\0';
    if (f)
        fclose(f);
    unlink(errfile);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
