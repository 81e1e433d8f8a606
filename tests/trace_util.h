/* trace_util.h: reading traces back in tests (cJSON), shared by the trace-content tests. */
#ifndef RS_TRACE_UTIL_H
#define RS_TRACE_UTIL_H

#include <cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_util.h"
#include "../src/accel/accel.h"
#include "../src/render.h"
#include "../src/scene.h"
#include "../src/fileio.h"
#include "../src/trace.h"
#include "../src/trace_pixel.h"
#include "../src/trace_scene.h"

/* Each test file names its dumped traces: #define TRACE_DUMP_NAME "test_box" before
 * including this header. */
#ifndef TRACE_DUMP_NAME
#define TRACE_DUMP_NAME "trace"
#endif

/* A scene from JSON text; the test fails when it is invalid. */
static inline rs_scene *rs_t_parse_scene(const char *json)
{
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, "test.json", NULL, &err);
    if (scene == NULL) fail_msg("scene: %s (%s)", err.msg, err.path);
    return scene;
}

/* The n-th step (0-based) of the given kind, or NULL. */
static inline cJSON *rs_t_nth_step(const cJSON *doc, const char *kind, int n)
{
    cJSON *step;
    cJSON_ArrayForEach(step, cJSON_GetObjectItemCaseSensitive(doc, "steps")) {
        if (strcmp(cJSON_GetObjectItemCaseSensitive(step, "kind")->valuestring, kind) == 0 && n-- == 0) return step;
    }
    return NULL;
}

static inline int rs_t_count(const cJSON *doc, const char *kind)
{
    int n = 0;
    while (rs_t_nth_step(doc, kind, n) != NULL) n++;
    return n;
}

static inline double rs_t_num(const cJSON *obj, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!cJSON_IsNumber(v)) fail_msg("field %s is not a number", key);
    return v->valuedouble;
}

static inline rs_vec3 rs_t_vec(const cJSON *obj, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (cJSON_GetArraySize(v) != 3) fail_msg("field %s is not a vec3", key);
    return rs_v3(cJSON_GetArrayItem(v, 0)->valuedouble, cJSON_GetArrayItem(v, 1)->valuedouble,
                 cJSON_GetArrayItem(v, 2)->valuedouble);
}

static inline bool rs_t_null(const cJSON *obj, const char *key)
{
    return cJSON_IsNull(cJSON_GetObjectItemCaseSensitive(obj, key));
}

static inline bool rs_t_has_note(const cJSON *step, const char *id)
{
    const cJSON *note;
    cJSON_ArrayForEach(note, cJSON_GetObjectItemCaseSensitive(step, "notes")) {
        if (strcmp(cJSON_GetObjectItemCaseSensitive(note, "id")->valuestring, id) == 0) return true;
    }
    return false;
}

/* With RS_TRACE_DUMP set (make test does), every whole trace a test makes is also
 * written to that folder, and the schema test validates them all. */
static inline void rs_t_dump(const char *text)
{
    static int count;
    const char *dir = getenv("RS_TRACE_DUMP");
    if (dir == NULL) return;
    char path[512];
    snprintf(path, sizeof path, "%s/%s-%02d.json", dir, TRACE_DUMP_NAME, count++);
    rs_error err = {0};
    if (!rs_write_text_file(path, text, &err)) fail_msg("cannot dump %s: %s", path, err.msg);
}

/* Pixel (i, j) of the image opt describes, through accel: the document rs_trace_pixel
 * writes (the one `raystep trace` writes), dumped by rs_t_dump and parsed back
 * (cJSON_Delete it). */
static inline cJSON *rs_t_trace_pixel(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
                                      int i, int j)
{
    rs_error err = {0};
    char *text = rs_trace_pixel(scene, accel, opt, "test.json", i, j, 1000, &err);
    if (text == NULL) fail_msg("rs_trace_pixel: %s", err.msg);
    rs_t_dump(text);
    cJSON *doc = cJSON_Parse(text);
    assert_non_null(doc);
    free(text);
    return doc;
}

/* Traces the one pixel of a 1×1 image whose camera sits at P0 looking along V: that
 * pixel's ray is P0 + tV, through the whole pipeline (closest hit, shading), with
 * `objects` the JSON of the scene's objects. Returns the parsed trace (cJSON_Delete it). */
