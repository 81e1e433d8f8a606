/* replay.c: runs saved inputs through a fuzz target's LLVMFuzzerTestOneInput without
 * libFuzzer, so that `make test` replays tests/fuzz/regressions/ with the ordinary
 * compiler: `replay_TARGET FILE|DIR...` (a folder: every file in it, sorted).
 * A finding shows as a crash, an abort or a sanitizer report, as under libFuzzer.
 * Issue 19: every finding becomes a regression test. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int replay_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        perror(path);
        return 1;
    }
    size_t cap = 4096, len = 0;
    uint8_t *data = malloc(cap);
    size_t n;
    while (data != NULL && (n = fread(data + len, 1, cap - len, f)) > 0) {
        len += n;
        if (len == cap) {
            uint8_t *bigger = realloc(data, cap *= 2);
            if (bigger == NULL) free(data);
            data = bigger;
        }
    }
    const int bad = ferror(f);
    fclose(f);
    if (data == NULL || bad) {
        fprintf(stderr, "replay: cannot read %s\n", path);
        free(data);
        return 1;
    }
    fprintf(stderr, "replay: %s (%zu bytes)\n", path, len);
    LLVMFuzzerTestOneInput(data, len);
    free(data);
    return 0;
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static int replay_dir(const char *dir, int *count)
{
    DIR *d = opendir(dir);
    if (d == NULL) {
        perror(dir);
        return 1;
    }
    char **names = NULL;
    size_t n = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        if (e->d_name[0] == '.') continue;   /* ., .. and hidden files such as .gitkeep */
        char **more = realloc(names, (n + 1) * sizeof *names);
        if (more == NULL) abort();
        names = more;
        const size_t len = strlen(dir) + strlen(e->d_name) + 2;
        names[n] = malloc(len);
        if (names[n] == NULL) abort();
        snprintf(names[n], len, "%s/%s", dir, e->d_name);
        n++;
    }
    closedir(d);
    qsort(names, n, sizeof *names, by_name);
    int status = 0;
    for (size_t k = 0; k < n; k++) {
        if (status == 0) status = replay_file(names[k]);
        if (status == 0) (*count)++;
        free(names[k]);
    }
    free(names);
    return status;
}

int main(int argc, char **argv)
{
    int count = 0;
    for (int k = 1; k < argc; k++) {
        struct stat st;
        if (stat(argv[k], &st) != 0) {
            perror(argv[k]);
            return 1;
        }
        const int status = S_ISDIR(st.st_mode) ? replay_dir(argv[k], &count) : replay_file(argv[k]);
        if (status != 0) return status;
        if (!S_ISDIR(st.st_mode)) count++;
    }
    printf("replay: %d inputs ran clean\n", count);
    return 0;
}
