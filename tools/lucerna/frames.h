/* SPDX-License-Identifier: MIT */
/* lucerna render's frames and tiles (docs/cli.md § Frames, § Tiles): --frames, --frame,
 * --no-overwrite, --placeholders, --tile; Blender's output naming; the tile grid and its
 * signature file, shared with lucerna merge. */
#ifndef LC_CLI_FRAMES_H
#define LC_CLI_FRAMES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lucerna/render.h"
#include "lucerna/scene.h"

typedef struct lc_cli_frames {
    bool has_range;            /* --frames A-B[:STEP] or --frame N */
    long first, last, step;
    bool no_overwrite, placeholders;
    long tile_index, tile_count; /* --tile I/N; 0/0 = the whole frame */
} lc_cli_frames;

/* If argv[*i] is one of the options above, reads it (and its value, advancing *i) and returns
 * 1; returns 0 for any other argument, and 2 after printing a usage error. */
int lc_cli_frames_option(lc_cli_frames *f, int argc, char **argv, int *i);

/* True when the run is not the plain still of the old command: a frame option, a tile, or an
 * animated scene. */
bool lc_cli_frames_wanted(const lc_cli_frames *f, const lc_scene *scene);

/* Renders the frames (or the tile of each) and writes them; returns the exit status. */
int lc_cli_render_frames(lc_scene *scene, const char *scene_path, const char *const *sets,
                         int set_count, lc_render_options *options, const lc_cli_frames *f,
                         const char *out_pattern, int depth, bool progress_lines);

/* Blender's frame path rule (BLI_path_frame, checked against Blender 2.79's
 * RenderSettings.frame_path): the last run of '#' in the file name (not in a folder) becomes
 * the frame number with at least that many digits ("%.*d"); a name without '#' gets the frame
 * with 4 digits at the end of its stem (before the extension). False if it does not fit. */
bool lc_cli_frame_path(const char *pattern, long frame, char *out, size_t size);

/* The deterministic tile grid: N tiles in rows × cols with rows the largest divisor of N not
 * above √N; tile I (1-based) is row (I−1) / cols, column (I−1) % cols, counted from the top
 * left, covering x in [⌊c·W/cols⌋, ⌊(c+1)·W/cols⌋) and the same for y. False (with *why) when
 * the frame has fewer pixels than columns or rows. */
bool lc_cli_tile_rect(int width, int height, long index, long count, int rect[4], int *cols,
                      int *rows);

/* The signature a tile's ".tile" file stores: FNV-1a 64 of the scene file, the --set options,
 * the frame and the PNG depth. */
bool lc_cli_scene_signature(const char *scene_path, const char *const *sets, int set_count,
                            long frame, int depth, uint64_t *out);

#endif
