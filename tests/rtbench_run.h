/* Runs build/rtbench as a user runs it, for the command-line tests: make test
 * sets RTBENCH to the binary's path. */
#ifndef CELLRT_TESTS_RTBENCH_RUN_H
#define CELLRT_TESTS_RTBENCH_RUN_H

#include <stddef.h>

/* Runs rtbench with args (split by the shell); returns its exit status (-1
 * if it did not exit), its stdout in out and its stderr in err, each
 * truncated to its buffer and NUL-terminated. */
int rtbench_run(const char *args, char *out, size_t out_size, char *err, size_t err_size);

#endif
