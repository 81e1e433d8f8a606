/* html.c: builds the standalone viewer page from the embedded viewer files.
 * Lesson: all; `raystep trace ... --html OUT.html`. */
#include "html.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "assets.h"
#include "fileio.h"

const rs_asset *rs_asset_find(const char *name)
{
    for (const rs_asset *a = rs_assets; a->name != NULL; a++)
        if (strcmp(a->name, name) == 0) return a;
    return NULL;
}

/* If `line` is exactly `<prefix>NAME<suffix>` (surrounding blanks allowed), copies
 * NAME into name and returns true. */
static bool match_reference(const char *line, size_t len, const char *prefix, const char *suffix,
                            char *name, size_t size)
{
    while (len > 0 && (*line == ' ' || *line == '\t')) { line++; len--; }
    while (len > 0 && (line[len - 1] == ' ' || line[len - 1] == '\t' || line[len - 1] == '\r')) len--;
    const size_t lp = strlen(prefix), ls = strlen(suffix);
    if (len <= lp + ls || strncmp(line, prefix, lp) != 0 || strncmp(line + len - ls, suffix, ls) != 0) return false;
    const size_t n = len - lp - ls;
    if (n + 1 > size) return false;
    memcpy(name, line + lp, n);
    name[n] = '\0';
    return true;
}

/* Whether `line` is exactly `what`, surrounding blanks allowed. */
static bool is_line(const char *line, size_t len, const char *what)
{
    while (len > 0 && (*line == ' ' || *line == '\t')) { line++; len--; }
    while (len > 0 && (line[len - 1] == ' ' || line[len - 1] == '\t' || line[len - 1] == '\r')) len--;
    return len == strlen(what) && strncmp(line, what, len) == 0;
}

/* Writes an embedded file inside an element; refuses one that would close it early. */
static bool put_inline(FILE *out, const char *open, const char *close, const rs_asset *a, rs_error *err)
{
    if (strstr((const char *)a->data, close) != NULL) {
        rs_error_set(err, 1, NULL, NULL, "viewer file %s contains %s and cannot be inlined", a->name, close);
        return false;
    }
    fprintf(out, "%s\n", open);
    fwrite(a->data, 1, (size_t)a->size, out);
    fprintf(out, "%s\n", close);
    return true;
}

/* Where a JSON value that starts at p ends: after a string's closing quote, after a
 * container's closing bracket (strings inside skipped, so a "]" in a name is text), or
 * at the first byte that cannot continue a number or literal. The text is the
 * recorder's own, valid JSON; a NUL stops every scan. */
