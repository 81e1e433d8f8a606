/* scene.h: a loaded scene: camera, image, lights, materials, objects and primitives.
 * Lesson: the scene every lecture example is cast into. */
#ifndef RS_SCENE_H
#define RS_SCENE_H

#include <stdbool.h>
#include "error.h"
#include "vec3.h"
#include "shapes/shape.h"

#define RS_NAME_MAX 64
#define RS_MAX_IMAGE_SIDE 16384           /* pixels per side */
#define RS_MAX_IMAGE_PIXELS (1L << 26)   /* 64 Mpixels: a typo cannot allocate 100 GB */

/* The lecture's camera; towards is unit, right and up_ are derived (DESIGN.md). */
typedef struct rs_camera {
    rs_vec3 eye;          /* P0 */
    rs_vec3 towards;      /* unit viewing direction */
    rs_vec3 up;           /* as given (normalised) */
    rs_vec3 right;        /* normalize(towards × up) */
    rs_vec3 up_;          /* up' = right × towards */
    double half_angle;    /* Θ in degrees, horizontal, in (0, 90) */
    double distance;      /* d, > 0 */
} rs_camera;

typedef enum rs_light_type { RS_LIGHT_POINT, RS_LIGHT_DIRECTIONAL } rs_light_type;

typedef struct rs_light {
    rs_light_type type;
    rs_vec3 position;     /* point lights */
    rs_vec3 direction;    /* directional lights: unit, the way the light travels */
    rs_vec3 color;        /* linear RGB */
} rs_light;

typedef struct rs_material {
    char name[RS_NAME_MAX];
    rs_vec3 diffuse;      /* kd */
    rs_vec3 specular;     /* ks */
    double shininess;     /* n, Phong exponent */
} rs_material;

typedef struct rs_object {
    char name[RS_NAME_MAX];   /* "" when the scene gives none */
    rs_shape_type type;
    int material;             /* index into materials */
    int first_prim;           /* its primitives: prims[first_prim .. first_prim + n_prims) */
    int n_prims;
} rs_object;

typedef struct rs_scene {
    char file[256];           /* the scene file, for messages and traces */
    rs_camera camera;
    int width, height;        /* image size in pixels */
    rs_vec3 background;       /* colour of a ray that hits nothing */
    rs_vec3 ambient;          /* ambient light */
    rs_light *lights;
    int n_lights;
    rs_material *materials;   /* materials[0] is "default" */
    int n_materials;
    rs_object *objects;
    int n_objects;
    rs_shape *prims;          /* every primitive the accelerators index */
    int *prim_object;         /* prims[k] belongs to objects[prim_object[k]] */
    int n_prims;
} rs_scene;

/* Loads and validates a scene file. Returns NULL and fills err on failure
 * (status 1 when it cannot be read, 2 when it is invalid). Warnings (unknown
 * keys) go to `warnings` when not NULL. Free with rs_scene_destroy. */
rs_scene *rs_scene_load(const char *path, FILE *warnings, rs_error *err);

/* Same, from text already in memory; `path` is only used in messages and for
 * resolving relative file names. */
rs_scene *rs_scene_parse(const char *text, const char *path, FILE *warnings, rs_error *err);

void rs_scene_destroy(rs_scene *scene);

/* The material of primitive k. */
const rs_material *rs_scene_prim_material(const rs_scene *scene, int k);

#endif
