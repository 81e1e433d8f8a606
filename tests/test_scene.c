/* test_scene.c: loading and validating scene files (src/scene.c).
 * Lesson: every lecture example starts from a scene; a bad one must say exactly where. */
#include "test_util.h"
#include "../src/scene.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A valid camera, so a case can break one thing at a time. */
#define CAM "\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]}"
#define SPHERE "{\"type\": \"sphere\", \"center\": [0, 0, -5], \"radius\": 1}"
#define SCENE(objects) "{" CAM ", \"objects\": [" objects "]}"
#define CAMERA(fields) "{\"camera\": {" fields "}, \"objects\": []}"
#define WITH(extra) "{" CAM ", " extra ", \"objects\": []}"
#define LONG64 "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"

typedef struct bad_scene {
    const char *json;
    const char *message;   /* exactly what rs_error_format gives */
} bad_scene;

static const bad_scene bad_scenes[] = {
    /* JSON syntax errors: FILE:LINE:COL, quoting the text at fault. */
    {"{\n  \"camera\": {\n    \"eye\": [0, 0, 0,]\n  }\n}", "bad.json:3:21: JSON syntax error near ']'"},
    {"{\n  \"objects\": [],\n}", "bad.json:3:1: JSON syntax error near '}'"},
    {"{\n  \"a\": 1\n  \"b\": 2\n}", "bad.json:3:3: JSON syntax error near '\"b\": 2'"},
    {"{\n  \"objects\": [\n    {\"type\": \"sphere\n", "bad.json:3:14: JSON syntax error: unterminated string"},
    {"{\"camera\": tru}", "bad.json:1:12: JSON syntax error near 'tru}'"},
    {"{\"objects\": [", "bad.json:1:14: JSON syntax error: unexpected end of input"},
    {"{}\n}", "bad.json:2:1: JSON syntax error near '}'"},
    {"{'camera': 1}", "bad.json:1:2: JSON syntax error near ''camera': '"},
    {"{\n\t\"objects\": [1, 2 3]\n}", "bad.json:2:19: JSON syntax error near '3]'"},
    {"{\"name\": \"caf\xc3\xa9\" x}", "bad.json:1:17: JSON syntax error near 'x}'"},
    /* The quoted text is printable: invalid UTF-8 shows as '?', a character is never split. */
    {"{\"a\": 1 \xff}", "bad.json:1:9: JSON syntax error near '?}'"},
    {"{\"x\": 1 \"\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\"}",
     "bad.json:1:9: JSON syntax error near '\"\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9'"},
    /* Not a scene at all. */
    {"", "bad.json: empty file (expected a JSON object)"},
    {"  \n\t ", "bad.json: empty file (expected a JSON object)"},
    {"[1, 2, 3]", "bad.json: the top level must be an object, got an array"},
    {"\"scene\"", "bad.json: the top level must be an object, got a string"},
    /* Required sections, wrong types. */
    {"{\"objects\": []}", "bad.json: camera: missing required field"},
    {"{\"camera\": 3, \"objects\": []}", "bad.json: camera: expected an object, got a number"},
    {"{" CAM "}", "bad.json: objects: missing required field"},
    {"{" CAM ", \"objects\": {}}", "bad.json: objects: expected an array, got an object"},
    {WITH("\"lights\": 3"), "bad.json: lights: expected an array, got a number"},
    {WITH("\"materials\": []"), "bad.json: materials: expected an object, got an array"},
    {WITH("\"image\": null"), "bad.json: image: expected an object, got null"},
    {SCENE("7"), "bad.json: objects[0]: expected an object, got a number"},
    /* Camera. */
    {CAMERA("\"eye\": [0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]"),
     "bad.json: camera.eye: expected an array of 3 numbers, got 2 elements"},
    {CAMERA("\"eye\": 5, \"towards\": [0, 0, -1], \"up\": [0, 1, 0]"),
     "bad.json: camera.eye: expected an array of 3 numbers, got a number"},
    {CAMERA("\"eye\": [0, \"1\", 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]"),
     "bad.json: camera.eye[1]: expected a number, got a string"},
    {CAMERA("\"eye\": [1e999, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]"),
     "bad.json: camera.eye[0]: must be finite"},
    {CAMERA("\"towards\": [0, 0, -1], \"up\": [0, 1, 0]"), "bad.json: camera.eye: missing required field"},
    {CAMERA("\"eye\": [0, 0, 0], \"towards\": [0, 0, 0], \"up\": [0, 1, 0]"),
     "bad.json: camera.towards: must not be the zero vector"},
    {CAMERA("\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 0, 2]"),
     "bad.json: camera.up: must not be parallel to camera.towards"},
    {CAMERA("\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0], \"half_angle\": 0"),
     "bad.json: camera.half_angle: must be between 0 and 90 degrees (both excluded), got 0"},
    {CAMERA("\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0], \"half_angle\": 90"),
     "bad.json: camera.half_angle: must be between 0 and 90 degrees (both excluded), got 90"},
    {CAMERA("\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0], \"distance\": 0"),
     "bad.json: camera.distance: must be positive, got 0"},
    /* Image. */
    {WITH("\"image\": {\"width\": 0, \"height\": 240}"), "bad.json: image.width: must be at least 1, got 0"},
    {WITH("\"image\": {\"width\": 320.5, \"height\": 240}"),
     "bad.json: image.width: must be an integer, got 320.5"},
    {WITH("\"image\": {\"width\": \"320\", \"height\": 240}"),
     "bad.json: image.width: expected a number, got a string"},
    {WITH("\"image\": {\"width\": 320}"), "bad.json: image.height: missing required field"},
    {WITH("\"image\": {\"width\": 20000, \"height\": 10}"), "bad.json: image.width: must be at most 16384, got 20000"},
    {WITH("\"image\": {\"width\": 10000, \"height\": 10000}"),
     "bad.json: image: 10000x10000 is 100000000 pixels, more than the limit of 67108864"},
    /* Colours. */
    {WITH("\"background\": [0, 0, 2]"), "bad.json: background[2]: must be in [0, 1], got 2"},
    {WITH("\"ambient\": true"), "bad.json: ambient: expected an array of 3 numbers, got true"},
    /* Objects. */
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": \"1\"}"),
     "bad.json: objects[0].radius: expected a number, got a string"},
    {SCENE(SPHERE ", {\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": -1}"),
     "bad.json: objects[1].radius: must be positive, got -1"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 0}"),
     "bad.json: objects[0].radius: must be positive, got 0"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1e999}"),
     "bad.json: objects[0].radius: must be finite"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": null}"),
     "bad.json: objects[0].radius: expected a number, got null"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, -1e999], \"radius\": 1}"),
     "bad.json: objects[0].center[2]: must be finite"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0]}"), "bad.json: objects[0].radius: missing required field"},
    {SCENE("{\"type\": \"plane\", \"normal\": [0, 0, 0], \"d\": 1}"),
     "bad.json: objects[0].normal: must not be the zero vector"},
    {SCENE("{\"type\": \"plane\", \"normal\": [0, 1, 0]}"), "bad.json: objects[0].d: missing required field"},
    {SCENE("{\"type\": \"triangle\", \"vertices\": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}"),
     "bad.json: objects[0].vertices: degenerate triangle (its vertices are collinear)"},
    {SCENE("{\"type\": \"triangle\", \"vertices\": [[0, 0, 0], [1, 0, 0]]}"),
     "bad.json: objects[0].vertices: expected an array of 3 vertices, got 2 elements"},
    {SCENE("{\"type\": \"triangle\", \"vertices\": [[0, 0, 0], [1, 0, 0], [0, 1]]}"),
     "bad.json: objects[0].vertices[2]: expected an array of 3 numbers, got 2 elements"},
    {SCENE("{\"type\": \"torus\"}"),
     "bad.json: objects[0].type: unknown object type \"torus\" (expected sphere, plane, triangle, box, cylinder, "
     "cone, ellipsoid, polygon, disc or mesh)"},
    {SCENE("{\"type\": \"tor\\nus\xff\"}"),
     "bad.json: objects[0].type: unknown object type \"tor?us?\" (expected sphere, plane, triangle, box, cylinder, "
     "cone, ellipsoid, polygon, disc or mesh)"},
    /* Meshes: the file must be readable (relative to the scene file), the transform sane. */
    {SCENE("{\"type\": \"mesh\", \"file\": \"bunny.obj\"}"),
     "bad.json: objects[0].file: cannot read mesh \"bunny.obj\": No such file or directory"},
    {SCENE("{\"type\": \"mesh\"}"), "bad.json: objects[0].file: missing required field"},
    {SCENE("{\"type\": \"mesh\", \"file\": 3}"), "bad.json: objects[0].file: expected a string, got a number"},
    {SCENE("{\"type\": \"mesh\", \"file\": \"x.obj\", \"transform\": {\"scale\": 0}}"),
     "bad.json: objects[0].transform.scale: must not be zero (the mesh would collapse flat)"},
    {SCENE("{\"type\": \"mesh\", \"file\": \"x.obj\", \"transform\": {\"scale\": \"big\"}}"),
     "bad.json: objects[0].transform.scale: expected a number or an array of 3 numbers, got a string"},
    {SCENE("{\"type\": \"mesh\", \"file\": \"x.obj\", \"transform\": {\"rotate\": [0, 90]}}"),
     "bad.json: objects[0].transform.rotate: expected an array of 3 numbers, got 2 elements"},
    {SCENE("{\"type\": \"mesh\", \"file\": \"x.obj\", \"transform\": [1, 2, 3]}"),
     "bad.json: objects[0].transform: expected an object, got an array"},
    /* Box: min < max on every axis. */
    {SCENE("{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 0, 1]}"),
     "bad.json: objects[0].max[1]: must be greater than min[1] = 0, got 0"},
    {SCENE("{\"type\": \"box\", \"min\": [0, 0, 2], \"max\": [1, 1, 1.5]}"),
     "bad.json: objects[0].max[2]: must be greater than min[2] = 2, got 1.5"},
    {SCENE("{\"type\": \"box\", \"min\": [0, 0, 0]}"), "bad.json: objects[0].max: missing required field"},
    {SCENE("{\"type\": \"box\", \"min\": [0, 0, 1e999], \"max\": [1, 1, 1]}"),
     "bad.json: objects[0].min[2]: must be finite"},
    /* Cylinder and cone: positive radius and height, a non-zero axis. */
    {SCENE("{\"type\": \"cylinder\", \"base\": [0, 0, 0], \"axis\": [0, 1, 0], \"radius\": -1, \"height\": 2}"),
     "bad.json: objects[0].radius: must be positive, got -1"},
    {SCENE("{\"type\": \"cylinder\", \"base\": [0, 0, 0], \"axis\": [0, 0, 0], \"radius\": 1, \"height\": 2}"),
     "bad.json: objects[0].axis: must not be the zero vector"},
    {SCENE("{\"type\": \"cylinder\", \"axis\": [0, 1, 0], \"radius\": 1, \"height\": 2}"),
     "bad.json: objects[0].base: missing required field"},
    {SCENE("{\"type\": \"cylinder\", \"base\": [0, 0, 0], \"axis\": [0, 1, 0], \"radius\": 1, \"height\": \"2\"}"),
     "bad.json: objects[0].height: expected a number, got a string"},
    {SCENE("{\"type\": \"cone\", \"base\": [0, 0, 0], \"axis\": [0, 1, 0], \"radius\": 1, \"height\": 0}"),
     "bad.json: objects[0].height: must be positive, got 0"},
    {SCENE("{\"type\": \"cone\", \"base\": [0, 0, 0], \"axis\": [0, 1, 0], \"height\": 1}"),
     "bad.json: objects[0].radius: missing required field"},
    /* The working range (src/range.h): |numbers| up to 1e30, sizes down to 1e-30. */
    {SCENE("{\"type\": \"cone\", \"base\": [0, 1e308, 0], \"axis\": [0, 1, 0], \"radius\": 1, \"height\": 1e308}"),
     "bad.json: objects[0].base[1]: 1e+308 is beyond raystep's working range (|x| <= 1e30)"},
    {SCENE("{\"type\": \"cone\", \"base\": [1e30, 0, 0], \"axis\": [0, 1, 0], \"radius\": 1e308, \"height\": 1e30}"),
     "bad.json: objects[0].radius: 1e+308 is beyond raystep's working range (|x| <= 1e30)"},
    {SCENE("{\"type\": \"box\", \"min\": [-1e308, -1e308, -1e308], \"max\": [1e308, 1e308, 1e308]}"),
     "bad.json: objects[0].min[0]: -1e+308 is beyond raystep's working range (|x| <= 1e30)"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 5e-324}"),
     "bad.json: objects[0].radius: 4.94065645841247e-324 is below raystep's working range (at least 1e-30)"},
    {SCENE("{\"type\": \"cylinder\", \"base\": [0, 0, 0], \"axis\": [0, 1, 0], \"radius\": 1, \"height\": 1e-31}"),
     "bad.json: objects[0].height: 1e-31 is below raystep's working range (at least 1e-30)"},
    {SCENE("{\"type\": \"ellipsoid\", \"center\": [0, 0, 0], \"radii\": [1, 1e-31, 1]}"),
     "bad.json: objects[0].radii[1]: 1e-31 is below raystep's working range (at least 1e-30)"},
    {SCENE("{\"type\": \"plane\", \"normal\": [1e-20, 0, 0], \"d\": 1e20}"),
     "bad.json: objects[0].d: d / |normal| = 1e+40 is beyond raystep's working range (|x| <= 1e30)"},
    {SCENE("{\"type\": \"triangle\", \"vertices\": [[0, 0, 0], [2e77, 0, 0], [0, 2e77, 0]]}"),
     "bad.json: objects[0].vertices[1][0]: 2e+77 is beyond raystep's working range (|x| <= 1e30)"},
    {CAMERA("\"eye\": [0, 0, 1e31], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]"),
     "bad.json: camera.eye[2]: 1e+31 is beyond raystep's working range (|x| <= 1e30)"},
    {WITH("\"lights\": [{\"type\": \"point\", \"position\": [-1e300, 0, 0]}]"),
     "bad.json: lights[0].position[0]: -1e+300 is beyond raystep's working range (|x| <= 1e30)"},
    /* Ellipsoid: three positive radii. */
    {SCENE("{\"type\": \"ellipsoid\", \"center\": [0, 0, 0], \"radii\": [1, 2, -0.5]}"),
     "bad.json: objects[0].radii[2]: must be positive, got -0.5"},
    {SCENE("{\"type\": \"ellipsoid\", \"center\": [0, 0, 0], \"radii\": [1, 2]}"),
     "bad.json: objects[0].radii: expected an array of 3 numbers, got 2 elements"},
    /* Polygon: at least 3 vertices, planar, not degenerate, not self-intersecting. */
    {SCENE("{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [1, 0, 0]]}"),
     "bad.json: objects[0].vertices: expected an array of at least 3 vertices, got 2 elements"},
    {SCENE("{\"type\": \"polygon\", \"vertices\": {}}"),
     "bad.json: objects[0].vertices: expected an array of at least 3 vertices, got an object"},
    {SCENE("{\"type\": \"polygon\"}"), "bad.json: objects[0].vertices: missing required field"},
    {SCENE("{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1]]}"),
     "bad.json: objects[0].vertices[3]: expected an array of 3 numbers, got 2 elements"},
    {SCENE("{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]]}"),
     "bad.json: objects[0].vertices[3]: not planar: this vertex is 0.447 off the polygon's plane (at most 1.5e-09, "
     "1e-9 \xc3\x97 its size)"},
    {SCENE("{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [1, 1, 0], [1, 0, 0], [0, 1, 0]]}"),
     "bad.json: objects[0].vertices: self-intersecting polygon: edge vertices[0]-vertices[1] meets edge "
     "vertices[2]-vertices[3]"},
    {SCENE("{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 3, 3]]}"),
     "bad.json: objects[0].vertices: degenerate polygon (its vertices are collinear: zero area)"},
    {SCENE("{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0]]}"),
     "bad.json: objects[0].vertices[2]: repeats vertices[1] (a zero-length edge)"},
    {SCENE("{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [2, 0, 0], [2, 2, 0], [1, 0, 0], [0, 2, 0]]}"),
     "bad.json: objects[0].vertices: self-intersecting polygon: edge vertices[0]-vertices[1] meets edge "
     "vertices[2]-vertices[3]"},
    {SCENE("{\"center\": [0, 0, 0], \"radius\": 1}"), "bad.json: objects[0].type: missing required field"},
    {SCENE("{\"type\": true}"), "bad.json: objects[0].type: expected a string, got true"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"material\": \"steel\"}"),
     "bad.json: objects[0].material: unknown material \"steel\""},
    {"{" CAM ", \"materials\": {\"steel\": {}}, \"objects\": ["
     "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"material\": \"stel\"}]}",
     "bad.json: objects[0].material: unknown material \"stel\" (did you mean \"steel\"?)"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"material\": 3}"),
     "bad.json: objects[0].material: expected a string, got a number"},
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"name\": \"" LONG64 "\"}"),
     "bad.json: objects[0].name: must be at most 63 characters, got 64"},
    /* Lights. */
    {WITH("\"lights\": [{\"type\": \"spot\", \"position\": [0, 0, 0]}]"),
     "bad.json: lights[0].type: unknown light type \"spot\" (expected point or directional)"},
    {WITH("\"lights\": [{\"type\": \"directional\", \"direction\": [0, 0, 0]}]"),
     "bad.json: lights[0].direction: must not be the zero vector"},
    {WITH("\"lights\": [{\"type\": \"point\"}]"), "bad.json: lights[0].position: missing required field"},
    {WITH("\"lights\": [{\"type\": \"point\", \"position\": [0, 0, 0]}, "
          "{\"type\": \"point\", \"position\": [0, 0, 0], \"color\": [-1, 0, 0]}]"),
     "bad.json: lights[1].color[0]: must be at least 0, got -1"},
    /* Materials. */
    {WITH("\"materials\": {\"red\": {\"diffuse\": [0.5, 1.5, 0]}}"),
     "bad.json: materials.red.diffuse[1]: must be in [0, 1], got 1.5"},
    {WITH("\"materials\": {\"red\": {\"shininess\": -2}}"),
     "bad.json: materials.red.shininess: must be at least 0, got -2"},
    {WITH("\"materials\": {\"red\": 1}"), "bad.json: materials.red: expected an object, got a number"},
    {WITH("\"materials\": {\"" LONG64 "\": {}}"),
     "bad.json: materials: name \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...\" is longer than 63 characters"},
    /* Duplicate keys. */
    {SCENE("{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"radius\": 2}"),
     "bad.json: objects[0].radius: duplicate key"},
    {"{" CAM ", \"objects\": [], \"objects\": []}", "bad.json: objects: duplicate key"},
    {WITH("\"materials\": {\"red\": {}, \"blue\": {}, \"red\": {}}"), "bad.json: materials.red: duplicate key"},
};

