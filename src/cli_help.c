/* cli_help.c: `raystep --help` (the commands) and `raystep COMMAND --help` (its options).
 * Lesson: none. Every sentence is its own string, ready to be wrapped in gettext. */
#include "cli_int.h"

#include <string.h>

/* The width of the option column: "  -o, --output TRACE.json" and its padding. */
enum { OPTION_COLUMN = 28, LINE_WIDTH = 79 };

static const char stdin_note[] =
    "SCENE.json may be - to read the scene from standard input; mesh files are then\n"
    "found relative to the current folder.\n";
static const char exit_note[] = "Exit status: 0 success, 1 run-time failure (I/O), 2 bad usage or invalid scene.\n";

void rs_cli_print_overview(FILE *out)
{
    fputs("usage: raystep COMMAND SCENE.json [options]\n", out);
    for (int k = 0; k < RS_CMD_COUNT; k++)
        fprintf(out, "       raystep %-6s %s\n", rs_cli_commands[k].name, rs_cli_commands[k].usage);
    fputs("       raystep help COMMAND | --help | --version\n\n", out);
    fputs("commands:\n", out);
    for (int k = 0; k < RS_CMD_COUNT; k++)
        fprintf(out, "  %-14s %s\n", rs_cli_commands[k].name, rs_cli_commands[k].summary);
    fprintf(out, "  %-14s %s\n\n", "help COMMAND", "the options of COMMAND (the same as raystep COMMAND --help)");
    fputs(stdin_note, out);
    fputs(exit_note, out);
    fputs("The manual: man raystep.\n", out);
}

/* "  -o, --output OUT.png" or "      --accel KIND", padded, then the help, wrapped at
 * word boundaries to fit the line (translations differ in length; none is pre-wrapped). */
static void print_entry(const rs_cli_entry *e, FILE *out)
{
    const rs_cli_option *o = rs_cli_option_by_id((int)e->id);
    char left[64];
    if (e->id < 256)
        snprintf(left, sizeof left, "  -%c, --%s%s%s", (char)e->id, o->name, e->value ? " " : "", e->value ? e->value : "");
    else
        snprintf(left, sizeof left, "      --%s%s%s", o->name, e->value ? " " : "", e->value ? e->value : "");
    if (strlen(left) + 2 > OPTION_COLUMN) fprintf(out, "%s\n%*s", left, OPTION_COLUMN, "");
    else fprintf(out, "%-*s", OPTION_COLUMN, left);
    int column = OPTION_COLUMN;
    const char *p = e->help;
    while (*p != '\0') {
        size_t word = strcspn(p, " ");
        if (column > OPTION_COLUMN && column + 1 + (int)word > LINE_WIDTH) {
            fprintf(out, "\n%*s", OPTION_COLUMN, "");
            column = OPTION_COLUMN;
        } else if (column > OPTION_COLUMN) {
            fputc(' ', out);
            column++;
        }
        fwrite(p, 1, word, out);
        column += (int)word;
        p += word;
        while (*p == ' ') p++;
    }
    fputc('\n', out);
}

void rs_cli_print_command_help(rs_cli_command cmd, FILE *out)
{
    const rs_cli_command_info *info = &rs_cli_commands[cmd];
    fprintf(out, "usage: raystep %s %s\n\n", info->name, info->usage);
    fprintf(out, "%s\n\n", info->about);
    fputs("options:\n", out);
    for (int k = 0; k < info->n_entries; k++) print_entry(&info->entries[k], out);
    fputs("\n", out);
    fputs(stdin_note, out);
    fputs(exit_note, out);
}
