/* The golden-vector replay of the C ABI tests (capi/tests/golden.c), shared by the C11 and
 * the C++17 test programs. golden.c is written in the common subset of C11 and C++17 and
 * compiled as both. */
#ifndef VZOREK_TEST_GOLDEN_H
#define VZOREK_TEST_GOLDEN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Reads tests/golden/vectors.txt (`name 0xBITS` lines). Returns 0, or prints why and
 * returns 1. Allocates (stdio) only here. */
int golden_load(const char *path);

/* The next stored value of `name` (in stream order), for tests that replay more than the
 * golden file's own loops. Returns 0 when there is none. */
int golden_next(const char *name, uint32_t *bits);

/* Replays every golden computation the C ABI exposes through it and compares the bits.
 * Calls only the library and the checker (no stdio, no allocation). Returns the number of
 * values compared. */
size_t golden_replay(void);

/* After golden_replay (outside any no-allocation window): prints the first mismatch and
 * every exposed name whose values were not all consumed, and the names the C ABI does not
 * expose. Returns the number of failures. */
int golden_report(void);

/* Set by no_malloc.c (or the no-op alloc_guard_none.c): while the guard is on, any
 * malloc/calloc/realloc/free call fails the test. */
void alloc_guard(int forbid);

#ifdef __cplusplus
}
#endif

#endif
