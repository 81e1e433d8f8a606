/* serve_api.c: the handlers of `raystep serve`'s API (routed by serve.c), whose
 * images and traces are those `raystep render` and `raystep trace` write.
 *
 *   GET /api/render?size=&accel=&sphere=&triangle=&spp=...   the PNG of render -o
 *   GET /api/heatmap?...&heatmap-max=N                        the PNG of render --heatmap
 *   GET /api/stats?...                                        the JSON of render --stats
 *   GET /api/trace?pixel=I,J&accel=&sphere=&triangle=...      the JSON of trace (byte for byte)
 *   GET /api/scene, PUT /api/scene                            the scene's text; a new one (--writable)
 *   GET /api/lessons                                          the scenes served
 *   GET /api/lesson?lesson=NAME                               its lesson.json (title, text, traced pixels),
 *                                                             the built texts when there are (serve_lesson.c)
 *   GET /api/hit?pixel=I,J&...                                what the pixel's ray hits (the studio's hover)
 *   GET /api/costliest?...                                    the costliest pixels of the cost map
 * Lesson: none. */
#include "serve_api.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "fileio.h"
#include "heatmap.h"
#include "i18n.h"
#include "image.h"
#include "shapes/shape.h"
#include "suggest.h"
#include "trace_pixel.h"

/* Renders run one at a time (each on every core); this many more may wait, then 503. */
enum { MAX_QUEUED_RENDERS = 8 };

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ((double)ts.tv_sec * 1e3) + ((double)ts.tv_nsec * 1e-6);
}

/* The scene a request names (?lesson=NAME; the first without one), or NULL after an
 * error reply. */
static rs_served_scene *pick_scene(rs_server *sv, const rs_serve_query *q, rs_reply *r)
{
    if (q->lesson == NULL) return &sv->scenes[0];
    for (int k = 0; k < sv->n_scenes; k++)
        if (strcmp(sv->scenes[k].name, q->lesson) == 0) return &sv->scenes[k];
    const char *names[RS_SERVE_MAX_LESSONS];
    for (int k = 0; k < sv->n_scenes; k++) names[k] = sv->scenes[k].name;
    const char *near = rs_suggest_nearest(q->lesson, names, sv->n_scenes);
    if (near != NULL) rs_reply_errorf(r, 404, "no lesson '%s' (did you mean %s?)", q->lesson, near);
    else rs_reply_errorf(r, 404, "no lesson '%s'", q->lesson);
    return NULL;
}

/* The scene a request names, held for reading (*s, to release with
 * rs_served_scene_release), or NULL after an error reply. */
static const rs_scene *take_scene(rs_server *sv, const rs_serve_query *q, rs_reply *r, rs_served_scene **s)
{
    *s = pick_scene(sv, q, r);
    if (*s == NULL) return NULL;
    rs_error err = {0};
    const rs_scene *scene = rs_served_scene_acquire(*s, &err);
    if (scene == NULL) rs_reply_fail(r, &err);
    return scene;
}

static void fill_options(const rs_server *sv, const rs_serve_query *q, const rs_scene *scene, rs_render_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->width = q->opt.width > 0 ? q->opt.width : scene->width;
    opt->height = q->opt.height > 0 ? q->opt.height : scene->height;
    opt->spp = q->opt.spp;
    opt->methods = q->opt.methods;
    opt->threads = sv->threads;
}

/* A request about one pixel (what: "trace", "hit"): its scene held (*s, to release) and
 * the render options, or NULL after an error reply (no pixel given, or no scene). */
static const rs_scene *take_pixel_request(rs_server *sv, const rs_serve_query *q, const char *what, rs_reply *r,
                                          rs_served_scene **s, rs_render_options *opt)
{
    if (!q->opt.have_pixel) {
        rs_reply_errorf(r, 400, "%s needs --pixel I,J", what); /* as the command line says it */
        return NULL;
    }
    const rs_scene *scene = take_scene(sv, q, r, s);
    if (scene != NULL) fill_options(sv, q, scene, opt);
    return scene;
}

