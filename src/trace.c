/* trace.c: the step recorder; builds the trace as a cJSON tree and prints it.
 * Lesson: all of them (the format is documented in trace.h). */
#include "trace.h"

#include <assert.h>
#include <cJSON.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RS_TRACE_MAX_DEPTH 256

struct rs_trace {
    cJSON *header;               /* document fields before "steps" */
    cJSON *steps;                /* the array of steps */
    cJSON *footer;               /* document fields after "steps" */
    long n_steps;                /* steps recorded */
    long max_steps;              /* recording stops at this many */
    bool truncated;              /* a step was dropped */
    int depth;                   /* open steps */
    long open[RS_TRACE_MAX_DEPTH]; /* ids of the open steps; -1 for a dropped one */
};

static cJSON *as_json(rs_step *s) { return (cJSON *)s; }
static const cJSON *as_cjson(const rs_step *s) { return (const cJSON *)s; }

rs_trace *rs_trace_create(long max_steps)
{
    rs_trace *tr = calloc(1, sizeof *tr);
    if (tr == NULL) return NULL;
    tr->header = cJSON_CreateObject();
    tr->steps = cJSON_CreateArray();
    tr->footer = cJSON_CreateObject();
    tr->max_steps = max_steps > 0 ? max_steps : RS_TRACE_DEFAULT_MAX_STEPS;
    if (tr->header == NULL || tr->steps == NULL || tr->footer == NULL) {
        rs_trace_destroy(tr);
        return NULL;
    }
    return tr;
}

void rs_trace_destroy(rs_trace *tr)
{
    if (tr == NULL) return;
    cJSON_Delete(tr->header);
    cJSON_Delete(tr->steps);
    cJSON_Delete(tr->footer);
    free(tr);
}

void rs_format_double(double v, char *buf)
{
    if (isnan(v)) { strcpy(buf, "\"nan\""); return; }
    if (isinf(v)) { strcpy(buf, v > 0 ? "\"inf\"" : "\"-inf\""); return; }
    /* The shortest of %.15g, %.16g, %.17g that reads back to exactly v. */
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) break;
    }
}

static void add_raw_number(cJSON *obj, const char *key, double v)
{
    char buf[32];
    rs_format_double(v, buf);
    cJSON_AddRawToObject(obj, key, buf);
}

static rs_step *new_step(rs_trace *tr, const char *kind)
{
    if (tr->n_steps >= tr->max_steps) {
        tr->truncated = true;
        return NULL;
    }
    cJSON *s = cJSON_CreateObject();
    if (s == NULL) {
        tr->truncated = true;
        return NULL;
    }
    long parent = -1;
    for (int k = tr->depth - 1; k >= 0 && parent < 0; k--) parent = tr->open[k];
    cJSON_AddNumberToObject(s, "id", (double)tr->n_steps);
    if (parent < 0) cJSON_AddNullToObject(s, "parent");
    else cJSON_AddNumberToObject(s, "parent", (double)parent);
    cJSON_AddStringToObject(s, "kind", kind);
    cJSON_AddItemToArray(tr->steps, s);
    tr->n_steps++;
    return (rs_step *)s;
}

rs_step *rs_trace_step(rs_trace *tr, const char *kind)
{
    if (tr == NULL) return NULL;
    return new_step(tr, kind);
}

rs_step *rs_trace_open(rs_trace *tr, const char *kind)
{
    if (tr == NULL) return NULL;
    rs_step *s = new_step(tr, kind);
    assert(tr->depth < RS_TRACE_MAX_DEPTH);
    if (tr->depth < RS_TRACE_MAX_DEPTH) tr->open[tr->depth] = rs_step_id(s);
    tr->depth++;
    return s;
}

void rs_trace_close(rs_trace *tr)
{
    if (tr == NULL) return;
    assert(tr->depth > 0);
    if (tr->depth > 0) tr->depth--;
}

long rs_step_id(const rs_step *s)
{
    if (s == NULL) return -1;
    const cJSON *id = cJSON_GetObjectItemCaseSensitive(as_cjson(s), "id");
    return id != NULL ? (long)id->valuedouble : -1;
}

long rs_trace_n_steps(const rs_trace *tr) { return tr->n_steps; }
bool rs_trace_truncated(const rs_trace *tr) { return tr->truncated; }
rs_step *rs_trace_header(rs_trace *tr) { return tr ? (rs_step *)tr->header : NULL; }
rs_step *rs_trace_footer(rs_trace *tr) { return tr ? (rs_step *)tr->footer : NULL; }

void rs_step_num(rs_step *s, const char *key, double v)
{
    if (s == NULL) return;
    add_raw_number(as_json(s), key, v);
}

void rs_step_int(rs_step *s, const char *key, long v)
{
    if (s == NULL) return;
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    cJSON_AddRawToObject(as_json(s), key, buf);
}

