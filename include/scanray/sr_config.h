/* sr_config.h - compile-time switches of the scanray core, with their defaults.
 *
 * Override any of them with -D on the compiler line (the Makefile passes
 * its SR_CONFIG_FLAGS to the core, the ports and the tests alike) or by
 * including your own header first. A program must see the core's values:
 * sr_worker_init() refuses a sr_worker laid out for others. Impossible
 * combinations stop the build with #error.
 */
#ifndef SR_CONFIG_H
#define SR_CONFIG_H

/* Scalar arithmetic of the core: 0 = IEEE single-precision float,
 * 1 = fixed point (see sr_real.h for the format and its range). */
#ifndef SR_FIXED
#define SR_FIXED 0
#endif

/* Feature switches. A scene that uses a compiled-out feature fails to load
 * with SR_ERR_UNSUPPORTED, never renders silently without it. */
#ifndef SR_ENABLE_AREA_LIGHTS
#define SR_ENABLE_AREA_LIGHTS 1   /* area_light: soft shadows */
#endif
#ifndef SR_ENABLE_DOF
#define SR_ENABLE_DOF 1           /* camera aperture / focal blur */
#endif
#ifndef SR_ENABLE_REFLECTION
#define SR_ENABLE_REFLECTION 1    /* finish { reflection } */
#endif
#ifndef SR_ENABLE_DIRECTIVES
#define SR_ENABLE_DIRECTIVES 1    /* #if #while #for #switch #undef #debug ..., and
                                     comparisons and & | ! ?: in expressions */
#endif
#ifndef SR_ENABLE_SHAPES
#define SR_ENABLE_SHAPES 1        /* disc, cylinder, cone (with open) */
#endif
#ifndef SR_ENABLE_TRIANGLES
#define SR_ENABLE_TRIANGLES 1     /* triangle, smooth_triangle, mesh */
#endif
#ifndef SR_ENABLE_PATTERNS
#define SR_ENABLE_PATTERNS 1      /* pattern pigments (checker, gradient, hexagon, brick),
                                     color_map, their scale/rotate/translate, sky_sphere */
#endif
#ifndef SR_ENABLE_NOISE
#define SR_ENABLE_NOISE 1         /* the noise patterns (bozo, spotted, granite, marble, wood,
                                     agate, leopard, onion) with turbulence, octaves, omega,
                                     lambda, noise_generator; needs SR_ENABLE_PATTERNS */
#endif
#ifndef SR_ENABLE_TRANSPARENCY
#define SR_ENABLE_TRANSPARENCY 1  /* filter and transmit in plain pigments (rgbf, rgbt,
                                     rgbft, colors.inc's Clear): rays and shadow rays
                                     pass through, without refraction */
#endif
#ifndef SR_ENABLE_FOG
#define SR_ENABLE_FOG 1           /* fog { distance color } (constant fog, fog_type 1) */
#endif
#ifndef SR_ENABLE_DEFAULT
#define SR_ENABLE_DEFAULT 1       /* #default { pigment finish texture } */
#endif
#ifndef SR_ENABLE_CSG
#define SR_ENABLE_CSG 1           /* union, merge (intersection, difference: not yet) */
#endif
#ifndef SR_ENABLE_OBJECTS
#define SR_ENABLE_OBJECTS 1       /* #declare N = <object>; object { N modifiers } */
#endif
#ifndef SR_ENABLE_BVH
#define SR_ENABLE_BVH 1           /* the bounding volume hierarchy of scenes with 8 or more
                                     bounded objects (SR_BVH_MIN_OBJECTS); off, such a
                                     scene is refused (SR_ERR_LIMIT), fewer objects
                                     render the same bytes without it */
#endif

/* The scene-text parser (POV-Ray's language). 0 leaves it out: the core
 * then loads only compiled scenes (sr_create_from_blob, made by
 * scanray --compile) and sr_create/sr_compile fail with SR_ERR_UNSUPPORTED. */
#ifndef SR_ENABLE_PARSER
#define SR_ENABLE_PARSER 1
#endif

