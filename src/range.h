/* range.h: the magnitudes raystep computes with.
 * Lesson: none; why a scene with a box from −1e308 to 1e308 is refused.
 *
 * The tests square lengths (|P0 − O|², the discriminant) and multiply a few of them
 * (cross products, the edge test's rounding band), and the accelerators divide the
 * scene's extent into cells. Within these bounds every such quantity stays a finite,
 * normal double: a coordinate or length up to 1e30 gives squares up to 1e60 and
 * products of four up to 1e120; a size down to 1e-30 gives squares down to 1e-60.
 * The scene and OBJ readers refuse any value beyond them, with its JSON path or its
 * line, so that everything that loads is computed without overflow. */
#ifndef RS_RANGE_H
#define RS_RANGE_H

#define RS_MAX_COORD 1e30   /* |every number of a scene, mesh vertex or transformed vertex| */
#define RS_MIN_SIZE 1e-30   /* every radius, height, radii component and |scale| */

#endif
