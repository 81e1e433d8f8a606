/* cli_help.c: `raystep --help` (the commands) and `raystep COMMAND --help` (its options).
 * Lesson: none. Every sentence is its own string, ready to be wrapped in gettext. */
#include "cli_int.h"
#include "i18n.h"

#include <string.h>

/* The width of the option column: "  -o, --output TRACE.json" and its padding. */
enum { OPTION_COLUMN = 28, LINE_WIDTH = 79 };

static const char stdin_note[] =
    N_("SCENE.json may be - to read the scene from standard input; mesh files are then\n"
       "found relative to the current folder.\n");
static const char diff_exit_note[] =
    N_("Exit status: 0 the same hit, 1 different hits, 2 trouble (bad usage, a file that cannot be\n"
       "read or is not a trace).\n");
static const char exit_note[] = N_("Exit status: 0 success, 1 run-time failure (I/O), 2 bad usage or invalid scene.\n");

static size_t display_width(const char *s)
{
    return rs_text_columns(s, strlen(s));
}

void rs_cli_print_overview(FILE *out)
{
    fputs(_("usage: raystep COMMAND SCENE.json [options]\n"), out);
    /* "usage: " and its translation ("uso: ") have different widths: align under it. */
    const int indent = (int)display_width(_("usage: "));
    for (int k = 0; k < RS_CMD_COUNT; k++)
        fprintf(out, "%*sraystep %-6s %s\n", indent, "", rs_cli_commands[k].name, _(rs_cli_commands[k].usage));
    fprintf(out, "%*s%s\n\n", indent, "", _("raystep help COMMAND | --help | --version"));
    fputs(_("commands:\n"), out);
    for (int k = 0; k < RS_CMD_COUNT; k++)
        fprintf(out, "  %-14s %s\n", rs_cli_commands[k].name, _(rs_cli_commands[k].summary));
    const char *help_word = _("help COMMAND");
    fprintf(out, "  %s%*s %s\n\n", help_word, 14 - (int)display_width(help_word), "",
            _("the options of COMMAND (the same as raystep COMMAND --help)"));
    fputs(_(stdin_note), out);
    fputs(_(exit_note), out);
    fputs(_("The manual: man raystep.\n"), out);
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
    const char *p = _(e->help);
    while (*p != '\0') {
        size_t word = strcspn(p, " ");
        const int word_width = (int)rs_text_columns(p, word);
        if (column > OPTION_COLUMN && column + 1 + word_width > LINE_WIDTH) {
            fprintf(out, "\n%*s", OPTION_COLUMN, "");
            column = OPTION_COLUMN;
        } else if (column > OPTION_COLUMN) {
            fputc(' ', out);
            column++;
        }
        fwrite(p, 1, word, out);
        column += word_width;
        p += word;
        while (*p == ' ') p++;
    }
    fputc('\n', out);
}

void rs_cli_print_command_help(rs_cli_command cmd, FILE *out)
{
    const rs_cli_command_info *info = &rs_cli_commands[cmd];
    fprintf(out, _("usage: raystep %s %s\n\n"), info->name, _(info->usage));
    fprintf(out, "%s\n\n", _(info->about));
    fputs(_("options:\n"), out);
    for (int k = 0; k < info->n_entries; k++) print_entry(&info->entries[k], out);
    fputs("\n", out);
    /* diff reads traces, not a scene, and its exit status is its verdict (in its about). */
    if (cmd == RS_CMD_DIFF) {
        fputs(_(diff_exit_note), out);
        return;
    }
    fputs(_(stdin_note), out);
    fputs(_(exit_note), out);
}
