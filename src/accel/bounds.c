/* bounds.c: bounding volumes: one per object, hits sorted front to back, early termination.
 * Lesson 14: "check the simpler shape first; if the ray misses the bounding volume it
 * misses its content; if a closer hit is already known, skip the whole content":
 *     sort the volumes hit by bv_t; for each: if (min_t < bv_t[i]) break; search it. */
#include "accel_int.h"

#include <float.h>

#include <stdlib.h>
#include <string.h>

/* Volumes are sorted in batches of this many, on the stack: the per-ray path never
 * allocates. A scene with more objects is searched batch after batch, still exactly. */
#define RS_BOUNDS_BATCH 512

typedef enum volume_kind { VOLUME_BOX, VOLUME_SPHERE, VOLUME_UNBOUNDED } volume_kind;

typedef struct volume {
    volume_kind kind;
    rs_vec3 lo, hi;       /* box (padded) */
    rs_vec3 O;            /* sphere centre */
    double r;             /* sphere radius (padded) */
} volume;

struct rs_bounds_accel {
    volume *volumes;      /* one per object */
    int n;
};

static const char *volume_name(volume_kind k)
{
    return k == VOLUME_BOX ? "box" : k == VOLUME_SPHERE ? "sphere" : "unbounded";
}

/* The tighter of the object's box and a sphere around it. */
static volume make_volume(const rs_scene *scene, const rs_object *obj)
{
    volume v;
    memset(&v, 0, sizeof v);
    rs_vec3 lo = rs_v3(INFINITY, INFINITY, INFINITY), hi = rs_neg(lo);
    for (int k = obj->first_prim; k < obj->first_prim + obj->n_prims; k++) {
        rs_vec3 a, b;
        rs_prim_bounds(scene, k, &a, &b);
        lo = rs_vmin(lo, a);
        hi = rs_vmax(hi, b);
    }
    if (!rs_vfinite(lo) || !rs_vfinite(hi)) {
        v.kind = VOLUME_UNBOUNDED;
        return v;
    }
    /* A sphere object is its own bounding sphere; for triangles (and meshes) the
     * sphere about the box centre reaching the farthest vertex; otherwise the
     * sphere through the box corners. */
    const rs_vec3 centre = rs_scale(rs_add(lo, hi), 0.5);
    double r;
    const rs_shape *shape = obj->n_prims == 1 ? rs_scene_shape(scene, obj->first_prim) : NULL;
    rs_vec3 O = centre;
    if (shape != NULL && shape->type == RS_SHAPE_SPHERE) {
        O = shape->u.sphere.O;
        r = shape->u.sphere.r;
    } else if (obj->type == RS_SHAPE_TRIANGLE || shape == NULL) {
        double r2 = 0.0;
        for (int k = obj->first_prim; k < obj->first_prim + obj->n_prims; k++) {
            const rs_prim p = scene->prims[k];
            if (rs_prim_kind(p) != RS_SHAPE_TRIANGLE) continue;
            const rs_tri *t = &scene->tris[rs_prim_index(p)];
            for (int c = 0; c < 3; c++) r2 = fmax(r2, rs_length2(rs_sub(scene->vertices[t->v[c]], centre)));
        }
        r = sqrt(r2);
    } else {
        r = 0.5 * rs_length(rs_sub(hi, lo));
    }
    const rs_vec3 ext = rs_sub(hi, lo);
    const double box_volume = ext.x * ext.y * ext.z;
    const double sphere_volume = (4.0 / 3.0) * 3.14159265358979323846 * r * r * r;
    if (sphere_volume < box_volume) {
        v.kind = VOLUME_SPHERE;
        v.O = O;
        v.r = (r * (1.0 + 1e-9)) + (1e-12 * fmax(rs_length(O), 1.0));
    } else {
        v.kind = VOLUME_BOX;
        rs_pad_box(&lo, &hi);
    }
    v.lo = lo;
    v.hi = hi;
    return v;
}

