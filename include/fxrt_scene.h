/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_scene.h - what a scene is made of: materials, primitives, lights, camera.
 *
 * A scene is a set of arrays the caller owns (static, on the stack, or const in
 * flash) and an fxrt_scene that points at them.  Primitives that need derived
 * data for fast intersection (polygons, patches, cones) have it in their own
 * arrays, filled by fxrt_scene_prepare from the raw geometry, so raw tables can
 * stay const.  Colours are linear RGB in [0, 1] (above 1 for bright lights).
 */
#ifndef FXRT_SCENE_H
#define FXRT_SCENE_H

#include "fxrt_real.h"
#include "fxrt_vec.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Initialisers for scenes written by hand in static arrays, constant expressions
 * in C99 and in C++ alike: the number of entries of an array (not of a pointer),
 * as the scene's counts take it, and an fx_vec3 of three numbers (a point, a
 * direction or a linear RGB colour).  The struct initialisers further down
 * (FXRT_MATERIAL_DIFFUSE, FXRT_POINT_LIGHT) give every field, in order, so that
 * -Wmissing-field-initializers stays quiet and C++ takes them too. */
#define FXRT_COUNT(array) ((uint32_t)(sizeof(array) / sizeof((array)[0])))
#define FXRT_VEC3(x, y, z) {FX_CONST(x), FX_CONST(y), FX_CONST(z)}
#define FXRT_RGB(r, g, b) FXRT_VEC3(r, g, b)

enum fxrt_fresnel {
    FXRT_FRESNEL_OFF = 0,     /* reflected and transmitted weights as given */
    FXRT_FRESNEL_SCHLICK = 1, /* rho0 + (1 - rho0)(1 - cos)^5 */
    FXRT_FRESNEL_EXACT = 2    /* (rho_par^2 + rho_perp^2) / 2 */
};

enum fxrt_pattern {
    FXRT_PATTERN_NONE = 0,
    FXRT_PATTERN_CHECKER = 1 /* colour and color2 in squares of pattern_scale (x and z) */
};

/* Dispersion splits refracted light into FXRT_BANDS bands of wavelength, of equal
 * width from 400 to 700 nm, each with the share of red, green and blue it gives
 * (which add up to white).  Abbe numbers below FXRT_MIN_ABBE (more than 5 times
 * the dispersion of the densest flint glass) are refused. */
#define FXRT_BANDS 6
#define FXRT_MIN_ABBE FX_CONST(4)

/* A surface.  A zeroed material is valid and does nothing but block: black
 * (colour 0), no ambient or diffuse weight, no highlight, opaque (transmit 0, so
 * its ior of 0 is not looked at), no mirror, no pattern, no Fresnel terms, no
 * dispersion, no emission, seen from the front only.  A colour alone does not
 * make it visible: the weights are 0 too.  FXRT_MATERIAL_DIFFUSE(colour) below
 * is the plain diffuse surface; set the other fields by name (.reflect = ...). */
typedef struct fxrt_material {
    fx_vec3 color;        /* surface colour: ambient and diffuse light are filtered by it */
    fx_vec3 color2;       /* the second colour of a pattern */
    fx_real pattern_scale;
    fx_real ambient;      /* weight of the scene's ambient light */
    fx_real diffuse;      /* kd: Lambert term */
    fx_real specular;     /* ks of the Phong highlight (cos^shine) */
    fx_real shine;        /* Phong exponent, real */
    fx_real reflect;      /* weight of the mirror ray */
    fx_real transmit;     /* weight of the refracted ray */
    fx_real ior;          /* index of refraction of the inside, relative to the outside */
    fx_vec3 absorption;   /* Lambert-Beer coefficient per unit length, per channel */
    fx_vec3 emission;     /* light the surface gives off by itself */
    uint8_t two_sided;    /* seen from both sides; otherwise only from the front */
    uint8_t fresnel;      /* enum fxrt_fresnel */
    uint8_t pattern;      /* enum fxrt_pattern */
    fx_real gloss;        /* Phong exponent of a glossy mirror: the reflected ray is one
                           * random sample of the lobe cos^gloss around the mirror
                           * direction; 0: a perfect mirror */
    fx_real abbe;         /* Abbe number V_d of a transmitting material: its index of
                           * refraction (ior at the d line, 587.6 nm) varies with the
                           * wavelength, and light refracted into or out of it splits into
                           * FXRT_BANDS wavelength bands; 0: no dispersion */
} fxrt_material;

