/* fileio.h: whole-or-nothing output files.
 * Lesson: none; a failed run never leaves half a PNG or half a trace behind. */
#ifndef RS_FILEIO_H
#define RS_FILEIO_H

#include <stdbool.h>
#include <stdio.h>
#include "error.h"

typedef struct rs_outfile {
    FILE *fp;             /* write here */
    char tmp[4096];       /* the temporary file beside the target ("" when direct) */
    char path[4096];      /* the target, symbolic links followed */
    char shown[4096];     /* the path as the user gave it, for messages */
    int direct;           /* written straight into it: a character device, a FIFO, a
                           * descriptor (/dev/stdout, /dev/fd/N) or "-" */
} rs_outfile;

/* Opens an output. A regular file (or a path that does not exist yet) gets a
 * temporary file in its folder, renamed onto it by rs_outfile_commit, so that it is
 * written whole or not at all; a symbolic link is followed and its target replaced
 * (the link stays). A character device, a FIFO, "-" (standard output), /dev/stdout
 * or /dev/fd/N is written straight into, never replaced. Anything else (a folder, a
 * block device, a socket) is refused. False with err (status 1). */
bool rs_outfile_open(rs_outfile *out, const char *path, rs_error *err);
/* Flushes and closes; renames onto the target when atomic. On any failure removes
 * the temporary file and says why (a full device, a closed pipe). */
bool rs_outfile_commit(rs_outfile *out, rs_error *err);
/* Closes and removes the temporary file (after a failure). */
void rs_outfile_abort(rs_outfile *out);

/* Writes text to path whole or not at all. */
bool rs_write_text_file(const char *path, const char *text, rs_error *err);

/* Reads a whole file (NUL-terminated, malloc'ed, caller frees); NULL with err: status 2
 * and the cap in the message when it holds more than max_bytes. */
char *rs_read_text_file(const char *path, long max_bytes, long *size, rs_error *err);

#endif
