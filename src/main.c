/* main.c: the raystep command line: render, trace, --help, --version.
 * Lesson 01: `raystep render` runs the lecture's Image() loop over a scene file. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "accel/accel.h"
#include "error.h"
#include "fileio.h"
#include "bench.h"
#include "heatmap.h"
#include "html.h"
#include "image.h"
#include "render.h"
#include "scene.h"
#include "trace.h"
#include "trace_scene.h"

#define RS_VERSION "0.1.0"

static const char usage_text[] =
    "usage: raystep render SCENE.json -o OUT.png [options]\n"
    "       raystep trace  SCENE.json --pixel I,J [-o TRACE.json] [options]\n"
    "       raystep bench  SCENE.json [--accel KIND] [--grid-res ...] [--bsp-planes ...] [--threads N] [--reps R] [--rays FILE]\n"
    "                      [--dump-hits FILE]\n"
    "       raystep locate SCENE.json --point X,Y,Z [--accel bsp|octree|grid] [-o TRACE.json]\n"
    "       raystep --help | --version\n"
    "\n"
    "options (render and trace):\n"
    "  --size WxH              image size (default: the scene's \"image\")\n"
    "  --accel KIND            list (brute force, default), bounds, bvh, grid, octree, bsp;\n"
    "                          trace also takes all: the same pixel through all six, in one file\n"
    "  --grid-res NX,NY,NZ     grid: cells along x, y, z (default: about 4 cells per primitive,\n"
    "                          in proportion to the scene's extent)\n"
    "  --bsp-planes axis|auto  bsp: axis-aligned planes by SAH (a kd-tree, default), or the planes\n"
    "                          of the scene's polygons and triangles (auto-partition)\n"
    "  --octree-depth N        octree: the deepest level, 1 to 16 (default 10)\n"
    "  --octree-leaf N         octree: split cells holding more than N primitives (default 8)\n"
    "  --sphere METHOD         algebraic (default) or geometric: the lecture's two ray-sphere tests\n"
    "  --triangle METHOD       edges (default) or barycentric: the lecture's two inside tests\n"
    "  --spp N                 samples per pixel on a regular sub-grid; a square: 1, 4, 9, ... (default 1)\n"
    "render:\n"
    "  -o, --output OUT.png    the image to write (required)\n"
    "  --threads N             worker threads (default: all cores)\n"
    "  --quiet                 no progress bar\n"
    "  --stats FILE.json       write rays, primitive tests and node visits per ray, build and cast time\n"
    "  --heatmap OUT.png       write each pixel's cost (primitive tests + node visits), with a legend\n"
    "  --heatmap-max N         the cost at the top of the heatmap's scale, to compare images (default: the maximum)\n"
    "trace:\n"
    "  --pixel I,J             the pixel to trace: column I from the left, row J from the top\n"
    "  -o, --output TRACE.json where to write the trace (default: standard output)\n"
    "  --max-steps N           stop recording after N steps (default 100000)\n"
    "  --html OUT.html         also write a self-contained viewer page with the trace inlined\n"
    "locate (point location: the descent to the cell holding a point, traced):\n"
    "  --point X,Y,Z           the point; --accel bsp (default here), octree or grid\n"
    "bench (closest hit only, no shading; prints one JSON object):\n"
    "  --reps R                timed passes (default 5)\n"
    "  --rays FILE             rays to cast: little-endian float32 records ox oy oz dx dy dz\n"
    "                          (default: the camera's ray through every pixel centre)\n"
    "  --dump-hits FILE        per ray float32 t (+inf on a miss) and int32 primitive (-1)\n"
    "\n"
    "Exit status: 0 success, 1 run-time failure (I/O), 2 bad usage or invalid scene.\n";

typedef struct cli {
    const char *command;      /* "render", "trace", "bench" or "locate" */
    const char *scene_path;
    const char *output;
    const char *html;         /* trace: standalone viewer page */
    const char *stats;        /* render: statistics file */
    const char *heatmap;      /* render: cost image */
    long heatmap_max;         /* render: the cost at the top of the scale (0: the image's maximum) */
    const char *rays;         /* bench: rays file */
    const char *dump_hits;    /* bench: hits file */
    int reps;                 /* bench: timed passes */
    int width, height;        /* 0: from the scene */
    rs_accel_kind accel;
    rs_accel_options accel_opt; /* --grid-res and the other build options */
    rs_methods methods;
    int spp;
    int threads;              /* 0: all cores */
    bool quiet;
    bool have_pixel;
    bool accel_all;           /* trace --accel all */
    bool have_accel;
    bool have_point;          /* locate --point */
    rs_vec3 point;
    int pixel_i, pixel_j;
    long max_steps;
} cli;

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "raystep: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(see raystep --help)\n");
    return 2;
}