rs_bounds_accel *rs_bounds_build(const rs_scene *scene, rs_error *err)
{
    rs_bounds_accel *b = calloc(1, sizeof *b);
    if (b != NULL) b->volumes = calloc((size_t)(scene->n_objects > 0 ? scene->n_objects : 1), sizeof *b->volumes);
    if (b == NULL || b->volumes == NULL) {
        rs_bounds_destroy(b);
        rs_error_set(err, 1, NULL, NULL, "out of memory building the bounding volumes");
        return NULL;
    }
    b->n = scene->n_objects;
    for (int k = 0; k < b->n; k++) b->volumes[k] = make_volume(scene, &scene->objects[k]);
    return b;
}

void rs_bounds_destroy(rs_bounds_accel *b)
{
    if (b == NULL) return;
    free(b->volumes);
    free(b);
}

/* The parameter where the ray enters volume v (0 when it starts inside), or false
 * when it misses. bv_t never exceeds the t of anything inside the volume. */
static bool volume_entry(const volume *v, const rs_ray *ray, rs_vec3 inv, double *bv_t)
{
    if (v->kind == VOLUME_UNBOUNDED) {
        *bv_t = 0.0;
        return true;
    }
    if (v->kind == VOLUME_BOX) {
        double t_out;
        return rs_ray_box(ray->P0, inv, v->lo, v->hi, bv_t, &t_out);
    }
    /* The sphere's geometric test along V/|V|, converted back to t along V. */
    const double len = rs_length(ray->V);
    const rs_vec3 Vn = rs_scale(ray->V, 1.0 / len);
    const rs_vec3 L = rs_sub(v->O, ray->P0);
    const double t_ca = rs_dot(L, Vn);
    const double LL = rs_dot(L, L);
    const double d2 = LL - (t_ca * t_ca);
    const double r2 = v->r * v->r;
    /* d2 is a difference of two numbers near |L|²: from far away (|L| ≫ r) its
     * rounding, err below (a few ulps of |L|², with room), dwarfs r², and the test
     * would cull a sphere the ray passes through. Culled only beyond that rounding;
     * the entry is taken at most at its lowest value within it (slack: t_ca's). */
    const double err = 16.0 * DBL_EPSILON * LL, slack = 8.0 * DBL_EPSILON * sqrt(LL);
    if (d2 - err > r2) return false;
    const double t_hc_hi = sqrt(r2 - d2 + err);
    if (t_ca + t_hc_hi + slack < 0.0) return false;
    const double lowest = (t_ca - t_hc_hi - slack) / len;
    /* The lecture's entry, kept when it is already at or below the lowest value (as
     * it is but for grazing or far rays), so that the traces show the usual number. */
    const double t_hc = sqrt(fmax(0.0, r2 - d2));
    const double usual = fmax(0.0, (t_ca - t_hc) / len) * (1.0 - 1e-12);
    *bv_t = usual <= lowest ? usual : fmax(0.0, lowest) * (1.0 - 1e-12);
    return true;
}

typedef struct candidate {
    double bv_t;
    int object;
} candidate;

/* Front to back; equal bv_t in object order, so the search order is deterministic. */
static int by_bv_t(const void *pa, const void *pb)
{
    const candidate *a = pa, *b = pb;
    if (a->bv_t < b->bv_t) return -1;
    if (a->bv_t > b->bv_t) return 1;
    return (a->object > b->object) - (a->object < b->object);
}

static RS_COLD void record_volume(rs_trace *tr, const volume *v, int object, bool hit, double bv_t)
{
    rs_step *s = rs_trace_step(tr, "bounds.test");
    rs_step_int(s, "object", object);
    rs_step_str(s, "volume", volume_name(v->kind));
    if (v->kind == VOLUME_SPHERE) {
        rs_step_vec(s, "center", v->O);
        rs_step_num(s, "radius", v->r);
    } else if (v->kind == VOLUME_BOX) {
        rs_step_vec(s, "min", v->lo);
        rs_step_vec(s, "max", v->hi);
    }
    if (hit) rs_step_num(s, "bv_t", bv_t);
    else rs_step_null(s, "bv_t");
    rs_step_bool(s, "hit", hit);
}

