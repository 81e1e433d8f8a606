/* image.h: an 8-bit sRGB image, colour conversion, and PNG input/output.
 * Lesson 01: the Image() loop fills one of these. */
#ifndef RS_IMAGE_H
#define RS_IMAGE_H

#include <stdbool.h>
#include <stdint.h>
#include "error.h"
#include "vec3.h"

typedef struct rs_image {
    int width, height;
    uint8_t *rgb;        /* width·height·3 bytes, rows top to bottom */
} rs_image;

/* Allocates a black image; false when out of memory. Free with rs_image_free. */
bool rs_image_init(rs_image *img, int width, int height);
void rs_image_free(rs_image *img);

/* One linear channel in [0, 1] (clamped) to an 8-bit sRGB value. */
uint8_t rs_linear_to_srgb8(double c);
void rs_color_to_srgb8(rs_vec3 c, uint8_t out[3]);

/* Writes the image as PNG: to a temporary file beside `path`, then renamed, so a
 * failure leaves no partial file. False with err (status 1) on failure. */
bool rs_png_write(const char *path, const rs_image *img, rs_error *err);
/* The same bytes into an open stream (serve's open_memstream). */
bool rs_png_write_fp(FILE *fp, const rs_image *img, rs_error *err);

/* Reads an 8-bit RGB or RGBA PNG (alpha dropped) into img. False with err on failure. */
bool rs_png_read(const char *path, rs_image *img, rs_error *err);

#endif
