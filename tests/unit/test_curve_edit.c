/* SPDX-License-Identifier: MIT */
/* Curve editing (lc_curve_insert, _remove_selected, _move_selected, _changed, _reset) against
 * Blender's curve-widget rules (docs/panel.md, lamp-panel notes §1.2-§1.6), values by hand. */
#include "check.h"

#include "lucerna/lamp.h"

static lc_curve make(int n, const float (*xy)[2])
{
    lc_curve c;
    lc_curve_init_default(&c);
    c.count = n;
    for (int i = 0; i < n; i++)
        c.points[i] = (lc_curve_point){xy[i][0], xy[i][1], LC_HANDLE_AUTO};
    lc_curve_update(&c, LC_COMPAT_279);
    return c;
}

static void test_insert(void)
{
    lc_curve c;
    lc_curve_init_default(&c);
    bool sel[LC_CURVE_MAX_POINTS] = {true, true};
    /* Before the first point with a larger x; the new point alone is selected. */
    CHECK(lc_curve_insert(&c, sel, 0.5f, 0.25f) == 1);
    CHECK(c.count == 3);
    CHECK(c.points[1].x == 0.5f && c.points[1].y == 0.25f && c.points[1].handle == LC_HANDLE_AUTO);
    CHECK(!sel[0] && sel[1] && !sel[2]);
    CHECK(c.points[2].x == 1.0f && c.points[2].y == 0.0f);
    /* Past every point: at the end. Equal x: after the existing one (none is larger). */
    CHECK(lc_curve_insert(&c, sel, 1.5f, 0.0f) == 3);
    CHECK(lc_curve_insert(&c, sel, 0.5f, 0.75f) == 2);
    CHECK(c.count == 5 && c.points[1].y == 0.25f && c.points[2].y == 0.75f);
    CHECK(lc_curve_insert(&c, NULL, -1.0f, 0.0f) == 0);
    /* Full curve, non-finite coordinates. */
    lc_curve f;
    lc_curve_init_default(&f);
    f.count = LC_CURVE_MAX_POINTS;
    CHECK(lc_curve_insert(&f, NULL, 0.5f, 0.5f) == -1);
    CHECK(lc_curve_insert(&c, NULL, NAN, 0.5f) == -1);
}

static void test_remove(void)
{
    const float xy[5][2] = {{0, 1}, {0.25f, 0.8f}, {0.5f, 0.5f}, {0.75f, 0.2f}, {1, 0}};
    lc_curve c = make(5, xy);
    /* Every point selected: the two ends stay. */
    bool sel[LC_CURVE_MAX_POINTS] = {true, true, false, true, true};
    CHECK(lc_curve_remove_selected(&c, sel) == 2);
    CHECK(c.count == 3);
    CHECK(c.points[0].x == 0.0f && c.points[1].x == 0.5f && c.points[2].x == 1.0f);
    CHECK(sel[0] && !sel[1] && sel[2]);
    bool all[LC_CURVE_MAX_POINTS] = {true, true, true};
    CHECK(lc_curve_remove_selected(&c, all) == 1);
    CHECK(c.count == 2);
    CHECK(lc_curve_remove_selected(&c, all) == 0 && c.count == 2);
}

static void test_move_clamp_sort(void)
{
    const float xy[4][2] = {{0, 1}, {0.25f, 0.75f}, {0.5f, 0.5f}, {1, 0}};
    lc_curve c = make(4, xy);
    /* A group pushed past the top-left corner: the largest overshoot (0.375 in x for the
     * point at 0.25, 0.5 in y for the point at 0.75) comes off both, keeping the shape. */
    bool sel[LC_CURVE_MAX_POINTS] = {false, true, true, false};
    lc_curve_move_selected(&c, sel, -0.625f, 0.75f, false);
    CHECK(lc_curve_changed(&c, sel, false, LC_COMPAT_279));
    /* (0.25, 0.75) → (−0.375, 1.5) → (0, 1); (0.5, 0.5) → (−0.125, 1.25) → (0.25, 0.75).
     * Sorted stably: the moved (0, 1) comes after the unmoved (0, 1) at index 0. */
    CHECK(c.count == 4);
    CHECK(c.points[0].x == 0.0f && c.points[0].y == 1.0f && !sel[0]);
    CHECK(c.points[1].x == 0.0f && c.points[1].y == 1.0f && sel[1]);
    CHECK(c.points[2].x == 0.25f && c.points[2].y == 0.75f && sel[2]);
    CHECK(c.points[3].x == 1.0f && !sel[3]);
    /* On release the double at index 0 goes: the first point of the curve survives and
     * takes the selection. */
    CHECK(lc_curve_changed(&c, sel, true, LC_COMPAT_279));
    CHECK(c.count == 3);
    CHECK(c.points[0].x == 0.0f && sel[0]);
    CHECK(c.points[1].x == 0.25f && sel[1]);

    /* Passing a neighbour re-sorts, the selection follows the point. */
    bool s2[LC_CURVE_MAX_POINTS] = {false, true, false};
    lc_curve_move_selected(&c, s2, 0.5f, -0.5f, false);
    CHECK(lc_curve_changed(&c, s2, true, LC_COMPAT_279));
    CHECK(c.count == 3 && c.points[1].x == 0.75f && c.points[1].y == 0.25f && s2[1]);

    /* Clipping off: nothing is clamped. */
    c.use_clip = false;
    lc_curve_move_selected(&c, s2, 0.0f, 2.0f, false);
    CHECK(lc_curve_changed(&c, s2, false, LC_COMPAT_279));
    CHECK(c.points[1].y == 2.25f);
}

