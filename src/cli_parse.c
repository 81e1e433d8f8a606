/* cli_parse.c: argv to rs_cli, with getopt_long over the tables of cli_options.c.
 * Lesson: none. The conventions of GNU tools: --opt=value or --opt value, short forms
 * (-o, -p, -s, -j, -q, -h), unambiguous abbreviations, `--` ends the options, and an
 * unknown option is answered with the nearest one ("did you mean --pixel?"). */
#include "cli_int.h"

#include <getopt.h>
#include <stdarg.h>
#include <string.h>

#include "i18n.h"
#include "suggest.h"

/* The line after every usage error: where the right usage is told. */
static int see_help(const char *command)
{
    if (command != NULL) fprintf(stderr, _("(see raystep %s --help)\n"), command);
    else fputs(_("(see raystep --help)\n"), stderr);
    return 2;
}

int rs_cli_usage_error(const char *command, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("raystep: ", stderr);
    vfprintf(stderr, _(fmt), ap);
    va_end(ap);
    fputc('\n', stderr);
    return see_help(command);
}

/* The option word as typed, up to any "=value": "--pixle=3" gives "--pixle". */
static void typed_name(const char *arg, char *out, size_t size)
{
    size_t n = strcspn(arg, "=");
    if (n >= size) n = size - 1;
    memcpy(out, arg, n);
    out[n] = '\0';
}

/* The first other command that takes option id, or -1. */
static int owner_elsewhere(rs_cli_command cmd, int id)
{
    for (int k = 0; k < RS_CMD_COUNT; k++)
        if (k != (int)cmd && rs_cli_command_takes((rs_cli_command)k, id)) return k;
    return -1;
}

/* getopt_long answered '?': say what was wrong with the word it stopped at. */
static int bad_option(rs_cli_command cmd, const char *arg, int opt)
{
    const char *cname = rs_cli_commands[cmd].name;
    if (strncmp(arg, "--", 2) != 0) {
        /* A short option: -x, or one letter of a cluster such as -qx. */
        int other = owner_elsewhere(cmd, opt);
        if (other >= 0)
            return rs_cli_usage_error(cname, "unknown option '-%c' for %s (an option of %s)", opt, cname,
                                      rs_cli_commands[other].name);
        return rs_cli_usage_error(cname, "unknown option '-%c'", opt);
    }
    char typed[64];
    typed_name(arg, typed, sizeof typed);
    const char *name = typed + 2;
    const rs_cli_option *known = rs_cli_option_by_name(name);
    if (known != NULL && rs_cli_command_takes(cmd, (int)known->id) && !known->takes_value)
        return rs_cli_usage_error(cname, "option --%s takes no value, got '%s'", name, arg);
    if (known != NULL && !rs_cli_command_takes(cmd, (int)known->id))
        return rs_cli_usage_error(cname, "unknown option '%s' for %s (an option of %s)", typed, cname,
                                  rs_cli_commands[owner_elsewhere(cmd, (int)known->id)].name);
    /* An abbreviation of two or more of this command's options. */
    const rs_cli_command_info *info = &rs_cli_commands[cmd];
    char matches[256] = "";
    int n_matches = 0;
    const char *names[64];
    for (int k = 0; k < info->n_entries && k < 64; k++) {
        names[k] = rs_cli_option_by_id((int)info->entries[k].id)->name;
        if (*name != '\0' && strncmp(names[k], name, strlen(name)) == 0) {
            n_matches++;
            size_t used = strlen(matches);
            snprintf(matches + used, sizeof matches - used, "%s--%s", used > 0 ? ", " : "", names[k]);
        }
    }
    if (n_matches > 1) return rs_cli_usage_error(cname, "option '%s' is ambiguous: %s", typed, matches);
    const char *near = rs_suggest_nearest(name, names, info->n_entries < 64 ? info->n_entries : 64);
    if (near != NULL) return rs_cli_usage_error(cname, "unknown option '%s' (did you mean --%s?)", typed, near);
    return rs_cli_usage_error(cname, "unknown option '%s'", typed);
}


/* A command name that is none: the nearest one as a hint. */
static int unknown_command(const char *word)
{
    const char *names[RS_CMD_COUNT + 1];
    for (int k = 0; k < RS_CMD_COUNT; k++) names[k] = rs_cli_commands[k].name;
    names[RS_CMD_COUNT] = "help";
    const char *near = rs_suggest_nearest(word, names, RS_CMD_COUNT + 1);
    if (near != NULL)
        return rs_cli_usage_error(NULL, "unknown command '%s' (expected render, trace, bench, locate, serve or help; "
                                  "did you mean %s?)",
                                  word, near);
    return rs_cli_usage_error(NULL, "unknown command '%s' (expected render, trace, bench, locate, serve or help)", word);
}

