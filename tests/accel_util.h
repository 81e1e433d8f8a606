/* accel_util.h: what the accelerators' differential tests share: the same-hit check
 * (bit for bit against brute force), the scene of triangles placed on a lattice's
 * points, edges and planes, and rays aimed at its triangles' vertices and edges. */
#ifndef RS_ACCEL_UTIL_H
#define RS_ACCEL_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "trace_util.h"

/* The hit of brute force, bit for bit: primitive, t and (for a hit) the weights. */
static inline bool rs_t_same_hit(const rs_hit *got, const rs_hit *want)
{
    return got->prim == want->prim && memcmp(&got->t, &want->t, sizeof got->t) == 0 &&
           (want->prim < 0 || (memcmp(&got->is.alpha, &want->is.alpha, sizeof got->is.alpha) == 0 &&
                               memcmp(&got->is.beta, &want->is.beta, sizeof got->is.beta) == 0));
}

/* Fails, naming the accelerator, the case and the ray, unless got is want's hit. */
static inline void rs_t_assert_same_hit(const rs_hit *got, const rs_hit *want, const char *accel, const char *what,
                                        const rs_ray *ray, long k)
{
    if (!rs_t_same_hit(got, want))
        fail_msg("%s ray %ld (P0 %.17g %.17g %.17g, V %.17g %.17g %.17g): %s prim %d t %.17g alpha %.17g, list prim %d "
                 "t %.17g alpha %.17g", what, k, ray->P0.x, ray->P0.y, ray->P0.z, ray->V.x, ray->V.y, ray->V.z, accel,
                 got->prim, got->t, got->is.alpha, want->prim, want->t, want->is.alpha);
}

static inline double rs_t_signed_zero(rs_rng *rng) { return rs_rng_uniform(rng) < 0.5 ? -0.0 : 0.0; }

/* Triangles made to test indexing by exact overlap, on the integer lattice of
 * [0, size]³ (a grid's or an octree's cell boundaries when they fall on it), after two
 * corner boxes [0, size/8]³ and [7/8·size, size]³ that fix the scene's box: tiny ones
 * (1e-7 to 1e-3 across) at a lattice point, on a lattice edge or in a lattice face;
 * huge ones across the whole box from face to face; ones lying in a lattice plane;
 * ones touching a cell only at a vertex (one vertex on a lattice point, the others in
 * the cells around it); and ordinary ones, every third with a coordinate of 1e-20,
 * out of the float edge test's range (those take the lecture's test whole, the others
 * four at a time). Every vertex stays within [−1, size + 1], near the rays. (Seen
 * from 1e6 away, the lecture's edge test, whose tolerance grows with the distance
 * over the triangle's size, accepts points far off a tiny triangle: no structure that
 * culls by place finds those, and none does.) */
static inline rs_scene *rs_t_overlap_scene(uint64_t seed, int size, int n_tris)
{
    rs_rng rng = {seed};
    const double s = size;
    const size_t cap = 1 << 17;
    char *json = malloc(cap);
    int len = snprintf(json, cap,
                       "{\"camera\": {\"eye\": [0, 0, 9], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, \"objects\": ["
                       "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [%.17g, %.17g, %.17g]},"
                       "{\"type\": \"box\", \"min\": [%.17g, %.17g, %.17g], \"max\": [%.17g, %.17g, %.17g]}",
                       s / 8, s / 8, s / 8, s * 7 / 8, s * 7 / 8, s * 7 / 8, s, s, s);
    for (int k = 0; k < n_tris; k++) {
        double v[3][3];
        for (;;) {
            const double L[3] = {(int)(rs_rng_uniform(&rng) * (size + 1)), (int)(rs_rng_uniform(&rng) * (size + 1)),
                                 (int)(rs_rng_uniform(&rng) * (size + 1))};
            const int axis = (int)(rs_rng_uniform(&rng) * 3);
            const double tiny = pow(10.0, rs_rng_range(&rng, -7, -3));
            for (int c = 0; c < 3; c++)
                for (int a = 0; a < 3; a++) {
                    switch (k % 6) {
                    case 0:   /* tiny, around a lattice point */
                        v[c][a] = L[a] + rs_rng_range(&rng, -tiny, tiny);
                        break;
                    case 1:   /* tiny, an edge on a lattice edge along `axis`, the third vertex in a face */
                        v[c][a] = a == axis ? L[a] + rs_rng_range(&rng, 0.2, 0.8) + rs_rng_range(&rng, -tiny, tiny)
                                : (c == 2 && a == (axis + 1) % 3) ? L[a] + tiny : L[a];
                        break;
                    case 2:   /* huge: across the box, a vertex on each of three of its faces */
                        v[c][a] = a == (c + axis) % 3 ? s * (int)(rs_rng_uniform(&rng) * 2) : rs_rng_range(&rng, 0, s);
                        break;
                    case 3:   /* in the lattice plane `axis` = L */
                        v[c][a] = a == axis ? L[a] : rs_rng_range(&rng, -0.5, s + 0.5);
                        break;
                    case 4:   /* one vertex on a lattice point, the others in the cells around it */
                        v[c][a] = c == 0 ? L[a] : L[a] + rs_rng_range(&rng, -1, 1);
                        break;
                    default:  /* ordinary, with a coordinate of 1e-20 on every third */
                        v[c][a] = (k % 18 == 5 && a == 0 && c == 0) ? 1e-20 : rs_rng_range(&rng, 0, s);
                        break;
                    }
                }
            const rs_vec3 A = rs_v3(v[0][0], v[0][1], v[0][2]), B = rs_v3(v[1][0], v[1][1], v[1][2]),
                          C = rs_v3(v[2][0], v[2][1], v[2][2]);
            if (rs_length(rs_cross(rs_sub(B, A), rs_sub(C, A))) > 0.0) break;
        }
        len += snprintf(json + len, cap - (size_t)len,
                        ",{\"type\": \"triangle\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], "
                        "[%.17g, %.17g, %.17g]]}",
                        v[0][0], v[0][1], v[0][2], v[1][0], v[1][1], v[1][2], v[2][0], v[2][1], v[2][2]);
    }
    snprintf(json + len, cap - (size_t)len, "]}");
    rs_scene *scene = rs_t_parse_scene(json);
    free(json);
    return scene;
}

