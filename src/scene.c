/* scene.c: loading a scene file (JSON, read through cJSON) and assembling the scene:
 * the camera, image, lights and materials, then each object through its kind's loader
 * (shapes/kind.h), which adds its primitives here.
 * Lesson: the scene every lecture example is cast into; a bad value is named by its path. */
#include "scene.h"
#include "camera.h"
#include "i18n.h"
#include "range.h"
#include "scene_json.h"
#include "shapes/kind.h"
#include "suggest.h"

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cJSON.h>

#define RS_SCENE_MAX_BYTES (64L * 1024 * 1024)   /* larger files are refused (status 2) */

/* The built-in material objects use when they name none: materials[0]. */
static const rs_material default_material = {
    "default", {0.8, 0.8, 0.8}, {0.0, 0.0, 0.0}, 32.0,
};

/* ---- adding primitives: the scene's arenas ---------------------------------------- */

/* Appends primitive p, owned by object `object`, to the scene's list. */
bool rs_scene_add_prim(rs_loader *ld, rs_scene *scene, rs_prim p, int object)
{
    if (!rs_json_grow(ld, (void **)&scene->prims, sizeof *scene->prims, (size_t)scene->n_prims, 1, &ld->cap_prims))
        return false;
    size_t cap = ld->cap_prims;
    void *owners = realloc(scene->prim_object, cap * sizeof *scene->prim_object);
    if (owners == NULL) return rs_json_fail_oom(ld);
    scene->prim_object = owners;
    scene->prims[scene->n_prims] = p;
    scene->prim_object[scene->n_prims] = object;
    scene->n_prims++;
    return true;
}

