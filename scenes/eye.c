/* The "eye" scene: a human eye as an eye-surgery simulator shows it.
 *
 * The paper's eye (§4, Fig. 4, courtesy VRmagic) has about 50 000 triangles
 * and "many transparent layers [that] generate many secondary rays", which
 * stay coherent "due to the fact that the lens system of the eye bundles the
 * rays, and some transparent layers in the eye do not spread the rays at
 * all" (§4.1). This analogue builds the optical parts of a schematic adult
 * eye (dimensions in mm after Gullstrand/Le Grand; the eye looks down -z at
 * the camera) as closed, smooth surfaces of revolution:
 *   - cornea: a thin meniscus shell (outer radius 7.8, inner 6.5, 0.55
 *     thick at the apex; ior 1.376), closed by a ring at the limbus;
 *   - the anterior chamber behind it (the aqueous humour's place);
 *   - iris: an opaque ring with a procedural image texture and a dilated
 *     pupil, as in cataract surgery;
 *   - crystalline lens: a biconvex body of two half-ellipsoids, flatter in
 *     front (ior 1.41);
 *   - vitreous body (ior 1.336) behind the lens, filling the eyeball: closed
 *     by the lens's back, a ring at the lens equator and the retina;
 *   - retina: the inside of the eyeball (opaque, fundus texture), and the
 *     sclera: the white outside (opaque, texture with vessels).
 * A ray through the pupil meets four transparent surfaces (cornea front and
 * back, lens front and back) before the retina, and each of them splits it
 * into a reflection and a refraction (Fresnel): many secondary rays, which
 * the smooth, nearly concentric layers keep bundled; the thin cornea does
 * not spread them at all.
 *
 * How many layers: shading spawns a reflection and a refraction at every
 * transparent hit, and the scene model refracts every surface against air
 * with its own ior. Every closed transparent body therefore keeps one
 * internally reflected ray alive per level down to the depth limit, and
 * every pair of transparent surfaces facing each other is a cavity that
 * multiplies rays. So the aqueous humour is the space between cornea and
 * lens, not a body of its own, and the vitreous shares the lens's back and
 * ends at the opaque retina: that cuts the rays per pixel at depth 9 to
 * about a third (results/notes/measurements.md).
 *
 * Around the eye: eyelids held open as for surgery (a skin patch with an
 * almond-shaped opening that hugs the eyeball) with lashes. The triangle
 * target scales the tessellation of every part; the geometry stays the
 * same. */
#include <math.h>
#include <stdlib.h>

#include "scenes/procgen.h"
#include "scenes/scene.h"

/* Default triangle count (the paper's eye: "50.000 triangles"). */
#define EYE_DEFAULT_TRIS 50000u
/* Fewest triangles for which every part keeps a usable tessellation and the
 * count stays within 10 % of the target. */
#define EYE_MIN_TRIS 3000u
/* Steps around the optical axis at the default size (shared by all parts,
 * so that parts meeting at a rim share their vertices). */
#define EYE_NPHI 144u

/* Geometry in mm along the local axis z (towards the camera), rho from it. */
#define EYE_R_SCLERA 12.0f      /* outer radius of the eyeball */
#define EYE_R_LIMBUS 5.8f       /* where cornea and sclera meet */
#define EYE_R_CORNEA_OUT 7.8f   /* anterior corneal radius of curvature */
#define EYE_R_CORNEA_IN 6.5f    /* posterior corneal radius of curvature */
#define EYE_CORNEA_THICK 0.55f  /* central corneal thickness */
#define EYE_Z_IRIS 9.75f        /* plane of the iris */
#define EYE_R_PUPIL 2.6f        /* pupil radius (dilated, as for surgery) */
#define EYE_R_IRIS 6.9f         /* iris root, just inside the sclera */
#define EYE_Z_LENS_FRONT 9.6f   /* anterior pole of the lens, behind the iris */
#define EYE_R_LENS 4.5f         /* lens equator radius */
#define EYE_LENS_FRONT 1.7f     /* anterior half-thickness (flatter face) */
#define EYE_LENS_BACK 2.3f      /* posterior half-thickness (steeper face) */
#define EYE_R_RETINA 11.6f      /* the retina, just inside the sclera */
#define EYE_Z_RETINA_FRONT 9.3f /* how far forward the retina reaches */

