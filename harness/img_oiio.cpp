/* Image files and image comparison through OpenImageIO 2.4, behind the C
 * interface of harness/img.h. This is the project's one C++ file.
 *
 * Rules every function here keeps:
 *   - No C++ exception crosses the C boundary: each extern "C" function runs
 *     its body inside guarded(), which turns bad_alloc into ERR_NOMEM and any
 *     other exception into ERR_EXTERNAL with its text.
 *   - Every OpenImageIO error is fetched (object->geterror() or the global
 *     OIIO::geterror()), both to name it in our message and because OIIO
 *     otherwise keeps it pending and prints it at exit.
 *   - img_write never leaves a half-written file under the caller's name: it
 *     writes a temporary file beside the target (same folder, so rename() is
 *     atomic), syncs it, renames it over the target, and removes it on any
 *     failure, so an existing file survives a failed write untouched.
 *
 * Writing: formats that hold floats (OpenEXR, TIFF, HDR, PFM, FITS) get
 * 32-bit float pixels, so a write/read round trip is exact; every other
 * format gets 8 bits per channel, clamped to [0, 1] and rounded by OIIO. No
 * colour-space conversion happens in either direction, and colours with an
 * alpha channel are neither premultiplied on reading nor divided on writing
 * ("oiio:UnassociatedAlpha"): the numbers in the buffer are the numbers in the
 * file. */
/* cell/err.h has no C++ guards of its own; its functions are C. */
extern "C" {
#include "cell/err.h"
}
#include "harness/img.h"
#include "harness/outpath.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace {

using OIIO::ImageBuf;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::ROI;
using OIIO::TypeDesc;

/* Largest image we allocate, in channel values (2^31 floats = 8 GiB), so a
 * corrupt header cannot make us ask for an absurd buffer. */
constexpr uint64_t IMG_MAX_VALUES = uint64_t(1) << 31;
/* More channels than any image this project writes or reads sensibly. */
constexpr uint32_t IMG_MAX_CHANNELS = 64;
/* Attempts at finding an unused temporary name before giving up. */

struct malloc_deleter {
    void operator()(void *p) const { std::free(p); }
};
template <typename T> using malloc_ptr = std::unique_ptr<T, malloc_deleter>;

template <typename T> malloc_ptr<T> malloc_array(uint64_t n)
{
    void *p = std::malloc(n ? size_t(n) * sizeof(T) : 1);
    if (!p)
        throw std::bad_alloc();
    return malloc_ptr<T>(static_cast<T *>(p));
}

/* OIIO messages can span lines; ours are one line. */
std::string one_line(std::string s)
{
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        s.pop_back();
    for (char &c : s)
        if (c == '\n')
            c = ' ';
    return s.empty() ? std::string("no message from OpenImageIO") : s;
}

/* What every read asks of OIIO: colours as stored. By default OIIO
 * premultiplies the colour of a file with unassociated alpha (PNG, TGA) by
 * its alpha, which would darken every texel of a texture with alpha. */
ImageSpec read_config()
{
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

/* The global OIIO error (set when create/open fails before an object exists). */
std::string global_error() { return one_line(OIIO::geterror()); }

/* Runs body; an escaping exception becomes a status and a message. */
template <typename F> enum err_status guarded(struct err *e, const char *what, F body)
{
    try {
        return body();
    } catch (const std::bad_alloc &) {
        return err_set(e, ERR_NOMEM, "%s: out of memory", what);
    } catch (const std::exception &ex) {
        return err_set(e, ERR_EXTERNAL, "%s: OpenImageIO failed: %s", what, ex.what());
    } catch (...) {
        return err_set(e, ERR_EXTERNAL, "%s: OpenImageIO failed with an unknown exception", what);
    }
}

/* width * height * channels, or 0 if it is zero or more than IMG_MAX_VALUES. */
uint64_t values_of(uint64_t w, uint64_t h, uint64_t c)
{
    if (w == 0 || h == 0 || c == 0 || c > IMG_MAX_CHANNELS)
        return 0;
    if (w > IMG_MAX_VALUES / h || w * h > IMG_MAX_VALUES / c)
        return 0;
    return w * h * c;
}

bool holds_floats(const char *format)
{
    static const char *const names[] = {"openexr", "tiff", "hdr", "pfm", "fits"};
    for (const char *n : names)
        if (std::strcmp(format, n) == 0)
            return true;
    return false;
}

std::string folder_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? std::string("/") : path.substr(0, slash);
}

