/* polygon_int.h: polygon internals shared with the tests: run either inside test.
 * Lesson 12: convex and non-convex polygons. */
#ifndef RS_POLYGON_INT_H
#define RS_POLYGON_INT_H

#include "shape.h"

/* rs_polygon_intersect with the inside test forced: RS_POLYGON_EDGES is only right
 * for convex polygons, RS_POLYGON_CROSSINGS for any simple one. rs_polygon_intersect
 * runs the one rs_polygon_setup chose (p->convex). */
bool rs_polygon_intersect_with(const rs_polygon *p, const rs_ray *ray, rs_polygon_method method, long id,
                               rs_isect *out, rs_trace *tr);

/* The method's name in traces: "edges" or "crossings". */
const char *rs_polygon_method_name(rs_polygon_method method);

#endif
