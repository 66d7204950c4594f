/* Tests of image I/O and comparison through OpenImageIO (harness/img.h):
 * PNG and EXR round trips, RGBA8 texture reads from files and from memory,
 * compare and difference metrics on hand-made images whose answers are
 * worked out here, and the failure paths: unknown formats, unwritable places,
 * a failed write that must leave the old file alone, missing and garbage
 * files whose errors must name them. */
#include <criterion/criterion.h>

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "harness/img.h"
#include "scenes/scene.h"
#include "tests/tmpdir.h"

/* A texture shipped by Debian's assimp-testmodels (installed by make deps). */
#define SPIDER_JPG "/usr/share/assimp/models/OBJ/SpiderTex.jpg"

/* Number of entries in dir besides . and .. (temporary files left behind?). */
static int entries(const char *dir)
{
    DIR *d = opendir(dir);
    cr_assert_not_null(d);
    int n = 0;
    for (struct dirent *de; (de = readdir(d)) != NULL;)
        if (strcmp(de->d_name, ".") != 0 && strcmp(de->d_name, "..") != 0)
            n++;
    closedir(d);
    return n;
}

static void write_bytes(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f);
    cr_assert_eq(fwrite(data, 1, n, f), n);
    fclose(f);
}

static void *read_bytes(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    cr_assert_not_null(f, "cannot open %s", path);
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    rewind(f);
    void *p = malloc((size_t)len);
    cr_assert_not_null(p);
    cr_assert_eq(fread(p, 1, (size_t)len, f), (size_t)len);
    fclose(f);
    *n = (size_t)len;
    return p;
}

/* A w x h x c image whose values are distinct multiples of 1/255. */
static float *ramp(uint32_t w, uint32_t h, uint32_t c)
{
    float *p = malloc((size_t)w * h * c * sizeof *p);
    cr_assert_not_null(p);
    for (uint32_t i = 0; i < w * h * c; i++)
        p[i] = (float)((i * 37u + 11u) % 256u) / 255.0f;
    return p;
}

Test(img, png_round_trip_is_exact_on_the_8_bit_grid)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    tmpdir_path(path, sizeof path, dir, "ramp.png");
    const uint32_t w = 7, h = 5, c = 3;
    float *px = ramp(w, h, c);
    struct err e = {0};
    cr_assert_eq(img_write(path, px, w, h, c, &e), ERR_OK, "%s", e.msg);
    struct img im;
    cr_assert_eq(img_read(path, &im, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(im.width, w);
    cr_assert_eq(im.height, h);
    cr_assert_eq(im.channels, c);
    for (uint32_t i = 0; i < w * h * c; i++)
        cr_assert_float_eq(im.pixels[i], px[i], 1e-6f, "value %u: %g, wrote %g", i,
                           (double)im.pixels[i], (double)px[i]);
    img_free(&im);
    cr_assert_null(im.pixels);
    free(px);
    tmpdir_remove(dir);
}

Test(img, png_clamps_rounds_and_writes_nan_as_zero)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    tmpdir_path(path, sizeof path, dir, "clamp.png");
    const float px[6] = {-0.5f, 1.5f, 0.5f, 100.0f / 255.0f + 0.3f / 255.0f, NAN, INFINITY};
    struct err e = {0};
    cr_assert_eq(img_write(path, px, 2, 1, 3, &e), ERR_OK, "%s", e.msg);
    struct img im;
    cr_assert_eq(img_read(path, &im, &e), ERR_OK, "%s", e.msg);
    const float want[6] = {0.0f, 1.0f, 128.0f / 255.0f, 100.0f / 255.0f, 0.0f, 1.0f};
    for (int i = 0; i < 6; i++)
        cr_assert_float_eq(im.pixels[i], want[i], 1e-6f, "value %d: %g, want %g", i,
                           (double)im.pixels[i], (double)want[i]);
    img_free(&im);
    tmpdir_remove(dir);
}

