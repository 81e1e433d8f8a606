/* test_cli.c: the command-line parser (cli_parse.c) called directly: long and short
 * forms, --opt=value, `--`, per-command option sets, and repeated calls in one process
 * (the fuzz target calls main again and again: getopt's state must not carry over). */
#include "test_util.h"

#include <stdio.h>
#include <string.h>

#include "../src/cli_int.h"
#include "../src/i18n.h"
#include "../src/suggest.h"

/* Parses a NULL-terminated list of words after "raystep", with stderr and stdout
 * silenced (usage errors and help texts are the shell tests' business). */
static int parse(rs_cli *c, char **words)
{
    char *argv[32] = {"raystep"};
    int argc = 1;
    for (; words[argc - 1] != NULL; argc++) argv[argc] = words[argc - 1];
    argv[argc] = NULL;
    fflush(stderr);
    fflush(stdout);
    FILE *saved_err = stderr, *saved_out = stdout;
    FILE *sink = fopen("/dev/null", "w");
    assert_non_null(sink);
    stderr = sink;
    stdout = sink;
    int status = rs_cli_parse(argc, argv, c);
    stderr = saved_err;
    stdout = saved_out;
    fclose(sink);
    return status;
}

static void long_short_and_equals_forms_agree(void **state)
{
    (void)state;
    rs_cli a, b, d;
    assert_int_equal(parse(&a, (char *[]){"trace", "s.json", "--pixel", "10,20", "--size", "40x30", NULL}), RS_CLI_RUN);
    assert_int_equal(parse(&b, (char *[]){"trace", "-p", "10,20", "-s40x30", "s.json", NULL}), RS_CLI_RUN);
    assert_int_equal(parse(&d, (char *[]){"trace", "--pixel=10,20", "--siz=40x30", "s.json", NULL}), RS_CLI_RUN);
    const rs_cli *all[] = {&a, &b, &d};
    for (int k = 0; k < 3; k++) {
        assert_int_equal(all[k]->command, RS_CMD_TRACE);
        assert_string_equal(all[k]->scene_path, "s.json");
        assert_true(all[k]->have_pixel);
        assert_int_equal(all[k]->pixel_i, 10);
        assert_int_equal(all[k]->pixel_j, 20);
        assert_int_equal(all[k]->width, 40);
        assert_int_equal(all[k]->height, 30);
    }
}

/* The same words parsed twice give the same result: a second call starts afresh. */
static void a_second_call_parses_from_the_start(void **state)
{
    (void)state;
    for (int round = 0; round < 3; round++) {
        rs_cli c;
        assert_int_equal(parse(&c, (char *[]){"render", "-o", "x.png", "-j", "3", "-q", "s.json", NULL}), RS_CLI_RUN);
        assert_string_equal(c.output, "x.png");
        assert_int_equal(c.threads, 3);
        assert_true(c.quiet);
        assert_string_equal(c.scene_path, "s.json");
        /* An error part-way through a cluster must not leave getopt inside it. */
        assert_int_equal(parse(&c, (char *[]){"render", "-qx", "s.json", NULL}), 2);
    }
}

static void double_dash_ends_the_options(void **state)
{
    (void)state;
    rs_cli c;
    assert_int_equal(parse(&c, (char *[]){"render", "-o", "a.png", "--", "-s.json", NULL}), RS_CLI_RUN);
    assert_string_equal(c.scene_path, "-s.json");
    assert_int_equal(c.width, 0);
    /* Without `--`, -s takes ".json" as the size, which is not WxH. */
    assert_int_equal(parse(&c, (char *[]){"render", "-o", "a.png", "-s.json", NULL}), 2);
    assert_int_equal(parse(&c, (char *[]){"render", "-o", "a.png", "--", "a.json", "b.json", NULL}), 2);
}

static void stdin_and_stdout_are_a_dash(void **state)
{
    (void)state;
    rs_cli c;
    assert_int_equal(parse(&c, (char *[]){"render", "-", "-o", "-", NULL}), RS_CLI_RUN);
    assert_string_equal(c.scene_path, "-");
    assert_true(rs_cli_is_stdout(c.output));
    assert_string_equal(rs_cli_scene_name(&c), "<stdin>");
}

static void each_command_takes_only_its_own_options(void **state)
{
    (void)state;
    rs_cli c;
    assert_int_equal(parse(&c, (char *[]){"render", "s.json", "-o", "a.png", "--pixel", "1,1", NULL}), 2);
    assert_int_equal(parse(&c, (char *[]){"bench", "s.json", "-o", "a.png", NULL}), 2);
    assert_int_equal(parse(&c, (char *[]){"locate", "s.json", "--point", "0,0,0", "--size", "4x4", NULL}), 2);
    assert_int_equal(parse(&c, (char *[]){"locate", "s.json", "--point", "-1,0.5,2", NULL}), RS_CLI_RUN);
    assert_int_equal(c.accel, RS_ACCEL_BSP);
    RS_ASSERT_VEC_NEAR(c.point, -1, 0.5, 2, 0);
    /* --help wins wherever it stands, exit 0. */
    assert_int_equal(parse(&c, (char *[]){"bench", "s.json", "--help", NULL}), 0);
    assert_int_equal(parse(&c, (char *[]){"help", "trace", NULL}), 0);
    assert_int_equal(parse(&c, (char *[]){"help", "paint", NULL}), 2);
}

/* trace --compare OPTIONS: one argument parsed by the same parser, on top of the
 * command's own options; only those that change how the ray is tested; a page needed. */
