/* keywords.c - which words are scanray's keywords, and which are POV-Ray
 * keywords outside the subset (so 'torus' gets "unsupported keyword", not
 * "undeclared identifier"). Both lists are sorted for binary search. */
#include "parse.h"
#include "util.h"

static const char *const sr_keywords[] = {
    "abs", "adaptive", "adc_bailout", "ambient", "ambient_light", "angle", "aperture",
    "area_illumination", "area_light", "assumed_gamma", "background", "blue",
    "blur_samples", "box", "brilliance", "camera", "circular", "color", "colour",
    "confidence", "cos", "diffuse", "direction", "fade_distance", "fade_power", "false",
    "filter", "finish", "focal_point", "global_settings", "gray", "green", "grey",
    "image_height", "image_width", "jitter", "light_source", "location", "look_at", "max",
    "max_trace_level", "min", "no", "no_shadow", "off", "on", "orient", "perspective",
    "phong", "phong_size", "pi", "pigment", "plane", "pow", "radians", "red", "reflection",
    "rgb", "rgbf", "rgbft", "rgbt", "right", "roughness", "scale", "shadowless", "sin",
    "sky", "specular", "sphere", "sqrt", "texture", "translate", "transmit", "true", "up",
    "variance", "x", "y", "yes", "z",
};

static const char *const sr_unsupported[] = {
    "agate", "all", "alpha", "ambient_occlusion", "aoi", "arc_angle", "array", "asc",
    "atan", "atan2", "average", "bezier_spline", "bicubic_patch", "bitwise_and", "blob",
    "bozo", "brick", "bump_map", "bumps", "camera_view", "caustics", "ceil", "cells",
    "charset", "checker", "clipped_by", "color_map", "colour_map", "concat", "cone",
    "conserve_energy", "crackle", "crand", "cubic", "cubic_spline", "cylinder",
    "cylindrical", "density", "dents", "difference", "disc", "dispersion", "emission",
    "exp", "exterior", "fisheye", "floor", "fog", "fresnel", "function", "gif", "gradient",
    "granite", "height_field", "hexagon", "hollow", "image_map", "interior",
    "interior_texture", "intersection", "ior", "irid", "iridescence", "isosurface",
    "julia_fractal", "lathe", "lens_flare", "leopard", "log", "looks_like", "mandel",
    "marble", "material", "material_map", "matrix", "media", "merge", "mesh", "mesh2",
    "metallic", "mod", "normal", "normal_map", "object", "omnimax", "onion", "orthographic",
    "panoramic", "parallel", "parametric", "photons", "pigment_map", "png", "point_at",
    "poly", "polygon", "prism", "projected_through", "quadric", "quartic", "quick_color",
    "radial", "radiosity", "rainbow", "rand", "ripples", "rotate", "seed", "sky_sphere",
    "slope_map", "smooth_triangle", "sor", "spherical", "spiral1", "spiral2", "spline",
    "spotlight", "spotted", "str", "strlen", "substr", "subsurface", "superellipsoid",
    "sweep", "tan", "text", "texture_map", "tiles", "tolerance", "torus", "transform",
    "triangle", "ttf", "turbulence", "union", "warp", "waves", "wood", "wrinkles",
};

static int sr_in_sorted(const char *const *list, int n, const char *name, size_t len)
{
    int lo = 0, hi = n - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        int cmp = sr_strcmp_n(name, len, list[mid]);
        if (cmp == 0)
            return 1;
        if (cmp < 0)
            hi = mid - 1;
        else
            lo = mid + 1;
    }
    return 0;
}

int sr_is_known_keyword(const char *name, size_t len)
{
    return sr_in_sorted(sr_keywords, (int)(sizeof sr_keywords / sizeof *sr_keywords), name, len);
}

int sr_is_unsupported_keyword(const char *name, size_t len)
{
    return sr_in_sorted(sr_unsupported, (int)(sizeof sr_unsupported / sizeof *sr_unsupported), name, len);
}
