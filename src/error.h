/* error.h: the one error record every fallible function fills, and its printer.
 * Lesson: none; this is how raystep says "objects[3].radius: must be positive". */
#ifndef RS_ERROR_H
#define RS_ERROR_H

#include <stdio.h>

enum { RS_OK = 0, RS_ERR_RUNTIME = 1, RS_ERR_INPUT = 2 };

typedef struct rs_error {
    int  status;      /* exit status: 1 run-time (I/O), 2 usage or invalid scene */
    char file[256];   /* scene or mesh file, "" if none */
    int  line, col;   /* 1-based; 0 when unknown */
    char path[128];   /* JSON path such as objects[3].radius, "" if none */
    char msg[256];
} rs_error;

/* Fills err (if not NULL) with a formatted message; file and path may be NULL. fmt is
 * English, translated here (gettext) into the user's language once rs_i18n_init ran. */
void rs_error_set(rs_error *err, int status, const char *file, const char *path,
                  const char *fmt, ...) __attribute__((format(printf, 5, 6)));

/* Like rs_error_set, with a line and column instead of a JSON path. */
void rs_error_set_at(rs_error *err, int status, const char *file, int line, int col,
                     const char *fmt, ...) __attribute__((format(printf, 6, 7)));

/* Prints "raystep: FILE:LINE:COL: msg" or "raystep: FILE: path: msg" and a newline. */
void rs_error_print(const rs_error *err, FILE *out);

/* Formats the same text as rs_error_print into buf (without "raystep: " or newline). */
void rs_error_format(const rs_error *err, char *buf, size_t size);

#endif