/* Flushes a closed file's data to disk, so the rename that follows cannot
 * publish a file whose contents are still only in the page cache. */
bool sync_file(const std::string &name)
{
    int fd = open(name.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return false;
    bool ok = fsync(fd) == 0;
    close(fd);
    return ok;
}

enum err_status write_impl(const char *path, const float *pixels, uint32_t width,
                           uint32_t height, uint32_t channels, struct err *e)
{
    if (!path || !*path)
        return err_set(e, ERR_USAGE, "img_write: no file name given");
    if (!pixels)
        return err_set(e, ERR_USAGE, "cannot write image '%s': no pixels given", path);
    uint64_t n = values_of(width, height, channels);
    if (n == 0)
        return err_set(e, ERR_USAGE,
                       "cannot write image '%s': %ux%u with %u channels is empty or larger than "
                       "%llu values or %u channels",
                       path, width, height, channels, (unsigned long long)IMG_MAX_VALUES,
                       IMG_MAX_CHANNELS);
    const std::string target(path);
    auto out = ImageOutput::create(target);
    if (!out) {
        std::string why = global_error();
        return err_set(e, ERR_USAGE,
                       "cannot write image '%s': no image format for its extension (%s)", path,
                       why.c_str());
    }
    const char *format = out->format_name();
    ImageSpec spec(int(width), int(height), int(channels),
                   holds_floats(format) ? TypeDesc::FLOAT : TypeDesc::UINT8);
    if (channels >= 4)
        spec.alpha_channel = 3;
    /* Our colours are not premultiplied: store them as given, do not divide. */
    spec.attribute("oiio:UnassociatedAlpha", 1);

    /* 8-bit formats: NaN has no defined conversion, so it is written as 0. */
    const float *data = pixels;
    malloc_ptr<float> clean;
    if (spec.format == TypeDesc::UINT8) {
        clean = malloc_array<float>(n);
        for (uint64_t i = 0; i < n; i++)
            clean.get()[i] = std::isnan(pixels[i]) ? 0.0f : pixels[i];
        data = clean.get();
    }

    /* OpenImageIO opens its output by name: it writes into a private folder
     * beside the target (outpath_temp_folder), so nothing can be planted
     * where it writes, and the finished file is renamed over the target. */
    char dir[4200], tmp[4500];
    if (!outpath_temp_folder(path, dir, sizeof dir, tmp, sizeof tmp))
        return err_set(e, ERR_IO, "cannot write image '%s': cannot create a folder in '%s': %s",
                       path, folder_of(target).c_str(), std::strerror(errno));
    /* From here on the temporary folder exists; every failure removes it. */
    std::string why;
    bool ok = out->open(tmp, spec);
    if (ok)
        ok = out->write_image(TypeDesc::FLOAT, data);
    bool closed = out->close();
    if (!ok || !closed) {
        why = one_line(out->geterror());
        outpath_discard(tmp, dir);
        return err_set(e, ERR_IO, "cannot write image '%s' (%s, %ux%u, %u channels): %s", path,
                       format, width, height, channels, why.c_str());
    }
    out.reset();
    struct stat old;
    if (stat(path, &old) == 0 && S_ISREG(old.st_mode))
        chmod(tmp, old.st_mode & 07777); /* a rewrite keeps the file's permissions */
    if (!sync_file(tmp)) {
        int saved = errno;
        outpath_discard(tmp, dir);
        return err_set(e, ERR_IO, "cannot write image '%s': %s", path, std::strerror(saved));
    }
    if (outpath_publish(tmp, dir, path) != 0)
        return err_set(e, ERR_IO, "cannot write image '%s': %s", path, std::strerror(errno));
    return ERR_OK;
}

/* Checks an opened image's size before anything is allocated for it. */
enum err_status check_spec(const char *name, const ImageSpec &spec, uint64_t *values,
                           struct err *e)
{
    if (spec.depth > 1)
        return err_set(e, ERR_INPUT, "image '%s' is a %dx%dx%d volume, not a 2D image", name,
                       spec.width, spec.height, spec.depth);
    uint64_t n = spec.width > 0 && spec.height > 0 && spec.nchannels > 0
                     ? values_of(uint64_t(spec.width), uint64_t(spec.height),
                                 uint64_t(spec.nchannels))
                     : 0;
    if (n == 0)
        return err_set(e, ERR_INPUT,
                       "image '%s' is %dx%d with %d channels: empty, or more than %llu values or "
                       "%u channels",
                       name, spec.width, spec.height, spec.nchannels,
                       (unsigned long long)IMG_MAX_VALUES, IMG_MAX_CHANNELS);
    *values = n;
    return ERR_OK;
}

enum err_status read_impl(const char *path, struct img *out, struct err *e)
{
    *out = img{0, 0, 0, nullptr};
    if (!path || !*path)
        return err_set(e, ERR_USAGE, "img_read: no file name given");
    const ImageSpec config = read_config();
    auto in = ImageInput::open(std::string(path), &config);
    if (!in) {
        std::string why = global_error();
        return err_set(e, ERR_INPUT, "cannot read image '%s': %s", path, why.c_str());
    }
    const ImageSpec &spec = in->spec();
    uint64_t n = 0;
    if (check_spec(path, spec, &n, e) != ERR_OK)
        return e ? e->status : ERR_INPUT;
    auto px = malloc_array<float>(n);
    if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, px.get())) {
        std::string why = one_line(in->geterror());
        return err_set(e, ERR_INPUT, "cannot read image '%s': %s", path, why.c_str());
    }
    out->width = uint32_t(spec.width);
    out->height = uint32_t(spec.height);
    out->channels = uint32_t(spec.nchannels);
    out->pixels = px.release();
    return ERR_OK;
}

