/* SPDX-License-Identifier: MIT */
// The public headers compile as C++ and their functions link with C linkage.
#include "lucerna/api.h"
#include "lucerna/lamp.h"
#include "lucerna/lucerna.h"
#include "lucerna/material.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "lucerna/status.h"

extern "C" int lc_headers_cpp_compile(void);
extern "C" int lc_headers_cpp_compile(void)
{
    lc_lamp lamp;
    lc_lamp_init(&lamp, LC_COMPAT_249);
    lc_scene_object_info info = lc_scene_object_info();
    (void)info;
    return lc_lamp_visibility(&lamp, LC_COMPAT_249, 20.0f) == 0.5f &&
                   lc_scene_detect_format("{}", 2) == LC_SCENE_FORMAT_JSON ? 1 : 0;
}
