/* heatmap.c: the per-pixel cost image and its legend.
 * Lessons 14-19: compare list, bounds and bvh by where their work goes. */
#include "heatmap.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Anchor colours of the viridis scale (sRGB), evenly spaced: dark blue to yellow,
 * monotone in lightness and readable with every common colour-vision deficiency. */
static const uint8_t anchors[9][3] = {
    {68, 1, 84},   {71, 44, 122}, {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
    {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37},
};

void rs_heatmap_color(double x, uint8_t rgb[3])
{
    if (!(x > 0.0)) x = 0.0;
    if (x > 1.0) x = 1.0;
    const double pos = x * 8.0;
    int k = (int)pos;
    if (k > 7) k = 7;
    const double f = pos - k;
    for (int c = 0; c < 3; c++) rgb[c] = (uint8_t)lround(((1.0 - f) * anchors[k][c]) + (f * anchors[k + 1][c]));
}

/* Digits 0-9 as 3×5 bitmaps, one row per 3 bits, for the legend's numbers. */
static const uint8_t digits[10][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7},
};

static void put_pixel(rs_image *img, int x, int y, const uint8_t rgb[3])
{
    if (x < 0 || y < 0 || x >= img->width || y >= img->height) return;
    memcpy(img->rgb + (((size_t)y * (size_t)img->width + (size_t)x) * 3), rgb, 3);
}

/* Writes a whole number at (x, y), each bitmap pixel a scale×scale block; returns the width used. */
static int draw_number(rs_image *img, int x, int y, unsigned long v, int scale, const uint8_t rgb[3])
{
    char text[24];
    snprintf(text, sizeof text, "%lu", v);
    int cx = x;
    for (const char *p = text; *p != '\0'; p++) {
        const uint8_t *g = digits[*p - '0'];
        for (int row = 0; row < 5; row++)
            for (int col = 0; col < 3; col++)
                if (g[row] & (4 >> col))
                    for (int dy = 0; dy < scale; dy++)
                        for (int dx = 0; dx < scale; dx++) put_pixel(img, cx + (col * scale) + dx, y + (row * scale) + dy, rgb);
        cx += 4 * scale;
    }
    return cx - x;
}

bool rs_heatmap_image(const uint32_t *cost, int W, int H, uint32_t max, rs_image *img)
{
    if (max == 0) {
        max = 1;
        for (long k = 0; k < (long)W * H; k++) max = cost[k] > max ? cost[k] : max;
    }
    const int scale = W >= 320 ? 2 : 1;
    const int legend = (14 * scale) + 4;
    if (!rs_image_init(img, W, H + legend)) return false;
    /* A logarithmic scale: brute force costs thousands of tests a pixel where a BVH
     * costs tens, and both must stay readable on one scale. */
    const double top = log1p((double)max);
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            uint8_t rgb[3];
            rs_heatmap_color(log1p((double)cost[((long)j * W) + i]) / top, rgb);
            put_pixel(img, i, j, rgb);
        }
    /* Legend: a gradient bar from 0 to max across the width, the two ends labelled. */
    const uint8_t paper[3] = {250, 250, 247}, ink[3] = {30, 30, 36};
    for (int y = H; y < H + legend; y++)
        for (int x = 0; x < W; x++) put_pixel(img, x, y, paper);
    const int bar_top = H + 2, bar_h = 6 * scale, margin = 2;
    for (int x = margin; x < W - margin; x++) {
        uint8_t rgb[3];
        rs_heatmap_color((double)(x - margin) / (double)(W - (2 * margin) - 1), rgb);
        for (int y = bar_top; y < bar_top + bar_h; y++) put_pixel(img, x, y, rgb);
    }
    /* Ticks and labels at 0, the powers of ten below max, and max. */
    const int text_y = bar_top + bar_h + 1 + scale, span = W - (2 * margin) - 1;
    draw_number(img, margin, text_y, 0, scale, ink);
    char text[24];
    const int n_digits = snprintf(text, sizeof text, "%lu", (unsigned long)max);
    const int max_x = W - margin - (n_digits * 4 * scale);
    draw_number(img, max_x, text_y, max, scale, ink);
    for (unsigned long p = 10; p < max; p *= 10) {
        const int x = margin + (int)lround(span * log1p((double)p) / top);
        for (int y = bar_top; y < bar_top + bar_h; y++) put_pixel(img, x, y, ink);
        const int n = snprintf(text, sizeof text, "%lu", p);
        const int lx = x - ((n * 4 * scale) / 2);
        if (lx > margin + (6 * scale) && lx + (n * 4 * scale) < max_x - (2 * scale)) draw_number(img, lx, text_y, p, scale, ink);
    }
    return true;
}
