/* Cheap checks of a mesh file before any importer sees it: see
 * mesh_import.h. They read the header only and fail fast, with a message
 * that says what is wrong, on what would otherwise hang Assimp 5.2 or have
 * it allocate for counts the file cannot hold. What they pass can still be
 * malformed; that is what the sandboxed import (import.c) is for. */
#include "scenes/mesh_import.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

/* Smallest number of bytes one vertex or one face takes in a text OFF file. */
#define OFF_MIN_LINE 2
/* Bytes of a PLY header read; end_header must come within them. */
#define PLY_MAX_HEADER 65536
/* Smallest number of bytes one value takes in an ASCII PLY body ("0 "). */
#define PLY_ASCII_MIN_VALUE 2


/* Reads up to size - 1 bytes of the file's start into buf (NUL-terminated);
 * returns the bytes read, or -1 (Assimp will say why it cannot be opened). */
static long read_head(const char *path, char *buf, size_t size)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        return -1;
    size_t n = 0;
    while (n < size - 1) {
        ssize_t r = read(fd, buf + n, size - 1 - n);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            break;
        n += (size_t)r;
    }
    close(fd);
    buf[n] = '\0';
    return (long)n;
}

/* Assimp 5.2.5's OFF reader trusts the vertex count in the header and
 * allocates for it before reading a line (invalid/OutOfMemory.off asks for
 * 16 GB and keeps the machine busy for minutes). A file cannot hold more
 * vertices or faces than it has lines, so a header that claims more is
 * rejected here. Files that neither start with the OFF keyword nor are
 * named .off pass unchecked. */
static enum err_status check_off(const char *path, const char *buf, long long size,
                                 struct err *e)
{
    const char *p = buf;
    /* Comments and blank space before the header keyword. */
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
            p++;
        if (*p != '#')
            break;
        while (*p && *p != '\n')
            p++;
    }
    /* The keyword: [ST][C][N][4][n]OFF. */
    const char *k = p;
    if (k[0] == 'S' && k[1] == 'T')
        k += 2;
    if (*k == 'C')
        k++;
    if (*k == 'N')
        k++;
    if (*k == '4')
        k++;
    const int dimension = *k == 'n';
    if (dimension)
        k++;
    if (strncmp(k, "OFF", 3) == 0)
        p = k + 3;
    else if (!mesh_ends_with_ci(path, ".off"))
        return ERR_OK; /* Assimp also reads an OFF file without its keyword, by name */
    char *end = NULL;
    if (dimension) {
        strtoull(p, &end, 10); /* the number of coordinates per vertex */
        p = end;
    }
    errno = 0;
    unsigned long long nv = strtoull(p, &end, 10);
    if (end == p)
        return ERR_OK;
    p = end;
    unsigned long long nf = strtoull(p, &end, 10);
    if (end == p)
        return ERR_OK;
    unsigned long long most = (unsigned long long)size / OFF_MIN_LINE;
    if (errno == ERANGE || nv > most || nf > most || nv + nf > most)
        return err_set(e, ERR_INPUT,
                       "mesh '%s': its OFF header claims %llu vertices and %llu faces, more than "
                       "a file of %lld bytes can hold",
                       path, nv, nf, size);
    return ERR_OK;
}

static uint64_t mul_sat(uint64_t a, uint64_t b)
{
    uint64_t r;
    return __builtin_mul_overflow(a, b, &r) ? UINT64_MAX : r;
}

