/* SPDX-License-Identifier: MIT */
/* cairo, opened when a plot is drawn (`lucerna falloff --plot`) rather than linked: with its
 * dependencies (fontconfig, freetype, X11 libraries…) it cost every run of the command ~4 ms
 * of start-up on the benchmark machine, renders included. plot.c calls cairo through
 * lc_cairo, whose members have cairo's own names and types (from cairo's headers). */
#ifndef LC_CLI_CAIRO_DL_H
#define LC_CLI_CAIRO_DL_H

#include <cairo-svg.h>
#include <cairo.h>
#include <stddef.h>

#include "lucerna/status.h"

#define LC_CAIRO_FUNCTIONS(X) \
    X(cairo_clip) \
    X(cairo_create) \
    X(cairo_debug_reset_static_data) \
    X(cairo_destroy) \
    X(cairo_fill_preserve) \
    X(cairo_image_surface_create) \
    X(cairo_line_to) \
    X(cairo_move_to) \
    X(cairo_paint) \
    X(cairo_rectangle) \
    X(cairo_restore) \
    X(cairo_rotate) \
    X(cairo_save) \
    X(cairo_select_font_face) \
    X(cairo_set_dash) \
    X(cairo_set_font_size) \
    X(cairo_set_line_cap) \
    X(cairo_set_line_join) \
    X(cairo_set_line_width) \
    X(cairo_set_source_rgb) \
    X(cairo_set_source_rgba) \
    X(cairo_show_text) \
    X(cairo_status) \
    X(cairo_status_to_string) \
    X(cairo_stroke) \
    X(cairo_surface_destroy) \
    X(cairo_surface_finish) \
    X(cairo_surface_flush) \
    X(cairo_surface_status) \
    X(cairo_surface_write_to_png_stream) \
    X(cairo_svg_surface_create_for_stream) \
    X(cairo_text_extents) \
    X(cairo_translate)

typedef struct lc_cairo_api {
#define LC_CAIRO_MEMBER(name) __typeof__(name) *name;
    LC_CAIRO_FUNCTIONS(LC_CAIRO_MEMBER)
#undef LC_CAIRO_MEMBER
} lc_cairo_api;

/* Filled by lc_cairo_open. */
extern lc_cairo_api lc_cairo;

/* Opens cairo once (later calls return at once). On failure sets diag: the library cannot be
 * loaded or lacks a function, and how to install it. Not thread-safe (the command calls it
 * from its one thread). */
lc_status lc_cairo_open(lc_diag *diag);

#endif
