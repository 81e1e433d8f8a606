/* shade.c: GetColor: ambient, diffuse and specular terms from each light, with hard shadows.
 * Lesson 09: I = I_A·kd + Σ_L I_L·(kd (N·L) + ks (R·V)^n), unless L is shadowed. */
#include "shade.h"

#include <math.h>

RS_TWIN rs_shading shade(const rs_scene *scene, const rs_accel *accel, const rs_methods *m, const rs_ray *ray,
                 const rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (hit->prim < 0) {
        rs_shading miss = {rs_v3(0, 0, 0), rs_v3(0, 0, 0), scene->background};
        return miss;
    }
    const rs_material *mat = rs_scene_prim_material(scene, hit->prim);
    const rs_vec3 P = rs_ray_at(ray->P0, ray->V, hit->t);
    rs_vec3 N = rs_prim_normal(scene, hit->prim, P, &hit->is);
    /* Surfaces are two-sided: use the normal on the side the ray came from. */
    const bool flipped = rs_dot(N, ray->V) > 0.0;
    if (flipped) N = rs_neg(N);
    /* Toward the eye: E = −V / |V| */
    const rs_vec3 E = rs_neg(rs_normalize(ray->V));
    /* Ambient: I_A · kd */
    const rs_vec3 ambient = rs_mul(scene->ambient, mat->diffuse);
    rs_vec3 color = ambient;
    rs_step *s = NULL;
    if (RS_TRACING(tr)) {
        s = rs_trace_open(tr, "shade");
        rs_step_int(s, "object", hit->object);
        rs_step_int(s, "prim", hit->prim);
        rs_step_vec(s, "P", P);
        rs_step_vec(s, "N", N);
        rs_step_bool(s, "flipped", flipped);
        rs_step_vec(s, "E", E);
        rs_step_str(s, "material", mat->name);
        rs_step_vec(s, "kd", mat->diffuse);
        rs_step_vec(s, "ks", mat->specular);
        rs_step_num(s, "n", mat->shininess);
        rs_step_vec(s, "ambient", ambient);
    }
    for (int k = 0; k < scene->n_lights; k++) {
        const rs_light *light = &scene->lights[k];
        rs_vec3 L;
        double t_light;
        if (light->type == RS_LIGHT_POINT) {
            const rs_vec3 to_light = rs_sub(light->position, P);
            t_light = rs_length(to_light);
            L = rs_scale(to_light, 1.0 / t_light);
        } else {
            L = rs_neg(light->direction);
            t_light = INFINITY;
        }
        const double NdotL = rs_dot(N, L);
        rs_step *ls = RS_TRACING(tr) ? rs_step_push(s, "lights") : NULL;
        if (ls != NULL) {
            rs_step_int(ls, "light", k);
            rs_step_vec(ls, "L", L);
            rs_step_num(ls, "NdotL", NdotL);
            rs_step_bool(ls, "facing", NdotL > 0.0);
        }
        /* A light behind the surface adds nothing and needs no shadow ray. */
        if (!(NdotL > 0.0)) continue;
        /* Shadow ray from P toward the light; anything between them blocks it. */
        const rs_ray shadow_ray = {P, L};
        rs_hit blocker;
        if (ls != NULL) rs_step_int(ls, "shadow_step", rs_trace_n_steps(tr));
        const bool shadowed = rs_accel_intersect(accel, &shadow_ray, t_light, m, "shadow", &blocker, stats, tr);
        if (ls != NULL) {
            rs_step_bool(ls, "shadowed", shadowed);
            if (shadowed) rs_step_int(ls, "blocker", blocker.object);
        }
        if (shadowed) continue;
        /* Diffuse: I_L · kd · (N·L) */
        const rs_vec3 diffuse = rs_scale(rs_mul(light->color, mat->diffuse), NdotL);
        /* Reflected light direction R = 2 (N·L) N − L; specular: I_L · ks · (R·E)^n */
        const rs_vec3 R = rs_sub(rs_scale(N, 2.0 * NdotL), L);
        const double RdotE = rs_dot(R, E);
        const double highlight = RdotE > 0.0 ? pow(RdotE, mat->shininess) : 0.0;
        const rs_vec3 specular = rs_scale(rs_mul(light->color, mat->specular), highlight);
        color = rs_add(color, rs_add(diffuse, specular));
        if (ls != NULL) {
            rs_step_vec(ls, "diffuse", diffuse);
            rs_step_vec(ls, "R", R);
            rs_step_num(ls, "RdotE", RdotE);
            rs_step_vec(ls, "specular", specular);
        }
    }
    if (RS_TRACING(tr)) {
        rs_step_vec(s, "color", color);
        rs_trace_close(tr);
    }
    rs_shading result = {P, N, color};
    return result;
}

static RS_COLD rs_shading traced(const rs_scene *scene, const rs_accel *accel, const rs_methods *m,
                                 const rs_ray *ray, const rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    return shade(scene, accel, m, ray, hit, stats, tr);
}

rs_shading rs_shade(const rs_scene *scene, const rs_accel *accel, const rs_methods *m, const rs_ray *ray,
                    const rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(scene, accel, m, ray, hit, stats, tr);
    return shade(scene, accel, m, ray, hit, stats, NULL);
}