void rs_api_trace(rs_server *sv, const rs_serve_query *q, rs_reply *r)
{
    rs_served_scene *s = NULL;
    rs_render_options opt;
    const rs_scene *scene = take_pixel_request(sv, q, "trace", r, &s, &opt);
    if (scene == NULL) return;
    rs_error err = {0};
    char *text = NULL;
    bool owned[RS_ACCEL_COUNT] = {false};
    rs_accel *accels[RS_ACCEL_COUNT] = {NULL};
    const int first = q->opt.accel_all ? 0 : (int)q->opt.accel, last = q->opt.accel_all ? RS_ACCEL_COUNT - 1 : (int)q->opt.accel;
    bool built = true;
    for (int k = first; k <= last && built; k++) {
        accels[k] = rs_served_scene_accel(s, (rs_accel_kind)k, &q->opt.accel_opt, &owned[k], &err);
        built = accels[k] != NULL;
    }
    bool agree = true;
    if (built && q->opt.accel_all)
        text = rs_trace_pixel_all(scene, accels, &opt, s->path, q->opt.pixel_i, q->opt.pixel_j, q->opt.max_steps, &agree, stderr, &err);
    else if (built)
        text = rs_trace_pixel(scene, accels[q->opt.accel], &opt, s->path, q->opt.pixel_i, q->opt.pixel_j, q->opt.max_steps, &err);
    for (int k = 0; k < RS_ACCEL_COUNT; k++)
        if (owned[k]) rs_accel_destroy(accels[k]);
    rs_served_scene_release(s);
    if (text == NULL) {
        rs_reply_fail(r, &err);
        return;
    }
    /* The CLI ends the file with a newline; so does this answer. */
    size_t len = strlen(text);
    char *body = realloc(text, len + 2);
    if (body == NULL) {
        free(text);
        rs_reply_errorf(r, 500, "out of memory");
        return;
    }
    memcpy(body + len, "\n", 2);
    rs_reply_set(r, 200, body, len + 1, "application/json");
}

/* A PNG in memory, the bytes rs_png_write would put in a file. */
static bool png_bytes(const rs_image *img, rs_reply *r)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    rs_error err = {0};
    bool ok = fp != NULL && rs_png_write_fp(fp, img, &err);
    if (fp != NULL && fclose(fp) != 0) ok = false;
    if (!ok) {
        free(buf);
        if (err.msg[0] != '\0') rs_reply_fail(r, &err);
        else rs_reply_errorf(r, 500, "out of memory writing the PNG");
        return false;
    }
    rs_reply_set(r, 200, buf, len, "image/png");
    return true;
}

/* Waits for the render slot: false (503) when too many wait already, or (no reply:
 * nobody reads it) once *gone says the client left while waiting. */
static bool enter_render(rs_server *sv, const atomic_bool *gone, rs_reply *r)
{
    pthread_mutex_lock(&sv->queue_lock);
    if (sv->queued >= MAX_QUEUED_RENDERS + 1) {
        pthread_mutex_unlock(&sv->queue_lock);
        rs_reply_errorf(r, 503, "busy: %d renders are waiting already, try again", MAX_QUEUED_RENDERS);
        return false;
    }
    sv->queued++;
    bool left = false;
    while (sv->rendering && !left) {
        /* A short wait, then a look at the client: one who left gives up the place. */
        struct timespec until;
        clock_gettime(CLOCK_REALTIME, &until);
        until.tv_nsec += 50 * 1000 * 1000;
        if (until.tv_nsec >= 1000 * 1000 * 1000) {
            until.tv_sec++;
            until.tv_nsec -= 1000 * 1000 * 1000;
        }
        pthread_cond_timedwait(&sv->turn, &sv->queue_lock, &until);
        left = gone != NULL && atomic_load(gone);
    }
    if (left) sv->queued--;
    else sv->rendering = true;
    pthread_mutex_unlock(&sv->queue_lock);
    if (left) rs_reply_errorf(r, 500, "the render was cancelled");
    return !left;
}

