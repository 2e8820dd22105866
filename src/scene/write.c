/* The scene writer (lc_scene_write): a loaded scene back to a complete lucerna/1 file, YAML
 * or JSON, every key of every section in the order of the key tables (keys.h), so that
 * loading the output gives the same scene model bit for bit. */
#define _DEFAULT_SOURCE /* realpath */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "core/diag.h"
#include "io/image.h"
#include "scene/keys.h"
#include "scene/scene.h"

/* ---- the output text ---- */

enum { EM_MAX_DEPTH = 16 };

typedef struct em_level {
    bool map;     /* a mapping (else a sequence) */
    bool flow;    /* [a, b] / {k: v} (else one item per line) */
    bool dash;    /* YAML: a block mapping that is a block sequence's item ("- " written) */
    size_t count; /* items (pairs) written */
} em_level;

typedef struct emitter {
    char *text;
    size_t size, capacity;
    bool json;
    bool nomem;
    bool after_key; /* a key was written; its value comes next */
    int depth;
    em_level level[EM_MAX_DEPTH];
} emitter;

static void put(emitter *e, const char *s, size_t n)
{
    if (e->nomem)
        return;
    if (e->size + n + 1 > e->capacity) {
        size_t cap = e->capacity ? e->capacity : 4096;
        while (cap < e->size + n + 1)
            cap *= 2;
        char *t = realloc(e->text, cap);
        if (!t) {
            e->nomem = true;
            return;
        }
        e->text = t;
        e->capacity = cap;
    }
    memcpy(e->text + e->size, s, n);
    e->size += n;
    e->text[e->size] = '\0';
}

static void puts_(emitter *e, const char *s)
{
    put(e, s, strlen(s));
}

static void newline(emitter *e, int indent)
{
    if (e->size > 0 && e->text[e->size - 1] != '\n')
        puts_(e, "\n");
    for (int i = 0; i < indent; i++)
        puts_(e, " ");
}

/* Whatever comes before a value or a container in the current level. */
static void before_item(emitter *e)
{
    if (e->after_key) {
        e->after_key = false;
        return;
    }
    if (e->depth == 0)
        return;
    em_level *l = &e->level[e->depth - 1];
    if (l->map)
        return; /* a key went first */
    if (l->flow)
        puts_(e, l->count ? ", " : "");
    else if (e->json)
        puts_(e, l->count ? "," : ""), newline(e, 2 * e->depth);
    else
        newline(e, 2 * (e->depth - 1)), puts_(e, "- ");
    l->count++;
}

static void key(emitter *e, const char *k)
{
    em_level *l = &e->level[e->depth - 1];
    if (l->flow)
        puts_(e, l->count ? ", " : "");
    else if (e->json)
        puts_(e, l->count ? "," : ""), newline(e, 2 * e->depth);
    else if (!(l->dash && l->count == 0))
        newline(e, 2 * (e->depth - 1));
    l->count++;
    if (e->json)
        puts_(e, "\""), puts_(e, k), puts_(e, "\":");
    else
        puts_(e, k), puts_(e, ":");
    e->after_key = true;
}

/* A value after a key gets one space; in a sequence, none. */
static void value_start(emitter *e)
{
    bool after = e->after_key;
    before_item(e);
    if (after)
        puts_(e, " ");
}

static void begin(emitter *e, bool map, bool flow)
{
    bool after = e->after_key;
    bool in_block_seq = !after && e->depth > 0 && !e->level[e->depth - 1].map &&
                        !e->level[e->depth - 1].flow;
    before_item(e);
    if (e->depth == EM_MAX_DEPTH) { /* the scene format nests 6 deep */
        e->nomem = true;
        return;
    }
    flow = flow || (e->depth > 0 && e->level[e->depth - 1].flow);
    if (e->json || flow)
        puts_(e, after ? " " : ""), puts_(e, map ? "{" : "[");
    e->level[e->depth++] = (em_level){map, flow, !e->json && !flow && map && in_block_seq, 0};
}

