/* SPDX-License-Identifier: MIT */
/* Editing a Custom Curve the way Blender's curve widget does (colortools.c `curvemap_insert`,
 * `curvemap_remove`, `curvemapping_changed`, `curvemap_reset`; interface_handlers.c's drag
 * snap), for `lucerna panel`: the page sends gestures, these functions apply them, so the
 * curve rules have one home (docs/panel.md §Falloff Curve, lamp-panel notes §1).
 *
 * Deliberate differences from Blender, both documented in docs/panel.md:
 * - the sort is stable (Blender's qsort leaves the order of equal-x points to libc);
 * - removing a double removes only that point (Blender marks it with flag value 2, which is
 *   also the Vector-handle bit, so it also deletes every interior Vector point). */
#include "lucerna/lamp.h"

#include <math.h>
#include <stddef.h>

static void deselect_all(const lc_curve *curve, bool *selected)
{
    for (int i = 0; i < curve->count; i++)
        selected[i] = false;
}

int lc_curve_insert(lc_curve *curve, bool *selected, float x, float y)
{
    if (curve->count < 0 || curve->count >= LC_CURVE_MAX_POINTS || !isfinite(x) || !isfinite(y))
        return -1;
    int at = curve->count; /* before the first point with a larger x, else at the end */
    for (int i = 0; i < curve->count; i++) {
        if (curve->points[i].x > x) {
            at = i;
            break;
        }
    }
    for (int i = curve->count; i > at; i--) {
        curve->points[i] = curve->points[i - 1];
        if (selected)
            selected[i] = selected[i - 1];
    }
    curve->points[at] = (lc_curve_point){x, y, LC_HANDLE_AUTO};
    curve->count++;
    if (selected) {
        deselect_all(curve, selected);
        selected[at] = true;
    }
    return at;
}

int lc_curve_remove_selected(lc_curve *curve, bool *selected)
{
    int o = 0, removed = 0;
    for (int i = 0; i < curve->count; i++) {
        bool end = i == 0 || i == curve->count - 1;
        if (selected[i] && !end) {
            removed++;
            continue;
        }
        curve->points[o] = curve->points[i];
        selected[o] = selected[i];
        o++;
    }
    curve->count = o;
    return removed;
}

void lc_curve_move_selected(lc_curve *curve, const bool *selected, float dx, float dy, bool snap)
{
    for (int i = 0; i < curve->count; i++) {
        if (!selected[i])
            continue;
        lc_curve_point *p = &curve->points[i];
        p->x += dx;
        p->y += dy;
        if (snap) {
            p->x = 0.125f * floorf(8.0f * p->x + 0.5f);
            p->y = 0.125f * floorf(8.0f * p->y + 0.5f);
        }
    }
}

/* The selected points as a group into [0, 1]²: the largest overshoot on each axis is taken
 * off all of them, so the group keeps its shape (a group wider than the rect is then
 * clamped point by point). */
static void clamp_selected(lc_curve *curve, const bool *selected)
{
    for (int axis = 0; axis < 2; axis++) {
        float lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < curve->count; i++) {
            if (!selected[i])
                continue;
            float v = axis ? curve->points[i].y : curve->points[i].x;
            lo = fminf(lo, v);
            hi = fmaxf(hi, v);
        }
        float shift = lo < 0.0f ? -lo : hi > 1.0f ? 1.0f - hi : 0.0f;
        for (int i = 0; i < curve->count; i++) {
            if (!selected[i])
                continue;
            float *v = axis ? &curve->points[i].y : &curve->points[i].x;
            *v = fminf(1.0f, fmaxf(0.0f, *v + shift));
        }
    }
}

static void sort_stable(lc_curve *curve, bool *selected)
{
    for (int i = 1; i < curve->count; i++) {
        lc_curve_point p = curve->points[i];
        bool s = selected[i];
        int j = i;
        while (j > 0 && curve->points[j - 1].x > p.x) {
            curve->points[j] = curve->points[j - 1];
            selected[j] = selected[j - 1];
            j--;
        }
        curve->points[j] = p;
        selected[j] = s;
    }
}

/* The first adjacent pair closer than 1 % of the clip width (1), if more than two points:
 * the first point survives a pair that starts the curve, else the later one; the survivor
 * is selected if either was. One removal per call, as Blender. */
static void remove_one_double(lc_curve *curve, bool *selected)
{
    if (curve->count <= 2)
        return;
    for (int i = 0; i + 1 < curve->count; i++) {
        float dx = curve->points[i + 1].x - curve->points[i].x;
        float dy = curve->points[i + 1].y - curve->points[i].y;
        if (sqrtf(dx * dx + dy * dy) >= 0.01f)
            continue;
        int gone = i == 0 ? 1 : 0, keep = 1 - gone;
        bool sel = selected[i] || selected[i + 1];
        selected[i + keep] = sel;
        for (int k = i + gone; k + 1 < curve->count; k++) {
            curve->points[k] = curve->points[k + 1];
            selected[k] = selected[k + 1];
        }
        curve->count--;
        return;
    }
}

bool lc_curve_changed(lc_curve *curve, bool *selected, bool remove_doubles, lc_compat compat)
{
    if (curve->count < 2 || curve->count > LC_CURVE_MAX_POINTS)
        return lc_curve_update(curve, compat);
    if (curve->use_clip)
        clamp_selected(curve, selected);
    sort_stable(curve, selected);
    if (remove_doubles)
        remove_one_double(curve, selected);
    return lc_curve_update(curve, compat);
}

void lc_curve_reset(lc_curve *curve, lc_compat compat)
{
    lc_extend extend = curve->extend;
    bool clip = curve->use_clip;
    lc_curve_init_default(curve);
    if (compat == LC_COMPAT_249) { /* 2.49's Reset rises from (0, 0) to (1, 1) */
        curve->points[0].y = 0.0f;
        curve->points[1].y = 1.0f;
    }
    curve->extend = extend;
    curve->use_clip = clip;
    lc_curve_update(curve, compat);
}
