/* SPDX-License-Identifier: MIT */
#ifndef LC_CLI_H
#define LC_CLI_H
/* Each command takes argv with argv[0] = the command's name; returns the exit status. */
int lc_cli_falloff(int argc, char **argv);
int lc_cli_render(int argc, char **argv);
int lc_cli_info(int argc, char **argv);
int lc_cli_convert(int argc, char **argv);
int lc_cli_merge(int argc, char **argv);
int lc_cli_panel(int argc, char **argv);
typedef struct lc_scene lc_scene;
void lc_cli_info_blend(const lc_scene *scene);
#endif