static void test_doubles(void)
{
    /* An interior pair 0.005 apart: the later point survives (the pair does not start the
     * curve), one removal per call; 0.01 apart is not a double. */
    const float xy[5][2] = {{0, 1}, {0.4f, 0.5f}, {0.403f, 0.504f}, {0.6f, 0.3f}, {0.61f, 0.3f}};
    lc_curve c = make(5, xy);
    c.points[4].x = 1.0f;
    bool sel[LC_CURVE_MAX_POINTS] = {false, true, false, false, false};
    CHECK(lc_curve_changed(&c, sel, true, LC_COMPAT_279));
    CHECK(c.count == 4);
    CHECK(c.points[1].x == 0.403f && sel[1]);
    CHECK(lc_curve_changed(&c, sel, true, LC_COMPAT_279));
    CHECK(c.count == 4);
    /* Vector handles are not removed (Blender's flag-2 quirk is not reproduced). */
    c.points[2].handle = LC_HANDLE_VECTOR;
    CHECK(lc_curve_changed(&c, sel, true, LC_COMPAT_279) && c.count == 4);
    /* Two points are never reduced. */
    const float two[2][2] = {{0.5f, 0.5f}, {0.5f, 0.5f}};
    lc_curve t = make(2, two);
    bool s2[LC_CURVE_MAX_POINTS] = {0};
    lc_curve_changed(&t, s2, true, LC_COMPAT_279);
    CHECK(t.count == 2);
}

static void test_snap_and_table(void)
{
    lc_curve c;
    lc_curve_init_default(&c);
    bool sel[LC_CURVE_MAX_POINTS] = {0};
    int i = lc_curve_insert(&c, sel, 0.4f, 0.6f);
    CHECK(i == 1);
    /* 0.4 − 0.03 = 0.37 → 3/8; 0.6 + 0.04 = 0.64 → 5/8. */
    lc_curve_move_selected(&c, sel, -0.03f, 0.04f, true);
    CHECK(c.points[1].x == 0.375f && c.points[1].y == 0.625f);
    CHECK(lc_curve_changed(&c, sel, true, LC_COMPAT_279));
    /* The table passes through the point: entry 96 is x = 96/256 = 0.375. */
    CHECK_NEAR(c.table[96], 0.625, 1e-6);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, 0.375f), 0.625, 1e-6);
}

static void test_reset(void)
{
    const float xy[3][2] = {{0, 0.2f}, {0.5f, 0.9f}, {1, 0.4f}};
    lc_curve c = make(3, xy);
    c.extend = LC_EXTEND_HORIZONTAL;
    lc_curve_reset(&c, LC_COMPAT_279);
    CHECK(c.count == 2 && c.points[0].y == 1.0f && c.points[1].y == 0.0f);
    CHECK(c.extend == LC_EXTEND_HORIZONTAL);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_279, 0.0f), 1.0, 1e-6);
    lc_curve_reset(&c, LC_COMPAT_249);
    CHECK(c.points[0].x == 0.0f && c.points[0].y == 0.0f && c.points[1].y == 1.0f);
    CHECK_NEAR(lc_curve_evaluate(&c, LC_COMPAT_249, 1.0f), 1.0, 1e-6);
}

int main(void)
{
    test_insert();
    test_remove();
    test_move_clamp_sort();
    test_doubles();
    test_snap_and_table();
    test_reset();
    return lc_check_finish();
}
