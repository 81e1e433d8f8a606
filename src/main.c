/* main.c: the raystep command line: runs render, trace, bench and locate (the parsing,
 * the help texts and the standard streams are in cli*.c).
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
#include "cli.h"
#include "heatmap.h"
#include "html.h"
#include "i18n.h"
#include "image.h"
#include "render.h"
#include "scene.h"
#include "serve.h"
#include "trace.h"
#include "trace_diff.h"
#include "trace_pixel.h"
#include "trace_scene.h"

static int fail(const rs_error *err)
{
    rs_error_print(err, stderr);
    return err->status != 0 ? err->status : 1;
}

static void fill_render_options(const rs_cli *c, const rs_scene *scene, rs_render_options *opt)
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

static int run_render(const rs_cli *c, const rs_scene *scene, const rs_accel *accel)
{
    rs_error err = {0};
    if (c->output == NULL) return rs_cli_usage_error(c->command_name, "render needs -o OUT.png");
    rs_render_options opt;
    fill_render_options(c, scene, &opt);
    if (c->heatmap != NULL) {
        opt.cost = calloc((size_t)opt.width * (size_t)opt.height, sizeof *opt.cost);
        if (opt.cost == NULL) {
            fputs(_("raystep: out of memory for the heatmap\n"), stderr);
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

static int run_bench(const rs_cli *c, const rs_scene *scene, const rs_accel *accel)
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

/* Writes the printed trace to -o (default: standard output) and/or the --html page,
 * and frees it. Returns the exit status. */
static int emit_text(const rs_cli *c, char *text)
{
    rs_error err = {0};
    /* Without -o the trace goes to standard output, unless only a page was asked for. */
    int status = 0;
    if (c->html != NULL && !rs_html_write(c->html, text, &err)) status = fail(&err);
    const bool to_stdout = (c->output == NULL || strcmp(c->output, "-") == 0) && !(c->html != NULL && c->output == NULL);
    if (status == 0 && (to_stdout || c->output != NULL)) {
        /* The newline goes onto the text's own buffer (grown in place, as a large
         * block can be): a copy would hold a long trace in memory twice. */
        size_t len = strlen(text);
        char *with_newline = realloc(text, len + 2);
        if (with_newline == NULL) {
            status = 1;
        } else {
            text = with_newline;
            memcpy(text + len, "\n", 2);
            if (!rs_write_text_file(to_stdout ? "-" : c->output, text, &err)) status = fail(&err);
        }
    }
    free(text);
    return status;
}

/* How a trace of a compared page was made: the options that --compare may change. */
static void describe_side(const rs_cli *c, char *buf, size_t size)
{
    snprintf(buf, size, "--accel %s --sphere %s --triangle %s", rs_accel_kind_name(c->accel),
             c->methods.sphere == RS_SPHERE_GEOMETRIC ? "geometric" : "algebraic",
             c->methods.triangle == RS_TRIANGLE_BARYCENTRIC ? "barycentric" : "edges");
}

/* trace --compare OPTIONS: the same pixel again with OPTIONS on top (B, its own
 * accelerator), both into the --html page; -o, when given, writes A as without it. */
static int run_trace_compare(const rs_cli *c, const rs_scene *scene, char *text)
{
    rs_cli b;
    if (rs_cli_compare(c, &b) != RS_CLI_RUN) {   /* checked by rs_cli_parse already */
        free(text);
        return 2;
    }
    rs_error err = {0};
    rs_accel *accel_b = rs_accel_build_with(scene, b.accel, &b.accel_opt, &err);
    if (accel_b == NULL) {
        free(text);
        return fail(&err);
    }
    rs_render_options opt;
    fill_render_options(&b, scene, &opt);
    char *second = rs_trace_pixel(scene, accel_b, &opt, rs_cli_scene_name(&b), b.pixel_i, b.pixel_j, b.max_steps, &err);
    rs_accel_destroy(accel_b);
    if (second == NULL) {
        free(text);
        return fail(&err);
    }
    char a_name[160], b_name[160];
    describe_side(c, a_name, sizeof a_name);
    describe_side(&b, b_name, sizeof b_name);
    const rs_html_pair pair = {second, a_name, b_name, c->compare};
    int status = rs_html_write_pair(c->html, text, &pair, &err) ? 0 : fail(&err);
    free(second);
    if (status == 0 && c->output != NULL) {
        rs_cli only_a = *c;
        only_a.html = NULL;
        return emit_text(&only_a, text);
    }
    free(text);
    return status;
}