static void leave_render(rs_server *sv)
{
    pthread_mutex_lock(&sv->queue_lock);
    sv->rendering = false;
    sv->queued--;
    pthread_cond_signal(&sv->turn);
    pthread_mutex_unlock(&sv->queue_lock);
}

/* The studio's "costliest pixels": this many, each one click from its trace. */
enum { N_COSTLIEST = 8 };

/* The N_COSTLIEST pixels of highest cost (ties: the first in reading order), as JSON. */
static void costliest_reply(const rs_render_options *opt, const rs_accel *accel, rs_reply *r)
{
    long best[N_COSTLIEST];
    int n = 0;
    const long pixels = (long)opt->width * opt->height;
    for (long p = 0; p < pixels; p++) {
        /* Insertion into the short sorted list: cost down, then reading order. */
        int at = n;
        while (at > 0 && opt->cost[p] > opt->cost[best[at - 1]]) at--;
        if (at >= N_COSTLIEST) continue;
        if (n < N_COSTLIEST) n++;
        memmove(&best[at + 1], &best[at], (size_t)(n - 1 - at) * sizeof best[0]);
        best[at] = p;
    }
    char text[2048];
    size_t len = (size_t)snprintf(text, sizeof text, "{\"accel\": \"%s\", \"pixels\": [",
                                  rs_accel_kind_name(rs_accel_get_kind(accel)));
    for (int k = 0; k < n; k++)
        len += (size_t)snprintf(text + len, sizeof text - len, "%s{\"pixel\": [%ld, %ld], \"cost\": %u}", k > 0 ? ", " : "",
                                best[k] % opt->width, best[k] / opt->width, (unsigned)opt->cost[best[k]]);
    snprintf(text + len, sizeof text - len, "]}\n");
    rs_reply_text(r, 200, text, "application/json");
}

void rs_api_render(rs_server *sv, const rs_serve_query *q, rs_api_want want, int fd, rs_reply *r)
{
    rs_served_scene *s = NULL;
    const rs_scene *scene = take_scene(sv, q, r, &s);
    if (scene == NULL) return;
    rs_error err = {0};
    bool owned = false;
    rs_accel *accel = rs_served_scene_accel(s, q->opt.accel, &q->opt.accel_opt, &owned, &err);
    if (accel == NULL) {
        rs_served_scene_release(s);
        rs_reply_fail(r, &err);
        return;
    }
    rs_render_options opt;
    fill_options(sv, q, scene, &opt);
    const size_t pixels = (size_t)opt.width * (size_t)opt.height;
    if (want != RS_API_IMAGE) opt.cost = calloc(pixels, sizeof *opt.cost); /* the cost map, stats, the costliest */
    rs_image img = {0, 0, NULL};
    rs_stats stats = {0};
    /* Watched from before its turn: a client that leaves the queue costs no render. */
    rs_serve_watch watch;
    rs_serve_watch_start(&watch, fd);
    const atomic_bool *cancel = watch.started ? &watch.gone : NULL;
    if (want != RS_API_IMAGE && opt.cost == NULL) {
        rs_reply_errorf(r, 500, "out of memory for the heatmap");
    } else if (enter_render(sv, cancel, r)) {
        const double start = now_ms();
        const bool ok = rs_render_cancellable(scene, accel, &opt, cancel, &img, &stats, &err);
        const double cast_ms = now_ms() - start;
        leave_render(sv);
        if (!ok && cancel != NULL && atomic_load(cancel))
            fprintf(stderr, _("raystep serve: a %dx%d render cancelled: its client left\n"), opt.width, opt.height);
        if (!ok) {
            rs_reply_fail(r, &err);
        } else if (want == RS_API_IMAGE) {
            png_bytes(&img, r);
        } else if (want == RS_API_COSTLIEST) {
            costliest_reply(&opt, accel, r);
        } else if (want == RS_API_HEATMAP) {
            rs_image map = {0, 0, NULL};
            if (rs_heatmap_image(opt.cost, opt.width, opt.height, (uint32_t)q->opt.heatmap_max, &map)) png_bytes(&map, r);
            else rs_reply_errorf(r, 500, "out of memory for the heatmap");
            if (map.rgb != NULL) rs_image_free(&map);
        } else {
            /* The fields of render --stats. */
            char text[1024];
            const double rays = stats.rays > 0 ? (double)stats.rays : 1.0;
            snprintf(text, sizeof text,
                     "{\n  \"accel\": \"%s\",\n  \"pixels\": %ld,\n  \"rays\": %llu,\n  \"primitive_tests\": %llu,\n"
                     "  \"node_visits\": %llu,\n  \"primitive_tests_per_ray\": %.6g,\n  \"node_visits_per_ray\": %.6g,\n"
                     "  \"build_ms\": %.3f,\n  \"cast_ms\": %.3f\n}\n",
                     rs_accel_kind_name(rs_accel_get_kind(accel)), (long)pixels, (unsigned long long)stats.rays,
                     (unsigned long long)stats.prim_tests, (unsigned long long)stats.node_visits,
                     (double)stats.prim_tests / rays, (double)stats.node_visits / rays, rs_accel_build_ms(accel), cast_ms);
            rs_reply_text(r, 200, text, "application/json");
        }
        if (ok) rs_image_free(&img);
    }
    rs_serve_watch_stop(&watch);
    free(opt.cost);
    if (owned) rs_accel_destroy(accel);
    rs_served_scene_release(s);
}

