/* serve_lesson.c: a lesson as `raystep serve`'s studio shows it: its lesson.json with the
 * strings the lessons' build filled in. A lesson's texts quote numbers of its traces as
 * placeholders ("{centre@image.0}", lessons/placeholders.js) that lessons/make_traces.js
 * fills when it builds the lessons, writing the filled texts into traces/index.js beside
 * lessons/ (in the tree, and in an installed share/raystep alike). The static viewer reads
 * that file; the studio gets the same texts from here, so it never shows a placeholder
 * where the viewer shows its number. Without a built index (a user's own lessons folder),
 * or when it does not know the lesson, lesson.json is served as it is.
 * Lesson: none. */
#include "serve_api.h"

#include <cjson/cJSON.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"

/* traces/index.js is one assignment of a JSON array ("window.RS_TRACES = [...];"), which
 * holds every lesson trace too: a few MB, well under this. */
#define RS_INDEX_MAX_BYTES (256L << 20)

/* The key make_traces.js gives a trace (placeholders.js traceKey): its name, or the English
 * of a {pt, en} name. */
static const char *trace_key(const cJSON *name)
{
    if (cJSON_IsString(name)) return name->valuestring;
    const cJSON *en = cJSON_GetObjectItemCaseSensitive(name, "en");
    return cJSON_IsString(en) ? en->valuestring : NULL;
}

/* Replaces (or adds) lesson[key] by a copy of from[key], when from has it. */
static void take(cJSON *lesson, const cJSON *from, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(from, key);
    if (v == NULL || cJSON_IsNull(v)) return;
    cJSON *copy = cJSON_Duplicate(v, true);
    if (copy == NULL) return;
    if (cJSON_HasObjectItem(lesson, key)) cJSON_ReplaceItemInObjectCaseSensitive(lesson, key, copy);
    else cJSON_AddItemToObject(lesson, key, copy);
}

/* The built index's entries (one per trace), or NULL. */
static cJSON *read_index(const char *lesson_dir)
{
    char path[4200];
    if (snprintf(path, sizeof path, "%s/../../traces/index.js", lesson_dir) >= (int)sizeof path) return NULL;
    rs_error err = {0};
    long size = 0;
    char *text = rs_read_text_file(path, RS_INDEX_MAX_BYTES, &size, &err);
    if (text == NULL) return NULL;
    const char *eq = strchr(text, '=');
    cJSON *list = eq != NULL ? cJSON_ParseWithOpts(eq + 1, NULL, false) : NULL;
    free(text);
    if (list != NULL && !cJSON_IsArray(list)) {
        cJSON_Delete(list);
        list = NULL;
    }
    return list;
}

char *rs_built_lesson(const char *lesson_path, const char *raw)
{
    /* lessons/NAME/lesson.json: NAME is the index entries' "lesson". */
    char dir[4096];
    const char *slash = strrchr(lesson_path, '/');
    if (slash == NULL || (size_t)(slash - lesson_path) >= sizeof dir) return NULL;
    memcpy(dir, lesson_path, (size_t)(slash - lesson_path));
    dir[slash - lesson_path] = '\0';
    const char *name = strrchr(dir, '/') != NULL ? strrchr(dir, '/') + 1 : dir;

    cJSON *index = read_index(dir);
    if (index == NULL) return NULL;
    cJSON *lesson = cJSON_Parse(raw);
    if (!cJSON_IsObject(lesson)) {   /* not a lesson: served as it is, and its error shown there */
        cJSON_Delete(lesson);
        cJSON_Delete(index);
        return NULL;
    }
    char *out = NULL;
    bool known = false;
    const cJSON *entry;
    cJSON_ArrayForEach(entry, index) {
        const cJSON *of = cJSON_GetObjectItemCaseSensitive(entry, "lesson");
        if (!cJSON_IsString(of) || strcmp(of->valuestring, name) != 0) continue;
        if (!known) {
            /* The lesson's own strings are the same in each of its entries. */
            take(lesson, entry, "title");
            take(lesson, entry, "text");
            take(lesson, entry, "asides");
            known = true;
        }
        const char *key = trace_key(cJSON_GetObjectItemCaseSensitive(entry, "name"));
        cJSON *t;
        cJSON_ArrayForEach(t, cJSON_GetObjectItemCaseSensitive(lesson, "traces")) {
            const char *k = trace_key(cJSON_GetObjectItemCaseSensitive(t, "name"));
            if (key != NULL && k != NULL && strcmp(key, k) == 0) take(t, entry, "caption");
        }
    }
    if (known) out = cJSON_PrintUnformatted(lesson);
    cJSON_Delete(lesson);
    cJSON_Delete(index);
    return out;
}
