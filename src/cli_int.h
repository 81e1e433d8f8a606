/* cli_int.h: the command line's tables, shared by cli_parse.c, cli_help.c and the
 * tests: every command, every option, and which command takes which.
 * Lesson: none. Each help text is one string (one per option, per command) so that a
 * later translation can wrap each in gettext. */
#ifndef RS_CLI_INT_H
#define RS_CLI_INT_H

#include <stdbool.h>
#include "cli.h"

/* An option's id: its short letter when it has one, else a number above any char. */
typedef enum rs_opt_id {
    RS_OPT_OUTPUT = 'o',
    RS_OPT_PIXEL = 'p',
    RS_OPT_SIZE = 's',
    RS_OPT_THREADS = 'j',
    RS_OPT_QUIET = 'q',
    RS_OPT_HELP = 'h',
    RS_OPT_ACCEL = 256,
    RS_OPT_GRID_RES,
    RS_OPT_BSP_PLANES,
    RS_OPT_OCTREE_DEPTH,
    RS_OPT_OCTREE_LEAF,
    RS_OPT_SPHERE,
    RS_OPT_TRIANGLE,
    RS_OPT_SPP,
    RS_OPT_STATS,
    RS_OPT_HEATMAP,
    RS_OPT_HEATMAP_MAX,
    RS_OPT_MAX_STEPS,
    RS_OPT_HTML,
    RS_OPT_POINT,
    RS_OPT_REPS,
    RS_OPT_RAYS,
    RS_OPT_DUMP_HITS,
    RS_OPT_PORT,
    RS_OPT_HOST,
    RS_OPT_OPEN,
    RS_OPT_WRITABLE,
    RS_OPT_JSON,
    RS_OPT_ALL,
    RS_OPT_COMPARE
} rs_opt_id;

/* One long option (and its short letter, if any). */
typedef struct rs_cli_option {
    const char *name;       /* without the dashes: "pixel" */
    rs_opt_id id;
    bool takes_value;
} rs_cli_option;

/* One line of a command's help: an option it takes, with what that option means there. */
typedef struct rs_cli_entry {
    rs_opt_id id;
    const char *value;      /* the value's placeholder ("I,J"), NULL for a flag */
    const char *help;       /* one sentence or two, unwrapped (cli_help.c wraps it) */
} rs_cli_entry;

typedef struct rs_cli_command_info {
    const char *name;       /* "render" */
    const char *usage;      /* "SCENE.json -o OUT.png [options]" */
    const char *summary;    /* one line for `raystep --help` */
    const char *about;      /* a paragraph for `raystep COMMAND --help` */
    const rs_cli_entry *entries;
    int n_entries;
} rs_cli_command_info;

extern const rs_cli_option rs_cli_options[];
extern const int rs_cli_n_options;
extern const rs_cli_command_info rs_cli_commands[RS_CMD_COUNT];

/* The option with this id, or with this long name (no dashes); NULL when none. */
const rs_cli_option *rs_cli_option_by_id(int id);
const rs_cli_option *rs_cli_option_by_name(const char *name);
/* The command named name, or -1. */
int rs_cli_command_by_name(const char *name);
/* Whether command cmd takes option id. */
bool rs_cli_command_takes(rs_cli_command cmd, int id);

/* Help texts (cli_help.c). */
void rs_cli_print_overview(FILE *out);
void rs_cli_print_command_help(rs_cli_command cmd, FILE *out);

/* Option values (cli_values.c): whole numbers in [lo, hi], "A<sep>B", "A,B,C", "X,Y,Z". */
bool rs_cli_parse_long(const char *s, long lo, long hi, long *out);
bool rs_cli_parse_pair(const char *s, char sep, long lo, long hi, long *a, long *b);
bool rs_cli_parse_triple(const char *s, long lo, long hi, long out[3]);
bool rs_cli_parse_point(const char *s, rs_vec3 *out);

/* Every option's default (cli_values.c): what a command runs with when not told. */
void rs_cli_set_defaults(rs_cli *c);
/* Checks option id's value v and takes it into c (c->command decides whether --accel
 * all is taken). False with err (status 2) holding the option's message, English
 * translated: "--accel wants list, bounds, bvh, grid, octree or bsp, got 'kd'". */
bool rs_cli_take_value(rs_cli *c, int id, const char *v, rs_error *err);

#define RS_VERSION "0.1.0"

#endif
