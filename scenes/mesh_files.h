/* The files a mesh file may make us read: the mesh itself, and what it
 * names (an OBJ's mtllib, a glTF's buffers, textures). They must lie in the
 * mesh's folder or below it, unless the user allows more: a downloaded
 * model that names "../../../../etc/passwd" or "/home/you/.ssh/id_rsa" as
 * its texture is not followed, and the warning it gets is the same whether
 * that file exists or not.
 *
 * The kernel enforces it: a file is opened relative to the folder with
 * openat2(RESOLVE_BENEATH), so no "..", absolute link or symbolic link can
 * lead out of the folder, and what is checked is what is opened. Only
 * regular files are kept (opened without blocking and without becoming a
 * controlling terminal), so a FIFO or a device named like a texture
 * cannot block the load. */
#ifndef CELLRT_SCENES_MESH_FILES_H
#define CELLRT_SCENES_MESH_FILES_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct aiFileIO;

/* The folder files are confined to. */
struct mesh_files {
    char root[PATH_MAX];      /* the mesh's folder, absolute, lexically normalised, with '/' */
    char real_root[PATH_MAX]; /* the same through realpath (symlinks resolved), with '/' */
    char real_mesh[PATH_MAX]; /* the mesh file through realpath: always readable */
    int root_fd;              /* the folder, opened (O_PATH); -1 if none */
    bool allow_outside;       /* --allow-outside-textures: no confinement */
};

/* Confines to the folder of mesh_path (relative paths are taken from the
 * current folder). Returns false if the folder cannot be opened. */
bool mesh_files_init(struct mesh_files *f, const char *mesh_path, bool allow_outside);

/* Closes what mesh_files_init opened. */
void mesh_files_release(struct mesh_files *f);

/* Whether path names a place in the folder, lexically (no file system
 * access, so the answer does not depend on whether the file exists). */
bool mesh_files_inside(const struct mesh_files *f, const char *path);

/* Opens path for reading if it is a regular file in the folder, the mesh
 * file itself, or anywhere if allowed; returns the descriptor, or -1 with
 * errno set (EACCES for a place outside the folder). */
int mesh_files_open(const struct mesh_files *f, const char *path);

/* The whole of a file mesh_files_open opens (malloc'd, at most max bytes;
 * the caller frees it); NULL with errno set (EFBIG past max). */
unsigned char *mesh_files_read(const struct mesh_files *f, const char *path, size_t max,
                               size_t *size);

/* An Assimp file system (aiImportFileExWithProperties's pFS) that opens
 * only what mesh_files_open opens, for reading. f must outlive the import. */
struct aiFileIO mesh_files_assimp_io(struct mesh_files *f);

#endif
