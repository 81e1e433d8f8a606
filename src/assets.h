/* assets.h: the viewer's files, compiled into the command (see src/embed/embed.c).
 * Lesson: none; a standalone page needs the viewer with no files beside the binary. */
#ifndef RS_ASSETS_H
#define RS_ASSETS_H

#include <stddef.h>

typedef struct rs_asset {
    const char *name;             /* path inside viewer/, e.g. "diagrams/sphere.js" */
    const unsigned char *data;    /* the file's bytes, NUL-terminated */
    long size;                    /* without the NUL */
} rs_asset;

/* Ends with an entry whose name is NULL. */
extern const rs_asset rs_assets[];

/* The asset called name, or NULL. */
const rs_asset *rs_asset_find(const char *name);

#endif
