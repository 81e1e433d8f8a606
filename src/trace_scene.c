/* trace_scene.c: the scene's camera, lights, materials and objects, as a trace records them.
 * Lesson: all; each object as the code resolved it (normalised normals, derived planes). */
#include "trace_scene.h"

static void describe_prim(rs_step *o, const rs_scene *scene, int k)
{
    const rs_shape *s = rs_scene_shape(scene, k);
    if (s == NULL) {
        rs_triangle tri;
        rs_scene_tri(scene, rs_prim_index(scene->prims[k]), &tri);
        for (int v = 0; v < 3; v++) rs_step_push_vec(o, "vertices", tri.T[v]);
        rs_step_vec(o, "N", tri.N);
        rs_step_num(o, "d", tri.d);
        rs_step_num(o, "area", tri.area);
        return;
    }
    switch (s->type) {
    case RS_SHAPE_SPHERE:
        rs_step_vec(o, "center", s->u.sphere.O);
        rs_step_num(o, "radius", s->u.sphere.r);
        break;
    case RS_SHAPE_PLANE:
        rs_step_vec(o, "normal", s->u.plane.N);
        rs_step_num(o, "d", s->u.plane.d);
        break;
    case RS_SHAPE_BOX:
        rs_step_vec(o, "min", s->u.box.min);
        rs_step_vec(o, "max", s->u.box.max);
        break;
    case RS_SHAPE_CYLINDER:
    case RS_SHAPE_CONE: {
        const rs_quadric *q = s->type == RS_SHAPE_CYLINDER ? &s->u.cylinder : &s->u.cone;
        rs_step_vec(o, "base", q->B);
        rs_step_vec(o, "axis", q->A);
        rs_step_num(o, "radius", q->r);
        rs_step_num(o, "height", q->h);
        /* The top disc's centre, or the cone's apex: B + h·A. */
        rs_step_vec(o, s->type == RS_SHAPE_CYLINDER ? "top" : "apex", rs_ray_at(q->B, q->A, q->h));
        rs_step_vec(o, "U", q->U);
        rs_step_vec(o, "W", rs_cross(q->A, q->U));
        break;
    }
    case RS_SHAPE_ELLIPSOID:
        rs_step_vec(o, "center", s->u.ellipsoid.C);
        rs_step_vec(o, "radii", s->u.ellipsoid.R);
        break;
    case RS_SHAPE_POLYGON: {
        const rs_polygon *p = &s->u.polygon;
        for (int v = 0; v < p->n; v++) rs_step_push_vec(o, "vertices", p->T[v]);
        rs_step_vec(o, "N", p->N);
        rs_step_num(o, "d", p->d);
        rs_step_num(o, "area", p->area);
        rs_step_bool(o, "convex", p->convex);
        rs_step_str(o, "method", p->convex ? "edges" : "crossings");
        break;
    }
    case RS_SHAPE_TRIANGLE:
    case RS_SHAPE_COUNT:
        break;
    }
}

