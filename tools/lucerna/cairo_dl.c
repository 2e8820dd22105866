/* SPDX-License-Identifier: MIT */
#include "cairo_dl.h"

#include <dlfcn.h>
#include <stdbool.h>

#include "core/diag.h"

lc_cairo_api lc_cairo;

lc_status lc_cairo_open(lc_diag *diag)
{
    static bool opened;
    if (opened)
        return LC_OK;
    void *lib = dlopen(LC_CAIRO_SONAME, RTLD_NOW | RTLD_LOCAL);
    const char *missing = NULL;
    if (lib) {
        /* POSIX's way to store dlsym's object pointer into a function pointer. */
#define LC_CAIRO_LOOKUP(name) \
        if (!(*(void **)&lc_cairo.name = dlsym(lib, #name)) && !missing) missing = #name;
        LC_CAIRO_FUNCTIONS(LC_CAIRO_LOOKUP)
#undef LC_CAIRO_LOOKUP
        if (!missing) {
            opened = true;
            return LC_OK;
        }
    }
    const char *why = lib ? missing : dlerror();
    return lc_diag_set(diag, LC_ERROR_IO, NULL, 0, 0, NULL,
                       "cannot draw the plot: %s cannot be loaded (%s%s); install cairo (Debian: "
                       "libcairo2)", LC_CAIRO_SONAME, lib ? "no function " : "", why ? why : "");
}
