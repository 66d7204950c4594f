/* Mesh files imported in a child process: scene_load_mesh (scene.h).
 *
 * Assimp is third-party code that a malformed file can crash (its PLY
 * reader and post-processing steps), abort (its own assertions, e.g. in
 * TriangulateProcess) or keep busy for ever (2 million coincident
 * triangles in its SpatialSort). None of that may crash, hang or corrupt
 * the process a measurement runs in. So after the cheap header checks
 * (mesh_check.c), the import itself (Assimp, our conversion of its scene,
 * the textures' decoding) runs in a forked child, which this process
 * watches: past the time limit, or past the memory limit, the child is
 * killed; a signal or a non-zero exit becomes an ERR_INPUT that names the
 * file and what happened. Nothing this process has written is touched.
 *
 * The child is a fault boundary, not a security boundary: it runs as the
 * same user. It keeps only its standard streams and the two descriptors it
 * answers through, offers itself first to the out-of-memory killer, and
 * dies with this process.
 *
 * The child hands the scene back through a memory file (memfd_create) and
 * then one byte on a pipe. This process seals the file against any further
 * change, so that a child still running cannot shrink it under the mapping
 * (which would be SIGBUS here), then believes none of it: every count is
 * checked against the bytes received (scene_import_receive), the scene is
 * rebuilt through the builder calls (which check texture sizes) and
 * finished here (mesh_finish, scene_finalize: finite coordinates, camera,
 * materials, lights; valid indices), so a child that went wrong cannot hand
 * over a scene that breaks a build or a render.
 *
 * The memory limit is on what the child adds to the resident memory it
 * starts with (this process's pages, shared after the fork) plus the answer
 * it has written so far, watched from outside every WATCH_MS, not an
 * rlimit: an address-space limit would also count the sanitizers' shadow
 * memory and every thread stack and library mapping. A child that
 * allocates fast can pass the limit by what it touches in WATCH_MS. */
#include "scenes/scene.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cell/clock.h"
#include "cell/ea.h"
#include "harness/img.h"
#include "scenes/mesh_import.h"

/* How often the child's resident memory and the clock are looked at. */
#define WATCH_MS 10
/* Exit status of a child that could not write its answer. */
#define CHILD_CANNOT_ANSWER 3
/* Smallest default memory limit, whatever the machine. */
#define MIN_DEFAULT_MEMORY ((uint64_t)1 << 30)

/* ---- the child ---- */

static bool write_all(int fd, const void *data, size_t n)
{
    const char *p = data;
    while (n) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return 0;
        p += w;
        n -= (size_t)w;
    }
    return 1;
}

bool scene_import_answer(int fd, enum err_status st, const struct err *ce,
                         const struct scene *s, bool have_camera, double importer_ms)
{
    struct scene_wire_header h;
    memset(&h, 0, sizeof h);
    h.status = st;
    snprintf(h.msg, sizeof h.msg, "%s", ce->msg);
    h.importer_ms = importer_ms;
    h.have_camera = have_camera;
    if (st == ERR_OK && s) {
        h.ntris = s->ntris, h.nmaterials = s->nmaterials, h.ntextures = s->ntextures;
        h.nlights = s->nlights;
        memcpy(h.lights, s->lights, sizeof h.lights);
        memcpy(h.ambient, s->ambient, sizeof h.ambient);
        memcpy(h.background, s->background, sizeof h.background);
        h.camera = s->camera;
    }
    if (!write_all(fd, &h, sizeof h))
        return 0;
    if (st == ERR_OK && s) {
        if (!write_all(fd, s->tris, (size_t)s->ntris * sizeof *s->tris) ||
            !write_all(fd, s->shading, (size_t)s->ntris * sizeof *s->shading) ||
            !write_all(fd, s->materials, (size_t)s->nmaterials * sizeof *s->materials) ||
            !write_all(fd, s->textures, (size_t)s->ntextures * sizeof *s->textures))
            return 0;
        for (uint32_t t = 0; t < s->ntextures; t++) {
            const struct texture *tx = &s->textures[t];
            if (tx->kind == TEXTURE_IMAGE &&
                !write_all(fd, ea_host_ptr(tx->texels), (size_t)tx->width * tx->height * 4))
                return 0;
        }
    }
    memcpy(h.magic, SCENE_WIRE_MAGIC, sizeof h.magic);
    return pwrite(fd, h.magic, sizeof h.magic, 0) == (ssize_t)sizeof h.magic;
}

