/* test_obj.c: the Wavefront OBJ reader (src/obj.c): v, vn, f and everything it ignores.
 * Lesson 13: a triangle mesh; the shared meshes are read in place, never copied. */
#include "test_util.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../src/obj.h"


/* Parses text (its strlen) as "t.obj"; fails the test with the message if it is refused. */
static rs_obj_mesh parse_ok(const char *text)
{
    rs_obj_mesh mesh;
    rs_error err;
    memset(&err, 0, sizeof err);
    if (!rs_obj_parse(text, strlen(text), "t.obj", &mesh, &err)) {
        char buf[1024];
        rs_error_format(&err, buf, sizeof buf);
        fail_msg("refused: %s", buf);
    }
    return mesh;
}

static void assert_face(const rs_obj_mesh *mesh, int f, int a, int b, int c)
{
    assert_true(f < mesh->n_faces);
    if (mesh->faces[f][0] != a || mesh->faces[f][1] != b || mesh->faces[f][2] != c)
        fail_msg("face %d is (%d, %d, %d), expected (%d, %d, %d)", f, mesh->faces[f][0], mesh->faces[f][1],
                 mesh->faces[f][2], a, b, c);
}

static void assert_face_normals(const rs_obj_mesh *mesh, int f, int a, int b, int c)
{
    assert_non_null(mesh->face_normals);
    if (mesh->face_normals[f][0] != a || mesh->face_normals[f][1] != b || mesh->face_normals[f][2] != c)
        fail_msg("face %d has normals (%d, %d, %d), expected (%d, %d, %d)", f, mesh->face_normals[f][0],
                 mesh->face_normals[f][1], mesh->face_normals[f][2], a, b, c);
}

#define TRIANGLE_VERTICES "v 0 0 0\nv 1 0 0\nv 0 1 0\n"

/* ---- vertices -------------------------------------------------------------------------- */

static void vertex_coordinates_are_read_exactly(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("v 1.5 -2.25 3e2\n"
                             "v 0.1 -0.0 .5\n"
                             "v +7. 1E-3 -12.5e+1\n"
                             "v 0.30000000000000004 123456789012345678901234567890 1e-320\n"
                             "f 1 2 3\nf 1 2 4\n");
    assert_int_equal(m.n_vertices, 4);
    RS_ASSERT_VEC_NEAR(m.vertices[0], 1.5, -2.25, 300.0, 0.0);
    RS_ASSERT_VEC_NEAR(m.vertices[1], 0.1, 0.0, 0.5, 0.0);
    assert_true(signbit(m.vertices[1].y));   /* -0.0 keeps its sign */
    RS_ASSERT_VEC_NEAR(m.vertices[2], 7.0, 1e-3, -125.0, 0.0);
    /* Beyond 2^53 or 10^22 the reader defers to strtod: the same correctly rounded doubles. */
    RS_ASSERT_NEAR(m.vertices[3].x, 0.30000000000000004, 0.0);
    RS_ASSERT_NEAR(m.vertices[3].y, 123456789012345678901234567890.0, 0.0);
    RS_ASSERT_NEAR(m.vertices[3].z, 1e-320, 0.0);
    rs_obj_free(&m);
}

/* Property: a coordinate reads back as the double strtod gives, for numbers printed with
 * %.17g (round-trip), %.9g (float precision, as igea.obj) and %.6f (as the bunny). */
static void coordinates_match_strtod_on_random_numbers(void **state)
{
    (void)state;
    const uint64_t seed = 1313;
    rs_rng rng = {seed};
    enum { N = 3000 };
    static char text[N * 3 * 40 + 64];
    static char words[N * 3][32];
    size_t len = 0;
    const char *formats[3] = {"%.17g", "%.9g", "%.6f"};
    for (int k = 0; k < N; k++) {
        len += (size_t)sprintf(text + len, "v");
        for (int c = 0; c < 3; c++) {
            double x = rs_rng_range(&rng, -1, 1) * pow(10.0, floor(rs_rng_range(&rng, -30, 30)));
            sprintf(words[(3 * k) + c], formats[(k + c) % 3], x);
            len += (size_t)sprintf(text + len, " %s", words[(3 * k) + c]);
        }
        len += (size_t)sprintf(text + len, "\n");
    }
    sprintf(text + len, "f 1 2 3\n");
    rs_obj_mesh m = parse_ok(text);
    assert_int_equal(m.n_vertices, N);
    for (int k = 0; k < N; k++) {
        const double got[3] = {m.vertices[k].x, m.vertices[k].y, m.vertices[k].z};
        for (int c = 0; c < 3; c++) {
            double want = strtod(words[(3 * k) + c], NULL);
            if (memcmp(&got[c], &want, sizeof want) != 0)
                fail_msg("seed %llu: \"%s\" read as %.17g, strtod gives %.17g", (unsigned long long)seed,
                         words[(3 * k) + c], got[c], want);
        }
    }
    rs_obj_free(&m);
}