static void every_bad_scene_gives_its_exact_message_and_status_2(void **state)
{
    (void)state;
    int failures = 0;
    for (size_t k = 0; k < sizeof bad_scenes / sizeof bad_scenes[0]; k++) {
        rs_error err;
        memset(&err, 0, sizeof err);
        rs_scene *scene = rs_scene_parse(bad_scenes[k].json, "bad.json", NULL, &err);
        char buf[1024];
        rs_error_format(&err, buf, sizeof buf);
        if (scene != NULL || err.status != 2 || strcmp(buf, bad_scenes[k].message) != 0) {
            print_error("case %zu: %s\n  got      [%d] %s\n  expected [2] %s\n", k, bad_scenes[k].json,
                        err.status, scene != NULL ? "(loaded)" : buf, bad_scenes[k].message);
            failures++;
        }
        rs_scene_destroy(scene);
    }
    assert_int_equal(failures, 0);
}

static void syntax_errors_carry_line_and_column_and_no_path(void **state)
{
    (void)state;
    rs_error err;
    assert_null(rs_scene_parse("{\n\n   \"objects\" [] }", "bad.json", NULL, &err));
    assert_int_equal(err.status, 2);
    assert_int_equal(err.line, 3);
    assert_int_equal(err.col, 14);
    assert_string_equal(err.path, "");
}

