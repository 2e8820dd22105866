/* SPDX-License-Identifier: MIT */
/* Falloff plots with cairo: the layout and axis mapping of plot.h, SVG and PNG output. */
#include "plot.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cairo_dl.h"
#include "core/diag.h"

/* Tableau 10, without its grey and olive (too close to the grid and to orange). */
const unsigned char LC_PLOT_PALETTE[LC_PLOT_PALETTE_SIZE][3] = {
    {31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
    {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207},
};

static const double PLOT_PI = 3.14159265358979323846;

/* ---- layout ---- */

static int plot_lower(int c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

static bool plot_ends_with(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext);
    if (n <= m || path[n - m - 1] == '/')
        return false; /* ".svg" alone names no file */
    for (size_t i = 0; i < m; i++)
        if (plot_lower((unsigned char)path[n - m + i]) != ext[i])
            return false;
    return true;
}

bool lc_plot_format_of(const char *path, lc_plot_format *out)
{
    if (plot_ends_with(path, ".svg"))
        *out = LC_PLOT_FORMAT_SVG;
    else if (plot_ends_with(path, ".png"))
        *out = LC_PLOT_FORMAT_PNG;
    else
        return false;
    return true;
}

void lc_plot_axes_of(const lc_plot *plot, lc_plot_axes *out)
{
    double w = plot->width, h = plot->height;
    double s = fmin(w / 800.0, h / 500.0);
    out->scale = s;
    out->left = 72.0 * s;
    out->right = w - 24.0 * s;
    out->top = 44.0 * s;
    out->bottom = h - 56.0 * s;

    double x_lo = INFINITY, x_hi = -INFINITY, y_lo = 0.0, y_hi = 0.0;
    for (int c = 0; c < plot->curve_count; c++) {
        const lc_plot_curve *cv = &plot->curves[c];
        for (long i = 0; i < cv->count; i++) {
            if (!isfinite(cv->x[i]) || !isfinite(cv->y[i]))
                continue;
            x_lo = fmin(x_lo, cv->x[i]);
            x_hi = fmax(x_hi, cv->x[i]);
            y_lo = fmin(y_lo, cv->y[i]);
            y_hi = fmax(y_hi, cv->y[i]);
        }
    }
    if (!(x_lo <= x_hi))
        x_lo = x_hi = 0.0; /* no finite point */
    if (x_hi == x_lo)
        x_hi = x_lo + 1.0;
    if (y_hi == y_lo)
        y_hi = y_lo + 1.0;
    double pad = 0.05 * (y_hi - y_lo);
    out->x_min = x_lo;
    out->x_max = x_hi;
    out->y_min = y_lo < 0.0 ? y_lo - pad : y_lo;
    out->y_max = y_hi > 0.0 ? y_hi + pad : y_hi;
}

static double plot_px(const lc_plot_axes *a, double x)
{
    return a->left + (x - a->x_min) / (a->x_max - a->x_min) * (a->right - a->left);
}

static double plot_py(const lc_plot_axes *a, double y)
{
    return a->bottom - (y - a->y_min) / (a->y_max - a->y_min) * (a->bottom - a->top);
}

/* A 1-2-5 step giving about `target` intervals over `span`. */
static double plot_nice_step(double span, double target)
{
    double raw = span / fmax(target, 1.0);
    double mag = pow(10.0, floor(log10(raw)));
    double n = raw / mag;
    return (n < 1.5 ? 1.0 : n < 3.0 ? 2.0 : n < 7.0 ? 5.0 : 10.0) * mag;
}

typedef struct plot_ticks {
    double step;
    long first, last; /* tick k is at k·step */
    int decimals;     /* -1: %g */
} plot_ticks;

static plot_ticks plot_ticks_of(double lo, double hi, double target)
{
    plot_ticks t;
    t.step = plot_nice_step(hi - lo, target);
    t.first = (long)ceil(lo / t.step - 1e-9);
    t.last = (long)floor(hi / t.step + 1e-9);
    double big = fmax(fabs(lo), fabs(hi));
    if (big >= 1e6 || t.step < 1e-4)
        t.decimals = -1;
    else
        t.decimals = t.step >= 1.0 ? 0 : (int)ceil(-log10(t.step) - 1e-9);
    return t;
}

static void plot_tick_label(const plot_ticks *t, long k, char *buf, size_t size)
{
    double v = (double)k * t->step;
    if (k == 0)
        v = 0.0; /* never "-0" */
    if (t->decimals < 0)
        snprintf(buf, size, "%g", v);
    else
        snprintf(buf, size, "%.*f", t->decimals, v);
}

/* ---- drawing ---- */

static void plot_rgb(cairo_t *cr, int color)
{
    const unsigned char *c = LC_PLOT_PALETTE[((color % LC_PLOT_PALETTE_SIZE) + LC_PLOT_PALETTE_SIZE) %
                                             LC_PLOT_PALETTE_SIZE];
    lc_cairo.cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
}

static void plot_font(cairo_t *cr, double size, bool bold)
{
    lc_cairo.cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    lc_cairo.cairo_set_font_size(cr, size);
}

static double plot_text_width(cairo_t *cr, const char *text)
{
    cairo_text_extents_t e;
    lc_cairo.cairo_text_extents(cr, text, &e);
    return e.x_advance;
}

/* Text with its baseline at y, anchored left (0), centred (0.5) or right (1) at x. */
static void plot_text(cairo_t *cr, const char *text, double x, double y, double anchor)
{
    lc_cairo.cairo_move_to(cr, x - anchor * plot_text_width(cr, text), y);
    lc_cairo.cairo_show_text(cr, text);
}

static void plot_dash(cairo_t *cr, bool dashed, double s)
{
    const double dash[2] = {7.0 * s, 4.0 * s};
    lc_cairo.cairo_set_dash(cr, dash, dashed ? 2 : 0, 0.0);
}

static void plot_curve_path(cairo_t *cr, const lc_plot_axes *a, const lc_plot_curve *cv)
{
    bool down = false;
    for (long i = 0; i < cv->count; i++) {
        if (!isfinite(cv->x[i]) || !isfinite(cv->y[i])) {
            down = false;
            continue;
        }
        double x = plot_px(a, cv->x[i]), y = plot_py(a, cv->y[i]);
        if (down) {
            lc_cairo.cairo_line_to(cr, x, y);
        } else {
            lc_cairo.cairo_move_to(cr, x, y);
            lc_cairo.cairo_line_to(cr, x, y); /* a lone point shows as a dot (round caps) */
            down = true;
        }
    }
}

typedef struct plot_box {
    double x, y, w, h;
} plot_box;

/* How many points spaced about one unit along the drawn curves fall in `box`. */
static long plot_box_cover(const lc_plot *plot, const lc_plot_axes *a, plot_box box)
{
    long hits = 0;
    for (int c = 0; c < plot->curve_count; c++) {
        const lc_plot_curve *cv = &plot->curves[c];
        double px = 0.0, py = 0.0;
        bool have = false;
        for (long i = 0; i < cv->count; i++) {
            if (!isfinite(cv->x[i]) || !isfinite(cv->y[i])) {
                have = false;
                continue;
            }
            double x = plot_px(a, cv->x[i]), y = plot_py(a, cv->y[i]);
            double len = have ? hypot(x - px, y - py) : 0.0;
            long n = have ? (long)fmin(ceil(len), 100000.0) : 0;
            for (long j = have ? 1 : 0; j <= n; j++) {
                double t = n > 0 ? (double)j / (double)n : 1.0;
                double qx = px + t * (x - px), qy = py + t * (y - py);
                if (!have) {
                    qx = x;
                    qy = y;
                }
                hits += qx >= box.x && qx <= box.x + box.w && qy >= box.y && qy <= box.y + box.h;
            }
            px = x;
            py = y;
            have = true;
        }
    }
    return hits;
}

static void plot_legend(cairo_t *cr, const lc_plot *plot, const lc_plot_axes *a)
{
    double s = a->scale, font = 13.0 * s, row = 18.0 * s, pad = 7.0 * s, swatch = 30.0 * s;
    double gap = 8.0 * s, inset = 10.0 * s;
    plot_font(cr, font, false);
    double text_w = 0.0;
    for (int c = 0; c < plot->curve_count; c++)
        text_w = fmax(text_w, plot_text_width(cr, plot->curves[c].label));
    double w = 2.0 * pad + swatch + gap + text_w, h = 2.0 * pad + plot->curve_count * row;
    double l = a->left + inset, r = a->right - inset - w, t = a->top + inset, b = a->bottom - inset - h;
    double cx = 0.5 * (a->left + a->right - w), cy = 0.5 * (a->top + a->bottom - h);
    /* In order of preference; the first covering the fewest curve points wins. If each
     * covers some, every position on a grid of 8·s steps, top to bottom and right to left,
     * competes too. */
    const double spots[8][2] = {{r, t}, {l, t}, {r, b}, {l, b}, {r, cy}, {l, cy}, {cx, t}, {cx, b}};
    plot_box best = {spots[0][0], spots[0][1], w, h};
    long best_cover = -1;
    for (int i = 0; i < 8 && best_cover != 0; i++) {
        plot_box box = {spots[i][0], spots[i][1], w, h};
        long cover = plot_box_cover(plot, a, box);
        if (best_cover < 0 || cover < best_cover) {
            best = box;
            best_cover = cover;
        }
    }
    double step = 8.0 * s;
    for (double y = t; best_cover > 0 && y <= b; y += step) {
        for (double x = r; best_cover > 0 && x >= l; x -= step) {
            plot_box box = {x, y, w, h};
            long cover = plot_box_cover(plot, a, box);
            if (cover < best_cover) {
                best = box;
                best_cover = cover;
            }
        }
    }

    lc_cairo.cairo_rectangle(cr, best.x, best.y, best.w, best.h);
    lc_cairo.cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.9);
    lc_cairo.cairo_fill_preserve(cr);
    lc_cairo.cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    lc_cairo.cairo_set_line_width(cr, 1.0 * s);
    lc_cairo.cairo_stroke(cr);
    for (int c = 0; c < plot->curve_count; c++) {
        const lc_plot_curve *cv = &plot->curves[c];
        double y = best.y + pad + (c + 0.5) * row;
        plot_rgb(cr, cv->color);
        lc_cairo.cairo_set_line_width(cr, 2.0 * s);
        plot_dash(cr, cv->dashed, s);
        lc_cairo.cairo_move_to(cr, best.x + pad, y);
        lc_cairo.cairo_line_to(cr, best.x + pad + swatch, y);
        lc_cairo.cairo_stroke(cr);
        plot_dash(cr, false, s);
        lc_cairo.cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
        plot_text(cr, cv->label, best.x + pad + swatch + gap, y + 0.36 * font, 0.0);
    }
}

