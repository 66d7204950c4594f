/* Where rtbench writes: checks made before a run starts, so that an --out
 * that cannot be written fails at once with exit status 2 instead of after
 * the render, and the temporary files every output is written through. */
#ifndef CELLRT_OUTPATH_H
#define CELLRT_OUTPATH_H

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

/* Creates a new, empty file beside path, named ".<name>.tmp-<pid>-<n><ext>"
 * (hidden, path's extension kept, so whatever picks a format by the name
 * is not confused), with O_CREAT | O_EXCL | O_NOFOLLOW: never an existing
 * file or a planted link. Its name goes to tmp. Returns the descriptor, or
 * -1 with errno set. */
int outpath_temp(const char *path, char *tmp, size_t size);

#ifdef __cplusplus
}
#endif

#endif
