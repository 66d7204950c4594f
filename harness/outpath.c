/* Where rtbench writes: see outpath.h. */
#include "harness/outpath.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

/* Names a temporary is tried under before giving up (a clash is a retry). */
#define TEMP_ATTEMPTS 64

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

int outpath_temp(const char *path, char *tmp, size_t size)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    const char *dot = strrchr(base, '.');
    const int dir_len = slash ? (int)(slash - path + 1) : 0;
    const int stem_len = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
    const char *ext = dot && dot != base ? dot : "";
    for (int attempt = 0; attempt < TEMP_ATTEMPTS; attempt++) {
        uint32_t r = 0;
        if (getrandom(&r, sizeof r, GRND_NONBLOCK) != (ssize_t)sizeof r)
            r = (uint32_t)attempt * 2654435761u ^ (uint32_t)getpid();
        int n = snprintf(tmp, size, "%.*s.%.*s.tmp-%ld-%08x%s", dir_len, path, stem_len, base,
                         (long)getpid(), r, ext);
        if (n < 0 || (size_t)n >= size) {
            errno = ENAMETOOLONG;
            return -1;
        }
        int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    errno = EEXIST;
    return -1;
}
