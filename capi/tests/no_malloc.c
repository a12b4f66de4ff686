/* A malloc interposer that fails the test if anything allocates while the guard is on.
 *
 * Linked into the test executable, these definitions replace glibc's malloc family for the
 * whole process: for the executable, for the static library linked into it, and (by ELF
 * symbol interposition) for libvzorek_c.so and libc itself. Outside the guard they serve
 * requests from a static bump arena (free does nothing), so stdio works before and after.
 * `--negative-control` in the test programs calls strdup (libc, another shared object)
 * inside the guard, which must abort: proof that a shared library's allocation is caught. */
#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "golden.h"

static int forbidden;
static unsigned char arena[16u << 20];
static size_t arena_used;

void alloc_guard(int forbid) { forbidden = forbid; }

static void fail(const char *what) {
  static const char prefix[] = "no_malloc: ";
  static const char suffix[] = " called while allocation is forbidden\n";
  ssize_t ignored = write(2, prefix, sizeof prefix - 1);
  ignored = write(2, what, strlen(what));
  ignored = write(2, suffix, sizeof suffix - 1);
  (void)ignored;
  _exit(70);
}

/* 16-byte aligned blocks with their size in the 16 bytes before them (for realloc). */
static void *take(size_t size, size_t alignment) {
  size_t start;
  if (alignment < 16) alignment = 16;
  start = (arena_used + 16 + alignment - 1) & ~(alignment - 1);
  if (size > sizeof arena || start > sizeof arena - size) {
    errno = ENOMEM;
    return NULL;
  }
  memcpy(arena + start - 16, &size, sizeof size);
  arena_used = start + size;
  return arena + start;
}

void *malloc(size_t size) {
  if (forbidden) fail("malloc");
  return take(size, 16);
}

void *calloc(size_t count, size_t size) {
  void *p;
  if (forbidden) fail("calloc");
  if (size != 0 && count > SIZE_MAX / size) {
    errno = ENOMEM;
    return NULL;
  }
  p = take(count * size, 16);
  if (p != NULL) memset(p, 0, count * size);
  return p;
}

void *realloc(void *old, size_t size) {
  void *p;
  size_t old_size = 0;
  if (forbidden) fail("realloc");
  p = take(size, 16);
  if (p != NULL && old != NULL) {
    memcpy(&old_size, (unsigned char *)old - 16, sizeof old_size);
    memcpy(p, old, old_size < size ? old_size : size);
  }
  return p;
}

void free(void *p) {
  if (forbidden && p != NULL) fail("free");
}

int posix_memalign(void **out, size_t alignment, size_t size) {
  if (forbidden) fail("posix_memalign");
  *out = take(size, alignment);
  return *out == NULL ? ENOMEM : 0;
}

void *aligned_alloc(size_t alignment, size_t size) {
  if (forbidden) fail("aligned_alloc");
  return take(size, alignment);
}

void *memalign(size_t alignment, size_t size) {
  if (forbidden) fail("memalign");
  return take(size, alignment);
}

size_t malloc_usable_size(void *p) {
  size_t size = 0;
  if (p != NULL) memcpy(&size, (unsigned char *)p - 16, sizeof size);
  return size;
}
