/* scene_blob.h - compiled scenes: the parsed scene as a compact, versioned,
 * checksummed byte string (the format is described in scene_blob.c). */
#ifndef SR_SCENE_BLOB_H
#define SR_SCENE_BLOB_H

#include "scene.h"

#define SR_BLOB_VERSION 2       /* 1: sphere, plane and box only (refused: recompile) */
#define SR_BLOB_HEADER_BYTES 16
#define SR_BLOB_SECTION_HEADER_BYTES 8
#define SR_BLOB_MATH_FLOAT 0
#define SR_BLOB_MATH_FIXED 1

/* the payload's fixed-size parts (scene_blob_write.c lists their fields) */
#define SR_BLOB_SCENE_BYTES 44
#define SR_BLOB_CAMERA_BYTES 68
#define SR_BLOB_COUNTS_BYTES 12
#define SR_BLOB_LIGHT_BYTES 72
#define SR_BLOB_PATTERN_BYTES 132   /* then 16 bytes per color_map entry */
#define SR_BLOB_MAP_ENTRY_BYTES 16
#define SR_BLOB_MATERIAL_BYTES 64
#define SR_BLOB_OBJECT_HEADER_BYTES 8   /* then the type's geometry */
#define SR_BLOB_OBJECT_MIN_BYTES 24     /* the smallest: a sphere or a plane */

/* a light's flags byte */
#define SR_BLOB_L_SHADOWLESS 0x01u
#define SR_BLOB_L_AREA 0x02u
#define SR_BLOB_L_JITTER 0x04u
#define SR_BLOB_L_CIRCULAR 0x08u
#define SR_BLOB_L_ORIENT 0x10u
#define SR_BLOB_L_AREA_ILLUMINATION 0x20u
#define SR_BLOB_L_ALL 0x3Fu

/* A part of ctx the format cannot hold (a feature added to the scene model
 * after it): 1, with its line:col and what it is; else 0. */
int sr_blob_unsupported(const sr_context *ctx, int *line, int *col, const char **what);

/* The section of this build's math for ctx as the parser left it (before
 * sr_scene_prepare), header included, into out[0..cap); its length, also
 * when out is NULL (a measuring pass). scratch holds 3 * nobjects entries
 * (the material and pattern tables' indices). */
size_t sr_blob_write_section(const sr_context *ctx, unsigned char *out, size_t cap, uint32_t *scratch);

/* The whole blob: prev[0..prev_len) (a valid blob without this math's
 * section, or prev_len 0) with section[0..section_len) appended, into out
 * (which has room for prev_len + section_len + a header); its length. */
size_t sr_blob_join(const unsigned char *prev, size_t prev_len, const unsigned char *section,
                    size_t section_len, unsigned char *out);

/* Check blob's header and checksum; the offset and length of the section to
 * read (this build's math if present, else the other one) and its math. */
sr_status sr_blob_check(const unsigned char *blob, size_t len, size_t *sec_off, size_t *sec_len,
                        int *math, sr_error *err);

/* Fill ctx (fresh, as sr_create leaves it before the parse) from a section:
 * every field checked as the parser checks it; an error names the byte
 * offset in the blob. */
sr_status sr_blob_read(sr_context *ctx, const unsigned char *blob, size_t sec_off, size_t sec_len,
                       int math, sr_error *err);

/* "compiled scene, offset N: a b" in err; returns st. The words are in the
 * image only with SR_ENABLE_MESSAGES (util.h's SR_MSG). */
sr_status sr_blob_error(sr_error *err, sr_status st, size_t offset, const char *a, const char *b);
#define sr_blob_error(err, st, offset, a, b) (sr_blob_error)(err, st, offset, SR_MSG(a), SR_MSG(b))

#endif