/* A plain diffuse (Lambert) surface of `color`, an fx_vec3 initialiser such as
 * FXRT_RGB(0.8, 0.2, 0.1): diffuse 1 and ambient 1, so that the scene's
 * `ambient` says how much ambient light there is (filtered by the colour), as
 * with the NFF reader's surfaces in its notes and raw lighting conventions;
 * nothing else. */
#define FXRT_MATERIAL_DIFFUSE(color)                                                                \
    {color, {0, 0, 0}, 0, FX_ONE, FX_ONE, 0, 0, 0, 0, 0, {0, 0, 0}, {0, 0, 0}, 0, FXRT_FRESNEL_OFF,    \
     FXRT_PATTERN_NONE, 0, 0}

typedef struct fxrt_sphere {
    fx_vec3 center;
    fx_real radius;
    uint16_t material;
} fxrt_sphere;

/* The infinite plane normal . p = offset; normal of unit length, the front side
 * is the one it points to.  Planes stay outside any acceleration structure. */
typedef struct fxrt_plane {
    fx_vec3 normal;
    fx_real offset;
    uint16_t material;
} fxrt_plane;

/* A planar polygon of `count` vertices from the scene's vertex array, starting at
 * `first`, counter-clockwise seen from the front; may be concave. */
typedef struct fxrt_polygon {
    uint32_t first;
    uint16_t count;
    uint16_t material;
} fxrt_polygon;

/* A triangle with a normal at each vertex (NFF "pp"): smooth shading. */
typedef struct fxrt_patch {
    fx_vec3 vertex[3];
    fx_vec3 normal[3];
    uint16_t material;
} fxrt_patch;

/* A truncated cone (a cylinder when both radii are equal) without end caps. */
typedef struct fxrt_cone {
    fx_vec3 base, apex;
    fx_real base_radius, apex_radius;
    uint16_t material;
} fxrt_cone;

/* Derived data, filled by fxrt_scene_prepare. */
typedef struct fxrt_plane_fit { /* the supporting plane of a polygon or patch */
    fx_vec3 normal;   /* unit, front side */
    fx_real offset;   /* normal . p for p on the plane */
    uint8_t axis;     /* the dominant axis of the normal, dropped for the 2D test */
    uint8_t valid;    /* 0 for a degenerate polygon, which is never hit */
} fxrt_plane_fit;

typedef struct fxrt_cone_fit {
    fx_vec3 axis;     /* unit, base to apex */
    fx_real length;   /* base to apex */
    fx_real slope;    /* (apex_radius - base_radius) / length (fixed build: saturated
                       * beyond the range; above 1 in size, a flared cone, the hit
                       * is found without it) */
    uint8_t valid;
} fxrt_cone_fit;

enum fxrt_light_shape {
    FXRT_LIGHT_POINT = 0,     /* all light from `position` */
    FXRT_LIGHT_SPHERE = 1,    /* a ball of `radius` around it: soft shadows */
    FXRT_LIGHT_RECT = 2,      /* the parallelogram position +- edge_u / 2 +- edge_v / 2 */
    FXRT_LIGHT_ON_SPHERE = 3  /* a point light at the centre of luminous sphere `sphere` */
};

/* The most shadow rays per side of an area light's stratified grid. */
#define FXRT_MAX_LIGHT_SAMPLES 16

/* A light.  A zeroed one is a black point light at the origin: shape
 * FXRT_LIGHT_POINT, whose `sphere`, `samples`, edges and radius are not looked
 * at (FXRT_POINT_LIGHT below gives it a position and a colour).
 * FXRT_LIGHT_ON_SPHERE is the luminous sphere of index `sphere`, whose centre
 * `position` must be: the light comes from there, and only when that sphere is
 * the first thing hit on the way (the 1987 business-card rule); the sphere
 * itself casts no shadow of its light.  An area light (shape sphere or rect)
 * sends the same light in all from its surface: a point it shades sends
 * samples x samples shadow rays to stratified random points of it, each
 * carrying 1 / samples^2 of the colour, so its shadows have soft edges.  An area
 * light is not seen by eye rays (put a luminous primitive where it is). */
typedef struct fxrt_light {
    fx_vec3 position;
    fx_vec3 color;
    uint32_t sphere;        /* FXRT_LIGHT_ON_SPHERE: the index of its sphere */
    fx_vec3 edge_u, edge_v; /* a rectangle's sides */
    fx_real radius;         /* a sphere's */
    uint8_t shape;          /* enum fxrt_light_shape */
    uint8_t samples;        /* an area light's shadow rays per side, 1..FXRT_MAX_LIGHT_SAMPLES */
} fxrt_light;