/* What pixel I,J hits, for the studio's hover: the closest hit of its first sample (the
 * pixel centre at spp 1), one ray, no trace recorded. */
void rs_api_hit(rs_server *sv, const rs_serve_query *q, rs_reply *r)
{
    rs_served_scene *s = NULL;
    rs_render_options opt;
    const rs_scene *scene = take_pixel_request(sv, q, "hit", r, &s, &opt);
    if (scene == NULL) return;
    rs_error err = {0};
    const int i = q->opt.pixel_i, j = q->opt.pixel_j;
    bool owned = false;
    rs_accel *accel = NULL;
    if (i >= opt.width || j >= opt.height)
        rs_error_set(&err, 2, NULL, NULL, "--pixel %d,%d is outside the %dx%d image", i, j, opt.width, opt.height);
    else
        accel = rs_served_scene_accel(s, q->opt.accel, &q->opt.accel_opt, &owned, &err);
    if (accel == NULL) {
        rs_served_scene_release(s);
        rs_reply_fail(r, &err);
        return;
    }
    rs_sample first;
    rs_stats stats = {0};
    rs_render_pixel(scene, accel, &opt, i, j, &first, &stats, NULL);
    char text[1024];
    size_t n = (size_t)snprintf(text, sizeof text, "{\"pixel\": [%d, %d], \"object\": %d", i, j, first.hit.object);
    if (first.hit.object >= 0) {
        const rs_object *o = &scene->objects[first.hit.object];
        n += (size_t)snprintf(text + n, sizeof text - n, ", \"type\": \"%s\", \"name\": ", o->is_mesh ? "mesh" : rs_shape_type_name(o->type));
        rs_put_json_string(text, sizeof text, &n, o->name);
        n += (size_t)snprintf(text + n, sizeof text - n, ", \"t\": %.17g", first.hit.t);
    }
    snprintf(text + n, sizeof text - n, ", \"rays\": %llu, \"primitive_tests\": %llu}\n", (unsigned long long)stats.rays,
             (unsigned long long)stats.prim_tests);
    if (owned) rs_accel_destroy(accel);
    rs_served_scene_release(s);
    rs_reply_text(r, 200, text, "application/json");
}