/* ---- good scenes ------------------------------------------------------------------- */

static rs_scene *parse_ok(const char *json)
{
    rs_error err;
    memset(&err, 0, sizeof err);
    rs_scene *scene = rs_scene_parse(json, "good.json", NULL, &err);
    if (scene == NULL) {
        char buf[1024];
        rs_error_format(&err, buf, sizeof buf);
        fail_msg("expected the scene to load, got: %s", buf);
    }
    return scene;
}

static void a_minimal_scene_gets_every_default(void **state)
{
    (void)state;
    rs_scene *s = parse_ok("{" CAM ", \"objects\": []}");
    assert_string_equal(s->file, "good.json");
    assert_int_equal(s->width, 320);
    assert_int_equal(s->height, 240);
    RS_ASSERT_VEC_NEAR(s->background, 0, 0, 0, 0);
    RS_ASSERT_VEC_NEAR(s->ambient, 0.1, 0.1, 0.1, 0);
    RS_ASSERT_NEAR(s->camera.half_angle, 30, 0);
    RS_ASSERT_NEAR(s->camera.distance, 1, 0);
    assert_int_equal(s->n_lights, 0);
    assert_int_equal(s->n_objects, 0);
    assert_int_equal(s->n_prims, 0);
    assert_int_equal(s->n_materials, 1);
    assert_string_equal(s->materials[0].name, "default");
    RS_ASSERT_VEC_NEAR(s->materials[0].diffuse, 0.8, 0.8, 0.8, 0);
    RS_ASSERT_VEC_NEAR(s->materials[0].specular, 0, 0, 0, 0);
    RS_ASSERT_NEAR(s->materials[0].shininess, 32, 0);
    rs_scene_destroy(s);
}

