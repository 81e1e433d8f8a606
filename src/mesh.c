/* mesh.c: a mesh object: the triangles of an OBJ file (read by obj.c), placed by its
 * transform into the scene's triangle store, and their smooth normals.
 * Lesson: triangle meshes; the normal interpolated across a face for smooth shading. */
#include "mesh.h"
#include "i18n.h"
#include "obj.h"
#include "range.h"
#include "shapes/kind.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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

static bool load_transform(rs_loader *ld, const rs_json *o, mesh_transform *tf)
{
    static const char *const keys[] = {"translate", "scale", "rotate"};
    static const double identity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tf->scale = rs_v3(1, 1, 1);
    tf->translate = rs_v3(0, 0, 0);
    memcpy(tf->R, identity, sizeof identity);
    const rs_json *t = rs_json_member(o, "transform");
    if (t == NULL) return true;
    size_t old = rs_json_path_key(ld, "transform");
    if (!rs_json_expect_object(ld, t) || !rs_json_check_duplicates(ld, t)) return false;
    rs_json_warn_unknown_keys(ld, t, keys, 3);
    if (!rs_json_vec3_field(ld, t, "translate", false, rs_v3(0, 0, 0), &tf->translate)) return false;
    const rs_json *s = rs_json_member(t, "scale");
    if (s != NULL) {
        size_t at = rs_json_path_key(ld, "scale");
        if (rs_json_is_number(s)) {
            double k;
            if (!rs_json_number(ld, s, &k)) return false;
            tf->scale = rs_v3(k, k, k);
        } else if (rs_json_is_array(s)) {
            if (!rs_json_vec3(ld, s, &tf->scale)) return false;
        } else {
            return rs_json_fail(ld, "expected a number or an array of 3 numbers, got %s", rs_json_type_name(s));
        }
        if (tf->scale.x == 0.0 || tf->scale.y == 0.0 || tf->scale.z == 0.0)
            return rs_json_fail(ld, "must not be zero (the mesh would collapse flat)");
        const double smallest = fmin(fabs(tf->scale.x), fmin(fabs(tf->scale.y), fabs(tf->scale.z)));
        if (smallest < RS_MIN_SIZE) {
            char num[32];
            return rs_json_fail(ld, "%s is below raystep's working range (|scale| at least 1e-30)", rs_json_fmt_num(num, smallest));
        }
        rs_json_path_pop(ld, at);
    }
    rs_vec3 deg;
    if (!rs_json_vec3_field(ld, t, "rotate", false, rs_v3(0, 0, 0), &deg)) return false;
    const double k = 3.14159265358979323846 / 180.0;
    const double cx = cos(deg.x * k), sx = sin(deg.x * k), cy = cos(deg.y * k), sy = sin(deg.y * k);
    const double cz = cos(deg.z * k), sz = sin(deg.z * k);
    const double Rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
    const double Ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
    const double Rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
    double Ryx[3][3];
    mat_mul(Ryx, Ry, Rx);
    mat_mul(tf->R, Rz, Ryx);
    rs_json_path_pop(ld, old);
    return true;
}

/* The mesh file's path: relative to the scene file's folder unless absolute. */
static void resolve_path(const char *scene_file, const char *file, char *out, size_t size)
{
    const char *slash = strrchr(scene_file, '/');
    if (file[0] == '/' || slash == NULL) snprintf(out, size, "%s", file);
    else snprintf(out, size, "%.*s/%s", (int)(slash - scene_file), scene_file, file);
}

/* Reads the OBJ file at path (file as the scene gave it); a mesh that cannot be read
 * makes the scene invalid (status 2): the error names the scene file and the field, and
 * the mesh path as it was resolved. */
static bool read_obj(rs_loader *ld, const char *file, const char *path, rs_obj_mesh *mesh)
{
    if (rs_obj_load(path, mesh, ld->err)) return true;
    rs_obj_free(mesh);
    if (ld->err != NULL && ld->err->status == RS_ERR_RUNTIME) {
        char why[256];
        const char *msg = ld->err->msg;
        snprintf(why, sizeof why, "%s", strncmp(msg, "cannot read: ", 13) == 0 ? msg + 13 : msg);
        char q[48];
        if (strcmp(path, file) == 0)
            return rs_json_fail_at(ld, "file", "cannot read mesh \"%s\": %s", rs_json_quoted(q, file), why);
        return rs_json_fail_at(ld, "file", "cannot read mesh \"%s\" (looked for %s): %s", rs_json_quoted(q, file),
                               path, why);
    }
    return false;
}

