/* fileio.c: temporary file + rename, and whole-file reads.
 * Lesson: none; output is written whole or not at all. */
#include "fileio.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The descriptor a path names outright: "-", /dev/stdout, /dev/stderr, /dev/fd/N,
 * /proc/self/fd/N; −1 for any other path. Such a path is already open (a shell's
 * redirection): following it to a file and renaming over that file would leave the
 * redirection writing into a deleted file. */
static int named_descriptor(const char *path)
{
    if (strcmp(path, "-") == 0 || strcmp(path, "/dev/stdout") == 0) return 1;
    if (strcmp(path, "/dev/stderr") == 0) return 2;
    const char *digits = strncmp(path, "/dev/fd/", 8) == 0 ? path + 8
                       : strncmp(path, "/proc/self/fd/", 14) == 0 ? path + 14 : NULL;
    if (digits == NULL || *digits == '\0' || strlen(digits) > 6 || strspn(digits, "0123456789") != strlen(digits))
        return -1;
    return atoi(digits);
}

/* Copies src into dst of size bytes; false when it does not fit. */
static bool copy_path(char *dst, size_t size, const char *src)
{
    const size_t n = strlen(src);
    if (n >= size) return false;
    memcpy(dst, src, n + 1);
    return true;
}

/* Follows symbolic links from path to the file they end at (which may not exist yet),
 * into out. False when the chain is too long, a link cannot be read, or the result
 * does not fit. */
static bool follow_links(const char *path, char *out, size_t size)
{
    if (!copy_path(out, size, path)) return false;
    for (int hops = 0; hops < 40; hops++) {
        struct stat st;
        if (lstat(out, &st) != 0 || !S_ISLNK(st.st_mode)) return true;
        char link[4096];
        const ssize_t n = readlink(out, link, sizeof link - 1);
        if (n < 0 || (size_t)n >= sizeof link - 1) return false;
        link[n] = '\0';
        /* A relative link is relative to the folder holding it. */
        const char *slash = strrchr(out, '/');
        const size_t keep = link[0] == '/' || slash == NULL ? 0 : (size_t)(slash - out) + 1;
        if (keep + (size_t)n >= size) return false;
        memmove(out + keep, link, (size_t)n + 1);
    }
    return false;
}

static bool open_direct(rs_outfile *out, int fd, rs_error *err)
{
    out->direct = 1;
    out->fp = fd >= 0 ? fdopen(fd, "wb") : NULL;
    if (out->fp == NULL) {
        rs_error_set(err, 1, out->shown, NULL, "cannot write: %s", strerror(errno));
        if (fd >= 0) close(fd);
        return false;
    }
    return true;
}

bool rs_outfile_open(rs_outfile *out, const char *path, rs_error *err)
{
    memset(out, 0, sizeof *out);
    if (strlen(path) + 16 >= sizeof out->tmp) {
        rs_error_set(err, 1, path, NULL, "output path too long");
        return false;
    }
    (void)copy_path(out->shown, sizeof out->shown, strcmp(path, "-") == 0 ? "standard output" : path);
    const int named = named_descriptor(path);
    if (named >= 0) {
        (void)copy_path(out->path, sizeof out->path, out->shown);
        return open_direct(out, dup(named), err);
    }
    if (!follow_links(path, out->path, sizeof out->path - 16)) {
        rs_error_set(err, 1, path, NULL, "cannot write: too many symbolic links, or one that cannot be read");
        return false;
    }
    struct stat st;
    if (stat(out->path, &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
            return open_direct(out, open(out->path, O_WRONLY | O_NOCTTY), err);
        rs_error_set(err, 1, path, NULL, "cannot write: %s", S_ISDIR(st.st_mode) ? "it is a folder"
                     : "not a regular file, a character device or a FIFO (refusing to replace it)");
        return false;
    }
    memcpy(out->tmp, out->path, strlen(out->path));
    memcpy(out->tmp + strlen(out->path), ".tmp-XXXXXX", 12);
    int fd = mkstemp(out->tmp);
    if (fd < 0) {
        rs_error_set(err, 1, path, NULL, "cannot write: %s", strerror(errno));
        out->tmp[0] = '\0';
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
    errno = 0;
    bool ok = fflush(out->fp) == 0 && !ferror(out->fp);
    int saved = errno;
    if (fclose(out->fp) != 0 && ok) {
        ok = false;
        saved = errno;
    }
    out->fp = NULL;
    if (ok && !out->direct && rename(out->tmp, out->path) != 0) {
        ok = false;
        saved = errno;
    }
    if (!ok) {
        if (!out->direct) remove(out->tmp);
        rs_error_set(err, 1, out->shown, NULL, "cannot write: %s", saved != 0 ? strerror(saved) : "write error");
    }
    return ok;
}

void rs_outfile_abort(rs_outfile *out)
{
    if (out->fp != NULL) fclose(out->fp);
    out->fp = NULL;
    if (!out->direct) remove(out->tmp);
}

bool rs_write_text_file(const char *path, const char *text, rs_error *err)
{
    rs_outfile out;
    if (!rs_outfile_open(&out, path, err)) return false;
    size_t len = strlen(text);
    if (fwrite(text, 1, len, out.fp) != len) {
        rs_error_set(err, 1, out.shown, NULL, "cannot write: %s", strerror(errno));
        rs_outfile_abort(&out);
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
            if (max_bytes % (1L << 20) == 0)
                rs_error_set(err, 2, path, NULL, "file is larger than %ld MiB (the limit for this file)", max_bytes >> 20);
            else
                rs_error_set(err, 2, path, NULL, "file is larger than %ld bytes (the limit for this file)", max_bytes);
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
