/* embree_bench.c: the reference beside `raystep bench`: the same scene, the same rays,
 * cast with Intel Embree 3's single-ray rtcIntersect1 on N threads.
 * Lesson 15 (the BVH) and 19 (measured, not guessed): what a production BVH does.
 *
 *   embree_bench SCENE.json [--threads N] [--reps R] [--size WxH] [--rays FILE] [--dump-hits FILE]
 *                [--write-rays FILE]
 *
 * The scene is loaded with raystep's own loader (linked from the build objects), so
 * the triangles and their order are raystep's: primitive k is Embree's primID k.
 * Only triangle scenes are accepted. Camera rays come from rs_camera_ray (the
 * lecture's construction, in double) and are rounded to float for Embree. Prints one
 * JSON line with the fields of `raystep bench`; Embree has no counters, so
 * primitive_tests_per_ray and node_visits_per_ray are null. --dump-hits writes the
 * format of `raystep bench --dump-hits`; --write-rays the rays it cast (camera rays
 * rounded to float) in the format of `raystep bench --rays`, so that raystep and
 * brute force can be run on exactly Embree's rays. The scene is built with
 * RTC_BUILD_QUALITY_HIGH (issue 17 compares against Embree's high-quality build).
 * Optional: built by `make bench` only when Embree 3 is installed; raystep never
 * depends on it. */
#include <embree3/rtcore.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../../src/camera.h"
#include "../../src/fileio.h"
#include "../../src/scene.h"

#define CHUNK 1024

typedef struct job {
    RTCScene scene;
    const float *rays;        /* 6 floats per ray */
    long n;
    float *t;                 /* per ray, when dumping */
    int32_t *prim;
    const int32_t *prim_of_tri;
    atomic_long next;
} job;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ((double)ts.tv_nsec * 1e-9);
}

static void *cast(void *arg)
{
    job *j = arg;
    struct RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (;;) {
        const long first = atomic_fetch_add(&j->next, CHUNK);
        if (first >= j->n) break;
        const long last = first + CHUNK < j->n ? first + CHUNK : j->n;
        for (long k = first; k < last; k++) {
            const float *r = j->rays + (6 * k);
            struct RTCRayHit rh;
            rh.ray.org_x = r[0]; rh.ray.org_y = r[1]; rh.ray.org_z = r[2];
            rh.ray.dir_x = r[3]; rh.ray.dir_y = r[4]; rh.ray.dir_z = r[5];
            rh.ray.tnear = 1e-6f;          /* raystep's RS_T_EPS */
            rh.ray.tfar = INFINITY;
            rh.ray.time = 0.0f;
            rh.ray.mask = 0xFFFFFFFFu;
            rh.ray.id = 0;
            rh.ray.flags = 0;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(j->scene, &ctx, &rh);
            if (j->t != NULL) {
                const bool found = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                j->t[k] = found ? rh.ray.tfar : INFINITY;
                j->prim[k] = found ? j->prim_of_tri[rh.hit.primID] : -1;
            }
        }
    }
    return NULL;
}

static double pass(job *j, int threads)
{
    pthread_t th[256];
    bool started[256] = {false};
    atomic_store(&j->next, 0);
    const double start = now_s();
    for (int k = 1; k < threads; k++) started[k] = pthread_create(&th[k], NULL, cast, j) == 0;
    cast(j);
    for (int k = 1; k < threads; k++)
        if (started[k]) pthread_join(th[k], NULL);
    return now_s() - start;
}

