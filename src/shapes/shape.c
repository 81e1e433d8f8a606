/* shape.c: the table of kinds and the dispatch on a shape's tag through it; pitfall
 * notes shared by every primitive.
 * Lesson 08: FindIntersection tries each primitive in turn. */
#include "shape.h"
#include "kind.h"

#include <float.h>
#include <math.h>
#include <string.h>

const rs_shape_kind *const rs_shape_kinds[RS_SHAPE_COUNT] = {
    [RS_SHAPE_SPHERE] = &rs_kind_sphere,
    [RS_SHAPE_PLANE] = &rs_kind_plane,
    [RS_SHAPE_TRIANGLE] = &rs_kind_triangle,
    [RS_SHAPE_BOX] = &rs_kind_box,
    [RS_SHAPE_CYLINDER] = &rs_kind_cylinder,
    [RS_SHAPE_CONE] = &rs_kind_cone,
    [RS_SHAPE_ELLIPSOID] = &rs_kind_ellipsoid,
    [RS_SHAPE_POLYGON] = &rs_kind_polygon,
    [RS_SHAPE_DISC] = &rs_kind_disc,
};

const rs_shape_kind *rs_shape_kind_named(const char *name)
{
    for (int k = 0; k < RS_SHAPE_COUNT; k++)
        if (strcmp(name, rs_shape_kinds[k]->name) == 0) return rs_shape_kinds[k];
    return NULL;
}

const char *rs_shape_type_name(rs_shape_type type)
{
    return (type >= 0 && type < RS_SHAPE_COUNT) ? rs_shape_kinds[type]->name : "unknown";
}

bool rs_shape_intersect(const rs_shape *s, const rs_ray *ray, const rs_methods *m, long id,
                        rs_isect *out, rs_trace *tr)
{
    /* Triangles have no intersect here: they go through rs_prim_intersect. */
    const rs_shape_kind *kind = rs_shape_kinds[s->type];
    return kind->intersect != NULL && kind->intersect(s, ray, m, id, out, tr);
}

rs_vec3 rs_shape_normal(const rs_shape *s, rs_vec3 P, const rs_isect *is)
{
    const rs_shape_kind *kind = rs_shape_kinds[s->type];
    return kind->normal != NULL ? kind->normal(s, P, is) : rs_v3(0, 0, 0);
}

void rs_shape_bounds(const rs_shape *s, rs_vec3 *min, rs_vec3 *max)
{
    const rs_shape_kind *kind = rs_shape_kinds[s->type];
    if (kind->bounds != NULL) {
        kind->bounds(s, min, max);
        return;
    }
    *min = rs_v3(-INFINITY, -INFINITY, -INFINITY);
    *max = rs_v3(INFINITY, INFINITY, INFINITY);
}

void rs_note_direction(rs_step *s, const rs_ray *ray)
{
    const double a = rs_dot(ray->V, ray->V);
    if (fabs(a - 1.0) > 1e-12)
        rs_note_num(rs_step_note(s, "ray.not_unit",
                                 "V·V = %.17g ≠ 1: the lecture's formulas assume a unit direction "
                                 "(a = 1); raystep divides by a (or |V|) so t stays a parameter along V.", a),
                    "VdotV", a);
}

void rs_note_self_hit(rs_step *s, const char *root, double t)
{
    /* The root's code goes in the note's values, its English name in the text. */
    const char *name = strcmp(root, "t_entry") == 0 ? "t (entry)" : strcmp(root, "t_top") == 0 ? "t (top cap)"
                     : strcmp(root, "t_base") == 0 ? "t (base cap)" : root;
    if (fabs(t) <= RS_T_EPS) {
        rs_step *note = rs_step_note(s, "ray.self_hit",
                                     "%s = %.3g ≈ 0: the ray starts on this surface and meets it again through "
                                     "rounding; roots with t ≤ ε = %g are passed over, or the surface would "
                                     "shadow itself.", name, t, RS_T_EPS);
        rs_note_str(note, "case", "passed_over");
        rs_note_str(note, "root", root);
        rs_note_num(note, "t", t);
        rs_note_num(note, "epsilon", RS_T_EPS);
    }
}

void rs_note_grazing(rs_step *s, double discriminant, double b)
{
    if (b != 0.0 && fabs(discriminant) <= 1e-6 * (b * b)) {
        rs_step *note = rs_step_note(s, "quadric.grazing",
                                     "discriminant = %.6g ≈ 0 next to b² = %.6g: the ray grazes the surface and its "
                                     "two roots (nearly) coincide; rounding alone decides between a hit and a miss "
                                     "here, on the outline.", discriminant, b * b);
        rs_note_num(note, "discriminant", discriminant);
        rs_note_num(note, "b2", b * b);
    }
}

void rs_note_parallel(rs_step *st, double VdotN, const rs_ray *ray, const char *what)
{
    if (VdotN == 0.0) {
        rs_step *note = rs_step_note(st, "plane.parallel",
                                     "V·N = 0: the ray is parallel to the %s's plane and cannot cross it.", what);
        rs_note_str(note, "case", "shape");
        rs_note_str(note, "what", what);
    } else {
        const double tolerance = (4.0 * DBL_EPSILON) * rs_length(ray->V);
        rs_step *note = rs_step_note(st, "plane.edge_on",
                                     "V·N = %.3g, within the rounding of the %s's normal (4ε|V| = %.3g): the ray runs "
                                     "along the plane as far as the numbers can tell, and the t where it would cross "
                                     "is rounding. The %s is seen edge-on, with no area: taken as parallel, a miss.",
                                     VdotN, what, tolerance, what);
        rs_note_num(note, "VdotN", VdotN);
        rs_note_str(note, "what", what);
        rs_note_num(note, "tolerance", tolerance);
    }
}

void rs_note_cancellation(rs_step *st, double a, double b, double c, double discriminant)
{
    const double as_written = (b * b) - (4.0 * a * c);
    if (fabs(as_written - discriminant) > 1e-9 * fmax(b * b, fabs(4.0 * a * c))) {
        rs_step *note = rs_step_note(st, "quadric.cancellation",
                                     "b² − 4ac computed as written gives %.6g, not %.6g: b² = %.6g and 4ac = %.6g agree "
                                     "in nearly all their digits (the eye is far from the surface), so their difference "
                                     "is mostly rounding. raystep computes the same discriminant as 4a(r² − d²), with d "
                                     "the distance from the centre to the ray's line, which keeps the digits that matter.",
                                     as_written, discriminant, b * b, 4.0 * a * c);
        rs_note_num(note, "as_written", as_written);
        rs_note_num(note, "discriminant", discriminant);
        rs_note_num(note, "b2", b * b);
        rs_note_num(note, "four_ac", 4.0 * a * c);
    }
}

_Static_assert(sizeof(rs_shape) <= 96, "rs_shape must stay small: the accelerators copy and index it");
