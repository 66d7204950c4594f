/* The stages of loading a mesh file, which scene_load_mesh (import.c) runs:
 * cheap checks here, the import (Assimp, textures) in a child process or
 * here, and the finish (validation, default camera and light) here. */
#ifndef CELLRT_SCENES_MESH_IMPORT_H
#define CELLRT_SCENES_MESH_IMPORT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <strings.h>

#include "cell/err.h"
#include "scenes/scene.h"

/* Whether s ends with suffix, in any case. */
static inline bool mesh_ends_with_ci(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcasecmp(s + n - m, suffix) == 0;
}

/* How the importer's child hands its outcome back (import.c): this header,
 * then the arrays as the scene holds them: tris, shading, materials,
 * textures, then each image texture's texels. */
#define SCENE_WIRE_MAGIC "cellrtS1"
struct scene_wire_header {
    char magic[8];          /* SCENE_WIRE_MAGIC once everything after it is written */
    int32_t status;         /* of the import */
    char msg[sizeof(((struct err *)0)->msg)];
    uint32_t have_camera;
    uint32_t ntris, nmaterials, ntextures, nlights;
    double importer_ms;
    struct light lights[SCENE_MAX_LIGHTS];
    float ambient[3], background[3];
    struct camera camera;
};

/* Writes an import's outcome to fd (the header's magic last): status st
 * with ce's message, or scene s. */
bool scene_import_answer(int fd, enum err_status st, const struct err *ce,
                         const struct scene *s, bool have_camera, double importer_ms);

/* Rebuilds and finishes the scene an answer in map[0, size) holds, trusting
 * none of it; ERR_INPUT for anything short, damaged or invalid. */
enum err_status scene_import_receive(const char *path, const struct scene_params *params,
                                     const unsigned char *map, size_t size, struct scene **out,
                                     double *importer_ms, struct err *e);

/* A regular, non-empty file whose header (OFF, PLY) is possible for its
 * size and complete (mesh_check.c); ERR_INPUT naming the problem otherwise. */
enum err_status mesh_check_file(const char *path, struct err *e);

/* Imports path with Assimp into an unfinalized scene (mesh.c): triangles,
 * materials, textures, the file's camera (*have_camera) and lights. */
enum err_status mesh_import(const char *path, const struct scene_params *params,
                            const struct scene_load_desc *desc, struct scene **out,
                            bool *have_camera, struct err *e);

/* Finalizes an imported scene and gives it the default camera and light it
 * lacks (mesh.c). */
enum err_status mesh_finish(struct scene *s, bool have_camera, const struct scene_params *params,
                            struct err *e);

#endif