/* A whole decimal number in [lo, hi]; false otherwise. */
static bool parse_long(const char *s, long lo, long hi, long *out)
{
    if (s == NULL || *s == '\0') return false;
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
    *out = v;
    return true;
}

/* "A<sep>B" as two whole numbers in [lo, hi]. */
static bool parse_pair(const char *s, char sep, long lo, long hi, long *a, long *b)
{
    const char *mid = strchr(s, sep);
    if (mid == NULL || mid - s >= 32) return false;
    char first[32];
    memcpy(first, s, (size_t)(mid - s));
    first[mid - s] = '\0';
    return parse_long(first, lo, hi, a) && parse_long(mid + 1, lo, hi, b);
}

/* "A,B,C" as three whole numbers in [lo, hi]. */
static bool parse_triple(const char *s, long lo, long hi, long out[3])
{
    const char *start = s;
    for (int k = 0; k < 3; k++) {
        const char *end = k < 2 ? strchr(start, ',') : start + strlen(start);
        if (end == NULL || end - start >= 32) return false;
        char part[32];
        memcpy(part, start, (size_t)(end - start));
        part[end - start] = '\0';
        if (!parse_long(part, lo, hi, &out[k])) return false;
        start = end + 1;
    }
    return true;
}

/* "X,Y,Z" as three finite numbers. */
static bool parse_point(const char *s, rs_vec3 *out)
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

static bool takes_value(const char *opt)
{
    static const char *const with_value[] = {"-o", "--output", "--size", "--accel", "--sphere", "--triangle",
                                             "--spp", "--threads", "--pixel", "--max-steps", "--html",
                                             "--stats", "--heatmap", "--heatmap-max", "--rays", "--dump-hits",
                                             "--reps", "--grid-res", "--bsp-planes",
                                             "--octree-depth", "--octree-leaf", "--point"};
    for (size_t k = 0; k < sizeof with_value / sizeof with_value[0]; k++)
        if (strcmp(opt, with_value[k]) == 0) return true;
    return false;
}

