/* The rtbench command line, run as a user runs it: bad input gives a
 * message naming the problem and exit status 2 (docs/cli-contract.md);
 * render --json prints the keys of its JSON object (docs/ARCHITECTURE.md).
 * make test sets RTBENCH to the binary's path. */
#include <criterion/criterion.h>
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tests/rtbench_run.h"

static void expect_usage_error(const char *args, const char *needle)
{
    static char out[1 << 16], err[1 << 14];
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 2, "rtbench %s: exit %d, expected 2 (stderr: %s)", args, rc, err);
    cr_assert(strstr(err, needle), "rtbench %s: stderr '%s' does not name '%s'", args, err,
              needle);
}

Test(rtbench, bad_options_exit_2_with_a_message)
{
    expect_usage_error("render --scene nosuchscene", "nosuchscene");
    expect_usage_error("render --tracer nosuchtracer", "nosuchtracer");
    expect_usage_error("render --width 0", "--width");
    expect_usage_error("render --width abc", "abc");
    /* An option the tracer cannot honour is refused, never ignored. */
    expect_usage_error("render --tracer bih --block-skip", "--block-skip");
    expect_usage_error("render --tracer bih --no-microcache", "--no-microcache");
    expect_usage_error("render --tracer embree --grid-lambda 3", "--grid-lambda");
    expect_usage_error("render --tracer grid --bih-leaf 4", "--bih-leaf");
    expect_usage_error("bench --tracer grid --hgrid-threshold 50", "--hgrid-threshold");
    expect_usage_error("render --height -3", "--height");
    expect_usage_error("render --depth 99", "--depth");
    expect_usage_error("render --tile 8", "--tile");
    expect_usage_error("render --tile 0x8", "--tile");
    expect_usage_error("render --dma sometimes", "sometimes");
    expect_usage_error("render --frobnicate", "--frobnicate");
    expect_usage_error("render --width", "--width");
    expect_usage_error("nosuchcommand", "nosuchcommand");
    expect_usage_error("render --scene spherebox:tris=abc", "tris");
    expect_usage_error("render --scene spherebox:colour=red", "colour");
    expect_usage_error("render --disable gravity", "gravity");
    expect_usage_error("bench --embree-max-isa sse5",
                       "--embree-max-isa: unknown instruction set 'sse5'");
    expect_usage_error("hardcases --scene eye", "--scene");
    expect_usage_error("hardcases --workers 0", "--workers");
}

/* rtbench hardcases --quick --json: every family, every tracer with both
 * methods, and the counts its rates are made of. */
Test(rtbench, hardcases_json_has_every_family_and_tracer, .timeout = 240)
{
    static char out[1 << 22], err[1 << 14];
    int rc = rtbench_run("hardcases --quick --json --workers 2", out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "exit %d: %s", rc, err);
    cJSON *j = cJSON_Parse(out);
    cr_assert_not_null(j, "not JSON (%zu bytes)", strlen(out));
    const cJSON *rows = cJSON_GetObjectItem(j, "rows");
    cr_assert(cJSON_IsArray(rows));
    static const char *const families[] = {"escape", "shared", "offset", "extreme",
                                           "degenerate"};
    static const char *const tracers[] = {"grid", "hgrid", "bih", "embree", "embree16"};
    for (int f = 0; f < 5; f++)
        for (int t = 0; t < 5; t++)
            for (int robust = 0; robust < 2; robust++) {
                unsigned seen = 0;
                const cJSON *r;
                cJSON_ArrayForEach(r, rows)
                {
                    if (strcmp(cJSON_GetObjectItem(r, "family")->valuestring, families[f]) ||
                        strcmp(cJSON_GetObjectItem(r, "tracer")->valuestring, tracers[t]) ||
                        cJSON_IsTrue(cJSON_GetObjectItem(r, "robust")) != robust)
                        continue;
                    seen++;
                    double rays = cJSON_GetObjectItem(r, "rays")->valuedouble,
                           amb = cJSON_GetObjectItem(r, "ambiguous")->valuedouble,
                           fail = cJSON_GetObjectItem(r, "failures")->valuedouble;
                    cr_assert_gt(rays, 0);
                    cr_assert_leq(amb + fail, rays, "%s %s: more failures than rays",
                                  families[f], tracers[t]);
                    cr_assert_gt(cJSON_GetObjectItem(r, "ns_per_ray")->valuedouble, 0);
                }
                cr_assert_gt(seen, 0, "no %s rows for %s (robust %d)", families[f], tracers[t],
                             robust);
            }
    cr_assert_not_null(cJSON_GetObjectItem(j, "options"), "the run's options are recorded");
    cJSON_Delete(j);
}

