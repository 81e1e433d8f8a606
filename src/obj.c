/* obj.c: a Wavefront OBJ reader for v, vn and f lines; every other statement is ignored.
 * Lesson 13: a triangle mesh, one primitive per face (polygons fan-triangulated).
 *
 * The grammar read here, one statement per line ('\n' or "\r\n"; '#' starts a comment):
 *
 *     v  x y z [w]       a vertex; w (rational curves) is checked and dropped; the
 *                        common "v x y z r g b" colour extension is accepted the same way
 *     vn x y z           a normal, kept as given
 *     f  c1 c2 c3 ...    a polygon of >= 3 corners, each v, v/vt, v//vn or v/vt/vn;
 *                        an index k > 0 is the k-th defined so far, k < 0 counts back
 *                        from the last one (-1 is the newest), 0 is invalid
 *     anything else      ignored (vt lines are only counted, to check vt indices)
 *
 * One pass over the text, no allocation per line: each line is found with memchr and
 * parsed in place; the mesh's arrays grow by doubling and are trimmed at the end. */
#include "obj.h"
#include "i18n.h"
#include "range.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include "fileio.h"

#define OBJ_MAX_COUNT ((1L << 28) - 1)   /* vertices, normals or triangles: a prim's index field */
#define OBJ_MAX_BYTES (256L << 20)       /* 256 MiB: ~6 million triangles; a bound on what a read may take */
#define OBJ_MAX_NUMBER 500               /* longest number token read (digits, sign, exponent) */
#define OBJ_TOKEN_SHOWN 40               /* characters of a bad token quoted in a message */

typedef struct obj_parser {
    rs_obj_mesh *mesh;
    const char *path;      /* names the file in messages */
    rs_error *err;
    int line;              /* 1-based number of the line being read */
    long n_texcoords;      /* vt lines seen: only to check v/vt indices */
    size_t cap_vertices;   /* allocated lengths of the mesh's arrays */
    size_t cap_normals;
    size_t cap_faces;      /* faces, face_lines and (once any) face_normals */
} obj_parser;

/* A face corner as written: vertex, texture and normal indices (0 when absent). */
typedef struct obj_corner {
    long long v, t, n;
    const char *v_tok, *t_tok, *n_tok;   /* where each index is written, for messages */
} obj_corner;

static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
static bool is_digit(char c) { return c >= '0' && c <= '9'; }
/* A token ends at white space, a comment or the end of its line. */
static bool ends_token(const char *s, const char *e) { return s == e || is_space(*s) || *s == '#'; }

static const char *skip_space(const char *s, const char *e)
{
    while (s < e && is_space(*s)) s++;
    return s;
}

static int token_len(const char *s, const char *e)
{
    const char *t = s;
    while (!ends_token(t, e)) t++;
    return (int)(t - s);
}

/* The token at s as quoted in a message: cut to OBJ_TOKEN_SHOWN characters, control
 * characters shown as '?' so that a binary file cannot garble the terminal. */
static const char *shown(const char *s, const char *e, char out[OBJ_TOKEN_SHOWN + 1])
{
    int n = token_len(s, e);
    if (n > OBJ_TOKEN_SHOWN) n = OBJ_TOKEN_SHOWN;
    for (int k = 0; k < n; k++) {
        unsigned char c = (unsigned char)s[k];
        out[k] = (c < 0x20 || c == 0x7f) ? '?' : (char)c;
    }
    out[n] = '\0';
    return out;
}

/* Fills the error for the current line; returns false. */
static bool fail(obj_parser *P, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static bool fail(obj_parser *P, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, _(fmt), ap);
    va_end(ap);
    rs_error_set_at(P->err, RS_ERR_INPUT, P->path, P->line, 0, "%s", msg);
    return false;
}

/* ---- numbers ------------------------------------------------------------------------- */