static void given_values_replace_the_defaults(void **state)
{
    (void)state;
    rs_scene *s = parse_ok("{\"camera\": {\"eye\": [1, 2, 3], \"towards\": [0, 0, -1], \"up\": [0, 1, 0],"
                           " \"half_angle\": 45, \"distance\": 2},"
                           " \"image\": {\"width\": 64, \"height\": 48},"
                           " \"background\": [0.2, 0.3, 0.4], \"ambient\": [2, 0, 0], \"objects\": []}");
    RS_ASSERT_VEC_NEAR(s->camera.eye, 1, 2, 3, 0);
    RS_ASSERT_NEAR(s->camera.half_angle, 45, 0);
    RS_ASSERT_NEAR(s->camera.distance, 2, 0);
    assert_int_equal(s->width, 64);
    assert_int_equal(s->height, 48);
    RS_ASSERT_VEC_NEAR(s->background, 0.2, 0.3, 0.4, 0);
    RS_ASSERT_VEC_NEAR(s->ambient, 2, 0, 0, 0);
    rs_scene_destroy(s);
}

/* DESIGN.md: right = normalize(towards × up), up' = right × towards. With towards
 * (0,0,-1) and up (0,1,1)/√2: towards × up = (0·u_z − (−1)·u_y, (−1)·0 − 0·u_z, 0) =
 * (1/√2, 0, 0), so right = (1,0,0); up' = (1,0,0) × (0,0,-1) = (0, 1, 0). */
static void camera_vectors_are_normalised_and_right_and_up_prime_derived(void **state)
{
    (void)state;
    rs_scene *s = parse_ok(CAMERA("\"eye\": [0, 0, 0], \"towards\": [0, 0, -2], \"up\": [0, 3, 3]"));
    RS_ASSERT_VEC_NEAR(s->camera.towards, 0, 0, -1, 1e-15);
    RS_ASSERT_VEC_NEAR(s->camera.up, 0, sqrt(0.5), sqrt(0.5), 1e-15);
    RS_ASSERT_VEC_NEAR(s->camera.right, 1, 0, 0, 1e-15);
    RS_ASSERT_VEC_NEAR(s->camera.up_, 0, 1, 0, 1e-15);
    rs_scene_destroy(s);
}

/* P·N + d = 0 with N = (0,2,0), d = 4 is y = −2; with unit N it is N = (0,1,0), d = 2. */
static void plane_normal_is_normalised_and_d_divided_by_its_length(void **state)
{
    (void)state;
    rs_scene *s = parse_ok(SCENE("{\"type\": \"plane\", \"normal\": [0, 2, 0], \"d\": 4}"));
    assert_int_equal(s->n_prims, 1);
    assert_int_equal(rs_scene_shape(s, 0)->type, RS_SHAPE_PLANE);
    RS_ASSERT_VEC_NEAR(rs_scene_shape(s, 0)->u.plane.N, 0, 1, 0, 0);
    RS_ASSERT_NEAR(rs_scene_shape(s, 0)->u.plane.d, 2, 0);
    rs_scene_destroy(s);
}

static void tiny_and_huge_plane_normals_normalise_without_underflow_or_overflow(void **state)
{
    (void)state;
    rs_scene *s = parse_ok(SCENE("{\"type\": \"plane\", \"normal\": [3e-200, 4e-200, 0], \"d\": 5e-200},"
                                 "{\"type\": \"plane\", \"normal\": [3e200, 0, 4e200], \"d\": 1e200}"));
    RS_ASSERT_VEC_NEAR(rs_scene_shape(s, 0)->u.plane.N, 0.6, 0.8, 0, 1e-15);
    RS_ASSERT_NEAR(rs_scene_shape(s, 0)->u.plane.d, 1, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_scene_shape(s, 1)->u.plane.N, 0.6, 0, 0.8, 1e-15);
    RS_ASSERT_NEAR(rs_scene_shape(s, 1)->u.plane.d, 0.2, 1e-15);
    rs_scene_destroy(s);
}