/* Vertex normals: the scene's per-triangle normal indices exist once any mesh has
 * normals; this mesh's normals go through R (n ∘ 1/s). */
static bool add_normals(rs_loader *ld, const rs_obj_mesh *mesh, const mesh_transform *tf, rs_scene *scene)
{
    if (mesh->face_normals != NULL) {
        rs_vec3 *normals = realloc(scene->normals, ((size_t)scene->n_normals + (size_t)mesh->n_normals) * sizeof *normals);
        int32_t(*tri_n)[3] = realloc(scene->tri_normals, ld->cap_tris * sizeof *tri_n);
        if (normals != NULL) scene->normals = normals;
        if (tri_n != NULL) {
            if (scene->tri_normals == NULL)
                for (int k = 0; k < scene->n_tris; k++) tri_n[k][0] = tri_n[k][1] = tri_n[k][2] = -1;
            scene->tri_normals = tri_n;
        }
        if (normals == NULL || tri_n == NULL) return rs_json_fail_oom(ld);
        for (int k = 0; k < mesh->n_normals; k++) {
            const rs_vec3 n = mesh->normals[k];
            scene->normals[scene->n_normals++] =
                mat_apply(tf->R, rs_v3(n.x / tf->scale.x, n.y / tf->scale.y, n.z / tf->scale.z));
        }
    } else if (scene->tri_normals != NULL) {
        int32_t(*tri_n)[3] = realloc(scene->tri_normals, ld->cap_tris * sizeof *tri_n);
        if (tri_n == NULL) return rs_json_fail_oom(ld);
        scene->tri_normals = tri_n;
    }
    return true;
}

/* The mesh's vertices, placed: p' = R (s ∘ p) + translate, each within the working range. */
static bool add_vertices(rs_loader *ld, const rs_json *o, const char *path, const rs_obj_mesh *mesh,
                         const mesh_transform *tf, rs_scene *scene)
{
    for (size_t k = 0; k < (size_t)mesh->n_vertices; k++) {
        const rs_vec3 p = rs_add(mat_apply(tf->R, rs_mul(mesh->vertices[k], tf->scale)), tf->translate);
        if (!(fmax(fabs(p.x), fmax(fabs(p.y), fabs(p.z))) <= RS_MAX_COORD)) {
            char x[32], y[32], z[32];
            size_t at = rs_json_path_key(ld, rs_json_member(o, "transform") != NULL ? "transform" : "file");
            rs_json_fail(ld, "%s: vertex %zu lands at (%s, %s, %s), beyond raystep's working range (|x| <= 1e30)", path,
                         k + 1, rs_json_fmt_num(x, p.x), rs_json_fmt_num(y, p.y), rs_json_fmt_num(z, p.z));
            rs_json_path_pop(ld, at);
            return false;
        }
        scene->vertices[scene->n_vertices++] = p;
    }
    return true;
}

/* One triangle per face, its corners from base_v on and its normals from base_n on. A
 * degenerate face is kept (so faces keep their numbers) with a zero normal: every ray
 * is "parallel" to it and misses; they are counted for the warning. */