/* `raystep`, `raystep --help`, `raystep help [COMMAND]`, `raystep --version`: an exit
 * status, or RS_CLI_RUN when argv[1] is a command to parse. */
static int top_level(int argc, char **argv)
{
    if (argc < 2) {
        rs_cli_print_overview(stderr);
        return 2;
    }
    const char *first = argv[1];
    if (strcmp(first, "--help") == 0 || strcmp(first, "-h") == 0 || strcmp(first, "help") == 0) {
        if (argc == 2 || strcmp(first, "help") != 0) {
            rs_cli_print_overview(stdout);
            return 0;
        }
        int cmd = rs_cli_command_by_name(argv[2]);
        if (cmd < 0) return unknown_command(argv[2]);
        if (argc > 3) return rs_cli_usage_error(NULL, "unexpected argument '%s'", argv[3]);
        rs_cli_print_command_help((rs_cli_command)cmd, stdout);
        return 0;
    }
    if (strcmp(first, "--version") == 0) {
        printf("raystep %s\n", RS_VERSION);
        return 0;
    }
    if (rs_cli_command_by_name(first) < 0) return unknown_command(first);
    return RS_CLI_RUN;
}

/* A word that is not an option: the scene (diff: the first trace, then the second).
 * False when the command takes no more of them. */
static bool take_argument(rs_cli *c, const char *word)
{
    if (c->scene_path == NULL) {
        c->scene_path = word;
        return true;
    }
    if (c->command == RS_CMD_DIFF && c->second_path == NULL) {
        c->second_path = word;
        return true;
    }
    return false;
}

/* The options --compare may change: those that change how the same ray is tested (the
 * accelerator and its build, the two methods), never which ray (the pixel, the size,
 * the samples), so that both traces are of one pixel and can be aligned. */
static bool comparable(int id)
{
    switch (id) {
    case RS_OPT_ACCEL: case RS_OPT_GRID_RES: case RS_OPT_BSP_PLANES: case RS_OPT_OCTREE_DEPTH:
    case RS_OPT_OCTREE_LEAF: case RS_OPT_SPHERE: case RS_OPT_TRIANGLE:
        return true;
    default:
        return false;
    }
}

