/* Tables written out and loaded back through the C ABI (capi/tests/tables.c). */
#ifndef VZOREK_TEST_TABLES_H
#define VZOREK_TEST_TABLES_H

#ifdef __cplusplus
extern "C" {
#endif

/* Round trips (init → table → from_table: the same bits from every call), the typed
 * VZOREK_ERROR_BAD_TABLE naming a corrupted word, and the environment map's orientation and
 * texel index. No allocation, stdio on failure only. Prints each failure, returns their
 * number. */
int tables_check(void);

#ifdef __cplusplus
}
#endif

#endif