static int parse_args(int argc, char **argv, cli *c)
{
    memset(c, 0, sizeof *c);
    c->accel = RS_ACCEL_LIST;
    c->methods.sphere = RS_SPHERE_ALGEBRAIC;
    c->methods.triangle = RS_TRIANGLE_EDGES;
    c->spp = 1;
    c->max_steps = RS_TRACE_DEFAULT_MAX_STEPS;
    c->reps = 5;
    c->command = argv[1];
    for (int k = 2; k < argc; k++) {
        const char *a = argv[k];
        const char *v = (k + 1 < argc) ? argv[k + 1] : NULL;
        long x, y;
        if (a[0] != '-' || strcmp(a, "-") == 0) {
            if (c->scene_path != NULL) return usage_error("unexpected argument '%s'", a);
            c->scene_path = a;
            continue;
        }
        if (strcmp(a, "--quiet") == 0) { c->quiet = true; continue; }
        if (!takes_value(a)) return usage_error("unknown option '%s'", a);
        if (v == NULL) return usage_error("option %s needs a value", a);
        k++;
        if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
            c->output = v;
        } else if (strcmp(a, "--size") == 0) {
            if (!parse_pair(v, 'x', 1, RS_MAX_IMAGE_SIDE, &x, &y) || x * y > RS_MAX_IMAGE_PIXELS)
                return usage_error("--size wants WxH with each side from 1 to 16384 and at most 64 Mpixels, got '%s'", v);
            c->width = (int)x;
            c->height = (int)y;
        } else if (strcmp(a, "--accel") == 0) {
            c->have_accel = true;
            c->accel_all = strcmp(v, "all") == 0 && strcmp(c->command, "trace") == 0;
            if (!c->accel_all && !rs_accel_kind_parse(v, &c->accel))
                return usage_error("--accel wants list, bounds, bvh, grid, octree or bsp, got '%s'", v);
        } else if (strcmp(a, "--grid-res") == 0) {
            long n[3];
            if (!parse_triple(v, 1, 65536, n))
                return usage_error("--grid-res wants NX,NY,NZ (three whole numbers from 1 to 65536), got '%s'", v);
            for (int q = 0; q < 3; q++) c->accel_opt.grid_res[q] = (int)n[q];
        } else if (strcmp(a, "--bsp-planes") == 0) {
            if (strcmp(v, "axis") == 0) c->accel_opt.bsp_planes = RS_BSP_AXIS;
            else if (strcmp(v, "auto") == 0) c->accel_opt.bsp_planes = RS_BSP_AUTO;
            else return usage_error("--bsp-planes wants axis or auto, got '%s'", v);
        } else if (strcmp(a, "--point") == 0) {
            if (!parse_point(v, &c->point)) return usage_error("--point wants X,Y,Z (three numbers), got '%s'", v);
            c->have_point = true;
        } else if (strcmp(a, "--octree-depth") == 0) {
            if (!parse_long(v, 1, 16, &x)) return usage_error("--octree-depth wants a number from 1 to 16, got '%s'", v);
            c->accel_opt.octree_max_depth = (int)x;
        } else if (strcmp(a, "--octree-leaf") == 0) {
            if (!parse_long(v, 1, 1000000, &x))
                return usage_error("--octree-leaf wants a number from 1 to 1000000, got '%s'", v);
            c->accel_opt.octree_leaf_prims = (int)x;
        } else if (strcmp(a, "--sphere") == 0) {
            if (strcmp(v, "algebraic") == 0) c->methods.sphere = RS_SPHERE_ALGEBRAIC;
            else if (strcmp(v, "geometric") == 0) c->methods.sphere = RS_SPHERE_GEOMETRIC;
            else return usage_error("--sphere wants algebraic or geometric, got '%s'", v);
        } else if (strcmp(a, "--triangle") == 0) {
            if (strcmp(v, "edges") == 0) c->methods.triangle = RS_TRIANGLE_EDGES;
            else if (strcmp(v, "barycentric") == 0) c->methods.triangle = RS_TRIANGLE_BARYCENTRIC;
            else return usage_error("--triangle wants edges or barycentric, got '%s'", v);
        } else if (strcmp(a, "--spp") == 0) {
            if (!parse_long(v, 1, 1024, &x)) return usage_error("--spp wants a square from 1 to 1024, got '%s'", v);
            long k2 = 1;
            while (k2 * k2 < x) k2++;
            if (k2 * k2 != x) return usage_error("--spp wants a square (1, 4, 9, 16, ...), got '%s'", v);
            c->spp = (int)x;
        } else if (strcmp(a, "--threads") == 0) {
            if (!parse_long(v, 1, 256, &x)) return usage_error("--threads wants a number from 1 to 256, got '%s'", v);
            c->threads = (int)x;
        } else if (strcmp(a, "--pixel") == 0) {
            if (!parse_pair(v, ',', 0, RS_MAX_IMAGE_SIDE, &x, &y))
                return usage_error("--pixel wants I,J (two whole numbers), got '%s'", v);
            c->have_pixel = true;
            c->pixel_i = (int)x;
            c->pixel_j = (int)y;
        } else if (strcmp(a, "--html") == 0) {
            c->html = v;
        } else if (strcmp(a, "--stats") == 0) {
            c->stats = v;
        } else if (strcmp(a, "--heatmap") == 0) {
            c->heatmap = v;
        } else if (strcmp(a, "--heatmap-max") == 0) {
            if (!parse_long(v, 1, 1000000000, &x)) return usage_error("--heatmap-max wants a positive number, got '%s'", v);
            c->heatmap_max = x;
        } else if (strcmp(a, "--rays") == 0) {
            c->rays = v;
        } else if (strcmp(a, "--dump-hits") == 0) {
            c->dump_hits = v;
        } else if (strcmp(a, "--reps") == 0) {
            if (!parse_long(v, 1, 1000, &x)) return usage_error("--reps wants a number from 1 to 1000, got '%s'", v);
            c->reps = (int)x;
        } else if (strcmp(a, "--max-steps") == 0) {
            if (!parse_long(v, 1, 100000000, &x))
                return usage_error("--max-steps wants a number from 1 to 100000000, got '%s'", v);
            c->max_steps = x;
        }
    }
    if (c->scene_path == NULL) return usage_error("%s needs a scene file", c->command);
    if (strcmp(c->command, "locate") == 0 && !c->have_accel) c->accel = RS_ACCEL_BSP;
    return 0;
}