static void end(emitter *e)
{
    em_level l = e->level[--e->depth];
    if (e->json && !l.flow && l.count)
        newline(e, 2 * e->depth);
    if (e->json || l.flow)
        puts_(e, l.map ? "}" : "]");
    else if (!l.count)
        puts_(e, l.map ? " {}" : " []");
}

static void number(emitter *e, const char *text)
{
    value_start(e);
    puts_(e, text);
}

/* An enum name or a fixed word: plain in YAML, a string in JSON. */
static void word(emitter *e, const char *w)
{
    value_start(e);
    if (e->json)
        puts_(e, "\""), puts_(e, w), puts_(e, "\"");
    else
        puts_(e, w);
}

/* Any text, double-quoted with JSON's escapes (which YAML's double quotes read the same).
 * Besides the C0 controls and DEL, the characters YAML does not allow unescaped are escaped
 * too: the C1 controls U+0080 … U+009F, U+FEFF, U+FFFE and U+FFFF. */
static void string(emitter *e, const char *s)
{
    value_start(e);
    puts_(e, "\"");
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char esc[8];
        if (*p == '"' || *p == '\\') {
            esc[0] = '\\', esc[1] = (char)*p, esc[2] = '\0';
        } else if (*p < 0x20 || *p == 0x7F) {
            snprintf(esc, sizeof esc, "\\u%04x", *p);
        } else if (p[0] == 0xC2 && p[1] >= 0x80 && p[1] <= 0x9F) {
            snprintf(esc, sizeof esc, "\\u%04x", p[1]);
            p++;
        } else if (p[0] == 0xEF && ((p[1] == 0xBB && p[2] == 0xBF) ||
                                    (p[1] == 0xBF && (p[2] == 0xBE || p[2] == 0xBF)))) {
            snprintf(esc, sizeof esc, "\\u%s", p[1] == 0xBB ? "feff" : p[2] == 0xBE ? "fffe" : "ffff");
            p += 2;
        } else {
            esc[0] = (char)*p, esc[1] = '\0';
        }
        puts_(e, esc);
    }
    puts_(e, "\"");
}

static void boolean(emitter *e, bool v)
{
    number(e, v ? "true" : "false");
}

static void integer(emitter *e, long long v)
{
    char t[32];
    snprintf(t, sizeof t, "%lld", v);
    number(e, t);
}

typedef struct writer {
    emitter e;
    const lc_scene *scene;
    const char *mesh_folder; /* absolute, resolved */
    lc_diag *diag;
    lc_status status;
} writer;

/* The shortest %.Ng text that the loader itself (lc_read_float, with the key's range) reads
 * back to the same bits. Usually %.9g or fewer digits; a value next to a range end may need
 * more (FLT_MAX: %.9g gives 3.40282347e+38, which is above FLT_MAX as a double and rejected,
 * %.10g 3.402823466e+38 is not). -0 stays "-0"; whole numbers below 2^24 are integers. */
static bool format_float(float v, lc_range range, char out[40])
{
    lc_load_ctx c = {NULL, "", LC_COMPAT_249, LC_OK};
    lc_yaml_node n = {.kind = LC_YAML_SCALAR, .text = out, .plain = true};
    for (int digits = 0; digits <= 17; digits++) {
        if (digits == 0) {
            if (!(v == (float)(long)v && fabsf(v) < 16777216.0f))
                continue;
            snprintf(out, 40, "%.0f", (double)v);
        } else {
            snprintf(out, 40, "%.*g", digits, (double)v);
        }
        n.length = strlen(out);
        float back;
        c.status = LC_OK;
        if (lc_read_float(&c, &n, "", range, &back) && !memcmp(&back, &v, sizeof v))
            return true;
    }
    return false;
}

