/* cli_options.c: every command and option of the raystep command line, with its help.
 * Lesson: none. One table drives the parser (cli_parse.c), the help (cli_help.c), and
 * is what the manual page, the bash completion and the README are tested against. The
 * help texts are marked N_() for xgettext and translated where they are printed. */
#include "cli_int.h"
#include "i18n.h"

#include <string.h>

const rs_cli_option rs_cli_options[] = {
    {"output", RS_OPT_OUTPUT, true},
    {"pixel", RS_OPT_PIXEL, true},
    {"size", RS_OPT_SIZE, true},
    {"threads", RS_OPT_THREADS, true},
    {"quiet", RS_OPT_QUIET, false},
    {"help", RS_OPT_HELP, false},
    {"accel", RS_OPT_ACCEL, true},
    {"grid-res", RS_OPT_GRID_RES, true},
    {"bsp-planes", RS_OPT_BSP_PLANES, true},
    {"octree-depth", RS_OPT_OCTREE_DEPTH, true},
    {"octree-leaf", RS_OPT_OCTREE_LEAF, true},
    {"sphere", RS_OPT_SPHERE, true},
    {"triangle", RS_OPT_TRIANGLE, true},
    {"spp", RS_OPT_SPP, true},
    {"stats", RS_OPT_STATS, true},
    {"heatmap", RS_OPT_HEATMAP, true},
    {"heatmap-max", RS_OPT_HEATMAP_MAX, true},
    {"max-steps", RS_OPT_MAX_STEPS, true},
    {"html", RS_OPT_HTML, true},
    {"point", RS_OPT_POINT, true},
    {"reps", RS_OPT_REPS, true},
    {"rays", RS_OPT_RAYS, true},
    {"dump-hits", RS_OPT_DUMP_HITS, true},
    {"port", RS_OPT_PORT, true},
    {"host", RS_OPT_HOST, true},
    {"open", RS_OPT_OPEN, false},
    {"writable", RS_OPT_WRITABLE, false},
    {"json", RS_OPT_JSON, false},
    {"all", RS_OPT_ALL, false},
    {"compare", RS_OPT_COMPARE, true},
};
const int rs_cli_n_options = (int)(sizeof rs_cli_options / sizeof rs_cli_options[0]);

/* Help lines more than one command shares. */
#define SIZE_ENTRY {RS_OPT_SIZE, "WxH", N_("image size (default: the scene's \"image\")")}
#define GRID_RES_ENTRY {RS_OPT_GRID_RES, "NX,NY,NZ", \
    N_("grid: cells along x, y, z (default: about 4 cells per primitive, in proportion to the scene's extent)")}
#define BSP_PLANES_ENTRY {RS_OPT_BSP_PLANES, "axis|auto", \
    N_("bsp: axis-aligned planes by SAH (a kd-tree, default), or the planes of the scene's polygons and triangles (auto-partition)")}
#define OCTREE_DEPTH_ENTRY {RS_OPT_OCTREE_DEPTH, "N", N_("octree: the deepest level, 1 to 16 (default 10)")}
#define OCTREE_LEAF_ENTRY {RS_OPT_OCTREE_LEAF, "N", N_("octree: split cells holding more than N primitives (default 8)")}
#define SPHERE_ENTRY {RS_OPT_SPHERE, "METHOD", N_("algebraic (default) or geometric: the lecture's two ray-sphere tests")}
#define TRIANGLE_ENTRY {RS_OPT_TRIANGLE, "METHOD", N_("edges (default) or barycentric: the lecture's two inside tests")}
#define SPP_ENTRY {RS_OPT_SPP, "N", N_("samples per pixel on a regular sub-grid; a square: 1, 4, 9, ... (default 1)")}
#define THREADS_ENTRY {RS_OPT_THREADS, "N", N_("worker threads, 1 to 256 (default: all cores)")}
#define MAX_STEPS_ENTRY {RS_OPT_MAX_STEPS, "N", N_("stop recording after N steps (default 100000)")}
#define HTML_ENTRY {RS_OPT_HTML, "OUT.html", N_("also write a self-contained viewer page with the trace inlined")}
#define HELP_ENTRY {RS_OPT_HELP, NULL, N_("show this help and exit")}
#define ACCEL_ENTRY {RS_OPT_ACCEL, "KIND", N_("list (brute force, default), bounds, bvh, grid, octree or bsp")}
/* How each accelerator is built, and the two methods: render, trace and bench share them. */
#define BUILD_ENTRIES GRID_RES_ENTRY, BSP_PLANES_ENTRY, OCTREE_DEPTH_ENTRY, OCTREE_LEAF_ENTRY
#define METHOD_ENTRIES SPHERE_ENTRY, TRIANGLE_ENTRY

