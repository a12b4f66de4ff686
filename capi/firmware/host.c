/* The host side of the firmware check: the same firmware.c, printing to stdout. */
#include <stdio.h>

int firmware_main(void);

void platform_write(const char *text) { fputs(text, stdout); }

int main(void) { return firmware_main(); }
