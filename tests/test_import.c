/* Mesh import in a child process (scenes/import.c) and the cheap checks
 * before it (scenes/mesh_check.c). Files that really crash, abort or hang
 * Assimp 5.2 end as an ERR_INPUT that names the file and what happened,
 * the time and memory limits stop the importer, the process that asked
 * goes on unharmed, and a sandboxed import hands back exactly the scene an
 * in-process one makes. The checks refuse at once what would hang the
 * importer or have it allocate for counts the file cannot hold. */
#include <criterion/criterion.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "scenes/mesh_import.h"
#include "scenes/scene.h"
#include "tests/tmpdir.h"

#define MODELS "/usr/share/assimp/models/"
/* Files that make Assimp 5.2 crash, found by make fuzz (tests/data/importer/README.md). */
#define IMPORTER_CASES "tests/data/importer/"

static double seconds_since(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0->tv_nsec);
}

/* Loads path under desc (NULL: defaults) and asserts ERR_INPUT with a
 * message naming the file and each of the needles (NULL-terminated). */
static void import_fails(const char *path, const struct scene_load_desc *desc,
                         const char *const *needles)
{
    struct scene *s = (struct scene *)1;
    struct err e = {0};
    enum err_status st = scene_load_mesh(path, NULL, desc, &s, &e);
    cr_assert_eq(st, ERR_INPUT, "%s: status %d (%s), want ERR_INPUT", path, st, e.msg);
    cr_assert_null(s, "%s: no scene may come back with an error", path);
    cr_assert(strstr(e.msg, path), "%s: the message does not name it: %s", path, e.msg);
    for (; *needles; needles++)
        cr_assert(strstr(e.msg, *needles), "%s: expected '%s' in: %s", path, *needles, e.msg);
}

/* The first bytes of src copied to dir/name; the path to out. */
static void copy_prefix(const char *src, size_t bytes, const char *dir, const char *name,
                        char *out, size_t size)
{
    FILE *in = fopen(src, "rb");
    cr_assert_not_null(in, "cannot read %s", src);
    char *buf = malloc(bytes);
    size_t n = fread(buf, 1, bytes, in);
    fclose(in);
    cr_assert_eq(n, bytes, "%s is shorter than %zu bytes", src, bytes);
    tmpdir_path(out, size, dir, name);
    FILE *f = fopen(out, "wb");
    cr_assert_not_null(f);
    fwrite(buf, 1, n, f);
    fclose(f);
    free(buf);
}

static void write_text(const char *dir, const char *name, const char *text, char *out,
                       size_t size)
{
    tmpdir_path(out, size, dir, name);
    FILE *f = fopen(out, "wb");
    cr_assert_not_null(f, "cannot create %s", out);
    fputs(text, f);
    fclose(f);
}

/* A mesh that loads must still load after the importer died on another. */
static void box_still_loads(void)
{
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load_mesh(MODELS "OBJ/box.obj", NULL, NULL, &s, &e), ERR_OK, "%s",
                 e.msg);
    cr_assert_eq(s->ntris, 12);
    scene_free(s);
}

/* cube_uv.ply cut in the middle of its vertices: the header is whole and
 * its counts are possible for the file's size, so the checks pass it, and
 * Assimp's TriangulateProcess asserts (numOut != pMesh->mNumFaces) and
 * aborts the process. */
Test(import, an_importer_abort_is_an_input_error, .timeout = 60)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "import");
    copy_prefix(MODELS "PLY/cube_uv.ply", 896, dir, "cut.ply", path, sizeof path);
    const char *needles[] = {"the importer aborted", "SIGABRT", NULL};
    import_fails(path, NULL, needles);
    box_still_loads();
    tmpdir_remove(dir);
}

/* An ASCII PLY file whose header passes the checks and which makes a
 * post-processing step of Assimp read a wild address (tests/data/importer). */
Test(import, an_importer_crash_is_an_input_error, .timeout = 60)
{
    /* Which signal depends on Assimp's build and allocator: SIGBUS here. */
    const char *needles[] = {"the importer crashed", "(SIG", NULL};
    import_fails(IMPORTER_CASES "crash.ply", NULL, needles);
    box_still_loads();
}

/* Two million copies of one triangle: Assimp's SpatialSort (normals,
 * joining vertices) takes quadratic time over coincident positions and
 * does not finish. The importer is stopped at its time limit. */
