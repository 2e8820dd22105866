/* SPDX-License-Identifier: MIT */
/* The mapping from a parsed .blend (file.c) to a Lucerna scene document: the scene, its
 * render settings, world, camera, materials, meshes and lamps, with Blender's versioning
 * rules applied where a field is missing or changed meaning (docs/blend.md has the table
 * "Blender field → Lucerna key" and every rule with its Blender version). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blend/blend.h"
#include "blend/file.h"
#include "core/diag.h"

enum {
    OB_EMPTY = 0, OB_MESH = 1, OB_CURVE = 2, OB_SURF = 3, OB_FONT = 4, OB_MBALL = 5,
    OB_LAMP = 10, OB_CAMERA = 11, OB_SPEAKER = 12, OB_LATTICE = 22, OB_ARMATURE = 25,
    OB_RESTRICT_RENDER = 4,
    LA_SHAD_BUF = 1, LA_HALO = 2, LA_LAYER = 4, LA_QUAD = 8, LA_NEG = 16, LA_ONLYSHADOW = 32,
    LA_SPHERE = 64, LA_SQUARE = 128, LA_NO_DIFF = 2048, LA_NO_SPEC = 4096, LA_SHAD_RAY = 8192,
    LA_LAYER_SHADOW = 32768,
    R_OSA = 1, R_SHADOW = 2, R_RAYTRACE = 0x10000,
    MA_TRACEBLE = 1, MA_SHADOW = 2, MA_SHLESS = 4, MA_HALO_249 = 32, MA_ZTRANSP = 64,
    MA_TRANSP = 0x10000, MA_RAYTRANSP = 0x20000, MA_RAYMIRROR = 0x40000, MA_RAYBIAS = 0x400000,
    MA_FULL_OSA = 0x800000,
    CD_MVERT = 0, CD_MFACE = 4, CD_PROP_INT32 = 11, CD_MPOLY = 25, CD_MLOOP = 26,
    CD_PROP_FLOAT3 = 48, CD_PROP_BOOL = 50,
    ME_SMOOTH = 1,
    MAX_FACE_CORNERS = 1 << 20
};

typedef struct ctx {
    lc_blend_file *bf;
    lc_blend_doc *doc;
    const char *file;
    const char *label;   /* current node label */
    bool nomem;
    int compat;          /* 249 or 279 */
    uint8_t *visited;    /* block bitmap for list walks */
    int sMaterial;
    char **used_materials; /* names emitted */
    const lc_blend_block **material_blocks;
    int material_count, material_capacity;
    lc_yaml_node *materials;
} ctx;

/* Version test as Blender's MAIN_VERSION_ATLEAST(main, v, s). */
static bool at_least(const lc_blend_file *bf, int v, int s)
{
    return bf->version > v || (bf->version == v && bf->subversion >= s);
}

/* Document building -------------------------------------------------------------------- */

static const char *label(ctx *c, const lc_blend_block *b, const char *what, const char *name)
{
    char buf[512];
    if (b)
        snprintf(buf, sizeof buf, "%s: %s block #%zu at file offset %zu (%s \"%s\")", c->file,
                 b->code, lc_blend_block_index(c->bf, b), b->offset, what, name);
    else
        snprintf(buf, sizeof buf, "%s", c->file);
    lc_blend_doc *d = c->doc;
    if (d->label_count == d->label_capacity) {
        size_t n = d->label_capacity ? d->label_capacity * 2 : 64;
        char **l = realloc(d->labels, n * sizeof *l);
        if (!l) {
            c->nomem = true;
            return c->file;
        }
        d->labels = l;
        d->label_capacity = n;
    }
    char *s = strdup(buf);
    if (!s) {
        c->nomem = true;
        return c->file;
    }
    d->labels[d->label_count++] = s;
    return s;
}

static void warn(ctx *c, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    lc_blend_doc *d = c->doc;
    for (int i = 0; i < d->warning_count; i++)
        if (!strcmp(d->warnings[i], buf))
            return;
    if (d->warning_count == d->warning_capacity) {
        int n = d->warning_capacity ? d->warning_capacity * 2 : 16;
        char **w = realloc(d->warnings, (size_t)n * sizeof *w);
        if (!w) {
            c->nomem = true;
            return;
        }
        d->warnings = w;
        d->warning_capacity = n;
    }
    char *s = strdup(buf);
    if (!s) {
        c->nomem = true;
        return;
    }
    d->warnings[d->warning_count++] = s;
}

static lc_yaml_node *node(ctx *c, lc_yaml_kind kind)
{
    lc_yaml_node *n = lc_yaml_new(kind, c->label, 0, 0);
    if (!n)
        c->nomem = true;
    return n;
}

static lc_yaml_node *scalar(ctx *c, const char *text, bool plain)
{
    lc_yaml_node *n = lc_yaml_new_scalar(text, c->label, 0, 0);
    if (!n) {
        c->nomem = true;
        return NULL;
    }
    n->plain = plain;
    return n;
}

static void put(ctx *c, lc_yaml_node *map, const char *key, lc_yaml_node *value)
{
    lc_yaml_node *k = scalar(c, key, true);
    if (!map || !k || !value || !lc_yaml_map_append(map, k, value)) {
        lc_yaml_free(k);
        lc_yaml_free(value);
        c->nomem = true;
    }
}

static void add(ctx *c, lc_yaml_node *seq, lc_yaml_node *item)
{
    if (!seq || !item || !lc_yaml_append(seq, item)) {
        lc_yaml_free(item);
        c->nomem = true;
    }
}

/* A float as the shortest text that reads back as the same single-precision value. */
static void float_text(float v, char *buf, size_t size)
{
    if (!isfinite(v)) {
        snprintf(buf, size, isnan(v) ? ".nan" : v > 0 ? ".inf" : "-.inf");
        return;
    }
    for (int p = 6; p <= 9; p++) {
        snprintf(buf, size, "%.*g", p, (double)v);
        if (strtof(buf, NULL) == v)
            return;
    }
}

static lc_yaml_node *num(ctx *c, double v)
{
    char buf[64];
    float_text((float)v, buf, sizeof buf);
    return scalar(c, buf, true);
}

static lc_yaml_node *integer(ctx *c, long long v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%lld", v);
    return scalar(c, buf, true);
}

static void put_num(ctx *c, lc_yaml_node *m, const char *k, double v) { put(c, m, k, num(c, v)); }
static void put_int(ctx *c, lc_yaml_node *m, const char *k, long long v) { put(c, m, k, integer(c, v)); }
static void put_bool(ctx *c, lc_yaml_node *m, const char *k, bool v) { put(c, m, k, scalar(c, v ? "true" : "false", true)); }
static void put_enum(ctx *c, lc_yaml_node *m, const char *k, const char *v) { put(c, m, k, scalar(c, v, true)); }
static void put_name(ctx *c, lc_yaml_node *m, const char *k, const char *v) { put(c, m, k, scalar(c, v, false)); }

static lc_yaml_node *vec(ctx *c, const float *v, int n)
{
    lc_yaml_node *s = node(c, LC_YAML_SEQUENCE);
    for (int i = 0; i < n; i++)
        add(c, s, num(c, v[i]));
    return s;
}

static void put_vec(ctx *c, lc_yaml_node *m, const char *k, const float *v, int n)
{
    put(c, m, k, vec(c, v, n));
}

/* Struct access ------------------------------------------------------------------------- */

/* A struct instance: its block and offset. */
typedef struct ref {
    const lc_blend_block *b;
    uint64_t at;
    int s;
} ref;

static lc_blend_field F(ctx *c, int s, const char *path) { return lc_blend_find(c->bf, s, path); }
static double getd(ctx *c, ref r, const char *path, double fallback)
{
    return lc_blend_num(c->bf, r.b, r.at, F(c, r.s, path), 0, fallback);
}
static double geti(ctx *c, ref r, const char *path, uint32_t i, double fallback)
{
    return lc_blend_num(c->bf, r.b, r.at, F(c, r.s, path), i, fallback);
}
static uint64_t getp(ctx *c, ref r, const char *path)
{
    return lc_blend_ptr(c->bf, r.b, r.at, F(c, r.s, path), 0);
}
static bool has(ctx *c, ref r, const char *path) { return F(c, r.s, path).found; }

/* The struct a pointer designates, checked: the block must hold a whole `type`. */
static ref deref(ctx *c, uint64_t ptr, const char *type)
{
    ref r = {NULL, 0, -1};
    const lc_blend_block *b = lc_blend_deref(c->bf, ptr);
    int s = lc_blend_struct_index(c->bf, type);
    if (!b || s < 0 || !c->bf->structs[s].valid || b->len < c->bf->structs[s].size)
        return r;
    r.b = b;
    r.at = b->data;
    r.s = s;
    return r;
}