/* The eyelids, held open as for surgery (world mm; the face looks down -z):
 * an almond-shaped opening, skin that hugs the eyeball at the lid margin
 * and rises to the plane of brow and cheek further out. */
#define EYE_LID_HALF_W 12.2f  /* half the width of the opening (canthus to canthus) */
#define EYE_LID_UP 6.6f       /* opening above the axis */
#define EYE_LID_DOWN 5.4f     /* opening below the axis */
#define EYE_LID_R 12.6f       /* the skin at the margin lies on this sphere */
#define EYE_LID_OUT 30.0f     /* radius of the patch's outer edge */
#define EYE_FACE_Z (-12.8f)   /* depth of brow and cheek at the outer edge */
#define EYE_LID_FOLD 1.2f     /* how far the lid's fold stands forward */
/* Lashes on the upper and lower lid, their lengths (mm). */
#define EYE_LASHES_UP 110
#define EYE_LASHES_DOWN 70
#define EYE_LASH_UP 5.5f
#define EYE_LASH_DOWN 3.5f
#define EYE_LASH_TRIS 3 /* two for the root half, one for the tip */
/* Quads of the lid patch around and outwards at the default size. */
#define EYE_LID_NU 100u
#define EYE_LID_NV 25u

/* Share of the triangle target each revolved part gets; the lids' patch
 * (EYE_LID_NU x EYE_LID_NV quads, 10 % at every size) and the lashes (about
 * 1 % at the default size) make up the rest. */
static const float eye_share[] = {
    0.20f, /* sclera */
    0.15f, /* cornea front */
    0.12f, /* cornea back */
    0.02f, /* cornea ring */
    0.09f, /* iris */
    0.08f, /* lens front */
    0.08f, /* lens back = vitreous front */
    0.03f, /* vitreous ring */
    0.09f, /* retina: the vitreous body's back */
    0.03f, /* retina band in front of the vitreous ring */
};
enum {
    PART_SCLERA,
    PART_CORNEA_FRONT,
    PART_CORNEA_BACK,
    PART_CORNEA_RING,
    PART_IRIS,
    PART_LENS_FRONT,
    PART_LENS_BACK,
    PART_VITREOUS_RING,
    PART_RETINA,
    PART_RETINA_BAND,
    PART_COUNT
};

/* Texture sizes (texels). */
#define EYE_TEX_IRIS_W 1024u
#define EYE_TEX_IRIS_H 128u
#define EYE_TEX_W 512u
#define EYE_TEX_H 256u
/* Seed of the textures' noise. */
#define EYE_SEED 0xE7Eu

/* Iris: radial fibres, crypts, an amber collarette, a dark pupil ruff and
 * limbal ring. u runs around the pupil, v from the pupil margin outwards. */
