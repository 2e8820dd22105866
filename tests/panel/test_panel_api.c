/* SPDX-License-Identifier: MIT */
/* The panel's HTTP API over raw sockets: the server on port 0 with a fixed token, on a copy
 * of tests/panel/scene.yaml. Schema, edits and clamping, every bad request's status and
 * JSON message, Host/Origin/token checks, undo/redo, and the Save round trip: the file
 * differs from the original only in the edited values, and rendering the saved file equals
 * rendering the original with the printed --set lines. */
#include "check.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "lucerna/render.h"
#include "lucerna/scene.h"
#include "panel/panel.h"

static int port;
static char response[1 << 20];

/* Sends a raw request and reads the whole response (Connection: close); returns the status. */
static int http(const char *raw, size_t len)
{
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    struct sockaddr_in sin = {0};
    sin.sin_family = AF_INET;
    sin.sin_port = htons((uint16_t)port);
    sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd, (struct sockaddr *)&sin, sizeof sin) != 0) {
        close(fd);
        return -1;
    }
    size_t w = 0;
    while (w < len) {
        ssize_t k = write(fd, raw + w, len - w);
        if (k <= 0)
            break;
        w += (size_t)k;
    }
    size_t n = 0;
    for (;;) {
        ssize_t k = read(fd, response + n, sizeof response - 1 - n);
        if (k <= 0)
            break;
        n += (size_t)k;
    }
    response[n] = '\0';
    close(fd);
    int status = 0;
    sscanf(response, "HTTP/1.%*d %d", &status);
    return status;
}

static int request(const char *method, const char *url, const char *host, const char *extra,
                   const char *type, const char *body)
{
    static char raw[1 << 18];
    char h[64];
    snprintf(h, sizeof h, "127.0.0.1:%d", port);
    int n = snprintf(raw, sizeof raw, "%s %s HTTP/1.1\r\nHost: %s\r\nConnection: close\r\n%s", method, url,
                     host ? host : h, extra ? extra : "X-Lucerna-Token: t0k3n\r\n");
    if (type)
        n += snprintf(raw + n, sizeof raw - (size_t)n, "Content-Type: %s\r\n", type);
    if (body)
        n += snprintf(raw + n, sizeof raw - (size_t)n, "Content-Length: %zu\r\n\r\n%s", strlen(body), body);
    else
        n += snprintf(raw + n, sizeof raw - (size_t)n, "\r\n");
    return http(raw, (size_t)n);
}

static int post(const char *url, const char *body)
{
    return request("POST", url, NULL, NULL, "application/json", body);
}

static const char *body_of(void)
{
    const char *b = strstr(response, "\r\n\r\n");
    return b ? b + 4 : "";
}

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    size_t r = fread(b, 1, (size_t)n, f);
    b[r] = '\0';
    fclose(f);
    *len = r;
    return b;
}

static lc_image *render_file(const char *path, const char *const *sets, int n)
{
    lc_scene *s = NULL;
    lc_image *img = NULL;
    lc_diag d;
    lc_diag_init(&d);
    if (lc_scene_load(path, sets, n, &s, &d) != LC_OK)
        return NULL;
    lc_render_options o;
    lc_render_options_init(&o);
    lc_render(s, &o, &img, NULL, &d);
    lc_scene_destroy(s);
    return img;
}