static int fail(const rs_error *err)
{
    rs_error_print(err, stderr);
    return err->status != 0 ? err->status : 1;
}

static void fill_render_options(const cli *c, const rs_scene *scene, rs_render_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->width = c->width > 0 ? c->width : scene->width;
    opt->height = c->height > 0 ? c->height : scene->height;
    opt->spp = c->spp;
    opt->methods = c->methods;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    opt->threads = c->threads > 0 ? c->threads : (int)(cores > 0 ? (cores < 256 ? cores : 256) : 1);
    opt->progress = !c->quiet && isatty(STDERR_FILENO);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ((double)ts.tv_sec * 1e3) + ((double)ts.tv_nsec * 1e-6);
}

static bool write_stats(const char *path, const rs_accel *accel, const rs_stats *st, long pixels, double cast_ms,
                        rs_error *err)
{
    char text[1024];
    const double rays = st->rays > 0 ? (double)st->rays : 1.0;
    snprintf(text, sizeof text,
             "{\n  \"accel\": \"%s\",\n  \"pixels\": %ld,\n  \"rays\": %llu,\n  \"primitive_tests\": %llu,\n"
             "  \"node_visits\": %llu,\n  \"primitive_tests_per_ray\": %.6g,\n  \"node_visits_per_ray\": %.6g,\n"
             "  \"build_ms\": %.3f,\n  \"cast_ms\": %.3f\n}\n",
             rs_accel_kind_name(rs_accel_get_kind(accel)), pixels, (unsigned long long)st->rays,
             (unsigned long long)st->prim_tests, (unsigned long long)st->node_visits, (double)st->prim_tests / rays,
             (double)st->node_visits / rays, rs_accel_build_ms(accel), cast_ms);
    return rs_write_text_file(path, text, err);
}

static int run_render(const cli *c, const rs_scene *scene, const rs_accel *accel)
{
    rs_error err = {0};
    if (c->output == NULL) return usage_error("%s", "render needs -o OUT.png");
    rs_render_options opt;
    fill_render_options(c, scene, &opt);
    if (c->heatmap != NULL) {
        opt.cost = calloc((size_t)opt.width * (size_t)opt.height, sizeof *opt.cost);
        if (opt.cost == NULL) {
            fprintf(stderr, "raystep: out of memory for the heatmap\n");
            return 1;
        }
    }
    rs_image img;
    rs_stats stats = {0};
    const double start = now_ms();
    if (!rs_render(scene, accel, &opt, &img, &stats, &err)) {
        free(opt.cost);
        return fail(&err);
    }
    const double cast_ms = now_ms() - start;
    bool ok = rs_png_write(c->output, &img, &err);
    rs_image_free(&img);
    if (ok && c->heatmap != NULL) {
        rs_image map = {0, 0, NULL};
        ok = rs_heatmap_image(opt.cost, opt.width, opt.height, (uint32_t)c->heatmap_max, &map);
        if (!ok) rs_error_set(&err, 1, NULL, NULL, "out of memory for the heatmap");
        if (ok) ok = rs_png_write(c->heatmap, &map, &err);
        if (map.rgb != NULL) rs_image_free(&map);
    }
    free(opt.cost);
    if (ok && c->stats != NULL) ok = write_stats(c->stats, accel, &stats, (long)opt.width * opt.height, cast_ms, &err);
    return ok ? 0 : fail(&err);
}

