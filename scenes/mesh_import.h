/* The stages of loading a mesh file, which scene_load_mesh (import.c) runs:
 * cheap checks here, the import (Assimp, textures) in a child process or
 * here, and the finish (validation, default camera and light) here. */
#ifndef CELLRT_SCENES_MESH_IMPORT_H
#define CELLRT_SCENES_MESH_IMPORT_H

#include <stdbool.h>

#include "cell/err.h"
#include "scenes/scene.h"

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
