/* The no-op allocation guard, for builds without the malloc interposer (valgrind runs, where
 * valgrind's own allocator must stay in place). */
#include "golden.h"

void alloc_guard(int forbid) { (void)forbid; }
