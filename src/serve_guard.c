/* serve_guard.c: which mesh files a served scene may name. A scene sent to the server
 * (PUT /api/scene) or edited under it must not make it read any file of the machine:
 * a mesh is read only from under the scene's own folder (with a lessons folder: from
 * under that folder, where lessons share meshes), or the shared meshes' folder when
 * RAYSTEP_MESHES names one, after every symbolic link is followed; an absolute
 * path is refused. The refusal names the field, never the file's contents (it is not
 * opened). Lesson: none. */
#define _DEFAULT_SOURCE /* realpath */
#include "serve_int.h"

#include <cJSON.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

/* Whether real path p lies in folder root (itself a real path). */
static bool under(const char *p, const char *root)
{
    const size_t n = strlen(root);
    if (n == 1 && root[0] == '/') return true;
    return strncmp(p, root, n) == 0 && (p[n] == '/' || p[n] == '\0');
}

static bool refuse(rs_error *err, const char *scene_path, int k, const char *why, const char *file)
{
    char path[64];
    snprintf(path, sizeof path, "objects[%d].file", k);
    rs_error_set(err, 2, scene_path, path, "%s: \"%.200s\" (raystep serve reads meshes only from under the served folder%s)",
                 why, file, getenv("RAYSTEP_MESHES") != NULL ? " or RAYSTEP_MESHES" : "");
    return false;
}

/* The folder of a file's path: "a/b/scene.json" gives "a/b", "scene.json" ".". */
static void folder_of(const char *file, char *out, size_t size)
{
    const char *slash = strrchr(file, '/');
    if (slash == NULL) snprintf(out, size, ".");
    else if (slash == file) snprintf(out, size, "/");
    else snprintf(out, size, "%.*s", (int)(slash - file), file);
}

bool rs_serve_meshes_inside(const char *scene_path, const char *allowed, const char *text, size_t len, rs_error *err)
{
    cJSON *root = cJSON_ParseWithLength(text, len);
    if (root == NULL) return true; /* not JSON: the scene loader says where, reading no mesh */
    char folder[PATH_MAX], scene_dir[PATH_MAX], allowed_dir[PATH_MAX], shared[PATH_MAX];
    folder_of(scene_path, folder, sizeof folder);
    bool ok = realpath(folder, scene_dir) != NULL && realpath(allowed != NULL ? allowed : folder, allowed_dir) != NULL;
    const char *env = getenv("RAYSTEP_MESHES");
    const bool have_shared = env != NULL && realpath(env, shared) != NULL;
    const cJSON *objects = cJSON_GetObjectItemCaseSensitive(root, "objects");
    int k = 0;
    const cJSON *o;
    if (!cJSON_IsArray(objects)) objects = NULL;
    cJSON_ArrayForEach(o, objects)
    {
        const cJSON *file = cJSON_GetObjectItemCaseSensitive(o, "file");
        if (ok && cJSON_IsString(file) && file->valuestring != NULL) {
            const char *f = file->valuestring;
            char joined[PATH_MAX * 2], real[PATH_MAX];
            snprintf(joined, sizeof joined, "%s/%s", scene_dir, f);
            if (f[0] == '/') ok = refuse(err, scene_path, k, "an absolute mesh path", f);
            else if (realpath(joined, real) == NULL) ok = true; /* missing: the loader says so */
            else if (!under(real, allowed_dir) && !(have_shared && under(real, shared)))
                ok = refuse(err, scene_path, k, "a mesh outside the served folder", f);
        }
        k++;
    }
    if (!ok && err->msg[0] == '\0') rs_error_set(err, 1, scene_path, NULL, "cannot resolve the scene's folder");
    cJSON_Delete(root);
    return ok;
}