static int run_bench(const cli *c, const rs_scene *scene, const rs_accel *accel)
{
    rs_error err = {0};
    rs_render_options ropt;
    fill_render_options(c, scene, &ropt);
    rs_bench_options opt = {ropt.width, ropt.height, c->rays, c->dump_hits, ropt.threads, c->reps, c->methods};
    rs_bench_result r;
    memset(&r, 0, sizeof r);
    if (!rs_bench_run(scene, accel, &opt, &r, &err)) return fail(&err);
    const double rays = r.rays > 0 ? (double)r.rays : 1.0;
    printf("{\"accel\": \"%s\", \"threads\": %d, \"rays\": %ld, \"primitives\": %d, \"build_ms\": %.3f, "
           "\"mrays_best\": %.6g, \"mrays_median\": %.6g, \"primitive_tests_per_ray\": %.4f, "
           "\"node_visits_per_ray\": %.4f, \"accel_bytes\": %zu, \"reps\": %d}\n",
           rs_accel_kind_name(rs_accel_get_kind(accel)), opt.threads, r.rays, scene->n_prims, rs_accel_build_ms(accel),
           rays / r.best_s * 1e-6, rays / r.median_s * 1e-6, (double)r.stats.prim_tests / rays,
           (double)r.stats.node_visits / rays, rs_accel_memory(accel), opt.reps);
    return 0;
}

/* Prints the trace to -o (default: standard output) and/or the --html page, and
 * destroys it. Returns the exit status. */
static int emit_trace(const cli *c, rs_trace *tr)
{
    rs_error err = {0};
    char *text = rs_trace_print(tr);
    rs_trace_destroy(tr);
    if (text == NULL) {
        fprintf(stderr, "raystep: out of memory printing the trace\n");
        return 1;
    }
    /* Without -o the trace goes to standard output, unless only a page was asked for. */
    int status = 0;
    if (c->html != NULL && !rs_html_write(c->html, text, &err)) status = fail(&err);
    const bool to_stdout = (c->output == NULL || strcmp(c->output, "-") == 0) && !(c->html != NULL && c->output == NULL);
    if (status == 0 && (to_stdout || c->output != NULL)) {
        size_t len = strlen(text);
        char *with_newline = malloc(len + 2);
        if (with_newline == NULL) {
            status = 1;
        } else {
            memcpy(with_newline, text, len);
            memcpy(with_newline + len, "\n", 2);
            if (!rs_write_text_file(to_stdout ? "-" : c->output, with_newline, &err)) status = fail(&err);
            free(with_newline);
        }
    }
    free(text);
    return status;
}

static int run_trace(const cli *c, const rs_scene *scene, const rs_accel *accel)
{
    rs_render_options opt;
    fill_render_options(c, scene, &opt);
    if (!c->have_pixel) return usage_error("%s", "trace needs --pixel I,J");
    if (c->pixel_i >= opt.width || c->pixel_j >= opt.height) {
        char buf[96];
        snprintf(buf, sizeof buf, "%d,%d", c->pixel_i, c->pixel_j);
        fprintf(stderr, "raystep: --pixel %s is outside the %dx%d image\n", buf, opt.width, opt.height);
        return 2;
    }
    rs_trace *tr = rs_trace_create(c->max_steps);
    if (tr == NULL) {
        fprintf(stderr, "raystep: out of memory\n");
        return 1;
    }
    rs_trace_describe_run(tr, c->scene_path, scene, &opt, rs_accel_get_kind(accel), c->pixel_i, c->pixel_j);
    rs_accel_describe(accel, rs_step_obj(rs_trace_header(tr), "accel_info"));

    rs_sample first;
    rs_stats stats = {0};
    const rs_vec3 color = rs_render_pixel(scene, accel, &opt, c->pixel_i, c->pixel_j, &first, &stats, tr);
    rs_trace_describe_hit(tr, &first, color);
    rs_step *st = rs_step_obj(rs_trace_footer(tr), "stats");
    rs_step_int(st, "rays", (long)stats.rays);
    rs_step_int(st, "primitive_tests", (long)stats.prim_tests);
    rs_step_int(st, "node_visits", (long)stats.node_visits);
    return emit_trace(c, tr);
}