Test(rtbench, bad_mesh_files_exit_2_naming_the_file)
{
    expect_usage_error("render --scene /nonexistent/mesh.obj --width 8 --height 8",
                       "/nonexistent/mesh.obj");
    char path[] = "/tmp/rtbench-garbage-XXXXXX.obj";
    int fd = mkstemps(path, 4);
    cr_assert(fd >= 0);
    const char junk[] = "this is not a mesh\n\x01\x02\x03 v v v f 1 2\n";
    cr_assert_eq(write(fd, junk, sizeof junk), (ssize_t)sizeof junk);
    close(fd);
    char args[256];
    snprintf(args, sizeof args, "render --scene %s --width 8 --height 8", path);
    expect_usage_error(args, path);
    unlink(path);
}

Test(rtbench, render_json_has_the_contract_keys, .timeout = 120)
{
    static char out[1 << 20], err[1 << 14];
    int rc = rtbench_run("render --scene spherebox --tracer embree --width 320 --height 256 "
                         "--depth 9 --json",
                         out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "exit %d: %s", rc, err);
    cJSON *j = cJSON_Parse(out);
    cr_assert_not_null(j, "stdout is not one JSON object: %.200s", out);
    static const char *const keys[] = {
        "scene", "tracer", "width", "height", "depth", "workers", "tile", "triangles",
        "effects", "build_ms", "render_ms", "tti_ms", "rays", "rays_per_depth", "mrays_per_s",
        "modelled_cell_ms", "ls_high_water_bytes"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        cr_assert_not_null(cJSON_GetObjectItem(j, keys[i]), "missing key '%s'", keys[i]);
    cr_assert_str_eq(cJSON_GetObjectItem(j, "scene")->valuestring, "spherebox");
    cr_assert_eq(cJSON_GetObjectItem(j, "width")->valueint, 320);
    cJSON *per_depth = cJSON_GetObjectItem(j, "rays_per_depth");
    cr_assert_eq(cJSON_GetArraySize(per_depth), 10, "depths 0..9");
    cr_assert_eq(cJSON_GetArrayItem(per_depth, 0)->valuedouble, 320.0 * 256.0,
                 "one camera ray per pixel");
    double sum = 0;
    for (int d = 0; d < 10; d++)
        sum += cJSON_GetArrayItem(per_depth, d)->valuedouble;
    cr_assert(sum > 320.0 * 256.0, "spherebox spawns secondary rays");
    cr_assert_leq(sum, cJSON_GetObjectItem(j, "rays")->valuedouble);
    /* The reference is not a Cell program: nothing modelled, no local store. */
    cr_assert(cJSON_IsNull(cJSON_GetObjectItem(j, "modelled_cell_ms")));
    cr_assert(cJSON_IsNull(cJSON_GetObjectItem(j, "ls_high_water_bytes")));
    double tti = cJSON_GetObjectItem(j, "tti_ms")->valuedouble;
    double b = cJSON_GetObjectItem(j, "build_ms")->valuedouble;
    double r = cJSON_GetObjectItem(j, "render_ms")->valuedouble;
    cr_assert(fabs(tti - (b + r)) < 1e-6 * (tti + 1));
    cJSON_Delete(j);
}

/* Runs bench --json with extra options; the parsed object (the caller frees it). */
static cJSON *bench_json(const char *extra)
{
    static char out[1 << 20], err[1 << 14];
    char args[512];
    snprintf(args, sizeof args,
             "bench --scene spherebox:tris=4000 --tracer bih --vs embree16 --width 64 "
             "--height 64 --depth 2 --repeats 2 --json %s",
             extra);
    int rc = rtbench_run(args, out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "rtbench %s: exit %d: %s", args, rc, err);
    cJSON *j = cJSON_Parse(out);
    cr_assert_not_null(j, "stdout is not one JSON object: %.200s", out);
    return j;
}

/* bench runs the opponent at its widest and held to the build's own
 * instruction set, and names both; --embree-max-isa leaves one opponent. */
Test(rtbench, bench_names_both_embree_widths, .timeout = 120)
{
    cJSON *j = bench_json("");
    const char *own = cJSON_GetObjectItem(j, "tracer_isa")->valuestring;
    cr_assert(strcmp(own, "sse4.2") == 0 || strcmp(own, "avx2") == 0 ||
                  strcmp(own, "avx512") == 0,
              "tracer_isa '%s'", own);
    cJSON *m = cJSON_GetObjectItem(j, "vs_matched");
    cr_assert(cJSON_IsObject(m), "vs_matched missing");
    cr_assert_str_eq(cJSON_GetObjectItem(m, "max_isa")->valuestring, own);
    cr_assert_str_eq(cJSON_GetObjectItem(m, "tracer")->valuestring, "embree16");
    /* Said when Embree's widest is the build's own set, and then the same numbers. */
    const cJSON *same = cJSON_GetObjectItem(m, "same_as_widest");
    cr_assert(cJSON_IsBool(same), "same_as_widest is said");
    if (cJSON_IsTrue(same))
        cr_assert_eq(cJSON_GetObjectItem(m, "trace_ratio")->valuedouble,
                     cJSON_GetObjectItem(j, "trace_ratio")->valuedouble);
    /* Embree runs no wider than asked (on a CPU with less, narrower). */
    const char *isa = cJSON_GetObjectItem(m, "isa")->valuestring;
    if (strcmp(own, "sse4.2") == 0)
        cr_assert(strcmp(isa, "sse4.2") == 0 || strcmp(isa, "sse2") == 0, "isa '%s'", isa);
    static const char *const ratios[] = {"ratio", "trace_ratio", "build_ratio"};
    for (size_t i = 0; i < sizeof ratios / sizeof ratios[0]; i++)
        cr_assert_gt(cJSON_GetObjectItem(m, ratios[i])->valuedouble, 0.0, "%s", ratios[i]);
    cr_assert_gt(cJSON_GetObjectItem(cJSON_GetObjectItem(m, "trace_ms"), "median")->valuedouble,
                 0.0);
    cJSON_Delete(j);

    j = bench_json("--embree-max-isa sse2");
    cr_assert(cJSON_IsNull(cJSON_GetObjectItem(j, "vs_matched")), "one opponent when asked");
    cr_assert_str_eq(cJSON_GetObjectItem(j, "embree_max_isa")->valuestring, "sse2");
    cr_assert_str_eq(cJSON_GetObjectItem(j, "embree_isa")->valuestring, "sse2");
    cJSON_Delete(j);
}

Test(rtbench, an_existing_image_survives_a_failed_render, .timeout = 60)
{
    char path[] = "/tmp/rtbench-keep-XXXXXX.png";
    int fd = mkstemps(path, 4);
    cr_assert(fd >= 0);
    const char content[] = "precious";
    cr_assert_eq(write(fd, content, sizeof content), (ssize_t)sizeof content);
    close(fd);
    static char out[1 << 16], err[1 << 14];
    char args[512];
    snprintf(args, sizeof args, "render --scene /nonexistent.obj --out %s", path);
    cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 2);
    FILE *f = fopen(path, "rb");
    char back[32] = {0};
    cr_assert_not_null(f);
    cr_assert_eq(fread(back, 1, sizeof back, f), sizeof content);
    fclose(f);
    cr_assert_str_eq(back, content);
    unlink(path);
}

