/* scene.c: loading and validating a scene file (JSON, read through cJSON).
 * Lesson: the scene every lecture example is cast into; a bad value is named by its path. */
#include "scene.h"
#include "camera.h"
#include "i18n.h"
#include "obj.h"
#include "range.h"
#include "suggest.h"

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <cJSON.h>

#define RS_SCENE_MAX_BYTES (64L * 1024 * 1024)   /* larger files are refused (status 2) */

/* The built-in material objects use when they name none: materials[0]. */
static const rs_material default_material = {
    "default", {0.8, 0.8, 0.8}, {0.0, 0.0, 0.0}, 32.0,
};

/* Everything a validation step needs: where to report, and the JSON path it is at.
 * The path grows as the loader descends ("objects" → "objects[3]" → "objects[3].radius")
 * and shrinks back on the way out, so every message names the value it is about. */
typedef struct loader {
    const char *file;     /* for messages */
    FILE *warnings;       /* unknown-key warnings, or NULL */
    rs_error *err;        /* the caller's error record */
    char path[256];       /* the current JSON path */
    size_t n;             /* its length */
    size_t cap_prims, cap_shapes, cap_tris, cap_vertices, cap_poly_vertices;   /* allocated room in the scene's arrays */
    long unknown_keys;    /* how many were found: the first RS_MAX_KEY_WARNINGS are shown */
} loader;

/* A scene with thousands of misspelt keys gets this many warnings, then a count. */
enum { RS_MAX_KEY_WARNINGS = 20 };

/* ---- paths and messages ------------------------------------------------------------ */

/* Bytes in the valid UTF-8 character starting at p (1 to 4), or 0 when none starts there. */
static int utf8_char_len(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    if (p[0] < 0x80) return 1;
    int n = (p[0] >= 0xC2 && p[0] <= 0xDF) ? 2 : (p[0] >= 0xE0 && p[0] <= 0xEF) ? 3
          : (p[0] >= 0xF0 && p[0] <= 0xF4) ? 4 : 0;
    for (int k = 1; k < n; k++)
        if ((p[k] & 0xC0) != 0x80) return 0;
    /* No overlong forms, surrogates or code points past U+10FFFF. */
    if ((p[0] == 0xE0 && p[1] < 0xA0) || (p[0] == 0xED && p[1] >= 0xA0) ||
        (p[0] == 0xF0 && p[1] < 0x90) || (p[0] == 0xF4 && p[1] >= 0x90))
        return 0;
    return n;
}

/* Copies at most max bytes of src into dst (which holds max + 1) fit to print in a
 * message: control characters, invalid UTF-8 and (when quote) '"' become '?'; a
 * character is never split. Stops at a line end when one_line. Returns where it stopped. */
static const char *printable(char *dst, size_t max, const char *src, bool quote, bool one_line)
{
    size_t n = 0;
    while (*src != '\0' && !(one_line && (*src == '\n' || *src == '\r'))) {
        int len = utf8_char_len(src);
        unsigned char c = (unsigned char)*src;
        bool bad = len == 0 || c < 0x20 || c == 0x7f || (quote && c == '"');
        size_t out = bad ? 1 : (size_t)len;
        if (n + out > max) break;
        if (bad) dst[n] = '?';
        else memcpy(dst + n, src, out);
        n += out;
        src += bad ? 1 : len;
    }
    dst[n] = '\0';
    return src;
}

/* Appends s to the path, made printable (a key may hold anything). */
static void path_append(loader *ld, const char *s)
{
    printable(ld->path + ld->n, sizeof ld->path - 1 - ld->n, s, false, false);
    ld->n += strlen(ld->path + ld->n);
}

/* Descends into key; returns the length to restore with path_pop. */
static size_t path_key(loader *ld, const char *key)
{
    size_t old = ld->n;
    if (ld->n > 0) path_append(ld, ".");
    path_append(ld, key);
    return old;
}

static size_t path_index(loader *ld, int i)
{
    size_t old = ld->n;
    char buf[24];
    snprintf(buf, sizeof buf, "[%d]", i);
    path_append(ld, buf);
    return old;
}

static void path_pop(loader *ld, size_t old)
{
    ld->n = old;
    ld->path[old] = '\0';
}

/* Fills the error (status 2) at the current path; returns false for `return fail(...)`. */
static bool fail(loader *ld, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static bool fail(loader *ld, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, _(fmt), ap);
    va_end(ap);
    rs_error_set(ld->err, RS_ERR_INPUT, ld->file, ld->path, "%s", msg);
    return false;
}

/* Same, at the field `key` below the current path. */
static bool fail_at(loader *ld, const char *key, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static bool fail_at(loader *ld, const char *key, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, _(fmt), ap);
    va_end(ap);
    size_t old = path_key(ld, key);
    rs_error_set(ld->err, RS_ERR_INPUT, ld->file, ld->path, "%s", msg);
    path_pop(ld, old);
    return false;
}

static bool fail_oom(loader *ld)
{
    rs_error_set(ld->err, RS_ERR_RUNTIME, ld->file, NULL, "out of memory");
    return false;
}

/* Makes room for `more` elements after `count` in *array (capacity *cap), doubling. */
static bool grow(loader *ld, void **array, size_t elem, size_t count, size_t more, size_t *cap)
{
    if (count + more <= *cap) return true;
    size_t want = *cap > 0 ? *cap : 16;
    while (want < count + more) want *= 2;
    void *bigger = realloc(*array, want * elem);
    if (bigger == NULL) return fail_oom(ld);
    *array = bigger;
    *cap = want;
    return true;
}

/* Appends primitive p, owned by object `object`, to the scene's list. */
static bool add_prim(loader *ld, rs_scene *scene, rs_prim p, int object)
{
    if (!grow(ld, (void **)&scene->prims, sizeof *scene->prims, (size_t)scene->n_prims, 1, &ld->cap_prims))
        return false;
    size_t cap = ld->cap_prims;
    void *owners = realloc(scene->prim_object, cap * sizeof *scene->prim_object);
    if (owners == NULL) return fail_oom(ld);
    scene->prim_object = owners;
    scene->prims[scene->n_prims] = p;
    scene->prim_object[scene->n_prims] = object;
    scene->n_prims++;
    return true;
}

/* Adds a triangle with corners T to the store; false (with the error) when degenerate. */
static bool add_triangle(loader *ld, rs_scene *scene, const rs_vec3 T[3], int object)
{
    rs_triangle tri = {{T[0], T[1], T[2]}, {0, 0, 0}, 0, 0};
    if (!rs_triangle_setup(&tri)) {
        rs_vec3 cross = rs_cross(rs_sub(T[1], T[0]), rs_sub(T[2], T[0]));
        if (!rs_vfinite(cross)) return fail(ld, "triangle too large: its normal overflows");
        return fail(ld, "degenerate triangle (its vertices are collinear)");
    }
    if (scene->n_tris >= (int)RS_PRIM_MAX_INDEX) return fail(ld, "too many triangles (at most %u)", RS_PRIM_MAX_INDEX);
    if (!grow(ld, (void **)&scene->vertices, sizeof *scene->vertices, (size_t)scene->n_vertices, 3, &ld->cap_vertices) ||
        !grow(ld, (void **)&scene->tris, sizeof *scene->tris, (size_t)scene->n_tris, 1, &ld->cap_tris))
        return false;
    if (scene->tri_normals != NULL) {
        /* A mesh with normals came before: this triangle has none. */
        int32_t(*tri_n)[3] = realloc(scene->tri_normals, ld->cap_tris * sizeof *tri_n);
        if (tri_n == NULL) return fail_oom(ld);
        scene->tri_normals = tri_n;
        tri_n[scene->n_tris][0] = tri_n[scene->n_tris][1] = tri_n[scene->n_tris][2] = -1;
    }
    rs_tri *t = &scene->tris[scene->n_tris];
    for (int k = 0; k < 3; k++) {
        scene->vertices[scene->n_vertices] = T[k];
        t->v[k] = scene->n_vertices++;
    }
    t->N = tri.N;
    t->d = tri.d;
    t->area = tri.area;
    return add_prim(ld, scene, rs_prim_make(RS_SHAPE_TRIANGLE, (uint32_t)scene->n_tris++), object);
}

