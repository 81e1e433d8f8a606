/* serve_api.h: what serve.c (the server, routing, the viewer's files) and serve_api.c
 * (the /api/... handlers) share: the server's state, the reply being built and the
 * helpers that fill it, and the handlers.
 * Lesson: none; the studio lets a class click a pixel instead of typing its I,J. */
#ifndef RS_SERVE_API_H
#define RS_SERVE_API_H

#include "serve_int.h"

enum { RS_SERVE_MAX_LESSONS = 256 };   /* scenes served from a lessons folder, at most */

typedef struct rs_server {
    rs_served_scene *scenes;
    int n_scenes;
    bool writable;
    int threads;
    pthread_mutex_t queue_lock; /* guards rendering and queued */
    pthread_cond_t turn;        /* signalled when a render ends */
    bool rendering;
    int queued;                 /* the render running and those waiting */
} rs_server;

/* A reply being built: status, bytes, type. body is malloc'ed, owned by the reply. */
typedef struct rs_reply {
    unsigned code;
    char *body;
    size_t len;
    const char *type;
} rs_reply;

/* Replaces r's body (freeing the old one) with body, len bytes of this type. */
void rs_reply_set(rs_reply *r, unsigned code, char *body, size_t len, const char *type);
/* An error reply: {"error": the CLI's message, "status": its exit status, and "file",
 * "line", "col", "path" where err has them}. */
void rs_reply_error(rs_reply *r, unsigned code, const rs_error *err);
/* An error reply from one of serve's own messages (fmt in English, translated). */
void rs_reply_errorf(rs_reply *r, unsigned code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* An error reply for err: 400 for status 2 (bad input), 500 otherwise. */
void rs_reply_fail(rs_reply *r, const rs_error *err);
/* A copy of text (500 when out of memory). */
void rs_reply_text(rs_reply *r, unsigned code, const char *text, const char *type);
/* Appends s as a JSON string literal to buf (of size cap, used so far *n). */
void rs_put_json_string(char *buf, size_t cap, size_t *n, const char *s);

/* The handlers (serve_api.c), each filling r; q holds the request's parameters. */
typedef enum { RS_API_IMAGE, RS_API_HEATMAP, RS_API_STATS, RS_API_COSTLIEST } rs_api_want;
/* GET /api/render, /api/heatmap, /api/stats, /api/costliest: one render, answered as
 * `want` says. fd: the client's socket, watched while the render waits and runs (-1:
 * not watched). */
void rs_api_render(rs_server *sv, const rs_serve_query *q, rs_api_want want, int fd, rs_reply *r);
/* GET /api/trace: the trace document of `raystep trace`, byte for byte. */
void rs_api_trace(rs_server *sv, const rs_serve_query *q, rs_reply *r);
/* GET /api/hit: what the pixel's ray hits. */
void rs_api_hit(rs_server *sv, const rs_serve_query *q, rs_reply *r);
/* GET /api/lesson: the lesson.json beside the scene. */
void rs_api_lesson(rs_server *sv, const rs_serve_query *q, rs_reply *r);
/* lesson.json's text `raw` (read from lesson_path, lessons/NAME/lesson.json) with the title,
 * text, asides and trace captions the lessons' build filled (traces/index.js beside
 * lessons/), as newly allocated JSON; NULL when there is no such index or it does not know
 * the lesson (then raw is the answer). serve_lesson.c. */
char *rs_built_lesson(const char *lesson_path, const char *raw);
/* GET /api/scene and PUT /api/scene (the request's body, len bytes). */
void rs_api_get_scene(rs_server *sv, const rs_serve_query *q, rs_reply *r);
void rs_api_put_scene(rs_server *sv, const rs_serve_query *q, const char *body, size_t len, rs_reply *r);
/* GET /api/lessons: the scenes served. */
void rs_api_lessons(const rs_server *sv, rs_reply *r);

#endif
