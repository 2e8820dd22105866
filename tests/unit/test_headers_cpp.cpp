// The public headers compile as C++ and their functions link with C linkage.
#include "lucerna/lamp.h"
#include "lucerna/material.h"
#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "lucerna/status.h"

extern "C" int lc_headers_cpp_compile(void);
extern "C" int lc_headers_cpp_compile(void)
{
    lc_lamp lamp;
    lc_lamp_init(&lamp, LC_COMPAT_249);
    return lc_lamp_visibility(&lamp, LC_COMPAT_249, 20.0f) == 0.5f ? 1 : 0;
}
