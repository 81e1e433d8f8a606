/* cli_values.c: option values: whole numbers in a range, "WxH", "I,J", "NX,NY,NZ", "X,Y,Z",
 * and each option's value checked and taken into rs_cli, with its message when refused:
 * the command line (cli_parse.c) and raystep serve's query parameters (serve_query.c)
 * share these, so that ?accel=bvhh is answered as --accel bvhh is.
 * Lesson: none; a value is taken whole or refused (no "12abc" read as 12). */
#include "cli_int.h"
#include "trace.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

bool rs_cli_parse_long(const char *s, long lo, long hi, long *out)
{
    if (s == NULL || *s == '\0') return false;
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
    *out = v;
    return true;
}

bool rs_cli_parse_pair(const char *s, char sep, long lo, long hi, long *a, long *b)
{
    const char *mid = strchr(s, sep);
    if (mid == NULL || mid - s >= 32) return false;
    char first[32];
    memcpy(first, s, (size_t)(mid - s));
    first[mid - s] = '\0';
    return rs_cli_parse_long(first, lo, hi, a) && rs_cli_parse_long(mid + 1, lo, hi, b);
}

bool rs_cli_parse_triple(const char *s, long lo, long hi, long out[3])
{
    const char *start = s;
    for (int k = 0; k < 3; k++) {
        const char *end = k < 2 ? strchr(start, ',') : start + strlen(start);
        if (end == NULL || end - start >= 32) return false;
        char part[32];
        memcpy(part, start, (size_t)(end - start));
        part[end - start] = '\0';
        if (!rs_cli_parse_long(part, lo, hi, &out[k])) return false;
        start = end + 1;
    }
    return true;
}

bool rs_cli_parse_point(const char *s, rs_vec3 *out)
{
    double v[3];
    const char *p = s;
    for (int k = 0; k < 3; k++) {
        char *end;
        errno = 0;
        v[k] = strtod(p, &end);
        if (end == p || errno != 0 || !isfinite(v[k]) || *end != (k < 2 ? ',' : '\0')) return false;
        p = end + 1;
    }
    *out = rs_v3(v[0], v[1], v[2]);
    return true;
}

void rs_cli_set_defaults(rs_cli *c)
{
    memset(c, 0, sizeof *c);
    c->accel = RS_ACCEL_LIST;
    c->methods.sphere = RS_SPHERE_ALGEBRAIC;
    c->methods.triangle = RS_TRIANGLE_EDGES;
    c->spp = 1;
    c->max_steps = RS_TRACE_DEFAULT_MAX_STEPS;
    c->reps = 5;
    c->port = 8426;
    c->host = "127.0.0.1";
}

/* One refusal: the option's message with the value as typed (status 2, bad usage). */
static bool bad_value(rs_error *err, const char *fmt, const char *v)
{
    rs_error_set(err, 2, NULL, NULL, fmt, v);
    return false;
}

/* A word from a fixed list ("axis", "auto"): its index in words, or -1. */
static int word_index(const char *v, const char *const *words, int n)
{
    for (int k = 0; k < n; k++)
        if (strcmp(v, words[k]) == 0) return k;
    return -1;
}