int rs_cli_compare(const rs_cli *a, rs_cli *b)
{
    *b = *a;
    b->compare = NULL;
    const char *cname = a->command_name;
    /* OPTIONS is one argument: its words split at blanks (no value of these options
     * holds one), then read by getopt_long as the command line's own are. */
    char buf[1024];
    if (a->compare == NULL || strlen(a->compare) >= sizeof buf)
        return rs_cli_usage_error(cname, "--compare wants at most 1023 characters of options");
    memcpy(buf, a->compare, strlen(a->compare) + 1);
    char *words[64];
    int n = 0;
    words[n++] = (char *)"--compare";   /* where getopt expects the program's name */
    for (char *p = buf; *p != '\0';) {
        while (*p == ' ' || *p == '\t' || *p == '\n') *p++ = '\0';
        if (*p == '\0') break;
        if (n == 63) return rs_cli_usage_error(cname, "--compare wants at most 62 words of options");
        words[n++] = p;
        while (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\n') p++;
    }
    words[n] = NULL;
    if (n == 1) return rs_cli_usage_error(cname, "--compare wants options, e.g. --compare \"--sphere geometric\"");

    const rs_cli_command_info *info = &rs_cli_commands[a->command];
    struct option longopts[64];
    int nl = 0;
    for (int k = 0; k < info->n_entries && nl < 63; k++) {
        const rs_cli_option *o = rs_cli_option_by_id((int)info->entries[k].id);
        if (comparable((int)o->id))
            longopts[nl++] = (struct option){o->name, o->takes_value ? required_argument : no_argument, NULL, (int)o->id};
    }
    longopts[nl] = (struct option){NULL, 0, NULL, 0};
    optind = 0;
    opterr = 0;
    int opt;
    while ((opt = getopt_long(n, words, "-:", longopts, NULL)) != -1) {
        const char *word = words[optind - 1];
        if (opt == 1)
            return rs_cli_usage_error(cname, "--compare takes options only, got '%s'", optarg);
        if (opt == ':') {
            const rs_cli_option *o = rs_cli_option_by_id(optopt);
            return rs_cli_usage_error(cname, "option --%s needs a value", o != NULL ? o->name : "?");
        }
        if (opt == '?') {
            char typed[64];
            typed_name(word, typed, sizeof typed);
            const rs_cli_option *known = strncmp(typed, "--", 2) == 0 ? rs_cli_option_by_name(typed + 2) : rs_cli_option_by_id(optopt);
            if (known != NULL && rs_cli_command_takes(a->command, (int)known->id))
                return rs_cli_usage_error(cname, "--compare cannot change %s: it takes --accel, --grid-res, --bsp-planes, "
                                          "--octree-depth, --octree-leaf, --sphere and --triangle (how the same ray is tested)", typed);
            return bad_option(a->command, word, optopt);
        }
        rs_error err = {0};
        if (!rs_cli_take_value(b, opt, optarg, &err)) {
            fprintf(stderr, "raystep: %s\n", err.msg); /* translated by rs_error_set */
            return see_help(cname);
        }
        if (b->accel_all) return rs_cli_usage_error(cname, "--compare cannot take --accel all: trace --accel all compares the runs itself");
    }
    /* The words after a "--": not options, and --compare takes nothing else. */
    if (optind < n) return rs_cli_usage_error(cname, "--compare takes options only, got '%s'", words[optind]);
    return RS_CLI_RUN;
}

int rs_cli_parse(int argc, char **argv, rs_cli *c)
{
    rs_cli_set_defaults(c);
    int status = top_level(argc, argv);
    if (status != RS_CLI_RUN) return status;
    c->command = (rs_cli_command)rs_cli_command_by_name(argv[1]);
    c->command_name = rs_cli_commands[c->command].name;
    const rs_cli_command_info *info = &rs_cli_commands[c->command];

    /* getopt_long's tables for this command only, so that an abbreviation can only
     * mean one of its own options. "-" first: non-options come back in order as 1
     * (whatever POSIXLY_CORRECT says); ":" next: a missing value comes back as ':'. */
    struct option longopts[64];
    char shortopts[3 + (2 * 64) + 1] = "-:";
    size_t ns = 2;
    int n = 0;
    for (int k = 0; k < info->n_entries && n < 63; k++) {
        const rs_cli_option *o = rs_cli_option_by_id((int)info->entries[k].id);
        longopts[n++] = (struct option){o->name, o->takes_value ? required_argument : no_argument, NULL, (int)o->id};
        if (o->id < 256) {
            shortopts[ns++] = (char)o->id;
            if (o->takes_value) shortopts[ns++] = ':';
        }
    }
    longopts[n] = (struct option){NULL, 0, NULL, 0};
    shortopts[ns] = '\0';

    /* argv[1], the command, stands where getopt expects the program's name. optind = 0
     * makes glibc start afresh, so a second call in one process parses from the start. */
    int sub_argc = argc - 1;
    char **sub_argv = argv + 1;
    optind = 0;
    opterr = 0;
    int opt;
    while ((opt = getopt_long(sub_argc, sub_argv, shortopts, longopts, NULL)) != -1) {
        const char *word = sub_argv[optind - 1];
        if (opt == 1) {
            if (!take_argument(c, optarg)) return rs_cli_usage_error(c->command_name, "unexpected argument '%s'", optarg);
        } else if (opt == ':') {
            const rs_cli_option *o = rs_cli_option_by_id(optopt);
            if (strncmp(word, "--", 2) == 0 && o != NULL)
                return rs_cli_usage_error(c->command_name, "option --%s needs a value", o->name);
            return rs_cli_usage_error(c->command_name, "option -%c needs a value", optopt);
        } else if (opt == '?') {
            return bad_option(c->command, word, optopt);
        } else if (opt == RS_OPT_HELP) {
            rs_cli_print_command_help(c->command, stdout);
            return 0;
        } else {
            rs_error err = {0};
            if (!rs_cli_take_value(c, opt, optarg, &err)) {
                fprintf(stderr, "raystep: %s\n", err.msg); /* translated by rs_error_set */
                return see_help(c->command_name);
            }
        }
    }
    /* After `--`: everything is an argument, even "-x". */
    for (int k = optind; k < sub_argc; k++)
        if (!take_argument(c, sub_argv[k]))
            return rs_cli_usage_error(c->command_name, "unexpected argument '%s'", sub_argv[k]);
    if (c->command == RS_CMD_DIFF && c->second_path == NULL)
        return rs_cli_usage_error(c->command_name, "diff needs two traces");
    /* serve alone serves the installed lessons (serve.c finds them). */
    if (c->scene_path == NULL && c->command != RS_CMD_SERVE)
        return rs_cli_usage_error(c->command_name, "%s needs a scene file", c->command_name);
    if (c->command == RS_CMD_LOCATE && !c->have_accel) c->accel = RS_ACCEL_BSP;
    if (c->compare != NULL) {
        /* Both traces go into one page: without one, a single trace file could hold
         * only one of them, so it is refused rather than guessed (-o still writes the
         * first beside the page). */
        if (c->html == NULL) return rs_cli_usage_error(c->command_name, "--compare needs --html OUT.html: the page holds both traces");
        if (c->accel_all)
            return rs_cli_usage_error(c->command_name, "--compare cannot be used with --accel all: its page compares the runs itself");
        rs_cli second;
        status = rs_cli_compare(c, &second);
        /* getopt's state back to a fresh start for any later parse in this process. */
        optind = 0;
        if (status != RS_CLI_RUN) return status;
    }
    return RS_CLI_RUN;
}