static const char *value_end(const char *p)
{
    int depth = 0;
    bool in_string = false;
    for (; *p != '\0'; p++) {
        if (in_string) {
            p += strcspn(p, "\"\\");   /* the bulk of a trace's text is its strings' and numbers' */
            if (*p == '\0') break;
            if (*p == '\\' && p[1] != '\0') p++;
            else if (*p == '"') {
                in_string = false;
                if (depth == 0) return p + 1;
            }
        } else if (*p == '"') in_string = true;
        else if (*p == '[' || *p == '{') depth++;
        else if (*p == ']' || *p == '}') {
            if (depth == 0) return p;   /* a scalar ends where its container does */
            if (--depth == 0) return p + 1;
        } else if (depth == 0 && (*p == ',' || *p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) return p;
    }
    return p;
}

static const char *skip_blank(const char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') p++;
    return p;
}

/* The trace's "steps" array: *open at its "[", *close at its "]", or false when the
 * top-level object has none (the page then carries the text whole). */
static bool find_steps(const char *json, const char **open, const char **close)
{
    const char *p = skip_blank(json);
    if (*p != '{') return false;
    p = skip_blank(p + 1);
    while (*p == '"') {
        const char *key = p, *key_end = value_end(p);
        p = skip_blank(key_end);
        if (*p != ':') return false;
        p = skip_blank(p + 1);
        const char *end = value_end(p);
        if (*p == '[' && key_end - key == 7 && strncmp(key, "\"steps\"", 7) == 0) {
            *open = p;
            *close = end - 1;
            return *close > *open && **close == ']';
        }
        p = skip_blank(end);
        if (*p != ',') return false;
        p = skip_blank(p + 1);
    }
    return false;
}

/* The next step after the one that ends at `end` (inside the steps array), or the
 * array's "]". */
static const char *after_step(const char *end)
{
    const char *p = skip_blank(end);
    return *p == ',' ? skip_blank(p + 1) : p;
}

static const char *next_step(const char *p)
{
    return after_step(value_end(p));
}

/* JSON text [p, end) as it goes inside a <script type="application/json"> element,
 * which the page reads with JSON.parse (app.js): engines parse JSON text several times
 * faster than the same object written as a script. The blanks between tokens are
 * left out (a fifth of a cJSON trace). Inside any <script> the HTML parser still
 * looks for "</script" and, after "<!--", for "<script" (the "double escaped" state,
 * where "</script>" no longer ends the element): so no "<" may reach it. "<", ">" and
 * "&" become \u003c, \u003e and \u0026, and U+2028, U+2029 \u2028, \u2029: outside its
 * strings JSON has none of these, and inside a string each escape reads back as the
 * same character. p must be outside a string. */
static void put_json(FILE *out, const char *from, const char *end)
{
    bool in_string = false;
    const unsigned char *e = (const unsigned char *)end;
    const unsigned char *run = (const unsigned char *)from;   /* bytes written as they are, one fwrite */
    for (const unsigned char *p = run; p < e; p++) {
        const char *esc = NULL;
        size_t skip = 1;
        if (*p == '<') esc = "\\u003c";
        else if (*p == '>') esc = "\\u003e";
        else if (*p == '&') esc = "\\u0026";
        else if (p + 2 < e && p[0] == 0xE2 && p[1] == 0x80 && (p[2] == 0xA8 || p[2] == 0xA9)) {
            esc = p[2] == 0xA8 ? "\\u2028" : "\\u2029";
            skip = 3;
        } else if (in_string) {
            if (*p == '\\' && p + 1 < e) p++;
            else if (*p == '"') in_string = false;
            continue;
        } else if (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') {
            esc = "";
        } else {
            if (*p == '"') in_string = true;
            continue;
        }
        fwrite(run, 1, (size_t)(p - run), out);
        fputs(esc, out);
        p += skip - 1;
        run = p + 1;
    }
    if (run < e) fwrite(run, 1, (size_t)(e - run), out);
}

/* The trace in parts, so that a page of 100,000 steps shows its first step at once
 * (issue 13): the element rs-embedded-trace holds the whole document but with only
 * the steps of its first RS_HTML_FIRST_BYTES, and (a big trace only) the rest of the
 * steps follow before </body>, RS_HTML_PART_BYTES of the trace at a time, each part
 * a JSON array in its own element rs-trace-1, rs-trace-2, ... which the viewer reads
 * while the browser is still reading the page. A trace that fits in the first part
 * (every lesson's) is one element, as it always was. */
typedef struct {
    const char *json;
    const char *open, *close;   /* the steps array's brackets, or NULL */
    const char *rest;           /* the first step of part 1, or close when there is none */
    long first_steps, steps;    /* the steps in the first element, in all */
    long parts;                 /* the elements rs-trace-1... */
} trace_parts;

static void split_trace(trace_parts *t, const char *json)
{
    memset(t, 0, sizeof *t);
    t->json = json;
    if (!find_steps(json, &t->open, &t->close)) {
        t->open = t->close = t->rest = NULL;
        return;
    }
    const char *p = skip_blank(t->open + 1), *part = p;
    t->rest = t->close;
    for (; p < t->close; p = next_step(p)) {
        const size_t limit = t->rest == t->close ? RS_HTML_FIRST_BYTES : RS_HTML_PART_BYTES;
        if (p > part && (size_t)(p - part) >= limit) {
            if (t->rest == t->close) t->rest = p;
            t->parts++;   /* part k begins at p */
            part = p;
        }
        t->steps++;
        if (t->rest == t->close) t->first_steps++;
    }
}

/* The steps from p on, joined by commas, up to (not including) the first one at or
 * past `stop`, or (stop NULL) the first that begins `bytes` or more after p, but one
 * step at least; returns where it stopped. These are split_trace's boundaries. */
static const char *put_steps(FILE *out, const trace_parts *t, const char *p, const char *stop, size_t bytes)
{
    const char *from = p;
    for (bool first = true; p < t->close; first = false) {
        if (stop != NULL ? p >= stop : (p > from && (size_t)(p - from) >= bytes)) break;
        const char *end = value_end(p);
        if (!first) fputc(',', out);
        put_json(out, p, end);
        p = after_step(end);
    }
    return p;
}

static void put_trace_head(FILE *out, const trace_parts *t)
{
    fputs("<script type=\"application/json\" id=\"rs-embedded-trace\">\n", out);
    if (t->open == NULL) put_json(out, t->json, t->json + strlen(t->json));
    else {
        put_json(out, t->json, t->open + 1);
        put_steps(out, t, skip_blank(t->open + 1), t->rest, 0);
        put_json(out, t->close, t->close + strlen(t->close));
    }
    fputs("\n</script>\n<script>window.RS_EMBEDDED_TRACE = document.getElementById('rs-embedded-trace').textContent;", out);
    /* How many steps and parts are still to come (app.js reads them as they arrive). */
    if (t->parts > 0) fprintf(out, "\nwindow.RS_EMBEDDED_PARTS = {parts: %ld, steps: %ld};", t->parts, t->steps);
    fputs("</script>\n", out);
}

static void put_trace_parts(FILE *out, const trace_parts *t)
{
    const char *p = t->rest;
    for (long k = 1; k <= t->parts; k++) {
        fprintf(out, "<script type=\"application/json\" id=\"rs-trace-%ld\">[", k);
        p = put_steps(out, t, p, NULL, RS_HTML_PART_BYTES);
        fputs("]</script>\n", out);
    }
}

char *rs_html_studio(size_t *size, rs_error *err)
{
    const rs_asset *studio = rs_asset_find("studio.html"), *index = rs_asset_find("index.html");
    if (studio == NULL || index == NULL) {
        rs_error_set(err, 1, NULL, NULL, "this raystep was built without the viewer");
        return NULL;
    }
    char *buf = NULL;
    FILE *out = open_memstream(&buf, size);
    if (out == NULL) {
        rs_error_set(err, 1, NULL, NULL, "out of memory");
        return NULL;
    }
    bool marked = false;
    const char *text = (const char *)studio->data;
    while (*text != '\0') {
        const char *end = strchr(text, '\n');
        const size_t len = end != NULL ? (size_t)(end - text) : strlen(text);
        char name[256];
        if (len == strlen(RS_HTML_SCRIPTS_MARK) && strncmp(text, RS_HTML_SCRIPTS_MARK, len) == 0) {
            marked = true;
            const char *line = (const char *)index->data;
            while (*line != '\0') {
                const char *e = strchr(line, '\n');
                const size_t n = e != NULL ? (size_t)(e - line) : strlen(line);
                if (match_reference(line, n, "<script src=\"", "\"></script>", name, sizeof name) &&
                    strcmp(name, "../traces/index.js") != 0) {
                    fwrite(line, 1, n, out);
                    fputc('\n', out);
                }
                line += n + (e != NULL ? 1 : 0);
            }
        } else {
            fwrite(text, 1, len, out);
            fputc('\n', out);
        }
        text += len + (end != NULL ? 1 : 0);
    }
    if (fclose(out) != 0 || buf == NULL) {
        free(buf);
        rs_error_set(err, 1, NULL, NULL, "out of memory");
        return NULL;
    }
    if (!marked) {
        free(buf);
        rs_error_set(err, 1, NULL, NULL, "viewer/studio.html has no line %s", RS_HTML_SCRIPTS_MARK);
        return NULL;
    }
    return buf;
}

/* A C string as a JSON string inside a <script>: quotes, backslashes and control
 * characters escaped, and "<", ">", "&" as put_json writes them. */
static void put_json_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p != '\0'; p++) {
        if (*p == '"' || *p == '\\') fprintf(out, "\\%c", *p);
        else if (*p < 0x20 || *p == '<' || *p == '>' || *p == '&') fprintf(out, "\\u%04x", *p);
        else fputc(*p, out);
    }
    fputc('"', out);
}