static inline cJSON *rs_t_trace_camera_ray(const char *objects, rs_vec3 P0, rs_vec3 V)
{
    char json[4096];
    const rs_vec3 up = fabs(V.y) > 0.9 * rs_length(V) ? rs_v3(1, 0, 0) : rs_v3(0, 1, 0);
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [%.17g, %.17g, %.17g], \"towards\": [%.17g, %.17g, %.17g], \"up\": [%g, %g, %g]},"
             " \"image\": {\"width\": 1, \"height\": 1}, \"objects\": [%s]}",
             P0.x, P0.y, P0.z, V.x, V.y, V.z, up.x, up.y, up.z, objects);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, "test.json", NULL, &err);
    if (scene == NULL) fail_msg("scene: %s (%s)", err.msg, err.path);
    rs_accel *accel = rs_accel_build(scene, RS_ACCEL_LIST, &err);
    assert_non_null(accel);
    rs_render_options opt = {.width = 1, .height = 1, .spp = 1, .threads = 1,
                             .methods = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES}};
    cJSON *doc = rs_t_trace_pixel(scene, accel, &opt, 0, 0);
    rs_accel_destroy(accel);
    rs_scene_destroy(scene);
    return doc;
}

static inline const char *rs_t_str(const cJSON *obj, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!cJSON_IsString(v)) fail_msg("field %s is not a string", key);
    return v->valuestring;
}

static inline bool rs_t_true(const cJSON *obj, const char *key)
{
    return cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(obj, key));
}

/* Traces the closest hit of one ray through the given accelerator and returns the
 * parsed trace (cJSON_Delete it). */
static inline cJSON *rs_t_trace_ray(const rs_scene *scene, rs_accel_kind kind, rs_ray ray, rs_hit *hit)
{
    rs_error err = {0};
    rs_accel *accel = rs_accel_build(scene, kind, &err);
    if (accel == NULL) fail_msg("%s", err.msg);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_trace *tr = rs_trace_create(10000);
    rs_accel_intersect(accel, &ray, INFINITY, &m, "primary", hit, NULL, tr);
    char *text = rs_trace_print(tr);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    rs_trace_destroy(tr);
    rs_accel_destroy(accel);
    return doc;
}

/* Like rs_t_trace_ray, with build options, as a whole trace document (header,
 * accel_info, steps, hit), dumped by rs_t_dump for the schema test. Checks that the hit is the
 * same, bit for bit, with tracing off. */
static inline cJSON *rs_t_trace_ray_with(const rs_scene *scene, rs_accel_kind kind, const rs_accel_options *opt,
                                         rs_ray ray, rs_hit *hit)
{
    rs_error err = {0};
    rs_accel *accel = rs_accel_build_with(scene, kind, opt, &err);
    if (accel == NULL) fail_msg("%s", err.msg);
    const rs_methods m = {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES};
    rs_trace *tr = rs_trace_create(100000);
    const rs_render_options ropt = {1, 1, 1, 1, m, false, NULL};
    rs_trace_describe_run(tr, "test.json", scene, &ropt, kind, 0, 0);
    rs_accel_describe(accel, rs_step_obj(rs_trace_header(tr), "accel_info"));
    rs_accel_intersect(accel, &ray, INFINITY, &m, "primary", hit, NULL, tr);
    rs_hit untraced;
    rs_accel_intersect(accel, &ray, INFINITY, &m, "primary", &untraced, NULL, NULL);
    if (untraced.prim != hit->prim || memcmp(&untraced.t, &hit->t, sizeof hit->t) != 0)
        fail_msg("traced hit prim %d t %.17g, untraced prim %d t %.17g", hit->prim, hit->t, untraced.prim, untraced.t);
    rs_sample first;
    memset(&first, 0, sizeof first);
    first.ray = ray;
    first.hit = *hit;
    if (hit->prim >= 0) first.shading.P = rs_ray_at(ray.P0, ray.V, hit->t);
    rs_trace_describe_hit(tr, &first, rs_v3(0, 0, 0));
    char *text = rs_trace_print(tr);
    rs_t_dump(text);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    rs_trace_destroy(tr);
    rs_accel_destroy(accel);
    return doc;
}

/* The n-th element of the array under key, as a number. */
static inline double rs_t_at(const cJSON *obj, const char *key, int n)
{
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(obj, key);
    const cJSON *v = cJSON_GetArrayItem(arr, n);
    if (!cJSON_IsNumber(v)) fail_msg("%s[%d] is not a number", key, n);
    return v->valuedouble;
}

/* The size of the array under key (-1 when it is not an array). */
static inline int rs_t_len(const cJSON *obj, const char *key)
{
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(obj, key);
    return cJSON_IsArray(arr) ? cJSON_GetArraySize(arr) : -1;
}

#endif