/* A point light at `position` of `color`, both fx_vec3 initialisers
 * (FXRT_VEC3(4, 9, -6), FXRT_RGB(1, 1, 1)). */
#define FXRT_POINT_LIGHT(position, color) {position, color, 0, {0, 0, 0}, {0, 0, 0}, 0, FXRT_LIGHT_POINT, 0}

enum fxrt_camera_kind {
    FXRT_CAMERA_PINHOLE = 0,  /* perspective, fov is the full horizontal angle */
    FXRT_CAMERA_ORTHO = 1,    /* parallel rays, fov is the width of the view in scene units */
    FXRT_CAMERA_FISHEYE = 2,  /* equidistant, fov up to 360 degrees across the image width */
    FXRT_CAMERA_DOME = 3,     /* the 180-degree hemisphere in a circle inscribed in the image */
    FXRT_CAMERA_PANORAMA = 4, /* equirectangular, 360 x 180 degrees */
    FXRT_CAMERA_CYLINDER = 5  /* 360 degrees around, perspective vertically (fov) */
};
#define FXRT_CAMERA_KINDS 6 /* the kinds above: 0 to FXRT_CAMERA_KINDS - 1 */

/* "pinhole", "ortho", "fisheye", "dome", "panorama", "cylinder": the name of an
 * enum fxrt_camera_kind; "unknown" for a value beyond it. */
const char *fxrt_camera_kind_name(uint8_t kind);
/* The kind of that name in *kind: FXRT_OK; FXRT_ERR_SYNTAX for a name of none
 * (*kind untouched), FXRT_ERR_ARGUMENT for a null pointer. */
fxrt_status fxrt_camera_kind_from_name(const char *name, uint8_t *kind);

typedef struct fxrt_camera {
    fx_vec3 from, at, up;
    fx_real fov;    /* degrees (ortho: width in scene units) */
    fx_real hither; /* the smallest distance along an eye ray that counts as a hit */
    uint8_t kind;   /* enum fxrt_camera_kind */
    /* A thin lens (pin-hole camera only): eye rays start at random points of a
     * disc of lens_radius around `from` and meet at the plane `focus` away along
     * the view (0: at the distance of `at`), which is in focus: depth of field.
     * lens_radius 0 is the pin-hole. */
    fx_real lens_radius;
    fx_real focus;
} fxrt_camera;

typedef struct fxrt_scene {
    const fxrt_material *materials;
    const fxrt_sphere *spheres;
    const fxrt_plane *planes;
    const fxrt_polygon *polygons;
    const fx_vec3 *vertices; /* of the polygons */
    const fxrt_patch *patches;
    const fxrt_cone *cones;
    const fxrt_light *lights;
    const fxrt_plane_fit *polygon_fits; /* one per polygon, from fxrt_scene_prepare */
    const fxrt_plane_fit *patch_fits;   /* one per patch */
    const fxrt_cone_fit *cone_fits;     /* one per cone */
    uint32_t material_count, sphere_count, plane_count, polygon_count, vertex_count;
    uint32_t patch_count, cone_count, light_count;
    fx_vec3 background; /* the colour of a ray that hits nothing */
    fx_vec3 ambient;    /* the ambient light */
    fxrt_camera camera;
    /* A tree over the bounded primitives (fxrt_bvh.h), or NULL: every primitive
     * is tested in turn.  The answers are the same; only the time differs. */
    const struct fxrt_bvh *bvh;
} fxrt_scene;

/* Room for the derived data of a scene, owned by the caller. */
typedef struct fxrt_scene_fits {
    fxrt_plane_fit *polygon_fits; /* polygon_count entries */
    fxrt_plane_fit *patch_fits;   /* patch_count entries */
    fxrt_cone_fit *cone_fits;     /* cone_count entries */
} fxrt_scene_fits;

/* The parts of a scene, for saying where fxrt_scene_check found a fault. */
enum fxrt_scene_part {
    FXRT_PART_SCENE,    /* the scene itself: a missing array, no material */
    FXRT_PART_MATERIAL,
    FXRT_PART_SPHERE,
    FXRT_PART_PLANE,
    FXRT_PART_POLYGON,
    FXRT_PART_VERTEX,
    FXRT_PART_PATCH,
    FXRT_PART_CONE,
    FXRT_PART_LIGHT,
    FXRT_PART_CAMERA
};

