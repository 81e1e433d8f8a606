/* html.h: the standalone page: the viewer and one trace inlined into a single HTML file.
 * Lesson: all; a page that can be mailed, put on a course site or opened offline. */
#ifndef RS_HTML_H
#define RS_HTML_H

#include <stdbool.h>
#include "error.h"

/* Writes viewer/index.html with every local stylesheet and script inlined and the
 * lesson index replaced by the trace as JSON text (the element rs-embedded-trace,
 * read by app.js through window.RS_EMBEDDED_TRACE). A big trace is written in parts:
 * that element holds the document with the steps of its first RS_HTML_FIRST_BYTES,
 * and the other steps follow before </body>, RS_HTML_PART_BYTES at a time, one JSON
 * array per element rs-trace-1, rs-trace-2, ... (window.RS_EMBEDDED_PARTS = {parts,
 * steps} says how many), so the page shows its first step while the browser is still
 * reading the rest. The JSON is escaped so that no "</script" can end its element
 * early. Written whole or not at all; false with err on failure. */
/* Sizes of the parts, in bytes of the trace's own text: the first small, so that the
 * first step is drawn at once; the others each read by one JSON.parse of a few ms
 * between the page's frames. */
#define RS_HTML_FIRST_BYTES ((size_t)256 * 1024)
#define RS_HTML_PART_BYTES ((size_t)1024 * 1024)

bool rs_html_write(const char *path, const char *trace_json, rs_error *err);

/* `raystep trace ... --compare OPTIONS --html OUT.html`: the second trace and the names
 * of both sides (the options each was traced with). */
typedef struct rs_html_pair {
    const char *second;     /* trace B's JSON text */
    const char *a_name;     /* e.g. "--accel list --sphere algebraic --triangle edges" */
    const char *b_name;
    const char *options;    /* --compare's OPTIONS as given */
} rs_html_pair;

/* The page of rs_html_write with trace_json as A (in parts when big, as there) and
 * pair->second whole in the element rs-compare-trace after A's parts, announced after
 * A's first element by window.RS_EMBEDDED_COMPARE = {element, a, b, options}: the page
 * opens in the compare view (viewer/compare-view.js) once it is read whole. */
bool rs_html_write_pair(const char *path, const char *trace_json, const rs_html_pair *pair, rs_error *err);

/* The line of viewer/studio.html that stands for the viewer's scripts. */
#define RS_HTML_SCRIPTS_MARK "<!-- the viewer's scripts: those of index.html (raystep serve writes them here) -->"

/* viewer/studio.html as `raystep serve` sends it: its RS_HTML_SCRIPTS_MARK line
 * replaced by the <script src> lines of index.html but the lesson list's, so that
 * the viewer's scripts are listed once, in index.html. A malloc'd text of *size
 * bytes, or NULL with err. */
char *rs_html_studio(size_t *size, rs_error *err);

#endif