/* Adds an analytic shape (not a triangle). */
static bool add_shape(loader *ld, rs_scene *scene, const rs_shape *shape, int object)
{
    if (scene->n_shapes >= (int)RS_PRIM_MAX_INDEX) return fail(ld, "too many objects");
    if (!grow(ld, (void **)&scene->shapes, sizeof *scene->shapes, (size_t)scene->n_shapes, 1, &ld->cap_shapes))
        return false;
    scene->shapes[scene->n_shapes] = *shape;
    return add_prim(ld, scene, rs_prim_make(shape->type, (uint32_t)scene->n_shapes++), object);
}

/* A number as short as it can be written and still read back exactly. */
static const char *fmt_num(char buf[32], double v)
{
    snprintf(buf, 32, "%.15g", v);
    if (strtod(buf, NULL) != v) snprintf(buf, 32, "%.17g", v);
    return buf;
}

/* A user's string, fit for quoting in a message: at most 40 bytes, no control characters. */
static const char *quoted(char buf[48], const char *s)
{
    if (*printable(buf, 40, s, true, false) != '\0') strcat(buf, "...");
    return buf;
}

static const char *type_name(const cJSON *v)
{
    if (cJSON_IsNumber(v)) return _("a number");
    if (cJSON_IsString(v)) return _("a string");
    if (cJSON_IsArray(v)) return _("an array");
    if (cJSON_IsObject(v)) return _("an object");
    if (cJSON_IsTrue(v)) return "true";
    if (cJSON_IsFalse(v)) return "false";
    if (cJSON_IsNull(v)) return "null";
    return _("an invalid value");
}

static bool is_note_key(const char *key)
{
    return strcmp(key, "comment") == 0 || key[0] == '_';
}

/* ---- object checks: duplicates and unknown keys ------------------------------------ */

typedef struct key_ref {
    const char *key;
    int index;            /* position in the object, to report the first repeat in file order */
} key_ref;

static int key_ref_cmp(const void *pa, const void *pb)
{
    const key_ref *a = pa, *b = pb;
    int c = strcmp(a->key, b->key);
    return c != 0 ? c : (a->index > b->index) - (a->index < b->index);
}

/* Rejects an object with a key given twice (cJSON keeps both; which one would win?).
 * Sorting keeps this O(n log n) for objects with many keys. */
static bool check_duplicates(loader *ld, const cJSON *obj)
{
    int n = cJSON_GetArraySize(obj);
    if (n < 2) return true;
    key_ref *refs = malloc((size_t)n * sizeof *refs);
    if (refs == NULL) return fail_oom(ld);
    int k = 0;
    const cJSON *item;
    cJSON_ArrayForEach(item, obj) {
        refs[k].key = item->string != NULL ? item->string : "";
        refs[k].index = k;
        k++;
    }
    qsort(refs, (size_t)n, sizeof *refs, key_ref_cmp);
    int first = -1;
    const char *dup = NULL;
    for (k = 1; k < n; k++) {
        if (strcmp(refs[k].key, refs[k - 1].key) == 0 && (first < 0 || refs[k].index < first)) {
            first = refs[k].index;
            dup = refs[k].key;
        }
    }
    bool ok = true;
    if (dup != NULL) ok = fail_at(ld, dup, "duplicate key");
    free(refs);
    return ok;
}

/* Warns about keys not in known (nor notes: "comment", "_..."); loading goes on. */
static void warn_unknown_keys(loader *ld, const cJSON *obj, const char *const *known, int n_known)
{
    const cJSON *item;
    cJSON_ArrayForEach(item, obj) {
        const char *key = item->string != NULL ? item->string : "";
        if (is_note_key(key)) continue;
        bool found = false;
        for (int k = 0; k < n_known && !found; k++) found = strcmp(key, known[k]) == 0;
        if (found || ld->warnings == NULL) continue;
        if (++ld->unknown_keys > RS_MAX_KEY_WARNINGS) continue;
        const char *hint = rs_suggest_nearest(key, known, n_known);
        size_t old = path_key(ld, key);
        if (ld->file[0] != '\0') fprintf(ld->warnings, "raystep: %s: ", ld->file);
        else fprintf(ld->warnings, "raystep: ");
        fprintf(ld->warnings, _("%s: warning: unknown key"), ld->path);
        if (hint != NULL) fprintf(ld->warnings, _(" (did you mean \"%s\"?)"), hint);
        fprintf(ld->warnings, "\n");
        path_pop(ld, old);
    }
}

/* Duplicates, then unknown keys: the checks every object of the scene gets first. */
static bool check_object(loader *ld, const cJSON *obj, const char *const *known, int n_known)
{
    if (!check_duplicates(ld, obj)) return false;
    warn_unknown_keys(ld, obj, known, n_known);
    return true;
}

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* ---- values ------------------------------------------------------------------------ */

static const cJSON *member(const cJSON *obj, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(obj, key);
}

/* A finite number at the current path, of magnitude at most limit. */
static bool get_number_within(loader *ld, const cJSON *v, double limit, double *out)
{
    if (!cJSON_IsNumber(v)) return fail(ld, "expected a number, got %s", type_name(v));
    if (!isfinite(v->valuedouble)) return fail(ld, "must be finite");
    if (fabs(v->valuedouble) > limit) {
        char num[32];
        return fail(ld, "%s is beyond raystep's working range (|x| <= 1e30)", fmt_num(num, v->valuedouble));
    }
    *out = v->valuedouble;
    return true;
}

/* A number within the working range (range.h): every number of a scene but the
 * components of a direction, which is only ever used divided by its length. */
static bool get_number(loader *ld, const cJSON *v, double *out) { return get_number_within(ld, v, RS_MAX_COORD, out); }

/* An array of 3 finite numbers at the current path, each of magnitude at most limit. */
static bool get_vec3_within(loader *ld, const cJSON *v, double limit, rs_vec3 *out)
{
    if (!cJSON_IsArray(v)) return fail(ld, "expected an array of 3 numbers, got %s", type_name(v));
    int n = cJSON_GetArraySize(v);
    if (n != 3) return fail(ld, "expected an array of 3 numbers, got %d element%s", n, n == 1 ? "" : "s");
    double c[3] = {0.0, 0.0, 0.0};
    int k = 0;
    const cJSON *e;
    cJSON_ArrayForEach(e, v) {
        size_t old = path_index(ld, k);
        if (!get_number_within(ld, e, limit, &c[k])) return false;
        path_pop(ld, old);
        k++;
    }
    *out = rs_v3(c[0], c[1], c[2]);
    return true;
}

static bool get_vec3(loader *ld, const cJSON *v, rs_vec3 *out) { return get_vec3_within(ld, v, RS_MAX_COORD, out); }

/* obj[key] as a number: def when absent and not required. */
static bool number_field(loader *ld, const cJSON *obj, const char *key, bool required, double def,
                         double *out)
{
    const cJSON *v = member(obj, key);
    if (v == NULL) {
        if (required) return fail_at(ld, key, "missing required field");
        *out = def;
        return true;
    }
    size_t old = path_key(ld, key);
    bool ok = get_number(ld, v, out);
    path_pop(ld, old);
    return ok;
}

