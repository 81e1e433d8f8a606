/* scene_json.c: the scene's JSON values read and checked, each error naming its path.
 * Lesson: the scene every lecture example is cast into; a bad value is named by its path. */
#include "scene_json.h"
#include "i18n.h"
#include "range.h"
#include "suggest.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <cJSON.h>

/* ---- paths and messages ------------------------------------------------------------ */

/* Bytes in the valid UTF-8 character starting at p (1 to 4), or 0 when none starts there. */
int rs_utf8_char_len(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    if (p[0] < 0x80) return 1;
    int n = (p[0] >= 0xC2 && p[0] <= 0xDF) ? 2 : (p[0] >= 0xE0 && p[0] <= 0xEF) ? 3
          : (p[0] >= 0xF0 && p[0] <= 0xF4) ? 4 : 0;
    for (int k = 1; k < n; k++)
        if ((p[k] & 0xC0) != 0x80) return 0;
    /* No overlong forms, surrogates or code points past U+10FFFF. */
    if ((p[0] == 0xE0 && p[1] < 0xA0) || (p[0] == 0xED && p[1] >= 0xA0) ||
        (p[0] == 0xF0 && p[1] < 0x90) || (p[0] == 0xF4 && p[1] >= 0x90))
        return 0;
    return n;
}

/* 1-based line and column of offset `at` in text; columns count UTF-8 characters (and
 * each byte of invalid UTF-8 as one, as messages print it). */
void rs_text_line_col(const char *text, size_t at, int *line, int *col)
{
    int l = 1, c = 1;
    for (size_t k = 0; k < at && text[k] != '\0';) {
        int len = rs_utf8_char_len(text + k);
        if (text[k] == '\n') {
            l++;
            c = 1;
        } else {
            c++;
        }
        k += len > 0 ? (size_t)len : 1;
    }
    *line = l;
    *col = c;
}

/* Copies at most max bytes of src into dst (which holds max + 1) fit to print in a
 * message: control characters, invalid UTF-8 and (when quote) '"' become '?'; a
 * character is never split. Stops at a line end when one_line. Returns where it stopped. */
const char *rs_json_printable(char *dst, size_t max, const char *src, bool quote, bool one_line)
{
    size_t n = 0;
    while (*src != '\0' && !(one_line && (*src == '\n' || *src == '\r'))) {
        int len = rs_utf8_char_len(src);
        unsigned char c = (unsigned char)*src;
        bool bad = len == 0 || c < 0x20 || c == 0x7f || (quote && c == '"');
        size_t out = bad ? 1 : (size_t)len;
        if (n + out > max) break;
        if (bad) dst[n] = '?';
        else memcpy(dst + n, src, out);
        n += out;
        src += bad ? 1 : len;
    }
    dst[n] = '\0';
    return src;
}

/* Appends s to the path, made rs_json_printable (a key may hold anything). */
static void path_append(rs_loader *ld, const char *s)
{
    rs_json_printable(ld->path + ld->n, sizeof ld->path - 1 - ld->n, s, false, false);
    ld->n += strlen(ld->path + ld->n);
}

/* Descends into key; returns the length to restore with rs_json_path_pop. */
size_t rs_json_path_key(rs_loader *ld, const char *key)
{
    size_t old = ld->n;
    if (ld->n > 0) path_append(ld, ".");
    path_append(ld, key);
    return old;
}

size_t rs_json_path_index(rs_loader *ld, int i)
{
    size_t old = ld->n;
    char buf[24];
    snprintf(buf, sizeof buf, "[%d]", i);
    path_append(ld, buf);
    return old;
}

void rs_json_path_pop(rs_loader *ld, size_t old)
{
    ld->n = old;
    ld->path[old] = '\0';
}

/* Fills the error (status 2) at the current path; returns false for `return rs_json_fail(...)`. */
bool rs_json_fail(rs_loader *ld, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, _(fmt), ap);
    va_end(ap);
    rs_error_set(ld->err, RS_ERR_INPUT, ld->file, ld->path, "%s", msg);
    return false;
}

/* Same, at the field `key` below the current path. */
bool rs_json_fail_at(rs_loader *ld, const char *key, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, _(fmt), ap);
    va_end(ap);
    size_t old = rs_json_path_key(ld, key);
    rs_error_set(ld->err, RS_ERR_INPUT, ld->file, ld->path, "%s", msg);
    rs_json_path_pop(ld, old);
    return false;
}

