/* trace_diff.c: `raystep diff`: two traces of one pixel, aligned by what each step tests.
 * Lessons 04, 07 and 15 (see trace_diff.h for the alignment rule). */
#include "trace_diff.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fileio.h"
#include "i18n.h"
#include "scene_json.h"

/* Runs of at least this many one-sided rows print as one line (unless all rows asked). */
#define RS_DIFF_FOLD 4

/* A trace of 100,000 steps is about 85 MB; twice that is still a trace. */
#define RS_DIFF_MAX_BYTES (512L << 20)

/* ---- reading a side ------------------------------------------------------------------ */

static const char *string_of(const cJSON *obj, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
    return cJSON_IsString(v) ? v->valuestring : NULL;
}

static bool int_of(const cJSON *obj, const char *key, int *out)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!cJSON_IsNumber(v) || !(v->valuedouble >= -1e9 && v->valuedouble <= 1e9))
        return false;
    *out = (int)v->valuedouble;
    return true;
}

/* The hit of a document ("hit": {object, prim, t} or null) or of a run's accel.run step
 * (object, prim, t, each null on a miss). */
static void read_hit(rs_diff_side *side, const cJSON *from)
{
    const cJSON *t = cJSON_GetObjectItemCaseSensitive(from, "t");
    side->hit = cJSON_IsObject(from) && cJSON_IsNumber(t) && int_of(from, "object", &side->object) &&
                int_of(from, "prim", &side->prim);
    side->t = side->hit ? t->valuedouble : 0.0;
    if (!side->hit)
        side->object = side->prim = -1;
}

bool rs_diff_side_from_doc(rs_diff_side *side, const cJSON *doc, const char *run, const char *label,
                           rs_error *err)
{
    memset(side, 0, sizeof *side);
    side->label = label;
    side->doc = doc;
    const char *format = string_of(doc, "format");
    side->steps = cJSON_GetObjectItemCaseSensitive(doc, "steps");
    if (!cJSON_IsObject(doc) || format == NULL || strcmp(format, "raystep-trace") != 0 ||
        !cJSON_IsArray(side->steps)) {
        rs_error_set(err, RS_ERR_INPUT, label, NULL,
                     "not a raystep trace (no \"format\": \"raystep-trace\" and \"steps\" array); "
                     "make one with `raystep trace SCENE.json --pixel I,J -o TRACE.json`");
        return false;
    }
    int n = cJSON_GetArraySize(side->steps);
    const cJSON *runs = cJSON_GetObjectItemCaseSensitive(doc, "runs");
    if (run == NULL) {
        if (cJSON_IsArray(runs)) {
            rs_error_set(err, RS_ERR_INPUT, label, NULL,
                         "a trace of every accelerator (--accel all): name one of its runs, as FILE#bvh");
            return false;
        }
        side->accel = string_of(doc, "accel");
        side->begin = 0;
        side->end = n;
        read_hit(side, cJSON_GetObjectItemCaseSensitive(doc, "hit"));
        return true;
    }
    if (!cJSON_IsArray(runs)) {
        rs_error_set(err, RS_ERR_INPUT, label, NULL,
                     "#%s names a run, but this trace has no runs (only `--accel all` traces have)", run);
        return false;
    }
    char names[256] = "";
    int k = 0;
    for (const cJSON *r = runs->child; r != NULL; r = r->next, k++) {
        const char *accel = string_of(r, "accel");
        int first;
        if (accel == NULL || !int_of(r, "step", &first) || first < 0 || first >= n) {
            char path[32];
            snprintf(path, sizeof path, "runs[%d]", k);
            rs_error_set(err, RS_ERR_INPUT, label, path, "a run needs \"accel\" and the index of its \"step\"");
            return false;
        }
        if (strcmp(accel, run) != 0) {
            size_t used = strlen(names);
            snprintf(names + used, sizeof names - used, "%s%s", used > 0 ? ", " : "", accel);
            continue;
        }
        int last = n;
        if (r->next != NULL && (!int_of(r->next, "step", &last) || last <= first || last > n))
            last = n;
        side->accel = accel;
        side->begin = first;
        side->end = last;
        read_hit(side, cJSON_GetArrayItem(side->steps, first));
        return true;
    }
    rs_error_set(err, RS_ERR_INPUT, label, NULL, "no run #%s in this trace (its runs: %s)", run, names);
    return false;
}

