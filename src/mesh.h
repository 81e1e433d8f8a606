/* mesh.h: a mesh's triangles, as the scene stores them: their smooth normals.
 * Lesson: triangle meshes; smooth shading interpolates the vertex normals. */
#ifndef RS_MESH_H
#define RS_MESH_H

#include "scene.h"

/* The smooth normal of triangle t of the store at the hit is (its barycentric alpha and
 * beta): true with *N unit when its mesh gave vertex normals (and they do not cancel),
 * false when the flat normal applies. */
bool rs_mesh_smooth_normal(const rs_scene *scene, uint32_t t, const rs_isect *is, rs_vec3 *N);

#endif
