/* trace_util.h: reading traces back in tests (cJSON), shared by the trace-content tests. */
#ifndef RS_TRACE_UTIL_H
#define RS_TRACE_UTIL_H

#include <cJSON.h>
#include <stdlib.h>
#include <string.h>
#include "test_util.h"
#include "../src/accel/accel.h"
#include "../src/render.h"
#include "../src/scene.h"
#include "../src/trace.h"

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

#endif