/* ---- units and their keys ------------------------------------------------------------- */

typedef struct unit {
    int step, closest;   /* indices into the side's steps; closest -1 when none */
    uint64_t key;        /* what it tests, with its occurrence (hashed) */
    int match;           /* the other side's unit, -1 none */
} unit;

static uint64_t fnv1a(const char *s)
{
    uint64_t h = 1469598103934665603ull;
    for (; *s != '\0'; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

/* A small open-addressing table from key to a count or an index. */
typedef struct table {
    uint64_t *keys;
    int *values;
    size_t mask;
} table;

static bool table_init(table *t, size_t n)
{
    size_t cap = 16;
    while (cap < 2 * n + 2)
        cap *= 2;
    t->keys = calloc(cap, sizeof *t->keys);
    t->values = malloc(cap * sizeof *t->values);
    t->mask = cap - 1;
    return t->keys != NULL && t->values != NULL;
}

static void table_free(table *t)
{
    free(t->keys);
    free(t->values);
}

/* The slot of key (0 is reserved as empty, so key 0 is stored as 1). */
static int *table_slot(table *t, uint64_t key, bool *fresh)
{
    key = key != 0 ? key : 1;
    for (size_t k = (size_t)key & t->mask;; k = (k + 1) & t->mask) {
        if (t->keys[k] == key) {
            *fresh = false;
            return &t->values[k];
        }
        if (t->keys[k] == 0) {
            t->keys[k] = key;
            *fresh = true;
            return &t->values[k];
        }
    }
}

/* The value of key, or NULL when absent (never inserts). */
static const int *table_find(const table *t, uint64_t key)
{
    key = key != 0 ? key : 1;
    for (size_t k = (size_t)key & t->mask; t->keys[k] != 0; k = (k + 1) & t->mask)
        if (t->keys[k] == key)
            return &t->values[k];
    return NULL;
}

static bool has(const cJSON *step, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(step, key) != NULL;
}

/* A primitive's own intersection test: it names an object and says hit or miss (a
 * bounding volume's test does too, but is the accelerator's). */
static bool is_primitive_test(const char *kind, const cJSON *step)
{
    return has(step, "object") && has(step, "hit") && strncmp(kind, "bounds.", 7) != 0;
}

/* The id by which an accelerator step is known: its node, cell index or object. */
static int accel_id(const cJSON *step)
{
    int id;
    if (int_of(step, "node", &id) || int_of(step, "index", &id) || int_of(step, "object", &id))
        return id;
    return -1;
}

/* Splits a side into units and gives each its key: "ray R: test of prim P", "ray R:
 * bvh.node 5", "camera.ray", ... each with its occurrence number, hashed. */
static unit *make_units(const cJSON **items, const rs_diff_side *side, int *count)
{
    int n = side->end - side->begin;
    unit *u = malloc(((size_t)n + 1) * sizeof *u);
    table seen;
    if (u == NULL || !table_init(&seen, (size_t)n)) {
        free(u);
        table_free(&seen);
        return NULL;
    }
    int m = 0, ray = -1;
    for (int k = side->begin; k < side->end; k++) {
        const cJSON *step = items[k];
        const char *kind = string_of(step, "kind");
        kind = kind != NULL ? kind : "?";
        char base[160];
        int closest = -1, prim, object = -1;
        int_of(step, "object", &object);
        if (strcmp(kind, "scene.intersect") == 0) {
            ray++;
            const char *purpose = string_of(step, "purpose");
            snprintf(base, sizeof base, "ray %d: %s", ray, purpose != NULL ? purpose : "?");
        } else if (is_primitive_test(kind, step)) {
            const cJSON *next = k + 1 < side->end ? items[k + 1] : NULL;
            const char *next_kind = next != NULL ? string_of(next, "kind") : NULL;
            if (next_kind != NULL && strcmp(next_kind, "scene.closest") == 0 && int_of(next, "prim", &prim)) {
                closest = k + 1;
                snprintf(base, sizeof base, "ray %d: test of prim %d", ray, prim);
            } else {
                snprintf(base, sizeof base, "ray %d: test of object %d", ray, object);
            }
        } else if (strcmp(kind, "scene.closest") == 0 && int_of(step, "prim", &prim)) {
            snprintf(base, sizeof base, "ray %d: closest of prim %d", ray, prim);
        } else if (strcmp(kind, "camera.ray") == 0 || strcmp(kind, "shade") == 0 || strcmp(kind, "pixel") == 0 ||
                   strcmp(kind, "accel.run") == 0) {
            snprintf(base, sizeof base, "%s", kind);
        } else {
            snprintf(base, sizeof base, "ray %d: %s %d", ray, kind, accel_id(step));
        }
        bool fresh;
        int *occurrence = table_slot(&seen, fnv1a(base), &fresh);
        *occurrence = fresh ? 0 : *occurrence + 1;
        size_t used = strlen(base);
        snprintf(base + used, sizeof base - used, " #%d", *occurrence);
        u[m].step = k;
        u[m].closest = closest;
        u[m].key = fnv1a(base);
        u[m].match = -1;
        m++;
        if (closest >= 0)
            k++;
    }
    table_free(&seen);
    *count = m;
    return u;
}

/* ---- comparing steps ------------------------------------------------------------------ */

/* Equal JSON values, numbers bit for bit (cJSON_Compare allows a relative epsilon). */
static bool same_value(const cJSON *x, const cJSON *y)
{
    if ((x->type & 0xFF) != (y->type & 0xFF))
        return false;
    if (cJSON_IsNumber(x))
        return x->valuedouble == y->valuedouble;
    if (cJSON_IsString(x))
        return strcmp(x->valuestring, y->valuestring) == 0;
    if (cJSON_IsArray(x)) {
        const cJSON *a = x->child, *b = y->child;
        for (; a != NULL && b != NULL; a = a->next, b = b->next)
            if (!same_value(a, b))
                return false;
        return a == NULL && b == NULL;
    }
    if (cJSON_IsObject(x)) {
        int nx = 0, ny = cJSON_GetArraySize(y);
        for (const cJSON *a = x->child; a != NULL; a = a->next, nx++) {
            const cJSON *b = cJSON_GetObjectItemCaseSensitive(y, a->string);
            if (b == NULL || !same_value(a, b))
                return false;
        }
        return nx == ny;
    }
    return true; /* null, true, false: the type says it all */
}

/* The fields that differ between two steps (ids and parents aside): those in both with
 * different values, then those in only one. Calls each(name, in_a, in_b, ctx). */
typedef void field_fn(const char *name, const cJSON *in_a, const cJSON *in_b, void *ctx);

static bool ignored(const char *name)
{
    return strcmp(name, "id") == 0 || strcmp(name, "parent") == 0;
}

static int each_difference(const cJSON *a, const cJSON *b, field_fn *each, void *ctx)
{
    int count = 0;
    for (const cJSON *f = a->child; f != NULL; f = f->next) {
        if (ignored(f->string))
            continue;
        const cJSON *g = cJSON_GetObjectItemCaseSensitive(b, f->string);
        if (g == NULL || !same_value(f, g)) {
            count++;
            if (each != NULL)
                each(f->string, f, g, ctx);
        }
    }
    for (const cJSON *g = b->child; g != NULL; g = g->next) {
        if (ignored(g->string) || cJSON_GetObjectItemCaseSensitive(a, g->string) != NULL)
            continue;
        count++;
        if (each != NULL)
            each(g->string, NULL, g, ctx);
    }
    return count;
}

static bool same_unit(const rs_diff *d, const rs_diff_row *row)
{
    const cJSON *a = d->items[0][row->a], *b = d->items[1][row->b];
    if (each_difference(a, b, NULL, NULL) != 0)
        return false;
    if ((row->a_closest < 0) != (row->b_closest < 0))
        return false;
    return row->a_closest < 0 ||
           each_difference(d->items[0][row->a_closest], d->items[1][row->b_closest], NULL, NULL) == 0;
}

/* ---- alignment ------------------------------------------------------------------------- */

static const cJSON **index_steps(const rs_diff_side *side)
{
    int n = cJSON_GetArraySize(side->steps);
    const cJSON **items = malloc(((size_t)n + 1) * sizeof *items);
    if (items == NULL)
        return NULL;
    int k = 0;
    for (const cJSON *s = side->steps->child; s != NULL && k < n; s = s->next)
        items[k++] = s;
    return items;
}

static void push_row(rs_diff *d, const unit *ua, const unit *ub)
{
    rs_diff_row *row = &d->rows[d->nrows++];
    row->a = ua != NULL ? ua->step : -1;
    row->b = ub != NULL ? ub->step : -1;
    row->a_closest = ua != NULL ? ua->closest : -1;
    row->b_closest = ub != NULL ? ub->closest : -1;
    row->same = ua != NULL && ub != NULL && same_unit(d, row);
    if (ua != NULL && ub != NULL) {
        d->matched++;
        d->differing += !row->same;
    } else {
        d->only_a += ua != NULL;
        d->only_b += ub != NULL;
    }
}

bool rs_diff_compute(rs_diff *d, const rs_diff_side *a, const rs_diff_side *b, rs_error *err)
{
    memset(d, 0, sizeof *d);
    d->side[0] = *a;
    d->side[1] = *b;
    int na = 0, nb = 0;
    unit *ua = NULL, *ub = NULL;
    table where;
    memset(&where, 0, sizeof where);
    d->items[0] = index_steps(a);
    d->items[1] = index_steps(b);
    bool ok = d->items[0] != NULL && d->items[1] != NULL;
    ok = ok && (ua = make_units(d->items[0], a, &na)) != NULL && (ub = make_units(d->items[1], b, &nb)) != NULL;
    ok = ok && table_init(&where, (size_t)nb) && (d->rows = malloc(((size_t)na + nb + 1) * sizeof *d->rows));
    if (!ok) {
        free(ua);
        free(ub);
        table_free(&where);
        rs_diff_free(d);
        rs_error_set(err, RS_ERR_RUNTIME, NULL, NULL, "out of memory comparing the traces");
        return false;
    }
    /* Keys are unique per side (they carry their occurrence), so a key finds one unit. */
    for (int j = 0; j < nb; j++) {
        bool fresh;
        *table_slot(&where, ub[j].key, &fresh) = j;
    }
    for (int i = 0; i < na; i++) {
        const int *j = table_find(&where, ua[i].key);
        if (j != NULL && ub[*j].match < 0) {
            ua[i].match = *j;
            ub[*j].match = i;
        }
    }
    /* Rows in a's order; b's unmatched units go just before b's next matched one. */
    int scan = 0;
    for (int i = 0; i < na; i++) {
        int j = ua[i].match;
        for (; j >= 0 && scan < j; scan++)
            if (ub[scan].match < 0)
                push_row(d, NULL, &ub[scan]);
        if (j >= 0 && scan == j)
            scan++;
        push_row(d, &ua[i], j >= 0 ? &ub[j] : NULL);
    }
    for (; scan < nb; scan++)
        if (ub[scan].match < 0)
            push_row(d, NULL, &ub[scan]);
    d->same_hit = a->hit == b->hit &&
                  (!a->hit || (a->object == b->object && a->prim == b->prim && a->t == b->t));
    free(ua);
    free(ub);
    table_free(&where);
    return true;
}

void rs_diff_free(rs_diff *d)
{
    free(d->rows);
    free(d->items[0]);
    free(d->items[1]);
    d->rows = NULL;
    d->items[0] = d->items[1] = NULL;
}

/* ---- printing ---------------------------------------------------------------------------- */

/* Prints s and pads it to width characters (UTF-8 code points, not bytes). */
static void print_padded(FILE *out, const char *s, int width)
{
    const int chars = (int)rs_text_columns(s, strlen(s));
    fprintf(out, "%s%*s", s, chars < width ? width - chars : 0, "");
}

/* A JSON value as its exact text (numbers round-trip), cut to fit a column. */
static void value_text(const cJSON *v, char *buf, size_t size)
{
    if (v == NULL) {
        snprintf(buf, size, "-");
        return;
    }
    char *text = cJSON_PrintUnformatted(v);
    snprintf(buf, size, "%s", text != NULL ? text : "?");
    if (text != NULL && strlen(text) >= size && size > 4)
        memcpy(buf + size - 4, "...", 4);
    free(text);
}

/* "#12 sphere.geometric object 0 hit t=12.08" (t with 4 significant digits: the exact
 * values follow on the differences' lines). */
static void unit_summary(const rs_diff *d, int side, int step, int closest, char *buf, size_t size)
{
    if (step < 0) {
        snprintf(buf, size, "%s", "·");
        return;
    }
    const cJSON *s = d->items[side][step];
    const char *kind = string_of(s, "kind");
    int id = step, object, prim;
    int_of(s, "id", &id);
    int used = snprintf(buf, size, "#%d %s", id, kind != NULL ? kind : "?");
    const cJSON *hit = cJSON_GetObjectItemCaseSensitive(s, "hit");
    if (used < (int)size && closest >= 0 && int_of(d->items[side][closest], "prim", &prim))
        used += snprintf(buf + used, size - (size_t)used, " prim %d", prim);
    else if (used < (int)size && is_primitive_test(kind != NULL ? kind : "", s) && int_of(s, "object", &object))
        used += snprintf(buf + used, size - (size_t)used, " object %d", object);
    else if (used < (int)size && (id = accel_id(s)) >= 0 && !cJSON_IsString(cJSON_GetObjectItem(s, "purpose")))
        used += snprintf(buf + used, size - (size_t)used, " %d", id);
    if (used < (int)size && cJSON_IsBool(hit))
        used += snprintf(buf + used, size - (size_t)used, cJSON_IsTrue(hit) ? _(" hit") : _(" miss"));
    const cJSON *t = cJSON_GetObjectItemCaseSensitive(s, "t");
    if (used < (int)size && cJSON_IsNumber(t))
        snprintf(buf + used, size - (size_t)used, " t=%.4g", t->valuedouble);
}

typedef struct text_ctx {
    FILE *out;
    const char *prefix;
} text_ctx;

static void print_field(const char *name, const cJSON *in_a, const cJSON *in_b, void *ctx)
{
    const text_ctx *c = ctx;
    char va[48], vb[48], field[64];
    value_text(in_a, va, sizeof va);
    value_text(in_b, vb, sizeof vb);
    snprintf(field, sizeof field, "%s%s", c->prefix, name);
    fprintf(c->out, "        ");
    print_padded(c->out, field, 22);
    print_padded(c->out, va, 38);
    fprintf(c->out, "| %s\n", vb);
}

static void print_side_head(const rs_diff_side *s, char letter, FILE *out)
{
    const cJSON *methods = cJSON_GetObjectItemCaseSensitive(s->doc, "methods");
    const char *sphere = string_of(methods, "sphere"), *triangle = string_of(methods, "triangle");
    fprintf(out, "%c: %s (%s %s, %s %s, %s %s)\n", letter, s->label, _("accel"), s->accel != NULL ? s->accel : "?",
            _("sphere"), sphere != NULL ? sphere : "?", _("triangle"), triangle != NULL ? triangle : "?");
}

static void print_hit(const rs_diff_side *s, FILE *out)
{
    if (!s->hit)
        fprintf(out, "%s", _("no hit (the pixel takes the background colour)"));
    else
        fprintf(out, _("object %d, prim %d, t = %.17g"), s->object, s->prim, s->t);
}

/* The length of the run of one-sided rows (all only in A, or all only in B) from r. */
static int gap_run(const rs_diff *d, int r)
{
    bool only_a = d->rows[r].b < 0;
    int k = r;
    while (k < d->nrows && (d->rows[k].a < 0) != (d->rows[k].b < 0) && (d->rows[k].b < 0) == only_a)
        k++;
    return k - r;
}

/* "(rows 3 to 780) 778 steps only in A: triangle.edges 775, sphere.algebraic 3": a long run
 * of one side's steps in one line; the kinds in order of first appearance, at most four. */
static void print_gap_run(const rs_diff *d, int r, int n, FILE *out)
{
    bool only_a = d->rows[r].b < 0;
    const char *kinds[4] = {NULL};
    int counts[4] = {0}, others = 0;
    for (int k = r; k < r + n; k++) {
        const rs_diff_row *row = &d->rows[k];
        const char *kind = string_of(d->items[only_a ? 0 : 1][only_a ? row->a : row->b], "kind");
        kind = kind != NULL ? kind : "?";
        int slot = 0;
        while (slot < 4 && kinds[slot] != NULL && strcmp(kinds[slot], kind) != 0)
            slot++;
        if (slot == 4) {
            others++;
            continue;
        }
        kinds[slot] = kind;
        counts[slot]++;
    }
    fprintf(out, "%6d  ", r + 1);
    fprintf(out, only_a ? _("(rows %d to %d) %d steps only in A: ") : _("(rows %d to %d) %d steps only in B: "), r + 1,
            r + n, n);
    for (int slot = 0; slot < 4 && kinds[slot] != NULL; slot++)
        fprintf(out, "%s%s %d", slot > 0 ? ", " : "", kinds[slot], counts[slot]);
    if (others > 0)
        fprintf(out, _(", others %d"), others);
    fprintf(out, "\n");
}

void rs_diff_print_text(const rs_diff *d, bool all_rows, FILE *out)
{
    print_side_head(&d->side[0], 'A', out);
    print_side_head(&d->side[1], 'B', out);
    fprintf(out, "\n%6s  ", _("row"));
    print_padded(out, "A", 46);
    fprintf(out, "B\n");
    for (int r = 0; r < d->nrows; r++) {
        const rs_diff_row *row = &d->rows[r];
        int run = all_rows ? 0 : gap_run(d, r);
        if (run >= RS_DIFF_FOLD) {
            print_gap_run(d, r, run, out);
            r += run - 1;
            continue;
        }
        char sa[96], sb[96];
        unit_summary(d, 0, row->a, row->a_closest, sa, sizeof sa);
        unit_summary(d, 1, row->b, row->b_closest, sb, sizeof sb);
        const char *mark = row->a < 0 || row->b < 0 ? "  " : (row->same ? "= " : "~ ");
        fprintf(out, "%6d  ", r + 1);
        print_padded(out, sa, 44);
        fprintf(out, "%s%s\n", mark, sb);
        if (row->a >= 0 && row->b >= 0 && !row->same) {
            text_ctx c = {out, ""};
            each_difference(d->items[0][row->a], d->items[1][row->b], print_field, &c);
            if (row->a_closest >= 0 && row->b_closest >= 0) {
                c.prefix = "closest.";
                each_difference(d->items[0][row->a_closest], d->items[1][row->b_closest], print_field, &c);
            }
        }
    }
    fprintf(out, "\n");
    fprintf(out, _("%d rows: %d aligned (%d identical, %d differing), %d only in A, %d only in B\n"), d->nrows,
            d->matched, d->matched - d->differing, d->differing, d->only_a, d->only_b);
    fprintf(out, "A: ");
    print_hit(&d->side[0], out);
    fprintf(out, "\nB: ");
    print_hit(&d->side[1], out);
    fprintf(out, "\n%s\n", d->same_hit ? _("same hit: both end on the same object, primitive and t")
                                       : _("different hits"));
}

static void add_fields(const char *name, const cJSON *in_a, const cJSON *in_b, void *ctx)
{
    cJSON *arrays = ctx; /* [differs, only_a, only_b] */
    int which = in_a != NULL && in_b != NULL ? 0 : (in_b == NULL ? 1 : 2);
    cJSON_AddItemToArray(cJSON_GetArrayItem(arrays, which), cJSON_CreateString(name));
}

static cJSON *side_json(const rs_diff_side *s)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "trace", s->label);
    cJSON_AddStringToObject(o, "accel", s->accel != NULL ? s->accel : "");
    cJSON_AddNumberToObject(o, "steps", s->end - s->begin);
    if (s->hit) {
        cJSON *hit = cJSON_AddObjectToObject(o, "hit");
        cJSON_AddNumberToObject(hit, "object", s->object);
        cJSON_AddNumberToObject(hit, "prim", s->prim);
        cJSON_AddNumberToObject(hit, "t", s->t);
    } else {
        cJSON_AddNullToObject(o, "hit");
    }
    return o;
}