static bool vec3_field(loader *ld, const cJSON *obj, const char *key, bool required, rs_vec3 def,
                       rs_vec3 *out)
{
    const cJSON *v = member(obj, key);
    if (v == NULL) {
        if (required) return fail_at(ld, key, "missing required field");
        *out = def;
        return true;
    }
    size_t old = path_key(ld, key);
    bool ok = get_vec3(ld, v, out);
    path_pop(ld, old);
    return ok;
}

/* A colour: 3 numbers each in [0, max] (max is INFINITY for light, which may exceed 1). */
static bool color_field(loader *ld, const cJSON *obj, const char *key, rs_vec3 def, double max,
                        rs_vec3 *out)
{
    if (!vec3_field(ld, obj, key, false, def, out)) return false;
    for (int k = 0; k < 3; k++) {
        double c = rs_vget(*out, k);
        if (c >= 0.0 && c <= max) continue;
        char num[32];
        size_t old = path_key(ld, key);
        path_index(ld, k);
        if (max == 1.0) fail(ld, "must be in [0, 1], got %s", fmt_num(num, c));
        else fail(ld, "must be at least 0, got %s", fmt_num(num, c));
        path_pop(ld, old);
        return false;
    }
    return true;
}

/* obj[key] as a string, or NULL when absent (and not required). */
static bool string_field(loader *ld, const cJSON *obj, const char *key, bool required, const char **out)
{
    const cJSON *v = member(obj, key);
    *out = NULL;
    if (v == NULL) return required ? fail_at(ld, key, "missing required field") : true;
    if (!cJSON_IsString(v) || v->valuestring == NULL)
        return fail_at(ld, key, "expected a string, got %s", type_name(v));
    *out = v->valuestring;
    return true;
}

/* Scales v to unit length without overflow or underflow; false for the zero vector. */
static bool unit_vector(rs_vec3 v, rs_vec3 *out, double *len)
{
    double m = fmax(fabs(v.x), fmax(fabs(v.y), fabs(v.z)));
    if (!(m > 0.0)) return false;
    rs_vec3 w = rs_scale(v, 1.0 / m);
    double lw = rs_length(w);
    *out = rs_scale(w, 1.0 / lw);
    if (len != NULL) *len = m * lw;
    return true;
}

/* obj[key] as a non-zero direction, returned unit (and its length when len is not NULL). */
static bool direction_field(loader *ld, const cJSON *obj, const char *key, rs_vec3 *out, double *len)
{
    rs_vec3 v;
    const cJSON *item = member(obj, key);
    if (item == NULL) return fail_at(ld, key, "missing required field");
    size_t old = path_key(ld, key);
    if (!get_vec3_within(ld, item, INFINITY, &v)) return false;
    path_pop(ld, old);
    if (!unit_vector(v, out, len)) return fail_at(ld, key, "must not be the zero vector");
    return true;
}

/* An object at the current path, else an error naming what was found. */
static bool expect_object(loader *ld, const cJSON *v)
{
    return cJSON_IsObject(v) ? true : fail(ld, "expected an object, got %s", type_name(v));
}

/* ---- the sections of the scene ----------------------------------------------------- */

static bool load_camera(loader *ld, const cJSON *root, rs_camera *cam)
{
    static const char *const keys[] = {"eye", "towards", "up", "half_angle", "distance"};
    const cJSON *c = member(root, "camera");
    if (c == NULL) return fail_at(ld, "camera", "missing required field");
    size_t old = path_key(ld, "camera");
    char num[32];
    if (!expect_object(ld, c) || !check_object(ld, c, keys, COUNT(keys))) return false;
    if (!vec3_field(ld, c, "eye", true, rs_v3(0, 0, 0), &cam->eye)) return false;
    if (!direction_field(ld, c, "towards", &cam->towards, NULL)) return false;
    if (!direction_field(ld, c, "up", &cam->up, NULL)) return false;
    if (!number_field(ld, c, "half_angle", false, 30.0, &cam->half_angle)) return false;
    if (!(cam->half_angle > 0.0 && cam->half_angle < 90.0))
        return fail_at(ld, "half_angle", "must be between 0 and 90 degrees (both excluded), got %s",
                       fmt_num(num, cam->half_angle));
    if (!number_field(ld, c, "distance", false, 1.0, &cam->distance)) return false;
    if (!(cam->distance > 0.0))
        return fail_at(ld, "distance", "must be positive, got %s", fmt_num(num, cam->distance));
    /* A size like any other: below it the camera's rays have |V| ≈ d (fuzz finding 6). */
    if (cam->distance < RS_MIN_SIZE)
        return fail_at(ld, "distance", "%s is below raystep's working range (at least 1e-30)",
                       fmt_num(num, cam->distance));
    /* right = normalize(towards × up), up' = right × towards; needs up not along towards. */
    if (!rs_camera_setup(cam)) return fail_at(ld, "up", "must not be parallel to camera.towards");
    path_pop(ld, old);
    return true;
}

static bool image_side(loader *ld, const cJSON *img, const char *key, int *out)
{
    double v = 0.0;
    char num[32];
    if (!number_field(ld, img, key, true, 0.0, &v)) return false;
    if (v != floor(v)) return fail_at(ld, key, "must be an integer, got %s", fmt_num(num, v));
    if (v < 1.0) return fail_at(ld, key, "must be at least 1, got %s", fmt_num(num, v));
    if (v > RS_MAX_IMAGE_SIDE)
        return fail_at(ld, key, "must be at most %d, got %s", RS_MAX_IMAGE_SIDE, fmt_num(num, v));
    *out = (int)v;
    return true;
}

static bool load_image(loader *ld, const cJSON *root, rs_scene *scene)
{
    static const char *const keys[] = {"width", "height"};
    const cJSON *img = member(root, "image");
    scene->width = 320;
    scene->height = 240;
    if (img == NULL) return true;
    size_t old = path_key(ld, "image");
    if (!expect_object(ld, img) || !check_object(ld, img, keys, COUNT(keys))) return false;
    if (!image_side(ld, img, "width", &scene->width)) return false;
    if (!image_side(ld, img, "height", &scene->height)) return false;
    long pixels = (long)scene->width * scene->height;
    if (pixels > RS_MAX_IMAGE_PIXELS)
        return fail(ld, "%dx%d is %ld pixels, more than the limit of %ld", scene->width,
                    scene->height, pixels, (long)RS_MAX_IMAGE_PIXELS);
    path_pop(ld, old);
    return true;
}

static bool load_light(loader *ld, const cJSON *l, rs_light *light)
{
    static const char *const point_keys[] = {"type", "position", "color"};
    static const char *const dir_keys[] = {"type", "direction", "color"};
    const char *type;
    char q[48];
    if (!expect_object(ld, l) || !check_duplicates(ld, l)) return false;
    if (!string_field(ld, l, "type", true, &type)) return false;
    if (strcmp(type, "point") == 0) {
        warn_unknown_keys(ld, l, point_keys, COUNT(point_keys));
        light->type = RS_LIGHT_POINT;
        if (!vec3_field(ld, l, "position", true, rs_v3(0, 0, 0), &light->position)) return false;
    } else if (strcmp(type, "directional") == 0) {
        warn_unknown_keys(ld, l, dir_keys, COUNT(dir_keys));
        light->type = RS_LIGHT_DIRECTIONAL;
        if (!direction_field(ld, l, "direction", &light->direction, NULL)) return false;
    } else {
        return fail_at(ld, "type", "unknown light type \"%s\" (expected point or directional)",
                       quoted(q, type));
    }
    return color_field(ld, l, "color", rs_v3(1, 1, 1), INFINITY, &light->color);
}

