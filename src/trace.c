/* trace.c: the step recorder. Each step is written out as JSON text as soon as it can
 * no longer change, so a long trace never sits in memory as a tree.
 * Lesson: all of them (the format is documented in trace.h).
 *
 * A step can change while it is open (its children are being recorded) and until the
 * next step outside it begins: scene.intersect, for one, adds its closest hit after
 * rs_trace_close. So a step is kept as a small tree of nodes (its "pool") while it is
 * live, and written out when a new step starts that is not inside it, or when the
 * trace is printed. The text of a step comes before that of its children, which are
 * written first; a live step therefore keeps its place ("hole") in the steps' text
 * and its own text is inserted there when it is written out.
 *
 * The text is the layout cJSON_Print gives (the format's first writer, which the
 * traces in traces/ were made with): members one per line, indented with tabs,
 * "key":<tab>value; arrays on one line, ", " between elements; an empty object as
 * "{", a new line and the closing indent. */
#include "trace.h"

#include <assert.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RS_TRACE_MAX_DEPTH 256
#define NODES_PER_CHUNK 64
#define NO_KEY UINT32_MAX

/* Under AddressSanitizer a written-out step's memory is freed rather than reused, so
 * that a write to it (a step changed after it could no longer change, which would
 * be lost from the trace) is reported as a use after free. */
#if defined(__SANITIZE_ADDRESS__)
#  define REUSE_POOLS 0
#elif defined(__has_feature)
#  if __has_feature(address_sanitizer)
#    define REUSE_POOLS 0
#  endif
#endif
#ifndef REUSE_POOLS
#  define REUSE_POOLS 1
#endif

typedef enum { NODE_OBJECT, NODE_ARRAY, NODE_RAW, NODE_STRING } node_type;

/* Growing text; offsets into it stay valid when it moves. */
typedef struct {
    char *p;
    size_t len, cap;
} text;

typedef struct pool pool;

/* One JSON value of a step (or of the header or footer). */
struct rs_step {
    pool *owner;
    node_type type;
    uint32_t key;        /* offset of the key in owner->chars; NO_KEY in an array */
    uint32_t value;      /* RAW: the text as written; STRING: the string, unescaped */
    rs_step *first, *last, *next;   /* children in the order they were added */
};

typedef struct chunk {
    struct chunk *next;
    rs_step nodes[NODES_PER_CHUNK];
} chunk;

/* A live step, or the header or footer: its nodes and their strings. */
struct pool {
    rs_trace *tr;
    rs_step root;
    long id;             /* the step's id; -1 for the header and footer */
    long parent;         /* -1: null */
    uint32_t kind;
    bool open;           /* between rs_trace_open and rs_trace_close */
    size_t hole;         /* where its text goes in tr->steps */
    chunk *chunks, *cur; /* cur: the chunk being filled */
    int used;            /* nodes used in cur */
    text chars;          /* keys and values, NUL-terminated */
    pool *next_free;
};

struct rs_trace {
    pool *header;        /* document fields before "steps" */
    pool *footer;        /* document fields after "steps" */
    text steps;          /* the steps written out so far, live ones as holes */
    pool *live[RS_TRACE_MAX_DEPTH + 2];   /* steps not written out yet, by id */
    int n_live;
    pool *free_pools;
    long n_steps;        /* steps recorded */
    long max_steps;      /* recording stops at this many */
    bool truncated;      /* a step was dropped */
    bool failed;         /* out of memory: the trace cannot be printed */
    int depth;           /* open steps */
    pool *open[RS_TRACE_MAX_DEPTH];   /* the open steps; NULL for a dropped one */
};

/* ---- text ---- */

static bool text_reserve(text *t, size_t extra)
{
    if (t->len + extra + 1 <= t->cap) return true;
    size_t cap = t->cap ? t->cap : 256;
    while (cap < t->len + extra + 1) cap *= 2;
    char *p = realloc(t->p, cap);
    if (p == NULL) return false;
    t->p = p;
    t->cap = cap;
    return true;
}

