/* serve_query.c: a request's query parameters to render and trace options, with the
 * command line's own messages, so that /api/trace?accel=bvhh says what
 * `raystep trace --accel bvhh` says.
 * Lesson: none. */
#include "serve_int.h"

#include <string.h>

#include "cli_int.h"
#include "suggest.h"
#include "trace.h"

static const char *const known[] = {"pixel",       "size",         "accel",       "grid-res",  "bsp-planes",
                                    "octree-depth", "octree-leaf", "sphere",      "triangle",  "spp",
                                    "max-steps",   "heatmap-max",  "lesson"};
enum { N_KNOWN = (int)(sizeof known / sizeof known[0]) };

static bool bad(rs_error *err, const char *fmt, const char *v)
{
    rs_error_set(err, 2, NULL, NULL, fmt, v);
    return false;
}

static bool take(rs_serve_query *q, const char *k, const char *v, bool allow_all, rs_error *err)
{
    long x, y;
    if (strcmp(k, "pixel") == 0) {
        if (!rs_cli_parse_pair(v, ',', 0, RS_MAX_IMAGE_SIDE, &x, &y))
            return bad(err, "--pixel wants I,J (two whole numbers), got '%s'", v);
        q->have_pixel = true;
        q->pixel_i = (int)x;
        q->pixel_j = (int)y;
    } else if (strcmp(k, "size") == 0) {
        if (!rs_cli_parse_pair(v, 'x', 1, RS_MAX_IMAGE_SIDE, &x, &y) || x * y > RS_MAX_IMAGE_PIXELS)
            return bad(err, "--size wants WxH with each side from 1 to 16384 and at most 64 Mpixels, got '%s'", v);
        q->width = (int)x;
        q->height = (int)y;
    } else if (strcmp(k, "accel") == 0) {
        q->accel_all = allow_all && strcmp(v, "all") == 0;
        if (!q->accel_all && !rs_accel_kind_parse(v, &q->accel))
            return bad(err, "--accel wants list, bounds, bvh, grid, octree or bsp, got '%s'", v);
    } else if (strcmp(k, "grid-res") == 0) {
        long n[3];
        if (!rs_cli_parse_triple(v, 1, 65536, n))
            return bad(err, "--grid-res wants NX,NY,NZ (three whole numbers from 1 to 65536), got '%s'", v);
        for (int a = 0; a < 3; a++) q->accel_opt.grid_res[a] = (int)n[a];
    } else if (strcmp(k, "bsp-planes") == 0) {
        if (strcmp(v, "axis") == 0) q->accel_opt.bsp_planes = RS_BSP_AXIS;
        else if (strcmp(v, "auto") == 0) q->accel_opt.bsp_planes = RS_BSP_AUTO;
        else return bad(err, "--bsp-planes wants axis or auto, got '%s'", v);
    } else if (strcmp(k, "octree-depth") == 0) {
        if (!rs_cli_parse_long(v, 1, 16, &x)) return bad(err, "--octree-depth wants a number from 1 to 16, got '%s'", v);
        q->accel_opt.octree_max_depth = (int)x;
    } else if (strcmp(k, "octree-leaf") == 0) {
        if (!rs_cli_parse_long(v, 1, 1000000, &x))
            return bad(err, "--octree-leaf wants a number from 1 to 1000000, got '%s'", v);
        q->accel_opt.octree_leaf_prims = (int)x;
    } else if (strcmp(k, "sphere") == 0) {
        if (strcmp(v, "algebraic") == 0) q->methods.sphere = RS_SPHERE_ALGEBRAIC;
        else if (strcmp(v, "geometric") == 0) q->methods.sphere = RS_SPHERE_GEOMETRIC;
        else return bad(err, "--sphere wants algebraic or geometric, got '%s'", v);
    } else if (strcmp(k, "triangle") == 0) {
        if (strcmp(v, "edges") == 0) q->methods.triangle = RS_TRIANGLE_EDGES;
        else if (strcmp(v, "barycentric") == 0) q->methods.triangle = RS_TRIANGLE_BARYCENTRIC;
        else return bad(err, "--triangle wants edges or barycentric, got '%s'", v);
    } else if (strcmp(k, "spp") == 0) {
        if (!rs_cli_parse_long(v, 1, 1024, &x)) return bad(err, "--spp wants a square from 1 to 1024, got '%s'", v);
        long r = 1;
        while (r * r < x) r++;
        if (r * r != x) return bad(err, "--spp wants a square (1, 4, 9, 16, ...), got '%s'", v);
        q->spp = (int)x;
    } else if (strcmp(k, "max-steps") == 0) {
        if (!rs_cli_parse_long(v, 1, 100000000, &x))
            return bad(err, "--max-steps wants a number from 1 to 100000000, got '%s'", v);
        q->max_steps = x;
    } else if (strcmp(k, "heatmap-max") == 0) {
        if (!rs_cli_parse_long(v, 1, 1000000000, &x)) return bad(err, "--heatmap-max wants a positive number, got '%s'", v);
        q->heatmap_max = x;
    } else if (strcmp(k, "lesson") == 0) {
        q->lesson = v;
    } else {
        const char *near = rs_suggest_nearest(k, known, N_KNOWN);
        if (near != NULL) rs_error_set(err, 2, NULL, NULL, "unknown parameter '%s' (did you mean %s?)", k, near);
        else rs_error_set(err, 2, NULL, NULL, "unknown parameter '%s'", k);
        return false;
    }
    return true;
}

bool rs_serve_query_parse(const rs_serve_param *params, int n, bool allow_all, rs_serve_query *q, rs_error *err)
{
    memset(q, 0, sizeof *q);
    q->accel = RS_ACCEL_LIST;
    q->methods.sphere = RS_SPHERE_ALGEBRAIC;
    q->methods.triangle = RS_TRIANGLE_EDGES;
    q->spp = 1;
    q->max_steps = RS_TRACE_DEFAULT_MAX_STEPS;
    for (int k = 0; k < n; k++)
        if (!take(q, params[k].key, params[k].value != NULL ? params[k].value : "", allow_all, err)) return false;
    return true;
}
