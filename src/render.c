/* render.c: the Image() loop over pixels and samples, shared out to threads.
 * Lesson 01: Image() { for each pixel: ray = ConstructRayThroughPixel; hit =
 * FindIntersection; image[i][j] = GetColor(hit) }. */
#include "render.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>
#include "camera.h"
#include "shade.h"

/* The trace's last word on a pixel: its colour and where that came from, GetColor
 * ("shade") or the scene's background (a ray that hit nothing). With several samples
 * the colour is their mean; "hits" counts the samples that hit, and the source is
 * "mixed" when some did and some did not. */
static RS_COLD void record_pixel(rs_trace *tr, int i, int j, int samples, int hits, rs_vec3 color)
{
    rs_step *s = rs_trace_step(tr, "pixel");
    rs_step_int(s, "i", i);
    rs_step_int(s, "j", j);
    rs_step_int(s, "samples", samples);
    rs_step_int(s, "hits", hits);
    rs_step_str(s, "source", hits == samples ? "shade" : hits == 0 ? "background" : "mixed");
    rs_step_vec(s, "color", color);
}

rs_vec3 rs_render_pixel(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
                        int i, int j, rs_sample *first, rs_stats *stats, rs_trace *tr)
{
    const int k = opt->spp > 1 ? (int)lround(sqrt((double)opt->spp)) : 1;
    rs_vec3 sum = rs_v3(0, 0, 0);
    int hits = 0;
    for (int sy = 0; sy < k; sy++) {
        for (int sx = 0; sx < k; sx++) {
            /* Sub-pixel position on a k×k grid; k = 1 is the pixel centre, i + 0.5. */
            const double x = (double)i + (((double)sx + 0.5) / (double)k);
            const double y = (double)j + (((double)sy + 0.5) / (double)k);
            const rs_ray ray = rs_camera_ray_at(&scene->camera, opt->width, opt->height, x, y, tr);
            rs_hit hit;
            rs_accel_intersect(accel, &ray, INFINITY, &opt->methods, "primary", &hit, stats, tr);
            const rs_shading sh = rs_shade(scene, accel, &opt->methods, &ray, &hit, stats, tr);
            if (first != NULL && sx == 0 && sy == 0) {
                first->ray = ray;
                first->hit = hit;
                first->shading = sh;
            }
            const rs_vec3 c = sh.color;
            sum = k == 1 ? c : rs_add(sum, c);
            hits += hit.prim >= 0;
        }
    }
    const rs_vec3 color = k == 1 ? sum : rs_scale(sum, 1.0 / (double)(k * k));
    if (RS_TRACING(tr)) record_pixel(tr, i, j, k * k, hits, color);
    return color;
}

typedef struct render_job {
    const rs_scene *scene;
    const rs_accel *accel;
    const rs_render_options *opt;
    rs_image *img;
    const atomic_bool *cancel; /* NULL, or set by another thread: stop */
    atomic_int next_row;     /* rows are handed out one at a time */
    atomic_int rows_done;
} render_job;

typedef struct render_worker {
    pthread_t thread;
    render_job *job;
    bool started;            /* a thread of its own was created */
    rs_stats stats;          /* summed after the join: totals are deterministic */
} render_worker;

static void *render_rows(void *arg)
{
    render_worker *w = arg;
    render_job *job = w->job;
    const int W = job->opt->width, H = job->opt->height;
    /* Counted on this thread's stack: workers' counters side by side in one array
     * would share cache lines and slow every thread down. */
    rs_stats stats = {0};
    for (;;) {
        const int j = atomic_fetch_add(&job->next_row, 1);
        if (j >= H) break;
        if (job->cancel != NULL && atomic_load_explicit(job->cancel, memory_order_relaxed)) break;
        uint8_t *row = job->img->rgb + ((size_t)j * (size_t)W * 3);
        for (int i = 0; i < W; i++) {
            const uint64_t before = stats.prim_tests + stats.node_visits;
            const rs_vec3 c = rs_render_pixel(job->scene, job->accel, job->opt, i, j, NULL, &stats, NULL);
            if (job->opt->cost != NULL)
                job->opt->cost[((size_t)j * (size_t)W) + (size_t)i] = (uint32_t)(stats.prim_tests + stats.node_visits - before);
            rs_color_to_srgb8(c, row + ((size_t)i * 3));
        }
        atomic_fetch_add(&job->rows_done, 1);
    }
    w->stats = stats;
    return NULL;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ((double)ts.tv_nsec * 1e-9);
}

/* Draws the bar once a second has passed, so quick renders print nothing. */
static void watch_progress(render_job *job)
{
    const double start = now_seconds();
    const int H = job->opt->height;
    bool shown = false;
    for (;;) {
        const int done = atomic_load(&job->rows_done);
        if (done >= H || (job->cancel != NULL && atomic_load(job->cancel))) break;
        const double elapsed = now_seconds() - start;
        if (elapsed > 1.0) {
            const int width = 40, filled = (int)((double)width * done / H);
            fprintf(stderr, "\r[%.*s%*s] %3d%% %.1fs", filled, "########################################",
                    width - filled, "", (int)(100.0 * done / H), elapsed);
            shown = true;
        }
        struct timespec nap = {0, 100 * 1000 * 1000};
        nanosleep(&nap, NULL);
    }
    if (shown) fprintf(stderr, "\r%*s\r", 60, "");
}

bool rs_render(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
               rs_image *img, rs_stats *stats, rs_error *err)
{
    return rs_render_cancellable(scene, accel, opt, NULL, img, stats, err);
}

bool rs_render_cancellable(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
                           const atomic_bool *cancel, rs_image *img, rs_stats *stats, rs_error *err)
{
    if (!rs_image_init(img, opt->width, opt->height)) {
        rs_error_set(err, 1, NULL, NULL, "out of memory for a %dx%d image", opt->width, opt->height);
        return false;
    }
    const int n = opt->threads > 0 ? opt->threads : 1;
    render_worker *workers = calloc((size_t)n, sizeof *workers);
    if (workers == NULL) {
        rs_image_free(img);
        rs_error_set(err, 1, NULL, NULL, "out of memory for %d threads", n);
        return false;
    }
    render_job job = {scene, accel, opt, img, cancel, 0, 0};
    /* Workers 1..n-1 get threads; worker 0 is this thread, unless it draws the
     * progress bar, in which case worker 0 gets a thread too. */
    int n_started = 0;
    for (int k = 0; k < n; k++) {
        workers[k].job = &job;
        if (k == 0 && !opt->progress) continue;
        workers[k].started = pthread_create(&workers[k].thread, NULL, render_rows, &workers[k]) == 0;
        n_started += workers[k].started;
    }
    if (opt->progress && n_started > 0) watch_progress(&job);
    else render_rows(&workers[0]);
    for (int k = 0; k < n; k++)
        if (workers[k].started) pthread_join(workers[k].thread, NULL);
    if (stats != NULL) {
        for (int k = 0; k < n; k++) {
            stats->rays += workers[k].stats.rays;
            stats->prim_tests += workers[k].stats.prim_tests;
            stats->node_visits += workers[k].stats.node_visits;
        }
    }
    free(workers);
    if (cancel != NULL && atomic_load(cancel)) {
        rs_image_free(img);
        rs_error_set(err, 1, NULL, NULL, "the render was cancelled");
        return false;
    }
    return true;
}
