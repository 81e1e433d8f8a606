/* error.c: filling and printing rs_error (the format translated here: see i18n.h).
 * Lesson: none; one function prints every error so they all look alike. */
#include "error.h"
#include "i18n.h"

#include <stdarg.h>
#include <string.h>

static void copy_str(char *dst, size_t size, const char *src)
{
    if (src == NULL) src = "";
    snprintf(dst, size, "%s", src);
}

void rs_error_set(rs_error *err, int status, const char *file, const char *path, const char *fmt, ...)
{
    if (err == NULL) return;
    err->status = status;
    copy_str(err->file, sizeof err->file, file);
    copy_str(err->path, sizeof err->path, path);
    err->line = err->col = 0;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, _(fmt), ap);
    va_end(ap);
}

void rs_error_set_at(rs_error *err, int status, const char *file, int line, int col, const char *fmt, ...)
{
    if (err == NULL) return;
    err->status = status;
    copy_str(err->file, sizeof err->file, file);
    err->path[0] = '\0';
    err->line = line;
    err->col = col;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, _(fmt), ap);
    va_end(ap);
}

void rs_error_format(const rs_error *err, char *buf, size_t size)
{
    if (err->file[0] != '\0' && err->line > 0 && err->col > 0)
        snprintf(buf, size, "%s:%d:%d: %s", err->file, err->line, err->col, err->msg);
    else if (err->file[0] != '\0' && err->line > 0)
        snprintf(buf, size, "%s:%d: %s", err->file, err->line, err->msg);
    else if (err->file[0] != '\0' && err->path[0] != '\0')
        snprintf(buf, size, "%s: %s: %s", err->file, err->path, err->msg);
    else if (err->file[0] != '\0')
        snprintf(buf, size, "%s: %s", err->file, err->msg);
    else if (err->path[0] != '\0')
        snprintf(buf, size, "%s: %s", err->path, err->msg);
    else
        snprintf(buf, size, "%s", err->msg);
}

void rs_error_print(const rs_error *err, FILE *out)
{
    char buf[1024];
    rs_error_format(err, buf, sizeof buf);
    fprintf(out, "raystep: %s\n", buf);
}
