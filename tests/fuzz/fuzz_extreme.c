/* fuzz_extreme.c: libFuzzer target with extreme magnitudes in every numeric field.
 * The input is not text but a recipe: bytes choose the objects (every shape, and a mesh
 * with a transform) and each number, ordinary (-8 to 8) or of magnitude 1e-300 to
 * 1e300, in the camera, lights, materials, objects and transforms. The scene built from
 * it goes through the reader; a scene that loads must hold finite values, then every
 * accelerator must return brute force's hit (accel_check.h), and a render, a trace of
 * one pixel and its printing must run clean.
 * Issue 19: undefined behaviour and wrong images from huge or tiny extents. */
#include "fuzz_util.h"

#include <math.h>
#include <stdarg.h>

#include "../../src/render.h"
#include "../../src/trace_scene.h"
#include "accel_check.h"

typedef struct recipe {
    const uint8_t *data;
    size_t size, at;
    char *json;
    size_t len, cap;
} recipe;

static unsigned next_byte(recipe *r) { return r->at < r->size ? r->data[r->at++] : 0; }

static void emit(recipe *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void emit(recipe *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(r->json + r->len, r->cap - r->len, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= r->cap - r->len) abort();   /* the cap below bounds every recipe */
    r->len += (size_t)n;
}

/* One number: a byte below 64 is an ordinary value (a − 32)/4; otherwise the next byte
 * gives a power of ten from 1e-300 to 1e300 in steps of 1e5, the first a mantissa
 * 1 to 1.875 and a sign. Colours, the camera's angle and sizes take the same bytes into
 * the ranges the format allows (fraction, angle, size_num), so that scenes load. */
static double number(recipe *r)
{
    const unsigned a = next_byte(r);
    if (a < 64) return ((double)a - 32.0) / 4.0;
    const unsigned b = next_byte(r);
    const double m = 1.0 + (double)((a >> 1) & 7) / 8.0;
    const double v = m * pow(10.0, -300.0 + (5.0 * (double)(b % 121)));
    return (a & 1) ? -v : v;
}

/* A colour component or weight, which the format keeps in [0, 1]: ordinary a/63, or
 * a power of ten from 1e-300 to 1. */
static double fraction(recipe *r)
{
    const unsigned a = next_byte(r);
    if (a < 64) return (double)a / 63.0;
    return pow(10.0, -300.0 + (5.0 * (double)(next_byte(r) % 61)));
}

/* An angle in (0, 90) degrees: ordinary 1 to 89, or 1e-300 to 1 from either end. */
static double angle(recipe *r)
{
    const unsigned a = next_byte(r);
    if (a < 64) return 1.0 + (double)a * 88.0 / 63.0;
    const double tiny = pow(10.0, -300.0 + (5.0 * (double)(next_byte(r) % 61)));
    return (a & 1) ? 90.0 - tiny : tiny;
}

static void num(recipe *r, const char *key) { emit(r, "\"%s\": %.17g", key, number(r)); }

/* A size (radius, height, distance, shininess): a magnitude, positive. */
static void size_num(recipe *r, const char *key) { emit(r, "\"%s\": %.17g", key, fabs(number(r))); }

static void vec(recipe *r, const char *key)
{
    const double x = number(r), y = number(r), z = number(r);
    emit(r, "\"%s\": [%.17g, %.17g, %.17g]", key, x, y, z);
}

static void colour(recipe *r, const char *key)
{
    const double x = fraction(r), y = fraction(r), z = fraction(r);
    emit(r, "\"%s\": [%.17g, %.17g, %.17g]", key, x, y, z);
}

static void object(recipe *r)
{
    static const char *const types[] = {"sphere",    "triangle", "box",     "plane", "cylinder",
                                        "cone",      "ellipsoid", "polygon", "mesh"};
    const unsigned kind = next_byte(r) % 9;
    emit(r, "{\"type\": \"%s\", \"material\": \"m%u\", ", types[kind], next_byte(r) % 2);
    switch (kind) {
    case 0: vec(r, "center"); emit(r, ", "); size_num(r, "radius"); break;
    case 1:
    case 7: {
        /* A regular polygon (a triangle for kind 1) in the plane through C spanned by U
         * and W: planar as given, so that the reader's planarity check passes. */
        const int n = kind == 1 ? 3 : 3 + (int)(next_byte(r) % 4);
        const double C[3] = {number(r), number(r), number(r)};
        const double U[3] = {number(r), number(r), number(r)}, W[3] = {number(r), number(r), number(r)};
        emit(r, "\"vertices\": [");
        for (int k = 0; k < n; k++) {
            const double a = 6.283185307179586 * k / n, c = cos(a), s = sin(a);
            emit(r, "%s[%.17g, %.17g, %.17g]", k > 0 ? ", " : "", C[0] + (c * U[0]) + (s * W[0]),
                 C[1] + (c * U[1]) + (s * W[1]), C[2] + (c * U[2]) + (s * W[2]));
        }
        emit(r, "]");
        break;
    }
    case 2: {
        /* min, then max = min + a positive size per axis. */
        const double lo[3] = {number(r), number(r), number(r)};
        const double hi[3] = {lo[0] + fabs(number(r)), lo[1] + fabs(number(r)), lo[2] + fabs(number(r))};
        emit(r, "\"min\": [%.17g, %.17g, %.17g], \"max\": [%.17g, %.17g, %.17g]", lo[0], lo[1], lo[2], hi[0], hi[1],
             hi[2]);
        break;
    }
    case 3: vec(r, "normal"); emit(r, ", "); num(r, "d"); break;
    case 4:
    case 5:
        vec(r, "base"); emit(r, ", "); vec(r, "axis"); emit(r, ", "); size_num(r, "radius"); emit(r, ", ");
        size_num(r, "height");
        break;
    case 6: {
        vec(r, "center");
        const double a = fabs(number(r)), b = fabs(number(r)), c = fabs(number(r));
        emit(r, ", \"radii\": [%.17g, %.17g, %.17g]", a, b, c);
        break;
    }
    default: {
        const unsigned parts = next_byte(r);
        emit(r, "\"file\": \"ring.obj\", \"transform\": {");
        const char *sep = "";
        if (parts & 1) { emit(r, "%s", sep); vec(r, "translate"); sep = ", "; }
        if (parts & 2) { emit(r, "%s", sep); num(r, "scale"); sep = ", "; }
        else if (parts & 4) { emit(r, "%s", sep); vec(r, "scale"); sep = ", "; }
        if (parts & 8) { emit(r, "%s", sep); vec(r, "rotate"); sep = ", "; }
        emit(r, "}");
        break;
    }
    }
    emit(r, "}");
}

static char *scene_json(const uint8_t *data, size_t size)
{
    recipe r = {data, size, 0, NULL, 0, 1 << 16};
    r.json = malloc(r.cap);
    if (r.json == NULL) abort();
    emit(&r, "{\"camera\": {");
    vec(&r, "eye"); emit(&r, ", "); vec(&r, "towards"); emit(&r, ", "); vec(&r, "up");
    if (next_byte(&r) & 1) {
        emit(&r, ", \"half_angle\": %.17g, ", angle(&r));
        size_num(&r, "distance");
    }
    emit(&r, "}, \"image\": {\"width\": %d, \"height\": %d}, ", RS_FUZZ_W, RS_FUZZ_H);
    colour(&r, "background"); emit(&r, ", "); colour(&r, "ambient");
    emit(&r, ", \"lights\": [{\"type\": \"point\", ");
    vec(&r, "position"); emit(&r, ", "); colour(&r, "color");
    emit(&r, "}, {\"type\": \"directional\", ");
    vec(&r, "direction"); emit(&r, ", "); colour(&r, "color");
    emit(&r, "}], \"materials\": {");
    for (int m = 0; m < 2; m++) {
        emit(&r, "%s\"m%d\": {", m > 0 ? ", " : "", m);
        colour(&r, "diffuse"); emit(&r, ", "); colour(&r, "specular"); emit(&r, ", "); size_num(&r, "shininess");
        emit(&r, "}");
    }
    emit(&r, "}, \"objects\": [");
    const int n_objects = 1 + (int)(next_byte(&r) % 8);
    for (int k = 0; k < n_objects; k++) {
        if (k > 0) emit(&r, ", ");
        object(&r);
    }
    emit(&r, "]}");
    return r.json;
}

static bool finite3(rs_vec3 v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }

/* What a loaded scene promises: finite vertices, planes and camera. */
static void check_finite(const rs_scene *scene, const char *json)
{
    bool ok = finite3(scene->camera.eye) && finite3(scene->camera.towards) && finite3(scene->camera.right) &&
              finite3(scene->camera.up_);
    for (int k = 0; k < scene->n_vertices; k++) ok = ok && finite3(scene->vertices[k]);
    for (int t = 0; t < scene->n_tris; t++) ok = ok && finite3(scene->tris[t].N) && isfinite(scene->tris[t].d);
    if (!ok) {
        fprintf(stderr, "a scene with a value that is not finite loaded: %s\n", json);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[PATH_MAX + 64];
    rs_fuzz_path("s/scene.json", path, sizeof path);
    char *json = scene_json(data, size);
    if (getenv("RS_FUZZ_PRINT") != NULL) fprintf(stderr, "%s\n", json);   /* to read a finding's scene */
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, path, NULL, &err);
    if (scene == NULL) {
        if (getenv("RS_FUZZ_PRINT") != NULL) fprintf(stderr, "refused: %s: %s\n", err.path, err.msg);
        if (err.status != 2 || err.msg[0] == '\0') abort();   /* refused, with a reason */
        free(json);
        return 0;
    }
    check_finite(scene, json);
    rs_fuzz_check_accelerators(scene);
    /* A whole image and one pixel's trace, printed, through list and the grid. */
    const rs_accel_kind kinds[2] = {RS_ACCEL_LIST, RS_ACCEL_GRID};
    for (int a = 0; a < 2; a++) {
        rs_accel *accel = rs_accel_build(scene, kinds[a], &err);
        if (accel == NULL) continue;
        rs_render_options opt = {RS_FUZZ_W, RS_FUZZ_H, 1, 1, {RS_SPHERE_ALGEBRAIC, RS_TRIANGLE_EDGES}, false, NULL};
        rs_image img;
        rs_stats stats_all = {0};
        if (rs_render(scene, accel, &opt, &img, &stats_all, &err)) rs_image_free(&img);
        rs_trace *tr = rs_trace_create(5000);
        if (tr == NULL) abort();
        rs_sample first;
        rs_stats stats = {0};
        const rs_vec3 color = rs_render_pixel(scene, accel, &opt, RS_FUZZ_W / 2, RS_FUZZ_H / 2, &first, &stats, tr);
        rs_trace_describe_hit(tr, &first, color);
        char *text = rs_trace_print(tr);
        free(text);
        rs_trace_destroy(tr);
        rs_accel_destroy(accel);
    }
    rs_scene_destroy(scene);
    free(json);
    return 0;
}
