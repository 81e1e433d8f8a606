/* serve_query.c: a request's query parameters to render and trace options. Each value
 * is checked by the command line's own rs_cli_take_value (cli_values.c), so that
 * /api/trace?accel=bvhh says what `raystep trace --accel bvhh` says.
 * Lesson: none. */
#include "serve_int.h"

#include <string.h>

#include "cli_int.h"
#include "suggest.h"

/* The options a request may set, by the command line's names without the dashes. */
static const char *const known[] = {"pixel",       "size",         "accel",       "grid-res",  "bsp-planes",
                                    "octree-depth", "octree-leaf", "sphere",      "triangle",  "spp",
                                    "max-steps",   "heatmap-max",  "lesson"};
enum { N_KNOWN = (int)(sizeof known / sizeof known[0]) };

static bool take(rs_serve_query *q, const char *k, const char *v, rs_error *err)
{
    if (strcmp(k, "lesson") == 0) {
        q->lesson = v;
        return true;
    }
    if (strcmp(k, "_") == 0) return true; /* the page's cache-buster: a new address after an edit */
    for (int n = 0; n < N_KNOWN; n++)
        if (strcmp(k, known[n]) == 0) return rs_cli_take_value(&q->opt, (int)rs_cli_option_by_name(k)->id, v, err);
    const char *near = rs_suggest_nearest(k, known, N_KNOWN);
    if (near != NULL) rs_error_set(err, 2, NULL, NULL, "unknown parameter '%s' (did you mean %s?)", k, near);
    else rs_error_set(err, 2, NULL, NULL, "unknown parameter '%s'", k);
    return false;
}

bool rs_serve_query_parse(const rs_serve_param *params, int n, bool allow_all, rs_serve_query *q, rs_error *err)
{
    rs_cli_set_defaults(&q->opt);
    /* As trace, accel=all is taken; as render, refused. */
    q->opt.command = allow_all ? RS_CMD_TRACE : RS_CMD_RENDER;
    q->lesson = NULL;
    for (int k = 0; k < n; k++)
        if (!take(q, params[k].key, params[k].value != NULL ? params[k].value : "", err)) return false;
    return true;
}