/* Appends; on failure the text is left as it was and false returned. */
static bool text_put(text *t, const char *s, size_t n)
{
    if (!text_reserve(t, n)) return false;
    memcpy(t->p + t->len, s, n);
    t->len += n;
    t->p[t->len] = '\0';
    return true;
}

static bool text_puts(text *t, const char *s) { return text_put(t, s, strlen(s)); }

static bool text_tabs(text *t, int n)
{
    static const char tabs[] = "\t\t\t\t\t\t\t\t\t\t\t\t\t\t\t\t";
    bool ok = true;
    for (; n > 16 && ok; n -= 16) ok = text_put(t, tabs, 16);
    return ok && text_put(t, tabs, (size_t)n);
}

static bool text_long(text *t, long v)
{
    char buf[24];
    char *end = buf + sizeof buf, *p = end;
    unsigned long u = v < 0 ? 0UL - (unsigned long)v : (unsigned long)v;
    do {
        *--p = (char)('0' + (int)(u % 10));
        u /= 10;
    } while (u != 0);
    if (v < 0) *--p = '-';
    return text_put(t, p, (size_t)(end - p));
}

/* A JSON string as cJSON writes one: ", \ and the control characters escaped (\b \f
 * \n \r \t, others as \u00xx), every other byte (UTF-8 included) as it is. */
static bool text_string(text *t, const char *s)
{
    bool ok = text_put(t, "\"", 1);
    const char *run = s;
    for (; ok && *s != '\0'; s++) {
        const unsigned char c = (unsigned char)*s;
        if (c >= 32 && c != '"' && c != '\\') continue;
        ok = text_put(t, run, (size_t)(s - run));
        char esc[8];
        switch (c) {
        case '"': strcpy(esc, "\\\""); break;
        case '\\': strcpy(esc, "\\\\"); break;
        case '\b': strcpy(esc, "\\b"); break;
        case '\f': strcpy(esc, "\\f"); break;
        case '\n': strcpy(esc, "\\n"); break;
        case '\r': strcpy(esc, "\\r"); break;
        case '\t': strcpy(esc, "\\t"); break;
        default: snprintf(esc, sizeof esc, "\\u%04x", c); break;
        }
        ok = ok && text_puts(t, esc);
        run = s + 1;
    }
    return ok && text_put(t, run, (size_t)(s - run)) && text_put(t, "\"", 1);
}

/* ---- nodes ---- */

static const char *chars_at(const pool *p, uint32_t off) { return p->chars.p + off; }

/* Stores s in the pool's characters; NO_KEY when out of memory. */
static uint32_t store(pool *p, const char *s)
{
    const size_t off = p->chars.len;
    if (off >= NO_KEY - 1 || !text_put(&p->chars, s, strlen(s) + 1)) return NO_KEY;
    return (uint32_t)off;
}

static void fail(pool *p) { p->tr->failed = true; }

/* A new node of type, under parent with key (NULL in an array); NULL when out of memory. */
static rs_step *add_node(rs_step *parent, const char *key, node_type type)
{
    pool *p = parent->owner;
    if (p->cur == NULL || p->used == NODES_PER_CHUNK) {
        chunk *c = p->cur != NULL ? p->cur->next : p->chunks;
        if (c == NULL) {
            c = malloc(sizeof *c);
            if (c == NULL) {
                fail(p);
                return NULL;
            }
            c->next = NULL;
            if (p->cur != NULL) p->cur->next = c;
            else p->chunks = c;
        }
        p->cur = c;
        p->used = 0;
    }
    rs_step *n = &p->cur->nodes[p->used];
    n->owner = p;
    n->type = type;
    n->key = NO_KEY;
    n->value = NO_KEY;
    n->first = n->last = n->next = NULL;
    if (key != NULL && (n->key = store(p, key)) == NO_KEY) {
        fail(p);
        return NULL;
    }
    p->used++;
    if (parent->last != NULL) parent->last->next = n;
    else parent->first = n;
    parent->last = n;
    return n;
}

