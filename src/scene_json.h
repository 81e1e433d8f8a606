/* scene_json.h: reading a scene's JSON values with their paths, for scene.c, mesh.c and
 * every shape's loader (shapes/X.c). cJSON stays behind this header: rs_json is opaque.
 * Lesson: the scene every lecture example is cast into; a bad value is named by its path. */
#ifndef RS_SCENE_JSON_H
#define RS_SCENE_JSON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include "error.h"
#include "vec3.h"

typedef struct cJSON rs_json;

/* Everything a validation step needs: where to report, and the JSON path it is at.
 * The path grows as the loader descends ("objects" → "objects[3]" → "objects[3].radius")
 * and shrinks back on the way out, so every message names the value it is about. */
typedef struct rs_loader {
    const char *file;     /* for messages */
    FILE *warnings;       /* unknown-key warnings, or NULL */
    rs_error *err;        /* the caller's error record */
    char path[256];       /* the current JSON path */
    size_t n;             /* its length */
    size_t cap_prims, cap_shapes, cap_tris, cap_vertices, cap_poly_vertices;   /* allocated room in the scene's arrays */
    long unknown_keys;    /* how many were found: the first RS_MAX_KEY_WARNINGS are shown */
} rs_loader;

/* A scene with thousands of misspelt keys gets this many warnings, then a count. */
enum { RS_MAX_KEY_WARNINGS = 20 };

#define RS_COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* ---- text fit for messages ---- */

/* Bytes in the valid UTF-8 character starting at s (1 to 4), or 0 when none starts there. */
int rs_utf8_char_len(const char *s);
/* 1-based line and column of byte offset `at` in text, columns in UTF-8 characters (an
 * invalid byte counts as one): where a JSON syntax error is, for FILE:LINE:COL. */
void rs_text_line_col(const char *text, size_t at, int *line, int *col);

/* Copies at most max bytes of src into dst (which holds max + 1) fit to print in a
 * message: control characters, invalid UTF-8 and (when quote) '"' become '?'; a
 * character is never split. Stops at a line end when one_line. Returns where it stopped. */
const char *rs_json_printable(char *dst, size_t max, const char *src, bool quote, bool one_line);

/* A number as short as it can be written and still read back exactly. */
const char *rs_json_fmt_num(char buf[32], double v);

/* A user's string, fit for quoting in a message: at most 40 bytes, no control characters. */
const char *rs_json_quoted(char buf[48], const char *s);

/* "a number", "an array", ... (translated), for "expected X, got Y". */
const char *rs_json_type_name(const rs_json *v);

/* ---- the path and the error ---- */

/* Descends into key (or index i); returns the length to restore with rs_json_path_pop. */
size_t rs_json_path_key(rs_loader *ld, const char *key);
size_t rs_json_path_index(rs_loader *ld, int i);
void rs_json_path_pop(rs_loader *ld, size_t old);

/* Fills the error (status 2) at the current path, or at the field `key` below it;
 * returns false for `return rs_json_fail(...)`. fmt is translated. */
bool rs_json_fail(rs_loader *ld, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
bool rs_json_fail_at(rs_loader *ld, const char *key, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
bool rs_json_fail_oom(rs_loader *ld);

/* Makes room for `more` elements after `count` in *array (capacity *cap), doubling. */
bool rs_json_grow(rs_loader *ld, void **array, size_t elem, size_t count, size_t more, size_t *cap);

/* ---- objects: duplicates and unknown keys ---- */

/* "comment" and "_..." are notes, never unknown keys. */
bool rs_json_is_note_key(const char *key);
/* Rejects an object with a key given twice (cJSON keeps both; which one would win?). */
bool rs_json_check_duplicates(rs_loader *ld, const rs_json *obj);
/* Warns about keys not in known (nor notes); loading goes on. */
void rs_json_warn_unknown_keys(rs_loader *ld, const rs_json *obj, const char *const *known, int n_known);
/* Duplicates, then unknown keys: the checks every object of the scene gets first. */
bool rs_json_check_object(rs_loader *ld, const rs_json *obj, const char *const *known, int n_known);
/* An object at the current path, else an error naming what was found. */
bool rs_json_expect_object(rs_loader *ld, const rs_json *v);

/* ---- values ---- */

const rs_json *rs_json_member(const rs_json *obj, const char *key);
bool rs_json_is_number(const rs_json *v);
bool rs_json_is_array(const rs_json *v);
bool rs_json_is_object(const rs_json *v);
int rs_json_array_size(const rs_json *v);
/* A member's key, "" for none. */
const char *rs_json_key(const rs_json *item);
/* The elements of an array (or members of an object) in order: first, then next until NULL. */
const rs_json *rs_json_first(const rs_json *v);
const rs_json *rs_json_next(const rs_json *item);

/* A finite number at the current path, of magnitude at most limit (or within the working
 * range of range.h: every number of a scene but a direction's components). */
bool rs_json_number_within(rs_loader *ld, const rs_json *v, double limit, double *out);
bool rs_json_number(rs_loader *ld, const rs_json *v, double *out);
/* An array of 3 such numbers. */
bool rs_json_vec3_within(rs_loader *ld, const rs_json *v, double limit, rs_vec3 *out);
bool rs_json_vec3(rs_loader *ld, const rs_json *v, rs_vec3 *out);
/* Every element of an array as a vec3, into out[0 .. size), each named by its index. */
bool rs_json_vec3_items(rs_loader *ld, const rs_json *array, rs_vec3 *out);

/* obj[key] as a number, a vec3, a colour (each component in [0, max]) or a string:
 * def (NULL for a string) when absent and not required. */
bool rs_json_number_field(rs_loader *ld, const rs_json *obj, const char *key, bool required, double def,
                          double *out);
bool rs_json_vec3_field(rs_loader *ld, const rs_json *obj, const char *key, bool required, rs_vec3 def,
                        rs_vec3 *out);
bool rs_json_color_field(rs_loader *ld, const rs_json *obj, const char *key, rs_vec3 def, double max,
                         rs_vec3 *out);
bool rs_json_string_field(rs_loader *ld, const rs_json *obj, const char *key, bool required, const char **out);

/* obj[key] as a non-zero direction, returned unit (and its length when len is not NULL). */
bool rs_json_direction_field(rs_loader *ld, const rs_json *obj, const char *key, rs_vec3 *out, double *len);

/* Refuses a size (a radius, a height, a scale) that is not positive, or positive but
 * below the working range (range.h), at the current path; rs_json_positive_field reads
 * obj[key] (required) and checks it so. */
bool rs_json_check_size(rs_loader *ld, double v);
bool rs_json_positive_field(rs_loader *ld, const rs_json *obj, const char *key, double *out);

#endif