static bool load_lights(loader *ld, const cJSON *root, rs_scene *scene)
{
    const cJSON *ls = member(root, "lights");
    if (ls == NULL) return true;
    size_t old = path_key(ld, "lights");
    if (!cJSON_IsArray(ls)) return fail(ld, "expected an array, got %s", type_name(ls));
    int n = cJSON_GetArraySize(ls);
    scene->lights = calloc((size_t)(n > 0 ? n : 1), sizeof *scene->lights);
    if (scene->lights == NULL) return fail_oom(ld);
    const cJSON *l;
    cJSON_ArrayForEach(l, ls) {
        size_t at = path_index(ld, scene->n_lights);
        if (!load_light(ld, l, &scene->lights[scene->n_lights])) return false;
        scene->n_lights++;
        path_pop(ld, at);
    }
    path_pop(ld, old);
    return true;
}

static bool load_material(loader *ld, const cJSON *m, rs_material *mat)
{
    static const char *const keys[] = {"diffuse", "specular", "shininess"};
    char num[32];
    if (!expect_object(ld, m) || !check_object(ld, m, keys, COUNT(keys))) return false;
    if (!color_field(ld, m, "diffuse", default_material.diffuse, 1.0, &mat->diffuse)) return false;
    if (!color_field(ld, m, "specular", default_material.specular, 1.0, &mat->specular)) return false;
    if (!number_field(ld, m, "shininess", false, default_material.shininess, &mat->shininess))
        return false;
    if (!(mat->shininess >= 0.0))
        return fail_at(ld, "shininess", "must be at least 0, got %s", fmt_num(num, mat->shininess));
    return true;
}

/* materials[0] is the built-in "default" (or the scene's own "default"); the rest follow
 * in file order. Keys "comment" and "_..." in the map are notes, not materials. */
static bool load_materials(loader *ld, const cJSON *root, rs_scene *scene)
{
    const cJSON *ms = member(root, "materials");
    int n = 0;
    const cJSON *m;
    if (ms != NULL) {
        if (!cJSON_IsObject(ms)) return fail_at(ld, "materials", "expected an object, got %s", type_name(ms));
        size_t old = path_key(ld, "materials");
        if (!check_duplicates(ld, ms)) return false;
        path_pop(ld, old);
        n = cJSON_GetArraySize(ms);
    }
    scene->materials = calloc((size_t)n + 1, sizeof *scene->materials);
    if (scene->materials == NULL) return fail_oom(ld);
    scene->materials[0] = default_material;
    scene->n_materials = 1;
    if (ms == NULL) return true;
    size_t old = path_key(ld, "materials");
    cJSON_ArrayForEach(m, ms) {
        const char *name = m->string != NULL ? m->string : "";
        char q[48];
        if (is_note_key(name)) continue;
        if (strlen(name) > RS_NAME_MAX - 1)
            return fail(ld, "name \"%s\" is longer than %d characters", quoted(q, name), RS_NAME_MAX - 1);
        bool is_default = strcmp(name, "default") == 0;
        rs_material *mat = &scene->materials[is_default ? 0 : scene->n_materials];
        size_t at = path_key(ld, name);
        if (!load_material(ld, m, mat)) return false;
        snprintf(mat->name, sizeof mat->name, "%s", name);
        if (!is_default) scene->n_materials++;
        path_pop(ld, at);
    }
    path_pop(ld, old);
    return true;
}

/* Material names sorted, to resolve every object's "material" in O(log n). */
typedef struct name_index {
    const char *name;
    int material;
} name_index;

static int name_index_cmp(const void *pa, const void *pb)
{
    return strcmp(((const name_index *)pa)->name, ((const name_index *)pb)->name);
}

typedef struct object_kind {
    const char *type;
    int shape;            /* an rs_shape_type, or -1: in the contract, not supported yet */
} object_kind;

static const object_kind object_kinds[] = {
    {"sphere", RS_SHAPE_SPHERE}, {"plane", RS_SHAPE_PLANE}, {"triangle", RS_SHAPE_TRIANGLE},
    {"box", RS_SHAPE_BOX}, {"cylinder", RS_SHAPE_CYLINDER}, {"cone", RS_SHAPE_CONE},
    {"ellipsoid", RS_SHAPE_ELLIPSOID}, {"polygon", RS_SHAPE_POLYGON}, {"mesh", -1},
};

/* Refuses a size (a radius, a height, a scale) that is not positive, or positive but
 * below the working range (range.h), at the current path. */
static bool check_size(loader *ld, double v)
{
    char num[32];
    if (!(v > 0.0)) return fail(ld, "must be positive, got %s", fmt_num(num, v));
    if (v < RS_MIN_SIZE) return fail(ld, "%s is below raystep's working range (at least 1e-30)", fmt_num(num, v));
    return true;
}

/* obj[key] as a size: a number of at least RS_MIN_SIZE. */
static bool positive_field(loader *ld, const cJSON *obj, const char *key, double *out)
{
    if (!number_field(ld, obj, key, true, 0.0, out)) return false;
    size_t old = path_key(ld, key);
    if (!check_size(ld, *out)) return false;
    path_pop(ld, old);
    return true;
}

/* A polygon's vertices go to scene->poly_vertices, checked by rs_polygon_setup: at
 * least 3, no vertex repeating the previous one, not all on one line, planar within
 * 1e-9 × its size, and no two edges meeting except neighbours at their vertex. */
static bool load_polygon(loader *ld, const cJSON *o, rs_scene *scene, rs_shape *s, int object)
{
    const cJSON *vs = member(o, "vertices");
    if (vs == NULL) return fail_at(ld, "vertices", "missing required field");
    size_t old = path_key(ld, "vertices");
    if (!cJSON_IsArray(vs)) return fail(ld, "expected an array of at least 3 vertices, got %s", type_name(vs));
    const int n = cJSON_GetArraySize(vs);
    if (n < 3) return fail(ld, "expected an array of at least 3 vertices, got %d element%s", n, n == 1 ? "" : "s");
    if (n > RS_POLYGON_MAX_VERTICES)
        return fail(ld, "a polygon has at most %d vertices, got %d", RS_POLYGON_MAX_VERTICES, n);
    if (scene->n_poly_vertices > (1 << 30) - n) return fail(ld, "too many polygon vertices");
    if (!grow(ld, (void **)&scene->poly_vertices, sizeof *scene->poly_vertices, (size_t)scene->n_poly_vertices,
              (size_t)n, &ld->cap_poly_vertices))
        return false;
    const int first = scene->n_poly_vertices;
    rs_vec3 *T = scene->poly_vertices + first;
    int k = 0;
    const cJSON *v;
    cJSON_ArrayForEach(v, vs) {
        size_t at = path_index(ld, k);
        if (!get_vec3(ld, v, &T[k])) return false;
        path_pop(ld, at);
        k++;
    }
    rs_polygon *p = &s->u.polygon;
    const rs_polygon_check ck = rs_polygon_setup(p, T, n);
    switch (ck.problem) {
    case RS_POLYGON_OK: break;
    case RS_POLYGON_TOO_FEW:
    case RS_POLYGON_TOO_MANY: return fail(ld, "expected 3 to %d vertices, got %d", RS_POLYGON_MAX_VERTICES, n);
    case RS_POLYGON_TOO_LARGE: return fail(ld, "polygon too large: its area or normal overflows");
    case RS_POLYGON_REPEATED:
        path_index(ld, ck.i);
        return fail(ld, "repeats vertices[%d] (a zero-length edge)", ck.j);
    case RS_POLYGON_DEGENERATE: return fail(ld, "degenerate polygon (its vertices are collinear: zero area)");
    case RS_POLYGON_NOT_PLANAR:
        path_index(ld, ck.i);
        return fail(ld, "not planar: this vertex is %.3g off the polygon's plane (at most %.3g, 1e-9 × its size)",
                    ck.distance, ck.tolerance);
    case RS_POLYGON_SELF_INTERSECTING:
        return fail(ld, "self-intersecting polygon: edge vertices[%d]-vertices[%d] meets edge vertices[%d]-vertices[%d]",
                    ck.i, (ck.i + 1) % n, ck.j, (ck.j + 1) % n);
    }
    p->first = first;
    scene->n_poly_vertices += n;
    path_pop(ld, old);
    return add_shape(ld, scene, s, object);
}