/* ID name without its two code letters. */
static void id_name(ctx *c, ref r, char *out, size_t size)
{
    char buf[300];
    lc_blend_str(c->bf, r.b, r.at, F(c, r.s, "id.name"), buf, sizeof buf);
    snprintf(out, size, "%s", strlen(buf) > 2 ? buf + 2 : "");
    for (char *p = out; *p; p++)
        if ((unsigned char)*p < 32)
            *p = '?';
}

/* Walks a ListBase; `each` returns false to stop with an error. A cycle is an error. */
static bool walk_list(ctx *c, ref owner, const char *field, const char *elem_type,
                      bool (*each)(ctx *, ref, void *), void *arg)
{
    uint64_t p = getp(c, owner, field);
    memset(c->visited, 0, (c->bf->block_count + 7) / 8);
    while (p) {
        const lc_blend_block *b = lc_blend_deref(c->bf, p);
        if (!b)
            return true; /* a dangling next ends the list, as in Blender */
        size_t i = lc_blend_block_index(c->bf, b);
        if (c->visited[i / 8] & (1u << (i % 8))) {
            lc_blend_fail(c->bf, b, "the list %s.%s loops back to this block (a cycle)",
                          c->bf->structs[owner.s].name, field);
            return false;
        }
        c->visited[i / 8] |= (uint8_t)(1u << (i % 8));
        ref e = deref(c, p, elem_type);
        if (!e.b) {
            lc_blend_fail(c->bf, b, "an element of %s.%s is too short for a %s (%zu bytes)",
                          c->bf->structs[owner.s].name, field, elem_type, b->len);
            return false;
        }
        if (!each(c, e, arg))
            return false;
        p = lc_blend_raw_ptr(c->bf, e.at);
    }
    return true;
}

/* Materials ----------------------------------------------------------------------------- */

static const char *const diffuse_names[] = {"LAMBERT", "OREN_NAYAR", "TOON", "MINNAERT", "FRESNEL"};
static const char *const specular_names[] = {"COOKTORR", "PHONG", "BLINN", "TOON", "WARDISO"};

static void material_warnings(ctx *c, ref m, const char *name)
{
    int mode = lc_blend_to_int(getd(c, m, "mode", 0));
    lc_blend_field mt = F(c, m.s, "mtex");
    for (uint32_t i = 0; mt.found && mt.pointer && i < mt.count; i++) {
        ref x = deref(c, lc_blend_ptr(c->bf, m.b, m.at, mt, i), "MTex");
        if (x.b && getp(c, x, "tex") && (!has(c, m, "septex") || !(lc_blend_to_int(getd(c, m, "septex", 0)) >> i & 1))) {
            warn(c, "material \"%s\": textures are not supported (ignored)", name);
            break;
        }
    }
    if ((mode & MA_RAYMIRROR) && getd(c, m, "ray_mirror", 0) > 0)
        warn(c, "material \"%s\": ray mirror is not supported (ignored)", name);
    if ((mode & (MA_ZTRANSP | MA_RAYTRANSP | (c->compat == 279 ? MA_TRANSP : 0))) &&
        getd(c, m, "alpha", 1) < 1)
        warn(c, "material \"%s\": transparency is not supported (rendered opaque)", name);
    if (lc_blend_to_int(getd(c, m, "sss_flag", 0)) & 1)
        warn(c, "material \"%s\": subsurface scattering is not supported (ignored)", name);
    bool halo = has(c, m, "material_type") ? lc_blend_to_int(getd(c, m, "material_type", 0)) == 2
                                           : (mode & MA_HALO_249) != 0;
    if (halo)
        warn(c, "material \"%s\": halo materials are not supported (shaded as a surface)", name);
    if (lc_blend_to_int(getd(c, m, "use_nodes", 0)) && getp(c, m, "nodetree"))
        warn(c, "material \"%s\": node materials are not supported (its base settings are used)",
             name);
}

/* Emits the material (once) and returns its name, or NULL for the default material. */
static const char *material(ctx *c, uint64_t ptr)
{
    ref m = deref(c, ptr, "Material");
    if (!m.b)
        return NULL;
    for (int i = 0; i < c->material_count; i++)
        if (c->material_blocks[i] == m.b)
            return c->used_materials[i];
    char name[300];
    id_name(c, m, name, sizeof name);
    if (c->material_count == c->material_capacity) {
        int n = c->material_capacity ? c->material_capacity * 2 : 16;
        char **u = realloc(c->used_materials, (size_t)n * sizeof *u);
        if (u)
            c->used_materials = u;
        const lc_blend_block **b = realloc(c->material_blocks, (size_t)n * sizeof *b);
        if (b)
            c->material_blocks = b;
        if (!u || !b) {
            c->nomem = true;
            return NULL;
        }
        c->material_capacity = n;
    }
    char *dup = strdup(name);
    if (!dup) {
        c->nomem = true;
        return NULL;
    }
    c->used_materials[c->material_count] = dup;
    c->material_blocks[c->material_count++] = m.b;
    const char *saved = c->label;
    c->label = label(c, m.b, "material", name);
    lc_yaml_node *map = node(c, LC_YAML_MAPPING);
    put_name(c, map, "name", name);
    float col[3] = {(float)getd(c, m, "r", 0.8), (float)getd(c, m, "g", 0.8), (float)getd(c, m, "b", 0.8)};
    put_vec(c, map, "diffuse_color", col, 3);
    put_num(c, map, "diffuse_intensity", getd(c, m, "ref", 0.8));
    int ds = lc_blend_to_int(getd(c, m, "diff_shader", 0)), ss = lc_blend_to_int(getd(c, m, "spec_shader", 0));
    if (ds < 0 || ds > 4) {
        warn(c, "material \"%s\": unknown diffuse shader %d (Lambert used)", name, ds);
        ds = 0;
    }
    if (ss < 0 || ss > 4) {
        warn(c, "material \"%s\": unknown specular shader %d (CookTorr used)", name, ss);
        ss = 0;
    }
    put_enum(c, map, "diffuse_shader", diffuse_names[ds]);
    float spec[3] = {(float)getd(c, m, "specr", 1), (float)getd(c, m, "specg", 1), (float)getd(c, m, "specb", 1)};
    put_vec(c, map, "specular_color", spec, 3);
    put_num(c, map, "specular_intensity", getd(c, m, "spec", 0.5));
    put_int(c, map, "specular_hardness", lc_blend_to_ll(getd(c, m, "har", 50)));
    put_enum(c, map, "specular_shader", specular_names[ss]);
    /* The keys of the shaders in use only (param[] means something else for each). */
    static const struct {
        bool specular;
        int shader;
        const char *key, *field;
        uint32_t index;
        double fallback;
    } shader_keys[] = {
        {false, 1, "roughness", "roughness", 0, 0.5},
        {false, 2, "diffuse_toon_size", "param", 0, 0.5},
        {false, 2, "diffuse_toon_smooth", "param", 1, 0.1},
        {false, 3, "darkness", "darkness", 0, 1},
        {false, 4, "diffuse_fresnel", "param", 1, 0.1},
        {false, 4, "diffuse_fresnel_factor", "param", 0, 0.5},
        {true, 2, "specular_ior", "refrac", 0, 4},
        {true, 3, "specular_toon_size", "param", 2, 0.5},
        {true, 3, "specular_toon_smooth", "param", 3, 0.1},
        {true, 4, "specular_slope", "rms", 0, 0.1},
    };
    for (size_t i = 0; i < sizeof shader_keys / sizeof *shader_keys; i++)
        if ((shader_keys[i].specular ? ss : ds) == shader_keys[i].shader)
            put_num(c, map, shader_keys[i].key,
                    geti(c, m, shader_keys[i].field, shader_keys[i].index, shader_keys[i].fallback));
    put_num(c, map, "ambient", getd(c, m, "amb", c->compat == 249 ? 0.5 : 1));
    put_num(c, map, "emit", getd(c, m, "emit", 0));
    int mode = lc_blend_to_int(getd(c, m, "mode", 0));
    put_bool(c, map, "use_shadeless", mode & MA_SHLESS);
    put_bool(c, map, "use_shadows", mode & MA_SHADOW);
    /* 2.7x: "Cast" (mode2 MA_CASTSHADOW) and "Traceable" (mode MA_TRACEBLE) both gate ray
     * shadows; 2.4x has Traceable only. */
    bool cast = (mode & MA_TRACEBLE) && (!has(c, m, "mode2") || (lc_blend_to_int(getd(c, m, "mode2", 1)) & 1));
    put_bool(c, map, "use_cast_shadows", cast);
    put_bool(c, map, "use_ray_shadow_bias", mode & MA_RAYBIAS);
    put_bool(c, map, "use_full_oversampling", mode & MA_FULL_OSA);
    material_warnings(c, m, name);
    add(c, c->materials, map);
    c->label = saved;
    return dup;
}