static void each_object_is_one_primitive_with_its_shape(void **state)
{
    (void)state;
    rs_scene *s = parse_ok(SCENE("{\"type\": \"sphere\", \"name\": \"ball\", \"center\": [1, 2, 3], \"radius\": 0.5},"
                                 "{\"type\": \"triangle\", \"vertices\": [[0, 0, 0], [2, 0, 0], [0, 2, 0]]}"));
    assert_int_equal(s->n_objects, 2);
    assert_int_equal(s->n_prims, 2);
    for (int k = 0; k < 2; k++) {
        assert_int_equal(s->objects[k].first_prim, k);
        assert_int_equal(s->objects[k].n_prims, 1);
        assert_int_equal(s->prim_object[k], k);
    }
    assert_string_equal(s->objects[0].name, "ball");
    assert_string_equal(s->objects[1].name, "");
    assert_int_equal(s->objects[0].type, RS_SHAPE_SPHERE);
    RS_ASSERT_VEC_NEAR(rs_scene_shape(s, 0)->u.sphere.O, 1, 2, 3, 0);
    RS_ASSERT_NEAR(rs_scene_shape(s, 0)->u.sphere.r, 0.5, 0);
    assert_int_equal(s->objects[1].type, RS_SHAPE_TRIANGLE);
    rs_triangle tri_copy;
    rs_scene_tri(s, rs_prim_index(s->prims[1]), &tri_copy);
    const rs_triangle *tri = &tri_copy;
    RS_ASSERT_VEC_NEAR(tri->T[1], 2, 0, 0, 0);
    /* N = unit (T2 − T1) × (T3 − T1) = (2,0,0) × (0,2,0) / 4 = (0,0,1); area = 4 / 2. */
    RS_ASSERT_VEC_NEAR(tri->N, 0, 0, 1, 0);
    RS_ASSERT_NEAR(tri->area, 2, 0);
    rs_scene_destroy(s);
}

/* The lecture's other primitives load with their resolved fields: the axis normalised
 * and a frame perpendicular to it; a polygon's vertices in the scene's store, its plane
 * and the inside test it will run. */
static void other_primitives_load_with_their_resolved_fields(void **state)
{
    (void)state;
    rs_scene *s = parse_ok(SCENE("{\"type\": \"box\", \"min\": [-1, -2, -3], \"max\": [1, 2, 3]},"
                                 "{\"type\": \"cylinder\", \"base\": [0, 0, 0], \"axis\": [0, 0, 2], \"radius\": 0.5, \"height\": 3},"
                                 "{\"type\": \"cone\", \"base\": [1, 1, 1], \"axis\": [3, 0, 4], \"radius\": 2, \"height\": 1},"
                                 "{\"type\": \"ellipsoid\", \"center\": [0, 1, 0], \"radii\": [1, 2, 3]},"
                                 "{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0]]},"
                                 "{\"type\": \"polygon\", \"name\": \"quad\", \"vertices\": [[0, 0, 5], [1, 0, 5], [1, 1, 5], [0, 1, 5]]}"));
    assert_int_equal(s->n_objects, 6);
    assert_int_equal(s->n_prims, 6);
    const rs_shape_type types[6] = {RS_SHAPE_BOX, RS_SHAPE_CYLINDER, RS_SHAPE_CONE, RS_SHAPE_ELLIPSOID,
                                    RS_SHAPE_POLYGON, RS_SHAPE_POLYGON};
    for (int k = 0; k < 6; k++) {
        assert_int_equal(s->objects[k].type, types[k]);
        assert_int_equal(rs_scene_shape(s, k)->type, types[k]);
    }
    RS_ASSERT_VEC_NEAR(rs_scene_shape(s, 0)->u.box.max, 1, 2, 3, 0);
    const rs_quadric *cyl = &rs_scene_shape(s, 1)->u.cylinder;
    RS_ASSERT_VEC_NEAR(cyl->A, 0, 0, 1, 0);
    RS_ASSERT_VEC_NEAR(cyl->U, 1, 0, 0, 0);   /* A along z: the world's own frame */
    RS_ASSERT_NEAR(cyl->h, 3, 0);
    const rs_quadric *cone = &rs_scene_shape(s, 2)->u.cone;
    RS_ASSERT_VEC_NEAR(cone->A, 0.6, 0, 0.8, 1e-15);
    RS_ASSERT_NEAR(rs_dot(cone->U, cone->A), 0, 1e-15);
    RS_ASSERT_NEAR(rs_length(cone->U), 1, 1e-15);
    RS_ASSERT_VEC_NEAR(rs_scene_shape(s, 3)->u.ellipsoid.R, 1, 2, 3, 0);
    assert_int_equal(s->n_poly_vertices, 10);
    const rs_polygon *ell = &rs_scene_shape(s, 4)->u.polygon, *quad = &rs_scene_shape(s, 5)->u.polygon;
    assert_int_equal(ell->n, 6);
    assert_true(ell->T == s->poly_vertices);
    assert_false(ell->convex);
    RS_ASSERT_NEAR(ell->area, 3, 1e-15);
    assert_int_equal(quad->first, 6);
    assert_true(quad->T == s->poly_vertices + 6);
    RS_ASSERT_VEC_NEAR(quad->T[2], 1, 1, 5, 0);
    assert_true(quad->convex);
    RS_ASSERT_VEC_NEAR(quad->N, 0, 0, 1, 0);
    RS_ASSERT_NEAR(quad->d, -5, 0);
    assert_string_equal(s->objects[5].name, "quad");
    rs_scene_destroy(s);
}

/* Many polygons: the vertex store grows and moves while loading; every polygon still
 * points at its own vertices afterwards. */
static void polygons_keep_their_vertices_when_the_store_grows(void **state)
{
    (void)state;
    enum { N = 200 };
    static char json[N * 120 + 256];
    size_t n = (size_t)snprintf(json, sizeof json, "{" CAM ", \"objects\": [");
    for (int k = 0; k < N; k++)
        n += (size_t)snprintf(json + n, sizeof json - n, "%s{\"type\": \"polygon\", \"vertices\": [[%d, 0, 0], [%d, 1, 0], [%d, 1, 1], [%d, 0, 1]]}",
                              k > 0 ? ", " : "", k, k, k, k);
    snprintf(json + n, sizeof json - n, "]}");
    rs_scene *s = parse_ok(json);
    assert_int_equal(s->n_poly_vertices, 4 * N);
    for (int k = 0; k < N; k++) {
        const rs_polygon *p = &rs_scene_shape(s, k)->u.polygon;
        RS_ASSERT_VEC_NEAR(p->T[2], k, 1, 1, 0);
        RS_ASSERT_NEAR(p->d, -k, 0);
    }
    rs_scene_destroy(s);
}

