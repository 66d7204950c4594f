/* Status codes and error messages shared by every module.
 *
 * Set-up, parsing and building return an enum err_status and fill a
 * struct err with a message a person can act on (which file, which value,
 * which limit). Library code never exits; the CLI maps the status to an exit
 * code (ERR_USAGE and ERR_INPUT exit with 2). */
#ifndef CELLRT_ERR_H
#define CELLRT_ERR_H

/* X(name, description): one list makes both the enum and its names. */
#define ERR_STATUS_LIST(X)                                          \
    X(OK, "ok")                                                     \
    X(USAGE, "bad usage")                                           \
    X(INPUT, "bad input")                                           \
    X(IO, "input/output error")                                     \
    X(NOMEM, "out of memory")                                       \
    X(LIMIT, "limit exceeded")                                      \
    X(RUNTIME, "Cell runtime rule broken")                          \
    X(EXTERNAL, "library failure")                                  \
    X(REGRESSION, "a result regressed against its baseline")

enum err_status {
#define ERR_ENUM_ITEM(name, text) ERR_##name,
    ERR_STATUS_LIST(ERR_ENUM_ITEM)
#undef ERR_ENUM_ITEM
    ERR_STATUS_COUNT
};

/* An error: its status and a message naming what was wrong. */
struct err {
    enum err_status status;
    char msg[512];
};

/* Sets *e (if not NULL) and returns status, so callers can `return err_set(...)`. */
enum err_status err_set(struct err *e, enum err_status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Prefixes the message already in *e with more context ("scene 'x': ..."). */
void err_prefix(struct err *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The short description of a status ("bad input"). */
const char *err_status_text(enum err_status status);

#endif
