/* SPDX-License-Identifier: MIT */
/* The panel's lamp schema (src/scene/lamp_schema.c) against the validator: every key of the
 * `lamp` mapping has exactly one row and every row is a key; every numeric hard range is
 * what loading accepts (the bound itself in, just outside it out); every release that shows
 * a key names it (tried on a lamp of a type that has the key); 2.49 never shows a 2.79-only
 * key; every row is shown for at least one lamp type. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lucerna/scene.h"
#include "scene/lamp_schema.h"

static bool accepts(lc_compat compat, const char *key, double v, bool is_int)
{
    char set[128], type[32] = "type=POINT";
    /* a lamp of the first type that has the key */
    const char *const *tn = lc_lamp_enum_names("type", compat);
    for (int t = 0; tn[t]; t++)
        if (lc_lamp_key_types(key) & (1u << t)) {
            snprintf(type, sizeof type, "type=%s", tn[t]);
            break;
        }
    if (is_int)
        snprintf(set, sizeof set, "%s=%d", key, (int)v);
    else
        snprintf(set, sizeof set, "%s=%.9g", key, v);
    const char *sets[] = {type, set};
    lc_lamp lamp;
    lc_lamp_init(&lamp, compat);
    lc_diag d;
    lc_diag_init(&d);
    return lc_lamp_apply_sets(&lamp, compat, sets, 2, &d) == LC_OK;
}

int main(void)
{
    int n;
    const lc_lamp_ui_field *f = lc_lamp_ui_fields(&n);
    const char *const *keys = lc_lamp_key_names();
    int nkeys = 0;
    for (; keys[nkeys]; nkeys++) {
        int rows = 0;
        for (int i = 0; i < n; i++)
            rows += !strcmp(f[i].key, keys[nkeys]);
        if (rows != 1)
            fprintf(stderr, "key %s has %d schema rows\n", keys[nkeys], rows);
        CHECK(rows == 1);
    }
    CHECK(nkeys == n);
    for (int i = 0; i < n; i++) {
        CHECK(lc_lamp_ui_find(f[i].key) == &f[i]);
        CHECK(f[i].ui[LC_COMPAT_279].label != NULL); /* 2.79 shows every key */
        CHECK(lc_lamp_key_types(f[i].key) != 0);
        if (f[i].kind == LC_UI_ENUM)
            CHECK(lc_lamp_enum_names(f[i].key, LC_COMPAT_249) != NULL);
        if (f[i].kind != LC_UI_FLOAT && f[i].kind != LC_UI_INT)
            continue;
        bool is_int = f[i].kind == LC_UI_INT;
        double lo = f[i].hard_min, hi = f[i].hard_max, eps = is_int ? 1 : 1e-3;
        CHECK(accepts(LC_COMPAT_279, f[i].key, lo, is_int) == !f[i].min_open);
        CHECK(!accepts(LC_COMPAT_279, f[i].key, lo - eps, is_int));
        CHECK(accepts(LC_COMPAT_279, f[i].key, lo + eps, is_int));
        if (isfinite(hi)) {
            if (!accepts(LC_COMPAT_279, f[i].key, hi, is_int))
                fprintf(stderr, "%s: %.9g refused\n", f[i].key, hi);
            CHECK(accepts(LC_COMPAT_279, f[i].key, hi, is_int));
            CHECK(!accepts(LC_COMPAT_279, f[i].key, hi + eps, is_int));
        } else {
            CHECK(accepts(LC_COMPAT_279, f[i].key, 1e30, is_int));
        }
        /* The drag range lies inside the hard range. */
        for (int c = 0; c < 2; c++) {
            const lc_field_ui *u = &f[i].ui[c];
            if (u->label)
                CHECK(u->soft_min >= lo && u->soft_max <= hi && u->soft_min < u->soft_max && u->step > 0);
        }
    }
    /* The Inverse Coefficients keys only exist in 2.79's panel. */
    CHECK(lc_lamp_ui_find("constant_coefficient")->ui[LC_COMPAT_249].label == NULL);
    CHECK(!strcmp(lc_lamp_ui_find("distance")->ui[LC_COMPAT_249].label, "Dist"));
    CHECK(!strcmp(lc_lamp_ui_find("distance")->ui[LC_COMPAT_279].label, "Distance"));
    /* Types: the spot's keys are the spot's; the area shows samples_x, not the alias. */
    CHECK(lc_lamp_key_types("spot_size") == 1u << LC_LAMP_SPOT);
    CHECK((lc_lamp_key_types("type") & 0x1fu) == 0x1fu);
    CHECK(!(lc_lamp_key_types("shadow_ray_samples") & (1u << LC_LAMP_AREA)));
    CHECK(lc_lamp_key_types("shadow_ray_samples_x") == 1u << LC_LAMP_AREA);
    CHECK(lc_lamp_enum_index("shadow_ray_sample_method", LC_SHADOW_CONSTANT_JITTERED) == 2);
    return lc_check_finish();
}