static void materials_follow_default_in_file_order_and_objects_resolve_them(void **state)
{
    (void)state;
    rs_scene *s = parse_ok("{" CAM ", \"materials\": {"
                           "\"red\": {\"diffuse\": [1, 0, 0]},"
                           "\"shiny\": {\"specular\": [1, 1, 1], \"shininess\": 100}},"
                           " \"objects\": [" SPHERE ","
                           "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"material\": \"shiny\"},"
                           "{\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 1, \"material\": \"red\"}]}");
    assert_int_equal(s->n_materials, 3);
    assert_string_equal(s->materials[0].name, "default");
    assert_string_equal(s->materials[1].name, "red");
    assert_string_equal(s->materials[2].name, "shiny");
    RS_ASSERT_VEC_NEAR(s->materials[1].diffuse, 1, 0, 0, 0);
    RS_ASSERT_VEC_NEAR(s->materials[1].specular, 0, 0, 0, 0);
    RS_ASSERT_NEAR(s->materials[1].shininess, 32, 0);
    RS_ASSERT_VEC_NEAR(s->materials[2].diffuse, 0.8, 0.8, 0.8, 0);
    RS_ASSERT_NEAR(s->materials[2].shininess, 100, 0);
    assert_int_equal(s->objects[0].material, 0);
    assert_int_equal(s->objects[1].material, 2);
    assert_int_equal(s->objects[2].material, 1);
    assert_string_equal(rs_scene_prim_material(s, 0)->name, "default");
    assert_string_equal(rs_scene_prim_material(s, 1)->name, "shiny");
    assert_string_equal(rs_scene_prim_material(s, 2)->name, "red");
    rs_scene_destroy(s);
}

static void a_scene_material_named_default_replaces_the_built_in_one(void **state)
{
    (void)state;
    rs_scene *s = parse_ok("{" CAM ", \"materials\": {\"red\": {\"diffuse\": [1, 0, 0]},"
                           " \"default\": {\"diffuse\": [0.5, 0.5, 0.5]}}, \"objects\": [" SPHERE "]}");
    assert_int_equal(s->n_materials, 2);
    assert_string_equal(s->materials[0].name, "default");
    RS_ASSERT_VEC_NEAR(s->materials[0].diffuse, 0.5, 0.5, 0.5, 0);
    assert_string_equal(s->materials[1].name, "red");
    assert_int_equal(s->objects[0].material, 0);
    RS_ASSERT_VEC_NEAR(rs_scene_prim_material(s, 0)->diffuse, 0.5, 0.5, 0.5, 0);
    rs_scene_destroy(s);
}

static void lights_keep_their_order_and_directions_are_normalised(void **state)
{
    (void)state;
    rs_scene *s = parse_ok(WITH("\"lights\": [{\"type\": \"point\", \"position\": [1, 5, 2], \"color\": [2, 2, 2]},"
                                " {\"type\": \"directional\", \"direction\": [0, -2, 0]}]"));
    assert_int_equal(s->n_lights, 2);
    assert_int_equal(s->lights[0].type, RS_LIGHT_POINT);
    RS_ASSERT_VEC_NEAR(s->lights[0].position, 1, 5, 2, 0);
    RS_ASSERT_VEC_NEAR(s->lights[0].color, 2, 2, 2, 0);
    assert_int_equal(s->lights[1].type, RS_LIGHT_DIRECTIONAL);
    RS_ASSERT_VEC_NEAR(s->lights[1].direction, 0, -1, 0, 0);
    RS_ASSERT_VEC_NEAR(s->lights[1].color, 1, 1, 1, 0);
    rs_scene_destroy(s);
}

static void the_largest_allowed_image_loads(void **state)
{
    (void)state;
    rs_scene *s = parse_ok(WITH("\"image\": {\"width\": 16384, \"height\": 4096}"));
    assert_int_equal(s->width, 16384);
    assert_int_equal(s->height, 4096);
    rs_scene_destroy(s);
}

/* ---- warnings ---------------------------------------------------------------------- */

static void unknown_keys_warn_with_the_nearest_known_key_and_loading_goes_on(void **state)
{
    (void)state;
    char *out = NULL;
    size_t size = 0;
    FILE *w = open_memstream(&out, &size);
    assert_non_null(w);
    rs_error err;
    rs_scene *s = rs_scene_parse("{\"comment\": \"a note\", \"_draft\": true, " CAM ", \"lightz\": [],"
                                 " \"objects\": [{\"type\": \"sphere\", \"center\": [0, 0, 0],"
                                 " \"raduis\": 2, \"radius\": 1, \"colour\": [1, 0, 0], \"comment\": \"x\"}]}",
                                 "bad.json", w, &err);
    fclose(w);
    assert_non_null(s);
    RS_ASSERT_NEAR(rs_scene_shape(s, 0)->u.sphere.r, 1, 0);
    assert_string_equal(out,
                        "raystep: bad.json: lightz: warning: unknown key (did you mean \"lights\"?)\n"
                        "raystep: bad.json: objects[0].raduis: warning: unknown key (did you mean \"radius\"?)\n"
                        "raystep: bad.json: objects[0].colour: warning: unknown key\n");
    free(out);
    rs_scene_destroy(s);
}

/* Thousands of unknown keys: the first 20 warnings, then one line with the count. */
static void unknown_key_warnings_stop_after_twenty_with_a_count(void **state)
{
    (void)state;
    char json[4096] = "{" CAM ", \"objects\": [{\"type\": \"sphere\", \"center\": [0, 0, -5], \"radius\": 1";
    for (int k = 0; k < 30; k++) snprintf(json + strlen(json), sizeof json - strlen(json), ", \"extra%d\": %d", k, k);
    strcat(json, "}]}");
    char *buf = NULL;
    size_t len = 0;
    FILE *warnings = open_memstream(&buf, &len);
    rs_error err;
    memset(&err, 0, sizeof err);
    rs_scene *scene = rs_scene_parse(json, "many.json", warnings, &err);
    fclose(warnings);
    assert_non_null(scene);
    int lines = 0;
    for (size_t k = 0; k < len; k++) lines += buf[k] == '\n';
    assert_int_equal(lines, 21);
    assert_non_null(strstr(buf, "raystep: many.json: objects[0].extra19: warning: unknown key"));
    assert_null(strstr(buf, "extra20"));
    assert_non_null(strstr(buf, "raystep: many.json: warning: 10 more unknown keys not shown (30 in all)\n"));
    free(buf);
    rs_scene_destroy(scene);
}