static void real_in(writer *w, float v, lc_range range)
{
    char t[40];
    if (!format_float(v, range, t) && w->status == LC_OK)
        w->status = lc_diag_set(w->diag, LC_ERROR_INTERNAL, w->scene->file, 0, 0, "",
                                "cannot write %.9g so that it reads back", (double)v);
    number(&w->e, t);
}

static void reals_in(writer *w, const float *v, int n, lc_range range)
{
    begin(&w->e, false, true);
    for (int i = 0; i < n; i++)
        real_in(w, v[i], range);
    end(&w->e);
}

static void reals(writer *w, const float *v, int n)
{
    reals_in(w, v, n, LC_RANGE_ANY);
}

/* ---- the sections ---- */

typedef bool (*own_writer)(writer *w, const lc_scene_key *f, const void *base);

/* Writes the entries of `fields` with a bit of `mask`, in table order; entries marked
 * LC_KEY_OWN_WRITE go to `own`, which returns false to leave the key out. */
static void write_fields(writer *w, const lc_scene_key *fields, unsigned mask, const void *base,
                         own_writer own)
{
    emitter *e = &w->e;
    for (const lc_scene_key *f = fields; f->name && w->status == LC_OK; f++) {
        if (!(f->mask & mask))
            continue;
        const char *at = (const char *)base + f->offset;
        if (f->flags & LC_KEY_OWN_WRITE) {
            own(w, f, base);
            continue;
        }
        key(e, f->name);
        switch (f->kind) {
        case LC_KEY_FLOAT:
            real_in(w, *(const float *)at, f->range);
            break;
        case LC_KEY_FLOAT3:
            reals_in(w, (const float *)at, 3, f->range);
            break;
        case LC_KEY_INT:
            integer(e, *(const int *)at);
            break;
        case LC_KEY_UINT32:
            integer(e, *(const uint32_t *)at);
            break;
        case LC_KEY_BOOL:
            boolean(e, *(const bool *)at);
            break;
        case LC_KEY_ENUM: {
            int v = *(const int *)at, i = 0;
            while (f->names[i] && (f->values ? f->values[i] : i) != v)
                i++;
            word(e, f->names[i] ? f->names[i] : "?");
            if (!f->names[i])
                w->status = lc_diag_set(w->diag, LC_ERROR_INTERNAL, w->scene->file, 0, 0,
                                        f->name, "no name for the value %d", v);
            break;
        }
        case LC_KEY_LAYERS: {
            uint32_t layers = *(const uint32_t *)at;
            begin(e, false, true);
            for (int i = 0; i < LC_SCENE_LAYER_COUNT; i++)
                if (layers & (1u << i))
                    integer(e, i);
            end(e);
            break;
        }
        case LC_KEY_OTHER:
            break;
        }
    }
}

/* A section's own key that this file does not know: a new key in keys.c wants its writer
 * here (the conversion tests fail loudly rather than drop it). */
static bool unknown_own(writer *w, const lc_scene_key *f)
{
    if (w->status == LC_OK)
        w->status = lc_diag_set(w->diag, LC_ERROR_INTERNAL, w->scene->file, 0, 0, f->name,
                                "the scene writer has no code for the key `%s`", f->name);
    return false;
}

static bool own_camera(writer *w, const lc_scene_key *f, const void *base)
{
    const lc_scene_camera *cam = base;
    if (!strcmp(f->name, "rotation_euler")) {
        if (!cam->has_look_at)
            key(&w->e, f->name), reals(w, cam->rotation_euler, 3);
        return true;
    }
    if (!strcmp(f->name, "look_at")) {
        if (cam->has_look_at)
            key(&w->e, f->name), reals(w, cam->look_at, 3);
        return true;
    }
    return unknown_own(w, f);
}

static bool own_primitive(writer *w, const lc_scene_key *f, const void *base)
{
    const lc_primitive *q = base;
    if (!strcmp(f->name, "primitive")) {
        key(&w->e, f->name);
        word(&w->e, lc_primitive_names[q->type]);
        return true;
    }
    return unknown_own(w, f);
}