/* Reads an opened image as RGBA8: grey is replicated, a missing alpha is 255,
 * channels beyond colour and alpha are dropped. */
enum err_status rgba8_from(ImageInput &in, const char *name, uint64_t max_texels, uint8_t **rgba,
                           uint32_t *width, uint32_t *height, struct err *e)
{
    const ImageSpec &spec = in.spec();
    uint64_t n = 0;
    if (check_spec(name, spec, &n, e) != ERR_OK)
        return e ? e->status : ERR_INPUT;
    if (uint64_t(spec.width) * uint64_t(spec.height) > max_texels)
        return err_set(e, ERR_INPUT, "image '%s' is %dx%d, more than %llu texels; not decoded",
                       name, spec.width, spec.height, (unsigned long long)max_texels);
    const int nch = spec.nchannels;
    auto raw = malloc_array<uint8_t>(n);
    if (!in.read_image(0, 0, 0, nch, TypeDesc::UINT8, raw.get())) {
        std::string why = one_line(in.geterror());
        return err_set(e, ERR_INPUT, "cannot read image '%s': %s", name, why.c_str());
    }
    int alpha = spec.alpha_channel;
    if (alpha < 0 && (nch == 2 || nch >= 4))
        alpha = nch == 2 ? 1 : 3; /* grey+alpha, RGBA: the usual layouts when unlabelled */
    const int colour = (alpha >= 0 && alpha < 3) ? alpha : (nch < 3 ? nch : 3);
    const uint64_t pixels = uint64_t(spec.width) * uint64_t(spec.height);
    auto texels = malloc_array<uint8_t>(pixels * 4);
    for (uint64_t p = 0; p < pixels; p++) {
        const uint8_t *s = raw.get() + p * uint64_t(nch);
        uint8_t *d = texels.get() + p * 4;
        for (int c = 0; c < 3; c++)
            d[c] = colour >= 3 ? s[c] : s[0];
        d[3] = alpha >= 0 ? s[alpha] : 255;
    }
    *width = uint32_t(spec.width);
    *height = uint32_t(spec.height);
    *rgba = texels.release();
    return ERR_OK;
}

/* Wraps a struct img as an ImageBuf without copying (read-only use). */
ImageBuf wrap(const struct img *im)
{
    ImageSpec spec(int(im->width), int(im->height), int(im->channels), TypeDesc::FLOAT);
    return ImageBuf(spec, const_cast<float *>(im->pixels));
}