/* Optional tables: what they cost in flash, port/cortex-m/README.md. */
#ifndef SR_ENABLE_COLORS_INC
#define SR_ENABLE_COLORS_INC 1    /* #include "colors.inc" (its 130 named colours built in);
                                     off, the #include fails at its line:col */
#endif
#ifndef SR_ENABLE_TRANSFORMS
#define SR_ENABLE_TRANSFORMS 1    /* rotate, scale <x,y,z>, matrix, transform { } on objects;
                                     off, each is refused at its line:col as compiled out */
#endif
#ifndef SR_ENABLE_UNSUPPORTED_KEYWORDS
#define SR_ENABLE_UNSUPPORTED_KEYWORDS 1  /* the names of POV-Ray's 309 keywords outside the
                                     subset, so 'torus' is "unsupported keyword 'torus'";
                                     off, such a word reads as an identifier: "unknown
                                     keyword" or "undeclared identifier" at the same
                                     line:col, and it can be #declared */
#endif
#ifndef SR_ENABLE_MESSAGES
#define SR_ENABLE_MESSAGES 1      /* the words of the parser's errors and warnings; off
                                     (a board's flash), an error keeps its status, file
                                     and line:col and its message is the status's text:
                                     scanray built with them (the host CLI) prints the
                                     full message for the same scene */
#endif

/* Limits. Each bounds a loop, a recursion or a table. */
#ifndef SR_MAX_LIGHTS
#define SR_MAX_LIGHTS 16          /* light_source statements per scene */
#endif
#ifndef SR_MAX_AREA_SIZE
#define SR_MAX_AREA_SIZE 257      /* n1, n2 of an area_light (2^8 + 1) */
#endif
#ifndef SR_MAX_ADAPTIVE_SIZE
#define SR_MAX_ADAPTIVE_SIZE 129  /* n1, n2 of an adaptive area light: sizes the
                                     per-worker sample memo, 2 bits a grid point */
#endif
#ifndef SR_SHADOW_FLAT_MAX
#define SR_SHADOW_FLAT_MAX 16     /* up to this many objects, shadow rays use per-point
                                     constants (a caster table of ~48 bytes each on the
                                     stack); more objects go through the BVH */
#endif
#ifndef SR_MAX_TRACE_LEVEL
#define SR_MAX_TRACE_LEVEL 256    /* cap on max_trace_level: POV-Ray's own (the trace
                                     is a loop, so a deep limit costs no stack) */
#endif
#ifndef SR_MAX_TRANSMIT
#define SR_MAX_TRANSMIT 16        /* transparent surfaces one ray path passes through.
                                     POV-Ray's transmitted rays take no trace level
                                     (only adc_bailout ends them); this bounds them, and
                                     the stack: a surface that both reflects and passes
                                     light recurses once per transmission */
#endif
#ifndef SR_MAX_BLUR_SAMPLES
#define SR_MAX_BLUR_SAMPLES 16383 /* cap on camera blur_samples: the largest integer
                                     fixed point reads (|x| <= 16383), for both maths */
#endif
#ifndef SR_MAX_NESTING
#define SR_MAX_NESTING 64         /* nesting of braces and parentheses in a scene */
#endif
#ifndef SR_MAX_IMAGE_SIZE
#define SR_MAX_IMAGE_SIZE 16384   /* width and height, each */
#endif
#ifndef SR_MAX_FLOW_DEPTH
#define SR_MAX_FLOW_DEPTH 16      /* #if / #while / #for / #switch / macro calls open
                                     at once (so macros recurse at most this deep) */
#endif
#ifndef SR_MAX_PARSE_TOKENS
#define SR_MAX_PARSE_TOKENS 10000000   /* tokens a scene may take to read, loops
                                          included: bounds the parse's work */
