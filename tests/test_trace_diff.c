/* test_trace_diff.c: `raystep diff`'s alignment (src/trace_diff.c), on traces written
 * here by hand (the expected rows worked out below each) and on the lesson's own pair. */
#include "test_util.h"

#include <cJSON.h>
#include <unistd.h>

#include "../src/trace_diff.h"

/* The steps of a brute-force run: the camera ray, the primary ray, a sphere (object 0,
 * prim 0) hit at t = 5 and a triangle (object 1, prim 1) missed, then the pixel. */
static const char *const LIST_TRACE =
    "{\"format\":\"raystep-trace\",\"version\":1,\"accel\":\"list\","
    "\"methods\":{\"sphere\":\"algebraic\",\"triangle\":\"edges\"},"
    "\"hit\":{\"object\":0,\"prim\":0,\"t\":5},\"steps\":["
    "{\"id\":0,\"parent\":null,\"kind\":\"camera.ray\",\"i\":1,\"j\":2},"
    "{\"id\":1,\"parent\":null,\"kind\":\"scene.intersect\",\"purpose\":\"primary\",\"accel\":\"list\",\"t\":5},"
    "{\"id\":2,\"parent\":1,\"kind\":\"sphere.algebraic\",\"object\":0,\"hit\":true,\"t\":5},"
    "{\"id\":3,\"parent\":1,\"kind\":\"scene.closest\",\"object\":0,\"prim\":0,\"t\":5,\"min_t\":5},"
    "{\"id\":4,\"parent\":1,\"kind\":\"triangle.edges\",\"object\":1,\"hit\":false},"
    "{\"id\":5,\"parent\":1,\"kind\":\"scene.closest\",\"object\":1,\"prim\":1,\"t\":null,\"min_t\":5},"
    "{\"id\":6,\"parent\":null,\"kind\":\"pixel\",\"source\":\"shade\"}]}";

/* The same ray through a BVH: node 0, the triangle first, node 2, then the sphere. */
static const char *const BVH_TRACE =
    "{\"format\":\"raystep-trace\",\"version\":1,\"accel\":\"bvh\","
    "\"methods\":{\"sphere\":\"algebraic\",\"triangle\":\"edges\"},"
    "\"hit\":{\"object\":0,\"prim\":0,\"t\":5},\"steps\":["
    "{\"id\":0,\"parent\":null,\"kind\":\"camera.ray\",\"i\":1,\"j\":2},"
    "{\"id\":1,\"parent\":null,\"kind\":\"scene.intersect\",\"purpose\":\"primary\",\"accel\":\"bvh\",\"t\":5},"
    "{\"id\":2,\"parent\":1,\"kind\":\"bvh.node\",\"node\":0},"
    "{\"id\":3,\"parent\":2,\"kind\":\"triangle.edges\",\"object\":1,\"hit\":false},"
    "{\"id\":4,\"parent\":2,\"kind\":\"scene.closest\",\"object\":1,\"prim\":1,\"t\":null,\"min_t\":\"inf\"},"
    "{\"id\":5,\"parent\":1,\"kind\":\"bvh.node\",\"node\":2},"
    "{\"id\":6,\"parent\":5,\"kind\":\"sphere.algebraic\",\"object\":0,\"hit\":true,\"t\":5},"
    "{\"id\":7,\"parent\":5,\"kind\":\"scene.closest\",\"object\":0,\"prim\":0,\"t\":5,\"min_t\":5},"
    "{\"id\":8,\"parent\":null,\"kind\":\"pixel\",\"source\":\"shade\"}]}";

static cJSON *parse(const char *text)
{
    cJSON *doc = cJSON_Parse(text);
    assert_non_null(doc);
    return doc;
}

static void diff_of(rs_diff *d, cJSON *a, cJSON *b)
{
    rs_diff_side sa, sb;
    rs_error err = {0};
    assert_true(rs_diff_side_from_doc(&sa, a, NULL, "A", &err));
    assert_true(rs_diff_side_from_doc(&sb, b, NULL, "B", &err));
    assert_true(rs_diff_compute(d, &sa, &sb, &err));
}

static void assert_row(const rs_diff *d, int r, int a, int b)
{
    assert_true(r < d->nrows);
    if (d->rows[r].a != a || d->rows[r].b != b)
        fail_msg("row %d is (%d, %d), expected (%d, %d)", r, d->rows[r].a, d->rows[r].b, a, b);
}

/* Worked by hand: list's units are camera 0, intersect 1, sphere 2(+3), triangle 4(+5),
 * pixel 6; the BVH's camera 0, intersect 1, node 2, triangle 3(+4), node 5, sphere 6(+7),
 * pixel 8. Rows follow list's order; the BVH's nodes land before its next matched step
 * (both before the sphere, the triangle having come earlier), and the triangle row comes
 * after the sphere's because list tests it later. */
