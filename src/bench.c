/* bench.c: `raystep bench`: the same rays through an accelerator, pass after pass.
 * Lesson 19: measured, not guessed: rays per second, primitive tests and node visits per ray. */
#include "bench.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "camera.h"
#include "fileio.h"

#define RS_BENCH_CHUNK 1024
#define RS_BENCH_MAX_RAYS (1L << 24)   /* 16.7 million rays: a 384 MiB rays file */

typedef struct bench_job {
    const rs_accel *accel;
    const rs_methods *methods;
    const rs_ray *rays;
    long n;
    float *t;                 /* per ray, when dumping */
    int32_t *prim;
    atomic_long next;
} bench_job;

typedef struct bench_worker {
    pthread_t thread;
    bench_job *job;
    bool started;
    rs_stats stats;
} bench_worker;

static void *cast_rays(void *arg)
{
    bench_worker *w = arg;
    bench_job *job = w->job;
    rs_stats stats = {0};
    for (;;) {
        const long first = atomic_fetch_add(&job->next, RS_BENCH_CHUNK);
        if (first >= job->n) break;
        const long last = first + RS_BENCH_CHUNK < job->n ? first + RS_BENCH_CHUNK : job->n;
        for (long k = first; k < last; k++) {
            rs_hit hit;
            const bool found = rs_accel_intersect(job->accel, &job->rays[k], INFINITY, job->methods, "primary", &hit,
                                                  &stats, NULL);
            if (job->t != NULL) {
                job->t[k] = found ? (float)hit.t : INFINITY;
                job->prim[k] = found ? hit.prim : -1;
            }
        }
    }
    w->stats = stats;
    return NULL;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ((double)ts.tv_nsec * 1e-9);
}

/* One pass over all rays on `threads` threads; returns its wall time. */
static double run_pass(bench_job *job, int threads, rs_stats *stats)
{
    bench_worker *w = calloc((size_t)threads, sizeof *w);
    if (w == NULL) return -1.0;
    atomic_store(&job->next, 0);
    const double start = now_s();
    for (int k = 1; k < threads; k++) {
        w[k].job = job;
        w[k].started = pthread_create(&w[k].thread, NULL, cast_rays, &w[k]) == 0;
    }
    w[0].job = job;
    cast_rays(&w[0]);
    for (int k = 1; k < threads; k++)
        if (w[k].started) pthread_join(w[k].thread, NULL);
    const double elapsed = now_s() - start;
    memset(stats, 0, sizeof *stats);
    for (int k = 0; k < threads; k++) {
        stats->rays += w[k].stats.rays;
        stats->prim_tests += w[k].stats.prim_tests;
        stats->node_visits += w[k].stats.node_visits;
    }
    free(w);
    return elapsed;
}

static float read_f32le(const unsigned char *p)
{
    const uint32_t u = (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static void write_le32(unsigned char *p, uint32_t u)
{
    p[0] = (unsigned char)u;
    p[1] = (unsigned char)(u >> 8);
    p[2] = (unsigned char)(u >> 16);
    p[3] = (unsigned char)(u >> 24);
}

static rs_ray *load_rays(const char *path, long *n, rs_error *err)
{
    long size = 0;
    char *data = rs_read_text_file(path, RS_BENCH_MAX_RAYS * 24, &size, err);
    if (data == NULL) return NULL;
    if (size % 24 != 0 || size == 0) {
        rs_error_set(err, 2, path, NULL, "a rays file holds 24-byte records (6 float32), got %ld bytes", size);
        free(data);
        return NULL;
    }
    *n = size / 24;
    rs_ray *rays = malloc((size_t)*n * sizeof *rays);
    if (rays == NULL) {
        free(data);
        rs_error_set(err, 1, path, NULL, "out of memory for %ld rays", *n);
        return NULL;
    }
    for (long k = 0; k < *n; k++) {
        const unsigned char *p = (const unsigned char *)data + (k * 24);
        float v[6];
        for (int c = 0; c < 6; c++) v[c] = read_f32le(p + (4 * c));
        rays[k].P0 = rs_v3(v[0], v[1], v[2]);
        rays[k].V = rs_v3(v[3], v[4], v[5]);
        if (!rs_vfinite(rays[k].P0) || !rs_vfinite(rays[k].V) || !(rs_length(rays[k].V) > 0.0)) {
            rs_error_set(err, 2, path, NULL, "ray %ld is not finite or has a zero direction", k);
            free(rays);
            free(data);
            return NULL;
        }
    }
    free(data);
    return rays;
}

static bool dump(const char *path, const bench_job *job, rs_error *err)
{
    rs_outfile out;
    if (!rs_outfile_open(&out, path, err)) return false;
    for (long k = 0; k < job->n; k++) {
        unsigned char rec[8];
        uint32_t u;
        memcpy(&u, &job->t[k], sizeof u);
        write_le32(rec, u);
        write_le32(rec + 4, (uint32_t)job->prim[k]);
        if (fwrite(rec, 1, sizeof rec, out.fp) != sizeof rec) {
            rs_outfile_abort(&out);
            rs_error_set(err, 1, path, NULL, "cannot write");
            return false;
        }
    }
    return rs_outfile_commit(&out, err);
}

static int by_value(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

bool rs_bench_run(const rs_scene *scene, const rs_accel *accel, const rs_bench_options *opt,
                  rs_bench_result *out, rs_error *err)
{
    long n = 0;
    rs_ray *rays;
    if (opt->rays_file != NULL) {
        rays = load_rays(opt->rays_file, &n, err);
        if (rays == NULL) return false;
    } else {
        n = (long)opt->width * opt->height;
        rays = malloc((size_t)n * sizeof *rays);
        if (rays == NULL) {
            rs_error_set(err, 1, NULL, NULL, "out of memory for %ld rays", n);
            return false;
        }
        for (int j = 0; j < opt->height; j++)
            for (int i = 0; i < opt->width; i++)
                rays[((long)j * opt->width) + i] = rs_camera_ray(&scene->camera, opt->width, opt->height, i, j, NULL);
    }
    bench_job job = {accel, &opt->methods, rays, n, NULL, NULL, 0};
    if (opt->dump_hits != NULL) {
        job.t = malloc((size_t)n * sizeof *job.t);
        job.prim = malloc((size_t)n * sizeof *job.prim);
    }
    const int reps = opt->reps > 0 ? opt->reps : 1;
    double *times = malloc((size_t)reps * sizeof *times);
    bool ok = times != NULL && (opt->dump_hits == NULL || (job.t != NULL && job.prim != NULL));
    if (!ok) rs_error_set(err, 1, NULL, NULL, "out of memory");
    for (int r = 0; ok && r < reps; r++) {
        times[r] = run_pass(&job, opt->threads > 0 ? opt->threads : 1, &out->stats);
        if (times[r] < 0.0) {
            rs_error_set(err, 1, NULL, NULL, "out of memory");
            ok = false;
        }
    }
    if (ok) {
        qsort(times, (size_t)reps, sizeof *times, by_value);
        out->rays = n;
        out->best_s = times[0];
        out->median_s = (reps % 2) ? times[reps / 2] : 0.5 * (times[(reps / 2) - 1] + times[reps / 2]);
        if (opt->dump_hits != NULL) ok = dump(opt->dump_hits, &job, err);
    }
    free(times);
    free(job.t);
    free(job.prim);
    free(rays);
    return ok;
}
