/* fuzz_util.h: what the libFuzzer targets share: a scratch folder (with small meshes
 * under the names the lesson scenes use), the input as a C string, a sink for warnings.
 * Issue 19 ("impossible to break"): every target is also replayed by replay.c. */
#ifndef RS_FUZZ_UTIL_H
#define RS_FUZZ_UTIL_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A tetrahedron with vertex normals, a quad face (fan-triangulated) and a negative
 * index: small enough to keep each run fast, and every face kind the reader knows. */
#define RS_FUZZ_MESH                                                                                       \
    "# fuzz mesh\n"                                                                                         \
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 0\n"                                                          \
    "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\nvn 1 1 1\n"                                                           \
    "f 1//1 3//1 2//1\nf 1//2 2//2 4//2\nf 1 4 3\nf 2 5 -2\nf 2 3 5 4\n"

/* The scratch folder's name, "" until made. */
static inline char *rs_fuzz_root_buf(void)
{
    static char root[PATH_MAX];
    return root;
}
#define rs_fuzz_root (rs_fuzz_root_buf())

static inline void rs_fuzz_put(const char *rel, const char *text, size_t len)
{
    char path[PATH_MAX + 64];
    snprintf(path, sizeof path, "%s/%s", rs_fuzz_root, rel);
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(text, 1, len, f) != len || fclose(f) != 0) {
        perror(path);
        abort();
    }
}

static inline void rs_fuzz_unlink(const char *rel)
{
    char path[PATH_MAX + 64];
    snprintf(path, sizeof path, "%s/%s", rs_fuzz_root, rel);
    unlink(path);
    rmdir(path);
}

static inline void rs_fuzz_cleanup(void)
{
    /* Every file the targets write into the scratch folder, then the folders. */
    static const char *const files[] = {
        "s/ring.obj", "s/torus.obj", "s/scene.json", "s/out.png", "s/heat.png", "s/stats.json", "s/trace.json",
        "s/page.html", "s/hits.bin", "s/rays.bin", "13-triangle-mesh/torus.obj", "14-bounding-volumes/ring.obj",
        "13-triangle-mesh", "14-bounding-volumes", "s", ""};
    if (rs_fuzz_root[0] == '\0') return;
    for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) rs_fuzz_unlink(files[k]);
    rs_fuzz_root[0] = '\0';
}

/* The scratch folder, made once: ROOT/s is where a scene lives, so that its
 * "ring.obj", "torus.obj", "../13-triangle-mesh/torus.obj" and
 * "../14-bounding-volumes/ring.obj" (the lessons' meshes) all name the small mesh. */
static inline const char *rs_fuzz_dir(void)
{
    if (rs_fuzz_root[0] != '\0') return rs_fuzz_root;
    const char *tmp = getenv("TMPDIR");
    snprintf(rs_fuzz_root, PATH_MAX, "%s/raystep-fuzz-XXXXXX", tmp != NULL && *tmp != '\0' ? tmp : "/tmp");
    if (mkdtemp(rs_fuzz_root) == NULL) {
        perror(rs_fuzz_root);
        abort();
    }
    char sub[PATH_MAX + 64];
    const char *dirs[] = {"s", "13-triangle-mesh", "14-bounding-volumes"};
    for (int k = 0; k < 3; k++) {
        snprintf(sub, sizeof sub, "%s/%s", rs_fuzz_root, dirs[k]);
        if (mkdir(sub, 0700) != 0) {
            perror(sub);
            abort();
        }
    }
    const char *meshes[] = {"s/ring.obj", "s/torus.obj", "13-triangle-mesh/torus.obj", "14-bounding-volumes/ring.obj"};
    for (int k = 0; k < 4; k++) rs_fuzz_put(meshes[k], RS_FUZZ_MESH, sizeof RS_FUZZ_MESH - 1);
    atexit(rs_fuzz_cleanup);
    return rs_fuzz_root;
}

/* The path of a file in the scratch folder (a static buffer per name: callers keep a few). */
static inline const char *rs_fuzz_path(const char *rel, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s/%s", rs_fuzz_dir(), rel);
    return buf;
}

/* The input as a NUL-terminated string (NULs inside stay: the reader stops at the first). */
static inline char *rs_fuzz_cstr(const uint8_t *data, size_t size)
{
    char *s = malloc(size + 1);
    if (s == NULL) abort();
    memcpy(s, data, size);
    s[size] = '\0';
    return s;
}

/* Where warnings go: nowhere, but through the code that prints them. */
static inline FILE *rs_fuzz_sink(void)
{
    static FILE *sink;
    if (sink == NULL) sink = fopen("/dev/null", "w");
    if (sink == NULL) abort();
    return sink;
}

#endif