static bool load_shape(loader *ld, const cJSON *o, rs_shape_type type, rs_scene *scene, int object)
{
    char num[32];
    rs_shape shape = {.type = type};
    rs_shape *s = &shape;
    switch (type) {
    case RS_SHAPE_SPHERE: {
        rs_sphere *sp = &s->u.sphere;
        if (!vec3_field(ld, o, "center", true, rs_v3(0, 0, 0), &sp->O)) return false;
        if (!positive_field(ld, o, "radius", &sp->r)) return false;
        return add_shape(ld, scene, s, object);
    }
    case RS_SHAPE_PLANE: {
        /* P·N + d = 0 with N unit: divide N and d by |N|, the same plane. */
        rs_plane *pl = &s->u.plane;
        double len = 1.0, d = 0.0;
        if (!direction_field(ld, o, "normal", &pl->N, &len)) return false;
        /* d is bounded once divided by |normal| (below), like the normal itself. */
        const cJSON *dv = member(o, "d");
        if (dv == NULL) return fail_at(ld, "d", "missing required field");
        size_t at = path_key(ld, "d");
        if (!get_number_within(ld, dv, INFINITY, &d)) return false;
        path_pop(ld, at);
        pl->d = d / len;
        if (!(fabs(pl->d) <= RS_MAX_COORD))
            return fail_at(ld, "d", "d / |normal| = %s is beyond raystep's working range (|x| <= 1e30)",
                           fmt_num(num, pl->d));
        return add_shape(ld, scene, s, object);
    }
    case RS_SHAPE_TRIANGLE: {
        rs_vec3 T[3];
        const cJSON *vs = member(o, "vertices");
        if (vs == NULL) return fail_at(ld, "vertices", "missing required field");
        size_t old = path_key(ld, "vertices");
        if (!cJSON_IsArray(vs)) return fail(ld, "expected an array of 3 vertices, got %s", type_name(vs));
        int n = cJSON_GetArraySize(vs);
        if (n != 3) return fail(ld, "expected an array of 3 vertices, got %d element%s", n, n == 1 ? "" : "s");
        int k = 0;
        const cJSON *v;
        cJSON_ArrayForEach(v, vs) {
            size_t at = path_index(ld, k);
            if (!get_vec3(ld, v, &T[k])) return false;
            path_pop(ld, at);
            k++;
        }
        if (!add_triangle(ld, scene, T, object)) return false;
        path_pop(ld, old);
        return true;
    }
    case RS_SHAPE_BOX: {
        rs_box *b = &s->u.box;
        if (!vec3_field(ld, o, "min", true, rs_v3(0, 0, 0), &b->min)) return false;
        if (!vec3_field(ld, o, "max", true, rs_v3(0, 0, 0), &b->max)) return false;
        for (int k = 0; k < 3; k++) {
            const double lo = rs_vget(b->min, k), hi = rs_vget(b->max, k);
            if (hi > lo) continue;
            char num2[32];
            size_t old = path_key(ld, "max");
            path_index(ld, k);
            fail(ld, "must be greater than min[%d] = %s, got %s", k, fmt_num(num, lo), fmt_num(num2, hi));
            path_pop(ld, old);
            return false;
        }
        return add_shape(ld, scene, s, object);
    }
    case RS_SHAPE_CYLINDER:
    case RS_SHAPE_CONE: {
        rs_quadric *q = type == RS_SHAPE_CYLINDER ? &s->u.cylinder : &s->u.cone;
        if (!vec3_field(ld, o, "base", true, rs_v3(0, 0, 0), &q->B)) return false;
        if (!direction_field(ld, o, "axis", &q->A, NULL)) return false;
        if (!positive_field(ld, o, "radius", &q->r)) return false;
        if (!positive_field(ld, o, "height", &q->h)) return false;
        rs_quadric_setup(q);
        return add_shape(ld, scene, s, object);
    }
    case RS_SHAPE_ELLIPSOID: {
        rs_ellipsoid *e = &s->u.ellipsoid;
        if (!vec3_field(ld, o, "center", true, rs_v3(0, 0, 0), &e->C)) return false;
        if (!vec3_field(ld, o, "radii", true, rs_v3(0, 0, 0), &e->R)) return false;
        for (int k = 0; k < 3; k++) {
            size_t old = path_key(ld, "radii");
            path_index(ld, k);
            if (!check_size(ld, rs_vget(e->R, k))) return false;
            path_pop(ld, old);
        }
        return add_shape(ld, scene, s, object);
    }
    case RS_SHAPE_POLYGON: return load_polygon(ld, o, scene, s, object);
    case RS_SHAPE_COUNT: break;
    }
    return fail(ld, "unknown shape");
}

/* ---- meshes ------------------------------------------------------------------------ */

/* A mesh's placement: p' = R (s ∘ p) + translate, with R the rotations about x, then
 * y, then z (degrees); normals go through R (n ∘ 1/s), the inverse transpose. */
typedef struct mesh_transform {
    rs_vec3 scale;
    double R[3][3];
    rs_vec3 translate;
} mesh_transform;

static rs_vec3 mat_apply(const double R[3][3], rs_vec3 v)
{
    return rs_v3((R[0][0] * v.x) + (R[0][1] * v.y) + (R[0][2] * v.z), (R[1][0] * v.x) + (R[1][1] * v.y) + (R[1][2] * v.z),
                 (R[2][0] * v.x) + (R[2][1] * v.y) + (R[2][2] * v.z));
}

static void mat_mul(double out[3][3], const double A[3][3], const double B[3][3])
{
    double r[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) r[i][j] = (A[i][0] * B[0][j]) + (A[i][1] * B[1][j]) + (A[i][2] * B[2][j]);
    memcpy(out, r, sizeof r);
}

static bool load_transform(loader *ld, const cJSON *o, mesh_transform *tf)
{
    static const char *const keys[] = {"translate", "scale", "rotate"};
    static const double identity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tf->scale = rs_v3(1, 1, 1);
    tf->translate = rs_v3(0, 0, 0);
    memcpy(tf->R, identity, sizeof identity);
    const cJSON *t = member(o, "transform");
    if (t == NULL) return true;
    size_t old = path_key(ld, "transform");
    if (!expect_object(ld, t) || !check_duplicates(ld, t)) return false;
    warn_unknown_keys(ld, t, keys, 3);
    if (!vec3_field(ld, t, "translate", false, rs_v3(0, 0, 0), &tf->translate)) return false;
    const cJSON *s = member(t, "scale");
    if (s != NULL) {
        size_t at = path_key(ld, "scale");
        if (cJSON_IsNumber(s)) {
            double k;
            if (!get_number(ld, s, &k)) return false;
            tf->scale = rs_v3(k, k, k);
        } else if (cJSON_IsArray(s)) {
            if (!get_vec3(ld, s, &tf->scale)) return false;
        } else {
            return fail(ld, "expected a number or an array of 3 numbers, got %s", type_name(s));
        }
        if (tf->scale.x == 0.0 || tf->scale.y == 0.0 || tf->scale.z == 0.0)
            return fail(ld, "must not be zero (the mesh would collapse flat)");
        const double smallest = fmin(fabs(tf->scale.x), fmin(fabs(tf->scale.y), fabs(tf->scale.z)));
        if (smallest < RS_MIN_SIZE) {
            char num[32];
            return fail(ld, "%s is below raystep's working range (|scale| at least 1e-30)", fmt_num(num, smallest));
        }
        path_pop(ld, at);
    }
    rs_vec3 deg;
    if (!vec3_field(ld, t, "rotate", false, rs_v3(0, 0, 0), &deg)) return false;
    const double k = 3.14159265358979323846 / 180.0;
    const double cx = cos(deg.x * k), sx = sin(deg.x * k), cy = cos(deg.y * k), sy = sin(deg.y * k);
    const double cz = cos(deg.z * k), sz = sin(deg.z * k);
    const double Rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
    const double Ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
    const double Rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
    double Ryx[3][3];
    mat_mul(Ryx, Ry, Rx);
    mat_mul(tf->R, Rz, Ryx);
    path_pop(ld, old);
    return true;
}