static void unknown_keys_of_the_other_primitives_warn_with_their_own_keys(void **state)
{
    (void)state;
    FILE *w = tmpfile();
    assert_non_null(w);
    rs_error err;
    rs_scene *s = rs_scene_parse(SCENE("{\"type\": \"cylinder\", \"base\": [0, 0, 0], \"axis\": [0, 1, 0],"
                                       " \"radius\": 1, \"heigth\": 1, \"height\": 2},"
                                       "{\"type\": \"box\", \"min\": [0, 0, 0], \"max\": [1, 1, 1], \"center\": [0, 0, 0]},"
                                       "{\"type\": \"ellipsoid\", \"center\": [0, 0, 0], \"radii\": [1, 1, 1], \"radius\": 1},"
                                       "{\"type\": \"polygon\", \"vertices\": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], \"vertex\": []}"),
                                 "bad.json", w, &err);
    assert_non_null(s);
    char buf[1024] = "";
    rewind(w);
    size_t n = fread(buf, 1, sizeof buf - 1, w);
    buf[n] = '\0';
    fclose(w);
    assert_string_equal(buf,
                        "raystep: bad.json: objects[0].heigth: warning: unknown key (did you mean \"height\"?)\n"
                        "raystep: bad.json: objects[1].center: warning: unknown key\n"
                        "raystep: bad.json: objects[2].radius: warning: unknown key (did you mean \"radii\"?)\n"
                        "raystep: bad.json: objects[3].vertex: warning: unknown key\n");
    rs_scene_destroy(s);
}

static void unknown_keys_in_camera_image_lights_and_materials_warn_too(void **state)
{
    (void)state;
    FILE *w = tmpfile();
    assert_non_null(w);
    rs_error err;
    rs_scene *s = rs_scene_parse("{\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0],"
                                 " \"halfangle\": 40}, \"image\": {\"width\": 2, \"height\": 2, \"heigth\": 3},"
                                 " \"lights\": [{\"type\": \"point\", \"position\": [0, 0, 0], \"colr\": [1, 1, 1]}],"
                                 " \"materials\": {\"m\": {\"shinyness\": 3}}, \"objects\": []}",
                                 "bad.json", w, &err);
    assert_non_null(s);
    char buf[1024] = "";
    rewind(w);
    size_t n = fread(buf, 1, sizeof buf - 1, w);
    buf[n] = '\0';
    fclose(w);
    assert_string_equal(buf,
                        "raystep: bad.json: camera.halfangle: warning: unknown key (did you mean \"half_angle\"?)\n"
                        "raystep: bad.json: image.heigth: warning: unknown key (did you mean \"height\"?)\n"
                        "raystep: bad.json: lights[0].colr: warning: unknown key (did you mean \"color\"?)\n"
                        "raystep: bad.json: materials.m.shinyness: warning: unknown key (did you mean \"shininess\"?)\n");
    rs_scene_destroy(s);
}

/* ---- files ------------------------------------------------------------------------- */

static void write_file(const char *path, const char *text, size_t len)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, len, f), len);
    assert_int_equal(fclose(f), 0);
}

static void loading_a_missing_file_is_a_runtime_error_naming_the_file(void **state)
{
    (void)state;
    rs_error err;
    assert_null(rs_scene_load("/nonexistent/raystep/nope.json", NULL, &err));
    assert_int_equal(err.status, 1);
    char buf[1024];
    rs_error_format(&err, buf, sizeof buf);
    assert_string_equal(buf, "/nonexistent/raystep/nope.json: cannot read: No such file or directory");
}

static void loading_a_directory_is_a_runtime_error(void **state)
{
    (void)state;
    rs_error err;
    assert_null(rs_scene_load("/tmp", NULL, &err));
    assert_int_equal(err.status, 1);
    assert_string_equal(err.file, "/tmp");
    assert_string_equal(err.msg, "cannot read: Is a directory");
}

