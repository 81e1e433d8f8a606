/* render.h: the Image() loop: one ray per sample, on several threads.
 * Lesson 01: for each pixel, construct the ray, find the first hit, get its colour. */
#ifndef RS_RENDER_H
#define RS_RENDER_H

#include <stdatomic.h>
#include <stdbool.h>
#include "accel/accel.h"
#include "image.h"
#include "shade.h"

typedef struct rs_render_options {
    int width, height;    /* image size */
    int spp;              /* samples per pixel: a perfect square k² on a k×k sub-grid */
    int threads;          /* worker threads, ≥ 1 */
    rs_methods methods;   /* which of the lecture's tests run */
    bool progress;        /* a progress bar on stderr (after a second) */
    uint32_t *cost;       /* optional, width·height: each pixel's primitive tests + node visits */
} rs_render_options;

/* The first sample of a pixel, as the trace's "hit" reports it. */
typedef struct rs_sample {
    rs_ray ray;          /* the camera ray */
    rs_hit hit;          /* its closest hit */
    rs_shading shading;  /* P, N and colour from GetColor */
} rs_sample;

/* The colour of pixel (i, j): the mean of its spp samples, each a camera ray, a
 * closest hit and GetColor. The same function renders and traces, so a traced
 * colour is the rendered one. */
rs_vec3 rs_render_pixel(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
                        int i, int j, rs_sample *first, rs_stats *stats, rs_trace *tr);

/* Renders the whole image into img (allocated here; free with rs_image_free).
 * The result does not depend on the thread count. False with err on failure. */
bool rs_render(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
               rs_image *img, rs_stats *stats, rs_error *err);

/* rs_render that another thread may stop: once *cancel turns true the workers stop at
 * their next row and it fails (status 1, "cancelled", img freed). raystep serve sets
 * it when the client goes away. cancel NULL: rs_render itself. */
bool rs_render_cancellable(const rs_scene *scene, const rs_accel *accel, const rs_render_options *opt,
                           const atomic_bool *cancel, rs_image *img, rs_stats *stats, rs_error *err);

#endif
