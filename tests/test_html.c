/* test_html.c: the standalone page's trace (src/html.c). A trace is carried as JSON
 * text in <script type="application/json"> elements: a small one whole in
 * rs-embedded-trace, a big one in parts (that element with the first steps, then
 * rs-trace-1 ... before </body>). Read back with cJSON, the parts put together are
 * the trace, whatever its strings hold; no element holds "<", ">" or "&".
 * Lesson: all (`raystep trace ... --html`). */
#include "test_util.h"

#include <cJSON.h>
#include <unistd.h>
#include "../src/html.h"

/* Strings a scene may hold that could end an element early or confuse a scanner of
 * JSON text: brackets and commas, quotes and backslashes, spaces (kept inside strings),
 * HTML's script-data states, U+2028 and U+2029. */
static const char *const AWKWARD[] = {"],[", "},{\"id\": 3}", "a \"quoted\" \\ back\\slash\\", "two  spaces\tand a tab",
                                      "</script>", "<!--<script>", "]]>", "line\xe2\x80\xa8sep\xe2\x80\xa9para", "&amp;"};
#define N_AWKWARD (sizeof AWKWARD / sizeof AWKWARD[0])

/* A trace-shaped document: fields before and after "steps", each step `pad` bytes of
 * text or so, printed as the recorder prints (cJSON, tabs and newlines). */
static char *make_trace(int n_steps, int pad)
{
    cJSON *doc = cJSON_CreateObject();
    cJSON_AddStringToObject(doc, "format", "raystep-trace");
    cJSON_AddNumberToObject(doc, "version", 1);
    cJSON *objects = cJSON_AddArrayToObject(doc, "objects");
    for (size_t k = 0; k < N_AWKWARD; k++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "id", (double)k);
        cJSON_AddStringToObject(o, "name", AWKWARD[k]);
        cJSON_AddItemToArray(objects, o);
    }
    cJSON *steps = cJSON_AddArrayToObject(doc, "steps");
    char *fill = malloc((size_t)pad + 1);
    assert_non_null(fill);
    for (int i = 0; i < n_steps; i++) {
        cJSON *s = cJSON_CreateObject();
        cJSON_AddNumberToObject(s, "id", i);
        if (i == 0) cJSON_AddNullToObject(s, "parent");
        else cJSON_AddNumberToObject(s, "parent", 0);
        cJSON_AddStringToObject(s, "kind", "sphere.algebraic");
        cJSON_AddStringToObject(s, "note", AWKWARD[(size_t)i % N_AWKWARD]);
        double v[3] = {i * 0.5, -1e-6, 3.0};
        cJSON_AddItemToObject(s, "P", cJSON_CreateDoubleArray(v, 3));
        for (int c = 0; c < pad; c++) fill[c] = (char)('a' + (i + c) % 26);
        fill[pad] = '\0';
        cJSON_AddStringToObject(s, "fill", fill);
        cJSON_AddItemToArray(steps, s);
    }
    free(fill);
    cJSON_AddNumberToObject(doc, "after_steps", 7);
    char *text = cJSON_Print(doc);
    cJSON_Delete(doc);
    assert_non_null(text);
    return text;
}

/* The page of one trace, or (pair not NULL) of a compared pair. */
static char *write_page_of(const char *trace, const rs_html_pair *pair)
{
    char path[] = "/tmp/raystep-test-html-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    rs_error err = {0};
    if (pair != NULL ? !rs_html_write_pair(path, trace, pair, &err) : !rs_html_write(path, trace, &err))
        fail_msg("rs_html_write: %s", err.msg);
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    long size = ftell(fp);
    rewind(fp);
    char *page = malloc((size_t)size + 1);
    assert_non_null(page);
    assert_int_equal(fread(page, 1, (size_t)size, fp), (size_t)size);
    page[size] = '\0';
    fclose(fp);
    unlink(path);
    return page;
}

static char *write_page(const char *trace) { return write_page_of(trace, NULL); }

/* The text of the element whose start tag is `open`, as a malloc'd string, or NULL;
 * *where is set to the start tag. */
static char *element(const char *page, const char *open, const char **where)
{
    const char *p = strstr(page, open);
    if (p == NULL) return NULL;
    if (where != NULL) *where = p;
    p += strlen(open);
    const char *end = strstr(p, "</script>");
    assert_non_null(end);
    char *text = malloc((size_t)(end - p) + 1);
    assert_non_null(text);
    memcpy(text, p, (size_t)(end - p));
    text[end - p] = '\0';
    /* The HTML parser would end the element at "</script": none may be inside. */
    for (const char *c = text; *c != '\0'; c++)
        if (*c == '<' || *c == '>' || *c == '&') fail_msg("%s holds '%c' at byte %ld", open, *c, (long)(c - text));
    assert_null(strstr(text, "\xe2\x80\xa8"));
    assert_null(strstr(text, "\xe2\x80\xa9"));
    return text;
}