static void vertex_w_and_vertex_colours_are_accepted_and_dropped(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("v 1 2 3 1.0\nv 4 5 6 0.5 0.25 1\nv 7 8 9\nf 1 2 3\n");
    assert_int_equal(m.n_vertices, 3);
    RS_ASSERT_VEC_NEAR(m.vertices[0], 1.0, 2.0, 3.0, 0.0);
    RS_ASSERT_VEC_NEAR(m.vertices[1], 4.0, 5.0, 6.0, 0.0);
    rs_obj_free(&m);
}

static void normals_are_kept_as_given_not_normalised(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok(TRIANGLE_VERTICES "vn 0 0 2\nvn 0.5 -1 0\nf 1//1 2//2 3//1\n");
    assert_int_equal(m.n_normals, 2);
    RS_ASSERT_VEC_NEAR(m.normals[0], 0.0, 0.0, 2.0, 0.0);
    RS_ASSERT_VEC_NEAR(m.normals[1], 0.5, -1.0, 0.0, 0.0);
    assert_face_normals(&m, 0, 0, 1, 0);
    rs_obj_free(&m);
}

/* ---- faces --------------------------------------------------------------------------- */

static void positive_indices_count_from_one(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok(TRIANGLE_VERTICES "v 1 1 0\nf 1 2 3\nf 4 3 2\n");
    assert_int_equal(m.n_faces, 2);
    assert_face(&m, 0, 0, 1, 2);
    assert_face(&m, 1, 3, 2, 1);
    assert_null(m.face_normals);
    rs_obj_free(&m);
}

/* Negative indices count back from the last vertex defined *before the face*, not
 * from the end of the file: -1 is the newest so far. */
static void negative_indices_count_back_from_the_newest_vertex_so_far(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok(TRIANGLE_VERTICES "f -3 -2 -1\n"
                             "v 1 1 0\nv 2 2 0\n"
                             "f -1 -2 -3\n"
                             "f 1 -1 3\n");
    assert_int_equal(m.n_faces, 3);
    assert_face(&m, 0, 0, 1, 2);
    assert_face(&m, 1, 4, 3, 2);
    assert_face(&m, 2, 0, 4, 2);
    rs_obj_free(&m);
}

/* A polygon c1 c2 ... cn becomes the fan (c1, ck, ck+1), k = 2 .. n-1: n - 2 triangles,
 * all on the polygon's line. */
static void quad_and_pentagon_are_fan_triangulated_from_the_first_corner(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\n"
                             "f 1 2 3 4\n"
                             "f 5 1 2 3 4\n");
    assert_int_equal(m.n_faces, 2 + 3);
    assert_face(&m, 0, 0, 1, 2);
    assert_face(&m, 1, 0, 2, 3);
    assert_face(&m, 2, 4, 0, 1);
    assert_face(&m, 3, 4, 1, 2);
    assert_face(&m, 4, 4, 2, 3);
    assert_int_equal(m.face_lines[0], 6);
    assert_int_equal(m.face_lines[1], 6);
    for (int f = 2; f < 5; f++) assert_int_equal(m.face_lines[f], 7);
    rs_obj_free(&m);
}

static void all_four_corner_forms_are_read(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok(TRIANGLE_VERTICES "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\n"
                             "f 1 2 3\n"             /* v */
                             "f 1/1 2/2 3/3\n"       /* v/vt */
                             "f 1//2 2//2 3//2\n"    /* v//vn */
                             "f 3/3/1 2/2/1 1/1/2\n" /* v/vt/vn */
                             "f -3/-3/-2 -2/-2/-1 -1/-1/-1\n");
    assert_int_equal(m.n_faces, 5);
    for (int f = 0; f < 2; f++) assert_face(&m, f, 0, 1, 2);
    assert_face(&m, 3, 2, 1, 0);
    assert_face(&m, 4, 0, 1, 2);
    /* The faces before the first normal get -1: the array is created when one appears. */
    assert_face_normals(&m, 0, -1, -1, -1);
    assert_face_normals(&m, 1, -1, -1, -1);
    assert_face_normals(&m, 2, 1, 1, 1);
    assert_face_normals(&m, 3, 0, 0, 1);
    assert_face_normals(&m, 4, 0, 1, 1);
    rs_obj_free(&m);
}

