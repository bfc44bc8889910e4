/* cli_number.h - numbers as the tool's CSV writers print them: the bytes of
 * printf("%.10g", v), without printf's cost (~2300 instructions a number in
 * glibc, most of `modal frf --format csv`). */
#ifndef MODAL_CLI_NUMBER_H
#define MODAL_CLI_NUMBER_H

#include <stddef.h>
#include <stdio.h>

/* Room for any "%.10g" of a double, NUL included ("-1.234567891e-308" is
 * 17 characters; "-nan" and "-inf" are shorter). */
#define CLI_G10_MAX 32

/* v as snprintf(buf, CLI_G10_MAX, "%.10g", v) writes it, byte for byte
 * (NaN, infinities, -0, subnormals, ties included); returns the length.
 * buf has room for CLI_G10_MAX. */
size_t cli_g10(char *buf, double v);

/* Writes cli_g10(v) to f; returns 0, or EOF on a write error (as fputs). */
int cli_put_g10(FILE *f, double v);

#endif
