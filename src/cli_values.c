/* cli_values.c: option values: whole numbers in a range, "WxH", "I,J", "NX,NY,NZ", "X,Y,Z".
 * Lesson: none; a value is taken whole or refused (no "12abc" read as 12). */
#include "cli_int.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

bool rs_cli_parse_long(const char *s, long lo, long hi, long *out)
{
    if (s == NULL || *s == '\0') return false;
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
    *out = v;
    return true;
}

bool rs_cli_parse_pair(const char *s, char sep, long lo, long hi, long *a, long *b)
{
    const char *mid = strchr(s, sep);
    if (mid == NULL || mid - s >= 32) return false;
    char first[32];
    memcpy(first, s, (size_t)(mid - s));
    first[mid - s] = '\0';
    return rs_cli_parse_long(first, lo, hi, a) && rs_cli_parse_long(mid + 1, lo, hi, b);
}

bool rs_cli_parse_triple(const char *s, long lo, long hi, long out[3])
{
    const char *start = s;
    for (int k = 0; k < 3; k++) {
        const char *end = k < 2 ? strchr(start, ',') : start + strlen(start);
        if (end == NULL || end - start >= 32) return false;
        char part[32];
        memcpy(part, start, (size_t)(end - start));
        part[end - start] = '\0';
        if (!rs_cli_parse_long(part, lo, hi, &out[k])) return false;
        start = end + 1;
    }
    return true;
}

bool rs_cli_parse_point(const char *s, rs_vec3 *out)
{
    double v[3];
    const char *p = s;
    for (int k = 0; k < 3; k++) {
        char *end;
        errno = 0;
        v[k] = strtod(p, &end);
        if (end == p || errno != 0 || !isfinite(v[k]) || *end != (k < 2 ? ',' : '\0')) return false;
        p = end + 1;
    }
    *out = rs_v3(v[0], v[1], v[2]);
    return true;
}
