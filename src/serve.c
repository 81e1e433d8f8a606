/* serve.c: `raystep serve`, the HTTP side: libmicrohttpd parses every request (no HTTP
 * parsing here); this file routes it to an embedded viewer file or to the API's
 * handlers (serve_api.c), builds the replies and runs the server: its scenes, its
 * address, its start and stop.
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
#include <unistd.h>

#include "assets.h"
#include "html.h"
#include "i18n.h"
#include "serve_api.h"
#include "suggest.h"

extern char **environ;

enum { MAX_CONNECTIONS = 128 };
/* A body over RS_SERVE_MAX_BODY is read and dropped up to this size, then cut off. */
#define DISCARD_LIMIT (8ull * RS_SERVE_MAX_BODY)

/* One connection's request body, gathered across the handler's calls. */
typedef struct request {
    char *body;
    size_t len;
    bool too_large;
    bool answered;
} request;

/* ---- JSON bits ---------------------------------------------------------------- */

/* Appends s as a JSON string literal to buf (of size cap, used so far *n). */
void rs_put_json_string(char *buf, size_t cap, size_t *n, const char *s)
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

void rs_reply_set(rs_reply *r, unsigned code, char *body, size_t len, const char *type)
{
    free(r->body);
    r->code = code;
    r->body = body;
    r->len = len;
    r->type = type;
}

/* An error reply: the CLI's message (as rs_error_format words it, without "raystep: "),
 * and where it points: the file, line and column, the JSON path. */
void rs_reply_error(rs_reply *r, unsigned code, const rs_error *err)
{
    char msg[1024];
    rs_error_format(err, msg, sizeof msg);
    const size_t cap = 4096;
    char *buf = malloc(cap);
    if (buf == NULL) {
        rs_reply_set(r, 500, NULL, 0, "application/json");
        return;
    }
    size_t n = 0;
    n += (size_t)snprintf(buf + n, cap - n, "{\"error\": ");
    rs_put_json_string(buf, cap, &n, msg);
    n += (size_t)snprintf(buf + n, cap - n, ", \"status\": %d", err->status != 0 ? err->status : 1);
    if (err->file[0] != '\0') {
        n += (size_t)snprintf(buf + n, cap - n, ", \"file\": ");
        rs_put_json_string(buf, cap, &n, err->file);
    }
    if (err->line > 0) n += (size_t)snprintf(buf + n, cap - n, ", \"line\": %d", err->line);
    if (err->col > 0) n += (size_t)snprintf(buf + n, cap - n, ", \"col\": %d", err->col);
    if (err->path[0] != '\0') {
        n += (size_t)snprintf(buf + n, cap - n, ", \"path\": ");
        rs_put_json_string(buf, cap, &n, err->path);
    }
    n += (size_t)snprintf(buf + n, cap - n, "}\n");
    rs_reply_set(r, code, buf, n, "application/json");
}

/* A message of serve's own, translated here like rs_error_set's. */
void rs_reply_errorf(rs_reply *r, unsigned code, const char *fmt, ...)
{
    rs_error err;
    memset(&err, 0, sizeof err);
    err.status = code >= 500 ? 1 : 2;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err.msg, sizeof err.msg, _(fmt), ap); /* English in the source, as rs_error_set */
    va_end(ap);
    rs_reply_error(r, code, &err);
}

/* Status 2 (bad input) is the client's fault, status 1 the server's. */
void rs_reply_fail(rs_reply *r, const rs_error *err) { rs_reply_error(r, err->status == 2 ? 400 : 500, err); }

