/* libFuzzer target: a mesh file loaded in this process, as the sandbox's
 * child loads it (scene_load_desc.in_process): our header checks, Assimp's
 * import through our confined file system, our conversion of its scene
 * and validation, the default camera and light, then every tracer's build
 * and a render (fuzz_common.c).
 *
 * Input: byte 0 picks the file's extension (Assimp chooses its reader by
 * it first: byte 0 mod NEXT) and the tracer (byte 0 / NEXT mod 4,
 * fuzz_common.h), byte 1 the build options; the rest is the file. A crash here
 * inside Assimp is Assimp's (the sandbox contains it: scripts/fuzz-run
 * replays every crash through rtbench to show it ends in exit status 2); a
 * crash in our code is ours. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "scenes/scene.h"
#include "tests/fuzz/fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char *const extensions[] = {"obj", "ply", "off", "stl", "gltf", "glb"};
#define NEXT (sizeof extensions / sizeof extensions[0])

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 3)
        return 0;
    const char *ext = extensions[data[0] % NEXT];
    const uint8_t opt = data[1];
    /* One folder per process (libFuzzer may run several): made once. */
    static char dir[64];
    if (!dir[0]) {
        const char *tmp = getenv("TMPDIR");
        snprintf(dir, sizeof dir, "%s/cellrt-fuzz-XXXXXX", tmp && *tmp ? tmp : "/tmp");
        if (!mkdtemp(dir))
            abort();
    }
    char path[128];
    snprintf(path, sizeof path, "%s/in.%s", dir, ext);
    FILE *f = fopen(path, "wb");
    if (!f)
        abort();
    fwrite(data + 2, 1, size - 2, f);
    fclose(f);
    const struct scene_load_desc desc = {.in_process = true};
    struct scene *s = NULL;
    struct err e = {0};
    if (scene_load_mesh(path, NULL, &desc, &s, &e) == ERR_OK && s->ntris <= 20000)
        fuzz_build_and_render(s, (data[0] / NEXT) % 4, opt, 1);
    scene_free(s);
    unlink(path);
    return 0;
}
