/* kind.h: the table of kinds: for each "type" of a scene's object, the file that reads
 * it, tests a ray against it, gives its normal, its bounds and its trace description.
 * Adding a primitive is one file shapes/X.c that defines rs_kind_X, one row in
 * rs_shape_kinds (shape.c) and one rs_shape_type (shape.h).
 * Lesson 08: FindIntersection tries each primitive in turn, whatever its kind. */
#ifndef RS_KIND_H
#define RS_KIND_H

#include "../scene.h"
#include "../scene_json.h"

typedef struct rs_shape_kind {
    const char *name;            /* the scene's "type", and the trace's */
    rs_shape_type type;          /* its tag (RS_SHAPE_TRIANGLE for a mesh) */
    const char *const *keys;     /* the keys its objects may have, for unknown-key warnings */
    int n_keys;
    /* Reads and validates object o (the loader's path is at it) and adds its primitives
     * to the scene (rs_scene_add_shape, rs_scene_add_triangle), owned by `object`. */
    bool (*load)(rs_loader *ld, const rs_json *o, rs_scene *scene, int object);
    /* rs_shape_intersect, rs_shape_normal and rs_shape_bounds for this kind; NULL for
     * triangles, which live in the scene's triangle store (rs_prim_intersect). */
    bool (*intersect)(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id, rs_isect *out,
                      rs_trace *tr);
    rs_vec3 (*normal)(const rs_shape *s, rs_vec3 P, const rs_isect *is);
    void (*bounds)(const rs_shape *s, rs_vec3 *min, rs_vec3 *max);
    /* Adds primitive k's resolved fields (the header's "objects" entry) to o. */
    void (*describe)(rs_step *o, const rs_scene *scene, int k);
} rs_shape_kind;

/* Every kind, indexed by its tag (shape.c). */
extern const rs_shape_kind *const rs_shape_kinds[RS_SHAPE_COUNT];

/* The kind of that name, NULL when none ("mesh" is not a shape: rs_mesh_kind). */
const rs_shape_kind *rs_shape_kind_named(const char *name);

extern const rs_shape_kind rs_kind_sphere, rs_kind_plane, rs_kind_triangle, rs_kind_box, rs_kind_cylinder,
    rs_kind_cone, rs_kind_ellipsoid, rs_kind_polygon, rs_kind_disc;
/* A mesh: triangles from an OBJ file (mesh.c); only name, type, keys and load. */
extern const rs_shape_kind rs_mesh_kind;

/* What a kind's loader calls to add itself to the scene (scene.c): a primitive of the
 * scene's list, a triangle to the triangle store (false, with the error, when
 * degenerate), an analytic shape to scene->shapes. */
bool rs_scene_add_prim(rs_loader *ld, rs_scene *scene, rs_prim p, int object);
bool rs_scene_add_triangle(rs_loader *ld, rs_scene *scene, const rs_vec3 T[3], int object);
bool rs_scene_add_shape(rs_loader *ld, rs_scene *scene, const rs_shape *shape, int object);

#endif