/* The same pixel through every accelerator, in one trace: each run is an accel.run
 * step holding that accelerator's camera ray, closest hit and shading; the document's
 * own steps before and "hit" after are those of list, the reference. Each run's hit
 * and colour must be list's, bit for bit; a disagreement is an error, recorded in
 * "errors" and reported (exit status 1, after writing the trace). */
static int run_trace_all(const cli *c, const rs_scene *scene)
{
    rs_render_options opt;
    fill_render_options(c, scene, &opt);
    if (!c->have_pixel) return usage_error("%s", "trace needs --pixel I,J");
    if (c->pixel_i >= opt.width || c->pixel_j >= opt.height) {
        char buf[96];
        snprintf(buf, sizeof buf, "%d,%d", c->pixel_i, c->pixel_j);
        fprintf(stderr, "raystep: --pixel %s is outside the %dx%d image\n", buf, opt.width, opt.height);
        return 2;
    }
    rs_accel *accels[RS_ACCEL_COUNT] = {NULL};
    rs_error err = {0};
    for (int k = 0; k < RS_ACCEL_COUNT; k++) {
        accels[k] = rs_accel_build_with(scene, (rs_accel_kind)k, &c->accel_opt, &err);
        if (accels[k] == NULL) {
            for (int q = 0; q < k; q++) rs_accel_destroy(accels[q]);
            return fail(&err);
        }
    }
    rs_trace *tr = rs_trace_create(c->max_steps);
    if (tr == NULL) {
        for (int k = 0; k < RS_ACCEL_COUNT; k++) rs_accel_destroy(accels[k]);
        fprintf(stderr, "raystep: out of memory\n");
        return 1;
    }
    rs_trace_describe_run_named(tr, c->scene_path, scene, &opt, "all", c->pixel_i, c->pixel_j);
    rs_step *info = rs_step_obj(rs_trace_header(tr), "accel_info");
    rs_step_str(info, "kind", "all");
    rs_step_int(info, "runs", RS_ACCEL_COUNT);
    rs_sample ref;
    rs_vec3 ref_color = rs_v3(0, 0, 0);
    bool agree = true;
    for (int k = 0; k < RS_ACCEL_COUNT; k++) {
        const char *name = rs_accel_kind_name((rs_accel_kind)k);
        rs_step *run = rs_trace_open(tr, "accel.run");
        rs_step_str(run, "accel", name);
        rs_accel_describe(accels[k], rs_step_obj(run, "accel_info"));
        rs_sample first;
        rs_stats stats = {0};
        const rs_vec3 color = rs_render_pixel(scene, accels[k], &opt, c->pixel_i, c->pixel_j, &first, &stats, tr);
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
        rs_step_int(run, "rays", (long)stats.rays);
        rs_step_int(run, "primitive_tests", (long)stats.prim_tests);
        rs_step_int(run, "node_visits", (long)stats.node_visits);
        rs_step_bool(run, "agrees", same);
        rs_step *r = rs_step_push(rs_trace_footer(tr), "runs");
        rs_step_str(r, "accel", name);
        rs_step_int(r, "step", rs_step_id(run));
        if (first.hit.prim >= 0) rs_step_int(r, "prim", first.hit.prim);
        else rs_step_null(r, "prim");
        if (first.hit.prim >= 0) rs_step_num(r, "t", first.hit.t);
        else rs_step_null(r, "t");
        rs_step_vec(r, "color", color);
        rs_step_int(r, "rays", (long)stats.rays);
        rs_step_int(r, "primitive_tests", (long)stats.prim_tests);
        rs_step_int(r, "node_visits", (long)stats.node_visits);
        rs_step_bool(r, "agrees", same);
        if (!same) {
            agree = false;
            rs_step *e = rs_step_push(rs_trace_footer(tr), "errors");
            rs_step_str(e, "accel", name);
            rs_step_str(e, "message", "the hit or the colour differs from list's");
            fprintf(stderr, "raystep: --accel all: %s disagrees with list on pixel %d,%d (prim %d t %.17g, list prim %d t %.17g)\n",
                    name, c->pixel_i, c->pixel_j, first.hit.prim, first.hit.t, ref.hit.prim, ref.hit.t);
        }
    }
    rs_trace_describe_hit(tr, &ref, ref_color);
    rs_step_bool(rs_trace_footer(tr), "agree", agree);
    for (int k = 0; k < RS_ACCEL_COUNT; k++) rs_accel_destroy(accels[k]);
    const int status = emit_trace(c, tr);
    return status != 0 ? status : agree ? 0 : 1;
}