static void add_value(rs_step *parent, const char *key, node_type type, const char *value)
{
    rs_step *n = add_node(parent, key, type);
    if (n != NULL && (n->value = store(n->owner, value)) == NO_KEY) fail(n->owner);
}

/* The first child with key, as cJSON_GetObjectItemCaseSensitive finds it. */
static rs_step *child(const rs_step *s, const char *key)
{
    for (rs_step *c = s->first; c != NULL; c = c->next)
        if (c->key != NO_KEY && strcmp(chars_at(c->owner, c->key), key) == 0) return c;
    return NULL;
}

/* ---- pools ---- */

static pool *pool_new(rs_trace *tr)
{
    pool *p = tr->free_pools;
    if (p != NULL) {
        tr->free_pools = p->next_free;
    } else {
        p = calloc(1, sizeof *p);
        if (p == NULL) return NULL;
        p->tr = tr;
    }
    p->root.owner = p;
    p->root.type = NODE_OBJECT;
    p->root.key = NO_KEY;
    p->root.first = p->root.last = p->root.next = NULL;
    p->id = p->parent = -1;
    p->open = false;
    p->cur = NULL;
    p->used = 0;
    p->chars.len = 0;
    return p;
}

static void pool_free(pool *p)
{
    if (p == NULL) return;
    for (chunk *c = p->chunks; c != NULL;) {
        chunk *next = c->next;
        free(c);
        c = next;
    }
    free(p->chars.p);
    free(p);
}

static void pool_release(rs_trace *tr, pool *p)
{
    if (!REUSE_POOLS) {
        pool_free(p);
        return;
    }
    p->next_free = tr->free_pools;
    tr->free_pools = p;
}

/* ---- writing JSON ---- */

static bool write_value(text *t, const rs_step *n, int depth);

/* The members of an object at depth, each on its own line; `more` when further
 * members follow the last of these. */
static bool write_members(text *t, const rs_step *first, int depth, bool more)
{
    bool ok = true;
    for (const rs_step *c = first; ok && c != NULL; c = c->next) {
        /* A member without a key (an element pushed into what was not an array)
         * is written as cJSON writes one, with the key "". */
        const char *key = c->key != NO_KEY ? chars_at(c->owner, c->key) : "";
        ok = text_tabs(t, depth + 1) && text_string(t, key) && text_put(t, ":\t", 2) &&
             write_value(t, c, depth + 1) && text_puts(t, c->next != NULL || more ? ",\n" : "\n");
    }
    return ok;
}

static bool write_value(text *t, const rs_step *n, int depth)
{
    switch (n->type) {
    case NODE_RAW:
        return text_puts(t, chars_at(n->owner, n->value));
    case NODE_STRING:
        return text_string(t, chars_at(n->owner, n->value));
    case NODE_ARRAY: {
        bool ok = text_put(t, "[", 1);
        for (const rs_step *c = n->first; ok && c != NULL; c = c->next)
            ok = write_value(t, c, depth + 1) && (c->next == NULL || text_put(t, ", ", 2));
        return ok && text_put(t, "]", 1);
    }
    case NODE_OBJECT:
        return text_put(t, "{\n", 2) && write_members(t, n->first, depth, false) && text_tabs(t, depth) &&
               text_put(t, "}", 1);
    }
    return false;
}

/* A step as an element of the document's "steps" (depth 2), with the ", " that
 * separates it from the one before. */
static bool write_step(text *t, const pool *p)
{
    bool ok = (p->id == 0 || text_put(t, ", ", 2)) && text_puts(t, "{\n\t\t\t\"id\":\t") && text_long(t, p->id) &&
              text_puts(t, ",\n\t\t\t\"parent\":\t");
    ok = ok && (p->parent < 0 ? text_puts(t, "null") : text_long(t, p->parent));
    ok = ok && text_puts(t, ",\n\t\t\t\"kind\":\t") && text_string(t, chars_at(p, p->kind)) &&
         text_puts(t, p->root.first != NULL ? ",\n" : "\n");
    return ok && write_members(t, p->root.first, 2, false) && text_puts(t, "\t\t}");
}

