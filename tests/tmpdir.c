/* Temporary folders of the tests: see tmpdir.h. */
#include "tests/tmpdir.h"

#include <criterion/criterion.h>

#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

void tmpdir_make(char *out, size_t size, const char *tag)
{
    snprintf(out, size, "/tmp/cellrt-test-%s-XXXXXX", tag);
    cr_assert_not_null(mkdtemp(out), "mkdtemp failed");
}

void tmpdir_path(char *out, size_t size, const char *dir, const char *name)
{
    int n = snprintf(out, size, "%s/%s", dir, name);
    cr_assert(n > 0 && (size_t)n < size);
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    return remove(path);
}

void tmpdir_remove(const char *dir) { nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS); }