static void compare_applies_options_on_top(void **state)
{
    (void)state;
    rs_cli a, b;
    assert_int_equal(parse(&a, (char *[]){"trace", "s.json", "-p", "3,4", "--accel", "bvh", "--triangle", "barycentric",
                                          "--compare", "--sphere geometric  --accel=grid --grid-res 2,3,4", "--html", "p.html", NULL}),
                     RS_CLI_RUN);
    assert_int_equal(a.accel, RS_ACCEL_BVH);
    assert_int_equal(a.methods.sphere, RS_SPHERE_ALGEBRAIC);
    assert_int_equal(rs_cli_compare(&a, &b), RS_CLI_RUN);
    assert_int_equal(b.accel, RS_ACCEL_GRID);
    assert_int_equal(b.methods.sphere, RS_SPHERE_GEOMETRIC);
    assert_int_equal(b.methods.triangle, RS_TRIANGLE_BARYCENTRIC);   /* A's, kept */
    assert_int_equal(b.accel_opt.grid_res[0], 2);
    assert_int_equal(b.accel_opt.grid_res[2], 4);
    assert_int_equal(b.pixel_i, 3);
    assert_int_equal(b.pixel_j, 4);
    assert_null(b.compare);
    /* A itself is untouched by B's options. */
    assert_int_equal(a.accel, RS_ACCEL_BVH);
    assert_int_equal(a.accel_opt.grid_res[0], 0);

    char *refused[] = {"--pixel 1,1", "--size 4x4", "--spp 4", "--max-steps 3", "-o x.json", "--html y.html",
                       "--accel all", "geometric", "--sphere", "--sphere round", "--spere geometric", "", "  ",
                       "--sphere geometric -- x"};
    for (size_t k = 0; k < sizeof refused / sizeof refused[0]; k++) {
        rs_cli c;
        if (parse(&c, (char *[]){"trace", "s.json", "-p", "1,1", "--html", "p.html", "--compare", refused[k], NULL}) != 2)
            fail_msg("--compare '%s' was taken", refused[k]);
    }
    rs_cli c;
    /* Without a page, and beside --accel all: refused. */
    assert_int_equal(parse(&c, (char *[]){"trace", "s.json", "-p", "1,1", "--compare", "--sphere geometric", NULL}), 2);
    assert_int_equal(parse(&c, (char *[]){"trace", "s.json", "-p", "1,1", "--accel", "all", "--html", "p.html",
                                          "--compare", "--sphere geometric", NULL}), 2);
    assert_int_equal(parse(&c, (char *[]){"render", "s.json", "-o", "a.png", "--compare", "--sphere geometric", NULL}), 2);
    /* A parse after it starts afresh. */
    assert_int_equal(parse(&c, (char *[]){"render", "-o", "x.png", "-j", "3", "s.json", NULL}), RS_CLI_RUN);
    assert_int_equal(c.threads, 3);
}

/* The table itself: every command's options are distinct, each one known, each with a
 * help text; every option belongs to some command. */
static void the_tables_are_consistent(void **state)
{
    (void)state;
    bool used[1024] = {false};
    for (int k = 0; k < RS_CMD_COUNT; k++) {
        const rs_cli_command_info *info = &rs_cli_commands[k];
        for (int e = 0; e < info->n_entries; e++) {
            const rs_cli_option *o = rs_cli_option_by_id((int)info->entries[e].id);
            assert_non_null(o);
            assert_true(strlen(info->entries[e].help) > 0);
            assert_int_equal(info->entries[e].value != NULL, o->takes_value);
            used[o->id] = true;
            for (int f = 0; f < e; f++) assert_int_not_equal(info->entries[f].id, info->entries[e].id);
        }
    }
    for (int k = 0; k < rs_cli_n_options; k++) assert_true(used[rs_cli_options[k].id]);
}

/* Columns count characters, not bytes: "Você está à frente" is 18 characters in 21 bytes
 * (ê, á and à are two bytes each); a prefix cut inside the text counts only its own. */
static void text_columns_count_characters(void **state)
{
    (void)state;
    const char *pt = "Voc\u00ea est\u00e1 \u00e0 frente";
    assert_int_equal(strlen(pt), 21);
    assert_int_equal(rs_text_columns(pt, strlen(pt)), 18);
    assert_int_equal(rs_text_columns(pt, 5), 4); /* "Você" and the space */
    assert_int_equal(rs_text_columns("abc", 3), 3);
    assert_int_equal(rs_text_columns("\u2212", strlen("\u2212")), 1); /* the minus sign, three bytes */
    assert_int_equal(rs_text_columns("", 0), 0);
}

static void suggestions_are_near_and_not_rewrites(void **state)
{
    (void)state;
    const char *names[] = {"pixel", "size", "threads", "max-steps"};
    assert_string_equal(rs_suggest_nearest("pixle", names, 4), "pixel");
    assert_string_equal(rs_suggest_nearest("treads", names, 4), "threads");
    assert_string_equal(rs_suggest_nearest("max-step", names, 4), "max-steps");
    assert_null(rs_suggest_nearest("fast", names, 4));
    assert_null(rs_suggest_nearest("x", (const char *[]){"d"}, 1));
    assert_int_equal(rs_suggest_distance("raduis", "radius"), 1);
    assert_int_equal(rs_suggest_distance("", "abc"), 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(long_short_and_equals_forms_agree),
        cmocka_unit_test(a_second_call_parses_from_the_start),
        cmocka_unit_test(double_dash_ends_the_options),
        cmocka_unit_test(stdin_and_stdout_are_a_dash),
        cmocka_unit_test(each_command_takes_only_its_own_options),
        cmocka_unit_test(the_tables_are_consistent),
        cmocka_unit_test(compare_applies_options_on_top),
        cmocka_unit_test(suggestions_are_near_and_not_rewrites),
        cmocka_unit_test(text_columns_count_characters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
