/* Where rtbench writes: see outpath.h. */
#include "harness/outpath.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

/* Names a temporary is tried under before giving up (a clash is a retry). */
#define TEMP_ATTEMPTS 64
/* Most bytes of a target's stem and extension kept in a temporary's name. */
#define MAX_STEM 160
#define MAX_EXT 16

/* The folder of path into dir ("." for a bare name). */
static void folder_of(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, size, ".");
    else if (slash == path)
        snprintf(dir, size, "/");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

static enum err_status writable_folder(const char *option, const char *path, const char *dir,
                                       struct err *e)
{
    struct stat st;
    if (stat(dir, &st) != 0)
        return err_set(e, ERR_USAGE, "%s '%s': its folder '%s' does not exist", option, path,
                       dir);
    if (!S_ISDIR(st.st_mode))
        return err_set(e, ERR_USAGE, "%s '%s': '%s' is not a folder", option, path, dir);
    if (access(dir, W_OK | X_OK) != 0)
        return err_set(e, ERR_USAGE, "%s '%s': folder '%s' is not writable: %s", option, path,
                       dir, strerror(errno));
    return ERR_OK;
}

enum err_status outpath_check_file(const char *option, const char *path, struct err *e)
{
    if (!path || !*path)
        return err_set(e, ERR_USAGE, "%s: no file name given", option);
    size_t n = strlen(path);
    if (path[n - 1] == '/')
        return err_set(e, ERR_USAGE, "%s '%s' names a folder, not a file", option, path);
    struct stat st;
    if (lstat(path, &st) == 0) {
        if (S_ISLNK(st.st_mode))
            return err_set(e, ERR_USAGE,
                           "%s '%s' is a symbolic link: rtbench writes a file by renaming a "
                           "finished one over it, which would replace the link, not its target; "
                           "give the target's path",
                           option, path);
        if (S_ISDIR(st.st_mode))
            return err_set(e, ERR_USAGE, "%s '%s' is a folder, not a file", option, path);
        if (!S_ISREG(st.st_mode))
            return err_set(e, ERR_USAGE,
                           "%s '%s' is not a regular file (a FIFO, socket or device)", option,
                           path);
    }
    char dir[4096];
    folder_of(path, dir, sizeof dir);
    return writable_folder(option, path, dir, e);
}

enum err_status outpath_check_folder(const char *option, const char *path, struct err *e)
{
    if (!path || !*path)
        return err_set(e, ERR_USAGE, "%s: no folder given", option);
    char dir[4096];
    if (snprintf(dir, sizeof dir, "%s", path) >= (int)sizeof dir)
        return err_set(e, ERR_USAGE, "%s: folder name too long", option);
    /* The folder itself if it exists, else its nearest existing ancestor. */
    for (;;) {
        struct stat st;
        if (stat(dir, &st) == 0) {
            if (!S_ISDIR(st.st_mode))
                return err_set(e, ERR_USAGE, "%s '%s': '%s' exists and is not a folder", option,
                               path, dir);
            if (access(dir, W_OK | X_OK) != 0)
                return err_set(e, ERR_USAGE, "%s '%s': folder '%s' is not writable: %s", option,
                               path, dir, strerror(errno));
            return ERR_OK;
        }
        if (errno != ENOENT && errno != ENOTDIR) /* ENOTDIR: an ancestor is a file */
            return err_set(e, ERR_USAGE, "%s '%s': '%s': %s", option, path, dir,
                           strerror(errno));
        char *slash = strrchr(dir, '/');
        while (slash && slash > dir && slash[1] == '\0') { /* trailing slashes */
            *slash = '\0';
            slash = strrchr(dir, '/');
        }
        if (!slash)
            snprintf(dir, sizeof dir, ".");
        else if (slash == dir)
            dir[1] = '\0';
        else
            *slash = '\0';
    }
}

int outpath_create_new(const char *name)
{
    return open(name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
}

/* path split for a hidden name beside it: its folder part (with '/'), its
 * stem (at most MAX_STEM bytes, so a temporary's name stays within
 * NAME_MAX) and its extension. */
struct parts {
    int dir_len, stem_len;
    const char *base, *ext;
};

static struct parts split(const char *path)
{
    const char *slash = strrchr(path, '/');
    struct parts p = {.base = slash ? slash + 1 : path};
    const char *dot = strrchr(p.base, '.');
    p.dir_len = slash ? (int)(slash - path + 1) : 0;
    p.stem_len = dot && dot != p.base ? (int)(dot - p.base) : (int)strlen(p.base);
    if (p.stem_len > MAX_STEM)
        p.stem_len = MAX_STEM;
    p.ext = dot && dot != p.base && strlen(dot) <= MAX_EXT ? dot : "";
    return p;
}

int outpath_temp(const char *path, char *tmp, size_t size)
{
    const struct parts p = split(path);
    for (int attempt = 0; attempt < TEMP_ATTEMPTS; attempt++) {
        uint32_t r = 0;
        if (getrandom(&r, sizeof r, GRND_NONBLOCK) != (ssize_t)sizeof r)
            r = (uint32_t)attempt * 2654435761u ^ (uint32_t)getpid();
        int n = snprintf(tmp, size, "%.*s.%.*s.tmp-%ld-%08x%s", p.dir_len, path, p.stem_len,
                         p.base, (long)getpid(), r, p.ext);
        if (n < 0 || (size_t)n >= size) {
            errno = ENAMETOOLONG;
            return -1;
        }
        int fd = outpath_create_new(tmp);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    errno = EEXIST;
    return -1;
}

bool outpath_temp_folder(const char *path, char *dir, size_t dir_size, char *file,
                         size_t file_size)
{
    const struct parts p = split(path);
    int n = snprintf(dir, dir_size, "%.*s.%.*s.tmp-XXXXXX", p.dir_len, path, p.stem_len, p.base);
    if (n < 0 || (size_t)n >= dir_size) {
        errno = ENAMETOOLONG;
        return false;
    }
    if (!mkdtemp(dir))
        return false;
    n = snprintf(file, file_size, "%s/%s", dir, p.base);
    if (n < 0 || (size_t)n >= file_size) {
        rmdir(dir);
        errno = ENAMETOOLONG;
        return false;
    }
    return true;
}

int outpath_publish(const char *file, const char *dir, const char *path)
{
    if (rename(file, path) != 0) {
        int err = errno;
        outpath_discard(file, dir);
        errno = err;
        return -1;
    }
    rmdir(dir);
    return 0;
}

void outpath_discard(const char *file, const char *dir)
{
    unlink(file);
    rmdir(dir);
}