int main(void)
{
    const char *src = getenv("LC_SOURCE_DIR");
    char scene[4096], copy[] = "/tmp/lc-panel-api-XXXXXX";
    snprintf(scene, sizeof scene, "%s/tests/panel/scene.yaml", src ? src : "..");
    CHECK(mkdtemp(copy) != NULL);
    char path[4200], orig_path[4200];
    snprintf(path, sizeof path, "%s/scene.yaml", copy);
    snprintf(orig_path, sizeof orig_path, "%s/original.yaml", copy);
    size_t olen = 0;
    char *original = read_all(scene, &olen);
    CHECK(original != NULL);
    FILE *f = fopen(path, "wb");
    fwrite(original, 1, olen, f);
    fclose(f);
    f = fopen(orig_path, "wb");
    fwrite(original, 1, olen, f);
    fclose(f);

    lc_panel_options o = {0};
    o.scene_path = path;
    o.token = "t0k3n";
    o.threads = 2;
    lc_panel *p = NULL;
    lc_diag d;
    lc_diag_init(&d);
    CHECK(lc_panel_start(&o, &p, &d) == LC_OK);
    port = lc_panel_port(p);
    CHECK(port > 0);

    /* The schema: the scene's compat, Blender 2.49's labels, ranges, defaults. */
    CHECK(request("GET", "/api/schema", NULL, NULL, NULL, NULL) == 200);
    CHECK_STR_CONTAINS(body_of(), "\"compat\":\"2.49\"");
    CHECK_STR_CONTAINS(body_of(), "\"key\":\"distance\",\"kind\":\"float\",\"widget\":\"number\",\"label\":\"Dist\",\"panel\":\"Lamp\"");
    CHECK_STR_CONTAINS(body_of(), "\"label\":\"No Diffuse\",\"panel\":\"Lamp\",\"order\":6,\"inverted\":true");
    CHECK_STR_CONTAINS(body_of(), "\"label\":\"Samples\",\"panel\":\"Shadow\",\"order\":7,\"inverted\":false,\"min\":1,\"min_open\":false,\"max\":16");
    CHECK_STR_CONTAINS(body_of(), "\"default\":20"); /* 2.49's new-lamp Dist */
    /* The types that show a key come from the key table's masks (area aliases left out). */
    CHECK_STR_CONTAINS(body_of(), "\"tip\":\"Spot Size: the angle of the cone (radians)\",\"types\":[\"SPOT\"]");
    CHECK_STR_CONTAINS(body_of(), "\"tip\":\"Samples² shadow rays a shading point\",\"types\":[\"POINT\",\"SUN\",\"SPOT\"]");
    CHECK_STR_CONTAINS(body_of(), "{\"value\":\"RECTANGLE\",\"label\":\"Rect\"}");
    CHECK(request("GET", "/api/state", NULL, NULL, NULL, NULL) == 200);
    CHECK_STR_CONTAINS(body_of(), "\"name\":\"Lamp\",\"object\":7");
    CHECK_STR_CONTAINS(body_of(), "\"energy\":1.5");

    /* Security: Host, Origin, token. */
    CHECK(request("GET", "/api/state", "evil.example:80", NULL, NULL, NULL) == 403);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"Host\"");
    CHECK(request("GET", "/api/state", NULL, "X-Lucerna-Token: t0k3n\r\nOrigin: http://evil.example\r\n", NULL, NULL) == 403);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"Origin\"");
    CHECK(request("GET", "/api/state", NULL, "", NULL, NULL) == 403);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"token\"");
    CHECK(request("GET", "/api/state", NULL, "X-Lucerna-Token: wrong\r\n", NULL, NULL) == 403);
    CHECK(request("GET", "/api/state?token=t0k3n", NULL, "", NULL, NULL) == 200);
    /* The page itself needs no token (it holds none); the API does. */
    CHECK(request("GET", "/", NULL, "", NULL, NULL) == 200);
    CHECK_STR_CONTAINS(response, "Content-Type: text/html");
    CHECK(request("GET", "/../../etc/passwd", NULL, NULL, NULL, NULL) == 404);

    /* Bad requests: status, JSON message naming the field; the state stays. */
    CHECK(request("GET", "/api/nothing", NULL, NULL, NULL, NULL) == 404);
    CHECK_STR_CONTAINS(body_of(), "\"error\":\"no such API: /api/nothing\"");
    CHECK(request("PUT", "/api/set", NULL, NULL, "application/json", "{}") == 405);
    CHECK_STR_CONTAINS(body_of(), "expected POST");
    CHECK(request("POST", "/api/state", NULL, NULL, "application/json", "{}") == 405);
    CHECK(request("POST", "/api/set", NULL, NULL, "text/plain", "{}") == 415);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"Content-Type\"");
    char *big = malloc(70000);
    memset(big, ' ', 69999);
    big[0] = '{';
    big[69998] = '}';
    big[69999] = '\0';
    CHECK(post("/api/set", big) == 413);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"body\"");
    free(big);
    CHECK(post("/api/set", "{\"lamp\": \"Lamp\",}") == 400);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"body\"");
    CHECK(post("/api/set", "{\"lamp\":\"Nope\",\"key\":\"energy\",\"value\":1}") == 404);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"lamp\"");
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"enrgy\",\"value\":1}") == 400);
    CHECK_STR_CONTAINS(body_of(), "unknown lamp key \\\"enrgy\\\"\",\"field\":\"key\"");
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"energy\",\"value\":true}") == 400);
    CHECK_STR_CONTAINS(body_of(), "\"error\":\"expected a number for energy\",\"field\":\"value\"");
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"falloff_type\",\"value\":\"INVERSE_COEFFICIENTS\"}") == 400);
    CHECK_STR_CONTAINS(body_of(), "expected one of CONSTANT, INVERSE_LINEAR, INVERSE_SQUARE, CUSTOM_CURVE, LINEAR_QUADRATIC_WEIGHTED for falloff_type");
    CHECK(post("/api/curve", "{\"lamp\":\"Lamp\",\"op\":\"insert\",\"points\":[[0,1]]}") == 400);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"points\"");
    CHECK(post("/api/redo", "{}") == 409);
    CHECK(request("GET", "/api/state", NULL, NULL, NULL, NULL) == 200);
    CHECK_STR_CONTAINS(body_of(), "\"rev\":0,");
    CHECK_STR_CONTAINS(body_of(), "\"edits\":0");

    /* Clamping to the validator's range: Dist must be > 0 (the panel's least is 0.01),
     * samples 1 … 16, rounded. */
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"distance\",\"value\":-5}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"distance\":0.00999999978");
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"shadow_ray_samples\",\"value\":40.4}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"shadow_ray_samples\":16");
    /* Undo both, redo one, undo again: back to no edits. */
    CHECK(post("/api/undo", "{}") == 200);
    CHECK(post("/api/undo", "{}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"edits\":0");
    CHECK_STR_CONTAINS(body_of(), "\"distance\":20");
    CHECK(post("/api/undo", "{}") == 409);
    CHECK(post("/api/redo", "{}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"distance\":0.00999999978");
    CHECK(post("/api/undo", "{}") == 200);
    /* A group makes one undo step of several edits (a drag). */
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"distance\",\"value\":12,\"group\":\"g\"}") == 200);
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"distance\",\"value\":11,\"group\":\"g\"}") == 200);
    CHECK(post("/api/undo", "{}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"can_undo\":false");

    /* Curve ops through the library: insert at (0.5, 0.25), selected alone. */
    CHECK(post("/api/curve", "{\"lamp\":\"Lamp\",\"op\":\"insert\",\"x\":0.5,\"y\":0.25,\"commit\":false}") == 200);
    CHECK_STR_CONTAINS(body_of(), "{\"curve\":{\"points\":[[0,1],[0.5,0.25],[1,0]],\"handle_types\":[\"AUTO\",\"AUTO\",\"AUTO\"],\"selected\":[false,true,false]");
    CHECK(post("/api/curve", "{\"lamp\":\"Lamp\",\"op\":\"move\",\"points\":[[0,1],[0.5,0.25],[1,0]],\"selected\":[false,true,false],\"dx\":0.13,\"dy\":0.3,\"snap\":true,\"commit\":false}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"points\":[[0,1],[0.625,0.5],[1,0]]");

    /* The falloff plot's numbers: Inverse Linear D / (D + r) at r = 0, 20, 40. */
    CHECK(request("GET", "/api/falloff?lamp=Lamp&n=3&rmax=40", NULL, NULL, NULL, NULL) == 200);
    CHECK_STR_CONTAINS(body_of(), "\"r\":[0,20,40],\"v\":[1,0.5,0.333333343]");
    CHECK(request("GET", "/api/falloff?lamp=Lamp&n=1", NULL, NULL, NULL, NULL) == 400);
    CHECK_STR_CONTAINS(body_of(), "\"field\":\"n\"");

    /* Nothing was written by any of this. */
    size_t len = 0;
    char *now = read_all(path, &len);
    CHECK(len == olen && !memcmp(now, original, olen));
    free(now);

    /* Save round trip: Energy 2.5, Sphere on, Dist 15. */
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"energy\",\"value\":2.5}") == 200);
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"use_sphere\",\"value\":true}") == 200);
    CHECK(post("/api/set", "{\"lamp\":\"Lamp\",\"key\":\"distance\",\"value\":15}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"sets\":[\"objects.Lamp.lamp.energy=2.5\",\"objects.Lamp.lamp.use_sphere=true\",\"objects.Lamp.lamp.distance=15\"]");
    CHECK(post("/api/save", "{}") == 200);
    CHECK_STR_CONTAINS(body_of(), "\"edits\":0");
    char *saved = read_all(path, &len);
    /* Expected by hand: the two values replaced in place, the new key under the lamp's
     * last key at its indentation; every other byte as it was. */
    char expected[8192];
    const char *e1 = strstr(original, "energy: 1.5"), *e2 = strstr(original, "distance: 20");
    const char *e3 = strstr(original, "shadow_method: RAY_SHADOW\n");
    CHECK(e1 && e2 && e3 && e1 < e2 && e2 < e3);
    snprintf(expected, sizeof expected, "%.*senergy: 2.5%.*sdistance: 15%.*sshadow_method: RAY_SHADOW\n      use_sphere: true\n%s",
             (int)(e1 - original), original, (int)(e2 - (e1 + 11)), e1 + 11, (int)(e3 - (e2 + 12)), e2 + 12,
             e3 + strlen("shadow_method: RAY_SHADOW\n"));
    CHECK(saved && !strcmp(saved, expected));
    free(saved);
    lc_panel_stop(p);

    /* The saved file renders as the original with the --set lines. */
    const char *sets[] = {"objects.Lamp.lamp.energy=2.5", "objects.Lamp.lamp.use_sphere=true",
                          "objects.Lamp.lamp.distance=15"};
    lc_image *a = render_file(path, NULL, 0), *b = render_file(orig_path, sets, 3);
    CHECK(a && b);
    if (a && b) {
        int w = lc_render_image_width(a), h = lc_render_image_height(a);
        CHECK(w == lc_render_image_width(b) && h == lc_render_image_height(b));
        CHECK(!memcmp(lc_render_image_pixels(a), lc_render_image_pixels(b), (size_t)w * (size_t)h * 16));
        lc_image *c = render_file(orig_path, NULL, 0);
        CHECK(c && memcmp(lc_render_image_pixels(a), lc_render_image_pixels(c), (size_t)w * (size_t)h * 16));
        lc_render_image_destroy(c);
    }
    lc_render_image_destroy(a);
    lc_render_image_destroy(b);
    unlink(path);
    unlink(orig_path);
    rmdir(copy);
    free(original);
    return lc_check_finish();
}
