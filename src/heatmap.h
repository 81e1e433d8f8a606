/* heatmap.h: a picture of the work each pixel cost, with a legend.
 * Lessons 14-19: where the primitive tests and node visits go, accelerator by accelerator. */
#ifndef RS_HEATMAP_H
#define RS_HEATMAP_H

#include <stdbool.h>
#include <stdint.h>
#include "error.h"
#include "image.h"

/* Colours cost[j·W + i] (primitive tests + node visits of pixel (i, j)) on a
 * perceptually uniform, colour-blind-safe, logarithmic scale from 0 to `max` (0: the image's
 * own maximum; larger costs saturate), and adds a legend strip below with the
 * scale's ends and its powers of ten. img is allocated here (free with rs_image_free). False when
 * out of memory. */
bool rs_heatmap_image(const uint32_t *cost, int W, int H, uint32_t max, rs_image *img);

/* The map's colour for x in [0, 1], 8-bit sRGB. */
void rs_heatmap_color(double x, uint8_t rgb[3]);

#endif