static bool add_faces(rs_loader *ld, const rs_obj_mesh *mesh, int32_t base_v, int32_t base_n, rs_scene *scene,
                      int object, int *degenerate, int *first_degenerate)
{
    for (size_t f = 0; f < (size_t)mesh->n_faces; f++) {
        rs_triangle tri;
        rs_tri *t = &scene->tris[scene->n_tris];
        for (int c = 0; c < 3; c++) {
            t->v[c] = base_v + mesh->faces[f][c];
            tri.T[c] = scene->vertices[t->v[c]];
        }
        if (!rs_triangle_setup(&tri)) {
            if ((*degenerate)++ == 0) *first_degenerate = mesh->face_lines[f];
            tri.N = rs_v3(0, 0, 0);
            tri.d = 0.0;
            tri.area = 0.0;
        }
        t->N = tri.N;
        t->d = tri.d;
        t->area = tri.area;
        if (scene->tri_normals != NULL)
            for (int c = 0; c < 3; c++) {
                const int32_t n = mesh->face_normals != NULL ? mesh->face_normals[f][c] : -1;
                scene->tri_normals[scene->n_tris][c] = n >= 0 ? base_n + n : -1;
            }
        if (!rs_scene_add_prim(ld, scene, rs_prim_make(RS_SHAPE_TRIANGLE, (uint32_t)scene->n_tris++), object))
            return false;
    }
    return true;
}

static bool load(rs_loader *ld, const rs_json *o, rs_scene *scene, int object)
{
    const char *file;
    if (!rs_json_string_field(ld, o, "file", true, &file)) return false;
    mesh_transform tf;
    if (!load_transform(ld, o, &tf)) return false;
    char path[4096];
    resolve_path(ld->file, file, path, sizeof path);
    rs_obj_mesh mesh;
    if (!read_obj(ld, file, path, &mesh)) return false;
    bool ok = true;
    const size_t nv = (size_t)mesh.n_vertices, nf = (size_t)mesh.n_faces;
    if ((size_t)scene->n_tris + nf > RS_PRIM_MAX_INDEX || (size_t)scene->n_vertices + nv > INT32_MAX) {
        ok = rs_json_fail_at(ld, "file", "%s: too many triangles (at most %u in a scene)", path, RS_PRIM_MAX_INDEX);
    }
    ok = ok && rs_json_grow(ld, (void **)&scene->vertices, sizeof *scene->vertices, (size_t)scene->n_vertices, nv, &ld->cap_vertices) &&
         rs_json_grow(ld, (void **)&scene->tris, sizeof *scene->tris, (size_t)scene->n_tris, nf, &ld->cap_tris);
    const int32_t base_n = scene->n_normals, base_v = scene->n_vertices;
    int degenerate = 0, first_degenerate = 0;
    ok = ok && add_normals(ld, &mesh, &tf, scene) && add_vertices(ld, o, path, &mesh, &tf, scene) &&
         add_faces(ld, &mesh, base_v, base_n, scene, object, &degenerate, &first_degenerate);
    if (ok && degenerate > 0 && ld->warnings != NULL) {
        size_t at = rs_json_path_key(ld, "file");
        fprintf(ld->warnings, "raystep: %s: %s: ", ld->file, ld->path);
        fprintf(ld->warnings,
                ngettext("warning: %s has %d degenerate triangle (the first on line %d): kept, but no ray can hit it\n",
                         "warning: %s has %d degenerate triangles (the first on line %d): kept, but no ray can hit them\n",
                         (unsigned long)degenerate),
                path, degenerate, first_degenerate);
        rs_json_path_pop(ld, at);
    }
    rs_obj_free(&mesh);
    return ok;
}

static const char *const keys[] = {"type", "name", "material", "file", "transform"};
const rs_shape_kind rs_mesh_kind = {"mesh", RS_SHAPE_TRIANGLE, keys, RS_COUNT(keys), load, NULL, NULL, NULL, NULL};

bool rs_mesh_smooth_normal(const rs_scene *scene, uint32_t t, const rs_isect *is, rs_vec3 *N_out)
{
    if (scene->tri_normals == NULL || scene->tri_normals[t][0] < 0) return false;
    /* Smooth shading: N = (1 − α − β) N1 + α N2 + β N3, normalised. */
    const int32_t *n = scene->tri_normals[t];
    const double gamma = 1.0 - is->alpha - is->beta;
    rs_vec3 N = rs_add(rs_scale(scene->normals[n[0]], gamma),
                       rs_add(rs_scale(scene->normals[n[1]], is->alpha), rs_scale(scene->normals[n[2]], is->beta)));
    if (!(rs_length(N) > 0.0)) return false;
    *N_out = rs_normalize(N);
    return true;
}