static int32_t eye_iris_texture(struct scene *s, struct err *e)
{
    struct procgen_image im;
    if (procgen_image_new(&im, EYE_TEX_IRIS_W, EYE_TEX_IRIS_H, e) != ERR_OK)
        return -1;
    const vec3 blue = v3(0.42f, 0.56f, 0.66f), deep = v3(0.16f, 0.25f, 0.36f);
    const vec3 amber = v3(0.62f, 0.45f, 0.20f), ruff = v3(0.08f, 0.05f, 0.04f);
    const vec3 limbal = v3(0.08f, 0.11f, 0.15f);
    for (uint32_t y = 0; y < im.height; y++)
        for (uint32_t x = 0; x < im.width; x++) {
            float u, v;
            procgen_image_uv(&im, x, y, &u, &v);
            /* fibres: noise stretched along the radius, wrapping around */
            float fib = procgen_fbm2(u * 96.0f, v * 3.0f, 96, 0, 4, EYE_SEED);
            vec3 c = procgen_mix(deep, blue, procgen_smoothstep(0.3f, 0.7f, fib));
            float crypt = procgen_noise2(u * 48.0f, v * 6.0f, 48, 0, EYE_SEED + 7);
            c = procgen_mix(c, deep, 0.7f * procgen_smoothstep(0.72f, 0.85f, crypt));
            float wob = 0.05f * procgen_noise2(u * 24.0f, 0.5f, 24, 0, EYE_SEED + 11);
            float coll = 1.0f - procgen_smoothstep(0.28f + wob, 0.36f + wob, v);
            c = procgen_mix(c, amber, 0.65f * coll * (0.6f + 0.4f * fib));
            c = procgen_mix(c, ruff, 1.0f - procgen_smoothstep(0.02f, 0.06f, v));
            c = procgen_mix(c, limbal, procgen_smoothstep(0.82f, 0.97f, v));
            procgen_image_put(&im, x, y, c);
        }
    return procgen_image_commit(s, &im, e);
}

/* Sclera: white with fine red vessels that thin out away from the limbus
 * (v = 0 at the limbus). */
static int32_t eye_sclera_texture(struct scene *s, struct err *e)
{
    struct procgen_image im;
    if (procgen_image_new(&im, EYE_TEX_W, EYE_TEX_H, e) != ERR_OK)
        return -1;
    const vec3 white = v3(0.93f, 0.91f, 0.88f), pink = v3(0.90f, 0.78f, 0.74f);
    const vec3 vessel = v3(0.72f, 0.18f, 0.16f);
    for (uint32_t y = 0; y < im.height; y++)
        for (uint32_t x = 0; x < im.width; x++) {
            float u, v;
            procgen_image_uv(&im, x, y, &u, &v);
            float tint = procgen_fbm2(u * 16.0f, v * 8.0f, 16, 0, 3, EYE_SEED + 3);
            vec3 c = procgen_mix(white, pink, 0.5f * tint);
            /* ridged noise stretched along v: thin, mostly radial lines
             * where the fractal crosses one half */
            float f = procgen_fbm2(u * 40.0f, v * 5.0f, 40, 0, 4, EYE_SEED + 5);
            float line = 1.0f - procgen_smoothstep(0.0f, 0.018f, fabsf(f - 0.5f));
            float fade = 1.0f - procgen_smoothstep(0.0f, 0.3f, v);
            c = procgen_mix(c, vessel, 0.6f * line * fade);
            procgen_image_put(&im, x, y, c);
        }
    return procgen_image_commit(s, &im, e);
}

/* Retina (fundus): orange-red with dark vessels arching from the optic disc,
 * a darker macula at the posterior pole (v = 1). */
static int32_t eye_retina_texture(struct scene *s, struct err *e)
{
    struct procgen_image im;
    if (procgen_image_new(&im, EYE_TEX_W, EYE_TEX_H, e) != ERR_OK)
        return -1;
    const vec3 base = v3(0.85f, 0.38f, 0.16f), dark = v3(0.55f, 0.14f, 0.07f);
    const vec3 vessel = v3(0.50f, 0.06f, 0.04f), disc = v3(0.96f, 0.86f, 0.60f);
    for (uint32_t y = 0; y < im.height; y++)
        for (uint32_t x = 0; x < im.width; x++) {
            float u, v;
            procgen_image_uv(&im, x, y, &u, &v);
            float mottle = procgen_fbm2(u * 32.0f, v * 16.0f, 32, 0, 4, EYE_SEED + 13);
            vec3 c = procgen_mix(base, dark, 0.5f * mottle);
            c = procgen_mix(c, dark, procgen_smoothstep(0.80f, 0.98f, v)); /* macula */
            /* ten vessels along wiggling meridians, thinning towards the pole */
            float w = procgen_fbm2(u * 8.0f, v * 6.0f, 8, 0, 3, EYE_SEED + 17) - 0.5f;
            float m = u * 10.0f + 0.8f * w;
            float d = fabsf(m - floorf(m + 0.5f));
            float width = 0.06f * (1.0f - 0.7f * v);
            float ves = (1.0f - procgen_smoothstep(0.3f * width, width, d)) *
                        (1.0f - procgen_smoothstep(0.7f, 0.85f, v));
            c = procgen_mix(c, vessel, 0.8f * ves);
            /* optic disc, off the pole */
            float du = (u - 0.1f) * 3.0f, dv = v - 0.72f;
            float dd = sqrtf(du * du + dv * dv);
            c = procgen_mix(c, disc, 1.0f - procgen_smoothstep(0.04f, 0.06f, dd));
            procgen_image_put(&im, x, y, c);
        }
    return procgen_image_commit(s, &im, e);
}