static bool own_curve(writer *w, const lc_scene_key *f, const void *base)
{
    const lc_curve *curve = base;
    emitter *e = &w->e;
    if (!strcmp(f->name, "points")) {
        key(e, f->name);
        begin(e, false, true);
        for (int i = 0; i < curve->count; i++) {
            float xy[2] = {curve->points[i].x, curve->points[i].y};
            reals(w, xy, 2);
        }
        end(e);
    } else if (!strcmp(f->name, "handle_types")) {
        key(e, f->name);
        begin(e, false, true);
        for (int i = 0; i < curve->count; i++)
            word(e, lc_handle_names[curve->points[i].handle]);
        end(e);
    } else if (!strcmp(f->name, "extend")) {
        key(e, f->name);
        word(e, lc_extend_names[curve->extend]);
    } else if (!strcmp(f->name, "use_clip")) {
        key(e, f->name);
        boolean(e, curve->use_clip);
    } else {
        return unknown_own(w, f);
    }
    return true;
}

static bool own_lamp(writer *w, const lc_scene_key *f, const void *base)
{
    const lc_lamp *lamp = base;
    if (!strcmp(f->name, "falloff_curve")) {
        key(&w->e, f->name);
        begin(&w->e, true, false);
        write_fields(w, lc_keys_curve, ~0u, &lamp->falloff_curve, own_curve);
        end(&w->e);
        return true;
    }
    return unknown_own(w, f);
}

/* `target` (absolute, resolved) relative to the folder `from` (absolute, resolved). */
static char *relative_path(const char *from, const char *target)
{
    size_t common = 0; /* length of the shared leading folders, up to a '/' */
    for (size_t i = 0;; i++) {
        char a = from[i], b = target[i];
        if ((a == '\0' || a == '/') && b == '/')
            common = i;
        if (a == '\0' || a != b)
            break;
    }
    int ups = 0;
    if (!strcmp(from, "/"))
        common = 0;
    else
        for (const char *p = from + common; *p; p++)
            ups += *p == '/';
    const char *rest = target + common + 1;
    size_t n = 3 * (size_t)ups + strlen(rest) + 1;
    char *out = malloc(n);
    if (!out)
        return NULL;
    out[0] = '\0';
    for (int i = 0; i < ups; i++)
        strcat(out, "../");
    strcat(out, rest);
    return out;
}

static void write_mesh(writer *w, const lc_object *o)
{
    emitter *e = &w->e;
    const lc_scene_mesh *m = &o->mesh;
    key(e, "mesh");
    switch (m->source) {
    case LC_MESH_PRIMITIVE:
        begin(e, true, true);
        write_fields(w, lc_keys_primitive, 1u << m->primitive.type, &m->primitive, own_primitive);
        end(e);
        return;
    case LC_MESH_INLINE:
        /* Always inline: the loader reads it back exactly (a mesh file would pass through
         * assimp, which welds vertices). One vertex and one face per line. */
        begin(e, true, false);
        key(e, lc_inline_mesh_keys[0]);
        begin(e, false, false);
        for (uint32_t i = 0; i < m->vertex_count; i++)
            reals(w, &m->positions[3 * (size_t)i], 3);
        end(e);
        key(e, lc_inline_mesh_keys[1]);
        begin(e, false, false);
        for (uint32_t f = 0; f < m->face_count; f++) {
            begin(e, false, true);
            for (uint32_t k = m->face_starts[f]; k < m->face_starts[f + 1]; k++)
                integer(e, m->face_indices[k]);
            end(e);
        }
        end(e);
        end(e);
        return;
    case LC_MESH_FILE: {
        char *resolved = realpath(m->file, NULL);
        char *rel = resolved ? relative_path(w->mesh_folder, resolved) : NULL;
        if (!resolved)
            w->status = lc_image_io_error(w->diag, m->file, "resolve", "the mesh file", errno);
        else if (!rel)
            w->status = lc_diag_set(w->diag, LC_ERROR_NOMEM, w->scene->file, 0, 0, "", "out of memory");
        begin(e, true, true);
        key(e, lc_file_mesh_keys[0]);
        string(e, rel ? rel : m->file);
        end(e);
        free(rel);
        free(resolved);
        return;
    }
    }
}