/* Writes out live[i] at its hole and lets it go. */
static void seal(rs_trace *tr, int i)
{
    pool *p = tr->live[i];
    text *t = &tr->steps;
    const size_t before = t->len;
    if (p->hole == t->len) {
        /* Nothing after it yet (the usual case): straight onto the end. */
        if (!write_step(t, p)) {
            t->len = before;
            tr->failed = true;
        }
    } else {
        text one = {0};
        if (write_step(&one, p) && text_reserve(t, one.len)) {
            memmove(t->p + p->hole + one.len, t->p + p->hole, t->len - p->hole + 1);
            memcpy(t->p + p->hole, one.p, one.len);
            t->len += one.len;
        } else {
            tr->failed = true;
        }
        free(one.p);
    }
    const size_t grown = t->len - before;
    for (int k = i + 1; k < tr->n_live; k++) tr->live[k]->hole += grown;
    memmove(&tr->live[i], &tr->live[i + 1], (size_t)(tr->n_live - i - 1) * sizeof tr->live[0]);
    tr->n_live--;
    pool_release(tr, p);
}

/* Every live step that is not open can no longer change once a new step begins. */
static void seal_closed(rs_trace *tr)
{
    for (int i = tr->n_live - 1; i >= 0; i--)
        if (!tr->live[i]->open) seal(tr, i);
}

/* ---- the recorder's interface ---- */

rs_trace *rs_trace_create(long max_steps)
{
    rs_trace *tr = calloc(1, sizeof *tr);
    if (tr == NULL) return NULL;
    tr->max_steps = max_steps > 0 ? max_steps : RS_TRACE_DEFAULT_MAX_STEPS;
    tr->header = pool_new(tr);
    tr->footer = pool_new(tr);
    if (tr->header == NULL || tr->footer == NULL || !text_reserve(&tr->steps, 0)) {
        rs_trace_destroy(tr);
        return NULL;
    }
    tr->steps.p[0] = '\0';
    return tr;
}

void rs_trace_destroy(rs_trace *tr)
{
    if (tr == NULL) return;
    pool_free(tr->header);
    pool_free(tr->footer);
    for (int i = 0; i < tr->n_live; i++) pool_free(tr->live[i]);
    while (tr->free_pools != NULL) {
        pool *next = tr->free_pools->next_free;
        pool_free(tr->free_pools);
        tr->free_pools = next;
    }
    free(tr->steps.p);
    free(tr);
}

static rs_step *new_step(rs_trace *tr, const char *kind, bool open)
{
    if (tr->n_steps >= tr->max_steps) {
        tr->truncated = true;
        return NULL;
    }
    long parent = -1;
    const int top = tr->depth < RS_TRACE_MAX_DEPTH ? tr->depth : RS_TRACE_MAX_DEPTH;
    for (int k = top - 1; k >= 0 && parent < 0; k--)
        if (tr->open[k] != NULL) parent = tr->open[k]->id;
    seal_closed(tr);
    pool *p = pool_new(tr);
    if (p == NULL || (p->kind = store(p, kind)) == NO_KEY) {
        if (p != NULL) pool_release(tr, p);
        tr->failed = tr->truncated = true;
        return NULL;
    }
    assert(tr->n_live < RS_TRACE_MAX_DEPTH + 2);
    p->id = tr->n_steps++;
    p->parent = parent;
    p->open = open;
    p->hole = tr->steps.len;
    tr->live[tr->n_live++] = p;
    return &p->root;
}

rs_step *rs_trace_step(rs_trace *tr, const char *kind)
{
    if (tr == NULL) return NULL;
    return new_step(tr, kind, false);
}

rs_step *rs_trace_open(rs_trace *tr, const char *kind)
{
    if (tr == NULL) return NULL;
    assert(tr->depth < RS_TRACE_MAX_DEPTH);
    rs_step *s = tr->depth < RS_TRACE_MAX_DEPTH ? new_step(tr, kind, true) : NULL;
    if (tr->depth < RS_TRACE_MAX_DEPTH) tr->open[tr->depth] = s != NULL ? s->owner : NULL;
    tr->depth++;
    return s;
}