static RS_COLD void record_sorted(rs_trace *tr, const candidate *c, int n)
{
    rs_step *s = rs_trace_step(tr, "bounds.sort");
    long order[RS_BOUNDS_BATCH];
    double bv_t[RS_BOUNDS_BATCH];
    for (int k = 0; k < n; k++) {
        order[k] = c[k].object;
        bv_t[k] = c[k].bv_t;
    }
    rs_step_ints(s, "order", order, n);
    rs_step_nums(s, "bv_t", bv_t, n);
}

static RS_COLD rs_step *record_visit(rs_trace *tr, const candidate *c, double min_t, bool stop)
{
    rs_step *s = stop ? rs_trace_step(tr, "bounds.visit") : rs_trace_open(tr, "bounds.visit");
    rs_step_int(s, "object", c->object);
    rs_step_num(s, "bv_t", c->bv_t);
    rs_step_num(s, "min_t", min_t);
    rs_step_str(s, "decision", stop ? "break" : "search");
    return s;
}

/* Tests the volumes of objects [first, first + count), sorts the ones hit, and
 * searches them front to back until min_t < bv_t. */
RS_TWIN void search_batch(const rs_accel *accel, int first, int count, const rs_ray *ray, rs_vec3 inv,
                          const rs_methods *m, rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    const rs_scene *scene = accel->scene;
    const rs_bounds_accel *b = accel->bounds;
    candidate c[RS_BOUNDS_BATCH];
    int n = 0;
    for (int k = first; k < first + count; k++) {
        double bv_t = 0.0;
        if (stats != NULL) stats->node_visits++;
        const bool entered = volume_entry(&b->volumes[k], ray, inv, &bv_t);
        if (RS_TRACING(tr)) record_volume(tr, &b->volumes[k], k, entered, bv_t);
        if (entered) {
            c[n].bv_t = bv_t;
            c[n].object = k;
            n++;
        }
    }
    qsort(c, (size_t)n, sizeof *c, by_bv_t);
    if (RS_TRACING(tr)) record_sorted(tr, c, n);
    for (int i = 0; i < n; i++) {
        /* The lecture's "if (min_t < bv_t[i]) break;" (with the tie margin). */
        const bool stop = rs_beyond_min_t(c[i].bv_t, hit->t);
        if (RS_TRACING(tr)) record_visit(tr, &c[i], hit->t, stop);
        if (stop) break;
        const rs_object *obj = &scene->objects[c[i].object];
        for (int k = obj->first_prim; k < obj->first_prim + obj->n_prims; k++)
            rs_accel_try_prim(scene, k, ray, m, hit, stats, tr);
        if (RS_TRACING(tr)) rs_trace_close(tr);
    }
}

RS_TWIN bool bounds_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                              rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    const rs_vec3 inv = rs_inverse_dir(ray->V);
    const int n = accel->bounds->n;
    for (int first = 0; first < n; first += RS_BOUNDS_BATCH)
        search_batch(accel, first, n - first < RS_BOUNDS_BATCH ? n - first : RS_BOUNDS_BATCH, ray, inv, m, hit,
                     stats, tr);
    return hit->prim >= 0;
}

static RS_COLD bool traced(const rs_accel *accel, const rs_ray *ray, const rs_methods *m, rs_hit *hit,
                           rs_stats *stats, rs_trace *tr)
{
    return bounds_intersect(accel, ray, m, hit, stats, tr);
}

bool rs_bounds_intersect(const rs_accel *accel, const rs_ray *ray, const rs_methods *m,
                         rs_hit *hit, rs_stats *stats, rs_trace *tr)
{
    if (RS_TRACING(tr)) return traced(accel, ray, m, hit, stats, tr);
    return bounds_intersect(accel, ray, m, hit, stats, NULL);
}

void rs_bounds_describe(const rs_bounds_accel *b, rs_step *out)
{
    int spheres = 0, boxes = 0, unbounded = 0;
    for (int k = 0; k < b->n; k++) {
        spheres += b->volumes[k].kind == VOLUME_SPHERE;
        boxes += b->volumes[k].kind == VOLUME_BOX;
        unbounded += b->volumes[k].kind == VOLUME_UNBOUNDED;
    }
    rs_step_int(out, "volumes", b->n);
    rs_step_int(out, "spheres", spheres);
    rs_step_int(out, "boxes", boxes);
    rs_step_int(out, "unbounded", unbounded);
}