static bool own_object(writer *w, const lc_scene_key *f, const void *base)
{
    const lc_object *o = base;
    emitter *e = &w->e;
    if (!strcmp(f->name, "name")) {
        key(e, f->name), string(e, o->name);
    } else if (!strcmp(f->name, "type")) {
        key(e, f->name), word(e, lc_object_type_names[o->type]);
    } else if (!strcmp(f->name, "rotation_euler")) {
        if (!o->has_look_at)
            key(e, f->name), reals(w, o->rotation_euler, 3);
    } else if (!strcmp(f->name, "look_at")) {
        if (o->has_look_at)
            key(e, f->name), reals(w, o->look_at, 3);
    } else if (!strcmp(f->name, "material")) {
        if (o->material >= 0)
            key(e, f->name), string(e, w->scene->material_names[o->material]);
    } else if (!strcmp(f->name, "mesh")) {
        write_mesh(w, o);
    } else if (!strcmp(f->name, "lamp")) {
        key(e, f->name);
        begin(e, true, false);
        write_fields(w, lc_keys_lamp, ~0u, &o->lamp, own_lamp);
        end(e);
    } else {
        return unknown_own(w, f);
    }
    return true;
}

/* For sections whose keys are all plain (render, world, material). */
static bool own_none(writer *w, const lc_scene_key *f, const void *base)
{
    (void)base;
    return unknown_own(w, f);
}

static void write_material(writer *w, int i)
{
    emitter *e = &w->e;
    begin(e, true, false);
    /* The table's first entry is the name, which lives outside lc_material. */
    const lc_scene_key *f = lc_keys_material;
    if (!f->name || strcmp(f->name, "name") != 0) {
        unknown_own(w, f);
        return;
    }
    key(e, "name");
    string(e, w->scene->material_names[i]);
    write_fields(w, f + 1, ~0u, &w->scene->materials[i], own_none);
    end(e);
}

static bool own_top(writer *w, const lc_scene_key *f, const void *base)
{
    const lc_scene *s = base;
    emitter *e = &w->e;
    if (!strcmp(f->name, "format")) {
        key(e, f->name), word(e, "lucerna/1");
    } else if (!strcmp(f->name, "compat")) {
        key(e, f->name), string(e, s->compat == LC_COMPAT_279 ? "2.79" : "2.49");
    } else if (!strcmp(f->name, "render")) {
        key(e, f->name), begin(e, true, false);
        write_fields(w, lc_keys_render, ~0u, &s->render, own_none);
        end(e);
    } else if (!strcmp(f->name, "world")) {
        key(e, f->name), begin(e, true, false);
        write_fields(w, lc_keys_world, ~0u, &s->world, own_none);
        end(e);
    } else if (!strcmp(f->name, "camera")) {
        key(e, f->name), begin(e, true, false);
        write_fields(w, lc_keys_camera, ~0u, &s->camera, own_camera);
        end(e);
    } else if (!strcmp(f->name, "materials")) {
        key(e, f->name), begin(e, false, false);
        for (int i = 0; i < s->material_count; i++)
            write_material(w, i);
        end(e);
    } else if (!strcmp(f->name, "objects")) {
        key(e, f->name), begin(e, false, false);
        for (int i = 0; i < s->object_count; i++) {
            begin(e, true, false);
            write_fields(w, lc_keys_object, 1u << s->objects[i].type, &s->objects[i], own_object);
            end(e);
        }
        end(e);
    } else {
        return unknown_own(w, f);
    }
    return true;
}

