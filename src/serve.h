/* serve.h: `raystep serve SCENE.json|DIR`: the viewer and a JSON API over HTTP
 * (libmicrohttpd), so that a pixel clicked in the page is traced at once.
 * Lesson: none; every lesson can be explored this way. */
#ifndef RS_SERVE_H
#define RS_SERVE_H

#include "cli.h"

/* Runs the server until SIGINT or SIGTERM; returns the exit status (0 after a clean
 * stop, 2 on bad usage or an invalid scene, 1 when the port cannot be opened). */
int rs_serve_run(const rs_cli *c);

#endif
