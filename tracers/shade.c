/* Shading shared by every tracer: Whitted-style Phong shading, iterative.
 * See shade.h for the contract; the model is
 *
 *   opaque part  (1 - kt): local Phong (ambient + lights) weighted (1 - kr),
 *                          mirror reflection weighted kr;
 *   transparent part  kt : reflection weighted kt F, refraction kt (1 - F),
 *                          F = Schlick's approximation; all of it reflected
 *                          on total internal reflection.
 *
 * Point lights have no fall-off. With EFFECT_SHADOWS a light's contribution
 * travels as a shadow ray and counts only if the ray reaches the light;
 * without it the contribution is added at once (the paper had no shadows).
 * A switched-off or undeclared effect is not simulated: its code is not
 * reached and its weight is dropped. */
#include "tracers/shade.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cell/dma.h"
#include "cell/sched.h"
#include "cell/spe.h"
#include "cell/swcache.h"
#include "scenes/vec3.h"

/* 16.16 fixed point: 1/65536 resolution, contributions up to 32767. */
#define ACC_ONE 65536.0f
#define ACC_MAX 2147418112.0f /* 32767 in 16.16, leaves room to add */


void shade_scene_init(struct shade_scene *sc, const struct scene *s, uint32_t width,
                      uint32_t height, const struct shade_opts *opts)
{
    memset(sc, 0, sizeof *sc);
    const struct camera *c = &s->camera;
    vec3 eye = v3_load(c->eye);
    vec3 fwd = v3_norm(v3_sub(v3_load(c->target), eye));
    vec3 right = v3_norm(v3_cross(fwd, v3_load(c->up)));
    vec3 up = v3_cross(right, fwd);
    float half_h = tanf(0.5f * c->fov_y_deg * (float)M_PI / 180.0f);
    float half_w = half_h * (float)width / (float)height;
    vec3 corner = v3_add(v3_sub(fwd, v3_scale(right, half_w)), v3_scale(up, half_h));
    v3_store(sc->cam.eye, eye);
    v3_store(sc->cam.corner, corner);
    v3_store(sc->cam.dx, v3_scale(right, 2.0f * half_w / (float)width));
    v3_store(sc->cam.dy, v3_scale(up, -2.0f * half_h / (float)height));
    memcpy(sc->lights, s->lights, sizeof sc->lights);
    sc->nlights = s->nlights;
    sc->effects = s->effects & ~opts->effects_off;
    memcpy(sc->ambient, s->ambient, sizeof sc->ambient);
    memcpy(sc->background, s->background, sizeof sc->background);
    sc->extent = scene_extent(s);
    sc->width = width;
    sc->height = height;
    sc->ntris = s->ntris;
    sc->nmaterials = s->nmaterials;
    sc->ntextures = s->ntextures;
    sc->materials = ea_from_ptr(s->materials);
    sc->textures = ea_from_ptr(s->textures);
    sc->shading = ea_from_ptr(s->shading);
}

void shade_primary(const struct shade_ctx *ctx, uint32_t x, uint32_t y, uint32_t pixel,
                   struct ray *r)
{
    const struct camera_frame *c = &ctx->sc->cam;
    vec3 d = v3_load(c->corner);
    d = v3_madd(d, v3_load(c->dx), (float)x + 0.5f);
    d = v3_madd(d, v3_load(c->dy), (float)y + 0.5f);
    d = v3_norm(d);
    memset(r, 0, sizeof *r);
    memcpy(r->org, c->eye, sizeof r->org);
    v3_store(r->dir, d);
    r->tmin = 0.0f;
    r->tmax = INFINITY;
    r->weight[0] = r->weight[1] = r->weight[2] = 1.0f;
    r->pixel = pixel;
    r->depth = 0;
    r->kind = RAY_PRIMARY;
}

/* size bytes at ea: through the software cache on a worker, directly on the host. */
static const void *mem_read(const struct shade_ctx *ctx, ea_t ea, uint32_t size)
{
    if (ctx->cache)
        return swc_read(ctx->cache, ea, size);
    assert(!ctx->spe && "worker programs read materials through their software cache");
    return ea_host_ptr(ea);
}

static void acc_add(struct pixel_acc *px, vec3 c)
{
    float ch[3] = {c.x, c.y, c.z};
    for (int i = 0; i < 3; i++) {
        float f = ch[i] * ACC_ONE + 0.5f;
        /* Contributions are non-negative; NaN and negatives add nothing. */
        if (!(f > 0.0f))
            continue;
        if (f > ACC_MAX)
            f = ACC_MAX;
        int64_t sum = (int64_t)px->rgb[i] + (int64_t)f;
        px->rgb[i] = sum > (int64_t)ACC_MAX ? (int32_t)ACC_MAX : (int32_t)sum;
    }
}

