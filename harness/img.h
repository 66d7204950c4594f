/* Image files through OpenImageIO (harness/img_oiio.cpp is the one C++ file
 * with this C interface). Pixels are float, row-major, top row first, as
 * stored: no colour-space conversion, and colours with alpha are neither
 * premultiplied on reading nor divided on writing. */
#ifndef CELLRT_IMG_H
#define CELLRT_IMG_H

#include <stddef.h>
#include <stdint.h>

#include "cell/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An image in memory. */
struct img {
    uint32_t width, height, channels;
    float *pixels; /* width * height * channels */
};

/* Writes pixels to path (format from the extension: .png, .exr, .tif, ...).
 * EXR, TIFF, HDR, PFM and FITS get 32-bit floats; other formats 8 bits, with
 * values clamped to [0, 1], rounded, and NaN written as 0. Writes to a
 * temporary file in the same folder and renames it, so an existing file is
 * never half-written, and after a failure it is unchanged. Errors: an unknown
 * extension is ERR_USAGE, a place that cannot be written ERR_IO; both name path. */
enum err_status img_write(const char *path, const float *pixels, uint32_t width,
                          uint32_t height, uint32_t channels, struct err *e);

/* ERR_USAGE naming path unless OpenImageIO has a writer for its extension. */
enum err_status img_check_format(const char *path, struct err *e);

/* Reads any image OpenImageIO knows into *out (channels as in the file;
 * img_free releases it). A missing or malformed file is ERR_INPUT, with the
 * path and OpenImageIO's message. */
enum err_status img_read(const char *path, struct img *out, struct err *e);

/* Reads an image as RGBA8 (grey and RGB expanded, alpha 255 if absent), for
 * textures. *rgba is malloc'd, top row first; the caller frees it with
 * free(). An image of more than max_texels pixels is ERR_INPUT, found from
 * its header before anything is decoded or allocated for it. */
enum err_status img_read_rgba8(const char *path, uint64_t max_texels, uint8_t **rgba,
                               uint32_t *width, uint32_t *height, struct err *e);

/* As img_read_rgba8, from an image file held in memory (a PNG or JPEG embedded
 * in a glTF binary). format ("png", "jpg"; NULL or "" if unknown) picks the
 * reader to try first, then every reader that can read from memory is tried;
 * name says in error messages where the bytes came from. */
enum err_status img_read_rgba8_memory(const void *data, size_t size, const char *format,
                                      const char *name, uint64_t max_texels, uint8_t **rgba,
                                      uint32_t *width, uint32_t *height, struct err *e);

/* Has OpenImageIO decode on the calling thread only. A forked child needs
 * it: the thread pool its parent may have started did not come along. */
void img_use_one_thread(void);

/* Differences of two images of the same size over their first channels
 * (the smaller channel count), from OpenImageIO's ImageBufAlgo::compare. */
struct img_diff {
    double rmse;
    double psnr;      /* dB, infinite when identical; peak 1.0 */
    double max_error;
    uint64_t pixels_over; /* pixels whose error exceeds the threshold */
    uint64_t pixels;
};

/* Compares a and b; pixels_over counts pixels with a channel error above
 * threshold. Images of different sizes are ERR_INPUT. */
enum err_status img_compare(const struct img *a, const struct img *b, double threshold,
                            struct img_diff *d, struct err *e);

/* |a - b| per channel, scaled by gain and clamped to [0, 1], into *out (the
 * smaller channel count; a NaN in either image gives 1; img_free releases it). */
enum err_status img_difference(const struct img *a, const struct img *b, float gain,
                               struct img *out, struct err *e);

/* Frees im->pixels and zeroes *im (NULL is fine). */
/* im resampled to width x height (OpenImageIO's default filter) into *out. */
enum err_status img_resize(const struct img *im, uint32_t width, uint32_t height, struct img *out,
                           struct err *e);

void img_free(struct img *im);

#ifdef __cplusplus
}
#endif

#endif
