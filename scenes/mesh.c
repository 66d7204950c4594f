/* Mesh files (OBJ + MTL, PLY, glTF 2 / glb, and everything else Assimp reads)
 * loaded through Assimp's C API into the scene model of scene.h.
 *
 * What comes across, and how:
 *   - Geometry: Assimp triangulates polygons, joins identical vertices, keeps
 *     the file's normals or makes smooth ones (hard edges above
 *     MESH_SMOOTHING_ANGLE_DEG stay hard), and drops point and line
 *     primitives. Node transforms are applied here, by walking the node graph,
 *     not by aiProcess_PreTransformVertices: that step in Assimp 5.2 moves a
 *     camera's look-at direction by the node's translation as if it were a
 *     point and dereferences the node it finds by the camera's name without a
 *     check. Walking the graph ourselves applies each node's world transform
 *     to every mesh it places (instances included), to normals by the inverse
 *     transpose, and to cameras and lights the same way. A mirroring
 *     transform reverses the triangle's vertex order so that its geometric
 *     normal keeps pointing the way its vertex normals do.
 *   - Non-finite coordinates are refused as Assimp read them, before any
 *     post-processing step runs (check_finite_vertices): its
 *     JoinIdenticalVertices would merge a NaN vertex into a neighbour.
 *   - Texture coordinates: channel 0, as Assimp delivers them: (0, 0) is the
 *     bottom-left of the image (OpenGL), which is what scene.h and the shader
 *     expect. Assimp's glTF importer already flips glTF's top-left v, so no
 *     aiProcess_FlipUVs.
 *   - Materials, by MTL name (other formats' equivalents as Assimp maps them):
 *       diffuse   = Kd (MESH_DEFAULT_DIFFUSE grey if missing);
 *       ambient   = Ka, or MESH_AMBIENT_OF_DIFFUSE x Kd if Ka is black or missing;
 *       specular  = Ks, times Assimp's shininess strength where a format has one;
 *       shininess = Ns, at least 1 (MESH_DEFAULT_SHININESS if missing or 0);
 *       transmit  = 1 - opacity. AI_MATKEY_OPACITY holds MTL d (or 1 - Tr);
 *                   a glTF material with alphaMode OPAQUE or MASK is opaque, and
 *                   glTF transmission counts; AI_MATKEY_TRANSPARENCYFACTOR is
 *                   the fallback for formats with no opacity. Opacity 0 (an
 *                   invisible surface) is read as opaque, with a warning: it is
 *                   the mark of an inverted convention (Collada from 3ds Max,
 *                   MTL "Tr 1" meant as opaque), not a wish;
 *       ior       = Ni (1.0 if missing);
 *       reflect   = OBJ: illum 3..7 (ray-traced reflection on) give
 *                   AI_MATKEY_REFLECTIVITY if present, else the largest
 *                   component of Ks; other illum values give 0. Other formats:
 *                   reflectivity x reflective colour when both are given, or
 *                   for PBR (glTF) metallic x (1 - roughness)^2.
 *   - Textures: the first diffuse (or glTF base-colour) texture. A path is
 *     relative to the mesh file's folder ('\' read as '/'); if it is not found
 *     there, its file name alone is looked for in that folder, in any case.
 *     Each file is decoded once however many materials use it. "*N" names embedded
 *     texture N: compressed ones (PNG, JPEG in a glb) are decoded by
 *     OpenImageIO from memory, uncompressed ones are Assimp's BGRA texels.
 *     A texture that is missing or cannot be decoded is a warning on stderr
 *     and leaves its material untextured: a mesh is still worth rendering
 *     (and timing) without its decoration, and collections of OBJ files often
 *     reference textures they do not ship.
 *   - Camera: the file's first perspective camera, through its node's
 *     transform; otherwise scene_default_camera(). Lights: the file's point
 *     and spot lights (spots as points), up to SCENE_MAX_LIGHTS; otherwise
 *     scene_default_light(). Lights cast shadows when params->shadows is 1.
 *
 * Errors (ERR_INPUT unless said): a missing, empty, unreadable or malformed
 * file (with Assimp's message); no triangles, or only a skeleton;
 * non-finite coordinates (as read, and after transforms in scene_finalize);
 * a node graph deeper than MESH_MAX_NODE_DEPTH; more
 * triangles than the scene model holds (ERR_LIMIT). Nothing leaks on any path:
 * the Assimp scene is released and the half-built scene freed. */
#include "scenes/scene.h"

#include <assimp/GltfMaterial.h>
#include <assimp/ObjMaterial.h>
#include <assimp/cfileio.h>
#include <assimp/cimport.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "harness/img.h"
#include "scenes/mesh_files.h"
#include "scenes/mesh_import.h"

/* Normals Assimp generates are smoothed across edges flatter than this. */
#define MESH_SMOOTHING_ANGLE_DEG 80.0f
/* Ambient reflectance as a multiple of Kd when a material gives no Ka. The
 * scene's ambient light (0.1) is the fraction that reaches the image; a
 * smaller factor here would leave the sides no light reaches black. */