/* What the page is told of a compared pair, in the head (before app.js boots, which it
 * does at once for a page in parts): compare-view.js opens the pair once the page is
 * whole. */
static void put_compare_spec(FILE *out, const rs_html_pair *pair)
{
    fputs("<script>window.RS_EMBEDDED_COMPARE = {element: 'rs-compare-trace', a: ", out);
    put_json_string(out, pair->a_name);
    fputs(", b: ", out);
    put_json_string(out, pair->b_name);
    fputs(", options: ", out);
    put_json_string(out, pair->options);
    fputs("};</script>\n", out);
}

/* The second trace of a compared page, whole, in the element rs-compare-trace: after the
 * first trace's parts, since the compare view waits for the whole page and the first
 * trace's player does not. */
static void put_compare(FILE *out, const rs_html_pair *pair)
{
    fputs("<script type=\"application/json\" id=\"rs-compare-trace\">\n", out);
    put_json(out, pair->second, pair->second + strlen(pair->second));
    fputs("\n</script>\n", out);
}

static bool write_page(const char *path, const char *trace_json, const rs_html_pair *pair, rs_error *err)
{
    const rs_asset *page = rs_asset_find("index.html");
    if (page == NULL) {
        rs_error_set(err, 1, NULL, NULL, "this raystep was built without the viewer");
        return false;
    }
    rs_outfile out;
    if (!rs_outfile_open(&out, path, err)) return false;
    const char *text = (const char *)page->data;
    trace_parts parts;
    split_trace(&parts, trace_json);
    bool ok = true, trace_written = false, parts_written = parts.parts == 0 && pair == NULL;
    while (ok && *text != '\0') {
        const char *end = strchr(text, '\n');
        const size_t len = end != NULL ? (size_t)(end - text) : strlen(text);
        char name[256];
        const rs_asset *a;
        if (match_reference(text, len, "<script src=\"", "\"></script>", name, sizeof name)) {
            if (strcmp(name, "../traces/index.js") == 0) {
                put_trace_head(out.fp, &parts);
                if (pair != NULL) put_compare_spec(out.fp, pair);
                trace_written = true;
            } else if ((a = rs_asset_find(name)) != NULL) {
                ok = put_inline(out.fp, "<script>", "</script>", a, err);
            } else {
                rs_error_set(err, 1, NULL, NULL, "viewer/index.html names a script that was not embedded: %s", name);
                ok = false;
            }
        } else if (match_reference(text, len, "<link rel=\"stylesheet\" href=\"", "\">", name, sizeof name)) {
            if ((a = rs_asset_find(name)) != NULL) {
                ok = put_inline(out.fp, "<style>", "</style>", a, err);
            } else {
                rs_error_set(err, 1, NULL, NULL, "viewer/index.html names a stylesheet that was not embedded: %s", name);
                ok = false;
            }
        } else {
            /* The rest of a big trace goes last, where the page's own elements are
             * all in place, so the first step is drawn while it is still arriving. */
            if (trace_written && !parts_written && is_line(text, len, "</body>")) {
                put_trace_parts(out.fp, &parts);
                parts_written = true;
                if (pair != NULL) put_compare(out.fp, pair);
            }
            fwrite(text, 1, len, out.fp);
            fputc('\n', out.fp);
        }
        text += len + (end != NULL ? 1 : 0);
    }
    if (ok && trace_written && !parts_written) {
        rs_error_set(err, 1, NULL, NULL, "viewer/index.html has no </body> line after the trace");
        ok = false;
    }
    if (ok && !trace_written) {
        rs_error_set(err, 1, NULL, NULL, "viewer/index.html has no <script src=\"../traces/index.js\"> line to replace");
        ok = false;
    }
    if (!ok) {
        rs_outfile_abort(&out);
        return false;
    }
    return rs_outfile_commit(&out, err);
}

bool rs_html_write(const char *path, const char *trace_json, rs_error *err)
{
    return write_page(path, trace_json, NULL, err);
}

bool rs_html_write_pair(const char *path, const char *trace_json, const rs_html_pair *pair, rs_error *err)
{
    return write_page(path, trace_json, pair, err);
}
