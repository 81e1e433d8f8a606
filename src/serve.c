/* serve.c: `raystep serve`, the HTTP side: libmicrohttpd parses every request (no HTTP
 * parsing here); this file routes it to an embedded viewer file or to the API, whose
 * images and traces are those `raystep render` and `raystep trace` write.
 *
 *   GET /api/render?size=&accel=&sphere=&triangle=&spp=...   the PNG of render -o
 *   GET /api/heatmap?...&heatmap-max=N                        the PNG of render --heatmap
 *   GET /api/stats?...                                        the JSON of render --stats
 *   GET /api/trace?pixel=I,J&accel=&sphere=&triangle=...      the JSON of trace (byte for byte)
 *   GET /api/scene, PUT /api/scene                            the scene's text; a new one (--writable)
 *   GET /api/lessons                                          the scenes served
 *   GET /api/lesson?lesson=NAME                               its lesson.json (title, text, traced pixels)
 *   GET /api/hit?pixel=I,J&...                                what the pixel's ray hits (the studio's hover)
 *   GET /api/costliest?...                                    the costliest pixels of the cost map
 * Errors: {"error": the CLI's message, "status": its exit status, ...} with 4xx/5xx.
 * Lesson: none. */
#define _DEFAULT_SOURCE /* DT_DIR, strdup */
#include "serve.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "assets.h"
#include "fileio.h"
#include "heatmap.h"
#include "html.h"
#include "i18n.h"
#include "image.h"
#include "serve_int.h"
#include "shapes/shape.h"
#include "suggest.h"
#include "trace_pixel.h"

extern char **environ;

/* Renders run one at a time (each on every core); this many more may wait, then 503. */
enum { MAX_QUEUED_RENDERS = 8, MAX_LESSONS = 256, MAX_CONNECTIONS = 128 };
/* A body over RS_SERVE_MAX_BODY is read and dropped up to this size, then cut off. */
#define DISCARD_LIMIT (8ull * RS_SERVE_MAX_BODY)

typedef struct server {
    rs_served_scene *scenes;
    int n_scenes;
    bool writable;
    int threads;
    pthread_mutex_t queue_lock; /* guards rendering and queued */
    pthread_cond_t turn;        /* signalled when a render ends */
    bool rendering;
    int queued;                 /* the render running and those waiting */
} server;

/* A reply being built: status, bytes, type. */
typedef struct reply {
    unsigned code;
    char *body;
    size_t len;
    const char *type;
} reply;

/* One connection's request body, gathered across the handler's calls. */
typedef struct request {
    char *body;
    size_t len;
    bool too_large;
    bool answered;
} request;

/* ---- JSON bits ---------------------------------------------------------------- */

/* Appends s as a JSON string literal to buf (of size cap, used so far *n). */
static void put_json_string(char *buf, size_t cap, size_t *n, const char *s)
{
    if (*n + 1 < cap) buf[(*n)++] = '"';
    for (const unsigned char *p = (const unsigned char *)s; *p != '\0' && *n + 8 < cap; p++) {
        if (*p == '"' || *p == '\\') {
            buf[(*n)++] = '\\';
            buf[(*n)++] = (char)*p;
        } else if (*p < 0x20) {
            *n += (size_t)snprintf(buf + *n, cap - *n, "\\u%04x", *p);
        } else {
            buf[(*n)++] = (char)*p;
        }
    }
    if (*n + 1 < cap) buf[(*n)++] = '"';
    buf[*n] = '\0';
}

static void set_reply(reply *r, unsigned code, char *body, size_t len, const char *type)
{
    free(r->body);
    r->code = code;
    r->body = body;
    r->len = len;
    r->type = type;
}

/* An error reply: the CLI's message (as rs_error_format words it, without "raystep: "),
 * and where it points: the file, line and column, the JSON path. */
