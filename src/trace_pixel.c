/* trace_pixel.c: one pixel's trace document, header to footer (see trace_pixel.h).
 * Lesson 01: the ray through the pixel, its closest hit and its colour, recorded. */
#include "trace_pixel.h"

#include <string.h>

#include "trace.h"
#include "trace_scene.h"

/* The CLI's own message for a pixel off the image, so that serve says the same. */
static bool pixel_inside(const rs_render_options *opt, int i, int j, rs_error *err)
{
    if (i >= 0 && j >= 0 && i < opt->width && j < opt->height) return true;
    rs_error_set(err, 2, NULL, NULL, "--pixel %d,%d is outside the %dx%d image", i, j, opt->width, opt->height);
    return false;
}

/* Prints and destroys tr. */
static char *finish(rs_trace *tr, rs_error *err)
{
    char *text = rs_trace_finish(tr);
    if (text == NULL) rs_error_set(err, 1, NULL, NULL, "out of memory printing the trace");
    return text;
}

static void put_stats(rs_step *st, const rs_stats *stats)
{
    rs_step_int(st, "rays", (long)stats->rays);
    rs_step_int(st, "primitive_tests", (long)stats->prim_tests);
    rs_step_int(st, "node_visits", (long)stats->node_visits);
}

char *rs_trace_pixel(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
                     const char *scene_name, int i, int j, long max_steps, rs_error *err)
{
    if (!pixel_inside(opt, i, j, err)) return NULL;
    rs_trace *tr = rs_trace_create(max_steps);
    if (tr == NULL) {
        rs_error_set(err, 1, NULL, NULL, "out of memory");
        return NULL;
    }
    rs_trace_describe_run(tr, scene_name, scene, opt, rs_accel_get_kind(accel), i, j);
    rs_accel_describe(accel, rs_step_obj(rs_trace_header(tr), "accel_info"));
    rs_sample first;
    rs_stats stats = {0};
    const rs_vec3 color = rs_render_pixel(scene, accel, opt, i, j, &first, &stats, tr);
    rs_trace_describe_hit(tr, &first, color);
    put_stats(rs_step_obj(rs_trace_footer(tr), "stats"), &stats);
    return finish(tr, err);
}

/* Each run is an accel.run step holding that accelerator's camera ray, closest hit and
 * shading; the document's own steps before and "hit" after are those of list, the
 * reference. A run whose hit or colour is not list's, bit for bit, is recorded in
 * "errors". */
char *rs_trace_pixel_all(const rs_scene *scene, rs_accel *const accels[RS_ACCEL_COUNT],
                         const rs_render_options *opt, const char *scene_name, int i, int j, long max_steps,
                         bool *agree, FILE *warnings, rs_error *err)
{
    if (!pixel_inside(opt, i, j, err)) return NULL;
    rs_trace *tr = rs_trace_create(max_steps);
    if (tr == NULL) {
        rs_error_set(err, 1, NULL, NULL, "out of memory");
        return NULL;
    }
    rs_trace_describe_run_named(tr, scene_name, scene, opt, "all", i, j);
    rs_step *info = rs_step_obj(rs_trace_header(tr), "accel_info");
    rs_step_str(info, "kind", "all");
    rs_step_int(info, "runs", RS_ACCEL_COUNT);
    rs_sample ref;
    memset(&ref, 0, sizeof ref);
    rs_vec3 ref_color = rs_v3(0, 0, 0);
    *agree = true;
    for (int k = 0; k < RS_ACCEL_COUNT; k++) {
        const char *name = rs_accel_kind_name((rs_accel_kind)k);
        rs_step *run = rs_trace_open(tr, "accel.run");
        rs_step_str(run, "accel", name);
        rs_accel_describe(accels[k], rs_step_obj(run, "accel_info"));
        rs_sample first;
        rs_stats stats = {0};
        const rs_vec3 color = rs_render_pixel(scene, accels[k], opt, i, j, &first, &stats, tr);
        rs_trace_close(tr);
        if (k == 0) {
            ref = first;
            ref_color = color;
        }
        const bool same = first.hit.prim == ref.hit.prim && memcmp(&first.hit.t, &ref.hit.t, sizeof ref.hit.t) == 0 &&
                          memcmp(&color, &ref_color, sizeof color) == 0;
        if (first.hit.prim >= 0) {
            rs_step_int(run, "prim", first.hit.prim);
            rs_step_int(run, "object", first.hit.object);
            rs_step_num(run, "t", first.hit.t);
        } else {
            rs_step_null(run, "prim");
            rs_step_null(run, "object");
            rs_step_null(run, "t");
        }
        rs_step_vec(run, "color", color);
        put_stats(run, &stats);
        rs_step_bool(run, "agrees", same);
        rs_step *r = rs_step_push(rs_trace_footer(tr), "runs");
        rs_step_str(r, "accel", name);
        rs_step_int(r, "step", rs_step_id(run));
        if (first.hit.prim >= 0) rs_step_int(r, "prim", first.hit.prim);
        else rs_step_null(r, "prim");
        if (first.hit.prim >= 0) rs_step_num(r, "t", first.hit.t);
        else rs_step_null(r, "t");
        rs_step_vec(r, "color", color);
        put_stats(r, &stats);
        rs_step_bool(r, "agrees", same);
        if (!same) {
            *agree = false;
            rs_step *e = rs_step_push(rs_trace_footer(tr), "errors");
            rs_step_str(e, "accel", name);
            rs_step_str(e, "message", "the hit or the colour differs from list's");
            if (warnings != NULL)
                fprintf(warnings,
                        "raystep: --accel all: %s disagrees with list on pixel %d,%d (prim %d t %.17g, list prim %d t %.17g)\n",
                        name, i, j, first.hit.prim, first.hit.t, ref.hit.prim, ref.hit.t);
        }
    }
    rs_trace_describe_hit(tr, &ref, ref_color);
    rs_step_bool(rs_trace_footer(tr), "agree", *agree);
    return finish(tr, err);
}

char *rs_trace_locate(const rs_scene *scene, const rs_accel *accel, const char *scene_name, rs_vec3 point,
                      long max_steps, rs_error *err)
{
    rs_trace *tr = rs_trace_create(max_steps);
    if (tr == NULL) {
        rs_error_set(err, 1, NULL, NULL, "out of memory");
        return NULL;
    }
    rs_step *h = rs_trace_header(tr);
    rs_trace_describe_format(tr);
    rs_step_str(h, "scene", scene_name);
    rs_step_str(h, "mode", "locate");
    rs_step_vec(h, "point", point);
    rs_step_str(h, "accel", rs_accel_kind_name(rs_accel_get_kind(accel)));
    rs_trace_describe_scene(tr, scene);
    rs_accel_describe(accel, rs_step_obj(h, "accel_info"));
    if (rs_accel_locate(accel, point, rs_step_obj(rs_trace_footer(tr), "cell"), tr, err) == -2) {
        rs_trace_destroy(tr);
        return NULL;
    }
    return finish(tr, err);
}