/* Adds a triangle with corners T to the store; false (with the error) when degenerate. */
bool rs_scene_add_triangle(rs_loader *ld, rs_scene *scene, const rs_vec3 T[3], int object)
{
    rs_triangle tri = {{T[0], T[1], T[2]}, {0, 0, 0}, 0, 0};
    if (!rs_triangle_setup(&tri)) {
        rs_vec3 cross = rs_cross(rs_sub(T[1], T[0]), rs_sub(T[2], T[0]));
        if (!rs_vfinite(cross)) return rs_json_fail(ld, "triangle too large: its normal overflows");
        return rs_json_fail(ld, "degenerate triangle (its vertices are collinear)");
    }
    if (scene->n_tris >= (int)RS_PRIM_MAX_INDEX) return rs_json_fail(ld, "too many triangles (at most %u)", RS_PRIM_MAX_INDEX);
    if (!rs_json_grow(ld, (void **)&scene->vertices, sizeof *scene->vertices, (size_t)scene->n_vertices, 3, &ld->cap_vertices) ||
        !rs_json_grow(ld, (void **)&scene->tris, sizeof *scene->tris, (size_t)scene->n_tris, 1, &ld->cap_tris))
        return false;
    if (scene->tri_normals != NULL) {
        /* A mesh with normals came before: this triangle has none. */
        int32_t(*tri_n)[3] = realloc(scene->tri_normals, ld->cap_tris * sizeof *tri_n);
        if (tri_n == NULL) return rs_json_fail_oom(ld);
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
    return rs_scene_add_prim(ld, scene, rs_prim_make(RS_SHAPE_TRIANGLE, (uint32_t)scene->n_tris++), object);
}

/* Adds an analytic shape (not a triangle). */
bool rs_scene_add_shape(rs_loader *ld, rs_scene *scene, const rs_shape *shape, int object)
{
    if (scene->n_shapes >= (int)RS_PRIM_MAX_INDEX) return rs_json_fail(ld, "too many objects");
    if (!rs_json_grow(ld, (void **)&scene->shapes, sizeof *scene->shapes, (size_t)scene->n_shapes, 1, &ld->cap_shapes))
        return false;
    scene->shapes[scene->n_shapes] = *shape;
    return rs_scene_add_prim(ld, scene, rs_prim_make(shape->type, (uint32_t)scene->n_shapes++), object);
}

/* ---- the sections of the scene ----------------------------------------------------- */

static bool load_camera(rs_loader *ld, const rs_json *root, rs_camera *cam)
{
    static const char *const keys[] = {"eye", "towards", "up", "half_angle", "distance"};
    const rs_json *c = rs_json_member(root, "camera");
    if (c == NULL) return rs_json_fail_at(ld, "camera", "missing required field");
    size_t old = rs_json_path_key(ld, "camera");
    char num[32];
    if (!rs_json_expect_object(ld, c) || !rs_json_check_object(ld, c, keys, RS_COUNT(keys))) return false;
    if (!rs_json_vec3_field(ld, c, "eye", true, rs_v3(0, 0, 0), &cam->eye)) return false;
    if (!rs_json_direction_field(ld, c, "towards", &cam->towards, NULL)) return false;
    if (!rs_json_direction_field(ld, c, "up", &cam->up, NULL)) return false;
    if (!rs_json_number_field(ld, c, "half_angle", false, 30.0, &cam->half_angle)) return false;
    if (!(cam->half_angle > 0.0 && cam->half_angle < 90.0))
        return rs_json_fail_at(ld, "half_angle", "must be between 0 and 90 degrees (both excluded), got %s",
                       rs_json_fmt_num(num, cam->half_angle));
    if (!rs_json_number_field(ld, c, "distance", false, 1.0, &cam->distance)) return false;
    if (!(cam->distance > 0.0))
        return rs_json_fail_at(ld, "distance", "must be positive, got %s", rs_json_fmt_num(num, cam->distance));
    /* A size like any other: below it the camera's rays have |V| ≈ d (fuzz finding 6). */
    if (cam->distance < RS_MIN_SIZE)
        return rs_json_fail_at(ld, "distance", "%s is below raystep's working range (at least 1e-30)",
                       rs_json_fmt_num(num, cam->distance));
    /* right = normalize(towards × up), up' = right × towards; needs up not along towards. */
    if (!rs_camera_setup(cam)) return rs_json_fail_at(ld, "up", "must not be parallel to camera.towards");
    rs_json_path_pop(ld, old);
    return true;
}

static bool image_side(rs_loader *ld, const rs_json *img, const char *key, int *out)
{
    double v = 0.0;
    char num[32];
    if (!rs_json_number_field(ld, img, key, true, 0.0, &v)) return false;
    if (v != floor(v)) return rs_json_fail_at(ld, key, "must be an integer, got %s", rs_json_fmt_num(num, v));
    if (v < 1.0) return rs_json_fail_at(ld, key, "must be at least 1, got %s", rs_json_fmt_num(num, v));
    if (v > RS_MAX_IMAGE_SIDE)
        return rs_json_fail_at(ld, key, "must be at most %d, got %s", RS_MAX_IMAGE_SIDE, rs_json_fmt_num(num, v));
    *out = (int)v;
    return true;
}

static bool load_image(rs_loader *ld, const rs_json *root, rs_scene *scene)
{
    static const char *const keys[] = {"width", "height"};
    const rs_json *img = rs_json_member(root, "image");
    scene->width = 320;
    scene->height = 240;
    if (img == NULL) return true;
    size_t old = rs_json_path_key(ld, "image");
    if (!rs_json_expect_object(ld, img) || !rs_json_check_object(ld, img, keys, RS_COUNT(keys))) return false;
    if (!image_side(ld, img, "width", &scene->width)) return false;
    if (!image_side(ld, img, "height", &scene->height)) return false;
    long pixels = (long)scene->width * scene->height;
    if (pixels > RS_MAX_IMAGE_PIXELS)
        return rs_json_fail(ld, "%dx%d is %ld pixels, more than the limit of %ld", scene->width,
                    scene->height, pixels, (long)RS_MAX_IMAGE_PIXELS);
    rs_json_path_pop(ld, old);
    return true;
}

static bool load_light(rs_loader *ld, const rs_json *l, rs_light *light)
{
    static const char *const point_keys[] = {"type", "position", "color"};
    static const char *const dir_keys[] = {"type", "direction", "color"};
    const char *type;
    char q[48];
    if (!rs_json_expect_object(ld, l) || !rs_json_check_duplicates(ld, l)) return false;
    if (!rs_json_string_field(ld, l, "type", true, &type)) return false;
    if (strcmp(type, "point") == 0) {
        rs_json_warn_unknown_keys(ld, l, point_keys, RS_COUNT(point_keys));
        light->type = RS_LIGHT_POINT;
        if (!rs_json_vec3_field(ld, l, "position", true, rs_v3(0, 0, 0), &light->position)) return false;
    } else if (strcmp(type, "directional") == 0) {
        rs_json_warn_unknown_keys(ld, l, dir_keys, RS_COUNT(dir_keys));
        light->type = RS_LIGHT_DIRECTIONAL;
        if (!rs_json_direction_field(ld, l, "direction", &light->direction, NULL)) return false;
    } else {
        return rs_json_fail_at(ld, "type", "unknown light type \"%s\" (expected point or directional)",
                       rs_json_quoted(q, type));
    }
    return rs_json_color_field(ld, l, "color", rs_v3(1, 1, 1), INFINITY, &light->color);
}

static bool load_lights(rs_loader *ld, const rs_json *root, rs_scene *scene)
{
    const rs_json *ls = rs_json_member(root, "lights");
    if (ls == NULL) return true;
    size_t old = rs_json_path_key(ld, "lights");
    if (!cJSON_IsArray(ls)) return rs_json_fail(ld, "expected an array, got %s", rs_json_type_name(ls));
    int n = cJSON_GetArraySize(ls);
    scene->lights = calloc((size_t)(n > 0 ? n : 1), sizeof *scene->lights);
    if (scene->lights == NULL) return rs_json_fail_oom(ld);
    const rs_json *l;
    cJSON_ArrayForEach(l, ls) {
        size_t at = rs_json_path_index(ld, scene->n_lights);
        if (!load_light(ld, l, &scene->lights[scene->n_lights])) return false;
        scene->n_lights++;
        rs_json_path_pop(ld, at);
    }
    rs_json_path_pop(ld, old);
    return true;
}

static bool load_material(rs_loader *ld, const rs_json *m, rs_material *mat)
{
    static const char *const keys[] = {"diffuse", "specular", "shininess"};
    char num[32];
    if (!rs_json_expect_object(ld, m) || !rs_json_check_object(ld, m, keys, RS_COUNT(keys))) return false;
    if (!rs_json_color_field(ld, m, "diffuse", default_material.diffuse, 1.0, &mat->diffuse)) return false;
    if (!rs_json_color_field(ld, m, "specular", default_material.specular, 1.0, &mat->specular)) return false;
    if (!rs_json_number_field(ld, m, "shininess", false, default_material.shininess, &mat->shininess))
        return false;
    if (!(mat->shininess >= 0.0))
        return rs_json_fail_at(ld, "shininess", "must be at least 0, got %s", rs_json_fmt_num(num, mat->shininess));
    return true;
}

/* materials[0] is the built-in "default" (or the scene's own "default"); the rest follow
 * in file order. Keys "comment" and "_..." in the map are notes, not materials. */
static bool load_materials(rs_loader *ld, const rs_json *root, rs_scene *scene)
{
    const rs_json *ms = rs_json_member(root, "materials");
    int n = 0;
    const rs_json *m;
    if (ms != NULL) {
        if (!cJSON_IsObject(ms)) return rs_json_fail_at(ld, "materials", "expected an object, got %s", rs_json_type_name(ms));
        size_t old = rs_json_path_key(ld, "materials");
        if (!rs_json_check_duplicates(ld, ms)) return false;
        rs_json_path_pop(ld, old);
        n = cJSON_GetArraySize(ms);
    }
    scene->materials = calloc((size_t)n + 1, sizeof *scene->materials);
    if (scene->materials == NULL) return rs_json_fail_oom(ld);
    scene->materials[0] = default_material;
    scene->n_materials = 1;
    if (ms == NULL) return true;
    size_t old = rs_json_path_key(ld, "materials");
    cJSON_ArrayForEach(m, ms) {
        const char *name = m->string != NULL ? m->string : "";
        char q[48];
        if (rs_json_is_note_key(name)) continue;
        if (strlen(name) > RS_NAME_MAX - 1)
            return rs_json_fail(ld, "name \"%s\" is longer than %d characters", rs_json_quoted(q, name), RS_NAME_MAX - 1);
        bool is_default = strcmp(name, "default") == 0;
        rs_material *mat = &scene->materials[is_default ? 0 : scene->n_materials];
        size_t at = rs_json_path_key(ld, name);
        if (!load_material(ld, m, mat)) return false;
        snprintf(mat->name, sizeof mat->name, "%s", name);
        if (!is_default) scene->n_materials++;
        rs_json_path_pop(ld, at);
    }
    rs_json_path_pop(ld, old);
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

static bool load_object(rs_loader *ld, const rs_json *o, const name_index *names, int n_names,
                        rs_scene *scene, int index)
{
    rs_object *obj = &scene->objects[index];
    const char *type, *name, *material;
    char q[48];
    if (!rs_json_expect_object(ld, o) || !rs_json_check_duplicates(ld, o)) return false;
    if (!rs_json_string_field(ld, o, "type", true, &type)) return false;
    /* A mesh is a list of triangles from an OBJ file; every other type is a row of the
     * table of kinds (shapes/kind.h). */
    const bool is_mesh = strcmp(type, "mesh") == 0;
    const rs_shape_kind *kind = is_mesh ? &rs_mesh_kind : rs_shape_kind_named(type);
    if (kind == NULL)
        return rs_json_fail_at(ld, "type",
                               "unknown object type \"%s\" (expected sphere, plane, triangle, box, cylinder, cone, "
                               "ellipsoid, polygon, disc or mesh)", rs_json_quoted(q, type));
    obj->type = kind->type;
    obj->is_mesh = is_mesh;
    rs_json_warn_unknown_keys(ld, o, kind->keys, kind->n_keys);

    if (!rs_json_string_field(ld, o, "name", false, &name)) return false;
    if (name != NULL && strlen(name) > RS_NAME_MAX - 1)
        return rs_json_fail_at(ld, "name", "must be at most %d characters, got %zu", RS_NAME_MAX - 1, strlen(name));
    snprintf(obj->name, sizeof obj->name, "%s", name != NULL ? name : "");

    if (!rs_json_string_field(ld, o, "material", false, &material)) return false;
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
                return rs_json_fail_at(ld, "material", "unknown material \"%s\" (did you mean \"%s\"?)",
                               rs_json_quoted(q, material), rs_json_quoted(qb, best));
            return rs_json_fail_at(ld, "material", "unknown material \"%s\"", rs_json_quoted(q, material));
        }
        obj->material = hit->material;
    }
    obj->first_prim = scene->n_prims;
    if (!kind->load(ld, o, scene, index)) return false;
    obj->n_prims = scene->n_prims - obj->first_prim;
    return true;
}