Test(import, an_importer_that_hangs_is_stopped_at_its_time_limit, .timeout = 120)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "import");
    tmpdir_path(path, sizeof path, dir, "coincident.obj");
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f);
    fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\n", f);
    for (int i = 0; i < 2000000; i++)
        fputs("f 1 2 3\n", f);
    fclose(f);
    struct scene_load_desc d = {.import_timeout_s = 1.0};
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    const char *needles[] = {"gave no answer", "in 1 s", "--import-timeout", NULL};
    import_fails(path, &d, needles);
    double s = seconds_since(&t0);
    cr_assert_lt(s, 30.0, "the importer was stopped after %g s, not at its 1 s limit", s);
    box_still_loads();
    tmpdir_remove(dir);
}

/* A mesh that needs more memory than the limit: the importer is stopped. */
Test(import, an_importer_past_its_memory_limit_is_stopped, .timeout = 120)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "import");
    tmpdir_path(path, sizeof path, dir, "big.obj");
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f);
    /* A 400 x 400 vertex grid: 318 402 triangles, some 100 MB inside Assimp. */
    enum { N = 400 };
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++)
            fprintf(f, "v %d %d %d\n", x, y, (x * y) % 7);
    for (int y = 0; y + 1 < N; y++)
        for (int x = 0; x + 1 < N; x++) {
            int a = y * N + x + 1;
            fprintf(f, "f %d %d %d\nf %d %d %d\n", a, a + 1, a + N, a + 1, a + N + 1, a + N);
        }
    fclose(f);
    struct scene_load_desc d = {.import_memory_mb = 64};
    const char *needles[] = {"used more than 64 MB", "--import-memory", NULL};
    import_fails(path, &d, needles);
    /* With room enough the same file loads. */
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load_mesh(path, NULL, NULL, &s, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(s->ntris, 2 * (N - 1) * (N - 1));
    cr_assert(s->import.sandboxed);
    cr_assert_gt(s->import.peak_rss_bytes, (uint64_t)64 << 20,
                 "the importer's peak (%llu bytes) should be above the limit it failed at",
                 (unsigned long long)s->import.peak_rss_bytes);
    scene_free(s);
    tmpdir_remove(dir);
}

/* What the child hands back is the scene an import in this process makes:
 * triangles, shading, materials, textures (from files and embedded), lights
 * and camera, byte for byte. */
Test(import, the_sandboxed_scene_is_the_in_process_scene, .timeout = 120)
{
    static const char *const files[] = {
        "OBJ/spider.obj",  "Collada/duck.dae", "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
        "PLY/cube_uv.ply", "OBJ/box.obj",
    };
    const struct scene_load_desc here = {.in_process = true};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[256];
        snprintf(path, sizeof path, MODELS "%s", files[i]);
        struct scene *a = NULL, *b = NULL;
        struct err e = {0};
        cr_assert_eq(scene_load_mesh(path, NULL, NULL, &a, &e), ERR_OK, "%s: %s", path, e.msg);
        cr_assert_eq(scene_load_mesh(path, NULL, &here, &b, &e), ERR_OK, "%s: %s", path, e.msg);
        cr_assert(a->import.sandboxed && !b->import.sandboxed);
        cr_assert_eq(a->ntris, b->ntris, "%s", path);
        cr_assert_eq(a->ntextures, b->ntextures, "%s", path);
        cr_assert_eq(scene_hash(a), scene_hash(b), "%s: the scenes differ", path);
        cr_assert(memcmp(a->bounds_lo, b->bounds_lo, sizeof a->bounds_lo) == 0 &&
                  memcmp(a->bounds_hi, b->bounds_hi, sizeof a->bounds_hi) == 0 &&
                  a->effects == b->effects && a->nlights == b->nlights,
                  "%s: bounds, effects or lights differ", path);
        cr_assert_gt(a->import.transfer_bytes,
                     (uint64_t)a->ntris * (sizeof(struct scene_tri) + sizeof(struct scene_shading)));
        cr_assert_leq(a->import.importer_ms, a->import.total_ms);
        scene_free(a);
        scene_free(b);
    }
}

/* An error the importer finds (ours or Assimp's) comes back with its message. */
Test(import, errors_inside_the_importer_come_back_as_they_were)
{
    const char *missing_bin[] = {"BoxTextured0.bin", NULL};
    import_fails(MODELS "glTF2/MissingBin/BoxTextured.gltf", NULL, missing_bin);
    const char *no_geometry[] = {"has no triangles", NULL};
    import_fails(MODELS "BVH/01_01.bvh", NULL, no_geometry);
}

