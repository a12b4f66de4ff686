/* Typed error codes for every bad input (capi/tests/errors.c). */
#ifndef VZOREK_TEST_ERRORS_H
#define VZOREK_TEST_ERRORS_H

#ifdef __cplusplus
extern "C" {
#endif

/* Runs every bad-input check; prints each failure, returns their number. Uses stderr only
 * on failure. */
int errors_check(void);

#ifdef __cplusplus
}
#endif

#endif