bool rs_cli_take_value(rs_cli *c, int id, const char *v, rs_error *err)
{
    static const char *const bsp_words[] = {"axis", "auto"};
    static const char *const sphere_words[] = {"algebraic", "geometric"};
    static const char *const triangle_words[] = {"edges", "barycentric"};
    long x, y;
    int w;
    switch ((rs_opt_id)id) {
    case RS_OPT_OUTPUT: c->output = v; break;
    case RS_OPT_HTML: c->html = v; break;
    case RS_OPT_COMPARE: c->compare = v; break;
    case RS_OPT_STATS: c->stats = v; break;
    case RS_OPT_HEATMAP: c->heatmap = v; break;
    case RS_OPT_RAYS: c->rays = v; break;
    case RS_OPT_DUMP_HITS: c->dump_hits = v; break;
    case RS_OPT_HOST: c->host = v; break;
    case RS_OPT_QUIET: c->quiet = true; break;
    case RS_OPT_OPEN: c->open_browser = true; break;
    case RS_OPT_WRITABLE: c->writable = true; break;
    case RS_OPT_JSON: c->json = true; break;
    case RS_OPT_ALL: c->all_rows = true; break;
    case RS_OPT_HELP: break;
    case RS_OPT_SIZE:
        if (!rs_cli_parse_pair(v, 'x', 1, RS_MAX_IMAGE_SIDE, &x, &y) || x * y > RS_MAX_IMAGE_PIXELS)
            return bad_value(err, "--size wants WxH with each side from 1 to 16384 and at most 64 Mpixels, got '%s'", v);
        c->width = (int)x;
        c->height = (int)y;
        break;
    case RS_OPT_ACCEL:
        c->have_accel = true;
        /* "all" is trace's alone: the same pixel through every accelerator. */
        c->accel_all = strcmp(v, "all") == 0 && c->command == RS_CMD_TRACE;
        if (!c->accel_all && !rs_accel_kind_parse(v, &c->accel))
            return bad_value(err, "--accel wants list, bounds, bvh, grid, octree or bsp, got '%s'", v);
        break;
    case RS_OPT_GRID_RES: {
        long n[3];
        if (!rs_cli_parse_triple(v, 1, 65536, n))
            return bad_value(err, "--grid-res wants NX,NY,NZ (three whole numbers from 1 to 65536), got '%s'", v);
        for (int q = 0; q < 3; q++) c->accel_opt.grid_res[q] = (int)n[q];
        break;
    }
    case RS_OPT_BSP_PLANES:
        if ((w = word_index(v, bsp_words, 2)) < 0) return bad_value(err, "--bsp-planes wants axis or auto, got '%s'", v);
        c->accel_opt.bsp_planes = w == 0 ? RS_BSP_AXIS : RS_BSP_AUTO;
        break;
    case RS_OPT_POINT:
        if (!rs_cli_parse_point(v, &c->point)) return bad_value(err, "--point wants X,Y,Z (three numbers), got '%s'", v);
        c->have_point = true;
        break;
    case RS_OPT_OCTREE_DEPTH:
        if (!rs_cli_parse_long(v, 1, 16, &x)) return bad_value(err, "--octree-depth wants a number from 1 to 16, got '%s'", v);
        c->accel_opt.octree_max_depth = (int)x;
        break;
    case RS_OPT_OCTREE_LEAF:
        if (!rs_cli_parse_long(v, 1, 1000000, &x))
            return bad_value(err, "--octree-leaf wants a number from 1 to 1000000, got '%s'", v);
        c->accel_opt.octree_leaf_prims = (int)x;
        break;
    case RS_OPT_SPHERE:
        if ((w = word_index(v, sphere_words, 2)) < 0) return bad_value(err, "--sphere wants algebraic or geometric, got '%s'", v);
        c->methods.sphere = w == 0 ? RS_SPHERE_ALGEBRAIC : RS_SPHERE_GEOMETRIC;
        break;
    case RS_OPT_TRIANGLE:
        if ((w = word_index(v, triangle_words, 2)) < 0) return bad_value(err, "--triangle wants edges or barycentric, got '%s'", v);
        c->methods.triangle = w == 0 ? RS_TRIANGLE_EDGES : RS_TRIANGLE_BARYCENTRIC;
        break;
    case RS_OPT_SPP: {
        if (!rs_cli_parse_long(v, 1, 1024, &x)) return bad_value(err, "--spp wants a square from 1 to 1024, got '%s'", v);
        long root = 1;
        while (root * root < x) root++;
        if (root * root != x) return bad_value(err, "--spp wants a square (1, 4, 9, 16, ...), got '%s'", v);
        c->spp = (int)x;
        break;
    }
    case RS_OPT_THREADS:
        if (!rs_cli_parse_long(v, 1, 256, &x)) return bad_value(err, "--threads wants a number from 1 to 256, got '%s'", v);
        c->threads = (int)x;
        break;
    case RS_OPT_PIXEL:
        if (!rs_cli_parse_pair(v, ',', 0, RS_MAX_IMAGE_SIDE, &x, &y))
            return bad_value(err, "--pixel wants I,J (two whole numbers), got '%s'", v);
        c->have_pixel = true;
        c->pixel_i = (int)x;
        c->pixel_j = (int)y;
        break;
    case RS_OPT_HEATMAP_MAX:
        if (!rs_cli_parse_long(v, 1, 1000000000, &x)) return bad_value(err, "--heatmap-max wants a positive number, got '%s'", v);
        c->heatmap_max = x;
        break;
    case RS_OPT_REPS:
        if (!rs_cli_parse_long(v, 1, 1000, &x)) return bad_value(err, "--reps wants a number from 1 to 1000, got '%s'", v);
        c->reps = (int)x;
        break;
    case RS_OPT_MAX_STEPS:
        if (!rs_cli_parse_long(v, 1, 100000000, &x))
            return bad_value(err, "--max-steps wants a number from 1 to 100000000, got '%s'", v);
        c->max_steps = x;
        break;
    case RS_OPT_PORT:
        if (!rs_cli_parse_long(v, 0, 65535, &x)) return bad_value(err, "--port wants a number from 0 to 65535, got '%s'", v);
        c->port = (int)x;
        break;
    }
    return true;
}
