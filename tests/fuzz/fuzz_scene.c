/* fuzz_scene.c: libFuzzer target for the scene reader: JSON text through
 * rs_scene_parse (syntax, validation, meshes named by the scene, transforms).
 * Issue 19: bad input gets a message and status 2, never a crash or UB. */
#include "fuzz_util.h"

#include "../../src/scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[PATH_MAX + 64];
    rs_fuzz_path("s/scene.json", path, sizeof path);
    char *text = rs_fuzz_cstr(data, size);
    rs_error err = {0};
    rs_scene *scene = rs_scene_parse(text, path, rs_fuzz_sink(), &err);
    /* Either a scene or an error with a message and an exit status: never neither. */
    if (scene == NULL && (err.status == 0 || err.msg[0] == '\0')) {
        fprintf(stderr, "rs_scene_parse failed with status %d and message \"%s\"\n", err.status, err.msg);
        abort();
    }
    if (scene != NULL) {
        /* What the loader promises (scene.h): every primitive names a valid object and
         * material, every triangle valid vertices and a positive area. */
        for (int k = 0; k < scene->n_prims; k++) {
            const int o = scene->prim_object[k];
            if (o < 0 || o >= scene->n_objects || scene->objects[o].material < 0 ||
                scene->objects[o].material >= scene->n_materials)
                abort();
        }
        for (int t = 0; t < scene->n_tris; t++) {
            const rs_tri *tr = &scene->tris[t];
            /* A positive area, or a degenerate mesh face kept with nothing to hit (mesh.c:
             * area, N and d all 0), as a mesh placed 2e16 away collapses its faces to. */
            const bool degenerate = tr->area == 0.0 && tr->N.x == 0.0 && tr->N.y == 0.0 && tr->N.z == 0.0 && tr->d == 0.0;
            if (!(tr->area > 0) && !degenerate) abort();
            for (int i = 0; i < 3; i++)
                if (tr->v[i] < 0 || tr->v[i] >= scene->n_vertices) abort();
        }
    }
    rs_scene_destroy(scene);
    free(text);
    return 0;
}
