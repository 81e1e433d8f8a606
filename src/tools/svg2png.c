/* svg2png.c: `raystep-svg2png`, the PNG half of the figure command (viewer/figures.js,
 * issue 14). One long-lived process draws many SVGs with librsvg and cairo, the library
 * rsvg-convert is built on, so the pixels are librsvg's; it only does the rest faster:
 * rsvg-convert starts a process per file and writes its PNG through cairo at zlib's
 * default level with adaptive filters, which profiling showed is more than half of its
 * time on a 1920x1080 figure of flat colours. Here the surface is kept between files of
 * one size, and the PNG is written by libpng at level 1 with no filter (smaller still
 * than adaptive filters at level 3 on these figures), as RGB when every pixel is opaque.
 *
 * Not part of the raystep command (it needs librsvg2-dev); `make svg2png` builds it when
 * pkg-config finds librsvg-2.0, and figures.js falls back to rsvg-convert without it.
 *
 * Protocol (stdin to stdout, one request per line, answered in order):
 *   WIDTH <TAB> HEIGHT <TAB> IN.svg <TAB> OUT.png     ->  "ok" | "error: MESSAGE"
 * OUT.png is written beside as OUT.png.tmp and renamed, so a failure leaves no half file. */
#include <librsvg/rsvg.h>
#include <cairo.h>
#include <png.h>
#include <errno.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SIDE 16384   /* the raystep command's own cap on an image's side */

typedef struct {
    cairo_surface_t *surface;   /* reused while the size stays the same */
    int width, height;
    unsigned char *row;         /* one output row, RGBA at most */
} canvas;

static bool canvas_fit(canvas *c, int width, int height)
{
    if (c->surface != NULL && c->width == width && c->height == height) return true;
    if (c->surface != NULL) cairo_surface_destroy(c->surface);
    free(c->row);
    c->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    c->row = malloc((size_t)width * 4);
    c->width = width;
    c->height = height;
    return cairo_surface_status(c->surface) == CAIRO_STATUS_SUCCESS && c->row != NULL;
}

static bool all_opaque(const canvas *c)
{
    const unsigned char *data = cairo_image_surface_get_data(c->surface);
    const int stride = cairo_image_surface_get_stride(c->surface);
    for (int y = 0; y < c->height; y++) {
        const uint32_t *px = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
        for (int x = 0; x < c->width; x++)
            if ((px[x] >> 24) != 255) return false;
    }
    return true;
}

/* cairo keeps premultiplied ARGB in native-endian words; PNG wants straight RGB(A) bytes. */
static void unpremultiply_row(const uint32_t *px, int width, bool alpha, unsigned char *out)
{
    for (int x = 0; x < width; x++) {
        const unsigned a = px[x] >> 24;
        unsigned r = (px[x] >> 16) & 255, g = (px[x] >> 8) & 255, b = px[x] & 255;
        if (a != 0 && a != 255) {
            r = (r * 255 + a / 2) / a;
            g = (g * 255 + a / 2) / a;
            b = (b * 255 + a / 2) / a;
        }
        *out++ = (unsigned char)r;
        *out++ = (unsigned char)g;
        *out++ = (unsigned char)b;
        if (alpha) *out++ = (unsigned char)a;
    }
}