static const rs_cli_entry render_entries[] = {
    {RS_OPT_OUTPUT, "OUT.png", N_("the image to write (required); - writes it to standard output")},
    SIZE_ENTRY,
    ACCEL_ENTRY,
    BUILD_ENTRIES,
    METHOD_ENTRIES,
    SPP_ENTRY,
    THREADS_ENTRY,
    {RS_OPT_QUIET, NULL, N_("no progress bar")},
    {RS_OPT_STATS, "FILE.json", N_("write rays, primitive tests and node visits per ray, build and cast time")},
    {RS_OPT_HEATMAP, "OUT.png", N_("write each pixel's cost (primitive tests + node visits), with a legend")},
    {RS_OPT_HEATMAP_MAX, "N", N_("the cost at the top of the heatmap's scale, to compare images (default: the maximum)")},
    HELP_ENTRY,
};

static const rs_cli_entry trace_entries[] = {
    {RS_OPT_PIXEL, "I,J", N_("the pixel to trace: column I from the left, row J from the top (required)")},
    {RS_OPT_OUTPUT, "TRACE.json", N_("where to write the trace (default, or -: standard output)")},
    {RS_OPT_HTML, "OUT.html", N_("also write a self-contained viewer page with the trace inlined (then without -o no trace is printed)")},
    {RS_OPT_COMPARE, "OPTIONS", N_("with --html: a second trace of the same pixel with OPTIONS (one argument, e.g. \"--sphere geometric\"; only --accel, its build options, --sphere and --triangle) applied on top of the others, both in the page, opened side by side; -o still writes the first")},
    MAX_STEPS_ENTRY,
    SIZE_ENTRY,
    {RS_OPT_ACCEL, "KIND", N_("list (brute force, default), bounds, bvh, grid, octree, bsp, or all: the same pixel through all six, in one file")},
    BUILD_ENTRIES,
    METHOD_ENTRIES,
    SPP_ENTRY,
    HELP_ENTRY,
};

static const rs_cli_entry bench_entries[] = {
    SIZE_ENTRY,
    ACCEL_ENTRY,
    BUILD_ENTRIES,
    METHOD_ENTRIES,
    THREADS_ENTRY,
    {RS_OPT_REPS, "R", N_("timed passes, 1 to 1000 (default 5)")},
    {RS_OPT_RAYS, "FILE", N_("rays to cast: little-endian float32 records ox oy oz dx dy dz (default: the camera's ray through every pixel centre)")},
    {RS_OPT_DUMP_HITS, "FILE", N_("write per ray float32 t (+inf on a miss) and int32 primitive (-1)")},
    HELP_ENTRY,
};

static const rs_cli_entry locate_entries[] = {
    {RS_OPT_POINT, "X,Y,Z", N_("the point to locate (required)")},
    {RS_OPT_ACCEL, "KIND", N_("bsp (default), octree or grid")},
    {RS_OPT_OUTPUT, "TRACE.json", N_("where to write the trace (default, or -: standard output)")},
    HTML_ENTRY,
    MAX_STEPS_ENTRY,
    BUILD_ENTRIES,
    HELP_ENTRY,
};

static const rs_cli_entry serve_entries[] = {
    {RS_OPT_PORT, "N", N_("the TCP port, 0 to 65535 (default 8426; 0: the system picks a free one, printed)")},
    {RS_OPT_HOST, "ADDRESS", N_("the IP address to listen on (default 127.0.0.1: this machine only; another one is warned about)")},
    {RS_OPT_OPEN, NULL, N_("open the page in the desktop's browser (xdg-open)")},
    {RS_OPT_WRITABLE, NULL, N_("let PUT /api/scene write the edited scene to its file (default: refused)")},
    HELP_ENTRY,
};

