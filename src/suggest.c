/* suggest.c: the nearest known word to a misspelt one (scene keys, options).
 * Lesson: none; see suggest.h. */
#include "suggest.h"

#include <string.h>

int rs_suggest_distance(const char *a, const char *b)
{
    enum { MAX = 32 };
    size_t la = strlen(a), lb = strlen(b);
    if (la >= MAX || lb >= MAX) return MAX;
    int d[MAX + 1][MAX + 1];
    for (size_t i = 0; i <= la; i++) d[i][0] = (int)i;
    for (size_t j = 0; j <= lb; j++) d[0][j] = (int)j;
    for (size_t i = 1; i <= la; i++) {
        for (size_t j = 1; j <= lb; j++) {
            int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            int best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
            if (d[i - 1][j - 1] + cost < best) best = d[i - 1][j - 1] + cost;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    }
    return d[la][lb];
}

void rs_suggest_consider(const char *word, const char *cand, const char **best, int *best_d)
{
    int d = rs_suggest_distance(word, cand);
    size_t longest = strlen(word) > strlen(cand) ? strlen(word) : strlen(cand);
    if (d <= 2 && d < *best_d && (size_t)d < longest) {
        *best = cand;
        *best_d = d;
    }
}

const char *rs_suggest_nearest(const char *word, const char *const *candidates, int n)
{
    const char *best = NULL;
    int best_d = 3;
    for (int k = 0; k < n; k++) rs_suggest_consider(word, candidates[k], &best, &best_d);
    return best;
}
