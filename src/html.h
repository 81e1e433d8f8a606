/* html.h: the standalone page: the viewer and one trace inlined into a single HTML file.
 * Lesson: all; a page that can be mailed, put on a course site or opened offline. */
#ifndef RS_HTML_H
#define RS_HTML_H

#include <stdbool.h>
#include "error.h"

/* Writes viewer/index.html with every local stylesheet and script inlined and the
 * lesson index replaced by `window.RS_EMBEDDED_TRACE = TRACE;`. The trace JSON is
 * escaped so that no "</script" can end its script element early. Written whole
 * or not at all; false with err on failure. */
bool rs_html_write(const char *path, const char *trace_json, rs_error *err);

/* The line of viewer/studio.html that stands for the viewer's scripts. */
#define RS_HTML_SCRIPTS_MARK "<!-- the viewer's scripts: those of index.html (raystep serve writes them here) -->"

/* viewer/studio.html as `raystep serve` sends it: its RS_HTML_SCRIPTS_MARK line
 * replaced by the <script src> lines of index.html but the lesson list's, so that
 * the viewer's scripts are listed once, in index.html. A malloc'd text of *size
 * bytes, or NULL with err. */
char *rs_html_studio(size_t *size, rs_error *err);

#endif
