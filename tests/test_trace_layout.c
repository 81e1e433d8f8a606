/* test_trace_layout.c: the recorder's text (src/trace.c) is cJSON_Print's, byte for
 * byte, for documents built at random through the recorder's whole interface, the
 * same document built alongside as a cJSON tree (the format's first writer); and a
 * step may change until the next step outside it begins, as the tracers rely on.
 * Lesson: all of them (every trace is written this way). */
#include "test_util.h"

#include <cJSON.h>
#include "../src/trace.h"

static uint64_t xorshift(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

static int pick(uint64_t *s, int n) { return (int)(xorshift(s) % (uint64_t)n); }

/* Keys and strings with everything a JSON writer must escape, and UTF-8. */
static const char *const words[] = {"t", "P0", "min_t", "", "quote\"d", "back\\slash", "tab\tnew\nline\r",
                                    "\b\f\x01\x1f", "\x7f", "ün \xe2\x80\xa8 ç", "</script>"};
#define N_WORDS ((int)(sizeof words / sizeof words[0]))
/* The keys under which objects are nested and arrays pushed to, apart from the
 * others as in the tracers (a key holds one kind of value; "notes" only notes). */
static const char *const object_keys[] = {"plane", "hit", "q\"o"};
static const char *const array_keys[] = {"edges", "lights", "t\tab"};

/* A recorder value and the same value in the cJSON mirror. */
typedef struct {
    rs_step *s;
    cJSON *j;
} pair;

static void add_raw(cJSON *j, const char *key, const char *raw) { cJSON_AddRawToObject(j, key, raw); }

static cJSON *numbers(const double *v, int n)
{
    cJSON *arr = cJSON_CreateArray();
    for (int k = 0; k < n; k++) {
        char buf[32];
        rs_format_double(v[k], buf);
        cJSON_AddItemToArray(arr, cJSON_CreateRaw(buf));
    }
    return arr;
}

static cJSON *under(cJSON *j, const char *key, bool array)
{
    cJSON *c = cJSON_GetObjectItemCaseSensitive(j, key);
    if (c == NULL) c = array ? cJSON_AddArrayToObject(j, key) : cJSON_AddObjectToObject(j, key);
    return c;
}

/* One random write to the object p, in both; may return a nested object to write to. */
static pair write_one(uint64_t *s, pair p)
{
    const char *key = words[pick(s, N_WORDS)];
    const double v = ldexp((double)(int64_t)xorshift(s), -pick(s, 80));
    char buf[32];
    pair nested = {NULL, NULL};
    switch (pick(s, 12)) {
    case 0:
        rs_step_num(p.s, key, v);
        rs_format_double(v, buf);
        add_raw(p.j, key, buf);
        break;
    case 1: {
        const long n = (long)(xorshift(s) % 2000001) - 1000000;
        rs_step_int(p.s, key, n);
        snprintf(buf, sizeof buf, "%ld", n);
        add_raw(p.j, key, buf);
        break;
    }
    case 2: {
        const bool b = pick(s, 2);
        rs_step_bool(p.s, key, b);
        cJSON_AddBoolToObject(p.j, key, b);
        break;
    }
    case 3: {
        const char *w = pick(s, 5) == 0 ? NULL : words[pick(s, N_WORDS)];
        rs_step_str(p.s, key, w);
        if (w == NULL) cJSON_AddNullToObject(p.j, key);
        else cJSON_AddStringToObject(p.j, key, w);
        break;
    }
    case 4:
        rs_step_null(p.s, key);
        cJSON_AddNullToObject(p.j, key);
        break;
    case 5: {
        const rs_vec3 w = {v, -v / 3, 0.1};
        rs_step_vec(p.s, key, w);
        const double xyz[3] = {w.x, w.y, w.z};
        cJSON_AddItemToObject(p.j, key, numbers(xyz, 3));
        break;
    }
    case 6: {
        const double many[4] = {v, 1.5, -0.0, 1e300};
        const int n = pick(s, 5);
        rs_step_nums(p.s, key, many, n);
        cJSON_AddItemToObject(p.j, key, numbers(many, n));
        break;
    }
    case 7: {
        const long many[3] = {7, -3, 123456789};
        const int n = pick(s, 4);
        rs_step_ints(p.s, key, many, n);
        cJSON *arr = cJSON_CreateArray();
        for (int k = 0; k < n; k++) {
            snprintf(buf, sizeof buf, "%ld", many[k]);
            cJSON_AddItemToArray(arr, cJSON_CreateRaw(buf));
        }
        cJSON_AddItemToObject(p.j, key, arr);
        break;
    }
    case 8: {
        /* Created once, then found again by key. */
        const char *okey = object_keys[pick(s, 3)];
        nested.s = rs_step_obj(p.s, okey);
        nested.j = under(p.j, okey, false);
        break;
    }
    case 9: {
        const char *akey = array_keys[pick(s, 2)];
        nested.s = rs_step_push(p.s, akey);
        nested.j = cJSON_CreateObject();
        cJSON_AddItemToArray(under(p.j, akey, true), nested.j);
        break;
    }
    case 10: {
        const rs_vec3 w = {v, 2, -v};
        rs_step_push_vec(p.s, array_keys[2], w);
        const double xyz[3] = {w.x, w.y, w.z};
        cJSON_AddItemToArray(under(p.j, array_keys[2], true), numbers(xyz, 3));
        break;
    }
    case 11: {
        const char *id = words[pick(s, N_WORDS)];
        const int x = pick(s, 100);
        rs_step_note(p.s, id, "%s = %d", key, x);
        char body[64];
        snprintf(body, sizeof body, "%s = %d", key, x);
        cJSON *note = cJSON_CreateObject();
        cJSON_AddItemToArray(under(p.j, "notes", true), note);
        cJSON_AddStringToObject(note, "id", id);
        cJSON_AddStringToObject(note, "text", body);
        assert_true(rs_step_has_note(p.s, id));
        break;
    }
    }
    return nested;
}

/* One random document: steps opened, recorded and closed at random, each written to
 * while it may still change (open, or the latest step), the header and footer
 * written to at any time; the texts must agree. */
static void one_document(uint64_t seed, long max_steps)
{
    uint64_t s = seed;
    rs_trace *tr = rs_trace_create(max_steps);
    cJSON *header = cJSON_CreateObject(), *steps = cJSON_CreateArray(), *footer = cJSON_CreateObject();
    pair open[16];
    int depth = 0;
    pair latest = {NULL, NULL};   /* the last step recorded, or the last one closed */
    long n = 0;
    bool truncated = false;
    for (int op = 0; op < 400; op++) {
        const int what = pick(&s, 10);
        pair target = {NULL, NULL};
        if (what <= 1 || (what == 2 && depth == 15)) {
            /* A new step: the latest one, and any closed ones, can no longer change. */
            const bool opening = what == 1 && depth < 15;
            const char *kind = pick(&s, 2) ? "plane" : words[pick(&s, N_WORDS)];
            rs_step *st = opening ? rs_trace_open(tr, kind) : rs_trace_step(tr, kind);
            cJSON *j = NULL;
            if (n < max_steps) {
                j = cJSON_CreateObject();
                cJSON_AddNumberToObject(j, "id", (double)n);
                long parent = -1;
                for (int k = depth - 1; k >= 0 && parent < 0; k--)
                    if (open[k].s != NULL) parent = rs_step_id(open[k].s);
                if (parent < 0) cJSON_AddNullToObject(j, "parent");
                else cJSON_AddNumberToObject(j, "parent", (double)parent);
                cJSON_AddStringToObject(j, "kind", kind);
                cJSON_AddItemToArray(steps, j);
                assert_int_equal(rs_step_id(st), n);
                n++;
            } else {
                assert_null(st);
                truncated = true;
            }
            latest = (pair){st, j};
            if (opening) open[depth++] = latest;
            continue;
        }
        if (what == 2 && depth > 0) {
            rs_trace_close(tr);
            latest = open[--depth];
            continue;
        }
        if (what == 3) target = (pair){rs_trace_header(tr), header};
        else if (what == 4) target = (pair){rs_trace_footer(tr), footer};
        else if (what <= 6 && depth > 0) target = open[pick(&s, depth)];
        else target = latest;
        if (target.s == NULL) continue;
        /* A few writes, some into nested objects. */
        for (int k = pick(&s, 4); k >= 0 && target.s != NULL; k--) {
            pair nested = write_one(&s, target);
            if (nested.s != NULL && pick(&s, 2)) target = nested;
        }
    }
    while (depth-- > 0) rs_trace_close(tr);
    /* The document as the first writer assembled it. */
    cJSON *doc = cJSON_CreateObject();
    cJSON *item;
    cJSON_ArrayForEach(item, header) cJSON_AddItemReferenceToObject(doc, item->string, item);
    cJSON_AddBoolToObject(doc, "truncated", truncated);
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", max_steps);
    cJSON_AddRawToObject(doc, "max_steps", buf);
    cJSON_AddItemReferenceToObject(doc, "steps", steps);
    cJSON_ArrayForEach(item, footer) cJSON_AddItemReferenceToObject(doc, item->string, item);
    char *want = cJSON_Print(doc);
    char *printed = rs_trace_print(tr);
    char *again = rs_trace_print(tr);
    char *finished = rs_trace_finish(tr);
    assert_non_null(want);
    assert_non_null(printed);
    if (strcmp(printed, want) != 0) {
        size_t k = 0;
        while (printed[k] == want[k]) k++;
        fail_msg("seed %llu: the recorder's text differs from cJSON's at byte %zu: ...%.60s... against ...%.60s...",
                 (unsigned long long)seed, k, printed + (k > 20 ? k - 20 : 0), want + (k > 20 ? k - 20 : 0));
    }
    assert_string_equal(again, want);
    assert_string_equal(finished, want);
    free(want);
    free(printed);
    free(again);
    free(finished);
    cJSON_Delete(doc);
    cJSON_Delete(header);
    cJSON_Delete(steps);
    cJSON_Delete(footer);
}

static void random_documents_print_as_cjson_does(void **state)
{
    (void)state;
    for (uint64_t seed = 1; seed <= 300; seed++) one_document(seed * 0x9E3779B97F4A7C15ULL, 1000);
}

static void truncated_documents_print_as_cjson_does(void **state)
{
    (void)state;
    for (uint64_t seed = 1; seed <= 100; seed++) one_document(seed * 0xD1B54A32D192ED03ULL, 1 + (long)(seed % 20));
}

/* The shapes the tracers make: a step opened, its children recorded, then its result
 * written after rs_trace_close (scene.intersect's closest hit); an empty object and
 * an empty array; an empty trace. */
static void a_step_written_after_its_children_comes_before_them(void **state)
{
    (void)state;
    rs_trace *tr = rs_trace_create(10);
    rs_step *loop = rs_trace_open(tr, "scene.intersect");
    rs_step_str(loop, "purpose", "primary");
    rs_step *test = rs_trace_step(tr, "plane");
    rs_step_num(test, "t", 2.5);
    rs_step_obj(test, "empty");
    rs_step_nums(test, "none", NULL, 0);
    rs_trace_close(tr);
    rs_step_int(loop, "prim", 0);
    rs_step_num(rs_step_obj(rs_trace_footer(tr), "hit"), "t", 2.5);
    char *text = rs_trace_finish(tr);
    assert_string_equal(text, "{\n\t\"truncated\":\tfalse,\n\t\"max_steps\":\t10,\n\t\"steps\":\t[{\n"
                              "\t\t\t\"id\":\t0,\n\t\t\t\"parent\":\tnull,\n\t\t\t\"kind\":\t\"scene.intersect\",\n"
                              "\t\t\t\"purpose\":\t\"primary\",\n\t\t\t\"prim\":\t0\n\t\t}, {\n"
                              "\t\t\t\"id\":\t1,\n\t\t\t\"parent\":\t0,\n\t\t\t\"kind\":\t\"plane\",\n"
                              "\t\t\t\"t\":\t2.5,\n\t\t\t\"empty\":\t{\n\t\t\t},\n\t\t\t\"none\":\t[]\n\t\t}],\n"
                              "\t\"hit\":\t{\n\t\t\"t\":\t2.5\n\t}\n}");
    free(text);
    tr = rs_trace_create(10);
    text = rs_trace_finish(tr);
    assert_string_equal(text, "{\n\t\"truncated\":\tfalse,\n\t\"max_steps\":\t10,\n\t\"steps\":\t[]\n}");
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_documents_print_as_cjson_does),
        cmocka_unit_test(truncated_documents_print_as_cjson_does),
        cmocka_unit_test(a_step_written_after_its_children_comes_before_them),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