typedef struct fxrt_scene_fault {
    uint32_t index; /* in the array of the part (0 for the scene and the camera) */
    uint8_t part;   /* enum fxrt_scene_part */
} fxrt_scene_fault;

/* Whether a scene built by hand keeps the promises the tracer relies on, so
 * that no render gets it wrong; the first fault found goes to *fault (may be
 * NULL):
 *   FXRT_ERR_ARGUMENT  a missing array; a material, sphere (of a light) or
 *                      vertex index beyond its array
 *   FXRT_ERR_FEATURE   a primitive of a kind the build leaves out (FXRT_SPHERES,
 *                      FXRT_PLANES, FXRT_POLYGONS, FXRT_PATCHES or FXRT_CONES 0
 *                      in fxrt_options.h: the fault is the kind's entry 0), or a
 *                      BVH in a build without one (FXRT_BVH 0: the scene part),
 *                      a material with a checker pattern, an absorption or an
 *                      Abbe number above 0 in a build without FXRT_PATTERNS,
 *                      FXRT_BEER_LAMBERT or FXRT_DISPERSION (the first such
 *                      material), a sphere or rect light without
 *                      FXRT_AREA_LIGHTS, a light on a sphere without
 *                      FXRT_SPHERES (the first such light), a gloss above 0
 *                      or a fresnel mode without FXRT_GLOSS,
 *                      FXRT_EXACT_FRESNEL or FXRT_SCHLICK_FRESNEL (the first
 *                      such material), a pin-hole's lens without FXRT_LENS
 *                      (the camera), a camera of a kind FXRT_CAMERA_MASK
 *                      leaves out (the camera); checked before
 *                      anything but the missing arrays
 *   FXRT_ERR_RANGE     fixed build: a point of a primitive (a sphere's centre
 *                      +- its radius, a cone's ends +- its radii, a vertex), a
 *                      plane's offset, a light or the camera (its from, at, up
 *                      and focus) at or beyond +-FXRT_COORD_LIMIT, where
 *                      differences and products no longer fit
 *                      (float and double builds: any of those values, or of a
 *                      material's, the camera's hither or fov, not finite)
 *   FXRT_ERR_SCENE     a negative radius, a plane normal not of unit length
 *                      (|n|^2 off 1 by more than 2^-10); a material that
 *                      transmits without a positive index of refraction, with a
 *                      negative shine, gloss, Abbe number or absorption (in any
 *                      channel), an Abbe number below FXRT_MIN_ABBE, a fresnel
 *                      or pattern beyond its enum, or a checker pattern whose
 *                      pattern_scale is not above 0; a light of an unknown
 *                      shape, an area light with samples outside
 *                      1..FXRT_MAX_LIGHT_SAMPLES or a negative radius; a camera
 *                      kind beyond enum fxrt_camera_kind, a negative hither,
 *                      lens radius or focus, and a view fxrt_view_setup refuses:
 *                      from = at (so a zeroed camera), an up vector of 0 or
 *                      along the view, a fov its kind cannot take (pin-hole and
 *                      cylinder: 0 < fov < 180 degrees, ortho: a width above 0,
 *                      fish-eye: 0 < fov <= 360; the dome and panorama do not
 *                      look at it) or too narrow for any image
 * Not checked here: colours, weights and emission, which may be any finite
 * value (negative ones take light away, like a negative light colour); a view
 * too narrow for the image's width, which fxrt_view_setup, and so fxrt_render,
 * refuse with FXRT_ERR_ARGUMENT for that width; degenerate primitives (a
 * polygon without area, a cone without length or radius), which
 * fxrt_scene_prepare marks never hit and counts.  The NFF reader's scenes pass
 * by construction (it scales them into range).  Zeroed materials and lights
 * pass (a black surface, a black point light at the origin). */
fxrt_status fxrt_scene_check(const fxrt_scene *scene, fxrt_scene_fault *fault);

/* What a scene needs of the tracer, one bit each: a build that leaves a feature
 * out refuses the scenes that need it (fxrt_scene_features tells which those
 * are; fxrt_scene_check refuses the kinds of primitive, the BVH and the
 * material and light features that fxrt_options.h's switches leave out).
 * Bits, not an enum, since an int may have 16 bits. */