static const rs_cli_entry diff_entries[] = {
    {RS_OPT_JSON, NULL, N_("print every row as a JSON document (the steps' ids, the fields that differ) instead of text")},
    {RS_OPT_ALL, NULL, N_("text: print every row, without folding long runs of one side's steps into one line")},
    HELP_ENTRY,
};

#define ENTRIES(a) a, (int)(sizeof(a) / sizeof((a)[0]))

const rs_cli_command_info rs_cli_commands[RS_CMD_COUNT] = {
    [RS_CMD_RENDER] = {"render", N_("SCENE.json -o OUT.png [options]"), N_("render the scene to a PNG image"),
                       N_("Casts one ray through every pixel (the lecture's Image() loop), shades the\n"
                       "closest hit and writes the image as PNG. The image is the same, byte for\n"
                       "byte, for every accelerator and thread count."),
                       ENTRIES(render_entries)},
    [RS_CMD_TRACE] = {"trace", N_("SCENE.json --pixel I,J [-o TRACE.json] [options]"),
                      N_("record every step of one pixel's ray as a JSON trace"),
                      N_("Records the ray through one pixel step by step (the ray's construction,\n"
                      "every intersection test with its numbers, the closest hit, the shading),\n"
                      "as JSON for the viewer."),
                      ENTRIES(trace_entries)},
    [RS_CMD_BENCH] = {"bench", N_("SCENE.json [options]"), N_("time the closest-hit search, print one JSON object"),
                      N_("Closest hit only, no shading: casts the camera's ray through every pixel\n"
                      "centre (or the rays of --rays) R times and prints one JSON object\n"
                      "(mrays_best, mrays_median, build_ms, primitive_tests_per_ray, ...)."),
                      ENTRIES(bench_entries)},
    [RS_CMD_LOCATE] = {"locate", N_("SCENE.json --point X,Y,Z [-o TRACE.json] [options]"),
                       N_("trace the descent to the cell holding a point"),
                       N_("Point location: the descent through a BSP tree, an octree or a grid to\n"
                       "the cell holding the point, recorded as a trace."),
                       ENTRIES(locate_entries)},
    [RS_CMD_SERVE] = {"serve", N_("[SCENE.json|DIR] [--port N] [--host ADDRESS] [options]"),
                      N_("serve the studio: the render, click a pixel, replay its trace"),
                      N_("Serves the viewer and a JSON API over HTTP (GET /api/render, /api/trace,\n"
                      "/api/heatmap, /api/stats, /api/scene; PUT /api/scene): the same images and\n"
                      "traces as render and trace. DIR: a lessons folder (each DIR/NAME/scene.json);\n"
                      "with neither, the lessons installed with raystep. Ctrl-C stops it."),
                      ENTRIES(serve_entries)},
    [RS_CMD_DIFF] = {"diff", N_("A.json B.json [--json] [--all]"),
                     N_("compare two traces of one pixel, step by step"),
                     N_("Aligns two traces by what each step tests (a primitive by its ray and\n"
                     "number, a node or cell by its id) and prints both side by side with the\n"
                     "fields that differ: two methods, or brute force against an accelerator.\n"
                     "A or B may name one run of an --accel all trace: FILE#bvh. Exit status 0\n"
                     "when both end on the same hit (object, primitive and t), 1 when not."),
                     ENTRIES(diff_entries)},
};

const rs_cli_option *rs_cli_option_by_id(int id)
{
    for (int k = 0; k < rs_cli_n_options; k++)
        if ((int)rs_cli_options[k].id == id) return &rs_cli_options[k];
    return NULL;
}

const rs_cli_option *rs_cli_option_by_name(const char *name)
{
    for (int k = 0; k < rs_cli_n_options; k++)
        if (strcmp(rs_cli_options[k].name, name) == 0) return &rs_cli_options[k];
    return NULL;
}

int rs_cli_command_by_name(const char *name)
{
    for (int k = 0; k < RS_CMD_COUNT; k++)
        if (strcmp(rs_cli_commands[k].name, name) == 0) return k;
    return -1;
}

bool rs_cli_command_takes(rs_cli_command cmd, int id)
{
    const rs_cli_command_info *info = &rs_cli_commands[cmd];
    for (int k = 0; k < info->n_entries; k++)
        if ((int)info->entries[k].id == id) return true;
    return false;
}
