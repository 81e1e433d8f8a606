/* obj.h: Wavefront OBJ meshes: v, vn and f lines (the rest is ignored).
 * Lesson 13: a triangle mesh, one primitive per face. */
#ifndef RS_OBJ_H
#define RS_OBJ_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "error.h"
#include "vec3.h"

/* A mesh as read: polygons fan-triangulated, indices 0-based and resolved
 * (negative OBJ indices count back from the last vertex defined so far). */
typedef struct rs_obj_mesh {
    rs_vec3 *vertices;            /* v */
    int n_vertices;
    rs_vec3 *normals;             /* vn (as given, not normalised) */
    int n_normals;
    int32_t (*faces)[3];          /* triangles: vertex indices */
    int32_t (*face_normals)[3];   /* per triangle: normal indices, -1 where the face gave none;
                                     NULL when no face names a normal */
    int32_t *face_lines;          /* per triangle: the OBJ line it came from (for messages) */
    int n_faces;
} rs_obj_mesh;

/* Reads an OBJ file. Returns false with err filled (status 1 when it cannot be
 * read, 2 when malformed: "FILE:LINE: message", e.g. a face index out of range,
 * a vertex coordinate that is not a finite number, a truncated line). Free with
 * rs_obj_free, also after a failure. */
bool rs_obj_load(const char *path, rs_obj_mesh *mesh, rs_error *err);

/* Same, from text in memory (`path` only names it in messages). */
bool rs_obj_parse(const char *text, size_t len, const char *path, rs_obj_mesh *mesh, rs_error *err);

void rs_obj_free(rs_obj_mesh *mesh);

#endif
