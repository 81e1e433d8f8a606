/* i18n.c: choosing the message language and finding the catalogue (see i18n.h).
 * Lesson: none. */
#include "i18n.h"

#include <limits.h>
#include <locale.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef RS_LOCALEDIR
#define RS_LOCALEDIR "/usr/local/share/locale"
#endif

/* What the environment asks for messages: POSIX's order, the first non-empty one wins. */
static const char *wanted_messages_locale(void)
{
    static const char *const vars[] = {"LC_ALL", "LC_MESSAGES", "LANG"};
    for (size_t k = 0; k < sizeof vars / sizeof vars[0]; k++) {
        const char *v = getenv(vars[k]);
        if (v != NULL && v[0] != '\0') return v;
    }
    return "";
}

static bool is_c_locale(const char *name)
{
    return name == NULL || strcmp(name, "C") == 0 || strcmp(name, "POSIX") == 0;
}

static bool has_catalogue(const char *dir)
{
    char path[PATH_MAX + 64];
    snprintf(path, sizeof path, "%s/pt_BR/LC_MESSAGES/%s.mo", dir, RS_TEXT_DOMAIN);
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* The folder holding pt_BR/LC_MESSAGES/raystep.mo: beside the executable first (the
 * build folder, or a DESTDIR install), then the PREFIX it was built for. */
static void find_locale_dir(char *dir, size_t size)
{
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash != NULL) {
            *slash = '\0';
            snprintf(dir, size, "%s/locale", exe);
            if (has_catalogue(dir)) return;
            snprintf(dir, size, "%s/../share/locale", exe);
            if (has_catalogue(dir)) return;
        }
    }
    snprintf(dir, size, "%s", RS_LOCALEDIR);
}

void rs_i18n_init(void)
{
    const char *wanted = wanted_messages_locale();
    const bool portuguese = strncmp(wanted, "pt", 2) == 0;
    const char *ctype = setlocale(LC_CTYPE, "");
    const char *messages = setlocale(LC_MESSAGES, "");
    if (portuguese) {
        /* No pt locale generated here: the built-in C.UTF-8 is enough for gettext, which
         * honours LANGUAGE whenever the locale is not exactly "C". */
        if (is_c_locale(messages)) setlocale(LC_MESSAGES, "C.UTF-8");
        if (is_c_locale(ctype)) setlocale(LC_CTYPE, "C.UTF-8");
        /* "pt", "pt_PT": the one catalogue raystep has is pt_BR. The user's LANGUAGE wins. */
        const char *language = getenv("LANGUAGE");
        if (language == NULL || language[0] == '\0') setenv("LANGUAGE", "pt_BR", 1);
    }
    char dir[PATH_MAX + 32];
    find_locale_dir(dir, sizeof dir);
    bindtextdomain(RS_TEXT_DOMAIN, dir);
    textdomain(RS_TEXT_DOMAIN);
}

size_t rs_text_columns(const char *s, size_t len)
{
    size_t n = 0;
    for (size_t k = 0; k < len; k++)
        if (((unsigned char)s[k] & 0xC0) != 0x80) n++; /* not a continuation byte */
    return n;
}