/* The mesh file's path: relative to the scene file's folder unless absolute. */
static void resolve_path(const char *scene_file, const char *file, char *out, size_t size)
{
    const char *slash = strrchr(scene_file, '/');
    if (file[0] == '/' || slash == NULL) snprintf(out, size, "%s", file);
    else snprintf(out, size, "%.*s/%s", (int)(slash - scene_file), scene_file, file);
}

static bool load_mesh(loader *ld, const cJSON *o, rs_scene *scene, int object)
{
    const char *file;
    if (!string_field(ld, o, "file", true, &file)) return false;
    mesh_transform tf;
    if (!load_transform(ld, o, &tf)) return false;
    char path[4096];
    resolve_path(ld->file, file, path, sizeof path);
    rs_obj_mesh mesh;
    if (!rs_obj_load(path, &mesh, ld->err)) {
        rs_obj_free(&mesh);
        /* A mesh that cannot be read makes the scene invalid (status 2): name the scene
         * file and the field, and the mesh path as it was resolved. */
        if (ld->err != NULL && ld->err->status == RS_ERR_RUNTIME) {
            char why[256];
            const char *msg = ld->err->msg;
            snprintf(why, sizeof why, "%s", strncmp(msg, "cannot read: ", 13) == 0 ? msg + 13 : msg);
            char q[48];
            if (strcmp(path, file) == 0) return fail_at(ld, "file", "cannot read mesh \"%s\": %s", quoted(q, file), why);
            return fail_at(ld, "file", "cannot read mesh \"%s\" (looked for %s): %s", quoted(q, file), path, why);
        }
        return false;
    }
    bool ok = true;
    const size_t nv = (size_t)mesh.n_vertices, nf = (size_t)mesh.n_faces;
    if ((size_t)scene->n_tris + nf > RS_PRIM_MAX_INDEX || (size_t)scene->n_vertices + nv > INT32_MAX) {
        ok = fail_at(ld, "file", "%s: too many triangles (at most %u in a scene)", path, RS_PRIM_MAX_INDEX);
    }
    ok = ok && grow(ld, (void **)&scene->vertices, sizeof *scene->vertices, (size_t)scene->n_vertices, nv, &ld->cap_vertices) &&
         grow(ld, (void **)&scene->tris, sizeof *scene->tris, (size_t)scene->n_tris, nf, &ld->cap_tris);
    /* Vertex normals: the scene's per-triangle normal indices exist once any mesh has normals. */
    const int32_t base_n = scene->n_normals;
    if (ok && mesh.face_normals != NULL) {
        rs_vec3 *normals = realloc(scene->normals, ((size_t)scene->n_normals + (size_t)mesh.n_normals) * sizeof *normals);
        int32_t(*tri_n)[3] = realloc(scene->tri_normals, ld->cap_tris * sizeof *tri_n);
        if (normals != NULL) scene->normals = normals;
        if (tri_n != NULL) {
            if (scene->tri_normals == NULL)
                for (int k = 0; k < scene->n_tris; k++) tri_n[k][0] = tri_n[k][1] = tri_n[k][2] = -1;
            scene->tri_normals = tri_n;
        }
        ok = normals != NULL && tri_n != NULL;
        if (!ok) fail_oom(ld);
        for (int k = 0; ok && k < mesh.n_normals; k++) {
            const rs_vec3 n = mesh.normals[k];
            scene->normals[scene->n_normals++] =
                mat_apply(tf.R, rs_v3(n.x / tf.scale.x, n.y / tf.scale.y, n.z / tf.scale.z));
        }
    } else if (ok && scene->tri_normals != NULL) {
        int32_t(*tri_n)[3] = realloc(scene->tri_normals, ld->cap_tris * sizeof *tri_n);
        if (tri_n == NULL) ok = fail_oom(ld);
        else scene->tri_normals = tri_n;
    }
    const int32_t base_v = scene->n_vertices;
    for (size_t k = 0; ok && k < nv; k++) {
        const rs_vec3 p = rs_add(mat_apply(tf.R, rs_mul(mesh.vertices[k], tf.scale)), tf.translate);
        if (!(fmax(fabs(p.x), fmax(fabs(p.y), fabs(p.z))) <= RS_MAX_COORD)) {
            char x[32], y[32], z[32];
            size_t at = path_key(ld, member(o, "transform") != NULL ? "transform" : "file");
            ok = fail(ld, "%s: vertex %zu lands at (%s, %s, %s), beyond raystep's working range (|x| <= 1e30)", path,
                      k + 1, fmt_num(x, p.x), fmt_num(y, p.y), fmt_num(z, p.z));
            path_pop(ld, at);
            break;
        }
        scene->vertices[scene->n_vertices++] = p;
    }
    int degenerate = 0, first_degenerate = 0;
    for (size_t f = 0; ok && f < nf; f++) {
        rs_triangle tri;
        rs_tri *t = &scene->tris[scene->n_tris];
        for (int c = 0; c < 3; c++) {
            t->v[c] = base_v + mesh.faces[f][c];
            tri.T[c] = scene->vertices[t->v[c]];
        }
        /* A degenerate face is kept (so faces keep their numbers) with a zero normal:
         * every ray is "parallel" to it and misses. */
        if (!rs_triangle_setup(&tri)) {
            if (degenerate++ == 0) first_degenerate = mesh.face_lines[f];
            tri.N = rs_v3(0, 0, 0);
            tri.d = 0.0;
            tri.area = 0.0;
        }
        t->N = tri.N;
        t->d = tri.d;
        t->area = tri.area;
        if (scene->tri_normals != NULL)
            for (int c = 0; c < 3; c++) {
                const int32_t n = mesh.face_normals != NULL ? mesh.face_normals[f][c] : -1;
                scene->tri_normals[scene->n_tris][c] = n >= 0 ? base_n + n : -1;
            }
        ok = add_prim(ld, scene, rs_prim_make(RS_SHAPE_TRIANGLE, (uint32_t)scene->n_tris++), object);
    }
    if (ok && degenerate > 0 && ld->warnings != NULL) {
        size_t at = path_key(ld, "file");
        fprintf(ld->warnings, "raystep: %s: %s: ", ld->file, ld->path);
        fprintf(ld->warnings,
                ngettext("warning: %s has %d degenerate triangle (the first on line %d): kept, but no ray can hit it\n",
                         "warning: %s has %d degenerate triangles (the first on line %d): kept, but no ray can hit them\n",
                         (unsigned long)degenerate),
                path, degenerate, first_degenerate);
        path_pop(ld, at);
    }
    rs_obj_free(&mesh);
    return ok;
}

