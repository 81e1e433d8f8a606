/* trace_scene.c: the scene's camera, lights, materials and objects, as a trace records them.
 * Lesson: all; each object as the code resolved it (normalised normals, derived planes). */
#include "trace_scene.h"
#include "shapes/kind.h"

/* Primitive k's resolved fields, as its kind describes them (shapes/kind.h). */
static void describe_prim(rs_step *o, const rs_scene *scene, int k)
{
    const rs_shape_kind *kind = rs_shape_kinds[rs_prim_kind(scene->prims[k])];
    if (kind->describe != NULL) kind->describe(o, scene, k);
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