static const char HEAD[] = "<script type=\"application/json\" id=\"rs-embedded-trace\">";
/* Where the page says how many parts follow (app.js's own text names it too). */
static const char PARTS[] = "textContent;\nwindow.RS_EMBEDDED_PARTS = {";

static void test_small_trace_is_one_element(void **state)
{
    (void)state;
    char *trace = make_trace(40, 20);
    char *page = write_page(trace);
    char *text = element(page, HEAD, NULL);
    assert_non_null(text);
    cJSON *got = cJSON_Parse(text), *want = cJSON_Parse(trace);
    assert_non_null(got);
    assert_true(cJSON_Compare(got, want, true));
    assert_null(strstr(page, PARTS));
    assert_null(strstr(page, "id=\"rs-trace-1\""));
    /* Written without the blanks between tokens, but every string as it was. */
    assert_null(strstr(text, "\n\t"));
    assert_non_null(strstr(text, "two  spaces\\tand a tab"));
    cJSON_Delete(got);
    cJSON_Delete(want);
    free(text);
    free(page);
    free(trace);
}

static void test_big_trace_comes_in_parts(void **state)
{
    (void)state;
    const int n = 9000;
    char *trace = make_trace(n, 400);   /* about 4 MB */
    char *page = write_page(trace);
    const char *head_at = NULL;
    char *text = element(page, HEAD, &head_at);
    assert_non_null(text);
    cJSON *got = cJSON_Parse(text);
    assert_non_null(got);
    free(text);
    cJSON *steps = cJSON_GetObjectItemCaseSensitive(got, "steps");
    const int first = cJSON_GetArraySize(steps);
    assert_true(first > 0 && first < n);
    /* The first part: the steps of its first RS_HTML_FIRST_BYTES of the trace's text. */
    char *one = cJSON_PrintUnformatted(cJSON_GetArrayItem(steps, 1));
    assert_true(strlen(one) * (size_t)(first - 1) < RS_HTML_FIRST_BYTES);
    free(one);

    long parts = -1, total = -1;
    const char *spec = strstr(page, PARTS);
    assert_non_null(spec);
    assert_int_equal(sscanf(spec + strlen("textContent;\n"), "window.RS_EMBEDDED_PARTS = {parts: %ld, steps: %ld};", &parts, &total), 2);
    assert_int_equal(total, n);
    assert_true(parts >= 3);
    /* The parts come after the viewer's scripts (app.js boots before them), in order,
     * each a JSON array of whole steps, and end the body. */
    const char *app = strstr(page, "RS.app = {");
    assert_non_null(app);
    const char *last_end = NULL;
    for (long k = 1; k <= parts + 1; k++) {
        char open[96];
        snprintf(open, sizeof open, "<script type=\"application/json\" id=\"rs-trace-%ld\">", k);
        const char *at = NULL;
        char *part = element(page, open, &at);
        if (k == parts + 1) {
            assert_null(part);
            break;
        }
        assert_non_null(part);
        assert_true(at > app && at > head_at);
        if (last_end != NULL) assert_ptr_equal(at, last_end);   /* one after the other */
        last_end = strstr(at, "</script>\n") + strlen("</script>\n");
        /* About RS_HTML_PART_BYTES of the trace's text each (its blanks left out). */
        if (k < parts) assert_true(strlen(part) > RS_HTML_PART_BYTES / 2);
        assert_true(strlen(part) < RS_HTML_PART_BYTES + 4096);
        cJSON *list = cJSON_Parse(part);
        assert_non_null(list);
        assert_true(cJSON_IsArray(list) && cJSON_GetArraySize(list) > 0);
        while (cJSON_GetArraySize(list) > 0) cJSON_AddItemToArray(steps, cJSON_DetachItemFromArray(list, 0));
        cJSON_Delete(list);
        free(part);
    }
    assert_true(strncmp(last_end, "</body>", 7) == 0);
    cJSON *want = cJSON_Parse(trace);
    assert_int_equal(cJSON_GetArraySize(steps), n);
    assert_true(cJSON_Compare(got, want, true));
    /* The fields after "steps" are in the head. */
    assert_int_equal(cJSON_GetObjectItemCaseSensitive(got, "after_steps")->valueint, 7);
    cJSON_Delete(got);
    cJSON_Delete(want);
    free(page);
    free(trace);
}

/* A document without a steps array (not a trace) is carried whole, for the viewer to
 * say what is wrong with it. */
