/* The files a mesh file may make us read: the mesh itself, and what it
 * names (an OBJ's mtllib, a glTF's buffers, textures). They must lie in the
 * mesh's folder or below it, unless the user allows more: a downloaded
 * model that names "../../../../etc/passwd" or "/home/you/.ssh/id_rsa" as
 * its texture is not followed, and the warning it gets is the same whether
 * that file exists or not. Only regular files are opened, so a FIFO
 * named like a texture cannot block the load. */
#ifndef CELLRT_SCENES_MESH_FILES_H
#define CELLRT_SCENES_MESH_FILES_H

#include <limits.h>
#include <stdbool.h>

struct aiFileIO;

/* The folder files are confined to. */
struct mesh_files {
    char root[PATH_MAX];      /* the mesh's folder, absolute, lexically normalised, with '/' */
    char real_root[PATH_MAX]; /* the same through realpath (symlinks resolved), with '/' */
    char real_mesh[PATH_MAX]; /* the mesh file through realpath: always readable */
    bool allow_outside;       /* --allow-outside-textures: no confinement */
};

/* Confines to the folder of mesh_path (relative paths are taken from the
 * current folder). Returns false if the folder cannot be resolved. */
bool mesh_files_init(struct mesh_files *f, const char *mesh_path, bool allow_outside);

/* Whether path lies in the folder: lexically (no file system access, so
 * the answer does not depend on whether the file exists). */
bool mesh_files_inside(const struct mesh_files *f, const char *path);

/* Whether an existing path, its symlinks resolved, lies in the folder. */
bool mesh_files_really_inside(const struct mesh_files *f, const char *path);

/* Opens path for reading if it is a regular file inside the folder (both
 * checks above), the mesh file itself, or anywhere if allowed; returns the
 * descriptor or -1. O_NONBLOCK while opening, so a FIFO does not block
 * before it is refused. */
int mesh_files_open(const struct mesh_files *f, const char *path);

/* An Assimp file system (aiImportFileExWithProperties's pFS) that opens
 * only what mesh_files_open opens, for reading. f must outlive the import. */
struct aiFileIO mesh_files_assimp_io(struct mesh_files *f);

#endif