/* Keeps only the standard streams and the two descriptors the child
 * answers through (as 3 and 4; their numbers to *fd and *done). */
static void keep_only(int *fd, int *done)
{
    int a = fcntl(*fd, F_DUPFD, 10), b = fcntl(*done, F_DUPFD, 10);
    if (a < 0 || b < 0 || dup2(a, 3) != 3 || dup2(b, 4) != 4)
        _exit(CHILD_CANNOT_ANSWER);
    close_range(5, ~0u, 0);
    *fd = 3;
    *done = 4;
}

static _Noreturn void child(const char *path, const struct scene_params *params,
                            const struct scene_load_desc *desc, int fd, int done, pid_t parent)
{
    /* If this process dies, the importer goes with it. */
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent)
        _exit(CHILD_CANNOT_ANSWER);
    keep_only(&fd, &done);
    /* Under memory pressure the importer goes first (best effort). */
    int oom = open("/proc/self/oom_score_adj", O_WRONLY | O_CLOEXEC);
    if (oom >= 0) {
        (void)!write(oom, "1000", 4);
        close(oom);
    }
    /* A crash is the parent's to report, as a signal: no core file, and the
     * default actions (a sanitizer's handler would turn a crash inside
     * Assimp, which is not instrumented, into a report and an exit status;
     * memory errors in our own code are still reported by the
     * instrumentation itself, and scripts/mutation-run replays every crash
     * in process to tell whose it was). */
    const struct rlimit no_core = {0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    static const int crashes[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
    for (size_t i = 0; i < sizeof crashes / sizeof crashes[0]; i++)
        signal(crashes[i], SIG_DFL);
    img_use_one_thread();
    struct scene *s = NULL;
    bool have_camera = false;
    struct err ce = {0};
    double t0 = clock_now_ms();
    enum err_status st = mesh_import(path, params, desc, &s, &have_camera, &ce);
    double ms = clock_now_ms() - t0;
    if (!scene_import_answer(fd, st, &ce, s, have_camera, ms))
        _exit(CHILD_CANNOT_ANSWER);
    /* Answered: the parent may read it now, while this process tears down
     * its memory (tens of milliseconds for a big mesh). _exit: no atexit
     * handlers, no flushing of stdio buffers the parent owns. */
    const char byte = 1;
    _exit(write(done, &byte, 1) == 1 ? 0 : CHILD_CANNOT_ANSWER);
}

/* ---- this process ---- */

static uint64_t default_memory_limit(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    uint64_t half = pages > 0 && page > 0 ? (uint64_t)pages * (uint64_t)page / 2 : 0;
    return half > MIN_DEFAULT_MEMORY ? half : MIN_DEFAULT_MEMORY;
}

/* Resident bytes of process pid (0 if it cannot be read). */
static uint64_t resident_bytes(pid_t pid)
{
    char name[64], buf[128];
    snprintf(name, sizeof name, "/proc/%ld/statm", (long)pid);
    int fd = open(name, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return 0;
    ssize_t n = read(fd, buf, sizeof buf - 1);
    close(fd);
    if (n <= 0)
        return 0;
    buf[n] = '\0';
    unsigned long long size, resident;
    if (sscanf(buf, "%llu %llu", &size, &resident) != 2)
        return 0;
    return (uint64_t)resident * (uint64_t)sysconf(_SC_PAGESIZE);
}

/* "SIGSEGV" for SIGSEGV, into buf. */
static const char *signal_name(int sig, char *buf, size_t size)
{
    const char *abbrev = sigabbrev_np(sig);
    if (abbrev)
        snprintf(buf, size, "SIG%s", abbrev);
    else
        snprintf(buf, size, "signal %d", sig);
    return buf;
}

enum err_status scene_import_receive(const char *path, const struct scene_params *params,
                                     const unsigned char *map, size_t size, struct scene **out,
                                     double *importer_ms, struct err *e)
{
    *out = NULL;
    struct scene_wire_header h;
    if (size < sizeof h)
        return err_set(e, ERR_INPUT,
                       "mesh '%s': the importer ended without handing the scene back", path);
    memcpy(&h, map, sizeof h);
    if (memcmp(h.magic, SCENE_WIRE_MAGIC, sizeof h.magic) != 0)
        return err_set(e, ERR_INPUT,
                       "mesh '%s': the importer ended before it finished handing the scene back",
                       path);
    *importer_ms = h.importer_ms;
    h.msg[sizeof h.msg - 1] = '\0';
    if (h.status != ERR_OK) {
        enum err_status st = h.status > ERR_OK && h.status < ERR_STATUS_COUNT
                                 ? (enum err_status)h.status
                                 : ERR_INPUT;
        return err_set(e, st, "%s", h.msg);
    }
    const uint64_t fixed = (uint64_t)h.ntris * (sizeof(struct scene_tri) +
                                                sizeof(struct scene_shading)) +
                           (uint64_t)h.nmaterials * sizeof(struct material) +
                           (uint64_t)h.ntextures * sizeof(struct texture);
    if (h.ntris == 0 || h.nlights > SCENE_MAX_LIGHTS || fixed > size - sizeof h)
        return err_set(e, ERR_INPUT, "mesh '%s': the importer handed back a damaged scene", path);
    const unsigned char *at = map + sizeof h;
    /* Byte positions only: records in the map are copied out, never read in place. */
    const unsigned char *tris = at;
    at += (size_t)h.ntris * sizeof(struct scene_tri);
    const unsigned char *shading = at;
    at += (size_t)h.ntris * sizeof(struct scene_shading);
    const unsigned char *materials = at;
    at += (size_t)h.nmaterials * sizeof(struct material);
    const unsigned char *textures = at;
    at += (size_t)h.ntextures * sizeof(struct texture);

    struct scene *s = scene_new(path);
    if (!s)
        return err_set(e, ERR_NOMEM, "mesh '%s': out of memory", path);
    enum err_status st = scene_reserve(s, h.ntris, e);
    if (st == ERR_OK) {
        memcpy(s->tris, tris, (size_t)h.ntris * sizeof *s->tris);
        memcpy(s->shading, shading, (size_t)h.ntris * sizeof *s->shading);
        s->ntris = h.ntris;
    }
    for (uint32_t m = 0; st == ERR_OK && m < h.nmaterials; m++) {
        struct material mt; /* copied out: the records in the map need not be aligned */
        memcpy(&mt, materials + (size_t)m * sizeof mt, sizeof mt);
        if (scene_add_material(s, &mt, e) < 0)
            st = e->status;
    }
    for (uint32_t t = 0; st == ERR_OK && t < h.ntextures; t++) {
        struct texture tx;
        memcpy(&tx, textures + (size_t)t * sizeof tx, sizeof tx);
        /* Mesh files bring image textures only. */
        const uint64_t bytes = (uint64_t)tx.width * tx.height * 4;
        if (tx.kind != TEXTURE_IMAGE || (uint64_t)tx.width * tx.height > SCENE_MAX_TEXELS ||
            bytes > (uint64_t)(map + size - at)) {
            st = err_set(e, ERR_INPUT, "mesh '%s': the importer handed back a damaged texture",
                         path);
            break;
        }
        if (scene_add_texture_image(s, tx.width, tx.height, at, e) < 0)
            st = e->status;
        at += bytes;
    }
    for (uint32_t l = 0; st == ERR_OK && l < h.nlights; l++)
        st = scene_add_light(s, h.lights[l].pos, h.lights[l].color, h.lights[l].casts_shadows,
                             e);
    if (st == ERR_OK) {
        memcpy(s->ambient, h.ambient, sizeof s->ambient);
        memcpy(s->background, h.background, sizeof s->background);
        s->camera = h.camera;
        st = mesh_finish(s, h.have_camera != 0, params, e);
    }
    if (st != ERR_OK) {
        scene_free(s);
        return st;
    }
    *out = s;
    return ERR_OK;
}

/* Why the watch ended. */
enum watch { WATCH_ANSWERED, WATCH_EXITED, WATCH_TIMED_OUT, WATCH_TOO_BIG };

/* Waits for the child's byte on alive (it has answered) or for its end of
 * alive to close (it exited, or closed it, without answering), killing it
 * past either limit: the memory it adds to base, and the answer in fd. */
static enum watch watch(pid_t pid, int alive, int fd, double deadline_ms, uint64_t base,
                        uint64_t limit)
{
    struct pollfd pfd = {.fd = alive, .events = POLLIN};
    for (;;) {
        int r = poll(&pfd, 1, WATCH_MS);
        if (r > 0) {
            char byte;
            return read(alive, &byte, 1) == 1 ? WATCH_ANSWERED : WATCH_EXITED;
        }
        if (r < 0 && errno != EINTR) {
            kill(pid, SIGKILL);
            return WATCH_EXITED;
        }
        if (clock_now_ms() > deadline_ms) {
            kill(pid, SIGKILL);
            return WATCH_TIMED_OUT;
        }
        struct stat sb;
        uint64_t rss = resident_bytes(pid), answer = 0;
        if (fstat(fd, &sb) == 0 && sb.st_size > 0)
            answer = (uint64_t)sb.st_size;
        if ((rss > base ? rss - base : 0) + answer > limit) {
            kill(pid, SIGKILL);
            return WATCH_TOO_BIG;
        }
    }
}

/* Reaps the child, killing it at the deadline if it has not ended by then
 * (a child that closed its pipe and went on). */
static void reap(pid_t pid, double deadline_ms, int *status, struct rusage *ru)
{
    memset(ru, 0, sizeof *ru);
    for (;;) {
        pid_t r = wait4(pid, status, WNOHANG, ru);
        if (r == pid || (r < 0 && errno != EINTR))
            return;
        if (clock_now_ms() > deadline_ms)
            kill(pid, SIGKILL);
        struct timespec nap = {0, WATCH_MS * 1000000L};
        nanosleep(&nap, NULL);
    }
}

/* The time limit for path: desc's, or the default for its size. */
static double timeout_for(const char *path, const struct scene_load_desc *desc)
{
    if (desc && desc->import_timeout_s > 0.0)
        return desc->import_timeout_s;
    struct stat st;
    double mb = stat(path, &st) == 0 ? (double)st.st_size / 1048576.0 : 0.0;
    return SCENE_IMPORT_TIMEOUT_S + SCENE_IMPORT_TIMEOUT_S_PER_MB * mb;
}

/* Reads the answer in fd, after sealing it: no write, shrink or grow can
 * follow, whatever the child does next. */
static enum err_status read_answer(const char *path, const struct scene_params *params, int fd,
                                   struct scene **out, double *importer_ms, size_t *size,
                                   struct err *e)
{
    struct stat sb;
    if (fcntl(fd, F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_GROW | F_SEAL_WRITE | F_SEAL_SEAL) != 0 ||
        fstat(fd, &sb) != 0 || sb.st_size <= 0)
        return err_set(e, ERR_INPUT, "mesh '%s': the importer handed nothing back", path);
    *size = (size_t)sb.st_size;
    void *map = mmap(NULL, *size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (map == MAP_FAILED)
        return err_set(e, ERR_NOMEM, "mesh '%s': cannot map the importer's answer (%zu bytes): %s",
                       path, *size, strerror(errno));
    enum err_status st = scene_import_receive(path, params, map, *size, out, importer_ms, e);
    munmap(map, *size);
    return st;
}

static enum err_status import_in_child(const char *path, const struct scene_params *params,
                                       const struct scene_load_desc *desc, struct scene **out,
                                       struct err *e)
{
    const double timeout_s = timeout_for(path, desc);
    const uint64_t limit = desc && desc->import_memory_mb
                               ? (uint64_t)desc->import_memory_mb << 20
                               : default_memory_limit();
    const double t0 = clock_now_ms(), deadline = t0 + timeout_s * 1e3;
    int alive[2] = {-1, -1};
    int fd = memfd_create("cellrt-import", MFD_CLOEXEC | MFD_ALLOW_SEALING);
    if (fd < 0 || pipe2(alive, O_CLOEXEC) != 0) {
        int err = errno;
        if (fd >= 0)
            close(fd);
        return err_set(e, ERR_EXTERNAL, "mesh '%s': cannot set up the importer's process: %s",
                       path, strerror(err));
    }
    /* The child starts with this process's resident pages; they are not its. */
    const uint64_t base = resident_bytes(getpid());
    const pid_t parent = getpid();
    fflush(NULL); /* nothing buffered here may be written twice */
    pid_t pid = fork();
    if (pid == 0) {
        close(alive[0]);
        child(path, params, desc, fd, alive[1], parent);
    }
    close(alive[1]);
    if (pid < 0) {
        int err = errno;
        close(alive[0]);
        close(fd);
        return err_set(e, ERR_EXTERNAL, "mesh '%s': cannot start the importer's process: %s",
                       path, strerror(err));
    }
    enum watch why = watch(pid, alive[0], fd, deadline, base, limit);
    close(alive[0]);
    enum err_status st = ERR_OK;
    double importer_ms = 0.0;
    size_t size = 0;
    if (why == WATCH_ANSWERED) {
        /* Read while the child tears down its memory; it has nothing more to
         * do, so it is killed rather than waited for. */
        st = read_answer(path, params, fd, out, &importer_ms, &size, e);
        kill(pid, SIGKILL);
    }
    int status = 0;
    struct rusage ru;
    reap(pid, deadline, &status, &ru);
    close(fd);
    if (why == WATCH_ANSWERED) {
        /* The answer is whole; how the child ended after it does not matter. */
    } else if (why == WATCH_TIMED_OUT || (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL &&
                                          clock_now_ms() > deadline)) {
        st = err_set(e, ERR_INPUT,
                     "the importer gave no answer on mesh '%s' in %.3g s and was stopped "
                     "(--import-timeout S allows longer)",
                     path, timeout_s);
    } else if (why == WATCH_TOO_BIG) {
        st = err_set(e, ERR_INPUT,
                     "the importer used more than %llu MB on mesh '%s' and was stopped "
                     "(--import-memory MB allows more)",
                     (unsigned long long)(limit >> 20), path);
    } else if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        char name[32];
        st = err_set(e, ERR_INPUT, "the importer %s on mesh '%s' (%s%s)",
                     sig == SIGABRT ? "aborted" : sig == SIGKILL ? "was killed" : "crashed",
                     path, signal_name(sig, name, sizeof name),
                     sig == SIGABRT   ? ": an assertion or abort inside Assimp; its message is above"
                     : sig == SIGKILL ? ", not by rtbench: perhaps the system's out-of-memory killer"
                                      : "");
    } else {
        st = err_set(e, ERR_INPUT, "the importer failed on mesh '%s' (exit status %d%s)", path,
                     WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                     WIFEXITED(status) && WEXITSTATUS(status) == CHILD_CANNOT_ANSWER
                         ? ": it could not hand the scene back"
                         : "; a sanitizer report above, if any, says why");
    }
    if (st == ERR_OK) {
        const uint64_t peak = (uint64_t)ru.ru_maxrss << 10;
        (*out)->import = (struct scene_import){.sandboxed = true,
                                               .total_ms = clock_now_ms() - t0,
                                               .importer_ms = importer_ms,
                                               .peak_rss_bytes = peak > base ? peak - base : 0,
                                               .transfer_bytes = size};
    }
    return st;
}

enum err_status scene_load_mesh(const char *path, const struct scene_params *params,
                                const struct scene_load_desc *desc, struct scene **out,
                                struct err *e)
{
    *out = NULL;
    struct err local; /* so that every step can read back the status it set */
    if (!e)
        e = &local;
    if (!path || !*path)
        return err_set(e, ERR_USAGE, "scene_load_mesh: no file name given");
    if (params && params->tris != 0)
        return err_set(e, ERR_USAGE,
                       "mesh '%s': the tris parameter is for built-in scenes; a mesh file has "
                       "its own triangles",
                       path);
    if (mesh_check_file(path, e) != ERR_OK)
        return e->status;
    if (!desc || !desc->in_process)
        return import_in_child(path, params, desc, out, e);
    const double t0 = clock_now_ms();
    bool have_camera = false;
    struct scene *s = NULL;
    enum err_status st = mesh_import(path, params, desc, &s, &have_camera, e);
    const double importer_ms = clock_now_ms() - t0;
    if (st == ERR_OK)
        st = mesh_finish(s, have_camera, params, e);
    if (st != ERR_OK) {
        scene_free(s);
        return st;
    }
    s->import = (struct scene_import){.total_ms = clock_now_ms() - t0, .importer_ms = importer_ms};
    *out = s;
    return ERR_OK;
}