static const double pow10_exact[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* Reads a decimal number [+-](d+[.d*] | .d+)[(e|E)[+-]d+] at s, before e. Returns the
 * first character after it, or NULL when s does not start with one. The value is the
 * correctly rounded double: when the digits form an integer m <= 2^53 and the power of
 * ten is within 10^±22, both are exact doubles and one multiplication or division
 * rounds once (Clinger's fast path); otherwise strtod reads a copy of the token
 * (*too_long is set, and NULL returned, when it has more than OBJ_MAX_NUMBER characters). */
static const char *parse_number(const char *s, const char *e, double *out, bool *too_long)
{
    const char *p = s;
    bool neg = false;
    if (p < e && (*p == '+' || *p == '-')) neg = (*p++ == '-');
    uint64_t m = 0;
    int n_sig = 0;          /* significant digits in m (leading zeros excluded) */
    long exp10 = 0;         /* value = m * 10^exp10, when nothing was dropped */
    bool dropped = false;   /* a non-zero digit did not fit in m */
    bool any = false;
    for (; p < e && is_digit(*p); p++) {
        any = true;
        if (n_sig < 19) {
            m = (m * 10) + (uint64_t)(*p - '0');
            if (m != 0) n_sig++;
        } else {
            exp10++;
            if (*p != '0') dropped = true;
        }
    }
    if (p < e && *p == '.') {
        p++;
        for (; p < e && is_digit(*p); p++) {
            any = true;
            if (n_sig < 19) {
                m = (m * 10) + (uint64_t)(*p - '0');
                if (m != 0) n_sig++;
                exp10--;
            } else if (*p != '0') {
                dropped = true;
            }
        }
    }
    if (!any) return NULL;
    if (p < e && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        bool eneg = false;
        if (q < e && (*q == '+' || *q == '-')) eneg = (*q++ == '-');
        if (q < e && is_digit(*q)) {
            long x = 0;
            for (; q < e && is_digit(*q); q++)
                if (x < 100000) x = (x * 10) + (*q - '0');   /* saturates: far past any double */
            exp10 += eneg ? -x : x;
            p = q;
        }
        /* "1e" or "1e+" stops before the 'e': the caller sees garbage after "1". */
    }
    double v;
    if (m == 0 && !dropped) {
        v = 0.0;
    } else if (!dropped && m <= (UINT64_C(1) << 53) && exp10 >= -22 && exp10 <= 22) {
        v = exp10 < 0 ? (double)m / pow10_exact[-exp10] : (double)m * pow10_exact[exp10];
    } else {
        char buf[OBJ_MAX_NUMBER + 1];
        size_t n = (size_t)(p - s);
        if (n > OBJ_MAX_NUMBER) {
            *too_long = true;
            return NULL;
        }
        memcpy(buf, s, n);
        buf[n] = '\0';
        char *end;
        v = strtod(buf, &end);   /* the grammar above is a subset of strtod's */
        *out = v;
        return p;
    }
    *out = neg ? -v : v;
    return p;
}

/* True when the token at s spells nan or inf(inity), any case, with an optional sign. */
static bool is_nonfinite_word(const char *s, const char *e)
{
    if (s < e && (*s == '+' || *s == '-')) s++;
    int n = token_len(s, e);
    char w[9];
    if (n != 3 && n != 8) return false;
    for (int k = 0; k < n; k++) w[k] = (char)(s[k] | 0x20);
    w[n] = '\0';
    return strcmp(w, "nan") == 0 || strcmp(w, "inf") == 0 || strcmp(w, "infinity") == 0;
}

/* Reads the numbers of a v or vn line (up to max_n of them into x); *n is how many
 * the line holds. Fails on a token that is not a finite number. */
static bool parse_coords(obj_parser *P, const char *kw, const char *s, const char *e, double *x, int max_n,
                         int *n)
{
    *n = 0;
    for (s = skip_space(s, e); !ends_token(s, e); s = skip_space(s, e)) {
        double v = 0.0;
        bool too_long = false;
        const char *q = parse_number(s, e, &v, &too_long);
        char tok[OBJ_TOKEN_SHOWN + 1];
        if (too_long)
            return fail(P, "%s coordinate \"%s...\" is too long (over %d characters)", kw, shown(s, e, tok),
                        OBJ_MAX_NUMBER);
        if (q != NULL && !ends_token(q, e)) q = NULL;   /* "1.0abc": garbage after a number */
        if (q == NULL && !is_nonfinite_word(s, e))
            return fail(P, "%s coordinate \"%s\" is not a number", kw, shown(s, e, tok));
        if (q == NULL || !isfinite(v))   /* nan, inf, or out of range such as 1e999 */
            return fail(P, "%s coordinate \"%s\" is not a finite number", kw, shown(s, e, tok));
        if (*n < max_n) x[*n] = v;
        (*n)++;
        s = q;
    }
    return true;
}

/* ---- growable arrays ----------------------------------------------------------------- */

static bool out_of_memory(obj_parser *P)
{
    rs_error_set_at(P->err, RS_ERR_RUNTIME, P->path, P->line, 0, "out of memory");
    return false;
}

/* Doubles *cap (at least to `least`) and reallocates *arr of elem-byte items. */
static bool grow(void **arr, size_t *cap, size_t least, size_t elem)
{
    size_t cap_new = *cap == 0 ? least : 2 * *cap;
    void *p = realloc(*arr, cap_new * elem);
    if (p == NULL) return false;
    *arr = p;
    *cap = cap_new;
    return true;
}

/* faces, face_lines and face_normals (once there is one) share cap_faces. */
static bool grow_faces(obj_parser *P)
{
    rs_obj_mesh *M = P->mesh;
    size_t cap = P->cap_faces;
    if (!grow((void **)&M->faces, &cap, 1024, sizeof *M->faces)) return out_of_memory(P);
    cap = P->cap_faces;
    if (!grow((void **)&M->face_lines, &cap, 1024, sizeof *M->face_lines)) return out_of_memory(P);
    if (M->face_normals != NULL) {
        cap = P->cap_faces;
        if (!grow((void **)&M->face_normals, &cap, 1024, sizeof *M->face_normals)) return out_of_memory(P);
    }
    P->cap_faces = cap;
    return true;
}

/* The first corner that names a normal: the triangles before it had none (-1). */
static bool start_face_normals(obj_parser *P)
{
    rs_obj_mesh *M = P->mesh;
    if (P->cap_faces == 0 && !grow_faces(P)) return false;
    M->face_normals = malloc(P->cap_faces * sizeof *M->face_normals);
    if (M->face_normals == NULL) return out_of_memory(P);
    memset(M->face_normals, 0xff, (size_t)M->n_faces * sizeof *M->face_normals);   /* all -1 */
    return true;
}

/* Shrinks an array to its n items (a failed shrink keeps the larger block). */
static void trim(void **arr, size_t n, size_t elem)
{
    if (*arr == NULL || n == 0) return;
    void *p = realloc(*arr, n * elem);
    if (p != NULL) *arr = p;
}

/* ---- statements ---------------------------------------------------------------------- */

/* v x y z [w], or v x y z r g b (vertex colours, an extension some tools write). */
static bool parse_vertex(obj_parser *P, const char *s, const char *e)
{
    rs_obj_mesh *M = P->mesh;
    double x[6];
    int n;
    if (!parse_coords(P, "v", s, e, x, 6, &n)) return false;
    if (n < 3) return fail(P, "truncated line: v needs 3 coordinates");
    if (n == 5 || n > 6) return fail(P, "v has %d numbers (expected x y z, x y z w or x y z r g b)", n);
    for (int k = 0; k < 3; k++)
        if (fabs(x[k]) > RS_MAX_COORD)
            return fail(P, "coordinate %g is beyond raystep's working range (|x| <= 1e30)", x[k]);
    if (M->n_vertices >= OBJ_MAX_COUNT) return fail(P, "too many vertices (the limit is %ld)", OBJ_MAX_COUNT);
    if ((size_t)M->n_vertices == P->cap_vertices &&
        !grow((void **)&M->vertices, &P->cap_vertices, 1024, sizeof *M->vertices))
        return out_of_memory(P);
    M->vertices[M->n_vertices++] = rs_v3(x[0], x[1], x[2]);
    return true;
}

/* vn x y z */
static bool parse_normal(obj_parser *P, const char *s, const char *e)
{
    rs_obj_mesh *M = P->mesh;
    double x[3];
    int n;
    if (!parse_coords(P, "vn", s, e, x, 3, &n)) return false;
    if (n < 3) return fail(P, "truncated line: vn needs 3 coordinates");
    if (n > 3) return fail(P, "vn has %d numbers (expected x y z)", n);
    if (M->n_normals >= OBJ_MAX_COUNT) return fail(P, "too many normals (the limit is %ld)", OBJ_MAX_COUNT);
    if ((size_t)M->n_normals == P->cap_normals &&
        !grow((void **)&M->normals, &P->cap_normals, 1024, sizeof *M->normals))
        return out_of_memory(P);
    M->normals[M->n_normals++] = rs_v3(x[0], x[1], x[2]);
    return true;
}

/* An integer [+-]d+ (saturating far beyond any valid index). NULL when there is none. */
static const char *parse_index(const char *s, const char *e, long long *out)
{
    bool neg = false;
    if (s < e && (*s == '+' || *s == '-')) neg = (*s++ == '-');
    if (s == e || !is_digit(*s)) return NULL;
    long long x = 0;
    for (; s < e && is_digit(*s); s++)
        if (x < 1000000000000LL) x = (x * 10) + (*s - '0');
    *out = neg ? -x : x;
    return s;
}

/* Characters of the index written at s (sign and digits), for messages. */
static int index_len(const char *s, const char *e)
{
    const char *t = s;
    if (t < e && (*t == '+' || *t == '-')) t++;
    while (t < e && is_digit(*t)) t++;
    int n = (int)(t - s);
    return n > OBJ_TOKEN_SHOWN ? OBJ_TOKEN_SHOWN : n;
}

/* Splits a corner v, v/vt, v//vn or v/vt/vn at s; *next is the character after it. */
static bool parse_corner(obj_parser *P, const char *s, const char *e, obj_corner *c, const char **next)
{
    memset(c, 0, sizeof *c);
    c->v_tok = s;
    const char *q = parse_index(s, e, &c->v);
    if (q != NULL && q < e && *q == '/') {
        q++;
        if (q < e && *q == '/') {
            c->n_tok = ++q;
            q = parse_index(q, e, &c->n);
        } else {
            c->t_tok = q;
            q = parse_index(q, e, &c->t);
            if (q != NULL && q < e && *q == '/') {
                c->n_tok = ++q;
                q = parse_index(q, e, &c->n);
            }
        }
    }
    char tok[OBJ_TOKEN_SHOWN + 1];
    if (q == NULL || !ends_token(q, e))
        return fail(P, "face corner \"%s\" is malformed (expected v, v/vt, v//vn or v/vt/vn)", shown(s, e, tok));
    *next = q;
    return true;
}

/* Turns OBJ index k (1-based, or negative: -1 is the newest) into a 0-based index
 * among the `count` defined so far. */
static bool resolve(obj_parser *P, const char *what, long long k, const char *tok, const char *e, long count,
                    const char *one, const char *many, int32_t *out)
{
    if (k == 0)
        return fail(P, "%s index %.*s is invalid (OBJ indices start at 1)", _(what), index_len(tok, e), tok);
    long long r = k > 0 ? k - 1 : count + k;
    if (r < 0 || r >= count)
        return fail(P, "%s index %.*s is out of range (%ld %s so far)", _(what), index_len(tok, e), tok, count,
                    count == 1 ? _(one) : _(many));
    *out = (int32_t)r;
    return true;
}

static bool add_triangle(obj_parser *P, const int32_t v[3], const int32_t n[3])
{
    rs_obj_mesh *M = P->mesh;
    if (M->n_faces >= OBJ_MAX_COUNT) return fail(P, "too many faces (the limit is %ld triangles)", OBJ_MAX_COUNT);
    if ((size_t)M->n_faces == P->cap_faces && !grow_faces(P)) return false;
    memcpy(M->faces[M->n_faces], v, sizeof M->faces[0]);
    if (M->face_normals != NULL) memcpy(M->face_normals[M->n_faces], n, sizeof M->face_normals[0]);
    M->face_lines[M->n_faces] = P->line;
    M->n_faces++;
    return true;
}

/* f c1 c2 c3 ...: fan-triangulated from the first corner, (c1, ck, ck+1). */
static bool parse_face(obj_parser *P, const char *s, const char *e)
{
    rs_obj_mesh *M = P->mesh;
    int32_t v[3] = {0, 0, 0}, n[3] = {-1, -1, -1};   /* corner 0, the previous one, this one */
    int n_corners = 0;
    for (s = skip_space(s, e); !ends_token(s, e); s = skip_space(s, e)) {
        obj_corner c;
        int32_t ignored;
        if (!parse_corner(P, s, e, &c, &s)) return false;
        if (!resolve(P, N_("face"), c.v, c.v_tok, e, M->n_vertices, N_("vertex"), N_("vertices"), &v[2])) return false;
        if (c.t_tok != NULL &&
            !resolve(P, N_("texture"), c.t, c.t_tok, e, P->n_texcoords, N_("texture coordinate"), N_("texture coordinates"),
                     &ignored))
            return false;
        n[2] = -1;
        if (c.n_tok != NULL) {
            if (!resolve(P, N_("normal"), c.n, c.n_tok, e, M->n_normals, N_("normal"), N_("normals"), &n[2])) return false;
            if (M->face_normals == NULL && !start_face_normals(P)) return false;
        }
        if (n_corners >= 2 && !add_triangle(P, v, n)) return false;
        if (n_corners == 0) {
            v[0] = v[2];
            n[0] = n[2];
        }
        v[1] = v[2];
        n[1] = n[2];
        n_corners++;
    }
    if (n_corners < 3)
        return fail(P, "face has %d corner%s (a face needs at least 3)", n_corners, n_corners == 1 ? "" : "s");
    return true;
}

/* True when the line at s starts with keyword kw followed by white space or its end. */
static bool is_keyword(const char *s, const char *e, const char *kw, size_t kw_len)
{
    return (size_t)(e - s) >= kw_len && memcmp(s, kw, kw_len) == 0 && ends_token(s + kw_len, e);
}

/* ---- public -------------------------------------------------------------------------- */

bool rs_obj_parse(const char *text, size_t len, const char *path, rs_obj_mesh *mesh, rs_error *err)
{
    memset(mesh, 0, sizeof *mesh);
    obj_parser P = {mesh, path, err, 0, 0, 0, 0, 0};
    const char *p = text, *end = text + len;
    if (len >= 3 && memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;   /* a UTF-8 byte order mark */
    bool ok = true;
    while (ok && p < end) {
        if (P.line == INT32_MAX) {
            ok = fail(&P, "too many lines");
            break;
        }
        P.line++;
        const char *eol = memchr(p, '\n', (size_t)(end - p));
        if (eol == NULL) eol = end;
        const char *s = skip_space(p, eol);
        if (s < eol && *s == 'v') {
            if (is_keyword(s, eol, "v", 1)) ok = parse_vertex(&P, s + 1, eol);
            else if (is_keyword(s, eol, "vn", 2)) ok = parse_normal(&P, s + 2, eol);
            else if (is_keyword(s, eol, "vt", 2)) P.n_texcoords++;
        } else if (s < eol && *s == 'f' && is_keyword(s, eol, "f", 1)) {
            ok = parse_face(&P, s + 1, eol);
        }
        p = eol < end ? eol + 1 : end;
    }
    if (ok && mesh->n_faces == 0) {
        rs_error_set(err, RS_ERR_INPUT, path, NULL, "no faces");
        ok = false;
    }
    if (!ok) {
        rs_obj_free(mesh);
        return false;
    }
    trim((void **)&mesh->vertices, (size_t)mesh->n_vertices, sizeof *mesh->vertices);
    trim((void **)&mesh->normals, (size_t)mesh->n_normals, sizeof *mesh->normals);
    trim((void **)&mesh->faces, (size_t)mesh->n_faces, sizeof *mesh->faces);
    trim((void **)&mesh->face_lines, (size_t)mesh->n_faces, sizeof *mesh->face_lines);
    trim((void **)&mesh->face_normals, (size_t)mesh->n_faces, sizeof *mesh->face_normals);
    return true;
}

bool rs_obj_load(const char *path, rs_obj_mesh *mesh, rs_error *err)
{
    memset(mesh, 0, sizeof *mesh);
    long size = 0;
    char *text = rs_read_text_file(path, OBJ_MAX_BYTES, &size, err);
    if (text == NULL) return false;
    bool ok = rs_obj_parse(text, (size_t)size, path, mesh, err);
    free(text);
    return ok;
}

void rs_obj_free(rs_obj_mesh *mesh)
{
    if (mesh == NULL) return;
    free(mesh->vertices);
    free(mesh->normals);
    free(mesh->faces);
    free(mesh->face_normals);
    free(mesh->face_lines);
    memset(mesh, 0, sizeof *mesh);
}
