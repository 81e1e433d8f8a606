/* heatmap.h: a picture of the work each pixel cost, with a legend.
 * Lessons 14-19: where the primitive tests and node visits go, accelerator by accelerator. */
#ifndef RS_HEATMAP_H
#define RS_HEATMAP_H

#include <stdbool.h>
#include <stdint.h>
#include "error.h"
#include "image.h"

/* Colours cost[j·W + i] (primitive tests + node visits of pixel (i, j)) on a
 * perceptually uniform, colour-blind-safe scale from 0 to the image's maximum,
 * and adds a legend strip below with the scale's end values. img is allocated
 * here (free with rs_image_free). False when out of memory. */
bool rs_heatmap_image(const uint32_t *cost, int W, int H, rs_image *img);

/* The map's colour for x in [0, 1], 8-bit sRGB. */
void rs_heatmap_color(double x, uint8_t rgb[3]);

#endif
