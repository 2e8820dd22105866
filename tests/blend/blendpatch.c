/* SPDX-License-Identifier: MIT */
/* blendpatch IN OUT STRUCT FIELD VALUE [INDEX [NTH]]: rewrites one field of an uncompressed
 * .blend by SDNA name (the NTH block of STRUCT, default the first), e.g.
 *     blendpatch in.blend out.blend Lamp falloff_type 3
 *     blendpatch in.blend out.blend CurveMapPoint y 0.5 0 1   (the second point's y)
 * It is the tool behind test_blend.c's field-by-field variants. */
#include <stdio.h>

#include "blendpatch.h"

int main(int argc, char **argv)
{
    if (argc < 6) {
        fprintf(stderr, "usage: blendpatch IN OUT STRUCT FIELD VALUE [INDEX [NTH]]\n");
        return 2;
    }
    FILE *f = fopen(argv[1], "rb");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    uint8_t *buf = malloc(n > 0 ? (size_t)n : 1);
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n) {
        fclose(f);
        fprintf(stderr, "%s: cannot read\n", argv[1]);
        return 2;
    }
    fclose(f);
    uint32_t index = argc > 6 ? (uint32_t)atoi(argv[6]) : 0;
    int nth = argc > 7 ? atoi(argv[7]) : 0;
    if (!lc_blendpatch(buf, (size_t)n, argv[3], nth, argv[4], index, atof(argv[5]))) {
        fprintf(stderr, "blendpatch: no field %s.%s[%u] in block %d of that struct\n", argv[3],
                argv[4], index, nth);
        return 2;
    }
    f = fopen(argv[2], "wb");
    if (!f || fwrite(buf, 1, (size_t)n, f) != (size_t)n || fclose(f)) {
        perror(argv[2]);
        return 2;
    }
    free(buf);
    return 0;
}