bool rs_json_fail_oom(rs_loader *ld)
{
    rs_error_set(ld->err, RS_ERR_RUNTIME, ld->file, NULL, "out of memory");
    return false;
}

/* Makes room for `more` elements after `count` in *array (capacity *cap), doubling. */
bool rs_json_grow(rs_loader *ld, void **array, size_t elem, size_t count, size_t more, size_t *cap)
{
    if (count + more <= *cap) return true;
    size_t want = *cap > 0 ? *cap : 16;
    while (want < count + more) want *= 2;
    void *bigger = realloc(*array, want * elem);
    if (bigger == NULL) return rs_json_fail_oom(ld);
    *array = bigger;
    *cap = want;
    return true;
}

/* A number as short as it can be written and still read back exactly. */
const char *rs_json_fmt_num(char buf[32], double v)
{
    snprintf(buf, 32, "%.15g", v);
    if (strtod(buf, NULL) != v) snprintf(buf, 32, "%.17g", v);
    return buf;
}

/* A user's string, fit for quoting in a message: at most 40 bytes, no control characters. */
const char *rs_json_quoted(char buf[48], const char *s)
{
    if (*rs_json_printable(buf, 40, s, true, false) != '\0') strcat(buf, "...");
    return buf;
}

const char *rs_json_type_name(const rs_json *v)
{
    if (cJSON_IsNumber(v)) return _("a number");
    if (cJSON_IsString(v)) return _("a string");
    if (cJSON_IsArray(v)) return _("an array");
    if (cJSON_IsObject(v)) return _("an object");
    if (cJSON_IsTrue(v)) return "true";
    if (cJSON_IsFalse(v)) return "false";
    if (cJSON_IsNull(v)) return "null";
    return _("an invalid value");
}

bool rs_json_is_note_key(const char *key)
{
    return strcmp(key, "comment") == 0 || key[0] == '_';
}

/* ---- object checks: duplicates and unknown keys ------------------------------------ */

typedef struct key_ref {
    const char *key;
    int index;            /* position in the object, to report the first repeat in file order */
} key_ref;

static int key_ref_cmp(const void *pa, const void *pb)
{
    const key_ref *a = pa, *b = pb;
    int c = strcmp(a->key, b->key);
    return c != 0 ? c : (a->index > b->index) - (a->index < b->index);
}

/* Rejects an object with a key given twice (cJSON keeps both; which one would win?).
 * Sorting keeps this O(n log n) for objects with many keys. */
bool rs_json_check_duplicates(rs_loader *ld, const rs_json *obj)
{
    int n = cJSON_GetArraySize(obj);
    if (n < 2) return true;
    key_ref *refs = malloc((size_t)n * sizeof *refs);
    if (refs == NULL) return rs_json_fail_oom(ld);
    int k = 0;
    const rs_json *item;
    cJSON_ArrayForEach(item, obj) {
        refs[k].key = item->string != NULL ? item->string : "";
        refs[k].index = k;
        k++;
    }
    qsort(refs, (size_t)n, sizeof *refs, key_ref_cmp);
    int first = -1;
    const char *dup = NULL;
    for (k = 1; k < n; k++) {
        if (strcmp(refs[k].key, refs[k - 1].key) == 0 && (first < 0 || refs[k].index < first)) {
            first = refs[k].index;
            dup = refs[k].key;
        }
    }
    bool ok = true;
    if (dup != NULL) ok = rs_json_fail_at(ld, dup, "duplicate key");
    free(refs);
    return ok;
}

/* Warns about keys not in known (nor notes: "comment", "_..."); loading goes on. */
void rs_json_warn_unknown_keys(rs_loader *ld, const rs_json *obj, const char *const *known, int n_known)
{
    const rs_json *item;
    cJSON_ArrayForEach(item, obj) {
        const char *key = item->string != NULL ? item->string : "";
        if (rs_json_is_note_key(key)) continue;
        bool found = false;
        for (int k = 0; k < n_known && !found; k++) found = strcmp(key, known[k]) == 0;
        if (found || ld->warnings == NULL) continue;
        if (++ld->unknown_keys > RS_MAX_KEY_WARNINGS) continue;
        const char *hint = rs_suggest_nearest(key, known, n_known);
        size_t old = rs_json_path_key(ld, key);
        if (ld->file[0] != '\0') fprintf(ld->warnings, "raystep: %s: ", ld->file);
        else fprintf(ld->warnings, "raystep: ");
        fprintf(ld->warnings, _("%s: warning: unknown key"), ld->path);
        if (hint != NULL) fprintf(ld->warnings, _(" (did you mean \"%s\"?)"), hint);
        fprintf(ld->warnings, "\n");
        rs_json_path_pop(ld, old);
    }
}