void rs_reply_text(rs_reply *r, unsigned code, const char *text, const char *type)
{
    char *copy = strdup(text);
    if (copy == NULL) rs_reply_errorf(r, 500, "out of memory");
    else rs_reply_set(r, code, copy, strlen(copy), type);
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
static void serve_asset(const char *url, rs_reply *r)
{
    const char *name = url[0] == '/' ? url + 1 : url;
    if (name[0] == '\0') name = rs_asset_find("studio.html") != NULL ? "studio.html" : "index.html";
    const rs_asset *a = rs_asset_find(name);
    if (a == NULL) {
        rs_reply_errorf(r, 404, "not found: %s", url);
        return;
    }
    if (strcmp(name, "studio.html") == 0) {   /* with index.html's list of scripts */
        rs_error err = {0};
        size_t n = 0;
        char *page = rs_html_studio(&n, &err);
        if (page == NULL) rs_reply_error(r, 500, &err);
        else rs_reply_set(r, 200, page, n, asset_type(name));
        return;
    }
    char *copy = malloc((size_t)a->size + 1);
    if (copy == NULL) {
        rs_reply_errorf(r, 500, "out of memory");
        return;
    }
    memcpy(copy, a->data, (size_t)a->size);
    rs_reply_set(r, 200, copy, (size_t)a->size, asset_type(name));
}

static void route(rs_server *sv, struct MHD_Connection *conn, const char *url, const char *method, const request *rq,
                  rs_reply *r)
{
    const bool get = strcmp(method, "GET") == 0 || strcmp(method, "HEAD") == 0;
    const bool put = strcmp(method, "PUT") == 0;
    if (strncmp(url, "/api/", 5) != 0) {
        if (get) serve_asset(url, r);
        else rs_reply_errorf(r, 405, "%s is not allowed on %s", method, url);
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
        if (near != NULL) rs_reply_errorf(r, 404, "no such API: %s (did you mean /api/%s?)", url, near);
        else rs_reply_errorf(r, 404, "no such API: %s", url);
        return;
    }
    if (!(get || (put && e == 4))) {
        rs_reply_errorf(r, 405, "%s is not allowed on %s", method, url);
        return;
    }
    params p = {.n = 0, .too_many = false};
    MHD_get_connection_values(conn, MHD_GET_ARGUMENT_KIND, collect_param, &p);
    if (p.too_many) {
        rs_reply_errorf(r, 400, "more than %d parameters", RS_SERVE_MAX_PARAMS);
        return;
    }
    const union MHD_ConnectionInfo *info = MHD_get_connection_info(conn, MHD_CONNECTION_INFO_CONNECTION_FD);
    const int fd = info != NULL ? (int)info->connect_fd : -1;
    rs_serve_query q;
    rs_error err = {0};
    if (!rs_serve_query_parse(p.list, p.n, e == 1, &q, &err)) {
        rs_reply_fail(r, &err);
        return;
    }
    switch (e) {
    case 0: rs_api_render(sv, &q, RS_API_IMAGE, fd, r); break;
    case 1: rs_api_trace(sv, &q, r); break;
    case 2: rs_api_render(sv, &q, RS_API_HEATMAP, fd, r); break;
    case 3: rs_api_render(sv, &q, RS_API_STATS, fd, r); break;
    case 4:
        if (put) rs_api_put_scene(sv, &q, rq->body, rq->len, r);
        else rs_api_get_scene(sv, &q, r);
        break;
    case 5: rs_api_lessons(sv, r); break;
    case 6: rs_api_hit(sv, &q, r); break;
    case 7: rs_api_render(sv, &q, RS_API_COSTLIEST, fd, r); break;
    default: rs_api_lesson(sv, &q, r); break;
    }
}

static enum MHD_Result send_reply(struct MHD_Connection *conn, rs_reply *r)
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
    rs_server *sv = cls;
    request *rq = *con_cls;
    rs_reply r = {500, NULL, 0, "application/json"};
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
            rs_reply_errorf(&r, 413, "the request body is over %d bytes", RS_SERVE_MAX_BODY);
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
                rs_reply_errorf(&r, 413, "the request body is over %d bytes", RS_SERVE_MAX_BODY);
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
    if (rq->too_large) rs_reply_errorf(&r, 413, "the request body is over %d bytes", RS_SERVE_MAX_BODY);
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
static int find_scenes(const char *path, rs_server *sv)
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
    sv->scenes = calloc(RS_SERVE_MAX_LESSONS, sizeof *sv->scenes);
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
    char *names[RS_SERVE_MAX_LESSONS];
    int n = 0;
    struct dirent *e;
    while ((e = readdir(dir)) != NULL && n < RS_SERVE_MAX_LESSONS) {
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

    rs_server sv;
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