enum err_status check_pair(const char *what, const struct img *a, const struct img *b,
                           struct err *e)
{
    if (!a || !b || !a->pixels || !b->pixels)
        return err_set(e, ERR_USAGE, "%s: an image has no pixels", what);
    if (values_of(a->width, a->height, a->channels) == 0 ||
        values_of(b->width, b->height, b->channels) == 0)
        return err_set(e, ERR_USAGE, "%s: an image is empty or too large", what);
    if (a->width != b->width || a->height != b->height)
        return err_set(e, ERR_INPUT, "%s: the images differ in size (%ux%u and %ux%u)", what,
                       a->width, a->height, b->width, b->height);
    return ERR_OK;
}

} // namespace

extern "C" {

enum err_status img_write(const char *path, const float *pixels, uint32_t width,
                          uint32_t height, uint32_t channels, struct err *e)
{
    return guarded(e, path ? path : "img_write",
                   [&] { return write_impl(path, pixels, width, height, channels, e); });
}

enum err_status img_read(const char *path, struct img *out, struct err *e)
{
    return guarded(e, path ? path : "img_read", [&] { return read_impl(path, out, e); });
}

enum err_status img_read_rgba8(const char *path, uint64_t max_texels, uint8_t **rgba,
                               uint32_t *width, uint32_t *height, struct err *e)
{
    *rgba = nullptr;
    *width = *height = 0;
    return guarded(e, path ? path : "img_read_rgba8", [&]() -> enum err_status {
        if (!path || !*path)
            return err_set(e, ERR_USAGE, "img_read_rgba8: no file name given");
        const ImageSpec config = read_config();
        auto in = ImageInput::open(std::string(path), &config);
        if (!in) {
            std::string why = global_error();
            return err_set(e, ERR_INPUT, "cannot read image '%s': %s", path, why.c_str());
        }
        return rgba8_from(*in, path, max_texels, rgba, width, height, e);
    });
}

enum err_status img_read_rgba8_memory(const void *data, size_t size, const char *format,
                                      const char *name, uint64_t max_texels, uint8_t **rgba,
                                      uint32_t *width, uint32_t *height, struct err *e)
{
    *rgba = nullptr;
    *width = *height = 0;
    const char *label = name && *name ? name : "image in memory";
    return guarded(e, label, [&]() -> enum err_status {
        if (!data || size == 0)
            return err_set(e, ERR_INPUT, "image '%s' in memory is empty", label);
        /* OIIO picks a reader by the name's extension first; the name is
         * never opened as a file when a proxy is given. */
        std::string hint = "memory.";
        hint += format && *format ? format : "unknown";
        OIIO::Filesystem::IOMemReader proxy(data, size);
        /* The proxy goes in the configuration too: with a configuration
         * given, OIIO 2.4's JPEG reader looks for it only there. */
        ImageSpec config = read_config();
        OIIO::Filesystem::IOProxy *proxy_ptr = &proxy;
        config.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy_ptr);
        auto in = ImageInput::open(hint, &config, &proxy);
        if (!in) {
            std::string why = global_error();
            return err_set(e, ERR_INPUT, "cannot decode image '%s' (%zu bytes in memory): %s",
                           label, size, why.c_str());
        }
        return rgba8_from(*in, label, max_texels, rgba, width, height, e);
    });
}

enum err_status img_compare(const struct img *a, const struct img *b, double threshold,
                            struct img_diff *d, struct err *e)
{
    return guarded(e, "img_compare", [&]() -> enum err_status {
        if (check_pair("img_compare", a, b, e) != ERR_OK)
            return e ? e->status : ERR_USAGE;
        const int nch = int(a->channels < b->channels ? a->channels : b->channels);
        ImageBuf A = wrap(a), B = wrap(b);
        ROI roi(0, int(a->width), 0, int(a->height), 0, 1, 0, nch);
        const float t = float(threshold);
        OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(A, B, t, t, roi);
        /* OIIO 2.4 sets r.error whenever a pixel fails the threshold, so it
         * is not an error here; a real failure leaves a message on a buffer. */
        if (A.has_error() || B.has_error()) {
            std::string why = one_line(A.geterror() + " " + B.geterror());
            return err_set(e, ERR_EXTERNAL, "img_compare: %s", why.c_str());
        }
        d->rmse = r.rms_error;
        /* Peak 1.0, so the number means the same for every format. */
        d->psnr = r.rms_error > 0.0 ? 20.0 * std::log10(1.0 / r.rms_error)
                                    : std::numeric_limits<double>::infinity();
        d->max_error = r.maxerror;
        d->pixels_over = uint64_t(r.nfail);
        d->pixels = uint64_t(a->width) * a->height;
        return ERR_OK;
    });
}