/* Duplicates, then unknown keys: the checks every object of the scene gets first. */
bool rs_json_check_object(rs_loader *ld, const rs_json *obj, const char *const *known, int n_known)
{
    if (!rs_json_check_duplicates(ld, obj)) return false;
    rs_json_warn_unknown_keys(ld, obj, known, n_known);
    return true;
}

/* ---- values ------------------------------------------------------------------------ */

const rs_json *rs_json_member(const rs_json *obj, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(obj, key);
}

/* A finite number at the current path, of magnitude at most limit. */
bool rs_json_number_within(rs_loader *ld, const rs_json *v, double limit, double *out)
{
    if (!cJSON_IsNumber(v)) return rs_json_fail(ld, "expected a number, got %s", rs_json_type_name(v));
    if (!isfinite(v->valuedouble)) return rs_json_fail(ld, "must be finite");
    if (fabs(v->valuedouble) > limit) {
        char num[32];
        return rs_json_fail(ld, "%s is beyond raystep's working range (|x| <= 1e30)", rs_json_fmt_num(num, v->valuedouble));
    }
    *out = v->valuedouble;
    return true;
}

/* A number within the working range (range.h): every number of a scene but the
 * components of a direction, which is only ever used divided by its length. */
bool rs_json_number(rs_loader *ld, const rs_json *v, double *out) { return rs_json_number_within(ld, v, RS_MAX_COORD, out); }

/* An array of 3 finite numbers at the current path, each of magnitude at most limit. */
bool rs_json_vec3_within(rs_loader *ld, const rs_json *v, double limit, rs_vec3 *out)
{
    if (!cJSON_IsArray(v)) return rs_json_fail(ld, "expected an array of 3 numbers, got %s", rs_json_type_name(v));
    int n = cJSON_GetArraySize(v);
    if (n != 3) return rs_json_fail(ld, "expected an array of 3 numbers, got %d element%s", n, n == 1 ? "" : "s");
    double c[3] = {0.0, 0.0, 0.0};
    int k = 0;
    const rs_json *e;
    cJSON_ArrayForEach(e, v) {
        size_t old = rs_json_path_index(ld, k);
        if (!rs_json_number_within(ld, e, limit, &c[k])) return false;
        rs_json_path_pop(ld, old);
        k++;
    }
    *out = rs_v3(c[0], c[1], c[2]);
    return true;
}

bool rs_json_vec3(rs_loader *ld, const rs_json *v, rs_vec3 *out) { return rs_json_vec3_within(ld, v, RS_MAX_COORD, out); }

/* obj[key] as a number: def when absent and not required. */
bool rs_json_number_field(rs_loader *ld, const rs_json *obj, const char *key, bool required, double def,
                         double *out)
{
    const rs_json *v = rs_json_member(obj, key);
    if (v == NULL) {
        if (required) return rs_json_fail_at(ld, key, "missing required field");
        *out = def;
        return true;
    }
    size_t old = rs_json_path_key(ld, key);
    bool ok = rs_json_number(ld, v, out);
    rs_json_path_pop(ld, old);
    return ok;
}

bool rs_json_vec3_field(rs_loader *ld, const rs_json *obj, const char *key, bool required, rs_vec3 def,
                       rs_vec3 *out)
{
    const rs_json *v = rs_json_member(obj, key);
    if (v == NULL) {
        if (required) return rs_json_fail_at(ld, key, "missing required field");
        *out = def;
        return true;
    }
    size_t old = rs_json_path_key(ld, key);
    bool ok = rs_json_vec3(ld, v, out);
    rs_json_path_pop(ld, old);
    return ok;
}

/* A colour: 3 numbers each in [0, max] (max is INFINITY for light, which may exceed 1). */
bool rs_json_color_field(rs_loader *ld, const rs_json *obj, const char *key, rs_vec3 def, double max,
                        rs_vec3 *out)
{
    if (!rs_json_vec3_field(ld, obj, key, false, def, out)) return false;
    for (int k = 0; k < 3; k++) {
        double c = rs_vget(*out, k);
        if (c >= 0.0 && c <= max) continue;
        char num[32];
        size_t old = rs_json_path_key(ld, key);
        rs_json_path_index(ld, k);
        if (max == 1.0) rs_json_fail(ld, "must be in [0, 1], got %s", rs_json_fmt_num(num, c));
        else rs_json_fail(ld, "must be at least 0, got %s", rs_json_fmt_num(num, c));
        rs_json_path_pop(ld, old);
        return false;
    }
    return true;
}

