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

/* The trace as JSON text in a <script type="application/json"> element, which the
 * page reads with JSON.parse (app.js: a string RS_EMBEDDED_TRACE): engines parse JSON
 * text several times faster than the same object written as a script, which matters
 * for a trace of 100,000 steps. Inside any <script> the HTML parser still looks for
 * "</script" and, after "<!--", for "<script" (the "double escaped" state, where
 * "</script>" no longer ends the element): so no "<" may reach it. "<", ">" and "&"
 * become \u003c, \u003e and \u0026, and U+2028, U+2029 \u2028, \u2029: outside its
 * strings JSON has none of these, and inside a string each escape reads back as the
 * same character. */
static void put_trace(FILE *out, const char *json)
{
    fputs("<script type=\"application/json\" id=\"rs-embedded-trace\">\n", out);
    for (const unsigned char *p = (const unsigned char *)json; *p != '\0'; p++) {
        if (*p == '<') fputs("\\u003c", out);
        else if (*p == '>') fputs("\\u003e", out);
        else if (*p == '&') fputs("\\u0026", out);
        else if (p[0] == 0xE2 && p[1] == 0x80 && (p[2] == 0xA8 || p[2] == 0xA9)) {
            fputs(p[2] == 0xA8 ? "\\u2028" : "\\u2029", out);
            p += 2;
        } else fputc(*p, out);
    }
    fputs("\n</script>\n<script>window.RS_EMBEDDED_TRACE = document.getElementById('rs-embedded-trace').textContent;</script>\n",
          out);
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

bool rs_html_write(const char *path, const char *trace_json, rs_error *err)
{
    const rs_asset *page = rs_asset_find("index.html");
    if (page == NULL) {
        rs_error_set(err, 1, NULL, NULL, "this raystep was built without the viewer");
        return false;
    }
    rs_outfile out;
    if (!rs_outfile_open(&out, path, err)) return false;
    const char *text = (const char *)page->data;
    bool ok = true, trace_written = false;
    while (ok && *text != '\0') {
        const char *end = strchr(text, '\n');
        const size_t len = end != NULL ? (size_t)(end - text) : strlen(text);
        char name[256];
        const rs_asset *a;
        if (match_reference(text, len, "<script src=\"", "\"></script>", name, sizeof name)) {
            if (strcmp(name, "../traces/index.js") == 0) {
                put_trace(out.fp, trace_json);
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
            fwrite(text, 1, len, out.fp);
            fputc('\n', out.fp);
        }
        text += len + (end != NULL ? 1 : 0);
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
