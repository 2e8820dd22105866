/* SPDX-License-Identifier: MIT */
/* Every public header compiles alone as C11 (header_*.c, each including one header) and as
 * C++ (test_headers_cpp.cpp); this program only has to link. */
#include "check.h"

int lc_header_api_compiles(void);
int lc_header_lamp_compiles(void);
int lc_header_lucerna_compiles(void);
int lc_header_material_compiles(void);
int lc_header_render_compiles(void);
int lc_header_scene_compiles(void);
int lc_header_status_compiles(void);
int lc_headers_cpp_compile(void);

int main(void)
{
    CHECK(lc_header_api_compiles() == 0);
    CHECK(lc_header_lamp_compiles() == 0);
    CHECK(lc_header_lucerna_compiles() == 0);
    CHECK(lc_header_material_compiles() == 0);
    CHECK(lc_header_render_compiles() == 0);
    CHECK(lc_header_scene_compiles() == 0);
    CHECK(lc_header_status_compiles() == 0);
    CHECK(lc_headers_cpp_compile() == 1);
    return lc_check_finish();
}
