/* cli_stdio.c: the standard streams on the command line: a scene read from `-`,
 * binary output to `-o -` refused on a terminal.
 * Lesson: none; `generate | raystep render - -o - | display` works like other tools. */
#include "cli.h"
#include "i18n.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A scene is at most 64 MiB (scene.c refuses more, naming the limit): read one byte
 * beyond, so that a longer input is refused rather than cut. */
#define STDIN_SCENE_CAP ((64L * 1024 * 1024) + 1)

static const char stdin_name[] = "<stdin>";

bool rs_cli_is_stdout(const char *path)
{
    return path != NULL && strcmp(path, "-") == 0;
}

const char *rs_cli_scene_name(const rs_cli *c)
{
    return strcmp(c->scene_path, "-") == 0 ? stdin_name : c->scene_path;
}

/* All of standard input, up to STDIN_SCENE_CAP bytes, NUL-terminated; NULL with err. */
static char *read_stdin(size_t *len, rs_error *err)
{
    size_t cap = 1 << 16, n = 0;
    char *text = malloc(cap + 1);
    while (text != NULL) {
        if (n == cap) {
            if (cap >= (size_t)STDIN_SCENE_CAP) break;
            size_t grown_cap = 2 * cap < (size_t)STDIN_SCENE_CAP ? 2 * cap : (size_t)STDIN_SCENE_CAP;
            char *grown = realloc(text, grown_cap + 1);
            if (grown == NULL) {
                free(text);
                text = NULL;
                break;
            }
            text = grown;
            cap = grown_cap;
        }
        size_t got = fread(text + n, 1, cap - n, stdin);
        n += got;
        if (got == 0) break;
    }
    if (text == NULL) {
        rs_error_set(err, RS_ERR_RUNTIME, stdin_name, NULL, "out of memory");
        return NULL;
    }
    if (ferror(stdin)) {
        int e = errno != 0 ? errno : EIO;
        free(text);
        rs_error_set(err, RS_ERR_RUNTIME, stdin_name, NULL, "cannot read: %s", strerror(e));
        return NULL;
    }
    text[n] = '\0';
    *len = n;
    return text;
}

rs_scene *rs_cli_load_scene(const rs_cli *c, FILE *warnings, rs_error *err)
{
    if (strcmp(c->scene_path, "-") != 0) return rs_scene_load(c->scene_path, warnings, err);
    size_t len = 0;
    char *text = read_stdin(&len, err);
    if (text == NULL) return NULL;
    /* "<stdin>" has no folder part: mesh files resolve against the current folder. */
    rs_scene *scene = rs_scene_parse_bytes(text, len, stdin_name, warnings, err);
    free(text);
    return scene;
}

/* One output of the command: the option that names it, its path, whether it is binary. */
typedef struct stdout_user {
    const char *option;
    const char *path;     /* "-" for standard output */
    const char *binary;   /* what it is when binary ("a PNG image"), NULL for text */
} stdout_user;

int rs_cli_check_stdout(const rs_cli *c)
{
    stdout_user users[4];
    int n = 0;
    switch (c->command) {
    case RS_CMD_RENDER:
        users[n++] = (stdout_user){"-o", c->output, N_("a PNG image")};
        users[n++] = (stdout_user){"--heatmap", c->heatmap, N_("a PNG image")};
        users[n++] = (stdout_user){"--stats", c->stats, NULL};
        break;
    case RS_CMD_TRACE:
    case RS_CMD_LOCATE:
        /* Without -o the trace goes to standard output, unless only a page was asked for. */
        users[n++] = (stdout_user){"-o", c->output == NULL && c->html == NULL ? "-" : c->output, NULL};
        users[n++] = (stdout_user){"--html", c->html, NULL};
        break;
    case RS_CMD_BENCH:
        users[n++] = (stdout_user){N_("the JSON result"), "-", NULL};
        users[n++] = (stdout_user){"--dump-hits", c->dump_hits, N_("binary hits")};
        break;
    case RS_CMD_SERVE:
    case RS_CMD_DIFF:
    case RS_CMD_COUNT: break;
    }
    const stdout_user *first = NULL;
    for (int k = 0; k < n; k++) {
        if (!rs_cli_is_stdout(users[k].path)) continue;
        if (first != NULL)
            return rs_cli_usage_error(c->command_name, "%s and %s cannot both go to standard output (-)", _(first->option),
                                      _(users[k].option));
        first = &users[k];
    }
    if (first != NULL && first->binary != NULL && isatty(STDOUT_FILENO)) {
        fprintf(stderr, _("raystep: %s -: standard output is a terminal; not writing %s there\n"
                          "(redirect it to a file or a pipe, or give %s FILE)\n"), first->option, _(first->binary), first->option);
        return 2;
    }
    return RS_CLI_RUN;
}