static vec3 texel(const struct shade_ctx *ctx, const struct texture *t, int32_t x, int32_t y)
{
    int32_t w = (int32_t)t->width, h = (int32_t)t->height;
    x %= w;
    y %= h;
    if (x < 0)
        x += w;
    if (y < 0)
        y += h;
    const uint8_t *p = mem_read(ctx, t->texels + ((uint64_t)y * t->width + (uint64_t)x) * 4, 4);
    return v3(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f);
}

/* The texture's colour at (u, v): bilinear with wrap-around for images. */
static vec3 texture_sample(const struct shade_ctx *ctx, int32_t index, float u, float v)
{
    struct texture t;
    memcpy(&t, mem_read(ctx, ctx->sc->textures + (uint64_t)index * sizeof t, sizeof t), sizeof t);
    if (t.kind == TEXTURE_CHECKER) {
        float s = floorf(u * t.scale) + floorf(v * t.scale);
        /* Beyond 1e18 (or NaN) the square's parity has no integer to come
         * from; every float that large is even anyway. */
        int odd = fabsf(s) < 1e18f && ((int64_t)s & 1);
        return odd ? v3_load(t.color_b) : v3_load(t.color_a);
    }
    /* v = 0 is the bottom row; texels are stored top row first. A texture
     * coordinate that is not finite samples the corner. */
    float fu = isfinite(u) ? u - floorf(u) : 0.0f, fv = isfinite(v) ? v - floorf(v) : 0.0f;
    float fx = fu * (float)t.width - 0.5f;
    float fy = (1.0f - fv) * (float)t.height - 0.5f;
    float x0 = floorf(fx), y0 = floorf(fy);
    float ax = fx - x0, ay = fy - y0;
    int32_t ix = (int32_t)x0, iy = (int32_t)y0;
    vec3 c00 = texel(ctx, &t, ix, iy), c10 = texel(ctx, &t, ix + 1, iy);
    vec3 c01 = texel(ctx, &t, ix, iy + 1), c11 = texel(ctx, &t, ix + 1, iy + 1);
    vec3 top = v3_add(v3_scale(c00, 1.0f - ax), v3_scale(c10, ax));
    vec3 bot = v3_add(v3_scale(c01, 1.0f - ax), v3_scale(c11, ax));
    return v3_add(v3_scale(top, 1.0f - ay), v3_scale(bot, ay));
}

float shade_offset_distance(const struct shade_opts *o, float extent, const float p[3])
{
    if (o->offset == OFFSET_FIXED)
        return o->offset_eps > 0.0f ? o->offset_eps : SHADE_OFFSET_FIXED_EPS;
    float eps = o->offset_eps > 0.0f ? o->offset_eps : SHADE_OFFSET_SCALED_EPS;
    float mag = fmaxf(fabsf(p[0]), fmaxf(fabsf(p[1]), fabsf(p[2])));
    return eps * (mag + extent);
}

static int worth_spawning(const struct shade_ctx *ctx, vec3 w)
{
    float m = v3_maxc(w), least = ctx->opts->min_weight;
    if (least == 0.0f)
        least = SHADE_DEFAULT_MIN_WEIGHT;
    return m > 0.0f && m >= least;
}

static void make_ray(struct ray *out, const struct ray *parent, vec3 org, vec3 dir, float tmax,
                     vec3 weight, enum ray_kind kind)
{
    memset(out, 0, sizeof *out);
    v3_store(out->org, org);
    v3_store(out->dir, dir);
    out->tmin = 0.0f;
    out->tmax = tmax;
    v3_store(out->weight, weight);
    out->pixel = parent->pixel;
    out->depth = (uint8_t)(kind == RAY_SHADOW ? parent->depth : parent->depth + 1);
    out->kind = (uint8_t)kind;
}

static void count_ray(struct spe_counters *c, const struct ray *r, const struct hit *h)
{
    c->rays++;
    if (h->prim != HIT_NONE)
        c->hits++;
    if (r->kind == RAY_SHADOW) {
        c->rays_shadow++;
        return;
    }
    c->rays_per_depth[r->depth < DEPTH_MAX ? r->depth : DEPTH_MAX]++;
    if (r->kind == RAY_REFLECT)
        c->rays_reflect++;
    else if (r->kind == RAY_REFRACT)
        c->rays_refract++;
}

