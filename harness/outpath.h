/* Where rtbench writes: checks made before a run starts, so that an --out
 * that cannot be written fails at once with exit status 2 instead of after
 * the render, and the temporary files every output is written through. */
#ifndef CELLRT_OUTPATH_H
#define CELLRT_OUTPATH_H

#include <stdbool.h>
#include <stddef.h>

#include "cell/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A file rtbench will write at path (named by option, "--out", in
 * messages): its folder must exist and be writable, and path must not be
 * a folder, a FIFO, a device or a symbolic link. A link is refused rather
 * than followed: a file is written by renaming a finished temporary over
 * it, which would replace the link, not its target. ERR_USAGE otherwise. */
enum err_status outpath_check_file(const char *option, const char *path, struct err *e);

/* A folder rtbench will create if missing and write into: an existing one
 * must be a writable folder (a link to one is fine), a missing one must be
 * creatable (its nearest existing ancestor a writable folder). */
enum err_status outpath_check_folder(const char *option, const char *path, struct err *e);

/* Creates the file name for writing if nothing, file or link, is there:
 * O_CREAT | O_EXCL | O_NOFOLLOW. Returns the descriptor or -1 (errno). */
int outpath_create_new(const char *name);

/* Creates a new, empty file beside path, named ".<name>.tmp-<pid>-<n><ext>"
 * (hidden, path's extension kept, so whatever picks a format by the name
 * is not confused) with outpath_create_new, for a writer that keeps the
 * descriptor. Its name goes to tmp. Returns the descriptor, or -1 (errno). */
int outpath_temp(const char *path, char *tmp, size_t size);

/* For a writer that opens its output by name itself (OpenImageIO,
 * gnuplot), where a file created beside path could be swapped for a link
 * before it is reopened: a new private folder beside path,
 * ".<name>.tmp-XXXXXX" (mode 0700: nobody else can put anything in it),
 * into dir, and the file to write in it (path's own name) into file.
 * Returns false with errno set. */
bool outpath_temp_folder(const char *path, char *dir, size_t dir_size, char *file,
                         size_t file_size);

/* Renames file (in dir, from outpath_temp_folder) over path and removes
 * dir. Returns 0, or -1 with errno set (both are removed then). */
int outpath_publish(const char *file, const char *dir, const char *path);

/* Removes file and its folder dir (after a failure). */
void outpath_discard(const char *file, const char *dir);

#ifdef __cplusplus
}
#endif

#endif
