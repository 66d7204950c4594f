/* An Embree device and scene over a cellrt scene: see embree_scene.h. */
#include "harness/embree_scene.h"

#include <stdatomic.h>
#include <stdio.h>
#include <string.h>

#include "cell/clock.h"
#include "scenes/scene.h"
#include "tracers/tracer.h"

static void on_error(void *user, enum RTCError code, const char *str)
{
    struct embree_scene *es = user;
    if (es->build_err && es->build_err->status == ERR_OK)
        err_set(es->build_err, ERR_EXTERNAL, "Embree error %d: %s", (int)code,
                str ? str : "(no message)");
}

static bool on_memory(void *user, ssize_t bytes, bool post)
{
    (void)post;
    struct embree_scene *es = user;
    atomic_fetch_add(&es->bytes, (int64_t)bytes);
    return true;
}

#define ISA_NAME(name) name,
static const char *const isa_names[] = {EMBREE_ISAS(ISA_NAME)};

bool embree_isa_known(const char *name)
{
    for (size_t i = 0; i < sizeof isa_names / sizeof isa_names[0]; i++)
        if (strcmp(name, isa_names[i]) == 0)
            return true;
    return false;
}

/* Rank of an instruction set in EMBREE_ISAS, -1 if unknown. */
static int isa_rank(const char *name)
{
    for (size_t i = 0; i < sizeof isa_names / sizeof isa_names[0]; i++)
        if (strcmp(name, isa_names[i]) == 0)
            return (int)i;
    return -1;
}

const char *embree_isa_chosen(const char *max_isa)
{
    /* What the CPU has, in Embree's terms (its AVX-512 path is SKX's). */
    int cpu = 0;
    __builtin_cpu_init();
    if (__builtin_cpu_supports("sse4.2"))
        cpu = 1;
    if (__builtin_cpu_supports("avx"))
        cpu = 2;
    if (__builtin_cpu_supports("avx2"))
        cpu = 3;
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512vl"))
        cpu = 4;
    int limit = max_isa ? isa_rank(max_isa) : 4;
    int want = cpu < limit ? cpu : limit;
    /* The device's native packet widths say which kernels it picked. */
    char config[64];
    snprintf(config, sizeof config, "threads=1%s%s", max_isa ? ",max_isa=" : "",
             max_isa ? max_isa : "");
    RTCDevice d = rtcNewDevice(config);
    if (!d)
        return "unknown";
    const bool w16 = rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
    const bool w8 = rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
    rtcReleaseDevice(d);
    if (want < 0)
        want = 0;
    /* 16 wide is AVX-512; 8 wide AVX or AVX2; 4 wide SSE. */
    const bool agrees = w16 ? want == 4 : w8 ? want == 2 || want == 3 : want <= 1;
    if (!agrees)
        return w16 ? "avx512 (the device's widths; not what the CPU check gave)"
               : w8 ? "avx or avx2 (the device's widths; not what the CPU check gave)"
                    : "sse (the device's widths; not what the CPU check gave)";
    return isa_names[want];
}

const char *embree_version(void)
{
    return RTC_VERSION_STRING;
}

void embree_scene_release(struct embree_scene *es)
{
    if (es->scene)
        rtcReleaseScene(es->scene);
    if (es->device)
        rtcReleaseDevice(es->device);
    es->scene = NULL;
    es->device = NULL;
}

enum err_status embree_scene_build(struct embree_scene *es, const struct scene *s,
                                   unsigned threads, const char *max_isa, bool robust,
                                   const char *what, struct build_stats *stats, struct err *e)
{
    /* Embree itself would take an unknown name for SSE2, silently. */
    if (max_isa && !embree_isa_known(max_isa))
        return err_set(e, ERR_USAGE, "Embree: unknown instruction set '%s'", max_isa);
    double t0 = clock_now_ms();
    char config[64] = "";
    int len = 0;
    if (threads)
        len = snprintf(config, sizeof config, "threads=%u", threads);
    /* max_isa, not isa: Embree intersects it with what the CPU has, where
     * isa would pick kernels the CPU may not be able to run. */
    if (max_isa && len >= 0 && (size_t)len < sizeof config)
        len += snprintf(config + len, sizeof config - (size_t)len, "%smax_isa=%s",
                        len ? "," : "", max_isa);
    if (len < 0 || (size_t)len >= sizeof config)
        return err_set(e, ERR_LIMIT, "Embree: device configuration too long");
    es->device = rtcNewDevice(config[0] ? config : NULL);
    if (!es->device)
        return err_set(e, ERR_EXTERNAL, "Embree: rtcNewDevice(\"%s\") failed (error %d)", config,
                       (int)rtcGetDeviceError(NULL));
    struct err local = {0};
    es->build_err = &local;
    atomic_store(&es->bytes, 0);
    rtcSetDeviceErrorFunction(es->device, on_error, es);
    rtcSetDeviceMemoryMonitorFunction(es->device, on_memory, es);
    es->scene = rtcNewScene(es->device);
    if (robust)
        rtcSetSceneFlags(es->scene, RTC_SCENE_FLAG_ROBUST);
    if (s->ntris) {
        RTCGeometry g = rtcNewGeometry(es->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        float *v = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                           3 * sizeof(float), 3 * (size_t)s->ntris);
        unsigned *idx = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                3 * sizeof(unsigned), s->ntris);
        if (v && idx) {
            memcpy(v, s->tris, (size_t)s->ntris * sizeof *s->tris);
            for (uint32_t i = 0; i < 3 * s->ntris; i++)
                idx[i] = i;
        }
        rtcCommitGeometry(g);
        rtcAttachGeometry(es->scene, g);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(es->scene);
    stats->build_ms = clock_now_ms() - t0;
    es->build_err = NULL;
    if (local.status != ERR_OK) {
        *e = local;
        embree_scene_release(es);
        return e->status;
    }
    stats->bytes = (uint64_t)atomic_load(&es->bytes);
    snprintf(stats->detail, sizeof stats->detail, "Embree %d.%d.%d BVH, %s%s%s%s", RTC_VERSION_MAJOR,
             RTC_VERSION_MINOR, RTC_VERSION_PATCH, what, robust ? ", robust (watertight)" : "",
             max_isa ? ", at most " : "", max_isa ? max_isa : "");
    return ERR_OK;
}