unsigned shade_result(const struct shade_ctx *ctx, const struct ray *r, const struct hit *h,
                      const struct scene_shading *rec, struct pixel_acc *acc, struct ray *spawn)
{
    const struct shade_scene *sc = ctx->sc;
    count_ray(ctx->ctr, r, h);
    if (ctx->log)
        ray_log_push(ctx->log, r, h);
    struct pixel_acc *px = &acc[r->pixel];
    vec3 w = v3_load(r->weight);
    if (r->kind == RAY_SHADOW) {
        if (h->prim == HIT_NONE)
            acc_add(px, w);
        return 0;
    }
    if (h->prim == HIT_NONE) {
        acc_add(px, v3_mul(w, v3_load(sc->background)));
        return 0;
    }

    struct material m;
    memcpy(&m, mem_read(ctx, sc->materials + (uint64_t)rec->material * sizeof m, sizeof m),
           sizeof m);
    vec3 d = v3_load(r->dir);
    vec3 p = v3_madd(v3_load(r->org), d, h->t);
    vec3 ng = v3_load(rec->ng);
    float b0 = 1.0f - h->u - h->v;
    vec3 n = v3_add(v3_add(v3_scale(v3_load(rec->n[0]), b0), v3_scale(v3_load(rec->n[1]), h->u)),
                    v3_scale(v3_load(rec->n[2]), h->v));
    n = v3_norm(n);
    int front = v3_dot(d, ng) < 0.0f;
    if (!front) {
        ng = v3_neg(ng);
        n = v3_neg(n);
    }
    /* An interpolated normal facing away from the viewer would send reflected
     * rays into the surface; the face normal is right there. */
    if (!(v3_dot(n, d) < 0.0f))
        n = ng;

    unsigned effects = sc->effects;
    float kt = (effects & EFFECT_REFRACTION) ? m.transmit : 0.0f;
    float kr = (effects & EFFECT_REFLECTION) ? m.reflect : 0.0f;
    float opaque = 1.0f - kt;
    float local = opaque * (1.0f - kr);
    unsigned nspawn = 0;
    float pa[3];
    v3_store(pa, p);
    float off = shade_offset_distance(ctx->opts, sc->extent, pa);
    vec3 p_out = v3_madd(p, ng, off);

    if (local > 0.0f) {
        vec3 base = v3_load(m.diffuse);
        vec3 tex = v3(1, 1, 1);
        if ((effects & EFFECT_TEXTURE) && m.texture >= 0) {
            float uv_u = b0 * rec->uv[0][0] + h->u * rec->uv[1][0] + h->v * rec->uv[2][0];
            float uv_v = b0 * rec->uv[0][1] + h->u * rec->uv[1][1] + h->v * rec->uv[2][1];
            tex = texture_sample(ctx, m.texture, uv_u, uv_v);
            base = v3_mul(base, tex);
        }
        vec3 wl = v3_scale(w, local);
        acc_add(px, v3_mul(wl, v3_mul(v3_mul(v3_load(m.ambient), tex), v3_load(sc->ambient))));
        vec3 ks = v3_load(m.specular);
        int specular = v3_maxc(ks) > 0.0f;
        for (uint32_t i = 0; i < sc->nlights; i++) {
            const struct light *l = &sc->lights[i];
            vec3 to_l = v3_sub(v3_load(l->pos), p);
            float dist = v3_len(to_l);
            if (!(dist > 0.0f))
                continue;
            vec3 ld = v3_scale(to_l, 1.0f / dist);
            float ndl = v3_dot(n, ld);
            if (ndl <= 0.0f || v3_dot(ng, ld) <= 0.0f)
                continue;
            vec3 c = v3_scale(base, ndl);
            if (specular) {
                vec3 refl = v3_sub(v3_scale(n, 2.0f * ndl), ld);
                float rv = -v3_dot(refl, d);
                if (rv > 0.0f)
                    c = v3_add(c, v3_scale(ks, powf(rv, m.shininess)));
            }
            c = v3_mul(v3_mul(c, v3_load(l->color)), wl);
            if ((effects & EFFECT_SHADOWS) && l->casts_shadows) {
                if (worth_spawning(ctx, c))
                    make_ray(&spawn[nspawn++], r, p_out, ld, dist - off, c, RAY_SHADOW);
            } else {
                acc_add(px, c);
            }
        }
    }

    if (r->depth >= ctx->opts->max_depth)
        return nspawn;
    float cos_i = -v3_dot(d, n);
    float w_reflect = opaque * kr, w_refract = 0.0f;
    vec3 t_dir = v3(0, 0, 0);
    if (kt > 0.0f) {
        float eta = front ? 1.0f / m.ior : m.ior;
        float sin2_t = eta * eta * (1.0f - cos_i * cos_i);
        if (sin2_t >= 1.0f) {
            w_reflect += kt; /* total internal reflection */
        } else {
            float cos_t = sqrtf(1.0f - sin2_t);
            float r0 = (1.0f - m.ior) / (1.0f + m.ior);
            r0 *= r0;
            /* Schlick with the angle on the optically thinner side. */
            float c = 1.0f - (front ? cos_i : cos_t);
            float fresnel = r0 + (1.0f - r0) * c * c * c * c * c;
            w_reflect += (effects & EFFECT_REFLECTION) ? kt * fresnel : 0.0f;
            w_refract = kt * (1.0f - fresnel);
            t_dir = v3_norm(v3_add(v3_scale(d, eta), v3_scale(n, eta * cos_i - cos_t)));
        }
    }
    if (w_reflect > 0.0f) {
        vec3 rd = v3_madd(d, n, 2.0f * cos_i);
        if (!(v3_dot(rd, ng) > 0.0f)) /* bent under the face by the shading normal */
            rd = v3_madd(d, ng, -2.0f * v3_dot(d, ng));
        vec3 wr = v3_scale(w, w_reflect);
        if (worth_spawning(ctx, wr))
            make_ray(&spawn[nspawn++], r, p_out, v3_norm(rd), INFINITY, wr, RAY_REFLECT);
    }
    if (w_refract > 0.0f && v3_dot(t_dir, ng) < 0.0f) {
        vec3 wt = v3_scale(w, w_refract);
        if (worth_spawning(ctx, wt))
            make_ray(&spawn[nspawn++], r, v3_madd(p, ng, -off), t_dir, INFINITY, wt,
                     RAY_REFRACT);
    }
    return nspawn;
}

