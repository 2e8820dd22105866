/* SPDX-License-Identifier: MIT */
/* Line plots of falloff curves, drawn with cairo, written as SVG or PNG
 * (`lucerna falloff --plot`).
 *
 * Layout, in device units (SVG points = PNG pixels) of a W × H plot, with the scale
 * s = min(W / 800, H / 500): the plot rectangle spans x from 72·s to W − 24·s and y from
 * 44·s to H − 56·s. The x axis runs over [x_min, x_max], the smallest and largest x of all
 * curves (x_max = x_min + 1 if they are equal). The y axis runs over [y_min, y_max], from
 * lo = min(0, smallest y) and hi = max(0, largest y) (hi = lo + 1 if equal), widened by 5 %
 * of hi − lo on each side that is not 0: a curve of values in [0, 1] gets [0, 1.05]. A value
 * (x, y) lands at
 *     px = left + (x − x_min) / (x_max − x_min) · (right − left)
 *     py = bottom − (y − y_min) / (y_max − y_min) · (bottom − top).
 * Curves are 2·s wide, in LC_PLOT_PALETTE colours, on white; the legend box sits inside the
 * plot rectangle where it covers the fewest curve points. Non-finite points break a curve. */
#ifndef LC_CLI_PLOT_H
#define LC_CLI_PLOT_H

#include <stdbool.h>

#include "lucerna/status.h"

typedef enum lc_plot_format { LC_PLOT_FORMAT_SVG = 0, LC_PLOT_FORMAT_PNG = 1 } lc_plot_format;

enum {
    LC_PLOT_SIZE_MIN = 200,  /* smallest width or height */
    LC_PLOT_SIZE_MAX = 8192, /* largest width or height */
    LC_PLOT_WIDTH_DEFAULT = 800,
    LC_PLOT_HEIGHT_DEFAULT = 500,
    LC_PLOT_PALETTE_SIZE = 8
};

/* Curve colours, 8-bit sRGB, used in order and then again (blue, red, green, orange, purple,
 * brown, pink, cyan). */
extern const unsigned char LC_PLOT_PALETTE[LC_PLOT_PALETTE_SIZE][3];

typedef struct lc_plot_curve {
    const char *label;   /* legend text, UTF-8 */
    const double *x, *y; /* `count` points, drawn in order */
    long count;
    int color;           /* palette index (taken modulo LC_PLOT_PALETTE_SIZE) */
    bool dashed;
} lc_plot_curve;

typedef struct lc_plot {
    const char *title, *x_label, *y_label;
    int width, height; /* LC_PLOT_SIZE_MIN … LC_PLOT_SIZE_MAX */
    const lc_plot_curve *curves;
    int curve_count; /* ≥ 1 */
} lc_plot;

/* The axis mapping of the layout above. */
typedef struct lc_plot_axes {
    double scale;                     /* s */
    double left, right, top, bottom;  /* the plot rectangle */
    double x_min, x_max, y_min, y_max;
} lc_plot_axes;

/* The format named by the extension of `path`, case-insensitive: ".svg" or ".png". False for
 * any other (and for a path that is only an extension or ends in '/'). */
bool lc_plot_format_of(const char *path, lc_plot_format *out);

/* The axis mapping `plot` is drawn with. */
void lc_plot_axes_of(const lc_plot *plot, lc_plot_axes *out);

/* Draws `plot` and writes it to `path` in the format of its extension, through a temporary
 * file ".<name>.XXXXXX" in the same folder renamed over `path` when complete, so a failure
 * leaves no file behind and an existing `path` untouched. An SVG also carries the title in a
 * <title> element and the legend labels, one a line, in a <desc> element (cairo draws text as
 * glyph outlines). Returns LC_ERROR_INVALID (bad extension, size or curves), LC_ERROR_IO
 * (the file could not be written), LC_ERROR_NOMEM or LC_ERROR_INTERNAL (cairo failed), with
 * `diag` filled (file = path). */
lc_status lc_plot_write(const lc_plot *plot, const char *path, lc_diag *diag);

#endif
