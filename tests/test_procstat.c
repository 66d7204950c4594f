/* Children run for their JSON (harness/procstat.c): what proc_run_json
 * accepts (one JSON object on stdout, exit 0) and how it names each way a
 * child can fail, so a figure built on it says what went wrong instead of
 * reading garbage; and a command line too long for its room is refused,
 * not cut short. */
#include <criterion/criterion.h>

#include <string.h>

#include "harness/procstat.h"

/* Runs /bin/sh -c script; the error text in e, the JSON in *j. */
static enum err_status sh(const char *script, cJSON **j, struct err *e)
{
    char *argv[] = {"/bin/sh", "-c", (char *)script, NULL};
    memset(e, 0, sizeof *e);
    return proc_run_json(argv, j, e);
}

Test(procstat, a_child_s_json_object_is_read)
{
    cJSON *j;
    struct err e;
    cr_assert_eq(sh("echo '{\"render_ms\": 12.5}'", &j, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(cJSON_GetObjectItem(j, "render_ms")->valuedouble, 12.5);
    cJSON_Delete(j);
}

Test(procstat, every_failing_child_is_named_and_gives_no_json)
{
    static const struct {
        const char *script, *words;
    } cases[] = {
        {"echo '{\"a\": 1}'; exit 3", "non-zero exit"},
        {"echo '[1, 2]'", "no JSON object"},
        {"echo '{\"a\": 1} trailing'", "no JSON object"},
        {"echo 'not json'", "no JSON object"},
        {"kill -9 $$", "signal 9"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cJSON *j = (cJSON *)&j;
        struct err e;
        cr_assert_neq(sh(cases[i].script, &j, &e), ERR_OK, "%s: accepted", cases[i].script);
        cr_assert_null(j, "%s: no JSON on failure", cases[i].script);
        cr_assert(strstr(e.msg, cases[i].words), "%s: '%s' does not say '%s'", cases[i].script,
                  e.msg, cases[i].words);
        cr_assert(strstr(e.msg, "/bin/sh"), "names the program: %s", e.msg);
    }
    char *argv[] = {"/nonexistent/rtbench", "render", NULL};
    cJSON *j;
    struct err e = {0};
    cr_assert_neq(proc_run_json(argv, &j, &e), ERR_OK);
    cr_assert(strstr(e.msg, "/nonexistent/rtbench"), "%s", e.msg);
}

Test(procstat, a_command_line_that_overflows_is_refused)
{
    struct proc_args a = {.n = 0};
    for (unsigned k = 0; k < PROC_MAX_ARGS + 3; k++)
        proc_args_add(&a, "--x");
    cr_assert(a.overflow);
    cJSON *j;
    struct err e = {0};
    cr_assert_eq(proc_run_json(a.argv, &j, &e), ERR_LIMIT);
    cr_assert(strstr(e.msg, "overflowed"), "%s", e.msg);
}
