/* SPDX-License-Identifier: MIT */
/* The lucerna command: dispatches to one file per command. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
    "usage: lucerna COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  render    render a scene to PNG, EXR or PFM\n"
    "  info      summarise a scene: objects, triangles, lamps, warnings\n"
    "  falloff   print a lamp's distance falloff\n"
    "  convert   write a scene as a complete Lucerna scene file (YAML or JSON)\n"
    "\n"
    "  lucerna --version       print the version\n"
    "  lucerna --help          this text\n"
    "  lucerna COMMAND --help  the options of COMMAND\n";

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(usage, stderr);
        return 2;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--version")) {
        printf("lucerna %s\n", LC_VERSION);
        return 0;
    }
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        fputs(usage, stdout);
        return 0;
    }
    if (!strcmp(cmd, "render"))
        return lc_cli_render(argc - 1, argv + 1);
    if (!strcmp(cmd, "info"))
        return lc_cli_info(argc - 1, argv + 1);
    if (!strcmp(cmd, "falloff"))
        return lc_cli_falloff(argc - 1, argv + 1);
    if (!strcmp(cmd, "convert"))
        return lc_cli_convert(argc - 1, argv + 1);
    fprintf(stderr, "lucerna: error: unknown command \"%s\"; expected render, info, falloff or convert\n%s", cmd, usage);
    return 2;
}