/* Point location: the descent to the cell holding --point, as a trace. */
static int run_locate(const cli *c, const rs_scene *scene, const rs_accel *accel)
{
    if (!c->have_point) return usage_error("%s", "locate needs --point X,Y,Z");
    rs_trace *tr = rs_trace_create(c->max_steps);
    if (tr == NULL) {
        fprintf(stderr, "raystep: out of memory\n");
        return 1;
    }
    rs_step *h = rs_trace_header(tr);
    rs_step_str(h, "format", "raystep-trace");
    rs_step_int(h, "version", 1);
    rs_step_str(h, "scene", c->scene_path);
    rs_step_str(h, "mode", "locate");
    rs_step_vec(h, "point", c->point);
    rs_step_str(h, "accel", rs_accel_kind_name(rs_accel_get_kind(accel)));
    rs_trace_describe_scene(tr, scene);
    rs_accel_describe(accel, rs_step_obj(h, "accel_info"));
    rs_error err = {0};
    if (rs_accel_locate(accel, c->point, rs_step_obj(rs_trace_footer(tr), "cell"), tr, &err) == -2) {
        rs_trace_destroy(tr);
        return fail(&err);
    }
    return emit_trace(c, tr);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(usage_text, stderr);
        return 2;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        fputs(usage_text, stdout);
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("raystep %s\n", RS_VERSION);
        return 0;
    }
    if (strcmp(argv[1], "render") != 0 && strcmp(argv[1], "trace") != 0 && strcmp(argv[1], "bench") != 0 &&
        strcmp(argv[1], "locate") != 0)
        return usage_error("unknown command '%s' (expected render, trace, bench or locate)", argv[1]);
    cli c;
    int status = parse_args(argc, argv, &c);
    if (status != 0) return status;

    rs_error err = {0};
    rs_scene *scene = rs_scene_load(c.scene_path, stderr, &err);
    if (scene == NULL) return fail(&err);
    if (c.accel_all) {
        status = run_trace_all(&c, scene);
        rs_scene_destroy(scene);
        return status;
    }
    rs_accel *accel = rs_accel_build_with(scene, c.accel, &c.accel_opt, &err);
    if (accel == NULL) {
        rs_scene_destroy(scene);
        return fail(&err);
    }
    if (strcmp(c.command, "render") == 0) status = run_render(&c, scene, accel);
    else if (strcmp(c.command, "bench") == 0) status = run_bench(&c, scene, accel);
    else if (strcmp(c.command, "locate") == 0) status = run_locate(&c, scene, accel);
    else status = run_trace(&c, scene, accel);
    rs_accel_destroy(accel);
    rs_scene_destroy(scene);
    return status;
}