/* Skin: warm beige with mottling and pores, redder towards the lid margin
 * (v = 0 at the margin, u around the opening). */
static int32_t eye_skin_texture(struct scene *s, struct err *e)
{
    struct procgen_image im;
    if (procgen_image_new(&im, EYE_TEX_W, EYE_TEX_H, e) != ERR_OK)
        return -1;
    const vec3 skin = v3(0.86f, 0.64f, 0.54f), shade = v3(0.74f, 0.50f, 0.42f);
    const vec3 margin = v3(0.78f, 0.42f, 0.40f);
    for (uint32_t y = 0; y < im.height; y++)
        for (uint32_t x = 0; x < im.width; x++) {
            float u, v;
            procgen_image_uv(&im, x, y, &u, &v);
            /* the patch maps a texture's u to ~30 mm around and v to ~18 mm
             * outwards: frequencies 5:3 keep the features round */
            float m = procgen_fbm2(u * 20.0f, v * 12.0f, 20, 0, 4, EYE_SEED + 19);
            float pore = procgen_noise2(u * 200.0f, v * 120.0f, 200, 0, EYE_SEED + 23);
            vec3 c = procgen_mix(shade, skin, m);
            c = v3_scale(c, 0.93f + 0.07f * pore);
            /* faint creases running around the opening */
            float crease = procgen_noise2(u * 10.0f, v * 40.0f, 10, 0, EYE_SEED + 29);
            c = v3_scale(c, 0.95f + 0.05f * crease);
            c = procgen_mix(c, margin, 1.0f - procgen_smoothstep(0.0f, 0.06f, v));
            procgen_image_put(&im, x, y, c);
        }
    return procgen_image_commit(s, &im, e);
}

/* The lids' patch: u runs around the opening (from the outer canthus, +x,
 * through the upper lid), v from the lid margin outwards. */
static vec3 eye_lid_point(const void *ctx, float u, float v)
{
    (void)ctx;
    float phi = 6.2831853f * u, c = cosf(phi), sn = sinf(phi);
    float h = sn >= 0.0f ? EYE_LID_UP : EYE_LID_DOWN;
    /* the margin: an almond, pointed at the canthi */
    float bx = EYE_LID_HALF_W * c, by = h * sn * powf(fabsf(sn), 0.3f);
    float ox = EYE_LID_OUT * c, oy = 0.85f * EYE_LID_OUT * sn;
    float g = powf(v, 1.6f); /* rows crowd at the margin, where the surface bends */
    float x = bx + (ox - bx) * g, y = by + (oy - by) * g;
    float zm = -sqrtf(fmaxf(EYE_LID_R * EYE_LID_R - (bx * bx + by * by), 1.0f));
    float z = zm + (EYE_FACE_Z - zm) * procgen_smoothstep(0.0f, 1.0f, v);
    z -= EYE_LID_FOLD * sinf((float)M_PI * fminf(2.5f * v, 1.0f)); /* the lid's fold */
    z += 0.4f * (1.0f - procgen_smoothstep(0.0f, 0.05f, v));      /* the margin tucks in */
    return v3(x, y, z);
}

