/* cli.h: the raystep command line, parsed: which command, which scene, which options.
 * Lesson: none; `raystep render SCENE.json -o OUT.png` is how every lesson is run.
 *
 * cli_parse.c reads argv with getopt_long against the tables of cli_options.c,
 * cli_values.c checks option values (WxH, I,J, X,Y,Z, ranges), cli_help.c prints
 * `raystep --help` and `raystep COMMAND --help`, cli_stdio.c holds the standard
 * streams (a scene from `-`, a PNG to `-o -`). main.c runs the commands. */
#ifndef RS_CLI_H
#define RS_CLI_H

#include <stdbool.h>
#include <stdio.h>

#include "accel/accel.h"
#include "error.h"
#include "render.h"
#include "scene.h"
#include "vec3.h"

typedef enum rs_cli_command {
    RS_CMD_RENDER,
    RS_CMD_TRACE,
    RS_CMD_BENCH,
    RS_CMD_LOCATE,
    RS_CMD_SERVE,
    RS_CMD_DIFF,
    RS_CMD_COUNT
} rs_cli_command;

typedef struct rs_cli {
    rs_cli_command command;
    const char *command_name; /* "render", "trace", "bench", "locate", "serve" or "diff" */
    const char *scene_path;   /* "-": standard input; diff: the first trace */
    const char *second_path;  /* diff: the second trace */
    bool json;                /* diff --json */
    bool all_rows;            /* diff --all */
    const char *output;       /* "-": standard output */
    const char *html;         /* trace, locate: standalone viewer page */
    const char *compare;      /* trace --compare: the options of the second trace, one word */
    const char *stats;        /* render: statistics file */
    const char *heatmap;      /* render: cost image */
    long heatmap_max;         /* render: the cost at the top of the scale (0: the image's maximum) */
    const char *rays;         /* bench: rays file */
    const char *dump_hits;    /* bench: hits file */
    int reps;                 /* bench: timed passes */
    int width, height;        /* 0: from the scene */
    rs_accel_kind accel;
    rs_accel_options accel_opt; /* --grid-res and the other build options */
    rs_methods methods;
    int spp;
    int threads;              /* 0: all cores */
    bool quiet;
    bool have_pixel;
    bool accel_all;           /* trace --accel all */
    bool have_accel;
    bool have_point;          /* locate --point */
    rs_vec3 point;
    int pixel_i, pixel_j;
    long max_steps;
    int port;                 /* serve: TCP port (0: the system picks one) */
    const char *host;         /* serve: address to listen on */
    bool open_browser;        /* serve --open */
    bool writable;            /* serve --writable: PUT /api/scene may write the scene file */
} rs_cli;

/* What rs_cli_parse leaves to the caller. */
enum { RS_CLI_RUN = -1 };

/* Parses argv (argv[1] the command) into c. Returns RS_CLI_RUN when the command is to
 * run, or the exit status when parsing ends the program: 0 after printing a help text
 * or the version, 2 after printing a usage error to stderr. Safe to call again in the
 * same process (getopt's state is reset each time). */
int rs_cli_parse(int argc, char **argv, rs_cli *c);

/* trace --compare OPTIONS: into b, a copy of a with OPTIONS (a->compare, one argument
 * of blank-separated options) applied on top, only those that change how the ray is
 * tested (--accel but all, its build options, --sphere, --triangle). Returns
 * RS_CLI_RUN, or 2 after printing a usage error as rs_cli_parse does. */
int rs_cli_compare(const rs_cli *a, rs_cli *b);

/* Prints "raystep: MESSAGE" and "(see raystep COMMAND --help)" to stderr; returns 2.
 * command may be NULL (then "(see raystep --help)"). */
int rs_cli_usage_error(const char *command, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The scene of c->scene_path, or standard input when it is "-" (mesh files are then
 * found relative to the current folder). NULL with err on failure. */
rs_scene *rs_cli_load_scene(const rs_cli *c, FILE *warnings, rs_error *err);

/* The name the scene goes by in messages and traces: "<stdin>" for "-". */
const char *rs_cli_scene_name(const rs_cli *c);

/* True when path means standard output ("-"). */
bool rs_cli_is_stdout(const char *path);

/* Before any work: at most one output may be standard output ("-", or a trace's and
 * bench's default), and a binary one (a PNG, --dump-hits) not when it is a terminal,
 * where it would fill the screen with bytes. RS_CLI_RUN, or 2 after a message. */
int rs_cli_check_stdout(const rs_cli *c);

#endif
