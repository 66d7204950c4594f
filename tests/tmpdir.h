/* Fresh temporary folders for tests that write files: make one, name files
 * in it, remove it with everything in it. Each helper fails the calling test
 * (a Criterion assertion) when it cannot do its job. */
#ifndef CELLRT_TESTS_TMPDIR_H
#define CELLRT_TESTS_TMPDIR_H

#include <stddef.h>

/* A fresh empty folder /tmp/cellrt-test-<tag>-XXXXXX, its path in out. */
void tmpdir_make(char *out, size_t size, const char *tag);

/* The path dir/name in out; fails the test if it does not fit. */
void tmpdir_path(char *out, size_t size, const char *dir, const char *name);

/* Removes dir and everything in it (errors are ignored). */
void tmpdir_remove(const char *dir);

#endif