const struct scene_shading *shade_fetch_record(const struct shade_ctx *ctx, uint32_t prim,
                                               struct scene_shading *buf)
{
    ea_t ea = ctx->sc->shading + (uint64_t)prim * sizeof *buf;
    if (!ctx->spe)
        return ea_host_ptr(ea);
    dma_get(ctx->spe, buf, ea, sizeof *buf, SHADE_DMA_TAG);
    dma_wait(ctx->spe, 1u << SHADE_DMA_TAG);
    return buf;
}

void shade_acc_clear(struct pixel_acc *acc, uint32_t n) { memset(acc, 0, (size_t)n * sizeof *acc); }

void shade_tile_store(const struct shade_ctx *ctx, const struct tile *t, struct pixel_acc *acc,
                      ea_t frame, uint32_t frame_w)
{
    _Static_assert(sizeof(struct pixel_acc) == 4 * sizeof(float), "converted in place");
    uint32_t n = t->w * t->h;
    for (uint32_t i = 0; i < n; i++) {
        float f[4] = {(float)acc[i].rgb[0] / ACC_ONE, (float)acc[i].rgb[1] / ACC_ONE,
                      (float)acc[i].rgb[2] / ACC_ONE, 1.0f};
        memcpy(&acc[i], f, sizeof f);
    }
    const uint32_t px_bytes = sizeof(struct pixel_acc);
    unsigned in_flight = 0;
    for (uint32_t row = 0; row < t->h; row++) {
        ea_t dst = frame + ((uint64_t)(t->y + row) * frame_w + t->x) * px_bytes;
        const uint8_t *src = (const uint8_t *)&acc[row * t->w];
        uint32_t bytes = t->w * px_bytes;
        if (!ctx->spe) {
            memcpy(ea_host_ptr(dst), src, bytes);
            continue;
        }
        for (uint32_t done = 0; done < bytes; done += DMA_MAX_SIZE) {
            uint32_t chunk = bytes - done < DMA_MAX_SIZE ? bytes - done : DMA_MAX_SIZE;
            dma_put(ctx->spe, src + done, dst + done, chunk, SHADE_DMA_TAG);
            if (++in_flight == SHADE_STORE_BATCH) {
                dma_wait(ctx->spe, 1u << SHADE_DMA_TAG);
                in_flight = 0;
            }
        }
    }
    if (ctx->spe)
        dma_wait(ctx->spe, 1u << SHADE_DMA_TAG);
}

void ray_log_push(struct ray_log *log, const struct ray *r, const struct hit *h)
{
    if (log->failed)
        return;
    if (log->n == log->cap) {
        size_t cap = log->cap ? 2 * log->cap : 64;
        struct ray_record *p = realloc(log->rec, cap * sizeof *p);
        if (!p) {
            log->failed = 1;
            return;
        }
        log->rec = p;
        log->cap = cap;
    }
    log->rec[log->n].ray = *r;
    log->rec[log->n].hit = *h;
    log->n++;
}

void ray_log_merge(struct ray_log *dst, struct ray_log *src)
{
    if (src->failed || dst->failed) {
        dst->failed = 1;
    } else if (src->n) {
        if (dst->n + src->n > dst->cap) {
            size_t cap = dst->n + src->n;
            struct ray_record *p = realloc(dst->rec, cap * sizeof *p);
            if (!p) {
                dst->failed = 1;
                ray_log_free(src);
                return;
            }
            dst->rec = p;
            dst->cap = cap;
        }
        memcpy(dst->rec + dst->n, src->rec, src->n * sizeof *src->rec);
        dst->n += src->n;
    }
    ray_log_free(src);
}

void ray_log_free(struct ray_log *log)
{
    free(log->rec);
    memset(log, 0, sizeof *log);
}
