/* prim.c: what every primitive offers whatever its kind: normal, bounds, material.
 * Lesson 08: the closest-hit loop sees the scene as one list of primitives. */
#include "scene.h"
#include "mesh.h"

#include <assert.h>

rs_vec3 rs_prim_normal(const rs_scene *scene, int k, rs_vec3 P, const rs_isect *is)
{
    const rs_prim p = scene->prims[k];
    if (rs_prim_kind(p) != RS_SHAPE_TRIANGLE) return rs_shape_normal(&scene->shapes[rs_prim_index(p)], P, is);
    const uint32_t t = rs_prim_index(p);
    rs_vec3 N;
    return rs_mesh_smooth_normal(scene, t, is, &N) ? N : scene->tris[t].N;
}

void rs_prim_bounds(const rs_scene *scene, int k, rs_vec3 *min, rs_vec3 *max)
{
    const rs_prim p = scene->prims[k];
    if (rs_prim_kind(p) != RS_SHAPE_TRIANGLE) {
        rs_shape_bounds(&scene->shapes[rs_prim_index(p)], min, max);
        return;
    }
    const rs_tri *tri = &scene->tris[rs_prim_index(p)];
    const rs_vec3 A = scene->vertices[tri->v[0]], B = scene->vertices[tri->v[1]], C = scene->vertices[tri->v[2]];
    *min = rs_vmin(A, rs_vmin(B, C));
    *max = rs_vmax(A, rs_vmax(B, C));
}
