/* Result files (harness/results.c, harness/outpath.c): written through a
 * temporary that is always a new file, never through a link someone
 * planted where the temporary would go; and gnuplot scripts that never
 * hold a path from the command line, so that a results folder named like
 * gnuplot code runs nothing and one named "bob's results" works. */
#include <criterion/criterion.h>

#include <cjson/cJSON.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "harness/outpath.h"
#include "harness/results.h"
#include "tests/rtbench_run.h"
#include "tests/tmpdir.h"

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* results_open used to write "<file>.tmp<pid>" with fopen, which follows
 * a link planted under that predictable name: the link's target was
 * overwritten and then replaced. (A regression test of that name; that no
 * temporary is ever opened through a link is the next test's.) */
Test(results, a_planted_link_is_never_written_through)
{
    char dir[64], victim[128], planted[256], name[] = "out.json";
    tmpdir_make(dir, sizeof dir, "results");
    tmpdir_path(victim, sizeof victim, dir, "victim");
    FILE *f = fopen(victim, "wb");
    cr_assert_not_null(f);
    fputs("precious", f);
    fclose(f);
    snprintf(planted, sizeof planted, "%s/%s.tmp%ld", dir, name, (long)getpid());
    cr_assert_eq(symlink(victim, planted), 0);
    cJSON *j = cJSON_CreateObject();
    cJSON_AddNumberToObject(j, "answer", 42);
    struct err e = {0};
    cr_assert_eq(results_json_write(dir, name, j, &e), ERR_OK, "%s", e.msg);
    cJSON_Delete(j);
    cr_assert_eq(file_size(victim), 8, "the link's target was written");
    char out[128];
    tmpdir_path(out, sizeof out, dir, name);
    cr_assert_gt(file_size(out), 8);
    tmpdir_remove(dir);
}

/* What every temporary is created by refuses a name in use: a planted link
 * (whose target stays untouched) or an existing file. */
Test(results, a_new_file_is_never_an_existing_file_or_a_link)
{
    char dir[64], victim[128], link[128], file[128];
    tmpdir_make(dir, sizeof dir, "results");
    tmpdir_path(victim, sizeof victim, dir, "victim");
    tmpdir_path(link, sizeof link, dir, "link");
    tmpdir_path(file, sizeof file, dir, "file");
    FILE *f = fopen(victim, "wb");
    cr_assert_not_null(f);
    fputs("precious", f);
    fclose(f);
    cr_assert_eq(symlink(victim, link), 0);
    cr_assert_eq(outpath_create_new(link), -1, "a planted link was opened");
    cr_assert_eq(errno, EEXIST);
    /* A dangling link too: O_CREAT would otherwise create its target. */
    char dangling[128], target[128];
    tmpdir_path(dangling, sizeof dangling, dir, "dangling");
    tmpdir_path(target, sizeof target, dir, "made-through-the-link");
    cr_assert_eq(symlink(target, dangling), 0);
    cr_assert_eq(outpath_create_new(dangling), -1);
    cr_assert_eq(access(target, F_OK), -1, "the link's target was created");
    cr_assert_eq(outpath_create_new(victim), -1, "an existing file was opened");
    cr_assert_eq(file_size(victim), 8);
    int fd = outpath_create_new(file);
    cr_assert_geq(fd, 0, "%s", strerror(errno));
    close(fd);
    /* A private folder for writers that reopen by name: made fresh, 0700. */
    char tdir[256], tfile[512];
    cr_assert(outpath_temp_folder(victim, tdir, sizeof tdir, tfile, sizeof tfile));
    struct stat st;
    cr_assert_eq(lstat(tdir, &st), 0);
    cr_assert(S_ISDIR(st.st_mode) && (st.st_mode & 0777) == 0700, "mode %o", st.st_mode);
    f = fopen(tfile, "wb");
    cr_assert_not_null(f);
    fputs("new content", f);
    fclose(f);
    cr_assert_eq(outpath_publish(tfile, tdir, victim), 0);
    cr_assert_eq(file_size(victim), 11);
    cr_assert_eq(access(tdir, F_OK), -1, "the private folder was left behind");
    tmpdir_remove(dir);
}

/* Temporaries are new files (O_EXCL): a name in use, file or link, is
 * never opened. Many in a row are all distinct and all regular files. */
Test(results, temporaries_are_new_files_beside_their_target)
{
    char dir[64], target[128];
    tmpdir_make(dir, sizeof dir, "results");
    tmpdir_path(target, sizeof target, dir, "plot.png");
    enum { N = 200 };
    static char names[N][512];
    for (int i = 0; i < N; i++) {
        int fd = outpath_temp(target, names[i], sizeof names[i]);
        cr_assert_geq(fd, 0, "temporary %d: %s", i, strerror(errno));
        close(fd);
        struct stat st;
        cr_assert_eq(lstat(names[i], &st), 0);
        cr_assert(S_ISREG(st.st_mode) && st.st_size == 0);
        cr_assert_eq(strncmp(names[i], dir, strlen(dir)), 0, "%s is not beside %s", names[i],
                     target);
        size_t n = strlen(names[i]);
        cr_assert(n > 4 && strcmp(names[i] + n - 4, ".png") == 0, "%s lost the extension",
                  names[i]);
        for (int k = 0; k < i; k++)
            cr_assert_str_neq(names[i], names[k]);
    }
    tmpdir_remove(dir);
}

/* The generated .gp files named the --out folder inside single quotes, so
 * a folder called q'.system('touch X').' ran a command and one called
 * "bob's results" broke the plots. Now gnuplot runs in the folder and the
 * scripts name files relative to it. */
Test(results, folder_names_never_reach_gnuplot, .timeout = 120)
{
    char dir[64];
    tmpdir_make(dir, sizeof dir, "results");
    static const char *const names[] = {"q'.system('touch INJECTED').'", "bob's results"};
    static char out[1 << 16], err[1 << 16];
    for (size_t i = 0; i < 2; i++) {
        char args[512], png[512];
        snprintf(args, sizeof args, "figures --quick --only fig5 --out \"%s/%s\"", dir,
                 names[i]);
        int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
        cr_assert_eq(rc, 0, "rtbench %s: exit %d: %s", args, rc, err);
        snprintf(png, sizeof png, "%s/%s/fig5_rays_per_depth.png", dir, names[i]);
        cr_assert_gt(file_size(png), 1000, "%s was not plotted", png);
        char gp[512];
        snprintf(gp, sizeof gp, "%s/%s/fig5_rays_per_depth.gp", dir, names[i]);
        FILE *f = fopen(gp, "rb");
        cr_assert_not_null(f);
        static char text[1 << 16];
        size_t n = fread(text, 1, sizeof text - 1, f);
        text[n] = '\0';
        fclose(f);
        cr_assert_null(strstr(text, names[i]), "the script names the folder: %s", gp);
        cr_assert_null(strstr(text, dir), "the script names the folder: %s", gp);
    }
    /* gnuplot runs in the results folder, so that is where a command the
     * name smuggled in would have made its file; or where rtbench ran, or
     * beside the folder. */
    char injected[512];
    const char *places[] = {".", dir, NULL};
    char inside[512];
    snprintf(inside, sizeof inside, "%s/%s", dir, names[0]);
    places[2] = inside;
    for (int i = 0; i < 3; i++) {
        snprintf(injected, sizeof injected, "%s/INJECTED", places[i]);
        cr_assert_eq(access(injected, F_OK), -1, "gnuplot ran the folder name as code: %s",
                     injected);
    }
    tmpdir_remove(dir);
}