/* The trace document itself comes from rs_trace_pixel (trace_pixel.c), shared with serve. */
static int run_trace(const rs_cli *c, const rs_scene *scene, const rs_accel *accel)
{
    rs_render_options opt;
    fill_render_options(c, scene, &opt);
    if (!c->have_pixel) return rs_cli_usage_error(c->command_name, "trace needs --pixel I,J");
    rs_error err = {0};
    char *text = rs_trace_pixel(scene, accel, &opt, rs_cli_scene_name(c), c->pixel_i, c->pixel_j, c->max_steps, &err);
    if (text == NULL) return fail(&err);
    return c->compare != NULL ? run_trace_compare(c, scene, text) : emit_text(c, text);
}

/* The same pixel through every accelerator, in one trace (rs_trace_pixel_all). Each
 * run's hit and colour must be list's, bit for bit; a disagreement is an error,
 * recorded in "errors" and reported (exit status 1, after writing the trace). */
static int run_trace_all(const rs_cli *c, const rs_scene *scene)
{
    rs_render_options opt;
    fill_render_options(c, scene, &opt);
    if (!c->have_pixel) return rs_cli_usage_error(c->command_name, "trace needs --pixel I,J");
    if (c->pixel_i >= opt.width || c->pixel_j >= opt.height) {
        char buf[96];
        snprintf(buf, sizeof buf, "%d,%d", c->pixel_i, c->pixel_j);
        fprintf(stderr, _("raystep: --pixel %s is outside the %dx%d image\n"), buf, opt.width, opt.height);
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
    bool agree = true;
    char *text = rs_trace_pixel_all(scene, accels, &opt, rs_cli_scene_name(c), c->pixel_i, c->pixel_j, c->max_steps,
                                    &agree, stderr, &err);
    for (int k = 0; k < RS_ACCEL_COUNT; k++) rs_accel_destroy(accels[k]);
    if (text == NULL) return fail(&err);
    const int status = emit_text(c, text);
    return status != 0 ? status : agree ? 0 : 1;
}

/* Point location: the descent to the cell holding --point, as a trace (rs_trace_locate). */
static int run_locate(const rs_cli *c, const rs_scene *scene, const rs_accel *accel)
{
    if (!c->have_point) return rs_cli_usage_error(c->command_name, "locate needs --point X,Y,Z");
    rs_error err = {0};
    char *text = rs_trace_locate(scene, accel, rs_cli_scene_name(c), c->point, c->max_steps, &err);
    return text != NULL ? emit_text(c, text) : fail(&err);
}

/* Two traces side by side (trace_diff.c): 0 for the same hit, 1 for different ones. */
static int run_diff(const rs_cli *c)
{
    rs_error err = {0};
    int status = rs_trace_diff_files(c->scene_path, c->second_path, c->json, c->all_rows, stdout, &err);
    if (status == 2) {
        rs_error_print(&err, stderr);
        return 2;
    }
    if (fflush(stdout) != 0 || ferror(stdout)) {
        rs_error_set(&err, 2, NULL, NULL, "could not write to standard output");
        rs_error_print(&err, stderr);
        return 2;
    }
    return status;
}

int main(int argc, char **argv)
{
    rs_i18n_init();
    rs_cli c;
    int status = rs_cli_parse(argc, argv, &c);
    if (status != RS_CLI_RUN) return status;
    /* Standard output is checked before the work, not after it. */
    status = rs_cli_check_stdout(&c);
    if (status != RS_CLI_RUN) return status;
    if (c.command == RS_CMD_SERVE) return rs_serve_run(&c);
    if (c.command == RS_CMD_DIFF) return run_diff(&c);

    rs_error err = {0};
    rs_scene *scene = rs_cli_load_scene(&c, stderr, &err);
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
    switch (c.command) {
    case RS_CMD_RENDER: status = run_render(&c, scene, accel); break;
    case RS_CMD_BENCH: status = run_bench(&c, scene, accel); break;
    case RS_CMD_LOCATE: status = run_locate(&c, scene, accel); break;
    case RS_CMD_SERVE:
    case RS_CMD_DIFF: break; /* run above, before any scene is loaded */
    case RS_CMD_TRACE:
    case RS_CMD_COUNT: status = run_trace(&c, scene, accel); break;
    }
    rs_accel_destroy(accel);
    rs_scene_destroy(scene);
    return status;
}