static bool load_object(loader *ld, const cJSON *o, const name_index *names, int n_names,
                        rs_scene *scene, int index)
{
    rs_object *obj = &scene->objects[index];
    static const char *const keys[RS_SHAPE_COUNT][8] = {
        [RS_SHAPE_SPHERE] = {"type", "name", "material", "center", "radius"},
        [RS_SHAPE_PLANE] = {"type", "name", "material", "normal", "d"},
        [RS_SHAPE_TRIANGLE] = {"type", "name", "material", "vertices"},
        [RS_SHAPE_BOX] = {"type", "name", "material", "min", "max"},
        [RS_SHAPE_CYLINDER] = {"type", "name", "material", "base", "axis", "radius", "height"},
        [RS_SHAPE_CONE] = {"type", "name", "material", "base", "axis", "radius", "height"},
        [RS_SHAPE_ELLIPSOID] = {"type", "name", "material", "center", "radii"},
        [RS_SHAPE_POLYGON] = {"type", "name", "material", "vertices"},
    };
    static const int n_keys[RS_SHAPE_COUNT] = {
        [RS_SHAPE_SPHERE] = 5, [RS_SHAPE_PLANE] = 5, [RS_SHAPE_TRIANGLE] = 4, [RS_SHAPE_BOX] = 5,
        [RS_SHAPE_CYLINDER] = 7, [RS_SHAPE_CONE] = 7, [RS_SHAPE_ELLIPSOID] = 5, [RS_SHAPE_POLYGON] = 4,
    };
    const char *type, *name, *material;
    char q[48];
    if (!expect_object(ld, o) || !check_duplicates(ld, o)) return false;
    if (!string_field(ld, o, "type", true, &type)) return false;
    int kind = -1;
    for (int k = 0; k < COUNT(object_kinds) && kind < 0; k++)
        if (strcmp(type, object_kinds[k].type) == 0) kind = k;
    if (kind < 0)
        return fail_at(ld, "type",
                       "unknown object type \"%s\" (expected sphere, plane, triangle, box, cylinder, cone, "
                       "ellipsoid, polygon or mesh)", quoted(q, type));
    /* A mesh is a list of triangles from an OBJ file. */
    const bool is_mesh = object_kinds[kind].shape < 0;
    static const char *const mesh_keys[] = {"type", "name", "material", "file", "transform"};
    obj->type = is_mesh ? RS_SHAPE_TRIANGLE : (rs_shape_type)object_kinds[kind].shape;
    obj->is_mesh = is_mesh;
    if (is_mesh) warn_unknown_keys(ld, o, mesh_keys, 5);
    else warn_unknown_keys(ld, o, keys[obj->type], n_keys[obj->type]);

    if (!string_field(ld, o, "name", false, &name)) return false;
    if (name != NULL && strlen(name) > RS_NAME_MAX - 1)
        return fail_at(ld, "name", "must be at most %d characters, got %zu", RS_NAME_MAX - 1, strlen(name));
    snprintf(obj->name, sizeof obj->name, "%s", name != NULL ? name : "");

    if (!string_field(ld, o, "material", false, &material)) return false;
    obj->material = 0;
    if (material != NULL) {
        name_index key = {material, 0};
        const name_index *hit = bsearch(&key, names, (size_t)n_names, sizeof *names, name_index_cmp);
        if (hit == NULL) {
            /* Suggest a near name; scanning is fine here, this is the failing path. */
            const char *best = NULL;
            int best_d = 3;
            for (int k = 0; k < n_names; k++) rs_suggest_consider(material, names[k].name, &best, &best_d);
            char qb[48];
            if (best != NULL)
                return fail_at(ld, "material", "unknown material \"%s\" (did you mean \"%s\"?)",
                               quoted(q, material), quoted(qb, best));
            return fail_at(ld, "material", "unknown material \"%s\"", quoted(q, material));
        }
        obj->material = hit->material;
    }
    obj->first_prim = scene->n_prims;
    if (is_mesh ? !load_mesh(ld, o, scene, index) : !load_shape(ld, o, obj->type, scene, index)) return false;
    obj->n_prims = scene->n_prims - obj->first_prim;
    return true;
}

/* objects[k] owns prims[first_prim .. first_prim + n_prims): one for most shapes,
 * one per face for a mesh. */
static bool load_objects(loader *ld, const cJSON *root, rs_scene *scene)
{
    const cJSON *os = member(root, "objects");
    if (os == NULL) return fail_at(ld, "objects", "missing required field");
    size_t old = path_key(ld, "objects");
    if (!cJSON_IsArray(os)) return fail(ld, "expected an array, got %s", type_name(os));
    int n = cJSON_GetArraySize(os);
    size_t alloc = (size_t)(n > 0 ? n : 1);
    scene->objects = calloc(alloc, sizeof *scene->objects);
    name_index *names = malloc((size_t)scene->n_materials * sizeof *names);
    if (scene->objects == NULL || names == NULL) {
        free(names);
        return fail_oom(ld);
    }
    for (int k = 0; k < scene->n_materials; k++) {
        names[k].name = scene->materials[k].name;
        names[k].material = k;
    }
    qsort(names, (size_t)scene->n_materials, sizeof *names, name_index_cmp);
    const cJSON *o;
    bool ok = true;
    cJSON_ArrayForEach(o, os) {
        int k = scene->n_objects;
        size_t at = path_index(ld, k);
        ok = load_object(ld, o, names, scene->n_materials, scene, k);
        if (!ok) break;
        scene->n_objects = k + 1;
        path_pop(ld, at);
    }
    free(names);
    if (!ok) return false;
    /* The polygon vertex store has stopped moving: point each polygon into it. */
    for (int k = 0; k < scene->n_shapes; k++) {
        rs_shape *s = &scene->shapes[k];
        if (s->type == RS_SHAPE_POLYGON) s->u.polygon.T = scene->poly_vertices + s->u.polygon.first;
    }
    path_pop(ld, old);
    return true;
}

static bool load_root(loader *ld, const cJSON *root, rs_scene *scene)
{
    static const char *const keys[] = {"camera", "image", "background", "ambient",
                                       "lights", "materials", "objects"};
    if (!check_object(ld, root, keys, COUNT(keys))) return false;
    return load_camera(ld, root, &scene->camera) && load_image(ld, root, scene) &&
           color_field(ld, root, "background", rs_v3(0, 0, 0), 1.0, &scene->background) &&
           color_field(ld, root, "ambient", rs_v3(0.1, 0.1, 0.1), INFINITY, &scene->ambient) &&
           load_lights(ld, root, scene) && load_materials(ld, root, scene) &&
           load_objects(ld, root, scene);
}

/* ---- text → JSON ------------------------------------------------------------------- */

/* 1-based line and column of offset `at` in text; columns count UTF-8 characters (and
 * each byte of invalid UTF-8 as one, as messages print it). */
static void line_col(const char *text, size_t at, int *line, int *col)
{
    int l = 1, c = 1;
    for (size_t k = 0; k < at && text[k] != '\0';) {
        int len = utf8_char_len(text + k);
        if (text[k] == '\n') {
            l++;
            c = 1;
        } else {
            c++;
        }
        k += len > 0 ? (size_t)len : 1;
    }
    *line = l;
    *col = c;
}

/* A syntax error at offset `at`: `what`, or else "near '...'" quoting up to 10 bytes of
 * the text there (on one line). */
static void syntax_error(rs_error *err, const char *file, const char *text, size_t at, const char *what)
{
    int line, col;
    line_col(text, at, &line, &col);
    if (what != NULL) {
        rs_error_set_at(err, RS_ERR_INPUT, file, line, col, "JSON syntax error: %s", _(what));
        return;
    }
    char near[16];
    printable(near, 10, text + at, false, true);
    size_t n = strlen(near);
    if (n == 0 && text[at] == '\0')
        rs_error_set_at(err, RS_ERR_INPUT, file, line, col, "JSON syntax error: unexpected end of input");
    else if (n == 0)
        rs_error_set_at(err, RS_ERR_INPUT, file, line, col, "JSON syntax error at end of line");
    else
        rs_error_set_at(err, RS_ERR_INPUT, file, line, col, "JSON syntax error near '%s'", near);
}

/* Where the text stands just before offset `upto`: the innermost open bracket ('{', '['
 * or 0), and the opening quote of the string it is inside (or -1). */
typedef struct json_state {
    char innermost;
    long string_at;
} json_state;