enum err_status img_difference(const struct img *a, const struct img *b, float gain,
                               struct img *out, struct err *e)
{
    *out = img{0, 0, 0, nullptr};
    return guarded(e, "img_difference", [&]() -> enum err_status {
        if (check_pair("img_difference", a, b, e) != ERR_OK)
            return e ? e->status : ERR_USAGE;
        const uint32_t nch = a->channels < b->channels ? a->channels : b->channels;
        ImageBuf A = wrap(a), B = wrap(b);
        ROI roi(0, int(a->width), 0, int(a->height), 0, 1, 0, int(nch));
        ImageBuf diff;
        bool ok = OIIO::ImageBufAlgo::absdiff(diff, A, B, roi) &&
                  OIIO::ImageBufAlgo::mul(diff, diff, gain);
        if (!ok) {
            std::string why = one_line(diff.geterror());
            return err_set(e, ERR_EXTERNAL, "img_difference: %s", why.c_str());
        }
        const uint64_t n = uint64_t(a->width) * a->height * nch;
        auto px = malloc_array<float>(n);
        if (!diff.get_pixels(roi, TypeDesc::FLOAT, px.get())) {
            std::string why = one_line(diff.geterror());
            return err_set(e, ERR_EXTERNAL, "img_difference: %s", why.c_str());
        }
        /* Clamped here, not by ImageBufAlgo::clamp, which turns NaN into 0:
         * a NaN in either image is as different as it gets. */
        for (uint64_t i = 0; i < n; i++) {
            float &v = px.get()[i];
            v = std::isnan(v) ? 1.0f : std::min(std::max(v, 0.0f), 1.0f);
        }
        out->width = a->width;
        out->height = a->height;
        out->channels = nch;
        out->pixels = px.release();
        return ERR_OK;
    });
}

enum err_status img_resize(const struct img *im, uint32_t width, uint32_t height, struct img *out,
                           struct err *e)
{
    *out = img{0, 0, 0, nullptr};
    return guarded(e, "img_resize", [&]() -> enum err_status {
        if (!im || !im->pixels || !width || !height)
            return err_set(e, ERR_USAGE, "img_resize: no image, or a size of 0");
        ImageBuf A = wrap(im);
        ImageSpec spec(int(width), int(height), int(im->channels), TypeDesc::FLOAT);
        ImageBuf R(spec);
        if (!OIIO::ImageBufAlgo::resize(R, A)) {
            std::string why = one_line(R.geterror());
            return err_set(e, ERR_EXTERNAL, "img_resize: %s", why.c_str());
        }
        const uint64_t n = uint64_t(width) * height * im->channels;
        auto px = malloc_array<float>(n);
        if (!R.get_pixels(R.roi(), TypeDesc::FLOAT, px.get())) {
            std::string why = one_line(R.geterror());
            return err_set(e, ERR_EXTERNAL, "img_resize: %s", why.c_str());
        }
        out->width = width;
        out->height = height;
        out->channels = im->channels;
        out->pixels = px.release();
        return ERR_OK;
    });
}

void img_free(struct img *im)
{
    if (!im)
        return;
    std::free(im->pixels);
    *im = img{0, 0, 0, nullptr};
}

enum err_status img_check_format(const char *path, struct err *e)
{
    return guarded(e, path ? path : "img_check_format", [&]() -> enum err_status {
        if (!path || !*path)
            return err_set(e, ERR_USAGE, "img_check_format: no file name given");
        if (!ImageOutput::create(std::string(path))) {
            std::string why = global_error();
            return err_set(e, ERR_USAGE, "cannot write image '%s': no image format for its "
                                         "extension (%s)", path, why.c_str());
        }
        return ERR_OK;
    });
}

void img_use_one_thread(void)
{
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", -1); /* OpenEXR's own pool: none */
}

} // extern "C"