/* The lashes: curved strips from the lid margin, forwards and away from the
 * opening, curling up (upper lid) or down (lower lid). */
static enum err_status eye_lashes(struct scene *s, uint32_t material, struct err *e)
{
    struct procgen_rng rng = procgen_rng_make(EYE_SEED);
    for (int k = 0; k < EYE_LASHES_UP + EYE_LASHES_DOWN; k++) {
        int upper = k < EYE_LASHES_UP;
        int i = upper ? k : k - EYE_LASHES_UP, n = upper ? EYE_LASHES_UP : EYE_LASHES_DOWN;
        /* along the lid, thinning out towards the canthi */
        float t = 0.08f + 0.84f * ((float)i + procgen_rng_float(&rng)) / (float)n;
        float u = upper ? 0.5f * t : 0.5f + 0.5f * t;
        vec3 root = eye_lid_point(NULL, u, 0.015f);
        vec3 out = v3_norm(v3(root.x, root.y, 0.0f));
        float curl = upper ? 1.0f : -1.0f;
        float len = (upper ? EYE_LASH_UP : EYE_LASH_DOWN) * procgen_rng_range(&rng, 0.7f, 1.1f);
        /* first forwards, out of the lid, then curling away from the eye */
        vec3 d0 = v3_norm(v3_add(v3_scale(out, 0.35f), v3(0.0f, 0.0f, -0.9f)));
        float sway = procgen_rng_range(&rng, -0.25f, 0.25f);
        vec3 d1 = v3_norm(v3_add(d0, v3(sway, 1.3f * curl, 0.4f)));
        vec3 side = v3_norm(v3_cross(d0, out));
        float w = 0.075f;
        vec3 mid = v3_madd(root, d0, 0.5f * len), tip = v3_madd(mid, d1, 0.5f * len);
        vec3 r0 = v3_madd(root, side, -0.5f * w), r1 = v3_madd(root, side, 0.5f * w);
        vec3 m0 = v3_madd(mid, side, -0.3f * w), m1 = v3_madd(mid, side, 0.3f * w);
        vec3 ln = v3_norm(v3_cross(side, d0));
        const vec3 tri[3][3] = {{r0, r1, m1}, {r0, m1, m0}, {m0, m1, tip}};
        const vec3 nn[3] = {ln, ln, ln};
        for (int q = 0; q < EYE_LASH_TRIS; q++)
            if (procgen_emit(s, tri[q], nn, NULL, material, e) != ERR_OK)
                return e->status;
    }
    return ERR_OK;
}

/* A profile under construction: its points and the part it belongs to. */
struct eye_part {
    struct procgen_profile *pts;
    unsigned n;
    uint32_t material;
    float u_scale;
};

/* Points of a part's profile for its share of the target (segments = points - 1). */
static unsigned eye_points(int part, double target, unsigned nphi, int fan)
{
    /* a fan segment (ending on the axis) has nphi triangles, the others 2 nphi */
    double seg = (double)eye_share[part] * target / (2.0 * nphi);
    if (fan)
        seg += 0.5;
    unsigned n = (unsigned)floor(seg + 0.5);
    return (n < 2 ? 2 : n) + 1;
}

enum err_status scene_make_eye(const struct scene_params *p, struct scene **out, struct err *e)
{
    *out = NULL;
    uint32_t target = p->tris ? p->tris : EYE_DEFAULT_TRIS;
    if (target < EYE_MIN_TRIS)
        return err_set(e, ERR_USAGE, "scene parameter tris=%u: eye needs at least %u triangles",
                       target, EYE_MIN_TRIS);
    struct scene *s = scene_new("eye");
    if (!s)
        return err_set(e, ERR_NOMEM, "scene 'eye': out of memory");
    *out = s;

    int32_t t_iris = eye_iris_texture(s, e), t_sclera = eye_sclera_texture(s, e);
    int32_t t_retina = eye_retina_texture(s, e), t_skin = eye_skin_texture(s, e);
    if (t_iris < 0 || t_sclera < 0 || t_retina < 0 || t_skin < 0)
        return e->status;