/* Object transforms --------------------------------------------------------------------- */

/* obmat as m[col][row] (Blender's layout); false if the object has none. */
static bool obmat(ctx *c, ref ob, float m[4][4])
{
    lc_blend_field f = F(c, ob.s, "obmat");
    if (!f.found || f.count != 16)
        return false;
    for (int i = 0; i < 16; i++)
        m[i / 4][i % 4] = (float)lc_blend_num(c->bf, ob.b, ob.at, f, (uint32_t)i, i % 5 == 0);
    return true;
}

/* Location and XYZ Euler of the normalised rotation part (scale and shear dropped). */
static void loc_rot(const float m[4][4], float loc[3], float rot[3])
{
    double r[3][3];
    for (int i = 0; i < 3; i++) {
        loc[i] = m[3][i];
        double len = sqrt((double)m[i][0] * m[i][0] + (double)m[i][1] * m[i][1] + (double)m[i][2] * m[i][2]);
        for (int j = 0; j < 3; j++)
            r[i][j] = len > 0 ? m[i][j] / len : (i == j);
    }
    /* world_from_local = Rz(c)·Ry(b)·Rx(a); column i is local axis i: R[row][col] = r[col][row]. */
    double cy = hypot(r[0][0], r[0][1]);
    if (cy > 1e-12) {
        rot[0] = (float)atan2(r[1][2], r[2][2]);
        rot[1] = (float)atan2(-r[0][2], cy);
        rot[2] = (float)atan2(r[0][1], r[0][0]);
    } else {
        rot[0] = (float)atan2(-r[2][1], r[1][1]);
        rot[1] = (float)atan2(-r[0][2], cy);
        rot[2] = 0;
    }
}

static void put_transform(ctx *c, lc_yaml_node *map, const float m[4][4])
{
    float loc[3], rot[3];
    loc_rot(m, loc, rot);
    put_vec(c, map, "location", loc, 3);
    put_vec(c, map, "rotation_euler", rot, 3);
}

static lc_yaml_node *layers(ctx *c, uint32_t lay)
{
    lc_yaml_node *s = node(c, LC_YAML_SEQUENCE);
    for (int i = 0; i < 20; i++)
        if (lay >> i & 1)
            add(c, s, integer(c, i));
    return s;
}

/* Meshes -------------------------------------------------------------------------------- */

typedef struct face_set {
    uint32_t count;       /* faces */
    uint32_t *start;      /* count + 1 corner offsets */
    uint32_t *corner;     /* vertex indices */
    int32_t *mat;         /* per face */
    uint8_t *smooth;      /* per face */
} face_set;

static void face_set_free(face_set *f)
{
    free(f->start);
    free(f->corner);
    free(f->mat);
    free(f->smooth);
}

/* The CustomData layer of `type` (or named `name` when name != NULL) in me.<cd>: data block. */
static const lc_blend_block *cd_layer(ctx *c, ref me, const char *cd, int type, const char *name)
{
    char path[64];
    snprintf(path, sizeof path, "%s.layers", cd);
    lc_blend_field lf = F(c, me.s, path);
    snprintf(path, sizeof path, "%s.totlayer", cd);
    int tot = lc_blend_to_int(getd(c, me, path, 0));
    if (!lf.found || tot <= 0)
        return NULL;
    const lc_blend_block *lb = lc_blend_deref(c->bf, lc_blend_ptr(c->bf, me.b, me.at, lf, 0));
    int s = lc_blend_struct_index(c->bf, "CustomDataLayer");
    uint64_t n = lc_blend_elements(c->bf, lb, s);
    if (n > (uint64_t)tot)
        n = (uint64_t)tot;
    for (uint64_t i = 0; i < n; i++) {
        ref l = {lb, lb->data + i * c->bf->structs[s].size, s};
        if (lc_blend_to_int(getd(c, l, "type", -1)) != type)
            continue;
        if (name) {
            char nm[80];
            lc_blend_str(c->bf, l.b, l.at, F(c, s, "name"), nm, sizeof nm);
            if (strcmp(nm, name))
                continue;
        }
        return lc_blend_deref(c->bf, getp(c, l, "data"));
    }
    return NULL;
}

static bool mesh_fail(ctx *c, const lc_blend_block *b, const char *mesh, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    lc_blend_fail(c->bf, b, "mesh \"%s\": %s", mesh, msg);
    return false;
}

static bool alloc_faces(ctx *c, face_set *fs, uint64_t faces, uint64_t corners)
{
    fs->count = (uint32_t)faces;
    fs->start = malloc((faces + 1) * sizeof *fs->start);
    fs->corner = malloc((corners ? corners : 1) * sizeof *fs->corner);
    fs->mat = calloc(faces ? faces : 1, sizeof *fs->mat);
    fs->smooth = calloc(faces ? faces : 1, 1);
    if (!fs->start || !fs->corner || !fs->mat || !fs->smooth) {
        c->nomem = true;
        lc_diag_set(c->bf->diag, LC_ERROR_NOMEM, c->file, 0, 0, "", "out of memory");
        return false;
    }
    fs->start[0] = 0;
    return true;
}

