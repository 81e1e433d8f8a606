/* fuzz_accel.c: libFuzzer property target: for each scene the reader accepts, every
 * accelerator returns exactly the hit of brute force (accel_check.h).
 * Issue 19: "every accelerator returns the hit of list". */
#include "fuzz_util.h"

#include "accel_check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[PATH_MAX + 64];
    rs_fuzz_path("s/scene.json", path, sizeof path);
    char *text = rs_fuzz_cstr(data, size);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(text, path, NULL, &err);
    free(text);
    if (scene == NULL) return 0;
    rs_fuzz_check_accelerators(scene);
    rs_scene_destroy(scene);
    return 0;
}