/* ---- the API ---- */

void lc_scene_write_options_init(lc_scene_write_options *options)
{
    memset(options, 0, sizeof *options);
}

static bool ends_with_json(const char *path)
{
    size_t n = strlen(path);
    return n >= 5 && !strcasecmp(path + n - 5, ".json");
}

static lc_status write_text(const lc_scene *scene, const lc_scene_write_options *options,
                            bool json, const char *mesh_folder, char **out, size_t *size,
                            lc_diag *diag)
{
    char *folder = realpath(mesh_folder && mesh_folder[0] ? mesh_folder : ".", NULL);
    if (!folder)
        return lc_image_io_error(diag, mesh_folder && mesh_folder[0] ? mesh_folder : ".",
                                 "resolve", "the output folder", errno);
    writer w = {.scene = scene, .mesh_folder = folder, .diag = diag, .status = LC_OK};
    w.e.json = json;
    if (!json && options && options->comment) {
        /* Each line of the comment as a YAML comment. */
        const char *p = options->comment;
        while (*p) {
            size_t n = strcspn(p, "\n");
            puts_(&w.e, "# ");
            put(&w.e, p, n);
            puts_(&w.e, "\n");
            p += n + (p[n] == '\n');
        }
    }
    begin(&w.e, true, false);
    if (!json)
        w.e.level[0].dash = true; /* the first key needs no new line */
    write_fields(&w, lc_keys_top, ~0u, scene, own_top);
    end(&w.e);
    puts_(&w.e, "\n");
    free(folder);
    if (w.status == LC_OK && w.e.nomem)
        w.status = lc_diag_set(diag, LC_ERROR_NOMEM, scene->file, 0, 0, "", "out of memory");
    if (w.status != LC_OK) {
        free(w.e.text);
        return w.status;
    }
    *out = w.e.text;
    *size = w.e.size;
    return LC_OK;
}

lc_status lc_scene_write_memory(const lc_scene *scene, const lc_scene_write_options *options,
                                char **out, size_t *size, lc_diag *diag)
{
    *out = NULL;
    *size = 0;
    bool json = options && options->syntax == LC_SCENE_SYNTAX_JSON;
    return write_text(scene, options, json, options ? options->mesh_folder : NULL, out, size,
                      diag);
}

lc_status lc_scene_write(const lc_scene *scene, const char *path,
                         const lc_scene_write_options *options, lc_diag *diag)
{
    lc_scene_syntax syntax = options ? options->syntax : LC_SCENE_SYNTAX_AUTO;
    bool json = syntax == LC_SCENE_SYNTAX_JSON ||
                (syntax == LC_SCENE_SYNTAX_AUTO && ends_with_json(path));
    const char *slash = strrchr(path, '/');
    char folder[4096];
    if (!slash)
        snprintf(folder, sizeof folder, ".");
    else if ((size_t)(slash - path) >= sizeof folder)
        return lc_image_io_error(diag, path, "write", NULL, ENAMETOOLONG);
    else
        snprintf(folder, sizeof folder, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    lc_image_tmpfile tmp;
    lc_status st = lc_image_tmp_open(&tmp, path, diag);
    if (st != LC_OK)
        return st;
    char *text = NULL;
    size_t size = 0;
    st = write_text(scene, options, json, folder, &text, &size, diag);
    if (st == LC_OK)
        st = lc_image_tmp_stream(&tmp, diag); /* on failure tmp is finished */
    else
        lc_image_tmp_abort(&tmp);
    if (st == LC_OK) {
        if (fwrite(text, 1, size, tmp.fp) != size) {
            int err = errno ? errno : EIO;
            lc_image_tmp_abort(&tmp);
            st = lc_image_io_error(diag, path, "write", NULL, err);
        } else {
            st = lc_image_tmp_commit(&tmp, diag);
        }
    }
    free(text);
    return st;
}