/* A corner without a normal in a face whose other corners have one gets -1 there,
 * also in the middle of a fan. */
static void corners_without_normals_get_minus_one(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                             "f 1 2 3//1 4\n");
    assert_int_equal(m.n_faces, 2);
    assert_face_normals(&m, 0, -1, -1, 0);
    assert_face_normals(&m, 1, -1, 0, -1);
    rs_obj_free(&m);
}

static void face_normals_stay_null_when_no_face_names_a_normal(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok(TRIANGLE_VERTICES "vn 0 0 1\nf 1 2 3\n");
    assert_int_equal(m.n_normals, 1);
    assert_null(m.face_normals);
    rs_obj_free(&m);
}

/* Degenerate faces are kept so that face k of the mesh is the k-th of the file; the
 * caller decides what to do with them. */
static void degenerate_faces_are_kept(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 1 2\nf 1 2 3\nf 2 2 2\n");
    assert_int_equal(m.n_faces, 3);
    assert_face(&m, 0, 0, 0, 1);
    assert_face(&m, 1, 0, 1, 2);
    assert_face(&m, 2, 1, 1, 1);
    rs_obj_free(&m);
}

/* ---- lines the reader skips ---------------------------------------------------------- */

static void comments_blank_lines_and_other_statements_are_ignored(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("# a comment\n"
                             "\n"
                             "   \t\n"
                             "mtllib scene.mtl\n"
                             "o thing\n"
                             "g group one\n"
                             "s 1\n"
                             "s off\n"
                             "usemtl red\n"
                             "vt 0.5 0.5\n"
                             "vp 0.1 0.2\n"
                             "\tv\t0 0 0   # trailing comment\n"
                             "  v 1 0 0\n"
                             "v 0 1 0#touching comment\n"
                             "l 1 2\n"
                             "p 1\n"
                             "cstype bezier\n"
                             "f\t1 2\t3 # a face\n"
                             "#f 1 2 3\n");
    assert_int_equal(m.n_vertices, 3);
    assert_int_equal(m.n_normals, 0);
    assert_int_equal(m.n_faces, 1);
    assert_face(&m, 0, 0, 1, 2);
    assert_int_equal(m.face_lines[0], 18);
    RS_ASSERT_VEC_NEAR(m.vertices[2], 0.0, 1.0, 0.0, 0.0);
    rs_obj_free(&m);
}

static void crlf_line_endings_and_a_missing_last_newline_are_read(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("# made on Windows\r\n"
                             "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nvn 0 0 1\r\n"
                             "\r\n"
                             "f 1//1 2//1 3//1\r\n"
                             "f 3 2 1");
    assert_int_equal(m.n_vertices, 3);
    RS_ASSERT_VEC_NEAR(m.vertices[1], 1.0, 0.0, 0.0, 0.0);
    assert_int_equal(m.n_faces, 2);
    assert_face_normals(&m, 0, 0, 0, 0);
    assert_face(&m, 1, 2, 1, 0);
    assert_int_equal(m.face_lines[0], 7);
    assert_int_equal(m.face_lines[1], 8);
    rs_obj_free(&m);
}