/* Reads the faces of a mesh (MFace ≤ 2.62, MPoly/MLoop 2.63–3.x, 4.x attributes). */
static bool read_faces(ctx *c, ref me, const char *name, uint32_t totvert, face_set *fs)
{
    lc_blend_file *bf = c->bf;
    long long totpoly = lc_blend_to_ll(getd(c, me, "totpoly", 0));
    long long totloop = lc_blend_to_ll(getd(c, me, "totloop", 0));
    long long totface = lc_blend_to_ll(getd(c, me, "totface", 0));
    if (totpoly < 0 || totloop < 0 || totface < 0)
        return mesh_fail(c, me.b, name, "negative face or corner count");
    if (totpoly > 0) {
        const lc_blend_block *pb = lc_blend_deref(bf, getp(c, me, "mpoly"));
        if (!pb)
            pb = cd_layer(c, me, "pdata", CD_MPOLY, NULL);
        const lc_blend_block *lb = lc_blend_deref(bf, getp(c, me, "mloop"));
        if (!lb)
            lb = cd_layer(c, me, "ldata", CD_MLOOP, NULL);
        int sp = lc_blend_struct_index(bf, "MPoly"), sl = lc_blend_struct_index(bf, "MLoop");
        const lc_blend_block *offs = NULL, *cv = NULL, *mi = NULL, *sharp = NULL;
        bool legacy = pb && lb && sp >= 0 && sl >= 0;
        if (!legacy) { /* 4.x struct-of-arrays */
            offs = lc_blend_deref(bf, getp(c, me, "poly_offset_indices"));
            cv = cd_layer(c, me, "ldata", CD_PROP_INT32, ".corner_vert");
            mi = cd_layer(c, me, "pdata", CD_PROP_INT32, "material_index");
            sharp = cd_layer(c, me, "pdata", CD_PROP_BOOL, "sharp_face");
            if (!offs || !cv)
                return mesh_fail(c, me.b, name, "%lld faces but no face data (MPoly/MLoop or "
                                 "poly_offset_indices/.corner_vert)", totpoly);
        }
        uint64_t npoly = legacy ? lc_blend_elements(bf, pb, sp) : offs->len / 4;
        uint64_t nloop = legacy ? lc_blend_elements(bf, lb, sl) : cv->len / 4;
        if ((uint64_t)totpoly + (legacy ? 0 : 1) > npoly)
            return mesh_fail(c, legacy ? pb : offs, name, "totpoly %lld but the face block holds %llu",
                             totpoly, (unsigned long long)npoly);
        if ((uint64_t)totloop > nloop)
            return mesh_fail(c, legacy ? lb : cv, name, "totloop %lld but the corner block holds %llu",
                             totloop, (unsigned long long)nloop);
        if (totpoly > (1 << 26) || totloop > (1 << 28))
            return mesh_fail(c, me.b, name, "more than 2^26 faces or 2^28 corners");
        if (!alloc_faces(c, fs, (uint64_t)totpoly, (uint64_t)totloop))
            return false;
        lc_blend_field fls = F(c, sp, "loopstart"), ftl = F(c, sp, "totloop"),
                       fmat = F(c, sp, "mat_nr"), ffl = F(c, sp, "flag"), fv = F(c, sl, "v");
        uint32_t psz = legacy ? bf->structs[sp].size : 0, lsz = legacy ? bf->structs[sl].size : 0;
        uint64_t used = 0;
        for (long long p = 0; p < totpoly; p++) {
            long long ls, tl;
            if (legacy) {
                uint64_t at = pb->data + (uint64_t)p * psz;
                ls = lc_blend_to_ll(lc_blend_num(bf, pb, at, fls, 0, -1));
                tl = lc_blend_to_ll(lc_blend_num(bf, pb, at, ftl, 0, -1));
                fs->mat[p] = lc_blend_to_int(lc_blend_num(bf, pb, at, fmat, 0, 0));
                fs->smooth[p] = (lc_blend_to_int(lc_blend_num(bf, pb, at, ffl, 0, 0)) & ME_SMOOTH) != 0;
            } else {
                ls = (int32_t)lc_blend_u32(bf, offs->data + 4 * (uint64_t)p);
                tl = (int32_t)lc_blend_u32(bf, offs->data + 4 * (uint64_t)p + 4) - ls;
                fs->mat[p] = mi && (uint64_t)p < mi->len / 4 ? (int32_t)lc_blend_u32(bf, mi->data + 4 * (uint64_t)p) : 0;
                fs->smooth[p] = !(sharp && (uint64_t)p < sharp->len && bf->buf[sharp->data + (uint64_t)p]);
            }
            if (ls < 0 || tl < 3 || tl > MAX_FACE_CORNERS || ls + tl > totloop)
                return mesh_fail(c, legacy ? pb : offs, name, "face %lld has corners %lld…%lld, "
                                 "outside the mesh's %lld corners (or fewer than 3)", p, ls,
                                 ls + tl - 1, totloop);
            for (long long k = 0; k < tl; k++) {
                uint32_t v = legacy ? lc_blend_to_u32(lc_blend_num(bf, lb, lb->data + (uint64_t)(ls + k) * lsz, fv, 0, 0))
                                    : lc_blend_u32(bf, cv->data + 4 * (uint64_t)(ls + k));
                if (v >= totvert)
                    return mesh_fail(c, legacy ? lb : cv, name, "face %lld uses vertex %u of %u",
                                     p, v, totvert);
                if (used >= (uint64_t)totloop)
                    return mesh_fail(c, me.b, name, "faces share corners beyond totloop");
                fs->corner[used++] = v;
            }
            fs->start[p + 1] = (uint32_t)used;
        }
        return true;
    }
    if (totface > 0) {
        const lc_blend_block *fb = lc_blend_deref(bf, getp(c, me, "mface"));
        if (!fb)
            fb = cd_layer(c, me, "fdata", CD_MFACE, NULL);
        int sf = lc_blend_struct_index(bf, "MFace");
        uint64_t n = lc_blend_elements(bf, fb, sf);
        if (!fb || sf < 0)
            return mesh_fail(c, me.b, name, "%lld faces but no MFace block", totface);
        if ((uint64_t)totface > n)
            return mesh_fail(c, fb, name, "totface %lld but the MFace block holds %llu", totface,
                             (unsigned long long)n);
        if (totface > (1 << 26))
            return mesh_fail(c, me.b, name, "more than 2^26 faces");
        if (!alloc_faces(c, fs, (uint64_t)totface, 4 * (uint64_t)totface))
            return false;
        lc_blend_field fv[4] = {F(c, sf, "v1"), F(c, sf, "v2"), F(c, sf, "v3"), F(c, sf, "v4")};
        lc_blend_field fmat = F(c, sf, "mat_nr"), ffl = F(c, sf, "flag");
        uint32_t sz = bf->structs[sf].size, used = 0;
        for (long long f = 0; f < totface; f++) {
            uint64_t at = fb->data + (uint64_t)f * sz;
            uint32_t v[4];
            for (int k = 0; k < 4; k++)
                v[k] = lc_blend_to_u32(lc_blend_num(bf, fb, at, fv[k], 0, 0));
            int nv = v[3] == 0 ? 3 : 4; /* test_index_face keeps 0 out of v4 of a quad */
            for (int k = 0; k < nv; k++) {
                if (v[k] >= totvert)
                    return mesh_fail(c, fb, name, "face %lld uses vertex %u of %u", f, v[k], totvert);
                fs->corner[used++] = v[k];
            }
            fs->mat[f] = lc_blend_to_int(lc_blend_num(bf, fb, at, fmat, 0, 0));
            fs->smooth[f] = (lc_blend_to_int(lc_blend_num(bf, fb, at, ffl, 0, 0)) & ME_SMOOTH) != 0;
            fs->start[f + 1] = used;
        }
        return true;
    }
    fs->count = 0;
    return true;
}

/* World-space positions (obmat · co, in float as BI did) into *out (3 per vertex). */
static bool read_positions(ctx *c, ref me, const char *name, const float m[4][4], uint32_t *count,
                           float **out)
{
    lc_blend_file *bf = c->bf;
    long long totvert = lc_blend_to_ll(getd(c, me, "totvert", 0));
    if (totvert < 0 || totvert > (1 << 26))
        return mesh_fail(c, me.b, name, "vertex count %lld out of range (0…2^26)", totvert);
    *count = (uint32_t)totvert;
    *out = NULL;
    if (totvert == 0)
        return true;
    const lc_blend_block *vb = lc_blend_deref(bf, getp(c, me, "mvert"));
    if (!vb)
        vb = cd_layer(c, me, "vdata", CD_MVERT, NULL);
    int sv = lc_blend_struct_index(bf, "MVert");
    const lc_blend_block *pos = NULL;
    if (!vb || sv < 0) {
        pos = cd_layer(c, me, "vdata", CD_PROP_FLOAT3, "position");
        if (!pos)
            return mesh_fail(c, me.b, name, "%lld vertices but no vertex block", totvert);
        if (pos->len / 12 < (uint64_t)totvert)
            return mesh_fail(c, pos, name, "totvert %lld but the position block holds %zu",
                             totvert, pos->len / 12);
    } else if (lc_blend_elements(bf, vb, sv) < (uint64_t)totvert) {
        return mesh_fail(c, vb, name, "totvert %lld but the MVert block holds %llu", totvert,
                         (unsigned long long)lc_blend_elements(bf, vb, sv));
    }
    float *p = malloc((size_t)totvert * 3 * sizeof *p);
    if (!p) {
        c->nomem = true;
        lc_diag_set(bf->diag, LC_ERROR_NOMEM, c->file, 0, 0, "", "out of memory");
        return false;
    }
    lc_blend_field fco = pos ? (lc_blend_field){0} : F(c, sv, "co");
    uint32_t sz = pos ? 12 : bf->structs[sv].size;
    for (long long i = 0; i < totvert; i++) {
        float co[3];
        for (int k = 0; k < 3; k++)
            co[k] = pos ? lc_blend_f32(bf, pos->data + 12 * (uint64_t)i + 4 * (uint64_t)k)
                        : (float)lc_blend_num(bf, vb, vb->data + (uint64_t)i * sz, fco, (uint32_t)k, 0);
        for (int r = 0; r < 3; r++)
            p[3 * i + r] = m[0][r] * co[0] + m[1][r] * co[1] + m[2][r] * co[2] + m[3][r];
    }
    *out = p;
    return true;
}

/* The material of slot `k` (0-based) of an object: object or data slot per matbits/colbits. */
static uint64_t slot_material(ctx *c, ref ob, ref me, int k)
{
    int ob_tot = lc_blend_to_int(getd(c, ob, "totcol", 0)), me_tot = lc_blend_to_int(getd(c, me, "totcol", 0));
    bool from_ob = false;
    if (has(c, ob, "matbits")) {
        const lc_blend_block *mb = lc_blend_deref(c->bf, getp(c, ob, "matbits"));
        from_ob = mb && (uint64_t)k < mb->len && c->bf->buf[mb->data + (uint64_t)k];
    } else {
        from_ob = (lc_blend_to_int(getd(c, ob, "colbits", 0)) >> k & 1) != 0;
    }
    const lc_blend_block *arr;
    if (from_ob && k < ob_tot)
        arr = lc_blend_deref(c->bf, getp(c, ob, "mat"));
    else if (k < me_tot)
        arr = lc_blend_deref(c->bf, getp(c, me, "mat"));
    else
        return 0;
    uint64_t at = arr ? arr->data + (uint64_t)k * (uint64_t)c->bf->ptr_size : 0;
    return arr && lc_blend_in(arr, at, (uint64_t)c->bf->ptr_size) ? lc_blend_raw_ptr(c->bf, (size_t)at) : 0;
}

