/* sr_status.h - scanray's status codes: one dense enum, one message per code. */
#ifndef SR_STATUS_H
#define SR_STATUS_H

typedef enum sr_status {
    SR_OK = 0,          /* success */
    SR_ERR_ARG,         /* a bad argument from the caller (size, option, NULL) */
    SR_ERR_NOMEM,       /* the memory block handed to sr_create is too small */
    SR_ERR_SYNTAX,      /* the scene text does not parse */
    SR_ERR_UNSUPPORTED, /* valid POV-Ray, but outside scanray's subset */
    SR_ERR_RANGE,       /* a value out of range (overflow, negative radius, ...) */
    SR_ERR_LIMIT,       /* a compile-time limit was hit (SR_MAX_* in sr_config.h) */
    SR_ERR_SCENE,       /* the scene is incomplete or inconsistent (no camera ...) */
    SR_ERR_ABORTED,     /* a sink callback asked to stop */
    SR_ERR_IO,          /* for ports: reading or writing failed */
    SR_ERR_BLOB,        /* a compiled scene is malformed (magic, version, checksum, length) */
    SR_STATUS_COUNT
} sr_status;

/* A short, static, English description of a status code. Never NULL. */
const char *sr_strerror(sr_status status);

#endif
