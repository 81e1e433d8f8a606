/* scene.h: a loaded scene: camera, image, lights, materials, objects and primitives.
 * Lesson: the scene every lecture example is cast into. */
#ifndef RS_SCENE_H
#define RS_SCENE_H

#include <stdbool.h>
#include <stdint.h>
#include "error.h"
#include "vec3.h"
#include "camera.h"
#include "shapes/shape.h"

#define RS_NAME_MAX 64
#define RS_MAX_IMAGE_SIDE 16384           /* pixels per side */
#define RS_MAX_IMAGE_PIXELS (1L << 26)   /* 64 Mpixels: a typo cannot allocate 100 GB */

typedef enum rs_light_type { RS_LIGHT_POINT, RS_LIGHT_DIRECTIONAL } rs_light_type;

typedef struct rs_light {
    rs_light_type type;
    rs_vec3 position;     /* point lights */
    rs_vec3 direction;    /* directional lights: unit, the way the light travels */
    rs_vec3 color;        /* linear RGB */
} rs_light;

typedef struct rs_material {
    char name[RS_NAME_MAX];
    rs_vec3 diffuse;      /* kd */
    rs_vec3 specular;     /* ks */
    double shininess;     /* n, Phong exponent */
} rs_material;

typedef struct rs_object {
    char name[RS_NAME_MAX];   /* "" when the scene gives none */
    rs_shape_type type;
    int material;             /* index into materials */
    int first_prim;           /* its primitives: prims[first_prim .. first_prim + n_prims) */
    int n_prims;
    bool is_mesh;             /* loaded from an OBJ file: one triangle per face */
} rs_object;

/* A primitive, as the accelerators index it: its kind in the top 4 bits and its
 * index (into scene->shapes, or scene->tris for triangles) in the other 28.
 * Four bytes, so that a million mesh triangles stay small. */
typedef uint32_t rs_prim;
#define RS_PRIM_MAX_INDEX ((1u << 28) - 1)
static inline rs_prim rs_prim_make(rs_shape_type kind, uint32_t index) { return ((uint32_t)kind << 28) | index; }
static inline rs_shape_type rs_prim_kind(rs_prim p) { return (rs_shape_type)(p >> 28); }
static inline uint32_t rs_prim_index(rs_prim p) { return p & RS_PRIM_MAX_INDEX; }

/* A triangle of the scene (a "triangle" object or one face of a mesh): vertex
 * indices into scene->vertices and its plane, computed once at load. */
typedef struct rs_tri {
    int32_t v[3];         /* T1, T2, T3 */
    rs_vec3 N;            /* unit normal of (T2 − T1) × (T3 − T1) */
    double d;             /* plane: P·N + d = 0 */
    double area;          /* > 0; 0 (N and d 0 too) for a degenerate mesh face, kept so that
                             faces keep their numbers, which every ray misses (mesh.c) */
} rs_tri;

typedef struct rs_scene {
    char file[256];           /* the scene file, for messages and traces */
    rs_camera camera;
    int width, height;        /* image size in pixels */
    rs_vec3 background;       /* colour of a ray that hits nothing */
    rs_vec3 ambient;          /* ambient light */
    rs_light *lights;
    int n_lights;
    rs_material *materials;   /* materials[0] is "default" */
    int n_materials;
    rs_object *objects;
    int n_objects;
    rs_prim *prims;           /* every primitive the accelerators index, in scene order */
    int *prim_object;         /* prims[k] belongs to objects[prim_object[k]] */
    int n_prims;
    rs_shape *shapes;         /* the primitives that are not triangles */
    int n_shapes;
    rs_tri *tris;             /* every triangle */
    int n_tris;
    rs_vec3 *vertices;        /* triangle corners */
    int n_vertices;
    int32_t (*tri_normals)[3];/* per triangle, indices into normals (-1: none); NULL when no mesh has normals */
    rs_vec3 *normals;         /* vertex normals for smooth shading */
    int n_normals;
    rs_vec3 *poly_vertices;   /* every polygon's vertices, one run per polygon (rs_polygon.T points in) */
    int n_poly_vertices;
} rs_scene;

/* Loads and validates a scene file. Returns NULL and fills err on failure
 * (status 1 when it cannot be read, 2 when it is invalid). Warnings (unknown
 * keys) go to `warnings` when not NULL. Free with rs_scene_destroy. */
rs_scene *rs_scene_load(const char *path, FILE *warnings, rs_error *err);

/* Same, from text already in memory; `path` is only used in messages and for
 * resolving relative file names. */
rs_scene *rs_scene_parse(const char *text, const char *path, FILE *warnings, rs_error *err);

/* Same, from len bytes that may hold a NUL (an error: "unexpected NUL byte"), such as
 * a scene read from standard input; text[len] must be '\0'. */
rs_scene *rs_scene_parse_bytes(const char *text, size_t len, const char *path, FILE *warnings, rs_error *err);

void rs_scene_destroy(rs_scene *scene);

/* The material of primitive k. */
const rs_material *rs_scene_prim_material(const rs_scene *scene, int k);

/* Primitive k as a shape (NULL when it is a triangle). */
static inline const rs_shape *rs_scene_shape(const rs_scene *scene, int k)
{
    const rs_prim p = scene->prims[k];
    return rs_prim_kind(p) == RS_SHAPE_TRIANGLE ? NULL : &scene->shapes[rs_prim_index(p)];
}

/* Triangle t of the store, assembled for the intersection test. */
static inline void rs_scene_tri(const rs_scene *scene, uint32_t t, rs_triangle *out)
{
    const rs_tri *tri = &scene->tris[t];
    out->T[0] = scene->vertices[tri->v[0]];
    out->T[1] = scene->vertices[tri->v[1]];
    out->T[2] = scene->vertices[tri->v[2]];
    out->N = tri->N;
    out->d = tri->d;
    out->area = tri->area;
}

/* The lecture's test of primitive k against the ray (see rs_shape_intersect). */
static inline bool rs_prim_intersect(const rs_scene *scene, int k, const rs_ray *ray, const rs_methods *m,
                                     long object, rs_isect *out, rs_trace *tr)
{
    const rs_prim p = scene->prims[k];
    if (rs_prim_kind(p) == RS_SHAPE_TRIANGLE) {
        rs_triangle tri;
        rs_scene_tri(scene, rs_prim_index(p), &tri);
        return rs_triangle_intersect(&tri, ray, m->triangle, object, out, tr);
    }
    return rs_shape_intersect(&scene->shapes[rs_prim_index(p)], ray, m, object, out, tr);
}

/* The unit normal of primitive k at P (smooth when its mesh has vertex normals),
 * not yet turned toward the ray. */
rs_vec3 rs_prim_normal(const rs_scene *scene, int k, rs_vec3 P, const rs_isect *is);

/* A box holding primitive k (±inf for planes). */
void rs_prim_bounds(const rs_scene *scene, int k, rs_vec3 *min, rs_vec3 *max);

#endif
