/* test_cli_table.c - the tool's printers for people: the one table printer
 * (src/cli_table.c: column widths from the widest cell, text left and
 * numbers right, no trailing blanks) and the progress line (src/cli.c:
 * percent, rate, time left).  Linked with the tool's objects. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "cli.h"
#include "cli_table.h"

static void test_aligned(void **state)
{
    (void)state;
    cli_table t;
    cli_table_init(&t, 3, "lrl");
    cli_table_cell(&t, "location");
    cli_table_cell(&t, "a_w");
    cli_table_cell(&t, "comfort");
    cli_table_cell(&t, "seat1");
    cli_table_cell(&t, "%.4f", 0.4445);
    cli_table_cell(&t, "a little uncomfortable");
    cli_table_cell(&t, "p1_diaphragm_long");
    cli_table_cell(&t, "%.4f", 12.5);
    cli_table_cell(&t, "x");
    FILE *f = tmpfile();
    assert_int_equal(cli_table_print(f, &t, "  "), 0);
    rewind(f);
    char buf[512];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    assert_string_equal(buf, "  location               a_w  comfort\n"
                             "  seat1               0.4445  a little uncomfortable\n"
                             "  p1_diaphragm_long  12.5000  x\n");
    fclose(f);
    cli_table_free(&t);
    cli_table_free(&t); /* twice is harmless */
}

static void test_progress_line(void **state)
{
    (void)state;
    char buf[256];
    cli_progress_format(buf, sizeof buf, "sweep", 0, 1000, 0.0);
    assert_string_equal(buf, "sweep [                              ]   0% 0/1000  ...");
    cli_progress_format(buf, sizeof buf, "sweep", 310, 1000, 1.25);
    assert_string_equal(buf, "sweep [#########                     ]  31% 310/1000  248/s  3 s left");
    cli_progress_format(buf, sizeof buf, "sweep", 10, 10000, 2.0);
    assert_string_equal(buf, "sweep [                              ]   0% 10/10000  5/s  33 min 18 s left");
    cli_progress_format(buf, sizeof buf, "sweep", 1, 100000, 1.0);
    assert_non_null(strstr(buf, "27.8 h left"));
    cli_progress_format(buf, sizeof buf, "sweep", 3430, 10000, 1.0); /* no e-notation */
    assert_string_equal(buf, "sweep [##########                    ]  34% 3430/10000  3430/s  2 s left");
    cli_progress_format(buf, sizeof buf, "compare", 3, 3, 0.5);
    assert_string_equal(buf, "compare [##############################] 100% 3/3  6/s  done in 0.5 s");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_aligned),
        cmocka_unit_test(test_progress_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