#define FXRT_FEATURE_SPHERE (UINT32_C(1) << FXRT_KIND_SPHERE)   /* a primitive of each kind */
#define FXRT_FEATURE_PLANE (UINT32_C(1) << FXRT_KIND_PLANE)
#define FXRT_FEATURE_POLYGON (UINT32_C(1) << FXRT_KIND_POLYGON)
#define FXRT_FEATURE_PATCH (UINT32_C(1) << FXRT_KIND_PATCH)
#define FXRT_FEATURE_CONE (UINT32_C(1) << FXRT_KIND_CONE)
#define FXRT_FEATURE_BVH (UINT32_C(1) << 5)             /* scene->bvh */
#define FXRT_FEATURE_LIGHT_SPHERE (UINT32_C(1) << 6)    /* a light of each shape but the point */
#define FXRT_FEATURE_LIGHT_RECT (UINT32_C(1) << 7)
#define FXRT_FEATURE_LIGHT_ON_SPHERE (UINT32_C(1) << 8)
#define FXRT_FEATURE_REFLECT (UINT32_C(1) << 9)         /* a material's reflect above 0: mirror rays */
#define FXRT_FEATURE_TRANSMIT (UINT32_C(1) << 10)       /* transmit above 0: refracted rays */
#define FXRT_FEATURE_GLOSS (UINT32_C(1) << 11)          /* gloss above 0 */
#define FXRT_FEATURE_DISPERSION (UINT32_C(1) << 12)     /* abbe above 0 */
#define FXRT_FEATURE_FRESNEL_SCHLICK (UINT32_C(1) << 13)
#define FXRT_FEATURE_FRESNEL_EXACT (UINT32_C(1) << 14)
#define FXRT_FEATURE_ABSORPTION (UINT32_C(1) << 15)     /* Lambert-Beer: absorption above 0 */
#define FXRT_FEATURE_CHECKER (UINT32_C(1) << 16)        /* the checker pattern */
#define FXRT_FEATURE_EMISSION (UINT32_C(1) << 17)       /* emission not 0 */
#define FXRT_FEATURE_HIGHLIGHT (UINT32_C(1) << 18)      /* specular above 0: the Phong highlight */
#define FXRT_FEATURE_LENS (UINT32_C(1) << 19)           /* a pin-hole's lens_radius above 0 */
#define FXRT_FEATURE_CAMERA(kind) (UINT32_C(1) << (24 + (kind))) /* the camera's enum fxrt_camera_kind */

/* The FXRT_FEATURE_* bits the scene needs, from its data: the kinds of
 * primitive it has, a BVH, the shapes of its lights, what any of its materials
 * asks for (every material in the array counts, whether a primitive uses it or
 * not, and a field counts even where another makes it moot, such as a Fresnel
 * mode on an opaque surface), a lens and the camera's kind (none for a kind
 * beyond the enum, which fxrt_scene_check refuses).  0 for NULL. */
uint32_t fxrt_scene_features(const fxrt_scene *scene);

/* "scene", "material", "sphere", "plane", "polygon", "vertex", "patch", "cone",
 * "light", "camera": the name of an enum fxrt_scene_part, for messages;
 * "unknown" for a value beyond it. */
const char *fxrt_scene_part_name(uint8_t part);

/* Checks the scene (fxrt_scene_check, and returns its status), then computes the
 * derived data of every polygon, patch and cone into `fits` and points the
 * scene at it.  Degenerate primitives are marked invalid (never hit) and
 * counted in *degenerate (may be NULL).  FXRT_ERR_ARGUMENT also for missing
 * fits arrays. */
fxrt_status fxrt_scene_prepare(fxrt_scene *scene, const fxrt_scene_fits *fits,
                               uint32_t *degenerate);

/* The kinds of primitives, e.g. for saying what a ray hit (fxrt_intersect.h). */
enum fxrt_kind { FXRT_KIND_SPHERE, FXRT_KIND_PLANE, FXRT_KIND_POLYGON, FXRT_KIND_PATCH, FXRT_KIND_CONE };
#define FXRT_KINDS 5 /* the kinds of primitive: 0 to FXRT_KINDS - 1 */

/* "sphere", "plane", "polygon", "patch", "cone": the name of an enum fxrt_kind;
 * "unknown" for a value beyond it. */
const char *fxrt_kind_name(uint8_t kind);
/* The kind of that name in *kind: FXRT_OK; FXRT_ERR_SYNTAX for a name of none
 * (*kind untouched), FXRT_ERR_ARGUMENT for a null pointer. */
fxrt_status fxrt_kind_from_name(const char *name, uint8_t *kind);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_SCENE_H */