static int by_value(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static float *read_rays(const char *path, long *n)
{
    rs_error err = {0};
    long size = 0;
    char *data = rs_read_text_file(path, (1L << 26) * 24, &size, &err);
    if (data == NULL || size % 24 != 0 || size == 0) {
        fprintf(stderr, "embree_bench: %s: not a rays file (24-byte records)\n", path);
        exit(2);
    }
    *n = size / 24;
    float *rays = malloc((size_t)size);
    if (rays == NULL) exit(1);
    memcpy(rays, data, (size_t)size);   /* little-endian float32, as on x86 */
    free(data);
    return rays;
}

static void write_hits(const char *path, const job *j)
{
    FILE *fp = fopen(path, "wb");
    if (fp == NULL) {
        fprintf(stderr, "embree_bench: %s: cannot write\n", path);
        exit(1);
    }
    for (long k = 0; k < j->n; k++) {
        fwrite(&j->t[k], 4, 1, fp);
        fwrite(&j->prim[k], 4, 1, fp);
    }
    fclose(fp);
}

static void usage(void)
{
    fprintf(stderr, "usage: embree_bench SCENE.json [--threads N] [--reps R] [--size WxH] [--rays FILE] "
                    "[--dump-hits FILE] [--write-rays FILE]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    if (argc < 2) usage();
    const char *scene_path = argv[1], *rays_path = NULL, *dump_path = NULL, *write_rays_path = NULL;
    int threads = 1, reps = 5, width = 0, height = 0;
    for (int a = 2; a < argc; a++) {
        if (a + 1 >= argc) usage();
        if (strcmp(argv[a], "--threads") == 0) threads = atoi(argv[++a]);
        else if (strcmp(argv[a], "--reps") == 0) reps = atoi(argv[++a]);
        else if (strcmp(argv[a], "--rays") == 0) rays_path = argv[++a];
        else if (strcmp(argv[a], "--dump-hits") == 0) dump_path = argv[++a];
        else if (strcmp(argv[a], "--write-rays") == 0) write_rays_path = argv[++a];
        else if (strcmp(argv[a], "--size") == 0) {
            if (sscanf(argv[++a], "%dx%d", &width, &height) != 2) usage();
        } else usage();
    }
    if (threads < 1 || threads > 256 || reps < 1) usage();
    rs_error err = {0};
    rs_scene *scene = rs_scene_load(scene_path, NULL, &err);
    if (scene == NULL) {
        fprintf(stderr, "embree_bench: %s: %s\n", scene_path, err.msg);
        return err.status ? err.status : 1;
    }
    if (scene->n_tris != scene->n_prims) {
        fprintf(stderr, "embree_bench: %s: only triangles and meshes are supported\n", scene_path);
        return 2;
    }
    if (width <= 0) {
        width = scene->width;
        height = scene->height;
    }

    char config[64];
    snprintf(config, sizeof config, "threads=%d", threads);
    RTCDevice device = rtcNewDevice(config);
    if (device == NULL) {
        fprintf(stderr, "embree_bench: rtcNewDevice failed\n");
        return 1;
    }
    const double build_start = now_s();
    RTCScene rscene = rtcNewScene(device);
    rtcSetSceneBuildQuality(rscene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    float *vb = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                        (size_t)scene->n_vertices);
    unsigned *ib = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                           (size_t)scene->n_tris);
    int32_t *prim_of_tri = malloc((size_t)scene->n_tris * sizeof *prim_of_tri);
    if (vb == NULL || ib == NULL || prim_of_tri == NULL) return 1;
    for (int v = 0; v < scene->n_vertices; v++) {
        vb[(3 * v) + 0] = (float)scene->vertices[v].x;
        vb[(3 * v) + 1] = (float)scene->vertices[v].y;
        vb[(3 * v) + 2] = (float)scene->vertices[v].z;
    }
    /* Embree's primID follows the index buffer: write it in raystep's primitive order. */
    for (int k = 0; k < scene->n_prims; k++) {
        const rs_tri *t = &scene->tris[rs_prim_index(scene->prims[k])];
        for (int c = 0; c < 3; c++) ib[(3 * k) + c] = (unsigned)t->v[c];
        prim_of_tri[k] = k;
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(rscene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(rscene);
    const double build_ms = (now_s() - build_start) * 1e3;

    long n = 0;
    float *rays;
    if (rays_path != NULL) {
        rays = read_rays(rays_path, &n);
    } else {
        n = (long)width * height;
        rays = malloc((size_t)n * 6 * sizeof *rays);
        if (rays == NULL) return 1;
        for (int j = 0; j < height; j++)
            for (int i = 0; i < width; i++) {
                const rs_ray r = rs_camera_ray(&scene->camera, width, height, i, j, NULL);
                float *f = rays + (6 * (((long)j * width) + i));
                f[0] = (float)r.P0.x; f[1] = (float)r.P0.y; f[2] = (float)r.P0.z;
                f[3] = (float)r.V.x;  f[4] = (float)r.V.y;  f[5] = (float)r.V.z;
            }
    }
    if (write_rays_path != NULL) {
        FILE *fp = fopen(write_rays_path, "wb");
        if (fp == NULL || fwrite(rays, 6 * sizeof *rays, (size_t)n, fp) != (size_t)n || fclose(fp) != 0) {
            fprintf(stderr, "embree_bench: %s: cannot write\n", write_rays_path);
            return 1;
        }
    }
    job j = {rscene, rays, n, NULL, NULL, prim_of_tri, 0};
    if (dump_path != NULL) {
        j.t = malloc((size_t)n * sizeof *j.t);
        j.prim = malloc((size_t)n * sizeof *j.prim);
        if (j.t == NULL || j.prim == NULL) return 1;
    }
    double *times = malloc((size_t)reps * sizeof *times);
    if (times == NULL) return 1;
    for (int r = 0; r < reps; r++) times[r] = pass(&j, threads);
    qsort(times, (size_t)reps, sizeof *times, by_value);
    const double median = (reps % 2) ? times[reps / 2] : 0.5 * (times[(reps / 2) - 1] + times[reps / 2]);
    printf("{\"accel\": \"embree\", \"threads\": %d, \"rays\": %ld, \"primitives\": %d, \"build_ms\": %.3f, "
           "\"mrays_best\": %.6g, \"mrays_median\": %.6g, \"primitive_tests_per_ray\": null, "
           "\"node_visits_per_ray\": null, \"accel_bytes\": null, \"reps\": %d}\n",
           threads, n, scene->n_prims, build_ms, (double)n / times[0] * 1e-6, (double)n / median * 1e-6, reps);
    if (dump_path != NULL) write_hits(dump_path, &j);
    free(times);
    free(j.t);
    free(j.prim);
    free(rays);
    free(prim_of_tri);
    rtcReleaseScene(rscene);
    rtcReleaseDevice(device);
    rs_scene_destroy(scene);
    return 0;
}
