/* serve_watch.c: is the client still there? A thread polls a connection's socket while
 * its render waits or runs, and sets a flag the render checks at every row
 * (rs_render_options.cancel) once the client has closed the connection, so that a
 * page closed or a click superseded does not keep a core busy for nothing.
 * Lesson: none. */
#include "serve_int.h"

#include <errno.h>
#include <poll.h>
#include <sys/socket.h>

/* Closed means: readable, and a peek reads end of file (or fails). A client that sent
 * more (a pipelined request) cannot be told from one still waiting: it is left be. */
static void *watch(void *arg)
{
    rs_serve_watch *w = arg;
    while (!atomic_load(&w->done)) {
        struct pollfd p = {w->fd, POLLIN, 0};
        const int n = poll(&p, 1, 50);
        if (n < 0 && errno != EINTR) break;
        if (n <= 0) continue;
        char c;
        const ssize_t got = recv(w->fd, &c, 1, MSG_PEEK | MSG_DONTWAIT);
        if (got == 0 || (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ||
            (p.revents & (POLLERR | POLLHUP)) != 0) {
            atomic_store(&w->gone, true);
            break;
        }
        if (got > 0) break;
    }
    return NULL;
}

void rs_serve_watch_start(rs_serve_watch *w, int fd)
{
    atomic_init(&w->gone, false);
    atomic_init(&w->done, false);
    w->fd = fd;
    w->started = fd >= 0 && pthread_create(&w->thread, NULL, watch, w) == 0;
}

void rs_serve_watch_stop(rs_serve_watch *w)
{
    atomic_store(&w->done, true);
    if (w->started) pthread_join(w->thread, NULL);
    w->started = false;
}