void rs_step_bool(rs_step *s, const char *key, bool v)
{
    if (s == NULL) return;
    cJSON_AddBoolToObject(as_json(s), key, v);
}

void rs_step_str(rs_step *s, const char *key, const char *v)
{
    if (s == NULL) return;
    if (v == NULL) cJSON_AddNullToObject(as_json(s), key);
    else cJSON_AddStringToObject(as_json(s), key, v);
}

void rs_step_null(rs_step *s, const char *key)
{
    if (s == NULL) return;
    cJSON_AddNullToObject(as_json(s), key);
}

static cJSON *number_array(const double *v, int n)
{
    cJSON *arr = cJSON_CreateArray();
    for (int k = 0; arr != NULL && k < n; k++) {
        char buf[32];
        rs_format_double(v[k], buf);
        cJSON_AddItemToArray(arr, cJSON_CreateRaw(buf));
    }
    return arr;
}

void rs_step_nums(rs_step *s, const char *key, const double *v, int n)
{
    if (s == NULL) return;
    cJSON_AddItemToObject(as_json(s), key, number_array(v, n));
}

void rs_step_ints(rs_step *s, const char *key, const long *v, int n)
{
    if (s == NULL) return;
    cJSON *arr = cJSON_CreateArray();
    for (int k = 0; arr != NULL && k < n; k++) {
        char buf[32];
        snprintf(buf, sizeof buf, "%ld", v[k]);
        cJSON_AddItemToArray(arr, cJSON_CreateRaw(buf));
    }
    cJSON_AddItemToObject(as_json(s), key, arr);
}

void rs_step_vec(rs_step *s, const char *key, rs_vec3 v)
{
    double xyz[3] = {v.x, v.y, v.z};
    rs_step_nums(s, key, xyz, 3);
}

rs_step *rs_step_obj(rs_step *s, const char *key)
{
    if (s == NULL) return NULL;
    cJSON *child = cJSON_GetObjectItemCaseSensitive(as_json(s), key);
    if (child == NULL) child = cJSON_AddObjectToObject(as_json(s), key);
    return (rs_step *)child;
}

static cJSON *array_under(cJSON *obj, const char *key)
{
    cJSON *arr = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (arr == NULL) arr = cJSON_AddArrayToObject(obj, key);
    return arr;
}

rs_step *rs_step_push(rs_step *s, const char *key)
{
    if (s == NULL) return NULL;
    cJSON *arr = array_under(as_json(s), key);
    cJSON *item = cJSON_CreateObject();
    if (arr == NULL || item == NULL) {
        cJSON_Delete(item);
        return NULL;
    }
    cJSON_AddItemToArray(arr, item);
    return (rs_step *)item;
}

void rs_step_push_vec(rs_step *s, const char *key, rs_vec3 v)
{
    if (s == NULL) return;
    cJSON *arr = array_under(as_json(s), key);
    double xyz[3] = {v.x, v.y, v.z};
    if (arr != NULL) cJSON_AddItemToArray(arr, number_array(xyz, 3));
}

void rs_step_push_int(rs_step *s, const char *key, long v)
{
    if (s == NULL) return;
    cJSON *arr = array_under(as_json(s), key);
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    if (arr != NULL) cJSON_AddItemToArray(arr, cJSON_CreateRaw(buf));
}

void rs_step_note(rs_step *s, const char *id, const char *fmt, ...)
{
    if (s == NULL) return;
    char text[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    rs_step *note = rs_step_push(s, "notes");
    rs_step_str(note, "id", id);
    rs_step_str(note, "text", text);
}

bool rs_step_has_note(const rs_step *s, const char *id)
{
    if (s == NULL) return false;
    const cJSON *notes = cJSON_GetObjectItemCaseSensitive(as_cjson(s), "notes");
    const cJSON *note;
    cJSON_ArrayForEach(note, notes) {
        const cJSON *nid = cJSON_GetObjectItemCaseSensitive(note, "id");
        if (cJSON_IsString(nid) && strcmp(nid->valuestring, id) == 0) return true;
    }
    return false;
}

char *rs_trace_print(const rs_trace *tr)
{
    /* Assemble header, truncation, steps and footer into one document, print it,
     * then take the pieces back so the trace stays intact. */
    cJSON *doc = cJSON_CreateObject();
    if (doc == NULL) return NULL;
    cJSON *item;
    cJSON_ArrayForEach(item, tr->header)
        cJSON_AddItemReferenceToObject(doc, item->string, item);
    cJSON_AddBoolToObject(doc, "truncated", tr->truncated);
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", tr->max_steps);
    cJSON_AddRawToObject(doc, "max_steps", buf);
    cJSON_AddItemReferenceToObject(doc, "steps", tr->steps);
    cJSON_ArrayForEach(item, tr->footer)
        cJSON_AddItemReferenceToObject(doc, item->string, item);
    char *text = cJSON_Print(doc);
    cJSON_Delete(doc);   /* deletes only the references */
    return text;
}