    /* transparent media: little local colour (shading weights it by
     * 1 - transmit); Fresnel does the rest. The cornea's Phong highlight is
     * the corneal reflex of the key light: its specular is set high because
     * shading scales it by 1 - transmit = 0.04 (12 x 0.04: a reflex of ~0.5). */
    const struct material mats[] = {
        /* cornea */
        {.ambient = {0.0f, 0.0f, 0.0f}, .diffuse = {0.9f, 0.95f, 1.0f},
         .specular = {12.0f, 12.0f, 12.0f}, .shininess = 400.0f, .transmit = 0.96f,
         .ior = 1.376f, .texture = -1},
        /* crystalline lens: faintly yellow, as an adult's */
        {.ambient = {0.1f, 0.09f, 0.05f}, .diffuse = {0.95f, 0.85f, 0.55f},
         .specular = {0.4f, 0.4f, 0.4f}, .shininess = 150.0f, .transmit = 0.93f, .ior = 1.41f,
         .texture = -1},
        /* vitreous body */
        {.diffuse = {0.9f, 0.9f, 0.9f}, .specular = {0.1f, 0.1f, 0.1f}, .shininess = 50.0f,
         .transmit = 0.97f, .ior = 1.336f, .texture = -1},
        /* iris */
        {.ambient = {0.5f, 0.5f, 0.5f}, .diffuse = {1.0f, 1.0f, 1.0f},
         .specular = {0.05f, 0.05f, 0.05f}, .shininess = 10.0f, .ior = 1.0f, .texture = t_iris},
        /* sclera: moist, so a soft highlight */
        {.ambient = {0.6f, 0.6f, 0.6f}, .diffuse = {0.95f, 0.95f, 0.95f},
         .specular = {0.35f, 0.35f, 0.35f}, .shininess = 60.0f, .ior = 1.0f,
         .texture = t_sclera},
        /* retina */
        {.ambient = {0.6f, 0.6f, 0.6f}, .diffuse = {1.0f, 1.0f, 1.0f},
         .specular = {0.1f, 0.1f, 0.1f}, .shininess = 20.0f, .ior = 1.0f, .texture = t_retina},
        /* skin of the lids */
        {.ambient = {0.7f, 0.7f, 0.7f}, .diffuse = {0.95f, 0.95f, 0.95f},
         .specular = {0.08f, 0.08f, 0.08f}, .shininess = 15.0f, .ior = 1.0f, .texture = t_skin},
        /* lashes */
        {.ambient = {0.06f, 0.04f, 0.03f}, .diffuse = {0.10f, 0.07f, 0.05f},
         .specular = {0.2f, 0.2f, 0.2f}, .shininess = 30.0f, .ior = 1.0f, .texture = -1},
    };
    enum { M_CORNEA, M_LENS, M_VITREOUS, M_IRIS, M_SCLERA, M_RETINA, M_SKIN, M_LASH, M_COUNT };
    uint32_t mat[M_COUNT];
    for (int i = 0; i < M_COUNT; i++) {
        int32_t m = scene_add_material(s, &mats[i], e);
        if (m < 0)
            return e->status;
        mat[i] = (uint32_t)m;
    }

    /* the schematic eye's derived dimensions */
    const float rs = EYE_R_SCLERA, rl = EYE_R_LIMBUS;
    const float zl = sqrtf(rs * rs - rl * rl); /* limbus plane */
    const float zco = zl - sqrtf(EYE_R_CORNEA_OUT * EYE_R_CORNEA_OUT - rl * rl);
    const float apex = zco + EYE_R_CORNEA_OUT;
    const float zci = apex - EYE_CORNEA_THICK - EYE_R_CORNEA_IN;
    const float rci = sqrtf(EYE_R_CORNEA_IN * EYE_R_CORNEA_IN - (zl - zci) * (zl - zci));
    const float zlc = EYE_Z_LENS_FRONT - EYE_LENS_FRONT; /* lens equator plane */
    const float rv = EYE_R_RETINA, rvr = sqrtf(rv * rv - zlc * zlc);
    const float pi = (float)M_PI, half_pi = 0.5f * (float)M_PI;