/* A ray at a random triangle's vertex, an edge's midpoint or a random point of an
 * edge: from a point of [p_lo, p_hi]³, or (one in five) along an axis through the
 * target from `back` before it, with ±0 in the other components. */
static inline rs_ray rs_t_ray_at_triangle(const rs_scene *scene, rs_rng *rng, double p_lo, double p_hi, double back)
{
    const rs_tri *t = &scene->tris[(int)(rs_rng_uniform(rng) * scene->n_tris)];
    const int e = (int)(rs_rng_uniform(rng) * 3);
    const rs_vec3 A = scene->vertices[t->v[e]], B = scene->vertices[t->v[(e + 1) % 3]];
    const double w = rs_rng_uniform(rng) < 0.3 ? 0.0 : rs_rng_uniform(rng) < 0.5 ? 0.5 : rs_rng_uniform(rng);
    const rs_vec3 target = rs_add(rs_scale(A, 1 - w), rs_scale(B, w));
    rs_ray r;
    r.P0 = rs_v3(rs_rng_range(rng, p_lo, p_hi), rs_rng_range(rng, p_lo, p_hi), rs_rng_range(rng, p_lo, p_hi));
    r.V = rs_sub(target, r.P0);
    if (rs_rng_uniform(rng) < 0.2) {
        const int a = (int)(rs_rng_uniform(rng) * 3);
        r.V = rs_v3(a == 0 ? 1 : rs_t_signed_zero(rng), a == 1 ? 1 : rs_t_signed_zero(rng),
                    a == 2 ? 1 : rs_t_signed_zero(rng));
        r.P0 = rs_sub(target, rs_scale(r.V, back));
    }
    if (rs_length(r.V) == 0.0) r.V = rs_v3(0, 0, 1);
    return r;
}

/* A wavy height field of n × n × 2 triangles sharing edges and vertices over
 * [−1, 1]², z = 0.25·sin 3x·cos 2y, scaled by `scale` about the origin; with
 * flat_squares, four more triangles: two squares lying in the planes z = ±0.5·scale.
 * JSON; P, unless NULL, receives the (n + 1)² vertices, row by row. */
