/* test_serve_scene.c: the accelerators `raystep serve` keeps over a served scene
 * (src/serve_scene.c): asked again with the same kind and options, the same structure
 * (a click does not rebuild, issue 16); other options, another one; past the cache's
 * capacity, a fresh structure the caller owns, the kept ones still kept. */
#include "test_util.h"

#include "../src/serve_int.h"

#define LESSON "lessons/01-first-image/scene.json"

static rs_accel *get(rs_served_scene *s, rs_accel_kind kind, const rs_accel_options *opt, bool *owned)
{
    rs_error err = {0};
    rs_accel *a = rs_served_scene_accel(s, kind, opt, owned, &err);
    if (a == NULL) fail_msg("no accelerator: %s", err.msg);
    return a;
}

static void test_kept_per_kind_and_options(void **state)
{
    (void)state;
    rs_served_scene s;
    assert_true(rs_served_scene_init(&s, LESSON, "01-first-image", NULL));
    rs_error err = {0};
    assert_non_null(rs_served_scene_acquire(&s, &err));
    rs_accel_options opt;
    memset(&opt, 0, sizeof opt);
    bool owned = true;

    rs_accel *bvh = get(&s, RS_ACCEL_BVH, &opt, &owned);
    assert_false(owned);
    assert_int_equal(rs_accel_get_kind(bvh), RS_ACCEL_BVH);
    assert_ptr_equal(get(&s, RS_ACCEL_BVH, &opt, &owned), bvh);
    assert_false(owned);
    rs_accel *list = get(&s, RS_ACCEL_LIST, &opt, &owned);
    assert_ptr_not_equal(list, bvh);
    assert_int_equal(rs_accel_get_kind(list), RS_ACCEL_LIST);

    /* A grid of 4 cells a side and one of 5: two structures, each kept. */
    rs_accel_options g4 = opt, g5 = opt;
    g4.grid_res[0] = g4.grid_res[1] = g4.grid_res[2] = 4;
    g5.grid_res[0] = g5.grid_res[1] = g5.grid_res[2] = 5;
    rs_accel *grid4 = get(&s, RS_ACCEL_GRID, &g4, &owned), *grid5 = get(&s, RS_ACCEL_GRID, &g5, &owned);
    assert_ptr_not_equal(grid4, grid5);
    assert_ptr_equal(get(&s, RS_ACCEL_GRID, &g4, &owned), grid4);
    assert_ptr_equal(get(&s, RS_ACCEL_GRID, &g5, &owned), grid5);
    assert_false(owned);
    assert_int_equal(s.n_cache, 4);

    /* Grids of 6, 7, ... cells fill the cache; then each is built for its request alone. */
    const int cap = (int)(sizeof s.cache / sizeof s.cache[0]);
    int res = 6;
    while (s.n_cache < cap) {
        rs_accel_options g = opt;
        g.grid_res[0] = g.grid_res[1] = g.grid_res[2] = res++;
        (void)get(&s, RS_ACCEL_GRID, &g, &owned);
        assert_false(owned);
    }
    rs_accel_options past = opt;
    past.grid_res[0] = past.grid_res[1] = past.grid_res[2] = res;
    rs_accel *fresh = get(&s, RS_ACCEL_GRID, &past, &owned);
    assert_true(owned);
    assert_int_equal(s.n_cache, cap);
    rs_accel_destroy(fresh);
    /* The kept ones are still those. */
    assert_ptr_equal(get(&s, RS_ACCEL_BVH, &opt, &owned), bvh);
    assert_false(owned);
    assert_ptr_equal(get(&s, RS_ACCEL_GRID, &g4, &owned), grid4);

    rs_served_scene_release(&s);
    rs_served_scene_destroy(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kept_per_kind_and_options),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