/* The lesson.json beside a served scene, into path; whether there is one. */
static bool lesson_file(const rs_served_scene *s, char *path, size_t size)
{
    const char *slash = strrchr(s->path, '/');
    const int dir_len = slash != NULL ? (int)(slash - s->path) : 1;
    snprintf(path, size, "%.*s/lesson.json", dir_len, slash != NULL ? s->path : ".");
    return access(path, R_OK) == 0;
}

/* The lesson.json beside the scene (a lesson's title, text and traced pixels). */
void rs_api_lesson(rs_server *sv, const rs_serve_query *q, rs_reply *r)
{
    rs_served_scene *s = pick_scene(sv, q, r);
    if (s == NULL) return;
    char path[4096];
    rs_error err = {0};
    long size = 0;
    char *text = lesson_file(s, path, sizeof path) ? rs_read_text_file(path, RS_SERVE_MAX_BODY, &size, &err) : NULL;
    char *built = text != NULL ? rs_built_lesson(path, text) : NULL;   /* its placeholders filled (serve_lesson.c) */
    if (built != NULL) {
        free(text);
        text = built;
        size = (long)strlen(built);
    }
    if (text != NULL) rs_reply_set(r, 200, text, (size_t)size, "application/json");
    else if (err.msg[0] != '\0') rs_reply_fail(r, &err);
    else rs_reply_errorf(r, 404, "no lesson.json beside %s", s->path);
}

void rs_api_get_scene(rs_server *sv, const rs_serve_query *q, rs_reply *r)
{
    rs_served_scene *s = pick_scene(sv, q, r);
    if (s == NULL) return;
    rs_error err = {0};
    long size = 0;
    char *text = rs_read_text_file(s->path, RS_SERVE_MAX_BODY, &size, &err);
    if (text == NULL) rs_reply_fail(r, &err);
    else rs_reply_set(r, 200, text, (size_t)size, "application/json");
}

void rs_api_put_scene(rs_server *sv, const rs_serve_query *q, const char *body, size_t len, rs_reply *r)
{
    rs_served_scene *s = pick_scene(sv, q, r);
    if (s == NULL) return;
    if (!sv->writable) {
        rs_reply_errorf(r, 403, "the scene is read-only: start raystep serve with --writable to save it from the page");
        return;
    }
    if (len > 0 && memchr(body, '\0', len) != NULL) {
        rs_reply_errorf(r, 400, "the scene holds a NUL byte");
        return;
    }
    rs_error err = {0};
    if (!rs_served_scene_replace(s, body != NULL ? body : "", len, &err)) rs_reply_fail(r, &err);
    else rs_reply_text(r, 200, "{\"saved\": true}\n", "application/json");
}

void rs_api_lessons(const rs_server *sv, rs_reply *r)
{
    size_t cap = 64 + (size_t)sv->n_scenes * 1100, n = 0;
    char *buf = malloc(cap);
    if (buf == NULL) {
        rs_reply_errorf(r, 500, "out of memory");
        return;
    }
    n += (size_t)snprintf(buf, cap, "{\"lessons\": [");
    for (int k = 0; k < sv->n_scenes; k++) {
        n += (size_t)snprintf(buf + n, cap - n, "%s{\"name\": ", k > 0 ? ", " : "");
        rs_put_json_string(buf, cap, &n, sv->scenes[k].name);
        n += (size_t)snprintf(buf + n, cap - n, ", \"scene\": ");
        rs_put_json_string(buf, cap, &n, sv->scenes[k].path);
        char lesson[4096];
        n += (size_t)snprintf(buf + n, cap - n, ", \"has_lesson\": %s}",
                              lesson_file(&sv->scenes[k], lesson, sizeof lesson) ? "true" : "false");
    }
    n += (size_t)snprintf(buf + n, cap - n, "]}\n");
    rs_reply_set(r, 200, buf, n, "application/json");
}