#define MESH_AMBIENT_OF_DIFFUSE 1.0f
/* Diffuse colour of a material that gives none. */
#define MESH_DEFAULT_DIFFUSE 0.8f
/* Phong exponent of a material that gives none (or 0). */
#define MESH_DEFAULT_SHININESS 32.0f
/* Largest texture file read (a float EXR of SCENE_MAX_TEXELS is 1 GiB). */
#define MESH_MAX_TEXTURE_FILE ((size_t)1 << 30)
/* Deepest node graph followed; deeper is taken for a malformed file. */
#define MESH_MAX_NODE_DEPTH 1024
/* Aspect ratio assumed for a camera whose file gives none (the paper's 1280x1024). */
#define MESH_DEFAULT_ASPECT 1.25f
/* Most triangles one file may bring, as scene_reserve() allows. */
#define MESH_MAX_TRIS (UINT32_MAX / 2)

/* One texture already loaded, by the resolved file path or "*N". */
struct mesh_tex {
    char *key;
    int32_t index; /* into scene.textures, or -1 if it could not be loaded */
};

struct mesh_loader {
    const char *path;
    char dir[PATH_MAX];            /* the mesh file's folder, with a trailing '/' */
    int gltf;                      /* the file is glTF (its camera conventions differ) */
    const struct scene_params *params;
    const struct scene_load_desc *desc;
    struct mesh_files files;       /* what the mesh may make us read */
    const struct aiScene *ai;
    struct scene *s;
    int32_t *materials;            /* aiScene material -> scene material, -1 until used */
    struct mesh_tex *tex;
    uint32_t ntex, cap_tex;
    uint64_t ntris;                /* triangles counted in the node graph */
    uint64_t skeleton_tris;        /* of which in skeletons Assimp made up (not added) */
    int have_camera;
    struct err *e;
};


static int is_identity(const struct aiMatrix4x4 *m)
{
    struct aiMatrix4x4 id;
    aiIdentityMatrix4(&id);
    return memcmp(m, &id, sizeof id) == 0;
}

static int finite_v(const struct aiVector3D *v)
{
    return isfinite(v->x) && isfinite(v->y) && isfinite(v->z);
}

/* A point through the full transform. */
static struct aiVector3D xform_point(const struct aiMatrix4x4 *m, struct aiVector3D p)
{
    aiTransformVecByMatrix4(&p, m);
    return p;
}

/* A direction through the upper 3x3 only. */
static struct aiVector3D xform_dir(const struct aiMatrix4x4 *m, struct aiVector3D d)
{
    struct aiMatrix3x3 r;
    aiMatrix3FromMatrix4(&r, m);
    aiTransformVecByMatrix3(&d, &r);
    return d;
}

/* Counts the triangles the node graph places (instances count again). */
static enum err_status count_tris(struct mesh_loader *L, const struct aiNode *node, int depth)
{
    if (depth > MESH_MAX_NODE_DEPTH)
        return err_set(L->e, ERR_INPUT, "mesh '%s': its node graph is deeper than %d levels",
                       L->path, MESH_MAX_NODE_DEPTH);
    for (unsigned i = 0; i < node->mNumMeshes; i++) {
        if (node->mMeshes[i] >= L->ai->mNumMeshes)
            return err_set(L->e, ERR_INPUT, "mesh '%s': node '%s' places mesh %u of %u",
                           L->path, node->mName.data, node->mMeshes[i], L->ai->mNumMeshes);
        const struct aiMesh *m = L->ai->mMeshes[node->mMeshes[i]];
        if (m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)
            L->ntris += m->mNumFaces;
        if (L->ntris > MESH_MAX_TRIS)
            return err_set(L->e, ERR_LIMIT,
                           "mesh '%s': more than %u triangles (with instances), more than this "
                           "tool handles",
                           L->path, (unsigned)MESH_MAX_TRIS);
    }
    for (unsigned c = 0; c < node->mNumChildren; c++)
        if (count_tris(L, node->mChildren[c], depth + 1) != ERR_OK)
            return L->e->status;
    return ERR_OK;
}

/* Finds the node named name and its world transform (parent first). */
static const struct aiNode *find_node(const struct aiNode *node, const char *name,
                                      const struct aiMatrix4x4 *parent, struct aiMatrix4x4 *world,
                                      int depth)
{
    if (depth > MESH_MAX_NODE_DEPTH)
        return NULL;
    struct aiMatrix4x4 w = *parent;
    aiMultiplyMatrix4(&w, &node->mTransformation);
    if (strcmp(node->mName.data, name) == 0) {
        *world = w;
        return node;
    }
    for (unsigned c = 0; c < node->mNumChildren; c++) {
        const struct aiNode *hit = find_node(node->mChildren[c], name, &w, world, depth + 1);
        if (hit)
            return hit;
    }
    return NULL;
}

/* The world transform of the node named name; identity if there is none. */
static struct aiMatrix4x4 node_world(const struct mesh_loader *L, const char *name)
{
    struct aiMatrix4x4 id, world;
    aiIdentityMatrix4(&id);
    world = id;
    if (!find_node(L->ai->mRootNode, name, &id, &world, 0))
        world = id;
    return world;
}