/* objects[k] owns prims[first_prim .. first_prim + n_prims): one for most shapes,
 * one per face for a mesh. */
static bool load_objects(rs_loader *ld, const rs_json *root, rs_scene *scene)
{
    const rs_json *os = rs_json_member(root, "objects");
    if (os == NULL) return rs_json_fail_at(ld, "objects", "missing required field");
    size_t old = rs_json_path_key(ld, "objects");
    if (!cJSON_IsArray(os)) return rs_json_fail(ld, "expected an array, got %s", rs_json_type_name(os));
    int n = cJSON_GetArraySize(os);
    size_t alloc = (size_t)(n > 0 ? n : 1);
    scene->objects = calloc(alloc, sizeof *scene->objects);
    name_index *names = malloc((size_t)scene->n_materials * sizeof *names);
    if (scene->objects == NULL || names == NULL) {
        free(names);
        return rs_json_fail_oom(ld);
    }
    for (int k = 0; k < scene->n_materials; k++) {
        names[k].name = scene->materials[k].name;
        names[k].material = k;
    }
    qsort(names, (size_t)scene->n_materials, sizeof *names, name_index_cmp);
    const rs_json *o;
    bool ok = true;
    cJSON_ArrayForEach(o, os) {
        int k = scene->n_objects;
        size_t at = rs_json_path_index(ld, k);
        ok = load_object(ld, o, names, scene->n_materials, scene, k);
        if (!ok) break;
        scene->n_objects = k + 1;
        rs_json_path_pop(ld, at);
    }
    free(names);
    if (!ok) return false;
    /* The polygon vertex store has stopped moving: point each polygon into it. */
    for (int k = 0; k < scene->n_shapes; k++) {
        rs_shape *s = &scene->shapes[k];
        if (s->type == RS_SHAPE_POLYGON) s->u.polygon.T = scene->poly_vertices + s->u.polygon.first;
    }
    rs_json_path_pop(ld, old);
    return true;
}