static void error_reply(reply *r, unsigned code, const rs_error *err)
{
    char msg[1024];
    rs_error_format(err, msg, sizeof msg);
    const size_t cap = 4096;
    char *buf = malloc(cap);
    if (buf == NULL) {
        set_reply(r, 500, NULL, 0, "application/json");
        return;
    }
    size_t n = 0;
    n += (size_t)snprintf(buf + n, cap - n, "{\"error\": ");
    put_json_string(buf, cap, &n, msg);
    n += (size_t)snprintf(buf + n, cap - n, ", \"status\": %d", err->status != 0 ? err->status : 1);
    if (err->file[0] != '\0') {
        n += (size_t)snprintf(buf + n, cap - n, ", \"file\": ");
        put_json_string(buf, cap, &n, err->file);
    }
    if (err->line > 0) n += (size_t)snprintf(buf + n, cap - n, ", \"line\": %d", err->line);
    if (err->col > 0) n += (size_t)snprintf(buf + n, cap - n, ", \"col\": %d", err->col);
    if (err->path[0] != '\0') {
        n += (size_t)snprintf(buf + n, cap - n, ", \"path\": ");
        put_json_string(buf, cap, &n, err->path);
    }
    n += (size_t)snprintf(buf + n, cap - n, "}\n");
    set_reply(r, code, buf, n, "application/json");
}

/* An error reply from a message of this file (translated here, like rs_error_set's). */
static void error_replyf(reply *r, unsigned code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void error_replyf(reply *r, unsigned code, const char *fmt, ...)
{
    rs_error err;
    memset(&err, 0, sizeof err);
    err.status = code >= 500 ? 1 : 2;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err.msg, sizeof err.msg, _(fmt), ap); /* English in the source, as rs_error_set */
    va_end(ap);
    error_reply(r, code, &err);
}

/* Status 2 (bad input) is the client's fault, status 1 the server's. */
static void fail_reply(reply *r, const rs_error *err) { error_reply(r, err->status == 2 ? 400 : 500, err); }

static void text_reply(reply *r, unsigned code, const char *text, const char *type)
{
    char *copy = strdup(text);
    if (copy == NULL) error_replyf(r, 500, "out of memory");
    else set_reply(r, code, copy, strlen(copy), type);
}

/* ---- the API ---------------------------------------------------------------- */

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ((double)ts.tv_sec * 1e3) + ((double)ts.tv_nsec * 1e-6);
}

/* The scene a request names (?lesson=NAME; the first without one), or NULL after an
 * error reply. */
static rs_served_scene *pick_scene(server *sv, const rs_serve_query *q, reply *r)
{
    if (q->lesson == NULL) return &sv->scenes[0];
    for (int k = 0; k < sv->n_scenes; k++)
        if (strcmp(sv->scenes[k].name, q->lesson) == 0) return &sv->scenes[k];
    const char *names[MAX_LESSONS];
    for (int k = 0; k < sv->n_scenes; k++) names[k] = sv->scenes[k].name;
    const char *near = rs_suggest_nearest(q->lesson, names, sv->n_scenes);
    if (near != NULL) error_replyf(r, 404, "no lesson '%s' (did you mean %s?)", q->lesson, near);
    else error_replyf(r, 404, "no lesson '%s'", q->lesson);
    return NULL;
}

/* The scene a request names, held for reading (*s, to release with
 * rs_served_scene_release), or NULL after an error reply. */
static const rs_scene *take_scene(server *sv, const rs_serve_query *q, reply *r, rs_served_scene **s)
{
    *s = pick_scene(sv, q, r);
    if (*s == NULL) return NULL;
    rs_error err = {0};
    const rs_scene *scene = rs_served_scene_acquire(*s, &err);
    if (scene == NULL) fail_reply(r, &err);
    return scene;
}

static void fill_options(const server *sv, const rs_serve_query *q, const rs_scene *scene, rs_render_options *opt)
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
static const rs_scene *take_pixel_request(server *sv, const rs_serve_query *q, const char *what, reply *r,
                                          rs_served_scene **s, rs_render_options *opt)
{
    if (!q->opt.have_pixel) {
        error_replyf(r, 400, "%s needs --pixel I,J", what); /* as the command line says it */
        return NULL;
    }
    const rs_scene *scene = take_scene(sv, q, r, s);
    if (scene != NULL) fill_options(sv, q, scene, opt);
    return scene;
}

static void api_trace(server *sv, const rs_serve_query *q, reply *r)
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
        fail_reply(r, &err);
        return;
    }
    /* The CLI ends the file with a newline; so does this answer. */
    size_t len = strlen(text);
    char *body = realloc(text, len + 2);
    if (body == NULL) {
        free(text);
        error_replyf(r, 500, "out of memory");
        return;
    }
    memcpy(body + len, "\n", 2);
    set_reply(r, 200, body, len + 1, "application/json");
}

