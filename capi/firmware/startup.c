/* Bare-metal start-up for QEMU's mps2-an386 (Cortex-M4 with FPU): the vector table, the
 * reset handler (copy .data, zero .bss, enable the FPU, run firmware_main), a fault handler,
 * and ARM semihosting for output and the exit status. No libc. */
#include <stdint.h>

int firmware_main(void);

extern uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;

/* ARM semihosting: `bkpt 0xab` with the operation in r0 and its argument in r1. */
static uintptr_t semihost(uintptr_t op, uintptr_t arg) {
  register uintptr_t r0 __asm__("r0") = op;
  register uintptr_t r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void platform_write(const char *text) { semihost(0x04 /* SYS_WRITE0 */, (uintptr_t)text); }

static void __attribute__((noreturn)) platform_exit(int failed) {
  /* SYS_EXIT with ADP_Stopped_ApplicationExit (QEMU exits 0) or RunTimeErrorUnknown (1). */
  semihost(0x18, failed ? 0x20023u : 0x20026u);
  for (;;) {
  }
}

void __attribute__((noreturn)) fault_handler(void) {
  platform_write("fault\n");
  platform_exit(1);
}

void __attribute__((noreturn)) reset_handler(void) {
  uint32_t *src = &__data_load, *dst = &__data_start;
  while (dst < &__data_end) *dst++ = *src++;
  for (dst = &__bss_start; dst < &__bss_end; dst++) *dst = 0;
  /* CPACR: full access to the coprocessors CP10 and CP11 (the single-precision FPU). */
  *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  platform_exit(firmware_main());
}

__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&__stack_top, /* initial stack pointer */
    reset_handler, fault_handler, /* NMI */ fault_handler, /* HardFault */
    fault_handler, fault_handler, fault_handler, /* MemManage, BusFault, UsageFault */
};