static bool mesh_object(ctx *c, ref ob, const char *name, uint32_t lay, lc_yaml_node *objects)
{
    ref me = deref(c, getp(c, ob, "data"), "Mesh");
    if (!me.b) {
        warn(c, "object \"%s\": its mesh data is missing (skipped)", name);
        return true;
    }
    char mname[300];
    id_name(c, me, mname, sizeof mname);
    float m[4][4];
    if (!obmat(c, ob, m))
        return lc_blend_fail(c->bf, ob.b, "object \"%s\" has no obmat", name), false;
    uint32_t nv = 0;
    float *pos = NULL;
    face_set fs = {0};
    if (!read_positions(c, me, mname, m, &nv, &pos) || !read_faces(c, me, mname, nv, &fs)) {
        free(pos);
        face_set_free(&fs);
        return false;
    }
    if (fs.count == 0) {
        free(pos);
        face_set_free(&fs);
        return true;
    }
    /* A mirroring matrix reverses the winding, as BI flips such faces. */
    double det = (double)m[0][0] * ((double)m[1][1] * m[2][2] - (double)m[1][2] * m[2][1]) -
                 (double)m[1][0] * ((double)m[0][1] * m[2][2] - (double)m[0][2] * m[2][1]) +
                 (double)m[2][0] * ((double)m[0][1] * m[1][2] - (double)m[0][2] * m[1][1]);
    int ob_tot = lc_blend_to_int(getd(c, ob, "totcol", 0)), me_tot = lc_blend_to_int(getd(c, me, "totcol", 0));
    int slots = ob_tot > me_tot ? ob_tot : me_tot;
    if (slots > 32767)
        slots = 32767;
    /* Group faces by (slot, smooth): the scene format has one material and one smooth flag
     * per object. */
    uint32_t *remap = malloc((size_t)(nv ? nv : 1) * sizeof *remap);
    if (!remap) {
        free(pos);
        face_set_free(&fs);
        c->nomem = true;
        return false;
    }
    int groups = 0;
    bool mixed_mat = false, mixed_smooth = false;
    for (uint32_t f = 1; f < fs.count; f++) {
        int a = fs.mat[f] < slots ? fs.mat[f] : slots - 1, b = fs.mat[0] < slots ? fs.mat[0] : slots - 1;
        if (a != b)
            mixed_mat = true;
        if (fs.smooth[f] != fs.smooth[0])
            mixed_smooth = true;
    }
    for (int key = 0; key < 2 * (slots > 0 ? slots : 1) && !c->nomem; key++) {
        int slot = key / 2;
        bool smooth = key & 1;
        uint32_t faces = 0;
        for (uint32_t f = 0; f < fs.count; f++) {
            int s = fs.mat[f] < 0 ? 0 : fs.mat[f] >= slots ? (slots > 0 ? slots - 1 : 0) : fs.mat[f];
            if (s == slot && fs.smooth[f] == smooth)
                faces++;
        }
        if (!faces)
            continue;
        char oname[400];
        if (groups == 0)
            snprintf(oname, sizeof oname, "%s", name);
        else
            snprintf(oname, sizeof oname, "%s%s%.0d%s", name, mixed_mat ? "#slot" : "",
                     mixed_mat ? slot + 1 : 0, mixed_smooth ? (smooth ? "#smooth" : "#flat") : "");
        groups++;
        lc_yaml_node *o = node(c, LC_YAML_MAPPING);
        put_name(c, o, "name", oname);
        put_enum(c, o, "type", "MESH");
        put(c, o, "layers", layers(c, lay));
        const char *mat = slots > 0 ? material(c, slot_material(c, ob, me, slot)) : NULL;
        if (mat)
            put_name(c, o, "material", mat);
        put_bool(c, o, "use_smooth", smooth);
        lc_yaml_node *mesh = node(c, LC_YAML_MAPPING);
        lc_yaml_node *verts = node(c, LC_YAML_SEQUENCE), *faces_n = node(c, LC_YAML_SEQUENCE);
        for (uint32_t v = 0; v < nv; v++)
            remap[v] = UINT32_MAX;
        uint32_t next = 0;
        for (uint32_t f = 0; f < fs.count && !c->nomem; f++) {
            int s = fs.mat[f] < 0 ? 0 : fs.mat[f] >= slots ? (slots > 0 ? slots - 1 : 0) : fs.mat[f];
            if (s != slot || fs.smooth[f] != smooth)
                continue;
            lc_yaml_node *face = node(c, LC_YAML_SEQUENCE);
            uint32_t a = fs.start[f], n = fs.start[f + 1] - a;
            for (uint32_t k = 0; k < n; k++) {
                uint32_t v = fs.corner[a + (det < 0 ? n - 1 - k : k)];
                if (remap[v] == UINT32_MAX) {
                    remap[v] = next++;
                    add(c, verts, vec(c, &pos[3 * (size_t)v], 3));
                }
                add(c, face, integer(c, remap[v]));
            }
            add(c, faces_n, face);
        }
        put(c, mesh, "vertices", verts);
        put(c, mesh, "faces", faces_n);
        put(c, o, "mesh", mesh);
        add(c, objects, o);
    }
    free(remap);
    free(pos);
    face_set_free(&fs);
    return !c->nomem;
}

/* Lamps --------------------------------------------------------------------------------- */

static const char *const falloff_names[] = {"CONSTANT", "INVERSE_LINEAR", "INVERSE_SQUARE",
                                            "CUSTOM_CURVE", "LINEAR_QUADRATIC_WEIGHTED",
                                            "INVERSE_COEFFICIENTS"};

static void falloff_curve(ctx *c, ref la, lc_yaml_node *lamp, const char *name)
{
    ref cm = deref(c, getp(c, la, "curfalloff"), "CurveMapping");
    if (!cm.b)
        return; /* Blender creates the default curve on load when it is missing */
    int cmap = lc_blend_struct_index(c->bf, "CurveMap");
    lc_blend_field fcm = F(c, cm.s, "cm");
    if (cmap < 0 || !fcm.found)
        return;
    ref cur = {cm.b, cm.at + fcm.offset, cmap}; /* cm[0] */
    int tot = lc_blend_to_int(getd(c, cur, "totpoint", 0));
    ref pts = deref(c, getp(c, cur, "curve"), "CurveMapPoint");
    int sp = lc_blend_struct_index(c->bf, "CurveMapPoint");
    uint64_t have = lc_blend_elements(c->bf, pts.b, sp);
    if (tot < 0 || (uint64_t)tot > have) {
        lc_blend_fail(c->bf, pts.b ? pts.b : cm.b, "lamp \"%s\": the falloff curve promises %d "
                      "points but its block holds %llu", name, tot, (unsigned long long)have);
        c->nomem = false;
        return;
    }
    lc_yaml_node *curve = node(c, LC_YAML_MAPPING), *points = node(c, LC_YAML_SEQUENCE),
                 *handles = node(c, LC_YAML_SEQUENCE);
    uint32_t psz = c->bf->structs[sp].size;
    for (int i = 0; i < tot; i++) {
        ref p = {pts.b, pts.b->data + (uint64_t)i * psz, sp};
        float xy[2] = {(float)getd(c, p, "x", 0), (float)getd(c, p, "y", 0)};
        add(c, points, vec(c, xy, 2));
        int flag = lc_blend_to_int(getd(c, p, "flag", 0));
        add(c, handles, scalar(c, flag & 2 ? "VECTOR" : flag & 4 ? "AUTO_CLAMPED" : "AUTO", true));
    }
    put(c, curve, "points", points);
    put(c, curve, "handle_types", handles);
    put_enum(c, curve, "extend", (lc_blend_to_int(getd(c, cur, "flag", 0)) & 1) ? "EXTRAPOLATED" : "HORIZONTAL");
    put_bool(c, curve, "use_clip", lc_blend_to_int(getd(c, cm, "flag", 1)) & 1);
    float clip[4] = {(float)getd(c, cm, "clipr.xmin", 0), (float)getd(c, cm, "clipr.xmax", 1),
                     (float)getd(c, cm, "clipr.ymin", 0), (float)getd(c, cm, "clipr.ymax", 1)};
    if ((lc_blend_to_int(getd(c, cm, "flag", 1)) & 1) && (clip[2] != 0 || clip[3] != 1))
        warn(c, "lamp \"%s\": the falloff curve's clipping range y %g…%g is not 0…1 (0…1 used)",
             name, (double)clip[2], (double)clip[3]);
    put(c, lamp, "falloff_curve", curve);
}

