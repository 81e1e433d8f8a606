/* suggest.h: "did you mean ...?": the nearest known word to a misspelt one.
 * Lesson: none; a scene key ("raduis") or a command-line option ("--pixle") typed
 * wrong is answered with the one it most likely meant. */
#ifndef RS_SUGGEST_H
#define RS_SUGGEST_H

/* Edit distance with adjacent transpositions ("raduis" is one edit from "radius");
 * words of 32 bytes or more count as 32 away from everything. */
int rs_suggest_distance(const char *a, const char *b);

/* Keeps cand as *best when it is within 2 edits of word, nearer than *best_d so far
 * and not a wholesale rewrite ("x" is not a misspelling of "d"). Start with
 * *best = NULL and *best_d = 3. */
void rs_suggest_consider(const char *word, const char *cand, const char **best, int *best_d);

/* The nearest of n candidates within 2 edits of word, or NULL. */
const char *rs_suggest_nearest(const char *word, const char *const *candidates, int n);

#endif
