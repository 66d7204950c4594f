/* The brute-force oracle: see brute.h. */
#include "harness/brute.h"

#include <math.h>
#include <stdint.h>

bool brute_degenerate(const struct scene_tri *t)
{
    double e1[3], e2[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = (double)t->v[1][k] - (double)t->v[0][k];
        e2[k] = (double)t->v[2][k] - (double)t->v[0][k];
    }
    double n0 = e1[1] * e2[2] - e1[2] * e2[1], n1 = e1[2] * e2[0] - e1[0] * e2[2],
           n2 = e1[0] * e2[1] - e1[1] * e2[0];
    return n0 == 0 && n1 == 0 && n2 == 0;
}

/* Where the ray o + t d, t in [tmin, tmax], is inside triangle t's
 * bounding box grown by tol: false if nowhere. */
static bool ray_box_range(const double o[3], const double d[3], const struct scene_tri *t,
                          double tol, double tmin, double tmax, double *enter, double *leave)
{
    double t0 = tmin, t1 = tmax;
    for (int k = 0; k < 3; k++) {
        double v0 = (double)t->v[0][k], v1 = (double)t->v[1][k], v2 = (double)t->v[2][k];
        double lo = fmin(v0, fmin(v1, v2)) - tol, hi = fmax(v0, fmax(v1, v2)) + tol;
        if (d[k] == 0) {
            if (o[k] < lo || o[k] > hi)
                return false;
            continue;
        }
        double a = (lo - o[k]) / d[k], b = (hi - o[k]) / d[k];
        t0 = fmax(t0, fmin(a, b));
        t1 = fmin(t1, fmax(a, b));
    }
    *enter = t0;
    *leave = t1;
    return t0 <= t1;
}

struct brute_expect brute_nearest(const struct scene *s, const struct ray *r)
{
    struct brute_expect x = {{.t = INFINITY, .prim = HIT_NONE}, false};
    double o[3], d[3];
    for (int k = 0; k < 3; k++) {
        o[k] = (double)r->org[k];
        d[k] = (double)r->dir[k];
    }
    double dl = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(dl > 0) || !isfinite(dl) || !isfinite(o[0] + o[1] + o[2]))
        return x; /* not a ray: a miss */
    double tmin = (double)r->tmin, tmax = (double)r->tmax;
    double t_def = HUGE_VAL, t_def2 = HUGE_VAL, t_pos = HUGE_VAL, tol_def = 0;
    uint32_t p_def = HIT_NONE;
    bool possible = false;
    for (uint32_t i = 0; i < s->ntris; i++) {
        const struct scene_tri *tri = &s->tris[i];
        if (brute_degenerate(tri))
            continue; /* zero area: never hit */
        double v0[3], e1[3], e2[3], tv[3];
        /* The tracers' float arithmetic works on differences (v - v0,
         * o - v0), exact or nearly so however far from the origin: its
         * error scales with them, not with the coordinates. */
        double scale = 0;
        for (int k = 0; k < 3; k++) {
            v0[k] = (double)tri->v[0][k];
            e1[k] = (double)tri->v[1][k] - v0[k];
            e2[k] = (double)tri->v[2][k] - v0[k];
            tv[k] = o[k] - v0[k];
            scale = fmax(scale, fmax(fabs(tv[k]), fmax(fabs(e1[k]), fabs(e2[k]))));
        }
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
        double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double cosang = fabs(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / (nl * dl);
        double size = sqrt(nl);
        double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2],
                       d[0] * e2[1] - d[1] * e2[0]};
        double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
        double q[3] = {tv[1] * e1[2] - tv[2] * e1[1], tv[2] * e1[0] - tv[0] * e1[2],
                       tv[0] * e1[1] - tv[1] * e1[0]};
        /* How far float rounding reaches, in barycentrics and in t. */
        double rel = 3e-5 * fmax(1.0, scale / size) / fmax(cosang, 1e-9);
        if (cosang < 1e-4) {
            /* Nearly parallel: only a ray close to the plane could hit. */
            double dist = fabs(n[0] * tv[0] + n[1] * tv[1] + n[2] * tv[2]) / nl;
            double tol = 1e-4 * fmax(scale, size);
            double enter, leave;
            if (dist <= tol && ray_box_range(o, d, tri, tol, tmin, tmax, &enter, &leave)) {
                /* In its plane, or as good as, and across the triangle's
                 * box: rounding may put a hit anywhere the ray crosses it. */
                possible = true;
                t_pos = fmin(t_pos, enter);
            }
            continue;
        }
        double u = (tv[0] * p[0] + tv[1] * p[1] + tv[2] * p[2]) / det;
        double v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
        double t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
        double w = fmin(fmin(u, v), 1.0 - u - v);
        double tol_t = rel * (fabs(t) + scale / dl);
        bool def = w > rel && t > tmin + tol_t && t < tmax - tol_t;
        bool pos = w >= -rel && t >= tmin - tol_t && t <= tmax + tol_t;
        if (def) {
            if (t < t_def) {
                t_def2 = t_def;
                t_def = t;
                tol_def = tol_t;
                p_def = i;
            } else if (t < t_def2) {
                t_def2 = t;
            }
        } else if (pos) {
            possible = true;
            t_pos = fmin(t_pos, t);
        }
    }
    if (p_def == HIT_NONE) {
        x.ambiguous = possible;
        return x;
    }
    x.h = (struct hit){.t = (float)t_def, .prim = p_def};
    if (r->kind == RAY_SHADOW)
        return x;
    /* A nearer hit that may or may not be there, or a second hit the float
     * distances cannot tell apart (and the agreement rule does not cover). */
    if (t_pos < t_def && (t_def - t_pos) > 1e-5 * t_def)
        x.ambiguous = true;
    if ((t_def2 - t_def) > 1e-4 * t_def && (t_def2 - t_def) <= 2.0 * tol_def)
        x.ambiguous = true;
    return x;
}