static const char *write_png(const canvas *c, FILE *file)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png != NULL ? png_create_info_struct(png) : NULL;
    if (info == NULL) {
        png_destroy_write_struct(&png, NULL);
        return "out of memory";
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return "libpng could not write the file";
    }
    const bool alpha = !all_opaque(c);
    png_init_io(png, file);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_IHDR(png, info, (png_uint_32)c->width, (png_uint_32)c->height, 8,
                 alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const unsigned char *data = cairo_image_surface_get_data(c->surface);
    const int stride = cairo_image_surface_get_stride(c->surface);
    for (int y = 0; y < c->height; y++) {
        unpremultiply_row((const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride), c->width, alpha, c->row);
        png_write_row(png, c->row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return NULL;
}

/* Draws IN at WIDTH x HEIGHT (the document fitted to that viewport, as rsvg-convert -w -h
 * does for a figure of the same aspect) into OUT; NULL, or why not (err holds the text). */
static const char *convert(canvas *c, int width, int height, const char *in, const char *out, char *err, size_t n)
{
    GError *gerr = NULL;
    RsvgHandle *svg = rsvg_handle_new_from_file(in, &gerr);
    if (svg == NULL) {
        snprintf(err, n, "%s: %s", in, gerr != NULL ? gerr->message : "not an SVG");
        g_clear_error(&gerr);
        return err;
    }
    if (!canvas_fit(c, width, height)) {
        g_object_unref(svg);
        return "out of memory";
    }
    cairo_t *cr = cairo_create(c->surface);
    cairo_set_operator(cr, CAIRO_OPERATOR_CLEAR);
    cairo_paint(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
    const RsvgRectangle viewport = {0, 0, width, height};
    const gboolean drawn = rsvg_handle_render_document(svg, cr, &viewport, &gerr);
    cairo_destroy(cr);
    g_object_unref(svg);
    if (!drawn) {
        snprintf(err, n, "%s: %s", in, gerr != NULL ? gerr->message : "librsvg could not draw it");
        g_clear_error(&gerr);
        return err;
    }
    cairo_surface_flush(c->surface);

    char tmp[4200];
    if (snprintf(tmp, sizeof tmp, "%s.tmp", out) >= (int)sizeof tmp) return "output path too long";
    FILE *file = fopen(tmp, "wb");
    if (file == NULL) {
        snprintf(err, n, "%s: %s", tmp, strerror(errno));
        return err;
    }
    const char *why = write_png(c, file);
    if (fclose(file) != 0 && why == NULL) why = "could not finish writing the file";
    if (why == NULL && rename(tmp, out) != 0) why = strerror(errno);
    if (why != NULL) {
        remove(tmp);
        snprintf(err, n, "%s: %s", out, why);
        return err;
    }
    return NULL;
}

/* The answer is one line: libxml's messages end with a newline, some hold more. */
static char *one_line(char *text)
{
    for (char *c = text; *c != '\0'; c++)
        if (*c == '\n' || *c == '\r' || *c == '\t') *c = ' ';
    for (size_t n = strlen(text); n > 0 && text[n - 1] == ' '; n--) text[n - 1] = '\0';
    return text;
}

/* One request line: its four tab-separated fields, or false. */
static bool parse_request(char *line, int *width, int *height, char **in, char **out)
{
    char *field[4];
    for (int k = 0; k < 4; k++) {
        field[k] = line;
        line = strchr(line, k < 3 ? '\t' : '\n');
        if (line == NULL) {
            if (k < 3) return false;
        } else {
            *line++ = '\0';
        }
    }
    char *end;
    const long w = strtol(field[0], &end, 10);
    if (*end != '\0' || w < 1 || w > MAX_SIDE) return false;
    const long h = strtol(field[1], &end, 10);
    if (*end != '\0' || h < 1 || h > MAX_SIDE) return false;
    *width = (int)w;
    *height = (int)h;
    *in = field[2];
    *out = field[3];
    return **in != '\0' && **out != '\0';
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        printf("raystep-svg2png (librsvg %s, cairo %s, libpng %s)\n", LIBRSVG_VERSION, cairo_version_string(),
               PNG_LIBPNG_VER_STRING);
        return 0;
    }
    if (argc != 1) {
        fprintf(stderr, "usage: raystep-svg2png < REQUESTS   (lines: WIDTH\\tHEIGHT\\tIN.svg\\tOUT.png)\n");
        return 2;
    }
    canvas c = {0};
    char line[8400], err[8600];
    while (fgets(line, sizeof line, stdin) != NULL) {
        int width, height;
        char *in, *out;
        const char *why = parse_request(line, &width, &height, &in, &out)
                              ? convert(&c, width, height, in, out, err, sizeof err)
                              : "a request is WIDTH<TAB>HEIGHT<TAB>IN.svg<TAB>OUT.png, sides 1 to 16384";
        if (why != NULL) printf("error: %s\n", one_line(why == err ? err : strcpy(err, why)));
        else puts("ok");
        fflush(stdout);
    }
    if (c.surface != NULL) cairo_surface_destroy(c.surface);
    free(c.row);
    return 0;
}
