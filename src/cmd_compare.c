/* cmd_compare.c - placeholder until the issue for `modal compare` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_compare_usage[] = "usage: modal compare params.ini [options]\n(not built yet)\n";

int cmd_compare(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'compare' is not built yet");
}