static json_state scan_json(const char *text, size_t upto)
{
    enum { DEPTH = 1024 };   /* cJSON refuses more than 1000 levels anyway */
    char stack[DEPTH];
    size_t depth = 0;
    json_state st = {0, -1};
    bool escape = false;
    for (size_t k = 0; k < upto && text[k] != '\0'; k++) {
        char c = text[k];
        if (st.string_at >= 0) {
            if (escape) escape = false;
            else if (c == '\\') escape = true;
            else if (c == '"') st.string_at = -1;
        } else if (c == '"') {
            st.string_at = (long)k;
        } else if (c == '{' || c == '[') {
            if (depth < DEPTH) stack[depth] = c;
            depth++;
        } else if ((c == '}' || c == ']') && depth > 0) {
            depth--;
        }
    }
    st.innermost = depth == 0 ? 0 : (depth <= DEPTH ? stack[depth - 1] : '[');
    return st;
}

/* cJSON reports some errors one byte late: a member name that is not a string ({'a': 1},
 * {"a": 1,}) is reported just after its first byte, and an unterminated string just after
 * its opening quote. Moves `at` back to the byte at fault; what is set for the second. */
static size_t fix_error_offset(const char *text, size_t len, size_t at, const char **what)
{
    *what = NULL;
    json_state all = scan_json(text, len);
    if (all.string_at >= 0 && at == (size_t)all.string_at + 1) {
        *what = N_("unterminated string");
        return (size_t)all.string_at;
    }
    if (at == 0) return at;
    size_t cand = at - 1;
    if (strchr(" \t\r\n\"", text[cand]) != NULL) return at;
    json_state st = scan_json(text, cand);
    if (st.innermost != '{' || st.string_at >= 0) return at;
    size_t k = cand;
    while (k > 0 && strchr(" \t\r\n", text[k - 1]) != NULL) k--;
    if (k > 0 && (text[k - 1] == '{' || text[k - 1] == ',')) return cand;
    return at;
}

/* text holds len bytes and a terminating NUL. */
static rs_scene *parse_text(const char *text, size_t len, const char *file, FILE *warnings, rs_error *err)
{
    if (len > (size_t)RS_SCENE_MAX_BYTES) {
        rs_error_set(err, RS_ERR_INPUT, file, NULL, "file is larger than 64 MiB");
        return NULL;
    }
    if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) {   /* a UTF-8 byte-order mark */
        text += 3;
        len -= 3;
    }
    const char *nul = memchr(text, '\0', len);
    if (nul != NULL) {
        syntax_error(err, file, text, (size_t)(nul - text), N_("unexpected NUL byte"));
        return NULL;
    }
    size_t k = 0;
    while (k < len && strchr(" \t\r\n", text[k]) != NULL) k++;
    if (k == len) {
        rs_error_set(err, RS_ERR_INPUT, file, NULL, "empty file (expected a JSON object)");
        return NULL;
    }
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithOpts(text, &end, 1);
    if (root == NULL) {
        size_t at = (end != NULL && end >= text && end <= text + len) ? (size_t)(end - text) : len;
        const char *what;
        at = fix_error_offset(text, len, at, &what);
        syntax_error(err, file, text, at, what);
        return NULL;
    }
    if (!cJSON_IsObject(root)) {
        rs_error_set(err, RS_ERR_INPUT, file, NULL, "the top level must be an object, got %s",
                     type_name(root));
        cJSON_Delete(root);
        return NULL;
    }
    rs_scene *scene = calloc(1, sizeof *scene);
    if (scene == NULL) {
        cJSON_Delete(root);
        rs_error_set(err, RS_ERR_RUNTIME, file, NULL, "out of memory");
        return NULL;
    }
    snprintf(scene->file, sizeof scene->file, "%s", file);
    loader ld = {file, warnings, err, "", 0, 0, 0, 0, 0, 0, 0};
    bool ok = load_root(&ld, root, scene);
    cJSON_Delete(root);
    if (ld.unknown_keys > RS_MAX_KEY_WARNINGS) {
        const long more = ld.unknown_keys - RS_MAX_KEY_WARNINGS;
        if (file[0] != '\0') fprintf(warnings, "raystep: %s: ", file);
        else fprintf(warnings, "raystep: ");
        fprintf(warnings,
                ngettext("warning: %ld more unknown key not shown (%ld in all)\n",
                         "warning: %ld more unknown keys not shown (%ld in all)\n", (unsigned long)more),
                more, ld.unknown_keys);
    }
    if (!ok) {
        rs_scene_destroy(scene);
        return NULL;
    }
    return scene;
}

rs_scene *rs_scene_parse(const char *text, const char *path, FILE *warnings, rs_error *err)
{
    const char *file = path != NULL ? path : "";
    if (text == NULL) {
        rs_error_set(err, RS_ERR_INPUT, file, NULL, "no scene text");
        return NULL;
    }
    /* strlen, but stop counting past the limit. */
    size_t len = 0;
    while (text[len] != '\0' && len <= (size_t)RS_SCENE_MAX_BYTES) len++;
    return parse_text(text, len, file, warnings, err);
}

rs_scene *rs_scene_parse_bytes(const char *text, size_t len, const char *path, FILE *warnings, rs_error *err)
{
    return parse_text(text, len, path != NULL ? path : "", warnings, err);
}

rs_scene *rs_scene_load(const char *path, FILE *warnings, rs_error *err)
{
    const char *file = path != NULL ? path : "";
    FILE *f = path != NULL ? fopen(path, "rb") : NULL;
    if (f == NULL) {
        rs_error_set(err, RS_ERR_RUNTIME, file, NULL, "cannot read: %s", strerror(path != NULL ? errno : EINVAL));
        return NULL;
    }
    size_t cap = 1 << 16, len = 0;
    char *text = malloc(cap + 1);
    bool too_big = false;
    while (text != NULL) {
        if (len == cap) {
            if (cap > (size_t)RS_SCENE_MAX_BYTES) {
                too_big = true;
                break;
            }
            char *grown = realloc(text, (2 * cap) + 1);
            if (grown == NULL) {
                free(text);
                text = NULL;
                break;
            }
            text = grown;
            cap *= 2;
        }
        size_t got = fread(text + len, 1, cap - len, f);
        len += got;
        if (got == 0) break;
    }
    int read_errno = ferror(f) ? errno : 0;
    bool read_failed = ferror(f) != 0;
    fclose(f);
    if (text == NULL) {
        rs_error_set(err, RS_ERR_RUNTIME, file, NULL, "out of memory");
        return NULL;
    }
    if (too_big || len > (size_t)RS_SCENE_MAX_BYTES) {
        free(text);
        rs_error_set(err, RS_ERR_INPUT, file, NULL, "file is larger than 64 MiB");
        return NULL;
    }
    if (read_failed) {
        free(text);
        rs_error_set(err, RS_ERR_RUNTIME, file, NULL, "cannot read: %s",
                     strerror(read_errno != 0 ? read_errno : EIO));
        return NULL;
    }
    text[len] = '\0';
    rs_scene *scene = parse_text(text, len, file, warnings, err);
    free(text);
    return scene;
}

void rs_scene_destroy(rs_scene *scene)
{
    if (scene == NULL) return;
    free(scene->lights);
    free(scene->materials);
    free(scene->objects);
    free(scene->prims);
    free(scene->prim_object);
    free(scene->shapes);
    free(scene->tris);
    free(scene->vertices);
    free(scene->tri_normals);
    free(scene->normals);
    free(scene->poly_vertices);
    free(scene);
}

const rs_material *rs_scene_prim_material(const rs_scene *scene, int k)
{
    assert(scene != NULL && k >= 0 && k < scene->n_prims);
    if (scene == NULL || k < 0 || k >= scene->n_prims) return NULL;
    int m = scene->objects[scene->prim_object[k]].material;
    assert(m >= 0 && m < scene->n_materials);
    return &scene->materials[m];
}