/* ---- the checks before the importer ---- */

/* 21 bytes without end_header hung Assimp's PLY reader for ever; a
 * misspelt end_header crashed its binary reader; a header claiming more
 * than the file holds had it allocate for the claim. Each is refused at
 * once, by what is wrong with it. */
Test(import, ply_headers_that_cannot_be_right_are_refused_at_once, .timeout = 60)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "import");
    static const struct {
        const char *name, *text, *needle;
    } files[] = {
        {"short.ply", "ply\nformat ascii 1.0\n", "no end_header"},
        {"misspelt.ply",
         "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
         "property float y\nproperty float z\nend_hedaer\n\x01\x02\x03",
         "no end_header"},
        {"claims.ply",
         "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
         "property float y\nproperty float z\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header\n0123456789",
         "only 10 bytes follow it"},
        {"ascii.ply",
         "ply\nformat ascii 1.0\nelement vertex 100\nproperty float x\nproperty float y\n"
         "property float z\nend_header\n0 0 0\n",
         "need at least 600 bytes"},
        {"format.ply", "ply\nformat utf8 1.0\nend_header\n", "unknown format 'utf8'"},
        /* Assimp reads "PLY" in any case, whatever follows on the line, and
         * whatever the file's name: so does the check. */
        {"upper.obj", "PLY extra words\nformat ascii 1.0\nelement vertex 9\n", "no end_header"},
        /* An element without properties still takes a byte an item. */
        {"empty.ply",
         "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nend_header\n0123",
         "only 4 bytes follow it"},
        {"count.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n",
         "element NAME COUNT"},
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        write_text(dir, files[i].name, files[i].text, path, sizeof path);
        struct timespec t0;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        const char *needles[] = {files[i].needle, NULL};
        import_fails(path, NULL, needles);
        cr_assert_lt(seconds_since(&t0), 5.0, "%s took %g s", files[i].name,
                     seconds_since(&t0));
    }
    tmpdir_remove(dir);
}

/* Real PLY files pass the checks: Assimp's own, with their odd header
 * lines ("Created by Blender3D ..."). */
Test(import, real_ply_files_pass_the_checks)
{
    static const char *const files[] = {"PLY/Wuson.ply", "PLY/cube.ply", "PLY/cube_binary.ply",
                                        "PLY/cube_uv.ply", "PLY/float-color.ply"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[256];
        snprintf(path, sizeof path, MODELS "%s", files[i]);
        struct scene *s = NULL;
        struct err e = {0};
        cr_assert_eq(scene_load_mesh(path, NULL, NULL, &s, &e), ERR_OK, "%s: %s", path, e.msg);
        scene_free(s);
    }
    /* pond.0.ply is 69 bytes short of the 70051 points its header declares
     * (Assimp cannot load it either: "Mesh contains no faces"). */
    const char *short_file[] = {"only 2171512 bytes follow it", NULL};
    import_fails(MODELS "PLY/pond.0.ply", NULL, short_file);
}

/* ---- what the child hands back ---- */

/* An answer as the child writes it, for spider.obj (textured): its bytes
 * (malloc'd) and size. */
static unsigned char *spider_answer(size_t *size, uint32_t *ntris)
{
    const struct scene_load_desc here = {.in_process = true};
    struct scene *s = NULL;
    struct err e = {0};
    cr_assert_eq(scene_load_mesh(MODELS "OBJ/spider.obj", NULL, &here, &s, &e), ERR_OK, "%s",
                 e.msg);
    cr_assert_gt(s->ntextures, 0);
    *ntris = s->ntris;
    int fd = memfd_create("answer", 0);
    cr_assert_geq(fd, 0);
    cr_assert(scene_import_answer(fd, ERR_OK, &e, s, true, 1.0));
    scene_free(s);
    struct stat st;
    cr_assert_eq(fstat(fd, &st), 0);
    *size = (size_t)st.st_size;
    unsigned char *buf = malloc(*size);
    cr_assert_eq(pread(fd, buf, *size, 0), (ssize_t)*size);
    close(fd);
    return buf;
}

/* receive() of buf[0, size) must refuse it with needle in the message. */
static void refused(const unsigned char *buf, size_t size, const char *needle, const char *what)
{
    struct scene *s = (struct scene *)1;
    struct err e = {0};
    double ms = 0;
    enum err_status st = scene_import_receive("m.obj", NULL, buf, size, &s, &ms, &e);
    cr_assert_eq(st, ERR_INPUT, "%s: status %d (%s)", what, st, e.msg);
    cr_assert_null(s, "%s: a scene came back", what);
    cr_assert(strstr(e.msg, needle), "%s: expected '%s' in: %s", what, needle, e.msg);
}

