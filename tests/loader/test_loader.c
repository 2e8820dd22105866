#include "check.h"
#include "scene/scene.h"
int main(void)
{
    lc_scene *s = NULL;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_scene_load_string("format: lucerna/1\n", "t.yaml", NULL, 0, &s, &d) == LC_OK);
    lc_scene_destroy(s);
    return lc_check_finish();
}
