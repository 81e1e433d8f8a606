/* shape.c: dispatch on the shape's tag; pitfall notes shared by every primitive.
 * Lesson 08: FindIntersection tries each primitive in turn. */
#include "shape.h"

#include <float.h>
#include <math.h>

static const char *const type_names[RS_SHAPE_COUNT] = {
    [RS_SHAPE_SPHERE] = "sphere",
    [RS_SHAPE_PLANE] = "plane",
    [RS_SHAPE_TRIANGLE] = "triangle",
    [RS_SHAPE_BOX] = "box",
    [RS_SHAPE_CYLINDER] = "cylinder",
    [RS_SHAPE_CONE] = "cone",
    [RS_SHAPE_ELLIPSOID] = "ellipsoid",
    [RS_SHAPE_POLYGON] = "polygon",
};

const char *rs_shape_type_name(rs_shape_type type)
{
    return (type >= 0 && type < RS_SHAPE_COUNT) ? type_names[type] : "unknown";
}

bool rs_shape_intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id,
                        rs_isect *out, rs_trace *tr)
{
    switch (s->type) {
    case RS_SHAPE_SPHERE: return rs_sphere_intersect(&s->u.sphere, ray, m->sphere, id, out, tr);
    case RS_SHAPE_PLANE: return rs_plane_intersect(&s->u.plane, ray, id, out, tr);
    case RS_SHAPE_BOX: return rs_box_intersect(&s->u.box, ray, id, out, tr);
    case RS_SHAPE_CYLINDER: return rs_cylinder_intersect(&s->u.cylinder, ray, id, out, tr);
    case RS_SHAPE_CONE: return rs_cone_intersect(&s->u.cone, ray, id, out, tr);
    case RS_SHAPE_ELLIPSOID: return rs_ellipsoid_intersect(&s->u.ellipsoid, ray, id, out, tr);
    case RS_SHAPE_POLYGON: return rs_polygon_intersect(&s->u.polygon, ray, id, out, tr);
    case RS_SHAPE_TRIANGLE:   /* triangles go through rs_prim_intersect */
    case RS_SHAPE_COUNT: break;
    }
    return false;
}

rs_vec3 rs_shape_normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    switch (s->type) {
    /* N = (P − O) / |P − O| */
    case RS_SHAPE_SPHERE: return rs_normalize(rs_sub(P, s->u.sphere.O));
    case RS_SHAPE_PLANE: return s->u.plane.N;
    case RS_SHAPE_BOX: return rs_box_normal(&s->u.box, is->part);
    case RS_SHAPE_CYLINDER: return rs_cylinder_normal(&s->u.cylinder, P, is->part);
    case RS_SHAPE_CONE: return rs_cone_normal(&s->u.cone, P, is->part);
    case RS_SHAPE_ELLIPSOID: return rs_ellipsoid_normal(&s->u.ellipsoid, P);
    case RS_SHAPE_POLYGON: return s->u.polygon.N;
    case RS_SHAPE_TRIANGLE:
    case RS_SHAPE_COUNT: break;
    }
    return rs_v3(0, 0, 0);
}

void rs_shape_bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    switch (s->type) {
    case RS_SHAPE_SPHERE: {
        const rs_vec3 r = rs_v3(s->u.sphere.r, s->u.sphere.r, s->u.sphere.r);
        *min = rs_sub(s->u.sphere.O, r);
        *max = rs_add(s->u.sphere.O, r);
        return;
    }
    case RS_SHAPE_BOX:
        *min = s->u.box.min;
        *max = s->u.box.max;
        return;
    case RS_SHAPE_CYLINDER: rs_cylinder_bounds(&s->u.cylinder, min, max); return;
    case RS_SHAPE_CONE: rs_cone_bounds(&s->u.cone, min, max); return;
    case RS_SHAPE_ELLIPSOID:
        *min = rs_sub(s->u.ellipsoid.C, s->u.ellipsoid.R);
        *max = rs_add(s->u.ellipsoid.C, s->u.ellipsoid.R);
        return;
    case RS_SHAPE_POLYGON: rs_polygon_bounds(&s->u.polygon, min, max); return;
    case RS_SHAPE_TRIANGLE:
    case RS_SHAPE_PLANE:
    case RS_SHAPE_COUNT:
        break;
    }
    *min = rs_v3(-INFINITY, -INFINITY, -INFINITY);
    *max = rs_v3(INFINITY, INFINITY, INFINITY);
}

void rs_note_direction(rs_step *s, const rs_ray *ray)
{
    const double a = rs_dot(ray->V, ray->V);
    if (fabs(a - 1.0) > 1e-12)
        rs_step_note(s, "ray.not_unit",
                     "V·V = %.17g ≠ 1: the lecture's formulas assume a unit direction "
                     "(a = 1); raystep divides by a (or |V|) so t stays a parameter along V.", a);
}

void rs_note_self_hit(rs_step *s, const char *name, double t)
{
    if (fabs(t) <= RS_T_EPS)
        rs_step_note(s, "ray.self_hit",
                     "%s = %.3g ≈ 0: the ray starts on this surface and meets it again through "
                     "rounding; roots with t ≤ ε = %g are passed over, or the surface would shadow itself.",
                     name, t, RS_T_EPS);
}

void rs_note_grazing(rs_step *s, double discriminant, double b)
{
    if (b != 0.0 && fabs(discriminant) <= 1e-6 * (b * b))
        rs_step_note(s, "quadric.grazing",
                     "discriminant = %.6g ≈ 0 next to b² = %.6g: the ray grazes the surface and its two roots "
                     "(nearly) coincide; rounding alone decides between a hit and a miss here, on the outline.",
                     discriminant, b * b);
}

void rs_note_parallel(rs_step *st, double VdotN, const rs_ray *ray, const char *what)
{
    if (VdotN == 0.0)
        rs_step_note(st, "plane.parallel", "V·N = 0: the ray is parallel to the %s's plane and cannot cross it.", what);
    else
        rs_step_note(st, "plane.edge_on",
                     "V·N = %.3g, within the rounding of the %s's normal (4ε|V| = %.3g): the ray runs along the "
                     "plane as far as the numbers can tell, and the t where it would cross is rounding. The %s is "
                     "seen edge-on, with no area: taken as parallel, a miss.",
                     VdotN, what, (4.0 * DBL_EPSILON) * rs_length(ray->V), what);
}

void rs_note_cancellation(rs_step *st, double a, double b, double c, double discriminant)
{
    const double as_written = (b * b) - (4.0 * a * c);
    if (fabs(as_written - discriminant) > 1e-9 * fmax(b * b, fabs(4.0 * a * c)))
        rs_step_note(st, "quadric.cancellation",
                     "b² − 4ac computed as written gives %.6g, not %.6g: b² = %.6g and 4ac = %.6g agree in nearly "
                     "all their digits (the eye is far from the surface), so their difference is mostly rounding. "
                     "raystep computes the same discriminant as 4a(r² − d²), with d the distance from the centre "
                     "to the ray's line, which keeps the digits that matter.",
                     as_written, discriminant, b * b, 4.0 * a * c);
}

_Static_assert(sizeof(rs_shape) <= 96, "rs_shape must stay small: the accelerators copy and index it");