static void plot_draw(cairo_t *cr, const lc_plot *plot)
{
    lc_plot_axes a;
    lc_plot_axes_of(plot, &a);
    double s = a.scale;
    char label[64];

    lc_cairo.cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    lc_cairo.cairo_paint(cr);
    lc_cairo.cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    lc_cairo.cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

    plot_ticks xt = plot_ticks_of(a.x_min, a.x_max, (a.right - a.left) / (90.0 * s));
    plot_ticks yt = plot_ticks_of(a.y_min, a.y_max, (a.bottom - a.top) / (50.0 * s));

    /* The grid, one path. */
    for (long k = xt.first; k <= xt.last; k++) {
        double x = plot_px(&a, (double)k * xt.step);
        lc_cairo.cairo_move_to(cr, x, a.top);
        lc_cairo.cairo_line_to(cr, x, a.bottom);
    }
    for (long k = yt.first; k <= yt.last; k++) {
        double y = plot_py(&a, (double)k * yt.step);
        lc_cairo.cairo_move_to(cr, a.left, y);
        lc_cairo.cairo_line_to(cr, a.right, y);
    }
    lc_cairo.cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    lc_cairo.cairo_set_line_width(cr, 1.0 * s);
    lc_cairo.cairo_stroke(cr);

    /* The curves, clipped to the plot rectangle widened by their width (a curve along y = 0
     * stays whole). */
    lc_cairo.cairo_save(cr);
    lc_cairo.cairo_rectangle(cr, a.left - 2.0 * s, a.top - 2.0 * s, a.right - a.left + 4.0 * s,
                    a.bottom - a.top + 4.0 * s);
    lc_cairo.cairo_clip(cr);
    lc_cairo.cairo_set_line_width(cr, 2.0 * s);
    for (int c = 0; c < plot->curve_count; c++) {
        plot_rgb(cr, plot->curves[c].color);
        plot_dash(cr, plot->curves[c].dashed, s);
        /* Butt caps keep the gaps of a dashed curve open. */
        lc_cairo.cairo_set_line_cap(cr, plot->curves[c].dashed ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
        plot_curve_path(cr, &a, &plot->curves[c]);
        lc_cairo.cairo_stroke(cr);
    }
    lc_cairo.cairo_restore(cr);

    /* The frame and the tick marks, one path. */
    lc_cairo.cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    lc_cairo.cairo_set_line_width(cr, 1.0 * s);
    lc_cairo.cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    lc_cairo.cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
    lc_cairo.cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
    for (long k = xt.first; k <= xt.last; k++) {
        double x = plot_px(&a, (double)k * xt.step);
        lc_cairo.cairo_move_to(cr, x, a.bottom);
        lc_cairo.cairo_line_to(cr, x, a.bottom + 5.0 * s);
    }
    for (long k = yt.first; k <= yt.last; k++) {
        double y = plot_py(&a, (double)k * yt.step);
        lc_cairo.cairo_move_to(cr, a.left, y);
        lc_cairo.cairo_line_to(cr, a.left - 5.0 * s, y);
    }
    lc_cairo.cairo_stroke(cr);
    lc_cairo.cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    lc_cairo.cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

    /* Tick numbers. */
    double font = 12.0 * s;
    plot_font(cr, font, false);
    for (long k = xt.first; k <= xt.last; k++) {
        plot_tick_label(&xt, k, label, sizeof label);
        plot_text(cr, label, plot_px(&a, (double)k * xt.step), a.bottom + 8.0 * s + font, 0.5);
    }
    double y_numbers_w = 0.0;
    for (long k = yt.first; k <= yt.last; k++) {
        plot_tick_label(&yt, k, label, sizeof label);
        y_numbers_w = fmax(y_numbers_w, plot_text_width(cr, label));
        plot_text(cr, label, a.left - 8.0 * s, plot_py(&a, (double)k * yt.step) + 0.36 * font, 1.0);
    }

    /* Axis names and title. */
    plot_font(cr, 13.0 * s, false);
    plot_text(cr, plot->x_label, 0.5 * (a.left + a.right), a.bottom + 8.0 * s + font + 20.0 * s, 0.5);
    lc_cairo.cairo_save(cr);
    lc_cairo.cairo_translate(cr, fmax(a.left - 8.0 * s - y_numbers_w - 8.0 * s, 14.0 * s), 0.5 * (a.top + a.bottom));
    lc_cairo.cairo_rotate(cr, -0.5 * PLOT_PI);
    plot_text(cr, plot->y_label, 0.0, 0.0, 0.5);
    lc_cairo.cairo_restore(cr);
    plot_font(cr, 15.0 * s, true);
    plot_text(cr, plot->title, 0.5 * (a.left + a.right), 0.5 * a.top + 5.0 * s, 0.5);

    plot_legend(cr, plot, &a);
}

/* ---- files ---- */

/* A temporary file beside the target, renamed over it when complete. */
typedef struct plot_tmp {
    char path[4096];
    FILE *fp;
    int err; /* the first errno of a failed write, else 0 */
} plot_tmp;

static lc_status plot_io_error(lc_diag *diag, const char *target, const char *what, int err)
{
    return lc_diag_set(diag, LC_ERROR_IO, target, 0, 0, NULL, "cannot write '%s'%s%s: %s", target,
                       what ? ": " : "", what ? what : "", strerror(err ? err : EIO));
}

static lc_status plot_tmp_open(plot_tmp *tmp, const char *target, lc_diag *diag)
{
    tmp->fp = NULL;
    tmp->err = 0;
    const char *slash = strrchr(target, '/');
    size_t dir_len = slash ? (size_t)(slash - target) + 1 : 0;
    int n = snprintf(tmp->path, sizeof tmp->path, "%.*s.%s.XXXXXX", (int)dir_len, target, target + dir_len);
    if (n < 0 || (size_t)n >= sizeof tmp->path) {
        tmp->path[0] = '\0';
        return plot_io_error(diag, target, NULL, ENAMETOOLONG);
    }
    int fd = mkstemp(tmp->path);
    if (fd < 0) {
        int err = errno;
        tmp->path[0] = '\0';
        return plot_io_error(diag, target, "creating a temporary file", err);
    }
    /* mkstemp makes 0600; keep the mode of a file we replace, else 0644 like an image. */
    struct stat st;
    mode_t mode = stat(target, &st) == 0 && S_ISREG(st.st_mode) ? (st.st_mode & 07777) : 0644;
    if (fchmod(fd, mode) != 0 || !(tmp->fp = fdopen(fd, "wb"))) {
        int err = errno;
        close(fd);
        unlink(tmp->path);
        tmp->path[0] = '\0';
        return plot_io_error(diag, target, NULL, err);
    }
    return LC_OK;
}

static void plot_tmp_write(plot_tmp *tmp, const void *data, size_t size)
{
    if (!tmp->err && size > 0 && fwrite(data, 1, size, tmp->fp) != size)
        tmp->err = errno ? errno : EIO;
}

/* Closes the file and renames it over the target, or removes it on any error. */
static lc_status plot_tmp_finish(plot_tmp *tmp, const char *target, bool keep, lc_diag *diag)
{
    int err = tmp->err;
    if (keep && !err && (fflush(tmp->fp) != 0 || ferror(tmp->fp)))
        err = errno ? errno : EIO;
    if (keep && !err && fsync(fileno(tmp->fp)) != 0)
        err = errno;
    if (fclose(tmp->fp) != 0 && keep && !err)
        err = errno ? errno : EIO;
    tmp->fp = NULL;
    if (keep && !err && rename(tmp->path, target) != 0)
        err = errno;
    if (!keep || err) {
        unlink(tmp->path);
        return keep ? plot_io_error(diag, target, NULL, err) : LC_OK;
    }
    return LC_OK;
}

static cairo_status_t plot_png_sink(void *closure, const unsigned char *data, unsigned int length)
{
    plot_tmp *tmp = closure;
    plot_tmp_write(tmp, data, length);
    return tmp->err ? CAIRO_STATUS_WRITE_ERROR : CAIRO_STATUS_SUCCESS;
}

typedef struct plot_buffer {
    unsigned char *data;
    size_t len, cap;
} plot_buffer;

static cairo_status_t plot_buffer_sink(void *closure, const unsigned char *data, unsigned int length)
{
    plot_buffer *b = closure;
    if (b->len + length > b->cap) {
        size_t cap = b->cap ? b->cap : 1 << 16;
        while (cap < b->len + length)
            cap *= 2;
        unsigned char *p = realloc(b->data, cap);
        if (!p)
            return CAIRO_STATUS_NO_MEMORY;
        b->data = p;
        b->cap = cap;
    }
    memcpy(b->data + b->len, data, length);
    b->len += length;
    return CAIRO_STATUS_SUCCESS;
}

static void plot_tmp_puts(plot_tmp *tmp, const char *text)
{
    plot_tmp_write(tmp, text, strlen(text));
}

/* Writes text with &, <, > and " escaped, and control characters other than newline as
 * spaces (XML 1.0 forbids most of them). */
static void plot_write_xml_text(plot_tmp *tmp, const char *text)
{
    for (const char *p = text; *p; p++) {
        unsigned char c = (unsigned char)*p;
        const char *esc = c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '"' ? "&quot;"
                          : c < 0x20 && c != '\n'                                       ? " "
                                                                                        : NULL;
        if (esc)
            plot_tmp_puts(tmp, esc);
        else
            plot_tmp_write(tmp, p, 1);
    }
}

static lc_status plot_cairo_error(lc_diag *diag, const char *path, cairo_status_t st)
{
    lc_status status = st == CAIRO_STATUS_NO_MEMORY      ? LC_ERROR_NOMEM
                       : st == CAIRO_STATUS_INVALID_STRING ? LC_ERROR_INVALID
                                                           : LC_ERROR_INTERNAL;
    return lc_diag_set(diag, status, path, 0, 0, NULL, "cannot draw '%s': cairo: %s%s", path,
                       lc_cairo.cairo_status_to_string(st),
                       st == CAIRO_STATUS_INVALID_STRING ? " (a label or title is not UTF-8)" : "");
}

/* cairo's SVG with <title> and <desc> put right after the <svg …> start tag. */
static void plot_write_svg(plot_tmp *tmp, const lc_plot *plot, const plot_buffer *b)
{
    size_t head = 0;
    for (size_t i = 0; i + 4 <= b->len; i++) {
        if (!memcmp(b->data + i, "<svg", 4)) {
            const unsigned char *end = memchr(b->data + i, '>', b->len - i);
            head = end ? (size_t)(end - b->data) + 1 : 0;
            break;
        }
    }
    plot_tmp_write(tmp, b->data, head);
    if (head > 0) {
        plot_tmp_puts(tmp, "\n<title>");
        plot_write_xml_text(tmp, plot->title);
        plot_tmp_puts(tmp, "</title>\n<desc>");
        for (int c = 0; c < plot->curve_count; c++) {
            plot_tmp_puts(tmp, c ? "\n" : "");
            plot_write_xml_text(tmp, plot->curves[c].label);
        }
        plot_tmp_puts(tmp, "</desc>");
    }
    plot_tmp_write(tmp, b->data + head, b->len - head);
}

lc_status lc_plot_write(const lc_plot *plot, const char *path, lc_diag *diag)
{
    lc_plot_format format;
    if (!lc_plot_format_of(path, &format))
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                           "cannot write '%s': the plot format is picked by the extension, .svg or .png", path);
    if (plot->width < LC_PLOT_SIZE_MIN || plot->width > LC_PLOT_SIZE_MAX || plot->height < LC_PLOT_SIZE_MIN ||
        plot->height > LC_PLOT_SIZE_MAX)
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                           "cannot write '%s': a plot is %d to %d units wide and high; got %d x %d", path,
                           LC_PLOT_SIZE_MIN, LC_PLOT_SIZE_MAX, plot->width, plot->height);
    if (plot->curve_count < 1 || !plot->curves || !plot->title || !plot->x_label || !plot->y_label)
        return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL, "cannot write '%s': no curves", path);
    for (int c = 0; c < plot->curve_count; c++) {
        const lc_plot_curve *cv = &plot->curves[c];
        if (!cv->label || cv->count < 1 || !cv->x || !cv->y)
            return lc_diag_set(diag, LC_ERROR_INVALID, path, 0, 0, NULL,
                               "cannot write '%s': curve %d has no label or no points", path, c + 1);
    }

    lc_status opened = lc_cairo_open(diag);
    if (opened != LC_OK)
        return opened;

    plot_buffer svg = {NULL, 0, 0};
    cairo_surface_t *surface =
        format == LC_PLOT_FORMAT_SVG
            ? lc_cairo.cairo_svg_surface_create_for_stream(plot_buffer_sink, &svg, plot->width, plot->height)
            : lc_cairo.cairo_image_surface_create(CAIRO_FORMAT_RGB24, plot->width, plot->height);
    cairo_t *cr = lc_cairo.cairo_create(surface);
    plot_draw(cr, plot);
    cairo_status_t st = lc_cairo.cairo_status(cr);
    lc_cairo.cairo_destroy(cr);
    if (st == CAIRO_STATUS_SUCCESS) {
        lc_cairo.cairo_surface_flush(surface);
        if (format == LC_PLOT_FORMAT_SVG)
            lc_cairo.cairo_surface_finish(surface); /* writes the document into `svg` */
        st = lc_cairo.cairo_surface_status(surface);
    }
    if (st != CAIRO_STATUS_SUCCESS) {
        lc_cairo.cairo_surface_destroy(surface);
        free(svg.data);
        return plot_cairo_error(diag, path, st);
    }

    plot_tmp tmp;
    lc_status status = plot_tmp_open(&tmp, path, diag);
    if (status == LC_OK) {
        if (format == LC_PLOT_FORMAT_SVG) {
            plot_write_svg(&tmp, plot, &svg);
        } else {
            st = lc_cairo.cairo_surface_write_to_png_stream(surface, plot_png_sink, &tmp);
            if (st != CAIRO_STATUS_SUCCESS && !tmp.err) {
                plot_tmp_finish(&tmp, path, false, diag);
                lc_cairo.cairo_surface_destroy(surface);
                return plot_cairo_error(diag, path, st);
            }
        }
        status = plot_tmp_finish(&tmp, path, true, diag);
    }
    lc_cairo.cairo_surface_destroy(surface);
    free(svg.data);
    /* No cairo object is left: drop cairo's font caches (and the fontconfig patterns they
     * hold), so a leak checker sees a clean exit. */
    lc_cairo.cairo_debug_reset_static_data();
    return status;
}