Test(img, exr_round_trip_keeps_floats_exactly)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    tmpdir_path(path, sizeof path, dir, "hdr.exr");
    const float px[2 * 2 * 4] = {0.1234567f, -2.5f, 1e5f,    1e-7f, 3.0f,  0.0f,   -0.0f, 0.5f,
                                 1.0f / 3,   7.25f, -1e-3f, 2.0f,  65504, 1e-30f, 42.0f, 1.0f};
    struct err e = {0};
    cr_assert_eq(img_write(path, px, 2, 2, 4, &e), ERR_OK, "%s", e.msg);
    struct img im;
    cr_assert_eq(img_read(path, &im, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(im.width, 2);
    cr_assert_eq(im.height, 2);
    cr_assert_eq(im.channels, 4);
    for (int i = 0; i < 16; i++)
        cr_assert_eq(im.pixels[i], px[i], "value %d: %.9g, wrote %.9g", i, (double)im.pixels[i],
                     (double)px[i]);
    img_free(&im);
    tmpdir_remove(dir);
}

Test(img, rgba8_expands_grey_rgb_and_keeps_alpha)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    struct err e = {0};
    uint8_t *t = NULL;
    uint32_t w = 0, h = 0;

    const float grey[2] = {0.0f, 200.0f / 255.0f};
    tmpdir_path(path, sizeof path, dir, "grey.png");
    cr_assert_eq(img_write(path, grey, 2, 1, 1, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(img_read_rgba8(path, SCENE_MAX_TEXELS, &t, &w, &h, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(w, 2);
    cr_assert_eq(h, 1);
    const uint8_t want_grey[8] = {0, 0, 0, 255, 200, 200, 200, 255};
    cr_assert_arr_eq(t, want_grey, 8);
    free(t);

    const float rgb[6] = {1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
    tmpdir_path(path, sizeof path, dir, "rgb.png");
    cr_assert_eq(img_write(path, rgb, 1, 2, 3, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(img_read_rgba8(path, SCENE_MAX_TEXELS, &t, &w, &h, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(w, 1);
    cr_assert_eq(h, 2);
    const uint8_t want_rgb[8] = {255, 0, 0, 255, 0, 0, 255, 255}; /* top row first */
    cr_assert_arr_eq(t, want_rgb, 8);
    free(t);

    const float rgba[4] = {0.0f, 1.0f, 0.0f, 51.0f / 255.0f};
    tmpdir_path(path, sizeof path, dir, "rgba.png");
    cr_assert_eq(img_write(path, rgba, 1, 1, 4, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(img_read_rgba8(path, SCENE_MAX_TEXELS, &t, &w, &h, &e), ERR_OK, "%s", e.msg);
    const uint8_t want_rgba[4] = {0, 255, 0, 51};
    cr_assert_arr_eq(t, want_rgba, 4);
    free(t);

    const float grey_alpha[2] = {100.0f / 255.0f, 20.0f / 255.0f};
    tmpdir_path(path, sizeof path, dir, "ga.png");
    cr_assert_eq(img_write(path, grey_alpha, 1, 1, 2, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(img_read_rgba8(path, SCENE_MAX_TEXELS, &t, &w, &h, &e), ERR_OK, "%s", e.msg);
    const uint8_t want_ga[4] = {100, 100, 100, 20};
    cr_assert_arr_eq(t, want_ga, 4);
    free(t);
    tmpdir_remove(dir);
}

Test(img, rgba8_from_memory_matches_the_file)
{
    struct err e = {0};
    uint8_t *from_file = NULL, *from_mem = NULL;
    uint32_t w1 = 0, h1 = 0, w2 = 0, h2 = 0;
    cr_assert_eq(img_read_rgba8(SPIDER_JPG, SCENE_MAX_TEXELS, &from_file, &w1, &h1, &e), ERR_OK, "%s", e.msg);
    size_t n = 0;
    void *bytes = read_bytes(SPIDER_JPG, &n);
    cr_assert_eq(img_read_rgba8_memory(bytes, n, "jpg", "spider", SCENE_MAX_TEXELS, &from_mem, &w2, &h2, &e),
                 ERR_OK, "%s", e.msg);
    cr_assert_eq(w1, w2);
    cr_assert_eq(h1, h2);
    cr_assert_eq(memcmp(from_file, from_mem, (size_t)w1 * h1 * 4), 0);
    free(from_mem);
    /* A wrong or missing format hint only changes which reader is tried first. */
    cr_assert_eq(img_read_rgba8_memory(bytes, n, "png", "spider", SCENE_MAX_TEXELS, &from_mem, &w2, &h2, &e),
                 ERR_OK, "%s", e.msg);
    cr_assert_eq(memcmp(from_file, from_mem, (size_t)w1 * h1 * 4), 0);
    free(from_mem);
    cr_assert_eq(img_read_rgba8_memory(bytes, n, NULL, "spider", SCENE_MAX_TEXELS, &from_mem, &w2, &h2, &e),
                 ERR_OK, "%s", e.msg);
    free(from_mem);
    /* A truncated JPEG and bytes that are no image are errors naming the source. */
    cr_assert_eq(img_read_rgba8_memory(bytes, 100, "jpg", "spider-cut", SCENE_MAX_TEXELS, &from_mem, &w2, &h2, &e),
                 ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, "spider-cut"), "%s", e.msg);
    cr_assert_null(from_mem);
    cr_assert_eq(img_read_rgba8_memory("not an image", 12, "png", "junk", SCENE_MAX_TEXELS, &from_mem, &w2, &h2, &e),
                 ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, "junk"), "%s", e.msg);
    cr_assert_eq(img_read_rgba8_memory(bytes, 0, "jpg", "nothing", SCENE_MAX_TEXELS, &from_mem, &w2, &h2, &e),
                 ERR_INPUT);
    free(bytes);
    free(from_file);

    /* A PNG with alpha from memory: colours come back as stored, not premultiplied. */
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    tmpdir_path(path, sizeof path, dir, "alpha.png");
    const float rgba[8] = {1.0f, 0.5f, 0.0f, 0.2f, 0.0f, 0.0f, 1.0f, 1.0f};
    cr_assert_eq(img_write(path, rgba, 2, 1, 4, &e), ERR_OK, "%s", e.msg);
    bytes = read_bytes(path, &n);
    cr_assert_eq(img_read_rgba8_memory(bytes, n, "png", path, SCENE_MAX_TEXELS, &from_mem, &w2, &h2, &e), ERR_OK,
                 "%s", e.msg);
    const uint8_t want[8] = {255, 128, 0, 51, 0, 0, 255, 255};
    cr_assert_eq(w2, 2);
    cr_assert_eq(h2, 1);
    cr_assert_arr_eq(from_mem, want, 8);
    free(from_mem);
    free(bytes);
    tmpdir_remove(dir);
}

/* 4 x 4 RGB images: a ramp, and the same ramp with one value changed by delta. */
static void pair(struct img *a, struct img *b, uint32_t at, float delta)
{
    a->width = b->width = 4;
    a->height = b->height = 4;
    a->channels = b->channels = 3;
    a->pixels = ramp(4, 4, 3);
    b->pixels = ramp(4, 4, 3);
    b->pixels[at] += delta;
}

Test(img, compare_identical_images)
{
    struct img a, b;
    pair(&a, &b, 0, 0.0f);
    struct img_diff d;
    struct err e = {0};
    cr_assert_eq(img_compare(&a, &b, 0.0, &d, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(d.rmse, 0.0);
    cr_assert(isinf(d.psnr) && d.psnr > 0, "psnr %g", d.psnr);
    cr_assert_eq(d.max_error, 0.0);
    cr_assert_eq(d.pixels_over, 0);
    cr_assert_eq(d.pixels, 16);
    img_free(&a);
    img_free(&b);
}

Test(img, compare_one_value_off)
{
    /* One of 48 values off by 0.5: rmse = sqrt(0.25 / 48), psnr = 20 log10(1 / rmse). */
    struct img a, b;
    pair(&a, &b, 17, 0.5f);
    struct img_diff d;
    struct err e = {0};
    cr_assert_eq(img_compare(&a, &b, 0.1, &d, &e), ERR_OK, "%s", e.msg);
    const double rmse = sqrt(0.25 / 48.0);
    cr_assert_float_eq(d.rmse, rmse, 1e-7, "rmse %g, want %g", d.rmse, rmse);
    cr_assert_float_eq(d.psnr, 20.0 * log10(1.0 / rmse), 1e-5, "psnr %g", d.psnr);
    cr_assert_float_eq(d.max_error, 0.5, 1e-6, "max %g", d.max_error);
    cr_assert_eq(d.pixels_over, 1);
    cr_assert_eq(d.pixels, 16);
    /* Below the threshold it is not counted. */
    cr_assert_eq(img_compare(&a, &b, 0.6, &d, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(d.pixels_over, 0);
    /* pixels_over counts pixels, not values: two more values in one other pixel. */
    b.pixels[30] -= 0.25f;
    b.pixels[31] -= 0.25f;
    cr_assert_eq(img_compare(&a, &b, 0.1, &d, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(d.pixels_over, 2);
    cr_assert_float_eq(d.rmse, sqrt((0.25 + 2 * 0.0625) / 48.0), 1e-7, "rmse %g", d.rmse);
    img_free(&a);
    img_free(&b);
}

Test(img, compare_uses_the_common_channels)
{
    struct img a, b;
    pair(&a, &b, 0, 0.0f);
    /* b gets an alpha channel that differs everywhere; only RGB is compared. */
    float *rgba = malloc(16 * 4 * sizeof *rgba);
    cr_assert_not_null(rgba);
    for (int p = 0; p < 16; p++) {
        memcpy(rgba + 4 * p, a.pixels + 3 * p, 3 * sizeof *rgba);
        rgba[4 * p + 3] = 0.75f;
    }
    free(b.pixels);
    b.pixels = rgba;
    b.channels = 4;
    struct img_diff d;
    struct err e = {0};
    cr_assert_eq(img_compare(&a, &b, 0.0, &d, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(d.rmse, 0.0);
    cr_assert_eq(d.pixels_over, 0);
    img_free(&a);
    img_free(&b);
}

Test(img, compare_rejects_different_sizes)
{
    struct img a, b;
    pair(&a, &b, 0, 0.0f);
    b.width = 2;
    b.height = 8;
    struct img_diff d;
    struct err e = {0};
    cr_assert_eq(img_compare(&a, &b, 0.0, &d, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, "4x4"), "%s", e.msg);
    cr_assert_not_null(strstr(e.msg, "2x8"), "%s", e.msg);
    struct img out;
    cr_assert_eq(img_difference(&a, &b, 1.0f, &out, &e), ERR_INPUT);
    cr_assert_null(out.pixels);
    img_free(&a);
    img_free(&b);
}

Test(img, difference_is_scaled_and_clamped)
{
    const float pa[4] = {0.5f, 0.2f, 0.0f, 0.3f}, pb[4] = {0.25f, 0.3f, 1.0f, NAN};
    struct img a = {2, 2, 1, (float *)pa}, b = {2, 2, 1, (float *)pb}, out;
    struct err e = {0};
    cr_assert_eq(img_difference(&a, &b, 2.0f, &out, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(out.width, 2);
    cr_assert_eq(out.height, 2);
    cr_assert_eq(out.channels, 1);
    const float want[4] = {0.5f, 0.2f, 1.0f, 1.0f}; /* |a-b|*2, clamped; NaN shows as 1 */
    for (int i = 0; i < 4; i++)
        cr_assert_float_eq(out.pixels[i], want[i], 1e-6f, "value %d: %g", i,
                           (double)out.pixels[i]);
    img_free(&out);
}

Test(img, unknown_extension_is_a_usage_error_naming_the_path)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    const float px[3] = {0.1f, 0.2f, 0.3f};
    struct err e = {0};
    tmpdir_path(path, sizeof path, dir, "picture.notaformat");
    cr_assert_eq(img_write(path, px, 1, 1, 3, &e), ERR_USAGE);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    tmpdir_path(path, sizeof path, dir, "no_extension");
    cr_assert_eq(img_write(path, px, 1, 1, 3, &e), ERR_USAGE);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    cr_assert_eq(entries(dir), 0);
    tmpdir_remove(dir);
}

Test(img, unwritable_places_are_io_errors_naming_the_path)
{
    const float px[3] = {0.1f, 0.2f, 0.3f};
    struct err e = {0};
    /* /proc takes no new files, even from root. */
    cr_assert_eq(img_write("/proc/cellrt-test.png", px, 1, 1, 3, &e), ERR_IO);
    cr_assert_not_null(strstr(e.msg, "/proc/cellrt-test.png"), "%s", e.msg);
    cr_assert_eq(img_write("/nonexistent-cellrt-dir/x.png", px, 1, 1, 3, &e), ERR_IO);
    cr_assert_not_null(strstr(e.msg, "/nonexistent-cellrt-dir/x.png"), "%s", e.msg);
    /* A folder where the file should go: the rename fails, no temporary file stays. */
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    tmpdir_path(path, sizeof path, dir, "taken.png");
    cr_assert_eq(mkdir(path, 0755), 0);
    cr_assert_eq(img_write(path, px, 1, 1, 3, &e), ERR_IO);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    cr_assert_eq(entries(dir), 1);
    tmpdir_remove(dir);
}

Test(img, bad_arguments_are_usage_errors)
{
    const float px[3] = {0.1f, 0.2f, 0.3f};
    struct err e = {0};
    cr_assert_eq(img_write("/tmp/cellrt-x.png", px, 0, 1, 3, &e), ERR_USAGE);
    cr_assert_eq(img_write("/tmp/cellrt-x.png", NULL, 1, 1, 3, &e), ERR_USAGE);
    cr_assert_eq(img_write("", px, 1, 1, 3, &e), ERR_USAGE);
    cr_assert_eq(access("/tmp/cellrt-x.png", F_OK), -1);
}

Test(img, failed_write_leaves_the_existing_file_intact)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    tmpdir_path(path, sizeof path, dir, "keep.png");
    float *old = ramp(3, 2, 3);
    struct err e = {0};
    cr_assert_eq(img_write(path, old, 3, 2, 3, &e), ERR_OK, "%s", e.msg);
    size_t n_before = 0;
    void *before = read_bytes(path, &n_before);

    /* PNG has at most 4 channels: OIIO refuses at open, after the temporary
     * file exists; an empty image is refused before anything is touched. */
    float five[3 * 2 * 5] = {0};
    cr_assert_eq(img_write(path, five, 3, 2, 5, &e), ERR_IO);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    cr_assert_eq(img_write(path, five, 0, 2, 3, &e), ERR_USAGE);

    size_t n_after = 0;
    void *after = read_bytes(path, &n_after);
    cr_assert_eq(n_after, n_before);
    cr_assert_eq(memcmp(before, after, n_before), 0, "keep.png changed");
    cr_assert_eq(entries(dir), 1, "a temporary file was left behind");
    free(before);
    free(after);
    free(old);
    tmpdir_remove(dir);
}

Test(img, rewrite_replaces_the_file_and_keeps_its_permissions)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    tmpdir_path(path, sizeof path, dir, "again.exr");
    const float one[1] = {1.0f}, two[1] = {2.0f};
    struct err e = {0};
    cr_assert_eq(img_write(path, one, 1, 1, 1, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(chmod(path, 0640), 0);
    cr_assert_eq(img_write(path, two, 1, 1, 1, &e), ERR_OK, "%s", e.msg);
    struct stat st;
    cr_assert_eq(stat(path, &st), 0);
    cr_assert_eq(st.st_mode & 0777, 0640, "mode %o", (unsigned)(st.st_mode & 0777));
    struct img im;
    cr_assert_eq(img_read(path, &im, &e), ERR_OK, "%s", e.msg);
    cr_assert_eq(im.pixels[0], 2.0f);
    img_free(&im);
    cr_assert_eq(entries(dir), 1);
    tmpdir_remove(dir);
}

Test(img, missing_and_garbage_files_are_input_errors_naming_them)
{
    char dir[64], path[128];
    tmpdir_make(dir, sizeof dir, "img");
    struct img im;
    uint8_t *t = NULL;
    uint32_t w, h;
    struct err e = {0};

    tmpdir_path(path, sizeof path, dir, "missing.png");
    cr_assert_eq(img_read(path, &im, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    cr_assert_null(im.pixels);
    cr_assert_eq(img_read_rgba8(path, SCENE_MAX_TEXELS, &t, &w, &h, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    cr_assert_null(t);

    tmpdir_path(path, sizeof path, dir, "garbage.png");
    const char junk[] = "this is not a PNG file, just some text pretending to be one";
    write_bytes(path, junk, sizeof junk);
    cr_assert_eq(img_read(path, &im, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    cr_assert_eq(img_read_rgba8(path, SCENE_MAX_TEXELS, &t, &w, &h, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);

    tmpdir_path(path, sizeof path, dir, "empty.exr");
    write_bytes(path, "", 0);
    cr_assert_eq(img_read(path, &im, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);

    tmpdir_path(path, sizeof path, dir, "notes.txt");
    write_bytes(path, junk, sizeof junk);
    cr_assert_eq(img_read(path, &im, &e), ERR_INPUT);
    cr_assert_not_null(strstr(e.msg, path), "%s", e.msg);
    tmpdir_remove(dir);
}