static void test_no_steps_is_carried_whole(void **state)
{
    (void)state;
    const char *docs[] = {"{\"format\": \"raystep-trace\", \"stepz\": [1, 2]}", "[1, 2, {\"steps\": []}]",
                          "{\"steps\": 3, \"name\": \"</script>\"}", "{\"a\": {\"steps\": [1]}}"};
    for (size_t d = 0; d < sizeof docs / sizeof docs[0]; d++) {
        char *page = write_page(docs[d]);
        char *text = element(page, HEAD, NULL);
        assert_non_null(text);
        cJSON *got = cJSON_Parse(text), *want = cJSON_Parse(docs[d]);
        assert_non_null(got);
        assert_true(cJSON_Compare(got, want, true));
        assert_null(strstr(page, PARTS));
        cJSON_Delete(got);
        cJSON_Delete(want);
        free(text);
        free(page);
    }
}

/* A compared page (trace --compare): A as ever (here big, so in parts), then B whole in
 * rs-compare-trace after A's last part, and (in the head) the sides' names as JSON
 * strings that no name can break out of. */
static void test_pair_carries_both_traces(void **state)
{
    (void)state;
    const int n = 9000;
    char *a = make_trace(n, 400), *b = make_trace(30, 10);
    const rs_html_pair pair = {b, "--accel list </script><!--", "B \"quoted\" \\", "--sphere geometric & <b>"};
    char *page = write_page_of(a, &pair);
    assert_non_null(strstr(page, PARTS));   /* A still comes in parts */
    const char *b_at = NULL, *last = NULL;
    char *text = element(page, "<script type=\"application/json\" id=\"rs-compare-trace\">", &b_at);
    assert_non_null(text);
    cJSON *got = cJSON_Parse(text), *want = cJSON_Parse(b);
    assert_non_null(got);
    assert_true(cJSON_Compare(got, want, true));
    cJSON_Delete(got);
    cJSON_Delete(want);
    free(text);
    /* After every part of A. */
    for (const char *p = page; (p = strstr(p, "id=\"rs-trace-")) != NULL; p++) last = p;
    assert_non_null(last);
    assert_true(b_at > last);
    /* The announcement: its strings read back as the names given, with no "<", ">" or
     * "&" in the element. */
    /* Announced before the viewer's scripts run (a page in parts boots at once). */
    const char *spec = strstr(page, "<script>window.RS_EMBEDDED_COMPARE = {");
    assert_non_null(spec);
    const char *head_at = strstr(page, HEAD), *app = strstr(page, "RS.app = {");
    assert_true(spec > head_at && spec < app);
    const char *end = strstr(spec, "</script>");
    const char *body = spec + strlen("<script>");
    for (const char *c = body; c < end; c++) assert_true(*c != '<' && *c != '>' && *c != '&');
    /* The object's keys are bare words; quoted, it is JSON. */
    char json[512];
    const char *open = strchr(body, '{');
    size_t len = (size_t)(strstr(open, "};") + 1 - open);
    assert_true(len < 400);
    char raw[400];
    memcpy(raw, open, len);
    raw[len] = '\0';
    size_t w = 0;
    const char *keys[] = {"element", "a", "b", "options"};
    for (const char *c = raw; *c != '\0' && w < sizeof json - 16; c++) {
        bool put = false;
        for (size_t k = 0; k < 4 && !put; k++) {
            size_t kl = strlen(keys[k]);
            if (c > raw && (c[-1] == '{' || c[-1] == ' ') && strncmp(c, keys[k], kl) == 0 && c[kl] == ':') {
                w += (size_t)snprintf(json + w, sizeof json - w, "\"%s\"", keys[k]);
                c += kl - 1;
                put = true;
            }
        }
        if (!put) json[w++] = *c == '\'' ? '"' : *c;
    }
    json[w] = '\0';
    cJSON *meta = cJSON_Parse(json);
    if (meta == NULL) fail_msg("not JSON: %s", json);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(meta, "element")->valuestring, "rs-compare-trace");
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(meta, "a")->valuestring, pair.a_name);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(meta, "b")->valuestring, pair.b_name);
    assert_string_equal(cJSON_GetObjectItemCaseSensitive(meta, "options")->valuestring, pair.options);
    cJSON_Delete(meta);
    /* And the body ends after B. */
    assert_true(strncmp(strstr(b_at, "</script>\n") + strlen("</script>\n"), "</body>", 7) == 0);
    free(page);
    free(a);
    free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_small_trace_is_one_element),
        cmocka_unit_test(test_big_trace_comes_in_parts),
        cmocka_unit_test(test_no_steps_is_carried_whole),
        cmocka_unit_test(test_pair_carries_both_traces),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