void rs_trace_describe_scene(rs_trace *tr, const rs_scene *scene)
{
    rs_step *h = rs_trace_header(tr);
    const rs_camera *cam = &scene->camera;
    rs_step *c = rs_step_obj(h, "camera");
    rs_step_vec(c, "eye", cam->eye);
    rs_step_vec(c, "towards", cam->towards);
    rs_step_vec(c, "up", cam->up);
    rs_step_vec(c, "right", cam->right);
    rs_step_vec(c, "up_prime", cam->up_);
    rs_step_num(c, "half_angle", cam->half_angle);
    rs_step_num(c, "distance", cam->distance);
    rs_step_vec(h, "background", scene->background);
    rs_step_vec(h, "ambient", scene->ambient);
    for (int k = 0; k < scene->n_lights; k++) {
        const rs_light *l = &scene->lights[k];
        rs_step *ls = rs_step_push(h, "lights");
        rs_step_int(ls, "id", k);
        rs_step_str(ls, "type", l->type == RS_LIGHT_POINT ? "point" : "directional");
        if (l->type == RS_LIGHT_POINT) rs_step_vec(ls, "position", l->position);
        else rs_step_vec(ls, "direction", l->direction);
        rs_step_vec(ls, "color", l->color);
    }
    if (scene->n_lights == 0) rs_step_nums(h, "lights", NULL, 0);
    for (int k = 0; k < scene->n_materials; k++) {
        const rs_material *m = &scene->materials[k];
        rs_step *ms = rs_step_push(h, "materials");
        rs_step_str(ms, "name", m->name);
        rs_step_vec(ms, "diffuse", m->diffuse);
        rs_step_vec(ms, "specular", m->specular);
        rs_step_num(ms, "shininess", m->shininess);
    }
    for (int k = 0; k < scene->n_objects; k++) {
        const rs_object *obj = &scene->objects[k];
        rs_step *o = rs_step_push(h, "objects");
        rs_step_int(o, "id", k);
        rs_step_str(o, "type", obj->is_mesh ? "mesh" : rs_shape_type_name(obj->type));
        rs_step_str(o, "name", obj->name);
        rs_step_str(o, "material", scene->materials[obj->material].name);
        rs_step_int(o, "first_prim", obj->first_prim);
        rs_step_int(o, "n_prims", obj->n_prims);
        rs_vec3 lo = rs_v3(INFINITY, INFINITY, INFINITY), hi = rs_neg(lo);
        for (int p = obj->first_prim; p < obj->first_prim + obj->n_prims; p++) {
            rs_vec3 pmin, pmax;
            rs_prim_bounds(scene, p, &pmin, &pmax);
            lo = rs_vmin(lo, pmin);
            hi = rs_vmax(hi, pmax);
        }
        if (obj->n_prims == 1) describe_prim(o, scene, obj->first_prim);
        rs_step *b = rs_step_obj(o, "bounds");
        rs_step_vec(b, "min", lo);
        rs_step_vec(b, "max", hi);
    }
    if (scene->n_objects == 0) rs_step_nums(h, "objects", NULL, 0);
}

void rs_trace_describe_format(rs_trace *tr)
{
    rs_step *h = rs_trace_header(tr);
    rs_step_str(h, "format", "raystep-trace");
    rs_step_int(h, "version", 1);
}

void rs_trace_describe_run(rs_trace *tr, const char *scene_path, const rs_scene *scene,
                           const rs_render_options *opt, rs_accel_kind accel, int i, int j)
{
    rs_trace_describe_run_named(tr, scene_path, scene, opt, rs_accel_kind_name(accel), i, j);
}

void rs_trace_describe_run_named(rs_trace *tr, const char *scene_path, const rs_scene *scene,
                                 const rs_render_options *opt, const char *accel, int i, int j)
{
    rs_step *h = rs_trace_header(tr);
    rs_trace_describe_format(tr);
    rs_step_str(h, "scene", scene_path);
    const long image[2] = {opt->width, opt->height}, pixel[2] = {i, j};
    rs_step_ints(h, "image", image, 2);
    rs_step_ints(h, "pixel", pixel, 2);
    rs_step_str(h, "accel", accel);
    rs_step *m = rs_step_obj(h, "methods");
    rs_step_str(m, "sphere", opt->methods.sphere == RS_SPHERE_GEOMETRIC ? "geometric" : "algebraic");
    rs_step_str(m, "triangle", opt->methods.triangle == RS_TRIANGLE_BARYCENTRIC ? "barycentric" : "edges");
    rs_step_int(h, "spp", opt->spp);
    rs_step_num(h, "epsilon", RS_T_EPS);
    rs_trace_describe_scene(tr, scene);
}

void rs_trace_describe_hit(rs_trace *tr, const rs_sample *first, rs_vec3 pixel_color)
{
    rs_step *f = rs_trace_footer(tr);
    if (first->hit.prim < 0) {
        rs_step_null(f, "hit");
    } else {
        rs_step *h = rs_step_obj(f, "hit");
        rs_step_int(h, "object", first->hit.object);
        rs_step_int(h, "prim", first->hit.prim);
        rs_step_num(h, "t", first->hit.t);
        rs_step_vec(h, "P", first->shading.P);
        rs_step_vec(h, "N", first->shading.N);
        rs_step_vec(h, "color", first->shading.color);
    }
    rs_step_vec(f, "color", pixel_color);
}
