/* fileio.c: temporary file + rename, and whole-file reads.
 * Lesson: none; output is written whole or not at all. */
#include "fileio.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

bool rs_outfile_open(rs_outfile *out, const char *path, rs_error *err)
{
    memset(out, 0, sizeof *out);
    if (strlen(path) + 16 >= sizeof out->tmp) {
        rs_error_set(err, 1, path, NULL, "output path too long");
        return false;
    }
    snprintf(out->path, sizeof out->path, "%s", path);
    snprintf(out->tmp, sizeof out->tmp, "%s.tmp-XXXXXX", path);
    int fd = mkstemp(out->tmp);
    if (fd < 0) {
        rs_error_set(err, 1, path, NULL, "cannot write: %s", strerror(errno));
        return false;
    }
    /* mkstemp creates 0600; give the file the mode fopen would have. */
    mode_t mask = umask(0);
    umask(mask);
    (void)fchmod(fd, 0666 & ~mask);
    out->fp = fdopen(fd, "wb");
    if (out->fp == NULL) {
        rs_error_set(err, 1, path, NULL, "cannot write: %s", strerror(errno));
        close(fd);
        remove(out->tmp);
        return false;
    }
    return true;
}

bool rs_outfile_commit(rs_outfile *out, rs_error *err)
{
    bool ok = fflush(out->fp) == 0 && !ferror(out->fp);
    int saved = errno;
    if (fclose(out->fp) != 0 && ok) {
        ok = false;
        saved = errno;
    }
    out->fp = NULL;
    if (ok && rename(out->tmp, out->path) != 0) {
        ok = false;
        saved = errno;
    }
    if (!ok) {
        remove(out->tmp);
        rs_error_set(err, 1, out->path, NULL, "cannot write: %s", strerror(saved));
    }
    return ok;
}

void rs_outfile_abort(rs_outfile *out)
{
    if (out->fp != NULL) fclose(out->fp);
    out->fp = NULL;
    remove(out->tmp);
}

bool rs_write_text_file(const char *path, const char *text, rs_error *err)
{
    rs_outfile out;
    if (!rs_outfile_open(&out, path, err)) return false;
    size_t len = strlen(text);
    if (fwrite(text, 1, len, out.fp) != len) {
        rs_outfile_abort(&out);
        rs_error_set(err, 1, path, NULL, "cannot write: %s", strerror(errno));
        return false;
    }
    return rs_outfile_commit(&out, err);
}

char *rs_read_text_file(const char *path, long max_bytes, long *size, rs_error *err)
{
    FILE *fp = fopen(path, "rb");
    if (fp == NULL) {
        rs_error_set(err, 1, path, NULL, "cannot read: %s", strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap + 1);
    while (buf != NULL) {
        size_t got = fread(buf + len, 1, cap - len, fp);
        len += got;
        if (len > (size_t)max_bytes) {
            rs_error_set(err, 2, path, NULL, "file too large (over %ld bytes)", max_bytes);
            free(buf);
            fclose(fp);
            return NULL;
        }
        if (got == 0) break;
        if (len == cap) {
            cap *= 2;
            char *grown = realloc(buf, cap + 1);
            if (grown == NULL) free(buf);
            buf = grown;
        }
    }
    if (buf == NULL || ferror(fp)) {
        rs_error_set(err, 1, path, NULL, buf == NULL ? "out of memory reading the file" : "cannot read: %s",
                     strerror(errno));
        free(buf);
        fclose(fp);
        return NULL;
    }
    fclose(fp);
    buf[len] = '\0';
    if (size != NULL) *size = (long)len;
    return buf;
}
