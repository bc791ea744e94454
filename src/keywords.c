/* keywords.c - which words are scanray's keywords, and which are POV-Ray
 * keywords outside the subset (so 'torus' gets "unsupported keyword", not
 * "undeclared identifier"). Both lists are sorted for binary search; the
 * second is compiled out with SR_ENABLE_UNSUPPORTED_KEYWORDS=0. */
#include "parse.h"
#include "util.h"

static const char *const sr_keywords[] = {
    "abs", "adaptive", "adc_bailout", "agate", "agate_turb", "ambient", "ambient_light", "angle",
    "aperture", "area_illumination", "area_light", "assumed_gamma", "background", "blue",
    "blur_samples", "box", "bozo", "brick", "brick_size", "brilliance", "camera", "checker",
    "circular", "clock", "clock_delta", "clock_on", "color", "color_map", "colour", "colour_map",
    "cone", "confidence", "cos", "cubic_wave", "cylinder", "difference", "diffuse", "direction",
    "disc", "distance", "fade_distance", "fade_power", "false", "filter", "final_clock",
    "final_frame", "finish", "focal_point", "fog", "fog_type", "frame_number", "frequency",
    "global_settings", "gradient", "granite", "gray", "green", "grey", "hexagon", "hollow",
    "image_height", "image_width", "initial_clock", "initial_frame", "inside_vector",
    "intersection", "inverse", "jitter", "lambda", "leopard", "light_source", "location", "look_at",
    "marble", "matrix", "max", "max_trace_level", "merge", "mesh", "min", "mortar", "no",
    "no_shadow", "noise_generator", "object", "octaves", "off", "omega", "on", "onion", "open",
    "orient", "orthographic", "perspective", "phase", "phong", "phong_size", "pi", "pigment",
    "plane", "pow", "radians", "ramp_wave", "red", "reflection", "rgb", "rgbf", "rgbft", "rgbt",
    "right", "rotate", "roughness", "scale", "scallop_wave", "shadowless", "sin", "sine_wave",
    "sky", "sky_sphere", "smooth_triangle", "specular", "sphere", "spotted", "sqrt", "texture",
    "transform", "translate", "transmit", "triangle", "triangle_wave", "true", "turbulence",
    "union", "up", "variance", "version", "wood", "x", "y", "yes", "z",
};

#if SR_ENABLE_UNSUPPORTED_KEYWORDS
static const char *const sr_unsupported[] = {
    "aa_level", "aa_threshold", "absorption", "accuracy", "acos", "acosh", "adc_bailout_radiosity",
    "albedo", "all", "alpha", "always_sample", "ambient_occlusion", "aoi", "arc_angle",
    "area_light_orient", "array", "asc", "ascii", "asin", "asinh", "atan", "atan2", "atanh",
    "average", "b_spline", "bezier_spline", "bicubic_patch", "bitwise_and", "blob", "bounded_by",
    "boxed", "brightness", "brilliance_falloff", "bump_map", "bumps", "camera_view", "caustics",
    "ceil", "cells", "charset", "chr", "clipped_by", "component", "concat", "confidence_ratio",
    "conic_sweep", "conserve_energy", "control0", "control1", "coords", "cosh", "count", "crackle",
    "crand", "cubic", "cubic_spline", "cutaway_textures", "cylinder_light", "cylindrical",
    "declare_texture", "defined", "degrees", "density", "density_map", "dents", "dimension_size",
    "dimensions", "dispersion", "div", "double_illuminate", "emission", "error_bound", "exp", "exr",
    "exterior", "face_indices", "fade", "falloff", "file_exists", "file_gamma", "finish_map",
    "fisheye", "flatness", "floor", "fog_alt", "fog_offset", "fresnel", "fresnel_falloff",
    "function", "gif", "global_lights", "gray_threshold", "hdr", "height_field", "hf_gray_16",
    "hierarchy", "hypercomplex", "iff", "image_map", "image_pattern", "inside", "int", "interior",
    "interior_texture", "internal", "interpolate", "intervals", "ior", "irid", "irid_wavelength",
    "iridescence", "isosurface", "jitter_ratio", "jpeg", "julia_fractal", "lathe", "lemon",
    "lens_flare", "linear_spline", "linear_sweep", "ln", "log", "looks_like", "low_error_factor",
    "mandel", "map_type", "material", "material_map", "max_extent", "max_gradient",
    "max_intersections", "media", "mesh2",
    "mesh_camera", "metallic", "method", "min_extent", "minimum_reuse", "mm_per_unit", "mod",
    "natural_spline", "nearest_count", "no_image", "no_radiosity", "no_reflection", "normal",
    "normal_indices", "normal_map", "normal_vectors", "number_of_waves", "object_pattern", "offset",
    "omnimax", "once", "orientation", "ovus", "panoramic", "parallel", "parametric", "pattern",
    "pgm", "phong_falloff", "photons", "pigment_map", "pigment_pattern", "planar", "png",
    "point_at", "poly", "poly_wave", "polygon", "ppm", "precision", "precompute", "pretrace_end",
    "pretrace_start", "prism", "projected_through", "quadratic_spline", "quadric", "quartic",
    "quaternion", "quick_color", "radial", "radiosity", "radius", "rainbow", "rand", "ratio",
    "recursion_limit", "ripples", "roughness_map", "samples", "scattering", "seed", "select",
    "sinh", "slope", "slope_map", "smooth", "sor", "specular_falloff", "sphere_sweep", "spherical",
    "spiral1", "spiral2", "spline", "spotlight", "square", "srgb", "srgbf", "srgbft", "srgbt",
    "stereo", "str", "strcmp", "strength", "strlen", "strlwr", "strupr", "sturm", "substr",
    "subsurface", "superellipsoid", "sweep", "sys", "tan", "tanh", "text", "texture_indices",
    "texture_list", "texture_map", "tga", "thickness", "threshold", "tiff", "tightness", "tiles",
    "tolerance", "toroidal", "torus", "trace", "translucency", "triangular", "ttf", "type",
    "u_steps", "ultra_wide_angle", "use_color", "use_colour", "use_index", "user_defined", "utf8",
    "uv_indices", "uv_mapping", "uv_vectors", "v_steps", "val", "variance_ratio", "vaxis_rotate",
    "vcross", "vdot", "vertex_vectors", "vlength", "vnormalize", "vrotate", "vstr", "warp",
    "water_level", "waves", "wrinkles",
};
#endif

static int sr_in_sorted(const char *const *list, int n, const char *name, size_t len)
{
    return sr_sorted_find(list, (size_t)n, sizeof *list, name, len) >= 0;
}

int sr_is_known_keyword(const char *name, size_t len)
{
    return sr_in_sorted(sr_keywords, (int)(sizeof sr_keywords / sizeof *sr_keywords), name, len);
}

int sr_is_unsupported_keyword(const char *name, size_t len)
{
#if SR_ENABLE_UNSUPPORTED_KEYWORDS
    return sr_in_sorted(sr_unsupported, (int)(sizeof sr_unsupported / sizeof *sr_unsupported), name, len);
#else
    (void)name;
    (void)len;
    return 0;                 /* the list is compiled out: the word is an identifier */
#endif
}