/* obj[key] as a string, or NULL when absent (and not required). */
bool rs_json_string_field(rs_loader *ld, const rs_json *obj, const char *key, bool required, const char **out)
{
    const rs_json *v = rs_json_member(obj, key);
    *out = NULL;
    if (v == NULL) return required ? rs_json_fail_at(ld, key, "missing required field") : true;
    if (!cJSON_IsString(v) || v->valuestring == NULL)
        return rs_json_fail_at(ld, key, "expected a string, got %s", rs_json_type_name(v));
    *out = v->valuestring;
    return true;
}

/* Scales v to unit length without overflow or underflow; false for the zero vector. */
static bool unit_vector(rs_vec3 v, rs_vec3 *out, double *len)
{
    double m = fmax(fabs(v.x), fmax(fabs(v.y), fabs(v.z)));
    if (!(m > 0.0)) return false;
    rs_vec3 w = rs_scale(v, 1.0 / m);
    double lw = rs_length(w);
    *out = rs_scale(w, 1.0 / lw);
    if (len != NULL) *len = m * lw;
    return true;
}

/* obj[key] as a non-zero direction, returned unit (and its length when len is not NULL). */
bool rs_json_direction_field(rs_loader *ld, const rs_json *obj, const char *key, rs_vec3 *out, double *len)
{
    rs_vec3 v;
    const rs_json *item = rs_json_member(obj, key);
    if (item == NULL) return rs_json_fail_at(ld, key, "missing required field");
    size_t old = rs_json_path_key(ld, key);
    if (!rs_json_vec3_within(ld, item, INFINITY, &v)) return false;
    rs_json_path_pop(ld, old);
    if (!unit_vector(v, out, len)) return rs_json_fail_at(ld, key, "must not be the zero vector");
    return true;
}

/* An object at the current path, else an error naming what was found. */
bool rs_json_expect_object(rs_loader *ld, const rs_json *v)
{
    return cJSON_IsObject(v) ? true : rs_json_fail(ld, "expected an object, got %s", rs_json_type_name(v));
}

/* Refuses a size (a radius, a height, a scale) that is not positive, or positive but
 * below the working range (range.h), at the current path. */
bool rs_json_check_size(rs_loader *ld, double v)
{
    char num[32];
    if (!(v > 0.0)) return rs_json_fail(ld, "must be positive, got %s", rs_json_fmt_num(num, v));
    if (v < RS_MIN_SIZE) return rs_json_fail(ld, "%s is below raystep's working range (at least 1e-30)", rs_json_fmt_num(num, v));
    return true;
}

/* obj[key] as a size: a number of at least RS_MIN_SIZE. */
bool rs_json_positive_field(rs_loader *ld, const rs_json *obj, const char *key, double *out)
{
    if (!rs_json_number_field(ld, obj, key, true, 0.0, out)) return false;
    size_t old = rs_json_path_key(ld, key);
    if (!rs_json_check_size(ld, *out)) return false;
    rs_json_path_pop(ld, old);
    return true;
}

bool rs_json_is_number(const rs_json *v) { return cJSON_IsNumber(v); }
bool rs_json_is_array(const rs_json *v) { return cJSON_IsArray(v); }
bool rs_json_is_object(const rs_json *v) { return cJSON_IsObject(v); }
int rs_json_array_size(const rs_json *v) { return cJSON_GetArraySize(v); }
const char *rs_json_key(const rs_json *item) { return item->string != NULL ? item->string : ""; }
const rs_json *rs_json_first(const rs_json *v) { return v != NULL ? v->child : NULL; }
const rs_json *rs_json_next(const rs_json *item) { return item->next; }

bool rs_json_vec3_items(rs_loader *ld, const rs_json *array, rs_vec3 *out)
{
    int k = 0;
    const rs_json *v;
    cJSON_ArrayForEach(v, array) {
        size_t at = rs_json_path_index(ld, k);
        if (!rs_json_vec3(ld, v, &out[k])) return false;
        rs_json_path_pop(ld, at);
        k++;
    }
    return true;
}