/* A PNG in memory, the bytes rs_png_write would put in a file. */
static bool png_bytes(const rs_image *img, reply *r)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    rs_error err = {0};
    bool ok = fp != NULL && rs_png_write_fp(fp, img, &err);
    if (fp != NULL && fclose(fp) != 0) ok = false;
    if (!ok) {
        free(buf);
        if (err.msg[0] != '\0') fail_reply(r, &err);
        else error_replyf(r, 500, "out of memory writing the PNG");
        return false;
    }
    set_reply(r, 200, buf, len, "image/png");
    return true;
}

/* Waits for the render slot: false (503) when too many wait already, or (no reply:
 * nobody reads it) once *gone says the client left while waiting. */
static bool enter_render(server *sv, const atomic_bool *gone, reply *r)
{
    pthread_mutex_lock(&sv->queue_lock);
    if (sv->queued >= MAX_QUEUED_RENDERS + 1) {
        pthread_mutex_unlock(&sv->queue_lock);
        error_replyf(r, 503, "busy: %d renders are waiting already, try again", MAX_QUEUED_RENDERS);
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
    if (left) error_replyf(r, 500, "the render was cancelled");
    return !left;
}

static void leave_render(server *sv)
{
    pthread_mutex_lock(&sv->queue_lock);
    sv->rendering = false;
    sv->queued--;
    pthread_cond_signal(&sv->turn);
    pthread_mutex_unlock(&sv->queue_lock);
}

typedef enum { WANT_IMAGE, WANT_HEATMAP, WANT_STATS, WANT_COSTLIEST } render_want;

/* The studio's "costliest pixels": this many, each one click from its trace. */
enum { N_COSTLIEST = 8 };

/* The N_COSTLIEST pixels of highest cost (ties: the first in reading order), as JSON. */
static void costliest_reply(const rs_render_options *opt, const rs_accel *accel, reply *r)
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
    text_reply(r, 200, text, "application/json");
}

