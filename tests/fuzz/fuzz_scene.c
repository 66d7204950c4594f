/* libFuzzer target: our own code from the scene model down, without an
 * importer in the way. The input's bytes are the triangles' coordinates
 * as raw floats, so NaN, infinities, subnormals, +-3e38 and exact
 * duplicates all occur: scene validation (scene_finalize), the default
 * camera and light, then every tracer's build and a render
 * (fuzz_common.c).
 *
 * Input: byte 0 the build options (fuzz_common.h), byte 1 the recursion
 * depth (bits 0-1), materials (mirror, glass, checker texture: bits 2-4),
 * shadows (bit 5) and the tracer (bits 6-7), then 36 bytes (three vertices
 * of three floats) per triangle, at most MAX_TRIS. */
#include <stdint.h>
#include <string.h>

#include "scenes/scene.h"
#include "tests/fuzz/fuzz_common.h"

#define MAX_TRIS 256

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2 + 36)
        return 0;
    const uint8_t opt = data[0], look = data[1];
    data += 2;
    size -= 2;
    size_t ntris = size / 36 < MAX_TRIS ? size / 36 : MAX_TRIS;
    struct scene *s = scene_new("fuzz");
    struct err e = {0};
    if (!s)
        return 0;
    struct material m = {.diffuse = {0.8f, 0.8f, 0.8f}, .ambient = {0.8f, 0.8f, 0.8f},
                         .shininess = 16.0f, .ior = 1.5f, .texture = -1};
    m.reflect = look & 4 ? 0.5f : 0.0f;
    m.transmit = look & 8 ? 0.5f : 0.0f;
    const float checker_a[3] = {1, 1, 1}, checker_b[3] = {0, 0, 0};
    if (look & 16)
        m.texture = scene_add_texture_checker(s, 4.0f, checker_a, checker_b, &e);
    if (scene_add_material(s, &m, &e) < 0)
        goto done;
    for (size_t i = 0; i < ntris; i++) {
        float v[3][3];
        memcpy(v, data + 36 * i, sizeof v);
        if (scene_add_triangle(s, (const float(*)[3])v, NULL, NULL, 0, &e) != ERR_OK)
            goto done;
    }
    if (scene_finalize(s, &e) != ERR_OK || scene_default_camera(s, &e) != ERR_OK ||
        scene_default_light(s, &e) != ERR_OK)
        goto done;
    if (look & 32)
        s->lights[0].casts_shadows = 1, s->effects |= EFFECT_SHADOWS;
    fuzz_build_and_render(s, look >> 6, opt, look & 3);
done:
    scene_free(s);
    return 0;
}