static cJSON *step_id_json(const rs_diff *d, int side, int step)
{
    int id = step;
    if (step < 0)
        return cJSON_CreateNull();
    int_of(d->items[side][step], "id", &id);
    return cJSON_CreateNumber(id);
}

bool rs_diff_print_json(const rs_diff *d, FILE *out, rs_error *err)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "format", "raystep-diff");
    cJSON_AddNumberToObject(root, "version", 1);
    cJSON_AddItemToObject(root, "a", side_json(&d->side[0]));
    cJSON_AddItemToObject(root, "b", side_json(&d->side[1]));
    cJSON_AddBoolToObject(root, "same_hit", d->same_hit);
    cJSON *counts = cJSON_AddObjectToObject(root, "counts");
    cJSON_AddNumberToObject(counts, "rows", d->nrows);
    cJSON_AddNumberToObject(counts, "aligned", d->matched);
    cJSON_AddNumberToObject(counts, "differing", d->differing);
    cJSON_AddNumberToObject(counts, "only_a", d->only_a);
    cJSON_AddNumberToObject(counts, "only_b", d->only_b);
    cJSON *rows = cJSON_AddArrayToObject(root, "rows");
    for (int r = 0; r < d->nrows; r++) {
        const rs_diff_row *row = &d->rows[r];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddItemToObject(o, "a", step_id_json(d, 0, row->a));
        cJSON_AddItemToObject(o, "b", step_id_json(d, 1, row->b));
        if (row->a_closest >= 0 || row->b_closest >= 0) {
            cJSON_AddItemToObject(o, "a_closest", step_id_json(d, 0, row->a_closest));
            cJSON_AddItemToObject(o, "b_closest", step_id_json(d, 1, row->b_closest));
        }
        if (row->a >= 0 && row->b >= 0) {
            cJSON_AddBoolToObject(o, "same", row->same);
            if (!row->same) {
                cJSON *arrays = cJSON_CreateArray();
                for (int k = 0; k < 3; k++)
                    cJSON_AddItemToArray(arrays, cJSON_CreateArray());
                each_difference(d->items[0][row->a], d->items[1][row->b], add_fields, arrays);
                cJSON_AddItemToObject(o, "differs", cJSON_DetachItemFromArray(arrays, 0));
                cJSON_AddItemToObject(o, "only_a", cJSON_DetachItemFromArray(arrays, 0));
                cJSON_AddItemToObject(o, "only_b", cJSON_DetachItemFromArray(arrays, 0));
                cJSON_Delete(arrays);
            }
        }
        cJSON_AddItemToArray(rows, o);
    }
    char *text = cJSON_Print(root);
    cJSON_Delete(root);
    if (text == NULL) {
        rs_error_set(err, RS_ERR_RUNTIME, NULL, NULL, "out of memory writing the comparison");
        return false;
    }
    fprintf(out, "%s\n", text);
    free(text);
    return true;
}

