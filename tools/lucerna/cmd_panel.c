/* SPDX-License-Identifier: MIT */
/* lucerna panel SCENE: serves the Lamp panel page (docs/panel.md) until Ctrl+C. */
#include <pthread.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "panel/panel.h"

static const char usage[] =
    "usage: lucerna panel SCENE [--port N] [--listen ADDR] [--output FILE] [--threads N]\n"
    "\n"
    "Serves a local web page to light SCENE live: the render preview, the Lamp and Shadow\n"
    "panels, the Falloff Curve editor, Save (into SCENE, keeping the rest of the file) and\n"
    "Render (FILE, default SCENE with .png). Prints the page's URL; Ctrl+C stops.\n"
    "  --port N       the port (default 0: any free one)\n"
    "  --listen ADDR  the IPv4 address to bind (default 127.0.0.1; others are reachable\n"
    "                 from the network: a warning is printed)\n";

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end = NULL;
    long v = strtol(s, &end, 10);
    if (!*s || *end || v < lo || v > hi)
        return 0;
    *out = (int)v;
    return 1;
}

int lc_cli_panel(int argc, char **argv)
{
    lc_panel_options o;
    memset(&o, 0, sizeof o);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(usage, stdout);
            return 0;
        }
        bool has = i + 1 < argc;
        if (!strcmp(a, "--port") && has) {
            if (!parse_int(argv[++i], 0, 65535, &o.port)) {
                fprintf(stderr, "lucerna panel: error: --port: expected 0..65535; got \"%s\"\n", argv[i]);
                return 2;
            }
        } else if (!strcmp(a, "--listen") && has) {
            o.listen = argv[++i];
        } else if (!strcmp(a, "--output") && has) {
            o.output = argv[++i];
        } else if (!strcmp(a, "--threads") && has) {
            if (!parse_int(argv[++i], 1, 1024, &o.threads)) {
                fprintf(stderr, "lucerna panel: error: --threads: expected 1..1024; got \"%s\"\n", argv[i]);
                return 2;
            }
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "lucerna panel: error: unknown option \"%s\" (or it needs a value)\n%s", a, usage);
            return 2;
        } else if (!o.scene_path) {
            o.scene_path = a;
        } else {
            fprintf(stderr, "lucerna panel: error: expected one SCENE; got \"%s\" too\n", a);
            return 2;
        }
    }
    if (!o.scene_path) {
        fputs(usage, stderr);
        return 2;
    }
    /* Block the stop signals in every thread; this one waits for them. */
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop, NULL);
    signal(SIGPIPE, SIG_IGN);
    lc_panel *p = NULL;
    lc_diag diag;
    lc_diag_init(&diag);
    if (lc_panel_start(&o, &p, &diag) != LC_OK) {
        char msg[2048];
        fprintf(stderr, "lucerna panel: error: %s\n", lc_diag_format(&diag, msg, sizeof msg));
        return diag.status == LC_ERROR_INVALID ? 2 : 1;
    }
    if (o.listen && strcmp(o.listen, "127.0.0.1"))
        fprintf(stderr, "lucerna panel: warning: listening on %s: anyone who can reach it and knows the token can edit and save %s\n",
                o.listen, o.scene_path);
    printf("http://%s:%d/?token=%s\n", o.listen ? o.listen : "127.0.0.1", lc_panel_port(p), lc_panel_token(p));
    fflush(stdout);
    int sig = 0;
    sigwait(&stop, &sig);
    lc_panel_stop(p);
    fprintf(stderr, "lucerna panel: stopped (unsaved edits were not written)\n");
    return 0;
}
