/* fileio.h: whole-or-nothing output files.
 * Lesson: none; a failed run never leaves half a PNG or half a trace behind. */
#ifndef RS_FILEIO_H
#define RS_FILEIO_H

#include <stdbool.h>
#include <stdio.h>
#include "error.h"

typedef struct rs_outfile {
    FILE *fp;             /* write here */
    char tmp[4096];       /* the temporary file beside the target */
    char path[4096];      /* the target */
} rs_outfile;

/* Opens a temporary file in the target's folder. False with err (status 1). */
bool rs_outfile_open(rs_outfile *out, const char *path, rs_error *err);
/* Closes and renames onto the target; on any failure removes the temporary file. */
bool rs_outfile_commit(rs_outfile *out, rs_error *err);
/* Closes and removes the temporary file (after a failure). */
void rs_outfile_abort(rs_outfile *out);

/* Writes text to path whole or not at all. */
bool rs_write_text_file(const char *path, const char *text, rs_error *err);

/* Reads a whole file (NUL-terminated, malloc'ed, caller frees); NULL with err. */
char *rs_read_text_file(const char *path, long max_bytes, long *size, rs_error *err);

#endif