/* ---- files ------------------------------------------------------------------------------ */

/* FILE or FILE#RUN: the whole spec when such a file exists, else split at the last '#'. */
static void split_spec(const char *spec, char *file, size_t size, const char **run)
{
    struct stat st;
    snprintf(file, size, "%s", spec);
    *run = NULL;
    const char *hash = strrchr(spec, '#');
    if (hash != NULL && stat(spec, &st) != 0) {
        file[(size_t)(hash - spec) < size ? (size_t)(hash - spec) : size - 1] = '\0';
        *run = hash + 1;
    }
}

static cJSON *read_doc(const char *file, rs_error *err)
{
    long size = 0;
    char *text = rs_read_text_file(file, RS_DIFF_MAX_BYTES, &size, err);
    if (text == NULL)
        return NULL;
    const char *end = NULL;
    cJSON *doc = cJSON_ParseWithOpts(text, &end, 1);
    if (doc == NULL) {
        int line, col;
        rs_text_line_col(text, end != NULL ? (size_t)(end - text) : 0, &line, &col);
        rs_error_set_at(err, RS_ERR_INPUT, file, line, col, "JSON syntax error: not a trace");
    }
    free(text);
    return doc;
}

int rs_trace_diff_files(const char *spec_a, const char *spec_b, bool json, bool all_rows, FILE *out,
                        rs_error *err)
{
    char file[2][4096];
    const char *run[2];
    const char *spec[2] = {spec_a, spec_b};
    cJSON *doc[2] = {NULL, NULL};
    rs_diff_side side[2];
    /* As diff(1): 1 is the verdict "different", so every failure, I/O included, is 2. */
    int status = 2;
    for (int k = 0; k < 2; k++) {
        split_spec(spec[k], file[k], sizeof file[k], &run[k]);
        doc[k] = read_doc(file[k], err);
        if (doc[k] == NULL || !rs_diff_side_from_doc(&side[k], doc[k], run[k], spec[k], err))
            goto done;
    }
    rs_diff d;
    if (!rs_diff_compute(&d, &side[0], &side[1], err))
        goto done;
    if (json) {
        if (!rs_diff_print_json(&d, out, err)) {
            rs_diff_free(&d);
            goto done;
        }
    } else {
        rs_diff_print_text(&d, all_rows, out);
    }
    status = d.same_hit ? 0 : 1;
    rs_diff_free(&d);
done:
    cJSON_Delete(doc[0]);
    cJSON_Delete(doc[1]);
    return status;
}