static void a_utf8_byte_order_mark_is_skipped(void **state)
{
    (void)state;
    rs_obj_mesh m = parse_ok("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    assert_int_equal(m.n_vertices, 3);
    rs_obj_free(&m);
}

/* rs_obj_parse reads exactly len bytes: the text need not end with a NUL, and what
 * follows in memory is not part of the last number. */
static void parse_reads_only_len_bytes(void **state)
{
    (void)state;
    const char text[] = TRIANGLE_VERTICES "v 1 1 0.25\nf 1 2 3\nf 1 2 4" "567\nthis is not OBJ";
    size_t len = strlen(TRIANGLE_VERTICES "v 1 1 0.25\nf 1 2 3\nf 1 2 4");
    rs_obj_mesh m;
    rs_error err;
    assert_true(rs_obj_parse(text, len, "t.obj", &m, &err));
    assert_int_equal(m.n_faces, 2);
    assert_face(&m, 1, 0, 1, 3);
    rs_obj_free(&m);
    /* And a number cut by len: "0.25" seen as "0.2". */
    len = strlen(TRIANGLE_VERTICES "v 1 1 0.2");
    char *copy = malloc(len);   /* no NUL and nothing after: ASan catches an overread */
    memcpy(copy, TRIANGLE_VERTICES "v 1 1 0.2", len);
    assert_false(rs_obj_parse(copy, len, "t.obj", &m, &err));
    free(copy);
    char buf[256];
    rs_error_format(&err, buf, sizeof buf);
    assert_string_equal(buf, "t.obj: no faces");
}

/* ---- malformed files ------------------------------------------------------------------- */

typedef struct bad_case {
    const char *text;
    const char *message;   /* rs_error_format's text */
} bad_case;

static const bad_case bad_cases[] = {
    /* Beyond the working range (src/range.h): a coordinate over 1e30 in magnitude. */
    {"v 0 0 0\nv 1e308 0 0\nv 0 -1e308 0\nf 1 2 3\n", "t.obj:2: coordinate 1e+308 is beyond raystep's working range (|x| <= 1e30)"},
    {TRIANGLE_VERTICES "f 1 2 0\n", "t.obj:4: face index 0 is invalid (OBJ indices start at 1)"},
    {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\nf 1 2 9\n",
     "t.obj:9: face index 9 is out of range (8 vertices so far)"},
    {TRIANGLE_VERTICES "f -1 -2 -4\n", "t.obj:4: face index -4 is out of range (3 vertices so far)"},
    {"v 0 0 0\nf 1 1 -1\nf 1 1 2\n", "t.obj:3: face index 2 is out of range (1 vertex so far)"},
    /* A face may only name vertices defined above it. */
    {TRIANGLE_VERTICES "f 1 2 4\nv 1 1 0\n", "t.obj:4: face index 4 is out of range (3 vertices so far)"},
    {TRIANGLE_VERTICES "f 1 2 99999999999999999999999\n",
     "t.obj:4: face index 99999999999999999999999 is out of range (3 vertices so far)"},
    {TRIANGLE_VERTICES "vn 0 0 1\nf 1//1 2//1 3//2\n", "t.obj:5: normal index 2 is out of range (1 normal so far)"},
    {TRIANGLE_VERTICES "vn 0 0 1\nf 1//0 2//1 3//1\n", "t.obj:5: normal index 0 is invalid (OBJ indices start at 1)"},
    {TRIANGLE_VERTICES "f 1//1 2//1 3//1\n", "t.obj:4: normal index 1 is out of range (0 normals so far)"},
    {TRIANGLE_VERTICES "vt 0 0\nf 1/1 2/2 3/1\n",
     "t.obj:5: texture index 2 is out of range (1 texture coordinate so far)"},
    {TRIANGLE_VERTICES "f 1 2\n", "t.obj:4: face has 2 corners (a face needs at least 3)"},
    {TRIANGLE_VERTICES "f\n", "t.obj:4: face has 0 corners (a face needs at least 3)"},
    {TRIANGLE_VERTICES "f 1/x/1 2 3\n",
     "t.obj:4: face corner \"1/x/1\" is malformed (expected v, v/vt, v//vn or v/vt/vn)"},
    {TRIANGLE_VERTICES "f 1/ 2 3\n",
     "t.obj:4: face corner \"1/\" is malformed (expected v, v/vt, v//vn or v/vt/vn)"},
    {TRIANGLE_VERTICES "f 1.5 2 3\n",
     "t.obj:4: face corner \"1.5\" is malformed (expected v, v/vt, v//vn or v/vt/vn)"},
    {"v 0 0 0\nv 1 0\nf 1 2 3\n", "t.obj:2: truncated line: v needs 3 coordinates"},
    {"v\n", "t.obj:1: truncated line: v needs 3 coordinates"},
    {TRIANGLE_VERTICES "vn 0 1\n", "t.obj:4: truncated line: vn needs 3 coordinates"},
    {"v 1 2 3 4 5\n", "t.obj:1: v has 5 numbers (expected x y z, x y z w or x y z r g b)"},
    {"vn 1 2 3 4\n", "t.obj:1: vn has 4 numbers (expected x y z)"},
    {"v 0 NaN 0\n", "t.obj:1: v coordinate \"NaN\" is not a finite number"},
    {"v -inf 0 0\n", "t.obj:1: v coordinate \"-inf\" is not a finite number"},
    {"vn 0 0 Infinity\n", "t.obj:1: vn coordinate \"Infinity\" is not a finite number"},
    {"v 1e999 0 0\n", "t.obj:1: v coordinate \"1e999\" is not a finite number"},
    {"v 1.0abc 0 0\n", "t.obj:1: v coordinate \"1.0abc\" is not a number"},
    {"v 0 x 0\n", "t.obj:1: v coordinate \"x\" is not a number"},
    {"v 1e 0 0\n", "t.obj:1: v coordinate \"1e\" is not a number"},
    {"v 0 0 0x1p3\n", "t.obj:1: v coordinate \"0x1p3\" is not a number"},
    {"v 0 0 1,5\n", "t.obj:1: v coordinate \"1,5\" is not a number"},
    {"v 0 0 .\n", "t.obj:1: v coordinate \".\" is not a number"},
    /* Control characters are quoted as '?': a binary file cannot garble the terminal. */
    {"v 0 0 1\x1b[2J\n", "t.obj:1: v coordinate \"1?[2J\" is not a number"},
    /* Line numbers count every line, CRLF or not, comments and blank lines too. */
    {"# c\r\n\r\nv 0 0 0\r\nv 1 0 0\r\nf 1 2 3\r\n", "t.obj:5: face index 3 is out of range (2 vertices so far)"},
    {"", "t.obj: no faces"},
    {"# nothing but a comment\n", "t.obj: no faces"},
    {TRIANGLE_VERTICES "vn 0 0 1\n", "t.obj: no faces"},
};

static void malformed_files_are_refused_with_line_and_token(void **state)
{
    (void)state;
    for (size_t k = 0; k < sizeof bad_cases / sizeof bad_cases[0]; k++) {
        rs_obj_mesh m;
        rs_error err;
        memset(&err, 0, sizeof err);
        if (rs_obj_parse(bad_cases[k].text, strlen(bad_cases[k].text), "t.obj", &m, &err))
            fail_msg("case %zu was accepted, expected \"%s\"", k, bad_cases[k].message);
        char buf[1024];
        rs_error_format(&err, buf, sizeof buf);
        if (strcmp(buf, bad_cases[k].message) != 0)
            fail_msg("case %zu: got \"%s\", expected \"%s\"", k, buf, bad_cases[k].message);
        assert_int_equal(err.status, 2);
        /* A failed parse leaves nothing to free, and freeing again is harmless. */
        assert_null(m.vertices);
        assert_null(m.faces);
        assert_int_equal(m.n_faces, 0);
        rs_obj_free(&m);
    }
}

/* A long bad token is quoted cut to 40 characters, so the message stays readable. */
static void a_long_bad_token_is_quoted_cut(void **state)
{
    (void)state;
    char text[2048];
    char word[1001];
    memset(word, '7', 1000);
    word[1000] = '\0';
    word[500] = 'x';
    snprintf(text, sizeof text, "v 0 0 %s\n", word);
    rs_obj_mesh m;
    rs_error err;
    assert_false(rs_obj_parse(text, strlen(text), "t.obj", &m, &err));
    char buf[1024];
    rs_error_format(&err, buf, sizeof buf);
    assert_string_equal(buf, "t.obj:1: v coordinate \"7777777777777777777777777777777777777777\" is not a number");
    /* A number of 1000 digits is refused as too long (strtod reads at most 500). */
    word[500] = '7';
    snprintf(text, sizeof text, "v 0 0 %s\n", word);
    assert_false(rs_obj_parse(text, strlen(text), "t.obj", &m, &err));
    rs_error_format(&err, buf, sizeof buf);
    assert_string_equal(buf, "t.obj:1: v coordinate \"7777777777777777777777777777777777777777...\" is too long "
                             "(over 500 characters)");
}

/* ---- files --------------------------------------------------------------------------- */

static void a_missing_file_fails_with_status_1(void **state)
{
    (void)state;
    rs_obj_mesh m;
    rs_error err;
    assert_false(rs_obj_load("tests/no-such-mesh.obj", &m, &err));
    assert_int_equal(err.status, 1);
    char buf[1024];
    rs_error_format(&err, buf, sizeof buf);
    assert_string_equal(buf, "tests/no-such-mesh.obj: cannot read: No such file or directory");
    rs_obj_free(&m);
    rs_obj_free(NULL);
}

/* Loads a shared mesh in place; its counts are those of SOURCES.md. */
static void check_shared_mesh(const char *name, int n_vertices, int n_faces)
{
    char path[1024];
    rs_t_shared_mesh(name, path, sizeof path);
    rs_obj_mesh m;
    rs_error err;
    if (!rs_obj_load(path, &m, &err)) {
        char buf[1024];
        rs_error_format(&err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
    assert_int_equal(m.n_vertices, n_vertices);
    assert_int_equal(m.n_faces, n_faces);
    assert_int_equal(m.n_normals, 0);
    assert_null(m.face_normals);
    for (int f = 0; f < m.n_faces; f++)
        for (int c = 0; c < 3; c++) assert_true(m.faces[f][c] >= 0 && m.faces[f][c] < m.n_vertices);
    rs_obj_free(&m);
}

static void the_stanford_bunny_loads_with_its_counts(void **state)
{
    (void)state;
    check_shared_mesh("stanford-bunny.obj", 35947, 69451);
}

static void the_ogre_loads_with_its_counts(void **state)
{
    (void)state;
    check_shared_mesh("ogre.obj", 62194, 124008);
}

static void igea_loads_with_its_counts(void **state)
{
    (void)state;
    check_shared_mesh("igea.obj", 134345, 268686);
}

/* Lesson 13's own mesh (lessons/13-triangle-mesh/make_mesh.js): a torus with a unit
 * normal per vertex, faces "f a//a b//b c//c", closed (every edge used once each way). */
static void the_lesson_13_torus_loads_with_its_vertex_normals(void **state)
{
    (void)state;
    rs_obj_mesh m;
    rs_error err;
    if (!rs_obj_load("lessons/13-triangle-mesh/torus.obj", &m, &err)) {
        char buf[1024];
        rs_error_format(&err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
    assert_int_equal(m.n_vertices, 48 * 24);
    assert_int_equal(m.n_normals, 48 * 24);
    assert_int_equal(m.n_faces, 2 * 48 * 24);
    assert_non_null(m.face_normals);
    for (int k = 0; k < m.n_normals; k++) RS_ASSERT_NEAR(rs_length(m.normals[k]), 1.0, 1e-15);
    /* Count directed edges a->b as a*n + b: each must appear once, and b->a once. */
    int n = m.n_vertices;
    unsigned char *used = calloc((size_t)n * (size_t)n, 1);
    assert_non_null(used);
    for (int f = 0; f < m.n_faces; f++)
        for (int c = 0; c < 3; c++) {
            assert_int_equal(m.face_normals[f][c], m.faces[f][c]);
            used[((size_t)m.faces[f][c] * (size_t)n) + (size_t)m.faces[f][(c + 1) % 3]]++;
        }
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++) {
            unsigned char ab = used[((size_t)a * (size_t)n) + (size_t)b], ba = used[((size_t)b * (size_t)n) + (size_t)a];
            if (ab > 1 || ab != ba) fail_msg("edge %d-%d is used %d times one way and %d the other", a, b, ab, ba);
        }
    free(used);
    rs_obj_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(vertex_coordinates_are_read_exactly),
        cmocka_unit_test(coordinates_match_strtod_on_random_numbers),
        cmocka_unit_test(vertex_w_and_vertex_colours_are_accepted_and_dropped),
        cmocka_unit_test(normals_are_kept_as_given_not_normalised),
        cmocka_unit_test(positive_indices_count_from_one),
        cmocka_unit_test(negative_indices_count_back_from_the_newest_vertex_so_far),
        cmocka_unit_test(quad_and_pentagon_are_fan_triangulated_from_the_first_corner),
        cmocka_unit_test(all_four_corner_forms_are_read),
        cmocka_unit_test(corners_without_normals_get_minus_one),
        cmocka_unit_test(face_normals_stay_null_when_no_face_names_a_normal),
        cmocka_unit_test(degenerate_faces_are_kept),
        cmocka_unit_test(comments_blank_lines_and_other_statements_are_ignored),
        cmocka_unit_test(crlf_line_endings_and_a_missing_last_newline_are_read),
        cmocka_unit_test(a_utf8_byte_order_mark_is_skipped),
        cmocka_unit_test(parse_reads_only_len_bytes),
        cmocka_unit_test(malformed_files_are_refused_with_line_and_token),
        cmocka_unit_test(a_long_bad_token_is_quoted_cut),
        cmocka_unit_test(a_missing_file_fails_with_status_1),
        cmocka_unit_test(the_stanford_bunny_loads_with_its_counts),
        cmocka_unit_test(the_ogre_loads_with_its_counts),
        cmocka_unit_test(igea_loads_with_its_counts),
        cmocka_unit_test(the_lesson_13_torus_loads_with_its_vertex_normals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