void rs_trace_close(rs_trace *tr)
{
    if (tr == NULL) return;
    assert(tr->depth > 0);
    if (tr->depth == 0) return;
    tr->depth--;
    if (tr->depth < RS_TRACE_MAX_DEPTH && tr->open[tr->depth] != NULL) tr->open[tr->depth]->open = false;
}

long rs_step_id(const rs_step *s)
{
    if (s == NULL || s != &s->owner->root) return -1;
    return s->owner->id;
}

long rs_trace_n_steps(const rs_trace *tr) { return tr->n_steps; }
bool rs_trace_truncated(const rs_trace *tr) { return tr->truncated; }
rs_step *rs_trace_header(rs_trace *tr) { return tr ? &tr->header->root : NULL; }
rs_step *rs_trace_footer(rs_trace *tr) { return tr ? &tr->footer->root : NULL; }

void rs_step_num(rs_step *s, const char *key, double v)
{
    if (s == NULL) return;
    char buf[32];
    rs_format_double(v, buf);
    add_value(s, key, NODE_RAW, buf);
}

void rs_step_int(rs_step *s, const char *key, long v)
{
    if (s == NULL) return;
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    add_value(s, key, NODE_RAW, buf);
}

void rs_step_bool(rs_step *s, const char *key, bool v)
{
    if (s == NULL) return;
    add_value(s, key, NODE_RAW, v ? "true" : "false");
}

void rs_step_str(rs_step *s, const char *key, const char *v)
{
    if (s == NULL) return;
    if (v == NULL) add_value(s, key, NODE_RAW, "null");
    else add_value(s, key, NODE_STRING, v);
}

void rs_step_null(rs_step *s, const char *key)
{
    if (s == NULL) return;
    add_value(s, key, NODE_RAW, "null");
}

/* Appends the array of v[0..n) to parent (under key, or as an element when key is NULL). */
static void add_numbers(rs_step *parent, const char *key, const double *v, int n)
{
    rs_step *arr = add_node(parent, key, NODE_ARRAY);
    for (int k = 0; arr != NULL && k < n; k++) {
        char buf[32];
        rs_format_double(v[k], buf);
        add_value(arr, NULL, NODE_RAW, buf);
    }
}

void rs_step_nums(rs_step *s, const char *key, const double *v, int n)
{
    if (s == NULL) return;
    add_numbers(s, key, v, n);
}

void rs_step_ints(rs_step *s, const char *key, const long *v, int n)
{
    if (s == NULL) return;
    rs_step *arr = add_node(s, key, NODE_ARRAY);
    for (int k = 0; arr != NULL && k < n; k++) {
        char buf[32];
        snprintf(buf, sizeof buf, "%ld", v[k]);
        add_value(arr, NULL, NODE_RAW, buf);
    }
}

void rs_step_vec(rs_step *s, const char *key, rs_vec3 v)
{
    double xyz[3] = {v.x, v.y, v.z};
    rs_step_nums(s, key, xyz, 3);
}

rs_step *rs_step_obj(rs_step *s, const char *key)
{
    if (s == NULL) return NULL;
    rs_step *c = child(s, key);
    return c != NULL ? c : add_node(s, key, NODE_OBJECT);
}

static rs_step *array_under(rs_step *s, const char *key)
{
    rs_step *c = child(s, key);
    return c != NULL ? c : add_node(s, key, NODE_ARRAY);
}

rs_step *rs_step_push(rs_step *s, const char *key)
{
    if (s == NULL) return NULL;
    rs_step *arr = array_under(s, key);
    return arr != NULL ? add_node(arr, NULL, NODE_OBJECT) : NULL;
}

void rs_step_push_vec(rs_step *s, const char *key, rs_vec3 v)
{
    if (s == NULL) return;
    rs_step *arr = array_under(s, key);
    const double xyz[3] = {v.x, v.y, v.z};
    if (arr != NULL) add_numbers(arr, NULL, xyz, 3);
}