static bool lamp_object(ctx *c, ref ob, const char *name, uint32_t lay, lc_yaml_node *objects)
{
    ref la = deref(c, getp(c, ob, "data"), "Lamp");
    if (!la.b) {
        warn(c, "object \"%s\": its lamp data is missing (skipped)", name);
        return true;
    }
    lc_blend_file *bf = c->bf;
    bool modern = bf->version >= 280;
    const char *saved = c->label;
    c->label = label(c, la.b, "lamp", name);
    float m[4][4];
    obmat(c, ob, m);
    int type = lc_blend_to_int(getd(c, la, "type", 0));
    int mode = lc_blend_to_int(getd(c, la, "mode", 0));
    static const char *const types[] = {"POINT", "SUN", "SPOT", "HEMI", "AREA"};
    if (type < 0 || type > 4) {
        warn(c, "lamp \"%s\": unknown lamp type %d (read as a point lamp)", name, type);
        type = 0;
    }
    lc_yaml_node *o = node(c, LC_YAML_MAPPING), *l = node(c, LC_YAML_MAPPING);
    put_name(c, o, "name", name);
    put_enum(c, o, "type", "LAMP");
    put_transform(c, o, m);
    put(c, o, "layers", layers(c, lay));
    if (type != 0)
        put_enum(c, l, "type", types[type]);
    float col[3] = {(float)getd(c, la, "r", 1), (float)getd(c, la, "g", 1), (float)getd(c, la, "b", 1)};
    put_vec(c, l, "color", col, 3);
    double energy = getd(c, la, "energy", 1);
    if (modern) {
        /* 2.80 multiplied point, spot and area energy by 100 (W); 4.0.9+ keeps the value in
         * energy_new. BI energy = that / 100 (sun: unchanged). */
        if (has(c, la, "energy_new"))
            energy = getd(c, la, "energy_new", energy);
        if (type != 1)
            energy /= 100;
        warn(c, "lamp \"%s\": a %s light of Blender %d.%d mapped to the nearest BI lamp "
             "(energy %g%s, docs/blend.md)", name, types[type], bf->version / 100,
             bf->version % 100, energy, type != 1 ? " = watts / 100" : "");
    }
    bool negative = energy < 0;
    put_num(c, l, "energy", fabs(energy));
    if (type != 1) /* a sun has no distance */
        put_num(c, l, "distance", getd(c, la, "dist", 20));
    int falloff;
    if (has(c, la, "falloff_type") && at_least(bf, 245, 1)) {
        falloff = lc_blend_to_int(getd(c, la, "falloff_type", 1));
    } else {
        /* Blender 2.45.1 versioning: the old Quad button → Lin/Quad Weighted. */
        falloff = mode & LA_QUAD ? 4 : 1;
    }
    if (falloff < 0 || falloff > 5) {
        warn(c, "lamp \"%s\": unknown falloff type %d (Inverse Square used)", name, falloff);
        falloff = 2;
    }
    if (type == 0 || type == 2) {
        put_enum(c, l, "falloff_type", falloff_names[falloff]);
        put_num(c, l, "linear_attenuation", getd(c, la, "att1", 0));
        put_num(c, l, "quadratic_attenuation", getd(c, la, "att2", 1));
        if (has(c, la, "coeff_const")) {
            put_num(c, l, "constant_coefficient", getd(c, la, "coeff_const", 1));
            put_num(c, l, "linear_coefficient", getd(c, la, "coeff_lin", 0));
            put_num(c, l, "quadratic_coefficient", getd(c, la, "coeff_quad", 0));
        }
        falloff_curve(c, la, l, name);
        if (bf->diag->status != LC_OK) {
            lc_yaml_free(o);
            lc_yaml_free(l);
            return false;
        }
        put_bool(c, l, "use_sphere", mode & LA_SPHERE);
    }
    put_bool(c, l, "use_negative", (mode & LA_NEG) || negative);
    put_bool(c, l, "use_own_layer", mode & LA_LAYER);
    put_bool(c, l, "use_diffuse", !(mode & LA_NO_DIFF));
    put_bool(c, l, "use_specular", !(mode & LA_NO_SPEC));
    /* Shadows: 2.8+ has one bit (LA_SHADOW = 1, the old buffer bit) for "shadows on". */
    bool ray = modern ? (mode & 1) != 0 : (mode & LA_SHAD_RAY) != 0;
    bool buf = !modern && (mode & LA_SHAD_BUF) && type == 2;
    /* a spot's BUFFER_SHADOW is warned about by the loader (lamp_warnings.c) */
    int method = lc_blend_to_int(getd(c, la, "ray_samp_method", 1));
    if (type == 3) {
        /* hemi lamps never cast shadows and have none of the shadow keys */
    } else if (type != 4) {
        /* BI rewrites Constant Jittered to Adaptive QMC for ray-shadowed non-area lamps. */
        if (method == 0)
            method = 1;
        put_enum(c, l, "shadow_ray_sample_method", method == 2 ? "CONSTANT_QMC" : "ADAPTIVE_QMC");
        put_int(c, l, "shadow_ray_samples", lc_blend_to_ll(getd(c, la, "ray_samp", 1)));
        put_num(c, l, "shadow_soft_size", has(c, la, "radius") && modern ? getd(c, la, "radius", 0.1)
                                                                       : getd(c, la, "area_size", 0.1));
    } else {
        /* Blender 2.44.3 versioning converted older area lamps to Constant Jittered. */
        if (!at_least(bf, 244, 3))
            method = 0;
        put_enum(c, l, "shadow_ray_sample_method",
                 method == 2 ? "CONSTANT_QMC" : method == 0 ? "CONSTANT_JITTERED" : "ADAPTIVE_QMC");
        put_int(c, l, "shadow_ray_samples_x", lc_blend_to_ll(getd(c, la, "ray_samp", 1)));
        int shape = lc_blend_to_int(getd(c, la, "area_shape", 0));
        if (shape > 1)
            warn(c, "lamp \"%s\": area shape %d is not Square or Rectangle (Square used)", name, shape);
        put_enum(c, l, "shape", shape == 1 ? "RECTANGLE" : "SQUARE");
        put_num(c, l, "size", getd(c, la, "area_size", 1));
        if (shape == 1) {
            put_num(c, l, "size_y", getd(c, la, "area_sizey", 1));
            put_int(c, l, "shadow_ray_samples_y", lc_blend_to_ll(getd(c, la, "ray_sampy", 1)));
        }
        put_num(c, l, "gamma", getd(c, la, "k", 1));
        int st = lc_blend_to_int(getd(c, la, "ray_samp_type", 0));
        put_bool(c, l, "use_umbra", st & 2);
        put_bool(c, l, "use_dither", st & 4);
        put_bool(c, l, "use_jitter", st & 8);
    }
    if (type != 3) {
        /* BUFFER_SHADOW only for spots (the bit is inert for the other types) */
        put_enum(c, l, "shadow_method", ray ? "RAY_SHADOW" : buf ? "BUFFER_SHADOW" : "NOSHADOW");
        if (has(c, la, "adapt_thresh"))
            put_num(c, l, "shadow_adaptive_threshold", getd(c, la, "adapt_thresh", 0.001));
        put_bool(c, l, "use_shadow_layer", mode & LA_LAYER_SHADOW);
    }
    put_bool(c, l, "use_only_shadow", mode & LA_ONLYSHADOW);
    if (type != 3 && has(c, la, "shdwr")) {
        float sc[3] = {(float)getd(c, la, "shdwr", 0), (float)getd(c, la, "shdwg", 0), (float)getd(c, la, "shdwb", 0)};
        put_vec(c, l, "shadow_color", sc, 3);
    }
    if (type == 2) {
        float size = (float)getd(c, la, "spotsize", 45);
        /* Blender 2.69.4 versioning: spot size was stored in degrees before (converted in
         * float, as Blender's DEG2RADF does). */
        if (!at_least(bf, 269, 4))
            size *= (float)(3.14159265358979323846 / 180.0);
        put_num(c, l, "spot_size", size);
        put_num(c, l, "spot_blend", getd(c, la, "spotblend", 0.15));
        put_bool(c, l, "use_square", mode & LA_SQUARE);
        put_bool(c, l, "use_halo", mode & LA_HALO);
        put_num(c, l, "halo_intensity", getd(c, la, "haint", 1));
        long long step = lc_blend_to_ll(getd(c, la, "shadhalostep", 0));
        put_int(c, l, "halo_step", step < 0 ? 0 : step > 12 ? 12 : step);
        if (mode & LA_HALO)
            warn(c, "lamp \"%s\": spot halos are not supported", name);
    }
    put(c, o, "lamp", l);
    add(c, objects, o);
    c->label = saved;
    return true;
}

/* Objects ------------------------------------------------------------------------------- */

typedef struct objects_arg {
    lc_yaml_node *objects;
    uint32_t scene_lay;
    bool modern;
    int count;
} objects_arg;

