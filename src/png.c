/* png.c: PNG output and input through libpng; sRGB conversion.
 * Lesson 01: the image the Image() loop produced, written to disk. */
#include "image.h"

#include <png.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>
#include "fileio.h"

bool rs_image_init(rs_image *img, int width, int height)
{
    img->width = width;
    img->height = height;
    img->rgb = calloc((size_t)width * (size_t)height, 3);
    return img->rgb != NULL;
}

void rs_image_free(rs_image *img)
{
    free(img->rgb);
    img->rgb = NULL;
}

uint8_t rs_linear_to_srgb8(double c)
{
    if (!(c > 0.0)) return 0;   /* also NaN */
    if (c >= 1.0) return 255;
    /* The sRGB transfer function (IEC 61966-2-1). */
    const double s = c <= 0.0031308 ? 12.92 * c : (1.055 * pow(c, 1.0 / 2.4)) - 0.055;
    return (uint8_t)((s * 255.0) + 0.5);
}

void rs_color_to_srgb8(rs_vec3 c, uint8_t out[3])
{
    out[0] = rs_linear_to_srgb8(c.x);
    out[1] = rs_linear_to_srgb8(c.y);
    out[2] = rs_linear_to_srgb8(c.z);
}

typedef struct png_failure {
    jmp_buf jump;
    char msg[200];
} png_failure;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_failure *f = png_get_error_ptr(png);
    snprintf(f->msg, sizeof f->msg, "%s", msg);
    longjmp(f->jump, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* The one place libpng's setjmp lives for writing; a libpng error becomes err. */
static bool write_rows(FILE *fp, const rs_image *img, png_failure *f)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, f, on_png_error, on_png_warning);
    if (png == NULL) {
        snprintf(f->msg, sizeof f->msg, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (info == NULL || setjmp(f->jump)) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, fp);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    for (int y = 0; y < img->height; y++)
        png_write_row(png, img->rgb + ((size_t)y * (size_t)img->width * 3));
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return true;
}

bool rs_png_write(const char *path, const rs_image *img, rs_error *err)
{
    rs_outfile out;
    if (!rs_outfile_open(&out, path, err)) return false;
    png_failure f;
    f.msg[0] = '\0';
    if (!write_rows(out.fp, img, &f)) {
        rs_outfile_abort(&out);
        rs_error_set(err, 1, path, NULL, "cannot write PNG: %s", f.msg);
        return false;
    }
    return rs_outfile_commit(&out, err);
}

bool rs_png_write_fp(FILE *fp, const rs_image *img, rs_error *err)
{
    png_failure f;
    f.msg[0] = '\0';
    if (!write_rows(fp, img, &f)) {
        rs_error_set(err, 1, NULL, NULL, "cannot write PNG: %s", f.msg);
        return false;
    }
    return true;
}

static bool read_rows(FILE *fp, rs_image *img, png_failure *f)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, f, on_png_error, on_png_warning);
    if (png == NULL) {
        snprintf(f->msg, sizeof f->msg, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    png_bytep *volatile rows = NULL;   /* volatile: survives the longjmp */
    img->rgb = NULL;
    if (info == NULL || setjmp(f->jump)) {
        free(rows);
        rs_image_free(img);
        png_destroy_read_struct(&png, &info, NULL);
        return false;
    }
    png_init_io(png, fp);
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (w == 0 || h == 0 || w > 65536 || h > 65536 || png_get_rowbytes(png, info) != (size_t)w * 3) {
        snprintf(f->msg, sizeof f->msg, "unsupported PNG layout");
        png_destroy_read_struct(&png, &info, NULL);
        return false;
    }
    if (!rs_image_init(img, (int)w, (int)h)) png_error(png, "out of memory");
    rows = malloc(sizeof *rows * h);
    if (rows == NULL) png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < h; y++) rows[y] = img->rgb + ((size_t)y * w * 3);
    png_read_image(png, rows);
    png_read_end(png, NULL);
    free(rows);
    png_destroy_read_struct(&png, &info, NULL);
    return true;
}

bool rs_png_read(const char *path, rs_image *img, rs_error *err)
{
    FILE *fp = fopen(path, "rb");
    if (fp == NULL) {
        rs_error_set(err, 1, path, NULL, "cannot read PNG");
        return false;
    }
    png_failure f;
    f.msg[0] = '\0';
    bool ok = read_rows(fp, img, &f);
    fclose(fp);
    if (!ok) rs_error_set(err, 1, path, NULL, "cannot read PNG: %s", f.msg);
    return ok;
}