static void loading_a_file_with_a_syntax_error_gives_its_line_and_column(void **state)
{
    (void)state;
    char path[] = "/tmp/raystep_test_scene_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    const char *text = "{\n  \"camera\": {\n    \"eye\": [0, 0 0]\n";
    write_file(path, text, strlen(text));
    rs_error err;
    assert_null(rs_scene_load(path, NULL, &err));
    unlink(path);
    assert_int_equal(err.status, 2);
    char buf[1024], expected[1024];
    rs_error_format(&err, buf, sizeof buf);
    snprintf(expected, sizeof expected, "%s:3:18: JSON syntax error near '0]'", path);
    assert_string_equal(buf, expected);
}

static void loading_a_good_file_sets_the_scene_file_and_skips_a_byte_order_mark(void **state)
{
    (void)state;
    char path[] = "/tmp/raystep_test_scene_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    const char *text = "\xEF\xBB\xBF" SCENE(SPHERE);
    write_file(path, text, strlen(text));
    rs_error err;
    rs_scene *s = rs_scene_load(path, NULL, &err);
    unlink(path);
    assert_non_null(s);
    assert_string_equal(s->file, path);
    assert_int_equal(s->n_objects, 1);
    rs_scene_destroy(s);
}

static void a_nul_byte_in_a_file_is_a_syntax_error_at_its_place(void **state)
{
    (void)state;
    char path[] = "/tmp/raystep_test_scene_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    write_file(path, "{\n \0}", 5);
    rs_error err;
    assert_null(rs_scene_load(path, NULL, &err));
    unlink(path);
    assert_int_equal(err.status, 2);
    assert_int_equal(err.line, 2);
    assert_int_equal(err.col, 2);
    assert_string_equal(err.msg, "JSON syntax error: unexpected NUL byte");
}

static void a_file_over_64_mib_is_refused_with_status_2(void **state)
{
    (void)state;
    char path[] = "/tmp/raystep_test_scene_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    assert_int_equal(ftruncate(fd, (64L << 20) + 1), 0);   /* sparse: costs no disk */
    close(fd);
    rs_error err;
    assert_null(rs_scene_load(path, NULL, &err));
    unlink(path);
    assert_int_equal(err.status, 2);
    assert_string_equal(err.msg, "file is larger than 64 MiB");
}

/* The same for the other primitives: every prefix fails cleanly, every one-byte change
 * loads or fails with status 2 (under `make asan`: no leak of the polygon store). */
static void truncated_and_mutated_primitives_never_crash(void **state)
{
    (void)state;
    static const char good[] =
        "{\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0]},"
        " \"objects\": [{\"type\": \"box\", \"min\": [-1, -1, -4], \"max\": [1, 1, -3]},"
        " {\"type\": \"cylinder\", \"base\": [0, 0, -5], \"axis\": [0, 1, 0], \"radius\": 1, \"height\": 2},"
        " {\"type\": \"cone\", \"base\": [2, 0, -5], \"axis\": [0, 1, 1], \"radius\": 1, \"height\": 2},"
        " {\"type\": \"ellipsoid\", \"center\": [0, 0, -9], \"radii\": [1, 2, 3]},"
        " {\"type\": \"polygon\", \"vertices\": [[0, 0, -2], [2, 0, -2], [2, 1, -2], [1, 1, -2], [1, 2, -2], [0, 2, -2]]}]}";
    static const char subst[] = "\"{}[],:0-e.x \\";
    char text[sizeof good];
    rs_scene *s = parse_ok(good);
    rs_scene_destroy(s);
    for (size_t n = 0; n + 1 < sizeof good; n++) {
        memcpy(text, good, n);
        text[n] = '\0';
        rs_error err;
        memset(&err, 0, sizeof err);
        assert_null(rs_scene_parse(text, "bad.json", NULL, &err));
        assert_int_equal(err.status, 2);
    }
    for (size_t n = 0; n + 1 < sizeof good; n++) {
        for (const char *c = subst; *c != '\0'; c++) {
            memcpy(text, good, sizeof good);
            text[n] = *c;
            rs_error err;
            memset(&err, 0, sizeof err);
            s = rs_scene_parse(text, "bad.json", NULL, &err);
            if (s == NULL) {
                assert_int_equal(err.status, 2);
                assert_true(err.msg[0] != '\0');
            }
            rs_scene_destroy(s);
        }
    }
}

static void destroying_null_does_nothing(void **state)
{
    (void)state;
    rs_scene_destroy(NULL);
}

/* ---- robustness -------------------------------------------------------------------- */

/* Every prefix of a full scene, and every single-byte change to it, either loads or
 * fails with status 2 and a message: never a crash or a leak (run under `make asan`). */
static void truncated_and_mutated_scenes_never_crash(void **state)
{
    (void)state;
    static const char good[] =
        "{\"camera\": {\"eye\": [0, 0, 0], \"towards\": [0, 0, -1], \"up\": [0, 1, 0], \"half_angle\": 40},"
        " \"image\": {\"width\": 8, \"height\": 6}, \"background\": [0, 0, 0.2],"
        " \"lights\": [{\"type\": \"point\", \"position\": [5, 5, 5]}, {\"type\": \"directional\", \"direction\": [0, -1, 0]}],"
        " \"materials\": {\"red\": {\"diffuse\": [1, 0, 0], \"shininess\": 8}},"
        " \"objects\": [{\"type\": \"sphere\", \"center\": [0, 0, -5], \"radius\": 1, \"material\": \"red\"},"
        " {\"type\": \"plane\", \"normal\": [0, 1, 0], \"d\": 1},"
        " {\"type\": \"triangle\", \"vertices\": [[0, 0, -3], [1, 0, -3], [0, 1, -3]], \"name\": \"t\"}]}";
    static const char subst[] = "\"{}[],:0-e.x \\";
    char text[sizeof good];
    FILE *w = tmpfile();
    assert_non_null(w);
    rs_scene *s = parse_ok(good);
    rs_scene_destroy(s);
    for (size_t n = 0; n + 1 < sizeof good; n++) {
        memcpy(text, good, n);
        text[n] = '\0';
        rs_error err;
        memset(&err, 0, sizeof err);
        s = rs_scene_parse(text, "bad.json", w, &err);
        assert_null(s);
        assert_int_equal(err.status, 2);
        assert_true(err.msg[0] != '\0');
    }
    for (size_t n = 0; n + 1 < sizeof good; n++) {
        for (const char *c = subst; *c != '\0'; c++) {
            memcpy(text, good, sizeof good);
            text[n] = *c;
            rs_error err;
            memset(&err, 0, sizeof err);
            s = rs_scene_parse(text, "bad.json", w, &err);
            if (s == NULL) {
                assert_int_equal(err.status, 2);
                assert_true(err.msg[0] != '\0');
            }
            rs_scene_destroy(s);
        }
    }
    fclose(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_bad_scene_gives_its_exact_message_and_status_2),
        cmocka_unit_test(syntax_errors_carry_line_and_column_and_no_path),
        cmocka_unit_test(a_minimal_scene_gets_every_default),
        cmocka_unit_test(given_values_replace_the_defaults),
        cmocka_unit_test(camera_vectors_are_normalised_and_right_and_up_prime_derived),
        cmocka_unit_test(plane_normal_is_normalised_and_d_divided_by_its_length),
        cmocka_unit_test(tiny_and_huge_plane_normals_normalise_without_underflow_or_overflow),
        cmocka_unit_test(each_object_is_one_primitive_with_its_shape),
        cmocka_unit_test(other_primitives_load_with_their_resolved_fields),
        cmocka_unit_test(polygons_keep_their_vertices_when_the_store_grows),
        cmocka_unit_test(materials_follow_default_in_file_order_and_objects_resolve_them),
        cmocka_unit_test(a_scene_material_named_default_replaces_the_built_in_one),
        cmocka_unit_test(lights_keep_their_order_and_directions_are_normalised),
        cmocka_unit_test(the_largest_allowed_image_loads),
        cmocka_unit_test(unknown_keys_warn_with_the_nearest_known_key_and_loading_goes_on),
        cmocka_unit_test(unknown_keys_in_camera_image_lights_and_materials_warn_too),
        cmocka_unit_test(unknown_key_warnings_stop_after_twenty_with_a_count),
        cmocka_unit_test(unknown_keys_of_the_other_primitives_warn_with_their_own_keys),
        cmocka_unit_test(loading_a_missing_file_is_a_runtime_error_naming_the_file),
        cmocka_unit_test(loading_a_directory_is_a_runtime_error),
        cmocka_unit_test(loading_a_file_with_a_syntax_error_gives_its_line_and_column),
        cmocka_unit_test(loading_a_good_file_sets_the_scene_file_and_skips_a_byte_order_mark),
        cmocka_unit_test(a_nul_byte_in_a_file_is_a_syntax_error_at_its_place),
        cmocka_unit_test(a_file_over_64_mib_is_refused_with_status_2),
        cmocka_unit_test(destroying_null_does_nothing),
        cmocka_unit_test(truncated_and_mutated_scenes_never_crash),
        cmocka_unit_test(truncated_and_mutated_primitives_never_crash),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