#endif
#ifndef SR_MAX_LOOP_PASSES
#define SR_MAX_LOOP_PASSES 1000000     /* #while / #for passes in one scene */
#endif
#ifndef SR_MAX_MACRO_PARAMS
#define SR_MAX_MACRO_PARAMS 16    /* parameters of a #macro */
#endif
#ifndef SR_MAX_INCLUDE_DEPTH
#define SR_MAX_INCLUDE_DEPTH 8    /* #include files open at once */
#endif
#ifndef SR_DEFAULT_MAX_RAYS
#define SR_DEFAULT_MAX_RAYS 1000000000ull /* sr_config.max_rays when 0: a frame whose
                                     worst case needs more rays is refused at load.
                                     1e9: the largest image with a shadowed light
                                     (2 x 16384^2) fits; a board sets its own from
                                     its cycles per ray (README, "Budgets") */
#endif
#ifndef SR_MAX_WORKERS
#define SR_MAX_WORKERS 4096       /* sr_config.workers: worker areas in one block */
#endif
#ifndef SR_MAX_IDENT
#define SR_MAX_IDENT 40           /* characters of an identifier (POV-Ray: 40) */
#endif

#if SR_FIXED != 0 && SR_FIXED != 1
#error "SR_FIXED must be 0 (float) or 1 (fixed point)"
#endif
#if SR_ENABLE_NOISE && !SR_ENABLE_PATTERNS
#undef SR_ENABLE_NOISE
#define SR_ENABLE_NOISE 0         /* the noise patterns are pattern pigments */
#endif
#if SR_ENABLE_PARSER != 0 && SR_ENABLE_PARSER != 1
#error "SR_ENABLE_PARSER must be 0 or 1"
#endif
#if SR_MAX_LIGHTS < 1 || SR_MAX_LIGHTS > 255
#error "SR_MAX_LIGHTS must be in 1..255"
#endif
#if SR_MAX_AREA_SIZE < 2 || SR_MAX_AREA_SIZE > 1025
#error "SR_MAX_AREA_SIZE must be in 2..1025 (the adaptive weights use 32 bits)"
#endif
#if SR_MAX_ADAPTIVE_SIZE < 2 || SR_MAX_ADAPTIVE_SIZE > SR_MAX_AREA_SIZE
#error "SR_MAX_ADAPTIVE_SIZE must be in 2..SR_MAX_AREA_SIZE"
#endif
#if SR_MAX_TRANSMIT < 1 || SR_MAX_TRANSMIT > 64
#error "SR_MAX_TRANSMIT must be in 1..64"
#endif
#if SR_MAX_TRACE_LEVEL < 1 || SR_MAX_TRACE_LEVEL > 256
#error "SR_MAX_TRACE_LEVEL must be in 1..256"
#endif
#if SR_MAX_BLUR_SAMPLES < 1 || SR_MAX_BLUR_SAMPLES > 16383
#error "SR_MAX_BLUR_SAMPLES must be in 1..16383 (the parser reads integers up to 16383)"
#endif
#if SR_MAX_FLOW_DEPTH < 1 || SR_MAX_FLOW_DEPTH > 256
#error "SR_MAX_FLOW_DEPTH must be in 1..256"
#endif
#if SR_MAX_PARSE_TOKENS < 1000 || SR_MAX_PARSE_TOKENS > 2000000000
#error "SR_MAX_PARSE_TOKENS must be in 1000..2000000000"
#endif
#if SR_MAX_LOOP_PASSES < 1 || SR_MAX_LOOP_PASSES > 100000000
#error "SR_MAX_LOOP_PASSES must be in 1..100000000"
#endif
#if SR_MAX_MACRO_PARAMS < 1 || SR_MAX_MACRO_PARAMS > 64
#error "SR_MAX_MACRO_PARAMS must be in 1..64"
#endif
#if SR_MAX_INCLUDE_DEPTH < 1 || SR_MAX_INCLUDE_DEPTH > 64
#error "SR_MAX_INCLUDE_DEPTH must be in 1..64"
#endif
#if SR_MAX_NESTING < 4 || SR_MAX_NESTING > 1024
#error "SR_MAX_NESTING must be in 4..1024 (it bounds the parser's recursion)"
#endif

#endif
