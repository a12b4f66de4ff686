#define _POSIX_C_SOURCE 200809L /* strdup, for the negative control */
/* The C11 test of the C ABI: the golden vectors replayed through the library, typed errors
 * for every bad input, and tables written out and loaded back, with allocation forbidden
 * (when linked with no_malloc.c).
 *
 *   test_c path/to/tests/golden/vectors.txt [--negative-control]
 */
#include <stdio.h>
#include <string.h>

#include "errors.h"
#include "golden.h"
#include "tables.h"
#include "vzorek.h"

int main(int argc, char **argv) {
  size_t compared;
  int failures;
  if (argc < 2) {
    fprintf(stderr, "usage: %s vectors.txt [--negative-control]\n", argv[0]);
    return 2;
  }
  if (golden_load(argv[1]) != 0) return 1;
  printf("C11 test of vzorek.h\n");
  fflush(stdout);

  alloc_guard(1);
  if (argc > 2 && strcmp(argv[2], "--negative-control") == 0) {
    /* Must not return: the interposer aborts on libc's allocation. */
    char *copy = strdup("allocation inside the guard");
    alloc_guard(0);
    printf("negative control: strdup allocated (%p) without being caught\n", (void *)copy);
    return 0;
  }
  compared = golden_replay();
  alloc_guard(0);
  failures = golden_report();

  alloc_guard(1);
  failures += errors_check();
  failures += tables_check();
  alloc_guard(0);

  if (compared == 0) failures++;
  printf("%s\n", failures == 0 ? "C11 test: ok" : "C11 test: FAILED");
  return failures == 0 ? 0 : 1;
}
