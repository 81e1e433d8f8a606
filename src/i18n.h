/* i18n.h: the command line in the user's language, through GNU gettext (built into glibc).
 * Lesson: none; a Portuguese-speaking student reads raystep's messages in the lecture's
 * Portuguese. Catalogue: src/po/pt_BR.po (see src/po/README for updating it).
 *
 * _("text") translates now; N_("text") only marks a string of a static table for
 * xgettext, translated where it is used: _(table[k].help). Until rs_i18n_init runs
 * (the C tests, a library user) every string stays English. The error setters
 * (rs_error_set, rs_error_set_at, rs_cli_usage_error and the loaders' fail functions)
 * translate their format themselves, so their callers pass plain English literals. */
#ifndef RS_I18N_H
#define RS_I18N_H

#include <libintl.h>
#include <stddef.h>

#define RS_TEXT_DOMAIN "raystep"
#define _(text) gettext(text)
#define N_(text) (text)

/* Picks the message language from the environment (LC_ALL, LC_MESSAGES, LANG: the first
 * one set wins) and finds the catalogue: next to the executable (BUILD/locale), in
 * ../share/locale beside its bin folder, or in the installed PREFIX/share/locale.
 * Only LC_MESSAGES and LC_CTYPE are set: LC_NUMERIC stays "C", so printf and strtod keep
 * the '.' that traces, JSON and scene files need. When the user asks for Portuguese but
 * the machine has no such locale generated, the messages are Portuguese all the same
 * (C.UTF-8 with LANGUAGE=pt_BR). */
void rs_i18n_init(void);

/* The columns the first len bytes of a UTF-8 string take on a terminal: its characters,
 * not its bytes (every character of raystep's two languages is one column wide). For
 * aligning columns whatever the translation's length. */
size_t rs_text_columns(const char *s, size_t len);

#endif