static bool object(ctx *c, ref ob, objects_arg *a)
{
    char name[300];
    id_name(c, ob, name, sizeof name);
    c->label = label(c, ob.b, "object", name);
    if (getp(c, ob, "id.lib")) {
        warn(c, "object \"%s\": linked from a library file (skipped)", name);
        return true;
    }
    if (lc_blend_to_int(getd(c, ob, "restrictflag", 0)) & OB_RESTRICT_RENDER)
        return true;
    /* A parent chain must end. */
    uint64_t p = getp(c, ob, "parent");
    for (size_t steps = 0; p; steps++) {
        ref q = deref(c, p, "Object");
        if (!q.b)
            break;
        if (steps > c->bf->block_count || q.b == ob.b) {
            lc_blend_fail(c->bf, ob.b, "object \"%s\": its parent chain is a cycle", name);
            return false;
        }
        p = getp(c, q, "parent");
    }
    uint32_t lay = a->modern ? 1 : lc_blend_to_u32(getd(c, ob, "lay", 1)) & 0xFFFFF;
    if (!lay)
        return true;
    int type = lc_blend_to_int(getd(c, ob, "type", 0));
    /* Modifiers, particles, duplis: one warning each. */
    uint64_t md = getp(c, ob, "modifiers.first");
    for (int guard = 0; md && guard < 256; guard++) {
        ref mr = deref(c, md, "ModifierData");
        if (!mr.b)
            break;
        char mn[80];
        lc_blend_str(c->bf, mr.b, mr.at, F(c, mr.s, "name"), mn, sizeof mn);
        if (lc_blend_to_int(getd(c, mr, "mode", 0)) & 2)
            warn(c, "object \"%s\": modifier \"%s\" is not applied (rendered unmodified)", name, mn);
        md = lc_blend_raw_ptr(c->bf, mr.at);
    }
    if (getp(c, ob, "particlesystem.first"))
        warn(c, "object \"%s\": particle systems are not supported (not rendered)", name);
    int transflag = lc_blend_to_int(getd(c, ob, "transflag", 0));
    if (transflag & ((1 << 4) | (1 << 8) | (1 << 9)))
        warn(c, "object \"%s\": duplication (dupli-verts/faces/group) is not supported (only the "
             "object itself is rendered)", name);
    switch (type) {
    case OB_MESH:
        return mesh_object(c, ob, name, lay, a->objects);
    case OB_LAMP:
        return lamp_object(c, ob, name, lay, a->objects);
    case OB_CURVE: case OB_SURF:
        warn(c, "object \"%s\": curves and surfaces are not supported (skipped)", name);
        return true;
    case OB_FONT:
        warn(c, "object \"%s\": text objects are not supported (skipped)", name);
        return true;
    case OB_MBALL:
        warn(c, "object \"%s\": metaballs are not supported (skipped)", name);
        return true;
    default:
        return true; /* cameras, empties, armatures, lattices render nothing themselves */
    }
}

static bool base_each(ctx *c, ref base, void *arg)
{
    objects_arg *a = arg;
    uint64_t p = getp(c, base, "object");
    const lc_blend_block *b = lc_blend_deref(c->bf, p);
    if (!b)
        return true;
    ref ob = deref(c, p, "Object");
    if (!ob.b || strcmp(b->code, "OB")) {
        if (!strcmp(b->code, "ID")) {
            warn(c, "a linked object (library placeholder block #%zu) is not supported (skipped)",
                 lc_blend_block_index(c->bf, b));
            return true;
        }
        lc_blend_fail(c->bf, b, "a scene base points to this block, which is no object");
        return false;
    }
    a->count++;
    const char *saved = c->label;
    bool ok = object(c, ob, a);
    c->label = saved;
    return ok;
}

static bool scene_has_set(ctx *c, ref sc) { return getp(c, sc, "set") != 0; }

/* Scene, render, world, camera ---------------------------------------------------------- */

static const char *const filter_names[] = {"BOX", "TENT", "QUADRATIC", "CUBIC", "CATMULLROM",
                                           "GAUSSIAN", "MITCHELL"};

static void render_section(ctx *c, ref sc, lc_yaml_node *root, uint32_t lay)
{
    lc_blend_field fr = F(c, sc.s, "r");
    ref r = {sc.b, sc.at + fr.offset, fr.struct_index};
    lc_yaml_node *m = node(c, LC_YAML_MAPPING);
    put_int(c, m, "resolution_x", lc_blend_to_ll(getd(c, r, "xsch", 800)));
    put_int(c, m, "resolution_y", lc_blend_to_ll(getd(c, r, "ysch", 600)));
    put_int(c, m, "resolution_percentage", lc_blend_to_ll(getd(c, r, "size", 100)));
    int mode = lc_blend_to_int(getd(c, r, "mode", 0));
    put_bool(c, m, "use_antialiasing", mode & R_OSA);
    if (has(c, r, "osa")) {
        int osa = lc_blend_to_int(getd(c, r, "osa", 8));
        if (osa != 5 && osa != 8 && osa != 11 && osa != 16) {
            warn(c, "render: OSA %d samples is not 5, 8, 11 or 16 (8 used)", osa);
            osa = 8;
        }
        put_int(c, m, "antialiasing_samples", osa);
    }
    if (has(c, r, "filtertype")) {
        int ft = lc_blend_to_int(getd(c, r, "filtertype", 5));
        put_enum(c, m, "pixel_filter_type", ft >= 0 && ft <= 6 ? filter_names[ft] : "GAUSSIAN");
    }
    put_num(c, m, "filter_size", getd(c, r, "gauss", 1));
    put_bool(c, m, "use_shadows", mode & R_SHADOW);
    put_bool(c, m, "use_raytrace", mode & R_RAYTRACE);
    put(c, m, "layers", layers(c, lay));
    if (has(c, r, "dither_intensity"))
        put_num(c, m, "dither_intensity", getd(c, r, "dither_intensity", 0));
    /* Colour management: 2.64+ the display device and view transform; 2.5x–2.63 the
     * "Color Management" checkbox (R_COLOR_MANAGEMENT); 2.4x none. */
    const char *cm = "NONE";
    if (has(c, sc, "display_settings.display_device")) {
        char dev[80], view[80];
        lc_blend_field fd = F(c, sc.s, "display_settings.display_device");
        lc_blend_field fv = F(c, sc.s, "view_settings.view_transform");
        lc_blend_str(c->bf, sc.b, sc.at, fd, dev, sizeof dev);
        lc_blend_str(c->bf, sc.b, sc.at, fv, view, sizeof view);
        if (!strcmp(dev, "sRGB") && (!strcmp(view, "Default") || !strcmp(view, "Standard")))
            cm = "SRGB";
        else if (strcmp(dev, "None") && strcmp(view, "Raw"))
            warn(c, "render: colour management \"%s\" / \"%s\" is not supported (linear output)",
                 dev, view);
        char look[80];
        lc_blend_str(c->bf, sc.b, sc.at, F(c, sc.s, "view_settings.look"), look, sizeof look);
        if (look[0] && strcmp(look, "None"))
            warn(c, "render: the colour management look \"%s\" is not applied", look);
        if (getd(c, sc, "view_settings.exposure", 0) != 0 || getd(c, sc, "view_settings.gamma", 1) != 1)
            warn(c, "render: the colour management exposure/gamma are not applied");
    } else if (has(c, r, "color_mgt_flag")) {
        cm = (lc_blend_to_int(getd(c, r, "color_mgt_flag", 0)) & 1) ? "SRGB" : "NONE";
    }
    put_enum(c, m, "color_management", cm);
    char engine[40];
    lc_blend_str(c->bf, r.b, r.at, F(c, r.s, "engine"), engine, sizeof engine);
    if (engine[0] && strcmp(engine, "BLENDER_RENDER"))
        warn(c, "render: the scene's engine is %s, not Blender Internal: materials and lights "
             "were tuned for another renderer", engine);
    put(c, root, "render", m);
}

static void world_section(ctx *c, ref sc, lc_yaml_node *root)
{
    ref w = deref(c, getp(c, sc, "world"), "World");
    lc_yaml_node *m = node(c, LC_YAML_MAPPING);
    float zero[3] = {0, 0, 0};
    if (!w.b) { /* BI without a world: black sky, no ambient */
        put_vec(c, m, "horizon_color", zero, 3);
        put_vec(c, m, "zenith_color", zero, 3);
        put_vec(c, m, "ambient_color", zero, 3);
        put_bool(c, m, "use_sky_blend", false);
        put(c, root, "world", m);
        return;
    }
    char name[300];
    id_name(c, w, name, sizeof name);
    const char *saved = c->label;
    c->label = label(c, w.b, "world", name);
    float hor[3] = {(float)getd(c, w, "horr", 0), (float)getd(c, w, "horg", 0), (float)getd(c, w, "horb", 0)};
    float zen[3] = {(float)getd(c, w, "zenr", 0), (float)getd(c, w, "zeng", 0), (float)getd(c, w, "zenb", 0)};
    float amb[3] = {(float)getd(c, w, "ambr", 0), (float)getd(c, w, "ambg", 0), (float)getd(c, w, "ambb", 0)};
    put_vec(c, m, "horizon_color", hor, 3);
    if (has(c, w, "zenr"))
        put_vec(c, m, "zenith_color", zen, 3);
    put_vec(c, m, "ambient_color", amb, 3);
    int sky = lc_blend_to_int(getd(c, w, "skytype", 0));
    put_bool(c, m, "use_sky_blend", sky & 1);
    if (sky & 6)
        warn(c, "world \"%s\": Real/Paper sky is not supported (plain blend used)", name);
    double ex = getd(c, w, "exp", 0), range = getd(c, w, "range", 1);
    if (ex != 0 || range != 1)
        warn(c, "world \"%s\": exposure %g / range %g (BI's exposure correction) is not applied",
             name, ex, range);
    int mode = lc_blend_to_int(getd(c, w, "mode", 0));
    if (mode & 1)
        warn(c, "world \"%s\": mist is not supported (ignored)", name);
    if (c->compat == 279 ? (mode & (16 | 64 | 128)) : (mode & 16))
        warn(c, "world \"%s\": ambient occlusion / environment lighting is not supported (ignored)",
             name);
    put(c, root, "world", m);
    c->label = saved;
}

