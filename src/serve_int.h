/* serve_int.h: the parts of `raystep serve` (serve.c the HTTP side, serve_api.c the
 * API's handlers (serve_api.h), serve_query.c a request's options, serve_scene.c the
 * served scenes and their built accelerators).
 * Lesson: none; the studio lets a class click a pixel instead of typing its I,J. */
#ifndef RS_SERVE_INT_H
#define RS_SERVE_INT_H

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <time.h>

#include "accel/accel.h"
#include "cli.h"
#include "error.h"
#include "render.h"
#include "scene.h"

/* Request bodies (PUT /api/scene) hold at most this many bytes. */
enum { RS_SERVE_MAX_BODY = 1 << 20, RS_SERVE_MAX_PARAMS = 32 };

/* One query parameter, decoded ("pixel", "3,4"). */
typedef struct rs_serve_param {
    const char *key;
    const char *value;   /* "" when given without a value */
} rs_serve_param;

/* A request's options: the CLI's (the fields `render` and `trace` read: size, pixel,
 * accel, its build options, the methods, spp, max_steps, heatmap_max), and the lesson. */
typedef struct rs_serve_query {
    rs_cli opt;
    const char *lesson;        /* with a lessons folder: which one (NULL: the first) */
} rs_serve_query;

/* Reads params into q. allow_all: whether accel=all is accepted (trace). False with
 * err (status 2) holding the CLI's message for the same value given as an option
 * ("--accel wants list, bounds, ...") or naming an unknown parameter. */
bool rs_serve_query_parse(const rs_serve_param *params, int n, bool allow_all, rs_serve_query *q, rs_error *err);

/* One scene the server serves: a file, watched for changes, with the accelerators
 * built over it kept (per kind and options) so that a click does not rebuild. */
typedef struct rs_served_scene {
    char *path;                /* as traces name it: the path given on the command line */
    char *name;                /* a lesson's folder name, or the file's */
    char *allowed;             /* meshes only from under this folder (NULL: the scene's) */
    pthread_rwlock_t lock;     /* readers: requests; writer: a reload or a PUT */
    rs_scene *scene;           /* NULL when the file failed to load: then load_err */
    rs_error load_err;
    bool loaded;
    struct timespec mtime;     /* of the file when loaded */
    long long size;
    pthread_mutex_t cache_lock;
    int n_cache;
    struct rs_cached_accel {
        rs_accel_kind kind;
        rs_accel_options opt;
        rs_accel *accel;
    } cache[24];
} rs_served_scene;

/* Whether every mesh the scene text names lies under folder allowed (NULL: the scene's
 * own folder) or RAYSTEP_MESHES, symbolic links followed, no absolute path
 * (serve_guard.c). False with err (status 2, the field's JSON path) otherwise. */
bool rs_serve_meshes_inside(const char *scene_path, const char *allowed, const char *text, size_t len, rs_error *err);

bool rs_served_scene_init(rs_served_scene *s, const char *path, const char *name, const char *allowed);
void rs_served_scene_destroy(rs_served_scene *s);

/* Takes s for reading (reloading the file first when it changed on disk) and returns
 * its scene, or NULL with err (the scene's own error; s is then not held). Release
 * with rs_served_scene_release. */
const rs_scene *rs_served_scene_acquire(rs_served_scene *s, rs_error *err);
void rs_served_scene_release(rs_served_scene *s);

/* While s is held: the accelerator of this kind and options, built once and kept; when
 * the cache is full a fresh one is built and *owned set (the caller destroys it). */
rs_accel *rs_served_scene_accel(rs_served_scene *s, rs_accel_kind kind, const rs_accel_options *opt, bool *owned,
                                rs_error *err);

/* Replaces the scene with text (validated first; written to the file atomically).
 * False with err: the scene's error (status 2) or the write's (status 1). */
bool rs_served_scene_replace(rs_served_scene *s, const char *text, size_t len, rs_error *err);

/* A watch over one connection (serve_watch.c): gone turns true once the client closed
 * it. Start it before a render waits for its turn, stop it after (joins the thread). */
typedef struct rs_serve_watch {
    pthread_t thread;
    int fd;
    bool started;
    atomic_bool done;          /* set by stop */
    atomic_bool gone;          /* set by the watch: the render's cancel flag */
} rs_serve_watch;

void rs_serve_watch_start(rs_serve_watch *w, int fd);
void rs_serve_watch_stop(rs_serve_watch *w);

#endif