static uint64_t add_sat(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

/* Bytes of a PLY scalar type, 0 if unknown (the names Assimp 5.2 reads). */
static unsigned ply_type_bytes(const char *t)
{
    static const struct {
        const char *name;
        unsigned bytes;
    } types[] = {{"char", 1},   {"uchar", 1},   {"int8", 1},    {"uint8", 1},  {"short", 2},
                 {"ushort", 2}, {"int16", 2},   {"uint16", 2},  {"int", 4},    {"uint", 4},
                 {"int32", 4},  {"uint32", 4},  {"float", 4},   {"float32", 4}, {"double", 8},
                 {"float64", 8}};
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (strcmp(t, types[i].name) == 0)
            return types[i].bytes;
    return 0;
}

/* The next line of a header, its words split at blanks: up to max words
 * into w (NUL-terminated in place). Returns the word count, -1 at the end
 * of the buffer without a newline. */
static int ply_line(char **at, char **w, int max)
{
    char *p = *at, *nl = strchr(p, '\n');
    if (!nl)
        return -1;
    *nl = '\0';
    if (nl > p && nl[-1] == '\r')
        nl[-1] = '\0';
    *at = nl + 1;
    int n = 0;
    for (char *save = NULL, *t = strtok_r(p, " \t", &save); t && n < max;
         t = strtok_r(NULL, " \t", &save))
        w[n++] = t;
    return n;
}

/* Assimp 5.2's PLY reader hangs on a header without end_header (21 bytes,
 * "ply\nformat ascii 1.0\n", are enough), crashes on some of them in its
 * binary reader, and allocates for element counts before reading them. A
 * header must therefore be complete and declare no more elements than the
 * bytes after it can hold: in binary each element takes its scalars' bytes
 * and its lists' count bytes at least, in ASCII two bytes per value, and
 * every element one byte at least. The check applies to every file that
 * starts as Assimp's PLY reader wants ("ply" in any case, whatever follows
 * on the line), whatever its name; Assimp refuses the rest as PLY itself. */
static enum err_status check_ply(const char *path, char *buf, long n, long long size,
                                 struct err *e)
{
    if (n < 3 || strncasecmp(buf, "ply", 3) != 0)
        return ERR_OK;
    /* The header is text up to its end_header line; binary data may follow. */
    const char *stop = memmem(buf, (size_t)n, "\nend_header", 11);
    if (stop && memchr(buf, '\0', (size_t)(stop - buf)))
        return err_set(e, ERR_INPUT, "mesh '%s': its PLY header holds a NUL byte", path);
    char *at = buf, *w[8];
    int binary = -1, ended = 0;
    uint64_t need = 0, per_item = 0, count = 0;
    char element[64] = "";
    for (int line = 1; !ended; line++) {
        int nw = ply_line(&at, w, 8);
        if (nw < 0)
            return err_set(e, ERR_INPUT,
                           "mesh '%s': its PLY header has no end_header line%s", path,
                           n >= PLY_MAX_HEADER - 1 ? " in its first 64 KiB" : "");
        if (line == 1 || nw == 0 || strcmp(w[0], "comment") == 0 ||
            strcmp(w[0], "obj_info") == 0)
            continue;
        if (strcmp(w[0], "format") == 0) {
            if (nw < 2 || (strcmp(w[1], "ascii") && strcmp(w[1], "binary_little_endian") &&
                           strcmp(w[1], "binary_big_endian")))
                return err_set(e, ERR_INPUT,
                               "mesh '%s': PLY header line %d: unknown format '%s' (ascii, "
                               "binary_little_endian, binary_big_endian)",
                               path, line, nw < 2 ? "" : w[1]);
            binary = strcmp(w[1], "ascii") != 0;
        } else if (strcmp(w[0], "element") == 0 || strcmp(w[0], "end_header") == 0) {
            /* The element before, now that its properties are known; one
             * without properties is still a line or a byte per item. */
            need = add_sat(need, mul_sat(count, per_item ? per_item : 1));
            per_item = count = 0;
            if (strcmp(w[0], "end_header") == 0) {
                ended = 1;
                break;
            }
            char *end = NULL;
            errno = 0;
            if (nw >= 3 && w[2][0] != '-')
                count = strtoull(w[2], &end, 10);
            if (nw < 3 || w[2][0] == '-' || end == w[2] || *end || errno == ERANGE)
                return err_set(e, ERR_INPUT,
                               "mesh '%s': PLY header line %d: expected 'element NAME COUNT'",
                               path, line);
            snprintf(element, sizeof element, "%s", w[1]);
        } else if (strcmp(w[0], "property") == 0) {
            if (binary < 0 || !element[0])
                return err_set(e, ERR_INPUT,
                               "mesh '%s': PLY header line %d: a property before its format "
                               "or element",
                               path, line);
            int list = nw >= 2 && strcmp(w[1], "list") == 0;
            if ((list && nw < 5) || (!list && nw < 3))
                return err_set(e, ERR_INPUT,
                               "mesh '%s': PLY header line %d: expected 'property TYPE NAME' or "
                               "'property list TYPE TYPE NAME'",
                               path, line);
            /* A type Assimp does not know, it skips; count it as one byte. */
            unsigned bytes = ply_type_bytes(list ? w[2] : w[1]);
            per_item += binary ? (bytes ? bytes : 1) : PLY_ASCII_MIN_VALUE;
        }
        /* Other lines ("Created by Blender3D" in real files) Assimp skips, as here. */
    }
    if (binary < 0)
        return err_set(e, ERR_INPUT, "mesh '%s': its PLY header has no format line", path);
    long long body = size - (long long)(at - buf);
    if (need > (uint64_t)body + 1) /* + 1: the last value needs no separator */
        return err_set(e, ERR_INPUT,
                       "mesh '%s': its PLY header declares elements that need at least %.4g "
                       "bytes, but only %lld bytes follow it",
                       path, (double)need, body);
    return ERR_OK;
}

enum err_status mesh_check_file(const char *path, struct err *e)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return err_set(e, ERR_INPUT, "mesh '%s': %s", path, strerror(errno));
    if (!S_ISREG(st.st_mode))
        return err_set(e, ERR_INPUT, "mesh '%s' is not a regular file", path);
    if (st.st_size == 0)
        return err_set(e, ERR_INPUT, "mesh '%s' is empty (0 bytes)", path);
    char *buf = malloc(PLY_MAX_HEADER);
    if (!buf)
        return err_set(e, ERR_NOMEM, "mesh '%s': out of memory", path);
    long n = read_head(path, buf, PLY_MAX_HEADER);
    enum err_status st2 = ERR_OK;
    if (n >= 0)
        st2 = check_off(path, buf, (long long)st.st_size, e);
    if (n >= 0 && st2 == ERR_OK)
        st2 = check_ply(path, buf, n, (long long)st.st_size, e);
    free(buf);
    return st2;
}