static bool load_root(rs_loader *ld, const rs_json *root, rs_scene *scene)
{
    static const char *const keys[] = {"camera", "image", "background", "ambient",
                                       "lights", "materials", "objects"};
    if (!rs_json_check_object(ld, root, keys, RS_COUNT(keys))) return false;
    return load_camera(ld, root, &scene->camera) && load_image(ld, root, scene) &&
           rs_json_color_field(ld, root, "background", rs_v3(0, 0, 0), 1.0, &scene->background) &&
           rs_json_color_field(ld, root, "ambient", rs_v3(0.1, 0.1, 0.1), INFINITY, &scene->ambient) &&
           load_lights(ld, root, scene) && load_materials(ld, root, scene) &&
           load_objects(ld, root, scene);
}

/* ---- text → JSON ------------------------------------------------------------------- */

/* A syntax error at offset `at`: `what`, or else "near '...'" quoting up to 10 bytes of
 * the text there (on one line). */
static void syntax_error(rs_error *err, const char *file, const char *text, size_t at, const char *what)
{
    int line, col;
    rs_text_line_col(text, at, &line, &col);
    if (what != NULL) {
        rs_error_set_at(err, RS_ERR_INPUT, file, line, col, "JSON syntax error: %s", _(what));
        return;
    }
    char near[16];
    rs_json_printable(near, 10, text + at, false, true);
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
                     rs_json_type_name(root));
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
    rs_loader ld = {file, warnings, err, "", 0, 0, 0, 0, 0, 0, 0};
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