    unsigned nphi = procgen_scale_res(EYE_NPHI, target, EYE_DEFAULT_TRIS, 16);
    unsigned np[PART_COUNT];
    for (int i = 0; i < PART_COUNT; i++) {
        int fan = i != PART_CORNEA_RING && i != PART_IRIS && i != PART_VITREOUS_RING &&
                  i != PART_RETINA_BAND;
        np[i] = eye_points(i, target, nphi, fan);
    }
    unsigned total = 0;
    for (int i = 0; i < PART_COUNT; i++)
        total += np[i];
    struct procgen_profile *buf = malloc(total * sizeof *buf);
    if (!buf)
        return err_set(e, ERR_NOMEM, "scene 'eye': out of memory");
    struct eye_part part[PART_COUNT];
    unsigned off = 0;
    for (int i = 0; i < PART_COUNT; i++) {
        part[i] = (struct eye_part){buf + off, np[i], 0, 1.0f};
        off += np[i];
    }
    struct eye_part *q;

    /* Every rim two parts share is written as the same (rho, z) pair into
     * both profiles, so their vertices are bit-identical (watertight). */
    q = &part[PART_SCLERA]; /* limbus to the back pole, outward */
    procgen_profile_ellipse(q->pts, q->n, rs, rs, 0.0f, asinf(rl / rs), pi, 0, 0.0f, 1.0f);
    q->pts[0].rho = rl, q->pts[0].z = zl;
    q->material = mat[M_SCLERA];

    q = &part[PART_CORNEA_FRONT]; /* apex to limbus, outward */
    procgen_profile_ellipse(q->pts, q->n, EYE_R_CORNEA_OUT, EYE_R_CORNEA_OUT, zco, 0.0f,
                            asinf(rl / EYE_R_CORNEA_OUT), 0, 0.0f, 1.0f);
    q->pts[q->n - 1].rho = rl, q->pts[q->n - 1].z = zl;
    q->material = mat[M_CORNEA];

    q = &part[PART_CORNEA_BACK]; /* apex to its rim; the cornea lies outside, so normals inward */
    procgen_profile_ellipse(q->pts, q->n, EYE_R_CORNEA_IN, EYE_R_CORNEA_IN, zci, 0.0f,
                            atan2f(rci, zl - zci), 1, 0.0f, 1.0f);
    q->pts[q->n - 1].rho = rci, q->pts[q->n - 1].z = zl;
    q->material = mat[M_CORNEA];

    q = &part[PART_CORNEA_RING]; /* closes the shell at the limbus, facing into the eye */
    procgen_profile_line(q->pts, q->n, rci, zl, rl, zl, 0.0f, -1.0f, 0.0f, 1.0f);
    q->material = mat[M_CORNEA];

    q = &part[PART_IRIS]; /* v from the pupil margin to the root, as the texture expects */
    procgen_profile_line(q->pts, q->n, EYE_R_PUPIL, EYE_Z_IRIS, EYE_R_IRIS, EYE_Z_IRIS, 0.0f,
                         1.0f, 0.0f, 1.0f);
    q->material = mat[M_IRIS];

    q = &part[PART_LENS_FRONT];
    procgen_profile_ellipse(q->pts, q->n, EYE_R_LENS, EYE_LENS_FRONT, zlc, 0.0f, half_pi, 0,
                            0.0f, 0.5f);
    q->pts[q->n - 1].rho = EYE_R_LENS, q->pts[q->n - 1].z = zlc;
    q->material = mat[M_LENS];

    q = &part[PART_LENS_BACK];
    procgen_profile_ellipse(q->pts, q->n, EYE_R_LENS, EYE_LENS_BACK, zlc, half_pi, pi, 0, 0.5f,
                            1.0f);
    q->pts[0].rho = EYE_R_LENS, q->pts[0].z = zlc;
    q->material = mat[M_LENS];