/* The parent believes nothing of the child's answer: short, unfinished,
 * damaged or invalid answers are refused, never read past or rendered. */
Test(import, a_damaged_answer_from_the_child_is_refused)
{
    size_t size;
    uint32_t ntris;
    unsigned char *good = spider_answer(&size, &ntris);
    unsigned char *buf = malloc(size);
    struct scene_wire_header h;
    memcpy(&h, good, sizeof h);
    const size_t at_materials = sizeof h + (size_t)h.ntris * (sizeof(struct scene_tri) +
                                                              sizeof(struct scene_shading));
    const size_t at_textures = at_materials + (size_t)h.nmaterials * sizeof(struct material);

    /* The intact answer is the scene. */
    struct scene *s = NULL;
    struct err e = {0};
    double ms = 0;
    cr_assert_eq(scene_import_receive("m.obj", NULL, good, size, &s, &ms, &e), ERR_OK, "%s",
                 e.msg);
    cr_assert_eq(s->ntris, ntris);
    scene_free(s);

    refused(good, sizeof h - 1, "without handing the scene back", "shorter than its header");
    refused(good, size - 1, "damaged texture", "one byte short");
    refused(good, sizeof h + 100, "damaged scene", "cut after the header");
#define WITH(field, value, needle, what)                                                      \
    do {                                                                                     \
        struct scene_wire_header x = h;                                                      \
        x.field = value;                                                                     \
        memcpy(buf, good, size);                                                             \
        memcpy(buf, &x, sizeof x);                                                           \
        refused(buf, size, needle, what);                                                    \
    } while (0)
    WITH(magic[7], '0', "before it finished", "no magic: the child died writing");
    WITH(ntris, UINT32_MAX, "damaged scene", "more triangles than bytes");
    WITH(ntris, 0, "damaged scene", "no triangles");
    WITH(nmaterials, 1u << 30, "damaged scene", "more materials than bytes");
    WITH(nlights, 99, "damaged scene", "more lights than the scene holds");
    WITH(camera.eye[1], NAN, "camera is not finite", "a NaN camera");
    WITH(camera.fov_y_deg, 0.0f, "camera is not finite", "a field of view of 0");
    WITH(ambient[0], INFINITY, "ambient light", "an infinite ambient light");
#undef WITH
    /* A material with a NaN index of refraction, and one that reflects 200 %. */
    struct material m;
    memcpy(&m, good + at_materials, sizeof m);
    const float bad_ior = NAN, bad_reflect = 2.0f;
    memcpy(buf, good, size);
    memcpy(buf + at_materials + offsetof(struct material, ior), &bad_ior, sizeof bad_ior);
    refused(buf, size, "material 0 holds a number", "a NaN index of refraction");
    memcpy(buf, good, size);
    memcpy(buf + at_materials + offsetof(struct material, reflect), &bad_reflect, sizeof(float));
    refused(buf, size, "material 0 holds a number", "reflect 2");
    /* A texture of another kind (mesh files bring images only) or too big. */
    const uint32_t checker = TEXTURE_CHECKER, huge = 1u << 20;
    memcpy(buf, good, size);
    memcpy(buf + at_textures + offsetof(struct texture, kind), &checker, sizeof checker);
    refused(buf, size, "damaged texture", "a checker texture");
    memcpy(buf, good, size);
    memcpy(buf + at_textures + offsetof(struct texture, width), &huge, sizeof huge);
    refused(buf, size, "damaged texture", "a texture wider than its texels");
    /* A failed import's message comes back bounded, even unterminated. */
    struct scene_wire_header x = h;
    x.status = ERR_INPUT;
    memset(x.msg, 'x', sizeof x.msg);
    memcpy(buf, &x, sizeof x);
    struct err e2 = {0};
    cr_assert_eq(scene_import_receive("m.obj", NULL, buf, size, &s, &ms, &e2), ERR_INPUT);
    cr_assert_lt(strlen(e2.msg), sizeof e2.msg);
    x.status = 12345; /* an unknown status is an input error */
    memcpy(buf, &x, sizeof x);
    cr_assert_eq(scene_import_receive("m.obj", NULL, buf, size, &s, &ms, &e2), ERR_INPUT);
    free(buf);
    free(good);
}