Test(rtbench, scenes_lists_the_three_scenes, .timeout = 120)
{
    static char out[1 << 16], err[1 << 14];
    cr_assert_eq(rtbench_run("scenes --json", out, sizeof out, err, sizeof err), 0, "%s", err);
    cJSON *j = cJSON_Parse(out);
    cr_assert_not_null(j);
    cJSON *list = cJSON_GetObjectItem(j, "scenes");
    cr_assert_eq(cJSON_GetArraySize(list), 3);
    const char *names[] = {"spherebox", "eye", "forest"};
    for (int i = 0; i < 3; i++) {
        cJSON *s = cJSON_GetArrayItem(list, i);
        cr_assert_str_eq(cJSON_GetObjectItem(s, "scene")->valuestring, names[i]);
        cr_assert_gt(cJSON_GetObjectItem(s, "triangles")->valuedouble, 1000);
        cr_assert(cJSON_IsArray(cJSON_GetObjectItem(s, "effects")),
                  "effects have one shape everywhere: a list, as in render --json");
    }
    cJSON_Delete(j);
}

/* --watertight gives the Embree references Embree's robust mode, the
 * watertight counterpart of the grids' test. */
Test(rtbench, watertight_embree_builds_in_robust_mode, .timeout = 60)
{
    static char out[1 << 16], err[1 << 14];
    for (int robust = 0; robust < 2; robust++) {
        char args[200];
        snprintf(args, sizeof args,
                 "render --scene spherebox:tris=4000 --tracer embree --width 32 --height 24%s "
                 "--json",
                 robust ? " --watertight" : "");
        cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 0, "%s", err);
        cJSON *j = cJSON_Parse(out);
        cr_assert_not_null(j);
        const char *detail = cJSON_GetObjectItem(j, "build_detail")->valuestring;
        cr_assert_eq(strstr(detail, "robust") != NULL, robust, "%s", detail);
        cJSON_Delete(j);
    }
}