static inline char *rs_t_wavy_scene(int n, double scale, rs_vec3 *P, bool flat_squares)
{
    const size_t cap = ((size_t)n * n * 800) + 8192;
    size_t len = 0;
    char *s = malloc(cap);
    len += (size_t)snprintf(s + len, cap - len, "{\"camera\": {\"eye\": [0, 0, %.17g], \"towards\": [0, 0, -1], "
                                                "\"up\": [0, 1, 0]}, \"objects\": [", 3.0 * scale);
    const char *sep = "";
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            rs_vec3 C[4];   /* the square's corners (i, j), (i+1, j), (i+1, j+1), (i, j+1) */
            for (int c = 0; c < 4; c++) {
                const int ii = i + (c == 1 || c == 2), jj = j + (c >= 2);
                const double x = (2.0 * ii / n) - 1.0, y = (2.0 * jj / n) - 1.0;
                C[c] = rs_scale(rs_v3(x, y, 0.25 * sin(3.0 * x) * cos(2.0 * y)), scale);
                if (P != NULL) P[(jj * (n + 1)) + ii] = C[c];
            }
            len += (size_t)snprintf(s + len, cap - len,
                                    "%s{\"type\": \"triangle\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, "
                                    "%.17g], [%.17g, %.17g, %.17g]]},{\"type\": \"triangle\", \"vertices\": [[%.17g, "
                                    "%.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]}",
                                    sep, C[0].x, C[0].y, C[0].z, C[1].x, C[1].y, C[1].z, C[2].x, C[2].y, C[2].z, C[0].x,
                                    C[0].y, C[0].z, C[2].x, C[2].y, C[2].z, C[3].x, C[3].y, C[3].z);
            sep = ",";
        }
    for (int k = -1; flat_squares && k <= 1; k += 2)
        for (int q = 0; q < 2; q++) {
            const double z = 0.5 * k * scale, a = (q - 0.5) * scale, b = a + (0.5 * scale);
            len += (size_t)snprintf(s + len, cap - len,
                                    ",{\"type\": \"triangle\", \"vertices\": [[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], "
                                    "[%.17g, %.17g, %.17g]]},{\"type\": \"triangle\", \"vertices\": [[%.17g, %.17g, %.17g], "
                                    "[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]}",
                                    a, a, z, b, a, z, b, b, z, a, a, z, b, b, z, a, b, z);
        }
    snprintf(s + len, cap - len, "]}");
    return s;
}

/* Fans: n triangles sharing one vertex, the shape that OBJ faces of many vertices
 * become (v1, vi, vi+1) and that no plane or octant separates near that vertex.
 * RS_T_FAN_FLAT: the rim vertices on the unit circle in z = 0, the shared vertex one
 * of them (a convex polygon's fan: n slivers from (1, 0, 0)); RS_T_FAN_TILTED: the
 * same in the plane z = 0.3x + 0.2y, out of the axis planes; RS_T_FAN_AROUND: around
 * an inner vertex (0.3, −0.2, 0.1), the rim tilted too. Written to a temporary OBJ
 * and loaded as one mesh; the test fails when that fails. */
enum { RS_T_FAN_FLAT, RS_T_FAN_TILTED, RS_T_FAN_AROUND };

static inline rs_scene *rs_t_fan_scene(int n, int kind)
{
    char obj[] = "/tmp/raystep-fan-XXXXXX";
    const int fd = mkstemp(obj);
    if (fd < 0) fail_msg("mkstemp: cannot make a temporary OBJ");
    FILE *fp = fdopen(fd, "w");
    if (fp == NULL) fail_msg("fdopen %s", obj);
    const double pi = 3.14159265358979323846;
    const int rim = kind == RS_T_FAN_AROUND ? n : n + 2;
    if (kind == RS_T_FAN_AROUND) fprintf(fp, "v 0.3 -0.2 0.1\n");
    for (int i = 0; i < rim; i++) {
        const double a = 2.0 * pi * i / rim, x = cos(a), y = sin(a);
        fprintf(fp, "v %.17g %.17g %.17g\n", x, y, kind == RS_T_FAN_FLAT ? 0.0 : (0.3 * x) + (0.2 * y));
    }
    for (int i = 0; i < n; i++) {
        if (kind == RS_T_FAN_AROUND) fprintf(fp, "f 1 %d %d\n", i + 2, ((i + 1) % n) + 2);
        else fprintf(fp, "f 1 %d %d\n", i + 2, i + 3);
    }
    if (fclose(fp) != 0) fail_msg("writing %s", obj);
    char json[512];
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [0, 0, 5], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}, "
             "\"objects\": [{\"type\": \"mesh\", \"file\": \"%s\"}]}", obj);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(json, "fan.json", NULL, &err);
    remove(obj);
    if (scene == NULL) fail_msg("fan: %s", err.msg);
    if (scene->n_tris != n) fail_msg("fan: %d triangles loaded, %d written", scene->n_tris, n);
    return scene;
}

/* A number from the structure's summary (rs_accel_describe): "references", "nodes",
 * "bytes"... */
static inline double rs_t_describe_num(const rs_accel *accel, const char *key)
{
    rs_trace *tr = rs_trace_create(16);
    rs_step *info = rs_step_obj(rs_trace_header(tr), "accel_info");
    rs_accel_describe(accel, info);
    char *text = rs_trace_print(tr);
    rs_trace_destroy(tr);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    const double v = rs_t_num(cJSON_GetObjectItemCaseSensitive(doc, "accel_info"), key);
    cJSON_Delete(doc);
    return v;
}

#endif