static void list_against_bvh_aligns_by_primitive(void **state)
{
    (void)state;
    cJSON *a = parse(LIST_TRACE), *b = parse(BVH_TRACE);
    rs_diff d;
    diff_of(&d, a, b);
    assert_int_equal(d.nrows, 7);
    assert_row(&d, 0, 0, 0);
    assert_row(&d, 1, 1, 1);
    assert_row(&d, 2, -1, 2);
    assert_row(&d, 3, -1, 5);
    assert_row(&d, 4, 2, 6);
    assert_row(&d, 5, 4, 3);
    assert_row(&d, 6, 6, 8);
    assert_int_equal(d.rows[4].a_closest, 3);
    assert_int_equal(d.rows[4].b_closest, 7);
    assert_int_equal(d.matched, 5);
    assert_int_equal(d.only_a, 0);
    assert_int_equal(d.only_b, 2);
    /* The primary rays differ in "accel"; the triangle's closest in min_t (5 against
     * "inf": the BVH tested it first); the sphere's test and closest are equal. */
    assert_false(d.rows[1].same);
    assert_false(d.rows[5].same);
    assert_true(d.rows[4].same);
    assert_true(d.rows[0].same);
    assert_int_equal(d.differing, 2);
    assert_true(d.same_hit);
    rs_diff_free(&d);
    cJSON_Delete(a);
    cJSON_Delete(b);
}

/* A primitive tested twice on one side (once per grid cell it spans) matches once; the
 * second test is that side's alone. */
static void a_repeated_test_matches_once(void **state)
{
    (void)state;
    cJSON *a = parse(LIST_TRACE), *b = parse(LIST_TRACE);
    cJSON *steps = cJSON_GetObjectItem(b, "steps");
    cJSON *pixel = cJSON_DetachItemFromArray(steps, 6);
    cJSON_AddItemToArray(steps, cJSON_Duplicate(cJSON_GetArrayItem(steps, 4), 1));
    cJSON_AddItemToArray(steps, cJSON_Duplicate(cJSON_GetArrayItem(steps, 5), 1));
    cJSON_AddItemToArray(steps, pixel);
    assert_int_equal(cJSON_GetArraySize(steps), 9);
    rs_diff d;
    diff_of(&d, a, b);
    assert_int_equal(d.matched, 5);
    assert_int_equal(d.only_b, 1);
    assert_int_equal(d.differing, 0);
    assert_row(&d, 4, -1, 6); /* the repeat, just before the pixel it precedes */
    assert_row(&d, 5, 6, 8);
    rs_diff_free(&d);
    cJSON_Delete(a);
    cJSON_Delete(b);
}

/* Numbers compare bit for bit: t = 5 against the next double up differs (cJSON_Compare
 * would call them equal), and so does a different hit. */
static void numbers_differ_by_one_ulp_and_hits_differ(void **state)
{
    (void)state;
    cJSON *a = parse(LIST_TRACE), *b = parse(LIST_TRACE);
    cJSON *sphere = cJSON_GetArrayItem(cJSON_GetObjectItem(b, "steps"), 2);
    cJSON_SetNumberValue(cJSON_GetObjectItem(sphere, "t"), nextafter(5.0, 6.0));
    cJSON_SetNumberValue(cJSON_GetObjectItem(cJSON_GetObjectItem(b, "hit"), "t"), nextafter(5.0, 6.0));
    rs_diff d;
    diff_of(&d, a, b);
    assert_int_equal(d.matched, 5);
    assert_int_equal(d.differing, 1);
    assert_false(d.rows[2].same);
    assert_false(d.same_hit);
    rs_diff_free(&d);
    cJSON_Delete(a);
    cJSON_Delete(b);
}

/* An `--accel all` document: each side is one run's steps, from its accel.run step to the
 * next run's; its hit is the run's. */
static void runs_of_an_all_accelerators_trace(void **state)
{
    (void)state;
    cJSON *doc = parse("{\"format\":\"raystep-trace\",\"accel\":\"all\",\"steps\":["
                       "{\"id\":0,\"kind\":\"accel.run\",\"accel\":\"list\",\"object\":0,\"prim\":4,\"t\":2},"
                       "{\"id\":1,\"kind\":\"camera.ray\"},"
                       "{\"id\":2,\"kind\":\"accel.run\",\"accel\":\"bvh\",\"object\":null,\"prim\":null,\"t\":null},"
                       "{\"id\":3,\"kind\":\"camera.ray\"},{\"id\":4,\"kind\":\"bvh.node\",\"node\":0}],"
                       "\"runs\":[{\"accel\":\"list\",\"step\":0},{\"accel\":\"bvh\",\"step\":2}]}");
    rs_diff_side s;
    rs_error err = {0};
    assert_true(rs_diff_side_from_doc(&s, doc, "list", "X#list", &err));
    assert_int_equal(s.begin, 0);
    assert_int_equal(s.end, 2);
    assert_true(s.hit);
    assert_int_equal(s.prim, 4);
    assert_true(rs_diff_side_from_doc(&s, doc, "bvh", "X#bvh", &err));
    assert_int_equal(s.begin, 2);
    assert_int_equal(s.end, 5);
    assert_false(s.hit);
    assert_false(rs_diff_side_from_doc(&s, doc, "grid", "X#grid", &err));
    assert_int_equal(err.status, 2);
    assert_non_null(strstr(err.msg, "its runs: list, bvh"));
    assert_false(rs_diff_side_from_doc(&s, doc, NULL, "X", &err));
    assert_non_null(strstr(err.msg, "FILE#bvh"));
    cJSON_Delete(doc);
}