/* A mesh file takes the scene parameters that make sense for one:
 * FILE:shadows=1 gives its light shadows; tris= is refused by name. */
Test(rtbench, a_mesh_file_takes_shadows_as_a_parameter, .timeout = 60)
{
    char path[] = "/tmp/rtbench-mesh-XXXXXX.obj";
    int fd = mkstemps(path, 4);
    cr_assert_geq(fd, 0);
    static const char obj[] = "v -1 -1 -3\nv 1 -1 -3\nv 0 1 -3\nv -5 -2 -6\nv 5 -2 -6\n"
                              "v 0 -2 4\nf 1 2 3\nf 4 5 6\n";
    cr_assert_eq(write(fd, obj, sizeof obj - 1), (ssize_t)(sizeof obj - 1));
    close(fd);
    static char out[1 << 16], err[1 << 14];
    char args[256];
    for (int shadows = 0; shadows < 2; shadows++) {
        snprintf(args, sizeof args,
                 "render --scene %s%s --width 32 --height 24 --depth 1 --json", path,
                 shadows ? ":shadows=1" : "");
        cr_assert_eq(rtbench_run(args, out, sizeof out, err, sizeof err), 0, "%s", err);
        cJSON *j = cJSON_Parse(out);
        cr_assert_not_null(j);
        double shadow_rays = cJSON_GetObjectItem(j, "shadow_rays")->valuedouble;
        if (shadows)
            cr_assert_gt(shadow_rays, 0, "shadows=1 traces shadow rays");
        else
            cr_assert_eq(shadow_rays, 0, "a mesh casts no shadows by default");
        cJSON_Delete(j);
    }
    snprintf(args, sizeof args, "render --scene %s:tris=500 --width 32 --height 24", path);
    expect_usage_error(args, "tris=500");
    snprintf(args, sizeof args, "render --scene %s:bogus=1 --width 32 --height 24", path);
    expect_usage_error(args, "bogus");
    unlink(path);
}

/* An --out that cannot be written is refused before anything runs: exit 2
 * and a message naming it. The image asked for is 8192 x 8192 at depth 9,
 * which takes minutes to render, so a check made after the render (as it
 * was) times the test out. */
