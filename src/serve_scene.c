/* serve_scene.c: the scenes `raystep serve` serves, reloaded when their file changes,
 * each with the accelerators built over it, kept per kind and options.
 * Lesson: none. */
#define _DEFAULT_SOURCE /* st_mtim */
#include "serve_int.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fileio.h"

/* A scene file larger than this is refused (its meshes are separate files). */
enum { MAX_SCENE_BYTES = 64 << 20 };

bool rs_served_scene_init(rs_served_scene *s, const char *path, const char *name, const char *allowed)
{
    memset(s, 0, sizeof *s);
    s->path = strdup(path);
    s->name = strdup(name);
    s->allowed = allowed != NULL ? strdup(allowed) : NULL;
    if (s->path == NULL || s->name == NULL || (allowed != NULL && s->allowed == NULL)) {
        free(s->path);
        free(s->name);
        free(s->allowed);
        return false;
    }
    pthread_rwlock_init(&s->lock, NULL);
    pthread_mutex_init(&s->cache_lock, NULL);
    return true;
}

static void drop_cache(rs_served_scene *s)
{
    for (int k = 0; k < s->n_cache; k++) rs_accel_destroy(s->cache[k].accel);
    s->n_cache = 0;
}

void rs_served_scene_destroy(rs_served_scene *s)
{
    drop_cache(s);
    rs_scene_destroy(s->scene);
    pthread_rwlock_destroy(&s->lock);
    pthread_mutex_destroy(&s->cache_lock);
    free(s->path);
    free(s->name);
    free(s->allowed);
}

/* Whether the file is not the one loaded (or nothing is loaded yet). */
static bool changed_on_disk(const rs_served_scene *s, struct stat *st)
{
    if (stat(s->path, st) != 0) return !s->loaded;
    return !s->loaded || st->st_mtim.tv_sec != s->mtime.tv_sec || st->st_mtim.tv_nsec != s->mtime.tv_nsec ||
           (long long)st->st_size != s->size;
}

/* With the write lock held: the file, loaded again. */
static void reload(rs_served_scene *s)
{
    struct stat st;
    if (!changed_on_disk(s, &st)) return; /* another request reloaded it meanwhile */
    drop_cache(s);
    rs_scene_destroy(s->scene);
    memset(&s->load_err, 0, sizeof s->load_err);
    s->scene = NULL;
    /* Read once, checked, then parsed: the checked text is the loaded one. */
    long size = 0;
    char *text = rs_read_text_file(s->path, MAX_SCENE_BYTES, &size, &s->load_err);
    if (text != NULL && rs_serve_meshes_inside(s->path, s->allowed, text, (size_t)size, &s->load_err))
        s->scene = rs_scene_parse_bytes(text, (size_t)size, s->path, stderr, &s->load_err);
    free(text);
    s->loaded = true;
    s->mtime = st.st_mtim;
    s->size = (long long)st.st_size;
}

const rs_scene *rs_served_scene_acquire(rs_served_scene *s, rs_error *err)
{
    struct stat st;
    pthread_rwlock_rdlock(&s->lock);
    if (changed_on_disk(s, &st)) {
        pthread_rwlock_unlock(&s->lock);
        pthread_rwlock_wrlock(&s->lock);
        reload(s);
        pthread_rwlock_unlock(&s->lock);
        pthread_rwlock_rdlock(&s->lock);
    }
    if (s->scene == NULL) {
        *err = s->load_err;
        pthread_rwlock_unlock(&s->lock);
        return NULL;
    }
    return s->scene;
}

void rs_served_scene_release(rs_served_scene *s) { pthread_rwlock_unlock(&s->lock); }

rs_accel *rs_served_scene_accel(rs_served_scene *s, rs_accel_kind kind, const rs_accel_options *opt, bool *owned,
                                rs_error *err)
{
    *owned = false;
    /* Built under the lock: two clicks at once build the structure once. */
    pthread_mutex_lock(&s->cache_lock);
    for (int k = 0; k < s->n_cache; k++) {
        if (s->cache[k].kind == kind && memcmp(&s->cache[k].opt, opt, sizeof *opt) == 0) {
            rs_accel *a = s->cache[k].accel;
            pthread_mutex_unlock(&s->cache_lock);
            return a;
        }
    }
    rs_accel *a = rs_accel_build_with(s->scene, kind, opt, err);
    if (a != NULL) {
        const int cap = (int)(sizeof s->cache / sizeof s->cache[0]);
        if (s->n_cache < cap) s->cache[s->n_cache++] = (struct rs_cached_accel){kind, *opt, a};
        else *owned = true; /* bounded memory: past the cap, built for this request only */
    }
    pthread_mutex_unlock(&s->cache_lock);
    return a;
}

bool rs_served_scene_replace(rs_served_scene *s, const char *text, size_t len, rs_error *err)
{
    if (!rs_serve_meshes_inside(s->path, s->allowed, text, len, err)) return false;
    rs_scene *fresh = rs_scene_parse_bytes(text, len, s->path, stderr, err);
    if (fresh == NULL) return false;
    pthread_rwlock_wrlock(&s->lock);
    bool ok = rs_write_text_file(s->path, text, err);
    struct stat st;
    if (ok && stat(s->path, &st) == 0) {
        drop_cache(s);
        rs_scene_destroy(s->scene);
        s->scene = fresh;
        s->loaded = true;
        s->mtime = st.st_mtim;
        s->size = (long long)st.st_size;
        fresh = NULL;
    }
    pthread_rwlock_unlock(&s->lock);
    rs_scene_destroy(fresh);
    return ok;
}