/* fd: the client's socket, watched while the render waits and runs (-1: not watched). */
static void api_render(server *sv, const rs_serve_query *q, render_want want, int fd, reply *r)
{
    rs_served_scene *s = NULL;
    const rs_scene *scene = take_scene(sv, q, r, &s);
    if (scene == NULL) return;
    rs_error err = {0};
    bool owned = false;
    rs_accel *accel = rs_served_scene_accel(s, q->opt.accel, &q->opt.accel_opt, &owned, &err);
    if (accel == NULL) {
        rs_served_scene_release(s);
        fail_reply(r, &err);
        return;
    }
    rs_render_options opt;
    fill_options(sv, q, scene, &opt);
    const size_t pixels = (size_t)opt.width * (size_t)opt.height;
    if (want != WANT_IMAGE) opt.cost = calloc(pixels, sizeof *opt.cost); /* the cost map, stats, the costliest */
    rs_image img = {0, 0, NULL};
    rs_stats stats = {0};
    /* Watched from before its turn: a client that leaves the queue costs no render. */
    rs_serve_watch watch;
    rs_serve_watch_start(&watch, fd);
    const atomic_bool *cancel = watch.started ? &watch.gone : NULL;
    if (want != WANT_IMAGE && opt.cost == NULL) {
        error_replyf(r, 500, "out of memory for the heatmap");
    } else if (enter_render(sv, cancel, r)) {
        const double start = now_ms();
        const bool ok = rs_render_cancellable(scene, accel, &opt, cancel, &img, &stats, &err);
        const double cast_ms = now_ms() - start;
        leave_render(sv);
        if (!ok && cancel != NULL && atomic_load(cancel))
            fprintf(stderr, _("raystep serve: a %dx%d render cancelled: its client left\n"), opt.width, opt.height);
        if (!ok) {
            fail_reply(r, &err);
        } else if (want == WANT_IMAGE) {
            png_bytes(&img, r);
        } else if (want == WANT_COSTLIEST) {
            costliest_reply(&opt, accel, r);
        } else if (want == WANT_HEATMAP) {
            rs_image map = {0, 0, NULL};
            if (rs_heatmap_image(opt.cost, opt.width, opt.height, (uint32_t)q->opt.heatmap_max, &map)) png_bytes(&map, r);
            else error_replyf(r, 500, "out of memory for the heatmap");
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
            text_reply(r, 200, text, "application/json");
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
static void api_hit(server *sv, const rs_serve_query *q, reply *r)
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
        fail_reply(r, &err);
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
        put_json_string(text, sizeof text, &n, o->name);
        n += (size_t)snprintf(text + n, sizeof text - n, ", \"t\": %.17g", first.hit.t);
    }
    snprintf(text + n, sizeof text - n, ", \"rays\": %llu, \"primitive_tests\": %llu}\n", (unsigned long long)stats.rays,
             (unsigned long long)stats.prim_tests);
    if (owned) rs_accel_destroy(accel);
    rs_served_scene_release(s);
    text_reply(r, 200, text, "application/json");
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
static void api_lesson(server *sv, const rs_serve_query *q, reply *r)
{
    rs_served_scene *s = pick_scene(sv, q, r);
    if (s == NULL) return;
    char path[4096];
    rs_error err = {0};
    long size = 0;
    char *text = lesson_file(s, path, sizeof path) ? rs_read_text_file(path, RS_SERVE_MAX_BODY, &size, &err) : NULL;
    if (text != NULL) set_reply(r, 200, text, (size_t)size, "application/json");
    else if (err.msg[0] != '\0') fail_reply(r, &err);
    else error_replyf(r, 404, "no lesson.json beside %s", s->path);
}

static void api_get_scene(server *sv, const rs_serve_query *q, reply *r)
{
    rs_served_scene *s = pick_scene(sv, q, r);
    if (s == NULL) return;
    rs_error err = {0};
    long size = 0;
    char *text = rs_read_text_file(s->path, RS_SERVE_MAX_BODY, &size, &err);
    if (text == NULL) fail_reply(r, &err);
    else set_reply(r, 200, text, (size_t)size, "application/json");
}

static void api_put_scene(server *sv, const rs_serve_query *q, const request *rq, reply *r)
{
    rs_served_scene *s = pick_scene(sv, q, r);
    if (s == NULL) return;
    if (!sv->writable) {
        error_replyf(r, 403, "the scene is read-only: start raystep serve with --writable to save it from the page");
        return;
    }
    if (rq->len > 0 && memchr(rq->body, '\0', rq->len) != NULL) {
        error_replyf(r, 400, "the scene holds a NUL byte");
        return;
    }
    rs_error err = {0};
    if (!rs_served_scene_replace(s, rq->body != NULL ? rq->body : "", rq->len, &err)) fail_reply(r, &err);
    else text_reply(r, 200, "{\"saved\": true}\n", "application/json");
}

static void api_lessons(const server *sv, reply *r)
{
    size_t cap = 64 + (size_t)sv->n_scenes * 1100, n = 0;
    char *buf = malloc(cap);
    if (buf == NULL) {
        error_replyf(r, 500, "out of memory");
        return;
    }
    n += (size_t)snprintf(buf, cap, "{\"lessons\": [");
    for (int k = 0; k < sv->n_scenes; k++) {
        n += (size_t)snprintf(buf + n, cap - n, "%s{\"name\": ", k > 0 ? ", " : "");
        put_json_string(buf, cap, &n, sv->scenes[k].name);
        n += (size_t)snprintf(buf + n, cap - n, ", \"scene\": ");
        put_json_string(buf, cap, &n, sv->scenes[k].path);
        char lesson[4096];
        n += (size_t)snprintf(buf + n, cap - n, ", \"has_lesson\": %s}",
                              lesson_file(&sv->scenes[k], lesson, sizeof lesson) ? "true" : "false");
    }
    n += (size_t)snprintf(buf + n, cap - n, "]}\n");
    set_reply(r, 200, buf, n, "application/json");
}

/* ---- routing ---------------------------------------------------------------- */

typedef struct params {
    rs_serve_param list[RS_SERVE_MAX_PARAMS];
    int n;
    bool too_many;
} params;

static enum MHD_Result collect_param(void *cls, enum MHD_ValueKind kind, const char *key, const char *value)
{
    (void)kind;
    params *p = cls;
    if (p->n == RS_SERVE_MAX_PARAMS) {
        p->too_many = true;
        return MHD_NO;
    }
    p->list[p->n++] = (rs_serve_param){key, value != NULL ? value : ""};
    return MHD_YES;
}

static const char *asset_type(const char *name)
{
    const char *dot = strrchr(name, '.');
    if (dot == NULL) return "application/octet-stream";
    if (strcmp(dot, ".html") == 0) return "text/html; charset=utf-8";
    if (strcmp(dot, ".js") == 0) return "text/javascript; charset=utf-8";
    if (strcmp(dot, ".css") == 0) return "text/css; charset=utf-8";
    if (strcmp(dot, ".json") == 0) return "application/json";
    if (strcmp(dot, ".svg") == 0) return "image/svg+xml";
    if (strcmp(dot, ".png") == 0) return "image/png";
    return "application/octet-stream";
}

/* Only the embedded viewer files: a name is looked up among them, never on disk. */
static void serve_asset(const char *url, reply *r)
{
    const char *name = url[0] == '/' ? url + 1 : url;
    if (name[0] == '\0') name = rs_asset_find("studio.html") != NULL ? "studio.html" : "index.html";
    const rs_asset *a = rs_asset_find(name);
    if (a == NULL) {
        error_replyf(r, 404, "not found: %s", url);
        return;
    }
    if (strcmp(name, "studio.html") == 0) {   /* with index.html's list of scripts */
        rs_error err = {0};
        size_t n = 0;
        char *page = rs_html_studio(&n, &err);
        if (page == NULL) error_reply(r, 500, &err);
        else set_reply(r, 200, page, n, asset_type(name));
        return;
    }
    char *copy = malloc((size_t)a->size + 1);
    if (copy == NULL) {
        error_replyf(r, 500, "out of memory");
        return;
    }
    memcpy(copy, a->data, (size_t)a->size);
    set_reply(r, 200, copy, (size_t)a->size, asset_type(name));
}

static void route(server *sv, struct MHD_Connection *conn, const char *url, const char *method, const request *rq,
                  reply *r)
{
    const bool get = strcmp(method, "GET") == 0 || strcmp(method, "HEAD") == 0;
    const bool put = strcmp(method, "PUT") == 0;
    if (strncmp(url, "/api/", 5) != 0) {
        if (get) serve_asset(url, r);
        else error_replyf(r, 405, "%s is not allowed on %s", method, url);
        return;
    }
    const char *what = url + 5;
    static const char *const endpoints[] = {"render", "trace", "heatmap", "stats", "scene", "lessons",
                                            "hit", "costliest", "lesson"};
    enum { N_ENDPOINTS = (int)(sizeof endpoints / sizeof endpoints[0]) };
    int e = -1;
    for (int k = 0; k < N_ENDPOINTS; k++)
        if (strcmp(what, endpoints[k]) == 0) e = k;
    if (e < 0) {
        const char *near = rs_suggest_nearest(what, endpoints, N_ENDPOINTS);
        if (near != NULL) error_replyf(r, 404, "no such API: %s (did you mean /api/%s?)", url, near);
        else error_replyf(r, 404, "no such API: %s", url);
        return;
    }
    if (!(get || (put && e == 4))) {
        error_replyf(r, 405, "%s is not allowed on %s", method, url);
        return;
    }
    params p = {.n = 0, .too_many = false};
    MHD_get_connection_values(conn, MHD_GET_ARGUMENT_KIND, collect_param, &p);
    if (p.too_many) {
        error_replyf(r, 400, "more than %d parameters", RS_SERVE_MAX_PARAMS);
        return;
    }
    const union MHD_ConnectionInfo *info = MHD_get_connection_info(conn, MHD_CONNECTION_INFO_CONNECTION_FD);
    const int fd = info != NULL ? (int)info->connect_fd : -1;
    rs_serve_query q;
    rs_error err = {0};
    if (!rs_serve_query_parse(p.list, p.n, e == 1, &q, &err)) {
        fail_reply(r, &err);
        return;
    }
    switch (e) {
    case 0: api_render(sv, &q, WANT_IMAGE, fd, r); break;
    case 1: api_trace(sv, &q, r); break;
    case 2: api_render(sv, &q, WANT_HEATMAP, fd, r); break;
    case 3: api_render(sv, &q, WANT_STATS, fd, r); break;
    case 4:
        if (put) api_put_scene(sv, &q, rq, r);
        else api_get_scene(sv, &q, r);
        break;
    case 5: api_lessons(sv, r); break;
    case 6: api_hit(sv, &q, r); break;
    case 7: api_render(sv, &q, WANT_COSTLIEST, fd, r); break;
    default: api_lesson(sv, &q, r); break;
    }
}

static enum MHD_Result send_reply(struct MHD_Connection *conn, reply *r)
{
    struct MHD_Response *resp = MHD_create_response_from_buffer(r->len, r->body, MHD_RESPMEM_MUST_FREE);
    if (resp == NULL) {
        free(r->body);
        return MHD_NO;
    }
    r->body = NULL;
    MHD_add_response_header(resp, MHD_HTTP_HEADER_CONTENT_TYPE, r->type);
    MHD_add_response_header(resp, MHD_HTTP_HEADER_CACHE_CONTROL, "no-store");
    MHD_add_response_header(resp, "X-Content-Type-Options", "nosniff");
    const enum MHD_Result ok = MHD_queue_response(conn, r->code, resp);
    MHD_destroy_response(resp);
    return ok;
}

static enum MHD_Result on_request(void *cls, struct MHD_Connection *conn, const char *url, const char *method,
                                  const char *version, const char *upload_data, size_t *upload_data_size, void **con_cls)
{
    (void)version;
    server *sv = cls;
    request *rq = *con_cls;
    reply r = {500, NULL, 0, "application/json"};
    if (rq == NULL) {
        rq = calloc(1, sizeof *rq);
        if (rq == NULL) return MHD_NO;
        *con_cls = rq;
        /* A body announced far too large is refused before it is read (the client may
         * then see the connection reset); one a little too large is read and dropped,
         * so that the client, still sending, gets the answer. */
        const char *length = MHD_lookup_connection_value(conn, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
        if (length != NULL && strtoull(length, NULL, 10) > DISCARD_LIMIT) {
            rq->answered = true;
            error_replyf(&r, 413, "the request body is over %d bytes", RS_SERVE_MAX_BODY);
            return send_reply(conn, &r);
        }
        return MHD_YES;
    }
    if (*upload_data_size > 0) {
        if (rq->len + *upload_data_size > RS_SERVE_MAX_BODY && !rq->too_large) {
            rq->too_large = true;
            free(rq->body);
            rq->body = NULL;
        }
        if (rq->too_large) {
            rq->len += *upload_data_size;
            *upload_data_size = 0;
            if (rq->len > DISCARD_LIMIT && !rq->answered) {
                rq->answered = true;
                error_replyf(&r, 413, "the request body is over %d bytes", RS_SERVE_MAX_BODY);
                return send_reply(conn, &r);
            }
            return MHD_YES;
        }
        if (!rq->answered) {
            char *grown = realloc(rq->body, rq->len + *upload_data_size + 1);
            if (grown == NULL) return MHD_NO;
            rq->body = grown;
            memcpy(rq->body + rq->len, upload_data, *upload_data_size);
            rq->len += *upload_data_size;
            rq->body[rq->len] = '\0';
        }
        *upload_data_size = 0;
        return MHD_YES;
    }
    if (rq->answered) return MHD_YES;
    rq->answered = true;
    if (rq->too_large) error_replyf(&r, 413, "the request body is over %d bytes", RS_SERVE_MAX_BODY);
    else route(sv, conn, url, method, rq, &r);
    return send_reply(conn, &r);
}

static void on_completed(void *cls, struct MHD_Connection *conn, void **con_cls, enum MHD_RequestTerminationCode why)
{
    (void)cls;
    (void)conn;
    (void)why;
    request *rq = *con_cls;
    if (rq != NULL) {
        free(rq->body);
        free(rq);
    }
    *con_cls = NULL;
}

/* ---- start and stop ------------------------------------------------------------- */

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

#ifndef RS_DATADIR
#define RS_DATADIR "/usr/local/share/raystep"
#endif

static bool is_folder(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* `raystep serve` alone: the lessons make install put in PREFIX/share/raystep/lessons,
 * found beside the command's bin/ first (an install moved, or under a DESTDIR), then in
 * the PREFIX it was built for. Into dir, as an absolute path without "..": traces name
 * their scene by it. False when neither folder exists (then dir holds the second). */
static bool installed_lessons(char *dir, size_t size, char *beside, size_t beside_size)
{
    char exe[PATH_MAX];
    beside[0] = '\0';
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        static const char tail[] = "/../share/raystep/lessons";
        const size_t len = slash != NULL ? (size_t)(slash - exe) : 0;
        if (slash != NULL && len + sizeof tail <= beside_size) {
            memcpy(beside, exe, len);
            memcpy(beside + len, tail, sizeof tail);
        }
    }
    const char *const candidates[] = {beside, RS_DATADIR "/lessons"};
    for (int k = 0; k < 2; k++) {
        char real[PATH_MAX];
        if (candidates[k][0] != '\0' && is_folder(candidates[k]) && realpath(candidates[k], real) != NULL) {
            snprintf(dir, size, "%s", real);
            return true;
        }
    }
    snprintf(dir, size, "%s", RS_DATADIR "/lessons");
    return false;
}

/* SCENE.json: one scene; DIR: each DIR/NAME/scene.json, in name order. */
static int find_scenes(const char *path, server *sv)
{
    struct stat st;
    if (strcmp(path, "-") == 0) {
        fputs(_("raystep: serve needs a scene file or a lessons folder (it watches the file), not -\n"), stderr);
        return 2;
    }
    if (stat(path, &st) != 0) {
        fprintf(stderr, _("raystep: %s: cannot open: %s\n"), path, strerror(errno));
        return 2;
    }
    sv->scenes = calloc(MAX_LESSONS, sizeof *sv->scenes);
    if (sv->scenes == NULL) return 1;
    if (!S_ISDIR(st.st_mode)) {
        const char *base = strrchr(path, '/');
        if (!rs_served_scene_init(&sv->scenes[0], path, base != NULL ? base + 1 : path, NULL)) return 1;
        sv->n_scenes = 1;
        return 0;
    }
    DIR *dir = opendir(path);
    if (dir == NULL) {
        fprintf(stderr, _("raystep: %s: cannot open: %s\n"), path, strerror(errno));
        return 2;
    }
    char *names[MAX_LESSONS];
    int n = 0;
    struct dirent *e;
    while ((e = readdir(dir)) != NULL && n < MAX_LESSONS) {
        if (e->d_name[0] == '.') continue;
        char scene[4096];
        const int len = snprintf(scene, sizeof scene, "%s/%s/scene.json", path, e->d_name);
        if (len > 0 && (size_t)len < sizeof scene && stat(scene, &st) == 0 && S_ISREG(st.st_mode))
            names[n++] = strdup(e->d_name);
    }
    closedir(dir);
    qsort(names, (size_t)n, sizeof names[0], by_name);
    for (int k = 0; k < n; k++) {
        char scene[4096];
        const size_t path_len = strlen(path);
        const int len = snprintf(scene, sizeof scene, "%s%s%s/scene.json", path,
                                 path_len > 0 && path[path_len - 1] == '/' ? "" : "/",
                                 names[k] != NULL ? names[k] : "");
        const bool fits = len > 0 && (size_t)len < sizeof scene; /* the first loop checked it too */
        if (names[k] != NULL && fits && rs_served_scene_init(&sv->scenes[sv->n_scenes], scene, names[k], path))
            sv->n_scenes++;
        free(names[k]);
    }
    if (sv->n_scenes == 0) {
        fprintf(stderr, _("raystep: %s: no NAME/scene.json in this folder\n"), path);
        return 2;
    }
    return 0;
}

static bool is_loopback(const struct sockaddr_storage *addr)
{
    if (addr->ss_family == AF_INET)
        return (ntohl(((const struct sockaddr_in *)addr)->sin_addr.s_addr) >> 24) == 127;
    return IN6_IS_ADDR_LOOPBACK(&((const struct sockaddr_in6 *)addr)->sin6_addr);
}

static void open_browser(const char *url)
{
    char *argv[] = {(char *)"xdg-open", (char *)url, NULL};
    pid_t pid;
    if (posix_spawnp(&pid, "xdg-open", NULL, NULL, argv, environ) != 0)
        fprintf(stderr, _("raystep: --open: cannot run xdg-open; open %s yourself\n"), url);
}

int rs_serve_run(const rs_cli *c)
{
    struct sockaddr_storage addr;
    memset(&addr, 0, sizeof addr);
    struct sockaddr_in *v4 = (struct sockaddr_in *)&addr;
    struct sockaddr_in6 *v6 = (struct sockaddr_in6 *)&addr;
    bool ipv6 = false;
    if (inet_pton(AF_INET, c->host, &v4->sin_addr) == 1) {
        v4->sin_family = AF_INET;
        v4->sin_port = htons((uint16_t)c->port);
    } else if (inet_pton(AF_INET6, c->host, &v6->sin6_addr) == 1) {
        v6->sin6_family = AF_INET6;
        v6->sin6_port = htons((uint16_t)c->port);
        ipv6 = true;
    } else {
        return rs_cli_usage_error(c->command_name, "--host wants an IP address such as 127.0.0.1 or ::1, got '%s'", c->host);
    }
    if (!is_loopback(&addr))
        fprintf(stderr, _("raystep: warning: --host %s: the server is reachable from other machines, "
                          "and anyone who reaches it can render and trace (and, with --writable, save the scene)\n"),
                c->host);

    server sv;
    memset(&sv, 0, sizeof sv);
    sv.writable = c->writable;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    sv.threads = (int)(cores > 0 ? (cores < 256 ? cores : 256) : 1);
    pthread_mutex_init(&sv.queue_lock, NULL);
    pthread_cond_init(&sv.turn, NULL);
    char installed[PATH_MAX], beside[PATH_MAX];
    int status = 0;
    if (c->scene_path == NULL && !installed_lessons(installed, sizeof installed, beside, sizeof beside)) {
        fprintf(stderr, _("raystep: serve: no lessons installed in %s or %s: name a scene file or a lessons folder\n"),
                beside[0] != '\0' ? beside : "?", installed);
        fprintf(stderr, _("(see raystep %s --help)\n"), "serve");
        status = 2;
    }
    if (status == 0) status = find_scenes(c->scene_path != NULL ? c->scene_path : installed, &sv);
    /* The first scene is loaded now: an invalid one stops here, as render would. */
    if (status == 0) {
        rs_error err = {0};
        if (rs_served_scene_acquire(&sv.scenes[0], &err) == NULL) {
            rs_error_print(&err, stderr);
            status = err.status != 0 ? err.status : 1;
        } else {
            rs_served_scene_release(&sv.scenes[0]);
        }
    }

    /* SIGINT and SIGTERM are waited for below, by this thread; the server's threads,
     * started after, inherit the mask and never see them. SIGPIPE: a client gone. */
    sigset_t stop, old;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    sigaddset(&stop, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &stop, &old);
    struct MHD_Daemon *d = NULL;
    if (status == 0) {
        d = MHD_start_daemon(MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_THREAD_PER_CONNECTION | (ipv6 ? MHD_USE_IPv6 : 0),
                             (uint16_t)c->port, NULL, NULL, on_request, &sv, MHD_OPTION_SOCK_ADDR, &addr,
                             MHD_OPTION_NOTIFY_COMPLETED, on_completed, NULL, MHD_OPTION_CONNECTION_LIMIT,
                             (unsigned)MAX_CONNECTIONS, MHD_OPTION_CONNECTION_TIMEOUT, 30u, MHD_OPTION_END);
        if (d == NULL) {
            fprintf(stderr, _("raystep: cannot listen on %s port %d (in use? --port 0 picks a free one)\n"), c->host,
                    c->port);
            status = 1;
        }
    }
    if (status == 0) {
        const union MHD_DaemonInfo *info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
        const int port = info != NULL ? (int)info->port : c->port;
        char url[128];
        snprintf(url, sizeof url, ipv6 ? "http://[%s]:%d/" : "http://%s:%d/", c->host, port);
        printf(ngettext("raystep serve: %s (%d scene; Ctrl-C stops)\n", "raystep serve: %s (%d scenes; Ctrl-C stops)\n",
                        (unsigned long)sv.n_scenes),
               url, sv.n_scenes);
        fflush(stdout);
        if (c->open_browser) open_browser(url);
        sigset_t wait_for;
        sigemptyset(&wait_for);
        sigaddset(&wait_for, SIGINT);
        sigaddset(&wait_for, SIGTERM);
        int sig = 0;
        sigwait(&wait_for, &sig);
        fprintf(stderr, _("raystep serve: stopping (%s)\n"), sig == SIGINT ? "SIGINT" : "SIGTERM");
        MHD_stop_daemon(d);
    }
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    for (int k = 0; k < sv.n_scenes; k++) rs_served_scene_destroy(&sv.scenes[k]);
    free(sv.scenes);
    pthread_cond_destroy(&sv.turn);
    pthread_mutex_destroy(&sv.queue_lock);
    return status;
}