static void write_file(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fputs(text, fp);
    fclose(fp);
}

/* The command's statuses: 0 for the same hit, 1 for different hits, 2 with a located
 * message for a file that is not a trace. */
static void files_exit_statuses_and_messages(void **state)
{
    (void)state;
    char dir[] = "/tmp/rs-diff-XXXXXX", a[64], b[64], bad[64], other[64];
    assert_non_null(mkdtemp(dir));
    snprintf(a, sizeof a, "%s/a.json", dir);
    snprintf(b, sizeof b, "%s/b.json", dir);
    snprintf(bad, sizeof bad, "%s/bad.json", dir);
    snprintf(other, sizeof other, "%s/other.json", dir);
    write_file(a, LIST_TRACE);
    write_file(b, BVH_TRACE);
    write_file(bad, "{\n  \"steps\": [\n    1,,\n");
    write_file(other, "{\"name\": \"raystep\", \"version\": \"1.0.0\"}");
    FILE *out = tmpfile();
    rs_error err = {0};
    assert_int_equal(rs_trace_diff_files(a, b, false, false, out, &err), 0);
    assert_int_equal(rs_trace_diff_files(a, b, true, false, out, &err), 0);
    cJSON *moved = parse(BVH_TRACE);
    cJSON_SetNumberValue(cJSON_GetObjectItem(cJSON_GetObjectItem(moved, "hit"), "prim"), 1);
    char *text = cJSON_Print(moved);
    write_file(b, text);
    free(text);
    cJSON_Delete(moved);
    assert_int_equal(rs_trace_diff_files(a, b, false, false, out, &err), 1);
    assert_int_equal(rs_trace_diff_files(a, bad, false, false, out, &err), 2);
    assert_string_equal(err.file, bad);
    assert_int_equal(err.line, 3);
    assert_int_equal(rs_trace_diff_files(other, a, false, false, out, &err), 2);
    assert_non_null(strstr(err.msg, "not a raystep trace"));
    assert_non_null(strstr(err.msg, "raystep trace SCENE.json --pixel I,J"));
    fclose(out);
    unlink(a);
    unlink(b);
    unlink(bad);
    unlink(other);
    rmdir(dir);
}

/* Lesson 04's pair (the same pixel, geometric against algebraic): both test every object
 * once in list order, so every test aligns, kinds differ, and both end on the same hit. */
static void lesson_04_methods_align_test_for_test(void **state)
{
    (void)state;
    FILE *out = tmpfile();
    rs_error err = {0};
    assert_int_equal(rs_trace_diff_files("traces/04-sphere-geometric.inside-the-dome.json",
                                         "traces/04-sphere-geometric.dome-algebraic.json", true, false, out, &err),
                     0);
    rewind(out);
    char *text = calloc(1 << 22, 1);
    assert_non_null(text);
    size_t n = fread(text, 1, (1 << 22) - 1, out);
    fclose(out);
    text[n] = '\0';
    cJSON *doc = parse(text);
    free(text);
    const cJSON *counts = cJSON_GetObjectItem(doc, "counts");
    assert_int_equal(cJSON_GetObjectItem(counts, "only_a")->valueint, 0);
    assert_int_equal(cJSON_GetObjectItem(counts, "only_b")->valueint, 0);
    assert_true(cJSON_IsTrue(cJSON_GetObjectItem(doc, "same_hit")));
    int spheres = 0;
    const cJSON *row;
    cJSON_ArrayForEach(row, cJSON_GetObjectItem(doc, "rows"))
    {
        const cJSON *differs = cJSON_GetObjectItem(row, "differs");
        if (differs == NULL || !cJSON_IsString(cJSON_GetArrayItem(differs, 0)))
            continue;
        if (strcmp(cJSON_GetArrayItem(differs, 0)->valuestring, "kind") == 0) {
            spheres++; /* geometric's t_ca only in A, algebraic's discriminant only in B */
            const cJSON *only_a = cJSON_GetObjectItem(row, "only_a"), *only_b = cJSON_GetObjectItem(row, "only_b");
            bool t_ca = false, discriminant = false;
            const cJSON *f;
            cJSON_ArrayForEach(f, only_a) t_ca |= strcmp(f->valuestring, "t_ca") == 0;
            cJSON_ArrayForEach(f, only_b) discriminant |= strcmp(f->valuestring, "discriminant") == 0;
            assert_true(t_ca && discriminant);
        }
    }
    assert_true(spheres >= 4); /* the lesson's dome and three balls, primary ray at least */
    cJSON_Delete(doc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(list_against_bvh_aligns_by_primitive),
        cmocka_unit_test(a_repeated_test_matches_once),
        cmocka_unit_test(numbers_differ_by_one_ulp_and_hits_differ),
        cmocka_unit_test(runs_of_an_all_accelerators_trace),
        cmocka_unit_test(files_exit_statuses_and_messages),
        cmocka_unit_test(lesson_04_methods_align_test_for_test),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