/* A problem that does not stop the load, on stderr. */
static void warn(const struct mesh_loader *L, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void warn(const struct mesh_loader *L, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "warning: mesh '%s': ", L->path);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* a followed by b into out; 0 if it does not fit. */
static int join(char *out, size_t size, const char *a, const char *b)
{
    int n = snprintf(out, size, "%s%s", a, b);
    return n >= 0 && (size_t)n < size;
}

static void slashes(char *p)
{
    for (; *p; p++)
        if (*p == '\\')
            *p = '/';
}

static int is_file(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

enum texture_file { TEXTURE_FOUND, TEXTURE_NOT_FOUND, TEXTURE_OUTSIDE };

/* Finds the texture file a mesh names as ref: ref itself, relative to the
 * mesh's folder unless absolute ('\\' read as '/'), if it lies in the
 * mesh's folder (mesh_files.h); else ref's file name in the mesh's folder,
 * in any case: exporters write paths of the author's machine, and Windows
 * tools write names in whatever case. Returns TEXTURE_FOUND with the path
 * in out; else out holds the first path tried, and TEXTURE_OUTSIDE says it
 * lay outside the folder and was not looked at. */
static enum texture_file find_texture_file(const struct mesh_loader *L, const char *ref,
                                           char *out, size_t size)
{
    char rel[PATH_MAX], cand[PATH_MAX];
    out[0] = '\0';
    if (!join(rel, sizeof rel, "", ref))
        return TEXTURE_NOT_FOUND;
    slashes(rel);
    if (!join(out, size, rel[0] == '/' ? "" : L->dir, rel))
        return TEXTURE_NOT_FOUND;
    const bool inside = mesh_files_inside(&L->files, out);
    if (inside && is_file(out))
        return TEXTURE_FOUND;
    const char *base = strrchr(rel, '/');
    base = base ? base + 1 : rel;
    int found = join(cand, sizeof cand, L->dir, base) && is_file(cand);
    DIR *d = found ? NULL : opendir(L->dir[0] ? L->dir : ".");
    if (d) {
        for (struct dirent *de; !found && (de = readdir(d)) != NULL;)
            found = strcasecmp(de->d_name, base) == 0 &&
                    join(cand, sizeof cand, L->dir, de->d_name) && is_file(cand);
        closedir(d);
    }
    if (found && join(out, size, "", cand))
        return TEXTURE_FOUND;
    return inside ? TEXTURE_NOT_FOUND : TEXTURE_OUTSIDE;
}

/* Remembers a texture's index under key (so each file is decoded once). */
static enum err_status tex_remember(struct mesh_loader *L, const char *key, int32_t index)
{
    if (L->ntex == L->cap_tex) {
        uint32_t cap = L->cap_tex ? 2 * L->cap_tex : 8;
        struct mesh_tex *t = realloc(L->tex, cap * sizeof *t);
        if (!t)
            return err_set(L->e, ERR_NOMEM, "mesh '%s': out of memory", L->path);
        L->tex = t;
        L->cap_tex = cap;
    }
    char *k = strdup(key);
    if (!k)
        return err_set(L->e, ERR_NOMEM, "mesh '%s': out of memory", L->path);
    L->tex[L->ntex++] = (struct mesh_tex){k, index};
    return ERR_OK;
}

/* Adds decoded RGBA8 texels as a texture; a refusal (too large) is a warning. */
static enum err_status tex_add(struct mesh_loader *L, const char *what, uint8_t *rgba,
                               uint32_t w, uint32_t h, int32_t *index)
{
    struct err te = {0};
    *index = scene_add_texture_image(L->s, w, h, rgba, &te);
    free(rgba);
    if (*index >= 0)
        return ERR_OK;
    if (te.status == ERR_NOMEM)
        return err_set(L->e, ERR_NOMEM, "mesh '%s': %s", L->path, te.msg);
    warn(L, "texture %s not used: %s", what, te.msg);
    return ERR_OK;
}

/* Embedded texture n ("*n" in a glb), decoded to a scene texture. */
static enum err_status tex_embedded(struct mesh_loader *L, unsigned n, int32_t *index)
{
    const struct aiTexture *t = L->ai->mTextures[n];
    char what[64];
    snprintf(what, sizeof what, "*%u (embedded)", n);
    uint8_t *rgba = NULL;
    uint32_t w = 0, h = 0;
    if (t->mHeight == 0) {
        /* Compressed: mWidth bytes of a PNG, JPEG, ... file. */
        char name[PATH_MAX + 64];
        snprintf(name, sizeof name, "%s, embedded texture %u", L->path, n);
        struct err te = {0};
        if (img_read_rgba8_memory(t->pcData, t->mWidth, t->achFormatHint, name,
                                  SCENE_MAX_TEXELS, &rgba, &w, &h, &te) != ERR_OK) {
            if (te.status == ERR_NOMEM)
                return err_set(L->e, ERR_NOMEM, "mesh '%s': %s", L->path, te.msg);
            warn(L, "texture %s not used: %s", what, te.msg);
            return ERR_OK;
        }
    } else {
        /* Uncompressed: mWidth x mHeight texels, B, G, R, A. */
        w = t->mWidth;
        h = t->mHeight;
        if ((uint64_t)w * h > SCENE_MAX_TEXELS) {
            warn(L, "embedded texture %u is %ux%u, more than %llu texels; not used", n, w, h,
                 (unsigned long long)SCENE_MAX_TEXELS);
            return ERR_OK;
        }
        rgba = malloc((size_t)w * h * 4);
        if (!rgba)
            return err_set(L->e, ERR_NOMEM, "mesh '%s': out of memory for a texture", L->path);
        for (size_t i = 0; i < (size_t)w * h; i++) {
            rgba[4 * i + 0] = t->pcData[i].r;
            rgba[4 * i + 1] = t->pcData[i].g;
            rgba[4 * i + 2] = t->pcData[i].b;
            rgba[4 * i + 3] = t->pcData[i].a;
        }
    }
    return tex_add(L, what, rgba, w, h, index);
}

/* The scene texture for a material's texture reference ref; -1 if none. */
static enum err_status texture_for(struct mesh_loader *L, const char *material, const char *ref,
                                   int32_t *index)
{
    *index = -1;
    char key[PATH_MAX];
    unsigned embedded = UINT_MAX;
    if (ref[0] == '*') {
        char *end = NULL;
        unsigned long n = strtoul(ref + 1, &end, 10);
        if (end != ref + 1 && *end == '\0' && n < L->ai->mNumTextures)
            embedded = (unsigned)n;
    } else {
        /* Some formats embed textures under their file names. */
        const char *base = ref;
        for (const char *c = ref; *c; c++)
            if (*c == '/' || *c == '\\')
                base = c + 1;
        for (unsigned t = 0; t < L->ai->mNumTextures && embedded == UINT_MAX; t++) {
            const char *fn = L->ai->mTextures[t]->mFilename.data;
            if (fn[0] && (strcmp(fn, ref) == 0 || strcmp(fn, base) == 0))
                embedded = t;
        }
    }
    enum texture_file found = TEXTURE_FOUND;
    if (embedded != UINT_MAX)
        snprintf(key, sizeof key, "*%u", embedded);
    else
        found = find_texture_file(L, ref, key, sizeof key);
    for (uint32_t i = 0; i < L->ntex; i++)
        if (strcmp(L->tex[i].key, key) == 0) {
            *index = L->tex[i].index;
            return ERR_OK;
        }
    enum err_status st = ERR_OK;
    if (embedded != UINT_MAX) {
        st = tex_embedded(L, embedded, index);
    } else if (found == TEXTURE_OUTSIDE) {
        warn(L, "material '%s': texture '%s' lies outside the mesh's folder and is not read "
                "(--allow-outside-textures reads it), and its file name is not in '%s'; the "
                "material is untextured",
             material, ref, L->dir[0] ? L->dir : "./");
    } else if (found == TEXTURE_NOT_FOUND) {
        warn(L, "material '%s': texture '%s' not found (looked for '%s', and for its file name "
                "in any case in '%s'); the material is untextured",
             material, ref, key, L->dir[0] ? L->dir : "./");
    } else {
        /* Read through mesh_files (what was found is what is opened, and
         * inside the folder), decoded from memory. */
        uint8_t *rgba = NULL;
        uint32_t w = 0, h = 0;
        struct err te = {0};
        size_t n = 0;
        unsigned char *bytes = mesh_files_read(&L->files, key, MESH_MAX_TEXTURE_FILE, &n);
        const char *dot = strrchr(key, '.');
        if (!bytes)
            warn(L, "material '%s': texture '%s' cannot be read (%s); the material is untextured",
                 material, key,
                 errno == EACCES ? "not a regular file in the mesh's folder" : strerror(errno));
        else if (img_read_rgba8_memory(bytes, n, dot ? dot + 1 : NULL, key, SCENE_MAX_TEXELS,
                                       &rgba, &w, &h, &te) == ERR_OK)
            st = tex_add(L, key, rgba, w, h, index);
        else if (te.status == ERR_NOMEM)
            st = err_set(L->e, ERR_NOMEM, "mesh '%s': %s", L->path, te.msg);
        else
            warn(L, "material '%s': %s; the material is untextured", material, te.msg);
        free(bytes);
    }
    if (st != ERR_OK)
        return st;
    return tex_remember(L, key, *index);
}

static int get_float(const struct aiMaterial *m, const char *key, unsigned type, unsigned idx,
                     float *out)
{
    float v = 0.0f;
    unsigned n = 1;
    if (aiGetMaterialFloatArray(m, key, type, idx, &v, &n) != aiReturn_SUCCESS || n < 1)
        return 0;
    *out = v;
    return 1;
}

/* A colour property; a NaN, infinite or negative component reads as 0, so a
 * broken file cannot put NaN into every pixel that sees it. */
static int get_color(const struct aiMaterial *m, const char *key, unsigned type, unsigned idx,
                     float out[3])
{
    struct aiColor4D c;
    if (aiGetMaterialColor(m, key, type, idx, &c) != aiReturn_SUCCESS)
        return 0;
    const float rgb[3] = {c.r, c.g, c.b};
    for (int k = 0; k < 3; k++)
        out[k] = isfinite(rgb[k]) && rgb[k] > 0.0f ? rgb[k] : 0.0f;
    return 1;
}

static float clamp01(float x) { return isfinite(x) ? fminf(fmaxf(x, 0.0f), 1.0f) : 0.0f; }

static float max3(const float c[3]) { return fmaxf(c[0], fmaxf(c[1], c[2])); }

/* Converts Assimp material i to a scene material (mapping in the file comment). */
static enum err_status convert_material(struct mesh_loader *L, unsigned i, int32_t *out)
{
    const struct aiMaterial *am = L->ai->mMaterials[i];
    struct aiString name = {0};
    if (aiGetMaterialString(am, AI_MATKEY_NAME, &name) != aiReturn_SUCCESS)
        snprintf(name.data, sizeof name.data, "#%u", i);
    struct material m;
    memset(&m, 0, sizeof m);
    m.texture = -1;
    m.ior = 1.0f;

    if (!get_color(am, AI_MATKEY_COLOR_DIFFUSE, m.diffuse))
        m.diffuse[0] = m.diffuse[1] = m.diffuse[2] = MESH_DEFAULT_DIFFUSE;
    if (!get_color(am, AI_MATKEY_COLOR_AMBIENT, m.ambient) || max3(m.ambient) <= 0.0f)
        for (int k = 0; k < 3; k++)
            m.ambient[k] = MESH_AMBIENT_OF_DIFFUSE * m.diffuse[k];
    get_color(am, AI_MATKEY_COLOR_SPECULAR, m.specular);
    float strength;
    if (get_float(am, AI_MATKEY_SHININESS_STRENGTH, &strength) && isfinite(strength) &&
        strength >= 0.0f)
        for (int k = 0; k < 3; k++)
            m.specular[k] *= strength;
    float ns = 0.0f;
    m.shininess = get_float(am, AI_MATKEY_SHININESS, &ns) && isfinite(ns) && ns > 0.0f
                      ? fmaxf(ns, 1.0f)
                      : MESH_DEFAULT_SHININESS;

    /* Transparency. */
    float opacity = 1.0f, factor = 0.0f;
    struct aiString alpha_mode = {0};
    int gltf_opaque = aiGetMaterialString(am, AI_MATKEY_GLTF_ALPHAMODE, &alpha_mode) ==
                          aiReturn_SUCCESS &&
                      strcmp(alpha_mode.data, "BLEND") != 0;
    if (get_float(am, AI_MATKEY_OPACITY, &opacity)) {
        m.transmit = gltf_opaque ? 0.0f : clamp01(1.0f - opacity);
        if (m.transmit >= 1.0f) {
            /* An invisible surface is almost never what a file means: it is
             * the mark of an inverted convention (Collada's transparency as
             * 3ds Max writes it, MTL d written as if it were Tr). */
            warn(L, "material '%s': opacity 0 (invisible) read as opaque, the inverted "
                    "convention such files almost always have",
                 name.data);
            m.transmit = 0.0f;
        }
    } else if (get_float(am, AI_MATKEY_TRANSPARENCYFACTOR, &factor)) {
        m.transmit = clamp01(factor);
    }
    if (get_float(am, AI_MATKEY_TRANSMISSION_FACTOR, &factor))
        m.transmit = fmaxf(m.transmit, clamp01(factor));
    float ior;
    if (get_float(am, AI_MATKEY_REFRACTI, &ior) && isfinite(ior) && ior > 0.0f)
        m.ior = ior;

    /* Mirror reflection. */
    int illum = 0;
    unsigned one = 1;
    float reflectivity = 0.0f, reflective[3];
    int has_reflectivity = get_float(am, AI_MATKEY_REFLECTIVITY, &reflectivity);
    if (aiGetMaterialIntegerArray(am, AI_MATKEY_OBJ_ILLUM, &illum, &one) == aiReturn_SUCCESS) {
        /* MTL: illum 3..7 switch ray-traced reflection on, scaled by Ks. */
        if (illum >= 3 && illum <= 7)
            m.reflect = clamp01(has_reflectivity && reflectivity > 0.0f ? reflectivity
                                                                         : max3(m.specular));
    } else if (has_reflectivity && get_color(am, AI_MATKEY_COLOR_REFLECTIVE, reflective)) {
        m.reflect = clamp01(reflectivity * max3(reflective));
    } else {
        float metallic, roughness = 1.0f;
        if (get_float(am, AI_MATKEY_METALLIC_FACTOR, &metallic)) {
            get_float(am, AI_MATKEY_ROUGHNESS_FACTOR, &roughness);
            float smooth = clamp01(1.0f - roughness);
            m.reflect = clamp01(metallic) * smooth * smooth;
        }
    }

    /* Diffuse texture (glTF: base colour). */
    struct aiString tex = {0};
    if (aiGetMaterialTexture(am, aiTextureType_DIFFUSE, 0, &tex, NULL, NULL, NULL, NULL, NULL,
                             NULL) == aiReturn_SUCCESS ||
        aiGetMaterialTexture(am, aiTextureType_BASE_COLOR, 0, &tex, NULL, NULL, NULL, NULL,
                             NULL, NULL) == aiReturn_SUCCESS) {
        if (tex.data[0] && texture_for(L, name.data, tex.data, &m.texture) != ERR_OK)
            return L->e->status;
    }
    *out = scene_add_material(L->s, &m, L->e);
    return *out < 0 ? (L->e->status) : ERR_OK;
}

/* Whether mesh m is one Assimp made up to show a skeleton: MD5 and SMD
 * animation files ignore AI_CONFIG_IMPORT_NO_SKELETON_MESHES, and their
 * SkeletonMeshBuilder leaves a scene of that one mesh, with bones, and the
 * one material it creates, "SkeletonMaterial". Not geometry to render. */
static int is_made_up_skeleton(const struct mesh_loader *L, const struct aiMesh *m)
{
    if (L->ai->mNumMeshes != 1 || L->ai->mNumMaterials != 1 || m->mNumBones == 0 ||
        m->mMaterialIndex != 0)
        return 0;
    struct aiString name = {0};
    return aiGetMaterialString(L->ai->mMaterials[m->mMaterialIndex], AI_MATKEY_NAME, &name) ==
               aiReturn_SUCCESS &&
           strcmp(name.data, "SkeletonMaterial") == 0;
}

/* Adds the triangles of mesh mi placed with world transform w. */
static enum err_status add_mesh(struct mesh_loader *L, unsigned mi, const struct aiMatrix4x4 *w)
{
    const struct aiMesh *m = L->ai->mMeshes[mi];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !m->mVertices)
        return ERR_OK;
    if (is_made_up_skeleton(L, m)) {
        L->skeleton_tris += m->mNumFaces;
        return ERR_OK;
    }
    if (m->mMaterialIndex >= L->ai->mNumMaterials)
        return err_set(L->e, ERR_INPUT, "mesh '%s': mesh %u uses material %u of %u", L->path, mi,
                       m->mMaterialIndex, L->ai->mNumMaterials);
    int32_t *mat = &L->materials[m->mMaterialIndex];
    if (*mat < 0 && convert_material(L, m->mMaterialIndex, mat) != ERR_OK)
        return L->e->status;

    const int identity = is_identity(w);
    struct aiMatrix3x3 nm; /* normals: inverse transpose of the upper 3x3 */
    aiMatrix3FromMatrix4(&nm, w);
    const float det = aiMatrix3Determinant(&nm);
    const int invertible = det != 0.0f && isfinite(det);
    if (!identity && invertible) {
        aiMatrix3Inverse(&nm);
        aiTransposeMatrix3(&nm);
    }
    const int mirror = det < 0.0f; /* keeps geometric and vertex normals on one side */
    const struct aiVector3D *uv = m->mTextureCoords[0];

    for (unsigned f = 0; f < m->mNumFaces; f++) {
        const struct aiFace *face = &m->mFaces[f];
        if (face->mNumIndices != 3)
            continue; /* points and lines SortByPType did not split off */
        float v[3][3], n[3][3], t[3][2];
        for (int k = 0; k < 3; k++) {
            unsigned idx = face->mIndices[mirror && k ? 3 - k : k];
            if (idx >= m->mNumVertices)
                return err_set(L->e, ERR_INPUT,
                               "mesh '%s': mesh %u face %u uses vertex %u of %u", L->path, mi, f,
                               idx, m->mNumVertices);
            struct aiVector3D p = m->mVertices[idx];
            if (!identity) /* finite here (check_finite_vertices); a transform that
                              overflows is scene_finalize's to report */
                p = xform_point(w, p);
            v[k][0] = p.x, v[k][1] = p.y, v[k][2] = p.z;
            if (m->mNormals) {
                struct aiVector3D q = m->mNormals[idx];
                if (!identity && invertible)
                    aiTransformVecByMatrix3(&q, &nm);
                else if (!identity)
                    q = (struct aiVector3D){0, 0, 0}; /* flattened: the face's normal */
                n[k][0] = q.x, n[k][1] = q.y, n[k][2] = q.z;
            }
            if (uv) {
                t[k][0] = uv[idx].x;
                t[k][1] = uv[idx].y;
            }
        }
        if (scene_add_triangle(L->s, (const float(*)[3])v,
                               m->mNormals ? (const float(*)[3])n : NULL,
                               uv ? (const float(*)[2])t : NULL, (uint32_t)*mat, L->e) != ERR_OK)
            return L->e->status;
    }
    return ERR_OK;
}

/* Walks the node graph, placing every mesh with its node's world transform. */
static enum err_status add_node(struct mesh_loader *L, const struct aiNode *node,
                                const struct aiMatrix4x4 *parent, int depth)
{
    if (depth > MESH_MAX_NODE_DEPTH)
        return err_set(L->e, ERR_INPUT, "mesh '%s': its node graph is deeper than %d levels",
                       L->path, MESH_MAX_NODE_DEPTH);
    struct aiMatrix4x4 w = *parent;
    aiMultiplyMatrix4(&w, &node->mTransformation);
    for (unsigned i = 0; i < node->mNumMeshes; i++)
        if (add_mesh(L, node->mMeshes[i], &w) != ERR_OK)
            return L->e->status;
    for (unsigned c = 0; c < node->mNumChildren; c++)
        if (add_node(L, node->mChildren[c], &w, depth + 1) != ERR_OK)
            return L->e->status;
    return ERR_OK;
}

/* The vertical field of view of an Assimp camera, in degrees. Assimp's
 * importers store the full horizontal angle in mHorizontalFOV (whatever the
 * header says), except glTF, which stores yfov x aspect. */
static float camera_fov_y(const struct mesh_loader *L, const struct aiCamera *c)
{
    const float h = c->mHorizontalFOV;
    float y;
    if (L->gltf)
        y = c->mAspect > 0.0f ? h / c->mAspect : h;
    else
        y = 2.0f * atanf(tanf(0.5f * h) / (c->mAspect > 0.0f ? c->mAspect : MESH_DEFAULT_ASPECT));
    return y * (180.0f / (float)M_PI);
}

/* The file's first usable perspective camera, if any. */
static void take_camera(struct mesh_loader *L)
{
    for (unsigned i = 0; i < L->ai->mNumCameras; i++) {
        const struct aiCamera *c = L->ai->mCameras[i];
        if (c->mOrthographicWidth > 0.0f || !(c->mHorizontalFOV > 0.0f))
            continue; /* orthographic: the scene model has pinhole cameras only */
        struct aiMatrix4x4 w = node_world(L, c->mName.data);
        /* glTF places a camera at its node's origin; Assimp 5.2 also copies
         * the node's translation into mPosition, which would count it twice. */
        struct aiVector3D local = L->gltf ? (struct aiVector3D){0, 0, 0} : c->mPosition;
        struct aiVector3D eye = xform_point(&w, local);
        struct aiVector3D dir = xform_dir(&w, c->mLookAt);
        struct aiVector3D up = xform_dir(&w, c->mUp);
        /* A node's scale (Collada's unit conversion, say) scales dir and up too. */
        float len = sqrtf(dir.x * dir.x + dir.y * dir.y + dir.z * dir.z);
        float up_len = sqrtf(up.x * up.x + up.y * up.y + up.z * up.z);
        const struct camera cam = {{eye.x, eye.y, eye.z},
                                   {eye.x + dir.x / len, eye.y + dir.y / len, eye.z + dir.z / len},
                                   {up.x / up_len, up.y / up_len, up.z / up_len},
                                   camera_fov_y(L, c)};
        if (!(len > 0.0f && up_len > 0.0f) || !scene_camera_valid(&cam)) {
            warn(L, "its camera has a non-finite or degenerate placement or field of view; "
                    "using the default camera");
            continue;
        }
        L->s->camera = cam;
        L->have_camera = 1;
        return;
    }
}

/* The file's point lights (spot lights as points). */
static enum err_status take_lights(struct mesh_loader *L)
{
    const int shadows = L->params && L->params->shadows == 1;
    for (unsigned i = 0; i < L->ai->mNumLights; i++) {
        const struct aiLight *l = L->ai->mLights[i];
        if (l->mType != aiLightSource_POINT && l->mType != aiLightSource_SPOT)
            continue; /* directional, ambient and area lights have no point to put */
        if (L->s->nlights == SCENE_MAX_LIGHTS) {
            warn(L, "more lights than the scene model holds; the rest are ignored");
            break;
        }
        struct aiMatrix4x4 w = node_world(L, l->mName.data);
        struct aiVector3D p = xform_point(&w, l->mPosition);
        float pos[3] = {p.x, p.y, p.z};
        float col[3] = {l->mColorDiffuse.r, l->mColorDiffuse.g, l->mColorDiffuse.b};
        if (!finite_v(&p) || !isfinite(col[0]) || !isfinite(col[1]) || !isfinite(col[2])) {
            warn(L, "a light has a non-finite position or colour; ignored");
            continue;
        }
        if (max3(col) <= 0.0f)
            continue;
        if (scene_add_light(L->s, pos, col, shadows, L->e) != ERR_OK)
            return L->e->status;
    }
    return ERR_OK;
}

static void loader_free(struct mesh_loader *L)
{
    mesh_files_release(&L->files);
    for (uint32_t i = 0; i < L->ntex; i++)
        free(L->tex[i].key);
    free(L->tex);
    free(L->materials);
    if (L->ai)
        aiReleaseImport(L->ai);
}

/* The first non-finite vertex of Assimp's meshes as read from the file,
 * before any post-processing: JoinIdenticalVertices can merge a NaN vertex
 * into a neighbour (whether it does depends on the vertex order), which
 * would turn a file with NaN into a silently degenerate triangle. */
static enum err_status check_finite_vertices(struct mesh_loader *L)
{
    for (unsigned m = 0; m < L->ai->mNumMeshes; m++) {
        const struct aiMesh *mesh = L->ai->mMeshes[m];
        for (unsigned v = 0; mesh->mVertices && v < mesh->mNumVertices; v++)
            if (!finite_v(&mesh->mVertices[v]))
                return err_set(L->e, ERR_INPUT,
                               "mesh '%s': vertex %u of its mesh %u has a non-finite "
                               "coordinate (%g, %g, %g)",
                               L->path, v, m, (double)mesh->mVertices[v].x,
                               (double)mesh->mVertices[v].y, (double)mesh->mVertices[v].z);
    }
    return ERR_OK;
}

static enum err_status load(struct mesh_loader *L)
{
    const char *path = L->path;
    const char *slash = strrchr(path, '/');
    if (slash)
        snprintf(L->dir, sizeof L->dir, "%.*s/", (int)(slash - path), path);
    L->gltf = mesh_ends_with_ci(path, ".gltf") || mesh_ends_with_ci(path, ".glb");
    if (!mesh_files_init(&L->files, path, L->desc && L->desc->allow_outside_files))
        return err_set(L->e, ERR_INPUT, "mesh '%s': cannot resolve its folder: %s", path,
                       strerror(errno));

    /* SortByPType splits points and lines off into meshes of their own, which
     * add_mesh skips; removing them inside Assimp would turn a file of only
     * lines into Assimp's "No meshes remaining" instead of our "no triangles".
     * The file is read and validated first, post-processed after its
     * vertices are checked (check_finite_vertices). No skeleton meshes:
     * a motion file is not geometry. Assimp reads only through mesh_files. */
    struct aiPropertyStore *props = aiCreatePropertyStore();
    if (!props)
        return err_set(L->e, ERR_NOMEM, "mesh '%s': out of memory", path);
    aiSetImportPropertyFloat(props, AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE,
                             MESH_SMOOTHING_ANGLE_DEG);
    aiSetImportPropertyInteger(props, AI_CONFIG_IMPORT_NO_SKELETON_MESHES, 1);
    struct aiFileIO io = mesh_files_assimp_io(&L->files);
    L->ai = aiImportFileExWithProperties(path, aiProcess_ValidateDataStructure, &io, props);
    aiReleasePropertyStore(props);
    if (!L->ai && strstr(aiGetErrorString(), "mNumMeshes is 0"))
        return err_set(L->e, ERR_INPUT,
                       "mesh '%s' has no triangles: Assimp found no meshes in it (only nodes, "
                       "skeletons, materials, cameras, lights or animation)",
                       path);
    if (!L->ai)
        return err_set(L->e, ERR_INPUT, "cannot load mesh '%s': %s", path, aiGetErrorString());
    if (check_finite_vertices(L) != ERR_OK)
        return L->e->status;
    const unsigned steps = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                           aiProcess_GenSmoothNormals | aiProcess_SortByPType;
    const struct aiScene *done = aiApplyPostProcessing(L->ai, steps);
    if (!done) {
        L->ai = NULL; /* released by Assimp on failure */
        return err_set(L->e, ERR_INPUT, "cannot load mesh '%s': %s", path, aiGetErrorString());
    }
    L->ai = done;
    /* Assimp marks a file incomplete when it holds no geometry (only nodes,
     * materials, cameras or animation). */
    if ((L->ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !L->ai->mRootNode)
        return err_set(L->e, ERR_INPUT,
                       "mesh '%s' has no triangles: Assimp found no geometry in it (only "
                       "nodes, materials, cameras, lights or animation)",
                       path);
    if (count_tris(L, L->ai->mRootNode, 0) != ERR_OK)
        return L->e->status;
    if (L->ntris == 0)
        return err_set(L->e, ERR_INPUT, "mesh '%s' has no triangles%s", path,
                       L->ai->mNumMeshes ? " (its meshes hold only points and lines, or none "
                                           "is placed in its scene)"
                                         : "");

    L->s = scene_new(path);
    L->materials = malloc((L->ai->mNumMaterials ? L->ai->mNumMaterials : 1) * sizeof(int32_t));
    if (!L->s || !L->materials)
        return err_set(L->e, ERR_NOMEM, "mesh '%s': out of memory", path);
    for (unsigned i = 0; i < L->ai->mNumMaterials; i++)
        L->materials[i] = -1;
    if (scene_reserve(L->s, (uint32_t)L->ntris, L->e) != ERR_OK)
        return L->e->status;
    struct aiMatrix4x4 id;
    aiIdentityMatrix4(&id);
    if (add_node(L, L->ai->mRootNode, &id, 0) != ERR_OK)
        return L->e->status;
    if (L->s->ntris == 0)
        return err_set(L->e, ERR_INPUT, "mesh '%s' has no triangles%s", path,
                       L->skeleton_tris ? ": it holds only a skeleton, which Assimp shows as "
                                          "made-up bones (a motion or animation file)"
                                        : "");
    take_camera(L);
    return take_lights(L);
}

enum err_status mesh_import(const char *path, const struct scene_params *params,
                            const struct scene_load_desc *desc, struct scene **out,
                            bool *have_camera, struct err *e)
{
    *out = NULL;
    *have_camera = false;
    struct err local; /* so that every step can read back the status it set */
    struct mesh_loader L = {.path = path, .params = params, .desc = desc, .e = e ? e : &local,
                           .files = {.root_fd = -1}};
    enum err_status st = load(&L);
    if (st != ERR_OK) {
        scene_free(L.s);
        L.s = NULL;
    }
    *out = L.s;
    *have_camera = L.have_camera;
    loader_free(&L);
    return st;
}

enum err_status mesh_finish(struct scene *s, bool have_camera, const struct scene_params *params,
                            struct err *e)
{
    if (scene_finalize(s, e) != ERR_OK)
        return e->status;
    /* The defaults need the bounds scene_finalize computed. */
    if (!have_camera && scene_default_camera(s, e) != ERR_OK)
        return e->status;
    if (s->nlights == 0) {
        if (scene_default_light(s, e) != ERR_OK)
            return e->status;
        if (params && params->shadows == 1) {
            s->lights[0].casts_shadows = 1;
            s->effects |= EFFECT_SHADOWS; /* finalize ran before this light existed */
        }
    }
    return ERR_OK;
}