Test(rtbench, outputs_that_cannot_be_written_fail_before_the_render, .timeout = 60)
{
    char dir[] = "/tmp/rtbench-out-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char folder[256], fifo[256], link[256], target[256];
    snprintf(folder, sizeof folder, "%s/folder.png", dir);
    snprintf(fifo, sizeof fifo, "%s/fifo.png", dir);
    snprintf(link, sizeof link, "%s/link.png", dir);
    snprintf(target, sizeof target, "%s/target.png", dir);
    cr_assert_eq(mkdir(folder, 0777), 0);
    cr_assert_eq(mkfifo(fifo, 0666), 0);
    FILE *f = fopen(target, "wb");
    cr_assert_not_null(f);
    fputs("precious", f);
    fclose(f);
    cr_assert_eq(symlink(target, link), 0);
    const struct {
        const char *out, *says;
    } cases[] = {
        {"/nonexistent-cellrt/x.png", "does not exist"},
        {folder, "is a folder"},
        {fifo, "not a regular file"},
        {link, "symbolic link"},
        {"x.nosuchformat", "no image format"},
    };
    const char *const commands[] = {"render", "verify"};
    for (size_t c = 0; c < 2; c++)
        for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
            char args[512];
            snprintf(args, sizeof args, "%s --scene spherebox --width 8192 --height 8192 "
                                        "--depth 9 --out %s",
                     commands[c], cases[i].out);
            expect_usage_error(args, cases[i].says);
            expect_usage_error(args, cases[i].out);
        }
    char args[512];
    snprintf(args, sizeof args, "verify --width 8192 --height 8192 --worst %s", folder);
    expect_usage_error(args, "--worst");
    snprintf(args, sizeof args, "figures --out %s", target);
    expect_usage_error(args, "is not a folder");
    snprintf(args, sizeof args, "tiles --width 8192 --height 8192 --out %s/target.png/x", dir);
    expect_usage_error(args, "is not a folder");
    struct stat st;
    cr_assert_eq(stat(target, &st), 0);
    cr_assert_eq(st.st_size, 8, "the link's target was touched");
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_assert_eq(system(cmd), 0);
}

/* A mesh the importer crashes on, aborts on or hangs on is exit status 2
 * with a message that says so, and an existing image named by --out is
 * untouched. */
Test(rtbench, importer_failures_exit_2_and_keep_existing_files, .timeout = 120)
{
    char dir[] = "/tmp/rtbench-import-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char cut[256], image[256];
    snprintf(cut, sizeof cut, "%s/cut.ply", dir);
    snprintf(image, sizeof image, "%s/keep.png", dir);
    /* cube_uv.ply cut in its vertices: Assimp asserts and aborts. */
    char cmd[600];
    snprintf(cmd, sizeof cmd, "head -c 896 /usr/share/assimp/models/PLY/cube_uv.ply > %s", cut);
    cr_assert_eq(system(cmd), 0);
    FILE *f = fopen(image, "wb");
    cr_assert_not_null(f);
    fputs("precious", f);
    fclose(f);
    const struct {
        const char *scene, *says;
    } cases[] = {
        {cut, "the importer aborted"},
        {"tests/data/importer/crash.ply", "the importer crashed"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char args[600];
        snprintf(args, sizeof args, "render --scene %s --width 8 --height 8 --out %s",
                 cases[i].scene, image);
        expect_usage_error(args, cases[i].says);
    }
    struct stat st;
    cr_assert_eq(stat(image, &st), 0);
    cr_assert_eq(st.st_size, 8, "the existing image was touched");
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_assert_eq(system(cmd), 0);
}

/* A binary on a CPU without the instructions it was built for exits 2 with
 * a message naming what is missing, before any of them runs (never SIGILL).
 * The failure is pretended (CELLRT_ISA_PRETEND_LACKING), as this CPU has
 * what the build needs; make wide-check does the same for the wide builds. */
Test(rtbench, a_cpu_without_the_build_s_instructions_exits_2_naming_them, .timeout = 30)
{
    static char out[4096], err[4096];
    cr_assert_eq(setenv("CELLRT_ISA_PRETEND_LACKING", "sse4.2", 1), 0);
    int rc = rtbench_run("--version", out, sizeof out, err, sizeof err);
    unsetenv("CELLRT_ISA_PRETEND_LACKING");
    cr_assert_eq(rc, 2, "exit %d (stderr: %s)", rc, err);
    cr_assert(strstr(err, "lacks sse4.2") && strstr(err, "x86-64-v"), "the message: %s", err);
    cr_assert_eq(out[0], '\0', "nothing else ran: %s", out);
    rc = rtbench_run("--version", out, sizeof out, err, sizeof err);
    cr_assert_eq(rc, 0, "without the pretence it runs: %s", err);
}