    q = &part[PART_VITREOUS_RING]; /* from the lens equator out to the retina */
    procgen_profile_line(q->pts, q->n, EYE_R_LENS, zlc, rvr, zlc, 0.0f, 1.0f, 0.0f, 1.0f);
    q->material = mat[M_VITREOUS];

    /* The retina closes the vitreous body at the back: an opaque surface, so
     * rays inside the vitreous end there instead of reflecting on inside a
     * transparent shell (which multiplies rays without adding a layer a
     * surgeon sees). Seen from inside, so normals inward. */
    const float th_lc = atan2f(rvr, zlc), th_front = acosf(EYE_Z_RETINA_FRONT / rv);
    q = &part[PART_RETINA];
    procgen_profile_ellipse(q->pts, q->n, rv, rv, 0.0f, th_lc, pi, 1, 0.1f, 1.0f);
    q->pts[0].rho = rvr, q->pts[0].z = zlc;
    q->material = mat[M_RETINA];

    q = &part[PART_RETINA_BAND]; /* forward to just behind the iris root */
    procgen_profile_ellipse(q->pts, q->n, rv, rv, 0.0f, th_front, th_lc, 1, 0.0f, 0.1f);
    q->pts[q->n - 1].rho = rvr, q->pts[q->n - 1].z = zlc;
    q->material = mat[M_RETINA];

    /* the eye at the origin, looking down -z towards the camera */
    struct procgen_frame f = procgen_frame_axis(v3(0, 0, 0), v3(0, 0, -1), 1.0f);
    uint32_t want = 0;
    for (int i = 0; i < PART_COUNT; i++)
        want += procgen_revolve_count(part[i].pts, part[i].n, nphi);
    unsigned lid_nu = procgen_scale_res(EYE_LID_NU, target, EYE_DEFAULT_TRIS, 16);
    unsigned lid_nv = procgen_scale_res(EYE_LID_NV, target, EYE_DEFAULT_TRIS, 4);
    want += procgen_patch_count(lid_nu, lid_nv);
    want += EYE_LASH_TRIS * (EYE_LASHES_UP + EYE_LASHES_DOWN);
    enum err_status st = scene_reserve(s, want, e);
    for (int i = 0; i < PART_COUNT && st == ERR_OK; i++)
        st = procgen_revolve(s, &f, part[i].pts, part[i].n, nphi, part[i].u_scale,
                             part[i].material, e);
    free(buf);
    if (st == ERR_OK)
        st = procgen_patch(s, eye_lid_point, NULL, lid_nu, lid_nv, 1, 4.0f, 1.0f, mat[M_SKIN],
                           e);
    if (st == ERR_OK)
        st = eye_lashes(s, mat[M_LASH], e);
    if (st != ERR_OK)
        return st;

    /* a key light above left of the camera (the corneal reflex), a weak fill
     * from the right; together N.L-lit surfaces stay below 1 */
    int shadows = p->shadows == 1;
    const float l0[3] = {60.0f, 55.0f, -90.0f}, c0[3] = {0.80f, 0.78f, 0.74f};
    const float l1[3] = {-70.0f, -20.0f, -60.0f}, c1[3] = {0.22f, 0.24f, 0.28f};
    if (scene_add_light(s, l0, c0, shadows, e) != ERR_OK ||
        scene_add_light(s, l1, c1, shadows, e) != ERR_OK)
        return e->status;
    for (int k = 0; k < 3; k++)
        s->ambient[k] = 0.15f;
    s->background[0] = 0.04f, s->background[1] = 0.06f, s->background[2] = 0.08f;
    /* a surgeon's microscope view: in front, a little above and to the side */
    s->camera = (struct camera){{5.0f, 6.0f, -62.0f}, {0.0f, 0.0f, -6.0f}, {0, 1, 0}, 30.0f};
    return ERR_OK;
}
