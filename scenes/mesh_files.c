/* The files a mesh may make us read: see mesh_files.h. */
#include "scenes/mesh_files.h"

#include <assimp/cfileio.h>

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* path made absolute (from the current folder) with "." and ".." and
 * repeated slashes removed, without looking at the file system; '\\' is
 * read as '/'. Returns false if it does not fit. */
static bool normalise(const char *path, char *out, size_t size)
{
    char buf[2 * PATH_MAX];
    if (path[0] == '/' || path[0] == '\\') {
        if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
            return false;
    } else {
        char cwd[PATH_MAX];
        if (!getcwd(cwd, sizeof cwd) ||
            snprintf(buf, sizeof buf, "%s/%s", cwd, path) >= (int)sizeof buf)
            return false;
    }
    size_t n = 0; /* out holds "/a/b" without a trailing '/' ("" is the root) */
    for (char *p = buf; *p;) {
        while (*p == '/' || *p == '\\')
            p++;
        char *end = p;
        while (*end && *end != '/' && *end != '\\')
            end++;
        size_t len = (size_t)(end - p);
        if (len == 0 || (len == 1 && p[0] == '.')) {
            /* nothing */
        } else if (len == 2 && p[0] == '.' && p[1] == '.') {
            while (n > 0 && out[n - 1] != '/')
                n--;
            if (n > 0)
                n--; /* the '/' before the dropped component */
        } else {
            if (n + 1 + len + 1 > size)
                return false;
            out[n++] = '/';
            memcpy(out + n, p, len);
            n += len;
        }
        p = end;
    }
    out[n] = '\0';
    return true;
}

/* dir with exactly one trailing '/'. */
static bool with_slash(char *dir, size_t size)
{
    size_t n = strlen(dir);
    if (n == 0 || dir[n - 1] != '/') {
        if (n + 2 > size)
            return false;
        dir[n] = '/';
        dir[n + 1] = '\0';
    }
    return true;
}

bool mesh_files_init(struct mesh_files *f, const char *mesh_path, bool allow_outside)
{
    memset(f, 0, sizeof *f);
    f->allow_outside = allow_outside;
    char file[PATH_MAX];
    if (!normalise(mesh_path, file, sizeof file))
        return false;
    char *slash = strrchr(file, '/');
    if (!slash)
        return false;
    slash[1] = '\0';
    snprintf(f->root, sizeof f->root, "%s", file);
    char real[PATH_MAX];
    if (!realpath(mesh_path, f->real_mesh) || !realpath(f->root, real))
        return false;
    snprintf(f->real_root, sizeof f->real_root, "%s", real);
    return with_slash(f->real_root, sizeof f->real_root);
}

bool mesh_files_inside(const struct mesh_files *f, const char *path)
{
    if (f->allow_outside)
        return true;
    char p[PATH_MAX];
    return normalise(path, p, sizeof p) && strncmp(p, f->root, strlen(f->root)) == 0;
}

bool mesh_files_really_inside(const struct mesh_files *f, const char *path)
{
    if (f->allow_outside)
        return true;
    char real[PATH_MAX];
    return realpath(path, real) && strncmp(real, f->real_root, strlen(f->real_root)) == 0;
}

/* Whether path is the mesh file itself (through any link). */
static bool is_mesh(const struct mesh_files *f, const char *path)
{
    char real[PATH_MAX];
    return realpath(path, real) && strcmp(real, f->real_mesh) == 0;
}

int mesh_files_open(const struct mesh_files *f, const char *path)
{
    const bool mesh = is_mesh(f, path);
    if (!mesh && !mesh_files_inside(f, path))
        return -1;
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        return -1;
    struct stat st;
    int flags = fcntl(fd, F_GETFL);
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || flags < 0 ||
        fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0 ||
        !(mesh || mesh_files_really_inside(f, path))) {
        close(fd);
        return -1;
    }
    return fd;
}

/* ---- the Assimp file system ---- */

static size_t io_read(struct aiFile *file, char *buf, size_t size, size_t count)
{
    return fread(buf, size, count, (FILE *)file->UserData);
}

static size_t io_write(struct aiFile *file, const char *buf, size_t size, size_t count)
{
    (void)file, (void)buf, (void)size, (void)count;
    return 0; /* importers only read */
}

static size_t io_tell(struct aiFile *file)
{
    long at = ftell((FILE *)file->UserData);
    return at < 0 ? 0 : (size_t)at;
}

static size_t io_size(struct aiFile *file)
{
    struct stat st;
    return fstat(fileno((FILE *)file->UserData), &st) == 0 ? (size_t)st.st_size : 0;
}

static enum aiReturn io_seek(struct aiFile *file, size_t offset, enum aiOrigin origin)
{
    static const int whence[] = {SEEK_SET, SEEK_CUR, SEEK_END};
    if ((unsigned)origin > 2 || offset > (size_t)LONG_MAX)
        return aiReturn_FAILURE;
    return fseek((FILE *)file->UserData, (long)offset, whence[origin]) == 0 ? aiReturn_SUCCESS
                                                                              : aiReturn_FAILURE;
}

static void io_flush(struct aiFile *file) { (void)file; }

static struct aiFile *io_open(struct aiFileIO *io, const char *path, const char *mode)
{
    if (!path || !mode || strpbrk(mode, "wa+"))
        return NULL;
    int fd = mesh_files_open((const struct mesh_files *)(void *)io->UserData, path);
    if (fd < 0)
        return NULL;
    FILE *fp = fdopen(fd, "rb");
    struct aiFile *file = fp ? calloc(1, sizeof *file) : NULL;
    if (!file) {
        if (fp)
            fclose(fp);
        else
            close(fd);
        return NULL;
    }
    *file = (struct aiFile){io_read, io_write, io_tell, io_size, io_seek, io_flush, (char *)fp};
    return file;
}

static void io_close(struct aiFileIO *io, struct aiFile *file)
{
    (void)io;
    if (!file)
        return;
    fclose((FILE *)file->UserData);
    free(file);
}

struct aiFileIO mesh_files_assimp_io(struct mesh_files *f)
{
    return (struct aiFileIO){io_open, io_close, (char *)(void *)f};
}