static bool camera_section(ctx *c, ref sc, lc_yaml_node *root, const char *scene_name)
{
    ref ob = deref(c, getp(c, sc, "camera"), "Object");
    if (!ob.b)
        return lc_blend_fail(c->bf, sc.b, "scene \"%s\" has no camera", scene_name), false;
    char name[300];
    id_name(c, ob, name, sizeof name);
    ref ca = deref(c, getp(c, ob, "data"), "Camera");
    if (!ca.b || lc_blend_to_int(getd(c, ob, "type", 0)) != OB_CAMERA)
        return lc_blend_fail(c->bf, ob.b, "scene \"%s\": its camera \"%s\" is not a camera object",
                             scene_name, name), false;
    const char *saved = c->label;
    c->label = label(c, ob.b, "camera", name);
    lc_yaml_node *m = node(c, LC_YAML_MAPPING);
    int type = lc_blend_to_int(getd(c, ca, "type", 0));
    if (type == 2)
        warn(c, "camera \"%s\": panoramic cameras are not supported (perspective used)", name);
    put_enum(c, m, "type", type == 1 ? "ORTHO" : "PERSP");
    put_num(c, m, "lens", getd(c, ca, "lens", 35));
    if (has(c, ca, "sensor_x")) {
        put_num(c, m, "sensor_width", getd(c, ca, "sensor_x", 32));
        put_num(c, m, "sensor_height", getd(c, ca, "sensor_y", 18));
        int fit = lc_blend_to_int(getd(c, ca, "sensor_fit", 0));
        put_enum(c, m, "sensor_fit", fit == 1 ? "HORIZONTAL" : fit == 2 ? "VERTICAL" : "AUTO");
    }
    put_num(c, m, "ortho_scale", getd(c, ca, "ortho_scale", 6));
    put_num(c, m, "shift_x", getd(c, ca, "shiftx", 0));
    put_num(c, m, "shift_y", getd(c, ca, "shifty", 0));
    put_num(c, m, "clip_start", getd(c, ca, "clipsta", 0.1));
    put_num(c, m, "clip_end", getd(c, ca, "clipend", 100));
    float mat[4][4];
    obmat(c, ob, mat);
    put_transform(c, m, mat);
    put(c, root, "camera", m);
    c->label = saved;
    return true;
}

static ref find_scene(ctx *c, const char *want, char *list, size_t list_size)
{
    ref none = {NULL, 0, -1};
    ref first = none, cur = none;
    size_t o = 0;
    list[0] = '\0';
    for (size_t i = 0; i < c->bf->block_count; i++) {
        const lc_blend_block *b = &c->bf->blocks[i];
        if (strcmp(b->code, "SC"))
            continue;
        ref sc = deref(c, b->old, "Scene");
        if (!sc.b || sc.b != b) {
            sc.b = b;
            sc.at = b->data;
            sc.s = lc_blend_struct_index(c->bf, "Scene");
            if (sc.s < 0 || b->len < c->bf->structs[sc.s].size)
                continue;
        }
        char name[300];
        id_name(c, sc, name, sizeof name);
        if (o < list_size)
            o += (size_t)snprintf(list + o, list_size - o, "%s\"%s\"", o ? ", " : "", name);
        if (want && !strcmp(name, want))
            return sc;
        if (!first.b)
            first = sc;
        if (b->old == c->bf->curscene && c->bf->curscene)
            cur = sc;
    }
    if (want)
        return none;
    return cur.b ? cur : first;
}

lc_status lc_blend_read(const void *data, size_t size, const char *file, const char *scene,
                        lc_blend_doc *out, lc_diag *diag)
{
    memset(out, 0, sizeof *out);
    lc_blend_file bf = {0};
    uint8_t *buf = NULL;
    size_t n = 0;
    lc_status st = lc_blend_decompress(data, size, LC_BLEND_MAX_SIZE, file, &buf, &n,
                                       &bf.compression, diag);
    if (st != LC_OK)
        return st;
    st = lc_blend_file_open(&bf, buf, n, file, diag);
    if (st != LC_OK)
        return st;
    ctx c = {0};
    c.bf = &bf;
    c.doc = out;
    c.file = file;
    c.label = file;
    c.compat = bf.version <= 249 ? 249 : 279;
    c.visited = calloc((bf.block_count + 7) / 8 + 1, 1);
    if (!c.visited) {
        lc_blend_file_free(&bf);
        return lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
    }
    char list[1024];
    ref sc = find_scene(&c, scene, list, sizeof list);
    lc_yaml_node *root = NULL;
    if (!sc.b) {
        if (scene)
            st = lc_diag_set(diag, LC_ERROR_INVALID, file, 0, 0, "",
                             "no scene named \"%s\"; the file has %s", scene, list[0] ? list : "none");
        else
            st = lc_blend_fail(&bf, NULL, "the file has no scene (no SC block)");
        goto done;
    }
    char sname[300];
    id_name(&c, sc, sname, sizeof sname);
    c.label = label(&c, sc.b, "scene", sname);
    root = node(&c, LC_YAML_MAPPING);
    put_enum(&c, root, "format", "lucerna/1");
    put(&c, root, "compat", scalar(&c, c.compat == 249 ? "2.49" : "2.79", false));
    bool modern = bf.version >= 280;
    uint32_t lay = modern ? 1 : lc_blend_to_u32(getd(&c, sc, "lay", 1)) & 0xFFFFF;
    if (!lay)
        lay = 1;
    render_section(&c, sc, root, lay);
    world_section(&c, sc, root);
    if (bf.diag->status == LC_OK && !camera_section(&c, sc, root, sname)) {
        st = diag->status;
        goto done;
    }
    c.materials = node(&c, LC_YAML_SEQUENCE);
    lc_yaml_node *objects = node(&c, LC_YAML_SEQUENCE);
    objects_arg a = {objects, lay, modern, 0};
    bool ok;
    if (!modern) {
        ok = walk_list(&c, sc, "base.first", "Base", base_each, &a);
    } else {
        /* 2.8+: the first view layer's bases. */
        uint64_t vl = getp(&c, sc, "view_layers.first");
        ref v = deref(&c, vl, "ViewLayer");
        ok = !v.b || walk_list(&c, v, "object_bases.first", "Base", base_each, &a);
    }
    if (!ok) {
        lc_yaml_free(objects);
        st = diag->status != LC_OK ? diag->status : LC_ERROR_INVALID;
        goto done;
    }
    if (scene_has_set(&c, sc))
        warn(&c, "scene \"%s\": its background set scene is not rendered", sname);
    c.label = out->label_count ? out->labels[0] : file;
    put(&c, root, "materials", c.materials);
    c.materials = NULL;
    put(&c, root, "objects", objects);
    if (c.nomem) {
        st = lc_diag_set(diag, LC_ERROR_NOMEM, file, 0, 0, "", "out of memory");
        goto done;
    }
    static const char *const comp[] = {"", ", gzip", ", zstd"};
    char summary[512];
    snprintf(summary, sizeof summary, "Blender %d.%02d file (version %d.%d, %d-bit %s-endian%s), "
             "scene \"%s\", read as compat %s", bf.version / 100, bf.version % 100, bf.version,
             bf.subversion, bf.ptr_size * 8, bf.big_endian ? "big" : "little",
             comp[bf.compression], sname, c.compat == 249 ? "2.49" : "2.79");
    out->summary = strdup(summary);
    out->root = root;
    root = NULL;
done:
    lc_yaml_free(root);
    lc_yaml_free(c.materials);
    for (int i = 0; i < c.material_count; i++)
        free(c.used_materials[i]);
    free(c.used_materials);
    free(c.material_blocks);
    free(c.visited);
    lc_blend_file_free(&bf);
    if (st != LC_OK) {
        lc_blend_doc_free(out);
        if (diag->status == LC_OK)
            lc_diag_set(diag, st, file, 0, 0, "", "cannot read the file");
    }
    return st;
}

void lc_blend_doc_free(lc_blend_doc *doc)
{
    lc_yaml_free(doc->root);
    for (size_t i = 0; i < doc->label_count; i++)
        free(doc->labels[i]);
    free(doc->labels);
    for (int i = 0; i < doc->warning_count; i++)
        free(doc->warnings[i]);
    free(doc->warnings);
    free(doc->summary);
    memset(doc, 0, sizeof *doc);
}
