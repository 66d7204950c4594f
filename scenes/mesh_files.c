/* The files a mesh may make us read: see mesh_files.h. */
#include "scenes/mesh_files.h"

#include <assimp/cfileio.h>

#include <errno.h>
#include <linux/openat2.h>
#include <sys/syscall.h>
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
    f->root_fd = -1;
    f->allow_outside = allow_outside;
    char file[PATH_MAX];
    if (!normalise(mesh_path, file, sizeof file))
        return false;
    char *slash = strrchr(file, '/');
    if (!slash)
        return false;
    slash[1] = '\0';
    snprintf(f->root, sizeof f->root, "%s", file);
    /* The folder as the kernel finds it from the path given (a "link/.."
     * in it resolves as the kernel says, not as text). */
    char dir[PATH_MAX];
    const char *last = strrchr(mesh_path, '/');
    if (!last)
        snprintf(dir, sizeof dir, ".");
    else if (last == mesh_path)
        snprintf(dir, sizeof dir, "/");
    else
        snprintf(dir, sizeof dir, "%.*s", (int)(last - mesh_path), mesh_path);
    if (!realpath(mesh_path, f->real_mesh) || !realpath(dir, f->real_root) ||
        !with_slash(f->real_root, sizeof f->real_root))
        return false;
    f->root_fd = open(dir, O_PATH | O_DIRECTORY | O_CLOEXEC);
    return f->root_fd >= 0;
}

void mesh_files_release(struct mesh_files *f)
{
    if (f->root_fd >= 0)
        close(f->root_fd);
    f->root_fd = -1;
}

/* path below the folder, as a relative path into rel: path lexically
 * normalised, with the folder (as given, or through its real name) taken
 * off its front. Returns false for a place outside. */
static bool relative_to_root(const struct mesh_files *f, const char *path, char *rel,
                             size_t size)
{
    char p[PATH_MAX];
    if (!normalise(path, p, sizeof p))
        return false;
    const char *roots[] = {f->root, f->real_root};
    for (int i = 0; i < 2; i++) {
        size_t n = strlen(roots[i]);
        if (strncmp(p, roots[i], n) == 0 && p[n]) {
            snprintf(rel, size, "%s", p + n);
            return true;
        }
    }
    return false;
}

bool mesh_files_inside(const struct mesh_files *f, const char *path)
{
    char rel[PATH_MAX];
    return f->allow_outside || relative_to_root(f, path, rel, sizeof rel);
}

/* Whether path is the mesh file itself (through any link). */
static bool is_mesh(const struct mesh_files *f, const char *path)
{
    char real[PATH_MAX];
    return realpath(path, real) && strcmp(real, f->real_mesh) == 0;
}

/* Keeps fd if it is a regular file, switched back to blocking reads. */
static int regular_only(int fd)
{
    struct stat st;
    int flags = fd >= 0 ? fcntl(fd, F_GETFL) : -1;
    if (fd >= 0 && (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || flags < 0 ||
                    fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)) {
        close(fd);
        errno = EACCES;
        return -1;
    }
    return fd;
}

int mesh_files_open(const struct mesh_files *f, const char *path)
{
    const int flags = O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY;
    if (f->allow_outside || is_mesh(f, path))
        return regular_only(open(path, flags));
    char rel[PATH_MAX];
    if (!relative_to_root(f, path, rel, sizeof rel)) {
        errno = EACCES;
        return -1;
    }
    struct open_how how = {.flags = (uint64_t)flags,
                           .resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS};
    return regular_only((int)syscall(SYS_openat2, f->root_fd, rel, &how, sizeof how));
}

unsigned char *mesh_files_read(const struct mesh_files *f, const char *path, size_t max,
                               size_t *size)
{
    int fd = mesh_files_open(f, path);
    struct stat st;
    if (fd < 0)
        return NULL;
    if (fstat(fd, &st) != 0 || (uint64_t)st.st_size > max) {
        close(fd);
        errno = EFBIG;
        return NULL;
    }
    size_t n = (size_t)st.st_size, got = 0;
    unsigned char *buf = malloc(n ? n : 1);
    while (buf && got < n) {
        ssize_t r = read(fd, buf + got, n - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd);
    if (buf && got != n) {
        free(buf);
        errno = EIO;
        return NULL;
    }
    *size = n;
    return buf;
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