void rs_step_push_int(rs_step *s, const char *key, long v)
{
    if (s == NULL) return;
    rs_step *arr = array_under(s, key);
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    if (arr != NULL) add_value(arr, NULL, NODE_RAW, buf);
}

rs_step *rs_step_note(rs_step *s, const char *id, const char *fmt, ...)
{
    if (s == NULL) return NULL;
    char body[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    rs_step *note = rs_step_push(s, "notes");
    rs_step_str(note, "id", id);
    rs_step_str(note, "text", body);
    return note;
}

void rs_note_num(rs_step *note, const char *key, double v)
{
    if (note == NULL) return;
    rs_step_num(rs_step_obj(note, "values"), key, v);
}

void rs_note_int(rs_step *note, const char *key, long v)
{
    if (note == NULL) return;
    rs_step_int(rs_step_obj(note, "values"), key, v);
}

void rs_note_str(rs_step *note, const char *key, const char *v)
{
    if (note == NULL) return;
    rs_step_str(rs_step_obj(note, "values"), key, v);
}

bool rs_step_has_note(const rs_step *s, const char *id)
{
    if (s == NULL) return false;
    const rs_step *notes = child(s, "notes");
    for (const rs_step *note = notes != NULL ? notes->first : NULL; note != NULL; note = note->next) {
        const rs_step *nid = child(note, "id");
        if (nid != NULL && nid->type == NODE_STRING && strcmp(chars_at(nid->owner, nid->value), id) == 0)
            return true;
    }
    return false;
}

/* ---- the document ---- */

/* The document up to the steps' opening bracket: the header, then truncated and
 * max_steps. */
static bool write_head(text *t, const rs_trace *tr)
{
    return text_put(t, "{\n", 2) && write_members(t, tr->header->root.first, 0, true) &&
           text_puts(t, tr->truncated ? "\t\"truncated\":\ttrue,\n\t\"max_steps\":\t" : "\t\"truncated\":\tfalse,\n\t\"max_steps\":\t") &&
           text_long(t, tr->max_steps) && text_puts(t, ",\n\t\"steps\":\t[");
}

/* From the steps' closing bracket to the end: the footer. */
static bool write_tail(text *t, const rs_trace *tr)
{
    const rs_step *first = tr->footer->root.first;
    return text_puts(t, first != NULL ? "],\n" : "]\n") && write_members(t, first, 0, false) && text_put(t, "}", 1);
}

char *rs_trace_print(const rs_trace *tr)
{
    if (tr->failed) return NULL;
    text t = {0};
    bool ok = write_head(&t, tr);
    /* The written-out steps, each live one's text in its hole. */
    size_t from = 0;
    for (int i = 0; ok && i < tr->n_live; i++) {
        const pool *p = tr->live[i];
        ok = text_put(&t, tr->steps.p + from, p->hole - from) && write_step(&t, p);
        from = p->hole;
    }
    ok = ok && text_put(&t, tr->steps.p + from, tr->steps.len - from) && write_tail(&t, tr);
    if (!ok) {
        free(t.p);
        return NULL;
    }
    return t.p;
}

char *rs_trace_finish(rs_trace *tr)
{
    if (tr == NULL) return NULL;
    while (tr->n_live > 0) seal(tr, tr->n_live - 1);
    text head = {0};
    text *t = &tr->steps;
    char *doc = NULL;
    if (!tr->failed && write_head(&head, tr) && text_reserve(t, head.len)) {
        /* The head goes in front of the steps' text, in the same buffer: a long
         * trace is then never in memory twice. */
        memmove(t->p + head.len, t->p, t->len + 1);
        memcpy(t->p, head.p, head.len);
        t->len += head.len;
        if (write_tail(t, tr)) {
            doc = t->p;
            t->p = NULL;
        }
    }
    free(head.p);
    rs_trace_destroy(tr);
    return doc;
}
