/* fuzz_cli.c: libFuzzer target for the whole command (src/main.c, compiled in with
 * -Dmain=raystep_main): render, trace, bench and locate, with every accelerator, on an
 * 8x6 image. The input is a 4-byte header choosing the command and its options, then
 * the scene file's text, written to a scratch file whose path is passed as the scene;
 * every output goes to scratch files, removed after each run.
 * Issue 19: bad input gets a message and exit status 2, never a crash or UB. */
#include "fuzz_util.h"

#include <fcntl.h>

#include "raystep_main.h"

static const char *const accels[] = {"list", "bounds", "bvh", "grid", "octree", "bsp", "all", "bsp"};
static const char *const points[] = {"0,0,0", "0.5,0.25,-1", "-3,1e-9,7", "1e300,-1e300,0", "0,-0,1e-310",
                                     "2,2,2", "-0.5,0.5,-0.5", "100,0,-100"};

/* Header byte 0: command (bits 0-1), accelerator (bits 2-4), --spp 4 (bit 5),
 * barycentric triangles (bit 6), geometric spheres (bit 7).
 * Byte 1: pixel column (bits 0-2) and row (bits 3-5, mod 6), 2 threads (bit 6), --bsp-planes auto (bit 7).
 * Byte 2: locate's point (bits 0-2), --heatmap (bit 3), --stats (bit 4), trace --html (bit 5),
 * --grid-res 3,2,5 (bit 6), --octree-depth 3 --octree-leaf 1 (bit 7).
 * Byte 3: bench --dump-hits (bit 0), trace --max-steps 50 (bit 1), trace to standard output (bit 2). */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    uint8_t h[4] = {0, 0, 0, 0};
    const size_t n_head = size < 4 ? size : 4;
    memcpy(h, data, n_head);
    char scene[PATH_MAX + 64], out[PATH_MAX + 64], heat[PATH_MAX + 64], stats[PATH_MAX + 64],
        trace[PATH_MAX + 64], page[PATH_MAX + 64], hits[PATH_MAX + 64];
    rs_fuzz_path("s/scene.json", scene, sizeof scene);
    rs_fuzz_path("s/out.png", out, sizeof out);
    rs_fuzz_path("s/heat.png", heat, sizeof heat);
    rs_fuzz_path("s/stats.json", stats, sizeof stats);
    rs_fuzz_path("s/trace.json", trace, sizeof trace);
    rs_fuzz_path("s/page.html", page, sizeof page);
    rs_fuzz_path("s/hits.bin", hits, sizeof hits);
    rs_fuzz_put("s/scene.json", (const char *)data + n_head, size - n_head);

    static const char *const commands[] = {"render", "trace", "bench", "locate"};
    const char *command = commands[h[0] & 3];
    char pixel[32], *argv[48];
    int argc = 0;
    argv[argc++] = (char *)"raystep";
    argv[argc++] = (char *)command;
    argv[argc++] = scene;
    argv[argc++] = (char *)"--accel";
    argv[argc++] = (char *)accels[(h[0] >> 2) & 7];
    if (h[0] & 0x20) { argv[argc++] = (char *)"--spp"; argv[argc++] = (char *)"4"; }
    if (h[0] & 0x40) { argv[argc++] = (char *)"--triangle"; argv[argc++] = (char *)"barycentric"; }
    if (h[0] & 0x80) { argv[argc++] = (char *)"--sphere"; argv[argc++] = (char *)"geometric"; }
    if (h[1] & 0x80) { argv[argc++] = (char *)"--bsp-planes"; argv[argc++] = (char *)"auto"; }
    if (h[2] & 0x40) { argv[argc++] = (char *)"--grid-res"; argv[argc++] = (char *)"3,2,5"; }
    if (h[2] & 0x80) {
        argv[argc++] = (char *)"--octree-depth"; argv[argc++] = (char *)"3";
        argv[argc++] = (char *)"--octree-leaf"; argv[argc++] = (char *)"1";
    }
    if (strcmp(command, "locate") != 0) { argv[argc++] = (char *)"--size"; argv[argc++] = (char *)"8x6"; }
    if (strcmp(command, "render") == 0) {
        argv[argc++] = (char *)"-o"; argv[argc++] = out;
        argv[argc++] = (char *)"--quiet";
        argv[argc++] = (char *)"--threads"; argv[argc++] = (char *)((h[1] & 0x40) ? "2" : "1");
        if (h[2] & 0x08) { argv[argc++] = (char *)"--heatmap"; argv[argc++] = heat; }
        if (h[2] & 0x10) { argv[argc++] = (char *)"--stats"; argv[argc++] = stats; }
    } else if (strcmp(command, "trace") == 0) {
        snprintf(pixel, sizeof pixel, "%d,%d", h[1] & 7, ((h[1] >> 3) & 7) % 6);
        argv[argc++] = (char *)"--pixel"; argv[argc++] = pixel;
        if (!(h[3] & 0x04)) { argv[argc++] = (char *)"-o"; argv[argc++] = trace; }
        if (h[2] & 0x20) { argv[argc++] = (char *)"--html"; argv[argc++] = page; }
        if (h[3] & 0x02) { argv[argc++] = (char *)"--max-steps"; argv[argc++] = (char *)"50"; }
    } else if (strcmp(command, "bench") == 0) {
        argv[argc++] = (char *)"--reps"; argv[argc++] = (char *)"1";
        argv[argc++] = (char *)"--threads"; argv[argc++] = (char *)((h[1] & 0x40) ? "2" : "1");
        if (h[3] & 0x01) { argv[argc++] = (char *)"--dump-hits"; argv[argc++] = hits; }
    } else {
        argv[argc++] = (char *)"--point"; argv[argc++] = (char *)points[h[2] & 7];
        argv[argc++] = (char *)"-o"; argv[argc++] = trace;
    }
    argv[argc] = NULL;

    /* Standard output (bench's line, a trace without -o) goes nowhere. */
    fflush(stdout);
    const int saved = dup(STDOUT_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    if (saved < 0 || null < 0 || dup2(null, STDOUT_FILENO) < 0) abort();
    close(null);
    const int status = raystep_main(argc, argv);
    fflush(stdout);
    if (dup2(saved, STDOUT_FILENO) < 0) abort();
    close(saved);
    /* The documented exit statuses only (main.c): 0, 1 run-time, 2 bad input. */
    if (status < 0 || status > 2) abort();
    const char *const outputs[] = {"s/out.png", "s/heat.png", "s/stats.json", "s/trace.json", "s/page.html",
                                   "s/hits.bin", "s/scene.json"};
    for (size_t k = 0; k < sizeof outputs / sizeof outputs[0]; k++) rs_fuzz_unlink(outputs[k]);
    return 0;
}
